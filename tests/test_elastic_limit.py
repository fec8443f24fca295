"""The limit alpha -> 1 of the inelastic code path.

At exactly alpha11 = alpha22 = alpha12 = 1 the kernel takes a short cut (the HCS is
equilibrium: gamma = 1, zeta* = 0, c_i = 0 set exactly), so tests at alpha = 1 alone
never exercise the inelastic HCS solve, the cumulants or the cooling-rate terms of the
transport equations near the elastic point.  Here the inelastic path is evaluated at
alpha = 1 - eps (each alpha_ij with its own relative weight) and must

* converge to the short-cut values linearly in eps (every output, d = 2 and 3, with and
  without cumulants), and
* reproduce the classical elastic results (Chapman-Cowling / Hirschfelder-Curtiss-Bird,
  tests/reference/chapman_cowling.py) and the vanishing Onsager violations to O(eps).

The critical wave numbers go to zero like sqrt(eps) (k_perp_c^2 = zeta*/(2 eta*), GMD06
(5.25)), which is tested separately.
"""

import numpy as np
import pytest

import granmix
from reference import chapman_cowling as cc

EPS = (1e-3, 1e-4, 1e-5)
SQRT_EPS = ("k_perp_c", "k_par_c")
# outputs that vanish in the elastic limit (checked with an absolute bound)
ZERO = ("zeta_star", "c1", "c2", "Dprime_star", "Dprime", "Lp_star", "L_p", "P", "Q", "R", "R_full",
        "dzeta_dx1", "dgamma_dx1")


def _mixtures(seed, k=12):
    rng = np.random.default_rng(seed)
    mu = 10 ** rng.uniform(-1.5, 1.5, k)
    om = 10 ** rng.uniform(-0.5, 0.5, k)
    x1 = rng.uniform(0.05, 0.95, k)
    w = rng.uniform(0.3, 1.0, (3, k))  # relative inelasticities of 11, 22, 12
    return mu, om, x1, w


def _near_elastic(mu, om, x1, w, eps, **kw):
    a11, a22, a12 = 1 - eps * w
    return granmix.evaluate(mu, om, x1, a11, a22, a12, **kw)


HIGHER_SONINE = ("a3_1", "a3_2", "a4_1", "a4_2", "a5_1", "a5_2")


@pytest.mark.parametrize("cumulants", [True, False])
@pytest.mark.parametrize("d", [3, 2])
def test_inelastic_path_converges_linearly_to_the_elastic_values(d, cumulants):
    mu, om, x1, w = _mixtures(11 + d)
    kw = dict(dimension=d, cumulants=cumulants)
    e = granmix.evaluate(mu, om, x1, alpha=1.0, **kw)
    near = [_near_elastic(mu, om, x1, w, eps, **kw) for eps in EPS]
    assert np.all(e["status"].values == 0)
    for r in near:
        assert np.all(r["status"].values == 0), granmix.status.describe(r["status"].values)
        assert np.all(r["gamma"].values != 1.0)  # really the inelastic path
    for name in granmix.OUTPUT_NAMES[1:]:
        if name in SQRT_EPS:
            continue
        if (not cumulants and name in ("c1", "c2")) or name in HIGHER_SONINE:
            # Maxwellian reference states; a3..a5 do not exist for hcs_order <= 1
            assert all(np.all(r[name].values == 0) for r in near), name
            continue
        ref = e[name].values
        if name in ZERO:
            np.testing.assert_allclose(ref, 0.0, atol=1e-12, err_msg=name)
            scale = 1.0
        else:  # relative to the size of the output over the batch (some points are near a zero)
            scale = float(np.max(np.abs(ref)))
        errs = [np.abs(r[name].values - ref) / scale for r in near]
        for eps, err in zip(EPS, errs):
            # a coarse bound against an O(1) offset (the coefficients of eps observed here are <= 1e2)
            assert np.all(err < 300 * eps), (name, eps, float(err.max()))
        # linear convergence: from eps = 1e-3 to 1e-5 the error drops 100x (>= 30x asked),
        # wherever it was above round-off at 1e-3
        resolved = errs[0] > 1e-9
        assert resolved.any(), name
        assert np.all(errs[2][resolved] < errs[0][resolved] / 30), (name, errs[2] / errs[0])


@pytest.mark.parametrize("d", [3, 2])
def test_critical_wave_numbers_vanish_like_sqrt_eps(d):
    mu, om, x1, w = _mixtures(31 + d)
    k = [_near_elastic(mu, om, x1, w, eps, dimension=d)["k_perp_c"].values for eps in (1e-4, 1e-6)]
    e = granmix.evaluate(mu, om, x1, alpha=1.0, dimension=d)
    assert np.all(e["k_perp_c"].values == 0)
    np.testing.assert_allclose(k[1] / k[0], 0.1, rtol=1e-2)  # sqrt(1e-6 / 1e-4)


def test_inelastic_path_reproduces_chapman_cowling():
    """Near alpha = 1 the general (inelastic) solution gives the classical elastic coefficients."""
    mu, om, x1, w = _mixtures(5, k=20)
    m2, s2, n, T = 1.7, 0.6, 0.9, 2.3
    eps = 1e-7
    for cumulants in (True, False):
        r = _near_elastic(mu, om, x1, w, eps, m2=m2, sigma2=s2, n=n, T=T, cumulants=cumulants)
        assert np.all(r["gamma"].values != 1.0)
        m1, s1 = mu * m2, om * s2
        tol = 1e-5  # O(eps) terms with coefficients up to ~1e2 over this domain
        np.testing.assert_allclose(r["D"], n * cc.diffusion_first(m1, m2, s1, s2, n, T), rtol=tol)
        np.testing.assert_allclose(r["eta"], cc.eta_mixture(m1, m2, s1, s2, x1, T), rtol=tol)
        np.testing.assert_allclose(r["kappa"], cc.kappa_mixture(m1, m2, s1, s2, x1, T), rtol=tol)
        for k in ("P", "Q", "R"):
            np.testing.assert_allclose(r[k], 0.0, atol=tol)


def test_one_component_limit_near_elastic():
    """Mechanically equivalent species near alpha = 1: zeta* = (5/12)(1 - alpha^2)(8/5) (BDKS, c = 0)."""
    eps = 1e-5
    x1 = np.array([0.1, 0.5, 0.9])
    r = granmix.evaluate(1.0, 1.0, x1, alpha=1 - eps, cumulants=False)
    np.testing.assert_allclose(r["zeta_star"] * 5 / 8, 5 / 12 * (1 - (1 - eps) ** 2), rtol=1e-9)
    np.testing.assert_allclose(r["gamma"], 1.0, atol=1e-14)
