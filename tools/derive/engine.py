"""Closed-form evaluation of inelastic-Boltzmann collision integrals in dimension d.

The central object is the *collision average* of a polynomial integrand ``P``:

    <P> := ∫dv1 ∫dv2 φ_{a1}(v1) φ_{a2}(v2) ∫dσ̂ Θ(σ̂·g)(σ̂·g) P(v1, v2, σ̂),

with normalized Gaussians φ_a(v) = (a/π)^{d/2} exp(−a v²), g = v1 − v2, and σ̂ running
over the unit sphere S^{d−1}.  ``P`` is a polynomial in the dot products of the named
vectors v1, v2, σ̂ (the post-collisional velocities v1', v2' are linear combinations of
these, see :data:`V1P`, :data:`V2P`).  The dimension d may be the symbol :data:`d` or an
integer >= 2.

Method (exact):

1. Change variables to G = (a1 v1 + a2 v2)/(a1 + a2) and g; then
   a1 v1² + a2 v2² = A G² + b g² with A = a1 + a2, b = a1 a2/A (unit Jacobian), i.e.
   G and g are independent isotropic Gaussians; v1 = G + (a2/A) g, v2 = G − (a1/A) g.
2. For fixed g and σ̂ use the orthonormal frame ĝ, ê (the unit vector along the part of
   σ̂ orthogonal to ĝ) and the remaining (d − 2)-dimensional subspace:
   σ̂ = cosχ ĝ + sinχ ê,  G = G1 ĝ + G2 ê + G⊥.  Then
   E[G1^{2k}] = E[G2^{2k}] = (2k−1)!!/(2A)^k,   E[|G⊥|^{2k}] = ((d−2)/2)_k / A^k.
3. Hemisphere integral on S^{d−1} (measure sin^{d−2}χ dχ dΩ_{d−2}):
   ∫dσ̂ Θ(cosχ) cos^k χ sin^{2m} χ = π^{(d−1)/2} Γ((k+1)/2) ((d−1)/2)_m / Γ((k+2m+d)/2).
4. Radial moment of g:  E[|g|^p] = b^{−p/2} Γ((d+p)/2)/Γ(d/2).

Every monomial of an integrand that is even in σ̂ (all physical ones) gives
K_d · sqrt(1/a1 + 1/a2) · (rational function of a1, a2, d), with
K_d = π^{(d−1)/2}/Γ(d/2).  Integrands odd in σ̂ give K_d · sqrt(π) · (rational).

The moment of each monomial in the five basic dot products
(v1·v1, v1·v2, v2·v2, v1·σ̂, v2·σ̂) is cached, so integrals sharing monomials are cheap.
"""
from __future__ import annotations

from functools import lru_cache
from typing import Iterable, Mapping

import sympy as sp
from sympy.polys.domains import QQ
from sympy.polys.rings import ring

__all__ = [
    "d", "a1", "a2", "w1", "w2", "v1v1", "v1v2", "v2v2", "v1s", "v2s", "BASE_DOTS",
    "Vec", "V1", "V2", "SIG", "G", "SG", "V1P", "V2P",
    "K", "rf", "traceless_contract", "sonine_weight", "truncate",
    "average", "average_parts", "average_dicts", "dict_to_expr", "rational_combine",
    "s1", "s2", "h", "to_numpy",
]

# ---------------------------------------------------------------------------------------
# symbols
# ---------------------------------------------------------------------------------------
#: symbolic spatial dimension
d = sp.Symbol("d", positive=True)
#: Gaussian exponents of the v1 and v2 weights: φ_a(v) ∝ exp(−a v²); physically a = m/(2T)
a1, a2 = sp.symbols("a1 a2", positive=True)
#: collision-rule coefficients: v1' = v1 − w1 (σ̂·g) σ̂,  v2' = v2 + w2 (σ̂·g) σ̂
#: (physically w1 = μ_ji (1+α_ij), w2 = μ_ij (1+α_ij))
w1, w2 = sp.symbols("w1 w2", real=True)

#: the five basic dot products (σ̂·σ̂ = 1)
v1v1, v1v2, v2v2, v1s, v2s = sp.symbols("v1v1 v1v2 v2v2 v1s v2s", real=True)
BASE_DOTS = (v1v1, v1v2, v2v2, v1s, v2s)

