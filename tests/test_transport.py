"""Transport coefficients against the limits GMD06 states, classical results and an
independent mpmath transcription of the paper (tests/reference/seed_appendix.py)."""

import math

import benchmark_domain
import numpy as np
import pytest

import granmix
from granmix.theory.transport import HeatSources, SpeciesMatrix, heat_flux_matrix, heat_flux_solve
from reference import chapman_cowling as cc
from reference.seed_appendix import coefficients as seed_coefficients
from reference.seed_appendix import explicit_sonine

RNG = np.random.default_rng(20061)


def ev(*args, **kw):
    kw.setdefault("cumulants", False)
    return granmix.evaluate(*args, **kw)


def random_mixtures(k, rng, elastic=False):
    mu = 10 ** rng.uniform(-1.5, 1.5, k)
    om = 10 ** rng.uniform(-0.6, 0.6, k)
    x1 = rng.uniform(0.03, 0.97, k)
    if elastic:
        return mu, om, x1
    a11, a22, a12 = rng.uniform(0.4, 1.0, (3, k))
    return mu, om, x1, a11, a22, a12


# ---------------------------------------------------------------------------- elastic limit


def test_elastic_limit_2_11e_and_chapman_cowling():
    mu, om, x1 = random_mixtures(30, RNG, elastic=True)
    m2, s2, n, T = 1.7, 0.6, 0.9, 2.3
    r = ev(mu, om, x1, alpha=1.0, m2=m2, sigma2=s2, n=n, T=T)
    assert np.all(r["status"].values == 0)
    mu12, mu21 = mu / (1 + mu), 1 / (1 + mu)
    delta = x1 / (1 - x1)
    D_e = 3 / 8 * (1 + delta) / (1 - mu12 * (1 - delta))  # (2.11e)
    np.testing.assert_allclose(r["D_star"], D_e, rtol=1e-13)
    np.testing.assert_allclose(r["Dp_star"], x1 * (1 - mu) / (1 + mu * delta) * D_e, rtol=1e-13)
    np.testing.assert_allclose(r["Dprime_star"], 0.0, atol=1e-15)
    np.testing.assert_allclose(r["Dprime"], 0.0, atol=1e-15)
    m1, s1 = mu * m2, om * s2
    # D = n [D12]_1 (the paper's D is defined by j1 = -(m1 m2 n/rho) D grad x1)
    np.testing.assert_allclose(r["D"], n * cc.diffusion_first(m1, m2, s1, s2, n, T), rtol=1e-13)
    np.testing.assert_allclose(r["eta"], cc.eta_mixture(m1, m2, s1, s2, x1, T), rtol=1e-12)
    np.testing.assert_allclose(r["kappa"], cc.kappa_mixture(m1, m2, s1, s2, x1, T), rtol=1e-12)
    np.testing.assert_allclose(r["L_p"], 0.0, atol=1e-13 * np.max(np.abs(r["L"].values)))
    np.testing.assert_allclose(r["Lp_star"], 0.0, atol=1e-13)
    for k in ("P", "Q", "R"):
        np.testing.assert_allclose(r[k], 0.0, atol=1e-14)


# ------------------------------------------------------------ mechanically equivalent species


@pytest.mark.parametrize("alpha", [1.0, 0.9, 0.7, 0.5, 0.2])
def test_mechanically_equivalent_species_reduce_to_one_component_gas(alpha):
    x1 = np.array([0.05, 0.3, 0.5, 0.8])
    m, s, n, T = 2.0, 0.5, 1.3, 0.7
    r = ev(1.0, 1.0, x1, alpha=alpha, m2=m, sigma2=s, n=n, T=T)
    np.testing.assert_allclose(r["gamma"], 1.0, atol=1e-14)
    kap0 = cc.kappa_pure(m, s, T)
    eta0 = cc.eta_pure(m, s, T)
    lam_scale = float(np.max(np.abs(r["kappa"].values)))
    np.testing.assert_allclose(r["Dpp"] * T**2, 0.0, atol=1e-13 * lam_scale)
    np.testing.assert_allclose(r["kappa_T"], 0.0, atol=1e-12)
    np.testing.assert_allclose(r["Dp_star"], 0.0, atol=1e-15)
    # GMD06 (2.21)-(2.25) with c = 0, units corrected (erratum E3): BDKS units nu_B = nT/eta_0
    zeta = 5 / 12 * (1 - alpha**2)
    nu_k = (1 + alpha) / 3 * (1 + 33 / 16 * (1 - alpha))
    kbar = kap0 * (2 / 3) / (nu_k - 2 * zeta)  # (2.22): 25/32 sqrt(T/(pi m))/sigma^2 = (2/3) kappa_0
    mubar = T / n * kap0 * 2 * zeta * (2 / 3) / (nu_k - 2 * zeta) / (2 * nu_k - 3 * zeta)  # (2.23)
    np.testing.assert_allclose(r["kappa"] + n * r["L_p"], kbar, rtol=1e-12)
    np.testing.assert_allclose(T * r["L_p"], mubar, rtol=1e-12, atol=1e-15 * kap0)
    nu_eta = (3 - alpha) * (1 + alpha) / 4
    np.testing.assert_allclose(r["eta"], eta0 / (nu_eta - zeta / 2), rtol=1e-12)
    # the one-component mass diffusion is self-diffusion: D = n D_11 / (1 - zeta/(2 nu_D))...
    for k in ("P", "Q", "R"):
        np.testing.assert_allclose(r[k], 0.0, atol=1e-13)


