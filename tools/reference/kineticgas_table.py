"""Reference table: KineticGas (pykingas 2.0.0) Chapman–Enskog coefficients of ELASTIC hard-sphere
binary mixtures, order by order, converted to granmix's definitions and units.

This script is a *reference generator*, not part of granmix.  It needs pykingas, whose wheel pins
an old NumPy, so it runs in a SEPARATE virtual environment (never the project's):

    python3 -m venv ../kgvenv && ../kgvenv/bin/pip install pykingas==2.0.0
    ../kgvenv/bin/python tools/reference/kineticgas_table.py --out tests/reference/kineticgas_hard_spheres.csv

(from the repository root; any location outside the repository for the venv; it needs only pykingas
and its own dependencies, not granmix; about 1 minute on one core).

What KineticGas computes
------------------------
KineticGas (Jervell & Wilhelmsen; Chapman–Enskog solutions to arbitrary order after Thompson,
Tipton & Loyalka, Physica A 382 (2007) / Eur. J. Mech. B 28 (2009)) expands the vector response
functions of every species in the Sonine polynomials S^(p)_{3/2}(m_i V²/2kT), p = 0 … N−1, and the
tensor (viscosity) response in S^(p)_{5/2}, p = 0 … N−1, solving the Galerkin (bracket-integral)
equations with the momentum constraint.  Its order argument ``N`` is therefore the NUMBER OF SONINE
POLYNOMIALS PER SPECIES, shared by the diffusion (d_ij^(p)) and thermal (a_i^(p)) expansions.  In
Chapman & Cowling's numbering of "m-th approximations" [CC70, Secs. 9.3, 9.8]:

    D12, D_p, D'' , L   at KineticGas N  =  [ . ]_m with m = N        ([D12]_1 at N = 1)
    eta                 at KineticGas N  =  [eta]_m with m = N        ([eta]_1 at N = 1)
    lambda (kappa), D' (thermal diffusion) at N = [ . ]_m with m = N − 1:
                        the p = 0 term of the thermal expansion is fixed by the mass constraint,
                        so N = 1 has NO heat polynomial: kappa = 0, D' = 0 exactly (KineticGas's own
                        thermal_conductivity raises IndexError at N = 1; thermal_diffusion_* return
                        NaN with a warning); N = 2 is CC's first approximation [lambda]_1, [D_T]_1.
    k_T, alpha_T (zero-flux Soret ratios) at N = D'(N)/D(N), i.e. CC [D_T]_{N−1} over [D12]_N: the
                        consistent Galerkin solution with N polynomials for the whole vector function.

Conversion to granmix (docs/theory.md §1, §3, §7; README "Outputs"), k_B = 1, barycentric frame
-------------------------------------------------------------------------------------------
With E_ij = delta_ij (exact dilute ideal-gas value, see the patches below), the KineticGas
solution gives, for the particle flux of species i relative to the mass-average velocity
(J_i = n_i(u_i − u), j_i = m_i J_i) and the heat flux q = Σ_i ∫ (m_i V²/2) V f_i,

    J_i = (x_i/2) [ a_i^(0) ∇ln T − Σ_k d_ik^(0) F_k ],          F_k = ∇n_k/n + x_k ∇ln T
                                                                      = ∇x_k + x_k ∇ln p,
    q   = (5/2) T Σ_i J_i − (5 T/4) Σ_i x_i [ a_i^(1) ∇ln T − Σ_k d_ik^(1) F_k ],

which is KineticGas's own reading: interdiffusion_general  D_ij = x_i d_ij^(0)/(2n) (J = −Σ D_ij ∇n_j),
thermal_diffusion_coeff D_T,i = (x_i/2)(a_i^(0) − Σ_j d_ij^(0) x_j) (J = D_T ∇ln T − Σ D_ij ∇n_j),
thermal_conductivity = (5/4) Σ x_i (a_i^(1) − Σ_k d_ik^(1) dth_k) with Σ_k d_ik^(0) dth_k = a_i^(0)
(the zero-mass-flux heat flow).  Writing granmix's constitutive relations
    j_1 = −(m1 m2 n/ρ) D ∇x1 − (ρ/p) Dp ∇p − (ρ/T) D' ∇T,
    q   = −T² D'' ∇x1 − L ∇p − λ ∇T,
    J_q = q − (5/2) T Σ_i j_i/m_i = −κ ∇T + (ρ p/(m1 m2 n²)) κ_T j_1 − L_p ∇p,
and reading off coefficients (∇x2 = −∇x1, F_k = ∇x_k at ∇p = ∇T = 0, F_k = x_k ∇ln p at
∇x = ∇T = 0, F_k = 0 at ∇x = ∇p = 0):

    D   = ρ x1 (d_11^(0) − d_12^(0)) / (2 m2 n)
    Dp  = m1 x1 Σ_k x_k d_1k^(0) / (2 ρ)
    D'  = −m1 x1 a_1^(0) / (2 ρ)
    D'' = (5/(4T)) Σ_i x_i [ (d_i1^(0) − d_i2^(0)) − (d_i1^(1) − d_i2^(1)) ]
    L   = (5T/(4p)) Σ_i x_i Σ_k x_k (d_ik^(0) − d_ik^(1))
    λ   = (5/4) Σ_i x_i (a_i^(1) − a_i^(0))           (coefficient of ∇T at ∇x1 = ∇p = 0, q with
                                                       the enthalpy flux (5/2)T Σ J_i included)
    κ   = KineticGas thermal_conductivity              (∇T coefficient of J_q at j = 0, ∇p = 0)
    κ_T = −(5T/2)(m2 n²/(ρ p x1)) Σ_i x_i (d_i1^(1) − d_i2^(1)) / (d_11^(0) − d_12^(0))
                                                       (Dufour coefficient, from the heat flux)
    L_p = 0 (elastic; not stored)
    k_T = ρ² D'/(m1 m2 n D),   alpha_T = k_T/(x1 x2)  (zero-flux Soret: ∇x1 = −k_T ∇ln T at
                                                       j1 = 0, ∇p = 0; alpha_T = KineticGas
                                                       thermal_diffusion_factor[0, 1])

A positive k_T (alpha_T) drives species 1 to the cold side.  In the elastic limit Onsager's relation
reads κ_T = alpha_T, and λ = κ + A (ρ/T) D', T² D'' = A (m1 m2 n/ρ) D, L = A (ρ/p) Dp with
A = (ρ p/(m1 m2 n²)) κ_T + (5/2) T (1/m1 − 1/m2); KineticGas's Galerkin solution (same basis for
the thermal and diffusive responses, symmetric brackets) satisfies them at every N, and the script
checks them (and every public KineticGas function against the formulas above) to 1e-9 before
writing.

Units: granmix's m2 = sigma2 = n = T = 1, k_B = 1.  SI values are divided by
    D, λ, κ: sqrt(kT/m2)/sigma2²  (λ, κ after division by k_B)      η: sqrt(m2 kT)/sigma2²
    Dp, D', L: sqrt(kT/m2)/(n sigma2²)      D'': 1/(sqrt(m2 kT) sigma2²)      κ_T, k_T, alpha_T: 1
(d = 3).  The script evaluates a second, unrelated SI state (other T, m2, sigma2, n) and checks the
reduced values are the same (1e-12): the conversion is unit-independent.

Patches applied to pykingas 2.0.0 (all documented, none changes the physics)
---------------------------------------------------------------------------
1. Boltzmann constant: the C++ core uses 1.38064852e-23 (CODATA 2014), the Python wrapper
   scipy's 1.380649e-23 (SI 2019); mixing them makes e.g. D wrong by 1.7e-7 relative.  The wrapper's
   module constants are set to the C++ value and the same value is used for the unit conversion.
   (The C++ PI = 3.14159265359 differs from pi by 7e-14 relative: left as is.)
2. get_Eij -> identity: the exact value of (n_i/kT) ∂mu_i/∂n_j for a dilute ideal gas; HardSphere's
   version is a central finite difference with step 1 % (relative error ~1e-5).
3. compute_cond_vector: the right-hand side of the thermal equations is built in Python as
   l[1] = 4 x1/(5k), l[N+1] = 4 x2/(5k) (binary).  pykingas 2.0.0's C++ get_conductivity_vector loops
   over i < N instead of i < Ncomps and writes past the end of its buffer for N >= 3 (heap corruption,
   "malloc_consolidate(): unaligned fastbin chunk"); upstream fixed it after 2.0.0 (loop over Ncomps).
   The matrix and its row scaling are KineticGas's.
4. The ideal-gas model (is_idealgas=True) at molar volume 1e9 m³/mol (n sigma³ ~ 1e-14): the
   remaining density terms in thermal_diffusion_coeff are far below double precision.

Where KineticGas loses precision
--------------------------------
HardSphere::w_integral computes ``int f = Fac(r + 1).eval()``: (r+1)! overflows a 32-bit int for
r >= 12.  The bracket integrals use r <= 2N − 1 (vector: diffusion, conductivity) and r <= 2N + 1
(viscosity), so vector quantities are exact up to N = 6 and eta up to N = 5; beyond that the numbers
are garbage (not a gradual loss of precision).  This script stores vector quantities for N <= 6 and
eta for N <= 5 (NaN above).  Double-precision cancellation in the Thompson–Tipton–Loyalka sums is
below ~1e-9 relative there (checked against the classical one-component values in
tests/reference/classical_hard_spheres.py).

References
----------
[CC70] S. Chapman & T. G. Cowling, The Mathematical Theory of Non-uniform Gases, 3rd ed. (CUP 1970).
[KG]   V. G. Jervell & Ø. Wilhelmsen, KineticGas (pykingas), https://github.com/thermotools/KineticGas.
"""
from __future__ import annotations

