"""The baselines: Ng & Russell's LP IRL, and potential-based shaping."""

import numpy as np

from errand.rewards.baselines import lp_irl, potential_shaping
from errand.mdp import gridworld, random_mdp, value_iteration


def test_lp_irl_finds_a_reward_under_which_the_expert_is_optimal():
    g = gridworld(4, 4, gamma=0.9, slip=0.1)
    R = np.zeros(16)
    R[15] = 1.0
    _, pi = value_iteration(g, R)
    demos = [(s, int(pi[s])) for s in range(15)]
    R_hat = lp_irl(g, demos, r_max=1.0, l1=0.05)
    assert np.abs(R_hat).max() <= 1.0 + 1e-9
    _, pi_hat = value_iteration(g, R_hat)
    agree = np.mean([pi_hat[s] == a for s, a in demos])
    assert agree >= 14 / 15 and R_hat[15] == R_hat.max()  # the goal among the best states


def test_potential_based_shaping_leaves_every_optimal_policy_unchanged():
    rng = np.random.default_rng(2)
    for _ in range(5):
        mdp = random_mdp(25, 4, rng, gamma=0.9)
        R = rng.normal(size=25)
        V, pi = value_iteration(mdp, R)
        F = potential_shaping(mdp, rng.normal(scale=5.0, size=25))
        V2, pi2 = value_iteration(mdp, R[:, None] + F)
        np.testing.assert_array_equal(pi, pi2)
        assert not np.allclose(V, V2)  # the values did change
