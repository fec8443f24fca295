"""Parameter validation and derived mechanical quantities for the DSMC validator.

Units used throughout ``granmix.dsmc``: m2 = 1, sigma2 = 1, total number density
n = 1 (in the tracer mode the *bath* density n2 = 1) and, for the dimensional
transport coefficients, T = 1.  Species 1 has m1 = mass_ratio, sigma1 = size_ratio.
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass

import numpy as np

__all__ = ["MixtureParams", "validate_mixture", "collision_frequency_unit"]


def _check_real(name: str, value, lo: float, hi: float, lo_open: bool, hi_open: bool,
                rng_txt: str) -> float:
    try:
        v = float(value)
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be a real number in {rng_txt}, got {value!r}") from None
    if not math.isfinite(v):
        raise ValueError(f"{name} must be a real number in {rng_txt}, got {value!r}")
    ok_lo = v > lo if lo_open else v >= lo
    ok_hi = v < hi if hi_open else v <= hi
    if not (ok_lo and ok_hi):
        raise ValueError(f"{name} must be in {rng_txt}, got {value!r}")
    return v


def check_alpha(name: str, value) -> float:
    return _check_real(name, value, 0.0, 1.0, True, False, "(0, 1]")


def check_positive(name: str, value) -> float:
    return _check_real(name, value, 0.0, math.inf, True, True, "(0, inf)")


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
    if isinstance(value, bool) or value not in (2, 3):
        raise ValueError(f"dimension must be 2 or 3, got {value!r}")
    return int(value)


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
        return 0.5 * (self.size_ratio + 1.0)

    def v0(self, T: float = 1.0) -> float:
        """Thermal speed v0 = sqrt(2 T (m1 + m2) / (m1 m2))."""
        return math.sqrt(2.0 * T * (self.m1 + self.m2) / (self.m1 * self.m2))

    def nu0(self, T: float = 1.0, n: float = 1.0) -> float:
        """Collision-frequency unit nu0 = sqrt(pi) n sigma12^(d-1) v0 (all d)."""
        return collision_frequency_unit(n, self.sigma12, self.dimension, self.v0(T))

    def as_attrs(self) -> dict:
        return asdict(self)


def collision_frequency_unit(n: float, sigma12: float, d: int, v0: float) -> float:
    return math.sqrt(math.pi) * n * sigma12 ** (d - 1) * v0


def validate_mixture(mass_ratio=1.0, size_ratio=1.0, x1=0.5, alpha11=1.0, alpha22=1.0,
                     alpha12=1.0, dimension=3, *, tracer: bool = False) -> MixtureParams:
    """Validate the physical parameters; raise ``ValueError`` naming the parameter.

    In the tracer mode (x1 -> 0, ``tracer=True``) ``x1`` is ignored and stored as 0.
    """
    mr = check_positive("mass_ratio", mass_ratio)
    sr = check_positive("size_ratio", size_ratio)
    if tracer:
        xx = 0.0
    else:
        xx = _check_real("x1", x1, 0.0, 1.0, True, True, "(0, 1)")
    a11 = check_alpha("alpha11", alpha11)
    a22 = check_alpha("alpha22", alpha22)
    a12 = check_alpha("alpha12", alpha12)
    d = check_dimension(dimension)
    return MixtureParams(mr, sr, xx, a11, a22, a12, d)
