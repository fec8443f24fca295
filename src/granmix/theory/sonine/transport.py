r"""Chapman–Enskog solution of the inelastic Boltzmann equation at Sonine order ``N``.

The first-order distributions (``docs/theory.md`` §3)
:math:`f_i^{(1)} = \boldsymbol{\mathcal A}_i\cdot\nabla x_1 + \boldsymbol{\mathcal B}_i\cdot\nabla p
+ \boldsymbol{\mathcal C}_i\cdot\nabla T + \mathcal D_i:\nabla\mathbf u` solve

.. math::

    [-\zeta(T\partial_T + p\partial_p) + \mathcal L_i]\mathcal A_i + \mathcal M_i\mathcal A_j
        &= \mathcal A_i^{src} + \partial_{x_1}\zeta\,(p\mathcal B_i + T\mathcal C_i)\\
    [-\zeta(T\partial_T + p\partial_p) + \mathcal L_i - 2\zeta]\mathcal B_i + \mathcal M_i\mathcal B_j
        &= \mathcal B_i^{src} + (\zeta T/p)\,\mathcal C_i\\
    [-\zeta(T\partial_T + p\partial_p) + \mathcal L_i - \zeta/2]\mathcal C_i + \mathcal M_i\mathcal C_j
        &= \mathcal C_i^{src} - (\zeta p/2T)\,\mathcal B_i\\
    [-\zeta(T\partial_T + p\partial_p) + \mathcal L_i]\mathcal D_i + \mathcal M_i\mathcal D_j
        &= \mathcal D_i^{src}.

At order ``N`` every function is expanded in the first ``N`` Sonine polynomials of its
species (Maxwellian weight at the species temperature), the vector functions of mass and
heat transport together:

.. math::

    \boldsymbol{\mathcal X}_i = c_X f_{M,i}\mathbf V\sum_{l<N} \hat x_{il}L_l^{(d/2)}(y_i),\qquad
    \mathcal D_i = \nu_0^{-1} f_{M,i}\,(\mathbf V\mathbf V - V^2\mathsf I/d)\sum_{l<N}\hat d_{il}L_l^{(d/2+1)}(y_i),

:math:`y_i = m_iV^2/2T_i`, with :math:`c_A = 1/\nu_0`, :math:`c_B = 1/(p\nu_0)`,
:math:`c_C = 1/(T\nu_0)`, and the equations are projected on the same functions (Galerkin),
with the momentum constraint :math:`\mathbf j_1 + \mathbf j_2 = 0`,
:math:`x_1\gamma_1\hat x_{10} + x_2\gamma_2\hat x_{20} = 0`, in place of the (redundant)
momentum row of species 2.  Because the basis functions depend on :math:`T` through
:math:`T_i`, the operator :math:`T\partial_T + p\partial_p` acts on them as well:
:math:`(T\partial_T+p\partial_p)[f_{M,i}\mathbf V L_k] = (k+1) f_{M,i}\mathbf V(L_k - L_{k+1})`
(tensor: :math:`(k+2)L_k - (k+1)L_{k+1}`), which couples order :math:`k` to :math:`k-1` in
the projected equations; together with the scaling of :math:`c_X`
(:math:`s_A = -1/2`, :math:`s_B = s_C = s_D = -3/2`) the projected time-derivative term is
:math:`-\zeta^*[(s_X + k + r)\hat x_k - k\hat x_{k-1}]` (rank :math:`r = 1` vector, 2 tensor).

The collision matrices are built from the exact integrals of :mod:`.integrals` (or their
generated closed forms, :mod:`.closed_forms`); the reference distributions are the HCS
:math:`f_i^{(0)} = f_{M,i}[1 + \sum_{m\ge2}a_{m,i}L_m^{(d/2-1)}(y_i)]` (``a_2 = c/2``),
entering the collision operators linearly and the sources exactly.  In reduced units
(:math:`v_0 = \nu_0 = 1`) the species widths are :math:`a_i = \theta_i`.

``scheme = 1`` is the truncation of GMD06 (Garzó, Montanero & Dufty, Phys. Fluids 18,
083305 (2006)): order 2 for the vector functions with the order-0 (mass) rows restricted
to the order-0 unknowns (the heat part does not feed back into the mass flux), order 1
for the tensor; it reproduces GMD06's closed forms to rounding and extends them to any
HCS order.

Outputs (the reduced coefficients of granmix, ``docs/theory.md`` §4–§6):
:math:`D^* = -x_1\gamma_1\hat a_{10}`, :math:`D_p^* = -x_1\gamma_1\hat b_{10}`,
:math:`D'^* = -x_1\gamma_1\hat c_{10}`; the heat-flux combinations
:math:`K = -\tfrac{d+2}{2}\sum_i x_i\gamma_i^2(\hat x_{i0} - \hat x_{i1})/\mu_i`
(:math:`\mu_1 = \mu_{12}`, :math:`\mu_2 = \mu_{21}`) for :math:`D''`, :math:`L`,
:math:`\lambda`; :math:`\eta\nu_0/(nT) = -\sum_i x_i\gamma_i^2(\mu_{ji}/2)\hat d_{i0}`.
"""

