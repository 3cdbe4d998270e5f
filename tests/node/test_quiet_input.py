"""QuietInput: a subscription rebuilt when nothing arrives while the sim clock runs, and left
alone while the clock stands, before the first message, and just after the process resumes."""

import pytest
from rclpy.parameter import Parameter

from errand_ros import quiet_input
from errand_ros.nodes.observation_node import ObservationNode
from errand_ros.nodes.sim_node import SimNode
from errand_ros.nodes.tracker_node import TrackerNode
from errand_ros.params.descriptors import ParameterError


class FakeNode:
    """The little of rclpy's Node that QuietInput uses, with a clock the test sets."""

    def __init__(self):
        self.sim_ns = 0
        self.destroyed = []
        self.warnings = []
        node = self

        class _Now:
            @property
            def nanoseconds(self):
                return node.sim_ns

        class _Clock:
            def now(self):
                return _Now()

        class _Logger:
            def warn(self, text):
                node.warnings.append(text)

        self._clock, self._logger = _Clock(), _Logger()

    def get_clock(self):
        return self._clock

    def get_logger(self):
        return self._logger

    def create_timer(self, *args, **kwargs):
        return None

    def destroy_subscription(self, sub):
        self.destroyed.append(sub)


@pytest.fixture
def watched(monkeypatch):
    """A QuietInput on a FakeNode (after 3 s, ticks every 0.5 s), its wall clock in ``wall``."""
    wall = {"t": 100.0}
    made = []
    monkeypatch.setattr(quiet_input.time, "monotonic", lambda: wall["t"])
    monkeypatch.setattr(
        quiet_input.graph, "subscribe", lambda *a: made.append(object()) or made[-1]
    )
    node = FakeNode()
    got = []
    q = quiet_input.QuietInput(node, "/observations", got.append, 50, after_s=3.0)

    def run(wall_s, sim_s, tick_s=0.5):
        """Tick every ``tick_s`` wall seconds for ``wall_s``, the sim clock running ``sim_s``."""
        steps = round(wall_s / tick_s)
        for _ in range(steps):
            wall["t"] += tick_s
            node.sim_ns += round(sim_s / steps * 1e9)
            q._tick()

    return q, node, run, made, got


def test_nothing_is_rebuilt_before_the_first_message(watched):
    q, node, run, made, _ = watched
    run(10.0, 10.0)
    assert q.rebuilt == 0 and len(made) == 1


def test_a_quiet_input_is_rebuilt_while_the_clock_runs_and_the_wait_doubles(watched):
    q, node, run, made, got = watched
    q._on_message("m")
    assert got == ["m"]
    run(2.5, 2.5)
    assert q.rebuilt == 0
    run(0.5, 0.5)  # 3 s quiet
    assert q.rebuilt == 1 and node.destroyed == [made[0]] and q.subscription is made[1]
    assert "no /observations for 3.0 s" in node.warnings[0]
    run(5.5, 5.5)
    assert q.rebuilt == 1  # 6 s now
    run(0.5, 0.5)
    assert q.rebuilt == 2
    q._on_message("n")  # a message sets the wait back to 3 s
    run(3.0, 3.0)
    assert q.rebuilt == 3 and got == ["m", "n"]


def test_an_input_that_rebuilds_do_not_bring_back_is_lost_and_a_message_resets_the_count(
    monkeypatch,
):
    wall = {"t": 100.0}
    monkeypatch.setattr(quiet_input.time, "monotonic", lambda: wall["t"])
    monkeypatch.setattr(quiet_input.graph, "subscribe", lambda *a: object())
    node, lost = FakeNode(), []
    q = quiet_input.QuietInput(node, "/observations", print, 50, after_s=3.0, on_lost=lost.append)

    def run(wall_s):
        for _ in range(round(wall_s / 0.5)):
            wall["t"] += 0.5
            node.sim_ns += round(0.5e9)
            q._tick()

    q._on_message("m")
    run(3.0 + 6.0)  # rebuilt after 3 s, then after 6 s more
    assert q.rebuilt == quiet_input.LOST_AFTER == 2 and lost == []
    q._on_message("n")  # a message: rebuilds in a row start again from none
    run(3.0 + 6.0 + 11.5)
    assert q.rebuilt == 4 and lost == []
    run(0.5)  # the wait after the second rebuild in a row has passed: lost, not rebuilt
    assert q.rebuilt == 4 and lost == [12.0]


def test_a_standing_clock_rebuilds_nothing(watched):
    q, _, run, _, _ = watched
    q._on_message("m")
    run(30.0, 0.5)  # a paused sim, or an ended bag
    assert q.rebuilt == 0


def test_a_late_tick_gives_a_resumed_process_its_wait_again(watched):
    q, _, run, _, _ = watched
    q._on_message("m")
    run(20.0, 100.0, tick_s=20.0)  # stopped for 20 s, then one late tick
    assert q.rebuilt == 0
    run(2.5, 2.5)
    assert q.rebuilt == 0
    run(0.5, 0.5)
    assert q.rebuilt == 1


def test_after_s_zero_never_rebuilds(monkeypatch):
    monkeypatch.setattr(quiet_input.graph, "subscribe", lambda *a: object())
    timers = []
    node = FakeNode()
    node.create_timer = lambda *a, **k: timers.append(a)
    quiet_input.QuietInput(node, "/observations", print, 50, after_s=0.0)
    assert timers == []


def test_the_tracker_rebuilds_its_observations_when_they_stop_and_takes_them_again(harness):
    """In-process: the observation node is removed while the sim runs, the tracker rebuilds its
    subscription; a new observation node's /observations reach the rebuilt one."""
    harness.add(
        SimNode(
            context=harness.context,
            parameter_overrides=[Parameter("real_time_factor", value=5.0)],
        )
    )
    obs = harness.add(ObservationNode(context=harness.context))
    tracker = harness.add(
        TrackerNode(
            context=harness.context,
            parameter_overrides=[
                Parameter("particles_per_entity", value=200),
                Parameter("resubscribe_after_s", value=1.0),
            ],
        )
    )
    assert harness.spin_until(lambda: tracker.observations_taken >= 3, 60.0)
    assert tracker.observations.rebuilt == 0
    harness.executor.remove_node(obs)
    harness.nodes.remove(obs)
    obs.destroy_node()
    assert harness.spin_until(lambda: tracker.observations.rebuilt >= 1, 60.0)
    taken = tracker.observations_taken
    harness.add(ObservationNode(context=harness.context))
    assert harness.spin_until(lambda: tracker.observations_taken >= taken + 3, 60.0)


@pytest.mark.parametrize("value", [-1.0, 61.0])
def test_resubscribe_after_s_out_of_range_is_refused_naming_it(context, value):
    with pytest.raises(ParameterError, match="resubscribe_after_s"):
        TrackerNode(
            context=context, parameter_overrides=[Parameter("resubscribe_after_s", value=value)]
        )
