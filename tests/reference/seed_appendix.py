"""Independent high-precision (mpmath) transcription of GMD06 as printed, d = 3, c_i = 0.

Garzó, Montanero & Dufty, "Mass and heat fluxes for a binary granular mixture at low
density".  Equations are typed from the paper's LaTeX (arXiv:cond-mat/0602198), with only the
corrections listed in docs/errata.md applied:

* E1: (A2) divided by sqrt(pi), so that zeta* is relative to nu0 = sqrt(pi) n sigma12^2 v0.

Everything else -- A, B, E, F of (A14)-(A17), tau12, nu11, nu12 of (A11)-(A13), the
6x6 system (A1)-(A9), lambda_ij of (A25)-(A26), eta of (A22.1)-(A24), D*, Dp*, D'* of
(2.9)-(2.11), D'', L, lambda of (2.12)-(2.14), kappa, kappa_T, L_p of (2.18)-(2.20) -- is
exactly as printed.  The temperature ratio is found with mpmath.findroot, the
x1-derivatives by mpmath.diff of the root (high-precision numerical differentiation), and
the 6x6 system by mpmath.lu_solve: an evaluation path independent of granmix's.
"""

from __future__ import annotations

import mpmath as mp

mp.mp.dps = 40


class Mix:
    def __init__(self, mu, omega, x1, a11, a22, a12):
        self.mu = mp.mpf(mu)
        self.om = mp.mpf(omega)
        self.x1 = mp.mpf(x1)
        self.x2 = 1 - self.x1
        self.a11, self.a22, self.a12 = mp.mpf(a11), mp.mpf(a22), mp.mpf(a12)
        self.mu12 = self.mu / (1 + self.mu)
        self.mu21 = 1 / (1 + self.mu)
        s1, s2 = self.om, mp.mpf(1)
        s12 = (s1 + s2) / 2
        self.r1 = (s1 / s12) ** 2  # (sigma1/sigma12)^2
        self.r2 = (s2 / s12) ** 2

    def swapped(self):
        return Mix(1 / self.mu, 1 / self.om, self.x2, self.a22, self.a11, self.a12)

    def at_x1(self, x1):
        return Mix(self.mu, self.om, x1, self.a11, self.a22, self.a12)


def temps(m, g):
    g1 = g / (1 + m.x1 * (g - 1))  # (2.11a)
    g2 = 1 / (1 + m.x1 * (g - 1))
    t1 = 1 / (m.mu21 * g1)
    t2 = 1 / (m.mu12 * g2)
    return g1, g2, t1, t2


def zeta1(m, g):
    """(A2) / sqrt(pi)."""
    g1, g2, t1, t2 = temps(m, g)
    th = t1 / t2
    v = (mp.mpf(2) / 3 * mp.sqrt(2 * mp.pi) * m.r1 * m.x1 * t1 ** mp.mpf(-0.5) * (1 - m.a11**2)
         + mp.mpf(4) / 3 * mp.sqrt(mp.pi) * m.x2 * m.mu21 * ((1 + th) / th) ** mp.mpf(0.5) * (1 + m.a12)
         * t2 ** mp.mpf(-0.5) * (2 - m.mu21 * (1 + m.a12) * (1 + th)))
    return v / mp.sqrt(mp.pi)


def zeta2(m, g):
    return zeta1(m.swapped(), 1 / g)


def gamma(m):
    f = lambda lg: zeta1(m, mp.exp(lg)) - zeta2(m, mp.exp(lg))
    # bracket then solve (anderson is robust and derivative free)
    lo, hi = mp.mpf(-1), mp.mpf(1)
    while f(lo) > 0:
        lo *= 2
    while f(hi) < 0:
        hi *= 2
    return mp.exp(mp.findroot(f, (lo, hi), solver="anderson", tol=mp.mpf(10) ** (-35)))


def hcs(m):
    g = gamma(m)
    g1, g2, t1, t2 = temps(m, g)
    z = zeta1(m, g)
    delta = m.x1 / m.x2
    th = t1 / t2
    nu = (mp.mpf(4) / 3 * m.mu21 * (1 + m.mu * delta) / (1 + delta) * ((1 + th) / th) ** mp.mpf(0.5)
          * t2 ** mp.mpf(-0.5) * (1 + m.a12))  # (A4)
    return dict(g=g, g1=g1, g2=g2, t1=t1, t2=t2, z=z, nu=nu)


