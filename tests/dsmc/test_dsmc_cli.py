"""CLI: table/JSON output, exit code 2 with a one-line message on bad input."""

import json

import pytest
from typer.testing import CliRunner

from granmix.dsmc.cli import THEORY_COLUMNS, app, run_validation, theory_columns, validate_command

try:    # click < 8.2 mixes stderr into the output unless told not to (8.2 always separates them)
    runner = CliRunner(mix_stderr=False)
except TypeError:
    runner = CliRunner()
SMALL = ["--particles", "400", "--runs", "1", "--transient", "1", "--duration", "4",
         "--workers", "1"]


def _stderr(res):
    try:
        return res.stderr
    except (ValueError, AttributeError):  # pragma: no cover - older click
        return res.output


STATE = ["--mass-ratio", "1", "--size-ratio", "1", "--x1", "0.5"]


@pytest.mark.parametrize("args,name", [
    (["--alpha", "1.5"], "invalid alpha=1.5: must be a finite number in (0, 1]"),
    (["--alpha", "0"], "invalid alpha=0.0"),
    (["--alpha11", "1", "--alpha22", "1", "--alpha12", "2"], "invalid alpha12=2.0"),
    (["--alpha", "1", "--alpha12", "0.5"], "give either --alpha or --alpha11/--alpha22/--alpha12, not both"),
    (["--alpha12", "0.5"], "missing restitution coefficient(s): --alpha11, --alpha22"),
    (["--alpha", "1", "--x1", "1.2"], "invalid x1=1.2: must be a finite number in (0, 1)"),
    (["--alpha", "1", "--mass-ratio", "-4"], "invalid mass_ratio=-4.0"),
    (["--alpha", "1", "--size-ratio", "0"], "invalid size_ratio=0.0"),
    (["--alpha", "1", "--dimension", "4"], "dimension"),
    (["--alpha", "1", "--particles", "3"], "particles"),
])
def test_bad_input_exit_code_2(args, name):
    """The rules and messages of granmix.inputs (those of ``granmix coefficients``)."""
    res = runner.invoke(app, ["hcs", *STATE, *args, *SMALL[2:]])
    assert res.exit_code == 2
    err = _stderr(res).strip()
    assert len(err.splitlines()) == 1
    assert name in err
    assert "Traceback" not in res.output


@pytest.mark.parametrize("command", ["hcs", "transport"])
@pytest.mark.parametrize("missing", ["--mass-ratio", "--size-ratio", "--x1"])
def test_state_options_are_required_as_for_coefficients(missing, command):
    """Issue 11: ``dsmc hcs`` and ``dsmc transport`` defaulted to mu = 1, x1 = 0.5,
    alpha = 1; like ``coefficients`` they now require the state."""
    args = [a for i, a in enumerate(STATE) if a != missing and (i == 0 or STATE[i - 1] != missing)]
    extra = SMALL[2:] if command == "hcs" else ["--quiet"]
    res = runner.invoke(app, [command, *args, "--alpha", "0.9", *extra])
    assert res.exit_code == 2
    assert missing in _stderr(res) + res.output


def test_hcs_json_output():
    res = runner.invoke(app, ["hcs", "--mass-ratio", "4", "--size-ratio", "1", "--x1", "0.2", "--alpha", "0.9",
                              "--json", *SMALL])
    assert res.exit_code == 0, res.output
    payload = json.loads(res.stdout)
    assert set(payload["results"]) >= {"gamma", "c1", "c2", "zeta_star"}
    assert payload["results"]["gamma"]["err"] > 0
    assert payload["attrs"]["mass_ratio"] == 4.0


def test_hcs_table_output():
    res = runner.invoke(app, ["hcs", *STATE, "--alpha", "0.8", "--dimension", "2", *SMALL])
    assert res.exit_code == 0, res.output
    assert "gamma" in res.stdout and "zeta_star" in res.stdout


def test_validation_campaign_small(tmp_path):
    res = run_validation(tmp_path, [2.0], [0.8, 1.0], particles=400, runs=1,
                         transport=False, ce=False, workers=1, hcs_duration=4.0,
                         show_progress=False)
    assert (tmp_path / "results.json").exists()
    assert (tmp_path / "summary.md").exists()
    assert (tmp_path / "hcs_gamma_cumulants.png").exists()
    assert len(res["hcs"]) == 2


