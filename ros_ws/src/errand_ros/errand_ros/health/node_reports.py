"""What each node reports on /diagnostics, and when it is not OK: one function per node, which the
node calls at the end of its ``__init__`` (``self.health = node_reports.tracker(self)``).

Each function returns the node's :class:`~errand_ros.health.diagnostics.Health`, whose report
reads the node's public state when it is due (once per wall second), so a node's hook is that one
line. Rates are per wall second over the last ``WINDOW_S`` wall seconds. A lag is the node's clock
(sim time) now minus the stamp of the last message it processed (sim seconds); it is judged by
its smallest value over the window, so the sawtooth of a 2 Hz stream and a moment's load are not
trouble, and only a lag that lasted the whole window is.

The thresholds (WARN only for real trouble; ``./run.sh`` at real-time factors 1 and 10 on a loaded
2-core machine stays OK, docs/decisions.md 54):

- ``LAG_WARN_S``: the observation node, the tracker and the policy's beliefs lag behind sim time.
- ``RTF_WARN``: the sim achieves less than this fraction of the real-time factor asked for.
- ``LATENCY_WARN_MS``: the policy's median decision latency (wall ms from the event that ended
  a command to the next command) of its last 5 decisions.
- the recorder lost messages of a reliable topic (a best-effort topic's losses are counted,
  not warned about); the task queue's journal had lines it could not replay.
"""

from __future__ import annotations

import statistics

from errand_ros import graph
from errand_ros.health.diagnostics import ERROR, OK, WARN, Health, Rate, Recent, Report, lag_s

WINDOW_S = 5.0
LAG_WARN_S = 10.0
RTF_WARN = 0.1
LATENCY_WARN_MS = 1000.0


def lagging(lag: Recent, what: str) -> str:
    """A WARN message when ``lag``'s smallest value over the window is above LAG_WARN_S (""
    when not)."""
    low = lag.min()
    if low is None or low <= LAG_WARN_S:
        return ""
    return f"{what} at least {low:.1f} s behind sim time for the last {WINDOW_S:g} s"


def _judged(values: dict, *warnings: str, ok: str = "ok") -> Report:
    problems = [w for w in warnings if w]
    return Report(WARN, "; ".join(problems), values) if problems else Report(OK, ok, values)


def sim(node) -> Health:
    """sim_node: physics steps per wall second, the achieved and requested real-time factors."""
    steps = Rate(lambda: node.world.step_count, WINDOW_S)

    def report() -> Report:
        want, t = node.pacer.rtf, node.world.t
        values = {"sim_time_s": t, "rtf_requested": want}
        if node.world.step_count == 0:
            return Report(OK, "waiting to start", values)
        rate = steps.sample()  # sampled only once stepping, so no wait is in the window
        rtf = rate * node.pacer.dt if rate is not None else None
        values.update(steps_per_s=rate, rtf=rtf)
        if rtf is None:
            return Report(OK, "stepping", values)
        said = f"real-time factor {rtf:.1f}" + (f" of {want:g}" if want > 0 else " (unpaced)")
        slow = want > 0 and steps.span_s() >= WINDOW_S - 1 and rtf < RTF_WARN * want
        return Report(WARN, f"{said}: far too slow", values) if slow else Report(OK, said, values)

    return Health(node, report)


def observation(node) -> Health:
    """observation_node: observations per second, their lag, scans waiting for odometry."""
    rate, lag = Rate(lambda: node.published, WINDOW_S), Recent(WINDOW_S)

    def report() -> Report:
        now = lag_s(node, node.last_stamp)
        lag.add(now)
        values = {
            "observations_per_s": rate.sample(),
            "lag_s": now,
            "scans_waiting": len(node.pending),
            "dropped_no_pose": node.dropped_no_pose,
            "dropped_no_frame": node.dropped_no_frame,
        }
        if node.published == 0:
            first = "depth scan" if node.config.input == "depth_scan" else "/detections"
            return Report(OK, f"waiting for /office, /tf_static and the first {first}", values)
        return _judged(values, lagging(lag, "observations"))

    return Health(node, report)


