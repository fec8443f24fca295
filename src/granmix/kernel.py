r"""The compiled batch kernel: the stages of the theory and of the analyses, chained per point.

Data flow of one state point (all records in :mod:`granmix.theory.records`)::

    inputs ─► Mixture, Units
           ─► hcs_stage ─────────► HCSState           (theory.kernel)
           ─► transport_stage ───► Transport          (theory.kernel: GMD06 scheme, or a Sonine-N solver)
           ─► reduced_stage ─────► Reduced            (theory.kernel)
           ─► dimensional_stage ─► Dimensional        (theory.kernel)
           ─► analyses_stage ────► Analyses           (analyses.kernel)

:data:`OUTPUT_TABLE` is the one definition of the outputs: name, the record and field it is
taken from, long name, units and equation.  Adding an output that a stage already computes is
one row of the table; a new quantity is one field of a record (and its computation in the
stage) plus one row.  :func:`stages` returns every record of one point to Python.

The approximation reaches the kernel as explicit arguments (never globals): ``d`` (float),
``sonine`` (int code, 0 = the GMD06 scheme), ``hcs_order`` (int) and ``equipartition`` (bool),
from :meth:`granmix.models.Approximation.kernel_args`.
"""

from __future__ import annotations

import math
import os
import threading
from concurrent.futures import ThreadPoolExecutor

import numba
import numpy as np
from numba.extending import overload

from . import status as st
from .analyses.kernel import Analyses, analyses_stage
from .inputs import INPUT_NAMES, Units
from ._jit import stage
from .theory.kernel import (ROOT_BLOCK, ROOT_LANE_ROWS, dimensional_stage, gmd06_hcs_from_root, gmd06_transport,
                            hcs_flags, hcs_stage, hcs_stage_from_root, maxwellian_root_block, maxwellian_root_steptol,
                            maxwellian_start, reduced_stage, transport_stage, uses_gmd06_closed_forms)
from .theory.parameters import mixture
from .theory.records import Dimensional, HCSState, Reduced, Transport

__all__ = ["INPUTS", "OUTPUTS", "OUTPUT_TABLE", "OUTPUT_META", "evaluate_batch", "evaluate_batch_gmd06",
           "run_batch", "resolve_threads", "solver_arrays", "stages",
           "THREADS_ENV", "available_cores", "chunk_bounds",
           "POINT_OUTPUTS", "point_function", "point_gmd06", "point_gmd06_direct", "point_general"]

INPUTS = INPUT_NAMES
"""Input columns of the kernel, in order."""

_U_D = "sqrt(T/m2) / sigma2^(d-1)"
_U_DP = "sqrt(T/m2) / (n sigma2^(d-1))"

