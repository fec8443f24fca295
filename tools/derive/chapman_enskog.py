"""Independent first-principles Chapman–Enskog check of granmix's transport coefficients.

Everything here is built from the collision integrals of :mod:`derive.integrals` (exact,
general dimension d, linear in the cumulants) and from exact Gaussian moments; nothing is
taken from granmix or from GMD06 except for the final comparisons.  See CE_CHECK.md for
the derivation summary and the results.

Scheme (dimensional form, k_B = 1; per species k = 1, 2, partner l):

* HCS.  ζ_k = Σ_j ζ_kj (``cooling_rate``); the fourth-moment balance
  Q_k = Σ_j ∫V⁴J_kj − 2(d+2)(T_k/m_k)(1 + c_k/2) Σ_j ∫V²J_kj, linearized in (c_1, c_2)
  (every product, including c_k × (linear part)); the root of ζ_1 = ζ_2 in ln γ with
  (c_1, c_2) solved from Q_1 = Q_2 = 0 at each trial γ; x1-derivatives at constant p, T by a
  4th-order central finite-difference stencil of this solution (mpmath, 40 digits).
* Chapman–Enskog, f_k^(1) = A_k·∇x1 + B_k·∇p + C_k·∇T + D_k:∇u, GD02 form (docs/theory.md §3).
  Trial functions f_{k,M}[a_k V + b_k S_k V] (mass and heat), e_k f_{k,M} R_k (shear).
  Unknowns are the full-contraction moments M_k^G = ∫m_kV·X_k^G, H_k^G = ∫S_kV·X_k^G
  (G = A, B, C) and E_k = ∫R_k:D_k.  The time derivative −ζ(T∂_T + p∂_p) gives
  −ζ s M, −ζ s H with the dimensional exponents s (mass: 1/2, −1/2, −1/2; heat: 3/2, 1/2,
  1/2; shear 1/2) and, on the heat projection, the extra term −ζ((d+2)T_k/2)∫V·X_k
  = −ζ(d+2)T_k M_k/(2m_k), because (T∂_T + p∂_p)S_k = −(d+2)T_k/2.
* Mass flux in the first Sonine approximation (only a_k enters the m_kV equations, with
  M_2 = −M_1), heat flux from the S_kV equations with the first-Sonine mass parts inserted
  (GMD06's scheme), shear viscosity first Sonine.

Run ``python tools/derive/chapman_enskog.py`` for the full comparison report.
"""
from __future__ import annotations

import functools
import sys
from pathlib import Path

import mpmath as mp
import sympy as sp

if __package__ in (None, ""):
    sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
    from derive import engine as E  # noqa: E402
    from derive import integrals as I  # noqa: E402
else:
    from . import engine as E
    from . import integrals as I

DPS = 40          # working precision of the HCS and the linear solves
FD_STEP = "1e-7"  # finite-difference step in x1 (4th-order stencil: error ~ h^4 ~ 1e-28)

# ---------------------------------------------------------------------------------------
# symbols of the mixture (dimensional)
# ---------------------------------------------------------------------------------------
d = I.d
m1, m2, T1, T2, n1, n2 = sp.symbols("m1 m2 T1 T2 n1 n2", positive=True)
c1, c2 = sp.symbols("c1 c2", real=True)
sig1, sig2, sig12 = sp.symbols("sigma1 sigma2 sigma12", positive=True)
al11, al22, al12 = sp.symbols("alpha11 alpha22 alpha12", positive=True)
ARGS = (m1, m2, T1, T2, n1, n2, c1, c2, sig1, sig2, sig12, al11, al22, al12, d)

_SP = {1: dict(m=m1, T=T1, n=n1, c=c1, s=sig1, a=al11), 2: dict(m=m2, T=T2, n=n2, c=c2, s=sig2, a=al22)}


def species_map(k: int) -> dict:
    """Engine symbols (i, j) -> mixture symbols with i = k, j = the other species."""
    i, j = _SP[k], _SP[3 - k]
    return {I.m_i: i["m"], I.m_j: j["m"], I.T_i: i["T"], I.T_j: j["T"], I.n_i: i["n"],
            I.n_j: j["n"], I.c_i: i["c"], I.c_j: j["c"], I.sigma_ij: sig12, I.alpha_ij: al12,
            I.sigma_ii: i["s"], I.alpha_ii: i["a"]}


def linearize(expr, cs=(c1, c2)):
    """Exact first-order Taylor polynomial in the cumulants (drops c1², c1c2, c2²)."""
    zero = {c: 0 for c in cs}
    out = expr.subs(zero)
    for c in cs:
        out += c * sp.diff(expr, c).subs(zero)
    return out


# ---------------------------------------------------------------------------------------
# exact Gaussian moments of the reference distribution (one species, symbols n, T, m, c)
# ---------------------------------------------------------------------------------------
_n, _T, _m, _c, _Tw = sp.symbols("n T m c T_w", real=True)


def radial_moment(k: int, n=_n, T=_T, m=_m, c=_c, dim=d):
    """∫dV V^{2k} f(V) for f = n(m/2πT)^{d/2}e^{−y}[1 + (c/4)(y² − (d+2)y + d(d+2)/4)],
    y = mV²/2T, from ⟨y^j⟩ = (d/2)_j (y is Gamma(d/2)-distributed)."""
    rf = lambda j: E.rf(dim / sp.Integer(2), j)  # noqa: E731
    poly = rf(k) + c / 4 * (rf(k + 2) - (dim + 2) * rf(k + 1) + dim * (dim + 2) / sp.Integer(4) * rf(k))
    return sp.expand(n * (2 * T / m) ** k * poly)


@functools.lru_cache(maxsize=None)
def _moment_functions():
    """Lambdified exact moment pieces (mpmath) used for sources and trial normalizations.

    Returns f(n, T, m, c, Tw, d) -> dict with
      gradM1, gradM2 : (∂/∂n, ∂/∂T, ∂/∂c) of ∫V²f and ∫V⁴f,
      M0, M1         : ∫f, ∫V²f,
      NM, NH, NR     : ∫V² f_M, ∫S_w²V² f_M, ∫R:R f_M (Maxwellian, temperature T = Tw),
    where S_w = mV²/2 − (d+2)Tw/2 is the heat test function at the weight temperature Tw.
    """
    M = {k: radial_moment(k) for k in range(4)}
    M0c = {k: M[k].subs(_c, 0) for k in range(4)}
    exprs = {
        "gradM1": [sp.diff(M[1], v) for v in (_n, _T, _c)],
        "gradM2": [sp.diff(M[2], v) for v in (_n, _T, _c)],
        "M0": M[0], "M1": M[1], "M2": M[2],
        "NM": M0c[1],
        "NH": sp.expand(_m ** 2 / 4 * M0c[3] - _m * (d + 2) * _T / 2 * M0c[2]
                        + ((d + 2) * _T / 2) ** 2 * M0c[1]),
        "NR": sp.expand(_m ** 2 * (1 - 1 / d) * M0c[2]),
    }
    keys = list(exprs)
    flat = []
    for k in keys:
        flat.extend(exprs[k] if isinstance(exprs[k], list) else [exprs[k]])
    f = sp.lambdify((_n, _T, _m, _c, _Tw, d), flat, "mpmath")

    def call(n, T, m, c, dim):
        vals = f(n, T, m, c, T, dim)
        out, p = {}, 0
        for k in keys:
            if isinstance(exprs[k], list):
                out[k] = vals[p:p + 3]
                p += 3
            else:
                out[k] = vals[p]
                p += 1
        return out
    return call


