"""Homogeneous cooling state: temperature ratio, cooling rate, cumulants, x1-derivatives."""

import benchmark_domain
import numpy as np
import pytest

import granmix
from granmix.theory.hcs import (
    one_component_cumulant,
    partial_cooling_rates,
    quasielastic_temperature_ratio,
    species_temperature_ratios,
)
from granmix.theory.parameters import mixture


def ev(*args, **kw):
    kw.setdefault("cumulants", False)
    return granmix.evaluate(*args, **kw)


@pytest.mark.parametrize("d", [2, 3])
@pytest.mark.parametrize("cumulants", [False, True])
def test_mechanically_equivalent_species_are_one_gas(d, cumulants):
    alpha = np.array([0.2, 0.5, 0.8, 0.95])
    r = ev(1.0, 1.0, np.array([[0.1], [0.5], [0.9]]), alpha=alpha, dimension=d, cumulants=cumulants)
    np.testing.assert_allclose(r["gamma"], 1.0, rtol=0, atol=1e-13)
    c = one_component_cumulant(alpha, d) if cumulants else 0.0
    # one-component (Brey et al. 1998, d dimensions): zeta = (d+2)/(4d) (1-a^2)(1+3c/32) nu_B,
    # nu_B = n T/eta_0, eta_0 = (d+2)/8 Gamma(d/2) pi^(-(d-1)/2) sqrt(mT)/sigma^(d-1).
    # With m = 1, sigma = 1, n = 1, T = 1: nu0 = sqrt(pi) * v0, v0 = 2.
    from math import gamma as G, pi

    eta0 = (d + 2) / 8 * G(d / 2) * pi ** (-(d - 1) / 2)
    nu_B = 1.0 / eta0
    nu0 = np.sqrt(pi) * 2.0
    expected = (d + 2) / (4 * d) * (1 - alpha**2) * (1 + 3 * c / 32) * nu_B / nu0
    np.testing.assert_allclose(r["zeta_star"], np.broadcast_to(expected, r["zeta_star"].shape), rtol=1e-13)
    np.testing.assert_allclose(r["c1"], np.broadcast_to(c, r["c1"].shape), rtol=1e-12, atol=1e-15)
    np.testing.assert_allclose(r["c2"], np.broadcast_to(c, r["c2"].shape), rtol=1e-12, atol=1e-15)


def test_one_component_zeta_matches_seed_2_25():
    # GMD06 (2.25) with c = 0 in units of nu_B = nT/eta_0 = (8/5) nu0 (d = 3)
    alpha = np.linspace(0.1, 1.0, 10)
    r = ev(1.0, 1.0, 0.3, alpha=alpha)
    np.testing.assert_allclose(r["zeta_star"] * 5 / 8, 5 / 12 * (1 - alpha**2), rtol=1e-13, atol=1e-16)


@pytest.mark.parametrize("d", [2, 3])
def test_elastic_limit(d):
    rng = np.random.default_rng(1)
    mu = 10 ** rng.uniform(-2, 2, 20)
    om = 10 ** rng.uniform(-0.8, 0.8, 20)
    x1 = rng.uniform(0.01, 0.99, 20)
    for cum in (False, True):
        r = ev(mu, om, x1, alpha=1.0, dimension=d, cumulants=cum)
        np.testing.assert_allclose(r["gamma"], 1.0, atol=1e-13)
        np.testing.assert_allclose(r["zeta_star"], 0.0, atol=1e-14)
        np.testing.assert_allclose(r["c1"], 0.0, atol=1e-14)
        np.testing.assert_allclose(r["dgamma_dx1"], 0.0, atol=1e-12)


@pytest.mark.parametrize("d", [2, 3])
def test_relabelling_inverts_gamma(d):
    rng = np.random.default_rng(2)
    k = 25
    mu, om, x1 = 10 ** rng.uniform(-2, 2, k), 10 ** rng.uniform(-0.7, 0.7, k), rng.uniform(0.02, 0.98, k)
    a11, a22, a12 = rng.uniform(0.3, 1, (3, k))
    for cum in (False, True):
        r = ev(mu, om, x1, a11, a22, a12, dimension=d, cumulants=cum)
        s = ev(1 / mu, 1 / om, 1 - x1, a22, a11, a12, dimension=d, cumulants=cum)
        np.testing.assert_allclose(r["gamma"] * s["gamma"], 1.0, rtol=1e-12)
        np.testing.assert_allclose(r["zeta_star"], s["zeta_star"], rtol=1e-12)
        np.testing.assert_allclose(r["c1"], s["c2"], rtol=1e-10, atol=1e-14)


