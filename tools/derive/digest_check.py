"""Numerical comparison of the closed forms of the digest note cumulants_and_dimension.md (a project
note, not distributed: every formula is copied below as printed)
("the digest", sections 2, 4, 5, 6.2 and the single-gas collision frequencies of section 7)
with the collision integrals derived by this package.

Every digest formula is transcribed verbatim below (functions ``dg_*``) and compared, at
random physical parameter points in d = 2, 3 and 4, with the same quantity built from the
integrals of integrals.py using the digest's own definitions (its sections 1, 3, 5, 6.2):

* ν0 = n σ12^{d−1} v0,  v0 = sqrt(2T(m1+m2)/(m1m2)),  T = x1T1 + x2T2,
  θ_i = m_i v0²/(2T_i),  s_ij = (σ_ij/σ12)^{d−1};
* L_i X = −(J_ii[f_i, X] + J_ii[X, f_i] + J_ij[X, f_j]),  M_i X = −J_ij[f_i, X]
  (f_i, f_j with their cumulants);
* τ_ii = ∫R_i:L_i(f_{i,M}R_i)/[(d−1)(d+2)n_iT_i²],  τ_ij = ∫R_i:M_i(f_{j,M}R_j)/[(d−1)(d+2)n_jT_j²];
* ν_ii = (2m_i/(d(d+2)n_iT_i³))∫S_iV·L_i(f_{i,M}S_iV),  ν_ij = (2m_j/(d(d+2)n_jT_j³))∫S_iV·M_i(f_{j,M}S_jV);
* Ω_ii = (1/(d n_iT_i))∫S_iV·L_i(f_{i,M}V),  Ω_ij = (1/(d n_jT_j))∫S_iV·M_i(f_{j,M}V);
* ν_D n_1T_1 a_1 = −(m_1/d)[X_1a_1 + X_2a_2], a_2n_2T_2 = −a_1n_1T_1, with
  X_1 = ∫V·J_12[f_{1,M}V, f_2], X_2 = ∫V·J_12[f_1, f_{2,M}V];
* cumulant equation: Σ_j{∫V⁴J_ij − 2(d+2)(T_i/m_i)(1+c_i/2)∫V²J_ij} linearized in c, in
  units of K_d n_i ν0 v0⁴ (the normalization that makes the digest's self bracket exact).

Each claim is compared component by component: the c-independent part and the
coefficients of c_1 and c_2 (all quantities are linear in the cumulants).

Also recomputed (class :class:`HCS`): the columns T1/T2, c1, c2, ζ*, ν_D*, D*, D_p*, D'*, η*
of the digest's §9 regression table, from these integrals with the digest's scheme.

Usage:  python tools/derive/digest_check.py [--points N] [--seed S]
Exit status 0 iff every closed-form claim agrees (relative deviation < 1e-9 in every
component) and the table columns are reproduced to the printed 6 decimals (see DIGEST_CHECK.md).
"""
from __future__ import annotations

import sys
from math import gamma, pi, sqrt
from pathlib import Path

import numpy as np

if __package__ in (None, ""):
    sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
    from derive import engine as E  # noqa: E402
    from derive import integrals as I  # noqa: E402
else:
    from . import engine as E
    from . import integrals as I

import sympy as sp  # noqa: E402

REL_TOL = 1e-9


def K(dd):
    return pi ** ((dd - 1) / 2) / gamma(dd / 2)


# =======================================================================================
# digest formulas, transcribed as printed
# =======================================================================================
def Qd(a, dd):
    return 9 + 24 * dd + (8 * dd - 41) * a + 30 * a ** 2 * (1 - a)


# --- §2.1 ------------------------------------------------------------------------------
def dg_zeta_term(dd, xj, sij, mu_ji, a, thi, thj, ci, cj):
    """j-term of ζ_i* (general formula of §2.1)."""
    t = thi / thj
    u = 1 + t
    w = mu_ji * (1 + a)
    return (xj * sij * 4 * K(dd) / dd * mu_ji * (1 + a) * thi ** -0.5
            * (u ** 0.5 * (1 - w / 2 * u)
               + u ** -1.5 / 32 * ((8 * t + 6 - 3 * w * u) * ci - t ** 2 * (2 + 3 * w * u) * cj)))


def dg_zeta_self(dd, xi, sii, a, thi, ci):
    return sqrt(2) * K(dd) / dd * xi * sii * thi ** -0.5 * (1 - a ** 2) * (1 + 3 * ci / 32)


def dg_zeta_cross_c0(dd, xj, mu_ji, a, thi, thj):
    return (4 * K(dd) / dd * xj * mu_ji * (1 + a) * ((thi + thj) / (thi * thj)) ** 0.5
            * (1 - 0.5 * mu_ji * (1 + a) * (thi + thj) / thj))


def dg_zeta_cross_phys_c0(dd, nj, sig, mu_ji, a, mi, mj, Ti, Tj):
    return (4 * K(dd) / dd * nj * sig ** (dd - 1) * mu_ji * (1 + a) * (2 * Ti / mi + 2 * Tj / mj) ** 0.5
            * (1 - 0.5 * mu_ji * (1 + a) * (1 + mi * Tj / (mj * Ti))))


# --- §2.2 ------------------------------------------------------------------------------
def dg_cum_self(dd, xi, sii, a, thi, ci):
    return xi * sii * thi ** -2.5 * (sqrt(2) / 4 * (a ** 2 - 1) * (2 * a ** 2 - 1)
                                     - sqrt(2) / 128 * (1 + a) * Qd(a, dd) * ci)


def dg_E(dd, t, w):
    u = 1 + t
    E0 = w * (w * u - 2) * (2 * w ** 2 * u ** 2 - 4 * w * u + 1) / (t ** 2.5 * u ** 0.5)
    N = (30 * w ** 3 * u ** 3 - 24 * w ** 2 * u ** 2 * (4 * t + 5)
         + w * u * (143 + 216 * t + 48 * t ** 2 - 16 * t ** 3) - 2 * (23 + 52 * t + 32 * t ** 2)
         - 4 * dd * w * u ** 3 * (2 * t - 1) - 8 * dd * u ** 2)
    E1 = w * N / (16 * t ** 2.5 * u ** 2.5)
    E2 = 3 * w * (10 * w ** 3 * u ** 3 - 8 * w ** 2 * u ** 2 - 3 * w * u - 2) / (16 * t ** 0.5 * u ** 2.5)
    return E0, E1, E2