# name, record, field, long name, units, reference
OUTPUT_TABLE = (
    ("gamma", "hcs", "gamma", "temperature ratio T1/T2", "1", "GMD06 (A2)"),
    ("gamma1", "hcs", "gamma1", "T1/T", "1", "GMD06 (2.11a)"),
    ("gamma2", "hcs", "gamma2", "T2/T", "1", "GMD06 (2.11a)"),
    ("zeta_star", "hcs", "zeta", "reduced cooling rate zeta/nu0", "1", "GMD06 (A2), nu0 below (2.8)"),
    ("nu_star", "transport", "nu_star", "reduced mass-flux collision frequency", "1", "GMD06 (A4)"),
    ("c1", "hcs", "c1", "fourth cumulant of species 1 (c = 2 a2)", "1", "docs/theory.md"),
    ("c2", "hcs", "c2", "fourth cumulant of species 2 (c = 2 a2)", "1", "docs/theory.md"),
    ("a3_1", "hcs", "a3_1", "Sonine coefficient a3 of species 1 (0 for hcs_order < 2)", "1", "docs/theory.md §14"),
    ("a3_2", "hcs", "a3_2", "Sonine coefficient a3 of species 2 (0 for hcs_order < 2)", "1", "docs/theory.md §14"),
    ("a4_1", "hcs", "a4_1", "Sonine coefficient a4 of species 1 (0 for hcs_order < 3)", "1", "docs/theory.md §14"),
    ("a4_2", "hcs", "a4_2", "Sonine coefficient a4 of species 2 (0 for hcs_order < 3)", "1", "docs/theory.md §14"),
    ("a5_1", "hcs", "a5_1", "Sonine coefficient a5 of species 1 (0 for hcs_order < 4)", "1", "docs/theory.md §14"),
    ("a5_2", "hcs", "a5_2", "Sonine coefficient a5 of species 2 (0 for hcs_order < 4)", "1", "docs/theory.md §14"),
    ("D_star", "transport", "D_star", "reduced mutual diffusion coefficient", "1", "GMD06 (2.8)-(2.9)"),
    ("Dp_star", "transport", "Dp_star", "reduced pressure diffusion coefficient", "1", "GMD06 (2.8), (2.10)"),
    ("Dprime_star", "transport", "Dprime_star", "reduced thermal diffusion coefficient", "1",
     "GMD06 (2.8), (2.11)"),
    ("Dpp_star", "reduced", "Dpp_star", "reduced Dufour-like coefficient nu0 T D''/(n v0^2)", "1", "GMD06 (5.12)"),
    ("L_star", "reduced", "L_star", "reduced coefficient nu0 L / v0^2", "1", "GMD06 (5.12)"),
    ("lambda_star", "reduced", "lambda_star", "reduced coefficient nu0 lambda/(n v0^2)", "1", "GMD06 (5.12)"),
    ("eta_star", "reduced", "eta_star", "reduced shear viscosity nu0 eta/(rho v0^2)", "1", "GMD06 (5.11)"),
    ("kappa_T", "reduced", "kappa_T", "Dufour coefficient (thermal-diffusion factor)", "1", "GMD06 (2.19)"),
    ("Lp_star", "reduced", "Lp_star", "reduced L_p = -(2/(d+2)) (m1+m2) nu0 L_p / T", "1",
     "GMD06 Fig. 6 (erratum E4)"),
    ("D", "dimensional", "D", "mutual diffusion coefficient", _U_D, "GMD06 (2.1), (2.8)"),
    ("Dp", "dimensional", "Dp", "pressure diffusion coefficient", _U_DP, "GMD06 (2.1), (2.8)"),
    ("Dprime", "dimensional", "Dprime", "thermal diffusion coefficient", _U_DP, "GMD06 (2.1), (2.8)"),
    ("Dpp", "dimensional", "Dpp", "heat-flux coefficient of grad x1 (q = -T^2 D'' grad x1 - ...)",
     "1 / (sqrt(m2 T) sigma2^(d-1))", "GMD06 (2.2), (2.12)"),
    ("L", "dimensional", "L", "heat-flux coefficient of grad p", _U_DP, "GMD06 (2.2), (2.13)"),
    ("lambda", "dimensional", "lam", "heat-flux coefficient of grad T", _U_D, "GMD06 (2.2), (2.14)"),
    ("eta", "dimensional", "eta", "shear viscosity", "sqrt(m2 T) / sigma2^(d-1)", "GMD06 (A22)-(A26)"),
    ("kappa", "dimensional", "kappa", "thermal conductivity", _U_D, "GMD06 (2.18)"),
    ("L_p", "dimensional", "L_p", "heat-flow coefficient of grad p", _U_DP, "GMD06 (2.20)"),
    ("kappa_bar", "dimensional", "kappa_bar",
     "kappa + n L_p: coefficient of grad T when J_q is written with grad T, grad n, j1", _U_D, "GMD06 (2.21)-(2.22)"),
    ("P", "analyses", "P", "Onsager violation P (first Sonine)", "1", "GMD06 (4.13)"),
    ("Q", "analyses", "Q", "Onsager violation Q", "1", "GMD06 (4.14)"),
    ("R", "analyses", "R", "Onsager violation R (first Sonine; corrected (4.15), erratum E7)", "1", "GMD06 (4.15)"),
    ("P_full", "analyses", "P_full", "violation of L_1q = L_q1 with the second-Sonine D''", "1", "GMD06 (4.10)"),
    ("R_full", "analyses", "R_full",
     "violation of C_p' = 0 with the second-Sonine heat flux, 2(m1+m2)nu0 C_p'/((d+2)T)", "1",
     "GMD06 (4.9), (4.12)"),
    ("k_perp_c", "analyses", "k_perp_c", "critical wave number of the shear modes (units 1/l_H)", "1",
     "GMD06 (5.25)"),
    ("k_par_c", "analyses", "k_par_c", "largest wave number of a growing longitudinal mode (units 1/l_H)", "1",
     "GMD06 Sec. V"),
    ("dzeta_dx1", "hcs", "dzeta", "(d zeta*/d x1) at constant p, T", "1", "implicit differentiation of (A2)"),
    ("dgamma_dx1", "hcs", "dgamma", "(d gamma/d x1) at constant p, T", "1", "implicit differentiation of (A2)"),
)

