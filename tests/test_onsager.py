"""Onsager analysis (GMD06 Sec. IV)."""

import numpy as np
import pytest

import granmix
from granmix.analyses.onsager import (
    Coefficients,
    onsager_dufour_violation,
    onsager_r,
    onsager_r_printed,
    phenomenological_coefficients,
    pressure_coefficient_cp,
    pressure_coefficient_cp_prime,
)
from granmix.api import onsager_coefficients
from granmix.inputs import Units
from granmix.theory.parameters import mixture
from reference import chapman_cowling as cc

RNG = np.random.default_rng(44)


def _random(k):
    return (10 ** RNG.uniform(-1.3, 1.3, k), 10 ** RNG.uniform(-0.5, 0.5, k), RNG.uniform(0.05, 0.95, k),
            *RNG.uniform(0.4, 1.0, (3, k)))


@pytest.mark.parametrize("cumulants", [False, True])
def test_pqr_vanish_elastic_and_for_equivalent_species(cumulants):
    mu, om, x1, *_ = _random(20)
    r = granmix.evaluate(mu, om, x1, alpha=1.0, cumulants=cumulants)
    s = granmix.evaluate(1.0, 1.0, x1, alpha=np.linspace(0.3, 0.95, 20), cumulants=cumulants)
    for res in (r, s):
        for k in ("P", "Q", "R"):
            np.testing.assert_allclose(res[k], 0.0, atol=1e-13)


def _state(r, name):
    return np.asarray(r["input_" + name])


def _first_sonine_heat(r, d=3):
    """D'' and L with d_i'' = l_i = lambda_i = 0 (GMD06 (2.12)-(2.13))."""
    mu = _state(r, "mass_ratio")
    m2, n, T = _state(r, "m2"), _state(r, "n"), _state(r, "T")
    m1 = mu * m2
    sig2 = _state(r, "sigma2")
    sig12 = 0.5 * (_state(r, "size_ratio") * sig2 + sig2)
    v0 = np.sqrt(2 * T * (m1 + m2) / (m1 * m2))
    nu0 = np.sqrt(np.pi) * n * sig12 ** (d - 1) * v0
    mu12, mu21 = m1 / (m1 + m2), m2 / (m1 + m2)
    g1, g2 = np.asarray(r["gamma1"]), np.asarray(r["gamma2"])
    fac = (d + 2) / 2 * (g1 / mu12 - g2 / mu21)
    dpp = n / ((m1 + m2) * nu0) * fac * np.asarray(r["D_star"])
    L = T / ((m1 + m2) * nu0) * fac * np.asarray(r["Dp_star"])
    return dpp, L, nu0, m1


@pytest.mark.parametrize("d", [3, 2])
def test_general_conditions_reduce_to_4_13_4_15(d):
    """With d_i'' = l_i = lambda_i = 0 the violations of (4.10) and (4.12) are P and R."""
    mu, om, x1, a11, a22, a12 = _random(30)
    r = granmix.evaluate(mu, om, x1, a11, a22, a12, m2=1.3, sigma2=0.7, n=2.0, T=0.6, dimension=d)
    dpp, L, nu0, m1 = _first_sonine_heat(r, d)
    m2, n, T = 1.3, 2.0, 0.6
    D, Dp, Dpr = (np.asarray(r[k]) for k in ("D", "Dp", "Dprime"))
    first = Coefficients(D, Dp, Dpr, dpp, L)  # the first-Sonine heat flux
    m, u = mixture(mu, om, x1, a11, a22, a12, d), Units(m2, 0.7, n, T)
    P = onsager_dufour_violation(first, m, u, d)
    np.testing.assert_allclose(P, r["P"], rtol=1e-10, atol=1e-14)
    cp = pressure_coefficient_cp(first, m, u)
    np.testing.assert_allclose(cp * nu0, r["Q"], rtol=1e-10, atol=1e-14)
    cpp = pressure_coefficient_cp_prime(first, cp, m, u, d)
    R = 2 / (d + 2) * (m1 + m2) * nu0 / T * cpp
    np.testing.assert_allclose(R, r["R"], rtol=1e-9, atol=1e-14)
    # the printed (4.15) is a different function of the state (erratum E7)
    printed = onsager_r_printed(mu, np.asarray(r["gamma1"]), np.asarray(r["gamma2"]), np.asarray(r["Q"]))
    assert np.max(np.abs(printed - R)) > 1e-3


def test_reciprocal_relation_L12_equals_L21_always():
    mu, om, x1, a11, a22, a12 = _random(25)
    for cum in (False, True):
        r = granmix.evaluate(mu, om, x1, a11, a22, a12, m2=0.8, sigma2=1.2, cumulants=cum)
        c = onsager_coefficients(r)
        # the same from the two evaluations, by hand
        swapped = granmix.evaluate(1 / mu, 1 / om, 1 - x1, a22, a11, a12, m2=0.8 * mu, sigma2=1.2 * om, cumulants=cum)
        same = phenomenological_coefficients(r, swapped)
        for k in c:
            np.testing.assert_array_equal(c[k], same[k])
        np.testing.assert_allclose(c["L12"], c["L21"], rtol=1e-10)
        np.testing.assert_allclose(c["Lq2"], -c["Lq1"], rtol=1e-9, atol=1e-14)


def test_full_violation_of_cp_prime_for_one_component_gas_is_mu_bar():
    """Second Sonine: a single granular gas has mu_bar = T L_p != 0 (GMD06 (2.21)-(2.23)),
    so C_p' = L_p and R_full = (2/5) 2 m nu0 mu_bar/T^2 (here with the (2.23) value)."""
    alpha = np.array([0.5, 0.7, 0.9])
    m, s, n, T = 1.5, 0.8, 1.1, 0.9
    r = granmix.evaluate(1.0, 1.0, 0.35, alpha=alpha, m2=m, sigma2=s, n=n, T=T, cumulants=False)
    zeta = 5 / 12 * (1 - alpha**2)
    nu_k = (1 + alpha) / 3 * (1 + 33 / 16 * (1 - alpha))
    mubar = T / n * cc.kappa_pure(m, s, T) * 2 * zeta * (2 / 3) / (nu_k - 2 * zeta) / (2 * nu_k - 3 * zeta)
    nu0 = np.sqrt(np.pi) * n * s**2 * np.sqrt(2 * T * 2 * m / m**2)
    np.testing.assert_allclose(r["R_full"], 2 / 5 * 2 * m * nu0 * mubar / T**2, rtol=1e-11)
    np.testing.assert_allclose(r["P_full"], 0.0, atol=1e-13)


def test_r_matches_printed_form_only_where_it_should():
    # mechanically equivalent species: both vanish; generic: they differ by (1 - mu)(1+mu)/mu Q
    q = 0.37
    for mu, g1, g2 in ((2.0, 1.2, 0.9), (0.3, 0.8, 1.05)):
        diff = onsager_r_printed(mu, g1, g2, q) - onsager_r(mu, g1, g2, q)
        assert diff == pytest.approx((1 + mu) / mu * (1 - mu) * q, rel=1e-14)
