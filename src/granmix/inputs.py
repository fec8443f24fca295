r"""The one input layer of granmix: state parameters, their validation, the error policy and
the reduction scales.

Everything that turns what a user types (API arguments, command-line options, DSMC
parameters) into validated numbers lives here, once:

* the names, valid ranges and defaults of the state inputs (:data:`INPUT_SPECS`);
* the rule for ``alpha`` versus ``alpha11, alpha22, alpha12`` (:func:`resolve_restitution`);
* strict validation of scalars (:func:`validate_scalar`), of arrays (:func:`invalid_mask`)
  and of options (:func:`check_bool`, :func:`check_int`, :func:`check_dimension`), with
  messages that name the parameter, the value and the valid range;
* the error policy (:data:`ERROR_POLICIES`): ``errors="flag"`` (default) gives invalid
  points NaN outputs and the status ``invalid_input``, for scalars and arrays alike;
  ``errors="raise"`` raises :class:`ValueError` for the first invalid parameter
  (:func:`prepare`);
* the reduction scales (:func:`sigma12`, :func:`thermal_speed`, :func:`reference_frequency`,
  :func:`mean_free_path`): :math:`\sigma_{12} = (\sigma_1+\sigma_2)/2`,
  :math:`v_0 = \sqrt{2T(m_1+m_2)/(m_1m_2)}`, :math:`\nu_0 = \sqrt\pi\, n\sigma_{12}^{d-1}v_0`
  and :math:`\ell_H = 1/(\sqrt\pi\, n\sigma_{12}^{d-1})` (GMD06 below Eq. (2.8) and Eq. (5.2)).

Inputs are the reduced mechanical parameters :math:`\mu = m_1/m_2`,
:math:`\omega = \sigma_1/\sigma_2`, :math:`x_1 = n_1/n`, :math:`\alpha_{ij}`, and the units of
the dimensional outputs :math:`m_2, \sigma_2, n, T` (:math:`k_B = 1`, any consistent system).
All inputs are required except the four units (default 1); this holds for the API, the
command line and the DSMC alike.

References
----------
.. [GMD06] V. Garzó, J. M. Montanero and J. W. Dufty, "Mass and heat fluxes for a binary
   granular mixture at low density", Phys. Fluids 18, 083305 (2006).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import NamedTuple

import numpy as np

from ._jit import jitable

__all__ = [
    "INPUT_NAMES",
    "MIXTURE_INPUTS",
    "UNIT_INPUTS",
    "InputSpec",
    "INPUT_SPECS",
    "Units",
    "State",
    "ERROR_POLICIES",
    "SUPPORTED_DIMENSIONS",
    "NU0_DEFINITION",
    "validate_scalar",
    "invalid_mask",
    "check_error_policy",
    "check_bool",
    "check_int",
    "check_dimension",
    "resolve_restitution",
    "relabelled",
    "Batch",
    "prepare",
    "sigma12",
    "thermal_speed",
    "areal_density",
    "reference_frequency",
    "mean_free_path",
]

MIXTURE_INPUTS = ("mass_ratio", "size_ratio", "x1", "alpha11", "alpha22", "alpha12")
"""Reduced mechanical parameters of the mixture (required)."""
UNIT_INPUTS = ("m2", "sigma2", "n", "T")
"""Units of the dimensional outputs (default 1)."""
INPUT_NAMES = MIXTURE_INPUTS + UNIT_INPUTS
"""Every state input, in the order of the compiled kernel's input columns."""

ERROR_POLICIES = ("flag", "raise")
"""``"flag"``: invalid points get NaN outputs and status ``invalid_input`` (scalars and arrays
alike); ``"raise"``: :class:`ValueError` naming the first invalid parameter, its value and its
valid range."""

SUPPORTED_DIMENSIONS = (2, 3)

