r"""The compiled stages of the theory: HCS → collision frequencies → mass flux → heat flux →
viscosity → reduced and dimensional coefficients, one state point at a time.

Each stage is a small function of records (:mod:`granmix.theory.records`) that the batch
kernel (:mod:`granmix.kernel`) chains; every formula lives in its physics module
(:mod:`granmix.theory.hcs`, :mod:`~granmix.theory.collision`, :mod:`~granmix.theory.transport`).
What is here is the control flow that cannot be branch-free (bracketing and Brent's method for
the temperature ratio, complex-step implicit differentiation for the :math:`x_1`-derivatives)
and the status flags.  The stages are ``jitable``: compiled when called from the kernel, plain
Python when called from Python (for inspection, benchmarks and the derivation tool).

Stage contract (``d`` float dimension, ``sonine`` int code with 0 = the GMD06 scheme,
``hcs_order`` int, ``equipartition`` bool -- explicit arguments, never globals):

* :func:`hcs_stage` ``(mixture, d, hcs_order, equipartition) -> (HCSState, status)``;
* :func:`transport_stage` ``(mixture, hcs, d, sonine) -> (Transport, status)``,
  for the GMD06 scheme :func:`gmd06_transport` = :func:`collision_stage` →
  :func:`mass_flux_stage` → :func:`heat_flux_stage` → :func:`viscosity_stage`;
* :func:`reduced_stage` ``(mixture, hcs, transport, d) -> (Reduced, status)``;
* :func:`dimensional_stage` ``(mixture, units, transport, reduced, d) -> Dimensional``.

Derivatives at constant :math:`p, T` are exact to rounding: with :math:`F(\gamma, x_1) =
\zeta_1^* - \zeta_2^*` (cumulants solved inside), :math:`d\gamma/dx_1 = -F_{x_1}/F_\gamma`,
the partial derivatives taken by the complex step :math:`\partial_z F = \mathrm{Im}\,F(z +
ih)/h` with :math:`h = 10^{-30}` (no subtractive cancellation, error :math:`O(h^2)`); the
total derivatives of :math:`\zeta^*, \gamma_1, \gamma_2, c_1, c_2` follow as
:math:`dq/dx_1 = q_x + q_\gamma\,d\gamma/dx_1` from the same two complex evaluations.
"""

from __future__ import annotations

import math

import numba

from .. import status as st
from .._jit import jitable, stage
from .collision import (
    heat_frequency_cross,
    heat_frequency_self,
    heat_mass_coupling,
    mass_collision_frequency,
    viscosity_frequency_cross,
    viscosity_frequency_self,
)
from .hcs import (
    cooling_rates,
    cumulant_coefficients,
    cumulants_from_coefficients,
    hcs_pair,
    species_temperature_ratios,
    temperature_ratio_condition,
    theta_parameters,
)
from .parameters import species_pair, swapped, with_x1
from .records import (
    CollisionFrequencies,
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
    "hcs_state",
    "collision_stage",
    "mass_flux_stage",
    "heat_flux_stage",
    "viscosity_stage",
    "gmd06_transport",
    "transport_stage",
    "reduced_stage",
    "dimensional_stage",
]

_H = 1e-30  # complex step
_NAN = math.nan

# ---------------------------------------------------------------------------------------
# HCS: temperature ratio (bracketing + Brent in s = ln gamma)
# ---------------------------------------------------------------------------------------


@jitable
def _hcs_values(m, gamma, d, cum):
    """(zeta1, zeta2, gamma1, gamma2, c1, c2, cumulant det) at a (possibly complex) gamma and
    mixture ``m`` (whose x1 may be complex: :func:`~granmix.theory.parameters.with_x1`)."""
    g1, g2 = species_temperature_ratios(gamma, m.x1)
    t1, t2 = theta_parameters(g1, g2, m.mu12, m.mu21)
    zero = gamma * 0.0 + m.x1 * 0.0
    c1 = zero
    c2 = zero
    det = zero + 1.0
    if cum:
        c1, c2, det = cumulants_from_coefficients(cumulant_coefficients(species_pair(m, t1, t2, zero, zero), d))
    z1, z2 = cooling_rates(species_pair(m, t1, t2, c1, c2), d)
    return z1, z2, g1, g2, c1, c2, det


