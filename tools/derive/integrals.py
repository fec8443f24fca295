"""Named collision integrals of the Chapman–Enskog theory of a dilute granular binary mixture.

All results are exact sympy expressions in *dimensional* variables, general dimension d
(pass ``dim=2`` or ``dim=3`` for a number), to first order in the cumulants c_i, c_j by
default (``linear=False`` keeps the exact, unexpanded polynomial: c_i c_j, c_i² terms).

Conventions (see README.md):

* species i (velocity v1) and j (velocity v2), masses m_i, m_j, temperatures T_i, T_j,
  densities n_i, n_j, contact diameter σ_ij, restitution α_ij, μ_ij = m_i/(m_i+m_j);
* v1' = v1 − μ_ji(1+α_ij)(σ̂·g)σ̂,  g = v1 − v2;
* weak form: ∫dv1 ψ(v1) J_ij[F,G] = σ_ij^{d−1} ∫dv1 dv2 F(v1) G(v2) ∫dσ̂ Θ(σ̂·g)(σ̂·g)[ψ(v1') − ψ(v1)];
* f_i(V) = n_i (m_i/(2πT_i))^{d/2} e^{−y_i}[1 + (c_i/4)(y_i² − (d+2)y_i + d(d+2)/4)],
  y_i = m_iV²/(2T_i);  f_{i,M} = the same with c_i = 0;
* R_i(V) = m_i(VV − V²I/d),  S_i(V) = m_iV²/2 − (d+2)T_i/2.

``pair='ij'`` means two different species; ``pair='ii'`` a self-collision term (then all
j-quantities are replaced by i-quantities: m_j→m_i, T_j→T_i, n_j→n_i, c_j→c_i, and
σ_ij→σ_ii, α_ij→α_ii, so μ = 1/2).

Every result has the form K_d n_i n_j σ^{d−1} sqrt(2T_i/m_i + 2T_j/m_j) × (rational
function), K_d = π^{(d−1)/2}/Γ(d/2).
"""
from __future__ import annotations

import sympy as sp

from . import engine as E
from .cache import disk_cache

__all__ = [
    "d", "m_i", "m_j", "T_i", "T_j", "n_i", "n_j", "c_i", "c_j",
    "sigma_ij", "alpha_ij", "sigma_ii", "alpha_ii",
    "collision_integral", "moment_integral",
    "second_moment", "cooling_rate", "fourth_moment",
    "first_ij", "second_ij", "self_ii", "KINDS",
    "mass_first_ij", "mass_second_ij", "mass_self_ii",
    "viscosity_first_ij", "viscosity_second_ij", "viscosity_self_ii",
    "heat_first_ij", "heat_second_ij", "heat_self_ii",
    "heat_mass_first_ij", "heat_mass_second_ij", "heat_mass_self_ii",
    "tidy", "numeric",
]

d = E.d
m_i, m_j, T_i, T_j, n_i, n_j = sp.symbols("m_i m_j T_i T_j n_i n_j", positive=True)
c_i, c_j = sp.symbols("c_i c_j", real=True)
sigma_ij, alpha_ij, sigma_ii, alpha_ii = sp.symbols(
    "sigma_ij alpha_ij sigma_ii alpha_ii", positive=True)

_SELF = {m_j: m_i, T_j: T_i, n_j: n_i, c_j: c_i, sigma_ij: sigma_ii, alpha_ij: alpha_ii}


def _check_pair(pair: str) -> None:
    if pair not in ("ij", "ii"):
        raise ValueError("pair must be 'ij' or 'ii'")


def tidy(expr, cs=(c_i, c_j)) -> sp.Expr:
    """Write a rational function as Σ_k (c-monomial)_k × factor(coefficient_k)."""
    expr = sp.together(sp.sympify(expr))
    num, den = sp.fraction(expr)
    cs = tuple(c for c in cs if expr.has(c))
    if not cs:
        return sp.factor(num / den)
    poly = sp.Poly(sp.expand(num), *cs)
    out = sp.Integer(0)
    for monom, coeff in poly.terms():
        mono = sp.Integer(1)
        for c, e in zip(cs, monom):
            mono *= c ** e
        out += mono * sp.factor(coeff / den)
    return out