NU0_DEFINITION = "nu0 = sqrt(pi) n sigma12^(d-1) v0, v0 = sqrt(2 T (m1+m2)/(m1 m2)), sigma12 = (sigma1+sigma2)/2"
"""The reference collision frequency of every reduced (starred) quantity, in words."""


class Units(NamedTuple):
    """The units of the dimensional outputs: mass and diameter of species 2, number density and
    temperature (:math:`k_B = 1`, any consistent system)."""

    m2: float
    sigma2: float
    n: float
    T: float


# ----------------------------------------------------------------------------------------
# specifications and scalar validation
# ----------------------------------------------------------------------------------------


@dataclass(frozen=True)
class InputSpec:
    """Name, valid range and default of one state input."""

    name: str
    lower: float
    upper: float
    lower_open: bool
    upper_open: bool
    default: float | None
    description: str

    def range_text(self) -> str:
        """The valid range in interval notation, e.g. ``(0, 1]``."""
        lo = "(" if self.lower_open else "["
        hi = ")" if self.upper_open else "]"
        upper = "inf" if math.isinf(self.upper) else f"{self.upper:g}"
        return f"{lo}{self.lower:g}, {upper}{hi}"

    def ok(self, value):
        """Elementwise: finite and inside the valid range."""
        v = np.asarray(value, dtype=float)
        # NaN fails every comparison; the finite lower bound excludes -inf, and +inf fails the
        # upper comparison (strict where the bound is infinite), so no isfinite pass is needed
        with np.errstate(invalid="ignore"):
            good = (v > self.lower) if self.lower_open else (v >= self.lower)
            good &= (v < self.upper) if (self.upper_open or math.isinf(self.upper)) else (v <= self.upper)
        return good


INPUT_SPECS: dict[str, InputSpec] = {
    s.name: s
    for s in [
        InputSpec("mass_ratio", 0.0, math.inf, True, True, None, "m1/m2"),
        InputSpec("size_ratio", 0.0, math.inf, True, True, None, "sigma1/sigma2"),
        InputSpec("x1", 0.0, 1.0, True, True, None, "mole fraction n1/n"),
        InputSpec("alpha11", 0.0, 1.0, True, False, None, "restitution 1-1"),
        InputSpec("alpha22", 0.0, 1.0, True, False, None, "restitution 2-2"),
        InputSpec("alpha12", 0.0, 1.0, True, False, None, "restitution 1-2"),
        InputSpec("alpha", 0.0, 1.0, True, False, None, "common restitution coefficient"),
        InputSpec("m2", 0.0, math.inf, True, True, 1.0, "mass of species 2"),
        InputSpec("sigma2", 0.0, math.inf, True, True, 1.0, "diameter of species 2"),
        InputSpec("n", 0.0, math.inf, True, True, 1.0, "total number density"),
        InputSpec("T", 0.0, math.inf, True, True, 1.0, "temperature (k_B = 1)"),
    ]
}


def _display(value):
    """A value as it should appear in a message (numpy scalars as plain Python numbers)."""
    return value.item() if isinstance(value, np.generic) else value


def range_error(name: str, value, where: str = "", spec_name: str | None = None) -> str:
    """The message for an invalid input: ``invalid x1=1.5: must be a finite number in (0, 1)``.

    ``name`` is the parameter as the user gave it, ``spec_name`` the specification whose range
    applies (default ``name``), ``where`` an optional location (e.g. ``" at index (3,)"``).

    Examples
    --------
    >>> range_error("alpha", 1.5)
    'invalid alpha=1.5: must be a finite number in (0, 1]'
    """
    spec = INPUT_SPECS[spec_name or name]
    return f"invalid {name}={_display(value)!r}{where}: must be a finite number in {spec.range_text()}"


