"""Independent one-component granular-gas reference at Sonine order N (tools/derive/one_component_sonine.py)
and its table tests/reference/one_component_sonine.csv.

Checks: the derived HCS (a2 = van Noije–Ernst, ζ* of BDKS); the lowest orders (η at N = 1, κ and μ at
N = 2) against the BDKS first-Sonine closed forms, as exact identities in α (d = 2, 3, with and without
the cumulant); the elastic limit against the exact classical rationals (d = 3) and the independent
elastic Galerkin tool (d = 2); the ingredients separately (collision elements against quadrature,
momentum rows, the −ζT∂_T terms against the Laguerre identities); the mapping to granmix's
coefficients against granmix's own GMD06 output for mechanically equivalent species; the stored table.
"""
from __future__ import annotations

import csv
import math
import sys
from fractions import Fraction
from pathlib import Path

import mpmath as mp
import numpy as np
import pytest
import sympy as sp

TOOLS = Path(__file__).resolve().parents[2] / "tools"
if str(TOOLS) not in sys.path:
    sys.path.insert(0, str(TOOLS))

import granmix  # noqa: E402
from derive import check_numeric as cn  # noqa: E402
from derive import one_component_sonine as O  # noqa: E402
from reference import classical_hard_spheres as chs  # noqa: E402

TABLE_PATH = Path(__file__).resolve().parents[1] / "reference" / "one_component_sonine.csv"
al = O.ALPHA


# ------------------------------------------------------------------------------------------------
# reference formulas (transcribed)
# ------------------------------------------------------------------------------------------------
def van_noije_ernst_c(a, d):
    """c(α) = 32(1−α)(1−2α²)/[9 + 24d + (8d−41)α + 30α²(1−α)] (van Noije & Ernst 1998; GMD06 (2.25) for
    d = 3, where the denominator reads 81 − 17α + 30α²(1−α))."""
    return 32 * (1 - a) * (1 - 2 * a**2) / (9 + 24 * d + (8 * d - 41) * a + 30 * a**2 * (1 - a))


def bdks_first_sonine(a, d, c):
    """BDKS 1998 first-Sonine one-component results in d dimensions, BDKS units (frequencies in
    ν_B = nT/η0): ζ*, η* = 1/(ν_η − ζ*/2), κ* = ((d−1)/d)(1+c)/(ν_κ − 2ζ*),
    μ* = 2ζ*(κ* + (d−1)c/(2dζ*))/(2ν_κ − 3ζ*)  (as in granmix tests/test_cumulants.py; for d = 3 these are
    GMD06 (2.22)–(2.25), transcribed separately in gmd06_one_component below)."""
    zeta = sp.Rational(d + 2, 4 * d) * (1 - a**2) * (1 + 3 * c / 32)
    nu_k = (1 + a) / d * (sp.Rational(d - 1, 2) + sp.Rational(3, 16) * (d + 8) * (1 - a)
                          + (4 + 5 * d - 3 * (4 - d) * a) * c / 1024)
    nu_e = sp.Rational(3, 4 * d) * (1 - a + sp.Rational(2 * d, 3)) * (1 + a) * (1 - c / 64)
    kap = sp.Rational(d - 1, d) * (1 + c) / (nu_k - 2 * zeta)
    mu = 2 * zeta * (kap + sp.Rational(d - 1, 2 * d) * c / zeta) / (2 * nu_k - 3 * zeta)
    return dict(zeta=zeta, eta=1 / (nu_e - zeta / 2), kappa=kap, mu=mu)


def gmd06_one_component(a, c):
    """GMD06 (2.22)–(2.25) as printed (d = 3), divided by κ0 = (75/64)(T/(πm))^{1/2}/σ²:
    κ̄/κ0 = (2/3)(1+c)/(ν_κ − 2ζ*),  n μ̄/(T κ0) = 2ζ*[(2/3)(1+c)/(ν_κ − 2ζ*) + (1/3)c/ζ*]/(2ν_κ − 3ζ*),
    ν_κ = (1/3)(1+α)[1 + (33/16)(1−α) + (19 − 3α)c/1024],  ζ* = (5/12)(1−α²)(1 + 3c/32)."""
    nu_k = sp.Rational(1, 3) * (1 + a) * (1 + sp.Rational(33, 16) * (1 - a) + (19 - 3 * a) * c / 1024)
    zeta = sp.Rational(5, 12) * (1 - a**2) * (1 + sp.Rational(3, 32) * c)
    kap = sp.Rational(2, 3) * (1 + c) / (nu_k - 2 * zeta)
    mu = 2 * zeta * (kap + c / (3 * zeta)) / (2 * nu_k - 3 * zeta)
    return kap, mu


