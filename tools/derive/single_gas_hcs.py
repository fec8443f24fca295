"""Independent derivation of the second and third Sonine coefficients a2, a3 of the homogeneous
cooling state (HCS) of a ONE-component granular gas of smooth inelastic hard spheres (d = 3) or
disks (d = 2), with the linear and the nonlinear (quadratic) closures of the moment hierarchy.

Reference derivation for granmix issue 9.  The collision moments are evaluated exactly with the
sympy engine (tools/derive/engine.py via ``integrals.collision_integral``; integrands built here).

Distribution and moments
------------------------
f(V) = n (m/2πT)^{d/2} e^{−x} [1 + a2 S2(x) + a3 S3(x)],  x = mV²/(2T),  S_k = L_k^{(d/2−1)}(x)
(generalized Laguerre/Sonine polynomials), so that (orthogonality, ⟨x^k⟩_M = (d/2)_k)

    ⟨x⟩ = d/2,   ⟨x²⟩ = (d/2)(d/2+1)(1 + a2),   ⟨x³⟩ = (d/2)(d/2+1)(d/2+2)(1 + 3a2 − a3).

(granmix's cumulant is c = 2 a2.)

Exact HCS hierarchy
-------------------
In the HCS f is stationary in the scaled velocity V/sqrt(2T/m) and T(t) obeys ∂_t T = −ζ T, hence
every moment ⟨V^{2k}⟩ ∝ T^k and the Boltzmann equation ∂_t f = J[f, f] gives, exactly,

    ∫ V^{2k} J[f, f] dV = −k ζ n ⟨V^{2k}⟩,        k = 1, 2, 3, …,
    ζ = −(m/(d n T)) ∫ V² J[f, f] dV                  (k = 1: the definition of ζ).

Eliminating ζ:
    E4:  ∫V⁴J − 2(d+2)(T/m)(1 + a2) ∫V²J = 0
    E6:  ∫V⁶J − 3(d+2)(d+4)(T/m)²(1 + 3a2 − a3) ∫V²J = 0.
The collision moments are bilinear in f, i.e. quadratic polynomials in (a2, a3); E4, E6 are cubic.

Closures (all solved simultaneously for (a2, a3), or for a2 with a3 = 0)
------------------------------------------------------------------------
* ``linear``:     E4, E6 truncated to total degree 1 in (a2, a3)  (linear theory with a3);
* ``quadratic``:  E4, E6 truncated to total degree 2 (every product a_i a_j kept, cubic dropped);
* ``full``:       E4, E6 as they stand (the exact consequence of the two-term truncated f);
* ``linear_a2``:  a3 = 0 and E4 linear in a2 (van Noije & Ernst; granmix's c(α) = 2 a2);
* ``quadratic_a2``: a3 = 0 and E4 to second order in a2.
The physical root is followed by Newton continuation in α from the elastic point a2 = a3 = 0 at
α = 1 (steps of 0.02), starting each step from the previous root.

Run:  python tools/derive/single_gas_hcs.py [--out tests/reference/single_gas_sonine.csv]
"""
from __future__ import annotations

import argparse
import datetime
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

A2, A3 = sp.symbols("A2 A3", real=True)
_X = sp.Symbol("x")
CLOSURES = ("linear", "quadratic", "full", "linear_a2", "quadratic_a2")


def laguerre(k: int, nu, x):
    """Generalized Laguerre polynomial L_k^{(nu)}(x) = Σ_j (−x)^j C(k+nu, k−j)/j!."""
    return sp.expand(sum((-x) ** j / sp.factorial(j) * sp.binomial(k + nu, k - j) for j in range(k + 1)))


def _weight(v: E.Vec, a, dim):
    nu = sp.Rational(dim, 2) - 1
    x = a * v.sq()
    return 1 + A2 * laguerre(2, nu, x) + A3 * laguerre(3, nu, x)


ALPHA = sp.Symbol("alpha", positive=True)


