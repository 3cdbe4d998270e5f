"""The errand graph in one table: every topic with its message type, the QoS its publisher offers
and how the Rerun bridge logs it.

Every node creates its publishers and subscriptions from here (``publisher``, ``subscribe``); the
recorder subscribes to the table and writes each topic's offered QoS into the bag; the player
re-creates a recorded topic's QoS from the bag; the Rerun bridge and ``errand rerun`` log the
topics whose ``rerun`` names a :class:`~errand_ros.rerun_bridge.topic_logger.RerunLogger` method.

QoS (REP-2003): a sensor stream's publisher offers reliable, volatile, keep last 10
(``SENSOR_DRIVER``: the "SystemDefaultsQoS (reliable, volatile)" the REP names, stated in full
because Fast DDS resolves the system default to transient local) and its consumers read it best
effort (``qos_profile_sensor_data``); a recorder reads it reliable, so a bag holds every scan even
across a lossy link (decision 102). Maps and the office description are latched (reliable,
transient local, depth 1: ``LATCHED``, defined here only, ``/tasks`` the same with depth 10),
``/clock`` reliable depth 1 (a reliable writer serves rclpy's best-effort time source, rclcpp's
``ClockQoS``, and a default reliable subscription alike; a lagging reader gets the newest time, not
a backlog), everything else reliable. ``/clock`` is not recorded: the player makes it anew from
the bag's log times (``ros2 bag play --clock``), decision 55.
"""

from __future__ import annotations

import importlib
import time
from dataclasses import dataclass

import rclpy.qos as qos
import yaml

from errand.bags import qos_yaml
from errand_ros.params.descriptors import Param, declare
from errand_ros.runtime import CountingPublisher, counted

#: Wall seconds a recorded topic's first message waits at most for the recorder (``publisher``).
AWAIT_S = 5.0


def latched(depth: int = 1) -> qos.QoSProfile:
    """Reliable, transient local: a late joiner gets the last ``depth`` messages."""
    return qos.QoSProfile(
        depth=depth,
        reliability=qos.ReliabilityPolicy.RELIABLE,
        durability=qos.DurabilityPolicy.TRANSIENT_LOCAL,
    )


LATCHED = latched(1)
CLOCK = qos.QoSProfile(depth=1, reliability=qos.ReliabilityPolicy.RELIABLE)


def reliable(depth: int) -> qos.QoSProfile:
    return qos.QoSProfile(depth=depth, reliability=qos.ReliabilityPolicy.RELIABLE)


#: The task services' QoS (/tasks/add, /tasks/cancel), both ends: reliable, and deep enough that a
#: burst of requests from many clients is queued, not overwritten before the queue reads it, and
#: no answer is overwritten before its client has it (rclpy's default service depth is 10: 1,000
#: requests from 20 clients within a second lost 952 with it, none with this).
SERVICE = reliable(1000)

#: What a sensor stream's publisher offers (REP-2003) and what its consumers ask for.
SENSOR_DRIVER = reliable(10)
SENSOR_READER = qos.qos_profile_sensor_data


@dataclass(frozen=True)
class Topic:
    """A graph topic: ``type`` as ``pkg/msg/Type``, ``qos`` what its publisher offers, ``rerun``
    the RerunLogger method that logs it ("" = not logged), ``sensor`` whether it is raw sensor
    data (REP-2003: its consumers read it best effort)."""

    name: str
    type: str
    qos: qos.QoSProfile
    rerun: str = ""
    sensor: bool = False

    @property
    def latched(self) -> bool:
        return self.qos.durability == qos.DurabilityPolicy.TRANSIENT_LOCAL

    @property
    def best_effort(self) -> bool:
        return self.qos.reliability == qos.ReliabilityPolicy.BEST_EFFORT

    @property
    def msg_class(self):
        return message_class(self.type)


#: The robot's command action (errand_interfaces/action/Command) and the task queue's delivery
#: action (errand_interfaces/action/Deliver).
COMMAND_ACTION = "/robot/command"
DELIVER_ACTION = "/tasks/deliver"

