"""The learned policy against its references: weights files side by side, on the same
seeded scenarios as ``bench/delivery.py``'s, with the manual policy and the ground-truth oracle.

Each ``--arm NAME=WEIGHTS`` is Smoothed Sarsa, greedy, with those weights (in the state mode the
file was trained in), on the region filter. Per office and size: its total completion time
[95 %], the paired difference manual - arm [95 %], the share of the oracle's gap it captures,
(manual - arm) / (manual - oracle), with a bootstrap interval over the seeds, failed pick-ups and
deliveries per episode beside manual's, and the wall time of a decision (median, p95). Two sets
of scenarios:

- the shipped offices (default, twin_corridor), n = 2, 4, 6, 8, 10, ``--seeds`` per size;
- ``--unseen-offices`` generated offices that no training run draws (training's generated offices
  have seeds below 10^6; these are generated-2000000, generated_two_sided-2000001,
  generated-2000002, ..., the two layouts in turn), n = 4 and 8, ``--unseen-seeds`` per size.

Episodes are the delivery sweep's (errand_lab.bench.sweep: the same scenario, seeds, particles,
physics step and time limit as bench/delivery.py), so its manual and oracle rows are these:
``--reuse CHECKPOINT`` (a ``delivery.py`` checkpoint, or its packed ``.gz``) takes them from there
instead of running them again, and its learned arm's episodes too for the arm of the same weights
file. Every episode this bench runs goes to its checkpoint (``learned_policy.checkpoint.jsonl``),
an arm's rows tagged with its weights file's SHA-256 (a changed file's rows are run again);
``--resume`` goes on from it.

The targets: in both shipped offices at every n, a share >= 60 % with the
interval of manual - arm above zero, and failed acts no more than manual's; in every unseen
office and size faster than manual on average, and a share >= 40 % averaged over them; decision
p95 < 20 ms. Only a run of the full settings (FULL) writes bench/results/learned_policy.json and
.png; any other writes under runs/bench/ (errand_lab.bench.results' rule).

    python bench/learned_policy.py --arm shipped=config/policy/learned.yaml \\
        --arm v2=config/policy/candidate.yaml [--seeds N] [--unseen-offices K] \\
        [--unseen-seeds M] [--reuse bench/rows/delivery_references.checkpoint.jsonl.gz] \\
        [--workers W] [--resume] [--quick] [--markdown]
"""

from __future__ import annotations

import sys
import time
from pathlib import Path

import numpy as np
from errand_lab import fanout
from errand_lab.bench import sweep
from errand_lab.bench.results import (
    RESULTS,
    header,
    one_thread,
    parser,
    print_section,
    results_path,
    rows_path,
    write,
)
from errand_lab.bench.tables import against_references
from errand_lab.stats import yerr

SHIPPED = sweep.OFFICES
SIZES = sweep.SIZES
UNSEEN_SIZES = (4, 8)
#: The first unseen generated office: training draws generated offices' seeds below 10^6, and
#: bench/delivery.py's own unseen office is generated-1000003.
UNSEEN_BASE = 2_000_000
MANUAL, ORACLE = sweep.MANUAL.name, "oracle"  # the row names the sweep gives them
FULL = {"seeds": 100, "unseen_offices": 5, "unseen_seeds": 30}
TARGETS = {"share_shipped_min": 0.60, "share_unseen_mean_min": 0.40, "decide_ms_p95_max": 20.0}


def unseen_offices(k: int) -> list[str]:
    """``k`` generated offices of seeds UNSEEN_BASE, UNSEEN_BASE + 1, ..., the layouts in turn
    (rooms north of a corridor; rooms on both sides of one)."""
    kinds = ("generated", "generated_two_sided")
    return [f"{kinds[i % 2]}-{UNSEEN_BASE + i}" for i in range(k)]


