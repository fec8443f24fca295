"""Command line for the DSMC validator.

``app`` is a :class:`typer.Typer` meant to be mounted as ``granmix dsmc``; it has
the commands ``hcs`` and ``transport``.  :func:`validate_command` implements ``granmix validate --out
DIR`` (register it with ``main_app.command("validate")(validate_command)``).

Bad input prints one line on stderr naming the parameter and its valid range and
exits with code 2 (no traceback).
"""

from __future__ import annotations

import json
import math
import sys
import time
from pathlib import Path
from typing import Annotated, Optional

import typer

app = typer.Typer(add_completion=False, no_args_is_help=True,
                  help="DSMC simulations of the homogeneous inelastic Boltzmann "
                       "equation of a binary granular mixture.")

ALPHAS = (0.5, 0.7, 0.9, 1.0)
#: Sonine order of the high-order theory column (at alpha = 0.5 the inelastic Sonine series
#: is asymptotic: it oscillates beyond N of about 8, so do not go higher there)
SONINE_ORDER_DEFAULT = 6
#: HCS order of the highest-HCS columns (granmix.models.HCS_ORDER_MAX)
HCS_ORDER_DEFAULT = 4


def theory_columns(sonine_order: int = SONINE_ORDER_DEFAULT, hcs_order: int = HCS_ORDER_DEFAULT
                   ) -> list[tuple[str, dict]]:
    """The theory columns of the DSMC tables: (column name, keyword arguments of
    :func:`granmix.evaluate`).  Every theory number is granmix.evaluate's.

    GMD06 (the default model: first/second Sonine fluxes on the linear first-Sonine HCS,
    i.e. HCS order K = 1), the Sonine-``sonine_order`` fluxes (on the K = 1 HCS), the
    Maxwellian HCS (K = 0), HCS order ``hcs_order`` with the "full" and the "linear"
    closure (GMD06 fluxes), and both high orders together.
    """
    n, k = int(sonine_order), int(hcs_order)
    return [
        ("GMD06 (K=1)", {}),
        (f"Sonine N={n}", {"sonine_order": n}),
        ("K=0", {"hcs_order": 0}),
        (f"K={k} full", {"hcs_order": k, "hcs_closure": "full"}),
        (f"K={k} linear", {"hcs_order": k, "hcs_closure": "linear"}),
        (f"N={n}, K={k} full", {"sonine_order": n, "hcs_order": k, "hcs_closure": "full"}),
    ]


#: the default theory columns (``granmix validate`` takes --sonine-order, --hcs-order)
THEORY_COLUMNS = theory_columns()
#: mole fraction passed to the theory for the tracer limit x1 -> 0
TRACER_X1 = 1e-6


@app.callback()
def _dsmc():
    """DSMC validator of the kinetic theory (homogeneous cooling state, transport)."""


def _fail(msg: str) -> None:
    typer.echo(f"Error: {msg}", err=True)
    raise typer.Exit(code=2)


def _progress_bar(total: int, description: str, enabled: bool = True):
    """A rich progress bar on stderr; returns (context manager, callback)."""
    from contextlib import nullcontext

    if not enabled:
        return nullcontext(), None
    from rich.console import Console
    from rich.progress import (BarColumn, MofNCompleteColumn, Progress, TextColumn,
                               TimeElapsedColumn)

    prog = Progress(TextColumn("{task.description}"), BarColumn(), MofNCompleteColumn(),
                    TimeElapsedColumn(), console=Console(stderr=True), transient=True)
    task = prog.add_task(description, total=total)

    def cb(done, tot):
        prog.update(task, completed=done, total=tot)

    return prog, cb


def _theory(**kw):
    """granmix.evaluate(...) if the theory module exists, else None (lazy import)."""
    try:
        import granmix  # noqa: WPS433 (lazy on purpose)

        evaluate = granmix.evaluate
    except Exception:  # theory not available (yet)
        return None
    try:
        res = evaluate(**kw)
    except Exception as exc:  # pragma: no cover - depends on the theory module
        return {"error": f"{type(exc).__name__}: {exc}"}
    out = {}
    items = res.data_vars.items() if hasattr(res, "data_vars") else dict(res).items()
    for k, v in items:
        try:
            out[str(k)] = float(v)
        except (TypeError, ValueError):
            try:
                out[str(k)] = str(getattr(v, "values", v))
            except Exception:  # pragma: no cover
                pass
    return out


def _check_common(mass_ratio, size_ratio, x1, alpha, alpha11, alpha22, alpha12, dimension,
                  particles, runs, seed):
    from ..inputs import resolve_restitution, validate_scalar
    from ._params import check_int, validate_mixture

    # the rules of granmix.inputs: --alpha or all three of --alpha11/--alpha22/--alpha12
    alphas, names = resolve_restitution(alpha, alpha11, alpha22, alpha12, option_prefix="--")
    a11, a22, a12 = (validate_scalar(names[k], alphas[k], spec_name=k) for k in ("alpha11", "alpha22", "alpha12"))
    p = validate_mixture(mass_ratio, size_ratio, x1, a11, a22, a12, dimension)
    check_int("particles", particles, 4)
    check_int("runs", runs, 1)
    check_int("seed", seed, 0)
    n1 = int(round(x1 * particles))
    if n1 < 2 or particles - n1 < 2:
        raise ValueError(f"particles must give at least 2 particles of each species at "
                         f"x1={x1} (valid: particles >= {math.ceil(2 / min(x1, 1 - x1))})")
    return p