@pytest.mark.parametrize("d", [2, 3])
def test_quasielastic_temperature_ratio_a02(d):
    """(gamma - 1) = GMD06 (A3) * eps + O(eps^2): the error must shrink like eps^2."""
    rng = np.random.default_rng(3)
    k = 10
    mu, om, x1 = 10 ** rng.uniform(-1.5, 1.5, k), 10 ** rng.uniform(-0.5, 0.5, k), rng.uniform(0.05, 0.95, k)
    w = rng.uniform(0.2, 1.0, (3, k))  # relative inelasticities of 11, 22, 12
    errs = []
    for eps in (1e-3, 1e-4):
        a11, a22, a12 = 1 - eps * w
        g = ev(mu, om, x1, a11, a22, a12, dimension=d)["gamma"].values
        qe = quasielastic_temperature_ratio(mixture(mu, om, x1, a11, a22, a12, d))
        # the O(eps) correction must not vanish (here |gamma - 1|/eps >= 0.19), or the eps^2 test below is empty
        assert np.all(np.abs(qe - 1) > 0.01 * eps), (qe - 1) / eps
        errs.append(np.abs(g - qe))
    ratio = errs[1] / errs[0]
    assert np.all(ratio < 0.02), ratio  # eps^2 scaling gives 0.01
    # and the linear coefficient itself is resolved: relative error of (gamma-1) ~ eps
    a11, a22, a12 = 1 - 1e-5 * w
    g = ev(mu, om, x1, a11, a22, a12, dimension=d)["gamma"].values
    qe = quasielastic_temperature_ratio(mixture(mu, om, x1, a11, a22, a12, d))
    np.testing.assert_allclose(g - 1, qe - 1, rtol=1e-3)


@pytest.mark.parametrize("cumulants", [False, True])
def test_x1_derivatives_are_exact(cumulants):
    """Implicit (complex-step) derivatives vs. a high-order finite difference of the solution."""
    args = dict(mass_ratio=3.0, size_ratio=1.4, alpha11=0.6, alpha22=0.8, alpha12=0.7, cumulants=cumulants)
    x1, h = 0.3, 1e-3
    xs = x1 + h * np.array([-2, -1, 1, 2])
    r = ev(x1=np.append(xs, x1), **args)
    for name, key in (("zeta_star", "dzeta_dx1"), ("gamma", "dgamma_dx1")):
        f = r[name].values
        fd = (f[0] - 8 * f[1] + 8 * f[2] - f[3]) / (12 * h)
        np.testing.assert_allclose(r[key].values[-1], fd, rtol=1e-7)


def test_gamma_solves_the_cooling_condition():
    rng = np.random.default_rng(4)
    k = 200
    mu, om, x1, a11, a22, a12 = benchmark_domain.draw(rng, k)
    r = ev(mu, om, x1, a11, a22, a12)
    z1, z2 = partial_cooling_rates(mixture(mu, om, x1, a11, a22, a12, 3), r["gamma"].values, 0.0, 0.0, 3)
    assert np.all(np.abs(z1 - z2) <= 1e-11 * (np.abs(z1) + np.abs(z2)) + 1e-15)
    g1, g2 = species_temperature_ratios(r["gamma"].values, x1)
    np.testing.assert_allclose(x1 * g1 + (1 - x1) * g2, 1.0, rtol=1e-14)


def _grid():
    mu = np.logspace(-3, 3, 13)
    om = np.logspace(-1, 1, 7)
    x1 = np.array([1e-4, 0.01, 0.2, 0.5, 0.8, 0.99, 1 - 1e-4])
    a = np.array([0.05, 0.3, 0.6, 0.9, 1.0])
    return np.meshgrid(mu, om, x1, a, a, a, indexing="ij")


@pytest.mark.parametrize("d", [3, 2])
@pytest.mark.parametrize("cumulants", [False, True])
def test_temperature_ratio_never_fails_on_the_parameter_grid(d, cumulants):
    """Issue 2: zero solver failures over mu in [1e-3, 1e3], omega in [0.1, 10],
    x1 in [1e-4, 1-1e-4], alpha_ij in [0.05, 1] (13*7*7*125 = 79625 points)."""
    mu, om, x1, a11, a22, a12 = _grid()
    r = ev(mu, om, x1, a11, a22, a12, dimension=d, cumulants=cumulants)
    code = r["status"].values
    assert not np.any(code & granmix.status.GAMMA_UNSOLVED)
    assert np.all(np.isfinite(r["gamma"].values))
    c1 = r["c1"].values if cumulants else 0.0
    c2 = r["c2"].values if cumulants else 0.0
    z1, z2 = partial_cooling_rates(mixture(mu, om, x1, a11, a22, a12, d), r["gamma"].values, c1, c2, d)
    # reduced rates are O(1); at alpha = 1 both vanish, hence the absolute floor
    assert np.all(np.abs(z1 - z2) <= 1e-9 * (np.abs(z1) + np.abs(z2)) + 1e-14)