def validate_scalar(name: str, value, spec_name: str | None = None) -> float:
    """Return ``float(value)`` or raise :class:`ValueError` naming the parameter and range.

    Numbers and numeric strings are accepted; booleans are not numbers here.

    Examples
    --------
    >>> validate_scalar("x1", 0.2)
    0.2
    >>> validate_scalar("alpha12", 1.5)
    Traceback (most recent call last):
    ...
    ValueError: invalid alpha12=1.5: must be a finite number in (0, 1]
    >>> validate_scalar("alpha12", True)
    Traceback (most recent call last):
    ...
    ValueError: invalid alpha12=True: must be a finite number in (0, 1]
    """
    spec = INPUT_SPECS[spec_name or name]
    if isinstance(value, (bool, np.bool_)):
        raise ValueError(range_error(name, value, spec_name=spec.name))
    try:
        v = float(value)
    except (TypeError, ValueError):
        raise ValueError(range_error(name, value, spec_name=spec.name)) from None
    if not bool(spec.ok(v)):
        raise ValueError(range_error(name, value, spec_name=spec.name))
    return v


def invalid_mask(name: str, values) -> np.ndarray:
    """Boolean array, True where ``values`` is outside the valid range of ``name``."""
    return ~INPUT_SPECS[name].ok(values)


# ----------------------------------------------------------------------------------------
# options
# ----------------------------------------------------------------------------------------


def check_error_policy(errors) -> str:
    """Validate the error policy (``"flag"`` or ``"raise"``).

    >>> check_error_policy("raise")
    'raise'
    """
    if not isinstance(errors, str) or errors not in ERROR_POLICIES:
        raise ValueError(f"invalid errors={errors!r}: must be one of {', '.join(map(repr, ERROR_POLICIES))}")
    return errors


def check_bool(name: str, value) -> bool:
    """Strict boolean option: ``True``/``False`` (or NumPy booleans); anything else raises.

    >>> check_bool("cumulants", False)
    False
    >>> check_bool("cumulants", "False")
    Traceback (most recent call last):
    ...
    ValueError: invalid cumulants='False': must be True or False
    """
    if isinstance(value, (bool, np.bool_)):
        return bool(value)
    raise ValueError(f"invalid {name}={_display(value)!r}: must be True or False")


def check_int(name: str, value, lower: int | None = None, upper: int | None = None) -> int:
    """Strict integer option (Python or NumPy integers, not bools or floats) in ``[lower, upper]``.

    >>> check_int("hcs_order", 1, 0)
    1
    >>> check_int("hcs_order", 1.0, 0)
    Traceback (most recent call last):
    ...
    ValueError: invalid hcs_order=1.0: must be an integer in [0, inf)
    """
    lo = "(-inf" if lower is None else f"[{lower}"
    hi = "inf)" if upper is None else f"{upper}]"
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, (int, np.integer)):
        raise ValueError(f"invalid {name}={_display(value)!r}: must be an integer in {lo}, {hi}")
    v = int(value)
    if (lower is not None and v < lower) or (upper is not None and v > upper):
        raise ValueError(f"invalid {name}={v!r}: must be an integer in {lo}, {hi}")
    return v


def check_dimension(value) -> int:
    """The spatial dimension, 2 (disks) or 3 (spheres), as an integer.

    >>> check_dimension(2)
    2
    >>> check_dimension(3.0)
    Traceback (most recent call last):
    ...
    ValueError: invalid dimension=3.0: must be 2 or 3 (disks or spheres)
    """
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, (int, np.integer)) \
            or int(value) not in SUPPORTED_DIMENSIONS:
        raise ValueError(f"invalid dimension={_display(value)!r}: must be 2 or 3 (disks or spheres)")
    return int(value)


# ----------------------------------------------------------------------------------------
# restitution coefficients
# ----------------------------------------------------------------------------------------


