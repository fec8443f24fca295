r"""Sonine truncation-error estimates: how far an order-``N`` coefficient is from the next.

The order-``N`` Chapman–Enskog solution is the Galerkin projection of the linearized
inelastic Boltzmann equation on ``N`` Sonine polynomials per species (``docs/theory.md`` §13).
Its truncation error is estimated by the change from order ``N − 1``,

.. math::

    \delta_N X = |X_N - X_{N-1}| ,

computed with the same HCS and the same collision integrals (the order-``N − 1`` problem is
the leading block of the order-``N`` one).  Where the Sonine series converges geometrically
this is an upper estimate of :math:`|X_N - X_\infty|` (it is the error of order ``N − 1``).
Where it does not converge it is the standard estimate of an asymptotic series: for strong
dissipation (α ≲ 0.6 in d = 3) the cooling terms :math:`-\zeta^* T\partial_T` of the
Chapman–Enskog equations grow linearly with the polynomial degree while the hard-sphere
collision rates grow like its square root, the heat-flux coefficients oscillate from order to
order with an amplitude that grows beyond some order, and :math:`\delta_N` stays large at
every ``N`` (``docs/theory.md`` §13.4, ``docs/convergence/``).  A point whose relative change
exceeds :data:`SONINE_CHANGE_TOL` in one of the positive ("diagonal") coefficients
:data:`CHECKED` gets the status flag ``sonine_unconverged``.

The heat-flux coefficients need two Sonine polynomials (order 1 has no heat flux), so their
estimate needs ``N >= 3``; at ``N = 2`` it is NaN and not checked.

References
----------
S. Chapman and T. G. Cowling, *The Mathematical Theory of Non-Uniform Gases*, 3rd ed.
(Cambridge, 1970), Sec. 7.51 (convergence of the successive approximations).
V. Garzó, J. M. Montanero and J. W. Dufty, Phys. Fluids 18, 083305 (2006) (GMD06).
"""

from __future__ import annotations

import numpy as np

__all__ = ["ESTIMATED", "HEAT_FLUX", "CHECKED", "SONINE_CHANGE_TOL", "truncation_error", "unconverged"]

ESTIMATED = ("D_star", "Dp_star", "Dprime_star", "Dpp_star", "L_star", "lambda_star", "eta_star", "kappa_T",
             "Lp_star", "D", "Dp", "Dprime", "Dpp", "L", "lambda", "eta", "kappa", "L_p", "kappa_bar")
"""Outputs that get a ``<name>_truncation`` estimate (the transport coefficients)."""

HEAT_FLUX = frozenset({"Dpp_star", "L_star", "lambda_star", "kappa_T", "Lp_star", "Dpp", "L", "lambda",
                       "kappa", "L_p", "kappa_bar"})
"""Coefficients of the heat flux (and κ_T, its Onsager partner): first present at order 2."""

CHECKED = ("D", "eta", "lambda", "kappa")
"""Coefficients whose relative change sets ``sonine_unconverged`` (positive in a stable state,
so that a relative change is meaningful at every point)."""

SONINE_CHANGE_TOL = 0.01
"""Relative change :math:`\\delta_N X/|X_N|` above which a point is ``sonine_unconverged``."""


def truncation_error(name: str, value_n, value_previous, order: int):
    r"""Truncation-error estimate :math:`|X_N - X_{N-1}|` of one output.

    Parameters
    ----------
    name : str
        Output name (one of :data:`ESTIMATED`).
    value_n, value_previous : array_like
        The output at Sonine orders ``N`` and ``N − 1`` (same units).
    order : int
        ``N`` (>= 2).

    Returns
    -------
    numpy.ndarray
        :math:`|X_N - X_{N-1}|` in the units of the output; NaN for a heat-flux coefficient at
        ``N = 2`` (no order-1 value to compare with) and wherever either value is NaN.
    """
    value_n = np.asarray(value_n, dtype=float)
    if name in HEAT_FLUX and order < 3:
        return np.full(value_n.shape, np.nan)
    return np.abs(value_n - np.asarray(value_previous, dtype=float))


def unconverged(values: dict, errors: dict, order: int, tol: float = SONINE_CHANGE_TOL) -> np.ndarray:
    r"""Points where a :data:`CHECKED` coefficient changes by more than ``tol`` (relative).

    Parameters
    ----------
    values, errors : dict of str -> array_like
        Order-``N`` values and their :func:`truncation_error` estimates (same shapes).
    order : int
        ``N``; the heat-flux coefficients are checked from ``N = 3``.
    tol : float
        Relative tolerance (default :data:`SONINE_CHANGE_TOL`).

    Returns
    -------
    numpy.ndarray of bool
        ``True`` where :math:`\delta_N X > \mathrm{tol}\,|X_N|` for some checked ``X`` (NaN
        values do not set it; they carry their own flags).
    """
    flag = None
    for name in CHECKED:
        if name in HEAT_FLUX and order < 3:
            continue
        err = np.asarray(errors[name], dtype=float)
        val = np.abs(np.asarray(values[name], dtype=float))
        with np.errstate(invalid="ignore"):
            bad = err > tol * val
        flag = bad if flag is None else flag | bad
    return flag
