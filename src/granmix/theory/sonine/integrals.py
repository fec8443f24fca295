r"""Exact collision integrals between Sonine functions of two Maxwellians, any order.

For an ordered pair of species :math:`(i, j)` ("particle 1" of species :math:`i`,
"particle 2" of species :math:`j`) with Maxwellian widths :math:`a_i = m_i/2T_i`,
:math:`a_j = m_j/2T_j` and the collision rule
:math:`\mathbf v_1' = \mathbf v_1 - w(\hat\sigma\cdot\mathbf g)\hat\sigma`,
:math:`w = \mu_{ji}(1+\alpha_{ij})`, every collision integral of the Chapman–Enskog
problem is, in the weak form (``docs/theory.md`` §13),

.. math::

    \int d\mathbf v_1\,\psi(\mathbf v_1)\,J_{ij}[f_{M,i}P_1, f_{M,j}P_2]
    = n_i n_j\sigma_{ij}^{d-1}\,|S^{d-1}|\,b^{-1/2}\;
      \mathcal E\big[(\hat{\mathbf e}\cdot\tilde{\mathbf g})_+\,P_1(\mathbf X)P_2(\mathbf Z)
      \{\psi(\mathbf X') - \psi(\mathbf X)\}\big]

with :math:`\mathbf X = \sqrt{a_i}\mathbf v_1`, :math:`\mathbf Z = \sqrt{a_j}\mathbf v_2`
independent Gaussians of density :math:`\pi^{-d/2}e^{-X^2}`,
:math:`b = a_ia_j/(a_i+a_j)`, :math:`\tilde{\mathbf g} = q\mathbf X - p\mathbf Z`,
:math:`q^2 = a_j/(a_i+a_j) = 1 - p^2`, :math:`\hat{\mathbf e}` any fixed unit vector
(isotropy), and :math:`\mathbf X' = \mathbf X - q\lambda(\hat{\mathbf e}\cdot\tilde{\mathbf g})
\hat{\mathbf e}`, :math:`\lambda = w/q^2`.  The expectation :math:`\mathcal E` is reduced
exactly:

1. Components perpendicular to :math:`\hat{\mathbf e}` are not changed by the collision.
   Each Sonine polynomial is split by the addition theorem of the Laguerre polynomials
   (Szegő, *Orthogonal Polynomials*, 1975, Eq. (5.1.11)),
   :math:`L_k^{(\alpha+\beta+1)}(x^2 + R) = \sum_{i\le k} L_i^{(\alpha)}(x^2)\,L_{k-i}^{(\beta)}(R)`,
   with :math:`x` the parallel component, :math:`R = |\mathbf X_\perp|^2` and
   :math:`\beta = (d-3)/2` (the natural parameter of :math:`R\sim\mathrm{Gamma}((d-1)/2)`),
   so the perpendicular expectations are the exact Laguerre norms and their banded
   moments (:func:`perp_tables`).
2. The parallel components :math:`x = X_\parallel`, :math:`z = Z_\parallel` are rotated to
   :math:`g = qx - pz`, :math:`h = px + qz` (independent), so that
   :math:`x = qg + ph`, :math:`z = -pg + qh`, :math:`x' = q(1-\lambda)g + ph`; the
   remaining two-dimensional integral of a polynomial against
   :math:`g_+e^{-g^2-h^2}/\pi` is evaluated by the product of the half-range Maxwell and
   the Gauss–Hermite rules with enough nodes to be exact.

Families (``k`` = test function order, ``l`` = trial function order, ``m`` = order of the
scalar Sonine polynomial :math:`L_m^{(d/2-1)}` carried by the *other* particle):

* ``VL[m, k, l]``: :math:`\psi = \mathbf X'L_k^{(d/2)}(X'^2)\cdot`,
  :math:`P_1 = \mathbf X L_l^{(d/2)}(X^2)`, :math:`P_2 = L_m^{(d/2-1)}(Z^2)`;
* ``VM[m, k, l]``: same test, :math:`P_1 = L_m^{(d/2-1)}(X^2)`,
  :math:`P_2 = \mathbf Z L_l^{(d/2)}(Z^2)`;
* ``TL``, ``TM``: the same with the traceless tensors
  :math:`\mathsf R(\mathbf X) L^{(d/2+1)}`, :math:`\mathsf R(\mathbf X) = \mathbf X\mathbf X - X^2\mathsf I/d`,
  contracted fully;
* ``SS[k, m, n]``: scalar test :math:`L_k^{(d/2-1)}(X'^2)`, :math:`P_1 = L_m^{(d/2-1)}(X^2)`,
  :math:`P_2 = L_n^{(d/2-1)}(Z^2)` (homogeneous cooling state).

All values are dimensionless functions of :math:`(d, q^2, \lambda)`; the prefactors that
make them collision frequencies are applied in :mod:`granmix.theory.sonine.transport`.
The families are checked against the closed forms of the symbolic engine
``tools/derive/engine.py`` (``tests/theory/test_sonine_integrals.py``).

The collision integrals generalize those of [GMD06]_; the addition theorem is [Sz75]_ (5.1.11).

References
----------
.. [GMD06] V. Garzó, J. M. Montanero and J. W. Dufty, "Mass and heat fluxes for a binary
   granular mixture at low density", Phys. Fluids 18, 083305 (2006).
.. [Sz75] G. Szegő, *Orthogonal Polynomials*, 4th ed. (AMS, 1975).
"""

