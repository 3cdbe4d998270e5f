"""The Rerun logging module: every registered topic logs, on the sim-time timeline, into a file the
rerun CLI verifies; adding a topic is one registered function."""

import math
import subprocess
import time
from pathlib import Path

import rerun as rr
import numpy as np
import pytest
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
from errand_lab.bench.rrd_stats import rrd_entity_stats
from errand_ros.rerun_bridge.topic_logger import BATCHING_TICK_S, LOGGED, PATH_POINTS, PATH_STEP_M
from errand_ros.rerun_bridge.topic_logger import RerunLogger, recording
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


def test_each_entitys_beliefs_are_one_chart_in_its_colour_bar_i_region_i():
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
    assert [p for p in cap.logged if p.startswith("beliefs/mug")] == ["beliefs/mug"]
    bar = cap.logged["beliefs/mug"]
    np.testing.assert_allclose(
        bar.values.as_arrow_array().to_pylist()[0]["buffer"], probs, rtol=1e-6
    )
    (rgba,) = bar.color.as_arrow_array().to_pylist()
    assert rgba == int.from_bytes(bytes([*log.colors["mug"], 255]), "big")
    index = cap.logged["beliefs/regions"].text.as_arrow_array().to_pylist()[0]
    for i, r in enumerate(office.regions):  # the region index names bar i
        assert f"{i}: {r.name}" in index


def test_the_robots_path_is_its_recent_stretch_in_quarter_metre_steps():
    """Each /odom that moved the robot a step further re-logs the strip, so the strip is bounded:
    an hour's recording grows with the time driven, not with its square."""
    cap = Capture()
    log = RerunLogger(cap)
    for k in range(4000):  # 200 m along x in 5 cm steps
        x = 0.05 * k
        log.log(
            "/odom", odometry_msg(np.array([x, 1.0, 0.0]), (0.5, 0.0), to_time(0.1 * k)), 0.1 * k
        )
    (strip,) = cap.logged["world/robot_path"].strips.as_arrow_array().to_pylist()
    xs = [pt[0] for pt in strip]
    assert len(xs) == PATH_POINTS
    assert xs[-1] == pytest.approx(199.95, abs=PATH_STEP_M + 0.051)  # within a step of the robot
    assert all(b - a > PATH_STEP_M for a, b in zip(xs, xs[1:]))
    assert xs[-1] - xs[0] == pytest.approx(PATH_STEP_M * PATH_POINTS, rel=0.25)


def test_a_recording_holds_every_belief_update_in_few_chunks(tmp_path):
    """Read back from the .rrd: one row per entity per /beliefs, batched into far fewer chunks."""
    w = make_world("default", seed=0)
    office = office_msg(w, to_time(0.0))
    out = tmp_path / "b.rrd"
    rec = recording("errand-test")
    rec.save(out)
    log = RerunLogger(rec)
    log.log("/office", office, 0.0)
    ids = [e.id for e in office.entities]
    rng = np.random.default_rng(0)
    n = 120
    t0 = time.monotonic()
    for k in range(n):
        beliefs = []
        for e in ids:
            p = rng.random(len(office.regions))
            xy = rng.random((2, 50))
            beliefs.append(Belief(entity_id=e, region_probabilities=p / p.sum(),
                                  particle_x=xy[0], particle_y=xy[1]))  # fmt: skip
        log.log("/beliefs", BeliefArray(beliefs=beliefs), 0.5 * k)
        time.sleep(0.02)  # the updates spread over seconds of wall time, as a live run's are
    rec.flush()
    wall = time.monotonic() - t0
    rec.disconnect()
    stats = rrd_entity_stats(out)
    # A chunk per entity per batching tick at most (the default 200 ms tick: five times as many).
    most = math.ceil(wall / BATCHING_TICK_S) + 1
    for e in ids:
        chunks, rows, _ = stats[f"/beliefs/{e}"]
        assert rows == n and chunks <= most, (e, chunks, rows, wall)
    assert stats["/world/particles"][1] == n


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
