"""Thinking while the robot acts: the outcomes a command is predicted to end in, the re-check of
a plan made ahead when it ends, and what a headless episode charges for it."""

from dataclasses import replace

import numpy as np
import pytest

from errand.policy.ahead import AheadConfig, ThinkAhead, predict
from errand.policy.core import DELIVER, MOVE_TO, PICK_UP, Action
from errand.policy.pouct import PouctConfig, PouctPolicy
from errand.policy.spec import PolicySpec, make_policy
from line_office import GEO, STAY, TASK, WALKS, state

CONFIG = PouctConfig(num_sims=200, planning_time_s=0.0, speed_mps=1.0, turn_s=4.0,
                     handle_s=1.0, step_s=2.0, cost_per_s=1.0)  # fmt: skip
CUP_AT_B = {"cup": np.array([0.1, 0.8, 0.1]), "ann": np.array([0.0, 0.0, 1.0])}


def planner(people=None, config=CONFIG):
    return PouctPolicy(GEO, people or {"ann": STAY}, config, rng=np.random.default_rng(1))


def test_a_pick_up_ends_done_or_failed_after_the_models_times():
    s = state(CUP_AT_B)
    done, failed = predict(planner(), s, Action(PICK_UP, "b", "cup", task_id=1))
    assert (done.name, failed.name) == ("done", "failed")
    # 8 m at 1 m/s, the command's own 2 s and the hand's 1 s; a failed one looks twice more
    assert done.state.t == pytest.approx(11.0) and failed.state.t == pytest.approx(19.0)
    assert done.state.held == ("cup",) and done.state.tasks[0].picked_up
    assert failed.state.held == () and failed.state.beliefs["cup"][1] == 0.0
    assert failed.state.beliefs["cup"] == pytest.approx([0.5, 0.0, 0.5])
    assert np.allclose(done.state.robot_xy, GEO.means[1])


def test_a_delivery_ends_with_the_task_gone_and_people_walk_meanwhile():
    s = state(CUP_AT_B, held=("cup",), tasks=(replace(TASK, picked_up=True),))
    done, failed = predict(planner({"ann": WALKS}), s, Action(DELIVER, "c", "cup", "ann", 1))
    assert done.state.tasks == () and done.state.held == () and done.state.handed_over == ("cup",)
    # ann walks anywhere each second: after the act, she is anywhere
    assert done.state.beliefs["ann"] == pytest.approx([1 / 3] * 3)
    assert failed.state.tasks == s.tasks and failed.state.held == ("cup",)


def test_a_move_sees_the_entity_likeliest_there_or_sees_nothing():
    s = state(CUP_AT_B)
    unseen, seen = predict(planner(), s, Action(MOVE_TO, "b", duration_s=600.0))
    # not seen in b: P(b) times 1 - move_sees (0.9), renormalised
    assert unseen.state.beliefs["cup"] == pytest.approx(np.array([0.1, 0.08, 0.1]) / 0.28)
    assert unseen.state.beliefs["ann"] == pytest.approx([0.0, 0.0, 1.0])
    assert seen.state.beliefs["cup"] == pytest.approx([0.0, 1.0, 0.0])
    assert seen.state.t == unseen.state.t == pytest.approx(10.0)


def ahead(recheck=0.25, share=0.25):
    return ThinkAhead(planner(), AheadConfig(True, recheck, share))


def test_the_plan_for_the_outcome_that_happened_stands_and_costs_only_the_re_check():
    policy = ahead()
    s = state(CUP_AT_B)
    first = policy.decide(s)
    assert first.chosen.key() == (PICK_UP, "b", "cup", "")
    assert first.contributions["ahead"] == -1  # nothing was planned ahead of the first
    policy.plan_ahead(s, first.chosen)
    planned = {o.name: d.chosen.key() for o, d in policy.plans}
    assert planned["done"] == (DELIVER, "c", "cup", "ann")
    # the robot picked the cup up at b, as predicted: the plan for "done" stands
    real = replace(predict(policy.planner, s, first.chosen)[0].state, t=12.5)
    d = policy.decide(real)
    assert d.contributions["ahead"] == 1 and d.chosen.key() == planned["done"]
    assert d.t == 12.5 and not policy.plans


