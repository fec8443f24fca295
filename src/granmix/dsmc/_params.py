"""Parameter validation and derived mechanical quantities for the DSMC validator.

Validation and reduction scales are those of :mod:`granmix.inputs` (one input layer for
the API, the command line and the DSMC).

Units used throughout ``granmix.dsmc``: m2 = 1, sigma2 = 1, total number density
n = 1 (in the tracer mode the *bath* density n2 = 1) and, for the dimensional
transport coefficients, T = 1.  Species 1 has m1 = mass_ratio, sigma1 = size_ratio.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass

import numpy as np

from ..inputs import check_dimension as inputs_check_dimension
from ..inputs import reference_frequency, sigma12, thermal_speed, validate_scalar

__all__ = ["MixtureParams", "validate_mixture", "collision_frequency_unit"]


def check_alpha(name: str, value) -> float:
    """A restitution coefficient in (0, 1] (validation of :mod:`granmix.inputs`)."""
    return validate_scalar(name, value, spec_name="alpha")


def check_positive(name: str, value) -> float:
    """A finite positive number (validation of :mod:`granmix.inputs`)."""
    return validate_scalar(name, value, spec_name="mass_ratio")


def check_int(name: str, value, lo: int, hi: int | None = None) -> int:
    rng_txt = f"[{lo}, {'inf' if hi is None else hi}]"
    if isinstance(value, bool) or not isinstance(value, (int, np.integer)):
        if isinstance(value, float) and value.is_integer():
            value = int(value)
        else:
            raise ValueError(f"{name} must be an integer in {rng_txt}, got {value!r}")
    value = int(value)
    if value < lo or (hi is not None and value > hi):
        raise ValueError(f"{name} must be an integer in {rng_txt}, got {value!r}")
    return value


def check_dimension(value) -> int:
    """2 or 3 (:func:`granmix.inputs.check_dimension`; integral floats accepted here)."""
    if isinstance(value, float) and value.is_integer():
        value = int(value)
    return inputs_check_dimension(value)


@dataclass(frozen=True)
class MixtureParams:
    """Validated mechanical parameters of the binary mixture (units m2 = sigma2 = 1)."""

    mass_ratio: float
    size_ratio: float
    x1: float
    alpha11: float
    alpha22: float
    alpha12: float
    dimension: int

    # --- derived quantities -------------------------------------------------
    @property
    def m1(self) -> float:
        return self.mass_ratio

    @property
    def m2(self) -> float:
        return 1.0

    @property
    def sigma11(self) -> float:
        return self.size_ratio

    @property
    def sigma22(self) -> float:
        return 1.0

    @property
    def sigma12(self) -> float:
        return float(sigma12(self.size_ratio, 1.0))

    def v0(self, T: float = 1.0) -> float:
        """Thermal speed v0 = sqrt(2 T (m1 + m2) / (m1 m2)) (:func:`granmix.inputs.thermal_speed`)."""
        return float(thermal_speed(self.mass_ratio, 1.0, T))

    def nu0(self, T: float = 1.0, n: float = 1.0) -> float:
        """Collision-frequency unit nu0 = sqrt(pi) n sigma12^(d-1) v0 (all d)."""
        return collision_frequency_unit(n, self.sigma12, self.dimension, self.v0(T))

    def as_attrs(self) -> dict:
        return asdict(self)


def collision_frequency_unit(n: float, sigma12: float, d: int, v0: float) -> float:
    """nu0 = sqrt(pi) n sigma12^(d-1) v0 (:func:`granmix.inputs.reference_frequency`)."""
    return float(reference_frequency(n, sigma12, v0, d))


def validate_mixture(mass_ratio, size_ratio, x1, alpha11, alpha22, alpha12, dimension=3, *,
                     tracer: bool = False) -> MixtureParams:
    """Validate the physical parameters; raise ``ValueError`` naming the parameter.

    The rules, ranges and messages are those of :mod:`granmix.inputs` (the API and the
    command line): every mixture parameter is required, as in :func:`granmix.evaluate`.
    In the tracer mode (x1 -> 0, ``tracer=True``) ``x1`` is ignored and stored as 0.
    """
    mr = validate_scalar("mass_ratio", mass_ratio)
    sr = validate_scalar("size_ratio", size_ratio)
    xx = 0.0 if tracer else validate_scalar("x1", x1)
    a11 = validate_scalar("alpha11", alpha11)
    a22 = validate_scalar("alpha22", alpha22)
    a12 = validate_scalar("alpha12", alpha12)
    d = check_dimension(dimension)
    return MixtureParams(mr, sr, xx, a11, a22, a12, d)
