"""Health on /diagnostics (errand_ros.health: diagnostics, node_reports) and ``errand doctor``'s
judgement of what it heard (errand_ros.health.doctor), without processes."""

import pytest
from builtin_interfaces.msg import Time
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus, KeyValue
from rclpy.node import Node
from rclpy.parameter import Parameter
from rosgraph_msgs.msg import Clock

from errand_ros import graph
from errand_ros.health.doctor import Heard, Row, hear, judge, table
from errand_ros.health.diagnostics import (
    ERROR,
    OK,
    WARN,
    Health,
    Rate,
    Recent,
    Report,
    lag_s,
    text,
)
from errand_ros.health.node_reports import LAG_WARN_S, lagging
from errand_ros.nodes.sim_node import SimNode
from errand_ros.nodes.tracker_node import TrackerNode


def listen(harness):
    """Every DiagnosticArray on /diagnostics, from a node of the harness."""
    node = harness.add(Node("listener", context=harness.context))
    got = []
    node.create_subscription(DiagnosticArray, "/diagnostics", got.append, graph.latched(50))
    return got


def statuses(got, name):
    return [s for m in got for s in m.status if s.hardware_id == name]


def values(status) -> dict:
    return {kv.key: kv.value for kv in status.values}


class FakeClock:
    def __init__(self):
        self.t = 100.0

    def __call__(self):
        return self.t


def test_reports_carry_the_figures_and_a_counter_that_advances_while_sim_time_stands(harness):
    worker = harness.add(
        Node(
            "worker",
            context=harness.context,
            parameter_overrides=[Parameter("use_sim_time", value=True)],
        )
    )
    figures = {"rate_hz": 2.5, "queue": 3, "lag_s": None}
    Health(worker, lambda: Report(WARN, "slow", figures), period_s=0.2)
    clock = harness.add(Node("clock", context=harness.context))
    pub = clock.create_publisher(Clock, "/clock", graph.CLOCK)

    def at_42():  # sim time stands at 42 s (one /clock, then none)
        if worker.get_clock().now().nanoseconds != 42 * 10**9:
            pub.publish(Clock(clock=Time(sec=42)))
            return False
        return True

    assert harness.spin_until(at_42, 20.0)
    got = listen(harness)
    assert harness.spin_until(lambda: len(statuses(got, "worker")) >= 4, 20.0)
    reports = statuses(got, "worker")
    counters = [int(values(s)["reports"]) for s in reports]
    assert counters == sorted(set(counters)), counters  # strictly increasing
    last = reports[-1]
    assert last.name == "errand/worker" and last.level == bytes([WARN])
    assert last.message == "slow"
    assert {k: values(last)[k] for k in figures} == {"rate_hz": "2.5", "queue": "3", "lag_s": "-"}
    # Stamped with the node's clock (sim time), which stood still: the timer is the wall's.
    stamps = [m.header.stamp.sec for m in got if m.status[0].hardware_id == "worker"]
    assert stamps[-3:] == [42, 42, 42]


def test_a_peer_is_seen_until_it_stops_cleanly(harness):
    a = harness.add(Node("a", context=harness.context))
    b = harness.add(Node("b", context=harness.context))
    Health(a, lambda: Report(), period_s=0.2)
    hb = Health(b, lambda: Report(), period_s=0.2)
    got = listen(harness)
    assert harness.spin_until(lambda: any("seen/b" in values(s) for s in statuses(got, "a")), 20.0)
    age = float(next(values(s) for s in statuses(got, "a") if "seen/b" in values(s))["seen/b"])
    assert 0.0 <= age < 5.0
    hb.stop()
    n = len(got)
    assert harness.spin_until(
        lambda: [s for m in got[n:] for s in m.status if s.hardware_id == "a"][1:], 20.0
    )
    assert "seen/b" not in values(statuses(got, "a")[-1])
    assert values(statuses(got, "b")[-1])["stopped"] == "true"


def test_a_report_that_fails_is_an_error_with_the_reason(harness):
    node = harness.add(Node("broken", context=harness.context))
    Health(node, lambda: 1 / 0, period_s=0.2)
    got = listen(harness)
    assert harness.spin_until(lambda: statuses(got, "broken"), 20.0)
    s = statuses(got, "broken")[0]
    assert s.level == bytes([ERROR]) and "ZeroDivisionError" in s.message


def test_rate_is_events_per_wall_second_over_the_window():
    clock, n = FakeClock(), [0]
    rate = Rate(lambda: n[0], window_s=5.0, clock=clock)
    assert rate.sample() is None
    for _ in range(10):  # 10 events a second
        clock.t += 1.0
        n[0] += 10
        r = rate.sample()
    assert r == pytest.approx(10.0)
    for _ in range(3):  # it stops: the window still holds two busy seconds
        clock.t += 1.0
        r = rate.sample()
    assert r == pytest.approx(4.0)


def test_a_lag_warns_only_when_it_lasted_the_whole_window():
    clock = FakeClock()
    lag = Recent(window_s=5.0, clock=clock)
    for value in (0.2, 0.5, LAG_WARN_S + 20, 0.3):  # one spike: not trouble
        lag.add(value)
        clock.t += 1.0
    assert lagging(lag, "beliefs") == ""
    for value in range(6):  # behind, and further behind, for 6 s
        lag.add(LAG_WARN_S + 2 + value)
        clock.t += 1.0
    assert lagging(lag, "beliefs").startswith(f"beliefs at least {LAG_WARN_S + 3:.1f} s behind")