def collision_integral(integrand, pair: str = "ij", dim=d, linear: bool = True) -> sp.Expr:
    """σ^{d−1} n_i n_j <integrand>, in physical variables.

    ``integrand`` is a polynomial in the basic dot products (build it from
    :data:`engine.V1`, :data:`engine.V2`, :data:`engine.V1P`, ...), and it must already
    contain the polynomial factors of F(v1)/φ_i(v1) and G(v2)/φ_j(v2) and the bracket
    [ψ(v1') − ψ(v1)] (contracted, for vector/tensor ψ).  The v1 Gaussian is at (m_i, T_i),
    the v2 Gaussian at (m_j, T_j); w1, w2 are replaced by μ_ji(1+α_ij), μ_ij(1+α_ij).
    With ``linear`` only terms of total degree <= 1 in (c_i, c_j) are kept.
    """
    _check_pair(pair)
    dim = sp.sympify(dim)
    expr = sp.sympify(integrand)
    if pair == "ii":
        expr = expr.subs(_SELF, simultaneous=True)
    cs = (c_i,) if pair == "ii" else (c_i, c_j)
    params, even, odd = E.average_dicts(expr, dim, cs if linear else (), 1)
    if odd:
        raise ValueError("integrand is odd in sigma-hat; not a physical collision integral")
    mj, Tj, sig, alp = (m_i, T_i, sigma_ii, alpha_ii) if pair == "ii" else (m_j, T_j, sigma_ij, alpha_ij)
    nj = n_i if pair == "ii" else n_j
    sub = {E.a1: m_i / (2 * T_i), E.a2: mj / (2 * Tj),
           E.s1: 2 * T_i / m_i, E.s2: 2 * Tj / mj, E.h: m_i * mj / (2 * (T_i * mj + Tj * m_i)),
           E.w1: mj * (1 + alp) / (m_i + mj), E.w2: m_i * (1 + alp) / (m_i + mj)}
    gens = [m_i, T_i, alp] + ([] if pair == "ii" else [m_j, T_j]) + ([d] if dim == d else [])
    # group by powers of the cumulants and simplify each coefficient separately
    cidx = [params.index(c) for c in cs if c in params]
    groups: dict = {}
    for key, coeff in even.items():
        par = list(key[0])
        ckey = tuple(par[i] for i in cidx)
        for i in cidx:
            par[i] = 0
        groups.setdefault(ckey, {})[(tuple(par),) + key[1:]] = coeff
    rat = sp.Integer(0)
    for ckey, dct in sorted(groups.items()):
        num, den = E.rational_combine(params, dct, sub, gens)
        mono = sp.Integer(1)
        for i, k in zip(cidx, ckey):
            mono *= params[i] ** k
        rat += mono * sp.factor(num) / sp.factor(den)
    pref = E.K(dim) * n_i * nj * sig ** (dim - 1) * sp.sqrt(2 * T_i / m_i + 2 * Tj / mj)
    return pref * rat


# ---------------------------------------------------------------------------------------
# building blocks
# ---------------------------------------------------------------------------------------
def _W(v: E.Vec, a, c, dim):
    """Polynomial factor of the reference distribution, f/(n φ), with y = a V² and
    a = m/(2T) the exponent of the Gaussian (engine.a1 for species i, engine.a2 for j)."""
    return E.sonine_weight(c, a * v.sq(), dim)


def _S(v: E.Vec, m, T, dim):
    """S(V) = m V²/2 − (d+2) T/2."""
    return m * v.sq() / 2 - (dim + 2) * T / 2


# ---------------------------------------------------------------------------------------
# moments of the HCS collision operator
# ---------------------------------------------------------------------------------------
def moment_integral(psi, pair: str = "ij", dim=d, linear: bool = True) -> sp.Expr:
    """∫dv1 ψ(v1) J_ij[f_i, f_j] for a scalar ψ given as a function ``psi(vec, dim)``."""
    dim = sp.sympify(dim)
    integrand = (_W(E.V1, E.a1, c_i, dim) * _W(E.V2, E.a2, c_j, dim)
                 * (psi(E.V1P, dim) - psi(E.V1, dim)))
    return collision_integral(integrand, pair, dim, linear)


def _psi_v2(v, dim):
    return v.sq()


def _psi_v4(v, dim):
    return v.sq() ** 2


@disk_cache
def second_moment(pair: str = "ij", dim=d, linear: bool = True) -> sp.Expr:
    """∫dv1 V1² J_ij[f_i, f_j]  (f_i, f_j with their cumulants c_i, c_j)."""
    return moment_integral(_psi_v2, pair, dim, linear)


@disk_cache
def cooling_rate(pair: str = "ij", dim=d, linear: bool = True) -> sp.Expr:
    """Partial cooling rate ζ_ij = −(m_i/(d n_i T_i)) ∫dv1 V1² J_ij[f_i, f_j].

    For pair='ii' this is ζ_ii = −(m_i/(d n_i T_i)) ∫ V² J_ii[f_i, f_i]; the species cooling
    rate is ζ_i = Σ_j ζ_ij.
    """
    dim = sp.sympify(dim)
    res = -m_i / (dim * n_i * T_i) * second_moment(pair, dim, linear)
    return sp.powsimp(res)