# ---------------------------------------------------------------- rows
def arm_rows(rows, shas: dict) -> dict:
    """Checkpoint rows by key: manual and oracle rows, and each arm's rows run with its current
    weights (``shas``: arm -> SHA-256; a ``delivery.py`` checkpoint's learned-arm rows count as
    the arm whose file they were run with)."""
    by_sha = {sha: arm for arm, sha in shas.items()}
    out = {}
    for r in rows:
        arm = r["filter"]
        if arm == "sarsa":  # delivery.py's learned arm: an arm's, if the same file
            arm = by_sha.get(r.get("weights_sha256"), "")
            r = {**r, "filter": arm}
        if arm in (MANUAL, ORACLE) or (arm in shas and r.get("weights_sha256") == shas[arm]):
            out[sweep.key(r)] = r
    return out


# ---------------------------------------------------------------- summary
def cell(by: dict, office: str, n: int, seeds: int, arms: list[str], rng) -> dict:
    """Each arm against manual and the oracle on the seeds all three ran."""
    cells = {arm: against_references(by, office, n, seeds, arm, rng) for arm in arms}
    return {arm: c for arm, c in cells.items() if c is not None}


def summarise(by: dict, arms: list[str], a) -> dict:
    rng = np.random.default_rng(0)
    shipped = {o: {str(n): cell(by, o, n, a.seeds, arms, rng) for n in a.sizes} for o in SHIPPED}
    unseen = {o: {str(n): cell(by, o, n, a.unseen_seeds, arms, rng) for n in UNSEEN_SIZES}
              for o in unseen_offices(a.unseen_offices)}  # fmt: skip
    verdict = {}
    for arm in arms:
        cells = [c[arm] for per in shipped.values() for c in per.values() if arm in c]
        ucells = [c[arm] for per in unseen.values() for c in per.values() if arm in c]
        shares = [c["share_captured"] for c in ucells if c["share_captured"] is not None]
        p95 = [c["decide_ms_p95"] for c in cells + ucells if c["decide_ms_p95"] is not None]
        share_ok = [c["share_captured"] is not None
                    and c["share_captured"] >= TARGETS["share_shipped_min"]
                    and (c["manual_minus_s"]["ci95"][0] or 0) > 0 for c in cells]  # fmt: skip
        fails_ok = [c["failed_acts"] <= c["manual_failed_acts"] for c in cells]
        faster = [c["manual_minus_s"]["mean"] > 0 for c in ucells]
        mean_share = float(np.mean(shares)) if shares else None
        unseen_ok = bool(ucells) and all(faster) and (mean_share or 0) >= TARGETS[
            "share_unseen_mean_min"]  # fmt: skip
        verdict[arm] = {
            "share_min_shipped": min(
                (c["share_captured"] for c in cells if c["share_captured"] is not None),
                default=None,
            ),
            "share_shipped_met": bool(cells) and all(share_ok),
            "failed_acts_met": bool(cells) and all(fails_ok),
            "unseen_faster_in": int(sum(faster)),
            "unseen_cells": len(ucells),
            "unseen_share_mean": mean_share,
            "unseen_met": unseen_ok,
            "decide_ms_p95_max": max(p95) if p95 else None,
        }
    return {"shipped_offices": shipped, "unseen_offices": unseen, "verdict": verdict}


