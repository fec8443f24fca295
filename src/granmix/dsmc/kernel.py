"""Compiled (numba) DSMC kernels for the spatially homogeneous inelastic Boltzmann
equation of a binary mixture of smooth hard spheres (d = 3) or disks (d = 2).

Layout of the particle arrays
-----------------------------
``v`` is an ``(N, d)`` float64 array; particles ``0 .. n1-1`` are species 1 and
``n1 .. N-1`` species 2.  Masses ``m = (m1, m2)``; pair types are indexed
``0 = 11, 1 = 22, 2 = 12``.

Collision algorithm (no-time-counter / majorant, Bird)
------------------------------------------------------
For each pair type ``t`` the majorant rate of candidate collisions is

    R_t = P_t * sigma_t^(d-1) * beta_d * gmax_t / V,

with ``P_t`` the number of pairs (N1(N1-1)/2, N2(N2-1)/2, N1 N2), ``V`` the volume,
``beta_d = int dsigma Theta(sigma.g) (sigma.g)/|g| = pi^((d-1)/2)/Gamma((d+1)/2)``
(pi in 3d, 2 in 2d) and ``gmax_t`` a running upper bound of the relative speed.
In a step of length ``dtau`` the kernel draws ``floor(R dtau + remainder)``
candidates (``R = sum_t R_t``), the pair type of each with probability
``R_t/R``, a uniformly random pair of that type, and accepts it with
probability ``|g|/gmax_t``.  The collision vector of an accepted pair is then
drawn from the density ``∝ Theta(sigma.g)(sigma.g)`` on the unit sphere, so that
the overall rate of collisions with ``sigma`` in ``dsigma`` is
``sigma_ij^(d-1) Theta(sigma.g)(sigma.g) dsigma / V`` per pair: exactly the
hard-sphere Boltzmann kernel.  Candidates are processed sequentially with the
updated velocities and are assigned equally spaced times inside the step (the
uniformised Markov jump process of the Kac master equation).

Collision rule: ``v_i' = v_i - mu_ji (1 + alpha_ij)(sigma.g) sigma``,
``v_j' = v_j + mu_ij (1 + alpha_ij)(sigma.g) sigma``, ``g = v_i - v_j``,
``mu_ij = m_i/(m_i + m_j)``; it conserves momentum and dissipates
``(1 - alpha^2) m_i m_j (sigma.g)^2 / (2 (m_i + m_j))``.

Tracer mode: species 1 are test particles (x1 -> 0): no 11 collisions, and 12
collisions change only the tracer velocity (the bath is not perturbed).
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

# column layout of the per-step time series written by ``advance``
SERIES_COLS = (
    "s",          # scaled time at the end of the step
    "ds",         # scaled-time increment of the step
    "T1",         # species temperatures (internal velocity units)
    "T2",
    "v4_1",       # <|v|^4> per species (internal units)
    "v4_2",
    "pxy",        # P_xy / (n T) of the "system" (all particles, bath in tracer mode)
    "dlnT",       # -ln(E_after/E_before) from collisional dissipation in this step
    "drift",      # |P_after - P_before| / sqrt(M sum m v^2) in the step (system)
    "ncoll",      # accepted collisions in this step
    "ncand",      # candidates processed in this step
    "pdiag",      # (P_xx + P_yy) / (2 n T)
    "v6_1",       # <|v|^6> per species (internal units)
    "v6_2",
)
NCOLS = len(SERIES_COLS)
COL = {name: k for k, name in enumerate(SERIES_COLS)}

# layout of the ``clock`` state array
CLK_TAU, CLK_S, CLK_NCOLL, CLK_NCAND, CLK_MAXDRIFT, CLK_REM, CLK_NRESCALE, CLK_LOGSCALE = range(8)
NCLK = 8


@njit(cache=True)
def seed_numba(seed):
    """Seed numba's internal Mersenne-Twister (must be called inside jitted code)."""
    np.random.seed(seed)  # noqa