OUTPUTS = tuple(row[0] for row in OUTPUT_TABLE)
"""Output columns, in order (the status is returned separately as an integer bitmask)."""
OUTPUT_META: dict = {row[0]: row[3:] for row in OUTPUT_TABLE}
"""``name -> (long name, units, reference)``."""

_N_OUT = len(OUTPUTS)
_RECORDS = {"hcs": HCSState, "transport": Transport, "reduced": Reduced, "dimensional": Dimensional,
            "analyses": Analyses}
_ARGS = ("hcs", "transport", "reduced", "dimensional", "analyses")


def _fill(out, hcs, transport, reduced, dimensional, analyses):
    """Copy the outputs from the stage records into ``out`` (compiled: see :func:`_fill_impl`)."""
    for k, (_name, record, field, *_) in enumerate(OUTPUT_TABLE):
        out[k] = getattr(locals()[record], field)


def _fill_source() -> str:
    """Source of the compiled :func:`_fill`: one store per row of :data:`OUTPUT_TABLE`."""
    for name, record, field, *_ in OUTPUT_TABLE:
        if record not in _RECORDS or field not in _RECORDS[record]._fields:
            raise ValueError(f"output {name!r}: record {record!r} has no field {field!r}")
    body = "".join(f"    out[{k}] = {record}.{field}  # {name}\n"
                   for k, (name, record, field, *_) in enumerate(OUTPUT_TABLE))
    return f"def _fill_impl(out, {', '.join(_ARGS)}):\n{body}"


_namespace: dict = {}
exec(_fill_source(), _namespace)  # noqa: S102 - generated from OUTPUT_TABLE only


@overload(_fill)
def _fill_overload(out, hcs, transport, reduced, dimensional, analyses):
    return _namespace["_fill_impl"]


_JIT = dict(cache=True, error_model="numpy", fastmath={"contract", "arcp", "reassoc", "nsz"})


@stage
def _finish(m, u, h, t, status, d, out):
    """The derived stages after the transport record; fill ``out``; return the status."""
    red, s_red = reduced_stage(m, h, t, d)
    dim = dimensional_stage(m, u, t, red, d)
    an, s_an = analyses_stage(m, h, t, red, d)
    status |= s_red | s_an
    _fill(out, h, t, red, dim, an)
    for k in range(_N_OUT):
        if not math.isfinite(out[k]):
            status |= st.NONFINITE
            break
    return status


@stage
def _unsolved(out, status):
    for k in range(_N_OUT):
        out[k] = math.nan
    return status


@numba.njit(**_JIT)
def _point(inp, d, sonine, hcs_order, closure, equip, cf, ws, out):
    """Evaluate one state point (any approximation): chain the stages, fill ``out``, return
    the status bitmask."""
    m = mixture(inp[0], inp[1], inp[2], inp[3], inp[4], inp[5], d)
    u = Units(inp[6], inp[7], inp[8], inp[9])
    h, status = hcs_stage(m, d, hcs_order, closure, equip)
    if status & st.GAMMA_UNSOLVED:
        return _unsolved(out, status)
    t, s_tr = transport_stage(m, h, d, sonine, hcs_order, closure, cf, ws)
    return _finish(m, u, h, t, status | s_tr, d, out)


@numba.njit(**_JIT)
def _point_gmd06(inp, d, hcs_order, equip, out):
    """:func:`_point` for the GMD06 scheme with GMD06's HCS (the default): the same stages
    without the Sonine solver, compiled separately so that the default path does not pay for
    compiling the general solver."""
    g0, ok0 = maxwellian_start(mixture(inp[0], inp[1], inp[2], inp[3], inp[4], inp[5], d), d, hcs_order, equip)
    return _point_gmd06_from_root(inp, d, hcs_order, equip, g0, ok0, out)


