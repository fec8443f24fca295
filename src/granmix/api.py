r"""Labelled, broadcasting evaluation of the whole theory: :func:`evaluate`.

>>> import granmix
>>> r = granmix.evaluate(mass_ratio=4, size_ratio=1, x1=0.2, alpha=0.9, cumulants=False)
>>> round(float(r["gamma"]), 6), str(r["status_text"].values)
(1.159307, 'ok')
"""

from __future__ import annotations

import math
import threading

import numpy as np
import xarray as xr

import dataclasses

from . import inputs
from . import status as st
from .analyses import truncation
from .inputs import INPUT_SPECS, State, check_bool
from .models import Approximation
from . import kernel as _kernel

__all__ = ["evaluate", "point", "fluxes", "onsager_coefficients", "State", "Approximation", "OUTPUT_NAMES",
           "INPUT_NAMES", "OUTPUT_META"]

INPUT_NAMES = inputs.INPUT_NAMES
OUTPUT_NAMES = ("status",) + _kernel.OUTPUTS

OUTPUT_META = _kernel.OUTPUT_META
"""``name -> (long name, units, reference)`` of every output."""


def evaluate(
    mass_ratio,
    size_ratio,
    x1,
    alpha11=None,
    alpha22=None,
    alpha12=None,
    *,
    alpha=None,
    m2=1.0,
    sigma2=1.0,
    n=1.0,
    T=1.0,
    model=None,
    dimension=None,
    sonine_order=None,
    hcs_order=None,
    hcs_closure=None,
    cumulants=None,
    equipartition=None,
    errors: str = "flag",
    truncation_error: bool = False,
    threads=None,
) -> xr.Dataset:
    r"""Temperature ratio, cooling rate and every Navier–Stokes transport coefficient.

    Inputs broadcast against each other like NumPy arrays (or by dimension name if they
    are :class:`xarray.DataArray`).  The result is an :class:`xarray.Dataset` indexable by
    the output names (``r["eta"]``), with units and equation references in the attributes.
    Dask-backed :class:`xarray.DataArray` inputs give a lazy result, chunked like the inputs
    (``docs/performance.md``).

    Parameters
    ----------
    mass_ratio : array_like
        :math:`\mu = m_1/m_2`, dimensionless, > 0.
    size_ratio : array_like
        :math:`\omega = \sigma_1/\sigma_2`, dimensionless, > 0.
    x1 : array_like
        Mole fraction :math:`n_1/n`, dimensionless, in (0, 1).
    alpha11, alpha22, alpha12 : array_like, optional
        Coefficients of normal restitution, dimensionless, in (0, 1].
    alpha : array_like, optional
        Common value of the three restitution coefficients (instead of the three above).
    m2, sigma2, n, T : array_like, optional
        Mass and diameter of species 2, total number density and temperature (units with
        :math:`k_B = 1`, any consistent system; default 1) for the dimensional outputs.
    model : Approximation or str, optional
        The approximation (:class:`granmix.models.Approximation`) or the name of a preset of
        :data:`granmix.models.MODELS` (``"GMD06"``, ``"GMD06-Maxwellian"``).  Default: the
        GMD06 scheme with the cumulant HCS, ``d = 3``.  Recorded in the result's ``attrs``.
    dimension : {3, 2}, optional
        Spheres (default) or disks.
    sonine_order : None or int, optional
        ``None`` (default): the GMD06 scheme (first Sonine for mass flux and viscosity, second
        for heat).  ``N`` (1 to 40): the consistent ``N``-th Sonine approximation of every
        flux (``docs/theory.md`` §13; in the elastic limit Chapman & Cowling's ``[D12]_N``,
        ``[eta]_N``, ``[lambda]_{N-1}``, ``[k_T]_{N-1}``); ``N >= 2`` is needed for the heat flux.
    hcs_order : int, optional
        ``1`` (default): HCS cumulants :math:`c_i` (GMD06); ``0``: Maxwellian HCS; ``K`` (2 to
        4): Sonine coefficients :math:`a_2 \dots a_{K+1}` per species (``docs/theory.md`` §14),
        output as ``c_i = 2 a_2``, ``a3_i``, ``a4_i``, ``a5_i`` (0 above the order).
    hcs_closure : {None, "linear", "quadratic", "full"}, optional
        Closure of the HCS moment equations (default: ``"linear"`` for ``hcs_order <= 1``, as
        in GMD06; :data:`granmix.models.HCS_CLOSURE_DEFAULT` above).
    cumulants : bool, optional
        Alias of ``hcs_order``: ``True`` = 1, ``False`` = 0 (strictly a bool).
    equipartition : bool, optional
        Force :math:`\gamma = 1` (default ``False``).
    errors : {"flag", "raise"}
        Error policy for invalid inputs, the same for scalars and arrays.  ``"flag"``
        (default): invalid points get NaN outputs and status ``invalid_input``, the rest is
        computed.  ``"raise"``: :class:`ValueError` naming the first invalid parameter, its
        value (and index, for arrays) and its valid range.  (With dask-backed inputs the
        check runs when the result is computed, and the index is within the chunk.)
    truncation_error : bool
        With ``sonine_order=N >= 2``: also evaluate order ``N - 1`` and add, for every
        transport coefficient ``X`` (:data:`granmix.analyses.truncation.ESTIMATED`), the
        estimate ``X_truncation`` = :math:`|X_N - X_{N-1}|` (same units; NaN for the heat-flux
        coefficients at ``N = 2``), and the status flag ``sonine_unconverged`` where D, eta,
        lambda or kappa change by more than 1 %.  Costs about twice the evaluation.
    threads : int, optional
        Number of threads of the compiled batch loop (the result is the same bit for bit
        for any number).  Default: the environment variable ``GRANMIX_NUM_THREADS`` if set,
        else every core the process may use; with dask-backed inputs the default is 1 per
        chunk (dask runs the chunks in parallel).

    Returns
    -------
    xarray.Dataset
        Variables ``status`` (bitmask, see :mod:`granmix.status`), ``status_text`` and the
        outputs listed in :data:`OUTPUT_NAMES`.  Points with invalid inputs or no solution
        are NaN; points where the Sonine approximation breaks down are flagged.

    Raises
    ------
    ValueError
        With ``errors="raise"``, if an input is out of range; always, if the restitution
        coefficients are given inconsistently (``alpha`` together with ``alpha11``, ...) or an
        approximation argument is invalid.

    Examples
    --------
    >>> r = evaluate(mass_ratio=[0.5, 4.0], size_ratio=1, x1=0.2, alpha=0.9, cumulants=False)
    >>> r["gamma"].shape
    (2,)
    >>> [str(s) for s in r["status_text"].values]
    ['ok', 'ok']
    """
    approx = Approximation.resolve(model, dimension=dimension, sonine_order=sonine_order, hcs_order=hcs_order,
                                   hcs_closure=hcs_closure, cumulants=cumulants, equipartition=equipartition)
    if check_bool("truncation_error", truncation_error) and (approx.sonine_order or 0) < 2:
        raise ValueError(f"truncation_error=True needs sonine_order >= 2 (got sonine_order={approx.sonine_order!r};"
                         " the estimate is the change from order N - 1)")
    alphas, names = inputs.resolve_restitution(alpha, alpha11, alpha22, alpha12)
    raw = dict(mass_ratio=mass_ratio, size_ratio=size_ratio, x1=x1, **alphas, m2=m2, sigma2=sigma2, n=n, T=T)
    inputs.check_error_policy(errors)
    if threads is not None:
        threads = _kernel.resolve_threads(threads)
    if any(_is_dask(v) for v in raw.values()):
        return _evaluate_dask(approx, raw, names, errors, threads, truncation_error)
    batch = inputs.prepare(raw, names, errors)
    dims, coords, shape = batch.dims, batch.coords, batch.shape
    out, code = _run(approx, batch, threads)
    extra = _truncation_errors(approx, batch, threads, out, code) if truncation_error else {}

    data_vars = {}
    code_arr = code.reshape(shape)
    data_vars["status"] = (dims, code_arr, st.flag_attrs())
    # an object array of str: as a Variable built directly, xarray does not convert it (element by element
    # through pandas, about 0.1 s per million points) into the same object array
    data_vars["status_text"] = xr.Variable(dims, st.describe(code_arr), dict(_STATUS_TEXT_ATTRS), fastpath=True)
    for k, name in enumerate(_kernel.OUTPUTS):
        data_vars[name] = (dims, out[:, k].reshape(shape), _output_attrs(name, approx))
    for name, values in extra.items():
        data_vars[name] = (dims, values.reshape(shape), _truncation_attrs(name, approx))
    for name in INPUT_NAMES:
        data_vars["input_" + name] = (dims, batch.arrays[name], _input_attrs(name))
    return xr.Dataset(data_vars, coords=coords, attrs=_result_attrs(approx))


