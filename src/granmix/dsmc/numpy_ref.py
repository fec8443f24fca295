"""Plain NumPy (vectorised) implementation of the same NTC step, for benchmarking
and cross-checking the compiled kernel.

Candidates of one step are drawn at once; accepted collisions are applied in
rounds of non-overlapping pairs (a candidate is executed in a round when both of
its particles appear in it for the first time; the others are re-tested with
the updated velocities in the next round, with the same acceptance number), which
reproduces the sequential semantics up to the order of independent events.
"""

from __future__ import annotations

import math

import numpy as np

__all__ = ["ntc_step_numpy"]


def _sigma_lambert(ghat, rng):
    n = ghat.shape[0]
    d = ghat.shape[1]
    if d == 3:
        z = 2.0 * rng.random(n) - 1.0
        r = np.sqrt(np.maximum(0.0, 1.0 - z * z))
        ph = 2.0 * math.pi * rng.random(n)
        p = ghat + np.stack([r * np.cos(ph), r * np.sin(ph), z], axis=1)
        return p / np.linalg.norm(p, axis=1)[:, None]
    st = 2.0 * rng.random(n) - 1.0
    ct = np.sqrt(np.maximum(0.0, 1.0 - st * st))
    ex, ey = ghat[:, 0], ghat[:, 1]
    return np.stack([ct * ex - st * ey, ct * ey + st * ex], axis=1)


def ntc_step_numpy(v, n1, m, sigp, alpha, beta, volume, gmax, rem, dtau, rng):
    """One NTC step (non-tracer mode).  ``rem`` is a length-1 array holding the
    candidate remainder.  Returns (ncand, ncoll, dissipated energy)."""
    n = v.shape[0]
    n2 = n - n1
    p = np.array([0.5 * n1 * (n1 - 1.0), 0.5 * n2 * (n2 - 1.0), float(n1) * n2])
    rates = p * sigp * beta * gmax / volume
    rtot = rates.sum()
    expected = rtot * dtau + rem[0]
    ncand = int(math.floor(expected))
    rem[0] = expected - ncand
    if ncand == 0:
        return 0, 0, 0.0
    u = rng.random(ncand)
    c = np.cumsum(rates) / rtot
    t = np.searchsorted(c[:2], u, side="right")
    r1 = rng.random(ncand)
    r2 = rng.random(ncand)
    i = np.empty(ncand, dtype=np.int64)
    j = np.empty(ncand, dtype=np.int64)
    s0 = t == 0
    s1 = t == 1
    s2 = t == 2
    i[s0] = (r1[s0] * n1).astype(np.int64)
    j[s0] = (r2[s0] * (n1 - 1)).astype(np.int64)
    j[s0] += j[s0] >= i[s0]
    i[s1] = n1 + (r1[s1] * n2).astype(np.int64)
    j[s1] = n1 + (r2[s1] * (n2 - 1)).astype(np.int64)
    j[s1] += j[s1] >= i[s1]
    i[s2] = (r1[s2] * n1).astype(np.int64)
    j[s2] = n1 + (r2[s2] * n2).astype(np.int64)
    ua = rng.random(ncand)
    mi = np.where(t == 1, m[1], m[0])
    mj = np.where(t == 0, m[0], m[1])
    al = alpha[t]
    # acceptance with the bound of this step; the running bound is raised afterwards
    g = np.linalg.norm(v[i] - v[j], axis=1)
    gm = gmax[t].copy()
    for tt in range(3):
        sel = t == tt
        if sel.any():
            gmax[tt] = max(gmax[tt], float(g[sel].max()))
    todo = np.nonzero(ua * gm < g)[0]
    ncoll = 0
    dE = 0.0
    while todo.size:
        ii = i[todo]
        jj = j[todo]
        seq = np.empty(2 * todo.size, dtype=np.int64)
        seq[0::2] = ii
        seq[1::2] = jj
        _, first = np.unique(seq, return_index=True)
        firstpos = np.full(n, -1, dtype=np.int64)
        firstpos[seq[first]] = first // 2
        k = np.arange(todo.size)
        free = (firstpos[ii] == k) & (firstpos[jj] == k)
        sel = todo[free]
        gv = v[i[sel]] - v[j[sel]]
        gg = np.linalg.norm(gv, axis=1)
        acc = ua[sel] * gm[sel] < gg
        sel = sel[acc]
        gv = gv[acc]
        gg = gg[acc]
        if sel.size:
            sh = _sigma_lambert(gv / gg[:, None], rng)
            gn = np.sum(sh * gv, axis=1)
            fac = (1.0 + al[sel]) * gn / (mi[sel] + mj[sel])
            v[i[sel]] -= (mj[sel] * fac)[:, None] * sh
            v[j[sel]] += (mi[sel] * fac)[:, None] * sh
            dE += float(np.sum(0.5 * (1 - al[sel] ** 2) * mi[sel] * mj[sel]
                               / (mi[sel] + mj[sel]) * gn ** 2))
            ncoll += sel.size
        todo = todo[~free]
    return ncand, ncoll, dE
