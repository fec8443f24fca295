r"""Onsager reciprocal relations for the granular mixture (GMD06 Sec. IV).

For elastic collisions time-reversal invariance gives :math:`L_{1q} = L_{q1}` and
:math:`C_p = C_p' = 0` (GMD06 Eq. (4.4)).  In the first Sonine approximation
(:math:`d_i'' = \ell_i = \lambda_i = 0`) these become the conditions :math:`P = Q = R = 0`
of Eqs. (4.13)–(4.15), which fail for inelastic collisions.
"""

from __future__ import annotations

from ._jit import jitable

__all__ = ["onsager_p", "onsager_q", "onsager_r"]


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
    r"""Violation :math:`R` of :math:`C_p' = 0` (GMD06 Eq. (4.15)).

    .. math::

        R = \frac{1+\mu}{\mu}(\gamma_1 - \mu\gamma_2)\,Q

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
    return (1.0 + mass_ratio) / mass_ratio * (gamma1 - mass_ratio * gamma2) * q
