"""errand.mdp: solving, evaluating, generating and reading tabular MDPs."""

import numpy as np
import pytest
import yaml

from errand.mdp import (
    MDPError,
    gridworld,
    load_mdp,
    policy_evaluation,
    policy_iteration,
    q_from_v,
    random_mdp,
    value_iteration,
)


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_value_and_policy_iteration_agree_and_v_satisfies_bellman(seed):
    rng = np.random.default_rng(seed)
    mdp = random_mdp(30, 4, rng, gamma=0.9)
    R = rng.normal(size=30)
    V, pi = value_iteration(mdp, R)
    pi2, V2, _ = policy_iteration(mdp, R)
    np.testing.assert_allclose(V, V2, atol=1e-8)
    np.testing.assert_array_equal(pi, pi2)
    Q = q_from_v(mdp, R, V2)
    np.testing.assert_allclose(Q.max(axis=1), V2, atol=1e-9)  # Bellman optimality
    # V^pi by the linear solve is the fixed point of the policy's Bellman operator.
    other = rng.integers(4, size=30)
    Vo = policy_evaluation(mdp, R, other)
    np.testing.assert_allclose(Vo, R + 0.9 * mdp.P[other, np.arange(30)] @ Vo, atol=1e-9)


def test_policy_iteration_warm_started_at_the_optimum_takes_one_iteration():
    rng = np.random.default_rng(5)
    mdp = random_mdp(50, 3, rng)
    R = rng.normal(size=50)
    pi, _, cold = policy_iteration(mdp, R)
    again, _, warm = policy_iteration(mdp, R, pi0=pi)
    assert warm == 1 < cold and np.array_equal(again, pi)


def test_a_gridworld_moves_as_asked_with_slip_and_walls_keep_it_in():
    g = gridworld(3, 3, slip=0.3)
    np.testing.assert_allclose(g.P.sum(axis=2), 1.0)
    east = g.actions.index("east")
    assert g.P[east, 0, 1] == pytest.approx(0.7)
    assert g.P[east, 0, 0] == pytest.approx(0.2)  # north and west hit the edge
    # The goal corner's reward draws the optimal policy towards it.
    R = np.zeros(9)
    R[8] = 1.0
    _, pi = value_iteration(gridworld(3, 3), R)
    assert g.actions[pi[0]] in ("south", "east") and g.actions[pi[5]] == "south"


GOOD = {
    "states": ["a", "b"],
    "actions": ["stay", "go"],
    "gamma": 0.9,
    "transitions": {"go": {"a": {"b": 1.0}, "b": {"a": 0.5, "b": 0.5}}},
    "reward": {"b": 1.0},
    "lattice": [1, 2],
}


def test_an_mdp_file_reads_with_missing_rows_staying_put(tmp_path):
    path = tmp_path / "m.yaml"
    path.write_text(yaml.safe_dump(GOOD))
    m = load_mdp(path)
    assert m.states == ("a", "b") and m.lattice == (1, 2)
    np.testing.assert_array_equal(m.P[0], np.eye(2))  # 'stay' has no rows
    np.testing.assert_array_equal(m.P[1], [[0.0, 1.0], [0.5, 0.5]])
    np.testing.assert_array_equal(m.reward, [0.0, 1.0])


@pytest.mark.parametrize(
    "change,reason",
    [
        ({"gamma": 1.5}, "gamma: 1.5 is out of range"),
        ({"transitions": {"go": {"c": {"a": 1.0}}}}, "transitions.go.c: unknown state"),
        ({"transitions": {"fly": {"a": {"a": 1.0}}}}, "transitions.fly: unknown action"),
        ({"transitions": {"go": {"a": {"a": 0.5}}}}, "probabilities sum to 0.5, not 1"),
        ({"transitions": {"go": {"a": {"a": 1.5, "b": -0.5}}}}, "transitions.go.a.b: probability"),
        ({"states": []}, "states: expected a non-empty list"),
        ({"reward": {"z": 1.0}}, "reward.z: unknown state"),
    ],
)
def test_a_bad_mdp_file_names_the_file_the_key_and_the_reason(tmp_path, change, reason):
    path = tmp_path / "bad.yaml"
    path.write_text(yaml.safe_dump({**GOOD, **change}))
    with pytest.raises(MDPError) as err:
        load_mdp(path)
    assert str(path) in str(err.value) and reason in str(err.value)
    missing = tmp_path / "missing.yaml"
    missing.write_text(yaml.safe_dump({k: v for k, v in GOOD.items() if k != "gamma"}))
    with pytest.raises(MDPError, match="gamma: missing"):
        load_mdp(missing)
