"""Summary statistics over seeds: means with standard errors and 95 % intervals, a proportion's
Wilson interval, and the bootstrap interval of the share of a gap a paired method captures."""

from __future__ import annotations

import numpy as np


def mean_se(values) -> dict:
    """Mean, standard error and count over seeds (None entries skipped)."""
    v = np.array([x for x in values if x is not None], dtype=float)
    if v.size == 0:
        return {"mean": None, "se": None, "n": 0}
    se = float(v.std(ddof=1) / np.sqrt(v.size)) if v.size > 1 else None
    return {"mean": float(v.mean()), "se": se, "n": int(v.size)}


def mean_ci95(values) -> dict:
    """Mean, standard error, count and the 95 % Student-t interval of the mean (None entries
    skipped)."""
    from scipy import stats

    st = mean_se(values)
    if st["se"] is None:
        return {**st, "ci95": [None, None]}
    h = float(stats.t.ppf(0.975, st["n"] - 1)) * st["se"]
    return {**st, "ci95": [st["mean"] - h, st["mean"] + h]}


def yerr(stats) -> list:
    """Matplotlib's error bars (below, above) of each mean of ``stats`` (dicts of
    :func:`mean_ci95`): to its 95 % interval, none where the interval is missing (one seed)."""
    below, above = [], []
    for st in stats:
        lo, hi = st["ci95"]
        below.append(st["mean"] - lo if lo is not None else 0.0)
        above.append(hi - st["mean"] if hi is not None else 0.0)
    return [below, above]


def wilson95(k: int, n: int) -> list:
    """95 % Wilson score interval of a proportion k / n."""
    if n == 0:
        return [None, None]
    z, p = 1.959963984540054, k / n
    c = (p + z * z / (2 * n)) / (1 + z * z / n)
    h = z * np.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / (1 + z * z / n)
    return [float(c - h), float(c + h)]


def bootstrap_share(man, pol, ora, rng, draws: int = 2000) -> list:
    """95 % percentile interval of (mean manual - mean policy) / (mean manual - mean oracle),
    resampling the paired seeds."""
    man, pol, ora = (np.asarray(x, dtype=float) for x in (man, pol, ora))
    idx = rng.integers(0, len(man), size=(draws, len(man)))
    gap = man[idx].mean(axis=1) - ora[idx].mean(axis=1)
    with np.errstate(divide="ignore", invalid="ignore"):
        share = (man[idx].mean(axis=1) - pol[idx].mean(axis=1)) / gap
    share = share[np.isfinite(share)]
    return [float(np.percentile(share, 2.5)), float(np.percentile(share, 97.5))] if share.size \
        else [None, None]  # fmt: skip