def source_projections(n, T, m, c, dn, dT, dc, rho_inv_term, dim):
    """Projections of the source −V ∂_λ f^(0) (− ρ^{-1}∂_V f^(0) if ``rho_inv_term`` is
    ρ^{-1}, else 0) on m V and S V (full contractions; S at the species temperature T).

    (dn, dT, dc) = ∂_λ(n_k, T_k, c_k).  Uses ∫ψ·V ∂_λf = ∂_λ∫ψ·V f at fixed weight and
    ∫ψ·∂_Vf = −∫f ∇_V·ψ with ∇·(mV) = dm, ∇·(S V) = (d+2)mV²/2 − d(d+2)T/2.
    """
    mo = _moment_functions()(n, T, m, c, dim)
    dM1 = sum(g * x for g, x in zip(mo["gradM1"], (dn, dT, dc)))
    dM2 = sum(g * x for g, x in zip(mo["gradM2"], (dn, dT, dc)))
    mass = -m * dM1
    heat = -(m / 2 * dM2 - (dim + 2) * T / 2 * dM1)
    if rho_inv_term:
        mass += rho_inv_term * dim * m * mo["M0"]
        heat += rho_inv_term * ((dim + 2) * m / 2 * mo["M1"] - dim * (dim + 2) * T / 2 * mo["M0"])
    return mass, heat


def shear_source_projection(n, T, m, c, dim):
    """∫R:D^src with D^src_kl = (f'(V)/V)(V_kV_l − V²δ_kl/d):
    = m(1 − 1/d)∫V²(V·∇_V f) = −m(1 − 1/d)(d+2)∫V²f (integration by parts)."""
    mo = _moment_functions()(n, T, m, c, dim)
    return -m * (1 - mp.mpf(1) / dim) * (dim + 2) * mo["M1"]


# ---------------------------------------------------------------------------------------
# collision integrals of the mixture (from the engine), lambdified once
# ---------------------------------------------------------------------------------------
#: name -> (engine call, pair) ; the 'self' entries are the i–i parts
_RAW = {
    "zeta_S": lambda: I.cooling_rate("ii"),
    "zeta_X": lambda: I.cooling_rate("ij"),
    "w2_S": lambda: I.second_moment("ii"),
    "w2_X": lambda: I.second_moment("ij"),
    "w4_S": lambda: I.fourth_moment("ii"),
    "w4_X": lambda: I.fourth_moment("ij"),
    "mass_S": lambda: I.self_ii("mass"),
    "mass_F": lambda: I.first_ij("mass"),
    "mass_G": lambda: I.second_ij("mass"),
    "hm_S": lambda: I.self_ii("heat_mass"),
    "hm_F": lambda: I.first_ij("heat_mass"),
    "hm_G": lambda: I.second_ij("heat_mass"),
    "h_S": lambda: I.self_ii("heat"),
    "h_F": lambda: I.first_ij("heat"),
    "h_G": lambda: I.second_ij("heat"),
    "v_S": lambda: I.self_ii("viscosity"),
    "v_F": lambda: I.first_ij("viscosity"),
    "v_G": lambda: I.second_ij("viscosity"),
}


@functools.lru_cache(maxsize=None)
def symbolic_table() -> dict:
    """name -> (expression for species 1, expression for species 2), in the symbols ARGS.

    Adds ``zeta`` (ζ_k = ζ_kk + ζ_kl) and ``Q`` (linearized fourth-moment balance).
    """
    tab = {}
    for name, call in _RAW.items():
        e = call()
        tab[name] = tuple(e.subs(species_map(k), simultaneous=True) for k in (1, 2))
    tab["zeta"] = tuple(tab["zeta_S"][k] + tab["zeta_X"][k] for k in (0, 1))
    Q = []
    for k in (0, 1):
        sp_ = _SP[k + 1]
        q = (tab["w4_S"][k] + tab["w4_X"][k]
             - 2 * (d + 2) * (sp_["T"] / sp_["m"]) * (1 + sp_["c"] / 2) * (tab["w2_S"][k] + tab["w2_X"][k]))
        Q.append(linearize(q))
    tab["Q"] = tuple(Q)
    return tab


@functools.lru_cache(maxsize=None)
def numeric_table():
    """One lambdified mpmath function ARGS -> {name: (value species 1, value species 2)}."""
    tab = symbolic_table()
    names = [k for k in tab if k not in ("w2_S", "w2_X", "w4_S", "w4_X")]
    flat = [tab[k][s] for k in names for s in (0, 1)]
    f = sp.lambdify(ARGS, flat, "mpmath", cse=True)

    def call(*vals):
        out = f(*vals)
        return {k: (out[2 * i], out[2 * i + 1]) for i, k in enumerate(names)}
    return call


@functools.lru_cache(maxsize=None)
def hcs_table():
    """Lambdified coefficients of ζ_k and Q_k, both linear in (c1, c2):
    ARGS -> ((ζ_1^0, ζ_1^c1, ζ_1^c2), (ζ_2^...), (Q_1^0, Q_1^c1, Q_1^c2), (Q_2^...))."""
    tab = symbolic_table()
    flat = []
    for name in ("zeta", "Q"):
        for k in (0, 1):
            e = tab[name][k]
            z = {c1: 0, c2: 0}
            flat += [e.subs(z), sp.diff(e, c1).subs(z), sp.diff(e, c2).subs(z)]
            # both are exactly linear: the c-derivatives are c-free
            assert not sp.diff(e, c1, 2).subs(z) if name == "Q" else True
    f = sp.lambdify(ARGS, flat, "mpmath", cse=True)

    def call(*vals):
        o = f(*vals)
        return (tuple(o[0:3]), tuple(o[3:6])), (tuple(o[6:9]), tuple(o[9:12]))
    return call


