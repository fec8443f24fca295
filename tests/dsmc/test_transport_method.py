"""The algebra of the Chapman–Enskog transport measurement (no simulation):
the gradient propagator, the combination of responses into coefficients, Simpson's
rule, the Sonine moment relations.

The strongest check: fed with the *first-Sonine model* of the responses (every
mass-flux response relaxes as exp(-(nu* - zeta*/2) s) from its exact initial value),
the time-domain combination of granmix.dsmc.transport must reproduce GMD06's
algebraic first-Sonine D, Dp, D' (Eqs. (2.9)-(2.11)) with all the cooling couplings
(zeta*, d zeta*/d x1, the p-T coupling) - an independent test of the derivation in
docs/dsmc.md against the theory module.
"""

import math

import numpy as np
import pytest
from scipy.linalg import expm

import granmix
from granmix.dsmc import validate_mixture
from granmix.dsmc.sonine import (a2_from_moments, a3_from_moments, maxwell_moment,
                                 sonine_coefficients, sonine_expectations, sonine_values)
from granmix.dsmc.transport import (HCSInputs, coefficients_from_integrals,
                                    gradient_propagator, integrate_channels,
                                    simpson_uniform)


@pytest.mark.parametrize("zeta,dzeta", [(0.3, 0.7), (0.05, -1.2), (0.0, 0.4)])
def test_gradient_propagator_is_matrix_exponential(zeta, dzeta):
    M = np.array([[0.0, 0.0, 0.0],
                  [-dzeta, -zeta, zeta / 2],
                  [-dzeta, -zeta, zeta / 2]])
    for s in (0.0, 0.3, 2.0, 11.0):
        np.testing.assert_allclose(gradient_propagator(s, zeta, dzeta), expm(-M * s),
                                   rtol=1e-12, atol=1e-13)


def test_simpson_exact_for_cubics():
    for n in (3, 4, 5, 10, 11):
        x = np.linspace(0.0, 2.0, n + 1)
        y = 1 + x - 3 * x ** 2 + 0.5 * x ** 3
        assert simpson_uniform(y, x[1] - x[0]) == pytest.approx(2 + 2 - 8 + 2, rel=1e-13)


@pytest.mark.parametrize("mu,x1,alpha,d", [(4.0, 0.2, 0.7, 3), (0.5, 0.3, 0.6, 2),
                                           (2.0, 0.6, 0.9, 3), (1.0, 0.5, 1.0, 3)])
def test_first_sonine_model_reproduces_gmd06_mass_flux(mu, x1, alpha, d):
    r = granmix.evaluate(mass_ratio=mu, size_ratio=1.0, x1=x1, alpha=alpha, dimension=d)
    p = validate_mixture(mu, 1.0, x1, alpha, alpha, alpha, d)
    g, g1 = float(r.gamma), float(r.gamma1)
    z, nu = float(r.zeta_star), float(r.nu_star)
    dz, dg = float(r.dzeta_dx1), float(r.dgamma_dx1)
    x2 = 1 - x1
    dg1 = (dg * x2 - g * (g - 1)) / (x1 * g + x2) ** 2         # d gamma1/d x1
    v0 = p.v0()
    mbar = x1 * mu + x2
    # exact mass projections of the scaled sources (docs/theory.md section 4)
    Rx0 = -(g1 + x1 * dg1) / v0 ** 2
    Rp0 = -x1 * (g1 - mu / mbar) / v0 ** 2
    s = np.linspace(0.0, 60.0 / (nu - z), 6001)
    decay = np.exp(-(nu - 0.5 * z) * s)
    zero = np.zeros(s.size)
    curves = {"X0": np.stack([Rx0 * decay, zero]), "P": np.stack([Rp0 * decay, zero]),
              "T": np.stack([zero, zero])}
    Ij, Iq, Ie, _ = integrate_channels(curves, s, zero, s, HCSInputs(zeta=z, dzeta=dz))
    c = coefficients_from_integrals(Ij, Iq, Ie, p)
    for k in ("D", "Dp", "Dprime"):
        assert c[k] == pytest.approx(float(r[k]), rel=1e-8, abs=1e-12), k


def test_shear_integral_one_component_first_sonine():
    """R_U relaxing at nu_eta* - zeta* from -1/v0^2 gives eta = nT/(nu_eta - zeta/2)."""
    p = validate_mixture(1.0, 1.0, 0.5, 0.8, 0.8, 0.8, 3)
    nu_eta, z = 1.3, 0.25
    s = np.linspace(0, 80.0, 8001)
    R = -np.exp(-(nu_eta - z) * s) / p.v0() ** 2
    zero = np.zeros((2, s.size))
    _, _, Ie, _ = integrate_channels({"X0": zero, "P": zero, "T": zero}, s, R, s,
                                     HCSInputs(zeta=z))
    with np.errstate(divide="ignore", invalid="ignore"):
        c = coefficients_from_integrals(np.ones(3), np.ones(3), Ie, p)
    assert c["eta"] == pytest.approx(1.0 / (p.nu0() * (nu_eta - z / 2)), rel=1e-7)


@pytest.mark.parametrize("d", [2, 3])
def test_sonine_polynomials_and_moment_relations(d):
    # S2 of GMD06 (2.25)
    np.testing.assert_allclose(sonine_coefficients(2, d), [d * (d + 2) / 8, -(d + 2) / 2, 0.5])
    # a2, a3 of f = f_M (1 + a2 S2 + a3 S3): moments by quadrature over x^(d/2-1) e^-x
    a2, a3 = 0.07, -0.02
    x = np.linspace(1e-12, 80.0, 400001)
    w = x ** (d / 2 - 1) * np.exp(-x) / math.gamma(d / 2)
    f = w * (1 + a2 * sonine_values(2, d, x) + a3 * sonine_values(3, d, x))
    mom = [np.trapezoid(f * x ** k, x) for k in range(7)]
    assert mom[0] == pytest.approx(1.0, abs=1e-6)
    assert a2_from_moments(mom[2], d) == pytest.approx(a2, abs=1e-5)
    assert a3_from_moments(mom[2], mom[3], d) == pytest.approx(a3, abs=1e-5)
    mean, gram = sonine_expectations(mom, d, 3)
    norm = [math.gamma(k + d / 2) / (math.factorial(k) * math.gamma(d / 2)) for k in range(4)]
    assert mean[2] == pytest.approx(a2 * norm[2], rel=1e-4)
    assert mean[3] == pytest.approx(a3 * norm[3], rel=1e-4)
    assert maxwell_moment(3, 3) == pytest.approx(105 / 8)
    assert gram[0, 0] == pytest.approx(1.0, abs=1e-6)
