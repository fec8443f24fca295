"""Independent first-principles Chapman–Enskog check of granmix (tools/derive/chapman_enskog.py).

* exact Gaussian moments, source projections and the time-derivative identity used in the
  derivation (sympy / mpmath, general d);
* internal consistency of the derived solution: HCS residual, momentum conservation, the
  species-2 mass equations, the assumed (T∂_T + p∂_p) exponents;
* end to end: granmix.evaluate vs the derivation (D, D_p, D', D'', L, λ, η, γ, c1, c2, ζ*,
  ∂ζ*/∂x1, ∂γ/∂x1) at random mixtures, d = 2, 3, with and without cumulants, and the
  granmix.theory.transport assembly functions fed with the derivation's inputs;
* GMD06 Appendix A term by term (c = 0, d = 3) through tests/reference/seed_appendix.py;
* every granmix collision-frequency function, piece by piece (self / cross) and
  coefficient by coefficient (c-free, c1, c2), d = 2, 3;
* the comparison is sensitive: omitting the extra time-derivative term, or perturbing one
  c-coefficient of one granmix function, is detected and pinpointed.
"""
from __future__ import annotations

import sys
from pathlib import Path

import pytest

mp = pytest.importorskip("mpmath")
sp = pytest.importorskip("sympy")
pytest.importorskip("granmix")

TOOLS = Path(__file__).resolve().parents[2] / "tools"
if str(TOOLS) not in sys.path:
    sys.path.insert(0, str(TOOLS))

from derive import chapman_enskog as CE  # noqa: E402

CASES = [(2, True), (2, False), (3, True), (3, False)]
NPTS = 3


@pytest.fixture(scope="module")
def solved():
    """Random mixtures (3 per case) and their derived solutions, computed once."""
    out = {}
    for dim, cum in CASES:
        mixes = CE.random_mixtures(NPTS, 100 + 10 * dim + cum, dim, cum)
        out[(dim, cum)] = [(mix, mix.solve()) for mix in mixes]
    return out


# ---------------------------------------------------------------------------------------
# building blocks
# ---------------------------------------------------------------------------------------
def test_gaussian_moments_exact():
    d, n, T, m, c = CE.d, CE._n, CE._T, CE._m, CE._c
    M = [CE.radial_moment(k) for k in range(4)]
    assert sp.simplify(M[0] - n) == 0
    assert sp.simplify(M[1] - d * n * T / m) == 0                              # c-free
    assert sp.simplify(M[2] - d * (d + 2) * (T / m) ** 2 * (1 + c / 2) * n) == 0  # defines c
    # ∫S²V² f_M = d(d+2) n T³/(2m)
    NH = m ** 2 / 4 * M[3] - m * (d + 2) * T / 2 * M[2] + ((d + 2) * T / 2) ** 2 * M[1]
    assert sp.simplify(NH.subs(c, 0) - d * (d + 2) * n * T ** 3 / (2 * m)) == 0


def test_time_derivative_identity():
    """∫S V·(T∂_T + p∂_p)(f_M V) = +((d+2)T/2)∫V² f_M = d(d+2)nT²/(2m): the projection of
    −ζ(T∂_T + p∂_p)X on S V contains −ζ((d+2)T/2)∫V·X beyond the rescaling of ∫S V·X."""
    d, n, T, m, Tw = CE.d, CE._n, CE._T, CE._m, CE._Tw
    M = [CE.radial_moment(k, c=0) for k in range(3)]
    # ∫ S_w V · (f_M(T) V) with S_w at a fixed weight temperature Tw; at fixed n (= fixed x1,
    # p ∝ T) the operator T∂_T + p∂_p is T∂_T
    proj = m / 2 * M[2] - (d + 2) * Tw / 2 * M[1]
    lhs = (T * sp.diff(proj, T)).subs(Tw, T)
    assert sp.simplify(lhs - d * (d + 2) * n * T ** 2 / (2 * m)) == 0
    assert sp.simplify(lhs - (d + 2) * T / 2 * M[1]) == 0
    assert sp.simplify(proj.subs(Tw, T)) == 0      # ∫S V·f_M V = 0: no rescaling part


