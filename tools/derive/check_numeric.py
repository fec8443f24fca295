"""Monte Carlo evaluation of the raw weak-form collision integrals (d = 2, 3, ...).

Independent of the symbolic engine: velocities are sampled from the two Maxwellians,
σ̂ is sampled on the sphere S^{d−1}, the post-collisional velocity is computed from the
collision rule, and the *physical* integrands (vectors and tensors built explicitly with
numpy, no dot-product identities) are averaged.

Two σ̂ samplers:

* ``method='uniform'``: σ̂ uniform on S^{d−1}; estimator |S^{d−1}| Θ(σ̂·g)(σ̂·g) P.
* ``method='cosine'`` (default, lower variance): σ̂ drawn on the hemisphere σ̂·g > 0 with
  density ∝ σ̂·ĝ, i.e. cos²χ ~ Beta(1, (d−1)/2) and a uniform direction orthogonal to ĝ;
  estimator C_d |g| P with C_d = ∫dσ̂ Θ(σ̂·ĝ)(σ̂·ĝ) = π^{(d−1)/2}/Γ((d+1)/2).

Command line:  python tools/derive/check_numeric.py  (compares all named integrals with
the symbolic ones at a random parameter point in d = 2 and 3).
"""
from __future__ import annotations

from math import gamma, pi
from typing import Callable, Mapping, Sequence

import numpy as np

__all__ = ["sphere_area", "hemisphere_cos_weight", "sample_sigma", "mc_average", "quad_average",
           "named_integrands", "mc_named", "quad_named", "symbolic_value", "random_point", "NAMES"]


def sphere_area(dim: int) -> float:
    """|S^{d−1}| = 2π^{d/2}/Γ(d/2)."""
    return 2 * pi ** (dim / 2) / gamma(dim / 2)


def hemisphere_cos_weight(dim: int) -> float:
    """∫dσ̂ Θ(σ̂·ĝ)(σ̂·ĝ) = π^{(d−1)/2}/Γ((d+1)/2)."""
    return pi ** ((dim - 1) / 2) / gamma((dim + 1) / 2)


def sample_sigma(g: np.ndarray, rng: np.random.Generator, method: str = "cosine"):
    """Return (σ̂, weight) such that E[weight · P(σ̂)] = ∫dσ̂ Θ(σ̂·g)(σ̂·g) P(σ̂)."""
    n, dim = g.shape
    if method == "uniform":
        z = rng.standard_normal((n, dim))
        sig = z / np.linalg.norm(z, axis=1, keepdims=True)
        sg = np.einsum("ij,ij->i", sig, g)
        return sig, sphere_area(dim) * np.where(sg > 0, sg, 0.0)
    if method == "cosine":
        gn = np.linalg.norm(g, axis=1)
        ghat = g / gn[:, None]
        u = rng.beta(1.0, (dim - 1) / 2.0, size=n)          # cos²χ
        z = rng.standard_normal((n, dim))
        z -= np.einsum("ij,ij->i", z, ghat)[:, None] * ghat
        e = z / np.linalg.norm(z, axis=1, keepdims=True)
        sig = np.sqrt(u)[:, None] * ghat + np.sqrt(1.0 - u)[:, None] * e
        return sig, hemisphere_cos_weight(dim) * gn
    raise ValueError("method must be 'uniform' or 'cosine'")


def mc_average(funcs: Sequence[Callable], dim: int, a1: float, a2: float, w1: float, w2: float,
               n: int = 2_000_000, seed: int = 0, method: str = "cosine",
               batch: int = 250_000):
    """Monte Carlo estimate of <P> = ∫dv1 dv2 φ_a1 φ_a2 ∫dσ̂ Θ(σ̂·g)(σ̂·g) P for each P.

    Each ``func(v1, v2, s, v1p, v2p)`` maps arrays of shape (N, dim) to an array (N,).
    v1p = v1 − w1(σ̂·g)σ̂, v2p = v2 + w2(σ̂·g)σ̂.  Returns (means, standard errors).
    """
    rng = np.random.default_rng(seed)
    k = len(funcs)
    s = np.zeros(k)
    s2 = np.zeros(k)
    done = 0
    while done < n:
        m = min(batch, n - done)
        v1 = rng.standard_normal((m, dim)) / np.sqrt(2 * a1)
        v2 = rng.standard_normal((m, dim)) / np.sqrt(2 * a2)
        g = v1 - v2
        sig, wt = sample_sigma(g, rng, method)
        sg = np.einsum("ij,ij->i", sig, g)
        v1p = v1 - (w1 * sg)[:, None] * sig
        v2p = v2 + (w2 * sg)[:, None] * sig
        for i, f in enumerate(funcs):
            x = wt * f(v1, v2, sig, v1p, v2p)
            s[i] += x.sum()
            s2[i] += (x * x).sum()
        done += m
    mean = s / n
    var = np.maximum(s2 / n - mean ** 2, 0.0)
    return mean, np.sqrt(var / n)