_DOT = {
    ("v1", "v1"): v1v1, ("v1", "v2"): v1v2, ("v2", "v1"): v1v2, ("v2", "v2"): v2v2,
    ("v1", "s"): v1s, ("s", "v1"): v1s, ("v2", "s"): v2s, ("s", "v2"): v2s,
    ("s", "s"): sp.Integer(1),
}


class Vec:
    """A vector written as a linear combination of the named vectors v1, v2 and σ̂ ('s').

    Coefficients are arbitrary sympy scalars (they may contain dot products, e.g. the
    (σ̂·g) in v1').  ``a @ b`` (or ``a.dot(b)``) returns the scalar product as a
    polynomial in the basic dot-product symbols :data:`BASE_DOTS`.

    >>> (V1 - V2) @ (V1 - V2)
    v1v1 - 2*v1v2 + v2v2
    """

    __slots__ = ("comps",)

    def __init__(self, comps: Mapping[str, object]):
        self.comps = {}
        for k, v in comps.items():
            if k not in ("v1", "v2", "s"):
                raise ValueError(f"unknown basis vector {k!r}")
            v = sp.sympify(v)
            if v != 0:
                self.comps[k] = v

    def __add__(self, other: "Vec") -> "Vec":
        out = dict(self.comps)
        for k, v in other.comps.items():
            out[k] = out.get(k, 0) + v
        return Vec(out)

    def __neg__(self) -> "Vec":
        return Vec({k: -v for k, v in self.comps.items()})

    def __sub__(self, other: "Vec") -> "Vec":
        return self + (-other)

    def __mul__(self, scalar) -> "Vec":
        scalar = sp.sympify(scalar)
        return Vec({k: scalar * v for k, v in self.comps.items()})

    __rmul__ = __mul__

    def __truediv__(self, scalar) -> "Vec":
        return self * (1 / sp.sympify(scalar))

    def dot(self, other: "Vec") -> sp.Expr:
        tot = sp.Integer(0)
        for ka, ca in self.comps.items():
            for kb, cb in other.comps.items():
                tot += ca * cb * _DOT[(ka, kb)]
        return sp.expand(tot)

    __matmul__ = dot

    def sq(self) -> sp.Expr:
        """|self|²"""
        return self.dot(self)

    def __repr__(self) -> str:
        return "Vec(" + " + ".join(f"({v})*{k}" for k, v in self.comps.items()) + ")"


V1 = Vec({"v1": 1})
V2 = Vec({"v2": 1})
SIG = Vec({"s": 1})
#: relative velocity g = v1 − v2
G = V1 - V2
#: σ̂·g
SG = SIG @ G
#: post-collisional velocities of the smooth inelastic hard-sphere rule
V1P = V1 - w1 * SG * SIG
V2P = V2 + w2 * SG * SIG


def K(dim=d) -> sp.Expr:
    """K_d = π^{(d−1)/2} / Γ(d/2)  (K_2 = √π, K_3 = 2√π)."""
    dim = sp.sympify(dim)
    return sp.pi ** ((dim - 1) / 2) / sp.gamma(dim / 2)


def rf(x, n: int) -> sp.Expr:
    """Rising factorial (x)_n = x (x+1) ... (x+n−1) as an explicit product (n >= 0)."""
    out = sp.Integer(1)
    for i in range(n):
        out *= (x + i)
    return out


def traceless_contract(a: Vec, b: Vec, dim=d) -> sp.Expr:
    """R(a):R(b) with R(a) = a a − a² I/d, i.e. (a·b)² − a² b²/d."""
    return sp.expand((a @ b) ** 2 - (a @ a) * (b @ b) / dim)


def sonine_weight(c, y, dim=d) -> sp.Expr:
    """1 + (c/4)(y² − (d+2) y + d(d+2)/4): the reference distribution is φ × this."""
    return 1 + c / 4 * (y ** 2 - (dim + 2) * y + dim * (dim + 2) / sp.Integer(4))


def truncate(expr, params: Iterable[sp.Symbol], order: int = 1) -> sp.Expr:
    """Drop all terms of total degree > ``order`` in ``params`` (e.g. c_i c_j, c_i²)."""
    params = tuple(params)
    if not params:
        return expr
    eps = sp.Dummy("eps")
    e = sp.expand(sp.sympify(expr).subs({p: eps * p for p in params}, simultaneous=True))
    poly = sp.Poly(e, eps)
    out = sp.Integer(0)
    for (k,), coeff in poly.terms():
        if k <= order:
            out += coeff
    return out


