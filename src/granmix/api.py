r"""Labelled, broadcasting evaluation of the whole theory: :func:`evaluate`.

>>> import granmix
>>> r = granmix.evaluate(mass_ratio=4, size_ratio=1, x1=0.2, alpha=0.9, cumulants=False)
>>> round(float(r["gamma"]), 6), str(r["status_text"].values)
(1.159307, 'ok')
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import xarray as xr

from .theory import kernel as _kernel
from . import status as st
from .theory.parameters import INPUT_SPECS, dimension_check, invalid_mask, validate_scalar

__all__ = ["evaluate", "Approximation", "OUTPUT_NAMES", "INPUT_NAMES", "OUTPUT_META"]

INPUT_NAMES = _kernel.INPUTS
OUTPUT_NAMES = ("status",) + _kernel.OUTPUTS

_U_D = "sqrt(T/m2) / sigma2^(d-1)"
_U_DP = "sqrt(T/m2) / (n sigma2^(d-1))"
OUTPUT_META: dict[str, tuple[str, str, str]] = {
    # name: (long name, units, reference)
    "gamma": ("temperature ratio T1/T2", "1", "GMD06 (A2)"),
    "gamma1": ("T1/T", "1", "GMD06 (2.11a)"),
    "gamma2": ("T2/T", "1", "GMD06 (2.11a)"),
    "zeta_star": ("reduced cooling rate zeta/nu0", "1", "GMD06 (A2), nu0 below (2.8)"),
    "nu_star": ("reduced mass-flux collision frequency", "1", "GMD06 (A4)"),
    "c1": ("fourth cumulant of species 1 (c = 2 a2)", "1", "docs/theory.md"),
    "c2": ("fourth cumulant of species 2 (c = 2 a2)", "1", "docs/theory.md"),
    "D_star": ("reduced mutual diffusion coefficient", "1", "GMD06 (2.8)-(2.9)"),
    "Dp_star": ("reduced pressure diffusion coefficient", "1", "GMD06 (2.8), (2.10)"),
    "Dprime_star": ("reduced thermal diffusion coefficient", "1", "GMD06 (2.8), (2.11)"),
    "Dpp_star": ("reduced Dufour-like coefficient nu0 T D''/(n v0^2)", "1", "GMD06 (5.12)"),
    "L_star": ("reduced coefficient nu0 L / v0^2", "1", "GMD06 (5.12)"),
    "lambda_star": ("reduced coefficient nu0 lambda/(n v0^2)", "1", "GMD06 (5.12)"),
    "eta_star": ("reduced shear viscosity nu0 eta/(rho v0^2)", "1", "GMD06 (5.11)"),
    "kappa_T": ("Dufour coefficient (thermal-diffusion factor)", "1", "GMD06 (2.19)"),
    "Lp_star": ("reduced L_p = -(2/(d+2)) (m1+m2) nu0 L_p / T", "1", "GMD06 Fig. 6 (erratum E4)"),
    "D": ("mutual diffusion coefficient", _U_D, "GMD06 (2.1), (2.8)"),
    "Dp": ("pressure diffusion coefficient", _U_DP, "GMD06 (2.1), (2.8)"),
    "Dprime": ("thermal diffusion coefficient", _U_DP, "GMD06 (2.1), (2.8)"),
    "Dpp": ("heat-flux coefficient of grad x1 (q = -T^2 D'' grad x1 - ...)",
            "1 / (sqrt(m2 T) sigma2^(d-1))", "GMD06 (2.2), (2.12)"),
    "L": ("heat-flux coefficient of grad p", _U_DP, "GMD06 (2.2), (2.13)"),
    "lambda": ("heat-flux coefficient of grad T", _U_D, "GMD06 (2.2), (2.14)"),
    "eta": ("shear viscosity", "sqrt(m2 T) / sigma2^(d-1)", "GMD06 (A22)-(A26)"),
    "kappa": ("thermal conductivity", _U_D, "GMD06 (2.18)"),
    "L_p": ("heat-flow coefficient of grad p", _U_DP, "GMD06 (2.20)"),
    "kappa_bar": ("kappa + n L_p: coefficient of grad T when J_q is written with grad T, grad n, j1",
                  _U_D, "GMD06 (2.21)-(2.22)"),
    "P": ("Onsager violation P (first Sonine)", "1", "GMD06 (4.13)"),
    "Q": ("Onsager violation Q", "1", "GMD06 (4.14)"),
    "R": ("Onsager violation R (first Sonine; corrected (4.15), erratum E7)", "1", "GMD06 (4.15)"),
    "P_full": ("violation of L_1q = L_q1 with the second-Sonine D''", "1", "GMD06 (4.10)"),
    "R_full": ("violation of C_p' = 0 with the second-Sonine heat flux, 2(m1+m2)nu0 C_p'/((d+2)T)",
               "1", "GMD06 (4.9), (4.12)"),
    "k_perp_c": ("critical wave number of the shear modes (units 1/l_H)", "1", "GMD06 (5.25)"),
    "k_par_c": ("largest wave number of a growing longitudinal mode (units 1/l_H)", "1", "GMD06 Sec. V"),
    "dzeta_dx1": ("(d zeta*/d x1) at constant p, T", "1", "implicit differentiation of (A2)"),
    "dgamma_dx1": ("(d gamma/d x1) at constant p, T", "1", "implicit differentiation of (A2)"),
}


@dataclass(frozen=True)
class Approximation:
    """Explicit approximation choices (never global state).

    Parameters
    ----------
    dimension : int
        2 (disks) or 3 (spheres).
    cumulants : bool
        Keep the fourth cumulants :math:`c_i` of the HCS distributions (the full first-
        Sonine theory, GMD06's solid curves) or set :math:`c_i = 0` (GMD06 Appendix A).
    equipartition : bool
        Force :math:`T_1 = T_2 = T` (:math:`\\gamma = 1`), with the global cooling rate
        :math:`\\zeta^* = x_1\\zeta_1^* + x_2\\zeta_2^*` (GMD06 Fig. 3, dashed lines).
    """

    dimension: int = 3
    cumulants: bool = True
    equipartition: bool = False

    def __post_init__(self):
        object.__setattr__(self, "dimension", dimension_check(self.dimension))

    def attrs(self) -> dict:
        return {
            "dimension": int(self.dimension),
            "cumulants": int(bool(self.cumulants)),
            "equipartition": int(bool(self.equipartition)),
            "sonine": "first Sonine for mass flux and viscosity, second Sonine for heat flux",
            "nu0": "sqrt(pi) n sigma12^(d-1) v0, v0 = sqrt(2 T (m1+m2)/(m1 m2))",
        }


def _as_float_array(value):
    if isinstance(value, xr.DataArray):
        return value
    try:
        return np.asarray(value, dtype=float)
    except (TypeError, ValueError):
        # non-numeric entries become NaN (flagged invalid), elementwise
        arr = np.asarray(value, dtype=object)
        flat = np.empty(arr.size, dtype=float)
        for k, v in enumerate(arr.ravel()):
            try:
                flat[k] = float(v)
            except (TypeError, ValueError):
                flat[k] = np.nan
        return flat.reshape(arr.shape)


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
    dimension: int = 3,
    cumulants: bool = True,
    equipartition: bool = False,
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
    dimension : {3, 2}
        Spheres or disks.
    cumulants : bool
        Include the HCS cumulants :math:`c_i` (default) or use Maxwellian reference states.
    equipartition : bool
        Force :math:`\gamma = 1` (see :class:`Approximation`).

    Returns
    -------
    xarray.Dataset
        Variables ``status`` (bitmask, see :mod:`granmix.status`), ``status_text`` and the
        outputs listed in :data:`OUTPUT_NAMES`.  Points with invalid inputs or no solution
        are NaN; points where the Sonine approximation breaks down are flagged.

    Raises
    ------
    ValueError
        If every input is a scalar and one is out of range (message names the parameter
        and its valid range), or if ``dimension`` is not 2 or 3.

    Examples
    --------
    >>> r = evaluate(mass_ratio=[0.5, 4.0], size_ratio=1, x1=0.2, alpha=0.9, cumulants=False)
    >>> r["gamma"].shape
    (2,)
    >>> [str(s) for s in r["status_text"].values]
    ['ok', 'ok']
    """
    approx = Approximation(dimension, bool(cumulants), bool(equipartition))
    if alpha is not None:
        if any(a is not None for a in (alpha11, alpha22, alpha12)):
            raise ValueError("give either alpha or alpha11/alpha22/alpha12, not both")
        alpha11 = alpha22 = alpha12 = alpha
    missing = [k for k, v in (("alpha11", alpha11), ("alpha22", alpha22), ("alpha12", alpha12)) if v is None]
    if missing:
        raise ValueError(f"missing restitution coefficient(s): {', '.join(missing)} (or give alpha)")
    raw = dict(mass_ratio=mass_ratio, size_ratio=size_ratio, x1=x1, alpha11=alpha11, alpha22=alpha22,
               alpha12=alpha12, m2=m2, sigma2=sigma2, n=n, T=T)
    values = {k: _as_float_array(v) for k, v in raw.items()}

    use_xr = any(isinstance(v, xr.DataArray) for v in values.values())
    if use_xr:
        das = xr.broadcast(*[v if isinstance(v, xr.DataArray) else xr.DataArray(v) for v in values.values()])
        dims = das[0].dims
        coords = das[0].coords
        arrays = [np.asarray(da.transpose(*dims).values, dtype=float) for da in das]
    else:
        arrays = np.broadcast_arrays(*[np.asarray(v, dtype=float) for v in values.values()])
        shape = arrays[0].shape
        dims = ("point",) if len(shape) == 1 else tuple(f"dim_{k}" for k in range(len(shape)))
        coords = None
    shape = arrays[0].shape
    scalar = len(shape) == 0

    valid = np.ones(shape, dtype=bool)
    for name, arr in zip(INPUT_NAMES, arrays):
        bad = invalid_mask(name, arr)
        if scalar and bool(bad):
            validate_scalar(name, raw[name])  # raises with the message
        valid &= ~bad

    columns = tuple(np.ascontiguousarray(a, dtype=float).reshape(-1) for a in arrays)
    npts = columns[0].shape[0]
    out = np.empty((npts, len(_kernel.OUTPUTS)), dtype=float)
    code = np.empty(npts, dtype=np.int64)
    _kernel.evaluate_batch(columns, np.ascontiguousarray(valid).reshape(-1), float(approx.dimension),
                           approx.cumulants, approx.equipartition, out, code)

    data_vars = {}
    code_arr = code.reshape(shape)
    data_vars["status"] = (dims, code_arr, st.flag_attrs())
    data_vars["status_text"] = (dims, st.describe(code_arr), {"long_name": "status ('ok' or flag names)"})
    for k, name in enumerate(_kernel.OUTPUTS):
        long_name, units, ref = OUTPUT_META[name]
        data_vars[name] = (dims, out[:, k].reshape(shape), {"long_name": long_name, "units": units,
                                                           "reference": ref})
    for name, arr in zip(INPUT_NAMES, arrays):
        data_vars["input_" + name] = (dims, arr, {"long_name": f"input {name}",
                                                  "valid_range": INPUT_SPECS[name].range_text()})
    attrs = approx.attrs()
    attrs["source"] = ("granmix: Garzó, Montanero & Dufty, Phys. Fluids 18, 083305 (2006) "
                       "and docs/theory.md")
    return xr.Dataset(data_vars, coords=coords, attrs=attrs)
