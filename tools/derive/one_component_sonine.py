"""Independent reference: Navier–Stokes transport coefficients of a ONE-component granular gas of
smooth inelastic hard spheres (d = 3) or disks (d = 2) at Sonine order N = 1, 2, 3, …

Reference derivation for granmix issue 8 ("mechanically-equivalent species → one-component gas (η,
κ, μ of the single granular gas at the same order), at 1e-10").  Nothing is taken from granmix: the
collision integrals come from the sympy engine (tools/derive/engine.py; integrands built here), the
HCS cumulant, the time-derivative terms and the sources are derived here, everything exact (sympy
rational functions of α and a2), evaluated with mpmath at the end.

Chapman–Enskog to first order (BDKS 1998 scheme; dimensional, k_B = 1)
-------------------------------------------------------------------
Boltzmann equation ∂_t f + v·∇f = J[f, f];  f = f^(0) + f^(1),  f^(1) = A·∇T + B·∇n + C:∇u.
Zeroth order: ∂_t^(0) n = 0, ∂_t^(0) u = 0, ∂_t^(0) T = −ζ T with ζ = ζ* ν, ν = n σ^{d−1} v_th,
v_th = sqrt(2T/m) (so ζ ∝ n T^{1/2}).  Hence, acting on the gradients,
∂_t^(0)∇T = −∇(ζT) = −∂_T(ζT) ∇T − ∂_n(ζT) ∇n = −(3/2)ζ ∇T − (ζT/n) ∇n,  ∂_t^(0)∇n = ∂_t^(0)∇u = 0,
and on the coefficient functions ∂_t^(0) X = −ζ T ∂_T X (at fixed V, n).  The first-order equation
(∂_t^(0) + L) f^(1) = −(∂_t^(1) + V·∇) f^(0), L X = −(J[f^(0), X] + J[X, f^(0)]), splits into

    ∇T:  [−ζ T∂_T − ∂_T(ζT) + L] A                  = A_src = −V ∂_T f0 − (∂_T p/ρ) ∂_V f0
    ∇n:  [−ζ T∂_T + L] B − ∂_n(ζT) A                = B_src = −V ∂_n f0 − (∂_n p/ρ) ∂_V f0
    ∇u:  [−ζ T∂_T + L] C                            = C_src = traceless part of (V V)(1/V) ∂_V f0

(p = nT, ρ = mn; the ∂_t^(1)u = −∇p/ρ term gives the ∂_V f0 parts; ∂_t^(1)n, ∂_t^(1)T and ζ^(1)
are scalars ∝ ∇·u and do not enter the vector and tensor responses).  The code builds every one of
these terms from the definitions with sympy (derivatives of the dimensional f0(V; n, T), of ζT and
of the trial functions), nothing is reduced by hand except the scaling of the collision operator,
L[λ v_th^{−d} Φ(V/v_th)] = ν λ v_th^{−d} L*[Φ](V/v_th), where L* is the operator at n = σ = v_th = 1.

Reference state and collision operator
--------------------------------------
f0 = n (m/2πT)^{d/2} e^{−y} [1 + a2 S2(y)],  y = mV²/2T,  S2 = L_2^{(d/2−1)},  a2 = c/2, with a2 the
root of the fourth-moment equation ∫V⁴J[f0,f0] = 2(d+2)(T/m)(1 + a2)∫V²J[f0,f0] linearized in a2
(derived here; it reproduces van Noije & Ernst's c(α) = 32(1−α)(1−2α²)/[9+24d+(8d−41)α+30α²(1−α)]),
ζ = −(m/(d n T))∫V²J[f0,f0] kept linear in a2.  L is linear in f0, hence exactly linear in a2;
``cumulant=False`` sets a2 = 0 (Maxwellian reference).  Products of linear quantities (ζ times the
collision matrix, the solution of the linear system) are not re-linearized (as in BDKS).

Trial functions and Galerkin projection (Sonine order N)
--------------------------------------------------------
    A = Σ_{l=1}^{N−1} a_l f_M V L_l^{(d/2)}(y) / (ν T)      (l = 0 is excluded: ∫ m V f^(1) = 0)
    B = Σ_{l=1}^{N−1} b_l f_M V L_l^{(d/2)}(y) / (n ν)
    C = Σ_{l=0}^{N−1} d_l f_M (VV − V²I/d) L_l^{(d/2+1)}(y) (m/(2Tν)),
f_M the Maxwellian at T (the trial functions depend on T through f_M, y and the prefactor, and
T∂_T acts on all of it).  The equations are projected on V L_k^{(d/2)}(y), k = 1 … N−1 (vector) and
(VV − V²I/d) L_k^{(d/2+1)}(y), k = 0 … N−1 (tensor).  The k = 0 vector row is 0 = 0 identically
(momentum conservation of L, of the time-derivative terms and of the sources; checked by the tests).
With these prefactors the projected equations are independent of n, T, m, σ (asserted).  At N = 1 the
vector space is empty: κ = μ = 0 (no heat conduction with one polynomial in a one-component gas).

Fluxes:  q = ∫(m/2)V² V f^(1) = −κ ∇T − μ ∇n,   P = ∫ m VV f^(1) = p I − η(∇u + ∇uᵀ − (2/d)∇·u I):
    κ = −(1/d)∫(m/2)V² V·A,   μ = −(1/d)∫(m/2)V² V·B,   η = −m ∫(VV−V²I/d):C / ((d−1)(d+2)).

Reduced forms (BDKS 1998):  η* = η/η0,  κ* = κ/κ0,  μ* = n μ/(T κ0),  with the elastic first
approximations η0 = ((d+2)/8) Γ(d/2) π^{−(d−1)/2} σ^{1−d} (mT)^{1/2} and κ0 = (d(d+2)/(2(d−1))) η0/m.
So at α = 1: η*(N=1) = 1, κ*(N=2) = 1, μ* = 0.

Mapping to granmix (mechanically equivalent species, x1 arbitrary)
------------------------------------------------------------------
granmix's heat flow J_q = q − ((d+2)/2) T Σ_i j_i/m_i = −κ ∇T − L_p ∇p + (ρp/(m1 m2 n²)) κ_T j_1, and
q = −T² D'' ∇x1 − L ∇p − λ ∇T (GMD06 (2.2)); for equivalent species κ_T = D'' = 0 and Σ_i j_i/m_i = (j1+j2)/m = 0,
so q = J_q = −κ∇T − L_p(n∇T + T∇n) (p = nT): the one-component BDKS coefficients are

    κ_BDKS = κ + n L_p  (granmix ``kappa_bar``),   μ_BDKS = T L_p,   η_BDKS = η (granmix ``eta``).

In granmix's units (m = m2, σ = σ2, n, T set to 1; returned by :func:`granmix_units`):
    eta = η* η0,  kappa_bar = κ* κ0,  L_p = μ* κ0,  kappa = (κ* − μ*) κ0,
    η0 = (d+2)/(8 K_d), κ0 = d(d+2)/(2(d−1)) η0,  K_d = π^{(d−1)/2}/Γ(d/2)
and the reduced outputs eta_star = ν0 η/(ρ v0²) = (√π/2) eta and
Lp_star = −(2/(d+2))(m1+m2) ν0 L_p/T = −(8√π/(d+2)) L_p (v0 = 2, ν0 = 2√π for m1 = m2 = 1).
Counting: granmix ``sonine_order=N`` has N polynomials in every vector and tensor function, like N here;
its N = 1 gives no conduction for equivalent species and N = 2 is GMD06's (= BDKS's) heat flux, while
its η at N = 1 is BDKS's η.

Validation (tests/tools/test_one_component_sonine.py): η at N = 1 and κ, μ at N = 2 are BDKS's
first-Sonine closed forms as exact identities in α (d = 2, 3, with and without c); elastic N = 2, 3 are
the exact Chapman–Cowling rationals (d = 3); the collision elements agree with a deterministic
quadrature; the momentum rows vanish; the −ζT∂_T terms obey the Laguerre identities
(T∂_T)[f_M V L_l] = (l+1) f_M V (L_l − L_{l+1}), tensor (l+2)L_l − (l+1)L_{l+1}.

Cost: N = 3 takes ~20 s CPU per dimension (the collision elements, disk-cached by tools/derive/cache.py
with this file's hash in the key), N = 4 a few minutes.

Run:  python tools/derive/one_component_sonine.py [--out tests/reference/one_component_sonine.csv]
"""
from __future__ import annotations