def test_lag_is_the_node_clock_minus_the_stamp(harness):
    node = harness.add(Node("lagging", context=harness.context))
    now = node.get_clock().now().nanoseconds * 1e-9
    assert lag_s(node, None) is None
    assert lag_s(node, now - 2.0) == pytest.approx(2.0, abs=0.5)
    assert text(0.12345) == "0.123" and text(2.0) == "2" and text(None) == "-"


def test_the_nodes_report_their_own_figures(harness):
    tracker = harness.add(TrackerNode(context=harness.context))
    r = tracker.health.report()
    assert (r.level, r.message) == (OK, "waiting for /office")
    assert {"observations_per_s", "lag_s", "update_ms", "particles"} <= set(r.values)
    sim = harness.add(
        SimNode(
            context=harness.context,
            parameter_overrides=[Parameter("real_time_factor", value=5.0)],
        )
    )
    assert sim.health.report().message == "waiting to start"
    harness.spin_until(lambda: sim.world.t > 0.5)
    sim.health.report()
    harness.spin_until(lambda: sim.world.t > 1.5)
    r = sim.health.report()
    assert r.level == OK and r.message.startswith("real-time factor")
    assert float(r.values["rtf"]) > 0 and r.values["rtf_requested"] == 5.0


# The doctor's judgement, from DiagnosticStatus messages as they arrive.


def status(name, counter, level=OK, message="ok", **more):
    kvs = {"rate_hz": "2", **more, "reports": str(counter)}
    return DiagnosticStatus(
        level=bytes([level]),
        name=f"errand/{name}",
        message=message,
        hardware_id=name,
        values=[KeyValue(key=k.replace("__", "/"), value=v) for k, v in kvs.items()],
    )


def heard_of(*statuses_):
    heard = {}
    for s in statuses_:
        hear(heard, s)
    return heard


def test_the_doctor_hears_first_and_last_counter_and_skips_other_diagnostics():
    other = DiagnosticStatus(name="motor_driver", hardware_id="motor")
    heard = heard_of(status("sim", 7), other, status("sim", 8, WARN, "slow"))
    assert heard == {"sim": Heard("7", "8", WARN, "slow", {"rate_hz": "2", "reports": "8"})}


@pytest.mark.parametrize(
    "reports, nodes, expected",
    [
        # fresh: the level the node reports (STALE counts as ERROR)
        ([("sim", 1), ("sim", 2)], ["sim"], [("sim", OK, "ok")]),
        ([("sim", 1), ("sim", 3, WARN, "slow")], ["sim"], [("sim", WARN, "slow")]),
        ([("sim", 1), ("sim", 2, 3, "stale")], ["sim"], [("sim", ERROR, "stale")]),
        # a latched last report that did not advance: stopped or hung
        ([("sim", 5), ("sim", 5)], ["sim"], [("sim", ERROR, "no new /diagnostics in 4.0 s")]),
        # a respawned node starts counting again: that is an advance
        ([("task_queue", 57), ("task_queue", 1)], [], [("task_queue", OK, "ok")]),
        # on the graph, never heard from
        ([], ["teleop"], [("teleop", ERROR, "no /diagnostics in 4.0 s")]),
        # the command line's own nodes are not checked
        ([], ["errand_doctor_12", "errand_task_cli_7"], []),
    ],
)
def test_the_doctor_judges_fresh_stale_and_missing_reports(reports, nodes, expected):
    rows = judge(nodes, heard_of(*(status(*r) for r in reports)), 4.0)
    assert [(r.node, r.level) for r in rows] == [(n, level) for n, level, _ in expected]
    for row, (_, _, message) in zip(rows, expected):
        assert row.message.startswith(message), row.message


def test_a_node_only_its_peers_know_is_an_error_naming_who_heard_it_last():
    # A stopped (SIGSTOP) tracker: never discovered by the doctor; sim and policy knew it.
    heard = heard_of(
        status("sim", 1, seen__tracker="30.0", seen__policy="0.5"),
        status("sim", 2, seen__tracker="31.0", seen__policy="0.4"),
        status("policy", 4, seen__tracker="25.5"),
        status("policy", 5, seen__tracker="26.5"),
    )
    rows = {r.node: r for r in judge(["sim", "policy"], heard, 4.0)}
    assert rows["sim"].level == rows["policy"].level == OK
    assert rows["tracker"].level == ERROR
    assert "policy last heard from it 26.5 s ago" in rows["tracker"].message
    assert "seen/" not in rows["sim"].figures and "rate_hz=2" in rows["sim"].figures


def test_the_doctor_reads_what_health_writes(harness):
    node = harness.add(Node("tracker", context=harness.context))
    health = Health(node, lambda: Report(WARN, "behind", {"lag_s": 12.5}))
    heard = {}
    for _ in range(2):
        health.reports += 1
        hear(heard, health.status(Report(WARN, "behind", {"lag_s": 12.5})))
    [row] = judge(["tracker"], heard, 4.0)
    assert row == Row("tracker", WARN, "behind", "lag_s=12.5")
    assert table([row]).splitlines()[1].split() == ["tracker", "WARN", "behind", "lag_s=12.5"]
