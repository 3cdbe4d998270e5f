"""The thesis' benchmark problems of ch. 5 and 6 as :class:`POMDP` s (Delayed Mountain Car is in
:mod:`errand.smoothed_rl.mountain_car`). docs/smoothed_rl.md gives each one's parameters.

- :func:`confounded`: two hidden states whose right action differs, observed correctly with
  probability theta (after Singh, Jaakkola and Jordan 1994; thesis Fig. 6.2);
- :func:`random_amdp`: random N-state Almost MDPs (thesis ch. 5): the observation is the state
  with probability theta, else a state drawn uniformly;
- :func:`biased_gridworld`: the 5 x 5 gridworld whose sensor, when wrong, reports the cell one step
  N, E, W or S of the true one (thesis Fig. 6.5).
"""

from __future__ import annotations

import numpy as np

from ..mdp import MDP, gridworld, random_mdp

from .pomdp import POMDP, ProblemError, check_probability

BIASES = ("N", "E", "W", "S")
_OFFSETS = {"N": (-1, 0), "E": (0, 1), "W": (0, -1), "S": (1, 0)}


def amdp_observation(n_states: int, theta: float) -> np.ndarray:
    """Z = theta I + (1 - theta) / N: the true state with probability theta, else uniform."""
    theta = check_probability("theta", theta)
    return theta * np.eye(n_states) + (1.0 - theta) / n_states


def _gamma(gamma: float) -> float:
    if not (np.isfinite(gamma) and 0.0 <= gamma < 1.0):
        raise ProblemError(f"gamma={gamma} is out of range [0, 1)")
    return float(gamma)


def confounded(theta: float, switch: float = 0.1, gamma: float = 0.9) -> POMDP:
    """States X, Y; actions x, y. Action x earns +1 in X and -1 in Y, y the reverse, so the right
    action is the hidden state's. Whatever is done, the state switches with probability
    ``switch``. The sensor reports the true state with probability theta, else either state
    at random (:func:`amdp_observation`): theta = 1 is an MDP, theta = 0 shows nothing."""
    switch = check_probability("switch", switch)
    P = np.empty((2, 2, 2))
    P[:] = [[1 - switch, switch], [switch, 1 - switch]]
    R = np.array([[1.0, -1.0], [-1.0, 1.0]])
    mdp = MDP(("X", "Y"), ("x", "y"), P, _gamma(gamma))
    return POMDP(mdp, R, amdp_observation(2, theta), np.full(2, 0.5), f"confounded(θ={theta})")


def random_amdp(
    n_states: int, theta: float, rng: np.random.Generator, n_actions: int = 4, gamma: float = 0.9,
    r_max: float = 1.0,
) -> POMDP:  # fmt: skip
    """A random MDP (``errand.mdp.random_mdp``, 3 successors per (s, a)) with rewards
    uniform in [0, r_max] per (s, a), observed as an AMDP of accuracy theta."""
    if not (isinstance(n_states, int) and n_states >= 2):
        raise ProblemError(f"n_states={n_states} must be an integer >= 2")
    if not r_max > 0:
        raise ProblemError(f"r_max={r_max} must be > 0")
    Z = amdp_observation(n_states, theta)
    mdp = random_mdp(n_states, n_actions, rng, gamma=_gamma(gamma))
    R = rng.uniform(0.0, r_max, size=(n_states, n_actions))
    b0 = np.full(n_states, 1.0 / n_states)
    return POMDP(mdp, R, Z, b0, f"random_amdp({n_states}, θ={theta})")


def biased_observation(
    rows: int, cols: int, theta: float, bias: str, reach: int = 1
) -> np.ndarray:
    """The true cell with probability theta, else the cell ``reach`` steps towards ``bias`` (N,
    E, W, S), stopped at the grid's edge (the true cell on the edge itself)."""
    theta = check_probability("theta", theta)
    if bias not in _OFFSETS:
        raise ProblemError(f"bias={bias!r}: expected one of {', '.join(BIASES)}")
    if not (isinstance(reach, int) and reach >= 1):
        raise ProblemError(f"reach={reach} must be an integer >= 1")
    S = rows * cols
    Z = np.zeros((S, S))
    dr, dc = _OFFSETS[bias]
    for s in range(S):
        r, c = divmod(s, cols)
        rr, cc = min(max(r + reach * dr, 0), rows - 1), min(max(c + reach * dc, 0), cols - 1)
        o = rr * cols + cc
        Z[s, s] += theta
        Z[s, o] += 1.0 - theta
    return Z


def biased_gridworld(
    theta: float, bias: str, size: int = 5, slip: float = 0.1, gamma: float = 0.95, reach: int = 1
) -> POMDP:
    """A size x size grid (``errand.mdp.gridworld``: north, south, west, east, the
    intended move with probability 1 - slip), the goal in the north-east corner: moving into it
    earns 1 and ends the episode (the goal is absorbing, with reward 0). Starts anywhere but the
    goal. The sensor is biased ``reach`` cells towards ``bias`` (:func:`biased_observation`)."""
    if not (isinstance(size, int) and size >= 2):
        raise ProblemError(f"size={size} must be an integer >= 2")
    base = gridworld(size, size, gamma=_gamma(gamma), slip=check_probability("slip", slip))
    goal = size - 1  # row 0, last column
    P = base.P.copy()
    P[:, goal, :] = 0.0
    P[:, goal, goal] = 1.0
    R = P[:, :, goal].T.copy()  # P(reaching the goal | s, a)
    R[goal] = 0.0
    mdp = MDP(base.states, base.actions, P, base.gamma, lattice=(size, size))
    b0 = np.full(size * size, 1.0 / (size * size - 1))
    b0[goal] = 0.0
    Z = biased_observation(size, size, theta, bias, reach)
    name = f"gridworld({bias}, θ={theta}" + (f", reach {reach})" if reach != 1 else ")")
    return POMDP(mdp, R, Z, b0, name)


def gridworld_goal(pomdp: POMDP) -> int:
    """The goal cell of a :func:`biased_gridworld`."""
    return int(pomdp.mdp.lattice[1] - 1)
