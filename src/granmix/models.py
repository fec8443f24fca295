r"""Approximation models: which truncation of the Chapman–Enskog solution produced a number.

Every result of granmix is computed in one explicitly named approximation, recorded in the
result's ``attrs`` (in the way Cantera names its transport models), never in global state.
An :class:`Approximation` has four fields:

``dimension``
    2 (disks) or 3 (spheres).
``sonine_order``
    The Sonine truncation of the Chapman–Enskog distributions.  ``None`` (default) is the
    scheme of GMD06, named ``"GMD06"``: *first Sonine for the mass flux and the shear
    viscosity, second Sonine for the heat flux* (with the first-Sonine mass parts).  Integer
    orders ``N >= 1`` (the same order for every flux) are reserved for the converged theory
    and not implemented yet.
``hcs_order``
    The description of the homogeneous cooling state: ``0`` Maxwellian reference
    distributions, :math:`c_i = 0` (GMD06 Appendix A, ``"Maxwellian-HCS"``); ``1`` (default)
    first-Sonine distributions with the fourth cumulants :math:`c_i` solved and kept to first
    order (``"cumulant-HCS"``, GMD06's solid curves).  Orders ``K >= 2`` are reserved.
    ``cumulants=True/False`` is the documented alias of ``hcs_order=1/0``.
``equipartition``
    ``True`` forces :math:`T_1 = T_2 = T` (:math:`\gamma = 1`) with the global cooling rate
    :math:`\zeta^* = x_1\zeta_1^* + x_2\zeta_2^*` (GMD06 Fig. 3, dashed lines).

Named presets (:data:`MODELS`) fix the scheme and the HCS order; ``dimension`` and
``equipartition`` are chosen separately.

>>> m = Approximation()
>>> m.name
'GMD06, cumulant-HCS, d=3'
>>> Approximation.resolve(cumulants=False, dimension=2).name
'GMD06, Maxwellian-HCS, d=2'

References
----------
.. [GMD06] V. Garzó, J. M. Montanero and J. W. Dufty, Phys. Fluids 18, 083305 (2006).
"""

from __future__ import annotations

from dataclasses import asdict, dataclass, fields

from .inputs import NU0_DEFINITION, check_bool, check_dimension, check_int

__all__ = ["Approximation", "MODELS", "SONINE_SCHEMES", "HCS_ORDERS"]

SONINE_SCHEMES: dict = {
    None: ("GMD06", "first Sonine for mass flux and viscosity, second Sonine for heat flux (GMD06)"),
}
"""Implemented Chapman–Enskog truncations: ``sonine_order -> (name, description)``."""

HCS_ORDERS: dict = {
    0: ("Maxwellian-HCS", "Maxwellian reference distributions, c_i = 0 (GMD06 Appendix A)"),
    1: ("cumulant-HCS", "first-Sonine HCS distributions, fourth cumulants c_i to first order"),
}
"""Implemented descriptions of the HCS: ``hcs_order -> (name, description)``."""

_KEYWORDS = ("dimension", "sonine_order", "hcs_order", "cumulants", "equipartition")


