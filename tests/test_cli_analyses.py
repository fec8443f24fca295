"""``granmix figures``, ``granmix modes``, ``granmix onsager`` (granmix.cli.analyses)."""

import json

import numpy as np
import pytest

import granmix
from granmix.analyses import onsager, stability
from granmix.cli import main
from granmix.cli.analyses import ONSAGER_MEANINGS

STATE = ["--mass-ratio", "4", "--size-ratio", "1", "--x1", "0.2", "--alpha", "0.9"]


def run(args, capsys):
    code = main(args)
    out = capsys.readouterr()
    return code, out.out, out.err


def test_commands_are_registered(capsys):
    code, out, _ = run(["--help"], capsys)
    assert code == 0
    for name in ("figures", "modes", "onsager"):
        assert name in out


def test_figures_command_writes_and_lists_files(tmp_path, capsys):
    out_dir = tmp_path / "new" / "figs"
    code, out, err = run(["figures", "--out", str(out_dir), "--format", "png", "--format", "svg"], capsys)
    assert code == 0 and err == ""
    listed = out.split()
    assert len(listed) == 11 * 4  # Figs. 1-10 and the Fig. 4 companion (kappa_bar)
    for n in range(1, 11):
        for ext in ("png", "svg", "csv", "json"):
            p = out_dir / f"fig{n}.{ext}"
            assert str(p) in listed and p.stat().st_size > 0
    assert not list(out_dir.glob("*.pdf"))


def _table_rows(text):
    """Data rows of a rich table: lists of stripped cells."""
    return [[c.strip() for c in line.strip("\u2502").split("\u2502")]
            for line in text.splitlines() if line.startswith("\u2502")]


def _number_after(text, label):
    """The first number printed after ``label`` on its line."""
    import re

    line = next(ln for ln in text.splitlines() if label in ln)
    return float(re.search(r"[-+]?[\d.]+(?:e[-+]?\d+)?", line.split(label, 1)[1]).group())


def test_modes_table(tmp_path, capsys):
    plot = tmp_path / "modes.png"
    code, out, err = run(["modes"] + STATE + ["--nk", "7", "--plot", str(plot)], capsys)
    assert code == 0 and err == ""
    r = granmix.evaluate(4, 1, 0.2, alpha=0.9)
    rows = _table_rows(out)
    k = [float(row[0]) for row in rows]
    assert k == pytest.approx(np.linspace(0, 1.5, 7), abs=5e-7)
    # the transverse mode column against eq. (5.6), to the 6 printed digits
    s_perp = [float(row[-1]) for row in rows]
    ref = float(r["zeta_star"]) / 2 - float(r["eta_star"]) * np.array(k) ** 2
    assert s_perp == pytest.approx(ref, rel=1e-5, abs=1e-6)
    # at k = 0 the longitudinal modes are (-zeta*/2, 0, 0, zeta*/2), eq. (5.14)
    re0 = sorted(float(v) for v in rows[0][1:9:2])
    assert re0 == pytest.approx([-float(r["zeta_star"]) / 2, 0, 0, float(r["zeta_star"]) / 2], rel=1e-5, abs=1e-12)
    assert _number_after(out, "k_perp_c =") == pytest.approx(float(r["k_perp_c"]), rel=1e-5)
    assert _number_after(out, "k_par_c  =") == pytest.approx(float(r["k_par_c"]), rel=1e-5)
    box_lh, box = stability.max_stable_box(r)
    assert _number_after(out, "L_max =") == pytest.approx(float(box_lh), rel=1e-5)
    assert _number_after(out, "l_H =") == pytest.approx(float(box), rel=1e-5)
    assert plot.stat().st_size > 0 and plot.read_bytes()[:4] == b"\x89PNG"


def test_modes_json_matches_stability(capsys):
    code, out, err = run(["modes"] + STATE + ["--no-cumulants", "--kmax", "1.2", "--nk", "13", "--json"], capsys)
    assert code == 0 and err == ""
    data = json.loads(out)
    r = granmix.evaluate(4, 1, 0.2, alpha=0.9, cumulants=False)
    k = np.array(data["k"])
    assert k == pytest.approx(np.linspace(0, 1.2, 13))
    s = np.array(data["longitudinal_real"]) + 1j * np.array(data["longitudinal_imag"])
    ref, _ = stability.longitudinal_modes(r, np.linspace(0, 1.2, 1201))
    ref = ref[::100]
    for i in range(k.size):
        assert np.sort_complex(np.round(s[i], 10)) == pytest.approx(np.sort_complex(np.round(ref[i], 10)), abs=1e-9)
    zeta = float(r["zeta_star"])
    assert sorted(s[0].real) == pytest.approx([-zeta / 2, 0, 0, zeta / 2], abs=1e-12)
    assert data["transverse"] == pytest.approx(list(zeta / 2 - float(r["eta_star"]) * k**2))
    assert data["k_par_c"] == pytest.approx(float(r["k_par_c"]), rel=1e-15)
    assert data["k_perp_c"] == pytest.approx(float(r["k_perp_c"]), rel=1e-15)
    assert data["critical_wavelength_perp_over_lH"] == pytest.approx(2 * np.pi / float(r["k_perp_c"]))
    box_lh, box = stability.max_stable_box(r)
    assert data["max_stable_box_over_lH"] == pytest.approx(float(box_lh))
    assert data["max_stable_box_over_sigma2"] == pytest.approx(float(box))
    assert data["status"] == "ok"