def derivatives(m):
    """(d/dx1) at constant p, T of zeta*, gamma1, gamma2, x1 gamma1: mpmath.diff of the HCS root."""
    def q(x, key):
        h = hcs(m.at_x1(x))
        return x * h["g1"] if key == "x1g1" else h[key]
    return {k: mp.diff(lambda x: q(x, k), m.x1) for k in ("z", "g1", "g2", "x1g1")}


def ABEF(m, t1, t2):
    """(A14)-(A17)."""
    m12, m21, a = m.mu12, m.mu21, m.a12
    b = m12 * t2 - m21 * t1
    s = t1 + t2
    q = 2 * a * a - 3 * a + 4
    A = (5 * (2 * b + t2) + m21 * s * (5 * (1 - a) - 2 * (7 * a - 11) * b / t1) + 18 * b * b / t1
         + 2 * m21**2 * q * s**2 / t1 - 5 * t2 * s / t1)
    B = (5 * (2 * b - t1) + m21 * s * (5 * (1 - a) + 2 * (7 * a - 11) * b / t2) - 18 * b * b / t2
         - 2 * m21**2 * q * s**2 / t2 + 5 * s)
    E = (2 * m21**2 * s**2 * q * (5 * t1 + 8 * t2) / t1**2
         - m21 * s * (2 * b * (5 * t1 + 8 * t2) * (7 * a - 11) / t1**2 + 2 * t2 * (29 * a - 37) / t1 - 25 * (1 - a))
         + 18 * b * b * (5 * t1 + 8 * t2) / t1**2 + 2 * b * (25 * t1 + 66 * t2) / t1
         + 5 * t2 * (11 * t1 + 6 * t2) / t1 - 5 * s * t2 * (5 * t1 + 6 * t2) / t1**2)
    F = (2 * m21**2 * s**2 * q * (8 * t1 + 5 * t2) / t2**2
         - m21 * s * (2 * b * (8 * t1 + 5 * t2) * (7 * a - 11) / t2**2 - 2 * t1 * (29 * a - 37) / t2 + 25 * (1 - a))
         + 18 * b * b * (8 * t1 + 5 * t2) / t2**2 - 2 * b * (66 * t1 + 25 * t2) / t2
         + 5 * t1 * (6 * t1 + 11 * t2) / t2 - 5 * s * (6 * t1 + 5 * t2) / t2)
    return A, B, E, F


def collision(m, h):
    """tau12 (A11), nu11 (A12), nu12 (A13), lambda11 (A25), lambda12 (A26) for species 1."""
    g1, t1, t2 = h["g1"], h["t1"], h["t2"]
    A, B, E, F = ABEF(m, t1, t2)
    s = t1 + t2
    half = mp.mpf(1) / 2
    tau12 = (mp.mpf(4) / 3 * mp.sqrt(m.mu21 / 2) * m.r1 * g1 ** (-3 * half) * (1 - m.a11**2)
             + mp.mpf(4) / 15 / m.mu21 * g1 ** (-4) * (1 + m.a12) * s ** (-half) * (t1 * t2) ** (-3 * half)
             * (m.x2 / m.x1 * A - h["g"] * B))
    nu11 = (mp.mpf(16) / 15 * m.x1 * m.r1 * (2 * t1) ** (-half) * (1 + m.a11) * (1 + mp.mpf(33) / 16 * (1 - m.a11))
            + mp.mpf(2) / 15 * m.x2 * m.mu21 * (1 + m.a12) * (t1 / (t2 * s)) ** (3 * half) * (E - 5 * s / t1 * A))
    nu12 = (-mp.mpf(2) / 15 * m.x2 * m.mu21**2 / m.mu12 * (1 + m.a12) * (t1 / (t2 * s)) ** (3 * half)
            * (F + 5 * s / t2 * B))
    bb = m.mu12 * t2 - m.mu21 * t1
    l11 = (mp.mpf(16) / (5 * mp.sqrt(2)) * m.x1 * m.r1 * t1 ** (-half) * (1 - (1 - m.a11) ** 2 / 4)
           + mp.mpf(8) / 15 * m.x2 * m.mu21 * (1 + m.a12) * t1 ** (3 * half) * t2 ** (-half)
           * (6 * t1**-2 * bb * s ** (-half) + 3 * half * m.mu21 * t1**-2 * s**half * (3 - m.a12)
              + 5 / t1 * s ** (-half)))
    l12 = (mp.mpf(8) / 15 * m.x2 * m.mu21**2 / m.mu12 * (1 + m.a12) * t1 ** (3 * half) * t2 ** (-half)
           * (6 * t2**-2 * bb * s ** (-half) + 3 * half * m.mu21 * t2**-2 * s**half * (3 - m.a12)
              - 5 / t2 * s ** (-half)))
    return dict(tau12=tau12, nu11=nu11, nu12=nu12, l11=l11, l12=l12)


