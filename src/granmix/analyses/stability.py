r"""Linear stability of the homogeneous cooling state (GMD06 Sec. V).

Small perturbations of the HCS, in the dimensionless variables of GMD06 Eqs. (5.2)–(5.5)
(time :math:`\tau = \int\nu_H dt`, lengths in units of the mean free path
:math:`\ell_H = 1/(\sqrt{\pi}\, n_H\sigma_{12}^{d-1})`, so that :math:`k` is the reduced wave
number :math:`k\ell_H`), obey

* two (:math:`d-1` in general) degenerate transverse shear modes, Eq. (5.6),
  :math:`s_\perp(k) = \zeta^*/2 - \eta^*k^2`;
* four longitudinal modes, eigenvalues of
  :math:`M(k) = M^{(0)} + ikM^{(1)} + k^2M^{(2)}` acting on
  :math:`(\rho_k, \theta_k, \Pi_k, w_{k\parallel})`, Eqs. (5.7)–(5.10).

In :math:`d` dimensions the :math:`2/3` and :math:`5/3` of (5.9)–(5.10) are :math:`2/d` and
:math:`(d+2)/d`, and :math:`-\tfrac43\eta^*` is :math:`-\tfrac{2(d-1)}{d}\eta^*`.

Similarity by :math:`\mathrm{diag}(1,1,1,i)` maps :math:`M(k)` onto the real matrix
:math:`\tilde M(k) = M^{(0)} + k\tilde M^{(1)} + k^2M^{(2)}`; its characteristic polynomial
:math:`s^4 + a_3s^3 + a_2s^2 + a_1s + a_0` has real coefficients, and all longitudinal modes
decay iff the Routh–Hurwitz conditions :math:`a_3 > 0`, :math:`a_0 > 0`,
:math:`a_3a_2 - a_1 > 0`, :math:`(a_3a_2-a_1)a_1 - a_3^2a_0 > 0` hold.  The longitudinal
critical wave number :math:`k_\parallel^c` (largest :math:`k` with a growing longitudinal
mode) is located with these conditions, without eigenvalues.
"""

from __future__ import annotations

import math
from itertools import permutations
from typing import NamedTuple

import numpy as np

from .._jit import jitable
from ..inputs import mean_free_path, sigma12

__all__ = [
    "HydroCoefficients",
    "LongitudinalEntries",
    "hydro_coefficients",
    "hydrodynamic_matrices",
    "longitudinal_matrix_entries",
    "characteristic_coefficients",
    "hurwitz_margins",
    "transverse_mode",
    "transverse_critical_wavenumber",
    "longitudinal_modes",
    "critical_wavelength",
    "max_stable_box",
    "mean_free_path",  # re-exported from granmix.inputs
]


class HydroCoefficients(NamedTuple):
    r"""The reduced state and coefficients of the linearized hydrodynamics (GMD06 Sec. V).

    ``x1, mass_ratio``; ``zeta, dzeta`` (:math:`\zeta^*`, :math:`\partial\zeta^*/\partial
    x_1`); ``D_star, Dprime_star, Dp_star`` (GMD06 (2.8)); ``Dpp_star, L_star, lambda_star,
    eta_star`` (GMD06 (5.11)–(5.12)); all dimensionless.
    """

    x1: float
    mass_ratio: float
    zeta: float
    dzeta: float
    D_star: float
    Dprime_star: float
    Dp_star: float
    Dpp_star: float
    L_star: float
    lambda_star: float
    eta_star: float


class LongitudinalEntries(NamedTuple):
    """Non-trivial entries of the longitudinal matrices (:func:`longitudinal_matrix_entries`)."""

    q: float
    zeta: float
    g_theta: float
    g_pi: float
    g_w: float
    a: float
    b: float
    c: float
    e1: float
    e2: float
    e3: float
    f1: float
    f2: float
    f3: float
    h: float