def quad_average(funcs: Sequence[Callable], dim: int, a1: float, a2: float, w1: float,
                 w2: float, n_gh: int = 7, n_r: int = 8, n_chi: int = 0, n_phi: int = 14):
    """Deterministic quadrature of <P> for rotation-invariant polynomial integrands P.

    Same integral as :func:`mc_average` (d = 2 or 3), but computed on a tensor grid:
    with G = (a1 v1 + a2 v2)/(a1+a2) and g = v1 − v2 (unit Jacobian; the two Gaussians
    factorize with exponents A = a1+a2 and b = a1a2/A), isotropy lets us fix ĝ = e_1:

    * G: Gauss–Hermite product rule (exact for polynomials of degree < 2 n_gh per axis);
    * |g| = r: generalized Gauss–Laguerre in t = b r² with exponent (d−1)/2 (exact for
      r × even polynomial, which is what the G and σ̂ integrations leave);
    * σ̂ on the hemisphere σ̂·ĝ > 0: d = 3: Gauss–Legendre in cosχ ∈ (0,1) and the
      trapezoidal rule in the azimuth; d = 2: Gauss–Legendre in χ ∈ (−π/2, π/2).

    With the default node numbers, polynomial integrands of degree <= 13 in the velocities
    (all the named integrals, also with linear=False) are integrated to ~1e−13 relative
    accuracy; raise the node numbers for higher degrees.  Independent of the closed-form moment formulas of engine.py.
    """
    from scipy.special import roots_genlaguerre

    if dim not in (2, 3):
        raise ValueError("quad_average supports d = 2 and d = 3")
    if not n_chi:
        n_chi = 10 if dim == 3 else 24
    A = a1 + a2
    b = a1 * a2 / A
    beta1, beta2 = a1 / A, a2 / A
    # G grid
    x, wx = np.polynomial.hermite.hermgauss(n_gh)
    grids = np.meshgrid(*([x] * dim), indexing="ij")
    Gpts = np.stack([gr.ravel() for gr in grids], axis=1) / np.sqrt(A)
    wG = np.ones(len(Gpts))
    wgrids = np.meshgrid(*([wx] * dim), indexing="ij")
    for wg in wgrids:
        wG = wG * wg.ravel()
    wG = wG / np.pi ** (dim / 2)
    # σ̂ grid (hemisphere around e_1), with the measure dσ̂
    if dim == 3:
        u, wu = np.polynomial.legendre.leggauss(n_chi)
        u = 0.5 * (u + 1)
        wu = 0.5 * wu
        phi = 2 * np.pi * np.arange(n_phi) / n_phi
        U, PH = np.meshgrid(u, phi, indexing="ij")
        st = np.sqrt(1 - U ** 2)
        S = np.stack([U.ravel(), (st * np.cos(PH)).ravel(), (st * np.sin(PH)).ravel()], axis=1)
        wS = (wu[:, None] * np.full(n_phi, 2 * np.pi / n_phi)[None, :]).ravel()
    else:
        chi, wc = np.polynomial.legendre.leggauss(n_chi)
        chi = chi * np.pi / 2
        wc = wc * np.pi / 2
        S = np.stack([np.cos(chi), np.sin(chi)], axis=1)
        wS = wc
    cosS = S[:, 0]
    # radial grid: ∫_0^∞ r^{d−1} e^{−b r²} F(r) dr with F(r) = r H(r)
    t, wt = roots_genlaguerre(n_r, (dim - 1) / 2)
    r = np.sqrt(t / b)
    norm_r = sphere_area(dim) * (b / np.pi) ** (dim / 2) / (2 * b ** ((dim + 1) / 2))
    # all (G, σ̂) pairs
    nG, nS = len(Gpts), len(S)
    Gall = np.repeat(Gpts, nS, axis=0)
    Sall = np.tile(S, (nG, 1))
    wGS = np.repeat(wG, nS) * np.tile(wS * cosS, nG)      # includes cosχ of the weight
    e1 = np.zeros(dim)
    e1[0] = 1.0
    tot = np.zeros(len(funcs))
    for rk, wk in zip(r, wt):
        v1 = Gall + beta2 * rk * e1
        v2 = Gall - beta1 * rk * e1
        sg = rk * Sall[:, 0]
        v1p = v1 - (w1 * sg)[:, None] * Sall
        v2p = v2 + (w2 * sg)[:, None] * Sall
        # F(r)/r = Σ (weights incl. cosχ) P ; the r of the weight cancels the 1/r
        for i, f in enumerate(funcs):
            tot[i] += wk * np.dot(wGS, f(v1, v2, Sall, v1p, v2p))
    return tot * norm_r


