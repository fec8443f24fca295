"""Independent Boltzmann–Lorentz derivation of the tracer diffusion coefficient D0 of a granular
impurity (species 1, x1 → 0) in a granular gas (species 2) in its homogeneous cooling state, at the
first and second Sonine order, general dimension d.

Reference derivation for granmix issue 8 ("Tracer limit x1 → 0: the Boltzmann–Lorentz tracer
diffusion at second Sonine order, derived independently, equals sonine_order=2 there").  Nothing
is taken from granmix: the collision integrals come from the sympy engine (tools/derive/engine.py,
through the substitution layer ``integrals.collision_integral``; the integrands are built here),
the HCS is solved here.

Equations (dimensional, k_B = 1, tracer limit; docs/theory.md §3 for the general mixture)
----------------------------------------------------------------------------------------
Tracer distribution f1 = f1^(0) + A·∇x1 + …, bath at its HCS f2 = n2 f_{2,M}(T2)[1 + (c2/4)S^(2)],
tracer reference f1^(0) = n1 f_{1,M}(T1)[1 + (c1/4)S^(2)] with T1 = γ T2 (c1 = 0 for a Maxwellian
tracer).  In the limit x1 → 0 (T = T2, ρ = n m2), the ∇x1 response obeys

    [−ζ (T∂_T + p∂_p) + L] A = −V ∂_{x1} f1^(0),      L X = −J_12[X, f2]

(tracer–tracer collisions, the bath's response and the ζ_x(pB + TC) coupling are all O(x1)).
Trial function A = f_{1,M}(V; T1) V (a0 + a1 S1),  S1 = m1V²/2 − (d+2)T1/2, projected on m1 V and
S1 V (full contraction).  With the moments M = ∫m1V·A = a0 n1 d T1 and H = ∫S1V·A
= a1 n1 d(d+2)T1³/(2 m1) (orthogonal basis), and the scaling M ∝ T^{1/2}, H ∝ T^{3/2} at fixed
p-dependence p^0 (dimensional analysis of j1 = −m1 D ∇x1, D ∝ T^{1/2}),

    ∫m1V·(T∂_T + p∂_p)A = M/2
    ∫S1V·(T∂_T + p∂_p)A = 3H/2 + ((d+2)T1/(2 m1)) M    [(T∂_T + p∂_p)S1 = −(d+2)T1/2, γ fixed]

so the projected equations are

    −(ζ/2) M        − I_MM a0 − I_MH a1 = −d n T1
    −ζ(3H/2 + (d+2)T1 M/(2m1)) − I_HM a0 − I_HH a1 = −(n/n1) ∫S1 V² f1^(0)  (= −(d+2) n T1² c1/(4 m1))

with I_XY = ∫ψ_X·J_12[f_{1,M} φ_Y, f2] (ψ_M = m1V, ψ_H = S1V, φ_M = V, φ_H = S1V; f2 with c2, exactly
linear in c2).  First Sonine: a1 = 0 and the mass equation alone.  The flux j1 = (M/d)∇x1
= −m1 D ∇x1 gives D = −M/(d m1) and the reduced coefficient of GMD06 (2.9) in the tracer limit

    D* = m1 ν0 D/(n T),   ν0 = sqrt(π) n σ12^(d−1) v0,   v0 = sqrt(2T(m1+m2)/(m1 m2)),

which is what granmix.evaluate returns as D_star for x1 → 0 (first order: D* = γ/(ν* − ζ*/2)).

HCS (computed here)
-------------------
ζ* = ζ_2/ν0 with ζ_2 = −(m2/(d n2 T2))∫V²J_22[f2,f2]; c2 from the bath's fourth-moment balance
∫V⁴J_22 = 2(d+2)(T2/m2)(1 + c2/2)∫V²J_22, linearized in c2; γ from ζ_1 = ζ_2 with
ζ_1 = −(m1/(d n1 T1))∫V²J_12[f1,f2]; c1 from the tracer balance ∫V⁴J_12 = 2(d+2)(T1/m1)(1 + c1/2)∫V²J_12,
linearized in (c1, c2).  ``hcs='linear'`` is this (granmix's default scheme at x1 → 0),
``hcs='maxwell'`` sets c1 = c2 = 0 (granmix ``cumulants=False``), ``hcs='bath'`` keeps c2 but a
Maxwellian tracer (c1 = 0).  Or pass gamma, zeta_star, c1, c2 explicitly (``hcs='given'``).

Run:  python tools/derive/tracer_sonine.py   (prints a few states; the tests are in tests/tools/)
"""
from __future__ import annotations

import functools
import sys
from pathlib import Path

