"""Bayesian Reward Shaping (thesis ch. 4, 4.2-4.5) and the Q-learner it is measured with.

BRS treats the original reward's optimal policy as evidence about a shaped reward: the posterior
of BIRL (:mod:`errand.rewards.birl`) with demonstrations (s, pi*(s)) -- on every state, or on a
subset -- and a prior that carries what is known beforehand: the anti-ferromagnetic Ising prior
(4.3: J < 0 in :func:`errand.rewards.birl.make_prior`'s convention, H > 0 a bias towards reward)
or the domain-knowledge prior from feature relevance (4.4, :mod:`errand.rewards.knowledge`). The
shaped reward is the posterior mean; since the evidence is the original optimal policy, the mean
keeps it optimal (tested on the 9-state gridworld of Fig. 4.2) while its rewards are spread over
the state space, which is meant to speed a learner up (``bench/brs.py`` measures by how much).

:func:`q_learning` is the learner of the experiments (Fig. 4.3, 4.6): tabular Q-learning with
Boltzmann exploration over episodes from a start state.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .birl import Posterior, RewardGrid, sample_posterior
from ..mdp import MDP, policy_iteration


@dataclass
class Shaped:
    reward: np.ndarray  # (S,) the posterior mean
    posterior: Posterior
    evidence: list  # the (state, action) pairs used


def brs(mdp: MDP, reward: np.ndarray, prior: str = "ising", states=None,
        grid: RewardGrid = RewardGrid(-1.0, 1.0, 0.5), alpha: float = 5.0, steps: int = 4000,
        chains: int = 2, burn_in: int = 1000, seed: int = 0, prior_args=None,
        progress=None) -> Shaped:  # fmt: skip
    """The shaped reward of ``reward``: evidence the optimal policy on ``states`` (all if None)."""
    pi, _, _ = policy_iteration(mdp, reward)
    states = range(mdp.n_states) if states is None else states
    demos = [(int(s), int(pi[s])) for s in states]
    if prior == "ising" and prior_args is None:
        prior_args = {"J": -0.5, "H": 0.2}
    post = sample_posterior(mdp, demos, grid, prior, "policywalk", alpha, steps, chains, burn_in,
                            1, seed, prior_args, progress)  # fmt: skip
    return Shaped(post.mean, post, demos)


def q_learning(mdp: MDP, reward: np.ndarray, episodes: int, rng: np.random.Generator,
               start: int | None = 0, horizon: int = 50, temperature: float = 0.2,
               lr: float = 0.1, terminal=(),
               optimistic: bool = False) -> tuple[np.ndarray, list, list]:  # fmt: skip
    """Tabular Q-learning with Boltzmann exploration (softmax of Q / ``temperature``): episodes of
    ``horizon`` steps from ``start`` (a uniformly random state if None), ending early at a
    ``terminal`` state (an absorbing one, whose value r / (1 - gamma) is known). ``reward`` (S,)
    or (S, A) is earned in the state acted from. ``optimistic`` starts Q at max(reward) /
    (1 - gamma), the value of the best reward forever (every untried action looks worth trying),
    instead of 0. Returns Q, the greedy policy after
    each episode, and the steps taken by the end of each episode."""
    S, A = mdp.n_states, mdp.n_actions
    Rsa = np.asarray(reward, dtype=float)
    Rsa = np.broadcast_to(Rsa[:, None] if Rsa.ndim == 1 else Rsa, (S, A))
    Q = np.full((S, A), Rsa.max() / (1 - mdp.gamma) if optimistic else 0.0)
    cum = np.cumsum(mdp.P, axis=2)
    policies, steps, n = [], [], 0
    terminal = set(int(t) for t in terminal)
    for _ in range(episodes):
        s = int(rng.integers(S)) if start is None else start
        for _ in range(horizon):
            z = Q[s] / temperature
            p = np.exp(z - z.max())
            a = int(rng.choice(A, p=p / p.sum()))
            s2 = int(np.searchsorted(cum[a, s], rng.uniform() * cum[a, s, -1]))
            # a terminal state is absorbing: its value is its reward forever, r / (1 - gamma)
            v2 = Rsa[s2].max() / (1 - mdp.gamma) if s2 in terminal else Q[s2].max()
            target = Rsa[s, a] + mdp.gamma * v2
            Q[s, a] += lr * (target - Q[s, a])
            s, n = s2, n + 1
            if s in terminal:
                break
        policies.append(np.argmax(Q, axis=1))
        steps.append(n)
    return Q, policies, steps
