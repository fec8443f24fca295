"""Classical results for ELASTIC hard spheres, typed independently of granmix.

* Viscosity and thermal conductivity of a binary hard-sphere mixture in the first
  Chapman–Enskog approximation, in the form of Hirschfelder, Curtiss & Bird, *Molecular
  Theory of Gases and Liquids* (1954), Eqs. (8.2-22)–(8.2-25) and (8.2-31)–(8.2-34), with the
  rigid-sphere collision integrals (A* = B* = 1, Omega* = 1).
* The first approximation to the mutual diffusion coefficient, Chapman & Cowling,
  [D12]_1 = 3/(8 n sigma12^2) sqrt(kT (m1+m2)/(2 pi m1 m2)).
* The one-component first approximations eta_0 = (5/16) sqrt(m T/pi)/sigma^2 and
  kappa_0 = (75/64) sqrt(T/(pi m))/sigma^2.
k_B = 1 throughout.
"""

import numpy as np


def eta_pure(m, sigma, T=1.0):
    return 5.0 / 16.0 * np.sqrt(m * T / np.pi) / sigma**2


def kappa_pure(m, sigma, T=1.0):
    return 75.0 / 64.0 * np.sqrt(T / (np.pi * m)) / sigma**2


def _binary(m1, m2, s1, s2, T):
    s12 = 0.5 * (s1 + s2)
    e1, e2 = eta_pure(m1, s1, T), eta_pure(m2, s2, T)
    e12 = 5.0 / 16.0 * np.sqrt(2.0 * m1 * m2 * T / (np.pi * (m1 + m2))) / s12**2
    return e1, e2, e12


def eta_mixture(m1, m2, s1, s2, x1, T=1.0):
    """HCB (8.2-22)-(8.2-25), A* = 1."""
    x2 = 1.0 - x1
    e1, e2, e12 = _binary(m1, m2, s1, s2, T)
    A = 1.0
    X = x1**2 / e1 + 2 * x1 * x2 / e12 + x2**2 / e2
    Y = 0.6 * A * (x1**2 / e1 * (m1 / m2) + 2 * x1 * x2 * (m1 + m2) ** 2 / (4 * m1 * m2) * e12 / (e1 * e2)
                   + x2**2 / e2 * (m2 / m1))
    Z = 0.6 * A * (x1**2 * (m1 / m2) + 2 * x1 * x2 * ((m1 + m2) ** 2 / (4 * m1 * m2) * (e12 / e1 + e12 / e2) - 1)
                   + x2**2 * (m2 / m1))
    return (1 + Z) / (X + Y)


def kappa_mixture(m1, m2, s1, s2, x1, T=1.0):
    """HCB (8.2-31)-(8.2-34), A* = B* = 1 (first approximation, no thermal-diffusion term)."""
    x2 = 1.0 - x1
    e1, e2, e12 = _binary(m1, m2, s1, s2, T)
    l1, l2 = 15.0 / 4.0 / m1 * e1, 15.0 / 4.0 / m2 * e2
    l12 = 15.0 / 4.0 * (m1 + m2) / (2 * m1 * m2) * e12
    A = B = 1.0
    r = (m1 + m2) ** 2 / (4 * m1 * m2)
    U1 = 4 / 15 * A - 1 / 12 * (12 / 5 * B + 1) * m1 / m2 + 0.5 * (m1 - m2) ** 2 / (m1 * m2)
    U2 = 4 / 15 * A - 1 / 12 * (12 / 5 * B + 1) * m2 / m1 + 0.5 * (m2 - m1) ** 2 / (m1 * m2)
    UY = (4 / 15 * A * r * l12**2 / (l1 * l2) - 1 / 12 * (12 / 5 * B + 1)
          - 5 / (32 * A) * (12 / 5 * B - 5) * (m1 - m2) ** 2 / (m1 * m2))
    UZ = 4 / 15 * A * (r * (l12 / l1 + l12 / l2) - 1) - 1 / 12 * (12 / 5 * B + 1)
    X = x1**2 / l1 + 2 * x1 * x2 / l12 + x2**2 / l2
    Y = x1**2 * U1 / l1 + 2 * x1 * x2 * UY / l12 + x2**2 * U2 / l2
    Z = x1**2 * U1 + 2 * x1 * x2 * UZ + x2**2 * U2
    return (1 + Z) / (X + Y)


def diffusion_first(m1, m2, s1, s2, n, T=1.0):
    """Chapman–Cowling [D12]_1."""
    s12 = 0.5 * (s1 + s2)
    return 3.0 / (8.0 * n * s12**2) * np.sqrt(T * (m1 + m2) / (2 * np.pi * m1 * m2))