@njit(cache=True)
def make_rng_state(seed):
    """Seed numba's generator with ``np.random.seed`` (inside jitted code) and draw
    from it the 256-bit state of the fast xoshiro256+ generator used by the
    collision kernel (numba's ``np.random.random`` costs ~9 ns per draw, which
    would dominate the cost of a collision candidate)."""
    np.random.seed(seed)
    st = np.empty(4, dtype=np.uint64)
    for k in range(4):
        hi = np.uint64(np.random.randint(0, 2**32))
        lo = np.uint64(np.random.randint(0, 2**32))
        st[k] = (hi << np.uint64(32)) | lo
    if st[0] == 0 and st[1] == 0 and st[2] == 0 and st[3] == 0:
        st[0] = np.uint64(0x9E3779B97F4A7C15)
    return st


@njit(cache=True, inline="always")
def _next_u64(rs):
    """xoshiro256+ (Blackman & Vigna); state in the uint64[4] array ``rs``."""
    s0 = rs[0]
    s1 = rs[1]
    s2 = rs[2]
    s3 = rs[3]
    result = s0 + s3
    t = s1 << np.uint64(17)
    s2 ^= s0
    s3 ^= s1
    s1 ^= s2
    s0 ^= s3
    s2 ^= t
    s3 = (s3 << np.uint64(45)) | (s3 >> np.uint64(19))
    rs[0] = s0
    rs[1] = s1
    rs[2] = s2
    rs[3] = s3
    return result


@njit(cache=True, inline="always")
def _rand(rs):
    """Uniform double in [0, 1) from the upper 53 bits."""
    return float(_next_u64(rs) >> np.uint64(11)) * (1.0 / 9007199254740992.0)


@njit(cache=True)
def uniform_array(rs, n):
    """n uniforms from the kernel generator (testing / reproducibility)."""
    out = np.empty(n)
    for k in range(n):
        out[k] = _rand(rs)
    return out


@njit(cache=True, inline="always")
def _sample_sigma(rs, d, gx, gy, gz, g, out):
    """Draw a unit vector with density ∝ Theta(s.g)(s.g) around ghat; store in out."""
    if d == 3:
        # Lambert trick: ghat + (uniform point on the unit sphere), normalised,
        # is exactly cosine-distributed around ghat in three dimensions.
        z = 2.0 * _rand(rs) - 1.0
        r = math.sqrt(max(0.0, 1.0 - z * z))
        ph = 2.0 * math.pi * _rand(rs)
        px = gx / g + r * math.cos(ph)
        py = gy / g + r * math.sin(ph)
        pz = gz / g + z
        nn = math.sqrt(px * px + py * py + pz * pz)
        if nn == 0.0:  # measure-zero event
            out[0] = gx / g
            out[1] = gy / g
            out[2] = gz / g
        else:
            out[0] = px / nn
            out[1] = py / nn
            out[2] = pz / nn
    else:
        # 2d: the angle theta to ghat has density cos(theta)/2 on (-pi/2, pi/2),
        # i.e. sin(theta) is uniform on (-1, 1).
        st = 2.0 * _rand(rs) - 1.0
        ct = math.sqrt(max(0.0, 1.0 - st * st))
        ex = gx / g
        ey = gy / g
        out[0] = ct * ex - st * ey
        out[1] = ct * ey + st * ex


@njit(cache=True, inline="always")
def _collide(v, i, j, mi, mj, alpha, s, d, update_j):
    """Inelastic collision of particles i, j with unit vector s (s.g > 0 expected).

    Returns the kinetic energy dissipated, (1-alpha^2) mi mj (s.g)^2/(2(mi+mj)).
    """
    gn = 0.0
    for k in range(d):
        gn += s[k] * (v[i, k] - v[j, k])
    fac = (1.0 + alpha) * gn / (mi + mj)
    for k in range(d):
        v[i, k] -= mj * fac * s[k]
    if update_j:
        for k in range(d):
            v[j, k] += mi * fac * s[k]
    return 0.5 * (1.0 - alpha * alpha) * mi * mj / (mi + mj) * gn * gn


@njit(cache=True)
def collide_pair(vi, vj, mi, mj, alpha, sigma_hat):
    """Python-callable single collision (testing): returns (vi', vj', dissipated)."""
    d = vi.shape[0]
    v = np.empty((2, d))
    v[0, :] = vi
    v[1, :] = vj
    de = _collide(v, 0, 1, mi, mj, alpha, sigma_hat, d, True)
    return v[0].copy(), v[1].copy(), de