from __future__ import annotations

import numba
import numpy as np

from .basis import HALF_W, HALF_X, HERM_W, HERM_X, laguerre_all

__all__ = ["perp_tables", "pair_transport_families", "pair_transport_quadrature", "transport_work",
           "pair_scalar_family", "nodes_transport", "nodes_scalar"]


@numba.njit(cache=True, error_model="numpy")
def perp_tables(beta, n):
    r"""Perpendicular Laguerre moments for :math:`R\sim\mathrm{Gamma}(\beta+1)`.

    Returns ``h[a] = E[L_a^2] = (beta+1)_a/a!``, ``t1[a, b] = E[R L_a L_b]`` and
    ``t2[a, b] = E[R^2 L_a L_b]`` for ``a, b < n`` (:math:`L = L^{(\beta)}`), from
    :math:`R L_b = -(b+1)L_{b+1} + (2b+\beta+1)L_b - (b+\beta)L_{b-1}`.
    """
    m = n + 2
    h = np.empty(m)
    h[0] = 1.0
    for a in range(1, m):
        h[a] = h[a - 1] * (beta + a) / a
    R = np.zeros((m, m))  # R[a, b]: coefficient of L_a in R L_b
    for b in range(m):
        if b + 1 < m:
            R[b + 1, b] = -(b + 1.0)
        R[b, b] = 2.0 * b + beta + 1.0
        if b >= 1:
            R[b - 1, b] = -(b + beta)
    R2 = R @ R
    t1 = np.empty((n, n))
    t2 = np.empty((n, n))
    for a in range(n):
        for b in range(n):
            t1[a, b] = h[a] * R[a, b]
            t2[a, b] = h[a] * R2[a, b]
    return h[:n].copy(), t1, t2


def nodes_transport(N, M):
    """Nodes per axis that make the transport families exact (tensor degree 4N + 2M)."""
    return 2 * N + M + 1


def nodes_scalar(K, M1, M2):
    """Nodes per axis that make ``SS`` exact (degree 2(K + M1 + M2))."""
    return K + M1 + M2 + 1


@numba.njit(cache=True, error_model="numpy")
def transport_work(N, M):
    """Work arrays of :func:`pair_transport_quadrature` for orders ``N``, ``M`` (any ``d``).

    A tuple of 2-D arrays: the node functions and the weighted stacks of the product rule
    (function-major: one row per function, ``n*n`` columns, ``n = 2N + M + 1``), the matrix
    products, the node coordinates and the Laguerre values at the nodes, the perpendicular
    tables of :func:`perp_tables` for ``d = 2`` (row 0) and ``d = 3`` (row 1), and the
    recurrence coefficients of :func:`_laguerre_chain`.
    """
    n = 2 * N + M + 1
    nn = n * n
    mz = max(M, 1)          # reference orders m != 1: 0, 2, ..., M
    mx = M + 1
    npt = max(N, M + 1)
    hh = np.empty((2, npt))
    t1 = np.empty((2, npt * npt))
    t2 = np.empty((2, npt * npt))
    for di in range(2):
        h_, a_, b_ = perp_tables(0.5 * (di - 1.0), npt)
        hh[di] = h_
        t1[di] = a_.ravel()
        t2[di] = b_.ravel()
    rec = np.empty((3, npt))
    for k in range(npt):    # (k+1) L_{k+1} = (2k + 1/2 - y) L_k - (k - 1/2) L_{k-1}, alpha = -1/2
        rec[0, k] = (2.0 * k + 0.5) / (k + 1.0)
        rec[1, k] = 1.0 / (k + 1.0)
        rec[2, k] = (k - 0.5) / (k + 1.0)
    return (np.empty((mz * N, nn)), np.empty((mz * N, nn)), np.empty((2 * N, nn)), np.empty((3 * N, nn)),
            np.empty((mx * N, nn)), np.empty((2 * mx * N, nn)), np.empty((N, nn)), np.empty((2 * N, nn)),
            np.empty((mz * N, 2 * N)), np.empty((mz * N, 3 * N)), np.empty((mx * N, N)), np.empty((2 * mx * N, 2 * N)),
            np.empty((11, nn)), np.empty((9 * npt, nn)), hh, t1, t2, rec)


