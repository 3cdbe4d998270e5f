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

from dataclasses import dataclass, replace
from typing import Callable

import numpy as np

from .core import (
    MOVE_TO,
    Action,
    Decision,
    Policy,
    PolicyState,
    candidate_regions,
    needed_entity,
    serve,
)
from .features import FEATURES, Q_FORMS, RAW_FEATURES, OfficeGeometry, candidate_features
from .smoothing import KSmoothing, Learner, MuSmoothing, Step


@dataclass(frozen=True)
class SarsaConfig:
    k: int = 2
    alpha: float = 0.05
    gamma: float = 0.995  # per sim second
    state_mode: str = "most_likely"
    smoothing: str = "k"  # "k": Algorithm 3, delay k; "mu": Algorithm 4, mu-smoothing
    mu: float = 0.9
    #: How Q reads the features (errand.policy.features.Q_FORMS; decision 75).
    q_form: str = "raw"
    #: A pick-up or delivery at r is a candidate only where the filtered P(entity in r) is at
    #: least this, or where the robot already stands (its MOVE_TO is left out); 0: everywhere.
    act_min: float = 0.0

    def __post_init__(self):
        if not (isinstance(self.k, int) and 0 <= self.k <= 50):
            raise ValueError(f"k={self.k} is out of range [0, 50]")
        if not 0.0 < self.alpha <= 1.0:
            raise ValueError(f"alpha={self.alpha} is out of range (0, 1]")
        if not 0.0 < self.gamma <= 1.0:
            raise ValueError(f"gamma={self.gamma} is out of range (0, 1]")
        if self.state_mode not in ("most_likely", "belief"):
            raise ValueError(f"state_mode={self.state_mode!r}: expected most_likely or belief")
        if self.smoothing not in ("k", "mu"):
            raise ValueError(f"smoothing={self.smoothing!r}: expected k or mu")
        if not 0.0 <= self.mu < 1.0:
            raise ValueError(f"mu={self.mu} is out of range [0, 1)")
        if self.q_form not in Q_FORMS:
            raise ValueError(f"q_form={self.q_form!r}: expected raw or centred")
        if not 0.0 <= self.act_min <= 1.0:
            raise ValueError(f"act_min={self.act_min} is out of range [0, 1]")

    @classmethod
    def of_weights(cls, trained: dict) -> "SarsaConfig":
        """The state mode, Q form and act_min a weights file's ``trained`` says it was trained in
        (the thesis' most_likely if none; load_weights sets q_form; act_min 0), the rest the
        defaults."""
        return cls(state_mode=trained.get("state_mode") or "most_likely",
                   q_form=trained.get("q_form", "raw"),
                   act_min=float(trained.get("act_min", 0.0)))  # fmt: skip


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
    phi: np.ndarray | None = None  # on the latest smoothed state estimated
    candidates: tuple = ()  # the decision's candidates (the centred Q form's mean is over them)
    reward: float | None = None  # r_d, known at decision d + 1
    elapsed_s: float | None = None


