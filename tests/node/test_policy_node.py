"""policy_node in-process: its codes, its parameters, and a decision over DDS."""

import pytest
import rclpy
from errand_interfaces.msg import (
    Belief,
    BeliefArray,
    Handover,
    PolicyDecision,
    RobotCommand,
    RobotEvent,
    RobotState,
    Task,
    TaskQueue,
)
from errand_interfaces.action import Command
from nav_msgs.msg import Odometry
from office_sim import CONFIG_DIR
from rclpy.action import ActionServer
from rclpy.parameter import Parameter

import numpy as np

from errand import policy
from errand.policy.features import FEATURES
from errand.policy.weights import save_weights
from errand_ros import graph
from errand_ros.convert.office_msgs import office_msg
from errand_ros.convert.stamps_frames import constant_names, to_sec, to_time
from errand_ros.nodes.policy_node import PolicyNode
from errand_ros.params.descriptors import ParameterError
from office_sim import make_world

#: The shipped weights (the guided planner's guide).
WEIGHTS = CONFIG_DIR / "policy" / "learned.yaml"


def test_the_policys_action_and_event_codes_are_the_message_constants():
    assert {policy.ACTION_NAMES[k]: k for k in policy.ACTION_NAMES} == {
        n: v for v, n in constant_names(RobotCommand).items() if n != "STOP"
    }
    events = {n: v for v, n in constant_names(RobotEvent).items()}
    assert events == {n: getattr(policy, f"EVENT_{n}") for n in events}


@pytest.mark.parametrize(
    "name,value,reason",
    [
        ("believe", 0.0, "'believe' = 0.0 is out of range [0.01, 1.0]"),
        (
            "policy",
            "oracle",
            "'policy' = 'oracle' is not one of {manual, sarsa, pouct, rollout, guided}",
        ),
        ("shaped_reward.failed", float("nan"), "shaped_reward.failed"),
        ("smoothing", "nu", "'smoothing' = 'nu' is not one of {k, mu}"),
        ("mu", 1.0, "'mu' = 1.0"),
    ],
)
def test_bad_parameters_are_refused_at_start(context, name, value, reason):
    with pytest.raises(ParameterError) as err:
        PolicyNode(context=context, parameter_overrides=[Parameter(name, value=value)])
    assert reason in str(err.value)


def serve_commands(node, commands: list) -> ActionServer:
    """A /robot/command action server on ``node`` that keeps every goal's command in
    ``commands`` and ends it at once (the policy learns a command's end from /robot/events,
    which each test publishes itself)."""

    def accepted(handle):
        commands.append(handle.request.command)
        handle.execute()

    def execute(handle):
        handle.succeed()
        return Command.Result()

    return ActionServer(node, Command, "/robot/command", execute_callback=execute,
                        handle_accepted_callback=accepted)  # fmt: skip


def serve_one_task(harness, node, robot=None, hear=True):
    """Publish to ``node`` the default office, beliefs certain of the mug in kitchen_counter and
    everyone else in lab_desk, an odometry, the robot's state (``robot``, default: idle, empty
    hands), then a queue of one task (mug -> alice); return the lists of commands (the
    /robot/command goals) and /policy/decision messages that fill as it decides. The publishing
    node, "world", is the robot: it serves the /robot/command action (with ``hear`` false, not
    yet)."""
    w = make_world("default", seed=0)
    office = office_msg(w, to_time(0.0))
    src = harness.add(rclpy.create_node("world", context=harness.context))
    pubs = {t: src.create_publisher(graph.TOPICS[t].msg_class, t, graph.TOPICS[t].qos)
            for t in ("/office", "/beliefs", "/tasks", "/odom", "/robot/state")}  # fmt: skip
    commands, decisions = [], []
    if hear:
        src.server = serve_commands(src, commands)
    src.create_subscription(PolicyDecision, "/policy/decision", decisions.append, 10)
    names = [r.name for r in office.regions]
    beliefs = BeliefArray()
    for e in office.entities:
        p = [0.0] * len(names)
        p[names.index("kitchen_counter" if e.id == "mug" else "lab_desk")] = 1.0
        beliefs.beliefs.append(Belief(entity_id=e.id, region_probabilities=p))
    assert harness.spin_until(lambda: pubs["/tasks"].get_subscription_count() == 1)
    robot = robot or RobotState(carry_capacity=1)
    for topic, msg in (("/office", office), ("/beliefs", beliefs), ("/odom", Odometry()),
                       ("/robot/state", robot)):  # fmt: skip
        pubs[topic].publish(msg)
    harness.spin_until(
        lambda: None not in (node.beliefs, node.regions, node.agent, node.robot.state)
    )
    pubs["/tasks"].publish(
        TaskQueue(tasks=[Task(id=1, object_id="mug", person_id="alice", priority=3.0)])
    )
    return commands, decisions


