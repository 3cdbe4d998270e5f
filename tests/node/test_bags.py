"""Bags: the rosbag2 MCAP convention, reading back with rosbags and rclpy, info, recover,
errors."""

import subprocess
import sys

import pytest
import yaml
from errand_interfaces.msg import BeliefArray, OfficeMap
from rclpy.serialization import deserialize_message, serialize_message
from rosbags.highlevel import AnyReader
from sensor_msgs.msg import LaserScan
from tf2_msgs.msg import TFMessage

from errand.bags import (
    BagWriter,
    bag_info,
    full_definition,
    iter_messages,
    qos_yaml,
    recover,
    type_hash,
)
from errand.bags.schema import SEPARATOR

ROOT = __import__("pathlib").Path(__file__).resolve().parents[2]


def write_bag(path, n=300):
    with BagWriter(path, chunk_size=4096) as w:
        w.add_topic("/scan", "sensor_msgs/msg/LaserScan", qos_yaml("best_effort", depth=5))
        w.add_topic(
            "/office",
            "errand_interfaces/msg/OfficeMap",
            qos_yaml(durability="transient_local", depth=1),
        )
        w.add_topic("/beliefs", "errand_interfaces/msg/BeliefArray")
        w.write("/office", serialize_message(OfficeMap(name="default")), 0, 0)
        for i in range(n):
            m = LaserScan()
            m.header.stamp.sec, m.header.stamp.nanosec = i // 10, (i % 10) * 100_000_000
            m.ranges = [float(i)] * 360
            w.write("/scan", serialize_message(m), i * 100_000_000, i * 100_000_000 + 7)
        w.write("/beliefs", serialize_message(BeliefArray(lag=3)), n * 100_000_000)
    return path


def test_bag_layout_schemas_and_channel_metadata_follow_rosbag2(tmp_path):
    bag = write_bag(tmp_path / "run1")
    assert sorted(p.name for p in bag.iterdir()) == ["metadata.yaml", "run1_0.mcap"]
    meta = yaml.safe_load((bag / "metadata.yaml").read_text())["rosbag2_bagfile_information"]
    assert meta["storage_identifier"] == "mcap" and meta["version"] <= 9
    assert meta["message_count"] == 302 and meta["relative_file_paths"] == ["run1_0.mcap"]
    topics = {t["topic_metadata"]["name"]: t for t in meta["topics_with_message_count"]}
    assert topics["/scan"]["message_count"] == 300
    assert topics["/scan"]["topic_metadata"]["type_description_hash"].startswith("RIHS01_")
    from mcap.reader import make_reader

    with open(bag / "run1_0.mcap", "rb") as f:
        r = make_reader(f)
        assert r.get_header().profile == "ros2"
        s = r.get_summary()
        for ch in s.channels.values():
            assert ch.message_encoding == "cdr"
            sch = s.schemas[ch.schema_id]
            assert sch.encoding == "ros2msg" and sch.name.count("/msg/") == 1
            # metadata.yaml and the channel must agree, or rosbags silently reads nothing.
            assert (
                ch.metadata["offered_qos_profiles"]
                == topics[ch.topic]["topic_metadata"]["offered_qos_profiles"]
            )
            assert ch.metadata["topic_type_hash"] == type_hash(sch.name)


def test_full_definition_uses_80_equals_and_short_msg_names():
    text = full_definition("errand_interfaces/msg/BeliefArray")
    lines = text.splitlines()
    seps = [i for i, line in enumerate(lines) if line == SEPARATOR]
    assert seps and all(lines[i + 1].startswith("MSG: ") for i in seps)
    names = [lines[i + 1][5:] for i in seps]
    assert "std_msgs/Header" in names and "errand_interfaces/Belief" in names
    assert all("/msg/" not in n for n in names) and len(names) == len(set(names))
    assert (
        type_hash("tf2_msgs/msg/TFMessage")
        == "RIHS01_e369d0f05a23ae52508854b66f6aa0437f3449d652e8cbf22d5abe85d020f087"
    )