@disk_cache
def fourth_moment(pair: str = "ij", dim=d, linear: bool = True) -> sp.Expr:
    """∫dv1 V1⁴ J_ij[f_i, f_j]  (needed for the HCS cumulant equations)."""
    return moment_integral(_psi_v4, pair, dim, linear)


# ---------------------------------------------------------------------------------------
# first-Sonine Chapman–Enskog integrals
# ---------------------------------------------------------------------------------------
#: kind -> (description of ψ, description of the trial function X)
KINDS = {
    "mass": ("m_i V", "V"),
    "viscosity": ("R_i(V) = m_i(VV − V²I/d)", "R_k(V) = m_k(VV − V²I/d)"),
    "heat": ("S_i(V) V", "S_k(V) V"),
    "heat_mass": ("S_i(V) V", "V"),
}


def _contract(kind: str, a: E.Vec, b: E.Vec, mk, Tk, dim):
    """ψ(a) ⊙ X_k(b): full contraction of the test function ψ (species i) evaluated at a
    with the trial function X of species k (mass m_k, temperature T_k) evaluated at b."""
    if kind == "mass":
        return m_i * (a @ b)
    if kind == "viscosity":
        return m_i * mk * E.traceless_contract(a, b, dim)
    if kind == "heat":
        return _S(a, m_i, T_i, dim) * _S(b, mk, Tk, dim) * (a @ b)
    if kind == "heat_mass":
        return _S(a, m_i, T_i, dim) * (a @ b)
    raise ValueError(f"unknown kind {kind!r}; choose from {sorted(KINDS)}")


def _trial_weight(weight, v, a, c, dim):
    if weight == "M":
        return 1
    if weight == "f":
        return _W(v, a, c, dim)
    raise ValueError("weight must be 'M' (Maxwellian f_M X) or 'f' (HCS reference f X)")


def _first_integrand(kind, dim, weight="M"):
    # ∫ ψ ⊙ J_ij[f_iM X_i, f_j]: F = φ_i X_i(v1) (× W_i for weight 'f'),  G = φ_j W_j(v2)
    return ((_contract(kind, E.V1P, E.V1, m_i, T_i, dim) - _contract(kind, E.V1, E.V1, m_i, T_i, dim))
            * _W(E.V2, E.a2, c_j, dim) * _trial_weight(weight, E.V1, E.a1, c_i, dim))


def _second_integrand(kind, dim, weight="M"):
    # ∫ ψ ⊙ J_ij[f_i, f_jM X_j]: F = φ_i W_i(v1),  G = φ_j X_j(v2) (× W_j for weight 'f')
    return ((_contract(kind, E.V1P, E.V2, m_j, T_j, dim) - _contract(kind, E.V1, E.V2, m_j, T_j, dim))
            * _W(E.V1, E.a1, c_i, dim) * _trial_weight(weight, E.V2, E.a2, c_j, dim))


_WEIGHT_DOC = """
    ``weight='M'`` (default): Maxwellian-weighted trial function f_{k,M} X_k (standard first
    Sonine approximation); the result is then automatically linear in the cumulants and
    ``linear`` has no effect.  ``weight='f'``: trial function f_k X_k with the HCS reference
    distribution (cumulant included; "modified Sonine" scheme); then ``linear`` drops the
    c_i c_j (or c_i²) terms.
"""


def first_ij(kind: str, dim=d, linear: bool = True, pair: str = "ij", weight: str = "M") -> sp.Expr:
    """∫dv1 ψ(V1) ⊙ J_ij[f_{i,M} X_i, f_j]   (trial function in the first slot).

    kind='mass':      ∫ m_i V1 · J_ij[f_{i,M} V1, f_j]
    kind='viscosity': ∫ R_i(V1) : J_ij[f_{i,M} R_i, f_j]
    kind='heat':      ∫ S_i(V1) V1 · J_ij[f_{i,M} S_i V1, f_j]
    kind='heat_mass': ∫ S_i(V1) V1 · J_ij[f_{i,M} V1, f_j]
    """
    dim = sp.sympify(dim)
    return _first_ij(kind, dim, pair, weight, bool(linear) if weight == "f" else False)


@disk_cache
def _first_ij(kind, dim, pair, weight, linear):
    return collision_integral(_first_integrand(kind, dim, weight), pair, dim, linear)


def second_ij(kind: str, dim=d, linear: bool = True, pair: str = "ij", weight: str = "M") -> sp.Expr:
    """∫dv1 ψ(V1) ⊙ J_ij[f_i, f_{j,M} X_j]   (trial function of species j, second slot).

    kind='mass':      ∫ m_i V1 · J_ij[f_i, f_{j,M} V2]
    kind='viscosity': ∫ R_i(V1) : J_ij[f_i, f_{j,M} R_j]      (R_j = m_j(VV − V²I/d))
    kind='heat':      ∫ S_i(V1) V1 · J_ij[f_i, f_{j,M} S_j V2]  (S_j = m_jV²/2 − (d+2)T_j/2)
    kind='heat_mass': ∫ S_i(V1) V1 · J_ij[f_i, f_{j,M} V2]
    """
    dim = sp.sympify(dim)
    return _second_ij(kind, dim, pair, weight, bool(linear) if weight == "f" else False)


