r"""Small typed records passed between the stages of the compiled kernel.

Each record is a :class:`typing.NamedTuple` of floats.  The same classes are used by the
compiled kernel (numba types them as named tuples, so a stage's output can be returned to
Python unchanged) and from Python (fields may then be NumPy arrays).  The data flow is

``Mixture`` (+ ``Units``) → :class:`HCSState` → :class:`Transport` → :class:`Reduced`,
:class:`Dimensional` → analyses (:class:`granmix.analyses.kernel.Analyses`).

:class:`HCSState` and :class:`Transport` are the two contracts between the stages: any
description of the homogeneous cooling state must produce an :class:`HCSState`, and any
solution of the Chapman–Enskog equations (the GMD06 scheme of
:func:`granmix.theory.kernel.gmd06_transport`, or a Sonine solver of any order) must produce
a :class:`Transport`; everything downstream consumes only these two records, the mixture and
the units.  Fields are added at the end (the kernel's output table refers to them by name).

Normalizations (GMD06 = Garzó, Montanero & Dufty, Phys. Fluids 18, 083305 (2006)):
starred quantities are reduced with :math:`\nu_0 = \sqrt\pi\, n\sigma_{12}^{d-1}v_0`; the
``*_k`` coefficients are the brackets of GMD06 Eqs. (2.12)–(2.14) and (A22.1):
:math:`D'' = \frac{n}{(m_1+m_2)\nu_0}D''_k`, :math:`L = \frac{T}{(m_1+m_2)\nu_0}L_k`,
:math:`\lambda = \frac{nT}{(m_1+m_2)\nu_0}\lambda_k`, :math:`\eta = \frac{nT}{\nu_0}\eta_k`.
"""

from __future__ import annotations

from typing import NamedTuple

__all__ = ["HCSState", "CollisionFrequencies", "MassFlux", "HeatFlux", "Viscosity", "Transport", "Reduced",
           "Dimensional", "GMD06Details"]


class HCSState(NamedTuple):
    r"""Homogeneous cooling state at one point, with the exact :math:`x_1`-derivatives.

    All derivatives are :math:`(\partial/\partial x_1)_{p,T}`; all fields dimensionless.
    """

    gamma: float
    r""":math:`\gamma = T_1/T_2` (GMD06 (A2))."""
    gamma1: float
    r""":math:`\gamma_1 = T_1/T` (GMD06 (2.11a))."""
    gamma2: float
    r""":math:`\gamma_2 = T_2/T`."""
    zeta: float
    r"""Reduced cooling rate :math:`\zeta^* = \zeta/\nu_0`."""
    c1: float
    """Fourth cumulant of species 1 (:math:`c = 2a_2`; 0 for the Maxwellian HCS)."""
    c2: float
    """Fourth cumulant of species 2."""
    dgamma: float
    r""":math:`\partial\gamma/\partial x_1`."""
    dgamma1: float
    r""":math:`\partial\gamma_1/\partial x_1`."""
    dgamma2: float
    r""":math:`\partial\gamma_2/\partial x_1`."""
    dzeta: float
    r""":math:`\partial\zeta^*/\partial x_1`."""
    dc1: float
    r""":math:`\partial c_1/\partial x_1`."""
    dc2: float
    r""":math:`\partial c_2/\partial x_1`."""
    a3_1: float = 0.0
    r"""Sonine coefficient :math:`a_{3,1}` (HCS order :math:`K \ge 2`; 0 below; this and the
    following fields default to 0 when built from Python)."""
    a3_2: float = 0.0
    r""":math:`a_{3,2}`."""
    a4_1: float = 0.0
    r""":math:`a_{4,1}` (:math:`K \ge 3`)."""
    a4_2: float = 0.0
    r""":math:`a_{4,2}`."""
    a5_1: float = 0.0
    r""":math:`a_{5,1}` (:math:`K \ge 4`)."""
    a5_2: float = 0.0
    r""":math:`a_{5,2}`."""
    da3_1: float = 0.0
    r""":math:`\partial a_{3,1}/\partial x_1`."""
    da3_2: float = 0.0
    da4_1: float = 0.0
    da4_2: float = 0.0
    da5_1: float = 0.0
    da5_2: float = 0.0


