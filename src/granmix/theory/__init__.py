"""The kinetic theory itself (GMD06 closed forms) and its compiled batch kernel.

``parameters`` (mass and size factors) → ``hcs`` (temperature ratio, cooling rate,
cumulants) → ``collision`` (collision integrals) → ``transport`` (Navier–Stokes
coefficients); ``kernel`` is the compiled batch driver (numba).
"""