from __future__ import annotations

import math

import numba
import numpy as np

from .basis import LAG_W, LAG_X, NODES_MAX, laguerre_all
from .closed_forms import (LAM_SPLIT_HI, centre_index, eval_like_dense, eval_transport_dense,
                           eval_transport_dense2, like_pair_table, use_closed_forms)
from .integrals import pair_transport_quadrature, transport_work

__all__ = ["solve_transport", "make_workspace", "collision_matrices", "source_vectors", "TRANSPORT_OUTPUTS",
           "source_rule", "N_MAX", "SCHEME_ORDER", "SCHEME_GMD06"]

#: largest supported Sonine order (limited by the tabulated quadrature rules)
N_MAX = (NODES_MAX - 8) // 2
SCHEME_ORDER = 0
SCHEME_GMD06 = 1

#: names of the entries of ``out`` filled by :func:`solve_transport`
TRANSPORT_OUTPUTS = ("D_star", "Dp_star", "Dprime_star", "K_dpp", "K_l", "K_lam", "eta_r",
                     "vector_singular", "heat_singular", "tensor_singular", "nu_star")


#: Gauss rules of the Gamma(d/2) density for the source projections, [d - 2, n, :n]
SRC_X, SRC_W = LAG_X, LAG_W


def source_rule(d):
    """(nodes, weights) tables of the Gamma(d/2) density used for the sources."""
    return SRC_X[int(d) - 2], SRC_W[int(d) - 2]


@numba.njit(cache=True, error_model="numpy", inline="always")
def _norm(k, r, d):
    """Norm (d/2)_{k+r}/k! of the Sonine function of order k and rank r (basis.sonine_norm)."""
    out = 1.0
    for j in range(k + r):
        out *= d / 2.0 + j
    for j in range(1, k + 1):
        out /= j
    return out


@numba.njit(cache=True, error_model="numpy")
def make_workspace(N, M):
    """Work arrays of :func:`solve_transport` for orders ``N``, ``M`` (reuse across points).

    ``(self_families, cross_families, powers, cache, quadrature, like, solver)``: the
    families are ``[species, family (VL, VM, TL, TM), m, k, l]``; ``cache`` holds the
    parameters the like-particle families were computed for (they depend on
    :math:`\alpha_{ii}` only); ``quadrature`` is :func:`.integrals.transport_work`; ``like``
    holds :func:`.closed_forms.like_pair_table` of the closed-form table in use; ``solver``
    holds the per-point arrays of :func:`solve_transport`: the species parameters
    ``(8, 2)``, the collision matrices ``(2, 2N, 2N)``, the work arrays of
    :func:`source_vectors`, the linear systems ``(8, 4N^2)`` and their right-hand sides
    ``(12, 2N)``.
    """
    fs = np.empty((2, 4, M + 1, N, N))
    fc = np.empty((2, 4, M + 1, N, N))
    mon = np.empty(4 * (2 * N + M + 4) ** 2)
    cache = np.full(6, np.nan)
    like = np.empty(4 * (M + 1) * N * N * (2 * N + M + 4))
    solver = (np.empty((8, 2)), np.empty((2, 2 * N, 2 * N)),
              (np.empty((4, 2 * N)), np.empty((N + M + 4, 4, N + M + 2)), np.empty((2, N)), np.full(1, np.nan)),
              np.empty((8, 4 * N * N)), np.empty((12, 2 * N)))
    return fs, fc, mon, cache, transport_work(N, M), like, solver


