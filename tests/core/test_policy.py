"""errand.policy: the manual policy's order, rewards and the shaped-reward hook; a headless
delivery episode of the default scenario."""

import numpy as np
import pytest
from simworld import CONFIG

from errand.headless import run_delivery
from errand.policy import (
    DELIVER,
    EVENT_DELIVERED,
    EVENT_PICKED_UP,
    MOVE_TO,
    PICK_UP,
    PUT_DOWN,
    ManualPolicy,
    PolicyState,
    Reward,
    ShapedReward,
    TaskView,
)
from errand.tracking import FilterConfig
from office_sim import load_scenario, make_world

REGIONS = ("a", "b", "c")


def state(beliefs, tasks, held=()):
    return PolicyState(
        0.0, np.zeros(2), REGIONS, np.zeros((3, 2)), {k: np.array(v) for k, v in beliefs.items()},
        tuple(held), tuple(tasks),
    )  # fmt: skip


BELIEFS = {
    "mug": [0.2, 0.7, 0.1],
    "book": [0.4, 0.35, 0.25],
    "alice": [0.1, 0.1, 0.8],
    "bob": [0.6, 0.3, 0.1],
}
MUG = TaskView(1, "mug", "alice", 2.0)
BOOK = TaskView(2, "book", "bob", 5.0)


def test_the_manual_policy_serves_the_highest_priority_task_in_its_most_likely_region():
    d = ManualPolicy().decide(state(BELIEFS, [MUG, BOOK]))
    # book (priority 5) first; its most likely region a has P 0.4 < 0.5: go there and look.
    assert d.chosen.type == MOVE_TO and d.chosen.region == "a" and d.chosen.task_id == 2
    assert [a.region for a in d.candidates] == ["a", "b", "c"]
    np.testing.assert_allclose(d.scores, BELIEFS["book"])


def test_the_manual_policy_picks_up_where_the_object_is_believed_then_delivers():
    d = ManualPolicy().decide(state(BELIEFS, [MUG]))
    assert (d.chosen.type, d.chosen.region, d.chosen.object_id) == (PICK_UP, "b", "mug")
    held = ManualPolicy().decide(state(BELIEFS, [BOOK, TaskView(1, "mug", "alice", 2.0, True)],
                                       held=("mug",)))  # fmt: skip
    # The held object's task comes before a higher-priority one.
    assert (held.chosen.type, held.chosen.region, held.chosen.person_id) == (
        DELIVER,
        "c",
        "alice",
    )


def test_with_no_open_task_the_manual_policy_has_nothing_to_do():
    assert ManualPolicy().decide(state(BELIEFS, [])) is None
    with pytest.raises(ValueError, match="believe=0"):
        ManualPolicy(believe=0.0)


def test_the_reward_is_priorities_minus_time_plus_the_shaped_terms():
    plain = Reward(cost_per_s=1.0)
    assert plain(12.0, [5.0], ["picked_up", "delivered"]) == pytest.approx(-7.0)
    shaped = Reward(1.0, ShapedReward(picked_up=2.5, failed=-1.0))
    assert shaped(12.0, [5.0], ["picked_up", "delivered", "failed"]) == pytest.approx(-5.5)
    with pytest.raises(ValueError, match="shaped_reward.failed=nan is not finite"):
        ShapedReward(failed=float("nan"))


def test_a_headless_episode_of_the_default_scenario_finishes_every_task():
    s = load_scenario(CONFIG / "scenarios" / "default_three_tasks.yaml")
    w = make_world("default", s, config_dir=CONFIG)
    tasks = [(t.object_id, t.person_id, t.priority) for t in s.tasks]
    shaped = Reward(1.0, ShapedReward(picked_up=3.0))
    r = run_delivery(
        w, tasks, ManualPolicy(), rng=np.random.default_rng(0), config=FilterConfig(300),
        reward=shaped, time_limit_s=900.0,
    )  # fmt: skip
    assert r.finished and all(np.isfinite(list(r.completion_s.values()))), r.outcomes
    assert sorted(r.completion_s) == [1, 2, 3] and max(r.completion_s.values()) <= r.duration_s
    assert {e.object_id for e in r.outcomes if e.type == 4} == {"mug", "stapler", "book"}
    # Every pick-up and delivery is recorded with where its entity really was, and its outcome.
    assert {a.entity for a in r.attempts if a.type == PICK_UP} == {"mug", "stapler", "book"}
    assert all(a.outcome >= 0 and a.true_region for a in r.attempts)
    assert sum(a.succeeded for a in r.attempts) == 6  # three pick-ups, three deliveries
    assert r.total_completion_s == max(r.completion_s.values())
    assert r.sum_completion_s == pytest.approx(sum(r.completion_s.values()))
    # The decisions' rewards add up to the priorities minus the time, plus 3 per pick-up.
    total = sum(d.reward for d in r.decisions[1:])
    last = r.decisions[-1].t
    delivered_before = sum(
        p for (o, _, p), t in zip(tasks, (1, 2, 3)) if r.completion_s[t] <= last
    )
    pickups_before = sum(1 for e in r.outcomes if e.type == 3 and e.t <= last)
    assert total == pytest.approx(delivered_before - last + 3.0 * pickups_before)


def test_a_headless_task_cancelled_while_carried_is_put_back_and_the_rest_delivered():
    s = load_scenario(CONFIG / "scenarios" / "default_three_tasks.yaml")
    tasks = [(t.object_id, t.person_id, t.priority) for t in s.tasks]

    def episode(cancels=()):
        w = make_world("default", s, config_dir=CONFIG)
        r = run_delivery(w, tasks, ManualPolicy(), rng=np.random.default_rng(0),
                         config=FilterConfig(300), time_limit_s=1200.0,
                         cancels=cancels)  # fmt: skip
        return w, r

    _, plain = episode()
    first = next(e for e in plain.outcomes if e.type == EVENT_PICKED_UP)
    w, r = episode([(first.object_id, first.t + 2.0)])
    assert r.finished, r.outcomes
    handed = {e.object_id for e in r.outcomes if e.type == EVENT_DELIVERED}
    assert first.object_id not in handed and handed == {o for o, _, _ in tasks} - {first.object_id}
    assert first.object_id not in {h.object_id for h in w.robot_state().handovers}
    assert w.robot_state().held == ()
    truth = {e.id: e for e in w.ground_truth()}[first.object_id]
    assert not truth.held and not truth.delivered and truth.region == first.region
    # The put-down went back to the region the object was picked from.
    puts = [d.chosen for d in r.decisions if d.chosen.type == PUT_DOWN]
    assert [(a.object_id, a.region) for a in puts] == [(first.object_id, first.region)]