# ---------------------------------------------------------------------------------------
# moments of monomials (sparse polynomial arithmetic, no rational-function gcds)
# ---------------------------------------------------------------------------------------
#: variables of the averaged results: s1 = 1/a1, s2 = 1/a2, h = 1/(s1 + s2)
#: (so 1/A = s1 s2 h, a1/A = s2 h, a2/A = s1 h, 1/b = s1 + s2 = 1/h)
s1, s2, h = sp.symbols("s1 s2 h", positive=True)


@lru_cache(maxsize=None)
def _coord_ring():
    """Basic dot products in the (ĝ, ê, ⊥) frame, as elements of QQ[G1,G2,Q,s,c,g,B1,B2]."""
    R, G1, G2, Q, s, c, g, B1, B2 = ring("G1 G2 Q s c g B1 B2", QQ)
    x1 = G1 + B2 * g         # ĝ-component of v1   (B2 = a2/A)
    y1 = G1 - B1 * g         # ĝ-component of v2   (B1 = a1/A)
    perp = G2 ** 2 + Q       # |G2 ê + G⊥|²
    return R, (x1 ** 2 + perp, x1 * y1 + perp, y1 ** 2 + perp, x1 * c + G2 * s, y1 * c + G2 * s)


@lru_cache(maxsize=None)
def _coord_power(i: int, e: int):
    R, coords = _coord_ring()
    if e == 0:
        return R.one
    if e == 1:
        return coords[i]
    return _coord_power(i, e - 1) * coords[i]


def _dfact_odd(n: int) -> int:
    """(n−1)!! for even n >= 0 (moment E[x^n] of N(0,1))."""
    out = 1
    for i in range(n - 1, 0, -2):
        out *= i
    return out


class _DimFactor:
    """Products  2^{-n} Π_j (d + j)^{e_j}  for symbolic d (key = sorted ((j, e_j), ...)),
    or plain rationals for a numeric dimension."""

    def __init__(self, dim):
        self.dim = dim
        self.symbolic = dim == d

    def make(self, linear_js: dict):
        """linear_js: {j: exponent} for the factors (d + j); returns (rational, key)."""
        if self.symbolic:
            return QQ(1), tuple(sorted((j, e) for j, e in linear_js.items() if e))
        val = QQ(1)
        for j, e in linear_js.items():
            x = QQ(int(self.dim) + j)
            if x == 0:
                if e > 0:
                    return QQ(0), ()
                raise ZeroDivisionError(f"factor d{j:+d} vanishes in the denominator")
            val *= x ** e
        return val, ()


@lru_cache(maxsize=None)
def _dim_factor(eq: int, m: int, k: int, p: int, dim):
    """((d−2)/2)_eq ((d−1)/2)_m Γ((d+p)/2)/Γ((d+k+2m)/2) -> (rational, dkey)."""
    if (p - k) % 2:
        raise AssertionError("parity mismatch between |g| and cos(chi) powers")
    js: dict = {}
    two = 0  # power of 1/2
    for i in range(eq):                     # ((d−2)/2)_eq = Π (d − 2 + 2i)/2
        js[2 * i - 2] = js.get(2 * i - 2, 0) + 1
        two += 1
    for i in range(m):                      # ((d−1)/2)_m = Π (d − 1 + 2i)/2
        js[2 * i - 1] = js.get(2 * i - 1, 0) + 1
        two += 1
    n = (p - k - 2 * m) // 2                # Γ(x+n)/Γ(x), x = (d+k+2m)/2, x + n = (d+p)/2
    if n >= 0:
        for i in range(n):
            jj = k + 2 * m + 2 * i
            js[jj] = js.get(jj, 0) + 1
            two += 1
    else:
        for i in range(-n):
            jj = p + 2 * i
            js[jj] = js.get(jj, 0) - 1
            two -= 1
    val, key = _DimFactor(dim).make(js)
    return val / QQ(2) ** two if two >= 0 else val * QQ(2) ** (-two), key