@numba.njit(cache=True, error_model="numpy", fastmath={"contract", "arcp", "reassoc", "nsz"})
def _residual(s, m, d, cum):
    """Sign-faithful residual of zeta1* = zeta2* at gamma = exp(s).

    Maxwellian states use the reduced condition (two square roots); with cumulants the
    full zeta1* - zeta2* with c_i solved at that gamma.
    """
    gamma = math.exp(s)
    if not cum:
        return temperature_ratio_condition(m, gamma)
    z1, z2, _, _, _, _, _ = _hcs_values(m, gamma, d, True)
    return z1 - z2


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


# ---------------------------------------------------------------------------------------
# stages
# ---------------------------------------------------------------------------------------


@jitable
def hcs_state(m, gamma, d, hcs_order, equipartition):
    r"""The :class:`HCSState` at a given temperature ratio (complex-step derivatives).

    ``gamma`` is the root of :math:`\zeta_1^* = \zeta_2^*` (or 1 with ``equipartition``);
    with ``equipartition`` the cooling rate is :math:`x_1\zeta_1^* + x_2\zeta_2^*` and
    :math:`d\gamma/dx_1 = 0`.  ``hcs_order`` 0: Maxwellian HCS, 1: cumulants to first order.
    """
    cum = hcs_order >= 1
    x1 = m.x1
    x2 = m.x2
    bx = _hcs_values(with_x1(m, complex(x1, _H)), gamma, d, cum)  # partial derivatives along x1
    z1 = bx[0].real
    z2 = bx[1].real
    if equipartition:
        dgamma = 0.0
        zeta = x1 * z1 + x2 * z2
        dzeta = (z1 - z2) + (x1 * bx[0].imag + x2 * bx[1].imag) / _H
        dg1 = bx[2].imag / _H
        dg2 = bx[3].imag / _H
        dc1 = bx[4].imag / _H
        dc2 = bx[5].imag / _H
    else:
        bg = _hcs_values(m, complex(gamma, _H), d, cum)  # partial derivatives along gamma
        dgamma = -(bx[0].imag - bx[1].imag) / (bg[0].imag - bg[1].imag)
        zeta = z1
        dzeta = (bx[0].imag + dgamma * bg[0].imag) / _H
        dg1 = (bx[2].imag + dgamma * bg[2].imag) / _H
        dg2 = (bx[3].imag + dgamma * bg[3].imag) / _H
        dc1 = (bx[4].imag + dgamma * bg[4].imag) / _H
        dc2 = (bx[5].imag + dgamma * bg[5].imag) / _H
    return HCSState(gamma, bx[2].real, bx[3].real, zeta, bx[4].real, bx[5].real, dgamma, dg1, dg2, dzeta,
                    dc1, dc2)


