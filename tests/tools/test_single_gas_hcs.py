"""One-component HCS Sonine coefficients a2, a3 (tools/derive/single_gas_hcs.py and the reference
table tests/reference/single_gas_sonine.csv): the collision moments against an independent numpy
quadrature of the raw collision integrals, the linear a3 = 0 closure against van Noije & Ernst's
closed form and granmix's one-component cumulant, the exact cooling-rate polynomial, the limits,
and the stored table against its generator."""
from __future__ import annotations

import csv
import os
import sys
from pathlib import Path

import mpmath as mp
import numpy as np
import pytest
import sympy as sp

TOOLS = Path(__file__).resolve().parents[2] / "tools"
if str(TOOLS) not in sys.path:
    sys.path.insert(0, str(TOOLS))
os.environ["DERIVE_NO_DISK_CACHE"] = "1"   # always really derive

import granmix  # noqa: E402
from derive import check_numeric as cn  # noqa: E402
from derive import single_gas_hcs as S  # noqa: E402

TABLE_PATH = Path(__file__).resolve().parents[1] / "reference" / "single_gas_sonine.csv"


def _table():
    with open(TABLE_PATH) as fh:
        rows = list(csv.DictReader(ln for ln in fh if not ln.startswith("#")))
    return rows


def _laguerre_np(k, nu, x):
    from scipy.special import eval_genlaguerre
    return eval_genlaguerre(k, nu, x)


@pytest.mark.parametrize("dim", [2, 3])
def test_collision_moments_against_quadrature(dim):
    """<(|v1'|^{2k} − |v1|^{2k}) W(v1) W(v2)> for a2 = 0.13, a3 = −0.07, alpha = 0.6 (exponent 1)."""
    a2, a3, al = 0.13, -0.07, 0.6
    nu = dim / 2 - 1

    def W(v):
        x = np.einsum("ij,ij->i", v, v)
        return 1 + a2 * _laguerre_np(2, nu, x) + a3 * _laguerre_np(3, nu, x)

    def make(k):
        def f(v1, v2, s, v1p, v2p):
            return W(v1) * W(v2) * (np.einsum("ij,ij->i", v1p, v1p) ** k - np.einsum("ij,ij->i", v1, v1) ** k)
        return f
    w = (1 + al) / 2
    quad = cn.quad_average([make(k) for k in (1, 2, 3)], dim, 1.0, 1.0, w, w,
                           n_gh=12, n_r=14, n_chi=16 if dim == 3 else 30, n_phi=20)
    import math
    Kd = math.pi ** ((dim - 1) / 2) / math.gamma(dim / 2)
    for k, q in zip((1, 2, 3), quad):
        sym = float(S.collision_moment(k, dim).subs({S.A2: a2, S.A3: a3, S.ALPHA: al})) * Kd * math.sqrt(2)
        assert sym == pytest.approx(q, rel=1e-10), k


@pytest.mark.parametrize("dim", [2, 3])
def test_linear_a2_is_van_noije_ernst_and_granmix(dim):
    for al in (0.1, 0.35, 0.5, 0.7071, 0.9, 0.99):
        a2, a3 = S.solve(al, dim, "linear_a2")
        assert a3 == 0
        assert float(a2) == pytest.approx(float(S.van_noije_ernst(al, dim)), rel=1e-20, abs=1e-25)
        r = granmix.evaluate(1.0, 1.0, 0.5, alpha=al, dimension=dim)
        assert float(r["c1"]) / 2 == pytest.approx(float(a2), rel=1e-12)


@pytest.mark.parametrize("dim", [2, 3])
def test_cooling_rate_polynomial(dim):
    _, _, z = S.moment_equations(dim)
    q, r = sp.div(sp.Poly(z, S.ALPHA, S.A2, S.A3), sp.Poly(1 - S.ALPHA**2, S.ALPHA, S.A2, S.A3))
    assert r.is_zero
    ratio = sp.expand(q.as_expr() / q.as_expr().subs({S.A2: 0, S.A3: 0}))
    A2, A3 = S.A2, S.A3
    expect = 1 + sp.Rational(3, 16) * A2 + A3 / 64 + sp.Rational(9, 1024) * A2**2 \
        + sp.Rational(15, 2048) * A2 * A3 + sp.Rational(35, 16384) * A3**2
    assert sp.simplify(ratio - expect) == 0
    # Maxwellian cooling rate: zeta = ((d+2)/(4d))(1 − α²) nu_BDKS ... in these units:
    # zeta/(K_d n σ^{d−1} sqrt(2)) at m = 1, T = 1/2 equals (1 − α²) Γ-ratio; check the elastic zero
    assert sp.simplify(z.subs({S.ALPHA: 1})) == 0


def test_elastic_limit_and_small_inelasticity():
    for dim in (2, 3):
        for cl in S.CLOSURES:
            a2, a3 = S.solve(1, dim, cl)
            assert a2 == 0 and a3 == 0
        # near alpha = 1 the closures agree to second order in (1 − α)
        e = mp.mpf("0.002")
        lin = S.solve(1 - e, dim, "linear")
        quad = S.solve(1 - e, dim, "quadratic")
        full = S.solve(1 - e, dim, "full")
        for k in (0, 1):
            assert abs(quad[k] - lin[k]) < 50 * e**2
            assert abs(full[k] - quad[k]) < 50 * e**3
        # a2 ≈ −(linear slope)(1 − α) with the van Noije–Ernst slope when a3 is dropped
        assert abs(lin[0] / S.van_noije_ernst(1 - e, dim) - 1) < 0.5


def test_nonlinear_terms_change_a3_at_strong_dissipation():
    rows = {(int(r["dimension"]), r["closure"], r["alpha"]): r for r in _table()}
    for dim in (2, 3):
        lin = float(rows[(dim, "linear", "0.1")]["a3"])
        quad = float(rows[(dim, "quadratic", "0.1")]["a3"])
        assert abs(quad - lin) > 0.01          # ~10 % of a3 at alpha = 0.1
        assert abs(float(rows[(dim, "full", "0.1")]["a3"]) - quad) < 1e-3


def test_table_regenerates():
    rows = _table()
    assert len(rows) == 2 * len(S.CLOSURES) * 10
    header = open(TABLE_PATH).read()
    assert "REFERENCE" in header and "tools/derive/single_gas_hcs.py" in header
    # a subset against the generator (30-digit solve): 1e-15
    for r in rows:
        if r["alpha"] not in ("0.1", "0.5", "0.8"):
            continue
        a2, a3 = S.solve(mp.mpf(r["alpha"]), int(r["dimension"]), r["closure"])
        assert float(r["a2"]) == pytest.approx(float(a2), rel=1e-15, abs=1e-18)
        assert float(r["a3"]) == pytest.approx(float(a3), rel=1e-15, abs=1e-18)
        z = S.cooling_rate_star(mp.mpf(r["alpha"]), a2, a3, int(r["dimension"]))
        assert float(r["zeta_over_zeta_maxwell"]) == pytest.approx(float(z), rel=1e-15)
