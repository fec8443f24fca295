"""DSMC experiments: homogeneous cooling state, tracer diffusion, shear viscosity.

Every experiment runs ``runs`` statistically independent replicas (seeded from one
``numpy.random.SeedSequence(seed)``) through a ``concurrent.futures.Executor`` (a
``ProcessPoolExecutor`` unless ``executor=`` is given, e.g. a Dask client's
``get_executor()``) and returns an :class:`xarray.Dataset` whose data variables
carry a ``<name>_err`` standard error and whose attrs record the parameters.

Units: m2 = sigma2 = 1, number density n = 1 (bath density in the tracer problem);
dimensional transport coefficients are quoted at T = 1.  Scaled time
s = int nu0(t) dt with nu0 = sqrt(pi) n sigma12^(d-1) v0, v0 = sqrt(2T(m1+m2)/(m1 m2)).
"""

from __future__ import annotations

import math
import os
import time
from concurrent.futures import Executor, ProcessPoolExecutor
from typing import Callable, Sequence

import numpy as np
import xarray as xr

from ..inputs import resolve_restitution
from . import kernel as K
from ._params import MixtureParams, check_int, check_positive, validate_mixture
from .engine import DRIFT_TOL, HomogeneousDSMC, _as_seedseq
from .reference import maxwellian_phi, sonine_phi, zeta_star_maxwellian_bath
from .stats import (correlated_mean_stderr, integrated_autocorrelation_time, jackknife,
                    mean_stderr)

__all__ = ["simulate_hcs", "measure_tracer_diffusion", "measure_shear_viscosity",
           "run_ensemble", "NU0_DEFINITION"]

NU0_DEFINITION = ("nu0 = sqrt(pi) n sigma12^(d-1) v0, v0 = sqrt(2 T (m1+m2)/(m1 m2)), "
                  "T = x1 T1 + x2 T2 (bath T2 in the tracer problem)")
UNITS = "m2 = sigma2 = n = 1; dimensional transport coefficients at T = 1"


# --------------------------------------------------------------------------- helpers
def restitution(alpha=None, alpha11=None, alpha22=None, alpha12=None, *, tracer: bool = False):
    """(alpha11, alpha22, alpha12) by the rule of :func:`granmix.inputs.resolve_restitution`:
    the common ``alpha`` or all three separate coefficients, not both, nothing defaulted.

    In the tracer problem alpha11 (tracer-tracer) plays no role: ``alpha`` or both of
    ``alpha22``, ``alpha12`` are required and alpha11 is returned as 1.
    """
    if tracer:
        if alpha11 is not None:
            raise ValueError("alpha11 plays no role for a tracer (x1 -> 0): give alpha or "
                             "alpha22 and alpha12")
        if alpha is None:
            vals, _ = resolve_restitution(None, 1.0, alpha22, alpha12)
            vals["alpha11"] = 1.0
        else:
            vals, _ = resolve_restitution(alpha, None, alpha22, alpha12)
            vals["alpha11"] = 1.0
    else:
        vals, _ = resolve_restitution(alpha, alpha11, alpha22, alpha12)
    return vals["alpha11"], vals["alpha22"], vals["alpha12"]


def _params_from_dict(pd: dict) -> MixtureParams:
    return MixtureParams(**pd)


def run_ensemble(fn: Callable, arglist: Sequence[tuple], executor: Executor | None = None,
                 max_workers: int | None = None,
                 progress: Callable[[int, int], None] | None = None) -> list:
    """Run ``fn(*args)`` for every args in ``arglist``; results in input order.

    ``executor``: any ``concurrent.futures.Executor`` (not shut down here).  Without
    one a ``ProcessPoolExecutor(max_workers)`` is used, or the calls are made in this
    process when ``max_workers == 1`` or there is a single task.
    """
    total = len(arglist)
    if executor is None:
        nw = max_workers if max_workers is not None else min(total, os.cpu_count() or 1)
        if nw <= 1 or total <= 1:
            out = []
            for k, args in enumerate(arglist):
                out.append(fn(*args))
                if progress is not None:
                    progress(k + 1, total)
            return out
        with ProcessPoolExecutor(max_workers=nw) as ex:
            return run_ensemble(fn, arglist, ex, progress=progress)
    futures = [executor.submit(fn, *args) for args in arglist]
    out = []
    for k, fut in enumerate(futures):
        out.append(fut.result())
        if progress is not None:
            progress(k + 1, total)
    return out


def _nsteps(length: float, ds: float) -> int:
    return max(1, int(math.ceil(length / ds - 1e-9)))


def _common_attrs(p: MixtureParams, **kw) -> dict:
    attrs = {k: v for k, v in p.as_attrs().items()}
    attrs.update({"nu0_definition": NU0_DEFINITION, "units": UNITS,
                  "momentum_drift_tolerance": DRIFT_TOL})
    for k, v in kw.items():
        attrs[k] = v if not isinstance(v, bool) else int(v)
    return attrs


def _check_run_args(particles, runs, seed):
    check_int("particles", particles, 4)
    check_int("runs", runs, 1)
    _as_seedseq(seed)


# ------------------------------------------------------------------------------ HCS
HCS_QUANTITIES = ("gamma", "c1", "c2", "a3_1", "a3_2", "zeta", "T1", "T2")


