"""Transport coefficients in the elastic limit (small, fast versions of the
validation against the converged Chapman–Cowling hard-sphere values)."""

import pytest

from granmix.dsmc import measure_shear_viscosity, measure_tracer_diffusion
from granmix.dsmc.reference import (eta_elastic_hard_spheres,
                                    self_diffusion_elastic_hard_spheres)


def test_elastic_self_diffusion():
    ds = measure_tracer_diffusion(mass_ratio=1.0, size_ratio=1.0, alpha=1.0, particles=3000, runs=2, segments=6, seed=1,
                                  max_workers=1)
    ref = self_diffusion_elastic_hard_spheres()
    assert abs(float(ds.D) - ref) < 4 * float(ds.D_err)
    assert float(ds.D_err) < 0.02 * ref
    assert abs(float(ds.D_gk) - ref) < 4 * float(ds.D_gk_err)
    assert float(ds.zeta_star) == 0.0
    assert ds.attrs["vacf_tail_ratio"] < 0.01


def test_elastic_shear_viscosity():
    ds = measure_shear_viscosity(mass_ratio=1.0, size_ratio=1.0, x1=0.5, alpha=1.0, particles=5000,
                                 runs=2, relaxations=80,
                                 relax_length=5.0, seed=2, max_workers=1)
    ref = eta_elastic_hard_spheres()
    assert abs(float(ds.eta) - ref) < 4 * float(ds.eta_err)
    assert float(ds.eta_err) < 0.06 * ref
    # linear response: R(0) = 1 and R decays
    assert float(ds.response[0]) == pytest.approx(1.0, abs=0.1)
    assert float(ds.response.sel(s=2.0, method="nearest")) < 0.1


def test_inelastic_transport_runs_and_validates():
    d = measure_tracer_diffusion(mass_ratio=2.0, size_ratio=1.0, alpha=0.7, particles=1500, runs=1,
                                 segments=3, max_workers=1)
    assert float(d.D) > 0 and float(d.zeta_star) > 0 and float(d.gamma) > 1
    v = measure_shear_viscosity(mass_ratio=2.0, size_ratio=1.0, x1=0.3, alpha=0.7, particles=2000, runs=1,
                                relaxations=8, max_workers=1)
    assert float(v.eta) > 0 and float(v.zeta_star) > 0
    with pytest.raises(ValueError, match="alpha12"):
        measure_tracer_diffusion(1.0, 1.0, alpha22=1.0, alpha12=1.5)
    with pytest.raises(ValueError, match="epsilon"):
        measure_shear_viscosity(1.0, 1.0, 0.5, alpha=1.0, epsilon=0.4)
