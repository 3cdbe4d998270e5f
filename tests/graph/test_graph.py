"""The node graph as a user runs it: ./run.sh, an outside rclpy client, signals, failures."""

import json
import re
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest
from graphutil import ROOT, alive

pytestmark = pytest.mark.graph

EXPECTED = {  # topic: (type, rate in sim-time Hz; None = once / on event)
    "/clock": ("rosgraph_msgs/msg/Clock", 100.0),
    "/scan": ("sensor_msgs/msg/LaserScan", 10.0),
    "/depth/scan": ("sensor_msgs/msg/LaserScan", 2.0),
    "/odom": ("nav_msgs/msg/Odometry", 20.0),
    "/tf": ("tf2_msgs/msg/TFMessage", 20.0),
    "/ground_truth/entities": ("errand_interfaces/msg/EntityStates", 2.0),
    "/observations": ("errand_interfaces/msg/EntityObservations", 2.0),
    "/beliefs": ("errand_interfaces/msg/BeliefArray", 2.0),
    "/beliefs/smoothed": ("errand_interfaces/msg/BeliefArray", 2.0),
    "/beliefs/markers": ("visualization_msgs/msg/MarkerArray", 1.0),
    "/map": ("nav_msgs/msg/OccupancyGrid", None),
    "/office": ("errand_interfaces/msg/OfficeMap", None),
    "/tf_static": ("tf2_msgs/msg/TFMessage", None),
    "/robot/events": ("errand_interfaces/msg/RobotEvent", None),
    "/robot/command/_action/feedback": ("errand_interfaces/action/Command_FeedbackMessage", None),
}


def test_run_sh_duration_60_serves_every_topic_at_its_rate_to_an_outside_client(
    run_sh, domain_env, tmp_path
):
    probe = tmp_path / "outside" / "probe.py"
    probe.parent.mkdir()
    shutil.copy(Path(__file__).with_name("probe.py"), probe)
    run = run_sh("--duration", "60", "--policy", "none", "--run-dir", str(tmp_path / "logs"))
    client = subprocess.Popen(
        [
            sys.executable,
            str(probe),
            "--t0",
            "5",
            "--t1",
            "55",
            "--out",
            str(tmp_path / "seen.json"),
            "--timeout",
            "150",
        ],
        cwd=probe.parent,
        env=domain_env,
        stdout=subprocess.PIPE,
        stderr=subprocess.STDOUT,
        text=True,
    )
    assert run.proc.wait(timeout=150) == 0, run.output()
    out, _ = client.communicate(timeout=60)
    assert client.returncode == 0, out
    seen = json.loads((tmp_path / "seen.json").read_text())
    assert "sim finished (duration or end of bag)" in run.output()
    for node in ("sim", "observation", "tracker"):
        assert (tmp_path / "logs" / f"{node}.log").stat().st_size > 0

    problems = []
    for topic, (typ, rate) in EXPECTED.items():
        types = seen["graph_types"].get(topic, [])
        if types != [typ]:
            problems.append(f"{topic}: types {types}, expected {typ}")
        if topic == "/robot/command/_action/feedback":
            continue
        t = seen["topics"][topic]
        if rate is not None and abs(t["rate_hz"] - rate) > 0.2 * rate:
            problems.append(f"{topic}: {t['rate_hz']:.2f} Hz, expected {rate} Hz +- 20 %")
        if topic in ("/map", "/office", "/tf_static") and t["received"] < 1:
            problems.append(f"{topic}: never received")
        if t["stamp_max"] is not None and not (0 <= t["stamp_min"] and t["stamp_max"] <= 61.0):
            problems.append(f"{topic}: stamps {t['stamp_min']}..{t['stamp_max']} are not sim time")
    assert not problems, problems
    # The probe's MOVE_TO goal was executed: started, then ended by reaching the region or by
    # time (SUCCEEDED: 4).
    mine = [e["type"] for e in seen["events"] if e["command_id"] == 4242]
    assert mine[:1] == [5] and mine[1] in (0, 2), seen["events"]
    assert seen["command_status"] == 4, seen


NODES = ("sim", "observation", "tracker", "task_queue", "policy")


