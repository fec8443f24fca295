"""Python driver around the compiled kernels: one homogeneous DSMC system."""

from __future__ import annotations

import math

import numpy as np

from . import kernel as K
from ._params import MixtureParams, check_int

__all__ = ["HomogeneousDSMC", "MomentumDriftError", "beta_d", "DRIFT_TOL"]

#: tolerated change of the total momentum in one step, relative to the natural scale
#: sqrt(M sum m v^2) of the system (floating-point level; observed ~1e-17)
DRIFT_TOL = 1e-12


_NO_FLUXES = np.empty((0, 1))


class MomentumDriftError(AssertionError):
    """Total momentum was not conserved to floating-point accuracy."""


def beta_d(d: int) -> float:
    """int dsigma Theta(sigma.ghat)(sigma.ghat) = pi^((d-1)/2)/Gamma((d+1)/2)."""
    return math.pi ** ((d - 1) / 2) / math.gamma((d + 1) / 2)


def _as_seedseq(seed) -> np.random.SeedSequence:
    if isinstance(seed, np.random.SeedSequence):
        return seed
    if seed is None:
        raise ValueError("seed must be a non-negative integer, got None")
    if isinstance(seed, bool) or not isinstance(seed, (int, np.integer)) or seed < 0:
        raise ValueError(f"seed must be a non-negative integer, got {seed!r}")
    return np.random.SeedSequence(int(seed))


