r"""Labelled, broadcasting evaluation of the whole theory: :func:`evaluate`.

>>> import granmix
>>> r = granmix.evaluate(mass_ratio=4, size_ratio=1, x1=0.2, alpha=0.9, cumulants=False)
>>> round(float(r["gamma"]), 6), str(r["status_text"].values)
(1.159307, 'ok')
"""

from __future__ import annotations

import numpy as np
import xarray as xr

from . import inputs
from . import status as st
from .inputs import INPUT_SPECS
from .models import Approximation
from . import kernel as _kernel

__all__ = ["evaluate", "onsager_coefficients", "Approximation", "OUTPUT_NAMES", "INPUT_NAMES", "OUTPUT_META"]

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
    cumulants=None,
    equipartition=None,
    errors: str = "flag",
) -> xr.Dataset:
    r"""Temperature ratio, cooling rate and every Navier–Stokes transport coefficient.

    Inputs broadcast against each other like NumPy arrays (or by dimension name if they
    are :class:`xarray.DataArray`).  The result is an :class:`xarray.Dataset` indexable by
    the output names (``r["eta"]``), with units and equation references in the attributes.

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
    sonine_order : None, optional
        ``None``: the GMD06 scheme (first Sonine for mass flux and viscosity, second for
        heat); other orders are not implemented yet.
    hcs_order : {1, 0}, optional
        ``1`` (default): HCS cumulants :math:`c_i` to first order; ``0``: Maxwellian HCS.
    cumulants : bool, optional
        Alias of ``hcs_order``: ``True`` = 1, ``False`` = 0 (strictly a bool).
    equipartition : bool, optional
        Force :math:`\gamma = 1` (default ``False``).
    errors : {"flag", "raise"}
        Error policy for invalid inputs, the same for scalars and arrays.  ``"flag"``
        (default): invalid points get NaN outputs and status ``invalid_input``, the rest is
        computed.  ``"raise"``: :class:`ValueError` naming the first invalid parameter, its
        value (and index, for arrays) and its valid range.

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
                                   cumulants=cumulants, equipartition=equipartition)
    alphas, names = inputs.resolve_restitution(alpha, alpha11, alpha22, alpha12)
    raw = dict(mass_ratio=mass_ratio, size_ratio=size_ratio, x1=x1, **alphas, m2=m2, sigma2=sigma2, n=n, T=T)
    batch = inputs.prepare(raw, names, errors)
    dims, coords, shape = batch.dims, batch.coords, batch.shape
    columns = batch.columns()
    npts = columns[0].shape[0]
    out = np.empty((npts, len(_kernel.OUTPUTS)), dtype=float)
    code = np.empty(npts, dtype=np.int64)
    _kernel.evaluate_batch(columns, np.ascontiguousarray(batch.valid).reshape(-1), *approx.kernel_args(), out, code)

    data_vars = {}
    code_arr = code.reshape(shape)
    data_vars["status"] = (dims, code_arr, st.flag_attrs())
    data_vars["status_text"] = (dims, st.describe(code_arr), {"long_name": "status ('ok' or flag names)"})
    for k, name in enumerate(_kernel.OUTPUTS):
        long_name, units, ref = OUTPUT_META[name]
        data_vars[name] = (dims, out[:, k].reshape(shape), {"long_name": long_name, "units": units,
                                                           "reference": ref, "model": approx.name})
    for name in INPUT_NAMES:
        arr = batch.arrays[name]
        data_vars["input_" + name] = (dims, arr, {"long_name": f"input {name}",
                                                  "valid_range": INPUT_SPECS[name].range_text()})
    attrs = approx.attrs()
    attrs["source"] = ("granmix: Garzó, Montanero & Dufty, Phys. Fluids 18, 083305 (2006) "
                       "and docs/theory.md")
    return xr.Dataset(data_vars, coords=coords, attrs=attrs)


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
