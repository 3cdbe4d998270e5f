"""The Rerun logging module: every registered topic logs, on the sim-time timeline, into a file the
rerun CLI verifies; adding a topic is one registered function."""

import subprocess
from pathlib import Path

import rerun as rr
import numpy as np
from errand_interfaces.msg import (
    ActionValue,
    Belief,
    BeliefArray,
    PolicyDecision,
    RobotCommand,
    RobotEvent,
    Task,
    TaskQueue,
)

from errand_ros.convert.office_msgs import occupancy_grid_msg, office_msg
from errand_ros.convert.sim_stream_msgs import entity_states_msg, laser_scan_msg, odometry_msg
from errand_ros.convert.stamps_frames import to_time
from errand_ros.graph import TOPICS
from errand_ros.rerun_bridge.blueprint import blueprint, room_label_anchor
from errand_ros.rerun_bridge.topic_logger import LOGGED, RerunLogger
from office_sim import make_world

ROOT = Path(__file__).resolve().parents[2]


def test_every_topic_has_a_logger_and_the_recording_verifies(tmp_path):
    assert LOGGED and all(hasattr(RerunLogger, f"_log_{TOPICS[t].rerun}") for t in LOGGED)
    w = make_world("default", seed=0)
    office = office_msg(w, to_time(0.0))
    rec = rr.RecordingStream("errand-test")
    out = tmp_path / "t.rrd"
    rec.save(out, default_blueprint=blueprint([e.id for e in office.entities]))
    log = RerunLogger(rec)
    assert log.log("/office", office, 0.0)
    assert log.log("/map", occupancy_grid_msg(w.map_grid, to_time(0.0)), 0.0)
    assert log.log("/odom", odometry_msg(w.robot_pose(), (0.0, 0.0), to_time(0.5)), 0.5)
    ranges, _ = w.laser_scan()
    assert log.log(
        "/scan",
        laser_scan_msg(
            w.config.laser, ranges, stamp=to_time(0.5), frame="laser_link", scan_period_s=0.1
        ),
        0.5,
    )
    assert log.log(
        "/ground_truth/entities", entity_states_msg(w.ground_truth(), to_time(0.5)), 0.5
    )
    assert log.log(
        "/robot/events", RobotEvent(type=1, command_id=3, region="attic", reason="unknown"), 0.6
    )
    assert log.log(
        "/tasks",
        TaskQueue(tasks=[Task(id=1, object_id="mug", person_id="alice", priority=5.0)]),
        0.7,
    )
    cand = [
        ActionValue(
            action=RobotCommand(type=1, region="lab_desk"), q=1.5, contributions=[1.0, 0.5]
        ),
        ActionValue(action=RobotCommand(type=2, object_id="mug"), q=0.5, contributions=[0.5, 0.0]),
    ]
    decision = PolicyDecision(
        candidates=cand, chosen=cand[0].action, feature_names=["bias", "distance"]
    )
    assert log.log("/policy/decision", decision, 0.8)
    assert log.log("/robot/events", RobotEvent(type=RobotEvent.PICKED_UP, object_id="mug"), 0.85)
    assert log.held == ["mug"] and "lab_desk" in log.region_centres
    assert not log.log("/not/a/topic", None, 0.9)
    rec.flush()
    rec.disconnect()
    assert log.region_names[0] == "corridor_west" and len(log.colors) == len(office.entities)
    v = subprocess.run(
        [str(ROOT / ".venv" / "bin" / "rerun"), "rrd", "verify", str(out)],
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert v.returncode == 0, v.stdout + v.stderr


class Capture:
    """A stand-in for a RecordingStream that keeps what was logged, by entity path."""

    def __init__(self):
        self.logged = {}

    def log(self, path, archetype, static=False):
        self.logged[path] = archetype

    def set_time(self, *a, **k):
        pass


def test_each_belief_bar_is_an_entity_named_after_its_region_coloured_by_room():
    w = make_world("default", seed=0)
    office = office_msg(w, to_time(0.0))
    cap = Capture()
    log = RerunLogger(cap)
    log.log("/office", office, 0.0)
    probs = np.linspace(0.0, 1.0, len(office.regions))
    probs /= probs.sum()
    log.log(
        "/beliefs", BeliefArray(beliefs=[Belief(entity_id="mug", region_probabilities=probs)]), 1
    )
    bars = sorted(p for p in cap.logged if p.startswith("beliefs/mug/"))
    names = [r.name for r in office.regions]
    assert bars == [f"beliefs/mug/{i:02d}_{n}" for i, n in enumerate(names)]  # legend order
    for i, path in enumerate(bars):
        bar = cap.logged[path]
        assert bar.values.as_arrow_array().to_pylist()[0]["buffer"] == [probs[i]]
    colors = {n: tuple(c) for n, c in zip(names, log.region_colors)}
    assert len(set(colors.values())) == len(names)  # every bar its own shade
    room = {r.name: r.room for r in office.regions}
    # The same room's regions share a hue: their colours are multiples of one another.
    a, b = np.array(colors["kitchen_table"], float), np.array(colors["kitchen_counter"], float)
    assert room["kitchen_table"] == room["kitchen_counter"]
    np.testing.assert_allclose(a / a.max(), b / b.max(), atol=0.02)


def test_room_names_are_placed_away_from_every_region_name():
    for name in ("default", "twin_corridor"):
        w = make_world(name, seed=0)
        means = np.array([r.mean for r in w.office.regions])
        for room in w.office.rooms:
            poly = np.asarray(room.polygon)
            xy = room_label_anchor(poly, means)
            assert room.contains(xy), (name, room.name, xy)
            d = xy - means
            # At least 0.6 m above or below, or 2 m to the side of, every region's label.
            assert np.all((np.abs(d[:, 1]) >= 0.6) | (np.abs(d[:, 0]) >= 2.0)), (name, room.name)


def test_a_learned_decision_shows_each_candidates_q_and_the_chosen_ones_feature_terms():
    cap = Capture()
    log = RerunLogger(cap)
    cand = [
        ActionValue(action=RobotCommand(type=2, object_id="mug", region="lab_desk"), q=-3.0,
                    contributions=[-1.0, -2.0]),
        ActionValue(action=RobotCommand(type=2, object_id="book", region="lab_desk"), q=-1.0,
                    contributions=[-1.0, 0.0]),
    ]  # fmt: skip
    log.log("/policy/decision", PolicyDecision(candidates=cand, chosen=cand[1].action,
                                               chosen_index=1, feature_names=["bias", "distance"]),
            1.0)  # fmt: skip
    assert {"policy/q/PICK_UP_mug_lab_desk", "policy/q/PICK_UP_book_lab_desk"} <= set(cap.logged)
    doc = cap.logged["policy/contributions"].text.as_arrow_array().to_pylist()[0]
    assert "| distance | +0.00 |" in doc and "**-1.00**" in doc


def test_a_pouct_decision_shows_each_candidates_value_and_visit_count():
    cap = Capture()
    log = RerunLogger(cap)
    cand = [
        ActionValue(action=RobotCommand(type=2, object_id="mug", region="lab_desk"), q=-30.0,
                    contributions=[-30.0, 120.0]),
        ActionValue(action=RobotCommand(type=1, region="kitchen_table"), q=float("nan"),
                    contributions=[float("nan"), 0.0]),
    ]  # fmt: skip
    log.log("/policy/decision", PolicyDecision(candidates=cand, chosen=cand[0].action,
                                               chosen_index=0, feature_names=["value", "visits"]),
            1.0)  # fmt: skip
    doc = cap.logged["policy/contributions"].text.as_arrow_array().to_pylist()[0]
    assert "| **PICK_UP mug @ lab_desk** | -30.0 | 120 |" in doc
    assert "| MOVE_TO @ kitchen_table | - | 0 |" in doc  # never visited
