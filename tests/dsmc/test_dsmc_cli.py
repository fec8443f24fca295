"""CLI: table/JSON output, exit code 2 with a one-line message on bad input."""

import json

import pytest
from typer.testing import CliRunner

from granmix.dsmc.cli import app, run_validation

runner = CliRunner()
SMALL = ["--particles", "400", "--runs", "1", "--transient", "1", "--duration", "4",
         "--workers", "1"]


def _stderr(res):
    try:
        return res.stderr
    except (ValueError, AttributeError):  # pragma: no cover - older click
        return res.output


@pytest.mark.parametrize("args,name", [
    (["--alpha", "1.5"], "alpha"),
    (["--alpha", "0"], "alpha"),
    (["--alpha12", "2"], "alpha12"),
    (["--x1", "1.2"], "x1"),
    (["--mass-ratio", "-4"], "mass_ratio"),
    (["--size-ratio", "0"], "size_ratio"),
    (["--dimension", "4"], "dimension"),
    (["--particles", "3"], "particles"),
])
def test_bad_input_exit_code_2(args, name):
    res = runner.invoke(app, ["hcs", *args, *SMALL[2:]])
    assert res.exit_code == 2
    err = _stderr(res).strip()
    assert len(err.splitlines()) == 1
    assert name in err
    assert "Traceback" not in res.output


def test_hcs_json_output():
    res = runner.invoke(app, ["hcs", "--mass-ratio", "4", "--x1", "0.2", "--alpha", "0.9",
                              "--json", *SMALL])
    assert res.exit_code == 0, res.output
    payload = json.loads(res.stdout)
    assert set(payload["results"]) >= {"gamma", "c1", "c2", "zeta_star"}
    assert payload["results"]["gamma"]["err"] > 0
    assert payload["attrs"]["mass_ratio"] == 4.0


def test_hcs_table_output():
    res = runner.invoke(app, ["hcs", "--alpha", "0.8", "--dimension", "2", *SMALL])
    assert res.exit_code == 0, res.output
    assert "gamma" in res.stdout and "zeta_star" in res.stdout


def test_validation_campaign_small(tmp_path):
    res = run_validation(tmp_path, [2.0], [0.8, 1.0], particles=400, runs=1,
                         transport=False, workers=1, hcs_duration=4.0, show_progress=False)
    assert (tmp_path / "results.json").exists()
    assert (tmp_path / "summary.md").exists()
    assert (tmp_path / "hcs_gamma_cumulants.png").exists()
    assert len(res["hcs"]) == 2


def test_validation_campaign_with_transport(tmp_path):
    res = run_validation(tmp_path, [1.0], [1.0], particles=600, runs=1, transport=True,
                         workers=1, hcs_duration=4.0, diffusion_segments=2,
                         viscosity_relaxations=4, show_progress=False)
    assert (tmp_path / "transport.png").exists()
    row = res["transport"][0]
    assert row["D"] > 0 and row["eta"] > 0 and row["D_err"] > 0
    text = (tmp_path / "summary.md").read_text()
    assert "Transport" in text