# ----------------------------------------------------------------------------- symmetries


SYMMETRIC = ("D", "L", "lambda", "eta", "kappa", "L_p")
ANTISYMMETRIC = ("Dp", "Dprime", "Dpp", "kappa_T")


@pytest.mark.parametrize("cumulants", [False, True])
@pytest.mark.parametrize("d", [3, 2])
def test_relabelling_symmetries_of_dimensional_coefficients(cumulants, d):
    """GMD06 after (2.11a) and after (2.14): D, L, lambda symmetric; D_p, D', D'' antisymmetric
    (with kappa, L_p, eta symmetric and kappa_T antisymmetric, from (2.17)-(2.20))."""
    mu, om, x1, a11, a22, a12 = random_mixtures(25, RNG)
    m2, s2 = 1.3, 0.8
    r = ev(mu, om, x1, a11, a22, a12, m2=m2, sigma2=s2, cumulants=cumulants, dimension=d)
    # the same physical mixture with the labels exchanged
    s = ev(1 / mu, 1 / om, 1 - x1, a22, a11, a12, m2=mu * m2, sigma2=om * s2, cumulants=cumulants, dimension=d)
    for k in SYMMETRIC:
        np.testing.assert_allclose(s[k], r[k], rtol=1e-9, err_msg=k)
    for k in ANTISYMMETRIC:
        np.testing.assert_allclose(s[k], -r[k], rtol=1e-9, atol=1e-14, err_msg=k)


# ------------------------------------------------------------- independent mpmath transcription


SEED_KEYS = ("gamma", "gamma1", "gamma2", "zeta_star", "nu_star", "D_star", "Dp_star", "Dprime_star",
             "dzeta_dx1", "D", "Dp", "Dprime", "Dpp", "L", "lambda", "eta", "kappa", "kappa_T", "L_p",
             "eta_star", "Dpp_star", "L_star", "lambda_star", "Lp_star")


@pytest.mark.parametrize("point", range(6))
def test_against_mpmath_transcription_of_the_paper(point):
    rng = np.random.default_rng(100 + point)
    mu = float(10 ** rng.uniform(-1.3, 1.3))
    om = float(10 ** rng.uniform(-0.5, 0.5))
    x1 = float(rng.uniform(0.05, 0.95))
    a11, a22, a12 = (float(v) for v in rng.uniform(0.5, 1.0, 3))
    units = dict(m2=float(rng.uniform(0.5, 2)), sigma2=float(rng.uniform(0.5, 2)),
                 n=float(rng.uniform(0.5, 2)), T=float(rng.uniform(0.5, 2)))
    ref = seed_coefficients(mu, om, x1, a11, a22, a12, **units)
    r = ev(mu, om, x1, a11, a22, a12, **units)
    assert int(r["status"]) & granmix.status.GAMMA_UNSOLVED == 0
    for k in SEED_KEYS:
        assert math.isclose(float(r[k]), float(ref[k]), rel_tol=1e-10, abs_tol=1e-14), (k, float(r[k]), float(ref[k]))


