"""A plain rclpy client, run as its own process from outside the repository: it discovers the
graph's topics, counts each one's messages by sim-time stamp over a window, sends one MOVE_TO, and
writes what it saw as JSON.

    python probe.py --t0 5 --t1 55 --out seen.json [--timeout 300]
"""

import argparse
import json
import time

import rclpy
import rclpy.qos as qos
from errand_interfaces.action import Command
from errand_interfaces.msg import (
    BeliefArray,
    EntityObservations,
    EntityStates,
    OfficeMap,
    RobotCommand,
    RobotEvent,
)
from nav_msgs.msg import OccupancyGrid, Odometry
from rclpy.action import ActionClient
from rclpy.node import Node
from rclpy.parameter import Parameter
from rosgraph_msgs.msg import Clock
from sensor_msgs.msg import LaserScan
from tf2_msgs.msg import TFMessage
from visualization_msgs.msg import MarkerArray

LATCHED = qos.QoSProfile(
    depth=1,
    reliability=qos.ReliabilityPolicy.RELIABLE,
    durability=qos.DurabilityPolicy.TRANSIENT_LOCAL,
)
BEST_EFFORT = qos.QoSProfile(depth=100, reliability=qos.ReliabilityPolicy.BEST_EFFORT)
RELIABLE = qos.QoSProfile(depth=100, reliability=qos.ReliabilityPolicy.RELIABLE)

TOPICS = {
    "/clock": (Clock, RELIABLE),  # what a default (reliable) subscription gets
    "/map": (OccupancyGrid, LATCHED),
    "/office": (OfficeMap, LATCHED),
    "/scan": (LaserScan, BEST_EFFORT),
    "/depth/scan": (LaserScan, BEST_EFFORT),
    "/odom": (Odometry, BEST_EFFORT),
    "/tf": (TFMessage, RELIABLE),
    "/tf_static": (TFMessage, LATCHED),
    "/ground_truth/entities": (EntityStates, RELIABLE),
    "/observations": (EntityObservations, RELIABLE),
    "/robot/events": (RobotEvent, RELIABLE),
    "/beliefs": (BeliefArray, RELIABLE),
    "/beliefs/smoothed": (BeliefArray, RELIABLE),
    "/beliefs/markers": (MarkerArray, RELIABLE),
}


def stamp_of(msg) -> float:
    if isinstance(msg, Clock):
        st = msg.clock
    elif isinstance(msg, TFMessage):
        st = msg.transforms[0].header.stamp
    elif isinstance(msg, MarkerArray):
        st = msg.markers[0].header.stamp
    else:
        st = msg.header.stamp
    return st.sec + st.nanosec * 1e-9


class Probe(Node):
    def __init__(self, t0):
        super().__init__("probe", parameter_overrides=[Parameter("use_sim_time", value=True)])
        self.t0 = t0
        self.stamps = {name: [] for name in TOPICS}
        self.events = []
        self.clock = 0.0
        self.sent = False
        for name, (typ, profile) in TOPICS.items():
            self.create_subscription(typ, name, lambda m, n=name: self._on(n, m), profile)
        self.cmd = ActionClient(self, Command, "/robot/command")
        self.status = None  # the goal's final status

    def _sent(self, future):
        future.result().get_result_async().add_done_callback(
            lambda f: setattr(self, "status", f.result().status)
        )

    def _on(self, name, msg):
        t = stamp_of(msg)
        self.stamps[name].append(t)
        if name == "/clock":
            self.clock = max(self.clock, t)
            if not self.sent and t >= self.t0 and self.cmd.server_is_ready():
                goal = RobotCommand(
                    command_id=4242, type=RobotCommand.MOVE_TO, region="corridor_west",
                    duration_s=5.0,
                )  # fmt: skip
                self.cmd.send_goal_async(Command.Goal(command=goal)).add_done_callback(self._sent)
                self.sent = True
        if name == "/robot/events":
            self.events.append(
                {"command_id": msg.command_id, "type": msg.type, "reason": msg.reason, "t": t}
            )


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--t0", type=float, required=True)
    ap.add_argument("--t1", type=float, required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--timeout", type=float, default=300.0)
    a = ap.parse_args()
    rclpy.init()
    node = Probe(a.t0)
    deadline = time.monotonic() + a.timeout
    types = {}
    while time.monotonic() < deadline and node.clock < a.t1 + 1.0:
        rclpy.spin_once(node, timeout_sec=0.05)
        if node.clock > a.t0 and not types:
            types = {n: t for n, t in node.get_topic_names_and_types()}
    types = {n: t for n, t in node.get_topic_names_and_types()} if not types else types
    out = {
        "clock_max": node.clock,
        "t0": a.t0,
        "t1": a.t1,
        "topics": {},
        "events": node.events,
        "command_status": node.status,
        "graph_types": types,
    }
    for name, stamps in node.stamps.items():
        in_win = [s for s in stamps if a.t0 <= s < a.t1]
        out["topics"][name] = {
            "types": types.get(name, []),
            "received": len(stamps),
            "in_window": len(in_win),
            "rate_hz": len(in_win) / (a.t1 - a.t0),
            "stamp_min": min(stamps, default=None),
            "stamp_max": max(stamps, default=None),
        }
    with open(a.out, "w") as f:
        json.dump(out, f, indent=1)
    node.destroy_node()
    rclpy.try_shutdown()


if __name__ == "__main__":
    main()
