"""granmix.evaluate: broadcasting, labels, invalid inputs, status flags, options."""

import numpy as np
import pytest
import xarray as xr

import granmix
from granmix import status as st


def test_scalar_result_is_indexable_by_every_output_name():
    r = granmix.evaluate(mass_ratio=4, size_ratio=1, x1=0.2, alpha=0.9)
    for name in granmix.OUTPUT_NAMES:
        assert name in r
        assert r[name].shape == ()
    assert str(r["status_text"].values) == "ok"
    assert r["eta"].attrs["units"]
    assert r.attrs["cumulants"] == 1 and r.attrs["dimension"] == 3


def test_broadcasting_like_numpy():
    r = granmix.evaluate(np.array([0.5, 1.0, 4.0])[:, None], 1.0, 0.2, alpha=np.linspace(0.5, 1, 4))
    assert r["gamma"].shape == (3, 4)
    assert r["gamma"].dims == ("dim_0", "dim_1")
    single = granmix.evaluate(4.0, 1.0, 0.2, alpha=0.5)
    assert float(r["kappa"][2, 0]) == pytest.approx(float(single["kappa"]), rel=1e-14)


def test_xarray_inputs_broadcast_by_dimension_name():
    mu = xr.DataArray([0.5, 4.0], dims="mu", coords={"mu": [0.5, 4.0]})
    al = xr.DataArray([0.6, 0.9, 1.0], dims="alpha", coords={"alpha": [0.6, 0.9, 1.0]})
    r = granmix.evaluate(mu, 1.0, 0.2, alpha=al)
    assert r["D"].dims == ("mu", "alpha")
    assert float(r["D"].sel(mu=4.0, alpha=0.9)) == pytest.approx(float(granmix.evaluate(4.0, 1, 0.2, alpha=0.9)["D"]))


@pytest.mark.parametrize(
    "key, value, name",
    [
        ("alpha", 1.2, "alpha"),
        ("alpha", 0.0, "alpha"),
        ("alpha22", 1.2, "alpha22"),
        ("x1", 1.0, "x1"),
        ("x1", 0.0, "x1"),
        ("mass_ratio", -1.0, "mass_ratio"),
        ("size_ratio", 0.0, "size_ratio"),
        ("T", 0.0, "T"),
        ("n", float("nan"), "n"),
        ("m2", "heavy", "m2"),
        ("m2", True, "m2"),
    ],
)
def test_bad_input_raises_value_error_naming_parameter_and_range(key, value, name):
    """errors="raise": the message names the parameter as given, its value and its range,
    for a scalar and for the same value inside an array (then with its index)."""
    if key in ("alpha11", "alpha22", "alpha12"):
        args = dict(mass_ratio=2.0, size_ratio=1.0, x1=0.3, alpha11=0.9, alpha22=0.9, alpha12=0.9)
    else:
        args = dict(mass_ratio=2.0, size_ratio=1.0, x1=0.3, alpha=0.9)
    with pytest.raises(ValueError, match=rf"^invalid {name}=\S+: must be a finite number in [\[(]"):
        granmix.evaluate(**dict(args, **{key: value}), errors="raise")
    with pytest.raises(ValueError, match=rf"^invalid {name}=\S+ at index \(1,\): must be a finite number in [\[(]"):
        granmix.evaluate(**dict(args, **{key: np.array([0.5, value], dtype=object)}), errors="raise")


def test_one_error_policy_for_scalars_and_arrays():
    """Default errors="flag": a bad scalar gives NaN and status invalid_input exactly like the
    same value in a one-element array (issue 11; a bad scalar used to raise)."""
    scalar = granmix.evaluate(2.0, 1.0, 1.3, alpha=0.9)
    array = granmix.evaluate(2.0, 1.0, [1.3], alpha=0.9)
    assert int(scalar["status"]) == st.INVALID_INPUT == int(array["status"][0])
    assert str(scalar["status_text"].values) == "invalid_input"
    for k in granmix.OUTPUT_NAMES[1:]:
        assert np.isnan(float(scalar[k])) and np.isnan(float(array[k][0])), k
    for kw in (dict(x1=1.3), dict(x1=[1.3])):
        with pytest.raises(ValueError, match="invalid x1=1.3"):
            granmix.evaluate(2.0, 1.0, alpha=0.9, errors="raise", **kw)
    with pytest.raises(ValueError, match="invalid errors='ignore'"):
        granmix.evaluate(2.0, 1.0, 0.3, alpha=0.9, errors="ignore")


