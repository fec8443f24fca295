"""The homogeneous cooling state of order K (granmix.theory.sonine.hcs).

Independent references: granmix's first-Sonine HCS (GMD06 scheme, itself checked against
mpmath and a first-principles derivation); the one-component a2, a3 of an independent
sympy derivation for three closures (tests/reference/single_gas_sonine.csv); exact
properties (elastic limit, label exchange, implicit derivatives vs finite differences).
"""

from __future__ import annotations

import csv
from pathlib import Path

import numpy as np
import pytest

import granmix
from granmix.theory.sonine.hcs import CLOSURES, negative_fraction

from .helpers import hcs

STATES = [
    (4.0, 1.0, 0.2, 0.9, 0.9, 0.9, 3),
    (0.5, 1.3, 0.6, 0.7, 0.8, 0.75, 3),
    (2.0, 0.8, 0.3, 0.6, 0.9, 0.7, 2),
    (10.0, 1.0, 0.1, 0.5, 0.5, 0.5, 3),
    (0.05, 3.0, 0.7, 0.3, 0.95, 0.6, 2),
]


@pytest.mark.parametrize("state", STATES)
def test_linear_first_order_reproduces_gmd06_hcs(state):
    """K = 1 with the linear closure is granmix's cumulant HCS, values and x1-derivatives."""
    mu, om, x1, a11, a22, a12, d = state
    r = granmix.evaluate(*state[:6], dimension=d)
    h, a, da, _ = hcs(*state, K=1, closure=CLOSURES["linear"])
    assert h["ok"] == 1.0
    assert h["gamma"] == pytest.approx(float(r.gamma), rel=1e-13)
    assert h["zeta"] == pytest.approx(float(r.zeta_star), rel=1e-13)
    assert 2 * a[0, 2] == pytest.approx(float(r.c1), rel=1e-11, abs=1e-14)
    assert 2 * a[1, 2] == pytest.approx(float(r.c2), rel=1e-11, abs=1e-14)
    assert h["dzeta"] == pytest.approx(float(r.dzeta_dx1), rel=1e-11, abs=1e-13)
    assert h["dgamma"] == pytest.approx(float(r.dgamma_dx1), rel=1e-11, abs=1e-13)


def _single_gas_rows():
    path = Path(__file__).resolve().parents[1] / "reference" / "single_gas_sonine.csv"
    rows = list(csv.reader(line for line in open(path) if not line.startswith("#")))
    return [dict(zip(rows[0], r)) for r in rows[1:] if r[1] in CLOSURES]


@pytest.mark.parametrize("row", _single_gas_rows(), ids=lambda r: f"d{r['dimension']}-{r['closure']}-a{r['alpha']}")
def test_one_component_limit_equals_single_gas_derivation(row):
    """Mechanically equivalent species (any x1) reduce to the single granular gas: a2, a3 of
    the independent derivation tools/derive/single_gas_hcs.py (reference), each closure."""
    d, al = int(row["dimension"]), float(row["alpha"])
    h, a, _, _ = hcs(1.0, 1.0, 0.37, al, al, al, d, K=2, closure=CLOSURES[row["closure"]])
    assert h["ok"] == 1.0
    for i in range(2):
        assert a[i, 2] == pytest.approx(float(row["a2"]), abs=1e-13)
        assert a[i, 3] == pytest.approx(float(row["a3"]), abs=1e-13)
    assert h["gamma"] == pytest.approx(1.0, abs=1e-13)


@pytest.mark.parametrize("closure", sorted(CLOSURES))
@pytest.mark.parametrize("K", [2, 3])
def test_derivatives_against_finite_differences(closure, K):
    """The implicit x1-derivatives (complex step) equal central differences of the solve."""
    st = (3.0, 1.2, 0.4, 0.6, 0.8, 0.7, 3)
    h, a, da, _ = hcs(*st, K=K, closure=CLOSURES[closure])
    eps = 1e-5
    hp, ap, _, _ = hcs(st[0], st[1], st[2] + eps, *st[3:], K=K, closure=CLOSURES[closure])
    hm, am, _, _ = hcs(st[0], st[1], st[2] - eps, *st[3:], K=K, closure=CLOSURES[closure])
    assert h["dzeta"] == pytest.approx((hp["zeta"] - hm["zeta"]) / (2 * eps), rel=1e-7, abs=1e-9)
    assert h["dgamma"] == pytest.approx((hp["gamma"] - hm["gamma"]) / (2 * eps), rel=1e-7, abs=1e-9)
    assert h["dgamma1"] == pytest.approx((hp["gamma1"] - hm["gamma1"]) / (2 * eps), rel=1e-7, abs=1e-9)
    np.testing.assert_allclose(da[:, 2:], (ap - am)[:, 2:] / (2 * eps), rtol=1e-6, atol=1e-9)


@pytest.mark.parametrize("K", [2, 3, 4])
def test_label_exchange(K):
    st = (3.0, 1.2, 0.4, 0.6, 0.8, 0.7, 3)
    h, a, _, _ = hcs(*st, K=K, closure=CLOSURES["full"])
    g, b, _, _ = hcs(1 / st[0], 1 / st[1], 1 - st[2], st[4], st[3], st[5], 3, K=K, closure=CLOSURES["full"])
    assert g["gamma"] == pytest.approx(1 / h["gamma"], rel=1e-12)
    assert g["zeta"] == pytest.approx(h["zeta"], rel=1e-12)
    np.testing.assert_allclose(b[::-1], a, rtol=1e-10, atol=1e-14)


