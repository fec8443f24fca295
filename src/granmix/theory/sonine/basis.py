r"""Sonine (generalized Laguerre) polynomials and the exact quadrature rules of the solver.

Conventions (granmix, ``docs/theory.md`` §13).  For species :math:`i` with Maxwellian
width :math:`a_i = m_i/(2T_i)` the reduced speed variable is :math:`y = a_i V^2 = X^2`,
:math:`\mathbf X = \sqrt{a_i}\,\mathbf V`.  The Sonine polynomials are the generalized
Laguerre polynomials

.. math::

    S^{(k)}_{\alpha}(y) = L_k^{(\alpha)}(y), \qquad
    \alpha = \tfrac d2 - 1\ \text{(scalar)},\quad \tfrac d2\ \text{(vector)},\quad
    \tfrac d2 + 1\ \text{(traceless tensor)},

orthogonal with respect to the Maxwellian: with :math:`Y = X^2 \sim \mathrm{Gamma}(d/2)`,

.. math::

    \langle L_k^{(d/2-1)} L_l^{(d/2-1)}\rangle = \delta_{kl}\frac{(d/2)_k}{k!},\quad
    \langle Y L_k^{(d/2)} L_l^{(d/2)}\rangle = \delta_{kl}\frac d2\frac{(d/2+1)_k}{k!},\quad
    \langle Y^2 L_k^{(d/2+1)} L_l^{(d/2+1)}\rangle = \delta_{kl}\frac d2\Big(\frac d2+1\Big)\frac{(d/2+2)_k}{k!}.

The collision integrals are evaluated with two Gauss rules that are exact for the
polynomial integrands that occur (see :mod:`granmix.theory.sonine.integrals`):

* the half-range Maxwell rule, weight :math:`g\,e^{-g^2}/\sqrt\pi` on :math:`(0,\infty)`,
  built by the Golub–Welsch method from the recurrence coefficients generated exactly by
  ``tools/derive/sonine_rules.py`` (module :mod:`._rules`);
* the Gauss–Hermite rule, weight :math:`e^{-h^2}/\sqrt\pi` on the real line.

The Laguerre (Sonine) polynomials follow [CC70]_; the rules are built as in [GW69]_.

References
----------
.. [GW69] G. H. Golub and J. H. Welsch, "Calculation of Gauss quadrature rules",
   Math. Comp. 23, 221 (1969), doi:10.1090/S0025-5718-69-99647-1.
.. [CC70] S. Chapman and T. G. Cowling, *The Mathematical Theory of Non-Uniform Gases*,
   3rd ed. (Cambridge University Press, 1970), §7.5 (Sonine polynomials).
"""

from __future__ import annotations


import numba
import numpy as np

from . import _rules

__all__ = [
    "laguerre_all",
    "sonine_norm",
    "halfrange_rule",
    "hermite_rule",
    "laguerre_rule",
    "NODES_MAX",
    "HALF_X",
    "HALF_W",
    "HERM_X",
    "HERM_W",
]

#: largest number of nodes of the tabulated rules
NODES_MAX = _rules.N_MAX


@numba.njit(cache=True, error_model="numpy")
def laguerre_all(alpha, y, n, out):
    r"""Fill ``out[0:n]`` with :math:`L_0^{(\alpha)}(y), \dots, L_{n-1}^{(\alpha)}(y)`.

    Three-term recurrence
    :math:`(k+1)L_{k+1} = (2k+1+\alpha-y)L_k - (k+\alpha)L_{k-1}` (Abramowitz & Stegun
    22.7.12), real or complex ``y``.

    Parameters
    ----------
    alpha : float
        Laguerre parameter, > -1.
    y : float or complex
        Argument (dimensionless reduced energy).
    n : int
        Number of polynomials, >= 0.
    out : ndarray
        Output, length >= n, same dtype family as ``y``.
    """
    if n <= 0:
        return
    out[0] = 1.0
    if n > 1:
        out[1] = 1.0 + alpha - y
    for k in range(1, n - 1):
        out[k + 1] = ((2.0 * k + 1.0 + alpha - y) * out[k] - (k + alpha) * out[k - 1]) / (k + 1.0)


def sonine_norm(k, rank, d):
    r"""Norm of the Sonine function of order ``k`` and tensor rank ``rank`` (0, 1, 2).

    .. math::

        N_k^{(r)} = \frac{\Gamma(k + d/2 + r)}{k!\,\Gamma(d/2)}
        = \big\langle Y^r\,[L_k^{(d/2-1+r)}(Y)]^2\big\rangle_{Y\sim\mathrm{Gamma}(d/2)}

    Parameters
    ----------
    k : int
        Sonine order, >= 0.
    rank : int
        0 (scalar), 1 (vector), 2 (tensor; the factor :math:`1 - 1/d` of the traceless
        contraction is not included).
    d : int
        Spatial dimension.

    Returns
    -------
    float

    Examples
    --------
    >>> sonine_norm(0, 1, 3), sonine_norm(1, 1, 3)   # d/2, (d/2)(d/2+1)
    (1.5, 3.75)
    """
    out = 1.0
    for j in range(k + rank):          # (d/2)_{k+rank}
        out *= d / 2 + j
    for j in range(1, k + 1):          # / k!
        out /= j
    return out