# ---------------------------------------------------------------------------------------
# the mixture
# ---------------------------------------------------------------------------------------
class Mixture:
    """A binary mixture in dimensional form.

    Inputs as granmix.evaluate: μ = m1/m2, ω = σ1/σ2, x1, α11, α22, α12, and m2, σ2, n, T
    (k_B = 1), dimension ``dim``; ``cumulants=False`` sets c_1 = c_2 = 0 everywhere.
    """

    def __init__(self, mu, omega, x1, a11, a22, a12, dim=3, m2=1, sigma2=1, n=1, T=1, cumulants=True):
        mp.mp.dps = max(mp.mp.dps, DPS)
        f = mp.mpf
        self.mu, self.omega, self.x1 = f(mu), f(omega), f(x1)
        self.a11, self.a22, self.a12 = f(a11), f(a22), f(a12)
        self.dim = f(dim)
        self.m2, self.sigma2, self.n, self.T = f(m2), f(sigma2), f(n), f(T)
        self.m1 = self.mu * self.m2
        self.sigma1 = self.omega * self.sigma2
        self.sigma12 = (self.sigma1 + self.sigma2) / 2
        self.cumulants = bool(cumulants)
        self.p = self.n * self.T
        self.v0 = mp.sqrt(2 * self.T * (self.m1 + self.m2) / (self.m1 * self.m2))
        self.nu0 = mp.sqrt(mp.pi) * self.n * self.sigma12 ** (self.dim - 1) * self.v0
        self._hcs_cache = {}

    # --- raw numbers -------------------------------------------------------------------
    def args(self, x1, Ta, Tb, ca, cb):
        return (self.m1, self.m2, Ta, Tb, x1 * self.n, (1 - x1) * self.n, ca, cb,
                self.sigma1, self.sigma2, self.sigma12, self.a11, self.a22, self.a12, self.dim)

    def temperatures(self, x1, gamma):
        g2 = 1 / (1 + x1 * (gamma - 1))
        return gamma * g2, g2

    def table(self, x1, gamma, ca, cb):
        g1, g2 = self.temperatures(x1, gamma)
        return numeric_table()(*self.args(x1, g1 * self.T, g2 * self.T, ca, cb))

    # --- HCS -----------------------------------------------------------------------------
    def _hcs_coeffs(self, x1, gamma):
        g1, g2 = self.temperatures(x1, gamma)
        return hcs_table()(*self.args(x1, g1 * self.T, g2 * self.T, 0, 0))

    def cumulants_at(self, x1, gamma, coeffs=None):
        """(c1, c2) from the two linearized fourth-moment equations at this γ."""
        if not self.cumulants:
            return mp.mpf(0), mp.mpf(0)
        _, Q = self._hcs_coeffs(x1, gamma) if coeffs is None else coeffs
        Amat = mp.matrix([[Q[0][1], Q[0][2]], [Q[1][1], Q[1][2]]])
        sol = mp.lu_solve(Amat, mp.matrix([-Q[0][0], -Q[1][0]]))
        return sol[0], sol[1]

    def zetas_at(self, x1, gamma):
        """(ζ_1, ζ_2, c1, c2) at this γ with the cumulants solved at this γ."""
        coeffs = self._hcs_coeffs(x1, gamma)
        ca, cb = self.cumulants_at(x1, gamma, coeffs)
        Z = coeffs[0]
        return Z[0][0] + Z[0][1] * ca + Z[0][2] * cb, Z[1][0] + Z[1][1] * ca + Z[1][2] * cb, ca, cb

    def zeta_difference(self, x1, s):
        z1_, z2_, _, _ = self.zetas_at(x1, mp.exp(s))
        return z1_ - z2_

    def hcs(self, x1=None):
        """dict(gamma, gamma1, gamma2, c1, c2, zeta) at mole fraction x1 (default self.x1)."""
        x1 = self.x1 if x1 is None else mp.mpf(x1)
        key = mp.nstr(x1, 45)
        if key in self._hcs_cache:
            return self._hcs_cache[key]
        F = lambda s: self.zeta_difference(x1, s)  # noqa: E731
        f0 = F(mp.mpf(0))
        if f0 == 0:
            s = mp.mpf(0)
        else:
            step = mp.mpf("0.1")
            a, fa = mp.mpf(0), f0
            direction = -1 if f0 > 0 else 1
            for _ in range(80):
                b = a + direction * step
                fb = F(b)
                if (fb < 0) != (fa < 0):
                    break
                a, fa, step = b, fb, step * 1.5
            else:
                raise RuntimeError("no bracket for the temperature ratio")
            s = mp.findroot(F, (min(a, b), max(a, b)), solver="anderson",
                            tol=mp.mpf(10) ** (-2 * mp.mp.dps + 10), verify=False)
            s = mp.findroot(F, s, solver="secant", tol=mp.mpf(10) ** (-2 * mp.mp.dps + 10), verify=False)
        gamma = mp.exp(s)
        za, zb, ca, cb = self.zetas_at(x1, gamma)
        g1, g2 = self.temperatures(x1, gamma)
        out = dict(gamma=gamma, gamma1=g1, gamma2=g2, c1=ca, c2=cb, zeta=za, zeta2=zb, residual=za - zb)
        self._hcs_cache[key] = out
        return out

    def hcs_derivatives(self):
        """x1-derivatives at constant p, T (n fixed) of gamma1, gamma2, c1, c2, zeta:
        4th-order central differences of the HCS solution."""
        h = mp.mpf(FD_STEP)
        x = self.x1
        pts = {k: self.hcs(x + k * h) for k in (-2, -1, 1, 2)}
        out = {}
        for q in ("gamma1", "gamma2", "c1", "c2", "zeta", "gamma"):
            out[q] = (-pts[2][q] + 8 * pts[1][q] - 8 * pts[-1][q] + pts[-2][q]) / (12 * h)
        return out

    # --- Chapman–Enskog ------------------------------------------------------------------
    def solve(self, time_term=1):
        """Solve the projected first-order equations; dimensional and reduced results.

        ``time_term`` multiplies the extra heat-projection term of the time derivative,
        −ζ((d+2)T_k/2)∫V·X_k on the left-hand side (1 = derived value; 0 = omitted, −1 =
        opposite sign; only for demonstrating that it matters)."""
        dim, n, T, p = self.dim, self.n, self.T, self.p
        x = (self.x1, 1 - self.x1)
        ms = (self.m1, self.m2)
        rho = n * (x[0] * ms[0] + x[1] * ms[1])
        h = self.hcs()
        dv = self.hcs_derivatives()
        gam = (h["gamma1"], h["gamma2"])
        cs = (h["c1"], h["c2"])
        Ts = (gam[0] * T, gam[1] * T)
        ns = (x[0] * n, x[1] * n)
        zeta = h["zeta"]
        zx = dv["zeta"]
        dgam = (dv["gamma1"], dv["gamma2"])
        dcs = (dv["c1"], dv["c2"])
        tab = self.table(self.x1, h["gamma"], cs[0], cs[1])
        mom = [_moment_functions()(ns[k], Ts[k], ms[k], cs[k], dim) for k in (0, 1)]
        NM = [mom[k]["NM"] for k in (0, 1)]  # ∫V² f_M = d n_k T_k/m_k
        NH = [mom[k]["NH"] for k in (0, 1)]  # ∫S_k²V² f_M
        NR = [mom[k]["NR"] for k in (0, 1)]  # ∫R_k:R_k f_M
        GR = "ABC"
        # exponents of (T∂_T + p∂_p) on the moments, and the explicit shifts of the B, C eqs
        s_mass = {"A": mp.mpf(1) / 2, "B": -mp.mpf(1) / 2, "C": -mp.mpf(1) / 2}
        s_heat = {"A": mp.mpf(3) / 2, "B": mp.mpf(1) / 2, "C": mp.mpf(1) / 2}
        shift = {"A": mp.mpf(0), "B": -2 * zeta, "C": -zeta / 2}
        # time-derivative couplings between gradients: LHS entries coup[G][G'] (moment of G')
        coup = {"A": {"B": -zx * p, "C": -zx * T}, "B": {"C": -zeta * T / p}, "C": {"B": zeta * p / (2 * T)}}
        # sources: projections on m_kV and S_kV (full contractions)
        src_m, src_h = {}, {}
        for k in (0, 1):
            sgn = 1 if k == 0 else -1
            srcs = {
                "A": source_projections(ns[k], Ts[k], ms[k], cs[k], sgn * n, T * dgam[k], dcs[k], 0, dim),
                "B": source_projections(ns[k], Ts[k], ms[k], cs[k], ns[k] / p, 0, 0, 1 / rho, dim),
                "C": source_projections(ns[k], Ts[k], ms[k], cs[k], -ns[k] / T, gam[k], 0, 0, dim),
            }
            for G in GR:
                src_m[(k, G)], src_h[(k, G)] = srcs[G]
        # ---- mass (first Sonine): unknowns M_1^G, M_2^G = −M_1^G --------------------------
        # a_k = M_k/(d n_k T_k) = M_k/(m_k NM_k);  ∫m_kV·L_k(a f_M V) = −a(S + F), M_k: −a_l G
        def mass_row(k, G):
            l = 1 - k
            row = {}
            row[(k, G)] = -zeta * s_mass[G] + shift[G] - (tab["mass_S"][k] + tab["mass_F"][k]) / (ms[k] * NM[k])
            row[(l, G)] = row.get((l, G), 0) - tab["mass_G"][k] / (ms[l] * NM[l])
            for G2, cval in coup[G].items():
                row[(k, G2)] = row.get((k, G2), 0) + cval
            return row, src_m[(k, G)]

        Am = mp.matrix(3, 3)
        bm = mp.matrix(3, 1)
        for r, G in enumerate(GR):
            row, rhs = mass_row(0, G)
            for (k, G2), v in row.items():
                Am[r, GR.index(G2)] += v if k == 0 else -v
            bm[r] = rhs
        Msol = mp.lu_solve(Am, bm)
        Mom = {}
        for G in GR:
            Mom[(0, G)] = Msol[GR.index(G)]
            Mom[(1, G)] = -Msol[GR.index(G)]
        # consistency: the species-2 mass equations are then satisfied too (residual relative
        # to the largest term of each equation)
        mass_res2 = mp.mpf(0)
        for G in GR:
            row, rhs = mass_row(1, G)
            terms = [v * Mom[key] for key, v in row.items()] + [-rhs]
            scale = max(abs(t) for t in terms)
            mass_res2 = max(mass_res2, abs(sum(terms)) / scale)
        # ---- heat (second Sonine), mass parts inserted -----------------------------------
        order = [(k, G) for G in GR for k in (0, 1)]   # (1A, 2A, 1B, 2B, 1C, 2C)
        Kh = mp.matrix(6, 6)
        Ysrc = mp.matrix(6, 1)
        Ytau = mp.matrix(6, 1)
        Yzeta = mp.matrix(6, 1)
        for r, (k, G) in enumerate(order):
            l = 1 - k
            Kh[r, order.index((k, G))] += -zeta * s_heat[G] + shift[G] - (tab["h_S"][k] + tab["h_F"][k]) / NH[k]
            Kh[r, order.index((l, G))] += -tab["h_G"][k] / NH[l]
            for G2, cval in coup[G].items():
                Kh[r, order.index((k, G2))] += cval
            ak = Mom[(k, G)] / (ms[k] * NM[k])
            al = Mom[(l, G)] / (ms[l] * NM[l])
            Ysrc[r] = src_h[(k, G)]
            Ytau[r] = ak * (tab["hm_S"][k] + tab["hm_F"][k]) + al * tab["hm_G"][k]
            Yzeta[r] = time_term * zeta * (dim + 2) * Ts[k] / (2 * ms[k]) * Mom[(k, G)]
        Hsol = mp.lu_solve(Kh, Ysrc + Ytau + Yzeta)
        Hm = {key: Hsol[i] for i, key in enumerate(order)}
        # ---- shear viscosity (first Sonine) ----------------------------------------------
        Kv = mp.matrix(2, 2)
        bv = mp.matrix(2, 1)
        for k in (0, 1):
            l = 1 - k
            Kv[k, k] = -zeta / 2 - (tab["v_S"][k] + tab["v_F"][k]) / NR[k]
            Kv[k, l] = -tab["v_G"][k] / NR[l]
            bv[k] = shear_source_projection(ns[k], Ts[k], ms[k], cs[k], dim)
        Esol = mp.lu_solve(Kv, bv)
        # ---- dimensional coefficients ------------------------------------------------------
        out = dict(h)
        out.update(dzeta_dx1=zx, dgamma_dx1=dv["gamma"], dgamma1=dgam[0], dgamma2=dgam[1],
                   dc1=dcs[0], dc2=dcs[1], mass_residual_species2=mass_res2, rho=rho)
        out["D"] = -rho * Mom[(0, "A")] / (dim * self.m1 * self.m2 * n)
        out["Dp"] = -p * Mom[(0, "B")] / (dim * rho)
        out["Dprime"] = -T * Mom[(0, "C")] / (dim * rho)
        qG = {G: sum(Hm[(k, G)] + (dim + 2) * Ts[k] / (2 * ms[k]) * Mom[(k, G)] for k in (0, 1)) / dim
              for G in GR}
        out["Dpp"] = -qG["A"] / T ** 2
        out["L"] = -qG["B"]
        out["lambda"] = -qG["C"]
        out["eta"] = -(Esol[0] + Esol[1]) / ((dim - 1) * (dim + 2))
        out["zeta_star"] = zeta / self.nu0
        # ---- the same, in GMD06's reduced variables ---------------------------------------
        nu0 = self.nu0
        Nk = [dim * (dim + 2) * n * x[k] * gam[k] ** 3 * T / (2 * ms[k]) for k in (0, 1)]
        norm = {(k, G): Nk[k] * {"A": T, "B": 1 / n, "C": 1}[G] for k in (0, 1) for G in GR}
        normv = [norm[key] for key in order]
        Lam = mp.matrix(6, 6)
        for r in range(6):
            for cc in range(6):
                Lam[r, cc] = Kh[r, cc] * normv[cc] / (nu0 * normv[r])
        red = dict(
            D_star=-Mom[(0, "A")] * nu0 / (dim * n * T),
            Dp_star=-Mom[(0, "B")] * nu0 / dim,
            Dprime_star=-Mom[(0, "C")] * nu0 / (dim * n),
            zeta_star=zeta / nu0, dzeta_star=zx / nu0,
            Lam=Lam,
            Y_src=[Ysrc[r] / normv[r] for r in range(6)],
            Y_tau=[Ytau[r] / normv[r] for r in range(6)],
            Y_zeta=[Yzeta[r] / normv[r] for r in range(6)],
            X=[Hsol[r] * nu0 / normv[r] for r in range(6)],
        )
        red["Y"] = [red["Y_src"][r] + red["Y_tau"][r] + red["Y_zeta"][r] for r in range(6)]
        red.update(self.reduced_frequencies(h["gamma"], cs[0], cs[1]))
        out["reduced"] = red
        return out

    # --- reduced collision frequencies (GMD06's normalization), any γ, c ----------------
    def reduced_frequencies(self, gamma, ca, cb, x1=None):
        """ν*, ν_kl (heat), τ_kl (heat–mass), λ_kl (shear) and ζ_kk*, ζ_kl* in units of ν0,
        in the normalization implied by GMD06's reduced variables (see CE_CHECK.md)."""
        x1 = self.x1 if x1 is None else mp.mpf(x1)
        dim, n, T = self.dim, self.n, self.T
        x = (x1, 1 - x1)
        ms = (self.m1, self.m2)
        gam = self.temperatures(x1, gamma)
        Ts = (gam[0] * T, gam[1] * T)
        ns = (x[0] * n, x[1] * n)
        cs = (mp.mpf(ca), mp.mpf(cb))
        tab = self.table(x1, gamma, cs[0], cs[1])
        mom = [_moment_functions()(ns[k], Ts[k], ms[k], cs[k], dim) for k in (0, 1)]
        NH = [mom[k]["NH"] for k in (0, 1)]
        NR = [mom[k]["NR"] for k in (0, 1)]
        Nk = [dim * (dim + 2) * n * x[k] * gam[k] ** 3 * T / (2 * ms[k]) for k in (0, 1)]
        nu0 = self.nu0
        out = {}
        nus = []
        for k in (0, 1):
            l = 1 - k
            a, b = str(k + 1), str(l + 1)
            out["nu_star_" + a] = -(tab["mass_F"][k] / (ns[k] * Ts[k])
                                    - tab["mass_G"][k] / (ns[l] * Ts[l])) / (dim * nu0)
            # heat: nu_kk = self (k-k collisions) + cross (k-l collisions, trial function of k)
            out[f"nu{a}{a}.self"] = -tab["h_S"][k] / (nu0 * NH[k])
            out[f"nu{a}{a}.cross"] = -tab["h_F"][k] / (nu0 * NH[k])
            out[f"nu{a}{b}"] = -tab["h_G"][k] * Nk[l] / (NH[l] * nu0 * Nk[k])
            # heat-mass: tau_kl = self + F (trial V of k in the first slot) + G (trial V of l)
            pref = -(n / (nu0 * Nk[k]))
            out[f"tau{a}{b}.self"] = pref * tab["hm_S"][k] / (ns[k] * Ts[k])
            out[f"tau{a}{b}.F"] = pref * tab["hm_F"][k] / (ns[k] * Ts[k])
            out[f"tau{a}{b}.G"] = -pref * tab["hm_G"][k] / (ns[l] * Ts[l])
            # shear
            out[f"lambda{a}{a}.self"] = -tab["v_S"][k] / (nu0 * NR[k])
            out[f"lambda{a}{a}.cross"] = -tab["v_F"][k] / (nu0 * NR[k])
            out[f"lambda{a}{b}"] = -tab["v_G"][k] / (nu0 * NR[k])
            out[f"nu{a}{a}"] = out[f"nu{a}{a}.self"] + out[f"nu{a}{a}.cross"]
            out[f"tau{a}{b}"] = out[f"tau{a}{b}.self"] + out[f"tau{a}{b}.F"] + out[f"tau{a}{b}.G"]
            out[f"lambda{a}{a}"] = out[f"lambda{a}{a}.self"] + out[f"lambda{a}{a}.cross"]
            out["mass_self_" + a] = tab["mass_S"][k]   # = 0 (momentum conservation)
            nus.append(out["nu_star_" + a])
        out["nu_star"] = nus[0]
        # partial cooling rates (self / cross parts), units of nu0
        out["zeta11"], out["zeta22"] = (tab["zeta_S"][k] / nu0 for k in (0, 1))
        out["zeta12"], out["zeta21"] = (tab["zeta_X"][k] / nu0 for k in (0, 1))
        out["theta1"] = ms[0] * self.v0 ** 2 / (2 * Ts[0])
        out["theta2"] = ms[1] * self.v0 ** 2 / (2 * Ts[1])
        out["gamma1"], out["gamma2"] = gam
        return out