import argparse
import functools
import hashlib
import sys
from pathlib import Path

import mpmath as mp
import sympy as sp

if __package__ in (None, ""):
    sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
    from derive import engine as E  # noqa: E402
    from derive.cache import disk_cache  # noqa: E402
else:
    from . import engine as E
    from .cache import disk_cache

ALPHA = sp.Symbol("alpha", positive=True)
A2 = sp.Symbol("a2", real=True)
#: dimensional symbols (u = V²)
m, T, n, sig, u, y = sp.symbols("m T n sigma u y", positive=True)
#: K_f = K_d √2, the common factor of every reduced collision integral (K_d = π^{(d−1)/2}/Γ(d/2));
#: zt = ζ*/K_f, the rational part of the reduced cooling rate ζ* = ζ/ν
KF = sp.Symbol("K_f", positive=True)
zt = sp.Symbol("zeta_t", real=True)

NMAX_TABLE = 3
TABLE_ALPHAS = ("0.5", "0.7", "0.9", "1.0")
TABLE_DIMS = (3, 2)


# ------------------------------------------------------------------------------------------------
# polynomials
# ------------------------------------------------------------------------------------------------
def laguerre(k: int, a, x):
    """Generalized Laguerre polynomial L_k^{(a)}(x) = Σ_j (−x)^j/j! · C(k+a, k−j)."""
    a = sp.sympify(a)
    out = sp.Integer(0)
    for j in range(k + 1):
        binom = sp.Integer(1)
        for i in range(1, k - j + 1):        # C(k+a, k−j) = Π_{i=1}^{k−j} (a+j+i)/i
            binom *= (a + j + i) / sp.Integer(i)
        out += (-x) ** j / sp.factorial(j) * binom
    return sp.expand(out)


