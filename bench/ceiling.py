"""The belief-space ceiling: how good decisions from the tracker's beliefs can be, measured with
the planners at large budgets and their thinking **not** charged (the world waits while they
think).

Two planners on the tracker's beliefs, each at the simulation count a decision's wall-second
budget gives on a quiet core of this machine (``--measure`` prints them; FULL holds what it
measured): the rollout planner (errand.policy.rollout; draws a candidate) and POUCT in the
calibrated model (errand.policy.pouct; simulations a decision), at the 1 s tier on ``--seeds``
seeds of the delivery sweep's scenarios (errand_lab.bench.sweep: both offices, n = 2, 4, 6, 8)
at the 5 s tier on ``--seeds-5s``, and at the 20 s tier on ``--seeds-20s`` seeds of two cells
(CELLS_20S) to see whether a larger budget still helps: the **climb**, each planner's mean at
1, 5 and 20 s on the seeds all three ran, and the paired differences 5 s - 1 s and 20 s - 5 s
with their intervals. The **belief-space reference** of a cell is the arm with
the lowest mean completion time on ``--select-seeds`` separate seeds (300 on, which no reported
figure uses), then reported on the reported seeds.

The manual policy's, the oracle's and the shipped weights' (Smoothed Sarsa's) episodes are the
references checkpoint's (bench/rows/delivery_references.checkpoint.jsonl.gz, the same scenarios);
the manual policy's episodes on the selection seeds, and the planners', run here, checkpointed in
``ceiling.checkpoint.jsonl`` (``--resume``). Per office and size: each arm against manual and the
oracle (errand_lab.bench.tables.against_references), the reference's share of the oracle's gap
with its interval, and Smoothed Sarsa's share of the reference's gap over manual
((manual - sarsa) / (manual - reference), paired, bootstrap interval).

    python bench/ceiling.py [--seeds 20] [--seeds-5s 10] [--seeds-20s 5] [--tiers 1s,5s,20s]
                            [--resume] [--workers 2]
    python bench/ceiling.py --measure     # the sample counts of 1 s and 5 s on this machine
"""

from __future__ import annotations

import sys
import time
from pathlib import Path

import numpy as np

from errand_lab import episode as lab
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
from errand_lab.bench.tables import against_references
from errand_lab.stats import bootstrap_share, mean_ci95

#: Budgets a decision: what 1 s and 5 s of a quiet core gave (``--measure``): the rollout
#: planner's draws a candidate, POUCT's simulations; 20 s is four times 5 s (as 5 s is five
#: times 1 s: the counts grow with the time, ``--measure``).
BUDGETS = {
    "1s": {"rollout": 184, "pouct": 4000},
    "5s": {"rollout": 920, "pouct": 20000},
    "20s": {"rollout": 3680, "pouct": 80000},
}
FULL = {"seeds": 20, "seeds_5s": 10, "seeds_20s": 5, "select_seeds": 5, "tiers": "1s,5s,20s"}
#: The cells of the 20 s tier: n = 4 in both offices, where the 5 s tier's first seeds did not
#: beat the 1 s tier's.
CELLS_20S = (("default", 4), ("twin_corridor", 4))
SIZES = (2, 4, 6, 8)
SELECT_FROM = 300


def arms_of(tier: str) -> list[sweep.Arm]:
    b = BUDGETS[tier]
    return [sweep.rollout_samples(b["rollout"], f"rollout@{tier}/free"),
            sweep.pouct_sims(b["pouct"], name=f"pouct@{tier}/free")]  # fmt: skip


def measure() -> None:
    """The draws (rollout) and simulations (POUCT) a decision gets in 1 s of wall time, over
    the decisions of one episode per office at n = 4 and 8 (selection seeds)."""
    from errand.policy.pouct import PouctConfig
    from errand.policy.rollout import RolloutConfig
    from errand.policy.spec import PolicySpec

    specs = {
        "rollout": PolicySpec("rollout", rollout=RolloutConfig(planning_time_s=1.0,
                                                               num_samples=100_000)),
        "pouct": PolicySpec("pouct", pouct=PouctConfig(planning_time_s=1.0)),
    }  # fmt: skip
    for name, spec in specs.items():
        counts = []
        for office in sweep.OFFICES:
            for n in (4, 8):
                ep = lab.make_episode(office, seed=SELECT_FROM, n_tasks=n,
                                      physics_dt=sweep.PHYSICS_DT)  # fmt: skip
                out = lab.run_spec(ep, spec, rng=np.random.default_rng([SELECT_FROM, n]),
                                   policy_rng=np.random.default_rng(0), charge_thinking=False,
                                   time_limit_s=sweep.TIME_LIMIT_S)  # fmt: skip
                for d in out.result.decisions:
                    v = d.contributions["values"]
                    counts.append(v[0][1] if name == "rollout" else sum(x[1] for x in v))
        print(
            f"{name}: {np.median(counts):.0f} a second (median of {len(counts)} decisions; "
            f"p10 {np.percentile(counts, 10):.0f}, p90 {np.percentile(counts, 90):.0f})"
        )


