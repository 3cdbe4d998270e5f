"""POUCT's model against hand-worked cases, the search against the obvious answer, and its
parameters refused with the name and the range."""

from types import SimpleNamespace

import numpy as np
import pytest

from errand.policy import TaskView
from errand.policy.core import DELIVER, MOVE_TO, PICK_UP
from errand.policy.pouct import BeliefRollout, Model, MacroAction, PouctConfig, PouctPolicy
from errand.policy.pouct import INIT_VALUE, INIT_VISITS, Seen, State, returns_mean
from errand.tracking.models import EntityPrior
from line_office import GEO, STAY, state

CONFIG = PouctConfig(num_sims=2000, planning_time_s=0.0, speed_mps=1.0, turn_s=4.0,
                     handle_s=1.0, step_s=2.0, cost_per_s=1.0)  # fmt: skip
CERTAIN = {"cup": np.array([0.0, 1.0, 0.0]), "ann": np.array([0.0, 0.0, 1.0])}


def model_of(beliefs=CERTAIN, held=(), people=None, config=CONFIG):
    policy = PouctPolicy(GEO, people or {"ann": STAY}, config, rng=np.random.default_rng(1))
    problem = policy.problem(state(beliefs, held))
    return policy, problem, Model(problem, config, np.random.default_rng(2))


def action(problem, kind, region):
    return next(a for a in problem.actions if a.kind == kind and a.region == region)


def test_a_pick_up_where_the_object_is_takes_its_drive_and_the_hand():
    _, problem, model = model_of()
    s = State(-1, -1, (1, 2), frozenset({0}))  # the cup in b, ann in c, the robot at a
    s2, o, r, n = model.sample(s, action(problem, PICK_UP, 1))
    # 2 (step) + 8 m at 1 m/s + 1 (hand) = 11 s: the approach sees the cup as it drives, no look
    assert (s2.held, s2.at, o.ok, r, n) == (0, 1, True, -11.0, 1)
    assert o.seen == (-1, -1)  # the cup is in hand; ann in c, 8 m beyond the camera's range


def test_a_pick_up_where_the_object_is_not_looks_twice_and_fails():
    _, problem, model = model_of({"cup": np.array([0.5, 0.0, 0.5]), **{"ann": CERTAIN["ann"]}})
    s = State(-1, -1, (2, 2), frozenset({0}))  # the cup is in c, the robot tries a, where it is
    s2, o, r, _ = model.sample(s, action(problem, PICK_UP, 0))  # c is 16 m off: never seen
    assert (s2.held, s2.at, o.ok) == (-1, 0, False)
    assert r == -(2 + 0 + 2 * 4 + 1)


def test_an_act_finds_its_entity_where_it_sees_it_on_the_way_and_ends_there():
    _, problem, model = model_of({"cup": np.array([0.5, 0.0, 0.5]), **{"ann": CERTAIN["ann"]}})
    assert problem.p_find(-1, 2, 1) == 1.0 and problem.p_find(-1, 0, 2) == 0.0
    s = State(-1, -1, (1, 2), frozenset({0}))  # the cup is in b, on the way from a to c
    s2, o, r, _ = model.sample(s, action(problem, PICK_UP, 2))
    assert (s2.held, s2.at, o.ok) == (0, 1, True)
    assert r == -(2 + 16 + 1)  # the drive to c is what the model charges


def test_a_delivery_to_the_person_where_she_is_earns_the_priority_and_ends_the_task():
    _, problem, model = model_of(held=("cup",))
    s = State(1, 0, (2,), frozenset({0}))  # holding the cup at b; ann in c
    s2, o, r, _ = model.sample(s, action(problem, DELIVER, 2))
    assert (s2.held, s2.open, o.ok) == (-1, frozenset(), True)
    assert r == pytest.approx(5.0 - (2 + 8 + 1))
    s3, _, r3, n3 = model.sample(s2, action(problem, DELIVER, 2))  # nothing left to do
    assert (s3, r3, n3) == (s2, 0.0, 1)


