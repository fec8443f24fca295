"""Defects found by CI and not fixed yet, each pinned by its reproducer as a strict xfail.

When a defect is fixed its test starts to pass, the strict xfail turns that into a failure,
and the test should then move to the module it belongs to, without the xfail.
"""

import pytest

import granmix


@pytest.mark.xfail(strict=True, reason=(
    "k_par_c differs between the two labellings of one unstable mixture (finite 1.8e6 in one, NaN in the "
    "other: ulp-level differences decide), so the status differs (stability_unbounded|nonfinite); found by "
    "tests/test_properties.py::test_relabelling_is_a_symmetry under hypothesis 6.80 in CI's oldest job"))
def test_relabelling_keeps_the_status_of_an_unstable_disk_mixture():
    mu, om, x1 = 1.0, 10 ** -0.5, 0.3754882812500003
    a11, a22, a12 = 0.054687500000000076, 0.2500000000000003, 0.050781250000000076
    r = granmix.evaluate(mu, om, x1, a11, a22, a12, dimension=2, cumulants=True)
    s = granmix.evaluate(1 / mu, 1 / om, 1 - x1, a22, a11, a12, m2=mu, sigma2=om, dimension=2, cumulants=True)
    assert int(r["status"]) == int(s["status"]), (str(r["status_text"].values), str(s["status_text"].values))
