"""The recorder counts what never reached it, per topic, and the bag reports it."""

import subprocess
import sys
import threading
import time

import numpy as np
import rclpy
from rclpy.parameter import Parameter
from rosgraph_msgs.msg import Clock

from errand.bags import LossCounter, bag_info
from errand_ros import graph
from errand_ros.nodes.recorder_node import RecorderNode


def test_loss_counter_counts_gaps_within_a_stream_and_new_streams_start_clean():
    c = LossCounter()
    assert [c.received("/a", s) for s in (5, 6, 9, 10, 14)] == [0, 0, 2, 0, 3]
    assert c.received("/a", 1) == 0  # a restarted publisher: a new stream, nothing lost
    assert c.received("/a", 3) == 1
    assert c.received("/b", None) == 0
    c.received("/c", 1)
    c.shared("/c")
    assert c.received("/c", 7) == 0
    assert c.lost() == {"/a": 6, "/b": 0, "/c": None}
    c.received("/d", 3)  # two sent before the recorder listened
    assert c.before_first() == {"/a": 4, "/d": 2}


def test_a_recorded_topics_first_message_waits_for_the_recorders_subscription(
    harness, context, monkeypatch
):
    from errand_interfaces.msg import EntityObservations, TaskQueue

    producer = harness.add(
        rclpy.create_node(
            "observation",
            context=context,
            parameter_overrides=[Parameter("await_subscriber", value="recorder")],
        )
    )
    pub = graph.publisher(producer, "/observations")
    tasks = graph.publisher(producer, "/tasks")
    tasks.publish(TaskQueue())  # latched: a late reader gets it, nothing to wait for
    sent = threading.Thread(target=pub.publish, args=(EntityObservations(),), daemon=True)
    sent.start()
    sent.join(timeout=0.5)
    assert sent.is_alive()  # no recorder yet: the first message is held
    got = []
    rec = harness.add(rclpy.create_node("recorder", context=context))
    graph.subscribe(rec, "/observations", got.append)
    assert harness.spin_until(lambda: got, timeout_s=20.0)
    sent.join(timeout=10.0)
    assert not sent.is_alive() and pub.count == 1
    pub.publish(EntityObservations())  # later messages go at once
    assert harness.spin_until(lambda: len(got) == 2, timeout_s=20.0)
    # Without a recorder, the wait is bounded: the message goes, with a warning.
    monkeypatch.setattr(graph, "AWAIT_S", 0.2)
    beliefs = graph.publisher(producer, "/beliefs")
    beliefs.publish(graph.TOPICS["/beliefs"].msg_class())
    assert beliefs.count == 1


def test_without_await_subscriber_nothing_is_held(harness, context):
    from errand_interfaces.msg import EntityObservations

    producer = harness.add(rclpy.create_node("observation", context=context))
    pub = graph.publisher(producer, "/observations")
    pub.publish(EntityObservations())  # returns at once: no subscriber at all
    assert pub.count == 1


def test_messages_a_lagging_recorder_drops_are_counted_and_reported(harness, context, tmp_path):
    bag = tmp_path / "lossy"
    # A history of 5 and an executor that does not spin while 100 messages arrive: 95 are pushed
    # out of the history before the recorder takes them.
    rec = harness.add(
        RecorderNode(
            context=context,
            parameter_overrides=[
                Parameter("bag", value=str(bag)),
                Parameter("topics", value=["/clock"]),
                Parameter("queue_depth", value=5),
            ],
        )
    )
    pub_node = harness.add(rclpy.create_node("clock_pub", context=context))
    pub = pub_node.create_publisher(Clock, "/clock", graph.TOPICS["/clock"].qos)
    assert harness.spin_until(lambda: pub.get_subscription_count() == 1)
    harness.spin_until(lambda: False, timeout_s=0.5)  # let the reader match the writer too

    def send_one_by_one(n):
        for _ in range(n):
            want = rec.received["/clock"] + 1
            pub.publish(Clock())
            assert harness.spin_until(lambda: rec.received["/clock"] == want)

    send_one_by_one(10)
    for _ in range(100):
        pub.publish(Clock())
    time.sleep(0.5)  # delivered into the 5-deep history, none taken
    harness.spin_until(lambda: rec.received["/clock"] >= 15, timeout_s=2.0)
    send_one_by_one(10)
    assert rec.received["/clock"] == 25
    harness.nodes.remove(rec)
    harness.executor.remove_node(rec)
    rec.destroy_node()

    info = bag_info(bag)
    assert info.topics["/clock"].count == 25
    assert info.topics["/clock"].lost == 95
    assert any("/clock: 95 messages lost" in p for p in info.problems), info.problems
    out = subprocess.run(
        [sys.executable, "-m", "errand_ros.command_line.errand_command", "bag", "info", str(bag)],
        capture_output=True,
        text=True,
    )
    assert out.returncode == 1
    assert "95 messages lost before reaching the recorder" in out.stdout


