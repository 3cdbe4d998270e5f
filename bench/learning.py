"""Smoothed Sarsa's learning: training cost, and Smoothed Sarsa against plain Sarsa (k = 0) and
against the smoothed belief as the state, on the same budget and seeds.

Each arm is one ``./errand train policy`` run, deterministic for its seed and worker count; the
arms differ only in ``--k`` / ``--state-mode``. This script reads their run directories'
``curve.json`` (every evaluation point: the greedy policy's per-scenario total completion times on
the trainer's fixed evaluation scenarios, its weights, the wall time so far) and reports:

- the learning curves (mean total completion time against training episodes), beside the manual
  policy on the same evaluation scenarios;
- the training cost: the first evaluation point within 2 % of the run's final value, its episodes
  and wall time, and whether the curve stays within 2 % from there;
- the final weights of every arm, and the manual policy, on ``--seeds`` fresh seeded scenarios
  per size (n = 2, 4, 6; scenario seeds no evaluation point used), paired: mean total completion
  time and 95 % intervals, and each arm against Smoothed Sarsa.

    python bench/learning.py --run smoothed=runs/train-s400 --run sarsa_k0=runs/train-k0 \\
        --run belief=runs/train-belief [--main runs/train-learned] [--seeds 10] [--out FILE]

With 10 seeds or more it writes bench/results/learning.json and .png; with fewer,
runs/bench/learning-seedsN.json (errand_lab.bench.results' rule).
"""

from __future__ import annotations

import json
import sys
import time
from pathlib import Path

import numpy as np
from errand_lab import fanout
from errand_lab.bench.results import header, parser, results_path, write
from errand_lab.stats import mean_ci95, yerr

SIZES = (2, 4, 6)
WITHIN = 0.02
#: Fresh scenario seeds per size of the committed figures; a run with fewer writes under
#: runs/bench/ (errand_lab.bench.results' rule).
SEEDS = 10


def training_cost(curve: list[dict]) -> dict:
    final = curve[-1]["mean_total_s"]
    means = [c["mean_total_s"] for c in curve]
    first = next(i for i, m in enumerate(means) if abs(m - final) <= WITHIN * final)
    stays = all(abs(m - final) <= WITHIN * final for m in means[first:])
    c = curve[first]
    return {
        "final_mean_total_s": final,
        "episodes_to_within_2pct": c["episode"],
        "wall_s_to_within_2pct": c.get("wall_s"),
        "stays_within_2pct_after": stays,
        "episodes": curve[-1]["episode"],
        "wall_s": curve[-1].get("wall_s"),
    }


def run_summary(curve_json: dict) -> dict:
    """A run's evaluation points (without their weights and per-scenario totals), the manual
    policy on the same scenarios, and its training cost."""
    points = [{"episode": p["episode"], "mean_total_s": p["mean_total_s"],
               "wall_s": p.get("wall_s")} for p in curve_json["curve"]]  # fmt: skip
    return {"curve": points, "manual_on_training_eval_s": curve_json["manual"]["mean_total_s"],
            "training_cost": training_cost(curve_json["curve"])}  # fmt: skip


def eval_job(job) -> float:
    spec, weights, settings, policy = job
    from errand_lab.train_policy import EpisodeJob, EpisodeSpec, run_job, settings_from

    settings = settings_from(settings)
    arm = settings.policy_spec(weights if policy == "sarsa" else None)
    return run_job(EpisodeJob(EpisodeSpec(**spec), settings, arm))["total_s"]


