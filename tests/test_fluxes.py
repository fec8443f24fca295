"""Flux-level API granmix.fluxes: mass conservation and label symmetry, the heat-flow identity
of GMD06 (2.15)-(2.20), the pressure tensor, and Onsager's relations in the elastic limit where
they hold at GMD06's orders of the Sonine approximation (docs/theory.md, Sec. 9)."""

import math

import numpy as np
import pytest

import granmix
from granmix import State
from granmix.inputs import relabelled

RNG = np.random.default_rng(2024)


def _states(k, elastic=False):
    mu, om, x1 = 10 ** RNG.uniform(-1.2, 1.2, k), 10 ** RNG.uniform(-0.5, 0.5, k), RNG.uniform(0.05, 0.95, k)
    a = np.ones((3, k)) if elastic else RNG.uniform(0.5, 1.0, (3, k))
    units = dict(m2=10 ** RNG.uniform(-1, 1, k), sigma2=10 ** RNG.uniform(-1, 1, k), n=10 ** RNG.uniform(-1, 1, k),
                 T=10 ** RNG.uniform(-1, 1, k))
    return dict(mass_ratio=mu, size_ratio=om, x1=x1, alpha11=a[0], alpha22=a[1], alpha12=a[2], **units)


def _gradients(k, d):
    grads = {g: RNG.normal(size=(k, d)) for g in ("grad_x1", "grad_p", "grad_T")}
    return grads | {"grad_u": RNG.normal(size=(k, d, d))}


def _scale(f, key):
    return np.max(np.abs(f[key].values), axis=-1, keepdims=True)


@pytest.mark.parametrize("d", [3, 2])
@pytest.mark.parametrize("cumulants", [True, False])
@pytest.mark.parametrize("elastic", [False, True])
def test_j1_plus_j2_vanishes_and_fluxes_do_not_depend_on_the_labels(d, cumulants, elastic):
    """j2 is computed independently as the species-1 flux of the relabelled mixture (grad x2 =
    -grad x1): j1 + j2 = 0 needs D symmetric and D_p, D' antisymmetric under 1 <-> 2 (for
    elastic gases this is Onsager's L_12 = L_21 together with mass conservation); q, J_q and the
    pressure tensor are the same whichever species is called 1."""
    k = 12
    s = _states(k, elastic)
    g = _gradients(k, d)
    f = granmix.fluxes(s, **g, dimension=d, cumulants=cumulants)
    swapped = granmix.fluxes(relabelled(s), grad_x1=-g["grad_x1"], grad_p=g["grad_p"], grad_T=g["grad_T"],
                             grad_u=g["grad_u"], dimension=d, cumulants=cumulants)
    assert np.all(np.abs(f["j1"].values + swapped["j1"].values) <= 1e-9 * _scale(f, "j1"))
    for key in ("q", "J_q"):
        assert np.all(np.abs(f[key].values - swapped[key].values) <= 1e-9 * _scale(f, key)), key
    np.testing.assert_allclose(f["P"].values, swapped["P"].values, rtol=1e-9)
    np.testing.assert_array_equal(f["j2"].values, -f["j1"].values)


@pytest.mark.parametrize("d", [3, 2])
def test_heat_flow_identity(d):
    """J_q = -kappa grad T + (rho p/(m1 m2 n^2)) kappa_T j1 - L_p grad p (GMD06 (2.15)-(2.20)):
    the fluxes (from D, D_p, D', D'', L, lambda) against kappa, kappa_T, L_p (computed by the
    kernel from the reduced coefficients)."""
    k = 15
    s = _states(k)
    g = _gradients(k, d)
    r = granmix.evaluate(**s, dimension=d)
    f = granmix.fluxes(r, **g)
    m2, n, T = (s[k_][:, None] for k_ in ("m2", "n", "T"))
    m1 = s["mass_ratio"][:, None] * m2
    rho = n * (s["x1"][:, None] * m1 + (1 - s["x1"][:, None]) * m2)
    c = {k_: np.asarray(r[k_])[:, None] for k_ in ("kappa", "kappa_T", "L_p")}
    expected = -c["kappa"] * g["grad_T"] + rho * n * T / (m1 * m2 * n**2) * c["kappa_T"] * f["j1"].values \
        - c["L_p"] * g["grad_p"]
    np.testing.assert_allclose(f["J_q"].values, expected, rtol=1e-10, atol=1e-12 * np.max(np.abs(expected)))