import argparse
import datetime
import math
import sys
import warnings

import numpy as np
import scipy.linalg as lin
from scipy.constants import Avogadro as NA

import pykingas
import pykingas.HardSphere as _hs_module
import pykingas.py_KineticGas as _kg_module

KB = 1.38064852e-23  # the C++ core's BOLTZMANN (global_params.h, pykingas 2.0.0)
_kg_module.Boltzmann = _kg_module.kB = _hs_module.kB = KB

from pykingas.HardSphere import HardSphere  # noqa: E402

NMAX_VECTOR = 6   # (r+1)! with r <= 2N-1 fits an int for N <= 6
NMAX_TENSOR = 5   # r <= 2N+1
VM = 1.0e9        # molar volume, m^3/mol: n sigma^3 ~ 1e-14 (dilute)
PKG_VERSION = "2.0.0"


class DiluteHS(HardSphere):
    """pykingas HardSphere with the three documented patches (module docstring)."""

    def get_Eij(self, Vm, T, x):
        return np.identity(self.ncomps)

    def compute_cond_vector(self, particle_density, T, mole_fracs, N=None):
        key = (T, particle_density, tuple(mole_fracs), N)
        if key in self.computed_a_points:
            return np.array(self.computed_a_points[key])
        L = np.array(self.cpp_kingas.get_conductivity_matrix(particle_density, T, mole_fracs, N))
        L[0] *= max(L.flatten()) / abs(min(L[0, :2]))  # KineticGas's own row scaling
        rhs = np.zeros(2 * N)
        if N > 1:
            rhs[1] = mole_fracs[0] * 4.0 / (5.0 * KB)
            rhs[N + 1] = mole_fracs[1] * 4.0 / (5.0 * KB)
        a = lin.solve(L, rhs)
        self.computed_a_points[key] = tuple(a)
        return a


