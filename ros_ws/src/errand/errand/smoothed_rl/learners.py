"""Tabular learners for small POMDPs (thesis ch. 5 and 6), on the smoothing schedules the robot's
Smoothed Sarsa uses (:mod:`errand.policy.smoothing`).

:class:`SmoothedQ` is one learner with three switches (:class:`TabularConfig`):

- ``smoothing`` "k" (delay ``k``) or "mu" (``mu``): k = 0 is Q-learning on the filtered estimate,
  Algorithm 2 when the estimate is the most likely state; k > 0 is Smoothed Q-learning
  (Algorithm 3); "mu" is mu-smoothing with variability traces (Algorithm 4);
- ``target`` "q" (max over the next actions: Q-learning) or "sarsa" (the next action taken);
- ``state_mode``: "most_likely", a table over the smoothed most likely state; "belief", the
  expected backup over the smoothed posterior of the transition, P(s_i, s_{i+1} | all so far),
  which is linear in that posterior (so section 6.3's expectation holds exactly); "linear", Q
  linear in the belief, Q(b, a) = b . W[:, a] with the TD update W[:, a] += alpha delta b (belief-
  space Q-learning, Tables 6.1 / 6.2).

The tracker is a :class:`errand.smoothed_rl.pomdp.BeliefTracker` (the Bayes filter and its
smoother, on the model the agent believes) or an :class:`ObservationTracker` (no model: the
observation is taken for the state, the AMDP learner of ch. 5). :class:`SarsaLambda` is the
comparison: Sarsa with replacing eligibility traces on the filtered most likely state.

Every learner: ``begin(o0)`` -> first action, ``observe(r, o)`` (the reward of the last action
and the observation after it) -> next action, ``end(r)`` (the last action ended the episode,
earning r), ``Q`` (S, A) the table (W in "linear" mode).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..policy.smoothing import KSmoothing, Learner, MuSmoothing, Step, trace_window

from .pomdp import POMDP, BeliefTracker, ProblemError, check_probability, mls


@dataclass(frozen=True)
class TabularConfig:
    smoothing: str = "k"
    k: int = 0
    mu: float = 0.9
    target: str = "q"
    state_mode: str = "most_likely"
    alpha: float = 0.2  # alpha_t = alpha * tau / (tau + t), t the learner's steps
    alpha_tau: float = 2000.0
    epsilon: float = 0.1
    tol: float = 0.05  # mu: traces below this end

    def __post_init__(self):
        if self.smoothing not in ("k", "mu"):
            raise ProblemError(f"smoothing={self.smoothing!r}: expected k or mu")
        if not (isinstance(self.k, int) and self.k >= 0):
            raise ProblemError(f"k={self.k}: the delay must be an integer >= 0")
        if not (np.isfinite(self.mu) and 0.0 <= self.mu < 1.0):
            raise ProblemError(f"mu={self.mu} is out of range [0, 1)")
        if self.target not in ("q", "sarsa"):
            raise ProblemError(f"target={self.target!r}: expected q or sarsa")
        if self.state_mode not in ("most_likely", "belief", "linear"):
            raise ProblemError(
                f"state_mode={self.state_mode!r}: expected most_likely, belief or linear"
            )
        if not 0.0 < self.alpha <= 1.0:
            raise ProblemError(f"alpha={self.alpha} is out of range (0, 1]")
        check_probability("epsilon", self.epsilon)

    def lags_needed(self) -> int:
        """The oldest lag the schedule reads (the tracker's window must cover it)."""
        if self.smoothing == "k":
            return self.k + 2
        return trace_window(self.mu, self.tol, 50) + 3


class ObservationTracker:
    """No model: the belief is certainty in the last observation (the AMDP learner's state)."""

    def __init__(self, n_states: int, window: int = 10):
        self.n, self.window = n_states, window

    def _one(self, o: int) -> np.ndarray:
        b = np.zeros(self.n)
        b[o] = 1.0
        return b

    def reset(self, o0: int) -> np.ndarray:
        self.t, self.first, self.obs = 0, 0, [o0]
        return self.belief

    @property
    def belief(self) -> np.ndarray:
        return self._one(self.obs[-1])

    def update(self, a: int, o: int) -> np.ndarray:
        self.obs.append(o)
        self.t += 1
        if len(self.obs) > self.window + 1:
            self.obs.pop(0)
            self.first += 1
        return self.belief

    def smoothed(self, j: int) -> np.ndarray:
        if not self.first <= j <= self.t:
            raise IndexError(f"step {j} is outside the window")
        return self._one(self.obs[j - self.first])

    def mls_at(self, j: int) -> int:
        if not self.first <= j <= self.t:
            raise IndexError(f"step {j} is outside the window")
        return self.obs[j - self.first]

    def pairwise(self, j: int) -> np.ndarray:
        return np.outer(self.smoothed(j - 1), self.smoothed(j))


def epsilon_greedy(q: np.ndarray, rng: np.random.Generator, epsilon: float, explore: bool) -> int:
    """A random action with probability ``epsilon`` (when ``explore``), else the best of ``q``,
    ties broken at random."""
    if explore and rng.uniform() < epsilon:
        return int(rng.integers(len(q)))
    best = np.flatnonzero(q >= q.max() - 1e-12)
    return int(best[0] if len(best) == 1 else rng.choice(best))


@dataclass
class _Rec:
    j: int  # step index
    a: int
    r: float = 0.0


class SmoothedQ:
    """Q-learning / Sarsa on smoothed estimates (module docstring)."""

    def __init__(self, pomdp: POMDP, config: TabularConfig, rng: np.random.Generator,
                 tracker=None, learning: bool = True):  # fmt: skip
        self.pomdp, self.config, self.rng, self.learning = pomdp, config, rng, learning
        self.tracker = tracker or BeliefTracker(pomdp, window=config.lags_needed())
        self.Q = np.zeros((pomdp.n_states, pomdp.n_actions))
        self.t = 0  # steps learned from, for the step size
        learner = Learner(self._estimate, self._increment, self._apply)
        self.schedule = (
            KSmoothing(learner, config.k)
            if config.smoothing == "k"
            else MuSmoothing(learner, config.mu, tol=config.tol, max_lag=50)
        )

    # -- the schedule's callables
    def _estimate(self, step: Step, lag: int):
        j, tr, mode = step.data.j, self.tracker, self.config.state_mode
        if j < tr.first:
            return None  # out of the smoother's window: the latest estimate stands
        if mode == "most_likely":
            return tr.mls_at(j)
        if mode == "linear":
            return tr.smoothed(j)
        if j == tr.first:  # belief: the transition into step j needs its predecessor
            return np.diag(tr.smoothed(j)) if j == 0 else None
        return tr.pairwise(j)

    def _alpha(self) -> float:
        c = self.config
        return c.alpha * c.alpha_tau / (c.alpha_tau + self.t)

    def _next_value(self, nxt: Step) -> np.ndarray:
        """V(s') per next state: max_a Q(s', a), or Q(s', a') for Sarsa."""
        return self.Q.max(axis=1) if self.config.target == "q" else self.Q[:, nxt.data.a]

    def _increment(self, step: Step, est, nxt: Step | None, nxt_est):
        a, r, g = step.data.a, step.data.r, self.pomdp.mdp.gamma
        alpha, mode = self._alpha(), self.config.state_mode
        dw = np.zeros_like(self.Q)
        if mode == "most_likely":
            target = r + (g * self._next_value(nxt)[nxt_est] if nxt is not None else 0.0)
            delta = target - self.Q[est, a]
            dw[est, a] = alpha * delta
        elif mode == "linear":
            v = 0.0
            if nxt is not None:
                q_next = nxt_est @ self.Q
                v = q_next.max() if self.config.target == "q" else q_next[nxt.data.a]
            delta = r + g * v - est @ self.Q[:, a]
            dw[:, a] = alpha * delta * est
        else:  # belief: expected over the transition's posterior
            if nxt is None:
                m = est.sum(axis=0)  # P(s_i): the marginal of the pair into step i
                d = r - self.Q[:, a]
                dw[:, a] = alpha * m * d
                delta = float(m @ d)
            else:
                xi = nxt_est  # P(s_i, s_{i+1})
                d = r + g * self._next_value(nxt)[None, :] - self.Q[:, a][:, None]
                dw[:, a] = alpha * (xi * d).sum(axis=1)
                delta = float((xi * d).sum())
        return dw, float(delta)

    def _apply(self, dw: np.ndarray) -> None:
        self.Q += dw

    # -- acting
    def q_values(self, b: np.ndarray) -> np.ndarray:
        return self.Q[mls(b)] if self.config.state_mode == "most_likely" else b @ self.Q

    def _act(self, b: np.ndarray) -> int:
        return epsilon_greedy(self.q_values(b), self.rng, self.config.epsilon, self.learning)

    def begin(self, o0: int) -> int:
        b = self.tracker.reset(o0)
        self._last = _Rec(0, self._act(b))
        if self.learning:
            self.schedule.step(self._last)
        return self._last.a

    def observe(self, r: float, o: int) -> int:
        self._last.r = float(r)
        b = self.tracker.update(self._last.a, o)
        self._last = _Rec(self.tracker.t, self._act(b))
        if self.learning:
            self.t += 1
            self.schedule.step(self._last)
        return self._last.a

    def end(self, r: float) -> None:
        self._last.r = float(r)
        if self.learning:
            self.schedule.end()

    def cut(self) -> None:
        """The episode was cut short (not terminal): pending backups are dropped."""
        self.schedule.clear()


class SarsaLambda:
    """Sarsa(lambda), replacing eligibility traces, on the filtered most likely state."""

    def __init__(self, pomdp: POMDP, lam: float, rng: np.random.Generator, alpha: float = 0.2,
                 alpha_tau: float = 2000.0, epsilon: float = 0.1, tracker=None,
                 learning: bool = True):  # fmt: skip
        self.pomdp, self.lam = pomdp, check_probability("lambda", lam)
        self.alpha, self.alpha_tau, self.epsilon = alpha, alpha_tau, epsilon
        self.rng, self.learning = rng, learning
        self.tracker = tracker or BeliefTracker(pomdp, window=1)
        self.Q = np.zeros((pomdp.n_states, pomdp.n_actions))
        self.e = np.zeros_like(self.Q)
        self.t = 0

    def _act(self, s: int) -> int:
        if self.learning and self.rng.uniform() < self.epsilon:
            return int(self.rng.integers(self.pomdp.n_actions))
        q = self.Q[s]
        best = np.flatnonzero(q >= q.max() - 1e-12)
        return int(best[0] if len(best) == 1 else self.rng.choice(best))

    def q_values(self, b):
        return self.Q[mls(b)]

    def begin(self, o0: int) -> int:
        self.s = mls(self.tracker.reset(o0))
        self.a = self._act(self.s)
        self.e[:] = 0.0
        return self.a

    def _update(self, delta: float) -> None:
        alpha = self.alpha * self.alpha_tau / (self.alpha_tau + self.t)
        self.e[self.s] = 0.0  # replacing: the other actions of the state are cleared
        self.e[self.s, self.a] = 1.0
        self.Q += alpha * delta * self.e
        self.e *= self.pomdp.mdp.gamma * self.lam

    def observe(self, r: float, o: int) -> int:
        s2 = mls(self.tracker.update(self.a, o))
        a2 = self._act(s2)
        if self.learning:
            self.t += 1
            self._update(r + self.pomdp.mdp.gamma * self.Q[s2, a2] - self.Q[self.s, self.a])
        self.s, self.a = s2, a2
        return a2

    def end(self, r: float) -> None:
        if self.learning:
            self._update(r - self.Q[self.s, self.a])

    def cut(self) -> None:
        pass


class TracesQ:
    """Algorithm 4 as section 6.3 writes it: mu-smoothed Q-learning with replacing variability
    traces, one per (state, action) (decision 70; :class:`SmoothedQ` with ``smoothing="mu"`` is
    decision 50's reading, kept as ours).

    At step t, with o_{t+1} seen and s_t = MLS(b_t) the *filtered* most likely state: the pair
    (s_t, a_t) gets r_t - Q(s_t, a_t) at once, and every traced pair (s, a), visited at step nu,
    gets gamma (1 - mu) mu^(t - nu) V(MLS(b^{t+1}_{nu+1})), its next state's estimate smoothed on
    everything seen so far (V: max over actions, or with ``target="sarsa"`` the action taken next).
    A revisit replaces the trace and truncates the previous visit's backup (eq. 6.3): the
    remaining weight mu^(t - nu) goes on the estimate of that time. A trace whose remaining
    weight falls below ``tol`` is closed the same way (the smoother's window ends there), and at
    an episode's end every trace is closed on the final estimates. The increments of one step are
    computed from the Q of that step's start, so with mu = 0 this is Q-learning on the filtered
    most likely state (Algorithm 2)."""

    def __init__(self, pomdp: POMDP, mu: float, rng: np.random.Generator, *, target: str = "q",
                 alpha: float = 0.2, alpha_tau: float = 2000.0, epsilon: float = 0.1,
                 tol: float = 0.05, tracker=None, learning: bool = True):  # fmt: skip
        if not (np.isfinite(mu) and 0.0 <= mu < 1.0):
            raise ProblemError(f"mu={mu} is out of range [0, 1)")
        if target not in ("q", "sarsa"):
            raise ProblemError(f"target={target!r}: expected q or sarsa")
        if not 0.0 < alpha <= 1.0:
            raise ProblemError(f"alpha={alpha} is out of range (0, 1]")
        if not 0.0 < tol < 1.0:
            raise ProblemError(f"tol={tol} is out of range (0, 1)")
        self.pomdp, self.mu, self.rng, self.learning = pomdp, float(mu), rng, learning
        self.target, self.alpha, self.alpha_tau, self.tol = target, alpha, alpha_tau, tol
        self.epsilon = check_probability("epsilon", epsilon)
        self.window = trace_window(self.mu, tol, 50)
        self.tracker = tracker or BeliefTracker(pomdp, window=self.window + 2)
        self.Q = np.zeros((pomdp.n_states, pomdp.n_actions))
        self.t = 0  # steps learned from, for the step size
        self.traces: dict[tuple[int, int], list] = {}  # (s, a) -> [nu, a_{nu+1}]

    def _alpha(self) -> float:
        return self.alpha * self.alpha_tau / (self.alpha_tau + self.t)

    def _value(self, Q: np.ndarray, nu: int, a_next) -> float:
        """V of the state after step nu, on its latest estimate (the oldest in the window if
        it has left it)."""
        tr = self.tracker
        s = tr.mls_at(max(nu + 1, tr.first))
        return float(Q[s].max() if self.target == "q" or a_next is None else Q[s, a_next])

    def q_values(self, b: np.ndarray) -> np.ndarray:
        return self.Q[mls(b)]

    def _act(self, b: np.ndarray) -> int:
        return epsilon_greedy(self.q_values(b), self.rng, self.epsilon, self.learning)

    def begin(self, o0: int) -> int:
        b = self.tracker.reset(o0)
        self.traces = {}
        self._s, self._a = mls(b), self._act(b)
        return self._a

    def _learn(self, r: float, a_next, terminal: bool) -> None:
        """Step t's backups (the body of Algorithm 4's loop); ``a_next`` is a_{t+1}."""
        Q, g, mu, alpha = self.Q.copy(), self.pomdp.mdp.gamma, self.mu, self._alpha()
        t, key = self.tracker.t - (0 if terminal else 1), (self._s, self._a)
        dq = np.zeros_like(self.Q)
        if key in self.traces:  # a revisit: the previous visit's backup truncated (eq. 6.3)
            nu, an = self.traces.pop(key)
            dq[key] += g * mu ** (t - nu) * self._value(Q, nu, an)
        dq[key] += r - Q[key]
        for (s, a), (nu, an) in self.traces.items():
            dq[s, a] += g * (1.0 - mu) * mu ** (t - nu) * self._value(Q, nu, an)
        if terminal:  # every trace closes on the final estimates; the last pair's next is 0
            for (s, a), (nu, an) in self.traces.items():
                dq[s, a] += g * mu ** (t - nu + 1) * self._value(Q, nu, an)
            self.traces = {}
        else:
            dq[key] += g * (1.0 - mu) * self._value(Q, t, a_next)
            self.traces[key] = [t, a_next]
            for k in [k for k, (nu, _) in self.traces.items() if mu ** (t + 1 - nu) < self.tol]:
                nu, an = self.traces.pop(k)  # past the window: the rest on this estimate
                dq[k] += g * mu ** (t + 1 - nu) * self._value(Q, nu, an)
        self.Q += alpha * dq

    def observe(self, r: float, o: int) -> int:
        b = self.tracker.update(self._a, o)
        a_next = self._act(b)
        if self.learning:
            self.t += 1
            self._learn(float(r), a_next, terminal=False)
        self._s, self._a = mls(b), a_next
        return a_next

    def end(self, r: float) -> None:
        if self.learning:
            self._learn(float(r), None, terminal=True)

    def cut(self) -> None:
        """The episode was cut short (not terminal): every trace closes on the latest
        estimates."""
        if self.learning and self.traces:
            Q, g, t = self.Q.copy(), self.pomdp.mdp.gamma, self.tracker.t
            for (s, a), (nu, an) in self.traces.items():
                self.Q[s, a] += self._alpha() * g * self.mu ** (t - nu) * self._value(Q, nu, an)
        self.traces = {}


def run_continuing(pomdp: POMDP, agent, n_steps: int, rng: np.random.Generator,
                   every: int = 100, q_star: np.ndarray | None = None) -> dict:  # fmt: skip
    """``n_steps`` of one unending episode; every ``every`` steps the distance to ``q_star`` (when
    given): ``max`` |Q - Q*| and ``mean`` |Q - Q*| over (s, a). Returns {"max": [...],
    "mean": [...]}."""
    s, o = pomdp.reset(rng)
    a = agent.begin(o)
    out = {"max": [], "mean": []}
    for t in range(1, n_steps + 1):
        r, s, o = pomdp.step(s, a, rng)
        a = agent.observe(r, o)
        if q_star is not None and t % every == 0:
            err = np.abs(agent.Q - q_star)
            out["max"].append(float(err.max()))
            out["mean"].append(float(err.mean()))
    return out


def run_episode(pomdp: POMDP, agent, rng: np.random.Generator, terminal: int,
                max_steps: int = 200) -> float:  # fmt: skip
    """One episode until the state ``terminal`` is reached (or ``max_steps``); its discounted
    return."""
    s, o = pomdp.reset(rng)
    a = agent.begin(o)
    ret, disc = 0.0, 1.0
    for _ in range(max_steps):
        r, s, o = pomdp.step(s, a, rng)
        ret += disc * r
        disc *= pomdp.mdp.gamma
        if s == terminal:
            agent.end(r)
            return ret
        a = agent.observe(r, o)
    agent.cut()  # a cut episode is not terminal: its pending backups are dropped
    return ret
