r"""The figures of Garzó, Montanero & Dufty (2006) ("GMD06"), Figs. 1–10.

Presentation only: every number plotted here comes from :func:`granmix.evaluate`,
:mod:`granmix.analyses.stability` or :mod:`granmix.analyses.onsager`; this module only selects, normalizes
(divides by the elastic value where the caption says so) and draws.

Each figure has a *data* function (``fig1_data`` ... ``fig10_data``) returning a
:class:`FigureData` (abscissa, curves, per-point status, labels) and a *draw* function
(``fig1`` ... ``fig10``) that writes ``figN.<format>`` for each requested format plus
``figN.csv`` (the plotted data: ``alpha`` or ``k``, one column per curve, then one
``status_...`` column per curve) and ``figN.json`` (conditions and notes).
:func:`draw_all` draws all ten.

Matplotlib is used through :class:`matplotlib.figure.Figure` with the Agg canvas, so
importing this module never changes the user's pyplot backend.

Conditions (GMD06 Secs. III–V): :math:`x_1 = 0.2`, :math:`\omega = \sigma_1/\sigma_2 = 1`,
common restitution coefficient :math:`\alpha_{11} = \alpha_{22} = \alpha_{12} = \alpha`,
:math:`0.5 \le \alpha \le 1`, :math:`d = 3`.

>>> d = fig4_data(alpha=[0.7, 1.0])
>>> [c.column for c in d.curves][:2]
['kappa_ratio_mu0.5_full', 'kappa_ratio_mu0.5_c0']
>>> float(d.curves[0].y[-1])
1.0
"""

from __future__ import annotations

import csv
import json
import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable, Sequence

import numpy as np

from .analyses import stability
from . import status as st
from .api import evaluate
from .analyses.onsager import onsager_r_printed

__all__ = [
    "X1",
    "OMEGA",
    "ALPHA",
    "K_FIG10",
    "Curve",
    "FigureData",
    "FIGURES",
    "draw",
    "draw_all",
    "render",
    "write_csv",
    "write_json",
    "dispersion_data",
    "supported_formats",
    "fig4b",
    "fig4b_data",
] + [f"fig{i}" for i in range(1, 11)] + [f"fig{i}_data" for i in range(1, 11)]

X1 = 0.2
"""Mole fraction of the dilute species 1 in every figure."""
OMEGA = 1.0
"""Size ratio sigma1/sigma2 in every figure."""
ALPHA = np.linspace(0.5, 1.0, 101)
"""Default abscissa of Figs. 1–9 (step 0.005)."""
K_FIG10 = np.linspace(0.0, 1.5, 601)
"""Default wave numbers k l_H of Fig. 10."""

_LETTERS = "abc"
_COLORS = ("C0", "C1", "C2", "C3", "C4")
_SOURCE = "Garzó, Montanero & Dufty, Phys. Fluids 18, 083305 (2006)"


@dataclass
class Curve:
    """One plotted curve.

    ``column`` is its CSV column name, ``label`` its legend text (mathtext), ``status`` the
    per-point status bitmask of the evaluation it comes from (0 = ok) and ``status_text``
    the matching flag names.
    """

    column: str
    label: str
    y: np.ndarray
    status: np.ndarray
    status_text: np.ndarray
    style: dict = field(default_factory=dict)


@dataclass
class FigureData:
    """Everything one figure shows (and writes to its CSV)."""

    name: str
    title: str
    xname: str
    x: np.ndarray
    xlabel: str
    ylabel: str
    curves: list
    note: str = ""
    zero_line: bool = False
    vlines: list = field(default_factory=list)  # (x, label, style)
    meta: dict = field(default_factory=dict)
    zoom: tuple | None = None  # (ymin, ymax) of a second, zoomed panel (same data)


# ----------------------------------------------------------------------------------------
# helpers (selection and normalization only)
# ----------------------------------------------------------------------------------------


def _state(mu, alpha, **opts):
    return evaluate(mu, OMEGA, X1, alpha=np.asarray(alpha, dtype=float), **opts)