def _vector_parameter(dim):
    return sp.Rational(dim, 2)


def _tensor_parameter(dim):
    return sp.Rational(dim, 2) + 1


def sonine_S2(x, dim):
    """S2 = L_2^{(d/2−1)}(x): the reference distribution is f_M (1 + a2 S2)."""
    return laguerre(2, sp.Rational(dim, 2) - 1, x)


def _ymoment(k: int, dim) -> sp.Rational:
    """⟨y^k⟩ over the normalized Maxwellian, y = mV²/2T:  (d/2)_k."""
    return E.rf(sp.Rational(dim, 2), k)


def maxwell_average(poly_y, dim) -> sp.Expr:
    """⟨p(y)⟩ = ∫ f_M p(y) dV / n for a polynomial p in y."""
    p = sp.Poly(sp.expand(poly_y), y)
    return sp.expand(sum(c * _ymoment(k, dim) for (k,), c in p.terms()))


# ------------------------------------------------------------------------------------------------
# collision integrals (reduced: Gaussian exponent 1, i.e. m = 1, T = 1/2, v_th = 1, n = σ = 1)
# ------------------------------------------------------------------------------------------------
@functools.lru_cache(maxsize=1)
def _source_hash() -> str:
    """sha256 of this file: part of the disk-cache key of the collision elements (an edit of the
    integrands invalidates the cached values; the engine's own hash is added by cache.py)."""
    return hashlib.sha256(Path(__file__).read_bytes()).hexdigest()[:16]


def collision_average(integrand, dim: int) -> sp.Expr:
    """<integrand> / (K_d √2) for a1 = a2 = 1 (s1 = s2 = 1, h = 1/2), with w1 = (1+α)/2 (equal
    masses): an exact polynomial in α and a2."""
    params, even, odd = E.average_dicts(integrand, dim)
    if odd:
        raise AssertionError("integrand odd in sigma-hat")
    val = sp.Integer(0)
    for (par, _n1, _n2, nh, _dkey), coeff in even.items():
        mono = sp.Rational(coeff.numerator, coeff.denominator) * sp.Rational(1, 2) ** nh
        for sym, e in zip(params, par):
            mono *= sym ** e
        val += mono
    return sp.expand(val.subs(E.w1, (1 + ALPHA) / 2))


def _weight(v: E.Vec, dim):
    """f0/f_M = 1 + a2 S2(y) at reduced velocity v (y = v²)."""
    return 1 + A2 * sonine_S2(v.sq(), dim)


def _v1prime():
    return E.V1P   # v1 − w1 (σ̂·g) σ̂


