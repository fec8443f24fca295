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
from .._jit import jitable, stage
from .onsager import (
    onsager_dufour_violation_reduced,
    onsager_p,
    onsager_q,
    onsager_r,
    pressure_violation_reduced,
)
from .stability import (
    HydroCoefficients,
    hurwitz_margins,
    longitudinal_matrix_entries,
    transverse_critical_wavenumber,
)

__all__ = ["Analyses", "CharacteristicPolynomial", "a0_quadratic", "analyses_stage", "characteristic_polynomial",
           "longitudinal_critical_wavenumber"]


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
    P = characteristic_polynomial(e)
    return P.c0, P.c1, P.c2


class CharacteristicPolynomial(NamedTuple):
    r"""The coefficients of :math:`\det(sI - \tilde M(k))` as polynomials in :math:`K = k^2`
    (:func:`characteristic_polynomial`): :math:`a_3 = Kt_1`, :math:`a_2 = b_0 + b_1K + b_2K^2`,
    :math:`a_1 = K(d_1 + d_2K + d_3K^2)`, :math:`a_0 = K^2(c_0 + c_1K + c_2K^2)`; dimensionless."""

    t1: float
    b0: float
    b1: float
    b2: float
    d1: float
    d2: float
    d3: float
    c0: float
    c1: float
    c2: float


@jitable
def characteristic_polynomial(e):
    r"""The characteristic polynomial of the longitudinal modes with its coefficients
    :math:`a_3, a_2, a_1, a_0` expanded in :math:`K = k^2`, :class:`CharacteristicPolynomial`.

    The same polynomial as :func:`~granmix.analyses.stability.characteristic_coefficients`
    (entries ``e`` of :func:`~granmix.analyses.stability.longitudinal_matrix_entries`), built
    once per state so that each wave number costs a few multiply-adds.  With :math:`B(K)` the
    block of the rows/columns :math:`\rho, \theta, \Pi` of :math:`\tilde M`, its trace
    :math:`-\zeta^*/2 - \tau K`, :math:`\tau = a + e_2 + f_3`, the sum of its principal
    :math:`2\times2` minors :math:`K(\epsilon_1 + \epsilon_2K)`,

    .. math::

        \epsilon_1 = \tfrac{\zeta^*}{2}a - q(b + c) + \zeta^*\big(e_2 - f_2 + \tfrac{e_3 - f_3}{2}\big),\qquad
        \epsilon_2 = ae_2 - be_1 + af_3 - cf_1 + e_2f_3 - e_3f_2,

    its determinant :math:`K^2(p_0 + p_1K)` (:func:`a0_quadratic`) and the row
    :math:`w_\parallel` (:math:`A_{44} = \zeta^*/2 - hK`, couplings :math:`g_\theta k`,
    :math:`g_\Pi k`, :math:`-g_wk`):

    .. math::

        a_3 &= -\mathrm{tr}B - A_{44} = (\tau + h)K,\\
        a_2 &= E_2(B) + A_{44}\,\mathrm{tr}B + g_\Pi g_wK
             = -\tfrac{\zeta^{*2}}{4} + \big[\epsilon_1 + \tfrac{\zeta^*}{2}(h - \tau) + g_\Pi g_w\big]K
             + (\epsilon_2 + h\tau)K^2,\\
        a_1 &= -\det B - A_{44}E_2(B) - g_wK\big[g_\Pi(A_{11} + A_{22}) - g_\theta A_{32}\big]\\
            &= -\tfrac{\zeta^*}{2}\big[\epsilon_1 + g_w(g_\Pi - g_\theta)\big]K
             - \big[p_0 + \tfrac{\zeta^*}{2}\epsilon_2 - h\epsilon_1
             - g_w\big(g_\Pi(a + e_2) - g_\theta f_2\big)\big]K^2
             + (h\epsilon_2 - p_1)K^3,

    and :math:`a_0 = K^2(c_0 + c_1K + c_2K^2)` as in :func:`a0_quadratic`.

    Examples
    --------
    Against the coefficients from the matrix entries:

    >>> from granmix.analyses.stability import LongitudinalEntries, characteristic_coefficients
    >>> e = LongitudinalEntries(0.03, 0.2, 2/3, 5/3, 0.2, 0.5, 0.01, -0.2, -0.1, 0.6, 0.3, 0.05, 0.5, 0.2, 0.4)
    >>> P = characteristic_polynomial(e)
    >>> K = 0.7 ** 2
    >>> a = (K * P.t1, P.b0 + K * (P.b1 + K * P.b2), K * (P.d1 + K * (P.d2 + K * P.d3)),
    ...      K * K * (P.c0 + K * (P.c1 + K * P.c2)))
    >>> bool(max(abs(x - y) for x, y in zip(a, characteristic_coefficients(0.7, e))) < 1e-15)
    True
    """
    a = e.a
    b = e.b
    c = e.c
    q = e.q
    z = e.zeta
    h = e.h
    hz = 0.5 * z
    g1 = e.e1 - e.f1
    g2 = e.e2 - e.f2
    g3 = e.e3 - e.f3
    u1 = b * g3 - c * g2
    u2 = c * g1 - a * g3
    u3 = a * g2 - b * g1
    p0 = -q * u1 + hz * u2 - z * u3
    p1 = -(u1 * e.f1 + u2 * e.f2 + u3 * e.f3)
    s0 = (e.g_pi - e.g_theta) * (hz * a + q * b)
    s1 = b * (e.g_pi * e.e1 - e.g_theta * e.f1) - a * (e.g_pi * e.e2 - e.g_theta * e.f2)
    tau = a + e.e2 + e.f3
    eps1 = hz * a - q * (b + c) + z * (g2 + 0.5 * g3)
    eps2 = a * e.e2 - b * e.e1 + a * e.f3 - c * e.f1 + e.e2 * e.f3 - e.e3 * e.f2
    gw = e.g_w
    return CharacteristicPolynomial(
        tau + h,
        -hz * hz,
        eps1 + hz * (h - tau) + e.g_pi * gw,
        eps2 + h * tau,
        -hz * (eps1 + gw * (e.g_pi - e.g_theta)),
        -(p0 + hz * eps2 - h * eps1 - gw * (e.g_pi * (a + e.e2) - e.g_theta * e.f2)),
        h * eps2 - p1,
        hz * p0 - gw * s0,
        hz * p1 - h * p0 - gw * s1,
        -h * p1,
    )