_STATUS_TEXT_ATTRS = {"long_name": "status ('ok' or flag names)"}


def _output_attrs(name, approx):
    long_name, units, ref = OUTPUT_META[name]
    return {"long_name": long_name, "units": units, "reference": ref, "model": approx.name}


def _input_attrs(name):
    return {"long_name": f"input {name}", "valid_range": INPUT_SPECS[name].range_text()}


def _result_attrs(approx):
    attrs = approx.attrs()
    attrs["source"] = ("granmix: Garzó, Montanero & Dufty, Phys. Fluids 18, 083305 (2006) "
                       "and docs/theory.md")
    return attrs


def _run(approx, batch, threads):
    """``(out, code)``: the compiled kernel on a prepared batch (``out`` of shape (N, outputs))."""
    columns = batch.columns()
    npts = columns[0].shape[0]
    out = np.empty((npts, len(_kernel.OUTPUTS)), dtype=float)
    code = np.empty(npts, dtype=np.int64)
    _kernel.run_batch(approx, columns, np.ascontiguousarray(batch.valid).reshape(-1), out, code, threads=threads)
    return out, code


def _is_dask(value) -> bool:
    """``True`` for an :class:`xarray.DataArray` backed by a dask array."""
    return isinstance(value, xr.DataArray) and value.chunks is not None