def dg_cum_cross(dd, xj, thi, thj, w, ci, cj):
    E0, E1, E2 = dg_E(dd, thi / thj, w)
    return xj * thj ** -2.5 * (E0 + E1 * ci + E2 * cj)


# --- §4 --------------------------------------------------------------------------------
def dg_nuD(dd, a12, th1, th2, x1, x2, mu12, mu21, c1, c2):
    return (2 * K(dd) / dd * (1 + a12) * ((th1 + th2) / (th1 * th2)) ** 0.5
            * (x1 * mu12 + x2 * mu21
               - (c1 * x1 * mu12 * th2 ** 2 + c2 * x2 * mu21 * th1 ** 2) / (16 * (th1 + th2) ** 2)))


# --- §5 --------------------------------------------------------------------------------
def dg_tau_self_part(dd, xi, sii, a, thi, ci):
    return (sqrt(2) * K(dd) / (dd * (dd + 2)) * xi * sii * thi ** -0.5 * (1 + a) * (2 * dd + 3 - 3 * a)
            * (1 - ci / 64))


def dg_tau_cross_part(dd, xj, w, thi, thj, cj):
    t = thi / thj
    u = 1 + t
    return (2 * K(dd) / (dd * (dd + 2)) * xj * w * thi ** -0.5
            * (u ** -0.5 * (2 * (dd + 2) * t + 2 * (dd + 3) - 3 * w * u)
               + t ** 2 / 16 * u ** -2.5 * (3 * w * u - 2 * (dd + 2) * t - 2 * (dd - 1)) * cj))


def dg_tau_cross_part_alt_c0(dd, xj, w, thi, thj):
    return (2 * K(dd) / (dd * (dd + 2)) * xj * w * (thi * thj * (thi + thj)) ** -0.5
            * (2 * (dd + 2) * thi + 2 * (dd + 3) * thj - 3 * w * (thi + thj)))


def dg_tau_ij(dd, xi, mu_ij, a, thi, thj, w, ci):
    t = thi / thj
    u = 1 + t
    return (2 * K(dd) / (dd * (dd + 2)) * xi * mu_ij * (1 + a) * thi ** -0.5
            * (u ** -0.5 * (2 - 3 * w * u) + u ** -2.5 / 16 * (3 * w * u - 8 * t - 2) * ci))


# --- §6.2 ------------------------------------------------------------------------------
def dg_kernels(dd, t, w):
    u = 1 + t
    hL0 = -(w / (4 * t ** 1.5 * u ** 1.5)) * (12 * w ** 2 * u ** 2 - 3 * w * u * (8 * t + 11)
                                            + 12 * t ** 2 + 40 * t + 25 - 3 * dd * w * u ** 2
                                            + 2 * dd * u * (3 * t + 4))
    hLc = (3 * t ** 0.5 * w / (64 * u ** 3.5)) * (4 * w ** 2 * u ** 2 - w * u * (8 * t - 1)
                                                 + (2 * t - 1) * (2 * t - 3) - dd * w * u ** 2
                                                 + 2 * dd * t * u)
    hM0 = 3 * t ** 0.5 * w * (w * u - 1) * (4 * w * u + 1) / (4 * u ** 1.5)
    hMc = -(t ** 0.5 * w / (64 * u ** 3.5)) * (12 * w ** 2 * u ** 2 - 9 * w * u * (4 * t + 1)
                                              + 32 * t ** 2 - 8 * t + 5 + 4 * dd * u ** 2)
    kL0 = -(w / (2 * t ** 1.5 * u ** 0.5)) * (4 * w ** 2 * u ** 2 - dd * w * u ** 2 + 2 * dd * u
                                            - w * u * (2 * t + 11) + 4 * t + 7)
    kLc = -(t ** 0.5 * w / (32 * u ** 2.5)) * (12 * w ** 2 * u ** 2 - 3 * dd * w * u ** 2 - 2 * dd * u
                                              - 3 * w * u * (2 * t - 1) - 4 * t + 5)
    kM0 = (w / (2 * t ** 0.5 * u ** 0.5)) * (4 * w ** 2 * u ** 2 - 9 * w * u + 3)
    kMc = (w / (32 * t ** 0.5 * u ** 2.5)) * (12 * w ** 2 * u ** 2 + 4 * dd * u ** 2
                                             - 9 * w * u * (4 * t + 3) + 32 * t ** 2 + 40 * t + 17)
    return dict(hL0=hL0, hLc=hLc, hM0=hM0, hMc=hMc, kL0=kL0, kLc=kLc, kM0=kM0, kMc=kMc)


def dg_nu_self_part(dd, xi, sii, a, thi, ci):
    return (sqrt(2) * K(dd) / (4 * dd * (dd + 2)) * xi * sii * thi ** -0.5 * (1 + a)
            * (11 * dd + 16 - 3 * (dd + 8) * a + ci / 64 * (5 * dd + 4 + 3 * (dd - 4) * a)))


def dg_nu_cross_part(dd, xj, thi, thj, w, cj):
    k = dg_kernels(dd, thi / thj, w)
    return -4 * K(dd) / (dd * (dd + 2)) * xj * thi * thj ** -1.5 * (k["hL0"] + cj * k["hLc"])


def dg_nu_ij(dd, xi, mu_ij, mu_ji, thi, thj, w, ci):
    k = dg_kernels(dd, thi / thj, w)
    return (-4 * K(dd) * mu_ij / (dd * (dd + 2) * mu_ji) * xi * thi ** -0.5 * (thi / thj) ** -0.5
            * (k["hM0"] + ci * k["hMc"]))


def dg_Om_self_part(dd, xi, sii, a, thi, ci):
    return (K(dd) / dd * xi * sii * thi ** -1.5
            * (sqrt(2) / 4 * (dd + 2) * (1 - a ** 2)
               - sqrt(2) / 256 * (1 + a) * (13 * dd + 14 + 3 * (dd - 10) * a) * ci))


def dg_Om_cross_part(dd, xj, thi, thj, w, cj):
    k = dg_kernels(dd, thi / thj, w)
    return -K(dd) / dd * xj * thj ** -1.5 * (k["kL0"] + cj * k["kLc"])


def dg_Om_ij(dd, xi, mu_ij, mu_ji, thi, thj, w, ci):
    k = dg_kernels(dd, thi / thj, w)
    return (-K(dd) * mu_ij * thj / (dd * mu_ji * thi) * xi * thj ** -1.5 * (k["kM0"] + ci * k["kMc"]))


