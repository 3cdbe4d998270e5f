"""The Rerun logging module: every registered topic logs, on the sim-time timeline, into a file the
rerun CLI verifies; adding a topic is one registered function."""

import subprocess
from pathlib import Path

import rerun as rr
from errand_interfaces.msg import (
    ActionValue,
    PolicyDecision,
    RobotCommand,
    RobotEvent,
    Task,
    TaskQueue,
)

from errand_ros import conversions as cv
from errand_ros.graph import TOPICS
from errand_ros.rerun_log import LOGGED, RerunLogger, blueprint
from office_sim import make_world

ROOT = Path(__file__).resolve().parents[2]


def test_every_topic_has_a_logger_and_the_recording_verifies(tmp_path):
    assert LOGGED and all(hasattr(RerunLogger, f"_log_{TOPICS[t].rerun}") for t in LOGGED)
    w = make_world("default", seed=0)
    office = cv.office_msg(w.office, w.region_graph(), cv.to_time(0.0))
    rec = rr.RecordingStream("errand-test")
    out = tmp_path / "t.rrd"
    rec.save(out, default_blueprint=blueprint([e.id for e in office.entities]))
    log = RerunLogger(rec)
    assert log.log("/office", office, 0.0)
    assert log.log("/map", cv.occupancy_grid_msg(w.map_grid, cv.to_time(0.0)), 0.0)
    assert log.log("/odom", cv.odometry_msg(w.robot_pose(), (0.0, 0.0), cv.to_time(0.5)), 0.5)
    ranges, _ = w.laser_scan()
    assert log.log(
        "/scan", cv.laser_scan_msg(w.config.laser, ranges, cv.to_time(0.5), "laser_link", 0.1), 0.5
    )
    assert log.log(
        "/ground_truth/entities", cv.entity_states_msg(w.ground_truth(), cv.to_time(0.5)), 0.5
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
        ActionValue(action=RobotCommand(type=1, region="lab_desk"), q=1.5),
        ActionValue(action=RobotCommand(type=2, object_id="mug"), q=0.5),
    ]
    assert log.log("/policy/decision", PolicyDecision(candidates=cand, chosen=cand[0].action), 0.8)
    assert log.log("/robot/events", RobotEvent(type=RobotEvent.PICKED_UP, object_id="mug"), 0.85)
    assert log.held == ["mug"] and "lab_desk" in log.region_centres
    assert not log.log("/not/a/topic", None, 0.9)
    rec.flush()
    rec.disconnect()
    assert log.region_names[0] == "corridor_west" and len(log.colors) == 9
    v = subprocess.run(
        [str(ROOT / ".venv" / "bin" / "rerun"), "rrd", "verify", str(out)],
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert v.returncode == 0, v.stdout + v.stderr
