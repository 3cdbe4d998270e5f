"""What the tracker knows about the office and the entities: regions and per-entity priors and
region transition models (from /office, errand_interfaces/OfficeMap), in plain arrays."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.linalg import fractional_matrix_power


@dataclass(frozen=True)
class RegionSet:
    """The office's regions as 2-D Gaussians: names (R,), means (R, 2), covariances (R, 2, 2)."""

    names: tuple[str, ...]
    means: np.ndarray
    covariances: np.ndarray

    def __post_init__(self):
        r = len(self.names)
        if self.means.shape != (r, 2) or self.covariances.shape != (r, 2, 2):
            raise ValueError("region arrays must be (R, 2) and (R, 2, 2)")
        if np.any(np.linalg.eigvalsh(self.covariances) <= 0):
            raise ValueError("region covariances must be positive definite")

    @property
    def size(self) -> int:
        return len(self.names)

    @property
    def chol(self) -> np.ndarray:
        return np.linalg.cholesky(self.covariances)

    def log_density(self, xy: np.ndarray) -> np.ndarray:
        """log N(x; mu_r, Sigma_r) for points (..., 2) against every region: (..., R)."""
        inv = np.linalg.inv(self.covariances)  # (R, 2, 2), symmetric
        dx = xy[..., 0, None] - self.means[:, 0]  # (..., R)
        dy = xy[..., 1, None] - self.means[:, 1]
        maha = inv[:, 0, 0] * dx * dx + 2 * inv[:, 0, 1] * dx * dy + inv[:, 1, 1] * dy * dy
        logdet = np.log(np.linalg.det(self.covariances))
        return -0.5 * (maha + logdet) - np.log(2 * np.pi)


@dataclass(frozen=True)
class EntityPrior:
    """One person or object: its prior over regions (R,) and its region transition matrix (R, R)
    over ``period_s`` seconds (identity for objects)."""

    id: str
    prior: np.ndarray
    transition: np.ndarray
    period_s: float

    def __post_init__(self):
        if (
            not np.all(np.isfinite(self.prior))
            or abs(self.prior.sum() - 1) > 1e-6
            or self.prior.min() < 0
        ):
            raise ValueError(f"entity '{self.id}': region_prior must be a distribution")
        if (
            not np.allclose(self.transition.sum(axis=1), 1.0, atol=1e-6)
            or self.transition.min() < 0
        ):
            raise ValueError(f"entity '{self.id}': transition_matrix rows must be distributions")
        if not self.period_s > 0:
            raise ValueError(f"entity '{self.id}': transition_period_s must be > 0")

    def transition_for(self, dt: float) -> np.ndarray:
        """P(region at t + dt | region at t) = P^(dt / period), rows renormalised.

        For the near-identity matrices of people (rare moves) the fractional power is a proper
        stochastic matrix to rounding; tiny negative entries are clipped."""
        if dt <= 0:
            return np.eye(len(self.prior))
        n = dt / self.period_s
        if abs(n - round(n)) < 1e-9:
            p = np.linalg.matrix_power(self.transition, int(round(n)))
        else:
            p = np.real(fractional_matrix_power(self.transition, n))
        p = np.clip(p, 0.0, None)
        return p / p.sum(axis=1, keepdims=True)


def tracking_models(regions, entities) -> tuple[RegionSet, list[EntityPrior]]:
    """The tracker's models of an office: the one way from an office description to them, for the
    tracker node (from /office) and the headless runners (from the simulator's office) alike.

    Parameters
    ----------
    regions : (name, mean (2,), covariance (2, 2)) of each region, in the office's order.
    entities : (id, prior (R,), transition (R, R), transition_period_s) of each person or object.
    """
    regions = list(regions)
    n = len(regions)
    region_set = RegionSet(
        tuple(name for name, _, _ in regions),
        np.array([mean for _, mean, _ in regions], dtype=float).reshape(n, 2),
        np.array([cov for _, _, cov in regions], dtype=float).reshape(n, 2, 2),
    )
    priors = [
        EntityPrior(
            eid,
            np.asarray(prior, dtype=float),
            np.asarray(transition, dtype=float).reshape(n, n),
            float(period),
        )
        for eid, prior, transition, period in entities
    ]
    return region_set, priors