@pytest.mark.parametrize("dim", [2, 3])
def test_source_projections_closed_forms(dim):
    """The generic moment-derivative projections reproduce the closed forms (docs/theory.md)."""
    mp.mp.dps = 40
    n, T, m, c = mp.mpf("1.3"), mp.mpf("0.7"), mp.mpf("2.1"), mp.mpf("0.17")
    dn, dT, dc = mp.mpf("0.4"), mp.mpf("-0.3"), mp.mpf("0.05")
    p, rho, Tm = mp.mpf("1.9"), mp.mpf("2.6"), mp.mpf("0.8")     # mixture p, rho, T (any)
    D = mp.mpf(dim)
    # A-type: −V ∂_x f  ->  −d ∂(nT);  −(d(d+2)/(2m)) [∂(nT²(1+c/2)) − T ∂(nT)]
    mass, heat = CE.source_projections(n, T, m, c, dn, dT, dc, 0, D)
    assert abs(mass + D * (dn * T + n * dT)) < 1e-35
    d_nT2c = dn * T ** 2 * (1 + c / 2) + 2 * n * T * dT * (1 + c / 2) + n * T ** 2 * dc / 2
    ref = -D * (D + 2) / (2 * m) * (d_nT2c - T * (dn * T + n * dT))
    assert abs(heat - ref) < 1e-35
    # B-type: ∂_p n = n/p, plus −ρ^{-1}∂_V f  ->  d n (m/ρ − T/p);  −d(d+2) n T² c/(4 p m)
    mass, heat = CE.source_projections(n, T, m, c, n / p, 0, 0, 1 / rho, D)
    assert abs(mass - D * n * (m / rho - T / p)) < 1e-35
    assert abs(heat + D * (D + 2) * n * T ** 2 * c / (4 * p * m)) < 1e-35
    # C-type: ∂_T n = −n/T_mix, ∂_T T_i = T_i/T_mix  ->  0;  −d(d+2) n T_i²(1+c/2)/(2 m T_mix)
    mass, heat = CE.source_projections(n, T, m, c, -n / Tm, T / Tm, 0, 0, D)
    assert abs(mass) < 1e-35
    assert abs(heat + D * (D + 2) * n * T ** 2 * (1 + c / 2) / (2 * m * Tm)) < 1e-35
    # shear: −(d−1)(d+2) n T, no cumulant
    assert abs(CE.shear_source_projection(n, T, m, c, D) + (D - 1) * (D + 2) * n * T) < 1e-35


def test_solution_consistency(solved):
    for (dim, cum), lst in solved.items():
        for mix, sol in lst:
            assert abs(sol["residual"]) < 1e-30 * abs(sol["zeta"])          # ζ1 = ζ2
            assert sol["mass_residual_species2"] < 1e-25                    # j2 = −j1 consistent
            red = sol["reduced"]
            assert red["mass_self_1"] == 0 and red["mass_self_2"] == 0       # momentum conservation
            assert abs(red["nu_star_1"] - red["nu_star_2"]) < 1e-30
            if not cum:
                assert sol["c1"] == 0 and sol["c2"] == 0


@pytest.mark.parametrize("dim,cum", [(2, True), (3, False)])
def test_time_derivative_exponents(solved, dim, cum):
    """The solution scales as assumed in the −ζ(T∂_T + p∂_p) terms (self-consistency)."""
    mix, sol = solved[(dim, cum)][0]
    got = CE.scaling_check(mix, sol)
    for k, (eT, en) in CE.ASSUMED_SCALING.items():
        assert abs(got[k][0] - eT) < 1e-20 and abs(got[k][1] - en) < 1e-20, (k, got[k])


# ---------------------------------------------------------------------------------------
# granmix end to end and its assembly
# ---------------------------------------------------------------------------------------
@pytest.mark.parametrize("dim,cum", CASES)
def test_granmix_end_to_end(solved, dim, cum):
    for mix, sol in solved[(dim, cum)]:
        dev = CE.compare_granmix(mix, sol)
        assert dev.pop("status") == "ok"
        bad = {k: v for k, v in dev.items() if not v < 1e-10}
        assert not bad, bad


