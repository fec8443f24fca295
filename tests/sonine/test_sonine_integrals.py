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
    import sympy as sp
    from derive import engine as E

    lag = sp.assoc_laguerre
    al = sp.Rational(d, 2)
    y1 = E.a1 * E.V1.sq()
    y1p = E.a1 * E.V1P.sq()
    y2 = E.a2 * E.V2.sq()
    subs = {E.a1: a1v, E.a2: a2v, E.w1: w1v}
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
    return {f: float(E.average(sp.expand(v), d).subs(subs)) for f, v in ints.items()}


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
@pytest.mark.parametrize("d", [2, 3])
@pytest.mark.parametrize("N, M", [(1, 0), (4, 2), (6, 3)])
def test_compact_table_equals_family_polynomials(d, N, M):
    """The compact table (Bernstein degree raised, lambda-major, zero elements dropped, rows
    cut after their last lambda power) evaluates every element as the generated polynomial
    does (``eval_family``, sums over its own degrees), to rounding relative to the Maxwellian
    block; the dropped elements are
    exactly those of the stored tables that are identically zero (the m = 1 rows among them)."""
    if N > CF.N_CF or M > CF.M_CF:
        pytest.skip("beyond the generated closed forms")
    C, D, L, R = CF.dense_table(d, N, M)
    nblk = (M + 1) * N * N
    kept = set(int(r) for r in R[:, 0])
    for fi, f in enumerate(("VL", "VM", "TL", "TM")):
        idx, co = CF.TABLES[(d, f)]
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
    for _ in range(10):
        u = rng.uniform(0.02, 0.98)
        lam = rng.uniform(CF.LAM_MIN, CF.LAM_MAX)
        fam = np.full((4, M + 1, N, N), np.nan)
        CF.eval_transport_dense(C, D, L, R, N, M, u, lam, fam, mon)
        for fi, f in enumerate(("VL", "VM", "TL", "TM")):
            ref = np.zeros((M + 1, N, N))
            CF.eval_family(*CF.TABLES[(d, f)], M + 1, N, N, u, lam, ref)
            if f == "VM":
                ref *= np.sqrt(u * (1 - u))
            # two roundings of one polynomial, relative to the Maxwellian block: eval_family itself is
            # 1.5e-12 from the quadrature at N = 6 (the compact table 6e-13, commit of this test)
            np.testing.assert_allclose(fam[fi], ref, rtol=0, atol=3e-12 * np.max(np.abs(ref[0])))


@pytest.mark.parametrize("d", [2, 3])
def test_closed_forms_equal_quadrature(d):
    """Two exact evaluations (exact rational closed forms / Gauss rules) agree to rounding,
    relative to the scale of the Maxwellian block, where the closed forms are used."""
    rng = np.random.default_rng(7)
    N, M = CF.N_CF, CF.M_CF
    C, D, L, R = CF.dense_table(d, N, M)
    mon = np.empty((D + 1) * (L + 1))
    for _ in range(25):
        u = rng.uniform(0.02, 0.98)
        lam = rng.uniform(CF.LAM_MIN, CF.LAM_MAX)
        quad = np.zeros((4, M + 1, N, N))
        pair_transport_families(float(d), N, M, u, lam, quad[0], quad[1], quad[2], quad[3])
        cf = np.zeros((4, M + 1, N, N))
        CF.eval_transport_dense(C, D, L, R, N, M, u, lam, cf, mon)
        for f in range(4):
            scale = np.max(np.abs(quad[f, 0]))
            assert np.max(np.abs(cf[f] - quad[f])) <= 1e-12 * scale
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
