r"""The compiled stages of the theory: HCS → collision frequencies → mass flux → heat flux →
viscosity → reduced and dimensional coefficients, one state point at a time.

Each stage is a small function of records (:mod:`granmix.theory.records`) that the batch
kernel (:mod:`granmix.kernel`) chains; every formula lives in its physics module
(:mod:`granmix.theory.hcs`, :mod:`~granmix.theory.collision`, :mod:`~granmix.theory.transport`).
What is here is the control flow that cannot be branch-free (the iterations for the temperature
ratio -- Newton on the self-collision part of the Maxwellian condition, secant steps with
cumulants, a safeguarded Newton iteration, and bracketing with Brent's method as the fallbacks;
implicit differentiation for the :math:`x_1`-derivatives) and the status flags.  The stages are
``stage`` functions (:func:`granmix._jit.stage`): compiled into the kernel's loop when called
from it, plain Python when called from Python (for inspection, benchmarks and the derivation
tool); the root finders and :func:`gmd06_hcs_from_root` (GMD06's HCS after the Maxwellian
root, called by every path: the batch loop, :func:`granmix.kernel.stages` and the point
functions) are compiled functions of their own, and :func:`maxwellian_root_block` computes
the Maxwellian roots of a block of points at once for the batch loop.

Stage contract (``d`` float dimension, ``sonine`` int code with 0 = the GMD06 scheme,
``hcs_order`` int, ``equipartition`` bool -- explicit arguments, never globals):

* :func:`hcs_stage` ``(mixture, d, hcs_order, closure, equipartition) -> (HCSState, status)``
  (GMD06's HCS: :func:`gmd06_hcs_stage` and :func:`hcs_flags`);
* :func:`transport_stage` ``(mixture, hcs, d, sonine, hcs_order, closure, cf, ws) ->
  (Transport, status)``; for the GMD06 scheme with GMD06's HCS :func:`gmd06_transport` =
  :func:`collision_stage` → :func:`mass_flux_stage` → :func:`heat_flux_stage` →
  :func:`viscosity_stage`, otherwise the Sonine solver (:func:`sonine_transport`);
* :func:`reduced_stage` ``(mixture, hcs, transport, d) -> (Reduced, status)``;
* :func:`dimensional_stage` ``(mixture, units, transport, reduced, d) -> Dimensional``.

Derivatives at constant :math:`p, T` are exact to rounding: with :math:`F(\gamma, x_1) =
\zeta_1^* - \zeta_2^*` (cumulants solved inside), :math:`d\gamma/dx_1 = -F_{x_1}/F_\gamma`,
both partial derivatives from one evaluation in dual numbers (:class:`granmix._dual.Dual`,
directions :math:`x_1` and :math:`\gamma`; no truncation error); the total derivatives of
:math:`\zeta^*, \gamma_1, \gamma_2, c_1, c_2` follow as
:math:`dq/dx_1 = q_x + q_\gamma\,d\gamma/dx_1` from the same evaluation
(:func:`hcs_state`, :func:`hcs_state_at_root`).
"""

from __future__ import annotations

import math

import numba

import numpy as np

from .. import status as st
from .._dual import Dual
from .._jit import jitable, stage
from .collision import collision_frequencies
from .hcs import hcs_balance, maxwellian_condition_coefficients, temperature_ratio_condition
from .parameters import mixture, with_x1
from .sonine.hcs import NEGATIVE_FRACTION_TOL, SONINE_COEFFICIENT_MAX, negative_fraction, solve_hcs_order
from .sonine.transport import SCHEME_GMD06, SCHEME_ORDER, TRANSPORT_OUTPUTS, solve_transport
from .records import (
    Dimensional,
    GMD06Details,
    HCSState,
    HeatFlux,
    MassFlux,
    Reduced,
    Transport,
    Viscosity,
)
from .transport import (
    SpeciesMatrix,
    coefficient_units,
    dufour_coefficient_reduced,
    heat_coefficient_star,
    heat_flux_combination,
    heat_flux_solve,
    heat_flux_sources,
    mutual_diffusion_reduced,
    pressure_diffusion_reduced,
    pressure_heat_coefficient_reduced,
    shear_viscosity_reduced,
    shear_viscosity_star,
    thermal_conductivity_reduced,
    thermal_diffusion_reduced,
)

__all__ = [
    "hcs_stage",
    "hcs_stage_from_root",
    "gmd06_hcs_stage",
    "gmd06_hcs_from_root",
    "maxwellian_root_block",
    "maxwellian_root_steptol",
    "maxwellian_start",
    "ROOT_BLOCK",
    "ROOT_LANE_ROWS",
    "hcs_flags",
    "hcs_state",
    "collision_stage",
    "mass_flux_stage",
    "heat_flux_stage",
    "viscosity_stage",
    "gmd06_transport",
    "transport_stage",
    "uses_gmd06_closed_forms",
    "reduced_stage",
    "dimensional_stage",
]

_NAN = math.nan

# ---------------------------------------------------------------------------------------
# HCS: temperature ratio (safeguarded Newton and secant in gamma; bracketing + Brent in s = ln gamma)
# ---------------------------------------------------------------------------------------


@numba.njit(cache=True, error_model="numpy", fastmath={"contract", "arcp", "reassoc", "nsz"})
def _residual_gamma(g, m, d, cum):
    """:func:`_residual` at gamma = g (no exponential)."""
    if not cum:
        return temperature_ratio_condition(m, g)
    return hcs_balance(m, g, d, True).residual


@numba.njit(cache=True, error_model="numpy", fastmath={"contract", "arcp", "reassoc", "nsz"})
def _residual(s, m, d, cum):
    """Sign-faithful residual of zeta1* = zeta2* at gamma = exp(s) (:func:`_residual_gamma`).

    Maxwellian states use the reduced condition (two square roots); with cumulants the
    reduced zeta1* - zeta2* of :func:`~granmix.theory.hcs.hcs_balance`, c_i solved at that gamma.
    """
    return _residual_gamma(math.exp(s), m, d, cum)