def test_people_move_by_their_matrix_over_the_actions_duration():
    walks = EntityPrior("ann", np.array([0.0, 0.0, 1.0]), np.array([[0.0, 1.0, 0.0]] * 3), 1.0)
    config = PouctConfig(num_sims=10, planning_time_s=0.0, move_sees=1.0, speed_mps=1.0)
    _, problem, model = model_of(people={"ann": walks}, config=config)
    s = State(-1, -1, (1, 2), frozenset({0}))
    s2, o, _, _ = model.sample(s, action(problem, MOVE_TO, 1))  # P^n: ann is in b after any n
    assert s2.locs == (1, 1) and o.seen == (1, 1)  # a move that sees all there (move_sees = 1)


def test_with_a_certain_belief_and_a_large_budget_it_takes_the_oracles_action():
    """One task, the cup certainly in b and ann in c: the oracle's route is PICK_UP @ b, then
    DELIVER @ c; so is POUCT's first choice (no move first: a move costs its own step)."""
    policy = PouctPolicy(GEO, {"ann": STAY}, CONFIG, rng=np.random.default_rng(3))
    d = policy.decide(state(CERTAIN))
    assert (d.chosen.type, d.chosen.region, d.chosen.object_id) == (PICK_UP, "b", "cup")
    assert d.contributions["names"] == ["value", "visits"]
    visits = [v[1] for v in d.contributions["values"]]
    assert sum(visits) > 1000 and d.think_s > 0
    held = PouctPolicy(GEO, {"ann": STAY}, CONFIG, rng=np.random.default_rng(3))
    d2 = held.decide(state(CERTAIN, held=("cup",), tasks=(TaskView(1, "cup", "ann", 5.0, True),)))
    assert (d2.chosen.type, d2.chosen.region) == (DELIVER, "c")


def test_a_num_sims_budget_gives_the_same_decisions_for_a_seed():
    beliefs = {"cup": np.array([0.4, 0.3, 0.3]), "ann": np.array([0.2, 0.3, 0.5])}
    config = PouctConfig(num_sims=300, planning_time_s=0.0)
    a, b = (PouctPolicy(GEO, {"ann": STAY}, config, rng=np.random.default_rng(9)).decide(
        state(beliefs)) for _ in range(2))  # fmt: skip
    assert a.chosen == b.chosen and np.array_equal(a.scores, b.scores, equal_nan=True)


def test_with_a_seed_the_kth_decision_draws_from_the_seed_and_k_alone():
    """A graph run and a headless one (or a restarted node) search alike at their k-th decision
    on the same belief, whatever came before."""
    beliefs = {"cup": np.array([0.4, 0.3, 0.3]), "ann": np.array([0.2, 0.3, 0.5])}
    other = {"cup": np.array([0.1, 0.1, 0.8]), "ann": np.array([0.6, 0.3, 0.1])}
    config = PouctConfig(num_sims=300, planning_time_s=0.0)
    fresh = PouctPolicy(GEO, {"ann": STAY}, config, seed=4)
    fresh.decide(state(beliefs))  # decision 0
    second_a = fresh.decide(state(beliefs))  # decision 1 after a decision 0 on this belief
    used = PouctPolicy(GEO, {"ann": STAY}, config, seed=4, rng=np.random.default_rng(77))
    used.decide(state(other))  # decision 0 on another belief, from another generator
    second_b = used.decide(state(beliefs))
    assert np.array_equal(second_a.scores, second_b.scores, equal_nan=True)
    first = PouctPolicy(GEO, {"ann": STAY}, config, seed=4).decide(state(beliefs))
    assert not np.array_equal(first.scores, second_a.scores, equal_nan=True)  # k is drawn on