# --- §7 (single gas, units ν_B) -------------------------------------------------------
def dg_bdks(dd, a, c):
    return dict(
        c=32 * (1 - a) * (1 - 2 * a ** 2) / Qd(a, dd),
        zeta=(dd + 2) / (4 * dd) * (1 - a ** 2) * (1 + 3 * c / 32),
        nu_eta=3 / (4 * dd) * (1 - a + 2 * dd / 3) * (1 + a) * (1 - c / 64),
        nu_kappa=(1 + a) / dd * ((dd - 1) / 2 + 3 / 16 * (dd + 8) * (1 - a)
                                 + (4 + 5 * dd - 3 * (4 - dd) * a) * c / 1024),
    )


# --- §8 (modified Sonine: trial functions f_i^(0) V and f_i^(0) R_i) -------------------
def dg_nuD_mod(dd, a12, th1, th2, x1, x2, mu12, mu21, c1, c2):
    t = th1 / th2
    return (2 * K(dd) / dd * (1 + a12) * ((th1 + th2) / (th1 * th2)) ** 0.5
            * (x1 * mu12 + x2 * mu21
               + (x2 * mu21 * c1 * (4 * t + 3) + x1 * mu12 * c2 * t * (3 * t + 4)
                  - c1 * x1 * mu12 - c2 * x2 * mu21 * t ** 2) / (16 * (1 + t) ** 2)))


def dg_VL(dd, t, w):
    u = 1 + t
    return (w * (dd - 1) * (u * (8 * t ** 2 + 24 * t + 15) * (3 * w - 2 * dd)
                            - 2 * (16 * t ** 3 + 88 * t ** 2 + 114 * t + 45))
            / (32 * dd * t ** 2.5 * u ** 2.5))


def dg_VM(dd, t, w):
    u = 1 + t
    return (w * (dd - 1) * (3 * w * u * (15 * t ** 2 + 24 * t + 8) - 2 * (3 * t ** 2 + 8 * t + 8))
            / (32 * dd * t ** 0.5 * u ** 2.5))


def dg_Delta_ii(dd, xi, xj, sii, thi, thj, aii, w_ij, ci):
    wii = (1 + aii) / 2
    return (-(4 * thi ** 2 * K(dd) / ((dd - 1) * (dd + 2))) * ci
            * (xi * sii * thi ** -2.5 * (dg_VL(dd, 1.0, wii) + dg_VM(dd, 1.0, wii))
               + xj * thj ** -2.5 * dg_VL(dd, thi / thj, w_ij)))


def dg_Delta_ij(dd, xi, thi, thj, mu_ij, mu_ji, w_ij, cj):
    return (-(4 * thj ** 2 * mu_ij * K(dd) / ((dd - 1) * (dd + 2) * mu_ji)) * xi * thj ** -2.5 * cj
            * dg_VM(dd, thi / thj, w_ij))


# =======================================================================================
# this package's values
# =======================================================================================
_ARGS = (I.d, I.m_i, I.m_j, I.T_i, I.T_j, I.n_i, I.n_j, I.c_i, I.c_j,
         I.sigma_ij, I.alpha_ij, I.sigma_ii, I.alpha_ii)


def _lamb(expr):
    return sp.lambdify(_ARGS, expr, modules=["scipy", "numpy"])


def build_mine():
    """Lambdified general-d expressions (dimensional) needed for the comparison."""
    d, mi, Ti, ci = I.d, I.m_i, I.T_i, I.c_i
    cum = {}
    for pair in ("ij", "ii"):
        cs = (I.c_i,) if pair == "ii" else (I.c_i, I.c_j)
        e = I.fourth_moment(pair) - 2 * (d + 2) * (Ti / mi) * (1 + ci / 2) * I.second_moment(pair)
        cum[pair] = E.truncate(sp.expand(e), cs)
    ex = {
        "zeta_ij": I.cooling_rate("ij"), "zeta_ii": I.cooling_rate("ii"),
        "cum_ij": cum["ij"], "cum_ii": cum["ii"],
        "mass_first": I.first_ij("mass"), "mass_second": I.second_ij("mass"),
    }
    for kind in ("viscosity", "heat", "heat_mass"):
        ex[kind + "_first"] = I.first_ij(kind)
        ex[kind + "_second"] = I.second_ij(kind)
        ex[kind + "_self"] = I.self_ii(kind)
    for kind in ("mass", "viscosity"):   # modified Sonine (trial functions f X), §8
        ex[kind + "_first_f"] = I.first_ij(kind, weight="f")
        ex[kind + "_second_f"] = I.second_ij(kind, weight="f")
        ex[kind + "_self_f"] = I.self_ii(kind, weight="f")
    return {k: _lamb(v) for k, v in ex.items()}


# =======================================================================================
# random mixtures and the comparison
# =======================================================================================
def random_mixture(rng, dd):
    return dict(d=dd, m=rng.uniform(0.3, 3.0, 2), T=rng.uniform(0.4, 2.0, 2), n=rng.uniform(0.3, 2.0, 2),
                sig=rng.uniform(0.5, 1.5, 2), a11=rng.uniform(0.3, 1.0), a22=rng.uniform(0.3, 1.0),
                a12=rng.uniform(0.3, 1.0), c=rng.uniform(-0.5, 0.5, 2))


class Mix:
    """Derived quantities of a mixture point (species labels 0, 1)."""

    def __init__(self, p):
        self.p = p
        self.d = p["d"]
        m, T, n = p["m"], p["T"], p["n"]
        self.ntot = n.sum()
        self.x = n / self.ntot
        self.Tm = (self.x * T).sum()
        self.v0 = sqrt(2 * self.Tm * (m[0] + m[1]) / (m[0] * m[1]))
        self.s12 = 0.5 * (p["sig"][0] + p["sig"][1])
        self.nu0 = self.ntot * self.s12 ** (self.d - 1) * self.v0
        self.th = m * self.v0 ** 2 / (2 * T)
        self.mu = lambda i, j: m[i] / (m[i] + m[j])
        self.sii = lambda i: (p["sig"][i] / self.s12) ** (self.d - 1)
        self.aii = lambda i: p["a11"] if i == 0 else p["a22"]

    def args(self, i, j, pair, c):
        p = self.p
        return (self.d, p["m"][i], p["m"][j], p["T"][i], p["T"][j], p["n"][i], p["n"][j],
                c[i], c[j], self.s12, p["a12"], p["sig"][i], self.aii(i))