def test_an_open_task_gets_a_command_and_a_decision_with_every_candidate(harness):
    node = harness.add(PolicyNode(context=harness.context))
    commands, decisions = serve_one_task(harness, node)
    assert harness.spin_until(lambda: commands and decisions)
    cmd, d = commands[0], decisions[0]
    assert (cmd.type, cmd.object_id, cmd.region, cmd.task_id) == (
        RobotCommand.PICK_UP,
        "mug",
        "kitchen_counter",
        1,
    )
    assert d.chosen.command_id == cmd.command_id == 1 and len(d.candidates) == 1
    assert d.candidates[0].q == pytest.approx(1.0)
    # No second command while the first runs.
    harness.spin_until(lambda: len(commands) > 1, timeout_s=1.0)
    assert len(commands) == 1


def sarsa_params(path):
    return [Parameter("policy", value="sarsa"), Parameter("weights", value=str(path))]


@pytest.mark.parametrize(
    "content,reason",
    [
        (None, "no such weights file"),
        ({"features": list(FEATURES), "weights": [1.0, 2.0]}, "2 weights, expected"),
        ({"features": list(FEATURES), "weights": [float("nan")] * len(FEATURES)}, "not finite"),
    ],
)
def test_a_bad_weights_file_is_refused_at_start_with_the_reason(
    context, tmp_path, content, reason
):
    import yaml

    path = tmp_path / "w.yaml"
    if content is not None:
        path.write_text(yaml.safe_dump(content))
    with pytest.raises(ParameterError) as err:
        PolicyNode(context=context, parameter_overrides=sarsa_params(path))
    assert "parameter 'weights'" in str(err.value) and reason in str(err.value)
    with pytest.raises(ParameterError, match="'weights' is empty"):
        PolicyNode(context=context, parameter_overrides=sarsa_params(""))


def test_the_shaped_reward_file_is_loaded_or_refused_at_start(context, tmp_path):
    import yaml

    good = tmp_path / "r.yaml"
    good.write_text(yaml.safe_dump({"reward": {"ros__parameters": {
        "states": ["kitchen_counter/seek", "done"], "reward_mean": [0.5, 1.0]}}}))  # fmt: skip
    node = PolicyNode(context=context, parameter_overrides=[
        Parameter("shaped_reward.file", value=str(good)),
        Parameter("shaped_reward.scale", value=4.0)])  # fmt: skip
    try:
        sr = node.reward.state_reward
        assert sr.scale == 4.0 and sr.values == {"kitchen_counter/seek": 0.5, "done": 1.0}
    finally:
        node.destroy_node()
    for path, reason in ((tmp_path / "none.yaml", "none.yaml"),
                         (tmp_path / "w.yaml", "ros__parameters: missing")):  # fmt: skip
        if path.name == "w.yaml":
            path.write_text(yaml.safe_dump({"reward": {"states": []}}))
        with pytest.raises(ParameterError) as err:
            PolicyNode(
                context=context,
                parameter_overrides=[Parameter("shaped_reward.file", value=str(path))],
            )
        assert "parameter 'shaped_reward.file'" in str(err.value) and reason in str(err.value)