@pytest.mark.parametrize("when", ["starting", "running"])
@pytest.mark.parametrize("sig", [signal.SIGTERM, signal.SIGINT], ids=["SIGTERM", "SIGINT"])
def test_a_signal_stops_every_node_cleanly(run_sh, tmp_path, sig, when):
    """Whether the nodes are still starting (importing: seconds on a loaded machine) or all
    running, a signal to run.sh stops every one of them with status 0."""
    logs = tmp_path / "logs"
    run = run_sh("--run-dir", str(logs))
    run.wait_for(r"started policy")
    if when == "running":  # every node has logged its first line
        deadline = time.monotonic() + 120
        while time.monotonic() < deadline and not all(
            (logs / f"{n}.log").exists() and (logs / f"{n}.log").stat().st_size for n in NODES
        ):
            time.sleep(0.1)
    pids = run.pids()
    assert set(pids) == set(NODES)
    run.proc.send_signal(sig)
    assert run.proc.wait(timeout=20) == 0, run.output()
    assert "stopped (status 0)" in run.output()
    assert not any(alive(p) for p in pids.values())


def test_the_simulators_death_is_named_with_its_log_and_stops_the_rest_keeping_every_task(
    run_sh, tmp_path
):
    logs = tmp_path / "logs"
    run = run_sh("--run-dir", str(logs))
    run.wait_for(r"started policy")
    journal, policy = logs / "tasks.jsonl", logs / "policy.log"
    deadline = time.monotonic() + 120.0  # mid-delivery: the tasks journalled, a decision made
    while not (journal.exists() and journal.read_text().count('"op": "add"') == 3
               and "decision at" in policy.read_text()):  # fmt: skip
        assert time.monotonic() < deadline and run.proc.poll() is None, run.output()
        time.sleep(0.2)
    pids = run.pids()
    subprocess.run(["kill", "-KILL", str(pids["sim"])], check=True)
    assert run.proc.wait(timeout=60) == 1, run.output()
    out = run.output()
    assert "node 'sim' died with status" in out
    last = (logs / "sim.log").read_text().splitlines()[-1]
    assert last in out  # its log's end, shown
    assert not any(alive(p) for p in pids.values())
    assert journal.read_text().count('"op": "add"') == 3  # every accepted task kept


