"""The baselines the thesis compares with: Ng & Russell's (2000) linear-programming IRL (BIRL's,
ch. 2) and potential-based shaping (Ng, Harada & Russell 1999; BRS's, ch. 4)."""

from __future__ import annotations

import numpy as np

from ..mdp import MDP


def expert_policy(mdp: MDP, demos) -> dict[int, int]:
    """The demonstrated action of each demonstrated state (the most frequent; ties: lowest)."""
    counts: dict[int, np.ndarray] = {}
    for s, a in np.asarray(demos, dtype=int).reshape(-1, 2):
        counts.setdefault(int(s), np.zeros(mdp.n_actions, dtype=int))[a] += 1
    return {s: int(np.argmax(c)) for s, c in counts.items()}


def lp_irl(mdp: MDP, demos, r_max: float = 1.0, l1: float = 0.0) -> np.ndarray:
    """Ng & Russell's LP: the state reward R, |R| <= r_max, under which the demonstrated action of
    every demonstrated state is optimal, maximising sum_s min_{a != pi(s)} (P_pi(s) - P_a(s)) (I -
    gamma P_pi)^-1 R - l1 |R|_1. Undemonstrated states follow action 0 in P_pi and carry no
    constraint."""
    from scipy.optimize import linprog

    S, A = mdp.n_states, mdp.n_actions
    pol = expert_policy(mdp, demos)
    pi = np.array([pol.get(s, 0) for s in range(S)])
    P_pi = mdp.P[pi, np.arange(S)]
    M = np.linalg.inv(np.eye(S) - mdp.gamma * P_pi)
    # Variables x = [R (S), t (S), u (S)]: maximise sum t - l1 sum u.
    c = np.concatenate([np.zeros(S), -np.ones(S), l1 * np.ones(S)])
    rows, rhs = [], []
    for s, a_star in pol.items():
        for a in range(A):
            if a == a_star:
                continue
            d = (mdp.P[a_star, s] - mdp.P[a, s]) @ M  # (S,): the advantage of a* over a, in R
            rows.append(np.concatenate([-d, np.eye(S)[s], np.zeros(S)]))  # t_s <= d R
            rhs.append(0.0)
            rows.append(np.concatenate([-d, np.zeros(2 * S)]))  # d R >= 0
            rhs.append(0.0)
    for s in range(S):
        e = np.eye(S)[s]
        rows.append(np.concatenate([e, np.zeros(S), -e]))  # R_s <= u_s
        rows.append(np.concatenate([-e, np.zeros(S), -e]))  # -R_s <= u_s
        rhs += [0.0, 0.0]
    for s in range(S):  # t of an undemonstrated state is pinned to 0
        if s not in pol:
            row = np.zeros(3 * S)
            row[S + s] = 1.0
            rows.append(row)
            rhs.append(0.0)
    bounds = [(-r_max, r_max)] * S + [(None, None)] * S + [(0, None)] * S
    res = linprog(c, A_ub=np.array(rows), b_ub=np.array(rhs), bounds=bounds, method="highs")
    if res.status != 0:
        raise RuntimeError(f"LP IRL: {res.message}")
    return res.x[:S]


def potential_shaping(mdp: MDP, phi: np.ndarray) -> np.ndarray:
    """F(s, a, s') = gamma phi(s') - phi(s) as an expected (S, A) reward bonus:
    E[F | s, a] = gamma sum_s' P[a, s, s'] phi(s') - phi(s). Added to any reward it leaves the
    optimal policies unchanged."""
    phi = np.asarray(phi, dtype=float)
    return mdp.gamma * (mdp.P @ phi).T - phi[:, None]