def _curve(column, label, y, r, **style):
    return Curve(column, label, np.asarray(y, dtype=float), np.asarray(r["status"].values),
                 np.asarray(r["status_text"].values, dtype=object), style)


def _normalized(name, mu, alpha, **opts):
    """``name(alpha)/name(1)`` and the evaluation it came from (status of both combined)."""
    r = _state(mu, alpha, **opts)
    r1 = evaluate(mu, OMEGA, X1, alpha=1.0, **opts)
    y = np.asarray(r[name].values, dtype=float) / float(r1[name])
    if int(r1["status"]) != 0:  # a bad elastic reference spoils every point of the curve
        code = np.asarray(r["status"].values) | int(r1["status"])
        r = r.copy()
        r["status"] = (r["status"].dims, code)
        r["status_text"] = (r["status_text"].dims, np.asarray(st.describe(code), dtype=object))
    return y, r


def _mu_label(k, mu):
    return rf"({_LETTERS[k]}) $\mu={mu:g}$"


def _ratio_figure(name, output, symbol, mus, alpha, *, dashed=None, title, note=""):
    """Figs. 1, 2, 4, 5: ``output(alpha)/output(1)``; ``dashed`` = 'c0' adds c_i = 0 curves."""
    alpha = np.asarray(ALPHA if alpha is None else alpha, dtype=float)
    curves = []
    for k, mu in enumerate(mus):
        y, r = _normalized(output, mu, alpha)
        curves.append(_curve(f"{name}_mu{mu:g}_full", _mu_label(k, mu), y, r, color=_COLORS[k], ls="-"))
        if dashed == "c0":
            y0, r0 = _normalized(output, mu, alpha, cumulants=False)
            curves.append(_curve(f"{name}_mu{mu:g}_c0", _mu_label(k, mu) + r", $c_1=c_2=0$", y0, r0,
                                 color=_COLORS[k], ls="--"))
    return FigureData(name=name, title=title, xname="alpha", x=alpha, xlabel=r"$\alpha$",
                      ylabel=symbol, curves=curves, note=note)


def _status_flags(curves) -> dict:
    out = {}
    for c in curves:
        bad = np.asarray(c.status) != 0
        if bad.any():
            out[c.column] = sorted({str(t) for t in np.asarray(c.status_text)[bad]})
    return out


# ----------------------------------------------------------------------------------------
# data of each figure
# ----------------------------------------------------------------------------------------


def fig1_data(alpha=None) -> FigureData:
    r"""Fig. 1: :math:`D(\alpha)/D(1)`, :math:`\mu = 0.5, 1, 4`; dashed :math:`c_1 = c_2 = 0`."""
    d = _ratio_figure("D_ratio", "D", r"$D(\alpha)/D(1)$", (0.5, 1.0, 4.0), alpha, dashed="c0",
                      title="GMD06 Fig. 1: mutual diffusion coefficient",
                      note=r"solid: with cumulants $c_i$; dashed: $c_1=c_2=0$")
    d.name = "fig1"
    return d


def fig2_data(alpha=None) -> FigureData:
    r"""Fig. 2: :math:`D_p(\alpha)/D_p(1)`, :math:`\mu = 0.5, 2, 4` (full theory)."""
    d = _ratio_figure("Dp_ratio", "Dp", r"$D_p(\alpha)/D_p(1)$", (0.5, 2.0, 4.0), alpha,
                      title="GMD06 Fig. 2: pressure diffusion coefficient",
                      note=r"with cumulants $c_i$")
    d.name = "fig2"
    return d