def claims(mine):
    """List of (section, name, function(mix, c) -> (digest, mine)) for both species."""
    out = []

    def add(sec, name, f):
        out.append((sec, name, f))

    for i, j in ((0, 1), (1, 0)):
        lab = f"(i,j)=({i + 1},{j + 1})"

        # §2.1 ------------------------------------------------------------------------
        def z_full(M, c, i=i, j=j):
            dd, a = M.d, M.p["a12"]
            dig = (dg_zeta_term(dd, M.x[j], 1.0, M.mu(j, i), a, M.th[i], M.th[j], c[i], c[j])
                   + dg_zeta_term(dd, M.x[i], M.sii(i), 0.5, M.aii(i), M.th[i], M.th[i], c[i], c[i]))
            my = (mine["zeta_ij"](*M.args(i, j, "ij", c)) + mine["zeta_ii"](*M.args(i, j, "ii", c))) / M.nu0
            return dig, my
        add("2.1", f"zeta_i* general formula (cross + self with t=1) {lab}", z_full)

        def z_cross(M, c, i=i, j=j):
            dig = dg_zeta_term(M.d, M.x[j], 1.0, M.mu(j, i), M.p["a12"], M.th[i], M.th[j], c[i], c[j])
            return dig, mine["zeta_ij"](*M.args(i, j, "ij", c)) / M.nu0
        add("2.1", f"zeta_ij* cross term with c_i, c_j {lab}", z_cross)

        def z_self(M, c, i=i, j=j):
            dig = dg_zeta_self(M.d, M.x[i], M.sii(i), M.aii(i), M.th[i], c[i])
            return dig, mine["zeta_ii"](*M.args(i, j, "ii", c)) / M.nu0
        add("2.1", f"zeta_ii* self term {lab}", z_self)

        def z_self_gen(M, c, i=i, j=j):
            dig = dg_zeta_term(M.d, M.x[i], M.sii(i), 0.5, M.aii(i), M.th[i], M.th[i], c[i], c[i])
            return dig, mine["zeta_ii"](*M.args(i, j, "ii", c)) / M.nu0
        add("2.1", f"general j-term at j=i equals self term (+3c_i/32) {lab}", z_self_gen)

        def z_c0(M, c, i=i, j=j):
            z = np.zeros(2)
            dig = dg_zeta_cross_c0(M.d, M.x[j], M.mu(j, i), M.p["a12"], M.th[i], M.th[j])
            return dig, mine["zeta_ij"](*M.args(i, j, "ij", z)) / M.nu0
        add("2.1", f"zeta_ij* cross term at c=0 (theta form) {lab}", z_c0)

        def z_phys(M, c, i=i, j=j):
            z = np.zeros(2)
            p = M.p
            dig = dg_zeta_cross_phys_c0(M.d, p["n"][j], M.s12, M.mu(j, i), p["a12"], p["m"][i], p["m"][j],
                                        p["T"][i], p["T"][j])
            return dig, mine["zeta_ij"](*M.args(i, j, "ij", z))
        add("2.1", f"zeta_ij cross term at c=0 (physical form) {lab}", z_phys)

        # §2.2 ------------------------------------------------------------------------
        def cum_norm(M, k):
            return K(M.d) * M.p["n"][k] * M.nu0 * M.v0 ** 4

        def c_self(M, c, i=i, j=j):
            dig = dg_cum_self(M.d, M.x[i], M.sii(i), M.aii(i), M.th[i], c[i])
            return dig, mine["cum_ii"](*M.args(i, j, "ii", c)) / cum_norm(M, i)
        add("2.2", f"cumulant equation, self bracket {lab}", c_self)

        def c_cross(M, c, i=i, j=j):
            w = M.mu(j, i) * (1 + M.p["a12"])
            dig = dg_cum_cross(M.d, M.x[j], M.th[i], M.th[j], w, c[i], c[j])
            return dig, mine["cum_ij"](*M.args(i, j, "ij", c)) / cum_norm(M, i)
        add("2.2", f"cumulant equation, cross part x_j theta_j^-5/2 [E0 + E1 c_i + E2 c_j] {lab}", c_cross)

        # §5 ---------------------------------------------------------------------------
        def tnorm(M, k):
            d_ = M.d
            return (d_ - 1) * (d_ + 2) * M.p["n"][k] * M.p["T"][k] ** 2

        def t_self(M, c, i=i, j=j):
            dig = dg_tau_self_part(M.d, M.x[i], M.sii(i), M.aii(i), M.th[i], c[i])
            my = -mine["viscosity_self"](*M.args(i, j, "ii", c)) / tnorm(M, i) / M.nu0
            return dig, my
        add("5", f"tau_ii* self part (i-i collisions) {lab}", t_self)

        def t_cross(M, c, i=i, j=j):
            w = M.mu(j, i) * (1 + M.p["a12"])
            dig = dg_tau_cross_part(M.d, M.x[j], w, M.th[i], M.th[j], c[j])
            my = -mine["viscosity_first"](*M.args(i, j, "ij", c)) / tnorm(M, i) / M.nu0
            return dig, my
        add("5", f"tau_ii* cross part (J_ij[f_iM R_i, f_j]) {lab}", t_cross)

        def t_cross_alt(M, c, i=i, j=j):
            z = np.zeros(2)
            w = M.mu(j, i) * (1 + M.p["a12"])
            dig = dg_tau_cross_part_alt_c0(M.d, M.x[j], w, M.th[i], M.th[j])
            my = -mine["viscosity_first"](*M.args(i, j, "ij", z)) / tnorm(M, i) / M.nu0
            return dig, my
        add("5", f"tau_ii* cross part at c=0, alternative theta form {lab}", t_cross_alt)

        def t_ij(M, c, i=i, j=j):
            w = M.mu(j, i) * (1 + M.p["a12"])
            dig = dg_tau_ij(M.d, M.x[i], M.mu(i, j), M.p["a12"], M.th[i], M.th[j], w, c[i])
            my = -mine["viscosity_second"](*M.args(i, j, "ij", c)) / tnorm(M, j) / M.nu0
            return dig, my
        add("5", f"tau_ij* {lab}", t_ij)

        # §6.2 -------------------------------------------------------------------------
        def hnorm(M, k):
            d_, p = M.d, M.p
            return 2 * p["m"][k] / (d_ * (d_ + 2) * p["n"][k] * p["T"][k] ** 3)

        def n_self(M, c, i=i, j=j):
            dig = dg_nu_self_part(M.d, M.x[i], M.sii(i), M.aii(i), M.th[i], c[i])
            return dig, -hnorm(M, i) * mine["heat_self"](*M.args(i, j, "ii", c)) / M.nu0
        add("6.2", f"nu_ii* self part {lab}", n_self)

        def n_cross(M, c, i=i, j=j):
            w = M.mu(j, i) * (1 + M.p["a12"])
            dig = dg_nu_cross_part(M.d, M.x[j], M.th[i], M.th[j], w, c[j])
            return dig, -hnorm(M, i) * mine["heat_first"](*M.args(i, j, "ij", c)) / M.nu0
        add("6.2", f"nu_ii* cross part (h_L kernels) {lab}", n_cross)

        def n_ij(M, c, i=i, j=j):
            w = M.mu(j, i) * (1 + M.p["a12"])
            dig = dg_nu_ij(M.d, M.x[i], M.mu(i, j), M.mu(j, i), M.th[i], M.th[j], w, c[i])
            return dig, -hnorm(M, j) * mine["heat_second"](*M.args(i, j, "ij", c)) / M.nu0
        add("6.2", f"nu_ij* (h_M kernels) {lab}", n_ij)

        def onorm(M, k):
            return 1.0 / (M.d * M.p["n"][k] * M.p["T"][k])

        def o_self(M, c, i=i, j=j):
            dig = dg_Om_self_part(M.d, M.x[i], M.sii(i), M.aii(i), M.th[i], c[i])
            return dig, -onorm(M, i) * mine["heat_mass_self"](*M.args(i, j, "ii", c)) / (M.nu0 * M.v0 ** 2)
        add("6.2", f"Omega_ii* self part {lab}", o_self)

        def o_cross(M, c, i=i, j=j):
            w = M.mu(j, i) * (1 + M.p["a12"])
            dig = dg_Om_cross_part(M.d, M.x[j], M.th[i], M.th[j], w, c[j])
            return dig, -onorm(M, i) * mine["heat_mass_first"](*M.args(i, j, "ij", c)) / (M.nu0 * M.v0 ** 2)
        add("6.2", f"Omega_ii* cross part (k_L kernels) {lab}", o_cross)

        def o_ij(M, c, i=i, j=j):
            w = M.mu(j, i) * (1 + M.p["a12"])
            dig = dg_Om_ij(M.d, M.x[i], M.mu(i, j), M.mu(j, i), M.th[i], M.th[j], w, c[i])
            return dig, -onorm(M, j) * mine["heat_mass_second"](*M.args(i, j, "ij", c)) / (M.nu0 * M.v0 ** 2)
        add("6.2", f"Omega_ij* (k_M kernels) {lab}", o_ij)

        # §6.2 statements about the self parts
        def n_self_kernels(M, c, i=i, j=j):
            w = (1 + M.aii(i)) / 2
            k = dg_kernels(M.d, 1.0, w)
            pref = -4 * K(M.d) / (M.d * (M.d + 2)) * M.x[i] * M.sii(i) * M.th[i] ** -0.5
            dig = pref * (k["hL0"] + k["hM0"] + c[i] * (k["hLc"] + k["hMc"]))
            return dig, -hnorm(M, i) * mine["heat_self"](*M.args(i, j, "ii", c)) / M.nu0
        add("6.2", f"nu_ii* self part = kernels at t=1, w=(1+a)/2, L+M {lab}", n_self_kernels)

        def o_self_kernels(M, c, i=i, j=j):
            w = (1 + M.aii(i)) / 2
            k = dg_kernels(M.d, 1.0, w)
            pref = -K(M.d) / M.d * M.x[i] * M.sii(i) * M.th[i] ** -1.5
            dig = pref * (k["kL0"] + k["kM0"] + c[i] * (k["kLc"] + k["kMc"]))
            return dig, -onorm(M, i) * mine["heat_mass_self"](*M.args(i, j, "ii", c)) / (M.nu0 * M.v0 ** 2)
        add("6.2", f"Omega_ii* self part = kernels at t=1, w=(1+a)/2, L+M {lab}", o_self_kernels)

        def o_self_zeta(M, c, i=i, j=j):
            z = np.zeros(2)
            dig = (M.d + 2) / 4 / M.th[i] * mine["zeta_ii"](*M.args(i, j, "ii", z)) / M.nu0
            return dig, -onorm(M, i) * mine["heat_mass_self"](*M.args(i, j, "ii", z)) / (M.nu0 * M.v0 ** 2)
        add("6.2", f"Omega_ii* self part at c=0 = ((d+2)/4) zeta_ii*/theta_i {lab}", o_self_zeta)

        # §8 ---------------------------------------------------------------------------
        def D_ii(M, c, i=i, j=j):
            w = M.mu(j, i) * (1 + M.p["a12"])
            dig = dg_Delta_ii(M.d, M.x[i], M.x[j], M.sii(i), M.th[i], M.th[j], M.aii(i), w, c[i])
            a_ii, a_ij = M.args(i, j, "ii", c), M.args(i, j, "ij", c)
            mod = -(mine["viscosity_self_f"](*a_ii) + mine["viscosity_first_f"](*a_ij))
            std = -(mine["viscosity_self"](*a_ii) + mine["viscosity_first"](*a_ij))
            return dig, (mod - std) / tnorm(M, i) / M.nu0
        add("8", f"modified Sonine Delta_ii {lab}", D_ii)

        def D_ij(M, c, i=i, j=j):
            w = M.mu(j, i) * (1 + M.p["a12"])
            dig = dg_Delta_ij(M.d, M.x[i], M.th[i], M.th[j], M.mu(i, j), M.mu(j, i), w, c[j])
            a_ij = M.args(i, j, "ij", c)
            mod = -mine["viscosity_second_f"](*a_ij)
            std = -mine["viscosity_second"](*a_ij)
            return dig, (mod - std) / tnorm(M, j) / M.nu0
        add("8", f"modified Sonine Delta_ij {lab}", D_ij)

    def nu_D(M, c, i, j, suffix=""):
        # the mass-flux frequency from species i's equation (j = the partner)
        p = M.p
        a = M.args(i, j, "ij", c)
        my = -(mine["mass_first" + suffix](*a)
               - p["n"][i] * p["T"][i] / (p["n"][j] * p["T"][j]) * mine["mass_second" + suffix](*a))
        my /= M.d * p["n"][i] * p["T"][i] * M.nu0
        dg = dg_nuD_mod if suffix else dg_nuD
        dig = dg(M.d, p["a12"], M.th[0], M.th[1], M.x[0], M.x[1], M.mu(0, 1), M.mu(1, 0), c[0], c[1])
        return dig, my

    add("8", "modified Sonine nu_D*", lambda M, c: nu_D(M, c, 0, 1, "_f"))
    # §4 (species-1 equation) ----------------------------------------------------------
    add("4", "nu_D*", lambda M, c: nu_D(M, c, 0, 1))
    # the same frequency from the species-2 equation (momentum conservation)
    add("4", "nu_D* (from the species-2 equation)", lambda M, c: nu_D(M, c, 1, 0))
    return out