class SmoothedSarsa:
    """The learner: weights, and the schedule of its delayed backups
    (:mod:`errand.policy.smoothing`: ``config.smoothing`` "k", Algorithm 3 with delay ``k``, or
    "mu", Algorithm 4). ``featurize(state, action, candidates)`` is phi of ``action`` among the
    decision's ``candidates`` (:func:`errand.policy.features.candidate_features` with the
    office's geometry)."""

    def __init__(
        self,
        featurize: Callable[[PolicyState, Action, tuple], np.ndarray],
        weights: np.ndarray,
        config: SarsaConfig = SarsaConfig(),
    ):
        self.featurize, self.weights, self.config = featurize, weights, config
        self._smoothed = None  # the callable of the current call
        learner = Learner(self._estimate, self._increment, self._apply)
        self.schedule = (
            KSmoothing(learner, config.k)
            if config.smoothing == "k"
            else MuSmoothing(learner, config.mu, tol=0.05, max_lag=50)
        )

    @property
    def steps(self) -> list[_Step]:
        """The decisions the schedule still holds (their backups, or corrections, pending)."""
        return [s.data for s in self.schedule.steps]

    @property
    def td_errors(self) -> list[float]:
        return self.schedule.td_errors

    def q(self, phi: np.ndarray) -> float:
        return float(self.weights @ phi)

    def _phi(self, step: _Step, beliefs: dict | None) -> np.ndarray:
        state = step.state
        if beliefs is not None:
            b = most_likely(beliefs) if self.config.state_mode == "most_likely" else beliefs
            state = replace(state, beliefs={**state.beliefs, **b})
        elif self.config.state_mode == "most_likely":
            state = replace(state, beliefs=most_likely(state.beliefs))
        return np.asarray(self.featurize(state, step.action, step.candidates), dtype=float)

    def _estimate(self, step: Step, lag: int):
        """phi on the smoothed belief at the decision's stamp (lag >= 1), or on the filtered one
        (lag 0, or no smoothed belief for a first estimate; later, None keeps the latest)."""
        d = step.data
        b = self._smoothed(d.t) if (lag and self._smoothed is not None) else None
        if b is None and lag and d.phi is not None:
            return None
        d.phi = self._phi(d, b)
        return d.phi

    def _increment(self, step: Step, phi, nxt: Step | None, phi_next):
        d = step.data
        target = d.reward
        if nxt is not None:
            target += self.config.gamma**d.elapsed_s * self.q(phi_next)
        delta = target - self.q(phi)
        return self.config.alpha * delta * phi / (1.0 + phi @ phi), delta

    def _apply(self, dw: np.ndarray) -> None:
        self.weights = self.weights + dw

    def decided(
        self, state: PolicyState, action: Action, reward: float, elapsed_s: float, smoothed,
        candidates: tuple = (),
    ):  # fmt: skip
        """Decision j made: ``reward`` and ``elapsed_s`` are r_{j-1} and dt_{j-1} (ignored for
        the first). ``smoothed(t)`` gives the smoothed beliefs at a past decision's stamp;
        ``candidates``, what the decision chose ``action`` from.
        Returns the TD errors of the backups made (k: that of decision j - 1 - k; mu: the
        one-step backup of decision j - 1)."""
        if self.schedule.steps:
            last = self.schedule.steps[-1].data
            last.reward, last.elapsed_s = float(reward), float(elapsed_s)
        self._smoothed = smoothed
        return self.schedule.step(_Step(state.t, state, action, candidates=tuple(candidates)))

    def end(self, reward: float, elapsed_s: float, smoothed) -> list:
        """The episode ended ``elapsed_s`` after the last decision, with ``reward`` since it:
        every decision not yet backed up is, on the latest smoothed beliefs."""
        if not self.schedule.steps:
            return []
        last = self.schedule.steps[-1].data
        last.reward, last.elapsed_s = float(reward), float(elapsed_s)
        self._smoothed = smoothed
        return self.schedule.end()

    def smoothed_stamps_needed(self) -> list[float]:
        """The stamps whose smoothed beliefs the next ``decided`` asks for (k: that of the
        decision k back from it; mu: every decision in the window)."""
        return self.schedule.stamps_needed(lambda d: d.t)

    def phi_now(self, state: PolicyState, action: Action, candidates: tuple = ()) -> np.ndarray:
        """phi on the belief a decision is made on (the filtered one, in the state mode)."""
        return self._phi(_Step(state.t, state, action, candidates=tuple(candidates)), None)


def zero_weights() -> np.ndarray:
    return np.zeros(len(FEATURES))