# ---------------------------------------------------------------------------------------
# the named integrals of integrals.py, written directly from their definitions
# ---------------------------------------------------------------------------------------
NAMES = ("second_moment", "fourth_moment", "mass_first", "mass_second", "viscosity_first",
         "viscosity_second", "heat_first", "heat_second", "heat_mass_first",
         "heat_mass_second", "mass_self", "viscosity_self", "heat_self", "heat_mass_self")


def _sq(v):
    return np.einsum("ij,ij->i", v, v)


def _dot(a, b):
    return np.einsum("ij,ij->i", a, b)


def named_integrands(p: Mapping[str, float], pair: str = "ij", part: str = "total",
                     linear: bool = True, weight: str = "M") -> dict:
    """Numpy integrands (functions of v1, v2, s, v1p, v2p) of the named integrals.

    ``p`` holds d, m_i, m_j, T_i, T_j, c_i, c_j (for pair='ii' only the i values are used).
    ``part``: 'total' (with the given c's), or the coefficient of c^0, c_i or c_j
    ('c0', 'ci', 'cj') of the integral linearized in the cumulants.
    The moment integrals with ``linear`` use W_i W_j -> W_i + W_j − 1.
    The *_self integrands are meaningful for pair='ii' only.  ``weight='f'``: the trial
    functions carry the HCS weight f_k X_k instead of f_{k,M} X_k (linearized like the
    moment integrals when ``linear``).
    """
    dim = int(p["d"])
    mi, Ti, ci = p["m_i"], p["T_i"], p["c_i"]
    if pair == "ii":
        mj, Tj, cj = mi, Ti, ci
    else:
        mj, Tj, cj = p["m_j"], p["T_j"], p["c_j"]

    def sonine(v, m, T):   # y² − (d+2)y + d(d+2)/4, divided by 4
        y = m * _sq(v) / (2 * T)
        return (y * y - (dim + 2) * y + dim * (dim + 2) / 4.0) / 4.0

    # W_i(v1), W_j(v2) and the product, per requested part
    def weights(v1, v2):
        si, sj = sonine(v1, mi, Ti), sonine(v2, mj, Tj)
        one = np.ones_like(si)
        if pair == "ii":
            if part == "total":
                Wi, Wj = 1 + ci * si, 1 + ci * sj
                prod = Wi + Wj - 1 if linear else Wi * Wj
            elif part == "c0":
                Wi, Wj, prod = one, one, one
            elif part == "ci":   # coefficient of c_i (both slots carry c_i)
                Wi, Wj, prod = si, sj, si + sj
            else:
                z = 0 * one
                Wi, Wj, prod = z, z, z
            return Wi, Wj, prod
        if part == "total":
            Wi, Wj = 1 + ci * si, 1 + cj * sj
            prod = Wi + Wj - 1 if linear else Wi * Wj
        elif part == "c0":
            Wi, Wj, prod = one, one, one
        elif part == "ci":
            Wi, Wj, prod = si, 0 * one, si
        elif part == "cj":
            Wi, Wj, prod = 0 * one, sj, sj
        else:
            raise ValueError(part)
        return Wi, Wj, prod

    def S(v, m, T):
        return m * _sq(v) / 2 - (dim + 2) * T / 2

    eye = np.eye(dim)

    def R(v, m):
        return m * (np.einsum("ia,ib->iab", v, v) - _sq(v)[:, None, None] * eye / dim)

    def c2(A, B):
        return np.einsum("iab,iab->i", A, B)

    out = {}

    def second_moment(v1, v2, s, v1p, v2p):
        return weights(v1, v2)[2] * (_sq(v1p) - _sq(v1))

    def fourth_moment(v1, v2, s, v1p, v2p):
        return weights(v1, v2)[2] * (_sq(v1p) ** 2 - _sq(v1) ** 2)

    def w_first(v1, v2):   # G-side weight W_j (and the trial's own W_i for weight 'f')
        w = weights(v1, v2)
        return w[2] if weight == "f" else w[1]

    def w_second(v1, v2):
        w = weights(v1, v2)
        return w[2] if weight == "f" else w[0]

    # ψ·J[F,G]: first slot F = φ_i X_i(v1), G = φ_j W_j ; second: F = φ_i W_i, G = φ_j X_j(v2)
    def mass_first(v1, v2, s, v1p, v2p):
        return w_first(v1, v2) * mi * (_dot(v1, v1p) - _sq(v1))

    def mass_second(v1, v2, s, v1p, v2p):
        return w_second(v1, v2) * mi * (_dot(v2, v1p) - _dot(v2, v1))

    def viscosity_first(v1, v2, s, v1p, v2p):
        X = R(v1, mi)
        return w_first(v1, v2) * (c2(X, R(v1p, mi)) - c2(X, R(v1, mi)))

    def viscosity_second(v1, v2, s, v1p, v2p):
        X = R(v2, mj)
        return w_second(v1, v2) * (c2(X, R(v1p, mi)) - c2(X, R(v1, mi)))

    def heat_first(v1, v2, s, v1p, v2p):
        X = S(v1, mi, Ti)[:, None] * v1
        return w_first(v1, v2) * (_dot(X, S(v1p, mi, Ti)[:, None] * v1p)
                                      - _dot(X, S(v1, mi, Ti)[:, None] * v1))

    def heat_second(v1, v2, s, v1p, v2p):
        X = S(v2, mj, Tj)[:, None] * v2
        return w_second(v1, v2) * (_dot(X, S(v1p, mi, Ti)[:, None] * v1p)
                                      - _dot(X, S(v1, mi, Ti)[:, None] * v1))

    def heat_mass_first(v1, v2, s, v1p, v2p):
        X = v1
        return w_first(v1, v2) * (_dot(X, S(v1p, mi, Ti)[:, None] * v1p)
                                      - _dot(X, S(v1, mi, Ti)[:, None] * v1))

    def heat_mass_second(v1, v2, s, v1p, v2p):
        X = v2
        return w_second(v1, v2) * (_dot(X, S(v1p, mi, Ti)[:, None] * v1p)
                                      - _dot(X, S(v1, mi, Ti)[:, None] * v1))

    for f in (second_moment, fourth_moment, mass_first, mass_second, viscosity_first,
              viscosity_second, heat_first, heat_second, heat_mass_first, heat_mass_second):
        out[f.__name__] = f
    for k in ("mass", "viscosity", "heat", "heat_mass"):
        f1, f2 = out[k + "_first"], out[k + "_second"]
        out[k + "_self"] = (lambda a, b: (lambda *x: a(*x) + b(*x)))(f1, f2)
    return out


