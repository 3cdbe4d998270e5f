"""Simulator speed.

(a) headless: sim seconds per wall second of office_sim on one core, with every sensor at its rate
    (laser 10 Hz, depth camera 2 Hz, ground truth 2 Hz) and the robot driving between regions;
(b) over DDS: the real-time factor the sim and observation nodes sustain as separate processes
    (./run.sh) without falling behind: for each target, the achieved factor (sim seconds over wall
    seconds, as the sim logs it) and whether every depth scan after the first 10 % of sim time
    became an observation (the two nodes' own published counts).

    python bench/sim_speed.py [--quick]     (writes bench/results/sim_speed.json and .png;
                                            --quick: runs/bench/sim_speed-quick.json)
"""

from __future__ import annotations

import json
import multiprocessing
import os
import time
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

import numpy as np
from errand_lab.bench.results import (
    arguments,
    header,
    pin_to_one_core,
    ros_env,
    start_graph,
    write,
)

#: The default office's first five objects (with its people, the benchmark's load).
OBJECTS = ("mug", "stapler", "book", "laptop", "parcel")


def headless(sim_s: float, seed: int) -> dict:
    from office_sim import make_world
    from office_sim.commands import MOVE_TO, Command

    pin_to_one_core()
    w = make_world("default", seed=seed, objects=OBJECTS)
    rng = np.random.default_rng(seed)
    steps = {
        "laser": w.config.steps(0.1),
        "depth": w.config.steps(0.5),
        "truth": w.config.steps(0.5),
    }
    names = w.region_names
    cid = 0
    t0 = time.perf_counter()
    n = w.config.steps(sim_s)
    for _ in range(n):
        if not w.busy():
            cid += 1
            w.command(
                Command(MOVE_TO, cid, region=names[rng.integers(len(names))], duration_s=30.0)
            )
        w.step()
        k = w.step_count
        if k % steps["laser"] == 0:
            w.laser_scan()
        if k % steps["depth"] == 0:
            w.depth_scan()
        if k % steps["truth"] == 0:
            w.ground_truth()
    wall = time.perf_counter() - t0
    return {
        "sim_s": sim_s,
        "wall_s": wall,
        "sim_s_per_wall_s": sim_s / wall,
        "commands": cid,
        "distance_m": w.trajectory_length_m,
    }


def over_dds(target: float, sim_s: float, domain: int) -> dict:
    """Run ./run.sh at ``target``; count /depth/scan and /observations from here."""
    import rclpy
    import rclpy.qos as q
    from errand_interfaces.msg import EntityObservations
    from rclpy.node import Node
    from sensor_msgs.msg import LaserScan

    ctx = rclpy.Context()
    rclpy.init(context=ctx, domain_id=domain)
    node = Node("bench_probe", context=ctx)
    seen = {"depth": [], "obs": []}

    def stamp(m):
        return m.header.stamp.sec + m.header.stamp.nanosec * 1e-9

    be = q.QoSProfile(depth=1000, reliability=q.ReliabilityPolicy.BEST_EFFORT)
    node.create_subscription(
        LaserScan, "/depth/scan", lambda m: seen["depth"].append(stamp(m)), be
    )
    node.create_subscription(
        EntityObservations, "/observations", lambda m: seen["obs"].append(stamp(m)), 1000
    )
    from rclpy.executors import SingleThreadedExecutor

    ex = SingleThreadedExecutor(context=ctx)
    ex.add_node(node)
    run_dir = Path("/tmp") / f"errand-bench-{os.getpid()}-{target}"
    proc = start_graph(
        "--rtf", target, "--duration", sim_s, "--run-dir", run_dir, env=ros_env(domain)
    )
    while proc.poll() is None:
        ex.spin_once(timeout_sec=0.01)
    for _ in range(50):
        ex.spin_once(timeout_sec=0.01)
    ex.shutdown()
    node.destroy_node()
    rclpy.try_shutdown(context=ctx)
    # Achieved factor as the sim measures it at the source (its log, every 10 sim s), over the
    # steady state: the first 10 % of sim time (start-up, discovery) is skipped. This probe is
    # itself CPU-starved on two cores, so its own receive times would skew the figure.
    import re

    log = (run_dir / "sim.log").read_text()
    per = [
        (float(t), float(f))
        for t, f in re.findall(r"sim t=([0-9.]+) s, achieved real-time factor ([0-9.]+)", log)
    ]
    steady = [f for t, f in per if t > 0.1 * sim_s]
    achieved = float(np.mean(steady)) if steady else float("nan")
    # Every depth scan of the steady window (one per 0.5 sim s) must come out as an observation.
    # Counted at the source: the sim's and the observation node's own published counts (their
    # logs), allowing the start-up window's scans; this probe's counts are reported beside them
    # (on two busy cores it can match the observation node's publisher seconds late).
    lo = 0.1 * sim_s
    expected = int(np.floor(sim_s / 0.5)) - int(np.ceil(lo / 0.5)) + 1
    obs = sum(1 for t in set(seen["obs"]) if t >= lo - 1e-9)
    depth = sum(1 for t in set(seen["depth"]) if t >= lo - 1e-9)
    sent = {name: published(run_dir / f"{name}.log") for name in ("sim", "observation")}
    scans = sent["sim"].get("/depth/scan", 0)
    made = sent["observation"].get("/observations", 0)
    startup = int(np.ceil(lo / 0.5))
    return {
        "target": target,
        "sim_s": sim_s,
        "achieved": achieved,
        "achieved_min_10s": float(min(steady)) if steady else float("nan"),
        "exit_code": proc.returncode,
        "steady_window_s": [lo, sim_s],
        "depth_scans_expected": expected,
        "depth_scans_seen": depth,
        "observations_seen": obs,
        "depth_scans_published": scans,
        "observations_published": made,
        "kept_up": bool(
            proc.returncode == 0
            and scans >= expected
            and made >= scans - startup
            and (target == 0 or achieved >= 0.95 * target)
        ),
    }