def explicit_sonine(nu11, nu12, nu21, nu22, z, dz, Y):
    """(A18)-(A21): explicit d1'', l1, lambda1."""
    Y1, Y2, Y3, Y4, Y5, Y6 = Y
    Delta = ((4 * (nu12 * nu21 - nu11 * nu22) + 6 * z * (nu11 + nu22) - 9 * z * z)
             * (nu12 * nu21 - nu11 * nu22 + 2 * z * (nu11 + nu22) - 4 * z * z))
    d1 = (2 * (2 * nu12 * Y2 - Y1 * (2 * nu22 - 3 * z)) * (nu12 * nu21 - nu11 * nu22 + 2 * (nu11 + nu22) * z - 4 * z * z)
          + 2 * dz * (Y3 + Y5) * (2 * nu12 * nu21 + 2 * nu22**2 - z * (7 * nu22 - 6 * z))
          - 2 * nu12 * dz * (Y4 + Y6) * (2 * nu11 + 2 * nu22 - 7 * z)) / Delta
    l1 = (-2 * Y3 * (2 * (nu12 * nu21 - nu11 * nu22) * nu22
                     + z * (7 * nu11 * nu22 - 5 * nu12 * nu21 + 2 * nu22**2 - 6 * nu11 * z - 7 * nu22 * z + 6 * z * z))
          + 2 * Y4 * nu12 * (2 * nu12 * nu21 - 2 * nu11 * nu22 + 2 * z * (nu11 + nu22) - z * z)
          + 2 * Y5 * z * (2 * nu12 * nu21 + nu22 * (2 * nu22 - 7 * z) + 6 * z * z)
          - 2 * nu12 * z * Y6 * (2 * (nu11 + nu22) - 7 * z)) / Delta
    la1 = (-Y3 * z * (2 * nu12 * nu21 + nu22 * (2 * nu22 - 7 * z) + 6 * z * z)
           + nu12 * z * Y4 * (2 * (nu11 + nu22) - 7 * z)
           - Y5 * (4 * nu12 * nu21 * (nu22 - z) + 2 * nu22**2 * (5 * z - 2 * nu11) + 2 * nu11 * (7 * nu22 * z - 6 * z * z)
                   + 5 * z * z * (6 * z - 7 * nu22))
           + nu12 * Y6 * (4 * nu12 * nu21 + 2 * nu11 * (5 * z - 2 * nu22) + z * (10 * nu22 - 23 * z))) / Delta
    return d1, l1, la1


