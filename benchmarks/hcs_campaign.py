"""HCS campaign: DSMC against the HCS orders and closures of the theory (issue 9).

    python benchmarks/hcs_campaign.py run   --out campaigns/hcs        # DSMC (resumable)
    python benchmarks/hcs_campaign.py table --out campaigns/hcs        # theory columns + table

``run`` measures gamma, c1, c2, a3_1, a3_2 and zeta* with :func:`granmix.dsmc.simulate_hcs` at
d = 3, size ratio 1, x1 = 0.2 for every (mu, alpha) of ``--mass-ratios`` x ``--alphas``
(default mu = 1, 2, 4, 10; alpha = 0.5, 0.7, 0.9) and writes ``results.json`` after every
state (a restarted run skips the states already there).  ``table`` evaluates every column of
:data:`COLUMNS` with :func:`granmix.evaluate` (hcs_order, hcs_closure) and writes ``table.md``:
the values per state and, per column and quantity, the mean and worst |theory - DSMC| in units
of the DSMC standard error and (gamma, zeta*) relative.  Presentation only: every theory number
is granmix.evaluate's.  Run with ``nice -n 10`` on a shared machine.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import sys
import time
from pathlib import Path

os.environ.setdefault("OMP_NUM_THREADS", "1")

import numpy as np  # noqa: E402

MUS = (1.0, 2.0, 4.0, 10.0)
ALPHAS = (0.5, 0.7, 0.9)
X1 = 0.2
QUANTITIES = ("gamma", "c1", "c2", "a3_1", "a3_2", "zeta_star")
#: (column name, granmix.evaluate keyword arguments)
COLUMNS = [
    ("K=0", dict(hcs_order=0)),
    ("K=1 lin (GMD06)", dict(hcs_order=1, hcs_closure="linear")),
    ("K=2 lin", dict(hcs_order=2, hcs_closure="linear")),
    ("K=2 quad", dict(hcs_order=2, hcs_closure="quadratic")),
    ("K=2 full", dict(hcs_order=2, hcs_closure="full")),
    ("K=3 lin", dict(hcs_order=3, hcs_closure="linear")),
    ("K=3 quad", dict(hcs_order=3, hcs_closure="quadratic")),
    ("K=3 full", dict(hcs_order=3, hcs_closure="full")),
    ("K=4 lin", dict(hcs_order=4, hcs_closure="linear")),
    ("K=4 quad", dict(hcs_order=4, hcs_closure="quadratic")),
    ("K=4 full", dict(hcs_order=4, hcs_closure="full")),
]


def _machine():
    import numba

    cpu = "unknown"
    try:
        for ln in open("/proc/cpuinfo"):
            if ln.startswith("model name"):
                cpu = ln.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    return (f"{platform.machine()} {cpu}, {os.cpu_count()} cores, python "
            f"{platform.python_version()}, numpy {np.__version__}, numba {numba.__version__}")


def run(out: Path, mus, alphas, particles, runs, transient, duration, seed, workers):
    from granmix.dsmc import simulate_hcs

    path = out / "results.json"
    res = json.loads(path.read_text()) if path.exists() else {"rows": []}
    res.update(machine=_machine(), command="python benchmarks/hcs_campaign.py " + " ".join(sys.argv[1:]))
    done = {(r["mass_ratio"], r["alpha"]) for r in res["rows"]}
    k = 0
    for mu in mus:
        for a in alphas:
            k += 1
            if (mu, a) in done:
                continue
            t0 = time.perf_counter()
            ds = simulate_hcs(mass_ratio=mu, size_ratio=1.0, x1=X1, alpha=a, dimension=3,
                              particles=particles, runs=runs, transient=transient,
                              duration=duration, seed=seed + k, max_workers=workers)
            row = {"mass_ratio": mu, "alpha": a, "x1": X1, "wall_s": time.perf_counter() - t0,
                   "particles": particles, "runs": runs, "transient": transient,
                   "duration": duration, "seed": seed + k,
                   "runs_too_short": ds.attrs.get("runs_too_short", "")}
            for q in QUANTITIES:
                row[q] = float(ds[q])
                row[q + "_err"] = float(ds[q + "_err"])
                row[q + "_tau"] = float(ds[q + "_tau"])
            res["rows"].append(row)
            path.write_text(json.dumps(res, indent=1))
            print(f"mu={mu:g} alpha={a:g}: gamma={row['gamma']:.4f}+-{row['gamma_err']:.4f} "
                  f"c1={row['c1']:.4f}+-{row['c1_err']:.4f} c2={row['c2']:.4f}+-{row['c2_err']:.4f} "
                  f"({row['wall_s']:.0f} s)", flush=True)
    return res


def theory(rows):
    """{column: {(mu, alpha): {quantity: value, "status": text}}} from granmix.evaluate."""
    import granmix

    mus = np.array([r["mass_ratio"] for r in rows])
    als = np.array([r["alpha"] for r in rows])
    out = {}
    for name, kw in COLUMNS:
        th = granmix.evaluate(mass_ratio=mus, size_ratio=1.0, x1=X1, alpha=als, dimension=3, **kw)
        out[name] = [{**{q: float(th[q][i]) for q in QUANTITIES},
                      "status": str(th["status_text"].values[i])} for i in range(len(rows))]
    return out


def table(out: Path):
    res = json.loads((out / "results.json").read_text())
    rows = sorted(res["rows"], key=lambda r: (r["mass_ratio"], r["alpha"]))
    th = theory(rows)
    cols = [n for n, _ in COLUMNS]
    wall = sum(r["wall_s"] for r in rows)
    r0 = rows[0]
    lines = [f"Machine: {res['machine']}", f"Command: `{res['command']}`",
             f"d = 3, size ratio 1, x1 = {X1}; N = {r0['particles']} x {r0['runs']} runs, transient "
             f"{r0['transient']:g}, measurement {r0['duration']:g} (scaled time s) per state; "
             f"total wall {wall:.0f} s for {len(rows)} states.", ""]
    for q in QUANTITIES:
        lines += [f"### {q}", "", "| mu | alpha | DSMC | " + " | ".join(cols) + " |",
                  "|---|---|---|" + "---|" * len(cols)]
        for i, r in enumerate(rows):
            cells = []
            for c in cols:
                v = th[c][i][q]
                flag = "" if th[c][i]["status"] == "ok" else " (!)"
                cells.append(f"{v:.4f}{flag}")
            lines.append(f"| {r['mass_ratio']:g} | {r['alpha']:g} | {r[q]:.4f} ± {r[q + '_err']:.1g} | "
                         + " | ".join(cells) + " |")
        lines.append("")
    # summary: deviation from DSMC per column
    lines += ["### Summary: |theory - DSMC| / DSMC error (mean / worst over the states); for gamma and "
              "zeta* also the relative deviation in % (mean / worst)", "",
              "| column | " + " | ".join(QUANTITIES) + " | gamma % | zeta* % |",
              "|---|" + "---|" * (len(QUANTITIES) + 2)]
    summary = {}
    for c in cols:
        cells = []
        summary[c] = {}
        for q in QUANTITIES:
            z = np.array([abs(th[c][i][q] - r[q]) / r[q + "_err"] for i, r in enumerate(rows)])
            summary[c][q] = (float(np.mean(z)), float(np.max(z)))
            cells.append(f"{np.mean(z):.1f} / {np.max(z):.1f}")
        for q in ("gamma", "zeta_star"):
            rel = np.array([100 * abs(th[c][i][q] / r[q] - 1) for i, r in enumerate(rows)])
            summary[c][q + "_pct"] = (float(np.mean(rel)), float(np.max(rel)))
            cells.append(f"{np.mean(rel):.2f} / {np.max(rel):.2f}")
        lines.append(f"| {c} | " + " | ".join(cells) + " |")
    flagged = sorted({f"{c} at mu={rows[i]['mass_ratio']:g}, alpha={rows[i]['alpha']:g}: {th[c][i]['status']}"
                      for c in cols for i in range(len(rows)) if th[c][i]["status"] != "ok"})
    if flagged:
        lines += ["", "(!) status flags: " + "; ".join(flagged)]
    (out / "table.md").write_text("\n".join(lines) + "\n")
    (out / "theory.json").write_text(json.dumps({"columns": COLUMNS, "theory": th, "summary": summary},
                                                indent=1))
    print("\n".join(lines))


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("mode", choices=("run", "table"))
    ap.add_argument("--out", type=Path, required=True)
    ap.add_argument("--mass-ratios", type=str, default=None)
    ap.add_argument("--alphas", type=str, default=None)
    ap.add_argument("--particles", type=int, default=50000)
    ap.add_argument("--runs", type=int, default=2)
    ap.add_argument("--transient", type=float, default=40.0)
    ap.add_argument("--duration", type=float, default=120.0)
    ap.add_argument("--seed", type=int, default=909)
    ap.add_argument("--workers", type=int, default=1)
    a = ap.parse_args(argv)
    a.out.mkdir(parents=True, exist_ok=True)
    if a.mode == "run":
        mus = tuple(float(x) for x in a.mass_ratios.split(",")) if a.mass_ratios else MUS
        als = tuple(float(x) for x in a.alphas.split(",")) if a.alphas else ALPHAS
        run(a.out, mus, als, a.particles, a.runs, a.transient, a.duration, a.seed, a.workers)
    else:
        table(a.out)


if __name__ == "__main__":
    main()