TOPICS: dict[str, Topic] = {
    t.name: t
    for t in (
        Topic("/clock", "rosgraph_msgs/msg/Clock", CLOCK),
        Topic("/map", "nav_msgs/msg/OccupancyGrid", LATCHED, "map"),
        Topic("/office", "errand_interfaces/msg/OfficeMap", LATCHED, "office"),
        Topic("/scan", "sensor_msgs/msg/LaserScan", SENSOR_DRIVER, "scan", sensor=True),
        Topic("/depth/scan", "sensor_msgs/msg/LaserScan", SENSOR_DRIVER, sensor=True),
        Topic("/odom", "nav_msgs/msg/Odometry", SENSOR_DRIVER, "odom", sensor=True),
        Topic("/tf", "tf2_msgs/msg/TFMessage", reliable(100)),
        Topic("/tf_static", "tf2_msgs/msg/TFMessage", LATCHED),
        Topic(
            "/ground_truth/entities", "errand_interfaces/msg/EntityStates", reliable(10), "truth"
        ),
        # A robot without a labelled depth scan: a detector's output in the camera frame
        # (docs/robot.md); the observation node turns it into /observations.
        Topic(
            "/detections",
            "errand_interfaces/msg/LabelledDetectionArray",
            SENSOR_DRIVER,
            sensor=True,
        ),
        # The robot's command action (errand_interfaces/action/Command, served by the robot,
        # sent by the policy): its goals and results are service calls, which no bag holds; its
        # feedback is a topic, recorded (rcl_action's feedback QoS: reliable, depth 10). The
        # outcome of every goal is on /robot/events.
        Topic(
            f"{COMMAND_ACTION}/_action/feedback",
            "errand_interfaces/action/Command_FeedbackMessage",
            reliable(10),
        ),
        Topic("/robot/events", "errand_interfaces/msg/RobotEvent", reliable(100), "event"),
        # The running command's planned path (Nav2's /plan), on every (re)plan; empty when the
        # robot stands. Latched: a late viewer gets the path the robot follows now.
        Topic("/plan", "nav_msgs/msg/Path", latched(10)),
        # What the robot holds and does (its one owner is the simulator): latched, depth 1, so
        # that a (re)starting node gets the robot as it is now, not a backlog of what it was.
        Topic("/robot/state", "errand_interfaces/msg/RobotState", LATCHED),
        Topic(
            "/observations",
            "errand_interfaces/msg/EntityObservations",
            reliable(10),
            "observations",
        ),
        Topic("/beliefs", "errand_interfaces/msg/BeliefArray", reliable(10), "beliefs"),
        Topic("/beliefs/smoothed", "errand_interfaces/msg/BeliefArray", reliable(10)),
        # The beliefs as RViz2 and Foxglove draw them (convert/marker_msgs.py).
        Topic("/beliefs/markers", "visualization_msgs/msg/MarkerArray", reliable(5)),
        # A state that changes: deep enough that two changes in a row both reach a recorder.
        Topic("/tasks", "errand_interfaces/msg/TaskQueue", latched(10), "tasks"),
        Topic(
            "/policy/decision", "errand_interfaces/msg/PolicyDecision", reliable(10), "decision"
        ),
        # The decision's choice and runner-up as markers (convert/marker_msgs.py).
        Topic("/policy/markers", "visualization_msgs/msg/MarkerArray", reliable(10)),
        # Every node's health (health/diagnostics.py), once per wall second; latched, so that a
        # late reader gets each node's last report at once.
        Topic("/diagnostics", "diagnostic_msgs/msg/DiagnosticArray", LATCHED),
    )
}

#: What a 'graph' recording holds: the robot's data, not /diagnostics (the processes' state, on
#: the wall clock) nor /clock (the player makes it from the bag's log times); record either by
#: name or with 'all'.
RECORDED = tuple(name for name in TOPICS if name not in ("/diagnostics", "/clock"))

#: Topics of every ROS graph that are no errand data.
IGNORED = frozenset({"/rosout", "/parameter_events"})


def message_class(type_name: str):
    """The Python class of ``pkg/msg/Type`` (or ``pkg/action/Type_FeedbackMessage``)."""
    pkg, kind, name = type_name.split("/")
    module = importlib.import_module(f"{pkg}.{kind}")
    if kind == "action" and "_" in name:  # Command_FeedbackMessage: Command.Impl.FeedbackMessage
        action, _, part = name.partition("_")
        return getattr(getattr(module, action).Impl, part)
    return getattr(module, name)


#: A node's parameter (declared by :func:`publisher`); run.sh names the recorder when it records.
AWAIT_SUBSCRIBER = Param(
    "await_subscriber",
    "",
    "a node whose subscription each recorded, non-latched topic waits for (at most "
    f"{AWAIT_S:g} wall s) before its first message: run.sh names the recorder when it records",
)


def publisher(node, name: str) -> CountingPublisher:
    """A counting publisher of graph topic ``name`` with the table's type and QoS.

    With the node's ``await_subscriber`` set, a recorded topic's first message waits until that
    node's subscription, and every other the graph lists, is matched: the recorder declares
    itself ready once it has matched each producer, but DDS discovery is two-sided, and a writer
    that has not yet matched the recorder's reader sends its first message past it (seen once
    in a loaded CI run: 599 of 600 /observations recorded). Latched topics need no wait (a late
    reader gets their history)."""
    t = TOPICS[name]
    if not node.has_parameter(AWAIT_SUBSCRIBER.name):
        declare(node, [AWAIT_SUBSCRIBER])
    who = node.get_parameter(AWAIT_SUBSCRIBER.name).value
    if not who or t.latched or name not in RECORDED:
        return counted(node, t.msg_class, name, t.qos)
    pub = [None]
    hold = lambda: _until_matched(node, pub[0], name, who)  # noqa: E731
    pub[0] = counted(node, t.msg_class, name, t.qos, before_first=hold)
    return pub[0]


