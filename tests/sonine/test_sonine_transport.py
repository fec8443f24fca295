"""The Chapman-Enskog solution at Sonine order N (granmix.theory.sonine.transport).

Independent references: the GMD06 closed forms of granmix (themselves checked against an
mpmath transcription of the paper and a first-principles re-derivation); the classical
Chapman-Cowling results for elastic hard spheres (quoted with their sources); the
symmetries of the mixture.
"""

from __future__ import annotations

import numpy as np
import pytest

import granmix

from .helpers import transport

COEFFS = ("D_star", "Dp_star", "Dprime_star", "Dpp_star", "L_star", "lambda_star", "eta_star")
STATES = [
    (4.0, 1.0, 0.2, 0.9, 0.9, 0.9, 3),
    (0.5, 1.3, 0.6, 0.7, 0.8, 0.75, 3),
    (2.0, 0.8, 0.3, 0.6, 0.9, 0.7, 2),
    (0.1, 2.0, 0.5, 0.5, 0.95, 0.8, 3),
    (7.0, 0.6, 0.85, 0.8, 0.55, 0.65, 2),
]


def _ref(state, cumulants=True):
    mu, om, x1, a11, a22, a12, d = state
    return granmix.evaluate(mu, om, x1, a11, a22, a12, dimension=d, cumulants=cumulants)


@pytest.mark.parametrize("state", STATES)
@pytest.mark.parametrize("K", [0, 1])
def test_gmd06_scheme_reproduces_closed_forms(state, K):
    """The general solver restricted to GMD06's truncation (vector order 2 with the mass rows
    blind to the heat unknowns, tensor order 1) equals granmix's GMD06 closed forms: every
    collision integral, source, cumulant term and time-derivative coupling at once."""
    r = _ref(state, cumulants=K == 1)
    o = transport(*state, N=None, K=K)
    for k in COEFFS:
        assert o[k] == pytest.approx(float(r[k]), rel=1e-12, abs=1e-14), k


@pytest.mark.parametrize("state", STATES)
@pytest.mark.parametrize("K", [0, 1])
def test_first_order_equals_gmd06_mass_flux_and_viscosity(state, K):
    """N = 1 is GMD06's first Sonine approximation of D, Dp, D' and eta."""
    r = _ref(state, cumulants=K == 1)
    o = transport(*state, N=1, K=K)
    for k in ("D_star", "Dp_star", "Dprime_star", "eta_star"):
        assert o[k] == pytest.approx(float(r[k]), rel=1e-12, abs=1e-14), k


@pytest.mark.parametrize("state", STATES[:3])
@pytest.mark.parametrize("N", [2, 4, 6])
def test_closed_forms_and_quadrature_give_the_same_coefficients(state, N):
    a = transport(*state, N=N, K=1)
    b = transport(*state, N=N, K=1, quadrature=True)
    for k in COEFFS:
        assert a[k] == pytest.approx(b[k], rel=1e-11, abs=1e-13), k


# ------------------------------------------------------------ one-component elastic gas
# Chapman & Cowling, The Mathematical Theory of Non-Uniform Gases, 3rd ed. (1970): rigid
# elastic spheres, second approximations [eta]_2/[eta]_1 = 1 + 3/202 (Sec. 10.21, Eq. (10.21,1))
# and [lambda]_2/[lambda]_1 = 1 + 1/44 (Eq. (10.21,2)); converged ratios 1.016034 (eta),
# 1.025218 (lambda) and 1.01896 (self-diffusion), as quoted in issue 8 (reference).
@pytest.mark.parametrize("d", [3])
def test_elastic_one_component_order_by_order(d):
    st = (1.0, 1.0, 0.5, 1.0, 1.0, 1.0, d)
    o1 = transport(*st, N=1, K=0)
    o2 = transport(*st, N=2, K=0)
    o3 = transport(*st, N=3, K=0)
    assert o2["eta_star"] / o1["eta_star"] == pytest.approx(1 + 3 / 202, rel=1e-13)
    assert o3["lambda_star"] / o2["lambda_star"] == pytest.approx(1 + 1 / 44, rel=1e-13)


def test_elastic_one_component_converged_ratios():
    st = (1.0, 1.0, 0.5, 1.0, 1.0, 1.0, 3)
    o1 = transport(*st, N=1, K=0)
    o2 = transport(*st, N=2, K=0)
    hi = transport(*st, N=16, K=0)
    assert hi["eta_star"] / o1["eta_star"] == pytest.approx(1.016034, abs=6e-7)
    assert hi["lambda_star"] / o2["lambda_star"] == pytest.approx(1.025218, abs=6e-7)
    assert hi["D_star"] / o1["D_star"] == pytest.approx(1.01896, abs=6e-6)


# ------------------------------------------------------------------------- symmetries
@pytest.mark.parametrize("N", [1, 3, 5])
def test_label_exchange_symmetry(N):
    """Exchanging the species labels maps D -> D, Dp -> -Dp, D' -> -D', eta -> eta,
    lambda -> lambda, L -> L, D'' -> -D'' (x1 -> 1 - x1); reduced units are the same."""
    mu, om, x1, a11, a22, a12, d = 3.0, 1.4, 0.3, 0.7, 0.85, 0.8, 3
    a = transport(mu, om, x1, a11, a22, a12, d, N=N, K=1)
    b = transport(1 / mu, 1 / om, 1 - x1, a22, a11, a12, d, N=N, K=1)
    assert b["D_star"] == pytest.approx(a["D_star"], rel=1e-11)
    assert b["eta_star"] == pytest.approx(a["eta_star"], rel=1e-11)
    for k in ("Dp_star", "Dprime_star", "Dpp_star"):
        assert b[k] == pytest.approx(-a[k], rel=1e-10, abs=1e-13), k
    for k in ("L_star", "lambda_star"):
        assert b[k] == pytest.approx(a[k], rel=1e-10), k
