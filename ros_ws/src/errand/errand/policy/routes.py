"""Exact search over the orders in which a robot that carries one object at a time serves n
delivery tasks: dynamic programming over subsets, O(2^n n^2), vectorised over the subsets of each
size (n = 10 in about a millisecond).

A route serves the tasks one after the other, each by its pick-up and its delivery; with
``first_leg[k]`` the cost of serving task k first from where the robot is and ``legs[j, k]``
that of serving k right after j (from j's person),

    F[S][j] = min over k in S of  legs[j, k] + F[S - {k}][k],   F[{}][j] = 0,

and the shortest route that serves k first costs ``first_leg[k] + F[all - {k}][k]``. The oracle
(``errand_lab.oracle``) scores its candidates by it on the ground truth; the learned policy's
``route_regret`` feature on the beliefs.
"""

from __future__ import annotations

import numpy as np


def best_order(first_leg: np.ndarray, legs: np.ndarray) -> tuple[np.ndarray, list[int]]:
    """Exact search over the orders of n tasks.

    Parameters
    ----------
    first_leg : (n,) cost of serving task k first from where the robot is.
    legs : (n, n) cost of serving task k right after task j (``legs[j, k]``, from j's person).

    Returns
    -------
    (n,) the least total cost of a route that serves task k first, and the best order (ties to
    the lowest index).
    """
    first_leg = np.asarray(first_leg, dtype=float)
    legs = np.asarray(legs, dtype=float)
    n = len(first_leg)
    if n == 0:
        return np.zeros(0), []
    full = (1 << n) - 1
    masks = np.arange(1 << n)
    size = np.zeros(1 << n, dtype=int)
    for k in range(n):
        size += (masks >> k) & 1
    F = np.full((1 << n, n), np.inf)  # F[S, j]: serve every task of S, starting after task j
    F[0, :] = 0.0
    choice = np.zeros((1 << n, n), dtype=int)
    for s in range(1, n + 1):
        M = masks[size == s]
        best = np.full((len(M), n), np.inf)
        low = np.log2(M & -M).astype(int)  # each subset's lowest task: the choice when all tie
        arg = np.repeat(low[:, None], n, axis=1)
        for k in range(n):  # in index order, a strict improvement only: ties to the lowest k
            has = ((M >> k) & 1).astype(bool)
            cand = legs[:, k][None, :] + F[M[has] ^ (1 << k), k][:, None]
            better = cand < best[has]
            best[has] = np.where(better, cand, best[has])
            arg[has] = np.where(better, k, arg[has])
        F[M], choice[M] = best, arg
    total = np.array([first_leg[k] + F[full & ~(1 << k), k] for k in range(n)])
    order = [int(np.argmin(total))]
    mask = full & ~(1 << order[0])
    while mask:
        k = int(choice[mask, order[-1]])
        order.append(k)
        mask &= ~(1 << k)
    return total, order