@pytest.mark.parametrize("kw,reason", [
    ({"planning_time_s": -1.0}, "planning_time_s=-1.0 is out of range [0, 60]"),
    ({"max_depth": 0}, "max_depth=0 is out of range [1, 200]"),
    ({"num_particles": 0}, "num_particles=0 is out of range [1, 100000]"),
    ({"exploration_const": -1.0}, "exploration_const=-1.0 is out of range"),
    ({"rollout": "greedy"}, "rollout='greedy': expected one of manual, belief, random"),
    ({"planning_time_s": 0.0, "num_sims": -1}, "give a budget"),
])  # fmt: skip
def test_bad_parameters_are_refused_with_the_name_and_the_range(kw, reason):
    with pytest.raises(ValueError) as err:
        PouctConfig(**kw)
    assert reason in str(err.value)


def test_a_move_to_where_the_robot_stands_is_no_candidate():
    _, problem, _ = model_of()
    moves = [a.region for a in problem.actions if a.kind == MOVE_TO]
    assert 0 in problem.here and 1 in moves and 2 in moves
    policy = PouctPolicy(GEO, {"ann": STAY}, PouctConfig(num_sims=200, planning_time_s=0.0),
                         rng=np.random.default_rng(0))  # fmt: skip
    d = policy.decide(state(CERTAIN))
    assert all(not (c.type == MOVE_TO and c.region == "a") for c in d.candidates)
    assert isinstance(problem.actions[0], MacroAction)


def test_the_belief_rollout_serves_by_the_belief_not_by_the_state_it_is_given():
    beliefs = {"cup": np.array([0.2, 0.5, 0.3]), "ann": CERTAIN["ann"]}  # likeliest b, then c
    policy, problem, _ = model_of(beliefs)
    roll = BeliefRollout(problem, policy.order(state(beliefs), problem))
    s = State(-1, -1, (2, 2), frozenset({0}))  # the cup is really in c
    b, c = action(problem, PICK_UP, 1), action(problem, PICK_UP, 2)
    assert roll.rollout(s, ()) == b  # the manual rule on the state would go to c at once
    looked_in_b = ((b, Seen(False, (-1, -1))),)
    assert roll.rollout(s, looked_in_b) == c  # looked in b and did not see it: the next likeliest
    seen_in_c = ((action(problem, MOVE_TO, 2), Seen(True, (2, -1))),)
    assert roll.rollout(State(2, -1, (2, 2), frozenset({0})), seen_in_c) == c
    seen_in_a = ((action(problem, MOVE_TO, 0), Seen(True, (0, -1))),)  # a sighting wins
    assert roll.rollout(s, seen_in_a) == action(problem, PICK_UP, 0)


def test_a_root_actions_value_is_the_mean_of_its_real_returns_and_its_visits_the_sims():
    """The decision reports the mean of each root action's returns, so no action is valued above
    the best route's return (the pick-up at b, then the delivery at c: 2 + 8 + 1 s, then
    2 + 8 + 1 s, the priority 5 earned), as one pulled towards an initial value of 0 would be;
    and the simulations each action took, which sum to the budget."""
    policy = PouctPolicy(GEO, {"ann": STAY}, CONFIG, rng=np.random.default_rng(3))
    d = policy.decide(state(CERTAIN))
    values = [v for v, n in d.contributions["values"] if n > 0]
    assert len(values) > 2 and max(values) <= 5.0 - 22.0 + 1e-3
    # the first simulation makes the root and rolls out from it, through no action
    assert sum(v[1] for v in d.contributions["values"]) == CONFIG.num_sims - 1
    assert all(np.isnan(v) == (n == 0) for v, n in d.contributions["values"])


def test_returns_mean_leaves_out_the_nodes_initial_visits():
    n0, v0 = INIT_VISITS, INIT_VALUE
    node = SimpleNamespace(num_visits=n0 + 2, value=(n0 * v0 - 30.0 - 30.0) / (n0 + 2))
    assert returns_mean(node) == pytest.approx(-30.0)
    assert np.isnan(returns_mean(SimpleNamespace(num_visits=n0, value=v0)))
