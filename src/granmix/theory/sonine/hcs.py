r"""Homogeneous cooling state with Sonine coefficients up to order ``K + 1`` per species.

The HCS distributions are expanded as

.. math::

    f_i^{(0)} = f_{M,i}\Big[1 + \sum_{k=2}^{K+1} a_{k,i}\,L_k^{(d/2-1)}(y_i)\Big],
    \qquad y_i = \frac{m_iV^2}{2T_i},\qquad c_i = 2a_{2,i},

(``K = 0``: Maxwellians; ``K = 1``: the fourth cumulants of GMD06).  In the HCS every
scaled moment is stationary, :math:`\partial_t\langle L_k(y_i)\rangle = 0` with
:math:`\partial_t y_i = \zeta y_i`, which gives for each species and
:math:`k = 2, \dots, K+1` (with :math:`y L_k' = kL_k - (k + d/2 - 1)L_{k-1}` and
:math:`\langle L_k\rangle_i = a_{k,i}\,(d/2)_k/k!`)

.. math::

    \sum_j \frac{1}{n_i\nu_0}\int d\mathbf v\,L_k(y_i)J_{ij}[f_i, f_j]
    + \zeta_i^*\Big[k\,a_{k,i}h_k - \big(k + \tfrac d2 - 1\big)a_{k-1,i}h_{k-1}\Big] = 0,
    \qquad h_k = \frac{(d/2)_k}{k!},

where :math:`a_{1,i} = 0` (definition of :math:`T_i`) and the partial cooling rates

.. math::

    \zeta_i^* = \frac 2d\sum_j\frac{1}{n_i\nu_0}\int d\mathbf v\,L_1(y_i)J_{ij}[f_i, f_j]

must be equal (:math:`\zeta_1^* = \zeta_2^*`), which fixes :math:`\gamma = T_1/T_2`.  The
collision integrals are bilinear in the coefficients of the two species,
:math:`\sum_{m,n}a_{m,i}a_{n,j}\,\mathrm{pref}_{ij}\,SS_{ij}[k, m, n]`, with the exact
families of :mod:`.integrals` (closed forms of :mod:`.closed_forms` within their range).

Closures (``closure``):

* ``"linear"`` (0): every product of Sonine coefficients is dropped, including
  :math:`\zeta_i^*a_{k,i}\to\zeta_i^{*(0)}a_{k,i}`; for ``K = 1`` these are exactly the
  equations of GMD06 / ``granmix.theory.hcs`` (tested to rounding);
* ``"quadratic"`` (1): the moment equations to second order in the coefficients (all
  products :math:`a_{m,i}a_{n,j}` of the collision integrals and
  :math:`\zeta^{*(1)}a_{k,i}` kept, the cubic :math:`\zeta^{*(2)}a_{k,i}` dropped);
* ``"full"`` (2): the truncated moment equations as they stand (the exact consequence of
  the truncated distribution; the "nonlinear" Sonine approximation of Brilliantov &
  Pöschel, generalized to the mixture).

The moment equations in the Laguerre form used here are constant linear combinations of
the power-moment hierarchy :math:`\int V^{2k}J = -k\zeta n\langle V^{2k}\rangle` used in
the literature (and in ``tools/derive/single_gas_hcs.py``), so each closure is the same
truncation in either form.

The system is solved by a damped Newton iteration on :math:`(\ln\gamma, a_{k,i})` started
from the linear solution, with a homotopy in the restitution coefficients from the
elastic limit as fallback.  The :math:`x_1`-derivatives at constant :math:`p, T` come
from implicit differentiation (complex-step partial derivatives of the residual).

For one component the truncated equations are those of [BP06]_ and [SM09]_.

References
----------
.. [BP06] N. V. Brilliantov and T. Pöschel, "Breakdown of the Sonine expansion for the
   velocity distribution of granular gases", Europhys. Lett. 74, 424 (2006).
.. [SM09] A. Santos and J. M. Montanero, "The second and third Sonine coefficients of a
   freely cooling granular gas revisited", Granular Matter 11, 157 (2009).
"""

from __future__ import annotations

import math

import numba
import numpy as np

from .closed_forms import K_S, SS_COEFS, TABLES, eval_scalar_family_centred, use_closed_forms
from .basis import laguerre_all
from .integrals import pair_scalar_family
from .transport import _lu_solve