# the state options of the single-state commands (hcs, transport), declared once
MassRatio = Annotated[float, typer.Option("--mass-ratio", help="m1/m2 in (0, inf)")]
SizeRatio = Annotated[float, typer.Option("--size-ratio", help="sigma1/sigma2 in (0, inf)")]
MoleFraction = Annotated[float, typer.Option("--x1", help="mole fraction of species 1 in (0, 1)")]
Alpha = Annotated[Optional[float], typer.Option("--alpha", help="common restitution coefficient in (0, 1]")]
Alpha11 = Annotated[Optional[float], typer.Option("--alpha11", help="restitution 1-1 (with --alpha22/12)")]
Alpha22 = Annotated[Optional[float], typer.Option("--alpha22", help="restitution 2-2")]
Alpha12 = Annotated[Optional[float], typer.Option("--alpha12", help="restitution 1-2")]


@app.command("hcs")
def hcs(
    mass_ratio: MassRatio,
    size_ratio: SizeRatio,
    x1: MoleFraction,
    alpha: Alpha = None,
    alpha11: Alpha11 = None,
    alpha22: Alpha22 = None,
    alpha12: Alpha12 = None,
    dimension: Annotated[int, typer.Option("--dimension", help="2 (disks) or 3 (spheres)")] = 3,
    particles: Annotated[int, typer.Option("--particles", help="particles per run")] = 20000,
    runs: Annotated[int, typer.Option("--runs", help="independent runs (parallel)")] = 4,
    seed: Annotated[int, typer.Option("--seed", help="master seed (>= 0)")] = 0,
    transient: Annotated[float, typer.Option("--transient", help="transient, scaled time")] = 20.0,
    duration: Annotated[float, typer.Option("--duration", help="measurement, scaled time")] = 100.0,
    workers: Annotated[Optional[int], typer.Option("--workers", help="worker processes")] = None,
    theory: Annotated[bool, typer.Option("--theory/--no-theory", help="add granmix.evaluate column")] = False,
    json_out: Annotated[bool, typer.Option("--json", help="print JSON instead of a table")] = False,
):
    """Homogeneous cooling state: temperature ratio, cumulants, cooling rate."""
    from ._params import check_int, check_positive

    try:
        _check_common(mass_ratio, size_ratio, x1, alpha, alpha11, alpha22, alpha12,
                      dimension, particles, runs, seed)
        check_positive("transient", transient) if transient != 0 else None
        check_positive("duration", duration)
        if workers is not None:
            check_int("workers", workers, 1)
    except ValueError as exc:
        _fail(str(exc))
    from .experiments import simulate_hcs

    ctx, cb = _progress_bar(runs, "DSMC HCS runs", enabled=not json_out or sys.stderr.isatty())
    t0 = time.perf_counter()
    try:
        with ctx:
            ds = simulate_hcs(mass_ratio=mass_ratio, size_ratio=size_ratio, x1=x1,
                              alpha=alpha, alpha11=alpha11, alpha22=alpha22,
                              alpha12=alpha12, dimension=dimension, particles=particles,
                              runs=runs, seed=seed, transient=transient, duration=duration,
                              max_workers=workers, progress=cb)
    except ValueError as exc:
        _fail(str(exc))
    wall = time.perf_counter() - t0
    names = ["gamma", "c1", "c2", "a3_1", "a3_2", "zeta_star", "T1_over_T", "T2_over_T"]
    result = {k: {"value": float(ds[k]), "err": float(ds[k + "_err"]),
                  "tau": float(ds[k + "_tau"])} for k in names}
    th = None
    if theory:
        a = ds.attrs
        th = {"with_cumulants": _theory(mass_ratio=mass_ratio, size_ratio=size_ratio, x1=x1,
                                        alpha11=a["alpha11"], alpha22=a["alpha22"],
                                        alpha12=a["alpha12"], dimension=dimension,
                                        cumulants=True)}
    if json_out:
        payload = {"results": result, "attrs": _jsonable(ds.attrs), "wall_time_s": wall}
        if th is not None:
            payload["theory"] = _jsonable(th)
        typer.echo(json.dumps(payload, indent=2))
        return
    from rich.console import Console
    from rich.table import Table

    tab = Table(title=f"DSMC HCS  mu={mass_ratio:g} omega={size_ratio:g} x1={x1:g} "
                      f"alpha=({ds.attrs['alpha11']:g},{ds.attrs['alpha22']:g},"
                      f"{ds.attrs['alpha12']:g}) d={dimension}")
    tab.add_column("quantity")
    tab.add_column("DSMC", justify="right")
    tab.add_column("std. error", justify="right")
    tvals = th.get("with_cumulants") if th else None
    if th is not None:
        tab.add_column("theory", justify="right")
    for k in names:
        row = [k, f"{result[k]['value']:.5f}", f"{result[k]['err']:.5f}"]
        if th is not None:
            tk = {"T1_over_T": "gamma1", "T2_over_T": "gamma2"}.get(k, k)
            val = tvals.get(tk) if isinstance(tvals, dict) else None
            row.append("n/a" if val is None else f"{float(val):.5f}")
        tab.add_row(*row)
    con = Console()
    con.print(tab)
    con.print(f"N={particles} x {runs} runs, {ds.attrs['collisions_per_particle']:.0f} "
              f"collisions/particle measured per run, max momentum drift per step "
              f"{ds.attrs['max_momentum_drift']:.1e}, wall {wall:.1f} s")


