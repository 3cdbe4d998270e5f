"""Do two recorded runs make the same decisions at the same sim times, and does this checkout's
policy reproduce every recorded choice from the bag's own inputs?

    python scripts/same_decisions.py BAG_A BAG_B [--weights config/policy/learned.yaml]
        [--within S]

For each bag: every /policy/decision replayed through a fresh policy_node (the sarsa policy,
``--weights``, no learning) on the /beliefs, /odom and /tasks it names (``PolicyNode.replay``).
Then the two bags' decisions side by side: the chosen command's label and sim time, the first
place they part. Prints one JSON object; exit 0 when both bags replay exactly and their
decision sequences agree (the same labels in the same order; with ``--within S``, each pair's
sim times within S seconds too), 1 otherwise. The graph is paced by the wall clock, so two runs
of one checkout agree in sim time only to within how late each process saw the clock, and the
world's answer to a command sent a little later compounds it (up to 2 s over 80 sim s between
two runs at rtf 2, docs/decisions.md 103); the gaps are printed either way.
"""

from __future__ import annotations

import argparse
import json
import math
import sys
from pathlib import Path

import rclpy
from errand_interfaces.msg import BeliefArray, OfficeMap, PolicyDecision, TaskQueue
from nav_msgs.msg import Odometry
from rclpy.parameter import Parameter
from rclpy.serialization import deserialize_message

from errand.bags import iter_messages
from errand_ros.convert.marker_msgs import command_label
from errand_ros.convert.robot_msgs import command_msg
from errand_ros.convert.stamps_frames import to_sec

ROOT = Path(__file__).resolve().parents[1]
CLASSES = {"/beliefs": BeliefArray, "/odom": Odometry, "/tasks": TaskQueue}


def read(bag: Path):
    by_stamp = {name: {} for name in CLASSES}
    decisions, office = [], None
    for topic, _, data, _, _ in iter_messages(bag, {*CLASSES, "/policy/decision", "/office"}):
        if topic == "/office":
            office = deserialize_message(data, OfficeMap)
        elif topic == "/policy/decision":
            decisions.append(deserialize_message(data, PolicyDecision))
        else:
            m = deserialize_message(data, CLASSES[topic])
            by_stamp[topic][(m.header.stamp.sec, m.header.stamp.nanosec)] = m
    return office, decisions, by_stamp


def replayed(bag: Path, weights: Path) -> tuple[list[tuple[float, str]], int]:
    """The bag's decisions as (sim time, label), and how many a fresh node reproduces."""
    from errand_ros.nodes.policy_node import PolicyNode

    office, decisions, by_stamp = read(bag)
    ctx = rclpy.Context()
    rclpy.init(context=ctx)
    same = 0
    try:
        params = [Parameter("policy", value="sarsa"), Parameter("weights", value=str(weights))]
        node = PolicyNode(context=ctx, parameter_overrides=params)
        node._on_office(office)
        for d in decisions:
            key = lambda s: (s.sec, s.nanosec)  # noqa: E731
            again = node.replay(
                by_stamp["/beliefs"][key(d.beliefs_stamp)],
                by_stamp["/odom"][key(d.odom_stamp)],
                by_stamp["/tasks"][key(d.tasks_stamp)],
                list(d.task_ids), list(d.held), to_sec(d.header.stamp),
            )  # fmt: skip
            mine = command_msg(again.chosen, d.header.stamp)
            same += command_label(mine) == command_label(d.chosen)
        node.destroy_node()
    finally:
        rclpy.try_shutdown(context=ctx)
    return [(round(to_sec(d.header.stamp), 3), command_label(d.chosen)) for d in decisions], same


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("bag_a", type=Path)
    ap.add_argument("bag_b", type=Path)
    ap.add_argument("--weights", type=Path, default=ROOT / "config" / "policy" / "learned.yaml")
    ap.add_argument("--within", type=float, default=math.inf, help="sim seconds (default: any)")
    a = ap.parse_args(argv)
    (da, ra), (db, rb) = replayed(a.bag_a, a.weights), replayed(a.bag_b, a.weights)
    n = min(len(da), len(db))
    same = lambda x, y: x[1] == y[1] and abs(x[0] - y[0]) <= a.within  # noqa: E731
    parted = next((i for i in range(n) if not same(da[i], db[i])), None)
    out = {
        "a": {"bag": str(a.bag_a), "decisions": len(da), "replayed_same": ra},
        "b": {"bag": str(a.bag_b), "decisions": len(db), "replayed_same": rb},
        "within_s": None if math.isinf(a.within) else a.within,
        "common_prefix": n if parted is None else parted,
        "max_time_gap_s": max((abs(x[0] - y[0]) for x, y in zip(da, db)), default=0.0),
        "same_labels": all(x[1] == y[1] for x, y in zip(da, db)) and len(da) == len(db),
        "first_difference": None if parted is None else {"a": da[parted], "b": db[parted]},
        "decisions_a": da,
        "decisions_b": db,
    }
    print(json.dumps(out, indent=1))
    ok = ra == len(da) and rb == len(db) and parted is None and len(da) == len(db)
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
