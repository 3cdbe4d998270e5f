"""Particle filters over the location of every entity (thesis 7.2-7.4, Table 7.1).

Model
-----
Each entity e (person or object) is tracked independently given the robot's path. Its state is
(region r, position x). Between updates, dt seconds apart:

- region: r' ~ P_e(dt)[r, :], with P_e(dt) = P_e^(dt / period_e) (the entity's Markov chain);
- position: a new region draws x' ~ N(mu_r', Sigma_r'); staying, x relaxes towards the region
  Gaussian, x' = mu_r + a (x - mu_r) + sqrt(1 - a^2) L_r eps, a = exp(-dt / tau), Sigma_r = L_r L_r^T,
  whose stationary law is exactly N(mu_r, Sigma_r);
- observation: the likelihoods of :mod:`errand.observation` (Eq. 7.2 when a detection names the
  entity, the best of them if several; Eq. 7.1, negative information, when none does).

Two filters behind one interface, batched over entities (arrays (E, ...); no Python loop over
particles):

:class:`RegionFilter` (the thesis' region-based filter). Every region holds a fixed block of n
particles, so no region ever loses its representation. The region masses W_r propagate exactly,
W' = W P(dt); the mass a region receives from others, W'_r - P_rr W_r, is carried by fresh particles
drawn from the region's Gaussian that replace the block's k lowest-weight ones (k = ceil(n *
incoming / W'_r)), whose mass goes to the rest. Resampling is per region, only where the region's
effective sample size falls below ``resample_threshold * n``, by systematic resampling, keeping the
region's mass.

:class:`BootstrapFilter` (the baseline of Fig. 7.5). M particles over (x, y); a particle's region is
read off its position (the most likely region Gaussian among the entity's reachable regions);
propagation samples the region chain per particle; resampling is global (systematic) when the
effective sample size falls below ``resample_threshold * M``.

Fixed-lag smoothing: each particle carries the regions of its ancestors at the last K updates
(``lag``); resampling and the region filter's fresh particles copy an ancestor's history. The
smoothed marginal at lag k is sum_i w_i [region of i's ancestor k updates back = r].

All weights are kept as log-weights normalised per entity.
"""

from __future__ import annotations

from abc import ABC, abstractmethod
from dataclasses import dataclass, field

import numpy as np
from ..observation import (FieldOfView, ObservationModel, log_likelihood_not_observed,
                           log_likelihood_observed)
from .models import EntityPrior, RegionSet
from .resampling import effective_sample_size, systematic_rows

FILTER_TYPES = ("region", "bootstrap")

#: An entity whose every particle has a likelihood below exp(LOG_IMPOSSIBLE) ~ 1e-300 got evidence
#: that is impossible under all of them (a filter in linear weights would see every weight
#: underflow to 0): it is re-seeded from its prior instead.
LOG_IMPOSSIBLE = -690.0


@dataclass(frozen=True)
class FilterConfig:
    """Attributes
    ----------
    particles_per_entity : particles for each entity (the region filter rounds down to a multiple of
        the number of regions).
    lag : K, the updates of region ancestry kept for fixed-lag smoothing (>= 1).
    resample_threshold : resample where ESS < threshold * (particles in the region / in total).
    relaxation_s : tau, time constant of the within-region motion model, seconds.
    """

    particles_per_entity: int = 1000
    lag: int = 5
    resample_threshold: float = 0.5
    relaxation_s: float = 5.0

    def __post_init__(self):
        for name, ok, rng in (("particles_per_entity", 10 <= self.particles_per_entity <= 1_000_000,
                               "[10, 1000000]"),
                              ("lag", 1 <= self.lag <= 1000, "[1, 1000]"),
                              ("resample_threshold", 0.0 <= self.resample_threshold <= 1.0, "[0, 1]"),
                              ("relaxation_s", 0.0 < self.relaxation_s <= 1e6, "(0, 1e6]")):
            if not ok:
                raise ValueError(f"{name}={getattr(self, name)} is out of range {rng}")