def fig3_data(alpha=None) -> FigureData:
    r"""Fig. 3: :math:`D'^*(\alpha)`, :math:`\mu = 0.5, 2, 4`; dashed :math:`\gamma = 1`."""
    alpha = np.asarray(ALPHA if alpha is None else alpha, dtype=float)
    curves = []
    for k, mu in enumerate((0.5, 2.0, 4.0)):
        r = _state(mu, alpha)
        curves.append(_curve(f"Dprime_star_mu{mu:g}_full", _mu_label(k, mu), r["Dprime_star"].values, r,
                             color=_COLORS[k], ls="-"))
        re = _state(mu, alpha, equipartition=True)
        curves.append(_curve(f"Dprime_star_mu{mu:g}_gamma1", _mu_label(k, mu) + r", $\gamma=1$",
                             re["Dprime_star"].values, re, color=_COLORS[k], ls="--"))
    return FigureData(name="fig3", title="GMD06 Fig. 3: thermal diffusion coefficient", xname="alpha",
                      x=alpha, xlabel=r"$\alpha$", ylabel=r"$D'^{*}(\alpha)$", curves=curves,
                      note=r"solid: $T_1\neq T_2$ (full theory); dashed: $\gamma=T_1/T_2=1$", zero_line=True,
                      zoom=(-0.06, 0.6))


def fig4_data(alpha=None) -> FigureData:
    r"""Fig. 4: :math:`\kappa(\alpha)/\kappa(1)`, :math:`\mu = 0.5, 1, 4`; dashed :math:`c_i = 0`."""
    d = _ratio_figure("kappa_ratio", "kappa", r"$\kappa(\alpha)/\kappa(1)$", (0.5, 1.0, 4.0), alpha,
                      dashed="c0", title="GMD06 Fig. 4: thermal conductivity",
                      note=r"solid: with cumulants $c_i$; dashed: $c_1=c_2=0$")
    d.name = "fig4"
    return d


def fig4b_data(alpha=None) -> FigureData:
    r"""Companion of Fig. 4: :math:`\bar\kappa(\alpha)/\bar\kappa(1)`, :math:`\bar\kappa = \kappa + nL_p`.

    :math:`\bar\kappa` is the coefficient of :math:`-\nabla T` when the heat flow is written
    with :math:`\nabla T, \nabla n` (GMD06 (2.21)); for one gas it is the BDKS thermal
    conductivity, which grows with dissipation.  GMD06's description of Fig. 4 fits this
    quantity, not :math:`\kappa` of (2.18) (see docs/figures.md).
    """
    d = _ratio_figure("kappa_bar_ratio", "kappa_bar", r"$\bar\kappa(\alpha)/\bar\kappa(1)$, "
                      r"$\bar\kappa=\kappa+nL_p$", (0.5, 1.0, 4.0), alpha,
                      dashed="c0", title=r"Fig. 4 companion: $\bar\kappa = \kappa + n L_p$ (GMD06 (2.21))",
                      note=r"solid: with cumulants $c_i$; dashed: $c_1=c_2=0$")
    d.name = "fig4b"
    return d


def fig5_data(alpha=None) -> FigureData:
    r"""Fig. 5: :math:`\kappa_T(\alpha)/\kappa_T(1)`, :math:`\mu = 0.5, 2, 4`."""
    d = _ratio_figure("kappa_T_ratio", "kappa_T", r"$\kappa_T(\alpha)/\kappa_T(1)$", (0.5, 2.0, 4.0), alpha,
                      title="GMD06 Fig. 5: Dufour coefficient", note=r"with cumulants $c_i$")
    d.name = "fig5"
    d.zero_line = True
    return d


def fig6_data(alpha=None) -> FigureData:
    r"""Fig. 6: :math:`L_p^*(\alpha)`, :math:`\mu = 0.5, 1, 4` (normalization of erratum E4)."""
    alpha = np.asarray(ALPHA if alpha is None else alpha, dtype=float)
    curves = []
    for k, mu in enumerate((0.5, 1.0, 4.0)):
        r = _state(mu, alpha)
        curves.append(_curve(f"Lp_star_mu{mu:g}", _mu_label(k, mu), r["Lp_star"].values, r,
                             color=_COLORS[k], ls="-"))
    return FigureData(name="fig6", title="GMD06 Fig. 6: pressure coefficient of the heat flow", xname="alpha",
                      x=alpha, xlabel=r"$\alpha$",
                      ylabel=r"$L_p^*(\alpha) = -\left[\frac{5}{2}\frac{T}{(m_1+m_2)\nu_0}\right]^{-1} L_p$",
                      curves=curves, note=r"with cumulants $c_i$", zero_line=True)


