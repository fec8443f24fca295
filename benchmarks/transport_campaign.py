"""Campaigns of the DSMC Chapman–Enskog transport measurement (granmix.dsmc.measure_transport).

    python benchmarks/transport_campaign.py elastic   --out campaigns/elastic
    python benchmarks/transport_campaign.py inelastic --out campaigns/inelastic
    python benchmarks/transport_campaign.py table     --out campaigns/inelastic   # re-plot only

``elastic``: the acceptance test of the method, elastic hard spheres (d = 3) against converged
Chapman–Enskog values: the one-component/isotopic gas (classical converged ratios,
tests/reference/classical_hard_spheres.py) and the GMD06 mixture mu = 4, x1 = 0.2 (KineticGas
table, tests/reference/kineticgas_hard_spheres.csv, highest order).

``inelastic``: GMD06's Fig. 1-6 states (mu = 0.5, 1, 2, 4; omega = 1; x1 = 0.2; alpha = 0.5, 0.7,
0.9) against the theory columns :data:`TABLE_COLUMNS` (GMD06, Sonine N = 4 and 6, HCS K = 0
and 4, both high orders; all from granmix.evaluate, recomputed by ``table``); writes
results.json, table.md and transport_dsmc_vs_theory.png.  The elastic table also compares with
granmix.evaluate at Sonine order 8 (converged Chapman-Enskog).

Every run is reproducible from its seed; the machine, command, CPU times and collision counts
are written to the output.  Run with ``nice -n 10`` on a shared machine.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import platform
import sys
import time
from pathlib import Path

os.environ.setdefault("OMP_NUM_THREADS", "1")

import numpy as np  # noqa: E402

from granmix.dsmc.cli import THEORY_COLUMNS, _theory, theory_columns  # noqa: E402
from granmix.dsmc.transport import TRANSPORT_NAMES, measure_transport  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tests"))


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


def _record(ds, extra=None):
    row = {k: float(ds[k]) for k in TRANSPORT_NAMES}
    row.update({k + "_err": float(ds[k + "_err"]) for k in TRANSPORT_NAMES})
    row.update({k + "_err_hcs": float(ds[k + "_err_hcs"]) for k in TRANSPORT_NAMES})
    row.update({k + "_cutoff_check": float(ds[k + "_cutoff_check"]) for k in TRANSPORT_NAMES})
    if "D_amp" in ds:
        row.update({k + "_amp": float(ds[k + "_amp"]) for k in TRANSPORT_NAMES})
        row.update({k + "_amp_half": float(ds[k + "_amp_half"]) for k in TRANSPORT_NAMES})
    if "D_shape_check" in ds:
        row.update({k + "_shape_check": float(ds[k + "_shape_check"]) for k in TRANSPORT_NAMES})
    for k in ("gamma", "zeta_star", "dzeta_dx1", "dgamma_dx1", "a2_1", "a2_2", "a3_1", "a3_2"):
        if k in ds:
            row[k] = float(ds[k])
            if k + "_err" in ds:
                row[k + "_err"] = float(ds[k + "_err"])
    if "correction" in ds:
        row["corrections"] = {str(t): {k: float(ds["correction"].sel(coefficient=k,
                                                                       correction_type=t))
                                       for k in TRANSPORT_NAMES}
                              for t in ds.correction_type.values}
    row["attrs"] = {k: (v.item() if hasattr(v, "item") else v) for k, v in ds.attrs.items()}
    if extra:
        row.update(extra)
    return row


# ----------------------------------------------------------------------------- elastic
def elastic_references():
    """Converged elastic hard-sphere values in granmix units (m2 = sigma2 = n = T = 1)."""
    from reference import classical_hard_spheres as C
    from reference import kineticgas as KG

    D1 = 3.0 / (8.0 * math.sqrt(math.pi))
    eta1 = 5.0 / (16.0 * math.sqrt(math.pi))
    lam1 = 75.0 / (64.0 * math.sqrt(math.pi))
    one = {"D": C.SELF_DIFFUSION_CONVERGED_RATIO_ISSUE * D1, "eta": C.ETA_CONVERGED_RATIO * eta1,
           "lambda": C.LAMBDA_CONVERGED_RATIO * lam1, "kappa": C.LAMBDA_CONVERGED_RATIO * lam1,
           "Dp": 0.0, "Dprime": 0.0, "Dpp": 0.0, "L": 0.0, "kappa_T": 0.0, "L_p": 0.0}
    tab = KG.load()
    rows = KG.select(tab, set="gmd06", mass_ratio=4.0, size_ratio=1.0, x1=0.2)
    mix = {}
    for k in TRANSPORT_NAMES:
        if k == "L_p":
            mix[k] = 0.0
            continue
        vals = rows[k]
        ok = np.isfinite(vals)
        mix[k] = float(vals[ok][np.argmax(rows["N"][ok])])
    return {
        "one_component": dict(state=dict(mass_ratio=1.0, size_ratio=1.0, x1=0.5), values=one,
                              source="classical converged ratios (tests/reference/"
                                     "classical_hard_spheres.py): D 1.01896, eta 1.016034, "
                                     "lambda 1.025218 times the first approximations"),
        "mixture_mu4": dict(state=dict(mass_ratio=4.0, size_ratio=1.0, x1=0.2), values=mix,
                            source="KineticGas (pykingas 2.0.0) table tests/reference/"
                                   "kineticgas_hard_spheres.csv, set gmd06, highest order "
                                   "(N = 6; eta N = 5)"),
    }


def run_elastic(out: Path, particles, runs, cycles, seed, workers, cases=None):
    refs = elastic_references()
    path = out / "elastic.json"
    res = json.loads(path.read_text()) if path.exists() else {"cases": {}}
    res.update(machine=_machine(), command=" ".join(sys.argv))
    for k, (name, ref) in enumerate(refs.items()):
        if cases is not None and name not in cases:
            continue
        t0 = time.perf_counter()
        ds = measure_transport(alpha=1.0, particles=particles, runs=runs, cycles=cycles,
                               seed=seed + k, main_repeat=1, max_workers=workers,
                               **ref["state"])
        row = _record(ds, {"wall_s": time.perf_counter() - t0, "reference": ref["values"],
                           "reference_source": ref["source"], "state": ref["state"]})
        res["cases"][name] = row
        (out / "elastic.json").write_text(json.dumps(res, indent=1))
        print(f"{name}: done in {row['wall_s']:.0f} s", flush=True)
    _elastic_table(out, res)
    return res


def _elastic_table(out, res):
    lines = [f"Machine: {res['machine']}", f"Command: `{res['command']}`", ""]
    for name, row in res["cases"].items():
        a = row["attrs"]
        s8 = _theory(mass_ratio=a["mass_ratio"], size_ratio=a["size_ratio"], x1=a["x1"], alpha=1.0,
                     dimension=a["dimension"], sonine_order=8)
        lines += [f"### {name}: mu = {a['mass_ratio']:g}, x1 = {a['x1']:g}, alpha = 1 "
                  f"(reference: {row['reference_source']})", "",
                  f"N = {a['particles']} x {a['runs']} runs x {a['cycles']} cycles; "
                  f"{a['collisions']:.3g} collisions, CPU {a['cpu_time_s']:.0f} s, "
                  f"wall {row['wall_s']:.0f} s", "",
                  "| coefficient | DSMC | rel. err | Sonine N=8 (granmix.evaluate) | DSMC/N8 - 1 | "
                  "(DSMC - N8)/err | reference | (DSMC - ref)/err |",
                  "|---|---|---|---|---|---|---|---|"]
        for k in TRANSPORT_NAMES:
            v, e, r = row[k], row[k + "_err"], row["reference"][k]
            t = s8[k] if abs(s8[k]) > 1e-12 * (abs(v) + e) else 0.0
            rel = f"{v / t - 1:+.4f}" if t else "-"
            rerr = f"{e / abs(t):.4f}" if t else f"(abs {e:.2g})"
            lines.append(f"| {k} | {v:.5g} ± {e:.2g} | {rerr} | {t:.6g} | {rel} | {(v - t) / e:+.2f} | "
                         f"{r:.6g} | {(v - r) / e:+.2f} |")
        lines.append("")
    (out / "elastic.md").write_text("\n".join(lines) + "\n")


# --------------------------------------------------------------------------- inelastic
MUS = (0.5, 1.0, 2.0, 4.0)
ALPHAS = (0.5, 0.7, 0.9)


def run_inelastic(out: Path, particles, runs, cycles, seed, workers, mus=MUS, alphas=ALPHAS):
    path = out / "results.json"
    res = json.loads(path.read_text()) if path.exists() else {"rows": []}
    res.update(machine=_machine(), command=" ".join(sys.argv))
    done = {(r["mass_ratio"], r["alpha"]) for r in res["rows"]}
    k = 0
    for mu in mus:
        for a in alphas:
            k += 1
            if (mu, a) in done:
                continue
            t0 = time.perf_counter()
            ds = measure_transport(mass_ratio=mu, size_ratio=1.0, x1=0.2, alpha=a, particles=particles,
                                   runs=runs, cycles=cycles, seed=seed + 100 * k,
                                   max_workers=workers)
            theory = {name: _theory(mass_ratio=mu, size_ratio=1.0, x1=0.2, alpha11=a,
                                    alpha22=a, alpha12=a, dimension=3, **kw)
                      for name, kw in THEORY_COLUMNS}
            theory = {n: ({q: v.get(q) for q in TRANSPORT_NAMES + ("gamma", "zeta_star")}
                          if isinstance(v, dict) else None) for n, v in theory.items()}
            row = _record(ds, {"mass_ratio": mu, "alpha": a, "x1": 0.2, "theory": theory,
                               "wall_s": time.perf_counter() - t0})
            res["rows"].append(row)
            path.write_text(json.dumps(res, indent=1))
            print(f"mu={mu} alpha={a}: {row['wall_s']:.0f} s", flush=True)
    make_table(out)
    return res


#: theory columns of the inelastic table (granmix.evaluate keyword arguments); at alpha = 0.5 the
#: inelastic Sonine series is asymptotic (it oscillates beyond N of about 8): N = 4 and 6 shown
TABLE_COLUMNS = [c for c in theory_columns(6, 4) if c[0] not in ("K=4 linear",)]
TABLE_COLUMNS.insert(1, ("Sonine N=4", {"sonine_order": 4}))


def make_table(out: Path):
    res = json.loads((out / "results.json").read_text())
    rows = sorted(res["rows"], key=lambda r: (r["mass_ratio"], r["alpha"]))
    cols = [n for n, _ in TABLE_COLUMNS]
    for r in rows:      # the theory as it stands now (granmix.evaluate), not as stored
        th = {name: _theory(mass_ratio=r["mass_ratio"], size_ratio=1.0, x1=r["x1"], alpha=r["alpha"],
                            dimension=3, **kw) for name, kw in TABLE_COLUMNS}
        r["theory"] = {n: ({q: v.get(q) for q in TRANSPORT_NAMES + ("gamma", "zeta_star", "status_text")}
                           if isinstance(v, dict) else None) for n, v in th.items()}
    lines = [f"Machine: {res.get('machine')}", f"Command: `{res.get('command')}`", "",
             "(!): theory point with a status flag (granmix.evaluate status_text); last column: "
             "(DSMC - GMD06)/err.", "",
             "| mu | alpha | coefficient | DSMC | " + " | ".join(cols) + " | (DSMC-GMD06)/err |",
             "|---|---|---|---|" + "---|" * len(cols) + "---|"]
    for r in rows:
        for k in TRANSPORT_NAMES:
            th = [(r["theory"].get(c) or {}).get(k) for c in cols]
            flags = ["" if (r["theory"].get(c) or {}).get("status_text") in (None, "ok") else " (!)"
                     for c in cols]
            z = (r[k] - th[0]) / r[k + "_err"] if th[0] is not None and r[k + "_err"] > 0 else float("nan")
            lines.append(f"| {r['mass_ratio']:g} | {r['alpha']:g} | {k} | {r[k]:.4g} ± "
                         f"{r[k + '_err']:.2g} | " + " | ".join(
                             "n/a" if t is None else f"{t:.4g}{f}" for t, f in zip(th, flags))
                         + f" | {z:+.1f} |")
    cost = [f"mu={r['mass_ratio']:g} alpha={r['alpha']:g}: {r['attrs']['collisions']:.3g} "
            f"collisions, CPU {r['attrs']['cpu_time_s']:.0f} s" for r in rows]
    lines += ["", "Costs: " + "; ".join(cost)]
    (out / "table.md").write_text("\n".join(lines) + "\n")
    _figure(out, rows, cols)


def _figure(out, rows, cols):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    names = ("D", "Dp", "Dprime", "Dpp", "L", "lambda", "eta", "kappa", "L_p")
    fig, axes = plt.subplots(3, 3, figsize=(13, 11))
    colors = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    mus = sorted({r["mass_ratio"] for r in rows})
    for ax, k in zip(axes.ravel(), names):
        for ci, mu in enumerate(mus):
            rr = sorted([r for r in rows if r["mass_ratio"] == mu], key=lambda r: r["alpha"])
            al = np.array([r["alpha"] for r in rr])
            col = colors[ci % len(colors)]
            ax.errorbar(al, [r[k] for r in rr], yerr=[r[k + "_err"] for r in rr], fmt="o",
                        color=col, capsize=3, label=f"DSMC mu={mu:g}")
            for c, ls in zip(cols, ("-", ":", "--", "-.", (0, (5, 1)), (0, (1, 3)))):
                ys = [(r["theory"].get(c) or {}).get(k) for r in rr]
                if all(isinstance(y, float) for y in ys):
                    ax.plot(al, ys, linestyle=ls, color=col, label=(c if ci == 0 else None))
        ax.set_title(k)
        ax.set_xlabel("alpha")
    axes[0, 0].legend(fontsize=6)
    fig.suptitle("DSMC (Chapman-Enskog solution) vs theory, x1 = 0.2, omega = 1, d = 3; "
                 "units m2 = sigma2 = n = T = 1", fontsize=10)
    fig.tight_layout()
    fig.savefig(out / "transport_dsmc_vs_theory.png", dpi=110)
    plt.close(fig)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("mode", choices=("elastic", "inelastic", "table"))
    ap.add_argument("--out", type=Path, required=True)
    ap.add_argument("--particles", type=int, default=20000)
    ap.add_argument("--runs", type=int, default=4)
    ap.add_argument("--cycles", type=int, default=10)
    ap.add_argument("--seed", type=int, default=2026)
    ap.add_argument("--workers", type=int, default=1)
    ap.add_argument("--mass-ratios", type=str, default=None)
    ap.add_argument("--alphas", type=str, default=None)
    ap.add_argument("--cases", type=str, default=None,
                    help="elastic: comma separated subset of one_component,mixture_mu4")
    a = ap.parse_args(argv)
    a.out.mkdir(parents=True, exist_ok=True)
    if a.mode == "elastic":
        run_elastic(a.out, a.particles, a.runs, a.cycles, a.seed, a.workers,
                    a.cases.split(",") if a.cases else None)
    elif a.mode == "inelastic":
        mus = tuple(float(x) for x in a.mass_ratios.split(",")) if a.mass_ratios else MUS
        als = tuple(float(x) for x in a.alphas.split(",")) if a.alphas else ALPHAS
        run_inelastic(a.out, a.particles, a.runs, a.cycles, a.seed, a.workers, mus, als)
    else:
        make_table(a.out)


if __name__ == "__main__":
    main()