@numba.njit(cache=True, error_model="numpy", inline="always")
def _laguerre_chain(y, n, rec, P, E, F):
    r""":math:`P_k = L_k^{(-1/2)}(y)`, :math:`E_k = L_k^{(1/2)}(y)`, :math:`F_k = L_k^{(3/2)}(y)`
    for ``k < n`` at every node (``y``, row ``k`` of ``P``, ``E``, ``F``: the values at the
    nodes): the three-term recurrence (Abramowitz & Stegun 22.7.12) with the coefficients
    ``rec`` of :func:`transport_work`, then :math:`L_k^{(\alpha+1)} = \sum_{i\le k}
    L_i^{(\alpha)}` (A&S 22.7.30) twice."""
    nn = y.shape[0]
    for r in range(nn):
        P[0, r] = 1.0
        E[0, r] = 1.0
        F[0, r] = 1.0
    if n > 1:
        for r in range(nn):
            P[1, r] = 0.5 - y[r]
            E[1, r] = 1.5 - y[r]
            F[1, r] = 2.5 - y[r]
    for k in range(1, n - 1):
        a = rec[0, k]
        b = rec[1, k]
        c = rec[2, k]
        p0, p1, p2 = P[k - 1], P[k], P[k + 1]
        for r in range(nn):
            p2[r] = (a - b * y[r]) * p1[r] - c * p0[r]
        e1, e2 = E[k], E[k + 1]
        for r in range(nn):
            e2[r] = e1[r] + p2[r]
        f1, f2 = F[k], F[k + 1]
        for r in range(nn):
            f2[r] = f1[r] + e2[r]


@numba.njit(cache=True, error_model="numpy", fastmath={"contract", "nsz"})
def pair_transport_families(d, N, M, q2, lam, VL, VM, TL, TM):
    r"""Vector and tensor families of one ordered pair, orders ``k, l < N``, ``m <= M``.

    Parameters
    ----------
    d : float
        Spatial dimension (2 or 3).
    N : int
        Number of Sonine polynomials of the trial/test functions.
    M : int
        Highest order of the scalar reference polynomials (0: Maxwellian; 2: fourth
        cumulant; ``K + 1`` for the HCS of order ``K``).  ``m = 1`` is skipped (zero
        by the definition of the temperature).
    q2 : float
        :math:`q^2 = a_j/(a_i + a_j) = \theta_j/(\theta_i+\theta_j)`, in (0, 1).
    lam : float
        :math:`\lambda = \mu_{ji}(1+\alpha_{ij})/q^2`.
    VL, VM, TL, TM : ndarray, shape (M+1, N, N)
        Outputs (see the module docstring); entries with ``m = 1`` are set to zero.

    Notes
    -----
    Allocates its work arrays (:func:`transport_work`); repeated calls should use
    :func:`pair_transport_quadrature` with work arrays made once.
    """
    pair_transport_quadrature(d, N, M, q2, lam, VL, VM, TL, TM, transport_work(N, M))