def _onsager_figure(name, output, symbol, alpha, title):
    alpha = np.asarray(ALPHA if alpha is None else alpha, dtype=float)
    curves = []
    for k, mu in enumerate((0.5, 2.0, 4.0)):
        r = _state(mu, alpha)
        curves.append(_curve(f"{output}_mu{mu:g}", _mu_label(k, mu), r[output].values, r,
                             color=_COLORS[k], ls="-"))
    return FigureData(name=name, title=title, xname="alpha", x=alpha, xlabel=r"$\alpha$", ylabel=symbol,
                      curves=curves, note=r"first Sonine, with cumulants $c_i$", zero_line=True)


def fig7_data(alpha=None) -> FigureData:
    r"""Fig. 7: Onsager violation :math:`P(\alpha)` (4.13), :math:`\mu = 0.5, 2, 4`."""
    return _onsager_figure("fig7", "P", r"$P(\alpha)$", alpha,
                           r"GMD06 Fig. 7: violation of $L_{1q}=L_{q1}$")


def fig8_data(alpha=None) -> FigureData:
    r"""Fig. 8: Onsager violation :math:`Q(\alpha)` (4.14), :math:`\mu = 0.5, 2, 4`."""
    return _onsager_figure("fig8", "Q", r"$Q(\alpha)$", alpha, r"GMD06 Fig. 8: violation of $C_p=0$")


def fig9_data(alpha=None) -> FigureData:
    r"""Fig. 9: :math:`R(\alpha)`: corrected (solid) and GMD06's printed (4.15) (dotted)."""
    d = _onsager_figure("fig9", "R", r"$R(\alpha)$", alpha, r"GMD06 Fig. 9: violation of $C_p'=0$")
    printed = []
    for k, mu in enumerate((0.5, 2.0, 4.0)):
        r = _state(mu, d.x)
        y = onsager_r_printed(np.asarray(r["input_mass_ratio"].values), np.asarray(r["gamma1"].values),
                              np.asarray(r["gamma2"].values), np.asarray(r["Q"].values))
        printed.append(_curve(f"R_printed_mu{mu:g}", _mu_label(k, mu) + r", printed (4.15)", y, r,
                              color=_COLORS[k], ls=":"))
    d.curves = d.curves + printed
    d.note = (r"solid: $R$ corrected, $\frac{1+\mu}{\mu}[\gamma_1-1+\mu(1-\gamma_2)]Q$;"
              "\n" r"dotted: GMD06 (4.15) as printed, $\frac{1+\mu}{\mu}(\gamma_1-\mu\gamma_2)Q$")
    return d


