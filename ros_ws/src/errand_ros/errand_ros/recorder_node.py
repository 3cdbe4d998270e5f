"""recorder_node: record graph topics into a rosbag2-compatible MCAP bag."""

from __future__ import annotations

import importlib

import time

import rclpy.qos as qos
from rclpy.clock import Clock, ClockType
from rclpy.node import Node
from std_msgs.msg import Empty

from errand.bags import BagWriter, qos_yaml
from errand_ros.params import Param, ParameterError, declare, spin_node

#: The graph's topics and types, subscribed at start (before their publishers exist).
GRAPH_TOPICS = {
    "/clock": "rosgraph_msgs/msg/Clock",
    "/map": "nav_msgs/msg/OccupancyGrid",
    "/office": "errand_interfaces/msg/OfficeMap",
    "/scan": "sensor_msgs/msg/LaserScan",
    "/depth/scan": "sensor_msgs/msg/LaserScan",
    "/odom": "nav_msgs/msg/Odometry",
    "/tf": "tf2_msgs/msg/TFMessage",
    "/tf_static": "tf2_msgs/msg/TFMessage",
    "/ground_truth/entities": "errand_interfaces/msg/EntityStates",
    "/robot/command": "errand_interfaces/msg/RobotCommand",
    "/robot/events": "errand_interfaces/msg/RobotEvent",
    "/observations": "errand_interfaces/msg/EntityObservations",
    "/beliefs": "errand_interfaces/msg/BeliefArray",
    "/beliefs/smoothed": "errand_interfaces/msg/BeliefArray",
    "/tasks": "errand_interfaces/msg/TaskQueue",
    "/policy/decision": "errand_interfaces/msg/PolicyDecision",
}
LATCHED = {"/map", "/office", "/tf_static", "/tasks"}
BEST_EFFORT = {"/clock", "/scan", "/depth/scan", "/odom"}
IGNORED = {"/rosout", "/parameter_events"}

PARAMS = [
    Param("bag", "", "bag directory to create (must not exist, or be empty)"),
    Param(
        "topics",
        ["graph"],
        "topics to record: 'graph' = the errand graph's, 'all' = every topic "
        "discovered, or a list of names",
        read_only=True,
    ),
    Param(
        "discovery_period_s",
        0.5,
        "wall seconds between looks for new topics ('all' mode)",
        (0.05, 60.0),
    ),
    Param("chunk_size_kib", 64, "MCAP chunk size, KiB (what a crash can lose)", (1, 65536)),
    Param(
        "ready_when_matched",
        "",
        "comma-separated topics: once each has a matched publisher (or after 30 wall s), publish "
        "/recorder/ready (latched) so a sim started with wait_for_topic can begin",
    ),
    Param(
        "queue_depth",
        2000,
        "subscription history depth (messages buffered per topic)",
        (1, 1_000_000),
    ),
]


def graph_qos(topic: str, depth: int) -> qos.QoSProfile:
    """The QoS to subscribe to a graph topic with: best effort for the sensor streams, transient
    local (depth 1) for the latched ones, reliable otherwise."""
    latched = topic in LATCHED
    return qos.QoSProfile(
        depth=1 if latched else depth,
        reliability=qos.ReliabilityPolicy.BEST_EFFORT
        if topic in BEST_EFFORT
        else qos.ReliabilityPolicy.RELIABLE,
        durability=qos.DurabilityPolicy.TRANSIENT_LOCAL
        if latched
        else qos.DurabilityPolicy.VOLATILE,
    )


def message_class(type_name: str):
    pkg, _, name = type_name.split("/")
    return getattr(importlib.import_module(f"{pkg}.msg"), name)


