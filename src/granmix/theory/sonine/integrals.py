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

__all__ = ["perp_tables", "pair_transport_families", "pair_scalar_family", "nodes_transport",
           "nodes_scalar"]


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
    The parallel integrals are sums over the ``n x n`` nodes of the product rule of
    weighted products of one-dimensional Laguerre functions; they are formed as matrix
    products (nodes x N)^T (nodes x N), so the work is done by BLAS.
    """
    n = 2 * N + M + 1
    nn = n * n
    q = np.sqrt(q2)
    p = np.sqrt(1.0 - q2)
    beta = 0.5 * (d - 3.0)
    hh, t1, t2 = perp_tables(beta, max(N, M + 1))
    inv_d = 1.0 / d
    # per-node one-dimensional functions (rows: nodes)
    XE = np.empty((nn, N))    # x E_i(x)
    E_ = np.empty((nn, N))    # E_i(x)
    X2F = np.empty((nn, N))   # x^2 F_i(x)
    F_ = np.empty((nn, N))    # F_i(x)
    DV = np.empty((nn, N))    # x' E_j(x') - x E_j(x)
    EV = np.empty((nn, N))    # E_j(x') - E_j(x)
    TV0 = np.empty((nn, N))   # x'^2 F_j(x') - x^2 F_j(x)
    TV1 = np.empty((nn, N))   # (2 x x' - (x^2+x'^2)/d) F_j(x') - (2 - 2/d) x^2 F_j(x)
    TV2 = np.empty((nn, N))   # F_j(x') - F_j(x)
    ZE = np.empty((nn, N))    # z E_l(z)
    Z2F = np.empty((nn, N))   # z^2 F_l(z)
    FZ = np.empty((nn, N))    # F_l(z)
    WPX = np.empty((M + 1, nn))  # w L_a^(-1/2)(x^2)
    WPZ = np.empty((M + 1, nn))  # w L_m^(-1/2)(z^2)
    Ex = np.empty(N)
    Exp = np.empty(N)
    Ez = np.empty(N)
    Fx = np.empty(N)
    Fxp = np.empty(N)
    Fz = np.empty(N)
    Px = np.empty(M + 1)
    Pz = np.empty(M + 1)
    r = 0
    for a in range(n):
        g = HALF_X[n, a]
        wg = HALF_W[n, a]
        for b in range(n):
            hv = HERM_X[n, b]
            w = wg * HERM_W[n, b]
            x = q * g + p * hv
            z = -p * g + q * hv
            xp = q * (1.0 - lam) * g + p * hv
            x2 = x * x
            xp2 = xp * xp
            z2 = z * z
            laguerre_all(0.5, x2, N, Ex)
            laguerre_all(0.5, xp2, N, Exp)
            laguerre_all(0.5, z2, N, Ez)
            laguerre_all(1.5, x2, N, Fx)
            laguerre_all(1.5, xp2, N, Fxp)
            laguerre_all(1.5, z2, N, Fz)
            laguerre_all(-0.5, x2, M + 1, Px)
            laguerre_all(-0.5, z2, M + 1, Pz)
            c1 = 2.0 * x * xp - (x2 + xp2) * inv_d
            c1l = (2.0 - 2.0 * inv_d) * x2
            for j in range(N):
                XE[r, j] = x * Ex[j]
                E_[r, j] = Ex[j]
                X2F[r, j] = x2 * Fx[j]
                F_[r, j] = Fx[j]
                DV[r, j] = xp * Exp[j] - x * Ex[j]
                EV[r, j] = Exp[j] - Ex[j]
                TV0[r, j] = xp2 * Fxp[j] - x2 * Fx[j]
                TV1[r, j] = c1 * Fxp[j] - c1l * Fx[j]
                TV2[r, j] = Fxp[j] - Fx[j]
                ZE[r, j] = z * Ez[j]
                Z2F[r, j] = z2 * Fz[j]
                FZ[r, j] = Fz[j]
            for m in range(M + 1):
                WPX[m, r] = w * Px[m]
                WPZ[m, r] = w * Pz[m]
            r += 1
    U = np.zeros((M + 1, N, N))
    W = np.zeros((M + 1, N, N))
    A0 = np.zeros((M + 1, N, N))
    A1 = np.zeros((M + 1, N, N))
    A2 = np.zeros((M + 1, N, N))
    Av = np.empty((M + 1, N, N))
    B0 = np.empty((M + 1, N, N))
    B1 = np.empty((M + 1, N, N))
    B2 = np.empty((M + 1, N, N))
    B3 = np.empty((M + 1, N, N))
    S = np.empty((nn, N))
    for m in range(M + 1):
        wz = WPZ[m]
        if m != 1:
            for rr in range(nn):
                for j in range(N):
                    S[rr, j] = wz[rr] * XE[rr, j]
            U[m] = np.dot(S.T, DV)
            for rr in range(nn):
                for j in range(N):
                    S[rr, j] = wz[rr] * E_[rr, j]
            W[m] = np.dot(S.T, EV)
            for rr in range(nn):
                for j in range(N):
                    S[rr, j] = wz[rr] * X2F[rr, j]
            A0[m] = np.dot(S.T, TV0)
            for rr in range(nn):
                for j in range(N):
                    S[rr, j] = wz[rr] * F_[rr, j]
            A1[m] = np.dot(S.T, TV1)
            A2[m] = np.dot(S.T, TV2)
        wx = WPX[m]   # split index aa = m of the particle-1 reference polynomial
        for rr in range(nn):
            for j in range(N):
                S[rr, j] = wx[rr] * DV[rr, j]
        Av[m] = np.dot(S.T, ZE)
        for rr in range(nn):
            for j in range(N):
                S[rr, j] = wx[rr] * TV0[rr, j]
        B0[m] = np.dot(S.T, Z2F)
        B1[m] = np.dot(S.T, FZ)
        for rr in range(nn):
            for j in range(N):
                S[rr, j] = wx[rr] * TV2[rr, j]
        B2[m] = np.dot(S.T, Z2F)
        B3[m] = np.dot(S.T, FZ)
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
        for k in range(N):
            for l in range(N):
                sv = 0.0
                st = 0.0
                for i in range(l + 1):
                    for j in range(k + 1):
                        aa = l - i
                        bb = k - j
                        if aa == bb:
                            sv += hh[aa] * U[m, i, j]
                            st += (1.0 - inv_d) * hh[aa] * A0[m, i, j]
                        sv += t1[aa, bb] * W[m, i, j]
                        st += t1[aa, bb] * A1[m, i, j] + (1.0 - inv_d) * t2[aa, bb] * A2[m, i, j]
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
                        t1v = t1[bb, c] if c < t1.shape[0] and bb < t1.shape[0] else 0.0
                        sv += t0v * Av[aa, j, l]
                        st += (1.0 - inv_d) * t0v * B0[aa, j, l] - inv_d * t1v * B2[aa, j, l]
                        st += -inv_d * t0v * s1_0 * B1[aa, j, l] + c_tm * t1v * s1_0 * B3[aa, j, l]
                        if l >= 1:
                            st += inv_d * t0v * s1_0 * B1[aa, j, l - 1] - c_tm * t1v * s1_0 * B3[aa, j, l - 1]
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
