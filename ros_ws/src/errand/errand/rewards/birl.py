"""Bayesian inverse reinforcement learning (thesis ch. 2): the posterior over state rewards given
an expert's demonstrations, sampled by GridWalk or PolicyWalk (Fig. 2.3, 2.4).

**Likelihood.** For demonstrations (s_i, a_i) and confidence alpha,

    P(D | R) = prod_i exp(alpha Q*(s_i, a_i; R)) / sum_b exp(alpha Q*(s_i, b; R)).

The per-state normaliser Z_i(R) depends on R and is kept (the thesis drops it from the posterior;
without it the posterior is not the one the likelihood defines).

**Rewards** lie on the grid R_min, R_min + delta, ..., R_max in every state; a chain moves one
state's reward by +-delta (a symmetric proposal: a step off the grid is a rejected move),
accepted with min(1, P(R') / P(R)).

**Priors** (log densities up to a constant, :func:`make_prior`): uniform; gaussian (sigma);
laplace (b); beta (a, b) on R rescaled to [0, 1] by the grid's ends; ising (J, H over the edges
of a lattice or of the MDP's transition graph: log p = J sum_edges R_i R_j + H sum_i R_i; J > 0
favours neighbours alike, J < 0 -- anti-ferromagnetic -- neighbours different); knowledge (a field
h from feature relevance, :mod:`errand.rewards.knowledge`: log p = kappa sum_s h_s R_s, plus J's
coupling if given).

**GridWalk** solves the MDP for every proposal. **PolicyWalk** keeps the current optimal policy
pi: for a proposal R' it evaluates Q^pi(R') from (I - gamma P_pi)^-1 (a product) and re-solves
(policy iteration, warm-started from pi) only when pi is no longer optimal under R', each further
policy's inverse a low-rank (Woodbury) update of the last (:class:`PolicyInverse`).
``Sampler.solves`` counts the solves (policy iterations) each made.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from ..mdp import MDP, policy_iteration, q_from_v

PRIORS = ("uniform", "gaussian", "laplace", "beta", "ising", "knowledge")
SAMPLERS = ("policywalk", "gridwalk")


@dataclass(frozen=True)
class RewardGrid:
    lo: float = -1.0
    hi: float = 1.0
    step: float = 0.5

    def __post_init__(self):
        if not self.hi > self.lo:
            raise ValueError(f"reward range [{self.lo}, {self.hi}] is empty")
        if not 0 < self.step <= self.hi - self.lo:
            raise ValueError(f"step {self.step} is out of range (0, {self.hi - self.lo}]")

    @property
    def values(self) -> np.ndarray:
        n = int(round((self.hi - self.lo) / self.step)) + 1
        return self.lo + self.step * np.arange(n)


def lattice_edges(rows: int, cols: int) -> list[tuple[int, int]]:
    out = []
    for r in range(rows):
        for c in range(cols):
            s = r * cols + c
            if c + 1 < cols:
                out.append((s, s + 1))
            if r + 1 < rows:
                out.append((s, s + cols))
    return out


def transition_edges(mdp: MDP) -> list[tuple[int, int]]:
    """Pairs of distinct states one step apart under some action."""
    reach = (mdp.P > 0).any(axis=0)
    reach = reach | reach.T
    return [(i, j) for i in range(mdp.n_states) for j in range(i + 1, mdp.n_states) if reach[i, j]]


def make_prior(name: str, grid: RewardGrid, mdp: MDP | None = None, **kw):
    """The log prior of R, (S,) -> float, up to a constant (see the module docstring)."""
    if name == "uniform":
        return lambda R: 0.0
    if name == "gaussian":
        sigma = float(kw.get("sigma", 1.0))
        return lambda R: float(-0.5 * np.sum((R / sigma) ** 2))
    if name == "laplace":
        b = float(kw.get("b", 1.0))
        return lambda R: float(-np.sum(np.abs(R)) / b)
    if name == "beta":
        a, b = float(kw.get("a", 0.5)), float(kw.get("b", 0.5))
        eps = 1e-3  # the grid's ends would be infinitely likely for a or b < 1

        def beta(R):
            x = np.clip((R - grid.lo) / (grid.hi - grid.lo), eps, 1 - eps)
            return float(np.sum((a - 1) * np.log(x) + (b - 1) * np.log1p(-x)))

        return beta
    if name == "ising":
        J, H = float(kw.get("J", 1.0)), float(kw.get("H", 0.0))
        if mdp is None:
            raise ValueError("the ising prior needs the MDP (its lattice or transition graph)")
        edges = lattice_edges(*mdp.lattice) if mdp.lattice else transition_edges(mdp)
        ii = np.array([e[0] for e in edges], dtype=int)
        jj = np.array([e[1] for e in edges], dtype=int)
        return lambda R: float(J * np.sum(R[ii] * R[jj]) + H * np.sum(R))
    if name == "knowledge":
        if "field" not in kw:
            raise ValueError("the knowledge prior needs its field (errand.rewards.knowledge)")
        h = np.asarray(kw["field"], dtype=float)
        kappa, J = float(kw.get("kappa", 2.0)), float(kw.get("J", 0.0))
        if J and mdp is None:
            raise ValueError("the knowledge prior's coupling J needs the MDP")
        edges = []
        if J:
            edges = lattice_edges(*mdp.lattice) if mdp.lattice else transition_edges(mdp)
        ii = np.array([e[0] for e in edges], dtype=int)
        jj = np.array([e[1] for e in edges], dtype=int)
        return lambda R: float(kappa * np.dot(h, R) + J * np.sum(R[ii] * R[jj]))
    raise ValueError(f"unknown prior {name!r}: expected one of {', '.join(PRIORS)}")


def log_likelihood(Q: np.ndarray, demos: np.ndarray, alpha: float) -> float:
    """sum_i alpha Q(s_i, a_i) - log sum_b exp(alpha Q(s_i, b)); ``demos`` (n, 2) int."""
    z = alpha * Q[demos[:, 0]]
    m = z.max(axis=1, keepdims=True)
    lse = m[:, 0] + np.log(np.exp(z - m).sum(axis=1))
    return float(np.sum(z[np.arange(len(demos)), demos[:, 1]] - lse))


def optimal_q(mdp: MDP, R: np.ndarray, pi0=None):
    pi, V, _ = policy_iteration(mdp, R, pi0)
    return q_from_v(mdp, R, V), pi


@dataclass
class PolicyInverse:
    """(I - gamma P_pi)^-1 of a policy pi, so that V^pi = inv @ R for a state reward R.

    :meth:`for_policy` gives another policy's from this one by the Woodbury identity when they
    differ in k states (rows D of P_pi): with W = -gamma (P_new - P_old)[D] (k x N),

        inv_new = inv - inv[:, D] (I_k + W inv[:, D])^-1 W inv,

    O(k N^2) against the O(N^3) of inverting anew: a PolicyWalk step that flips a few states'
    best actions costs a few products, not a solve. It inverts anew when k > N / 8, and after
    ``REFRESH`` updates in a row (round-off grows with each)."""

    mdp: MDP
    pi: np.ndarray
    inv: np.ndarray
    updates: int = 0
    REFRESH = 64

    @classmethod
    def of(cls, mdp: MDP, pi: np.ndarray) -> "PolicyInverse":
        S = mdp.n_states
        P_pi = mdp.P[pi, np.arange(S), :]
        return cls(mdp, np.array(pi), np.linalg.inv(np.eye(S) - mdp.gamma * P_pi))

    def for_policy(self, pi: np.ndarray) -> "PolicyInverse":
        D = np.flatnonzero(pi != self.pi)
        if len(D) == 0:
            return self
        S = self.mdp.n_states
        if len(D) > S // 8 or self.updates >= self.REFRESH:
            return PolicyInverse.of(self.mdp, pi)
        P = self.mdp.P
        W = -self.mdp.gamma * (P[pi[D], D, :] - P[self.pi[D], D, :])  # (k, N)
        WM = W @ self.inv
        core = np.eye(len(D)) + WM[:, D]
        inv = self.inv - self.inv[:, D] @ np.linalg.solve(core, WM)
        return PolicyInverse(self.mdp, np.array(pi), inv, self.updates + 1)

    def q(self, R: np.ndarray) -> np.ndarray:
        """Q^pi of the state reward R."""
        return q_from_v(self.mdp, R, self.inv @ R)


def _improve_from(inv: PolicyInverse, R: np.ndarray, Q: np.ndarray):
    """(Q*, pi*, its PolicyInverse) by policy iteration from ``inv.pi``, whose Q^pi is ``Q``:
    :func:`errand.mdp.policy_iteration`'s improvement rule (only where better by > 1e-12), each
    further policy evaluated through ``inv``'s updates."""
    S = np.arange(inv.mdp.n_states)
    pi = inv.pi
    for _ in range(1000):
        better = Q.max(axis=1) > Q[S, pi] + 1e-12
        if not better.any():
            return Q, pi, inv
        pi = np.where(better, Q.argmax(axis=1), pi)
        inv = inv.for_policy(pi)
        Q = inv.q(R)
    raise RuntimeError("policy iteration did not converge in 1000 iterations")


