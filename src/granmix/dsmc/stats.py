"""Small statistics helpers: pooled block errors and the delete-one jackknife."""

from __future__ import annotations

from typing import Callable

import numpy as np

__all__ = ["mean_stderr", "jackknife"]


def mean_stderr(samples) -> tuple[float, float]:
    """Mean and standard error of (approximately independent) block values."""
    x = np.asarray(samples, dtype=float).ravel()
    x = x[np.isfinite(x)]
    if x.size == 0:
        return float("nan"), float("nan")
    if x.size == 1:
        return float(x[0]), float("nan")
    return float(x.mean()), float(x.std(ddof=1) / np.sqrt(x.size))


def jackknife(groups: np.ndarray, estimator: Callable[[np.ndarray], float]
              ) -> tuple[float, float]:
    """Delete-one jackknife of ``estimator(mean over groups)``.

    ``groups`` has shape (G, ...): one (approximately independent) measurement per
    group.  Returns (estimate on all groups, jackknife standard error).
    """
    g = np.asarray(groups, dtype=float)
    G = g.shape[0]
    full = float(estimator(g.mean(axis=0)))
    if G < 2:
        return full, float("nan")
    tot = g.sum(axis=0)
    loo = np.array([estimator((tot - g[k]) / (G - 1)) for k in range(G)])
    err = np.sqrt((G - 1) / G * np.sum((loo - loo.mean()) ** 2))
    return full, float(err)
