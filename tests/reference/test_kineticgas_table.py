"""The KineticGas reference table (tests/reference/kineticgas_hard_spheres.csv): provenance,
internal consistency (exact relations of the elastic Chapman–Enskog solution that the stored
columns must obey at every order), classical one-component values, and agreement with granmix
at the orders where granmix's GMD06 scheme and the Chapman–Cowling approximations coincide."""
from __future__ import annotations

import math

import numpy as np
import pytest

import granmix
from reference import classical_hard_spheres as chs
from reference import kineticgas as kgt

TABLE = kgt.load()
NMAX_VECTOR, NMAX_TENSOR = 6, 5
MIXTURE_SETS = ("gmd06", "survey", "one_component", "isotopic")


def _rows(sets=MIXTURE_SETS, N=None):
    mask = np.isin(TABLE["set"], sets)
    if N is not None:
        mask &= TABLE["N"] == N
    return {k: v[mask] for k, v in TABLE.items()}


def _rho(t):
    return t["x1"] * t["mass_ratio"] + (1.0 - t["x1"])


def test_provenance_header():
    text = "\n".join(kgt.header())
    assert "REFERENCE" in text
    assert "pykingas 2.0.0" in text
    assert "tools/reference/kineticgas_table.py" in text
    assert "--out tests/reference/kineticgas_hard_spheres.csv" in text


def test_table_contents():
    sets = set(TABLE["set"])
    assert {"gmd06", "survey", "one_component", "isotopic", "tracer"} <= sets
    assert len(np.unique(np.c_[_rows(("survey",))["mass_ratio"], _rows(("survey",))["size_ratio"]], axis=0)) >= 20
    g = _rows(("gmd06",), N=1)
    assert sorted(g["mass_ratio"]) == [0.5, 1.0, 2.0, 4.0]
    assert np.all(g["size_ratio"] == 1.0) and np.all(g["x1"] == 0.2)
    assert set(TABLE["N"]) == set(range(1, NMAX_VECTOR + 1))
    assert np.all(TABLE["m_D"] == TABLE["N"]) and np.all(TABLE["m_lambda"] == TABLE["N"] - 1)
    # viscosity is stored only where KineticGas's integer factorial does not overflow
    assert np.all(np.isnan(TABLE["eta"][TABLE["N"] > NMAX_TENSOR]))
    assert np.all(np.isfinite(TABLE["eta"][TABLE["N"] <= NMAX_TENSOR]))
    # no heat polynomial at N = 1
    n1 = TABLE["N"] == 1
    for k in ("Dprime", "lambda", "kappa", "kappa_T", "k_T", "alpha_T"):
        assert np.all(TABLE[k][n1] == 0.0)


def test_pressure_diffusion_is_tied_to_D():
    """Elastic gas: j1 ∝ d12 = ∇x1 + x1(1 − m1/mbar)∇ln p at every order, so
    Dp = m1 m2 n x1 (1 − m1/mbar) D / rho^2 (granmix units: m2 = n = 1, mbar = rho)."""
    t = TABLE
    rho, mu, x1 = _rho(t), t["mass_ratio"], t["x1"]
    expect = mu * x1 * (1 - mu / rho) * t["D"] / rho**2
    np.testing.assert_allclose(t["Dp"], expect, rtol=1e-12, atol=1e-15)


def test_onsager_and_heat_flux_structure():
    """kappa_T (from the heat flux) = alpha_T (from the mass flux), and lambda, D'', L follow from
    (kappa, kappa_T, D, Dp, D') through J_q = q - (5/2) T sum j_i/m_i (L_p = 0, elastic)."""
    t = _rows(N=None)
    t = {k: v[t["N"] >= 2] for k, v in t.items()}
    rho, mu = _rho(t), t["mass_ratio"]
    np.testing.assert_allclose(t["kappa_T"], t["alpha_T"], rtol=1e-9, atol=1e-12)
    A = rho * t["kappa_T"] / mu + 2.5 * (1 / mu - 1)          # p = T = n = m2 = 1
    Ascale = rho * np.abs(t["kappa_T"]) / mu + 2.5 * (1 / mu + 1)
    np.testing.assert_allclose(t["lambda"], t["kappa"] + A * rho * t["Dprime"], rtol=1e-12)
    np.testing.assert_allclose(t["Dpp"], A * mu / rho * t["D"], rtol=0, atol=1e-12 * np.max(Ascale * t["D"]))
    np.testing.assert_allclose(t["L"], A * rho * t["Dp"], rtol=0, atol=1e-12 * np.max(Ascale * np.abs(t["Dp"])))
    np.testing.assert_allclose(t["k_T"], rho**2 * t["Dprime"] / (mu * t["D"]), rtol=1e-12, atol=1e-15)
    np.testing.assert_allclose(t["alpha_T"], t["k_T"] / (t["x1"] * (1 - t["x1"])), rtol=1e-12, atol=1e-14)


