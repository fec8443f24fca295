"""The full first-Sonine theory with the HCS cumulants c_i, in d = 2 and 3 (issue 4).

Ground truth: the one-component granular gas (Brey, Dufty, Kim & Santos 1998 and its
d-dimensional form; for d = 3 GMD06 Eqs. (2.21)-(2.25) with c != 0), the elastic limit, and the
c_i = 0 theory of GMD06's Appendix A (tests/test_transport.py).
"""

from math import gamma as G
from math import pi

import numpy as np
import pytest

import granmix
from granmix.theory.hcs import cumulants_for_gamma, one_component_cumulant
from granmix.theory.parameters import mixture


def bdks(alpha, d, m, sigma, T):
    """One-component first-Sonine results with c, in d dimensions."""
    c = one_component_cumulant(alpha, d)
    zeta = (d + 2) / (4 * d) * (1 - alpha**2) * (1 + 3 * c / 32)
    nu_k = (1 + alpha) / d * ((d - 1) / 2 + 3 / 16 * (d + 8) * (1 - alpha) + (4 + 5 * d - 3 * (4 - d) * alpha) * c / 1024)
    nu_e = 3 / (4 * d) * (1 - alpha + 2 * d / 3) * (1 + alpha) * (1 - c / 64)
    eta0 = (d + 2) / 8 * G(d / 2) * pi ** (-(d - 1) / 2) * sigma ** (1 - d) * np.sqrt(m * T)
    kap0 = d * (d + 2) / (2 * (d - 1)) * eta0 / m
    kap = (d - 1) / d * (1 + c) / (nu_k - 2 * zeta)
    mu = 2 * zeta * (kap + (d - 1) * c / (2 * d * zeta)) / (2 * nu_k - 3 * zeta)
    return c, eta0 / (nu_e - zeta / 2), kap0 * kap, kap0 * mu


@pytest.mark.parametrize("d", [3, 2])
def test_one_component_limit_with_cumulants(d):
    alpha = np.array([0.2, 0.5, 0.7, 0.9, 0.99])
    m, s, n, T = 1.4, 0.7, 1.2, 0.8
    for x1 in (0.1, 0.5, 0.85):
        r = granmix.evaluate(1.0, 1.0, x1, alpha=alpha, m2=m, sigma2=s, n=n, T=T, dimension=d)
        c, eta, kbar, mubar = bdks(alpha, d, m, s, T)
        np.testing.assert_allclose(r["c1"], c, rtol=1e-12)
        np.testing.assert_allclose(r["c2"], c, rtol=1e-12)
        np.testing.assert_allclose(r["gamma"], 1.0, atol=1e-13)
        np.testing.assert_allclose(r["eta"], eta, rtol=1e-12)
        np.testing.assert_allclose(r["kappa"] + n * r["L_p"], kbar, rtol=1e-12)  # GMD06 (2.22)
        np.testing.assert_allclose(T * r["L_p"], T / n * mubar, rtol=1e-12)  # GMD06 (2.23)
        np.testing.assert_allclose(r["kappa_T"], 0.0, atol=1e-12)
        np.testing.assert_allclose(r["Dpp"], 0.0, atol=1e-12 * np.max(np.abs(r["kappa"].values)))


def test_seed_one_component_cumulant_formula():
    """GMD06 (2.25): c = 32(1-a)(1-2a^2)/[81 - 17a + 30a^2(1-a)] in d = 3."""
    a = np.linspace(0.05, 1, 40)
    c1, c2 = cumulants_for_gamma(mixture(1.0, 1.0, 0.37, a, a, a, 3), 1.0, 3)
    expected = 32 * (1 - a) * (1 - 2 * a**2) / (81 - 17 * a + 30 * a**2 * (1 - a))
    np.testing.assert_allclose(c1, expected, rtol=1e-13, atol=1e-16)
    np.testing.assert_allclose(c2, expected, rtol=1e-13, atol=1e-16)


@pytest.mark.parametrize("d", [3, 2])
def test_elastic_limit_cumulants_vanish_and_theories_coincide(d):
    rng = np.random.default_rng(9)
    mu, om, x1 = 10 ** rng.uniform(-1.5, 1.5, 15), 10 ** rng.uniform(-0.5, 0.5, 15), rng.uniform(0.05, 0.95, 15)
    a = granmix.evaluate(mu, om, x1, alpha=1.0, dimension=d, cumulants=True)
    b = granmix.evaluate(mu, om, x1, alpha=1.0, dimension=d, cumulants=False)
    np.testing.assert_allclose(a["c1"], 0.0, atol=1e-14)
    for k in ("D", "Dp", "Dpp", "L", "lambda", "eta", "kappa", "kappa_T"):
        np.testing.assert_allclose(a[k], b[k], rtol=1e-12, atol=1e-15, err_msg=k)