@njit(cache=True)
def ntc_step(rs, v, n1, m, sigp, alpha, beta, volume, gmax, clock, dtau, tracer,
             track, pos, tlast, sigma_log, nlog):
    """One NTC step of length ``dtau`` (internal time).

    Updates ``v`` in place, the running bounds ``gmax`` (3,), the candidate remainder
    ``clock[CLK_REM]`` and the counters; returns (ncand, ncoll, dissipated energy of
    the system).  If ``track``: tracer (species-1) positions are advanced exactly in
    continuous time (``pos``, ``tlast``).  If ``nlog > 0``: the first ``nlog``
    accepted collisions record (sigma.ghat, type) into ``sigma_log`` (testing).
    """
    n = v.shape[0]
    d = v.shape[1]
    n2 = n - n1
    tau0 = clock[CLK_TAU]
    p11 = 0.0 if tracer else 0.5 * n1 * (n1 - 1.0)
    p22 = 0.5 * n2 * (n2 - 1.0)
    p12 = float(n1) * n2
    r11 = p11 * sigp[0] * beta * gmax[0] / volume
    r22 = p22 * sigp[1] * beta * gmax[1] / volume
    r12 = p12 * sigp[2] * beta * gmax[2] / volume
    rtot = r11 + r22 + r12
    gstep = gmax.copy()
    c1 = r11 / rtot
    c2 = (r11 + r22) / rtot
    expected = rtot * dtau + clock[CLK_REM]
    ncand = int(math.floor(expected))
    clock[CLK_REM] = expected - ncand
    s = np.empty(d)
    ncoll = 0
    dE = 0.0
    m1 = m[0]
    m2 = m[1]
    for c in range(ncand):
        u = _rand(rs)
        if u < c1:
            t = 0
            i = int(_rand(rs) * n1)
            j = int(_rand(rs) * (n1 - 1))
            if j >= i:
                j += 1
            mi = m1
            mj = m1
        elif u < c2:
            t = 1
            i = n1 + int(_rand(rs) * n2)
            j = n1 + int(_rand(rs) * (n2 - 1))
            if j >= i:
                j += 1
            mi = m2
            mj = m2
        else:
            t = 2
            i = int(_rand(rs) * n1)
            j = n1 + int(_rand(rs) * n2)
            mi = m1
            mj = m2
        if d == 3:
            gx = v[i, 0] - v[j, 0]
            gy = v[i, 1] - v[j, 1]
            gz = v[i, 2] - v[j, 2]
            g = math.sqrt(gx * gx + gy * gy + gz * gz)
        else:
            gx = v[i, 0] - v[j, 0]
            gy = v[i, 1] - v[j, 1]
            gz = 0.0
            g = math.sqrt(gx * gx + gy * gy)
        # acceptance with the bound used for the candidate number of this step;
        # a relative speed above it raises the running bound for the next steps
        # (Bird) and is accepted with probability 1
        gm = gstep[t]
        if g > gm:
            if g > gmax[t]:
                gmax[t] = g
        elif _rand(rs) * gm >= g:
            continue
        if g == 0.0:
            continue
        _sample_sigma(rs, d, gx, gy, gz, g, s)
        if track:
            tc = tau0 + (c + 0.5) * dtau / ncand
            if i < n1:
                for k in range(d):
                    pos[i, k] += v[i, k] * (tc - tlast[i])
                tlast[i] = tc
            if j < n1:
                for k in range(d):
                    pos[j, k] += v[j, k] * (tc - tlast[j])
                tlast[j] = tc
        one_sided = tracer and t == 2
        de = _collide(v, i, j, mi, mj, alpha[t], s, d, not one_sided)
        if not one_sided:
            dE += de
        if ncoll < nlog:
            gn = 0.0
            for k in range(d):
                gn += s[k] * (gx if k == 0 else (gy if k == 1 else gz))
            sigma_log[ncoll, 0] = gn / g
            sigma_log[ncoll, 1] = t
            sigma_log[ncoll, 2] = de
        ncoll += 1
    clock[CLK_TAU] = tau0 + dtau
    clock[CLK_NCOLL] += ncoll
    clock[CLK_NCAND] += ncand
    return ncand, ncoll, dE


