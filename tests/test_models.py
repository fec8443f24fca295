"""Approximation models (granmix.models): strict validation, aliases, named presets, attrs."""

import numpy as np
import pytest

import granmix
from granmix.cli import main
from granmix.models import MODELS, Approximation

STATE = dict(mass_ratio=4.0, size_ratio=1.0, x1=0.2, alpha=0.8)


@pytest.mark.parametrize("kw, fragment", [
    (dict(cumulants="False"), "invalid cumulants='False': must be True or False"),
    (dict(cumulants=0), "invalid cumulants=0"),
    (dict(cumulants=np.array([True, False])), "invalid cumulants="),
    (dict(equipartition="yes"), "invalid equipartition='yes'"),
    (dict(equipartition=1), "invalid equipartition=1"),
    (dict(dimension=3.0), "invalid dimension=3.0"),
    (dict(dimension="3"), "invalid dimension='3'"),
    (dict(dimension=True), "invalid dimension=True"),
    (dict(hcs_order=True), "invalid hcs_order=True: must be an integer"),
    (dict(hcs_order=1.0), "invalid hcs_order=1.0: must be an integer"),
    (dict(hcs_order=-1), "invalid hcs_order=-1"),
    (dict(hcs_order=5), "invalid hcs_order=5: must be an integer in [0, 4]"),
    (dict(hcs_order=2.0), "invalid hcs_order=2.0"),
    (dict(sonine_order=41), "invalid sonine_order=41: must be an integer in [1, 40]"),
    (dict(sonine_order=0), "invalid sonine_order=0: must be an integer in [1, 40]"),
    (dict(sonine_order=True), "invalid sonine_order=True"),
    (dict(hcs_closure="cubic"), "invalid hcs_closure='cubic'"),
    (dict(hcs_order=2, equipartition=True), "equipartition=True is implemented for hcs_order <= 1"),
    (dict(sonine_order="GMD06"), "invalid sonine_order='GMD06'"),
    (dict(cumulants=True, hcs_order=0), "cumulants=True contradicts hcs_order=0"),
    (dict(cumulants=False, hcs_order=1), "cumulants=False contradicts hcs_order=1"),
    (dict(model="GMD06-Maxwellian", cumulants=True), "hcs_order=1 contradicts model='GMD06-Maxwellian'"),
    (dict(model="GMD07"), "invalid model='GMD07'"),
    (dict(model=Approximation(), dimension=2), "give either model= or the options dimension"),
])
def test_approximation_arguments_are_validated_strictly(kw, fragment):
    """Issue 11: cumulants="False" used to run *with* cumulants."""
    with pytest.raises(ValueError) as exc:
        granmix.evaluate(**STATE, **kw)
    assert fragment in str(exc.value)


def test_cumulants_is_the_alias_of_hcs_order():
    ref = granmix.evaluate(**STATE, hcs_order=0)
    for kw in (dict(cumulants=False), dict(cumulants=False, hcs_order=0), dict(model="GMD06-Maxwellian"),
               dict(model=Approximation(hcs_order=0)), dict(cumulants=np.bool_(False))):
        r = granmix.evaluate(**STATE, **kw)
        assert r.attrs["model"] == "GMD06, Maxwellian-HCS, d=3"
        assert float(r["kappa"]) == float(ref["kappa"]) and float(r["c1"]) == 0.0
    full = granmix.evaluate(**STATE, cumulants=True)
    assert full.attrs["hcs_order"] == 1 and float(full["c1"]) != 0.0
    assert float(full["kappa"]) == float(granmix.evaluate(**STATE)["kappa"])


def test_every_result_records_the_full_model():
    r = granmix.evaluate(**STATE, dimension=2, cumulants=False, equipartition=True)
    m = Approximation(dimension=2, hcs_order=0, equipartition=True)
    assert Approximation.from_attrs(r.attrs) == m
    for key, value in m.attrs().items():
        assert r.attrs[key] == value, key
    assert r.attrs["model"] == "GMD06, Maxwellian-HCS, d=2, equipartition"
    assert "first Sonine for mass flux and viscosity, second Sonine for heat flux" in r.attrs["model_description"]
    for name in granmix.OUTPUT_NAMES[1:]:
        assert r[name].attrs["model"] == r.attrs["model"], name


def test_named_presets():
    assert set(MODELS) == {"GMD06", "GMD06-Maxwellian"}
    assert Approximation.resolve("GMD06") == Approximation()
    assert Approximation.resolve("GMD06-Maxwellian", dimension=2, equipartition=True) == Approximation(
        dimension=2, hcs_order=0, equipartition=True)
    names = {Approximation(dimension=d, hcs_order=h, equipartition=e).name
             for d in (2, 3) for h in (0, 1) for e in (False, True)}
    assert len(names) == 8  # the name identifies the approximation


def run(args, capsys):
    code = main(args)
    out = capsys.readouterr()
    return code, out.out, out.err


CLI_STATE = ["coefficients", "--mass-ratio", "4", "--size-ratio", "1", "--x1", "0.2", "--alpha", "0.8", "--json"]


def test_cli_model_options(capsys):
    import json

    code, out, err = run(CLI_STATE + ["--hcs-order", "0"], capsys)
    assert code == 0, err
    data = json.loads(out)
    assert data["approximation"]["model"] == "GMD06, Maxwellian-HCS, d=3"
    assert data["approximation"]["cumulants"] is False
    code, out2, _ = run(CLI_STATE + ["--model", "GMD06-Maxwellian"], capsys)
    assert json.loads(out2)["outputs"] == data["outputs"]
    for extra, fragment in ((["--hcs-order", "0", "--cumulants"], "--cumulants contradicts --hcs-order=0"),
                            (["--sonine-order", "41"], "invalid --sonine-order=41: must be an integer in [1, 40]"),
                            (["--model", "nope"], "invalid --model='nope'"),
                            (["--truncation-error"], "--truncation-error needs --sonine-order >= 2")):
        code, out, err = run(CLI_STATE + extra, capsys)
        assert code == 2 and out == "" and err.count("\n") == 1 and fragment in err, (extra, err)


def test_cli_truncation_error_is_the_api_estimate(capsys):
    """coefficients --truncation-error --json: the 'truncation' object is evaluate's X_truncation."""
    import json

    import granmix

    code, out, err = run(CLI_STATE + ["--sonine-order", "3", "--truncation-error"], capsys)
    assert code == 0, err
    data = json.loads(out)
    r = granmix.evaluate(4, 1, 0.2, alpha=0.8, sonine_order=3, truncation_error=True)
    for name in ("D", "eta", "kappa", "lambda_star"):
        assert data["truncation"][name] == float(r[name + "_truncation"]), name
    assert data["status"] == str(r["status_text"].values)
