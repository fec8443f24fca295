"""Throughput of granmix.evaluate against a straightforward scalar evaluation.

Run:  python benchmarks/bench_evaluate.py [--points 1000000] [--baseline-points 2000]

* granmix.evaluate on N random state points over the ranges of issue 2
  (mu in [1e-3, 1e3] log-uniform, omega in [0.1, 10] log-uniform, x1 in [1e-4, 1-1e-4],
  alpha_ij in [0.05, 1]), full output set, single thread;
* baseline: the same formulas (granmix's own physics functions and stages, uncompiled)
  called one point at a time from Python, with scipy.optimize.brentq for the temperature
  ratio and complex-step implicit differentiation for the x1-derivatives -- what a careful
  user would write without the compiled kernel -- on a random subset.

Prints points per second for both and their ratio, for cumulants off and on.
"""

from __future__ import annotations

import argparse
import math
import os
import platform
import time

os.environ.setdefault("NUMBA_NUM_THREADS", "1")

import numpy as np
from scipy.optimize import brentq

import granmix
from granmix.theory.hcs import cumulants_for_gamma, partial_cooling_rates
from granmix.theory.kernel import hcs_state, transport_stage
from granmix.theory.parameters import mixture


def random_points(n, seed=0):
    rng = np.random.default_rng(seed)
    return dict(
        mass_ratio=10 ** rng.uniform(-3, 3, n),
        size_ratio=10 ** rng.uniform(-1, 1, n),
        x1=rng.uniform(1e-4, 1 - 1e-4, n),
        alpha11=rng.uniform(0.05, 1, n),
        alpha22=rng.uniform(0.05, 1, n),
        alpha12=rng.uniform(0.05, 1, n),
    )


def scalar_point(mu, om, x1, a11, a22, a12, cum, d=3):
    """One state point with plain Python + scipy (the baseline): scipy's brentq for gamma, then
    granmix's own stages run uncompiled (``hcs_state``: complex-step x1-derivatives;
    ``transport_stage``: every reduced transport coefficient)."""

    m = mixture(mu, om, x1, a11, a22, a12, float(d))

    def f(s):
        g = math.exp(s)
        c1, c2 = cumulants_for_gamma(m, g, d) if cum else (0.0, 0.0)
        z1, z2 = partial_cooling_rates(m, g, c1, c2, d)
        return float(z1 - z2)

    lo, hi = -1.0, 1.0
    while f(lo) > 0:
        lo *= 2
    while f(hi) < 0:
        hi *= 2
    g = math.exp(brentq(f, lo, hi, xtol=1e-14))
    h = hcs_state(m, g, float(d), int(cum), False)
    t, status = transport_stage(m, h, float(d), 0, int(cum), 0, None, None)
    return h, t, status


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--points", type=int, default=1_000_000)
    ap.add_argument("--baseline-points", type=int, default=2000)
    ap.add_argument("--repeat", type=int, default=3)
    args = ap.parse_args()
    print(f"machine: {platform.processor() or platform.machine()}, {os.cpu_count()} cores, "
          f"Python {platform.python_version()}, numpy {np.__version__}; numba threads: 1")
    pts = random_points(args.points)
    sub = random_points(args.baseline_points, seed=1)
    granmix.evaluate(**{k: v[:10] for k, v in pts.items()})  # compile / load cache
    for cum in (False, True):
        best = math.inf
        for _ in range(args.repeat):
            t0 = time.perf_counter()
            r = granmix.evaluate(**pts, cumulants=cum)
            best = min(best, time.perf_counter() - t0)
        ok = int(np.sum(r["status"].values == 0))
        rate = args.points / best
        t0 = time.perf_counter()
        for i in range(args.baseline_points):
            scalar_point(*(sub[k][i] for k in ("mass_ratio", "size_ratio", "x1", "alpha11", "alpha22", "alpha12")),
                         cum)
        base = args.baseline_points / (time.perf_counter() - t0)
        unsolved = int(np.sum(r["status"].values & granmix.status.GAMMA_UNSOLVED != 0))
        print(f"cumulants={cum!s:5}  granmix.evaluate: {args.points} points in {best:.3f} s = {rate:,.0f} points/s "
              f"(best of {args.repeat}; {ok} status ok, {unsolved} gamma unsolved)")
        print(f"                 scalar baseline : {args.baseline_points} points = {base:,.0f} points/s"
              f"   -> speed-up x{rate / base:,.0f}")


if __name__ == "__main__":
    main()