@pytest.mark.parametrize("form", ["raw", "centred"])
def test_the_sarsa_policy_decides_with_every_candidates_feature_terms(harness, tmp_path, form):
    """The same weights in either Q form (decision 75) choose the same; each names its own
    features' terms."""
    from errand.policy.features import ADV_FEATURES, MEAN_FEATURES, RAW_FEATURES, to_centred

    weights = np.zeros(len(FEATURES))
    weights[FEATURES.index("p_entity_act")] = 5.0  # act where the entity is believed
    weights[FEATURES.index("distance")] = -1.0
    names = RAW_FEATURES if form == "raw" else MEAN_FEATURES + ADV_FEATURES
    path = save_weights(tmp_path / "w.yaml", weights if form == "raw" else to_centred(weights))
    node = harness.add(PolicyNode(context=harness.context, parameter_overrides=sarsa_params(path)))
    _, decisions = serve_one_task(harness, node)
    assert harness.spin_until(lambda: decisions)
    d = decisions[0]
    assert list(d.feature_names) == list(names)
    assert (d.chosen.type, d.chosen.region) == (RobotCommand.PICK_UP, "kitchen_counter")
    for c in d.candidates:
        assert len(c.contributions) == len(names)
        assert sum(c.contributions) == pytest.approx(c.q)
    assert max(c.q for c in d.candidates) == d.candidates[d.chosen_index].q


def learning_node_with_a_fake_tracker(harness, tmp_path, *extra):
    """A learning sarsa node (zero weights, parameters ``extra``) and a fake tracker whose
    /tracker/smoothed_at answers put every entity in lab_desk; returns (node, the stamps asked
    about, a /robot/events publisher)."""
    from errand_interfaces.srv import SmoothedBeliefs

    path = save_weights(tmp_path / "w.yaml", np.zeros(len(FEATURES)))
    params = sarsa_params(path) + [Parameter("learning", value=True), *extra]
    node = harness.add(PolicyNode(context=harness.context, parameter_overrides=params))
    asked = []

    def answer(request, response):
        asked.append(to_sec(request.stamp))
        names = list(node.regions[0])
        response.found = True
        for e in node.beliefs.beliefs:
            p = [0.0] * len(names)
            p[names.index("lab_desk")] = 1.0
            response.beliefs.beliefs.append(Belief(entity_id=e.entity_id, region_probabilities=p))
        return response

    tracker = harness.add(rclpy.create_node("fake_tracker", context=harness.context))
    tracker.create_service(SmoothedBeliefs, "/tracker/smoothed_at", answer)
    events = tracker.create_publisher(
        RobotEvent, "/robot/events", graph.TOPICS["/robot/events"].qos
    )
    return node, asked, events


def test_learning_asks_the_tracker_for_the_smoothed_belief_of_the_decision_k_back(
    harness, tmp_path
):
    """With k = 1 the second decision's backup needs the first decision's state smoothed: the
    node asks /tracker/smoothed_at for the first decision's stamp before deciding, and the learner
    records phi on the answer (here: the mug in lab_desk, where the filtered belief said
    kitchen_counter)."""
    node, asked, events = learning_node_with_a_fake_tracker(
        harness, tmp_path, Parameter("k", value=1)
    )
    commands, decisions = serve_one_task(harness, node)
    assert harness.spin_until(lambda: decisions)
    assert not asked  # the first decision has no decision k back
    first = to_sec(decisions[0].header.stamp)
    events.publish(RobotEvent(type=RobotEvent.FAILED, command_id=commands[0].command_id))
    assert harness.spin_until(lambda: len(decisions) >= 2)
    assert asked == [pytest.approx(first)]
    step = node.agent.policy.learner.steps[0]
    assert step.t == pytest.approx(first) and step.action.region == "kitchen_counter"
    assert step.phi[FEATURES.index("p_entity")] == 0.0  # the answer's, not the filtered 1.0


def test_mu_smoothing_asks_the_tracker_for_every_decision_in_the_window(harness, tmp_path):
    """smoothing:=mu: before each decision the node asks /tracker/smoothed_at for every earlier
    decision in the traces' window, and the learner re-estimates them on the answers."""
    node, asked, events = learning_node_with_a_fake_tracker(
        harness, tmp_path, Parameter("smoothing", value="mu")
    )
    commands, decisions = serve_one_task(harness, node)
    assert harness.spin_until(lambda: decisions)
    assert not asked
    for n in (2, 3):
        events.publish(RobotEvent(type=RobotEvent.FAILED, command_id=commands[-1].command_id))
        assert harness.spin_until(lambda: len(decisions) >= n)
    stamps = [to_sec(d.header.stamp) for d in decisions]
    # before decision 2: decision 1's stamp; before decision 3: decisions 1 and 2's
    assert sorted(asked) == pytest.approx(sorted([stamps[0], stamps[0], stamps[1]]))
    first = node.agent.policy.learner.steps[0]
    assert first.t == pytest.approx(stamps[0])
    assert first.phi[FEATURES.index("p_entity")] == 0.0  # re-estimated on the answer
    assert len(node.agent.policy.learner.td_errors) == 2  # two one-step backups so far