def _c(d, cumulant):
    return van_noije_ernst_c(al, d) if cumulant else sp.Integer(0)


def _zero(expr):
    return sp.cancel(sp.together(expr)) == 0


# ------------------------------------------------------------------------------------------------
# HCS
# ------------------------------------------------------------------------------------------------
@pytest.mark.parametrize("d", [3, 2])
def test_derived_hcs_is_van_noije_ernst_and_bdks_cooling_rate(d):
    a2, _ = O.hcs(d)
    assert _zero(2 * a2 - van_noije_ernst_c(al, d))
    for cum in (True, False):
        zB = O.exact_coefficients(1, d, cum)[3]
        assert _zero(zB - bdks_first_sonine(al, d, _c(d, cum))["zeta"])
    assert O.cumulant(sp.Rational(1, 2), 3) == sp.Rational(32, 305)   # = 0.1049180..., GMD06 (2.25)


# ------------------------------------------------------------------------------------------------
# lowest orders = BDKS first Sonine, exactly
# ------------------------------------------------------------------------------------------------
@pytest.mark.parametrize("cumulant", [True, False])
@pytest.mark.parametrize("d", [3, 2])
def test_lowest_orders_are_bdks_first_sonine(d, cumulant):
    ref = bdks_first_sonine(al, d, _c(d, cumulant))
    eta1, kap1, mu1 = O.exact_coefficients(1, d, cumulant)[:3]
    eta2, kap2, mu2 = O.exact_coefficients(2, d, cumulant)[:3]
    assert _zero(eta1 - ref["eta"])
    assert _zero(kap2 - ref["kappa"])
    assert _zero(mu2 - ref["mu"])
    assert kap1 == 0 and mu1 == 0          # N = 1: no vector polynomial for one component
    # the second viscosity polynomial does change η (so the test above is not trivially N-blind)
    assert not _zero(eta2 - eta1)
    if d == 3:
        k_gmd, m_gmd = gmd06_one_component(al, _c(3, cumulant))
        assert _zero(kap2 - k_gmd) and _zero(mu2 - m_gmd)


def test_public_function_values():
    r = O.coefficients(0.5, 3, 2, cumulant=True)
    ref = bdks_first_sonine(sp.Rational(1, 2), 3, van_noije_ernst_c(sp.Rational(1, 2), 3))
    for k, name in (("kappa", "kappa_star"), ("mu", "mu_star"), ("zeta", "zeta_star")):
        assert abs(r[name] - mp.mpf(sp.Rational(ref[k]).p) / sp.Rational(ref[k]).q) < mp.mpf(10) ** -28
    with pytest.raises(ValueError):
        O.coefficients(1.2, 3, 2)
    with pytest.raises(ValueError):
        O.coefficients(0.5, 4, 2)


# ------------------------------------------------------------------------------------------------
# ingredients
# ------------------------------------------------------------------------------------------------
@pytest.mark.parametrize("d", [3, 2])
def test_momentum_rows_vanish_identically(d):
    """The k = 0 vector row (projection on V) is 0 = 0 for the collision operator (momentum
    conservation, inelastic and with the cumulant), the time-derivative terms and the sources."""
    for resp in ("A", "B"):
        M, Cc, S = O.galerkin_rows(resp, 2, d, include_momentum_row=True)
        assert all(sp.expand(v) == 0 for v in list(M[0, :]) + list(Cc[0, :]) + [S[0]]), resp
        assert any(sp.expand(v) != 0 for v in M[1, :])


@pytest.mark.parametrize("d", [3, 2])
def test_time_derivative_terms_follow_the_laguerre_identities(d):
    """T∂_T[P f_M L_l^(a)(y)]/(P f_M) = s L_l + (l+1)(L_l − L_{l+1}) (vector, a = d/2) and
    s L_l + (l+2)L_l − (l+1)L_{l+1} (tensor, a = d/2+1), s = T∂_T ln P (−3/2 for A and C, −1/2 for B);
    here computed by sympy differentiation of the dimensional trial functions."""
    y = O.y
    for resp, s, a, r in (("A", sp.Rational(-3, 2), sp.Rational(d, 2), 1),
                          ("B", sp.Rational(-1, 2), sp.Rational(d, 2), 1),
                          ("C", sp.Rational(-3, 2), sp.Rational(d, 2) + 1, 2)):
        for l in range(3):
            P = O.PREFACTOR[resp]().subs({O.n: 1, O.sig: 1, O.m: 1})
            L = lambda k, a=a: O.laguerre(k, a, y)  # noqa: E731
            expect = s * L(l) + (l + r) * L(l) - (l + 1) * L(l + 1)
            got = sp.expand(O._time_radial(resp, l, d) / P)
            got = sp.expand(sp.powsimp(got.subs({O.n: 1, O.sig: 1, O.m: 1}), force=True))
            assert sp.expand(got - expect) == 0, (resp, l)


