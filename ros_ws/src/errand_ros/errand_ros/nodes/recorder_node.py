"""recorder_node: record graph topics into a rosbag2-compatible MCAP bag."""

from __future__ import annotations

import time

from rclpy.clock import Clock, ClockType
from rclpy.node import Node
from std_msgs.msg import Empty

from errand.bags import BagWriter, LossCounter, qos_yaml
from errand_ros import graph
from errand_ros.health import node_reports
from errand_ros.params.descriptors import ParameterError, declare
from errand_ros.params.recorder_params import PARAMS, config_from
from errand_ros.runtime import drain_until_quiet, spin_node


class RecorderNode(Node):
    """Subscribes raw (serialized) to the chosen topics and writes every message to the bag with
    log_time = receive time on the node clock (sim time) and publish_time = the source timestamp.
    Messages that never reached it (gaps in each publisher's sequence numbers) are counted per
    topic, logged, and written into metadata.yaml, where ``errand bag info`` reports them. A bag
    that cannot be written (a full disk) stops the recording, not the node: ``stopped`` says why,
    its /diagnostics report is ERROR, and the graph goes on.

    ROS Parameters: see ``PARAMS``, read once into ``config`` (RecorderNodeConfig).
    Subscribers: the recorded topics, raw. The bag is finalised (footer, metadata.yaml) when the
    node is destroyed: on SIGINT or SIGTERM.
    """

    def __init__(self, **kwargs):
        super().__init__("recorder", **kwargs)
        self.config = c = config_from(declare(self, PARAMS))
        try:
            self.writer = BagWriter(c.bag, chunk_size=c.chunk_size_kib * 1024)
        except (FileExistsError, OSError) as exc:
            raise ParameterError(f"parameter 'bag': {exc}") from None
        self.received = {}
        self.stopped = ""  # why the recording stopped ("" while it records)
        self.loss = LossCounter()
        self._subs = {}
        topics = list(c.topics)
        self._discover = topics == ["all"]
        known = {name: t.type for name, t in graph.TOPICS.items()}
        if topics in (["graph"], ["all"]):  # 'all' also finds /diagnostics on discovery
            wanted = {name: known[name] for name in graph.RECORDED}
        else:
            wanted = {t: known.get(t) for t in topics}
        for name, type_name in wanted.items():
            if type_name is not None:
                self._subscribe(name, type_name)
        self._pending = {t for t, ty in wanted.items() if ty is None}  # types learnt on discovery
        # New topics ('all' mode) and topics with several publishers (whose loss is not counted).
        self.create_timer(
            c.discovery_period_s, self._look, clock=Clock(clock_type=ClockType.STEADY_TIME)
        )
        self._ready_topics = c.ready_topics
        if self._ready_topics:
            self._pub_ready = self.create_publisher(Empty, "/recorder/ready", graph.LATCHED)
            self._ready_since = time.monotonic()
            self._ready_timer = self.create_timer(
                0.05, self._check_ready, clock=Clock(clock_type=ClockType.STEADY_TIME)
            )
        self.health = node_reports.recorder(self)
        self.get_logger().info(f"recording {len(self._subs)} topics into {self.writer.dir}")

    def _check_ready(self):
        """Every producer the run will have is matched: nothing it sends from now on is missed."""
        missing = []  # none once the recording stopped: the graph goes on without it
        if not self.stopped:
            subs = self._subs
            missing = [t for t in self._ready_topics
                       if t not in subs or subs[t].get_publisher_count() < 1]  # fmt: skip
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
        if name in self._subs or name in graph.IGNORED or self.stopped:
            return
        try:
            cls = graph.message_class(type_name)
        except (ImportError, AttributeError, ValueError):
            self.get_logger().warn(
                f"cannot record {name}: type {type_name} is not importable here"
            )
            return
        callback = lambda data, info, n=name: self._on_message(n, data, info)  # noqa: E731
        if name in graph.TOPICS:
            offered = graph.offered_qos_yaml(name)
            sub = graph.subscribe(self, name, callback, self.config.queue_depth, raw=True,
                                  record=True)  # fmt: skip
        else:  # discovered: reliable, volatile
            offered = qos_yaml()
            sub = self.create_subscription(cls, name, callback, 1000, raw=True)
        try:
            self.writer.add_topic(name, type_name, offered)  # may write a chunk
        except OSError as exc:
            self._stop(exc)
            return
        self.received[name] = 0
        self._subs[name] = sub

    def _look(self):
        if self.stopped:
            return
        for name, types in self.get_topic_names_and_types():
            if name in self._subs:
                if self.count_publishers(name) > 1:
                    self.loss.shared(name)
                continue
            if types and (self._discover or name in self._pending):
                self._subscribe(name, types[0])
                self._pending.discard(name)

    def _on_message(self, topic: str, data: bytes, info: dict):
        if self.stopped:
            return
        now = self.get_clock().now().nanoseconds
        try:
            self.writer.write(topic, data, now, info.get("source_timestamp", now))
        except OSError as exc:
            self._stop(exc)
            return
        self.received[topic] += 1
        self.loss.received(topic, info.get("publication_sequence_number"))

    def _stop(self, exc: OSError) -> None:
        """The bag cannot be written: stop recording, keep the node (and the graph) running."""
        n = sum(self.received.values())
        self.stopped = f"cannot write the bag: {exc.strerror or exc}"
        for sub in self._subs.values():
            self.destroy_subscription(sub)
        self.writer.abandon()
        self.get_logger().error(
            f"{self.stopped}; recording stopped after {n} messages, the graph goes on ('errand "
            f"bag recover {self.writer.dir}' keeps every complete message)"
        )

    def drain(self, executor, quiet_s: float = 0.3, limit_s: float = 8.0) -> None:
        """After the stop signal: record what is still queued (a recorder that fell behind has a
        backlog), until nothing arrives for ``quiet_s`` or ``limit_s`` wall seconds pass."""
        drain_until_quiet(executor, lambda: sum(self.received.values()), quiet_s, limit_s)

    def destroy_node(self):
        lost = self.loss.lost()
        if not self.stopped:
            try:
                self.writer.close(lost)
            except OSError as exc:  # the footer or metadata.yaml did not fit
                self._stop(exc)
        if self.stopped:
            self.get_logger().error(f"bag {self.writer.dir} not finished: {self.stopped}")
            return super().destroy_node()
        path = self.writer.dir
        counts = {t: n for t, n in self.received.items() if n}
        self.get_logger().info(f"bag {path} closed: {sum(counts.values())} messages {counts}")
        early = self.loss.before_first()
        if early:
            self.get_logger().info(f"sent before the recorder was matched: {early}")
        missing = {t: n for t, n in lost.items() if n}
        if missing:
            self.get_logger().warn(f"messages lost before reaching the recorder: {missing}")
        return super().destroy_node()


def main(args=None):
    raise SystemExit(spin_node(RecorderNode, args))


if __name__ == "__main__":
    main()
