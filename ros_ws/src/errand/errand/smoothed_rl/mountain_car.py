"""Delayed Mountain Car (thesis 6.4, Fig. 6.7): Sutton and Barto's mountain car whose agent sees
the state k steps late, with tile coding and the agents the thesis compares.

The car (x, v) starts at x ~ U[-0.6, -0.4], v = 0; actions push left, not at all, right
(a - 1); v <- clip(v + 0.001 (a - 1) - 0.0025 cos 3x, +-0.07), x <- clip(x + v, [-1.2, 0.5]) (v
= 0 at the left wall); -1 a step, the episode ends at x >= 0.5. At step t the agent observes
s_{t-k} (s_0 while t < k) and knows the actions it took.

Q(s, a) = w . phi(s, a), phi: 8 tilings of 8 x 8 tiles over (x, v), offset asymmetrically
(:class:`TileCoder`); w = 0 (optimistic: rewards are -1), greedy actions. The agents:

- :class:`DelayedSarsa` ``lam`` = 0 or 0.9: Sarsa(lambda), replacing traces, on the observation
  as if it were the state;
- :class:`MBS`: model-based simulation (Walsh, Nouri, Li and Littman 2009): a model learned from
  the observed transitions (per action, the mean change of (x, v) in each cell of a 40 x 40 grid)
  rolls the observation forward through the k actions taken since, and the agent acts on that
  estimate of the current state; its value function is learned on the true states, each
  transition backed up once both its states are observed: the k-delayed backup
  (:class:`errand.policy.smoothing.KSmoothing`);
- :class:`MuSmoothedSarsa` ``mu``: the same tracker (the learned model's estimate) and acting as
  MBS; learns by mu-smoothing (:class:`errand.policy.smoothing.MuSmoothing`): each transition
  backed up at once on the model's estimates of its states, and corrected by its variability
  trace as they change, exact once the states are observed (lag k on); optionally with an
  eligibility trace for the first backups (``lam``) and a smaller step for the corrections;
- :class:`TracesSarsa` ``mu``: Algorithm 4 as the thesis writes it, on the same tracker.
"""

from __future__ import annotations

import numpy as np

from ..policy.smoothing import KSmoothing, Learner, MuSmoothing, Step

from .pomdp import ProblemError, check_probability

X_MIN, X_MAX, V_MAX = -1.2, 0.5, 0.07
N_ACTIONS = 3


def check_delay(k) -> int:
    if not (isinstance(k, (int, np.integer)) and k >= 0):
        raise ProblemError(f"delay={k}: must be an integer >= 0 (steps)")
    return int(k)


def mc_reset(rng: np.random.Generator) -> tuple[float, float]:
    return (float(rng.uniform(-0.6, -0.4)), 0.0)


def mc_step(s: tuple[float, float], a: int) -> tuple[tuple[float, float], bool]:
    """(next state, done); the reward is -1."""
    x, v = s
    v = min(max(v + 0.001 * (a - 1) - 0.0025 * np.cos(3.0 * x), -V_MAX), V_MAX)
    x = min(max(x + v, X_MIN), X_MAX)
    if x == X_MIN:
        v = 0.0
    return (x, v), x >= X_MAX


class TileCoder:
    """``tilings`` tilings of tiles x tiles over (x, v), tiling i offset by (1, 3) i / tilings
    of a tile; phi(s, a) is the list of the active weight indices (one per tiling)."""

    def __init__(self, tilings: int = 8, tiles: int = 8):
        self.tilings, self.tiles = tilings, tiles
        self.per_tiling = (tiles + 1) ** 2
        self.size = N_ACTIONS * tilings * self.per_tiling
        self._cache: dict = {}

    def active(self, s: tuple[float, float], a: int) -> np.ndarray:
        key = (s, a)
        hit = self._cache.get(key)
        if hit is not None:
            return hit
        fx = (s[0] - X_MIN) / (X_MAX - X_MIN) * self.tiles
        fv = (s[1] + V_MAX) / (2 * V_MAX) * self.tiles
        i = np.arange(self.tilings)
        cx = np.floor(fx + i / self.tilings).astype(int)
        cv = np.floor(fv + 3 * i / self.tilings % 1.0).astype(int)
        idx = (a * self.tilings + i) * self.per_tiling + cx * (self.tiles + 1) + cv
        if len(self._cache) > 200_000:
            self._cache.clear()
        self._cache[key] = idx
        return idx


