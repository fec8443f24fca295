"""Exact Sonine (Galerkin) approximations of the one-component ELASTIC hard-sphere gas.

Independent of KineticGas and of granmix: the bracket integrals are evaluated exactly (rational
numbers times one common irrational factor, which cancels in every ratio) with the collision
engine of :mod:`derive.engine`, for the Maxwellian weight exp(−v²) (m = 1, T = 1/2) and the
elastic equal-mass rule v1' = v1 − (σ̂·g)σ̂.  For the m-th approximation the trial space is
spanned by v^{2p}·(tensor) with p = 0 … m−1 (any polynomial basis of the same degree, e.g. the
Sonine polynomials S^(p), spans the same space, so the Galerkin solution is the same):

* self-diffusion (Lorentz operator of a mechanically identical tracer, X in the first slot only):
  ψ_p = v^{2p} v,          [D]_m / [D]_1
* shear viscosity (full linearized operator):  ψ_p = v^{2p} (vv − v²I/d),   [η]_m / [η]_1
* thermal conductivity (full linearized operator) on the heat functions orthogonal to the
  momentum invariant: ψ_p = (S^(p)-type) v with p = 1 … m, i.e. v^{2p} v − (projection on v),
                                                                               [λ]_m / [λ]_1

The m-th approximation is s^T Λ^{-1} s with the m×m Galerkin matrix Λ_pq = −∫ψ_p·L ψ_q f_M and
s_p = ∫ψ_p·(source) f_M (sources: v, vv − v²I/d, (v² − (d+2)/2) v); the ratio to m = 1 removes
every common factor.  Exact rationals (sympy).

Run:  python tools/derive/elastic_sonine.py [--mmax 5] [--dim 3]
"""
from __future__ import annotations

import argparse
import functools
import sys
from fractions import Fraction
from pathlib import Path

import sympy as sp

if __package__ in (None, ""):
    sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
    from derive import engine as E  # noqa: E402
    from derive.cache import disk_cache  # noqa: E402
else:
    from . import engine as E
    from .cache import disk_cache

_SUB = {E.s1: 1, E.s2: 1, E.h: sp.Rational(1, 2), E.w1: 1, E.w2: 1}


def _avg_rational(expr, dim) -> sp.Rational:
    """<expr>/(K_d sqrt(2)) for a1 = a2 = 1, w1 = w2 = 1 (even integrand), as an exact rational."""
    params, even, odd = E.average_dicts(expr, dim)
    if odd:
        raise ValueError("odd integrand")
    val = sp.Integer(0)
    for (par, n1, n2, nh, dkey), coeff in even.items():
        if any(par):
            raise ValueError("unexpected free parameters %r" % (params,))
        val += sp.Rational(coeff.numerator, coeff.denominator) * sp.Rational(1, 2) ** nh
    return sp.Rational(val)


def _vec(p, v: E.Vec):
    return (v @ v) ** p


@disk_cache
def _element(kind: str, p: int, q: int, dim: int) -> sp.Rational:
    """−∫ψ_p · L ψ_q f_M up to the common factor; kind in {'diffusion', 'viscosity', 'heat'}."""
    V1, V2, V1P, V2P = E.V1, E.V2, E.V1P.__class__(E.V1P.comps), E.V2P
    V1P = E.Vec({k: sp.sympify(c).subs({E.w1: 1}) for k, c in E.V1P.comps.items()})
    V2P = E.Vec({k: sp.sympify(c).subs({E.w2: 1}) for k, c in E.V2P.comps.items()})
    if kind == "diffusion":
        # ∫ψ_p(v1)·J[f_M ψ_q, f_M] : weak form, X in slot 1 only
        integ = (_vec(p, V1P) * _vec(q, V1) * (V1P @ V1) - _vec(p, V1) * _vec(q, V1) * (V1 @ V1))
    elif kind == "viscosity":
        def psi(a, b, pa, pb):   # ψ_pa(a) : ψ_pb(b)
            return _vec(pa, a) * _vec(pb, b) * E.traceless_contract(a, b, dim)
        # ∫ψ_p·(J[f_Mψ_q, f_M] + J[f_M, f_Mψ_q]) = <[ψ_p(v1') − ψ_p(v1)] : (ψ_q(v1) + ψ_q(v2))>
        integ = (psi(V1P, V1, p, q) - psi(V1, V1, p, q) + psi(V1P, V2, p, q) - psi(V1, V2, p, q))
    elif kind == "heat":
        def psi(a, b, pa, pb):
            return _vec(pa, a) * _vec(pb, b) * (a @ b)
        integ = (psi(V1P, V1, p, q) - psi(V1, V1, p, q) + psi(V1P, V2, p, q) - psi(V1, V2, p, q))
    else:
        raise ValueError(kind)
    return -_avg_rational(sp.expand(integ), dim)


