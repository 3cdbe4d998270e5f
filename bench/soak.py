"""Soak: the whole node graph for an hour of wall time, under work that does not run out.

``./run.sh --rtf 5 --return-after R --record DIR`` runs the default office and scenario, every
graph topic recorded into an MCAP bag, each handed-over object left back in the office R sim
seconds later (decision 109) so that it can be asked for again. A client (an rclpy node of this
process, over ``/tasks/add`` and ``/tasks/cancel``, each request with an id of its own, retried
with it when no answer comes) adds a task every ``--every-s`` sim seconds for an object that has
no open task and that no person holds, drawn at random among the scenario's five, to one of its
four people at random, priority 1-10 (R is 60 s, so that five objects go round); it
cancels one in five of the tasks it added, alternately 10 sim s after the add (pending) and as
soon as ``/tasks`` shows it PICKED_UP (carried). Every 10 wall seconds it samples each node
process's RSS and CPU time (``/proc``). After ``--wall-s`` (and at least ``--min-accepted``
accepted, at most 1.2 times the hour) it stops adding, waits until every accepted task has
ended (at most ``--drain-s`` wall seconds), and stops the graph with SIGINT.

Figures: every task's end (status, reasons); each node's RSS over time, and its growth after
the first five minutes (the median of the last five minutes minus that of minutes 5-10); each
node's CPU share; each recorded topic's loss (the recorder's count of gaps in each publisher's
sequence numbers, and each node's published count against the bag's); the decision latency
(policy_node's log: event to command, wall ms) p95 in each five minutes against the first
five minutes'. Targets: every task ends; no node's RSS grows more than 10 MB; no recorded
topic loses a message; every five minutes' decision p95 within 2x the first five minutes'.

Samples and task records go to a checkpoint as they come (``soak.checkpoint.jsonl``), so an
interrupted run keeps what it measured; ``--resume`` runs what is left of the hour as a new
segment (a new graph: a soak cannot resume a process), and the figures are per segment.

    python bench/soak.py                    # one hour at rtf 5: bench/results/soak.json
    python bench/soak.py --wall-s 300       # five minutes: runs/bench/soak-wall300.json
"""

from __future__ import annotations

import ast
import json
import os
import re
import signal
import subprocess
import time
from pathlib import Path

import numpy as np
from errand_lab.bench.results import (
    ROOT,
    RESULTS,
    header,
    parser,
    results_path,
    ros_env,
    rows_path,
    start_graph,
    write,
)
from office_sim import load_scenario, make_world

FULL = {"wall_s": 3600.0, "rtf": 5.0, "every_s": 60.0}
TARGETS = {"accepted": 300, "rss_growth_mb": 10.0, "latency_p95_ratio": 2.0, "lost": 0,
           "unended": 0}  # fmt: skip
FIRST_S = 300.0  # "the first five minutes"
SAMPLE_S = 10.0
STARTED = re.compile(r"started (\w+) \(pid (\d+)\)")
LATENCY = re.compile(r"decision at ([0-9.]+) s \(([0-9.]+) ms after the event\)")
PUBLISHED = re.compile(r"published (\{.*\})")
LOST = re.compile(r"messages lost before reaching the recorder: (\{.*\})")
CLOSED = re.compile(r"bag \S+ closed: \d+ messages (\{.*\})")
OPEN = (0, 1, 2)  # Task.STATUS_PENDING, ACTIVE, PICKED_UP
STATUS = {0: "pending", 1: "active", 2: "picked up", 3: "delivered", 4: "cancelled", 5: "failed"}


