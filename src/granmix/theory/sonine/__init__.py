"""Arbitrary-order Sonine solutions of the inelastic Boltzmann equation of the mixture.

* :mod:`.basis` -- Sonine polynomials, norms and the exact Gauss rules;
* :mod:`.integrals` -- collision integrals between Sonine functions of two Maxwellians;
* :mod:`.transport` -- the Chapman–Enskog solution at Sonine order ``N``;
* :mod:`.hcs` -- the homogeneous cooling state with Sonine coefficients up to order ``K + 1``.
"""
