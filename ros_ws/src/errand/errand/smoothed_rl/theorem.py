"""The AMDP value bound (thesis Theorem 5.2), and the exact gap it bounds.

In an AMDP of accuracy theta (the observation is the true state with probability at least
theta) with rewards in [0, R_max], the MDP's optimal policy run on the observations,
pi(o) = pi*(o), loses at most

    (1 - theta) R_max / (1 - gamma - gamma theta + gamma^2 theta)
        = (1 - theta) R_max / ((1 - gamma)(1 - gamma theta))

of value in every state. (With D the largest loss: a right observation, probability >= theta,
loses gamma D at most from the next state on; a wrong one loses R_max / (1 - gamma) at most; so
D <= theta gamma D + (1 - theta) R_max / (1 - gamma).) :func:`observation_policy_gap` computes the
loss exactly: run on observations, pi is a stochastic policy of the hidden state,
pi(a | s) = sum_o Z[s, o] [pi*(o) = a], evaluated by a linear solve.
"""

from __future__ import annotations

import numpy as np

from ..mdp import value_iteration

from .pomdp import POMDP, check_probability


def amdp_bound(theta: float, gamma: float, r_max: float) -> float:
    theta = check_probability("theta", theta)
    return (1.0 - theta) * r_max / (1.0 - gamma - gamma * theta + gamma**2 * theta)


def observation_policy_value(pomdp: POMDP, pi_obs: np.ndarray) -> np.ndarray:
    """V (S,) of the deterministic observation policy ``pi_obs`` (one action per observation),
    exactly."""
    S, A = pomdp.n_states, pomdp.n_actions
    onehot = np.zeros((pomdp.n_obs, A))
    onehot[np.arange(pomdp.n_obs), np.asarray(pi_obs)] = 1.0
    pi = pomdp.Z @ onehot  # (S, A): pi(a | s)
    P_pi = np.einsum("sa,ast->st", pi, pomdp.mdp.P)
    R_pi = (pi * pomdp.R).sum(axis=1)
    return np.linalg.solve(np.eye(S) - pomdp.mdp.gamma * P_pi, R_pi)


def observation_policy_gap(pomdp: POMDP) -> float:
    """max_s V*(s) - V^{pi* on observations}(s); needs one observation per state."""
    V, pi_star = value_iteration(pomdp.mdp, pomdp.R)
    return float(np.max(V - observation_policy_value(pomdp, pi_star)))