import mpmath as mp
import sympy as sp

if __package__ in (None, ""):
    sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
    from derive import engine as E  # noqa: E402
    from derive import integrals as I  # noqa: E402
    from derive.cache import disk_cache  # noqa: E402
else:
    from . import engine as E
    from . import integrals as I
    from .cache import disk_cache

d = I.d
mi, mj, Ti, Tj, ni, nj, ci, cj = I.m_i, I.m_j, I.T_i, I.T_j, I.n_i, I.n_j, I.c_i, I.c_j
SIGij, ALij = I.sigma_ij, I.alpha_ij


# ---------------------------------------------------------------------------------------
# integrands (built here, independently of integrals.first_ij)
# ---------------------------------------------------------------------------------------
def _S(v, m, T, dim):
    return m * v.sq() / 2 - (dim + 2) * T / 2


def _sonine_weight(c, y, dim):
    # f/(n φ) of the reference distribution: 1 + (c/4)(y² − (d+2)y + d(d+2)/4)
    return 1 + c / 4 * (y ** 2 - (dim + 2) * y + dim * (dim + 2) / sp.Integer(4))


def _test(kind, v, dim):
    """ψ_M = m_i V  or  ψ_H = S_i V, as (scalar factor, vector)."""
    return (mi, v) if kind == "M" else (_S(v, mi, Ti, dim), v)


@disk_cache
def lorentz_element(test: str, trial: str, dim=d):
    """I_{test,trial} = ∫ ψ_test(V1) · J_ij[f_{i,M} φ_trial, f_j] (f_j with c_j, exact in c_j)."""
    dim = sp.sympify(dim)
    a_s, a_v = _test(test, E.V1P, dim)
    b_s, b_v = _test(test, E.V1, dim)
    phi_s = 1 if trial == "M" else _S(E.V1, mi, Ti, dim)      # trial φ = (phi_s) V1
    bath = _sonine_weight(cj, E.a2 * E.V2.sq(), dim)
    integrand = sp.expand((a_s * (a_v @ E.V1) - b_s * (b_v @ E.V1)) * phi_s * bath)
    return I.collision_integral(integrand, "ij", dim, linear=False)


@disk_cache
def hcs_integrals(dim=d):
    """∫V²J and ∫V⁴J for the bath (pair ii) and the tracer (pair ij), exact polynomials in c."""
    dim = sp.sympify(dim)
    out = {}
    for pair in ("ii", "ij"):
        for k in (1, 2):
            w1 = _sonine_weight(ci, E.a1 * E.V1.sq(), dim)
            w2 = _sonine_weight(cj, E.a2 * E.V2.sq(), dim)
            integ = sp.expand(w1 * w2 * ((E.V1P @ E.V1P) ** k - (E.V1 @ E.V1) ** k))
            out[(pair, k)] = I.collision_integral(integ, pair, dim, linear=False)
    return out


def _lin(expr, cs):
    z = {c: 0 for c in cs}
    return sp.expand(expr.subs(z) + sum(c * sp.diff(expr, c).subs(z) for c in cs))


def _y_moment(k, dim):
    """⟨y^k⟩ for y = m V²/(2T) under the Maxwellian: (d/2)_k."""
    return E.rf(dim / sp.Integer(2), k)


@functools.lru_cache(maxsize=None)
def _numeric(dim):
    """Lambdified pieces for one dimension (dim = 2, 3 or a sympy symbol)."""
    dimS = sp.sympify(dim)
    Iel = {(a, b): lorentz_element(a, b, dimS) for a in "MH" for b in "MH"}
    h = hcs_integrals(dimS)
    # bath (pair ii: all i-symbols are the bath's): c2 ≡ c_i there
    bath_w2, bath_w4 = h[("ii", 1)], h[("ii", 2)]
    bath_zeta = _lin(-mi / (dimS * ni * Ti) * bath_w2, (ci,))   # first order in c2 (as the tracer)
    bath_Q = _lin(bath_w4 - 2 * (dimS + 2) * (Ti / mi) * (1 + ci / 2) * bath_w2, (ci,))
    tr_w2, tr_w4 = h[("ij", 1)], h[("ij", 2)]
    tr_zeta_exact = -mi / (dimS * ni * Ti) * tr_w2
    tr_zeta = _lin(tr_zeta_exact, (ci, cj))
    tr_Q = _lin(tr_w4 - 2 * (dimS + 2) * (Ti / mi) * (1 + ci / 2) * tr_w2, (ci, cj))
    args_b = (mi, Ti, ni, ci, I.sigma_ii, I.alpha_ii)
    args_t = (mi, mj, Ti, Tj, ni, nj, ci, cj, SIGij, ALij)
    f = {
        "bath_zeta": sp.lambdify(args_b, bath_zeta, "mpmath"),
        "bath_Q": sp.lambdify(args_b, bath_Q, "mpmath"),
        "tr_zeta": sp.lambdify(args_t, tr_zeta, "mpmath"),
        "tr_Q": sp.lambdify(args_t, tr_Q, "mpmath"),
        "I": {k: sp.lambdify(args_t, v, "mpmath") for k, v in Iel.items()},
    }
    return f


