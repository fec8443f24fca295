"""Python glue used by the tests: HCS of order K + Chapman-Enskog at order N, one point."""

from __future__ import annotations

import math

import numpy as np

import granmix
from granmix.theory.parameters import mass_fractions, size_factors
from granmix.theory.sonine import closed_forms as CF
from granmix.theory.sonine.hcs import CLOSURE_LINEAR, HCS_OUTPUTS, solve_hcs_order
from granmix.theory.sonine.transport import (SCHEME_GMD06, SCHEME_ORDER, TRANSPORT_OUTPUTS,
                                             make_workspace, solve_transport)


def hcs(mu, om, x1, a11, a22, a12, d, K=1, closure=CLOSURE_LINEAR):
    mu12, mu21 = mass_fractions(mu)
    s11, s22 = size_factors(om, d)
    r0 = granmix.evaluate(mu, om, x1, a11, a22, a12, dimension=d, cumulants=K >= 1)
    a0 = np.zeros((2, K + 2))
    a0[:, 0] = 1.0
    if K >= 1:
        a0[0, 2] = float(r0.c1) / 2
        a0[1, 2] = float(r0.c2) / 2
    out = np.zeros(len(HCS_OUTPUTS))
    a = np.zeros((2, K + 2))
    da = np.zeros((2, K + 2))
    solve_hcs_order(float(d), K, closure, x1, mu12, mu21, s11, s22, a11, a22, a12,
                    math.log(float(r0.gamma)), a0, out, a, da)
    h = dict(zip(HCS_OUTPUTS, out))
    if a11 == a22 == a12 == 1.0:
        h["zeta"] = 0.0
        h["dzeta"] = 0.0
    return h, a, da, (mu12, mu21, s11, s22)


def transport(mu, om, x1, a11, a22, a12, d, N=None, K=1, closure=CLOSURE_LINEAR, quadrature=False):
    """Reduced coefficients in granmix's conventions (names of granmix.evaluate)."""
    h, a, da, (mu12, mu21, s11, s22) = hcs(mu, om, x1, a11, a22, a12, d, K, closure)
    scheme = SCHEME_GMD06 if N is None else SCHEME_ORDER
    Nc = 2 if N is None else N
    M = K + 1 if K >= 1 else 0
    aref = np.ascontiguousarray(a[:, : M + 1]) if M else np.ones((2, 1))
    daref = np.ascontiguousarray(da[:, : M + 1]) if M else np.zeros((2, 1))
    cf = CF.empty_table() if quadrature else CF.dense_table(d, Nc, M)
    out = np.zeros(len(TRANSPORT_OUTPUTS))
    solve_transport(float(d), Nc, scheme, M, x1, float(mu), mu12, mu21, s11, s22, a11, a22, a12,
                    h["gamma1"], h["gamma2"], h["zeta"], h["dzeta"], h["dgamma1"], h["dgamma2"],
                    aref, daref, cf, make_workspace(Nc, M), out)
    t = dict(zip(TRANSPORT_OUTPUTS, out))
    half = 0.5 * mu12 * mu21
    res = {
        "gamma": h["gamma"], "zeta_star": h["zeta"], "c1": 2 * a[0, 2] if K >= 1 else 0.0,
        "c2": 2 * a[1, 2] if K >= 1 else 0.0,
        "D_star": t["D_star"], "Dp_star": t["Dp_star"], "Dprime_star": t["Dprime_star"],
        "Dpp_star": half * t["K_dpp"], "L_star": half * t["K_l"], "lambda_star": half * t["K_lam"],
        "eta_star": t["eta_r"] * (mu12 / 2) / (x1 * mu + 1 - x1),
        "singular": (t["vector_singular"], t["heat_singular"], t["tensor_singular"]),
        "hcs_ok": h["ok"],
    }
    return res