@numba.njit(cache=True, error_model="numpy", fastmath={"contract", "nsz"})
def pair_transport_quadrature(d, N, M, q2, lam, VL, VM, TL, TM, work):
    r""":func:`pair_transport_families` with the work arrays ``work`` of :func:`transport_work`.

    The parallel integrals are sums over the ``n x n`` nodes of the product rule of
    weighted products of one-dimensional Laguerre functions.  The products that share a
    reference polynomial and a Laguerre family are one matrix product over the nodes
    (``(orders m, i) x nodes``) (``j x nodes``)^T, the weights and the reference polynomials
    folded into the left factor and the powers of :math:`x` into the right one, so the work
    is done by four BLAS calls without allocation.  Every function is a row of values at
    the nodes, computed by loops over the nodes with one output each (vectorized); the
    Laguerre functions of the three parameters come from one recurrence
    (:func:`_laguerre_chain`).
    """
    AE, AF, BE, BF, LAv, LB, ZE, ZZ, RE, RF, RAv, RB, nd, lg, hh_, t1_, t2_, rec = work
    n = 2 * N + M + 1
    nn = n * n
    mx = M + 1
    q = np.sqrt(q2)
    p = np.sqrt(1.0 - q2)
    di = 1 if d == 3.0 else 0
    beta = 0.5 * (d - 3.0)
    npt = hh_.shape[1]
    hh = hh_[di]
    t1 = t1_[di].reshape((npt, npt))
    t2 = t2_[di].reshape((npt, npt))
    inv_d = 1.0 / d
    c1d = 2.0 - 2.0 * inv_d
    ql = q * (1.0 - lam)
    X, Z, XP, W, X2, XP2, Z2, C1, C1L = nd[0], nd[1], nd[2], nd[3], nd[4], nd[5], nd[6], nd[7], nd[8]
    DV, TV0 = nd[9], nd[10]
    Px, Ex, Fx = lg[0:npt], lg[npt:2 * npt], lg[2 * npt:3 * npt]
    Pxp, Exp, Fxp = lg[3 * npt:4 * npt], lg[4 * npt:5 * npt], lg[5 * npt:6 * npt]
    Pz, Ez, Fz = lg[6 * npt:7 * npt], lg[7 * npt:8 * npt], lg[8 * npt:9 * npt]
    for a in range(n):
        g = HALF_X[n, a]
        wg = HALF_W[n, a]
        for b in range(n):
            hv = HERM_X[n, b]
            r = a * n + b
            W[r] = wg * HERM_W[n, b]
            X[r] = q * g + p * hv
            Z[r] = -p * g + q * hv
            XP[r] = ql * g + p * hv
    for r in range(nn):
        X2[r] = X[r] * X[r]
    for r in range(nn):
        XP2[r] = XP[r] * XP[r]
    for r in range(nn):
        Z2[r] = Z[r] * Z[r]
    for r in range(nn):
        C1[r] = 2.0 * X[r] * XP[r] - (X2[r] + XP2[r]) * inv_d
    for r in range(nn):
        C1L[r] = c1d * X2[r]
    _laguerre_chain(X2, npt, rec, Px, Ex, Fx)
    _laguerre_chain(XP2, N, rec, Pxp, Exp, Fxp)
    _laguerre_chain(Z2, npt, rec, Pz, Ez, Fz)
    for j in range(N):
        be0, be1, bf0, bf1, bf2 = BE[j], BE[N + j], BF[j], BF[N + j], BF[2 * N + j]
        ze, zz0, zz1 = ZE[j], ZZ[j], ZZ[N + j]
        ex, exp_, fx, fxp, ez, fz = Ex[j], Exp[j], Fx[j], Fxp[j], Ez[j], Fz[j]
        # one output per loop: few runtime alias checks, so that each loop is vectorized
        for r in range(nn):
            DV[r] = XP[r] * exp_[r] - X[r] * ex[r]
        for r in range(nn):
            TV0[r] = XP2[r] * fxp[r] - X2[r] * fx[r]
        for r in range(nn):
            be0[r] = X[r] * DV[r]
        for r in range(nn):
            be1[r] = exp_[r] - ex[r]
        for r in range(nn):
            bf0[r] = X2[r] * TV0[r]
        for r in range(nn):
            bf1[r] = C1[r] * fxp[r] - C1L[r] * fx[r]
        for r in range(nn):
            bf2[r] = fxp[r] - fx[r]
        for r in range(nn):
            ze[r] = Z[r] * ez[r]
        for r in range(nn):
            zz0[r] = Z2[r] * fz[r]
        zz1[:] = fz
        for m in range(mx):
            lav, lb0, lb2, px = LAv[m * N + j], LB[m * N + j], LB[(mx + m) * N + j], Px[m]
            for r in range(nn):
                lav[r] = (W[r] * px[r]) * DV[r]
            for r in range(nn):
                lb0[r] = (W[r] * px[r]) * TV0[r]
            for r in range(nn):
                lb2[r] = (W[r] * px[r]) * bf2[r]
            if m != 1:
                o = (m - 1 if m > 1 else 0) * N
                ae, af, pz = AE[o + j], AF[o + j], Pz[m]
                for r in range(nn):
                    ae[r] = (W[r] * pz[r]) * ex[r]
                for r in range(nn):
                    af[r] = (W[r] * pz[r]) * fx[r]
    np.dot(AE, BE.T, RE)
    np.dot(AF, BF.T, RF)
    np.dot(LAv, ZE.T, RAv)
    np.dot(LB, ZZ.T, RB)
    # perpendicular contractions
    s1_0 = beta + 1.0      # E[R L_0] ;  E[R L_1] = -(beta + 1)
    c_tm = 1.0 / (d - 1.0) - inv_d
    for m in range(M + 1):
        for k in range(N):
            for l in range(N):
                VL[m, k, l] = 0.0
                VM[m, k, l] = 0.0
                TL[m, k, l] = 0.0
                TM[m, k, l] = 0.0
        if m == 1:
            continue
        o = (m - 1 if m > 1 else 0) * N
        for k in range(N):
            for l in range(N):
                sv = 0.0
                st = 0.0
                for i in range(l + 1):
                    for j in range(k + 1):
                        aa = l - i
                        bb = k - j
                        if aa == bb:
                            sv += hh[aa] * RE[o + i, j]
                            st += (1.0 - inv_d) * hh[aa] * RF[o + i, j]
                        sv += t1[aa, bb] * RE[o + i, N + j]
                        st += t1[aa, bb] * RF[o + i, N + j] + (1.0 - inv_d) * t2[aa, bb] * RF[o + i, 2 * N + j]
                VL[m, k, l] = sv
                TL[m, k, l] = st
        # particle 1 carries L_m^{(d/2-1)}(X^2) = sum_a L_a^{(-1/2)}(x^2) L_{m-a}^{(beta)}(R)
        for k in range(N):
            for l in range(N):
                sv = 0.0
                st = 0.0
                for aa in range(m + 1):
                    c = m - aa
                    for j in range(k + 1):
                        bb = k - j
                        t0v = hh[bb] if bb == c else 0.0
                        t1v = t1[bb, c] if c < npt and bb < npt else 0.0
                        b0 = RB[aa * N + j, l]
                        b1 = RB[aa * N + j, N + l]
                        b2 = RB[(mx + aa) * N + j, l]
                        b3 = RB[(mx + aa) * N + j, N + l]
                        sv += t0v * RAv[aa * N + j, l]
                        st += (1.0 - inv_d) * t0v * b0 - inv_d * t1v * b2
                        st += -inv_d * t0v * s1_0 * b1 + c_tm * t1v * s1_0 * b3
                        if l >= 1:
                            st += (inv_d * t0v * s1_0 * RB[aa * N + j, N + l - 1]
                                   - c_tm * t1v * s1_0 * RB[(mx + aa) * N + j, N + l - 1])
                VM[m, k, l] = sv
                TM[m, k, l] = st


