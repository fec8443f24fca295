"""Throughput of granmix.evaluate against a straightforward scalar evaluation.

Run:  python benchmarks/bench_evaluate.py [--points 1000000] [--baseline-points 2000]

* granmix.evaluate on N random state points over the ranges of issue 2
  (mu in [1e-3, 1e3] log-uniform, omega in [0.1, 10] log-uniform, x1 in [1e-4, 1-1e-4],
  alpha_ij in [0.05, 1]), full output set, single thread;
* baseline: the same formulas (granmix's own physics functions) called one point at a time
  from Python, with scipy.optimize.brentq for the temperature ratio and complex-step
  implicit differentiation for the x1-derivatives -- what a careful user would write
  without the compiled kernel -- on a random subset.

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
from granmix.theory.collision import (
    heat_frequency_cross,
    heat_frequency_self,
    heat_mass_coupling,
    mass_collision_frequency,
    viscosity_frequency_cross,
    viscosity_frequency_self,
)
from granmix.theory.hcs import cumulants_for_gamma, partial_cooling_rates, species_temperature_ratios, theta_parameters
from granmix.theory.parameters import mass_fractions, size_factors
from granmix.theory.transport import (
    heat_flux_combination,
    heat_flux_solve,
    heat_flux_sources,
    mutual_diffusion_reduced,
    pressure_diffusion_reduced,
    shear_viscosity_reduced,
    thermal_diffusion_reduced,
)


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
    """One state point with plain Python + scipy (the baseline)."""

    def hcs(g, x):
        c1, c2 = cumulants_for_gamma(g, x, mu, om, a11, a22, a12, d) if cum else (0.0 * g, 0.0 * g)
        z1, z2 = partial_cooling_rates(g, x, mu, om, a11, a22, a12, c1, c2, d)
        return z1, z2, c1, c2

    def f(s):
        z1, z2, _, _ = hcs(math.exp(s), x1)
        return float(z1 - z2)

    lo, hi = -1.0, 1.0
    while f(lo) > 0:
        lo *= 2
    while f(hi) < 0:
        hi *= 2
    g = math.exp(brentq(f, lo, hi, xtol=1e-14))
    h = 1e-30
    fz = lambda gg, xx: (lambda r: r[0] - r[1])(hcs(gg, xx))
    dg = -(fz(complex(g, 0), complex(x1, h)).imag / h) / (fz(complex(g, h), complex(x1, 0)).imag / h)
    gc, xc = complex(g, h * dg), complex(x1, h)
    z1c, _, c1c, c2c = hcs(gc, xc)
    g1c, g2c = species_temperature_ratios(gc, xc)
    zeta, dzeta = z1c.real, z1c.imag / h
    g1, g2, dg1, dg2 = g1c.real, g2c.real, g1c.imag / h, g2c.imag / h
    c1, c2 = float(np.real(c1c)), float(np.real(c2c))
    dc1 = (xc * g1c * g1c * c1c).imag / h
    dc2 = ((1 - xc) * g2c * g2c * c2c).imag / h
    x2 = 1 - x1
    mu12, mu21 = mass_fractions(mu)
    s11, s22 = size_factors(om, d)
    t1, t2 = theta_parameters(g1, g2, mu12, mu21)
    nu = mass_collision_frequency(x1, mu12, mu21, a12, t1, t2, c1, c2, d)
    dps = pressure_diffusion_reduced(x1, g1, mu, zeta, nu)
    dprs = thermal_diffusion_reduced(zeta, nu, dps)
    ds = mutual_diffusion_reduced(g1 + x1 * dg1, dzeta, zeta, nu, dps)
    n11 = heat_frequency_self(x1, x2, s11, t1, t2, a11, a12, mu21, c1, c2, d)
    n22 = heat_frequency_self(x2, x1, s22, t2, t1, a22, a12, mu12, c2, c1, d)
    n12 = heat_frequency_cross(x2, mu12, mu21, a12, t1, t2, c1, d)
    n21 = heat_frequency_cross(x1, mu21, mu12, a12, t2, t1, c2, d)
    tau12 = heat_mass_coupling(x1, x2, s11, mu12, mu21, a11, a12, t1, t2, c1, c2, d)
    tau21 = heat_mass_coupling(x2, x1, s22, mu21, mu12, a22, a12, t2, t1, c2, c1, d)
    Y = heat_flux_sources(x1, g1, g2, zeta, tau12, tau21, ds, dps, dprs, dg1, dg2, c1, c2, dc1, dc2)
    X = heat_flux_solve(n11, n12, n21, n22, zeta, dzeta, *Y)
    k = [heat_flux_combination(x1, g1, g2, mu12, mu21, X[2 * i], X[2 * i + 1], m, d)
         for i, m in enumerate((ds, dps, dprs))]
    l11 = viscosity_frequency_self(x1, x2, s11, t1, t2, a11, a12, mu21, c1, c2, d)
    l22 = viscosity_frequency_self(x2, x1, s22, t2, t1, a22, a12, mu12, c2, c1, d)
    l12 = viscosity_frequency_cross(x2, mu12, mu21, a12, t1, t2, c1, d)
    l21 = viscosity_frequency_cross(x1, mu21, mu12, a12, t2, t1, c2, d)
    eta = shear_viscosity_reduced(x1, g1, g2, zeta, l11, l12, l21, l22)
    return g, zeta, ds, dps, dprs, k, eta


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