@njit(cache=True)
def _species_sums(v, lo, hi, out, base):
    """Per-species sums over p in [lo, hi): out[base + 0..d-1] = sum v,
    S2, S4, sum vx vy, sum (vx^2 + vy^2), S6 at base + d .. base + d + 4."""
    d = v.shape[1]
    s2 = 0.0
    s4 = 0.0
    s6 = 0.0
    sxy = 0.0
    sdg = 0.0
    if d == 3:
        px = 0.0
        py = 0.0
        pz = 0.0
        for p in range(lo, hi):
            x = v[p, 0]
            y = v[p, 1]
            z = v[p, 2]
            px += x
            py += y
            pz += z
            a = x * x + y * y
            w = a + z * z
            w2 = w * w
            s2 += w
            s4 += w2
            s6 += w2 * w
            sxy += x * y
            sdg += a
        out[base] = px
        out[base + 1] = py
        out[base + 2] = pz
    else:
        px = 0.0
        py = 0.0
        for p in range(lo, hi):
            x = v[p, 0]
            y = v[p, 1]
            px += x
            py += y
            w = x * x + y * y
            w2 = w * w
            s2 += w
            s4 += w2
            s6 += w2 * w
            sxy += x * y
            sdg += w
        out[base] = px
        out[base + 1] = py
    out[base + d] = s2
    out[base + d + 1] = s4
    out[base + d + 2] = sxy
    out[base + d + 3] = sdg
    out[base + d + 4] = s6


@njit(cache=True)
def moments(v, n1, m, tracer, out):
    """Reductions over the particles.  ``out`` (length d + 9) receives
    [P_0..P_{d-1} (system momentum), sum m v^2 (system), S2_1, S4_1, S2_2, S4_2,
    sum m vx vy (system), sum m (vx^2 + vy^2) (system), S6_1, S6_2], where the
    "system" is all particles, or the bath only in the tracer mode,
    S2_i = sum_i |v|^2, S4_i = sum_i |v|^4 and S6_i = sum_i |v|^6."""
    n = v.shape[0]
    d = v.shape[1]
    nb = d + 5
    buf = np.zeros(2 * nb)
    _species_sums(v, 0, n1, buf, 0)
    _species_sums(v, n1, n, buf, nb)
    w1 = 0.0 if tracer else m[0]
    w2 = m[1]
    for k in range(d):
        out[k] = w1 * buf[k] + w2 * buf[nb + k]
    out[d] = w1 * buf[d] + w2 * buf[nb + d]
    out[d + 1] = buf[d]
    out[d + 2] = buf[d + 1]
    out[d + 3] = buf[nb + d]
    out[d + 4] = buf[nb + d + 1]
    out[d + 5] = w1 * buf[d + 2] + w2 * buf[nb + d + 2]
    out[d + 6] = w1 * buf[d + 3] + w2 * buf[nb + d + 3]
    out[d + 7] = buf[d + 4]
    out[d + 8] = buf[nb + d + 4]