@numba.njit(cache=True, error_model="numpy")
def _pair(d, N, M, u, lam, cf, fam, mon, work, like):
    """Families of one pair: closed forms where :func:`.closed_forms.use_closed_forms`
    (every physical pair up to lambda = 1e6; ``like``: the table at u = 1/2 about 3/2,
    :func:`.closed_forms.like_pair_table`, or empty), else the quadrature."""
    C, D, L, R = cf
    if C.shape[0] > 0 and use_closed_forms(u, lam):
        if like.shape[0] > 0 and lam >= LAM_SPLIT_HI:
            eval_like_dense(like, L, N, M, lam, fam, mon)
        else:
            eval_transport_dense(C, D, L, R, N, M, u, lam, fam, mon)
    else:
        pair_transport_quadrature(d, N, M, u, lam, fam[0], fam[1], fam[2], fam[3], work)


@numba.njit(cache=True, error_model="numpy")
def collision_matrices(d, N, M, x, theta, s, alpha_self, alpha12, mu_ji, aref, cf, ws):
    r"""Reduced collision matrices of the vector and tensor problems, shape (2N, 2N).

    Row ``i*N + k`` is the projection of the equation of species ``i`` on its Sonine
    function of order ``k``, divided by its norm (so the matrices are frequencies in
    units of :math:`\nu_0`); column ``j*N + l`` multiplies :math:`\hat x_{jl}`.

    Parameters
    ----------
    d : float
        Dimension.
    N, M : int
        Sonine order; highest reference order.
    x, theta, s : array (2,)
        Mole fractions, :math:`\theta_i = m_iv_0^2/2T_i`, :math:`s_{ii} = (\sigma_i/\sigma_{12})^{d-1}`.
    alpha_self : array (2,)
        :math:`\alpha_{11}, \alpha_{22}`.
    alpha12 : float
    mu_ji : array (2,)
        :math:`\mu_{21}, \mu_{12}` (mass fraction of the partner).
    aref : array (2, M+1)
        Sonine coefficients of the reference distributions (``aref[i, 0] = 1``,
        ``aref[i, 1] = 0``, ``aref[i, 2] = c_i/2``, ...).
    cf : tuple
        ``closed_forms.dense_table(d, N, M)``; if empty the quadrature is used.
    ws : tuple
        Work arrays from :func:`make_workspace` (``N``, ``M`` as here); the matrices
        returned are two of them (overwritten by the next call).
    """
    fs, fc, mon, cache, work, like, solver = ws
    LV = solver[1][0]   # every entry is set below
    LT = solver[1][1]
    sp = 2.0 * math.pi ** ((d - 1.0) / 2.0) / math.gamma(d / 2.0)  # |S^{d-1}| / sqrt(pi)
    inv_tn = 1.0 / (1.0 - 1.0 / d)
    key = d * 1.0e6 + N * 1.0e3 + M * 10.0 + (1.0 if cf[0].shape[0] > 0 else 0.0)
    if cf[0].shape[0] > 0 and cache[2] != key:
        if 4 * (M + 1) * N * N * (cf[2] + 1) > like.shape[0]:
            raise ValueError("make_workspace: like-pair table too narrow for the closed forms")
        like_pair_table(cf[0], cf[1], cf[2], cf[3], N, M, like)
    for i in range(2):
        # like collisions (q^2 = 1/2, lambda = 1 + alpha_ii) depend on alpha_ii only
        if not (cache[i] == alpha_self[i] and cache[2] == key):
            if i == 1 and cache[0] == alpha_self[1] and cache[2] == key:
                fs[1, :, :, :, :] = fs[0]
            else:
                _pair(d, N, M, 0.5, 1.0 + alpha_self[i], cf, fs[i], mon, work, like)
            cache[i] = alpha_self[i]
    cache[2] = key
    # cross collisions: u = theta_j/(theta_i + theta_j), lambda = mu_ji (1 + alpha12)/u
    u1 = theta[1] / (theta[0] + theta[1])
    u2 = theta[0] / (theta[1] + theta[0])
    lam1 = mu_ji[0] * (1.0 + alpha12) / u1
    lam2 = mu_ji[1] * (1.0 + alpha12) / u2
    C, D, L, R = cf
    nmon = (D + 1) * (L + 1)
    if (C.shape[0] > 0 and use_closed_forms(u1, lam1) and use_closed_forms(u2, lam2)
            and centre_index(lam1) == centre_index(lam2) and 2 * nmon <= mon.shape[0]):
        eval_transport_dense2(C, D, L, R, N, M, u1, lam1, u2, lam2, fc[0], fc[1], mon[:nmon], mon[nmon:])
    else:
        _pair(d, N, M, u1, lam1, cf, fc[0], mon, work, like[:0])
        _pair(d, N, M, u2, lam2, cf, fc[1], mon, work, like[:0])
    for i in range(2):
        j = 1 - i
        prs = x[i] * s[i] * sp * math.sqrt(2.0 / theta[i])
        prc = x[j] * sp * math.sqrt(1.0 / theta[i] + 1.0 / theta[j])
        rv = math.sqrt(theta[i] / theta[j])
        rt = theta[i] / theta[j]
        for k in range(N):
            nv = _norm(k, 1, d)
            nt = _norm(k, 2, d) / inv_tn
            for l in range(N):
                vs = 0.0
                ts = 0.0
                vm = 0.0
                tm = 0.0
                for m in range(M + 1):
                    ci = aref[i, m]
                    cj = aref[j, m]
                    if ci != 0.0:
                        vs += ci * prs * (fs[i, 0, m, k, l] + fs[i, 1, m, k, l])
                        ts += ci * prs * (fs[i, 2, m, k, l] + fs[i, 3, m, k, l])
                        vm += ci * fc[i, 1, m, k, l]
                        tm += ci * fc[i, 3, m, k, l]
                    if cj != 0.0:
                        vs += cj * prc * fc[i, 0, m, k, l]
                        ts += cj * prc * fc[i, 2, m, k, l]
                LV[i * N + k, i * N + l] = -vs / nv
                LT[i * N + k, i * N + l] = -ts / nt
                LV[i * N + k, j * N + l] = -prc * rv * vm / nv
                LT[i * N + k, j * N + l] = -prc * rt * tm / nt
    return LV, LT


