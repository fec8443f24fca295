"""The Sonine-order-N solver and the HCS of order K through the public API (granmix.evaluate).

Exact properties: Onsager reciprocity in the elastic limit at every consistent order, the
label-exchange symmetry, unit-system independence, batch robustness; the first order equals
the GMD06 closed forms.
"""

from __future__ import annotations

import numpy as np
import pytest

import granmix

STATE = dict(mass_ratio=4.0, size_ratio=1.3, x1=0.3)


def _thermal_diffusion_factor(r, mass_ratio, x1):
    """alpha_T = k_T/(x1 x2), k_T = rho^2 D'/(m1 m2 n D) (units m2 = n = T = 1)."""
    m1, m2 = mass_ratio, 1.0
    rho = x1 * m1 + (1 - x1) * m2
    return rho**2 * float(r["Dprime"]) / (m1 * m2 * float(r["D"])) / (x1 * (1 - x1))


@pytest.mark.parametrize("d", [2, 3])
@pytest.mark.parametrize("N", [2, 3, 5, 8])
def test_elastic_onsager_reciprocity_at_every_order(d, N):
    """Elastic collisions: the Dufour coefficient equals the thermal-diffusion factor and the
    full Onsager measures vanish, order by order (they do not for GMD06's mixed orders)."""
    r = granmix.evaluate(**STATE, alpha=1.0, dimension=d, sonine_order=N)
    assert str(r.status_text.values) == "ok"
    assert float(r.kappa_T) == pytest.approx(_thermal_diffusion_factor(r, STATE["mass_ratio"], STATE["x1"]), rel=1e-12)
    assert abs(float(r.P_full)) < 1e-13 and abs(float(r.R_full)) < 1e-13
    g = granmix.evaluate(**STATE, alpha=1.0, dimension=d)
    assert abs(float(g.P_full)) > 1e-3   # GMD06: D' is first-order (zero), D'' second-order


@pytest.mark.parametrize("d", [2, 3])
def test_first_order_through_the_api_equals_gmd06(d):
    kw = dict(mass_ratio=[0.3, 4.0], size_ratio=[1.2, 0.7], x1=[0.6, 0.2], alpha11=0.7, alpha22=0.85, alpha12=0.8,
              dimension=d)
    a = granmix.evaluate(**kw, sonine_order=1)
    b = granmix.evaluate(**kw)
    for k in ("D", "Dp", "Dprime", "eta", "nu_star", "gamma", "zeta_star", "c1", "c2"):
        np.testing.assert_allclose(a[k].values, b[k].values, rtol=1e-12, err_msg=k)
    assert a.attrs["model"] == f"Sonine-1, cumulant-HCS, d={d}" and a.attrs["sonine_order"] == 1


@pytest.mark.parametrize("opts", [dict(sonine_order=4), dict(hcs_order=2), dict(sonine_order=3, hcs_order=3)])
def test_label_exchange_symmetry(opts):
    """Exchanging the species is the same mixture: D, eta, lambda, L, kappa equal; Dp, D', D''
    change sign (dimensional, the same units m2 = sigma2 = n = T = 1 after rescaling)."""
    mu, om, x1, a11, a22, a12 = 3.0, 1.4, 0.3, 0.7, 0.85, 0.8
    a = granmix.evaluate(mu, om, x1, a11, a22, a12, **opts)
    # exchanged: species 2 is now "1": mass ratio 1/mu, unit of mass m1 = mu, diameter sigma1 = om
    b = granmix.evaluate(1 / mu, 1 / om, 1 - x1, a22, a11, a12, m2=mu, sigma2=om, **opts)
    for k in ("D", "eta", "lambda", "L", "kappa", "zeta_star"):
        assert float(b[k]) == pytest.approx(float(a[k]), rel=1e-10), k
    for k in ("Dp", "Dprime", "Dpp"):
        assert float(b[k]) == pytest.approx(-float(a[k]), rel=1e-10), k
    assert float(b["a3_1"]) == pytest.approx(float(a["a3_2"]), rel=1e-10, abs=1e-15)