@njit(cache=True)
def _raw_sums(v, lo, hi, mass, acc):
    """One pass over particles [lo, hi) of mass ``mass``: acc[0:d] += m sum v,
    acc[d] += m S2, acc[d+1] += S2, acc[d+2] += S4, acc[d+3] += S6,
    acc[d+4 : 2d+4] += m sum v^2 v_a, acc[2d+4 : 2d+4+d*d] += m sum v_a v_b."""
    d = v.shape[1]
    if d == 3:
        px = py = pz = 0.0
        s2 = s4 = s6 = 0.0
        qx = qy = qz = 0.0
        txx = tyy = tzz = txy = txz = tyz = 0.0
        for p in range(lo, hi):
            x = v[p, 0]
            y = v[p, 1]
            z = v[p, 2]
            w = x * x + y * y + z * z
            w2 = w * w
            px += x
            py += y
            pz += z
            s2 += w
            s4 += w2
            s6 += w2 * w
            qx += w * x
            qy += w * y
            qz += w * z
            txx += x * x
            tyy += y * y
            tzz += z * z
            txy += x * y
            txz += x * z
            tyz += y * z
        acc[0] += mass * px
        acc[1] += mass * py
        acc[2] += mass * pz
        acc[d + 4] += mass * qx
        acc[d + 5] += mass * qy
        acc[d + 6] += mass * qz
        b = 2 * d + 4
        acc[b + 0] += mass * txx
        acc[b + 1] += mass * txy
        acc[b + 2] += mass * txz
        acc[b + 3] += mass * txy
        acc[b + 4] += mass * tyy
        acc[b + 5] += mass * tyz
        acc[b + 6] += mass * txz
        acc[b + 7] += mass * tyz
        acc[b + 8] += mass * tzz
    else:
        px = py = 0.0
        s2 = s4 = s6 = 0.0
        qx = qy = 0.0
        txx = tyy = txy = 0.0
        for p in range(lo, hi):
            x = v[p, 0]
            y = v[p, 1]
            w = x * x + y * y
            w2 = w * w
            px += x
            py += y
            s2 += w
            s4 += w2
            s6 += w2 * w
            qx += w * x
            qy += w * y
            txx += x * x
            tyy += y * y
            txy += x * y
        acc[0] += mass * px
        acc[1] += mass * py
        acc[d + 4] += mass * qx
        acc[d + 5] += mass * qy
        b = 2 * d + 4
        acc[b + 0] += mass * txx
        acc[b + 1] += mass * txy
        acc[b + 2] += mass * txy
        acc[b + 3] += mass * tyy
    acc[d] += mass * s2
    acc[d + 1] += s2
    acc[d + 2] += s4
    acc[d + 3] += s6


@njit(cache=True)
def moments_fluxes(v, n1, m, out, fsum):
    """Fused single pass (no tracer mode): the reductions of :func:`moments` into
    ``out`` and, into ``fsum`` (length 2d + 3), the sums relative to the
    centre-of-mass velocity u = P/M, w = v - u (internal units):
    [sum_{species 1} m1 w_a (a < d), sum_p (m_p/2)|w|^2 w_a (a < d),
    sum_p m_p w_x w_y, sum_p m_p |w|^2, number of particles].  The centring is done
    algebraically from the uncentred sums (u is small compared with the thermal
    speed, so there is no significant cancellation)."""
    n = v.shape[0]
    d = v.shape[1]
    na = 2 * d + 4 + d * d
    a1 = np.zeros(na)
    a2 = np.zeros(na)
    _raw_sums(v, 0, n1, m[0], a1)
    _raw_sums(v, n1, n, m[1], a2)
    mtot = n1 * m[0] + (n - n1) * m[1]
    u = np.empty(d)
    for k in range(d):
        out[k] = a1[k] + a2[k]
        u[k] = out[k] / mtot
    e2 = a1[d] + a2[d]
    out[d] = e2
    out[d + 1] = a1[d + 1]
    out[d + 2] = a1[d + 2]
    out[d + 3] = a2[d + 1]
    out[d + 4] = a2[d + 2]
    b = 2 * d + 4
    out[d + 5] = a1[b + 1] + a2[b + 1]                      # sum m vx vy
    out[d + 6] = a1[b] + a2[b] + a1[b + d + 1] + a2[b + d + 1]  # sum m (vx^2 + vy^2)
    out[d + 7] = a1[d + 3]
    out[d + 8] = a2[d + 3]
    u2 = 0.0
    for k in range(d):
        u2 += u[k] * u[k]
    m1tot = n1 * m[0]
    for a in range(d):
        fsum[a] = a1[a] - m1tot * u[a]
        tu = 0.0
        for c in range(d):
            tu += u[c] * (a1[b + a * d + c] + a2[b + a * d + c])
        qa = a1[d + 4 + a] + a2[d + 4 + a]
        fsum[d + a] = 0.5 * (qa - u[a] * e2 - 2.0 * tu + 2.0 * mtot * u2 * u[a])
    fsum[2 * d] = a1[b + 1] + a2[b + 1] - mtot * u[0] * u[1]
    fsum[2 * d + 1] = e2 - mtot * u2
    fsum[2 * d + 2] = n