def test_successive_approximations_increase():
    """Variational property of the elastic Chapman–Enskog brackets: [D12]_m, [eta]_m, [lambda]_m
    do not decrease with m (CC70 Sec. 7.51); also catches garbage from the factorial overflow."""
    for key in {(s, mu, om, x) for s, mu, om, x in zip(TABLE["set"], TABLE["mass_ratio"], TABLE["size_ratio"], TABLE["x1"])}:
        rows = kgt.select(TABLE, set=key[0], mass_ratio=key[1], size_ratio=key[2], x1=key[3])
        order = np.argsort(rows["N"])
        for col, nmin, nmax in (("D", 1, NMAX_VECTOR), ("kappa", 2, NMAX_VECTOR), ("eta", 1, NMAX_TENSOR)):
            v = rows[col][order][nmin - 1:nmax]
            assert np.all(np.diff(v) >= -1e-13 * v[-1]), (key, col, v)


def test_one_component_values():
    t = _rows(("one_component",))
    inv = 1.0 / math.sqrt(math.pi)
    by_n = {int(n): i for i, n in enumerate(t["N"])}
    # first approximations (elastic, m = sigma = n = T = 1)
    assert t["D"][by_n[1]] == pytest.approx(3.0 / 8.0 * inv, rel=1e-12)
    assert t["eta"][by_n[1]] == pytest.approx(5.0 / 16.0 * inv, rel=1e-12)
    assert t["kappa"][by_n[2]] == pytest.approx(75.0 / 64.0 * inv, rel=1e-12)
    # mechanically identical species: no pressure/thermal diffusion, no Dufour effect
    for k in ("Dp", "Dprime", "Dpp", "L", "kappa_T", "alpha_T"):
        assert np.all(np.abs(t[k]) < 1e-14), k
    np.testing.assert_allclose(t["lambda"][t["N"] >= 2], t["kappa"][t["N"] >= 2], rtol=1e-14)
    # classical exact ratios of the second approximations (tests/reference/classical_hard_spheres.py)
    assert t["D"][by_n[2]] / t["D"][by_n[1]] == pytest.approx(chs.SELF_DIFFUSION_RATIOS_3D[2], rel=1e-11)
    assert t["eta"][by_n[2]] / t["eta"][by_n[1]] == pytest.approx(chs.VISCOSITY_RATIOS_3D[2], rel=1e-11)
    assert t["kappa"][by_n[3]] / t["kappa"][by_n[2]] == pytest.approx(chs.CONDUCTIVITY_RATIOS_3D[2], rel=1e-11)
    # every order against the exact rationals computed in classical_hard_spheres
    for m, r in chs.SELF_DIFFUSION_RATIOS_3D.items():
        if m <= NMAX_VECTOR:
            assert t["D"][by_n[m]] / t["D"][by_n[1]] == pytest.approx(r, rel=1e-10), m
    for m, r in chs.VISCOSITY_RATIOS_3D.items():
        if m <= NMAX_TENSOR:
            assert t["eta"][by_n[m]] / t["eta"][by_n[1]] == pytest.approx(r, rel=1e-10), m
    for m, r in chs.CONDUCTIVITY_RATIOS_3D.items():
        if m + 1 <= NMAX_VECTOR:
            assert t["kappa"][by_n[m + 1]] / t["kappa"][by_n[2]] == pytest.approx(r, rel=1e-10), m