class RecorderNode(Node):
    """Subscribes raw (serialized) to the chosen topics and writes every message to the bag with
    log_time = receive time on the node clock (sim time) and publish_time = the source timestamp.

    ROS Parameters: see ``PARAMS``.
    Subscribers: the recorded topics, raw. The bag is finalised (footer, metadata.yaml) when the
    node is destroyed: on SIGINT or SIGTERM.
    """

    def __init__(self, **kwargs):
        super().__init__("recorder", **kwargs)
        p = declare(self, PARAMS)
        if not p["bag"]:
            raise ParameterError("parameter 'bag' is empty: name the bag directory to create")
        self._p = p
        try:
            self.writer = BagWriter(p["bag"], chunk_size=p["chunk_size_kib"] * 1024)
        except (FileExistsError, OSError) as exc:
            raise ParameterError(f"parameter 'bag': {exc}") from None
        self.received = {}
        self._subs = {}
        topics = list(p["topics"])
        self._discover = topics == ["all"]
        wanted = (
            GRAPH_TOPICS
            if topics in (["graph"], ["all"])
            else {t: GRAPH_TOPICS.get(t) for t in topics}
        )
        for name, type_name in wanted.items():
            if type_name is not None:
                self._subscribe(name, type_name)
        self._pending = {t for t, ty in wanted.items() if ty is None}  # types learnt on discovery
        if self._discover or self._pending:
            self.create_timer(
                p["discovery_period_s"], self._look, clock=Clock(clock_type=ClockType.STEADY_TIME)
            )
        self._ready_topics = [t for t in p["ready_when_matched"].split(",") if t]
        if self._ready_topics:
            latched = qos.QoSProfile(
                depth=1,
                reliability=qos.ReliabilityPolicy.RELIABLE,
                durability=qos.DurabilityPolicy.TRANSIENT_LOCAL,
            )
            self._pub_ready = self.create_publisher(Empty, "/recorder/ready", latched)
            self._ready_since = time.monotonic()
            self._ready_timer = self.create_timer(
                0.05, self._check_ready, clock=Clock(clock_type=ClockType.STEADY_TIME)
            )
        self.get_logger().info(f"recording {len(self._subs)} topics into {self.writer.dir}")

    def _check_ready(self):
        """Every producer the run will have is matched: nothing it sends from now on is missed."""
        missing = [
            t
            for t in self._ready_topics
            if t not in self._subs or self._subs[t].get_publisher_count() < 1
        ]
        waited = time.monotonic() - self._ready_since
        if missing and waited < 30.0:
            return
        if missing:
            self.get_logger().warn(f"no publisher matched on {missing} after 30 s; ready anyway")
        self._pub_ready.publish(Empty())
        self._ready_timer.cancel()
        self.get_logger().info(
            f"ready: {len(self._ready_topics)} topics matched in {waited:.2f} s"
        )

    def _subscribe(self, name: str, type_name: str):
        if name in self._subs or name in IGNORED:
            return
        try:
            cls = message_class(type_name)
        except (ImportError, AttributeError, ValueError):
            self.get_logger().warn(
                f"cannot record {name}: type {type_name} is not importable here"
            )
            return
        profile = graph_qos(name, self._p["queue_depth"])
        latched = profile.durability == qos.DurabilityPolicy.TRANSIENT_LOCAL
        offered = qos_yaml(
            "best_effort" if name in BEST_EFFORT else "reliable",
            "transient_local" if latched else "volatile",
            1 if latched else 10,
        )
        self.writer.add_topic(name, type_name, offered)
        self.received[name] = 0
        self._subs[name] = self.create_subscription(
            cls,
            name,
            lambda data, info, n=name: self._on_message(n, data, info),
            profile,
            raw=True,
        )

    def _look(self):
        for name, types in self.get_topic_names_and_types():
            if name in self._subs or not types:
                continue
            if self._discover or name in self._pending:
                self._subscribe(name, types[0])
                self._pending.discard(name)

    def _on_message(self, topic: str, data: bytes, info: dict):
        now = self.get_clock().now().nanoseconds
        self.writer.write(topic, data, now, info.get("source_timestamp", now))
        self.received[topic] += 1

    def destroy_node(self):
        path = self.writer.close()
        counts = {t: n for t, n in self.received.items() if n}
        self.get_logger().info(f"bag {path} closed: {sum(counts.values())} messages {counts}")
        return super().destroy_node()


def main(args=None):
    raise SystemExit(spin_node(RecorderNode, args))


if __name__ == "__main__":
    main()