__all__ = ["CLOSURE_LINEAR", "CLOSURE_QUADRATIC", "CLOSURE_FULL", "CLOSURES", "K_MAX", "hcs_residual",
           "hcs_residual_at", "cross_families", "solve_hcs_order", "HCS_OUTPUTS"]

CLOSURE_LINEAR = 0
CLOSURE_QUADRATIC = 1
CLOSURE_FULL = 2
#: closure names (granmix.models) -> codes
CLOSURES = {"linear": CLOSURE_LINEAR, "quadratic": CLOSURE_QUADRATIC, "full": CLOSURE_FULL}
#: highest supported HCS order (coefficients a_2 ... a_{K_MAX+1})
K_MAX = K_S - 1

#: (index, coef[centre]) of SS for d = 2, 3 (closed_forms.SS_COEFS: about each TRANSPORT_CENTRES)
SS_TABLES = ((TABLES[(2, "SS")][0], SS_COEFS[2]), (TABLES[(3, "SS")][0], SS_COEFS[3]))

#: fields of the first output array of :func:`solve_hcs_order` (the a's are separate)
HCS_OUTPUTS = ("gamma", "gamma1", "gamma2", "zeta", "dzeta", "dgamma", "dgamma1", "dgamma2",
               "ok", "newton_iterations")


@numba.njit(cache=True, error_model="numpy")
def _families(d, K, u, lam, out):
    """SS[k, m, n] (k, m, n <= K + 1) of one pair into ``out``: the closed forms about the
    centre of ``lam`` where :func:`.closed_forms.use_closed_forms` (every physical pair up to
    lam = 1e6; measured there against the exact polynomials, closed_forms.LAM_TOP), else
    the quadrature.  Real or complex ``u``, ``lam`` (the choice by their real parts)."""
    idx, co = SS_TABLES[1] if d == 3.0 else SS_TABLES[0]
    if K + 1 <= K_S and use_closed_forms(u.real, lam.real):
        eval_scalar_family_centred(idx, co, K + 1, K + 1, K + 1, u, lam, out)
    else:
        pair_scalar_family(d, K + 1, K + 1, K + 1, u, lam, out)


@numba.njit(cache=True, error_model="numpy")
def _h(k, d):
    """Norm h_k = (d/2)_k/k! of the scalar Sonine polynomial of order k."""
    out = 1.0
    for j in range(k):
        out *= d / 2.0 + j
    for j in range(1, k + 1):
        out /= j
    return out


@numba.njit(cache=True, error_model="numpy")
def hcs_residual(d, K, closure, x1, gamma, a, mu12, mu21, s11, s22, alpha12, fself, res):
    r"""Residual of the HCS equations of order ``K`` at temperature ratio ``gamma``.

    Parameters
    ----------
    a : array (2, K+2)
        Sonine coefficients, ``a[i, 0] = 1``, ``a[i, 1] = 0`` (real or complex).
    fself : array (2, K+2, K+2, K+2)
        Like-particle families ``SS`` of species 1 and 2 (depend on :math:`\alpha_{ii}` only).
    res : array (2K + 1,)
        Output: ``res[0] = zeta_1* - zeta_2*``, then the moment equations of species 1
        (k = 2..K+1) and species 2.

    Returns
    -------
    zeta1, zeta2 : the partial cooling rates (same dtype as ``gamma``/``a``).
    """
    one = gamma * 0.0 + x1 * 0.0 + a[0, 0] * 0.0 + 1.0
    nk = K + 2
    fc = np.zeros((2, nk, nk, nk)) * one
    cross_families(d, K, x1, gamma, mu12, mu21, alpha12, fc)
    return hcs_residual_at(d, K, closure, x1, gamma, a, mu12, mu21, s11, s22, fself, fc, res)


@numba.njit(cache=True, error_model="numpy", inline="always")
def _thetas(x1, gamma, mu12, mu21):
    """``(theta_1, theta_2)``, theta_i = 1/(mu_ji gamma_i) with gamma_1 = gamma/(x1 gamma + x2),
    gamma_2 = 1/(x1 gamma + x2)."""
    g1 = gamma / (x1 * gamma + (1.0 - x1))
    g2 = 1.0 / (x1 * gamma + (1.0 - x1))
    return 1.0 / (mu21 * g1), 1.0 / (mu12 * g2)