@numba.njit(cache=True, error_model="numpy", fastmath={"contract", "arcp", "reassoc", "nsz"})
def _brent(xa, xb, fa, fb, m, d, cum):
    """Brent's method (as scipy.optimize.brentq) for _residual on the bracket [xa, xb]."""
    xtol = 1e-14
    rtol = 4.0 * 2.220446049250313e-16
    xpre, xcur, fpre, fcur = xa, xb, fa, fb
    xblk = 0.0
    fblk = 0.0
    spre = 0.0
    scur = 0.0
    if fpre == 0.0:
        return xpre, True
    if fcur == 0.0:
        return xcur, True
    for _ in range(200):
        if fpre != 0.0 and fcur != 0.0 and ((fpre < 0.0) != (fcur < 0.0)):
            xblk = xpre
            fblk = fpre
            spre = xcur - xpre
            scur = spre
        if abs(fblk) < abs(fcur):
            xpre = xcur
            xcur = xblk
            xblk = xpre
            fpre = fcur
            fcur = fblk
            fblk = fpre
        delta = 0.5 * (xtol + rtol * abs(xcur))
        sbis = 0.5 * (xblk - xcur)
        if fcur == 0.0 or abs(sbis) < delta:
            return xcur, True
        if abs(spre) > delta and abs(fcur) < abs(fpre):
            if xpre == xblk:
                stry = -fcur * (xcur - xpre) / (fcur - fpre)
            else:
                dpre = (fpre - fcur) / (xpre - xcur)
                dblk = (fblk - fcur) / (xblk - xcur)
                stry = -fcur * (fblk * dblk - fpre * dpre) / (dblk * dpre * (fblk - fpre))
            if 2.0 * abs(stry) < min(abs(spre), 3.0 * abs(sbis) - delta):
                spre = scur
                scur = stry
            else:
                spre = sbis
                scur = sbis
        else:
            spre = sbis
            scur = sbis
        xpre = xcur
        fpre = fcur
        if abs(scur) > delta:
            xcur += scur
        elif sbis > 0.0:
            xcur += delta
        else:
            xcur -= delta
        fcur = _residual(xcur, m, d, cum)
    return xcur, False


@numba.njit(cache=True, error_model="numpy", fastmath={"contract", "arcp", "reassoc", "nsz"})
def _solve_log_gamma(s0, step, m, d, cum):
    """Bracket the root of zeta1* = zeta2* in s = ln(gamma) around s0, then Brent.

    zeta1* - zeta2* -> -inf as gamma -> 0 and +inf as gamma -> inf, so the outward
    search (doubling steps) always terminates for physical inputs.
    """
    f0 = _residual(s0, m, d, cum)
    if f0 == 0.0:
        return s0, True
    direction = -1.0 if f0 > 0.0 else 1.0
    a = s0
    fa = f0
    h = step
    for _ in range(60):
        b = a + direction * h
        fb = _residual(b, m, d, cum)
        if not math.isfinite(fb):
            return math.nan, False
        if (fb < 0.0) != (fa < 0.0) or fb == 0.0:
            if b < a:
                return _brent(b, a, fb, fa, m, d, cum)
            return _brent(a, b, fa, fb, m, d, cum)
        a = b
        fa = fb
        h *= 2.0
        if abs(a) > 200.0:
            break
    return math.nan, False


@numba.njit(cache=True, error_model="numpy", fastmath={"contract", "arcp", "reassoc", "nsz"})
def _residual_slope(g, m, d, cum):
    """:func:`_residual` at gamma = g and its derivative along gamma (one dual evaluation)."""
    gd = Dual(g, 0.0, 1.0)
    if not cum:
        f = temperature_ratio_condition(m, gd)
        return f.v, f.d2
    f = hcs_balance(m, gd, d, True).residual
    return f.v, f.d2


_NEWTON_MAXIT = 40
_NEWTON_MAXFACTOR = math.exp(2.0)  # largest step before there is a bracket: a factor e^2 in gamma
_GAMMA_RANGE = 1e87                # gamma outside [1/range, range] (|ln gamma| > 200): no root
_START_STEPTOL = 0.1      # the Maxwellian root as the start of the cumulant solve only: its error, ~ 0.1^2, is
                          # below the distance to the cumulant root (median 0.02, 10 % above 0.1 on the benchmark
                          # domain), so more digits of the start buy nothing
_ROOT_STEPTOL = 1e-8      # Newton: a step below this leaves an error ~ step^2 ~ 1e-16, removed by hcs_state_at_root
_SECANT_STEPTOL = 1e-9    # secant (order 1.6): a step of 1e-9 leaves an error ~ 1e-9 x previous step, ~ 1e-15


@stage
def _safeguarded(g, g_new, slope, f, lo, hi):
    """The next iterate of :func:`_solve_gamma`: ``g_new`` unless it
    leaves the bracket ``[lo, hi]`` or the slope is not positive (then the geometric midpoint of
    the bracket); before there is a bracket, at most a factor ``_NEWTON_MAXFACTOR`` from ``g``,
    towards the sign change when the slope is wrong (the residual goes from -inf to +inf)."""
    if lo > 0.0 and hi < math.inf:
        if not (slope > 0.0 and lo <= g_new <= hi):
            return math.sqrt(lo * hi)
        return g_new
    if slope > 0.0:
        return min(max(g_new, g / _NEWTON_MAXFACTOR), g * _NEWTON_MAXFACTOR)
    return g / _NEWTON_MAXFACTOR if f > 0.0 else g * _NEWTON_MAXFACTOR


@numba.njit(cache=True, error_model="numpy", fastmath={"contract", "arcp", "reassoc", "nsz"})
def _solve_gamma(g0, m, d, cum, steptol, secant):
    """Safeguarded Newton (``secant = False``) or secant iteration for the root gamma of
    zeta1* = zeta2*, from g0.

    Newton evaluates the residual and its derivative (dual numbers) at every iterate; the secant
    variant only at g0, then real evaluations (each about a third of the cost of a dual one)
    and the slope of the last two iterates (order 1.6) -- the cumulant solve, started next to
    the Maxwellian root.  Each iterate updates a bracket (the last gamma with a negative and
    with a positive residual); a step that leaves the bracket or has the wrong slope is replaced
    by the geometric midpoint of the bracket; before there is a bracket, steps change gamma by at
    most a factor e^2 (:func:`_safeguarded`).  Converged when a step is below ``steptol``
    relative to gamma: the error of the returned iterate is then of the order of the square of
    that step (Newton), or of that step times the previous one (secant), and
    :func:`hcs_state_at_root` takes it the rest of the way.  Without convergence in
    ``_NEWTON_MAXIT`` steps (``ok = False``) the caller falls back to bracketing and Brent's
    method in ln gamma (:func:`_solve_log_gamma`).  Returns ``(gamma, ok)``.
    """
    lo = 0.0        # last gamma with a negative residual
    hi = math.inf   # last gamma with a positive residual
    g = g0
    g_old = g0
    f_old = 0.0
    for it in range(_NEWTON_MAXIT):
        if secant and it > 0:
            f = _residual_gamma(g, m, d, cum)
            slope = (f - f_old) / (g - g_old)
        else:
            f, slope = _residual_slope(g, m, d, cum)
        if not (math.isfinite(f) and math.isfinite(slope)):
            return math.nan, False
        if f == 0.0:
            return g, True
        if f < 0.0:
            lo = g
        else:
            hi = g
        step = -f / slope
        if slope > 0.0 and abs(step) <= steptol * g:
            return g + step, True
        g_new = _safeguarded(g, g + step, slope, f, lo, hi)
        if g_new == g:
            return g, True
        if not (1.0 / _GAMMA_RANGE < g_new < _GAMMA_RANGE):
            return math.nan, False
        g_old = g
        f_old = f
        g = g_new
    return math.nan, False


