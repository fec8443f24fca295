"""Throughput and latency of granmix.evaluate / granmix.point against a scalar evaluation.

Run:  python benchmarks/bench_evaluate.py [--points 1000000] [--solver-points 20000]
                                         [--baseline-points 2000] [--repeat 3]

Rows (every number measured in this run, on this machine):

* points/s of ``granmix.evaluate`` on one thread (``threads=1``: points/s/core) on random state
  points over mu in [1e-3, 1e3] and omega in [0.1, 10] (log-uniform), x1 in [1e-4, 1-1e-4],
  alpha_ij in [0.05, 1], full output set, for the Maxwellian HCS, the cumulant HCS (the
  default), the consistent Sonine approximations N = 2, 4, 6, 10 (``sonine_order=``) and the
  Sonine HCS K = 2, 3 (``hcs_order=``);
* the same with ``threads=2`` (and every available core, if more) for the GMD06 models;
* baseline: the same formulas (granmix's own physics functions and stages, uncompiled)
  called one point at a time from Python, scipy.optimize.brentq for the temperature ratio
  and complex-step implicit differentiation for the x1-derivatives -- what a careful user
  would write without the compiled kernel -- on a random subset;
* latency of one call: ``granmix.point`` (plain dict), ``granmix.evaluate`` (a Dataset) and the
  compiled point function called from a numba loop (``granmix.kernel.point_function``).

Timings are the best of ``--repeat`` runs (the machine may be shared: the load average is
printed).
"""

from __future__ import annotations

import argparse
import datetime
import math
import os
import platform
import sys
import time

import numba
import numpy as np
from scipy.optimize import brentq

import granmix
from granmix import kernel
from granmix.theory.hcs import cumulants_for_gamma, partial_cooling_rates
from granmix.theory.kernel import hcs_state, transport_stage
from granmix.theory.parameters import mixture

STATE = ("mass_ratio", "size_ratio", "x1", "alpha11", "alpha22", "alpha12")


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
    granmix's own stages run uncompiled (``hcs_state``: x1-derivatives;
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


def best_time(fn, repeat):
    """Best wall time of ``repeat`` runs, the process CPU time of that run, and its result."""
    best, cpu = math.inf, math.nan
    for _ in range(repeat):
        t0, c0 = time.perf_counter(), time.process_time()
        out = fn()
        t, c = time.perf_counter() - t0, time.process_time() - c0
        if t < best:
            best, cpu = t, c
    return best, cpu, out


def throughput(pts, repeat, threads, **opts):
    n = pts["x1"].size
    granmix.evaluate(**{k: v[:10] for k, v in pts.items()}, threads=1, **opts)  # compile / load the cache
    t, cpu, r = best_time(lambda: granmix.evaluate(**pts, threads=threads, **opts), repeat)
    status = r["status"].values
    ok = int(np.sum(status == 0))
    unsolved = int(np.sum(status & granmix.status.GAMMA_UNSOLVED != 0))
    return n / t, cpu / t, ok, unsolved


def kernel_throughput(pts, repeat, threads, **opts):
    """Points/s of the compiled batch loop alone (kernel.run_batch: no validation, no Dataset)."""
    from granmix import inputs
    from granmix.models import Approximation

    approx = Approximation.resolve(**opts)
    batch = inputs.prepare({**pts, "m2": 1.0, "sigma2": 1.0, "n": 1.0, "T": 1.0})
    cols, valid = batch.columns(), batch.valid.reshape(-1)
    out = np.empty((valid.size, len(kernel.OUTPUTS)))
    code = np.empty(valid.size, dtype=np.int64)
    t, cpu, _ = best_time(lambda: kernel.run_batch(approx, cols, valid, out, code, threads=threads), repeat)
    return valid.size / t, cpu / t


def baseline(sub, cum):
    n = sub["x1"].size
    t0 = time.perf_counter()
    for i in range(n):
        scalar_point(*(sub[k][i] for k in STATE), cum)
    return n / (time.perf_counter() - t0)


def latency(fn, number, repeat):
    """Best mean time of one call (seconds) over ``repeat`` loops of ``number`` calls."""
    fn()
    best = math.inf
    for _ in range(repeat):
        t0 = time.perf_counter()
        for _ in range(number):
            fn()
        best = min(best, (time.perf_counter() - t0) / number)
    return best