@pytest.mark.parametrize("d", [2, 3])
def test_balance_with_shared_roots_equals_the_pair_formulas(d):
    """hcs_balance (the form the solver iterates on: one variable t, shared roots) against the
    pair functions it rewrites (cooling_rate_self/cross with cumulant_coefficients), over the
    benchmark's extreme domain, in real and dual arithmetic (the x1- and gamma-derivatives)."""
    from granmix._dual import Dual
    from granmix.theory.hcs import cumulants_for_gamma, hcs_balance
    from granmix.theory.parameters import with_x1

    rng = np.random.default_rng(7)
    n = 300
    mu, om, x1, a11, a22, a12 = benchmark_domain.draw(rng, n)
    gamma = 10 ** rng.uniform(-2, 2, n)
    for i in range(n):
        m = mixture(mu[i], om[i], x1[i], a11[i], a22[i], a12[i], d)
        for cum in (False, True):
            b = hcs_balance(m, gamma[i], d, cum)
            c1, c2 = cumulants_for_gamma(m, gamma[i], d) if cum else (0.0, 0.0)
            z1, z2 = partial_cooling_rates(m, gamma[i], c1, c2, d)
            np.testing.assert_allclose([b.zeta1, b.zeta2, b.c1, b.c2], [z1, z2, c1, c2], rtol=1e-12, atol=1e-14)
            scale = max(abs(z1), abs(z2))
            assert np.sign(b.residual) == np.sign(z1 - z2) or abs(z1 - z2) < 1e-13 * scale
            # derivatives: dual numbers against the complex step of the pair formulas
            bd = hcs_balance(with_x1(m, Dual(x1[i], 1.0, 0.0)), Dual(gamma[i], 0.0, 1.0), d, cum)
            h = 1e-30
            for k, (dx, dg) in enumerate(((1j * h, 0.0), (0.0, 1j * h))):
                mc = with_x1(m, x1[i] + dx)
                gc = gamma[i] + dg
                cc = cumulants_for_gamma(mc, gc, d) if cum else (0.0, 0.0)
                zc = partial_cooling_rates(mc, gc, cc[0], cc[1], d)
                got = [getattr(q, "d1" if k == 0 else "d2") for q in (bd.zeta1, bd.zeta2, bd.c1, bd.c2)]
                want = [np.imag(q) / h for q in (*zc, *cc)] if cum else [np.imag(q) / h for q in zc] + [0.0, 0.0]
                np.testing.assert_allclose(got, want, rtol=1e-11, atol=1e-13 * (1 + max(map(abs, want))))


@pytest.mark.parametrize("d", [2, 3])
def test_maxwellian_root_start_is_exact_for_elastic_like_collisions(d):
    """The start of the Maxwellian root iteration (the quadratic with the self part S = 0) is
    the exact root when like collisions are elastic (alpha11 = alpha22 = 1: S vanishes), so the
    iteration stops at its first update even with steptol = 0; and independently of the
    solver, G(gamma) of temperature_ratio_condition vanishes there."""
    from granmix.theory.hcs import temperature_ratio_condition
    from granmix.theory.kernel import _maxwellian_root

    rng = np.random.default_rng(11)
    for _ in range(200):
        mu, om = 10 ** rng.uniform(-3, 3), 10 ** rng.uniform(-1, 1)
        x1, a12 = rng.uniform(1e-4, 1 - 1e-4), rng.uniform(0.05, 0.999)
        m = mixture(mu, om, x1, 1.0, 1.0, a12, d)
        g, ok = _maxwellian_root(m, float(d), 0.0)
        assert ok
        r = ev(mu, om, x1, 1.0, 1.0, a12, dimension=d)
        assert abs(g / float(r["gamma"]) - 1) < 1e-12
        scale = abs(temperature_ratio_condition(m, 2 * g)) + abs(temperature_ratio_condition(m, g / 2))
        assert abs(temperature_ratio_condition(m, g)) < 1e-13 * scale


