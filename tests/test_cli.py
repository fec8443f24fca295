"""The granmix command line: tables, JSON, CSV batches, one-line errors with exit code 2."""

import csv
import json
import subprocess
import sys

import pytest

import granmix
from granmix.cli import main


def run(args, capsys):
    code = main(args)
    out = capsys.readouterr()
    return code, out.out, out.err


def test_coefficients_table(capsys):
    code, out, err = run(["coefficients", "--mass-ratio", "4", "--size-ratio", "1", "--x1", "0.2", "--alpha", "0.9"],
                         capsys)
    assert code == 0 and err == ""
    for name in granmix.OUTPUT_NAMES:
        assert name in out


def test_coefficients_json_matches_api(capsys):
    code, out, _ = run(["coefficients", "--mass-ratio", "4", "--size-ratio", "1", "--x1", "0.2",
                        "--alpha11", "0.8", "--alpha22", "0.9", "--alpha12", "0.7", "--json", "--no-cumulants"],
                       capsys)
    assert code == 0
    data = json.loads(out)
    ref = granmix.evaluate(4, 1, 0.2, 0.8, 0.9, 0.7, cumulants=False)
    assert data["status"] == "ok"
    for k in ("gamma", "kappa", "eta", "Dpp", "L_p", "P"):
        assert data["outputs"][k] == pytest.approx(float(ref[k]), rel=1e-15)


@pytest.mark.parametrize(
    "args, fragment",
    [
        (["--x1", "abc", "--alpha", "0.9"], "invalid x1='abc': must be a finite number in (0, 1)"),
        (["--x1", "0.2", "--alpha", "1.5"], "invalid alpha='1.5': must be a finite number in (0, 1]"),
        (["--x1", "1", "--alpha", "0.5"], "invalid x1='1'"),
        (["--x1", "0.2", "--alpha", "0.5", "--m2", "-1"], "invalid m2='-1': must be a finite number in (0, inf)"),
        (["--x1", "0.2"], "missing restitution coefficient"),
        (["--x1", "0.2", "--alpha", "0.9", "--dimension", "4"], "dimension"),
        (["--x1", "0.2", "--alpha", "0.9", "--bogus"], "No such option"),
    ],
)
def test_bad_input_is_one_line_exit_2(args, fragment, capsys):
    code, out, err = run(["coefficients", "--mass-ratio", "4", "--size-ratio", "1"] + args, capsys)
    assert code == 2
    assert out == ""
    assert err.count("\n") == 1 and fragment in err and "Traceback" not in err


def test_console_script_exit_code_and_no_traceback():
    p = subprocess.run([sys.executable, "-m", "granmix.cli", "coefficients", "--mass-ratio", "0",
                        "--size-ratio", "1", "--x1", "0.2", "--alpha", "0.9"], capture_output=True, text=True)
    assert p.returncode == 2
    assert p.stderr.strip() == "granmix: error: invalid mass_ratio='0': must be a finite number in (0, inf)"


def _write(path, rows):
    with open(path, "w", newline="") as fh:
        csv.writer(fh).writerows(rows)


def test_eval_csv_one_row_per_input_row_in_order(tmp_path, capsys):
    inp, outp = tmp_path / "in.csv", tmp_path / "out.csv"
    rows = [["mass_ratio", "size_ratio", "x1", "alpha11", "alpha22", "alpha12", "T"],
            ["4", "1", "0.2", "0.9", "0.9", "0.9", ""],
            ["0.5", "2", "0.7", "0.6", "0.8", "0.7", "2.5"],
            ["1", "1", "0.5", "1", "1", "1", "1"]]
    _write(inp, rows)
    code, out, err = run(["eval", str(inp), "-o", str(outp)], capsys)
    assert code == 0, err
    with open(outp) as fh:
        got = list(csv.DictReader(fh))
    assert len(got) == 3
    assert list(got[0].keys())[:10] == list(granmix.INPUT_NAMES)
    for row, src in zip(got, rows[1:]):
        T = float(src[6]) if src[6] else 1.0
        ref = granmix.evaluate(*map(float, src[:6]), T=T)
        assert row["status"] == "ok"
        assert float(row["kappa"]) == pytest.approx(float(ref["kappa"]), rel=1e-9)
        assert float(row["T"]) == T


def test_eval_csv_bad_cells_do_not_stop_the_batch(tmp_path, capsys):
    inp, outp = tmp_path / "in.csv", tmp_path / "out.csv"
    _write(inp, [["mass_ratio", "size_ratio", "x1", "alpha"], ["4", "1", "0.2", "0.9"], ["4", "1", "zz", "0.9"],
                 ["2", "1", "0.5", "2"], ["0.5", "1", "0.5", "0.8"]])
    code, out, err = run(["eval", str(inp), "-o", str(outp)], capsys)
    assert code == 2
    assert err.count("\n") == 1 and "row 3" in err and "invalid x1='zz'" in err and "2 invalid row(s)" in err
    with open(outp) as fh:
        got = list(csv.DictReader(fh))
    assert [r["status"] for r in got] == ["ok", "invalid_input", "invalid_input", "ok"]
    assert got[1]["x1"] == "zz" and got[1]["gamma"] == "nan"


def test_eval_csv_missing_column(tmp_path, capsys):
    inp = tmp_path / "in.csv"
    _write(inp, [["mass_ratio", "x1", "alpha"], ["4", "0.2", "0.9"]])
    code, out, err = run(["eval", str(inp), "-o", str(tmp_path / "o.csv")], capsys)
    assert code == 2 and "missing column(s) size_ratio" in err and err.count("\n") == 1


def test_eval_missing_file(tmp_path, capsys):
    code, out, err = run(["eval", str(tmp_path / "nope.csv"), "-o", str(tmp_path / "o.csv")], capsys)
    assert code == 2 and "cannot read" in err
