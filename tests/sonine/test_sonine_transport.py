"""The Chapman-Enskog solution at Sonine order N (granmix.theory.sonine.transport).

Independent references: the GMD06 closed forms of granmix (themselves checked against an
mpmath transcription of the paper and a first-principles re-derivation); the classical
Chapman-Cowling results for elastic hard spheres (quoted with their sources); the
symmetries of the mixture.
"""

from __future__ import annotations

import math
import sys
from pathlib import Path

import numpy as np
import pytest

import granmix
from tests.reference import classical_hard_spheres as CHS
from tests.reference import kineticgas as KG

from .helpers import transport

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "tools" / "derive"))

COEFFS = ("D_star", "Dp_star", "Dprime_star", "Dpp_star", "L_star", "lambda_star", "eta_star")
STATES = [
    (4.0, 1.0, 0.2, 0.9, 0.9, 0.9, 3),
    (0.5, 1.3, 0.6, 0.7, 0.8, 0.75, 3),
    (2.0, 0.8, 0.3, 0.6, 0.9, 0.7, 2),
    (0.1, 2.0, 0.5, 0.5, 0.95, 0.8, 3),
    (7.0, 0.6, 0.85, 0.8, 0.55, 0.65, 2),
]


def _ref(state, cumulants=True):
    mu, om, x1, a11, a22, a12, d = state
    return granmix.evaluate(mu, om, x1, a11, a22, a12, dimension=d, cumulants=cumulants)


@pytest.mark.parametrize("state", STATES)
@pytest.mark.parametrize("K", [0, 1])
def test_gmd06_scheme_reproduces_closed_forms(state, K):
    """The general solver restricted to GMD06's truncation (vector order 2 with the mass rows
    blind to the heat unknowns, tensor order 1) equals granmix's GMD06 closed forms: every
    collision integral, source, cumulant term and time-derivative coupling at once."""
    r = _ref(state, cumulants=K == 1)
    o = transport(*state, N=None, K=K)
    for k in COEFFS:
        assert o[k] == pytest.approx(float(r[k]), rel=1e-12, abs=1e-14), k


@pytest.mark.parametrize("state", STATES)
@pytest.mark.parametrize("K", [0, 1])
def test_first_order_equals_gmd06_mass_flux_and_viscosity(state, K):
    """N = 1 is GMD06's first Sonine approximation of D, Dp, D' and eta."""
    r = _ref(state, cumulants=K == 1)
    o = transport(*state, N=1, K=K)
    for k in ("D_star", "Dp_star", "Dprime_star", "eta_star"):
        assert o[k] == pytest.approx(float(r[k]), rel=1e-12, abs=1e-14), k


@pytest.mark.parametrize("state", STATES[:3])
@pytest.mark.parametrize("N", [2, 4, 6])
def test_closed_forms_and_quadrature_give_the_same_coefficients(state, N):
    a = transport(*state, N=N, K=1)
    b = transport(*state, N=N, K=1, quadrature=True)
    for k in COEFFS:
        assert a[k] == pytest.approx(b[k], rel=1e-11, abs=1e-13), k


# ------------------------------------------------------------ one-component elastic gas
def _one_component_ratios(N):
    st = (1.0, 1.0, 0.5, 1.0, 1.0, 1.0, 3)
    o1 = transport(*st, N=1, K=0)
    o2 = transport(*st, N=2, K=0)
    oN = transport(*st, N=N, K=0)
    return (oN["D_star"] / o1["D_star"], oN["eta_star"] / o1["eta_star"],
            oN["lambda_star"] / o2["lambda_star"] if N >= 2 else float("nan"))


@pytest.mark.parametrize("N", [2, 3, 4, 5, 6, 7])
def test_elastic_one_component_exact_rationals(N):
    """Order by order, the exact rational Sonine ratios of an independent sympy derivation
    (tests/reference/classical_hard_spheres.py; [eta]_2/[eta]_1 = 205/202 = 1 + 3/202 and
    [lambda]_2/[lambda]_1 = 45/44 = 1 + 1/44 as in Chapman & Cowling) -- reference."""
    D, eta, lam = _one_component_ratios(N)
    assert D == pytest.approx(float(CHS.SELF_DIFFUSION_RATIOS_3D[N]), rel=1e-13)
    assert eta == pytest.approx(float(CHS.VISCOSITY_RATIOS_3D[N]), rel=1e-13)
    # lambda at our order N is Chapman-Cowling's (N - 1)-th approximation
    assert lam == pytest.approx(float(CHS.CONDUCTIVITY_RATIOS_3D[N - 1]), rel=1e-13)


def test_elastic_one_component_converged_ratios():
    """N = 20: converged to the Pekeris-Alterman values (6 digits, reference: half a unit of
    the last digit) and to the Aitken extrapolation of the exact rationals of orders 5-7
    (within its own uncertainty, ~ the last increment 4e-6); self-diffusion converges to
    1.018954, not to the 1.01896 quoted in issue 8 (docs/theory.md §13); N = 20 and 24 agree
    to 2e-10 (converged)."""
    D, eta, lam = _one_component_ratios(20)
    assert eta == pytest.approx(CHS.ETA_CONVERGED_RATIO, abs=5e-7)
    assert lam == pytest.approx(CHS.LAMBDA_CONVERGED_RATIO, abs=5e-7)
    for v, key in ((D, "self_diffusion"), (eta, "viscosity"), (lam, "conductivity")):
        assert v == pytest.approx(CHS.CONVERGED_EXTRAPOLATED[key], abs=1e-6)
    assert abs(D - CHS.SELF_DIFFUSION_CONVERGED_RATIO_ISSUE) > 5e-6
    assert np.allclose(_one_component_ratios(24), (D, eta, lam), rtol=0, atol=2e-10)


