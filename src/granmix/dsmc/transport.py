r"""All Navier–Stokes transport coefficients of the binary mixture from the DSMC
solution of the first-order Chapman–Enskog equations (homogeneous solver).

Method (derived in docs/dsmc.md, section "Transport coefficients: DSMC solution of the
Chapman–Enskog equations").  In scaled variables c = V/v0, s = int nu0 dt the
first-order Chapman–Enskog distribution is the time integral of the *homogeneous*
linearised Boltzmann propagator exp(-Lambda sigma) acting on the exact sources,

    f^(1) = n v0^-d l  sum_l [ int_0^inf d sigma  sum_k e^{-Lambda sigma} S_k  E_kl(sigma) ] g_l,

with the relative gradients g = (grad x1, grad p/p, grad T/T), l = 1/(sqrt(pi) n
sigma12^(d-1)), the sources S_k = -c_x d_{y_k} phi (+ the pressure force) and
E(sigma) = exp(-M sigma) the backward evolution of the gradients under the zeroth-order
hydrodynamics (d g/ds = M g).  exp(-Lambda sigma) S_k is produced by the nonlinear DSMC
itself: a relaxed HCS sample is perturbed at amplitude eps by velocity maps and
reweightings that realise the sources exactly, evolved homogeneously, and the
centre-of-mass fluxes j1, q (and P_xy for the shear source) per unit eps are recorded;
the fluxes are odd in eps and the O(eps^2) remainder is removed by Richardson
extrapolation.  Exact for the Boltzmann equation in the limits N -> inf, eps -> 0, with
no Sonine truncation anywhere except the composition derivative of the HCS *shape*,
represented by a moment-matched projection on ``shape_order`` bounded basis functions
(its part and the change with one function less are reported).

Units: m2 = sigma2 = n = T = 1 (the dimensional outputs of ``granmix.evaluate``).

References
----------
V. Garzó, J. M. Montanero and J. W. Dufty, Phys. Fluids 18, 083305 (2006) (GMD06):
Chapman–Enskog equations and definitions of the coefficients.
J. M. Montanero, A. Santos and V. Garzó, Physica A 376, 75 (2007): DSMC solution of the
first-order Chapman–Enskog equation of a one-component granular gas (heat flux).
"""

from __future__ import annotations

import math
import time
from concurrent.futures import Executor
from dataclasses import dataclass, field
from typing import Callable

import numpy as np
import xarray as xr

from . import kernel as K
from ._params import MixtureParams, check_int, check_positive, validate_mixture
from .engine import DRIFT_TOL, HomogeneousDSMC, _as_seedseq
from .experiments import NU0_DEFINITION, _nsteps, restitution, run_ensemble
from .sonine import maxwell_moment, shape_basis

__all__ = ["measure_transport", "SourceSpec", "source_specs", "gradient_propagator",
           "combine_channels", "coefficients_from_integrals", "TRANSPORT_NAMES",
           "simpson_uniform"]

#: output names, as in granmix.evaluate
TRANSPORT_NAMES = ("D", "Dp", "Dprime", "Dpp", "L", "lambda", "eta", "kappa", "kappa_T", "L_p")

_U_D = "sqrt(T/m2) / sigma2^(d-1)"
_U_DP = "sqrt(T/m2) / (n sigma2^(d-1))"
UNITS = {
    "D": _U_D, "Dp": _U_DP, "Dprime": _U_DP, "Dpp": "1 / (sqrt(m2 T) sigma2^(d-1))",
    "L": _U_DP, "lambda": _U_D, "eta": "sqrt(m2 T) / sigma2^(d-1)", "kappa": _U_D,
    "kappa_T": "1", "L_p": _U_DP,
}
LONG_NAMES = {
    "D": "mutual diffusion coefficient", "Dp": "pressure diffusion coefficient",
    "Dprime": "thermal diffusion coefficient",
    "Dpp": "heat-flux coefficient of grad x1 (q = -T^2 D'' grad x1 - ...)",
    "L": "heat-flux coefficient of grad p", "lambda": "heat-flux coefficient of grad T",
    "eta": "shear viscosity", "kappa": "thermal conductivity (GMD06 (2.18))",
    "kappa_T": "Dufour coefficient (GMD06 (2.19))",
    "L_p": "heat-flow coefficient of grad p (GMD06 (2.20))",
}
VECTOR_CHANNELS = ("x", "p", "T")    # grad x1, grad p / p, grad T / T


# ------------------------------------------------------------------------ sources
@dataclass(frozen=True)
class SourceSpec:
    """One perturbation of a relaxed HCS sample (scaled velocities c = (v - u)/v0).

    weight[i]: the sample of species i is reweighted by exp(eps h)/<exp(eps h)> with
        h = weight[i] c_a, a the direction; to first order in eps this adds
        eps h phi_i.
    shape = (i, k): the sample of species i is reweighted by 1 + eps c_a B_k(C_i^2)
        (:func:`granmix.dsmc.sonine.shape_basis`, C_i^2 = m_i V^2/(2 T_i)), with
        eps |c_a B_k| <= 0.9 on the sample.
    dilate[i]: species-i velocities are mapped c -> c (1 + eps dilate[i] c_a),
        i.e. adds -eps dilate[i] div(c_a c phi_i).
    shear: c_x -> c_x - eps c_y for all particles, i.e. adds eps c_y d phi/d c_x.
    """

    name: str
    weight: tuple[float, float] = (0.0, 0.0)
    dilate: tuple[float, float] = (0.0, 0.0)
    shape: tuple[int, int] | None = None
    shear: bool = False

    @property
    def vector(self) -> bool:
        return not self.shear


def source_specs(x1: float, shape_order: int | None = None) -> dict[str, SourceSpec]:
    r"""The perturbation types of the measurement.

    * ``X0``: the composition source without the HCS-shape derivative,
      -c_x phi_1/x1 + c_x phi_2/x2;
    * ``P``: the pressure source -c_x phi (its uniform force part is a Galilean
      boost, invisible in the centre-of-mass frame);
    * ``T``: the temperature source (1/2) c_x phi + (1/2) div(c_x c phi);
    * ``K1``, ``K2``: c_x phi_i - div(c_x c phi_i), the change of species-i velocity
      scale with composition (coefficient d ln kappa_i/dx1);
    * ``S<i><k>`` (k < shape_order): c_x B_k(C_i^2) phi_i, the change of the shape of
      species i (coefficients: L2 projection of d ln Phi_i/d x1 on the B_k, from the
      measured composition derivatives of <B_k>);
    * ``U``: the shear source c_y d phi/d c_x.
    """
    x2 = 1.0 - x1
    out = {
        "X0": SourceSpec("X0", weight=(-1.0 / x1, 1.0 / x2)),
        "P": SourceSpec("P", weight=(-1.0, -1.0)),
        "T": SourceSpec("T", weight=(0.5, 0.5), dilate=(-0.5, -0.5)),
        "U": SourceSpec("U", shear=True),
    }
    if shape_order is not None:
        out["K1"] = SourceSpec("K1", weight=(1.0, 0.0), dilate=(1.0, 0.0))
        out["K2"] = SourceSpec("K2", weight=(0.0, 1.0), dilate=(0.0, 1.0))
    for k in range(shape_order or 0):
        for i in (1, 2):
            out[f"S{i}{k}"] = SourceSpec(f"S{i}{k}", shape=(i, k))
    return out


def default_groups(d: int, inelastic: bool, shape_order: int, main_repeat: int = 3
                   ) -> list[list[str]]:
    """Experiment groups of one cycle: the vector sources of a group use different
    directions of the same system (no cross term at O(eps^2) by reflection
    symmetry; the O(eps^2) cross terms are removed with the self terms by the
    extrapolation); the shear source runs alone.  The main sources (X0, P, T) get
    ``main_repeat`` groups per cycle, the small HCS-derivative corrections (K, S) and
    the shear one each."""
    corr = []
    if inelastic:
        corr = ["K1", "K2"] + [f"S{i}{k}" for k in range(shape_order) for i in (1, 2)]
    main = [["X0", "P", "T"]] if d == 3 else [["X0", "T"], ["P", "X0"]]
    groups = [list(g) for g in main for _ in range(main_repeat)]
    while corr:
        g, corr = corr[:d], corr[d:]
        fill = ["T", "X0", "P"]
        while len(g) < d:
            g.append(fill.pop(0))
        groups.append(g)
    groups.append(["U"])
    return groups