@pytest.mark.parametrize("d", [2, 3])
def test_maxwellian_root_agrees_with_newton_and_brent(d):
    """The Maxwellian root by Newton on the self part (_maxwellian_root) converges on the
    benchmark domain and equals the root of two independent solvers of the same condition:
    the safeguarded Newton iteration in gamma (dual-number derivative, started at gamma = 1)
    and Brent's method in ln gamma."""
    import math

    from granmix.theory.kernel import _ROOT_STEPTOL, _maxwellian_root, _solve_gamma, _solve_log_gamma

    rng = np.random.default_rng(5)
    for _ in range(300):
        mu, om, x1, a11, a22, a12 = benchmark_domain.draw(rng)
        m = mixture(mu, om, x1, a11, a22, a12, d)
        g, ok = _maxwellian_root(m, float(d), _ROOT_STEPTOL)
        g_newton, ok_newton = _solve_gamma(1.0, m, d, False, _ROOT_STEPTOL, False)
        s_brent, ok_brent = _solve_log_gamma(0.0, 0.25, m, d, False)
        assert ok and ok_newton and ok_brent
        assert abs(g / g_newton - 1) < 1e-13
        assert abs(g / math.exp(s_brent) - 1) < 1e-13


@pytest.mark.parametrize("d", [2, 3])
@pytest.mark.parametrize("steptol", [1e-8, 0.1])
def test_maxwellian_root_block_equals_the_one_point_iteration(d, steptol):
    """The batch kernel computes the Maxwellian roots of a block of points at once, in vector
    instructions (maxwellian_root_block).  Every point must get the root of the one-point
    iteration (_maxwellian_root, the same iteration and found flag; the roots equal to
    rounding, 1e-14: the two are compiled separately, and which bits the shared formula
    functions give depends on what the process compiled before them, docs/performance.md;
    up to 3 ulp seen), and the
    same bits whatever its neighbours, its place in the block and the size of the block
    (blocks cut at several offsets, short blocks); invalid points are skipped (NaN, not
    found); states that stop early (elastic like collisions) or need the fallback (the
    extreme state of the test below, d = 3) are mixed in."""
    from granmix.theory.kernel import ROOT_BLOCK, ROOT_LANE_ROWS, _maxwellian_root, maxwellian_root_block

    rng = np.random.default_rng(23)
    n = 3 * ROOT_BLOCK + 5
    cols = [np.asarray(c, dtype=float) for c in benchmark_domain.draw(rng, n)]
    cols[3][7] = cols[4][7] = 1.0                                      # S = 0: exact start
    for k, v in enumerate((4.78615213e-07, 1.28517848e-02, 4.74102861e-01, 9.40843239e-01, 5.81936651e-02,
                           9.99802435e-01)):
        cols[k][40] = v                                                # Newton on the self part fails (d = 3)
    valid = np.ones(n, dtype=bool)
    valid[[3, 64]] = False
    columns = tuple(cols) + tuple(np.ones(n) for _ in range(4))
    expected = [_maxwellian_root(mixture(*(c[i] for c in cols), d), float(d), steptol) for i in range(n)]
    assert expected[7][1] and (d == 2 or steptol > 1e-8 or not expected[40][1])
    lanes = np.empty((ROOT_LANE_ROWS, ROOT_BLOCK))
    seen = {}
    for offset in (0, 5, 17):
        for start in range(-offset if offset else 0, n, ROOT_BLOCK):
            a = max(start, 0)                                          # a short block at the start
            maxwellian_root_block(columns, valid, a, min(n, start + ROOT_BLOCK), float(d), steptol, lanes)
            for j in range(min(n, start + ROOT_BLOCK) - a):
                i = a + j
                g, ok = lanes[12, j], lanes[13, j] != 0.0
                if not valid[i]:
                    assert np.isnan(g) and not ok
                    continue
                assert ok == expected[i][1], i
                if ok:
                    assert abs(g / expected[i][0] - 1) <= 1e-14, (i, g, expected[i][0])  # a few ulp seen
                seen.setdefault(i, np.float64(g).tobytes())
                assert np.float64(g).tobytes() == seen[i], i               # the same bits in every block