def single_gas_claims(mine):
    """§4 self-diffusion limit and §7 BDKS frequencies (units ν_B = (8K_d/(d+2)) n σ^{d−1} sqrt(T/m))."""
    out = []

    def one(p, c):
        dd = p["d"]
        m, T, n, s, a = 1.3, 0.8, 1.1, 0.9, p["a11"]
        args = (dd, m, m, T, T, n, n, c, c, s, a, s, a)
        nuB = 8 * K(dd) / (dd + 2) * n * s ** (dd - 1) * sqrt(T / m)
        return dd, m, T, n, s, a, args, nuB

    def zeta(p, c):
        dd, m, T, n, s, a, args, nuB = one(p, c)
        return dg_bdks(dd, a, c)["zeta"], mine["zeta_ii"](*args) / nuB
    out.append(("7", "single gas zeta* = ((d+2)/4d)(1-a^2)(1+3c/32)", zeta))

    def nu_eta(p, c):
        dd, m, T, n, s, a, args, nuB = one(p, c)
        my = -mine["viscosity_self"](*args) / ((dd - 1) * (dd + 2) * n * T ** 2) / nuB
        return dg_bdks(dd, a, c)["nu_eta"], my
    out.append(("7", "single gas nu_eta*", nu_eta))

    def nu_kappa(p, c):
        dd, m, T, n, s, a, args, nuB = one(p, c)
        my = -mine["heat_self"](*args) * 2 * m / (dd * (dd + 2) * n * T ** 3) / nuB
        return dg_bdks(dd, a, c)["nu_kappa"], my
    out.append(("7", "single gas nu_kappa*", nu_kappa))

    def self_diff(p, c):
        dd, m, T, n, s, a, args, nuB = one(p, c)
        # two mechanically identical species with densities n/2 each
        args = (dd, m, m, T, T, n / 2, n / 2, c, c, s, a, s, a)
        my = -(mine["mass_first"](*args) - mine["mass_second"](*args)) / (dd * n / 2 * T)
        v0 = sqrt(2 * T * 2 * m / m ** 2)
        nu0 = n * s ** (dd - 1) * v0
        return K(dd) / dd * (1 + a) * (1 - c / 64), my / nu0
    out.append(("4", "self-diffusion limit nu_D* -> (K_d/d)(1+a)(1-c/64)", self_diff))

    def self_diff_mod(p, c):
        dd, m, T, n, s, a, args, nuB = one(p, c)
        args = (dd, m, m, T, T, n / 2, n / 2, c, c, s, a, s, a)
        my = -(mine["mass_first_f"](*args) - mine["mass_second_f"](*args)) / (dd * n / 2 * T)
        nu0 = n * s ** (dd - 1) * sqrt(4 * T / m)
        return K(dd) / dd * (1 + a) * (1 + 3 * c / 32), my / nu0
    out.append(("8", "modified self-diffusion limit -> (K_d/d)(1+a)(1+3c/32)", self_diff_mod))

    def visc_mod(p, c):
        dd, m, T, n, s, a, args, nuB = one(p, c)
        # ∫R:L(fR)/[(d−1)(d+2)nT²] = ν_η*(c=0) (1 − c/64 + 47c/64) ν_B   (before dividing by 1 + c/2)
        my = -mine["viscosity_self_f"](*args) / ((dd - 1) * (dd + 2) * n * T ** 2) / nuB
        return dg_bdks(dd, a, 0.0)["nu_eta"] * (1 - c / 64 + 47 * c / 64), my
    out.append(("8", "modified single-gas viscosity: int R:L(fR) = (1 - c/64 + 47c/64) x Maxwell value", visc_mod))
    return out