class SarsaPolicy(Policy):
    """The learned policy: candidates for every task the robot can serve now, scored by
    Q = w . phi, chosen epsilon-greedily; with ``learning``, Smoothed Sarsa updates ``weights``.

    Candidates: while the robot holds a task's object, that task's DELIVER and MOVE_TO in every
    region its person may be in (P > ``p_min``, and always the most likely one); with free hands,
    PICK_UP and MOVE_TO for every task not picked up, over the regions its object may be in. A
    MOVE_TO to where the robot already is (within ``here_m``) is left out: it would end at once.
    With ``config.act_min`` > 0 a pick-up or delivery at r is offered only where the filtered
    P(entity in r) >= act_min or the robot stands at r (look first, act on a firm belief).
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
        n = len(RAW_FEATURES)
        outside = w[n:] if config.q_form == "raw" else w[:n]
        if np.any(outside):
            raise ValueError(
                f"weights outside the {config.q_form} Q form's features are not 0 "
                "(errand.policy.features.to_centred converts raw weights)"
            )
        if not 0.0 <= epsilon <= 1.0:
            raise ValueError(f"epsilon={epsilon} is out of range [0, 1]")
        if epsilon > 0 and rng is None:
            raise ValueError("epsilon > 0 needs an rng")
        self.geometry, self.config = geometry, config
        self.epsilon, self.learning, self.rng = epsilon, learning, rng
        self.move_s, self.p_min, self.here_m = move_s, p_min, here_m
        self.smoothed = smoothed
        self.learner = SmoothedSarsa(self._featurize, w, config)
        self._form_idx = np.arange(n) if config.q_form == "raw" else np.arange(n, len(FEATURES))

    @property
    def weights(self) -> np.ndarray:
        return self.learner.weights

    def candidates(self, state: PolicyState) -> list[Action]:
        dist = self.geometry.distance_from(state.robot_xy)
        out = []
        act_min = self.config.act_min
        for task, r in candidate_regions(state, self.p_min):
            name = state.region_names[r]
            holding = task.object_id in state.held
            far = dist[r] > self.here_m
            if far:
                out.append(Action(MOVE_TO, name, task_id=task.id, duration_s=self.move_s))
            if act_min > 0 and far:
                p = state.beliefs[needed_entity(task, state.held)]
                if p[r] < act_min:  # look first: only the move is offered
                    continue
            out.append(serve(task, name, holding))
        return out

    def _featurize(self, state: PolicyState, action: Action, candidates: tuple) -> np.ndarray:
        """The learner's phi of ``action`` among ``candidates`` (itself alone if none given)."""
        cands = list(candidates) if self.config.q_form == "centred" else []
        cands = cands or [action]
        i = cands.index(action)
        return candidate_features(state, cands, self.geometry, self.config.q_form)[i]

    def _phis(self, state: PolicyState, candidates: list[Action]) -> np.ndarray:
        """phi of every candidate on the state in the learner's mode (its ``phi_now``), the
        state's own part computed once."""
        if self.learner.config.state_mode == "most_likely":
            state = replace(state, beliefs=most_likely(state.beliefs))
        return candidate_features(state, candidates, self.geometry, self.config.q_form)

    def scores(self, state: PolicyState, candidates: list[Action]) -> np.ndarray:
        return self._phis(state, candidates) @ self.weights

    def decide(self, state: PolicyState, reward: float = 0.0, elapsed_s: float = 0.0):
        cands = self.allowed(state)
        if not cands:
            return None
        phis = self._phis(state, cands)
        q = phis @ self.weights
        explore = self.epsilon > 0 and self.rng.uniform() < self.epsilon
        i = int(self.rng.integers(len(cands))) if explore else int(np.argmax(q))
        # Every candidate's terms w_i * phi_i over its Q form's features (they sum to its Q),
        # for /policy/decision.
        idx = self._form_idx
        contrib = {"names": [FEATURES[j] for j in idx],
                   "values": (self.weights[idx] * phis[:, idx]).tolist()}  # fmt: skip
        td = []
        if self.learning:
            td = self.learner.decided(state, cands[i], reward, elapsed_s, self.smoothed, cands)
        return Decision(
            state.t, cands, q, i, explore, reward, elapsed_s, td[-1] if td else 0.0, contrib
        )

    def end(self, reward: float, elapsed_s: float) -> list:
        """The episode is over: back up what is pending (learning only)."""
        if not self.learning:
            return []
        return self.learner.end(reward, elapsed_s, self.smoothed)


def build(spec, context, rng, smoothed) -> SarsaPolicy:
    """The learned policy of a ``PolicySpec`` (errand.policy.spec): the weights of its file (in
    the settings the file says it was trained in, unless ``spec.sarsa`` gives them) or its
    vector, on the context's geometry; ``WeightsError`` for a file that does not load."""
    from .weights import load_weights

    if not len(spec.weights):
        raise ValueError("policy sarsa needs weights (a weights file)")
    if isinstance(spec.weights, str):
        w, trained = load_weights(spec.weights)
        config = spec.sarsa or SarsaConfig.of_weights(trained)
    else:
        w, config = np.array(spec.weights), spec.sarsa or SarsaConfig()
    return SarsaPolicy(context.geometry, w, config, epsilon=spec.epsilon, learning=spec.learning,
                       rng=rng, smoothed=smoothed)  # fmt: skip


def describe(spec) -> str:
    src = spec.weights if isinstance(spec.weights, str) else "given weights"
    learning = f"learning {spec.learning}"
    c = spec.sarsa
    if c is None:
        return f"sarsa: weights {src}, as trained (the file's state mode and Q form), {learning}"
    how = f"k {c.k}" if c.smoothing == "k" else f"mu {c.mu}"
    return f"sarsa: weights {src}, state {c.state_mode}, Q {c.q_form}, {learning}, smoothing {how}"
