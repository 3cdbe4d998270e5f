"""player_node: replay a bag with its recorded timing; /clock is made from the bag's log times."""

from __future__ import annotations

import json
import time

import numpy as np
from rclpy.clock import Clock, ClockType
from rclpy.node import Node
from rosgraph_msgs.msg import Clock as ClockMsg

from errand.bags import bag_info, iter_messages
from errand_ros import graph
from errand_ros.convert.stamps_frames import to_time
from errand_ros.graph import message_class, qos_from_yaml
from errand_ros.health import node_reports
from errand_ros.params.descriptors import ParameterError, declare
from errand_ros.params.player_params import PARAMS, config_from
from errand_ros.runtime import spin_node


class PlayerNode(Node):
    """Publishes a bag's messages (serialized, as recorded) at their recorded log times scaled by
    ``rate``, with each topic's recorded QoS. It is the clock: run it without use_sim_time; it
    publishes /clock from the bag's log times (``clock_rate_hz``), or plays the bag's own.

    ROS Parameters: see ``PARAMS``, read once into ``config`` (PlayerNodeConfig).
    Publishers: every played topic, /diagnostics.
    """

    def __init__(self, **kwargs):
        super().__init__("player", **kwargs)
        self.config = c = config_from(declare(self, PARAMS))
        info = bag_info(c.bag)
        if not info.topics or any(
            "does not exist" in x or "is not a bag" in x for x in info.problems
        ):
            raise ParameterError(
                f"parameter 'bag': {'; '.join(info.problems) or 'the bag is empty'}"
            )
        for problem in info.problems:
            self.get_logger().warn(problem)
        self.info = info
        wanted = set(info.topics) if list(c.topics) == ["all"] else set(c.topics)
        unknown = wanted - set(info.topics)
        if unknown:
            raise ParameterError(
                f"parameter 'topics': {sorted(unknown)} not in the bag "
                f"(it has {sorted(info.topics)})"
            )
        self._make_clock = c.clock_rate_hz > 0
        if self._make_clock:
            wanted.discard("/clock")  # made anew, not played
            self._clock_pub = self.create_publisher(ClockMsg, "/clock", graph.CLOCK)
            self._clock_period_ns = int(1e9 / c.clock_rate_hz)
        self._clock_ns = -1
        self.topics = wanted
        self._waiting = [t for t in c.wait_for_topics if t]
        self._pubs = {}
        for name in sorted(wanted):
            t = info.topics[name]
            self._pubs[name] = self.create_publisher(
                message_class(t.type), name, qos_from_yaml(t.offered_qos_profiles)
            )
        # A live node's input that the bag does not hold has nothing to wait for.
        self._waiting = [t for t in self._waiting if t in self._pubs]
        self._wait_since = time.monotonic()
        self.published = {n: 0 for n in wanted}
        self.errors_ms: list[float] = []
        self._start_loop()
        self.create_timer(0.001, self._tick, clock=Clock(clock_type=ClockType.STEADY_TIME))
        self.health = node_reports.player(self)
        self.get_logger().info(
            f"playing {len(wanted)} topics of {info.path} "
            f"({info.duration_s:.1f} s recorded) at rate {c.rate}"
        )

    def _start_loop(self):
        offset = int(self.config.start_offset_s * 1e9)
        self._it = iter_messages(
            self.info.path, self.topics, start_ns=(self.info.start_ns + offset) if offset else None
        )
        self._next = next(self._it, None)
        self._clock_ns = -1  # a loop starts the recorded time again
        self._t0_bag = self._next[3] if self._next else 0
        self._t0_wall = time.monotonic() + 0.5  # give subscribers a moment to match

    def _ready(self) -> bool:
        """Every topic of ``wait_for_topics`` has a subscriber (or 30 wall s have passed)."""
        missing = [t for t in self._waiting if self._pubs[t].get_subscription_count() < 1]
        if missing and time.monotonic() - self._wait_since < 30.0:
            return False
        if missing:
            self.get_logger().warn(f"no subscriber on {missing} after 30 s; playing anyway")
        self._waiting = []
        self._t0_wall = time.monotonic() + 0.5
        return True

    def _clock_to(self, bag_ns: int) -> None:
        if self._make_clock and bag_ns > self._clock_ns:
            self._clock_ns = bag_ns
            self._clock_pub.publish(ClockMsg(clock=to_time(bag_ns * 1e-9)))

    def _tick(self):
        if self._waiting and not self._ready():
            return
        now = time.monotonic()
        rate = self.config.rate
        if self._make_clock and now > self._t0_wall:  # the recorded time between messages
            bag_now = self._t0_bag + int((now - self._t0_wall) * rate * 1e9)
            if self._next is not None:  # never ahead of the next message still to go out
                bag_now = min(bag_now, self._next[3])
            if bag_now - self._clock_ns >= self._clock_period_ns:
                self._clock_to(bag_now)
        while self._next is not None:
            topic, _, data, log_ns, _ = self._next
            due = self._t0_wall + (log_ns - self._t0_bag) * 1e-9 / rate
            if due > now:
                return
            self._clock_to(log_ns)
            self._pubs[topic].publish(data)
            self.errors_ms.append((time.monotonic() - due) * 1e3)
            self.published[topic] += 1
            self._next = next(self._it, None)
        if self.config.loop:
            self._start_loop()
            return
        self.get_logger().info(f"played {sum(self.published.values())} messages {self.published}")
        self._write_stats()
        raise SystemExit(0)

    def _write_stats(self):
        if not self.config.stats_file:
            return
        e = np.array(self.errors_ms) if self.errors_ms else np.zeros(1)
        stats = {
            "messages": int(len(self.errors_ms)),
            "rate": self.config.rate,
            "timing_error_ms": {
                "mean": float(e.mean()),
                "median": float(np.median(e)),
                "p95": float(np.percentile(e, 95)),
                "p99": float(np.percentile(e, 99)),
                "max": float(e.max()),
            },
            "published": self.published,
        }
        with open(self.config.stats_file, "w") as f:
            json.dump(stats, f, indent=1)


def main(args=None):
    raise SystemExit(spin_node(PlayerNode, args))


if __name__ == "__main__":
    main()
