r"""Onsager reciprocal relations for the granular mixture (GMD06 Sec. IV).

For elastic collisions time-reversal invariance gives :math:`L_{1q} = L_{q1}` and
:math:`C_p = C_p' = 0` (GMD06 Eq. (4.4)).  In the first Sonine approximation
(:math:`d_i'' = \ell_i = \lambda_i = 0`) these become the conditions :math:`P = Q = R = 0`
of Eqs. (4.13)–(4.15), which fail for inelastic collisions.
"""

from __future__ import annotations

import numpy as np

from .._jit import jitable

__all__ = [
    "onsager_p",
    "onsager_q",
    "onsager_r",
    "onsager_r_printed",
    "pressure_coefficient_cp",
    "pressure_coefficient_cp_prime",
    "onsager_dufour_violation",
    "phenomenological_coefficients",
]


@jitable
def onsager_p(x1, mass_ratio, gamma1, gamma2, zeta, nu, d_star, dp_star, d):
    r"""Violation :math:`P` of :math:`L_{1q} = L_{q1}` (GMD06 Eq. (4.13)).

    .. math::

        P = \big[\gamma_1 - 1 + \mu(1-\gamma_2)\big]\frac{D^*}{\mu}
        + \frac{1}{d+2}\frac{(1+\delta)(1+\mu\delta)}{\mu\delta}\frac{\zeta^*}{\nu^*}D_p^*,
        \qquad \delta = x_1/x_2

    (the :math:`1/5` of the paper is :math:`1/(d+2)`).

    Parameters
    ----------
    x1, mass_ratio, gamma1, gamma2, zeta, nu, d_star, dp_star : array_like
        Dimensionless state quantities and reduced coefficients.
    d : int or float
        Spatial dimension.

    Returns
    -------
    ndarray
        Dimensionless; zero for elastic collisions.

    Examples
    --------
    >>> onsager_p(0.2, 4.0, 1.0, 1.0, 0.0, 1.5, 0.66, -0.2, 3)
    0.0
    """
    delta = x1 / (1.0 - x1)
    mu = mass_ratio
    return (gamma1 - 1.0 + mu * (1.0 - gamma2)) * d_star / mu + (1.0 + delta) * (1.0 + mu * delta) / (
        (d + 2.0) * mu * delta
    ) * zeta / nu * dp_star


@jitable
def onsager_q(x1, mass_ratio, d_star, dp_star):
    r"""Violation :math:`Q` of :math:`C_p = 0` (GMD06 Eq. (4.14)).

    .. math::

        Q = D_p^* - x_1\frac{1-\mu}{1+\mu\delta}D^*

    Parameters
    ----------
    x1, mass_ratio, d_star, dp_star : array_like
        Dimensionless.

    Returns
    -------
    ndarray
        Dimensionless; zero for elastic collisions.

    Examples
    --------
    >>> onsager_q(0.5, 1.0, 0.75, 0.0)
    0.0
    """
    delta = x1 / (1.0 - x1)
    return dp_star - x1 * (1.0 - mass_ratio) / (1.0 + mass_ratio * delta) * d_star


@jitable
def onsager_r(mass_ratio, gamma1, gamma2, q):
    r"""Violation :math:`R` of :math:`C_p' = 0` in the first Sonine approximation.

    .. math::

        R = \frac{1+\mu}{\mu}\big[\gamma_1 - 1 + \mu(1-\gamma_2)\big]\,Q
          = \frac{2}{d+2}\frac{(m_1+m_2)\nu_0}{T}\,C_p'

    In the first Sonine approximation the heat flow is :math:`\mathbf{J}_q =
    \tfrac{d+2}{2}T[(\gamma_1-1)/m_1 - (\gamma_2-1)/m_2]\,\mathbf{j}_1`, so that
    :math:`C_p'` is that factor times :math:`C_p = Q/\nu_0`.  GMD06 Eq. (4.15) prints
    :math:`(\gamma_1 - \mu\gamma_2)` instead of :math:`\gamma_1 - 1 + \mu(1-\gamma_2)`: it
    omits the :math:`-\tfrac{d+2}{2}T\sum_i\mathbf{j}_i/m_i` part of :math:`\mathbf{J}_q`
    (erratum E7; the printed form is :func:`onsager_r_printed`).

    Parameters
    ----------
    mass_ratio, gamma1, gamma2, q : array_like
        Dimensionless (``q`` from :func:`onsager_q`).

    Returns
    -------
    ndarray
        Dimensionless.

    Examples
    --------
    >>> onsager_r(1.0, 1.0, 1.0, 0.3)
    0.0
    """
    return (1.0 + mass_ratio) / mass_ratio * (gamma1 - 1.0 + mass_ratio * (1.0 - gamma2)) * q


