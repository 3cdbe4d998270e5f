"""The delivery task's abstract MDP (errand.rewards.task_mdp) and the shaped reward the policy
earns from it."""

from types import SimpleNamespace

import numpy as np
import pytest
import yaml

from errand.policy import Reward
from errand.policy.core import DELIVER, MOVE_TO, PICK_UP, Action, TaskView
from errand.rewards.task_mdp import (
    DONE,
    StateReward,
    abstract_action,
    abstract_state,
    delivery_mdp,
    region_graph_distances,
)
from errand.mdp import MDPError, value_iteration


def office():
    """Two rooms a door joins: a, b in room 1, c in room 2; an object likely at b, a person
    at c."""
    reg = lambda n, room, x: SimpleNamespace(name=n, room=room, mean=np.array([x, 0.0]))  # noqa: E731
    regions = (reg("a", "r1", 0.0), reg("b", "r1", 4.0), reg("c", "r2", 10.0))
    door = SimpleNamespace(rooms=("r1", "r2"), centre=np.array([6.0, 0.0]))
    return SimpleNamespace(
        regions=regions,
        doors=(door,),
        objects=(SimpleNamespace(prior=np.array([0.1, 0.9, 0.0])),),
        people=(SimpleNamespace(prior=np.array([0.0, 0.0, 1.0])),),
    )


def test_the_region_graph_goes_through_doors():
    D = region_graph_distances(office())
    assert D[0, 1] == pytest.approx(4.0) and D[1, 2] == pytest.approx(6.0)
    assert D[0, 2] == pytest.approx(10.0)


def test_the_abstract_mdp_picks_up_where_objects_are_and_delivers_where_people_are():
    mdp = delivery_mdp(office())
    assert mdp.states == ("a/seek", "b/seek", "c/seek", "a/carry", "b/carry", "c/carry", DONE)
    assert mdp.actions == ("go_a", "go_b", "go_c", "pick_up", "deliver")
    assert np.allclose(mdp.P.sum(axis=2), 1.0)
    s = mdp.states.index
    a = mdp.actions.index
    assert mdp.P[a("pick_up"), s("b/seek"), s("b/carry")] == pytest.approx(0.9)
    assert mdp.P[a("deliver"), s("c/carry"), s(DONE)] == pytest.approx(1.0)
    assert mdp.P[a("go_b"), s("a/seek"), s("b/seek")] == pytest.approx(1 / (1 + 4 / 5))
    assert mdp.P[:, s(DONE), s(DONE)] == pytest.approx(np.ones(5))
    _, pi = value_iteration(mdp, mdp.reward)
    assert [mdp.actions[pi[s(x)]] for x in ("a/seek", "b/seek", "b/carry", "c/carry")] == [
        "go_b", "pick_up", "go_c", "deliver"]  # fmt: skip


def policy_state(xy, held=()):
    return SimpleNamespace(robot_xy=np.array(xy), region_names=("a", "b", "c"),
                           region_means=np.array([[0, 0], [4, 0], [10, 0]]), held=held,
                           tasks=(TaskView(1, "mug", "alice", 2.0),))  # fmt: skip


def test_the_robots_state_and_action_map_to_the_abstraction():
    here = policy_state([3.6, 0.2])
    assert abstract_state(here) == "b/seek"
    assert abstract_state(policy_state([9, 0], held=("mug",))) == "c/carry"
    assert abstract_state(policy_state([9, 0], held=("pen",))) == "c/seek"  # not a task's
    assert abstract_state(here, delivered=True) == DONE
    assert abstract_action(here, Action(PICK_UP, "b", "mug")) == "pick_up"
    assert abstract_action(here, Action(PICK_UP, "a", "mug")) == "go_a"  # drives there first
    assert abstract_action(here, Action(DELIVER, "c", "mug", "alice")) == "go_c"
    assert abstract_action(here, Action(MOVE_TO, "c")) == "go_c"


def write_reward(tmp_path, params):
    path = tmp_path / "r.yaml"
    path.write_text(yaml.safe_dump({"reward": {"ros__parameters": params}}))
    return path


def test_the_policys_reward_adds_the_trained_reward_of_the_state_reached(tmp_path):
    path = write_reward(tmp_path, {"states": ["b/seek", "c/carry", DONE],
                                   "reward_mean": [0.5, 0.8, 1.0]})  # fmt: skip
    sr = StateReward.load(path, scale=10.0)
    r = Reward(cost_per_s=1.0, state_reward=sr)
    assert r(3.0, (), (), policy_state([4, 0])) == pytest.approx(-3.0 + 5.0)
    assert r(3.0, (), (), policy_state([0, 0])) == pytest.approx(-3.0)  # a/seek: not in the file
    assert r(3.0, (2.0,), (), policy_state([9, 0])) == pytest.approx(-1.0 + 10.0)  # delivered
    assert r(3.0, (2.0,), ()) == pytest.approx(-1.0 + 10.0)  # the episode's end
    assert Reward()(3.0, (), (), policy_state([4, 0])) == pytest.approx(-3.0)
    assert sr.missing_regions(["a", "b"]) == ["a"]  # another office's region earns 0


@pytest.mark.parametrize(
    "params,reason",
    [
        ({"states": ["a"], "reward_mean": [1.0, 2.0]}, "must be lists of one length"),
        ({"states": ["a"], "reward_mean": [float("nan")]}, "reward_mean: not finite"),
        (None, "ros__parameters: missing"),
    ],
)
def test_a_bad_reward_file_is_refused_with_the_reason(tmp_path, params, reason):
    path = write_reward(tmp_path, params)
    with pytest.raises(MDPError, match=reason):
        StateReward.load(path)
