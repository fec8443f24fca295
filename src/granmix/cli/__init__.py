"""Command-line interface: ``granmix coefficients``, ``granmix eval`` and friends.

Errors in the user's input are reported as one line on stderr with exit code 2 and no
traceback.  The presentation layer only formats what :func:`granmix.evaluate` computes.
"""

from __future__ import annotations

import csv
import functools
import inspect
import json
import math
import sys
from dataclasses import dataclass
from pathlib import Path
from typing import Optional

import numpy as np
import typer

try:  # typer < 0.20 depends on click; newer typer vendors it
    from click import exceptions as _click_exc
except ImportError:  # pragma: no cover - depends on the installed typer
    from typer._click import exceptions as _click_exc

_EXIT = tuple({typer.Exit, getattr(_click_exc, "Exit", typer.Exit)})
_ABORT = tuple({typer.Abort, getattr(_click_exc, "Abort", typer.Abort)})

from .. import __version__
from ..api import INPUT_NAMES, OUTPUT_META, OUTPUT_NAMES, evaluate
from ..theory.parameters import INPUT_SPECS, validate_scalar

app = typer.Typer(
    name="granmix",
    add_completion=False,
    no_args_is_help=True,
    pretty_exceptions_enable=False,
    help="Kinetic theory of dilute granular binary mixtures (Boltzmann + Chapman–Enskog, Sonine).",
)


class InputError(Exception):
    """A user error that is reported as one line with exit code 2."""


def _fail(message: str) -> None:
    raise InputError(message)


REQUIRED = ("mass_ratio", "size_ratio", "x1")


def _restitution(alpha, alpha11, alpha22, alpha12):
    if alpha is not None and any(a is not None for a in (alpha11, alpha22, alpha12)):
        _fail("give either --alpha or --alpha11/--alpha22/--alpha12, not both")
    if alpha is not None:
        return alpha, alpha, alpha
    vals = {"alpha11": alpha11, "alpha22": alpha22, "alpha12": alpha12}
    missing = [k for k, v in vals.items() if v is None]
    if missing:
        _fail("missing restitution coefficient(s): " + ", ".join("--" + m for m in missing) + " (or give --alpha)")
    return alpha11, alpha22, alpha12


def _check(name: str, value) -> float:
    try:
        return validate_scalar(name, value)
    except ValueError as exc:
        _fail(str(exc))


def _fmt(v: float) -> str:
    if isinstance(v, str):
        return v
    if not math.isfinite(v):
        return "nan"
    return f"{v:.10g}"


# ---- the state options shared by every single-state command ------------------------------

_STATE_OPTIONS = (
    # name, default, flag, help
    ("mass_ratio", ..., "--mass-ratio", "m1/m2 > 0"),
    ("size_ratio", ..., "--size-ratio", "sigma1/sigma2 > 0"),
    ("x1", ..., "--x1", "mole fraction of species 1, in (0, 1)"),
    ("alpha", None, "--alpha", "common restitution coefficient, in (0, 1]"),
    ("alpha11", None, "--alpha11", "restitution 1-1, in (0, 1]"),
    ("alpha22", None, "--alpha22", "restitution 2-2, in (0, 1]"),
    ("alpha12", None, "--alpha12", "restitution 1-2, in (0, 1]"),
    ("m2", "1", "--m2", "mass of species 2 (unit of mass)"),
    ("sigma2", "1", "--sigma2", "diameter of species 2 (unit of length)"),
    ("n", "1", "--n", "total number density"),
    ("T", "1", "--T", "temperature, k_B = 1"),
)


def _state_parameters():
    P = inspect.Parameter
    params = []
    for name, default, flag, help_ in _STATE_OPTIONS:
        annotation = Optional[str] if default is None else str
        params.append(P(name, P.KEYWORD_ONLY, annotation=annotation,
                        default=typer.Option(default, flag, metavar="FLOAT", help=help_)))
    params += [
        P("dimension", P.KEYWORD_ONLY, annotation=int,
          default=typer.Option(3, "--dimension", "-d", help="3 (spheres) or 2 (disks)")),
        P("cumulants", P.KEYWORD_ONLY, annotation=bool,
          default=typer.Option(True, "--cumulants/--no-cumulants", help="include the HCS cumulants c_i")),
        P("equipartition", P.KEYWORD_ONLY, annotation=bool,
          default=typer.Option(False, "--equipartition", help="force T1 = T2 (gamma = 1)")),
    ]
    return params


@dataclass
class State:
    """A validated state point and approximation, as given on the command line."""

    inputs: dict
    dimension: int
    cumulants: bool
    equipartition: bool

    def evaluate(self):
        return evaluate(**self.inputs, dimension=self.dimension, cumulants=self.cumulants,
                        equipartition=self.equipartition)

    def approximation(self) -> dict:
        return {"dimension": self.dimension, "cumulants": self.cumulants, "equipartition": self.equipartition}

    def payload(self, result, **fields) -> dict:
        """JSON header of a command's output: inputs, approximation, status; then ``fields``."""
        return {"inputs": self.inputs, "approximation": self.approximation(),
                "status": str(result["status_text"].values), "status_code": int(result["status"]), **fields}

    def title(self) -> str:
        i = self.inputs
        return (f"granmix {__version__}: mu={i['mass_ratio']:g} omega={i['size_ratio']:g} x1={i['x1']:g} "
                f"alpha11={i['alpha11']:g} alpha22={i['alpha22']:g} alpha12={i['alpha12']:g}  "
                f"(d={self.dimension}, {'with' if self.cumulants else 'without'} cumulants"
                f"{', equipartition' if self.equipartition else ''})")


def state_inputs(mass_ratio, size_ratio, x1, alpha, alpha11, alpha22, alpha12, m2, sigma2, n, T, dimension,
                 cumulants, equipartition) -> State:
    """Validate the state options (one-line errors naming the parameter and its range)."""
    a11, a22, a12 = _restitution(alpha, alpha11, alpha22, alpha12)
    if alpha is not None:
        _check("alpha", alpha)
    inputs = dict(mass_ratio=mass_ratio, size_ratio=size_ratio, x1=x1, alpha11=a11, alpha22=a22, alpha12=a12,
                  m2=m2, sigma2=sigma2, n=n, T=T)
    for k, v in inputs.items():
        inputs[k] = _check(k, v)
    if dimension not in (2, 3):
        _fail(f"invalid --dimension={dimension}: must be 2 (disks) or 3 (spheres)")
    return State(inputs, dimension, bool(cumulants), bool(equipartition))


def with_state_options(fn):
    """Give a command the state options; it receives them validated as ``state: State``."""
    names = [p.name for p in _state_parameters()]
    own = [p.replace(kind=inspect.Parameter.KEYWORD_ONLY)
           for p in inspect.signature(fn).parameters.values() if p.name != "state"]

    @functools.wraps(fn)
    def command(**kwargs):
        state = state_inputs(**{k: kwargs.pop(k) for k in names})
        return fn(state=state, **kwargs)

    command.__signature__ = inspect.Signature(_state_parameters() + own)
    return command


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
    try:
        from . import analyses as cli_analyses

        cli_analyses.register(app)
    except ImportError:
        pass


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

