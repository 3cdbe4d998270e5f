"""Health a ROS user can see: each node's figures and level on ``/diagnostics``.

A node's :class:`Health` publishes, once per wall second, a ``diagnostic_msgs/DiagnosticArray``
stamped with the node's clock (sim time) holding one ``DiagnosticStatus``: name
``errand/<node>``, hardware_id the node's name, level OK / WARN / ERROR with a message, and the
node's figures as ``KeyValue`` strings. The timer is steady (wall clock), so a node reports even
when sim time stalls. Two values are Health's own:

- ``reports``: 1, 2, 3, ... one more with each report. A reader that sees it advance knows the
  process is alive; a latched last report that does not advance is a hung node's.
- ``seen/<peer>``: every Health also listens to the others' reports and says how many wall
  seconds ago each peer's counter last advanced. A process stopped with SIGSTOP answers no DDS
  discovery, so a tool started after it stopped never sees it; its peers, which knew it, say
  so. A node that stops cleanly sends a last report with ``stopped`` = ``true``, and its peers
  forget it.

What a node reports is a callable returning a :class:`Report` (``node_reports`` has one per
node); :class:`Rate`, :class:`Recent`, :class:`Stopwatch` and :func:`lag_s` are the pieces
those callables are made of. ``errand doctor`` (``doctor.py``) reads the reports.
"""

from __future__ import annotations

import time
from collections import deque
from dataclasses import dataclass, field

from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus, KeyValue
from rclpy.clock import Clock, ClockType
from rclpy.duration import Duration

from errand_ros import graph
from errand_ros.convert.stamps_frames import to_sec
from errand_ros.runtime import now_s

TOPIC = "/diagnostics"
#: Status names of errand nodes start with this; the rest is the node's name.
PREFIX = "errand/"
OK, WARN, ERROR = 0, 1, 2
LEVEL_NAMES = {OK: "OK", WARN: "WARN", ERROR: "ERROR", 3: "STALE"}
#: Values that are Health's own, not the node's figures.
COUNTER, STOPPED, SEEN = "reports", "stopped", "seen/"


@dataclass(frozen=True)
class Report:
    """What a node says about itself: ``level`` (OK, WARN, ERROR), why, and its figures (a value
    of None is shown as "-")."""

    level: int = OK
    message: str = "ok"
    values: dict = field(default_factory=dict)


class Recent:
    """Values of the last ``window_s`` wall seconds, one per :meth:`add`."""

    def __init__(self, window_s: float = 5.0, clock=time.monotonic):
        self.window_s, self._clock = window_s, clock
        self._items: deque[tuple[float, float]] = deque()

    def add(self, value) -> None:
        now = self._clock()
        if value is not None:
            self._items.append((now, value))
        while self._items and self._items[0][0] <= now - self.window_s:
            self._items.popleft()

    def min(self):
        """The smallest value of the window (None when it holds none)."""
        return min((v for _, v in self._items), default=None)

    def span_s(self) -> float:
        """Wall seconds between the window's oldest and newest value."""
        return self._items[-1][0] - self._items[0][0] if self._items else 0.0


class Rate:
    """Events per wall second over the last ``window_s`` seconds, from a running count
    (``count()``: messages taken, steps done), sampled once per :meth:`sample`."""

    def __init__(self, count, window_s: float = 5.0, clock=time.monotonic):
        self._count, self._clock = count, clock
        self.window_s = window_s
        self._samples: deque[tuple[float, int]] = deque()

    def sample(self) -> float | None:
        """Sample the count; the rate since the oldest sample of the window (None until there
        are two samples)."""
        now, n = self._clock(), self._count()
        self._samples.append((now, n))
        while len(self._samples) > 2 and self._samples[1][0] <= now - self.window_s:
            self._samples.popleft()
        (t0, n0) = self._samples[0]
        dt = now - t0
        return (n - n0) / dt if dt > 0 else None

    def span_s(self) -> float:
        return self._samples[-1][0] - self._samples[0][0] if self._samples else 0.0


