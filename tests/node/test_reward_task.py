"""``--task delivery`` demonstrations from a recorded run: each /policy/decision, with the /odom of
its odom stamp and the bag's /office, becomes an (abstract state, abstract action) pair."""

import subprocess
from pathlib import Path

import yaml
from errand_interfaces.msg import PolicyDecision, RobotCommand
from nav_msgs.msg import Odometry
from rclpy.serialization import serialize_message

from errand.bags import BagWriter, qos_yaml
from errand_lab.reward_task import bag_pairs
from errand_ros.command_line.bag_cli import decode
from errand_ros.convert.office_msgs import office_msg
from errand_ros.convert.stamps_frames import to_time
from office_sim import make_world

ROOT = Path(__file__).resolve().parents[2]


def write_run(path):
    w = make_world("default", seed=0)
    office = office_msg(w, to_time(0.0))
    means = {r.name: r.mean for r in w.office.regions}
    with BagWriter(path) as bag:
        bag.add_topic("/office", "errand_interfaces/msg/OfficeMap",
                      qos_yaml(durability="transient_local", depth=1))  # fmt: skip
        bag.add_topic("/odom", "nav_msgs/msg/Odometry")
        bag.add_topic("/policy/decision", "errand_interfaces/msg/PolicyDecision")
        bag.write("/office", serialize_message(office), 0)
        steps = [(1.0, "kitchen_counter", RobotCommand.PICK_UP, "kitchen_counter", []),
                 (2.0, "kitchen_counter", RobotCommand.DELIVER, "lab_desk", ["mug"]),
                 (3.0, "lab_desk", RobotCommand.DELIVER, "lab_desk", ["mug"])]  # fmt: skip
        for t, at, kind, region, held in steps:
            odom = Odometry()
            odom.header.stamp = to_time(t)
            odom.pose.pose.position.x, odom.pose.pose.position.y = map(float, means[at])
            bag.write("/odom", serialize_message(odom), int(t * 1e9))
            d = PolicyDecision(odom_stamp=to_time(t), held=held)
            d.chosen.type, d.chosen.region = kind, region
            bag.write("/policy/decision", serialize_message(d), int(t * 1e9) + 1)
    return path


def test_a_recorded_runs_decisions_are_demonstrations_of_the_abstract_task(tmp_path):
    bag = write_run(tmp_path / "run")
    assert bag_pairs(bag, decode) == [("kitchen_counter/seek", "pick_up"),
                              ("kitchen_counter/carry", "go_lab_desk"),
                              ("lab_desk/carry", "deliver")]  # fmt: skip
    out = tmp_path / "delivery_birl.yaml"
    res = subprocess.run([str(ROOT / "errand"), "train", "birl", "--task", "delivery", "--bag",
                          str(bag), "--steps", "200", "--burn-in", "50", "--out", str(out)],
                         capture_output=True, text=True, timeout=300)  # fmt: skip
    assert res.returncode == 0, res.stderr
    assert f"3 demonstrations from --bag {bag}" in res.stdout
    p = yaml.safe_load(out.read_text())["reward"]["ros__parameters"]
    assert p["demonstrations"] == 3 and p["task"] == "delivery"
