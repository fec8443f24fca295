r"""Reduced collision integrals of the Chapman–Enskog solution (first/second Sonine).

Each function returns a collision frequency in units of
:math:`\nu_0 = \sqrt{\pi}\, n\sigma_{12}^{d-1}v_0`, in the normalization of GMD06's
Appendix A (so that for ``d = 3`` and :math:`c_i = 0` they coincide with its Eqs.
(A4), (A11)–(A17), (A25)–(A26)), generalized to dimension :math:`d` and to reference
distributions with fourth cumulants :math:`c_i` (to first order).  The derivation, the
exact integrals they stand for, and their verification are in ``docs/theory.md``.

Every function takes the ordered pair :math:`(i, j)` as one
:class:`~granmix.theory.parameters.Pair` record (the pair :math:`(j, i)` is
:func:`~granmix.theory.parameters.swapped`) and uses :math:`t = \theta_i/\theta_j`,
:math:`u = 1 + t`, :math:`w = \mu_{ji}(1+\alpha_{ij})` and
:math:`P_d = \pi^{(d-2)/2}/\Gamma(d/2)` (2 for spheres, 1 for disks).
"""

from __future__ import annotations

import numpy as np

from .._jit import jitable
from .parameters import dimension_prefactor

__all__ = [
    "mass_collision_frequency",
    "heat_frequency_self",
    "heat_frequency_cross",
    "heat_mass_coupling",
    "viscosity_frequency_self",
    "viscosity_frequency_cross",
]


@jitable
def mass_collision_frequency(p, d):
    r"""Collision frequency :math:`\nu^*` of the mass flux (first Sonine approximation).

    .. math::

        \nu^* = \frac{2P_d}{d}(1+\alpha_{12})\Big(\frac{\theta_1+\theta_2}{\theta_1\theta_2}\Big)^{1/2}
        \Big[x_1\mu_{12} + x_2\mu_{21}
        - \frac{c_1 x_1\mu_{12}\theta_2^2 + c_2 x_2\mu_{21}\theta_1^2}{16(\theta_1+\theta_2)^2}\Big]

    For ``d = 3``, :math:`c_i = 0` this is GMD06 Eq. (A4), since
    :math:`\mu_{21}(1+\mu\delta)/(1+\delta) = x_1\mu_{12} + x_2\mu_{21}`.  It is symmetric
    under :math:`1 \leftrightarrow 2`.

    Parameters
    ----------
    p : Pair
        The pair :math:`(1, 2)`; uses ``x_i, x_j, mu_ij, mu_ji, alpha_ij, theta_i, theta_j,
        c_i, c_j``, all dimensionless.
    d : int or float
        Spatial dimension.

    Returns
    -------
    ndarray
        :math:`\nu^*`, dimensionless.

    References
    ----------
    GMD06 Eq. (A4); ``docs/theory.md``, Sec. 4.

    Examples
    --------
    Elastic, equal species: :math:`\nu^* = 4/3`, so that :math:`D^* = 3/4` ...

    >>> from granmix.theory.parameters import mixture, species_pair
    >>> p = species_pair(mixture(1.0, 1.0, 0.5, 1.0, 1.0, 1.0, 3), 2.0, 2.0, 0.0, 0.0)  # elastic, equal halves
    >>> round(float(mass_collision_frequency(p, 3)), 12)
    1.333333333333
    """
    s = p.theta_i + p.theta_j
    corr = (p.c_i * p.x_i * p.mu_ij * p.theta_j * p.theta_j + p.c_j * p.x_j * p.mu_ji * p.theta_i * p.theta_i) / (
        16.0 * s * s)
    return (
        2.0 * dimension_prefactor(d) / d * (1.0 + p.alpha_ij) * np.sqrt(s / (p.theta_i * p.theta_j))
        * (p.x_i * p.mu_ij + p.x_j * p.mu_ji - corr)
    )


# --- heat flux ---------------------------------------------------------------------------


