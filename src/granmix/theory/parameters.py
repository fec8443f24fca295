r"""Mechanical parameters of a binary mixture and their validation.

A dilute binary mixture of smooth inelastic hard spheres (``d = 3``) or disks (``d = 2``)
is described, in reduced form, by

* the mass ratio :math:`\mu = m_1/m_2`,
* the size ratio :math:`\omega = \sigma_1/\sigma_2`,
* the mole fraction :math:`x_1 = n_1/n` (and :math:`x_2 = 1 - x_1`),
* three coefficients of normal restitution :math:`\alpha_{11}, \alpha_{22}, \alpha_{12}`.

The functions below give the combinations that appear throughout the theory
(Garzó, Montanero & Dufty, *Mass and heat fluxes for a binary granular mixture at low
density*, hereafter GMD06, Sec. II and Appendix A).  All are dimensionless.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numba.extending import overload

from .._jit import jitable

__all__ = [
    "mass_fractions",
    "size_factors",
    "dimension_prefactor",
    "cross_section_power",
    "InputSpec",
    "INPUT_SPECS",
    "validate_scalar",
    "invalid_mask",
    "SUPPORTED_DIMENSIONS",
]

SUPPORTED_DIMENSIONS = (2, 3)


@jitable
def mass_fractions(mass_ratio):
    r"""Reduced masses :math:`\mu_{12}` and :math:`\mu_{21}`.

    .. math::

        \mu_{ij} = \frac{m_i}{m_i + m_j}, \qquad
        \mu_{12} = \frac{\mu}{1+\mu}, \quad \mu_{21} = \frac{1}{1+\mu}

    (GMD06, below Eq. (2.11a)).

    Parameters
    ----------
    mass_ratio : array_like
        :math:`\mu = m_1/m_2`, dimensionless, > 0.

    Returns
    -------
    mu12, mu21 : ndarray
        Dimensionless; ``mu12 + mu21 == 1``.

    Examples
    --------
    >>> mass_fractions(4.0)
    (0.8, 0.2)
    """
    mu21 = 1.0 / (1.0 + mass_ratio)
    mu12 = mass_ratio * mu21
    return mu12, mu21


@jitable
def size_factors(size_ratio, d):
    r"""Collision-cross-section factors :math:`(\sigma_1/\sigma_{12})^{d-1}` and
    :math:`(\sigma_2/\sigma_{12})^{d-1}`.

    .. math::

        \sigma_{12} = \tfrac12(\sigma_1+\sigma_2), \qquad
        s_{11} = \Big(\frac{2\omega}{1+\omega}\Big)^{d-1}, \quad
        s_{22} = \Big(\frac{2}{1+\omega}\Big)^{d-1}

    These weight the like-particle collisions relative to the unlike ones, whose cross
    section :math:`\sigma_{12}^{d-1}` sets the reference frequency :math:`\nu_0`.

    Parameters
    ----------
    size_ratio : array_like
        :math:`\omega = \sigma_1/\sigma_2`, dimensionless, > 0.
    d : int or float
        Spatial dimension (2 or 3).

    Returns
    -------
    s11, s22 : ndarray
        Dimensionless.

    Examples
    --------
    >>> size_factors(1.0, 3)
    (1.0, 1.0)
    >>> [round(v, 12) for v in size_factors(3.0, 3)]
    [2.25, 0.25]
    """
    r1 = 2.0 * size_ratio / (1.0 + size_ratio)
    r2 = 2.0 / (1.0 + size_ratio)
    return cross_section_power(r1, d), cross_section_power(r2, d)


def cross_section_power(length_ratio, d):
    r"""The cross-section factor :math:`\ell^{\,d-1}` of a length ratio :math:`\ell`.

    Parameters
    ----------
    length_ratio : array_like
        Dimensionless, > 0.
    d : int or float
        Spatial dimension.

    Returns
    -------
    ndarray
        :math:`\ell^{d-1}`, dimensionless.

    Examples
    --------
    >>> cross_section_power(3.0, 3), cross_section_power(3.0, 2)
    (9.0, 3.0)
    """
    return length_ratio ** (d - 1.0)


@overload(cross_section_power, jit_options={"cache": True})
def _cross_section_power_jit(length_ratio, d):
    # compiled version: no pow() call for the supported dimensions
    def impl(length_ratio, d):
        if d == 3.0:
            return length_ratio * length_ratio
        if d == 2.0:
            return length_ratio
        return length_ratio ** (d - 1.0)

    return impl


def dimension_prefactor(d):
    r"""Angular factor :math:`P_d = \pi^{(d-2)/2}/\Gamma(d/2)` of the collision integrals.

    Collision integrals of hard spheres in dimension :math:`d` carry the solid-angle
    factor :math:`K_d = \pi^{(d-1)/2}/\Gamma(d/2)`.  granmix measures frequencies in units
    of :math:`\nu_0 = \sqrt{\pi}\, n \sigma_{12}^{d-1} v_0` (GMD06 below Eq. (2.8) for
    ``d = 3``), so the factor that remains is :math:`P_d = K_d/\sqrt{\pi}`.

    Parameters
    ----------
    d : int or float
        Spatial dimension.

    Returns
    -------
    float
        ``2`` for ``d = 3`` and ``1`` for ``d = 2``.

    Examples
    --------
    >>> round(dimension_prefactor(3), 14), round(dimension_prefactor(2), 14)
    (2.0, 1.0)
    """
    return math.pi ** ((d - 2.0) / 2.0) / math.gamma(d / 2.0)


@overload(dimension_prefactor, jit_options={"cache": True})
def _dimension_prefactor_jit(d):
    # compiled version: the two supported dimensions without pow/gamma calls
    def impl(d):
        if d == 3.0:
            return 2.0
        if d == 2.0:
            return 1.0
        return math.pi ** ((d - 2.0) / 2.0) / math.gamma(d / 2.0)

    return impl


# ----------------------------------------------------------------------------------------
# input validation
# ----------------------------------------------------------------------------------------


@dataclass(frozen=True)
class InputSpec:
    """Name, valid range and default of one input of :func:`granmix.evaluate`."""

    name: str
    lower: float
    upper: float
    lower_open: bool
    upper_open: bool
    default: float | None
    description: str

    def range_text(self) -> str:
        lo = "(" if self.lower_open else "["
        hi = ")" if self.upper_open else "]"
        upper = "inf" if math.isinf(self.upper) else f"{self.upper:g}"
        return f"{lo}{self.lower:g}, {upper}{hi}"

    def ok(self, value):
        """Elementwise: finite and inside the valid range."""
        v = np.asarray(value, dtype=float)
        with np.errstate(invalid="ignore"):
            good = np.isfinite(v)
            good &= (v > self.lower) if self.lower_open else (v >= self.lower)
            if not math.isinf(self.upper):
                good &= (v < self.upper) if self.upper_open else (v <= self.upper)
        return good


INPUT_SPECS: dict[str, InputSpec] = {
    s.name: s
    for s in [
        InputSpec("mass_ratio", 0.0, math.inf, True, True, None, "m1/m2"),
        InputSpec("size_ratio", 0.0, math.inf, True, True, None, "sigma1/sigma2"),
        InputSpec("x1", 0.0, 1.0, True, True, None, "mole fraction n1/n"),
        InputSpec("alpha11", 0.0, 1.0, True, False, None, "restitution 1-1"),
        InputSpec("alpha22", 0.0, 1.0, True, False, None, "restitution 2-2"),
        InputSpec("alpha12", 0.0, 1.0, True, False, None, "restitution 1-2"),
        InputSpec("alpha", 0.0, 1.0, True, False, None, "common restitution coefficient"),
        InputSpec("m2", 0.0, math.inf, True, True, 1.0, "mass of species 2"),
        InputSpec("sigma2", 0.0, math.inf, True, True, 1.0, "diameter of species 2"),
        InputSpec("n", 0.0, math.inf, True, True, 1.0, "total number density"),
        InputSpec("T", 0.0, math.inf, True, True, 1.0, "temperature (k_B = 1)"),
    ]
}


def _message(spec: InputSpec, value) -> str:
    return f"invalid {spec.name}={value!r}: must be a finite number in {spec.range_text()}"


def validate_scalar(name: str, value) -> float:
    """Return ``float(value)`` or raise :class:`ValueError` naming the parameter and range.

    Examples
    --------
    >>> validate_scalar("x1", 0.2)
    0.2
    >>> validate_scalar("alpha12", 1.5)
    Traceback (most recent call last):
    ...
    ValueError: invalid alpha12=1.5: must be a finite number in (0, 1]
    """
    spec = INPUT_SPECS[name]
    try:
        v = float(value)
    except (TypeError, ValueError):
        raise ValueError(_message(spec, value)) from None
    if not bool(spec.ok(v)):
        raise ValueError(_message(spec, value))
    return v


def invalid_mask(name: str, values) -> np.ndarray:
    """Boolean array, True where ``values`` is outside the valid range of ``name``."""
    return ~INPUT_SPECS[name].ok(values)


def dimension_check(dimension) -> int:
    """Validate the spatial dimension (2 or 3)."""
    try:
        d = int(dimension)
    except (TypeError, ValueError):
        d = None
    if d is None or d != dimension or d not in SUPPORTED_DIMENSIONS:
        raise ValueError(f"invalid dimension={dimension!r}: must be 2 (disks) or 3 (spheres)")
    return d