class _Linear:
    def __init__(self, coder: TileCoder, alpha: float, epsilon: float, rng):
        if not 0.0 < alpha <= 1.0:
            raise ProblemError(f"alpha={alpha} is out of range (0, 1]")
        self.coder, self.alpha = coder, alpha / coder.tilings
        self.epsilon, self.rng = check_probability("epsilon", epsilon), rng
        self.w = np.zeros(coder.size)

    def q(self, s, a) -> float:
        return float(self.w[self.coder.active(s, a)].sum())

    def act(self, s) -> int:
        if self.epsilon and self.rng.uniform() < self.epsilon:
            return int(self.rng.integers(N_ACTIONS))
        q = np.array([self.q(s, a) for a in range(N_ACTIONS)])
        best = np.flatnonzero(q >= q.max() - 1e-12)
        return int(best[0] if len(best) == 1 else self.rng.choice(best))


class DelayedSarsa(_Linear):
    """Sarsa(lambda) with replacing traces, on the (delayed) observation."""

    def __init__(self, lam: float, rng, coder=None, alpha: float = 0.3, epsilon: float = 0.0):
        super().__init__(coder or TileCoder(), alpha, epsilon, rng)
        self.lam = check_probability("lambda", lam)
        self.e = np.zeros(self.coder.size)

    def begin(self, obs) -> int:
        self.e[:] = 0.0
        self.s, self.a = obs, self.act(obs)
        return self.a

    def _update(self, delta: float) -> None:
        if self.lam == 0.0:
            self.w[self.coder.active(self.s, self.a)] += self.alpha * delta
            return
        for b in range(N_ACTIONS):  # replacing: the state's other actions' traces cleared
            self.e[self.coder.active(self.s, b)] = 0.0
        self.e[self.coder.active(self.s, self.a)] = 1.0
        self.w += self.alpha * delta * self.e
        self.e *= self.lam

    def observe(self, r: float, obs) -> int:
        a2 = self.act(obs)
        self._update(r + self.q(obs, a2) - self.q(self.s, self.a))
        self.s, self.a = obs, a2
        return a2

    def end(self, r: float) -> None:
        self._update(r - self.q(self.s, self.a))


class _Scaled:
    """A sparse increment (indices, value) times a weight, for the schedules; ``s`` the state
    estimate it backs up (for an eligibility trace)."""

    __slots__ = ("idx", "v", "s")

    def __init__(self, idx, v, s=None):
        self.idx, self.v, self.s = idx, v, s

    def __mul__(self, c):
        return _Scaled(self.idx, self.v * c, self.s)

    __rmul__ = __mul__

    def __sub__(self, other):
        return _Pair(self, other)


class _Pair:
    __slots__ = ("a", "b")

    def __init__(self, a, b):
        self.a, self.b = a, b

    def __mul__(self, c):
        return _Pair(self.a * c, self.b * c)

    __rmul__ = __mul__


def _apply_sparse(w: np.ndarray, dw) -> None:
    if isinstance(dw, _Pair):
        _apply_sparse(w, dw.a)
        w[dw.b.idx] -= dw.b.v
    else:
        w[dw.idx] += dw.v


