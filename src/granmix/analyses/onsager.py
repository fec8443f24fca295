r"""Onsager reciprocal relations for the granular mixture (GMD06 Sec. IV).

For elastic collisions time-reversal invariance gives :math:`L_{1q} = L_{q1}` and
:math:`C_p = C_p' = 0` (GMD06 Eq. (4.4)).  In the first Sonine approximation
(:math:`d_i'' = \ell_i = \lambda_i = 0`) these become the conditions :math:`P = Q = R = 0`
of Eqs. (4.13)–(4.15), which fail for inelastic collisions.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np

from .._jit import jitable
from ..inputs import reference_frequency, sigma12, thermal_speed

__all__ = [
    "onsager_p",
    "onsager_q",
    "onsager_r",
    "onsager_r_printed",
    "Coefficients",
    "pressure_coefficient_cp",
    "pressure_coefficient_cp_prime",
    "onsager_dufour_violation",
    "onsager_dufour_violation_reduced",
    "pressure_violation_reduced",
    "phenomenological_coefficients",
]


@jitable
def onsager_p(m, h, t, d):
    r"""Violation :math:`P` of :math:`L_{1q} = L_{q1}` (GMD06 Eq. (4.13)).

    .. math::

        P = \big[\gamma_1 - 1 + \mu(1-\gamma_2)\big]\frac{D^*}{\mu}
        + \frac{1}{d+2}\frac{(1+\delta)(1+\mu\delta)}{\mu\delta}\frac{\zeta^*}{\nu^*}D_p^*,
        \qquad \delta = x_1/x_2

    (the :math:`1/5` of the paper is :math:`1/(d+2)`).

    Parameters
    ----------
    m : Mixture
        The mixture; uses ``mass_ratio, x1``.
    h : HCSState
        The HCS; uses ``gamma1, gamma2, zeta``.
    t : Transport
        Reduced coefficients; uses ``nu_star, D_star, Dp_star``.
    d : int or float
        Spatial dimension.

    Returns
    -------
    ndarray
        Dimensionless; zero for elastic collisions.

    References
    ----------
    GMD06 Eq. (4.13).

    Examples
    --------
    >>> from granmix.theory.parameters import mixture
    >>> from granmix.theory.records import HCSState, Transport
    >>> h = HCSState(1.0, 1.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0)
    >>> onsager_p(mixture(4.0, 1.0, 0.2, 1.0, 1.0, 1.0, 3), h, Transport(1.5, 0.66, -0.2, 0, 0, 0, 0, 0), 3)
    0.0
    """
    x1 = m.x1
    delta = x1 / (1.0 - x1)
    mu = m.mass_ratio
    return (h.gamma1 - 1.0 + mu * (1.0 - h.gamma2)) * t.D_star / mu + (1.0 + delta) * (1.0 + mu * delta) / (
        (d + 2.0) * mu * delta
    ) * h.zeta / t.nu_star * t.Dp_star


@jitable
def onsager_q(m, t):
    r"""Violation :math:`Q` of :math:`C_p = 0` (GMD06 Eq. (4.14)).

    .. math::

        Q = D_p^* - x_1\frac{1-\mu}{1+\mu\delta}D^*, \qquad \delta = x_1/x_2

    Parameters
    ----------
    m : Mixture
        The mixture; uses ``mass_ratio, x1``.
    t : Transport
        Reduced coefficients; uses ``D_star, Dp_star``.

    Returns
    -------
    ndarray
        Dimensionless; zero for elastic collisions.

    References
    ----------
    GMD06 Eq. (4.14).

    Examples
    --------
    >>> from granmix.theory.parameters import mixture
    >>> from granmix.theory.records import Transport
    >>> onsager_q(mixture(1.0, 1.0, 0.5, 1.0, 1.0, 1.0, 3), Transport(1.0, 0.75, 0.0, 0, 0, 0, 0, 0))
    0.0
    """
    x1 = m.x1
    delta = x1 / (1.0 - x1)
    return t.Dp_star - x1 * (1.0 - m.mass_ratio) / (1.0 + m.mass_ratio * delta) * t.D_star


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
def onsager_dufour_violation_reduced(m, t, d):
    r"""Violation :math:`P_{\rm full}` of :math:`L_{1q} = L_{q1}` with the full :math:`D''`, in reduced form.

    GMD06 (4.10) measured as in :func:`onsager_dufour_violation`,
    :math:`P_{\rm full} = \frac{2}{d+2}\frac{m_2\nu_0}{n}[D'' - D''_{\rm Onsager}]`, written
    with the reduced coefficients only (so that it does not depend on the unit system):

    .. math::

        P_{\rm full} = \frac{2}{d+2}\Big[\mu_{21}D''_k - \frac{d+2}{2}\frac{1-\mu}{\mu}D^*
        - \frac{x_1\mu + x_2}{x_1x_2\mu}D'^*\Big].

    With the first-Sonine :math:`D''_k = \frac{d+2}{2}(\gamma_1/\mu_{12} - \gamma_2/\mu_{21})D^*`
    and :math:`D'^* = -\zeta^*D_p^*/(2\nu^*)` it is :math:`P` of Eq. (4.13).

    Parameters
    ----------
    m : Mixture
        The mixture; uses ``mass_ratio, x1, x2``.
    t : Transport
        Reduced coefficients; uses ``D_star, Dprime_star`` (GMD06 (2.8)) and ``Dpp_k``
        (bracket of (2.12), :math:`D'' = nD''_k/((m_1+m_2)\nu_0)`).
    d : int or float
        Spatial dimension.

    Returns
    -------
    ndarray
        Dimensionless.

    References
    ----------
    GMD06 Eqs. (4.10), (4.13).

    Examples
    --------
    >>> from granmix.theory.parameters import mixture
    >>> from granmix.theory.records import Transport
    >>> onsager_dufour_violation_reduced(mixture(1.0, 1.0, 0.5, 1.0, 1.0, 1.0, 3),
    ...                                  Transport(1.0, 0.75, 0.0, 0.0, 0.0, 0, 0, 0), 3)
    0.0
    """
    mu = m.mass_ratio
    x1 = m.x1
    x2 = m.x2
    return 2.0 / (d + 2.0) * (t.Dpp_k / (1.0 + mu) - 0.5 * (d + 2.0) * (1.0 - mu) / mu * t.D_star
                              - (x1 * mu + x2) / (x1 * x2 * mu) * t.Dprime_star)


@jitable
def pressure_violation_reduced(m, t, q, d):
    r"""Violation :math:`R_{\rm full}` of :math:`C_p' = 0` with the full heat flux, in reduced form.

    :math:`R_{\rm full} = \frac{2}{d+2}\frac{(m_1+m_2)\nu_0}{T}C_p'` with :math:`C_p'` of GMD06
    (4.9) (erratum E6), written with the reduced coefficients only:

    .. math::

        R_{\rm full} = \frac{2}{d+2}\Big[L_k - \frac{d+2}{2}\frac{1-\mu^2}{\mu}Q
        - \frac{x_1x_2(1-\mu)}{x_1\mu + x_2}D''_k\Big],\qquad Q = \nu_0C_p .

    With the first-Sonine :math:`L_k, D''_k` it is :math:`R` (:func:`onsager_r`).

    Parameters
    ----------
    m : Mixture
        The mixture; uses ``mass_ratio, x1, x2``.
    t : Transport
        Reduced coefficients; uses ``L_k, Dpp_k`` (brackets of (2.13), (2.12)).
    q : array_like
        :math:`Q` (:func:`onsager_q`), dimensionless.
    d : int or float
        Spatial dimension.

    Returns
    -------
    ndarray
        Dimensionless.

    References
    ----------
    GMD06 Eqs. (4.9), (4.12).

    Examples
    --------
    >>> from granmix.theory.parameters import mixture
    >>> from granmix.theory.records import Transport
    >>> pressure_violation_reduced(mixture(1.0, 1.0, 0.5, 1.0, 1.0, 1.0, 3),
    ...                            Transport(1.0, 0.75, 0.0, 0.0, 0.0, 0.5, 0, 0), 0.0, 3)
    0.2
    """
    mu = m.mass_ratio
    x1 = m.x1
    x2 = m.x2
    return 2.0 / (d + 2.0) * (t.L_k - 0.5 * (d + 2.0) * (1.0 - mu * mu) / mu * q
                              - x1 * x2 * (1.0 - mu) / (x1 * mu + x2) * t.Dpp_k)


class Coefficients(NamedTuple):
    r"""The dimensional coefficients that enter the Onsager relations (GMD06 (2.1)–(2.2)), in the
    units of :math:`m_2, \sigma_2, n, T`: ``D, Dp, Dprime, Dpp, L``."""

    D: float
    Dp: float
    Dprime: float
    Dpp: float
    L: float


@jitable
def _densities(m, u):
    # rho1, rho2, rho, p, m1 in the units of m2, n, T
    m1 = m.mass_ratio * u.m2
    rho1 = u.n * m.x1 * m1
    rho2 = u.n * m.x2 * u.m2
    return rho1, rho2, rho1 + rho2, u.n * u.T, m1


@jitable
def pressure_coefficient_cp(c, m, u):
    r"""Onsager coefficient :math:`C_p` of :math:`\nabla p` in :math:`\mathbf{j}_1` (GMD06 (4.8)).

    .. math::

        C_p = \frac{\rho}{p}D_p - \frac{\rho_1\rho_2}{p\rho^2}(m_2-m_1)D

    Parameters
    ----------
    c : Coefficients
        Dimensional coefficients; uses ``D, Dp``.
    m : Mixture
        The mixture; uses ``mass_ratio, x1, x2``.
    u : Units
        Units (:class:`granmix.inputs.Units`); uses ``m2, n, T``.

    Returns
    -------
    ndarray
        :math:`C_p` (zero for elastic collisions; :math:`\nu_0C_p = Q`).

    References
    ----------
    GMD06 Eq. (4.8).

    Examples
    --------
    >>> from granmix.inputs import Units
    >>> from granmix.theory.parameters import mixture
    >>> pressure_coefficient_cp(Coefficients(1.0, 0.0, 0.0, 0.0, 0.0), mixture(1.0, 1.0, 0.5, 1.0, 1.0, 1.0, 3),
    ...                         Units(1.0, 1.0, 1.0, 1.0))
    0.0
    """
    rho1, rho2, rho, p, m1 = _densities(m, u)
    return rho / p * c.Dp - rho1 * rho2 / (p * rho * rho) * (u.m2 - m1) * c.D


@jitable
def pressure_coefficient_cp_prime(c, cp, m, u, d):
    r"""Onsager coefficient :math:`C_p'` of :math:`\nabla p` in :math:`\mathbf{J}_q` (GMD06 (4.9)).

    .. math::

        C_p' = L - \frac{d+2}{2}\,T\,\frac{m_2-m_1}{m_1m_2}\,C_p
               - \frac{n_1n_2}{np\rho}T^2(m_2-m_1)D''

    GMD06 prints :math:`\frac52\frac{T}{p}` for the factor of :math:`C_p`; the :math:`1/p`
    is dimensionally inconsistent (:math:`C_p` already carries it) and the expression follows
    from (2.1), (2.2), (2.15), (4.2)–(4.5) with :math:`T` alone (erratum E6).

    Parameters
    ----------
    c : Coefficients
        Dimensional coefficients; uses ``L, Dpp``.
    cp : array_like
        :math:`C_p` (:func:`pressure_coefficient_cp`).
    m : Mixture
        The mixture; uses ``mass_ratio, x1, x2``.
    u : Units
        Units; uses ``m2, n, T``.
    d : int or float
        Spatial dimension.

    Returns
    -------
    ndarray
        :math:`C_p'`.

    References
    ----------
    GMD06 Eq. (4.9) (erratum E6).

    Examples
    --------
    >>> from granmix.inputs import Units
    >>> from granmix.theory.parameters import mixture
    >>> pressure_coefficient_cp_prime(Coefficients(1.0, 0.0, 0.0, 0.0, 0.5), 0.0,
    ...                               mixture(1.0, 1.0, 0.5, 1.0, 1.0, 1.0, 3), Units(1.0, 1.0, 1.0, 1.0), 3)
    0.5
    """
    rho1, rho2, rho, p, m1 = _densities(m, u)
    T = u.T
    n1 = u.n * m.x1
    n2 = u.n * m.x2
    return (c.L - 0.5 * (d + 2.0) * T * (u.m2 - m1) / (m1 * u.m2) * cp
            - n1 * n2 / (u.n * p * rho) * T * T * (u.m2 - m1) * c.Dpp)


@jitable
def onsager_dufour_violation(c, m, u, d):
    r"""Violation of :math:`L_{1q} = L_{q1}` for arbitrary :math:`D''` (GMD06 (4.10)).

    .. math::

        P_{\rm full} = \frac{2}{d+2}\frac{m_2\nu_0}{n}\Big[D'' - \frac{d+2}{2}\frac{n}{T\rho}
        (m_2-m_1)D - \frac{n\rho^2}{T\rho_1\rho_2}D'\Big]

    With the first-Sonine :math:`D''` (:math:`d_i'' = 0`) this is :math:`P` of Eq. (4.13);
    with the second-Sonine :math:`D''` it measures the violation of the full condition.
    :func:`onsager_dufour_violation_reduced` is the same measure from reduced coefficients.

    Parameters
    ----------
    c : Coefficients
        Dimensional coefficients; uses ``D, Dprime, Dpp``.
    m : Mixture
        The mixture; uses ``mass_ratio, size_ratio, x1, x2``.
    u : Units
        Units; uses ``m2, sigma2, n, T`` (for :math:`\nu_0`).
    d : int or float
        Spatial dimension.

    Returns
    -------
    ndarray
        Dimensionless.

    References
    ----------
    GMD06 Eq. (4.10).

    Examples
    --------
    >>> from granmix.inputs import Units
    >>> from granmix.theory.parameters import mixture
    >>> float(onsager_dufour_violation(Coefficients(1.0, 0.0, 0.0, 0.0, 0.0),
    ...                                mixture(1.0, 1.0, 0.5, 1.0, 1.0, 1.0, 3), Units(1.0, 1.0, 1.0, 1.0), 3))
    0.0
    """
    rho1, rho2, rho, p, m1 = _densities(m, u)
    n = u.n
    T = u.T
    nu0 = reference_frequency(n, sigma12(m.size_ratio, u.sigma2), thermal_speed(m.mass_ratio, u.m2, T), d)
    ons = 0.5 * (d + 2.0) * n / (T * rho) * (u.m2 - m1) * c.D + n * rho * rho / (T * rho1 * rho2) * c.Dprime
    return 2.0 / (d + 2.0) * u.m2 * nu0 / n * (c.Dpp - ons)


def phenomenological_coefficients(result, swapped):
    r"""Onsager phenomenological coefficients of GMD06 Eqs. (4.6)–(4.9), each from its own formula.

    The coefficients of species 1 (:math:`L_{11}, L_{1q}, C_p`) come from the flux
    :math:`\mathbf{j}_1` of the mixture as given; those "seen from species 2"
    (:math:`L_{21}, L_{22}, L_{q2}`) from ``swapped``, the same theory evaluated with the two
    labels exchanged (so :math:`L_{12} = L_{21}` tests the symmetry of the computed :math:`D`
    rather than assuming it; :func:`granmix.api.onsager_coefficients` evaluates it for you):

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
    swapped : xarray.Dataset
        Output of :func:`granmix.evaluate` for the relabelled state
        (:func:`granmix.inputs.relabelled`), same approximation.

    Returns
    -------
    xarray.Dataset
        ``L11, L12, L21, L22, L1q, Lq1, Lq2, Lqq, C_p, C_p_prime``.

    References
    ----------
    GMD06 Eqs. (4.6)–(4.9).

    Examples
    --------
    >>> import granmix
    >>> from granmix.inputs import relabelled
    >>> r = granmix.evaluate(4, 1, 0.2, alpha=0.8)
    >>> s = granmix.evaluate(**relabelled({k: float(r["input_" + k]) for k in granmix.INPUT_NAMES}))
    >>> c = phenomenological_coefficients(r, s)
    >>> bool(abs(float(c["L12"] - c["L21"])) < 1e-12 * abs(float(c["L11"])))
    True
    """
    import xarray as xr

    from ..inputs import INPUT_NAMES, Units
    from ..models import Approximation
    from ..theory.parameters import mixture

    d = Approximation.from_attrs(result.attrs).dimension
    inp = {k: np.asarray(result["input_" + k]) for k in INPUT_NAMES}
    m = mixture(inp["mass_ratio"], inp["size_ratio"], inp["x1"], inp["alpha11"], inp["alpha22"], inp["alpha12"], d)
    u = Units(inp["m2"], inp["sigma2"], inp["n"], inp["T"])
    rho1, rho2, rho, p, m1 = _densities(m, u)
    m2, n, T = u.m2, u.n, u.T
    c = Coefficients(*(np.asarray(result[k]) for k in ("D", "Dp", "Dprime", "Dpp", "L")))
    cs = Coefficients(*(np.asarray(swapped[k]) for k in ("D", "Dp", "Dprime", "Dpp", "L")))
    f = 0.5 * (d + 2.0)
    L11 = m1 * m2 * rho1 * rho2 / rho**2 * c.D
    L22 = m1 * m2 * rho1 * rho2 / rho**2 * cs.D  # species 2's "L11"
    L21 = -L22
    L12 = -L11
    L1q = rho * T * c.Dprime
    Lq1 = T**2 * rho1 * rho2 / (n * rho) * c.Dpp - f * T * rho1 * rho2 / rho**2 * (m2 - m1) * c.D
    # species-2 view: m1 <-> m2 and D'' of the swapped mixture
    Lq2 = T**2 * rho1 * rho2 / (n * rho) * cs.Dpp - f * T * rho1 * rho2 / rho**2 * (m1 - m2) * cs.D
    Lqq = np.asarray(result["lambda"]) - f * rho * (m2 - m1) / (m1 * m2) * c.Dprime
    cp = pressure_coefficient_cp(c, m, u)
    cpp = pressure_coefficient_cp_prime(c, cp, m, u, d)
    dims = result["D"].dims
    return xr.Dataset({k: (dims, v) for k, v in dict(L11=L11, L12=L12, L21=L21, L22=L22, L1q=L1q, Lq1=Lq1,
                                                      Lq2=Lq2, Lqq=Lqq, C_p=cp, C_p_prime=cpp).items()},
                      attrs={"reference": "GMD06 (4.6)-(4.9); C_p' with erratum E6"})