@jitable
def onsager_r_printed(mass_ratio, gamma1, gamma2, q):
    r"""GMD06 Eq. (4.15) as printed, :math:`R_{\rm GMD06} = \frac{1+\mu}{\mu}(\gamma_1-\mu\gamma_2)Q`.

    Kept to compare with the paper's Fig. 9; see :func:`onsager_r` for the corrected measure.

    Parameters
    ----------
    mass_ratio, gamma1, gamma2, q : array_like
        Dimensionless.

    Returns
    -------
    ndarray
        Dimensionless.

    Examples
    --------
    >>> onsager_r_printed(2.0, 1.0, 1.0, 1.0)
    -1.5
    """
    return (1.0 + mass_ratio) / mass_ratio * (gamma1 - mass_ratio * gamma2) * q


@jitable
def pressure_coefficient_cp(dp, diff, rho, p, m1, m2, x1, n):
    r"""Onsager coefficient :math:`C_p` of :math:`\nabla p` in :math:`\mathbf{j}_1` (GMD06 (4.8)).

    .. math::

        C_p = \frac{\rho}{p}D_p - \frac{\rho_1\rho_2}{p\rho^2}(m_2-m_1)D

    Parameters
    ----------
    dp, diff : array_like
        Dimensional :math:`D_p`, :math:`D`.
    rho, p, m1, m2, x1, n : array_like
        Mass density, pressure, masses, mole fraction, number density.

    Returns
    -------
    ndarray
        :math:`C_p` (zero for elastic collisions; :math:`\nu_0C_p = Q`).

    Examples
    --------
    >>> pressure_coefficient_cp(0.0, 1.0, 1.0, 1.0, 1.0, 1.0, 0.5, 1.0)
    0.0
    """
    rho1 = n * x1 * m1
    rho2 = n * (1.0 - x1) * m2
    return rho / p * dp - rho1 * rho2 / (p * rho * rho) * (m2 - m1) * diff


@jitable
def pressure_coefficient_cp_prime(L, dpp, cp, T, p, rho, m1, m2, x1, n, d):
    r"""Onsager coefficient :math:`C_p'` of :math:`\nabla p` in :math:`\mathbf{J}_q` (GMD06 (4.9)).

    .. math::

        C_p' = L - \frac{d+2}{2}\,T\,\frac{m_2-m_1}{m_1m_2}\,C_p
               - \frac{n_1n_2}{np\rho}T^2(m_2-m_1)D''

    GMD06 prints :math:`\frac52\frac{T}{p}` for the factor of :math:`C_p`; the :math:`1/p`
    is dimensionally inconsistent (:math:`C_p` already carries it) and the expression follows
    from (2.1), (2.2), (2.15), (4.2)–(4.5) with :math:`T` alone (erratum E6).

    Parameters
    ----------
    L, dpp, cp : array_like
        Dimensional :math:`L`, :math:`D''` and :math:`C_p` (:func:`pressure_coefficient_cp`).
    T, p, rho, m1, m2, x1, n : array_like
        Temperature, pressure, mass density, masses, mole fraction, number density.
    d : int or float
        Spatial dimension.

    Returns
    -------
    ndarray
        :math:`C_p'`.

    Examples
    --------
    >>> pressure_coefficient_cp_prime(0.5, 0.0, 0.0, 1.0, 1.0, 1.0, 1.0, 1.0, 0.5, 1.0, 3)
    0.5
    """
    n1 = n * x1
    n2 = n * (1.0 - x1)
    return L - 0.5 * (d + 2.0) * T * (m2 - m1) / (m1 * m2) * cp - n1 * n2 / (n * p * rho) * T * T * (m2 - m1) * dpp


@jitable
def onsager_dufour_violation(dpp, diff, dprime, rho, n, T, m1, m2, x1, nu0, d):
    r"""Violation of :math:`L_{1q} = L_{q1}` for arbitrary :math:`D''` (GMD06 (4.10)).

    .. math::

        P_{\rm full} = \frac{2}{d+2}\frac{m_2\nu_0}{n}\Big[D'' - \frac{d+2}{2}\frac{n}{T\rho}
        (m_2-m_1)D - \frac{n\rho^2}{T\rho_1\rho_2}D'\Big]

    With the first-Sonine :math:`D''` (:math:`d_i'' = 0`) this is :math:`P` of Eq. (4.13);
    with the second-Sonine :math:`D''` it measures the violation of the full condition.

    Parameters
    ----------
    dpp, diff, dprime : array_like
        Dimensional :math:`D''`, :math:`D`, :math:`D'`.
    rho, n, T, m1, m2, x1, nu0 : array_like
        State quantities and the reference frequency :math:`\nu_0`.
    d : int or float
        Spatial dimension.

    Returns
    -------
    ndarray
        Dimensionless.

    Examples
    --------
    >>> onsager_dufour_violation(0.0, 1.0, 0.0, 1.0, 1.0, 1.0, 1.0, 1.0, 0.5, 1.0, 3)
    0.0
    """
    rho1 = n * x1 * m1
    rho2 = n * (1.0 - x1) * m2
    ons = 0.5 * (d + 2.0) * n / (T * rho) * (m2 - m1) * diff + n * rho * rho / (T * rho1 * rho2) * dprime
    return 2.0 / (d + 2.0) * m2 * nu0 / n * (dpp - ons)