def _hcs_step_series(ser: np.ndarray, d: int, m1: float, m2: float, n1: int, n2: int,
                     tracer: bool) -> dict:
    """Per-step values of the HCS quantities from the kernel series: gamma = T1/T2,
    c_i = 2 a_2 = 2 (<V^4>_i/(d(d+2)(T_i/m_i)^2) - 1), a_3 from <V^6>_i
    (a_3 = 1 + 3 a_2 - <V^6>/(d(d+2)(d+4)(T_i/m_i)^3), granmix.dsmc.sonine), the
    collisional log-decrement of T per unit s, T_i/T."""
    T1, T2 = ser[:, K.COL["T1"]], ser[:, K.COL["T2"]]
    out = {"gamma": T1 / T2}
    for i, (T, m) in enumerate(((T1, m1), (T2, m2)), start=1):
        a2 = ser[:, K.COL[f"v4_{i}"]] / (d * (d + 2) * (T / m) ** 2) - 1.0
        out[f"c{i}"] = 2.0 * a2
        out[f"a3_{i}"] = 1.0 + 3.0 * a2 - ser[:, K.COL[f"v6_{i}"]] / (
            d * (d + 2) * (d + 4) * (T / m) ** 3)
    out["zeta"] = ser[:, K.COL["dlnT"]] / ser[:, K.COL["ds"]]
    Tsys = T2 if tracer else (n1 * T1 + n2 * T2) / (n1 + n2)
    out["T1"] = T1 / Tsys
    out["T2"] = T2 / Tsys
    return out


