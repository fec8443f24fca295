"""Convergence of every Navier-Stokes coefficient with the Sonine order N (granmix issue 8).

For the mixtures of GMD06's Figs. 1-6 (mass ratio mu = m1/m2 in {0.5, 1, 2, 4}, size ratio 1,
x1 = 0.2) at alpha = 0.5, 0.8, 1 (common restitution coefficient), d = 3 and d = 2, with the
HCS of GMD06 (first-Sonine cumulants, hcs_order=1): each coefficient at N = 1 ... N_MAX, its
relative deviation from the highest order, the order at which it is converged to 1e-3 and
1e-6, and the deviation of the GMD06 scheme (the default, sonine_order=None).

Run from the repository root:

    python tools/convergence_table.py                  # writes docs/convergence/ (md, csv, png)
    python tools/convergence_table.py --nmax 12 --dimension 3
"""
from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np

import granmix

COEFFS = ("D", "Dp", "Dprime", "Dpp", "L", "lambda", "eta", "kappa", "kappa_T", "L_p")
MIXTURES = (0.5, 1.0, 2.0, 4.0)
ALPHAS = (0.5, 0.8, 1.0)
OUT = Path(__file__).resolve().parents[1] / "docs" / "convergence"


def compute(d, nmax, hcs_order=1):
    mu = np.array(MIXTURES)[:, None] * np.ones((1, len(ALPHAS)))
    al = np.ones((len(MIXTURES), 1)) * np.array(ALPHAS)[None, :]
    res = {}
    for N in range(1, nmax + 1):
        res[N] = granmix.evaluate(mu, 1.0, 0.2, alpha=al, dimension=d, sonine_order=N, hcs_order=hcs_order)
    gmd = granmix.evaluate(mu, 1.0, 0.2, alpha=al, dimension=d, hcs_order=hcs_order)
    return res, gmd


def converged_order(vals, ref, tol, scale):
    """Smallest N from which every later value is within tol*scale of the highest order."""
    Ns = sorted(vals)
    best = None
    for N in reversed(Ns):
        if abs(vals[N] - ref) <= tol * scale:
            best = N
        else:
            break
    return best


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--nmax", type=int, default=16)
    ap.add_argument("--dimension", type=int, nargs="*", default=[3, 2])
    ap.add_argument("--out", type=Path, default=OUT)
    args = ap.parse_args(argv)
    args.out.mkdir(parents=True, exist_ok=True)
    lines = []
    rows = []
    for d in args.dimension:
        res, gmd = compute(d, args.nmax)
        lines.append(f"\n### d = {d} ({'spheres' if d == 3 else 'disks'}), x1 = 0.2, size ratio 1, HCS of GMD06 (cumulants)\n")
        lines.append("Entry: value at N = {0} | N converged to 1e-3 / 1e-6 (relative to the largest |value| of that "
                     "coefficient over the table) | GMD06 scheme deviation in % of the N = {0} value.\n".format(args.nmax))
        lines.append("| mu | alpha | " + " | ".join(COEFFS) + " |")
        lines.append("|---|---|" + "---|" * len(COEFFS))
        for i, mu in enumerate(MIXTURES):
            for j, al in enumerate(ALPHAS):
                cells = []
                for k in COEFFS:
                    vals = {N: float(res[N][k].values[i, j]) for N in res}
                    ref = vals[args.nmax]
                    scale = max(abs(float(res[args.nmax][k].values[a, b])) for a in range(len(MIXTURES))
                                for b in range(len(ALPHAS)))
                    n3 = converged_order({N: v for N, v in vals.items() if N >= 2 or k in ("D", "Dp", "eta")},
                                         ref, 1e-3, scale)
                    n6 = converged_order(vals, ref, 1e-6, scale)
                    g = float(gmd[k].values[i, j])
                    dev = 100 * (g - ref) / scale if scale else 0.0
                    status = str(res[args.nmax].status_text.values[i, j])
                    cells.append(f"{ref:.6g} \\| {n3}/{n6} \\| {dev:+.1f}%")
                    for N, v in vals.items():
                        rows.append(dict(dimension=d, mass_ratio=mu, alpha=al, coefficient=k, N=N, value=v,
                                         status=str(res[N].status_text.values[i, j])))
                    rows.append(dict(dimension=d, mass_ratio=mu, alpha=al, coefficient=k, N="GMD06", value=g,
                                     status=str(gmd.status_text.values[i, j])))
                lines.append(f"| {mu:g} | {al:g} | " + " | ".join(cells) + " |")
        _plot(res, gmd, d, args)
    (args.out / "tables.md").write_text("\n".join(lines) + "\n")
    with open(args.out / "convergence.csv", "w") as fh:
        fh.write("# regression (computed by tools/convergence_table.py)\n")
        fh.write("dimension,mass_ratio,alpha,coefficient,N,value,status\n")
        for r in rows:
            fh.write(f"{r['dimension']},{r['mass_ratio']},{r['alpha']},{r['coefficient']},{r['N']},{r['value']!r},{r['status']}\n")
    print(f"wrote {args.out}")


def _plot(res, gmd, d, args):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(2, 5, figsize=(17, 6.5), sharex=True)
    Ns = sorted(res)
    colors = {0.5: "C0", 1.0: "C1", 2.0: "C2", 4.0: "C3"}
    styles = {0.5: "-", 0.8: "--", 1.0: ":"}
    for ax, k in zip(axes.ravel(), COEFFS):
        for i, mu in enumerate(MIXTURES):
            for j, al in enumerate(ALPHAS):
                ref = float(res[Ns[-1]][k].values[i, j])
                if ref == 0.0:
                    continue
                y = [float(res[N][k].values[i, j]) / ref for N in Ns]
                ax.plot(Ns, y, styles[al], color=colors[mu], lw=1.2, marker=".", ms=3,
                        label=f"mu={mu:g}, alpha={al:g}")
                ax.plot([0], [float(gmd[k].values[i, j]) / ref], "x", color=colors[mu], ms=6)
        ax.axhline(1.0, color="k", lw=0.5)
        ax.set_title(k)
        ax.set_ylim(0.6, 1.4)
        ax.set_xticks([0, 2, 4, 6, 8, 10, 12, 14, 16])
        ax.set_xticklabels(["GMD06", "2", "4", "6", "8", "10", "12", "14", "16"], fontsize=7)
    axes[0, 0].legend(fontsize=6, ncol=1)
    fig.suptitle(f"Coefficient / value at N = {Ns[-1]} versus the Sonine order N (x: GMD06 scheme); "
                 f"d = {d}, x1 = 0.2, size ratio 1, HCS with cumulants")
    fig.tight_layout()
    fig.savefig(args.out / f"convergence_d{d}.png", dpi=110)
    plt.close(fig)


if __name__ == "__main__":
    main()