@numba.njit(cache=True, error_model="numpy")
def cross_families(d, K, x1, gamma, mu12, mu21, alpha12, fc):
    """Unlike-particle families ``SS`` of the pairs (1, 2) and (2, 1) into ``fc[0]``,
    ``fc[1]`` (array ``(2, K+2, K+2, K+2)``): they depend on the temperature ratio ``gamma``
    (and ``x1``), not on the Sonine coefficients."""
    th = _thetas(x1, gamma, mu12, mu21)
    mu_ji = (mu21, mu12)
    for i in range(2):
        j = 1 - i
        u = th[j] / (th[i] + th[j])
        _families(d, K, u, mu_ji[i] * (1.0 + alpha12) / u, fc[i])


@numba.njit(cache=True, error_model="numpy")
def hcs_residual_at(d, K, closure, x1, gamma, a, mu12, mu21, s11, s22, fself, fc, res):
    """:func:`hcs_residual` with the unlike-particle families ``fc`` given
    (:func:`cross_families` at the same ``x1``, ``gamma``)."""
    one = gamma * 0.0 + x1 * 0.0 + a[0, 0] * 0.0 + 1.0
    x = (x1 * one, (1.0 - x1) * one)
    th = _thetas(x1, gamma, mu12, mu21)
    s = (s11, s22)
    sp = 2.0 * math.pi ** ((d - 1.0) / 2.0) / math.gamma(d / 2.0)
    nk = K + 2
    # collision moments split by their degree in the Sonine coefficients (0, 1, 2)
    C = np.zeros((3, 2, nk)) * one
    for i in range(2):
        j = 1 - i
        prs = x[i] * s[i] * sp * np.sqrt(2.0 / th[i])
        prc = x[j] * sp * np.sqrt(1.0 / th[i] + 1.0 / th[j])
        for k in range(1, nk):
            for m in range(nk):
                for n in range(nk):
                    deg = (1 if m > 0 else 0) + (1 if n > 0 else 0)
                    C[deg, i, k] += a[i, m] * (prs * a[i, n] * fself[i, k, m, n] + prc * a[j, n] * fc[i, k, m, n])
    zeta_lin = ((2.0 / d) * (C[0, 0, 1] + C[1, 0, 1]), (2.0 / d) * (C[0, 1, 1] + C[1, 1, 1]))
    zeta_full = (zeta_lin[0] + (2.0 / d) * C[2, 0, 1], zeta_lin[1] + (2.0 / d) * C[2, 1, 1])
    zeta = zeta_lin if closure == CLOSURE_LINEAR else zeta_full
    res[0] = zeta[0] - zeta[1]
    for i in range(2):
        if closure == CLOSURE_LINEAR:
            zi = (2.0 / d) * C[0, i, 1]
        elif closure == CLOSURE_QUADRATIC:
            zi = zeta_lin[i]
        else:
            zi = zeta_full[i]
        for k in range(2, nk):
            coll = C[0, i, k] + C[1, i, k]
            if closure != CLOSURE_LINEAR:
                coll += C[2, i, k]
            res[1 + i * K + (k - 2)] = coll + zi * (k * a[i, k] * _h(k, d)
                                                    - (k + d / 2.0 - 1.0) * a[i, k - 1] * _h(k - 1, d))
    return zeta[0], zeta[1]


@numba.njit(cache=True, error_model="numpy")
def _pack(s, a, K, z):
    z[0] = s
    for i in range(2):
        for k in range(2, K + 2):
            z[1 + i * K + (k - 2)] = a[i, k]


@numba.njit(cache=True, error_model="numpy")
def _unpack(z, K, a):
    s = z[0]
    for i in range(2):
        a[i, 0] = 1.0
        a[i, 1] = 0.0
        for k in range(2, K + 2):
            a[i, k] = z[1 + i * K + (k - 2)]
    return s


@numba.njit(cache=True, error_model="numpy")
def _residual_z(d, K, closure, x1, z, mu12, mu21, s11, s22, alpha12, fself, res):
    a = np.zeros((2, K + 2)) * (z[0] * 0.0 + 1.0)
    s = _unpack(z, K, a)
    return hcs_residual(d, K, closure, x1, np.exp(s), a, mu12, mu21, s11, s22, alpha12, fself, res)