class CollisionFrequencies(NamedTuple):
    r"""Reduced collision frequencies of the GMD06 scheme (units of :math:`\nu_0`).

    :math:`\nu^*` (mass flux, first Sonine, GMD06 (A4)); :math:`\nu_{ij}`, :math:`\tau_{ij}`
    (heat flux, second Sonine, (A11)–(A13)); :math:`\lambda_{ij}` (shear viscosity, (A25)–(A26)).
    """

    nu_star: float
    nu11: float
    nu12: float
    nu21: float
    nu22: float
    tau12: float
    tau21: float
    lam11: float
    lam12: float
    lam21: float
    lam22: float


class MassFlux(NamedTuple):
    """Reduced mass-flux coefficients, first Sonine (GMD06 (2.8)–(2.11))."""

    nu_star: float
    D_star: float
    Dp_star: float
    Dprime_star: float


class HeatFlux(NamedTuple):
    """Second-Sonine heat flux of the GMD06 scheme: sources, Sonine coefficients, determinants.

    ``y1..y6`` are the right-hand side :math:`Y` and ``d1, d2, l1, l2, lam1, lam2`` the
    solution :math:`X` of GMD06 (A5)–(A9); ``delta_a, delta_b`` the two block determinants
    (:func:`granmix.theory.transport.heat_flux_solve`); ``Dpp_k, L_k, lambda_k`` the
    combinations of (2.12)–(2.14).
    """

    y1: float
    y2: float
    y3: float
    y4: float
    y5: float
    y6: float
    d1: float
    d2: float
    l1: float
    l2: float
    lam1: float
    lam2: float
    delta_a: float
    delta_b: float
    Dpp_k: float
    L_k: float
    lambda_k: float


class Viscosity(NamedTuple):
    r"""Shear viscosity, first Sonine: :math:`\eta_k = \eta\nu_0/(nT)` (GMD06 (A22.1)) and the
    determinant of its 2x2 system."""

    eta_k: float
    det: float


class Transport(NamedTuple):
    """The reduced Navier–Stokes transport coefficients: the output of every transport solver.

    ``D_star, Dp_star, Dprime_star`` as in GMD06 (2.8); ``Dpp_k, L_k, lambda_k, eta_k`` in the
    normalization of the module docstring; ``nu_star`` the first-Sonine mass-flux collision
    frequency (reported, and used by the first-Sonine Onsager measure :math:`P`).
    """

    nu_star: float
    D_star: float
    Dp_star: float
    Dprime_star: float
    Dpp_k: float
    L_k: float
    lambda_k: float
    eta_k: float


class Reduced(NamedTuple):
    r"""Derived coefficients in reduced form (computed from :class:`Transport` only, so that they
    do not depend on the unit system).

    ``Dpp_star, L_star, lambda_star, eta_star``: GMD06 (5.11)–(5.12); ``kappa_k, Lp_k,
    kappa_bar_k``: :math:`\kappa`, :math:`L_p`, :math:`\kappa + nL_p` in the units of
    :math:`\lambda` resp. :math:`L`; ``kappa_T``: the Dufour coefficient (2.19);
    ``Lp_star``: :math:`L_p^*` of GMD06 Fig. 6.
    """

    Dpp_star: float
    L_star: float
    lambda_star: float
    eta_star: float
    kappa_k: float
    kappa_T: float
    Lp_k: float
    Lp_star: float
    kappa_bar_k: float


class Dimensional(NamedTuple):
    r"""Dimensional coefficients in the units of :math:`m_2, \sigma_2, n, T` (GMD06 (2.1)–(2.20))."""

    D: float
    Dp: float
    Dprime: float
    Dpp: float
    L: float
    lam: float
    eta: float
    kappa: float
    L_p: float
    kappa_bar: float


class GMD06Details(NamedTuple):
    """Intermediate records of the GMD06 transport scheme (for inspection)."""

    collision: CollisionFrequencies
    mass_flux: MassFlux
    heat_flux: HeatFlux
    viscosity: Viscosity