def plot(out, plt):
    arms = list(out["verdict"])
    fig, axes = plt.subplots(1, 3, figsize=(15, 4))
    for j, office in enumerate(SHIPPED):
        ax = axes[j]
        for i, arm in enumerate(arms):
            per = out["shipped_offices"][office]
            ns = [int(n) for n, c in per.items()
                  if arm in c and c[arm]["share_captured"] is not None]  # fmt: skip
            es = [per[str(n)][arm] for n in ns]
            y = [100 * e["share_captured"] for e in es]
            lo = [100 * (e["share_captured"] - (e["share_ci95"][0] or e["share_captured"]))
                  for e in es]  # fmt: skip
            hi = [100 * ((e["share_ci95"][1] or e["share_captured"]) - e["share_captured"])
                  for e in es]  # fmt: skip
            ax.errorbar(np.array(ns) + 0.15 * (i - (len(arms) - 1) / 2), y, yerr=[lo, hi],
                        marker="o", ms=3, capsize=2, label=arm)  # fmt: skip
        ax.axhline(100 * TARGETS["share_shipped_min"], color="k", ls=":", label="target")
        ax.axhline(0, color="grey", lw=0.5)
        ax.set(xlabel="tasks", ylabel="share of the oracle's gap captured, %", title=office)
        ax.legend(fontsize=8)
    ax = axes[2]
    offices = list(out["unseen_offices"])
    for i, arm in enumerate(arms):
        xs, ys, errs = [], [], []
        for k, office in enumerate(offices):
            for m, n in enumerate(UNSEEN_SIZES):
                e = out["unseen_offices"][office][str(n)].get(arm)
                if e is None:
                    continue
                xs.append(2 * k + m + 0.2 * (i - (len(arms) - 1) / 2))
                ys.append(e["manual_minus_s"]["mean"])
                errs.append(e["manual_minus_s"])
        ax.errorbar(xs, ys, yerr=yerr(errs), ls="none", marker="o", ms=3, capsize=2, label=arm)
    ax.axhline(0, color="k", lw=0.5)
    ax.set_xticks([2 * k + m for k in range(len(offices)) for m in range(len(UNSEEN_SIZES))],
                  [f"{o.split('-')[-1][-2:]}/n{n}" for o in offices for n in UNSEEN_SIZES],
                  rotation=90, fontsize=7)  # fmt: skip
    ax.set(ylabel="manual − arm, s (> 0: faster)", title="unseen generated offices")
    ax.legend(fontsize=8)
    fig.tight_layout()
    return fig


# ---------------------------------------------------------------- main
def short_of_full(a) -> list[str]:
    if a.quick:
        return ["quick"]
    short = [f"seeds{a.seeds}"] if a.seeds < FULL["seeds"] else []
    if a.unseen_offices < FULL["unseen_offices"] or a.unseen_seeds < FULL["unseen_seeds"]:
        short.append(f"unseen{a.unseen_offices}x{a.unseen_seeds}")
    return short