def _pair_args(p, pair):
    dim = int(p["d"])
    mi, Ti = p["m_i"], p["T_i"]
    mj, Tj, nj = (mi, Ti, p["n_i"]) if pair == "ii" else (p["m_j"], p["T_j"], p["n_j"])
    alpha = p["alpha"]
    args = (dim, mi / (2 * Ti), mj / (2 * Tj), mj * (1 + alpha) / (mi + mj), mi * (1 + alpha) / (mi + mj))
    pref = p["n_i"] * nj * p["sigma"] ** (dim - 1)
    return args, pref


def mc_named(p: Mapping[str, float], pair: str = "ij", names: Sequence[str] = NAMES,
             part: str = "total", n: int = 2_000_000, seed: int = 0, method: str = "cosine",
             linear: bool = True, weight: str = "M"):
    """MC values (dimensional: times n_i n_j σ^{d−1}) of the named integrals.

    ``p`` needs d, m_i, m_j, T_i, T_j, n_i, n_j, c_i, c_j, sigma, alpha.
    Returns {name: (value, standard error)}.
    """
    args, pref = _pair_args(p, pair)
    fns = named_integrands(p, pair, part, linear, weight)
    mean, se = mc_average([fns[k] for k in names], *args, n=n, seed=seed, method=method)
    return {k: (pref * m, pref * e) for k, m, e in zip(names, mean, se)}


