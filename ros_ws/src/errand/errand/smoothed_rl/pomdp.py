"""Small discrete POMDPs (thesis ch. 5 and 6): the model, a Bayes filter (the belief tracker), its
fixed-lag smoother, and the most-likely-state (MLS) and QMDP heuristics.

A :class:`POMDP` is an MDP (:class:`errand.mdp.MDP`: ``P[a, s, s']``, ``gamma``) with a
state-action reward ``R[s, a]``, an observation model ``Z[s, o]`` = P(o | the state reached is s)
and a start distribution ``b0``. At each step the agent in (hidden) s_t takes a_t, earns
R[s_t, a_t], the state moves to s_{t+1} ~ P[a_t, s_t] and o_{t+1} ~ Z[s_{t+1}] is observed;
o_0 ~ Z[s_0].
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..mdp import MDP, q_from_v, value_iteration


class ProblemError(ValueError):
    """A bad problem parameter: the name, its value and the allowed range."""


def check_probability(name: str, value: float) -> float:
    if not (isinstance(value, (int, float)) and np.isfinite(value) and 0.0 <= value <= 1.0):
        raise ProblemError(f"{name}={value} is out of range [0, 1]")
    return float(value)


@dataclass(frozen=True)
class POMDP:
    mdp: MDP
    R: np.ndarray  # (S, A)
    Z: np.ndarray  # (S, n_obs)
    b0: np.ndarray  # (S,)
    name: str = ""

    def __post_init__(self):
        S, A = self.mdp.n_states, self.mdp.n_actions
        if self.R.shape != (S, A):
            raise ProblemError(f"{self.name}: R must be ({S}, {A}), got {self.R.shape}")
        for what, m in (("P", self.mdp.P), ("Z", self.Z), ("b0", self.b0[None])):
            if np.any(m < 0) or not np.allclose(m.sum(axis=-1), 1.0, atol=1e-9):
                raise ProblemError(f"{self.name}: every row of {what} must be >= 0 and sum to 1")

    @property
    def n_states(self) -> int:
        return self.mdp.n_states

    @property
    def n_actions(self) -> int:
        return self.mdp.n_actions

    @property
    def n_obs(self) -> int:
        return self.Z.shape[1]

    def q_star(self) -> np.ndarray:
        """(S, A) Q* of the underlying (fully observed) MDP."""
        V, _ = value_iteration(self.mdp, self.R)
        return q_from_v(self.mdp, self.R, V)

    def reset(self, rng: np.random.Generator) -> tuple[int, int]:
        """(s_0, o_0)."""
        s = int(rng.choice(self.n_states, p=self.b0))
        return s, self.observe(s, rng)

    def observe(self, s: int, rng: np.random.Generator) -> int:
        return int(rng.choice(self.n_obs, p=self.Z[s]))

    def step(self, s: int, a: int, rng: np.random.Generator) -> tuple[float, int, int]:
        """(r, s', o')."""
        s2 = int(rng.choice(self.n_states, p=self.mdp.P[a, s]))
        return float(self.R[s, a]), s2, self.observe(s2, rng)


def bayes_update(pomdp: POMDP, b: np.ndarray, a: int, o: int) -> np.ndarray:
    """b'(s') ∝ Z[s', o] sum_s P[a, s, s'] b(s) (uniform if o is impossible under b)."""
    bp = pomdp.Z[:, o] * (b @ pomdp.mdp.P[a])
    z = bp.sum()
    return bp / z if z > 0 else np.full_like(bp, 1.0 / bp.size)


def mls(b: np.ndarray) -> int:
    """The most likely state (ties to the lowest index)."""
    return int(np.argmax(b))


def qmdp_action(q_star: np.ndarray, b: np.ndarray) -> int:
    """QMDP: argmax_a sum_s b(s) Q*(s, a)."""
    return int(np.argmax(b @ q_star))


class BeliefTracker:
    """The Bayes filter with a fixed-lag smoother over the last ``window`` steps.

    ``reset(o0)`` starts an episode; ``update(a, o)`` is one step. ``t`` counts the steps.
    ``smoothed(j)`` is P(s_j | o_0..o_t, a_0..a_{t-1}) for any j in the window (j = t: the
    filtered belief); ``pairwise(j)`` is P(s_{j-1}, s_j | everything so far), (S, S)."""

    def __init__(self, pomdp: POMDP, window: int = 10, model: POMDP | None = None):
        if not (isinstance(window, int) and window >= 1):
            raise ProblemError(f"window={window} must be an integer >= 1")
        self.pomdp = model or pomdp  # the model the filter believes
        self.window = window

    def reset(self, o0: int) -> np.ndarray:
        b = self.pomdp.b0 * self.pomdp.Z[:, o0]
        b = b / b.sum() if b.sum() > 0 else np.full_like(b, 1.0 / b.size)
        self.t = 0
        self.first = 0  # step index of filtered[0]
        self.filtered = [b]
        self.actions: list[int] = []  # actions[i]: taken at step first + i
        self.obs = [o0]
        self._beta = self._gamma = self._mls = None  # for the current t, computed on demand
        return b

    @property
    def belief(self) -> np.ndarray:
        return self.filtered[-1]

    def update(self, a: int, o: int) -> np.ndarray:
        b = bayes_update(self.pomdp, self.filtered[-1], a, o)
        self.filtered.append(b)
        self.actions.append(a)
        self.obs.append(o)
        self.t += 1
        if len(self.filtered) > self.window + 1:
            self.filtered.pop(0)
            self.actions.pop(0)
            self.obs.pop(0)
            self.first += 1
        self._beta = self._gamma = self._mls = None
        return b

    def _betas(self) -> list[np.ndarray]:
        """beta_j(s) ∝ P(o_{j+1..t} | s_j, actions), j over the window (normalised)."""
        if self._beta is None:
            P, Z = self.pomdp.mdp.P, self.pomdp.Z
            n = len(self.filtered)
            betas = [None] * n
            beta = np.ones(self.pomdp.n_states)
            betas[-1] = beta
            for i in range(n - 2, -1, -1):
                beta = P[self.actions[i]] @ (Z[:, self.obs[i + 1]] * beta)
                beta = beta / beta.sum() if beta.sum() > 0 else np.ones_like(beta)
                betas[i] = beta
            self._beta = betas
        return self._beta

    def _index(self, j: int) -> int:
        i = j - self.first
        if not 0 <= i < len(self.filtered):
            raise IndexError(f"step {j} is outside the smoother's window [{self.first}, {self.t}]")
        return i

    def _smoothed_all(self) -> np.ndarray:
        if self._gamma is None:
            g = np.asarray(self.filtered) * np.asarray(self._betas())
            self._gamma = g / g.sum(axis=1, keepdims=True)
        return self._gamma

    def smoothed(self, j: int) -> np.ndarray:
        return self._smoothed_all()[self._index(j)]

    def mls_at(self, j: int) -> int:
        """mls(smoothed(j)), from one argmax over the window."""
        if self._mls is None:
            self._mls = np.argmax(self._smoothed_all(), axis=1).tolist()
        return self._mls[self._index(j)]

    def pairwise(self, j: int) -> np.ndarray:
        i = self._index(j)
        if i == 0:
            raise IndexError(f"step {j} has no predecessor in the window")
        P, Z = self.pomdp.mdp.P, self.pomdp.Z
        xi = (
            self.filtered[i - 1][:, None]
            * P[self.actions[i - 1]]
            * (Z[:, self.obs[i]] * self._betas()[i])[None, :]
        )
        return xi / xi.sum()
