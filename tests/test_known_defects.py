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
    "cache), about 4% of this x1 scan; found by tests/test_properties.py::test_relabelling_is_a_symmetry "
    "(hypothesis 6.80, CI's oldest job)"))
def test_relabelling_keeps_the_status_of_unstable_disk_mixtures():
    om = 10 ** -0.5
    a11, a22, a12 = 0.054687500000000076, 0.2500000000000003, 0.050781250000000076
    x1 = np.concatenate([[0.3754882812500003], np.linspace(0.2, 0.6, 401)])
    r = granmix.evaluate(1.0, om, x1, a11, a22, a12, dimension=2, cumulants=True)
    s = granmix.evaluate(1.0, 1 / om, 1 - x1, a22, a11, a12, m2=1.0, sigma2=om, dimension=2, cumulants=True)
    bad = r["status"].values != s["status"].values
    assert not bad.any(), (int(bad.sum()), x1[bad][:5].tolist())