def test_a_policy_decides_only_once_the_robot_serves_its_commands(harness):
    """DDS discovery is two-sided: a node that has just come up may hear the robot's latched
    state before the robot's action server has matched its client, and a goal sent then would
    be lost, its agent waiting on it for ever. The node neither decides nor sends until the
    robot serves the /robot/command action; then command 1 comes."""
    node = harness.add(PolicyNode(context=harness.context))
    commands, decisions = serve_one_task(harness, node, hear=False)
    assert not harness.spin_until(lambda: decisions, timeout_s=2.0)
    world = next(n for n in harness.nodes if n.get_name() == "world")
    world.server = serve_commands(world, commands)
    assert harness.spin_until(lambda: commands and decisions)
    assert (commands[0].command_id, commands[0].type) == (1, RobotCommand.PICK_UP)
    assert len(decisions) == 1


def test_a_restarted_policy_takes_over_the_running_command_and_what_the_robot_holds(harness):
    """A policy node that starts while the robot runs command 7 (sent by the node it replaces)
    and holds the mug waits for command 7 to end, then delivers the mug, as command 8."""
    node = harness.add(PolicyNode(context=harness.context))
    running = RobotState(held=["mug"], running_id=7, running_type=RobotCommand.MOVE_TO,
                         last_command_id=7, carry_capacity=1)  # fmt: skip
    commands, decisions = serve_one_task(harness, node, running)
    assert not harness.spin_until(lambda: commands, timeout_s=2.0)  # command 7 still runs
    src = harness.add(rclpy.create_node("robot", context=harness.context))
    events = src.create_publisher(RobotEvent, "/robot/events", graph.TOPICS["/robot/events"].qos)
    assert harness.spin_until(lambda: events.get_subscription_count() >= 1)
    events.publish(RobotEvent(type=RobotEvent.DONE, command_id=7, held=["mug"]))
    assert harness.spin_until(lambda: commands and decisions)
    c = commands[0]
    assert (c.command_id, c.type, c.object_id, c.person_id) == (8, RobotCommand.DELIVER, "mug",
                                                                 "alice")  # fmt: skip
    assert list(decisions[0].held) == ["mug"]


def test_a_command_the_robot_refused_is_not_sent_again_in_the_same_state(harness):
    """The only candidate, PICK_UP mug @ kitchen_counter, is refused: the node sends nothing
    more (it decides every 0.5 sim s while idle) until the robot's state changes."""
    node = harness.add(PolicyNode(context=harness.context))
    commands, decisions = serve_one_task(harness, node)
    assert harness.spin_until(lambda: commands)
    src = harness.add(rclpy.create_node("robot", context=harness.context))
    events = src.create_publisher(RobotEvent, "/robot/events", graph.TOPICS["/robot/events"].qos)
    state = src.create_publisher(RobotState, "/robot/state", graph.TOPICS["/robot/state"].qos)
    assert harness.spin_until(lambda: events.get_subscription_count() >= 1)
    first = commands[0]
    assert first.type == RobotCommand.PICK_UP and first.region == "kitchen_counter"
    events.publish(RobotEvent(type=RobotEvent.FAILED, command_id=first.command_id,
                              command_type=first.type, object_id="mug", refused=True,
                              reason="hands full (holding folder)"))  # fmt: skip
    assert not harness.spin_until(lambda: len(commands) >= 2, timeout_s=3.0)
    # The robot's state changes (here: it hands something over): the command may be tried again.
    handed = RobotState(carry_capacity=1, last_command_id=first.command_id)
    handed.header.stamp = to_time(1.0)
    handed.handovers.append(Handover(object_id="stapler", person_id="carol"))
    state.publish(handed)
    assert harness.spin_until(lambda: len(commands) >= 2)
    assert (commands[1].type, commands[1].region) == (first.type, first.region)
    assert commands[1].command_id == first.command_id + 1