def _np_laguerre(k, a, x):
    from scipy.special import eval_genlaguerre
    return eval_genlaguerre(k, a, x)


@pytest.mark.parametrize("d", [3, 2])
def test_collision_elements_against_quadrature(d):
    """Λ*_kl = −<[ψ_k(c1') − ψ_k(c1)]⊙(ψ_l(c2) W(c1) + ψ_l(c1) W(c2))>, integrands rebuilt here in numpy,
    against the deterministic quadrature of check_numeric (α = 0.6, a2 = 0.13)."""
    a_val, a2 = 0.6, 0.13
    w = (1 + a_val) / 2

    def dot(a, b):
        return np.einsum("ij,ij->i", a, b)

    def W(v):
        return 1 + a2 * _np_laguerre(2, d / 2 - 1, dot(v, v))

    def make(kind, k, l):
        par = d / 2 if kind == "vector" else d / 2 + 1

        def contract(a, b):
            return dot(a, b) if kind == "vector" else dot(a, b) ** 2 - dot(a, a) * dot(b, b) / d

        def psi(a, b, la, lb):
            return _np_laguerre(la, par, dot(a, a)) * _np_laguerre(lb, par, dot(b, b)) * contract(a, b)

        def f(v1, v2, s, v1p, v2p):
            return -((psi(v1p, v2, k, l) - psi(v1, v2, k, l)) * W(v1)
                     + (psi(v1p, v1, k, l) - psi(v1, v1, k, l)) * W(v2))
        return f

    cases = [("vector", 1, 2), ("vector", 2, 1), ("tensor", 0, 1), ("tensor", 2, 1)]
    quad = cn.quad_average([make(*c) for c in cases], d, 1.0, 1.0, w, w, n_gh=9, n_r=10,
                           n_chi=12 if d == 3 else 24, n_phi=16)
    Kd = math.pi ** ((d - 1) / 2) / math.gamma(d / 2)
    for c, q in zip(cases, quad):
        sym = float(O.collision_element(*c, d).subs({O.ALPHA: a_val, O.A2: a2})) * Kd * math.sqrt(2)
        assert sym == pytest.approx(q, rel=1e-10), c


# ------------------------------------------------------------------------------------------------
# mapping to granmix's coefficients (GMD06 scheme = N = 1 viscosity and N = 2 heat flow)
# ------------------------------------------------------------------------------------------------
@pytest.mark.parametrize("cumulant", [True, False])
@pytest.mark.parametrize("d", [3, 2])
def test_mapping_against_granmix_gmd06_for_equivalent_species(d, cumulant):
    for a in (0.5, 0.7, 0.9, 1.0):
        r = granmix.evaluate(1.0, 1.0, np.array([0.2, 0.6]), alpha=a, dimension=d, cumulants=cumulant)
        g1 = O.granmix_units(O.coefficients(a, d, 1, cumulant), d)
        g2 = O.granmix_units(O.coefficients(a, d, 2, cumulant), d)
        np.testing.assert_allclose(r["eta"], float(g1["eta"]), rtol=1e-12)
        np.testing.assert_allclose(r["eta_star"], float(g1["eta_star"]), rtol=1e-12)
        scale = float(g2["kappa_bar"])
        for name in ("kappa_bar", "L_p", "kappa", "Lp_star"):
            np.testing.assert_allclose(r[name], float(g2[name]), rtol=1e-12,
                                       atol=1e-13 * scale * (8 if name == "Lp_star" else 1), err_msg=name)


def test_elastic_units_are_chapman_cowling():
    """η(N=1) = (5/16)(mT/π)^{1/2}/σ², κ(N=2) = (75/64)(T/(πm))^{1/2}/σ² (d = 3); disks
    η = (1/2)(mT/π)^{1/2}/σ, κ = 2 (T/(πm))^{1/2}/σ (units m = σ = n = T = 1)."""
    for d, eta, kap in ((3, 5 / 16, 75 / 64), (2, 1 / 2, 2.0)):
        eta_1 = float(O.granmix_units(O.coefficients(1, d, 1), d)["eta"])
        kappa_bar_2 = float(O.granmix_units(O.coefficients(1, d, 2), d)["kappa_bar"])
        assert eta_1 == pytest.approx(eta / math.sqrt(math.pi), rel=1e-15)
        assert kappa_bar_2 == pytest.approx(kap / math.sqrt(math.pi), rel=1e-15)


