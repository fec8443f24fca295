"""Collision kernel: conservation laws, energy loss per collision, collision kernel."""

import math

import numpy as np
import pytest

from granmix.dsmc import HomogeneousDSMC, validate_mixture
from granmix.dsmc import kernel as K
from granmix.dsmc.numpy_ref import ntc_step_numpy
from granmix.dsmc.reference import zeta_star_one_component


@pytest.mark.parametrize("d", [2, 3])
def test_single_collision_energy_loss_and_momentum(d):
    rng = np.random.default_rng(1)
    for _ in range(200):
        mi, mj = rng.uniform(0.1, 10.0, 2)
        alpha = rng.uniform(0.05, 1.0)
        vi, vj = rng.normal(size=(2, d))
        g = vi - vj
        s = rng.normal(size=d)
        s /= np.linalg.norm(s)
        if s @ g < 0:
            s = -s
        vi2, vj2, de = K.collide_pair(vi, vj, mi, mj, alpha, s)
        e0 = 0.5 * (mi * vi @ vi + mj * vj @ vj)
        e1 = 0.5 * (mi * vi2 @ vi2 + mj * vj2 @ vj2)
        expected = 0.5 * (1 - alpha**2) * mi * mj / (mi + mj) * (s @ g) ** 2
        assert de == pytest.approx(expected, rel=1e-12)
        assert e0 - e1 == pytest.approx(expected, rel=1e-9, abs=1e-13)
        np.testing.assert_allclose(mi * vi2 + mj * vj2, mi * vi + mj * vj, atol=1e-13)
        # normal relative velocity reversed and multiplied by alpha
        assert (vi2 - vj2) @ s == pytest.approx(-alpha * (g @ s), rel=1e-10, abs=1e-13)
        # collision rule v_i' = v_i - mu_ji (1 + alpha)(s.g) s
        np.testing.assert_allclose(vi2, vi - mj / (mi + mj) * (1 + alpha) * (s @ g) * s,
                                   atol=1e-13)


@pytest.mark.parametrize("d", [2, 3])
def test_step_conservation_and_dissipation_bookkeeping(d):
    p = validate_mixture(4.0, 1.5, 0.3, 0.6, 0.8, 0.7, d)
    sim = HomogeneousDSMC(p, 3000, seed=3)
    P0 = sim.momentum()
    scale = math.sqrt(np.sum(np.where(np.arange(sim.n) < sim.n1, p.m1, p.m2))
                      * 2 * sim.kinetic_energy())
    for _ in range(20):
        e0 = sim.kinetic_energy()
        nc, ncoll, de, log = sim.step_raw(0.05, nlog=100000)
        e1 = sim.kinetic_energy()
        assert ncoll > 0
        assert e0 - e1 == pytest.approx(de, rel=1e-9)
        # per-collision energy loss equals the (1 - alpha^2) formula: summed
        assert log[:, 2].sum() == pytest.approx(de, rel=1e-10)
        assert np.all(log[:, 0] > 0) and np.all(log[:, 0] <= 1 + 1e-12)
        assert np.linalg.norm(sim.momentum() - P0) / scale < 1e-13


@pytest.mark.parametrize("d,expected", [(3, 0.5), (2, 2.0 / 3.0)])
def test_collision_vector_distribution(d, expected):
    """sigma is drawn with density ∝ Theta(s.g)(s.g): <(s.ghat)^2> = B3/B1."""
    p = validate_mixture(1, 1, 0.5, 1, 1, 1, d)
    sim = HomogeneousDSMC(p, 20000, seed=5)
    _, ncoll, _, log = sim.step_raw(0.5, nlog=200000)
    cos = log[:, 0]
    assert cos.size > 10000
    assert np.mean(cos**2) == pytest.approx(expected, abs=4 * np.std(cos**2) / math.sqrt(cos.size))


@pytest.mark.parametrize("d", [2, 3])
def test_collision_rate_is_boltzmann_hard_sphere_rate(d):
    """Collisions per particle per unit time = n sigma^(d-1) int dsigma Theta(s.g)(s.g)
    averaged over the Maxwellian: n sigma^(d-1) beta_d <|g|>, beta_3 = pi, beta_2 = 2,
    <|g|> = sqrt(4T/m) Gamma((d+1)/2)/Gamma(d/2)."""
    p = validate_mixture(1, 1, 0.5, 1, 1, 1, d)
    rates = []
    for seed in range(3):
        sim = HomogeneousDSMC(p, 20000, seed=seed)
        T = sim.temperature()
        _, ncoll, _, _ = sim.step_raw(0.2)
        rates.append(2.0 * ncoll / sim.n / 0.2 / math.sqrt(T))
    beta = math.pi if d == 3 else 2.0
    gmean = 2.0 * math.gamma((d + 1) / 2) / math.gamma(d / 2)
    assert np.mean(rates) == pytest.approx(beta * gmean, rel=0.015)


def test_initial_cooling_rate_matches_maxwellian():
    """Starting from a Maxwellian the cooling rate is the Maxwellian zeta* (c = 0)."""
    for d in (2, 3):
        alpha = 0.6
        p = validate_mixture(1, 1, 0.5, alpha, alpha, alpha, d)
        zs = []
        for seed in range(4):
            sim = HomogeneousDSMC(p, 20000, seed=seed)
            ser = sim.advance(4, 0.02)  # s = 0.08: the cumulant is still ~1e-3
            zs.append(ser[:, K.COL["dlnT"]].sum() / ser[:, K.COL["ds"]].sum())
        assert np.mean(zs) == pytest.approx(zeta_star_one_component(alpha, d, cumulant=False),
                                            rel=0.02)


def test_tracer_mode_leaves_bath_untouched_by_tracers():
    p = validate_mixture(3.0, 2.0, 0.5, 1.0, 1.0, 0.5, 3, tracer=True)
    sim = HomogeneousDSMC(p, 2000, seed=2, tracer=True, tracers=500)
    bath0 = sim.v[sim.n1:].copy()
    # elastic bath (alpha22 = 1): bath energy exactly conserved although alpha12 < 1
    e0 = sim.kinetic_energy()
    P0 = sim.momentum()
    for _ in range(10):
        sim.step_raw(0.05)
    assert sim.kinetic_energy() == pytest.approx(e0, rel=1e-12)
    np.testing.assert_allclose(sim.momentum(), P0, atol=1e-10)
    assert not np.array_equal(bath0, sim.v[sim.n1:])  # bath-bath collisions happened


def test_numpy_reference_step_conserves_and_dissipates():
    p = validate_mixture(2.0, 1.0, 0.4, 0.7, 0.8, 0.9, 3)
    sim = HomogeneousDSMC(p, 4000, seed=8)
    rng = np.random.default_rng(0)
    rem = np.zeros(1)
    P0 = sim.momentum()
    e0 = sim.kinetic_energy()
    nc, ncoll, de = ntc_step_numpy(sim.v, sim.n1, sim.m, sim.sigp, sim.alpha, sim.beta,
                                   sim.volume, sim.gmax, rem, 0.2, rng)
    assert ncoll > 0
    assert e0 - sim.kinetic_energy() == pytest.approx(de, rel=1e-9)
    np.testing.assert_allclose(sim.momentum(), P0, atol=1e-10)


def test_rng_reproducible():
    a = K.uniform_array(K.make_rng_state(123), 5)
    b = K.uniform_array(K.make_rng_state(123), 5)
    c = K.uniform_array(K.make_rng_state(124), 5)
    assert np.array_equal(a, b) and not np.array_equal(a, c)
    assert np.all((a >= 0) & (a < 1))