def resolve_restitution(alpha=None, alpha11=None, alpha22=None, alpha12=None, *, option_prefix: str = ""):
    """The rule for ``alpha`` versus ``alpha11, alpha22, alpha12``.

    Either the common ``alpha`` or all three separate coefficients must be given, not both.

    Parameters
    ----------
    alpha, alpha11, alpha22, alpha12 : array_like or None
        Restitution coefficients as given by the user (unvalidated).
    option_prefix : str
        Prefix of the names in messages (``"--"`` for the command line).

    Returns
    -------
    values : dict
        ``{"alpha11": ..., "alpha22": ..., "alpha12": ...}``.
    names : dict
        The parameter each value came from (``"alpha"`` for all three when the common value
        was given), for error messages.

    Examples
    --------
    >>> resolve_restitution(alpha=0.9)[0]
    {'alpha11': 0.9, 'alpha22': 0.9, 'alpha12': 0.9}
    >>> resolve_restitution(alpha11=0.9, alpha12=0.8)
    Traceback (most recent call last):
    ...
    ValueError: missing restitution coefficient(s): alpha22 (or give alpha)
    """
    p = option_prefix
    separate = {"alpha11": alpha11, "alpha22": alpha22, "alpha12": alpha12}
    if alpha is not None:
        if any(v is not None for v in separate.values()):
            raise ValueError(f"give either {p}alpha or {p}alpha11/{p}alpha22/{p}alpha12, not both")
        return dict.fromkeys(separate, alpha), dict.fromkeys(separate, "alpha")
    missing = [k for k, v in separate.items() if v is None]
    if missing:
        raise ValueError("missing restitution coefficient(s): " + ", ".join(p + m for m in missing)
                         + f" (or give {p}alpha)")
    return separate, {k: k for k in separate}


def relabelled(values: dict) -> dict:
    r"""The same physical state with the species labels exchanged (:math:`1 \leftrightarrow 2`).

    ``values`` maps the names of :data:`INPUT_NAMES` to numbers or arrays; the result
    describes the identical mixture seen from species 2: :math:`\mu \to 1/\mu`,
    :math:`\omega \to 1/\omega`, :math:`x_1 \to 1 - x_1`, :math:`\alpha_{11}
    \leftrightarrow \alpha_{22}`, :math:`m_2 \to m_1`, :math:`\sigma_2 \to \sigma_1`.

    Examples
    --------
    >>> s = relabelled(dict(mass_ratio=4.0, size_ratio=2.0, x1=0.25, alpha11=0.8, alpha22=0.9,
    ...                     alpha12=0.7, m2=1.0, sigma2=1.0, n=1.0, T=1.0))
    >>> s["mass_ratio"], s["x1"], s["alpha11"], s["m2"], s["sigma2"]
    (0.25, 0.75, 0.9, 4.0, 2.0)
    """
    v = values
    return dict(mass_ratio=1.0 / v["mass_ratio"], size_ratio=1.0 / v["size_ratio"], x1=1.0 - v["x1"],
                alpha11=v["alpha22"], alpha22=v["alpha11"], alpha12=v["alpha12"],
                m2=v["mass_ratio"] * v["m2"], sigma2=v["size_ratio"] * v["sigma2"], n=v["n"], T=v["T"])


# ----------------------------------------------------------------------------------------
# batches: broadcasting, validation and the error policy
# ----------------------------------------------------------------------------------------


@dataclass
class Batch:
    """Broadcast, validated state inputs of one evaluation.

    ``arrays`` holds one float array per name of :data:`INPUT_NAMES` (all of ``shape``, NaN
    where a value was not a number), ``valid`` is True where every input is inside its
    range; ``dims`` and ``coords`` label the result (xarray inputs keep their dimensions).
    """

    arrays: dict
    valid: np.ndarray
    shape: tuple
    dims: tuple
    coords: object

    def columns(self) -> tuple:
        """The inputs as contiguous 1-D float arrays in :data:`INPUT_NAMES` order."""
        return tuple(np.ascontiguousarray(self.arrays[k], dtype=float).reshape(-1) for k in INPUT_NAMES)