def _evaluate_dask(approx, raw, names, errors, threads, truncation_error=False):
    """:func:`evaluate` on dask-backed inputs: a lazy Dataset, one kernel call per chunk
    (:func:`xarray.apply_ufunc` with ``dask="parallelized"``)."""
    arrays = xr.broadcast(*[v if isinstance(v, xr.DataArray) else xr.DataArray(v) for v in raw.values()])
    arrays = [a.astype(float) for a in arrays]
    nout = len(_kernel.OUTPUTS)
    per_chunk = 1 if threads is None else threads

    extra_names = [name + "_truncation" for name in truncation.ESTIMATED] if truncation_error else []

    def chunk(*cols):
        batch = inputs.prepare(dict(zip(INPUT_NAMES, cols)), names, errors)
        out, code = _run(approx, batch, per_chunk)
        extra = _truncation_errors(approx, batch, per_chunk, out, code) if truncation_error else {}
        return ((code.reshape(batch.shape),) + tuple(out[:, k].reshape(batch.shape) for k in range(nout))
                + tuple(extra[name].reshape(batch.shape) for name in extra_names))

    nres = nout + 1 + len(extra_names)
    results = xr.apply_ufunc(chunk, *arrays, dask="parallelized", output_core_dims=[()] * nres,
                             output_dtypes=[np.int64] + [float] * (nres - 1))
    status = results[0]
    data_vars = {"status": status.assign_attrs(st.flag_attrs())}
    data_vars["status_text"] = xr.apply_ufunc(st.describe, status, dask="parallelized",
                                              output_dtypes=[object]).assign_attrs(dict(_STATUS_TEXT_ATTRS))
    for k, name in enumerate(_kernel.OUTPUTS):
        data_vars[name] = results[k + 1].assign_attrs(_output_attrs(name, approx))
    for k, name in enumerate(extra_names):
        data_vars[name] = results[nout + 1 + k].assign_attrs(_truncation_attrs(name, approx))
    for name, arr in zip(INPUT_NAMES, arrays):
        data_vars["input_" + name] = arr.assign_attrs(_input_attrs(name))
    return xr.Dataset(data_vars, attrs=_result_attrs(approx))


_APPROXIMATIONS: dict = {}
_APPROX_KEYS = ("dimension", "sonine_order", "hcs_order", "hcs_closure", "cumulants", "equipartition")


def _approximation(model, options: dict):
    """``(Approximation, kernel args)`` of ``model``/``options``, cached (a point call must not
    pay for resolving the same model again); the key holds the types, so ``cumulants=1`` is
    rejected even after ``cumulants=True`` was cached."""
    try:
        key = (model, type(model), tuple((k, type(v), v) for k, v in options.items()))
        hash(key)
    except TypeError:
        key = None
    hit = _APPROXIMATIONS.get(key) if key is not None else None
    if hit is None:
        unknown = sorted(set(options) - set(_APPROX_KEYS))
        if unknown:
            raise TypeError(f"point() got unexpected keyword argument(s): {', '.join(unknown)}")
        approx = Approximation.resolve(model, **options)
        hit = (approx, approx.kernel_args())
        if key is not None and len(_APPROXIMATIONS) < 1024:
            _APPROXIMATIONS[key] = hit
    return hit


