"""Recording and replaying the running graph: counts, readers, determinism, crash recovery."""

import json
import re
import subprocess
import time

import numpy as np
import pytest
import rclpy
import rclpy.qos
import yaml
from graphutil import ROOT
from rclpy.parameter import Parameter
from rclpy.serialization import deserialize_message
from rosbags.highlevel import AnyReader

from errand.bags import bag_info, iter_messages
from errand_ros.graph import message_class

pytestmark = pytest.mark.graph


def published_counts(log_dir):
    counts = {}
    for log in log_dir.glob("*.log"):
        for m in re.finditer(r"published (\{.*\})", log.read_text()):
            counts.update(json.loads(m.group(1)))
    return counts


@pytest.mark.timeout(900)  # the run, then every message decoded and replayed
def test_a_five_minute_recording_at_rtf_10_holds_every_message_sent(run_sh, tmp_path):
    bag, logs = tmp_path / "rec", tmp_path / "logs"
    run = run_sh("--rtf", "10", "--duration", "300", "--record", str(bag), "--run-dir", str(logs))
    # A hang guard, not a speed check: on two cores beside two busy loops the 300 sim-s run
    # takes about 140 s of wall time (the sim cannot hold rtf 10 there), more on a slower CI.
    assert run.proc.wait(timeout=600) == 0, run.output()
    info = bag_info(bag)
    assert info.ok, info.problems
    sent = published_counts(logs)
    assert sent["/clock"] == 30000 and sent["/scan"] == 3000
    # /clock is not recorded (the player makes it from the log times): every other topic is.
    assert "/clock" not in info.topics
    del sent["/clock"]
    # The decision layer is in the bag: the queue, the commands' feedback and the decisions.
    for topic in ("/tasks", "/robot/command/_action/feedback", "/policy/decision"):
        assert topic in info.topics and info.topics[topic].count > 0, topic
    for topic, n in sent.items():
        got = info.topics[topic].count if topic in info.topics else 0
        assert got == n, f"{topic}: {got} recorded, {n} published"
    # rosbags opens it; rerun checks it; rclpy decodes every message.
    with AnyReader([bag]) as reader:
        assert {c.topic: c.msgcount for c in reader.connections if c.msgcount} == {
            t: n for t, n in sent.items() if n
        }
        # a reader we did not write decodes every marker: its frame, namespace and id
        conns = [c for c in reader.connections if c.topic == "/beliefs/markers"]
        arrays = [reader.deserialize(raw, c.msgtype) for c, _, raw in reader.messages(conns)]
    assert len(arrays) == sent["/beliefs/markers"] >= 250  # one a sim second
    for a in arrays:
        # every marker named, but the DELETEALL the first array begins with (action 3)
        assert a.markers and all(m.header.frame_id == "map" and (m.ns or m.action == 3)
                                 and m.id >= 0 for m in a.markers)  # fmt: skip
        assert {m.ns for m in a.markers} >= {"regions", "doors", "particles", "mean", "label"}
    mcap = bag / "rec_0.mcap"
    check = subprocess.run(
        [str(ROOT / ".venv" / "bin" / "rerun"), "mcap", "check", str(mcap)],
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert check.returncode == 0, check.stdout[-2000:]
    classes = {}
    decoded = 0
    for topic, type_name, data, _, _ in iter_messages(bag):
        cls = classes.setdefault(type_name, message_class(type_name))
        deserialize_message(data, cls)
        decoded += 1
    assert decoded == info.message_count == sum(sent.values())

    # Replaying the recorded /observations into a fresh tracker with the same seed and
    # parameters gives the recorded /beliefs, exactly.
    replay_tracker_and_compare(bag)


def replay_tracker_and_compare(bag):
    from errand_interfaces.msg import BeliefArray, EntityObservations, OfficeMap

    from errand_ros.nodes.tracker_node import TrackerNode

    params = yaml.safe_load((ROOT / "config" / "params" / "tracker.yaml").read_text())
    overrides = [Parameter(k, value=v) for k, v in params["tracker"]["ros__parameters"].items()]
    recorded = {}
    for _, _, data, _, _ in iter_messages(bag, {"/beliefs"}):
        b = deserialize_message(data, BeliefArray)
        recorded[(b.header.stamp.sec, b.header.stamp.nanosec)] = b
    first = min(recorded)
    ctx = rclpy.Context()
    rclpy.init(context=ctx)
    try:
        node = TrackerNode(context=ctx, parameter_overrides=overrides)
        out = []
        node._pub.publish = out.append  # capture instead of sending
        node._pub_smoothed.publish = lambda m: None
        # A pick-up or delivery applies at the first observation the live tracker processed after
        # the event reached it, which the arrival order decided: take those points from the
        # recorded beliefs' held / delivered flags, and check everything else bit for bit.
        for topic, _, data, _, _ in iter_messages(bag, {"/office", "/observations"}):
            if topic == "/office":
                node._on_office(deserialize_message(data, OfficeMap))
                continue
            obs = deserialize_message(data, EntityObservations)
            stamp = (obs.header.stamp.sec, obs.header.stamp.nanosec)
            if stamp < first:
                continue
            tr = node.tracker
            for i, b in enumerate(recorded[stamp].beliefs):
                if b.held and not tr.held[i]:
                    tr.picked_up(b.entity_id)
                if b.delivered and not tr.delivered[i]:
                    tr.delivered_to(b.entity_id)
            node._on_observations(obs)
        node.destroy_node()
    finally:
        rclpy.try_shutdown(context=ctx)
    assert len(out) == len(recorded) > 100
    for b in out:
        rec = recorded[(b.header.stamp.sec, b.header.stamp.nanosec)]
        for mine, theirs in zip(b.beliefs, rec.beliefs):
            assert mine.entity_id == theirs.entity_id
            assert (mine.held, mine.delivered) == (theirs.held, theirs.delivered)
            np.testing.assert_array_equal(mine.region_probabilities, theirs.region_probabilities)
            np.testing.assert_array_equal(mine.particle_x, theirs.particle_x)


def test_a_recording_killed_with_sigkill_is_recovered(run_sh, tmp_path):
    bag, logs = tmp_path / "crash", tmp_path / "logs"
    run = run_sh("--rtf", "10", "--record", str(bag), "--run-dir", str(logs))
    run.wait_for(r"started tracker")
    deadline = time.monotonic() + 60
    while time.monotonic() < deadline:
        sim_log = (logs / "sim.log").read_text() if (logs / "sim.log").exists() else ""
        if "sim t=20.0 s" in sim_log:
            break
        time.sleep(0.05)
    else:
        raise AssertionError("the sim never reached t=20 s")
    subprocess.run(["kill", "-KILL", str(run.pids()["recorder"])], check=True)
    assert run.proc.wait(timeout=30) != 0
    assert "node 'recorder' died" in run.output()

    info = subprocess.run(
        [str(ROOT / "errand"), "bag", "info", str(bag)], capture_output=True, text=True
    )
    assert info.returncode == 1 and "Traceback" not in info.stdout + info.stderr
    assert "no metadata.yaml" in info.stdout
    rec = subprocess.run(
        [str(ROOT / "errand"), "bag", "recover", str(bag)], capture_output=True, text=True
    )
    assert rec.returncode == 0, rec.stderr
    fixed = tmp_path / "crash_recovered"
    got = bag_info(fixed)
    assert got.ok, got.problems
    with AnyReader([fixed]) as reader:
        assert sum(1 for _ in reader.messages()) == got.message_count
    # Every scan up to the cut is there, without a gap; only the open chunk (about a sim second
    # at this message rate) is lost.
    from sensor_msgs.msg import LaserScan

    stamps = [
        deserialize_message(d, LaserScan).header.stamp
        for _, _, d, _, _ in iter_messages(fixed, {"/scan"})
    ]
    tenths = [round((s.sec + s.nanosec * 1e-9) * 10) for s in stamps]
    assert tenths == list(range(tenths[0], tenths[0] + len(tenths)))
    assert tenths[-1] / 10 >= 17.0


def test_replay_runs_the_tracker_live_on_recorded_sensing(run_sh, tmp_path):
    bag = tmp_path / "short"
    rec = run_sh(
        "--rtf", "10", "--duration", "40", "--record", str(bag), "--run-dir", str(tmp_path / "l1")
    )
    assert rec.proc.wait(timeout=120) == 0, rec.output()
    n_obs = bag_info(bag).topics["/observations"].count
    play = run_sh("--replay", str(bag), "--rtf", "5", "--run-dir", str(tmp_path / "l2"))
    assert play.proc.wait(timeout=120) == 0, play.output()
    assert "player finished" in play.output()
    assert set(play.pids()) == {"player", "tracker"}
    sent = published_counts(tmp_path / "l2")
    assert sent["/beliefs"] == n_obs

    # The same bag, converted offline to Rerun, and a live run saved by the bridge: both verify.
    rrd = tmp_path / "offline.rrd"
    conv = subprocess.run(
        [str(ROOT / "errand"), "rerun", str(bag), "-o", str(rrd)],
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert conv.returncode == 0, conv.stderr
    assert "/beliefs" in conv.stdout and "/scan" in conv.stdout
    live = tmp_path / "live.rrd"
    run = run_sh(
        "--rtf",
        "5",
        "--duration",
        "20",
        "--rerun-save",
        str(live),
        "--run-dir",
        str(tmp_path / "l3"),
    )
    assert run.proc.wait(timeout=120) == 0, run.output()
    assert "'/beliefs'" in (tmp_path / "l3" / "rerun.log").read_text()
    for f in (rrd, live):
        v = subprocess.run(
            [str(ROOT / ".venv" / "bin" / "rerun"), "rrd", "verify", str(f)],
            capture_output=True,
            text=True,
            timeout=300,
        )
        assert v.returncode == 0, v.stdout + v.stderr


def test_play_honours_rate_start_offset_topic_selection_and_loop(run_sh, domain_env, tmp_path):
    from rosgraph_msgs.msg import Clock
    from sensor_msgs.msg import LaserScan

    bag = tmp_path / "p"
    rec = run_sh(
        "--rtf", "10", "--duration", "20", "--record", str(bag), "--run-dir", str(tmp_path / "l")
    )
    assert rec.proc.wait(timeout=120) == 0, rec.output()
    ctx = rclpy.Context()
    rclpy.init(context=ctx, domain_id=int(domain_env["ROS_DOMAIN_ID"]))
    node = rclpy.create_node("play_probe", context=ctx)
    got = {"/scan": [], "/clock": [], "/odom": 0}
    be = rclpy.qos.QoSProfile(depth=1000, reliability=rclpy.qos.ReliabilityPolicy.BEST_EFFORT)
    node.create_subscription(
        LaserScan,
        "/scan",
        lambda m: got["/scan"].append(
            (time.monotonic(), m.header.stamp.sec + m.header.stamp.nanosec * 1e-9)
        ),
        be,
    )
    node.create_subscription(Clock, "/clock", lambda m: got["/clock"].append(m.clock.sec), be)
    from nav_msgs.msg import Odometry

    node.create_subscription(
        Odometry, "/odom", lambda m: got.__setitem__("/odom", got["/odom"] + 1), be
    )
    play = subprocess.Popen(
        [
            str(ROOT / "errand"),
            "bag",
            "play",
            str(bag),
            "--rate",
            "2",
            "--start",
            "10",
            "--topics",
            "/scan",
            "--loop",
        ],
        env=domain_env,
        stdout=subprocess.PIPE,
        stderr=subprocess.STDOUT,
        text=True,
    )
    deadline = time.monotonic() + 25
    from rclpy.executors import SingleThreadedExecutor

    ex = SingleThreadedExecutor(context=ctx)
    ex.add_node(node)
    while time.monotonic() < deadline:
        ex.spin_once(timeout_sec=0.01)
    play.send_signal(2)
    play.communicate(timeout=30)
    ex.shutdown()
    node.destroy_node()
    rclpy.try_shutdown(context=ctx)
    stamps = [s for _, s in got["/scan"]]
    assert got["/odom"] == 0  # not selected
    # /clock is not in the bag: the player makes it from the log times, from 10 s on, and it
    # starts again with every loop.
    assert got["/clock"] and min(got["/clock"]) >= 9
    assert sum(1 for a, b in zip(got["/clock"], got["/clock"][1:]) if b < a) >= 2
    # The first 10 recorded seconds (log time, receive time at the recorder) are skipped.
    info = bag_info(bag)
    log_time = {}
    for _, _, data, log_ns, _ in iter_messages(bag, {"/scan"}):
        m = deserialize_message(data, LaserScan)
        log_time[round(m.header.stamp.sec + m.header.stamp.nanosec * 1e-9, 6)] = log_ns
    played = [log_time[round(s, 6)] for s in stamps]
    assert min(played) >= info.start_ns + 10_000_000_000
    assert min(stamps) >= 9.5  # and the header stamps with them (the recorder lags a little)
    # Rate 2: 10 recorded seconds take 5 wall seconds, then the loop starts again at 10 s.
    restarts = sum(1 for a, b in zip(stamps, stamps[1:]) if b < a)
    assert restarts >= 2, stamps[:5]
    # The rate is the slope of the stamps against the wall times they arrived at, fitted over the
    # whole first pass: one message delivered late on a loaded machine moves an end point, not
    # the fit.
    first_pass = np.array(got["/scan"][: stamps.index(max(stamps)) + 1])
    assert len(first_pass) > 20
    slope = np.polyfit(first_pass[:, 0], first_pass[:, 1], 1)[0]
    assert slope == pytest.approx(2.0, rel=0.1)


def test_rerun_web_serves_on_loopback_only(run_sh, tmp_path):
    run = run_sh("--rtf", "2", "--duration", "16", "--rerun-web", "--run-dir", str(tmp_path / "l"))
    run.wait_for(r"started rerun \(pid")
    time.sleep(2.0)
    ss = subprocess.run(["ss", "-ltn"], capture_output=True, text=True).stdout
    listening = [line.split()[3] for line in ss.splitlines()[1:] if line.split()]
    web = [a for a in listening if a.endswith(":9090") or a.endswith(":9876")]
    assert sorted(web) == ["127.0.0.1:9090", "127.0.0.1:9876"], listening
    assert run.proc.wait(timeout=90) == 0, run.output()
    assert "http://127.0.0.1:9090/" in run.output()


def test_a_fresh_policy_node_on_a_bags_recorded_inputs_reproduces_every_choice(run_sh, tmp_path):
    """The default run (the learned policy, the shipped weights) with a recording; then, for
    every recorded /policy/decision, a fresh policy_node with the same weights and no learning,
    given the /beliefs, /odom and /tasks the decision names, chooses the same action with the
    same Q for every candidate."""
    from errand_interfaces.msg import BeliefArray, OfficeMap, PolicyDecision, TaskQueue
    from nav_msgs.msg import Odometry

    from errand_ros.convert.robot_msgs import command_msg
    from errand_ros.convert.stamps_frames import to_sec
    from errand_ros.nodes.policy_node import PolicyNode

    weights = ROOT / "config" / "policy" / "learned.yaml"
    bag = tmp_path / "rec"
    run = run_sh("--rtf", "10", "--duration", "120", "--record", str(bag),
                 "--run-dir", str(tmp_path / "logs"))  # fmt: skip
    assert run.proc.wait(timeout=240) == 0, run.output()
    by_stamp = {"/beliefs": {}, "/odom": {}, "/tasks": {}}
    classes = {"/beliefs": BeliefArray, "/odom": Odometry, "/tasks": TaskQueue}
    decisions, office = [], None
    for topic, _, data, _, _ in iter_messages(bag, {*by_stamp, "/policy/decision", "/office"}):
        if topic == "/office":
            office = deserialize_message(data, OfficeMap)
        elif topic == "/policy/decision":
            decisions.append(deserialize_message(data, PolicyDecision))
        else:
            m = deserialize_message(data, classes[topic])
            by_stamp[topic][(m.header.stamp.sec, m.header.stamp.nanosec)] = m
    assert len(decisions) >= 4, len(decisions)

    def key(stamp):
        return (stamp.sec, stamp.nanosec)

    ctx = rclpy.Context()
    rclpy.init(context=ctx)
    try:
        params = [Parameter("policy", value="sarsa"), Parameter("weights", value=str(weights))]
        node = PolicyNode(context=ctx, parameter_overrides=params)
        node._on_office(office)
        for d in decisions:
            again = node.replay(
                by_stamp["/beliefs"][key(d.beliefs_stamp)],
                by_stamp["/odom"][key(d.odom_stamp)],
                by_stamp["/tasks"][key(d.tasks_stamp)],
                list(d.task_ids), list(d.held), to_sec(d.header.stamp),
            )  # fmt: skip
            mine = command_msg(again.chosen, d.header.stamp)
            theirs = d.chosen
            assert (mine.type, mine.region, mine.object_id, mine.person_id) == (
                theirs.type, theirs.region, theirs.object_id, theirs.person_id,
            )  # fmt: skip
            np.testing.assert_allclose(again.scores, [c.q for c in d.candidates])
        node.destroy_node()
    finally:
        rclpy.try_shutdown(context=ctx)