@pytest.mark.parametrize("opts", [dict(sonine_order=6), dict(hcs_order=3, hcs_closure="quadratic")])
def test_reduced_outputs_do_not_depend_on_the_unit_system(opts):
    base = granmix.evaluate(**STATE, alpha=0.7, **opts)
    ext = granmix.evaluate(**STATE, alpha=0.7, n=1e300, sigma2=1e-200, T=1e-250, m2=1e250, **opts)
    for k in ("gamma", "zeta_star", "D_star", "Dp_star", "Dprime_star", "Dpp_star", "L_star", "lambda_star",
              "eta_star", "kappa_T", "Lp_star", "k_perp_c", "k_par_c", "a3_1"):
        assert float(ext[k]) == float(base[k]), k


@pytest.mark.parametrize("opts", [dict(sonine_order=4), dict(hcs_order=2), dict(hcs_order=4, sonine_order=2)])
def test_batch_never_dies_and_flags_breakdown(opts):
    """Extreme but valid states and invalid ones in one batch: no exception, NaN plus status."""
    mu = np.array([1e-3, 1e3, 10.0, 0.1, 4.0, 4.0, -1.0])
    r = granmix.evaluate(mu, [0.1, 10.0, 0.5, 2.0, 1.0, 1.0, 1.0], [0.999, 1e-4, 0.1, 0.5, 0.2, 0.2, 0.2],
                         [0.05, 0.05, 0.5, 0.3, 0.9, 1.0, 0.9], [0.05, 0.9, 0.5, 0.3, 0.9, 1.0, 0.9], 0.5, **opts)
    texts = [str(s) for s in r.status_text.values]
    assert texts[-1] == "invalid_input" and np.isnan(float(r.D[-1]))
    assert texts[4] == "ok" and texts[5] == "ok"
    assert "hcs_untrusted" in texts[0] or "gamma_unsolved" in texts[0]


def _one_component_rows():
    import csv
    from pathlib import Path

    path = Path(__file__).resolve().parents[1] / "reference" / "one_component_sonine.csv"
    rows = list(csv.reader(line for line in open(path) if not line.startswith("#")))
    return [dict(zip(rows[0], r)) for r in rows[1:]]


@pytest.mark.parametrize("row", _one_component_rows(),
                         ids=lambda r: f"d{r['dimension']}-N{r['N']}-{r['hcs']}-a{r['alpha']}")
def test_equivalent_species_are_the_one_component_gas_at_the_same_order(row):
    """Mechanically equivalent species (any x1) at Sonine order N = the single granular gas at
    order N: eta, kappa + n L_p (BDKS kappa), T L_p (BDKS mu), kappa, from the independent
    sympy derivation tools/derive/one_component_sonine.py (reference) -- 1e-10."""
    d, N, al = int(row["dimension"]), int(row["N"]), float(row["alpha"])
    r = granmix.evaluate(1.0, 1.0, 0.3, alpha=al, dimension=d, sonine_order=N,
                         hcs_order=1 if row["hcs"] == "linear_c" else 0)
    for key in ("eta", "kappa_bar", "L_p", "kappa"):
        ref = float(row[key])
        assert float(r[key]) == pytest.approx(ref, rel=1e-10, abs=1e-13), key
    assert float(r["c1"]) == pytest.approx(float(row["c"]), rel=1e-12, abs=1e-15)


# ---- truncation-error estimates (granmix.analyses.truncation) ------------------------------------


def _reference_rows(d, hcs, alpha):
    rows = {int(r["N"]): r for r in _one_component_rows()
            if int(r["dimension"]) == d and r["hcs"] == hcs and float(r["alpha"]) == alpha}
    assert sorted(rows) == [1, 2, 3]
    return rows


