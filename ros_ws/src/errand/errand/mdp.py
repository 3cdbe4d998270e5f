"""Tabular MDPs, shared by the reward trainers (thesis ch. 2 and 4, :mod:`errand.rewards`) and
smoothed RL's problems (ch. 5 and 6, :mod:`errand.smoothed_rl`): solving, evaluating, generating,
reading.

An :class:`MDP` has S states, A actions, transitions ``P[a, s, s']`` and a discount ``gamma``;
rewards are state rewards R(s) (the thesis' BIRL setting), given apart from the MDP so that one MDP
is solved for many rewards. Q(s, a) = R(s) + gamma * sum_s' P[a, s, s'] V(s').

- :func:`value_iteration`, :func:`policy_iteration` (warm-startable from a policy),
  :func:`policy_evaluation` (a linear solve), :func:`q_from_v`;
- :func:`random_mdp` (N states, sparse random transitions), :func:`gridworld`;
- :func:`load_mdp`, :func:`load_demos`: the YAML formats of docs/rewards.md (an MDP, and BIRL's
  demonstrations on it), every error naming the file, the key and the reason; :func:`mdp_yaml`
  writes the first.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import numpy as np


class MDPError(ValueError):
    """A malformed MDP file: ``file: key: reason``."""


@dataclass(frozen=True)
class MDP:
    states: tuple[str, ...]
    actions: tuple[str, ...]
    P: np.ndarray  # (A, S, S), rows sum to 1
    gamma: float
    features: dict = field(default_factory=dict)  # {state: {feature: value}}
    reward: np.ndarray | None = None  # (S,) the true reward, for evaluation
    lattice: tuple[int, int] | None = None  # (rows, cols) for the Ising neighbourhood
    concepts: dict = field(default_factory=dict)  # {feature: concept}, for the knowledge prior
    goal: str = ""  # the goal's concept, for the knowledge prior

    @property
    def n_states(self) -> int:
        return len(self.states)

    @property
    def n_actions(self) -> int:
        return len(self.actions)


def _sa(R) -> np.ndarray:
    """A state reward (S,) or a state-action reward (S, A), as (S, 1) or (S, A)."""
    R = np.asarray(R, dtype=float)
    return R[:, None] if R.ndim == 1 else R


def q_from_v(mdp: MDP, R: np.ndarray, V: np.ndarray) -> np.ndarray:
    """(S, A) Q(s, a) = R(s) (or R(s, a)) + gamma * E[V(s') | s, a]."""
    return _sa(R) + mdp.gamma * (mdp.P @ V).T


def policy_evaluation(mdp: MDP, R: np.ndarray, pi: np.ndarray) -> np.ndarray:
    """V^pi by the linear solve (I - gamma P_pi) V = R_pi; ``pi`` (S,) action indices."""
    S = mdp.n_states
    pi = np.asarray(pi)
    P_pi = mdp.P[pi, np.arange(S), :]
    R_pi = np.broadcast_to(_sa(R), (S, mdp.n_actions))[np.arange(S), pi]
    return np.linalg.solve(np.eye(S) - mdp.gamma * P_pi, R_pi)


def greedy(Q: np.ndarray) -> np.ndarray:
    """The greedy policy of (S, A) Q; ties go to the lowest action index."""
    return np.argmax(Q, axis=1)


def value_iteration(mdp: MDP, R: np.ndarray, tol: float = 1e-10, max_iter: int = 100_000):
    """(V*, pi*) by value iteration to sup-norm change below ``tol`` (1 - gamma) / gamma."""
    V = np.zeros(mdp.n_states)
    eps = tol * (1 - mdp.gamma) / max(mdp.gamma, 1e-12)
    for _ in range(max_iter):
        Q = q_from_v(mdp, R, V)
        V_new = Q.max(axis=1)
        if np.max(np.abs(V_new - V)) < eps:
            V = V_new
            break
        V = V_new
    return V, greedy(q_from_v(mdp, R, V))


def policy_iteration(mdp: MDP, R: np.ndarray, pi0: np.ndarray | None = None, max_iter: int = 1000):
    """(pi*, V*, iterations) by policy iteration, from ``pi0`` (warm start) or action 0. A policy
    is improved only where another action is better by more than 1e-12 (no cycling on ties)."""
    S = mdp.n_states
    pi = np.zeros(S, dtype=int) if pi0 is None else np.array(pi0, dtype=int)
    for it in range(1, max_iter + 1):
        V = policy_evaluation(mdp, R, pi)
        Q = q_from_v(mdp, R, V)
        best = greedy(Q)
        better = Q[np.arange(S), best] > Q[np.arange(S), pi] + 1e-12
        if not better.any():
            return pi, V, it
        pi = np.where(better, best, pi)
    raise RuntimeError(f"policy iteration did not converge in {max_iter} iterations")


def random_mdp(n_states: int, n_actions: int, rng: np.random.Generator, gamma: float = 0.95,
               branching: int = 3) -> MDP:  # fmt: skip
    """N states, each (state, action) moving to ``branching`` random next states with Dirichlet
    probabilities (the thesis' random MDPs, 2.5)."""
    P = np.zeros((n_actions, n_states, n_states))
    for a in range(n_actions):
        for s in range(n_states):
            nxt = rng.choice(n_states, size=min(branching, n_states), replace=False)
            P[a, s, nxt] = rng.dirichlet(np.ones(len(nxt)))
    return MDP(tuple(f"s{i}" for i in range(n_states)), tuple(f"a{i}" for i in range(n_actions)),
               P, gamma)  # fmt: skip


MOVES = {"north": (-1, 0), "south": (1, 0), "west": (0, -1), "east": (0, 1)}


def gridworld(rows: int, cols: int, gamma: float = 0.9, slip: float = 0.0,
              reward=None) -> MDP:  # fmt: skip
    """A rows x cols grid, actions north/south/west/east; the intended move with probability
    1 - slip, each other move with slip / 3; a move off the grid stays put."""
    S = rows * cols
    names = tuple(f"r{r}c{c}" for r in range(rows) for c in range(cols))
    P = np.zeros((4, S, S))
    for s in range(S):
        r, c = divmod(s, cols)
        for a, move in enumerate(MOVES.values()):
            for b, other in enumerate(MOVES.values()):
                p = 1.0 - slip if a == b else slip / 3.0
                rr, cc = r + other[0], c + other[1]
                t = rr * cols + cc if 0 <= rr < rows and 0 <= cc < cols else s
                P[a, s, t] += p
    R = None if reward is None else np.asarray(reward, dtype=float).reshape(S)
    return MDP(names, tuple(MOVES), P, gamma, reward=R, lattice=(rows, cols))


def _err(path, key, reason) -> MDPError:
    return MDPError(f"{path}: {key}: {reason}")


def read_yaml(path: Path):
    """A YAML file's contents; an unreadable file or bad YAML is an MDPError naming the file."""
    import yaml

    try:  # libyaml's safe loader where the wheel has it: the 200 kB MDPs in 0.1 s, not 0.7 s
        return yaml.load(path.read_text(), Loader=getattr(yaml, "CSafeLoader", yaml.SafeLoader))
    except OSError as exc:
        raise MDPError(f"{path}: cannot read: {exc.strerror}") from None
    except UnicodeDecodeError as exc:
        raise MDPError(f"{path}: not text: {exc}") from None
    except yaml.YAMLError as exc:
        raise MDPError(f"{path}: not YAML: {exc}") from None


def load_mdp(path: str | Path) -> MDP:
    """An MDP from YAML: ``states``, ``actions``, ``gamma``, ``transitions: {action: {state:
    {next: p}}}`` (a missing (action, state) stays put; every row sums to 1), optional
    ``features``, ``reward``, ``lattice``, ``concepts`` and ``goal`` (the knowledge prior's)."""
    path = Path(path)
    data = read_yaml(path)
    if not isinstance(data, dict):
        raise _err(path, "<top>", "expected a mapping")
    for key in ("states", "actions", "gamma", "transitions"):
        if key not in data:
            raise _err(path, key, "missing")
    states, actions = data["states"], data["actions"]
    for key, names in (("states", states), ("actions", actions)):
        if not isinstance(names, list) or not names or len(set(map(str, names))) != len(names):
            raise _err(path, key, "expected a non-empty list of distinct names")
    states, actions = tuple(map(str, states)), tuple(map(str, actions))
    si, ai = {s: i for i, s in enumerate(states)}, {a: i for i, a in enumerate(actions)}
    try:
        gamma = float(data["gamma"])
    except (TypeError, ValueError, OverflowError):
        raise _err(path, "gamma", f"not a number: {data['gamma']!r}") from None
    if not 0.0 <= gamma < 1.0:
        raise _err(path, "gamma", f"{gamma} is out of range [0, 1)")
    S, A = len(states), len(actions)
    P = np.zeros((A, S, S))
    P[:, np.arange(S), np.arange(S)] = 1.0  # a missing (action, state) stays put
    trans = data["transitions"]
    if not isinstance(trans, dict):
        raise _err(path, "transitions", "expected {action: {state: {next_state: probability}}}")
    for a, rows in trans.items():
        if str(a) not in ai:
            raise _err(path, f"transitions.{a}", "unknown action")
        if not isinstance(rows, dict):
            raise _err(path, f"transitions.{a}", "expected {state: {next_state: probability}}")
        for s, row in rows.items():
            key = f"transitions.{a}.{s}"
            if str(s) not in si:
                raise _err(path, key, "unknown state")
            if not isinstance(row, dict) or not row:
                raise _err(path, key, "expected {next_state: probability}")
            p = np.zeros(S)
            for t, q in row.items():
                if str(t) not in si:
                    raise _err(path, f"{key}.{t}", "unknown state")
                try:
                    q = float(q)
                except (TypeError, ValueError, OverflowError):
                    raise _err(path, f"{key}.{t}", f"not a number: {q!r}") from None
                if not np.isfinite(q) or q < 0:
                    raise _err(path, f"{key}.{t}", f"probability {q} is negative or not finite")
                p[si[str(t)]] += q
            if abs(p.sum() - 1.0) > 1e-6:
                raise _err(path, key, f"probabilities sum to {p.sum():.6g}, not 1")
            P[ai[str(a)], si[str(s)]] = p / p.sum()
    features = data.get("features") or {}
    if not isinstance(features, dict):
        raise _err(path, "features", "expected {state: {feature: value}}")
    for s in features:
        if str(s) not in si:
            raise _err(path, f"features.{s}", "unknown state")
    reward = None
    if data.get("reward") is not None:
        rw = data["reward"]
        if not isinstance(rw, dict):
            raise _err(path, "reward", "expected {state: value}")
        reward = np.zeros(S)
        for s, v in rw.items():
            if str(s) not in si:
                raise _err(path, f"reward.{s}", "unknown state")
            try:
                reward[si[str(s)]] = float(v)
            except (TypeError, ValueError, OverflowError):
                raise _err(path, f"reward.{s}", f"not a number: {v!r}") from None
            if not np.isfinite(reward[si[str(s)]]):
                raise _err(path, f"reward.{s}", f"{v!r} is not finite")
    lattice = data.get("lattice")
    if lattice is not None:
        whole = (
            isinstance(lattice, list)
            and len(lattice) == 2
            and all(isinstance(n, int) and not isinstance(n, bool) and n > 0 for n in lattice)
        )
        if not whole or lattice[0] * lattice[1] != S:
            raise _err(path, "lattice", f"expected [rows, cols] with rows * cols = {S}")
        lattice = (int(lattice[0]), int(lattice[1]))
    concepts = data.get("concepts") or {}
    if not isinstance(concepts, dict):
        raise _err(path, "concepts", "expected {feature: concept}")
    goal = data.get("goal") or ""
    if not isinstance(goal, str):
        raise _err(path, "goal", "expected the goal's concept, a string")
    return MDP(
        states, actions, P, gamma, {str(k): v for k, v in features.items()}, reward, lattice,
        {str(k): str(v) for k, v in concepts.items()}, goal,
    )  # fmt: skip


def load_demos(path: str | Path, mdp: MDP) -> np.ndarray:
    """(n, 2) state and action indices from ``demonstrations: [[s, a], ...]`` or
    ``trajectories: [[[s, a], ...], ...]``; unknown names and an empty set are refused."""
    path = Path(path)
    data = read_yaml(path)
    if not isinstance(data, dict) or not ({"demonstrations", "trajectories"} & set(data)):
        raise MDPError(f"{path}: demonstrations: missing (or trajectories)")
    pairs = []
    if "demonstrations" in data:
        pairs += [("demonstrations", i, p) for i, p in enumerate(data["demonstrations"] or [])]
    for t, traj in enumerate(data.get("trajectories") or []):
        pairs += [(f"trajectories[{t}]", i, p) for i, p in enumerate(traj or [])]
    if not pairs:
        raise MDPError(f"{path}: demonstrations: empty")
    si = {s: i for i, s in enumerate(mdp.states)}
    ai = {a: i for i, a in enumerate(mdp.actions)}
    out = []
    for key, i, p in pairs:
        if not isinstance(p, list) or len(p) != 2:
            raise MDPError(f"{path}: {key}[{i}]: expected [state, action], got {p!r}")
        s, a = str(p[0]), str(p[1])
        if s not in si:
            raise MDPError(f"{path}: {key}[{i}]: unknown state {s!r}")
        if a not in ai:
            raise MDPError(f"{path}: {key}[{i}]: unknown action {a!r}")
        out.append((si[s], ai[a]))
    return np.array(out, dtype=int)


def mdp_yaml(mdp: MDP) -> dict:
    """``mdp`` in the file format :func:`load_mdp` reads (rows that stay put left out)."""
    S = mdp.n_states
    trans = {}
    for a, name in enumerate(mdp.actions):
        rows = {}
        for s in range(S):
            if mdp.P[a, s, s] == 1.0:
                continue
            nz = np.flatnonzero(mdp.P[a, s])
            rows[mdp.states[s]] = {mdp.states[t]: round(float(mdp.P[a, s, t]), 12) for t in nz}
        if rows:
            trans[name] = rows
    out = {"states": list(mdp.states), "actions": list(mdp.actions), "gamma": float(mdp.gamma),
           "transitions": trans}  # fmt: skip
    if mdp.features:
        out["features"] = {s: dict(f) for s, f in mdp.features.items()}
    if mdp.reward is not None:
        out["reward"] = {s: float(r) for s, r in zip(mdp.states, mdp.reward) if r != 0}
    if mdp.lattice:
        out["lattice"] = list(mdp.lattice)
    if mdp.concepts:
        out["concepts"] = dict(mdp.concepts)
    if mdp.goal:
        out["goal"] = mdp.goal
    return out
