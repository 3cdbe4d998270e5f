"""How the cost grows: as offices, entities, queues, particles and workers grow.

Parts (``--parts``, comma-separated; each writes its keys as it ends):

- ``tracker``: the region filter's time per update on one core (the headless runner's timing of
  ``Tracker.update``, fed the depth camera of a robot patrolling a generated office), against
  entities x particles (20 regions) and against regions (30 entities, 300 particles). The graph
  updates at 2 Hz: 500 ms an update is the ceiling. Target: 2 Hz at 100 entities x 300 particles.
- ``decisions``: each policy's decision latency (wall ms of ``decide``, the features of every
  candidate included) over headless episodes, against open tasks and regions; manual and the
  learned policy (the shipped weights) everywhere, POUCT at its 0.1 s budget on a subset.
  Target: the learned policy's p95 under 50 ms at 50 open tasks in a 60-region office.
- ``sim``: headless simulator speed: wall ms a physics step (0.05 s) and a depth scan, sim seconds
  per wall second, against regions and entities.
- ``memory``: each node's peak resident memory (VmHWM) in the graph (``./run.sh --rtf 2``) on the
  default office and on a 60-region office with 120 entities.
- ``fanout``: episodes a second against workers: local processes (1, 2), Ray on this machine
  (1, 2) and a two-node Ray cluster on this machine (2), the same 24 manual episodes each; the
  overhead an episode of Ray against local processes.

Offices are ``office_sim.generate.generate_sized_office`` (regions exact; people p0.., objects
o0..), written to runs/bench/scale-offices/. Timings are medians of what each measurement ran;
run it with nothing else on the machine. A ``--quick`` run (small grids) writes
runs/bench/scale-quick.json.

    python bench/scale.py [--quick] [--parts tracker,decisions,sim,memory,fanout]
"""

from __future__ import annotations

import os
import re
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
from errand_lab.bench.results import (
    ROOT,
    RUNS,
    header,
    one_thread,
    parser,
    pin_to_one_core,
    previous,
    results_path,
    ros_env,
    run_parts,
)

FULL = {
    "tracker": {"entities": [10, 30, 60, 100, 120], "particles": [100, 300, 1000, 3000],
                "regions": [5, 20, 40, 60], "updates": 40},
    "decisions": {"regions": [5, 20, 40, 60], "tasks": [1, 10, 25, 50], "seeds": 3,
                  "time_limit_s": 240.0, "pouct_regions": [20, 60], "pouct_tasks": [1, 10, 25],
                  "pouct_budget_s": 0.1},
    "sim": {"regions": [5, 20, 40, 60], "entities": [10, 60, 120], "sim_s": 60.0},
    "memory": {"offices": ["default", "sized-60-20-100"], "duration_s": 40.0, "rtf": 2.0},
    "fanout": {"episodes": 24, "repeats": 3},
}  # fmt: skip
QUICK = {
    "tracker": {"entities": [10, 60], "particles": [100, 300], "regions": [5, 20], "updates": 10},
    "decisions": {"regions": [5, 20], "tasks": [1, 10], "seeds": 1, "time_limit_s": 60.0,
                  "pouct_regions": [5], "pouct_tasks": [1], "pouct_budget_s": 0.1},
    "sim": {"regions": [5, 20], "entities": [10, 60], "sim_s": 10.0},
    "memory": {"offices": ["default"], "duration_s": 10.0, "rtf": 2.0},
    "fanout": {"episodes": 4, "repeats": 1},
}  # fmt: skip
TARGETS = {"tracker_ms_per_update_100x300": 500.0, "sarsa_decide_p95_ms_50_tasks_60_regions": 50.0}
OFFICES = RUNS / "scale-offices"


def sized_office(regions: int, people: int, objects: int) -> Path:
    """The generated office file of this size (seed 0), written once."""
    import yaml
    from office_sim.generate import generate_sized_office

    path = OFFICES / f"sized-{regions}-{people}-{objects}.yaml"
    if not path.exists():
        OFFICES.mkdir(parents=True, exist_ok=True)
        path.write_text(yaml.safe_dump(generate_sized_office(0, regions, people, objects)))
    return path


