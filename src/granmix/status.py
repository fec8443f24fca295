"""Per-point status flags of a batch evaluation.

Every evaluated state point carries an integer bitmask.  ``0`` means every check passed.
Invalid inputs and an unsolvable temperature ratio give NaN outputs; the other flags mark
points where the Sonine approximation breaks down (a denominator or determinant of the
truncated equations has crossed zero, so a coefficient has diverged and changed sign) or a
coefficient that must be positive is not.  Such points keep their (suspect) values so that
the breakdown can be inspected, but they are never reported as ``ok``.
"""

from __future__ import annotations

import numpy as np

__all__ = ["FLAGS", "describe", "names", "flag_attrs"]

INVALID_INPUT = 1
"""An input is outside its valid range (outputs are NaN)."""
GAMMA_UNSOLVED = 2
"""No root of zeta1* = zeta2* was found (outputs are NaN)."""
DIFFUSION_SINGULAR = 4
"""GMD06 scheme: nu* - zeta*/2 <= 0 or nu* - 3 zeta*/2 + zeta*^2/(2 nu*) <= 0.  Order N: the
determinant of the mass-flux system has the opposite sign to that of its collision part (a
coefficient has passed through infinity), or an output is not finite."""
HEAT_SINGULAR = 8
"""GMD06 scheme: a 2x2 block determinant of the 6x6 heat-flux system (or nu_ii - 3 zeta*/2) is
<= 0.  Order N: a heat-flux determinant has the opposite sign to that of its collision part."""
VISCOSITY_SINGULAR = 16
"""GMD06 scheme: the determinant of the viscosity system (or lambda_ii - zeta*/2) is <= 0.
Order N: the viscosity determinant has the opposite sign to that of its collision part."""
D_NONPOSITIVE = 32
"""Mutual diffusion coefficient D <= 0."""
KAPPA_NONPOSITIVE = 64
"""Thermal conductivity kappa <= 0."""
LAMBDA_NONPOSITIVE = 128
"""Heat-flux coefficient lambda (of grad T at constant p, x1) <= 0."""
ETA_NONPOSITIVE = 256
"""Shear viscosity eta <= 0."""
DISTRIBUTION_NEGATIVE = 512
"""The negative part of a truncated HCS distribution f_M (1 + sum_k a_k L_k) holds more than
1e-4 of the particles of its species (granmix.theory.sonine.hcs.negative_fraction).  For the
first-Sonine HCS (K = 1) that is, to within a thin band, c_i > 8/(d+2) (negative around
y = (d+2)/2) or c_i < -16/(d(d+2)) (negative at V = 0); a small negative c_i makes the truncated
distribution negative only far in the tail (mass ~1e-6 at c = -0.03), which is not flagged."""
NONFINITE = 1024
"""Some output is not finite."""
STABILITY_UNBOUNDED = 2048
"""A longitudinal mode still grows at large k (unphysical; k_par_c is NaN)."""
HCS_UNTRUSTED = 4096
"""The Sonine expansion of the HCS is not trustworthy: a coefficient |a_k,i| > 0.5 (c_i > 1:
not a small correction), or the HCS equations of order K >= 2 (or a nonlinear closure) have no
root reached from the first-Sonine one or by continuation from the elastic limit (then the
outputs are NaN and gamma_unsolved is set too)."""
SONINE_UNCONVERGED = 8192
"""Set only with ``evaluate(..., truncation_error=True)``: one of D, eta, lambda, kappa changes
by more than 1 % from Sonine order N - 1 to N (granmix.analyses.truncation); the Sonine series
has not converged there (at strong dissipation it is asymptotic, docs/theory.md 13.4)."""

FLAGS: dict[str, int] = {
    "invalid_input": INVALID_INPUT,
    "gamma_unsolved": GAMMA_UNSOLVED,
    "diffusion_singular": DIFFUSION_SINGULAR,
    "heat_singular": HEAT_SINGULAR,
    "viscosity_singular": VISCOSITY_SINGULAR,
    "D_nonpositive": D_NONPOSITIVE,
    "kappa_nonpositive": KAPPA_NONPOSITIVE,
    "lambda_nonpositive": LAMBDA_NONPOSITIVE,
    "eta_nonpositive": ETA_NONPOSITIVE,
    "distribution_negative": DISTRIBUTION_NEGATIVE,
    "nonfinite": NONFINITE,
    "stability_unbounded": STABILITY_UNBOUNDED,
    "hcs_untrusted": HCS_UNTRUSTED,
    "sonine_unconverged": SONINE_UNCONVERGED,
}


def names(code: int) -> list[str]:
    """Names of the flags set in ``code``.

    >>> names(0)
    []
    >>> names(HEAT_SINGULAR | LAMBDA_NONPOSITIVE)
    ['heat_singular', 'lambda_nonpositive']
    """
    return [name for name, bit in FLAGS.items() if int(code) & bit]


def describe(code) -> np.ndarray | str:
    """``"ok"`` or the '|'-joined flag names, elementwise.

    >>> describe(0)
    'ok'
    >>> describe(np.array([0, 1]))
    array(['ok', 'invalid_input'], dtype=object)
    """
    arr = np.asarray(code)
    if arr.ndim == 0:
        n = names(int(arr))
        return "|".join(n) if n else "ok"
    flat = arr.ravel().astype(np.int64)
    if flat.size and 0 <= flat.min() and flat.max() < _TABLE_SIZE:
        return _text_table()[flat].reshape(arr.shape)
    uniq, inverse = np.unique(flat, return_inverse=True)
    text = np.array([describe(int(c)) for c in uniq])
    return text[inverse].reshape(arr.shape)


_TABLE_SIZE = 2 ** len(FLAGS)
_TABLE = []


def _text_table() -> np.ndarray:
    if not _TABLE:
        _TABLE.append(np.array([describe(c) for c in range(_TABLE_SIZE)], dtype=object))
    return _TABLE[0]


def flag_attrs() -> dict:
    """CF-convention attributes describing the bitmask (for xarray / netCDF)."""
    return {
        "flag_masks": np.array(list(FLAGS.values()), dtype=np.int64),
        "flag_meanings": " ".join(FLAGS),
        "long_name": "per-point status bitmask (0 = ok)",
    }