def dispersion_data(result, k, *, name="modes", title=None) -> FigureData:
    r"""Dispersion relation of one state: real parts of the four longitudinal modes and the
    transverse (shear) mode, with vertical markers at :math:`k_\parallel^c` and :math:`k_\perp^c`.

    Parameters
    ----------
    result : xarray.Dataset
        A scalar output of :func:`granmix.evaluate`.
    k : array_like
        Increasing reduced wave numbers :math:`k\ell_H` (start at 0).

    Returns
    -------
    FigureData
        Curves ``Re_s1``..``Re_s4`` (tracked branches, numbered by their :math:`k = 0` values
        :math:`-\zeta^*/2, 0, 0, \zeta^*/2`), ``Re_s_perp`` and, not drawn but written to the
        CSV, ``Im_s1``..``Im_s4``.
    """
    k = np.asarray(k, dtype=float)
    s, _ = stability.longitudinal_modes(result, k)
    zeta = float(result["zeta_star"])
    s_perp = np.asarray(stability.transverse_mode(k, zeta, float(result["eta_star"])), dtype=float)
    status = np.full(k.shape, int(result["status"]))
    text = np.full(k.shape, str(result["status_text"].values), dtype=object)
    k0 = [r"$-\zeta^*/2$", "$0$", "$0$", r"$+\zeta^*/2$"]
    complex_from = {}
    curves = []
    for j in range(4):
        im = np.abs(s[:, j].imag) > 1e-12 * max(1.0, float(np.max(np.abs(s[:, j]))))
        lab = rf"$\mathrm{{Re}}\,s_{j + 1}$ ($s_{j + 1}(0)=${k0[j]})"
        if im.any():
            complex_from[f"s{j + 1}"] = float(k[np.argmax(im)])
        curves.append(Curve(f"Re_s{j + 1}", lab, s[:, j].real.copy(), status, text,
                            dict(color=_COLORS[j], ls=("-", "--", "-", "-")[j], lw=1.6)))
    if complex_from:
        kc = min(complex_from.values())
        for c in curves:
            if c.column[3:] in complex_from:
                c.label += rf", complex pair for $k\gtrsim{kc:.3g}$"
    curves.append(Curve("Re_s_perp", r"$s_\perp=\zeta^*/2-\eta^*k^2$ (shear, twice)", s_perp, status, text,
                        dict(color="k", ls="-.", lw=1.4)))
    hidden = [Curve(f"Im_s{j + 1}", f"Im s{j + 1}", s[:, j].imag.copy(), status, text, {"hidden": True})
              for j in range(4)]
    kpar, kperp = float(result["k_par_c"]), float(result["k_perp_c"])
    inp = {n: float(result["input_" + n]) for n in ("mass_ratio", "size_ratio", "x1", "alpha11", "alpha22",
                                                     "alpha12")}
    if title is None:
        a = inp["alpha11"]
        same = inp["alpha11"] == inp["alpha22"] == inp["alpha12"]
        alpha_txt = rf"$\alpha={a:g}$" if same else (rf"$\alpha_{{11}}={inp['alpha11']:g}$, "
                                                       rf"$\alpha_{{22}}={inp['alpha22']:g}$, "
                                                       rf"$\alpha_{{12}}={inp['alpha12']:g}$")
        title = (rf"Dispersion relations: {alpha_txt}, $x_1={inp['x1']:g}$, $\omega={inp['size_ratio']:g}$, "
                 rf"$\mu={inp['mass_ratio']:g}$")
    vlines = []
    if math.isfinite(kpar) and kpar > 0:
        vlines.append((kpar, rf"$k_\parallel^c={kpar:.4g}$", dict(color="C3", ls=":", lw=1.2)))
    if math.isfinite(kperp) and kperp > 0:
        vlines.append((kperp, rf"$k_\perp^c={kperp:.4g}$", dict(color="k", ls=":", lw=1.2)))
    meta = {"inputs": inp, "model": result.attrs.get("model"), "dimension": int(result.attrs.get("dimension", 3)),
            "cumulants": bool(result.attrs.get("cumulants", 1)), "status": str(result["status_text"].values),
            "zeta_star": zeta, "eta_star": float(result["eta_star"]), "k_par_c": kpar, "k_perp_c": kperp,
            "complex_pair_from_k": complex_from,
            "k0_modes_expected": [-zeta / 2, 0.0, 0.0, zeta / 2],
            "k0_modes": [float(v) for v in s[0].real] if k.size and k[0] == 0 else None}
    return FigureData(name=name, title=title, xname="k", x=k, xlabel=r"$k\ell_H$",
                      ylabel=r"$\mathrm{Re}\,s(k)$ (units of $\nu_H$)", curves=curves + hidden,
                      note="longitudinal modes tracked continuously in $k$", zero_line=True, vlines=vlines,
                      meta=meta)


def fig10_data(k=None) -> FigureData:
    r"""Fig. 10: dispersion relations at :math:`\alpha = 0.9`, :math:`x_1 = 0.2`, :math:`\omega = 1`,
    :math:`\mu = 4`, :math:`0 \le k\ell_H \le 1.5`."""
    r = evaluate(4.0, OMEGA, X1, alpha=0.9)
    d = dispersion_data(r, K_FIG10 if k is None else k, name="fig10")
    d.title = "GMD06 Fig. 10: " + d.title
    return d


# ----------------------------------------------------------------------------------------
# drawing and writing
# ----------------------------------------------------------------------------------------


