"""Figures of merit of a run's log that several scenarios report: one home for each formula.

"Converged" always means "stays in the band from then on", never the first entry into it
(docs/testing.md: the mutant that reports the first entry must fail tests/python/test_metrics.py).
A time that never comes is nan (null in metrics.json).
"""
from __future__ import annotations

import numpy as np


def rms(x: np.ndarray) -> float:
    """Root mean square of all entries (nan for no samples)."""
    x = np.asarray(x, dtype=float)
    return float(np.sqrt(np.mean(x ** 2))) if x.size else float("nan")


def time_in_band(t: np.ndarray, inside: np.ndarray) -> float:
    """The first time t[k] from which inside[k:] holds to the end: t[0] if it always holds, nan if it does
    not hold at the last sample."""
    if inside.size == 0 or not inside[-1]:
        return float("nan")
    outside = np.flatnonzero(~inside)
    return float(t[0] if outside.size == 0 else t[outside[-1] + 1])


def convergence_time(t: np.ndarray, estimate: np.ndarray, truth: np.ndarray, tol: float = 0.01) -> float:
    """First time after which |estimate - truth| <= tol |truth| for good [s] (nan if never)."""
    return time_in_band(t, np.abs(estimate - truth) <= tol * np.abs(truth))


def reconvergence_time(t: np.ndarray, estimate: np.ndarray, truth: np.ndarray, since: float,
                       until: float = np.inf, tol: float = 0.01) -> float:
    """Time from `since` until the estimate stays within tol of the truth up to `until` [s] (nan if it
    does not by then): the convergence time of the window [since, until), counted from `since`."""
    window = (t >= since) & (t < until)
    return convergence_time(t[window], estimate[window], truth[window], tol) - since