# ---------------------------------------------------------------------------------------
# comparisons
# ---------------------------------------------------------------------------------------
def rel(a, b, floor=0.0):
    a, b = mp.mpf(a), mp.mpf(b)
    den = max(abs(a), abs(b), mp.mpf(floor))
    return 0.0 if den == 0 else float(abs(a - b) / den)


COEFFS = ("D", "Dp", "Dprime", "Dpp", "L", "lambda", "eta")


def compare_granmix(mix: Mixture, sol=None) -> dict:
    """Relative deviations of granmix.evaluate from this derivation (dimensional outputs
    and gamma, c1, c2, zeta_star)."""
    import granmix

    sol = mix.solve() if sol is None else sol
    r = granmix.evaluate(float(mix.mu), float(mix.omega), float(mix.x1), float(mix.a11), float(mix.a22),
                         float(mix.a12), m2=float(mix.m2), sigma2=float(mix.sigma2), n=float(mix.n),
                         T=float(mix.T), dimension=int(mix.dim), cumulants=mix.cumulants)
    out = {}
    for k in COEFFS + ("gamma", "zeta_star", "dzeta_dx1", "dgamma_dx1"):
        mine = sol[k] if k != "dzeta_dx1" else sol["reduced"]["dzeta_star"]
        out[k] = rel(mine, float(r[k]))
    for k in ("c1", "c2"):
        # absolute deviation relative to max(|c|, 1e-3) (c = 0 exactly without cumulants)
        out[k] = rel(sol[k], float(r[k]), 1e-3)
    out["status"] = str(r["status_text"].values)
    return out


