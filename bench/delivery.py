"""Delivery benchmark: the thesis' manual policy (7.5.2) headless, on seeded generated scenarios.

For each office (default, twin_corridor), each size n = 2, 4, 6, 8, 10 tasks and each seed, one
generated scenario (``generate_scenario(office, seed, n, objects="tasks")``: the tasks' objects
and every person) is run twice, once with the region filter and once with the bootstrap filter,
on the same world seed and the same observation-noise seed. It reports:

- Fig. 7.5: the mean total completion time (sim time until every task is delivered) and its 95 %
  interval for each filter, and the paired difference bootstrap - region;
- action outcomes: the success rate of pick-ups and deliveries attempted when the entity really
  was in the named region (ground truth at the command, for evaluation only; a person walking out
  of it, whose label changes only on arrival, is counted apart). Target >= 95 %;
- episodes per wall-second on one core, with the tracker at the particle count training will use
  (PARTICLES): after the paired runs, the first SPEED_SEEDS seeds at every size are run again by
  one process pinned to one core with nothing else running (the paired runs' own timings, two
  workers at once beside whatever else the machine did, are reported too). Target >= 2 at n = 2.

With ``--sarsa WEIGHTS`` the learned policy (greedy, region filter) runs on the same scenarios and
seeds too (the first ``--sarsa-seeds`` of them), and Table 7.2 (manual - sarsa, paired) is
reported; the manual episodes of an earlier run are taken from its checkpoint (``--resume``).
``--unseen-seeds N`` adds the same comparison on an office used in no training: the generated
office of seed UNSEEN_OFFICE_SEED (training draws its generated offices' seeds below 10^6), N
seeds per size. ``--skip-speed`` keeps the one-core speed figures of the existing result file (of
bench/results/delivery.json for a new ``--out``).

Episodes are errand_lab.bench.sweep's and run on two worker processes; every finished episode
is appended to a checkpoint (``NAME.checkpoint.jsonl``: under bench/rows/ for the committed
figures, else beside the output) and ``--resume`` goes on from it, so an interrupted run loses at
most the episodes in flight. Live checkpoints are not committed, but a packed copy beside them is
(``bench/rows/NAME.checkpoint.jsonl.gz``, the references run's): ``--resume`` on a fresh clone
unpacks it and goes on from its episodes.

Only a run with the full settings (FULL: 100 seeds, ``--sarsa`` on every seed, 30 unseen-office
seeds; the committed command is in bench/results/delivery.json) writes bench/results/delivery.json
and .png. A ``--quick`` run, or one short of FULL (e.g. ``--seeds 5``), writes
runs/bench/delivery-HOW.json (``delivery-seeds5-no-sarsa.json``), its checkpoint beside it
(errand_lab.bench.results' rule); ``--out`` chooses another file.

    python bench/delivery.py [--quick] [--seeds N] [--workers W] [--resume] [--sarsa WEIGHTS]
"""

from __future__ import annotations

import json
import sys
import time

import errand_lab.episode as lab_episode
import numpy as np
from errand_lab import fanout
from errand_lab.bench import sweep
from errand_lab.bench.results import (
    RESULTS,
    ROOT,
    header,
    one_thread,
    parser,
    print_section,
    results_path,
    rows_path,
    write,
)
from errand_lab.bench.sweep import FILTERS, OFFICES, PARTICLES, PHYSICS_DT, SIZES, TIME_LIMIT_S
from errand_lab.bench.tables import against_references
from errand_lab.stats import mean_ci95, wilson95, yerr
from errand_spec.codes import DELIVER, PICK_UP

SPEED_SEEDS = 10
THESIS_SEEDS = 10
#: The generated office no training run uses (errand_lab.train_policy draws them in [0, 10^6)).
UNSEEN_OFFICE_SEED = 1_000_003
UNSEEN = f"generated-{UNSEEN_OFFICE_SEED}"
TARGETS = {"success_rate_entity_there": 0.95, "episodes_per_s_per_core_n2": 2.0}