def best_on_selection(by: dict, office: str, n: int, names: list[str], seeds) -> str | None:
    """The arm of ``names`` with the lowest mean completion time on ``seeds`` (all ran)."""
    means = {}
    for a in names:
        rows = [by.get((office, n, s, a)) for s in seeds]
        if all(rows):
            means[a] = float(np.mean([r["total_s"] for r in rows]))
    return min(means, key=means.get) if means else None


def summarise(by: dict, tiers: dict, sizes, select) -> dict:
    rng = np.random.default_rng(0)
    cells = {}
    for office in sweep.OFFICES:
        for n in sizes:
            cell = {"arms": {}}
            for tier, (arms, seeds) in tiers.items():
                for arm in arms:
                    e = against_references(by, office, n, seeds, arm.name, rng)
                    if e is not None:
                        e["tier"] = tier
                        cell["arms"][arm.name] = e
            e = against_references(by, office, n, tiers["1s"][1], "sarsa", rng)
            if e is not None:
                cell["arms"]["sarsa"] = e
            names = [a.name for a in tiers["1s"][0]]
            chosen = best_on_selection(by, office, n, names, select)
            cell["selection"] = {
                a: mean_ci95([by[office, n, s, a]["total_s"] for s in select
                              if (office, n, s, a) in by]) for a in ["region", *names]
            }  # fmt: skip
            cell["reference"] = chosen
            if chosen is not None and chosen in cell["arms"]:
                ss = [
                    s
                    for s in range(tiers["1s"][1])
                    if all((office, n, s, a) in by for a in ("region", "sarsa", chosen))
                ]
                t = {a: np.array([by[office, n, s, a]["total_s"] for s in ss])
                     for a in ("region", "sarsa", chosen)}  # fmt: skip
                ref = t[chosen]
                cell["sarsa_share_of_reference_gap"] = {
                    "pairs": len(ss),
                    "reference_gap_s": mean_ci95(t["region"] - ref),
                    "share": float((t["region"].mean() - t["sarsa"].mean())
                                   / (t["region"].mean() - ref.mean()))
                    if t["region"].mean() != ref.mean() else None,
                    "share_ci95": bootstrap_share(t["region"], t["sarsa"], ref, rng),
                }  # fmt: skip
            cells[f"{office}/{n}"] = cell
    return cells


def climb(by: dict, seeds: int) -> dict:
    """Per 20 s cell and planner: the mean total at each tier on the seeds below ``seeds`` that
    all three tiers ran, and the paired differences 5 s - 1 s and 20 s - 5 s (negative: the
    larger budget finished sooner)."""
    out = {}
    for office, n in CELLS_20S:
        for planner in ("rollout", "pouct"):
            names = {t: f"{planner}@{t}/free" for t in BUDGETS}
            ss = [s for s in range(seeds) if all((office, n, s, a) in by for a in names.values())]
            if not ss:
                continue
            t = {k: np.array([by[office, n, s, a]["total_s"] for s in ss])
                 for k, a in names.items()}  # fmt: skip
            out[f"{office}/{n}/{planner}"] = {
                "seeds": ss,
                "total_s": {k: float(v.mean()) for k, v in t.items()},
                "5s_minus_1s": mean_ci95(t["5s"] - t["1s"]),
                "20s_minus_5s": mean_ci95(t["20s"] - t["5s"]),
                "20s_minus_1s": mean_ci95(t["20s"] - t["1s"]),
            }
    return out


def plot(out, plt):
    fig, axes = plt.subplots(1, 2, figsize=(13, 4.5), sharey=True)
    for ax, office in zip(axes, sweep.OFFICES):
        keys = [k for k in out["cells"] if k.startswith(office + "/")]
        ns = [k.split("/")[1] for k in keys]
        series = {"sarsa": [], "reference": []}
        for k in keys:
            c = out["cells"][k]
            for name, arm in (("sarsa", "sarsa"), ("reference", c["reference"])):
                e = c["arms"].get(arm) if arm else None
                series[name].append(
                    (e["share_captured"], *(e["share_ci95"] or [None, None]))
                    if e and e["share_captured"] is not None
                    else (np.nan, None, None)
                )
        for i, (name, vals) in enumerate(series.items()):
            m = np.array([v[0] for v in vals], dtype=float)
            lo = [v[0] - v[1] if v[1] is not None else 0 for v in vals]
            hi = [v[2] - v[0] if v[2] is not None else 0 for v in vals]
            x = np.arange(len(ns)) + (i - 0.5) * 0.35
            label = "belief-space reference" if name == "reference" else "Smoothed Sarsa"
            ax.bar(x, m, 0.35, yerr=[lo, hi], capsize=2, label=label)
        ax.axhline(0, color="k", lw=0.8, label="manual")
        ax.axhline(1, color="k", lw=0.8, ls="--", label="oracle")
        ax.set_xticks(range(len(ns)), [f"n = {n}" for n in ns])
        ax.set(title=f"{office}: share of the oracle's gap (95 % interval)", ylabel="share")
        ax.legend(fontsize=8)
    return fig