def test_pressure_tensor():
    s = State(2.0, 1.3, 0.4, alpha=0.8, n=2.0, T=1.5)
    r = granmix.evaluate(**s.arguments())
    shear = np.zeros((3, 3))
    shear[0, 1] = 0.7  # u_x = 0.7 y
    f = granmix.fluxes(r, grad_u=shear)
    P = f["P"].values
    assert P[0, 1] == pytest.approx(-float(r["eta"]) * 0.7, rel=1e-15) and P[1, 0] == P[0, 1]
    g = np.random.default_rng(0).normal(size=(3, 3))
    P = granmix.fluxes(r, grad_u=g)["P"].values
    np.testing.assert_allclose(P, P.T, rtol=0, atol=1e-15)
    assert np.trace(P) == pytest.approx(3 * 2.0 * 1.5, rel=1e-14)  # the viscous part is traceless


def _responses(r, d, which):
    """Fluxes for a unit 'force' along x: the diffusion force X1 - X2 = n rho/(rho1 rho2) d12
    (d12 = grad x1 + n1 n2 (m2 - m1)/(n rho) grad ln p, GMD06 (4.5)), the thermal force
    grad T/T^2, or a pressure gradient at zero diffusion force."""
    i = {k: float(r["input_" + k]) for k in granmix.INPUT_NAMES}
    m2, n, T, x1 = i["m2"], i["n"], i["T"], i["x1"]
    m1 = i["mass_ratio"] * m2
    rho1, rho2 = n * x1 * m1, n * (1 - x1) * m2
    rho, p = rho1 + rho2, n * T
    e = np.eye(d)[0]
    if which == "diffusion":   # X1 - X2 = e at constant p, T
        return granmix.fluxes(r, grad_x1=rho1 * rho2 / (n * rho) * e)
    if which == "thermal":     # grad T / T^2 = e at constant p, x1
        return granmix.fluxes(r, grad_T=T * T * e)
    # grad p = e with grad x1 chosen so that X1 - X2 = 0, constant T
    return granmix.fluxes(r, grad_p=e, grad_x1=-(n * x1 * n * (1 - x1) * (m2 - m1) / (n * rho)) * e / p)


