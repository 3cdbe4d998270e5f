"""Resampling as pure functions of (weights, rng), vectorised over independent rows.

Systematic (low-variance) resampling: one uniform u per row, positions (u + j) / n, j = 0..n-1,
against the row's cumulative normalised weights. O(n) per row (one searchsorted over all rows at
once, made monotone by offsetting row i by i).
"""

from __future__ import annotations

import numpy as np


def systematic_rows(
    weights: np.ndarray, rng: np.random.Generator, n_out: int | None = None
) -> np.ndarray:
    """Ancestor indices for each row of ``weights`` (S, n) by systematic resampling.

    Parameters
    ----------
    weights : (S, n) non-negative, each row with a positive sum.
    n_out : draws per row (default n).

    Returns
    -------
    (S, n_out) int indices into each row.
    """
    s, n = weights.shape
    m = n if n_out is None else n_out
    cdf = np.cumsum(weights, axis=1)
    cdf /= cdf[:, -1:]
    cdf[:, -1] = 1.0  # guard against rounding
    u = (rng.uniform(size=(s, 1)) + np.arange(m)[None, :]) / m  # (S, m) in [0, 1)
    offset = np.arange(s)[:, None]
    idx = np.searchsorted((cdf + offset).ravel(), (u + offset).ravel(), side="right")
    return (idx.reshape(s, m) - offset * n).clip(0, n - 1)


def effective_sample_size(weights: np.ndarray, axis: int = -1) -> np.ndarray:
    """ESS = (sum w)^2 / sum w^2 along ``axis`` (0 where the sum is 0)."""
    s1 = weights.sum(axis=axis)
    s2 = np.square(weights).sum(axis=axis)
    with np.errstate(invalid="ignore", divide="ignore"):
        return np.where(s2 > 0, s1 * s1 / s2, 0.0)