class Stopwatch:
    """Wall time of a piece of work (``with stopwatch: ...``), over its last ``keep`` runs."""

    def __init__(self, keep: int = 20):
        self._runs: deque[float] = deque(maxlen=keep)

    def __enter__(self):
        self._start = time.perf_counter()
        return self

    def __exit__(self, *exc):
        self._runs.append(time.perf_counter() - self._start)

    def mean_ms(self) -> float | None:
        return 1e3 * sum(self._runs) / len(self._runs) if self._runs else None


def lag_s(node, stamp) -> float | None:
    """Sim seconds between the node's clock now and ``stamp`` (a Time message or seconds) of the
    last message it processed; None before the first."""
    if stamp is None:
        return None
    t = stamp if isinstance(stamp, float | int) else to_sec(stamp)
    return now_s(node) - t


def text(value) -> str:
    """A figure as a KeyValue string: floats to 3 decimals, None as '-'."""
    if value is None:
        return "-"
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, float):
        return f"{value:.3f}".rstrip("0").rstrip(".")
    return str(value)


class Health:
    """Publishes ``report()`` on /diagnostics every ``period_s`` wall seconds (see the module
    docstring).

    Publishers: /diagnostics (reliable, transient local, depth 1). Subscribers: /diagnostics
    (the peers' reports).
    """

    def __init__(self, node, report, period_s: float = 1.0):
        self.node, self.report = node, report
        self.name = node.get_name()
        self.reports = 0
        self.peers: dict[str, tuple[str, float]] = {}  # name -> (counter, wall time it changed)
        t = graph.TOPICS[TOPIC]
        self._pub = node.create_publisher(t.msg_class, TOPIC, t.qos)
        # Deeper than the publishers: every peer's latched report arrives at once on joining.
        node.create_subscription(t.msg_class, TOPIC, self._on_peer, graph.latched(50))
        self._timer = node.create_timer(
            period_s, self.publish, clock=Clock(clock_type=ClockType.STEADY_TIME)
        )

    def _on_peer(self, msg: DiagnosticArray) -> None:
        now = time.monotonic()
        for s in msg.status:
            name = s.hardware_id
            if not s.name.startswith(PREFIX) or name == self.name:
                continue
            values = {kv.key: kv.value for kv in s.values}
            if values.get(STOPPED) == "true":
                self.peers.pop(name, None)
            elif self.peers.get(name, ("",))[0] != values.get(COUNTER, ""):
                self.peers[name] = (values.get(COUNTER, ""), now)

    def status(self, report: Report) -> DiagnosticStatus:
        """``report`` as this node's DiagnosticStatus, with the counter and the peers."""
        now = time.monotonic()
        values = {
            **report.values,
            COUNTER: self.reports,
            **{f"{SEEN}{n}": now - t for n, (_, t) in sorted(self.peers.items())},
        }
        return DiagnosticStatus(
            level=bytes([report.level]),
            name=PREFIX + self.name,
            message=report.message,
            hardware_id=self.name,
            values=[KeyValue(key=k, value=text(v)) for k, v in values.items()],
        )

    def publish(self, report: Report | None = None) -> None:
        """One report (the node's own, unless ``report`` is given)."""
        self.reports += 1
        if report is None:
            try:
                report = self.report()
            except Exception as exc:  # noqa: BLE001 - a broken report must not stop the node
                report = Report(ERROR, f"health report failed: {exc!r}")
        msg = DiagnosticArray(status=[self.status(report)])
        msg.header.stamp = self.node.get_clock().now().to_msg()
        self._pub.publish(msg)

    def stop(self, budget_s: float = 0.5) -> None:
        """A clean stop: a last report that says so (the peers forget this node), then wait at
        most ``budget_s`` wall seconds until it was acknowledged."""
        self._timer.cancel()
        self.publish(Report(OK, "stopped", {STOPPED: True}))
        self._pub.wait_for_all_acked(Duration(nanoseconds=int(budget_s * 1e9)))