def _hcs_task(pd: dict, particles: int, ss, tracer: bool, tracers, transient: float,
              duration: float, ds: float, blocks: int, hist_every: int,
              edges: np.ndarray, start_gamma: float | None = None) -> dict:
    t0 = time.perf_counter()
    p = _params_from_dict(pd)
    d = p.dimension
    sim = HomogeneousDSMC(p, particles, ss, tracer=tracer, tracers=tracers)
    if start_gamma is not None:
        sim.v[:sim.n1] *= math.sqrt(start_gamma)     # T1 = start_gamma T2 initially
    sim.advance(_nsteps(transient, ds), ds)
    coll0, s0 = sim.collisions, sim.s
    nmeas = _nsteps(duration, ds)
    per_block = max(1, nmeas // blocks)
    nb = len(edges) - 1
    out = {k: np.empty(blocks) for k in HCS_QUANTITIES}
    steps = {k: [] for k in HCS_QUANTITIES}
    hist = np.zeros((blocks, 2, nb))
    nhist = np.zeros(blocks)
    m1, m2 = p.m1, p.m2
    for b in range(blocks):
        rows = []
        done = 0
        while done < per_block:
            k = min(hist_every, per_block - done)
            rows.append(sim.advance(k, ds))
            done += k
            sim.speed_histogram(1, edges, hist[b, 0])
            sim.speed_histogram(2, edges, hist[b, 1])
            nhist[b] += 1
        ser = np.concatenate(rows)
        st = _hcs_step_series(ser, d, m1, m2, sim.n1, sim.n2, tracer)
        for key in HCS_QUANTITIES:
            out[key][b] = np.mean(st[key])
            steps[key].append(st[key])
        out["zeta"][b] = ser[:, K.COL["dlnT"]].sum() / ser[:, K.COL["ds"]].sum()
    out["steps"] = {k: np.concatenate(v) for k, v in steps.items()}
    out.update(hist=hist, nhist=nhist, n1=sim.n1, n2=sim.n2, max_drift=sim.max_drift,
               coll_per_particle=2.0 * (sim.collisions - coll0) / sim.n,
               s_measured=sim.s - s0, candidates=sim.candidates, collisions=sim.collisions,
               wall=time.perf_counter() - t0, rescalings=int(sim.clock[K.CLK_NRESCALE]),
               log_scale=float(sim.clock[K.CLK_LOGSCALE]))
    return out


def simulate_hcs(mass_ratio: float, size_ratio: float, x1: float | None = None,
                 alpha: float | None = None, alpha11: float | None = None,
                 alpha22: float | None = None, alpha12: float | None = None,
                 dimension: int = 3, particles: int = 20000, runs: int = 4, seed: int = 0,
                 transient: float = 20.0, duration: float = 100.0, ds: float = 0.1,
                 blocks: int = 10, tracer: bool = False, tracers: int | None = None,
                 hist_bins: int = 60, hist_max: float = 4.0, hist_every: int = 10,
                 executor: Executor | None = None, max_workers: int | None = None,
                 progress: Callable[[int, int], None] | None = None) -> xr.Dataset:
    """Homogeneous cooling state of the binary mixture by DSMC.

    The state is required, as in :func:`granmix.evaluate`: ``mass_ratio``, ``size_ratio``,
    ``x1`` (not with ``tracer=True``) and either the common ``alpha`` or all three of
    ``alpha11``, ``alpha22``, ``alpha12``.  ``transient`` and ``duration`` are in the
    scaled time s = int nu0 dt (one unit of s is about two collisions per particle
    for equal species).  With ``tracer=True`` species 1 are test particles (x1 -> 0).

    Returns a Dataset with ``gamma`` (= T1/T2), ``c1``, ``c2`` (fourth cumulants,
    <V^4>_i = d(d+2)(T_i/m_i)^2 (1 + c_i/2), i.e. c_i = 2 a_2), ``a3_1``, ``a3_2``
    (sixth-moment Sonine coefficients, a_3 = 1 + 3 a_2 - <V^6>/<V^6>_M, see
    :mod:`granmix.dsmc.sonine`), ``zeta_star`` (= zeta/nu0), ``T1_over_T``,
    ``T2_over_T``, each with ``*_err`` (standard error from batch means whose length
    is set by the measured integrated autocorrelation time ``*_tau``, >= 10 tau;
    ``*_err_blocks`` is the plain error over the ``runs * blocks`` blocks), and the
    scaled velocity distributions
    ``phi`` (species, c) with c = |V|/sqrt(2 T_i/m_i) next to ``phi_maxwell`` and
    ``phi_sonine`` (first-Sonine form with the measured c_i).
    """
    if x1 is None and not tracer:
        raise ValueError("x1 is required (mole fraction of species 1 in (0, 1); "
                         "or tracer=True for x1 -> 0)")
    a11, a22, a12 = restitution(alpha, alpha11, alpha22, alpha12, tracer=tracer)
    p = validate_mixture(mass_ratio, size_ratio, x1, a11, a22, a12, dimension,
                         tracer=tracer)
    _check_run_args(particles, runs, seed)
    check_positive("transient", transient) if transient else None
    check_positive("duration", duration)
    check_positive("ds", ds)
    blocks = check_int("blocks", blocks, 1)
    hist_bins = check_int("hist_bins", hist_bins, 2)
    check_positive("hist_max", hist_max)
    hist_every = check_int("hist_every", hist_every, 1)
    if tracers is not None:
        check_int("tracers", tracers, 1)
    d = p.dimension
    edges = np.linspace(0.0, float(hist_max), hist_bins + 1)
    seeds = _as_seedseq(seed).spawn(runs)
    t0 = time.perf_counter()
    res = run_ensemble(_hcs_task, [(p.as_attrs(), particles, s, bool(tracer), tracers,
                                    float(transient or 0.0), float(duration), float(ds),
                                    blocks, hist_every, edges) for s in seeds],
                       executor, max_workers, progress)
    wall = time.perf_counter() - t0

    data = {}
    corr = {}
    for key, name in (("gamma", "gamma"), ("c1", "c1"), ("c2", "c2"), ("a3_1", "a3_1"),
                      ("a3_2", "a3_2"), ("zeta", "zeta_star"), ("T1", "T1_over_T"),
                      ("T2", "T2_over_T")):
        blk = np.concatenate([r[key] for r in res])
        m, e_blk = mean_stderr(blk)
        cs = correlated_mean_stderr([r["steps"][key] for r in res])
        corr[name] = cs
        # errors from the measured correlation time (batches of >= 10 tau); the plain
        # block error and the correlation time are reported beside it
        data[name] = ((), m)
        data[name + "_err"] = ((), cs["err"])
        data[name + "_err_blocks"] = ((), e_blk)
        data[name + "_tau"] = ((), cs["tau"] * float(ds),
                               {"long_name": f"integrated autocorrelation time of {name}",
                                "units": "scaled time s"})
        data[name + "_blocks"] = (("run", "block"), np.array([r[key] for r in res]))
    # velocity distributions
    centers = 0.5 * (edges[1:] + edges[:-1])
    shell = (2 * math.pi ** (d / 2) / math.gamma(d / 2)) / d * (edges[1:] ** d - edges[:-1] ** d)
    hist = np.concatenate([r["hist"] for r in res])            # (blocks_total, 2, nb)
    nh = np.concatenate([r["nhist"] for r in res])              # (blocks_total,)
    nsp = np.array([res[0]["n1"], res[0]["n2"]], dtype=float)
    phib = hist / (nh[:, None, None] * nsp[None, :, None] * shell[None, None, :])
    phi = phib.mean(axis=0)
    phi_err = (phib.std(axis=0, ddof=1) / np.sqrt(phib.shape[0])
               if phib.shape[0] > 1 else np.full_like(phi, np.nan))
    cvals = np.array([data["c1"][1], data["c2"][1]])
    data["phi"] = (("species", "c"), phi)
    data["phi_err"] = (("species", "c"), phi_err)
    data["phi_maxwell"] = (("c",), maxwellian_phi(centers, d))
    data["phi_sonine"] = (("species", "c"),
                          np.array([sonine_phi(centers, cv, d) for cv in cvals]))
    attrs = _common_attrs(
        p, experiment="hcs", particles=int(particles), n1=int(res[0]["n1"]),
        n2=int(res[0]["n2"]), tracer=bool(tracer), runs=int(runs), seed=int(seed)
        if not isinstance(seed, np.random.SeedSequence) else -1,
        transient=float(transient or 0.0), duration=float(duration), ds=float(ds),
        blocks=int(blocks),
        max_momentum_drift=float(max(r["max_drift"] for r in res)),
        collisions_per_particle=float(np.mean([r["coll_per_particle"] for r in res])),
        candidates=int(sum(r["candidates"] for r in res)),
        collisions=int(sum(r["collisions"] for r in res)),
        acceptance=float(sum(r["collisions"] for r in res) / max(1, sum(r["candidates"] for r in res))),
        wall_time_s=float(wall), cpu_time_s=float(sum(r["wall"] for r in res)),
        velocity_scale="c = |V| / sqrt(2 T_i / m_i) (species thermal speed)",
        error_method="batch means over all runs with batches of >= 10 measured integrated "
                     "autocorrelation times (<name>_tau); <name>_err_blocks: plain block errors",
        runs_too_short=",".join(k for k, v in corr.items() if v["short"]),
        a3_definition="f = f_M [1 + a2 S2 + a3 S3 + ...], a3 = 1 + 3 a2 - <V^6>/<V^6>_M, "
                      "<V^6>_M = d(d+2)(d+4)(T_i/m_i)^3",
    )
    ds_out = xr.Dataset(data, coords={"species": [1, 2], "c": centers,
                                      "c_edges_lo": ("c", edges[:-1]),
                                      "run": np.arange(runs), "block": np.arange(blocks)},
                        attrs=attrs)
    return ds_out


# ------------------------------------------------------------------ tracer diffusion
def _diffusion_task(pd: dict, particles: int, tracers: int, ss, transient: float,
                    segments: int, nrec: int, record_every: int, ds: float,
                    start_gamma: float = 1.0) -> dict:
    t0 = time.perf_counter()
    p = _params_from_dict(pd)
    sim = HomogeneousDSMC(p, particles, ss, tracer=True, tracers=tracers, track=True)
    if start_gamma != 1.0:
        sim.v[:sim.n1] *= math.sqrt(start_gamma)      # tracer temperature T1 = gamma T2
    ser_tr = sim.advance(_nsteps(transient, ds), ds)
    gamma_transient = ser_tr[:, K.COL["T1"]] / ser_tr[:, K.COL["T2"]]
    n1 = sim.n1
    msd = np.empty((segments, nrec + 1))
    vacf = np.empty((segments, nrec + 1))
    srel = np.empty((segments, nrec + 1))
    zeta = np.empty(segments)
    gamma = np.empty(segments)
    dsum = np.empty(segments)
    gamma_steps = []
    for g in range(segments):
        sim.flush_positions()
        sim.pos[:] = 0.0
        u0 = sim.v[:n1] / sim.v0()
        s_start = sim.s
        msd[g, 0] = 0.0
        vacf[g, 0] = np.mean(np.sum(u0 * u0, axis=1))
        srel[g, 0] = 0.0
        dl = 0.0
        dss = 0.0
        gam = 0.0
        for k in range(1, nrec + 1):
            ser = sim.advance(record_every, ds)
            inv_v0 = 1.0 / (sim.v0fac * math.sqrt(ser[-1, K.COL["T2"]]))
            msd[g, k], vacf[g, k] = K.record_tracers(sim.v, n1, sim.pos, sim.tlast, sim.tau,
                                                     u0, inv_v0)
            srel[g, k] = sim.s - s_start
            dl += ser[:, K.COL["dlnT"]].sum()
            dss += ser[:, K.COL["ds"]].sum()
            gr = ser[:, K.COL["T1"]] / ser[:, K.COL["T2"]]
            gam += np.sum(gr)
            gamma_steps.append(gr)
        zeta[g] = dl / dss
        gamma[g] = gam / (nrec * record_every)
        dsum[g] = dss
    return dict(msd=msd, vacf=vacf, srel=srel, zeta=zeta, gamma=gamma,
                gamma_steps=np.concatenate(gamma_steps) if gamma_steps else np.empty(0),
                gamma_transient=gamma_transient,
                max_drift=sim.max_drift, candidates=sim.candidates,
                collisions=sim.collisions, wall=time.perf_counter() - t0, n1=n1)


def _tracer_pilot_task(pd: dict, particles: int, tracers: int, ss, ds: float,
                       start_gamma: float, S0: float, transient: float) -> dict:
    """Pilot run for the tracer problem: the integrated autocorrelation time of the
    tracer temperature ratio and the integral time of the scaled VACF, with the pilot
    segment doubled (up to 4 times) until the VACF has decayed below 2 % of C(0)."""
    S = S0
    for _ in range(5):
        nrec = _nsteps(S, ds)
        out = _diffusion_task(pd, particles, tracers, ss, transient, 2, nrec, 1, ds,
                              start_gamma)
        c = out["vacf"].mean(axis=0)
        sg = out["srel"].mean(axis=0)
        if c[-1] < 0.02 * c[0]:
            break
        S *= 2.0
    stop = np.nonzero(c <= 0)[0]
    n = int(stop[0]) if stop.size else c.size
    tau_v = float(np.trapezoid(c[:n], sg[:n]) / c[0])
    tau_g = integrated_autocorrelation_time(out["gamma_steps"]) * ds
    return dict(tau_vacf=tau_v, tau_gamma=float(tau_g), pilot_segment=float(S),
                vacf_end=float(c[-1] / c[0]), gamma=float(np.mean(out["gamma_steps"])),
                collisions=out["collisions"], candidates=out["candidates"], wall=out["wall"])


def _default_segment_length(p: MixtureParams) -> float:
    # rough velocity-relaxation time of the tracer in scaled time (elastic equal
    # masses: ~0.75), corrected by the bath cooling; 16 relaxation times.
    tau_v = 0.75 * (1 + p.mass_ratio) / 2 * 2.0 / (1 + p.alpha12)
    z = zeta_star_maxwellian_bath(p.alpha22, p.dimension, p.sigma12, p.m1)
    rate = max(1.0 / tau_v - 0.5 * z, 0.25 / tau_v)
    return 16.0 / rate


def measure_tracer_diffusion(mass_ratio: float, size_ratio: float,
                             alpha: float | None = None, alpha22: float | None = None,
                             alpha12: float | None = None, dimension: int = 3,
                             particles: int = 20000, tracers: int | None = None,
                             runs: int = 4, seed: int = 0, transient: float | None = None,
                             segments: int = 10, segment_length: float | None = None,
                             ds: float = 0.05, record_every: int = 1,
                             fit_start: float | None = None,
                             start_gamma: float | str | None = "pilot",
                             pilot: bool = True,
                             executor: Executor | None = None,
                             max_workers: int | None = None,
                             progress: Callable[[int, int], None] | None = None
                             ) -> xr.Dataset:
    """Tracer diffusion coefficient (x1 -> 0) in the homogeneous cooling state.

    Species 1 are test particles (``tracers`` of them, default ``particles``) that
    collide with the bath (``particles`` of species 2) with ``alpha12``; the bath
    cools with ``alpha22``.  Positions are integrated exactly in continuous time.
    With s the scaled time (nu0 of the tracer/bath pair) and r the physical
    displacement, in the HCS  <|r(s) - r(0)|^2> -> 2 d (D/nu0) (s - s_c), because
    D(t)/nu0(t) is time independent.  Two estimators (see docs/dsmc.md):

    * ``D`` (Einstein): slope of the mean-square displacement over
      [fit_start, segment_length];
    * ``D_gk`` (Green–Kubo in scaled variables): D/nu0 = (l^2/d) int_0^S ds
      <u(0).u(s)>, u = V/v0 the scaled velocity, l = 1/(sqrt(pi) n sigma12^(d-1)).

    Run lengths come from *measured* correlation times (``pilot=True``): a pilot run
    measures the integral time tau_v of the scaled VACF (its segment doubled until the
    VACF has decayed below 2 %) and the integrated autocorrelation time tau_g of the
    tracer temperature ratio; defaults are ``segment_length`` = 20 tau_v,
    ``fit_start`` = 8 tau_v, ``transient`` = max(10, 10 tau_g).  The tracers start at
    the temperature ratio ``start_gamma``: "pilot" (default) the mean T1/T2 of the pilot
    run (which starts at the bath temperature and relaxes for s = 20), a number (e.g. a
    theory value, ``float(granmix.evaluate(..., x1=1e-6).gamma)``), or None: the bath
    temperature (T1 = T2).  ``granmix.dsmc`` does not call the theory: it is the
    independent check of it.  Convergence checks in the
    result: ``D_late`` (MSD slope over the second half of the segments only),
    ``D_gk_half`` (Green–Kubo integral to half the segment), the VACF left at the
    segment end, and the drift of gamma between the two halves of the measurement.

    Reported dimensionally at n = T = 1 (D = (D/nu0) nu0(T=1)); errors are
    delete-one jackknife errors over all ``runs * segments`` segments.
    """
    a11, a22, a12 = restitution(alpha, None, alpha22, alpha12, tracer=True)
    p = validate_mixture(mass_ratio, size_ratio, None, a11, a22, a12, dimension, tracer=True)
    _check_run_args(particles, runs, seed)
    tracers = particles if tracers is None else check_int("tracers", tracers, 1)
    segments = check_int("segments", segments, 1)
    check_positive("ds", ds)
    record_every = check_int("record_every", record_every, 1)
    if transient is not None and transient != 0:
        check_positive("transient", transient)
    if segment_length is not None:
        check_positive("segment_length", segment_length)
    from_pilot = isinstance(start_gamma, str)
    if from_pilot:
        if start_gamma != "pilot":
            raise ValueError(f"start_gamma must be 'pilot', None or a positive number, got "
                             f"{start_gamma!r} (for a theory value pass the number, e.g. "
                             f"float(granmix.evaluate(..., x1=1e-6).gamma))")
        g0 = 1.0
    elif start_gamma is None:
        g0 = 1.0
    else:
        g0 = check_positive("start_gamma", start_gamma)
    ss = _as_seedseq(seed)
    seeds = ss.spawn(runs + 1)
    t0 = time.perf_counter()
    S_old = _default_segment_length(p)
    pil = None
    if pilot and (segment_length is None or fit_start is None or transient is None
                  or from_pilot):
        pil = run_ensemble(_tracer_pilot_task,
                           [(p.as_attrs(), min(particles, 10000), min(tracers, 10000),
                             seeds[-1], float(ds), g0, S_old, 20.0)], executor, max_workers)[0]
        if from_pilot and math.isfinite(pil["gamma"]) and pil["gamma"] > 0:
            g0 = float(pil["gamma"])
    if segment_length is None:
        S = max(20.0 * pil["tau_vacf"], 2.0) if pil else S_old
    else:
        S = float(segment_length)
    if transient is None:
        tr = max(10.0, 10.0 * pil["tau_gamma"]) if pil else 10.0
    else:
        tr = float(transient or 0.0)
    rec_ds = ds * record_every
    nrec = _nsteps(S, rec_ds)
    res = run_ensemble(_diffusion_task,
                       [(p.as_attrs(), particles, tracers, s, tr, segments, nrec,
                         record_every, float(ds), g0) for s in seeds[:runs]],
                       executor, max_workers, progress)
    wall = time.perf_counter() - t0
    d = p.dimension
    msd = np.concatenate([r["msd"] for r in res])
    vacf = np.concatenate([r["vacf"] for r in res])
    srel = np.concatenate([r["srel"] for r in res])
    sgrid = srel.mean(axis=0)
    nu_pref = math.sqrt(math.pi) * p.sigma12 ** (d - 1)     # n = 1
    nu0_T1 = p.nu0(1.0, 1.0)
    # integral correlation time of the scaled VACF (for the default fit window)
    cbar = vacf.mean(axis=0)
    tau_int = float(np.trapezoid(cbar, sgrid) / cbar[0]) if cbar[0] > 0 else float("nan")
    if fit_start is None:
        tau_fit = pil["tau_vacf"] if pil else abs(tau_int)
        fs = min(8.0 * tau_fit, 0.5 * sgrid[-1])
    else:
        fs = check_positive("fit_start", fit_start)
        if fs >= sgrid[-1]:
            raise ValueError(f"fit_start must be in (0, segment_length={sgrid[-1]:.4g}), "
                             f"got {fit_start!r}")
    win = sgrid >= fs
    sw = sgrid[win]
    late = sgrid >= 0.5 * sgrid[-1]
    half = sgrid <= 0.5 * sgrid[-1]

    def est_msd(curve):
        slope = np.polyfit(sw, curve[win], 1)[0]
        return slope / (2 * d) * nu0_T1

    def est_msd_late(curve):
        return np.polyfit(sgrid[late], curve[late], 1)[0] / (2 * d) * nu0_T1

    def est_gk(curve):
        return np.trapezoid(curve, sgrid) / (d * nu_pref**2) * nu0_T1

    def est_gk_half(curve):
        return np.trapezoid(curve[half], sgrid[half]) / (d * nu_pref**2) * nu0_T1

    D, D_err = jackknife(msd, est_msd)
    D_late, D_late_err = jackknife(msd, est_msd_late)
    Dgk, Dgk_err = jackknife(vacf, est_gk)
    Dgk_half, Dgk_half_err = jackknife(vacf, est_gk_half)
    zeta, zeta_err = mean_stderr(np.concatenate([r["zeta"] for r in res]))
    gsteps = [r["gamma_steps"] for r in res]
    gstat = correlated_mean_stderr(gsteps)
    gam, gam_err = gstat["mean"], gstat["err"]
    halves = [correlated_mean_stderr([g[:g.size // 2] for g in gsteps]),
              correlated_mean_stderr([g[g.size // 2:] for g in gsteps])]
    gamma_drift = (halves[1]["mean"] - halves[0]["mean"]) / math.hypot(halves[0]["err"],
                                                                      halves[1]["err"])
    msd_err = msd.std(axis=0, ddof=1) / np.sqrt(msd.shape[0]) if msd.shape[0] > 1 else \
        np.full(sgrid.shape, np.nan)
    vacf_err = vacf.std(axis=0, ddof=1) / np.sqrt(vacf.shape[0]) if vacf.shape[0] > 1 else \
        np.full(sgrid.shape, np.nan)
    data = {
        "D": ((), D), "D_err": ((), D_err),
        "D_gk": ((), Dgk), "D_gk_err": ((), Dgk_err),
        "D_over_nu0": ((), D / nu0_T1), "D_over_nu0_err": ((), D_err / nu0_T1),
        "D_late": ((), D_late), "D_late_err": ((), D_late_err),
        "D_gk_half": ((), Dgk_half), "D_gk_half_err": ((), Dgk_half_err),
        "zeta_star": ((), zeta), "zeta_star_err": ((), zeta_err),
        "gamma": ((), gam), "gamma_err": ((), gam_err),
        "gamma_tau": ((), gstat["tau"] * ds,
                      {"long_name": "integrated autocorrelation time of T1/T2",
                       "units": "scaled time s"}),
        "msd": (("s",), msd.mean(axis=0)), "msd_err": (("s",), msd_err),
        "vacf": (("s",), cbar), "vacf_err": (("s",), vacf_err),
    }
    attrs = _common_attrs(
        p, experiment="tracer_diffusion", particles=int(particles), tracers=int(tracers),
        runs=int(runs), seed=int(seed) if not isinstance(seed, np.random.SeedSequence) else -1,
        transient=float(tr), segments=int(segments),
        segment_length=float(sgrid[-1]), ds=float(ds), record_every=int(record_every),
        fit_start=float(fs), vacf_integral_time=tau_int, start_gamma=float(g0),
        pilot=int(pil is not None),
        pilot_tau_vacf=float(pil["tau_vacf"]) if pil else float("nan"),
        pilot_tau_gamma=float(pil["tau_gamma"]) if pil else float("nan"),
        pilot_segment=float(pil["pilot_segment"]) if pil else float("nan"),
        segment_over_tau_vacf=float(sgrid[-1] / tau_int) if tau_int > 0 else float("nan"),
        gamma_drift_sigma=float(gamma_drift),
        convergence=("D vs D_late and D_gk vs D_gk_half agree within 3 sigma"
                     if abs(D - D_late) < 3 * math.hypot(D_err, D_late_err) + 1e-300
                     and abs(Dgk - Dgk_half) < 3 * math.hypot(Dgk_err, Dgk_half_err) + 1e-300
                     else "NOT CONVERGED: D_late or D_gk_half differ by > 3 sigma"),
        vacf_tail_ratio=float(cbar[-1] / cbar[0]),
        max_momentum_drift=float(max(r["max_drift"] for r in res)),
        candidates=int(sum(r["candidates"] for r in res)),
        collisions=int(sum(r["collisions"] for r in res)),
        wall_time_s=float(wall), cpu_time_s=float(sum(r["wall"] for r in res)),
        nu0_at_T1=float(nu0_T1),
        estimator="D: MSD slope in scaled time; D_gk: Green-Kubo of the scaled VACF",
    )
    return xr.Dataset(data, coords={"s": sgrid}, attrs=attrs)


# -------------------------------------------------------------------- shear viscosity
def _viscosity_task(pd: dict, particles: int, ss, transient: float, relaxations: int,
                    nrelax: int, eps: float, ds: float, extrapolate: bool) -> dict:
    t0 = time.perf_counter()
    p = _params_from_dict(pd)
    sim = HomogeneousDSMC(p, particles, ss)
    sim.advance(_nsteps(transient, ds), ds)
    d = p.dimension
    mass = np.where(np.arange(sim.n) < sim.n1, p.m1, p.m2)
    R = np.empty((relaxations, nrelax + 1))
    srel = np.empty((relaxations, nrelax + 1))
    amps = np.empty(relaxations)
    dl = 0.0
    dss = 0.0
    for k in range(relaxations):
        # cycle (+eps, -eps) or, with extrapolation, (+eps, -eps, +2eps, -2eps)
        sign = 1.0 if k % 2 == 0 else -1.0
        mag = 2.0 * eps if (extrapolate and (k // 2) % 2 == 1) else eps
        amps[k] = mag
        v = sim.v
        nT = np.sum(mass * np.sum(v * v, axis=1)) / d
        pdiag = 0.5 * np.sum(mass * (v[:, 0] ** 2 + v[:, 1] ** 2)) / nT
        sim.deform(sign * mag)
        v = sim.v
        nT = np.sum(mass * np.sum(v * v, axis=1)) / d
        amp = sign * mag * pdiag
        R[k, 0] = np.sum(mass * v[:, 0] * v[:, 1]) / nT / amp
        srel[k, 0] = 0.0
        s_start = sim.s
        ser = sim.advance(nrelax, ds)
        R[k, 1:] = ser[:, K.COL["pxy"]] / amp
        srel[k, 1:] = ser[:, K.COL["s"]] - s_start
        dl += ser[:, K.COL["dlnT"]].sum()
        dss += ser[:, K.COL["ds"]].sum()
    return dict(R=R, srel=srel, amps=amps, zeta=dl / dss, max_drift=sim.max_drift,
                candidates=sim.candidates, collisions=sim.collisions,
                wall=time.perf_counter() - t0)


def _default_relax_length(p: MixtureParams) -> float:
    slow = max(1.0, math.sqrt(p.mass_ratio), math.sqrt(1.0 / p.mass_ratio))
    return 8.0 * slow * 2.0 / (1.0 + min(p.alpha11, p.alpha22, p.alpha12))


def measure_shear_viscosity(mass_ratio: float, size_ratio: float,
                            x1: float, alpha: float | None = None,
                            alpha11: float | None = None, alpha22: float | None = None,
                            alpha12: float | None = None, dimension: int = 3,
                            particles: int = 20000, runs: int = 4, seed: int = 0,
                            transient: float = 20.0, relaxations: int = 20,
                            relax_length: float | None = None, epsilon: float = 0.15,
                            extrapolate: bool = True, ds: float = 0.05,
                            cutoff: float = 0.02,
                            executor: Executor | None = None,
                            max_workers: int | None = None,
                            progress: Callable[[int, int], None] | None = None
                            ) -> xr.Dataset:
    """Navier–Stokes shear viscosity from the relaxation of a homogeneous shear
    deformation of the HCS velocity distribution.

    A relaxed HCS sample is deformed, v -> (I + eps E) v with E_xy = E_yx = 1/2 (the
    first-order Chapman–Enskog source for a shear flow), and the reduced stress
    P*_xy(s) = P_xy/(n T) is followed in the scaled time s.  With
    R(s) = P*_xy(s)/P*_xy(0) (linear response, amplitude eps (P_xx+P_yy)/(2nT)),

        eta = (n T / nu0) int_0^inf ds exp(-zeta* s / 2) R(s)

    (derived in docs/dsmc.md; the factor exp(-zeta* s/2) is the granular
    correction, absent in the elastic case).  The integral is evaluated by the
    trapezoidal rule up to the first s where the weighted mean response drops below
    ``cutoff``, plus an exponential tail fitted between 0.2 and ``cutoff``.  Errors:
    delete-one jackknife over all ``runs * relaxations`` relaxations.  The sign of
    eps alternates between successive relaxations.

    The response is nonlinear at O(eps^2) relative (about -0.13 eps^2 for elastic
    hard spheres); with ``extrapolate=True`` (default) half of the relaxations use
    2 eps and ``eta = (4 eta(eps) - eta(2 eps))/3`` removes that term (Richardson);
    ``eta_eps`` and ``eta_2eps`` are reported too.
    """
    a11, a22, a12 = restitution(alpha, alpha11, alpha22, alpha12)
    p = validate_mixture(mass_ratio, size_ratio, x1, a11, a22, a12, dimension)
    _check_run_args(particles, runs, seed)
    relaxations = check_int("relaxations", relaxations, 1)
    eps = check_positive("epsilon", epsilon)
    if eps > 0.5 or (extrapolate and eps > 0.25):
        raise ValueError(f"epsilon must be in (0, {0.25 if extrapolate else 0.5}], "
                         f"got {epsilon!r}")
    if extrapolate and relaxations < 4:
        raise ValueError(f"relaxations must be >= 4 with extrapolate=True, got {relaxations!r}")
    check_positive("ds", ds)
    if not (0.0 < cutoff < 0.2):
        raise ValueError(f"cutoff must be in (0, 0.2), got {cutoff!r}")
    if transient:
        check_positive("transient", transient)
    L = _default_relax_length(p) if relax_length is None else check_positive(
        "relax_length", relax_length)
    nrelax = _nsteps(L, ds)
    seeds = _as_seedseq(seed).spawn(runs)
    t0 = time.perf_counter()
    res = run_ensemble(_viscosity_task,
                       [(p.as_attrs(), particles, s, float(transient or 0.0), relaxations,
                         nrelax, eps, float(ds), bool(extrapolate)) for s in seeds],
                       executor, max_workers, progress)
    wall = time.perf_counter() - t0
    R = np.concatenate([r["R"] for r in res])
    amps = np.concatenate([r["amps"] for r in res])
    sgrid = np.concatenate([r["srel"] for r in res]).mean(axis=0)
    zetas = np.array([r["zeta"] for r in res])
    zeta, zeta_err = mean_stderr(zetas)
    if not np.isfinite(zeta_err):
        zeta_err = 0.0
    nT_over_nu0 = 1.0 / p.nu0(1.0, 1.0)   # n = T = 1
    sel1 = amps == eps
    sel2 = ~sel1
    Rbar1 = R[sel1].mean(axis=0)
    Rw = np.exp(-0.5 * zeta * sgrid) * Rbar1
    below = np.nonzero(Rw < cutoff)[0]
    if below.size == 0:
        raise RuntimeError(
            f"shear response did not decay below cutoff={cutoff} within relax_length="
            f"{sgrid[-1]:.3g}; increase relax_length")
    kc = int(below[0])
    hi = np.nonzero(Rw < 0.2)[0]
    k02 = int(hi[0]) if hi.size else 0

    def integral(curve, zz=zeta):
        ww = np.exp(-0.5 * zz * sgrid) * curve
        core = np.trapezoid(ww[:kc + 1], sgrid[:kc + 1])
        sl = sgrid[k02:kc + 1]
        yl = ww[k02:kc + 1]
        good = yl > 0
        if good.sum() >= 3 and ww[kc] > 0:
            lam = -np.polyfit(sl[good], np.log(yl[good]), 1)[0]
            tail = ww[kc] / lam if lam > 0 else 0.0
        else:
            tail = 0.0
        return core + tail

    def measure(sel):
        I, I_err = jackknife(R[sel], integral)
        rb = R[sel].mean(axis=0)
        dI = abs(integral(rb, zeta + zeta_err) - integral(rb, zeta - zeta_err)) / 2
        return I, I_err, dI

    I1, e1, z1 = measure(sel1)
    if extrapolate:
        I2, e2, z2 = measure(sel2)
        I = (4 * I1 - I2) / 3
        I_err = math.hypot(4 * e1, e2) / 3
        dI = abs(4 * z1 - z2) / 3
    else:
        I2 = e2 = z2 = float("nan")
        I, I_err, dI = I1, e1, z1
    tot_err = math.hypot(I_err, dI)
    R_err = R[sel1].std(axis=0, ddof=1) / np.sqrt(sel1.sum()) if sel1.sum() > 1 else \
        np.full(sgrid.shape, np.nan)
    core = np.trapezoid(Rw[:kc + 1], sgrid[:kc + 1])
    data = {
        "eta": ((), I * nT_over_nu0), "eta_err": ((), tot_err * nT_over_nu0),
        "eta_eps": ((), I1 * nT_over_nu0), "eta_eps_err": ((), math.hypot(e1, z1) * nT_over_nu0),
        "eta_2eps": ((), I2 * nT_over_nu0),
        "eta_2eps_err": ((), math.hypot(e2, z2) * nT_over_nu0),
        "eta_over_nu0_integral": ((), I), "eta_over_nu0_integral_err": ((), tot_err),
        "zeta_star": ((), zeta), "zeta_star_err": ((), zeta_err),
        "response": (("s",), Rbar1), "response_err": (("s",), R_err),
    }
    attrs = _common_attrs(
        p, experiment="shear_viscosity", particles=int(particles), runs=int(runs),
        seed=int(seed) if not isinstance(seed, np.random.SeedSequence) else -1,
        transient=float(transient or 0.0), relaxations=int(relaxations),
        relax_length=float(sgrid[-1]), epsilon=float(eps), ds=float(ds),
        extrapolate=bool(extrapolate), cutoff=float(cutoff), s_cutoff=float(sgrid[kc]),
        tail_fraction=float(1.0 - core / I1) if I1 else float("nan"),
        max_momentum_drift=float(max(r["max_drift"] for r in res)),
        candidates=int(sum(r["candidates"] for r in res)),
        collisions=int(sum(r["collisions"] for r in res)),
        wall_time_s=float(wall), cpu_time_s=float(sum(r["wall"] for r in res)),
        nT_over_nu0_at_T1=float(nT_over_nu0),
        estimator="eta = (nT/nu0) int ds exp(-zeta* s/2) R(s), homogeneous shear relaxation",
    )
    return xr.Dataset(data, coords={"s": sgrid}, attrs=attrs)
