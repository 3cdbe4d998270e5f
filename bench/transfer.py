"""Transfer: the learned policy (or POUCT) in the full node graph against headless, on the same
scenarios.

For each of ``--scenarios`` seeded scenarios (the default office, ``--tasks`` tasks each,
``generate_scenario(office, seed, n, objects="tasks")`` as bench/delivery.py draws them), written
to a YAML file, ``./run.sh --scenario FILE --policy sarsa --weights W --rtf R`` runs the whole
node graph (its simulator at the graph's 0.01 s physics step, its tracker at
config/params/tracker.yaml's particles) until the task queue logs every task delivered, or
``--limit-s`` sim seconds, then stops it with SIGINT. The total completion time is the sim time of
the last delivery (the task queue's log line). The same scenarios and seeds run headless with
the delivery sweep's settings (errand_lab.bench.sweep: 300 particles, 0.05 s physics).

Decision latency: policy_node logs, for each decision after the first, the wall time from the
robot event that ended the previous command to the new command; the median and p95 over every
decision of every run are reported. Targets: the graph's mean within 10 % of headless; p95 under
20 ms.

Graph runs go one at a time (each is seven processes); each finished run is appended to
``transfer.checkpoint.jsonl`` (errand_lab.bench.results.rows_path), and ``--resume`` goes on from
it.

    python bench/transfer.py --weights config/policy/learned.yaml [--scenarios 20] [--resume]
    python bench/transfer.py --policy pouct        # 10 scenarios at rtf 1, 0.5 s a decision

``--policy pouct`` runs POUCT (``--pouct-time`` wall seconds a decision) in the graph and headless,
where each decision's wall time is charged to the sim clock: at real-time factor 1 the graph's
robot idles for the same time while the node plans, so both count thinking alike. A wall-time
budget makes POUCT's search differ from run to run (how many simulations fit), so
``--pouct-sims N`` gives it N simulations a decision instead, and both the graph (``--seed`` of the
scenario) and headless draw decision k's randomness from (seed, k) alone: the two differ only by
what the graph does differently (its beliefs, its physics step, its timing), and the thinking
itself: its wall time, charged to the sim clock, moves the world on by a few physics steps more
or less from run to run, and the people's random walks part from there. Each headless episode
runs ``--headless-repeats`` times (default 2 with ``--pouct-sims``), so the headless side's own
spread is measured beside the graph's difference. Headless thinking is charged ``--rtf`` sim
seconds a wall second, as the graph's robot idles at that factor, so a faster graph (rtf 5) runs
more scenarios in the same time. Its committed figures are bench/results/transfer_pouct_sims.json
(30 scenarios, rtf 5, 500 simulations). With the
committed settings (sarsa: 20 scenarios at rtf 10; pouct: 10 at rtf 1, 0.5 s) it writes
bench/results/transfer.json (transfer_pouct.json) and .png; with fewer,
runs/bench/transfer-scenariosN.json, its checkpoint beside it (errand_lab.bench.results' rule);
``--out`` chooses another file.

``--policy rollout`` and ``--policy guided`` run the rollout planner (``--rollout-time`` wall
seconds a decision, 0.5, at most 4096 draws a candidate) and the guided planner (``--guided-time``,
0.2, the shipped weights' learned Q as its prior), with the settings bench/planners.py measures
them at, through the graph at rtf 1 against headless, their thinking charged alike; 10 scenarios
each, written to bench/results/transfer_rollout.json and transfer_guided.json. A planner's
decision latency is its thinking, so only the sarsa run has a latency target.
"""

from __future__ import annotations

import json
import os
import re
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
from errand.policy.pouct import PouctConfig
from errand.policy.spec import PolicySpec
from errand_lab import episode as lab
from errand_lab.bench import sweep
from errand_lab.bench.results import (
    ROOT,
    header,
    parser,
    results_path,
    ros_env,
    rows_path,
    start_graph,
    write,
)
from errand_lab.stats import mean_ci95

