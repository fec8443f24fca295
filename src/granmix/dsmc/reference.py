"""Reference values used to validate the DSMC measurements.

* Elastic hard spheres (d = 3), Chapman–Enskog converged in the Sonine expansion
  (literature values, Chapman & Cowling; Pekeris & Alterman 1957):
  eta = 1.016034 eta_1, eta_1 = 5/(16 sigma^2) sqrt(m T / pi);
  D = 1.01896 D_1, D_1 = 3/(8 n sigma^2) sqrt(T/(pi m)) (self-diffusion).
* One-component inelastic HCS, first Sonine approximation:
  c(alpha) = 2 a2 = 32(1-alpha)(1-2 alpha^2)/[9 + 24d + (8d-41)alpha + 30 alpha^2(1-alpha)],
  zeta* = zeta/nu0 = (1-alpha^2) pi^((d-2)/2)/(d Gamma(d/2)) (1 + 3c/32) with the
  package's unit nu0 = sqrt(pi) n sigma^(d-1) v0, v0 = sqrt(4T/m) (equal masses).
"""

from __future__ import annotations

import math

import numpy as np

__all__ = [
    "ETA_SONINE_FACTOR_3D", "D_SONINE_FACTOR_3D", "eta_first_chapman_cowling",
    "self_diffusion_first_chapman_cowling", "eta_elastic_hard_spheres",
    "self_diffusion_elastic_hard_spheres", "cumulant_one_component",
    "zeta_star_one_component", "maxwellian_phi", "sonine_phi", "zeta_star_maxwellian_bath",
]

#: eta / eta_1 for elastic hard spheres (converged Sonine expansion)
ETA_SONINE_FACTOR_3D = 1.016034
#: D / D_1 for the self-diffusion of elastic hard spheres (converged)
D_SONINE_FACTOR_3D = 1.01896


def eta_first_chapman_cowling(m=1.0, sigma=1.0, T=1.0) -> float:
    return 5.0 / (16.0 * sigma**2) * math.sqrt(m * T / math.pi)


def self_diffusion_first_chapman_cowling(m=1.0, sigma=1.0, T=1.0, n=1.0) -> float:
    return 3.0 / (8.0 * n * sigma**2) * math.sqrt(T / (math.pi * m))


def eta_elastic_hard_spheres(m=1.0, sigma=1.0, T=1.0) -> float:
    return ETA_SONINE_FACTOR_3D * eta_first_chapman_cowling(m, sigma, T)


def self_diffusion_elastic_hard_spheres(m=1.0, sigma=1.0, T=1.0, n=1.0) -> float:
    return D_SONINE_FACTOR_3D * self_diffusion_first_chapman_cowling(m, sigma, T, n)


def cumulant_one_component(alpha, d=3):
    """c = 2 a2 of the one-component HCS, first Sonine approximation."""
    a = np.asarray(alpha, dtype=float)
    return 32 * (1 - a) * (1 - 2 * a**2) / (9 + 24 * d + (8 * d - 41) * a
                                           + 30 * a**2 * (1 - a))


def zeta_star_one_component(alpha, d=3, cumulant=True):
    """zeta/nu0 for a one-component gas, nu0 = sqrt(pi) n sigma^(d-1) sqrt(4T/m)."""
    a = np.asarray(alpha, dtype=float)
    z = (1 - a**2) * math.pi ** ((d - 2) / 2) / (d * math.gamma(d / 2))
    if cumulant:
        z = z * (1 + 3 * cumulant_one_component(a, d) / 32)
    return z


def zeta_star_maxwellian_bath(alpha22, d, sigma12, m1, m2=1.0):
    """Maxwellian estimate of the bath cooling rate in units of the mixture nu0
    (used only to choose default run lengths in the tracer problem)."""
    zeta = (2.0 / d) * (1 - alpha22**2) * math.pi ** ((d - 1) / 2) / math.gamma(d / 2) \
        * math.sqrt(1.0 / m2)  # n = sigma22 = T = 1
    nu0 = math.sqrt(math.pi) * sigma12 ** (d - 1) * math.sqrt(2 * (m1 + m2) / (m1 * m2))
    return zeta / nu0


def maxwellian_phi(c, d=3):
    """Maxwellian in the species-scaled velocity c = V/sqrt(2 T_i/m_i)."""
    c = np.asarray(c, dtype=float)
    return math.pi ** (-d / 2) * np.exp(-c**2)


def sonine_phi(c, cumulant, d=3):
    """First-Sonine form phi_M [1 + a2 S2(c^2)], a2 = cumulant/2."""
    c = np.asarray(c, dtype=float)
    x = c**2
    s2 = 0.5 * x**2 - 0.5 * (d + 2) * x + d * (d + 2) / 8.0
    return maxwellian_phi(c, d) * (1 + 0.5 * cumulant * s2)