@numba.njit(cache=True, error_model="numpy")
def source_vectors(d, N, M, x, gamma, theta, dgamma, mass_over_mbar, aref, daref, qx, qw, sw):
    r"""Reduced sources of the four problems, each of length 2N (rows as in the matrices).

    .. math::

        \hat A_{ik} &= -\big\langle YL_k\{\partial_{x_1}\!\ln n_i\,\Pi_i - \partial_{x_1}\!\ln\gamma_i
                     [(d/2 - Y)\Pi_i + Y\Pi_i'] + \textstyle\sum_m\partial_{x_1}a_{m,i}L_m\}\big\rangle/N^{(1)}_k\\
        \hat B_{ik} &= \big[-\langle YL_k\Pi_i\rangle + \tfrac{m_i/\bar m}{2\gamma_i}
                     \langle(dL_k + 2YL_k')\Pi_i\rangle\big]/N^{(1)}_k\\
        \hat C_{ik} &= \langle YL_k\{(1 + d/2 - Y)\Pi_i + Y\Pi_i'\}\rangle/N^{(1)}_k\\
        \hat D_{ik} &= 2\theta_i\langle Y^2L^{(d/2+1)}_k(\Pi_i' - \Pi_i)\rangle/N^{(2)}_k

    with :math:`Y\sim\mathrm{Gamma}(d/2)`, :math:`L_k = L_k^{(d/2)}`,
    :math:`\Pi_i(y) = \sum_m a_{m,i}L_m^{(d/2-1)}(y)`, evaluated by a Gauss rule exact for
    these polynomials.  ``sw = (S, Lag, nrm, key)`` are work arrays (:func:`make_workspace`)
    of shapes ``(4, >= 2N)``, ``(>= N + M + 4, 4, >= max(N, M) + 1)``, ``(2, >= N)`` and
    ``(1,)``: the four sources returned are the rows of ``S``; ``Lag`` and ``nrm`` hold the
    Laguerre functions at the nodes of the rule ``qx`` and the norms, computed when ``key``
    is not the code of ``(d, N, M)`` (the rule must be the same for the same ``d``).
    """
    n = min(N + M + 4, qx.shape[0] - 1)
    S, Lag, nrm, key = sw
    SA = S[0, : 2 * N]
    SB = S[1, : 2 * N]
    SC = S[2, : 2 * N]
    SD = S[3, : 2 * N]
    S[:, :] = 0.0
    k_dnm = d * 1.0e6 + N * 1.0e3 + M
    if key[0] != k_dnm:     # the Laguerre functions at the nodes and the norms depend on (d, N, M) only
        for a in range(n):
            y = qx[n, a]
            laguerre_all(d / 2.0, y, N + 1, Lag[a, 0])
            laguerre_all(d / 2.0 + 1.0, y, N + 1, Lag[a, 1])
            laguerre_all(d / 2.0 - 1.0, y, M + 1, Lag[a, 2])
            laguerre_all(d / 2.0, y, M + 1, Lag[a, 3])   # dL_m^(a)/dy = -L_{m-1}^(a+1)
        for k in range(N):
            nrm[0, k] = _norm(k, 1, d)
            nrm[1, k] = _norm(k, 2, d)
        key[0] = k_dnm
    for i in range(2):
        dln_n = 1.0 / x[0] if i == 0 else -1.0 / x[1]
        dln_g = dgamma[i] / gamma[i]
        pai = mass_over_mbar[i] / (2.0 * gamma[i])
        for a in range(n):
            y = qx[n, a]
            w = qw[n, a]
            Lv = Lag[a, 0]
            Lt = Lag[a, 1]
            Lm = Lag[a, 2]
            dLm = Lag[a, 3]
            Pi = 0.0
            dPi = 0.0
            dA = 0.0
            for m in range(M + 1):
                Pi += aref[i, m] * Lm[m]
                if m >= 1:
                    dPi -= aref[i, m] * dLm[m - 1]
                dA += daref[i, m] * Lm[m]
            fa = dln_n * Pi - dln_g * ((0.5 * d - y) * Pi + y * dPi) + dA
            fc = (1.0 + 0.5 * d - y) * Pi + y * dPi
            for k in range(N):
                dLk = -Lt[k - 1] if k >= 1 else 0.0
                SA[i * N + k] -= w * y * Lv[k] * fa
                SB[i * N + k] += w * (-y * Lv[k] * Pi + pai * (d * Lv[k] + 2.0 * y * dLk) * Pi)
                SC[i * N + k] += w * y * Lv[k] * fc
                SD[i * N + k] += w * 2.0 * theta[i] * y * y * Lt[k] * (dPi - Pi)
    for i in range(2):
        for k in range(N):
            SA[i * N + k] /= nrm[0, k]
            SB[i * N + k] /= nrm[0, k]
            SC[i * N + k] /= nrm[0, k]
            SD[i * N + k] /= nrm[1, k]
    return SA, SB, SC, SD