def _gm_collision(mix: Mixture, gamma, ca, cb):
    """granmix.theory.collision / granmix.theory.hcs functions at (γ, c1, c2), same keys as
    :meth:`Mixture.reduced_frequencies`.  The pieces are isolated through the fields of the
    granmix pair record: self parts ∝ s_ii (size factor), the F part of τ_ij ∝ x_j; e.g. for
    ν_11 self = f(s11) − f(s11 = 0), cross = f(s11 = 0)."""
    from granmix.theory import collision as C, hcs as H
    from granmix.theory.parameters import mixture, swapped

    dd = int(mix.dim)
    m = mixture(float(mix.mu), float(mix.omega), float(mix.x1), float(mix.a11), float(mix.a22), float(mix.a12), dd)
    p12 = H.hcs_pair(m, float(gamma), float(ca), float(cb))
    out = {"nu_star": C.mass_collision_frequency(p12, dd)}
    for a, b, p in (("1", "2", p12), ("2", "1", swapped(p12))):
        no_self = p._replace(s_ii=0.0)
        bare = p._replace(s_ii=0.0, x_j=0.0)
        for key, fn in (("nu", C.heat_frequency_self), ("lambda", C.viscosity_frequency_self)):
            out[f"{key}{a}{a}"] = fn(p, dd)
            out[f"{key}{a}{a}.cross"] = fn(no_self, dd)
            out[f"{key}{a}{a}.self"] = fn(p, dd) - fn(no_self, dd)
        tau = C.heat_mass_coupling
        out[f"tau{a}{b}"] = tau(p, dd)
        out[f"tau{a}{b}.self"] = tau(p, dd) - tau(no_self, dd)
        out[f"tau{a}{b}.G"] = tau(bare, dd)
        out[f"tau{a}{b}.F"] = tau(no_self, dd) - tau(bare, dd)
        out[f"nu{a}{b}"] = C.heat_frequency_cross(p, dd)
        out[f"lambda{a}{b}"] = C.viscosity_frequency_cross(p, dd)
        out[f"zeta{a}{a}"] = H.cooling_rate_self(p, dd)
        out[f"zeta{a}{b}"] = H.cooling_rate_cross(p, dd)
    return out


