"""Tests of the symbolic collision-integral tool tools/derive (sympy, general dimension d).

* exact identities and known closed forms (symbolic d): conservation laws, the
  one-component cooling rate with its (1 + 3c/32) factor, the one-component HCS cumulant
  c(α), BDKS ν_η and ν_κ, elastic Chapman–Cowling η, κ and D_12 (d = 3 and general d);
* the general-d results at d = 2, 3 against a deterministic tensor-grid quadrature of the
  raw weak-form integrals (agreement to ~1e-12) at 3 random points, also without the
  linearization in the cumulants;
* the same against Monte Carlo (2e6 samples, fixed seeds, 5 standard errors), d = 2, 3,
  and the engine itself on random monomials in d = 4 (Monte Carlo).
"""
from __future__ import annotations

import os
import sys
from pathlib import Path

import numpy as np
import pytest

sp = pytest.importorskip("sympy")

TOOLS = Path(__file__).resolve().parents[2] / "tools"
if str(TOOLS) not in sys.path:
    sys.path.insert(0, str(TOOLS))
# always really derive (do not read results from tools/derive/_cache)
os.environ["DERIVE_NO_DISK_CACHE"] = "1"

from derive import check_numeric as cn  # noqa: E402
from derive import engine as E  # noqa: E402
from derive import integrals as I  # noqa: E402

d = I.d
m, T, n, c, al, sg = I.m_i, I.T_i, I.n_i, I.c_i, I.alpha_ii, I.sigma_ii
mi, mj, Ti, Tj, ni, nj, ci, cj = I.m_i, I.m_j, I.T_i, I.T_j, I.n_i, I.n_j, I.c_i, I.c_j
s12, a12 = I.sigma_ij, I.alpha_ij
Kd = E.K(d)

IJ_NAMES = cn.NAMES[:10]
II_NAMES = ("second_moment", "fourth_moment") + cn.NAMES[10:]


def is_zero(expr) -> bool:
    return sp.simplify(sp.gammasimp(expr)) == 0


def num_equal(a, b, npts: int = 4, seed: int = 0, rel: float = 1e-11) -> bool:
    """a == b at random values of all symbols (d also non-integer), to relative ``rel``."""
    rng = np.random.default_rng(seed)
    syms = sorted((sp.sympify(a).free_symbols | sp.sympify(b).free_symbols), key=lambda s_: s_.name)
    for _ in range(npts):
        vals = {s_: sp.Float(rng.uniform(2, 5) if s_ == d else rng.uniform(0.3, 2.0), 30) for s_ in syms}
        va = complex(sp.sympify(a).subs(vals).evalf(30))
        vb = complex(sp.sympify(b).subs(vals).evalf(30))
        if abs(va - vb) > rel * max(abs(va), abs(vb), 1e-300):
            return False
    return True


def swap_ij(expr):
    """Exchange the labels i <-> j."""
    return expr.subs({mi: mj, mj: mi, Ti: Tj, Tj: Ti, ni: nj, nj: ni, ci: cj, cj: ci},
                     simultaneous=True)


# ---------------------------------------------------------------------------------------
# engine basics
# ---------------------------------------------------------------------------------------
def test_engine_elementary_moments():
    b = E.a1 * E.a2 / (E.a1 + E.a2)
    # <1> = K_d b^{-1/2};  <(σ̂·g)²> (with the weight: ∫Θ(σ̂·g)(σ̂·g)³) = K_d b^{-3/2}
    assert is_zero(E.average(sp.Integer(1)) - Kd / sp.sqrt(b))
    assert is_zero(E.average(E.SG ** 2) - Kd / b ** sp.Rational(3, 2))
    # numeric dimension agrees with symbolic d
    for dim in (2, 3, 4):
        e = E.average(E.V1P.sq() * E.V2.sq() - E.V1.sq() ** 2, dim)
        eg = E.average(E.V1P.sq() * E.V2.sq() - E.V1.sq() ** 2).subs(d, dim)
        assert is_zero(e - eg)


def test_engine_pointwise_conservation():
    # momentum and (for w1 + w2 = 1 + α) energy bookkeeping of the collision rule
    w1, w2, alpha = E.w1, E.w2, sp.Symbol("alpha")
    m1, m2 = sp.symbols("m1 m2", positive=True)
    sub = {w1: m2 * (1 + alpha) / (m1 + m2), w2: m1 * (1 + alpha) / (m1 + m2)}
    mom = (m1 * (E.V1P - E.V1) + m2 * (E.V2P - E.V2)) @ E.V1
    assert sp.simplify(mom.subs(sub)) == 0
    dE = m1 * (E.V1P.sq() - E.V1.sq()) + m2 * (E.V2P.sq() - E.V2.sq())
    expected = -(1 - alpha ** 2) * m1 * m2 / (m1 + m2) * E.SG ** 2
    assert sp.simplify((dE - expected).subs(sub)) == 0