@jitable
def _margins(k, P):
    """Routh-Hurwitz quantities at wave number k from the :class:`CharacteristicPolynomial` P."""
    K = k * k
    return hurwitz_margins(K * P.t1, P.b0 + K * (P.b1 + K * P.b2), K * (P.d1 + K * (P.d2 + K * P.d3)),
                           K * K * (P.c0 + K * (P.c1 + K * P.c2)))


@jitable
def _decaying(h):
    """True iff every Routh-Hurwitz quantity ``h`` is positive: every longitudinal mode decays."""
    return (h[0] > 0.0) & (h[1] > 0.0) & (h[2] > 0.0) & (h[3] > 0.0)


@jitable
def _stable_poly(k, P):
    """True iff every longitudinal mode decays at wave number k (Routh-Hurwitz), from the
    :class:`CharacteristicPolynomial` P."""
    return _decaying(_margins(k, P))


_CONFIRM = 1e-10  # the closed-form threshold is confirmed by the stability test at k (1 -+ _CONFIRM)


@numba.njit(cache=True, error_model="numpy", fastmath={"contract", "arcp", "reassoc", "nsz"})
def _a0_root(P, k_lo, k_hi):
    """The root k of a0 in [k_lo, k_hi] from :func:`a0_quadratic` (its coefficients in the
    :class:`CharacteristicPolynomial` P: one root of Q(K) in [k_lo^2, k_hi^2],
    cancellation-free quadratic formula); 0 if there is not exactly one."""
    c0 = P.c0
    c1 = P.c1
    c2 = P.c2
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
    first unstable wave number (the stability tests from the coefficients in :math:`K = k^2`
    of :func:`characteristic_polynomial`, built once).  Where :math:`a_0` is the Routh-Hurwitz quantity that is
    negative there (a real mode crossing zero, the usual case), the threshold is the root of
    the quadratic :func:`a0_quadratic` in :math:`K = k^2`; otherwise, or where the stability
    test does not confirm that root, the quantity is followed to its zero by the Illinois
    method (bracketing), and the result is confirmed with the full stability test, falling
    back to bisection on it.
    """
    P = characteristic_polynomial(ent)
    k_top = 2.0 * max(k_scale, 0.05)
    for _ in range(6):  # stable well above the scale (otherwise: breakdown at large k)
        if _stable_poly(k_top, P) & _stable_poly(4.0 * k_top, P) & _stable_poly(16.0 * k_top, P):
            break
        k_top *= 16.0
    else:
        return math.nan, False
    k_hi = k_top
    k_lo = k_top
    found = False
    h = _margins(k_lo, P)
    for _ in range(100):  # scan down (x0.7) to the last unstable wave number, two independent steps at a time
        k1 = k_lo * 0.7
        k2 = k1 * 0.7
        h1 = _margins(k1, P)
        h2 = _margins(k2, P)
        k_lo = k1
        if not _decaying(h1):
            h = h1
            found = True
            break
        k_hi = k1
        if k1 < 1e-10:
            break
        k_lo = k2
        if not _decaying(h2):
            h = h2
            found = True
            break
        k_hi = k2
        if k2 < 1e-10:
            break
    if not found:
        return 0.0, True
    j = 3
    for i in (3, 2, 1, 0):  # a0 (real mode crossing), H3 (complex pair), H2, a3
        if h[i] <= 0.0:
            j = i
            break
    if j == 3:  # a0 = K^2 Q(K): the root of the quadratic Q in the bracket, confirmed by the stability test
        kc = _a0_root(P, k_lo, k_hi)
        if (kc > 0.0) & _stable_poly(kc * (1.0 + _CONFIRM), P) & (not _stable_poly(kc * (1.0 - _CONFIRM), P)):
            return kc, True
    a, b = k_lo, k_hi
    fa = h[j]
    fb = _margins(b, P)[j]
    side = 0
    for _ in range(100):
        if b - a <= 1e-12 * b or fb <= 0.0:
            break
        c = (a * fb - b * fa) / (fb - fa)
        if not (a < c < b):
            c = 0.5 * (a + b)
        fc = _margins(c, P)[j]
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
    if _stable_poly(b, P) & (not _stable_poly(a, P)):
        return b, True
    for _ in range(200):  # fallback: bisection on the stability test itself
        if k_hi - k_lo <= 1e-12 * k_hi:
            break
        mid = 0.5 * (k_lo + k_hi)
        if _stable_poly(mid, P):
            k_hi = mid
        else:
            k_lo = mid
    return k_hi, True


@stage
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