#: granmix function behind each compared quantity
FREQ_FUNCTIONS = {
    "nu_star": "collision.mass_collision_frequency",
    "nu11": "collision.heat_frequency_self", "nu22": "collision.heat_frequency_self",
    "nu12": "collision.heat_frequency_cross", "nu21": "collision.heat_frequency_cross",
    "tau12": "collision.heat_mass_coupling", "tau21": "collision.heat_mass_coupling",
    "lambda11": "collision.viscosity_frequency_self", "lambda22": "collision.viscosity_frequency_self",
    "lambda12": "collision.viscosity_frequency_cross", "lambda21": "collision.viscosity_frequency_cross",
    "zeta11": "hcs.cooling_rate_self", "zeta22": "hcs.cooling_rate_self",
    "zeta12": "hcs.cooling_rate_cross", "zeta21": "hcs.cooling_rate_cross",
}
FREQ_NAMES = ("nu_star",
              "nu11", "nu11.self", "nu11.cross", "nu12", "nu21", "nu22", "nu22.self", "nu22.cross",
              "tau12", "tau12.self", "tau12.F", "tau12.G", "tau21", "tau21.self", "tau21.F", "tau21.G",
              "lambda11", "lambda11.self", "lambda11.cross", "lambda12", "lambda21",
              "lambda22", "lambda22.self", "lambda22.cross",
              "zeta11", "zeta12", "zeta21", "zeta22")


def compare_frequencies(mix: Mixture, gamma, ca, cb) -> dict:
    """Per-function (and per-piece) comparison with granmix at an arbitrary state (γ, c1,
    c2), split into the c-free part and the coefficients of c1 and c2 (every quantity is
    exactly linear in the cumulants: evaluated at (0,0), (c1,0), (0,c2)).

    Returns name -> (dev_c0, dev_c1, dev_c2): relative deviations, the c-coefficients
    relative to max(|coefficient|, 1e-3 |c-free part|)."""
    ca, cb = mp.mpf(ca), mp.mpf(cb)
    pts = (("0", (0, 0)), ("1", (ca, 0)), ("2", (0, cb)))
    mine = {key: mix.reduced_frequencies(gamma, *cc) for key, cc in pts}
    gm = {key: _gm_collision(mix, gamma, *cc) for key, cc in pts}
    out = {}
    for nm in FREQ_NAMES:
        m0, g0 = mine["0"][nm], gm["0"][nm]
        floor = 1e-3 * abs(m0)
        dev0 = rel(m0, g0)
        dev1 = rel((mine["1"][nm] - m0) / ca, (gm["1"][nm] - g0) / float(ca), floor)
        dev2 = rel((mine["2"][nm] - m0) / cb, (gm["2"][nm] - g0) / float(cb), floor)
        out[nm] = (dev0, dev1, dev2)
    return out


def compare_cumulants(mix: Mixture, gamma) -> dict:
    """(c1, c2) at a given γ: this derivation vs granmix.theory.hcs.cumulants_for_gamma."""
    from granmix.theory import hcs as H

    from granmix.theory.parameters import mixture

    ca, cb = mix.cumulants_at(mix.x1, gamma)
    m = mixture(float(mix.mu), float(mix.omega), float(mix.x1), float(mix.a11), float(mix.a22), float(mix.a12),
                int(mix.dim))
    g1, g2 = H.cumulants_for_gamma(m, float(gamma), int(mix.dim))
    return {"c1": rel(ca, g1, 1e-3), "c2": rel(cb, g2, 1e-3)}


def compare_assembly(mix: Mixture, sol=None) -> dict:
    """granmix's GMD06 transport stages (``granmix.theory.kernel``: ``mass_flux_stage``,
    ``heat_flux_stage``, ``viscosity_stage``) fed with this derivation's HCS state and
    collision frequencies (ν's, τ's, λ's, ζ*, D* …), run uncompiled, vs this derivation's own
    projected equations (with c ≠ 0): isolates the sources Y, the block solve X, the
    combinations (2.12)–(2.14), the D*, D_p*, D'* formulas and the shear viscosity; the 6x6
    matrix Λ through ``granmix.theory.transport.heat_flux_matrix``."""
    import numpy as np
    from granmix.theory import kernel as TK
    from granmix.theory import transport as TR
    from granmix.theory.parameters import mixture
    from granmix.theory.records import CollisionFrequencies, HCSState, MassFlux

    sol = mix.solve() if sol is None else sol
    red = sol["reduced"]
    f = lambda v: float(v)  # noqa: E731
    dd = float(mix.dim)
    m = mixture(f(mix.mu), f(mix.omega), f(mix.x1), f(mix.a11), f(mix.a22), f(mix.a12), dd)
    z, dz = f(red["zeta_star"]), f(red["dzeta_star"])
    h = HCSState(f(sol["gamma"]), f(sol["gamma1"]), f(sol["gamma2"]), z, f(sol["c1"]), f(sol["c2"]),
                 f(sol["dgamma_dx1"]), f(sol["dgamma1"]), f(sol["dgamma2"]), dz, f(sol["dc1"]), f(sol["dc2"]),
                 *([0.0] * 12))
    col = CollisionFrequencies(*(f(red[k]) for k in ("nu_star", "nu11", "nu12", "nu21", "nu22", "tau12", "tau21",
                                                     "lambda11", "lambda12", "lambda21", "lambda22")))
    Ds, Dps, Dprs = f(red["D_star"]), f(red["Dp_star"]), f(red["Dprime_star"])
    out = {}
    # mass flux stage: D*, D_p*, D'* from the derivation's nu*, zeta*, gamma_i and derivatives
    mf, _ = TK.mass_flux_stage(m, h, col)
    out["mass_flux_stage (Dp_star)"] = rel(red["Dp_star"], mf.Dp_star)
    out["mass_flux_stage (Dprime_star)"] = rel(red["Dprime_star"], mf.Dprime_star)
    out["mass_flux_stage (D_star)"] = rel(red["D_star"], mf.D_star)
    # heat flux stage, fed with the derivation's mass-flux coefficients (isolates the heat stage)
    hf, _ = TK.heat_flux_stage(m, h, col, MassFlux(col.nu_star, Ds, Dps, Dprs), dd)
    Y = (hf.y1, hf.y2, hf.y3, hf.y4, hf.y5, hf.y6)
    scaleY = max(abs(f(v)) for v in red["Y"])
    out["heat_flux_stage: sources (Y)"] = max(abs(f(red["Y"][r]) - Y[r]) / scaleY for r in range(6))
    X = (hf.d1, hf.d2, hf.l1, hf.l2, hf.lam1, hf.lam2)
    scaleX = max(abs(f(v)) for v in red["X"])
    out["heat_flux_stage: solve (X)"] = max(abs(f(red["X"][r]) - X[r]) / scaleX for r in range(6))
    pre = {"Dpp": f(mix.n / ((mix.m1 + mix.m2) * mix.nu0)), "L": f(mix.T / ((mix.m1 + mix.m2) * mix.nu0)),
           "lambda": f(mix.n * mix.T / ((mix.m1 + mix.m2) * mix.nu0))}
    for nm, K in (("Dpp", hf.Dpp_k), ("L", hf.L_k), ("lambda", hf.lambda_k)):
        out[f"heat_flux_stage: combination ({nm})"] = rel(sol[nm], K * pre[nm])
    # Lambda = heat_flux_matrix (the NumPy form of the matrix the stage solves by blocks)
    Lam = TR.heat_flux_matrix(TR.SpeciesMatrix(col.nu11, col.nu12, col.nu21, col.nu22), z, dz)
    mine = np.array([[f(red["Lam"][r, c]) for c in range(6)] for r in range(6)])
    out["heat_flux_matrix (Lambda)"] = float(np.max(np.abs(mine - Lam)) / np.max(np.abs(mine)))
    # viscosity stage
    vi, _ = TK.viscosity_stage(m, h, col)
    out["viscosity_stage (eta)"] = rel(sol["eta"], vi.eta_k * f(mix.n * mix.T / mix.nu0))
    return out


