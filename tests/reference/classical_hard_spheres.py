"""Classical Chapman–Enskog values for ELASTIC hard spheres (d = 3), order by order, for testing
granmix's Sonine-order-N solver (issue 8).

Every constant is labelled:

* *reference (literature)*: a published value; the citation says where it comes from and whether it
  was verified here;
* *reference (computed here)*: derived in this repository, independently of granmix, with the
  method named; such values were cross-checked against an independent code where stated.

Notation: [X]_m is Chapman & Cowling's m-th approximation [CC70]: the Sonine (Galerkin) solution
with the polynomials S^(p), p = 0 … m−1, for D and eta, and p = 1 … m (the heat polynomials; p = 0
is fixed by momentum conservation) for the thermal conductivity lambda and thermal diffusion.  In
KineticGas's numbering (tests/reference/kineticgas.py) [D]_m, [eta]_m are its N = m and [lambda]_m,
[k_T]_m its N = m + 1.

References
----------
[CC70] S. Chapman & T. G. Cowling, The Mathematical Theory of Non-uniform Gases, 3rd ed., Cambridge
       University Press (1970).
[PA57] C. L. Pekeris & Z. Alterman, "Solution of the Boltzmann–Hilbert integral equation II. The
       coefficients of viscosity and heat conduction", Proc. Natl. Acad. Sci. USA 43, 998 (1957).
"""
from __future__ import annotations

from fractions import Fraction

# ------------------------------------------------------------------------------------------------
# One-component gas: exact successive approximations, reference (computed here).
# Method: tools/derive/elastic_sonine.py — exact rational Galerkin matrices of the linearized
# (resp. Lorentz, for self-diffusion) elastic hard-sphere operator from the sympy collision engine,
# trial space v^{2p} x (vector | traceless tensor), m-th approximation s^T Λ^{-1} s, ratio to m = 1.
# Cross-check: KineticGas (pykingas 2.0.0) one-component rows of kineticgas_hard_spheres.csv agree
# to ~1e-12 for every m it computes reliably (m <= 6 for D, m <= 5 for eta and lambda); m = 7 is
# beyond KineticGas (python tools/derive/elastic_sonine.py --mmax 7: ~15 CPU minutes).
# ------------------------------------------------------------------------------------------------
#: [D]_m/[D]_1, self-diffusion (mechanically identical tracer)
SELF_DIFFUSION_RATIOS_3D = {
    1: Fraction(1),
    2: Fraction(59, 58),
    3: Fraction(237697, 233336),
    4: Fraction(6653573409, 6530155888),
    5: Fraction(12225695436717405, 11998439772681088),
    6: Fraction(7105350242941186617183, 6973207724393002778368),
    7: Fraction(11809860195892861646102435052891, 11590195620411934509411591652352),
}
#: [eta]_m/[eta]_1, shear viscosity
VISCOSITY_RATIOS_3D = {
    1: Fraction(1),
    2: Fraction(205, 202),
    3: Fraction(1178769, 1160344),
    4: Fraction(56934489009, 56037556432),
    5: Fraction(639165671950185757, 629082924175443840),
    6: Fraction(23614270288651079628219833, 23241652624351994320535296),
    7: Fraction(14265357263938685640579983622722257, 14040243423616189983963643960540160),
}
#: [lambda]_m/[lambda]_1, thermal conductivity
CONDUCTIVITY_RATIOS_3D = {
    1: Fraction(1),
    2: Fraction(45, 44),
    3: Fraction(60989, 59512),
    4: Fraction(214747659, 209482432),
    5: Fraction(297319022628459, 290011520447872),
    6: Fraction(910415015606505287109, 888025880354756521472),
    7: Fraction(48173748505592087145532337001, 46988862148827932605177515008),
}

#: The classical second approximations, reference (literature): [eta]_2 = (1 + 3/202)[eta]_1 and
#: [lambda]_2 = (1 + 1/44)[lambda]_1 for rigid elastic spheres, as quoted by the granmix issue and
#: customarily attributed to Chapman & Cowling [CC70] (rigid-sphere discussion of Ch. 10); the
#: equation number was NOT verified here (the book was not available).  Both agree exactly with
#: the rationals computed above (205/202 and 45/44), as does [D]_2 = (1 + 1/58)[D]_1.
ETA_SECOND_OVER_FIRST = Fraction(205, 202)
LAMBDA_SECOND_OVER_FIRST = Fraction(45, 44)
SELF_DIFFUSION_SECOND_OVER_FIRST = Fraction(59, 58)