_SPECS = tuple(INPUT_SPECS[k] for k in INPUT_NAMES)
_WORKSPACES = threading.local()


def _number(value) -> float:
    """``float(value)`` for a number or numeric string, NaN for anything else (booleans too)."""
    t = type(value)
    if t is float:
        return value
    if t is int:
        return float(value)
    if isinstance(value, (bool, np.bool_)):
        return math.nan
    if np.ndim(value) != 0:
        raise ValueError(f"point() takes scalar inputs, got an array of shape {np.shape(value)} "
                         "(use granmix.evaluate for arrays)")
    try:
        return float(value)
    except (TypeError, ValueError):
        return math.nan


def _in_range(spec, v: float) -> bool:
    if not math.isfinite(v):
        return False
    if v < spec.lower or (spec.lower_open and v == spec.lower):
        return False
    return not (v > spec.upper or (spec.upper_open and v == spec.upper))


def point(mass_ratio, size_ratio, x1, alpha11=None, alpha22=None, alpha12=None, *, alpha=None, m2=1.0,
          sigma2=1.0, n=1.0, T=1.0, model=None, errors: str = "flag", **approximation) -> dict:
    r"""One state point, without arrays or labels: a plain ``dict`` output name -> value.

    The light single-state call for code that evaluates one state at a time (a CFD closure
    called per cell); the numbers are those of :func:`evaluate` (the same compiled kernel),
    at a small fraction of its per-call cost (benchmark: ``benchmarks/bench_evaluate.py``).

    Parameters
    ----------
    mass_ratio, size_ratio, x1, alpha11, alpha22, alpha12, alpha, m2, sigma2, n, T
        Scalars, as in :func:`evaluate` (same units and valid ranges).
    model, **approximation
        The approximation, as in :func:`evaluate`: ``model=`` or the options ``dimension``,
        ``sonine_order``, ``hcs_order``, ``hcs_closure``, ``cumulants``, ``equipartition``.
    errors : {"flag", "raise"}
        As in :func:`evaluate`, with the same messages: ``"flag"`` (default) gives NaN
        outputs and status ``invalid_input``; ``"raise"`` raises :class:`ValueError`
        naming the first invalid parameter.

    Returns
    -------
    dict
        ``"status"`` (int bitmask, 0 = ok; names: :func:`granmix.status.describe`), then every
        output of :data:`OUTPUT_NAMES` as a float.

    Examples
    --------
    >>> p = point(4, 1, 0.2, alpha=0.9)
    >>> p["status"], round(p["gamma"], 6)
    (0, 1.152775)
    >>> point(4, 1, 0.2, alpha=1.5, errors="raise")
    Traceback (most recent call last):
    ...
    ValueError: invalid alpha=1.5: must be a finite number in (0, 1]
    """
    approx, kargs = _approximation(model, approximation)
    if errors != "flag":
        inputs.check_error_policy(errors)
    alphas, names = inputs.resolve_restitution(alpha, alpha11, alpha22, alpha12)
    raw = (mass_ratio, size_ratio, x1, alphas["alpha11"], alphas["alpha22"], alphas["alpha12"], m2, sigma2, n, T)
    v = [_number(x) for x in raw]
    if errors == "raise":
        for spec, x, given in zip(_SPECS, v, raw):
            if not _in_range(spec, x):
                raise ValueError(inputs.range_error(names.get(spec.name, spec.name), given, spec_name=spec.name))
    d, sonine, hcs_order, closure, equip = kargs
    if not approx.uses_sonine_solver:
        res = _kernel.point_gmd06(*v, d, hcs_order, equip)
    else:
        cache = _WORKSPACES.__dict__
        arrays = cache.get(approx)
        if arrays is None:
            arrays = cache[approx] = _kernel.solver_arrays(approx)
        res = _kernel.point_general(*v, d, sonine, hcs_order, closure, equip, *arrays)
    out = dict(zip(_kernel.POINT_OUTPUTS, res.tolist()))
    out["status"] = int(out["status"])
    return out