def _seed():
    here = Path(__file__).resolve().parents[2] / "tests"
    if str(here) not in sys.path:
        sys.path.insert(0, str(here))
    from reference import seed_appendix as S
    mp.mp.dps = max(mp.mp.dps, DPS)
    return S


def compare_gmd06(mix: Mixture, sol=None) -> dict:
    """Term-by-term comparison with GMD06 Appendix A (c = 0, d = 3) via the typed
    transcription tests/reference/seed_appendix.py.  Relative deviations; Λ and Y entries
    relative to their largest element."""
    S = _seed()
    assert not mix.cumulants and int(mix.dim) == 3
    sol = mix.solve() if sol is None else sol
    red = sol["reduced"]
    m = S.Mix(mix.mu, mix.omega, mix.x1, mix.a11, mix.a22, mix.a12)
    ms = m.swapped()
    hs, hs2 = S.hcs(m), S.hcs(ms)
    col = {"1": S.collision(m, hs), "2": S.collision(ms, hs2)}
    mm = {"1": (m, hs), "2": (ms, hs2)}
    ref = S.coefficients(mix.mu, mix.omega, mix.x1, mix.a11, mix.a22, mix.a12,
                         m2=mix.m2, sigma2=mix.sigma2, n=mix.n, T=mix.T)
    out = {}
    out["gamma"] = rel(sol["gamma"], hs["g"])
    out["zeta* = (A2)/sqrt(pi)"] = rel(red["zeta_star"], hs["z"])
    out["nu* (A4)"] = rel(red["nu_star"], hs["nu"])
    for a, b in (("1", "2"), ("2", "1")):
        mx, hx = mm[a]
        cl = col[a]
        half = mp.mpf(1) / 2
        # GMD06's own split of (A11), (A12), (A25) into like/unlike-collision terms
        tau_self = mp.mpf(4) / 3 * mp.sqrt(mx.mu21 / 2) * mx.r1 * hx["g1"] ** (-3 * half) * (1 - mx.a11 ** 2)
        A, B, E_, F = S.ABEF(mx, hx["t1"], hx["t2"])
        pre = (mp.mpf(4) / 15 / mx.mu21 * hx["g1"] ** (-4) * (1 + mx.a12) * (hx["t1"] + hx["t2"]) ** (-half)
               * (hx["t1"] * hx["t2"]) ** (-3 * half))
        nu_self = (mp.mpf(16) / 15 * mx.x1 * mx.r1 * (2 * hx["t1"]) ** (-half) * (1 + mx.a11)
                   * (1 + mp.mpf(33) / 16 * (1 - mx.a11)))
        lam_self = mp.mpf(16) / (5 * mp.sqrt(2)) * mx.x1 * mx.r1 * hx["t1"] ** (-half) * (1 - (1 - mx.a11) ** 2 / 4)
        pieces = {
            f"tau{a}{b} (A11) like-collision term": (red[f"tau{a}{b}.self"], tau_self),
            f"tau{a}{b} (A11) x2/x1*A term": (red[f"tau{a}{b}.F"], pre * mx.x2 / mx.x1 * A),
            f"tau{a}{b} (A11) -gamma*B term": (red[f"tau{a}{b}.G"], -pre * hx["g"] * B),
            f"nu{a}{a} (A12) like-collision term": (red[f"nu{a}{a}.self"], nu_self),
            f"nu{a}{a} (A12) unlike-collision term": (red[f"nu{a}{a}.cross"], cl["nu11"] - nu_self),
            f"nu{a}{b} (A13)": (red[f"nu{a}{b}"], cl["nu12"]),
            f"lambda{a}{a} (A25) like-collision term": (red[f"lambda{a}{a}.self"], lam_self),
            f"lambda{a}{a} (A25) unlike-collision term": (red[f"lambda{a}{a}.cross"], cl["l11"] - lam_self),
            f"lambda{a}{b} (A26)": (red[f"lambda{a}{b}"], cl["l12"]),
        }
        for nm, (x, y) in pieces.items():
            out[nm] = rel(x, y)
    for nm in ("D_star", "Dp_star", "Dprime_star"):
        out[nm + " (2.9)-(2.11)"] = rel(red[nm], ref[nm])
    out["dzeta*/dx1"] = rel(red["dzeta_star"], ref["dzeta_dx1"])
    # Lambda (A3), entry by entry
    L, Lr = red["Lam"], ref["Lam"]
    scale = max(abs(Lr[r, c]) for r in range(6) for c in range(6))
    out["Lambda (A3), worst entry"] = max(float(abs(L[r, c] - Lr[r, c]) / scale) for r in range(6) for c in range(6))
    # Y (A5)-(A9), split into source, tau-coupling and zeta-coupling parts
    x1, x2 = m.x1, m.x2
    g1, g2 = hs["g1"], hs["g2"]
    dv = S.derivatives(m)
    z = hs["z"]
    Dsv = (ref["D_star"], ref["Dp_star"], ref["Dprime_star"])
    sgn = (1, -1)
    src_ref = [-dv["g1"] / g1 ** 2, -dv["g2"] / g2 ** 2, 0, 0, -1 / g1, -1 / g2]
    tau = (col["1"]["tau12"], col["2"]["tau12"])
    kk = (x1 * g1 ** 2, x2 * g2 ** 2)
    tau_ref, zeta_ref = [], []
    for G in range(3):
        for k in (0, 1):
            tau_ref.append(sgn[k] * Dsv[G] * tau[k])
            zeta_ref.append(-sgn[k] * Dsv[G] * z / kk[k])
    scale = max(abs(v) for v in ref["Y"])
    out["Y (A5)-(A9): source terms"] = max(float(abs(a - b) / scale) for a, b in zip(red["Y_src"], src_ref))
    out["Y (A5)-(A9): tau_ij D* terms"] = max(float(abs(a - b) / scale) for a, b in zip(red["Y_tau"], tau_ref))
    out["Y (A5)-(A9): -zeta*/(x_i gamma_i^2) D* terms"] = max(
        float(abs(a - b) / scale) for a, b in zip(red["Y_zeta"], zeta_ref))
    out["Y (A5)-(A9): total"] = max(float(abs(a - b) / scale) for a, b in zip(red["Y"], ref["Y"]))
    scale = max(abs(v) for v in ref["X"])
    out["X = (d_i'', l_i, lambda_i)"] = max(float(abs(a - b) / scale) for a, b in zip(red["X"], ref["X"]))
    for k in COEFFS:
        out[k] = rel(sol[k], ref[k])
    return out