def test_a_plan_whose_beliefs_moved_too_far_gives_way_to_a_search_with_less_budget():
    policy = ahead(recheck=0.1, share=0.25)
    s = state(CUP_AT_B)
    policy.plan_ahead(s, Action(PICK_UP, "b", "cup", task_id=1))
    # it failed, and meanwhile ann was seen in a: her belief is far from the prediction
    failed = predict(policy.planner, s, Action(PICK_UP, "b", "cup", task_id=1))[1].state
    real = replace(failed, beliefs={**failed.beliefs, "ann": np.array([1.0, 0.0, 0.0])})
    plan = dict((o.name, d) for o, d in policy.plans)["failed"]
    assert plan.chosen.key()[0] == PICK_UP  # the plan goes on looking for the cup...
    d = policy.decide(replace(real, tasks=(TASK,)))
    # ...and stands: a pick-up concerns the cup's belief alone, which is as predicted
    assert d.contributions["ahead"] == 1
    policy.plan_ahead(s, Action(PICK_UP, "b", "cup", task_id=1))
    moved = replace(real, beliefs={**real.beliefs, "cup": np.array([0.0, 0.0, 1.0])})
    d = policy.decide(moved)
    assert d.contributions["ahead"] == 0  # the cup's belief moved: searched again
    assert policy.planner.last["sims"] == round(CONFIG.num_sims * 0.25)
    assert policy.planner.config.num_sims == CONFIG.num_sims  # the budget is restored


def test_a_plan_for_another_robot_state_never_stands():
    policy = ahead(recheck=1.0)
    s = state(CUP_AT_B)
    policy.plan_ahead(s, Action(PICK_UP, "b", "cup", task_id=1))
    # the robot holds something the predictions never had
    d = policy.decide(state(CUP_AT_B, held=("pen",)))
    assert d is None or d.contributions["ahead"] == 0


def test_thinking_ahead_is_a_planners():
    with pytest.raises(ValueError, match="policy 'manual' does not plan"):
        PolicySpec("manual", ahead=AheadConfig(enabled=True))
    with pytest.raises(ValueError, match="recheck_tv=2"):
        AheadConfig(True, recheck_tv=2.0)


class SteppedClock:
    """A wall clock that advances ``step_s`` at each reading, so what the thinking costs does not
    depend on how fast the machine running the test is."""

    def __init__(self, step_s: float):
        self.now, self.step_s = 0.0, step_s

    def perf_counter(self) -> float:
        self.now += self.step_s
        return self.now


def test_a_headless_episode_charges_only_the_thinking_ahead_that_outlasts_the_command(monkeypatch):
    """At a charge of 2000 sim s a wall second, the thinking ahead (10 ms on the stepped clock, so
    20 sim s) outlasts short commands: each decision after a command is charged its own thinking
    and what of the thinking ahead the command did not cover, no more and no less."""
    from errand.policy import ahead as ahead_module
    from errand_lab import episode as lab

    monkeypatch.setattr(ahead_module, "time", SteppedClock(0.01))

    spec = PolicySpec("pouct", pouct=PouctConfig(num_sims=30, planning_time_s=0.0),
                      ahead=AheadConfig(enabled=True), seed=4)  # fmt: skip
    ep = lab.make_episode("default", seed=4, n_tasks=2, physics_dt=0.05)
    x = 2000.0
    r = lab.run_spec(ep, spec, rng=np.random.default_rng(4), policy_rng=np.random.default_rng(0),
                     charge_thinking=x, time_limit_s=3600.0).result  # fmt: skip
    ds = r.decisions
    # every command is thought ahead of, the last one's too
    assert len(ds) >= 3 and len(r.ahead_s) == len(ds) == len(r.idle_s)
    assert {d.contributions["ahead"] for d in ds[1:]} <= {0, 1}
    for k in range(1, len(ds)):
        sent = ds[k - 1].t + r.idle_s[k - 1]  # the command went out (the next physics step)
        left = max(0.0, sent + r.ahead_s[k - 1] * x - ds[k].t)
        assert r.idle_s[k] == pytest.approx(ds[k].think_s * x + left, abs=0.12)
    assert any(r.idle_s[k] > ds[k].think_s * x + 1.0 for k in range(1, len(ds)))
    assert make_policy(spec, ep.context).name == "pouct"