_QUADRATIC_MAXIT = 12  # iterations of _maxwellian_root before the safeguarded Newton takes over (to a step of
                       # 1e-8: 10 at most on 4x10^5 benchmark points, 4.1 (d = 2) and 4.3 (d = 3) on average)


@stage
def _root_lane(mass_ratio, size_ratio, x1, alpha11, alpha22, alpha12, d):
    r"""The coefficients of one point for :func:`_root_iteration`:
    ``(s1, s2, a0, b0, c0, mu21, mu12, k)`` (:func:`maxwellian_condition_coefficients`,
    :math:`k = \sqrt2/[4(1+\alpha_{12})]`), from the inputs of the point."""
    m = mixture(mass_ratio, size_ratio, x1, alpha11, alpha22, alpha12, d)
    s1, s2, a0, b0, c0 = maxwellian_condition_coefficients(m)
    return s1, s2, a0, b0, c0, m.mu21, m.mu12, 1.4142135623730951 / (4.0 * (1.0 + m.alpha12))


@stage
def _root_iteration(s1, s2, a0, b0, c0, mu21, mu12, k, steptol, bb, cc, g_prev, active, g, ok):
    r"""One iteration of :func:`_maxwellian_root` from the state ``(bb, cc, g_prev, active, g, ok)``
    (the quadratic's coefficients :math:`a_0 + S - S'g` and :math:`c_0 + S'`, the last iterate,
    whether the iteration goes on, the root and whether it was found); returns the next state.

    Branch-free (every quantity is computed, the state is kept by selection once ``active`` is
    False), so that a block of points runs it in vector instructions and each point gets the
    same result whatever its neighbours and its place in the block.
    """
    q = math.sqrt(bb * bb - 4.0 * cc * b0)
    g_new = (q - bb) / (2.0 * cc) if bb <= 0.0 else -2.0 * b0 / (bb + q)
    good = (cc > 0.0) & (0.0 < g_new) & (g_new < math.inf)
    conv = abs(g_new - g_prev) <= steptol * g_new
    found = active & good & conv
    cont = active & good & (not conv)
    y = math.sqrt(mu21 * g_new)
    r2 = mu21 * g_new + mu12
    kr = k / math.sqrt(r2)
    sy = s1 * y - s2
    slope = 0.5 * kr * mu21 * (s1 / y - sy / r2)
    return ((a0 + kr * sy - slope * g_new) if cont else bb, (c0 + slope) if cont else cc,
            g_new if cont else g_prev, cont, g_new if found else g, ok | found)


@numba.njit(cache=True, error_model="numpy")  # IEEE arithmetic, as maxwellian_root_block
def _maxwellian_root(m, d, steptol):
    r"""The root of the Maxwellian condition :math:`G(\gamma) = 0`
    (:func:`~granmix.theory.hcs.temperature_ratio_condition`) by Newton's method on its
    self-collision part only: ``(gamma, ok)``.

    With :func:`~granmix.theory.hcs.maxwellian_condition_coefficients`,
    :math:`F(\gamma) = \gamma G(\gamma)/[4(1+\alpha_{12})\sqrt{\mu_{21}\gamma+\mu_{12}}]
    = c_0\gamma^2 + a_0\gamma + b_0 + \gamma S(\gamma)` has the roots of :math:`G`, with the self part

    .. math::

        S(\gamma) = k\,\frac{s_1y - s_2}{r},\qquad
        S'(\gamma) = \frac{k\mu_{21}}{2r}\Big(\frac{s_1}{y} - \frac{s_1y - s_2}{r^2}\Big),\qquad
        y = \sqrt{\mu_{21}\gamma},\ r = \sqrt{\mu_{21}\gamma + \mu_{12}},\ k = \frac{\sqrt2}{4(1+\alpha_{12})}.

    The start is the root with :math:`S = 0` (exact when :math:`\alpha_{11} = \alpha_{22} = 1`);
    each iteration replaces :math:`S` by its tangent at the current :math:`g`,
    :math:`S(g) + S'(g)(\gamma - g)`, and takes the positive root of the quadratic
    :math:`(c_0 + S')\gamma^2 + (a_0 + S - S'g)\gamma + b_0` (one exists where
    :math:`c_0 + S' > 0`, since :math:`b_0 < 0`), in its cancellation-free form.  Convergence is
    quadratic, like Newton on :math:`G`, but only the bounded, slowly varying :math:`S` is
    linearised: 4.3 iterations on average to a step of 1e-8 on the benchmark domain (d = 3), each
    with real arithmetic only (Newton on :math:`G` in dual numbers from a fixed-point start: 4.1
    iterations and about 16 ns more per point, measured alone).  Converged when a step is below ``steptol`` relative to
    :math:`\gamma` (the error is then of the order of the square of that step);
    ``ok = False`` (the caller falls back to :func:`_solve_gamma`) when :math:`c_0 + S' \le 0`,
    an iterate is not finite and positive, or after ``_QUADRATIC_MAXIT`` iterations.

    One iteration is :func:`_root_iteration`, written without branches so that the batch
    kernel runs it for a block of points at once (:func:`maxwellian_root_block`, vector
    instructions across the points); this is the same iteration for one point, in IEEE
    arithmetic as there.  The coefficients are recomputed from the inputs in ``m`` (its
    ``mass_ratio, size_ratio, x1, alpha_ij``; ``m`` must be ``mixture(..., d)`` of the same
    dimension ``d``).
    """
    s1, s2, a0, b0, c0, mu21, mu12, k = _root_lane(m.mass_ratio, m.size_ratio, m.x1, m.alpha11, m.alpha22,
                                                   m.alpha12, d)
    bb = a0
    cc = c0
    g_prev = 0.0
    active = True
    g = math.nan
    ok = False
    for _ in range(_QUADRATIC_MAXIT + 1):
        bb, cc, g_prev, active, g, ok = _root_iteration(s1, s2, a0, b0, c0, mu21, mu12, k, steptol, bb, cc, g_prev,
                                                        active, g, ok)
        if not active:
            break
    return g, ok


