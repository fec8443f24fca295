"""Generate the high-precision reference tables in tests/reference/ (scipy.special style).

Two tables of state points drawn over the whole domain granmix claims
(mu in [1e-3, 1e3] and omega in [0.1, 10] log-uniform; x1 in (0, 1), half uniform in
[0.001, 0.999], half logit-uniform down to 1e-3 / 1 - 1e-3; each alpha_ij uniform in
[0.05, 1], a few rows elastic or nearly so; m2, sigma2, n, T in [0.5, 2]):

``tests/reference/chapman_enskog_table.csv``
    d = 2 and 3, with and without the HCS cumulants, from the first-principles
    Chapman-Enskog derivation ``tools/derive/chapman_enskog.py`` at 40 significant digits
    (collision integrals of tools/derive from the sympy engine, exact Gaussian moments,
    the HCS root and linear solves in mpmath, x1-derivatives by a 4th-order stencil with
    h = 1e-7: truncation ~1e-28).  The values are rounded once, to float64.
``tests/reference/gmd06_appendix_table.csv``
    d = 3 without cumulants (GMD06 Appendix A), from the mpmath transcription of the
    paper as printed (with erratum E1), ``tests/reference/seed_appendix.py``, 40 digits.

What the references are independent of: neither imports granmix (nor do they share
code with it or with each other); the second depends on nothing but the paper's printed
formulas.  What they are not independent of: both implement the same approximation
scheme as granmix (first-Sonine mass flux and viscosity, second-Sonine heat flux with
first-Sonine mass parts, cumulants linear), so they test the implementation, not the
accuracy of the truncated Sonine solution (see docs/theory.md for that); the first was
written in this project by the same team that wrote granmix, from the GD02 equations,
and shares the reading of those equations (the GMD06 table checks it independently at
d = 3, c = 0).  kappa, kappa_T and L_p are formed from the tabulated D, D', D'', L,
lambda with GMD06 (2.18)-(2.20) (with (d+2)/2 in place of 5/2 in (2.19)), at 40 digits.

Usage (from the repository root; about 15 minutes on one core):

    python tools/make_reference_tables.py                      # both tables, default size
    python tools/make_reference_tables.py --points 60 --seed 2026
"""

from __future__ import annotations

import argparse
import csv
import math
import platform
import random
import sys
import time
from pathlib import Path

import mpmath as mp

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tools"))
sys.path.insert(0, str(ROOT / "tests"))

INPUTS = ("mass_ratio", "size_ratio", "x1", "alpha11", "alpha22", "alpha12", "m2", "sigma2", "n", "T")
CE_OUTPUTS = ("gamma", "gamma1", "gamma2", "zeta_star", "nu_star", "c1", "c2", "dzeta_dx1", "dgamma_dx1",
              "D_star", "Dp_star", "Dprime_star", "D", "Dp", "Dprime", "Dpp", "L", "lambda", "eta",
              "kappa", "kappa_T", "L_p")
GMD06_OUTPUTS = ("gamma", "gamma1", "gamma2", "zeta_star", "nu_star", "dzeta_dx1", "D_star", "Dp_star",
                 "Dprime_star", "D", "Dp", "Dprime", "Dpp", "L", "lambda", "eta", "kappa", "kappa_T", "L_p",
                 "eta_star", "Dpp_star", "L_star", "lambda_star", "Lp_star")
CE_TABLE = ROOT / "tests" / "reference" / "chapman_enskog_table.csv"
GMD06_TABLE = ROOT / "tests" / "reference" / "gmd06_appendix_table.csv"


def sample_points(n: int, rng: random.Random, elastic: bool = True) -> list[dict]:
    """n state points over the claimed domain (see the module docstring).

    ``elastic=False`` replaces the exactly elastic rows by alpha_ij = 1 - 1e-6 (at alpha = 1
    the derivation's residual check of the species-2 mass equations divides by the size of
    the grad-T equation's terms, all exactly zero there).
    """
    pts = []
    for k in range(n):
        x1 = (rng.uniform(0.001, 0.999) if k % 2 == 0
              else 1 / (1 + math.exp(-rng.uniform(-math.log(999), math.log(999)))))
        a = [rng.uniform(0.05, 1.0) for _ in range(3)]
        if k % 25 == 7:
            a = [1.0, 1.0, 1.0] if elastic else [1 - 1e-6] * 3  # elastic
        elif k % 25 == 13:
            a = [1 - 1e-4 * rng.uniform(0.3, 1) for _ in range(3)]  # nearly elastic
        pts.append(dict(mass_ratio=10 ** rng.uniform(-3, 3), size_ratio=10 ** rng.uniform(-1, 1), x1=x1,
                        alpha11=a[0], alpha22=a[1], alpha12=a[2], m2=rng.uniform(0.5, 2),
                        sigma2=rng.uniform(0.5, 2), n=rng.uniform(0.5, 2), T=rng.uniform(0.5, 2)))
    return pts