def config(seeds: int, sizes, offices) -> dict:
    return {
        "offices": list(offices),
        "sizes": list(sizes),
        "seeds": seeds,
        "filters": list(FILTERS),
        "particles_per_entity": PARTICLES,
        "physics_dt_s": PHYSICS_DT,
        "time_limit_s": TIME_LIMIT_S,
        "policy": "manual",
    }


#: The arms the references table compares, as it names them (the manual policy is "region").
COMPARED = ("manual", "sarsa", *(a.name for a in sweep.POUCT_ARMS), "oracle")


# ---------------------------------------------------------------- summary
def summarise(rows: list[dict], cfg: dict) -> dict:
    by = {(r["office"], r["n"], r["seed"], r["filter"]): r for r in rows}
    fig75, speed = {}, {}
    for office in cfg["offices"]:
        fig75[office], speed[office] = {}, {}
        for n in cfg["sizes"]:
            seeds = [
                s for s in range(cfg["seeds"]) if all((office, n, s, f) in by for f in FILTERS)
            ]
            entry = {"pairs": len(seeds)}
            for f in FILTERS:
                rs = [by[(office, n, s, f)] for s in seeds]
                entry[f] = {
                    "total_s": mean_ci95([r["total_s"] for r in rs]),
                    "median_total_s": float(np.median([r["total_s"] for r in rs])) if rs else None,
                    "sum_s": mean_ci95([r["sum_s"] for r in rs]),
                    "unfinished_episodes": int(sum(not r["finished"] for r in rs)),
                }
            diff = [
                by[(office, n, s, "bootstrap")]["total_s"]
                - by[(office, n, s, "region")]["total_s"]
                for s in seeds
            ]
            entry["bootstrap_minus_region_s"] = mean_ci95(diff)
            entry["median_bootstrap_minus_region_s"] = float(np.median(diff)) if diff else None
            both = [
                d
                for d, s in zip(diff, seeds)
                if all(by[(office, n, s, f)]["finished"] for f in FILTERS)
            ]
            entry["bootstrap_minus_region_s_both_finished"] = mean_ci95(both)
            entry["region_faster_in"] = int(sum(d > 0 for d in diff))
            entry["bootstrap_faster_in"] = int(sum(d < 0 for d in diff))
            if entry["region"]["total_s"]["mean"]:
                entry["bootstrap_minus_region_pct"] = (
                    100.0 * entry["bootstrap_minus_region_s"]["mean"]
                    / entry["region"]["total_s"]["mean"]
                )  # fmt: skip
            fig75[office][str(n)] = entry
            speed[office][str(n)] = {
                f: {
                    "episodes": len(ws := [by[(office, n, s, f)]["wall_s"] for s in seeds]),
                    "wall_s_mean": float(np.mean(ws)) if ws else None,
                    "episodes_per_s_per_core": float(len(ws) / np.sum(ws)) if ws else None,
                }
                for f in FILTERS
            }
    outcomes = {}
    for office in cfg["offices"]:
        outcomes[office] = {}
        for kind, code in (("pick_up", PICK_UP), ("deliver", DELIVER)):
            att = [a for r in rows if r["office"] == office for a in r["attempts"] if a[0] == code]
            # [type, label is the named region, walking out of it, succeeded, reason]
            there = [a for a in att if a[1] and not a[2]]
            leaving = [a for a in att if a[1] and a[2]]
            ok = sum(1 for a in there if a[3])
            reasons: dict = {}
            for a in there:
                if not a[3]:
                    reasons[a[4]] = reasons.get(a[4], 0) + 1
            outcomes[office][kind] = {
                "attempts": len(att),
                "entity_there": len(there),
                "succeeded_when_there": ok,
                "success_rate_when_there": ok / len(there) if there else None,
                "ci95": wilson95(ok, len(there)),
                "succeeded_when_not_there": sum(1 for a in att if not a[1] and a[3]),
                "walking_out_of_it": len(leaving),
                "succeeded_when_walking_out": sum(1 for a in leaving if a[3]),
                "failures_when_there": dict(sorted(reasons.items(), key=lambda kv: -kv[1])[:8]),
            }
    return {"fig_7_5": fig75, "action_outcomes": outcomes, "speed": speed}