def supported_formats() -> list[str]:
    """Image formats the Agg/PDF/SVG canvases can write (``png``, ``pdf``, ``svg``, ...)."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg

    return sorted(FigureCanvasAgg.get_supported_filetypes())


def _wrap(text: str, width: int = 60) -> str:
    import textwrap

    return "\n".join(textwrap.wrap(text.replace("|", ", "), width))


def _plot(data: FigureData, ax, ylim=None) -> None:
    any_bad = np.zeros(data.x.shape, dtype=bool)
    bad_flags = set()
    for c in data.curves:
        if c.style.get("hidden"):
            continue
        style = {k: v for k, v in c.style.items() if k != "hidden"}
        style.setdefault("lw", 1.8)
        ax.plot(data.x, c.y, label=c.label, **style)
        bad = np.asarray(c.status) != 0
        if bad.any():
            any_bad |= bad
            bad_flags |= {str(t) for t in np.asarray(c.status_text)[bad]}
            ax.plot(data.x[bad], np.where(np.isfinite(c.y[bad]), c.y[bad], np.nan), ls="none", marker="x",
                    ms=5, color=style.get("color", "r"), mew=1.2)
    if any_bad.any():
        # shade every abscissa with a flagged point (covers NaN outputs too)
        xs = data.x
        edges = np.r_[xs[0], 0.5 * (xs[1:] + xs[:-1]), xs[-1]] if xs.size > 1 else np.r_[xs, xs]
        first = True
        for i in np.flatnonzero(any_bad):
            ax.axvspan(edges[i], edges[i + 1], color="r", alpha=0.12, lw=0,
                       label=("status not ok (x, shaded): " + _wrap(" / ".join(sorted(bad_flags)))) if first else None)
            first = False
    for xv, lab, style in data.vlines:
        ax.axvline(xv, label=lab, **style)
    if data.zero_line:
        ax.axhline(0.0, color="0.6", lw=0.6, zorder=0)
    ax.set_xlabel(data.xlabel)
    ax.set_ylabel(data.ylabel)
    ax.set_xlim(float(np.min(data.x)), float(np.max(data.x)))
    if ylim is not None:
        ax.set_ylim(*ylim)
        ax.set_title(data.title + f" (zoom: {ylim[0]:g} to {ylim[1]:g})", fontsize=9)
    else:
        ax.set_title(data.title, fontsize=9)
    ax.grid(True, lw=0.3, alpha=0.5)
    leg = ax.legend(fontsize=7, title=data.note or None, title_fontsize=7, loc="best", framealpha=0.85)
    leg._legend_box.align = "left"


def render(data: FigureData, path) -> Path:
    """Draw ``data`` into the image file ``path`` (format from the suffix); returns ``path``."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    path = Path(path)
    fmt = path.suffix.lstrip(".").lower() or "png"
    ncols = 1 if data.zoom is None else 2
    fig = Figure(figsize=(6.4 * ncols, 4.8), dpi=120, layout="constrained")
    FigureCanvasAgg(fig)
    _plot(data, fig.add_subplot(1, ncols, 1))
    if data.zoom is not None:
        _plot(data, fig.add_subplot(1, ncols, 2), ylim=data.zoom)
    metadata = {"Creator": "granmix.figures"}
    if fmt == "pdf":
        metadata["CreationDate"] = None
    elif fmt == "png":
        metadata = {"Software": "granmix.figures"}
    elif fmt not in ("svg", "ps", "eps"):
        metadata = None
    fig.savefig(path, format=fmt, metadata=metadata)
    return path


def _fmt(v) -> str:
    v = float(v)
    return repr(v) if math.isfinite(v) else "nan"


def write_csv(data: FigureData, path) -> Path:
    """Write ``x`` then one column per curve, then ``status_<column>`` (status text) per curve."""
    path = Path(path)
    with open(path, "w", newline="") as fh:
        w = csv.writer(fh)
        w.writerow([data.xname] + [c.column for c in data.curves] + ["status_" + c.column for c in data.curves])
        for i in range(data.x.size):
            w.writerow([_fmt(data.x[i])] + [_fmt(c.y[i]) for c in data.curves]
                       + [str(c.status_text[i]) for c in data.curves])
    return path


