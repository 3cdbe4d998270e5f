"""What every node process shares: publishers that count what they sent, and the entry point that
spins a node and stops it cleanly on SIGINT/SIGTERM."""

from __future__ import annotations

import json
import os
import signal
import sys
import time

import rclpy
from rclpy.executors import ExternalShutdownException, SingleThreadedExecutor
from rclpy.node import Node
from rclpy.signals import SignalHandlerOptions

from errand_ros.entry import stop_before_start
from errand_ros.params.descriptors import ParameterError


class CountingPublisher:
    """A publisher that counts what it sent (nodes log the counts when they stop, so a recording
    can be checked against them)."""

    def __init__(self, publisher, before_first=None):
        self.publisher = publisher
        self.count = 0
        self._before_first = before_first  # called once, just before the first message goes

    def publish(self, msg):
        if self._before_first is not None:
            hold, self._before_first = self._before_first, None
            hold()
        self.publisher.publish(msg)
        self.count += 1

    def __getattr__(self, name):
        return getattr(self.publisher, name)


def counted(node, msg_type, topic, qos_profile, before_first=None) -> CountingPublisher:
    pub = CountingPublisher(node.create_publisher(msg_type, topic, qos_profile), before_first)
    node.__dict__.setdefault("_counted", {})[topic] = pub
    return pub


def flush_published(node, budget_s: float = 3.0) -> bool:
    """Wait, at most ``budget_s`` wall seconds in all, until every reliable subscriber has
    acknowledged everything the node's counted publishers sent: a process that exits right after
    its last publish (the sim at its duration) must not take unsent messages with it. True when
    all were acknowledged."""
    import time

    from rclpy.duration import Duration

    deadline = time.monotonic() + budget_s
    ok = True
    for pub in node.__dict__.get("_counted", {}).values():
        left = deadline - time.monotonic()
        if left <= 0:
            return False
        ok &= bool(pub.publisher.wait_for_all_acked(Duration(nanoseconds=int(left * 1e9))))
    return ok


def now_s(node) -> float:
    """The node's clock now, seconds (sim time under use_sim_time)."""
    return node.get_clock().now().nanoseconds * 1e-9


def log_stats_ms(node, what: str, values_ms) -> None:
    """One line: ``what {"decisions": n, "median_ms": ..., "p95_ms": ..., "max_ms": ...}``."""
    import numpy as np

    v = np.asarray(values_ms, dtype=float)
    stats = {
        "decisions": int(v.size),
        "median_ms": round(float(np.median(v)), 3),
        "p95_ms": round(float(np.percentile(v, 95)), 3),
        "max_ms": round(float(v.max()), 3),
    }
    node.get_logger().info(f"{what} {json.dumps(stats)}")


def log_published(node) -> None:
    """One line: how many messages the node published on each topic (parsed by tests and
    benches)."""
    counts = {t: p.count for t, p in node.__dict__.get("_counted", {}).items()}
    node.get_logger().info("published " + json.dumps(counts, sort_keys=True))


def drain_until_quiet(executor, count, quiet_s: float = 0.3, limit_s: float = 8.0) -> None:
    """Spin ``executor`` until ``count()`` (what the node has taken in) stays the same for
    ``quiet_s`` or ``limit_s`` wall seconds pass: after the stop signal, a node takes what is still
    queued for it (a sender that stopped just before it may have left messages in flight)."""
    start = last = time.monotonic()
    total = count()
    while time.monotonic() - last < quiet_s and time.monotonic() - start < limit_s:
        executor.spin_once(timeout_sec=0.05)
        now = count()
        if now != total:
            total, last = now, time.monotonic()


#: Seconds the DDS teardown (destroying the node's entities, the executor, the context and its
#: participant) may take before the process ends anyway: with the flush's 3 s, inside run.sh's
#: 10 s.
TEARDOWN_S = 5.0

#: The exit status of a node whose DDS teardown hung after a clean stop (128 + SIGALRM).
TEARDOWN_CUT = 128 + signal.SIGALRM