def table_7_2(rows: list[dict], cfg: dict, weights: str, sha: str) -> dict:
    """The learned policy against the manual one (both on the region filter), paired: mean total
    completion times, the paired difference manual - sarsa, and how much faster in percent."""
    by = {(r["office"], r["n"], r["seed"], r["filter"]): r for r in rows}
    out = {"weights": weights, "weights_sha256": sha}
    for office in cfg["offices"]:
        out[office] = {}
        for n in cfg["sizes"]:
            seeds = [
                s for s in range(cfg["seeds"])
                if (office, n, s, "region") in by and (office, n, s, "sarsa") in by
            ]  # fmt: skip
            man = [by[(office, n, s, "region")]["total_s"] for s in seeds]
            sar = [by[(office, n, s, "sarsa")]["total_s"] for s in seeds]
            diff = [m - x for m, x in zip(man, sar)]
            e = {
                "pairs": len(seeds),
                "manual_total_s": mean_ci95(man),
                "sarsa_total_s": mean_ci95(sar),
                "manual_minus_sarsa_s": mean_ci95(diff),
                "sarsa_unfinished": int(
                    sum(not by[(office, n, s, "sarsa")]["finished"] for s in seeds)
                ),  # fmt: skip
            }
            if seeds and np.mean(man) > 0:
                d = e["manual_minus_sarsa_s"]
                e["sarsa_faster_pct"] = 100.0 * d["mean"] / float(np.mean(man))
                e["sarsa_faster_pct_ci95"] = (
                    [100.0 * x / float(np.mean(man)) for x in d["ci95"]]
                    if d["ci95"][0] is not None else [None, None]
                )  # fmt: skip
            out[office][str(n)] = e
    return out


def references(rows: list[dict], cfg: dict) -> dict:
    """Every compared arm against the manual policy and the oracle, per office and size, on the
    seeds the arm ran (all paired with manual and oracle): errand_lab.bench.tables'
    ``against_references``."""
    by = {sweep.key(r): r for r in rows}
    rng = np.random.default_rng(0)
    out = {}
    for office in cfg["offices"]:
        out[office] = {}
        for n in cfg["sizes"]:
            cells = {name: against_references(by, office, n, cfg["seeds"],
                                              sweep.MANUAL.name if name == "manual" else name, rng)
                     for name in COMPARED}  # fmt: skip
            out[office][str(n)] = {k: v for k, v in cells.items() if v is not None}
    return out


THESIS_EXAMPLE = ROOT / "config" / "scenarios" / "thesis_example.yaml"


def thesis_example_episode(job) -> dict:
    """The thesis' example (7.5.2, config/scenarios/thesis_example.yaml): (arm, seed) -> total
    completion time and the order the tasks were delivered in."""
    arm, seed = job
    scenario = lab_episode.scenario_with_seed(THESIS_EXAMPLE, seed)
    ep = lab_episode.make_episode(scenario.office, scenario, physics_dt=PHYSICS_DT)
    out = lab_episode.run_spec(ep, arm.policy, rng=np.random.default_rng([seed, 7]),
                               particles=PARTICLES, time_limit_s=TIME_LIMIT_S)  # fmt: skip
    times = dict(out.result.completion_s)
    order = sorted(times, key=lambda k: times[k])
    return {
        "arm": arm.name,
        "seed": seed,
        "finished": out.finished,
        "total_s": out.total_s,
        "first_delivered": str(order[0]),
    }


