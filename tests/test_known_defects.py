"""Defects found by CI and not fixed yet, each pinned by a reproducer as a strict xfail.

When a defect is fixed its test starts to pass, the strict xfail turns that into a failure,
and the test should then move to the module it belongs to, without the xfail.
"""

import benchmark_domain
import numpy as np
import pytest

import granmix


@pytest.mark.xfail(strict=True, reason=(
    "the status of an unstable disk mixture changes under relabelling 1 <-> 2: k_par_c is finite "
    "(~1e6) in one labelling and NaN in the other, so stability_unbounded|nonfinite differ; which points are "
    "hit depends on ulp-level differences (even on whether numba compiled the kernel or loaded it from its "
    "cache); found by tests/test_properties.py::test_relabelling_is_a_symmetry (hypothesis 6.80, CI's oldest "
    "job). Rarer since the stability tests use the characteristic polynomial in K = k^2 (merge 45e6b4a): the "
    "x1 scan first pinned here (17 of 402 points) passes, 6 of 40000 benchmark points (d = 2, 3) differ "
    "against 13 before; pinned by 2x10^5 benchmark points (d = 2), about a dozen of which differ"))
def test_relabelling_keeps_the_status_of_unstable_disk_mixtures():
    rng = np.random.default_rng(5)  # benchmark domain (bench_evaluate.py), disks
    n = 200_000
    mu, om, x1, a11, a22, a12 = benchmark_domain.draw(rng, n)
    r = granmix.evaluate(mu, om, x1, a11, a22, a12, dimension=2)
    s = granmix.evaluate(1 / mu, 1 / om, 1 - x1, a22, a11, a12, m2=mu, sigma2=om, dimension=2)
    bad = r["status"].values != s["status"].values
    assert not bad.any(), (int(bad.sum()), np.flatnonzero(bad)[:5].tolist())