def _solve_linear_in(fun, var_index, args):
    """Root of a function linear in args[var_index]."""
    a = list(args)
    a[var_index] = mp.mpf(0)
    f0 = fun(*a)
    a[var_index] = mp.mpf(1)
    f1 = fun(*a)
    return -f0 / (f1 - f0)


def tracer_hcs(mu, omega, alpha12, alpha22, dim=3, hcs="linear", dps=30):
    """HCS of the tracer limit: dict(gamma, zeta_star, c1, c2, nu0) in units m2 = σ2 = n = T = 1."""
    mp.mp.dps = dps
    f = _numeric(dim)
    mu, omega, a12, a22 = (mp.mpf(v) for v in (mu, omega, alpha12, alpha22))
    D = mp.mpf(dim)
    s12 = (1 + omega) / 2
    v0 = mp.sqrt(2 * (mu + 1) / mu)
    nu0 = mp.sqrt(mp.pi) * s12 ** (D - 1) * v0
    # bath (m = T = n = σ2 = 1)
    c2 = mp.mpf(0) if hcs == "maxwell" else _solve_linear_in(f["bath_Q"], 3, (1, 1, 1, 0, 1, a22))
    zeta2 = f["bath_zeta"](1, 1, 1, c2, 1, a22)

    def c1_of(g):
        if hcs in ("maxwell", "bath"):
            return mp.mpf(0)
        return _solve_linear_in(f["tr_Q"], 6, (mu, 1, g, 1, 1, 1, 0, c2, s12, a12))

    def F(s):
        g = mp.exp(s)
        return f["tr_zeta"](mu, 1, g, 1, 1, 1, c1_of(g), c2, s12, a12) - zeta2

    # bracket in s = ln γ, then refine
    a, fa, step = mp.mpf(0), F(0), mp.mpf("0.05")
    if fa == 0:
        s = a
    else:
        direction = 1 if fa < 0 else -1   # ζ_1 grows with γ
        for _ in range(200):
            b = a + direction * step
            fb = F(b)
            if (fb < 0) != (fa < 0):
                break
            a, fa, step = b, fb, step * 1.4
        else:
            raise RuntimeError("no bracket for gamma")
        s = mp.findroot(F, (min(a, b), max(a, b)), solver="anderson")
    g = mp.exp(s)
    return dict(gamma=g, zeta_star=zeta2 / nu0, c1=c1_of(g), c2=c2, nu0=nu0, zeta=zeta2)


