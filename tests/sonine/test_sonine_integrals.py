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
    bit with the stored table, about every centre (SS included:
    test_regeneration_check_covers_every_ss_centre; the whole table: ``--check``, about a minute)."""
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


#: the closed forms against the exact polynomials, relative to the Maxwellian block of the family
#: (N = 6, M = 4, 0.02 <= u <= 0.98, 0.05 <= lambda <= 4): measured <= 7.7e-14 at the sample of
#: test_closed_forms_equal_quadrature, <= 9.2e-14 at _TRANSPORT_EXACT_POINTS, <= 5.6e-14 on a
#: 9 x 14 grid (the largest near lambda = 4, TL at m = M_CF), with numba code for the host (AMD
#: EPYC, znver3) or generic, nehalem, sandybridge CPUs and four OpenBLAS kernels
_CF_EXACT_TOL = 3e-13
#: the quadrature against the exact polynomials, same scale: measured <= 1.9e-12 at the sample,
#: <= 7.9e-12 at _TRANSPORT_EXACT_POINTS, <= 8.7e-12 on the grid (u = 0.98, lambda = 0.05, TM at
#: m = M_CF; it grows as u -> 1 and lambda -> 0).  Its rounding: the machine changes it by up to
#: 1e-12 (0.7e-12 ... 1.9e-12 at the sample, 4.4e-12 ... 8.7e-12 at the corner)
_QUAD_TOL = 2e-11
#: the same at the sample of test_closed_forms_equal_quadrature alone (measured 0.7e-12 ... 1.9e-12
#: over the 15 CPU targets and OpenBLAS kernels above)
_QUAD_SAMPLE_TOL = 5e-12
#: points (q, p) = (a/c, b/c) on the unit circle (u = q^2, 1 - u = p^2 rational) and lambda, near
#: the sample points where the quadrature differs most from the closed forms (u = 0.98 and 0.9 at
#: lambda = 0.05, u = 0.384 at lambda = 3.75) and on the old window about 3/2 (lambda = 0.5)
_TRANSPORT_EXACT_POINTS = [((195, 28, 197), 0.05), ((900, 301, 949), 0.05),
                           ((368, 465, 593), 3.751503319578557), ((696, 697, 985), 0.5)]


class _PointContext:
    """Stands in for the polynomial context of ``transport_families`` (variables g, h, q, p, lam)
    with q, p, lam fixed rationals: its polynomials are in the velocity components g, h alone."""

    def __init__(self, q, p, lam):
        import flint

        self.ctx = flint.fmpq_mpoly_ctx.get(("g", "h"), "lex")
        self.values = [flint.fmpq(x.numerator, x.denominator) for x in (q, p, lam)]

    def gens(self):
        return tuple(self.ctx.gens()) + tuple(self.values)

    def from_dict(self, dct):
        return self.ctx.from_dict({e[:2]: c for e, c in dct.items()})


@functools.lru_cache(maxsize=None)
def _omega_moment(a, b):
    """E_parallel[g_+ g^a h^b] 2 sqrt(pi) as the generator's ``_omega`` has it (b even)."""
    import flint

    from derive import sonine_closed_forms as G

    return flint.fmpq(math.factorial(a // 2) * G._dfact(b), 2 ** (b // 2))


def _omega_point(poly):
    """The generator's ``_omega`` of a polynomial in g, h alone: a number, as {(0, 0, 0): value}."""
    from fractions import Fraction as Fr

    import flint

    s = flint.fmpq(0)
    for (a, b), c in zip(poly.monoms(), poly.coeffs()):
        if b % 2 == 0:
            assert a % 2 == 0
            s += c * _omega_moment(int(a), int(b))
    return {(0, 0, 0): Fr(int(s.p), int(s.q))} if s else {}


@functools.lru_cache(maxsize=None)
def _transport_exact_point(d, abc, lam, N=None, M=None):
    """The exact families (orders k, l < N, m <= M: default N_CF, M_CF) at q = a/c, p = b/c and
    the double ``lam``, as {(family, m, k, l): Fraction} (VM: the value itself, the factor pq
    included): the derivation of ``transport_families`` (tools/derive, exact arithmetic) run
    with (q, p, lam) fixed, so that it integrates polynomials in g, h only (under 1 s a point;
    the polynomials in (u, lam) of N = 6, M = 4 take 25 s a dimension)."""
    from fractions import Fraction as Fr
    from unittest import mock

    from derive import sonine_closed_forms as G

    a, b, c = abc
    assert a * a + b * b == c * c
    q, p = Fr(a, c), Fr(b, c)
    N = CF.N_CF if N is None else N
    M = CF.M_CF if M is None else M
    with mock.patch.multiple(G, _ctx=lambda: _PointContext(q, p, Fr(lam)), _omega=_omega_point,
                             _to_ul=lambda dct, odd=False: {(0, 0): dct.get((0, 0, 0), 0), "D": 0}):
        out = G.transport_families(d, N, M)
    return {key: v[(0, 0)] for key, v in out.items()}


def _transport_exact_array(d, abc, lam):
    """``_transport_exact_point`` as an array [4, M_CF + 1, N_CF, N_CF] of floats, normalised as
    the closed forms and the quadrature, at u = float(q^2): the exact value at q^2 and the first
    order in u - q^2 (|u - q^2| <= 1.1e-16 u; the derivative from the quadrature), <= 1.4e-14 of
    the block at these points."""
    from fractions import Fraction as Fr

    N, M = CF.N_CF, CF.M_CF
    a, b, c = abc
    U = Fr(a * a, c * c)
    u = float(U)
    E = np.zeros((4, M + 1, N, N))
    for (f, m, k, l), v in _transport_exact_point(d, abc, lam).items():
        E[("VL", "VM", "TL", "TM").index(f), m, k, l] = float(v) / (2 * math.sqrt(math.pi))
    h = 1e-6
    dq = []
    for x in (u + h, u - h):
        Q = np.zeros((4, M + 1, N, N))
        pair_transport_families(float(d), N, M, x, lam, Q[0], Q[1], Q[2], Q[3])
        dq.append(Q)
    return u, E + float(Fr(u) - U) * (dq[0] - dq[1]) / (2 * h)


def _check_point_derivation(d, N=3, M=2):
    """``_transport_exact_point`` (the generator run with q, p, lambda fixed) gives the
    generator's polynomials in (u, lambda) evaluated at the point, exactly (orders N, M)."""
    from fractions import Fraction as Fr

    from derive import sonine_closed_forms as G

    polys = G.transport_families(d, N, M)
    abc, lam = _TRANSPORT_EXACT_POINTS[0]
    U, L = Fr(abc[0] ** 2, abc[2] ** 2), Fr(lam)
    pts = _transport_exact_point(d, abc, lam, N, M)
    assert set(pts) == set(polys)
    for key, P in polys.items():
        P = dict(P)
        D = P.pop("D", 0)
        v = sum(c * U**r * (1 - U)**(D - r) * L**t for (r, t), c in P.items())
        if key[0] == "VM":
            v *= Fr(abc[0] * abc[1], abc[2] ** 2)     # pq
        assert pts[key] == v, (d, key)


@pytest.mark.parametrize("d", [2, 3])
def test_closed_forms_equal_quadrature(d):
    """The closed forms (the exact rational polynomials, rounded once) and the quadrature (Gauss
    rules: exact for these polynomial integrands, but summed in floating point) agree where the
    closed forms are used and the quadrature is accurate (0.05 <= lambda <= 4, 0.02 <= u <= 0.98:
    on each of the three expansions and at their joins), relative to the scale of the Maxwellian
    block, to the quadrature's rounding: within ``_QUAD_SAMPLE_TOL`` = 5e-12 at the sample
    (``_QUAD_TOL`` = 2e-11 at the exact points, which include the corner u = 0.98,
    lambda = 0.05).  Which side is off is
    decided by the exact values (the generator's derivation at ``_TRANSPORT_EXACT_POINTS``, near
    the sample points where the two differ most): the closed forms are within 9.2e-14 of them
    (tested to ``_CF_EXACT_TOL`` = 3e-13), the quadrature loses up to 1.9e-12 at the sample and
    8.7e-12 at u = 0.98, lambda = 0.05 (more as u -> 1 and lambda -> 0; how much depends on the
    order of its sums, i.e. on the machine: numba compiles for the host CPU and OpenBLAS picks
    its kernel at run time, which moves it by up to 1e-12, so that a tolerance of 1e-12 passes
    on some machines and fails on others).  About 3/2 alone (the old storage) the closed forms fail
    both: by up to 4e-10 of the quadrature at lambda = 0.05 (4.8e-10 ... 1.9e-9 of the exact
    values there; 0.4e-12 ... 4.4e-12 at lambda = 0.5, the old window, depending on the
    machine).  Below lambda = 0.05 and above 4 the quadrature loses digits itself (1.7e-9 of the
    block at lambda = 6e-3, 1e-8 at 1e5): there the closed forms are tested against exact
    references (below)."""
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
            assert np.max(np.abs(cf[f] - quad[f])) <= _QUAD_SAMPLE_TOL * scale, (u, lam, f)
    idx, co = CF.TABLES[(d, "SS")]
    K = CF.K_S
    for _ in range(10):     # SS about 3/2 (its old window; every centre: test_ss_closed_forms_equal_quadrature)
        u = rng.uniform(0.02, 0.98)
        lam = rng.uniform(0.5, CF.LAM_MAX)
        a = np.zeros((K + 1, K + 1, K + 1))
        b = np.zeros_like(a)
        pair_scalar_family(float(d), K, K, K, u, lam, a)
        CF.eval_scalar_family(idx, co, K, K, K, u, lam, b)
        assert np.max(np.abs(a - b)) <= 1e-11 * np.max(np.abs(a))
    # the exact values: the closed forms to 3e-13 of the block, the quadrature to its rounding
    pytest.importorskip("flint")
    _check_point_derivation(d)
    for abc, lam in _TRANSPORT_EXACT_POINTS:
        u, E = _transport_exact_array(d, abc, lam)
        quad = np.zeros((4, M + 1, N, N))
        pair_transport_families(float(d), N, M, u, lam, quad[0], quad[1], quad[2], quad[3])
        cf = np.zeros((4, M + 1, N, N))
        CF.eval_transport_dense(C, D, L, R, N, M, u, lam, cf, mon)
        old = np.zeros((4, M + 1, N, N))     # the expansion about 3/2 alone
        for fi, f in enumerate(("VL", "VM", "TL", "TM")):
            CF.eval_family_at(CF.TABLES[(d, f)][0], CF.TRANSPORT_COEFS[(d, f)][2], M + 1, N, N, u, lam,
                              CF.TRANSPORT_CENTRES[2], old[fi])
        old[1] *= np.sqrt(u * (1 - u))
        err_old = 0.0
        for f in range(4):
            scale = np.max(np.abs(E[f, 0]))
            assert np.max(np.abs(cf[f] - E[f])) <= _CF_EXACT_TOL * scale, (u, lam, f)
            assert np.max(np.abs(quad[f] - E[f])) <= _QUAD_TOL * scale, (u, lam, f)
            err_old = max(err_old, np.max(np.abs(old[f] - E[f])) / scale)
        if lam < CF.LAM_SPLIT_LO:       # the old storage fails by far (4.8e-10 ... 1.9e-9 here)
            assert err_old > 100 * _CF_EXACT_TOL, (u, lam)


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
    assert np.mean(lam_all < 0.5) > 0.2          # the region the old windows (transport, SS) sent to the quadrature


# ------------------------------------------------------ the HCS family SS about three centres
@functools.lru_cache(maxsize=None)
def _ss_exact(d):
    """The exact rational polynomials SS[k, m, n] (k, m, n <= K_S) of the generator as
    python-flint polynomials in (u, lam), with their partial derivatives."""
    import flint

    from derive import sonine_closed_forms as G

    ex = G.scalar_family(d, CF.K_S)
    ctx = flint.fmpq_mpoly_ctx.get(("u", "l"), "lex")
    u, l = ctx.gens()
    out = {}
    for key in np.ndindex((CF.K_S + 1,) * 3):
        p = dict(ex.get(("SS",) + key, {}))
        D = p.pop("D", 0)
        P = ctx.from_dict({(0, 0): 0})
        for (r, t), c in p.items():
            P += flint.fmpq(c.numerator, c.denominator) * u**r * (1 - u)**(D - r) * l**t
        out[key] = (P, P.derivative(0), P.derivative(1))
    return out


def _ss_exact_at(d, u, lam, which=0):
    """The exact SS (``which`` = 0), dSS/du (1) or dSS/dlam (2) at the double-precision point
    (u, lam), evaluated exactly (rationals) and rounded once."""
    import flint
    from fractions import Fraction as Fr

    U, L = (flint.fmpq(*Fr(x).as_integer_ratio()) for x in (u, lam))
    E = np.zeros((CF.K_S + 1,) * 3)
    for key, polys in _ss_exact(d).items():
        v = polys[which](U, L)
        E[key] = float(Fr(int(v.p), int(v.q))) / (2 * math.sqrt(math.pi))
    return E


def _ss_exact_complex(d, u, lam):
    """The exact polynomial at a complex point, in 300-bit ball arithmetic (python-flint acb)."""
    import flint
    from fractions import Fraction as Fr

    def q(x):
        return flint.arb(flint.fmpq(*Fr(x).as_integer_ratio()))

    old = flint.ctx.prec
    flint.ctx.prec = 300
    try:
        U, L = flint.acb(q(u.real), q(u.imag)), flint.acb(q(lam.real), q(lam.imag))
        scale = 1 / (2 * flint.arb.pi().sqrt())
        E = np.zeros((CF.K_S + 1,) * 3, dtype=complex)
        for key, (P, _, _) in _ss_exact(d).items():
            s = flint.acb(0)
            for (a, b), c in zip(P.monoms(), P.coeffs()):
                s += flint.acb(flint.arb(c)) * U**a * L**b
            s *= scale
            E[key] = complex(float(s.real.mid()), float(s.imag.mid()))
    finally:
        flint.ctx.prec = old
    return E


def _block_error(F, E):
    """max over the test orders k >= 1 of max|F[k] - E[k]| / max|E[k]| (SS[0] = 0: L_0 = 1)."""
    return max(np.max(np.abs(F[k] - E[k])) / np.max(np.abs(E[k])) for k in range(1, E.shape[0]))


def _ss_points():
    """Physical pairs (u lambda <= 2) on each expansion of SS and at its joins: lambda from
    1e-6 to 1e6, u near 0 and 1.  Not the corner u -> 1, lambda -> 2 (closed_forms.LAM_TOP)."""
    pts = []
    for lam in (1e-6, 1e-4, 1e-3, 0.01, 0.1, np.nextafter(CF.LAM_SPLIT_LO, 0), CF.LAM_SPLIT_LO, 0.5,
                np.nextafter(CF.LAM_SPLIT_HI, 0), CF.LAM_SPLIT_HI, 1.5, 1.9):
        pts += [(u, lam) for u in (1e-4, 0.3, 0.7, 0.9999)]
    for lam in (2.5, CF.LAM_MAX, 10.0, 300.0, 2e4, CF.LAM_TOP):
        pts += [(w / lam, lam) for w in (0.05, 0.9, 1.3, 1.99) if w / lam < 1]
    return pts


@pytest.mark.parametrize("d", [2, 3])
def test_ss_closed_forms_against_exact_polynomials(d):
    """The HCS family as the solver evaluates it (``hcs._families``: closed forms about the
    centre of lambda for every physical pair up to lambda = 1e6) against the exact rational
    polynomials of the generator evaluated exactly at the same point, relative to the block
    SS[k] of each test order k: measured <= 9e-16 from lambda = 1e-6 to 1e6 (about 3/2 alone
    1e-10 at lambda = 1e-4; the quadrature up to 2e-8 at lambda = 1e-4 ... 1e-3, 2e-12 at
    lambda = 1 ... 10, docs/theory.md section 13)."""
    pytest.importorskip("flint")
    from granmix.theory.sonine.hcs import _families

    K = CF.K_S - 1
    for u, lam in _ss_points():
        assert CF.use_closed_forms(u, lam)
        E = _ss_exact_at(d, u, lam)
        F = np.full_like(E, np.nan)
        _families(float(d), K, u, lam, F)
        assert _block_error(F, E) <= 4e-15, (u, lam)


@pytest.mark.parametrize("d", [2, 3])
def test_ss_closed_forms_complex_against_exact_polynomials(d):
    """Complex arguments (the complex-step Jacobian of the HCS): the closed forms about the
    centre of Re lambda give the imaginary parts of the relative steps in u and in lambda as the
    exact logarithmic derivatives u dSS/du, lambda dSS/dlambda (relative to the largest of the
    blocks SS[k], u dSS[k]/du, lambda dSS[k]/dlambda: a derivative block alone can vanish, e.g.
    d/dlambda at u -> 1, lambda = 1; measured <= 1.1e-14), the real part as the real evaluation,
    and at a complex point with a finite imaginary part the exact complex value."""
    pytest.importorskip("flint")
    from granmix.theory.sonine.hcs import _families

    K = CF.K_S - 1
    h = 1e-30
    shape = (CF.K_S + 1,) * 3
    for u, lam in _ss_points()[::2]:
        F = np.zeros(shape)
        _families(float(d), K, u, lam, F)
        ders = (u * _ss_exact_at(d, u, lam, 1), lam * _ss_exact_at(d, u, lam, 2))
        scale = [max(np.max(np.abs(A[k])) for A in (F,) + ders) for k in range(K + 2)]
        for dE, (su, sl) in zip(ders, ((h * u, 0.0), (0.0, h * lam))):
            Fc = np.full(shape, np.nan, dtype=complex)
            _families(float(d), K, complex(u, su), complex(lam, sl), Fc)
            err = max(np.max(np.abs(Fc.imag[k] / h - dE[k])) / scale[k] for k in range(1, K + 2))
            assert err <= 3e-14, (u, lam, su, sl)
            assert _block_error(Fc.real, F) <= 1e-15, (u, lam)
        uc, lc = complex(u, 1e-3 * u), complex(lam, -2e-3 * lam)
        Fc = np.full(shape, np.nan, dtype=complex)
        _families(float(d), K, uc, lc, Fc)
        assert _block_error(Fc, _ss_exact_complex(d, uc, lc)) <= 4e-15, (u, lam)


@pytest.mark.parametrize("d", [2, 3])
def test_ss_closed_forms_equal_quadrature(d):
    """The stored SS about the centre of lambda and the quadrature, two evaluations of the same
    exact integrals, agree to rounding relative to each block where the quadrature is accurate
    (0.05 <= lambda <= 1e6 on physical pairs, 0.02 <= u <= 0.98 or u lambda >= 0.05: the
    quadrature loses 8e-13 of the block at lambda = 0.05, less above), real and complex (complex
    step: derivatives); the solver's pair routine gives the same closed form."""
    from granmix.theory.sonine.hcs import _families

    rng = np.random.default_rng(3)
    K = CF.K_S
    idx = CF.TABLES[(d, "SS")][0]
    lams = np.concatenate([_lam_samples(rng, 6, lam_min=0.05), 10 ** rng.uniform(np.log10(4), 6, 8)])
    h = 1e-30
    for lam in lams:
        u = rng.uniform(0.02, 0.98) if lam <= 2 else rng.uniform(0.05, 2.0) / lam
        for z, dz in ((0.0, 0.0), (h * u, -h * lam)):     # dz: the step at fixed u lambda
            uc, lc = (complex(u, z), complex(lam, dz)) if z else (u, lam)
            dt = complex if z else float
            q = np.zeros((K + 1,) * 3, dtype=dt)
            c = np.zeros_like(q)
            pair_scalar_family(float(d), K, K, K, uc, lc, q)
            CF.eval_scalar_family_centred(idx, CF.SS_COEFS[d], K, K, K, uc, lc, c)
            if z:
                q, c = q.imag / h, c.imag / h
            assert _block_error(c, q) <= 2e-12, (u, lam, z)
            f = np.zeros((K,) * 3, dtype=dt)
            _families(float(d), K - 2, uc, lc, f)
            f = f.imag / h if z else f
            # the solver's pair routine: the same closed form (to rounding: its smaller table is summed
            # with other vector lengths; 5e-13 of an element, 1e-16 absolute, seen with numba 0.60), not
            # the quadrature (which differs by up to 2e-12 of the block)
            assert _block_error(f, c[:K, :K, :K]) <= 1e-14, (u, lam, z)


def test_ss_centres_are_one_polynomial():
    """The three stored expansions of SS (about 0, 3/4, 3/2) are the same polynomial: where all
    three are well conditioned they agree to rounding of each block; at small lambda the
    expansion about 3/2 alone loses digits (why the other centres are stored)."""
    K = CF.K_S
    for d in (2, 3):
        idx = CF.TABLES[(d, "SS")][0]
        for u, lam, tol in ((0.3, 0.4, 1e-14), (0.7, 0.6, 1e-14), (0.5, 1e-4, None)):
            vals = []
            for ci, c in enumerate(CF.TRANSPORT_CENTRES):
                v = np.zeros((K + 1,) * 3)
                CF.eval_family_at(idx, CF.SS_COEFS[d][ci], K + 1, K + 1, K + 1, u, lam, c, v)
                vals.append(v)
            if tol is None:
                assert 1e-12 < _block_error(vals[2], vals[0]) < 1e-9
            else:
                assert _block_error(vals[0], vals[1]) <= tol and _block_error(vals[2], vals[1]) <= tol


def test_ss_window_choice():
    """Which form the HCS pair routine takes: the closed forms about the centre of lambda for
    every physical pair up to lambda = 1e6 (as the transport families), the quadrature for
    unphysical pairs (u lambda > 2 at lambda > 4), beyond 1e6, and beyond the stored orders."""
    from granmix.theory.sonine.hcs import _families

    K = 2
    d = 3
    idx = CF.TABLES[(d, "SS")][0]
    for u, lam, form in ((0.5, 1e-3, 0), (0.9, 0.2999, 0), (0.5, 0.3, 1), (0.5, 0.9, 1), (0.5, 1.0, 2),
                         (0.5, 1.7, 2), (1e-3, 1500.0, 2), (2e-6, 9e5, 2), (0.9, 4.5, -1), (1e-8, 2e6, -1)):
        f = np.zeros((K + 2,) * 3)
        _families(float(d), K, u, lam, f)
        q = np.zeros_like(f)
        pair_scalar_family(float(d), K + 1, K + 1, K + 1, u, lam, q)
        c = [np.zeros_like(f) for _ in CF.TRANSPORT_CENTRES]
        for ci, lc in enumerate(CF.TRANSPORT_CENTRES):
            CF.eval_family_at(idx, CF.SS_COEFS[d][ci], K + 2, K + 2, K + 2, u, lam, lc, c[ci])
        used = [i for i, v in enumerate(c + [q]) if np.array_equal(f, v)]
        assert used == [form if form >= 0 else 3], (u, lam, used)
    # K + 1 > K_S: the quadrature (no closed forms of that order)
    Kq = CF.K_S
    f = np.zeros((Kq + 2,) * 3)
    q = np.zeros_like(f)
    _families(float(d), Kq, 0.5, 0.1, f)
    pair_scalar_family(float(d), Kq + 1, Kq + 1, Kq + 1, 0.5, 0.1, q)
    np.testing.assert_array_equal(f, q)


def test_regeneration_check_covers_every_ss_centre(tmp_path, monkeypatch):
    """The exact regeneration check (``check_subset``, run by
    test_generated_closed_forms_are_current) compares SS about every centre: one changed
    coefficient of SS about 0 or 3/4, or a missing centre, is reported."""
    pytest.importorskip("flint")
    from derive import sonine_closed_forms as G

    with np.load(G.TARGET) as z:
        data = {k: z[k] for k in z.files}
    assert G.check_subset(2, 0, 2) == []
    for i in (0, 1):
        key = f"d3_SS_coef_c{i}"
        o = int(data["d3_SS_index"][1, 0, 0, 0])
        bad = dict(data)
        bad[key] = data[key].copy()
        bad[key][o] = np.nextafter(bad[key][o], np.inf)
        path = tmp_path / f"bad{i}.npz"
        np.savez(path, **bad)
        monkeypatch.setattr(G, "TARGET", path)
        assert "d=3 SS(1, 0, 0) " + f"coef_c{i}" in G.check_subset(2, 0, 2)
        missing = {k: v for k, v in data.items() if k != key}
        np.savez(path, **missing)
        assert f"d=3 SS: coef_c{i} missing" in G.check_subset(2, 0, 2)


def test_benchmark_domain_hcs_pairs_take_the_closed_forms():
    """On the domain of benchmarks/bench_evaluate.py every cross pair of the HCS of order 2 (at its
    temperatures) takes the SS closed forms (before: 35 % took the quadrature, outside
    0.5 <= lambda <= 4), about each of the three centres."""
    import granmix
    from granmix.theory.parameters import mass_fractions
    from granmix.theory.sonine.hcs import _families

    rng = np.random.default_rng(1)
    n = 300
    mu = 10 ** rng.uniform(-3, 3, n)
    om = 10 ** rng.uniform(-1, 1, n)
    x1 = rng.uniform(1e-4, 1 - 1e-4, n)
    a = rng.uniform(0.05, 1, (3, n))
    r = granmix.evaluate(mu, om, x1, a[0], a[1], a[2], hcs_order=2)
    ok = np.isfinite(r.gamma1.values)
    g1, g2 = r.gamma1.values[ok], r.gamma2.values[ok]
    mu12, mu21 = mass_fractions(mu[ok])
    th1, th2 = 1 / (mu21 * g1), 1 / (mu12 * g2)
    lam_all = []
    for u, mji in ((th2 / (th1 + th2), mu21), (th1 / (th1 + th2), mu12)):
        lam = mji * (1 + a[2][ok]) / u
        lam_all.append(lam)
        assert all(CF.use_closed_forms(x, y) for x, y in zip(u, lam))
        for x, y in zip(u[:20], lam[:20]):      # the pair routine: not the quadrature
            f, q = np.zeros((4, 4, 4)), np.zeros((4, 4, 4))
            _families(3.0, 2, x, y, f)
            pair_scalar_family(3.0, 3, 3, 3, x, y, q)
            assert not np.array_equal(f, q)
    lam_all = np.concatenate(lam_all)
    assert np.mean((lam_all < 0.5) | (lam_all > 4)) > 0.2
    assert {CF.centre_index(x) for x in lam_all} == {0, 1, 2}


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
