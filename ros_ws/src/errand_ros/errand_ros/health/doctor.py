"""``errand doctor``: the running graph's health in one table, from every node's /diagnostics.

errand doctor [--wait S]

It listens to /diagnostics for ``--wait`` wall seconds (longer, up to 3 x ``--wait``, for a node
it found late), then prints one row per node: its level (OK, WARN or ERROR), why, and its key
figures (node_reports.py says what each node reports). A node is ERROR when it says so, when it
sent no report, or when its ``reports`` counter did not advance during the wait: a stopped or hung
process. A process stopped with SIGSTOP answers no DDS discovery, so a new process never sees it;
the doctor learns of it from the nodes that knew it (their ``seen/<node>`` values, diagnostics.py).
Nodes named ``errand_*`` are command-line tools (``errand task``, other doctors) and are not
checked.

Exit status: 1 when a row is ERROR, 2 when the graph has no node at all, 0 otherwise.
"""

from __future__ import annotations

import argparse
import os
import sys
import time
from dataclasses import dataclass

from errand_ros.health.diagnostics import (
    COUNTER,
    ERROR,
    LEVEL_NAMES,
    PREFIX,
    SEEN,
    STOPPED,
    TOPIC,
    WARN,
)

#: Node names of the command line's own tools, which report no health.
TOOL_PREFIX = "errand_"
#: A peer that heard a node this many wall seconds ago or less (two reports) heard it alive.
ALIVE_S = 2.0


@dataclass(frozen=True)
class Heard:
    """What the doctor heard from one node while it listened: the ``reports`` counter of its
    first and of its last report, and that last report's level, message and values."""

    first: str
    last: str
    level: int
    message: str
    values: dict


@dataclass(frozen=True)
class Row:
    node: str
    level: int
    message: str
    figures: str = ""


def hear(heard: dict[str, Heard], status) -> None:
    """Take one DiagnosticStatus into ``heard`` (keyed by node name); not errand's are skipped."""
    if not status.name.startswith(PREFIX):
        return
    name = status.hardware_id or status.name[len(PREFIX) :]
    values = {kv.key: kv.value for kv in status.values}
    level = status.level[0] if isinstance(status.level, bytes) else int(status.level)
    before = heard.get(name)
    n = values.get(COUNTER, "")
    heard[name] = Heard(before.first if before else n, n, level, status.message, values)


def figures(values: dict) -> str:
    """A report's own figures as ``key=value`` (Health's counter and peers left out)."""
    own = (k for k in values if k not in (COUNTER, STOPPED) and not k.startswith(SEEN))
    return " ".join(f"{k}={values[k]}" for k in own)


def judge(nodes, heard: dict[str, Heard], wait_s: float) -> list[Row]:
    """One row per node, sorted by name: every node discovered (``nodes``), heard from, or
    named by a peer's ``seen/<node>``. Fresh (its counter advanced): the level it reports
    (STALE counts as ERROR); a latched report that did not advance, silence, or only a peer's
    word: ERROR, with the reason."""
    peers: dict[str, dict[str, float]] = {}
    for by, h in heard.items():
        for key, age in h.values.items():
            if key.startswith(SEEN):
                peers.setdefault(key[len(SEEN) :], {})[by] = float(age)
    names = {n for n in nodes if not n.startswith(TOOL_PREFIX)} | set(heard) | set(peers)
    rows = []
    for name in sorted(names):
        h = heard.get(name)
        if h is not None and h.values.get(STOPPED) == "true":
            rows.append(Row(name, WARN, "stopping (its last report says so)"))
        elif h is not None and h.last != h.first:
            rows.append(Row(name, min(h.level, ERROR), h.message, figures(h.values)))
        elif h is not None:
            why = (
                f"no new /diagnostics in {wait_s:.1f} s (report {h.last} again): stopped or hung?"
            )
            rows.append(Row(name, ERROR, why, figures(h.values)))
        elif name in peers:
            by, age = min(peers[name].items(), key=lambda kv: kv[1])
            why = f"no /diagnostics in {wait_s:.1f} s; {by} last heard from it {age:.1f} s ago"
            alive = age <= ALIVE_S  # the peer heard it a moment ago: this doctor was too quick
            more = ": try a longer --wait" if alive else ": stopped, hung or crashed?"
            rows.append(Row(name, ERROR, why + more))
        else:
            why = f"no /diagnostics in {wait_s:.1f} s: stopped or hung, or it does not report"
            rows.append(Row(name, ERROR, why))
    return rows