@numba.njit(cache=True, error_model="numpy")
def _cooling_operator(L, N, zeta, s_x, r, shift, out):
    """``out = L - zeta T - shift zeta I`` with ``T`` the projected (T d_T + p d_p): diagonal
    (s_x + k + r), sub-diagonal -k, per species block."""
    out[:, :] = L
    for i in range(2):
        for k in range(N):
            out[i * N + k, i * N + k] = (L[i * N + k, i * N + k] - zeta * (s_x + k + r)) - shift * zeta
            if k >= 1:
                out[i * N + k, i * N + k - 1] = L[i * N + k, i * N + k - 1] - zeta * (-k)


@numba.njit(cache=True, error_model="numpy")
def _lu_solve(M, rhs):
    """Solve ``M x = rhs`` by LU with partial pivoting (``M``, ``rhs`` are overwritten;
    ``rhs`` holds the solution).  Returns the sign of det(M) (0.0 if singular)."""
    n = M.shape[0]
    sign = 1.0
    for c in range(n):
        piv = c
        big = abs(M[c, c])
        for r in range(c + 1, n):
            if abs(M[r, c]) > big:
                big = abs(M[r, c])
                piv = r
        if big == 0.0 or not math.isfinite(big):
            for r in range(n):
                rhs[r] = math.nan
            return 0.0
        if piv != c:
            for k in range(n):
                t = M[c, k]
                M[c, k] = M[piv, k]
                M[piv, k] = t
            t = rhs[c]
            rhs[c] = rhs[piv]
            rhs[piv] = t
            sign = -sign
        if M[c, c] < 0.0:
            sign = -sign
        inv = 1.0 / M[c, c]
        for r in range(c + 1, n):
            f = M[r, c] * inv
            if f != 0.0:
                for k in range(c + 1, n):
                    M[r, k] -= f * M[c, k]
                rhs[r] -= f * rhs[c]
    for r in range(n - 1, -1, -1):
        acc = rhs[r]
        for k in range(r + 1, n):
            acc -= M[r, k] * rhs[k]
        rhs[r] = acc / M[r, r]
    return sign


