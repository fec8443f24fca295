"""GMD06 Figs. 1-10 (granmix.figures): files, plotted data = evaluate(), normalization, flags."""

import csv
import json

import numpy as np
import pytest

import granmix
from granmix import figures
from granmix.analyses import stability

NAMES = [f"fig{i}" for i in range(1, 11)] + ["fig4b"]


@pytest.fixture(scope="module")
def drawn(tmp_path_factory):
    out = tmp_path_factory.mktemp("figs")
    written = figures.draw_all(out)
    return out, written


def read_csv(path):
    with open(path, newline="") as fh:
        rows = list(csv.DictReader(fh))
    return rows


def column(rows, name):
    return np.array([float(r[name]) for r in rows])


def at(rows, xname, x, name):
    xs = column(rows, xname)
    i = int(np.argmin(np.abs(xs - x)))
    assert abs(xs[i] - x) < 1e-12
    return float(rows[i][name])


def test_every_file_exists_and_is_not_empty(drawn):
    out, written = drawn
    expected = {out / f"{n}.{ext}" for n in NAMES for ext in ("png", "pdf", "csv", "json")}
    assert set(written) == expected
    for p in expected:
        assert p.stat().st_size > 0, p
    assert (out / "fig1.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert (out / "fig1.pdf").read_bytes()[:5] == b"%PDF-"


def test_alpha_grid_and_columns(drawn):
    out, _ = drawn
    rows = read_csv(out / "fig1.csv")
    a = column(rows, "alpha")
    assert a.size == 101 and a[0] == 0.5 and a[-1] == 1.0
    assert list(rows[0])[:7] == ["alpha", "D_ratio_mu0.5_full", "D_ratio_mu0.5_c0", "D_ratio_mu1_full",
                                 "D_ratio_mu1_c0", "D_ratio_mu4_full", "D_ratio_mu4_c0"]
    k = column(read_csv(out / "fig10.csv"), "k")
    assert k[0] == 0.0 and k[-1] == pytest.approx(1.5) and k.size > 200


@pytest.mark.parametrize("fig, columns", [
    ("fig1", ["D_ratio_mu0.5_full", "D_ratio_mu0.5_c0", "D_ratio_mu1_full", "D_ratio_mu4_c0"]),
    ("fig2", ["Dp_ratio_mu0.5_full", "Dp_ratio_mu2_full", "Dp_ratio_mu4_full"]),
    ("fig4", ["kappa_ratio_mu0.5_full", "kappa_ratio_mu1_c0", "kappa_ratio_mu4_full", "kappa_ratio_mu4_c0"]),
    ("fig5", ["kappa_T_ratio_mu0.5_full", "kappa_T_ratio_mu2_full", "kappa_T_ratio_mu4_full"]),
])
def test_normalized_curves_are_one_at_alpha_one(drawn, fig, columns):
    rows = read_csv(drawn[0] / f"{fig}.csv")
    for c in columns:
        assert at(rows, "alpha", 1.0, c) == pytest.approx(1.0, rel=1e-13)


@pytest.mark.parametrize("fig, col, mu, a, output, opts, normalized", [
    ("fig1", "D_ratio_mu4_full", 4.0, 0.6, "D", {}, True),
    ("fig1", "D_ratio_mu1_c0", 1.0, 0.8, "D", {"cumulants": False}, True),
    ("fig2", "Dp_ratio_mu2_full", 2.0, 0.55, "Dp", {}, True),
    ("fig3", "Dprime_star_mu4_full", 4.0, 0.5, "Dprime_star", {}, False),
    ("fig3", "Dprime_star_mu2_gamma1", 2.0, 0.7, "Dprime_star", {"equipartition": True}, False),
    ("fig4", "kappa_ratio_mu4_full", 4.0, 0.7, "kappa", {}, True),
    ("fig4", "kappa_ratio_mu0.5_c0", 0.5, 0.9, "kappa", {"cumulants": False}, True),
    ("fig5", "kappa_T_ratio_mu0.5_full", 0.5, 0.65, "kappa_T", {}, True),
    ("fig6", "Lp_star_mu1", 1.0, 0.5, "Lp_star", {}, False),
    ("fig7", "P_mu4", 4.0, 0.75, "P", {}, False),
    ("fig8", "Q_mu2", 2.0, 0.6, "Q", {}, False),
    ("fig9", "R_mu0.5", 0.5, 0.5, "R", {}, False),
])
def test_csv_equals_independent_evaluate(drawn, fig, col, mu, a, output, opts, normalized):
    rows = read_csv(drawn[0] / f"{fig}.csv")
    ref = float(granmix.evaluate(mu, 1.0, 0.2, alpha=a, **opts)[output])
    if normalized:
        ref /= float(granmix.evaluate(mu, 1.0, 0.2, alpha=1.0, **opts)[output])
    assert at(rows, "alpha", a, col) == pytest.approx(ref, rel=1e-10, abs=1e-14)


def test_fig9_printed_r_is_the_papers_formula(drawn):
    rows = read_csv(drawn[0] / "fig9.csv")
    for mu in (0.5, 2.0, 4.0):
        r = granmix.evaluate(mu, 1.0, 0.2, alpha=0.6)
        g1, g2, q = float(r["gamma1"]), float(r["gamma2"]), float(r["Q"])
        printed = (1 + mu) / mu * (g1 - mu * g2) * q
        corrected = (1 + mu) / mu * (g1 - 1 + mu * (1 - g2)) * q
        assert at(rows, "alpha", 0.6, f"R_printed_mu{mu:g}") == pytest.approx(printed, rel=1e-10)
        assert at(rows, "alpha", 0.6, f"R_mu{mu:g}") == pytest.approx(corrected, rel=1e-10)


def test_fig10_modes_are_eigenvalues_and_k0_limit(drawn):
    out = drawn[0]
    rows = read_csv(out / "fig10.csv")
    r = granmix.evaluate(4.0, 1.0, 0.2, alpha=0.9)
    zeta, eta = float(r["zeta_star"]), float(r["eta_star"])
    M0, M1, M2 = stability.hydrodynamic_matrices(stability.HydroCoefficients(
        0.2, 4.0, zeta, float(r["dzeta_dx1"]), float(r["D_star"]), float(r["Dprime_star"]), float(r["Dp_star"]),
        float(r["Dpp_star"]), float(r["L_star"]), float(r["lambda_star"]), eta))
    for i in (0, 40, 300, len(rows) - 1):
        k = float(rows[i]["k"])
        ev = np.linalg.eigvals(M0 + 1j * k * M1 + k * k * M2)
        got = np.array([float(rows[i][f"Re_s{j}"]) + 1j * float(rows[i][f"Im_s{j}"]) for j in range(1, 5)])
        assert np.sort_complex(np.round(got, 10)) == pytest.approx(np.sort_complex(np.round(ev, 10)), abs=1e-9)
        assert float(rows[i]["Re_s_perp"]) == pytest.approx(zeta / 2 - eta * k * k, abs=1e-14)
    k0 = np.sort([float(rows[0][f"Re_s{j}"]) for j in range(1, 5)])
    assert k0 == pytest.approx([-zeta / 2, 0.0, 0.0, zeta / 2], abs=1e-12)
    meta = json.loads((out / "fig10.json").read_text())
    assert meta["meta"]["k_par_c"] == pytest.approx(float(r["k_par_c"]))
    assert meta["meta"]["k_perp_c"] == pytest.approx(float(r["k_perp_c"]))
    assert [m["x"] for m in meta["vertical_markers"]] == pytest.approx([float(r["k_par_c"]), float(r["k_perp_c"])])


def test_fig10_tracked_branches_are_continuous(drawn):
    rows = read_csv(drawn[0] / "fig10.csv")
    for j in range(1, 5):
        re = column(rows, f"Re_s{j}")
        # k step 0.0025: no jumps except the square-root cusp where the complex pair forms
        assert np.max(np.abs(np.diff(re))) < 0.02


def test_status_columns_and_json(drawn):
    out = drawn[0]
    for n in NAMES:
        meta = json.loads((out / f"{n}.json").read_text())
        rows = read_csv(out / f"{n}.csv")
        flagged = {c[len("status_"):] for c in rows[0] if c.startswith("status_")
                   and any(r[c] != "ok" for r in rows)}
        assert flagged == set(meta["points_not_ok"])
    # the only flagged curve in the paper's range: Fig. 3, mu = 4 with gamma = 1 at alpha < 0.6
    assert set(json.loads((out / "fig3.json").read_text())["points_not_ok"]) == {"Dprime_star_mu4_gamma1"}


def test_points_not_ok_are_marked(tmp_path):
    # mu = 4 with cumulants: lambda <= 0 below alpha ~ 0.44 (flagged)
    d = figures.fig4_data(alpha=np.linspace(0.3, 1.0, 15))
    assert any((np.asarray(c.status) != 0).any() for c in d.curves)
    from matplotlib.figure import Figure

    fig = Figure()
    ax = fig.add_subplot()
    figures._plot(d, ax)
    assert any(line.get_marker() == "x" for line in ax.lines)
    assert any("status not ok" in t.get_text() for t in ax.get_legend().get_texts())
    figures.draw(d, tmp_path, formats=("png",))
    meta = json.loads((tmp_path / "fig4.json").read_text())
    assert "kappa_ratio_mu4_full" in meta["points_not_ok"]
    assert any("lambda_nonpositive" in f for f in meta["points_not_ok"]["kappa_ratio_mu4_full"])


def test_unsupported_format_is_rejected(tmp_path):
    with pytest.raises(ValueError, match="unsupported figure format"):
        figures.draw_all(tmp_path, formats=("png", "nope"))
    assert list(tmp_path.iterdir()) == []


def test_no_pyplot_backend_side_effect():
    src = open(figures.__file__).read()
    assert "import matplotlib.pyplot" not in src and "matplotlib.use(" not in src


def test_fig4_companion_is_kappa_plus_n_Lp(drawn):
    import granmix

    rows = read_csv(drawn[0] / "fig4b.csv")
    a = column(rows, "alpha")
    y = column(rows, "kappa_bar_ratio_mu1_full")
    i = int(np.argmin(np.abs(a - 0.6)))
    r, r1 = granmix.evaluate(1.0, 1.0, 0.2, alpha=a[i]), granmix.evaluate(1.0, 1.0, 0.2, alpha=1.0)
    kb = float(r["kappa"] + r["input_n"] * r["L_p"]) / float(r1["kappa"] + r1["input_n"] * r1["L_p"])
    assert y[i] == pytest.approx(kb, rel=1e-12)
    assert np.all(np.diff(y) < 0)  # increases monotonically with dissipation
