r"""Analysis commands of the ``granmix`` CLI: ``figures``, ``modes`` and ``onsager``.

:func:`register` is called by :mod:`granmix.cli` once its ``app`` exists.  The commands
only format what :func:`granmix.evaluate`, :mod:`granmix.analyses.stability`,
:mod:`granmix.analyses.onsager` and :mod:`granmix.figures` compute.  Input errors are reported
as one line on stderr with exit code 2 (:class:`granmix.cli.state.InputError`); the shared
state options come from :mod:`granmix.cli.state`.
"""

from __future__ import annotations

import json
import math
from pathlib import Path
from typing import List, Optional

import numpy as np
import typer

from .state import with_state_options

__all__ = ["register", "ONSAGER_MEANINGS"]

ONSAGER_MEANINGS = {
    "L11": "L_11 = m1 m2 rho1 rho2 D / rho^2, (4.6)",
    "L12": "L_12 = -L_11, (4.6)",
    "L21": "L_21 from the 1<->2 swapped mixture; Onsager: L_12 = L_21",
    "L22": "L_22 = -L_21 (species-2 view), (4.6)",
    "L1q": "L_1q = rho T D', coefficient of grad T / T^2 in j_1, (4.6)",
    "Lq1": "L_q1 = T^2 rho1 rho2 D''/(n rho) - (5/2) T rho1 rho2 (m2-m1) D / rho^2, (4.7); Onsager: = L_1q",
    "Lq2": "L_q2 from the swapped mixture; (4.7): L_q2 = -L_q1",
    "Lqq": "L_qq = lambda - (5/2) rho (m2-m1) D'/(m1 m2), (4.7)",
    "C_p": "C_p, coefficient of grad p in j_1, (4.8); Onsager: 0",
    "C_p_prime": "C_p', coefficient of grad p in J_q, (4.9) with erratum E6; Onsager: 0",
    "P": "P, violation of L_1q = L_q1 in the first Sonine approximation (d''_i = 0), (4.13)",
    "Q": "Q = nu0 C_p, violation of C_p = 0, (4.14)",
    "R": "R, violation of C_p' = 0, first Sonine; corrected (4.15), (1+mu)/mu [gamma1-1+mu(1-gamma2)] Q",
    "R_printed": "R as printed in GMD06 (4.15), (1+mu)/mu (gamma1 - mu gamma2) Q (for comparison only)",
    "P_full": "violation of L_1q = L_q1 with the second-Sonine D'' (4.10) (not 0 at alpha = 1: D' is first Sonine)",
    "R_full": "2 (m1+m2) nu0 C_p' / ((d+2) T): violation of C_p' = 0 with the second-Sonine heat flux",
}


def _num(v):
    v = float(v)
    return v if math.isfinite(v) else None


def _fmt(v) -> str:
    v = float(v)
    if math.isnan(v):
        return "nan"
    if math.isinf(v):
        return "inf" if v > 0 else "-inf"
    return f"{v:.6g}"


def _opt(default, flag, help_, metavar="FLOAT"):
    return typer.Option(default, flag, metavar=metavar, help=help_)


def figures_command(
    out: Path = typer.Option(..., "--out", "-o", help="output directory (created)"),
    fmt: Optional[List[str]] = typer.Option(None, "--format", "-f",
                                            help="image format, repeatable (default: png and pdf)"),
):
    """Draw GMD06 Figs. 1-10 (images, CSV of the plotted data, JSON of the conditions)."""
    from .. import figures
    from .state import fail as _fail

    formats = [f.lower().lstrip(".") for f in (fmt or ["png", "pdf"])]
    ok = figures.supported_formats()
    bad = [f for f in formats if f not in ok]
    if bad:
        _fail(f"invalid --format={bad[0]!r}: choose from {', '.join(ok)}")
    if out.exists() and not out.is_dir():
        _fail(f"--out {out}: exists and is not a directory")
    try:
        written = figures.draw_all(out, formats=tuple(dict.fromkeys(formats)))
    except OSError as exc:
        _fail(f"cannot write figures to {out}: {exc.strerror or exc}")
    for p in written:
        typer.echo(str(p))


