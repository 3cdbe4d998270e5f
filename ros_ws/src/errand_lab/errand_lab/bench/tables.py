"""Paired tables over a sweep's rows: each arm against the manual policy and the oracle on the
seeds all three ran."""

from __future__ import annotations

import numpy as np

from ..stats import bootstrap_share, mean_ci95


def failed_acts(row: dict) -> int:
    """Pick-ups and deliveries of an episode that did not succeed."""
    return sum(1 for a in row["attempts"] if not a[3])


def against_references(by: dict, office: str, n: int, seeds: int, arm: str, rng,
                       manual: str = "region", oracle: str = "oracle") -> dict | None:  # fmt: skip
    """``arm`` in (office, n) against ``manual`` and ``oracle`` (rows by sweep.key) on the seeds
    below ``seeds`` all three ran (None: none did): its total completion time, manual's and the
    oracle's, the paired difference manual - arm, the oracle's gap (manual - oracle) / manual,
    the share of it the arm captures (manual - arm) / (manual - oracle) with a bootstrap interval
    (``rng`` draws it), failed acts per episode (the arm's and manual's), the path driven, the
    wall time a decision took (median, p95) and the episodes not finished."""
    names = (manual, oracle, arm)
    ss = [s for s in range(seeds) if all((office, n, s, a) in by for a in names)]
    if not ss:
        return None
    rows = {a: [by[office, n, s, a] for s in ss] for a in names}
    t = {a: np.array([r["total_s"] for r in rs]) for a, rs in rows.items()}
    ms = [x for r in rows[arm] for x in r.get("decide_ms", [])]
    man, ora, pol = t[manual].mean(), t[oracle].mean(), t[arm].mean()
    return {
        "pairs": len(ss),
        "total_s": mean_ci95(t[arm]),
        "manual_total_s": mean_ci95(t[manual]),
        "oracle_total_s": mean_ci95(t[oracle]),
        "manual_minus_s": mean_ci95(t[manual] - t[arm]),
        "oracle_gap": float((man - ora) / man) if man else None,
        "share_captured": float((man - pol) / (man - ora)) if man != ora else None,
        "share_ci95": bootstrap_share(t[manual], t[arm], t[oracle], rng),
        "failed_acts": float(np.mean([failed_acts(r) for r in rows[arm]])),
        "manual_failed_acts": float(np.mean([failed_acts(r) for r in rows[manual]])),
        "path_m": float(np.mean([r.get("path_m", np.nan) for r in rows[arm]])),
        "decide_ms_median": float(np.median(ms)) if ms else None,
        "decide_ms_p95": float(np.percentile(ms, 95)) if ms else None,
        "unfinished": int(sum(not r["finished"] for r in rows[arm])),
    }


def paired(by: dict, office: str, n: int, seeds: int, other: str, arm: str) -> dict:
    """other - arm, total completion time, on the seeds below ``seeds`` both ran."""
    ss = [s for s in range(seeds) if (office, n, s, other) in by and (office, n, s, arm) in by]
    return mean_ci95([by[office, n, s, other]["total_s"] - by[office, n, s, arm]["total_s"]
                      for s in ss])  # fmt: skip


def manual_minus_bars(ax, cells: dict, office: str, arms: list[str]) -> None:
    """On ``ax``, per size of ``office`` (``cells``' keys ``office/n``), a bar of manual - arm
    with its 95 % interval for each of ``arms`` (a cell without the arm: no bar)."""
    ns = [k.split("/")[1] for k in cells if k.startswith(office + "/")]
    for i, arm in enumerate(arms):
        m, lo, hi = [], [], []
        for n in ns:
            e = cells[f"{office}/{n}"].get(arm)
            d = e["manual_minus_s"] if e else {"mean": np.nan, "ci95": [None, None]}
            m.append(d["mean"])
            lo.append(d["mean"] - (d["ci95"][0] if d["ci95"][0] is not None else d["mean"]))
            hi.append((d["ci95"][1] if d["ci95"][1] is not None else d["mean"]) - d["mean"])
        w = 0.8 / len(arms)
        x = np.arange(len(ns)) + (i - (len(arms) - 1) / 2) * w
        ax.bar(x, m, w, yerr=[lo, hi], capsize=2, label=arm)
    ax.axhline(0, color="k", lw=0.8)
    ax.set_xticks(range(len(ns)), [f"n = {n}" for n in ns])
    ax.set(title=f"{office}: manual - arm, paired (95 % interval)", ylabel="s")
    ax.legend(fontsize=8)