class _Tracked(_Linear):
    """What MBS and mu-smoothed Sarsa share: the learned model, the state estimates it gives
    (the observed states, and the latest one rolled forward through the actions taken since),
    acting on the estimate of the current state, and Sarsa backups of the steps (i, a_i, r_i)
    on a schedule of :mod:`errand.policy.smoothing`."""

    GRID = 40

    def __init__(self, delay: int, rng, coder, alpha, epsilon):
        super().__init__(coder or TileCoder(), alpha, epsilon, rng)
        self.k = check_delay(delay)
        g = self.GRID
        self.model_sum = np.zeros((N_ACTIONS, g, g, 2))
        self.model_n = np.zeros((N_ACTIONS, g, g))
        self.learner = Learner(self._estimate, self._increment, self._apply)

    # -- the model
    def _cell(self, s):
        g = self.GRID
        cx = min(g - 1, int((s[0] - X_MIN) / (X_MAX - X_MIN) * g))
        cv = min(g - 1, max(0, int((s[1] + V_MAX) / (2 * V_MAX) * g)))
        return cx, cv

    def predict(self, s, a):
        """The model's next state (the state itself where it has seen nothing yet)."""
        cx, cv = self._cell(s)
        n = self.model_n[a, cx, cv]
        if n == 0:
            return s
        dx, dv = self.model_sum[a, cx, cv] / n
        v = min(max(s[1] + dv, -V_MAX), V_MAX)
        x = min(max(s[0] + dx, X_MIN), X_MAX)
        return (x, 0.0 if x == X_MIN else v)

    def _learn_model(self, j: int) -> None:
        s, s2, a = self.known[j - 1], self.known[j], self.actions[j - 1]
        cx, cv = self._cell(s)
        self.model_sum[a, cx, cv] += (s2[0] - s[0], s2[1] - s[1])
        self.model_n[a, cx, cv] += 1

    def _track(self) -> None:
        """The estimates of the states not observed yet, s_{j+1}..s_t (j the latest observed)."""
        j = len(self.known) - 1
        s, self.rolled = self.known[j], {}
        for i in range(j + 1, self.t + 1):
            s = self.predict(s, self.actions[i - 1])
            self.rolled[i] = s

    def state_estimate(self, i: int):
        """Step i's state: observed, or the model's roll-out to it."""
        return self.known[i] if i < len(self.known) else self.rolled[i]

    def current_estimate(self):
        return self.state_estimate(self.t)

    # -- the schedule's callables
    def _estimate(self, step: Step, lag: int):
        return self.state_estimate(step.data[0])

    def _increment(self, step: Step, s, nxt: Step | None, s_next):
        a, r = step.data[1], step.data[2]
        target = r + (self.q(s_next, nxt.data[1]) if nxt is not None else 0.0)
        delta = target - self.q(s, a)
        return _Scaled(self.coder.active(s, a), self.alpha * delta, s), delta

    def _apply(self, dw) -> None:
        _apply_sparse(self.w, dw)

    # -- acting
    def _decide(self) -> int:
        self.a = self.act(self.current_estimate())
        self.actions.append(self.a)
        self._rec = [self.t, self.a, 0.0]
        self.schedule.step(self._rec)
        return self.a

    def begin(self, obs) -> int:
        self.known, self.actions, self.rolled, self.t = [obs], [], {}, 0
        return self._decide()

    def observe(self, r: float, obs) -> int:
        self._rec[2] = float(r)
        self.t += 1
        if self.t - self.k >= len(self.known):  # obs is s_{t-k}, new
            self.known.append(obs)
            self._learn_model(len(self.known) - 1)
        self._track()
        return self._decide()

    def end(self, r: float, states=None) -> None:
        """``states``: s_0..s_T, every state of the episode, revealed once it is over (the last
        k were not yet observed); the pending backups are made on them."""
        self._rec[2] = float(r)
        if states is not None:
            self.known = list(states)
        self.schedule.end()


class MBS(_Tracked):
    """Model-based simulation: acts on the model's estimate of the current state; backs up each
    transition once its states are observed (the k-delayed backup, on exact states)."""

    def __init__(self, delay: int, rng, coder=None, alpha: float = 0.3, epsilon: float = 0.0):
        super().__init__(delay, rng, coder, alpha, epsilon)
        self.schedule = KSmoothing(self.learner, self.k)


class MuSmoothedSarsa(_Tracked):
    """Acts as MBS does; backs up each transition at once on the model's estimates and corrects
    the backup, by its variability trace, as the estimates change (mu-smoothing).

    ``lam`` > 0 adds an eligibility trace (replacing, over the estimates' tile codes, as
    :class:`DelayedSarsa`'s): each transition's first backup goes along it, Sarsa(lambda) on the
    estimates, while the corrections stay on the transition's own weights; ``correction_step``
    scales the corrections (1: as made). With no delay and ``lam`` it is Sarsa(lambda)."""

    def __init__(self, delay: int, mu: float, rng, coder=None, alpha: float = 0.3,
                 epsilon: float = 0.0, tol: float = 0.05, lam: float = 0.0,
                 correction_step: float = 1.0):  # fmt: skip
        super().__init__(delay, rng, coder, alpha, epsilon)
        self.lam = check_probability("lambda", lam)
        if not 0.0 < correction_step <= 1.0:
            raise ProblemError(f"correction_step={correction_step} is out of range (0, 1]")
        self.correction_step = correction_step
        self.e = np.zeros(self.coder.size) if self.lam else None
        self.schedule = MuSmoothing(self.learner, mu, tol=tol, max_lag=50)

    def begin(self, obs) -> int:
        if self.e is not None:
            self.e[:] = 0.0
        return super().begin(obs)

    def _apply(self, dw) -> None:
        if isinstance(dw, _Pair):  # a correction (the new backup less the old)
            _apply_sparse(self.w, dw * self.correction_step if self.correction_step < 1 else dw)
        elif self.e is None:
            _apply_sparse(self.w, dw)
        else:  # a first backup, along the eligibility trace
            for b in range(N_ACTIONS):
                self.e[self.coder.active(dw.s, b)] = 0.0
            self.e[dw.idx] = 1.0
            self.w += dw.v * self.e
            self.e *= self.lam


class _Schedule:
    """The schedule interface (``step``, ``end``, ``clear``) of an agent that is its own."""

    def __init__(self, step, end, clear):
        self.step, self.end, self.clear = step, end, clear


