"""POUCT's rollouts: the manual rule on the simulated state against the same rule on the belief.

``rollout: manual`` serves each task where its entity is in the simulated state: every rollout
knows where everything is. ``rollout: belief`` serves it where the history last saw the entity,
else at the likeliest region by the decision's belief not yet looked in (decision 62). Both arms
run the delivery sweep's episodes (errand_lab.bench.sweep: the same generated scenarios, world
and noise seeds, 300 particles, 0.05 s physics, each decision's wall time charged to the sim
clock) at ``--budget`` wall seconds a decision, with the manual policy and the oracle beside
them for the share of the oracle's gap each captures. Paired by seed: the mean difference
(belief - manual) with a 95 % interval, per office and size.

    python bench/pouct_rollouts.py [--seeds 8] [--sizes 4 8] [--budget 0.1] [--workers 2]

With the committed settings (8 seeds, n = 4 and 8, 0.1 s) it writes
bench/results/pouct_rollouts.json and .png (its episodes packed in
bench/rows/pouct_rollouts.rows.jsonl.gz); with others, under runs/bench/
(errand_lab.bench.results' rule).
"""

from __future__ import annotations

import gzip
import json
import sys
import time

import numpy as np
from errand_lab import fanout
from errand_lab.bench import sweep
from errand_lab.bench.results import header, packed, parser, results_path, rows_path, write
from errand_lab.stats import mean_ci95

FULL = {"seeds": 8, "sizes": [4, 8], "budget": 0.1}


def arms(budget: float) -> dict:
    return {
        "manual": sweep.MANUAL,
        "oracle": sweep.oracle(),
        **{f"pouct/{r}": sweep.pouct(budget, r, f"pouct@{budget:g}s/{r}")
           for r in ("manual", "belief")},
    }  # fmt: skip


def main():
    ap = parser(__doc__, quick=False)
    ap.add_argument("--seeds", type=int, default=FULL["seeds"], help="seeds per office and size")
    ap.add_argument("--sizes", type=int, nargs="+", default=FULL["sizes"], help="tasks, each")
    ap.add_argument("--budget", type=float, default=FULL["budget"], help="wall s a decision")
    fanout.add_arguments(ap)
    a = ap.parse_args()
    if a.seeds < 2 or a.workers < 1 or a.budget <= 0 or min(a.sizes) < 1:
        ap.error("--seeds must be >= 2, --workers >= 1, --budget > 0, --sizes >= 1")
    short = [k for k in FULL if getattr(a, k) != FULL[k]]
    out = results_path("pouct_rollouts", a.out, short)
    named = arms(a.budget)
    jobs = [
        (office, n, s, arm)
        for s in range(a.seeds)
        for n in sorted(a.sizes, reverse=True)
        for office in sweep.OFFICES
        for arm in named.values()
    ]
    t0 = time.perf_counter()
    with fanout.from_args(a, sweep.quiet_worker) as fan:
        rows = list(fan.as_done(sweep.episode_row, jobs))
    by = {sweep.key(r): r for r in rows}
    names = {k: arm.name for k, arm in named.items()}
    cells = {}
    for office in sweep.OFFICES:
        for n in a.sizes:
            tot = {k: np.array([by[(office, n, s, v)]["total_s"] for s in range(a.seeds)])
                   for k, v in names.items()}  # fmt: skip
            man, ora = tot["manual"].mean(), tot["oracle"].mean()
            cell = {k: {"total_s": mean_ci95(v),
                        "share_captured": float((man - v.mean()) / (man - ora)) if man != ora
                        else None,
                        "decisions": float(np.mean([by[(office, n, s, names[k])]["decisions"]
                                                    for s in range(a.seeds)])),
                        "unfinished": int(sum(not by[(office, n, s, names[k])]["finished"]
                                              for s in range(a.seeds)))}
                    for k, v in tot.items()}  # fmt: skip
            cell["belief_minus_manual_rollout_s"] = mean_ci95(
                tot["pouct/belief"] - tot["pouct/manual"]
            )
            cells[f"{office}/{n}"] = cell
            d = cell["belief_minus_manual_rollout_s"]
            means = ", ".join(
                f"{k} {c['total_s']['mean']:.0f} s" for k, c in cell.items() if "total_s" in c
            )
            print(f"{office} n={n}: {means}; belief - manual rollout {d['mean']:.1f} s "
                  f"{d['ci95']}", flush=True)  # fmt: skip
    result = {
        **header("pouct_rollouts"),
        "command": "python bench/pouct_rollouts.py " + " ".join(sys.argv[1:]),
        "config": {
            "seeds": a.seeds,
            "sizes": a.sizes,
            "budget_s": a.budget,
            "arms": names,
            "offices": list(sweep.OFFICES),
        },  # fmt: skip
        "wall_s_this_run": time.perf_counter() - t0,
        "cells": cells,
    }
    write(result, out, plot)
    rows_file = rows_path(out, "rows")
    packed(rows_file).write_bytes(gzip.compress("".join(json.dumps(r) + "\n" for r in rows)
                                                .encode(), mtime=0))  # fmt: skip
    print(f"its episodes: {packed(rows_file)}")


def plot(out, plt):
    cells = out["cells"]
    fig, ax = plt.subplots(figsize=(8, 4))
    names = list(cells)
    x = np.arange(len(names))
    for i, arm in enumerate(("manual", "pouct/manual", "pouct/belief", "oracle")):
        m = [cells[c][arm]["total_s"]["mean"] for c in names]
        lo = [m[j] - (cells[c][arm]["total_s"]["ci95"][0] or m[j]) for j, c in enumerate(names)]
        hi = [(cells[c][arm]["total_s"]["ci95"][1] or m[j]) - m[j] for j, c in enumerate(names)]
        ax.bar(x + (i - 1.5) * 0.2, m, 0.2, yerr=[lo, hi], capsize=2, label=arm)
    ax.set_xticks(x, names)
    ax.set_ylabel("total completion time, sim s (95 % interval)")
    ax.set_title(f"POUCT at {out['config']['budget_s']:g} s a decision: rollouts on the state "
                 f"or on the belief ({out['config']['seeds']} seeds)")  # fmt: skip
    ax.legend(fontsize=8)
    return fig


if __name__ == "__main__":
    main()