TARGETS = {"graph_within_pct_of_headless": 10.0, "latency_p95_ms": 20.0}
#: The committed figures' settings per policy; any other run writes under runs/bench/
#: (errand_lab.bench.results' rule).
FULL = {
    "sarsa": {"scenarios": 20, "rtf": 10.0},
    "pouct": {"scenarios": 10, "rtf": 1.0},
    "pouct_sims": {"scenarios": 30, "rtf": 5.0},
    "rollout": {"scenarios": 10, "rtf": 1.0},
    "guided": {"scenarios": 10, "rtf": 1.0},
}
POUCT_TIME_S = 0.5
POUCT_SIMS = 500
ROLLOUT_TIME_S = 0.5  # bench/planners.py's budgets
GUIDED_TIME_S = 0.2
ROLLOUT_SAMPLES = 4096  # sweep.rollout's cap: the time binds
#: The committed wall seconds a decision of each planner.
TIME_S = {"pouct": POUCT_TIME_S, "rollout": ROLLOUT_TIME_S, "guided": GUIDED_TIME_S}
DELIVERED = re.compile(r"task (\d+): delivered at sim ([0-9.]+) s")
LATENCY = re.compile(r"decision at [0-9.]+ s \(([0-9.]+) ms after the event\)")


def write_scenario(path: Path, seed: int, n: int) -> None:
    import yaml
    from office_sim import CONFIG_DIR, generate_scenario, load_office, office_path
    from office_sim.scenario import scenario_to_dict

    office = load_office(office_path("default", CONFIG_DIR))
    scenario = generate_scenario(office, seed, n, objects="tasks")
    path.write_text(yaml.safe_dump(scenario_to_dict(scenario), sort_keys=False))


def graph_run(seed: int, n: int, policy: list, rtf: float, limit_s: float, work: Path) -> dict:
    """One run of the node graph; its deliveries' sim times and its decision latencies."""
    run_dir = work / f"seed{seed}"
    shutil.rmtree(run_dir, ignore_errors=True)  # a stale log would read as this run's deliveries
    run_dir.mkdir(parents=True)
    scenario = run_dir / "scenario.yaml"
    write_scenario(scenario, seed, n)
    env = ros_env(int(os.environ.get("TRANSFER_DOMAIN_ID", "87")))
    t0 = time.monotonic()
    proc = start_graph(
        "--scenario", scenario, *policy, "--rtf", rtf,
        "--run-dir", run_dir / "logs", env=env, stdout=subprocess.PIPE,
        stderr=subprocess.STDOUT, text=True, start_new_session=True,
    )  # fmt: skip
    log = run_dir / "logs" / "task_queue.log"
    deadline = t0 + 60.0 + limit_s / rtf
    times: dict[int, float] = {}
    while time.monotonic() < deadline and proc.poll() is None:
        time.sleep(1.0)
        if log.exists():
            times = {int(a): float(b) for a, b in DELIVERED.findall(log.read_text())}
        if len(times) >= n:
            break
    proc.send_signal(signal.SIGINT)
    try:
        out, _ = proc.communicate(timeout=60)
    except subprocess.TimeoutExpired:
        os.killpg(proc.pid, signal.SIGKILL)
        out, _ = proc.communicate()
    policy_log = run_dir / "logs" / "policy.log"
    lat = (
        [float(x) for x in LATENCY.findall(policy_log.read_text())] if policy_log.exists() else []
    )
    return {
        "seed": seed,
        "n": n,
        "delivered": len(times),
        "finished": len(times) >= n,
        "total_s": max(times.values()) if len(times) >= n else limit_s,
        "latency_ms": lat,
        "exit_status": proc.returncode,
        "wall_s": time.monotonic() - t0,
        "tail": out[-2000:] if proc.returncode else "",
    }