def _build_collision_element(kind: str, k: int, l: int, dim: int) -> sp.Expr:
    """Λ*_kl / (K_d √2),  Λ*_kl = ∫ψ_k · L*[φ_M ψ_l] dc = −∫ψ_k·(J*[φ0, φ_M ψ_l] + J*[φ_M ψ_l, φ0]) dc
    (reduced operator, φ_M = π^{−d/2} e^{−c²}, φ0 = φ_M (1 + a2 S2)); weak form:
      ∫ψ(c1) J*[F, G] = ∫∫ F(c1) G(c2) ∫dσ̂ Θ(σ̂·g)(σ̂·g) [ψ(c1') − ψ(c1)]."""
    if kind == "vector":
        par = _vector_parameter(dim)
        contract = lambda a, b: a @ b  # noqa: E731
    else:
        par = _tensor_parameter(dim)
        contract = lambda a, b: E.traceless_contract(a, b, dim)  # noqa: E731

    def psi_dot(a, b, la, lb):     # ψ_la(a) ⊙ ψ_lb(b)
        return laguerre(la, par, a.sq()) * laguerre(lb, par, b.sq()) * contract(a, b)

    V1, V2, V1P = E.V1, E.V2, _v1prime()
    # J*[φ0, φ_M ψ_l]: F/φ_M = W(c1), G/φ_M = ψ_l(c2)
    t1 = (psi_dot(V1P, V2, k, l) - psi_dot(V1, V2, k, l)) * _weight(V1, dim)
    # J*[φ_M ψ_l, φ0]: F/φ_M = ψ_l(c1), G/φ_M = W(c2)
    t2 = (psi_dot(V1P, V1, k, l) - psi_dot(V1, V1, k, l)) * _weight(V2, dim)
    return -(collision_average(t1, dim) + collision_average(t2, dim))


@disk_cache
def _cached_collision_element(kind, k, l, dim, source_hash):
    return _build_collision_element(kind, k, l, dim)


def collision_element(kind: str, k: int, l: int, dim: int) -> sp.Expr:
    """Λ*_kl / (K_d √2) (see :func:`_build_collision_element`), memory- and disk-cached
    (tools/derive/cache.py; the key includes the hash of this file)."""
    return _cached_collision_element(kind, k, l, dim, _source_hash())


@functools.lru_cache(maxsize=None)
def hcs(dim: int):
    """(a2(α), ζ*(α, a2)/K_f) of the reduced HCS: ζ* = ζ/ν, ν = n σ^{d−1} v_th, exact sympy.

    ζ = −(m/(d n T))∫V²J[f0,f0]  →  ζ* = −(2/d)∫c²J*[φ0,φ0] (K_d√2 × polynomial, linear in a2);
    E4: ∫c⁴J* = (d+2)(1 + a2)∫c²J* (m = 1, T = 1/2), linear in a2  →  a2(α)."""
    w = _weight(E.V1, dim) * _weight(E.V2, dim)
    V1, V1P = E.V1, _v1prime()
    m2 = collision_average(w * ((V1P @ V1P) - (V1 @ V1)), dim)
    m4 = collision_average(w * ((V1P @ V1P) ** 2 - (V1 @ V1) ** 2), dim)
    lin = lambda e: sp.expand(e.subs(A2, 0) + A2 * sp.diff(e, A2).subs(A2, 0))  # noqa: E731
    e4 = lin(m4 - (dim + 2) * (1 + A2) * m2)
    a2 = sp.factor(sp.solve(e4, A2)[0])
    zeta = lin(-sp.Rational(2, dim) * m2)
    return a2, sp.expand(zeta)


def cumulant(alpha, dim: int):
    """c = 2 a2 (granmix's cumulant) of the linear first-Sonine HCS, derived here."""
    return 2 * hcs(dim)[0].subs(ALPHA, alpha)


# ------------------------------------------------------------------------------------------------
# dimensional pieces: Maxwellian, reference distribution, sources, time derivative
# ------------------------------------------------------------------------------------------------
def _fM(dim):
    return n * (m / (2 * sp.pi * T)) ** sp.Rational(dim, 2) * sp.exp(-m * u / (2 * T))


def _f0(dim):
    return _fM(dim) * (1 + A2 * sonine_S2(m * u / (2 * T), dim))


def _nu():
    return n * sig * sp.sqrt(2 * T / m)   # σ^{d−1} → sig (a symbol standing for σ^{d−1})