#: points per block of :func:`maxwellian_root_block` in the batch kernel
ROOT_BLOCK = 32
#: rows of the lane array of :func:`maxwellian_root_block`
ROOT_LANE_ROWS = 14


@numba.njit(cache=True, error_model="numpy")  # IEEE arithmetic: vector lanes round as scalar code
def maxwellian_root_block(columns, valid, start, stop, d, steptol, lanes):
    r""":func:`_maxwellian_root` for the points ``start .. start + ROOT_BLOCK - 1`` of a batch at
    once, in vector instructions across the points.

    ``columns`` are the input arrays of the batch (:data:`granmix.kernel.INPUTS` order),
    ``valid`` their flags; the block holds the points ``start`` to ``min(stop, start +
    ROOT_BLOCK) - 1``; points that are not valid are skipped (root NaN, not found).  On return
    ``lanes[12, j]`` (``lanes``: ``ROOT_LANE_ROWS`` rows and at least ``min(stop - start,
    ROOT_BLOCK)`` columns; not checked: the batch loop allocates it) holds the root of point
    ``start + j`` and ``lanes[13, j]`` 1.0 where it was found (else 0.0); rows 0-11 are work
    space.  Every point goes through the same iteration (:func:`_root_iteration`) as in
    :func:`_maxwellian_root`; a point's iteration stops when it converges, the block when
    every point has.  The iteration is compiled with IEEE arithmetic (no fast-math flags: no
    contraction, no reassociation), so a vector lane and the scalar remainder of the loop
    round every operation alike; the coefficients are computed point by point by the same
    scalar code.  So a point's root is the same bits whatever its neighbours, its place in
    the block or the size of the block (threads and dask chunks cut a batch anywhere).  It
    equals the root of :func:`_maxwellian_root` to rounding (a few ulp: the two are compiled
    separately, and the bits of the shared formula functions of the coefficients depend on
    what the process compiled before; ``docs/performance.md``).
    """
    s1 = lanes[0]
    s2 = lanes[1]
    a0 = lanes[2]
    b0 = lanes[3]
    c0 = lanes[4]
    mu21 = lanes[5]
    mu12 = lanes[6]
    k = lanes[7]
    bb = lanes[8]
    cc = lanes[9]
    g_prev = lanes[10]
    active = lanes[11]
    g = lanes[12]
    ok = lanes[13]
    n = min(stop - start, ROOT_BLOCK)
    for j in range(n):
        i = start + j
        if valid[i]:
            c = _root_lane(columns[0][i], columns[1][i], columns[2][i], columns[3][i], columns[4][i], columns[5][i],
                           d)
            for r in range(8):
                lanes[r, j] = c[r]
        else:  # c0 < 0 ends the iteration at once (not found)
            for r in range(8):
                lanes[r, j] = 1.0
            c0[j] = -1.0
    for j in range(n):
        bb[j] = a0[j]
        cc[j] = c0[j]
        g_prev[j] = 0.0
        active[j] = 1.0
        g[j] = math.nan
        ok[j] = 0.0
    for _ in range(_QUADRATIC_MAXIT + 1):
        count = 0
        for j in range(n):
            b_, c_, gp, act, gj, okj = _root_iteration(s1[j], s2[j], a0[j], b0[j], c0[j], mu21[j], mu12[j], k[j],
                                                       steptol, bb[j], cc[j], g_prev[j], active[j] != 0.0, g[j],
                                                       ok[j] != 0.0)
            bb[j] = b_
            cc[j] = c_
            g_prev[j] = gp
            active[j] = 1.0 if act else 0.0
            g[j] = gj
            ok[j] = 1.0 if okj else 0.0
            count += 1 if act else 0
        if count == 0:
            break


# ---------------------------------------------------------------------------------------
# stages
# ---------------------------------------------------------------------------------------


@stage
def hcs_state(m, gamma, d, hcs_order, equipartition):
    r"""The :class:`HCSState` at a given temperature ratio (exact derivatives by dual numbers).

    ``gamma`` is the root of :math:`\zeta_1^* = \zeta_2^*` (or 1 with ``equipartition``);
    with ``equipartition`` the cooling rate is :math:`x_1\zeta_1^* + x_2\zeta_2^*` and
    :math:`d\gamma/dx_1 = 0`.  ``hcs_order`` 0: Maxwellian HCS, 1: cumulants to first order.
    One evaluation with :class:`~granmix._dual.Dual` arguments ``x1 + e1``, ``gamma + e2``
    gives every partial derivative along :math:`x_1` and :math:`\gamma`.
    """
    b = hcs_balance(with_x1(m, Dual(m.x1, 1.0, 0.0)), Dual(gamma, 0.0, 1.0), d, hcs_order >= 1)
    return _hcs_record(b, gamma, m.x1, m.x2, equipartition, 0.0)


@stage
def hcs_state_at_root(m, gamma, d, hcs_order):
    r""":func:`hcs_state` at the root of :math:`\zeta_1^* = \zeta_2^*` next to ``gamma``.

    ``gamma`` comes from a converged iteration (within about 1e-15 of the root): the dual
    evaluation at ``gamma`` gives the Newton correction
    :math:`\delta = -(\zeta_1^*-\zeta_2^*)/\partial_\gamma(\zeta_1^*-\zeta_2^*)`, and every
    value is moved to :math:`\gamma + \delta` to first order (error :math:`O(\delta^2)`); the
    derivative fields are those at ``gamma`` (relative error :math:`O(\delta)`).  Where
    :math:`|\delta| > 10^{-13}\gamma` the evaluation is repeated at :math:`\gamma + \delta`.
    One dual evaluation instead of the last Newton iteration and :func:`hcs_state`.
    """
    mx = with_x1(m, Dual(m.x1, 1.0, 0.0))
    cum = hcs_order >= 1
    b = hcs_balance(mx, Dual(gamma, 0.0, 1.0), d, cum)
    shift = 0.0
    for _ in range(4):
        f = b.zeta1 - b.zeta2
        shift = -f.v / f.d2
        if not (math.isfinite(shift) and gamma + shift > 0.0):
            shift = 0.0
            break
        if abs(shift) <= 1e-13 * gamma:
            break
        gamma += shift
        shift = 0.0
        b = hcs_balance(mx, Dual(gamma, 0.0, 1.0), d, cum)
    return _hcs_record(b, gamma, m.x1, m.x2, False, shift)