def split(entities: int) -> tuple[int, int]:
    """(people, objects) of ``entities``: a fifth people (at least one)."""
    people = max(1, entities // 5)
    return people, entities - people


def fit_line(x, y) -> dict:
    """Least squares y = a + b x and its R^2."""
    x, y = np.asarray(x, float), np.asarray(y, float)
    b, a = np.polyfit(x, y, 1)
    pred = a + b * x
    ss = float(((y - y.mean()) ** 2).sum())
    return {"intercept": float(a), "slope": float(b),
            "r2": 1.0 - float(((y - pred) ** 2).sum()) / ss if ss > 0 else 1.0}  # fmt: skip


# ---------------------------------------------------------------- tracker
def tracker_update_ms(regions: int, entities: int, particles: int, updates: int) -> dict:
    from errand.headless import office_models, run_tracking
    from errand.observation import ObservationModel
    from errand.tracking import FilterConfig, Tracker
    from errand_lab.bench.sweep import patrol_driver
    from office_sim import make_world

    w = make_world(str(sized_office(regions, *split(entities))), seed=1, objects="all")
    reg, priors, infos = office_models(w.office)
    tr = {"region": Tracker(reg, priors, "region", FilterConfig(particles),
                            rng=np.random.default_rng(1))}  # fmt: skip
    rng = np.random.default_rng(0)
    rec = run_tracking(w, tr, infos, ObservationModel(), rng, 0.5 * updates,
                       on_idle=patrol_driver(rng, w.region_names))  # fmt: skip
    ms = 1e3 * np.asarray(rec.update_s["region"])
    return {"regions": regions, "entities": len(priors), "particles": particles,
            "updates": int(ms.size), "median_ms": float(np.median(ms)),
            "p95_ms": float(np.percentile(ms, 95)), "mean_ms": float(ms.mean())}  # fmt: skip


class one_core:
    """This process on one core for the block (pin_to_one_core), and on all of its own after."""

    def __enter__(self):
        self._cpus = os.sched_getaffinity(0)
        pin_to_one_core()

    def __exit__(self, *exc):
        os.sched_setaffinity(0, self._cpus)


def tracker_part(cfg: dict) -> dict:
    with one_core():
        return _tracker_part(cfg)


def _tracker_part(cfg: dict) -> dict:
    grid = []
    for e in cfg["entities"]:
        for p in cfg["particles"]:
            grid.append(tracker_update_ms(20, e, p, cfg["updates"]))
            print(f"  tracker 20 regions, {e} entities x {p} particles: "
                  f"{grid[-1]['median_ms']:.1f} ms an update", flush=True)  # fmt: skip
    by_regions = []
    for r in cfg["regions"]:
        by_regions.append(tracker_update_ms(r, 30, 300, cfg["updates"]))
        print(f"  tracker {r} regions, 30 x 300: {by_regions[-1]['median_ms']:.1f} ms", flush=True)
    fit = fit_line([g["entities"] * g["particles"] for g in grid], [g["median_ms"] for g in grid])
    at = [g for g in grid if g["entities"] == 100 and g["particles"] == 300]
    out = {"settings": cfg, "grid": grid, "by_regions": by_regions,
           "fit_ms_vs_entity_particles": fit,
           "fit_ms_vs_regions": fit_line(cfg["regions"], [b["median_ms"] for b in by_regions]),
           "max_entity_particles_at_2hz": (500.0 - fit["intercept"]) / fit["slope"]
           if fit["slope"] > 0 else None}  # fmt: skip
    if at:
        out["ms_at_100x300"] = at[0]["median_ms"]
        out["meets_2hz_at_100x300"] = at[0]["median_ms"] < 500.0
    return {"tracker": out}


# ---------------------------------------------------------------- decisions
def decide_ms(job) -> dict:
    """(policy, regions, tasks, seed, time_limit_s, budget_s) -> an episode's decision times."""
    policy, regions, tasks, seed, limit, budget = job
    import errand_lab.episode as lab
    from errand.policy.pouct import PouctConfig
    from errand.policy.sarsa import SarsaConfig
    from errand.policy.spec import PolicySpec

    office = lab.load_office_named(str(sized_office(regions, 10, max(60, tasks + 10))))
    ep = lab.make_episode(office, seed=seed, n_tasks=tasks)
    if policy == "sarsa":  # the shipped weights in the default settings (most_likely, raw)
        spec = PolicySpec(policy, weights=str(ROOT / "config" / "policy" / "learned.yaml"),
                          sarsa=SarsaConfig())  # fmt: skip
    elif policy == "pouct":
        spec = PolicySpec(policy, pouct=PouctConfig(planning_time_s=budget))
    else:
        spec = PolicySpec(policy)
    out = lab.run_spec(ep, spec, rng=np.random.default_rng([seed, 1]),
                       policy_rng=np.random.default_rng(seed), particles=100,
                       time_limit_s=limit)  # fmt: skip
    return {"policy": policy, "regions": regions, "tasks": tasks, "seed": seed,
            "decide_ms": [1e3 * x for x in out.result.decide_s]}  # fmt: skip


def decisions_part(cfg: dict, fan) -> dict:
    jobs = [(p, r, n, s, cfg["time_limit_s"], None)
            for r in cfg["regions"] for n in cfg["tasks"] for s in range(cfg["seeds"])
            for p in ("manual", "sarsa")]  # fmt: skip
    jobs += [("pouct", r, n, 0, cfg["time_limit_s"] / 2, cfg["pouct_budget_s"])
             for r in cfg["pouct_regions"] for n in cfg["pouct_tasks"]]  # fmt: skip
    rows = fan.map(decide_ms, jobs)
    cells = {}
    for row in rows:
        key = f"{row['policy']}/{row['regions']}/{row['tasks']}"
        cells.setdefault(key, []).extend(row["decide_ms"])
    out = {}
    for key, ms in cells.items():
        p, r, n = key.split("/")
        ms = np.asarray(ms)
        out[key] = {"policy": p, "regions": int(r), "tasks": int(n), "decisions": int(ms.size),
                    "median_ms": float(np.median(ms)) if ms.size else None,
                    "p95_ms": float(np.percentile(ms, 95)) if ms.size else None}  # fmt: skip
        print(f"  {p:6s} {r:>2} regions {n:>2} tasks: p95 {out[key]['p95_ms']:.1f} ms "
              f"({ms.size} decisions)", flush=True)  # fmt: skip
    res = {"settings": cfg, "cells": out}
    for p in ("manual", "sarsa"):
        pts = [c for c in out.values() if c["policy"] == p and c["p95_ms"] is not None]
        res[f"fit_{p}_p95_ms_vs_tasks_x_regions"] = fit_line(
            [c["tasks"] * c["regions"] for c in pts], [c["p95_ms"] for c in pts]
        )
    big = out.get("sarsa/60/50")
    if big:
        res["sarsa_p95_ms_50_tasks_60_regions"] = big["p95_ms"]
    return {"decisions": res}


# ---------------------------------------------------------------- sim
def sim_speed(regions: int, entities: int, sim_s: float) -> dict:
    from errand_lab.bench.sweep import patrol_driver
    from office_sim import make_world

    w = make_world(str(sized_office(regions, *split(entities))), seed=1, objects="all")
    drive = patrol_driver(np.random.default_rng(0), w.region_names)
    steps = int(sim_s / w.config.physics_dt)
    scan_every = int(round(0.5 / w.config.physics_dt))
    step_s, scan_s = [], []
    for i in range(steps):
        if not w.busy():
            drive(w)
        t0 = time.perf_counter()
        w.step()
        step_s.append(time.perf_counter() - t0)
        if i % scan_every == 0:
            t0 = time.perf_counter()
            w.depth_scan()
            scan_s.append(time.perf_counter() - t0)
    wall = sum(step_s) + sum(scan_s)
    return {"regions": regions, "entities": len(w.office.entities),
            "step_ms": 1e3 * float(np.median(step_s)), "scan_ms": 1e3 * float(np.median(scan_s)),
            "sim_s_per_wall_s": sim_s / wall}  # fmt: skip


def sim_part(cfg: dict) -> dict:
    rows = []
    for r in cfg["regions"]:
        for e in cfg["entities"]:
            with one_core():
                rows.append(sim_speed(r, e, cfg["sim_s"]))
            print(f"  sim {r} regions {e} entities: {rows[-1]['sim_s_per_wall_s']:.0f} x real "
                  f"time", flush=True)  # fmt: skip
    return {"sim": {"settings": cfg, "rows": rows}}


# ---------------------------------------------------------------- memory
def graph_memory(office: str, duration_s: float, rtf: float, domain: int) -> dict:
    """Each node's peak resident memory over one ./run.sh (sampled every 0.5 s)."""
    if office.startswith("sized-"):
        office = str(sized_office(*map(int, office.split("-")[1:])))
    run_dir = RUNS / f"scale-memory-{Path(office).stem}"
    cmd = [str(ROOT / "run.sh"), "--office", office, "--rtf", str(rtf), "--duration",
           str(duration_s), "--run-dir", str(run_dir)]  # fmt: skip
    log = RUNS / f"scale-memory-{Path(office).stem}.out"
    with log.open("w") as f:
        proc = subprocess.Popen(cmd, cwd=ROOT, env=ros_env(domain), stdout=f,
                                stderr=subprocess.STDOUT)  # fmt: skip
        peak: dict = {}
        while proc.poll() is None:
            for name, pid in re.findall(r"started (\w+) \(pid (\d+)\)", log.read_text()):
                try:
                    status = Path(f"/proc/{pid}/status").read_text()
                except OSError:
                    continue
                m = re.search(r"VmHWM:\s+(\d+) kB", status)
                if m:
                    peak[name] = max(peak.get(name, 0), int(m[1]))
            time.sleep(0.5)
    return {"office": Path(office).stem, "exit": proc.returncode,
            "peak_rss_mb": {k: v / 1024 for k, v in sorted(peak.items())}}  # fmt: skip


def memory_part(cfg: dict) -> dict:
    rows = [graph_memory(o, cfg["duration_s"], cfg["rtf"], 221 + i)
            for i, o in enumerate(cfg["offices"])]  # fmt: skip
    for r in rows:
        print(f"  memory {r['office']}: " + ", ".join(
            f"{k} {v:.0f} MB" for k, v in r["peak_rss_mb"].items()), flush=True)  # fmt: skip
    return {"memory": {"settings": cfg, "rows": rows}}


# ---------------------------------------------------------------- fan-out
def fanout_part(cfg: dict) -> dict:
    from errand_lab.bench import sweep
    from errand_lab.fanout import FanOut, LocalCluster

    jobs = [("default", 2, s, sweep.MANUAL) for s in range(cfg["episodes"])]

    def run(workers, ray=None) -> dict:
        t0 = time.perf_counter()
        with FanOut(workers, sweep.quiet_worker, ray=ray) as fan:
            start = time.perf_counter() - t0
            walls = []
            for _ in range(cfg["repeats"]):
                t1 = time.perf_counter()
                rows = fan.map(sweep.episode_row, jobs)
                walls.append(time.perf_counter() - t1)
        wall = float(np.median(walls))
        return {"workers": workers, "start_s": start, "sweep_s": wall,
                "episodes_per_s": len(jobs) / wall,
                "episode_compute_s": float(np.mean([r["wall_s"] for r in rows])),
                "totals": [round(r["total_s"], 2) for r in rows]}  # fmt: skip

    arms = {}
    for w in (1, 2):
        arms[f"local-{w}"] = run(w)
    for w in (1, 2):
        arms[f"ray-{w}"] = run(w, ray="")
    with LocalCluster(nodes=2, cpus=1) as cluster:
        arms["ray-cluster-2"] = run(2, ray=cluster.address)
    for k, v in arms.items():
        print(f"  {k:14s} {v['episodes_per_s']:.2f} episodes/s (start {v['start_s']:.1f} s)",
              flush=True)  # fmt: skip
    same = len({tuple(v.pop("totals")) for v in arms.values()}) == 1
    n = len(jobs)
    out = {"settings": cfg, "arms": arms, "same_results_every_arm": same,
           "ray_overhead_ms_per_episode": {
               str(w): 1e3 * (arms[f"ray-{w}"]["sweep_s"] - arms[f"local-{w}"]["sweep_s"]) / n
               for w in (1, 2)},
           "cluster_overhead_ms_per_episode": 1e3 * (
               arms["ray-cluster-2"]["sweep_s"] - arms["local-2"]["sweep_s"]) / n}  # fmt: skip
    return {"fanout": out}


# ---------------------------------------------------------------- plot
def plot(out, plt):
    fig, ax = plt.subplots(1, 5, figsize=(24, 4))
    if "tracker" in out:
        t = out["tracker"]
        for p in t["settings"]["particles"]:
            g = [x for x in t["grid"] if x["particles"] == p]
            ax[0].plot([x["entities"] for x in g], [x["median_ms"] for x in g], marker="o",
                       label=f"{p} particles")  # fmt: skip
        ax[0].axhline(500, color="k", ls="--", lw=0.8, label="2 Hz")
        ax[0].set(xlabel="entities (20 regions)", ylabel="ms an update (one core)",
                  yscale="log", title="tracker")  # fmt: skip
        ax[0].legend(fontsize=7)
    if "decisions" in out:
        c = out["decisions"]["cells"].values()
        for p, ls in (("manual", ":"), ("sarsa", "-"), ("pouct", "--")):
            for r in sorted({x["regions"] for x in c if x["policy"] == p}):
                mine = [x for x in c if x["policy"] == p and x["regions"] == r and x["p95_ms"]]
                pts = sorted((x["tasks"], x["p95_ms"]) for x in mine)
                if pts:
                    ax[1].plot(*zip(*pts), ls=ls, marker="o", ms=3, label=f"{p}, {r} regions")
        ax[1].axhline(50, color="k", ls="--", lw=0.8)
        ax[1].set(xlabel="open tasks", ylabel="decision p95, ms", yscale="log",
                  title="decisions")  # fmt: skip
        ax[1].legend(fontsize=6)
    if "sim" in out:
        rows = out["sim"]["rows"]
        for e in sorted({r["entities"] for r in rows}):
            g = [r for r in rows if r["entities"] == e]
            ax[2].plot([r["regions"] for r in g], [r["sim_s_per_wall_s"] for r in g], marker="o",
                       label=f"{e} entities")  # fmt: skip
        ax[2].set(xlabel="regions", ylabel="sim s per wall s (one core)", title="headless sim")
        ax[2].legend(fontsize=7)
    if "memory" in out:
        rows = out["memory"]["rows"]
        names = sorted({k for r in rows for k in r["peak_rss_mb"]})
        for i, r in enumerate(rows):
            ax[3].bar(np.arange(len(names)) + 0.4 * i, [r["peak_rss_mb"].get(n, 0) for n in names],
                      width=0.4, label=r["office"])  # fmt: skip
        ax[3].set_xticks(np.arange(len(names)) + 0.2, names, rotation=30, fontsize=7)
        ax[3].set(ylabel="peak RSS, MB", title="node memory")
        ax[3].legend(fontsize=7)
    if "fanout" in out:
        arms = out["fanout"]["arms"]
        ax[4].bar(list(arms), [a["episodes_per_s"] for a in arms.values()])
        ax[4].set_xticks(range(len(arms)), list(arms), rotation=30, fontsize=7)
        ax[4].set(ylabel="episodes / s", title="fan-out (24 manual episodes)")
    return fig


def main():
    one_thread()  # one BLAS thread here and in the workers forked from here
    from errand_lab import fanout

    ap = parser(__doc__)
    ap.add_argument("--parts", default="tracker,decisions,sim,memory,fanout",
                    help="the parts to run, comma-separated")  # fmt: skip
    fanout.add_arguments(ap)
    a = ap.parse_args()
    cfg = QUICK if a.quick else FULL
    path = results_path("scale", a.out, ["quick"] if a.quick else [])
    out = previous(path, fresh=a.quick)
    out.update(header("scale"))
    out["command"] = " ".join(["python", "bench/scale.py", *sys.argv[1:]])
    out["targets"] = TARGETS
    with fanout.from_args(a) as fan:
        run_parts(out, a.parts, {
            "tracker": lambda: tracker_part(cfg["tracker"]),
            "decisions": lambda: decisions_part(cfg["decisions"], fan),
            "sim": lambda: sim_part(cfg["sim"]),
            "memory": lambda: memory_part(cfg["memory"]),
            "fanout": lambda: fanout_part(cfg["fanout"]),
        }, path, plot)  # fmt: skip


if __name__ == "__main__":
    main()