@jitable
def longitudinal_matrix_entries(c, d):
    r"""Non-trivial entries of :math:`M^{(0)}, \tilde M^{(1)}, M^{(2)}` (GMD06 (5.8)–(5.10)).

    Returns the :class:`LongitudinalEntries` ``(q, zeta, g_theta, g_pi, g_w, a, b, c, e1, e2,
    e3, f1, f2, f3, h)`` defining (rows/columns :math:`\rho, \theta, \Pi, w_\parallel`)

    .. math::

        \tilde M(k) = \begin{pmatrix}
        -k^2a & -k^2b & -k^2c & 0\\
        -q - k^2e_1 & \frac{\zeta^*}{2} - k^2e_2 & -\zeta^* - k^2e_3 & g_\theta k\\
        -q - k^2f_1 & \frac{\zeta^*}{2} - k^2f_2 & -\zeta^* - k^2f_3 & g_\Pi k\\
        0 & 0 & -g_wk & \frac{\zeta^*}{2} - k^2h
        \end{pmatrix}

    with :math:`q = x_1\partial_{x_1}\zeta^*`, :math:`g_\theta = 2/d`, :math:`g_\Pi = (d+2)/d`,
    :math:`g_w = \mu_{12}/[2(x_1\mu+x_2)]`, :math:`m = (\mu x_1+x_2)/(1+\mu)`,
    :math:`r = (1-\mu)/[2(1+\mu)]`, :math:`a = mD^*/2`, :math:`b = mD'^*/(2x_1)`,
    :math:`c = mD_p^*/(2x_1)`, :math:`e_1 = x_1(\frac2dD''^* - rD^*)`,
    :math:`e_2 = \frac2d\lambda^* - rD'^*`, :math:`e_3 = \frac2dL^* - rD_p^*`,
    :math:`f_1 = \frac2dx_1D''^*`, :math:`f_2 = \frac2d\lambda^*`, :math:`f_3 = \frac2dL^*`,
    :math:`h = \frac{2(d-1)}{d}\eta^*`.  (The paper's :math:`M^{(1)}` entries are
    :math:`-ig_\theta, -ig_\Pi, -ig_w` before the similarity transformation.)

    Parameters
    ----------
    c : HydroCoefficients
        The reduced state and coefficients (:func:`hydro_coefficients` for an evaluation).
    d : int or float
        Spatial dimension.

    Returns
    -------
    LongitudinalEntries
        Dimensionless entries.

    References
    ----------
    GMD06 Eqs. (5.8)–(5.12).

    Examples
    --------
    >>> e = longitudinal_matrix_entries(HydroCoefficients(0.5, 1.0, 0.2, 0.0, 0.75, 0.0, 0.0, 0.0, 0.5, 0.6, 0.3), 3)
    >>> round(float(e.h), 12)   # h = (4/3) eta*
    0.4
    """
    x1 = c.x1
    x2 = 1.0 - x1
    mu = c.mass_ratio
    m = (mu * x1 + x2) / (1.0 + mu)
    r = (1.0 - mu) / (2.0 * (1.0 + mu))
    return LongitudinalEntries(
        x1 * c.dzeta,
        c.zeta,
        2.0 / d + 0.0 * x1,
        (d + 2.0) / d + 0.0 * x1,
        0.5 * (mu / (1.0 + mu)) / (x1 * mu + x2),
        0.5 * m * c.D_star,
        0.5 * m * c.Dprime_star / x1,
        0.5 * m * c.Dp_star / x1,
        x1 * (2.0 / d * c.Dpp_star - r * c.D_star),
        2.0 / d * c.lambda_star - r * c.Dprime_star,
        2.0 / d * c.L_star - r * c.Dp_star,
        2.0 / d * x1 * c.Dpp_star,
        2.0 / d * c.lambda_star,
        2.0 / d * c.L_star,
        2.0 * (d - 1.0) / d * c.eta_star,
    )


