"""derive: symbolic (sympy) evaluation of inelastic-Boltzmann collision integrals in
general dimension d, for the Chapman–Enskog theory of dilute granular binary mixtures.

Development tool (not part of the installed ``granmix`` package).  Use with ``tools`` on
``sys.path``::

    import sys; sys.path.insert(0, "tools")
    from derive import integrals as I
    I.cooling_rate("ii")

See README.md.
"""
from . import engine, integrals  # noqa: F401
from .engine import average, Vec, V1, V2, SIG, G, SG, V1P, V2P, K  # noqa: F401

__all__ = ["engine", "integrals", "average", "Vec", "V1", "V2", "SIG", "G", "SG",
           "V1P", "V2P", "K"]