def coefficients(mu, omega, x1, a11, a22, a12, m2=1, sigma2=1, n=1, T=1):
    """All of GMD06's coefficients at one state point, as mpmath numbers (dict)."""
    m = Mix(mu, omega, x1, a11, a22, a12)
    h = hcs(m)
    dv = derivatives(m)
    ms = m.swapped()
    hs = hcs(ms)  # species 2 seen as "1" (gamma -> 1/gamma, same root)
    z, nu, g1, g2 = h["z"], h["nu"], h["g1"], h["g2"]
    x1, x2, muv = m.x1, m.x2, m.mu
    delta = x1 / x2
    Dp = x1 * (g1 - muv * (1 + delta) / (1 + muv * delta)) / (nu - mp.mpf(3) / 2 * z + z * z / (2 * nu))  # (2.10)
    Dpr = -z / (2 * nu) * Dp  # (2.11)
    D = (dv["x1g1"] + dv["z"] * (1 - z / (2 * nu)) * Dp) / (nu - z / 2)  # (2.9)
    c1 = collision(m, h)
    c2 = collision(ms, hs)
    nu11, nu12, nu21, nu22 = c1["nu11"], c1["nu12"], c2["nu12"], c2["nu11"]
    dz = dv["z"]
    k1 = c1["tau12"] - z / (x1 * g1**2)
    k2 = c2["tau12"] - z / (x2 * g2**2)
    Y = [D * k1 - dv["g1"] / g1**2, -D * k2 - dv["g2"] / g2**2, Dp * k1, -Dp * k2,
         -1 / g1 + Dpr * k1, -1 / g2 - Dpr * k2]  # (A5)-(A9)
    Lam = mp.matrix([[nu11 - 1.5 * z, nu12, -dz, 0, -dz, 0], [nu21, nu22 - 1.5 * z, 0, -dz, 0, -dz],
                     [0, 0, nu11 - 2.5 * z, nu12, -z, 0], [0, 0, nu21, nu22 - 2.5 * z, 0, -z],
                     [0, 0, z / 2, 0, nu11 - z, nu12], [0, 0, 0, z / 2, nu21, nu22 - z]])  # (A3)
    X = mp.lu_solve(Lam, mp.matrix(Y))
    m12, m21 = m.mu12, m.mu21

    def comb(a, b, c):
        return -mp.mpf(5) / 2 * (x1 * g1**3 / m12 * a + x2 * g2**3 / m21 * b - (g1 / m12 - g2 / m21) * c)

    K_dpp, K_l, K_lam = comb(X[0], X[1], D), comb(X[2], X[3], Dp), comb(X[4], X[5], Dpr)
    l11, l12, l21, l22 = c1["l11"], c1["l12"], c2["l12"], c2["l11"]
    den = g1 * g2 * (z * z - 2 * z * (l11 + l22) + 4 * (l11 * l22 - l12 * l21))
    e1 = (2 * g2 * (2 * l22 - z) - 4 * g1 * l12) / den  # (A23)
    e2 = (2 * g1 * (2 * l11 - z) - 4 * g2 * l21) / den  # (A24)
    eta_r = x1 * g1**2 * e1 + x2 * g2**2 * e2  # (A22.1)
    # dimensional
    m2 = mp.mpf(m2)
    sigma2 = mp.mpf(sigma2)
    n = mp.mpf(n)
    T = mp.mpf(T)
    m1 = muv * m2
    s12 = (m.om * sigma2 + sigma2) / 2
    v0 = mp.sqrt(2 * T * (m1 + m2) / (m1 * m2))
    nu0 = mp.sqrt(mp.pi) * n * s12**2 * v0
    rho = n * (x1 * m1 + x2 * m2)
    p = n * T
    out = dict(gamma=h["g"], gamma1=g1, gamma2=g2, zeta_star=z, nu_star=nu, D_star=D, Dp_star=Dp,
               Dprime_star=Dpr, dzeta_dx1=dz, X=X, Lam=Lam, Y=Y,
               nu11=nu11, nu12=nu12, nu21=nu21, nu22=nu22)
    out["D"] = rho * T / (m1 * m2 * nu0) * D  # (2.8)
    out["Dp"] = n * T / (rho * nu0) * Dp
    out["Dprime"] = n * T / (rho * nu0) * Dpr
    out["Dpp"] = n / ((m1 + m2) * nu0) * K_dpp  # (2.12)
    out["L"] = T / ((m1 + m2) * nu0) * K_l  # (2.13)
    out["lambda"] = n * T / ((m1 + m2) * nu0) * K_lam  # (2.14)
    out["eta"] = n * T / nu0 * eta_r
    out["kappa"] = out["lambda"] - rho**2 * T**2 / (m1 * m2 * p) * out["Dpp"] * out["Dprime"] / out["D"]  # (2.18)
    out["kappa_T"] = T * out["Dpp"] / out["D"] - mp.mpf(5) / 2 * n / rho * (m2 - m1)  # (2.19)
    out["L_p"] = out["L"] - rho**2 * T / (n**2 * m1 * m2) * out["Dpp"] * out["Dp"] / out["D"]  # (2.20)
    # (5.11)-(5.12) with nu_H = nu0
    out["eta_star"] = nu0 * out["eta"] / (rho * v0**2)
    out["Dpp_star"] = nu0 * T * out["Dpp"] / (n * v0**2)
    out["L_star"] = nu0 * out["L"] / v0**2
    out["lambda_star"] = nu0 * out["lambda"] / (n * v0**2)
    out["Lp_star"] = -out["L_p"] / (mp.mpf(5) / 2 * T / ((m1 + m2) * nu0))
    return out