def _zeta():
    return KF * zt * _nu()                 # ζ = ζ* ν  (∝ n T^{1/2}),  ζ* = K_f zt


def _to_y(expr, dim):
    """Divide by f_M and write as a polynomial in y = mu/2T (u = V²)."""
    q = sp.expand(sp.powsimp(sp.expand(expr / _fM(dim)), force=True))
    q = sp.expand(sp.powsimp(sp.expand(q.subs(u, 2 * T * y / m)), force=True))
    if q.has(sp.exp) or q.has(u):
        raise AssertionError("not a polynomial times f_M: %s" % q)
    return q


PREFACTOR = {   # trial-function prefactors P (functions of n, T): A, B vector; C tensor (VV − V²I/d)
    "A": lambda: 1 / (_nu() * T),
    "B": lambda: 1 / (n * _nu()),
    "C": lambda: m / (2 * T * _nu()),
}


def _trial_radial(resp: str, l: int, dim):
    """Radial part (the factor multiplying V, resp. VV − V²I/d) of the l-th trial function."""
    par = _vector_parameter(dim) if resp in "AB" else _tensor_parameter(dim)
    return PREFACTOR[resp]() * _fM(dim) * laguerre(l, par, m * u / (2 * T))


def _project(resp: str, k: int, radial_over_fM_y, dim):
    """∫ ψ_k ⊙ [structure × h f_M] dV for ψ_k = V L_k (vector) or (VV − V²I/d) L_k (tensor),
    h = radial_over_fM_y(y):  vector  n (2T/m) ⟨y L_k h⟩;  tensor  (1 − 1/d) n (2T/m)² ⟨y² L_k h⟩."""
    if resp in "AB":
        return n * (2 * T / m) * maxwell_average(y * laguerre(k, _vector_parameter(dim), y) * radial_over_fM_y, dim)
    return ((1 - sp.Rational(1, dim)) * n * (2 * T / m) ** 2
            * maxwell_average(y ** 2 * laguerre(k, _tensor_parameter(dim), y) * radial_over_fM_y, dim))


def _collision_scale(resp: str):
    """∫ψ_k ⊙ L[X_l] = (scale) × Λ*_kl:  X_l = P f_M (structure) L_l = λ v_th^{−d} Φ(c) with
    λ = P n v_th^r (r = 1 vector, 2 tensor) ⇒ ∫ψ_k⊙LX_l = ν P n v_th^{2r} Λ*_kl."""
    vth2 = 2 * T / m
    r = 1 if resp in "AB" else 2
    return _nu() * PREFACTOR[resp]() * n * vth2 ** r


@functools.lru_cache(maxsize=None)
def _source_radials(dim):
    """Radial parts (/f_M, in y) of A_src, B_src (factor of V) and C_src (factor of VV − V²I/d)."""
    f0 = _f0(dim)
    p = n * T
    rho = m * n
    # ∂_V f0 = 2 V ∂_u f0
    dV = 2 * sp.diff(f0, u)
    A = -sp.diff(f0, T) - sp.diff(p, T) / rho * dV
    B = -sp.diff(f0, n) - sp.diff(p, n) / rho * dV
    # −V·∇f0 ⊃ −V_i ∂_i u_j ∂f0/∂u_j,  ∂f0/∂u_j = −∂_{V_j} f0 = −2 V_j ∂_u f0 → traceless 2 ∂_u f0 (VV)
    C = 2 * sp.diff(f0, u)
    return {"A": _to_y(A, dim), "B": _to_y(B, dim), "C": _to_y(C, dim)}


@functools.lru_cache(maxsize=None)
def _time_radial(resp: str, l: int, dim):
    """(T ∂_T X_l)/f_M in y at fixed V and n (the structure V or VV − V²I/d does not depend on T)."""
    X = _trial_radial(resp, l, dim)
    return _to_y(T * sp.diff(X, T), dim)


def _gradient_coefficients():
    """∂_t^(0) ∇T = c_TT ∇T + c_Tn ∇n  with  ∂_t^(0)T = −ζT:  c_TT = −∂_T(ζT), c_Tn = −∂_n(ζT)."""
    zT = _zeta() * T
    return sp.simplify(-sp.diff(zT, T)), sp.simplify(-sp.diff(zT, n))


# ------------------------------------------------------------------------------------------------
# Galerkin systems
# ------------------------------------------------------------------------------------------------
def _indices(resp: str, N: int):
    return list(range(1, N)) if resp in "AB" else list(range(N))