# =======================================================================================
# §9: regression table (HCS and the mass-flux / viscosity columns), recomputed
# =======================================================================================
#: rows of the digest's §9 table: d, m1/m2, σ1/σ2, x1, α, with_c, T1/T2, c1, c2, ζ*, ν_D*, D*, D_p*, D'*, η*
TABLE9 = """
3 4 1 0.2 1 - 1.000000 0 0 0 1.512494 0.661160 -0.198348 0 0.350879
3 4 1 0.2 0.9 yes 1.152775 -0.007921 -0.028704 0.251580 1.437664 0.853716 -0.255271 0.022335 0.382740
3 4 1 0.2 0.9 no 1.159307 0 0 0.252006 1.436869 0.856851 -0.254679 0.022333 0.383381
3 4 1 0.2 0.8 yes 1.357871 0.028757 -0.025341 0.460916 1.361767 1.113459 -0.329458 0.055756 0.421423
3 4 1 0.2 0.8 no 1.369077 0 0 0.461096 1.361245 1.117307 -0.327684 0.055498 0.422268
3 4 1 0.2 0.7 yes 1.625655 0.093584 0.000420 0.628639 1.285297 1.448326 -0.425398 0.104031 0.467546
3 4 1 0.2 0.7 no 1.642008 0 0 0.626608 1.285620 1.445605 -0.419267 0.102175 0.468020
3 4 1 0.2 0.5 yes 2.378714 0.222914 0.090351 0.847521 1.132012 2.340291 -0.713989 0.267276 0.581817
3 4 1 0.2 0.5 no 2.410604 0 0 0.835580 1.134370 2.255696 -0.656790 0.241897 0.579284
3 0.5 1 0.2 1 - 1.000000 0 0 0 2.835926 0.352618 0.031344 0 0.409674
3 0.5 1 0.2 0.9 yes 0.946688 -0.031426 -0.026408 0.197539 2.660754 0.378454 0.033843 -0.001256 0.429842
3 0.5 1 0.2 0.9 no 0.943900 0 0 0.198003 2.658225 0.378154 0.033696 -0.001255 0.430155
3 0.5 1 0.2 0.8 yes 0.894309 -0.035522 -0.019251 0.371779 2.487794 0.406901 0.036576 -0.002733 0.452350
3 0.5 1 0.2 0.8 no 0.890468 0 0 0.372462 2.484746 0.406371 0.036322 -0.002722 0.452705
3 0.5 1 0.2 0.7 yes 0.843579 -0.019329 0.011630 0.524496 2.317852 0.438818 0.039645 -0.004486 0.477687
3 0.5 1 0.2 0.7 no 0.839506 0 0 0.524088 2.315395 0.437885 0.039254 -0.004443 0.477713
3 0.5 1 0.2 0.5 yes 0.748363 0.054482 0.118010 0.769051 1.988739 0.517597 0.047256 -0.009137 0.539275
3 0.5 1 0.2 0.5 no 0.744192 0 0 0.761287 1.988649 0.514127 0.046101 -0.008824 0.537172
3 2 2 0.5 1 - 1.000000 0 0 0 2.363272 0.423142 -0.070524 0 0.357044
3 2 2 0.5 0.9 yes 0.980133 -0.025185 -0.038073 0.221593 2.249918 0.459516 -0.089027 0.004384 0.372826
3 2 2 0.5 0.9 no 0.984559 0 0 0.222357 2.248018 0.460176 -0.088579 0.004381 0.373007
3 2 2 0.5 0.8 yes 0.965338 -0.021993 -0.030267 0.419786 2.134007 0.499575 -0.113537 0.011167 0.390576
3 2 2 0.5 0.8 no 0.968796 0 0 0.420975 2.132556 0.500269 -0.113177 0.011171 0.390785
3 2 2 0.5 0.7 yes 0.955208 0.000845 0.013588 0.596461 2.016168 0.543152 -0.147244 0.021780 0.410759
3 2 2 0.5 0.7 no 0.952703 0 0 0.595909 2.016874 0.542488 -0.147622 0.021808 0.410695
3 2 2 0.5 0.5 yes 0.947391 0.082171 0.181130 0.888236 1.776693 0.630882 -0.270382 0.067587 0.460676
3 2 2 0.5 0.5 no 0.919500 0 0 0.874951 1.784800 0.620032 -0.273189 0.066962 0.458616
2 4 1 0.2 1 - 1.000000 0 0 0 1.134370 0.881546 -0.264464 0 0.552098
2 4 1 0.2 0.9 yes 1.148353 -0.015702 -0.048842 0.188453 1.078671 1.135899 -0.340878 0.029777 0.591193
2 4 1 0.2 0.9 no 1.159307 0 0 0.189004 1.077652 1.142468 -0.339572 0.029778 0.592781
2 4 1 0.2 0.8 yes 1.352317 0.037774 -0.039955 0.345540 1.021568 1.482059 -0.440344 0.074472 0.640006
2 4 1 0.2 0.8 no 1.369077 0 0 0.345822 1.020933 1.489743 -0.436911 0.073998 0.641862
2 4 1 0.2 0.7 yes 1.620934 0.130813 0.004972 0.472149 0.963811 1.932585 -0.570058 0.139629 0.699156
2 4 1 0.2 0.7 no 1.642008 0 0 0.469956 0.964215 1.927474 -0.559023 0.136233 0.699738
2 4 1 0.2 0.5 yes 2.380392 0.307394 0.149565 0.639330 0.848077 3.158273 -0.975830 0.367818 0.846658
2 4 1 0.2 0.5 no 2.410604 0 0 0.626685 0.850778 3.007595 -0.875721 0.322529 0.839709
"""
TABLE9_COLS = ("T1/T2", "c1", "c2", "zeta*", "nu_D*", "D*", "D_p*", "D'*", "eta*")


