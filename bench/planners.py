"""The belief-space planners against the manual policy, thinking charged: the rollout planner
(errand.policy.rollout) at ``--rollout-s`` wall seconds a decision, POUCT (in the calibrated
model) at ``--pouct-s``, and the guided planner (errand.policy.guided: POUCT with the shipped
weights' learned Q as its root's prior) and POUCT at ``--guided-s``, on the delivery sweep's
scenarios (errand_lab.bench.sweep: both offices,
n = 2, 4, 6, 8, 10, ``--seeds`` seeds from 0), each decision's wall time charged to the sim clock
as a robot would pay it.

The manual policy's, the oracle's and the shipped weights' episodes are the references
checkpoint's (``--reuse``, bench/rows/delivery_references.checkpoint.jsonl.gz: the same
scenarios, seeds and settings); the planners' run here, checkpointed in
``planners.checkpoint.jsonl`` (``--resume``). Per office and size, each arm against manual and
the oracle (errand_lab.bench.tables.against_references: total completion time, manual - arm
paired, the share of the oracle's gap, failed acts, decision times), its decisions per task
beside manual's, and for the rollout planner the share of its decisions that depart from the
manual policy's own choice. Targets: the rollout planner departs in >= 20 % of its decisions, no
cell has manual - rollout wholly below zero, and its interval is above zero in at least half the
cells from n = 4; POUCT faster than manual in every cell from n = 4, with no more decisions per
task than manual's + 50 %; the guided planner faster than both Smoothed Sarsa and POUCT at its
budget in every cell from n = 4 (by the paired means), with no more failed acts an episode than
manual. The planners' settings were chosen on seeds 100-211 (the guided planner's ``top`` on
200-205), none of these.

    python bench/planners.py [--seeds 30] [--rollout-s 0.5] [--pouct-s 1.0] [--guided-s 0.2]
                             [--resume]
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
    rounded,
    rows_path,
    write,
)
from errand_lab.bench.tables import against_references, manual_minus_bars, paired

FULL = {"seeds": 30, "rollout_s": 0.5, "pouct_s": 1.0, "guided_s": 0.2}
TARGETS = {"rollout_departs_min": 0.20, "rollout_faster_cells_from_n4_min": 0.5,
           "pouct_decisions_per_task_over_manual_max": 1.5}  # fmt: skip


def summarise(by: dict, arms: list[str], seeds: int, sizes) -> dict:
    rng = np.random.default_rng(0)
    cells = {}
    for office in sweep.OFFICES:
        for n in sizes:
            cell = {}
            for arm in ["sarsa", *arms]:
                e = against_references(by, office, n, seeds, arm, rng)
                if e is None:
                    continue
                rows = [by[office, n, s, arm] for s in range(seeds) if (office, n, s, arm) in by]
                man = [by[office, n, s, "region"] for s in range(seeds)
                       if (office, n, s, "region") in by]  # fmt: skip
                e["decisions_per_task"] = float(np.mean([r["decisions"] for r in rows]) / n)
                e["manual_decisions_per_task"] = float(np.mean([r["decisions"] for r in man]) / n)
                made = sum(r["decisions"] for r in rows)
                e["departed"] = (float(sum(r.get("departed", 0) for r in rows) / made)
                                 if made else None)  # fmt: skip
                cell[arm] = e
            for arm in arms:  # the planners against Smoothed Sarsa and the guided one against
                # the others, paired: other - arm
                others = ["sarsa", *arms] if arm.startswith("guided") else ["sarsa"]
                if arm in cell:
                    cell[arm]["minus"] = {
                        o: paired(by, office, n, seeds, o, arm)
                        for o in others if o != arm and o in cell
                    }  # fmt: skip
            cells[f"{office}/{n}"] = cell
    return cells


def verdict(cells: dict, rollout: str, pouct: str, guided: str | None = None,
            pouct_small: str | None = None) -> dict:  # fmt: skip
    from4 = [c for k, c in cells.items() if int(k.split("/")[1]) >= 4]
    out = {}
    r = [c[rollout] for c in cells.values() if rollout in c]
    if r:
        made = [c["departed"] for c in r if c["departed"] is not None]
        lo = [c["manual_minus_s"]["ci95"][0] for c in r]
        hi = [c["manual_minus_s"]["ci95"][1] for c in r]
        r4 = [c[rollout] for c in from4 if rollout in c]
        above = sum(1 for c in r4 if (c["manual_minus_s"]["ci95"][0] or 0) > 0)
        out[rollout] = {
            "departed_mean": float(np.mean(made)) if made else None,
            "departs_met": bool(made) and float(np.mean(made)) >= TARGETS["rollout_departs_min"],
            "cells_slower": sum(1 for h in hi if h is not None and h < 0),
            "no_cell_slower_met": all(h is None or h >= 0 for h in hi),
            "cells_faster_from_n4": above,
            "cells_from_n4": len(r4),
            "faster_half_met": bool(r4) and above >= TARGETS["rollout_faster_cells_from_n4_min"]
            * len(r4),
            "lowest_interval_end": min((x for x in lo if x is not None), default=None),
        }  # fmt: skip
    p = [c[pouct] for c in from4 if pouct in c]
    if p:
        faster = [c["manual_minus_s"]["mean"] > 0 for c in p]
        ratio = [c["decisions_per_task"] / c["manual_decisions_per_task"] for c in p]
        out[pouct] = {
            "cells_faster_from_n4": int(sum(faster)),
            "cells_from_n4": len(p),
            "faster_every_cell_met": all(faster),
            "decisions_over_manual_max": float(max(ratio)),
            "decisions_met": max(ratio) <= TARGETS["pouct_decisions_per_task_over_manual_max"],
        }
    g = [c[guided] for c in from4 if guided in c]
    if g:
        over = {o: [c["minus"][o]["mean"] > 0 for c in g if o in c["minus"]]
                for o in ("sarsa", pouct_small)}  # fmt: skip
        fails = [c["failed_acts"] <= c["manual_failed_acts"] for c in g]
        out[guided] = {
            "cells_from_n4": len(g),
            "cells_faster_than_sarsa": int(sum(over["sarsa"])),
            "cells_faster_than_pouct": int(sum(over[pouct_small])),
            "faster_than_both_met": all(over["sarsa"]) and all(over[pouct_small]),
            "cells_failed_acts_within_manual": int(sum(fails)),
            "failed_acts_met": all(fails),
        }
    return out


def plot(out, plt):
    fig, axes = plt.subplots(1, 2, figsize=(13, 4.5), sharey=True)
    for ax, office in zip(axes, sweep.OFFICES):
        manual_minus_bars(ax, out["cells"], office, ["sarsa", *out["config"]["arms"]])
    return fig


def main() -> None:
    one_thread()
    ap = parser(__doc__, quick=False)
    ap.add_argument("--seeds", type=int, default=FULL["seeds"], help="seeds per office and size")
    ap.add_argument("--rollout-s", type=float, default=FULL["rollout_s"],
                    help="the rollout planner's wall s a decision (charged)")  # fmt: skip
    ap.add_argument("--pouct-s", type=float, default=FULL["pouct_s"],
                    help="POUCT's wall s a decision (charged)")  # fmt: skip
    ap.add_argument(
        "--guided-s",
        type=float,
        default=FULL["guided_s"],
        help="the guided planner's and the second POUCT's wall s (charged)",
    )
    ap.add_argument("--sizes", default="2,4,6,8,10", help="task counts")
    ap.add_argument(
        "--reuse", default=str(sweep.REFERENCES), help="manual, oracle and sarsa episodes"
    )
    ap.add_argument("--resume", action="store_true", help="go on from the checkpoint")
    ap.add_argument("--markdown", action="store_true", help="print the results table of --out")
    fanout.add_arguments(ap)
    a = ap.parse_args()
    sizes = tuple(int(x) for x in a.sizes.split(","))
    short = [f"{k}{getattr(a, k):g}" for k in FULL if getattr(a, k) != FULL[k]]
    short += [f"sizes{a.sizes.replace(',', '')}"] if sizes != sweep.SIZES else []
    out_path = results_path("planners", a.out, short)
    if a.markdown:
        return print_section(out_path)
    arms = [
        sweep.rollout(a.rollout_s),
        sweep.pouct(a.pouct_s),
        sweep.guided(a.guided_s, sweep.SHIPPED_WEIGHTS),
        sweep.pouct(a.guided_s),
    ]
    sha = sweep.file_sha256(sweep.SHIPPED_WEIGHTS)
    by = sweep.references(Path(a.reuse), sweep.SHIPPED_WEIGHTS, sizes, a.seeds)
    ckpt = rows_path(out_path, "checkpoint")
    names = {arm.name for arm in arms}
    by.update({sweep.key(r): r for r in sweep.start(ckpt, sweep.settings(), a.resume)
               if r["filter"] in names and r.get("weights_sha256", sha) == sha})  # fmt: skip
    jobs = [(o, n, s, arm) for s in range(a.seeds) for n in sorted(sizes, reverse=True)
            for o in sweep.OFFICES for arm in arms]  # fmt: skip
    t0 = time.perf_counter()
    sweep.run_left(a, jobs, ckpt, by)
    cells = summarise(by, [arm.name for arm in arms], a.seeds, sizes)
    result = {
        **header("planners"),
        "command": "python bench/planners.py " + " ".join(sys.argv[1:]),
        "config": {
            **sweep.settings(),
            "seeds": a.seeds,
            "sizes": list(sizes),
            "offices": list(sweep.OFFICES),
            "arms": {arm.name: arm.policy.describe() for arm in arms},
        },  # fmt: skip
        "wall_s_this_run": time.perf_counter() - t0,
        "cells": cells,
        "verdict": verdict(cells, *(arm.name for arm in arms)),
        "targets": TARGETS,
    }
    write(rounded(result), out_path, plot)


if __name__ == "__main__":
    main()