def _free_of_dimensions(expr):
    e = sp.expand(sp.powsimp(sp.expand(expr), force=True))
    if e.free_symbols & {m, T, n, sig, u, y}:
        e = sp.simplify(e)
    if e.free_symbols & {m, T, n, sig, u, y}:
        raise AssertionError("projected equation still depends on the state: %s" % e)
    return e


@functools.lru_cache(maxsize=None)
def galerkin_rows(resp: str, N: int, dim: int, include_momentum_row: bool = False):
    """Projected equations of one response, reduced (divided by the collision scale).

    Returns (M, Ccoup, S) such that the rows k of the projected equation read
        K_f (Σ_l M_kl x_l − Σ_l Ccoup_kl a_l) = S_k,
    x the coefficients of ``resp`` (a for 'A', b for 'B', d for 'C'); Ccoup is the ∇n ← ∇T coupling
    (only for 'B').  M, Ccoup are exact polynomials in α, a2 and zt = ζ*/K_f; S is rational in a2."""
    idx = _indices(resp, N)
    rows = ([0] if include_momentum_row else []) + idx
    cTT, cTn = _gradient_coefficients()
    scale = _collision_scale(resp)
    src = _source_radials(dim)[resp]
    kind = "vector" if resp in "AB" else "tensor"
    M = sp.zeros(len(rows), len(idx))
    Cc = sp.zeros(len(rows), len(idx))
    S = sp.zeros(len(rows), 1)
    for i, k in enumerate(rows):
        S[i] = _free_of_dimensions(_project(resp, k, src, dim) / scale)
        for j, l in enumerate(idx):
            # time derivative: −ζ T∂_T X_l ;  field term: c_TT X_l for the ∇T response only
            td = -_zeta() * _time_radial(resp, l, dim)
            if resp == "A":
                td += cTT * _to_y(_trial_radial("A", l, dim), dim)
            coll = collision_element(kind, k, l, dim)          # Λ*_kl / K_f
            M[i, j] = sp.expand(_free_of_dimensions(_project(resp, k, td, dim) / (scale * KF)) + coll)
            if resp == "B":
                # ∂_t^(0) f^(1) ⊃ A·(c_Tn ∇n): moved to the right-hand side as −c_Tn A
                Cc[i, j] = _free_of_dimensions(
                    -_project("B", k, cTn * _to_y(_trial_radial("A", l, dim), dim), dim) / (scale * KF))
    return M, Cc, S


def _solve(M, rhs):
    """Exact solution of M x = rhs over the field of rational functions (sympy DomainMatrix)."""
    from sympy.polys.matrices import DomainMatrix
    if M.shape[0] == 0:
        return sp.zeros(0, 1)
    big = M.row_join(rhs)
    dM = DomainMatrix.from_Matrix(big).to_field()
    A, b = dM[:, :M.shape[1]], dM[:, M.shape[1]:]
    return A.lu_solve(b).to_Matrix().applyfunc(sp.cancel)


def _flux_weights(resp: str, N: int, dim: int):
    """Flux per unit coefficient: κ = Σ w_l a_l (resp 'A'), μ = Σ w_l b_l ('B'), η = Σ w_l d_l ('C')."""
    out = []
    for l in _indices(resp, N):
        rad = _to_y(_trial_radial(resp, l, dim), dim)     # X_l / f_M in y (times V or VV − V²I/d)
        if resp in "AB":
            # −(1/d)(m/2) ∫ V² V·V h f_M = −(m/(2d)) n (2T/m)² ⟨y² h⟩
            out.append(-(m / (2 * dim)) * n * (2 * T / m) ** 2 * maxwell_average(y ** 2 * rad, dim))
        else:
            # −m/((d−1)(d+2)) ∫ R:R h f_M = −m/((d−1)(d+2)) (1 − 1/d) n (2T/m)² ⟨y² h⟩
            out.append(-m / ((dim - 1) * (dim + 2)) * (1 - sp.Rational(1, dim)) * n * (2 * T / m) ** 2
                       * maxwell_average(y ** 2 * rad, dim))
    return out


def _units(dim):
    """η0, κ0 of BDKS (σ^{d−1} → sig)."""
    eta0 = sp.Rational(dim + 2, 8) / E.K(dim) / sig * sp.sqrt(m * T)
    kap0 = sp.Rational(dim * (dim + 2), 2 * (dim - 1)) * eta0 / m
    return eta0, kap0


