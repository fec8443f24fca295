"""Homogeneous cooling state: elastic limit, one-component theory, reproducibility,
input validation, executors."""

from concurrent.futures import ThreadPoolExecutor

import numpy as np
import pytest

from granmix.dsmc import DRIFT_TOL, simulate_hcs
from granmix.dsmc.reference import cumulant_one_component, zeta_star_one_component

FAST = dict(particles=4000, runs=2, transient=5.0, duration=40.0, blocks=8, max_workers=1)


def test_elastic_limit_equipartition_and_maxwellian():
    """alpha = 1: gamma = 1 and c_i = 0 for any masses and sizes (within errors)."""
    ds = simulate_hcs(mass_ratio=4.0, size_ratio=1.5, x1=0.3, alpha=1.0, **FAST)
    assert abs(float(ds.gamma) - 1.0) < 4 * float(ds.gamma_err) + 2e-3
    for c in ("c1", "c2"):
        # finite-N microcanonical correction is O(1/N) ~ 1e-3
        assert abs(float(ds[c])) < 4 * float(ds[c + "_err"]) + 3e-3
    assert float(ds.zeta_star) == 0.0
    assert ds.attrs["max_momentum_drift"] < DRIFT_TOL
    # the velocity distribution is Maxwellian
    phi, err, mw = ds.phi.values, ds.phi_err.values, ds.phi_maxwell.values
    sel = ds.c.values < 2.0
    assert np.all(np.abs(phi[:, sel] - mw[sel]) < 5 * err[:, sel] + 2e-3)


@pytest.mark.parametrize("d", [3, 2])
def test_one_component_inelastic_hcs(d):
    """Mechanically equivalent species, alpha = 0.5: cumulant near the first Sonine
    c(alpha) and zeta* close to its theory value."""
    alpha = 0.5
    ds = simulate_hcs(mass_ratio=1.0, size_ratio=1.0, x1=0.5, alpha=alpha, dimension=d,
                      particles=6000, runs=2, transient=10.0, duration=100.0, max_workers=1)
    c_th = float(cumulant_one_component(alpha, d))
    c_mean = 0.5 * (float(ds.c1) + float(ds.c2))
    # DSMC lies 10-20 % below the first-Sonine estimate at alpha = 0.5
    assert 0.75 * c_th < c_mean < 1.05 * c_th
    assert abs(float(ds.gamma) - 1.0) < 4 * float(ds.gamma_err) + 2e-3
    z_th = float(zeta_star_one_component(alpha, d))
    assert float(ds.zeta_star) == pytest.approx(z_th, rel=0.01)
    assert ds.attrs["max_momentum_drift"] < DRIFT_TOL


def test_mixture_temperature_ratio_inelastic():
    """Heavier species hotter in the inelastic HCS (gamma > 1 for m1 > m2)."""
    ds = simulate_hcs(mass_ratio=4.0, size_ratio=1.0, x1=0.2, alpha=0.8, **FAST)
    assert float(ds.gamma) > 1.1
    assert float(ds.gamma_err) < 0.01


def test_reproducible_from_seed_and_executor_independent():
    kw = dict(mass_ratio=2.0, size_ratio=1.0, x1=0.4, alpha=0.8, particles=1000, runs=2, transient=2.0,
              duration=10.0, blocks=4)
    a = simulate_hcs(seed=7, max_workers=1, **kw)
    b = simulate_hcs(seed=7, max_workers=1, **kw)
    with ThreadPoolExecutor(2) as ex:
        c = simulate_hcs(seed=7, executor=ex, **kw)
    d = simulate_hcs(seed=8, max_workers=1, **kw)
    for name in ("gamma_blocks", "c1_blocks", "zeta_star_blocks", "phi"):
        assert np.array_equal(a[name].values, b[name].values)
        assert np.array_equal(a[name].values, c[name].values)
    assert not np.array_equal(a.gamma_blocks.values, d.gamma_blocks.values)


def test_process_pool_default_matches_serial():
    kw = dict(mass_ratio=1.0, size_ratio=1.0, x1=0.5, alpha=0.9, particles=500, runs=2, transient=1.0,
              duration=4.0, blocks=2, seed=3)
    a = simulate_hcs(max_workers=1, **kw)
    b = simulate_hcs(max_workers=2, **kw)
    assert np.array_equal(a.gamma_blocks.values, b.gamma_blocks.values)


def test_tracer_limit_hcs():
    ds = simulate_hcs(mass_ratio=2.0, size_ratio=1.0, alpha=0.8, tracer=True, tracers=2000, particles=2000,
                      runs=1, transient=5.0, duration=20.0, blocks=4, max_workers=1)
    assert ds.attrs["x1"] == 0.0 and ds.attrs["tracer"] == 1
    assert float(ds.gamma) > 1.0


