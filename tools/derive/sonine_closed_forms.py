"""Exact closed forms of the Sonine collision integrals (generator).

Writes ``src/granmix/theory/sonine/_closed_forms.npz``: every collision integral of the
families of :mod:`granmix.theory.sonine.integrals` (``VL``, ``VM``, ``TL``, ``TM`` for the
Chapman–Enskog problem, ``SS`` for the homogeneous cooling state) as an exact polynomial in
the two pair variables

    u = q^2 = theta_j/(theta_i + theta_j),      lam = mu_ji (1 + alpha_ij)/u,

for d = 2 and 3, Sonine orders k, l < N_CF and reference orders m <= M_CF.  The
computation mirrors the run-time algorithm step by step, but in exact arithmetic
(python-flint multivariate polynomials over Q in g, h, q, p, lam, and Python fractions):

1. the parallel components x = q g + p h, z = -p g + q h, x' = q (1 - lam) g + p h as
   polynomials, the Laguerre polynomials of x^2, x'^2, z^2 by their recurrence;
2. the parallel expectation E[g_+ g^a h^b] = Gamma(a/2 + 1)/(2 sqrt(pi)) (b - 1)!!/2^(b/2)
   (odd b: 0) applied term by term -- every term with odd a must cancel, which is checked;
3. the perpendicular contractions with the exact Laguerre moments (perp tables);
4. p^2 = 1 - q^2, q^2 = u.

Each element is stored in Bernstein form in u (degree D) and monomials in lam,

    F = sum_{r<=D} sum_{t<=dl} beta[r, t] u^r (1 - u)^(D - r) (lam - LAM_C)^t,

with beta times 1/(2 sqrt(pi)) rounded once to double precision (the monomial basis in u
loses up to five digits at N = 5; the Bernstein basis is well conditioned on [0, 1]).

Every family (the transport families and SS) is stored about each centre of
TRANSPORT_CENTRES (0, 3/4 and LAM_C = 3/2: the same exact polynomial, re-expanded exactly
before the one rounding).  Every element vanishes at lam = 0 (X' = X: no collision), so at
small lam the value is O(lam) while the terms about 3/2 are O(1): about 3/2 the rounding costs
up to 7e-9 of the Maxwellian block at lam = 0.01 (N = 6, M = 4; SS, K_S = 5: 1.3e-12 of the
block of a test order), about 0 it stays below 1e-14 there (SS: 1e-15).

Run from the repository root (needs ``pip install python-flint``, a development tool):

    python tools/derive/sonine_closed_forms.py                     # rewrite the data file (~1.5 min)
    python tools/derive/sonine_closed_forms.py --check             # exit 1 if it would change
    python tools/derive/sonine_closed_forms.py --check-subset 3 2 3  # the same for low orders (s)
"""
from __future__ import annotations

import argparse
import io
import math
import sys
import time
from fractions import Fraction as Fr
from math import comb, factorial
from pathlib import Path

import numpy as np

try:
    import flint
except ImportError:  # pragma: no cover - development tool
    flint = None

#: orders covered by the closed forms (k, l < N_CF; reference polynomials m <= M_CF)
N_CF = 6
M_CF = 4
#: scalar (HCS) family: test orders k <= K_S, particle orders m, n <= K_S
K_S = 5
DIMENSIONS = (2, 3)
#: centre of the lam expansion (lam = 1 + alpha for like particles at equal temperature)
LAM_C = Fr(3, 2)
#: centres of the lam expansions of every family (VL, VM, TL, TM and SS), increasing; the
#: data keys of centre i are d{d}_{family}_coef_c{i} (LAM_C: d{d}_{family}_coef)
TRANSPORT_CENTRES = (Fr(0), Fr(3, 4), LAM_C)
TARGET = Path(__file__).resolve().parents[2] / "src" / "granmix" / "theory" / "sonine" / "_closed_forms.npz"


def _ctx():
    return flint.fmpq_mpoly_ctx.get(("g", "h", "q", "p", "l"), "lex")


def _fq(x: Fr):
    return flint.fmpq(x.numerator, x.denominator)


def _lag_list(alpha: Fr, Y, n: int, one):
    a = _fq(alpha)
    out = [one]
    if n > 1:
        out.append((1 + a) * one - Y)
    for k in range(1, n - 1):
        out.append((((2 * k + 1 + a) * one - Y) * out[k] - (k + a) * out[k - 1]) * flint.fmpq(1, k + 1))
    return out[:n]