def _flux_factors(resp: str, N: int, dim: int, unit):
    """Rational numbers r_l with (reduced coefficient) = Σ_l r_l x̃_l, x̃ = K_f x (K_f = K_d √2);
    unit = η0 ('C'), κ0 ('A'), T κ0/n ('B')."""
    out = []
    for w in _flux_weights(resp, N, dim):
        r = sp.simplify(w / (unit * KF)).subs(KF, E.K(dim) * sp.sqrt(2))
        out.append(sp.nsimplify(_free_of_dimensions(r)))
    return out


@functools.lru_cache(maxsize=None)
def reduced_coefficients(N: int, dim: int):
    """(η*, κ*, μ*) as exact rational functions of α, a2 and zt = ζ*/K_f."""
    if N < 1:
        raise ValueError("Sonine order N must be >= 1")
    eta0, kap0 = _units(dim)
    Mc, _, Sc = galerkin_rows("C", N, dim)
    dsol = _solve(Mc, Sc)
    eta_star = sp.cancel(sum(r * dsol[j] for j, r in enumerate(_flux_factors("C", N, dim, eta0))))
    if N == 1:
        return eta_star, sp.Integer(0), sp.Integer(0)
    Ma, _, Sa = galerkin_rows("A", N, dim)
    asol = _solve(Ma, Sa)
    Mb, Cb, Sb = galerkin_rows("B", N, dim)
    bsol = _solve(Mb, Sb + Cb * asol)
    kap_star = sp.cancel(sum(r * asol[j] for j, r in enumerate(_flux_factors("A", N, dim, kap0))))
    mu_star = sp.cancel(sum(r * bsol[j] for j, r in enumerate(_flux_factors("B", N, dim, T * kap0 / n))))
    return eta_star, kap_star, mu_star


@functools.lru_cache(maxsize=None)
def exact_coefficients(N: int, dim: int, cumulant: bool = True):
    """(η*, κ*, μ*, ζ*_BDKS, c) as exact rational functions of α (a2 = a2(α) or 0 substituted)."""
    a2_alpha, zeta = hcs(dim)
    a2v = a2_alpha if cumulant else sp.Integer(0)
    zeta_v = zeta.subs(A2, a2v)
    out = []
    for e in reduced_coefficients(N, dim):
        out.append(sp.factor(sp.cancel(e.subs(zt, zeta_v).subs(A2, a2v))))
    eta0, _ = _units(dim)
    # BDKS frequency unit ν_B = nT/η0: ζ/ν_B = ζ* ν η0/(nT),  ζ* = K_f zt
    zB = sp.simplify(zeta_v * E.K(dim) * sp.sqrt(2) * _nu() * eta0 / (n * T))
    return tuple(out) + (sp.factor(zB), sp.factor(2 * a2v))


def _exact_alpha(alpha):
    if isinstance(alpha, sp.Basic):
        return sp.nsimplify(alpha)
    return sp.Rational(str(alpha))


def coefficients(alpha, dim: int = 3, N: int = 2, cumulant: bool = True, dps: int = 30):
    """η*, κ*, μ* (BDKS units) of the one-component granular gas at Sonine order N (mpmath).

    Parameters
    ----------
    alpha : restitution coefficient, 0 < alpha <= 1 (a float is read as its decimal string, exactly)
    dim : 2 (disks) or 3 (spheres)
    N : Sonine order (number of polynomials in every trial function), N >= 1
    cumulant : True: HCS reference f_M (1 + a2 S2) with the linear a2 = c/2; False: Maxwellian
    Returns dict(eta_star, kappa_star, mu_star, zeta_star (ζ/ν_B, BDKS units), c) of mpmath numbers
    computed from exact rationals.
    """
    if dim not in (2, 3):
        raise ValueError("dim must be 2 or 3")
    a = _exact_alpha(alpha)
    if not (0 < a <= 1):
        raise ValueError("alpha must be in (0, 1]")
    mp.mp.dps = dps
    vals = [e.subs(ALPHA, a) for e in exact_coefficients(N, dim, cumulant)]
    names = ("eta_star", "kappa_star", "mu_star", "zeta_star", "c")
    return {k: mp.mpf(sp.Rational(v).p) / mp.mpf(sp.Rational(v).q) for k, v in zip(names, vals)}


