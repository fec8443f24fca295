"""Small statistics helpers: pooled block errors and the delete-one jackknife."""

from __future__ import annotations

import math
from typing import Callable

import numpy as np

__all__ = ["mean_stderr", "jackknife", "integrated_autocorrelation_time",
           "correlated_mean_stderr"]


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


def integrated_autocorrelation_time(x, c: float = 5.0) -> float:
    """Integrated autocorrelation time (in samples) of the series ``x``,
    tau = 1/2 + sum_{k>=1} rho(k), summed up to the first window M >= c tau
    (Sokal's automatic windowing; A. D. Sokal, "Monte Carlo methods in statistical
    mechanics", Cargese lectures 1996, section 3).  tau = 1/2 for white noise, i.e.
    the variance of the mean is var(x) 2 tau / n.  Uses the FFT autocovariance."""
    x = np.asarray(x, dtype=float)
    x = x[np.isfinite(x)]
    n = x.size
    if n < 4:
        return float("nan")
    y = x - x.mean()
    var = float(np.dot(y, y) / n)
    if var == 0.0:
        return 0.5
    f = np.fft.rfft(y, 2 * n)
    acov = np.fft.irfft(f * np.conj(f))[:n] / n
    rho = acov / acov[0]
    tau = 0.5
    for M in range(1, n):
        tau = 0.5 + float(rho[1:M + 1].sum())
        if M >= c * tau:
            break
    return float(max(tau, 0.5))


def correlated_mean_stderr(series_list, min_batches: int = 10,
                           batch_taus: float = 10.0) -> dict:
    """Mean and standard error of a stationary quantity sampled as one series per
    independent run, with the error from *measured* correlation times.

    The integrated autocorrelation time tau (pooled over runs) sets batches of
    length >= ``batch_taus`` tau; the error is the standard error of the batch
    means over all runs (``err``).  ``err_tau`` = sqrt(var 2 tau / n) is the
    correlation-time formula, reported as a cross-check; ``short`` is true when the
    runs are too short for ``min_batches`` batches of that length (then ``err`` is
    ``err_tau``)."""
    runs = [np.asarray(s, dtype=float) for s in series_list]
    runs = [r[np.isfinite(r)] for r in runs]
    n_tot = sum(r.size for r in runs)
    if n_tot == 0:
        nan = float("nan")
        return dict(mean=nan, err=nan, err_tau=nan, tau=nan, batch=0, batches=0, short=True)
    taus = [integrated_autocorrelation_time(r) for r in runs if r.size >= 4]
    tau = float(np.nanmean(taus)) if taus else 0.5
    mean = float(np.mean([r.mean() for r in runs]))
    var = float(np.mean([r.var() for r in runs]))
    err_tau = float(np.sqrt(var * 2.0 * tau / n_tot))
    b = max(1, int(math.ceil(batch_taus * tau)))
    means = []
    for r in runs:
        nb = r.size // b
        if nb:
            means.extend(r[:nb * b].reshape(nb, b).mean(axis=1))
    short = len(means) < min_batches
    if short:
        err = err_tau
    else:
        err = float(np.std(means, ddof=1) / np.sqrt(len(means)))
    return dict(mean=mean, err=err, err_tau=err_tau, tau=tau, batch=b, batches=len(means),
                short=bool(short))
