"""Linear stability of the HCS (GMD06 Sec. V)."""

import numpy as np
import pytest

import granmix
from granmix.analyses.stability import (
    characteristic_coefficients,
    hydro_coefficients,
    hydrodynamic_matrices,
    longitudinal_matrix_entries,
    longitudinal_modes,
    max_stable_box,
    transverse_mode,
)

RNG = np.random.default_rng(55)


def _states(k=12, d=3, cumulants=False):
    mu = 10 ** RNG.uniform(-1, 1, k)
    om = 10 ** RNG.uniform(-0.4, 0.4, k)
    x1 = RNG.uniform(0.1, 0.9, k)
    a = RNG.uniform(0.6, 0.98, (3, k))
    return granmix.evaluate(mu, om, x1, *a, dimension=d, cumulants=cumulants)


def _args(r):
    return hydro_coefficients(r)


@pytest.mark.parametrize("d", [3, 2])
def test_k0_modes_5_14(d):
    r = _states(d=d)
    s, _ = longitudinal_modes(r, [0.0])
    z = np.asarray(r["zeta_star"])
    expected = np.sort(np.stack([np.zeros_like(z), np.zeros_like(z), -z / 2, z / 2], axis=-1), axis=-1)
    np.testing.assert_allclose(np.sort(s[:, 0, :].real, axis=-1), expected, atol=1e-12)
    np.testing.assert_allclose(s[:, 0, :].imag, 0.0, atol=1e-12)


def test_characteristic_polynomial_matches_eigenvalues():
    r = _states()
    M0, M1, M2 = hydrodynamic_matrices(_args(r))
    ent = longitudinal_matrix_entries(_args(r), 3)
    for k in (0.05, 0.3, 1.0, 2.5):
        M = M0 + 1j * k * M1 + k**2 * M2
        coeffs = characteristic_coefficients(k, ent)
        for i in range(M.shape[0]):
            poly = np.poly(np.linalg.eigvals(M[i]))
            np.testing.assert_allclose(poly[1:].real, [c[i] for c in coeffs], rtol=1e-9, atol=1e-12)
            np.testing.assert_allclose(poly[1:].imag, 0.0, atol=1e-10)


@pytest.mark.parametrize("cumulants", [False, True])
def test_critical_wavenumbers_by_eigenvalues(cumulants):
    r = _states(cumulants=cumulants)
    kpar = np.asarray(r["k_par_c"])
    kperp = np.asarray(r["k_perp_c"])
    z, eta = np.asarray(r["zeta_star"]), np.asarray(r["eta_star"])
    np.testing.assert_allclose(transverse_mode(kperp, z, eta), 0.0, atol=1e-14)
    M0, M1, M2 = hydrodynamic_matrices(_args(r))
    for i in range(len(kpar)):
        def growth(k):
            return np.max(np.linalg.eigvals(M0[i] + 1j * k * M1[i] + k**2 * M2[i]).real)
        assert growth(kpar[i] * (1 - 1e-6)) > 0
        assert growth(kpar[i] * (1 + 1e-6)) < 0
        assert all(growth(k) < 0 for k in kpar[i] * np.array([1.01, 1.5, 3, 10, 30]))


def test_longitudinal_threshold_below_transverse_one_for_the_papers_states():
    """GMD06 Sec. V: the longitudinal threshold lies below k_perp^c (x1 = 0.2, omega = 1)."""
    alpha = np.linspace(0.5, 0.99, 15)
    for mu in (0.5, 1.0, 2.0, 4.0):
        r = granmix.evaluate(mu, 1.0, 0.2, alpha=alpha)
        assert np.all(np.asarray(r["k_par_c"]) < np.asarray(r["k_perp_c"])), mu


def test_modes_are_continuous_in_k():
    r = granmix.evaluate(4.0, 1.0, 0.2, alpha=0.9)
    k = np.linspace(0.0, 3.0, 601)
    s, v = longitudinal_modes(r, k)
    jumps = np.abs(np.diff(s, axis=0))
    assert np.max(jumps) < 0.05  # dk = 0.005; rates vary at most ~ 10 |dk|
    # GMD06: "at sufficiently large k a pair of real modes become equal and become a complex
    # conjugate pair, like a sound mode" -- all real at k = 0.05, a conjugate pair at k = 0.5
    assert np.all(np.abs(s[10].imag) < 1e-12)
    assert np.sum(np.abs(s[100].imag) > 0.1) == 2
    # eigenvectors solve the eigenproblem
    M0, M1, M2 = hydrodynamic_matrices(_args(r))
    kk = k[300]
    M = M0 + 1j * kk * M1 + kk**2 * M2
    np.testing.assert_allclose(M @ v[300], v[300] * s[300], atol=1e-10)


def test_elastic_system_is_stable_and_box_is_unbounded():
    r = granmix.evaluate(4.0, 1.0, 0.2, alpha=1.0)
    assert float(r["k_par_c"]) == 0.0 and float(r["k_perp_c"]) == 0.0
    ratio, L = max_stable_box(r)
    assert np.isinf(ratio)


def test_max_stable_box_in_physical_units():
    r = granmix.evaluate(2.0, 1.5, 0.3, alpha=0.8, sigma2=2e-3, n=1e6)
    ratio, L = max_stable_box(r)
    kc = max(float(r["k_perp_c"]), float(r["k_par_c"]))
    sig12 = 0.5 * (1.5 * 2e-3 + 2e-3)
    l_H = 1 / (np.sqrt(np.pi) * 1e6 * sig12**2)
    assert float(L) == pytest.approx(2 * np.pi * l_H / kc, rel=1e-14)


def test_characteristic_polynomial_in_K_equals_the_matrix_coefficients():
    """characteristic_polynomial (the coefficients expanded in K = k^2, what the k_par_c search
    evaluates) against characteristic_coefficients from the matrix entries evaluated in extended
    precision, at random entries and wave numbers over six decades: no less accurate than the
    matrix form in double precision (up to a floor at the scale of the terms; at the worst
    points 10^3 times more accurate, the cancellations of the minors being done once, exactly,
    in the expansion)."""
    from granmix.analyses.kernel import characteristic_polynomial
    from granmix.analyses.stability import LongitudinalEntries

    rng = np.random.default_rng(5)
    n = 4000
    e = LongitudinalEntries(*(rng.normal(0, 1, n) * 10 ** rng.uniform(-2, 2, n) for _ in range(15)))
    k = 10 ** rng.uniform(-3, 3, n)
    P = characteristic_polynomial(e)
    K = k * k
    got = (K * P.t1, P.b0 + K * (P.b1 + K * P.b2), K * (P.d1 + K * (P.d2 + K * P.d3)),
           K * K * (P.c0 + K * (P.c1 + K * P.c2)))
    L = np.longdouble
    exact = characteristic_coefficients(k.astype(L), LongitudinalEntries(*(np.asarray(v, dtype=L) for v in e)))
    matrix = characteristic_coefficients(k, e)
    size = characteristic_coefficients(k, LongitudinalEntries(*(np.abs(v) for v in e)))  # scale of the terms
    for g, x, m, s in zip(got, exact, matrix, size):
        x = x.astype(float)
        assert np.all(np.abs(g - x) <= 2.0 * np.abs(m - x) + 1e-11 * np.abs(s))
        assert np.median(np.abs(g - x)) <= np.median(np.abs(m - x))
