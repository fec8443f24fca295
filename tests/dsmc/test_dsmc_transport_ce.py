"""granmix.dsmc.measure_transport: CI-sized runs (seconds) with fixed seeds and loose but
failing-capable bounds.  The precise acceptance test (elastic hard spheres against the
converged Chapman–Enskog values, errors <= 0.5 %) is the campaign
``python benchmarks/transport_campaign.py elastic`` documented in docs/dsmc.md.

Reference values (not regressions):
* one-component / isotopic elastic hard spheres: D = 1.01896 [D]_1, eta = 1.016034 [eta]_1,
  lambda = 1.025218 [lambda]_1 (tests/reference/classical_hard_spheres.py), Dp = D' = D'' = L =
  L_p = 0 (mechanically equivalent species);
* elastic mixture mu = 4, x1 = 0.2: KineticGas table (tests/reference/kineticgas.py).
"""

import math
from concurrent.futures import ThreadPoolExecutor

import numpy as np
import pytest

from granmix.dsmc import measure_shear_viscosity, measure_tracer_diffusion
from granmix.dsmc.transport import TRANSPORT_NAMES, measure_transport
from reference import classical_hard_spheres as C
from reference import kineticgas as KG

D1 = 3.0 / (8.0 * math.sqrt(math.pi))
ETA1 = 5.0 / (16.0 * math.sqrt(math.pi))
LAM1 = 75.0 / (64.0 * math.sqrt(math.pi))
SMALL = dict(particles=3000, runs=2, cycles=2, main_repeat=1, max_workers=1)


def _close(ds, name, ref, rel):
    """|value - ref| < rel |ref|: a bound that does not rely on the error estimate (a
    jackknife over the 4 blocks of a CI-sized run is itself uncertain by a factor ~2)."""
    v = float(ds[name])
    assert abs(v - ref) < rel * abs(ref), (name, v, float(ds[name + "_err"]), ref)


def test_elastic_one_component_converged_values():
    ds = measure_transport(mass_ratio=1.0, size_ratio=1.0, x1=0.5, alpha=1.0, seed=11, **SMALL)
    _close(ds, "D", C.SELF_DIFFUSION_CONVERGED_RATIO_ISSUE * D1, 0.12)
    _close(ds, "lambda", C.LAMBDA_CONVERGED_RATIO * LAM1, 0.12)
    _close(ds, "eta", C.ETA_CONVERGED_RATIO * ETA1, 0.12)
    for name in ("D", "lambda", "eta"):
        assert 0 < float(ds[name + "_err"]) < 0.1 * abs(float(ds[name]))
    # mechanically equivalent species: no pressure or thermal diffusion, no D'', L
    for name, scale in (("Dp", D1), ("Dprime", D1), ("L", LAM1), ("Dpp", LAM1)):
        assert abs(float(ds[name])) < 0.15 * scale, name
    # sigma = 0 values of the sources are exact projections (docs/dsmc.md)
    assert float(ds.response_j.sel(type="X0")[0]) == pytest.approx(-0.25, rel=0.05)
    # <(m/2) c^2 c_x | S_T> = -(m/2)<c^2 c_x^2> = -5/32 (Maxwellian, <c_x^2> = 1/4)
    assert float(ds.response_q.sel(type="T")[0]) == pytest.approx(-5 / 32, rel=0.05)
    assert ds.attrs["elastic"] == 1 and float(ds.zeta_star) == 0.0


def test_elastic_mixture_against_kineticgas():
    ds = measure_transport(mass_ratio=4.0, size_ratio=1.0, x1=0.2, alpha=1.0, seed=12, **SMALL)
    rows = KG.select(KG.load(), set="gmd06", mass_ratio=4.0, size_ratio=1.0, x1=0.2)
    top = int(np.argmax(rows["N"]))
    for name in ("D", "Dp", "Dpp", "L", "lambda", "kappa"):
        _close(ds, name, float(rows[name][top]), 0.25)
    _close(ds, "eta", float(rows["eta"][top - 1]), 0.25)          # eta: N <= 5 stored
    # D' (0.0226, nonzero for elastic mixtures) and L_p = 0 need the campaign's
    # statistics (docs/dsmc.md); here only that they are small compared with D, L
    assert abs(float(ds.Dprime)) < 0.5 * float(rows["D"][top])
    assert abs(float(ds.L_p)) < 0.5 * float(rows["L"][top])


def test_overlap_with_tracer_diffusion_and_shear_viscosity():
    """Mechanically equivalent species at alpha = 0.8: the mutual diffusion coefficient
    equals the self-diffusion (tracer) coefficient and eta is the one of the existing
    shear-relaxation method - three independent measurements of the same numbers."""
    ds = measure_transport(mass_ratio=1.0, size_ratio=1.0, x1=0.5, alpha=0.8, seed=13, aux_duration=40.0,
                           shape_order=1, **SMALL)
    tr = measure_tracer_diffusion(mass_ratio=1.0, size_ratio=1.0, alpha=0.8, particles=3000, runs=2,
                                  segments=6, seed=14, max_workers=1)
    sv = measure_shear_viscosity(mass_ratio=1.0, size_ratio=1.0, x1=0.5, alpha=0.8, particles=3000, runs=2,
                                 relaxations=80, seed=15, max_workers=1)
    for a, b in ((ds.D, tr.D), (ds.eta, sv.eta)):
        name = a.name
        err = math.hypot(float(ds[name + "_err"]), float((tr if name == "D" else sv)[
            name + "_err"]))
        assert abs(float(a) - float(b)) < 4 * err + 0.03 * float(b), (name, float(a), float(b))
    assert float(ds.zeta_star) == pytest.approx(float(tr.zeta_star), rel=0.02)


def test_reproducible_and_executor_independent():
    kw = dict(mass_ratio=2.0, size_ratio=1.0, x1=0.4, alpha=1.0, particles=800, runs=2, cycles=1,
              main_repeat=1, window=2.0, window_shear=2.0, seed=5)
    a = measure_transport(max_workers=1, **kw)
    b = measure_transport(max_workers=1, **kw)
    with ThreadPoolExecutor(2) as ex:
        c = measure_transport(executor=ex, **kw)
    d = measure_transport(max_workers=1, **{**kw, "seed": 6})
    for name in TRANSPORT_NAMES:
        assert float(a[name]) == float(b[name]) == float(c[name]), name
    assert np.array_equal(a.response_j.values, c.response_j.values)
    assert float(a.D) != float(d.D)
    assert a.attrs["collisions"] > 0 and a.attrs["cpu_time_s"] > 0


@pytest.mark.parametrize("kw,name", [
    (dict(alpha=1.5), "alpha11"),
    (dict(x1=1.0), "x1"),
    (dict(particles=5), "particles"),
    (dict(runs=1, cycles=1), "runs * cycles"),
    (dict(amplitude=2.0), "amplitude"),
    (dict(shape_order=9), "shape_order"),
    (dict(groups=[["X0", "P", "T", "U"]]), "groups"),
    (dict(dimension=4), "dimension"),
])
def test_input_validation(kw, name):
    with pytest.raises(ValueError, match=name.split()[0]):
        measure_transport(**{**dict(mass_ratio=1.0, size_ratio=1.0, x1=0.5, alpha=1.0, particles=400,
                                 runs=2, cycles=1, max_workers=1), **kw})