def tracker(node) -> Health:
    """tracker_node: observations per second, the filter's lag and update time, its particles."""
    rate, lag = Rate(lambda: node.observations_taken, WINDOW_S), Recent(WINDOW_S)

    def report() -> Report:
        tr = node.tracker
        now = lag_s(node, tr.last_t if tr is not None else None)
        lag.add(now)
        values = {
            "observations_per_s": rate.sample(),
            "lag_s": now,
            "update_ms": node.update_time.mean_ms(),
            "particles": tr.filter.num_particles * len(tr.ids) if tr is not None else None,
            "events_pending": tr.pending_events if tr is not None else None,
            "stale_dropped": tr.stale_dropped if tr is not None else None,
            "resubscribed": node.observations.rebuilt,
        }
        if tr is None:
            return Report(OK, "waiting for /office", values)
        return _judged(values, lagging(lag, "its beliefs"))

    return Health(node, report)


def policy(node) -> Health:
    """policy_node: decision latency, open tasks, the age of the beliefs it decides on."""
    lag = Recent(WINDOW_S)

    def report() -> Report:
        beliefs = node.beliefs
        now = lag_s(node, beliefs.header.stamp if beliefs is not None else None)
        lag.add(now)
        recent = node.standing.ms[-5:]
        latency = statistics.median(recent) if recent else None
        values = {
            "decision_latency_ms": latency,
            "last_command_id": node.agent.next_id - 1 if node.agent is not None else 0,
            "open_tasks": len(node.tasks),
            "lag_s": now,
        }
        if node.agent is None or beliefs is None:
            return Report(OK, "waiting for /office and /beliefs", values)
        slow = ""
        if latency is not None and latency > LATENCY_WARN_MS:
            slow = f"decisions take {latency:.0f} ms (median of the last {len(recent)})"
        return _judged(values, slow, lagging(lag, "the /beliefs it decides on"))

    return Health(node, report)


def task_queue(node) -> Health:
    """task_queue_node: tasks, open tasks, the journal's size, the lines it could not replay, and
    whether it can be written (ERROR while not)."""

    def report() -> Report:
        q = node.queue
        if q is None:
            return Report(OK, "waiting for /office", {})
        journal = q.journal
        values = {
            "tasks": len(q.tasks),
            "open_tasks": len(q.open_tasks()),
            "journal_bytes": journal.stat().st_size if journal and journal.exists() else None,
            "journal_problems": len(q.problems),
            "journal_unwritten": len(q.unwritten),
        }
        if q.write_error:
            held = f"{len(q.unwritten)} robot changes held in memory"
            return Report(ERROR, f"cannot write the journal: {q.write_error} ({held})", values)
        bad = f"{len(q.problems)} journal lines could not be replayed (see its log)"
        return _judged(values, bad if q.problems else "")

    return Health(node, report)


def recorder(node) -> Health:
    """recorder_node: messages per second, the messages lost before reaching the bag, and
    whether it still records (ERROR once a write failed)."""
    rate = Rate(lambda: sum(node.received.values()), WINDOW_S)

    def report() -> Report:
        lost = node.loss.lost()
        reliable = {
            t: n
            for t, n in lost.items()
            if n and not (t in graph.TOPICS and graph.TOPICS[t].best_effort)
        }
        values = {
            "messages_per_s": rate.sample(),
            "messages": sum(node.received.values()),
            "topics": len(node.received),
            "lost": sum(n for n in lost.values() if n),
        }
        if node.stopped:
            return Report(ERROR, f"{node.stopped}: recording stopped", values)
        bad = f"lost {sum(reliable.values())} messages of reliable topics: {reliable}"
        return _judged(values, bad if reliable else "")

    return Health(node, report)


def player(node) -> Health:
    """player_node: messages per second, how late the last one went out."""
    rate = Rate(lambda: sum(node.published.values()), WINDOW_S)

    def report() -> Report:
        late = node.errors_ms[-1] if node.errors_ms else None
        return Report(OK, "ok", {"messages_per_s": rate.sample(), "late_ms": late})

    return Health(node, report)


def rerun(node) -> Health:
    """rerun_node: messages logged to Rerun per second."""
    rate = Rate(lambda: sum(node.logger.counts.values()), WINDOW_S)
    return Health(node, lambda: Report(OK, "ok", {"messages_per_s": rate.sample()}))


def foxglove(node) -> Health:
    """foxglove_node: messages served per second (to every connected client)."""
    rate = Rate(lambda: sum(node.counts.values()), WINDOW_S)
    return Health(node, lambda: Report(OK, "ok", {"messages_per_s": rate.sample()}))