def test_a_sensor_stream_is_offered_reliable_read_best_effort_and_recorded_reliable(
    harness, context, tmp_path
):
    """REP-2003: the driver offers reliable, a consumer reads best effort (and still gets a
    best-effort driver's scans), the recorder reads reliable so that DDS repairs a lost scan."""
    from sensor_msgs.msg import LaserScan

    rel, be = rclpy.qos.ReliabilityPolicy.RELIABLE, rclpy.qos.ReliabilityPolicy.BEST_EFFORT
    rec = harness.add(
        RecorderNode(
            context=context,
            parameter_overrides=[
                Parameter("bag", value=str(tmp_path / "scans")),
                Parameter("topics", value=["/scan"]),
            ],
        )
    )
    node = harness.add(rclpy.create_node("sensing", context=context))
    got = []
    graph.subscribe(node, "/scan", got.append)
    pub = graph.publisher(node, "/scan")
    assert harness.spin_until(lambda: pub.get_subscription_count() == 2)
    offered = node.get_publishers_info_by_topic("/scan")
    assert [p.qos_profile.reliability for p in offered] == [rel]
    subs = node.get_subscriptions_info_by_topic("/scan")
    asked = {s.node_name: s.qos_profile.reliability for s in subs}
    assert asked == {"sensing": be, "recorder": rel}
    pub.publish(LaserScan())
    assert harness.spin_until(lambda: got and rec.received["/scan"] == 1)
    # A driver that offers best effort: the consumer still reads it; the recorder does not match.
    other = harness.add(rclpy.create_node("best_effort_driver", context=context))
    foreign = other.create_publisher(LaserScan, "/scan", rclpy.qos.qos_profile_sensor_data)
    assert harness.spin_until(lambda: foreign.get_subscription_count() == 1)
    foreign.publish(LaserScan())
    assert harness.spin_until(lambda: len(got) == 2)
    assert rec.received["/scan"] == 1


def _scans_into(harness, context, bag):
    """A recorder of /scan into ``bag`` and a publisher of scans matched to it."""
    from sensor_msgs.msg import LaserScan

    rec = harness.add(
        RecorderNode(
            context=context,
            parameter_overrides=[
                Parameter("bag", value=str(bag)),
                Parameter("topics", value=["/scan"]),
                Parameter("chunk_size_kib", value=1),
            ],
        )
    )
    node = harness.add(rclpy.create_node("scanner", context=context))
    pub = graph.publisher(node, "/scan")
    assert harness.spin_until(lambda: pub.get_subscription_count() == 1)
    rng = np.random.default_rng(0)  # ranges that do not compress: every chunk is written
    return rec, lambda: pub.publish(LaserScan(ranges=rng.random(360, dtype=np.float32).tolist()))


def _stops_and_goes_on(harness, rec, send):
    from errand_ros.health.diagnostics import ERROR

    assert harness.spin_until(lambda: rec.stopped, timeout_s=30.0)
    assert rec.stopped == "cannot write the bag: No space left on device"
    report = rec.health.report()
    assert report.level == ERROR and "recording stopped" in report.message
    n = rec.received["/scan"]
    send()  # the node lives on, and records no more
    harness.spin_until(lambda: False, timeout_s=0.3)
    assert rec.received["/scan"] == n
    harness.nodes.remove(rec)
    harness.executor.remove_node(rec)
    rec.destroy_node()  # no footer to write: no exception either


def test_a_bag_that_cannot_be_written_stops_the_recording_not_the_node(
    harness, context, tmp_path, monkeypatch
):
    import errno
    import os

    rec, send = _scans_into(harness, context, tmp_path / "full")
    send()
    assert harness.spin_until(lambda: rec.received["/scan"] == 1)

    def full(*_a, **_k):
        raise OSError(errno.ENOSPC, os.strerror(errno.ENOSPC))

    monkeypatch.setattr(rec.writer, "write", full)
    send()
    _stops_and_goes_on(harness, rec, send)


def test_a_recorder_on_a_disk_that_fills_up_stops_with_the_reason(harness, context, tiny_disk):
    mnt, fill = tiny_disk
    rec, send = _scans_into(harness, context, mnt / "bag")
    fill()
    for _ in range(50):  # 1 KiB chunks of 1.4 kB scans: 72 kB, far more than fits
        send()
    _stops_and_goes_on(harness, rec, send)