def tracer_diffusion(mu, omega, alpha12, alpha22=None, dim=3, hcs="linear", gamma=None,
                     zeta_star=None, c1=None, c2=None, dps=30):
    """Tracer diffusion D* (GMD06 (2.9), x1 → 0) at the first and second Sonine order.

    Parameters: mass ratio mu = m1/m2, size ratio omega = σ1/σ2, restitution alpha12 (tracer–bath)
    and alpha22 (bath; default alpha12), dimension 2 or 3; ``hcs`` = 'linear' | 'bath' | 'maxwell'
    (γ, ζ*, c1, c2 computed here, see the module docstring) or 'given' with gamma, zeta_star, c1, c2.
    Returns a dict: D1, D2 (reduced D* at order 1, 2), gamma, zeta_star, c1, c2, nu_star (first-order
    mass frequency −I_MM/(n1 d T1 ν0)), and the dimensional D (units m2 = σ2 = n = T = 1).
    """
    alpha22 = alpha12 if alpha22 is None else alpha22
    mp.mp.dps = dps
    if hcs == "given":
        if None in (gamma, zeta_star, c1, c2):
            raise ValueError("hcs='given' needs gamma, zeta_star, c1, c2")
        mu_, om_ = mp.mpf(mu), mp.mpf(omega)
        nu0 = mp.sqrt(mp.pi) * ((1 + om_) / 2) ** (mp.mpf(dim) - 1) * mp.sqrt(2 * (mu_ + 1) / mu_)
        st = dict(gamma=mp.mpf(gamma), zeta_star=mp.mpf(zeta_star), c1=mp.mpf(c1), c2=mp.mpf(c2), nu0=nu0)
    else:
        st = tracer_hcs(mu, omega, alpha12, alpha22, dim, hcs, dps)
    f = _numeric(dim)
    mu = mp.mpf(mu)
    D = mp.mpf(dim)
    g, nu0 = st["gamma"], st["nu0"]
    zeta = st["zeta_star"] * nu0
    s12 = (1 + mp.mpf(omega)) / 2
    T1, m1 = g, mu
    args = (m1, 1, T1, 1, 1, 1, 0, st["c2"], s12, mp.mpf(alpha12))   # n1 = n2 = n = 1, T = T2 = 1
    Imm, Imh, Ihm, Ihh = (f["I"][k](*args) for k in (("M", "M"), ("M", "H"), ("H", "M"), ("H", "H")))
    NM = D * T1                                   # M = NM a0   (n1 = 1)
    NH = D * (D + 2) * T1 ** 3 / (2 * m1)         # H = NH a1
    c1 = st["c1"]
    # heat source −(n/n1)∫S1V²f1^(0), from the Maxwellian y-moments (c1 part only)
    y = lambda k: mp.rf(D / 2, k)  # noqa: E731
    ySy = (y(3) - (D + 2) * y(2) + D * (D + 2) / 4 * y(1))            # ⟨y(y²−(d+2)y+d(d+2)/4)⟩
    yS2 = (y(4) - (D + 2) * y(3) + D * (D + 2) / 4 * y(2))
    # ∫S1 V² f1 = n1 T1 (2T1/m1) ⟨(y − (d+2)/2) y W⟩,  W = 1 + (c1/4)(...)
    heat_src = -(T1 * 2 * T1 / m1) * (c1 / 4) * (yS2 - (D + 2) / 2 * ySy)
    mass_src = -D * T1                             # −∫m1V·V ∂_x1 f1 = −d n T1
    # first order
    a0_1 = mass_src / (-zeta / 2 * NM - Imm)
    M1 = NM * a0_1
    # second order: unknowns (a0, a1)
    A = mp.matrix([[-zeta / 2 * NM - Imm, -Imh],
                   [-zeta * (D + 2) * T1 / (2 * m1) * NM - Ihm, -zeta * mp.mpf(3) / 2 * NH - Ihh]])
    sol = mp.lu_solve(A, mp.matrix([mass_src, heat_src]))
    M2 = NM * sol[0]
    Dim1, Dim2 = -M1 / (D * m1), -M2 / (D * m1)
    red = lambda Dd: m1 * nu0 * Dd                # D* = m1 ν0 D/(nT), n = T = 1  # noqa: E731
    return dict(D1=red(Dim1), D2=red(Dim2), D1_dim=Dim1, D2_dim=Dim2, gamma=g, zeta_star=st["zeta_star"],
                c1=c1, c2=st["c2"], nu_star=-Imm / (NM * nu0), a1_over_a0=sol[1] / sol[0])


@functools.lru_cache(maxsize=None)
def elastic_lorentz_ratio(dim=3):
    """[D12]_2/[D12]_1 in the Lorentz limit x1 → 0 for elastic hard spheres, closed form in the
    mass ratio mu = m1/m2 (sympy): 1/(1 − I_MH I_HM/(I_MM I_HH)) at α = 1, T1 = T2, c2 = 0."""
    mu = sp.Symbol("mu", positive=True)
    sub = {mi: mu, mj: 1, Ti: 1, Tj: 1, ni: 1, nj: 1, cj: 0, SIGij: 1, ALij: 1}
    Iel = {(a, b): sp.simplify(lorentz_element(a, b, dim).subs(sub)) for a in "MH" for b in "MH"}
    delta = sp.factor(sp.simplify(Iel[("M", "H")] * Iel[("H", "M")] / (Iel[("M", "M")] * Iel[("H", "H")])))
    return mu, sp.factor(1 / (1 - delta)), delta


if __name__ == "__main__":
    mu_, ratio, delta = elastic_lorentz_ratio(3)
    print("elastic Lorentz [D12]_2/[D12]_1 =", ratio, " (mu = 1:", ratio.subs(mu_, 1), ")")
    for dim in (3, 2):
        for (m, o, a) in ((1, 1, 0.5), (4, 1, 0.7), (0.5, 2, 0.9)):
            r = tracer_diffusion(m, o, a, dim=dim)
            print(dim, m, o, a, "gamma=%s zeta*=%s D1=%s D2=%s" % tuple(mp.nstr(r[k], 12) for k in ("gamma", "zeta_star", "D1", "D2")))
