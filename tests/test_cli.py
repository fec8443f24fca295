"""The granmix command line: tables, JSON, CSV batches, one-line errors with exit code 2."""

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


def parse_table(text):
    """Rows of a rich table as {first cell: [other cells]} (continuation lines are skipped)."""
    rows = {}
    for line in text.splitlines():
        if line.startswith("\u2502"):  # a data row: '│ name │ value │ ...'
            cells = [c.strip() for c in line.strip("\u2502").split("\u2502")]
            if cells[0]:
                rows[cells[0]] = cells[1:]
    return rows


def test_coefficients_table(capsys):
    code, out, err = run(["coefficients", "--mass-ratio", "4", "--size-ratio", "1", "--x1", "0.2", "--alpha", "0.9"],
                         capsys)
    assert code == 0 and err == ""
    rows = parse_table(out)
    ref = granmix.evaluate(4, 1, 0.2, alpha=0.9)
    assert list(rows) == list(granmix.OUTPUT_NAMES)
    assert rows["status"][0] == "ok"
    for name in granmix.OUTPUT_NAMES[1:]:
        value, meaning, units = rows[name]
        assert value == f"{float(ref[name]):.10g}", name  # the table prints 10 significant digits
        assert units == ref[name].attrs["units"]
    assert out.splitlines()[0].startswith(f"granmix {granmix.__version__}: mu=4 omega=1 x1=0.2 alpha11=0.9")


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
    "args, message",
    [
        (["--x1", "abc", "--alpha", "0.9"], "invalid x1='abc': must be a finite number in (0, 1)"),
        (["--x1", "0.2", "--alpha", "1.5"], "invalid alpha='1.5': must be a finite number in (0, 1]"),
        (["--x1", "1", "--alpha", "0.5"], "invalid x1='1': must be a finite number in (0, 1)"),
        (["--x1", "0.2", "--alpha", "0.5", "--m2", "-1"], "invalid m2='-1': must be a finite number in (0, inf)"),
        (["--x1", "0.2"], "missing restitution coefficient(s): --alpha11, --alpha22, --alpha12 (or give --alpha)"),
        (["--x1", "0.2", "--alpha", "0.9", "--dimension", "4"],
         "invalid --dimension=4: must be 2 or 3 (disks or spheres)"),
    ],
)
def test_bad_input_is_one_line_exit_2(args, message, capsys):
    code, out, err = run(["coefficients", "--mass-ratio", "4", "--size-ratio", "1"] + args, capsys)
    assert (code, out) == (2, "")
    assert err == f"granmix: error: {message}\n"


def test_console_script_exit_code_and_no_traceback():
    p = subprocess.run([sys.executable, "-m", "granmix.cli", "coefficients", "--mass-ratio", "0",
                        "--size-ratio", "1", "--x1", "0.2", "--alpha", "0.9"], capture_output=True, text=True)
    assert p.returncode == 2
    assert p.stderr.strip() == "granmix: error: invalid mass_ratio='0': must be a finite number in (0, inf)"