def thesis_example(fan, seeds: int, learned: sweep.Arm) -> dict:
    arms = {"manual": sweep.MANUAL, "sarsa": learned}
    rows = fan.map(thesis_example_episode, [(a, s) for a in arms.values() for s in range(seeds)])
    out = {"scenario": str(THESIS_EXAMPLE.relative_to(ROOT)), "seeds": seeds, "thesis_s": {
        "manual": 118.0, "sarsa": 50.0}}  # fmt: skip
    for name, arm in arms.items():
        rs = [r for r in rows if r["arm"] == arm.name]
        out[name] = {
            "total_s": mean_ci95([r["total_s"] for r in rs]),
            "unfinished": int(sum(not r["finished"] for r in rs)),
            "first_delivered": {k: sum(r["first_delivered"] == k for r in rs)
                                for k in sorted({r["first_delivered"] for r in rs})},
        }  # fmt: skip
    diff = [m["total_s"] - x["total_s"] for m, x in zip(rows[:seeds], rows[seeds:])]
    out["manual_minus_sarsa_s"] = mean_ci95(diff)
    return out


def speed_one_core(seeds: int, sizes) -> dict:
    """Episodes per wall-second of one process pinned to one core, nothing else of this benchmark
    running: the first ``seeds`` seeds at each size, each office and filter."""
    from errand_lab.bench.results import pin_to_one_core

    pin_to_one_core()
    out = {}
    for office in OFFICES:
        out[office] = {}
        for n in sizes:
            out[office][str(n)] = {}
            for f, arm in zip(FILTERS, (sweep.MANUAL, sweep.BOOTSTRAP)):
                walls = [sweep.episode_row((office, n, s, arm))["wall_s"] for s in range(seeds)]
                out[office][str(n)][f] = {
                    "episodes": seeds,
                    "episodes_per_s": float(seeds / np.sum(walls)),
                }
        print(
            f"{office:>13} one core: "
            + ", ".join(
                f"n={n} {out[office][str(n)]['region']['episodes_per_s']:.2f}/s region"
                for n in sizes
            )
        )
    return out


def fmt(st: dict) -> str:
    if st["mean"] is None:
        return "-"
    lo, hi = st["ci95"]
    return f"{st['mean']:.1f} [{lo:.1f}, {hi:.1f}]" if lo is not None else f"{st['mean']:.1f}"


def report(summary: dict) -> None:
    for office, per in summary["fig_7_5"].items():
        for n, e in per.items():
            sp = summary["speed"][office][n]
            print(
                f"{office:>13} n={n:>2} ({e['pairs']} pairs): region {fmt(e['region']['total_s'])}"
                f" s, bootstrap {fmt(e['bootstrap']['total_s'])} s, bootstrap - region "
                f"{fmt(e['bootstrap_minus_region_s'])} s; unfinished "
                f"{e['region']['unfinished_episodes']}/{e['bootstrap']['unfinished_episodes']}; "
                f"episodes/s/core {sp['region']['episodes_per_s_per_core'] or 0:.2f} region, "
                f"{sp['bootstrap']['episodes_per_s_per_core'] or 0:.2f} bootstrap"
            )
    tables = {**summary.get("table_7_2", {}), **summary.get("table_7_2_unseen_office", {})}
    for office, per in tables.items():
        if not isinstance(per, dict):
            continue
        for n, e in per.items():
            print(
                f"{office:>13} n={n:>2} Table 7.2 ({e['pairs']} pairs): manual "
                f"{fmt(e['manual_total_s'])} s, sarsa {fmt(e['sarsa_total_s'])} s, "
                f"sarsa faster by {e.get('sarsa_faster_pct', float('nan')):.1f} %"
            )
    ex = summary.get("thesis_example")
    if ex:
        print(f"thesis example ({ex['seeds']} seeds): manual {fmt(ex['manual']['total_s'])} s "
              f"(first {ex['manual']['first_delivered']}), sarsa {fmt(ex['sarsa']['total_s'])} s "
              f"(first {ex['sarsa']['first_delivered']})")  # fmt: skip
    for office, per in summary["action_outcomes"].items():
        for kind, o in per.items():
            rate = o["success_rate_when_there"]
            print(
                f"{office:>13} {kind:>7}: {o['succeeded_when_there']}/{o['entity_there']} "
                f"succeeded when the entity was there"
                + (f" ({100 * rate:.1f} %, 95 % CI {o['ci95'][0]:.3f}-{o['ci95'][1]:.3f})"
                   if rate is not None else "")
                + f"; {o['attempts']} attempts in all; failures there: {o['failures_when_there']}"
            )  # fmt: skip


