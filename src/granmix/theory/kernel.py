"""Compiled batch kernel: HCS solve + every transport coefficient, one state point at a time.

The kernel only *orchestrates*: each formula lives in its physics module
(:mod:`granmix.theory.hcs`, :mod:`granmix.theory.collision`, :mod:`granmix.theory.transport`,
:mod:`granmix.analyses.onsager`) as a small jitable function.  What is here is the control flow
that cannot be branch-free: bracketing and Brent's method for the temperature ratio,
complex-step implicit differentiation for the :math:`x_1`-derivatives, and status flags.

Derivatives at constant :math:`p, T` (needed by :math:`D^*` and the heat flux) are exact to
rounding: with :math:`F(\\gamma, x_1) = \\zeta_1^* - \\zeta_2^*` (cumulants solved inside),
:math:`d\\gamma/dx_1 = -F_{x_1}/F_\\gamma`, the partial derivatives taken by the complex
step :math:`\\partial_z F = \\mathrm{Im}\\,F(z + ih)/h` with :math:`h = 10^{-30}` (no
subtractive cancellation, error :math:`O(h^2)`).  One more complex evaluation along the
direction :math:`(1, d\\gamma/dx_1)` then gives the total derivatives of
:math:`\\zeta^*, \\gamma_1, \\gamma_2, x_1\\gamma_1, c_1, c_2`.
"""

from __future__ import annotations

import math

import numba
import numpy as np

from .. import status as st
from .collision import (
    heat_frequency_cross,
    heat_frequency_self,
    heat_mass_coupling,
    mass_collision_frequency,
    viscosity_frequency_cross,
    viscosity_frequency_self,
)
from .hcs import (
    cooling_rates_from_theta,
    cumulant_coefficients_from_theta,
    cumulants_from_coefficients,
    species_temperature_ratios,
    temperature_ratio_condition,
    theta_parameters,
)
from ..analyses.onsager import (
    onsager_dufour_violation,
    onsager_p,
    onsager_q,
    onsager_r,
    pressure_coefficient_cp,
    pressure_coefficient_cp_prime,
)
from ..analyses.stability import (
    characteristic_coefficients,
    hurwitz_margins,
    longitudinal_matrix_entries,
    transverse_critical_wavenumber,
)
from .parameters import cross_section_power, mass_fractions, size_factors
from .transport import (
    dufour_coefficient,
    heat_flux_combination,
    heat_flux_solve,
    heat_flux_sources,
    mutual_diffusion_reduced,
    pressure_diffusion_reduced,
    pressure_heat_coefficient,
    shear_viscosity_reduced,
    thermal_conductivity,
    thermal_diffusion_reduced,
)

# Input columns of the kernel, in order.
INPUTS = ("mass_ratio", "size_ratio", "x1", "alpha11", "alpha22", "alpha12", "m2", "sigma2", "n", "T")

# Output columns, in order (status is returned separately as an integer bitmask).
OUTPUTS = (
    "gamma", "gamma1", "gamma2", "zeta_star", "nu_star", "c1", "c2",
    "D_star", "Dp_star", "Dprime_star", "Dpp_star", "L_star", "lambda_star", "eta_star",
    "kappa_T", "Lp_star",
    "D", "Dp", "Dprime", "Dpp", "L", "lambda", "eta", "kappa", "L_p", "kappa_bar",
    "P", "Q", "R", "P_full", "R_full",
    "k_perp_c", "k_par_c",
    "dzeta_dx1", "dgamma_dx1",
)
_N_OUT = len(OUTPUTS)
# column of each output (module-level ints are compile-time constants for numba)
(O_gamma, O_gamma1, O_gamma2, O_zeta_star, O_nu_star, O_c1, O_c2, O_D_star, O_Dp_star,
    O_Dprime_star, O_Dpp_star, O_L_star, O_lambda_star, O_eta_star, O_kappa_T, O_Lp_star, O_D,
    O_Dp, O_Dprime, O_Dpp, O_L, O_lambda, O_eta, O_kappa, O_L_p, O_kappa_bar, O_P, O_Q, O_R,
    O_P_full, O_R_full, O_k_perp_c, O_k_par_c, O_dzeta_dx1, O_dgamma_dx1
) = range(len(OUTPUTS))