@jitable
def hcs_stage(m, d, hcs_order, equipartition):
    r"""Stage 1, the homogeneous cooling state: ``(HCSState, status)``.

    Solves :math:`\zeta_1^* = \zeta_2^*` for :math:`\gamma` (Maxwellian root first, then
    with the cumulants solved at each trial :math:`\gamma`), unless ``equipartition`` or all
    :math:`\alpha_{ij} = 1` (the elastic HCS is equilibrium exactly: :math:`\gamma = 1`,
    :math:`\zeta^* = 0`).  Flags ``gamma_unsolved`` (all fields NaN) and
    ``distribution_negative``.
    """
    status = 0
    cum = hcs_order >= 1
    elastic = m.alpha11 == 1.0 and m.alpha22 == 1.0 and m.alpha12 == 1.0
    if equipartition or elastic:
        gamma = 1.0
    else:
        s, ok = _solve_log_gamma(0.0, 0.25, m, d, False)
        if ok and cum:
            s, ok = _solve_log_gamma(s, 0.02, m, d, True)
        if not ok or not math.isfinite(s):
            return HCSState(_NAN, _NAN, _NAN, _NAN, _NAN, _NAN, _NAN, _NAN, _NAN, _NAN, _NAN, _NAN), \
                st.GAMMA_UNSOLVED
        gamma = math.exp(s)
    h = hcs_state(m, gamma, d, hcs_order, equipartition)
    if elastic:  # remove the O(1e-17) round-off of the cooling rate and its derivative
        h = HCSState(h.gamma, h.gamma1, h.gamma2, 0.0, h.c1, h.c2, h.dgamma, h.dgamma1, h.dgamma2, 0.0,
                     h.dc1, h.dc2)
    if cum:
        ylow = -16.0 / (d * (d + 2.0))
        yhigh = 8.0 / (d + 2.0)
        if h.c1 < ylow or h.c1 > yhigh or h.c2 < ylow or h.c2 > yhigh:
            status |= st.DISTRIBUTION_NEGATIVE
    return h, status


@stage
def collision_stage(m, h, d):
    """Stage 2 (GMD06 scheme): the reduced collision frequencies, :class:`CollisionFrequencies`."""
    p = hcs_pair(m, h.gamma, h.c1, h.c2)
    q = swapped(p)
    return CollisionFrequencies(
        mass_collision_frequency(p, d),
        heat_frequency_self(p, d),
        heat_frequency_cross(p, d),
        heat_frequency_cross(q, d),
        heat_frequency_self(q, d),
        heat_mass_coupling(p, d),
        heat_mass_coupling(q, d),
        viscosity_frequency_self(p, d),
        viscosity_frequency_cross(p, d),
        viscosity_frequency_cross(q, d),
        viscosity_frequency_self(q, d),
    )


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


@jitable
def gmd06_transport(m, h, d):
    """The GMD06 scheme (stages 2-5): ``(GMD06Details, Transport, status)``."""
    col = collision_stage(m, h, d)
    mf, s_mass = mass_flux_stage(m, h, col)
    hf, s_heat = heat_flux_stage(m, h, col, mf, d)
    vi, s_visc = viscosity_stage(m, h, col)
    t = Transport(mf.nu_star, mf.D_star, mf.Dp_star, mf.Dprime_star, hf.Dpp_k, hf.L_k, hf.lambda_k, vi.eta_k)
    return GMD06Details(col, mf, hf, vi), t, s_mass | s_heat | s_visc


@jitable
def transport_stage(m, h, d, sonine):
    """The Chapman–Enskog solution: ``(Transport, status)``.

    ``sonine`` is the kernel code of :attr:`granmix.models.Approximation.sonine_order`:
    0 = the GMD06 scheme (:func:`gmd06_transport`).  A solver of Sonine order ``N`` plugs in
    here: it must return a :class:`Transport` (and the ``*_singular`` status flags) computed
    from the mixture, the :class:`HCSState` and ``d`` only.
    """
    details, t, status = gmd06_transport(m, h, d)
    return t, status


@jitable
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


@jitable
def dimensional_stage(m, u, t, r, d):
    """Dimensional coefficients, :class:`Dimensional`: unit factor times reduced coefficient
    (:func:`granmix.theory.transport.coefficient_units`)."""
    f = coefficient_units(m, u, d)
    return Dimensional(f.D * t.D_star, f.Dp * t.Dp_star, f.Dp * t.Dprime_star, f.Dpp * t.Dpp_k, f.L * t.L_k,
                       f.lam * t.lambda_k, f.eta * t.eta_k, f.lam * r.kappa_k, f.L * r.Lp_k,
                       f.lam * r.kappa_bar_k)