def test_the_pouct_policy_plans_on_the_beliefs_and_shows_every_candidates_value_and_visits(
    harness,
):
    params = [Parameter("policy", value="pouct"), Parameter("pouct.num_sims", value=300),
              Parameter("pouct.planning_time_s", value=0.0)]  # fmt: skip
    node = harness.add(PolicyNode(context=harness.context, parameter_overrides=params))
    commands, decisions = serve_one_task(harness, node)
    assert harness.spin_until(lambda: commands and decisions)
    d = decisions[0]
    assert list(d.feature_names) == ["value", "visits"]
    visits = [int(c.contributions[1]) for c in d.candidates]
    assert sum(visits) >= 250  # the root's share of 300 simulations
    # Beliefs certain of the mug in kitchen_counter: it picks it up there.
    assert (commands[0].type, commands[0].object_id, commands[0].region) == (
        RobotCommand.PICK_UP,
        "mug",
        "kitchen_counter",
    )


def test_the_rollout_policy_simulates_every_candidate_and_shows_its_value(harness):
    params = [Parameter("policy", value="rollout"), Parameter("rollout.num_samples", value=8),
              Parameter("rollout.planning_time_s", value=0.0)]  # fmt: skip
    node = harness.add(PolicyNode(context=harness.context, parameter_overrides=params))
    commands, decisions = serve_one_task(harness, node)
    assert harness.spin_until(lambda: commands and decisions)
    d = decisions[0]
    assert list(d.feature_names) == ["value", "samples"]
    assert all(int(c.contributions[1]) == 8 for c in d.candidates)
    assert (commands[0].type, commands[0].object_id, commands[0].region) == (
        RobotCommand.PICK_UP,
        "mug",
        "kitchen_counter",
    )


def test_the_guided_planner_shows_the_learned_q_beside_the_search(harness):
    params = [Parameter("policy", value="guided"), Parameter("weights", value=str(WEIGHTS)),
              Parameter("pouct.num_sims", value=60), Parameter("guided.top", value=2)]  # fmt: skip
    node = harness.add(PolicyNode(context=harness.context, parameter_overrides=params))
    commands, decisions = serve_one_task(harness, node)
    assert harness.spin_until(lambda: commands and decisions)
    d = decisions[0]
    assert list(d.feature_names) == ["prior_q", "value", "visits"]
    searched = [c for c in d.candidates if int(c.contributions[2]) > 0]
    assert 1 <= len(searched) <= 3 and sum(int(c.contributions[2]) for c in d.candidates) == 59
    assert d.candidates[d.chosen_index] in searched


def test_the_guided_planner_needs_weights(context):
    with pytest.raises(ParameterError) as err:
        PolicyNode(context=context, parameter_overrides=[Parameter("policy", value="guided")])
    assert "parameter 'weights' is empty: policy guided needs a file" in str(err.value)


def test_bad_rollout_parameters_are_refused_at_start(context):
    params = [Parameter("policy", value="rollout"), Parameter("rollout.num_samples", value=0)]
    with pytest.raises(ParameterError) as err:
        PolicyNode(context=context, parameter_overrides=params)
    assert "'rollout.num_samples' = 0 is out of range [1, 100000]" in str(err.value)


@pytest.mark.parametrize("name,value,reason", [
    ("pouct.max_depth", 0, "'pouct.max_depth' = 0 is out of range [1, 200]"),
    ("pouct.rollout", "greedy",
     "'pouct.rollout' = 'greedy' is not one of {manual, belief, random}"),
    ("pouct.exploration_const", -1.0, "'pouct.exploration_const' = -1.0 is out of range"),
])  # fmt: skip
def test_bad_pouct_parameters_are_refused_at_start(context, name, value, reason):
    params = [Parameter("policy", value="pouct"), Parameter(name, value=value)]
    with pytest.raises(ParameterError) as err:
        PolicyNode(context=context, parameter_overrides=params)
    assert reason in str(err.value)