@app.command("transport")
def transport(
    mass_ratio: MassRatio,
    size_ratio: SizeRatio,
    x1: MoleFraction,
    alpha: Alpha = None,
    alpha11: Alpha11 = None,
    alpha22: Alpha22 = None,
    alpha12: Alpha12 = None,
    dimension: Annotated[int, typer.Option("--dimension", help="2 (disks) or 3 (spheres)")] = 3,
    particles: Annotated[int, typer.Option("--particles", help="particles per run")] = 20000,
    runs: Annotated[int, typer.Option("--runs", help="independent runs (parallel)")] = 4,
    cycles: Annotated[int, typer.Option("--cycles", help="passes over the experiment groups per run")] = 8,
    seed: Annotated[int, typer.Option("--seed", help="master seed (>= 0)")] = 0,
    amplitude: Annotated[float, typer.Option("--amplitude", help="perturbation amplitude in (0, 1]")] = 0.4,
    extrapolate: Annotated[bool, typer.Option("--extrapolate/--no-extrapolate",
                                              help="Richardson extrapolation to zero amplitude")] = True,
    shape_order: Annotated[int, typer.Option("--shape-order", help="HCS-shape basis functions (0..6)")] = 3,
    workers: Annotated[Optional[int], typer.Option("--workers", help="worker processes")] = None,
    theory: Annotated[bool, typer.Option("--theory/--no-theory", help="add the granmix.evaluate columns")] = False,
    json_out: Annotated[bool, typer.Option("--json", help="print one JSON object instead of a table")] = False,
    quiet: Annotated[bool, typer.Option("--quiet", help="no progress bar on stderr")] = False,
):
    """All Navier-Stokes transport coefficients (D, Dp, D', D'', L, lambda, eta, kappa,
    kappa_T, L_p) by DSMC solution of the first-order Chapman-Enskog equations."""
    from ._params import check_int, check_positive

    try:
        _check_common(mass_ratio, size_ratio, x1, alpha, alpha11, alpha22, alpha12,
                      dimension, particles, runs, seed)
        check_int("cycles", cycles, 1)
        check_positive("amplitude", amplitude)
        if amplitude > 1:
            raise ValueError(f"amplitude must be in (0, 1], got {amplitude!r}")
        if not 0 <= shape_order <= 6:
            raise ValueError(f"shape_order must be an integer in [0, 6], got {shape_order!r}")
        if workers is not None:
            check_int("workers", workers, 1)
        if runs * cycles < 2:
            raise ValueError("runs * cycles must be >= 2 for the error estimate")
    except ValueError as exc:
        _fail(str(exc))
    from .transport import TRANSPORT_NAMES, measure_transport

    ctx, cb = _progress_bar(1, "DSMC transport tasks", enabled=not quiet)
    t0 = time.perf_counter()
    try:
        with ctx:
            ds = measure_transport(mass_ratio=mass_ratio, size_ratio=size_ratio, x1=x1,
                                   alpha=alpha, alpha11=alpha11, alpha22=alpha22,
                                   alpha12=alpha12, dimension=dimension, particles=particles,
                                   runs=runs, cycles=cycles, seed=seed, amplitude=amplitude,
                                   extrapolate=extrapolate, shape_order=shape_order,
                                   max_workers=workers, progress=cb)
    except ValueError as exc:
        _fail(str(exc))
    wall = time.perf_counter() - t0
    payload = {}
    for k in TRANSPORT_NAMES:
        payload[k] = float(ds[k])
        payload[k + "_err"] = float(ds[k + "_err"])
    for k in ("gamma", "zeta_star", "dzeta_dx1", "dgamma_dx1"):
        payload[k] = float(ds[k])
        if k + "_err" in ds:
            payload[k + "_err"] = float(ds[k + "_err"])
    th = None
    if theory:
        a = ds.attrs
        th = {name: _theory(mass_ratio=mass_ratio, size_ratio=size_ratio, x1=x1,
                            alpha11=a["alpha11"], alpha22=a["alpha22"], alpha12=a["alpha12"],
                            dimension=dimension, **kw)
              for name, kw in THEORY_COLUMNS}
    if json_out:
        payload["attrs"] = _jsonable(dict(ds.attrs))
        payload["wall_time_s"] = wall
        if th is not None:
            payload["theory"] = _jsonable({n: ({k: v.get(k) for k in TRANSPORT_NAMES}
                                               if isinstance(v, dict) else v)
                                           for n, v in th.items()})
        typer.echo(json.dumps(_jsonable(payload), indent=2))
        return
    from rich.console import Console
    from rich.table import Table

    tab = Table(title=f"DSMC transport  mu={mass_ratio:g} omega={size_ratio:g} x1={x1:g} "
                      f"alpha=({ds.attrs['alpha11']:g},{ds.attrs['alpha22']:g},"
                      f"{ds.attrs['alpha12']:g}) d={dimension}  (m2 = sigma2 = n = T = 1)")
    tab.add_column("coefficient")
    tab.add_column("DSMC", justify="right")
    tab.add_column("std. error", justify="right")
    if th is not None:
        for name, _ in THEORY_COLUMNS:
            tab.add_column(name, justify="right")
    for k in TRANSPORT_NAMES:
        row = [k, f"{payload[k]:.5g}", f"{payload[k + '_err']:.2g}"]
        if th is not None:
            for name, _ in THEORY_COLUMNS:
                v = th[name].get(k) if isinstance(th[name], dict) else None
                row.append("n/a" if not isinstance(v, float) else f"{v:.5g}")
        tab.add_row(*row)
    con = Console()
    con.print(tab)
    con.print(f"N={particles} x {runs} runs x {cycles} cycles, {ds.attrs['collisions']:.3g} "
              f"collisions, CPU {ds.attrs['cpu_time_s']:.0f} s, wall {wall:.0f} s")