@jitable
def _heat_kernel_L(t, w, d):
    # h_L^0, h_L^c : cross-collision part of the diagonal heat frequency
    u = 1.0 + t
    wu = w * u
    st = np.sqrt(t)
    su = np.sqrt(u)
    h0 = -(w / (4.0 * t * st * u * su)) * (
        12.0 * wu * wu - 3.0 * wu * (8.0 * t + 11.0) + 12.0 * t * t + 40.0 * t + 25.0
        - 3.0 * d * wu * u + 2.0 * d * u * (3.0 * t + 4.0)
    )
    hc = (3.0 * st * w / (64.0 * u**3 * su)) * (
        4.0 * wu * wu - wu * (8.0 * t - 1.0) + (2.0 * t - 1.0) * (2.0 * t - 3.0) - d * wu * u + 2.0 * d * t * u
    )
    return h0, hc


@jitable
def _heat_kernel_M(t, w, d):
    # h_M^0, h_M^c : off-diagonal heat frequency
    u = 1.0 + t
    wu = w * u
    st = np.sqrt(t)
    su = np.sqrt(u)
    h0 = 3.0 * st * w * (wu - 1.0) * (4.0 * wu + 1.0) / (4.0 * u * su)
    hc = -(st * w / (64.0 * u**3 * su)) * (
        12.0 * wu * wu - 9.0 * wu * (4.0 * t + 1.0) + 32.0 * t * t - 8.0 * t + 5.0 + 4.0 * d * u * u
    )
    return h0, hc


@jitable
def heat_frequency_self(p, d):
    r"""Diagonal heat-flux collision frequency :math:`\nu_{ii}` (second Sonine).

    .. math::

        \nu_{ii} = \frac{\sqrt2 P_d}{4d(d+2)}x_i s_{ii}\theta_i^{-1/2}(1+\alpha_{ii})
        \Big[11d+16-3(d+8)\alpha_{ii} + \frac{c_i}{64}\big(5d+4+3(d-4)\alpha_{ii}\big)\Big]
        - \frac{4P_d}{d(d+2)}x_j\,\theta_i\theta_j^{-3/2}\big[h_L^0(t,w) + c_j h_L^c(t,w)\big]

    It is the projection :math:`\nu_{ii} \propto \int S_i\mathbf{V}\cdot\mathcal{L}_i
    (f_{i,M}S_i\mathbf{V})` with :math:`S_i = m_iV^2/2 - (d+2)T_i/2`; for ``d = 3``,
    :math:`c = 0` it equals GMD06 Eq. (A12) (with its :math:`E` and :math:`A`,
    Eqs. (A14), (A16)).  The kernels :math:`h_L` are listed in ``docs/theory.md``.

    Parameters
    ----------
    p : Pair
        The ordered pair :math:`(i, j)`; uses ``x_i, x_j, s_ii, theta_i, theta_j, alpha_ii,
        alpha_ij, mu_ji, c_i, c_j``, all dimensionless.
    d : int or float
        Spatial dimension.

    Returns
    -------
    ndarray
        Dimensionless.

    References
    ----------
    GMD06 Eqs. (A12), (A14), (A16); ``docs/theory.md``, Sec. 5.

    Examples
    --------
    One elastic gas split into two equal "species": :math:`\nu_{11} + \nu_{12}` is the
    one-component :math:`\nu_\kappa = 2/3` (in units of :math:`nT/\eta_0`), i.e. 16/15 in
    units of :math:`\nu_0`, whence :math:`\kappa = (75/64)\sqrt{T/\pi m}/\sigma^2`:

    >>> from granmix.theory.parameters import mixture, species_pair
    >>> p = species_pair(mixture(1.0, 1.0, 0.5, 1.0, 1.0, 1.0, 3), 2.0, 2.0, 0.0, 0.0)  # elastic, equal halves
    >>> round(float(heat_frequency_self(p, 3) + heat_frequency_cross(p, 3)), 12)
    1.066666666667
    """
    w = p.mu_ji * (1.0 + p.alpha_ij)
    t = p.theta_i / p.theta_j
    h0, hc = _heat_kernel_L(t, w, d)
    pd = dimension_prefactor(d)
    a = p.alpha_ii
    self_part = (
        np.sqrt(2.0) * pd / (4.0 * d * (d + 2.0)) * p.x_i * p.s_ii / np.sqrt(p.theta_i) * (1.0 + a)
        * (11.0 * d + 16.0 - 3.0 * (d + 8.0) * a + p.c_i / 64.0 * (5.0 * d + 4.0 + 3.0 * (d - 4.0) * a))
    )
    cross_part = -4.0 * pd / (d * (d + 2.0)) * p.x_j * p.theta_i / (p.theta_j * np.sqrt(p.theta_j)) * (
        h0 + p.c_j * hc)
    return self_part + cross_part