@numba.njit(**_JIT)
def _point_gmd06_from_root(inp, d, hcs_order, equip, g0, ok0, out):
    """:func:`_point_gmd06` with the Maxwellian root ``(g0, ok0)`` already computed
    (:func:`~granmix.theory.kernel.gmd06_hcs_from_root`)."""
    m = mixture(inp[0], inp[1], inp[2], inp[3], inp[4], inp[5], d)
    u = Units(inp[6], inp[7], inp[8], inp[9])
    h, status = gmd06_hcs_from_root(m, d, hcs_order, equip, g0, ok0)
    if status & st.GAMMA_UNSOLVED:
        return _unsolved(out, status)
    status |= hcs_flags(h, d, hcs_order)
    _, t, s_tr = gmd06_transport(m, h, d)
    return _finish(m, u, h, t, status | s_tr, d, out)


@numba.njit(**_JIT)
def _stages_point(inp, d, sonine, hcs_order, closure, equip, cf, ws, g0, ok0, given):
    """The records of every stage of one point (the chain of :func:`_point`, plus the GMD06
    scheme's intermediates), for :func:`stages`; with ``given``, from the Maxwellian root
    ``(g0, ok0)`` (the batch loop's, :func:`stages`)."""
    m = mixture(inp[0], inp[1], inp[2], inp[3], inp[4], inp[5], d)
    u = Units(inp[6], inp[7], inp[8], inp[9])
    if not given:
        g0, ok0 = maxwellian_start(m, d, min(hcs_order, 1), equip)
    h, status = hcs_stage_from_root(m, d, hcs_order, closure, equip, g0, ok0)
    details, t, s_tr = gmd06_transport(m, h, d)  # the intermediates and their record from one evaluation
    if not uses_gmd06_closed_forms(sonine, hcs_order, closure):
        t, s_tr = transport_stage(m, h, d, sonine, hcs_order, closure, cf, ws)
    red, s_red = reduced_stage(m, h, t, d)
    dim = dimensional_stage(m, u, t, red, d)
    an, s_an = analyses_stage(m, h, t, red, d)
    if not status & st.GAMMA_UNSOLVED:
        status |= s_tr | s_red | s_an
    return m, u, h, details, t, red, dim, an, status


_JIT_BATCH = dict(_JIT, nogil=True)  # the batch loops release the GIL: chunks run on threads (run_batch)


@stage
def _load_point(columns, valid, i, inp, out, status):
    """Point ``i`` of a batch: its inputs into ``inp`` and True if it is valid; else NaN
    outputs, status ``invalid_input`` and False."""
    if not valid[i]:
        for k in range(_N_OUT):
            out[i, k] = math.nan
        status[i] = st.INVALID_INPUT
        return False
    for k in range(10):
        inp[k] = columns[k][i]
    return True


@numba.njit(**_JIT_BATCH)
def evaluate_batch(columns, valid, d, sonine, hcs_order, closure, equip, cf, ws, out, status):
    """Evaluate every point whose ``valid`` flag is set (any approximation).

    ``columns`` is a tuple of the 10 input arrays (1-D, length N, in the order of
    :data:`INPUTS`); ``out`` has shape (N, len(OUTPUTS)); ``d, sonine, hcs_order, closure,
    equip`` are :meth:`granmix.models.Approximation.kernel_args`; ``cf, ws`` the closed-form
    table and the work arrays of the Sonine solver (:func:`solver_arrays`).
    """
    inp = np.empty(10)
    for i in range(valid.shape[0]):
        if _load_point(columns, valid, i, inp, out, status):
            status[i] = _point(inp, d, sonine, hcs_order, closure, equip, cf, ws, out[i])


@numba.njit(**_JIT_BATCH)
def evaluate_batch_gmd06(columns, valid, d, hcs_order, equip, out, status):
    """:func:`evaluate_batch` for the GMD06 scheme with GMD06's HCS (``hcs_order`` 0 or 1).

    The points go in blocks of ``ROOT_BLOCK``: the Maxwellian roots of a block first, all at
    once in vector instructions (:func:`~granmix.theory.kernel.maxwellian_root_block`, the
    same bits for a point wherever it is in the batch), then the rest of the chain point by
    point.  :func:`point_gmd06` runs this loop for a batch of one point."""
    n = valid.shape[0]
    inp = np.empty(10)
    lanes = np.empty((ROOT_LANE_ROWS, min(n, ROOT_BLOCK)))
    steptol = maxwellian_root_steptol(hcs_order)
    for start in range(0, n, ROOT_BLOCK):
        stop = min(n, start + ROOT_BLOCK)
        if not equip:
            maxwellian_root_block(columns, valid, start, stop, d, steptol, lanes)
        for i in range(start, stop):
            if not _load_point(columns, valid, i, inp, out, status):
                continue
            g0, ok0 = 1.0, True  # not used at equipartition
            if not equip:
                g0, ok0 = lanes[12, i - start], lanes[13, i - start] != 0.0
            status[i] = _point_gmd06_from_root(inp, d, hcs_order, equip, g0, ok0, out[i])


