"""Defects found by CI and not fixed yet, each pinned by a reproducer as a strict xfail.

When a defect is fixed its test starts to pass, the strict xfail turns that into a failure,
and the test should then move to the module it belongs to, without the xfail.
"""

import numpy as np
import pytest

import granmix


@pytest.mark.xfail(strict=True, reason=(
    "the status of an unstable disk mixture changes under relabelling 1 <-> 2: k_par_c is finite "
    "(~1e6) in one labelling and NaN in the other, so stability_unbounded|nonfinite differ; which points are "
    "hit depends on ulp-level differences (even on whether numba compiled the kernel or loaded it from its "
    "cache); found by tests/test_properties.py::test_relabelling_is_a_symmetry (hypothesis 6.80, CI's oldest "
    "job). Rarer since the stability tests use the characteristic polynomial in K = k^2 (branch fast): the "
    "x1 scan first pinned here (17 of 402 points) passes, 6 of 40000 benchmark points (d = 2, 3) differ "
    "against 13 before; these three are such points (d = 2)"))
def test_relabelling_keeps_the_status_of_unstable_disk_mixtures():
    pts = np.array([[0.09146626469386938, 0.7440742161673324, 0.9583726137476519, 0.9087464520733366,
                     0.5195889235652178, 0.09379099907171232],
                    [0.40081541123679765, 0.1361384514136012, 0.6640798633063113, 0.7008280759754991,
                     0.10877926180058926, 0.06635889070371855],
                    [363.33103555033074, 8.661249456512753, 0.3253085011039044, 0.34984013185942525,
                     0.6102424385694458, 0.06808997053915404]])
    mu, om, x1, a11, a22, a12 = pts.T
    r = granmix.evaluate(mu, om, x1, a11, a22, a12, dimension=2)
    s = granmix.evaluate(1 / mu, 1 / om, 1 - x1, a22, a11, a12, m2=mu, sigma2=om, dimension=2)
    bad = r["status"].values != s["status"].values
    assert not bad.any(), (int(bad.sum()), x1[bad].tolist())