@disk_cache
def collision_moment(k: int, dim: int):
    """∫V^{2k} J[f, f] dV / (K_d n² σ^{d−1} sqrt(2)) for the one-component gas with m = 1, T = 1/2
    (Gaussian exponent m/2T = 1; v1' = v1 − ((1+α)/2)(σ̂·g)σ̂), an exact polynomial in
    (A2, A3) = (a2, a3) and α.  (The factor K_d n² σ^{d−1} sqrt(2T/m + 2T/m) is common to all k.)"""
    w = _weight(E.V1, 1, dim) * _weight(E.V2, 1, dim)
    half = (1 + ALPHA) / 2
    v1p = E.Vec({key: sp.sympify(c).subs(E.w1, half) for key, c in E.V1P.comps.items()})
    integrand = sp.expand(w * ((v1p @ v1p) ** k - (E.V1 @ E.V1) ** k))
    params, even, odd = E.average_dicts(integrand, dim)
    if odd:
        raise AssertionError("odd integrand")
    expr = E.dict_to_expr(params, even).subs({E.s1: 1, E.s2: 1, E.h: sp.Rational(1, 2)})
    return sp.expand(expr)


def _truncate(expr, order):
    if order is None:
        return expr
    eps = sp.Dummy("eps")
    poly = sp.Poly(sp.expand(expr.subs({A2: eps * A2, A3: eps * A3}, simultaneous=True)), eps)
    return sp.Add(*[c * eps ** k for (k,), c in poly.terms() if k <= order]).subs(eps, 1)


@functools.lru_cache(maxsize=None)
def moment_equations(dim: int):
    """(E4, E6) divided by the common prefactor, as polynomials in (A2, A3, alpha); m = 2T = 1."""
    D = sp.Integer(dim)
    w2, w4, w6 = (collision_moment(k, dim) for k in (1, 2, 3))
    Tm = sp.Rational(1, 2)
    e4 = sp.expand(w4 - 2 * (D + 2) * Tm * (1 + A2) * w2)
    e6 = sp.expand(w6 - 3 * (D + 2) * (D + 4) * Tm ** 2 * (1 + 3 * A2 - A3) * w2)
    zeta = sp.expand(-1 / (D * Tm) * w2)  # ζ/(K_d n σ^{d−1} sqrt(2)) at m = 1, T = 1/2
    return e4, e6, zeta


@functools.lru_cache(maxsize=None)
def closure_system(dim: int, closure: str):
    e4, e6, _ = moment_equations(dim)
    al = ALPHA
    if closure == "linear":
        eqs, unk = [_truncate(e4, 1), _truncate(e6, 1)], [A2, A3]
    elif closure == "quadratic":
        eqs, unk = [_truncate(e4, 2), _truncate(e6, 2)], [A2, A3]
    elif closure == "full":
        eqs, unk = [e4, e6], [A2, A3]
    elif closure == "linear_a2":
        eqs, unk = [_truncate(e4.subs(A3, 0), 1)], [A2]
    elif closure == "quadratic_a2":
        eqs, unk = [_truncate(e4.subs(A3, 0), 2)], [A2]
    else:
        raise ValueError(f"closure must be one of {CLOSURES}")
    F = sp.lambdify([al] + unk, eqs, "mpmath")
    J = sp.lambdify([al] + unk, sp.Matrix(eqs).jacobian(unk), "mpmath")
    return F, J, len(unk), eqs


def solve(alpha, dim: int = 3, closure: str = "quadratic", step=mp.mpf("0.02"), dps: int = 30):
    """(a2, a3) of the HCS at restitution ``alpha`` (continuation from α = 1)."""
    mp.mp.dps = dps
    F, J, nun, _ = closure_system(dim, closure)
    alpha = mp.mpf(alpha)
    x = mp.matrix([0] * nun)
    a = mp.mpf(1)
    while True:
        a = max(alpha, a - step)
        for _ in range(60):
            fx = mp.matrix(F(a, *x))
            jx = mp.matrix(J(a, *x))
            dx = mp.lu_solve(jx, -fx)
            x = x + dx
            if mp.norm(dx) < mp.mpf(10) ** (-dps + 5):
                break
        else:
            raise RuntimeError("Newton failed at alpha=%s (%s, d=%d)" % (a, closure, dim))
        if a == alpha:
            break
    a2 = x[0]
    a3 = x[1] if nun == 2 else mp.mpf(0)
    return a2, a3