@njit(cache=True)
def flush_positions(v, n1, pos, tlast, tau):
    d = v.shape[1]
    for p in range(n1):
        dt = tau - tlast[p]
        for k in range(d):
            pos[p, k] += v[p, k] * dt
        tlast[p] = tau


@njit(cache=True)
def record_tracers(v, n1, pos, tlast, tau, u0, inv_v0):
    """Flush the tracer positions to time ``tau`` and return
    (<|r|^2>, <u0 . u>) over the n1 tracers, u = v * inv_v0 (scaled velocity)."""
    d = v.shape[1]
    msd = 0.0
    vc = 0.0
    for p in range(n1):
        dt = tau - tlast[p]
        r2 = 0.0
        uu = 0.0
        for k in range(d):
            pos[p, k] += v[p, k] * dt
            r2 += pos[p, k] * pos[p, k]
            uu += u0[p, k] * v[p, k]
        tlast[p] = tau
        msd += r2
        vc += uu * inv_v0
    return msd / n1, vc / n1


@njit(cache=True, inline="always")
def _thermal_energy(mom, d, msys):
    """Kinetic energy of the system relative to its centre of mass,
    (sum m v^2 - |P|^2/M)/2: the temperature, the time step and the cooling rate
    refer to the peculiar velocities (the centre-of-mass velocity is zero to
    round-off in the HCS; perturbations of the transport experiments may carry
    momentum)."""
    p2 = 0.0
    for k in range(d):
        p2 += mom[k] * mom[k]
    return 0.5 * (mom[d] - p2 / msys)