def hydrodynamic_matrices(c, d=3):
    r"""The matrices :math:`M^{(0)}, M^{(1)}, M^{(2)}` of GMD06 Eqs. (5.8)–(5.10).

    Longitudinal hydrodynamics :math:`\partial_\tau\delta z = (M^{(0)} + ikM^{(1)} +
    k^2M^{(2)})\delta z`, :math:`\delta z = (\rho_k, \theta_k, \Pi_k, w_{k\parallel})`.

    Parameters
    ----------
    c : HydroCoefficients
        See :func:`longitudinal_matrix_entries`; fields may be arrays (they broadcast).
    d : int, optional
        Spatial dimension (default 3).

    Returns
    -------
    M0, M1, M2 : ndarray, shape ``(..., 4, 4)``
        Real matrices (``M1`` multiplies :math:`ik`).

    References
    ----------
    GMD06 Eqs. (5.7)–(5.10).

    Examples
    --------
    >>> M0, M1, M2 = hydrodynamic_matrices(HydroCoefficients(0.2, 4.0, 0.1, 0.0, 1.0, 0.01, -0.3, -1.0, 0.3, 0.5, 0.2))
    >>> [round(float(v), 12) for v in (M1[3, 2], M1[1, 3], M1[2, 3])]  # -mu12/(2(x1 mu + x2)), -2/3, -5/3
    [-0.25, -0.666666666667, -1.666666666667]
    """
    (q, z, gt, gp, gw, a, b, c_, e1, e2, e3, f1, f2, f3, h) = np.broadcast_arrays(*[
        np.asarray(v, dtype=float) for v in longitudinal_matrix_entries(c, d)
    ])
    shape = q.shape + (4, 4)
    M0 = np.zeros(shape)
    M1 = np.zeros(shape)
    M2 = np.zeros(shape)
    for row in (1, 2):
        M0[..., row, 0] = -q
        M0[..., row, 1] = 0.5 * z
        M0[..., row, 2] = -z
    M0[..., 3, 3] = 0.5 * z
    M1[..., 1, 3] = -gt
    M1[..., 2, 3] = -gp
    M1[..., 3, 2] = -gw
    M2[..., 0, 0], M2[..., 0, 1], M2[..., 0, 2] = -a, -b, -c_
    M2[..., 1, 0], M2[..., 1, 1], M2[..., 1, 2] = -e1, -e2, -e3
    M2[..., 2, 0], M2[..., 2, 1], M2[..., 2, 2] = -f1, -f2, -f3
    M2[..., 3, 3] = -h
    return M0, M1, M2


@jitable
def characteristic_coefficients(k, e):
    r"""Real coefficients :math:`(a_3, a_2, a_1, a_0)` of :math:`\det(sI - \tilde M(k))`.

    :math:`a_3 = -\mathrm{tr}\tilde M`, :math:`a_2` = sum of the principal :math:`2\times2`
    minors, :math:`a_1` = minus the sum of the principal :math:`3\times3` minors,
    :math:`a_0 = \det\tilde M` (entries as in :func:`longitudinal_matrix_entries`).

    Parameters
    ----------
    k : array_like
        Reduced wave number :math:`k\ell_H`, dimensionless.
    e : LongitudinalEntries
        Output of :func:`longitudinal_matrix_entries`.

    Returns
    -------
    a3, a2, a1, a0 : ndarray
        Dimensionless.

    Examples
    --------
    At :math:`k = 0` the modes are :math:`(0, 0, -\zeta^*/2, \zeta^*/2)` (GMD06 (5.14)):
    :math:`s^4 - (\zeta^{*2}/4)s^2`.

    >>> e = LongitudinalEntries(0.3, 0.2, 2/3, 5/3, 0.2, 0.1, 0.0, 0.0, 0.0, 0.1, 0.1, 0.0, 0.1, 0.1, 0.1)
    >>> [round(float(v), 12) + 0.0 for v in characteristic_coefficients(0.0, e)]
    [0.0, -0.01, 0.0, 0.0]
    """
    q = e.q
    zeta = e.zeta
    a, b, c = e.a, e.b, e.c
    K = k * k
    # entries A[i][j], i, j = 1..4
    A11 = -K * a
    A12 = -K * b
    A13 = -K * c
    A21 = -q - K * e.e1
    A22 = 0.5 * zeta - K * e.e2
    A23 = -zeta - K * e.e3
    A24 = e.g_theta * k
    A31 = -q - K * e.f1
    A32 = 0.5 * zeta - K * e.f2
    A33 = -zeta - K * e.f3
    A34 = e.g_pi * k
    A43 = -e.g_w * k
    A44 = 0.5 * zeta - K * e.h
    # A14 = A41 = A42 = 0
    a3 = -(A11 + A22 + A33 + A44)
    a2 = ((A11 * A22 - A12 * A21) + (A11 * A33 - A13 * A31) + A11 * A44
          + (A22 * A33 - A23 * A32) + A22 * A44 + (A33 * A44 - A34 * A43))
    m123 = (A11 * (A22 * A33 - A23 * A32) - A12 * (A21 * A33 - A23 * A31) + A13 * (A21 * A32 - A22 * A31))
    m124 = A44 * (A11 * A22 - A12 * A21)
    m134 = A11 * (A33 * A44 - A34 * A43) - A13 * (A31 * A44)
    m234 = (A22 * (A33 * A44 - A34 * A43) - A23 * (A32 * A44) + A24 * (A32 * A43))
    a1 = -(m123 + m124 + m134 + m234)
    # det by expansion along row 4 (A41 = A42 = 0)
    c43 = -(A11 * (A22 * A34 - A24 * A32) - A12 * (A21 * A34 - A24 * A31))  # cofactor of A43
    a0 = A43 * c43 + A44 * m123
    return a3, a2, a1, a0


