"""The staged kernel (granmix.kernel, granmix.theory.kernel, granmix.analyses.kernel):
records, stages inspectable from Python, the output table, reduced forms, unit independence."""

import math

import numpy as np
import pytest

import granmix
from granmix import kernel as K
from granmix.analyses import onsager
from granmix.theory import kernel as TK
from granmix.theory.parameters import mixture
from granmix.theory.records import HCSState, Transport

STATE = dict(mass_ratio=3.0, size_ratio=1.4, x1=0.3, alpha11=0.7, alpha22=0.85, alpha12=0.6)
UNITS = dict(m2=1.7, sigma2=0.6, n=2.2, T=0.8)
REDUCED = [name for name in granmix.OUTPUT_NAMES[1:] if K.OUTPUT_META[name][1] == "1"]
DIMENSIONAL = [name for name in granmix.OUTPUT_NAMES[1:] if K.OUTPUT_META[name][1] != "1"]


def test_output_table_is_consistent():
    assert len(set(K.OUTPUTS)) == len(K.OUTPUTS) and granmix.OUTPUT_NAMES == ("status",) + K.OUTPUTS
    for name, record, field, long_name, units, ref in K.OUTPUT_TABLE:
        assert field in K._RECORDS[record]._fields, name
        assert long_name and units and ref
    assert set(DIMENSIONAL) == {"D", "Dp", "Dprime", "Dpp", "L", "lambda", "eta", "kappa", "L_p", "kappa_bar"}


@pytest.mark.parametrize("opts", [dict(), dict(cumulants=False), dict(dimension=2, equipartition=True),
                                  dict(sonine_order=3), dict(hcs_order=3, dimension=2),
                                  dict(sonine_order=2, hcs_order=2, hcs_closure="linear")])
def test_stages_are_the_records_behind_every_output(opts):
    from granmix.models import Approximation

    s = K.stages(**STATE, **UNITS, **opts)
    r = granmix.evaluate(**STATE, **UNITS, **opts)
    assert s["status"] == int(r["status"]) and s["model"] == r.attrs["model"]
    for name, record, field, *_ in K.OUTPUT_TABLE:
        # the Onsager measures are differences of O(1) reduced products: the fused batch kernel
        # and the stage-by-stage calls are compiled separately and may differ in the last bits
        # of those products (not of the difference)
        floor = 1e-15 if name in ("P", "Q", "R", "P_full", "R_full") else 1e-300
        assert s[record][field] == pytest.approx(float(r[name]), rel=1e-14, abs=floor), name
    if Approximation.resolve(**opts).uses_sonine_solver:
        return
    # the GMD06 intermediates are the pieces of the transport record
    assert s["mass_flux"]["D_star"] == s["transport"]["D_star"]
    assert s["heat_flux"]["Dpp_k"] == s["transport"]["Dpp_k"] and s["viscosity"]["eta_k"] == s["transport"]["eta_k"]
    assert s["collision"]["nu_star"] == s["transport"]["nu_star"]


def test_stages_run_as_plain_python():
    """The stage functions are the same source in Python and compiled (jitable): run them
    uncompiled on the compiled HCS record and compare."""
    s = K.stages(**STATE, **UNITS)
    m = mixture(*(STATE[k] for k in ("mass_ratio", "size_ratio", "x1", "alpha11", "alpha22", "alpha12")), 3.0)
    h = HCSState(**s["hcs"])
    t, status = TK.transport_stage(m, h, 3.0, 0, 1, 0, None, None)
    assert isinstance(t, Transport) and status == 0
    for k, v in t._asdict().items():
        assert v == pytest.approx(s["transport"][k], rel=1e-12), k
    red, _ = TK.reduced_stage(m, h, t, 3.0)
    for k, v in red._asdict().items():
        assert v == pytest.approx(s["reduced"][k], rel=1e-12), k
    h2, status = TK.hcs_stage(m, 3.0, 1, 0, False)  # Python control flow around the compiled root finder
    for k, v in h2._asdict().items():
        assert v == pytest.approx(s["hcs"][k], rel=1e-12, abs=1e-15), k


