"""Throughput and peak memory of ``granmix eval`` (granmix.io) against the 0.1.0 implementation.

Each case runs in a fresh process that loads the compiled kernel, then times the call
``granmix.cli.main(["eval", IN, "-o", OUT, "--quiet"])``; the process's peak resident
memory is its ``VmHWM`` (``/proc/self/status``, read at its end); "compute" is
:func:`granmix.evaluate` alone on the same rows, in the same process right after, so that
the I/O share can be read off.  The baseline is the 0.1.0 ``granmix eval`` (csv module, a Python loop
over cells for validation and formatting, whole table in memory), reproduced verbatim
below as :func:`baseline_eval`, run on the same file in the same session.

Usage (from the repository root)::

    python benchmarks/bench_eval_io.py                       # 2e4 rows: baseline vs now, all formats
    python benchmarks/bench_eval_io.py --rows 20000 10000000 --baseline-max 20000

The input has the six state columns plus an integer case id, random over the claimed
domain (mu in [1e-3, 1e3], omega in [0.1, 10], x1 in (0, 1), alpha_ij in [0.05, 1]).
"""

from __future__ import annotations

import argparse
import csv
import math
import os
import platform
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np


def make_input(path: Path, rows: int, seed: int = 0, chunk: int = 1_000_000) -> None:
    """A CSV with ``rows`` random states (written in chunks: bounded memory)."""
    import pandas as pd

    rng = np.random.default_rng(seed)
    with open(path, "w", newline="") as fh:
        for start in range(0, rows, chunk):
            n = min(chunk, rows - start)
            df = pd.DataFrame({
                "case": np.arange(start, start + n),
                "mass_ratio": 10 ** rng.uniform(-3, 3, n), "size_ratio": 10 ** rng.uniform(-1, 1, n),
                "x1": rng.uniform(1e-4, 1 - 1e-4, n), "alpha11": rng.uniform(0.05, 1, n),
                "alpha22": rng.uniform(0.05, 1, n), "alpha12": rng.uniform(0.05, 1, n),
            })
            df.to_csv(fh, header=start == 0, index=False, float_format="%.10g", lineterminator="\n")


# ---- the 0.1.0 implementation (src/granmix/cli.py at 83f5bf3), I/O part verbatim (imports updated) --

def baseline_eval(infile: str, output: str, dimension=3, cumulants=True, equipartition=False) -> int:
    from granmix.api import INPUT_NAMES, OUTPUT_NAMES, evaluate
    from granmix.theory.parameters import INPUT_SPECS, validate_scalar  # granmix.parameters in 0.1.0

    def _fmt(v):
        if isinstance(v, str):
            return v
        if not math.isfinite(v):
            return "nan"
        return f"{v:.10g}"

    with open(infile, newline="") as fh:
        reader = csv.DictReader(fh)
        header = [h.strip() for h in reader.fieldnames]
        rows = [[(c or "").strip() for c in (row.get(f) for f in reader.fieldnames)] for row in reader]
    cols = {h: i for i, h in enumerate(header)}
    if "alpha" in cols and not any(a in cols for a in ("alpha11", "alpha22", "alpha12")):
        alias = {"alpha11": "alpha", "alpha22": "alpha", "alpha12": "alpha"}
    else:
        alias = {}
    data, raw_inputs, first_error = {}, {}, None
    for name in INPUT_NAMES:
        spec = INPUT_SPECS[name]
        col = cols.get(alias.get(name, name))
        vals = np.empty(len(rows))
        raw = []
        for r, row in enumerate(rows):
            cell = row[col] if col is not None and col < len(row) else ""
            if col is None or (cell == "" and spec.default is not None):
                vals[r] = spec.default
                raw.append(_fmt(spec.default))
                continue
            raw.append(cell)
            try:
                vals[r] = validate_scalar(name, cell)
            except ValueError as exc:
                vals[r] = np.nan
                if first_error is None:
                    first_error = f"row {r + 2} of {infile}: {exc}"
        data[name] = vals
        raw_inputs[name] = raw
    res = evaluate(**data, dimension=dimension, cumulants=cumulants, equipartition=equipartition)
    out_cols = list(OUTPUT_NAMES)
    with open(output, "w", newline="") as fh:
        w = csv.writer(fh)
        w.writerow(list(INPUT_NAMES) + out_cols)
        arrays = {k: np.atleast_1d(res[k].values) for k in out_cols if k != "status"}
        status = np.atleast_1d(res["status_text"].values)
        for r in range(len(rows)):
            w.writerow([raw_inputs[k][r] for k in INPUT_NAMES] + [status[r]]
                       + [_fmt(float(arrays[k][r])) for k in out_cols[1:]])
    return 2 if first_error else 0


# ---- measurement ---------------------------------------------------------------------------

def compute_only(path: Path, rows: int, repeat: int = 1) -> float:
    """Seconds of granmix.evaluate alone on the file's rows (read outside the timing)."""
    import pandas as pd

    import granmix

    df = pd.read_csv(path, nrows=rows)
    names = ("mass_ratio", "size_ratio", "x1", "alpha11", "alpha22", "alpha12")
    cols = {k: np.array(df[k], dtype=float) for k in names}
    best = math.inf
    for _ in range(repeat):
        t0 = time.perf_counter()
        granmix.evaluate(**cols)
        best = min(best, time.perf_counter() - t0)
    return best