@jitable
def hurwitz_margins(a3, a2, a1, a0):
    r"""Routh–Hurwitz quantities of :math:`s^4 + a_3s^3 + a_2s^2 + a_1s + a_0`.

    .. math::

        H_1 = a_3, \quad H_2 = a_3a_2 - a_1, \quad H_3 = (a_3a_2 - a_1)a_1 - a_3^2a_0,
        \quad H_4 = a_0 .

    Every root has a negative real part iff all four are positive.

    Parameters
    ----------
    a3, a2, a1, a0 : array_like
        Real coefficients.

    Returns
    -------
    H1, H2, H3, H4 : ndarray

    Examples
    --------
    :math:`(s+1)^4`:

    >>> hurwitz_margins(4.0, 6.0, 4.0, 1.0)
    (4.0, 20.0, 64.0, 1.0)
    """
    h2 = a3 * a2 - a1
    return a3, h2, h2 * a1 - a3 * a3 * a0, a0


@jitable
def transverse_mode(k, zeta, eta_star):
    r"""Transverse (shear) mode :math:`s_\perp(k) = \zeta^*/2 - \eta^*k^2` (GMD06 (5.23)).

    Parameters
    ----------
    k : array_like
        Reduced wave number :math:`k\ell_H`, dimensionless.
    zeta, eta_star : array_like
        :math:`\zeta^*` and :math:`\eta^*`, dimensionless.

    Returns
    -------
    ndarray
        Growth rate in units of :math:`\nu_H`, dimensionless.

    Examples
    --------
    >>> transverse_mode(1.0, 0.2, 0.1)
    0.0
    """
    return 0.5 * zeta - eta_star * k * k


@jitable
def transverse_critical_wavenumber(zeta, eta_star):
    r"""Critical wave number of the shear modes, :math:`k_\perp^c = \sqrt{\zeta^*/(2\eta^*)}`.

    GMD06 Eq. (5.25); shear perturbations with :math:`k < k_\perp^c` grow.

    Parameters
    ----------
    zeta, eta_star : array_like
        Dimensionless.

    Returns
    -------
    ndarray
        Reduced wave number, dimensionless.

    Examples
    --------
    >>> float(transverse_critical_wavenumber(0.2, 0.1))
    1.0
    """
    return np.sqrt(zeta / (2.0 * eta_star))


def hydro_coefficients(result):
    """The :class:`HydroCoefficients` of an :func:`granmix.evaluate` result (arrays)."""
    return HydroCoefficients(*(np.asarray(result[k]) for k in (
        "input_x1", "input_mass_ratio", "zeta_star", "dzeta_dx1", "D_star", "Dprime_star", "Dp_star", "Dpp_star",
        "L_star", "lambda_star", "eta_star")))


def _track(values, vectors):
    """Reorder eigenvalues along the k axis so that each column is a continuous branch.

    Each step assigns the new eigenvalues to the branches by minimal total distance to the
    branches' linear extrapolation from the two previous wave numbers (the previous value at
    the first step), so that crossing or merging real branches keep their identity even on a
    coarse grid.
    """
    out_v = values.copy()
    out_w = vectors.copy()
    perms = np.array(list(permutations(range(values.shape[-1]))))
    for j in range(1, values.shape[-2]):
        pred = out_v[..., j - 1, :] if j == 1 else 2.0 * out_v[..., j - 1, :] - out_v[..., j - 2, :]
        cand = values[..., j, :][..., perms]  # (..., n_perm, n_modes)
        cost = np.sum(np.abs(cand - pred[..., None, :]), axis=-1)
        best = perms[np.argmin(cost, axis=-1)]  # (..., n_modes)
        out_v[..., j, :] = np.take_along_axis(values[..., j, :], best, axis=-1)
        out_w[..., j, :, :] = np.take_along_axis(vectors[..., j, :, :], best[..., None, :], axis=-1)
    return out_v, out_w