@numba.njit(cache=True, error_model="numpy", fastmath={"contract", "nsz"})
def pair_scalar_family(d, K, M1, M2, q2, lam, SS):
    r"""Scalar family ``SS[k, m, n]`` (``k <= K``, ``m <= M1``, ``n <= M2``) of one pair.

    Real or complex ``q2``, ``lam`` (complex-step derivatives of the homogeneous cooling
    state); ``SS`` must have the matching dtype.
    """
    n_nodes = K + M1 + M2 + 1
    q = np.sqrt(q2)
    p = np.sqrt(1.0 - q2)
    beta = 0.5 * (d - 3.0)
    hh, t1, t2 = perp_tables(beta, max(K, M1) + 1)
    zero = q2 * 0.0
    C = np.zeros((M2 + 1, M1 + 1, K + 1)) * (zero + 1.0)
    Px = np.empty(max(K, M1) + 1) * (zero + 1.0)
    Pxp = np.empty(K + 1) * (zero + 1.0)
    Pz = np.empty(M2 + 1) * (zero + 1.0)
    for a in range(n_nodes):
        g = HALF_X[n_nodes, a]
        wg = HALF_W[n_nodes, a]
        for b in range(n_nodes):
            hv = HERM_X[n_nodes, b]
            w = wg * HERM_W[n_nodes, b]
            x = q * g + p * hv
            z = -p * g + q * hv
            xp = q * (1.0 - lam) * g + p * hv
            laguerre_all(-0.5, x * x, max(K, M1) + 1, Px)
            laguerre_all(-0.5, xp * xp, K + 1, Pxp)
            laguerre_all(-0.5, z * z, M2 + 1, Pz)
            for nn in range(M2 + 1):
                wn = w * Pz[nn]
                for aa in range(M1 + 1):
                    wa = wn * Px[aa]
                    for j in range(K + 1):
                        C[nn, aa, j] += wa * (Pxp[j] - Px[j])
    for k in range(K + 1):
        for m in range(M1 + 1):
            for nn in range(M2 + 1):
                s = zero
                for j in range(k + 1):
                    aa = m - (k - j)
                    if 0 <= aa <= m:
                        s += hh[k - j] * C[nn, aa, j]
                SS[k, m, nn] = s
