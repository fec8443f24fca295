"""Numba plumbing shared by the physics modules.

Every physical quantity in granmix is written once, as a small pure function that uses
only arithmetic and ``numpy`` ufuncs.  Such a function broadcasts over NumPy arrays when
called from Python, and :func:`jitable` registers the *same* source with numba so that
the compiled batch kernel (:mod:`granmix.kernel`) can call it on scalars -- real or
complex (complex arguments are used for exact complex-step derivatives).  There is
therefore one implementation of each formula, not a NumPy copy and a compiled copy.
"""

from __future__ import annotations

from numba.extending import register_jitable

__all__ = ["jitable", "stage"]


def jitable(fn):
    """Register ``fn`` for use inside numba-compiled code; return it unchanged.

    The function must be branch-free arithmetic (no ``if`` on argument values) so that it
    stays valid for NumPy arrays, numba scalars and complex numbers alike.
    """
    return register_jitable(fn)


def stage(fn):
    """Register a kernel stage (scalar control flow allowed); return it unchanged.

    Stages are inlined into their caller when compiled (numba ``inline="always"``), so that
    chaining small stages costs nothing at run time compared to one long function (a stage
    compiled as a separate function returns its whole record, fields the caller never reads
    included, and hides its arithmetic from the optimiser of the caller: the GMD06 chain is
    about 10 % slower that way); from Python they are plain functions.
    """
    return register_jitable(inline="always")(fn)