class HCS:
    """HCS and first-Sonine mass-flux/viscosity coefficients from this package's integrals,
    with the digest's scheme (§2.2–2.3, §4, §5; c in the collision integrals when with_c).
    Units: n = 1, m1 + m2 = 1, σ12 = 1, T = 1."""

    def __init__(self, mine, dd, mratio, sratio, alpha, with_c):
        self.mine, self.d, self.alpha, self.with_c = mine, dd, alpha, with_c
        self.m = np.array([mratio / (1 + mratio), 1 / (1 + mratio)])
        self.sig = np.array([2 * sratio / (1 + sratio), 2 / (1 + sratio)])

    def _args(self, i, j, pair, n, T, c):
        return (self.d, self.m[i], self.m[j], T[i], T[j], n[i], n[j], c[i], c[j], 1.0, self.alpha,
                self.sig[i], self.alpha)

    def zetas(self, n, T, c):
        f = self.mine
        return np.array([f["zeta_ii"](*self._args(i, 1 - i, "ii", n, T, c))
                         + f["zeta_ij"](*self._args(i, 1 - i, "ij", n, T, c)) for i in (0, 1)])

    def cumulants(self, n, T):
        if not self.with_c:
            return np.zeros(2)
        f = self.mine

        def res(c):
            return np.array([f["cum_ii"](*self._args(i, 1 - i, "ii", n, T, c))
                             + f["cum_ij"](*self._args(i, 1 - i, "ij", n, T, c)) for i in (0, 1)])
        r0 = res(np.zeros(2))
        Amat = np.column_stack([res(np.array([1.0, 0.0])) - r0, res(np.array([0.0, 1.0])) - r0])
        return np.linalg.solve(Amat, -r0)

    def state(self, x1):
        from scipy.optimize import brentq

        n = np.array([x1, 1 - x1])

        def temps(lt):
            tau = np.exp(lt)
            T2 = 1 / (x1 * tau + (1 - x1))
            return np.array([tau * T2, T2])

        def F(lt):
            T = temps(lt)
            z = self.zetas(n, T, self.cumulants(n, T))
            return z[0] - z[1]

        if self.alpha == 1.0:
            lt = 0.0
        else:
            lt = brentq(F, -8, 8, xtol=1e-14, rtol=1e-14)
        T = temps(lt)
        c = self.cumulants(n, T)
        return n, T, c, self.zetas(n, T, c)[0]

    def coefficients(self, x1, h=1e-5):
        dd = self.d
        n, T, c, zeta = self.state(x1)
        f = self.mine
        v0 = sqrt(2 * (self.m[0] + self.m[1]) / (self.m[0] * self.m[1]))
        nu0 = v0
        zs = zeta / nu0
        a = self._args(0, 1, "ij", n, T, c)
        nuD = -(f["mass_first"](*a) - n[0] * T[0] / (n[1] * T[1]) * f["mass_second"](*a)) / (dd * n[0] * T[0]) / nu0
        gam = T  # T = 1
        mbar = (n * self.m).sum()
        Dp = x1 * (gam[0] - self.m[0] / mbar) / (nuD - 1.5 * zs + zs ** 2 / (2 * nuD))
        Dpr = -zs / (2 * nuD) * Dp
        # x1-derivatives of the HCS at constant p, T
        sp_, sm_ = self.state(x1 + h), self.state(x1 - h)
        dxg = ((x1 + h) * sp_[1][0] - (x1 - h) * sm_[1][0]) / (2 * h)
        dzeta = (sp_[3] - sm_[3]) / (2 * h) / nu0
        Dst = (dxg + dzeta * (Dp + Dpr)) / (nuD - zs / 2)
        # viscosity
        tau = np.zeros((2, 2))
        for i in (0, 1):
            j = 1 - i
            aii, aij = self._args(i, j, "ii", n, T, c), self._args(i, j, "ij", n, T, c)
            tau[i, i] = -(f["viscosity_self"](*aii) + f["viscosity_first"](*aij)) / ((dd - 1) * (dd + 2) * n[i] * T[i] ** 2) / nu0
            tau[i, j] = -f["viscosity_second"](*aij) / ((dd - 1) * (dd + 2) * n[j] * T[j] ** 2) / nu0
        Amat = tau - zs / 2 * np.eye(2)
        eta = np.linalg.solve(Amat, n * gam).sum()
        return dict(zip(TABLE9_COLS, (T[0] / T[1], c[0], c[1], zs, nuD, Dst, Dp, Dpr, eta)))