def _strength(spec: SourceSpec, sig: np.ndarray, d: int) -> float:
    """Typical relative change of the distribution per unit eps (largest over the
    species): weights |w_i| sigma_i, dilations (d+1)|dil_i| sigma_i, shear 1
    (sigma_i = rms c_x of species i).  Shape sources are scaled on the sample in
    :func:`apply_perturbation`."""
    if spec.shear or spec.shape is not None:
        return 1.0
    s = 0.0
    for i in (0, 1):
        s = max(s, abs(spec.weight[i]) * sig[i], (d + 1) * abs(spec.dilate[i]) * sig[i])
    return s


# ---------------------------------------------------------------- perturbations
def _com_frame(sim):
    """Centre-of-mass velocity u, temperature T (relative to u, per particle) and
    v0 = v0fac sqrt(T) in internal units."""
    v = sim.v
    n1 = sim.n1
    m1, m2 = sim.m
    p = m1 * v[:n1].sum(axis=0) + m2 * v[n1:].sum(axis=0)
    mt = m1 * n1 + m2 * (sim.n - n1)
    u = p / mt
    w = v - u
    e = m1 * np.sum(w[:n1] ** 2) + m2 * np.sum(w[n1:] ** 2)
    T = e / (sim.n * v.shape[1])
    return u, T, sim.v0fac * math.sqrt(T)


def _set_particles(sim, v1: np.ndarray, v2: np.ndarray):
    if v1.shape[0] < 2 or v2.shape[0] < 2:
        raise RuntimeError("a species lost all but one particle in a reweighting; "
                           "use more particles or a smaller amplitude")
    sim.v = np.ascontiguousarray(np.concatenate([v1, v2]))
    sim.n1 = v1.shape[0]
    sim.n2 = v2.shape[0]
    sim.n = sim.v.shape[0]


def _species_temperatures(sim, u):
    d = sim.v.shape[1]
    n1 = sim.n1
    t1 = sim.m[0] * np.sum((sim.v[:n1] - u) ** 2) / (n1 * d)
    t2 = sim.m[1] * np.sum((sim.v[n1:] - u) ** 2) / (sim.n2 * d)
    return t1, t2


def apply_perturbation(sim, rng, spec: SourceSpec, a: int, eps: float, u, v0) -> float:
    """Apply one source in direction ``a`` with amplitude ``eps`` (in place) and
    return the amplitude used (for a shape source ``eps`` is the relative amplitude:
    the rms of eps c_a B_k over the species, capped so that |eps c_a B_k| <= 0.9).
    ``u``, ``v0``: centre-of-mass velocity and thermal speed of the unperturbed
    sample (internal units)."""
    d = sim.v.shape[1]
    n1 = sim.n1
    v = sim.v
    if spec.shear:
        v[:, 0] -= eps * (v[:, 1] - u[1])
        return eps
    blocks = [v[:n1].copy(), v[n1:].copy()]
    for i in (0, 1):
        blk = blocks[i]
        c = (blk - u) / v0
        ca = c[:, a].copy()
        if spec.dilate[i] != 0.0:
            blk[:] = u + (blk - u) * (1.0 + eps * spec.dilate[i] * ca)[:, None]
        if spec.weight[i] != 0.0:
            x = eps * spec.weight[i] * ca
            w = np.exp(x - x.max())
            w *= blk.shape[0] / w.sum()
            blk = _resample(blk, w, rng)
        if spec.shape is not None and spec.shape[0] == i + 1:
            k = spec.shape[1]
            w2 = np.sum((blk - u) ** 2, axis=1)
            C2 = w2 * (d / 2.0) / np.mean(w2)             # m_i V^2/(2 T_i)
            h = ca * shape_basis(k, d, C2)
            rms = float(np.sqrt(np.mean(h * h)))
            cap = 0.9 / float(np.max(np.abs(h)))
            e = math.copysign(min(abs(eps) / rms, cap), eps)
            blk = _resample(blk, 1.0 + e * h, rng)
            eps = e
        blocks[i] = blk
    _set_particles(sim, blocks[0], blocks[1])
    return eps


def _resample(blk, w, rng):
    """floor(w) copies of each particle plus one more with probability frac(w): the
    expected sample is the reweighted one."""
    base = np.floor(w)
    reps = (base + (rng.random(w.size) < (w - base))).astype(np.int64)
    return np.repeat(blk, reps, axis=0)


def _restore_counts(sim, rng, n1ref, n2ref):
    """Bring the species counts back to the reference numbers by deleting or
    duplicating uniformly chosen particles (leaves the distribution unchanged in
    expectation)."""
    def fix(b, nref):
        k = b.shape[0]
        if k > nref:
            return b[np.sort(rng.permutation(k)[:nref])]
        if k < nref:
            return np.concatenate([b, b[rng.integers(0, k, nref - k)]])
        return b

    n1 = sim.n1
    _set_particles(sim, fix(sim.v[:n1], n1ref), fix(sim.v[n1:], n2ref))


# ------------------------------------------------------------------ integration
def simpson_uniform(y, dx: float, axis: int = -1):
    """Composite Simpson rule on a uniform grid (odd number of intervals: the last
    three intervals by Simpson's 3/8 rule)."""
    y = np.moveaxis(np.asarray(y, dtype=float), axis, -1)
    n = y.shape[-1] - 1
    if n < 1:
        return np.zeros(y.shape[:-1])
    if n == 1:
        return 0.5 * dx * (y[..., 0] + y[..., 1])
    if n == 2:
        return dx / 3.0 * (y[..., 0] + 4 * y[..., 1] + y[..., 2])
    if n % 2 == 0:
        return dx / 3.0 * (y[..., 0] + y[..., -1] + 4 * y[..., 1:-1:2].sum(-1)
                           + 2 * y[..., 2:-1:2].sum(-1))
    m = n - 3
    head = simpson_uniform(y[..., :m + 1], dx) if m >= 2 else 0.0
    tail = 3 * dx / 8 * (y[..., m] + 3 * y[..., m + 1] + 3 * y[..., m + 2] + y[..., m + 3])
    return head + tail


# ----------------------------------------------------- gradients and combination
def gradient_propagator(sigma, zeta: float, dzeta: float) -> np.ndarray:
    r"""E(sigma) = exp(-M sigma), shape (..., 3, 3), rows k / columns l in the order
    (x1, p, T): the relative gradients g_k at scaled time s - sigma in terms of those
    at s, g(s - sigma) = E(sigma) g(s), for the zeroth-order hydrodynamics
    d g_x/ds = 0, d g_p/ds = d g_T/ds = -zeta_x g_x - zeta g_p + (zeta/2) g_T
    (g = (grad x1, grad p/p, grad T/T), zeta = zeta*, zeta_x = d zeta*/d x1)."""
    s = np.asarray(sigma, dtype=float)
    e = np.exp(0.5 * zeta * s)
    em1_over_z = np.where(zeta != 0.0, np.expm1(0.5 * zeta * s) / (zeta if zeta else 1.0),
                          0.5 * s)
    E = np.zeros(s.shape + (3, 3))
    E[..., 0, 0] = 1.0
    E[..., 1, 0] = 2.0 * dzeta * em1_over_z
    E[..., 2, 0] = 2.0 * dzeta * em1_over_z
    E[..., 1, 1] = 2.0 * e - 1.0
    E[..., 1, 2] = 1.0 - e
    E[..., 2, 1] = 2.0 * e - 2.0
    E[..., 2, 2] = 2.0 - e
    return E