def test_engine_rejects_odd_integrand_for_physical_integrals():
    with pytest.raises(ValueError):
        I.collision_integral(E.V1 @ E.SIG, "ij")


# ---------------------------------------------------------------------------------------
# exact identities (symbolic d)
# ---------------------------------------------------------------------------------------
def test_self_momentum_conservation():
    assert I.mass_self_ii() == 0
    assert I.self_ii("mass", linear=False) == 0


def test_cross_momentum_conservation():
    # ∫ m_i V·J_ij[f_iM V, f_j] + ∫ m_j V·J_ji[f_j, f_iM V] = 0
    a = I.first_ij("mass")
    b = swap_ij(I.second_ij("mass"))
    assert is_zero(a + b)


def test_elastic_energy_conservation():
    # n_i T_i ζ_ij + n_j T_j ζ_ji = 0 for α = 1, for any cumulants
    z = I.cooling_rate("ij", linear=False)
    tot = (ni * Ti * z + swap_ij(ni * Ti * z)).subs(a12, 1)
    assert is_zero(tot)


def test_inelastic_energy_loss_maxwellian():
    # Σ energy change = −(1−α²) (m_i m_j/(m_i+m_j))/2 · n_i n_j σ^{d−1} <|σ̂·g|³>
    e_i = mi / 2 * I.second_moment("ij")
    e_j = swap_ij(e_i)
    tot = (e_i + e_j).subs({ci: 0, cj: 0})
    s1, s2 = 2 * Ti / mi, 2 * Tj / mj
    expected = (-(1 - a12 ** 2) * mi * mj / (2 * (mi + mj)) * ni * nj * s12 ** (d - 1)
                * Kd * (s1 + s2) ** sp.Rational(3, 2))
    assert is_zero(tot - expected)


def test_self_from_pair_formula():
    # the 'ii' integrals equal the 'ij' ones with all j-labels set to i
    sub = {mj: m, Tj: T, nj: n, cj: c, s12: sg, a12: al}
    for f in (lambda p: I.second_moment(p), lambda p: I.fourth_moment(p)):
        assert num_equal(f("ij").subs(sub), f("ii"))
    for kind in I.KINDS:
        both = (I.first_ij(kind) + I.second_ij(kind)).subs(sub)
        assert num_equal(both, I.self_ii(kind)), kind


def test_linearization_consistent_with_exact():
    eps = sp.Symbol("eps")
    for pair in ("ij", "ii"):
        ex = I.fourth_moment(pair, linear=False)
        lin = I.fourth_moment(pair, linear=True)
        cs = (ci,) if pair == "ii" else (ci, cj)
        scaled = ex.subs({x: eps * x for x in cs}, simultaneous=True)
        lin_from_ex = scaled.subs(eps, 0) + sp.diff(scaled, eps).subs(eps, 0)
        assert num_equal(lin_from_ex, lin)
        assert not num_equal(ex, lin)   # the exact one really has c_i c_j / c_i^2 terms


# ---------------------------------------------------------------------------------------
# known one-component results (symbolic d)
# ---------------------------------------------------------------------------------------
nu_B = 8 * Kd / (d + 2) * n * sg ** (d - 1) * sp.sqrt(T / m)


def test_one_component_cooling_rate():
    z = I.cooling_rate("ii")
    assert is_zero(z / nu_B - (d + 2) / (4 * d) * (1 - al ** 2) * (1 + 3 * c / 32))
    # same thing: ζ = (2K_d/d)(1−α²)(1 + 3c/32) n σ^{d−1} sqrt(T/m)
    assert is_zero(z - 2 * Kd / d * (1 - al ** 2) * (1 + 3 * c / 32) * n * sg ** (d - 1) * sp.sqrt(T / m))


def test_one_component_cumulant():
    # Σ_j ∫V⁴J = 2(d+2)(T/m)(1 + c/2) Σ_j ∫V²J, linearized in c
    M4, M2 = I.fourth_moment("ii"), I.second_moment("ii")
    eq = (M4 - 2 * (d + 2) * (T / m) * (1 + c / 2) * M2) / (n ** 2 * sg ** (d - 1) * Kd * (T / m) ** sp.Rational(5, 2))
    eq = E.truncate(sp.expand(sp.simplify(eq)), [c])
    sol = sp.solve(eq, c)
    assert len(sol) == 1
    expected = 32 * (1 - al) * (1 - 2 * al ** 2) / (9 + 24 * d + (8 * d - 41) * al + 30 * al ** 2 * (1 - al))
    assert is_zero(sol[0] - expected)
    # d = 3, α = 0.8: c = −0.0251544076 (not the exact root of the nonlinear problem)
    assert float(expected.subs({d: 3, al: sp.Rational(4, 5)})) == pytest.approx(-0.0251544076, abs=1e-10)