def _truncation_errors(approx, batch, threads, out, code) -> dict:
    """Order ``N - 1`` beside ``N``: the truncation estimates; sets ``sonine_unconverged`` in ``code``."""
    order = approx.sonine_order
    out_prev, _ = _run(dataclasses.replace(approx, sonine_order=order - 1), batch, threads)
    index = {name: k for k, name in enumerate(_kernel.OUTPUTS)}
    values = {name: out[:, index[name]] for name in truncation.ESTIMATED}
    errors = {name: truncation.truncation_error(name, out[:, index[name]], out_prev[:, index[name]], order)
              for name in truncation.ESTIMATED}
    code |= np.where(truncation.unconverged(values, errors, order), st.SONINE_UNCONVERGED, 0).astype(code.dtype)
    return {name + "_truncation": err for name, err in errors.items()}


def _truncation_attrs(name, approx):
    base = name[:-len("_truncation")]
    _, units, _ = OUTPUT_META[base]
    return {"long_name": f"Sonine truncation-error estimate |X_N - X_(N-1)| of {base}", "units": units,
            "reference": "granmix.analyses.truncation", "model": approx.name}


def onsager_coefficients(result) -> xr.Dataset:
    r"""Onsager phenomenological coefficients (GMD06 (4.6)–(4.9)) of an :func:`evaluate` result.

    Evaluates the same states with the species labels exchanged (same approximation) and
    passes both to :func:`granmix.analyses.onsager.phenomenological_coefficients`, so that
    :math:`L_{12} = L_{21}` is a test of the computed coefficients, not an assumption.

    Parameters
    ----------
    result : xarray.Dataset
        Output of :func:`evaluate`.

    Returns
    -------
    xarray.Dataset
        ``L11, L12, L21, L22, L1q, Lq1, Lq2, Lqq, C_p, C_p_prime``.

    Examples
    --------
    >>> c = onsager_coefficients(evaluate(4, 1, 0.2, alpha=0.8))
    >>> bool(abs(float(c["L12"] - c["L21"])) < 1e-12 * abs(float(c["L11"])))
    True
    """
    from .analyses.onsager import phenomenological_coefficients

    values = {k: np.asarray(result["input_" + k]) for k in INPUT_NAMES}
    swapped = evaluate(**inputs.relabelled(values), model=Approximation.from_attrs(result.attrs))
    return phenomenological_coefficients(result, swapped)


def _vector(name, value, d):
    """A gradient as a float array whose last axis is the d vector components (0 if None)."""
    if value is None:
        return np.zeros(d)
    arr = np.asarray(value, dtype=float)
    if arr.ndim == 0 or arr.shape[-1] != d:
        raise ValueError(f"invalid {name} of shape {arr.shape}: the last axis must hold the {d} components (d = {d})")
    return arr


def _tensor(name, value, d):
    if value is None:
        return np.zeros((d, d))
    arr = np.asarray(value, dtype=float)
    if arr.ndim < 2 or arr.shape[-2:] != (d, d):
        raise ValueError(f"invalid {name} of shape {arr.shape}: the last two axes must be {d} x {d} (d = {d})")
    return arr