@dataclass
class HCSInputs:
    """What the combination needs from the homogeneous cooling state."""

    zeta: float = 0.0                  # zeta*
    dzeta: float = 0.0                 # d zeta*/d x1 at constant p, T
    dlnkappa: tuple = (0.0, 0.0)       # d ln kappa_i/d x1 = -(1/2) d ln gamma_i/d x1
    beta: dict = field(default_factory=dict)   # {(i, k): coefficient of S^(k) in d ln Phi_i/dx1}


def combine_channels(curves: dict, hcs: HCSInputs) -> dict:
    """Channel responses R_l(sigma) (l = x, p, T; arrays (2, n): mass and heat flux)
    from the measured type responses ``curves[name]`` (arrays (2, n))."""
    X = curves["X0"].copy()
    for i in (1, 2):
        if f"K{i}" in curves and hcs.dlnkappa[i - 1] != 0.0:
            X = X + hcs.dlnkappa[i - 1] * curves[f"K{i}"]
    for (i, k), b in hcs.beta.items():
        name = f"S{i}{k}"
        if name in curves:
            X = X - b * curves[name]
    return {"x": X, "p": curves["P"], "T": curves["T"]}


def coefficients_from_integrals(Ij: np.ndarray, Iq: np.ndarray, Ieta: float,
                                p: MixtureParams) -> dict:
    """Dimensional coefficients (n = T = m2 = sigma2 = 1) from the integrals
    I_psi,l (l = x, p, T) of the mass (``Ij``) and heat (``Iq``) flux and the shear
    integral ``Ieta`` = int exp(-zeta* s/2) R_U ds (derivation in docs/dsmc.md)."""
    d = p.dimension
    m1, m2 = p.m1, p.m2
    v0 = p.v0(1.0)
    ell = 1.0 / (math.sqrt(math.pi) * p.sigma12 ** (d - 1))
    nu0 = v0 / ell
    rho = p.x1 * m1 + (1.0 - p.x1) * m2
    out = {
        "D": -(rho / (m1 * m2)) * v0 * ell * Ij[0],
        "Dp": -(v0 * ell / rho) * Ij[1],
        "Dprime": -(v0 * ell / rho) * Ij[2],
        "Dpp": -v0 ** 3 * ell * Iq[0],
        "L": -v0 ** 3 * ell * Iq[1],
        "lambda": -v0 ** 3 * ell * Iq[2],
        "eta": -(v0 ** 2 / nu0) * Ieta,
    }
    out.update(derived_coefficients(out, p))
    return out


def derived_coefficients(c: dict, p: MixtureParams) -> dict:
    """kappa, kappa_T, L_p of GMD06 (2.18)-(2.20) at n = T = p = 1 (with 5/2 ->
    (d+2)/2); the same formulas as granmix.transport.thermal_conductivity,
    dufour_coefficient and pressure_heat_coefficient."""
    d = p.dimension
    m1, m2 = p.m1, p.m2
    rho = p.x1 * m1 + (1.0 - p.x1) * m2
    D = c["D"]
    return {
        "kappa": c["lambda"] - rho * rho / (m1 * m2) * c["Dpp"] * c["Dprime"] / D,
        "kappa_T": c["Dpp"] / D - 0.5 * (d + 2.0) / rho * (m2 - m1),
        "L_p": c["L"] - rho * rho / (m1 * m2) * c["Dpp"] * c["Dp"] / D,
    }


def propagator_parts(zeta: float, dzeta: float):
    """E(sigma) = A + B exp(zeta* sigma/2) (zeta* > 0): the constant matrices A, B
    (rows k, columns l in the order x1, p, T; see :func:`gradient_propagator`)."""
    r = 2.0 * dzeta / zeta
    A = np.array([[1.0, 0.0, 0.0], [-r, -1.0, 1.0], [-r, -2.0, 2.0]])
    B = np.array([[0.0, 0.0, 0.0], [r, 2.0, -1.0], [r, 2.0, -1.0]])
    return A, B


@dataclass(frozen=True)
class Cutoff:
    """Where a response curve is cut and how its tail is extrapolated: the integral
    runs to index ``ncut``; beyond, the curve is ``a exp(-rate (s - s_cut))`` with
    ``a`` fitted on indices [lo, ncut] (``rate`` = 0: no tail)."""

    ncut: int
    lo: int
    rate: float


def plan_cutoff(curve, sigma, f_cut: float = 0.01, se=None, nsig: float = 5.0) -> Cutoff:
    """Cut a (mean) response curve where the envelope of its smoothed modulus (the
    largest value from there on) falls below ``f_cut`` of its maximum and below
    ``nsig`` times the smoothed standard error ``se`` (when given: the curve is no
    longer resolved); fit an exponential tail on the second half of [peak, cut] when
    the curve keeps one sign there."""
    y = np.asarray(curve, dtype=float)
    n = y.size
    ds = (sigma[-1] - sigma[0]) / (n - 1)
    k = max(1, int(round(0.3 / ds)))
    box = np.ones(k) / k
    sm = np.convolve(np.abs(y), box, mode="same")
    ipk = int(np.argmax(sm))
    top = sm[ipk]
    if not np.isfinite(top) or top == 0.0:
        return Cutoff(n - 1, n - 1, 0.0)
    thr = np.full(n, f_cut * top)
    if se is not None:
        thr = np.maximum(thr, nsig * np.convolve(np.asarray(se, dtype=float), box, mode="same")
                         / math.sqrt(k))
    # envelope: the largest smoothed modulus from s on (a zero crossing of a curve
    # that changes sign does not end it)
    env = np.maximum.accumulate(sm[::-1])[::-1]
    below = np.nonzero(env[ipk:] < thr[ipk:])[0]
    ncut = int(ipk + below[0]) if below.size else n - 1
    ncut = max(ncut, min(n - 1, 4))
    lo = (ipk + ncut) // 2
    seg = y[lo:ncut + 1]
    rate = 0.0
    if seg.size >= 4 and (np.all(seg > 0) or np.all(seg < 0)):
        slope = np.polyfit(sigma[lo:ncut + 1], np.log(np.abs(seg)), 1)[0]
        rate = float(max(-slope, 0.0))
    return Cutoff(ncut, lo, rate)


def laplace_integral(curve, sigma, w: float, cut: Cutoff) -> tuple[float, float]:
    """int_0^inf ds curve(s) exp(w s): Simpson up to the cutoff plus the exponential
    tail a exp(-rate (s - s_cut)) with the plan's rate and the amplitude a fitted on
    [lo, cut] (needs rate > w; NaN otherwise).  Returns (value, tail part)."""
    y = np.asarray(curve, dtype=float)[:cut.ncut + 1]
    s = sigma[:cut.ncut + 1]
    ds = (s[-1] - s[0]) / (s.size - 1)
    core = simpson_uniform(y * np.exp(w * s), ds)
    if cut.rate <= 0.0:
        return float(core), 0.0
    sl = sigma[cut.lo:cut.ncut + 1]
    seg = y[cut.lo:]
    rate = cut.rate          # fixed by the plan (from the mean curve): the estimator stays
    if rate <= w:            # a smooth (linear) function of the data for the jackknife
        return float("nan"), float("nan")
    basis = np.exp(-rate * (sl - s[-1]))
    a = float(np.dot(basis, seg) / np.dot(basis, basis))
    tail = a * math.exp(w * s[-1]) / (rate - w)
    return float(core + tail), float(tail)


def plan_all(curves: dict, sigma, shear_curve, sigma_shear, hcs: "HCSInputs",
             f_cut: float = 0.01, se: dict | None = None, nsig: float = 5.0) -> dict:
    """Cutoffs of the channel curves (k, flux) and of the shear curve; ``se``:
    standard errors of the same curves (keys (k, flux) and "U")."""
    ch = combine_channels(curves, hcs)
    se = se or {}
    plans = {(k, f): plan_cutoff(ch[k][f], sigma, f_cut, se.get((k, f)), nsig)
             for k in VECTOR_CHANNELS for f in (0, 1)}
    plans["U"] = plan_cutoff(shear_curve, sigma_shear, f_cut, se.get("U"), nsig)
    return plans