_H = 1e-30  # complex step
_SQRT_PI = math.sqrt(math.pi)


@numba.njit(cache=True, error_model="numpy", fastmath={"contract", "arcp", "reassoc", "nsz"})
def _hcs_values(gamma, x1, prm, cum):
    """(zeta1, zeta2, gamma1, gamma2, c1, c2, cumulant det) at (possibly complex) gamma, x1."""
    mu, s11, s22, mu12, mu21, a11, a22, a12, d = prm
    g1, g2 = species_temperature_ratios(gamma, x1)
    t1, t2 = theta_parameters(g1, g2, mu12, mu21)
    zero = gamma * 0.0 + x1 * 0.0
    c1 = zero
    c2 = zero
    det = zero + 1.0
    if cum:
        c1, c2, det = cumulants_from_coefficients(
            *cumulant_coefficients_from_theta(t1, t2, x1, s11, s22, mu12, mu21, a11, a22, a12, d)
        )
    z1, z2 = cooling_rates_from_theta(t1, t2, x1, s11, s22, mu12, mu21, a11, a22, a12, c1, c2, d)
    return z1, z2, g1, g2, c1, c2, det


@numba.njit(cache=True, error_model="numpy", fastmath={"contract", "arcp", "reassoc", "nsz"})
def _residual(s, x1, prm, cum):
    """Sign-faithful residual of zeta1* = zeta2* at gamma = exp(s).

    Maxwellian states use the reduced condition (two square roots); with cumulants the
    full zeta1* - zeta2* with c_i solved at that gamma.
    """
    gamma = math.exp(s)
    if not cum:
        mu, s11, s22, mu12, mu21, a11, a22, a12, d = prm
        return temperature_ratio_condition(gamma, x1, s11, s22, mu12, mu21, a11, a22, a12)
    z1, z2, _, _, _, _, _ = _hcs_values(gamma, x1, prm, True)
    return z1 - z2


@numba.njit(cache=True, error_model="numpy", fastmath={"contract", "arcp", "reassoc", "nsz"})
def _brent(xa, xb, fa, fb, x1, prm, cum):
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
        fcur = _residual(xcur, x1, prm, cum)
    return xcur, False


@numba.njit(cache=True, error_model="numpy", fastmath={"contract", "arcp", "reassoc", "nsz"})
def _solve_log_gamma(s0, step, x1, prm, cum):
    """Bracket the root of zeta1* = zeta2* in s = ln(gamma) around s0, then Brent.

    zeta1* - zeta2* -> -inf as gamma -> 0 and +inf as gamma -> inf, so the outward
    search (doubling steps) always terminates for physical inputs.
    """
    f0 = _residual(s0, x1, prm, cum)
    if f0 == 0.0:
        return s0, True
    direction = -1.0 if f0 > 0.0 else 1.0
    a = s0
    fa = f0
    h = step
    for _ in range(60):
        b = a + direction * h
        fb = _residual(b, x1, prm, cum)
        if not math.isfinite(fb):
            return math.nan, False
        if (fb < 0.0) != (fa < 0.0) or fb == 0.0:
            if b < a:
                return _brent(b, a, fb, fa, x1, prm, cum)
            return _brent(a, b, fa, fb, x1, prm, cum)
        a = b
        fa = fb
        h *= 2.0
        if abs(a) > 200.0:
            break
    return math.nan, False


@numba.njit(cache=True, error_model="numpy", fastmath={"contract", "arcp", "reassoc", "nsz"})
def _hurwitz(k, ent):
    a3, a2, a1, a0 = characteristic_coefficients(k, *ent)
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
def _longitudinal_critical_k(ent, k_scale):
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


