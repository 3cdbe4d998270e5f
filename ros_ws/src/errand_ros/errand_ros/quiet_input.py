"""A graph subscription that is rebuilt when it goes quiet while the sim clock runs.

A node's input can stop arriving although its publisher still sends and the node's other
subscriptions still deliver: a tracker frozen by SIGSTOP and resumed has been seen getting /clock,
/diagnostics and /robot/events again but no /observations for 30 s (decision 92). Destroying the
subscription and creating it again makes a new DDS reader, which discovery matches afresh.

The input counts as quiet when no message arrived for ``after_s`` wall seconds, and the sim
clock advanced by at least ``min_sim_s`` meanwhile (a paused sim, or a bag that ended, sends
nothing and is left alone). A tick of the wall timer that comes late (the process was stopped or
starved of CPU) starts the wait again, so a node that has just resumed gets ``after_s`` seconds
to take what is queued before its reader is replaced. After a rebuild that brings nothing, the
wait doubles, up to ``MAX_WAIT_S``.

A rebuilt reader has not always helped: in CI a resumed tracker got nothing through three
rebuilds while /robot/events reached it and the observation node went on publishing. A new
reader lives in the node's old DDS participant; what the node can do beyond that is end, so that
its supervisor starts it afresh with a participant of its own. ``on_lost`` is called when the
wait after ``LOST_AFTER`` rebuilds in a row has passed with nothing (the tracker ends with
``INPUT_LOST``; run.sh respawns it, as launch's ``respawn=True`` would).
"""

from __future__ import annotations

import time

from rclpy.clock import Clock, ClockType

from errand_ros import graph

#: The longest wait between two rebuilds while nothing arrives.
MAX_WAIT_S = 60.0

#: Rebuilds in a row that brought nothing, after which the input counts as lost (``on_lost``).
LOST_AFTER = 2

#: The exit status of a node that ended because an input was lost (its supervisor restarts it).
INPUT_LOST = 3


class QuietInput:
    """``graph.subscribe(node, name, callback, depth)``, rebuilt when quiet (module docstring);
    ``after_s`` 0 never rebuilds. ``rebuilt`` counts the rebuilds; ``on_lost(quiet_s)`` (None:
    rebuild on) is called instead of a rebuild once ``LOST_AFTER`` in a row brought nothing."""

    def __init__(
        self, node, name, callback, depth=None, after_s=3.0, min_sim_s=1.0, tick_s=0.5,
        on_lost=None,
    ):  # fmt: skip
        self.node, self.name, self._callback, self._depth = node, name, callback, depth
        self.after_s, self.min_sim_s, self.tick_s = after_s, min_sim_s, tick_s
        self.on_lost = on_lost
        self.rebuilt = 0
        self._in_row = 0  # rebuilds since the last message
        self._wait_s = after_s
        self._heard = False  # nothing is watched before the first message
        self._last_wall = self._last_tick = time.monotonic()
        self._last_sim = self._sim_now()
        self.subscription = graph.subscribe(node, name, self._on_message, depth)
        if after_s > 0:
            node.create_timer(tick_s, self._tick, clock=Clock(clock_type=ClockType.STEADY_TIME))

    def _sim_now(self) -> float:
        return self.node.get_clock().now().nanoseconds * 1e-9

    def _on_message(self, msg):
        self._heard = True
        self._wait_s, self._in_row = self.after_s, 0
        self._last_wall, self._last_sim = time.monotonic(), self._sim_now()
        self._callback(msg)

    def _tick(self):
        now = time.monotonic()
        late, self._last_tick = now - self._last_tick > 3.0 * self.tick_s, now
        if late:  # stopped or starved: what is queued gets its chance first
            self._last_wall = now
            return
        quiet_s = now - self._last_wall
        ran_s = self._sim_now() - self._last_sim
        if not self._heard or quiet_s < self._wait_s or ran_s < self.min_sim_s:
            return
        if self.on_lost is not None and self._in_row >= LOST_AFTER:
            self.on_lost(quiet_s)
            return
        self.node.destroy_subscription(self.subscription)
        self.subscription = graph.subscribe(self.node, self.name, self._on_message, self._depth)
        self.rebuilt += 1
        self._in_row += 1
        self.node.get_logger().warn(
            f"no {self.name} for {quiet_s:.1f} s while the sim clock ran {ran_s:.1f} s: "
            f"subscription rebuilt ({self.rebuilt} so far)"
        )
        self._last_wall = now
        self._wait_s = min(MAX_WAIT_S, 2.0 * self._wait_s)
