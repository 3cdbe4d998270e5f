"""Smoothed Sarsa (thesis 6.2, Algorithm 3) with a Q function linear in belief features (7.5).

Q(s, a) = w . phi(s, a) (:mod:`errand.policy.features`). Decisions are semi-MDP steps: decision d
is made at t_d, earns r_d until decision d + 1, which comes dt_d = t_{d+1} - t_d sim seconds later.

**The delayed backup.** The backup of decision d is made at decision d + 1 + k, on smoothed states:
s^_d is the belief at t_d given what was observed up to t_{d+k}, recorded at decision d + k; then

    delta_d = r_d + gamma^dt_d * w . phi(s^_{d+1}, a_{d+1}) - w . phi(s^_d, a_d)
    w <- w + alpha * delta_d * phi(s^_d, a_d) / (1 + |phi(s^_d, a_d)|^2)

(a normalised LMS step: rewards are sums of priorities and seconds, and the step must not depend on
their scale). With k = 0, s^_d is the filtered belief at t_d and the update is plain Sarsa. At the
end of an episode the decisions not yet backed up are, on the latest smoothed beliefs, and the last
one's target is its reward alone (the terminal state has Q = 0).

**Smoothed state.** ``state_mode = "most_likely"``: the thesis' choice, every entity's belief
replaced by certainty in its smoothed most likely region; ``"belief"``: the smoothed marginals
themselves as the belief the features read.

The learner does not know where smoothed beliefs come from: ``smoothed(t)`` is a callable giving
{entity: P(region)} at a past decision's stamp ``t`` given everything observed so far (the
tracker's smoothing, headless or over DDS), or None for the filtered belief.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace
from typing import Callable

import numpy as np

from .core import MOVE_TO, Action, Decision, Policy, PolicyState, needed_entity, serve
from .features import FEATURES, OfficeGeometry, features


@dataclass(frozen=True)
class SarsaConfig:
    k: int = 2
    alpha: float = 0.05
    gamma: float = 0.995  # per sim second
    state_mode: str = "most_likely"

    def __post_init__(self):
        if not (isinstance(self.k, int) and 0 <= self.k <= 50):
            raise ValueError(f"k={self.k} is out of range [0, 50]")
        if not 0.0 < self.alpha <= 1.0:
            raise ValueError(f"alpha={self.alpha} is out of range (0, 1]")
        if not 0.0 < self.gamma <= 1.0:
            raise ValueError(f"gamma={self.gamma} is out of range (0, 1]")
        if self.state_mode not in ("most_likely", "belief"):
            raise ValueError(f"state_mode={self.state_mode!r}: expected most_likely or belief")


def most_likely(beliefs: dict) -> dict:
    """Every entity certain of its most likely region."""
    out = {}
    for e, p in beliefs.items():
        p = np.asarray(p, dtype=float)
        one = np.zeros_like(p)
        one[int(np.argmax(p))] = 1.0
        out[e] = one
    return out


@dataclass
class _Step:
    t: float
    state: PolicyState
    action: Action
    phi: np.ndarray | None = None  # on the smoothed state, once recorded
    reward: float | None = None  # r_d, known at decision d + 1
    elapsed_s: float | None = None


@dataclass
class SmoothedSarsa:
    """The learner: weights and the decisions waiting for their backup. ``featurize(state,
    action)`` is phi (:func:`errand.policy.features.features` with the office's geometry)."""

    featurize: Callable[[PolicyState, Action], np.ndarray]
    weights: np.ndarray
    config: SarsaConfig = SarsaConfig()
    steps: list = field(default_factory=list)
    td_errors: list = field(default_factory=list)
    _done: int = 0  # index into steps of the first decision not yet backed up

    def q(self, phi: np.ndarray) -> float:
        return float(self.weights @ phi)

    def _phi(self, step: _Step, beliefs: dict | None) -> np.ndarray:
        state = step.state
        if beliefs is not None:
            b = most_likely(beliefs) if self.config.state_mode == "most_likely" else beliefs
            state = replace(state, beliefs={**state.beliefs, **b})
        elif self.config.state_mode == "most_likely":
            state = replace(state, beliefs=most_likely(state.beliefs))
        return np.asarray(self.featurize(state, step.action), dtype=float)

    def decided(
        self, state: PolicyState, action: Action, reward: float, elapsed_s: float, smoothed
    ):
        """Decision j made: ``reward`` and ``elapsed_s`` are r_{j-1} and dt_{j-1} (ignored for
        the first). Records s^_{j-k} and makes the backup of decision j - 1 - k. Returns the TD
        errors of the backups made."""
        if self.steps:
            self.steps[-1].reward, self.steps[-1].elapsed_s = float(reward), float(elapsed_s)
        self.steps.append(_Step(state.t, state, action))
        k = self.config.k
        j = len(self.steps) - 1
        if j - k >= 0:
            s = self.steps[j - k]
            s.phi = self._phi(s, smoothed(s.t) if (k and smoothed is not None) else None)
        made = []
        if j - 1 - k >= 0:
            made.append(self._backup(j - 1 - k, terminal=False))
        self._forget()
        return made

    def end(self, reward: float, elapsed_s: float, smoothed) -> list:
        """The episode ended ``elapsed_s`` after the last decision, with ``reward`` since it:
        every decision not yet backed up is, on the latest smoothed beliefs."""
        if not self.steps:
            return []
        self.steps[-1].reward, self.steps[-1].elapsed_s = float(reward), float(elapsed_s)
        for s in self.steps:
            if s.phi is None:
                s.phi = self._phi(s, smoothed(s.t) if smoothed is not None else None)
        made = [
            self._backup(d, terminal=d == len(self.steps) - 1)
            for d in range(self._done, len(self.steps))
        ]
        self.steps, self._done = [], 0
        return made

    def next_smoothed_stamp(self) -> float | None:
        """The stamp whose smoothed belief the next decision's ``decided`` asks for (that of the
        decision k back from it), or None (k = 0, or fewer than k decisions yet)."""
        i = len(self.steps) - self.config.k
        return self.steps[i].t if self.config.k and i >= 0 else None

    def phi_now(self, state: PolicyState, action: Action) -> np.ndarray:
        """phi on the belief a decision is made on (the filtered one, in the state mode)."""
        return self._phi(_Step(state.t, state, action), None)

    def _backup(self, d: int, terminal: bool) -> float:
        s = self.steps[d]
        target = s.reward
        if not terminal:
            nxt = self.steps[d + 1]
            target += self.config.gamma**s.elapsed_s * self.q(nxt.phi)
        delta = target - self.q(s.phi)
        self.weights = self.weights + self.config.alpha * delta * s.phi / (1.0 + s.phi @ s.phi)
        self.td_errors.append(delta)
        self._done = d + 1
        return float(delta)

    def _forget(self) -> None:
        """Drop decisions that no later backup needs (keep from the first pending one)."""
        drop = self._done
        if drop > 0:
            self.steps = self.steps[drop:]
            self._done = 0


def zero_weights() -> np.ndarray:
    return np.zeros(len(FEATURES))


class SarsaPolicy(Policy):
    """The learned policy: candidates for every task the robot can serve now, scored by
    Q = w . phi, chosen epsilon-greedily; with ``learning``, Smoothed Sarsa updates ``weights``.

    Candidates: while the robot holds a task's object, that task's DELIVER and MOVE_TO in every
    region its person may be in (P > ``p_min``, and always the most likely one); with free hands,
    PICK_UP and MOVE_TO for every task not picked up, over the regions its object may be in. A
    MOVE_TO to where the robot already is (within ``here_m``) is left out: it would end at once.
    ``smoothed(t)`` gives the smoothed beliefs at a past decision's stamp (see the module
    docstring); None learns on the filtered beliefs.
    """

    name = "sarsa"

    def __init__(
        self,
        geometry: OfficeGeometry,
        weights=None,
        config: SarsaConfig = SarsaConfig(),
        *,
        epsilon: float = 0.0,
        learning: bool = False,
        rng: np.random.Generator | None = None,
        move_s: float = 30.0,
        p_min: float = 0.02,
        here_m: float = 1.0,
        smoothed=None,
    ):
        w = zero_weights() if weights is None else np.asarray(weights, dtype=float)
        if w.shape != (len(FEATURES),) or not np.all(np.isfinite(w)):
            raise ValueError(f"weights must be {len(FEATURES)} finite numbers, got {w.tolist()}")
        if not 0.0 <= epsilon <= 1.0:
            raise ValueError(f"epsilon={epsilon} is out of range [0, 1]")
        if epsilon > 0 and rng is None:
            raise ValueError("epsilon > 0 needs an rng")
        self.geometry, self.config = geometry, config
        self.epsilon, self.learning, self.rng = epsilon, learning, rng
        self.move_s, self.p_min, self.here_m = move_s, p_min, here_m
        self.smoothed = smoothed
        self.learner = SmoothedSarsa(lambda s, a: features(s, a, geometry), w, config)

    @property
    def weights(self) -> np.ndarray:
        return self.learner.weights

    def candidates(self, state: PolicyState) -> list[Action]:
        held = [t for t in state.tasks if t.object_id in state.held]
        servable = held or [t for t in state.tasks if not t.picked_up]
        dist = self.geometry.distance_from(state.robot_xy)
        out = []
        for task in servable:
            entity = needed_entity(task, state.held)
            if entity not in state.beliefs:
                continue
            p = np.asarray(state.beliefs[entity], dtype=float)
            regions = set(np.flatnonzero(p > self.p_min).tolist()) | {int(np.argmax(p))}
            for r in sorted(regions):
                name = state.region_names[r]
                if dist[r] > self.here_m:
                    out.append(Action(MOVE_TO, name, task_id=task.id, duration_s=self.move_s))
                out.append(serve(task, name, task.object_id in state.held))
        return out

    def _phis(self, state: PolicyState, candidates: list[Action]) -> np.ndarray:
        return np.array([self.learner.phi_now(state, a) for a in candidates])

    def scores(self, state: PolicyState, candidates: list[Action]) -> np.ndarray:
        return self._phis(state, candidates) @ self.weights

    def decide(self, state: PolicyState, reward: float = 0.0, elapsed_s: float = 0.0):
        cands = self.candidates(state)
        if not cands:
            return None
        phis = self._phis(state, cands)
        q = phis @ self.weights
        explore = self.epsilon > 0 and self.rng.uniform() < self.epsilon
        i = int(self.rng.integers(len(cands))) if explore else int(np.argmax(q))
        # Every candidate's terms w_i * phi_i (they sum to its Q), for /policy/decision.
        contrib = {"names": list(FEATURES), "values": (self.weights * phis).tolist()}
        td = []
        if self.learning:
            td = self.learner.decided(state, cands[i], reward, elapsed_s, self.smoothed)
        return Decision(
            state.t, cands, q, i, explore, reward, elapsed_s, td[-1] if td else 0.0, contrib
        )

    def end(self, reward: float, elapsed_s: float) -> list:
        """The episode is over: back up what is pending (learning only)."""
        if not self.learning:
            return []
        return self.learner.end(reward, elapsed_s, self.smoothed)
