"""Command-line interface: ``granmix coefficients``, ``granmix eval`` and friends.

Errors in the user's input are reported as one line on stderr with exit code 2 and no
traceback.  The presentation layer only formats what :func:`granmix.evaluate` computes.
"""

from __future__ import annotations

import json
import math
import sys
from pathlib import Path

import numpy as np
import typer

def _usage_exceptions():
    """The click exception module that typer really raises from, and the Exit/Abort classes.

    typer < 0.20 raises ``click.exceptions``; newer typer vendors click as ``typer._click``
    (even when a separate ``click`` is installed).  Take the module of the class typer
    exports, so that the right one is caught whatever else is importable.
    """
    import importlib

    mod = importlib.import_module(typer.BadParameter.__module__)
    click_exc = (mod.ClickException,)
    exits, aborts = {typer.Exit, getattr(mod, "Exit", typer.Exit)}, {typer.Abort, getattr(mod, "Abort", typer.Abort)}
    return mod, click_exc, tuple(exits), tuple(aborts)


_click_exc, _CLICK_ERRORS, _EXIT, _ABORT = _usage_exceptions()

from .. import __version__
from ..api import INPUT_NAMES, OUTPUT_META, OUTPUT_NAMES, evaluate
from ..inputs import INPUT_SPECS, validate_scalar
from .state import InputError, State, approximation_model, with_approximation_options, with_state_options
from .state import fail as _fail

app = typer.Typer(
    name="granmix",
    add_completion=False,
    no_args_is_help=True,
    pretty_exceptions_enable=False,
    help="Kinetic theory of dilute granular binary mixtures (Boltzmann + Chapman–Enskog, Sonine).",
)


def _print_version(value: bool) -> None:
    if value:
        typer.echo(f"granmix {__version__}")
        raise typer.Exit()


@app.callback()
def _root(
    version: bool = typer.Option(False, "--version", is_eager=True, callback=_print_version,
                                 help="print the version and exit"),
):
    pass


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
    truncation_error: bool = typer.Option(False, "--truncation-error",
                                          help="with --sonine-order N >= 2: also |X_N - X_(N-1)| of every transport "
                                               "coefficient (JSON key 'truncation', table column)"),
):
    """All outputs for one state point (HCS, transport coefficients, Onsager P, Q, R, stability)."""
    r = state.evaluate(truncation_error=truncation_error)
    status_text = str(r["status_text"].values)
    values = {name: float(r[name]) for name in OUTPUT_NAMES if name != "status"}
    errors = {name: float(r[name + "_truncation"]) for name in values if name + "_truncation" in r}
    if as_json:
        fields = {"outputs": {k: (v if math.isfinite(v) else None) for k, v in values.items()}}
        if truncation_error:
            fields["truncation"] = {k: (v if math.isfinite(v) else None) for k, v in errors.items()}
        payload = state.payload(r, **fields)
        typer.echo(json.dumps(payload, indent=2))
        return
    from rich.console import Console
    from rich.table import Table

    table = Table(title=state.title(), title_justify="left")
    table.add_column("output")
    table.add_column("value", justify="right")
    if truncation_error:
        table.add_column("|X_N - X_(N-1)|", justify="right")
    table.add_column("meaning")
    table.add_column("units")
    extra = [""] if truncation_error else []
    table.add_row("status", status_text, *extra, "per-point status ('ok' or flags)", "")
    for k, v in values.items():
        long_name, units, _ = OUTPUT_META[k]
        extra = [_fmt(errors[k]) if k in errors else ""] if truncation_error else []
        table.add_row(k, _fmt(v), *extra, long_name, units)
    Console(width=140).print(table)


@app.command("eval")
@with_approximation_options
def eval_csv(
    infile: Path = typer.Argument(..., help="input table (CSV, netCDF .nc, Parquet .parquet) with columns "
                                            "mass_ratio, size_ratio, x1, alpha11, alpha22, alpha12 (or alpha); "
                                            "optional m2, sigma2, n, T; other columns are passed through"),
    output: Path = typer.Option(..., "-o", "--output", help="output table, format by suffix: .csv, .nc, .parquet "
                                                           "(one row per input row, same order)"),
    chunk_rows: int = typer.Option(100_000, "--chunk-rows", help="rows per chunk (memory grows with it)"),
    quiet: bool = typer.Option(False, "--quiet", "-q", help="no progress bar on stderr"),
    **approximation,
):
    """Batch evaluation of a table, streamed in chunks (granmix.io).

    Invalid cells do not stop the batch: their rows get NaN outputs and status
    'invalid_input', the first problem is reported on stderr, and the exit code is 2.
    """
    from .. import io

    model = approximation_model(**approximation)
    if chunk_rows < 1:
        _fail(f"invalid --chunk-rows={chunk_rows}: must be an integer >= 1")
    bar, update = _progress_bar(enabled=not quiet)
    try:
        with bar:
            summary = io.evaluate_table(infile, output, model=model, chunk_rows=chunk_rows, progress=update)
    except io.TableError as exc:
        _fail(str(exc))
    if summary.first_error is not None:
        _fail(f"{summary.first_error} ({summary.invalid_rows} invalid row(s) written with NaN and "
              f"status invalid_input)")


def _progress_bar(enabled: bool):
    """A transient rich progress bar on stderr (drawn only on a terminal); (context, callback)."""
    from contextlib import nullcontext

    if not enabled or not sys.stderr.isatty():
        return nullcontext(), None
    from rich.console import Console
    from rich.progress import BarColumn, Progress, TextColumn, TimeElapsedColumn, TimeRemainingColumn

    bar = Progress(TextColumn("granmix eval"), BarColumn(), TextColumn("{task.percentage:>3.0f}%"),
                   TextColumn("{task.fields[rows]:,} rows"), TimeElapsedColumn(), TimeRemainingColumn(),
                   console=Console(stderr=True), transient=True)
    task = bar.add_task("eval", total=None, rows=0)

    def update(rows, position, total):
        bar.update(task, completed=position, total=total, rows=rows)

    return bar, update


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
    """Entry point of the ``granmix`` console script; returns the exit code.

    Usage and input errors print one line ``granmix: error: ...`` on stderr and return 2.
    """
    try:
        rc = app(args=argv, standalone_mode=False, prog_name="granmix")
    except InputError as exc:
        typer.echo(f"granmix: error: {exc}", err=True)
        return 2
    except _EXIT as exc:
        return int(getattr(exc, "exit_code", 0) or 0)
    except _ABORT:
        typer.echo("granmix: aborted", err=True)
        return 1
    except _CLICK_ERRORS as exc:
        if type(exc).__name__ == "NoArgsIsHelpError":
            typer.echo(exc.format_message())
            return 0
        typer.echo(f"granmix: error: {_one_line(exc.format_message())}", err=True)
        return 2
    # standalone_mode=False: a sub-command's ``typer.Exit(code)`` comes back as the return value
    return rc if isinstance(rc, int) and not isinstance(rc, bool) else 0


def _one_line(message: str) -> str:
    return " ".join(str(message).split())