def test_array_bad_points_are_nan_with_status_and_the_rest_is_computed():
    alpha = np.array([0.9, 1.5, np.nan, 0.7])
    x1 = np.array([0.2, 0.2, 0.2, 1.2])
    r = granmix.evaluate(4.0, 1.0, x1, alpha=alpha)
    code = r["status"].values
    assert code[0] == 0
    assert np.all(code[1:] & st.INVALID_INPUT)
    assert np.isnan(r["gamma"].values[1:]).all() and np.isfinite(r["gamma"].values[0])
    assert list(r["status_text"].values) == ["ok", "invalid_input", "invalid_input", "invalid_input"]
    mixed = granmix.evaluate(4.0, 1.0, 0.2, alpha=np.array([0.9, "x"], dtype=object))
    assert mixed["status"].values.tolist() == [0, st.INVALID_INPUT]


def test_alpha_and_separate_coefficients_are_exclusive():
    with pytest.raises(ValueError, match="either alpha"):
        granmix.evaluate(1, 1, 0.5, 0.9, 0.9, 0.9, alpha=0.9)
    with pytest.raises(ValueError, match="alpha22"):
        granmix.evaluate(1, 1, 0.5, alpha11=0.9, alpha12=0.9)


def test_dimension_validated():
    with pytest.raises(ValueError, match="dimension"):
        granmix.evaluate(1, 1, 0.5, alpha=0.9, dimension=4)


def test_sonine_breakdown_is_flagged_not_hidden():
    """Extreme mass ratio and strong dissipation: the heat-flux determinant crosses zero.
    The point keeps its values, but its status says where the approximation failed."""
    alpha = np.linspace(0.05, 1.0, 96)
    r = granmix.evaluate(1000.0, 1.0, 0.5, alpha=alpha, cumulants=False)
    code = r["status"].values
    assert np.all(code[alpha > 0.999] == 0)
    flagged = code != 0
    assert flagged.any()
    bad = code & (st.HEAT_SINGULAR | st.KAPPA_NONPOSITIVE | st.LAMBDA_NONPOSITIVE | st.DIFFUSION_SINGULAR
                  | st.VISCOSITY_SINGULAR | st.ETA_NONPOSITIVE | st.D_NONPOSITIVE)
    assert np.all((bad != 0) == flagged)
    # the flag marks a real breakdown: kappa changes sign or a determinant is non-positive
    assert np.all(np.isfinite(r["gamma"].values))


def test_equipartition_option():
    r = granmix.evaluate(4.0, 1.0, 0.2, alpha=0.7, equipartition=True, cumulants=False)
    assert float(r["gamma"]) == 1.0 and float(r["dgamma_dx1"]) == 0.0
    from granmix.theory.hcs import partial_cooling_rates
    from granmix.theory.parameters import mixture

    z1, z2 = partial_cooling_rates(mixture(4.0, 1.0, 0.2, 0.7, 0.7, 0.7, 3), 1.0, 0.0, 0.0, 3)
    assert float(r["zeta_star"]) == pytest.approx(0.2 * z1 + 0.8 * z2, rel=1e-14)
    full = granmix.evaluate(4.0, 1.0, 0.2, alpha=0.7, cumulants=False)
    assert abs(float(full["Dprime_star"]) - float(r["Dprime_star"])) > 1e-3  # Fig. 3: gamma matters
    same = granmix.evaluate(4.0, 1.0, 0.2, alpha=1.0, equipartition=True, cumulants=False)
    ref = granmix.evaluate(4.0, 1.0, 0.2, alpha=1.0, cumulants=False)
    for k in ("D", "kappa", "eta"):
        assert float(same[k]) == pytest.approx(float(ref[k]), rel=1e-13)