def _bound_teardown(code: int) -> None:
    """End the process if the DDS teardown hangs. Everything a node must not lose is done by then
    (the queue's journal is fsync'd per change; a bag is closed, a recording flushed, learned
    weights saved in ``destroy_node``); what hung is after it (twice in 30 graph stops under
    load, measured: the node had logged its published counts, its last line, and had not exited
    10 s later, when run.sh killed it; once in CI after 20 task clients had come and gone).

    A timer thread ends the process with ``code``. A hang inside a call that holds the GIL
    starves that thread (the observation node's ``destroy_node``, seen in CI), so two watchdogs
    that need no Python run as well: faulthandler prints where every thread is, and for a clean
    stop the kernel's SIGALRM ends the process with status 142 (``TEARDOWN_CUT``), which run.sh
    counts as a clean stop; after a failure faulthandler ends it with status 1."""
    import faulthandler
    import threading

    def give_up():
        print(f"[WARN] teardown took over {TEARDOWN_S:g} s (the DDS participant's destruction); "
              "ending the process", file=sys.stderr, flush=True)  # fmt: skip
        os._exit(code)

    t = threading.Timer(TEARDOWN_S, give_up)
    t.daemon = True
    t.start()
    faulthandler.dump_traceback_later(TEARDOWN_S + 1.0, exit=code != 0)
    if code == 0:
        signal.signal(signal.SIGALRM, signal.SIG_DFL)
        signal.setitimer(signal.ITIMER_REAL, TEARDOWN_S + 1.5)


def spin_node(node_factory, args=None) -> int:
    """The canonical rclpy main: build, spin, shut down cleanly on SIGINT/SIGTERM.

    rclpy's own signal handlers are replaced by Python ones that only set a flag; the node spins in
    0.1 s slices and stops when the flag is set. (With rclpy's handlers a signal that landed at the
    wrong moment of an executor iteration could leave the process waiting forever.) The node is
    destroyed while the context is still valid, so its last log lines reach /rosout. A node with a
    ``drain(executor)`` method gets to spin once more after the signal, to take what is queued;
    one with a ``health`` (``errand_ros.health.diagnostics.Health``) sends its last report,
    "stopped".

    A signal before this is called (the node still importing) ends the process at once, status 0
    (:mod:`errand_ros.entry`). Returns the process exit code: 0 on a clean stop, 2 when the node
    could not start.
    """
    stop = {"signal": None}

    def on_signal(signum, _frame):
        stop["signal"] = signum

    previous = {s: signal.signal(s, on_signal) for s in (signal.SIGINT, signal.SIGTERM)}
    rclpy.init(args=args, signal_handler_options=SignalHandlerOptions.NO)
    node = None
    executor = None
    code = 0
    try:
        node = node_factory()
        executor = SingleThreadedExecutor()
        executor.add_node(node)
        while stop["signal"] is None and rclpy.ok():
            executor.spin_once(timeout_sec=0.1)
        if hasattr(node, "drain") and rclpy.ok():
            node.drain(executor)  # take what is still queued (a recorder) before stopping
    except (KeyboardInterrupt, ExternalShutdownException):
        pass
    except (ParameterError, ValueError) as exc:
        print(f"[FATAL] {exc}", file=sys.stderr, flush=True)
        code = 2
    except SystemExit as exc:  # a node asking to stop (e.g. duration reached)
        code = int(exc.code or 0)
    finally:
        if node is not None:
            if getattr(node, "health", None) is not None and rclpy.ok():
                node.health.stop()  # a last report: stopped cleanly (peers forget the node)
            counted = node.__dict__.get("_counted")
            if counted and rclpy.ok() and not flush_published(node):
                node.get_logger().warn("some messages were not acknowledged before exit")
            own = type(node).destroy_node is not Node.destroy_node
            if not own:  # nothing of the node's own left: the rest is logging and DDS's teardown
                _bound_teardown(code)  # (a hang after the published counts, seen once: bounded)
            if counted:
                log_published(node)
            if executor is not None:
                executor.remove_node(node)
            node.destroy_node()  # a node's own last work first: a bag closed, weights saved
            if own:
                _bound_teardown(code)
        else:
            _bound_teardown(code)
        if executor is not None:
            executor.shutdown()
        rclpy.try_shutdown()
        if stop["signal"] is None:  # stopped by a signal, the process is ending: a second one
            for s, h in previous.items():  # (a supervisor's and a process group's) is harmless
                # errand_ros.entry's handler ends a process with 0: it is for a node that has
                # not started, never for one whose exit status is being decided
                signal.signal(s, signal.SIG_DFL if h is stop_before_start else h)
    return code
