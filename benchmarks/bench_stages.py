"""Where the time of one point goes: the stages of the GMD06 kernel, chained one more at a time.

Each row is a compiled loop (the kernel's numba options) over the same random state points
that runs the chain of ``granmix.kernel._point_gmd06`` up to that stage and accumulates one of
its results (so that nothing is optimised away); the increment of a row over the previous one
is the cost of its stage in the chain (stages overlap little: the chain is a dependent
sequence).  The chain rows compute the temperature ratio point by point; the last row is the
batch loop of ``evaluate`` (``kernel.evaluate_batch_gmd06``), which computes the Maxwellian
roots of 32 points at once in vector instructions, writing the 41 outputs.  Points as in
``bench_evaluate.py`` (mu in [1e-3, 1e3], omega in [0.1, 10] log-uniform, x1 in [1e-4,
1-1e-4], alpha_ij in [0.05, 1]) or, with ``--mild``, mu in [0.1, 10], omega in [0.5, 2], x1
in [0.05, 0.95], alpha_ij in [0.5, 1].  Best of ``--repeat``.

    python benchmarks/bench_stages.py [--points 200000] [--repeat 7] [--mild] [--dimension 3]

When you have edited a stage module, delete the numba cache first
(``find src -name '*.nb[ic]' -delete``): numba does not notice edits to functions inlined
from other files.
"""

from __future__ import annotations

import argparse
import datetime
import os
import platform
import sys
import time

import numba
import numpy as np

import granmix
from granmix import inputs
from granmix import kernel as K
from granmix.inputs import Units
from granmix.theory.kernel import gmd06_hcs_stage, gmd06_transport, hcs_flags
from granmix.theory.parameters import mixture

sys.path.insert(0, os.path.dirname(__file__))
from bench_evaluate import random_points  # noqa: E402

LEVELS = (
    "mixture parameters",
    "HCS: temperature ratio, cumulants, x1-derivatives",
    "HCS flags (negative part of the distribution)",
    "transport closed forms (collision frequencies, mass flux, heat flux, viscosity)",
    "reduced, dimensional, analyses (Onsager, k_perp_c, k_par_c), outputs, status",
)


@numba.njit(error_model="numpy", fastmath={"contract", "arcp", "reassoc", "nsz"})
def _chain(cols, level, hcs_order, d, acc):
    s = 0.0
    out = np.empty(len(K.OUTPUTS))
    for i in range(cols[0].shape[0]):
        m = mixture(cols[0][i], cols[1][i], cols[2][i], cols[3][i], cols[4][i], cols[5][i], d)
        if level == 0:
            s += m.mu12 + m.s11 + m.s22 + m.x2
            continue
        h, status = gmd06_hcs_stage(m, d, hcs_order, False)
        if level == 1:
            s += h.gamma + h.dgamma
            continue
        status |= hcs_flags(h, d, hcs_order)
        if level == 2:
            s += status
            continue
        _, t, s_tr = gmd06_transport(m, h, d)
        if level == 3:
            s += t.D_star + t.lambda_k + t.eta_k
            continue
        s += K._finish(m, Units(1.0, 1.0, 1.0, 1.0), h, t, status | s_tr, d, out) + out[0]
    acc[0] = s


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--points", type=int, default=200_000)
    ap.add_argument("--repeat", type=int, default=7)
    ap.add_argument("--mild", action="store_true", help="the milder domain of docs/performance.md")
    ap.add_argument("--dimension", type=int, default=3, choices=(2, 3))
    args = ap.parse_args()
    print(f"date: {datetime.date.today()}; command: python {' '.join(sys.argv)}")
    print(f"machine: {platform.processor() or platform.machine()}, {os.cpu_count()} cores, load average "
          f"{', '.join(f'{x:.2f}' for x in os.getloadavg())}; numba {numba.__version__}, "
          f"granmix {granmix.__version__}; best of {args.repeat}")
    if args.mild:
        rng = np.random.default_rng(0)
        n = args.points
        pts = dict(mass_ratio=10 ** rng.uniform(-1, 1, n), size_ratio=10 ** rng.uniform(np.log10(0.5), np.log10(2), n),
                   x1=rng.uniform(0.05, 0.95, n), alpha11=rng.uniform(0.5, 1, n), alpha22=rng.uniform(0.5, 1, n),
                   alpha12=rng.uniform(0.5, 1, n))
    else:
        pts = random_points(args.points)
    cols = inputs.prepare({**pts, "m2": 1.0, "sigma2": 1.0, "n": 1.0, "T": 1.0}).columns()
    small = tuple(c[:10] for c in cols)
    acc = np.zeros(1)
    d = float(args.dimension)
    print(f"\n{'stage (chained)':82s} {'Maxwellian':>12s} {'cumulants':>12s}   (µs per point, cumulative / increment)")
    prev = [0.0, 0.0]
    for level, label in enumerate(LEVELS):
        row = []
        for j, hcs_order in enumerate((0, 1)):
            _chain(small, level, hcs_order, d, acc)
            best = np.inf
            for _ in range(args.repeat):
                t0 = time.perf_counter()
                _chain(cols, level, hcs_order, d, acc)
                best = min(best, time.perf_counter() - t0)
            us = best / args.points * 1e6
            row.append(f"{us:5.3f}/{us - prev[j]:+.3f}")
            prev[j] = us
        print(f"{label:82s} {row[0]:>12s} {row[1]:>12s}")
    # the batch loop of evaluate: the same chain with the Maxwellian roots of 32 points at once
    n = args.points
    valid = np.ones(n, dtype=bool)
    out = np.empty((n, len(K.OUTPUTS)))
    status = np.empty(n, dtype=np.int64)
    row = []
    for hcs_order in (0, 1):
        K.evaluate_batch_gmd06(small, valid[:10], d, hcs_order, False, out[:10], status[:10])
        best = np.inf
        for _ in range(args.repeat):
            t0 = time.perf_counter()
            K.evaluate_batch_gmd06(cols, valid, d, hcs_order, False, out, status)
            best = min(best, time.perf_counter() - t0)
        row.append(f"{best / n * 1e6:5.3f}")
    print(f"{'batch loop of evaluate (kernel.evaluate_batch_gmd06: Maxwellian roots in blocks of 32)':82s} "
          f"{row[0]:>12s} {row[1]:>12s}")


if __name__ == "__main__":
    main()
