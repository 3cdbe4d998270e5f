"""The oracle's exact search over task orders: brute force agrees on random instances, a hand-made
two-task case takes the right order, and in a simulated episode it serves a task first where the
route through it is shortest."""

import itertools

import numpy as np
import pytest

from errand.policy.spec import PolicySpec, make_policy
from errand_lab.episode import make_episode, run_episode
from errand_lab.oracle import ORACLES
from errand.policy.routes import best_order


def brute_force(first, legs):
    n = len(first)
    best = np.full(n, np.inf)
    for order in itertools.permutations(range(n)):
        t = first[order[0]] + sum(legs[a, b] for a, b in zip(order, order[1:]))
        best[order[0]] = min(best[order[0]], t)
    return best


@pytest.mark.parametrize("n", [1, 2, 3, 4, 5, 7])
@pytest.mark.parametrize("seed", [0, 1, 2])
def test_the_search_matches_brute_force_over_all_orders(n, seed):
    rng = np.random.default_rng([n, seed])
    first, legs = rng.uniform(1, 50, n), rng.uniform(1, 50, (n, n))
    total, order = best_order(first, legs)
    np.testing.assert_allclose(total, brute_force(first, legs))
    assert sorted(order) == list(range(n))
    assert first[order[0]] + sum(legs[a, b] for a, b in zip(order, order[1:])) == pytest.approx(
        total.min()
    )


def test_two_tasks_on_a_line_are_served_near_first():
    """Positions on a line: the robot at 0; task a's object at 1 and its person at 2, task b's at
    10 and 11. Serving a first: (1 + 1) + (8 + 1) = 11; b first: (10 + 1) + (10 + 1) = 22."""
    pos = {"robot": 0.0, "pa": 1.0, "qa": 2.0, "pb": 10.0, "qb": 11.0}

    def c(x, y):
        return abs(pos[x] - pos[y])

    first = np.array([c("robot", "pa") + c("pa", "qa"), c("robot", "pb") + c("pb", "qb")])
    legs = np.array([[np.inf, c("qa", "pb") + c("pb", "qb")],
                     [c("qb", "pa") + c("pa", "qa"), np.inf]])  # fmt: skip
    total, order = best_order(first, legs)
    assert order == [0, 1] and total.tolist() == [11.0, 22.0]


def test_the_oracle_delivers_a_scenario_and_is_not_slower_than_manual():
    ep = make_episode("default", seed=4, n_tasks=3)
    oracle = run_episode(ep, make_policy(PolicySpec("oracle"), ep.context),
                         rng=np.random.default_rng(4))  # fmt: skip
    ep2 = make_episode("default", seed=4, n_tasks=3)
    manual = run_episode(ep2, make_policy(PolicySpec("manual"), ep2.context),
                         rng=np.random.default_rng(4))  # fmt: skip
    assert oracle.finished and manual.finished
    assert oracle.total_s <= manual.total_s
    d = oracle.result.decisions[0]
    assert d.chosen.type in (2, 3)  # PICK_UP or DELIVER: it never needs to look first
    assert d.scores[d.chosen_index] == max(d.scores)


def test_the_oracles_halves_keep_the_manual_order_or_believe_the_tracker():
    """oracle_priority serves the manual policy's task (the highest priority) where it really
    is; belief_order orders exactly on the most likely regions (here certain and true) without
    reading the ground truth; each delivers a scenario."""
    from errand.policy import PolicyState, TaskView
    from errand.policy.manual import ManualPolicy

    for name in ORACLES:
        ep = make_episode("default", seed=4, n_tasks=3)
        policy = make_policy(PolicySpec(name), ep.context)
        assert run_episode(ep, policy, rng=np.random.default_rng(4)).finished
    ep = make_episode("default", seed=4, n_tasks=3)
    oracle, prio, belief = (make_policy(PolicySpec(n), ep.context) for n in ORACLES)
    regions = ep.world.office.regions
    truth = oracle._truth()
    tasks = tuple(TaskView(i + 1, o, p, pr) for i, (o, p, pr) in enumerate(ep.tasks))
    state = PolicyState(
        0.0, ep.world.robot_pose()[:2], tuple(r.name for r in regions),
        np.array([r.mean for r in regions]),
        {e: np.eye(len(regions))[truth[e][1]] for e in truth}, (), tasks, (),
    )  # fmt: skip
    belief._truth = None  # it reads no ground truth
    d = belief.decide(state)
    assert d.chosen.region == regions[truth[d.chosen.object_id][1]].name  # the believed region
    assert d.scores[d.chosen_index] == max(d.scores) and len(d.candidates) == len(tasks)
    first = ManualPolicy.current_task(state)
    chosen = prio.decide(state).chosen
    assert (chosen.task_id, chosen.region) == (first.id, regions[truth[first.object_id][1]].name)
    assert first.priority == max(t.priority for t in tasks)
    with pytest.raises(ValueError, match="order='any'"):
        type(oracle)(ep.world, order="any")