# ------------------------------------------------------------------------------------------------
# the stored table
# ------------------------------------------------------------------------------------------------
def _table():
    with open(TABLE_PATH) as fh:
        return list(csv.DictReader(ln for ln in fh if not ln.startswith("#")))


def test_table_header_labels_reference_and_command():
    text = TABLE_PATH.read_text()
    assert text.startswith("# REFERENCE table")
    assert "python tools/derive/one_component_sonine.py --out tests/reference/one_component_sonine.csv" in text


def test_stored_table_against_closed_forms():
    """Rows independent of the derivation: lowest orders vs BDKS, elastic rows vs the classical rationals."""
    rows = _table()
    assert len(rows) == 2 * 3 * 2 * 4
    for r in rows:
        d, N, a = int(r["dimension"]), int(r["N"]), sp.Rational(r["alpha"])
        cum = r["hcs"] == "linear_c"
        ref = bdks_first_sonine(a, d, van_noije_ernst_c(a, d) if cum else 0)
        assert float(r["zeta_star_bdks"]) == pytest.approx(float(ref["zeta"]), rel=1e-15, abs=1e-16)
        if N == 1:
            assert float(r["eta_star"]) == pytest.approx(float(ref["eta"]), rel=1e-15)
            assert float(r["kappa_star"]) == 0 and float(r["mu_star"]) == 0
        if N == 2:
            assert float(r["kappa_star"]) == pytest.approx(float(ref["kappa"]), rel=1e-15)
            mu_ref = 0.0 if a == 1 else float(ref["mu"])     # (BDKS's c/ζ* is 0/0 at α = 1, where μ = 0)
            assert float(r["mu_star"]) == pytest.approx(mu_ref, rel=1e-15, abs=1e-16)
        if d == 3 and a == 1:
            assert float(r["eta_star"]) == pytest.approx(float(chs.VISCOSITY_RATIOS_3D[N]), rel=1e-15)
            if N >= 2:
                assert float(r["kappa_star"]) == pytest.approx(float(chs.CONDUCTIVITY_RATIOS_3D[N - 1]), rel=1e-15)
        # internal consistency of the granmix-unit columns
        assert float(r["kappa"]) == pytest.approx(float(r["kappa_bar"]) - float(r["L_p"]), rel=1e-14, abs=1e-15)


# ------------------------------------------------------------------------------------------------
# third order (slow: the N = 3 derivation takes ~20 s per dimension)
# ------------------------------------------------------------------------------------------------
def _frac(r):
    r = sp.Rational(r)
    return Fraction(int(r.p), int(r.q))


@pytest.mark.slow
def test_elastic_orders_are_the_classical_rationals():
    """d = 3: η*(N)/η*(1) = [η]_N/[η]_1 and κ*(N)/κ*(2) = [λ]_{N−1}/[λ]_1 (Chapman–Cowling counting)
    of tests/reference/classical_hard_spheres.py, exactly, N = 2, 3; at N = 1 η* = 1, at N = 2 κ* = 1, μ* = 0.
    d = 2: the same ratios from the independent elastic Galerkin tool (monomial basis, no CE time terms)."""
    from derive import elastic_sonine as ES
    for d in (3, 2):
        vals = {N: [e.subs(al, 1) for e in O.exact_coefficients(N, d, True)[:3]] for N in (1, 2, 3)}
        assert vals[1][0] == 1 and vals[2][1] == 1
        assert all(vals[N][2] == 0 for N in (1, 2, 3))
        for N in (2, 3):
            eta_r, kap_r = _frac(vals[N][0] / vals[1][0]), _frac(vals[N][1] / vals[2][1])
            if d == 3:
                assert eta_r == chs.VISCOSITY_RATIOS_3D[N]
                assert kap_r == chs.CONDUCTIVITY_RATIOS_3D[N - 1]
            else:
                assert eta_r == _frac(ES.ratio("viscosity", N, 2))
                assert kap_r == _frac(ES.ratio("heat", N - 1, 2))
    assert _frac(vals[3][0]) == Fraction(20605, 20168) and _frac(vals[3][1]) == Fraction(39, 38)   # d = 2


@pytest.mark.slow
def test_table_regenerates():
    assert O.format_table(O.table_rows()) == TABLE_PATH.read_text()