def test_elastic_limit_is_maxwellian():
    h, a, _, _ = hcs(3.0, 1.2, 0.4, 1.0, 1.0, 1.0, 3, K=3, closure=CLOSURES["full"])
    assert h["gamma"] == pytest.approx(1.0, abs=1e-14)
    assert np.max(np.abs(a[:, 2:])) < 1e-14


def test_negative_fraction():
    """The negative part of 1 + (c/2) L_2: c = 8/(d+2) is the threshold of negativity
    around y = (d+2)/2; a small negative c is negative only far in the tail (mass ~1e-6);
    the integral against an independent fine trapezoid rule."""
    for d in (2, 3):
        thr = 8.0 / (d + 2.0)
        assert negative_fraction(float(d), np.array([1.0, 0.0, 0.5 * thr * 0.999]), 1) == 0.0
        assert negative_fraction(float(d), np.array([1.0, 0.0, 0.5 * thr * 1.05]), 1) > 0.0
        for c in (-0.03, -0.5, 2.5):
            a = np.array([1.0, 0.0, 0.5 * c])
            y = np.linspace(0.0, 80.0, 2_000_001)
            from math import gamma
            Pi = 1 + 0.5 * c * (y**2 / 2 - (d / 2 + 1) * y + (d / 2) * (d / 2 + 1) / 2)
            f = np.maximum(-Pi, 0) * y ** (d / 2 - 1) * np.exp(-y) / gamma(d / 2)
            ref = np.sum(0.5 * (f[1:] + f[:-1]) * np.diff(y)) if d == 3 else None
            if ref is not None:
                assert negative_fraction(float(d), a, 1) == pytest.approx(ref, rel=1e-5, abs=1e-12)
    assert negative_fraction(3.0, np.array([1.0, 0.0, -0.015]), 1) < 1e-6


@pytest.mark.parametrize("d", [2.0, 3.0])
def test_first_sonine_negativity_flag_equals_the_scan(d):
    """The K = 1 flag decision of the kernel (bounds on a_2, closed form, scan near the
    threshold) equals the definition, negative_fraction(...) > tol by the scan, on a dense grid
    of a_2 through both thresholds; and the closed form grows monotonically with |a_2| for
    a_2 < 0, which the bounds rely on."""
    from granmix.theory.kernel import _clear_negative_bounds, _negative_fraction_k1, _negative_part_exceeds_k1
    from granmix.theory.sonine.hcs import NEGATIVE_FRACTION_TOL

    below, above = _clear_negative_bounds(d)
    grid = np.concatenate([np.linspace(-0.6, 0.6, 1201), np.linspace(above * 1.2, below * 0.8, 400)])
    for a2 in grid:
        want = negative_fraction(d, np.array([1.0, 0.0, a2]), 1) > NEGATIVE_FRACTION_TOL
        assert _negative_part_exceeds_k1(d, a2) == want, a2
    neg = -np.geomspace(1e-4, 0.6, 3000)
    v = np.array([_negative_fraction_k1(d, a2)[0] for a2 in neg])
    assert np.all(np.diff(v) > 0)
    tol = NEGATIVE_FRACTION_TOL
    assert _negative_fraction_k1(d, below)[0] <= 0.9 * tol < _negative_fraction_k1(d, 1.001 * below)[0]


@pytest.mark.parametrize("closure", list(CLOSURES.values()))
@pytest.mark.parametrize("K", [2, 3])
@pytest.mark.parametrize("d", [2.0, 3.0])
def test_jacobian_with_families_held_fixed(d, K, closure):
    """``_jacobian`` evaluates the unlike-particle families once for the columns of the Sonine
    coefficients (they depend on gamma only): its Jacobian and zeta_1 gradient equal complex
    steps of the whole residual in every column (to rounding) and central differences."""
    from granmix.theory.sonine import hcs as H

    x1, mu12, mu21, s11, s22, a11, a22, a12 = 0.3, 0.8, 0.2, 1.3, 0.7, 0.8, 0.7, 0.75
    fself = H.self_families(d, K, a11, a22)
    n = 2 * K + 1
    z = np.array([0.2] + [0.01 * (-1) ** k / (k + 1) for k in range(n - 1)])
    J, gz = np.zeros((n, n)), np.zeros(n)
    H._jacobian(d, K, closure, x1, z, mu12, mu21, s11, s22, a12, fself, J, gz)
    h = 1e-30
    Jc, gc, Jf = np.zeros((n, n)), np.zeros(n), np.zeros((n, n))
    for c in range(n):
        zc = z.astype(complex)
        zc[c] += 1j * h
        rc = np.zeros(n, complex)
        z1, _ = H._residual_z(d, K, closure, x1, zc, mu12, mu21, s11, s22, a12, fself, rc)
        Jc[:, c], gc[c] = rc.imag / h, z1.imag / h
        e = np.zeros(n)
        e[c] = 1e-6
        rp, rm = np.zeros(n), np.zeros(n)
        H._residual_z(d, K, closure, x1, z + e, mu12, mu21, s11, s22, a12, fself, rp)
        H._residual_z(d, K, closure, x1, z - e, mu12, mu21, s11, s22, a12, fself, rm)
        Jf[:, c] = (rp - rm) / 2e-6
    scale = np.abs(Jc).max()
    assert np.abs(J - Jc).max() <= 1e-14 * scale
    assert np.abs(gz - gc).max() <= 1e-14 * np.abs(gc).max()
    assert np.abs(J - Jf).max() <= 1e-8 * scale
