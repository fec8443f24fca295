"""Command-line interface: ``granmix coefficients``, ``granmix eval`` and friends.

Errors in the user's input are reported as one line on stderr with exit code 2 and no
traceback.  The presentation layer only formats what :func:`granmix.evaluate` computes.
"""

from __future__ import annotations

import csv
import json
import math
from pathlib import Path

import numpy as np
import typer

try:  # typer < 0.20 depends on click; newer typer vendors it
    from click import exceptions as _click_exc
except ImportError:  # pragma: no cover - depends on the installed typer
    from typer._click import exceptions as _click_exc

_EXIT = tuple({typer.Exit, getattr(_click_exc, "Exit", typer.Exit)})
_ABORT = tuple({typer.Abort, getattr(_click_exc, "Abort", typer.Abort)})

from ..api import INPUT_NAMES, OUTPUT_META, OUTPUT_NAMES, evaluate
from ..inputs import INPUT_SPECS, validate_scalar
from .state import InputError, State, with_state_options
from .state import fail as _fail

app = typer.Typer(
    name="granmix",
    add_completion=False,
    no_args_is_help=True,
    pretty_exceptions_enable=False,
    help="Kinetic theory of dilute granular binary mixtures (Boltzmann + Chapman–Enskog, Sonine).",
)


REQUIRED = ("mass_ratio", "size_ratio", "x1")


def _fmt(v: float) -> str:
    if isinstance(v, str):
        return v
    if not math.isfinite(v):
        return "nan"
    return f"{v:.10g}"


@app.command()
@with_state_options
def coefficients(
    state: State,
    as_json: bool = typer.Option(False, "--json", help="print JSON instead of a table"),
):
    """All outputs for one state point (HCS, transport coefficients, Onsager P, Q, R, stability)."""
    r = state.evaluate()
    status_text = str(r["status_text"].values)
    values = {name: float(r[name]) for name in OUTPUT_NAMES if name != "status"}
    if as_json:
        payload = state.payload(r, outputs={k: (v if math.isfinite(v) else None) for k, v in values.items()})
        typer.echo(json.dumps(payload, indent=2))
        return
    from rich.console import Console
    from rich.table import Table

    table = Table(title=state.title(), title_justify="left")
    table.add_column("output")
    table.add_column("value", justify="right")
    table.add_column("meaning")
    table.add_column("units")
    table.add_row("status", status_text, "per-point status ('ok' or flags)", "")
    for k, v in values.items():
        long_name, units, _ = OUTPUT_META[k]
        table.add_row(k, _fmt(v), long_name, units)
    Console(width=140).print(table)


def _read_csv(path: Path):
    try:
        fh = open(path, newline="")
    except OSError as exc:
        _fail(f"cannot read {path}: {exc.strerror}")
    with fh:
        reader = csv.DictReader(fh)
        if reader.fieldnames is None:
            _fail(f"{path}: empty file (expected a header with {', '.join(REQUIRED)}, alpha11, alpha22, alpha12)")
        header = [h.strip() for h in reader.fieldnames]
        rows = [[(c or "").strip() for c in (row.get(f) for f in reader.fieldnames)] for row in reader]
    return header, rows


@app.command("eval")
def eval_csv(
    infile: Path = typer.Argument(..., help="input CSV with columns mass_ratio, size_ratio, x1, alpha11, "
                                            "alpha22, alpha12 (optional m2, sigma2, n, T; or alpha)"),
    output: Path = typer.Option(..., "-o", "--output", help="output CSV (one row per input row, same order)"),
    dimension: int = typer.Option(3, "--dimension", "-d", help="3 (spheres) or 2 (disks)"),
    cumulants: bool = typer.Option(True, "--cumulants/--no-cumulants", help="include the HCS cumulants c_i"),
    equipartition: bool = typer.Option(False, "--equipartition", help="force T1 = T2 (gamma = 1)"),
):
    """Batch evaluation of a CSV file.

    Invalid cells do not stop the batch: their rows get NaN outputs and status
    'invalid_input', the error is reported on stderr, and the exit code is 2.
    """
    if dimension not in (2, 3):
        _fail(f"invalid --dimension={dimension}: must be 2 (disks) or 3 (spheres)")
    header, rows = _read_csv(infile)
    cols = {h: i for i, h in enumerate(header)}
    if "alpha" in cols and not any(a in cols for a in ("alpha11", "alpha22", "alpha12")):
        alias = {"alpha11": "alpha", "alpha22": "alpha", "alpha12": "alpha"}
    else:
        alias = {}
    needed = list(REQUIRED) + ["alpha11", "alpha22", "alpha12"]
    missing = [c for c in needed if alias.get(c, c) not in cols]
    if missing:
        _fail(f"{infile}: missing column(s) {', '.join(missing)}; found {', '.join(header) or 'none'}")
    data = {}
    raw_inputs = {}
    first_error = None
    n_bad_rows = set()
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
                n_bad_rows.add(r)
                if first_error is None:
                    first_error = f"row {r + 2} of {infile}: {exc}"  # +2: header is line 1
        data[name] = vals
        raw_inputs[name] = raw
    res = evaluate(**data, dimension=dimension, cumulants=cumulants, equipartition=equipartition)
    out_cols = list(OUTPUT_NAMES)
    try:
        with open(output, "w", newline="") as fh:
            w = csv.writer(fh)
            w.writerow(list(INPUT_NAMES) + out_cols)
            arrays = {k: np.atleast_1d(res[k].values) for k in out_cols if k != "status"}
            status = np.atleast_1d(res["status_text"].values)
            for r in range(len(rows)):
                w.writerow([raw_inputs[k][r] for k in INPUT_NAMES] + [status[r]]
                           + [_fmt(float(arrays[k][r])) for k in out_cols[1:]])
    except OSError as exc:
        _fail(f"cannot write {output}: {exc.strerror}")
    if first_error is not None:
        _fail(f"{first_error} ({len(n_bad_rows)} invalid row(s) written with NaN and status invalid_input)")


def _register_subcommands():
    """Mount optional command groups (figures, stability, DSMC) if their modules import."""
    try:
        from ..dsmc import cli as dsmc_cli  # noqa: WPS433

        app.add_typer(dsmc_cli.app, name="dsmc", help="Direct simulation Monte Carlo of the HCS")
        if hasattr(dsmc_cli, "validate_command"):
            app.command("validate")(dsmc_cli.validate_command)
    except ImportError:
        pass
    from . import analyses as cli_analyses

    cli_analyses.register(app)


_register_subcommands()


def main(argv=None) -> int:
    """Entry point of the ``granmix`` console script."""
    try:
        app(args=argv, standalone_mode=False, prog_name="granmix")
    except InputError as exc:
        typer.echo(f"granmix: error: {exc}", err=True)
        return 2
    except _EXIT as exc:
        return int(getattr(exc, "exit_code", 0) or 0)
    except _ABORT:
        typer.echo("granmix: aborted", err=True)
        return 1
    except _click_exc.ClickException as exc:
        if type(exc).__name__ == "NoArgsIsHelpError":
            return 0
        typer.echo(f"granmix: error: {exc.format_message()}", err=True)
        return 2
    return 0

