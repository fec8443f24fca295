"""Sonine (generalised Laguerre) polynomials and moment relations of the HCS.

The HCS velocity distribution of species i is expanded as

    f_i = f_M,i [1 + a_2 S^(2)(x) + a_3 S^(3)(x) + ...],   x = m_i V^2/(2 T_i),

with S^(k)(x) = L_k^(d/2-1)(x) (the convention of GMD06 (2.25) and docs/theory.md:
S^(2)(x) = x^2/2 - (d+2)x/2 + d(d+2)/8).  Maxwellian moments are
<x^p>_M = Gamma(d/2 + p)/Gamma(d/2) and, for p >= k,

    <x^p S^(k)>_M = (-1)^k C(p, k) <x^p>_M                                    (1)

(orthogonality of L_k to polynomials of degree < k and its leading coefficient
(-1)^k/k!).  Hence, exactly for any distribution of this form,

    <x^2> = <x^2>_M (1 + a_2),     <x^3> = <x^3>_M (1 + 3 a_2 - a_3),           (2)

i.e. c = 2 a_2 with <V^4> = d(d+2)(T/m)^2 (1 + c/2), and
a_3 = 1 + 3 a_2 - <V^6>/<V^6>_M with <V^6>_M = d(d+2)(d+4)(T_i/m_i)^3.

NumPy only (no SciPy at run time).

References
----------
N. V. Brilliantov and T. Pöschel, Kinetic Theory of Granular Gases (OUP, 2004), ch. 7;
V. Garzó, J. M. Montanero and J. W. Dufty, Phys. Fluids 18, 083305 (2006), Eq. (2.25).
"""

from __future__ import annotations

import math

import numpy as np

__all__ = ["sonine_coefficients", "sonine_values", "maxwell_moment", "a2_from_moments",
           "a3_from_moments", "sonine_expectations", "shape_basis"]


def maxwell_moment(p: int, d: int) -> float:
    """<x^p> of the Maxwellian, x = m V^2/(2T): Gamma(d/2 + p)/Gamma(d/2)."""
    return math.exp(math.lgamma(d / 2 + p) - math.lgamma(d / 2))


def sonine_coefficients(k: int, d: int) -> np.ndarray:
    """Power-series coefficients (c_0, ..., c_k) of S^(k)(x) = L_k^(d/2-1)(x).

    L_k^(a)(x) = sum_j (-1)^j Gamma(k+a+1)/(Gamma(k-j+1) Gamma(a+j+1)) x^j/j!.
    """
    a = d / 2 - 1
    return np.array([(-1) ** j * math.exp(math.lgamma(k + a + 1) - math.lgamma(k - j + 1)
                                          - math.lgamma(a + j + 1) - math.lgamma(j + 1))
                     for j in range(k + 1)])


def sonine_values(k: int, d: int, x) -> np.ndarray:
    """S^(k)(x) evaluated at x (array)."""
    c = sonine_coefficients(k, d)
    return np.polynomial.polynomial.polyval(np.asarray(x, dtype=float), c)


def sonine_expectations(moments, d: int, kmax: int) -> tuple[np.ndarray, np.ndarray]:
    """From the moments ``moments[p] = <x^p>`` (p = 0..2 kmax, moments[0] = 1) return
    (mean, gram): mean[k] = <S^(k)>, gram[j, k] = <S^(j) S^(k)> for j, k = 0..kmax."""
    mom = np.asarray(moments, dtype=float)
    if mom.shape[0] < 2 * kmax + 1:
        raise ValueError("need moments up to order 2*kmax")
    coeffs = [sonine_coefficients(k, d) for k in range(kmax + 1)]
    mean = np.array([np.dot(c, mom[:c.size]) for c in coeffs])
    gram = np.empty((kmax + 1, kmax + 1))
    for j in range(kmax + 1):
        for k in range(kmax + 1):
            prod = np.polynomial.polynomial.polymul(coeffs[j], coeffs[k])
            gram[j, k] = np.dot(prod, mom[:prod.size])
    return mean, gram


def a2_from_moments(x2_mean, d: int):
    """a_2 = <x^2>/<x^2>_M - 1 (Eq. (2) of the module docstring)."""
    return np.asarray(x2_mean) / maxwell_moment(2, d) - 1.0


def a3_from_moments(x2_mean, x3_mean, d: int):
    """a_3 = 1 + 3 a_2 - <x^3>/<x^3>_M (Eq. (2) of the module docstring)."""
    a2 = a2_from_moments(x2_mean, d)
    return 1.0 + 3.0 * a2 - np.asarray(x3_mean) / maxwell_moment(3, d)


def shape_basis(k: int, d: int, x) -> np.ndarray:
    """Bounded basis function B_k(x) = S^(k)(x) exp(-x/4) (x = C^2), used to represent
    the composition derivative of the HCS shape; the damping keeps the reweighting
    c_a B_k(C^2) of a particle sample bounded (the polynomials alone grow like C^(2k)
    and cannot be realised as a reweighting)."""
    x = np.asarray(x, dtype=float)
    return sonine_values(k, d, x) * np.exp(-0.25 * x)