def test_validation_campaign_with_transport(tmp_path):
    res = run_validation(tmp_path, [1.0], [1.0], particles=600, runs=1, transport=True,
                         workers=1, hcs_duration=4.0, diffusion_segments=2,
                         viscosity_relaxations=4, ce=True, ce_cycles=2,
                         ce_kwargs=dict(window=2.0, window_shear=2.0, main_repeat=1),
                         show_progress=False)
    assert (tmp_path / "transport.png").exists()
    row = res["transport"][0]
    assert row["D"] > 0 and row["eta"] > 0 and row["D_err"] > 0
    text = (tmp_path / "summary.md").read_text()
    assert "Tracer D" in text and "All Navier-Stokes coefficients" in text
    ce = res["ce_transport"][0]
    assert ce["D"] > 0 and ce["eta"] > 0 and ce["lambda"] > 0 and ce["D_err"] > 0
    assert set(ce["theory"]) == {n for n, _ in THEORY_COLUMNS}
    assert ce["theory"]["GMD06 (K=1)"]["D"] > 0
    assert (tmp_path / "ce_transport.png").exists()
    # the HCS table has a3 and the theory columns
    h = res["hcs"][0]
    assert "a3_1" in h and h["theory"]["GMD06 (K=1)"]["gamma"] == pytest.approx(1.0)


def test_validation_theory_columns_are_granmix_evaluate(tmp_path):
    """Every theory number of the validation table is granmix.evaluate's with the column's
    arguments (presentation computes no physics): GMD06, Sonine N, K = 0, K = highest with
    the full and the linear closure, N and K together."""
    import granmix

    cols = theory_columns(sonine_order=3, hcs_order=2)
    assert [kw for _, kw in cols] == [
        {}, {"sonine_order": 3}, {"hcs_order": 0}, {"hcs_order": 2, "hcs_closure": "full"},
        {"hcs_order": 2, "hcs_closure": "linear"},
        {"sonine_order": 3, "hcs_order": 2, "hcs_closure": "full"}]
    res = run_validation(tmp_path, [2.0], [0.7], particles=400, runs=1, transport=False,
                         ce=False, workers=1, hcs_duration=4.0, show_progress=False,
                         columns=cols)
    row = res["hcs"][0]
    assert res["theory_columns"] == [n for n, _ in cols]
    for name, kw in cols:
        th = granmix.evaluate(mass_ratio=2.0, size_ratio=1.0, x1=0.2, alpha=0.7, **kw)
        for q in ("gamma", "c1", "c2", "a3_1", "a3_2", "zeta_star", "D", "lambda"):
            assert row["theory"][name][q] == float(th[q]), (name, q)
    # the higher HCS orders differ from K = 1 (a3 = 0 there)
    assert row["theory"]["GMD06 (K=1)"]["a3_1"] == 0.0 != row["theory"]["K=2 full"]["a3_1"]
    text = (tmp_path / "summary.md").read_text()
    assert "### a3_1" in text and "K=2 linear" in text


@pytest.mark.parametrize("args,name", [
    (["--sonine-order", "0"], "--sonine-order"),
    (["--sonine-order", "41"], "--sonine-order"),
    (["--hcs-order", "1"], "--hcs-order"),
    (["--hcs-order", "5"], "--hcs-order"),
])
def test_validate_bad_orders_exit_code_2(args, name, tmp_path):
    import typer

    vapp = typer.Typer()
    vapp.command("validate")(validate_command)
    vapp.command("noop")(lambda: None)
    res = runner.invoke(vapp, ["validate", "--out", str(tmp_path), *args, "--quiet"])
    assert res.exit_code == 2
    err = _stderr(res).strip()
    assert len(err.splitlines()) == 1 and name in err and "Traceback" not in res.output


def test_transport_json_output():
    res = runner.invoke(app, ["transport", "--mass-ratio", "2", "--size-ratio", "1", "--x1", "0.4", "--alpha", "1",
                              "--particles", "600", "--runs", "2", "--cycles", "1",
                              "--workers", "1", "--json", "--quiet"])
    assert res.exit_code == 0, res.output
    payload = json.loads(res.stdout)
    for k in ("D", "Dp", "Dprime", "Dpp", "L", "lambda", "eta", "kappa", "kappa_T", "L_p"):
        assert k in payload and k + "_err" in payload
    assert payload["D"] > 0 and payload["eta"] > 0
    assert payload["attrs"]["mass_ratio"] == 2.0 and payload["attrs"]["elastic"] == 1
    assert _stderr(res).strip() == ""          # --quiet: no progress bar


@pytest.mark.parametrize("args,name", [
    (["--alpha", "1.5"], "alpha"),
    (["--alpha", "1", "--x1", "0"], "x1"),
    (["--alpha", "1", "--cycles", "0"], "cycles"),
    (["--alpha", "1", "--amplitude", "3"], "amplitude"),
    (["--alpha", "1", "--shape-order", "9"], "shape_order"),
    (["--alpha", "1", "--particles", "3"], "particles"),
    ([], "missing restitution coefficient(s): --alpha11, --alpha22, --alpha12"),
])
def test_transport_bad_input_exit_code_2(args, name):
    res = runner.invoke(app, ["transport", *STATE, *args, "--quiet"])
    assert res.exit_code == 2
    err = _stderr(res).strip()
    assert len(err.splitlines()) == 1 and name in err
    assert "Traceback" not in res.output