def granmix_units(res: dict, dim: int) -> dict:
    """The one-component coefficients in granmix's dimensional units (m = σ = n = T = 1) and its
    reduced eta_star, Lp_star (mechanically equivalent species, m1 = m2): see the module docstring."""
    D = mp.mpf(dim)
    Kd = mp.pi ** ((D - 1) / 2) / mp.gamma(D / 2)
    eta0 = (D + 2) / (8 * Kd)
    kap0 = D * (D + 2) / (2 * (D - 1)) * eta0
    eta = res["eta_star"] * eta0
    Lp = res["mu_star"] * kap0
    return dict(eta=eta, kappa_bar=res["kappa_star"] * kap0, L_p=Lp, kappa=(res["kappa_star"] - res["mu_star"]) * kap0,
                eta_star=mp.sqrt(mp.pi) / 2 * eta, Lp_star=-8 * mp.sqrt(mp.pi) / (D + 2) * Lp)


# ------------------------------------------------------------------------------------------------
# table
# ------------------------------------------------------------------------------------------------
COLUMNS = ("dimension", "N", "hcs", "alpha", "c", "zeta_star_bdks", "eta_star", "kappa_star", "mu_star",
           "eta", "kappa_bar", "L_p", "kappa", "eta_star_granmix", "Lp_star_granmix")

HEADER = """\
# REFERENCE table (computed here, independently of granmix's runtime code): Navier-Stokes coefficients of a
# ONE-component granular gas of smooth inelastic hard spheres (d = 3) / disks (d = 2) at Sonine order N
# (N polynomials in every trial function; the l = 0 vector term is excluded by momentum conservation).
# Generated by: python tools/derive/one_component_sonine.py --out tests/reference/one_component_sonine.csv
# Derivation: tools/derive/one_component_sonine.py docstring (Chapman-Enskog first order of BDKS 1998 incl. the
# -zeta T d/dT terms on the trial functions and the grad n <- grad T coupling; exact sympy Galerkin, collision
# integrals from tools/derive/engine.py; exact rationals in alpha, printed to 17 digits).
# hcs = linear_c: f0 = f_M (1 + (c/2) S2), c = 2 a2 from the linearized fourth moment (van Noije-Ernst), zeta and
#   the collision operator linear in c;  hcs = maxwell: c = 0.
# BDKS units: eta_star = eta/eta0, kappa_star = kappa/kappa0, mu_star = n mu/(T kappa0), q = -kappa grad T - mu grad n,
#   zeta_star_bdks = zeta/nu_B, nu_B = n T/eta0; N = 1 has no vector polynomial: kappa = mu = 0.
# granmix units (m = sigma = n = T = 1, mechanically equivalent species): eta = granmix eta,
#   kappa_bar = kappa + n L_p (= BDKS kappa), L_p (T L_p = BDKS mu), kappa = granmix kappa,
#   eta_star_granmix = nu0 eta/(rho v0^2), Lp_star_granmix = -(2/(d+2))(m1+m2) nu0 L_p/T.
"""


def table_rows(dims=TABLE_DIMS, Nmax=NMAX_TABLE, alphas=TABLE_ALPHAS):
    rows = []
    for dim in dims:
        for N in range(1, Nmax + 1):
            for cum in (True, False):
                for al in alphas:
                    r = coefficients(al, dim, N, cum)
                    g = granmix_units(r, dim)
                    rows.append((dim, N, "linear_c" if cum else "maxwell", al, r["c"], r["zeta_star"], r["eta_star"],
                                 r["kappa_star"], r["mu_star"], g["eta"], g["kappa_bar"], g["L_p"], g["kappa"],
                                 g["eta_star"], g["Lp_star"]))
    return rows


def format_table(rows) -> str:
    lines = [HEADER, ",".join(COLUMNS) + "\n"]
    for r in rows:
        lines.append("%d,%d,%s,%s," % r[:4] + ",".join(mp.nstr(v, 17) for v in r[4:]) + "\n")
    return "".join(lines)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", default=None, help="write the CSV table here (default: print)")
    args = ap.parse_args(argv)
    text = format_table(table_rows())
    if args.out is None:
        sys.stdout.write(text)
    else:
        Path(args.out).write_text(text)


if __name__ == "__main__":
    main()