def main() -> None:
    one_thread()
    ap = parser(__doc__, quick=False)
    ap.add_argument("--seeds", type=int, default=FULL["seeds"], help="seeds of the 1 s tier")
    ap.add_argument("--seeds-5s", type=int, default=FULL["seeds_5s"], help="of the 5 s tier")
    ap.add_argument("--seeds-20s", type=int, default=FULL["seeds_20s"],
                    help="of the 20 s tier (its two cells)")  # fmt: skip
    ap.add_argument("--select-seeds", type=int, default=FULL["select_seeds"],
                    help="seeds (from 300) the reference is chosen on")  # fmt: skip
    ap.add_argument("--tiers", default=FULL["tiers"], help="budget tiers to run (1s,5s,20s)")
    ap.add_argument(
        "--reuse", default=str(sweep.REFERENCES), help="manual, oracle and sarsa episodes"
    )
    ap.add_argument("--resume", action="store_true", help="go on from the checkpoint")
    ap.add_argument("--measure", action="store_true", help="print 1 s's sample counts")
    ap.add_argument("--markdown", action="store_true", help="print the results table of --out")
    fanout.add_arguments(ap)
    a = ap.parse_args()
    if a.measure:
        return measure()
    chosen_tiers = [t for t in a.tiers.split(",") if t]
    if "1s" not in chosen_tiers or any(t not in BUDGETS for t in chosen_tiers):
        sys.exit(f"--tiers {a.tiers}: give 1s and any of {', '.join(BUDGETS)}")
    short = [f"{k.replace('_', '')}{getattr(a, k)}" for k in FULL if getattr(a, k) != FULL[k]]
    out_path = results_path("ceiling", a.out, short)
    if a.markdown:
        return print_section(out_path)
    seeds_of = {"1s": a.seeds, "5s": a.seeds_5s, "20s": a.seeds_20s}
    tiers = {t: (arms_of(t), seeds_of[t]) for t in chosen_tiers}
    select = list(range(SELECT_FROM, SELECT_FROM + a.select_seeds))
    by = sweep.references(Path(a.reuse), sweep.SHIPPED_WEIGHTS, SIZES, a.seeds)
    ckpt = rows_path(out_path, "checkpoint")
    names = {arm.name for arms, _ in tiers.values() for arm in arms} | {"region"}
    by.update({sweep.key(r): r for r in sweep.start(ckpt, sweep.settings(), a.resume)
               if r["filter"] in names})  # fmt: skip
    # the selection first (it names the reference), then each tier, largest n first
    jobs = [(o, n, s, arm) for s in select for n in sorted(SIZES, reverse=True)
            for o in sweep.OFFICES for arm in [sweep.MANUAL, *tiers["1s"][0]]]  # fmt: skip
    for tier, (arms, seeds) in tiers.items():
        cells = CELLS_20S if tier == "20s" else [(o, n) for n in sorted(SIZES, reverse=True)
                                                 for o in sweep.OFFICES]  # fmt: skip
        jobs += [(o, n, s, arm) for s in range(seeds) for o, n in cells for arm in arms]
    t0 = time.perf_counter()
    sweep.run_left(a, jobs, ckpt, by)
    result = {
        **header("ceiling"),
        "command": "python bench/ceiling.py " + " ".join(sys.argv[1:]),
        "config": {
            **sweep.settings(),
            "budgets": {t: BUDGETS[t] for t in tiers},
            "seeds": {t: s for t, (_, s) in tiers.items()},
            "cells_20s": [f"{o}/{n}" for o, n in CELLS_20S],
            "select_seeds": select,
            "sizes": list(SIZES),
            "offices": list(sweep.OFFICES),
            "arms": {
                arm.name: arm.policy.describe() + ", thinking not charged"
                for arms, _ in tiers.values()
                for arm in arms
            },
        },  # fmt: skip
        # a run cut short of FULL and written to bench/results with --out says so here
        "short_of_full": short,
        "full": FULL,
        "wall_s_this_run": time.perf_counter() - t0,
        "cells": summarise(by, tiers, SIZES, select),
        **({"climb": climb(by, a.seeds_20s)} if "20s" in tiers else {}),
    }
    write(rounded(result), out_path, plot)


if __name__ == "__main__":
    main()
