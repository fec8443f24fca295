"""Benchmark of the DSMC: collision step, full time step, transport measurement.

Rates are per core: candidates per second of CPU time of this single-threaded process
(``time.process_time``), so that the other jobs of a shared machine do not count.

1. Candidates processed per second per core by the compiled numba NTC kernel
   (``kernel.ntc_step``), against a plain vectorised NumPy implementation of the same
   step (``granmix.dsmc.numpy_ref``, the baseline) in the same run; both single threaded.
2. Candidates per second of the full time step (``HomogeneousDSMC.advance``: NTC step plus
   the O(N) reductions) in the HCS mode and in the transport-recording mode.
3. ``--transport``: the CPU time per coefficient of ``granmix.dsmc.measure_transport`` to
   reach a 1 % standard error (alpha = 0.8, mu = 4, x1 = 0.2 by default), extrapolated
   from a run of ``--transport-cycles`` cycles as t (err/(0.01 |value|))^2, and the
   collision rate per core of that run.

    python benchmarks/bench_dsmc.py [--particles 200000] [--seconds 3] [--transport]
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
    t0 = time.process_time()
    while True:
        ncand += K.bench_steps(*a, dtau, nsteps)
        el = time.process_time() - t0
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
    t0 = time.process_time()
    while True:
        nc, _, _ = ntc_step_numpy(sim.v, sim.n1, sim.m, sim.sigp, sim.alpha, sim.beta,
                                  sim.volume, sim.gmax, rem, dtau, rng)
        ncand += nc
        el = time.process_time() - t0
        if el > seconds:
            break
    return ncand / el, ncand, el


def bench_advance(particles, seconds, args, transport_mode):
    sim, _ = _setup(particles, 3, args)
    d = args.dimension
    nsteps = 5
    buf = np.empty((nsteps, 2 * d + 5)) if transport_mode else None
    sim.advance(nsteps, args.ds, fluxes=buf)          # compile / warm up
    c0 = sim.candidates
    t0 = time.process_time()
    while time.process_time() - t0 < seconds:
        sim.advance(nsteps, args.ds, fluxes=buf)
    el = time.process_time() - t0
    return (sim.candidates - c0) / el


def bench_transport(args):
    from granmix.dsmc.transport import TRANSPORT_NAMES, measure_transport

    t0 = time.process_time()
    ds = measure_transport(mass_ratio=args.t_mass_ratio, size_ratio=1.0, x1=args.t_x1, alpha=args.t_alpha,
                           particles=args.t_particles, runs=args.t_runs,
                           cycles=args.transport_cycles, seed=1, max_workers=1)
    cpu = time.process_time() - t0
    print(f"transport: mu={args.t_mass_ratio}, x1={args.t_x1}, alpha={args.t_alpha}, "
          f"N={args.t_particles} x {args.t_runs} runs x {args.transport_cycles} cycles: "
          f"CPU {cpu:.1f} s (of which auxiliary HCS runs {ds.attrs['cpu_time_aux_s']:.1f} s), "
          f"{ds.attrs['collisions']:.3g} collisions")
    print(f"transport collision rate: {ds.attrs['collisions'] / cpu:.3e} collisions/s/core, "
          f"{ds.attrs['candidates'] / cpu:.3e} candidates/s/core")
    print("coefficient  value  std.err  CPU seconds to 1 % (extrapolated)")
    for k in TRANSPORT_NAMES:
        v, e = float(ds[k]), float(ds[k + "_err"])
        t1 = cpu * (e / (0.01 * abs(v))) ** 2 if v else float("nan")
        print(f"  {k:8s} {v:10.5g} {e:9.2g} {t1:12.3g}")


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
    ap.add_argument("--transport", action="store_true", help="also time measure_transport")
    ap.add_argument("--transport-cycles", type=int, default=2)
    ap.add_argument("--t-particles", type=int, default=20000)
    ap.add_argument("--t-runs", type=int, default=2)
    ap.add_argument("--t-mass-ratio", type=float, default=4.0)
    ap.add_argument("--t-x1", type=float, default=0.2)
    ap.add_argument("--t-alpha", type=float, default=0.8)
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
    print(f"goal >= 4e7 candidates/s/core for numba: {'met' if r_nb >= 4e7 else 'NOT met'}")
    r_adv = bench_advance(args.particles, args.seconds, args, False)
    r_tr = bench_advance(args.particles, args.seconds, args, True)
    print(f"full step (HCS mode)      : {r_adv:.3e} candidates/s/core")
    print(f"full step (transport mode): {r_tr:.3e} candidates/s/core")
    if args.transport:
        bench_transport(args)
    return r_nb, r_np


if __name__ == "__main__":
    main()