# ---------------------------------------------------------------- main
#: The committed figures' settings (bench/results/delivery.json): 100 seeds per size, the learned
#: policy on every seed, 30 seeds per size on the unseen office.
FULL = {"seeds": 100, "unseen_seeds": 30, "pouct_seeds": 30}


def short_of_full(a, seeds: int) -> list[str]:
    """How a run with these arguments falls short of FULL (errand_lab.bench.results' rule: any
    such run writes under runs/bench/, not the committed figures)."""
    if a.quick:
        return ["quick"]
    short = [f"seeds{seeds}"] if seeds < FULL["seeds"] else []
    if not a.sarsa:
        short.append("no-sarsa")
    elif a.sarsa_seeds is not None and a.sarsa_seeds < seeds:
        short.append(f"sarsa-seeds{a.sarsa_seeds}")
    if a.sarsa and a.unseen_seeds < FULL["unseen_seeds"]:
        short.append(f"unseen-seeds{a.unseen_seeds}")
    if not a.oracle:
        short.append("no-oracle")
    if a.pouct_seeds < FULL["pouct_seeds"]:
        short.append(f"pouct-seeds{a.pouct_seeds}")
    return short


def main():
    one_thread()  # one BLAS thread here and in the workers forked from here
    ap = parser(__doc__)
    seeds_help = f"seeds per size (default {FULL['seeds']}; --quick: 3, n = 2 and 4)"
    ap.add_argument("--seeds", type=int, default=None, help=seeds_help)
    fanout.add_arguments(ap)
    ap.add_argument("--resume", action="store_true", help="go on from the checkpoint")
    ap.add_argument("--sarsa", help="also run the learned policy of this weights file (Table 7.2)")
    ap.add_argument("--sarsa-seeds", type=int, default=None, help="seeds of the sarsa arm")
    ap.add_argument("--unseen-seeds", type=int, default=0, help="seeds per size, unseen office")
    ap.add_argument("--oracle", action="store_true", help="also run the ground-truth oracle")
    ap.add_argument("--pouct-seeds", type=int, default=0,
                    help="seeds per size of the POUCT arms (0.1 s, 1 s a decision)")  # fmt: skip
    ap.add_argument("--skip-speed", action="store_true",
                    help="keep one-core figures: --out's, else the committed run's")  # fmt: skip
    ap.add_argument("--markdown", action="store_true", help="print the results tables of --out")
    a = ap.parse_args()
    if a.markdown:
        return print_section(a.out or RESULTS / "delivery.json")
    learned = sweep.sarsa(a.sarsa) if a.sarsa else None
    arms = [sweep.MANUAL, sweep.BOOTSTRAP, *([learned] if learned else []),
            *([sweep.oracle()] if a.oracle else []),
            *(sweep.POUCT_ARMS if a.pouct_seeds > 0 else ())]  # fmt: skip
    seeds = a.seeds if a.seeds is not None else (3 if a.quick else FULL["seeds"])
    sizes = (2, 4) if a.quick else SIZES
    if seeds < 1 or a.workers < 1:
        ap.error("--seeds and --workers must be >= 1")
    cfg = config(seeds, sizes, OFFICES)
    out = results_path("delivery", a.out, short_of_full(a, seeds))
    ckpt = rows_path(out, "checkpoint")
    # an episode is the same whichever run it was part of: a run with more seeds goes on from
    # one with fewer; a learned arm's rows count only for the same weights file
    rows = sweep.start(ckpt, {k: v for k, v in cfg.items() if k != "seeds"}, a.resume)
    sha = learned.weights_sha256 if learned else None
    done = {sweep.key(r): r for r in rows
            if r["filter"] != "sarsa" or r.get("weights_sha256") == sha}  # fmt: skip
    # Seed by seed, each seed's largest episodes first (so that the two workers finish together):
    # a run stopped early has its first seeds done in every cell, and goes on with --resume (or
    # is summarised with --resume --seeds K, K its seeds done).
    jobs = [
        (office, n, s, arm)
        for s in range(seeds)
        for n in sorted(sizes, reverse=True)
        for office in OFFICES
        for arm in arms
    ]
    sarsa_seeds = seeds if a.sarsa_seeds is None else min(seeds, a.sarsa_seeds)
    jobs = [j for j in jobs if j[3] is not learned or j[2] < sarsa_seeds]
    jobs = [j for j in jobs if j[3] not in sweep.POUCT_ARMS or j[2] < a.pouct_seeds]
    if learned and a.unseen_seeds:
        jobs += [
            (UNSEEN, n, s, arm)
            for n in sorted(sizes, reverse=True)
            for s in range(a.unseen_seeds)
            for arm in (sweep.MANUAL, learned)
        ]
    todo = [j for j in jobs if sweep.key(j) not in done]
    print(f"{len(jobs)} episodes, {len(done)} from the checkpoint, {len(todo)} to run on "
          f"{a.workers} workers; checkpoint {ckpt}")  # fmt: skip
    t0 = time.perf_counter()
    with fanout.from_args(a, sweep.quiet_worker) as fan:
        sweep.run(fan, todo, ckpt, done)
        if learned:
            example = thesis_example(fan, THESIS_SEEDS, learned)
    wanted = {sweep.key(j) for j in jobs}
    rows = [r for k, r in done.items() if k in wanted]  # a checkpoint may hold more seeds
    shipped = [r for r in rows if r["office"] in OFFICES]
    summary = summarise([r for r in shipped if r["filter"] in FILTERS], cfg)
    if a.oracle:
        summary["references"] = references(shipped, cfg)
    if a.sarsa:
        summary["table_7_2"] = table_7_2(rows, cfg, a.sarsa, sha)
        if a.unseen_seeds:
            unseen = {**cfg, "offices": [UNSEEN], "seeds": a.unseen_seeds}
            summary["table_7_2_unseen_office"] = table_7_2(rows, unseen, a.sarsa, sha)
        summary["thesis_example"] = example
    kept = out if out.exists() else RESULTS / "delivery.json"  # a new --out keeps the full run's
    if a.skip_speed and kept.exists():
        summary["speed_one_core"] = json.loads(kept.read_text())["speed_one_core"]
    else:
        summary["speed_one_core"] = speed_one_core(min(SPEED_SEEDS, seeds), sizes)
    report(summary)
    result = {
        **header("delivery"),
        "command": "python bench/delivery.py " + " ".join(sys.argv[1:]),
        "config": cfg,
        "short_of_full": short_of_full(a, seeds),
        "wall_s_this_run": time.perf_counter() - t0,
        **summary,
        "targets": TARGETS,
    }
    write(result, out, plot)