THREADS_ENV = "GRANMIX_NUM_THREADS"
"""Environment variable with the default number of threads of a batch evaluation."""

_MIN_CHUNK = 2048  # points per chunk at least: below that the thread hand-off costs more than it saves
_CHUNKS_PER_THREAD = 4  # several chunks per thread balance points of unequal cost (Newton fallbacks)


def available_cores() -> int:
    """The number of cores this process may run on (its CPU affinity where the OS reports it)."""
    try:
        return len(os.sched_getaffinity(0))
    except (AttributeError, OSError):  # pragma: no cover - not Linux
        return os.cpu_count() or 1


def resolve_threads(threads=None) -> int:
    """The number of threads of a batch evaluation: ``threads`` if given, else the environment
    variable :data:`THREADS_ENV` (``GRANMIX_NUM_THREADS``) if set, else every available core.

    >>> resolve_threads(1)
    1
    >>> resolve_threads(0)
    Traceback (most recent call last):
    ...
    ValueError: invalid threads=0: must be an integer in [1, inf)
    """
    from .inputs import check_int

    if threads is None:
        env = os.environ.get(THREADS_ENV, "").strip()
        if not env:
            return available_cores()
        try:
            threads = int(env)
        except ValueError:
            raise ValueError(f"invalid {THREADS_ENV}={env!r}: must be an integer in [1, inf)") from None
        if threads < 1:
            raise ValueError(f"invalid {THREADS_ENV}={env!r}: must be an integer in [1, inf)")
        return threads
    return check_int("threads", threads, 1)


