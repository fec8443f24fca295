"""DSMC validator for the homogeneous inelastic Boltzmann equation of a binary
granular mixture (smooth inelastic hard spheres, d = 3, or disks, d = 2).

Experiments (each returns an :class:`xarray.Dataset` with ``*_err`` errors):

* :func:`simulate_hcs` - homogeneous cooling state: gamma = T1/T2, cumulants c1, c2,
  zeta* = zeta/nu0, scaled velocity distributions;
* :func:`measure_tracer_diffusion` - tracer (x1 -> 0) diffusion coefficient from the
  mean-square displacement (and Green–Kubo) in scaled time;
* :func:`measure_shear_viscosity` - shear viscosity from the relaxation of a
  homogeneous shear deformation of the HCS;
* :func:`measure_transport` - every Navier–Stokes coefficient (D, Dp, D', D'', L,
  lambda, eta, kappa, kappa_T, L_p) of the mixture from the DSMC solution of the
  first-order Chapman–Enskog equations.

Units: m2 = sigma2 = n = 1 (T = 1 for dimensional transport coefficients);
nu0 = sqrt(pi) n sigma12^(d-1) v0, v0 = sqrt(2T(m1+m2)/(m1 m2)).  See docs/dsmc.md.

This package imports nothing from ``granmix`` outside ``granmix.dsmc`` at import
time but the input layer ``granmix.inputs`` (the theory, ``granmix.evaluate``, is imported
lazily by the validation CLI).
"""

from ._params import MixtureParams, validate_mixture
from .engine import DRIFT_TOL, HomogeneousDSMC, MomentumDriftError
from .experiments import (NU0_DEFINITION, measure_shear_viscosity, measure_tracer_diffusion,
                          run_ensemble, simulate_hcs)
from .transport import TRANSPORT_NAMES, measure_transport

__all__ = [
    "simulate_hcs", "measure_tracer_diffusion", "measure_shear_viscosity",
    "measure_transport", "TRANSPORT_NAMES",
    "HomogeneousDSMC", "MixtureParams", "validate_mixture", "run_ensemble",
    "MomentumDriftError", "DRIFT_TOL", "NU0_DEFINITION",
]