class Client:
    """The task client: adds, cancels and what it heard, on its own rclpy node (sim time)."""

    def __init__(self, domain: int, seed: int, every_s: float):
        import rclpy
        from errand_interfaces.msg import RobotState, TaskQueue
        from errand_interfaces.srv import AddTask, CancelTask
        from rclpy.parameter import Parameter
        from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy

        self.rclpy, self.AddTask, self.CancelTask = rclpy, AddTask, CancelTask
        self.ctx = rclpy.Context()
        rclpy.init(context=self.ctx, domain_id=domain)
        self.node = rclpy.create_node(
            "soak_client", context=self.ctx,
            parameter_overrides=[Parameter("use_sim_time", value=True)],
        )  # fmt: skip
        latched = QoSProfile(depth=10, reliability=ReliabilityPolicy.RELIABLE,
                             durability=DurabilityPolicy.TRANSIENT_LOCAL)  # fmt: skip
        service = QoSProfile(depth=1000, reliability=ReliabilityPolicy.RELIABLE)
        self.add_cli = self.node.create_client(AddTask, "/tasks/add", qos_profile=service)
        self.cancel_cli = self.node.create_client(CancelTask, "/tasks/cancel", qos_profile=service)
        self.node.create_subscription(TaskQueue, "/tasks", self._on_tasks, latched)
        self.node.create_subscription(RobotState, "/robot/state", self._on_state, latched)
        from rclpy.executors import SingleThreadedExecutor

        self.executor = SingleThreadedExecutor(context=self.ctx)
        self.executor.add_node(self.node)
        self.tasks: dict[int, tuple[str, int, str]] = {}  # id -> (object, status, reason)
        self.with_person: set[str] = set()
        scenario = load_scenario(ROOT / "config" / "scenarios" / "default_three_tasks.yaml")
        world = make_world("default", scenario, config_dir=ROOT / "config")  # run.sh's default
        self.objects = [e.id for e in world.office.entities if e.kind == 2]
        self.people = [e.id for e in world.office.entities if e.kind == 1]
        self.rng = np.random.default_rng(seed)
        self.every_s, self.next_add = every_s, every_s
        self.adding = True
        self.pending: list[dict] = []  # requests in flight
        self.records: list[dict] = []  # every request, its answer
        self.accepted: list[int] = []  # the client's accepted task ids, in order
        self.cancel_plan: dict[int, tuple[str, float]] = {}  # id -> (when, added at sim t)
        self.no_free_object = 0
        self._n = 0

    def _on_tasks(self, msg):
        self.tasks = {t.id: (t.object_id, int(t.status), t.reason) for t in msg.tasks}

    def _on_state(self, msg):
        latest = {h.object_id: h for h in msg.handovers}
        self.with_person = {
            o for o, h in latest.items() if not (h.returned.sec or h.returned.nanosec)
        }

    def sim_now(self) -> float:
        return self.node.get_clock().now().nanoseconds * 1e-9

    def spin(self, timeout_s: float = 0.2) -> None:
        self.executor.spin_once(timeout_sec=timeout_s)

    def tick(self) -> None:
        t = self.sim_now()
        self._answers(t)
        if self.adding and t >= self.next_add:
            self.next_add += self.every_s
            self._add(t)
        for task_id, (when, added_t) in list(self.cancel_plan.items()):
            obj, status, _ = self.tasks.get(task_id, ("", 0, ""))
            if status not in OPEN:
                self.cancel_plan.pop(task_id)
                self.records.append({"kind": "cancel_skipped", "id": task_id, "t": t,
                                     "why": f"ended {STATUS[status]} first"})  # fmt: skip
            elif (when == "pending" and t >= added_t + 10.0) or (
                when == "carried" and status == 2
            ):
                self.cancel_plan.pop(task_id)
                req = self.CancelTask.Request(task_id=task_id, request_id=self._id("c"))
                self._send("cancel", self.cancel_cli, req, t, id=task_id, when=when,
                           status=STATUS[status])  # fmt: skip

    def _id(self, kind: str) -> str:
        self._n += 1
        return f"soak-{kind}{self._n}"

    def _add(self, t: float) -> None:
        busy = {o for o, s, _ in self.tasks.values() if s in OPEN} | self.with_person
        free = [o for o in self.objects if o not in busy]
        if not free:
            self.no_free_object += 1
            return
        obj = str(self.rng.choice(free))
        person = str(self.rng.choice(self.people))
        prio = float(self.rng.integers(1, 11))
        req = self.AddTask.Request(object_id=obj, person_id=person, priority=prio,
                                   request_id=self._id("a"))  # fmt: skip
        self._send("add", self.add_cli, req, t, object=obj, person=person)

    def _send(self, kind: str, client, req, t: float, **what) -> None:
        self.pending.append({"kind": kind, "client": client, "req": req, "sent_t": t,
                             "sent_wall": time.monotonic(), "tries": 1,
                             "future": client.call_async(req), "what": what})  # fmt: skip

    def _answers(self, t: float) -> None:
        for p in list(self.pending):
            f = p["future"]
            if f.done():
                self.pending.remove(p)
                ans = f.result()
                rec = {"kind": p["kind"], "t": p["sent_t"], "tries": p["tries"],
                       "accepted": bool(ans.accepted), "reason": ans.reason,
                       **p["what"]}  # fmt: skip
                if p["kind"] == "add":
                    rec["id"] = int(ans.task_id)
                    if ans.accepted:
                        self.accepted.append(rec["id"])
                        if len(self.accepted) % 5 == 0:  # one in five: pending, carried, ...
                            when = ("pending", "carried")[(len(self.accepted) // 5) % 2]
                            self.cancel_plan[rec["id"]] = (when, p["sent_t"])
                self.records.append(rec)
            elif time.monotonic() - p["sent_wall"] > 20.0 and p["tries"] < 3:
                p["future"] = p["client"].call_async(p["req"])  # the same request id: safe
                p["sent_wall"], p["tries"] = time.monotonic(), p["tries"] + 1

    def close(self) -> None:
        self.executor.shutdown()
        self.node.destroy_node()
        self.rclpy.shutdown(context=self.ctx)


def proc_sample(pids: dict[str, int]) -> dict[str, list[float]]:
    """{node: [RSS MB, CPU seconds]} of each live node process."""
    tick = os.sysconf("SC_CLK_TCK")
    out = {}
    for name, pid in pids.items():
        try:
            status = Path(f"/proc/{pid}/status").read_text()
            stat = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()
        except OSError:
            continue
        rss = next(int(x.split()[1]) for x in status.splitlines() if x.startswith("VmRSS:"))
        out[name] = [rss / 1024.0, (int(stat[11]) + int(stat[12])) / tick]
    return out


def segment(args, seg: int, wall_s: float, work: Path, checkpoint: Path) -> None:
    """One graph run of ``wall_s`` wall seconds; its rows appended to ``checkpoint``."""
    run_dir = work / f"segment{seg}"
    subprocess.run(["rm", "-rf", str(run_dir)], check=True)
    run_dir.mkdir(parents=True)
    domain = int(os.environ.get("SOAK_DOMAIN_ID", "88"))
    env = ros_env(domain)
    out = open(run_dir / "run.out", "w")
    proc = start_graph(
        "--rtf", args.rtf, "--return-after", args.return_after, "--duration", "1000000",
        "--record", run_dir / "bag", "--run-dir", run_dir / "logs", "--seed", args.seed,
        env=env, stdout=out, stderr=subprocess.STDOUT, start_new_session=True,
    )  # fmt: skip
    client = Client(domain, args.seed + seg, args.every_s)

    def row(kind, **data):
        with open(checkpoint, "a") as f:
            f.write(json.dumps({"kind": kind, "segment": seg, **data}) + "\n")

    t0 = time.monotonic()
    next_sample, why = 0.0, "drained"
    pids: dict[str, int] = {}
    written = 0
    try:
        while True:
            client.spin()
            client.tick()
            now = time.monotonic() - t0
            if now >= next_sample:
                next_sample += SAMPLE_S
                for m in STARTED.finditer((run_dir / "run.out").read_text()):
                    pids[m[1]] = int(m[2])  # a respawn's pid replaces the old one
                row("sample", wall=now, sim=client.sim_now(), nodes=proc_sample(pids),
                    accepted=len(client.accepted))  # fmt: skip
                for rec in client.records[written:]:
                    row("request", request=rec)
                written = len(client.records)
            if (
                client.adding
                and now >= wall_s
                and (len(client.accepted) >= args.min_accepted or now >= 1.2 * wall_s)
            ):
                client.adding = False
                drain_until = now + args.drain_s
            if not client.adding and not client.pending and not client.cancel_plan:
                ids = set(client.accepted)
                if all(client.tasks.get(i, ("", 0, ""))[1] not in OPEN for i in ids) and all(
                    i in client.tasks for i in ids
                ):
                    break
                if now >= drain_until:
                    why = "drain time up"
                    break
            if proc.poll() is not None:
                why = f"the graph stopped by itself (status {proc.returncode})"
                break
    finally:
        tasks = dict(client.tasks)
        if proc.poll() is None:
            os.killpg(proc.pid, signal.SIGINT)
            try:
                proc.wait(timeout=120)
            except subprocess.TimeoutExpired:
                os.killpg(proc.pid, signal.SIGKILL)
                proc.wait()
        out.close()
        client.close()
        for rec in client.records[written:]:
            row("request", request=rec)
    logs = run_dir / "logs"
    row("end", wall=time.monotonic() - t0, why=why, exit_status=proc.returncode,
        accepted=client.accepted, no_free_object=client.no_free_object,
        tasks={str(i): list(v) for i, v in tasks.items()}, **graph_logs(logs),
        run_out_tail=(run_dir / "run.out").read_text()[-2000:])  # fmt: skip


def graph_logs(logs: Path) -> dict:
    """Decision latencies [(sim t, ms)], published counts per topic (every node's, summed), the
    recorder's received and lost counts."""
    published: dict[str, int] = {}
    recorded, lost, latency = {}, {}, []
    for log in sorted(logs.glob("*.log")):
        text = log.read_text(errors="replace")
        if log.stem == "recorder":
            if m := CLOSED.search(text):
                recorded = ast.literal_eval(m[1])
            if m := LOST.search(text):
                lost = ast.literal_eval(m[1])
            continue
        for m in PUBLISHED.finditer(text):
            for topic, n in json.loads(m[1]).items():
                published[topic] = published.get(topic, 0) + int(n)
        if log.stem == "policy":
            latency = [(float(a), float(b)) for a, b in LATENCY.findall(text)]
    return {"published": published, "recorded": recorded, "lost": lost, "latency": latency}


def summary(rows: list[dict], args) -> dict:
    """The figures of every segment (module docstring)."""
    segs = []
    for seg in sorted({r["segment"] for r in rows}):
        srows = [r for r in rows if r["segment"] == seg]
        end = next((r for r in srows if r["kind"] == "end"), None)
        samples = [r for r in srows if r["kind"] == "sample"]
        if end is None or len(samples) < 3:
            continue
        requests = [r["request"] for r in srows if r["kind"] == "request"]
        segs.append(segment_figures(samples, requests, end))
    out = {**header("soak"), "command": "python bench/soak.py " + " ".join(args.argv),
           "settings": {"wall_s": args.wall_s, "rtf": args.rtf, "every_s": args.every_s,
                        "return_after_s": args.return_after, "seed": args.seed,
                        "min_accepted": args.min_accepted},
           "targets": TARGETS, "segments": segs}  # fmt: skip
    if segs:
        out["met"] = {k: all(s["met"][k] for s in segs) for k in segs[0]["met"]}
    return out


def per_minute(w, ys, minutes, how) -> list:
    """``how`` of the ``ys`` sampled at wall seconds ``w`` in each minute (None: no sample)."""
    out = []
    for k in minutes:
        inside = (w >= k * 60) & (w < (k + 1) * 60)
        out.append(round(float(how(ys[inside])), 1) if np.any(inside) else None)
    return out


def segment_figures(samples, requests, end) -> dict:
    wall = np.array([s["wall"] for s in samples])
    sim = np.array([s["sim"] for s in samples])
    nodes = sorted({n for s in samples for n in s["nodes"]})
    rss, cpu, series = {}, {}, {"minute": [], "rss_mb": {}, "cpu_pct": {}}
    minutes = np.arange(0, int(wall[-1] // 60) + 1)
    series["minute"] = minutes.tolist()
    for n in nodes:
        w = np.array([s["wall"] for s in samples if n in s["nodes"]])
        m = np.array([s["nodes"][n][0] for s in samples if n in s["nodes"]])
        c = np.array([s["nodes"][n][1] for s in samples if n in s["nodes"]])
        first = m[(w >= FIRST_S) & (w < 2 * FIRST_S)]
        last = m[w >= w[-1] - FIRST_S]
        growth = float(np.median(last) - np.median(first)) if len(first) and len(last) else None
        rss[n] = {"first_5_10_min_mb": float(np.median(first)) if len(first) else None,
                  "last_5_min_mb": float(np.median(last)), "max_mb": float(m.max()),
                  "growth_mb": growth}  # fmt: skip
        span = w[-1] - w[0]
        cpu[n] = 100.0 * float(c[-1] - c[0]) / span if span > 0 else None
        series["rss_mb"][n] = per_minute(w, m, minutes, np.median)
        series["cpu_pct"][n] = per_minute(
            w[1:], np.diff(c) / np.maximum(np.diff(w), 1e-9) * 100.0, minutes, np.mean
        )
    # Decision latency per five minutes of wall time (a decision's sim time mapped to wall).
    lat = np.array(end["latency"]) if end["latency"] else np.zeros((0, 2))
    lat_wall = np.interp(lat[:, 0], sim, wall) if len(lat) else np.zeros(0)
    windows = []
    for k in range(int(wall[-1] // FIRST_S) + 1):
        ms = lat[(lat_wall >= k * FIRST_S) & (lat_wall < (k + 1) * FIRST_S), 1] if len(lat) else []
        windows.append({"from_min": 5 * k, "n": int(len(ms)),
                        "p95_ms": float(np.percentile(ms, 95)) if len(ms) else None})  # fmt: skip
    base = windows[0]["p95_ms"]
    ratios = [w["p95_ms"] / base for w in windows[1:] if w["p95_ms"] and w["n"] >= 5 and base]
    # Tasks: every accepted one and how it ended.
    tasks = {int(i): v for i, v in end["tasks"].items()}
    by_status: dict[str, int] = {}
    reasons: dict[str, int] = {}
    for _, status, reason in tasks.values():
        by_status[STATUS[status]] = by_status.get(STATUS[status], 0) + 1
        if status == 5:
            key = re.sub(r"[0-9.]+", "N", reason)[:90]
            reasons[key] = reasons.get(key, 0) + 1
    unended = [i for i, v in tasks.items() if v[1] in OPEN]
    missing = [i for i in end["accepted"] if i not in tasks]
    adds = [r for r in requests if r["kind"] == "add"]
    cancels = [r for r in requests if r["kind"] == "cancel"]
    rec, pub, lost = end["recorded"], end["published"], end["lost"]
    lost_total = sum(int(v) for v in lost.values())
    shortfall = {t: pub[t] - rec.get(t, 0) for t in sorted(pub) if t in rec and pub[t] != rec[t]}
    growths = [v["growth_mb"] for v in rss.values() if v["growth_mb"] is not None]
    return {
        "wall_s": float(wall[-1]), "sim_s": float(sim[-1]),
        "rtf_achieved": float(sim[-1] / wall[-1]) if wall[-1] else None,
        "ended_because": end["why"], "exit_status": end["exit_status"],
        "tasks": {"client_accepted": len(end["accepted"]), "total": len(tasks),
                  "by_status": by_status, "failed_reasons": reasons, "unended": unended,
                  "accepted_not_listed": missing, "adds": len(adds),
                  "adds_refused": sum(not r["accepted"] for r in adds),
                  "refusals": sorted({r["reason"][:90] for r in adds if not r["accepted"]}),
                  "retried": sum(r["tries"] > 1 for r in requests),
                  "no_free_object": end["no_free_object"],
                  "cancels": {"while_pending": sum(r["when"] == "pending" for r in cancels),
                              "while_carried": sum(r["when"] == "carried" for r in cancels),
                              "accepted": sum(r["accepted"] for r in cancels),
                              "ended_first": sum(r["kind"] == "cancel_skipped"
                                                 for r in requests)}},
        "rss_mb": rss, "cpu_pct": cpu,
        "latency": {"n": int(len(lat)), "first_5_min_p95_ms": base, "windows": windows,
                    "max_ratio": max(ratios) if ratios else None,
                    "p95_ms": float(np.percentile(lat[:, 1], 95)) if len(lat) else None},
        "loss": {"recorder_lost": lost, "published_minus_recorded": shortfall,
                 "recorded_messages": int(sum(rec.values()))},
        "series": series,
        "met": {"accepted": len(end["accepted"]) >= TARGETS["accepted"],
                "every_task_ends": not unended and not missing,
                "rss_growth": bool(growths) and max(growths) <= TARGETS["rss_growth_mb"],
                "no_recorded_loss": lost_total == 0 and bool(rec),
                "latency_p95": bool(ratios) and max(ratios) <= TARGETS["latency_p95_ratio"]},
    }  # fmt: skip


def plot(out, plt):
    fig, axes = plt.subplots(1, 3, figsize=(13, 3.6))
    for seg in out["segments"][:1]:
        s = seg["series"]
        for n, ys in s["rss_mb"].items():
            axes[0].plot(s["minute"], ys, label=n)
            axes[1].plot(s["minute"], s["cpu_pct"][n], label=n)
        w = [x for x in seg["latency"]["windows"] if x["p95_ms"] is not None]
        axes[2].plot([x["from_min"] + 2.5 for x in w], [x["p95_ms"] for x in w], "o-")
        base = seg["latency"]["first_5_min_p95_ms"]
        if base:
            axes[2].axhline(2 * base, ls="--", c="grey", label="2x the first 5 min")
    axes[0].set(xlabel="wall minutes", ylabel="RSS, MB", title="each node's RSS")
    axes[1].set(xlabel="wall minutes", ylabel="CPU, % of a core", title="each node's CPU")
    axes[2].set(xlabel="wall minutes", ylabel="ms", title="decision latency p95 per 5 min")
    axes[0].legend(fontsize=6)
    axes[2].legend(fontsize=7)
    return fig


def main() -> None:
    import sys

    ap = parser(__doc__, quick=False)
    ap.add_argument("--wall-s", type=float, default=FULL["wall_s"], help="wall seconds of work")
    ap.add_argument("--rtf", type=float, default=FULL["rtf"], help="the graph's real-time factor")
    ap.add_argument("--every-s", type=float, default=FULL["every_s"],
                    help="sim seconds between the client's tasks")  # fmt: skip
    ap.add_argument(
        "--return-after",
        type=float,
        default=60.0,
        help="sim s until a handed-over object is back (run.sh --return-after)",
    )
    ap.add_argument(
        "--min-accepted",
        type=int,
        default=300,
        help="client tasks accepted before adding stops (at most 1.2 x --wall-s)",
    )
    ap.add_argument(
        "--drain-s",
        type=float,
        default=900.0,
        help="wall s to wait for the open tasks to end once adding stops",
    )
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--resume", action="store_true", help="go on from the checkpoint")
    args = ap.parse_args()
    args.argv = sys.argv[1:]
    short = [f"{k.replace('_s', '')}{getattr(args, k):g}" for k in FULL
             if getattr(args, k) != FULL[k]]  # fmt: skip
    path = results_path("soak", args.out, short)
    checkpoint = rows_path(path, "checkpoint")
    full = path.parent.resolve() == RESULTS.resolve()
    work = ROOT / "runs" / "soak" if full else path.with_suffix("")  # logs and the bag
    rows = []
    if args.resume and checkpoint.exists():
        rows = [json.loads(x) for x in checkpoint.read_text().splitlines() if x.strip()]
    elif checkpoint.exists():
        checkpoint.unlink()
    done_s = sum(r["wall"] for r in rows if r["kind"] == "end")
    seg = 1 + max((r["segment"] for r in rows), default=0)
    if args.wall_s - done_s > 60.0:
        segment(args, seg, args.wall_s - done_s, work, checkpoint)
    rows = [json.loads(x) for x in checkpoint.read_text().splitlines() if x.strip()]
    out = summary(rows, args)
    write(out, path, plot)
    for s in out["segments"]:
        print(
            json.dumps({k: s[k] for k in ("wall_s", "sim_s", "tasks", "latency", "loss")})[:3000]
        )
        print("met:", s["met"])


if __name__ == "__main__":
    main()