def quad_named(p: Mapping[str, float], pair: str = "ij", names: Sequence[str] = NAMES,
               part: str = "total", linear: bool = True, weight: str = "M", **kw):
    """Deterministic-quadrature values (dimensional) of the named integrals: {name: value}."""
    args, pref = _pair_args(p, pair)
    fns = named_integrands(p, pair, part, linear, weight)
    vals = quad_average([fns[k] for k in names], *args, **kw)
    return {k: pref * v for k, v in zip(names, vals)}


# ---------------------------------------------------------------------------------------
def _symbolic(name: str, pair: str, dim: int, linear: bool = True, weight: str = "M"):
    from . import integrals as I

    if name == "second_moment":
        return I.second_moment(pair, dim, linear)
    if name == "fourth_moment":
        return I.fourth_moment(pair, dim, linear)
    kind, which = name.rsplit("_", 1)
    if which == "first":
        return I.first_ij(kind, dim, linear, weight=weight)
    if which == "second":
        return I.second_ij(kind, dim, linear, weight=weight)
    return I.self_ii(kind, dim, linear, weight=weight)


def symbolic_value(name: str, p: Mapping[str, float], pair: str = "ij", linear: bool = True,
                   general_d: bool = False, weight: str = "M"):
    """Numerical value of the symbolic result for the named integral at parameters ``p``.

    With ``general_d`` the general-d expression is derived and d = p['d'] substituted;
    otherwise the integral is derived directly for the integer dimension.
    """
    from . import integrals as I

    dim = int(p["d"])
    e = _symbolic(name, pair, I.d if general_d else dim, linear, weight)
    if general_d:
        e = e.subs(I.d, dim)
    vals = {I.m_i: p["m_i"], I.T_i: p["T_i"], I.n_i: p["n_i"], I.c_i: p["c_i"],
            I.m_j: p.get("m_j", 1.0), I.T_j: p.get("T_j", 1.0), I.n_j: p.get("n_j", 1.0),
            I.c_j: p.get("c_j", 0.0), I.sigma_ij: p["sigma"], I.sigma_ii: p["sigma"],
            I.alpha_ij: p["alpha"], I.alpha_ii: p["alpha"]}
    return float(e.subs(vals).evalf(20))


def random_point(rng: np.random.Generator, dim: int) -> dict:
    return dict(d=dim, m_i=rng.uniform(0.3, 3), m_j=rng.uniform(0.3, 3), T_i=rng.uniform(0.4, 2),
                T_j=rng.uniform(0.4, 2), n_i=rng.uniform(0.5, 2), n_j=rng.uniform(0.5, 2),
                c_i=rng.uniform(-0.6, 0.6), c_j=rng.uniform(-0.6, 0.6),
                sigma=rng.uniform(0.5, 1.5), alpha=rng.uniform(0.3, 1.0))


def main(argv=None) -> int:
    import argparse
    import sys
    from pathlib import Path

    sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--n", type=int, default=2_000_000)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--method", default="cosine", choices=("cosine", "uniform"))
    args = ap.parse_args(argv)
    from derive import check_numeric as cn
    rng = np.random.default_rng(args.seed)
    worst = 0.0
    for dim in (2, 3):
        p = random_point(rng, dim)
        print(f"d = {dim}: " + ", ".join(f"{k}={v:.4g}" for k, v in p.items() if k != "d"))
        for pair, names in (("ij", NAMES[:10]), ("ii", ("second_moment", "fourth_moment") + NAMES[10:])):
            mc = cn.mc_named(p, pair, names, n=args.n, seed=args.seed + dim, method=args.method)
            for k in names:
                sym = cn.symbolic_value(k, p, pair)
                val, err = mc[k]
                z = (sym - val) / err if err > 0 else 0.0
                worst = max(worst, abs(z))
                print(f"  {pair} {k:18s} symbolic {sym: .8e}  MC {val: .8e} ± {err:.1e}  ({z:+.2f}σ)")
    print(f"largest deviation: {worst:.2f}σ")
    return 0 if worst < 5 else 1


if __name__ == "__main__":
    raise SystemExit(main())