def _dimensional_reference(r, d):
    """GMD06 (2.18)-(2.20), (4.9), (4.10) written with the dimensional coefficients."""
    g = {k: np.asarray(r[k]) for k in ("D", "Dp", "Dprime", "Dpp", "L", "lambda")}
    inp = {k: np.asarray(r["input_" + k]) for k in granmix.INPUT_NAMES}
    m2, n, T, x1 = inp["m2"], inp["n"], inp["T"], inp["x1"]
    m1 = inp["mass_ratio"] * m2
    rho1, rho2 = n * x1 * m1, n * (1 - x1) * m2
    rho, p = rho1 + rho2, n * T
    sig12 = 0.5 * (inp["size_ratio"] + 1) * inp["sigma2"]
    v0 = np.sqrt(2 * T * (m1 + m2) / (m1 * m2))
    nu0 = np.sqrt(np.pi) * n * sig12 ** (d - 1) * v0
    kappa = g["lambda"] - rho**2 * T**2 / (m1 * m2 * p) * g["Dpp"] * g["Dprime"] / g["D"]
    kappa_T = T * g["Dpp"] / g["D"] - (d + 2) / 2 * n / rho * (m2 - m1)
    L_p = g["L"] - rho**2 * T / (n**2 * m1 * m2) * g["Dpp"] * g["Dp"] / g["D"]
    ons = (d + 2) / 2 * n / (T * rho) * (m2 - m1) * g["D"] + n * rho**2 / (T * rho1 * rho2) * g["Dprime"]
    P_full = 2 / (d + 2) * m2 * nu0 / n * (g["Dpp"] - ons)
    C_p = rho / p * g["Dp"] - rho1 * rho2 / (p * rho**2) * (m2 - m1) * g["D"]
    C_pp = (g["L"] - (d + 2) / 2 * T * (m2 - m1) / (m1 * m2) * C_p
            - n * x1 * n * (1 - x1) / (n * p * rho) * T**2 * (m2 - m1) * g["Dpp"])
    R_full = 2 / (d + 2) * (m1 + m2) * nu0 / T * C_pp
    eta_star = np.asarray(r["eta"]) * nu0 / (rho * v0**2)
    Lp_star = -2 / (d + 2) * (m1 + m2) * nu0 * L_p / T
    return dict(kappa=kappa, kappa_T=kappa_T, L_p=L_p, kappa_bar=kappa + n * L_p, P_full=P_full, R_full=R_full,
                eta_star=eta_star, Lp_star=Lp_star, Q=nu0 * C_p)


@pytest.mark.parametrize("d", [3, 2])
@pytest.mark.parametrize("cumulants", [False, True])
def test_reduced_forms_equal_the_dimensional_definitions(d, cumulants):
    """kappa, kappa_T, L_p, P_full, R_full, eta*, L_p* are computed from reduced coefficients
    only; they equal GMD06's dimensional definitions at ordinary units."""
    rng = np.random.default_rng(12)
    k = 40
    r = granmix.evaluate(10 ** rng.uniform(-1.5, 1.5, k), 10 ** rng.uniform(-0.5, 0.5, k), rng.uniform(0.05, 0.95, k),
                         *rng.uniform(0.4, 1.0, (3, k)), m2=10 ** rng.uniform(-2, 2, k),
                         sigma2=10 ** rng.uniform(-2, 2, k),
                         n=10 ** rng.uniform(-2, 2, k), T=10 ** rng.uniform(-2, 2, k), dimension=d, cumulants=cumulants)
    ref = _dimensional_reference(r, d)
    for key, value in ref.items():
        scale = np.abs(value) + 1e-9 * np.max(np.abs(value))  # near-cancellations are rounding-limited
        np.testing.assert_array_less(np.abs(np.asarray(r[key]) - value) / scale, 1e-10, err_msg=key)