def check_table9(mine, verbose=True):
    """Max abs deviation per column between the digest's §9 table and a recomputation."""
    worst = {k: 0.0 for k in TABLE9_COLS}
    rows = [ln.split() for ln in TABLE9.strip().splitlines()]
    for r in rows:
        dd, mr, sr, x1, al = int(r[0]), float(r[1]), float(r[2]), float(r[3]), float(r[4])
        with_c = r[5] == "yes"
        ref = dict(zip(TABLE9_COLS, map(float, r[6:])))
        got = HCS(mine, dd, mr, sr, al, with_c).coefficients(x1)
        dev = {k: abs(got[k] - ref[k]) for k in TABLE9_COLS}
        for k in TABLE9_COLS:
            worst[k] = max(worst[k], dev[k])
        if verbose and max(dev.values()) > 2e-6:
            print("  row", " ".join(r[:6]), {k: (round(got[k], 6), ref[k]) for k in TABLE9_COLS if dev[k] > 2e-6})
    if verbose:
        print("§9 table: max |recomputed − table| per column: "
              + ", ".join(f"{k} {v:.1e}" for k, v in worst.items()))
    return worst


def _components(f, M, c):
    """(digest, mine) for the c-free part and the coefficients of c_1 and c_2."""
    z = np.zeros(2)
    d0, m0 = f(M, z)
    res = {"c0": (d0, m0)}
    for k, lab in ((0, "c1"), (1, "c2")):
        e = np.zeros(2)
        e[k] = 1.0
        d1, m1 = f(M, e)
        res[lab] = (d1 - d0, m1 - m0)
    dt, mt = f(M, c)
    res["total"] = (dt, mt)
    return res


def _single_components(f, p, c):
    d0, m0 = f(p, 0.0)
    d1, m1 = f(p, 1.0)
    dt, mt = f(p, c)
    return {"c0": (d0, m0), "c": (d1 - d0, m1 - m0), "total": (dt, mt)}


def run(points: int = 4, seed: int = 2024, dims=(2, 3, 4), verbose: bool = True):
    mine = build_mine()
    rng = np.random.default_rng(seed)
    results = {}
    cl = claims(mine)
    sg = single_gas_claims(mine)
    for _ in range(points):
        for dd in dims:
            p = random_mixture(rng, dd)
            M = Mix(p)
            for sec, name, f in cl:
                comps = _components(f, M, p["c"])
                r = results.setdefault((sec, name), {})
                for k, (dv, mv) in comps.items():
                    err = abs(dv - mv) / max(abs(mv), 1e-12 * (abs(comps["c0"][1]) + 1e-300))
                    r[k] = max(r.get(k, 0.0), err)
            for sec, name, f in sg:
                comps = _single_components(f, p, p["c"][0])
                r = results.setdefault((sec, name), {})
                for k, (dv, mv) in comps.items():
                    err = abs(dv - mv) / max(abs(mv), 1e-14)
                    r[k] = max(r.get(k, 0.0), err)
    if verbose:
        print(f"{'sec':4s} {'verdict':9s} max rel. deviation per component  claim")
        for (sec, name), r in results.items():
            ok = all(v < REL_TOL for v in r.values())
            comp = "  ".join(f"{k}:{v:.1e}" for k, v in r.items())
            print(f"{sec:4s} {'agree' if ok else 'DISAGREE':9s} {comp}   {name}")
    return results




def main(argv=None) -> int:
    import argparse

    ap = argparse.ArgumentParser(description="compare the digest's closed forms with derive")
    ap.add_argument("--points", type=int, default=4)
    ap.add_argument("--seed", type=int, default=2024)
    args = ap.parse_args(argv)
    res = run(args.points, args.seed)
    bad = {name for (sec, name), r in res.items() if any(v >= REL_TOL for v in r.values())}
    print(f"\n{len(res) - len(bad)} closed-form claims agree, {len(bad)} disagree")
    print("\nrecomputing the §9 regression table (columns T1/T2 ... eta*) ...")
    worst = check_table9(build_mine())
    table_ok = max(worst.values()) < 2e-6
    print("§9 table columns T1/T2, c1, c2, zeta*, nu_D*, D*, D_p*, D'*, eta*: "
          + ("reproduced to the printed 6 decimals" if table_ok else "NOT reproduced"))
    return 0 if (not bad and table_ok) else 1


if __name__ == "__main__":
    raise SystemExit(main())