@stage
def _hcs_record(b, gamma, x1, x2, equipartition, shift):
    """The :class:`HCSState` from the dual :class:`~granmix.theory.hcs.HCSBalance` ``b`` at
    ``gamma`` (directions x1, gamma), the values moved by ``shift`` in gamma to first order."""
    z1 = b.zeta1
    z2 = b.zeta2
    if equipartition:
        dgamma = 0.0
        zeta = x1 * z1.v + x2 * z2.v
        dzeta = (z1.v - z2.v) + (x1 * z1.d1 + x2 * z2.d1)
        dg1 = b.gamma1.d1
        dg2 = b.gamma2.d1
        dc1 = b.c1.d1
        dc2 = b.c2.d1
    else:
        dgamma = -(z1.d1 - z2.d1) / (z1.d2 - z2.d2)
        zeta = z1.v + shift * z1.d2
        dzeta = z1.d1 + dgamma * z1.d2
        dg1 = b.gamma1.d1 + dgamma * b.gamma1.d2
        dg2 = b.gamma2.d1 + dgamma * b.gamma2.d2
        dc1 = b.c1.d1 + dgamma * b.c1.d2
        dc2 = b.c2.d1 + dgamma * b.c2.d2
    return HCSState(gamma + shift, b.gamma1.v + shift * b.gamma1.d2, b.gamma2.v + shift * b.gamma2.d2, zeta,
                    b.c1.v + shift * b.c1.d2, b.c2.v + shift * b.c2.d2, dgamma, dg1, dg2, dzeta,
                    dc1, dc2, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0)


@numba.njit(cache=True)
def maxwellian_root_steptol(hcs_order):
    """The step tolerance of the Maxwellian root (:func:`_maxwellian_root`) in GMD06's HCS of
    ``hcs_order``: to a step of 1e-8 where it is the root, 0.1 where the cumulant root follows."""
    if hcs_order >= 1:
        return _START_STEPTOL
    return _ROOT_STEPTOL


@stage
def gmd06_hcs_stage(m, d, hcs_order, equipartition):
    r"""GMD06's homogeneous cooling state (``hcs_order`` 0 or 1, linear closure):
    ``(HCSState, status)``.

    Solves :math:`\zeta_1^* = \zeta_2^*` for :math:`\gamma` (Maxwellian root first, then
    with the cumulants solved at each trial :math:`\gamma`), unless ``equipartition`` or all
    :math:`\alpha_{ij} = 1` (the elastic HCS is equilibrium exactly: :math:`\gamma = 1`,
    :math:`\zeta^* = 0`).  Flags only ``gamma_unsolved`` (all fields NaN); the other HCS flags
    are :func:`hcs_flags`.
    """
    g0, ok0 = maxwellian_start(m, d, hcs_order, equipartition)
    return gmd06_hcs_from_root(m, d, hcs_order, equipartition, g0, ok0)


@stage
def maxwellian_start(m, d, hcs_order, equipartition):
    r"""``(g0, ok0)`` of :func:`gmd06_hcs_from_root` for one point: the Maxwellian root
    (:func:`_maxwellian_root`, tolerance :func:`maxwellian_root_steptol`), or ``(1.0, True)``
    (not used) at ``equipartition`` or where every :math:`\alpha_{ij} = 1`."""
    g0, ok0 = 1.0, True
    if not (equipartition or (m.alpha11 == 1.0 and m.alpha22 == 1.0 and m.alpha12 == 1.0)):
        g0, ok0 = _maxwellian_root(m, d, maxwellian_root_steptol(hcs_order))
    return g0, ok0


@numba.njit(cache=True, error_model="numpy", fastmath={"contract", "arcp", "reassoc", "nsz"})
def gmd06_hcs_from_root(m, d, hcs_order, equipartition, g0, ok0):
    """:func:`gmd06_hcs_stage` from the result ``(g0, ok0)`` of :func:`_maxwellian_root` with
    the tolerance :func:`maxwellian_root_steptol` (the batch kernel computes it for a block of
    points at once: :func:`maxwellian_root_block`); ``g0, ok0`` are not used at
    ``equipartition`` or where every :math:`\alpha_{ij} = 1`."""
    cum = hcs_order >= 1
    elastic = m.alpha11 == 1.0 and m.alpha22 == 1.0 and m.alpha12 == 1.0
    gamma = 1.0
    if not (equipartition or elastic):
        steptol = maxwellian_root_steptol(hcs_order)
        gamma, ok = g0, ok0
        if not ok:
            gamma, ok = _solve_gamma(1.0, m, d, False, steptol, False)
        if not ok:
            s, ok = _solve_log_gamma(0.0, 0.25, m, d, False)
            gamma = math.exp(s)
        if ok and cum:
            g_max = gamma
            gamma, ok = _solve_gamma(g_max, m, d, True, _SECANT_STEPTOL, True)
            if not ok:
                s, ok = _solve_log_gamma(math.log(g_max), 0.02, m, d, True)
                gamma = math.exp(s)
        if not ok or not math.isfinite(gamma):
            return _nan_hcs(), st.GAMMA_UNSOLVED
    if equipartition or elastic:
        h = hcs_state(m, 1.0, d, hcs_order, equipartition)
    else:
        h = hcs_state_at_root(m, gamma, d, hcs_order)
    if elastic:  # remove the O(1e-17) round-off of the cooling rate and its derivative
        h = HCSState(h.gamma, h.gamma1, h.gamma2, 0.0, h.c1, h.c2, h.dgamma, h.dgamma1, h.dgamma2, 0.0,
                     h.dc1, h.dc2, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0)
    return h, 0


@stage
def hcs_flags(h, d, hcs_order):
    """``distribution_negative`` (the negative part of a truncated distribution holds more than
    1e-4 of the particles of its species, :func:`granmix.theory.sonine.hcs.negative_fraction`)
    and ``hcs_untrusted`` (a Sonine coefficient :math:`|a_{k,i}| > 0.5`)."""
    status = 0
    if hcs_order == 1:  # first Sonine (GMD06): a_2 = c/2 only, decided without arrays
        for a2 in (0.5 * h.c1, 0.5 * h.c2):
            if _negative_part_exceeds_k1(d, a2):
                status |= st.DISTRIBUTION_NEGATIVE
            if not abs(a2) <= SONINE_COEFFICIENT_MAX:
                status |= st.HCS_UNTRUSTED
    elif hcs_order >= 2:
        a = _coefficients(h, hcs_order)
        for i in range(2):
            if negative_fraction(d, a[i], hcs_order) > NEGATIVE_FRACTION_TOL:
                status |= st.DISTRIBUTION_NEGATIVE
            for k in range(2, hcs_order + 2):
                if not abs(a[i, k]) <= SONINE_COEFFICIENT_MAX:
                    status |= st.HCS_UNTRUSTED
    return status


