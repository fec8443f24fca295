"""Exact one-component elastic Sonine approximations (tools/derive/elastic_sonine.py) against the
classical second approximations and the rationals stored in tests/reference/classical_hard_spheres.py."""
from __future__ import annotations

import os
import sys
from fractions import Fraction
from pathlib import Path

TOOLS = Path(__file__).resolve().parents[2] / "tools"
if str(TOOLS) not in sys.path:
    sys.path.insert(0, str(TOOLS))
os.environ["DERIVE_NO_DISK_CACHE"] = "1"   # always really derive

from derive import elastic_sonine as ES  # noqa: E402
from reference import classical_hard_spheres as chs  # noqa: E402


def _frac(r):
    return Fraction(int(r.p), int(r.q))


def test_second_approximations_are_classical():
    assert _frac(ES.ratio("viscosity", 2)) == Fraction(1) + Fraction(3, 202) == chs.ETA_SECOND_OVER_FIRST
    assert _frac(ES.ratio("heat", 2)) == Fraction(1) + Fraction(1, 44) == chs.LAMBDA_SECOND_OVER_FIRST
    assert _frac(ES.ratio("diffusion", 2)) == Fraction(59, 58) == chs.SELF_DIFFUSION_SECOND_OVER_FIRST


def test_stored_rationals_regenerate():
    for kind, store in (("diffusion", chs.SELF_DIFFUSION_RATIOS_3D), ("viscosity", chs.VISCOSITY_RATIOS_3D),
                        ("heat", chs.CONDUCTIVITY_RATIOS_3D)):
        for m in (1, 2, 3):
            assert _frac(ES.ratio(kind, m)) == store[m], (kind, m)


def test_stored_sequences_increase_towards_the_literature_limits():
    for store, limit in ((chs.VISCOSITY_RATIOS_3D, chs.ETA_CONVERGED_RATIO),
                         (chs.CONDUCTIVITY_RATIOS_3D, chs.LAMBDA_CONVERGED_RATIO)):
        vals = [float(store[m]) for m in sorted(store)]
        assert all(b > a for a, b in zip(vals, vals[1:]))
        assert vals[-1] < limit < vals[-1] + 1e-5   # m = 6 is within 6e-6 of the limit
    ext = chs.CONVERGED_EXTRAPOLATED
    assert abs(ext["viscosity"] - chs.ETA_CONVERGED_RATIO) < 5e-7
    assert abs(ext["conductivity"] - chs.LAMBDA_CONVERGED_RATIO) < 5e-7
    # self-diffusion: 1.018954 (extrapolated); the issue's 1.01896 is this value rounded up
    assert abs(ext["self_diffusion"] - chs.SELF_DIFFUSION_CONVERGED_RATIO_ISSUE) < 1e-5