@numba.njit(cache=True, error_model="numpy")
def _constrain(M, S, N, w1, w2, offset):
    """Replace row ``offset + N`` (species 2, order 0) by the momentum constraint."""
    for k in range(M.shape[1]):
        M[offset + N, k] = 0.0
    M[offset + N, offset] = w1
    M[offset + N, offset + N] = w2
    S[offset + N] = 0.0


@numba.njit(cache=True, error_model="numpy", inline="always")
def _set2(v, a, b):
    """``v[0], v[1] = a, b`` (the species pair of a work array)."""
    v[0] = a
    v[1] = b


@numba.njit(cache=True, error_model="numpy")
def _restrict(LVc, LTc, SAc, SBc, SCc, SDc, Nc, Nv, Nt, LV, LT, SA, SB, SC, SD):
    """Copy the orders ``< Nv`` (vector) and ``< Nt`` (tensor) of the order-``Nc`` matrices and sources."""
    for i in range(2):
        for k in range(Nv):
            for j in range(2):
                for l in range(Nv):
                    LV[i * Nv + k, j * Nv + l] = LVc[i * Nc + k, j * Nc + l]
    for i in range(2):
        for k in range(Nt):
            for j in range(2):
                for l in range(Nt):
                    LT[i * Nt + k, j * Nt + l] = LTc[i * Nc + k, j * Nc + l]
    for i in range(2):
        for k in range(Nv):
            SA[i * Nv + k] = SAc[i * Nc + k]
            SB[i * Nv + k] = SBc[i * Nc + k]
            SC[i * Nv + k] = SCc[i * Nc + k]
    for i in range(2):
        for k in range(Nt):
            SD[i * Nt + k] = SDc[i * Nc + k]