@dataclass
class Evidence:
    """One update's evidence: the field of view and, per entity index, its detections
    (each (x, y, bearing_rad))."""

    fov: FieldOfView
    model: ObservationModel
    detections: dict[int, list[tuple[float, float, float]]] = field(default_factory=dict)


def logsumexp(x: np.ndarray, axis: int) -> np.ndarray:
    """log sum exp along ``axis``; -inf where every entry is -inf."""
    m = np.max(x, axis=axis, keepdims=True)
    m = np.where(np.isfinite(m), m, 0.0)
    with np.errstate(divide="ignore"):
        return np.log(np.sum(np.exp(x - m), axis=axis)) + np.squeeze(m, axis=axis)


def region_sums(region: np.ndarray, weights: np.ndarray, num_regions: int) -> np.ndarray:
    """Per-entity sums of ``weights`` (E, M) by ``region`` index (E, M): (E, R)."""
    e_count = region.shape[0]
    flat = (np.arange(e_count)[:, None] * num_regions + region).ravel()
    return np.bincount(flat, weights=weights.ravel(), minlength=e_count * num_regions).reshape(
        e_count, num_regions)


def reachable(prior: np.ndarray, transition: np.ndarray) -> np.ndarray:
    """Regions reachable from the prior's support under the transition graph: (R,) bool."""
    reach = prior > 0
    adj = transition > 0
    while True:
        nxt = reach | adj[reach].any(axis=0)
        if (nxt == reach).all():
            return reach
        reach = nxt