@pytest.mark.parametrize("d", [3, 2])
def test_truncation_estimate_is_the_change_between_reference_orders(d):
    """At N = 3 the estimate of eta and kappa + n L_p is |X_3 - X_2| of the independent one-component
    sympy Galerkin solution (tools/derive/one_component_sonine.py, reference) -- and at alpha = 0.5
    the heat-flux change is large enough to flag the point (the first Sonine kappa is far from
    converged at strong dissipation; Montanero, Santos & Garzo, Physica A 376, 75 (2007))."""
    rows = _reference_rows(d, "linear_c", 0.5)
    r = granmix.evaluate(1.0, 1.0, 0.3, alpha=0.5, dimension=d, sonine_order=3, truncation_error=True)
    for key in ("eta", "kappa_bar"):
        ref = abs(float(rows[3][key]) - float(rows[2][key]))
        assert float(r[key + "_truncation"]) == pytest.approx(ref, rel=1e-8, abs=1e-13), key
    assert abs(float(rows[3]["kappa_bar"]) - float(rows[2]["kappa_bar"])) > 0.05 * float(rows[3]["kappa_bar"])
    assert "sonine_unconverged" in str(r["status_text"].values)
    # heat-flux coefficients have no estimate at N = 2 (no heat flux at N = 1); eta has one
    r2 = granmix.evaluate(1.0, 1.0, 0.3, alpha=0.5, dimension=d, sonine_order=2, truncation_error=True)
    assert np.isnan(float(r2["lambda_truncation"])) and np.isnan(float(r2["kappa_truncation"]))
    ref = abs(float(rows[2]["eta"]) - float(rows[1]["eta"]))
    assert float(r2["eta_truncation"]) == pytest.approx(ref, rel=1e-8)


def test_truncation_estimate_bounds_the_error_where_the_series_converges():
    """Elastic mixture (geometric convergence): at N = 4 and 6 the estimate is larger than the
    actual error against N = 12 (independent: a separate, higher-order solve); at N = 6 it is
    below 1e-3 relative for D, eta, lambda, kappa, D', and the point is not flagged."""
    state = dict(mass_ratio=4.0, size_ratio=1.5, x1=0.2, alpha=1.0)
    conv = granmix.evaluate(**state, sonine_order=12)
    for order in (4, 6):
        r = granmix.evaluate(**state, sonine_order=order, truncation_error=True)
        assert int(r["status"]) == 0
        for key in ("D", "eta", "lambda", "kappa", "Dprime"):
            err, est = abs(float(r[key]) - float(conv[key])), float(r[key + "_truncation"])
            assert err < est, (order, key)
            if order == 6:
                assert est < 1e-3 * abs(float(r[key])), key


def test_truncation_error_needs_an_order():
    with pytest.raises(ValueError, match="truncation_error=True needs sonine_order >= 2"):
        granmix.evaluate(1.0, 1.0, 0.3, alpha=0.9, truncation_error=True)
    with pytest.raises(ValueError, match="truncation_error"):
        granmix.evaluate(1.0, 1.0, 0.3, alpha=0.9, sonine_order=3, truncation_error="yes")


def test_truncation_estimates_are_the_same_on_the_dask_and_threaded_paths():
    xr = pytest.importorskip("xarray")
    pytest.importorskip("dask")
    alpha = np.linspace(0.5, 1.0, 6)
    eager = granmix.evaluate(4, 1, 0.2, alpha=alpha, sonine_order=4, truncation_error=True, threads=2)
    lazy = granmix.evaluate(4, 1, 0.2, alpha=xr.DataArray(alpha, dims="alpha").chunk(3), sonine_order=4,
                            truncation_error=True)
    serial = granmix.evaluate(4, 1, 0.2, alpha=alpha, sonine_order=4, truncation_error=True, threads=1)
    lazy = lazy.compute()
    for name in ("status", "kappa", "kappa_truncation", "D_truncation"):
        np.testing.assert_array_equal(eager[name].values, serial[name].values)
        np.testing.assert_array_equal(lazy[name].values, serial[name].values)
    assert "sonine_unconverged" in str(serial["status_text"].values[0])