def modes_command(
    state,
    kmax: str = _opt("1.5", "--kmax", "largest reduced wave number k l_H (> 0)"),
    nk: int = typer.Option(31, "--nk", help="number of wave numbers from 0 to kmax (>= 2)"),
    plot: Optional[Path] = typer.Option(None, "--plot", help="save the dispersion relation (png, pdf, svg, ...)"),
    as_json: bool = typer.Option(False, "--json", help="print JSON instead of a table"),
):
    """Hydrodynamic modes s(k) of the HCS (GMD06 Sec. V), critical wave numbers, stable box."""
    from ..analyses import stability
    from ..inputs import mean_free_path, sigma12
    from .state import fail as _fail

    inputs, dimension = state.inputs, state.dimension
    try:
        kmax_v = float(kmax)
    except ValueError:
        kmax_v = float("nan")
    if not (math.isfinite(kmax_v) and kmax_v > 0):
        _fail(f"invalid kmax={kmax!r}: must be a finite number in (0, inf)")
    if not 2 <= nk <= 10001:
        _fail(f"invalid nk={nk}: must be an integer in [2, 10001]")
    if plot is not None:
        from .. import figures

        suffix = plot.suffix.lstrip(".").lower()
        if suffix not in figures.supported_formats():
            _fail(f"invalid --plot {plot}: the file suffix must be one of {', '.join(figures.supported_formats())}")
    r = state.evaluate()
    status_text = str(r["status_text"].values)
    if not math.isfinite(float(r["zeta_star"])):
        _fail(f"no homogeneous cooling state for these inputs (status {status_text})")
    k = np.linspace(0.0, kmax_v, nk)
    # Track the branches on a refined grid (nearest-neighbour tracking can swap two real
    # branches between widely spaced k) and report every m-th point.
    m = max(1, -(-2000 // (nk - 1)))
    s, _ = stability.longitudinal_modes(r, np.linspace(0.0, kmax_v, (nk - 1) * m + 1))
    s = s[::m]
    s_perp = np.asarray(stability.transverse_mode(k, float(r["zeta_star"]), float(r["eta_star"])), dtype=float)
    kperp, kpar = float(r["k_perp_c"]), float(r["k_par_c"])
    lam_perp = float(stability.critical_wavelength(kperp)) if math.isfinite(kperp) else float("nan")
    lam_par = float(stability.critical_wavelength(kpar)) if math.isfinite(kpar) else float("nan")
    box_lh, box = (float(v) for v in stability.max_stable_box(r))
    box_sigma2 = box / inputs["sigma2"]
    l_h = float(mean_free_path(inputs["n"], sigma12(inputs["size_ratio"], inputs["sigma2"]), dimension))
    if plot is not None:
        from .. import figures

        data = figures.dispersion_data(r, np.linspace(0.0, kmax_v, max(nk, 401)))
        try:
            figures.render(data, plot)
        except OSError as exc:
            _fail(f"cannot write {plot}: {exc.strerror or exc}")
    if as_json:
        payload = state.payload(r, **{
            "zeta_star": _num(r["zeta_star"]),
            "eta_star": _num(r["eta_star"]),
            "k": [float(v) for v in k],
            "longitudinal_real": [[float(v) for v in row] for row in s.real],
            "longitudinal_imag": [[float(v) for v in row] for row in s.imag],
            "transverse": [float(v) for v in s_perp],
            "k_perp_c": _num(kperp),
            "k_par_c": _num(kpar),
            "critical_wavelength_perp_over_lH": _num(lam_perp),
            "critical_wavelength_par_over_lH": _num(lam_par),
            "max_stable_box_over_lH": _num(box_lh),
            "max_stable_box_over_sigma2": _num(box_sigma2),
            "mean_free_path_lH_over_sigma2": _num(l_h / inputs["sigma2"]),
            "notes": "k in units of 1/l_H, l_H = 1/(sqrt(pi) n sigma12^(d-1)); s in units of nu_H = v0/l_H; "
                     "null = not finite (inf for an elastic system: no instability)",
        })
        typer.echo(json.dumps(payload, indent=2))
        if plot is not None:
            typer.echo(f"wrote {plot}", err=True)
        return
    from rich.console import Console
    from rich.table import Table

    console = Console(width=160, markup=False, highlight=False)
    table = Table(title=state.title()
                  + f"\nstatus: {status_text}; zeta*={_fmt(r['zeta_star'])}, eta*={_fmt(r['eta_star'])}",
                  title_justify="left")
    table.add_column("k l_H", justify="right")
    for j in range(4):
        table.add_column(f"Re s{j + 1}", justify="right")
        table.add_column(f"Im s{j + 1}", justify="right")
    table.add_column("s_perp", justify="right")
    for i in range(k.size):
        row = [_fmt(k[i])]
        for j in range(4):
            row += [_fmt(s[i, j].real), _fmt(s[i, j].imag)]
        table.add_row(*row, _fmt(s_perp[i]))
    console.print(table)
    console.print("s1..s4: longitudinal modes (rho, theta, Pi, w_par), tracked in k; at k = 0 they are "
                  "(-zeta*/2, 0, 0, +zeta*/2), eq. (5.14). s_perp = zeta*/2 - eta* k^2 (twice, shear), eq. (5.6).")
    console.print(f"k_perp_c = {_fmt(kperp)}   (shear modes grow for k < k_perp_c, eq. (5.25))")
    console.print(f"k_par_c  = {_fmt(kpar)}   (largest k with a growing longitudinal mode)")
    console.print(f"critical wavelength 2 pi/k_c: {_fmt(lam_perp)} l_H (shear), {_fmt(lam_par)} l_H (longitudinal)")
    console.print(f"largest linearly stable periodic box: L_max = {_fmt(box_lh)} l_H = {_fmt(box_sigma2)} sigma2 "
                  f"(l_H = {_fmt(l_h / inputs['sigma2'])} sigma2 at n = {inputs['n']:g})")
    if plot is not None:
        console.print(f"wrote {plot}")


def onsager_command(
    state,
    as_json: bool = typer.Option(False, "--json", help="print JSON instead of a table"),
):
    """Onsager phenomenological coefficients (4.6)-(4.9) and the violations P, Q, R (GMD06 Sec. IV)."""
    from ..analyses import onsager
    from ..api import onsager_coefficients

    r = state.evaluate()
    status_text = str(r["status_text"].values)
    c = onsager_coefficients(r)
    values = {k: float(c[k]) for k in ("L11", "L12", "L21", "L22", "L1q", "Lq1", "Lq2", "Lqq", "C_p", "C_p_prime")}
    for k in ("P", "Q", "R"):
        values[k] = float(r[k])
    values["R_printed"] = float(onsager.onsager_r_printed(float(r["input_mass_ratio"]), float(r["gamma1"]),
                                                          float(r["gamma2"]), float(r["Q"])))
    for k in ("P_full", "R_full"):
        values[k] = float(r[k])
    if as_json:
        payload = state.payload(r, outputs={k: _num(v) for k, v in values.items()}, meanings=ONSAGER_MEANINGS)
        typer.echo(json.dumps(payload, indent=2))
        return
    from rich.console import Console
    from rich.table import Table

    table = Table(title=state.title() + f"\nstatus: {status_text}",
                  title_justify="left")
    table.add_column("quantity")
    table.add_column("value", justify="right")
    table.add_column("meaning (GMD06 equation)")
    for k, v in values.items():
        table.add_row(k, f"{v:.10g}" if math.isfinite(v) else "nan", ONSAGER_MEANINGS[k])
    console = Console(width=160, markup=False, highlight=False)
    console.print(table)
    console.print("Elastic gases (all alpha = 1): L12 = L21, L1q = Lq1, C_p = C_p' = 0, P = Q = R = 0 "
                             "(eq. (4.4)); P_full differs from 0 even then, because D' is a first-Sonine and D'' "
                             "a second-Sonine result.")


def register(app: typer.Typer) -> None:
    """Add the ``figures``, ``modes`` and ``onsager`` commands to ``app``."""
    app.command("figures")(figures_command)

    app.command("modes")(with_state_options(modes_command))
    app.command("onsager")(with_state_options(onsager_command))
