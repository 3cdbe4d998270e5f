"""POUCT's particle count: how many states drawn from the tracker's beliefs a decision's search
starts from, and whether it matters.

Each decision of POUCT (errand.policy.pouct) draws ``num_particles`` states from the tracker's
region probabilities and runs its simulations from states drawn among them, so too few
particles leave unlikely regions out of the search and too many cost drawing time. Three arms
differ in that count alone (``--particles``, the shipped 200 among them) at ``--sims``
simulations a decision (what the shipped 0.5 s budget gives on a quiet core: 1 s gives 4000,
bench/ceiling.py --measure), thinking not charged (the world waits), so the figures are the count's
effect on the decisions, the same on a loaded machine; what the drawing costs is reported
beside them as the median wall ms a decision took. They run the delivery sweep's episodes
(errand_lab.bench.sweep: the same scenarios, world and noise seeds) at n = 4 and 8 in both
offices; the manual policy's and the oracle's episodes are the references checkpoint's
(bench/rows/delivery_references.checkpoint.jsonl.gz). Per cell and arm: the total completion
time, the share of the oracle's gap captured (errand_lab.bench.tables.against_references), and
the paired difference from the shipped count with its 95 % interval.

    python bench/pouct_particles.py [--seeds 8] [--sims 2000] [--particles 25 200 1000]
                                    [--resume] [--workers 2]

With the committed settings it writes bench/results/pouct_particles.json and .png (its episodes
in bench/rows/pouct_particles.checkpoint.jsonl, packed beside it as .gz); with others, under
runs/bench/ (errand_lab.bench.results' rule).
"""

from __future__ import annotations

import sys
import time
from pathlib import Path

import numpy as np

from errand.policy.pouct import PouctConfig
from errand.policy.spec import PolicySpec
from errand_lab import fanout
from errand_lab.bench import sweep
from errand_lab.bench.results import (
    header,
    one_thread,
    parser,
    results_path,
    rounded,
    rows_path,
    write,
)
from errand_lab.bench.tables import against_references, paired

FULL = {"seeds": 8, "sims": 2000, "particles": [25, 200, 1000]}
SHIPPED = PouctConfig().num_particles
SIZES = (4, 8)


def arm(sims: int, particles: int) -> sweep.Arm:
    """POUCT at ``sims`` simulations and ``particles`` particles a decision, not charged."""
    cfg = PouctConfig(planning_time_s=0.0, num_sims=sims, num_particles=particles)
    return sweep.Arm(f"pouct#{sims}/p{particles}/free", PolicySpec("pouct", pouct=cfg),
                     charge=False)  # fmt: skip


def summarise(by: dict, arms: dict, seeds: int) -> dict:
    rng = np.random.default_rng(0)
    base = arms.get(SHIPPED)
    cells = {}
    for office in sweep.OFFICES:
        for n in SIZES:
            cell = {}
            for p, a in arms.items():
                e = against_references(by, office, n, seeds, a.name, rng)
                if e is None:
                    continue
                if base is not None and p != SHIPPED:
                    # this count - the shipped one: negative, this count finished sooner
                    e["minus_shipped_s"] = paired(by, office, n, seeds, a.name, base.name)
                cell[str(p)] = e
            cells[f"{office}/{n}"] = cell
    return cells


def plot(out, plt):
    cells = out["cells"]
    names = list(cells)
    counts = [str(p) for p in out["config"]["particles"]]
    fig, ax = plt.subplots(figsize=(9, 4))
    x = np.arange(len(names))
    w = 0.8 / len(counts)
    for i, p in enumerate(counts):
        m = [cells[c][p]["share_captured"] if p in cells[c] else np.nan for c in names]
        ci = [cells[c][p]["share_ci95"] if p in cells[c] else [None, None] for c in names]
        m = [np.nan if v is None else v for v in m]  # no share where manual ties the oracle
        ok = [ci[j][0] is not None and np.isfinite(m[j]) for j in range(len(names))]
        lo = [m[j] - ci[j][0] if ok[j] else 0 for j in range(len(names))]
        hi = [ci[j][1] - m[j] if ok[j] else 0 for j in range(len(names))]
        ax.bar(x + (i - (len(counts) - 1) / 2) * w, m, w, yerr=[lo, hi], capsize=2,
               label=f"{p} particles")  # fmt: skip
    ax.axhline(0, color="k", lw=0.8)
    ax.set_xticks(x, names)
    ax.set_ylabel("share of the oracle's gap (95 % interval)")
    ax.set_title(f"POUCT at {out['config']['sims']} simulations a decision, by particle count "
                 f"({out['config']['seeds']} seeds, thinking not charged)")  # fmt: skip
    ax.legend(fontsize=8)
    return fig


def main() -> None:
    one_thread()
    ap = parser(__doc__, quick=False)
    ap.add_argument("--seeds", type=int, default=FULL["seeds"], help="seeds per office and size")
    ap.add_argument("--sims", type=int, default=FULL["sims"], help="simulations a decision")
    ap.add_argument("--particles", type=int, nargs="+", default=FULL["particles"],
                    help="particle counts, one arm each")  # fmt: skip
    ap.add_argument(
        "--reuse", default=str(sweep.REFERENCES), help="the manual and oracle episodes"
    )
    ap.add_argument("--resume", action="store_true", help="go on from the checkpoint")
    fanout.add_arguments(ap)
    a = ap.parse_args()
    if a.seeds < 2 or a.sims < 1 or min(a.particles) < 1:
        ap.error("--seeds must be >= 2, --sims >= 1 and every --particles >= 1")
    short = [k + ("-".join(map(str, v)) if isinstance(v, list) else str(v))
             for k, v in ((k, getattr(a, k)) for k in FULL) if v != FULL[k]]  # fmt: skip
    out_path = results_path("pouct_particles", a.out, short)
    arms = {p: arm(a.sims, p) for p in a.particles}
    by = sweep.references(Path(a.reuse), sweep.SHIPPED_WEIGHTS, SIZES, a.seeds)
    ckpt = rows_path(out_path, "checkpoint")
    names = {x.name for x in arms.values()}
    by.update({sweep.key(r): r for r in sweep.start(ckpt, sweep.settings(), a.resume)
               if r["filter"] in names})  # fmt: skip
    jobs = [(o, n, s, x) for s in range(a.seeds) for n in sorted(SIZES, reverse=True)
            for o in sweep.OFFICES for x in arms.values()]  # fmt: skip
    t0 = time.perf_counter()
    sweep.run_left(a, jobs, ckpt, by)
    result = {
        **header("pouct_particles"),
        "command": "python bench/pouct_particles.py " + " ".join(sys.argv[1:]),
        "config": {
            **sweep.settings(),
            "seeds": a.seeds,
            "sims": a.sims,
            "particles": a.particles,
            "shipped_particles": SHIPPED,
            "sizes": list(SIZES),
            "offices": list(sweep.OFFICES),
            "arms": {
                x.name: f"{x.policy.describe()}, {p} particles, thinking not charged"
                for p, x in arms.items()
            },  # fmt: skip
        },
        # a run cut short of FULL and written to bench/results with --out says so here
        "short_of_full": short,
        "full": FULL,
        "wall_s_this_run": time.perf_counter() - t0,
        "cells": summarise(by, arms, a.seeds),
    }
    write(rounded(result), out_path, plot)


if __name__ == "__main__":
    main()