def _as_float_array(value):
    """Float array of ``value``; entries that are not numbers (strings, booleans) become NaN."""
    import xarray as xr

    if isinstance(value, xr.DataArray):
        return value
    try:
        arr = np.asarray(value)
    except (TypeError, ValueError):  # e.g. ragged sequences
        arr = np.asarray(value, dtype=object)
    if arr.dtype == bool:  # booleans are not numbers here
        return np.full(arr.shape, np.nan)
    if arr.dtype != object:
        try:
            return np.asarray(arr, dtype=float)
        except (TypeError, ValueError):
            pass
    obj = np.asarray(arr, dtype=object)
    flat = np.empty(obj.size, dtype=float)
    for k, v in enumerate(obj.ravel()):
        try:
            flat[k] = np.nan if isinstance(v, (bool, np.bool_)) else float(v)
        except (TypeError, ValueError):
            flat[k] = np.nan
    return flat.reshape(obj.shape)


def prepare(values: dict, names: dict | None = None, errors: str = "flag") -> Batch:
    """Broadcast and validate the state inputs under the error policy ``errors``.

    Parameters
    ----------
    values : dict
        One value (number, array_like or :class:`xarray.DataArray`) per name of
        :data:`INPUT_NAMES`.
    names : dict, optional
        The user-facing parameter of each input (e.g. ``"alpha"`` for ``alpha11`` when the
        common value was given), used in messages.
    errors : {"flag", "raise"}
        ``"flag"``: invalid points are marked in ``Batch.valid`` (the caller gives them NaN
        outputs and status ``invalid_input``); ``"raise"``: :class:`ValueError` naming the
        first invalid parameter (in :data:`INPUT_NAMES` order), its first invalid value, its
        index (for arrays) and its valid range.  Scalars and arrays follow the same policy.

    Returns
    -------
    Batch

    Examples
    --------
    >>> b = prepare(dict(mass_ratio=[1.0, -1.0], size_ratio=1, x1=0.5, alpha11=0.9, alpha22=0.9,
    ...                  alpha12=0.9, m2=1, sigma2=1, n=1, T=1))
    >>> b.valid.tolist()
    [True, False]
    >>> prepare(dict(mass_ratio=[1.0, -1.0], size_ratio=1, x1=0.5, alpha11=0.9, alpha22=0.9,
    ...              alpha12=0.9, m2=1, sigma2=1, n=1, T=1), errors="raise")
    Traceback (most recent call last):
    ...
    ValueError: invalid mass_ratio=-1.0 at index (1,): must be a finite number in (0, inf)
    """
    import xarray as xr

    check_error_policy(errors)
    names = names or {}
    floats = {k: _as_float_array(values[k]) for k in INPUT_NAMES}
    if any(isinstance(v, xr.DataArray) for v in floats.values()):
        das = xr.broadcast(*[v if isinstance(v, xr.DataArray) else xr.DataArray(v) for v in floats.values()])
        dims = das[0].dims
        coords = das[0].coords
        arrays = [np.asarray(da.transpose(*dims).values, dtype=float) for da in das]
    else:
        arrays = np.broadcast_arrays(*[np.asarray(v, dtype=float) for v in floats.values()])
        shape = arrays[0].shape
        dims = ("point",) if len(shape) == 1 else tuple(f"dim_{k}" for k in range(len(shape)))
        coords = None
    shape = arrays[0].shape
    arrays = dict(zip(INPUT_NAMES, arrays))
    valid = np.ones(shape, dtype=bool)
    for name in INPUT_NAMES:
        v = floats[name]
        if not isinstance(v, xr.DataArray) and np.shape(v) != shape:
            # checked before broadcasting (a scalar costs one comparison, not one per point)
            bad = np.broadcast_to(invalid_mask(name, v), shape)
        else:
            bad = invalid_mask(name, arrays[name])
        if errors == "raise" and bad.any():
            shown = names.get(name, name)
            raw = values[name]
            if np.ndim(raw) == 0 and not isinstance(raw, xr.DataArray):
                raise ValueError(range_error(shown, raw, spec_name=name))
            index = tuple(int(i) for i in np.argwhere(bad)[0])
            raw_arr = np.asarray(raw.values if isinstance(raw, xr.DataArray) else raw, dtype=object)
            try:
                value = np.broadcast_to(raw_arr, shape)[index]
            except ValueError:  # xarray broadcasting by name: report the float value
                value = arrays[name][index]
            raise ValueError(range_error(shown, value, f" at index {index}", spec_name=name))
        valid &= ~bad
    return Batch(arrays, valid, shape, dims, coords)


