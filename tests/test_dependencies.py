"""What granmix needs at run time is declared as a run-time dependency.

The suite runs with the ``test`` extra installed, so a package that only the extra brings in
(scipy, for example) is always importable here, and a run-time need of it would not show: a
plain ``pip install granmix`` would fail where every test passes.  The one such need that does
not appear as an import is numba's: linear algebra in compiled code (``np.dot``, ``@``,
``np.linalg``) is lowered to calls of scipy's BLAS/LAPACK (``numba.np.linalg.ensure_blas``),
so compiling it fails without scipy.
"""

import ast
import re
import subprocess
import sys
import textwrap
from importlib.metadata import requires
from pathlib import Path

import pytest

import granmix

ROOT = Path(granmix.__file__).parent
_JIT_DECORATORS = ("njit", "jit", "jitable", "stage", "register_jitable", "vectorize", "guvectorize")
_BLAS_CALLS = {"dot", "vdot", "matmul"}


def _runtime_requirements() -> set[str]:
    """Names of granmix's requirements without an ``extra == ...`` marker."""
    names = set()
    for req in requires("granmix") or []:
        if "extra ==" in req.replace("extra==", "extra =="):
            continue
        names.add(re.match(r"[A-Za-z0-9_.\-]+", req).group(0).lower())
    return names


def _decorator_names(fn: ast.FunctionDef):
    for dec in fn.decorator_list:
        node = dec.func if isinstance(dec, ast.Call) else dec
        yield node.attr if isinstance(node, ast.Attribute) else getattr(node, "id", "")


def _uses_linear_algebra(fn: ast.FunctionDef) -> bool:
    for node in ast.walk(fn):
        if isinstance(node, ast.BinOp) and isinstance(node.op, ast.MatMult):
            return True
        if isinstance(node, ast.Attribute):
            if node.attr in _BLAS_CALLS and isinstance(node.value, ast.Name) and node.value.id in ("np", "numpy"):
                return True
            if node.attr == "linalg" and isinstance(node.value, ast.Name) and node.value.id in ("np", "numpy"):
                return True
    return False


def compiled_linear_algebra() -> list[str]:
    """``module:function`` of every numba-compiled function of granmix that uses linear algebra."""
    found = []
    for path in sorted(ROOT.rglob("*.py")):
        tree = ast.parse(path.read_text())
        for fn in ast.walk(tree):
            if isinstance(fn, ast.FunctionDef) and any(d in _JIT_DECORATORS for d in _decorator_names(fn)):
                if _uses_linear_algebra(fn):
                    found.append(f"{path.relative_to(ROOT.parent).with_suffix('')}:{fn.name}")
    return found


def test_compiled_linear_algebra_makes_scipy_a_runtime_dependency():
    """If a compiled function uses np.dot, @ or np.linalg (the Sonine solver's quadrature does:
    ``perp_tables``, ``pair_transport_quadrature``), scipy must be a run-time requirement."""
    users = compiled_linear_algebra()
    if users:
        assert "scipy" in _runtime_requirements(), (
            f"numba needs scipy to compile linear algebra, used in {users}; "
            "declare scipy in [project].dependencies")


def test_the_scan_sees_the_sonine_quadrature():
    """The scan above finds what it is meant to find (it could otherwise pass vacuously)."""
    users = compiled_linear_algebra()
    assert "granmix/theory/sonine/integrals:pair_transport_quadrature" in users
    assert "granmix/theory/sonine/integrals:perp_tables" in users


def test_numba_linear_algebra_needs_scipy():
    """The premise, on the installed numba: with scipy unimportable, compiling np.dot fails."""
    code = textwrap.dedent("""
        import sys

        class _NoScipy:
            def find_spec(self, name, path=None, target=None):
                if name == "scipy" or name.startswith("scipy."):
                    raise ImportError("scipy blocked for this test")

        sys.meta_path.insert(0, _NoScipy())
        import numba
        import numpy as np

        @numba.njit(cache=False)
        def f(a, b):
            return np.dot(a, b)

        try:
            f(np.ones((3, 3)), np.ones((3, 3)))
        except ImportError as e:
            print("ImportError:", e)
        else:
            print("compiled")
    """)
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=300)
    assert out.returncode == 0, out.stderr
    if "compiled" in out.stdout:
        pytest.skip("this numba compiles np.dot without scipy: scipy may no longer be needed at run time")
    assert "ImportError" in out.stdout and "scipy" in out.stdout, out.stdout
