"""Print the table of docs/theory.md section 12: how much the cumulants c_i change each
coefficient, for the mixtures of GMD06's figures (x1 = 0.2, omega = 1, common alpha).

Run:  python tools/cumulant_effect_table.py [--dimension 3]
"""

import argparse

import numpy as np

import granmix

QUANTITIES = ("gamma", "zeta_star", "D", "Dp", "Dprime", "Dpp", "L", "lambda", "eta", "kappa", "kappa_T",
              "L_p", "kappa_bar")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--dimension", type=int, default=3)
    args = ap.parse_args()
    alpha = np.linspace(0.5, 1.0, 51)
    print(f"d = {args.dimension}. Entry: the change made by the cumulants, 100 (X_c - X_0)/max|X_0| in %, at the")
    print("alpha in [0.5, 1] where |X_c - X_0| is largest (given in brackets); X_c with cumulants, X_0 with")
    print("c_i = 0, max|X_0| over the same alpha range (a scale that stays finite where X_0 crosses zero);")
    print("'= 0' for coefficients that vanish identically; '*' if the point is flagged (status not ok).")
    print()
    print("| mu | c1, c2 at alpha = 0.5 | " + " | ".join(QUANTITIES) + " |")
    print("|---|---|" + "---|" * len(QUANTITIES))
    for mu in (0.5, 1.0, 2.0, 4.0):
        a = granmix.evaluate(mu, 1.0, 0.2, alpha=alpha, dimension=args.dimension, cumulants=True)
        b = granmix.evaluate(mu, 1.0, 0.2, alpha=alpha, dimension=args.dimension, cumulants=False)
        cells = []
        for q in QUANTITIES:
            xa, xb = a[q].values, b[q].values
            scale = np.max(np.abs(xb))
            if scale < 1e-12 and np.max(np.abs(xa)) < 1e-12:  # units m2 = sigma2 = n = T = 1
                cells.append("= 0")
                continue
            rel = (xa - xb) / scale
            i = int(np.argmax(np.abs(rel)))
            flag = "" if a["status"].values[i] == 0 and b["status"].values[i] == 0 else " *"
            cells.append(f"{100 * rel[i]:+.1f} (α={alpha[i]:.2f}){flag}")
        c = f"{float(a['c1'][0]):+.3f}, {float(a['c2'][0]):+.3f}"
        print(f"| {mu:g} | {c} | " + " | ".join(cells) + " |")


if __name__ == "__main__":
    main()
