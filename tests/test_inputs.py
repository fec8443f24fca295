"""The input layer (granmix.inputs): restitution rule, strict validation, error policy,
reduction scales."""

import math

import numpy as np
import pytest

import granmix
from granmix import inputs


def test_restitution_rule():
    vals, names = inputs.resolve_restitution(alpha=0.7)
    assert vals == {"alpha11": 0.7, "alpha22": 0.7, "alpha12": 0.7} and set(names.values()) == {"alpha"}
    vals, names = inputs.resolve_restitution(alpha11=0.7, alpha22=0.8, alpha12=0.9)
    assert vals == {"alpha11": 0.7, "alpha22": 0.8, "alpha12": 0.9} and names["alpha22"] == "alpha22"
    with pytest.raises(ValueError, match="give either alpha or alpha11/alpha22/alpha12, not both"):
        inputs.resolve_restitution(alpha=0.7, alpha12=0.9)
    with pytest.raises(ValueError,
                       match=r"missing restitution coefficient\(s\): --alpha11, --alpha12 \(or give --alpha\)"):
        inputs.resolve_restitution(alpha22=0.9, option_prefix="--")


@pytest.mark.parametrize("value", [True, False, np.bool_(True), None, "abc", [0.5], float("inf")])
def test_validate_scalar_rejects_non_numbers(value):
    with pytest.raises(ValueError, match=r"^invalid alpha11=.*: must be a finite number in \(0, 1\]$"):
        inputs.validate_scalar("alpha11", value)


def test_validate_scalar_accepts_numbers_and_numeric_strings():
    assert inputs.validate_scalar("x1", "0.25") == 0.25
    assert inputs.validate_scalar("alpha12", np.float32(1.0)) == 1.0
    assert inputs.validate_scalar("m2", 7) == 7.0


def test_booleans_are_invalid_in_arrays_too():
    r = granmix.evaluate(2.0, 1.0, 0.3, alpha=np.array([0.9, True], dtype=object))
    assert r["status"].values.tolist() == [0, granmix.status.INVALID_INPUT]


def test_prepare_reports_the_first_invalid_parameter_in_input_order():
    vals = dict(mass_ratio=1.0, size_ratio=[1.0, 2.0, -3.0], x1=[0.5, 2.0, 0.5], alpha11=0.9, alpha22=0.9,
                alpha12=0.9, m2=1.0, sigma2=1.0, n=1.0, T=1.0)
    with pytest.raises(ValueError,
                       match=r"^invalid size_ratio=-3.0 at index \(2,\): must be a finite number in \(0, inf\)$"):
        inputs.prepare(vals, errors="raise")
    b = inputs.prepare(vals)
    assert b.valid.tolist() == [True, False, False] and b.shape == (3,) and b.dims == ("point",)


def test_reduction_scales_against_their_definitions():
    rng = np.random.default_rng(3)
    mu, om, m2, s2, n, T = (10 ** rng.uniform(-2, 2, 20) for _ in range(6))
    m1, s1 = mu * m2, om * s2
    s12 = inputs.sigma12(om, s2)
    np.testing.assert_allclose(s12, (s1 + s2) / 2, rtol=1e-15)
    v0 = inputs.thermal_speed(mu, m2, T)
    np.testing.assert_allclose(v0, np.sqrt(2 * T * (m1 + m2) / (m1 * m2)), rtol=1e-14)
    for d in (2, 3):
        nu0 = inputs.reference_frequency(n, s12, v0, d)
        np.testing.assert_allclose(nu0, math.sqrt(math.pi) * n * s12 ** (d - 1) * v0, rtol=1e-14)
        np.testing.assert_allclose(inputs.mean_free_path(n, s12, d) * nu0, v0, rtol=1e-14)  # nu0 = v0/l_H


def test_areal_density_is_finite_for_extreme_units():
    """n sigma^2 = 1e-100 is representable although sigma^2 = 1e-400 is not."""
    assert inputs.areal_density(1e300, 1e-200, 3) == pytest.approx(1e-100, rel=1e-14)
    assert inputs.mean_free_path(1e300, 1e-200, 3) == pytest.approx(1e100 / math.sqrt(math.pi), rel=1e-14)


def test_relabelled_is_an_involution():
    vals = dict(mass_ratio=4.0, size_ratio=2.0, x1=0.25, alpha11=0.8, alpha22=0.9, alpha12=0.7, m2=1.5,
                sigma2=0.5, n=2.0, T=3.0)
    back = inputs.relabelled(inputs.relabelled(vals))
    for k, v in vals.items():
        assert back[k] == pytest.approx(v, rel=1e-15), k


@pytest.mark.parametrize("value", ["raise ", "Flag", None, 1])
def test_error_policy_is_validated(value):
    with pytest.raises(ValueError, match="invalid errors="):
        inputs.check_error_policy(value)