@numba.njit(cache=True, error_model="numpy")
def _residual_z_at(d, K, closure, x1, z, mu12, mu21, s11, s22, fself, fc, res):
    a = np.zeros((2, K + 2)) * (z[0] * 0.0 + 1.0)
    s = _unpack(z, K, a)
    return hcs_residual_at(d, K, closure, x1, np.exp(s), a, mu12, mu21, s11, s22, fself, fc, res)


@numba.njit(cache=True, error_model="numpy")
def _jacobian(d, K, closure, x1, z, mu12, mu21, s11, s22, alpha12, fself, J, gz):
    """Jacobian ``J`` of the residual in z = (ln gamma, a) by complex steps, and in ``gz`` the
    gradient of zeta_1* (the same evaluations).  The unlike-particle families depend on
    ln gamma only: they are evaluated with the step for the first column, once at the real
    gamma for the columns of the Sonine coefficients."""
    n = 2 * K + 1
    h = 1e-30
    zc = z.astype(np.complex128)
    rc = np.zeros(n, dtype=np.complex128)
    zc[0] = complex(z[0], h)
    z1c, _ = _residual_z(d, K, closure, x1, zc, mu12, mu21, s11, s22, alpha12, fself, rc)
    for r in range(n):
        J[r, 0] = rc[r].imag / h
    gz[0] = z1c.imag / h
    zc[0] = z[0]
    nk = K + 2
    fr = np.zeros((2, nk, nk, nk))
    cross_families(d, K, x1, math.exp(z[0]), mu12, mu21, alpha12, fr)
    fc = fr.astype(np.complex128)
    for c in range(1, n):
        zc[c] = complex(z[c], h)
        z1c, _ = _residual_z_at(d, K, closure, x1, zc, mu12, mu21, s11, s22, fself, fc, rc)
        for r in range(n):
            J[r, c] = rc[r].imag / h
        gz[c] = z1c.imag / h
        zc[c] = z[c]


@numba.njit(cache=True, error_model="numpy")
def _newton(d, K, closure, x1, z, mu12, mu21, s11, s22, alpha12, fself, maxit):
    """Damped Newton on z = (ln gamma, a); returns (converged, iterations)."""
    n = 2 * K + 1
    r = np.zeros(n)
    J = np.zeros((n, n))
    gz = np.zeros(n)
    rt = np.zeros(n)
    _residual_z(d, K, closure, x1, z, mu12, mu21, s11, s22, alpha12, fself, r)
    nr = np.sqrt(np.sum(r * r))
    for it in range(maxit):
        if not math.isfinite(nr):
            return False, it
        _jacobian(d, K, closure, x1, z, mu12, mu21, s11, s22, alpha12, fself, J, gz)
        dz = -r.copy()
        if _lu_solve(J.copy(), dz) == 0.0:  # singular Jacobian
            return False, it
        step = 1.0
        accepted = False
        for _ in range(30):
            zt = z + step * dz
            _residual_z(d, K, closure, x1, zt, mu12, mu21, s11, s22, alpha12, fself, rt)
            nt = np.sqrt(np.sum(rt * rt))
            if math.isfinite(nt) and nt < (1.0 - 1e-4 * step) * nr:
                accepted = True
                break
            step *= 0.5
        if not accepted:
            # no decrease possible: converged to rounding if the step is tiny
            return np.max(np.abs(dz)) < 1e-12 * (1.0 + np.max(np.abs(z))), it
        z[:] = zt
        r[:] = rt
        nr = nt
        if np.max(np.abs(step * dz)) < 1e-14 * (1.0 + np.max(np.abs(z))):
            return True, it + 1
    return False, maxit


@numba.njit(cache=True, error_model="numpy")
def self_families(d, K, alpha11, alpha22):
    """Like-particle families of both species (they depend only on :math:`\\alpha_{ii}`)."""
    nk = K + 2
    fself = np.zeros((2, nk, nk, nk))
    _families(d, K, 0.5, 1.0 + alpha11, fself[0])
    if alpha22 == alpha11:
        fself[1, :, :, :] = fself[0]
    else:
        _families(d, K, 0.5, 1.0 + alpha22, fself[1])
    return fself