def chunk_bounds(n: int, threads: int) -> list:
    """``[(start, stop), ...]``: contiguous chunks covering ``range(n)`` for ``threads`` threads
    (one chunk if ``threads == 1`` or ``n`` is small)."""
    if threads <= 1 or n < 2 * _MIN_CHUNK:
        return [(0, n)]
    count = min(threads * _CHUNKS_PER_THREAD, n // _MIN_CHUNK)
    edges = [round(k * n / count) for k in range(count + 1)]
    return list(zip(edges[:-1], edges[1:]))


_EXECUTORS: dict = {}
_EXECUTOR_LOCK = threading.Lock()


def _executor(threads: int) -> ThreadPoolExecutor:
    """A shared pool of ``threads`` worker threads (created once per size)."""
    with _EXECUTOR_LOCK:
        ex = _EXECUTORS.get(threads)
        if ex is None:
            ex = _EXECUTORS[threads] = ThreadPoolExecutor(threads, thread_name_prefix="granmix")
        return ex


def run_batch(approx, columns, valid, out, status, threads=1):
    """Evaluate a batch in the approximation ``approx`` with the right compiled kernel
    (:func:`evaluate_batch_gmd06` for the default GMD06 model, else :func:`evaluate_batch`).

    With ``threads > 1`` the batch is cut into contiguous chunks that run concurrently on a
    pool of threads (the compiled loops release the GIL); every point is computed by the same
    code from its own inputs only, so the result does not depend on ``threads`` (bit for bit).
    Each chunk of the Sonine solver gets its own work arrays.
    """
    d, sonine, hcs_order, closure, equip = approx.kernel_args()
    n = valid.shape[0]
    nthreads = resolve_threads(threads)
    chunks = chunk_bounds(n, nthreads)
    if not approx.uses_sonine_solver:
        def work(bounds):
            a, b = bounds
            evaluate_batch_gmd06(tuple(c[a:b] for c in columns), valid[a:b], d, hcs_order, equip, out[a:b],
                                 status[a:b])
    else:
        def work(bounds):
            a, b = bounds
            cf, ws = solver_arrays(approx)  # the table is cached; fresh work arrays for each chunk
            evaluate_batch(tuple(c[a:b] for c in columns), valid[a:b], d, sonine, hcs_order, closure, equip, cf,
                           ws, out[a:b], status[a:b])
    if len(chunks) == 1:
        work(chunks[0])
        return
    for f in [_executor(min(nthreads, len(chunks))).submit(work, c) for c in chunks]:
        f.result()


def solver_arrays(approx):
    """``(cf, ws)`` for :func:`evaluate_batch`: the closed-form table and the work arrays of
    the Sonine solver at the orders of ``approx`` (small dummies when the GMD06 closed forms
    are used, so that the compiled signature is always the same)."""
    from .theory.sonine.closed_forms import dense_table
    from .theory.sonine.transport import make_workspace

    nc, m = approx.solver_orders() if approx.uses_sonine_solver else (1, 0)
    return dense_table(approx.dimension, nc, m), make_workspace(nc, m)


def stages(mass_ratio, size_ratio, x1, alpha11=None, alpha22=None, alpha12=None, *, alpha=None, m2=1.0,
           sigma2=1.0, n=1.0, T=1.0, model=None, **options) -> dict:
    """Every intermediate record of one state point, as computed by the compiled kernel.

    Arguments as :func:`granmix.evaluate` (scalars only; invalid inputs raise).  Returns a dict
    ``stage name -> {field: value}`` for the stages ``mixture``, ``units``, ``hcs``,
    ``collision``, ``mass_flux``, ``heat_flux``, ``viscosity`` (the GMD06 scheme's
    intermediates), ``transport``, ``reduced``, ``dimensional``, ``analyses``, plus
    ``status`` (bitmask), ``status_text`` and ``model`` (its name).

    Examples
    --------
    >>> s = stages(4.0, 1.0, 0.2, alpha=0.9)
    >>> sorted(s["transport"])[:3]
    ['D_star', 'Dp_star', 'Dpp_k']
    >>> s["status_text"], s["model"]
    ('ok', 'GMD06, cumulant-HCS, d=3')
    """
    from .inputs import resolve_restitution, validate_scalar
    from .models import Approximation

    approx = Approximation.resolve(model, **options)
    alphas, names = resolve_restitution(alpha, alpha11, alpha22, alpha12)
    raw = dict(mass_ratio=mass_ratio, size_ratio=size_ratio, x1=x1, **alphas, m2=m2, sigma2=sigma2, n=n, T=T)
    inp = np.array([validate_scalar(names.get(k, k), raw[k], spec_name=k) for k in INPUT_NAMES])
    d, _, hcs_order, _, equip = approx.kernel_args()
    g0, ok0, given = 1.0, True, False
    if not (approx.uses_sonine_solver or equip):  # the root as the batch loop computes it (the same function)
        lanes = np.empty((ROOT_LANE_ROWS, 1))
        maxwellian_root_block(tuple(inp[k:k + 1].copy() for k in range(10)), np.ones(1, dtype=bool), 0, 1, d,
                              maxwellian_root_steptol(hcs_order), lanes)
        g0, ok0, given = float(lanes[12, 0]), bool(lanes[13, 0] != 0.0), True
    m, u, h, details, t, red, dim, an, code = _stages_point(inp, *approx.kernel_args(), *solver_arrays(approx),
                                                            g0, ok0, given)
    out = {"mixture": m._asdict(), "units": u._asdict(), "hcs": h._asdict()}
    out.update({k: v._asdict() for k, v in details._asdict().items()})
    out.update(transport=t._asdict(), reduced=red._asdict(), dimensional=dim._asdict(), analyses=an._asdict())
    out.update(status=int(code), status_text=st.describe(int(code)), model=approx.name)
    return out


# ---------------------------------------------------------------------------------------
# one state point from scalars: granmix.point and numba callers (point_function)
# ---------------------------------------------------------------------------------------

POINT_OUTPUTS = ("status",) + OUTPUTS
"""Order of the array returned by the compiled point functions: the status bitmask (as a
float, exact) followed by :data:`OUTPUTS` (the order of :data:`granmix.OUTPUT_NAMES`)."""


def _bounds(attr):
    from .inputs import INPUT_SPECS

    return np.array([getattr(INPUT_SPECS[k], attr) for k in INPUTS], dtype=float)


_LOWER = _bounds("lower")
_UPPER = _bounds("upper")
_LOWER_OPEN = _bounds("lower_open")
_UPPER_OPEN = _bounds("upper_open")


@stage
def _inputs_valid(inp):
    """Every input finite and inside its range (:data:`granmix.inputs.INPUT_SPECS`)."""
    for k in range(10):
        v = inp[k]
        if not math.isfinite(v):
            return False
        if v < _LOWER[k] or (_LOWER_OPEN[k] != 0.0 and v == _LOWER[k]):
            return False
        if v > _UPPER[k] or (_UPPER_OPEN[k] != 0.0 and v == _UPPER[k]):
            return False
    return True


@stage
def _point_inputs(mass_ratio, size_ratio, x1, alpha11, alpha22, alpha12, m2, sigma2, n, T):
    """The scalars of a point call as the input vector of :func:`_point` (``INPUT_NAMES`` order)."""
    inp = np.empty(10)
    inp[0] = mass_ratio
    inp[1] = size_ratio
    inp[2] = x1
    inp[3] = alpha11
    inp[4] = alpha22
    inp[5] = alpha12
    inp[6] = m2
    inp[7] = sigma2
    inp[8] = n
    inp[9] = T
    return inp


@stage
def _point_result(code, out):
    """``[status, outputs...]`` (:data:`POINT_OUTPUTS`) of a point call."""
    res = np.empty(_N_OUT + 1)
    res[0] = code
    for k in range(_N_OUT):
        res[k + 1] = out[k]
    return res


@stage
def _invalid_point(out):
    for k in range(_N_OUT):
        out[k] = math.nan
    return st.INVALID_INPUT


@numba.njit(**_JIT_BATCH)
def point_gmd06(mass_ratio, size_ratio, x1, alpha11, alpha22, alpha12, m2, sigma2, n, T, d, hcs_order, equip):
    """One state point of the GMD06 scheme with GMD06's HCS from scalars: a new array in the
    order of :data:`POINT_OUTPUTS` (``[status, outputs...]``).  Invalid inputs give NaN outputs
    and status ``invalid_input`` (never an exception).  It runs :func:`evaluate_batch_gmd06` on
    a batch of one point: the code of a batch, so it equals a batch bit for bit where both run
    the same compiled loop (:func:`granmix.point`); :func:`point_gmd06_direct` is the faster
    call for compiled callers."""
    inp = _point_inputs(mass_ratio, size_ratio, x1, alpha11, alpha22, alpha12, m2, sigma2, n, T)
    columns = (inp[0:1], inp[1:2], inp[2:3], inp[3:4], inp[4:5], inp[5:6], inp[6:7], inp[7:8], inp[8:9], inp[9:10])
    valid = np.empty(1, np.bool_)
    valid[0] = _inputs_valid(inp)
    out = np.empty((1, _N_OUT))
    status = np.empty(1, np.int64)
    evaluate_batch_gmd06(columns, valid, d, hcs_order, equip, out, status)
    return _point_result(status[0], out[0])


@numba.njit(**_JIT_BATCH)
def point_gmd06_direct(mass_ratio, size_ratio, x1, alpha11, alpha22, alpha12, m2, sigma2, n, T, d, hcs_order,
                       equip):
    """:func:`point_gmd06` by the chain of one point (:func:`_point_gmd06`) instead of a batch of
    one: about 0.2 µs less per call from compiled code (:func:`point_function`), equal to a
    batch to rounding (the same stages compiled into another function; fast-math code may
    round differently in the last bits, which outputs that are small differences of large
    terms amplify)."""
    inp = _point_inputs(mass_ratio, size_ratio, x1, alpha11, alpha22, alpha12, m2, sigma2, n, T)
    out = np.empty(_N_OUT)
    if _inputs_valid(inp):
        code = _point_gmd06(inp, d, hcs_order, equip, out)
    else:
        code = _invalid_point(out)
    return _point_result(code, out)


@numba.njit(**_JIT_BATCH)
def point_general(mass_ratio, size_ratio, x1, alpha11, alpha22, alpha12, m2, sigma2, n, T, d, sonine, hcs_order,
                  closure, equip, cf, ws):
    """:func:`point_gmd06` for any approximation (the Sonine solver with the table ``cf`` and
    the work arrays ``ws`` of :func:`solver_arrays`; ``ws`` is overwritten)."""
    inp = _point_inputs(mass_ratio, size_ratio, x1, alpha11, alpha22, alpha12, m2, sigma2, n, T)
    out = np.empty(_N_OUT)
    if _inputs_valid(inp):
        code = _point(inp, d, sonine, hcs_order, closure, equip, cf, ws, out)
    else:
        code = _invalid_point(out)
    return _point_result(code, out)


_POINT_FUNCTIONS: dict = {}


def point_function(model=None, **options):
    r"""The compiled point function of an approximation, for numba code (``@numba.njit``).

    Returns ``f(mass_ratio, size_ratio, x1, alpha11, alpha22, alpha12, m2, sigma2, n, T)``, a
    numba-compiled function of 10 floats (the inputs of :data:`INPUTS`, units as in
    :func:`granmix.evaluate`) that returns a new float64 array in the order of
    :data:`POINT_OUTPUTS`: ``out[0]`` is the status bitmask (``int(out[0])``; 0 = ok, see
    :mod:`granmix.status`), ``out[1:]`` the outputs of :data:`OUTPUTS`.  It can be called
    from Python too, but is meant to be called inside the user's own compiled loop (a CFD
    closure), without Python overhead.  Invalid inputs give NaN and status ``invalid_input``.

    Parameters
    ----------
    model, **options
        The approximation, as in :func:`granmix.evaluate` (``model=``, ``dimension=``,
        ``cumulants=``, ``hcs_order=``, ``equipartition=``, ...).

    Notes
    -----
    Only the approximations that use GMD06's closed forms (``sonine_order=None`` with
    ``hcs_order`` 0 or 1: the default, ``"GMD06-Maxwellian"``, ``d = 2`` or 3, equipartition
    or not) have a compiled point function; the Sonine solver needs work arrays per caller
    and raises :class:`NotImplementedError` here (:func:`granmix.point` and
    :func:`granmix.evaluate` serve every approximation).

    The function evaluates the chain of one point (:func:`point_gmd06_direct`), which agrees
    with :func:`granmix.evaluate` and :func:`granmix.point` (which run the batch loop) to
    rounding: the batch loop computes the Maxwellian temperature ratios of 32 points at once
    and the chain is compiled into another function, whose fast-math code may round
    differently in the last bits; outputs that are small differences of large terms (``R``,
    ``Q``, ``kappa_T`` near a sign change) amplify that.

    Examples
    --------
    >>> import numba
    >>> f = point_function()                     # the default model (GMD06, cumulant HCS, d = 3)
    >>> @numba.njit
    ... def mean_gamma(mu, x1):
    ...     s = 0.0
    ...     for k in range(mu.shape[0]):
    ...         s += f(mu[k], 1.0, x1, 0.9, 0.9, 0.9, 1.0, 1.0, 1.0, 1.0)[1]   # out[1] is gamma
    ...     return s / mu.shape[0]
    >>> POINT_OUTPUTS[1]
    'gamma'
    >>> round(mean_gamma(np.array([4.0, 4.0]), 0.2), 6) == round(float(point_gmd06(
    ...     4.0, 1.0, 0.2, 0.9, 0.9, 0.9, 1.0, 1.0, 1.0, 1.0, 3.0, 1, False)[1]), 6)
    True
    """
    from .models import Approximation

    approx = Approximation.resolve(model, **options)
    if approx.uses_sonine_solver:
        raise NotImplementedError(f"point_function: no compiled point function for {approx.name!r} yet "
                                  "(the Sonine solver); use granmix.point or granmix.evaluate")
    f = _POINT_FUNCTIONS.get(approx)
    if f is None:
        d, _, hcs_order, _, equip = approx.kernel_args()

        @numba.njit(**dict(_JIT_BATCH, cache=False))  # a closure over the model; its callee is cached
        def f(mass_ratio, size_ratio, x1, alpha11, alpha22, alpha12, m2, sigma2, n, T):
            return point_gmd06_direct(mass_ratio, size_ratio, x1, alpha11, alpha22, alpha12, m2, sigma2, n, T, d,
                                      hcs_order, equip)

        f.__doc__ = (f"Compiled point function of {approx.name}: 10 floats (granmix.kernel.INPUTS) -> "
                     "array in the order of granmix.kernel.POINT_OUTPUTS (status, outputs).")
        _POINT_FUNCTIONS[approx] = f
    return f