@pytest.mark.parametrize(
    "param,trained,expected",
    [("", {"state_mode": "belief"}, "belief"), ("", {}, "most_likely"),
     ("most_likely", {"state_mode": "belief"}, "most_likely")],
)  # fmt: skip
def test_the_state_mode_is_the_weights_files_unless_the_parameter_names_one(
    harness, tmp_path, param, trained, expected
):
    path = save_weights(tmp_path / "w.yaml", np.zeros(len(FEATURES)), trained)
    params = sarsa_params(path) + ([Parameter("state_mode", value=param)] if param else [])
    node = harness.add(PolicyNode(context=harness.context, parameter_overrides=params))
    assert node.config.spec.sarsa.state_mode == expected


def test_the_weights_files_act_min_gates_the_graphs_policy_as_it_does_headless(harness, tmp_path):
    path = save_weights(tmp_path / "w.yaml", np.zeros(len(FEATURES)), {"act_min": 0.5})
    node = harness.add(PolicyNode(context=harness.context, parameter_overrides=sarsa_params(path)))
    assert node.config.spec.sarsa.act_min == 0.5


@pytest.mark.parametrize("recheck,how", [(1.0, 1), (0.0, 0)])
def test_a_planner_thinking_ahead_plans_the_next_decision_while_the_command_runs(
    harness, recheck, how
):
    """ahead.enabled: while PICK_UP mug runs the node plans for its outcomes; when it ends
    picked up, the plan for that outcome stands (a re-check that takes any drift) or the planner
    searches again (a re-check that takes none), and either way delivers the mug to alice."""
    params = [Parameter("policy", value="guided"), Parameter("weights", value=str(WEIGHTS)),
              Parameter("pouct.num_sims", value=40), Parameter("ahead.enabled", value=True),
              Parameter("ahead.recheck_tv", value=recheck)]  # fmt: skip
    node = harness.add(PolicyNode(context=harness.context, parameter_overrides=params))
    commands, decisions = serve_one_task(harness, node)
    assert harness.spin_until(lambda: commands and decisions)
    assert commands[0].type == RobotCommand.PICK_UP
    assert harness.spin_until(lambda: node.agent.policy.plans)  # planned for the outcomes
    src = harness.add(rclpy.create_node("robot", context=harness.context))
    events = src.create_publisher(RobotEvent, "/robot/events", graph.TOPICS["/robot/events"].qos)
    state = src.create_publisher(RobotState, "/robot/state", graph.TOPICS["/robot/state"].qos)
    assert harness.spin_until(lambda: events.get_subscription_count() >= 1)
    ended = RobotEvent(type=RobotEvent.PICKED_UP, command_id=commands[0].command_id,
                       command_type=RobotCommand.PICK_UP, object_id="mug",
                       held=["mug"])  # fmt: skip
    ended.header.stamp = to_time(12.0)
    events.publish(ended)
    held = RobotState(held=["mug"], carry_capacity=1, last_command_id=commands[0].command_id)
    held.header.stamp = to_time(12.0)
    state.publish(held)
    assert harness.spin_until(lambda: len(commands) >= 2)
    c = commands[1]
    assert (c.type, c.object_id, c.person_id, c.region) == (
        RobotCommand.DELIVER, "mug", "alice", "lab_desk"
    )  # fmt: skip
    assert node.agent.last_decision.contributions["ahead"] == how


def test_thinking_ahead_is_refused_for_a_policy_that_does_not_plan(context):
    with pytest.raises(ParameterError) as err:
        PolicyNode(context=context, parameter_overrides=[Parameter("ahead.enabled", value=True)])
    assert "parameter 'ahead.enabled' = true: policy manual does not plan" in str(err.value)


def test_decision_latency_counts_from_the_event_or_from_when_work_came_after_a_wait(monkeypatch):
    from errand_ros.nodes import standing

    wall = {"t": 100.0}
    monkeypatch.setattr(standing.time, "perf_counter", lambda: wall["t"])
    s = standing.Standing()
    s.ended()
    wall["t"] += 0.02
    assert s.work_at_hand(True) and s.sent() == " (20.00 ms after the event)"
    s.ended()  # the robot's last task done: nothing to decide on for a minute
    assert not s.work_at_hand(False)
    wall["t"] += 60.0
    assert not s.work_at_hand(False)
    wall["t"] += 1.0  # a task comes
    assert s.work_at_hand(True)
    wall["t"] += 0.015
    assert s.work_at_hand(True) and s.sent() == " (15.00 ms after the event)"
    assert s.ms == [pytest.approx(20.0), pytest.approx(15.0)]