def headless_run(seed: int, n: int, arm: sweep.Arm | None = None, sims: int | None = None,
                 rtf: float = 1.0) -> dict:  # fmt: skip
    """The delivery sweep's episode of ``arm`` (the learned policy, or POUCT with a wall budget
    a decision, its thinking charged to the sim clock), or of POUCT with ``sims`` simulations a
    decision, each decision seeded as policy_node seeds it (``seed``, its index), its thinking
    charged ``rtf`` sim seconds a wall second (the graph's robot at that factor)."""
    if sims is not None:
        ep = lab.make_episode("default", seed=seed, n_tasks=n, physics_dt=sweep.PHYSICS_DT)
        spec = PolicySpec("pouct", pouct=PouctConfig(num_sims=sims), seed=seed)
        out = lab.run_spec(ep, spec, rng=np.random.default_rng([seed, n]),
                           particles=sweep.PARTICLES, time_limit_s=sweep.TIME_LIMIT_S,
                           charge_thinking=rtf)  # fmt: skip
        return {"total_s": out.total_s, "finished": out.finished,
                "decisions": len(out.result.decisions)}  # fmt: skip
    r = sweep.episode_row(("default", n, seed, arm))
    return {"total_s": r["total_s"], "finished": r["finished"]}


def main() -> None:
    ap = parser(__doc__, quick=False)
    ap.add_argument("--weights", default=str(ROOT / "config" / "policy" / "learned.yaml"),
                    help="the learned policy's weights file")  # fmt: skip
    ap.add_argument(
        "--policy",
        default="sarsa",
        choices=("sarsa", "pouct", "rollout", "guided"),
        help="the policy compared: sarsa (--weights), pouct (--pouct-time), rollout "
        "(--rollout-time) or guided (--guided-time, --weights)",
    )
    ap.add_argument("--pouct-time", type=float, default=POUCT_TIME_S,
                    help="pouct: wall seconds a decision")  # fmt: skip
    ap.add_argument("--rollout-time", type=float, default=ROLLOUT_TIME_S,
                    help="rollout: wall seconds a decision")  # fmt: skip
    ap.add_argument("--guided-time", type=float, default=GUIDED_TIME_S,
                    help="guided: wall seconds a decision")  # fmt: skip
    ap.add_argument(
        "--pouct-sims",
        type=int,
        default=None,
        help=f"pouct: simulations a decision instead (committed: {POUCT_SIMS})",
    )
    ap.add_argument(
        "--headless-repeats",
        type=int,
        default=None,
        help="headless episodes per scenario (default 1; 2 with --pouct-sims)",
    )
    ap.add_argument("--scenarios", type=int, default=None,
                    help="scenarios, each run twice (default: sarsa 20, pouct 10)")  # fmt: skip
    ap.add_argument("--tasks", type=int, default=3, help="tasks per scenario")
    ap.add_argument(
        "--rtf",
        type=float,
        default=None,
        help="the graph's real-time factor (default: sarsa 10, pouct 1)",
    )
    ap.add_argument("--limit-s", type=float, default=1500.0, help="sim seconds per run")
    ap.add_argument("--resume", action="store_true", help="go on from the checkpoint")
    a = ap.parse_args()
    full = FULL["pouct_sims" if a.policy == "pouct" and a.pouct_sims else a.policy]
    a.scenarios = full["scenarios"] if a.scenarios is None else a.scenarios
    a.rtf = full["rtf"] if a.rtf is None else a.rtf
    if a.policy in ("sarsa", "guided") and not Path(a.weights).is_file():
        sys.exit(f"--weights {a.weights}: no such file")
    # Anything but the committed command's settings is a reduced run (written under runs/bench/).
    short = [f"scenarios{a.scenarios}"] if a.scenarios < full["scenarios"] else []
    short += [
        f"{k}{v:g}"
        for k, v, want in (
            ("tasks", a.tasks, 3),
            ("rtf", a.rtf, full["rtf"]),
            ("limit", a.limit_s, 1500.0),
        )
        if v != want
    ]
    budget_s = getattr(a, f"{a.policy}_time", None)  # the planners' wall seconds a decision
    if budget_s is not None and budget_s != TIME_S[a.policy]:
        short.append(f"{a.policy}{budget_s:g}")
    sims = a.pouct_sims if a.policy == "pouct" else None
    if sims is not None:
        if sims < 1:
            sys.exit("--pouct-sims must be >= 1")
        short = [s for s in short if not s.startswith("pouct")]
        short += [f"sims{sims}"] if sims != POUCT_SIMS else []
    repeats = a.headless_repeats or (2 if sims else 1)
    name = ("transfer" if a.policy == "sarsa" else f"transfer_{a.policy}") + ("_sims" * bool(sims))
    out = results_path(name, a.out, short)
    ckpt = rows_path(out, "checkpoint")
    if a.policy == "sarsa":
        arm = sweep.sarsa(a.weights)
        policy = ["--policy", "sarsa", "--weights", a.weights]
        cfg = {"weights_sha256": arm.weights_sha256}
    elif a.policy == "rollout":
        arm = sweep.rollout(a.rollout_time)
        policy = ["--policy", "rollout", "--rollout-time", str(a.rollout_time),
                  "--rollout-samples", str(ROLLOUT_SAMPLES)]  # fmt: skip
        cfg = {"policy": "rollout", "rollout_time_s": a.rollout_time}
    elif a.policy == "guided":
        arm = sweep.guided(a.guided_time, a.weights)
        policy = ["--policy", "guided", "--guided-time", str(a.guided_time),
                  "--weights", a.weights]  # fmt: skip
        cfg = {"policy": "guided", "guided_time_s": a.guided_time,
               "weights_sha256": arm.weights_sha256}  # fmt: skip
    else:
        arm = sweep.pouct(a.pouct_time)
        policy = ["--policy", "pouct", "--pouct-time", str(a.pouct_time)]
        cfg = {"policy": "pouct", "pouct_time_s": a.pouct_time}
        if sims:
            policy = ["--policy", "pouct", "--pouct-sims", str(sims)]
            cfg = {"policy": "pouct", "pouct_sims": sims, "headless_repeats": repeats}
    cfg.update(tasks=a.tasks, rtf=a.rtf, limit_s=a.limit_s)
    done = {}
    if a.resume and ckpt.exists():
        lines = ckpt.read_text().splitlines()
        if json.loads(lines[0]) != cfg:
            sys.exit(f"{ckpt}: written with another configuration; run without --resume")
        for line in lines[1:]:
            row = json.loads(line)
            done[row["seed"]] = row
    else:
        ckpt.write_text(json.dumps(cfg) + "\n")
    work = ROOT / "runs" / name
    t0 = time.perf_counter()
    with ckpt.open("a") as f:
        for seed in range(a.scenarios):
            if seed in done:
                continue
            seeded = ["--seed", str(seed)] if sims else []  # the scenario's seed, every node's
            row = graph_run(seed, a.tasks, policy + seeded, a.rtf, a.limit_s, work)
            heads = [headless_run(seed, a.tasks, arm, sims, a.rtf) for _ in range(repeats)]
            row["headless"] = heads[0]
            if repeats > 1:
                row["headless_repeats_total_s"] = [h["total_s"] for h in heads]
            done[seed] = row
            f.write(json.dumps(row) + "\n")
            f.flush()
            print(f"  seed {seed}: graph {row['total_s']:.1f} s ({row['delivered']}/{a.tasks} "
                  f"delivered, exit {row['exit_status']}), headless "
                  f"{row['headless']['total_s']:.1f} s", flush=True)  # fmt: skip
    rows = [done[s] for s in sorted(done)]
    graph = [r["total_s"] for r in rows]
    head = [r["headless"]["total_s"] for r in rows]
    lat = np.concatenate([r["latency_ms"] for r in rows]) if rows else np.array([])
    gm, hm = float(np.mean(graph)), float(np.mean(head))
    result = {
        **header("transfer"),
        "command": "python bench/transfer.py " + " ".join(sys.argv[1:]),
        "config": {
            **cfg,
            **({"weights": a.weights} if a.policy in ("sarsa", "guided") else {}),
            "scenarios": len(rows),
            "office": "default",
        },  # fmt: skip
        "wall_s_this_run": time.perf_counter() - t0,
        "graph_total_s": mean_ci95(graph),
        "headless_total_s": mean_ci95(head),
        "graph_minus_headless_s": mean_ci95([g - h for g, h in zip(graph, head)]),
        "graph_vs_headless_pct": 100.0 * (gm - hm) / hm,
        "graph_unfinished": int(sum(not r["finished"] for r in rows)),
        "headless_unfinished": int(sum(not r["headless"]["finished"] for r in rows)),
        "graph_unclean_exits": int(sum(r["exit_status"] != 0 for r in rows)),
        **(self_spread(rows, hm) if repeats > 1 else {}),
        "latency_ms": {
            "decisions": int(lat.size),
            "median": float(np.median(lat)) if lat.size else None,
            "p95": float(np.percentile(lat, 95)) if lat.size else None,
            "max": float(lat.max()) if lat.size else None,
        },
        "per_scenario": [
            {
                "seed": r["seed"],
                "graph_total_s": r["total_s"],
                "headless_total_s": r["headless"]["total_s"],
                **(
                    {"headless_repeats_total_s": r["headless_repeats_total_s"]}
                    if "headless_repeats_total_s" in r
                    else {}
                ),
            }
            for r in rows
        ],  # fmt: skip
        "targets": TARGETS
        if a.policy == "sarsa"
        else {k: v for k, v in TARGETS.items() if k != "latency_p95_ms"},
    }
    print(f"graph {gm:.1f} s, headless {hm:.1f} s ({result['graph_vs_headless_pct']:+.1f} %); "
          f"decision latency median {result['latency_ms']['median']} ms, p95 "
          f"{result['latency_ms']['p95']} ms over {lat.size} decisions")  # fmt: skip
    write(result, out, plot)