@dataclass(frozen=True)
class Approximation:
    r"""One approximation of the theory (see the module docstring).

    Parameters
    ----------
    dimension : {3, 2}
        Spheres or disks.
    sonine_order : None or int
        ``None``: the GMD06 scheme (the only one implemented).
    hcs_order : {1, 0}
        ``1``: HCS cumulants to first order; ``0``: Maxwellian HCS.
    equipartition : bool
        Force :math:`\gamma = 1`.

    Raises
    ------
    ValueError
        For a wrong type (``cumulants="False"``, ``dimension=3.0``, ``hcs_order=True``) or an
        unsupported value.

    Examples
    --------
    >>> Approximation(hcs_order=0).cumulants
    False
    >>> Approximation(sonine_order=2)
    Traceback (most recent call last):
    ...
    ValueError: invalid sonine_order=2: not implemented (supported: None = GMD06 scheme)
    """

    dimension: int = 3
    sonine_order: int | None = None
    hcs_order: int = 1
    equipartition: bool = False

    def __post_init__(self):
        object.__setattr__(self, "dimension", check_dimension(self.dimension))
        if self.sonine_order is not None:
            object.__setattr__(self, "sonine_order", check_int("sonine_order", self.sonine_order, 1))
        if self.sonine_order not in SONINE_SCHEMES:
            supported = ", ".join("None = GMD06 scheme" if k is None else str(k) for k in SONINE_SCHEMES)
            raise ValueError(f"invalid sonine_order={self.sonine_order!r}: not implemented (supported: {supported})")
        object.__setattr__(self, "hcs_order", check_int("hcs_order", self.hcs_order, 0))
        if self.hcs_order not in HCS_ORDERS:
            raise ValueError(f"invalid hcs_order={self.hcs_order!r}: not implemented (supported: "
                             + ", ".join(f"{k} = {v[0]}" for k, v in HCS_ORDERS.items()) + ")")
        object.__setattr__(self, "equipartition", check_bool("equipartition", self.equipartition))

    # -- aliases and names ----------------------------------------------------------------

    @property
    def cumulants(self) -> bool:
        """``True`` when the HCS distributions carry cumulants (``hcs_order >= 1``)."""
        return self.hcs_order >= 1

    @property
    def scheme(self) -> str:
        """Name of the Chapman–Enskog truncation (``"GMD06"`` or ``"Sonine-N"``)."""
        return SONINE_SCHEMES[self.sonine_order][0]

    @property
    def name(self) -> str:
        """Short unique name, e.g. ``"GMD06, cumulant-HCS, d=3"`` (``", equipartition"`` appended)."""
        text = f"{self.scheme}, {HCS_ORDERS[self.hcs_order][0]}, d={self.dimension}"
        return text + (", equipartition" if self.equipartition else "")

    @property
    def description(self) -> str:
        """One sentence saying what the approximation is."""
        geometry = "hard spheres (d = 3)" if self.dimension == 3 else "hard disks (d = 2)"
        text = (f"{SONINE_SCHEMES[self.sonine_order][1]}; {HCS_ORDERS[self.hcs_order][1]}; {geometry}")
        return text + ("; equipartition imposed (T1 = T2)" if self.equipartition else "")

    # -- construction from user options --------------------------------------------------

    @classmethod
    def resolve(cls, model=None, *, dimension=None, sonine_order=None, hcs_order=None, cumulants=None,
                equipartition=None) -> "Approximation":
        """The approximation selected by a model and/or keyword options.

        Parameters
        ----------
        model : Approximation, str or None
            An :class:`Approximation` (then no other option may be given), the name of a
            preset of :data:`MODELS` (which fixes ``sonine_order`` and ``hcs_order``), or
            ``None`` (the defaults).
        dimension, sonine_order, hcs_order, equipartition
            Fields of :class:`Approximation`; ``None`` means "not given".
        cumulants : bool or None
            Alias: ``True`` is ``hcs_order=1`` (or consistent with any ``hcs_order >= 1``),
            ``False`` is ``hcs_order=0``.

        Raises
        ------
        ValueError
            For an invalid or unsupported value, an unknown preset, or options that
            contradict each other or the model (``cumulants=True, hcs_order=0``).

        Examples
        --------
        >>> Approximation.resolve("GMD06-Maxwellian", dimension=2).name
        'GMD06, Maxwellian-HCS, d=2'
        >>> Approximation.resolve(cumulants=True, hcs_order=0)
        Traceback (most recent call last):
        ...
        ValueError: cumulants=True contradicts hcs_order=0 (cumulants=True/False is hcs_order=1/0)
        """
        given = {k: v for k, v in dict(dimension=dimension, sonine_order=sonine_order, hcs_order=hcs_order,
                                       equipartition=equipartition).items() if v is not None}
        if cumulants is not None:
            cumulants = check_bool("cumulants", cumulants)
            if "hcs_order" in given:
                order = check_int("hcs_order", given["hcs_order"], 0)
                if cumulants != (order >= 1):
                    raise ValueError(f"cumulants={cumulants} contradicts hcs_order={order} "
                                     "(cumulants=True/False is hcs_order=1/0)")
            else:
                given["hcs_order"] = 1 if cumulants else 0
        if model is None:
            return cls(**given)
        if isinstance(model, Approximation):
            if given:
                raise ValueError(f"give either model= or the options {', '.join(sorted(given))}, not both")
            return model
        if not isinstance(model, str) or model not in MODELS:
            raise ValueError(f"invalid model={model!r}: choose an Approximation or one of "
                             + ", ".join(repr(k) for k in MODELS))
        preset = MODELS[model]
        for key in ("sonine_order", "hcs_order"):
            if key in given and given[key] != getattr(preset, key):
                raise ValueError(f"{key}={given[key]!r} contradicts model={model!r} "
                                 f"({key}={getattr(preset, key)!r})")
        return cls(**{**asdict(preset), **given})

    # -- records ---------------------------------------------------------------------------

    def attrs(self) -> dict:
        """Attributes recording this approximation in a result (netCDF-compatible values)."""
        return {
            "model": self.name,
            "model_description": self.description,
            "dimension": int(self.dimension),
            "sonine_order": self.scheme if self.sonine_order is None else int(self.sonine_order),
            "hcs_order": int(self.hcs_order),
            "cumulants": int(self.cumulants),
            "equipartition": int(self.equipartition),
            "sonine": SONINE_SCHEMES[self.sonine_order][1],
            "nu0": NU0_DEFINITION,
        }

    @classmethod
    def from_attrs(cls, attrs) -> "Approximation":
        """The approximation recorded by :meth:`attrs` (e.g. in ``result.attrs``).

        >>> m = Approximation(dimension=2, hcs_order=0, equipartition=True)
        >>> Approximation.from_attrs(m.attrs()) == m
        True
        """
        order = attrs.get("sonine_order", "GMD06")
        return cls(dimension=int(attrs.get("dimension", 3)),
                   sonine_order=None if isinstance(order, str) else int(order),
                   hcs_order=int(attrs.get("hcs_order", attrs.get("cumulants", 1))),
                   equipartition=bool(attrs.get("equipartition", 0)))

    def options(self) -> dict:
        """The fields as keyword options of :func:`granmix.evaluate`."""
        return {f.name: getattr(self, f.name) for f in fields(self)}

    def kernel_args(self) -> tuple:
        """Arguments of the compiled kernel: ``(d, sonine_code, hcs_order, equipartition)``.

        ``d`` is a float, ``sonine_code`` an int with ``0`` = the GMD06 scheme and ``N`` the
        Sonine order ``N``.
        """
        return (float(self.dimension), 0 if self.sonine_order is None else int(self.sonine_order),
                int(self.hcs_order), bool(self.equipartition))


MODELS: dict = {
    "GMD06": Approximation(),
    "GMD06-Maxwellian": Approximation(hcs_order=0),
}
"""Named presets: the GMD06 scheme with the cumulant HCS (GMD06's solid curves, the default)
and with the Maxwellian HCS (GMD06 Appendix A, dashed curves)."""