class TracesSarsa(_Tracked):
    """Algorithm 4 as section 6.3 writes it (:class:`errand.smoothed_rl.learners.TracesQ`), on
    the tile-coded Q: acts as MBS; each weight a step's (estimate, action) activates carries a
    replacing variability trace. The step's r - Q(s_t, a_t), on the estimate of s_t it acted on,
    is backed up at once; each traced weight, visited at step nu, then gets (1 - mu) mu^(t - nu)
    Q(estimate of s_{nu+1} now, a_{nu+1}) at every step t, the rest of its weight on the estimate
    of the time when the weight is active again (eq. 6.3), its trace falls below ``tol``, or the
    episode ends (on the true states)."""

    def __init__(self, delay: int, mu: float, rng, coder=None, alpha: float = 0.3,
                 epsilon: float = 0.0, tol: float = 0.05):  # fmt: skip
        super().__init__(delay, rng, coder, alpha, epsilon)
        if not 0.0 <= mu < 1.0:
            raise ProblemError(f"mu={mu} is out of range [0, 1)")
        if not 0.0 < tol < 1.0:
            raise ProblemError(f"tol={tol} is out of range (0, 1)")
        self.mu, self.tol = float(mu), tol
        self.schedule = _Schedule(self._step, self._end, self._cut)
        self._clear()

    def _clear(self) -> None:
        self.traces: dict[int, tuple[int, int]] = {}  # weight index -> (nu, a_{nu+1})
        self._prev = None  # (step record, the estimate it acted on)

    def _values(self):
        """V(nu, a) = Q(the estimate of s_{nu+1} now, a), memoised for one step."""
        memo = {}

        def value(nu: int, a: int) -> float:
            if (nu, a) not in memo:
                memo[nu, a] = self.q(self.state_estimate(nu + 1), a)
            return memo[nu, a]

        return value

    def _learn(self, rec, s_t, a_next) -> None:
        t, a, r = rec
        mu, value, dq = self.mu, self._values(), {}
        idx = [int(i) for i in self.coder.active(s_t, a)]
        for i in idx:  # a revisit truncates the previous visit's backup (eq. 6.3)
            if i in self.traces:
                nu, an = self.traces.pop(i)
                dq[i] = dq.get(i, 0.0) + mu ** (t - nu) * value(nu, an)
        q_sa = self.q(s_t, a)
        for i in idx:
            dq[i] = dq.get(i, 0.0) + r - q_sa
        for i, (nu, an) in self.traces.items():
            dq[i] = dq.get(i, 0.0) + (1.0 - mu) * mu ** (t - nu) * value(nu, an)
        if a_next is None:  # the end: every trace closes on the true states; s_{t+1} terminal
            for i, (nu, an) in self.traces.items():
                dq[i] += mu ** (t - nu + 1) * value(nu, an)
            self.traces = {}
        else:
            v_now = value(t, a_next)
            for i in idx:
                dq[i] += (1.0 - mu) * v_now
                self.traces[i] = (t, a_next)
            for i in [i for i, (nu, _) in self.traces.items() if mu ** (t + 1 - nu) < self.tol]:
                nu, an = self.traces.pop(i)
                dq[i] = dq.get(i, 0.0) + mu ** (t + 1 - nu) * value(nu, an)
        for i, v in dq.items():
            self.w[i] += self.alpha * v

    def _cut(self) -> None:
        """An episode cut short: every trace closes on the latest estimates (the last step's
        reward is not known yet: it is not learned from)."""
        value, t = self._values(), self.t
        for i, (nu, an) in self.traces.items():
            self.w[i] += self.alpha * self.mu ** (t - nu) * value(nu, an)
        self._clear()

    def _step(self, rec) -> None:
        """Step t's record (t, a_t, r_t, r filled in later): step t - 1 is learned from."""
        if self._prev is not None:
            self._learn(self._prev[0], self._prev[1], rec[1])
        self._prev = (rec, self.current_estimate())

    def _end(self) -> None:
        if self._prev is not None:
            self._learn(self._prev[0], self._prev[1], None)
        self._clear()


def run_episode(agent, delay: int, rng: np.random.Generator, max_steps: int = 5000) -> int:
    """One episode of Delayed Mountain Car; its number of steps (``max_steps`` if cut)."""
    delay = check_delay(delay)
    states = [mc_reset(rng)]
    a = agent.begin(states[0])
    for t in range(1, max_steps + 1):
        s, done = mc_step(states[-1], a)
        states.append(s)
        if done:
            if isinstance(agent, DelayedSarsa):
                agent.end(-1.0)
            else:
                agent.end(-1.0, states)
            return t
        a = agent.observe(-1.0, states[max(0, t - delay)])
    if not isinstance(agent, DelayedSarsa):
        agent.schedule.clear()
    return max_steps