def integrate_channels(curves: dict, sigma: np.ndarray, shear_curve, sigma_shear,
                       hcs: "HCSInputs", plans: dict | None = None, f_cut: float = 0.01):
    r"""(Ij, Iq, Ieta, info): the Chapman–Enskog integrals from the response curves.

    I_psi,l = int_0^inf d sigma sum_k R_k,psi(sigma) E_kl(sigma) for the mass (psi = j)
    and heat (q) flux, l = x1, p, T, with E = A + B exp(zeta* sigma/2), i.e. from the
    two Laplace integrals int R_k and int R_k exp(zeta* sigma/2) of every channel
    curve; Ieta = int exp(-zeta* sigma/2) R_U.  Each curve is integrated to its own
    cutoff (:func:`plan_cutoff`, computed from these curves unless ``plans`` is given)
    plus a fitted exponential tail.  ``info``: the plans and the tail parts."""
    ch = combine_channels(curves, hcs)
    if plans is None:
        plans = plan_all(curves, sigma, shear_curve, sigma_shear, hcs, f_cut)
    z = hcs.zeta
    L0 = np.empty((3, 2))
    Lz = np.empty((3, 2))
    tails = {}
    for ik, k in enumerate(VECTOR_CHANNELS):
        for f in (0, 1):
            L0[ik, f], t0 = laplace_integral(ch[k][f], sigma, 0.0, plans[(k, f)])
            if z != 0.0:
                Lz[ik, f], tz = laplace_integral(ch[k][f], sigma, 0.5 * z, plans[(k, f)])
            else:
                Lz[ik, f], tz = L0[ik, f], t0
            tails[(k, f)] = (t0, tz)
    if z != 0.0:
        A, B = propagator_parts(z, hcs.dzeta)
        ints = np.einsum("kl,kf->fl", A, L0) + np.einsum("kl,kf->fl", B, Lz)
    else:
        if hcs.dzeta != 0.0:
            raise ValueError("d zeta*/d x1 must vanish with zeta* = 0")
        ints = L0.T.copy()
    Ieta, teta = laplace_integral(shear_curve, sigma_shear, -0.5 * z, plans["U"])
    tails["U"] = teta
    return ints[0], ints[1], float(Ieta), {"plans": plans, "tails": tails, "L0": L0, "Lz": Lz}