def derived(out: dict, p: dict, dim: int) -> None:
    """kappa, kappa_T, L_p from GMD06 (2.18)-(2.20) (enthalpy factor (d+2)/2 in d dimensions)."""
    f = mp.mpf
    m2, n, T = f(p["m2"]), f(p["n"]), f(p["T"])
    m1, x1 = f(p["mass_ratio"]) * m2, f(p["x1"])
    rho = n * (x1 * m1 + (1 - x1) * m2)
    D, Dp, Dpr, Dpp, L, lam = (out[k] for k in ("D", "Dp", "Dprime", "Dpp", "L", "lambda"))
    out["kappa"] = lam - rho**2 * T**2 / (m1 * m2 * n * T) * Dpp * Dpr / D
    out["kappa_T"] = T * Dpp / D - f(dim + 2) / 2 * n / rho * (m2 - m1)
    out["L_p"] = L - rho**2 * T / (n**2 * m1 * m2) * Dpp * Dp / D


def chapman_enskog_row(p: dict, dim: int, cumulants: bool) -> dict:
    from derive import chapman_enskog as ce

    mix = ce.Mixture(p["mass_ratio"], p["size_ratio"], p["x1"], p["alpha11"], p["alpha22"], p["alpha12"],
                     dim=dim, m2=p["m2"], sigma2=p["sigma2"], n=p["n"], T=p["T"], cumulants=cumulants)
    sol = mix.solve()
    red = sol["reduced"]
    out = {k: sol[k] for k in ("gamma", "gamma1", "gamma2", "zeta_star", "c1", "c2", "dgamma_dx1", "D", "Dp",
                               "Dprime", "Dpp", "L", "lambda", "eta")}
    out["dzeta_dx1"] = red["dzeta_star"]
    for k in ("D_star", "Dp_star", "Dprime_star", "nu_star"):
        out[k] = red[k]
    derived(out, p, dim)
    return out


def gmd06_row(p: dict) -> dict:
    from reference.seed_appendix import coefficients

    ref = coefficients(p["mass_ratio"], p["size_ratio"], p["x1"], p["alpha11"], p["alpha22"], p["alpha12"],
                       m2=p["m2"], sigma2=p["sigma2"], n=p["n"], T=p["T"])
    out = {k: ref[k] for k in GMD06_OUTPUTS}
    derived(out, p, 3)  # the same definitions as the Chapman-Enskog table (seed_appendix: identical at d = 3)
    return out


def fmt(v) -> str:
    x = float(v)
    return repr(x) if math.isfinite(x) else "nan"


def write(path: Path, header: list[str], rows: list[list[str]], provenance: list[str]) -> None:
    with open(path, "w", newline="") as fh:
        for line in provenance:
            fh.write(f"# {line}\n")
        w = csv.writer(fh, lineterminator="\n")
        w.writerow(header)
        w.writerows(rows)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--points", type=int, default=200, help="points per (dimension, cumulants) case")
    ap.add_argument("--seed", type=int, default=2026)
    ap.add_argument("--only", choices=("chapman-enskog", "gmd06"), default=None)
    args = ap.parse_args(argv)
    import sympy

    mp.mp.dps = 40
    t0 = time.time()
    common = [f"generated by: python tools/make_reference_tables.py --points {args.points} --seed {args.seed}",
              f"mpmath {mp.__version__}, sympy {sympy.__version__}, Python {platform.python_version()}; 40 digits, "
              "rounded once to float64 (repr)",
              "reference values (not regression values): see the generator's docstring for what they are and "
              "are not independent of"]
    if args.only in (None, "chapman-enskog"):
        rows, failed = [], 0
        for case, (dim, cum) in enumerate(((3, True), (3, False), (2, True), (2, False))):
            rng = random.Random(args.seed + case)
            for p in sample_points(args.points, rng, elastic=False):
                try:
                    out = chapman_enskog_row(p, dim, cum)
                except Exception as exc:  # no HCS root found etc.: recorded, not hidden
                    failed += 1
                    print(f"skipped d={dim} cumulants={cum} {p}: {type(exc).__name__}: {exc}", file=sys.stderr)
                    continue
                rows.append([str(dim), str(int(cum))] + [repr(float(p[k])) for k in INPUTS]
                            + [fmt(out[k]) for k in CE_OUTPUTS])
            print(f"chapman-enskog d={dim} cumulants={cum}: done ({time.time() - t0:.0f} s)", file=sys.stderr)
        write(CE_TABLE, ["dimension", "cumulants"] + list(INPUTS) + list(CE_OUTPUTS), rows,
              ["granmix reference table: first-principles Chapman-Enskog derivation, tools/derive/chapman_enskog.py",
               *common, f"{len(rows)} rows; {failed} sampled points skipped (no solution of the derivation)"])
    if args.only in (None, "gmd06"):
        rows = []
        rng = random.Random(args.seed + 100)
        for p in sample_points(2 * args.points, rng):
            out = gmd06_row(p)
            rows.append([repr(float(p[k])) for k in INPUTS] + [fmt(out[k]) for k in GMD06_OUTPUTS])
        write(GMD06_TABLE, list(INPUTS) + list(GMD06_OUTPUTS), rows,
              ["granmix reference table: mpmath transcription of GMD06 Appendix A as printed (erratum E1), "
               "d = 3, no cumulants, tests/reference/seed_appendix.py", *common, f"{len(rows)} rows"])
        print(f"gmd06: done ({time.time() - t0:.0f} s)", file=sys.stderr)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