@numba.njit(cache=True, error_model="numpy", fastmath={"contract", "arcp", "reassoc", "nsz"})
def _point(inp, d, cum, equip, out):
    """Evaluate one state point; fill ``out`` and return the status bitmask."""
    mu, om, x1, a11, a22, a12, m2, sig2, n, T = (
        inp[0], inp[1], inp[2], inp[3], inp[4], inp[5], inp[6], inp[7], inp[8], inp[9]
    )
    status = 0
    x2 = 1.0 - x1
    mu12, mu21 = mass_fractions(mu)
    s11, s22 = size_factors(om, d)
    prm = (mu, s11, s22, mu12, mu21, a11, a22, a12, d)
    # elastic collisions: the HCS is equilibrium (gamma = 1, zeta* = 0, c_i = 0) exactly
    elastic = a11 == 1.0 and a22 == 1.0 and a12 == 1.0
    # ---- temperature ratio ---------------------------------------------------------------
    if equip or elastic:
        gamma = 1.0
    else:
        s, ok = _solve_log_gamma(0.0, 0.25, x1, prm, False)
        if ok and cum:
            s, ok = _solve_log_gamma(s, 0.02, x1, prm, True)
        if not ok or not math.isfinite(s):
            for k in range(_N_OUT):
                out[k] = math.nan
            return st.GAMMA_UNSOLVED
        gamma = math.exp(s)
    # ---- HCS values and exact x1-derivatives (complex step + implicit differentiation) -----
    bx = _hcs_values(gamma, complex(x1, _H), prm, cum)  # partial derivatives along x1
    z1 = bx[0].real
    z2 = bx[1].real
    g1 = bx[2].real
    g2 = bx[3].real
    c1 = bx[4].real
    c2 = bx[5].real
    if equip:
        dgamma = 0.0
        zeta = x1 * z1 + x2 * z2
        dzeta = (z1 - z2) + (x1 * bx[0].imag + x2 * bx[1].imag) / _H
        dg1 = bx[2].imag / _H
        dg2 = bx[3].imag / _H
        dc1 = bx[4].imag / _H
        dc2 = bx[5].imag / _H
    else:
        bg = _hcs_values(complex(gamma, _H), x1, prm, cum)  # partial derivatives along gamma
        dgamma = -(bx[0].imag - bx[1].imag) / (bg[0].imag - bg[1].imag)
        zeta = z1
        dzeta = (bx[0].imag + dgamma * bg[0].imag) / _H
        dg1 = (bx[2].imag + dgamma * bg[2].imag) / _H
        dg2 = (bx[3].imag + dgamma * bg[3].imag) / _H
        dc1 = (bx[4].imag + dgamma * bg[4].imag) / _H
        dc2 = (bx[5].imag + dgamma * bg[5].imag) / _H
    if elastic:  # remove the O(1e-17) round-off of the cooling rate and its derivative
        zeta = 0.0
        dzeta = 0.0
    dx1g1 = g1 + x1 * dg1
    dx1g1sq_c1 = g1 * g1 * c1 + x1 * (2.0 * g1 * dg1 * c1 + g1 * g1 * dc1)
    dx2g2sq_c2 = -g2 * g2 * c2 + x2 * (2.0 * g2 * dg2 * c2 + g2 * g2 * dc2)
    if cum:
        ylow = -16.0 / (d * (d + 2.0))
        yhigh = 8.0 / (d + 2.0)
        if c1 < ylow or c1 > yhigh or c2 < ylow or c2 > yhigh:
            status |= st.DISTRIBUTION_NEGATIVE
    t1, t2 = theta_parameters(g1, g2, mu12, mu21)
    # ---- mass flux (first Sonine) ---------------------------------------------------------
    nu = mass_collision_frequency(x1, mu12, mu21, a12, t1, t2, c1, c2, d)
    den_p = nu - 1.5 * zeta + zeta * zeta / (2.0 * nu)
    den_d = nu - 0.5 * zeta
    if den_p <= 0.0 or den_d <= 0.0:
        status |= st.DIFFUSION_SINGULAR
    dps = pressure_diffusion_reduced(x1, g1, mu, zeta, nu)
    dprs = thermal_diffusion_reduced(zeta, nu, dps)
    ds = mutual_diffusion_reduced(dx1g1, dzeta, zeta, nu, dps)
    # ---- heat flux (second Sonine) --------------------------------------------------------
    nu11 = heat_frequency_self(x1, x2, s11, t1, t2, a11, a12, mu21, c1, c2, d)
    nu22 = heat_frequency_self(x2, x1, s22, t2, t1, a22, a12, mu12, c2, c1, d)
    nu12 = heat_frequency_cross(x2, mu12, mu21, a12, t1, t2, c1, d)
    nu21 = heat_frequency_cross(x1, mu21, mu12, a12, t2, t1, c2, d)
    tau12 = heat_mass_coupling(x1, x2, s11, mu12, mu21, a11, a12, t1, t2, c1, c2, d)
    tau21 = heat_mass_coupling(x2, x1, s22, mu21, mu12, a22, a12, t2, t1, c2, c1, d)
    y1, y2, y3, y4, y5, y6 = heat_flux_sources(
        x1, g1, g2, zeta, tau12, tau21, ds, dps, dprs, dg1, dg2, c1, c2, dx1g1sq_c1, dx2g2sq_c2
    )
    dd1, dd2, l1, l2, la1, la2, delta_a, delta_b = heat_flux_solve(
        nu11, nu12, nu21, nu22, zeta, dzeta, y1, y2, y3, y4, y5, y6
    )
    if delta_a <= 0.0 or delta_b <= 0.0 or (nu11 - 1.5 * zeta) <= 0.0 or (nu22 - 1.5 * zeta) <= 0.0:
        status |= st.HEAT_SINGULAR
    k_dpp = heat_flux_combination(x1, g1, g2, mu12, mu21, dd1, dd2, ds, d)
    k_l = heat_flux_combination(x1, g1, g2, mu12, mu21, l1, l2, dps, d)
    k_lam = heat_flux_combination(x1, g1, g2, mu12, mu21, la1, la2, dprs, d)
    # ---- shear viscosity ------------------------------------------------------------------
    lam11 = viscosity_frequency_self(x1, x2, s11, t1, t2, a11, a12, mu21, c1, c2, d)
    lam22 = viscosity_frequency_self(x2, x1, s22, t2, t1, a22, a12, mu12, c2, c1, d)
    lam12 = viscosity_frequency_cross(x2, mu12, mu21, a12, t1, t2, c1, d)
    lam21 = viscosity_frequency_cross(x1, mu21, mu12, a12, t2, t1, c2, d)
    den_eta = zeta * zeta - 2.0 * zeta * (lam11 + lam22) + 4.0 * (lam11 * lam22 - lam12 * lam21)
    if den_eta <= 0.0 or (lam11 - 0.5 * zeta) <= 0.0 or (lam22 - 0.5 * zeta) <= 0.0:
        status |= st.VISCOSITY_SINGULAR
    eta_r = shear_viscosity_reduced(x1, g1, g2, zeta, lam11, lam12, lam21, lam22)
    # ---- dimensional coefficients ---------------------------------------------------------
    m1 = mu * m2
    sig12 = 0.5 * (om * sig2 + sig2)
    v0 = math.sqrt(2.0 * T * (m1 + m2) / (m1 * m2))
    nu0 = _SQRT_PI * n * cross_section_power(sig12, d) * v0
    rho = n * (x1 * m1 + x2 * m2)
    p = n * T
    D = rho * T / (m1 * m2 * nu0) * ds
    Dp = n * T / (rho * nu0) * dps
    Dpr = n * T / (rho * nu0) * dprs
    Dpp = n / ((m1 + m2) * nu0) * k_dpp
    L = T / ((m1 + m2) * nu0) * k_l
    lam = n * T / ((m1 + m2) * nu0) * k_lam
    eta = n * T / nu0 * eta_r
    kappa = thermal_conductivity(lam, Dpp, Dpr, D, rho, T, m1, m2, p)
    kT = dufour_coefficient(Dpp, D, n, rho, T, m1, m2, d)
    Lp = pressure_heat_coefficient(L, Dpp, Dp, D, rho, T, n, m1, m2)
    if D <= 0.0:
        status |= st.D_NONPOSITIVE
    if kappa <= 0.0:
        status |= st.KAPPA_NONPOSITIVE
    if lam <= 0.0:
        status |= st.LAMBDA_NONPOSITIVE
    if eta <= 0.0:
        status |= st.ETA_NONPOSITIVE
    # ---- reduced forms (GMD06 (5.11)-(5.12); L_p* of Fig. 6 with nu0 in the denominator) ---
    half_m = 0.5 * mu12 * mu21
    out[O_gamma] = gamma
    out[O_gamma1] = g1
    out[O_gamma2] = g2
    out[O_zeta_star] = zeta
    out[O_nu_star] = nu
    out[O_c1] = c1
    out[O_c2] = c2
    out[O_D_star] = ds
    out[O_Dp_star] = dps
    out[O_Dprime_star] = dprs
    out[O_Dpp_star] = half_m * k_dpp
    out[O_L_star] = half_m * k_l
    out[O_lambda_star] = half_m * k_lam
    out[O_eta_star] = eta * nu0 / (rho * v0 * v0)
    out[O_kappa_T] = kT
    out[O_Lp_star] = -2.0 / (d + 2.0) * (m1 + m2) * nu0 * Lp / T
    out[O_D] = D
    out[O_Dp] = Dp
    out[O_Dprime] = Dpr
    out[O_Dpp] = Dpp
    out[O_L] = L
    out[O_lambda] = lam
    out[O_eta] = eta
    out[O_kappa] = kappa
    out[O_L_p] = Lp
    out[O_kappa_bar] = kappa + n * Lp
    out[O_P] = onsager_p(x1, mu, g1, g2, zeta, nu, ds, dps, d)
    out[O_Q] = onsager_q(x1, mu, ds, dps)
    out[O_R] = onsager_r(mu, g1, g2, out[O_Q])
    # second-Sonine (full heat flux) Onsager measures: (4.10) and (4.12)
    out[O_P_full] = onsager_dufour_violation(Dpp, D, Dpr, rho, n, T, m1, m2, x1, nu0, d)
    cp = pressure_coefficient_cp(Dp, D, rho, p, m1, m2, x1, n)
    out[O_R_full] = 2.0 / (d + 2.0) * (m1 + m2) * nu0 / T * pressure_coefficient_cp_prime(
        L, Dpp, cp, T, p, rho, m1, m2, x1, n, d)
    # ---- linear stability of the HCS ------------------------------------------------------
    if zeta > 0.0:
        k_perp = transverse_critical_wavenumber(zeta, out[O_eta_star])
        ent = longitudinal_matrix_entries(x1, mu, zeta, dzeta, ds, dprs, dps, out[O_Dpp_star], out[O_L_star], out[O_lambda_star], out[O_eta_star], d)
        k_par, ok = _longitudinal_critical_k(ent, k_perp)
        if not ok:
            status |= st.STABILITY_UNBOUNDED
    else:
        k_perp = 0.0
        k_par = 0.0
    out[O_k_perp_c] = k_perp
    out[O_k_par_c] = k_par
    out[O_dzeta_dx1] = dzeta
    out[O_dgamma_dx1] = dgamma
    for k in range(_N_OUT):
        if not math.isfinite(out[k]):
            status |= st.NONFINITE
            break
    return status


@numba.njit(cache=True, error_model="numpy", fastmath={"contract", "arcp", "reassoc", "nsz"})
def evaluate_batch(columns, valid, d, cum, equip, out, status):
    """Evaluate every point whose ``valid`` flag is set.

    ``columns`` is a tuple of the 10 input arrays (1-D, length N, in the order of
    :data:`INPUTS`); ``out`` has shape (N, len(OUTPUTS)).
    """
    inp = np.empty(10)
    for i in range(valid.shape[0]):
        if not valid[i]:
            for k in range(_N_OUT):
                out[i, k] = math.nan
            status[i] = st.INVALID_INPUT
            continue
        for k in range(10):
            inp[k] = columns[k][i]
        status[i] = _point(inp, d, cum, equip, out[i])