class BeliefFilter(ABC):
    """The interface both filters share. ``entities`` are indexed 0..E-1 in the given order."""

    kind: str = ""

    def __init__(self, regions: RegionSet, entities: list[EntityPrior], config: FilterConfig,
                 rng: np.random.Generator):
        if not entities:
            raise ValueError("no entities to track")
        for e in entities:
            if e.prior.shape != (regions.size,) or e.transition.shape != (regions.size, regions.size):
                raise ValueError(f"entity '{e.id}': prior / transition do not match {regions.size} regions")
        self.regions = regions
        self.entities = list(entities)
        self.config = config
        self.rng = rng
        self._chol = regions.chol
        self._support = np.array([reachable(e.prior, e.transition) for e in entities])  # (E, R)
        self._p_cache: dict[float, np.ndarray] = {}
        self.updates = 0

    @property
    def num_entities(self) -> int:
        return len(self.entities)

    def transition(self, dt: float) -> np.ndarray:
        """(E, R, R) region transition matrices over dt (cached)."""
        key = round(dt, 9)
        if key not in self._p_cache:
            self._p_cache[key] = np.array([e.transition_for(dt) for e in self.entities])
        return self._p_cache[key]

    def _relax(self, xy: np.ndarray, region: np.ndarray, dt: float) -> np.ndarray:
        """Within-region motion (AR(1) towards N(mu_r, Sigma_r)) of positions xy (..., 2)."""
        a = np.exp(-dt / self.config.relaxation_s)
        mu = self.regions.means[region]
        eps = self.rng.standard_normal(xy.shape)
        noise = np.einsum("...ij,...j->...i", self._chol[region], eps)
        return mu + a * (xy - mu) + np.sqrt(1.0 - a * a) * noise

    def _draw(self, region: np.ndarray) -> np.ndarray:
        """Positions drawn from the region Gaussians, region (...,) -> (..., 2)."""
        eps = self.rng.standard_normal(region.shape + (2,))
        return self.regions.means[region] + np.einsum("...ij,...j->...i", self._chol[region], eps)

    def log_likelihood(self, xy: np.ndarray, evidence: Evidence) -> np.ndarray:
        """Observation log-likelihood of positions xy (E, M, 2) -> (E, M)."""
        e_count, m = xy.shape[:2]
        out = np.empty((e_count, m))
        unseen = [e for e in range(e_count) if not evidence.detections.get(e)]
        if unseen:
            flat = xy[unseen].reshape(-1, 2)
            out[unseen] = log_likelihood_not_observed(flat, evidence.fov, evidence.model).reshape(
                len(unseen), m)
        for e, dets in evidence.detections.items():
            if not dets:
                continue
            ll = [log_likelihood_observed(xy[e], np.array([x, y]), b, evidence.model, e_count)
                  for x, y, b in dets]
            out[e] = np.max(ll, axis=0)
        return out

    @abstractmethod
    def predict(self, dt: float) -> None:
        """Propagate every entity dt seconds (region transition, then motion)."""

    @abstractmethod
    def update(self, evidence: Evidence) -> list[int]:
        """Weight by the evidence and resample. Returns the entities re-seeded from their priors
        because the evidence was impossible under all their particles (see LOG_IMPOSSIBLE)."""

    @abstractmethod
    def region_probabilities(self) -> np.ndarray:
        """Filtered P(region) of every entity, (E, R)."""

    @abstractmethod
    def smoothed(self, k: int) -> np.ndarray:
        """Fixed-lag smoothed P(region k updates ago | all evidence so far), (E, R); 1 <= k <= lag."""

    @abstractmethod
    def particles(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Positions (E, M, 2), region indices (E, M), normalised weights (E, M)."""

    @abstractmethod
    def reseed(self, e: int) -> None:
        """Reset entity e to its prior."""

    def subsample(self, n: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """n particles per entity drawn by weight (for display): xy (E, n, 2), region (E, n),
        weight (E, n) (each 1/n)."""
        xy, reg, w = self.particles()
        idx = systematic_rows(w, self.rng, n)
        rows = np.arange(len(xy))[:, None]
        return xy[rows, idx], reg[rows, idx], np.full(idx.shape, 1.0 / n)

    def _check_k(self, k: int):
        if not 1 <= k <= self.config.lag:
            raise ValueError(f"lag k={k} is out of range [1, {self.config.lag}]")


class RegionFilter(BeliefFilter):
    """The region-based particle filter (thesis 7.4). See the module docstring."""

    kind = "region"

    def __init__(self, regions, entities, config, rng):
        super().__init__(regions, entities, config, rng)
        r = regions.size
        self.n = max(1, config.particles_per_entity // r)
        e_count = self.num_entities
        self._region = np.broadcast_to(np.arange(r)[None, :, None], (e_count, r, self.n))
        self.xy = np.zeros((e_count, r, self.n, 2))
        self.logw = np.zeros((e_count, r, self.n))
        self.hist = np.zeros((config.lag, e_count, r, self.n), dtype=np.int16)
        for e in range(e_count):
            self.reseed(e)

    @property
    def num_particles(self) -> int:
        return self.regions.size * self.n

    def reseed(self, e: int) -> None:
        r = self.regions.size
        self.xy[e] = self._draw(np.repeat(np.arange(r)[:, None], self.n, axis=1))
        with np.errstate(divide="ignore"):
            self.logw[e] = np.log(self.entities[e].prior)[:, None] - np.log(self.n)
        self.hist[:, e] = np.arange(r)[None, :, None]

    def _mass(self) -> np.ndarray:
        return np.exp(logsumexp(self.logw, axis=2))  # (E, R)

    def predict(self, dt: float) -> None:
        e_count, r, n = self.logw.shape
        p = self.transition(dt)  # (E, R, R)
        w_old = self._mass()
        w_new = np.einsum("es,esr->er", w_old, p)  # W' = W P(dt): exact region propagation
        stay = w_old * np.diagonal(p, axis1=1, axis2=2)
        incoming = np.clip(w_new - stay, 0.0, None)
        with np.errstate(invalid="ignore", divide="ignore"):
            frac = np.where(w_new > 0, incoming / w_new, 0.0)
        k = np.where(incoming > 1e-300, np.ceil(frac * n - 1e-9).clip(1, n), 0).astype(int)

        # Within-region motion of every particle.
        self.xy = self._relax(self.xy, self._region, dt)
        hist_old = self.hist
        self.hist = np.empty_like(hist_old)
        self.hist[1:] = hist_old[:-1]
        self.hist[0] = self._region

        # Fresh particles carry the incoming mass: they replace each block's k lowest weights.
        logw_prev = self.logw
        rank = np.argsort(np.argsort(self.logw, axis=2), axis=2)
        fresh = rank < k[:, :, None]  # (E, R, n)
        with np.errstate(divide="ignore", invalid="ignore"):
            kept = logsumexp(np.where(fresh, -np.inf, self.logw), axis=2)  # log old mass kept
            scale = np.log(stay) - kept
            self.logw = np.where(fresh, (np.log(incoming) - np.log(np.maximum(k, 1)))[:, :, None],
                                 self.logw + np.where(np.isfinite(scale), scale, -np.inf)[:, :, None])
        if fresh.any():
            fe, fr, fi = np.nonzero(fresh)
            self.xy[fe, fr, fi] = self._draw(fr)
            # Ancestry: a source region s with probability W_s P_sr (s != r), then a particle of s by
            # weight; the fresh particle inherits that particle's history.
            src = w_old[fe] * p[fe, :, fr]  # (F, R)
            src[np.arange(len(fr)), fr] = 0.0
            src_cdf = np.cumsum(src, axis=1)
            u = self.rng.uniform(size=len(fr)) * src_cdf[:, -1]
            s = (src_cdf < u[:, None]).sum(axis=1).clip(0, r - 1)
            row_w = np.exp(logw_prev[fe, s])
            row_cdf = np.cumsum(row_w, axis=1)
            u2 = self.rng.uniform(size=len(fr)) * row_cdf[:, -1]
            j = (row_cdf < u2[:, None]).sum(axis=1).clip(0, n - 1)
            self.hist[0, fe, fr, fi] = s
            if self.config.lag > 1:
                self.hist[1:, fe, fr, fi] = hist_old[:-1, fe, s, j]

    def update(self, evidence: Evidence) -> list[int]:
        e_count, r, n = self.logw.shape
        ll = self.log_likelihood(self.xy.reshape(e_count, r * n, 2), evidence).reshape(e_count, r, n)
        logw = self.logw + ll
        z = logsumexp(logw.reshape(e_count, -1), axis=1)
        alive = np.isfinite(self.logw)
        best = np.where(alive, ll, -np.inf).reshape(e_count, -1).max(axis=1)
        bad = ~np.isfinite(z) | (best < LOG_IMPOSSIBLE)
        self.logw = logw - np.where(bad, 0.0, z)[:, None, None]
        reseeded = [int(e) for e in np.flatnonzero(bad)]
        for e in reseeded:
            self.reseed(e)
        self._resample()
        self.updates += 1
        return reseeded

    def _resample(self) -> None:
        e_count, r, n = self.logw.shape
        w = np.exp(self.logw)
        mass = w.sum(axis=2)
        ess = effective_sample_size(w, axis=2)
        due = (mass > 0) & (ess < self.config.resample_threshold * n)
        if not due.any():
            return
        de, dr = np.nonzero(due)
        idx = systematic_rows(w[de, dr], self.rng)  # (S, n)
        self.xy[de, dr] = self.xy[de[:, None], dr[:, None], idx]
        self.hist[:, de, dr] = self.hist[:, de[:, None], dr[:, None], idx]
        self.logw[de, dr] = (np.log(mass[de, dr]) - np.log(n))[:, None]  # the region keeps its mass

    def region_probabilities(self) -> np.ndarray:
        return self._mass()

    def smoothed(self, k: int) -> np.ndarray:
        self._check_k(k)
        e_count, r, n = self.logw.shape
        w = np.exp(self.logw).reshape(e_count, -1)
        return region_sums(self.hist[k - 1].reshape(e_count, -1).astype(int), w, r)

    def particles(self):
        e_count, r, n = self.logw.shape
        return (self.xy.reshape(e_count, r * n, 2), np.asarray(self._region).reshape(e_count, r * n),
                np.exp(self.logw).reshape(e_count, r * n))


class BootstrapFilter(BeliefFilter):
    """The standard bootstrap particle filter over (x, y), regions read off positions (Fig. 7.5)."""

    kind = "bootstrap"

    def __init__(self, regions, entities, config, rng):
        super().__init__(regions, entities, config, rng)
        m = config.particles_per_entity
        self.m = m
        e_count = self.num_entities
        self.xy = np.zeros((e_count, m, 2))
        self.logw = np.full((e_count, m), -np.log(m))
        self.hist = np.zeros((config.lag, e_count, m), dtype=np.int16)
        # Read-off restricted to the entity's reachable regions.
        self._mask = np.where(self._support, 0.0, -np.inf)  # (E, R)
        for e in range(e_count):
            self.reseed(e)

    @property
    def num_particles(self) -> int:
        return self.m

    def regions_of(self, xy: np.ndarray) -> np.ndarray:
        """(E, M) region read off each position."""
        return np.argmax(self.regions.log_density(xy) + self._mask[:, None, :], axis=-1)

    def reseed(self, e: int) -> None:
        prior = self.entities[e].prior
        reg = self.rng.choice(self.regions.size, size=self.m, p=prior)
        self.xy[e] = self._draw(reg)
        self.logw[e] = -np.log(self.m)
        if not hasattr(self, "_reg"):
            self._reg = np.zeros((self.num_entities, self.m), dtype=int)
        self._reg[e] = self.regions_of(self.xy[e][None])[0]
        self.hist[:, e] = self._reg[e]

    def predict(self, dt: float) -> None:
        e_count, m = self.logw.shape
        p = self.transition(dt)
        reg = self._reg  # (E, M) read off the current positions
        rows = p[np.arange(e_count)[:, None], reg]  # (E, M, R)
        u = self.rng.uniform(size=(e_count, m, 1))
        nxt = (np.cumsum(rows, axis=2) < u).sum(axis=2).clip(0, self.regions.size - 1)
        moved = nxt != reg
        relaxed = self._relax(self.xy, reg, dt)
        drawn = self._draw(nxt)
        self.xy = np.where(moved[..., None], drawn, relaxed)
        self.hist[1:] = self.hist[:-1].copy()
        self.hist[0] = reg
        self._reg = self.regions_of(self.xy)

    def update(self, evidence: Evidence) -> list[int]:
        ll = self.log_likelihood(self.xy, evidence)
        logw = self.logw + ll
        z = logsumexp(logw, axis=1)
        bad = ~np.isfinite(z) | (ll.max(axis=1) < LOG_IMPOSSIBLE)
        self.logw = logw - np.where(bad, 0.0, z)[:, None]
        reseeded = [int(e) for e in np.flatnonzero(bad)]
        for e in reseeded:
            self.reseed(e)
        w = np.exp(self.logw)
        due = effective_sample_size(w, axis=1) < self.config.resample_threshold * self.m
        if due.any():
            de = np.flatnonzero(due)
            idx = systematic_rows(w[de], self.rng)
            self.xy[de] = self.xy[de[:, None], idx]
            self._reg[de] = self._reg[de[:, None], idx]
            self.hist[:, de] = self.hist[:, de[:, None], idx]
            self.logw[de] = -np.log(self.m)
        self.updates += 1
        return reseeded

    def region_probabilities(self) -> np.ndarray:
        return region_sums(self._reg, np.exp(self.logw), self.regions.size)

    def smoothed(self, k: int) -> np.ndarray:
        self._check_k(k)
        return region_sums(self.hist[k - 1].astype(int), np.exp(self.logw), self.regions.size)

    def particles(self):
        return self.xy, self._reg, np.exp(self.logw)


def make_filter(kind: str, regions: RegionSet, entities: list[EntityPrior], config: FilterConfig,
                rng: np.random.Generator) -> BeliefFilter:
    if kind == "region":
        return RegionFilter(regions, entities, config, rng)
    if kind == "bootstrap":
        return BootstrapFilter(regions, entities, config, rng)
    raise ValueError(f"filter type '{kind}' is not one of {', '.join(FILTER_TYPES)}")