def _jsonable(obj):
    if isinstance(obj, dict):
        return {str(k): _jsonable(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [_jsonable(v) for v in obj]
    if isinstance(obj, (float, np.floating)):
        return float(obj) if math.isfinite(obj) else None
    if isinstance(obj, np.integer):
        return int(obj)
    return obj


def write_json(data: FigureData, path) -> Path:
    """Conditions, curve descriptions and status summary of one figure."""
    path = Path(path)
    payload = {
        "figure": data.name,
        "title": data.title,
        "source": _SOURCE,
        "conditions": {"x1": X1, "size_ratio": OMEGA, "common_alpha": True, "dimension": 3},
        "abscissa": data.xname,
        "note": data.note,
        "curves": {c.column: {"label": c.label, "style": {k: v for k, v in c.style.items()}} for c in data.curves},
        "points_not_ok": _status_flags(data.curves),
        "vertical_markers": [{"x": xv, "label": lab} for xv, lab, _ in data.vlines],
        "meta": data.meta,
    }
    path.write_text(json.dumps(_jsonable(payload), indent=2, ensure_ascii=False) + "\n")
    return path


def draw(data: FigureData, out_dir, formats: Sequence[str] = ("png", "pdf")) -> list[Path]:
    """Write ``<name>.<fmt>`` for each format, ``<name>.csv`` and ``<name>.json`` into ``out_dir``."""
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    ok = set(supported_formats())
    written = []
    for fmt in formats:
        fmt = str(fmt).lower().lstrip(".")
        if fmt not in ok:
            raise ValueError(f"unsupported figure format {fmt!r}: choose from {', '.join(sorted(ok))}")
        written.append(render(data, out / f"{data.name}.{fmt}"))
    written.append(write_csv(data, out / f"{data.name}.csv"))
    written.append(write_json(data, out / f"{data.name}.json"))
    return written


def _drawer(data_fn: Callable[[], FigureData]):
    def draw_one(out_dir, formats: Sequence[str] = ("png", "pdf")) -> list[Path]:
        return draw(data_fn(), out_dir, formats)

    draw_one.__doc__ = (data_fn.__doc__ or "").split("\n")[0] + "\n\nWrites the images, CSV and JSON into ``out_dir``."
    return draw_one


fig1 = _drawer(fig1_data)
fig2 = _drawer(fig2_data)
fig3 = _drawer(fig3_data)
fig4 = _drawer(fig4_data)
fig4b = _drawer(fig4b_data)
fig4b.__name__ = fig4b.__qualname__ = "fig4b"
fig5 = _drawer(fig5_data)
fig6 = _drawer(fig6_data)
fig7 = _drawer(fig7_data)
fig8 = _drawer(fig8_data)
fig9 = _drawer(fig9_data)
fig10 = _drawer(fig10_data)
for _i, _f in enumerate((fig1, fig2, fig3, fig4, fig5, fig6, fig7, fig8, fig9, fig10), start=1):
    _f.__name__ = _f.__qualname__ = f"fig{_i}"

FIGURES: dict[str, Callable[[], FigureData]] = {
    f"fig{i}": fn for i, fn in enumerate(
        (fig1_data, fig2_data, fig3_data, fig4_data, fig5_data, fig6_data, fig7_data, fig8_data, fig9_data,
         fig10_data), start=1)
}
FIGURES["fig4b"] = fig4b_data
"""Data function of each figure, by name."""


def draw_all(out_dir, formats: Sequence[str] = ("png", "pdf")) -> list[Path]:
    """Draw GMD06 Figs. 1–10 into ``out_dir`` (created); returns the files written.

    For each figure: one image per format, ``figN.csv`` (plotted data) and ``figN.json``.
    """
    ok = set(supported_formats())
    bad = [f for f in formats if str(f).lower().lstrip(".") not in ok]
    if bad:
        raise ValueError(f"unsupported figure format {bad[0]!r}: choose from {', '.join(sorted(ok))}")
    written = []
    for fn in FIGURES.values():
        written += draw(fn(), out_dir, formats)
    return written
