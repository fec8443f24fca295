r"""Approximation models: which truncation of the Chapman–Enskog solution produced a number.

Every result of granmix is computed in one explicitly named approximation, recorded in the
result's ``attrs`` (in the way Cantera names its transport models), never in global state.
An :class:`Approximation` has four fields:

``dimension``
    2 (disks) or 3 (spheres).
``sonine_order``
    The Sonine truncation of the Chapman–Enskog distributions.  ``None`` (default) is the
    scheme of GMD06, named ``"GMD06"``: *first Sonine for the mass flux and the shear
    viscosity, second Sonine for the heat flux* (with the first-Sonine mass parts).  An
    integer ``N`` (1 <= N <= :data:`SONINE_ORDER_MAX`, named ``"Sonine-N"``) is the
    consistent ``N``-th Sonine approximation of every flux (``docs/theory.md`` §13).
``hcs_order``
    The description of the homogeneous cooling state: ``0`` Maxwellian reference
    distributions, :math:`c_i = 0` (GMD06 Appendix A, ``"Maxwellian-HCS"``); ``1`` (default)
    first-Sonine distributions with the fourth cumulants :math:`c_i` (``"cumulant-HCS"``,
    GMD06's solid curves); ``K >= 2`` (up to :data:`HCS_ORDER_MAX`, ``"Sonine-HCS-K"``) the
    Sonine coefficients :math:`a_2 \dots a_{K+1}` of each species (``docs/theory.md`` §14).
    ``cumulants=True/False`` is the documented alias of ``hcs_order=1/0``.
``hcs_closure``
    How the moment equations of the HCS are truncated: ``"linear"`` (every product of Sonine
    coefficients dropped; with ``hcs_order <= 1`` this is GMD06), ``"quadratic"`` (second
    order kept) or ``"full"`` (the truncated equations as they stand).  ``None`` (default)
    selects ``"linear"`` for ``hcs_order <= 1`` and :data:`HCS_CLOSURE_DEFAULT` above.
``equipartition``
    ``True`` forces :math:`T_1 = T_2 = T` (:math:`\gamma = 1`) with the global cooling rate
    :math:`\zeta^* = x_1\zeta_1^* + x_2\zeta_2^*` (GMD06 Fig. 3, dashed lines).

Named presets (:data:`MODELS`) fix the scheme and the HCS order; ``dimension`` and
``equipartition`` are chosen separately.

The default reproduces [GMD06]_.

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

__all__ = ["Approximation", "MODELS", "SONINE_SCHEMES", "HCS_ORDERS", "HCS_CLOSURES", "SONINE_ORDER_MAX",
           "HCS_ORDER_MAX", "HCS_CLOSURE_DEFAULT"]

#: highest Sonine order of the Chapman–Enskog solver
SONINE_ORDER_MAX = 40
#: highest order of the HCS (Sonine coefficients a_2 ... a_{K+1})
HCS_ORDER_MAX = 4
#: closure used by default for hcs_order >= 2: "linear", chosen by comparison with DSMC
#: (docs/dsmc.md, "HCS against the HCS order and the closure": as close to or closer than the
#: quadratic/full closures in gamma and c_i at 12 states, and a unique root)
HCS_CLOSURE_DEFAULT = "linear"

SONINE_SCHEMES: dict = {
    None: ("GMD06", "first Sonine for mass flux and viscosity, second Sonine for heat flux (GMD06)"),
    **{n: (f"Sonine-{n}", f"{n} Sonine polynomial{'s' if n > 1 else ''} per species for every flux "
                          "(consistent Chapman-Enskog approximation of order " + str(n) + ")")
       for n in range(1, SONINE_ORDER_MAX + 1)},
}
"""Implemented Chapman–Enskog truncations: ``sonine_order -> (name, description)``."""

HCS_ORDERS: dict = {
    0: ("Maxwellian-HCS", "Maxwellian reference distributions, c_i = 0 (GMD06 Appendix A)"),
    1: ("cumulant-HCS", "first-Sonine HCS distributions, fourth cumulants c_i"),
    **{k: (f"Sonine-HCS-{k}", f"HCS distributions with Sonine coefficients a_2 ... a_{k + 1} per species")
       for k in range(2, HCS_ORDER_MAX + 1)},
}
"""Implemented descriptions of the HCS: ``hcs_order -> (name, description)``."""

HCS_CLOSURES: dict = {
    "linear": (0, "moment equations linear in the Sonine coefficients"),
    "quadratic": (1, "moment equations to second order in the Sonine coefficients"),
    "full": (2, "truncated moment equations as they stand"),
}
"""Closures of the HCS moment equations: ``name -> (kernel code, description)``
(codes of :mod:`granmix.theory.sonine.hcs`)."""

_KEYWORDS = ("dimension", "sonine_order", "hcs_order", "hcs_closure", "cumulants", "equipartition")


@dataclass(frozen=True)
class Approximation:
    r"""One approximation of the theory (see the module docstring).

    Parameters
    ----------
    dimension : {3, 2}
        Spheres or disks.
    sonine_order : None or int
        ``None``: the GMD06 scheme (the only one implemented).
    hcs_order : int
        ``1``: HCS cumulants; ``0``: Maxwellian HCS; ``K >= 2``: Sonine coefficients up to
        order ``K + 1``.
    hcs_closure : {None, "linear", "quadratic", "full"}
        Closure of the HCS moment equations (``None``: the default for ``hcs_order``).
    equipartition : bool
        Force :math:`\gamma = 1` (``hcs_order <= 1`` with the linear closure only).

    Raises
    ------
    ValueError
        For a wrong type (``cumulants="False"``, ``dimension=3.0``, ``hcs_order=True``) or an
        unsupported value.

    Examples
    --------
    >>> Approximation(hcs_order=0).cumulants
    False
    >>> Approximation(sonine_order=4).name
    'Sonine-4, cumulant-HCS, d=3'
    >>> Approximation(sonine_order=0)
    Traceback (most recent call last):
    ...
    ValueError: invalid sonine_order=0: must be an integer in [1, 40] (or None = GMD06 scheme)
    """

    dimension: int = 3
    sonine_order: int | None = None
    hcs_order: int = 1
    hcs_closure: str | None = None
    equipartition: bool = False

    def __post_init__(self):
        object.__setattr__(self, "dimension", check_dimension(self.dimension))
        if self.sonine_order is not None:
            try:
                n = check_int("sonine_order", self.sonine_order, 1)
            except ValueError:
                n = None
            if n is None or n not in SONINE_SCHEMES:
                raise ValueError(f"invalid sonine_order={self.sonine_order!r}: must be an integer in "
                                 f"[1, {SONINE_ORDER_MAX}] (or None = GMD06 scheme)")
            object.__setattr__(self, "sonine_order", n)
        object.__setattr__(self, "hcs_order", check_int("hcs_order", self.hcs_order, 0))
        if self.hcs_order not in HCS_ORDERS:
            raise ValueError(f"invalid hcs_order={self.hcs_order!r}: must be an integer in [0, {HCS_ORDER_MAX}] ("
                             + ", ".join(f"{k} = {v[0]}" for k, v in HCS_ORDERS.items() if k <= 2) + ", ...)")
        closure = self.hcs_closure
        if closure is None:
            closure = "linear" if self.hcs_order <= 1 else HCS_CLOSURE_DEFAULT
        if not isinstance(closure, str) or closure not in HCS_CLOSURES:
            raise ValueError(f"invalid hcs_closure={self.hcs_closure!r}: must be one of "
                             + ", ".join(repr(k) for k in HCS_CLOSURES) + " (or None = default)")
        object.__setattr__(self, "hcs_closure", closure)
        object.__setattr__(self, "equipartition", check_bool("equipartition", self.equipartition))
        if self.equipartition and not self.gmd06_hcs:
            raise ValueError("equipartition=True is implemented for hcs_order <= 1 with the linear closure only "
                             f"(got hcs_order={self.hcs_order}, hcs_closure={self.hcs_closure!r})")

    @property
    def gmd06_hcs(self) -> bool:
        """``True`` for the HCS of GMD06 (Maxwellian or linear first-Sonine cumulants)."""
        return self.hcs_order <= 1 and self.hcs_closure == "linear"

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
        hcs = HCS_ORDERS[self.hcs_order][0]
        if self.hcs_order >= 1 and self.hcs_closure != "linear":
            hcs += f" ({self.hcs_closure})"
        text = f"{self.scheme}, {hcs}, d={self.dimension}"
        return text + (", equipartition" if self.equipartition else "")

    @property
    def description(self) -> str:
        """One sentence saying what the approximation is."""
        geometry = "hard spheres (d = 3)" if self.dimension == 3 else "hard disks (d = 2)"
        hcs = HCS_ORDERS[self.hcs_order][1]
        if self.hcs_order >= 1:
            hcs += f" ({HCS_CLOSURES[self.hcs_closure][1]})"
        text = (f"{SONINE_SCHEMES[self.sonine_order][1]}; {hcs}; {geometry}")
        return text + ("; equipartition imposed (T1 = T2)" if self.equipartition else "")

    # -- construction from user options --------------------------------------------------

    @classmethod
    def resolve(cls, model=None, *, dimension=None, sonine_order=None, hcs_order=None, hcs_closure=None,
                cumulants=None, equipartition=None) -> "Approximation":
        """The approximation selected by a model and/or keyword options.

        Parameters
        ----------
        model : Approximation, str or None
            An :class:`Approximation` (then no other option may be given), the name of a
            preset of :data:`MODELS` (which fixes ``sonine_order`` and ``hcs_order``), or
            ``None`` (the defaults).
        dimension, sonine_order, hcs_order, hcs_closure, equipartition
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
                                       hcs_closure=hcs_closure, equipartition=equipartition).items()
                 if v is not None}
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
            "hcs_closure": self.hcs_closure,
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
                   hcs_closure=attrs.get("hcs_closure"),
                   equipartition=bool(attrs.get("equipartition", 0)))

    def options(self) -> dict:
        """The fields as keyword options of :func:`granmix.evaluate`."""
        return {f.name: getattr(self, f.name) for f in fields(self)}

    def kernel_args(self) -> tuple:
        """Arguments of the compiled kernel: ``(d, sonine_code, hcs_order, closure_code, equipartition)``.

        ``d`` is a float, ``sonine_code`` an int with ``0`` = the GMD06 scheme and ``N`` the
        Sonine order ``N``, ``closure_code`` the code of :data:`HCS_CLOSURES`.
        """
        return (float(self.dimension), 0 if self.sonine_order is None else int(self.sonine_order),
                int(self.hcs_order), HCS_CLOSURES[self.hcs_closure][0], bool(self.equipartition))

    @property
    def uses_sonine_solver(self) -> bool:
        """``True`` when the general Sonine solver (not GMD06's closed forms) computes the
        transport coefficients: any ``sonine_order``, or an HCS beyond GMD06's."""
        return self.sonine_order is not None or not self.gmd06_hcs

    def solver_orders(self) -> tuple:
        """``(N_c, M)``: orders of the work arrays of the Sonine solver (collision matrices of
        ``N_c`` polynomials, reference Sonine coefficients up to ``M``)."""
        nc = 2 if self.sonine_order is None else max(int(self.sonine_order), 1)
        m = 0 if self.hcs_order == 0 else self.hcs_order + 1
        return nc, m


MODELS: dict = {
    "GMD06": Approximation(),
    "GMD06-Maxwellian": Approximation(hcs_order=0),
}
"""Named presets: the GMD06 scheme with the cumulant HCS (GMD06's solid curves, the default)
and with the Maxwellian HCS (GMD06 Appendix A, dashed curves)."""