def _isotopic_limit(N):
    """alpha_T/delta, delta = (m1 − m2)/(m1 + m2), extrapolated to delta -> 0 from mass ratios 1.001
    and 1.0001 (alpha_T/delta is even in delta: extrapolation in delta²)."""
    vals = []
    for mu in (1.001, 1.0001):
        t = kgt.select(TABLE, set="isotopic", mass_ratio=mu, x1=0.5, N=N)
        delta = (mu - 1) / (mu + 1)
        vals.append((delta**2, t["alpha_T"][0] / delta))
    (da, fa), (db, fb) = vals
    return fb + (fb - fa) * db / (da - db)


def test_isotopic_thermal_diffusion():
    """alpha_T ≈ A_m (m1 − m2)/(m1 + m2) for a nearly isotopic pair; A_1 = 105/118 (CC's first
    approximation = KineticGas N = 2), and the higher orders stored in classical_hard_spheres."""
    assert _isotopic_limit(2) == pytest.approx(chs.ISOTOPIC_ALPHA_T_FIRST, rel=1e-9)
    for m, a in chs.ISOTOPIC_ALPHA_T_BY_ORDER.items():
        assert _isotopic_limit(m + 1) == pytest.approx(a, rel=1e-9), m
    # odd in the mass difference (mass ratios 1.001 and 0.999 carry opposite deltas)
    for N in range(2, NMAX_VECTOR + 1):
        f = [kgt.select(TABLE, set="isotopic", mass_ratio=mu, x1=0.5, N=N)["alpha_T"][0] / ((mu - 1) / (mu + 1))
             for mu in (1.001, 0.999)]
        assert f[0] == pytest.approx(f[1], rel=1e-8)


# ----------------------------------------------------------------------- granmix at first order
def _granmix(t):
    r = granmix.evaluate(t["mass_ratio"], t["size_ratio"], t["x1"], alpha=1.0)
    assert np.all(r["status"].values == 0)
    return r


@pytest.mark.parametrize("sets", [MIXTURE_SETS, ("tracer",)])
def test_first_order_D_Dp_eta_equal_granmix(sets):
    """granmix's elastic D = n[D12]_1, Dp and eta = [eta]_1 (first Sonine) = KineticGas N = 1."""
    t = _rows(sets, N=1)
    r = _granmix(t)
    np.testing.assert_allclose(t["D"], r["D"].values, rtol=1e-10)
    np.testing.assert_allclose(t["eta"], r["eta"].values, rtol=1e-10)
    np.testing.assert_allclose(t["Dp"], r["Dp"].values, rtol=1e-10, atol=1e-10 * np.max(np.abs(t["Dp"])))
    # and granmix has no elastic thermal diffusion, whereas the first heat order does
    assert np.all(r["Dprime"].values == 0.0)


def test_first_heat_order_kappa_kappaT_equal_granmix():
    """granmix's elastic kappa and Dufour kappa_T (second-Sonine heat flux of GMD06) equal the
    Chapman–Cowling first approximations [lambda]_1 and [alpha_T]_1 = KineticGas N = 2."""
    t = _rows(N=2)
    r = _granmix(t)
    np.testing.assert_allclose(t["kappa"], r["kappa"].values, rtol=1e-10)
    np.testing.assert_allclose(t["kappa_T"], r["kappa_T"].values, rtol=1e-10, atol=1e-12)


def test_granmix_heat_flux_is_not_a_chapman_cowling_order():
    """granmix's lambda, D'', L mix orders (first-Sonine mass flux inside the second-Sonine heat
    flux, D' = 0): they equal the Onsager combination of [kappa]_1, [kappa_T]_1 with the N = 1 D, Dp
    (so they match no single N); this pins down what the order-N solver must change."""
    t1, t2 = _rows(N=1), _rows(N=2)
    r = _granmix(t1)
    rho, mu = _rho(t1), t1["mass_ratio"]
    A = rho * t2["kappa_T"] / mu + 2.5 * (1 / mu - 1)
    np.testing.assert_allclose(r["lambda"].values, t2["kappa"], rtol=1e-10)
    np.testing.assert_allclose(r["Dpp"].values, A * mu / rho * t1["D"], rtol=1e-9, atol=1e-12)
    np.testing.assert_allclose(r["L"].values, A * rho * t1["Dp"], rtol=1e-9, atol=1e-12)
