"""The state domain of ``benchmarks/bench_evaluate.py``, for tests that sample it.

mass ratio in [1e-3, 1e3] and size ratio in [0.1, 10] (log-uniform), x1 in [1e-4, 1 - 1e-4],
alpha_ij in [0.05, 1] (uniform): the extreme domain on which the solvers' robustness and
speed are measured.
"""

import numpy as np


def draw(rng: np.random.Generator, n: int | None = None) -> tuple:
    """``(mass_ratio, size_ratio, x1, alpha11, alpha22, alpha12)``: ``n`` states of the
    benchmark domain drawn from ``rng`` (scalars when ``n`` is None), in this order of draws."""
    mu = 10 ** rng.uniform(-3, 3, n)
    om = 10 ** rng.uniform(-1, 1, n)
    x1 = rng.uniform(1e-4, 1 - 1e-4, n)
    a11, a22, a12 = rng.uniform(0.05, 1, 3 if n is None else (3, n))
    return mu, om, x1, a11, a22, a12
