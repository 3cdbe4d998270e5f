"""Bayesian IRL (thesis ch. 2): GridWalk and PolicyWalk sample the exact posterior; PolicyWalk
solves the MDP only when its policy stops being optimal."""

import numpy as np
import pytest

from errand.rewards.birl import (
    PolicyInverse,
    RewardGrid,
    Sampler,
    exact_posterior,
    log_likelihood,
    make_prior,
    sample_posterior,
)
from errand.mdp import MDP, policy_evaluation, random_mdp, value_iteration


def tiny_mdp():
    # Three states on a line; 'left' and 'right' move with probability 0.8, else stay.
    P = np.zeros((2, 3, 3))
    for s in range(3):
        left, right = max(0, s - 1), min(2, s + 1)
        P[0, s, left] += 0.8
        P[0, s, s] += 0.2
        P[1, s, right] += 0.8
        P[1, s, s] += 0.2
    return MDP(("s0", "s1", "s2"), ("left", "right"), P, 0.9, lattice=(1, 3))


DEMOS = [(0, 1), (1, 1), (0, 1), (2, 1)]  # the expert goes right


def tv_to_exact(post, Rs, p):
    flat = post.samples.reshape(-1, post.samples.shape[-1])
    index = {tuple(r): i for i, r in enumerate(Rs)}
    counts = np.zeros(len(Rs))
    for r in flat:
        counts[index[tuple(r)]] += 1
    return 0.5 * np.abs(counts / counts.sum() - p).sum()


@pytest.mark.parametrize("sampler", ["gridwalk", "policywalk"])
@pytest.mark.parametrize("prior", ["uniform", "ising"])
def test_both_samplers_are_within_0_05_total_variation_of_the_exact_posterior(sampler, prior):
    mdp, grid = tiny_mdp(), RewardGrid(-1.0, 1.0, 1.0)
    Rs, p = exact_posterior(mdp, DEMOS, grid, prior, alpha=2.0)
    assert len(Rs) == 27 and p.max() < 0.5  # a spread posterior, not a point
    post = sample_posterior(mdp, DEMOS, grid, prior, sampler, alpha=2.0, steps=12000, chains=4,
                            burn_in=500, seed=3)  # fmt: skip
    assert tv_to_exact(post, Rs, p) < 0.05
    assert np.all(post.r_hat() < 1.05) and np.all(post.ess() > 500)


def test_the_normaliser_is_kept_a_constant_q_shift_changes_nothing():
    Q = np.array([[1.0, 2.0], [0.5, -1.0]])
    demos = np.array([[0, 1], [1, 0]])
    assert log_likelihood(Q + 10.0, demos, 1.5) == pytest.approx(log_likelihood(Q, demos, 1.5))
    assert log_likelihood(Q, demos, 1.5) < 0.0


def test_policywalk_solves_only_when_its_policy_stops_being_optimal():
    rng = np.random.default_rng(0)
    mdp = random_mdp(20, 3, rng, gamma=0.9)
    demos = np.array([[s, int(rng.integers(3))] for s in range(20)])
    grid = RewardGrid(-1.0, 1.0, 0.25)
    ch = Sampler(mdp, demos, grid, make_prior("uniform", grid), 1.0, "policywalk",
                 np.random.default_rng(1))  # fmt: skip
    checked = solved = 0
    for _ in range(400):
        before, kept_R = ch.solves, ch.R
        ch.last_proposal = None
        ch.step()
        if ch.last_proposal is None:  # stepped off the grid: nothing proposed
            assert ch.solves == before
            continue
        R, pi = ch.last_proposal, ch.last_pi
        V_star, _ = value_iteration(mdp, R)
        optimal = np.allclose(policy_evaluation(mdp, R, pi), V_star, atol=1e-7)
        assert ch.solves == before + (0 if optimal else 1), (kept_R, R)
        checked += 1
        solved += not optimal
    assert checked > 300 and 0 < solved < checked  # both cases were exercised
    grid_ch = Sampler(mdp, demos, grid, make_prior("uniform", grid), 1.0, "gridwalk",
                      np.random.default_rng(1))  # fmt: skip
    for _ in range(50):
        grid_ch.step()
    assert grid_ch.solves > 40  # GridWalk solves for every proposal on the grid


def test_bad_sampler_settings_are_refused():
    mdp, grid = tiny_mdp(), RewardGrid(-1.0, 1.0, 1.0)
    with pytest.raises(ValueError, match="unknown prior 'cauchy'"):
        make_prior("cauchy", grid)
    with pytest.raises(ValueError, match="no demonstrations"):
        Sampler(mdp, [], grid, make_prior("uniform", grid))
    with pytest.raises(ValueError, match="step 3.0 is out of range"):
        RewardGrid(-1.0, 1.0, 3.0)


def test_a_policys_inverse_from_low_rank_updates_is_the_inverse():
    rng = np.random.default_rng(5)
    N = 60
    mdp = random_mdp(N, 4, rng, gamma=0.9)
    pi = rng.integers(4, size=N)
    inv = PolicyInverse.of(mdp, pi)
    woodbury = 0
    for step in range(150):  # past REFRESH updates in a row
        k = int(rng.integers(1, 12))  # over N / 8 states: inverted anew
        pi = pi.copy()
        pi[rng.choice(N, size=k, replace=False)] = rng.integers(4, size=k)
        nxt = inv.for_policy(pi)
        woodbury += nxt.updates == inv.updates + 1
        inv = nxt
        P_pi = mdp.P[pi, np.arange(N), :]
        np.testing.assert_allclose(inv.inv @ (np.eye(N) - 0.9 * P_pi), np.eye(N), atol=1e-9)
        R = rng.uniform(-1, 1, size=N)
        np.testing.assert_allclose(inv.inv @ R, policy_evaluation(mdp, R, pi), atol=1e-9)
    assert woodbury > 50 and inv.for_policy(pi) is inv


@pytest.mark.parametrize("n_states", [15, 64])
def test_policywalk_and_gridwalk_walk_the_same_chain_from_the_same_seed(n_states):
    """Both compute the proposal's exact Q* (PolicyWalk's Q^pi is Q* while pi stays optimal), so
    the same random draws make the same moves; PolicyWalk only solves less (at 64 states, through
    low-rank updates of its policy's inverse)."""
    rng = np.random.default_rng(7)
    mdp = random_mdp(n_states, 3, rng, gamma=0.9)
    grid = RewardGrid(-1.0, 1.0, 0.1)
    _, pi = value_iteration(mdp, rng.choice(grid.values, size=n_states))
    demos = np.array([(s, pi[s]) for s in range(n_states)])
    chains = {}
    for kind in ("policywalk", "gridwalk"):
        ch = Sampler(mdp, demos, grid, make_prior("uniform", grid), 5.0, kind,
                     np.random.default_rng(11))  # fmt: skip
        chains[kind] = (np.array([ch.step().copy() for _ in range(500)]), ch.solves)
    np.testing.assert_array_equal(chains["policywalk"][0], chains["gridwalk"][0])
    assert chains["policywalk"][1] < chains["gridwalk"][1] / 2