# ----------------------------------------------------------------------------------------
# reduction scales (written once; used by the kernel, the analyses, the CLI and the DSMC)
# ----------------------------------------------------------------------------------------


@jitable
def sigma12(size_ratio, sigma2):
    r"""Collision diameter of unlike particles, :math:`\sigma_{12} = (\sigma_1+\sigma_2)/2`.

    Parameters
    ----------
    size_ratio : array_like
        :math:`\omega = \sigma_1/\sigma_2`, dimensionless.
    sigma2 : array_like
        Diameter of species 2, units of length.

    Returns
    -------
    ndarray
        Units of length.

    References
    ----------
    GMD06, Sec. II.

    Examples
    --------
    >>> sigma12(3.0, 0.5)
    1.0
    """
    return 0.5 * (size_ratio + 1.0) * sigma2


@jitable
def thermal_speed(mass_ratio, m2, T):
    r"""Thermal speed :math:`v_0 = \sqrt{2T(m_1+m_2)/(m_1m_2)}`.

    .. math::

        v_0 = \sqrt{\frac{2T(1+\mu)}{\mu\, m_2}}

    Parameters
    ----------
    mass_ratio : array_like
        :math:`\mu = m_1/m_2`, dimensionless.
    m2 : array_like
        Mass of species 2, units of mass.
    T : array_like
        Temperature, units of energy (:math:`k_B = 1`).

    Returns
    -------
    ndarray
        Units of speed.

    References
    ----------
    GMD06, below Eq. (2.8).

    Examples
    --------
    >>> float(thermal_speed(1.0, 1.0, 1.0))
    2.0
    """
    # sqrt(T)/sqrt(m2): finite whenever v0 is (no overflow of T/m2)
    return np.sqrt(2.0 * (1.0 + mass_ratio) / mass_ratio) * (np.sqrt(T) / np.sqrt(m2))


@jitable
def areal_density(n, sigma12, d):
    r"""The combination :math:`n\sigma_{12}^{d-1}` (inverse length).

    Evaluated as :math:`(n\sigma_{12})\sigma_{12}` for ``d = 3`` so that it is finite whenever
    the result is (e.g. :math:`n = 10^{300}`, :math:`\sigma_{12} = 10^{-200}`).

    Parameters
    ----------
    n : array_like
        Number density, units of length\ :sup:`-d`.
    sigma12 : array_like
        Units of length.
    d : int or float
        Spatial dimension (2 or 3; other values through a power).

    Returns
    -------
    ndarray
        Units of 1/length.

    Examples
    --------
    >>> areal_density(1e300, 1e-200, 3)
    1e-100
    """
    if d == 3:
        return (n * sigma12) * sigma12
    if d == 2:
        return n * sigma12
    return n * sigma12 ** (d - 1.0)