def _until_matched(node, pub, topic: str, who: str) -> None:
    """Wait until ``who`` subscribes to ``topic`` and ``pub`` has matched every subscription the
    graph lists (graph queries only: nothing needs to spin meanwhile), ``AWAIT_S`` at most."""
    start, limit_s = time.monotonic(), AWAIT_S
    while not heard_by(node, pub, topic, {who}):
        if time.monotonic() - start > limit_s:
            matched = pub.get_subscription_count()
            subs = node.get_subscriptions_info_by_topic(topic)
            node.get_logger().warn(
                f"{topic}: the first message goes out before {who}'s subscription is matched "
                f"({matched} of {len(subs)} subscriptions matched after {limit_s:g} s)"
            )
            return
        time.sleep(0.005)


def heard_by(node, pub, topic: str, who) -> bool:
    """Whether a message ``pub`` sends now on ``topic`` reaches a node named in ``who``: one of
    them subscribes, and ``pub`` has matched every subscription the graph lists (a graph query;
    DDS sends a volatile message to matched readers only)."""
    subs = node.get_subscriptions_info_by_topic(topic)
    return any(s.node_name in who for s in subs) and pub.get_subscription_count() >= len(subs)


class ServerWait:
    """``ServerWait(node, client, warning)()``: whether the action server of ``client`` (an
    rclpy ActionClient) is there; when it has not been for ``AWAIT_S`` wall s, logs
    ``warning()`` once (and waits on without warning again until it was there)."""

    def __init__(self, node, client, warning):
        self.node, self.client, self.warning = node, client, warning
        self._since = None  # wall time the server was first missed

    def __call__(self) -> bool:
        if self.client.server_is_ready():
            self._since = None
            return True
        now = time.monotonic()
        if self._since is None:
            self._since = now
        elif now - self._since > AWAIT_S:
            self._since = float("inf")  # warned
            self.node.get_logger().warning(self.warning())
        return False


def subscribe(node, name: str, callback, depth: int | None = None, raw: bool = False,
              record: bool = False):  # fmt: skip
    """A subscription to graph topic ``name`` that matches its publisher (``subscription_qos``)."""
    t = TOPICS[name]
    return node.create_subscription(
        t.msg_class, name, callback, subscription_qos(name, depth, record), raw=raw
    )


def subscription_qos(name: str, depth: int | None = None, record: bool = False) -> qos.QoSProfile:
    """The QoS to subscribe to graph topic ``name`` with: its publisher's reliability and
    durability; ``depth`` messages (``None`` = the publisher's depth, 0 = keep all, for a recorder
    that must not drop what it falls behind on; a latched topic never deeper than its
    publisher's, except keep all). A sensor stream's consumer reads it best effort (REP-2003);
    a recorder (``record``) reads it reliable, whatever its depth."""
    t = TOPICS[name]
    if t.sensor and not record:
        return qos.QoSProfile(
            depth=SENSOR_READER.depth if depth is None else depth,
            reliability=SENSOR_READER.reliability,
            durability=SENSOR_READER.durability,
        )
    if t.latched and depth != 0:
        return latched(t.qos.depth if depth is None else min(depth, t.qos.depth))
    if depth == 0:
        return qos.QoSProfile(
            history=qos.HistoryPolicy.KEEP_ALL,
            depth=1,
            reliability=t.qos.reliability,
            durability=t.qos.durability,
        )
    return qos.QoSProfile(
        depth=t.qos.depth if depth is None else depth,
        reliability=t.qos.reliability,
        durability=t.qos.durability,
    )


def offered_qos_yaml(name: str) -> str:
    """Graph topic ``name``'s offered QoS as rosbag2 writes it into a bag."""
    t = TOPICS[name]
    return qos_yaml(
        "best_effort" if t.best_effort else "reliable",
        "transient_local" if t.latched else "volatile",
        t.qos.depth,
    )


def qos_from_yaml(text: str) -> qos.QoSProfile:
    """The first offered profile of a recorded topic, as a QoSProfile (defaults where missing)."""
    try:
        prof = (yaml.safe_load(text) or [{}])[0]
    except Exception:  # noqa: BLE001 - a bag from elsewhere: fall back to the defaults
        prof = {}
    rel = str(prof.get("reliability", "reliable")).lower()
    dur = str(prof.get("durability", "volatile")).lower()
    return qos.QoSProfile(
        depth=max(1, int(prof.get("depth", 10) or 10)),
        reliability=(
            qos.ReliabilityPolicy.BEST_EFFORT
            if rel in ("best_effort", "2")
            else qos.ReliabilityPolicy.RELIABLE
        ),
        durability=(
            qos.DurabilityPolicy.TRANSIENT_LOCAL
            if dur in ("transient_local", "1")
            else qos.DurabilityPolicy.VOLATILE
        ),
    )