_SQRT_PI = 1.7724538509055159
_CLEAR_MARGIN = 0.1  # closed form trusted when at least 10 % away from the threshold


@jitable
def _incomplete_gammas(alpha, r):
    """(Gamma(alpha+1, r), Gamma(alpha+2, r), Gamma(alpha+3, r)) for alpha = 0 or 1/2, r >= 0
    (upper incomplete gamma functions; recurrence Gamma(s+1, r) = s Gamma(s, r) + r^s e^-r)."""
    e = math.exp(-r)
    if alpha == 0.0:
        g0 = e
        g1 = g0 + r * e
        g2 = 2.0 * g1 + r * r * e
    else:
        sr = math.sqrt(r)
        g0 = sr * e + 0.5 * _SQRT_PI * math.erfc(sr)
        g1 = 1.5 * g0 + r * sr * e
        g2 = 2.5 * g1 + r * r * sr * e
    return g0, g1, g2


@jitable
def _negative_fraction_k1(d, a2):
    r"""Closed form of :func:`~granmix.theory.sonine.hcs.negative_fraction` for ``K = 1``:
    ``(fraction, clear)``.

    :math:`\Pi(y) = 1 + a_2L_2^{(\alpha)}(y) = \tfrac{a_2}{2}[(y-c)^2 - D]`, with
    :math:`\alpha = d/2 - 1`, :math:`c = \alpha + 2`, :math:`D = c - 2/a_2`: its negative part
    lies between or outside the roots :math:`c \pm \sqrt D`, and the fraction of particles in
    it is a combination of upper incomplete gamma functions.  ``clear`` is ``False`` where the
    grid scan of ``negative_fraction`` could miss a negative interval (one narrower than its
    grid step, 0.5, for ``a_2 > 0``) or the dimension is not 2 or 3; the caller then uses the
    scan.
    """
    if not (d == 3.0 or d == 2.0):
        return math.nan, False
    if a2 == 0.0:
        return 0.0, True
    alpha = 0.5 * d - 1.0
    c = alpha + 2.0
    D = c - 2.0 / a2
    if not D > 0.0:  # a2 > 0 and Pi >= 0 everywhere
        return 0.0, True
    sq = math.sqrt(D)
    r1 = c - sq
    r2 = c + sq
    q0 = c * c - D
    norm = 1.0 if alpha == 0.0 else 0.5 * _SQRT_PI  # Gamma(alpha + 1)
    g0a, g1a, g2a = _incomplete_gammas(alpha, max(r1, 0.0))
    g0b, g1b, g2b = _incomplete_gammas(alpha, r2)
    if a2 > 0.0:  # negative between the roots (both in (0, c + sqrt(c)))
        if 2.0 * sq < 1.0:
            return math.nan, False
        total = (g2a - g2b) - 2.0 * c * (g1a - g1b) + q0 * (g0a - g0b)
        return -0.5 * a2 * total / norm, True
    # a2 < 0: negative beyond r2 and, if r1 > 0, below r1
    total = g2b - 2.0 * c * g1b + q0 * g0b
    if r1 > 0.0:
        h0, h1, h2 = _incomplete_gammas(alpha, 0.0)
        total += (h2 - g2a) - 2.0 * c * (h1 - g1a) + q0 * (h0 - g0a)
    return -0.5 * a2 * total / norm, True


def _clear_negative_bounds(d):
    """``(a_below, a_above)`` for ``K = 1``, ``a_2 < 0``: the fraction of
    :func:`_negative_fraction_k1` is below ``(1 - _CLEAR_MARGIN) NEGATIVE_FRACTION_TOL`` for
    ``a_below < a_2 < 0`` and above ``(1 + _CLEAR_MARGIN) NEGATIVE_FRACTION_TOL`` for
    ``a_2 < a_above`` (it grows monotonically with :math:`|a_2|`: the negative tail starts at
    :math:`y = c + \\sqrt{c + 2/|a_2|}` and deepens; a test checks it).  Bisection on the closed
    form, each bound kept on its safe side of the bracket; computed once at import."""
    bounds = []
    for target, safe_side in ((1.0 - _CLEAR_MARGIN, "zero"), (1.0 + _CLEAR_MARGIN, "far")):
        lo, hi = -0.6, -1e-6  # fraction(lo) > target tol > fraction(hi) for d = 2, 3
        for _ in range(80):
            mid = 0.5 * (lo + hi)
            if _negative_fraction_k1(d, mid)[0] > target * NEGATIVE_FRACTION_TOL:
                lo = mid
            else:
                hi = mid
        bounds.append(hi if safe_side == "zero" else lo)
    return bounds[0], bounds[1]


@stage
def _negative_part_exceeds_k1(d, a2):
    """``negative_fraction(d, [1, 0, a2], 1) > NEGATIVE_FRACTION_TOL``: from the bounds of
    :func:`_clear_negative_bounds` or the closed form (:func:`_negative_fraction_k1`) where they
    are unambiguous, else by the scan itself."""
    if a2 < 0.0 and (d == 3.0 or d == 2.0):
        below, above = _CLEAR_NEGATIVE_3 if d == 3.0 else _CLEAR_NEGATIVE_2
        if a2 > below:
            return False
        if a2 < above:
            return True
    v, clear = _negative_fraction_k1(d, a2)
    if clear and abs(v - NEGATIVE_FRACTION_TOL) > _CLEAR_MARGIN * NEGATIVE_FRACTION_TOL:
        return v > NEGATIVE_FRACTION_TOL
    a = np.zeros(3)
    a[0] = 1.0
    a[2] = a2
    return negative_fraction(d, a, 1) > NEGATIVE_FRACTION_TOL


_CLEAR_NEGATIVE_3 = _clear_negative_bounds(3.0)
_CLEAR_NEGATIVE_2 = _clear_negative_bounds(2.0)


@stage
def hcs_stage(m, d, hcs_order, closure, equipartition):
    r"""Stage 1, the homogeneous cooling state: ``(HCSState, status)``.

    GMD06's HCS (:func:`gmd06_hcs_stage`) for ``hcs_order <= 1`` with the linear closure;
    any other order or closure: the Sonine HCS of :mod:`granmix.theory.sonine.hcs`, started
    from GMD06's first-Sonine root (:func:`_sonine_hcs`).  Flags ``gamma_unsolved`` (all
    fields NaN; with ``hcs_untrusted`` when the order-``K`` equations have no root), and
    those of :func:`hcs_flags`.
    """
    g0, ok0 = maxwellian_start(m, d, min(hcs_order, 1), equipartition)
    return hcs_stage_from_root(m, d, hcs_order, closure, equipartition, g0, ok0)


