"""Thinking while the robot acts (errand.policy.ahead): the guided planner and POUCT at
``--budget-s`` wall seconds a decision, charged, each with and without thinking ahead, on the
delivery sweep's scenarios (errand_lab.bench.sweep: both offices, n = 2..10, ``--seeds`` seeds
from 0).

The arms without thinking ahead are the planners bench's episodes (bench/rows/
planners.checkpoint.jsonl.gz: the same scenarios, seeds, settings and budget), the manual
policy's, the oracle's and Smoothed Sarsa's the references checkpoint's; the arms that think
ahead run here, checkpointed in ``ahead.checkpoint.jsonl`` (``--resume``). Per office and size:
each arm against manual and the oracle (errand_lab.bench.tables.against_references), the paired
difference each planner's own arm without thinking ahead minus the arm with it, the robot's
standing time from a command's end to the next command (median, p95: the thinking charged) and
the share of the decisions after a command whose plan made ahead stood. Targets: the guided
planner thinking ahead faster than Smoothed Sarsa and than POUCT thinking ahead in every cell
from n = 4 (paired means), failed acts an episode no more than manual's, and the robot's
standing time p95 <= 100 ms over every decision after a command.

    python bench/ahead.py [--seeds 30] [--budget-s 0.2] [--sizes 2,4,6,8,10] [--resume]
"""

from __future__ import annotations

import sys
import time
from pathlib import Path

import numpy as np

