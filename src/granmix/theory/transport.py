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

import numpy as np

from .._jit import jitable

__all__ = [
    "pressure_diffusion_reduced",
    "thermal_diffusion_reduced",
    "mutual_diffusion_reduced",
    "heat_flux_matrix",
    "heat_flux_solve",
    "heat_flux_sources",
    "heat_flux_combination",
    "shear_viscosity_reduced",
    "thermal_conductivity",
    "dufour_coefficient",
    "pressure_heat_coefficient",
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


def heat_flux_matrix(nu11, nu12, nu21, nu22, zeta, dzeta):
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
    nu11, nu12, nu21, nu22 : array_like
        Heat-flux collision frequencies, dimensionless.
    zeta, dzeta : array_like
        :math:`\zeta^*` and :math:`\partial\zeta^*/\partial x_1`, dimensionless.

    Returns
    -------
    ndarray, shape ``(..., 6, 6)``
        Dimensionless.

    Examples
    --------
    >>> heat_flux_matrix(1.0, 0.1, 0.2, 2.0, 0.0, 0.0)[2:4, 2:4]
    array([[1. , 0.1],
           [0.2, 2. ]])
    """
    args = np.broadcast_arrays(*(np.asarray(a, dtype=float) for a in (nu11, nu12, nu21, nu22, zeta, dzeta)))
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
def heat_flux_solve(nu11, nu12, nu21, nu22, zeta, dzeta, y1, y2, y3, y4, y5, y6):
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
    nu11, nu12, nu21, nu22, zeta, dzeta : array_like
        As in :func:`heat_flux_matrix`, dimensionless.
    y1, y2, y3, y4, y5, y6 : array_like
        Right-hand side (:func:`heat_flux_sources`), dimensionless.

    Returns
    -------
    d1, d2, l1, l2, lam1, lam2, delta_a, delta_b : ndarray
        The Sonine coefficients and the two determinants, dimensionless.

    Examples
    --------
    >>> out = heat_flux_solve(1.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, -1.0, -1.0)
    >>> [float(v) for v in out]
    [0.0, 0.0, 0.0, 0.0, -1.0, -1.0, 1.0, 1.0]
    """
    a11 = nu11 - 1.5 * zeta
    a22 = nu22 - 1.5 * zeta
    b11 = nu11 - 2.0 * zeta
    b22 = nu22 - 2.0 * zeta
    off = nu12 * nu21
    delta_a = a11 * a22 - off
    delta_b = b11 * b22 - off
    r1 = y3 + y5
    r2 = y4 + y6
    s1 = (b22 * r1 - nu12 * r2) / delta_b
    s2 = (b11 * r2 - nu21 * r1) / delta_b
    r1 = y3 + zeta * s1
    r2 = y4 + zeta * s2
    l1 = (a22 * r1 - nu12 * r2) / delta_a
    l2 = (a11 * r2 - nu21 * r1) / delta_a
    r1 = y1 + dzeta * s1
    r2 = y2 + dzeta * s2
    d1 = (a22 * r1 - nu12 * r2) / delta_a
    d2 = (a11 * r2 - nu21 * r1) / delta_a
    return d1, d2, l1, l2, s1 - l1, s2 - l2, delta_a, delta_b


@jitable
def heat_flux_sources(x1, gamma1, gamma2, zeta, tau12, tau21, d_star, dp_star, dpr_star,
                      dgamma1, dgamma2, c1, c2, dx1g1sq_c1, dx2g2sq_c2):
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
    x1, gamma1, gamma2, zeta, tau12, tau21, d_star, dp_star, dpr_star : array_like
        Mole fraction, temperature ratios, :math:`\zeta^*`, coupling frequencies and the
        reduced mass-flux coefficients, all dimensionless.
    dgamma1, dgamma2 : array_like
        :math:`\partial\gamma_i/\partial x_1`, dimensionless.
    c1, c2 : array_like
        Fourth cumulants, dimensionless.
    dx1g1sq_c1, dx2g2sq_c2 : array_like
        :math:`\partial(x_i\gamma_i^2c_i)/\partial x_1`, dimensionless.

    Returns
    -------
    Y1, Y2, Y3, Y4, Y5, Y6 : ndarray
        Dimensionless.

    Examples
    --------
    Elastic, equal species: only the temperature-gradient sources remain.

    >>> heat_flux_sources(0.5, 1.0, 1.0, 0.0, 0.0, 0.0, 0.75, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0)
    (0.0, -0.0, 0.0, -0.0, -1.0, -1.0)
    """
    x2 = 1.0 - x1
    k1 = tau12 - zeta / (x1 * gamma1 * gamma1)
    k2 = tau21 - zeta / (x2 * gamma2 * gamma2)
    y1 = d_star * k1 - dgamma1 / (gamma1 * gamma1) - dx1g1sq_c1 / (2.0 * x1 * gamma1**3)
    y2 = -d_star * k2 - dgamma2 / (gamma2 * gamma2) - dx2g2sq_c2 / (2.0 * x2 * gamma2**3)
    y3 = -c1 / (2.0 * gamma1) + dp_star * k1
    y4 = -c2 / (2.0 * gamma2) - dp_star * k2
    y5 = -(1.0 + 0.5 * c1) / gamma1 + dpr_star * k1
    y6 = -(1.0 + 0.5 * c2) / gamma2 - dpr_star * k2
    return y1, y2, y3, y4, y5, y6


@jitable
def heat_flux_combination(x1, gamma1, gamma2, mu12, mu21, s1, s2, mass_coefficient, d):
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
    x1, gamma1, gamma2, mu12, mu21 : array_like
        Dimensionless state quantities.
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

    Examples
    --------
    >>> heat_flux_combination(0.5, 1.0, 1.0, 0.5, 0.5, -1.0, -1.0, 0.0, 3)
    5.0
    """
    x2 = 1.0 - x1
    return -0.5 * (d + 2.0) * (
        x1 * gamma1**3 / mu12 * s1 + x2 * gamma2**3 / mu21 * s2 - (gamma1 / mu12 - gamma2 / mu21) * mass_coefficient
    )


# --- shear viscosity ---------------------------------------------------------------------


@jitable
def shear_viscosity_reduced(x1, gamma1, gamma2, zeta, lam11, lam12, lam21, lam22):
    r"""Reduced shear viscosity :math:`\eta\nu_0/(nT)` (GMD06 Eqs. (A22.1)–(A24)).

    .. math::

        \frac{\eta\nu_0}{nT} = x_1\gamma_1^2\eta_1 + x_2\gamma_2^2\eta_2,\qquad
        \eta_1 = \frac{2\gamma_2(2\lambda_{22}-\zeta^*) - 4\gamma_1\lambda_{12}}
        {\gamma_1\gamma_2[\zeta^{*2} - 2\zeta^*(\lambda_{11}+\lambda_{22})
        + 4(\lambda_{11}\lambda_{22}-\lambda_{12}\lambda_{21})]}

    and :math:`\eta_2` by :math:`1\leftrightarrow2`.

    Parameters
    ----------
    x1, gamma1, gamma2, zeta : array_like
        Dimensionless.
    lam11, lam12, lam21, lam22 : array_like
        Viscosity collision frequencies, dimensionless.

    Returns
    -------
    ndarray
        Dimensionless.

    Examples
    --------
    Elastic hard spheres, :math:`\lambda_{11}+\lambda_{12} = 8/5`: :math:`5/8`.

    >>> shear_viscosity_reduced(0.5, 1.0, 1.0, 0.0, 28 / 15, -4 / 15, -4 / 15, 28 / 15)
    0.625
    """
    x2 = 1.0 - x1
    den = gamma1 * gamma2 * (zeta * zeta - 2.0 * zeta * (lam11 + lam22) + 4.0 * (lam11 * lam22 - lam12 * lam21))
    eta1 = (2.0 * gamma2 * (2.0 * lam22 - zeta) - 4.0 * gamma1 * lam12) / den
    eta2 = (2.0 * gamma1 * (2.0 * lam11 - zeta) - 4.0 * gamma2 * lam21) / den
    return x1 * gamma1 * gamma1 * eta1 + x2 * gamma2 * gamma2 * eta2


# --- heat flow J_q = q - (d+2)/2 T sum_i j_i/m_i --------------------------------------------


@jitable
def thermal_conductivity(lam, dpp, dprime, diff, rho, T, m1, m2, p):
    r"""Thermal conductivity :math:`\kappa` (GMD06 Eq. (2.18)).

    .. math::

        \kappa = \lambda - \frac{\rho^2T^2}{m_1m_2p}\frac{D''D'}{D}

    The coefficient of :math:`-\nabla T` in the heat flow :math:`\mathbf{J}_q` at zero
    diffusion flux.

    Parameters
    ----------
    lam, dpp, dprime, diff : array_like
        Dimensional :math:`\lambda`, :math:`D''`, :math:`D'`, :math:`D`.
    rho, T, m1, m2, p : array_like
        Mass density, temperature, masses, pressure (consistent units, :math:`k_B = 1`).

    Returns
    -------
    ndarray
        :math:`\kappa`, units of :math:`\lambda`.

    Examples
    --------
    >>> thermal_conductivity(2.0, 1.0, 0.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0)
    2.0
    """
    return lam - rho * rho * T * T / (m1 * m2 * p) * dpp * dprime / diff


@jitable
def dufour_coefficient(dpp, diff, n, rho, T, m1, m2, d):
    r"""Dufour coefficient (thermal-diffusion factor) :math:`\kappa_T` (GMD06 Eq. (2.19)).

    .. math::

        \kappa_T = T\frac{D''}{D} - \frac{d+2}{2}\frac{n}{\rho}(m_2 - m_1)

    Dimensionless; antisymmetric under :math:`1\leftrightarrow2`.

    Parameters
    ----------
    dpp, diff : array_like
        Dimensional :math:`D''` and :math:`D`.
    n, rho, T, m1, m2 : array_like
        Number density, mass density, temperature, masses.
    d : int or float
        Spatial dimension.

    Returns
    -------
    ndarray
        Dimensionless.

    Examples
    --------
    >>> dufour_coefficient(0.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 3)
    0.0
    """
    return T * dpp / diff - 0.5 * (d + 2.0) * n / rho * (m2 - m1)


@jitable
def pressure_heat_coefficient(L, dpp, dp, diff, rho, T, n, m1, m2):
    r"""Coefficient :math:`L_p` of :math:`-\nabla p` in the heat flow (GMD06 Eq. (2.20)).

    .. math::

        L_p = L - \frac{\rho^2T}{n^2m_1m_2}\frac{D''D_p}{D}

    Zero for elastic collisions; new for granular mixtures.

    Parameters
    ----------
    L, dpp, dp, diff : array_like
        Dimensional :math:`L`, :math:`D''`, :math:`D_p`, :math:`D`.
    rho, T, n, m1, m2 : array_like
        Mass density, temperature, number density, masses.

    Returns
    -------
    ndarray
        Units of :math:`L`.

    Examples
    --------
    >>> pressure_heat_coefficient(1.0, 0.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0)
    1.0
    """
    return L - rho * rho * T / (n * n * m1 * m2) * dpp * dp / diff