@stage
def hcs_stage_from_root(m, d, hcs_order, closure, equipartition, g0, ok0):
    """:func:`hcs_stage` from the Maxwellian root ``(g0, ok0)`` of :func:`maxwellian_start`
    (or of :func:`maxwellian_root_block`, as in the batch loop: :func:`granmix.kernel.stages`)."""
    h, status = gmd06_hcs_from_root(m, d, min(hcs_order, 1), equipartition, g0, ok0)
    if status & st.GAMMA_UNSOLVED:
        return h, status
    elastic = m.alpha11 == 1.0 and m.alpha22 == 1.0 and m.alpha12 == 1.0
    if not elastic and (hcs_order >= 2 or (hcs_order == 1 and closure != 0)):
        h, ok = _sonine_hcs(m, h, d, hcs_order, closure)
        if not ok:
            return _nan_hcs(), st.GAMMA_UNSOLVED | st.HCS_UNTRUSTED
    return h, hcs_flags(h, d, hcs_order)


@jitable
def _nan_hcs():
    n = _NAN
    return HCSState(n, n, n, n, n, n, n, n, n, n, n, n, n, n, n, n, n, n, n, n, n, n, n, n)


@stage
def _coefficients(h, K):
    """Sonine coefficients of both species, ``a[i, k]`` for ``k <= max(K, 1) + 1`` (``a[:, 0] = 1``)."""
    a = np.zeros((2, max(K, 1) + 2))
    a[:, 0] = 1.0
    a[0, 2] = 0.5 * h.c1
    a[1, 2] = 0.5 * h.c2
    if K >= 2:
        a[0, 3] = h.a3_1
        a[1, 3] = h.a3_2
    if K >= 3:
        a[0, 4] = h.a4_1
        a[1, 4] = h.a4_2
    if K >= 4:
        a[0, 5] = h.a5_1
        a[1, 5] = h.a5_2
    return a


@stage
def _derivatives(h, K):
    """x1-derivatives of :func:`_coefficients`."""
    da = np.zeros((2, max(K, 1) + 2))
    da[0, 2] = 0.5 * h.dc1
    da[1, 2] = 0.5 * h.dc2
    if K >= 2:
        da[0, 3] = h.da3_1
        da[1, 3] = h.da3_2
    if K >= 3:
        da[0, 4] = h.da4_1
        da[1, 4] = h.da4_2
    if K >= 4:
        da[0, 5] = h.da5_1
        da[1, 5] = h.da5_2
    return da


@stage
def _sonine_hcs(m, h1, d, K, closure):
    """The HCS of order ``K`` with the given closure, started from GMD06's first-Sonine root
    ``h1``: ``(HCSState, converged)``."""
    a0 = np.zeros((2, K + 2))
    a0[:, 0] = 1.0
    a0[0, 2] = 0.5 * h1.c1
    a0[1, 2] = 0.5 * h1.c2
    out = np.zeros(10)
    a = np.zeros((2, K + 2))
    da = np.zeros((2, K + 2))
    solve_hcs_order(d, K, closure, m.x1, m.mu12, m.mu21, m.s11, m.s22, m.alpha11, m.alpha22, m.alpha12,
                    math.log(h1.gamma), a0, out, a, da)
    hi = np.zeros((2, 3))
    dhi = np.zeros((2, 3))
    for i in range(2):
        for k in range(3, min(K + 2, 6)):
            hi[i, k - 3] = a[i, k]
            dhi[i, k - 3] = da[i, k]
    h = HCSState(out[0], out[1], out[2], out[3], 2.0 * a[0, 2], 2.0 * a[1, 2], out[5], out[6], out[7], out[4],
                 2.0 * da[0, 2], 2.0 * da[1, 2], hi[0, 0], hi[1, 0], hi[0, 1], hi[1, 1], hi[0, 2], hi[1, 2],
                 dhi[0, 0], dhi[1, 0], dhi[0, 1], dhi[1, 1], dhi[0, 2], dhi[1, 2])
    return h, out[8] == 1.0 and math.isfinite(out[0])


@stage
def collision_stage(m, h, d):
    """Stage 2 (GMD06 scheme): the reduced collision frequencies, :class:`~granmix.theory.records.CollisionFrequencies`
    (:func:`~granmix.theory.collision.collision_frequencies`: the pair functions of
    :mod:`granmix.theory.collision` with shared roots)."""
    return collision_frequencies(m, h.gamma, h.c1, h.c2, d)


@stage
def mass_flux_stage(m, h, col):
    """Stage 3 (GMD06 scheme): first-Sonine mass flux, ``(MassFlux, status)``; flags
    ``diffusion_singular``."""
    nu = col.nu_star
    zeta = h.zeta
    status = 0
    if nu - 1.5 * zeta + zeta * zeta / (2.0 * nu) <= 0.0 or nu - 0.5 * zeta <= 0.0:
        status |= st.DIFFUSION_SINGULAR
    dps = pressure_diffusion_reduced(m.x1, h.gamma1, m.mass_ratio, zeta, nu)
    dprs = thermal_diffusion_reduced(zeta, nu, dps)
    ds = mutual_diffusion_reduced(h.gamma1 + m.x1 * h.dgamma1, h.dzeta, zeta, nu, dps)
    return MassFlux(nu, ds, dps, dprs), status


@stage
def heat_flux_stage(m, h, col, mf, d):
    """Stage 4 (GMD06 scheme): second-Sonine heat flux, ``(HeatFlux, status)``; flags
    ``heat_singular``."""
    zeta = h.zeta
    y = heat_flux_sources(m, h, mf, col.tau12, col.tau21)
    x = heat_flux_solve(SpeciesMatrix(col.nu11, col.nu12, col.nu21, col.nu22), zeta, h.dzeta, y)
    status = 0
    if x.delta_a <= 0.0 or x.delta_b <= 0.0 or (col.nu11 - 1.5 * zeta) <= 0.0 or (col.nu22 - 1.5 * zeta) <= 0.0:
        status |= st.HEAT_SINGULAR
    return HeatFlux(y.y1, y.y2, y.y3, y.y4, y.y5, y.y6, x.d1, x.d2, x.l1, x.l2, x.lam1, x.lam2, x.delta_a, x.delta_b,
                    heat_flux_combination(m, h, x.d1, x.d2, mf.D_star, d),
                    heat_flux_combination(m, h, x.l1, x.l2, mf.Dp_star, d),
                    heat_flux_combination(m, h, x.lam1, x.lam2, mf.Dprime_star, d)), status


