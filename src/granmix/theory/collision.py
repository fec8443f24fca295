r"""Reduced collision integrals of the Chapman–Enskog solution (first/second Sonine).

Each function returns a collision frequency in units of
:math:`\nu_0 = \sqrt{\pi}\, n\sigma_{12}^{d-1}v_0`, in the normalization of GMD06's
Appendix A (so that for ``d = 3`` and :math:`c_i = 0` they coincide with its Eqs.
(A4), (A11)–(A17), (A25)–(A26)), generalized to dimension :math:`d` and to reference
distributions with fourth cumulants :math:`c_i` (to first order).  The derivation, the
exact integrals they stand for, and their verification are in ``docs/theory.md``.

Every function takes the ordered pair :math:`(i, j)` as one
:class:`~granmix.theory.parameters.Pair` record (the pair :math:`(j, i)` is
:func:`~granmix.theory.parameters.swapped`) and uses :math:`t = \theta_i/\theta_j`,
:math:`u = 1 + t`, :math:`w = \mu_{ji}(1+\alpha_{ij})` and
:math:`P_d = \pi^{(d-2)/2}/\Gamma(d/2)` (2 for spheres, 1 for disks).
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np

from .._jit import jitable
from .hcs import species_temperature_ratios
from .parameters import dimension_prefactor, species_pair, swapped
from .records import CollisionFrequencies

__all__ = [
    "RatioRoots",
    "ratio_roots",
    "reversed_roots",
    "collision_frequencies",
    "mass_collision_frequency",
    "heat_frequency_self",
    "heat_frequency_cross",
    "heat_mass_coupling",
    "viscosity_frequency_self",
    "viscosity_frequency_cross",
]


class RatioRoots(NamedTuple):
    r"""The powers of :math:`t = \theta_i/\theta_j` and :math:`u = 1 + t` that the collision
    integrals of an ordered pair need (:func:`ratio_roots`); the pair :math:`(j, i)` has them
    without a square root or a division (:func:`reversed_roots`).  All dimensionless."""

    t: float
    """:math:`t = \theta_i/\theta_j`."""
    u: float
    """:math:`u = 1 + t`."""
    st: float
    """:math:`t^{1/2}`."""
    su: float
    """:math:`u^{1/2}`."""
    ist: float
    """:math:`t^{-1/2}`."""
    isu: float
    """:math:`u^{-1/2}`."""


@jitable
def ratio_roots(t):
    r"""The :class:`RatioRoots` of :math:`t` (two square roots, one division).

    Examples
    --------
    >>> r = ratio_roots(3.0)
    >>> [round(float(v), 12) for v in (r.u, r.st * r.ist, r.su * r.isu)]
    [4.0, 1.0, 1.0]
    """
    u = 1.0 + t
    st = np.sqrt(t)
    su = np.sqrt(u)
    r = 1.0 / (st * su)
    return RatioRoots(t, u, st, su, su * r, st * r)


@jitable
def reversed_roots(r):
    r"""The :class:`RatioRoots` of the reversed pair, :math:`t' = 1/t`, from those of :math:`t`.

    :math:`u' = u/t`, :math:`\sqrt{t'} = t^{-1/2}`, :math:`\sqrt{u'} = \sqrt u\,t^{-1/2}`,
    :math:`u'^{-1/2} = \sqrt t\,u^{-1/2}`: no square root, no division.

    Examples
    --------
    >>> a, b = reversed_roots(ratio_roots(3.0)), ratio_roots(1.0 / 3.0)
    >>> bool(max(abs(x - y) for x, y in zip(a, b)) < 1e-15)
    True
    """
    tp = r.ist * r.ist
    return RatioRoots(tp, r.u * tp, r.ist, r.su * r.ist, r.st, r.st * r.isu)


@jitable
def mass_collision_frequency(p, d):
    r"""Collision frequency :math:`\nu^*` of the mass flux (first Sonine approximation).

    .. math::

        \nu^* = \frac{2P_d}{d}(1+\alpha_{12})\Big(\frac{\theta_1+\theta_2}{\theta_1\theta_2}\Big)^{1/2}
        \Big[x_1\mu_{12} + x_2\mu_{21}
        - \frac{c_1 x_1\mu_{12}\theta_2^2 + c_2 x_2\mu_{21}\theta_1^2}{16(\theta_1+\theta_2)^2}\Big]

    For ``d = 3``, :math:`c_i = 0` this is GMD06 Eq. (A4), since
    :math:`\mu_{21}(1+\mu\delta)/(1+\delta) = x_1\mu_{12} + x_2\mu_{21}`.  It is symmetric
    under :math:`1 \leftrightarrow 2`.

    Parameters
    ----------
    p : Pair
        The pair :math:`(1, 2)`; uses ``x_i, x_j, mu_ij, mu_ji, alpha_ij, theta_i, theta_j,
        c_i, c_j``, all dimensionless.
    d : int or float
        Spatial dimension.

    Returns
    -------
    ndarray
        :math:`\nu^*`, dimensionless.

    References
    ----------
    GMD06 Eq. (A4); ``docs/theory.md``, Sec. 4.

    Examples
    --------
    Elastic, equal species: :math:`\nu^* = 4/3`, so that :math:`D^* = 3/4` ...

    >>> from granmix.theory.parameters import mixture, species_pair
    >>> p = species_pair(mixture(1.0, 1.0, 0.5, 1.0, 1.0, 1.0, 3), 2.0, 2.0, 0.0, 0.0)  # elastic, equal halves
    >>> round(float(mass_collision_frequency(p, 3)), 12)
    1.333333333333
    """
    s = p.theta_i + p.theta_j
    corr = (p.c_i * p.x_i * p.mu_ij * p.theta_j * p.theta_j + p.c_j * p.x_j * p.mu_ji * p.theta_i * p.theta_i) / (
        16.0 * s * s)
    return (
        2.0 * dimension_prefactor(d) / d * (1.0 + p.alpha_ij) * np.sqrt(s / (p.theta_i * p.theta_j))
        * (p.x_i * p.mu_ij + p.x_j * p.mu_ji - corr)
    )


# --- heat flux ---------------------------------------------------------------------------


@jitable
def _heat_kernel_L(r, w, d):
    # h_L^0, h_L^c : cross-collision part of the diagonal heat frequency (r: RatioRoots of t)
    t = r.t
    u = r.u
    wu = w * u
    iu3 = r.isu * r.isu * r.isu
    h0 = -0.25 * w * (r.ist * r.ist * r.ist * iu3) * (
        12.0 * wu * wu - 3.0 * wu * (8.0 * t + 11.0) + 12.0 * t * t + 40.0 * t + 25.0
        - 3.0 * d * wu * u + 2.0 * d * u * (3.0 * t + 4.0)
    )
    hc = (3.0 / 64.0 * r.st * w * iu3 * iu3 * r.isu) * (
        4.0 * wu * wu - wu * (8.0 * t - 1.0) + (2.0 * t - 1.0) * (2.0 * t - 3.0) - d * wu * u + 2.0 * d * t * u
    )
    return h0, hc


@jitable
def _heat_kernel_M(r, w, d):
    # h_M^0, h_M^c : off-diagonal heat frequency (r: RatioRoots of t)
    t = r.t
    u = r.u
    wu = w * u
    iu3 = r.isu * r.isu * r.isu
    h0 = 0.75 * r.st * w * (wu - 1.0) * (4.0 * wu + 1.0) * iu3
    hc = -(1.0 / 64.0 * r.st * w * iu3 * iu3 * r.isu) * (
        12.0 * wu * wu - 9.0 * wu * (4.0 * t + 1.0) + 32.0 * t * t - 8.0 * t + 5.0 + 4.0 * d * u * u
    )
    return h0, hc


@jitable
def heat_frequency_self(p, d):
    r"""Diagonal heat-flux collision frequency :math:`\nu_{ii}` (second Sonine).

    .. math::

        \nu_{ii} = \frac{\sqrt2 P_d}{4d(d+2)}x_i s_{ii}\theta_i^{-1/2}(1+\alpha_{ii})
        \Big[11d+16-3(d+8)\alpha_{ii} + \frac{c_i}{64}\big(5d+4+3(d-4)\alpha_{ii}\big)\Big]
        - \frac{4P_d}{d(d+2)}x_j\,\theta_i\theta_j^{-3/2}\big[h_L^0(t,w) + c_j h_L^c(t,w)\big]

    It is the projection :math:`\nu_{ii} \propto \int S_i\mathbf{V}\cdot\mathcal{L}_i
    (f_{i,M}S_i\mathbf{V})` with :math:`S_i = m_iV^2/2 - (d+2)T_i/2`; for ``d = 3``,
    :math:`c = 0` it equals GMD06 Eq. (A12) (with its :math:`E` and :math:`A`,
    Eqs. (A14), (A16)).  The kernels :math:`h_L` are listed in ``docs/theory.md``.

    Parameters
    ----------
    p : Pair
        The ordered pair :math:`(i, j)`; uses ``x_i, x_j, s_ii, theta_i, theta_j, alpha_ii,
        alpha_ij, mu_ji, c_i, c_j``, all dimensionless.
    d : int or float
        Spatial dimension.

    Returns
    -------
    ndarray
        Dimensionless.

    References
    ----------
    GMD06 Eqs. (A12), (A14), (A16); ``docs/theory.md``, Sec. 5.

    Examples
    --------
    One elastic gas split into two equal "species": :math:`\nu_{11} + \nu_{12}` is the
    one-component :math:`\nu_\kappa = 2/3` (in units of :math:`nT/\eta_0`), i.e. 16/15 in
    units of :math:`\nu_0`, whence :math:`\kappa = (75/64)\sqrt{T/\pi m}/\sigma^2`:

    >>> from granmix.theory.parameters import mixture, species_pair
    >>> p = species_pair(mixture(1.0, 1.0, 0.5, 1.0, 1.0, 1.0, 3), 2.0, 2.0, 0.0, 0.0)  # elastic, equal halves
    >>> round(float(heat_frequency_self(p, 3) + heat_frequency_cross(p, 3)), 12)
    1.066666666667
    """
    w = p.mu_ji * (1.0 + p.alpha_ij)
    h0, hc = _heat_kernel_L(ratio_roots(p.theta_i / p.theta_j), w, d)
    pd = dimension_prefactor(d)
    self_part = (
        np.sqrt(2.0) * pd / (4.0 * d * (d + 2.0)) * p.x_i * p.s_ii / np.sqrt(p.theta_i)
        * _heat_like(p.alpha_ii, p.c_i, d)
    )
    cross_part = -4.0 * pd / (d * (d + 2.0)) * p.x_j * p.theta_i / (p.theta_j * np.sqrt(p.theta_j)) * (
        h0 + p.c_j * hc)
    return self_part + cross_part


@jitable
def _heat_like(a, c, d):
    # like-collision bracket of nu_ii: (1 + a)[11d + 16 - 3(d + 8)a + (c/64)(5d + 4 + 3(d - 4)a)]
    return (1.0 + a) * (11.0 * d + 16.0 - 3.0 * (d + 8.0) * a + c / 64.0 * (5.0 * d + 4.0 + 3.0 * (d - 4.0) * a))


@jitable
def heat_frequency_cross(p, d):
    r"""Off-diagonal heat-flux collision frequency :math:`\nu_{ij}` (second Sonine).

    .. math::

        \nu_{ij} = -\frac{4P_d}{d(d+2)}\frac{\mu_{ji}}{\mu_{ij}}\,x_j\,\theta_i^{-1/2}
        t^{5/2}\big[h_M^0(t,w) + c_i h_M^c(t,w)\big]

    The coupling of species :math:`i`'s heat equation to the Sonine coefficient of
    species :math:`j` in GMD06's normalization; for ``d = 3``, :math:`c = 0` it equals
    GMD06 Eq. (A13) (with :math:`F` and :math:`B`, Eqs. (A15), (A17)).

    Parameters
    ----------
    p : Pair
        The ordered pair :math:`(i, j)`; uses ``x_j, mu_ij, mu_ji, alpha_ij, theta_i,
        theta_j, c_i``, all dimensionless.
    d : int or float
        Spatial dimension.

    Returns
    -------
    ndarray
        Dimensionless.

    References
    ----------
    GMD06 Eqs. (A13), (A15), (A17); ``docs/theory.md``, Sec. 5.

    Examples
    --------
    >>> from granmix.theory.parameters import mixture, species_pair
    >>> p = species_pair(mixture(1.0, 1.0, 0.5, 1.0, 1.0, 1.0, 3), 2.0, 2.0, 0.0, 0.0)  # elastic, equal halves
    >>> round(float(heat_frequency_cross(p, 3)), 12)
    -0.45
    """
    w = p.mu_ji * (1.0 + p.alpha_ij)
    t = p.theta_i / p.theta_j
    h0, hc = _heat_kernel_M(ratio_roots(t), w, d)
    return -4.0 * dimension_prefactor(d) / (d * (d + 2.0)) * (p.mu_ji / p.mu_ij) * p.x_j / np.sqrt(p.theta_i) * (
        t * t * np.sqrt(t)
    ) * (h0 + p.c_i * hc)


@jitable
def _coupling_kernel_L(r, w, d):
    t = r.t
    u = r.u
    wu = w * u
    iu2 = r.isu * r.isu
    k0 = -0.5 * w * (r.ist * r.ist * r.ist * r.isu) * (
        4.0 * wu * wu - d * wu * u + 2.0 * d * u - wu * (2.0 * t + 11.0) + 4.0 * t + 7.0)
    kc = -(1.0 / 32.0 * r.st * w * iu2 * iu2 * r.isu) * (
        12.0 * wu * wu - 3.0 * d * wu * u - 2.0 * d * u - 3.0 * wu * (2.0 * t - 1.0) - 4.0 * t + 5.0
    )
    return k0, kc


@jitable
def _coupling_kernel_M(r, w, d):
    t = r.t
    u = r.u
    wu = w * u
    iu2 = r.isu * r.isu
    k0 = 0.5 * w * (r.ist * r.isu) * (4.0 * wu * wu - 9.0 * wu + 3.0)
    kc = (1.0 / 32.0 * w * r.ist * iu2 * iu2 * r.isu) * (
        12.0 * wu * wu + 4.0 * d * u * u - 9.0 * wu * (4.0 * t + 3.0) + 32.0 * t * t + 40.0 * t + 17.0
    )
    return k0, kc


@jitable
def heat_mass_coupling(p, d):
    r"""Heat–mass coupling frequency :math:`\tau_{ij}` (GMD06 Eq. (A11), generalized).

    The collision operator acting on the first-Sonine *mass* part of :math:`f^{(1)}`
    (:math:`\propto f_{k,M}\mathbf{V}`, with :math:`\mathbf{j}_2 = -\mathbf{j}_1`) projects
    onto the heat moment :math:`S_i\mathbf{V}` of species :math:`i` as

    .. math::

        \tau_{ij} = \frac{4}{d+2}\,\frac{\mu_{ji}^2\theta_i^3}{x_i}\,(\Omega_{ii} - \Omega_{ij}),

    .. math::

        \Omega_{ii} &= \frac{P_d}{d}x_is_{ii}\theta_i^{-3/2}\Big[\frac{\sqrt2}{4}(d+2)(1-\alpha_{ii}^2)
        - \frac{\sqrt2}{256}(1+\alpha_{ii})\big(13d+14+3(d-10)\alpha_{ii}\big)c_i\Big]
        - \frac{P_d}{d}x_j\theta_j^{-3/2}\big[k_L^0 + c_jk_L^c\big],\\
        \Omega_{ij} &= -\frac{P_d}{d}\frac{\mu_{ij}\theta_j}{\mu_{ji}\theta_i}x_i\theta_j^{-3/2}
        \big[k_M^0 + c_ik_M^c\big].

    In the heat-flux equations it appears as :math:`\tau_{ij} - \zeta^*/(x_i\gamma_i^2)`,
    the second term coming from the time derivative acting on the temperature inside
    :math:`S_i` (``docs/theory.md``).  For ``d = 3``, :math:`c = 0` this equals GMD06 Eq.
    (A11) (with :math:`A`, :math:`B` of Eqs. (A14)–(A15)).

    Parameters
    ----------
    p : Pair
        The ordered pair :math:`(i, j)`; uses ``x_i, x_j, s_ii, mu_ij, mu_ji, alpha_ii,
        alpha_ij, theta_i, theta_j, c_i, c_j``, all dimensionless.
    d : int or float
        Spatial dimension.

    Returns
    -------
    ndarray
        Dimensionless.

    References
    ----------
    GMD06 Eqs. (A11), (A14)–(A15); ``docs/theory.md``, Sec. 5.

    Examples
    --------
    Elastic mechanically equivalent species (the coupling that gives self-diffusion its
    higher Sonine corrections), :math:`\tau_{12} = 2/(15x_1)`:

    >>> from granmix.theory.parameters import mixture, species_pair
    >>> p = species_pair(mixture(1.0, 1.0, 0.5, 1.0, 1.0, 1.0, 3), 2.0, 2.0, 0.0, 0.0)  # elastic, equal halves
    >>> round(float(heat_mass_coupling(p, 3)), 12)
    0.266666666667
    """
    pd = dimension_prefactor(d)
    r = ratio_roots(p.theta_i / p.theta_j)
    w = p.mu_ji * (1.0 + p.alpha_ij)
    k0, kc = _coupling_kernel_L(r, w, d)
    m0, mc = _coupling_kernel_M(r, w, d)
    omega_ii = (pd / d * p.x_i * p.s_ii / (p.theta_i * np.sqrt(p.theta_i)) * _coupling_like(p.alpha_ii, p.c_i, d)
                - pd / d * p.x_j / (p.theta_j * np.sqrt(p.theta_j)) * (k0 + p.c_j * kc))
    omega_ij = -pd / d * (p.mu_ij * p.theta_j) / (p.mu_ji * p.theta_i) * p.x_i / (p.theta_j * np.sqrt(p.theta_j)) * (
        m0 + p.c_i * mc)
    return 4.0 / (d + 2.0) * p.mu_ji * p.mu_ji * p.theta_i**3 / p.x_i * (omega_ii - omega_ij)


@jitable
def _coupling_like(a, c, d):
    # like-collision bracket of Omega_ii: (sqrt2/4)(d+2)(1-a^2) - (sqrt2/256)(1+a)(13d+14+3(d-10)a)c
    sq2 = 1.4142135623730951
    return (sq2 / 4.0 * (d + 2.0) * (1.0 - a * a)
            - sq2 / 256.0 * (1.0 + a) * (13.0 * d + 14.0 + 3.0 * (d - 10.0) * a) * c)


# --- shear viscosity ---------------------------------------------------------------------


@jitable
def viscosity_frequency_self(p, d):
    r"""Diagonal viscosity collision frequency :math:`\lambda_{ii}` (GMD06 Eq. (A25)).

    .. math::

        \lambda_{ii} = \frac{\sqrt2P_d}{d(d+2)}x_is_{ii}\theta_i^{-1/2}(1+\alpha_{ii})
        (2d+3-3\alpha_{ii})\Big(1-\frac{c_i}{64}\Big)
        + \frac{2P_d}{d(d+2)}x_j\,w\,\theta_i^{-1/2}\Big\{u^{-1/2}\big[2(d+2)t + 2(d+3) - 3wu\big]
        + \frac{t^2}{16}u^{-5/2}\big[3wu - 2(d+2)t - 2(d-1)\big]c_j\Big\}

    Projection of the linearized collision operator on :math:`R_i = m_i(\mathbf{VV} -
    V^2\mathsf{I}/d)`; for ``d = 3``, :math:`c = 0` it is GMD06 Eq. (A25).

    Parameters
    ----------
    p : Pair
        The ordered pair :math:`(i, j)`; uses ``x_i, x_j, s_ii, theta_i, theta_j, alpha_ii,
        alpha_ij, mu_ji, c_i, c_j``, all dimensionless.
    d : int or float
        Spatial dimension.

    Returns
    -------
    ndarray
        Dimensionless.

    References
    ----------
    GMD06 Eq. (A25); ``docs/theory.md``, Sec. 6.

    Examples
    --------
    Elastic one-component gas split into two equal halves:

    >>> from granmix.theory.parameters import mixture, species_pair
    >>> p = species_pair(mixture(1.0, 1.0, 0.5, 1.0, 1.0, 1.0, 3), 2.0, 2.0, 0.0, 0.0)  # elastic, equal halves
    >>> round(float(viscosity_frequency_self(p, 3) + viscosity_frequency_cross(p, 3)), 12)   # = 8/5
    1.6
    """
    pd = dimension_prefactor(d)
    w = p.mu_ji * (1.0 + p.alpha_ij)
    self_part = (
        np.sqrt(2.0) * pd / (d * (d + 2.0)) * p.x_i * p.s_ii / np.sqrt(p.theta_i)
        * _viscosity_like(p.alpha_ii, p.c_i, d)
    )
    cross_part = 2.0 * pd / (d * (d + 2.0)) * p.x_j * w / np.sqrt(p.theta_i) * _viscosity_kernel_L(
        ratio_roots(p.theta_i / p.theta_j), w, p.c_j, d)
    return self_part + cross_part


@jitable
def _viscosity_like(a, c, d):
    # like-collision bracket of lambda_ii: (1 + a)(2d + 3 - 3a)(1 - c/64)
    return (1.0 + a) * (2.0 * d + 3.0 - 3.0 * a) * (1.0 - c / 64.0)


@jitable
def _viscosity_kernel_L(r, w, c_j, d):
    # unlike-collision braces of lambda_ii (r: RatioRoots of t)
    t = r.t
    wu = w * r.u
    iu2 = r.isu * r.isu
    return (
        (2.0 * (d + 2.0) * t + 2.0 * (d + 3.0) - 3.0 * wu) * r.isu
        + t * t / 16.0 * iu2 * iu2 * r.isu * (3.0 * wu - 2.0 * (d + 2.0) * t - 2.0 * (d - 1.0)) * c_j
    )


@jitable
def _viscosity_kernel_M(r, w, c_i):
    # braces of lambda_ij (r: RatioRoots of t)
    wu = w * r.u
    iu2 = r.isu * r.isu
    return (2.0 - 3.0 * wu) * r.isu + (3.0 * wu - 8.0 * r.t - 2.0) * c_i / 16.0 * iu2 * iu2 * r.isu


@jitable
def viscosity_frequency_cross(p, d):
    r"""Off-diagonal viscosity collision frequency :math:`\lambda_{ij}` (GMD06 Eq. (A26)).

    .. math::

        \lambda_{ij} = \frac{2P_d}{d(d+2)}\,x_j\frac{\mu_{ji}^2}{\mu_{ij}}(1+\alpha_{ij})\,
        t^2\theta_i^{-1/2}\Big\{u^{-1/2}(2-3wu) + \frac{u^{-5/2}}{16}(3wu-8t-2)\,c_i\Big\}

    For ``d = 3``, :math:`c = 0` it is GMD06 Eq. (A26).

    Parameters
    ----------
    p : Pair
        The ordered pair :math:`(i, j)`; uses ``x_j, mu_ij, mu_ji, alpha_ij, theta_i,
        theta_j, c_i``, all dimensionless.
    d : int or float
        Spatial dimension.

    Returns
    -------
    ndarray
        Dimensionless.

    References
    ----------
    GMD06 Eq. (A26); ``docs/theory.md``, Sec. 6.

    Examples
    --------
    >>> from granmix.theory.parameters import mixture, species_pair
    >>> p = species_pair(mixture(1.0, 1.0, 0.5, 1.0, 1.0, 1.0, 3), 2.0, 2.0, 0.0, 0.0)  # elastic, equal halves
    >>> round(float(viscosity_frequency_cross(p, 3)), 12)
    -0.266666666667
    """
    pd = dimension_prefactor(d)
    t = p.theta_i / p.theta_j
    w = p.mu_ji * (1.0 + p.alpha_ij)
    return 2.0 * pd / (d * (d + 2.0)) * p.x_j * (p.mu_ji * p.mu_ji / p.mu_ij) * (1.0 + p.alpha_ij) * t * t / np.sqrt(
        p.theta_i
    ) * _viscosity_kernel_M(ratio_roots(t), w, p.c_i)


# --- every frequency of the GMD06 scheme at once ------------------------------------------


@jitable
def _ordered_pair_frequencies(p, r, ri, rj, rj3, rho, irho, ix_i, pdd, d):
    # (nu_ii, nu_ij, tau_ij, lambda_ii, lambda_ij) of the ordered pair p, with r = RatioRoots of theta_i/theta_j,
    # ri = theta_i^-1/2, rj = theta_j^-1/2, rj3 = theta_j^3/2, rho = mu_ij/mu_ji, irho = 1/rho, ix_i = 1/x_i,
    # pdd = P_d/(d(d+2))
    t = r.t
    w = p.mu_ji * (1.0 + p.alpha_ij)
    h0, hc = _heat_kernel_L(r, w, d)
    m0, mc = _heat_kernel_M(r, w, d)
    k0, kc = _coupling_kernel_L(r, w, d)
    n0, nc = _coupling_kernel_M(r, w, d)
    xs = p.x_i * p.s_ii
    t2 = t * t
    nu_ii = pdd * (0.3535533905932738 * xs * ri * _heat_like(p.alpha_ii, p.c_i, d)
                   - 4.0 * p.x_j * t * rj * (h0 + p.c_j * hc))
    nu_ij = -4.0 * pdd * irho * p.x_j * ri * t2 * r.st * (m0 + p.c_i * mc)
    tau_ij = 4.0 * pdd * p.mu_ji * p.mu_ji * rj3 * ix_i * (
        xs * t * r.st * _coupling_like(p.alpha_ii, p.c_i, d) - p.x_j * t2 * t * (k0 + p.c_j * kc)
        + rho * p.x_i * t2 * (n0 + p.c_i * nc))
    lam_ii = pdd * ri * (1.4142135623730951 * xs * _viscosity_like(p.alpha_ii, p.c_i, d)
                         + 2.0 * p.x_j * w * _viscosity_kernel_L(r, w, p.c_j, d))
    lam_ij = 2.0 * pdd * p.x_j * (p.mu_ji * irho) * (1.0 + p.alpha_ij) * t2 * ri * _viscosity_kernel_M(r, w, p.c_i)
    return nu_ii, nu_ij, tau_ij, lam_ii, lam_ij


@jitable
def collision_frequencies(m, gamma, c1, c2, d):
    r"""Every collision frequency of the GMD06 scheme at :math:`\gamma = T_1/T_2`, with shared roots.

    The same integrals as :func:`mass_collision_frequency`, :func:`heat_frequency_self`,
    :func:`heat_frequency_cross`, :func:`heat_mass_coupling`, :func:`viscosity_frequency_self`
    and :func:`viscosity_frequency_cross` for the pairs :math:`(1, 2)` and :math:`(2, 1)`,
    written with the powers of :math:`t = \theta_1/\theta_2 = \mu_{12}/(\mu_{21}\gamma)` and
    :math:`u = 1+t` of :func:`ratio_roots` (the pair :math:`(2, 1)` from
    :func:`reversed_roots`) and :math:`\theta_2^{-1/2} = (\mu_{12}\gamma_2)^{1/2}`,
    :math:`\theta_1^{-1/2} = \theta_2^{-1/2}t^{-1/2}`; the prefactors become

    .. math::

        \nu^* = \frac{2P_d}{d}(1+\alpha_{12})\,\theta_2^{-1/2}u^{1/2}t^{-1/2}
        \Big[x_1\mu_{12} + x_2\mu_{21} - \frac{c_1x_1\mu_{12} + c_2x_2\mu_{21}t^2}{16u^2}\Big],\qquad
        \theta_i\theta_j^{-3/2} = t\,\theta_j^{-1/2},

    .. math::

        \tau_{ij} = \frac{4P_d}{d(d+2)}\frac{\mu_{ji}^2\theta_j^{3/2}}{x_i}\Big[x_is_{ii}t^{3/2}B_{ii}
        - x_jt^3\big(k_L^0 + c_jk_L^c\big) + \frac{\mu_{ij}}{\mu_{ji}}x_it^2\big(k_M^0 + c_ik_M^c\big)\Big]

    (:math:`B_{ii}` the like-collision bracket of :math:`\Omega_{ii}`), so that the eleven
    frequencies cost three square roots and eight divisions, against about twenty and fifty
    for the pair functions.  This is what the kernel evaluates (``collision_stage`` of
    :mod:`granmix.theory.kernel`); the pair functions are the reference it is tested against.

    Parameters
    ----------
    m : Mixture
        The mixture (:func:`~granmix.theory.parameters.mixture`).
    gamma : array_like
        :math:`T_1/T_2`, dimensionless, > 0.
    c1, c2 : array_like
        Fourth cumulants, dimensionless.
    d : int or float
        Spatial dimension.

    Returns
    -------
    CollisionFrequencies
        Dimensionless (:class:`~granmix.theory.records.CollisionFrequencies`).

    References
    ----------
    GMD06 Eqs. (A4), (A11)–(A17), (A25)–(A26); ``docs/theory.md``, Secs. 4–6.

    Examples
    --------
    >>> from granmix.theory.hcs import hcs_pair
    >>> from granmix.theory.parameters import mixture
    >>> m = mixture(4.0, 1.5, 0.3, 0.8, 0.9, 0.7, 3)
    >>> f = collision_frequencies(m, 1.7, 0.05, -0.02, 3)
    >>> p = hcs_pair(m, 1.7, 0.05, -0.02)
    >>> bool(abs(f.tau21 / heat_mass_coupling(swapped(p), 3) - 1) < 1e-14)
    True
    """
    x1 = m.x1
    x2 = m.x2
    r = ratio_roots(m.mu12 / (m.mu21 * gamma))
    q = reversed_roots(r)
    _, g2 = species_temperature_ratios(gamma, x1)
    r2 = np.sqrt(m.mu12 * g2)  # theta2^-1/2
    r1 = r2 * r.ist            # theta1^-1/2
    th2 = 1.0 / (r2 * r2)
    r2_3 = th2 * th2 * r2         # theta2^3/2
    r1_3 = r2_3 * r.t * r.st      # theta1^3/2
    p = species_pair(m, r.t * th2, th2, c1, c2)
    pdd = dimension_prefactor(d) / (d * (d + 2.0))
    rho = m.mass_ratio  # mu12/mu21
    irho = 1.0 / rho
    nu11, nu12, tau12, lam11, lam12 = _ordered_pair_frequencies(p, r, r1, r2, r2_3, rho, irho, 1.0 / x1, pdd, d)
    nu22, nu21, tau21, lam22, lam21 = _ordered_pair_frequencies(swapped(p), q, r2, r1, r1_3, irho, rho, 1.0 / x2,
                                                                pdd, d)
    iu2 = r.isu * r.isu
    nu_star = 2.0 * (d + 2.0) * pdd * (1.0 + m.alpha12) * r2 * r.su * r.ist * (
        x1 * m.mu12 + x2 * m.mu21 - (c1 * x1 * m.mu12 + c2 * x2 * m.mu21 * r.t * r.t) / 16.0 * iu2 * iu2)
    return CollisionFrequencies(nu_star, nu11, nu12, nu21, nu22, tau12, tau21, lam11, lam12, lam21, lam22)