def published(log: Path) -> dict:
    """The ``published {...}`` counts a node logs when it stops ({} if it did not)."""
    import re

    found = re.findall(r"published (\{.*\})", log.read_text()) if log.exists() else []
    return json.loads(found[-1]) if found else {}


def main():
    a = arguments("sim_speed", __doc__)

    # (a) in a child process pinned to one core, so the DDS runs below keep both cores.
    sim_s = 60.0 if a.quick else 600.0
    with ProcessPoolExecutor(1, mp_context=multiprocessing.get_context("spawn")) as child:
        runs = list(child.map(headless, [sim_s] * 3, (0, 1, 2)))
    head = {
        "runs": runs,
        "sim_s_per_wall_s": float(np.median([r["sim_s_per_wall_s"] for r in runs])),
    }
    print(
        f"(a) headless, one core: {head['sim_s_per_wall_s']:.1f} sim s per wall s "
        f"(median of {len(runs)} runs of {sim_s:.0f} sim s)"
    )

    # (b)
    targets = [5.0, 10.0, 20.0, 40.0, 0.0] if not a.quick else [10.0, 0.0]
    dds = []
    for i, tgt in enumerate(targets):
        wall_goal = 4.0 if a.quick else 10.0
        duration = max(30.0, wall_goal * (tgt if tgt > 0 else 60.0))
        r = over_dds(tgt, duration, domain=215 + i)
        dds.append(r)
        print(
            f"(b) target {tgt:>5}: achieved {r['achieved']:6.1f}, "
            f"{r['observations_published']}/{r['depth_scans_published']} depth scans became "
            f"observations ({r['observations_seen']}/{r['depth_scans_expected']} steady-state "
            f"ones seen by the probe), {'kept up' if r['kept_up'] else 'FELL BEHIND'}"
        )
    # Sustained: the highest requested factor met (within 5 %) with every observation delivered.
    sustained = max([r["target"] for r in dds if r["kept_up"] and r["target"] > 0], default=0.0)
    unpaced = next((r for r in dds if r["target"] == 0), None)
    print(
        f"(b) sustained real-time factor over DDS: {sustained:g} (highest requested factor held, "
        f"no observation lost)"
    )
    if unpaced:
        print(
            f"(b) unpaced (--rtf 0): {unpaced['achieved']:.1f}, "
            f"{'no' if unpaced['kept_up'] else 'some'} observations lost"
        )

    out = {
        **header("sim_speed"),
        "headless": head,
        "dds": dds,
        "dds_sustained_rtf": sustained,
        "dds_unpaced_rtf": unpaced["achieved"] if unpaced else None,
        "targets": {"headless_min": 50.0, "dds_min": 10.0},
    }
    write(out, a.out, plot)


def plot(out, plt):
    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(9, 3.4))
    h = [r["sim_s_per_wall_s"] for r in out["headless"]["runs"]]
    ax1.bar(range(len(h)), h, color="tab:blue")
    ax1.axhline(50, color="k", ls="--", lw=1, label="target 50")
    ax1.set(title="(a) headless, one core", xlabel="seed", ylabel="sim s / wall s")
    ax1.legend()
    d = out["dds"]
    labels = [("max" if r["target"] == 0 else f"{r['target']:g}") for r in d]
    ax2.bar(
        range(len(d)),
        [r["achieved"] for r in d],
        color=["tab:green" if r["kept_up"] else "tab:red" for r in d],
    )
    ax2.plot(range(len(d)), [r["target"] or np.nan for r in d], "k_", ms=20, label="target")
    ax2.axhline(10, color="k", ls="--", lw=1, label="goal 10")
    ax2.set_xticks(range(len(d)), labels)
    ax2.set(title="(b) sim + observation over DDS", xlabel="requested RTF", ylabel="achieved RTF")
    ax2.legend()
    return fig


if __name__ == "__main__":
    main()