def _jsonable(obj):
    if isinstance(obj, dict):
        return {str(k): _jsonable(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [_jsonable(v) for v in obj]
    try:
        import numpy as np

        if isinstance(obj, np.generic):
            return obj.item()
        if isinstance(obj, np.ndarray):
            return obj.tolist()
    except ImportError:  # pragma: no cover
        pass
    if isinstance(obj, float) and not math.isfinite(obj):
        return None
    return obj


# --------------------------------------------------------------------------- validate
HCS_QUANTITIES = ("gamma", "c1", "c2", "a3_1", "a3_2", "zeta_star")


def validate_command(
    out: Annotated[Path, typer.Option("--out", help="output directory")] = Path("validation"),
    mass_ratios: Annotated[str, typer.Option("--mass-ratios", help="comma separated m1/m2")] = "0.5,1,2,4,10",
    alphas: Annotated[str, typer.Option("--alphas", help="comma separated alpha")] = "0.5,0.7,0.9,1",
    x1: Annotated[float, typer.Option("--x1", help="mole fraction for the HCS scan")] = 0.2,
    size_ratio: Annotated[float, typer.Option("--size-ratio", help="sigma1/sigma2")] = 1.0,
    dimension: Annotated[int, typer.Option("--dimension", help="2 or 3")] = 3,
    particles: Annotated[int, typer.Option("--particles", help="particles per run")] = 10000,
    runs: Annotated[int, typer.Option("--runs", help="independent runs per point")] = 2,
    seed: Annotated[int, typer.Option("--seed", help="master seed")] = 0,
    transport: Annotated[bool, typer.Option("--transport/--no-transport", help="measure tracer D and eta")] = True,
    ce: Annotated[bool, typer.Option("--ce/--no-ce", help="all Navier-Stokes coefficients (measure_transport)")] = True,
    ce_cycles: Annotated[int, typer.Option("--ce-cycles", help="cycles per run of measure_transport")] = 2,
    sonine_order: Annotated[int, typer.Option("--sonine-order", help="Sonine order N of the high-order "
                                              "theory column (<= 8 at alpha = 0.5)")] = SONINE_ORDER_DEFAULT,
    hcs_order: Annotated[int, typer.Option("--hcs-order", help="HCS order K of the highest-HCS "
                                           "theory columns (2..4)")] = HCS_ORDER_DEFAULT,
    workers: Annotated[Optional[int], typer.Option("--workers", help="worker processes")] = None,
    quiet: Annotated[bool, typer.Option("--quiet", help="no progress bar on stderr")] = False,
):
    """Small DSMC campaign drawn against the theory (granmix.evaluate) with error bars."""
    from ._params import check_int, check_positive, validate_mixture

    try:
        mrs = [check_positive("mass_ratios", float(v)) for v in _split(mass_ratios, "mass_ratios")]
        als = [float(v) for v in _split(alphas, "alphas")]
        for a in als:
            validate_mixture(1.0, size_ratio, x1, a, a, a, dimension)
        for mr in mrs:
            validate_mixture(mr, size_ratio, x1, 1, 1, 1, dimension)
        check_int("particles", particles, 100)
        check_int("runs", runs, 1)
        check_int("seed", seed, 0)
        check_int("ce_cycles", ce_cycles, 1)
        from ..models import HCS_ORDER_MAX, SONINE_ORDER_MAX

        if isinstance(sonine_order, bool) or not 1 <= sonine_order <= SONINE_ORDER_MAX:
            raise ValueError(f"invalid --sonine-order={sonine_order!r}: must be an integer in "
                             f"[1, {SONINE_ORDER_MAX}]")
        if isinstance(hcs_order, bool) or not 2 <= hcs_order <= HCS_ORDER_MAX:
            raise ValueError(f"invalid --hcs-order={hcs_order!r}: must be an integer in "
                             f"[2, {HCS_ORDER_MAX}]")
        if ce and runs * ce_cycles < 2:
            raise ValueError("runs * ce_cycles must be >= 2 for the error estimate")
        if workers is not None:
            check_int("workers", workers, 1)
    except ValueError as exc:
        _fail(str(exc))
    run_validation(out, mrs, als, x1=x1, size_ratio=size_ratio, dimension=dimension,
                   particles=particles, runs=runs, seed=seed, transport=transport,
                   workers=workers, ce=ce, ce_cycles=ce_cycles, show_progress=not quiet,
                   columns=theory_columns(sonine_order, hcs_order))


def _split(txt: str, name: str) -> list[str]:
    vals = [v.strip() for v in str(txt).split(",") if v.strip()]
    if not vals:
        raise ValueError(f"{name} must be a non-empty comma separated list of numbers")
    for v in vals:
        try:
            float(v)
        except ValueError:
            raise ValueError(f"{name} must be a comma separated list of numbers, got {v!r}") from None
    return vals


def _theory_columns(columns=None, **kw) -> dict:
    """{column name: granmix.evaluate output (dict) or None} for ``columns`` (default
    :data:`THEORY_COLUMNS`)."""
    out = {}
    for name, extra in (THEORY_COLUMNS if columns is None else columns):
        th = _theory(**kw, **extra)
        out[name] = th if isinstance(th, dict) and "error" not in th else None
    return out


def run_validation(out: Path, mass_ratios, alphas, *, x1=0.2, size_ratio=1.0, dimension=3,
                   particles=10000, runs=2, seed=0, transport=True, workers=None,
                   executor=None, hcs_duration=60.0, diffusion_segments=8,
                   viscosity_relaxations=60, ce=True, ce_cycles=2, ce_kwargs=None,
                   show_progress=True, columns=None) -> dict:
    """Run the campaign, write ``results.json``, ``summary.md`` and figures to ``out``.

    Theory columns: ``columns`` (default :data:`THEORY_COLUMNS`, see :func:`theory_columns`;
    granmix.evaluate with each entry's keyword arguments).  With ``ce`` every
    Navier-Stokes coefficient is measured at the campaign's x1 by
    :func:`granmix.dsmc.measure_transport` (``ce_cycles`` cycles per run, further arguments
    in ``ce_kwargs``)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from .experiments import measure_shear_viscosity, measure_tracer_diffusion, simulate_hcs
    from .transport import TRANSPORT_NAMES, measure_transport

    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    t0 = time.perf_counter()
    hcs_rows = []
    n_tasks = len(mass_ratios) * len(alphas) * (1 + (2 if transport else 0) + (1 if ce else 0))
    ctx, cb = _progress_bar(n_tasks, "validation campaign", enabled=show_progress)
    done = 0

    def tick():
        nonlocal done
        done += 1
        if cb:
            cb(done, n_tasks)

    theory_ok = _theory(mass_ratio=1.0, size_ratio=1.0, x1=0.5, alpha11=0.9, alpha22=0.9,
                        alpha12=0.9, dimension=dimension, cumulants=True)
    theory_ok = theory_ok is not None and "error" not in theory_ok
    columns = THEORY_COLUMNS if columns is None else list(columns)
    cols = [n for n, _ in columns]
    k = 0
    dist_ds = None
    ce_rows = []
    tr_rows = []
    with ctx:
        for mr in mass_ratios:
            for a in alphas:
                ds = simulate_hcs(mass_ratio=mr, size_ratio=size_ratio, x1=x1, alpha=a,
                                  dimension=dimension, particles=particles, runs=runs,
                                  seed=seed + k, duration=hcs_duration, executor=executor,
                                  max_workers=workers)
                k += 1
                if a == min(alphas) and (dist_ds is None or mr == max(mass_ratios)):
                    dist_ds = ds
                row = {"mass_ratio": mr, "alpha": a, "x1": x1, "size_ratio": size_ratio}
                for q in HCS_QUANTITIES:
                    row[q] = float(ds[q])
                    row[q + "_err"] = float(ds[q + "_err"])
                row["theory"] = _jsonable(_theory_columns(
                    columns, mass_ratio=mr, size_ratio=size_ratio, x1=x1, alpha11=a, alpha22=a,
                    alpha12=a, dimension=dimension))
                hcs_rows.append(row)
                tick()
        if transport:
            for mr in mass_ratios:
                for a in alphas:
                    dd = measure_tracer_diffusion(mass_ratio=mr, size_ratio=size_ratio,
                                                  alpha=a, dimension=dimension,
                                                  particles=particles, runs=runs,
                                                  seed=seed + 1000 + k,
                                                  segments=diffusion_segments,
                                                  executor=executor, max_workers=workers)
                    k += 1
                    tick()
                    dv = measure_shear_viscosity(mass_ratio=mr, size_ratio=size_ratio, x1=x1,
                                                 alpha=a, dimension=dimension,
                                                 particles=particles, runs=runs,
                                                 seed=seed + 2000 + k,
                                                 relaxations=viscosity_relaxations,
                                                 executor=executor, max_workers=workers)
                    k += 1
                    tick()
                    row = {"mass_ratio": mr, "alpha": a, "x1_eta": x1,
                           "D": float(dd.D), "D_err": float(dd.D_err),
                           "D_gk": float(dd.D_gk), "D_gk_err": float(dd.D_gk_err),
                           "D_vacf_tail_ratio": float(dd.attrs["vacf_tail_ratio"]),
                           "D_segment_length": float(dd.attrs["segment_length"]),
                           "D_convergence": dd.attrs["convergence"],
                           "eta_tail_fraction": float(dv.attrs["tail_fraction"]),
                           "gamma_tracer": float(dd.gamma),
                           "gamma_tracer_err": float(dd.gamma_err),
                           "eta": float(dv.eta), "eta_err": float(dv.eta_err),
                           "zeta_star": float(dv.zeta_star),
                           "zeta_star_err": float(dv.zeta_star_err)}
                    # tracer limit of the mutual diffusion coefficient (n = 1)
                    thD = _theory_columns(columns, mass_ratio=mr, size_ratio=size_ratio, x1=TRACER_X1,
                                          alpha11=a, alpha22=a, alpha12=a, dimension=dimension)
                    thE = _theory_columns(columns, mass_ratio=mr, size_ratio=size_ratio, x1=x1,
                                          alpha11=a, alpha22=a, alpha12=a, dimension=dimension)
                    row["theory_D"] = {c: (thD[c] or {}).get("D") for c in cols}
                    row["theory_eta"] = {c: (thE[c] or {}).get("eta") for c in cols}
                    row["theory_gamma_tracer"] = {c: (thD[c] or {}).get("gamma") for c in cols}
                    row["theory_status_D"] = {c: (thD[c] or {}).get("status_text") for c in cols}
                    row["theory_status_eta"] = {c: (thE[c] or {}).get("status_text") for c in cols}
                    tr_rows.append(_jsonable(row))
        if ce:
            for mr in mass_ratios:
                for a in alphas:
                    dc = measure_transport(mass_ratio=mr, size_ratio=size_ratio, x1=x1,
                                           alpha=a, dimension=dimension, particles=particles,
                                           runs=runs, cycles=ce_cycles, seed=seed + 3000 + k,
                                           executor=executor, max_workers=workers,
                                           **(ce_kwargs or {}))
                    k += 1
                    tick()
                    row = {"mass_ratio": mr, "alpha": a, "x1": x1}
                    for q in TRANSPORT_NAMES:
                        row[q] = float(dc[q])
                        row[q + "_err"] = float(dc[q + "_err"])
                    row["cpu_time_s"] = float(dc.attrs["cpu_time_s"])
                    th = _theory_columns(columns, mass_ratio=mr, size_ratio=size_ratio, x1=x1,
                                         alpha11=a, alpha22=a, alpha12=a, dimension=dimension)
                    row["theory"] = {c: ({q: (th[c] or {}).get(q)
                                          for q in (*TRANSPORT_NAMES, "status_text")}
                                         if th[c] else None) for c in cols}
                    ce_rows.append(_jsonable(row))
    wall = time.perf_counter() - t0
    results = {"hcs": hcs_rows, "transport": tr_rows, "ce_transport": ce_rows,
               "theory_available": theory_ok, "theory_columns": cols,
               "theory_column_arguments": {n: kw for n, kw in columns},
               "dimension": dimension, "particles": particles, "runs": runs, "seed": seed,
               "wall_time_s": wall}
    (out / "results.json").write_text(json.dumps(_jsonable(results), indent=2))
    _plot_hcs(plt, out, hcs_rows, mass_ratios, cols)
    if dist_ds is not None:
        _plot_distribution(plt, out, dist_ds)
    if tr_rows:
        _plot_transport(plt, out, tr_rows, dimension, cols)
    if ce_rows:
        _plot_ce(plt, out, ce_rows, cols)
    _write_summary(out, results)
    typer.echo(f"validation written to {out} ({wall:.0f} s; theory "
               f"{'available' if theory_ok else 'NOT available (granmix.evaluate missing)'})")
    return results


def _th(row, col, q, key="theory"):
    th = (row.get(key) or {}).get(col)
    if isinstance(th, dict) and th.get(q) is not None:
        try:
            return float(th[q])
        except (TypeError, ValueError):
            return None
    return None


_STYLES = ("-", ":", "--", "-.", (0, (5, 1)), (0, (1, 3)))


def _hcs_plot_columns(cols):
    """The columns that differ in the HCS (the flux Sonine order does not change it)."""
    return [c for c in cols if not c.startswith("Sonine") and not c.startswith("N=")]


def _plot_hcs(plt, out, rows, mass_ratios, cols):
    qs = ("gamma", "c1", "c2", "a3_1", "a3_2", "zeta_star")
    fig, axes = plt.subplots(2, 3, figsize=(14, 8))
    colors = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    cols = _hcs_plot_columns(cols)
    for ci, mr in enumerate(mass_ratios):
        rr = sorted([r for r in rows if r["mass_ratio"] == mr], key=lambda r: r["alpha"])
        al = [r["alpha"] for r in rr]
        col = colors[ci % len(colors)]
        for ax, q in zip(axes.ravel(), qs):
            ax.errorbar(al, [r[q] for r in rr], yerr=[r[q + "_err"] for r in rr], fmt="o",
                        color=col, capsize=3, label=f"DSMC m1/m2={mr:g}")
            for c, ls in zip(cols, _STYLES):
                ys = [_th(r, c, q) for r in rr]
                if all(y is not None for y in ys):
                    ax.plot(al, ys, linestyle=ls, color=col, label=(c if ci == 0 else None))
    for ax, q in zip(axes.ravel(), ("gamma = T1/T2", "c1 = 2 a2,1", "c2 = 2 a2,2", "a3_1",
                                    "a3_2", "zeta*")):
        ax.set_xlabel("alpha")
        ax.set_ylabel(q)
    axes[0, 0].legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(out / "hcs_gamma_cumulants.png", dpi=120)
    plt.close(fig)


def _plot_distribution(plt, out, ds):
    fig, ax = plt.subplots(figsize=(6, 4.4))
    c = ds.c.values
    for sp in (1, 2):
        ax.errorbar(c, ds.phi.sel(species=sp).values, yerr=ds.phi_err.sel(species=sp).values,
                    fmt="o", ms=3, capsize=2, label=f"DSMC species {sp}")
        ax.plot(c, ds.phi_sonine.sel(species=sp).values, "-",
                label=f"first Sonine, c{sp} = {float(ds['c' + str(sp)]):.3f}")
    ax.plot(c, ds.phi_maxwell.values, "k:", label="Maxwellian")
    ax.set_yscale("log")
    ax.set_xlabel("c = |V| / sqrt(2 T_i / m_i)")
    ax.set_ylabel("phi_i(c)")
    a = ds.attrs
    ax.set_title(f"HCS, m1/m2={a['mass_ratio']:g}, x1={a['x1']:g}, alpha={a['alpha12']:g}",
                 fontsize=9)
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(out / "velocity_distributions.png", dpi=120)
    plt.close(fig)


def _plot_transport(plt, out, rows, d, cols):
    from .reference import eta_elastic_hard_spheres, self_diffusion_elastic_hard_spheres

    fig, axes = plt.subplots(1, 2, figsize=(11, 4.4))
    colors = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    mrs = sorted({r["mass_ratio"] for r in rows})
    for ci, mr in enumerate(mrs):
        col = colors[ci % len(colors)]
        rr = sorted([r for r in rows if r["mass_ratio"] == mr], key=lambda r: r["alpha"])
        al = [r["alpha"] for r in rr]
        for ax, q in ((axes[0], "D"), (axes[1], "eta")):
            ax.errorbar(al, [r[q] for r in rr], yerr=[r[q + "_err"] for r in rr], fmt="o",
                        color=col, capsize=3, label=f"DSMC m1/m2={mr:g}")
            for c, ls in zip(cols, _STYLES):
                ys = [(r.get(f"theory_{q}") or {}).get(c) for r in rr]
                if all(y is not None for y in ys):
                    ax.plot(al, ys, linestyle=ls, color=col, label=(c if ci == 0 else None))
    if d == 3:
        axes[0].plot([1.0], [self_diffusion_elastic_hard_spheres()], "k*", ms=10,
                     label="elastic exact, m1=m2")
        axes[1].plot([1.0], [eta_elastic_hard_spheres()], "k*", ms=10,
                     label="elastic exact, m1=m2")
    axes[0].set_title("tracer diffusion D (x1 -> 0)", fontsize=9)
    axes[1].set_title("shear viscosity eta of the mixture", fontsize=9)
    for ax, q in zip(axes, ("D", "eta")):
        ax.set_xlabel("alpha")
        ax.set_ylabel(f"{q}  (m2 = sigma2 = n = T = 1)")
        ax.set_yscale("log")
        ax.legend(fontsize=6)
    fig.tight_layout()
    fig.savefig(out / "transport.png", dpi=120)
    plt.close(fig)


def _plot_ce(plt, out, rows, cols):
    names = ("D", "Dp", "Dprime", "Dpp", "L", "lambda", "eta", "kappa", "L_p")
    fig, axes = plt.subplots(3, 3, figsize=(13, 11))
    colors = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    mrs = sorted({r["mass_ratio"] for r in rows})
    for ax, q in zip(axes.ravel(), names):
        for ci, mr in enumerate(mrs):
            rr = sorted([r for r in rows if r["mass_ratio"] == mr], key=lambda r: r["alpha"])
            al = [r["alpha"] for r in rr]
            col = colors[ci % len(colors)]
            ax.errorbar(al, [r[q] for r in rr], yerr=[r[q + "_err"] for r in rr], fmt="o",
                        color=col, capsize=3, label=f"DSMC m1/m2={mr:g}")
            for c, ls in zip(cols, _STYLES):
                ys = [_th(r, c, q) for r in rr]
                if all(y is not None for y in ys):
                    ax.plot(al, ys, linestyle=ls, color=col, label=(c if ci == 0 else None))
        ax.set_title(q, fontsize=9)
        ax.set_xlabel("alpha")
    axes[0, 0].legend(fontsize=6)
    fig.tight_layout()
    fig.savefig(out / "ce_transport.png", dpi=110)
    plt.close(fig)


def _fmt(v, e=None):
    if v is None:
        return "n/a"
    if e is None:
        return f"{v:.4f}"
    return f"{v:.4f} ± {e:.4f}"


def _flag(row, col, key="theory", status_key=None):
    """The mark " (!)" when the theory point carries a status flag (granmix.evaluate
    status_text), else the empty string."""
    if status_key is not None:
        st = (row.get(status_key) or {}).get(col)
    else:
        st = ((row.get(key) or {}).get(col) or {}).get("status_text")
    return "" if st in (None, "ok") else " (!)"


def _write_summary(out, res):
    cols = res.get("theory_columns") or [n for n, _ in THEORY_COLUMNS]
    args = res.get("theory_column_arguments") or {}
    lines = ["# DSMC validation summary", "",
             f"d = {res['dimension']}, N = {res['particles']} per run, {res['runs']} runs per "
             f"point, seed {res['seed']}, wall {res['wall_time_s']:.0f} s; theory "
             f"{'available' if res['theory_available'] else 'not available'}.", "",
             "Theory columns (granmix.evaluate arguments): "
             + "; ".join(f"{c}: {args.get(c, '?')}" for c in cols)
             + ".  (!): the theory point carries a status flag (granmix.evaluate status_text).", "",
             "## Homogeneous cooling state", ""]
    hcols = _hcs_plot_columns(cols)
    for q in HCS_QUANTITIES:
        lines += [f"### {q}", "", "| m1/m2 | alpha | DSMC | " + " | ".join(hcols) + " |",
                  "|" + "---|" * (3 + len(hcols))]
        for r in res["hcs"]:
            lines.append(f"| {r['mass_ratio']:g} | {r['alpha']:g} | {_fmt(r[q], r[q + '_err'])} | "
                         + " | ".join(_fmt(_th(r, c, q)) + _flag(r, c) for c in hcols) + " |")
        lines.append("")
    if res["transport"]:
        lines += ["## Tracer D (x1 -> 0) and eta (campaign x1); units m2 = sigma2 = n = T = 1", "",
                  "| m1/m2 | alpha | D DSMC (MSD) | D DSMC (GK) | " +
                  " | ".join(f"D {c}" for c in cols) + " |", "|" + "---|" * (4 + len(cols))]
        for r in res["transport"]:
            lines.append(
                f"| {r['mass_ratio']:g} | {r['alpha']:g} | {_fmt(r['D'], r['D_err'])} | "
                f"{_fmt(r['D_gk'], r['D_gk_err'])} | "
                + " | ".join(_fmt((r.get("theory_D") or {}).get(c)) + _flag(r, c, status_key="theory_status_D")
                             for c in cols) + " |")
        lines += ["", "| m1/m2 | alpha | eta DSMC | " + " | ".join(f"eta {c}" for c in cols) + " |",
                  "|" + "---|" * (3 + len(cols))]
        for r in res["transport"]:
            lines.append(
                f"| {r['mass_ratio']:g} | {r['alpha']:g} | {_fmt(r['eta'], r['eta_err'])} | "
                + " | ".join(_fmt((r.get("theory_eta") or {}).get(c))
                             + _flag(r, c, status_key="theory_status_eta") for c in cols) + " |")
        lines.append("")
    if res.get("ce_transport"):
        from .transport import TRANSPORT_NAMES

        lines += ["## All Navier-Stokes coefficients (measure_transport, campaign x1)", "",
                  "| m1/m2 | alpha | coefficient | DSMC | " + " | ".join(cols) + " |",
                  "|" + "---|" * (4 + len(cols))]
        for r in res["ce_transport"]:
            for q in TRANSPORT_NAMES:
                lines.append(f"| {r['mass_ratio']:g} | {r['alpha']:g} | {q} | "
                             f"{r[q]:.4g} ± {r[q + '_err']:.2g} | "
                             + " | ".join(_fmt(_th(r, c, q)) + _flag(r, c) for c in cols) + " |")
    (out / "summary.md").write_text("\n".join(lines) + "\n")


if __name__ == "__main__":  # python -m granmix.dsmc.cli {hcs,validate} ...
    app.command("validate")(validate_command)
    app()