def test_one_component_viscosity_frequency_bdks():
    nu_eta = -I.viscosity_self_ii() / ((d - 1) * (d + 2) * n * T ** 2)
    expected = 3 / (4 * d) * (1 - al + 2 * d / 3) * (1 + al) * (1 - c / 64)
    assert is_zero(nu_eta / nu_B - expected)


def test_one_component_heat_frequency_bdks():
    nu_k = -I.heat_self_ii() / (d * (d + 2) * n * T ** 3 / (2 * m))
    expected = (1 + al) / d * ((d - 1) / 2 + sp.Rational(3, 16) * (d + 8) * (1 - al)
                               + (4 + 5 * d - 3 * (4 - d) * al) * c / 1024)
    assert is_zero(nu_k / nu_B - expected)


def test_chapman_cowling_viscosity_and_conductivity():
    nu_eta = -I.viscosity_self_ii() / ((d - 1) * (d + 2) * n * T ** 2)
    eta = (n * T / nu_eta).subs({al: 1, c: 0})          # first Sonine, elastic
    assert is_zero(eta.subs(d, 3) - sp.Rational(5, 16) / sg ** 2 * sp.sqrt(m * T / sp.pi))
    eta0 = (d + 2) / 8 * sp.gamma(d / 2) * sp.pi ** (-(d - 1) / 2) * sg ** (1 - d) * sp.sqrt(m * T)
    assert is_zero(eta - eta0)
    nu_k = -I.heat_self_ii() / (d * (d + 2) * n * T ** 3 / (2 * m))
    kappa = ((d + 2) * n * T / (2 * m * nu_k)).subs({al: 1, c: 0})
    assert is_zero(kappa.subs(d, 3) - sp.Rational(75, 64) / sg ** 2 * sp.sqrt(T / (sp.pi * m)))
    assert is_zero(kappa - d * (d + 2) / (2 * (d - 1)) * eta0 / m)


def test_chapman_cowling_binary_diffusion():
    # ν_D n_1T_1 a_1 d = −∫m_1V·(J_12[a_1 f_1M V, f_2] + J_12[f_1, a_2 f_2M V]), a_2 n_2T_2 = −a_1 n_1T_1
    Tt = sp.Symbol("T", positive=True)
    nuD = -(I.first_ij("mass") - ni * Ti / (nj * Tj) * I.second_ij("mass")) / (d * ni * Ti)
    nuD = nuD.subs({a12: 1, ci: 0, cj: 0, Ti: Tt, Tj: Tt})
    ntot, rho = ni + nj, mi * ni + mj * nj
    D12 = rho * Tt / (ntot * mi * mj * nuD)             # j_1 = −(m_1m_2n²/ρ) D_12 ∇x_1
    expected = sp.Rational(3, 8) / (ntot * s12 ** 2) * sp.sqrt(Tt * (mi + mj) / (2 * sp.pi * mi * mj))
    assert is_zero(D12.subs(d, 3) - expected)
    # general d: D_12 = (d+2)/... equivalently ν_D = (2K_d/d)(1+α)... at α = 1
    nu_expected = (2 * Kd / d) * 2 * (mi * ni + mj * nj) / (mi + mj) * s12 ** (d - 1) * sp.sqrt(2 * Tt / mi + 2 * Tt / mj)
    assert is_zero(nuD - nu_expected)


# ---------------------------------------------------------------------------------------
# general-d results at d = 2, 3 vs deterministic quadrature of the raw integrals
# ---------------------------------------------------------------------------------------
POINT_SEEDS = (11, 12, 13)


@pytest.mark.parametrize("dim", (2, 3))
@pytest.mark.parametrize("seed", POINT_SEEDS)
def test_symbolic_vs_quadrature(dim, seed):
    p = cn.random_point(np.random.default_rng(seed), dim)
    linear = seed != POINT_SEEDS[-1]  # last point: exact (non-linearized) polynomials
    for pair, names in (("ij", IJ_NAMES), ("ii", II_NAMES)):
        q = cn.quad_named(p, pair, names, linear=linear)
        for k in names:
            sym = cn.symbolic_value(k, p, pair, linear=linear, general_d=True)
            scale = abs(q[k]) + 1e-12 * max(abs(v) for v in q.values())
            assert abs(sym - q[k]) <= 1e-10 * scale + 1e-13, (pair, k, sym, q[k])


