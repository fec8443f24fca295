"""Loader for the KineticGas reference table ``kineticgas_hard_spheres.csv``.

*Reference* values (not regression): Chapman–Enskog coefficients of elastic hard-sphere binary
mixtures computed with KineticGas (pykingas 2.0.0) order by order and converted to granmix's
definitions and units (m2 = sigma2 = n = T = k_B = 1, d = 3).  Provenance, the order conventions
and the conversion are in the CSV's header and in tools/reference/kineticgas_table.py, which
regenerates the file (in a separate venv with pykingas; see that script's docstring).

Order convention (KineticGas ``N`` = number of Sonine polynomials per species, p = 0..N-1):
column ``m_D`` = Chapman–Cowling order of D, Dp, Dpp, L, eta (= N); ``m_lambda`` = CC order of
lambda, kappa, Dprime, kappa_T (= N - 1; N = 1 carries no heat polynomial and stores zeros).
"""
from __future__ import annotations

import csv
from pathlib import Path

import numpy as np

PATH = Path(__file__).resolve().parent / "kineticgas_hard_spheres.csv"
STRING_COLUMNS = ("set",)
INT_COLUMNS = ("N", "m_D", "m_lambda")


def header(path=PATH) -> list[str]:
    """The comment lines (provenance) of the table, without the leading '# '."""
    with open(path) as fh:
        return [ln[2:].rstrip("\n") for ln in fh if ln.startswith("#")]


def load(path=PATH) -> dict[str, np.ndarray]:
    """Columns of the table as numpy arrays (``set`` as strings, orders as ints)."""
    with open(path) as fh:
        rows = list(csv.reader(ln for ln in fh if not ln.startswith("#")))
    names, body = rows[0], rows[1:]
    out = {}
    for j, name in enumerate(names):
        col = [r[j] for r in body]
        if name in STRING_COLUMNS:
            out[name] = np.array(col)
        elif name in INT_COLUMNS:
            out[name] = np.array([int(v) for v in col])
        else:
            out[name] = np.array([float(v) for v in col])
    return out


def select(table: dict, **where) -> dict[str, np.ndarray]:
    """Rows matching all ``column=value`` conditions (floats compared exactly as stored)."""
    mask = np.ones(len(table["N"]), dtype=bool)
    for k, v in where.items():
        mask &= table[k] == v
    return {k: v[mask] for k, v in table.items()}
