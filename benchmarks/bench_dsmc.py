"""Benchmark of the DSMC collision step: candidates processed per second per core.

Compares the compiled numba NTC kernel with a plain vectorised NumPy implementation
of the same step (``granmix.dsmc.numpy_ref``) in the same run.  Both are single
threaded, so the figures are per core.

    python benchmarks/bench_dsmc.py [--particles 200000] [--seconds 3]
"""

from __future__ import annotations

import argparse
import os
import platform
import time

os.environ.setdefault("OMP_NUM_THREADS", "1")
os.environ.setdefault("NUMBA_NUM_THREADS", "1")

import numpy as np  # noqa: E402

from granmix.dsmc import HomogeneousDSMC, validate_mixture  # noqa: E402
from granmix.dsmc import kernel as K  # noqa: E402
from granmix.dsmc.numpy_ref import ntc_step_numpy  # noqa: E402


def _setup(particles, seed, args):
    p = validate_mixture(args.mass_ratio, args.size_ratio, args.x1, args.alpha, args.alpha,
                         args.alpha, args.dimension)
    sim = HomogeneousDSMC(p, particles, seed)
    sim.advance(20, 0.05)   # relax the running bounds gmax a little
    dtau = args.ds / (sim.nu_pref * sim.v0())
    return sim, dtau


def bench_numba(particles, seconds, args):
    sim, dtau = _setup(particles, 1, args)
    a = (sim.rs, sim.v, sim.n1, sim.m, sim.sigp, sim.alpha, sim.beta, sim.volume, sim.gmax,
         sim.clock)
    K.bench_steps(*a, dtau, 2)           # compile / warm up
    ncand = 0
    nsteps = 10
    t0 = time.perf_counter()
    while True:
        ncand += K.bench_steps(*a, dtau, nsteps)
        el = time.perf_counter() - t0
        if el > seconds:
            break
        nsteps = min(2 * nsteps, 400)
    return ncand / el, ncand, el


def bench_numpy(particles, seconds, args):
    sim, dtau = _setup(particles, 2, args)
    rng = np.random.default_rng(3)
    rem = np.zeros(1)
    ntc_step_numpy(sim.v, sim.n1, sim.m, sim.sigp, sim.alpha, sim.beta, sim.volume,
                   sim.gmax, rem, dtau, rng)
    ncand = 0
    t0 = time.perf_counter()
    while True:
        nc, _, _ = ntc_step_numpy(sim.v, sim.n1, sim.m, sim.sigp, sim.alpha, sim.beta,
                                  sim.volume, sim.gmax, rem, dtau, rng)
        ncand += nc
        el = time.perf_counter() - t0
        if el > seconds:
            break
    return ncand / el, ncand, el


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--particles", type=int, default=200000)
    ap.add_argument("--seconds", type=float, default=3.0)
    ap.add_argument("--mass-ratio", type=float, default=4.0)
    ap.add_argument("--size-ratio", type=float, default=1.0)
    ap.add_argument("--x1", type=float, default=0.2)
    ap.add_argument("--alpha", type=float, default=0.9)
    ap.add_argument("--dimension", type=int, default=3)
    ap.add_argument("--ds", type=float, default=0.1, help="scaled time per step")
    args = ap.parse_args(argv)
    print(f"machine: {platform.machine()} {platform.processor() or ''}, "
          f"{os.cpu_count()} cores, python {platform.python_version()}, numpy {np.__version__}")
    print(f"system: N={args.particles}, d={args.dimension}, m1/m2={args.mass_ratio}, "
          f"x1={args.x1}, alpha={args.alpha}, ds/step={args.ds}")
    r_nb, n_nb, t_nb = bench_numba(args.particles, args.seconds, args)
    print(f"numba kernel : {r_nb:.3e} candidates/s/core  ({n_nb} candidates in {t_nb:.2f} s)")
    r_np, n_np, t_np = bench_numpy(args.particles, args.seconds, args)
    print(f"numpy (vect.): {r_np:.3e} candidates/s/core  ({n_np} candidates in {t_np:.2f} s)")
    print(f"ratio numba/numpy: {r_nb / r_np:.1f}")
    print(f"goal >= 1e7 candidates/s/core for numba: {'met' if r_nb >= 1e7 else 'NOT met'}")
    return r_nb, r_np


if __name__ == "__main__":
    main()