def test_heat_flux_solve_matches_explicit_forms_and_dense_solve():
    """Block elimination = numpy dense solve of (A3) = the explicit forms (A18)-(A21)."""
    rng = np.random.default_rng(7)
    for _ in range(20):
        nu11, nu22 = rng.uniform(0.5, 3.0, 2)
        nu12, nu21 = rng.uniform(-0.8, 0.3, 2)
        z, dz = rng.uniform(0.0, 0.5), rng.uniform(-0.5, 0.5)
        Y = rng.normal(size=6)
        nu = SpeciesMatrix(nu11, nu12, nu21, nu22)
        blk = np.array(heat_flux_solve(nu, z, dz, HeatSources(*Y))[:6])
        dense = np.linalg.solve(heat_flux_matrix(nu, z, dz), Y)
        np.testing.assert_allclose(blk, dense, rtol=1e-11, atol=1e-13)
        d1, l1, la1 = explicit_sonine(nu11, nu12, nu21, nu22, z, dz, Y)
        np.testing.assert_allclose(blk[[0, 2, 4]], [float(d1), float(l1), float(la1)], rtol=1e-11, atol=1e-13)
        # species 2 by the 1 <-> 2 interchange of the explicit forms
        Ys = [Y[1], Y[0], Y[3], Y[2], Y[5], Y[4]]
        d2, l2, la2 = explicit_sonine(nu22, nu21, nu12, nu11, z, dz, Ys)
        np.testing.assert_allclose(blk[[1, 3, 5]], [float(d2), float(l2), float(la2)], rtol=1e-11, atol=1e-13)


def test_explicit_forms_on_physical_states():
    ref = seed_coefficients(4.0, 1.0, 0.2, 0.9, 0.9, 0.9)
    X = ref["X"]
    z, dz = ref["zeta_star"], ref["dzeta_dx1"]
    d1, l1, la1 = explicit_sonine(ref["nu11"], ref["nu12"], ref["nu21"], ref["nu22"], z, dz, ref["Y"])
    for a, b in ((d1, X[0]), (l1, X[2]), (la1, X[4])):
        assert abs(float(a - b)) < 1e-30 * max(1.0, abs(float(b)))


def test_heat_flux_solve_broadcasts():
    nu = np.linspace(1, 2, 5)
    out = heat_flux_solve(SpeciesMatrix(nu, -0.1, -0.2, nu[::-1]), 0.1, 0.05,
                          HeatSources(1.0, 0.0, 0.0, 0.0, -1.0, -1.0))
    assert all(np.shape(o) == (5,) for o in out)


@pytest.mark.parametrize("d", [2, 3])
def test_collision_frequencies_with_shared_roots_equal_the_pair_functions(d):
    """collision_frequencies (what the kernel evaluates: one t = theta1/theta2, the pair (2, 1)
    from the same roots) against the pair functions it rewrites, over the benchmark's extreme
    domain with non-zero cumulants.  Frequencies whose brackets cancel (e.g. 2 - 3wu) are
    compared at the scale of the point's frequencies, where rounding is what it is."""
    from granmix.theory import collision as C
    from granmix.theory.hcs import hcs_pair
    from granmix.theory.parameters import mixture, swapped

    rng = np.random.default_rng(12)
    n = 2000
    mu, om, x1, a11, a22, a12 = benchmark_domain.draw(rng, n)
    gamma = 10 ** rng.uniform(-2, 2, n)
    c1, c2 = rng.uniform(-0.3, 0.3, (2, n))
    m = mixture(mu, om, x1, a11, a22, a12, d)
    p = hcs_pair(m, gamma, c1, c2)
    q = swapped(p)
    want = np.array([C.mass_collision_frequency(p, d), C.heat_frequency_self(p, d), C.heat_frequency_cross(p, d),
                     C.heat_frequency_cross(q, d), C.heat_frequency_self(q, d), C.heat_mass_coupling(p, d),
                     C.heat_mass_coupling(q, d), C.viscosity_frequency_self(p, d), C.viscosity_frequency_cross(p, d),
                     C.viscosity_frequency_cross(q, d), C.viscosity_frequency_self(q, d)])
    got = np.array(C.collision_frequencies(m, gamma, c1, c2, d))
    scale = np.abs(want).max(axis=0)
    assert np.all(np.abs(got - want) <= 1e-12 * scale)
    well = np.array([0, 1, 4, 7, 10])  # nu*, nu_ii, lambda_ii: no cancelling bracket
    np.testing.assert_allclose(got[well], want[well], rtol=1e-13)
    # and the record the kernel stage returns is this function's
    from granmix.theory.kernel import collision_stage
    from granmix.theory.records import HCSState

    h = HCSState(gamma[0], 1.0, 1.0, 0.1, c1[0], c2[0], 0.0, 0.0, 0.0, 0.0, 0.0, 0.0)
    mi = mixture(mu[0], om[0], x1[0], a11[0], a22[0], a12[0], d)
    assert tuple(collision_stage(mi, h, d)) == tuple(C.collision_frequencies(mi, gamma[0], c1[0], c2[0], d))