def _gauss_moment(k: int, dim: int) -> sp.Rational:
    """∫ v^{2k} φ(v) dv for φ ∝ exp(−v²) normalized: Γ(d/2+k)/Γ(d/2)."""
    return sp.Mul(*[sp.Rational(dim, 2) + i for i in range(k)])


def _heat_transform(mmax: int, dim: int):
    """Coefficients of the heat basis h_p = v^{2p} v − c_p v (p = 1..m), orthogonal to v
    (the momentum invariant) in the Maxwellian inner product: c_p = <v^{2p+2}>/<v²>."""
    return {p: _gauss_moment(p + 1, dim) / _gauss_moment(1, dim) for p in range(1, mmax + 1)}


@functools.lru_cache(maxsize=None)
def galerkin_matrix(kind: str, m: int, dim: int = 3) -> sp.Matrix:
    if kind in ("diffusion", "viscosity"):
        return sp.Matrix(m, m, lambda i, j: _element(kind, i, j, dim))
    c = _heat_transform(m, dim)
    # h_p = v^{2p}v − c_p v ;  L is linear and L v = 0 (momentum), so
    # <h_p, L h_q> = <v^{2p}v, L v^{2q}v> − c_p <v, L v^{2q}v>, and <v, L ·> = 0 by symmetry
    return sp.Matrix(m, m, lambda i, j: _element("heat", i + 1, j + 1, dim))


def source_vector(kind: str, m: int, dim: int = 3) -> sp.Matrix:
    """s_p = <ψ_p, source> (Maxwellian average): the source is v (diffusion), R(v) = vv − v²I/d
    (viscosity), (v² − (d+2)/2) v (heat; its projection on the momentum invariant vanishes)."""
    g = lambda k: _gauss_moment(k, dim)  # noqa: E731
    if kind == "diffusion":
        return sp.Matrix([g(p + 1) for p in range(m)])
    if kind == "viscosity":
        return sp.Matrix([(1 - sp.Rational(1, dim)) * g(p + 2) for p in range(m)])
    return sp.Matrix([g(p + 2) - sp.Rational(dim + 2, 2) * g(p + 1) for p in range(1, m + 1)])


def galerkin_value(kind: str, m: int, dim: int = 3) -> sp.Rational:
    """s^T Λ^{-1} s: the m-th approximation of the coefficient up to a common factor (the flux
    is the projection of the solution on the source function in all three cases)."""
    A = galerkin_matrix(kind, m, dim)
    s = source_vector(kind, m, dim)
    return sp.Rational((s.T * A.LUsolve(s))[0, 0])


def ratio(kind: str, m: int, dim: int = 3) -> sp.Rational:
    """[X]_m / [X]_1 (exact rational), X = D (self-diffusion), η, λ."""
    return sp.Rational(galerkin_value(kind, m, dim) / galerkin_value(kind, 1, dim))


def table(mmax: int, dim: int = 3):
    return {k: {m: ratio(k, m, dim) for m in range(1, mmax + 1)} for k in ("diffusion", "viscosity", "heat")}


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--mmax", type=int, default=4)
    ap.add_argument("--dim", type=int, default=3)
    a = ap.parse_args(argv)
    for kind, vals in table(a.mmax, a.dim).items():
        for m, r in vals.items():
            print("%-10s m=%d  %s = %.12f" % (kind, m, r, float(r)))


if __name__ == "__main__":
    main()