def solve_state(mu, omega, x1, N, m2_gmol=40.0, sigma2=3.4e-10, T=300.0, Vm=VM):
    """KineticGas at one state and order N; returns granmix-unit values and raw SI outputs."""
    m2 = m2_gmol * 1e-3 / NA
    m1 = mu * m2
    x = [x1, 1.0 - x1]
    x2 = 1.0 - x1
    kg = DiluteHS("AR,AR", mole_weights=[mu * m2_gmol, m2_gmol], sigma=[omega * sigma2, sigma2],
                  is_idealgas=True)
    n = NA / Vm
    rho = n * (x1 * m1 + x2 * m2)
    kT = KB * T
    p = n * kT
    # --- the Galerkin solution vectors ---
    dvec = kg.reshape_diffusion_coeff_vector(kg.compute_diffusion_coeff_vector(n, T, x, N=N))  # d[i][q][k]
    avec = np.array(kg.compute_cond_vector(n, T, x, N=N))   # a[q*2 + i]
    a0 = avec[0:2]
    a1 = avec[2:4] if N > 1 else np.zeros(2)
    d0 = dvec[:, 0, :]
    d1 = dvec[:, 1, :] if N > 1 else np.zeros((2, 2))
    xs = np.array(x)
    # --- granmix definitions (SI, k_B = KB) ---
    D = rho * x1 * (d0[0, 0] - d0[0, 1]) / (2 * m2 * n)
    Dp = m1 * x1 * (d0[0] @ xs) / (2 * rho)
    Dprime = -m1 * x1 * a0[0] / (2 * rho)
    Dpp = 5.0 / (4 * kT) * sum(xs[i] * ((d0[i, 0] - d0[i, 1]) - (d1[i, 0] - d1[i, 1])) for i in range(2))
    L = 5 * kT / (4 * p) * sum(xs[i] * (xs @ (d0[i] - d1[i])) for i in range(2))
    lam = 5.0 / 4.0 * (xs @ (a1 - a0))                     # per k_B: W/(m K) / k_B
    kappa_T = (-(5 * kT / 2) * (m2 * n**2 / (rho * p * x1))
               * sum(xs[i] * (d1[i, 0] - d1[i, 1]) for i in range(2)) / (d0[0, 0] - d0[0, 1]))
    k_T = rho**2 * Dprime / (m1 * m2 * n * D)
    alpha_T = k_T / (x1 * x2)
    # --- KineticGas public API (SI) for cross-checks ---
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        Dcom = kg.interdiffusion(T, Vm, x, N=N, frame_of_reference="CoM", use_independent=False)
        D12_con = kg.interdiffusion(T, Vm, x, N=N)            # CoN, independent: the usual D12 [m^2/s]
        eta = kg.viscosity(T, Vm, x, N=N)
        if N > 1:
            kappa_kg = kg.thermal_conductivity(T, Vm, x, N=N) / KB
            DT = kg.thermal_diffusion_coeff(T, Vm, x, N=N, frame_of_reference="CoM") * NA
            alpha_kg = kg.thermal_diffusion_factor(T, Vm, x, N=N)[0, 1]
        else:
            kappa_kg, DT, alpha_kg = 0.0, np.zeros(2), 0.0
    # each check: (value from one route, value from another, magnitude of the terms involved)
    sD = m1 * n * (x1 * abs(Dcom[0, 0]) + x2 * abs(Dcom[0, 1])) / rho
    checks = {
        "D_api": (rho * (Dcom[0, 0] - Dcom[0, 1]) / m2, D, abs(D)),
        "Dp_api": (m1 * n * (x1 * Dcom[0, 0] + x2 * Dcom[0, 1]) / rho, Dp, sD),
        "D12_CoN": (D12_con * n, D, abs(D)),  # dilute binary: n D12 = D (granmix)
    }
    if N > 1:
        checks["Dprime_api"] = (-(m1 / rho) * (DT[0] + n * (x1 * Dcom[0, 0] + x2 * Dcom[0, 1])), Dprime,
                                (m1 / rho) * abs(DT[0]) + sD)
        checks["alpha_T_api"] = (alpha_kg, alpha_T, max(abs(alpha_T), 1e-3))
    # Onsager (elastic): kappa_T = alpha_T; heat-flux coefficients from kappa, D, Dp, D'
    A1 = rho * p / (m1 * m2 * n**2) * kappa_T
    A2 = 2.5 * kT * (1 / m1 - 1 / m2)
    A = A1 + A2
    sA = abs(A1) + abs(A2) + 2.5 * kT / m2
    if N > 1:
        checks["onsager_kappaT"] = (alpha_T, kappa_T, max(abs(alpha_T), 1e-3))
        checks["onsager_lambda"] = (kappa_kg + A * rho / kT * Dprime, lam, abs(kappa_kg))
        checks["onsager_Dpp"] = (A * m1 * m2 * n / rho * D / kT**2, Dpp, sA * m1 * m2 * n / rho * abs(D) / kT**2)
        checks["onsager_L"] = (A * rho / p * Dp, L, sA * rho / p * sD)
    # --- reduction to granmix units ---
    v = math.sqrt(kT / m2)
    red = {
        "D": D * sigma2**2 / v,
        "Dp": Dp * n * sigma2**2 / v,
        "Dprime": Dprime * n * sigma2**2 / v,
        "Dpp": Dpp * math.sqrt(m2 * kT) * sigma2**2,
        "L": L * n * sigma2**2 / v,
        "lambda": lam * sigma2**2 / v,
        "kappa": kappa_kg * sigma2**2 / v,
        "kappa_T": kappa_T,
        "k_T": k_T,
        "alpha_T": alpha_T,
        "eta": eta * sigma2**2 / math.sqrt(m2 * kT),
    }
    if N == 1:
        # no heat polynomial: exact zeros (KineticGas's public functions do not evaluate N = 1)
        red["kappa"] = 0.0
        red["kappa_T"] = 0.0
    if N > NMAX_TENSOR:
        red["eta"] = float("nan")
    raw = {"kg_D12_m2_s": D12_con, "kg_eta_Pa_s": eta if N <= NMAX_TENSOR else float("nan"),
           "kg_kappa_W_mK": kappa_kg * KB, "kg_alpha_T": alpha_kg}
    return red, raw, checks