@dataclass
class Sampler:
    """One Markov chain over the reward grid (GridWalk or PolicyWalk)."""

    mdp: MDP
    demos: np.ndarray  # (n, 2) state and action indices
    grid: RewardGrid
    log_prior: object
    alpha: float = 1.0
    kind: str = "policywalk"
    rng: np.random.Generator = field(default_factory=np.random.default_rng)
    solves: int = 0
    accepted: int = 0
    steps: int = 0

    def __post_init__(self):
        if self.kind not in SAMPLERS:
            raise ValueError(f"unknown sampler {self.kind!r}: expected one of {SAMPLERS}")
        self.demos = np.asarray(self.demos, dtype=int).reshape(-1, 2)
        if len(self.demos) == 0:
            raise ValueError("no demonstrations")
        vals = self.grid.values
        self.idx = self.rng.integers(len(vals), size=self.mdp.n_states)
        self.R = vals[self.idx]
        self.Q, self.pi = optimal_q(self.mdp, self.R)
        self._inv = None  # PolicyWalk: the current policy's PolicyInverse
        self.solves = 1
        self.logp = self._logp(self.R, self.Q)

    def _logp(self, R, Q) -> float:
        return log_likelihood(Q, self.demos, self.alpha) + self.log_prior(R)

    def step(self) -> np.ndarray:
        vals = self.grid.values
        s = int(self.rng.integers(self.mdp.n_states))
        j = self.idx[s] + (1 if self.rng.uniform() < 0.5 else -1)
        self.steps += 1
        if not 0 <= j < len(vals):  # off the grid: a rejected move
            return self.R
        idx = self.idx.copy()
        idx[s] = j
        R = vals[idx]
        self.last_proposal, self.last_pi = R, self.pi
        if self.kind == "gridwalk":
            Q, pi = optimal_q(self.mdp, R)
            self.solves += 1
        else:
            # V^pi of the proposal from pi's (I - gamma P_pi)^-1: a product, no solve
            if self._inv is None:
                self._inv = PolicyInverse.of(self.mdp, self.pi)
            inv = self._inv
            Q = inv.q(R)
            S = np.arange(self.mdp.n_states)
            if np.any(Q.max(axis=1) > Q[S, self.pi] + 1e-12):  # pi no longer optimal
                Q, pi, inv = _improve_from(inv, R, Q)
                self.solves += 1
            else:
                pi = self.pi
        logp = self._logp(R, Q)
        if np.log(self.rng.uniform()) < logp - self.logp:
            self.idx, self.R, self.Q, self.pi, self.logp = idx, R, Q, pi, logp
            if self.kind != "gridwalk":
                self._inv = inv
            self.accepted += 1
        return self.R