@njit(cache=True)
def advance(rs, v, n1, m, sigp, alpha, beta, volume, gmax, clock, nsteps, ds_target,
            nu_pref, v0fac, tracer, track, pos, tlast, series, row0, drift_tol, frec):
    """Run ``nsteps`` NTC steps, each of scaled length ~``ds_target``.

    Scaled time: ds = nu_pref * v0(T_sys) * dtau with v0 = v0fac * sqrt(T_sys),
    nu_pref = sqrt(pi) n sigma12^(d-1); the increment uses the logarithmic mean of
    v0 before/after the step (exact for exponential cooling inside the step).
    Velocities are rescaled to T_sys = 1 whenever T_sys < 0.8 (tracked positions are
    flushed first; displacements are invariant under this rescaling, see docs).
    Writes one row of ``series`` per step starting at ``row0``.  If ``frec`` has
    rows (transport experiments, not in the tracer mode), row ``row0 + st`` receives
    [s, log of the accumulated velocity scale, then the centre-of-mass flux sums of
    :func:`moments_fluxes`].  Returns
    the number of steps whose momentum drift exceeded ``drift_tol`` (0 if all fine).
    """
    n = v.shape[0]
    d = v.shape[1]
    n2 = n - n1
    mom = np.empty(d + 9)
    fsum = np.empty(2 * d + 3)
    record = frec.shape[0] > 0 and not tracer
    dummy_log = np.empty((1, 3))
    nsys = n2 if tracer else n
    msys = n2 * m[1] + (0.0 if tracer else n1 * m[0])
    moments(v, n1, m, tracer, mom)
    esys = _thermal_energy(mom, d, msys)
    pprev = mom[:d].copy()
    ucm = np.zeros(d)
    nbad = 0
    for st in range(nsteps):
        tsys = 2.0 * esys / (nsys * d)
        if tsys < 0.8:
            # rescale to T_sys = 1 and remove the residual centre-of-mass velocity
            # of the system (pure round-off, which in scaled variables would grow as
            # exp(zeta* s/2) since the k = 0 momentum mode is not damped while T
            # decays).  The running bounds gmax were recorded at T_sys <= 1 and stay
            # valid upper bounds, so they are not changed.
            if track:
                flush_positions(v, n1, pos, tlast, clock[CLK_TAU])
            fac = 1.0 / math.sqrt(tsys)
            lo = n1 if tracer else 0
            for k in range(d):
                ucm[k] = mom[k] / msys
            for p in range(n):
                if p >= lo:
                    for k in range(d):
                        v[p, k] = (v[p, k] - ucm[k]) * fac
                else:
                    for k in range(d):
                        v[p, k] *= fac
            clock[CLK_NRESCALE] += 1
            clock[CLK_LOGSCALE] += math.log(fac)
            moments(v, n1, m, tracer, mom)
            esys = _thermal_energy(mom, d, msys)
            tsys = 2.0 * esys / (nsys * d)
            for k in range(d):
                pprev[k] = mom[k]
        v0b = v0fac * math.sqrt(tsys)
        dtau = ds_target / (nu_pref * v0b)
        ncand, ncoll, de = ntc_step(rs, v, n1, m, sigp, alpha, beta, volume, gmax, clock,
                                    dtau, tracer, track, pos, tlast, dummy_log, 0)
        if record:
            moments_fluxes(v, n1, m, mom, fsum)
        else:
            moments(v, n1, m, tracer, mom)
        e_after = _thermal_energy(mom, d, msys)
        # collisional log-decrement from the exact dissipated energy
        dlnT = -math.log((esys - de) / esys) if de > 0.0 else 0.0
        v0a = v0b * math.sqrt((esys - de) / esys)
        if v0a < v0b * (1.0 - 1e-12):
            lm = (v0b - v0a) / math.log(v0b / v0a)
        else:
            lm = 0.5 * (v0a + v0b)
        ds = nu_pref * dtau * lm
        clock[CLK_S] += ds
        esys = e_after
        # momentum change in this step relative to the natural scale
        # sqrt(M_sys * sum m v^2) (which bounds |P|): exact conservation up to round-off
        drift = 0.0
        for k in range(d):
            drift += (mom[k] - pprev[k]) ** 2
            pprev[k] = mom[k]
        drift = math.sqrt(drift / (msys * mom[d]))
        if drift > clock[CLK_MAXDRIFT]:
            clock[CLK_MAXDRIFT] = drift
        if drift > drift_tol:
            nbad += 1
        row = row0 + st
        tsys_after = 2.0 * e_after / (nsys * d)
        series[row, 0] = clock[CLK_S]
        series[row, 1] = ds
        series[row, 2] = m[0] * mom[d + 1] / (max(n1, 1) * d)
        series[row, 3] = m[1] * mom[d + 3] / (n2 * d)
        series[row, 4] = mom[d + 2] / max(n1, 1)
        series[row, 5] = mom[d + 4] / n2
        series[row, 6] = mom[d + 5] / (nsys * tsys_after)
        series[row, 7] = dlnT
        series[row, 8] = drift
        series[row, 9] = ncoll
        series[row, 10] = ncand
        series[row, 11] = 0.5 * mom[d + 6] / (nsys * tsys_after)
        series[row, 12] = mom[d + 7] / max(n1, 1)
        series[row, 13] = mom[d + 8] / n2
        if record:
            # transport experiments: fluxes relative to the centre of mass
            frec[row, 0] = clock[CLK_S]
            frec[row, 1] = clock[CLK_LOGSCALE]
            for k in range(2 * d + 3):
                frec[row, 2 + k] = fsum[k]
    return nbad


@njit(cache=True)
def speed_histogram(v, lo, hi, scale, edges, counts):
    """Accumulate counts of |v_p|/scale, p in [lo, hi), into bins ``edges``."""
    d = v.shape[1]
    nb = counts.shape[0]
    e0 = edges[0]
    de = edges[1] - edges[0]
    for p in range(lo, hi):
        v2 = 0.0
        for k in range(d):
            v2 += v[p, k] * v[p, k]
        c = math.sqrt(v2) / scale
        b = int((c - e0) / de)
        if 0 <= b < nb:
            counts[b] += 1.0


@njit(cache=True)
def bench_steps(rs, v, n1, m, sigp, alpha, beta, volume, gmax, clock, dtau, nsteps):
    """Benchmark helper: ``nsteps`` bare NTC steps (no reductions); returns candidates."""
    pos = np.empty((1, v.shape[1]))
    tlast = np.empty(1)
    log = np.empty((1, 3))
    tot = 0
    for _ in range(nsteps):
        nc, _, _ = ntc_step(rs, v, n1, m, sigp, alpha, beta, volume, gmax, clock, dtau,
                            False, False, pos, tlast, log, 0)
        tot += nc
    return tot