def main():
    ap = parser(__doc__, quick=False)
    ap.add_argument(
        "--run", action="append", required=True, help="ARM=RUN_DIR (first: the reference)"
    )
    ap.add_argument("--main", help="the shipped weights' run dir (its curve and training cost)")
    ap.add_argument("--seeds", type=int, default=SEEDS, help="evaluation scenarios per size")
    fanout.add_arguments(ap)
    a = ap.parse_args()
    path = results_path("learning", a.out, [f"seeds{a.seeds}"] if a.seeds < SEEDS else [])
    arms = dict(r.split("=", 1) for r in a.run)
    curves = {k: json.loads((Path(v) / "curve.json").read_text()) for k, v in arms.items()}
    if a.main:
        main_curve = json.loads((Path(a.main) / "curve.json").read_text())
    ref = next(iter(arms))
    settings = curves[ref]["settings"]
    specs = [
        {"office": ("default", "twin_corridor")[i % 2], "gen_seed": 0, "n": n,
         "scenario_seed": 700_000 + i, "episode_seed": 600_000 + 10 * i + n}
        for i in range(a.seeds) for n in SIZES
    ]  # fmt: skip
    t0 = time.perf_counter()
    jobs = [(s, None, settings, "manual") for s in specs]
    from errand.policy.weights import full_weights

    for arm, c in curves.items():
        st = c["settings"]
        w = list(full_weights(c["curve"][-1]["weights"]))  # a run of 14 features, too
        jobs += [(s, w, st, "sarsa") for s in specs]
    with fanout.from_args(a) as fan:
        totals = fan.map(eval_job, jobs)
    per = {"manual": totals[: len(specs)]}
    for i, arm in enumerate(curves):
        per[arm] = totals[(i + 1) * len(specs) : (i + 2) * len(specs)]
    final = {k: {"total_s": mean_ci95(v)} for k, v in per.items()}
    for arm in per:
        if arm != ref:
            final[arm][f"minus_{ref}_s"] = mean_ci95(np.subtract(per[arm], per[ref]))
    out = {
        **header("learning"),
        "command": "python bench/learning.py " + " ".join(sys.argv[1:]),
        "evaluation": {
            "scenarios": len(specs),
            "sizes": list(SIZES),
            "seeds": a.seeds,
            "offices": ["default", "twin_corridor"],
        },  # fmt: skip
        "arms": {
            arm: {
                "run_dir": arms[arm],
                "k": c["settings"]["k"],
                "state_mode": c["settings"]["state_mode"],
                **run_summary(c),
            }
            for arm, c in curves.items()
        },
        "final_paired": final,
        "wall_s": time.perf_counter() - t0,
    }
    if a.main:
        out["main_run"] = {
            "run_dir": a.main,
            **run_summary(main_curve),
        }
    for arm, v in final.items():
        extra = "".join(f", {k} {v[k]['mean']:+.1f} {v[k]['ci95']}" for k in v if k != "total_s")
        print(f"{arm:>10}: {v['total_s']['mean']:.1f} s {v['total_s']['ci95']}{extra}")
    for arm, v in out["arms"].items():
        print(f"{arm:>10}: training cost {v['training_cost']}")
    write(out, path, plot)


def plot(out, plt):
    fig, axes = plt.subplots(1, 2, figsize=(11, 4))
    for i, (arm, v) in enumerate(out["arms"].items()):
        label = f"{arm} (k={v['k']}, {v['state_mode']})"
        axes[0].plot([p["episode"] for p in v["curve"]], [p["mean_total_s"] for p in v["curve"]],
                     marker="o", ms=3, color=f"C{i}", label=label)  # fmt: skip
    if "main_run" in out:
        m = out["main_run"]
        axes[0].plot([p["episode"] for p in m["curve"]], [p["mean_total_s"] for p in m["curve"]],
                     color="k", lw=1, alpha=0.6, label="shipped run")  # fmt: skip
    man = next(iter(out["arms"].values()))["manual_on_training_eval_s"]
    axes[0].axhline(man, color="gray", ls="--", label="manual")
    axes[0].set(xlabel="training episodes", ylabel="mean total completion, s",
                title="greedy evaluation during training")  # fmt: skip
    axes[0].set_ylim(0, min(800, axes[0].get_ylim()[1]))
    names = list(out["final_paired"])
    st = [out["final_paired"][k]["total_s"] for k in names]
    colors = ["gray"] + [f"C{i}" for i in range(len(names) - 1)]
    axes[1].bar(names, [x["mean"] for x in st], yerr=yerr(st), capsize=3, color=colors)
    n = out["evaluation"]["scenarios"]
    axes[1].set(ylabel="mean total completion, s", title=f"final weights, {n} fresh scenarios")
    axes[0].legend(fontsize=7)
    return fig


if __name__ == "__main__":
    main()