def self_spread(rows: list, headless_mean: float) -> dict:
    """The headless side against itself: its second repeat minus its first, per scenario (what
    the graph's difference should be read beside)."""
    d = [r["headless_repeats_total_s"][1] - r["headless_repeats_total_s"][0] for r in rows]
    return {"headless_repeat_minus_first_s": mean_ci95(d),
            "headless_repeat_vs_first_pct": 100.0 * float(np.mean(d)) / headless_mean,
            "headless_repeat_abs_diff_s": float(np.mean(np.abs(d))),
            "graph_abs_diff_s": float(np.mean([abs(r["total_s"] - r["headless"]["total_s"])
                                               for r in rows])),
            "headless_repeats_identical": all(len(set(r["headless_repeats_total_s"])) == 1
                                              for r in rows)}  # fmt: skip


def plot(out, plt):
    fig, axes = plt.subplots(1, 2, figsize=(10, 4))
    per = out["per_scenario"]
    axes[0].scatter([p["headless_total_s"] for p in per], [p["graph_total_s"] for p in per], s=12)
    hi = max([p["graph_total_s"] for p in per] + [p["headless_total_s"] for p in per])
    axes[0].plot([0, hi], [0, hi], color="gray", lw=1)
    pct = out["graph_vs_headless_pct"]
    axes[0].set(xlabel="headless total completion, s", ylabel="node graph, s",
                title=f"transfer: graph {pct:+.1f} % vs headless")  # fmt: skip
    lat = out["latency_ms"]
    axes[1].bar(["median", "p95", "max"], [lat["median"] or 0, lat["p95"] or 0, lat["max"] or 0])
    axes[1].axhline(20.0, color="gray", ls=":", label="p95 target")
    axes[1].set(ylabel="ms", title=f"decision latency, {lat['decisions']} decisions")
    axes[1].legend()
    return fig


if __name__ == "__main__":
    main()
