"""errand.rewards: the reward trainers of thesis ch. 2 (Bayesian IRL) and ch. 4 (Bayesian Reward
Shaping), pure numpy/scipy, on the tabular MDPs of :mod:`errand.mdp` (shared with
:mod:`errand.smoothed_rl`): ``birl`` (likelihood, priors, PolicyWalk / GridWalk), ``baselines``
(LP IRL, potential-based shaping), ``brs``, ``knowledge`` (the common-sense prior), ``games``
(Banana, Flashlight) and ``delivery`` (the robot's task as an abstract MDP)."""