@disk_cache
def _second_ij(kind, dim, pair, weight, linear):
    return collision_integral(_second_integrand(kind, dim, weight), pair, dim, linear)


def self_ii(kind: str, dim=d, linear: bool = True, weight: str = "M") -> sp.Expr:
    """Self combination ∫ ψ ⊙ (J_ii[f_{i,M} X_i, f_i] + J_ii[f_i, f_{i,M} X_i]).

    (= −∫ψ ⊙ [L_i X_i]_self, the part of the linearized operator from i–i collisions.)
    kind='mass' gives 0 identically (momentum conservation).
    """
    dim = sp.sympify(dim)
    return _self_ii(kind, dim, weight, bool(linear) if weight == "f" else False)


@disk_cache
def _self_ii(kind, dim, weight, linear):
    integrand = _first_integrand(kind, dim, weight) + _second_integrand(kind, dim, weight)
    return collision_integral(integrand, "ii", dim, linear)


for _f in (first_ij, second_ij, self_ii):
    _f.__doc__ += _WEIGHT_DOC


def mass_first_ij(dim=d, linear=True):
    """∫ m_i V1 · J_ij[f_{i,M} V1, f_j]  (f_j with c_j)."""
    return first_ij("mass", dim, linear)


def mass_second_ij(dim=d, linear=True):
    """∫ m_i V1 · J_ij[f_i, f_{j,M} V2]  (f_i with c_i)."""
    return second_ij("mass", dim, linear)


def mass_self_ii(dim=d, linear=True):
    """∫ m_i V1 · (J_ii[f_{i,M} V1, f_i] + J_ii[f_i, f_{i,M} V1])  (= 0)."""
    return self_ii("mass", dim, linear)


def viscosity_first_ij(dim=d, linear=True):
    """∫ R_i(V1) : J_ij[f_{i,M} R_i, f_j],  R_i = m_i(VV − V²I/d)."""
    return first_ij("viscosity", dim, linear)


def viscosity_second_ij(dim=d, linear=True):
    """∫ R_i(V1) : J_ij[f_i, f_{j,M} R_j],  R_j = m_j(VV − V²I/d)."""
    return second_ij("viscosity", dim, linear)


def viscosity_self_ii(dim=d, linear=True):
    """∫ R_i : (J_ii[f_{i,M} R_i, f_i] + J_ii[f_i, f_{i,M} R_i])."""
    return self_ii("viscosity", dim, linear)


def heat_first_ij(dim=d, linear=True):
    """∫ S_i V1 · J_ij[f_{i,M} S_i V1, f_j],  S_i = m_iV²/2 − (d+2)T_i/2."""
    return first_ij("heat", dim, linear)


def heat_second_ij(dim=d, linear=True):
    """∫ S_i V1 · J_ij[f_i, f_{j,M} S_j V2]."""
    return second_ij("heat", dim, linear)


def heat_self_ii(dim=d, linear=True):
    """∫ S_i V · (J_ii[f_{i,M} S_i V, f_i] + J_ii[f_i, f_{i,M} S_i V])."""
    return self_ii("heat", dim, linear)


def heat_mass_first_ij(dim=d, linear=True):
    """∫ S_i V1 · J_ij[f_{i,M} V1, f_j]."""
    return first_ij("heat_mass", dim, linear)


def heat_mass_second_ij(dim=d, linear=True):
    """∫ S_i V1 · J_ij[f_i, f_{j,M} V2]."""
    return second_ij("heat_mass", dim, linear)


def heat_mass_self_ii(dim=d, linear=True):
    """∫ S_i V · (J_ii[f_{i,M} V, f_i] + J_ii[f_i, f_{i,M} V])."""
    return self_ii("heat_mass", dim, linear)


# ---------------------------------------------------------------------------------------
def numeric(expr, **values) -> float:
    """Evaluate a result at numbers, e.g. numeric(e, d=3, m_i=1., T_i=.5, ...).

    Keyword names are the symbol names (d, m_i, m_j, T_i, T_j, n_i, n_j, c_i, c_j,
    sigma_ij, alpha_ij, sigma_ii, alpha_ii); missing ones raise.
    """
    e = sp.sympify(expr)
    sub = {s: values[s.name] for s in e.free_symbols}
    return float(e.subs(sub).evalf(30))
