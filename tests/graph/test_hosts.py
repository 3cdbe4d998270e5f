"""The graph over two hosts: two Linux network namespaces joined by a veth pair, each its own
network stack (DDS sees two hosts on a subnet). The simulator and the observation model run in
one (``./run.sh --nodes sim,observation``), the tracker, task queue and policy in the other; a
delivery completes, ``./errand task add`` works from either side, and a recording on either side
holds every topic of the graph. Skips, with the reason, where namespaces cannot be made (not
root, no iproute2)."""

import os
import shutil
import signal
import subprocess
import time

import pytest
from graphutil import ROOT, RunSh

from errand.bags import bag_info

#: What a recording of the whole graph holds (beside /clock, which the recorder leaves out).
GRAPH_TOPICS = ("/scan", "/depth/scan", "/odom", "/tf", "/ground_truth/entities", "/robot/events",
                "/observations", "/beliefs", "/beliefs/smoothed", "/tasks",
                "/robot/command/_action/feedback", "/policy/decision")  # fmt: skip


def _ip(*args, check=True):
    return subprocess.run(["ip", *args], capture_output=True, text=True, check=check, timeout=30)


@pytest.fixture
def two_hosts():
    """Two namespaces "a" (10.R.0.1) and "b" (10.R.0.2) on a veth pair, multicast routed over it
    (DDS discovery); removed at the end."""
    if shutil.which("ip") is None:
        pytest.skip("no iproute2 (ip) on this machine: cannot make two network namespaces")
    tag = f"errand{os.getpid() % 100000}"
    a, b = f"{tag}a", f"{tag}b"
    net = 100 + os.getpid() % 100
    made = _ip("netns", "add", a, check=False)
    if made.returncode != 0:
        pytest.skip(f"cannot make a network namespace here: {made.stderr.strip()}")
    try:
        _ip("netns", "add", b)
        _ip("link", "add", f"{tag}va", "type", "veth", "peer", "name", f"{tag}vb")
        for ns, dev, host in ((a, f"{tag}va", 1), (b, f"{tag}vb", 2)):
            _ip("link", "set", dev, "netns", ns)
            _ip("-n", ns, "addr", "add", f"10.{net}.0.{host}/24", "dev", dev)
            _ip("-n", ns, "link", "set", dev, "up")
            _ip("-n", ns, "link", "set", "lo", "up")
            _ip("-n", ns, "route", "add", "224.0.0.0/4", "dev", dev)  # DDS discovery multicast
        yield a, b
    finally:
        for ns in (a, b):
            _ip("netns", "del", ns, check=False)  # its end of the veth pair goes with it


def _errand(ns, env, *args, timeout=120):
    return subprocess.run(["ip", "netns", "exec", ns, str(ROOT / "errand"), *args], env=env,
                          capture_output=True, text=True, timeout=timeout)  # fmt: skip


def _wait_for(fn, what, timeout_s=300.0):
    t0 = time.monotonic()
    while not (v := fn()):
        assert time.monotonic() - t0 < timeout_s, f"never: {what}"
        time.sleep(0.2)
    return v


@pytest.mark.timeout(900)
def test_the_graph_split_over_two_hosts_delivers_takes_tasks_from_both_and_records_on_both(
    two_hosts, domain_env, tmp_path
):
    a, b = two_hosts
    env = {**domain_env}
    env.pop("ROS_AUTOMATIC_DISCOVERY_RANGE")  # run.sh's default for a partial graph: SUBNET
    runs = []
    try:
        # The decision side first (its recorder and the sim's wait for each other), then sensing.
        side_b = RunSh(["--nodes", "tracker,task_queue,policy", "--record",
                        str(tmp_path / "bag_b"), "--run-dir", str(tmp_path / "b")], env,
                       tmp_path / "b.out",
                       prefix=("ip", "netns", "exec", b))  # fmt: skip
        runs.append(side_b)
        side_a = RunSh(["--nodes", "sim,observation", "--rtf", "2", "--record",
                        str(tmp_path / "bag_a"), "--run-dir", str(tmp_path / "a")], env,
                       tmp_path / "a.out", prefix=("ip", "netns", "exec", a))  # fmt: skip
        runs.append(side_a)
        side_a.wait_for(r"discovery SUBNET")
        assert "started tracker" not in side_a.output() and "started sim" not in side_b.output()
        journal = tmp_path / "b" / "tasks.jsonl"  # the queue's journal stays with the queue
        _wait_for(lambda: journal.exists() and '"delivered"' in journal.read_text(),
                  "a task delivered across the two hosts")  # fmt: skip
        # ./errand task add from either side reaches the queue.
        for ns, obj, person in ((a, "laptop", "dave"), (b, "parcel", "bob")):
            out = _errand(ns, env, "task", "add", obj, person, "--priority", "2")
            assert out.returncode == 0, (ns, out.stdout, out.stderr)
        listed = _errand(a, env, "task", "list")
        assert listed.returncode == 0 and "laptop" in listed.stdout and "parcel" in listed.stdout
        _wait_for(lambda: '"parcel"' in journal.read_text(), "the queue journals both tasks")
        for r in (side_a, side_b):
            os.killpg(r.proc.pid, signal.SIGTERM)
        for r in (side_a, side_b):
            assert r.proc.wait(timeout=120) == 0, r.output()
    finally:
        for r in runs:
            r.close()
    for side in ("bag_a", "bag_b"):
        info = bag_info(tmp_path / side)
        assert info.ok, (side, info.problems)
        missing = [t for t in GRAPH_TOPICS if t not in info.topics or info.topics[t].count == 0]
        assert missing == [], (side, missing)


def test_dds_security_is_not_in_the_pinned_wheels_and_run_sh_says_so(domain_env, tmp_path):
    """The premise of run.sh's refusal (docs/scale.md, "Who may add tasks"): the Fast DDS of the
    pinned wheels has no security libraries, so a secured participant cannot be made. When the
    wheels gain them, this fails, and run.sh's check and the docs must change."""
    ks = tmp_path / "keystore" / "enclaves" / "probe"
    ks.mkdir(parents=True)
    for f in ("identity_ca.cert.pem", "cert.pem", "key.pem", "governance.p7s", "permissions.p7s",
              "permissions_ca.cert.pem"):  # fmt: skip
        (ks / f).write_text("not a certificate\n")
    env = {**domain_env, "ROS_SECURITY_ENABLE": "true", "ROS_SECURITY_STRATEGY": "Enforce",
           "ROS_SECURITY_KEYSTORE": str(tmp_path / "keystore")}  # fmt: skip
    probe = subprocess.run(
        [str(ROOT / ".venv" / "bin" / "python"), "-c",
         "import rclpy; rclpy.init(args=['--ros-args', '--enclave', '/probe']); "
         "rclpy.create_node('probe')"],
        env=env, capture_output=True, text=True, timeout=120,
    )  # fmt: skip
    assert probe.returncode != 0
    assert "doesn't have the security libraries" in probe.stderr, probe.stderr[-2000:]
    cmd = [str(ROOT / "run.sh"), "--duration", "1", "--run-dir", str(tmp_path / "r")]
    run = subprocess.run(cmd, env=env, capture_output=True, text=True, timeout=300)
    assert run.returncode == 2
    assert "built without its security libraries" in run.stderr and "started" not in run.stdout