@dataclass
class Posterior:
    samples: np.ndarray  # (chains, kept, S)
    acceptance_rate: float
    solves: int
    steps: int

    @property
    def mean(self) -> np.ndarray:
        return self.samples.reshape(-1, self.samples.shape[-1]).mean(axis=0)

    @property
    def std(self) -> np.ndarray:
        return self.samples.reshape(-1, self.samples.shape[-1]).std(axis=0)

    def r_hat(self) -> np.ndarray:
        """Gelman-Rubin potential scale reduction per state (1 = converged; NaN for one chain)."""
        m, n, _ = self.samples.shape
        if m < 2 or n < 2:
            return np.full(self.samples.shape[-1], np.nan)
        means = self.samples.mean(axis=1)
        W = self.samples.var(axis=1, ddof=1).mean(axis=0)
        B = n * means.var(axis=0, ddof=1)
        var = (n - 1) / n * W + B / n
        with np.errstate(divide="ignore", invalid="ignore"):
            return np.where(W > 0, np.sqrt(var / W), 1.0)

    def ess(self) -> np.ndarray:
        """Effective sample size per state (initial positive sequence of autocorrelations)."""
        m, n, S = self.samples.shape
        out = np.zeros(S)
        for s in range(S):
            x = self.samples[:, :, s]
            x = x - x.mean()
            var = np.mean(x * x)
            if var == 0:
                out[s] = m * n
                continue
            tau = 1.0
            for lag in range(1, n):
                rho = np.mean(x[:, lag:] * x[:, :-lag]) / var
                if rho <= 0:
                    break
                tau += 2 * rho
            out[s] = m * n / tau
        return out


