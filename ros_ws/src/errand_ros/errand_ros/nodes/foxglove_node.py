"""foxglove_node: the graph live in Foxglove, over the Foxglove WebSocket protocol (foxglove-sdk).

Every graph topic (errand_ros.graph.TOPICS) is advertised as a channel with its ROS type as a
``ros2msg`` schema (the full definition a rosbag2 MCAP holds) and ``cdr`` messages: the bytes
rclpy receives, unchanged, with the message's receive time on the sim clock as its log time. The
server sends a message only to clients subscribed when it is logged, so a latched topic's last
message (/map, /office, /tf_static, /robot/state, /tasks) is sent again, at the time of the
subscribe, when a client subscribes to it, as a transient-local reader would get it (every
subscribed client gets it again: the SDK sends to a channel's subscribers, not to one client).
/diagnostics, latched but one writer per node, is not re-sent: each node reports every second.
A Foxglove app connects to ``ws://HOST:PORT`` and draws the markers, scans, map and tf as it
does from a bag.
"""

from __future__ import annotations

import threading

import foxglove
from rclpy.node import Node

from errand.bags.schema import full_definition
from errand_ros import graph
from errand_ros.health import node_reports
from errand_ros.nodes.latched_listener import Latched
from errand_ros.params.descriptors import ParameterError, declare
from errand_ros.params.foxglove_params import PARAMS, config_from
from errand_ros.runtime import spin_node


#: The latched topics whose last message a new subscriber gets again (one writer each).
RESENT = frozenset(n for n, t in graph.TOPICS.items() if t.latched and n != "/diagnostics")


class FoxgloveNode(Node):
    """Serves every graph topic to Foxglove clients.

    ROS Parameters: see ``PARAMS``, read once into ``config`` (FoxgloveNodeConfig).
    Subscribers: every topic of ``graph.TOPICS``, raw (serialized), with the QoS its publisher
    offers. Publishers: /diagnostics (node_reports).
    """

    def __init__(self, **kwargs):
        super().__init__("foxglove", **kwargs)
        self.config = c = config_from(declare(self, PARAMS))
        self.fox = foxglove.Context()
        self.last: dict[str, bytes] = {}  # a latched topic's last message
        # the rclpy thread stores and logs, the server's thread re-sends: one at a time, so a
        # re-sent message is never older than one logged after it
        self.lock = threading.Lock()
        try:
            self.server = foxglove.start_server(
                name="errand", host=c.host, port=c.port, context=self.fox,
                message_backlog_size=c.message_backlog_size, server_listener=Latched(self._resend),
            )  # fmt: skip
        except RuntimeError as exc:  # the port is taken, the host cannot be bound
            which = "port" if "in use" in str(exc) else "host"
            raise ParameterError(f"parameter '{which}' = {getattr(c, which)}: {exc}") from None
        self.counts = dict.fromkeys(graph.TOPICS, 0)
        self.channels = {}
        for name, topic in graph.TOPICS.items():
            schema = foxglove.Schema(name=topic.type, encoding="ros2msg",
                                     data=full_definition(topic.type).encode())  # fmt: skip
            self.channels[name] = foxglove.Channel(
                name, schema=schema, message_encoding="cdr", context=self.fox
            )
            self.create_subscription(topic.msg_class, name, lambda data, n=name: self._on(n, data),
                                     graph.subscription_qos(name), raw=True)  # fmt: skip
        self.health = node_reports.foxglove(self)
        self.get_logger().info(
            f"serving {len(self.channels)} topics to Foxglove on ws://{c.host}:{self.server.port}"
        )

    def _on(self, name: str, data: bytes) -> None:
        with self.lock:
            if name in RESENT:
                self.last[name] = data
            self.channels[name].log(data, log_time=self.get_clock().now().nanoseconds)
        self.counts[name] += 1

    def _resend(self, topic: str) -> None:
        with self.lock:
            if (data := self.last.get(topic)) is not None:
                self.channels[topic].log(data, log_time=self.get_clock().now().nanoseconds)

    def destroy_node(self):
        self.server.stop()
        self.get_logger().info(f"served {sum(self.counts.values())} messages")
        return super().destroy_node()


def main(args=None):
    raise SystemExit(spin_node(FoxgloveNode, args))


if __name__ == "__main__":
    main()