@pytest.mark.parametrize("d", [3, 2])
@pytest.mark.parametrize("cumulants", [True, False])
def test_onsager_relations_at_the_flux_level_in_the_elastic_limit(d, cumulants):
    """Elastic mixtures: C_p = C_p' = 0 -- a pure pressure gradient at zero diffusion force
    drives neither mass nor heat -- holds at GMD06's orders (D, D_p first Sonine; L, D'' second
    Sonine, both from the same solution).  L_1q = L_q1 does *not* hold at these orders: D' is a
    first-Sonine coefficient (zero) while D'' is second Sonine; the flux-level violation is
    exactly the measure P_full of the kernel (docs/theory.md, Sec. 9)."""
    for mu, om, x1 in ((4.0, 1.0, 0.2), (0.3, 2.0, 0.6), (1.7, 0.6, 0.45)):
        r = granmix.evaluate(mu, om, x1, alpha=1.0, m2=1.3, sigma2=0.7, n=2.0, T=0.6, dimension=d,
                             cumulants=cumulants)
        diff, heat, pres = (_responses(r, d, w) for w in ("diffusion", "thermal", "pressure"))
        L11 = -float(diff["j1"][0])
        Lq1 = -float(diff["J_q"][0])
        L1q = -float(heat["j1"][0])
        assert L11 > 0
        # C_p = C_p' = 0: the pressure-gradient and composition-gradient terms cancel (scale:
        # the pressure-gradient term alone, grad p = 1)
        rho = float(r["input_n"]) * (x1 * mu + 1 - x1) * 1.3
        assert abs(float(pres["j1"][0])) < 1e-12 * rho / (2.0 * 0.6) * abs(float(r["Dp"]))
        assert abs(float(pres["J_q"][0])) < 1e-12 * abs(float(r["L"]))
        assert abs(float(r["Dp"])) > 0 and abs(float(r["L"])) > 0  # (not a 0 = 0 test)
        # L_1q = rho T D' = 0 at first Sonine, L_q1 != 0 from the second-Sonine D'': the violation
        # is P_full = (2/(d+2)) (m2 nu0/n) [D'' - D''_Onsager]
        assert L1q == 0.0 and abs(Lq1) > 0
        i = {k: float(r["input_" + k]) for k in granmix.INPUT_NAMES}
        m1, m2, n, T = i["mass_ratio"] * i["m2"], i["m2"], i["n"], i["T"]
        rho1, rho2 = n * i["x1"] * m1, n * (1 - i["x1"]) * m2
        s12 = 0.5 * (i["size_ratio"] + 1) * i["sigma2"]
        nu0 = math.sqrt(math.pi) * n * s12 ** (d - 1) * math.sqrt(2 * T * (m1 + m2) / (m1 * m2))
        expected = T**2 * rho1 * rho2 / (n * (rho1 + rho2)) * (d + 2) / 2 * n / (m2 * nu0) * float(r["P_full"])
        assert Lq1 - L1q == pytest.approx(expected, rel=1e-10)


def test_inelastic_mixtures_violate_cp_at_the_flux_level():
    """Control: the same pressure-gradient test fails for an inelastic mixture (C_p = Q/nu0)."""
    r = granmix.evaluate(4.0, 1.0, 0.2, alpha=0.7)
    pres = _responses(r, 3, "pressure")
    diff = _responses(r, 3, "diffusion")
    assert abs(float(pres["j1"][0])) > 1e-3 * abs(float(diff["j1"][0])) * float(r["input_n"])


def test_fluxes_accept_a_state_a_mapping_or_an_evaluation():
    s = State(4.0, 1.0, 0.2, alpha=0.9, n=3.0)
    g = dict(grad_x1=[0.1, 0.0, 0.0], grad_T=[0.0, 0.2, 0.0])
    a = granmix.fluxes(s, **g, cumulants=False)
    b = granmix.fluxes(dict(mass_ratio=4.0, size_ratio=1.0, x1=0.2, alpha=0.9, n=3.0), **g, cumulants=False)
    c = granmix.fluxes(granmix.evaluate(**s.arguments(), cumulants=False), **g)
    for key in ("j1", "q", "J_q", "P"):
        np.testing.assert_array_equal(a[key].values, b[key].values)
        np.testing.assert_array_equal(a[key].values, c[key].values)
    assert a.attrs["model"] == "GMD06, Maxwellian-HCS, d=3"
    with pytest.raises(ValueError, match="not both"):
        granmix.fluxes(c, **g, cumulants=True)
    with pytest.raises(ValueError, match=r"invalid grad_T of shape \(2,\): the last axis must hold the 3 components"):
        granmix.fluxes(s, grad_T=[1.0, 2.0])
    bad = granmix.fluxes(State(4.0, 1.0, 1.2, alpha=0.9), **g)  # errors="flag": NaN + status
    assert int(bad["status"]) == granmix.status.INVALID_INPUT and np.isnan(bad["j1"].values).all()
    with pytest.raises(ValueError, match="invalid x1=1.2"):
        granmix.fluxes(State(4.0, 1.0, 1.2, alpha=0.9), **g, errors="raise")
