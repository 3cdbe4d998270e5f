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

Episodes run on two worker processes; every finished episode is appended to a checkpoint
(``delivery.checkpoint.jsonl`` beside the output, flushed and fsync'd) and ``--resume`` goes on
from it, so an interrupted run loses at most the episodes in flight. Checkpoints are not committed
(.gitignore), but a packed copy beside them is (``NAME.checkpoint.jsonl.gz``, the references
run's): ``--resume`` on a fresh clone unpacks it and goes on from its episodes.

Only a run with the full settings (FULL: 100 seeds, ``--sarsa`` on every seed, 30 unseen-office
seeds; the committed command is in bench/results/delivery.json) writes bench/results/delivery.json
and .png. A ``--quick`` run, or one short of FULL (e.g. ``--seeds 5``), writes
runs/bench/delivery-HOW.json (``delivery-seeds5-no-sarsa.json``), its checkpoint beside it
(bench/common.py's rule); ``--out`` chooses another file.

    python bench/delivery.py [--quick] [--seeds N] [--workers W] [--resume] [--sarsa WEIGHTS]
"""

from __future__ import annotations

import os

os.environ.setdefault("OMP_NUM_THREADS", "1")  # one core per worker: no BLAS threads

import json  # noqa: E402
import sys  # noqa: E402
import time  # noqa: E402
from pathlib import Path  # noqa: E402

import numpy as np  # noqa: E402
from common import (  # noqa: E402
    RESULTS,
    ROOT,
    header,
    mean_ci95,
    parser,
    results_path,
    write,
    yerr,
)

import errand_lab.episode as lab_episode  # noqa: E402
from errand_lab import fanout  # noqa: E402

OFFICES = ("default", "twin_corridor")
SIZES = (2, 4, 6, 8, 10)
FILTERS = ("region", "bootstrap")
#: Particles per entity: the count the training issue's episodes will use.
PARTICLES = 300
#: The headless physics step (errand_lab.episode's: 0.05 s, decision 33).
PHYSICS_DT = lab_episode.PHYSICS_DT
TIME_LIMIT_S = 3600.0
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


_OFFICES: dict = {}


#: A learned policy's arm (``--sarsa WEIGHTS``): Smoothed Sarsa, greedy, on the region filter.
SARSA = "sarsa"
_WEIGHTS: dict = {}
#: The reference arms (``--oracle``, ``--pouct-seeds``), on the region filter: the ground-truth
#: oracle, and POUCT with a budget of wall seconds a decision (charged to the sim clock).
ORACLE = "oracle"
POUCT = {"pouct@0.1s": 0.1, "pouct@1s": 1.0}
#: The arms the references table compares, as it names them (the manual policy is "region").
COMPARED = {"manual": "region", "sarsa": SARSA, **{k: k for k in POUCT}, "oracle": ORACLE}


def policy_for(arm: str, episode, rng=None):
    """The arm's policy: the manual one (on a filter), the learned policy of
    ``_WEIGHTS['path']`` (greedy), the oracle, or POUCT (``rng`` draws its particles)."""
    from errand.policy.pouct import PouctConfig
    from errand.policy.sarsa import SarsaConfig
    from errand.policy.weights import load_weights

    if arm in lab_episode.ORACLES:  # the oracle, and its halves (bench/gap.py)
        return lab_episode.make_policy(arm, episode)
    if arm in POUCT or arm.startswith("pouct@"):  # "pouct@0.1s", or "pouct@0.1s/belief"
        budget, _, rollout = arm.removeprefix("pouct@").partition("/")
        cfg = PouctConfig(planning_time_s=float(budget.removesuffix("s")),
                          **({"rollout": rollout} if rollout else {}))  # fmt: skip
        return lab_episode.make_policy("pouct", episode, rng=rng, pouct=cfg)
    if arm != SARSA:
        return lab_episode.make_policy("manual", episode)
    if "w" not in _WEIGHTS:  # the state mode it was trained in (the thesis' most_likely if none)
        _WEIGHTS["w"], trained = load_weights(_WEIGHTS["path"])
        _WEIGHTS["config"] = SarsaConfig.of_weights(trained)
    return lab_episode.make_policy("sarsa", episode, weights=_WEIGHTS["w"],
                                   config=_WEIGHTS["config"])  # fmt: skip


def run_episode(job) -> dict:
    """One episode: (office, n, seed, arm) -> its figures; the arm is a filter (the manual policy
    on it) or SARSA (the learned policy of ``_WEIGHTS['path']``, region filter)."""
    office_name, n, seed, filt = job
    if office_name not in _OFFICES:
        _OFFICES[office_name] = lab_episode.load_office_named(office_name)
    office = _OFFICES[office_name]
    ep = lab_episode.make_episode(office, seed=seed, n_tasks=n, physics_dt=PHYSICS_DT)
    out = lab_episode.run_episode(
        ep, policy_for(filt, ep, np.random.default_rng([seed, n, 5])),
        rng=np.random.default_rng([seed, n]), filter_type=filt if filt in FILTERS else "region",
        particles=PARTICLES, time_limit_s=TIME_LIMIT_S,
    )  # fmt: skip
    r = out.result
    return {
        "office": office_name,
        "n": n,
        "seed": seed,
        "filter": filt,
        **({"weights_sha256": _WEIGHTS["sha256"]} if filt == SARSA else {}),
        "finished": out.finished,
        "unfinished_tasks": out.unfinished_tasks,
        # censored at the time limit when a task was not finished (counted in "unfinished")
        "total_s": out.total_s,
        "sum_s": out.sum_s,
        "duration_s": float(r.duration_s),
        "decisions": len(r.decisions),
        "wall_s": out.wall_s,
        "path_m": round(r.path_m, 2),
        "decide_ms": [round(1000 * x, 2) for x in r.decide_s],
        "think_s": round(sum(d.think_s for d in r.decisions), 3),
        "attempts": [
            [
                a.type,
                a.region == a.true_region,
                a.in_transit,
                a.succeeded,
                a.reason if not a.succeeded else "",
            ]
            for a in r.attempts
        ],
    }


def quiet_worker(weights: str | None = None, sha: str | None = None) -> None:
    """Workers leave Ctrl-C to the main process (which stops the pool and says how to resume);
    they learn the learned policy's weights file here."""
    import signal

    signal.signal(signal.SIGINT, signal.SIG_IGN)
    if weights:
        use_weights(weights, sha)


def use_weights(path: str, sha: str) -> None:
    """The learned arm's weights file (and its SHA-256) in this process."""
    _WEIGHTS.update(path=path, sha256=sha)


def file_sha256(path: str) -> str:
    import hashlib

    return hashlib.sha256(Path(path).read_bytes()).hexdigest()


def key(job) -> str:
    return "/".join(str(x) for x in job)


# ---------------------------------------------------------------- checkpoint
def checkpoint_rows(f, path):
    """The episode rows of an open checkpoint ``f`` after its header line, a line an interrupted
    write left unreadable skipped with a message."""
    for i, line in enumerate(f, start=2):
        try:
            yield json.loads(line)
        except json.JSONDecodeError:
            print(f"{path}:{i}: unreadable line skipped (an interrupted write)")


def read_checkpoint(path: Path, cfg: dict, sarsa_sha: str | None = None) -> dict:
    """Finished episodes by key; refuses a checkpoint written with another configuration (the
    number of seeds aside: an episode is the same whichever run it was part of, so a run with more
    seeds goes on from one with fewer, and one with fewer takes its seeds from one with more).
    Rows of the learned policy's arm count only if they were run with the same weights
    (``sarsa_sha``, the weights file's SHA-256)."""
    done = {}
    with path.open() as f:
        first = json.loads(f.readline() or "{}")
        if {**first.get("config", {}), "seeds": None} != {**cfg, "seeds": None}:
            sys.exit(
                f"{path}: written with {first.get('config')}, not {cfg}; "
                "run without --resume to start over"
            )
        for row in checkpoint_rows(f, path):
            if row["filter"] == SARSA and row.get("weights_sha256") != sarsa_sha:
                continue
            done[key((row["office"], row["n"], row["seed"], row["filter"]))] = row
    return done


def unpack_checkpoint(ckpt: Path) -> bool:
    """With no checkpoint ``ckpt`` but a packed one beside it (``ckpt.gz``, committed), unpack it
    there; True when it did."""
    import gzip

    packed = ckpt.with_name(ckpt.name + ".gz")
    if ckpt.exists() or not packed.exists():
        return False
    ckpt.write_bytes(gzip.decompress(packed.read_bytes()))
    print(f"going on from {packed} (unpacked to {ckpt})")
    return True


def append(f, row: dict) -> None:
    f.write(json.dumps(row) + "\n")
    f.flush()
    os.fsync(f.fileno())


# ---------------------------------------------------------------- summary
def wilson95(k: int, n: int) -> list:
    """95 % Wilson score interval of a proportion k / n."""
    if n == 0:
        return [None, None]
    z, p = 1.959963984540054, k / n
    c = (p + z * z / (2 * n)) / (1 + z * z / n)
    h = z * np.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / (1 + z * z / n)
    return [float(c - h), float(c + h)]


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
        for kind, code in (("pick_up", 2), ("deliver", 3)):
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
                if (office, n, s, "region") in by and (office, n, s, SARSA) in by
            ]  # fmt: skip
            man = [by[(office, n, s, "region")]["total_s"] for s in seeds]
            sar = [by[(office, n, s, SARSA)]["total_s"] for s in seeds]
            diff = [m - x for m, x in zip(man, sar)]
            e = {
                "pairs": len(seeds),
                "manual_total_s": mean_ci95(man),
                "sarsa_total_s": mean_ci95(sar),
                "manual_minus_sarsa_s": mean_ci95(diff),
                "sarsa_unfinished": int(
                    sum(not by[(office, n, s, SARSA)]["finished"] for s in seeds)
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


def bootstrap_share(man, pol, ora, rng, draws: int = 2000) -> list:
    """95 % percentile interval of (mean manual - mean policy) / (mean manual - mean oracle),
    resampling the paired seeds."""
    man, pol, ora = (np.asarray(x, dtype=float) for x in (man, pol, ora))
    idx = rng.integers(0, len(man), size=(draws, len(man)))
    gap = man[idx].mean(axis=1) - ora[idx].mean(axis=1)
    with np.errstate(divide="ignore", invalid="ignore"):
        share = (man[idx].mean(axis=1) - pol[idx].mean(axis=1)) / gap
    share = share[np.isfinite(share)]
    return [float(np.percentile(share, 2.5)), float(np.percentile(share, 97.5))] if share.size \
        else [None, None]  # fmt: skip


def references(rows: list[dict], cfg: dict) -> dict:
    """Every compared arm against the manual policy and the oracle, per office and size, on the
    seeds the arm ran (all paired with manual and oracle): total completion time, the oracle's
    gap (manual - oracle) / manual, the share of it the arm captures (manual - arm) /
    (manual - oracle) with a bootstrap interval, failed pick-ups and deliveries per episode, the
    path driven, and the wall time a decision took (median, p95)."""
    by = {(r["office"], r["n"], r["seed"], r["filter"]): r for r in rows}
    rng = np.random.default_rng(0)
    out = {}
    for office in cfg["offices"]:
        out[office] = {}
        for n in cfg["sizes"]:
            cell = {}
            for name, arm in COMPARED.items():
                seeds = [s for s in range(cfg["seeds"]) if all(
                    (office, n, s, a) in by for a in ("region", ORACLE, arm))]  # fmt: skip
                if not seeds:
                    continue
                get = {a: [by[(office, n, s, a)]["total_s"] for s in seeds]
                       for a in ("region", ORACLE, arm)}  # fmt: skip
                rs = [by[(office, n, s, arm)] for s in seeds]
                ms = [x for r in rs for x in r.get("decide_ms", [])]
                man, ora, pol = np.mean(get["region"]), np.mean(get[ORACLE]), np.mean(get[arm])
                cell[name] = {
                    "pairs": len(seeds),
                    "total_s": mean_ci95(get[arm]),
                    "oracle_gap": float((man - ora) / man) if man else None,
                    "share_captured": float((man - pol) / (man - ora)) if man != ora else None,
                    "share_ci95": bootstrap_share(get["region"], get[arm], get[ORACLE], rng),
                    "failed_acts": float(
                        np.mean([sum(1 for a in r["attempts"] if not a[3]) for r in rs])
                    ),  # fmt: skip
                    "path_m": float(np.mean([r.get("path_m", np.nan) for r in rs])),
                    "decide_ms_median": float(np.median(ms)) if ms else None,
                    "decide_ms_p95": float(np.percentile(ms, 95)) if ms else None,
                    "unfinished": int(sum(not r["finished"] for r in rs)),
                }
            out[office][str(n)] = cell
    return out


THESIS_EXAMPLE = ROOT / "config" / "scenarios" / "thesis_example.yaml"


def thesis_example_episode(job) -> dict:
    """The thesis' example (7.5.2, config/scenarios/thesis_example.yaml): (arm, seed) -> total
    completion time and the order the tasks were delivered in."""
    arm, seed = job
    scenario = lab_episode.scenario_with_seed(THESIS_EXAMPLE, seed)
    ep = lab_episode.make_episode(scenario.office, scenario, physics_dt=PHYSICS_DT)
    out = lab_episode.run_episode(ep, policy_for(arm, ep), rng=np.random.default_rng([seed, 7]),
                          particles=PARTICLES, time_limit_s=TIME_LIMIT_S)  # fmt: skip
    r = out.result
    times = {k: v for k, v in r.completion_s.items()}
    order = sorted(times, key=lambda k: times[k])
    return {
        "arm": arm,
        "seed": seed,
        "finished": out.finished,
        "total_s": out.total_s,
        "first_delivered": str(order[0]),
    }


def thesis_example(fan, seeds: int) -> dict:
    rows = fan.map(
        thesis_example_episode, [(a, s) for a in ("region", SARSA) for s in range(seeds)]
    )
    out = {"scenario": str(THESIS_EXAMPLE.relative_to(ROOT)), "seeds": seeds, "thesis_s": {
        "manual": 118.0, "sarsa": 50.0}}  # fmt: skip
    for arm, name in (("region", "manual"), (SARSA, "sarsa")):
        rs = [r for r in rows if r["arm"] == arm]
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
    from common import pin_to_one_core

    pin_to_one_core()
    out = {}
    for office in OFFICES:
        out[office] = {}
        for n in sizes:
            out[office][str(n)] = {}
            for f in FILTERS:
                walls = [run_episode((office, n, s, f))["wall_s"] for s in range(seeds)]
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


def markdown(out: dict) -> str:
    """The README's tables, from a result file's contents."""

    def ci(st, digits=0):
        if st["mean"] is None:
            return "-"
        lo, hi = st["ci95"]
        m = f"{st['mean']:.{digits}f}"
        return f"{m} [{lo:.{digits}f}, {hi:.{digits}f}]" if lo is not None else m

    lines = [
        "| office | n | region, s | bootstrap, s | bootstrap − region, paired, s | the same, "
        "pairs both finished, s | median paired difference, s | region / bootstrap faster in | "
        "unfinished (region / bootstrap) |",
        "|---|---|---|---|---|---|---|---|---|",
    ]
    for office, per in out["fig_7_5"].items():
        for n, e in per.items():
            lines.append(
                f"| {office} | {n} | {ci(e['region']['total_s'])} | "
                f"{ci(e['bootstrap']['total_s'])} | **{ci(e['bootstrap_minus_region_s'], 1)}** | "
                f"{ci(e['bootstrap_minus_region_s_both_finished'], 1)} | "
                f"{e['median_bootstrap_minus_region_s']:.1f} | "
                f"{e['region_faster_in']} / {e['bootstrap_faster_in']} | "
                f"{e['region']['unfinished_episodes']} / {e['bootstrap']['unfinished_episodes']} |"
            )
    lines += ["", "| office | action | succeeded when the entity was there | 95 % interval | "
              "attempts in all | on a person walking out of the region (succeeded) |",
              "|---|---|---|---|---|---|"]  # fmt: skip
    for office, per in out["action_outcomes"].items():
        for kind, o in per.items():
            rate, (lo, hi) = o["success_rate_when_there"], o["ci95"]
            lines.append(
                f"| {office} | {kind} | {o['succeeded_when_there']}/{o['entity_there']} "
                + (
                    f"(**{100 * rate:.1f} %**) | {100 * lo:.1f}–{100 * hi:.1f} % "
                    if rate is not None
                    else "| - "
                )
                + f"| {o['attempts']} | {o['walking_out_of_it']} "
                f"({o['succeeded_when_walking_out']}) |"
            )
    tables = {**out.get("table_7_2", {}), **out.get("table_7_2_unseen_office", {})}
    tables = {k: v for k, v in tables.items() if isinstance(v, dict)}
    if tables:
        lines += ["", "| office | n | pairs | manual, s | Smoothed Sarsa, s | manual − sarsa, "
                  "paired, s | sarsa faster by | sarsa unfinished |",
                  "|---|---|---|---|---|---|---|---|"]  # fmt: skip
        for office, per in tables.items():
            for n, e in per.items():
                if not e["pairs"]:
                    continue
                lo, hi = e.get("sarsa_faster_pct_ci95", [None, None])
                pct = f"**{e['sarsa_faster_pct']:.1f} %**" + (
                    f" [{lo:.1f}, {hi:.1f}]" if lo is not None else ""
                )
                lines.append(
                    f"| {office} | {n} | {e['pairs']} | {ci(e['manual_total_s'])} | "
                    f"{ci(e['sarsa_total_s'])} | {ci(e['manual_minus_sarsa_s'], 1)} | {pct} | "
                    f"{e['sarsa_unfinished']} |"
                )
    ex = out.get("thesis_example")
    if ex:
        lines += ["", "| the thesis' example (7.5.2) | total completion, s | first delivered | "
                  "thesis, s |", "|---|---|---|---|"]  # fmt: skip
        for arm in ("manual", "sarsa"):
            first = ", ".join(
                f"{k} {v}/{ex['seeds']}" for k, v in ex[arm]["first_delivered"].items()
            )
            lines.append(
                f"| {arm} | {ci(ex[arm]['total_s'])} | {first} | {ex['thesis_s'][arm]:.0f} |"
            )
    refs = out.get("references")
    if refs:
        lines += ["", "| office | n | policy | seeds | total completion, s | share of the "
                  "oracle's gap captured | failed acts / episode | path, m | decision, ms "
                  "(median / p95) |", "|---|---|---|---|---|---|---|---|---|"]  # fmt: skip
        for office, per in refs.items():
            for n, cell in per.items():
                gap = cell.get("oracle", {}).get("oracle_gap")
                for name, e in cell.items():
                    lo, hi = e["share_ci95"]
                    share = (
                        "-"
                        if e["share_captured"] is None or name in ("manual", "oracle")
                        else f"**{100 * e['share_captured']:.0f} %**"
                        + (f" [{100 * lo:.0f}, {100 * hi:.0f}]" if lo is not None else "")
                    )
                    if name == "oracle" and gap is not None:
                        share = f"(gap {100 * gap:.0f} % of manual)"
                    med, p95 = e["decide_ms_median"], e["decide_ms_p95"]
                    lines.append(
                        f"| {office} | {n} | {name} | {e['pairs']} | {ci(e['total_s'])} | "
                        f"{share} | {e['failed_acts']:.2f} | {e['path_m']:.0f} | "
                        f"{med:.1f} / {p95:.1f} |"
                    )  # fmt: skip
    sizes = list(next(iter(out["speed_one_core"].values())))
    lines += ["", "| office | filter | " + " | ".join(f"n = {n}" for n in sizes) + " |",
              "|---|---|" + "---|" * len(sizes)]  # fmt: skip
    for office, per in out["speed_one_core"].items():
        for f in FILTERS:
            cells = " | ".join(f"{per[n][f]['episodes_per_s']:.2f}" for n in sizes)
            lines.append(f"| {office} | {f} | {cells} |")
    return "\n".join(lines)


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
    """How a run with these arguments falls short of FULL (bench/common.py's rule: any such run
    writes under runs/bench/, not the committed figures)."""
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
    ap.add_argument("--markdown", action="store_true", help="print the README tables of --out")
    a = ap.parse_args()
    if a.markdown:
        print(markdown(json.loads(Path(a.out or RESULTS / "delivery.json").read_text())))
        return
    sha = file_sha256(a.sarsa) if a.sarsa else None
    arms = FILTERS + ((SARSA,) if a.sarsa else ()) + ((ORACLE,) if a.oracle else ())
    arms += tuple(POUCT) if a.pouct_seeds > 0 else ()
    seeds = a.seeds if a.seeds is not None else (3 if a.quick else FULL["seeds"])
    sizes = (2, 4) if a.quick else SIZES
    if seeds < 1 or a.workers < 1:
        ap.error("--seeds and --workers must be >= 1")
    cfg = config(seeds, sizes, OFFICES)
    out = results_path("delivery", a.out, short_of_full(a, seeds))
    ckpt = out.with_name(out.stem + ".checkpoint.jsonl")
    if a.resume:
        unpack_checkpoint(ckpt)
    done = read_checkpoint(ckpt, cfg, sha) if a.resume and ckpt.exists() else {}
    if not a.resume or not ckpt.exists():
        ckpt.write_text(json.dumps({"config": cfg}) + "\n")
    # Seed by seed, each seed's largest episodes first (so that the two workers finish together):
    # a run stopped early has its first seeds done in every cell, and goes on with --resume (or
    # is summarised with --resume --seeds K, K its seeds done).
    jobs = [
        (office, n, s, f)
        for s in range(seeds)
        for n in sorted(sizes, reverse=True)
        for office in OFFICES
        for f in arms
    ]
    sarsa_seeds = seeds if a.sarsa_seeds is None else min(seeds, a.sarsa_seeds)
    jobs = [j for j in jobs if j[3] != SARSA or j[2] < sarsa_seeds]
    jobs = [j for j in jobs if j[3] not in POUCT or j[2] < a.pouct_seeds]
    if a.sarsa and a.unseen_seeds:
        jobs += [
            (UNSEEN, n, s, f)
            for n in sorted(sizes, reverse=True)
            for s in range(a.unseen_seeds)
            for f in ("region", SARSA)
        ]
    todo = [j for j in jobs if key(j) not in done]
    print(f"{len(jobs)} episodes, {len(done)} from the checkpoint, {len(todo)} to run on "
          f"{a.workers} workers; checkpoint {ckpt}")  # fmt: skip
    t0 = time.perf_counter()
    try:
        with (
            ckpt.open("a") as f,
            fanout.from_args(a, quiet_worker, (a.sarsa, sha)) as fan,
        ):
            for i, row in enumerate(fan.as_done(run_episode, todo), 1):
                append(f, row)
                done[key((row["office"], row["n"], row["seed"], row["filter"]))] = row
                if i % 50 == 0 or i == len(todo):
                    el = time.perf_counter() - t0
                    print(f"  {i}/{len(todo)} episodes in {el:.0f} s ({i / el:.2f}/s)", flush=True)
        if a.sarsa:
            with fanout.from_args(a, quiet_worker, (a.sarsa, sha)) as fan:
                example = thesis_example(fan, THESIS_SEEDS)
    except KeyboardInterrupt:
        sys.exit(f"interrupted: {len(done)} episodes in {ckpt}; go on with --resume")
    wanted = {key(j) for j in jobs}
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
