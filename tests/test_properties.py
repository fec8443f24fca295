"""Property-based invariants over the parameter space (hypothesis)."""

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

import granmix

log_ratio = st.floats(-3, 3)
log_size = st.floats(-1, 1)
frac = st.floats(1e-3, 1 - 1e-3)
alpha = st.floats(0.05, 1.0)
dim = st.sampled_from([2, 3])
cum = st.booleans()

SETTINGS = settings(max_examples=60, deadline=None)


@SETTINGS
@given(log_ratio, log_size, frac, alpha, alpha, alpha, dim, cum)
def test_relabelling_is_a_symmetry(lm, ls, x1, a11, a22, a12, d, c):
    mu, om = 10.0**lm, 10.0**ls
    r = granmix.evaluate(mu, om, x1, a11, a22, a12, dimension=d, cumulants=c)
    s = granmix.evaluate(1 / mu, 1 / om, 1 - x1, a22, a11, a12, m2=mu, sigma2=om, dimension=d, cumulants=c)
    assert abs(float(r["gamma"] * s["gamma"]) - 1) < 1e-10
    # at points where the Sonine solution has already broken down, whether the largest growing
    # longitudinal mode is found (k_par_c ~ 1e6) or declared unbounded (NaN) depends on rounding:
    # that known defect is pinned in tests/test_known_defects.py; here it is masked (only there)
    fl = granmix.status
    breakdown = (fl.DIFFUSION_SINGULAR | fl.HEAT_SINGULAR | fl.VISCOSITY_SINGULAR | fl.D_NONPOSITIVE
                 | fl.KAPPA_NONPOSITIVE | fl.LAMBDA_NONPOSITIVE | fl.ETA_NONPOSITIVE)
    mask = ~0
    if int(r["status"]) & breakdown:
        mask = ~(fl.STABILITY_UNBOUNDED | fl.NONFINITE)
    assert int(r["status"]) & mask == int(s["status"]) & mask
    for k in ("D", "eta", "kappa", "L", "lambda", "L_p"):
        assert np.isclose(float(r[k]), float(s[k]), rtol=1e-7, atol=1e-12), k
    for k in ("Dp", "Dprime", "Dpp", "kappa_T"):
        assert np.isclose(float(r[k]), -float(s[k]), rtol=1e-7, atol=1e-12), k


@SETTINGS
@given(log_ratio, log_size, frac, alpha, alpha, alpha, dim, cum)
def test_hcs_identities(lm, ls, x1, a11, a22, a12, d, c):
    r = granmix.evaluate(10.0**lm, 10.0**ls, x1, a11, a22, a12, dimension=d, cumulants=c)
    assert not int(r["status"]) & granmix.status.GAMMA_UNSOLVED
    g, g1, g2 = float(r["gamma"]), float(r["gamma1"]), float(r["gamma2"])
    assert abs(x1 * g1 + (1 - x1) * g2 - 1) < 1e-12
    assert abs(g1 / g2 - g) < 1e-10 * g
    assert float(r["zeta_star"]) >= -1e-15  # the HCS cools
    assert float(r["nu_star"]) > 0


@SETTINGS
@given(log_ratio, log_size, frac, dim)
def test_elastic_mixtures_are_ordinary_gases(lm, ls, x1, d):
    r = granmix.evaluate(10.0**lm, 10.0**ls, x1, alpha=1.0, dimension=d)
    assert int(r["status"]) == 0
    for k in ("D", "eta", "kappa", "lambda"):
        assert float(r[k]) > 0
    for k in ("Dprime", "L_p", "zeta_star", "P", "Q", "R", "k_perp_c", "k_par_c"):
        assert abs(float(r[k])) < 1e-12


@settings(max_examples=25, deadline=None)
@given(st.lists(st.tuples(log_ratio, log_size, frac, alpha, alpha, alpha), min_size=1, max_size=6), cum)
def test_batch_equals_pointwise(points, c):
    arr = np.array(points)
    mu, om = 10.0 ** arr[:, 0], 10.0 ** arr[:, 1]
    batch = granmix.evaluate(mu, om, arr[:, 2], arr[:, 3], arr[:, 4], arr[:, 5], cumulants=c)
    for i in range(len(points)):
        one = granmix.evaluate(mu[i], om[i], *arr[i, 2:], cumulants=c)
        for k in granmix.OUTPUT_NAMES:
            a, b = float(batch[k][i]), float(one[k])
            assert (np.isnan(a) and np.isnan(b)) or a == b, k