def main() -> None:
    one_thread()  # one BLAS thread here and in the workers forked from here
    ap = parser(__doc__)
    ap.add_argument("--arm", action="append", default=[], metavar="NAME=WEIGHTS",
                    help="a learned arm: its name and weights file (repeatable)")  # fmt: skip
    ap.add_argument("--seeds", type=int, default=FULL["seeds"], help="seeds per size, shipped")
    ap.add_argument("--sizes", default="2,4,6,8,10", help="sizes in the shipped offices")
    ap.add_argument("--unseen-offices", type=int, default=FULL["unseen_offices"],
                    help="unseen generated offices")  # fmt: skip
    ap.add_argument("--unseen-seeds", type=int, default=FULL["unseen_seeds"],
                    help="seeds per size (n = 4, 8) in each unseen office")  # fmt: skip
    ap.add_argument(
        "--reuse",
        action="append",
        default=[],
        metavar="CHECKPOINT",
        help="take manual, oracle and same-weights episodes from a bench/delivery.py checkpoint",
    )
    fanout.add_arguments(ap)
    ap.add_argument("--resume", action="store_true", help="go on from the checkpoint")
    ap.add_argument("--markdown", action="store_true", help="print the results table of --out")
    a = ap.parse_args()
    if a.markdown:
        return print_section(a.out or RESULTS / "learned_policy.json")
    if a.quick:
        a.seeds, a.sizes, a.unseen_offices, a.unseen_seeds = 2, "2,4", 1, 2
    a.sizes = tuple(int(x) for x in str(a.sizes).split(","))
    arms = {}
    for spec in a.arm:
        name, sep, path = spec.partition("=")
        if not sep or not name or not path:
            ap.error(f"--arm {spec!r}: expected NAME=WEIGHTS")
        if name in sweep.RESERVED or name in arms:
            ap.error(f"--arm {spec!r}: the name {name!r} is taken (reserved: "
                     f"{', '.join(sorted(sweep.RESERVED))})")  # fmt: skip
        if not Path(path).is_file():
            ap.error(f"--arm {spec!r}: no such weights file")
        arms[name] = sweep.sarsa(Path(path).resolve(), name)
    if not arms:
        ap.error("give at least one --arm NAME=WEIGHTS")
    if min(a.seeds, a.workers) < 1 or a.unseen_offices < 0 or a.unseen_seeds < 0:
        ap.error("--seeds and --workers must be >= 1, the unseen counts >= 0")
    from errand.policy.weights import WeightsError, load_weights

    for name, arm in arms.items():
        try:
            load_weights(arm.policy.weights)
        except WeightsError as exc:
            ap.error(f"--arm {name}: {exc}")
    shas = {name: arm.weights_sha256 for name, arm in arms.items()}
    cfg = sweep.settings()
    out = results_path("learned_policy", a.out, short_of_full(a))
    ckpt = rows_path(out, "checkpoint")
    done = arm_rows(sweep.start(ckpt, cfg, a.resume), shas)
    reused = {}
    for path in a.reuse:
        p = Path(path)
        if not p.exists() and Path(path + ".gz").exists():
            p = Path(path + ".gz")
        if not p.exists():
            ap.error(f"--reuse {path}: no such checkpoint")
        got = arm_rows(sweep.read_rows(p, cfg, f"--reuse {path}"), shas)
        reused.update({k: r for k, r in got.items() if k not in done})
    cells = [(o, n, a.seeds) for n in sorted(a.sizes, reverse=True) for o in SHIPPED]
    cells += [(o, n, a.unseen_seeds) for n in UNSEEN_SIZES
              for o in unseen_offices(a.unseen_offices)]  # fmt: skip
    compared = [sweep.MANUAL, sweep.oracle(), *arms.values()]
    jobs = [(o, n, s, arm)
            for s in range(max(a.seeds, a.unseen_seeds)) for o, n, k in cells if s < k
            for arm in compared]  # fmt: skip
    have = {**reused, **done}
    todo = [j for j in jobs if sweep.key(j) not in have]
    print(f"{len(jobs)} episodes: {len(done)} from the checkpoint, {len(reused)} reused, "
          f"{len(todo)} to run on {a.workers} workers; checkpoint {ckpt}")  # fmt: skip
    t0 = time.perf_counter()
    with fanout.from_args(a, sweep.quiet_worker) as fan:
        sweep.run(fan, todo, ckpt, have)
    summary = summarise(have, list(arms), a)
    result = {
        **header("learned_policy"),
        "command": "python bench/learned_policy.py " + " ".join(sys.argv[1:]),
        "config": {
            **cfg,
            "seeds": a.seeds,
            "sizes": list(a.sizes),
            "unseen_offices": unseen_offices(a.unseen_offices),
            "unseen_sizes": list(UNSEEN_SIZES),
            "unseen_seeds": a.unseen_seeds,
        },  # fmt: skip
        "arms": {
            name: {"weights": arm.policy.weights, "weights_sha256": arm.weights_sha256}
            for name, arm in arms.items()
        },  # fmt: skip
        "short_of_full": short_of_full(a),
        "episodes_reused": len(reused),
        "wall_s_this_run": time.perf_counter() - t0,
        **summary,
        "targets": TARGETS,
    }
    for arm, v in summary["verdict"].items():
        print(f"{arm}: share min {v['share_min_shipped']}, shipped target met "
              f"{v['share_shipped_met']}, failed acts met {v['failed_acts_met']}, unseen faster "
              f"in {v['unseen_faster_in']}/{v['unseen_cells']} (mean share "
              f"{v['unseen_share_mean']}), p95 {v['decide_ms_p95_max']} ms")  # fmt: skip
    write(result, out, plot)


if __name__ == "__main__":
    main()
