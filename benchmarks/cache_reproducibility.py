"""Are results the same in the process that compiles the kernel and in the processes that load it
from numba's cache?

Runs ``granmix.evaluate`` on the same random state points of the benchmark domain (mu in
[1e-3, 1e3], omega in [0.1, 10] log-uniform, x1 in [1e-4, 1-1e-4], alpha_ij in [0.05, 1]) in
three fresh processes that share an empty, temporary numba cache (``NUMBA_CACHE_DIR``, so the
cache of the installed package is not touched): the first compiles the kernel, the second and
third load it.  Prints, for each approximation, the status verdicts that differ and the largest
relative difference of any output at points that are ``ok`` in both runs.

    python benchmarks/cache_reproducibility.py [--points 4000] [--models default,maxwellian,sonine4]

Takes a few minutes (one full compile from an empty cache).
"""

from __future__ import annotations

import argparse
import os
import subprocess
import sys
import tempfile
from pathlib import Path

import numpy as np

MODELS = {"default": {}, "maxwellian": {"cumulants": False}, "sonine4": {"sonine_order": 4},
          "d2": {"dimension": 2}}

_CHILD = """
import sys
import numpy as np
import granmix
from granmix.kernel import OUTPUTS

sys.path.insert(0, {tests!r})
from benchmark_domain import draw

state = draw(np.random.default_rng({seed}), {points})
out = {{}}
for name, options in {models!r}.items():
    r = granmix.evaluate(*state, threads=1, **options)
    out[name + ":status"] = r["status"].values
    for k in OUTPUTS:
        out[name + ":" + k] = r[k].values
np.savez({path!r}, **out)
"""


def _run(path: Path, env: dict, points: int, seed: int, models: dict) -> None:
    code = _CHILD.format(tests=str(Path(__file__).resolve().parent.parent / "tests"), seed=seed, points=points,
                         models=models, path=str(path))
    subprocess.run([sys.executable, "-c", code], env=env, check=True)


def compare(a: dict, b: dict, models) -> list[str]:
    """One line per approximation: status flips, largest relative difference at points ok in both."""
    lines = []
    for name in models:
        sa, sb = a[name + ":status"], b[name + ":status"]
        ok = (sa == 0) & (sb == 0)
        worst, where, same = 0.0, "-", True
        for key in a.files:
            if not key.startswith(name + ":") or key.endswith(":status"):
                continue
            x, y = a[key], b[key]
            same &= bool(np.array_equal(x, y, equal_nan=True))
            with np.errstate(all="ignore"):
                rel = np.abs(x[ok] - y[ok]) / np.maximum(np.abs(x[ok]), np.abs(y[ok]))
            rel = np.nan_to_num(rel, nan=0.0)
            if rel.size and rel.max() > worst:
                worst, where = float(rel.max()), key.split(":", 1)[1]
        lines.append(f"{name:12s} identical: {str(same):5s}  status flips: {int(np.sum(sa != sb)):3d} of {sa.size}"
                     f"  max relative difference at ok points: {worst:.1e} ({where})")
    return lines


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--points", type=int, default=4000)
    ap.add_argument("--seed", type=int, default=7)
    ap.add_argument("--models", default="default,maxwellian,sonine4")
    args = ap.parse_args(argv)
    models = {m: MODELS[m] for m in args.models.split(",")}
    with tempfile.TemporaryDirectory() as tmp:
        env = dict(os.environ, NUMBA_CACHE_DIR=str(Path(tmp) / "numba_cache"))
        paths = [Path(tmp) / f"run{i}.npz" for i in range(3)]
        for p in paths:
            _run(p, env, args.points, args.seed, models)
        runs = [np.load(p) for p in paths]
        print(f"{args.points} points, seed {args.seed}; run 1 compiles the kernel, runs 2 and 3 load it")
        print("run 1 (compiled in the process) against run 2 (loaded from the cache):")
        print("\n".join("  " + s for s in compare(runs[0], runs[1], models)))
        print("run 2 against run 3 (both loaded from the cache):")
        print("\n".join("  " + s for s in compare(runs[1], runs[2], models)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