def test_a_malformed_scenario_stops_the_run_with_the_reason(run_sh, tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text("office: default\ntasks:\n  - {object: unicorn, person: alice, priority: 3}\n")
    run = run_sh("--scenario", str(bad), "--run-dir", str(tmp_path / "logs"))
    rc = run.proc.wait(timeout=60)
    assert rc != 0
    out = run.output()
    assert "node 'sim'" in out and "tasks[0].object" in out and "unknown object 'unicorn'" in out


def test_out_of_range_parameter_exits_2_naming_it(domain_env):
    exe = ROOT / "ros_ws" / "install" / "errand_ros" / "lib" / "errand_ros" / "sim_node"
    out = subprocess.run(
        [str(exe), "--ros-args", "-p", "physics_dt:=0.5"],
        env=domain_env,
        capture_output=True,
        text=True,
        timeout=60,
    )
    assert out.returncode == 2
    assert "parameter 'physics_dt' = 0.5 is out of range [0.0001, 0.1]" in out.stderr


def test_run_sh_rejects_bad_options():
    out = subprocess.run([str(ROOT / "run.sh"), "--rtf", "fast"], capture_output=True, text=True)
    assert out.returncode == 2 and "--rtf must be a number" in out.stderr
    for args, reason in [
        (["--policy", "greedy"], "--policy must be manual, sarsa, pouct, rollout, guided or none"),
        (["--policy", "guided", "--weights", "nowhere.yaml"], "nowhere.yaml: no such file"),
        (["--policy", "guided", "--guided-time", "soon"], "--guided-time must be a number"),
        (
            ["--think-ahead"],
            "--think-ahead is for the planners (--policy pouct, rollout or guided)",
        ),
    ]:
        out = subprocess.run([str(ROOT / "run.sh"), *args], capture_output=True, text=True)
        assert out.returncode == 2 and reason in out.stderr, (args, out.stderr)


def test_run_sh_says_which_rerun_port_is_busy(tmp_path):
    import socket

    with socket.socket() as busy:
        busy.bind(("127.0.0.1", 0))
        busy.listen()
        port = busy.getsockname()[1]
        out = subprocess.run(
            [str(ROOT / "run.sh"), "--rerun-web", "--grpc-port", str(port)],
            capture_output=True,
            text=True,
            timeout=120,
            cwd=tmp_path,
        )
    assert out.returncode == 2
    assert f"port {port} on 127.0.0.1 is in use" in out.stderr and "--grpc-port" in out.stderr
    bad = subprocess.run(
        [str(ROOT / "run.sh"), "--web-port", "70000"], capture_output=True, text=True
    )
    assert bad.returncode == 2 and "--web-port must be a port number" in bad.stderr
    bad = subprocess.run(
        [str(ROOT / "run.sh"), "--rerun-web", "--server-memory", "lots"],
        capture_output=True,
        text=True,
    )
    assert bad.returncode == 2 and "--server-memory must be a size" in bad.stderr


def test_the_task_queue_survives_kill_9_with_every_accepted_task(run_sh, tmp_path, domain_env):
    """A task added with the real CLI, the queue killed with -9: run.sh respawns it, and it
    answers with the same tasks and statuses (its journal); a refusal exits 1 with the reason."""
    scenario = ROOT / "config" / "scenarios" / "default_three_tasks.yaml"
    run = run_sh(
        "--scenario", str(scenario), "--policy", "none", "--run-dir", str(tmp_path / "logs")
    )  # fmt: skip
    run.wait_for(r"started task_queue")

    def errand(*args):
        return subprocess.run(
            [str(ROOT / "errand"), "task", *args],
            env=domain_env,
            capture_output=True,
            text=True,
            timeout=60,
        )

    assert errand("list").returncode == 0  # waits for /tasks: the queue has the office
    added = errand("add", "laptop", "dave", "--priority", "4")
    assert added.returncode == 0 and added.stdout.startswith("task 4: laptop -> dave"), added
    before = errand("list")
    assert before.returncode == 0 and len(before.stdout.splitlines()) == 5, before  # header + 4
    first = run.pids()["task_queue"]
    subprocess.run(["kill", "-KILL", str(first)], check=True)
    run.wait_for(r"node 'task_queue' died with status -?\d+; respawning it")
    run.wait_for(r"started task_queue \(pid (?!%d\))" % first)
    after = errand("list")
    assert after.returncode == 0 and after.stdout == before.stdout, (before.stdout, after.stdout)
    refused = errand("add", "unicorn", "alice")
    assert refused.returncode == 1 and "refused: unknown object 'unicorn'" in refused.stderr
    assert alive(run.pids()["sim"])
    run.proc.send_signal(signal.SIGINT)
    assert run.proc.wait(timeout=30) == 0, run.output()


@pytest.mark.timeout(600)
def test_the_default_run_delivers_its_tasks_and_one_added_with_the_cli(
    run_sh, tmp_path, domain_env
):
    """./run.sh as it starts by default (the default office, default_three_tasks, the learned
    policy with the shipped weights), at real-time factor 10: a task added during the run is
    delivered with the rest."""
    run = run_sh("--rtf", "10", "--run-dir", str(tmp_path / "logs"))
    run.wait_for(r"started policy")

    def tasks():
        out = subprocess.run(
            [str(ROOT / "errand"), "task", "list"],
            env=domain_env,
            capture_output=True,
            text=True,
            timeout=60,
        )
        rows = [line.split() for line in out.stdout.splitlines()[1:]]
        return {r[1]: r[4] for r in rows if len(r) >= 5}

    assert set(tasks()) == {"mug", "stapler", "book"}
    added = subprocess.run(
        [str(ROOT / "errand"), "task", "add", "laptop", "dave", "--priority", "4"],
        env=domain_env,
        capture_output=True,
        text=True,
        timeout=60,
    )
    assert added.returncode == 0, added.stderr
    # a hang guard: about 250 sim s of work, which rtf 10 does in 30 s and a loaded 2-core
    # machine in several times that
    deadline = time.monotonic() + 450.0
    status = tasks()
    while time.monotonic() < deadline and set(status.values()) != {"delivered"}:
        time.sleep(3.0)
        status = tasks()
    assert status == dict.fromkeys(("mug", "stapler", "book", "laptop"), "delivered"), status
    assert "sarsa: weights" in (tmp_path / "logs" / "policy.log").read_text()
    # Sim time started once the rest of the graph was up: the scenario's tasks accepted at t = 0.
    assert re.search(r"/tasks received, a publisher on /observations, a publisher on /beliefs, "
                     r"a client of /robot/command: starting sim time",
                     (tmp_path / "logs" / "sim.log").read_text())  # fmt: skip
    journal = [json.loads(line) for line in (tmp_path / "logs" / "tasks.jsonl").open()]
    added_at = {r["object"]: r["t"] for r in journal if r["op"] == "add"}
    assert [added_at[o] for o in ("mug", "stapler", "book")] == [0.0, 0.0, 0.0], added_at
    run.proc.send_signal(signal.SIGINT)
    assert run.proc.wait(timeout=30) == 0, run.output()


@pytest.mark.timeout(600)
def test_twin_corridor_two_tasks_are_delivered_in_the_node_graph(run_sh, tmp_path):
    """The second office, through every node, the learned policy by default: both tasks
    delivered (the task queue's log)."""
    scenario = ROOT / "config" / "scenarios" / "twin_corridor_two_tasks.yaml"
    run = run_sh("--scenario", str(scenario), "--rtf", "10", "--run-dir", str(tmp_path / "logs"))
    run.wait_for(r"started policy")
    log = tmp_path / "logs" / "task_queue.log"
    deadline = time.monotonic() + 450.0  # a hang guard, not a speed check
    while time.monotonic() < deadline and log.read_text().count(": delivered") < 2:
        time.sleep(1.0)
    assert log.read_text().count(": delivered") == 2, log.read_text()
    assert "failed" not in log.read_text()
    assert "sarsa: weights" in (tmp_path / "logs" / "policy.log").read_text()
    run.proc.send_signal(signal.SIGINT)
    assert run.proc.wait(timeout=30) == 0, run.output()


@pytest.mark.timeout(600)
def test_the_guided_planner_thinking_ahead_delivers_in_the_node_graph(run_sh, tmp_path):
    """./run.sh --policy guided --think-ahead: both tasks of the second office delivered, and
    every decision after a command was planned while it ran (its plan stood, or the planner
    searched again after the re-check)."""
    scenario = ROOT / "config" / "scenarios" / "twin_corridor_two_tasks.yaml"
    logs = tmp_path / "logs"
    run = run_sh("--scenario", str(scenario), "--rtf", "10", "--policy", "guided",
                 "--think-ahead", "--pouct-sims", "100", "--run-dir", str(logs))  # fmt: skip
    run.wait_for(r"started policy")
    log = logs / "task_queue.log"
    deadline = time.monotonic() + 450.0  # a hang guard, not a speed check
    while time.monotonic() < deadline and log.read_text().count(": delivered") < 2:
        time.sleep(1.0)
    assert log.read_text().count(": delivered") == 2, log.read_text()
    run.proc.send_signal(signal.SIGINT)
    assert run.proc.wait(timeout=30) == 0, run.output()
    decisions = [line for line in (logs / "policy.log").read_text().splitlines()
                 if "decision at" in line]  # fmt: skip
    assert len(decisions) >= 3 and "thinking ahead" in (logs / "policy.log").read_text()
    assert all(", planned ahead" in d or ", re-planned" in d for d in decisions[1:]), decisions


@pytest.mark.timeout(600)
def test_learning_online_in_the_graph_saves_weights_backed_up_on_smoothed_beliefs(
    run_sh, tmp_path
):
    """./run.sh --learn: the learned policy keeps learning; its delayed backups get the tracker's
    smoothed beliefs from /tracker/smoothed_at, and the weights are saved when the run stops."""
    from errand.policy.weights import load_weights

    logs = tmp_path / "logs"
    run = run_sh("--rtf", "10", "--duration", "200", "--learn", "--run-dir", str(logs))
    assert run.proc.wait(timeout=480) == 0, run.output()  # a hang guard: 200 sim s at rtf 10
    shipped, _ = load_weights(ROOT / "config" / "policy" / "learned.yaml")
    online, trained = load_weights(logs / "weights.online.yaml")
    assert trained["online_backups"] >= 3, trained
    assert trained["online_smoothed_answers"] >= 1, trained
    assert not np.array_equal(online, shipped)
    assert "saved the weights learned online" in (logs / "policy.log").read_text()