def plot(out, plt):
    tables = {**out.get("table_7_2", {}), **out.get("table_7_2_unseen_office", {})}
    tables = {k: v for k, v in tables.items() if isinstance(v, dict)}
    refs = out.get("references")
    ncols = 4 if tables else 3
    fig, grid = plt.subplots(2 if refs else 1, ncols, figsize=(5 * ncols, 8 if refs else 4),
                             squeeze=False)  # fmt: skip
    axes = grid[0]
    if refs:
        plot_references(refs, grid[1], plt)
    colors = {"region": "tab:blue", "bootstrap": "tab:orange"}
    styles = {"default": "-", "twin_corridor": "--"}
    for office, per in out["fig_7_5"].items():
        ns = [int(n) for n in per]
        for f in FILTERS:
            st = [per[str(n)][f]["total_s"] for n in ns]
            axes[0].errorbar(
                np.array(ns) + (0.1 if f == "bootstrap" else -0.1), [x["mean"] for x in st],
                yerr=yerr(st), ls=styles[office], color=colors[f], marker="o", ms=3, capsize=2,
                label=f"{office}, {f}",
            )  # fmt: skip
        d = [per[str(n)]["bootstrap_minus_region_s"] for n in ns]
        axes[1].errorbar(
            ns, [x["mean"] for x in d], yerr=yerr(d),
            ls=styles[office], color="k", marker="o", ms=3, capsize=2, label=office,
        )  # fmt: skip
        sp = out["speed_one_core"][office]
        for f in FILTERS:
            axes[2].plot(
                ns, [sp[str(n)][f]["episodes_per_s"] for n in ns],
                ls=styles[office], color=colors[f], marker="o", ms=3, label=f"{office}, {f}",
            )  # fmt: skip
    axes[0].set(
        xlabel="tasks", ylabel="total completion time, s",
        title="Fig. 7.5: manual policy, mean and 95 % interval",
    )  # fmt: skip
    axes[1].axhline(0.0, color="gray", lw=1)
    axes[1].set(xlabel="tasks", ylabel="s", title="bootstrap - region, paired (95 % interval)")
    axes[2].axhline(2.0, color="gray", ls=":", lw=1, label="target at n = 2")
    axes[2].set(xlabel="tasks", ylabel="episodes / wall s", title="headless speed, one core")
    for i, (office, per) in enumerate(tables.items()):
        ns = [int(n) for n in per if per[n]["pairs"]]
        for arm, key_, mk in (("manual", "manual_total_s", "o"), ("sarsa", "sarsa_total_s", "s")):
            st = [per[str(n)][key_] for n in ns]
            axes[3].errorbar(
                np.array(ns) + (0.1 if arm == "sarsa" else -0.1), [x["mean"] for x in st],
                yerr=yerr(st), color=f"C{i}", ls="-" if arm == "sarsa" else ":", marker=mk,
                ms=3, capsize=2, label=f"{office}, {arm}",
            )  # fmt: skip
    if tables:
        axes[3].set(xlabel="tasks", ylabel="total completion time, s",
                    title="Table 7.2: Smoothed Sarsa vs manual (region filter)")  # fmt: skip
    for ax in axes:
        ax.legend(fontsize=7)
    return fig