@pytest.mark.parametrize("kw,name,rng", [
    (dict(alpha=0.0), "alpha11", "(0, 1]"),
    (dict(alpha=None, alpha11=1.0, alpha22=1.0, alpha12=1.2), "alpha12", "(0, 1]"),
    (dict(alpha=None, alpha11=1.0, alpha22=-0.1, alpha12=1.0), "alpha22", "(0, 1]"),
    (dict(alpha12=0.5), "alpha11/alpha22/alpha12", "not both"),
    (dict(alpha=None, alpha12=0.5), "missing restitution coefficient(s): alpha11, alpha22", ""),
    (dict(x1=0.0), "x1", "(0, 1)"),
    (dict(x1=1.0), "x1", "(0, 1)"),
    (dict(mass_ratio=-1.0), "mass_ratio", "(0, inf)"),
    (dict(size_ratio=0.0), "size_ratio", "(0, inf)"),
    (dict(dimension=4), "dimension", "2 or 3"),
    (dict(particles=2), "particles", "[4"),
    (dict(runs=0), "runs", "[1"),
    (dict(seed=-3), "seed", "non-negative"),
    (dict(duration=-1.0), "duration", "(0, inf)"),
])
def test_input_validation(kw, name, rng):
    with pytest.raises(ValueError) as exc:
        simulate_hcs(**{**dict(mass_ratio=1.0, size_ratio=1.0, x1=0.5, alpha=1.0, particles=100,
                            runs=1, duration=1.0), **kw})
    msg = str(exc.value)
    assert name in msg and rng in msg


@pytest.mark.parametrize("missing", ["mass_ratio", "size_ratio", "x1"])
def test_state_is_required(missing):
    """Issue 11: no default state (it was mu = 1, x1 = 0.5, alpha = 1), as in granmix.evaluate."""
    kw = dict(mass_ratio=1.0, size_ratio=1.0, x1=0.5, alpha=1.0, particles=100, runs=1,
              duration=1.0)
    del kw[missing]
    with pytest.raises((TypeError, ValueError), match=missing):
        simulate_hcs(**kw)
    with pytest.raises(ValueError, match="missing restitution"):
        simulate_hcs(mass_ratio=1.0, size_ratio=1.0, x1=0.5, particles=100, runs=1, duration=1.0)


def _single_gas_reference(d, alpha, closure="full"):
    """(a2, a3) of the one-component HCS, reference (computed in this repository):
    tests/reference/single_gas_sonine.csv (untruncated moment equations E4, E6)."""
    import csv
    from pathlib import Path

    path = Path(__file__).resolve().parents[1] / "reference" / "single_gas_sonine.csv"
    with open(path) as fh:
        rows = list(csv.DictReader(ln for ln in fh if not ln.startswith("#")))
    for r in rows:
        if int(r["dimension"]) == d and r["closure"] == closure and float(r["alpha"]) == alpha:
            return float(r["a2"]), float(r["a3"])
    raise KeyError((d, alpha, closure))


@pytest.mark.parametrize("d", [3, 2])
def test_a3_one_component(d):
    """a3 from <V^6> (sixth-moment Sonine coefficient): zero at alpha = 1, negative and
    close to the two-coefficient moment solution at alpha = 0.5 (a3 is of the same order
    as a2 there: -0.019 vs 0.045 in d = 3, -0.039 vs 0.065 in d = 2)."""
    el = simulate_hcs(mass_ratio=1.0, size_ratio=1.0, x1=0.5, alpha=1.0, dimension=d, particles=4000, runs=2,
                      transient=2.0, duration=20.0, max_workers=1, seed=21)
    for i in (1, 2):
        assert abs(float(el[f"a3_{i}"])) < 4 * float(el[f"a3_{i}_err"]) + 3e-3
    ds = simulate_hcs(mass_ratio=1.0, size_ratio=1.0, x1=0.5, alpha=0.5, dimension=d, particles=6000, runs=2,
                      transient=10.0, duration=60.0, max_workers=1, seed=22)
    a2_ref, a3_ref = _single_gas_reference(d, 0.5)
    a3 = 0.5 * (float(ds.a3_1) + float(ds.a3_2))
    assert a3 < 0
    assert abs(a3 - a3_ref) < 0.5 * abs(a3_ref)
    # the reported errors come from measured correlation times
    assert float(ds.gamma_tau) > 0 and float(ds.a3_1_err) > 0
    assert ds.attrs["runs_too_short"] == "" or "a3" not in ds.attrs["runs_too_short"]


def test_mixture_hcs_agrees_with_theory():
    """A mixture (mu = 2, x1 = 0.2, alpha = 0.9), where DSMC and GMD06 are known to agree
    (validation campaign in docs/dsmc.md: gamma 0.3 % apart, zeta* equal to 1e-4): the
    temperature ratio within 1 %, zeta* within 1 % and the cumulants within 0.01 of
    granmix.evaluate.  An unequal-mass error (e.g. swapped masses: gamma 0.95) or a
    wrong collision rule fails these bounds."""
    import granmix

    th = granmix.evaluate(mass_ratio=2.0, size_ratio=1.0, x1=0.2, alpha=0.9)
    ds = simulate_hcs(mass_ratio=2.0, size_ratio=1.0, x1=0.2, alpha=0.9, particles=6000, runs=2,
                      transient=10.0, duration=40.0, max_workers=1, seed=23)
    assert float(ds.gamma) == pytest.approx(float(th.gamma), rel=0.01)
    assert float(ds.gamma) > 1.03                     # heavier species hotter
    assert float(ds.zeta_star) == pytest.approx(float(th.zeta_star), rel=0.01)
    for c in ("c1", "c2"):
        assert abs(float(ds[c]) - float(th[c])) < 0.01