def test_modes_elastic_has_no_instability(capsys):
    code, out, _ = run(["modes", "--mass-ratio", "2", "--size-ratio", "1", "--x1", "0.5", "--alpha", "1",
                        "--nk", "3", "--json"], capsys)
    data = json.loads(out)
    assert code == 0 and data["k_perp_c"] == 0 and data["max_stable_box_over_lH"] is None


def test_onsager_json_matches_api(capsys):
    args = ["onsager", "--mass-ratio", "2", "--size-ratio", "1.5", "--x1", "0.3",
            "--alpha11", "0.8", "--alpha22", "0.9", "--alpha12", "0.7", "--json"]
    code, out, err = run(args, capsys)
    assert code == 0 and err == ""
    data = json.loads(out)
    r = granmix.evaluate(2, 1.5, 0.3, 0.8, 0.9, 0.7)
    c = granmix.api.onsager_coefficients(r)
    for k in ("L11", "L12", "L21", "L22", "L1q", "Lq1", "Lq2", "Lqq", "C_p", "C_p_prime"):
        assert data["outputs"][k] == pytest.approx(float(c[k]), rel=1e-14), k
    for k in ("P", "Q", "R", "P_full", "R_full"):
        assert data["outputs"][k] == pytest.approx(float(r[k]), rel=1e-14), k
    printed = onsager.onsager_r_printed(2.0, float(r["gamma1"]), float(r["gamma2"]), float(r["Q"]))
    assert data["outputs"]["R_printed"] == pytest.approx(float(printed))
    assert set(data["meanings"]) == set(data["outputs"])


def test_onsager_table(capsys):
    code, out, err = run(["onsager"] + STATE, capsys)
    assert code == 0 and err == ""
    rows = {row[0]: row for row in _table_rows(out)}
    assert set(rows) == set(ONSAGER_MEANINGS)
    r = granmix.evaluate(4, 1, 0.2, alpha=0.9)
    c = granmix.api.onsager_coefficients(r)
    for key in ("L11", "L12", "L21", "L22", "L1q", "Lq1", "Lq2", "Lqq", "C_p", "C_p_prime"):
        assert rows[key][1] == f"{float(c[key]):.10g}", key
    for key in ("P", "Q", "R", "P_full", "R_full"):
        assert rows[key][1] == f"{float(r[key]):.10g}", key
    assert "[gamma1-1+mu(1-gamma2)]" in rows["R"][2]  # brackets are not eaten as rich markup


@pytest.mark.parametrize("args, fragment", [
    (["modes", "--mass-ratio", "4", "--size-ratio", "1", "--x1", "0.2", "--alpha", "1.5"], "invalid alpha='1.5'"),
    (["modes"] + STATE + ["--kmax", "abc"], "invalid kmax='abc'"),
    (["modes"] + STATE + ["--kmax", "0"], "invalid kmax='0'"),
    (["modes"] + STATE + ["--nk", "1"], "invalid nk=1"),
    (["modes"] + STATE + ["--plot", "out.nosuchformat"], "--plot"),
    (["modes"] + STATE + ["--dimension", "4"], "dimension"),
    (["modes", "--mass-ratio", "4", "--size-ratio", "1", "--x1", "0.2"], "missing restitution coefficient"),
    (["onsager", "--mass-ratio", "4", "--size-ratio", "1", "--x1", "0", "--alpha", "0.9"], "invalid x1='0'"),
    (["onsager", "--mass-ratio", "-4", "--size-ratio", "1", "--x1", "0.2", "--alpha", "0.9"],
     "invalid mass_ratio='-4'"),
    (["onsager"] + STATE + ["--alpha12", "0.5"], "not both"),
    (["figures", "--out", "somewhere", "--format", "bogus"], "invalid --format='bogus'"),
    (["figures"], "--out"),
])
def test_bad_input_is_one_line_exit_2(args, fragment, capsys, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    code, out, err = run(args, capsys)
    assert code == 2
    assert out == ""
    assert err.count("\n") == 1 and fragment in err and err.startswith("granmix: error: ")
    assert "Traceback" not in err
    assert list(tmp_path.iterdir()) == []


def test_figures_out_is_a_file(tmp_path, capsys):
    f = tmp_path / "file"
    f.write_text("x")
    code, out, err = run(["figures", "--out", str(f)], capsys)
    assert code == 2 and "not a directory" in err and err.count("\n") == 1
