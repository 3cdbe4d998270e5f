"""Bayesian Reward Shaping (thesis ch. 4): the shaped reward keeps the original optimal policy."""

import numpy as np

from errand.rewards.brs import brs, q_learning
from errand.mdp import gridworld, q_from_v, value_iteration


def test_the_brs_mean_reward_keeps_the_original_optimal_policy_on_the_9_state_gridworld():
    g = gridworld(3, 3, gamma=0.9)  # Fig. 4.2: the goal in a corner, nothing elsewhere
    R = np.zeros(9)
    R[8] = 1.0
    V, _ = value_iteration(g, R)
    Q = q_from_v(g, R, V)
    shaped = brs(g, R, steps=3000, chains=2, burn_in=500, seed=0)
    assert shaped.posterior.acceptance_rate > 0.05
    _, pi_shaped = value_iteration(g, shaped.reward)
    optimal = np.isclose(Q[np.arange(9), pi_shaped], V, atol=1e-9)
    assert optimal[:8].all(), (shaped.reward, pi_shaped)  # every non-goal state
    assert np.count_nonzero(np.abs(shaped.reward) > 0.1) > 2  # spread, not the goal alone


def test_q_learning_with_boltzmann_exploration_learns_the_gridworld():
    g = gridworld(3, 3, gamma=0.9)
    R = np.zeros(9)
    R[8] = 1.0
    _, pi = value_iteration(g, R)
    Q, policies, steps = q_learning(g, R, 300, np.random.default_rng(0), horizon=30)
    assert len(policies) == len(steps) == 300 and steps[-1] == 300 * 30
    V, _ = value_iteration(g, R)
    Qstar = q_from_v(g, R, V)
    assert np.isclose(Qstar[np.arange(9), policies[-1]], V)[[0, 1, 3, 4]].all()