def fluxes(state, grad_x1=None, grad_p=None, grad_T=None, grad_u=None, *, model=None, errors: str = "flag",
           **options) -> xr.Dataset:
    r"""Navier–Stokes fluxes of the mixture for given gradients (GMD06 (2.1)–(2.3), (2.15)).

    .. math::

        \mathbf{j}_1 &= -\frac{m_1m_2n}{\rho}D\nabla x_1 - \frac{\rho}{p}D_p\nabla p
                       - \frac{\rho}{T}D'\nabla T = -\mathbf{j}_2,\\
        \mathbf{q} &= -T^2D''\nabla x_1 - L\nabla p - \lambda\nabla T,\qquad
        \mathbf{J}_q = \mathbf{q} - \frac{d+2}{2}T\Big(\frac{\mathbf{j}_1}{m_1}
                       + \frac{\mathbf{j}_2}{m_2}\Big),\\
        P_{k\ell} &= p\delta_{k\ell} - \eta\Big(\partial_\ell u_k + \partial_k u_\ell
                     - \frac{2}{d}\delta_{k\ell}\nabla\cdot\mathbf{u}\Big).

    Parameters
    ----------
    state : State, mapping or xarray.Dataset
        A :class:`granmix.inputs.State` (or a mapping of its fields), evaluated here with
        ``model``/``options`` under the error policy ``errors``; or the result of
        :func:`evaluate` (then no approximation option may be given: its model is used).
    grad_x1, grad_p, grad_T : array_like, optional
        :math:`\nabla x_1` (units 1/length), :math:`\nabla p` (pressure/length),
        :math:`\nabla T` (temperature/length) in the units of the state; the last axis holds
        the :math:`d` Cartesian components, leading axes broadcast against the state.
        Default 0.
    grad_u : array_like, optional
        Velocity gradient ``grad_u[..., k, l]`` :math:`= \partial u_k/\partial x_\ell`
        (1/time), last two axes :math:`d \times d`.  Default 0.
    model, errors, **options
        As in :func:`evaluate`.

    Returns
    -------
    xarray.Dataset
        ``j1``, ``j2`` (mass fluxes, mass/(length^(d-1) time)), ``q`` (heat flux), ``J_q``
        (heat flow), with the vector dimension ``component``; ``P`` (pressure tensor,
        dimensions ``component, component_2``); ``p``; ``status``; attrs of the evaluation
        (model).

    References
    ----------
    GMD06 Eqs. (2.1)–(2.3), (2.15)–(2.17).

    Examples
    --------
    >>> f = fluxes(State(4.0, 1.0, 0.2, alpha=0.9), grad_T=[0.0, 0.0, 1e-3])
    >>> [round(float(v), 12) for v in f["j1"] + f["j2"]]
    [0.0, 0.0, 0.0]
    >>> bool(float(f["q"][2]) < 0)     # heat flows down the temperature gradient
    True
    """
    if isinstance(state, xr.Dataset):
        if model is not None or options:
            raise ValueError("give the approximation either through the evaluated state or as options, not both")
        r = state
    else:
        s = state if isinstance(state, inputs.State) else inputs.State(**dict(state))
        r = evaluate(**s.arguments(), model=model, errors=errors, **options)
    d = int(r.attrs["dimension"])
    gx, gp, gT = (_vector(k, v, d) for k, v in (("grad_x1", grad_x1), ("grad_p", grad_p), ("grad_T", grad_T)))
    gu = _tensor("grad_u", grad_u, d)
    c = {k: np.asarray(r[k])[..., None] for k in ("D", "Dp", "Dprime", "Dpp", "L", "lambda", "eta")}
    i = {k: np.asarray(r["input_" + k])[..., None] for k in INPUT_NAMES}
    m2, n, T = i["m2"], i["n"], i["T"]
    m1 = i["mass_ratio"] * m2
    rho = n * (i["x1"] * m1 + (1.0 - i["x1"]) * m2)
    p = n * T
    j1 = -(m1 * m2 * n / rho) * c["D"] * gx - (rho / p) * c["Dp"] * gp - (rho / T) * c["Dprime"] * gT
    j2 = -j1
    q = -T * T * c["Dpp"] * gx - c["L"] * gp - c["lambda"] * gT
    J_q = q - 0.5 * (d + 2.0) * T * (j1 / m1 + j2 / m2)
    eye = np.eye(d)
    strain = gu + np.swapaxes(gu, -1, -2) - 2.0 / d * np.trace(gu, axis1=-2, axis2=-1)[..., None, None] * eye
    P = p[..., None] * eye - c["eta"][..., None] * strain
    lead = np.broadcast_shapes(j1.shape, J_q.shape)[:-1]
    state_dims = tuple(r["D"].dims)
    dims = state_dims if lead == np.shape(r["D"]) else tuple(f"dim_{k}" for k in range(len(lead)))
    vec = dims + ("component",)
    shape = lead + (d,)
    data = {
        "j1": (vec, np.broadcast_to(j1, shape), {"long_name": "mass flux of species 1", "reference": "GMD06 (2.1)"}),
        "j2": (vec, np.broadcast_to(j2, shape), {"long_name": "mass flux of species 2 (= -j1)"}),
        "q": (vec, np.broadcast_to(q, shape), {"long_name": "heat flux", "reference": "GMD06 (2.2)"}),
        "J_q": (vec, np.broadcast_to(J_q, shape), {"long_name": "heat flow q - (d+2)/2 T sum_i j_i/m_i",
                                                   "reference": "GMD06 (2.15)"}),
        "P": (vec + ("component_2",), np.broadcast_to(P, lead + (d, d)),
              {"long_name": "pressure tensor", "reference": "GMD06 (2.3)"}),
        "p": (dims, np.broadcast_to(p[..., 0], lead), {"long_name": "hydrostatic pressure n T"}),
        "status": (dims, np.broadcast_to(np.asarray(r["status"]), lead), r["status"].attrs),
    }
    coords = r.coords if dims == state_dims else None
    return xr.Dataset(data, coords=coords, attrs=dict(r.attrs))
