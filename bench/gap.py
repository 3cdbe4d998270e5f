"""The oracle's gap in two halves (what stands in a belief-based policy's way): how much of
manual - oracle comes from knowing where the entities are, how much from the order the tasks are
served in.

Two references between manual and the oracle (``errand_lab.oracle``), on ``bench/delivery.py``'s
own episodes (the same scenarios, seeds, particles, physics step, time limit):

- ``oracle_priority``: the ground truth, but the manual policy's task order (the highest priority
  first): manual - oracle_priority is what knowing the entities' places is worth alone;
- ``belief_order``: the oracle's exact search over task orders, on the tracker's most likely
  regions (no ground truth; certainty-equivalent planning): what exact ordering is worth on the
  beliefs every policy has.

Per office (default, twin_corridor) and size (n = 2, 4, 6, 8, 10), ``--seeds`` seeds: each arm's
total completion time [95 %] and its share of the oracle's gap, (manual - arm) / (manual - oracle)
with a bootstrap interval over the seeds, failed pick-ups and deliveries per episode; beside them
the learned policy's share (the shipped weights' rows). The manual, oracle and learned rows are
taken from the references checkpoint (``--reuse``, bench/delivery.py's packed
``bench/rows/delivery_references.checkpoint.jsonl.gz``), the two new arms run here (checkpointed
in ``gap.checkpoint.jsonl``, ``--resume``), on two processes.

    python bench/gap.py [--seeds 30] [--quick] [--resume] [--workers W]

Only the full settings (FULL) write bench/results/gap.json and .png.
"""

from __future__ import annotations

import sys
import time
from pathlib import Path

import numpy as np
from errand_lab import fanout
from errand_lab.bench import sweep
from errand_lab.bench.results import (
    header,
    one_thread,
    parser,
    print_section,
    results_path,
    rows_path,
    write,
)
from errand_lab.bench.tables import failed_acts
from errand_lab.stats import bootstrap_share, mean_ci95

ARMS = ("oracle_priority", "belief_order")
MANUAL, ORACLE, SARSA = sweep.MANUAL.name, "oracle", "sarsa"
FULL = {"seeds": 30}


def read(path: Path, want: set, sha: str) -> dict:
    """Rows of a checkpoint (plain or .gz) by (office, n, seed, arm) for the arms in ``want``
    (the learned arm's only if run with the weights of SHA-256 ``sha``); a file of other
    episode settings is refused."""
    return {
        sweep.key(r): r
        for r in sweep.read_rows(path, sweep.settings())
        if r["filter"] in want and (r["filter"] != SARSA or r.get("weights_sha256") == sha)
    }


def summarise(by: dict, seeds: int, sizes) -> dict:
    rng = np.random.default_rng(0)
    out = {}
    for office in sweep.OFFICES:
        out[office] = {}
        for n in sizes:
            arms = (MANUAL, ORACLE, SARSA, *ARMS)
            ss = [s for s in range(seeds) if all((office, n, s, a) in by for a in arms)]
            if not ss:
                continue
            t = {a: np.array([by[office, n, s, a]["total_s"] for s in ss]) for a in arms}
            man, ora = t[MANUAL], t[ORACLE]
            gap = float(man.mean() - ora.mean())
            cell = {
                "seeds": len(ss),
                "oracle_gap": gap / float(man.mean()),
                "manual_total_s": mean_ci95(man),
                "oracle_total_s": mean_ci95(ora),
            }
            for a in (SARSA, *ARMS):
                cell[a] = {
                    "total_s": mean_ci95(t[a]),
                    "manual_minus_s": mean_ci95(man - t[a]),
                    "share": float((man.mean() - t[a].mean()) / gap) if gap else None,
                    "share_ci95": bootstrap_share(man, t[a], ora, rng),
                    "failed_acts": float(np.mean([failed_acts(by[office, n, s, a]) for s in ss])),
                }
            cell["manual_failed_acts"] = float(
                np.mean([failed_acts(by[office, n, s, MANUAL]) for s in ss])
            )
            out[office][str(n)] = cell
    return out