class HomogeneousDSMC:
    """A spatially homogeneous DSMC sample of a binary granular mixture.

    Parameters
    ----------
    params : validated :class:`MixtureParams`.
    particles : number of particles (bath particles in the tracer mode).
    seed : int or SeedSequence; initial velocities from a numpy Generator and the
        numba generator seeded (``np.random.seed`` inside jitted code) from it.
    tracer : if true, species 1 are test particles (x1 -> 0), ``tracers`` of them.
    track : integrate the positions of the species-1 particles (diffusion).
    """

    def __init__(self, params: MixtureParams, particles: int, seed=0, *, tracer=False,
                 tracers: int | None = None, track=False):
        self.p = params
        d = params.dimension
        particles = check_int("particles", particles, 4)
        ss = _as_seedseq(seed)
        rng = np.random.default_rng(ss)
        if tracer:
            n1 = particles if tracers is None else check_int("tracers", tracers, 1)
            n2 = particles
        else:
            n1 = int(round(params.x1 * particles))
            n2 = particles - n1
            if n1 < 2 or n2 < 2:
                raise ValueError(
                    f"particles must be large enough for at least 2 particles of each "
                    f"species at x1={params.x1} (got particles={particles})")
        self.n1, self.n2, self.n = n1, n2, n1 + n2
        self.tracer = bool(tracer)
        self.track = bool(track)
        self.m = np.array([params.m1, params.m2])
        v = np.empty((self.n, d))
        for sp, (lo, hi) in enumerate(((0, n1), (n1, self.n))):
            v[lo:hi] = rng.standard_normal((hi - lo, d)) * math.sqrt(1.0 / self.m[sp])
            v[lo:hi] -= v[lo:hi].mean(axis=0)
        self.v = np.ascontiguousarray(v)
        self.sigp = np.array([params.sigma11, params.sigma22, params.sigma12]) ** (d - 1)
        self.alpha = np.array([params.alpha11, params.alpha22, params.alpha12])
        self.beta = beta_d(d)
        # number density n = 1 (bath density in the tracer mode)
        self.volume = float(n2 if tracer else self.n)
        mi = np.array([params.m1, params.m2, params.m1])
        mj = np.array([params.m1, params.m2, params.m2])
        self.gmax = 3.0 * np.sqrt(2.0 * (1.0 / mi + 1.0 / mj))
        self.clock = np.zeros(K.NCLK)
        self.nu_pref = math.sqrt(math.pi) * params.sigma12 ** (d - 1)  # n = 1
        self.v0fac = math.sqrt(2.0 * (params.m1 + params.m2) / (params.m1 * params.m2))
        self.pos = np.zeros((n1 if track else 1, d))
        self.tlast = np.zeros(n1 if track else 1)
        self.numba_seed = int(rng.integers(0, 2**32 - 1))
        # np.random.seed(numba_seed) inside jitted code -> xoshiro256+ kernel state
        self.rs = K.make_rng_state(self.numba_seed)

    # ------------------------------------------------------------------ state
    @property
    def s(self) -> float:
        """Accumulated scaled time s = int nu0(t) dt."""
        return float(self.clock[K.CLK_S])

    @property
    def tau(self) -> float:
        return float(self.clock[K.CLK_TAU])

    @property
    def collisions(self) -> int:
        return int(self.clock[K.CLK_NCOLL])

    @property
    def candidates(self) -> int:
        return int(self.clock[K.CLK_NCAND])

    @property
    def max_drift(self) -> float:
        return float(self.clock[K.CLK_MAXDRIFT])

    def temperature(self) -> float:
        """System temperature T (mixture T = x1 T1 + x2 T2; bath T2 in tracer mode)."""
        d = self.p.dimension
        if self.tracer:
            return float(self.m[1] * np.sum(self.v[self.n1:] ** 2) / (self.n2 * d))
        w = np.sum(self.v ** 2, axis=1)
        return float((self.m[0] * w[:self.n1].sum() + self.m[1] * w[self.n1:].sum())
                     / (self.n * d))

    def species_temperatures(self) -> tuple[float, float]:
        d = self.p.dimension
        t1 = self.m[0] * np.sum(self.v[:self.n1] ** 2) / (self.n1 * d)
        t2 = self.m[1] * np.sum(self.v[self.n1:] ** 2) / (self.n2 * d)
        return float(t1), float(t2)

    def v0(self) -> float:
        return self.v0fac * math.sqrt(self.temperature())

    # -------------------------------------------------------------- dynamics
    def advance(self, nsteps: int, ds: float, fluxes: np.ndarray | None = None) -> np.ndarray:
        """Run ``nsteps`` steps of scaled length ``ds``; return the per-step series
        (columns :data:`kernel.SERIES_COLS`).  With ``fluxes`` (shape
        ``(nsteps, 2d + 5)``), the centre-of-mass fluxes of :func:`kernel.advance`
        are recorded every step (transport experiments).  Raises
        :class:`MomentumDriftError`."""
        series = np.empty((int(nsteps), K.NCOLS))
        if nsteps <= 0:
            return series
        if fluxes is None:
            fluxes = _NO_FLUXES
        elif self.tracer:
            raise ValueError("flux recording is not available in the tracer mode")
        nbad = K.advance(self.rs, self.v, self.n1, self.m, self.sigp, self.alpha, self.beta,
                         self.volume, self.gmax, self.clock, int(nsteps), float(ds),
                         self.nu_pref, self.v0fac, self.tracer, self.track, self.pos,
                         self.tlast, series, 0, DRIFT_TOL, fluxes)
        if nbad:
            raise MomentumDriftError(
                f"total momentum drift exceeded {DRIFT_TOL:g} (relative) in {nbad} "
                f"steps; max drift {self.max_drift:.3e}")
        return series

    def step_raw(self, dtau: float, nlog: int = 0):
        """One bare NTC step of internal length ``dtau`` (testing): returns
        (ncand, ncoll, dissipated_energy, log) with log rows (sigma.ghat, type, dE)."""
        log = np.zeros((max(nlog, 1), 3))
        nc, ncoll, de = K.ntc_step(self.rs, self.v, self.n1, self.m, self.sigp, self.alpha,
                                   self.beta, self.volume, self.gmax, self.clock,
                                   float(dtau), self.tracer, self.track, self.pos,
                                   self.tlast, log, int(nlog))
        return nc, ncoll, de, log[:min(ncoll, nlog)]

    def flush_positions(self):
        if self.track:
            K.flush_positions(self.v, self.n1, self.pos, self.tlast, self.tau)

    def deform(self, eps: float, a: int = 0, b: int = 1):
        """Apply v -> (I + eps E) v, E_ab = E_ba = 1/2 (symmetric traceless shear)."""
        va = self.v[:, a].copy()
        vb = self.v[:, b].copy()
        self.v[:, a] = va + 0.5 * eps * vb
        self.v[:, b] = vb + 0.5 * eps * va

    def momentum(self) -> np.ndarray:
        lo = self.n1 if self.tracer else 0
        mass = np.where(np.arange(self.n) < self.n1, self.m[0], self.m[1])[lo:, None]
        return (mass * self.v[lo:]).sum(axis=0)

    def kinetic_energy(self) -> float:
        lo = self.n1 if self.tracer else 0
        mass = np.where(np.arange(self.n) < self.n1, self.m[0], self.m[1])[lo:]
        return float(0.5 * np.sum(mass * np.sum(self.v[lo:] ** 2, axis=1)))

    def speed_histogram(self, species: int, edges: np.ndarray, counts: np.ndarray):
        """Accumulate the histogram of |v|/sqrt(2 T_i/m_i) for species 1 or 2."""
        lo, hi = (0, self.n1) if species == 1 else (self.n1, self.n)
        t = self.species_temperatures()[species - 1]
        scale = math.sqrt(2.0 * t / self.m[species - 1])
        K.speed_histogram(self.v, lo, hi, scale, edges, counts)
