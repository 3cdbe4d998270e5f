"""errand.rewards: the reward trainers of thesis ch. 2 (Bayesian IRL) and ch. 4 (Bayesian Reward
Shaping), pure numpy/scipy, on tabular MDPs (:mod:`errand.rewards.mdp`)."""

from .mdp import (
    MDP,
    MDPError,
    gridworld,
    load_mdp,
    policy_evaluation,
    policy_iteration,
    q_from_v,
    random_mdp,
    value_iteration,
)

__all__ = [
    "MDP",
    "MDPError",
    "gridworld",
    "load_mdp",
    "policy_evaluation",
    "policy_iteration",
    "q_from_v",
    "random_mdp",
    "value_iteration",
]