def phenomenological_coefficients(result):
    r"""Onsager phenomenological coefficients of GMD06 Eqs. (4.6)–(4.9), each from its own formula.

    The coefficients of species 1 (:math:`L_{11}, L_{1q}, C_p`) come from the flux
    :math:`\mathbf{j}_1` of the mixture as given; those "seen from species 2"
    (:math:`L_{21}, L_{22}, L_{q2}`) are computed from the same theory evaluated with the two
    labels exchanged (so :math:`L_{12} = L_{21}` tests the symmetry of the computed :math:`D`
    rather than assuming it):

    .. math::

        L_{11} = \frac{m_1m_2\rho_1\rho_2}{\rho^2}D,\quad L_{12} = -L_{11},\quad
        L_{21} = -\frac{m_1m_2\rho_1\rho_2}{\rho^2}D^{(2\leftrightarrow1)},\quad
        L_{1q} = \rho TD',

    .. math::

        L_{q1} = \frac{T^2\rho_1\rho_2}{n\rho}D'' - \frac{d+2}{2}\frac{T\rho_1\rho_2}{\rho^2}(m_2-m_1)D,
        \quad L_{q2} = L_{q1}^{(2\leftrightarrow1)},\quad
        L_{qq} = \lambda - \frac{d+2}{2}\rho\frac{m_2-m_1}{m_1m_2}D',

    and :math:`C_p`, :math:`C_p'` from :func:`pressure_coefficient_cp`,
    :func:`pressure_coefficient_cp_prime`.

    Parameters
    ----------
    result : xarray.Dataset
        Output of :func:`granmix.evaluate`.

    Returns
    -------
    xarray.Dataset
        ``L11, L12, L21, L22, L1q, Lq1, Lq2, Lqq, C_p, C_p_prime``.

    Examples
    --------
    >>> import granmix
    >>> c = phenomenological_coefficients(granmix.evaluate(4, 1, 0.2, alpha=0.8))
    >>> bool(abs(float(c["L12"] - c["L21"])) < 1e-12 * abs(float(c["L11"])))
    True
    """
    import xarray as xr

    from ..api import evaluate

    d = int(result.attrs.get("dimension", 3))
    inp = {k: np.asarray(result["input_" + k]) for k in
           ("mass_ratio", "size_ratio", "x1", "alpha11", "alpha22", "alpha12", "m2", "sigma2", "n", "T")}
    opts = dict(dimension=d, cumulants=bool(result.attrs.get("cumulants", 1)),
                equipartition=bool(result.attrs.get("equipartition", 0)))
    swapped = evaluate(1.0 / inp["mass_ratio"], 1.0 / inp["size_ratio"], 1.0 - inp["x1"], inp["alpha22"],
                       inp["alpha11"], inp["alpha12"], m2=inp["mass_ratio"] * inp["m2"],
                       sigma2=inp["size_ratio"] * inp["sigma2"], n=inp["n"], T=inp["T"], **opts)
    m2, n, T, x1 = inp["m2"], inp["n"], inp["T"], inp["x1"]
    m1 = inp["mass_ratio"] * m2
    rho1, rho2 = n * x1 * m1, n * (1 - x1) * m2
    rho = rho1 + rho2
    p = n * T
    g = {k: np.asarray(result[k]) for k in ("D", "Dp", "Dprime", "Dpp", "L", "lambda")}
    gs = {k: np.asarray(swapped[k]) for k in ("D", "Dp", "Dprime", "Dpp", "L", "lambda")}
    f = 0.5 * (d + 2.0)
    L11 = m1 * m2 * rho1 * rho2 / rho**2 * g["D"]
    L22 = m1 * m2 * rho1 * rho2 / rho**2 * gs["D"]  # species 2's "L11"
    L21 = -L22
    L12 = -L11
    L1q = rho * T * g["Dprime"]
    Lq1 = T**2 * rho1 * rho2 / (n * rho) * g["Dpp"] - f * T * rho1 * rho2 / rho**2 * (m2 - m1) * g["D"]
    # species-2 view: m1 <-> m2 and D'' of the swapped mixture
    Lq2 = T**2 * rho1 * rho2 / (n * rho) * gs["Dpp"] - f * T * rho1 * rho2 / rho**2 * (m1 - m2) * gs["D"]
    Lqq = g["lambda"] - f * rho * (m2 - m1) / (m1 * m2) * g["Dprime"]
    cp = pressure_coefficient_cp(g["Dp"], g["D"], rho, p, m1, m2, x1, n)
    cpp = pressure_coefficient_cp_prime(g["L"], g["Dpp"], cp, T, p, rho, m1, m2, x1, n, d)
    dims = result["D"].dims
    return xr.Dataset({k: (dims, v) for k, v in dict(L11=L11, L12=L12, L21=L21, L22=L22, L1q=L1q, Lq1=Lq1,
                                                      Lq2=Lq2, Lqq=Lqq, C_p=cp, C_p_prime=cpp).items()},
                      attrs={"reference": "GMD06 (4.6)-(4.9); C_p' with erratum E6"})
