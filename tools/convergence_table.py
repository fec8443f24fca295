"""Convergence of every Navier-Stokes coefficient with the Sonine order N (granmix issue 8).

For the mixtures of GMD06's Figs. 1-6 (mass ratio mu = m1/m2 in {0.5, 1, 2, 4}, size ratio 1,
x1 = 0.2) at alpha = 0.5, 0.8, 1 (common restitution coefficient), d = 3 and d = 2, with the
HCS of GMD06 (first-Sonine cumulants, hcs_order=1): each coefficient at N = 1 ... N_MAX.

The table gives, per coefficient, the best estimate X* = X_N* with the uncertainty
err_N = max(|X_N - X_(N-1)|, |X_(N+1) - X_N|) minimal at N = N* (the optimal truncation: where
the series converges this is the highest reliable order and err is at the level of the
convergence; where it is only asymptotic -- strong dissipation -- it is the order after which
the oscillations grow), the orders from which every later value up to N* stays within 1e-3
and 1e-6 (relative to the largest |X*| of that coefficient over the table) or "-" if none,
and the deviation of the GMD06 scheme (the default, sonine_order=None) in % of |X*| (of that
scale where |X*| is below 1e-3 of it, e.g. the coefficients that vanish for mu = 1).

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


def best_estimate(vals, first):
    """(N*, X*, err) of the optimal truncation: err_N = max(|X_N - X_(N-1)|, |X_(N+1) - X_N|)
    minimal over first <= N < N_max (ties: the higher N)."""
    Ns = [N for N in sorted(vals) if N >= first - 1]
    best = None
    for a, b, c in zip(Ns, Ns[1:], Ns[2:]):
        err = max(abs(vals[b] - vals[a]), abs(vals[c] - vals[b]))
        if not np.isfinite(err):
            continue
        if best is None or err <= best[2]:
            best = (b, vals[b], err)
    return best


def converged_order(vals, n_best, ref, tol, scale):
    """Smallest N from which every value up to n_best is within tol*scale of ref (None if none)."""
    best = None
    for N in range(n_best, min(vals) - 1, -1):
        if abs(vals[N] - ref) <= tol * scale:
            best = N
        else:
            break
    return best


HEAT = ("Dpp", "L", "lambda", "kappa", "kappa_T", "L_p")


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
        lines.append("Entry: best estimate X* ± err | N* | orders converged to 1e-3 / 1e-6 ('-': not reached, the "
                     "series is asymptotic) | GMD06 scheme deviation from X* in % of |X*| (of the largest |X*| of the column where |X*| is below 1e-3 of it).\n")
        lines.append("| mu | alpha | " + " | ".join(COEFFS) + " |")
        lines.append("|---|---|" + "---|" * len(COEFFS))
        best = {}
        for i, mu in enumerate(MIXTURES):
            for j, al in enumerate(ALPHAS):
                for k in COEFFS:
                    vals = {N: float(res[N][k].values[i, j]) for N in res}
                    best[i, j, k] = (vals,) + best_estimate(vals, 3 if k in HEAT else 2)
        for i, mu in enumerate(MIXTURES):
            for j, al in enumerate(ALPHAS):
                cells = []
                for k in COEFFS:
                    vals, n_best, ref, err = best[i, j, k]
                    scale = max(abs(best[a, b, k][2]) for a in range(len(MIXTURES)) for b in range(len(ALPHAS)))
                    n3 = converged_order(vals, n_best, ref, 1e-3, scale) if err <= 1e-3 * scale else None
                    n6 = converged_order(vals, n_best, ref, 1e-6, scale) if err <= 1e-6 * scale else None
                    g = float(gmd[k].values[i, j])
                    norm = abs(ref) if abs(ref) > 1e-3 * scale else scale
                    dev = 100 * (g - ref) / norm if norm else 0.0
                    cells.append(f"{ref:.5g} ± {err:.1g} \\| {n_best} \\| {n3 or '-'}/{n6 or '-'} \\| {dev:+.1f}%")
                    for N, v in vals.items():
                        rows.append(dict(dimension=d, mass_ratio=mu, alpha=al, coefficient=k, N=N, value=v,
                                         status=str(res[N].status_text.values[i, j])))
                    rows.append(dict(dimension=d, mass_ratio=mu, alpha=al, coefficient=k, N="GMD06", value=g,
                                     status=str(gmd.status_text.values[i, j])))
                lines.append(f"| {mu:g} | {al:g} | " + " | ".join(cells) + " |")
        _plot(res, gmd, best, d, args)
    (args.out / "tables.md").write_text("\n".join(lines) + "\n")
    with open(args.out / "convergence.csv", "w") as fh:
        fh.write("# regression (computed by tools/convergence_table.py)\n")
        fh.write("dimension,mass_ratio,alpha,coefficient,N,value,status\n")
        for r in rows:
            fh.write(f"{r['dimension']},{r['mass_ratio']},{r['alpha']},{r['coefficient']},{r['N']},{r['value']!r},{r['status']}\n")
    print(f"wrote {args.out}")


def _plot(res, gmd, best, d, args):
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
                _, n_best, ref, err = best[i, j, k]
                if abs(ref) < 1e-8:
                    continue
                y = [float(res[N][k].values[i, j]) / ref for N in Ns]
                ax.plot(Ns, y, styles[al], color=colors[mu], lw=1.2, marker=".", ms=3,
                        label=f"mu={mu:g}, alpha={al:g}")
                ax.plot([0], [float(gmd[k].values[i, j]) / ref], "x", color=colors[mu], ms=6)
                ax.plot([n_best], [1.0], "o", mfc="none", color=colors[mu], ms=6)
        ax.axhline(1.0, color="k", lw=0.5)
        ax.set_title(k)
        ax.set_ylim(0.6, 1.4)
        ax.set_xticks([0, 2, 4, 6, 8, 10, 12, 14, 16])
        ax.set_xticklabels(["GMD06", "2", "4", "6", "8", "10", "12", "14", "16"], fontsize=7)
    axes[0, 0].legend(fontsize=6, ncol=1)
    fig.suptitle(f"Coefficient / best estimate X* versus the Sonine order N (o: N*, x: GMD06 scheme; "
                 f"solid alpha = 0.5, dashed 0.8, dotted 1); d = {d}, x1 = 0.2, size ratio 1, HCS with cumulants")
    fig.tight_layout()
    fig.savefig(args.out / f"convergence_d{d}.png", dpi=110)
    plt.close(fig)


if __name__ == "__main__":
    main()