def _dfact(n: int) -> int:
    r = 1
    for i in range(n - 1, 0, -2):
        r *= i
    return r


def _omega(poly) -> dict:
    """E_parallel[g_+ poly] * 2 sqrt(pi) as {(qe, pe, le): Fraction}."""
    out: dict = {}
    for exps, c in zip(poly.monoms(), poly.coeffs()):
        a, b, qe, pe, le = (int(e) for e in exps)
        if b % 2:
            continue
        if a % 2:
            raise AssertionError("a term with an odd power of g survived")  # cannot happen
        val = Fr(int(c.p), int(c.q)) * factorial(a // 2) * Fr(_dfact(b), 2 ** (b // 2))
        key = (qe, pe, le)
        out[key] = out.get(key, 0) + val
    return {k: v for k, v in out.items() if v}


def _add(acc: dict, dct: dict, factor: Fr) -> None:
    if not factor:
        return
    for k, v in dct.items():
        acc[k] = acc.get(k, 0) + factor * v


def _to_ul(dct: dict, odd: bool = False) -> dict:
    """q^(2r) p^(2s) lam^t -> the Bernstein form in u = q^2, v = p^2 = 1 - u.

    Every lower-degree term is homogenized with (u + v)^k = 1 (positive binomial
    weights, no cancellation), so the result is sum_t lam^t sum_r beta[t, r] u^r v^(D-r)
    with one degree D for the element: {(r, t): Fraction} (monomials lam^t: centre 0,
    :func:`recentre` for another), D = max(r + s).  The Bernstein
    basis is well conditioned on 0 <= u <= 1 (the monomial basis in u is not).
    ``odd=True`` (the VM family, whose integrand is odd in the partner's parallel
    velocity): every term carries one factor p q, which is divided out.
    """
    terms = []
    for (qe, pe, le), c in dct.items():
        if odd:
            if not (qe % 2 and pe % 2):
                raise AssertionError("VM term without the factor p q")
            qe, pe = qe - 1, pe - 1
        if qe % 2 or pe % 2:
            raise AssertionError("odd power of q or p in a collision integral")
        terms.append((qe // 2, pe // 2, le, c))
    if not terms:
        return {}
    D = max(r + s for r, s, _, _ in terms)
    res: dict = {}
    for r, s, t, c in terms:
        k = D - r - s
        for i in range(k + 1):
            key = (r + i, t)
            res[key] = res.get(key, 0) + c * comb(k, i)
    res = {k_: v for k_, v in res.items() if v}
    res["D"] = D
    return res


def recentre(poly: dict, centre: Fr) -> dict:
    """{(r, t): coefficient of u^r (1-u)^(D-r) lam^t} -> the same about ``centre``:
    lam^t = sum_j binom(t, j) centre^(t-j) (lam - centre)^j (exact)."""
    shifted: dict = {}
    for key, c in poly.items():
        if key == "D":
            continue
        r, t = key
        for j in range(t + 1):
            k_ = (r, j)
            shifted[k_] = shifted.get(k_, 0) + c * comb(t, j) * centre ** (t - j)
    shifted = {k_: v for k_, v in shifted.items() if v}
    if "D" in poly:
        shifted["D"] = poly["D"]
    return shifted


def perp_tables(beta: Fr, n: int):
    """Exact h[a], t1[a][b], t2[a][b] (see granmix.theory.sonine.integrals.perp_tables)."""
    m = n + 2
    h = [Fr(1)]
    for a in range(1, m):
        h.append(h[-1] * (beta + a) / a)
    R = [[Fr(0)] * m for _ in range(m)]
    for b in range(m):
        if b + 1 < m:
            R[b + 1][b] = Fr(-(b + 1))
        R[b][b] = 2 * b + beta + 1
        if b >= 1:
            R[b - 1][b] = -(b + beta)
    R2 = [[sum(R[a][c] * R[c][b] for c in range(m)) for b in range(m)] for a in range(m)]
    t1 = [[h[a] * R[a][b] for b in range(n)] for a in range(n)]
    t2 = [[h[a] * R2[a][b] for b in range(n)] for a in range(n)]
    return h[:n], t1, t2


def transport_families(d: int, N: int, M: int) -> dict:
    """Exact VL, VM, TL, TM: {(family, m, k, l): {(u_exp, lam_exp): Fraction}}."""
    ctx = _ctx()
    g, h, q, p, l = ctx.gens()
    one = ctx.from_dict({(0, 0, 0, 0, 0): 1})
    x = q * g + p * h
    z = -p * g + q * h
    xp = q * (1 - l) * g + p * h
    x2, xp2, z2 = x * x, xp * xp, z * z
    half, three_half, mhalf = Fr(1, 2), Fr(3, 2), Fr(-1, 2)
    Ex, Exp, Ez = (_lag_list(half, Y, N, one) for Y in (x2, xp2, z2))
    Fx, Fxp, Fz = (_lag_list(three_half, Y, N, one) for Y in (x2, xp2, z2))
    Px = _lag_list(mhalf, x2, M + 1, one)
    Pz = _lag_list(mhalf, z2, M + 1, one)
    dinv = Fr(1, d)
    beta = Fr(d - 3, 2)
    hh, t1, t2 = perp_tables(beta, max(N, M + 1))
    dv = [xp * Exp[j] - x * Ex[j] for j in range(N)]
    ev = [Exp[j] - Ex[j] for j in range(N)]
    c1 = 2 * x * xp - (x2 + xp2) * _fq(dinv)
    c1l = (2 - 2 * dinv)
    tv0 = [xp2 * Fxp[j] - x2 * Fx[j] for j in range(N)]
    tv1 = [c1 * Fxp[j] - _fq(c1l) * x2 * Fx[j] for j in range(N)]
    tv2 = [Fxp[j] - Fx[j] for j in range(N)]
    ms = [0] + list(range(2, M + 1))
    out: dict = {}
    # L-type (partner carries L_m(Z^2) -> only its parallel part L_m^(-1/2)(z^2) survives)
    for m in ms:
        U = {(i, j): _omega(Pz[m] * x * Ex[i] * dv[j]) for i in range(N) for j in range(N)}
        W = {(i, j): _omega(Pz[m] * Ex[i] * ev[j]) for i in range(N) for j in range(N)}
        A0 = {(i, j): _omega(Pz[m] * x2 * Fx[i] * tv0[j]) for i in range(N) for j in range(N)}
        A1 = {(i, j): _omega(Pz[m] * Fx[i] * tv1[j]) for i in range(N) for j in range(N)}
        A2 = {(i, j): _omega(Pz[m] * Fx[i] * tv2[j]) for i in range(N) for j in range(N)}
        for k in range(N):
            for ll in range(N):
                sv: dict = {}
                st: dict = {}
                for i in range(ll + 1):
                    for j in range(k + 1):
                        aa, bb = ll - i, k - j
                        if aa == bb:
                            _add(sv, U[i, j], hh[aa])
                            _add(st, A0[i, j], (1 - dinv) * hh[aa])
                        _add(sv, W[i, j], t1[aa][bb])
                        _add(st, A1[i, j], t1[aa][bb])
                        _add(st, A2[i, j], (1 - dinv) * t2[aa][bb])
                out["VL", m, k, ll] = _to_ul(sv)
                out["TL", m, k, ll] = _to_ul(st)
    # M-type (particle 1 carries L_m(X^2), split by the addition theorem)
    Av = {(aa, j, ll): _omega(Px[aa] * dv[j] * z * Ez[ll])
          for aa in range(M + 1) for j in range(N) for ll in range(N)}
    B0 = {(aa, j, ll): _omega(Px[aa] * tv0[j] * z2 * Fz[ll])
          for aa in range(M + 1) for j in range(N) for ll in range(N)}
    B1 = {(aa, j, ll): _omega(Px[aa] * tv0[j] * Fz[ll])
          for aa in range(M + 1) for j in range(N) for ll in range(N)}
    B2 = {(aa, j, ll): _omega(Px[aa] * tv2[j] * z2 * Fz[ll])
          for aa in range(M + 1) for j in range(N) for ll in range(N)}
    B3 = {(aa, j, ll): _omega(Px[aa] * tv2[j] * Fz[ll])
          for aa in range(M + 1) for j in range(N) for ll in range(N)}
    s1_0 = beta + 1
    c_tm = Fr(1, d - 1) - dinv
    for m in ms:
        for k in range(N):
            for ll in range(N):
                sv: dict = {}
                st: dict = {}
                for aa in range(m + 1):
                    c = m - aa
                    for j in range(k + 1):
                        bb = k - j
                        t0v = hh[bb] if bb == c else Fr(0)
                        t1v = t1[bb][c]
                        _add(sv, Av[aa, j, ll], t0v)
                        _add(st, B0[aa, j, ll], (1 - dinv) * t0v)
                        _add(st, B2[aa, j, ll], -dinv * t1v)
                        _add(st, B1[aa, j, ll], -dinv * t0v * s1_0)
                        _add(st, B3[aa, j, ll], c_tm * t1v * s1_0)
                        if ll >= 1:
                            _add(st, B1[aa, j, ll - 1], dinv * t0v * s1_0)
                            _add(st, B3[aa, j, ll - 1], -c_tm * t1v * s1_0)
                out["VM", m, k, ll] = _to_ul(sv, odd=True)
                out["TM", m, k, ll] = _to_ul(st)
    return out


def scalar_family(d: int, K: int) -> dict:
    """Exact SS[k, m, n], k, m, n <= K: {("SS", k, m, n): {(u_exp, lam_exp): Fraction}}."""
    ctx = _ctx()
    g, h, q, p, l = ctx.gens()
    one = ctx.from_dict({(0, 0, 0, 0, 0): 1})
    x = q * g + p * h
    z = -p * g + q * h
    xp = q * (1 - l) * g + p * h
    mhalf = Fr(-1, 2)
    Px = _lag_list(mhalf, x * x, K + 1, one)
    Pxp = _lag_list(mhalf, xp * xp, K + 1, one)
    Pz = _lag_list(mhalf, z * z, K + 1, one)
    hh, _t1, _t2 = perp_tables(Fr(d - 3, 2), K + 1)
    C = {(nn, aa, j): _omega(Pz[nn] * Px[aa] * (Pxp[j] - Px[j]))
         for nn in range(K + 1) for aa in range(K + 1) for j in range(K + 1)}
    out: dict = {}
    for k in range(K + 1):
        for m in range(K + 1):
            for nn in range(K + 1):
                s: dict = {}
                for j in range(k + 1):
                    aa = m - (k - j)
                    if 0 <= aa <= m:
                        _add(s, C[nn, aa, j], hh[k - j])
                out["SS", k, m, nn] = _to_ul(s)
    return out


FAMILIES = ("VL", "VM", "TL", "TM")


def _pack_one(src: dict, shape: tuple, keys: list, centre: Fr):
    """Index (offset, du, dl) and coefficients of the elements ``keys`` about ``centre``."""
    scale = 1.0 / (2.0 * math.sqrt(math.pi))
    index = np.zeros(shape + (3,), dtype=np.int64)
    coef = []
    for key in keys:
        poly = recentre(dict(src.get(key, {})), centre)
        du = poly.pop("D", 0)
        dl = max((e[1] for e in poly), default=0)
        block = np.zeros((du + 1, dl + 1))
        for (a, b), v in poly.items():
            block[a, b] = float(v) * scale if v else 0.0
        index[key[1:]] = (len(coef), du, dl)
        coef.extend(block.ravel().tolist())
    return index, np.array(coef, dtype=float)


def pack(d: int, fams: dict, scal: dict) -> dict:
    """Flatten into arrays: per family an index (m|k, k|m, l|n) -> (offset, du, dl) and the
    coefficients about LAM_C (``coef``) and about each other centre i of TRANSPORT_CENTRES
    (``coef_c{i}``; the degrees, so the index, do not depend on the centre)."""
    arrays = {}
    for name, shape, keys in (
        [(f, (M_CF + 1, N_CF, N_CF), [(f, m, k, l) for m in range(M_CF + 1) for k in range(N_CF)
                                       for l in range(N_CF)]) for f in FAMILIES]
        + [("SS", (K_S + 1, K_S + 1, K_S + 1), [("SS", k, m, n) for k in range(K_S + 1)
                                                 for m in range(K_S + 1) for n in range(K_S + 1)])]
    ):
        src = scal if name == "SS" else fams
        index, coef = _pack_one(src, shape, keys, LAM_C)
        arrays[f"d{d}_{name}_index"] = index
        arrays[f"d{d}_{name}_coef"] = coef
        for i, c in enumerate(TRANSPORT_CENTRES):
            if c == LAM_C:
                continue
            idx_c, coef_c = _pack_one(src, shape, keys, c)
            assert np.array_equal(idx_c, index)
            arrays[f"d{d}_{name}_coef_c{i}"] = coef_c
    return arrays


def generate(verbose: bool = False) -> dict:
    if flint is None:
        raise SystemExit("python-flint is needed: pip install python-flint")
    arrays = {"N_CF": np.array(N_CF), "M_CF": np.array(M_CF), "K_S": np.array(K_S),
              "LAM_C": np.array(float(LAM_C)),
              "TRANSPORT_CENTRES": np.array([float(c) for c in TRANSPORT_CENTRES])}
    for d in DIMENSIONS:
        t = time.time()
        fams = transport_families(d, N_CF, M_CF)
        scal = scalar_family(d, K_S)
        arrays.update(pack(d, fams, scal))
        if verbose:
            print(f"d = {d}: {time.time() - t:.1f} s", file=sys.stderr)
    return arrays


def _serialize(arrays: dict) -> bytes:
    buf = io.BytesIO()
    np.savez_compressed(buf, **arrays)
    return buf.getvalue()


def check_subset(N: int, M: int, K: int) -> list[str]:
    """Regenerate the elements with k, l < N, m <= M (SS: all orders <= K) and compare them,
    coefficient by coefficient, about every centre, with the stored file; returns the list of
    mismatches.  Each element is computed independently of the table size, so this is an
    exact check of a part of the table (fast enough for the test suite)."""
    global N_CF, M_CF, K_S
    saved = (N_CF, M_CF, K_S)
    N_CF, M_CF, K_S = N, M, K
    try:
        new = generate()
    finally:
        N_CF, M_CF, K_S = saved
    bad = []
    with np.load(TARGET) as cur:
        for d in DIMENSIONS:
            for f in FAMILIES + ("SS",):
                ni, ci = new[f"d{d}_{f}_index"], cur[f"d{d}_{f}_index"]
                coefs = ["coef"] + [f"coef_c{i}" for i, c in enumerate(TRANSPORT_CENTRES) if c != LAM_C]
                for cname in coefs:
                    key_ = f"d{d}_{f}_{cname}"
                    if key_ not in cur.files:
                        bad.append(f"d={d} {f}: {cname} missing")
                        continue
                    nc, cc = new[key_], cur[key_]
                    for key in np.ndindex(ni.shape[:3]):
                        o1, du1, dl1 = ni[key]
                        o2, du2, dl2 = ci[key]
                        a = nc[o1:o1 + (du1 + 1) * (dl1 + 1)]
                        b = cc[o2:o2 + (du2 + 1) * (dl2 + 1)]
                        if (du1, dl1) != (du2, dl2) or not np.array_equal(a, b):
                            bad.append(f"d={d} {f}{key} {cname}")
        if not np.array_equal(cur["TRANSPORT_CENTRES"] if "TRANSPORT_CENTRES" in cur.files else [],
                              new["TRANSPORT_CENTRES"]):
            bad.append("TRANSPORT_CENTRES")
    return bad


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--check", action="store_true", help="exit 1 if the data file is out of date")
    ap.add_argument("--check-subset", nargs=3, type=int, metavar=("N", "M", "K"),
                    help="exit 1 if the elements of orders < N, <= M (SS <= K) differ from the file")
    args = ap.parse_args(argv)
    if args.check_subset:
        bad = check_subset(*args.check_subset)
        if bad:
            print(f"{len(bad)} elements differ from {TARGET}, e.g. {bad[:3]}", file=sys.stderr)
            return 1
        return 0
    arrays = generate(verbose=True)
    if args.check:
        with np.load(TARGET) as cur:
            same = set(cur.files) == set(arrays) and all(np.array_equal(cur[k], arrays[k]) for k in arrays)
        if not same:
            print(f"{TARGET} is out of date; run python tools/derive/sonine_closed_forms.py", file=sys.stderr)
            return 1
        return 0
    TARGET.write_bytes(_serialize(arrays))
    print(f"wrote {TARGET}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