@jitable
def heat_frequency_cross(p, d):
    r"""Off-diagonal heat-flux collision frequency :math:`\nu_{ij}` (second Sonine).

    .. math::

        \nu_{ij} = -\frac{4P_d}{d(d+2)}\frac{\mu_{ji}}{\mu_{ij}}\,x_j\,\theta_i^{-1/2}
        t^{5/2}\big[h_M^0(t,w) + c_i h_M^c(t,w)\big]

    The coupling of species :math:`i`'s heat equation to the Sonine coefficient of
    species :math:`j` in GMD06's normalization; for ``d = 3``, :math:`c = 0` it equals
    GMD06 Eq. (A13) (with :math:`F` and :math:`B`, Eqs. (A15), (A17)).

    Parameters
    ----------
    p : Pair
        The ordered pair :math:`(i, j)`; uses ``x_j, mu_ij, mu_ji, alpha_ij, theta_i,
        theta_j, c_i``, all dimensionless.
    d : int or float
        Spatial dimension.

    Returns
    -------
    ndarray
        Dimensionless.

    References
    ----------
    GMD06 Eqs. (A13), (A15), (A17); ``docs/theory.md``, Sec. 5.

    Examples
    --------
    >>> from granmix.theory.parameters import mixture, species_pair
    >>> p = species_pair(mixture(1.0, 1.0, 0.5, 1.0, 1.0, 1.0, 3), 2.0, 2.0, 0.0, 0.0)  # elastic, equal halves
    >>> round(float(heat_frequency_cross(p, 3)), 12)
    -0.45
    """
    w = p.mu_ji * (1.0 + p.alpha_ij)
    t = p.theta_i / p.theta_j
    h0, hc = _heat_kernel_M(t, w, d)
    return -4.0 * dimension_prefactor(d) / (d * (d + 2.0)) * (p.mu_ji / p.mu_ij) * p.x_j / np.sqrt(p.theta_i) * (
        t * t * np.sqrt(t)
    ) * (h0 + p.c_i * hc)


@jitable
def _coupling_kernel_L(t, w, d):
    u = 1.0 + t
    wu = w * u
    st = np.sqrt(t)
    su = np.sqrt(u)
    k0 = -(w / (2.0 * t * st * su)) * (4.0 * wu * wu - d * wu * u + 2.0 * d * u - wu * (2.0 * t + 11.0) + 4.0 * t + 7.0)
    kc = -(st * w / (32.0 * u * u * su)) * (
        12.0 * wu * wu - 3.0 * d * wu * u - 2.0 * d * u - 3.0 * wu * (2.0 * t - 1.0) - 4.0 * t + 5.0
    )
    return k0, kc


@jitable
def _coupling_kernel_M(t, w, d):
    u = 1.0 + t
    wu = w * u
    st = np.sqrt(t)
    su = np.sqrt(u)
    k0 = (w / (2.0 * st * su)) * (4.0 * wu * wu - 9.0 * wu + 3.0)
    kc = (w / (32.0 * st * u * u * su)) * (
        12.0 * wu * wu + 4.0 * d * u * u - 9.0 * wu * (4.0 * t + 3.0) + 32.0 * t * t + 40.0 * t + 17.0
    )
    return k0, kc