def _golub_welsch(a, b):
    r"""Nodes and weights from monic recurrence coefficients (``b[0]`` = total mass).

    Golub–Welsch eigenvalues, each node refined by Newton steps on the orthonormal
    polynomial of degree ``n``, and the weights from the Christoffel function
    :math:`w_k = 1/\sum_{j<n}\hat p_j(x_k)^2` (a sum of positive terms, so even the
    tiny weights of the outermost nodes keep full relative accuracy).
    """
    n = len(a)
    a = np.asarray(a, dtype=float)
    b = np.asarray(b, dtype=float)
    J = np.diag(a)
    if n > 1:
        off = np.sqrt(b[1:n])
        J += np.diag(off, 1) + np.diag(off, -1)
    x = np.linalg.eigvalsh(J)
    sb = np.sqrt(b)

    def orthonormal(x):
        p_prev = np.zeros_like(x)
        p = np.full_like(x, 1.0 / sb[0])
        dp_prev = np.zeros_like(x)
        dp = np.zeros_like(x)
        ssq = p * p
        for k in range(n):
            nb = sb[k + 1] if k + 1 < n else sb[-1] if n > 1 else 1.0
            if k + 1 == n:  # p_n up to a positive factor (only its zeros and sign matter)
                nb = 1.0
            p_next = ((x - a[k]) * p - (sb[k] if k > 0 else 0.0) * p_prev) / nb
            dp_next = (p + (x - a[k]) * dp - (sb[k] if k > 0 else 0.0) * dp_prev) / nb
            p_prev, p = p, p_next
            dp_prev, dp = dp, dp_next
            if k + 1 < n:
                ssq = ssq + p * p
        return p, dp, ssq

    for _ in range(3):
        pn, dpn, _ssq = orthonormal(x)
        x = x - pn / dpn
    _pn, _dpn, ssq = orthonormal(x)
    return x, 1.0 / ssq


def halfrange_rule(n):
    r"""``n``-point Gauss rule of the weight :math:`g e^{-g^2}/\sqrt\pi` on :math:`(0,\infty)`.

    Exact for polynomials of degree :math:`\le 2n-1`; the weights sum to
    :math:`1/(2\sqrt\pi)`.
    """
    if not 1 <= n <= NODES_MAX:
        raise ValueError(f"n={n}: must be in [1, {NODES_MAX}]")
    return _golub_welsch(_rules.A[:n], _rules.B[:n])


def hermite_rule(n):
    r"""``n``-point Gauss–Hermite rule of the normalized weight :math:`e^{-h^2}/\sqrt\pi`."""
    if not 1 <= n <= NODES_MAX:
        raise ValueError(f"n={n}: must be in [1, {NODES_MAX}]")
    a = np.zeros(n)
    b = np.array([1.0] + [k / 2.0 for k in range(1, n)])
    return _golub_welsch(a, b)


def laguerre_rule(n, alpha):
    r"""``n``-point Gauss rule of the Gamma density :math:`y^\alpha e^{-y}/\Gamma(\alpha+1)`."""
    a = np.array([2.0 * k + alpha + 1.0 for k in range(n)])
    b = np.array([1.0] + [k * (k + alpha) for k in range(1, n)])
    return _golub_welsch(a, b)


def _table(rule):
    X = np.zeros((NODES_MAX + 1, NODES_MAX))
    W = np.zeros((NODES_MAX + 1, NODES_MAX))
    for n in range(1, NODES_MAX + 1):
        x, w = rule(n)
        X[n, :n] = x
        W[n, :n] = w
    return X, W


RULE_TABLES_FILE = "_rule_tables.npz"
"""The tabulated rules, generated by ``python tools/derive/sonine_rule_tables.py`` from
:func:`build_rule_tables` (``--check`` verifies that the stored file is current)."""


def build_rule_tables() -> dict:
    """Every tabulated rule, ``n = 1 ... NODES_MAX``: ``HALF_X/W`` (half-range Maxwell),
    ``HERM_X/W`` (Gauss–Hermite), ``LAG_X/W[d - 2]`` (Gamma(d/2) density, d = 2, 3); row ``n``
    holds the ``n``-point rule in its first ``n`` entries.  About 2 s: granmix loads the
    stored result (:data:`RULE_TABLES_FILE`) instead of building it at import."""
    half, herm = _table(halfrange_rule), _table(hermite_rule)
    lag = [_table(lambda n, a=d / 2 - 1: laguerre_rule(n, a)) for d in (2, 3)]
    return {"HALF_X": half[0], "HALF_W": half[1], "HERM_X": herm[0], "HERM_W": herm[1],
            "LAG_X": np.stack([t[0] for t in lag]), "LAG_W": np.stack([t[1] for t in lag]),
            "N_MAX": np.array(NODES_MAX), "RECURRENCE": np.stack([np.asarray(_rules.A, float),
                                                                  np.asarray(_rules.B, float)])}


def _load_rule_tables() -> dict:
    from importlib import resources

    try:
        with resources.files(__package__).joinpath(RULE_TABLES_FILE).open("rb") as fh:
            with np.load(fh) as z:
                tables = {k: z[k] for k in z.files}
    except FileNotFoundError:
        return build_rule_tables()
    current = (int(tables["N_MAX"]) == NODES_MAX and np.array_equal(
        tables["RECURRENCE"], np.stack([np.asarray(_rules.A, float), np.asarray(_rules.B, float)])))
    return tables if current else build_rule_tables()


_TABLES = _load_rule_tables()
#: ``HALF_X[n, :n]``, ``HALF_W[n, :n]``: the n-point half-range Maxwell rule
HALF_X, HALF_W = _TABLES["HALF_X"], _TABLES["HALF_W"]
#: ``HERM_X[n, :n]``, ``HERM_W[n, :n]``: the n-point normalized Gauss–Hermite rule
HERM_X, HERM_W = _TABLES["HERM_X"], _TABLES["HERM_W"]
#: ``LAG_X[d - 2, n, :n]``, ``LAG_W[d - 2, n, :n]``: the n-point rule of the Gamma(d/2) density
LAG_X, LAG_W = _TABLES["LAG_X"], _TABLES["LAG_W"]
