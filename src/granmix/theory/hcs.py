r"""Homogeneous cooling state (HCS) of a dilute granular binary mixture.

In the HCS each species keeps its own temperature :math:`T_i = \gamma_i T`, but all
temperatures cool at the same rate.  The temperature ratio :math:`\gamma = T_1/T_2` is
fixed by the condition that the partial cooling rates be equal,
:math:`\zeta_1^* = \zeta_2^* = \zeta^*` (GMD06 Eq. (A2)).  The species distributions are
Maxwellians times a first Sonine correction whose coefficients are the fourth cumulants
:math:`c_i`; the seed paper's Appendix A sets :math:`c_i = 0`, the full theory
(``cumulants=True``) keeps them to first order.

Units and conventions
---------------------
* :math:`\gamma_i = T_i/T` with :math:`T = x_1T_1 + x_2T_2` (GMD06 Eq. (2.11a)).
* :math:`\theta_1 = 1/(\mu_{21}\gamma_1)`, :math:`\theta_2 = 1/(\mu_{12}\gamma_2)`
  (GMD06 below Eq. (A2)); :math:`\theta_i = m_i v_0^2/(2T_i)`.
* Frequencies are reduced by :math:`\nu_0 = \sqrt{\pi}\, n\sigma_{12}^{d-1} v_0`,
  :math:`v_0 = \sqrt{2T(m_1+m_2)/(m_1m_2)}` (GMD06 below Eq. (2.8) for ``d = 3``).
  GMD06's printed Eq. (A2) is normalized with :math:`n\sigma_{12}^2v_0` instead (a factor
  :math:`\sqrt{\pi}` too large); see ``docs/errata.md``, item E1.
* The cumulant :math:`c_i` is defined by
  :math:`\langle V^4\rangle_i = d(d+2)(T_i/m_i)^2(1 + c_i/2)`, i.e. :math:`c_i = 2a_{2,i}`.

Pair functions take the *ordered* pair :math:`(i, j)` as a
:class:`~granmix.theory.parameters.Pair` record and use :math:`t = \theta_i/\theta_j`,
:math:`u = 1 + t` and :math:`w = \mu_{ji}(1+\alpha_{ij})`; mixture functions take a
:class:`~granmix.theory.parameters.Mixture`.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np

from .._jit import jitable
from .parameters import dimension_prefactor, species_pair, swapped

__all__ = [
    "species_temperature_ratios",
    "theta_parameters",
    "cooling_rate_self",
    "cooling_rate_cross",
    "cooling_rates",
    "hcs_pair",
    "partial_cooling_rates",
    "temperature_ratio_condition",
    "maxwellian_condition_coefficients",
    "CumulantCoefficients",
    "cumulant_coefficients",
    "cumulants_from_coefficients",
    "cumulant_equation_coefficients",
    "cumulants_for_gamma",
    "HCSBalance",
    "hcs_balance",
    "quasielastic_temperature_ratio",
    "one_component_cumulant",
]


@jitable
def species_temperature_ratios(gamma, x1):
    r"""Species temperatures relative to the mixture temperature.

    .. math::

        \gamma_1 = \frac{T_1}{T} = \frac{\gamma}{1 + x_1(\gamma-1)}, \qquad
        \gamma_2 = \frac{T_2}{T} = \frac{1}{1 + x_1(\gamma-1)}

    GMD06 Eq. (2.11a).  Note :math:`x_1\gamma_1 + x_2\gamma_2 = 1`.

    Parameters
    ----------
    gamma : array_like
        Temperature ratio :math:`T_1/T_2`, dimensionless, > 0.
    x1 : array_like
        Mole fraction of species 1, dimensionless, in (0, 1).

    Returns
    -------
    gamma1, gamma2 : ndarray
        Dimensionless.

    Examples
    --------
    >>> species_temperature_ratios(2.0, 0.5)
    (1.3333333333333333, 0.6666666666666666)
    """
    gamma2 = 1.0 / (1.0 + x1 * (gamma - 1.0))
    return gamma * gamma2, gamma2


@jitable
def theta_parameters(gamma1, gamma2, mu12, mu21):
    r"""Inverse reduced species temperatures :math:`\theta_i = m_i v_0^2/(2T_i)`.

    .. math::

        \theta_1 = \frac{1}{\mu_{21}\gamma_1}, \qquad \theta_2 = \frac{1}{\mu_{12}\gamma_2}

    GMD06 below Eq. (A2).

    Parameters
    ----------
    gamma1, gamma2 : array_like
        :math:`T_i/T`, dimensionless.
    mu12, mu21 : array_like
        :math:`m_i/(m_1+m_2)`, dimensionless.

    Returns
    -------
    theta1, theta2 : ndarray
        Dimensionless.

    Examples
    --------
    >>> theta_parameters(1.0, 1.0, 0.5, 0.5)
    (2.0, 2.0)
    """
    return 1.0 / (mu21 * gamma1), 1.0 / (mu12 * gamma2)


@jitable
def cooling_rate_self(p, d):
    r"""Contribution of like collisions :math:`i`-:math:`i` to :math:`\zeta_i^*`.

    .. math::

        \zeta_{ii}^* = \frac{\sqrt{2}\,P_d}{d}\, x_i s_{ii}\, \theta_i^{-1/2}
        (1-\alpha_{ii}^2)\Big(1 + \frac{3}{32}c_i\Big),
        \qquad P_d = \frac{\pi^{(d-2)/2}}{\Gamma(d/2)}

    For ``d = 3`` and :math:`c_i = 0` this is the first term of GMD06 Eq. (A2) divided by
    :math:`\sqrt{\pi}` (erratum E1).  The :math:`c_i` term is derived in ``docs/theory.md``.

    Parameters
    ----------
    p : Pair
        The ordered pair :math:`(i, j)`; uses ``x_i`` (mole fraction), ``s_ii``
        (:math:`(\sigma_i/\sigma_{12})^{d-1}`), ``theta_i``, ``alpha_ii`` (in (0, 1]) and
        ``c_i`` (fourth cumulant), all dimensionless.
    d : int or float
        Spatial dimension.

    Returns
    -------
    ndarray
        :math:`\zeta_{ii}/\nu_0`, dimensionless.

    References
    ----------
    GMD06 Eq. (A2); ``docs/theory.md``, Sec. 2.

    Examples
    --------
    >>> from granmix.theory.parameters import mixture, species_pair
    >>> p = species_pair(mixture(1.0, 1.0, 1.0, 0.8, 0.8, 0.8, 3), 2.0, 2.0, 0.0, 0.0)
    >>> round(float(cooling_rate_self(p, 3)), 12)  # one-component gas
    0.24
    """
    pref = 1.4142135623730951 * dimension_prefactor(d) / d
    return pref * p.x_i * p.s_ii / np.sqrt(p.theta_i) * (1.0 - p.alpha_ii * p.alpha_ii) * (1.0 + 3.0 * p.c_i / 32.0)


@jitable
def cooling_rate_cross(p, d):
    r"""Contribution of unlike collisions :math:`i`-:math:`j` to :math:`\zeta_i^*`.

    .. math::

        \zeta_{ij}^* = \frac{4P_d}{d}\, x_j \mu_{ji}(1+\alpha_{ij})\,\theta_i^{-1/2}
        \Big\{ u^{1/2}\Big(1 - \frac{w u}{2}\Big)
        + \frac{u^{-3/2}}{32}\big[(8t + 6 - 3wu)\,c_i - t^2(2 + 3wu)\,c_j\big]\Big\}

    with :math:`t = \theta_i/\theta_j`, :math:`u = 1 + t`, :math:`w = \mu_{ji}(1+\alpha_{ij})`.
    For ``d = 3``, :math:`c = 0` it is the second term of GMD06 Eq. (A2) divided by
    :math:`\sqrt{\pi}` (erratum E1), since
    :math:`\theta_i^{-1/2}u^{1/2} = [(\theta_i+\theta_j)/(\theta_i\theta_j)]^{1/2}`.
    The collision transfers energy *to* the colder species, so the term is negative when
    :math:`T_j` is large enough (:math:`wu > 2`).

    Parameters
    ----------
    p : Pair
        The ordered pair :math:`(i, j)`; uses ``x_j``, ``mu_ji``, ``alpha_ij``, ``theta_i``,
        ``theta_j``, ``c_i``, ``c_j``, all dimensionless.
    d : int or float
        Spatial dimension.

    Returns
    -------
    ndarray
        :math:`\zeta_{ij}/\nu_0`, dimensionless.

    References
    ----------
    GMD06 Eq. (A2); ``docs/theory.md``, Sec. 2.

    Examples
    --------
    >>> from granmix.theory.parameters import mixture, species_pair
    >>> p = species_pair(mixture(1.0, 1.0, 0.0, 0.8, 0.8, 0.8, 3), 2.0, 2.0, 0.0, 0.0)
    >>> round(float(cooling_rate_cross(p, 3)), 12)
    0.24
    """
    t = p.theta_i / p.theta_j
    u = 1.0 + t
    su = np.sqrt(u)
    w = p.mu_ji * (1.0 + p.alpha_ij)
    body = _cooling_cross_body(t, u, su, 1.0 / su, w, p.c_i, p.c_j)
    return 4.0 * dimension_prefactor(d) / d * p.x_j * w / np.sqrt(p.theta_i) * body


@jitable
def _cooling_cross_body(t, u, su, isu, w, ci, cj):
    # the braces of cooling_rate_cross: sqrt(u)(1 - wu/2) + u^-3/2 [(8t + 6 - 3wu)c_i - t^2(2 + 3wu)c_j]/32,
    # given su = sqrt(u) and isu = 1/sqrt(u)
    wu = w * u
    return su * (1.0 - 0.5 * wu) + ((8.0 * t + 6.0 - 3.0 * wu) * ci
                                    - t * t * (2.0 + 3.0 * wu) * cj) * (isu * isu * isu) / 32.0


@jitable
def cooling_rates(p, d):
    r"""Partial cooling rates :math:`\zeta_1^*, \zeta_2^*` of the pair :math:`(1, 2)`.

    :math:`\zeta_i^* = \zeta_{ii}^* + \zeta_{ij}^*` (:func:`cooling_rate_self`,
    :func:`cooling_rate_cross`), for :math:`(i, j) = (1, 2)` and its :func:`swapped` pair.

    Parameters
    ----------
    p : Pair
        The pair :math:`(1, 2)` (:func:`hcs_pair` or
        :func:`~granmix.theory.parameters.species_pair`).
    d : int or float
        Spatial dimension.

    Returns
    -------
    zeta1, zeta2 : ndarray
        Dimensionless.

    References
    ----------
    GMD06 Eq. (A2) (erratum E1).

    Examples
    --------
    >>> from granmix.theory.parameters import mixture, species_pair
    >>> p = species_pair(mixture(1.0, 1.0, 0.5, 0.8, 0.8, 0.8, 3), 2.0, 2.0, 0.0, 0.0)
    >>> [round(float(z), 12) for z in cooling_rates(p, 3)]
    [0.24, 0.24]
    """
    q = swapped(p)
    return cooling_rate_self(p, d) + cooling_rate_cross(p, d), cooling_rate_self(q, d) + cooling_rate_cross(q, d)


@jitable
def hcs_pair(m, gamma, c1, c2):
    r"""The pair :math:`(1, 2)` of the mixture ``m`` at the temperature ratio :math:`\gamma`.

    :math:`\gamma_i` from :func:`species_temperature_ratios`, :math:`\theta_i` from
    :func:`theta_parameters`.

    Parameters
    ----------
    m : Mixture
        The mixture (:func:`~granmix.theory.parameters.mixture`).
    gamma : array_like
        :math:`T_1/T_2`, dimensionless, > 0 (real or complex).
    c1, c2 : array_like
        Fourth cumulants, dimensionless.

    Returns
    -------
    Pair

    Examples
    --------
    >>> from granmix.theory.parameters import mixture
    >>> hcs_pair(mixture(1.0, 1.0, 0.5, 0.8, 0.8, 0.8, 3), 1.0, 0.0, 0.0).theta_i
    2.0
    """
    g1, g2 = species_temperature_ratios(gamma, m.x1)
    t1, t2 = theta_parameters(g1, g2, m.mu12, m.mu21)
    return species_pair(m, t1, t2, c1, c2)


@jitable
def partial_cooling_rates(m, gamma, c1, c2, d):
    r"""Reduced partial cooling rates :math:`\zeta_1^*, \zeta_2^*` at a given :math:`\gamma`.

    .. math::

        \zeta_i^* = \frac{\zeta_i}{\nu_0} = \zeta_{ii}^* + \zeta_{ij}^*,\qquad
        \zeta_i = -\frac{m_i}{d\, n_i T_i}\sum_j \int d\mathbf{v}\, V^2 J_{ij}[f_i, f_j]

    See :func:`cooling_rate_self` and :func:`cooling_rate_cross`; GMD06 Eq. (A2)
    (corrected, erratum E1).  In the HCS :math:`\gamma` is the root of
    :math:`\zeta_1^* = \zeta_2^*`.

    Parameters
    ----------
    m : Mixture
        The mixture (:func:`~granmix.theory.parameters.mixture`).
    gamma : array_like
        Trial temperature ratio :math:`T_1/T_2`, dimensionless, > 0.
    c1, c2 : array_like
        Fourth cumulants, dimensionless (0 for the Maxwellian approximation).
    d : int or float
        Spatial dimension.

    Returns
    -------
    zeta1, zeta2 : ndarray
        Dimensionless.

    References
    ----------
    GMD06 Eq. (A2).

    Examples
    --------
    Mechanically equivalent species at :math:`\gamma = 1` cool at the one-component rate
    :math:`\zeta^* = \tfrac23(1-\alpha^2)`:

    >>> from granmix.theory.parameters import mixture
    >>> [round(float(z), 12) for z in partial_cooling_rates(mixture(1.0, 1.0, 0.3, 0.8, 0.8, 0.8, 3),
    ...                                                      1.0, 0.0, 0.0, 3)]
    [0.24, 0.24]
    """
    return cooling_rates(hcs_pair(m, gamma, c1, c2), d)


@jitable
def temperature_ratio_condition(m, gamma):
    r"""The HCS condition :math:`\zeta_1^* = \zeta_2^*` for Maxwellian states, reduced.

    With :math:`c_i = 0`, :math:`\zeta_1^* - \zeta_2^* = (P_d/d)\sqrt{\gamma_2}\,G(\gamma)`,

    .. math::

        G(\gamma) = \sqrt2\big[x_1s_{11}\sqrt{\mu_{21}\gamma}(1-\alpha_{11}^2)
        - x_2s_{22}\sqrt{\mu_{12}}(1-\alpha_{22}^2)\big]
        + 4(1+\alpha_{12})\sqrt{\mu_{21}\gamma+\mu_{12}}\Big[x_2\mu_{21}\Big(1-\frac{w_{12}}{2}
        \big(1+\frac{\mu}{\gamma}\big)\Big) - x_1\mu_{12}\Big(1-\frac{w_{21}}{2}
        \big(1+\frac{\gamma}{\mu}\big)\Big)\Big],

    :math:`w_{12} = \mu_{21}(1+\alpha_{12})`, :math:`w_{21} = \mu_{12}(1+\alpha_{12})`,
    :math:`\mu = \mu_{12}/\mu_{21}`; it follows from Eq. (A2) with
    :math:`\theta_1^{-1/2} = \sqrt{\mu_{21}\gamma\gamma_2}`,
    :math:`\theta_2^{-1/2} = \sqrt{\mu_{12}\gamma_2}`, :math:`\theta_1/\theta_2 = \mu/\gamma`.
    :math:`G` has the sign of :math:`\zeta_1^*-\zeta_2^*`, goes to :math:`-\infty` as
    :math:`\gamma\to0` and :math:`+\infty` as :math:`\gamma\to\infty`, and costs two square
    roots: the temperature-ratio solver brackets its root in :math:`\ln\gamma`.

    Parameters
    ----------
    m : Mixture
        The mixture (:func:`~granmix.theory.parameters.mixture`); uses ``x1, x2, s11, s22,
        mu12, mu21, alpha11, alpha22, alpha12``.
    gamma : array_like
        Trial :math:`T_1/T_2`, dimensionless, > 0.

    Returns
    -------
    ndarray
        Dimensionless.

    References
    ----------
    GMD06 Eq. (A2).

    Examples
    --------
    Equal species are in equipartition, :math:`G(1) = 0`:

    >>> from granmix.theory.parameters import mixture
    >>> abs(float(temperature_ratio_condition(mixture(1.0, 1.0, 0.3, 0.7, 0.7, 0.7, 3), 1.0))) < 1e-15
    True
    """
    s1, s2, a0, b0, c0 = maxwellian_condition_coefficients(m)
    return (1.4142135623730951 * (s1 * np.sqrt(m.mu21 * gamma) - s2)
            + 4.0 * (1.0 + m.alpha12) * np.sqrt(m.mu21 * gamma + m.mu12) * (a0 + b0 / gamma + c0 * gamma))


@jitable
def maxwellian_condition_coefficients(m):
    r"""The :math:`\gamma`-independent coefficients of :func:`temperature_ratio_condition`.

    .. math::

        G(\gamma) = \sqrt2\,\big(s_1\sqrt{\mu_{21}\gamma} - s_2\big)
        + 4(1+\alpha_{12})\sqrt{\mu_{21}\gamma+\mu_{12}}\,\Big(a_0 + \frac{b_0}{\gamma} + c_0\gamma\Big),

    :math:`s_1 = x_1s_{11}(1-\alpha_{11}^2)`, :math:`s_2 = x_2s_{22}\sqrt{\mu_{12}}(1-\alpha_{22}^2)`,
    :math:`a_0 = x_2\mu_{21}(1-w_{12}/2) - x_1\mu_{12}(1-w_{21}/2)`,
    :math:`b_0 = -x_2\mu_{21}w_{12}\mu/2 < 0`, :math:`c_0 = x_1\mu_{12}w_{21}/(2\mu) > 0`
    (the bracket of :func:`temperature_ratio_condition` expanded in powers of :math:`\gamma`).

    Parameters
    ----------
    m : Mixture
        The mixture (:func:`~granmix.theory.parameters.mixture`).

    Returns
    -------
    s1, s2, a0, b0, c0 : ndarray
        Dimensionless.

    References
    ----------
    GMD06 Eq. (A2).

    Examples
    --------
    >>> from granmix.theory.parameters import mixture
    >>> m = mixture(2.0, 1.0, 0.3, 0.7, 0.8, 0.9, 3)
    >>> s1, s2, a0, b0, c0 = maxwellian_condition_coefficients(m)
    >>> bool(b0 < 0 < c0)
    True
    """
    x1 = m.x1
    x2 = m.x2
    mu12 = m.mu12
    mu21 = m.mu21
    mu = mu12 / mu21
    w12 = mu21 * (1.0 + m.alpha12)
    w21 = mu12 * (1.0 + m.alpha12)
    return (x1 * m.s11 * (1.0 - m.alpha11 * m.alpha11),
            x2 * m.s22 * np.sqrt(mu12) * (1.0 - m.alpha22 * m.alpha22),
            x2 * mu21 * (1.0 - 0.5 * w12) - x1 * mu12 * (1.0 - 0.5 * w21),
            -0.5 * x2 * mu21 * w12 * mu,
            0.5 * x1 * mu12 * w21 / mu)


@jitable
def _cumulant_self(alpha, d):
    # (a, b): self part of the fourth-moment balance, a + b c_i (factor x_i s_ii theta_i^-5/2)
    a = np.sqrt(2.0) / 4.0 * (alpha * alpha - 1.0) * (2.0 * alpha * alpha - 1.0)
    q = 9.0 + 24.0 * d + (8.0 * d - 41.0) * alpha + 30.0 * alpha * alpha * (1.0 - alpha)
    b = -np.sqrt(2.0) / 128.0 * (1.0 + alpha) * q
    return a, b


@jitable
def _cumulant_cross_scaled(t, u, isu, w, d):
    # t^(5/2) (E0, E1, E2) of _cumulant_cross, given u = 1 + t and isu = 1/sqrt(u)
    wu = w * u
    isu5 = isu * isu * isu * isu * isu
    e0 = w * (wu - 2.0) * (2.0 * wu * wu - 4.0 * wu + 1.0) * isu
    nn = (
        30.0 * wu**3
        - 24.0 * wu * wu * (4.0 * t + 5.0)
        + wu * (143.0 + 216.0 * t + 48.0 * t * t - 16.0 * t**3)
        - 2.0 * (23.0 + 52.0 * t + 32.0 * t * t)
        - 4.0 * d * wu * u * u * (2.0 * t - 1.0)
        - 8.0 * d * u * u
    )
    e1 = w * nn * isu5 / 16.0
    e2 = 3.0 * w * (10.0 * wu**3 - 8.0 * wu * wu - 3.0 * wu - 2.0) * t * t * isu5 / 16.0
    return e0, e1, e2


@jitable
def _cumulant_cross(t, w, d):
    # (E0, E1, E2): cross part, E0 + E1 c_i + E2 c_j (factor x_j theta_j^-5/2)
    u = 1.0 + t
    e0, e1, e2 = _cumulant_cross_scaled(t, u, 1.0 / np.sqrt(u), w, d)
    f = 1.0 / (t * t * np.sqrt(t))
    return e0 * f, e1 * f, e2 * f


class CumulantCoefficients(NamedTuple):
    r"""Coefficients of the linearized fourth-moment equations
    :math:`A_1 + B_1c_1 + C_1c_2 = 0`, :math:`A_2 + B_2c_2 + C_2c_1 = 0` (dimensionless)."""

    A1: float
    B1: float
    C1: float
    A2: float
    B2: float
    C2: float


@jitable
def cumulant_coefficients(p, d):
    r"""Coefficients of the cumulant equations of the pair :math:`(1, 2)` (see
    :func:`cumulant_equation_coefficients`).

    Parameters
    ----------
    p : Pair
        The pair :math:`(1, 2)` at the trial :math:`\gamma` (its ``c_i`` are not used).
    d : int or float
        Spatial dimension.

    Returns
    -------
    CumulantCoefficients

    References
    ----------
    ``docs/theory.md``, Sec. 2.

    Examples
    --------
    >>> from granmix.theory.parameters import mixture, species_pair
    >>> k = cumulant_coefficients(species_pair(mixture(1.0, 1.0, 0.5, 0.8, 0.8, 0.8, 3), 2.0, 2.0, 0.0, 0.0), 3)
    >>> bool(abs(k.A1 - k.A2) < 1e-15 and abs(k.B1 - k.B2) < 1e-15)
    True
    """
    f1 = 1.0 / (p.theta_i * p.theta_i * np.sqrt(p.theta_i))
    f2 = 1.0 / (p.theta_j * p.theta_j * np.sqrt(p.theta_j))
    a11, b11 = _cumulant_self(p.alpha_ii, d)
    a22, b22 = _cumulant_self(p.alpha_jj, d)
    e0, e1, e2 = _cumulant_cross(p.theta_i / p.theta_j, p.mu_ji * (1.0 + p.alpha_ij), d)
    h0, h1, h2 = _cumulant_cross(p.theta_j / p.theta_i, p.mu_ij * (1.0 + p.alpha_ij), d)
    x1 = p.x_i
    x2 = p.x_j
    return CumulantCoefficients(
        x1 * p.s_ii * f1 * a11 + x2 * f2 * e0,
        x1 * p.s_ii * f1 * b11 + x2 * f2 * e1,
        x2 * f2 * e2,
        x2 * p.s_jj * f2 * a22 + x1 * f1 * h0,
        x2 * p.s_jj * f2 * b22 + x1 * f1 * h1,
        x1 * f1 * h2,
    )


@jitable
def cumulants_from_coefficients(k):
    r"""Solve :math:`A_1 + B_1c_1 + C_1c_2 = 0`, :math:`A_2 + B_2c_2 + C_2c_1 = 0`.

    .. math::

        c_1 = \frac{C_1A_2 - A_1B_2}{B_1B_2 - C_1C_2}, \qquad
        c_2 = \frac{C_2A_1 - A_2B_1}{B_1B_2 - C_1C_2}

    Parameters
    ----------
    k : CumulantCoefficients
        Coefficients (:func:`cumulant_coefficients`), dimensionless.

    Returns
    -------
    c1, c2, det : ndarray
        The cumulants and the determinant :math:`B_1B_2 - C_1C_2`.

    Examples
    --------
    >>> cumulants_from_coefficients(CumulantCoefficients(1.0, -2.0, 0.0, 1.0, -4.0, 0.0))
    (0.5, 0.25, 8.0)
    """
    det = k.B1 * k.B2 - k.C1 * k.C2
    r = 1.0 / det
    return (k.C1 * k.A2 - k.A1 * k.B2) * r, (k.C2 * k.A1 - k.A2 * k.B1) * r, det


@jitable
def cumulant_equation_coefficients(m, gamma, d):
    r"""Coefficients of the linearized fourth-moment equations of the HCS.

    The fourth moment of each species decays like :math:`T^2`, so that
    :math:`\sum_j\int V^4 J_{ij} = 2(d+2)(T_i/m_i)(1 + c_i/2)\sum_j\int V^2 J_{ij}`.
    Keeping every term to first order in :math:`c_1, c_2` gives two linear equations

    .. math::

        A_1 + B_1 c_1 + C_1 c_2 = 0, \qquad A_2 + B_2 c_2 + C_2 c_1 = 0 .

    With :math:`t = \theta_i/\theta_j`, :math:`u = 1+t`, :math:`w = \mu_{ji}(1+\alpha_{ij})`
    (common factors removed),

    .. math::

        A_i &= x_i s_{ii}\theta_i^{-5/2}\tfrac{\sqrt2}{4}(\alpha_{ii}^2-1)(2\alpha_{ii}^2-1)
               + x_j\theta_j^{-5/2}E_0, \\
        B_i &= -x_i s_{ii}\theta_i^{-5/2}\tfrac{\sqrt2}{128}(1+\alpha_{ii})Q_d(\alpha_{ii})
               + x_j\theta_j^{-5/2}E_1, \qquad C_i = x_j\theta_j^{-5/2}E_2,

    :math:`Q_d(\alpha) = 9 + 24d + (8d-41)\alpha + 30\alpha^2(1-\alpha)`, and
    :math:`E_{0,1,2}(t, w, d)` given in ``docs/theory.md`` (derived there; the companion
    paper Garzó & Dufty 1999 is not available).  For one species this reduces to
    :math:`c = 32(1-\alpha)(1-2\alpha^2)/Q_d(\alpha)`.

    Parameters
    ----------
    m : Mixture
        The mixture (:func:`~granmix.theory.parameters.mixture`).
    gamma : array_like
        Trial :math:`T_1/T_2`, dimensionless, > 0.
    d : int or float
        Spatial dimension.

    Returns
    -------
    CumulantCoefficients

    References
    ----------
    GMD06 Eq. (2.25) (one species, d = 3); ``docs/theory.md``, Sec. 2.

    Examples
    --------
    >>> from granmix.theory.parameters import mixture
    >>> k = cumulant_equation_coefficients(mixture(1.0, 1.0, 0.5, 0.8, 0.8, 0.8, 3), 1.0, 3)
    >>> bool(abs(-k.A1 / (k.B1 + k.C1) - one_component_cumulant(0.8, 3)) < 1e-14)
    True
    """
    return cumulant_coefficients(hcs_pair(m, gamma, 0.0, 0.0), d)


@jitable
def cumulants_for_gamma(m, gamma, d):
    r"""Solve the linear cumulant equations for :math:`c_1, c_2` at a given :math:`\gamma`.

    .. math::

        c_1 = \frac{C_1A_2 - A_1B_2}{B_1B_2 - C_1C_2}, \qquad
        c_2 = \frac{C_2A_1 - A_2B_1}{B_1B_2 - C_1C_2}

    (see :func:`cumulant_equation_coefficients`).

    Parameters
    ----------
    m : Mixture
        The mixture (:func:`~granmix.theory.parameters.mixture`).
    gamma : array_like
        Trial :math:`T_1/T_2`, dimensionless, > 0.
    d : int or float
        Spatial dimension.

    Returns
    -------
    c1, c2 : ndarray
        Dimensionless fourth cumulants.

    Examples
    --------
    >>> from granmix.theory.parameters import mixture
    >>> c1, c2 = cumulants_for_gamma(mixture(1.0, 1.0, 0.4, 0.8, 0.8, 0.8, 3), 1.0, 3)
    >>> round(float(c1), 10), round(float(c2), 10)  # = one_component_cumulant(0.8, 3)
    (-0.0251544076, -0.0251544076)
    """
    c1, c2, _ = cumulants_from_coefficients(cumulant_equation_coefficients(m, gamma, d))
    return c1, c2


class HCSBalance(NamedTuple):
    r"""The energy balance of the HCS at a trial :math:`\gamma` (:func:`hcs_balance`); all
    fields dimensionless."""

    residual: float
    r""":math:`(\zeta_1^* - \zeta_2^*)/[(P_d/d)\,\theta_2^{-1/2}]`: the sign and root of
    :math:`\zeta_1^* - \zeta_2^*`."""
    zeta1: float
    r""":math:`\zeta_1^*`."""
    zeta2: float
    r""":math:`\zeta_2^*`."""
    gamma1: float
    r""":math:`T_1/T`."""
    gamma2: float
    r""":math:`T_2/T`."""
    c1: float
    """Fourth cumulant of species 1 (0 without cumulants)."""
    c2: float
    """Fourth cumulant of species 2."""


@jitable
def hcs_balance(m, gamma, d, cumulants):
    r"""Partial cooling rates and cumulants at a trial :math:`\gamma`, with shared roots.

    The same equations as :func:`partial_cooling_rates` with :func:`cumulants_for_gamma`
    (GMD06 Eq. (A2), erratum E1; the cumulant equations of ``docs/theory.md`` Sec. 2),
    written in the one variable they depend on, :math:`t = \theta_1/\theta_2 =
    \mu_{12}/(\mu_{21}\gamma)`: with :math:`u = 1+t`, the pair :math:`(2, 1)` has
    :math:`t' = 1/t`, :math:`u' = u/t`, :math:`\sqrt{u'} = \sqrt u/\sqrt t`, and
    :math:`\theta_1^{-1/2} = \theta_2^{-1/2}t^{-1/2}`.  The cumulant equation of species
    :math:`i` is divided by :math:`\theta_i^{-5/2}` (its solution is unchanged), and

    .. math::

        \zeta_1^* = \frac{P_d}{d}\theta_2^{-1/2}t^{-1/2}Z_1,\quad
        \zeta_2^* = \frac{P_d}{d}\theta_2^{-1/2}Z_2,\quad
        Z_i = \sqrt2\,x_is_{ii}(1-\alpha_{ii}^2)\Big(1+\frac{3c_i}{32}\Big)
        + 4x_jw_{ij}\Big\{u^{1/2}\Big(1-\frac{w_{ij}u}{2}\Big)
        + \frac{u^{-3/2}}{32}\big[(8t+6-3w_{ij}u)c_i - t^2(2+3w_{ij}u)c_j\big]\Big\}

    (:math:`t, u` of the pair :math:`(i, j)`), so that one evaluation costs three square roots
    and four divisions, against about a dozen and twenty for the pair functions.  This is what
    the temperature-ratio solver iterates on; ``residual`` = :math:`t^{-1/2}Z_1 - Z_2` has the
    sign and the root of :math:`\zeta_1^*-\zeta_2^*`.

    Parameters
    ----------
    m : Mixture
        The mixture (:func:`~granmix.theory.parameters.mixture`; its ``x1`` may be a dual
        number).
    gamma : array_like
        Trial :math:`T_1/T_2`, dimensionless, > 0 (real or dual).
    d : int or float
        Spatial dimension.
    cumulants : bool
        Solve the linearized cumulant equations at this :math:`\gamma` (else :math:`c_i = 0`).

    Returns
    -------
    HCSBalance

    References
    ----------
    GMD06 Eqs. (A2), (2.11a); ``docs/theory.md``, Sec. 2.

    Examples
    --------
    >>> from granmix.theory.parameters import mixture
    >>> m = mixture(4.0, 1.5, 0.3, 0.8, 0.9, 0.7, 3)
    >>> b = hcs_balance(m, 1.7, 3, True)
    >>> c1, c2 = cumulants_for_gamma(m, 1.7, 3)
    >>> z1, z2 = partial_cooling_rates(m, 1.7, c1, c2, 3)
    >>> bool(abs(b.zeta1 - z1) < 1e-15 and abs(b.zeta2 - z2) < 1e-15 and abs(b.c1 - c1) < 1e-15)
    True
    """
    x1 = m.x1
    x2 = m.x2
    w12 = m.mu21 * (1.0 + m.alpha12)
    w21 = m.mu12 * (1.0 + m.alpha12)
    t = m.mu12 / (m.mu21 * gamma)  # theta1/theta2
    u = 1.0 + t
    st = np.sqrt(t)
    su = np.sqrt(u)
    r = 1.0 / (st * su)
    ist = su * r   # t^-1/2
    isu = st * r   # u^-1/2
    tp = ist * ist  # the pair (2, 1): t' = 1/t, u' = u/t
    up = u * tp
    sup = su * ist
    isup = st * isu
    xs1 = x1 * m.s11
    xs2 = x2 * m.s22
    zero = t * 0.0 + x1 * 0.0
    c1 = zero
    c2 = zero
    if cumulants:
        a11, b11 = _cumulant_self(m.alpha11, d)
        a22, b22 = _cumulant_self(m.alpha22, d)
        e0, e1, e2 = _cumulant_cross_scaled(t, u, isu, w12, d)
        h0, h1, h2 = _cumulant_cross_scaled(tp, up, isup, w21, d)
        c1, c2, _ = cumulants_from_coefficients(CumulantCoefficients(
            xs1 * a11 + x2 * e0, xs1 * b11 + x2 * e1, x2 * e2, xs2 * a22 + x1 * h0, xs2 * b22 + x1 * h1, x1 * h2))
    sq2 = 1.4142135623730951
    z1 = (sq2 * xs1 * (1.0 - m.alpha11 * m.alpha11) * (1.0 + 3.0 * c1 / 32.0)
          + 4.0 * x2 * w12 * _cooling_cross_body(t, u, su, isu, w12, c1, c2))
    z2 = (sq2 * xs2 * (1.0 - m.alpha22 * m.alpha22) * (1.0 + 3.0 * c2 / 32.0)
          + 4.0 * x1 * w21 * _cooling_cross_body(tp, up, sup, isup, w21, c2, c1))
    g2 = 1.0 / (1.0 + x1 * (gamma - 1.0))
    scale = dimension_prefactor(d) / d * np.sqrt(m.mu12 * g2)  # (P_d/d) theta2^-1/2
    return HCSBalance(z1 * ist - z2, scale * ist * z1, scale * z2, gamma * g2, g2, c1, c2)


@jitable
def one_component_cumulant(alpha, d):
    r"""Fourth cumulant of a one-component granular gas in the HCS (first Sonine).

    .. math::

        c(\alpha) = \frac{32(1-\alpha)(1-2\alpha^2)}{9 + 24d + (8d-41)\alpha + 30\alpha^2(1-\alpha)}

    (van Noije & Ernst 1998; for ``d = 3`` GMD06 Eq. (2.25)).

    Parameters
    ----------
    alpha : array_like
        Restitution coefficient, dimensionless.
    d : int or float
        Spatial dimension.

    Returns
    -------
    ndarray
        Dimensionless.

    Examples
    --------
    >>> round(one_component_cumulant(0.8, 3), 10)
    -0.0251544076
    """
    q = 9.0 + 24.0 * d + (8.0 * d - 41.0) * alpha + 30.0 * alpha * alpha * (1.0 - alpha)
    return 32.0 * (1.0 - alpha) * (1.0 - 2.0 * alpha * alpha) / q


def quasielastic_temperature_ratio(m):
    r"""Leading order of :math:`\gamma = T_1/T_2` as all :math:`\alpha_{ij} \to 1`.

    .. math::

        \gamma \simeq 1 + \frac{1}{2\mu_{12}\mu_{21}}\Big\{(\mu_{12}x_1 - \mu_{21}x_2)(1-\alpha_{12})
        + \frac{1}{\sqrt2}\Big[s_{22}x_2\sqrt{\mu_{12}}(1-\alpha_{22})
        - s_{11}x_1\sqrt{\mu_{21}}(1-\alpha_{11})\Big]\Big\}

    GMD06 Eq. (A3) for ``d = 3`` (the paper says "quasielastic limit
    :math:`\alpha_{ij} \ll 1`"; it means :math:`1-\alpha_{ij} \ll 1`, erratum E2).  The
    same form holds in any ``d`` with :math:`s_{ii} = (\sigma_i/\sigma_{12})^{d-1}`,
    because self and cross cooling rates carry the same ``d``-dependent prefactor.

    Parameters
    ----------
    m : Mixture
        The mixture (:func:`~granmix.theory.parameters.mixture`); the dimension enters
        through its size factors ``s11, s22``.

    Returns
    -------
    ndarray
        Dimensionless.

    References
    ----------
    GMD06 Eq. (A3).

    Examples
    --------
    >>> from granmix.theory.parameters import mixture
    >>> round(float(quasielastic_temperature_ratio(mixture(1.0, 1.0, 0.5, 0.99, 0.99, 0.99, 3))), 12)
    1.0
    """
    mu12, mu21 = m.mu12, m.mu21
    bracket = (mu12 * m.x1 - mu21 * m.x2) * (1.0 - m.alpha12) + (
        m.s22 * m.x2 * np.sqrt(mu12) * (1.0 - m.alpha22) - m.s11 * m.x1 * np.sqrt(mu21) * (1.0 - m.alpha11)
    ) / np.sqrt(2.0)
    return 1.0 + bracket / (2.0 * mu12 * mu21)