def cooling_rate_star(alpha, a2, a3, dim: int):
    """ζ(a2, a3)/ζ(0, 0): the cooling rate of the truncated distribution relative to the Maxwellian
    one (exact in a2, a3; to first order it is 1 + 3a2/16, i.e. granmix's (1 + 3c/32))."""
    _, _, zeta = moment_equations(dim)
    q, r = sp.div(sp.Poly(zeta, ALPHA, A2, A3), sp.Poly(1 - ALPHA**2, ALPHA, A2, A3))
    if not r.is_zero:
        raise AssertionError("zeta is not proportional to 1 - alpha^2")
    f = sp.lambdify([ALPHA, A2, A3], q.as_expr(), "mpmath")
    z, z0 = f(alpha, a2, a3), f(alpha, 0, 0)
    return z / z0   # ratio to the Maxwellian cooling rate


def van_noije_ernst(alpha, dim):
    """Linear a2 with a3 = 0 in closed form: 16(1−α)(1−2α²)/[9 + 24d + (8d − 41)α + 30α²(1−α)]
    (van Noije & Ernst, Granular Matter 1, 57 (1998); granmix docs/theory.md §2 gives c = 2 a2)."""
    a = mp.mpf(alpha)
    return 16 * (1 - a) * (1 - 2 * a**2) / (9 + 24 * dim + (8 * dim - 41) * a + 30 * a**2 * (1 - a))


ALPHAS = [mp.mpf(k) / 10 for k in range(1, 11)]


def table_rows(dims=(3, 2)):
    rows = []
    for dim in dims:
        for cl in CLOSURES:
            for al in ALPHAS:
                a2, a3 = solve(al, dim, cl)
                rows.append((dim, cl, al, a2, a3, cooling_rate_star(al, a2, a3, dim)))
    return rows


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", default=None)
    args = ap.parse_args(argv)
    rows = table_rows()
    if args.out is None:
        for r in rows:
            print("d=%d %-13s alpha=%.1f a2=% .10f a3=% .10f zeta/zeta_M=%.10f" % (r[0], r[1], r[2], r[3], r[4], r[5]))
        return
    with open(args.out, "w") as fh:
        fh.write(HEADER.format(date=datetime.date.today().isoformat(), out=args.out))
        fh.write("dimension,closure,alpha,a2,a3,zeta_over_zeta_maxwell\n")
        for r in rows:
            fh.write("%d,%s,%s,%s,%s,%s\n" % (r[0], r[1], mp.nstr(r[2], 3), mp.nstr(r[3], 17),
                                             mp.nstr(r[4], 17), mp.nstr(r[5], 17)))


HEADER = """\
# REFERENCE table (computed here, not transcribed): Sonine coefficients a2, a3 of the homogeneous
# cooling state of a one-component gas of smooth inelastic hard spheres (d = 3) / disks (d = 2).
# Generated {date} by: python tools/derive/single_gas_hcs.py --out {out}
# Derivation (tools/derive/single_gas_hcs.py docstring): f = f_M [1 + a2 S2(x) + a3 S3(x)], S_k = L_k^(d/2-1)(x),
# x = m V^2/(2T); exact HCS hierarchy  int V^(2k) J[f,f] = -k zeta n <V^(2k)>  (k = 1, 2, 3), i.e.
#   E4: int V^4 J - 2(d+2)(T/m)(1+a2) int V^2 J = 0,   E6: int V^6 J - 3(d+2)(d+4)(T/m)^2 (1+3a2-a3) int V^2 J = 0,
# collision moments exact (sympy engine, tools/derive/engine.py), solved in 30-digit mpmath by Newton
# continuation from alpha = 1 (a2 = a3 = 0).  Closures: linear = E4, E6 to first order in (a2, a3);
# quadratic = to second order (all products a_i a_j kept); full = untruncated E4, E6 (cubic);
# linear_a2 / quadratic_a2 = a3 = 0 and E4 alone to first / second order in a2 (linear_a2 is
# van Noije & Ernst's 16(1-a)(1-2a^2)/[9+24d+(8d-41)a+30a^2(1-a)], = c/2 of granmix).
# zeta_over_zeta_maxwell = cooling rate zeta(a2, a3)/zeta(0, 0) of the truncated f, exactly (d = 2 and 3)
#   1 + 3 a2/16 + a3/64 + 9 a2^2/1024 + 15 a2 a3/2048 + 35 a3^2/16384.
# Literature (Santos & Montanero, Granular Matter 11, 157 (2009); Brilliantov & Poschel, EPL 75, 188 (2006))
# could not be consulted here: no digits of theirs are transcribed in this file.
"""


if __name__ == "__main__":
    main()
