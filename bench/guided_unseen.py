"""The guided planner on offices no training run drew: the five unseen generated offices of
bench/learned_policy.py (generated-2000000, generated_two_sided-2000001, ..., seeds outside the
trainer's range), n = 4 and 8, ``--seeds`` seeds each, at ``--budget-s`` wall seconds a decision
charged to the sim clock, with and without thinking ahead (errand.policy.ahead).

The manual policy's, the oracle's and the shipped weights' (Smoothed Sarsa's, ``shipped``)
episodes are bench/learned_policy.py's (``--reuse``, bench/rows/learned_policy.checkpoint.
jsonl.gz: the same scenarios, seeds and settings); the guided planner's run here, checkpointed in
``guided_unseen.checkpoint.jsonl`` (``--resume``). Per office and size: each arm against manual
and the oracle (errand_lab.bench.tables.against_references) and the guided planner against
Smoothed Sarsa, paired. Target: the guided planner faster than manual in every office x size cell
(the paired mean).

    python bench/guided_unseen.py [--seeds 30] [--budget-s 0.2] [--resume]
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
from errand_lab.bench.tables import against_references
from errand_lab.stats import mean_ci95

FULL = {"seeds": 30, "budget_s": 0.2}
OFFICES = tuple(f"{('generated', 'generated_two_sided')[i % 2]}-{2_000_000 + i}" for i in range(5))
SIZES = (4, 8)
REUSE = ROWS / "learned_policy.checkpoint.jsonl.gz"


def summarise(by: dict, arms: list[str], seeds: int) -> dict:
    rng = np.random.default_rng(0)
    cells = {}
    for office in OFFICES:
        for n in SIZES:
            cell = {}
            for arm in ["shipped", *arms]:
                e = against_references(by, office, n, seeds, arm, rng)
                if e is None:
                    continue
                if arm != "shipped":
                    ss = [s for s in range(seeds)
                          if all((office, n, s, x) in by for x in (arm, "shipped"))]  # fmt: skip
                    e["shipped_minus_s"] = mean_ci95(
                        [by[office, n, s, "shipped"]["total_s"] - by[office, n, s, arm]["total_s"]
                         for s in ss]
                    )  # fmt: skip
                cell[arm] = e
            cells[f"{office}/{n}"] = cell
    verdict = {}
    for arm in arms:
        es = [c[arm] for c in cells.values() if arm in c]
        faster = [e["manual_minus_s"]["mean"] > 0 for e in es]
        verdict[arm] = {
            "cells": len(es),
            "cells_faster_than_manual": int(sum(faster)),
            "faster_every_cell_met": bool(es) and all(faster),
            "cells_faster_than_sarsa": int(sum(e["shipped_minus_s"]["mean"] > 0 for e in es)),
        }
    return {"cells": cells, "verdict": verdict}


def plot(out, plt):
    fig, ax = plt.subplots(figsize=(12, 4.5))
    keys = list(out["cells"])
    arms = ["shipped", *out["config"]["arms"]]
    for i, arm in enumerate(arms):
        m, lo, hi = [], [], []
        for k in keys:
            e = out["cells"][k].get(arm)
            d = e["manual_minus_s"] if e else {"mean": np.nan, "ci95": [None, None]}
            m.append(d["mean"])
            lo.append(d["mean"] - (d["ci95"][0] if d["ci95"][0] is not None else d["mean"]))
            hi.append((d["ci95"][1] if d["ci95"][1] is not None else d["mean"]) - d["mean"])
        w = 0.8 / len(arms)
        ax.bar(np.arange(len(keys)) + (i - (len(arms) - 1) / 2) * w, m, w, yerr=[lo, hi],
               capsize=2, label="Smoothed Sarsa" if arm == "shipped" else arm)  # fmt: skip
    ax.axhline(0, color="k", lw=0.8)
    ax.set_xticks(range(len(keys)), [k.replace("generated", "gen") for k in keys], rotation=30,
                  ha="right", fontsize=8)  # fmt: skip
    ax.set(title="unseen generated offices: manual - arm, paired (95 % interval)", ylabel="s")
    ax.legend(fontsize=8)
    fig.tight_layout()
    return fig


def main() -> None:
    one_thread()
    ap = parser(__doc__, quick=False)
    ap.add_argument("--seeds", type=int, default=FULL["seeds"], help="seeds per office and size")
    ap.add_argument("--budget-s", type=float, default=FULL["budget_s"],
                    help="the guided planner's wall s a decision (charged)")  # fmt: skip
    ap.add_argument("--reuse", default=str(REUSE), help="manual, oracle and shipped episodes")
    ap.add_argument("--resume", action="store_true", help="go on from the checkpoint")
    ap.add_argument("--markdown", action="store_true", help="print the results table of --out")
    fanout.add_arguments(ap)
    a = ap.parse_args()
    short = [f"{k.replace('_', '')}{getattr(a, k):g}" for k in FULL if getattr(a, k) != FULL[k]]
    out_path = results_path("guided_unseen", a.out, short)
    if a.markdown:
        return print_section(out_path)
    guided = sweep.guided(a.budget_s, sweep.SHIPPED_WEIGHTS)
    arms = [guided, sweep.ahead(guided)]
    sha = sweep.file_sha256(sweep.SHIPPED_WEIGHTS)
    by = {sweep.key(r): r for r in sweep.read_rows(Path(a.reuse), sweep.settings())
          if r["filter"] in ("region", "oracle")
          or (r["filter"] == "shipped" and r.get("weights_sha256") == sha)}  # fmt: skip
    refs = ("region", "oracle", "shipped")
    missing = [(o, n, s) for o in OFFICES for n in SIZES for s in range(a.seeds)
               if not all((o, n, s, x) in by for x in refs)]  # fmt: skip
    if missing:
        sys.exit(f"{a.reuse}: no manual / oracle / shipped rows for {len(missing)} episodes "
                 f"(e.g. {missing[0]}): run bench/learned_policy.py first")  # fmt: skip
    ckpt = rows_path(out_path, "checkpoint")
    names = {arm.name for arm in arms}
    by.update({sweep.key(r): r for r in sweep.start(ckpt, sweep.settings(), a.resume)
               if r["filter"] in names and r.get("weights_sha256", sha) == sha})  # fmt: skip
    jobs = [(o, n, s, arm) for s in range(a.seeds) for n in sorted(SIZES, reverse=True)
            for o in OFFICES for arm in arms]  # fmt: skip
    t0 = time.perf_counter()
    sweep.run_left(a, jobs, ckpt, by)
    result = {
        **header("guided_unseen"),
        "command": "python bench/guided_unseen.py " + " ".join(sys.argv[1:]),
        "config": {
            **sweep.settings(),
            "seeds": a.seeds,
            "sizes": list(SIZES),
            "offices": list(OFFICES),
            "arms": {arm.name: arm.policy.describe() for arm in arms},
        },  # fmt: skip
        "wall_s_this_run": time.perf_counter() - t0,
        **summarise(by, [arm.name for arm in arms], a.seeds),
    }
    write(rounded(result), out_path, plot)


if __name__ == "__main__":
    main()