@stage
def viscosity_stage(m, h, col):
    """Stage 5 (GMD06 scheme): first-Sonine shear viscosity, ``(Viscosity, status)``; flags
    ``viscosity_singular``."""
    zeta = h.zeta
    lam11 = col.lam11
    lam22 = col.lam22
    den = zeta * zeta - 2.0 * zeta * (lam11 + lam22) + 4.0 * (lam11 * lam22 - col.lam12 * col.lam21)
    status = 0
    if den <= 0.0 or (lam11 - 0.5 * zeta) <= 0.0 or (lam22 - 0.5 * zeta) <= 0.0:
        status |= st.VISCOSITY_SINGULAR
    eta = shear_viscosity_reduced(m, h, SpeciesMatrix(lam11, col.lam12, col.lam21, lam22))
    return Viscosity(eta, den), status


@stage
def gmd06_transport(m, h, d):
    """The GMD06 scheme (stages 2-5): ``(GMD06Details, Transport, status)``."""
    col = collision_stage(m, h, d)
    mf, s_mass = mass_flux_stage(m, h, col)
    hf, s_heat = heat_flux_stage(m, h, col, mf, d)
    vi, s_visc = viscosity_stage(m, h, col)
    t = Transport(mf.nu_star, mf.D_star, mf.Dp_star, mf.Dprime_star, hf.Dpp_k, hf.L_k, hf.lambda_k, vi.eta_k)
    return GMD06Details(col, mf, hf, vi), t, s_mass | s_heat | s_visc


@stage
def transport_stage(m, h, d, sonine, hcs_order, closure, cf, ws):
    """The Chapman–Enskog solution: ``(Transport, status)``.

    ``sonine`` is the kernel code of :attr:`granmix.models.Approximation.sonine_order`:
    0 = the GMD06 scheme.  With GMD06's HCS (``hcs_order <= 1``, linear closure) the GMD06
    scheme is evaluated from its closed forms (:func:`gmd06_transport`); every other case is
    solved by :func:`granmix.theory.sonine.transport.solve_transport` (the GMD06 truncation
    for ``sonine = 0``, the consistent order ``N`` otherwise) with the reference distributions
    of the HCS record.  ``cf`` (closed-form table) and ``ws`` (work arrays) come from
    :meth:`granmix.models.Approximation.solver_orders` (see :mod:`granmix.kernel`).
    """
    if uses_gmd06_closed_forms(sonine, hcs_order, closure):
        details, t, status = gmd06_transport(m, h, d)
        return t, status
    return sonine_transport(m, h, d, sonine, hcs_order, cf, ws)


@stage
def uses_gmd06_closed_forms(sonine, hcs_order, closure):
    """True where :func:`transport_stage` evaluates the GMD06 closed forms
    (:func:`gmd06_transport`): the GMD06 scheme (``sonine = 0``) with GMD06's HCS
    (``hcs_order <= 1``, linear closure)."""
    return (sonine == 0) & (hcs_order <= 1) & (closure == 0)  # no short circuit: inlined without phi nodes


@stage
def sonine_transport(m, h, d, sonine, hcs_order, cf, ws):
    """:class:`Transport` and status flags from the Sonine solver (see :func:`transport_stage`)."""
    M = 0 if hcs_order == 0 else hcs_order + 1
    a = _coefficients(h, hcs_order)
    da = _derivatives(h, hcs_order)
    aref = np.ascontiguousarray(a[:, : M + 1])
    daref = np.ascontiguousarray(da[:, : M + 1])
    scheme = SCHEME_GMD06 if sonine == 0 else SCHEME_ORDER
    nc = 2 if sonine == 0 else sonine
    out = np.empty(len(TRANSPORT_OUTPUTS))
    solve_transport(d, nc, scheme, M, m.x1, m.mass_ratio, m.mu12, m.mu21, m.s11, m.s22, m.alpha11,
                    m.alpha22, m.alpha12, h.gamma1, h.gamma2, h.zeta, h.dzeta, h.dgamma1, h.dgamma2,
                    aref, daref, cf, ws, out)
    status = 0
    if out[7] != 0.0:
        status |= st.DIFFUSION_SINGULAR
    if out[8] != 0.0:
        status |= st.DIFFUSION_SINGULAR | st.HEAT_SINGULAR
    if out[9] != 0.0:
        status |= st.VISCOSITY_SINGULAR
    return Transport(out[10], out[0], out[1], out[2], out[3], out[4], out[5], out[6]), status


@stage
def reduced_stage(m, h, t, d):
    """Derived coefficients in reduced form, ``(Reduced, status)`` (no units involved).

    Flags ``D_nonpositive``, ``kappa_nonpositive``, ``lambda_nonpositive``,
    ``eta_nonpositive`` (the unit factors are positive).
    """
    mu12 = m.mu12
    mu21 = m.mu21
    kappa_k = thermal_conductivity_reduced(t.lambda_k, t.Dpp_k, t.Dprime_star, t.D_star)
    lp_k = pressure_heat_coefficient_reduced(t.L_k, t.Dpp_k, t.Dp_star, t.D_star)
    status = 0
    if t.D_star <= 0.0:
        status |= st.D_NONPOSITIVE
    if kappa_k <= 0.0:
        status |= st.KAPPA_NONPOSITIVE
    if t.lambda_k <= 0.0:
        status |= st.LAMBDA_NONPOSITIVE
    if t.eta_k <= 0.0:
        status |= st.ETA_NONPOSITIVE
    return Reduced(
        heat_coefficient_star(mu12, mu21, t.Dpp_k),
        heat_coefficient_star(mu12, mu21, t.L_k),
        heat_coefficient_star(mu12, mu21, t.lambda_k),
        shear_viscosity_star(m.mass_ratio, m.x1, t.eta_k),
        kappa_k,
        dufour_coefficient_reduced(m.mass_ratio, m.x1, t.Dpp_k, t.D_star, d),
        lp_k,
        -2.0 / (d + 2.0) * lp_k,
        kappa_k + lp_k,
    ), status


@stage
def dimensional_stage(m, u, t, r, d):
    """Dimensional coefficients, :class:`Dimensional`: unit factor times reduced coefficient
    (:func:`granmix.theory.transport.coefficient_units`)."""
    f = coefficient_units(m, u, d)
    return Dimensional(f.D * t.D_star, f.Dp * t.Dp_star, f.Dp * t.Dprime_star, f.Dpp * t.Dpp_k, f.L * t.L_k,
                       f.lam * t.lambda_k, f.eta * t.eta_k, f.lam * r.kappa_k, f.L * r.Lp_k,
                       f.lam * r.kappa_bar_k)