def child(impl: str, infile: str, output: str) -> None:
    """Run one case in this (fresh) process; print the seconds of the eval call itself."""
    if impl == "no-pyarrow":
        sys.modules["pyarrow"] = None  # as if pyarrow were not installed
    import granmix
    from granmix.cli import main as cli_main

    granmix.evaluate(1, 1, 0.5, alpha=0.9)  # load the compiled kernel outside the timing
    t0 = time.perf_counter()
    if impl == "baseline":
        code = baseline_eval(infile, output)
    else:
        code = cli_main(["eval", infile, "-o", output, "--quiet"])
    dt = time.perf_counter() - t0
    rss = _peak_rss_mib()  # before the compute-only measurement below allocates its own arrays
    rows = sum(1 for _ in open(infile)) - 1
    sample = min(rows, 1_000_000)
    comp = compute_only(Path(infile), sample) * rows / sample  # same process, right after the eval
    print(f"{dt:.6f} {code} {rss:.1f} {comp:.6f}")


def _peak_rss_mib() -> float:
    """VmHWM of this process (reset by exec, unlike getrusage's ru_maxrss after fork)."""
    for line in open("/proc/self/status"):
        if line.startswith("VmHWM:"):
            return int(line.split()[1]) / 1024.0
    import resource

    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0


def run_child(impl, infile, output):
    """(seconds of the eval call, whole-process wall seconds, peak RSS MiB) of a fresh process."""
    t0 = time.perf_counter()
    p = subprocess.Popen([sys.executable, __file__, "--_child", impl, str(infile), str(output)],
                         stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    _, status, _ = os.wait4(p.pid, 0)
    wall = time.perf_counter() - t0
    out, err = p.stdout.read().decode(), p.stderr.read().decode()
    p.stdout.close()
    p.stderr.close()
    if os.waitstatus_to_exitcode(status) != 0 or not out.strip():
        raise SystemExit(f"{impl} on {infile} failed: {err.strip()[-2000:]}")
    seconds, code, rss, comp = out.split()
    if code != "0":
        raise SystemExit(f"{impl} on {infile} exited {code}: {err.strip()}")
    return float(seconds), wall, float(rss), float(comp)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--rows", type=int, nargs="+", default=[20_000])
    ap.add_argument("--baseline-max", type=int, default=100_000, help="largest size run with the baseline")
    ap.add_argument("--formats", nargs="+", default=["csv", "nc", "parquet"])
    ap.add_argument("--no-pyarrow-max", type=int, default=1_000_000,
                    help="largest size also run without pyarrow (csv-module writer)")
    ap.add_argument("--workdir", default=None, help="where the input and output files go (default: a temp dir)")
    ap.add_argument("--_child", nargs=3, help=argparse.SUPPRESS)
    args = ap.parse_args()
    if args._child:
        child(*args._child)
        return

    import granmix

    print(f"# machine: {platform.machine()}, {os.cpu_count()} cores, {_cpu_name()}, "
          f"{platform.python_implementation()} {platform.python_version()}, granmix {granmix.__version__}")
    vers = {}
    for mod in ("numpy", "pandas", "pyarrow", "netCDF4", "numba"):
        try:
            vers[mod] = __import__(mod).__version__
        except ImportError:
            vers[mod] = "absent"
    print("# " + ", ".join(f"{k} {v}" for k, v in vers.items()))
    print(f"# command: {' '.join([Path(sys.executable).name] + sys.argv)}")
    granmix.evaluate(1, 1, 0.5, alpha=0.9)  # compile / load the numba cache outside the timings
    work = Path(args.workdir or tempfile.mkdtemp(prefix="bench_eval_io_"))
    work.mkdir(parents=True, exist_ok=True)
    print("| rows | implementation | output | eval s | rows/s | compute s | I/O s | peak RSS MiB |")
    print("|---:|---|---|---:|---:|---:|---:|---:|")
    for rows in args.rows:
        inp = work / f"in_{rows}.csv"
        if not inp.exists():
            make_input(inp, rows)
        cases = []
        if rows <= args.baseline_max:
            cases.append(("baseline", "0.1.0 (csv module)", "csv"))
        for fmt in args.formats:
            cases.append(("granmix", "granmix.io", fmt))
        if rows <= args.no_pyarrow_max and "csv" in args.formats:
            cases.append(("no-pyarrow", "granmix.io, no pyarrow (csv module writer)", "csv"))
        for impl, label, fmt in cases:
            out = work / f"out.{fmt}"
            seconds, _, rss, comp = run_child(impl, inp, out)
            print(f"| {rows:,} | {label} | {fmt} | {seconds:.2f} | {rows / seconds:,.0f} | {comp:.2f} | "
                  f"{seconds - comp:.2f} | {rss:,.0f} |", flush=True)
            out.unlink()
    print("# eval s: the eval call in a fresh process after loading the kernel; compute s: granmix.evaluate "
          "alone on the same rows in one call, in the same process right after (above 10^6 rows: the first "
          "10^6, scaled); I/O s = eval - compute; peak RSS = VmHWM of the process during the eval")


def _cpu_name() -> str:
    try:
        for line in open("/proc/cpuinfo"):
            if line.startswith("model name"):
                return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or "unknown CPU"


if __name__ == "__main__":
    main()
