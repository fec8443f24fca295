"""The stored reference tables are what their generator produces (provenance check).

A few rows of each table in tests/reference/ are recomputed with
tools/make_reference_tables.py (the same functions, 40 digits) and must agree with the
stored float64 values to rounding.  This ties the table to the generator and the
derivation in tools/derive as they are now; tests/test_reference_tables.py compares granmix
with the whole table.
"""

import csv
import random
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "tools"))

import make_reference_tables as gen  # noqa: E402


def rows(path):
    with open(path, newline="") as fh:
        return list(csv.DictReader(line for line in fh if not line.startswith("#")))


def close(a: float, b: float) -> bool:
    return a == b or abs(a - b) <= 4e-16 * max(abs(a), abs(b))


@pytest.mark.parametrize("case", [(3, 1), (2, 1), (3, 0), (2, 0)], ids=["d3-cum", "d2-cum", "d3-maxw", "d2-maxw"])
def test_chapman_enskog_rows_regenerate(case):
    d, c = case
    table = [r for r in rows(gen.CE_TABLE) if (int(r["dimension"]), int(r["cumulants"])) == case]
    row = random.Random(17 + d + 10 * c).choice(table)
    p = {k: float(row[k]) for k in gen.INPUTS}
    out = gen.chapman_enskog_row(p, d, bool(c))
    for k in gen.CE_OUTPUTS:
        assert close(float(out[k]), float(row[k])), (k, float(out[k]), row[k])


def test_gmd06_rows_regenerate():
    table = rows(gen.GMD06_TABLE)
    for row in random.Random(5).sample(table, 3):
        p = {k: float(row[k]) for k in gen.INPUTS}
        out = gen.gmd06_row(p)
        for k in gen.GMD06_OUTPUTS:
            assert close(float(out[k]), float(row[k])), (k, float(out[k]), row[k])


def test_sampling_is_reproducible():
    a = gen.sample_points(30, random.Random(1))
    b = gen.sample_points(30, random.Random(1))
    assert a == b
    assert any(p["alpha11"] == 1.0 for p in a)  # the elastic rows of the GMD06 sample
    assert not any(p["alpha11"] == 1.0 for p in gen.sample_points(30, random.Random(1), elastic=False))