def table(rows: list[Row]) -> str:
    """The rows as a text table, figures last."""
    cells = [("node", "level", "message", "figures")]
    cells += [(r.node, LEVEL_NAMES.get(r.level, str(r.level)), r.message, r.figures) for r in rows]
    widths = [max(len(c[i]) for c in cells) for i in range(3)]
    lines = ["  ".join([*(c[i].ljust(widths[i]) for i in range(3)), c[3]]).rstrip() for c in cells]
    return "\n".join(lines)


def listen(wait_s: float) -> tuple[list[str], dict[str, Heard]]:
    """Every node on the graph (but this one) and what /diagnostics said: for ``wait_s`` wall
    seconds, and longer (up to 3 x ``wait_s`` in all) while a node discovered or first heard
    less than ``wait_s`` ago has not shown a new report yet, so that a node this doctor found
    late is judged over a whole ``wait_s`` too."""
    import rclpy
    from diagnostic_msgs.msg import DiagnosticArray

    from errand_ros import graph

    rclpy.init()
    node = rclpy.create_node(f"{TOOL_PREFIX}doctor_{os.getpid()}")
    heard: dict[str, Heard] = {}
    found: dict[str, float] = {}  # node name -> when this doctor first saw or heard it

    def on_diagnostics(msg):
        for s in msg.status:
            hear(heard, s)
        for name in heard:
            found.setdefault(name, time.monotonic())

    def undecided(now: float) -> bool:
        for name in node.get_node_names():
            if name != node.get_name() and not name.startswith(TOOL_PREFIX):
                found.setdefault(name, now)
        fresh = {n for n, h in heard.items() if h.first != h.last}
        return any(now - t < wait_s for n, t in found.items() if n not in fresh)

    try:
        # Deeper than each publisher: every node's latched report arrives at once on joining.
        node.create_subscription(DiagnosticArray, TOPIC, on_diagnostics, graph.latched(100))
        start = time.monotonic()
        now = start
        while now < start + 3 * wait_s and (undecided(now) or now < start + wait_s):
            rclpy.spin_once(node, timeout_sec=0.1)
            now = time.monotonic()
        names = [n for n, _ in node.get_node_names_and_namespaces() if n != node.get_name()]
        return names, heard
    finally:
        node.destroy_node()
        rclpy.try_shutdown()


def cmd_doctor(a) -> int:
    nodes, heard = listen(a.wait)
    rows = judge(nodes, heard, a.wait)
    tools = sorted(n for n in nodes if n.startswith(TOOL_PREFIX))
    if not rows:
        domain = os.environ.get("ROS_DOMAIN_ID", "0")
        print(f"errand doctor: no nodes on the graph (ROS_DOMAIN_ID={domain}) in {a.wait:g} s; "
              "is ./run.sh running, in this domain?", file=sys.stderr)  # fmt: skip
        return 2
    print(table(rows))
    counts = {name: sum(r.level == level for r in rows) for level, name in LEVEL_NAMES.items()}
    summary = ", ".join(f"{n} {name}" for name, n in counts.items() if n)
    print(
        f"\n{len(rows)} nodes: {summary}"
        + (f" (not checked: {', '.join(tools)})" if tools else "")
    )
    return 1 if any(r.level >= ERROR for r in rows) else 0


def _wait_s(text: str) -> float:
    value = float(text)
    if value < 2.0:
        raise argparse.ArgumentTypeError(
            f"--wait {text}: at least 2 s (each node reports once a second, and the doctor must "
            "see its counter advance)"
        )
    return value


def add_parser(sub, formatter) -> None:
    p = sub.add_parser(
        "doctor",
        help="the running graph's health: every node OK, WARN or ERROR, and why",
        description=__doc__.split("\n\n", 2)[2],
        formatter_class=formatter,
    )
    p.add_argument(
        "--wait",
        type=_wait_s,
        default=4.0,
        help="wall seconds to listen to /diagnostics before judging (at least 2)",
    )
    p.set_defaults(fn=cmd_doctor)