# ---------------------------------------------------- elastic mixtures: KineticGas table
def _kg_reduced(row):
    """KineticGas (reference) coefficients of one table row in granmix's reduced form."""
    mu, om, x1 = row["mass_ratio"], row["size_ratio"], row["x1"]
    m1, m2, n, T = mu, 1.0, 1.0, 1.0
    sig12 = 0.5 * (om + 1.0)
    v0 = math.sqrt(2 * T * (m1 + m2) / (m1 * m2))
    nu0 = math.sqrt(math.pi) * n * sig12**2 * v0
    rho = n * (x1 * m1 + (1 - x1) * m2)
    half = 0.5 * m1 * m2 / (m1 + m2) ** 2
    return {"D_star": row["D"] * m1 * m2 * nu0 / (rho * T), "Dp_star": row["Dp"] * rho * nu0 / (n * T),
            "Dprime_star": row["Dprime"] * rho * nu0 / (n * T),
            "Dpp_star": row["Dpp"] * (m1 + m2) * nu0 / n * half, "L_star": row["L"] * (m1 + m2) * nu0 / T * half,
            "lambda_star": row["lambda"] * (m1 + m2) * nu0 / (n * T) * half,
            "eta_star": row["eta"] * nu0 / (rho * v0**2)}


def test_elastic_mixtures_equal_kineticgas_order_by_order():
    """Every row of the KineticGas table (pykingas 2.0.0, an independent arbitrary-order
    solver; 242 rows: GMD06's mixtures, mass ratios 0.1-10, size ratios 1-2, one component,
    isotopes, tracers; N = 1..6, eta N <= 5).  Tolerances: 1e-11 relative for D, eta,
    lambda; the small coefficients (Dp, D', D'', L vanish for equal masses) to 1e-11 of
    their largest value in the table."""
    tab = KG.load()
    rows = [{k: tab[k][i] for k in tab} for i in range(len(tab["N"]))]
    refs = [_kg_reduced(r) for r in rows]
    scale = {k: max(abs(r[k]) for r in refs if np.isfinite(r[k])) for k in refs[0]}
    for row, ref in zip(rows, refs):
        o = transport(row["mass_ratio"], row["size_ratio"], row["x1"], 1.0, 1.0, 1.0, 3, N=int(row["N"]), K=0)
        for k, v in ref.items():
            if not np.isfinite(v):
                continue
            if k in ("D_star", "eta_star", "lambda_star") and v != 0.0:
                assert o[k] == pytest.approx(v, rel=1e-11), (k, row)
            else:
                assert abs(o[k] - v) <= 1e-11 * scale[k], (k, row)


# ----------------------------------------------------------------------- tracer limit
@pytest.mark.parametrize("case", [(2.0, 1.0, 0.9, 0.9, 3), (0.5, 1.5, 0.7, 0.8, 3), (4.0, 0.8, 0.6, 0.75, 2),
                                  (10.0, 1.0, 0.5, 0.5, 3), (1.0, 1.0, 1.0, 1.0, 3)])
def test_tracer_limit_second_order_equals_boltzmann_lorentz(case):
    """x1 -> 0 (linear extrapolation from x1 = 1e-9, 2e-9) of D* at N = 1, 2 equals the
    independent Boltzmann-Lorentz derivation of tools/derive/tracer_sonine.py (its own HCS,
    first and second Sonine, inelastic, with the cumulants) -- reference."""
    import tracer_sonine as TS

    mu, om, a12, a22, d = case
    ref = TS.tracer_diffusion(mu, om, a12, a22, dim=d, hcs="linear")
    for N, key in ((1, "D1"), (2, "D2")):
        a = transport(mu, om, 1e-9, a12, a22, a12, d, N=N, K=1)["D_star"]
        b = transport(mu, om, 2e-9, a12, a22, a12, d, N=N, K=1)["D_star"]
        assert 2 * a - b == pytest.approx(float(ref[key]), rel=1e-11)


# ------------------------------------------------------------------------- symmetries
@pytest.mark.parametrize("N", [1, 3, 5])
def test_label_exchange_symmetry(N):
    """Exchanging the species labels maps D -> D, Dp -> -Dp, D' -> -D', eta -> eta,
    lambda -> lambda, L -> L, D'' -> -D'' (x1 -> 1 - x1); reduced units are the same."""
    mu, om, x1, a11, a22, a12, d = 3.0, 1.4, 0.3, 0.7, 0.85, 0.8, 3
    a = transport(mu, om, x1, a11, a22, a12, d, N=N, K=1)
    b = transport(1 / mu, 1 / om, 1 - x1, a22, a11, a12, d, N=N, K=1)
    assert b["D_star"] == pytest.approx(a["D_star"], rel=1e-11)
    assert b["eta_star"] == pytest.approx(a["eta_star"], rel=1e-11)
    for k in ("Dp_star", "Dprime_star", "Dpp_star"):
        assert b[k] == pytest.approx(-a[k], rel=1e-10, abs=1e-13), k
    for k in ("L_star", "lambda_star"):
        assert b[k] == pytest.approx(a[k], rel=1e-10), k