def test_reduced_onsager_forms_reduce_to_first_sonine_measures():
    """With first-Sonine D'', L the reduced P_full and R_full are GMD06's P (4.13) and R."""
    rng = np.random.default_rng(5)
    mu, x1 = 10 ** rng.uniform(-1, 1, 20), rng.uniform(0.05, 0.95, 20)
    g1, g2 = rng.uniform(0.5, 1.5, (2, 20))
    zeta, nu, D, Dp = rng.uniform(0.05, 0.5, 20), rng.uniform(1, 2, 20), rng.uniform(0.3, 1, 20), rng.normal(0, 0.3, 20)
    Dpr = -zeta / (2 * nu) * Dp
    mu12, mu21 = mu / (1 + mu), 1 / (1 + mu)
    zero = 0.0 * mu
    h = HCSState(g1 / g2, g1, g2, zeta, zero, zero, zero, zero, zero, zero, zero, zero)
    for d in (2, 3):
        m = mixture(mu, 1.0, x1, 0.9, 0.9, 0.9, d)
        fac = (d + 2) / 2 * (g1 / mu12 - g2 / mu21)
        t = Transport(nu, D, Dp, Dpr, fac * D, fac * Dp, zero, zero)  # first-Sonine D'', L
        P = onsager.onsager_p(m, h, t, d)
        np.testing.assert_allclose(onsager.onsager_dufour_violation_reduced(m, t, d), P, rtol=1e-12, atol=1e-14)
        q = onsager.onsager_q(m, t)
        np.testing.assert_allclose(onsager.pressure_violation_reduced(m, t, q, d), onsager.onsager_r(mu, g1, g2, q),
                                   rtol=1e-12, atol=1e-14)


@pytest.mark.parametrize("units", [dict(n=1e300, sigma2=1e-200), dict(n=1e300, sigma2=1e-150),
                                   dict(m2=1e-250, T=1e250, n=1e-100, sigma2=1e80), dict(m2=1e200, T=1e-200)])
@pytest.mark.parametrize("cumulants", [False, True])
def test_reduced_outputs_do_not_depend_on_the_unit_system(units, cumulants):
    """Issue 11: eta*, L_p*, P_full, R_full (and through them k_perp_c, k_par_c) used to be
    made dimensional and reduced again, and overflowed for extreme but valid units."""
    alpha = np.array([0.5, 0.8, 0.95, 1.0])
    one = granmix.evaluate(4.0, 1.5, 0.2, alpha=alpha, cumulants=cumulants)
    ext = granmix.evaluate(4.0, 1.5, 0.2, alpha=alpha, cumulants=cumulants, **units)
    for name in REDUCED:
        np.testing.assert_array_equal(ext[name].values, one[name].values, err_msg=name)
    # dimensional outputs: the unit factor times the same reduced coefficient, finite where representable
    mu, s12 = 4.0, 0.5 * (1.5 + 1) * units.get("sigma2", 1.0)
    m2, _n, T = units.get("m2", 1.0), units.get("n", 1.0), units.get("T", 1.0)
    log_v0 = 0.5 * (math.log(2 * (1 + mu) / mu) + math.log(T) - math.log(m2))
    log_eta_unit = math.log(T) - 0.5 * math.log(math.pi) - log_v0 - 2 * math.log(s12)  # log(n T/nu0)
    eta_k = one["eta"].values * math.sqrt(math.pi) * math.sqrt(2 * (1 + mu) / mu) * (0.5 * 2.5) ** 2
    if abs(log_eta_unit) < 700:
        np.testing.assert_allclose(ext["eta"].values, eta_k * math.exp(log_eta_unit), rtol=1e-12)
        ok = int(granmix.status.NONFINITE)
        assert np.all((ext["status"].values & ~ok) == (one["status"].values & ~ok))
    else:
        assert np.all(np.isinf(ext["eta"].values))
        assert np.all(ext["status"].values & granmix.status.NONFINITE)  # honest: D, eta overflow


def test_cli_reduced_outputs_do_not_depend_on_the_unit_system(capsys):
    """Issue 11: `--n 1e300 --sigma2 1e-200` gives the reduced outputs of unit values."""
    import json

    from granmix.cli import main

    base = ["coefficients", "--mass-ratio", "4", "--size-ratio", "1", "--x1", "0.2", "--alpha", "0.9", "--json"]
    assert main(base) == 0
    one = json.loads(capsys.readouterr().out)["outputs"]
    assert main(base + ["--n", "1e300", "--sigma2", "1e-200"]) == 0
    ext = json.loads(capsys.readouterr().out)["outputs"]
    for name in REDUCED:
        assert ext[name] == one[name], name
        assert one[name] is not None, name
