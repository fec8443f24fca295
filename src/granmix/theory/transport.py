r"""Navier–Stokes transport coefficients of the dilute granular binary mixture.

Constitutive equations (GMD06 Eqs. (2.1)–(2.3), :math:`d` dimensions):

.. math::

    \mathbf{j}_1 &= -\frac{m_1m_2n}{\rho}D\nabla x_1 - \frac{\rho}{p}D_p\nabla p
                   - \frac{\rho}{T}D'\nabla T, \qquad \mathbf{j}_2 = -\mathbf{j}_1,\\
    \mathbf{q} &= -T^2D''\nabla x_1 - L\nabla p - \lambda\nabla T,\\
    P_{k\ell} &= p\delta_{k\ell} - \eta\Big(\nabla_\ell u_k + \nabla_k u_\ell
                 - \frac{2}{d}\delta_{k\ell}\nabla\cdot\mathbf{u}\Big).

Mass-flux coefficients in the first Sonine approximation, heat-flux coefficients in the
second, shear viscosity in the first.  Reduced coefficients follow GMD06 Eqs. (2.8),
(2.12)–(2.14) and (A22.1) with :math:`5/2 \to (d+2)/2`; every function here is a small,
branch-free formula (see :mod:`granmix._jit`).
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np

from .._jit import jitable
from ..inputs import areal_density, sigma12, thermal_speed

__all__ = [
    "pressure_diffusion_reduced",
    "thermal_diffusion_reduced",
    "mutual_diffusion_reduced",
    "SpeciesMatrix",
    "HeatSources",
    "HeatSonine",
    "heat_flux_matrix",
    "heat_flux_solve",
    "heat_flux_sources",
    "heat_flux_combination",
    "shear_viscosity_reduced",
    "heat_coefficient_star",
    "shear_viscosity_star",
    "thermal_conductivity_reduced",
    "pressure_heat_coefficient_reduced",
    "dufour_coefficient_reduced",
    "CoefficientUnits",
    "coefficient_units",
]


# --- mass flux ---------------------------------------------------------------------------


@jitable
def pressure_diffusion_reduced(x1, gamma1, mass_ratio, zeta, nu):
    r"""Reduced pressure-diffusion coefficient :math:`D_p^*` (GMD06 Eq. (2.10)).

    .. math::

        D_p^* = x_1\Big[\gamma_1 - \frac{\mu(1+\delta)}{1+\mu\delta}\Big]
        \Big(\nu^* - \frac32\zeta^* + \frac{\zeta^{*2}}{2\nu^*}\Big)^{-1},
        \qquad \delta = x_1/x_2,

    :math:`D_p = (nT/\rho\nu_0)D_p^*`.  Note :math:`\mu(1+\delta)/(1+\mu\delta) =
    m_1/\bar m`, :math:`\bar m = \rho/n`.

    Parameters
    ----------
    x1 : array_like
        Mole fraction, dimensionless.
    gamma1 : array_like
        :math:`T_1/T`, dimensionless.
    mass_ratio : array_like
        :math:`m_1/m_2`, dimensionless.
    zeta, nu : array_like
        :math:`\zeta^*` and :math:`\nu^*`, dimensionless.

    Returns
    -------
    ndarray
        Dimensionless.

    Examples
    --------
    >>> pressure_diffusion_reduced(0.5, 1.0, 1.0, 0.0, 1.0)
    0.0
    """
    x2 = 1.0 - x1
    m1_over_mbar = mass_ratio / (x1 * mass_ratio + x2)
    return x1 * (gamma1 - m1_over_mbar) / (nu - 1.5 * zeta + zeta * zeta / (2.0 * nu))


@jitable
def thermal_diffusion_reduced(zeta, nu, dp_star):
    r"""Reduced thermal-diffusion coefficient :math:`D'^*` (GMD06 Eq. (2.11)).

    .. math::

        D'^* = -\frac{\zeta^*}{2\nu^*}D_p^*, \qquad D' = \frac{nT}{\rho\nu_0}D'^*

    Parameters
    ----------
    zeta, nu : array_like
        :math:`\zeta^*`, :math:`\nu^*`, dimensionless.
    dp_star : array_like
        :math:`D_p^*`, dimensionless.

    Returns
    -------
    ndarray
        Dimensionless.

    Examples
    --------
    >>> thermal_diffusion_reduced(0.5, 1.0, 0.2)
    -0.05
    """
    return -zeta / (2.0 * nu) * dp_star


@jitable
def mutual_diffusion_reduced(dx1gamma1, dzeta, zeta, nu, dp_star):
    r"""Reduced mutual-diffusion coefficient :math:`D^*` (GMD06 Eq. (2.9)).

    .. math::

        D^* = \Big[\Big(\frac{\partial x_1\gamma_1}{\partial x_1}\Big)_{p,T}
        + \Big(\frac{\partial\zeta^*}{\partial x_1}\Big)_{p,T}
        \Big(1-\frac{\zeta^*}{2\nu^*}\Big)D_p^*\Big]\Big(\nu^*-\frac12\zeta^*\Big)^{-1},
        \qquad D = \frac{\rho T}{m_1m_2\nu_0}D^*

    Parameters
    ----------
    dx1gamma1 : array_like
        :math:`\partial(x_1\gamma_1)/\partial x_1` at constant :math:`p, T`, dimensionless.
    dzeta : array_like
        :math:`\partial\zeta^*/\partial x_1` at constant :math:`p, T`, dimensionless.
    zeta, nu, dp_star : array_like
        :math:`\zeta^*`, :math:`\nu^*`, :math:`D_p^*`, dimensionless.

    Returns
    -------
    ndarray
        Dimensionless.

    Examples
    --------
    Elastic, equal species (:math:`\nu^* = 4/3`): :math:`D^* = 3/4`.

    >>> mutual_diffusion_reduced(1.0, 0.0, 0.0, 4.0 / 3.0, 0.0)
    0.75
    """
    return (dx1gamma1 + dzeta * (1.0 - zeta / (2.0 * nu)) * dp_star) / (nu - 0.5 * zeta)


# --- heat flux ---------------------------------------------------------------------------


class SpeciesMatrix(NamedTuple):
    r"""A 2x2 matrix over the species, e.g. the collision frequencies :math:`\nu_{ij}` or
    :math:`\lambda_{ij}` (dimensionless)."""

    m11: float
    m12: float
    m21: float
    m22: float


class HeatSources(NamedTuple):
    """Right-hand side :math:`Y` of the heat-flux system (:func:`heat_flux_sources`)."""

    y1: float
    y2: float
    y3: float
    y4: float
    y5: float
    y6: float


class HeatSonine(NamedTuple):
    r"""Solution of the heat-flux system (:func:`heat_flux_solve`): the species Sonine
    coefficients :math:`d_i'', \ell_i, \lambda_i` and the block determinants."""

    d1: float
    d2: float
    l1: float
    l2: float
    lam1: float
    lam2: float
    delta_a: float
    delta_b: float


def heat_flux_matrix(nu, zeta, dzeta):
    r"""The :math:`6\times6` matrix :math:`\Lambda` of the heat-flux Sonine coefficients.

    Unknowns :math:`X = (d_1'', d_2'', \ell_1, \ell_2, \lambda_1, \lambda_2)`, equations
    :math:`\Lambda X = Y` (GMD06 Eqs. (A5)–(A7)):

    .. math::

        \Lambda = \begin{pmatrix}
        \nu_{11}-\frac32\zeta^* & \nu_{12} & -\zeta^*_{x} & 0 & -\zeta^*_{x} & 0\\
        \nu_{21} & \nu_{22}-\frac32\zeta^* & 0 & -\zeta^*_{x} & 0 & -\zeta^*_{x}\\
        0 & 0 & \nu_{11}-\frac52\zeta^* & \nu_{12} & -\zeta^* & 0\\
        0 & 0 & \nu_{21} & \nu_{22}-\frac52\zeta^* & 0 & -\zeta^*\\
        0 & 0 & \frac12\zeta^* & 0 & \nu_{11}-\zeta^* & \nu_{12}\\
        0 & 0 & 0 & \frac12\zeta^* & \nu_{21} & \nu_{22}-\zeta^*
        \end{pmatrix},\qquad \zeta^*_x = \Big(\frac{\partial\zeta^*}{\partial x_1}\Big)_{p,T}.

    The diagonal shifts come from the time derivative :math:`-\zeta(T\partial_T +
    p\partial_p)` acting on coefficients that scale as :math:`T^{3/2}`,
    :math:`T^{3/2}/p` and :math:`T^{1/2}`; they are independent of :math:`d`.
    This NumPy form is for inspection and tests; :func:`heat_flux_solve` solves the same
    system by block elimination.

    Parameters
    ----------
    nu : SpeciesMatrix
        Heat-flux collision frequencies :math:`\nu_{ij}`, dimensionless
        (:func:`~granmix.theory.collision.heat_frequency_self`,
        :func:`~granmix.theory.collision.heat_frequency_cross`).
    zeta, dzeta : array_like
        :math:`\zeta^*` and :math:`\partial\zeta^*/\partial x_1`, dimensionless.

    Returns
    -------
    ndarray, shape ``(..., 6, 6)``
        Dimensionless.

    References
    ----------
    GMD06 Eqs. (A3), (A5)–(A7).

    Examples
    --------
    >>> heat_flux_matrix(SpeciesMatrix(1.0, 0.1, 0.2, 2.0), 0.0, 0.0)[2:4, 2:4]
    array([[1. , 0.1],
           [0.2, 2. ]])
    """
    args = np.broadcast_arrays(*(np.asarray(a, dtype=float) for a in (*nu, zeta, dzeta)))
    nu11, nu12, nu21, nu22, zeta, dzeta = args
    m = np.zeros(nu11.shape + (6, 6))
    for blk, shift in ((0, 1.5), (2, 2.5), (4, 1.0)):
        m[..., blk, blk] = nu11 - shift * zeta
        m[..., blk, blk + 1] = nu12
        m[..., blk + 1, blk] = nu21
        m[..., blk + 1, blk + 1] = nu22 - shift * zeta
    m[..., 0, 2] = m[..., 0, 4] = m[..., 1, 3] = m[..., 1, 5] = -dzeta
    m[..., 2, 4] = m[..., 3, 5] = -zeta
    m[..., 4, 2] = m[..., 5, 3] = 0.5 * zeta
    return m


@jitable
def heat_flux_solve(nu, zeta, dzeta, y):
    r"""Solve :math:`\Lambda X = Y` (see :func:`heat_flux_matrix`) by block elimination.

    Adding the :math:`\nabla p` and :math:`\nabla T` rows shows that
    :math:`s_i = \ell_i + \lambda_i` obeys
    :math:`(\nu - 2\zeta^*)s = (Y_3+Y_5, Y_4+Y_6)`; then
    :math:`(\nu - \frac32\zeta^*)\ell = (Y_3 + \zeta^*s_1, Y_4 + \zeta^*s_2)`,
    :math:`\lambda = s - \ell`, and
    :math:`(\nu - \frac32\zeta^*)d'' = (Y_1 + \zeta^*_x s_1, Y_2 + \zeta^*_x s_2)`, where
    :math:`\nu` is the :math:`2\times2` matrix :math:`(\nu_{ij})`.  Hence
    :math:`\det\Lambda = \Delta_a^2\Delta_b` with the two :math:`2\times2` determinants

    .. math::

        \Delta_a = (\nu_{11}-\tfrac32\zeta^*)(\nu_{22}-\tfrac32\zeta^*) - \nu_{12}\nu_{21},\qquad
        \Delta_b = (\nu_{11}-2\zeta^*)(\nu_{22}-2\zeta^*) - \nu_{12}\nu_{21}

    (GMD06's :math:`\Delta` of Eq. (A21) is :math:`4\Delta_a\Delta_b`).  The Sonine
    solution breaks down where :math:`\Delta_a` or :math:`\Delta_b` vanishes.

    Parameters
    ----------
    nu : SpeciesMatrix
        Heat-flux collision frequencies :math:`\nu_{ij}`, dimensionless.
    zeta, dzeta : array_like
        :math:`\zeta^*` and :math:`\partial\zeta^*/\partial x_1`, dimensionless.
    y : HeatSources
        Right-hand side (:func:`heat_flux_sources`), dimensionless.

    Returns
    -------
    HeatSonine
        The Sonine coefficients and the two determinants, dimensionless.

    References
    ----------
    GMD06 Eqs. (A5)–(A9), (A18)–(A21).

    Examples
    --------
    >>> out = heat_flux_solve(SpeciesMatrix(1.0, 0.0, 0.0, 1.0), 0.0, 0.0, HeatSources(0.0, 0.0, 0.0, 0.0, -1.0, -1.0))
    >>> [float(v) for v in out]
    [0.0, 0.0, 0.0, 0.0, -1.0, -1.0, 1.0, 1.0]
    """
    nu12 = nu.m12
    nu21 = nu.m21
    a11 = nu.m11 - 1.5 * zeta
    a22 = nu.m22 - 1.5 * zeta
    b11 = nu.m11 - 2.0 * zeta
    b22 = nu.m22 - 2.0 * zeta
    off = nu12 * nu21
    delta_a = a11 * a22 - off
    delta_b = b11 * b22 - off
    ia = 1.0 / delta_a
    ib = 1.0 / delta_b
    r1 = y.y3 + y.y5
    r2 = y.y4 + y.y6
    s1 = (b22 * r1 - nu12 * r2) * ib
    s2 = (b11 * r2 - nu21 * r1) * ib
    r1 = y.y3 + zeta * s1
    r2 = y.y4 + zeta * s2
    l1 = (a22 * r1 - nu12 * r2) * ia
    l2 = (a11 * r2 - nu21 * r1) * ia
    r1 = y.y1 + dzeta * s1
    r2 = y.y2 + dzeta * s2
    d1 = (a22 * r1 - nu12 * r2) * ia
    d2 = (a11 * r2 - nu21 * r1) * ia
    return HeatSonine(d1, d2, l1, l2, s1 - l1, s2 - l2, delta_a, delta_b)


@jitable
def heat_flux_sources(m, h, mf, tau12, tau21):
    r"""Right-hand side :math:`Y` of the heat-flux system (GMD06 Eqs. (A5)–(A9), generalized).

    With :math:`k_1 = \tau_{12} - \zeta^*/(x_1\gamma_1^2)` and
    :math:`k_2 = \tau_{21} - \zeta^*/(x_2\gamma_2^2)`,

    .. math::

        Y_1 &= D^*k_1 - \frac{1}{\gamma_1^2}\frac{\partial\gamma_1}{\partial x_1}
               - \frac{1}{2x_1\gamma_1^3}\frac{\partial(x_1\gamma_1^2c_1)}{\partial x_1}, &
        Y_2 &= -D^*k_2 - \frac{1}{\gamma_2^2}\frac{\partial\gamma_2}{\partial x_1}
               - \frac{1}{2x_2\gamma_2^3}\frac{\partial(x_2\gamma_2^2c_2)}{\partial x_1},\\
        Y_3 &= -\frac{c_1}{2\gamma_1} + D_p^*k_1, & Y_4 &= -\frac{c_2}{2\gamma_2} - D_p^*k_2,\\
        Y_5 &= -\frac{1+c_1/2}{\gamma_1} + D'^*k_1, & Y_6 &= -\frac{1+c_2/2}{\gamma_2} - D'^*k_2,

    all :math:`x_1`-derivatives at constant :math:`p, T`.  The :math:`c_i` terms are the
    exact sources of the Chapman–Enskog equations evaluated with the non-Maxwellian HCS
    distributions (``docs/theory.md``); with :math:`c_i = 0` this is GMD06 as printed.

    Parameters
    ----------
    m : Mixture
        The mixture; uses ``x1, x2``.
    h : HCSState
        Temperature ratios, :math:`\zeta^*`, cumulants and their :math:`x_1`-derivatives
        (:class:`~granmix.theory.records.HCSState`), dimensionless.
    mf : MassFlux
        :math:`D^*, D_p^*, D'^*` (:class:`~granmix.theory.records.MassFlux`), dimensionless.
    tau12, tau21 : array_like
        Heat-mass coupling frequencies (:func:`~granmix.theory.collision.heat_mass_coupling`),
        dimensionless.

    Returns
    -------
    HeatSources
        Dimensionless.

    References
    ----------
    GMD06 Eqs. (A5)–(A9); ``docs/theory.md``, Sec. 5.

    Examples
    --------
    Elastic, equal species: only the temperature-gradient sources remain.

    >>> from granmix.theory.parameters import mixture
    >>> from granmix.theory.records import HCSState, MassFlux
    >>> h = HCSState(1.0, 1.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0)
    >>> tuple(heat_flux_sources(mixture(1.0, 1.0, 0.5, 1.0, 1.0, 1.0, 3), h, MassFlux(4 / 3, 0.75, 0.0, 0.0),
    ...                         0.0, 0.0))
    (0.0, -0.0, 0.0, -0.0, -1.0, -1.0)
    """
    x1 = m.x1
    x2 = m.x2
    g1 = h.gamma1
    g2 = h.gamma2
    c1 = h.c1
    c2 = h.c2
    zeta = h.zeta
    ig1 = 1.0 / g1
    ig2 = 1.0 / g2
    ig1sq = ig1 * ig1
    ig2sq = ig2 * ig2
    ix1 = 1.0 / x1
    ix2 = 1.0 / x2
    dx1g1sq_c1 = g1 * g1 * c1 + x1 * (2.0 * g1 * h.dgamma1 * c1 + g1 * g1 * h.dc1)  # d(x1 gamma1^2 c1)/dx1
    dx2g2sq_c2 = -g2 * g2 * c2 + x2 * (2.0 * g2 * h.dgamma2 * c2 + g2 * g2 * h.dc2)  # d(x2 gamma2^2 c2)/dx1
    k1 = tau12 - zeta * ix1 * ig1sq
    k2 = tau21 - zeta * ix2 * ig2sq
    return HeatSources(
        mf.D_star * k1 - h.dgamma1 * ig1sq - 0.5 * dx1g1sq_c1 * ix1 * ig1sq * ig1,
        -mf.D_star * k2 - h.dgamma2 * ig2sq - 0.5 * dx2g2sq_c2 * ix2 * ig2sq * ig2,
        -0.5 * c1 * ig1 + mf.Dp_star * k1,
        -0.5 * c2 * ig2 - mf.Dp_star * k2,
        -(1.0 + 0.5 * c1) * ig1 + mf.Dprime_star * k1,
        -(1.0 + 0.5 * c2) * ig2 - mf.Dprime_star * k2,
    )


@jitable
def heat_flux_combination(m, h, s1, s2, mass_coefficient, d):
    r"""Reduced heat-flux coefficient from the species Sonine coefficients.

    GMD06 Eqs. (2.12)–(2.14), with :math:`5/2 \to (d+2)/2`:

    .. math::

        K^* = -\frac{d+2}{2}\Big[\frac{x_1\gamma_1^3}{\mu_{12}}s_1 + \frac{x_2\gamma_2^3}{\mu_{21}}s_2
        - \Big(\frac{\gamma_1}{\mu_{12}} - \frac{\gamma_2}{\mu_{21}}\Big)K_m\Big]

    where :math:`(s_i, K_m)` is :math:`(d_i'', D^*)`, :math:`(\ell_i, D_p^*)` or
    :math:`(\lambda_i, D'^*)`, giving :math:`D'' = (n/(m_1+m_2)\nu_0)K^*`,
    :math:`L = (T/(m_1+m_2)\nu_0)K^*`, :math:`\lambda = (nT/(m_1+m_2)\nu_0)K^*`.  The
    last term is the enthalpy carried by diffusion,
    :math:`\tfrac{d+2}{2}(T_1/m_1 - T_2/m_2)\mathbf{j}_1`.

    Parameters
    ----------
    m : Mixture
        The mixture; uses ``x1, x2, mu12, mu21``.
    h : HCSState
        The HCS; uses ``gamma1, gamma2``.
    s1, s2 : array_like
        Species Sonine coefficients, dimensionless.
    mass_coefficient : array_like
        Matching reduced mass-flux coefficient, dimensionless.
    d : int or float
        Spatial dimension.

    Returns
    -------
    ndarray
        Dimensionless.

    References
    ----------
    GMD06 Eqs. (2.12)–(2.14).

    Examples
    --------
    >>> from granmix.theory.parameters import mixture
    >>> from granmix.theory.records import HCSState
    >>> h = HCSState(1.0, 1.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0)
    >>> heat_flux_combination(mixture(1.0, 1.0, 0.5, 1.0, 1.0, 1.0, 3), h, -1.0, -1.0, 0.0, 3)
    5.0
    """
    g1 = h.gamma1
    g2 = h.gamma2
    return -0.5 * (d + 2.0) * (
        m.x1 * g1**3 / m.mu12 * s1 + m.x2 * g2**3 / m.mu21 * s2 - (g1 / m.mu12 - g2 / m.mu21) * mass_coefficient
    )


# --- shear viscosity ---------------------------------------------------------------------


@jitable
def shear_viscosity_reduced(m, h, lam):
    r"""Reduced shear viscosity :math:`\eta\nu_0/(nT)` (GMD06 Eqs. (A22.1)–(A24)).

    .. math::

        \frac{\eta\nu_0}{nT} = x_1\gamma_1^2\eta_1 + x_2\gamma_2^2\eta_2,\qquad
        \eta_1 = \frac{2\gamma_2(2\lambda_{22}-\zeta^*) - 4\gamma_1\lambda_{12}}
        {\gamma_1\gamma_2[\zeta^{*2} - 2\zeta^*(\lambda_{11}+\lambda_{22})
        + 4(\lambda_{11}\lambda_{22}-\lambda_{12}\lambda_{21})]}

    and :math:`\eta_2` by :math:`1\leftrightarrow2`.

    Parameters
    ----------
    m : Mixture
        The mixture; uses ``x1, x2``.
    h : HCSState
        The HCS; uses ``gamma1, gamma2, zeta``.
    lam : SpeciesMatrix
        Viscosity collision frequencies :math:`\lambda_{ij}`, dimensionless.

    Returns
    -------
    ndarray
        Dimensionless.

    References
    ----------
    GMD06 Eqs. (A22.1)–(A24).

    Examples
    --------
    Elastic hard spheres, :math:`\lambda_{11}+\lambda_{12} = 8/5`: :math:`5/8`.

    >>> from granmix.theory.parameters import mixture
    >>> from granmix.theory.records import HCSState
    >>> h = HCSState(1.0, 1.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0)
    >>> shear_viscosity_reduced(mixture(1.0, 1.0, 0.5, 1.0, 1.0, 1.0, 3), h,
    ...                         SpeciesMatrix(28 / 15, -4 / 15, -4 / 15, 28 / 15))
    0.625
    """
    g1 = h.gamma1
    g2 = h.gamma2
    zeta = h.zeta
    lam11 = lam.m11
    lam22 = lam.m22
    iden = 1.0 / (g1 * g2 * (zeta * zeta - 2.0 * zeta * (lam11 + lam22) + 4.0 * (lam11 * lam22 - lam.m12 * lam.m21)))
    eta1 = (2.0 * g2 * (2.0 * lam22 - zeta) - 4.0 * g1 * lam.m12) * iden
    eta2 = (2.0 * g1 * (2.0 * lam11 - zeta) - 4.0 * g2 * lam.m21) * iden
    return m.x1 * g1 * g1 * eta1 + m.x2 * g2 * g2 * eta2


# --- derived coefficients, in reduced form (no units involved) ----------------------------


@jitable
def heat_coefficient_star(mu12, mu21, K):
    r"""Reduced heat-flux coefficient of the stability analysis (GMD06 Eq. (5.12)).

    .. math::

        D''^* = \frac{\nu_0 T D''}{n v_0^2},\quad L^* = \frac{\nu_0 L}{v_0^2},\quad
        \lambda^* = \frac{\nu_0\lambda}{n v_0^2}\quad = \frac{\mu_{12}\mu_{21}}{2}K

    with :math:`K` the matching bracket of (2.12)–(2.14) (:func:`heat_flux_combination`),
    since :math:`T/((m_1+m_2)v_0^2) = \mu_{12}\mu_{21}/2`.

    Parameters
    ----------
    mu12, mu21 : array_like
        Mass fractions, dimensionless.
    K : array_like
        :math:`D''_k`, :math:`L_k` or :math:`\lambda_k`, dimensionless.

    Returns
    -------
    ndarray
        Dimensionless.

    Examples
    --------
    >>> heat_coefficient_star(0.5, 0.5, 8.0)
    1.0
    """
    return 0.5 * mu12 * mu21 * K


@jitable
def shear_viscosity_star(mass_ratio, x1, eta_k):
    r"""Reduced shear viscosity of the stability analysis, :math:`\eta^* = \nu_0\eta/(\rho v_0^2)`
    (GMD06 Eq. (5.11)).

    .. math::

        \eta^* = \frac{\mu_{12}}{2(x_1\mu + x_2)}\,\eta_k,\qquad \eta_k = \frac{\eta\nu_0}{nT}

    since :math:`nT/(\rho v_0^2) = m_1m_2/(2\bar m(m_1+m_2))`, :math:`\bar m = \rho/n`.

    Parameters
    ----------
    mass_ratio, x1 : array_like
        :math:`m_1/m_2` and the mole fraction, dimensionless.
    eta_k : array_like
        :math:`\eta\nu_0/(nT)` (:func:`shear_viscosity_reduced`), dimensionless.

    Returns
    -------
    ndarray
        Dimensionless.

    Examples
    --------
    >>> shear_viscosity_star(1.0, 0.5, 0.625)   # elastic equal spheres: 5/32
    0.15625
    """
    return eta_k * mass_ratio / (2.0 * (1.0 + mass_ratio) * (x1 * mass_ratio + 1.0 - x1))


@jitable
def thermal_conductivity_reduced(lambda_k, Dpp_k, Dprime_star, D_star):
    r"""Thermal conductivity in the units of :math:`\lambda` (GMD06 Eq. (2.18), reduced).

    .. math::

        \kappa = \lambda - \frac{\rho^2T^2}{m_1m_2p}\frac{D''D'}{D}
        \quad\Longleftrightarrow\quad
        \kappa_k = \lambda_k - \frac{D''_k D'^*}{D^*},\qquad
        \kappa = \frac{nT}{(m_1+m_2)\nu_0}\kappa_k .

    The coefficient of :math:`-\nabla T` in the heat flow :math:`\mathbf{J}_q` at zero
    diffusion flux.

    Parameters
    ----------
    lambda_k, Dpp_k : array_like
        Brackets of GMD06 (2.14), (2.12), dimensionless.
    Dprime_star, D_star : array_like
        :math:`D'^*`, :math:`D^*` (2.8), dimensionless.

    Returns
    -------
    ndarray
        Dimensionless.

    Examples
    --------
    >>> thermal_conductivity_reduced(2.0, 1.0, 0.5, 0.25)
    0.0
    """
    return lambda_k - Dpp_k * Dprime_star / D_star


@jitable
def pressure_heat_coefficient_reduced(L_k, Dpp_k, Dp_star, D_star):
    r"""Coefficient :math:`L_p` of :math:`-\nabla p` in the heat flow, in the units of :math:`L`
    (GMD06 Eq. (2.20), reduced).

    .. math::

        L_p = L - \frac{\rho^2T}{n^2m_1m_2}\frac{D''D_p}{D}
        \quad\Longleftrightarrow\quad
        L_{p,k} = L_k - \frac{D''_k D_p^*}{D^*},\qquad L_p = \frac{T}{(m_1+m_2)\nu_0}L_{p,k};

    :math:`L_p^*` of GMD06 Fig. 6 is :math:`-\frac{2}{d+2}L_{p,k}` (erratum E4).  Zero for
    elastic collisions.

    Parameters
    ----------
    L_k, Dpp_k : array_like
        Brackets of GMD06 (2.13), (2.12), dimensionless.
    Dp_star, D_star : array_like
        :math:`D_p^*`, :math:`D^*`, dimensionless.

    Returns
    -------
    ndarray
        Dimensionless.

    Examples
    --------
    >>> pressure_heat_coefficient_reduced(1.0, 2.0, 0.25, 1.0)
    0.5
    """
    return L_k - Dpp_k * Dp_star / D_star


@jitable
def dufour_coefficient_reduced(mass_ratio, x1, Dpp_k, D_star, d):
    r"""Dufour coefficient (thermal-diffusion factor) :math:`\kappa_T` (GMD06 Eq. (2.19)).

    .. math::

        \kappa_T = T\frac{D''}{D} - \frac{d+2}{2}\frac{n}{\rho}(m_2 - m_1)
        = \frac{\mu_{12}}{x_1\mu + x_2}\frac{D''_k}{D^*} - \frac{d+2}{2}\frac{1-\mu}{x_1\mu + x_2}

    Dimensionless; antisymmetric under :math:`1\leftrightarrow2`.

    Parameters
    ----------
    mass_ratio, x1 : array_like
        :math:`m_1/m_2` and the mole fraction, dimensionless.
    Dpp_k, D_star : array_like
        Bracket of (2.12) and :math:`D^*`, dimensionless.
    d : int or float
        Spatial dimension.

    Returns
    -------
    ndarray
        Dimensionless.

    Examples
    --------
    >>> dufour_coefficient_reduced(1.0, 0.5, 0.0, 1.0, 3)
    0.0
    """
    mbar = x1 * mass_ratio + 1.0 - x1
    return (mass_ratio / (1.0 + mass_ratio) * Dpp_k / D_star - 0.5 * (d + 2.0) * (1.0 - mass_ratio)) / mbar


# --- units of the dimensional coefficients -------------------------------------------------


class CoefficientUnits(NamedTuple):
    r"""The factor that makes each reduced coefficient dimensional (GMD06 (2.8), (2.12)–(2.14), (A22)).

    ``D`` multiplies :math:`D^*`, ``Dp`` :math:`D_p^*` and :math:`D'^*`, ``Dpp``
    :math:`D''_k`, ``L`` :math:`L_k` and :math:`L_{p,k}`, ``lam`` :math:`\lambda_k`,
    :math:`\kappa_k` and :math:`(\kappa+nL_p)_k`, ``eta`` :math:`\eta_k`.
    """

    D: float
    Dp: float
    Dpp: float
    L: float
    lam: float
    eta: float


@jitable
def _per_cross_section(x, sigma, d):
    # x / sigma^(d-1), by repeated division (finite whenever the result is)
    if d == 3:
        return x / sigma / sigma
    if d == 2:
        return x / sigma
    return x / sigma ** (d - 1.0)


@jitable
def coefficient_units(m, u, d):
    r"""Units of the reduced coefficients in the unit system of :math:`m_2, \sigma_2, n, T`.

    .. math::

        [D] = \frac{\rho T}{m_1m_2\nu_0},\ [D_p] = [D'] = \frac{nT}{\rho\nu_0},\
        [D''] = \frac{n}{(m_1+m_2)\nu_0},\ [L] = \frac{T}{(m_1+m_2)\nu_0},\
        [\lambda] = \frac{nT}{(m_1+m_2)\nu_0},\ [\eta] = \frac{nT}{\nu_0}

    (GMD06 (2.8), (2.12)–(2.14), (A22)), with :math:`\nu_0 = \sqrt\pi\, n\sigma_{12}^{d-1}v_0`.
    The powers of :math:`n` cancel analytically and are cancelled here, so that each factor
    is finite whenever it is representable (e.g. :math:`n = 10^{300}`,
    :math:`\sigma_2 = 10^{-150}`).

    Parameters
    ----------
    m : Mixture
        The mixture; uses ``mass_ratio, size_ratio, x1``.
    u : Units
        Mass and diameter of species 2, number density, temperature (:math:`k_B = 1`)
        (:class:`granmix.inputs.Units`).
    d : int or float
        Spatial dimension.

    Returns
    -------
    CoefficientUnits

    References
    ----------
    GMD06 Eqs. (2.8), (2.12)–(2.14), (A22).

    Examples
    --------
    >>> from granmix.inputs import Units
    >>> from granmix.theory.parameters import mixture
    >>> f = coefficient_units(mixture(1.0, 1.0, 0.5, 1.0, 1.0, 1.0, 3), Units(1.0, 1.0, 1.0, 1.0), 3)
    >>> bool(abs(f.eta - 1 / (2 * np.sqrt(np.pi))) < 1e-15)   # nT/nu0, nu0 = 2 sqrt(pi)
    True
    """
    mass_ratio = m.mass_ratio
    x1 = m.x1
    m2 = u.m2
    n = u.n
    T = u.T
    v0 = thermal_speed(mass_ratio, m2, T)
    sig = sigma12(m.size_ratio, u.sigma2)
    # w = T/(sqrt(pi) v0) = n T sigma12^(d-1)/nu0, written without T/v0 (finite whenever w is)
    w = np.sqrt(T) * np.sqrt(m2) / (1.7724538509055159 * np.sqrt(2.0 * (1.0 + mass_ratio) / mass_ratio))
    mbar = (x1 * mass_ratio + 1.0 - x1) * m2
    msum = (1.0 + mass_ratio) * m2
    area = areal_density(n, sig, d)
    return CoefficientUnits(
        _per_cross_section(w * (x1 * mass_ratio + 1.0 - x1) / (mass_ratio * m2), sig, d),
        w / mbar / area,
        _per_cross_section(1.0 / (msum * 1.7724538509055159 * v0), sig, d),
        w / msum / area,
        _per_cross_section(w / msum, sig, d),
        _per_cross_section(w, sig, d),
    )