#: the mixtures: (set, mu, omega, x1)
def mixtures():
    out = []
    for mu in (0.5, 1.0, 2.0, 4.0):
        out.append(("gmd06", mu, 1.0, 0.2))
    grid_mu = (0.1, 0.25, 0.5, 2.0, 5.0, 10.0)
    grid_om = (1.0, 1.5, 2.0)
    xs = (0.2, 0.5, 0.8)
    k = 0
    for mu in grid_mu:
        for om in grid_om:
            out.append(("survey", mu, om, xs[k % 3]))
            k += 1
    out.append(("survey", 3.0, 1.25, 0.5))
    out.append(("survey", 0.2, 1.75, 0.8))
    out.append(("one_component", 1.0, 1.0, 0.5))
    for mu in (1.01, 0.99, 1.001, 0.999, 1.0001):
        out.append(("isotopic", mu, 1.0, 0.5))
    out.append(("isotopic", 1.01, 1.0, 0.2))
    for mu in (0.5, 1.0, 2.0, 4.0, 10.0):      # two x1 values: linear extrapolation to x1 = 0
        for om in (1.0, 2.0):
            for x1 in (1e-6, 2e-6):
                out.append(("tracer", mu, om, x1))
    return out


COLUMNS = ["set", "mass_ratio", "size_ratio", "x1", "N", "m_D", "m_lambda",
           "D", "Dp", "Dprime", "Dpp", "L", "lambda", "kappa", "kappa_T", "k_T", "alpha_T", "eta",
           "kg_D12_m2_s", "kg_eta_Pa_s", "kg_kappa_W_mK", "kg_alpha_T"]