@numba.njit(cache=True, error_model="numpy")
def solve_hcs_order(d, K, closure, x1, mu12, mu21, s11, s22, alpha11, alpha22, alpha12, s0, a0,
                    out, a_out, da_out):
    r"""Solve the HCS of order ``K`` (closure ``closure``); fill the outputs.

    Parameters
    ----------
    d : float
        Dimension.
    K : int
        HCS order (1 <= K <= :data:`K_MAX`): coefficients :math:`a_2 \dots a_{K+1}`.
    closure : int
        :data:`CLOSURE_LINEAR` or :data:`CLOSURE_QUADRATIC`.
    x1, mu12, mu21, s11, s22, alpha11, alpha22, alpha12 : float
        Mixture parameters.
    s0 : float
        Starting :math:`\ln\gamma` (e.g. the first-Sonine root).
    a0 : array (2, K+2)
        Starting coefficients (e.g. the first-Sonine :math:`c_i/2` padded with zeros).
    out : array (len(HCS_OUTPUTS),)
        :math:`\gamma, \gamma_1, \gamma_2, \zeta^*`, :math:`d\zeta^*/dx_1`,
        :math:`d\gamma/dx_1`, :math:`d\gamma_i/dx_1`, converged flag (1.0/0.0), Newton
        iterations.
    a_out, da_out : array (2, K+2)
        The coefficients :math:`a_{k,i}` and their :math:`x_1`-derivatives.
    """
    n = 2 * K + 1
    fself = self_families(d, K, alpha11, alpha22)
    z = np.zeros(n)
    _pack(s0, a0, K, z)
    ok, its = _newton(d, K, closure, x1, z, mu12, mu21, s11, s22, alpha12, fself, 60)
    if not ok:
        # homotopy in the restitution coefficients from the elastic limit
        z[:] = 0.0
        ok = True
        nsteps = 20
        for step in range(1, nsteps + 1):
            t = step / nsteps
            b11 = 1.0 - t * (1.0 - alpha11)
            b22 = 1.0 - t * (1.0 - alpha22)
            b12 = 1.0 - t * (1.0 - alpha12)
            fs = self_families(d, K, b11, b22)
            ok_t, it_t = _newton(d, K, closure, x1, z, mu12, mu21, s11, s22, b12, fs, 60)
            its += it_t
            if not ok_t:
                ok = False
                break
    a = np.zeros((2, K + 2))
    s = _unpack(z, K, a)
    r = np.zeros(n)
    zeta1, zeta2 = _residual_z(d, K, closure, x1, z, mu12, mu21, s11, s22, alpha12, fself, r)
    gamma = math.exp(s)
    den = x1 * gamma + (1.0 - x1)
    out[0] = gamma
    out[1] = gamma / den
    out[2] = 1.0 / den
    out[3] = zeta1
    # implicit differentiation: J dz/dx1 = -dR/dx1 (complex step in x1 at fixed z)
    J = np.zeros((n, n))
    gz = np.zeros(n)
    _jacobian(d, K, closure, x1, z, mu12, mu21, s11, s22, alpha12, fself, J, gz)
    h = 1e-30
    zc = z.astype(np.complex128)
    rc = np.zeros(n, dtype=np.complex128)
    ac = np.zeros((2, K + 2), dtype=np.complex128)
    sc = _unpack(zc, K, ac)
    zc1, zc2 = hcs_residual(d, K, closure, complex(x1, h), np.exp(sc), ac, mu12, mu21, s11, s22,
                            alpha12, fself, rc)
    rx = np.empty(n)
    for k in range(n):
        rx[k] = rc[k].imag / h
    dz = -rx
    if _lu_solve(J.copy(), dz) == 0.0:
        ok = False
    # total derivative of zeta1 = partial along x1 + along z (gz: from the Jacobian's evaluations)
    dzeta = zc1.imag / h
    for c in range(n):
        dzeta += dz[c] * gz[c]
    dgamma = gamma * dz[0]
    out[4] = dzeta
    out[5] = dgamma
    # gamma1 = gamma/(x1 gamma + x2), gamma2 = 1/(x1 gamma + x2)
    out[6] = (dgamma * den - gamma * ((gamma - 1.0) + x1 * dgamma)) / (den * den)
    out[7] = -((gamma - 1.0) + x1 * dgamma) / (den * den)
    out[8] = 1.0 if ok else 0.0
    out[9] = its
    for i in range(2):
        for k in range(K + 2):
            a_out[i, k] = a[i, k]
            da_out[i, k] = 0.0
        for k in range(2, K + 2):
            da_out[i, k] = dz[1 + i * K + (k - 2)]