def longitudinal_modes(result, k, d=None):
    r"""Longitudinal hydrodynamic modes :math:`s_n(k)` and eigenvectors of one or more states.

    Parameters
    ----------
    result : xarray.Dataset
        Output of :func:`granmix.evaluate` (any shape ``S``).
    k : array_like, shape ``(nk,)``
        Increasing reduced wave numbers :math:`k\ell_H` (start at 0 for the (5.14) limit).
    d : int, optional
        Spatial dimension; defaults to ``result.attrs["dimension"]``.

    Returns
    -------
    s : ndarray, complex, shape ``S + (nk, 4)``
        Eigenvalues (growth rates in units of :math:`\nu_H`), tracked so that each of the four
        columns is a continuous branch in :math:`k`; at :math:`k = 0` ordered as
        :math:`(\rho, \theta\!-\!\Pi, \theta\!+\!\Pi, w_\parallel)`-like: ascending real part.
    v : ndarray, complex, shape ``S + (nk, 4, 4)``
        Eigenvectors (columns) in the paper's variables :math:`(\rho_k, \theta_k, \Pi_k,
        w_{k\parallel})`.

    Examples
    --------
    >>> import granmix
    >>> r = granmix.evaluate(4, 1, 0.2, alpha=0.9, cumulants=False)
    >>> s, v = longitudinal_modes(r, [0.0, 0.1])
    >>> np.round(np.sort(s[0].real), 6).tolist() == np.round(np.sort(
    ...     [0, 0, -float(r['zeta_star']) / 2, float(r['zeta_star']) / 2]), 6).tolist()
    True
    """
    d = int(result.attrs.get("dimension", 3)) if d is None else d
    k = np.asarray(k, dtype=float)
    M0, M1, M2 = hydrodynamic_matrices(hydro_coefficients(result), d)
    kk = k.reshape((1,) * (M0.ndim - 2) + (-1, 1, 1))
    M = M0[..., None, :, :] + 1j * kk * M1[..., None, :, :] + kk**2 * M2[..., None, :, :]
    w, v = np.linalg.eig(M)
    order = np.argsort(w.real, axis=-1, kind="stable")
    w = np.take_along_axis(w, order, axis=-1)
    v = np.take_along_axis(v, order[..., None, :], axis=-1)
    return _track(w, v)


def critical_wavelength(k_c):
    r"""Critical wavelength :math:`\lambda_c/\ell_H = 2\pi/k_c` (perturbations longer grow).

    Parameters
    ----------
    k_c : array_like
        Reduced critical wave number, dimensionless.

    Returns
    -------
    ndarray
        In units of :math:`\ell_H`; ``inf`` where :math:`k_c = 0` (no instability).

    Examples
    --------
    >>> float(critical_wavelength(2 * np.pi))
    1.0
    """
    k_c = np.asarray(k_c, dtype=float)
    with np.errstate(divide="ignore"):
        return 2.0 * math.pi / k_c


def max_stable_box(result):
    r"""Largest periodic box side for which the HCS of each state is linearly stable.

    In a periodic box of side :math:`L` the smallest non-zero wave number is
    :math:`2\pi/L`; the HCS is linearly stable if it exceeds both critical wave numbers:

    .. math::

        L_{\max} = \frac{2\pi\,\ell_H}{\max(k_\perp^c, k_\parallel^c)},\qquad
        \ell_H = \frac{1}{\sqrt\pi\, n\sigma_{12}^{d-1}}.

    Parameters
    ----------
    result : xarray.Dataset
        Output of :func:`granmix.evaluate` (uses ``k_perp_c``, ``k_par_c`` and the input
        density and diameters).

    Returns
    -------
    L_over_lH, L : ndarray
        :math:`L_{\max}/\ell_H` (dimensionless) and :math:`L_{\max}` in the units of
        ``sigma2`` (``inf`` for elastic systems).

    Examples
    --------
    >>> import granmix
    >>> r = granmix.evaluate(4, 1, 0.2, alpha=0.9, cumulants=False)
    >>> ratio, L = max_stable_box(r)
    >>> bool(ratio > 0)
    True
    """
    d = int(result.attrs.get("dimension", 3))
    kc = np.maximum(np.asarray(result["k_perp_c"]), np.asarray(result["k_par_c"]))
    ratio = critical_wavelength(kc)
    sig12 = sigma12(np.asarray(result["input_size_ratio"]), np.asarray(result["input_sigma2"]))
    return ratio, ratio * mean_free_path(np.asarray(result["input_n"]), sig12, d)