@jitable
def heat_mass_coupling(p, d):
    r"""Heat–mass coupling frequency :math:`\tau_{ij}` (GMD06 Eq. (A11), generalized).

    The collision operator acting on the first-Sonine *mass* part of :math:`f^{(1)}`
    (:math:`\propto f_{k,M}\mathbf{V}`, with :math:`\mathbf{j}_2 = -\mathbf{j}_1`) projects
    onto the heat moment :math:`S_i\mathbf{V}` of species :math:`i` as

    .. math::

        \tau_{ij} = \frac{4}{d+2}\,\frac{\mu_{ji}^2\theta_i^3}{x_i}\,(\Omega_{ii} - \Omega_{ij}),

    .. math::

        \Omega_{ii} &= \frac{P_d}{d}x_is_{ii}\theta_i^{-3/2}\Big[\frac{\sqrt2}{4}(d+2)(1-\alpha_{ii}^2)
        - \frac{\sqrt2}{256}(1+\alpha_{ii})\big(13d+14+3(d-10)\alpha_{ii}\big)c_i\Big]
        - \frac{P_d}{d}x_j\theta_j^{-3/2}\big[k_L^0 + c_jk_L^c\big],\\
        \Omega_{ij} &= -\frac{P_d}{d}\frac{\mu_{ij}\theta_j}{\mu_{ji}\theta_i}x_i\theta_j^{-3/2}
        \big[k_M^0 + c_ik_M^c\big].

    In the heat-flux equations it appears as :math:`\tau_{ij} - \zeta^*/(x_i\gamma_i^2)`,
    the second term coming from the time derivative acting on the temperature inside
    :math:`S_i` (``docs/theory.md``).  For ``d = 3``, :math:`c = 0` this equals GMD06 Eq.
    (A11) (with :math:`A`, :math:`B` of Eqs. (A14)–(A15)).

    Parameters
    ----------
    p : Pair
        The ordered pair :math:`(i, j)`; uses ``x_i, x_j, s_ii, mu_ij, mu_ji, alpha_ii,
        alpha_ij, theta_i, theta_j, c_i, c_j``, all dimensionless.
    d : int or float
        Spatial dimension.

    Returns
    -------
    ndarray
        Dimensionless.

    References
    ----------
    GMD06 Eqs. (A11), (A14)–(A15); ``docs/theory.md``, Sec. 5.

    Examples
    --------
    Elastic mechanically equivalent species (the coupling that gives self-diffusion its
    higher Sonine corrections), :math:`\tau_{12} = 2/(15x_1)`:

    >>> from granmix.theory.parameters import mixture, species_pair
    >>> p = species_pair(mixture(1.0, 1.0, 0.5, 1.0, 1.0, 1.0, 3), 2.0, 2.0, 0.0, 0.0)  # elastic, equal halves
    >>> round(float(heat_mass_coupling(p, 3)), 12)
    0.266666666667
    """
    pd = dimension_prefactor(d)
    t = p.theta_i / p.theta_j
    w = p.mu_ji * (1.0 + p.alpha_ij)
    k0, kc = _coupling_kernel_L(t, w, d)
    m0, mc = _coupling_kernel_M(t, w, d)
    sq2 = np.sqrt(2.0)
    a = p.alpha_ii
    omega_ii = pd / d * p.x_i * p.s_ii / (p.theta_i * np.sqrt(p.theta_i)) * (
        sq2 / 4.0 * (d + 2.0) * (1.0 - a * a)
        - sq2 / 256.0 * (1.0 + a) * (13.0 * d + 14.0 + 3.0 * (d - 10.0) * a) * p.c_i
    ) - pd / d * p.x_j / (p.theta_j * np.sqrt(p.theta_j)) * (k0 + p.c_j * kc)
    omega_ij = -pd / d * (p.mu_ij * p.theta_j) / (p.mu_ji * p.theta_i) * p.x_i / (p.theta_j * np.sqrt(p.theta_j)) * (
        m0 + p.c_i * mc)
    return 4.0 / (d + 2.0) * p.mu_ji * p.mu_ji * p.theta_i**3 / p.x_i * (omega_ii - omega_ij)


# --- shear viscosity ---------------------------------------------------------------------