@pytest.mark.parametrize("dim", (2, 3))
def test_modified_sonine_weight_vs_quadrature(dim):
    # trial functions f_k X_k (with cumulant) instead of f_{k,M} X_k
    p = cn.random_point(np.random.default_rng(21 + dim), dim)
    for pair, names in (("ij", IJ_NAMES[2:]), ("ii", II_NAMES[2:])):
        q = cn.quad_named(p, pair, names, weight="f")
        for k in names:
            sym = cn.symbolic_value(k, p, pair, general_d=True, weight="f")
            scale = abs(q[k]) + 1e-12 * max(abs(v) for v in q.values())
            assert abs(sym - q[k]) <= 1e-10 * scale + 1e-13, (pair, k, sym, q[k])


def test_modified_sonine_single_gas_viscosity():
    # ∫R:L(f R) = (1 + 23c/32) ∫R:L(f_M R)  =>  ν_η,mod ∝ (1 + 23c/32)/(1 + c/2)
    assert is_zero(I.self_ii("viscosity", weight="f")
                   - (1 + sp.Rational(23, 32) * c) / (1 - c / 64) * I.self_ii("viscosity"))
    assert I.self_ii("mass", weight="f") == 0


def test_direct_integer_dimension_matches_general_d():
    p = cn.random_point(np.random.default_rng(7), 3)
    for k in ("heat_second", "viscosity_first", "fourth_moment"):
        a = cn.symbolic_value(k, p, "ij", general_d=True)
        b = cn.symbolic_value(k, p, "ij", general_d=False)
        assert a == pytest.approx(b, rel=1e-12)


# ---------------------------------------------------------------------------------------
# Monte Carlo (independent sampling of v1, v2 and σ̂), 5 standard errors
# ---------------------------------------------------------------------------------------
# three points per dimension, each checking a different (overlapping) subset so that every
# named integral is checked by MC in both d = 2 and d = 3
MC_SUBSETS = (
    ("ij", ("second_moment", "fourth_moment", "mass_first", "mass_second", "heat_mass_first",
            "heat_mass_second")),
    ("ij", ("viscosity_first", "viscosity_second", "heat_first", "heat_second", "mass_first")),
    ("ii", II_NAMES),
)


@pytest.mark.parametrize("dim", (2, 3))
@pytest.mark.parametrize("which", range(3))
def test_symbolic_vs_monte_carlo(dim, which):
    pair, names = MC_SUBSETS[which]
    p = cn.random_point(np.random.default_rng(100 + 10 * dim + which), dim)
    mc = cn.mc_named(p, pair, names, n=2_000_000, seed=1000 + 10 * dim + which)
    for k in names:
        sym = cn.symbolic_value(k, p, pair, general_d=True)
        val, err = mc[k]
        assert abs(sym - val) <= 5 * err + 1e-12, (pair, k, sym, val, err)


def test_monte_carlo_uniform_sigma_sampler():
    p = cn.random_point(np.random.default_rng(5), 3)
    names = ("second_moment", "mass_first")
    mc = cn.mc_named(p, "ij", names, n=1_000_000, seed=5, method="uniform")
    for k in names:
        sym = cn.symbolic_value(k, p, "ij", general_d=True)
        val, err = mc[k]
        assert abs(sym - val) <= 5 * err, (k, sym, val, err)


def test_engine_random_monomials_d4_monte_carlo():
    # general-d moments evaluated at d = 4 (where the (d−2)-dimensional part matters more)
    rng = np.random.default_rng(3)
    vecs = [E.V1, E.V2, E.V1P, E.V2P, E.SIG]
    exprs = []
    for _ in range(4):
        a, b, cc, dd = (vecs[k] for k in rng.integers(0, 5, size=4))
        exprs.append(sp.expand((a @ b) * (cc @ dd) + (E.V1P @ E.V2) ** 2))
    vals = {E.a1: 0.7, E.a2: 1.6, E.w1: 0.55, E.w2: 0.9}
    funcs = [E.to_numpy(e, vals) for e in exprs]
    wrapped = [(lambda f: (lambda v1, v2, s, v1p, v2p: f(v1, v2, s)))(f) for f in funcs]
    mean, se = cn.mc_average(wrapped, 4, 0.7, 1.6, 0.55, 0.9, n=1_000_000, seed=9)
    for e, mu, er in zip(exprs, mean, se):
        sym = float(E.average(e).subs(vals).subs(d, 4).evalf())
        assert abs(sym - mu) <= 5 * er, (e, sym, mu, er)
