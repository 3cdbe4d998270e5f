"""``./errand doctor`` beside a running ``./run.sh``: every node OK; a tracker stopped with
SIGSTOP is an ERROR row (exit 1); resumed with SIGCONT, the graph is healthy again."""

import os
import signal
import subprocess
import time

import pytest
from graphutil import ROOT

pytestmark = pytest.mark.graph

NODES = {"sim", "observation", "tracker", "task_queue", "policy"}


def doctor(env):
    return subprocess.run(
        [str(ROOT / "errand"), "doctor"], env=env, capture_output=True, text=True, timeout=120
    )


def rows(out: str) -> dict[str, tuple[str, str]]:
    """The doctor's table as {node: (level, message and figures)}."""
    table = out.split("\n\n")[0].splitlines()[1:]
    return {r[0]: (r[1], r[2] if len(r) > 2 else "") for r in (x.split(None, 2) for x in table)}


def doctor_until(env, ok, tries: int = 5, within_s: float = 0.0):
    """The doctor until ``ok(result)``, at most ``tries`` times or, if longer, for ``within_s``
    seconds (on a loaded machine a report can be late, or a node not yet discovered); the last
    result."""
    deadline, tried = time.monotonic() + within_s, 0
    while True:
        result, tried = doctor(env), tried + 1
        if ok(result) or (tried >= tries and time.monotonic() > deadline):
            return result


def all_ok(result) -> bool:
    found = rows(result.stdout)
    return (
        result.returncode == 0 and set(found) == NODES and {v[0] for v in found.values()} == {"OK"}
    )


def test_the_doctor_finds_every_node_ok_a_stopped_tracker_an_error_and_its_recovery(
    run_sh, tmp_path, domain_env
):
    logs = tmp_path / "logs"
    run = run_sh("--rtf", "5", "--duration", "100000", "--run-dir", str(logs))
    run.wait_for(r"started policy")
    # The graph is up once the policy has decided: it had the office, beliefs, tasks and odometry.
    deadline = time.monotonic() + 120.0
    policy_log = logs / "policy.log"
    while not (policy_log.exists() and "decision at" in policy_log.read_text()):
        assert time.monotonic() < deadline and run.proc.poll() is None, run.output()
        time.sleep(0.2)

    healthy = doctor_until(domain_env, all_ok)
    assert all_ok(healthy), healthy.stdout + healthy.stderr

    tracker = run.pids()["tracker"]
    os.kill(tracker, signal.SIGSTOP)
    try:
        stopped = doctor_until(
            domain_env,
            lambda r: r.returncode == 1 and rows(r.stdout).get("tracker", ("",))[0] == "ERROR",
        )
    finally:
        os.kill(tracker, signal.SIGCONT)
    assert stopped.returncode == 1, stopped.stdout + stopped.stderr
    level, why = rows(stopped.stdout)["tracker"]
    assert level == "ERROR" and "stopped, hung or crashed?" in why, stopped.stdout

    # Resumed, the tracker catches up: through a rebuilt /observations reader or, when rebuilds
    # bring nothing, by ending and being respawned with a DDS participant of its own (QuietInput).
    back = doctor_until(domain_env, all_ok, within_s=180.0)
    tracker_log = (logs / "tracker.log").read_text()
    assert all_ok(back), back.stdout + back.stderr + "\ntracker.log:\n" + tracker_log[-3000:]
    run.proc.send_signal(signal.SIGINT)
    assert run.proc.wait(timeout=30) == 0, run.output()


def test_the_doctor_on_an_empty_graph_says_so_and_exits_2(domain_env):
    result = doctor(domain_env)
    assert result.returncode == 2, result.stdout + result.stderr
    assert "no nodes on the graph" in result.stderr and "is ./run.sh running" in result.stderr