def njit_latency(number, repeat):
    f = kernel.point_function()

    @numba.njit
    def loop(mu, n):
        s = 0.0
        for i in range(n):
            s += f(mu[i % mu.shape[0]], 1.0, 0.2, 0.9, 0.9, 0.9, 1.0, 1.0, 1.0, 1.0)[1]
        return s

    mu = np.linspace(1.0, 5.0, 64)
    loop(mu, 10)
    best = math.inf
    for _ in range(repeat):
        t0 = time.perf_counter()
        loop(mu, number)
        best = min(best, (time.perf_counter() - t0) / number)
    return best


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--points", type=int, default=1_000_000, help="points of the GMD06 rows")
    ap.add_argument("--solver-points", type=int, default=20_000, help="points of the Sonine-solver rows")
    ap.add_argument("--baseline-points", type=int, default=2000)
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--skip-solver", action="store_true", help="only the GMD06 rows (no Sonine solver compile)")
    args = ap.parse_args()

    cores = kernel.available_cores()
    print(f"date: {datetime.date.today()}; command: python {' '.join(sys.argv)}")
    print(f"machine: {platform.processor() or platform.machine()}, {os.cpu_count()} cores "
          f"({cores} available), {platform.system()} {platform.release()}; load average "
          f"{', '.join(f'{x:.2f}' for x in os.getloadavg())}")
    print(f"Python {platform.python_version()}, numpy {np.__version__}, numba {numba.__version__}, "
          f"granmix {granmix.__version__}; best of {args.repeat}")
    pts = random_points(args.points)
    spts = {k: v[: args.solver_points] for k, v in pts.items()}
    sub = random_points(args.baseline_points, seed=1)

    print("\n## throughput, one thread (points/s/core)")
    print(f"{'approximation':34s} {'points':>9s} {'points/s':>12s} {'baseline':>10s} {'speed-up':>9s}  status")
    rows = [("Maxwellian HCS (cumulants=False)", dict(cumulants=False), pts, False),
            ("cumulant HCS (default)", dict(), pts, True)]
    if not args.skip_solver:
        rows += [(f"Sonine N = {n} (sonine_order={n})", dict(sonine_order=n), spts, None) for n in (2, 4, 6, 10)]
        rows += [(f"Sonine HCS K = {k} (hcs_order={k})", dict(hcs_order=k), spts, None) for k in (2, 3)]
    single = {}
    for label, opts, p, cum in rows:
        rate, _, ok, unsolved = throughput(p, args.repeat if p is pts else min(args.repeat, 2), 1, **opts)
        single[label] = rate
        if cum is None:
            base_text, speed = "", ""
        else:
            base = baseline(sub, cum)
            base_text, speed = f"{base:10,.0f}", f"x{rate / base:,.0f}"
        print(f"{label:34s} {p['x1'].size:9d} {rate:12,.0f} {base_text:>10s} {speed:>9s}  "
              f"{ok} ok, {unsolved} gamma unsolved")
    if not args.skip_solver:
        print(f"(baseline: {args.baseline_points} points, scalar Python + scipy, same formulas)")

    print("\n## threads (GMD06 models): evaluate, and the compiled loop alone (kernel.run_batch)")
    print("(cores used = process CPU time / wall time: below the thread count when other jobs hold the cores)")
    for label, opts in (("Maxwellian HCS (cumulants=False)", dict(cumulants=False)), ("cumulant HCS (default)", {})):
        for name, fn in (("evaluate", throughput), ("kernel", kernel_throughput)):
            rates = {}
            for threads in sorted({1, 2, cores}):
                res = fn(pts, args.repeat, threads, **opts)
                rates[threads] = res[0]
                print(f"{label:34s} {name:8s} threads={threads}: {res[0]:12,.0f} points/s, cores used {res[1]:.2f}"
                      + (f", speed-up x{res[0] / rates[1]:.2f}" if threads > 1 else ""))

    print("\n## latency of one call (default model, after warm-up)")
    t_point = latency(lambda: granmix.point(4.0, 1.0, 0.2, alpha=0.9), 20_000, args.repeat)
    t_point3 = latency(lambda: granmix.point(4.0, 1.0, 0.2, 0.8, 0.9, 0.85, m2=2.0, T=0.5), 20_000, args.repeat)
    t_eval = latency(lambda: granmix.evaluate(4.0, 1.0, 0.2, alpha=0.9, threads=1), 300, args.repeat)
    t_njit = njit_latency(200_000, args.repeat)
    print(f"granmix.point(4.0, 1.0, 0.2, alpha=0.9)                    {t_point * 1e6:8.2f} us")
    print(f"granmix.point(4.0, 1.0, 0.2, 0.8, 0.9, 0.85, m2=2.0, T=0.5)  {t_point3 * 1e6:8.2f} us")
    print(f"granmix.evaluate(4.0, 1.0, 0.2, alpha=0.9, threads=1)       {t_eval * 1e6:8.2f} us")
    print(f"kernel.point_function() called from a numba loop             {t_njit * 1e6:8.2f} us")


if __name__ == "__main__":
    main()