@jitable
def viscosity_frequency_self(p, d):
    r"""Diagonal viscosity collision frequency :math:`\lambda_{ii}` (GMD06 Eq. (A25)).

    .. math::

        \lambda_{ii} = \frac{\sqrt2P_d}{d(d+2)}x_is_{ii}\theta_i^{-1/2}(1+\alpha_{ii})
        (2d+3-3\alpha_{ii})\Big(1-\frac{c_i}{64}\Big)
        + \frac{2P_d}{d(d+2)}x_j\,w\,\theta_i^{-1/2}\Big\{u^{-1/2}\big[2(d+2)t + 2(d+3) - 3wu\big]
        + \frac{t^2}{16}u^{-5/2}\big[3wu - 2(d+2)t - 2(d-1)\big]c_j\Big\}

    Projection of the linearized collision operator on :math:`R_i = m_i(\mathbf{VV} -
    V^2\mathsf{I}/d)`; for ``d = 3``, :math:`c = 0` it is GMD06 Eq. (A25).

    Parameters
    ----------
    p : Pair
        The ordered pair :math:`(i, j)`; uses ``x_i, x_j, s_ii, theta_i, theta_j, alpha_ii,
        alpha_ij, mu_ji, c_i, c_j``, all dimensionless.
    d : int or float
        Spatial dimension.

    Returns
    -------
    ndarray
        Dimensionless.

    References
    ----------
    GMD06 Eq. (A25); ``docs/theory.md``, Sec. 6.

    Examples
    --------
    Elastic one-component gas split into two equal halves:

    >>> from granmix.theory.parameters import mixture, species_pair
    >>> p = species_pair(mixture(1.0, 1.0, 0.5, 1.0, 1.0, 1.0, 3), 2.0, 2.0, 0.0, 0.0)  # elastic, equal halves
    >>> round(float(viscosity_frequency_self(p, 3) + viscosity_frequency_cross(p, 3)), 12)   # = 8/5
    1.6
    """
    pd = dimension_prefactor(d)
    t = p.theta_i / p.theta_j
    u = 1.0 + t
    w = p.mu_ji * (1.0 + p.alpha_ij)
    su = np.sqrt(u)
    a = p.alpha_ii
    self_part = (
        np.sqrt(2.0) * pd / (d * (d + 2.0)) * p.x_i * p.s_ii / np.sqrt(p.theta_i) * (1.0 + a)
        * (2.0 * d + 3.0 - 3.0 * a) * (1.0 - p.c_i / 64.0)
    )
    cross_part = 2.0 * pd / (d * (d + 2.0)) * p.x_j * w / np.sqrt(p.theta_i) * (
        (2.0 * (d + 2.0) * t + 2.0 * (d + 3.0) - 3.0 * w * u) / su
        + t * t / (16.0 * u * u * su) * (3.0 * w * u - 2.0 * (d + 2.0) * t - 2.0 * (d - 1.0)) * p.c_j
    )
    return self_part + cross_part


@jitable
def viscosity_frequency_cross(p, d):
    r"""Off-diagonal viscosity collision frequency :math:`\lambda_{ij}` (GMD06 Eq. (A26)).

    .. math::

        \lambda_{ij} = \frac{2P_d}{d(d+2)}\,x_j\frac{\mu_{ji}^2}{\mu_{ij}}(1+\alpha_{ij})\,
        t^2\theta_i^{-1/2}\Big\{u^{-1/2}(2-3wu) + \frac{u^{-5/2}}{16}(3wu-8t-2)\,c_i\Big\}

    For ``d = 3``, :math:`c = 0` it is GMD06 Eq. (A26).

    Parameters
    ----------
    p : Pair
        The ordered pair :math:`(i, j)`; uses ``x_j, mu_ij, mu_ji, alpha_ij, theta_i,
        theta_j, c_i``, all dimensionless.
    d : int or float
        Spatial dimension.

    Returns
    -------
    ndarray
        Dimensionless.

    References
    ----------
    GMD06 Eq. (A26); ``docs/theory.md``, Sec. 6.

    Examples
    --------
    >>> from granmix.theory.parameters import mixture, species_pair
    >>> p = species_pair(mixture(1.0, 1.0, 0.5, 1.0, 1.0, 1.0, 3), 2.0, 2.0, 0.0, 0.0)  # elastic, equal halves
    >>> round(float(viscosity_frequency_cross(p, 3)), 12)
    -0.266666666667
    """
    pd = dimension_prefactor(d)
    t = p.theta_i / p.theta_j
    u = 1.0 + t
    w = p.mu_ji * (1.0 + p.alpha_ij)
    su = np.sqrt(u)
    return 2.0 * pd / (d * (d + 2.0)) * p.x_j * (p.mu_ji * p.mu_ji / p.mu_ij) * (1.0 + p.alpha_ij) * t * t / np.sqrt(
        p.theta_i
    ) * ((2.0 - 3.0 * w * u) / su + (3.0 * w * u - 8.0 * t - 2.0) * p.c_i / (16.0 * u * u * su))