#: a truncated HCS distribution whose negative part holds more than this fraction of the
#: particles of its species is flagged ``distribution_negative``
NEGATIVE_FRACTION_TOL = 1e-4
#: a Sonine coefficient larger than this in magnitude is not a small correction: the
#: truncated expansion is flagged ``hcs_untrusted``
SONINE_COEFFICIENT_MAX = 0.5
_Y_SCAN = 80.0          # beyond y = 80 the Maxwellian weight is below e^-80 y^(d/2-1)
_N_SCAN = 160


@numba.njit(cache=True, error_model="numpy")
def _pi_poly(d, a, K, y, L):
    laguerre_all(d / 2.0 - 1.0, y, K + 2, L)
    s = 1.0
    for k in range(2, K + 2):
        s += a[k] * L[k]
    return s


@numba.njit(cache=True, error_model="numpy")
def negative_fraction(d, a, K):
    r"""Fraction of the particles of one species in the negative part of its truncated HCS
    distribution.

    .. math::

        \phi_- = \frac{1}{\Gamma(d/2)}\int_0^\infty dy\, y^{d/2-1}e^{-y}
        \max\{0, -\Pi(y)\},\qquad \Pi(y) = 1 + \sum_{k=2}^{K+1}a_kL_k^{(d/2-1)}(y).

    The sign changes of :math:`\Pi` are located on a grid of 160 points in
    :math:`0\le y\le 80` (refined by bisection), and :math:`|\Pi|` is integrated between
    consecutive zeros with a 24-point Gauss–Legendre rule (relative accuracy ~1e-8, ample
    for a threshold).  ``0.0`` when :math:`\Pi > 0` at every grid point (the usual case;
    e.g. a negative :math:`c` with :math:`K = 1` makes :math:`\Pi < 0` only far in the tail,
    where the weight is negligible, and that is what this measures).

    Parameters
    ----------
    d : float
        Dimension.
    a : array (K+2,)
        Sonine coefficients of the species (``a[0] = 1``, ``a[1] = 0``).
    K : int
        HCS order.
    """
    if K < 1:
        return 0.0
    L = np.empty(K + 2)
    h = _Y_SCAN / _N_SCAN
    roots = np.empty(2 * K + 4)
    nr = 0
    prev = _pi_poly(d, a, K, 0.0, L)
    any_neg = prev < 0.0
    for i in range(1, _N_SCAN + 1):
        y = i * h
        cur = _pi_poly(d, a, K, y, L)
        if cur < 0.0:
            any_neg = True
        if (cur < 0.0) != (prev < 0.0) and nr < roots.shape[0]:
            lo = y - h
            hi = y
            flo = prev
            for _ in range(60):
                mid = 0.5 * (lo + hi)
                fm = _pi_poly(d, a, K, mid, L)
                if (fm < 0.0) == (flo < 0.0):
                    lo = mid
                    flo = fm
                else:
                    hi = mid
            roots[nr] = 0.5 * (lo + hi)
            nr += 1
        prev = cur
    if not any_neg:
        return 0.0
    # intervals [0, r0], [r0, r1], ..., [r_last, Y_SCAN] (+ tail estimate ignored: < e^-80)
    xg, wg = _GL24
    total = 0.0
    lo = 0.0
    gam = math.gamma(d / 2.0)
    for k in range(nr + 1):
        hi = roots[k] if k < nr else _Y_SCAN
        mid = 0.5 * (lo + hi)
        if _pi_poly(d, a, K, mid, L) < 0.0:
            half = 0.5 * (hi - lo)
            for t in range(xg.shape[0]):
                y = mid + half * xg[t]
                v = -_pi_poly(d, a, K, y, L)
                if v > 0.0:
                    total += half * wg[t] * v * y ** (d / 2.0 - 1.0) * math.exp(-y)
        lo = hi
    return total / gam


_GL24 = tuple(np.polynomial.legendre.leggauss(24))
