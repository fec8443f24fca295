r"""Mechanical parameters of a binary mixture and their validation.

A dilute binary mixture of smooth inelastic hard spheres (``d = 3``) or disks (``d = 2``)
is described, in reduced form, by

* the mass ratio :math:`\mu = m_1/m_2`,
* the size ratio :math:`\omega = \sigma_1/\sigma_2`,
* the mole fraction :math:`x_1 = n_1/n` (and :math:`x_2 = 1 - x_1`),
* three coefficients of normal restitution :math:`\alpha_{11}, \alpha_{22}, \alpha_{12}`.

The functions below give the combinations that appear throughout the theory
(Garzó, Montanero & Dufty, *Mass and heat fluxes for a binary granular mixture at low
density*, hereafter GMD06, Sec. II and Appendix A).  All are dimensionless.  Validation of
the inputs and the reduction scales are in :mod:`granmix.inputs`.
"""

from __future__ import annotations

import math
from typing import NamedTuple

from numba.extending import overload

from .._jit import jitable

__all__ = [
    "Mixture",
    "mixture",
    "with_x1",
    "Pair",
    "species_pair",
    "swapped",
    "mass_fractions",
    "size_factors",
    "dimension_prefactor",
    "cross_section_power",
]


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


class Mixture(NamedTuple):
    """The reduced mechanical parameters of one mixture, with the combinations used everywhere.

    All fields are dimensionless (floats, or arrays from Python); build it with
    :func:`mixture`.
    """

    mass_ratio: float
    r""":math:`\mu = m_1/m_2`."""
    size_ratio: float
    r""":math:`\omega = \sigma_1/\sigma_2`."""
    x1: float
    """Mole fraction :math:`x_1 = n_1/n`."""
    x2: float
    """:math:`x_2 = 1 - x_1`."""
    mu12: float
    r""":math:`\mu_{12} = m_1/(m_1+m_2)`."""
    mu21: float
    r""":math:`\mu_{21} = m_2/(m_1+m_2)`."""
    s11: float
    r""":math:`(\sigma_1/\sigma_{12})^{d-1}`."""
    s22: float
    r""":math:`(\sigma_2/\sigma_{12})^{d-1}`."""
    alpha11: float
    alpha22: float
    alpha12: float


@jitable
def mixture(mass_ratio, size_ratio, x1, alpha11, alpha22, alpha12, d):
    r"""The :class:`Mixture` record of a state (mass fractions and size factors included).

    Parameters
    ----------
    mass_ratio, size_ratio : array_like
        :math:`m_1/m_2` and :math:`\sigma_1/\sigma_2`, dimensionless, > 0.
    x1 : array_like
        Mole fraction of species 1, dimensionless, in (0, 1).
    alpha11, alpha22, alpha12 : array_like
        Restitution coefficients, dimensionless, in (0, 1].
    d : int or float
        Spatial dimension.

    Returns
    -------
    Mixture

    Examples
    --------
    >>> m = mixture(4.0, 1.0, 0.2, 0.9, 0.9, 0.9, 3)
    >>> round(m.mu12, 12), m.x2, m.s11
    (0.8, 0.8, 1.0)
    """
    mu12, mu21 = mass_fractions(mass_ratio)
    s11, s22 = size_factors(size_ratio, d)
    return Mixture(mass_ratio, size_ratio, x1, 1.0 - x1, mu12, mu21, s11, s22, alpha11, alpha22, alpha12)


@jitable
def with_x1(m, x1):
    r"""The :class:`Mixture` ``m`` at another mole fraction ``x1`` (real or complex).

    Used for complex-step derivatives along :math:`x_1`.

    Examples
    --------
    >>> with_x1(mixture(4.0, 1.0, 0.2, 0.9, 0.9, 0.9, 3), 0.5).x2
    0.5
    """
    return Mixture(m.mass_ratio, m.size_ratio, x1, 1.0 - x1, m.mu12, m.mu21, m.s11, m.s22, m.alpha11, m.alpha22,
                   m.alpha12)


class Pair(NamedTuple):
    r"""An ordered pair of species :math:`(i, j)` at a homogeneous cooling state.

    Every collision integral of species :math:`i` with partner :math:`j` takes one record, so
    that the arguments are named once and cannot be swapped by accident; the pair
    :math:`(j, i)` is :func:`swapped`.  All fields are dimensionless.
    """

    x_i: float
    """Mole fraction of species :math:`i`."""
    x_j: float
    """Mole fraction of the partner :math:`j`."""
    s_ii: float
    r""":math:`(\sigma_i/\sigma_{12})^{d-1}`."""
    s_jj: float
    r""":math:`(\sigma_j/\sigma_{12})^{d-1}`."""
    mu_ij: float
    r""":math:`\mu_{ij} = m_i/(m_i+m_j)`."""
    mu_ji: float
    r""":math:`\mu_{ji} = m_j/(m_i+m_j)`."""
    alpha_ii: float
    """Restitution coefficient of :math:`i`-:math:`i` collisions."""
    alpha_jj: float
    """Restitution coefficient of :math:`j`-:math:`j` collisions."""
    alpha_ij: float
    """Restitution coefficient of :math:`i`-:math:`j` collisions."""
    theta_i: float
    r""":math:`\theta_i = m_iv_0^2/(2T_i)`."""
    theta_j: float
    r""":math:`\theta_j = m_jv_0^2/(2T_j)`."""
    c_i: float
    """Fourth cumulant of species :math:`i` (0 for a Maxwellian)."""
    c_j: float
    """Fourth cumulant of species :math:`j`."""


@jitable
def species_pair(m, theta1, theta2, c1, c2):
    r"""The ordered pair :math:`(1, 2)` of the mixture ``m`` at :math:`\theta_1, \theta_2, c_1, c_2`.

    Parameters
    ----------
    m : Mixture
        The mixture (:func:`mixture`).
    theta1, theta2 : array_like
        :math:`\theta_i = m_iv_0^2/(2T_i)`, dimensionless
        (:func:`granmix.theory.hcs.theta_parameters`).
    c1, c2 : array_like
        Fourth cumulants, dimensionless.

    Returns
    -------
    Pair
        Species 1 as :math:`i`, species 2 as :math:`j`; :func:`swapped` gives :math:`(2, 1)`.

    Examples
    --------
    >>> p = species_pair(mixture(4.0, 1.0, 0.2, 0.8, 0.9, 0.7, 3), 2.0, 3.0, 0.0, 0.0)
    >>> p.x_i, p.alpha_ii, p.alpha_ij, swapped(p).alpha_ii, swapped(p).theta_i
    (0.2, 0.8, 0.7, 0.9, 3.0)
    """
    return Pair(m.x1, m.x2, m.s11, m.s22, m.mu12, m.mu21, m.alpha11, m.alpha22, m.alpha12, theta1, theta2, c1, c2)


@jitable
def swapped(p):
    r"""The pair with the roles of :math:`i` and :math:`j` exchanged.

    Examples
    --------
    >>> p = species_pair(mixture(4.0, 1.0, 0.2, 0.8, 0.9, 0.7, 3), 2.0, 3.0, 0.1, -0.2)
    >>> swapped(swapped(p)) == p
    True
    """
    return Pair(p.x_j, p.x_i, p.s_jj, p.s_ii, p.mu_ji, p.mu_ij, p.alpha_jj, p.alpha_ii, p.alpha_ij, p.theta_j,
                p.theta_i, p.c_j, p.c_i)