@jitable
def reference_frequency(n, sigma12, v0, d):
    r"""Reference collision frequency :math:`\nu_0 = \sqrt\pi\, n\sigma_{12}^{d-1}v_0`.

    Every starred (reduced) frequency of granmix is in units of :math:`\nu_0`.  The same form
    is used in ``d = 2`` (Garzó & Montanero's ``d``-dimensional papers omit the
    :math:`\sqrt\pi`; see ``docs/theory.md``, Sec. 1).

    Parameters
    ----------
    n : array_like
        Total number density, units of length\ :sup:`-d`.
    sigma12 : array_like
        :math:`(\sigma_1+\sigma_2)/2`, units of length.
    v0 : array_like
        Thermal speed (:func:`thermal_speed`), units of speed.
    d : int or float
        Spatial dimension.

    Returns
    -------
    ndarray
        Units of 1/time.

    References
    ----------
    GMD06, below Eq. (2.8).

    Examples
    --------
    >>> bool(abs(reference_frequency(1.0, 1.0, 2.0, 3) - 2 * np.sqrt(np.pi)) < 1e-15)
    True
    """
    return 1.7724538509055159 * v0 * areal_density(n, sigma12, d)


@jitable
def mean_free_path(n, sigma12, d):
    r"""Effective mean free path :math:`\ell_H = 1/(\sqrt{\pi}\, n\sigma_{12}^{d-1})` (GMD06 (5.2)).

    The unit of length of the stability analysis: reduced wave numbers are :math:`k\ell_H`,
    and :math:`\nu_0 = v_0/\ell_H`.

    Parameters
    ----------
    n : array_like
        Total number density, units of length\ :sup:`-d`.
    sigma12 : array_like
        :math:`(\sigma_1+\sigma_2)/2`, units of length.
    d : int or float
        Spatial dimension.

    Returns
    -------
    ndarray
        Units of length.

    References
    ----------
    GMD06, Eq. (5.2).

    Examples
    --------
    >>> bool(abs(mean_free_path(1.0, 1.0, 3) - 1 / np.sqrt(np.pi)) < 1e-15)
    True
    """
    return 1.0 / (1.7724538509055159 * areal_density(n, sigma12, d))


# ----------------------------------------------------------------------------------------
# a state, as a value
# ----------------------------------------------------------------------------------------


@dataclass(frozen=True)
class State:
    """A state of the mixture: the arguments of :func:`granmix.evaluate` as one value.

    Fields may be numbers or arrays (they broadcast); either ``alpha`` or all three of
    ``alpha11, alpha22, alpha12`` (:func:`resolve_restitution`).  Validation happens when the
    state is evaluated (:func:`granmix.evaluate`, :func:`granmix.fluxes`), under the error policy
    chosen there: ``granmix.evaluate(**state.arguments())``.

    Examples
    --------
    >>> s = State(mass_ratio=4.0, size_ratio=1.0, x1=0.2, alpha=0.9)
    >>> s.inputs()["alpha12"], s.inputs()["T"]
    (0.9, 1.0)
    """

    mass_ratio: object
    size_ratio: object
    x1: object
    alpha11: object = None
    alpha22: object = None
    alpha12: object = None
    alpha: object = None
    m2: object = 1.0
    sigma2: object = 1.0
    n: object = 1.0
    T: object = 1.0

    def inputs(self) -> dict:
        """The ten inputs of :data:`INPUT_NAMES` (restitution rule applied; not validated)."""
        alphas, _ = resolve_restitution(self.alpha, self.alpha11, self.alpha22, self.alpha12)
        return dict(mass_ratio=self.mass_ratio, size_ratio=self.size_ratio, x1=self.x1, **alphas, m2=self.m2,
                    sigma2=self.sigma2, n=self.n, T=self.T)

    def arguments(self) -> dict:
        """The keyword arguments of :func:`granmix.evaluate` for this state, as given
        (``alpha`` or ``alpha11, alpha22, alpha12``): ``granmix.evaluate(**s.arguments())``."""
        alpha_kw = ({"alpha": self.alpha} if self.alpha is not None else
                    dict(alpha11=self.alpha11, alpha22=self.alpha22, alpha12=self.alpha12))
        return dict(mass_ratio=self.mass_ratio, size_ratio=self.size_ratio, x1=self.x1, **alpha_kw, m2=self.m2,
                    sigma2=self.sigma2, n=self.n, T=self.T)