#: Converged ratios (m → ∞), reference (literature): eta/[eta]_1 = 1.016034 and
#: lambda/[lambda]_1 = 1.025218 for rigid spheres are Pekeris & Alterman's values [PA57] as quoted
#: in granmix issue 8 and widely in the granular literature; the paper itself could not be
#: consulted here.  D/[D]_1 -> 1.01896 is the issue's value; its source was not identified here.
#: Consistency (computed here): the exact m = 7 values above are 1.0160335, 1.0252163, 1.0189526,
#: still rising, with increment ratios 0.25–0.27 per order (slowly growing); Aitken extrapolation of
#: m = 5, 6, 7 (CONVERGED_EXTRAPOLATED) gives 1.0160339, 1.0252178, 1.0189536: eta and lambda agree
#: with [PA57] to 1e-6 (1e-7 for eta).  For self-diffusion the extrapolation gives 1.018954 ± 1e-6,
#: i.e. the issue's "1.01896" is that value rounded up in the fifth decimal, not six exact digits.
ETA_CONVERGED_RATIO = 1.016034
LAMBDA_CONVERGED_RATIO = 1.025218
SELF_DIFFUSION_CONVERGED_RATIO_ISSUE = 1.01896


def geometric_extrapolation(ratios: dict) -> float:
    """Aitken Δ² extrapolation of the last three exact approximations (computed here)."""
    m = max(ratios)
    a, b, c = (float(ratios[k]) for k in (m - 2, m - 1, m))
    return c - (c - b) ** 2 / ((c - b) - (b - a))


#: reference (computed here): Aitken extrapolations of the m = 5, 6, 7 rationals above
CONVERGED_EXTRAPOLATED = {
    "self_diffusion": geometric_extrapolation(SELF_DIFFUSION_RATIOS_3D),
    "viscosity": geometric_extrapolation(VISCOSITY_RATIOS_3D),
    "conductivity": geometric_extrapolation(CONDUCTIVITY_RATIOS_3D),
}

# ------------------------------------------------------------------------------------------------
# Lorentz (tracer) limit x1 -> 0 of the binary diffusion coefficient, reference (computed here).
# Method: tools/derive/tracer_sonine.py (elastic_lorentz_ratio): second Sonine approximation of the
# Lorentz–Boltzmann operator with trial functions f_M V (a0 + a1 S), exact in the mass ratio.
# Cross-check: KineticGas [D12]_2/[D12]_1 at x1 = 1e-6, 2e-6 extrapolated to x1 = 0 (10 mixtures,
# size ratios 1 and 2: the ratio does not depend on the sizes) agrees to ~1e-11.
# ------------------------------------------------------------------------------------------------


def lorentz_diffusion_second_over_first(mass_ratio):
    """[D12]_2/[D12]_1 for a hard-sphere tracer (x1 -> 0) of mass ratio mu = m1/m2 in an elastic
    hard-sphere gas:  (30 mu² + 16 mu + 13) / (2 (15 mu² + 8 mu + 6)) = 1/(1 − 1/(30mu² + 16mu + 13)).

    Limits: mu = 1 gives 59/58 (self-diffusion); mu -> infinity gives 1 (Rayleigh/Brownian limit:
    the first approximation is exact); mu -> 0 gives 13/12 (Lorentz gas proper, where the exact
    value is 32/(9 pi) = 1.1318 times the first approximation — the Sonine expansion converges
    slowly there)."""
    mu = mass_ratio
    return (30 * mu**2 + 16 * mu + 13) / (2 * (15 * mu**2 + 8 * mu + 6))


# ------------------------------------------------------------------------------------------------
# Isotopic thermal diffusion (m1 -> m2, sigma1 = sigma2): alpha_T = k_T/(x1 x2) ≈ A_m (m1−m2)/(m1+m2)
# ------------------------------------------------------------------------------------------------
#: First approximation, reference (literature, as quoted in the brief of this work): for rigid
#: spheres [k_T]_1 = (105/118) x1 x2 (m1 − m2)/(m1 + m2), i.e. A_1 = 105/118, the classical
#: Chapman–Cowling isotopic result (equation number not verified here).  Verified here: KineticGas
#: N = 2 (= CC's first approximation of k_T, whose D12 part is [D12]_2) gives alpha_T/delta =
#: 0.889830507 at delta = 5e-5 and 0.889830359 at delta = 5e-4; extrapolated in delta² this is
#: 0.8898305085 = 105/118 to 1e-10.  (Note: D'(N = 2)/D(N = 1), i.e. [D_T]_1/[D12]_1, would give
#: 105/118 × 59/58 instead.)
ISOTOPIC_ALPHA_T_FIRST = 105.0 / 118.0

#: A_m for m = 1 … 5, reference (computed here): KineticGas N = m + 1 at mass ratios 1.001 and
#: 1.0001 (x1 = 0.5), extrapolated to delta -> 0 in delta² (alpha_T/delta is even in delta).
ISOTOPIC_ALPHA_T_BY_ORDER = {1: 0.8898305085, 2: 0.9438419883, 3: 0.9516900980, 4: 0.9532895560,
                             5: 0.9536864610}
