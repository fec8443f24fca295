"""Heavy tracer (mu = 10, size ratio 1, x1 -> 0, d = 3): the theory at every HCS order K and
Sonine order N, as a Markdown table (docs/theory.md 15).

The tracer diffusion coefficient D is given relative to the first-Sonine value of GMD06's HCS
(K = 1, N = 1), the quantity whose ratio to the simulation issue 9 quotes (about 3.3 at
alpha = 0.5, 1.14 at 0.7, within 1 % at 0.9).

Run from the repository root:

    python tools/heavy_tracer.py
"""
from __future__ import annotations

import granmix

ORDERS = (1, 2, 3, 4, 5, 6, 8, 10)
HCS = ((0, None), (1, None), (2, "linear"), (3, "linear"), (3, "full"), (4, "linear"), (4, "full"))
STATE = dict(mass_ratio=10.0, size_ratio=1.0, x1=1e-5)


def main():
    print("| alpha | HCS K (closure) | gamma = T1/T2 | c1 | a3_1 | D/D[K=1,N=1] at N = " + ", ".join(map(str, ORDERS))
          + " | status at N = 10 |")
    print("|---|---|---|---|---|---|---|")
    for alpha in (0.5, 0.7, 0.9):
        d1 = float(granmix.evaluate(**STATE, alpha=alpha, sonine_order=1)["D"])
        for K, closure in HCS:
            r = {N: granmix.evaluate(**STATE, alpha=alpha, hcs_order=K, hcs_closure=closure, sonine_order=N)
                 for N in ORDERS}
            h = r[1]
            ratios = ", ".join(f"{float(r[N]['D']) / d1:.3f}" for N in ORDERS)
            print(f"| {alpha:g} | {K} ({h.attrs['hcs_closure']}) | {float(h['gamma']):.3f} | {float(h['c1']):.3f} | "
                  f"{float(h['a3_1']):.3f} | {ratios} | {r[ORDERS[-1]]['status_text'].values} |")


if __name__ == "__main__":
    main()