def sample_posterior(mdp: MDP, demos, grid: RewardGrid, prior="uniform", sampler="policywalk",
                     alpha: float = 1.0, steps: int = 2000, chains: int = 2, burn_in: int = 500,
                     thin: int = 1, seed: int = 0, prior_args=None, progress=None,
                     map_chains=None) -> Posterior:  # fmt: skip
    """``chains`` chains of ``steps`` steps each, the first ``burn_in`` dropped, every ``thin``-th
    kept. ``progress(n)`` is called after every n steps (a progress bar). Each chain has its own
    generator (spawned from ``seed``), so ``map_chains`` (a ``map`` over worker processes, e.g.
    ``FanOut.map``) may run them at once and gives the same posterior; progress then comes a
    chain at a time."""
    if burn_in >= steps:
        raise ValueError(f"burn-in {burn_in} must be below the steps {steps}")
    make_prior(prior, grid, mdp, **(prior_args or {}))  # its errors here, not in a worker
    rngs = np.random.default_rng(seed).spawn(chains)
    jobs = [ChainJob(mdp, demos, grid, prior, prior_args, alpha, sampler, rngs[c], steps,
                     burn_in, thin) for c in range(chains)]  # fmt: skip
    if map_chains is None:
        results = [run_chain(j, progress) for j in jobs]
    else:
        results = []
        for r in map_chains(run_chain, jobs):
            results.append(r)
            if progress is not None:
                progress(steps - steps % 100)
    kept = [r[0] for r in results]
    acc, solves, total = (sum(r[i] for r in results) for i in (1, 2, 3))
    return Posterior(np.array(kept), acc / max(1, total), solves, total)


@dataclass(frozen=True)
class ChainJob:
    """One MCMC chain of :func:`sample_posterior` (picklable: a worker process runs it)."""

    mdp: MDP
    demos: object
    grid: RewardGrid
    prior: str
    prior_args: dict | None
    alpha: float
    sampler: str
    rng: np.random.Generator
    steps: int
    burn_in: int
    thin: int


def run_chain(job: ChainJob, progress=None) -> tuple:
    """(kept samples, accepted, MDP solves, steps) of one chain."""
    log_prior = make_prior(job.prior, job.grid, job.mdp, **(job.prior_args or {}))
    ch = Sampler(job.mdp, job.demos, job.grid, log_prior, job.alpha, job.sampler, job.rng)
    out = []
    for i in range(job.steps):
        R = ch.step()
        if i >= job.burn_in and (i - job.burn_in) % job.thin == 0:
            out.append(R.copy())
        if progress is not None and (i + 1) % 100 == 0:
            progress(100)
    return out, ch.accepted, ch.solves, ch.steps


def exact_posterior(mdp: MDP, demos, grid: RewardGrid, prior="uniform", alpha: float = 1.0,
                    prior_args=None):  # fmt: skip
    """Every reward vector of the grid and its posterior probability (enumeration; tiny MDPs)."""
    import itertools

    demos = np.asarray(demos, dtype=int).reshape(-1, 2)
    log_prior = make_prior(prior, grid, mdp, **(prior_args or {}))
    vals = grid.values
    Rs = np.array(list(itertools.product(vals, repeat=mdp.n_states)))
    logp = np.array(
        [log_likelihood(optimal_q(mdp, R)[0], demos, alpha) + log_prior(R) for R in Rs]
    )
    p = np.exp(logp - logp.max())
    return Rs, p / p.sum()
