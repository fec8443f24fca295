"""Heavy-tracer diffusion (mu = m1/m2 = 10) by DSMC: how much each run-length fix changes D.

    python benchmarks/heavy_tracer.py --out campaigns/heavy_tracer [--alphas 0.5,0.7,0.9]

For every alpha the tracer diffusion coefficient is measured with

1. the old defaults (transient 10, tracers started at the bath temperature, segment length
   from the a-priori estimate of the relaxation time, MSD fit from min(8 tau, S/2));
2. + segments of 20 measured VACF integral times (pilot run), fit from 8 tau;
3. + transient of 10 measured autocorrelation times of the tracer temperature ratio;
4. + tracers started at the theory's (GMD06) temperature ratio, passed as a number (the default
   of the first campaign; the default is now start_gamma="pilot", the pilot run's own value);

and compared with the theory columns of granmix.dsmc.cli.THEORY_COLUMNS at x1 = 1e-6.  The
HCS error bars of gamma (x1 = 0.2) from measured correlation times are compared with the plain
block errors of the old campaign (blocks of 6 units of s).  Writes heavy_tracer.json and
heavy_tracer.md.  Run with ``nice -n 10``.
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

from granmix.dsmc import measure_tracer_diffusion, simulate_hcs
from granmix.dsmc.cli import THEORY_COLUMNS, TRACER_X1, _theory
from granmix.dsmc.experiments import _default_segment_length
from granmix.dsmc._params import validate_mixture

CONFIGS = {
    "1 old defaults": dict(pilot=False, transient=10.0, start_gamma=None, segment_length="old"),
    "2 + segments 20 tau_v": dict(transient=10.0, start_gamma=None),
    "3 + transient 10 tau_g": dict(start_gamma=None),
    "4 + start at theory gamma (new defaults)": dict(start_gamma="GMD06"),
}


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", type=Path, required=True)
    ap.add_argument("--alphas", default="0.5,0.7,0.9")
    ap.add_argument("--mass-ratio", type=float, default=10.0)
    ap.add_argument("--particles", type=int, default=10000)
    ap.add_argument("--runs", type=int, default=2)
    ap.add_argument("--segments", type=int, default=6)
    ap.add_argument("--seed", type=int, default=7)
    a = ap.parse_args(argv)
    a.out.mkdir(parents=True, exist_ok=True)
    path = a.out / "heavy_tracer.json"
    res = json.loads(path.read_text()) if path.exists() else {"rows": [], "hcs": []}
    res["command"] = " ".join(sys.argv)
    mu = a.mass_ratio
    for alpha in (float(x) for x in a.alphas.split(",")):
        th = {n: _theory(mass_ratio=mu, size_ratio=1.0, x1=TRACER_X1, alpha11=alpha,
                         alpha22=alpha, alpha12=alpha, dimension=3, **kw)
              for n, kw in THEORY_COLUMNS}
        th = {n: ({k: v.get(k) for k in ("D", "gamma")} if isinstance(v, dict) else None)
              for n, v in th.items()}
        p = validate_mixture(mu, 1.0, 0.5, 1.0, alpha, alpha, 3, tracer=True)
        for k, (name, cfg) in enumerate(CONFIGS.items()):
            if any(r["alpha"] == alpha and r["config"] == name for r in res["rows"]):
                continue
            kw = dict(cfg)
            if kw.get("start_gamma") == "GMD06":       # the theory's value, passed as a number
                kw["start_gamma"] = th["GMD06 (K=1)"]["gamma"]
            if kw.get("segment_length") == "old":
                kw["segment_length"] = _default_segment_length(p)
            t0 = time.perf_counter()
            ds = measure_tracer_diffusion(mass_ratio=mu, size_ratio=1.0, alpha=alpha, particles=a.particles,
                                          runs=a.runs, segments=a.segments,
                                          seed=a.seed + 10 * k, max_workers=1, **kw)
            row = {"alpha": alpha, "config": name, "wall_s": time.perf_counter() - t0,
                   "theory": th}
            for q in ("D", "D_gk", "D_late", "D_gk_half", "gamma", "zeta_star"):
                row[q] = float(ds[q])
                row[q + "_err"] = float(ds[q + "_err"])
            row["attrs"] = {q: (v.item() if hasattr(v, "item") else v)
                            for q, v in ds.attrs.items()}
            res["rows"].append(row)
            path.write_text(json.dumps(res, indent=1))
            print(f"alpha={alpha} {name}: D={row['D']:.4g}+-{row['D_err']:.2g} "
                  f"({row['wall_s']:.0f} s)", flush=True)
        if not any(h["alpha"] == alpha for h in res["hcs"]):
            hc = simulate_hcs(mass_ratio=mu, size_ratio=1.0, x1=0.2, alpha=alpha, particles=a.particles,
                              runs=a.runs, transient=20.0, duration=60.0, seed=a.seed,
                              max_workers=1)
            res["hcs"].append({"alpha": alpha, "gamma": float(hc.gamma),
                               "gamma_err": float(hc.gamma_err),
                               "gamma_err_blocks": float(hc.gamma_err_blocks),
                               "gamma_tau": float(hc.gamma_tau)})
            path.write_text(json.dumps(res, indent=1))
    _table(a.out, res)


def _table(out, res):
    cols = [n for n, _ in THEORY_COLUMNS]
    lines = [f"Command: `{res['command']}`", "",
             "| alpha | configuration | D (MSD) | D (GK) | D_late | gamma | S | fit start | "
             "transient | " + " | ".join(f"D/{c}" for c in cols) + " |",
             "|---|---|---|---|---|---|---|---|---|" + "---|" * len(cols)]
    for r in sorted(res["rows"], key=lambda r: (r["alpha"], r["config"])):
        a = r["attrs"]
        ratios = []
        for c in cols:
            t = (r["theory"].get(c) or {}).get("D")
            ratios.append(f"{r['D'] / t:.3f}" if t else "n/a")
        lines.append(f"| {r['alpha']:g} | {r['config']} | {r['D']:.4g} ± {r['D_err']:.2g} | "
                     f"{r['D_gk']:.4g} ± {r['D_gk_err']:.2g} | {r['D_late']:.4g} ± "
                     f"{r['D_late_err']:.2g} | {r['gamma']:.4g} ± {r['gamma_err']:.2g} | "
                     f"{a['segment_length']:.0f} | {a['fit_start']:.0f} | {a['transient']:.0f} | "
                     + " | ".join(ratios) + " |")
    lines += ["", "| alpha | " + " | ".join(f"gamma {c}" for c in cols) + " |",
              "|---|" + "---|" * len(cols)]
    for alpha in sorted({r["alpha"] for r in res["rows"]}):
        th = next(r["theory"] for r in res["rows"] if r["alpha"] == alpha)
        lines.append(f"| {alpha:g} | " + " | ".join(
            f"{(th.get(c) or {}).get('gamma', float('nan')):.4g}" for c in cols) + " |")
    lines += ["", "| alpha | HCS x1 = 0.2: gamma | error (measured tau) | plain block error | "
              "tau_gamma |", "|---|---|---|---|---|"]
    for h in res["hcs"]:
        lines.append(f"| {h['alpha']:g} | {h['gamma']:.5g} | {h['gamma_err']:.2g} | "
                     f"{h['gamma_err_blocks']:.2g} | {h['gamma_tau']:.2f} |")
    (out / "heavy_tracer.md").write_text("\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
