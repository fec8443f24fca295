"""granmix: kinetic theory of dilute granular binary mixtures.

Two species of smooth inelastic hard spheres (or disks) described by the inelastic
Boltzmann equation, solved by the Chapman–Enskog method in Sonine approximations
(Garzó & Dufty 2002; Garzó, Montanero & Dufty 2006).

The main entry point is :func:`granmix.evaluate`; the physics is organised as

``theory`` (``parameters`` → ``hcs``: temperature ratio, cooling rate, cumulants →
``collision``: collision integrals → ``transport``: Navier–Stokes coefficients; ``kernel``:
the compiled batch driver) → ``analyses`` (``onsager``, ``stability``) → ``api`` →
``figures``, ``cli`` (presentation).
"""

from . import kernel, models, status
from .api import INPUT_NAMES, OUTPUT_NAMES, evaluate, fluxes, onsager_coefficients, point
from .inputs import State
from .models import MODELS, Approximation

__all__ = ["evaluate", "point", "fluxes", "onsager_coefficients", "State", "Approximation", "MODELS", "models",
           "INPUT_NAMES", "OUTPUT_NAMES", "status", "kernel", "__version__"]
__version__ = "0.1.0"
