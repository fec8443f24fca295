"""Independent Boltzmann–Lorentz tracer diffusion (tools/derive/tracer_sonine.py): its collision
integrals against a deterministic quadrature of the raw weak-form integrals, its first Sonine order
against granmix in the tracer limit (inelastic, d = 2, 3, with and without cumulants), its second
order in the elastic limit against the classical closed form and KineticGas."""
from __future__ import annotations

import os
import sys
from pathlib import Path

import mpmath as mp
import numpy as np
import pytest
import sympy as sp

TOOLS = Path(__file__).resolve().parents[2] / "tools"
if str(TOOLS) not in sys.path:
    sys.path.insert(0, str(TOOLS))
os.environ["DERIVE_NO_DISK_CACHE"] = "1"   # always really derive

import granmix  # noqa: E402
from derive import check_numeric as cn  # noqa: E402
from derive import integrals as I  # noqa: E402
from derive import tracer_sonine as TS  # noqa: E402
from reference import classical_hard_spheres as chs  # noqa: E402
from reference import kineticgas as kgt  # noqa: E402


# ------------------------------------------------------------------------------ integrals
POINT = dict(m_i=1.7, m_j=0.6, T_i=0.8, T_j=1.3, n_i=1.0, n_j=1.0, c_j=0.23, sigma_ij=1.0, alpha_ij=0.65)


def _numpy_integrand(test, trial, p, dim):
    mi, Ti, mj, Tj, cj = p["m_i"], p["T_i"], p["m_j"], p["T_j"], p["c_j"]

    def S(v, m, T):
        return m * np.einsum("ij,ij->i", v, v) / 2 - (dim + 2) * T / 2

    def bath(v2):
        y = mj * np.einsum("ij,ij->i", v2, v2) / (2 * Tj)
        return 1 + cj / 4 * (y**2 - (dim + 2) * y + dim * (dim + 2) / 4)

    def f(v1, v2, s, v1p, v2p):
        a = (mi if test == "M" else S(v1p, mi, Ti)) * np.einsum("ij,ij->i", v1p, v1)
        b = (mi if test == "M" else S(v1, mi, Ti)) * np.einsum("ij,ij->i", v1, v1)
        phi = 1.0 if trial == "M" else S(v1, mi, Ti)
        return (a - b) * phi * bath(v2)
    return f


@pytest.mark.parametrize("dim", [2, 3])
def test_lorentz_elements_against_quadrature(dim):
    p = POINT
    a1, a2 = p["m_i"] / (2 * p["T_i"]), p["m_j"] / (2 * p["T_j"])
    w1 = p["m_j"] / (p["m_i"] + p["m_j"]) * (1 + p["alpha_ij"])
    w2 = p["m_i"] / (p["m_i"] + p["m_j"]) * (1 + p["alpha_ij"])
    keys = [(a, b) for a in "MH" for b in "MH"]
    funcs = [_numpy_integrand(a, b, p, dim) for a, b in keys]
    quad = cn.quad_average(funcs, dim, a1, a2, w1, w2, n_gh=9, n_r=10)
    for (a, b), q in zip(keys, quad):
        sym = I.numeric(TS.lorentz_element(a, b, dim), d=dim, **p)
        assert sym == pytest.approx(q, rel=1e-11), (a, b)


def test_lorentz_elements_match_the_named_integrals():
    """I_MM, I_HM, I_HH are integrals.first_ij('mass' | 'heat_mass' | 'heat') (built independently);
    I_MH is new."""
    for (a, b), name in ((("M", "M"), "mass"), (("H", "M"), "heat_mass"), (("H", "H"), "heat")):
        diff = sp.simplify(TS.lorentz_element(a, b) - I.first_ij(name, linear=False))
        assert diff == 0, name


# ------------------------------------------------------------------ first order vs granmix
STATES = [(1.0, 1.0, 0.5, 0.5), (4.0, 1.0, 0.7, 0.7), (0.5, 2.0, 0.9, 0.6), (10.0, 0.5, 0.5, 0.8),
          (0.1, 1.5, 0.3, 0.95), (2.0, 0.8, 1.0, 0.4)]