from errand_lab import fanout
from errand_lab.bench import sweep
from errand_lab.bench.results import (
    ROWS,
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

FULL = {"seeds": 30, "budget_s": 0.2}
PLANNERS = ROWS / "planners.checkpoint.jsonl.gz"
TARGETS = {"idle_p95_ms_max": 100.0}
#: What a planner's arm without thinking ahead keeps here (its whole entry is planners.json's).
BRIEF = ("pairs", "total_s", "manual_minus_s", "share_captured", "share_ci95", "failed_acts",
         "manual_failed_acts", "decide_ms_median", "decide_ms_p95")  # fmt: skip


def summarise(by: dict, pairs: list[tuple[str, str]], seeds: int, sizes) -> dict:
    """Per cell: every arm against the references; each ahead arm against its own planner
    without it, against Smoothed Sarsa and (the guided one) against POUCT thinking ahead; its
    standing times and the plans that stood."""
    rng = np.random.default_rng(0)
    cells = {}
    (guided, guided_ahead), (pouct, pouct_ahead) = pairs
    ahead = {guided_ahead, pouct_ahead}
    for office in sweep.OFFICES:
        for n in sizes:
            cell = {}
            for arm in [a for p in pairs for a in p]:
                e = against_references(by, office, n, seeds, arm, rng)
                if e is not None:  # the planners without it: their figures are planners.json's
                    cell[arm] = e if arm in ahead else {k: e[k] for k in BRIEF}
            for plain, arm in pairs:
                if arm not in cell:
                    continue
                rows = [by[office, n, s, arm] for s in range(seeds) if (office, n, s, arm) in by]
                idle = [x for r in rows for x in r["idle_ms"]]
                kept, again = (sum(r["ahead"][k] for r in rows) for k in (0, 1))
                others = [plain, "sarsa"] + ([pouct_ahead] if arm == guided_ahead else [])
                cell[arm].update({
                    "idle_ms_median": float(np.median(idle)),
                    "idle_ms_p95": float(np.percentile(idle, 95)),
                    "idle_ms_max": float(np.max(idle)),
                    "after_a_command": len(idle),
                    "stood": kept / (kept + again) if kept + again else None,
                    "minus": {o: paired(by, office, n, seeds, o, arm) for o in others
                              if any((office, n, s, o) in by for s in range(seeds))},
                })  # fmt: skip
            cells[f"{office}/{n}"] = cell
    return cells


def verdict(cells: dict, guided_ahead: str, pouct_ahead: str) -> dict:
    from4 = [c for k, c in cells.items() if int(k.split("/")[1]) >= 4 and guided_ahead in c]
    g = [c[guided_ahead] for c in from4]
    over = {o: [c["minus"][o]["mean"] > 0 for c in g if o in c["minus"]]
            for o in ("sarsa", pouct_ahead)}  # fmt: skip
    fails = [c["failed_acts"] <= c["manual_failed_acts"] for c in g]
    out = {
        guided_ahead: {
            "cells_from_n4": len(g),
            "cells_faster_than_sarsa": int(sum(over["sarsa"])),
            "cells_faster_than_pouct_ahead": int(sum(over[pouct_ahead])),
            "faster_than_both_met": bool(g) and all(over["sarsa"]) and all(over[pouct_ahead]),
            "cells_failed_acts_within_manual": int(sum(fails)),
            "failed_acts_met": bool(g) and all(fails),
        }
    }
    for arm in (guided_ahead, pouct_ahead):
        p95 = [c[arm]["idle_ms_p95"] for c in cells.values() if arm in c]
        out.setdefault(arm, {})
        out[arm]["idle_p95_ms_worst_cell"] = float(max(p95)) if p95 else None
        out[arm]["idle_met"] = bool(p95) and max(p95) <= TARGETS["idle_p95_ms_max"]
    return out


def plot(out, plt):
    fig, axes = plt.subplots(1, 2, figsize=(13, 4.5), sharey=True)
    for ax, office in zip(axes, sweep.OFFICES):
        manual_minus_bars(ax, out["cells"], office, list(out["config"]["arms"]))
    return fig


def main() -> None:
    one_thread()
    ap = parser(__doc__, quick=False)
    ap.add_argument("--seeds", type=int, default=FULL["seeds"], help="seeds per office and size")
    ap.add_argument("--budget-s", type=float, default=FULL["budget_s"],
                    help="the planners' wall s a decision (charged)")  # fmt: skip
    ap.add_argument("--sizes", default="2,4,6,8,10", help="task counts")
    ap.add_argument(
        "--reuse", default=str(sweep.REFERENCES), help="manual, oracle and sarsa episodes"
    )
    ap.add_argument("--planners", default=str(PLANNERS), help="the planners' own episodes")
    ap.add_argument("--resume", action="store_true", help="go on from the checkpoint")
    ap.add_argument("--markdown", action="store_true", help="print the results table of --out")
    fanout.add_arguments(ap)
    a = ap.parse_args()
    sizes = tuple(int(x) for x in a.sizes.split(","))
    short = [f"{k.replace('_', '')}{getattr(a, k):g}" for k in FULL if getattr(a, k) != FULL[k]]
    short += [f"sizes{a.sizes.replace(',', '')}"] if sizes != sweep.SIZES else []
    out_path = results_path("ahead", a.out, short)
    if a.markdown:
        return print_section(out_path)
    plain = [sweep.guided(a.budget_s, sweep.SHIPPED_WEIGHTS), sweep.pouct(a.budget_s)]
    arms = [sweep.ahead(arm) for arm in plain]
    sha = sweep.file_sha256(sweep.SHIPPED_WEIGHTS)
    by = sweep.references(Path(a.reuse), sweep.SHIPPED_WEIGHTS, sizes, a.seeds)
    theirs = {arm.name for arm in plain}
    by.update({sweep.key(r): r for r in sweep.read_rows(Path(a.planners), sweep.settings())
               if r["filter"] in theirs and r.get("weights_sha256", sha) == sha})  # fmt: skip
    missing = [(o, n, s, x) for o in sweep.OFFICES for n in sizes for s in range(a.seeds)
               for x in theirs if (o, n, s, x) not in by]  # fmt: skip
    if missing:
        sys.exit(f"{a.planners}: no rows for {len(missing)} episodes (e.g. {missing[0]}): run "
                 f"bench/planners.py --guided-s {a.budget_s:g} first")  # fmt: skip
    ckpt = rows_path(out_path, "checkpoint")
    names = {arm.name for arm in arms}
    by.update({sweep.key(r): r for r in sweep.start(ckpt, sweep.settings(), a.resume)
               if r["filter"] in names and r.get("weights_sha256", sha) == sha})  # fmt: skip
    jobs = [(o, n, s, arm) for s in range(a.seeds) for n in sorted(sizes, reverse=True)
            for o in sweep.OFFICES for arm in arms]  # fmt: skip
    t0 = time.perf_counter()
    sweep.run_left(a, jobs, ckpt, by)
    pairs = [(p.name, arm.name) for p, arm in zip(plain, arms)]
    cells = summarise(by, pairs, a.seeds, sizes)
    result = {
        **header("ahead"),
        "command": "python bench/ahead.py " + " ".join(sys.argv[1:]),
        "config": {
            **sweep.settings(),
            "seeds": a.seeds,
            "sizes": list(sizes),
            "offices": list(sweep.OFFICES),
            "arms": {arm.name: arm.policy.describe() for arm in [*plain, *arms]},
        },  # fmt: skip
        "wall_s_this_run": time.perf_counter() - t0,
        "cells": cells,
        "verdict": verdict(cells, *(arm.name for arm in arms)),
        "targets": TARGETS,
    }
    write(rounded(result), out_path, plot)


if __name__ == "__main__":
    main()