def test_maxwellian_root_fallback_far_outside_the_benchmark_domain():
    """Where Newton on the self part cannot continue (found by a scan of 2x10^6 states with
    mu in [1e-8, 1e8], omega in [1e-3, 1e3], x1 in (0, 1), alpha_ij in [1e-6, 1], d = 2 and 3: it
    stops at 19 of them, all at mu < 1e-5 and alpha12 near 1), the safeguarded Newton
    iteration and Brent take over and the HCS is still solved.  The root is compared with
    Brent's method on G(gamma) = 0: the kernel's final correction uses the t-form of the
    condition (hcs_balance), whose root differs from G's by 8e-13 at this extreme mass ratio
    (t = theta1/theta2 ~ 3e-8)."""
    import math

    from granmix.theory.kernel import _maxwellian_root, _solve_log_gamma

    state = (4.78615213e-07, 1.28517848e-02, 4.74102861e-01, 9.40843239e-01, 5.81936651e-02, 9.99802435e-01)
    m = mixture(*state, 3)
    assert not _maxwellian_root(m, 3.0, 1e-8)[1]          # the fallback is what is tested here
    r = ev(*state)
    assert int(r["status"]) & granmix.status.GAMMA_UNSOLVED == 0
    s, ok = _solve_log_gamma(0.0, 0.25, m, 3, False)
    assert ok and abs(float(r["gamma"]) / math.exp(s) - 1) < 1e-11


@pytest.mark.parametrize("d", [3, 2])
def test_other_roots_of_the_cumulant_condition_lie_outside_the_first_sonine_range(d):
    """About 0.1 % of the benchmark domain (mostly x1 < 0.01 or > 0.99) has three roots of
    zeta1* = zeta2* with the cumulants solved at each gamma.  The kernel's root is the one
    next to the Maxwellian root, it has the smallest max|a2| (a2 = c/2) of them, and at every
    other root max|a2| exceeds SONINE_COEFFICIENT_MAX = 0.5, where the first-Sonine truncation
    itself is untrusted: the other roots are artefacts of the truncation, not other states.
    Roots are located independently of the solver: sign changes on a grid of 400 values of
    gamma over a factor e^(+-12) around the kernel's root, refined by bisection until the
    residual is below 1e-6 of the bracket's (poles, where the cumulant system is singular, are
    told apart by a residual that does not shrink)."""
    import math

    import numba

    from granmix.theory.hcs import cumulants_for_gamma, hcs_balance
    from granmix.theory.sonine.hcs import SONINE_COEFFICIENT_MAX

    @numba.njit
    def roots_of(P, g0, d, out):
        for i in range(P.shape[1]):
            m = mixture(P[0, i], P[1, i], P[2, i], P[3, i], P[4, i], P[5, i], d)
            prev, g_prev, n = 0.0, 0.0, 0
            for k in range(400):
                g = g0[i] * math.exp(-12.0 + 24.0 * k / 399)
                f = hcs_balance(m, g, d, True).residual
                if not math.isfinite(f):
                    continue
                if k > 0 and prev != 0.0 and (f > 0.0) != (prev > 0.0):
                    a, b, fa, fb = g_prev, g, prev, f
                    for _ in range(80):
                        c = math.sqrt(a * b)
                        fc = hcs_balance(m, c, d, True).residual
                        if (fc > 0.0) == (fa > 0.0):
                            a, fa = c, fc
                        else:
                            b, fb = c, fc
                    if min(abs(fa), abs(fb)) < 1e-6 * max(abs(prev), abs(f)) and n < 4:
                        out[i, n] = a
                        n += 1
                prev, g_prev = f, g

    rng = np.random.default_rng(3)
    P = np.array(benchmark_domain.draw(rng, 30_000))
    r = granmix.evaluate(*P, dimension=d)
    gamma = r["gamma"].values
    gm = granmix.evaluate(*P, dimension=d, cumulants=False)["gamma"].values
    found = np.full((P.shape[1], 4), np.nan)
    roots_of(P, np.where(np.isfinite(gamma), gamma, 1.0), float(d), found)
    multi = np.flatnonzero(np.sum(np.isfinite(found), axis=1) > 1)
    assert len(multi) >= 10                            # the sample does contain such states
    for i in multi:
        m = mixture(*P[:, i], d)
        ws = found[i][np.isfinite(found[i])]
        a2 = np.array([max(abs(c) for c in cumulants_for_gamma(m, w, d)) / 2 for w in ws])
        k = int(np.argmin(np.abs(np.log(ws / gamma[i]))))
        assert abs(ws[k] / gamma[i] - 1) < 1e-9        # the kernel's root is one of them
        assert k == int(np.argmin(np.abs(np.log(ws / gm[i]))))   # the one next to the Maxwellian root
        assert a2[k] == a2.min()
        assert np.all(np.delete(a2, k) > SONINE_COEFFICIENT_MAX)