def test_bags_open_with_rosbags_and_decode_with_rclpy(tmp_path):
    bag = write_bag(tmp_path / "run2")
    with AnyReader([bag]) as reader:
        counts = {c.topic: c.msgcount for c in reader.connections}
        assert counts == {"/scan": 300, "/office": 1, "/beliefs": 1}
        seen = 0
        for conn, t, raw in reader.messages():
            msg = reader.deserialize(raw, conn.msgtype)
            seen += 1
            if conn.topic == "/scan":
                assert len(msg.ranges) == 360
        assert seen == 302
    types = {"/scan": LaserScan, "/office": OfficeMap, "/beliefs": BeliefArray}
    decoded = [
        deserialize_message(data, types[topic]) for topic, _, data, _, _ in iter_messages(bag)
    ]
    assert decoded[0].name == "default" and decoded[-1].lag == 3 and len(decoded) == 302
    out = subprocess.run(
        [str(ROOT / ".venv" / "bin" / "rerun"), "mcap", "check", str(bag / "run2_0.mcap")],
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert out.returncode == 0, out.stdout + out.stderr


def errand_cli(*args):
    return subprocess.run(
        [sys.executable, "-m", "errand_ros.command_line.errand_command", *map(str, args)],
        capture_output=True,
        text=True,
        timeout=120,
    )


def test_truncated_bag_is_reported_and_recovered_with_every_complete_message(tmp_path):
    bag = write_bag(tmp_path / "run3", n=2000)
    cut = tmp_path / "cut"
    cut.mkdir()
    data = (bag / "run3_0.mcap").read_bytes()
    (cut / "cut_0.mcap").write_bytes(data[: int(len(data) * 0.6)])
    info = errand_cli("bag", "info", cut)
    assert info.returncode == 1 and "Traceback" not in info.stderr + info.stdout
    assert "no valid footer" in info.stdout and "errand bag recover" in info.stdout
    rec = errand_cli("bag", "recover", cut)
    assert rec.returncode == 0, rec.stderr
    fixed = tmp_path / "cut_recovered"
    got = bag_info(fixed)
    assert got.ok, got.problems
    n = got.topics["/scan"].count
    assert 900 < n < 2000  # 60 % of the file, 4 KiB chunks: everything up to the cut
    stamps = [
        deserialize_message(d, LaserScan).header.stamp
        for t, _, d, _, _ in iter_messages(fixed, {"/scan"})
    ]
    assert [s.sec * 10 + s.nanosec // 100_000_000 for s in stamps] == list(range(n))  # no gap
    with AnyReader([fixed]) as reader:
        assert sum(1 for _ in reader.messages()) == got.message_count


@pytest.mark.parametrize(
    "make,expect",
    [
        (lambda p: p / "missing", "does not exist"),
        (lambda p: (p / "x.txt").write_text("hello") and p / "x.txt", "is not a bag"),
        (lambda p: p, "no metadata.yaml and no .mcap file"),
        (
            lambda p: (
                (
                    (p / "junk").mkdir(),
                    (p / "junk" / "junk_0.mcap").write_bytes(b"\x00garbage" * 100),
                )
                and p / "junk"
            ),
            "no valid footer",
        ),
    ],
)
def test_info_and_play_explain_what_is_wrong_without_a_traceback(tmp_path, make, expect):
    path = make(tmp_path)
    info = errand_cli("bag", "info", path)
    assert info.returncode == 1 and expect in info.stdout and "Traceback" not in info.stderr
    play = errand_cli("bag", "play", path)
    assert play.returncode != 0 and "Traceback" not in play.stderr
    assert play.stderr.strip(), "play must say why"


def test_recover_refuses_what_it_cannot_recover(tmp_path):
    (tmp_path / "empty").mkdir()
    (tmp_path / "empty" / "empty_0.mcap").write_bytes(b"")
    out = errand_cli("bag", "recover", tmp_path / "empty")
    assert out.returncode == 1 and "nothing to recover" in out.stderr
    with pytest.raises(Exception, match="does not exist"):
        recover(tmp_path / "nope")


def test_writer_refuses_a_non_empty_directory(tmp_path):
    (tmp_path / "b").mkdir()
    (tmp_path / "b" / "x").write_text("x")
    with pytest.raises(FileExistsError, match="exists and is not empty"):
        BagWriter(tmp_path / "b")
    assert TFMessage  # the tf2_msgs package of ros_ws imports


def test_an_action_feedback_topic_is_written_so_that_rosbags_decodes_it(tmp_path):
    """/robot/command/_action/feedback: its schema from the .action file, its type hash from the
    generated type description; a reader the project did not write decodes its fields."""
    from errand_interfaces.action import Command

    topic, type_name = (
        "/robot/command/_action/feedback",
        "errand_interfaces/action/Command_FeedbackMessage",
    )
    msg = Command.Impl.FeedbackMessage()
    msg.goal_id.uuid = list(range(16))
    msg.feedback = Command.Feedback(
        command_id=7, phase=Command.Feedback.PHASE_LOOKING, distance_left_m=1.5, time_left_s=20.0
    )
    bag = tmp_path / "fb"
    with BagWriter(bag) as w:
        w.add_topic(topic, type_name)
        w.write(topic, serialize_message(msg), 1_000_000_000)
    assert type_hash(type_name).startswith("RIHS01_")
    with AnyReader([bag]) as reader:
        (conn,) = reader.connections
        ((_, _, raw),) = reader.messages()
        got = reader.deserialize(raw, conn.msgtype)
    assert list(got.goal_id.uuid) == list(range(16))
    assert (got.feedback.command_id, got.feedback.phase, got.feedback.distance_left_m) == (
        7,
        1,
        1.5,
    )
