r"""The compiled analyses stage: Onsager measures (GMD06 Sec. IV) and the linear stability of
the HCS (GMD06 Sec. V), from the reduced transport coefficients of one state point.

:func:`analyses_stage` consumes only the mixture, the :class:`~granmix.theory.records.HCSState`,
the :class:`~granmix.theory.records.Transport` and :class:`~granmix.theory.records.Reduced`
records, so it is the same for every transport solver.  The formulas live in
:mod:`granmix.analyses.onsager` and :mod:`granmix.analyses.stability`; what is here is the
control flow of the longitudinal threshold search.
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numba

from .. import status as st
from .._jit import jitable
from .onsager import (
    onsager_dufour_violation_reduced,
    onsager_p,
    onsager_q,
    onsager_r,
    pressure_violation_reduced,
)
from .stability import (
    HydroCoefficients,
    characteristic_coefficients,
    hurwitz_margins,
    longitudinal_matrix_entries,
    transverse_critical_wavenumber,
)

__all__ = ["Analyses", "analyses_stage", "longitudinal_critical_wavenumber"]


class Analyses(NamedTuple):
    r"""Onsager violations and critical wave numbers of one state (all dimensionless).

    ``P, Q, R``: first-Sonine measures (GMD06 (4.13)–(4.15), ``R`` corrected, erratum E7);
    ``P_full, R_full``: the same with the second-Sonine heat flux ((4.10), (4.12));
    ``k_perp_c, k_par_c``: critical wave numbers of the shear and longitudinal modes, units
    :math:`1/\ell_H` ((5.25), Sec. V).
    """

    P: float
    Q: float
    R: float
    P_full: float
    R_full: float
    k_perp_c: float
    k_par_c: float


@numba.njit(cache=True, error_model="numpy", fastmath={"contract", "arcp", "reassoc", "nsz"})
def _hurwitz(k, ent):
    a3, a2, a1, a0 = characteristic_coefficients(k, ent)
    return hurwitz_margins(a3, a2, a1, a0)


@numba.njit(cache=True, error_model="numpy", fastmath={"contract", "arcp", "reassoc", "nsz"})
def _stable(k, ent):
    """True iff every longitudinal mode decays at wave number k (Routh-Hurwitz)."""
    h1, h2, h3, h4 = _hurwitz(k, ent)
    return h1 > 0.0 and h2 > 0.0 and h3 > 0.0 and h4 > 0.0


@numba.njit(cache=True, error_model="numpy", fastmath={"contract", "arcp", "reassoc", "nsz"})
def _hurwitz_component(k, ent, j):
    h = _hurwitz(k, ent)
    return h[j]


@numba.njit(cache=True, error_model="numpy", fastmath={"contract", "arcp", "reassoc", "nsz"})
def longitudinal_critical_wavenumber(ent, k_scale):
    """Largest k with a growing longitudinal mode; (k, ok). ok = False: unstable at large k.

    After checking stability far above the shear threshold, scan down (x0.7 per step) to the
    first unstable wave number; the Routh-Hurwitz quantity that is negative there is followed
    to its zero by the Illinois method (bracketing), and the result is confirmed with the
    full stability test, falling back to bisection on it.
    """
    k_top = 2.0 * max(k_scale, 0.05)
    for _ in range(6):  # stable well above the scale (otherwise: breakdown at large k)
        if _stable(k_top, ent) and _stable(4.0 * k_top, ent) and _stable(16.0 * k_top, ent):
            break
        k_top *= 16.0
    else:
        return math.nan, False
    k_hi = k_top
    k_lo = k_top
    found = False
    for _ in range(200):  # scan down to the last unstable wave number
        k_lo *= 0.7
        if not _stable(k_lo, ent):
            found = True
            break
        k_hi = k_lo
        if k_lo < 1e-10:
            break
    if not found:
        return 0.0, True
    h = _hurwitz(k_lo, ent)
    j = 3
    for i in (3, 2, 1, 0):  # a0 (real mode crossing), H3 (complex pair), H2, a3
        if h[i] <= 0.0:
            j = i
            break
    a, b = k_lo, k_hi
    fa = h[j]
    fb = _hurwitz_component(b, ent, j)
    side = 0
    for _ in range(100):
        if b - a <= 1e-12 * b or fb <= 0.0:
            break
        c = (a * fb - b * fa) / (fb - fa)
        if not (a < c < b):
            c = 0.5 * (a + b)
        fc = _hurwitz_component(c, ent, j)
        if fc > 0.0:
            b = c
            fb = fc
            if side == 1:
                fa *= 0.5
            side = 1
        else:
            a = c
            fa = fc
            if side == -1:
                fb *= 0.5
            side = -1
    if _stable(b, ent) and not _stable(a, ent):
        return b, True
    for _ in range(200):  # fallback: bisection on the stability test itself
        if k_hi - k_lo <= 1e-12 * k_hi:
            break
        mid = 0.5 * (k_lo + k_hi)
        if _stable(mid, ent):
            k_hi = mid
        else:
            k_lo = mid
    return k_hi, True


@jitable
def analyses_stage(m, h, t, r, d):
    """Onsager measures and stability thresholds, ``(Analyses, status)``; flags
    ``stability_unbounded`` (a longitudinal mode still grows at large k)."""
    q = onsager_q(m, t)
    status = 0
    zeta = h.zeta
    if zeta > 0.0:
        k_perp = transverse_critical_wavenumber(zeta, r.eta_star)
        ent = longitudinal_matrix_entries(HydroCoefficients(m.x1, m.mass_ratio, zeta, h.dzeta, t.D_star, t.Dprime_star,
                                                            t.Dp_star, r.Dpp_star, r.L_star, r.lambda_star,
                                                            r.eta_star), d)
        k_par, ok = longitudinal_critical_wavenumber(ent, k_perp)
        if not ok:
            status |= st.STABILITY_UNBOUNDED
    elif zeta <= 0.0:  # elastic: the HCS is equilibrium, nothing grows
        k_perp = 0.0
        k_par = 0.0
    else:  # NaN (no HCS)
        k_perp = math.nan
        k_par = math.nan
    return Analyses(
        onsager_p(m, h, t, d),
        q,
        onsager_r(m.mass_ratio, h.gamma1, h.gamma2, q),
        onsager_dufour_violation_reduced(m, t, d),
        pressure_violation_reduced(m, t, q, d),
        k_perp,
        k_par,
    ), status