def header(cmd):
    today = datetime.date.today().isoformat()
    doc = __doc__.split("Conversion to granmix")[1].split("Patches applied")[0]
    lines = [
        "REFERENCE table (not regression): KineticGas / pykingas %s (PyPI wheel), elastic hard spheres, d = 3,"
        % PKG_VERSION,
        "dilute limit, converted to granmix definitions and units (m2 = sigma2 = n = T = k_B = 1).",
        "Generated %s by: %s" % (today, cmd),
        "Script: tools/reference/kineticgas_table.py (run in a separate venv with pykingas==2.0.0;",
        "its docstring has the full derivation of the conversion and the patches applied).",
        "N = KineticGas order = number of Sonine polynomials per species (p = 0..N-1) for the vector",
        "and the tensor functions. m_D = CC order of D, Dp, Dpp, L, eta (= N); m_lambda = CC order of",
        "lambda, kappa, Dprime (= N-1; N = 1 has no heat polynomial: zeros). k_T = rho^2 Dprime/(m1 m2 n D),",
        "alpha_T = k_T/(x1 x2) (zero-flux Soret; > 0: species 1 to the cold side); kappa_T = Dufour",
        "coefficient of J_q (granmix definition), equal to alpha_T by Onsager.  Vector quantities N <= %d,"
        % NMAX_VECTOR,
        "eta N <= %d (NaN above: 32-bit overflow of (r+1)! in KineticGas's HardSphere::w_integral)."
        % NMAX_TENSOR,
        "Columns kg_*: KineticGas public outputs in SI (T = 300 K, m2 = 40 g/mol, sigma2 = 3.4e-10 m,",
        "Vm = 1e9 m^3/mol): interdiffusion (CoN) [m^2/s], viscosity [Pa s], thermal_conductivity [W/(m K)],",
        "thermal_diffusion_factor[0,1].",
        "Conversion summary:",
    ]
    for ln in doc.strip("\n-").splitlines():
        if ln.strip() and not set(ln.strip()) <= set("-"):
            lines.append("  " + ln.rstrip())
    return ["# " + ln for ln in lines]


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", default="tests/reference/kineticgas_hard_spheres.csv")
    ap.add_argument("--tol", type=float, default=1e-9, help="tolerance of the internal checks")
    args = ap.parse_args(argv)
    from importlib.metadata import version
    if version("pykingas") != PKG_VERSION:
        raise SystemExit("this script patches pykingas %s; found %s" % (PKG_VERSION, version("pykingas")))
    cmd = "python tools/reference/kineticgas_table.py --out " + args.out
    rows = []
    worst = {}
    for (tag, mu, om, x1) in mixtures():
        for N in range(1, NMAX_VECTOR + 1):
            red, raw, checks = solve_state(mu, om, x1, N)
            # unit independence: a second, unrelated SI state
            red2, _, _ = solve_state(mu, om, x1, N, m2_gmol=4.0, sigma2=2.2e-10, T=77.0, Vm=3.0e8)
            for k in red:
                a, b = red[k], red2[k]
                if not (math.isnan(a) and math.isnan(b)):
                    checks["units_" + k] = (a, b, max(abs(a), abs(b), 1e-6))  # reduced values are O(0.01-1)
            for name, (a, b, scale) in checks.items():
                if scale == 0.0:
                    continue           # exact zeros (N = 1)
                err = abs(a - b) / scale
                tol = args.tol
                if name in ("onsager_kappaT", "alpha_T_api", "onsager_lambda", "units_alpha_T", "units_kappa_T") and x1 < 1e-3:
                    tol = 1e-4   # alpha_T ~ D'/(x1 D): KineticGas's row scaling limits it at x1 = 1e-6
                if not err <= tol:
                    raise SystemExit("check %s failed at %s mu=%g omega=%g x1=%g N=%d: %r vs %r (rel %.2e)"
                                     % (name, tag, mu, om, x1, N, a, b, err))
                key = name + ("[tracer]" if x1 < 1e-3 else "")
                worst[key] = max(worst.get(key, 0.0), err)
            row = dict(set=tag, mass_ratio=mu, size_ratio=om, x1=x1, N=N, m_D=N, m_lambda=N - 1)
            row.update(red)
            row.update(raw)
            rows.append(row)
        print("%-13s mu=%-6g omega=%-5g x1=%-6g done" % (tag, mu, om, x1), file=sys.stderr)
    with open(args.out, "w") as fh:
        for ln in header(cmd):
            fh.write(ln + "\n")
        fh.write("# internal checks (worst relative deviation over the table): "
                 + ", ".join("%s %.1e" % kv for kv in sorted(worst.items())) + "\n")
        fh.write(",".join(COLUMNS) + "\n")
        for r in rows:
            out = []
            for c in COLUMNS:
                v = r[c]
                out.append(v if isinstance(v, str) else ("%d" % v if c in ("N", "m_D", "m_lambda") else repr(float(v))))
            fh.write(",".join(out) + "\n")
    print("wrote %d rows to %s" % (len(rows), args.out), file=sys.stderr)
    for k, v in sorted(worst.items()):
        print("  %-22s %.2e" % (k, v), file=sys.stderr)


if __name__ == "__main__":
    main()
