"""player_node: replay a bag with its recorded timing; /clock comes from the bag."""

from __future__ import annotations

import json
import time

import numpy as np
from rclpy.clock import Clock, ClockType
from rclpy.node import Node

from errand.bags import bag_info, iter_messages
from errand_ros import health_reports
from errand_ros.graph import message_class, qos_from_yaml
from errand_ros.params import Param, ParameterError, declare
from errand_ros.runtime import spin_node

PARAMS = [
    Param("bag", "", "bag directory (or .mcap file) to play"),
    Param("rate", 1.0, "playback speed: recorded seconds per wall second", (0.01, 1000.0)),
    Param("start_offset_s", 0.0, "skip this many recorded seconds from the start", (0.0, 1e9)),
    Param("topics", ["all"], "topics to play: 'all', or a list of names"),
    Param("loop", False, "start again at the end"),
    Param("stats_file", "", "write timing statistics (JSON) here when done"),
]


class PlayerNode(Node):
    """Publishes a bag's messages (serialized, as recorded) at their recorded log times scaled by
    ``rate``, with each topic's recorded QoS. It is the clock: run it without use_sim_time and let
    the bag's /clock drive the others.

    ROS Parameters: see ``PARAMS``. Publishers: every played topic, /diagnostics.
    """

    def __init__(self, **kwargs):
        super().__init__("player", **kwargs)
        p = declare(self, PARAMS)
        self._p = p
        info = bag_info(p["bag"]) if p["bag"] else None
        if info is None:
            raise ParameterError("parameter 'bag' is empty: name the bag to play")
        if not info.topics or any(
            "does not exist" in x or "is not a bag" in x for x in info.problems
        ):
            raise ParameterError(
                f"parameter 'bag': {'; '.join(info.problems) or 'the bag is empty'}"
            )
        for problem in info.problems:
            self.get_logger().warn(problem)
        self.info = info
        wanted = set(info.topics) if list(p["topics"]) == ["all"] else set(p["topics"])
        unknown = wanted - set(info.topics)
        if unknown:
            raise ParameterError(
                f"parameter 'topics': {sorted(unknown)} not in the bag "
                f"(it has {sorted(info.topics)})"
            )
        self.topics = wanted
        self._pubs = {}
        for name in sorted(wanted):
            t = info.topics[name]
            self._pubs[name] = self.create_publisher(
                message_class(t.type), name, qos_from_yaml(t.offered_qos_profiles)
            )
        self.published = {n: 0 for n in wanted}
        self.errors_ms: list[float] = []
        self._start_loop()
        self.create_timer(0.001, self._tick, clock=Clock(clock_type=ClockType.STEADY_TIME))
        self.health = health_reports.player(self)
        self.get_logger().info(
            f"playing {len(wanted)} topics of {info.path} "
            f"({info.duration_s:.1f} s recorded) at rate {p['rate']}"
        )

    def _start_loop(self):
        offset = int(self._p["start_offset_s"] * 1e9)
        self._it = iter_messages(
            self.info.path, self.topics, start_ns=(self.info.start_ns + offset) if offset else None
        )
        self._next = next(self._it, None)
        self._t0_bag = self._next[3] if self._next else 0
        self._t0_wall = time.monotonic() + 0.5  # give subscribers a moment to match

    def _tick(self):
        now = time.monotonic()
        rate = self._p["rate"]
        while self._next is not None:
            topic, _, data, log_ns, _ = self._next
            due = self._t0_wall + (log_ns - self._t0_bag) * 1e-9 / rate
            if due > now:
                return
            self._pubs[topic].publish(data)
            self.errors_ms.append((time.monotonic() - due) * 1e3)
            self.published[topic] += 1
            self._next = next(self._it, None)
        if self._p["loop"]:
            self._start_loop()
            return
        self.get_logger().info(f"played {sum(self.published.values())} messages {self.published}")
        self._write_stats()
        raise SystemExit(0)

    def _write_stats(self):
        if not self._p["stats_file"]:
            return
        e = np.array(self.errors_ms) if self.errors_ms else np.zeros(1)
        stats = {
            "messages": int(len(self.errors_ms)),
            "rate": self._p["rate"],
            "timing_error_ms": {
                "mean": float(e.mean()),
                "median": float(np.median(e)),
                "p95": float(np.percentile(e, 95)),
                "p99": float(np.percentile(e, 99)),
                "max": float(e.max()),
            },
            "published": self.published,
        }
        with open(self._p["stats_file"], "w") as f:
            json.dump(stats, f, indent=1)


def main(args=None):
    raise SystemExit(spin_node(PlayerNode, args))


if __name__ == "__main__":
    main()