# --------------------------------------------------------------- auxiliary runs
def _hcs_aux_task(pd: dict, particles: int, ss, transient: float, duration: float,
                  ds: float, blocks: int, kmax: int, every: int, maxlag: int,
                  nshape: int = 0) -> dict:
    """Unperturbed HCS at one composition: per block gamma_i = T_i/T, zeta*, the
    moments <x^p> (p = 0..2 kmax, x = m_i |V|^2/(2 T_i)) of both species, and the
    autocorrelation functions of the scaled fluxes j1, q (all directions) and P_xy
    (for the measurement windows)."""
    t0 = time.perf_counter()
    p = MixtureParams(**pd)
    d = p.dimension
    sim = HomogeneousDSMC(p, particles, ss)
    sim.advance(_nsteps(transient, ds), ds)
    nmeas = _nsteps(duration, ds)
    per_block = max(every, nmeas // blocks)
    res = {k: np.empty(blocks) for k in ("gamma1", "gamma2", "zeta")}
    mom = np.zeros((blocks, 2, 2 * kmax + 1))
    bmean = np.zeros((blocks, 2, nshape))
    bgram = np.zeros((blocks, 2, nshape, nshape))
    series = []
    for b in range(blocks):
        frec = np.empty((per_block, 2 * d + 5))
        done = 0
        nsnap = 0
        rows = []
        while done < per_block:
            k = min(every, per_block - done)
            rows.append(sim.advance(k, ds, fluxes=frec[done:done + k]))
            done += k
            u, T, v0 = _com_frame(sim)
            n1 = sim.n1
            for i, (lo, hi) in enumerate(((0, n1), (n1, sim.n))):
                w2 = np.sum((sim.v[lo:hi] - u) ** 2, axis=1)
                x = w2 / np.mean(w2) * (d / 2.0)          # m_i w^2/(2 T_i)
                xp = np.ones_like(x)
                for q in range(2 * kmax + 1):
                    mom[b, i, q] += xp.mean()
                    xp = xp * x
                if nshape:
                    B = np.stack([shape_basis(k, d, x) for k in range(nshape)])
                    bmean[b, i] += B.mean(axis=1)
                    bgram[b, i] += B @ B.T / x.size
            nsnap += 1
        mom[b] /= nsnap
        bmean[b] /= nsnap
        bgram[b] /= nsnap
        ser = np.concatenate(rows)
        T1, T2 = ser[:, K.COL["T1"]], ser[:, K.COL["T2"]]
        x1 = sim.n1 / sim.n
        Tm = x1 * T1 + (1 - x1) * T2
        res["gamma1"][b] = np.mean(T1 / Tm)
        res["gamma2"][b] = np.mean(T2 / Tm)
        res["zeta"][b] = ser[:, K.COL["dlnT"]].sum() / ser[:, K.COL["ds"]].sum()
        # scaled fluxes for the correlation times
        e = frec[:, 2 + 2 * d + 1]
        v0 = sim.v0fac * np.sqrt(e / (frec[:, 2 + 2 * d + 2] * d))
        jj = frec[:, 2:2 + d] / (sim.n * v0[:, None])
        qq = frec[:, 2 + d:2 + 2 * d] / (sim.n * v0[:, None] ** 3)
        pp = frec[:, 2 + 2 * d] / (sim.n * v0 ** 2)
        series.append((jj, qq, pp))
    acf = {}
    for key, idx in (("j", 0), ("q", 1), ("pxy", 2)):
        x = np.concatenate([s[idx] for s in series])
        if x.ndim == 1:
            x = x[:, None]
        x = x - x.mean(axis=0)
        L = min(maxlag, x.shape[0] // 4)
        acf[key] = np.array([np.mean(np.sum(x[:x.shape[0] - k] * x[k:], axis=1))
                             for k in range(L + 1)])
    return dict(res, moments=mom, bmean=bmean, bgram=bgram, acf=acf, collisions=sim.collisions,
                candidates=sim.candidates, wall=time.perf_counter() - t0,
                max_drift=sim.max_drift, n1=sim.n1, n=sim.n)


def _integral_time(acf: np.ndarray, ds: float) -> float:
    """Integrated autocorrelation time int C/C(0) with Sokal's self-consistent window
    (sum up to the first lag M >= 5 tau)."""
    c = acf / acf[0]
    tau = 0.5 * ds
    for M in range(1, c.size):
        tau = ds * (0.5 + c[1:M + 1].sum())
        if M * ds >= 5.0 * tau:
            break
    return float(max(tau, ds))


# --------------------------------------------------------------- main experiments
def _main_task(pd: dict, particles: int, ss, transient: float, cycles: int, groups: list,
               specs: dict, eps_amp: float, amplitudes: tuple, amp_blocks: tuple,
               nst_vec: int, nst_U: int, ds: float, zeta_ref: float) -> dict:
    """One run: ``cycles`` passes over ``groups``; each group runs one block of 4
    experiments with signs (+, +, -, -) for every entry of ``amp_blocks`` (an index
    into ``amplitudes``).  Returns per cycle the mean response per unit eps of every
    type (mass and heat flux, or P_xy) and amplitude."""
    t0 = time.perf_counter()
    p = MixtureParams(**pd)
    d = p.dimension
    sim = HomogeneousDSMC(p, particles, ss)
    rng = np.random.default_rng(ss.spawn(1)[0])
    sim.advance(_nsteps(transient, ds), ds)
    n1ref, n2ref = sim.n1, sim.n2
    nref = float(n1ref + n2ref)
    names = sorted({t for g in groups for t in g})
    nmax = max(nst_vec, nst_U) + 1
    resp = np.zeros((cycles, len(names), len(amplitudes), 2, nmax))
    count = np.zeros((cycles, len(names), len(amplitudes)))
    sig_sum = np.zeros((len(names), nmax))
    sig_cnt = np.zeros(len(names))
    eps_used = {n: [] for n in names}
    diss_l = 0.0
    diss_s = 0.0
    signs = (1.0, 1.0, -1.0, -1.0)
    for cyc in range(cycles):
        for grp in groups:
            nst = nst_U if specs[grp[0]].shear else nst_vec
            for ia in amp_blocks:
                amp = amplitudes[ia]
                for sg in signs:
                    u, T_pre, v0 = _com_frame(sim)
                    logscale0 = float(sim.clock[K.CLK_LOGSCALE])
                    s_pre = sim.s
                    # amplitude per type from the thermal spread of both species
                    n1 = sim.n1
                    sig = np.array([np.sqrt(np.mean((sim.v[:n1] - u) ** 2)),
                                    np.sqrt(np.mean((sim.v[n1:] - u) ** 2))]) / v0
                    epss = []
                    for a, name in enumerate(grp):
                        spec = specs[name]
                        eps = sg * amp * eps_amp / _strength(spec, sig, d)
                        # each source acts about the current centre of mass (a previous
                        # source of the group may have moved it); v0 stays unperturbed
                        ua = u if a == 0 else _com_frame(sim)[0]
                        epss.append(apply_perturbation(sim, rng, spec, a, eps, ua, v0))
                    # the perturbations may carry momentum (a Galilean boost, irrelevant
                    # for the centre-of-mass fluxes): put the centre of mass at rest
                    sim.v -= _com_frame(sim)[0]
                    # initial fluxes (sigma = 0), normalised by the unperturbed v0
                    f0 = _flux_now(sim)
                    frec = np.empty((nst, 2 * d + 5))
                    ser = sim.advance(nst, ds, fluxes=frec)
                    diss_l += ser[:, K.COL["dlnT"]].sum()
                    diss_s += ser[:, K.COL["ds"]].sum()
                    sig_grid = np.concatenate([[0.0], frec[:, 0] - s_pre])
                    # thermal speed of the unperturbed HCS, T_pre exp(-zeta* sigma), in the
                    # internal units of each step (velocity rescalings: log scale)
                    dlog = np.concatenate([[0.0], frec[:, 1] - logscale0])
                    v0ref = v0 * np.exp(dlog - 0.5 * zeta_ref * sig_grid)
                    fl = np.vstack([f0[None, :], frec[:, 2:]])
                    for a, name in enumerate(grp):
                        it = names.index(name)
                        if specs[name].shear:
                            y = fl[:, 2 * d] / (nref * v0ref ** 2)
                            y = np.stack([y, y])
                        else:
                            y = np.stack([fl[:, a] / (nref * v0ref),
                                          fl[:, d + a] / (nref * v0ref ** 3)])
                        resp[cyc, it, ia, :, :nst + 1] += y / epss[a]
                        count[cyc, it, ia] += 1
                        sig_sum[it, :nst + 1] += sig_grid
                        sig_cnt[it] += 1
                        eps_used[name].append(abs(epss[a]))
                    _restore_counts(sim, rng, n1ref, n2ref)
    resp /= np.maximum(count, 1)[..., None, None]
    return dict(names=names, resp=resp, count=count, sig_sum=sig_sum, sig_cnt=sig_cnt,
                eps=eps_used, zeta_main=diss_l / diss_s if diss_s > 0 else 0.0,
                collisions=sim.collisions, candidates=sim.candidates,
                max_drift=sim.max_drift, wall=time.perf_counter() - t0)


def _flux_now(sim) -> np.ndarray:
    """Centre-of-mass flux sums of the current sample (kernel layout, internal
    units): [j1_a, q_a, P_xy, sum m w^2, n]."""
    d = sim.v.shape[1]
    mom = np.empty(d + 9)
    fs = np.empty(2 * d + 3)
    K.moments_fluxes(sim.v, sim.n1, sim.m, mom, fs)
    return fs


# -------------------------------------------------------------------- front end
def measure_transport(mass_ratio: float, size_ratio: float, x1: float,
                      alpha: float | None = None, alpha11: float | None = None,
                      alpha22: float | None = None, alpha12: float | None = None,
                      dimension: int = 3, particles: int = 20000, runs: int = 4,
                      seed: int = 0, cycles: int = 8, amplitude: float = 0.4,
                      extrapolate: bool = True, window: float | None = None,
                      window_shear: float | None = None, window_factor: float = 10.0,
                      transient: float = 20.0, ds: float = 0.1, shape_order: int = 3,
                      composition_step: float | None = None, aux_particles: int | None = None,
                      aux_runs: int | None = None, aux_duration: float = 400.0,
                      groups: list | None = None, main_repeat: int = 2, cutoff: float = 0.01,
                      executor: Executor | None = None, max_workers: int | None = None,
                      progress: Callable[[int, int], None] | None = None) -> xr.Dataset:
    r"""All Navier–Stokes transport coefficients of the binary mixture by DSMC.

    Solves the first-order Chapman–Enskog equations of the inelastic Boltzmann
    equation exactly (N -> inf, eps -> 0) with the homogeneous DSMC: relaxed HCS
    samples are perturbed by the exact Chapman–Enskog sources (velocity maps and
    reweightings), the homogeneous relaxation of the centre-of-mass mass and heat
    fluxes is recorded, and the time integrals are combined with the zeroth-order
    evolution of the gradients (derivation in docs/dsmc.md).

    Parameters
    ----------
    mass_ratio, size_ratio, x1, alpha, alpha11, alpha22, alpha12, dimension
        The mixture, required as in :func:`granmix.evaluate`: the common ``alpha`` or
        all three of ``alpha11``, ``alpha22``, ``alpha12`` (not both).
    particles : int
        Particles per run.
    runs : int
        Independent runs (executed through ``executor``).
    cycles : int
        Passes over the experiment groups per run; each group is 4 experiments
        (signs +, +, -, -) per amplitude.
    amplitude : float
        Relative perturbation strength (rms relative change of the distribution).
    extrapolate : bool
        Run three quarters of the experiments at ``amplitude/2`` and combine
        (4 R(a/2) - R(a))/3 (Richardson; removes the O(eps^2) nonlinearity of every
        source, cross terms between the sources of a group included).  The values at
        the two amplitudes are reported (``<name>_amp``, ``<name>_amp_half``).
    window, window_shear : float, optional
        Response windows (scaled time); default ``window_factor`` times the
        effective correlation time measured in the auxiliary HCS run.
    cutoff : float
        Every response curve is integrated up to where it falls below ``cutoff``
        times its maximum or below 5 standard errors, plus an exponential tail fitted
        on the resolved second half of that range (the long-time relaxation of a
        homogeneous perturbation is governed by the slowest kinetic eigenvalue);
        ``<name>_cutoff_check``: the same with half the levels; half the change is
        included in ``<name>_err`` (``<name>_err_tail``).
    groups, main_repeat
        Experiment groups of a cycle (default :func:`default_groups` with the main
        vector group repeated ``main_repeat`` times per cycle).
    shape_order : int
        Number of basis functions B_0..B_{K-1} per species used for the composition
        derivative of the HCS shape (inelastic mixtures; 0 drops that part;
        ``<name>_shape_check`` is the value with one function less).
    composition_step : float, optional
        delta of the centred differences x1 +- delta of the auxiliary HCS runs
        (default min(0.1, x1/2, x2/2)).

    Returns
    -------
    xarray.Dataset
        ``D, Dp, Dprime, Dpp, L, lambda, eta, kappa, kappa_T, L_p`` and ``<name>_err``
        (units m2 = sigma2 = n = T = 1, as ``granmix.evaluate``), the HCS inputs
        (``zeta_star``, ``dzeta_dx1``, ``gamma``, ``dgamma_dx1``, ``a2``, ``a3``) with
        errors, the response curves, and attrs with the parameters, windows, costs
        and the convergence and nonlinearity checks.
    """
    a11, a22, a12 = restitution(alpha, alpha11, alpha22, alpha12)
    p = validate_mixture(mass_ratio, size_ratio, x1, a11, a22, a12, dimension)
    particles = check_int("particles", particles, 4)
    runs = check_int("runs", runs, 1)
    cycles = check_int("cycles", cycles, 1)
    if runs * cycles < 2:
        raise ValueError(f"runs * cycles must be >= 2 for the error estimate (got runs={runs}, "
                         f"cycles={cycles})")
    ss = _as_seedseq(seed)
    amplitude = check_positive("amplitude", amplitude)
    if amplitude > 1.0:
        raise ValueError(f"amplitude must be in (0, 1], got {amplitude!r}")
    check_positive("ds", ds)
    check_positive("window_factor", window_factor)
    check_positive("aux_duration", aux_duration)
    shape_order = check_int("shape_order", shape_order, 0, 6)
    if transient:
        check_positive("transient", transient)
    n1 = int(round(p.x1 * particles))
    if n1 < 10 or particles - n1 < 10:
        raise ValueError(f"particles must give at least 10 particles of each species at "
                         f"x1={p.x1} (got particles={particles})")
    elastic = (p.alpha11 == 1.0 and p.alpha22 == 1.0 and p.alpha12 == 1.0)
    d = p.dimension
    x2 = 1.0 - p.x1
    delta = min(0.1, 0.5 * p.x1, 0.5 * x2) if composition_step is None else \
        check_positive("composition_step", composition_step)
    if not elastic and (p.x1 - delta <= 0 or p.x1 + delta >= 1):
        raise ValueError(f"composition_step must be in (0, min(x1, 1-x1)), got {delta!r}")
    aux_particles = particles if aux_particles is None else check_int("aux_particles",
                                                                       aux_particles, 4)
    aux_runs = (runs if aux_runs is None else check_int("aux_runs", aux_runs, 2))
    kmax = 3          # power moments up to x^6 (a2, a3)
    t_start = time.perf_counter()
    children = ss.spawn(3 * aux_runs + runs)

    # ---- 1. auxiliary HCS runs (x1 - delta, x1, x1 + delta; only x1 if elastic)
    comps = [p.x1] if elastic else [p.x1 - delta, p.x1, p.x1 + delta]
    aux_dur = aux_duration if not elastic else min(aux_duration, 60.0)
    maxlag = int(round(40.0 / ds))
    aux_args = []
    for ic, xc in enumerate(comps):
        pc = MixtureParams(p.mass_ratio, p.size_ratio, xc, p.alpha11, p.alpha22, p.alpha12, d)
        for r in range(aux_runs):
            aux_args.append((pc.as_attrs(), aux_particles, children[ic * aux_runs + r],
                             float(transient or 0.0), float(aux_dur), float(ds), 8, kmax, 5,
                             maxlag, 0 if elastic else shape_order))
    ntasks = len(aux_args) + runs
    done = [0]

    def prog(k, tot):
        done[0] += 1
        if progress is not None:
            progress(done[0], ntasks)

    aux = run_ensemble(_hcs_aux_task, aux_args, executor, max_workers, prog)
    aux_by = [aux[i * aux_runs:(i + 1) * aux_runs] for i in range(len(comps))]
    hcs, hcs_blocks, hcs_info, hcs_lower = _hcs_inputs(aux_by, comps, delta, d, kmax,
                                                       shape_order, elastic)
    # correlation times -> windows
    mid = aux_by[0] if elastic else aux_by[1]
    tau = {k: _integral_time(np.mean([r["acf"][k] for r in mid], axis=0), ds)
           for k in ("j", "q", "pxy")}
    z = hcs.zeta
    # the slowest measured relaxation sets both windows: the fluctuations of the total
    # stress are dominated by the more numerous species and miss the slow relaxation of
    # the other one, which the species-1 momentum j1 sees
    tau_vec = max(tau["j"], tau["q"], tau["pxy"])
    rate_vec = 1.0 / tau_vec - 0.5 * z
    if window is None:
        if rate_vec <= 0.1 / tau_vec:
            raise ValueError(
                f"the response does not decay fast enough for a normal solution: measured "
                f"relaxation rate 1/tau = {1 / tau_vec:.3g} against zeta*/2 = {0.5 * z:.3g} "
                f"(give window= to force a measurement)")
        window = window_factor / rate_vec
    else:
        window = check_positive("window", window)
    if window_shear is None:
        window_shear = window_factor / (1.0 / tau_vec + 0.5 * z)
    else:
        window_shear = check_positive("window_shear", window_shear)
    nst_vec = _nsteps(window, ds)
    nst_U = _nsteps(window_shear, ds)

    # ---- 2. main experiments
    specs = source_specs(p.x1, None if elastic else shape_order)
    main_repeat = check_int("main_repeat", main_repeat, 1)
    if groups is None:
        groups = default_groups(d, not elastic, shape_order, main_repeat)
    else:
        groups = [list(g) for g in groups]
        for g in groups:
            if len(g) > d or any(t not in specs for t in g) or ("U" in g and len(g) > 1):
                raise ValueError(f"groups: each group is at most {d} vector sources of "
                                 f"{sorted(set(specs) - {'U'})} or ['U'] alone, got {g!r}")
        needed = {"X0", "P", "T", "U"} | ({"K1", "K2"} if not elastic else set())
        if not needed <= {t for g in groups for t in g}:
            raise ValueError(f"groups must contain every source of {sorted(needed)}")
    # amplitude schedule per group and cycle: blocks of 4 experiments at the full
    # amplitude and (with extrapolation) three blocks at half amplitude (the split
    # that nearly minimises the variance of (4 R(a/2) - R(a))/3)
    amps = (1.0, 0.5)
    amp_blocks = (0, 1, 1, 1) if extrapolate else (0,)
    main_args = [(p.as_attrs(), particles, children[3 * aux_runs + r], float(transient or 0.0),
                  cycles, groups, specs, float(amplitude), amps, amp_blocks, nst_vec, nst_U,
                  float(ds), z)
                 for r in range(runs)]
    main = run_ensemble(_main_task, main_args, executor, max_workers, prog)
    wall = time.perf_counter() - t_start

    # ---- 3. estimates, errors, checks
    names = main[0]["names"]
    resp = np.concatenate([r["resp"] for r in main])       # (cycles_tot, types, amps, 2, n)
    sig = np.sum([r["sig_sum"] for r in main], axis=0) / np.sum([r["sig_cnt"] for r in main],
                                                                 axis=0)[:, None]
    iU = names.index("U")
    ivec = [i for i, nm in enumerate(names) if nm != "U"]
    sig_vec = sig[ivec[0], :nst_vec + 1]
    sig_U = sig[iU, :nst_U + 1]

    def curves_of(mean_resp, amp_mode="final"):
        # mean_resp: (types, amps, 2, n)
        if amp_mode == "final" and extrapolate:
            r = (4.0 * mean_resp[:, 1] - mean_resp[:, 0]) / 3.0
        elif amp_mode == "half":
            r = mean_resp[:, 1]
        else:
            r = mean_resp[:, 0]
        cv = {nm: r[i, :, :nst_vec + 1] for i, nm in enumerate(names) if nm != "U"}
        return cv, r[iU, 0, :nst_U + 1]

    def estimate(mean_resp, hin=hcs, plans=None, amp_mode="final", f_cut=0.01):
        cv, cu = curves_of(mean_resp, amp_mode)
        Ij, Iq, Ie, info = integrate_channels(cv, sig_vec, cu, sig_U, hin, plans, f_cut)
        out = coefficients_from_integrals(Ij, Iq, Ie, p)
        out["_info"] = info
        return out

    mean = resp.mean(axis=0)
    G = resp.shape[0]
    # standard errors of the channel curves (for the statistical cutoffs)
    blk = []
    for g in range(G):
        cvg, cug = curves_of(resp[g])
        chg = combine_channels(cvg, hcs)
        blk.append((chg, cug))
    se_curves = {(k, f): np.std([b[0][k][f] for b in blk], axis=0, ddof=1) / math.sqrt(G)
                 for k in VECTOR_CHANNELS for f in (0, 1)}
    se_curves["U"] = np.std([b[1] for b in blk], axis=0, ddof=1) / math.sqrt(G)
    cv_m, cu_m = curves_of(mean)
    plans = plan_all(cv_m, sig_vec, cu_m, sig_U, hcs, cutoff, se_curves)

    def _label(key):
        return f"{key[0]}{'j' if key[1] == 0 else 'q'}" if isinstance(key, tuple) else key

    # tails that decay slower than 1.25 x the growth e^(zeta* s/2) of the propagator are
    # flagged (tail_unstable); a fitted tail rate that does not exceed zeta*/2 at all (no
    # finite tail integral; in practice a noisy fit on a curve already cut at the 1 % /
    # 5-sigma level) is dropped: that curve is integrated to its cut-off without a tail
    # (tail_dropped), the cut-off check and its share of the error stay
    tail_unstable = [_label(k) for k, c in plans.items()
                     if 0.0 < c.rate < 1.25 * 0.5 * abs(hcs.zeta)]
    tail_dropped = []
    for key, c in plans.items():
        if isinstance(key, tuple) and 0.0 < c.rate <= 0.5 * abs(hcs.zeta):
            plans[key] = Cutoff(c.ncut, c.lo, 0.0)
            tail_dropped.append(_label(key))
    # the same with the curves followed further (half the levels): the change measures
    # the dependence on the cut-off and on the exponential tail model
    plans2 = plan_all(cv_m, sig_vec, cu_m, sig_U, hcs, 0.5 * cutoff, se_curves, 2.5)
    # followed further, a noisy tail can come out slower than the growth e^(zeta* s/2) of
    # the propagator (no finite tail integral): the check then integrates that curve to
    # its halved cut-off without a tail model (a change of the cut-off all the same)
    check_no_tail = []
    for key, c in plans2.items():
        if isinstance(key, tuple) and 0.0 < c.rate <= 0.5 * abs(hcs.zeta):
            plans2[key] = Cutoff(c.ncut, c.lo, 0.0)
            check_no_tail.append(_label(key))
    est = estimate(mean, plans=plans)
    tot = resp.sum(axis=0)
    loo = [estimate((tot - resp[k]) / (G - 1), plans=plans) for k in range(G)]
    err_main = {k: math.sqrt((G - 1) / G * np.sum((np.array([e[k] for e in loo])
                                                   - np.mean([e[k] for e in loo])) ** 2))
                for k in TRANSPORT_NAMES}
    # HCS-input errors (jackknife over the auxiliary blocks, main responses fixed)
    var_aux = {k: 0.0 for k in TRANSPORT_NAMES}
    if hcs_blocks:
        vals = {k: [] for k in TRANSPORT_NAMES}
        for hb in hcs_blocks:
            e = estimate(mean, hb, plans=plans)
            for k in TRANSPORT_NAMES:
                vals[k].append(e[k])
        nb = len(hcs_blocks)
        for k in TRANSPORT_NAMES:
            arr = np.array(vals[k])
            var_aux[k] = (nb - 1) / nb * np.sum((arr - arr.mean()) ** 2)
    conv = estimate(mean, plans=plans2)
    # total error: statistical (main, HCS inputs) and half the cut-off/tail-model change
    err_tail = {k: 0.5 * abs(est[k] - conv[k]) for k in TRANSPORT_NAMES}
    err = {k: math.sqrt(err_main[k] ** 2 + var_aux[k] + err_tail[k] ** 2)
           for k in TRANSPORT_NAMES}
    shape_chk = estimate(mean, hcs_lower, plans=plans) if hcs_lower is not None else None
    nonlin = estimate(mean, amp_mode="full", plans=plans) if extrapolate else None
    half = estimate(mean, amp_mode="half", plans=plans) if extrapolate else None

    # contributions of the HCS-derivative corrections (K: velocity scale, S: shape)
    corr_types = [nm for nm in names if nm[0] in "KS"]
    contrib = np.zeros((len(TRANSPORT_NAMES), len(corr_types)))
    contrib_err = np.zeros_like(contrib)
    for it, nm in enumerate(corr_types):
        h0 = _without(hcs, nm)
        e0 = estimate(mean, h0, plans=plans)
        loo0 = [estimate((tot - resp[k]) / (G - 1), h0, plans=plans) for k in range(G)]
        for ik, k in enumerate(TRANSPORT_NAMES):
            contrib[ik, it] = est[k] - e0[k]
            dl = np.array([loo[j][k] - loo0[j][k] for j in range(G)])
            contrib_err[ik, it] = math.sqrt((G - 1) / G * np.sum((dl - dl.mean()) ** 2))
    data = {}
    if corr_types:
        data["correction"] = (("coefficient", "correction_type"), contrib,
                              {"long_name": "part of each coefficient from the composition "
                                            "derivative of the HCS velocity scale (K) and "
                                            "shape (S) of each species"})
        data["correction_err"] = (("coefficient", "correction_type"), contrib_err)
    for k in TRANSPORT_NAMES:
        data[k] = ((), est[k], {"units": UNITS[k], "long_name": LONG_NAMES[k]})
        data[k + "_err"] = ((), err[k], {"units": UNITS[k],
                                          "long_name": "standard error of " + k})
        data[k + "_err_hcs"] = ((), math.sqrt(var_aux[k]),
                                {"units": UNITS[k], "long_name": f"part of {k}_err from the "
                                 "statistical errors of the HCS inputs (auxiliary runs)"})
        data[k + "_cutoff_check"] = ((), conv[k], {"long_name": f"{k} with every response "
                                                    "followed to half the cut-off levels"})
        data[k + "_err_tail"] = ((), err_tail[k], {"units": UNITS[k], "long_name": "half the "
                                                  "change of " + k + " with the cut-off "
                                                  "levels halved (part of the error)"})
        if shape_chk is not None:
            data[k + "_shape_check"] = ((), shape_chk[k], {"long_name": f"{k} with one HCS-"
                                                           "shape basis function less"})
        if extrapolate:
            data[k + "_amp"] = ((), nonlin[k], {"long_name": f"{k} at the full amplitude"})
            data[k + "_amp_half"] = ((), half[k], {"long_name": f"{k} at half amplitude"})
    for k, v in hcs_info.items():
        data[k] = ((), v)
    # response curves (per unit eps; final amplitude combination)
    cv, cu = curves_of(mean)
    types = [nm for nm in names if nm != "U"]
    data["response_j"] = (("type", "s"), np.array([cv[t][0] for t in types]))
    data["response_q"] = (("type", "s"), np.array([cv[t][1] for t in types]))
    data["response_pxy"] = (("s_shear",), cu)
    ch = combine_channels(cv, hcs)
    data["channel_j"] = (("channel", "s"), np.array([ch[c][0] for c in VECTOR_CHANNELS]))
    data["channel_q"] = (("channel", "s"), np.array([ch[c][1] for c in VECTOR_CHANNELS]))
    coll = sum(r["collisions"] for r in main) + sum(r["collisions"] for r in aux)
    cand = sum(r["candidates"] for r in main) + sum(r["candidates"] for r in aux)
    cpu_main = sum(r["wall"] for r in main)
    cpu_aux = sum(r["wall"] for r in aux)
    attrs = {k: v for k, v in p.as_attrs().items()}
    attrs.update(
        experiment="transport", method="DSMC solution of the first-order Chapman-Enskog "
        "equations (perturbed homogeneous relaxations, docs/dsmc.md)",
        nu0_definition=NU0_DEFINITION,
        units="m2 = sigma2 = n = T = 1 (the dimensional outputs of granmix.evaluate)",
        particles=int(particles), runs=int(runs), cycles=int(cycles),
        seed=int(seed) if not isinstance(seed, np.random.SeedSequence) else -1,
        amplitude=float(amplitude), extrapolate=int(bool(extrapolate)),
        window=float(sig_vec[-1]), window_shear=float(sig_U[-1]), cutoff=float(cutoff),
        tail_unstable=",".join(tail_unstable),
        tail_dropped=",".join(tail_dropped),
        window_short=",".join(
            (f"{k[0]}{'j' if k[1] == 0 else 'q'}" if isinstance(k, tuple) else k)
            for k, c in plans.items()
            if c.ncut >= (sig_vec if isinstance(k, tuple) else sig_U).size - 1),
        cutoffs=";".join(f"{k[0] if isinstance(k, tuple) else k}"
                         f"{'' if not isinstance(k, tuple) else ('j' if k[1] == 0 else 'q')}:"
                         f"{(sig_vec if isinstance(k, tuple) else sig_U)[c.ncut]:.3g}"
                         for k, c in plans.items()),
        tail_fractions=";".join(
            f"{nm}:{_tail_fraction(est['_info'], nm):.3g}" for nm in ("xj", "xq", "pj", "pq",
                                                                     "Tj", "Tq", "U")),
        cutoff_check_no_tail=",".join(check_no_tail),
        window_factor=float(window_factor),
        tau_j=tau["j"], tau_q=tau["q"], tau_pxy=tau["pxy"], ds=float(ds),
        transient=float(transient or 0.0), shape_order=int(0 if elastic else shape_order),
        composition_step=float(0.0 if elastic else delta), elastic=int(elastic),
        groups=";".join(",".join(g) for g in groups),
        experiments_per_type=int(resp.shape[0] * 4 * len(amps)),
        aux_particles=int(aux_particles), aux_runs=int(aux_runs),
        aux_duration=float(aux_dur), aux_compositions=",".join(f"{c:.6g}" for c in comps),
        zeta_star_main_run=float(np.mean([r["zeta_main"] for r in main])),
        max_momentum_drift=float(max(r["max_drift"] for r in main + aux)),
        momentum_drift_tolerance=DRIFT_TOL,
        collisions=int(coll), candidates=int(cand),
        wall_time_s=float(wall), cpu_time_s=float(cpu_main + cpu_aux),
        cpu_time_aux_s=float(cpu_aux),
        eps_mean=";".join(f"{nm}:{np.mean(np.concatenate([r['eps'][nm] for r in main])):.4g}"
                          for nm in names),
    )
    coords = {"type": types, "s": sig_vec, "s_shear": sig_U, "channel": list(VECTOR_CHANNELS)}
    if corr_types:
        coords.update(coefficient=list(TRANSPORT_NAMES), correction_type=corr_types)
    return xr.Dataset(data, coords=coords, attrs=attrs)


def _without(h: HCSInputs, name: str) -> HCSInputs:
    """The HCS inputs with the coefficient of correction type ``name`` set to 0."""
    if name[0] == "K":
        i = int(name[1]) - 1
        dk = list(h.dlnkappa)
        dk[i] = 0.0
        return HCSInputs(h.zeta, h.dzeta, tuple(dk), dict(h.beta))
    i, k = int(name[1]), int(name[2:])
    beta = {key: v for key, v in h.beta.items() if key != (i, k)}
    return HCSInputs(h.zeta, h.dzeta, h.dlnkappa, beta)


def _tail_fraction(info, name) -> float:
    """Tail part / total of the Laplace integral int R exp(w s) of one channel curve
    (``xj`` = channel x1, mass flux, ...; ``U`` = shear)."""
    if name == "U":
        return float("nan")
    k, f = name[0], (0 if name[1] == "j" else 1)
    ik = VECTOR_CHANNELS.index(k)
    t0, tz = info["tails"][(k, f)]
    tot = info["Lz"][ik, f]
    return float(tz / tot) if tot else float("nan")


def _hcs_inputs(aux_by, comps, delta, d, kmax, shape_order, elastic):
    """HCS inputs of the combination from the auxiliary runs: the estimate, one
    HCSInputs per delete-one-block jackknife sample, and the reported values.

    d ln kappa_i/d x1 = -(1/2) d ln gamma_i/d x1 and d zeta*/d x1 by centred
    differences; the shape coefficients beta_i = G_i^-1 d<B>_i/d x1 (the L2(Phi_i)
    projection of d ln Phi_i/d x1 at fixed C on the basis B_k, G_i = <B_j B_k> at x1).
    """
    def pool(runs, key):
        return np.concatenate([r[key] for r in runs])

    def derive(g1, g2, zt, bm, bg, nsh=shape_order):
        if elastic:
            return HCSInputs(), {}
        zeta = zt[1]
        dzeta = (zt[2] - zt[0]) / (2 * delta)
        dlg = [(math.log(g[2]) - math.log(g[0])) / (2 * delta) for g in (g1, g2)]
        dlk = (-0.5 * dlg[0], -0.5 * dlg[1])
        beta = {}
        if nsh:
            for i in (1, 2):
                dm = (bm[2][i - 1, :nsh] - bm[0][i - 1, :nsh]) / (2 * delta)
                Gm = bg[1][i - 1, :nsh, :nsh]
                b = np.linalg.solve(Gm, dm)
                for k in range(nsh):
                    beta[(i, k)] = float(b[k])
        return HCSInputs(zeta=float(zeta), dzeta=float(dzeta), dlnkappa=dlk, beta=beta), \
            dict(dlng1=dlg[0], dlng2=dlg[1])

    g1 = [pool(r, "gamma1") for r in aux_by]
    g2 = [pool(r, "gamma2") for r in aux_by]
    zt = [pool(r, "zeta") for r in aux_by]
    mm = [pool(r, "moments") for r in aux_by]
    bm = [pool(r, "bmean") for r in aux_by]
    bg = [pool(r, "bgram") for r in aux_by]

    def means(skip_ic=None, skip_b=None):
        out = []
        for lst in (g1, g2, zt, bm, bg):
            vals = []
            for j, x in enumerate(lst):
                if j == skip_ic:
                    keep = np.arange(x.shape[0]) != skip_b
                    vals.append(x[keep].mean(axis=0))
                else:
                    vals.append(x.mean(axis=0))
            out.append(vals)
        return out

    est, extra = derive(*means())
    blocks = []
    lower = None
    if not elastic:
        for ic in range(len(comps)):
            for b in range(g1[ic].size):
                blocks.append(derive(*means(ic, b))[0])
        if shape_order > 1:
            lower = derive(*means(), nsh=shape_order - 1)[0]
    ic = 0 if elastic else 1
    info = {}

    def se(x):
        return float(x.std(ddof=1) / math.sqrt(x.size)) if x.size > 1 else float("nan")

    gam = g1[ic] / g2[ic]
    info["gamma"] = float(gam.mean())
    info["gamma_err"] = se(gam)
    info["zeta_star"] = float(zt[ic].mean())
    info["zeta_star_err"] = se(zt[ic])
    for i in (1, 2):
        a2 = mm[ic][:, i - 1, 2] / maxwell_moment(2, d) - 1.0
        a3 = 1.0 + 3.0 * a2 - mm[ic][:, i - 1, 3] / maxwell_moment(3, d)
        info[f"a2_{i}"] = float(a2.mean())
        info[f"a2_{i}_err"] = se(a2)
        info[f"a3_{i}"] = float(a3.mean())
        info[f"a3_{i}_err"] = se(a3)
    if not elastic:
        def jk(f):
            vals = np.array([f(h) for h in blocks])
            return float(math.sqrt((vals.size - 1) / vals.size * np.sum((vals - vals.mean()) ** 2)))

        info["dzeta_dx1"] = est.dzeta
        info["dzeta_dx1_err"] = jk(lambda h: h.dzeta)
        info["dgamma_dx1"] = float(info["gamma"] * (extra["dlng1"] - extra["dlng2"]))
        for i in (1, 2):
            info[f"dlnkappa{i}_dx1"] = est.dlnkappa[i - 1]
            info[f"dlnkappa{i}_dx1_err"] = jk(lambda h, i=i: h.dlnkappa[i - 1])
        for key, b in est.beta.items():
            info[f"shape_beta_{key[0]}{key[1]}"] = b
            info[f"shape_beta_{key[0]}{key[1]}_err"] = jk(lambda h, key=key: h.beta[key])
    else:
        info["dzeta_dx1"] = 0.0
        info["dgamma_dx1"] = 0.0
    return est, blocks, info, lower