def plot(out, plt):
    fig, axes = plt.subplots(1, 2, figsize=(12, 4.2), sharey=True)
    names = {
        "oracle_priority": "knowing where (manual's order)",
        "belief_order": "best order on the beliefs",
        SARSA: "Smoothed Sarsa (shipped)",
    }
    for ax, office in zip(axes, sweep.OFFICES):
        cells = out["cells"].get(office, {})
        ns = sorted(cells, key=int)
        for i, a in enumerate(names):
            m = [cells[n][a]["share"] for n in ns]
            lo = [m_ - (cells[n][a]["share_ci95"][0] or m_) for m_, n in zip(m, ns)]
            hi = [(cells[n][a]["share_ci95"][1] or m_) - m_ for m_, n in zip(m, ns)]
            ax.bar(np.arange(len(ns)) + (i - 1) * 0.27, m, 0.27, yerr=[lo, hi], capsize=2,
                   label=names[a])  # fmt: skip
        ax.axhline(1.0, color="k", lw=0.6)
        ax.axhline(0.6, color="C3", lw=0.6, ls="--")
        ax.set_xticks(range(len(ns)), [f"n = {n}" for n in ns])
        ax.set(
            title=f"{office}: share of the oracle's gap",
            ylabel="(manual - arm) / (manual - oracle)",
        )
        ax.legend(fontsize=7)
    return fig


def main() -> None:
    one_thread()  # one BLAS thread here and in the workers forked from here
    ap = parser(__doc__)
    ap.add_argument("--seeds", type=int, default=FULL["seeds"], help="seeds per size")
    ap.add_argument("--reuse", default=str(sweep.REFERENCES), help="the references checkpoint")
    ap.add_argument("--resume", action="store_true", help="go on from the checkpoint")
    ap.add_argument("--markdown", action="store_true", help="print the results table of --out")
    fanout.add_arguments(ap)
    a = ap.parse_args()
    seeds = 2 if a.quick else a.seeds
    sizes = (2, 4) if a.quick else sweep.SIZES
    short = ["quick"] if a.quick else ([f"seeds{seeds}"] if seeds < FULL["seeds"] else [])
    path = results_path("gap", a.out, short)
    if a.markdown:
        return print_section(path)
    ckpt = rows_path(path, "checkpoint")
    sha = sweep.file_sha256(sweep.SHIPPED_WEIGHTS)
    by = read(Path(a.reuse), {MANUAL, ORACLE, SARSA}, sha)
    by.update({sweep.key(r): r for r in sweep.start(ckpt, sweep.settings(), a.resume)
               if r["filter"] in ARMS})  # fmt: skip
    todo = [(o, n, s, sweep.oracle(arm)) for o in sweep.OFFICES for n in sizes
            for s in range(seeds) for arm in ARMS if (o, n, s, arm) not in by]  # fmt: skip
    missing = [(o, n, s) for o in sweep.OFFICES for n in sizes for s in range(seeds)
               if not all((o, n, s, x) in by for x in (MANUAL, ORACLE, SARSA))]  # fmt: skip
    if missing:
        sys.exit(f"{a.reuse}: no manual / oracle / learned rows for {len(missing)} episodes "
                 f"(e.g. {missing[0]}): run bench/delivery.py's references first")  # fmt: skip
    t0 = time.perf_counter()
    print(f"{len(todo)} episodes to run", flush=True)
    with fanout.from_args(a, sweep.quiet_worker) as fan:
        sweep.run(fan, todo, ckpt, by)
    out = {**header("gap"), "command": "python bench/gap.py " + " ".join(sys.argv[1:]),
           "config": {**sweep.settings(), "seeds": seeds, "sizes": list(sizes)},
           "wall_s_this_run": time.perf_counter() - t0,
           "cells": summarise(by, seeds, sizes)}  # fmt: skip
    write(out, path, plot)
    from errand_lab.report import render_section

    print(render_section(path.stem, out, None))


if __name__ == "__main__":
    main()