@numba.njit(cache=True, error_model="numpy")
def solve_transport(d, N, scheme, M, x1, mass_ratio, mu12, mu21, s11, s22, alpha11, alpha22,
                    alpha12, gamma1, gamma2, zeta, dzeta, dgamma1, dgamma2, aref, daref, cf, ws, out):
    r"""Solve the order-``N`` Chapman–Enskog problem; fill ``out`` (:data:`TRANSPORT_OUTPUTS`).

    Parameters
    ----------
    d : float
        Dimension, 2 or 3.
    N : int
        Sonine order (number of polynomials per species), 1 <= N <= :data:`N_MAX`; with
        ``scheme = SCHEME_GMD06`` it is ignored (vector 2, tensor 1, triangular).
    scheme : int
        :data:`SCHEME_ORDER` or :data:`SCHEME_GMD06`.
    M : int
        Highest order of the reference Sonine coefficients in ``aref``.
    x1, mass_ratio, mu12, mu21, s11, s22, alpha11, alpha22, alpha12 : float
        Mixture parameters (dimensionless).
    gamma1, gamma2, zeta, dzeta, dgamma1, dgamma2 : float
        HCS: :math:`T_i/T`, :math:`\zeta^*`, :math:`\partial_{x_1}\zeta^*`,
        :math:`\partial_{x_1}\gamma_i` (constant :math:`p, T`).
    aref, daref : array (2, M+1)
        Reference Sonine coefficients :math:`a_{m,i}` (``[:, 0] = 1``) and their
        :math:`x_1`-derivatives.
    cf : tuple
        ``closed_forms.dense_table(d, Nc, M)`` with ``Nc = N`` (2 for the GMD06 scheme), or
        the empty table to use the quadrature.
    ws : tuple
        :func:`make_workspace` ``(Nc, M)``.
    out : array (len(TRANSPORT_OUTPUTS),)
        Output.  The singular flags are 1.0 where the determinant of a system has the
        opposite sign to that of its collision part alone (a coefficient has passed
        through infinity between the elastic-like operator and the cooling one) or the
        solution is not finite.
    """
    par, _, srcw, sysw, vecw = ws[6]
    x, g, theta, s, alpha_self, mu_ji, dg, mom = par[0], par[1], par[2], par[3], par[4], par[5], par[6], par[7]
    _set2(x, x1, 1.0 - x1)
    _set2(g, gamma1, gamma2)
    _set2(theta, 1.0 / (mu21 * gamma1), 1.0 / (mu12 * gamma2))
    _set2(s, s11, s22)
    _set2(alpha_self, alpha11, alpha22)
    _set2(mu_ji, mu21, mu12)
    _set2(dg, dgamma1, dgamma2)
    mbar = x1 * mass_ratio + (1.0 - x1)
    _set2(mom, mass_ratio / mbar, 1.0 / mbar)
    Nv = 2 if scheme == SCHEME_GMD06 else N
    Nt = 1 if scheme == SCHEME_GMD06 else N
    Nc = max(Nv, Nt)
    di = 1 if d == 3.0 else 0
    LVc, LTc = collision_matrices(d, Nc, M, x, theta, s, alpha_self, alpha12, mu_ji, aref, cf, ws)
    SAc, SBc, SCc, SDc = source_vectors(d, Nc, M, x, g, theta, dg, mom, aref, daref, SRC_X[di], SRC_W[di], srcw)
    nv = 2 * Nv
    nt = 2 * Nt
    LV, LT, L0, T0, M1, M2, MA, MD = (sysw[0, : nv * nv].reshape((nv, nv)), sysw[1, : nt * nt].reshape((nt, nt)),
                                      sysw[2, : nv * nv].reshape((nv, nv)), sysw[3, : nt * nt].reshape((nt, nt)),
                                      sysw[4, : nv * nv].reshape((nv, nv)), sysw[5, : nv * nv].reshape((nv, nv)),
                                      sysw[6, : nv * nv].reshape((nv, nv)), sysw[7, : nt * nt].reshape((nt, nt)))
    SA, SB, SC, SD, tmp, tmpt, r1, r2, c, b, a, dd = (vecw[0, :nv], vecw[1, :nv], vecw[2, :nv], vecw[3, :nt],
                                                      vecw[4, :nv], vecw[5, :nt], vecw[6, :nv], vecw[7, :nv],
                                                      vecw[8, :nv], vecw[9, :nv], vecw[10, :nv], vecw[11, :nt])
    if Nv == Nc and Nt == Nc:   # the consistent scheme: the collision matrices and sources as they are
        LV, LT, SA, SB, SC, SD = LVc, LTc, SAc, SBc, SCc, SDc
    else:
        _restrict(LVc, LTc, SAc, SBc, SCc, SDc, Nc, Nv, Nt, LV, LT, SA, SB, SC, SD)
    if scheme == SCHEME_GMD06:   # mass rows see only the mass unknowns
        for i in range(2):
            for j in range(2):
                for l in range(1, Nv):
                    LV[i * Nv, j * Nv + l] = 0.0
    w1 = x1 * gamma1
    w2 = (1.0 - x1) * gamma2
    # reference operators without the cooling terms (singularity test)
    L0[:, :] = LV
    tmp[:] = 0.0
    _constrain(L0, tmp, Nv, w1, w2, 0)
    sign_v = _lu_solve(L0, tmp)
    T0[:, :] = LT
    tmpt[:] = 0.0
    sign_t = _lu_solve(T0, tmpt)
    # (B, C): with X = L - zeta T_B - 2 zeta, the coupled system [[X, -zeta], [zeta/2, X + 3zeta/2]]
    # decouples into (X + zeta)(b + 2c) = S_B + 2 S_C and (X + zeta/2)(b + c) = S_B + S_C
    _cooling_operator(LV, Nv, zeta, -1.5, 1.0, 1.0, M1)
    for r in range(nv):
        r1[r] = SB[r] + 2.0 * SC[r]
        r2[r] = SB[r] + SC[r]
    _constrain(M1, r1, Nv, w1, w2, 0)
    sg1 = _lu_solve(M1, r1)
    _cooling_operator(LV, Nv, zeta, -1.5, 1.0, 1.5, M2)
    _constrain(M2, r2, Nv, w1, w2, 0)
    sg2 = _lu_solve(M2, r2)
    for r in range(nv):
        c[r] = r1[r] - r2[r]
        b[r] = 2.0 * r2[r] - r1[r]
        a[r] = SA[r] + dzeta * (b[r] + c[r])
    _cooling_operator(LV, Nv, zeta, -0.5, 1.0, 0.0, MA)
    _constrain(MA, a, Nv, w1, w2, 0)
    sga = _lu_solve(MA, a)
    _cooling_operator(LT, Nt, zeta, -1.5, 2.0, 0.0, MD)
    dd[:] = SD
    sgd = _lu_solve(MD, dd)
    vec_bad = sga != sign_v
    heat_bad = sg1 != sign_v or sg2 != sign_v
    ten_bad = sgd != sign_t
    out[0] = -w1 * a[0]
    out[1] = -w1 * b[0]
    out[2] = -w1 * c[0]
    mui = (mu12, mu21)
    for slot, v in ((3, a), (4, b), (5, c)):
        tot = 0.0
        for i in range(2):
            v1 = v[i * Nv + 1] if Nv > 1 else 0.0
            tot += x[i] * g[i] * g[i] * (v[i * Nv] - v1) / mui[i]
        out[slot] = -0.5 * (d + 2.0) * tot
    eta = 0.0
    for i in range(2):
        eta += x[i] * g[i] * g[i] * 0.5 * mu_ji[i] * dd[i * Nt]
    out[6] = -eta
    # first-Sonine mass-flux frequency: the order-0 operator on the momentum-constrained unknowns
    out[10] = LV[0, 0] - LV[0, Nv] * w1 / w2
    out[7] = 1.0 if vec_bad else 0.0
    out[8] = 1.0 if heat_bad else 0.0
    out[9] = 1.0 if ten_bad else 0.0
    for k in range(7):
        if not math.isfinite(out[k]):
            out[7] = 1.0