def _granmix_tracer_limit(mu, om, a12, a22, dim, cumulants, name):
    """granmix at x1 = 1e-9 and 2e-9, linearly extrapolated to x1 = 0 (its O(x1) terms removed)."""
    vals = []
    for x1 in (1e-9, 2e-9):
        r = granmix.evaluate(mu, om, x1, alpha11=0.9, alpha22=a22, alpha12=a12, cumulants=cumulants,
                             dimension=dim)
        # (status flags may concern other coefficients, e.g. a Dp denominator at mu = 10)
        assert np.isfinite(float(r[name]))
        vals.append(float(r[name]))
    return 2 * vals[0] - vals[1]


@pytest.mark.parametrize("dim", [3, 2])
@pytest.mark.parametrize("cumulants", [True, False])
def test_first_order_equals_granmix_tracer_limit(dim, cumulants):
    for mu, om, a12, a22 in STATES:
        r = TS.tracer_diffusion(mu, om, a12, a22, dim=dim, hcs="linear" if cumulants else "maxwell")
        for name, mine in (("gamma", r["gamma"]), ("zeta_star", r["zeta_star"]), ("c2", r["c2"]),
                           ("c1", r["c1"]), ("nu_star", r["nu_star"]), ("D_star", r["D1"])):
            ref = _granmix_tracer_limit(mu, om, a12, a22, dim, cumulants, name)
            assert float(mine) == pytest.approx(ref, rel=1e-12, abs=1e-14), (mu, om, a12, a22, name)


def test_given_hcs_reproduces_computed_hcs():
    r = TS.tracer_diffusion(4.0, 1.0, 0.7, 0.8, dim=3)
    g = TS.tracer_diffusion(4.0, 1.0, 0.7, dim=3, hcs="given", gamma=r["gamma"], zeta_star=r["zeta_star"],
                            c1=r["c1"], c2=r["c2"])
    assert g["D2"] == pytest.approx(r["D2"], rel=1e-25)
    with pytest.raises(ValueError):
        TS.tracer_diffusion(4.0, 1.0, 0.7, hcs="given")


def test_second_order_terms_matter():
    """The second Sonine term is not negligible and the CE time-derivative coupling enters:
    the inelastic ratio D2/D1 differs from the elastic Lorentz ratio at the same mass ratio."""
    r = TS.tracer_diffusion(4.0, 1.0, 0.5, dim=3)
    assert abs(float(r["D2"] / r["D1"]) - 1) > 0.01
    assert abs(float(r["D2"] / r["D1"]) - chs.lorentz_diffusion_second_over_first(4.0)) > 0.01


# ---------------------------------------------------------------------- elastic second order
def test_elastic_closed_form():
    mu, ratio, _ = TS.elastic_lorentz_ratio(3)
    assert sp.simplify(ratio - (30 * mu**2 + 16 * mu + 13) / (2 * (15 * mu**2 + 8 * mu + 6))) == 0
    assert ratio.subs(mu, 1) == sp.Rational(59, 58)   # = [D]_2/[D]_1 of self-diffusion
    for m in (0.1, 0.5, 2.0, 7.0):
        r = TS.tracer_diffusion(m, 1.3, 1.0, dim=3)
        assert r["gamma"] == 1 and r["zeta_star"] == 0
        assert float(r["D2"] / r["D1"]) == pytest.approx(chs.lorentz_diffusion_second_over_first(m), rel=1e-14)


def test_elastic_against_kineticgas():
    """KineticGas [D12]_1, [D12]_2 at x1 = 1e-6, 2e-6, extrapolated to x1 = 0 (granmix units)."""
    t = kgt.load()
    seen = 0
    for mu in (0.5, 1.0, 2.0, 4.0, 10.0):
        for om in (1.0, 2.0):
            r = TS.tracer_diffusion(mu, om, 1.0, dim=3)
            for N, mine in ((1, r["D1_dim"]), (2, r["D2_dim"])):
                v = [kgt.select(t, set="tracer", mass_ratio=mu, size_ratio=om, x1=x1, N=N)["D"][0]
                     for x1 in (1e-6, 2e-6)]
                assert float(mine) == pytest.approx(2 * v[0] - v[1], rel=1e-10), (mu, om, N)
                seen += 1
    assert seen == 20