@lru_cache(maxsize=None)
def _monomial_moment(monom: tuple, dim) -> tuple:
    """Moments of v1v1^e0 v1v2^e1 v2v2^e2 v1s^e3 v2s^e4 (``monom`` = exponents).

    Returns (even, odd): dicts {(n_s1, n_s2, n_h, dkey): rational} with
    <monomial> = K_d [sqrt(s1+s2) Σ_even r s1^a s2^b h^c D + sqrt(π) Σ_odd ...], where
    D = Π_j (d + j)^{e_j} for dkey = ((j, e_j), ...) (empty for numeric d); the exponent
    of h may be negative (h^{−1} = s1 + s2).
    """
    prod = _coord_power(0, monom[0])
    for i in range(1, 5):
        if monom[i]:
            prod = prod * _coord_power(i, monom[i])
    even: dict = {}
    odd: dict = {}
    for (e1, e2, eq, es, ec, eg, eb1, eb2), coeff in prod.items():
        if e1 % 2 or e2 % 2:
            continue  # odd Gaussian moments vanish
        if es % 2:  # cannot happen: s only appears as G2*s
            raise AssertionError("odd power of sin(chi) with even power of G2")
        m = es // 2
        k = ec + 1   # one extra cos(chi) from the weight (σ̂·g)
        p = eg + 1   # one extra |g| from the weight (σ̂·g)
        nA = (e1 + e2) // 2 + eq     # powers of 1/A = s1 s2 h
        num = QQ(_dfact_odd(e1) * _dfact_odd(e2), 2 ** ((e1 + e2) // 2)) * coeff
        if k % 2:   # Γ((k+1)/2) = ((k−1)/2)!  and  b^{−p/2} = sqrt(1/b) h^{−(p−1)/2}
            num *= QQ(int(sp.factorial((k - 1) // 2)))
            nh = nA + eb1 + eb2 - (p - 1) // 2
            target = even
        else:       # Γ((k+1)/2) = √π (k−1)!!/2^{k/2};  p even:  b^{−p/2} = h^{−p/2}
            num *= QQ(_dfact_odd(k), 2 ** (k // 2))
            nh = nA + eb1 + eb2 - p // 2
            target = odd
        val, dkey = _dim_factor(eq, m, k, p, dim)
        if not val:
            continue
        key = (nA + eb2, nA + eb1, nh, dkey)
        target[key] = target.get(key, QQ(0)) + num * val
    even = {k_: v for k_, v in even.items() if v}
    odd = {k_: v for k_, v in odd.items() if v}
    return even, odd


def _laurent_terms(expr):
    """Expr -> (symbols, {exponent tuple (may be negative): rational}) for an expression
    that is polynomial in BASE_DOTS and Laurent-polynomial in every other symbol.
    The first five symbols are always BASE_DOTS."""
    expr = sp.sympify(expr)
    inv = {}
    for pw in expr.atoms(sp.Pow):
        if (pw.base.is_Symbol and pw.base not in BASE_DOTS and pw.exp.is_Integer
                and pw.exp < 0 and pw.base not in inv):
            inv[pw.base] = sp.Dummy("inv_" + pw.base.name)
    if inv:
        expr = expr.replace(lambda e: e.is_Pow and e.base in inv and e.exp.is_Integer and e.exp < 0,
                            lambda e: inv[e.base] ** (-e.exp))
    free = expr.free_symbols - set(BASE_DOTS) - set(inv.values())
    params = tuple(sorted(free | set(inv), key=lambda s_: s_.name))
    gens = list(BASE_DOTS) + list(params) + [inv[p_] for p_ in params if p_ in inv]
    R = ring(gens, QQ)[0]
    try:
        poly = R.from_expr(expr)
    except ValueError as exc:
        raise ValueError("integrand must be a (Laurent) polynomial in its symbols; "
                         "factors like 1/(d+2) are not supported") from exc
    npar = len(params)
    inv_pos = {params.index(p_): 5 + npar + i
               for i, p_ in enumerate([p_ for p_ in params if p_ in inv])}
    out: dict = {}
    for expv, coeff in poly.items():
        ex = list(expv[:5 + npar])
        for ip, pos in inv_pos.items():
            ex[5 + ip] -= expv[pos]
        key = tuple(ex)
        out[key] = out.get(key, QQ(0)) + coeff
    return tuple(BASE_DOTS) + params, {k_: v for k_, v in out.items() if v}


def average_dicts(expr, dim=d, truncate_in=(), order: int = 1):
    """Core routine.  Returns (params, even, odd) where even/odd are dicts
    {(param exponents, n_s1, n_s2, n_h, dkey): rational} such that

        <expr> = K_d [sqrt(s1+s2) Σ_even r Π params^e s1^a s2^b h^c Π_j (d+j)^{e_j}
                      + sqrt(π) Σ_odd (...)],

    s1 = 1/a1, s2 = 1/a2, h = 1/(s1+s2), dkey = ((j, e_j), ...).  ``expr`` must be
    polynomial in :data:`BASE_DOTS` and Laurent-polynomial in all other symbols (including
    d, for symbolic dimension).  Terms of total degree > ``order`` in the symbols
    ``truncate_in`` are dropped before integration.
    """
    dim = sp.sympify(dim)
    expr = sp.sympify(expr)
    if dim != d:
        expr = expr.subs(d, dim)
    syms, terms = _laurent_terms(expr)
    params = syms[5:]
    tidx = [5 + params.index(t) for t in truncate_in if t in params]
    even: dict = {}
    odd: dict = {}
    for expv, coeff in terms.items():
        if tidx and sum(expv[i] for i in tidx) > order:
            continue
        me, mo = _monomial_moment(tuple(expv[:5]), dim)
        par = tuple(expv[5:])
        for srcd, dst in ((me, even), (mo, odd)):
            for key, val in srcd.items():
                kk = (par,) + key
                dst[kk] = dst.get(kk, QQ(0)) + coeff * val
    even = {k_: v for k_, v in even.items() if v}
    odd = {k_: v for k_, v in odd.items() if v}
    return params, even, odd


def dict_to_expr(params, dct) -> sp.Expr:
    """Convert a dict from :func:`average_dicts` to a sympy expression in params, s1, s2, h, d."""
    terms = []
    for (par, n1, n2, nh, dkey), coeff in dct.items():
        mono = sp.Integer(1)
        for sym, e in zip(params, par):
            if e:
                mono *= sym ** e
        mono *= s1 ** n1 * s2 ** n2 * h ** nh
        for j, e in dkey:
            mono *= (d + j) ** e
        terms.append(QQ.to_sympy(coeff) * mono)
    return sp.Add(*terms)


def rational_combine(params, dct, subs: dict, gens):
    """Substitute rational expressions for all atoms of a dict from :func:`average_dicts`
    and combine to a single fraction, using only polynomial arithmetic.

    ``subs`` maps each parameter symbol and s1, s2, h to a rational expression in
    ``gens`` (parameters missing from ``subs`` are kept, and must then be in ``gens``);
    the factors (d + j) become polynomials in d (d must be in ``gens`` if it occurs).
    Returns (numerator, denominator) as sympy expressions, with every factor of the
    (fully factored) denominator cancelled from the numerator where possible.
    """
    P = ring(list(gens), QQ)[0]
    atoms = list(params) + [s1, s2, h]
    natoms = len(atoms)

    def nd(expr):
        num, den = sp.fraction(sp.together(sp.sympify(expr)))
        return P.from_expr(sp.expand(num)), P.from_expr(sp.expand(den))

    used = [any(key[0][a] for key in dct) for a in range(len(params))] + [True] * 3
    ND = [nd(subs.get(a, a)) if u else (P.one, P.one) for a, u in zip(atoms, used)]
    dlist = sorted({j for key in dct for j, _ in key[4]})
    for j in dlist:
        ND.append((P.from_expr(d + j), P.one))
    dpos = {j: natoms + i for i, j in enumerate(dlist)}
    nat = len(ND)

    def full_exps(key):
        par, n1, n2, nh, dkey = key
        ex = list(par) + [n1, n2, nh] + [0] * len(dlist)
        for j, e in dkey:
            ex[dpos[j]] += e
        return ex

    items = [(full_exps(k_), v) for k_, v in dct.items()]
    if not items:
        return sp.Integer(0), sp.Integer(1)
    emax = [max(0, max(ex[a] for ex, _ in items)) for a in range(nat)]
    emin = [min(0, min(ex[a] for ex, _ in items)) for a in range(nat)]

    cache: dict = {}

    def pw(a, which, e):
        if e == 0:
            return P.one
        key = (a, which, e)
        if key not in cache:
            cache[key] = ND[a][which] ** e
        return cache[key]

    # atoms whose numerator and denominator are monomials are handled by exponent
    # arithmetic; terms are grouped by the exponents of the remaining ("expensive") atoms
    def as_monomial(poly):
        if len(poly) != 1:
            return None
        (mon, cf), = poly.items()
        return mon, cf

    cheap = {}
    for a in range(nat):
        mn, md = as_monomial(ND[a][0]), as_monomial(ND[a][1])
        if mn is not None and md is not None:
            cheap[a] = (mn, md)
    expensive = [a for a in range(nat) if a not in cheap]
    ngens = len(P.gens)
    groups: dict = {}
    for ex, coeff in items:
        mon = [0] * ngens
        cf = coeff
        for a, ((mn, cn), (md, cd)) in cheap.items():
            en, ed = ex[a] - emin[a], emax[a] - ex[a]
            if en:
                cf *= cn ** en
                for g_, k_ in enumerate(mn):
                    mon[g_] += k_ * en
            if ed:
                cf *= cd ** ed
                for g_, k_ in enumerate(md):
                    mon[g_] += k_ * ed
        gkey = tuple(ex[a] for a in expensive)
        grp = groups.setdefault(gkey, {})
        mon = tuple(mon)
        grp[mon] = grp.get(mon, QQ(0)) + cf
    num = P.zero
    for gkey, grp in groups.items():
        t = P.from_dict({k_: v for k_, v in grp.items() if v})
        if not t:
            continue
        for a, e in zip(expensive, gkey):
            t = t * pw(a, 0, e - emin[a]) * pw(a, 1, emax[a] - e)
        num += t
    # denominator as a list of irreducible factors with multiplicities
    den_factors: dict = {}
    const = QQ(1)
    for a in range(nat):
        for which, mult in ((1, emax[a]), (0, -emin[a])):
            if mult == 0:
                continue
            c0, fl = ND[a][which].factor_list()
            const *= c0 ** mult
            for f, m in fl:
                den_factors[f] = den_factors.get(f, 0) + m * mult
    den = P.ground_new(const)
    for f, mult in den_factors.items():
        while mult > 0:
            q, r = num.div(f)
            if r:
                break
            num = q
            mult -= 1
        if mult:
            den = den * f ** mult
    return num.as_expr(), den.as_expr()


def average_parts(expr, dim=d, truncate_in=(), order: int = 1) -> tuple:
    """(R_even, R_odd) with <expr> = K_d [sqrt(s1+s2) R_even + sqrt(π) R_odd], both as
    sympy expressions in the other symbols, d, and s1 = 1/a1, s2 = 1/a2, h = 1/(s1+s2)."""
    params, even, odd = average_dicts(expr, dim, truncate_in, order)
    return dict_to_expr(params, even), dict_to_expr(params, odd)


def average(expr, dim=d) -> sp.Expr:
    """The collision average <expr> (see module docstring), in terms of a1, a2.

    >>> sp.simplify(average(SG**2, 3) / (sp.sqrt(1/a1 + 1/a2)**3))   # <|σ̂·g|^3> = K_d b^{-3/2}
    2*sqrt(pi)
    """
    dim = sp.sympify(dim)
    params, even, odd = average_dicts(expr, dim)
    sub = {s1: 1 / a1, s2: 1 / a2, h: a1 * a2 / (a1 + a2)}
    gens = sorted((set(params) | {a1, a2} | ({d} if dim == d else set())) - {s1, s2, h},
                  key=lambda s_: s_.name)
    out = []
    for dct in (even, odd):
        n_, d_ = rational_combine(params, dct, sub, gens)
        out.append(sp.factor(n_) / sp.factor(d_))
    return K(dim) * (sp.sqrt(1 / a1 + 1 / a2) * out[0] + sp.sqrt(sp.pi) * out[1])


def to_numpy(expr, params: Mapping[sp.Symbol, float] | None = None):
    """Lambdify a polynomial in the basic dot products into f(v1, v2, s) on numpy arrays.

    ``v1, v2, s`` are arrays of shape (N, dim); ``params`` substitutes numbers for all
    other symbols first.  Used to Monte-Carlo the *same* integrand that the engine
    integrates (see check_numeric.py).
    """
    import numpy as np

    e = sp.sympify(expr)
    if params:
        e = e.subs(dict(params))
    f = sp.lambdify(BASE_DOTS, e, "numpy")

    def func(v1, v2, s):
        dots = (np.einsum("ij,ij->i", v1, v1), np.einsum("ij,ij->i", v1, v2),
                np.einsum("ij,ij->i", v2, v2), np.einsum("ij,ij->i", v1, s),
                np.einsum("ij,ij->i", v2, s))
        out = f(*dots)
        return np.broadcast_to(out, dots[0].shape).astype(float)

    return func
