"""Motion of people (thesis 7.2.2): Brownian steps inside a region, accepted by Metropolis-Hastings
against the region's Gaussian, and rare Markov transitions between regions.

Within a region r with mean mu_r and covariance Sigma_r, a person at x proposes
x' = x + eps, eps ~ N(0, sigma_step^2 dt I), and accepts with probability

    min(1, N(x'; mu_r, Sigma_r) / N(x; mu_r, Sigma_r))

(the proposal is symmetric), rejecting proposals that land in a wall. The stationary distribution
is the region's Gaussian restricted to free space. Every ``period_s`` the region follows the Markov
chain ``P[r, :]``; after a change the person draws a goal from the new region's Gaussian and walks
there along the planner's path. The Markov state changes at once; the region label changes when the
walk arrives (:mod:`office_sim.entities`).
"""

from __future__ import annotations

import numpy as np


def log_gauss(x: np.ndarray, mean: np.ndarray, cov_inv: np.ndarray) -> np.ndarray:
    """Unnormalised log N(x; mean, cov) for x (N, 2), mean (N, 2), cov_inv (N, 2, 2)."""
    d = x - mean
    return -0.5 * np.einsum("ni,nij,nj->n", d, cov_inv, d)


def mh_step(
    pos: np.ndarray,
    mean: np.ndarray,
    cov_inv: np.ndarray,
    step_std_m: float,
    free: callable,
    rng: np.random.Generator,
) -> tuple[np.ndarray, np.ndarray]:
    """One Metropolis-Hastings Brownian step for N entities at once.

    Parameters
    ----------
    pos, mean : (N, 2) current positions and region means.
    cov_inv : (N, 2, 2) inverse region covariances.
    step_std_m : standard deviation of each coordinate of the proposal.
    free : maps (N, 2) points to an (N,) bool, True where a body may stand.

    Returns
    -------
    new_pos : (N, 2); accepted : (N,) bool.
    """
    prop = pos + rng.normal(0.0, step_std_m, pos.shape)
    log_ratio = log_gauss(prop, mean, cov_inv) - log_gauss(pos, mean, cov_inv)
    accept = (np.log(rng.uniform(size=len(pos))) < log_ratio) & free(prop)
    return np.where(accept[:, None], prop, pos), accept


def sample_region_gaussian(
    mean: np.ndarray,
    cov: np.ndarray,
    free: callable,
    rng: np.random.Generator,
    max_tries: int = 1000,
) -> np.ndarray:
    """A point from N(mean, cov) restricted to free space (rejection sampling)."""
    chol = np.linalg.cholesky(cov)
    for _ in range(max_tries):
        x = mean + chol @ rng.normal(size=2)
        if free(x[None])[0]:
            return x
    return np.asarray(mean, dtype=float).copy()


def markov_step(
    regions: np.ndarray, transition: np.ndarray, rng: np.random.Generator
) -> np.ndarray:
    """Next region of each entity: regions (N,) int, transition (N, R, R) row-stochastic."""
    rows = transition[np.arange(len(regions)), regions]  # (N, R)
    u = rng.uniform(size=(len(regions), 1))
    nxt = (np.cumsum(rows, axis=1) < u).sum(axis=1)
    return np.minimum(nxt, transition.shape[-1] - 1)