@pytest.mark.parametrize("dim,cum", CASES)
def test_granmix_assembly(solved, dim, cum):
    for mix, sol in solved[(dim, cum)]:
        dev = CE.compare_assembly(mix, sol)
        bad = {k: v for k, v in dev.items() if not v < 1e-11}
        assert not bad, bad


# ---------------------------------------------------------------------------------------
# GMD06 Appendix A, term by term (c = 0, d = 3)
# ---------------------------------------------------------------------------------------
def test_gmd06_appendix_term_by_term(solved):
    for mix, sol in solved[(3, False)]:
        dev = CE.compare_gmd06(mix, sol)
        bad = {k: v for k, v in dev.items() if not v < 1e-20}
        assert not bad, bad
        # every piece of Λ and Y is really compared
        assert {"Lambda (A3), worst entry", "Y (A5)-(A9): source terms", "Y (A5)-(A9): tau_ij D* terms",
                "Y (A5)-(A9): -zeta*/(x_i gamma_i^2) D* terms", "tau12 (A11) like-collision term",
                "tau12 (A11) x2/x1*A term", "tau12 (A11) -gamma*B term",
                "nu11 (A12) unlike-collision term", "nu12 (A13)"} <= set(dev)


def test_printed_A2_needs_division_by_sqrt_pi(solved):
    """ζ*·sqrt(pi) (derived, ν0 = sqrt(pi) n σ12² v0) equals (A2) exactly as printed."""
    S = CE._seed()
    mix, sol = solved[(3, False)][0]
    m = S.Mix(mix.mu, mix.omega, mix.x1, mix.a11, mix.a22, mix.a12)
    printed = S.zeta1(m, sol["gamma"]) * mp.sqrt(mp.pi)
    assert abs(sol["reduced"]["zeta_star"] * mp.sqrt(mp.pi) / printed - 1) < 1e-30


def test_extra_time_derivative_term_is_required(solved):
    """Without −ζ((d+2)T_i/2)∫V·X_i (or with the opposite sign) D'' and L disagree with both
    GMD06 and granmix at the percent level; λ less so; the mass flux is unaffected."""
    mix, sol = solved[(3, False)][0]
    for tt in (0, -1):
        wrong = mix.solve(time_term=tt)
        gm = CE.compare_granmix(mix, wrong)
        assert gm["Dpp"] > 1e-4 and gm["L"] > 1e-4 and gm["D"] < 1e-12
        assert CE.compare_gmd06(mix, wrong)["Y (A5)-(A9): total"] > 1e-4


# ---------------------------------------------------------------------------------------
# per-function comparison with cumulants (pinpoints any wrong c-term or d-dependence)
# ---------------------------------------------------------------------------------------
@pytest.mark.parametrize("dim", [2, 3])
def test_collision_functions_with_cumulants(solved, dim):
    for i, (mix, sol) in enumerate(solved[(dim, True)][:2]):
        gamma = sol["gamma"] * mp.mpf(("1.3", "0.6")[i])
        dev = CE.compare_frequencies(mix, gamma, "0.21", "-0.13")
        bad = {k: v for k, v in dev.items() if not max(v) < 1e-9}
        assert not bad, bad
        dc = CE.compare_cumulants(mix, gamma)
        assert max(dc.values()) < 1e-11, dc


def test_comparison_pinpoints_a_perturbed_c_term(solved, monkeypatch):
    """Perturb the c_j coefficient of granmix.theory.collision.heat_frequency_self by 1e-6: only the
    c2 coefficient of ν11's unlike-collision piece (and c1 of ν22's) is flagged."""
    import granmix.theory.collision as C

    orig = C.heat_frequency_self

    def perturbed(p, d):
        return orig(p, d) + 1e-6 * p.x_j * p.c_j

    monkeypatch.setattr(C, "heat_frequency_self", perturbed)
    mix, sol = solved[(3, True)][0]
    dev = CE.compare_frequencies(mix, sol["gamma"], "0.21", "-0.13")
    flagged = {(k, j) for k, v in dev.items() for j, x in enumerate(v) if x > 1e-9}
    assert flagged == {("nu11", 2), ("nu11.cross", 2), ("nu22", 1), ("nu22.cross", 1)}, flagged
