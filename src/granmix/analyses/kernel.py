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

__all__ = ["Analyses", "a0_quadratic", "analyses_stage", "longitudinal_critical_wavenumber"]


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


@jitable
def a0_quadratic(e):
    r"""Coefficients :math:`(c_0, c_1, c_2)` of :math:`a_0(k) = \det\tilde M(k) = K^2(c_0 + c_1K + c_2K^2)`,
    :math:`K = k^2` (entries ``e`` as in :func:`~granmix.analyses.stability.longitudinal_matrix_entries`).

    The rows :math:`\theta` and :math:`\Pi` of :math:`\tilde M(0)` are equal and its row
    :math:`\rho` vanishes, so the minor :math:`m_{123}` of the rows/columns
    :math:`\rho, \theta, \Pi` is :math:`K^2(p_0 + p_1K)`: with :math:`g_i = e_i - f_i`,
    :math:`u = (a, b, c)\times(g_1, g_2, g_3)`,
    :math:`p_0 = -qu_1 + \tfrac{\zeta^*}{2}u_2 - \zeta^*u_3`,
    :math:`p_1 = -(u_1f_1 + u_2f_2 + u_3f_3)`.  Expanding along the row :math:`w_\parallel`,
    :math:`a_0 = A_{43}C_{43} + A_{44}m_{123}` with
    :math:`A_{43}C_{43} = -g_wK^2(s_0 + s_1K)`,
    :math:`s_0 = (g_\Pi - g_\theta)(\tfrac{\zeta^*}{2}a + qb)`,
    :math:`s_1 = b(g_\Pi e_1 - g_\theta f_1) - a(g_\Pi e_2 - g_\theta f_2)`, and
    :math:`A_{44} = \zeta^*/2 - hK`, so that
    :math:`c_0 = \tfrac{\zeta^*}{2}p_0 - g_ws_0`,
    :math:`c_1 = \tfrac{\zeta^*}{2}p_1 - hp_0 - g_ws_1`, :math:`c_2 = -hp_1`.
    A real longitudinal mode crosses zero where :math:`Q(K) = c_0 + c_1K + c_2K^2` does
    (GMD06 Sec. V), so that threshold is the root of a quadratic.

    Examples
    --------
    Against the determinant of :func:`~granmix.analyses.stability.characteristic_coefficients`:

    >>> from granmix.analyses.stability import LongitudinalEntries, characteristic_coefficients
    >>> e = LongitudinalEntries(0.03, 0.2, 2/3, 5/3, 0.2, 0.5, 0.01, -0.2, -0.1, 0.6, 0.3, 0.05, 0.5, 0.2, 0.4)
    >>> c0, c1, c2 = a0_quadratic(e)
    >>> k = 0.7
    >>> K = k * k
    >>> bool(abs(K * K * (c0 + c1 * K + c2 * K * K) - characteristic_coefficients(k, e)[3]) < 1e-15)
    True
    """
    a = e.a
    b = e.b
    c = e.c
    g1 = e.e1 - e.f1
    g2 = e.e2 - e.f2
    g3 = e.e3 - e.f3
    u1 = b * g3 - c * g2
    u2 = c * g1 - a * g3
    u3 = a * g2 - b * g1
    z = e.zeta
    p0 = -e.q * u1 + 0.5 * z * u2 - z * u3
    p1 = -(u1 * e.f1 + u2 * e.f2 + u3 * e.f3)
    s0 = (e.g_pi - e.g_theta) * (0.5 * z * a + e.q * b)
    s1 = b * (e.g_pi * e.e1 - e.g_theta * e.f1) - a * (e.g_pi * e.e2 - e.g_theta * e.f2)
    return 0.5 * z * p0 - e.g_w * s0, 0.5 * z * p1 - e.h * p0 - e.g_w * s1, -e.h * p1


_CONFIRM = 1e-10  # the closed-form threshold is confirmed by the stability test at k (1 -+ _CONFIRM)


@numba.njit(cache=True, error_model="numpy", fastmath={"contract", "arcp", "reassoc", "nsz"})
def _a0_root(ent, k_lo, k_hi):
    """The root k of a0 in [k_lo, k_hi] from :func:`a0_quadratic` (one root of Q(K) in
    [k_lo^2, k_hi^2], cancellation-free quadratic formula); 0 if there is not exactly one."""
    c0, c1, c2 = a0_quadratic(ent)
    K_lo = k_lo * k_lo * (1.0 - 1e-9)
    K_hi = k_hi * k_hi * (1.0 + 1e-9)
    if c2 == 0.0:
        if c1 == 0.0:
            return 0.0
        K = -c0 / c1
        return math.sqrt(K) if K_lo <= K <= K_hi else 0.0
    disc = c1 * c1 - 4.0 * c0 * c2
    if not disc >= 0.0:
        return 0.0
    qq = -0.5 * (c1 + math.copysign(math.sqrt(disc), c1))
    if qq == 0.0:
        return 0.0
    r1 = qq / c2
    r2 = c0 / qq
    in1 = K_lo <= r1 <= K_hi
    in2 = K_lo <= r2 <= K_hi
    if in1 and not in2:
        return math.sqrt(r1)
    if in2 and not in1:
        return math.sqrt(r2)
    return 0.0


@numba.njit(cache=True, error_model="numpy", fastmath={"contract", "arcp", "reassoc", "nsz"})
def longitudinal_critical_wavenumber(ent, k_scale):
    """Largest k with a growing longitudinal mode; (k, ok). ok = False: unstable at large k.

    After checking stability far above the shear threshold, scan down (x0.7 per step) to the
    first unstable wave number.  Where :math:`a_0` is the Routh-Hurwitz quantity that is
    negative there (a real mode crossing zero, the usual case), the threshold is the root of
    the quadratic :func:`a0_quadratic` in :math:`K = k^2`; otherwise, or where the stability
    test does not confirm that root, the quantity is followed to its zero by the Illinois
    method (bracketing), and the result is confirmed with the full stability test, falling
    back to bisection on it.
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
    if j == 3:  # a0 = K^2 Q(K): the root of the quadratic Q in the bracket, confirmed by the stability test
        kc = _a0_root(ent, k_lo, k_hi)
        if kc > 0.0 and _stable(kc * (1.0 + _CONFIRM), ent) and not _stable(kc * (1.0 - _CONFIRM), ent):
            return kc, True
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