def scaling_check(mix: Mixture, sol=None, factor=2) -> dict:
    """Consistency of the assumed (T∂_T + p∂_p) exponents: re-solve at T → λT (n fixed,
    i.e. p → λp) and n → λn (T fixed) and return the measured exponents of the flux
    moments (T-exponent at fixed n = the eigenvalue of T∂_T + p∂_p; n-exponent = −(the
    p-exponent at fixed T))."""
    sol = mix.solve() if sol is None else sol
    lam = mp.mpf(factor)
    kw = dict(mu=mix.mu, omega=mix.omega, x1=mix.x1, a11=mix.a11, a22=mix.a22, a12=mix.a12, dim=mix.dim,
              m2=mix.m2, sigma2=mix.sigma2, cumulants=mix.cumulants)
    solT = Mixture(n=mix.n, T=mix.T * lam, **kw).solve()
    solN = Mixture(n=mix.n * lam, T=mix.T, **kw).solve()
    out = {}
    # flux coefficient of each gradient: (j: -m1m2n/rho D, -rho/p Dp, -rho/T D'; q: T^2 D'', L, lambda)
    def fluxes(s_, n, T):
        p = n * T
        rho = s_["rho"]
        return {"j/grad x1": mix.m1 * mix.m2 * n / rho * s_["D"], "j/grad p": rho / p * s_["Dp"],
                "j/grad T": rho / T * s_["Dprime"], "q/grad x1": T ** 2 * s_["Dpp"], "q/grad p": s_["L"],
                "q/grad T": s_["lambda"], "eta": s_["eta"]}
    f0 = fluxes(sol, mix.n, mix.T)
    fT = fluxes(solT, mix.n, mix.T * lam)
    fN = fluxes(solN, mix.n * lam, mix.T)
    for k in f0:
        out[k] = (float(mp.log(fT[k] / f0[k]) / mp.log(lam)), float(mp.log(fN[k] / f0[k]) / mp.log(lam)))
    return out


#: exponents assumed in solve(): (T-exponent at fixed n, n-exponent at fixed T)
ASSUMED_SCALING = {"j/grad x1": (0.5, 0.0), "j/grad p": (-0.5, -1.0), "j/grad T": (-0.5, 0.0),
                   "q/grad x1": (1.5, 0.0), "q/grad p": (0.5, -1.0), "q/grad T": (0.5, 0.0), "eta": (0.5, 0.0)}


# ---------------------------------------------------------------------------------------
def random_mixtures(npts, seed, dim, cumulants, wide=False):
    import random

    rng = random.Random(seed)
    out = []
    for _ in range(npts):
        if wide:
            prm = dict(mu=10 ** rng.uniform(-1.3, 1.3), omega=10 ** rng.uniform(-0.5, 0.5), x1=rng.uniform(0.02, 0.98),
                       a11=rng.uniform(0.2, 1), a22=rng.uniform(0.2, 1), a12=rng.uniform(0.2, 1))
        else:
            prm = dict(mu=rng.uniform(0.25, 5), omega=rng.uniform(0.5, 2), x1=rng.uniform(0.1, 0.9),
                       a11=rng.uniform(0.5, 1), a22=rng.uniform(0.5, 1), a12=rng.uniform(0.5, 1))
        out.append(Mixture(dim=dim, m2=rng.uniform(0.5, 2), sigma2=rng.uniform(0.5, 2),
                           n=rng.uniform(0.5, 2), T=rng.uniform(0.5, 2), cumulants=cumulants, **prm))
    return out


def main(argv=None) -> int:
    import argparse

    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--points", type=int, default=6, help="random mixtures per (d, cumulants) case")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--wide", action="store_true", help="mu in [0.05, 20], alpha in [0.2, 1], x1 in [0.02, 0.98]")
    args = ap.parse_args(argv)
    worst = {}

    def acc(tag, dct):
        for k, v in dct.items():
            if isinstance(v, str):
                continue
            v = tuple(v) if isinstance(v, tuple) else (v,)
            old = worst.get((tag, k), (0.0,) * len(v))
            worst[(tag, k)] = tuple(max(a, b) for a, b in zip(old, v))

    for dim in (2, 3):
        for cum in (True, False):
            tag = f"d={dim}, cumulants {'on' if cum else 'off'}"
            for mix in random_mixtures(args.points, args.seed + 10 * dim + cum, dim, cum, args.wide):
                sol = mix.solve()
                acc("granmix.evaluate vs this derivation, " + tag, compare_granmix(mix, sol))
                acc("granmix.theory.transport assembly fed with this derivation's inputs, " + tag,
                    compare_assembly(mix, sol))
                if cum:
                    g = sol["gamma"] * mp.mpf("1.3")
                    acc(f"collision functions at gamma = 1.3 gamma_HCS, c1 = 0.21, c2 = -0.13, d={dim} "
                        "(c-free part, coefficient of c1, coefficient of c2)",
                        compare_frequencies(mix, g, "0.21", "-0.13"))
                    acc(f"hcs.cumulants_for_gamma at gamma = 1.3 gamma_HCS, d={dim}", compare_cumulants(mix, g))
                if dim == 3 and not cum:
                    acc("GMD06 Appendix A (c = 0, d = 3), term by term", compare_gmd06(mix, sol))
    last = None
    for (tag, k), v in worst.items():
        if tag != last:
            print(f"\n[{tag}]  max relative deviation")
            last = tag
        print(f"  {k:46s} " + "  ".join(f"{x:.1e}" for x in v))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
