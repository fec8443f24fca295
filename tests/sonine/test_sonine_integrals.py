"""The arbitrary-order collision integrals (granmix.theory.sonine.integrals / closed_forms).

Independent references:
* the symbolic engine of tools/derive (exact sympy evaluation of the raw weak-form
  integrals, itself checked against deterministic quadrature and Monte Carlo);
* exact moments of the quadrature weights (mpmath);
* conservation laws and the detailed-balance symmetry of the elastic operator;
* the closed forms and the quadrature are two evaluations of the same exact integrals
  (different algorithms: exact rational arithmetic vs. Gauss rules).
"""

from __future__ import annotations

import functools
import math
import subprocess
import sys
from pathlib import Path

import mpmath as mp
import numpy as np
import pytest

from granmix.theory.sonine import basis, closed_forms as CF
from granmix.theory.sonine.integrals import pair_scalar_family, pair_transport_families, perp_tables
from granmix.theory.sonine.transport import collision_matrices, make_workspace

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "tools"))


def S_d(d):
    return 2 * math.pi ** (d / 2) / math.gamma(d / 2)


# ------------------------------------------------------------------------------- rules
@pytest.mark.parametrize("n", [1, 2, 7, 24, 48, basis.NODES_MAX])
def test_halfrange_rule_exact_moments(n):
    """sum w g^k = Gamma(k/2 + 1)/(2 sqrt(pi)) for k <= 2n - 1 (exactness of the rule)."""
    x, w = basis.halfrange_rule(n)
    assert np.all(w > 0) and np.all(x > 0)
    for k in range(0, 2 * n, max(1, (2 * n) // 7)):
        exact = float(mp.gamma(mp.mpf(k) / 2 + 1) / (2 * mp.sqrt(mp.pi)))
        # relative to sum |w g^k|: all terms are positive here
        assert abs(np.sum(w * x**k) - exact) <= 1e-13 * exact


@pytest.mark.parametrize("n", [1, 3, 20, basis.NODES_MAX])
def test_hermite_rule_exact_moments(n):
    x, w = basis.hermite_rule(n)
    for k in range(0, 2 * n, max(2, 2 * ((2 * n) // 10))):
        exact = float(mp.gamma((k + 1) / 2) / mp.sqrt(mp.pi)) if k % 2 == 0 else 0.0
        assert abs(np.sum(w * x**k) - exact) <= 1e-13 * max(exact, 1.0)


def test_generated_rules_are_current():
    """Regenerating the recurrence table gives no diff."""
    r = subprocess.run([sys.executable, str(ROOT / "tools/derive/sonine_rules.py"), "--check"],
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stderr


def test_generated_closed_forms_are_current():
    """Regenerating the closed forms (exact arithmetic, python-flint) gives no diff: every
    element of orders k, l < 3, m <= 2 (HCS family <= 3) is recomputed and compared bit by
    bit with the stored table (the whole table: ``--check``, about a minute)."""
    pytest.importorskip("flint")
    r = subprocess.run([sys.executable, str(ROOT / "tools/derive/sonine_closed_forms.py"),
                        "--check-subset", "3", "2", "3"], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr


def test_stored_rule_tables_are_current():
    """The Gauss rules loaded at import (src/granmix/theory/sonine/_rule_tables.npz) are the
    ones built from the generated recurrence (tools/derive/sonine_rule_tables.py --check), and
    the module uses them."""
    r = subprocess.run([sys.executable, str(ROOT / "tools/derive/sonine_rule_tables.py"), "--check"],
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stdout + r.stderr
    x, w = basis.halfrange_rule(7)
    np.testing.assert_allclose(basis.HALF_X[7, :7], x, rtol=1e-14)
    np.testing.assert_allclose(basis.HALF_W[7, :7], w, rtol=1e-14)


def test_perp_tables_against_quadrature():
    """h, t1, t2 are the Laguerre moments E[R^e L_a L_b], R ~ Gamma(beta + 1)."""
    for beta in (-0.5, 0.0):
        h, t1, t2 = perp_tables(beta, 6)
        y, w = basis.laguerre_rule(20, beta)
        L = np.zeros((6, y.size))
        for i, yy in enumerate(y):
            out = np.empty(6)
            basis.laguerre_all(beta, yy, 6, out)
            L[:, i] = out
        np.testing.assert_allclose(h, np.sum(w * L * L, axis=1), rtol=1e-13)
        np.testing.assert_allclose(t1, (L * w * y) @ L.T, atol=1e-12)
        np.testing.assert_allclose(t2, (L * w * y * y) @ L.T, atol=1e-11)


# ------------------------------------------------------------ against the sympy engine
def _engine_values(d, k, l, m, a1v, a2v, w1v):
    from derive import engine as E

    subs = {E.a1: a1v, E.a2: a2v, E.w1: w1v}
    return {f: float(v.subs(subs)) for f, v in _engine_exprs(d, k, l, m).items()}


@functools.lru_cache(maxsize=None)
def _engine_exprs(d, k, l, m):
    """The four families' element (m, k, l) as exact sympy expressions in a1, a2, w1."""
    import sympy as sp
    from derive import engine as E

    lag = sp.assoc_laguerre
    al = sp.Rational(d, 2)
    y1 = E.a1 * E.V1.sq()
    y1p = E.a1 * E.V1P.sq()
    y2 = E.a2 * E.V2.sq()
    P2 = sp.expand(lag(m, al - 1, y2))
    P1 = sp.expand(lag(m, al - 1, y1))
    ints = {
        "VL": ((E.V1 @ E.V1P) * lag(l, al, y1) * lag(k, al, y1p)
               - (E.V1 @ E.V1) * lag(l, al, y1) * lag(k, al, y1)) * P2,
        "VM": ((E.V2 @ E.V1P) * lag(l, al, y2) * lag(k, al, y1p)
               - (E.V2 @ E.V1) * lag(l, al, y2) * lag(k, al, y1)) * P1,
        "TL": (E.traceless_contract(E.V1, E.V1P, d) * lag(l, al + 1, y1) * lag(k, al + 1, y1p)
               - E.traceless_contract(E.V1, E.V1, d) * lag(l, al + 1, y1) * lag(k, al + 1, y1)) * P2,
        "TM": (E.traceless_contract(E.V2, E.V1P, d) * lag(l, al + 1, y2) * lag(k, al + 1, y1p)
               - E.traceless_contract(E.V2, E.V1, d) * lag(l, al + 1, y2) * lag(k, al + 1, y1)) * P1,
    }
    return {f: E.average(sp.expand(v), d) for f, v in ints.items()}


@pytest.mark.parametrize("d", [2, 3])
@pytest.mark.parametrize("klm", [(0, 0, 0), (1, 0, 0), (0, 1, 2), (2, 1, 0), (1, 1, 2)])
def test_transport_families_against_symbolic_engine(d, klm):
    """Every family equals the exact symbolic weak-form integral (random pair parameters)."""
    k, l, m = klm
    a1v, a2v, w1v = 0.7, 1.9, 0.83
    b = a1v * a2v / (a1v + a2v)
    u = a2v / (a1v + a2v)
    lam = w1v / u
    N, M = max(k, l) + 1, max(m, 0)
    fams = [np.zeros((M + 1, N, N)) for _ in range(4)]
    pair_transport_families(float(d), N, M, u, lam, *fams)
    pref = S_d(d) / math.sqrt(b)
    factor = {"VL": pref / a1v, "VM": pref / math.sqrt(a1v * a2v), "TL": pref / a1v**2, "TM": pref / (a1v * a2v)}
    ref = _engine_values(d, k, l, m, a1v, a2v, w1v)
    for f, arr in zip(("VL", "VM", "TL", "TM"), fams):
        assert arr[m, k, l] * factor[f] == pytest.approx(ref[f], rel=1e-12, abs=1e-14)


@pytest.mark.parametrize("d", [2, 3])
def test_scalar_family_against_symbolic_engine(d):
    import sympy as sp
    from derive import engine as E

    lag = sp.assoc_laguerre
    al = sp.Rational(d, 2)
    a1v, a2v, w1v = 0.7, 1.9, 0.83
    b = a1v * a2v / (a1v + a2v)
    u = a2v / (a1v + a2v)
    SS = np.zeros((4, 3, 4))
    pair_scalar_family(float(d), 3, 2, 3, u, w1v / u, SS)
    y1, y1p, y2 = E.a1 * E.V1.sq(), E.a1 * E.V1P.sq(), E.a2 * E.V2.sq()
    for (k, m, n) in [(1, 0, 0), (2, 2, 0), (2, 0, 2), (3, 2, 3)]:
        expr = (lag(k, al - 1, y1p) - lag(k, al - 1, y1)) * lag(m, al - 1, y1) * lag(n, al - 1, y2)
        ref = float(E.average(sp.expand(expr), d).subs({E.a1: a1v, E.a2: a2v, E.w1: w1v}))
        assert SS[k, m, n] * S_d(d) / math.sqrt(b) == pytest.approx(ref, rel=1e-12, abs=1e-14)


# -------------------------------------------------------- closed forms vs quadrature
def _lam_samples(rng, n, lam_min=1e-3):
    """lambda on every interval of the transport closed forms (lam_min <= lambda <= 4):
    log-uniform from lam_min to 0.3, uniform on [0.3, 1) and [1, 4], and both sides of each split."""
    lo = 10 ** rng.uniform(np.log10(lam_min), np.log10(CF.LAM_SPLIT_LO), n)
    mid = rng.uniform(CF.LAM_SPLIT_LO, CF.LAM_SPLIT_HI, n)
    hi = rng.uniform(CF.LAM_SPLIT_HI, CF.LAM_MAX, n)
    edges = [np.nextafter(CF.LAM_SPLIT_LO, 0), CF.LAM_SPLIT_LO, np.nextafter(CF.LAM_SPLIT_HI, 0),
             CF.LAM_SPLIT_HI, lam_min, CF.LAM_MAX]
    return np.concatenate([lo, mid, hi, edges])


@pytest.mark.parametrize("d", [2, 3])
@pytest.mark.parametrize("N, M", [(1, 0), (4, 2), (6, 3)])
def test_compact_table_equals_family_polynomials(d, N, M):
    """The compact table (Bernstein degree raised, lambda-major, zero elements dropped, rows
    cut after their last lambda power, one block of rows per centre) evaluates every element as
    the generated polynomial about the centre of ``centre_index(lam)`` does (``eval_family_at``,
    sums over its own degrees), to rounding relative to the Maxwellian block; the dropped
    elements are exactly those of the stored tables that are identically zero (the m = 1 rows
    among them), for every centre."""
    if N > CF.N_CF or M > CF.M_CF:
        pytest.skip("beyond the generated closed forms")
    C, D, L, R = CF.dense_table(d, N, M)
    assert C.shape[0] == len(CF.TRANSPORT_CENTRES) * R.shape[0]
    nblk = (M + 1) * N * N
    kept = set(int(r) for r in R[:, 0])
    for fi, f in enumerate(("VL", "VM", "TL", "TM")):
        idx = CF.TABLES[(d, f)][0]
        for co in CF.TRANSPORT_COEFS[(d, f)]:
            for m in range(M + 1):
                for k in range(N):
                    for l in range(N):
                        o, du, dl = idx[m, k, l]
                        zero = not np.any(co[o:o + (du + 1) * (dl + 1)])
                        assert (fi * nblk + (m * N + k) * N + l in kept) == (not zero)
                        if m == 1:
                            assert zero
    rng = np.random.default_rng(11)
    mon = np.empty((D + 1) * (L + 1))
    lams = _lam_samples(rng, 3)
    for lam in lams:
        u = rng.uniform(0.02, 0.98)
        ci = CF.centre_index(lam)
        fam = np.full((4, M + 1, N, N), np.nan)
        CF.eval_transport_dense(C, D, L, R, N, M, u, lam, fam, mon)
        for fi, f in enumerate(("VL", "VM", "TL", "TM")):
            ref = np.zeros((M + 1, N, N))
            CF.eval_family_at(CF.TABLES[(d, f)][0], CF.TRANSPORT_COEFS[(d, f)][ci], M + 1, N, N, u, lam,
                              CF.TRANSPORT_CENTRES[ci], ref)
            if f == "VM":
                ref *= np.sqrt(u * (1 - u))
            # two roundings of one polynomial, relative to the Maxwellian block: eval_family itself is
            # 1.5e-12 from the quadrature at N = 6 (the compact table 6e-13, commit of this test)
            np.testing.assert_allclose(fam[fi], ref, rtol=0, atol=3e-12 * np.max(np.abs(ref[0])))


@pytest.mark.parametrize("d", [2, 3])
@pytest.mark.parametrize("N, M", [(1, 0), (4, 2), (6, 3)])
def test_two_pairs_in_one_pass_equal_one_at_a_time(d, N, M):
    """``eval_transport_dense2`` (the two cross pairs of a point about a shared centre, one pass
    over the table) gives each pair's families as ``eval_transport_dense`` does, element by
    element the same sum of the same products (so equal to a few roundings of the block)."""
    if N > CF.N_CF or M > CF.M_CF:
        pytest.skip("beyond the generated closed forms")
    C, D, L, R = CF.dense_table(d, N, M)
    rng = np.random.default_rng(5)
    nmon = (D + 1) * (L + 1)
    mon = np.full(2 * nmon, np.nan)
    for lam in _lam_samples(rng, 3):
        ci = CF.centre_index(lam)
        lo = (0.0, CF.LAM_SPLIT_LO, CF.LAM_SPLIT_HI)[ci]
        hi = (CF.LAM_SPLIT_LO, CF.LAM_SPLIT_HI, CF.LAM_MAX)[ci]
        lam2 = rng.uniform(max(lo, 1e-3), hi)
        assert CF.centre_index(lam2) == ci
        u1, u2 = rng.uniform(0.02, 0.98, 2)
        f1, f2, g1, g2 = (np.full((4, M + 1, N, N), np.nan) for _ in range(4))
        CF.eval_transport_dense2(C, D, L, R, N, M, u1, lam, u2, lam2, f1, f2, mon[:nmon], mon[nmon:])
        CF.eval_transport_dense(C, D, L, R, N, M, u1, lam, g1, mon)
        CF.eval_transport_dense(C, D, L, R, N, M, u2, lam2, g2, mon)
        for f, g in ((f1, g1), (f2, g2)):
            np.testing.assert_allclose(f, g, rtol=0, atol=1e-14 * np.max(np.abs(g)))


def test_transport_centres_are_one_polynomial():
    """The three stored expansions (about 0, 3/4, 3/2) are the same polynomial: at a lambda
    where all three are well conditioned they agree to rounding of the block."""
    assert CF.TRANSPORT_CENTRES == (0.0, 0.75, 1.5)
    N, M = CF.N_CF, CF.M_CF
    for d in (2, 3):
        for u, lam in ((0.3, 0.4), (0.7, 0.6)):
            vals = []
            for ci, c in enumerate(CF.TRANSPORT_CENTRES):
                v = np.zeros((4, M + 1, N, N))
                for fi, f in enumerate(("VL", "VM", "TL", "TM")):
                    CF.eval_family_at(CF.TABLES[(d, f)][0], CF.TRANSPORT_COEFS[(d, f)][ci], M + 1, N, N, u,
                                      lam, c, v[fi])
                vals.append(v)
            for f in range(4):
                scale = np.max(np.abs(vals[1][f, 0]))
                for v in (vals[0], vals[2]):
                    assert np.max(np.abs(v[f] - vals[1][f])) <= 2e-12 * scale


@pytest.mark.parametrize("d", [2, 3])
def test_closed_forms_equal_quadrature(d):
    """Two exact evaluations (exact rational closed forms / Gauss rules) agree to rounding,
    relative to the scale of the Maxwellian block, where the closed forms are used and the
    quadrature is accurate (0.05 <= lambda <= 4, 0.02 <= u <= 0.98: on each of the three
    expansions and at their joins).  About 3/2 alone this fails by up to 4e-10 at lambda = 0.05
    (and by 2e-12 at lambda = 0.5, N = 6, M = 4: the old window).  Below lambda = 0.05 and above
    4 the quadrature loses digits itself (1.7e-9 of the block at lambda = 6e-3, 1e-8 at 1e5):
    there the closed forms are tested against exact references (below)."""
    rng = np.random.default_rng(7)
    N, M = CF.N_CF, CF.M_CF
    C, D, L, R = CF.dense_table(d, N, M)
    mon = np.empty((D + 1) * (L + 1))
    lams = _lam_samples(rng, 10, lam_min=0.05)
    us = np.concatenate([rng.uniform(0.02, 0.98, lams.size - 4), [0.02, 0.98, 0.9, 0.5]])
    for u, lam in zip(us, lams):
        quad = np.zeros((4, M + 1, N, N))
        pair_transport_families(float(d), N, M, u, lam, quad[0], quad[1], quad[2], quad[3])
        cf = np.zeros((4, M + 1, N, N))
        CF.eval_transport_dense(C, D, L, R, N, M, u, lam, cf, mon)
        for f in range(4):
            scale = np.max(np.abs(quad[f, 0]))
            assert np.max(np.abs(cf[f] - quad[f])) <= 1e-12 * scale, (u, lam, f)
    idx, co = CF.TABLES[(d, "SS")]
    K = CF.K_S
    for _ in range(10):
        u = rng.uniform(0.02, 0.98)
        lam = rng.uniform(CF.LAM_MIN, CF.LAM_MAX)
        a = np.zeros((K + 1, K + 1, K + 1))
        b = np.zeros_like(a)
        pair_scalar_family(float(d), K, K, K, u, lam, a)
        CF.eval_scalar_family(idx, co, K, K, K, u, lam, b)
        assert np.max(np.abs(a - b)) <= 1e-11 * np.max(np.abs(a))


#: (u, w = u lambda) as exact rationals: lambda = 15 ... 1.9e5 (every pair with lambda > 4 has
#: u lambda = mu_ji (1 + alpha_ij) <= 2) and lambda = 1e-3; w = 1 excluded (d = 2: the Maxwellian VL
#: block nearly vanishes there, see closed_forms)
_EXACT_POINTS = [((1, 10), (3, 2)), ((1, 1000), (3, 2)), ((1, 1000), (3, 10)), ((1, 100000), (19, 10)),
                 ((9, 10), (9, 10000))]


@pytest.mark.parametrize("d", [2, 3])
def test_closed_forms_at_large_lambda_against_symbolic_engine(d):
    """Large lambda, where the quadrature itself loses digits (5e-12 of the block at lambda = 30,
    1e-8 at 1e5, N = 6): the closed forms against the exact symbolic weak-form integrals of the
    sympy engine (exact rational parameters, 30 digits), relative to the Maxwellian block of
    their family (its scale from the quadrature, good to 1e-8 there)."""
    import sympy as sp
    from derive import engine as E

    N, M = 3, 2
    C, D, L, R = CF.dense_table(d, N, M)
    mon = np.empty((D + 1) * (L + 1))
    for (un, ud), (wn, wd) in _EXACT_POINTS:
        u, w = sp.Rational(un, ud), sp.Rational(wn, wd)
        a1v, a2v = 1 - u, u          # u = a2/(a1 + a2)
        uf, lam = float(u), float(w / u)
        assert CF.use_closed_forms(uf, lam)
        cf = np.zeros((4, M + 1, N, N))
        CF.eval_transport_dense(C, D, L, R, N, M, uf, lam, cf, mon)
        quad = np.zeros((4, M + 1, N, N))
        pair_transport_families(float(d), N, M, uf, lam, quad[0], quad[1], quad[2], quad[3])
        b = a1v * a2v / (a1v + a2v)
        pref = sp.Integer(2) * sp.pi ** sp.Rational(d, 2) / sp.gamma(sp.Rational(d, 2)) / sp.sqrt(b)
        factor = {"VL": pref / a1v, "VM": pref / sp.sqrt(a1v * a2v), "TL": pref / a1v**2, "TM": pref / (a1v * a2v)}
        for (k, l, m) in [(2, 2, 0), (1, 2, 2), (2, 1, 2)]:
            ex = _engine_exprs(d, k, l, m)
            for fi, f in enumerate(("VL", "VM", "TL", "TM")):
                ref = float(sp.N((ex[f] / factor[f]).subs({E.a1: a1v, E.a2: a2v, E.w1: w}), 30))
                scale = np.max(np.abs(quad[fi, 0]))
                assert abs(cf[fi, m, k, l] - ref) <= 1e-12 * scale, (u, w, k, l, m, f)


@pytest.mark.parametrize("d", [2, 3])
def test_closed_forms_against_exact_polynomials(d):
    """Every element of orders k, l < 4, m <= 2 at large and small lambda against the exact
    rational polynomials of the generator evaluated exactly (Fractions) at the same point
    (python-flint; the rounding of the coefficients and of the evaluation together), relative
    to the Maxwellian block, on physical pairs (u lambda <= 2), w = u lambda away from 1 at d = 2."""
    pytest.importorskip("flint")
    from fractions import Fraction as Fr

    from derive import sonine_closed_forms as G

    N, M = 4, 2
    exact = G.transport_families(d, N, M)
    C, D, L, R = CF.dense_table(d, N, M)
    mon = np.empty((D + 1) * (L + 1))
    pts = [(w / lam, lam) for lam in (6.0, 40.0, 700.0, 2e4, 1e6) for w in (0.05, 0.8, 1.3, 1.99)]
    pts += [(u, lam) for lam in (1e-3, 0.05, 0.29, 0.31, 0.99) for u in (1e-4, 0.4, 0.9999)]
    for u, lam in pts:
        cf = np.zeros((4, M + 1, N, N))
        CF.eval_transport_dense(C, D, L, R, N, M, u, lam, cf, mon)
        U, Lm = Fr(u), Fr(lam)
        ref = np.zeros_like(cf)
        for fi, f in enumerate(("VL", "VM", "TL", "TM")):
            for m in range(M + 1):
                for k in range(N):
                    for l in range(N):
                        p = dict(exact.get((f, m, k, l), {}))
                        Dg = p.pop("D", 0)
                        v = sum(c * U**r * (1 - U)**(Dg - r) * Lm**t for (r, t), c in p.items())
                        ref[fi, m, k, l] = float(v) / (2 * math.sqrt(math.pi))
            if f == "VM":
                ref[fi] *= math.sqrt(u * (1 - u))
        for fi in range(4):
            scale = np.max(np.abs(ref[fi, 0]))
            assert np.max(np.abs(cf[fi] - ref[fi])) <= 1e-12 * scale, (u, lam, fi)


def test_window_choice():
    """Which form each pair takes: the closed forms for every physical pair (u in (0, 1),
    u lambda = mu_ji (1 + alpha_ij) <= 2) with lambda <= 1e6, and for any u at lambda <= 4;
    the quadrature otherwise; the expansion about 0 below lambda = 0.3, about 3/4 below 1,
    about 3/2 above.  Checked on the functions and on the pair routine of the solver (a table
    whose rows of one centre are NaN shows which was evaluated)."""
    from granmix.theory.sonine.integrals import transport_work
    from granmix.theory.sonine.transport import _pair

    rng = np.random.default_rng(5)
    w = rng.uniform(1e-4, 2.0, 200)
    u = 10 ** rng.uniform(-6, 0, 200) * (1 - 1e-12)
    lam = w / u
    ok = lam <= CF.LAM_TOP
    assert all(CF.use_closed_forms(a, b) == o for a, b, o in zip(u, lam, ok))
    assert CF.use_closed_forms(0.9, 3.99) and CF.use_closed_forms(0.9, 4.0)
    assert not CF.use_closed_forms(0.9, 4.01)           # unphysical: u lambda > 2
    assert not CF.use_closed_forms(1e-7, 2e6)           # beyond the tested range
    for bad in (0.0, -1.0, np.nan, np.inf):
        assert not CF.use_closed_forms(0.5, bad)
    assert [CF.centre_index(x) for x in (1e-3, 0.2999, 0.3, 0.9999, 1.0, 1.5, 1e5)] == [0, 0, 1, 1, 2, 2, 2]
    d, N, M = 3.0, 2, 2
    C, D, L, R = CF.dense_table(3, N, M)
    nt = R.shape[0]
    mon = np.empty(4 * (2 * N + M + 4) ** 2)
    work = transport_work(N, M)
    for u_, lam_, form in ((0.5, 0.1, 0), (0.5, 0.5, 1), (0.5, 1.7, 2), (1e-3, 1500.0, 2), (0.9, 1e-3, 0),
                           (0.9, 4.5, -1), (1e-8, 2e6, -1)):
        used = []
        for ci in range(3):
            Cn = C.copy()
            Cn[ci * nt:(ci + 1) * nt] = 1e250
            fam = np.zeros((4, M + 1, N, N))
            _pair(d, N, M, u_, lam_, (Cn, D, L, R), fam, mon, work, np.empty(0))
            if not np.all(np.abs(fam) < 1e200):
                used.append(ci)
        assert used == ([] if form < 0 else [form]), (u_, lam_)


def test_benchmark_domain_avoids_the_quadrature():
    """On the domain of benchmarks/bench_evaluate.py (mu in [1e-3, 1e3], omega in [0.1, 10],
    x1 in [1e-4, 1 - 1e-4], alpha_ij in [0.05, 1]) every cross pair of the Sonine solver takes
    the closed forms (before: 35 % took the quadrature, 31 % with lambda < 0.5)."""
    import granmix
    from granmix.theory.parameters import mass_fractions

    rng = np.random.default_rng(0)
    n = 400
    mu = 10 ** rng.uniform(-3, 3, n)
    om = 10 ** rng.uniform(-1, 1, n)
    x1 = rng.uniform(1e-4, 1 - 1e-4, n)
    a = rng.uniform(0.05, 1, (3, n))
    r = granmix.evaluate(mu, om, x1, a[0], a[1], a[2])     # HCS temperatures (cumulant HCS)
    g1, g2 = r.gamma1.values, r.gamma2.values
    mu12, mu21 = mass_fractions(mu)
    th1, th2 = 1 / (mu21 * g1), 1 / (mu12 * g2)
    pairs = [(th2 / (th1 + th2), mu21), (th1 / (th1 + th2), mu12)]
    lam_all = []
    for u, mji in pairs:
        lam = mji * (1 + a[2]) / u
        lam_all.append(lam)
        assert all(CF.use_closed_forms(x, y) for x, y in zip(u, lam))
    lam_all = np.concatenate(lam_all)
    assert np.mean(lam_all < CF.LAM_MIN) > 0.2          # the region the old window sent to the quadrature


# ------------------------------------------------------------- physics of the matrices
def _matrices(d, N, M, x1, theta, alpha, aref, use_cf=True):
    x = np.array([x1, 1 - x1])
    mu_ji = np.array([0.3, 0.7])
    cf = CF.dense_table(d, N, M) if use_cf else CF.empty_table()
    return collision_matrices(float(d), N, M, x, np.asarray(theta, float), np.array([1.3, 0.8]),
                              np.array([alpha[0], alpha[1]]), alpha[2], mu_ji, aref, cf, make_workspace(N, M))


@pytest.mark.parametrize("d", [2, 3])
@pytest.mark.parametrize("use_cf", [True, False])
def test_momentum_conservation(d, use_cf):
    """x1 g1 row(1, k=0) + x2 g2 row(2, k=0) = 0: collisions conserve momentum, inelastic or
    not, with non-Maxwellian reference states (the weights are 2 n_i T_i = m_i n_i / a_i)."""
    N, M = 4, 3
    x1 = 0.3
    mu_ji = np.array([0.3, 0.7])
    gam = np.array([1.2, 0.914285714])  # x1 g1 + x2 g2 = 1
    theta = np.array([1.0 / (mu_ji[0] * gam[0]), 1.0 / (mu_ji[1] * gam[1])])
    aref = np.array([[1, 0, 0.07, -0.02], [1, 0, -0.03, 0.01]])
    LV, LT = _matrices(d, N, M, x1, theta, (0.6, 0.8, 0.7), aref, use_cf)
    w = np.array([x1 * gam[0], (1 - x1) * gam[1]])
    comb = w[0] * LV[0, :] + w[1] * LV[N, :]
    assert np.max(np.abs(comb)) <= 1e-13 * np.max(np.abs(LV))


@pytest.mark.parametrize("d", [2, 3])
def test_elastic_operator_is_symmetric(d):
    """Elastic collisions at equal temperatures: the linearized operator is self-adjoint, so
    n_i/a_i N_k L[ik, jl] is symmetric (detailed balance); tests the pairing of L- and M-type
    integrals and all normalizations."""
    N, M = 5, 0
    mu12 = 0.8
    mu21 = 0.2
    theta = np.array([1.0 / mu21, 1.0 / mu12])  # gamma_i = 1
    x1 = 0.35
    x = np.array([x1, 1 - x1])
    cf = CF.dense_table(d, N, M)
    LV, LT = collision_matrices(float(d), N, M, x, theta, np.array([1.3, 0.8]), np.array([1.0, 1.0]),
                                1.0, np.array([mu21, mu12]), np.ones((2, 1)), cf, make_workspace(N, M))
    for L, r in ((LV, 1), (LT, 2)):
        wgt = np.array([x[i] / theta[i] ** r * basis.sonine_norm(k, r, d) for i in range(2) for k in range(N)])
        S = wgt[:, None] * L
        np.testing.assert_allclose(S, S.T, atol=1e-13 * np.max(np.abs(S)))