def plot_references(refs: dict, axes, plt) -> None:
    """Total completion time by size for every compared arm; the share of the oracle's gap each
    captures against the wall time it takes a decision (quality against thinking time)."""
    markers = {"manual": "o", "sarsa": "s", "pouct@0.1s": "^", "pouct@1s": "v", "oracle": "*"}
    styles = {"default": "-", "twin_corridor": "--"}
    for office, per in refs.items():
        ns = [int(n) for n in per]
        for i, name in enumerate(markers):
            pts = [(n, per[str(n)][name]) for n in ns if name in per[str(n)]]
            if not pts:
                continue
            axes[0].plot([n for n, _ in pts], [e["total_s"]["mean"] for _, e in pts],
                         ls=styles.get(office, ":"), marker=markers[name], color=f"C{i}",
                         label=f"{office}, {name}")  # fmt: skip
            if name in ("manual", "oracle"):
                continue
            xs = [e["decide_ms_median"] for _, e in pts]
            ys = [100 * e["share_captured"] for _, e in pts if e["share_captured"] is not None]
            if len(ys) == len(xs):
                axes[1].scatter(xs, ys, marker=markers[name], color=f"C{i}",
                                label=f"{office}, {name}")  # fmt: skip
    axes[0].set(xlabel="tasks", ylabel="total completion time, s",
                title="manual, learned, POUCT and the oracle")  # fmt: skip
    axes[1].axhline(0, color="gray", lw=1)
    axes[1].axhline(100, color="gray", ls=":", lw=1)
    axes[1].set(xscale="log", xlabel="decision time, ms (median)",
                ylabel="share of the oracle's gap captured, %",
                title="quality against thinking time (one point a size)")  # fmt: skip
    for ax in axes[:2]:
        ax.legend(fontsize=6)
    for ax in axes[2:]:
        ax.axis("off")


if __name__ == "__main__":
    main()
