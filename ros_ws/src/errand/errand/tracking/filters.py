"""Particle filters over the location of every entity (thesis 7.2-7.4, Table 7.1).

Model
-----
Each entity e (person or object) is tracked independently given the robot's path. Its state is
(region r, position x). Between updates, dt seconds apart:

- region: r' ~ P_e(dt)[r, :], with P_e(dt) = P_e^(dt / period_e) (the entity's Markov chain);
- position: a new region draws x' ~ N(mu_r', Sigma_r'); staying, x relaxes towards the region
  Gaussian, x' = mu_r + a (x - mu_r) + sqrt(1 - a^2) L_r eps, a = exp(-dt / tau), Sigma_r = L_r
  L_r^T, whose stationary law is exactly N(mu_r, Sigma_r);
- observation: the likelihoods of :mod:`errand.observation` (Eq. 7.2 when a detection names the
  entity, the best of them if several; Eq. 7.1, negative information, when none does).

Two filters behind one interface, batched over entities (arrays (E, ...); no Python loop over
particles):

:class:`RegionFilter` (the thesis' region-based filter). Each entity's particles are split over
the regions it can reach (from its prior, under its transitions) into fixed segments, so no such
region ever loses its representation. The region masses W_r propagate exactly, W' = W P(dt); the
mass a region receives from others, W'_r - P_rr W_r, is carried by fresh particles drawn from the
region's Gaussian, which take k = ceil(n_r * incoming / W'_r) of the segment's n_r slots (from a
random offset), the replaced particles' mass going to the rest. Resampling is per region, only
where the region's effective sample size falls below ``resample_threshold * n``, by systematic
resampling, keeping the region's mass.

:class:`BootstrapFilter` (the baseline of Fig. 7.5). M particles over (x, y); a particle's region
is read off its position (the most likely region Gaussian among the entity's reachable regions);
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
from ..spec import check_fields, spec
from ..observation import (
    FieldOfView,
    ObservationModel,
    log_likelihood_not_observed,
    log_likelihood_observed,
)
from .models import EntityPrior, RegionSet
from .resampling import effective_sample_size, systematic_rows

FILTER_TYPES = ("region", "bootstrap")

#: An entity whose every particle has a likelihood below exp(LOG_IMPOSSIBLE) ~ 1e-300 got evidence
#: that is impossible under all of them (a filter in linear weights would see every weight
#: underflow to 0): it is re-seeded from its prior instead.
LOG_IMPOSSIBLE = -690.0


@dataclass(frozen=True)
class FilterConfig:
    """Parameters of both filters (each field's range and description in its ``spec``).

    The region filter splits ``particles_per_entity`` over the regions an entity can reach: each
    gets ``M // R`` particles and the first ``M % R`` of them one more, so the total is exactly M.
    """

    particles_per_entity: int = spec(1000, 10, 1_000_000, "particles for each entity")
    lag: int = spec(5, 1, 1000, "K: updates of region ancestry kept for fixed-lag smoothing")
    resample_threshold: float = spec(
        0.5, 0.0, 1.0, "resample where ESS < threshold * particles (of the region, or in total)"
    )
    relaxation_s: float = spec(
        5.0, 0.0, 1e6, "tau: time constant of the within-region motion model, s", lo_open=True
    )

    def __post_init__(self):
        check_fields(self)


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
        e_count, num_regions
    )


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

    def __init__(
        self,
        regions: RegionSet,
        entities: list[EntityPrior],
        config: FilterConfig,
        rng: np.random.Generator,
    ):
        if not entities:
            raise ValueError("no entities to track")
        for e in entities:
            if e.prior.shape != (regions.size,) or e.transition.shape != (
                regions.size,
                regions.size,
            ):
                raise ValueError(
                    f"entity '{e.id}': prior / transition do not match {regions.size} regions"
                )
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
                len(unseen), m
            )
        for e, dets in evidence.detections.items():
            if not dets:
                continue
            ll = [
                log_likelihood_observed(xy[e], np.array([x, y]), b, evidence.model, e_count)
                for x, y, b in dets
            ]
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
        """Fixed-lag smoothed P(region k updates ago | all evidence so far), (E, R); 1 <= k <=
        lag."""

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
    """The region-based particle filter (thesis 7.4). See the module docstring.

    Layout: each entity's M particles are split over its reachable regions into contiguous segments
    of fixed size (a particle's region never changes; its position and weight do). Per-region
    operations are segment operations: sums by ``np.bincount`` over segment ids, and draws within a
    segment by one ``searchsorted`` over the global cumulative weight.
    """

    kind = "region"

    def __init__(self, regions, entities, config, rng):
        super().__init__(regions, entities, config, rng)
        e_count, r, m = self.num_entities, regions.size, config.particles_per_entity
        self.m = m
        self.region = np.zeros((e_count, m), dtype=int)
        for e in range(e_count):
            support = np.flatnonzero(self._support[e])
            if len(support) > m:
                raise ValueError(
                    f"entity '{entities[e].id}' can be in {len(support)} regions: "
                    f"particles_per_entity must be at least that"
                )
            sizes = np.full(len(support), m // len(support))
            sizes[: m % len(support)] += 1
            self.region[e] = np.repeat(support, sizes)
        self.seg = np.arange(e_count)[:, None] * r + self.region  # (E, M) segment id
        self.seg_size = np.bincount(self.seg.ravel(), minlength=e_count * r).reshape(e_count, r)
        start = np.concatenate([[0], np.cumsum(self.seg_size.ravel())[:-1]]).reshape(e_count, r)
        self.seg_start = start - np.arange(e_count)[:, None] * m  # first index of each segment
        self.pos = np.arange(m)[None, :] - np.take_along_axis(self.seg_start, self.region, axis=1)
        self.xy = np.zeros((e_count, m, 2))
        self.logw = np.zeros((e_count, m))
        self.hist = np.zeros((config.lag, e_count, m), dtype=np.int16)
        for e in range(e_count):
            self.reseed(e)

    @property
    def num_particles(self) -> int:
        return self.m

    def reseed(self, e: int) -> None:
        self.xy[e] = self._draw(self.region[e])
        size = self.seg_size[e][self.region[e]]
        with np.errstate(divide="ignore"):
            self.logw[e] = np.log(self.entities[e].prior[self.region[e]]) - np.log(size)
        self.hist[:, e] = self.region[e]

    def _seg_sum(self, values: np.ndarray) -> np.ndarray:
        """Sums of values (E, M) over each (entity, region) segment: (E, R)."""
        e_count, r = self.seg_size.shape
        return np.bincount(
            self.seg.ravel(), weights=values.ravel(), minlength=e_count * r
        ).reshape(e_count, r)

    def _per_particle(self, seg_values: np.ndarray) -> np.ndarray:
        """Broadcast (E, R) segment values to the particles (E, M)."""
        return np.take_along_axis(seg_values, self.region, axis=1)

    def _draw_in_segments(
        self, targets: np.ndarray, seg_rows: np.ndarray, w: np.ndarray
    ) -> np.ndarray:
        """Indices of the particles whose cumulative weight within segment (entity, region) first
        exceeds ``targets`` in [0, 1) of that segment's mass. targets (K,), seg_rows (K, 2) as
        (entity, region); w (E, M) weights. Returns (K,) particle indices within the entity."""
        e_count, m = w.shape
        cum = np.cumsum(w, axis=1)  # per entity
        base = np.concatenate([np.zeros((e_count, 1)), cum[:, :-1]], axis=1)
        e, r = seg_rows[:, 0], seg_rows[:, 1]
        first = self.seg_start[e, r]
        lo = base[e, first]
        mass = cum[e, first + self.seg_size[e, r] - 1] - lo
        # Offset each entity's cumulative sums so that one searchsorted serves every entity.
        total = cum[:, -1:] + 1.0
        offs = np.concatenate([[0.0], np.cumsum(total[:, 0])[:-1]])
        flat = (cum + offs[:, None]).ravel()
        idx = np.searchsorted(flat, offs[e] + lo + targets * mass, side="right") - e * m
        return np.clip(idx, first, first + self.seg_size[e, r] - 1)

    def predict(self, dt: float) -> None:
        e_count, m = self.logw.shape
        p = self.transition(dt)  # (E, R, R)
        w_prev = np.exp(self.logw)
        w_old = self._seg_sum(w_prev)  # (E, R) region masses
        w_new = np.einsum("es,esr->er", w_old, p)  # W' = W P(dt): exact region propagation
        stay = w_old * np.diagonal(p, axis1=1, axis2=2)
        incoming = np.clip(w_new - stay, 0.0, None) * (self.seg_size > 0)
        with np.errstate(invalid="ignore", divide="ignore"):
            frac = np.where(w_new > 0, incoming / w_new, 0.0)
        k = np.where(incoming > 1e-300, np.ceil(frac * self.seg_size - 1e-9).clip(1, None), 0)
        k = np.minimum(k, self.seg_size).astype(int)

        # Within-region motion of every particle; ancestry shifts one update back.
        self.xy = self._relax(self.xy, self.region, dt)
        hist_old = self.hist
        self.hist = np.empty_like(hist_old)
        self.hist[1:] = hist_old[:-1]
        self.hist[0] = self.region

        # Fresh particles carry the incoming mass. They take k slots of the segment from a random
        # offset (slot order is unrelated to weight, so the replaced ones are a fair sample); the
        # mass of the replaced particles goes to the rest in proportion.
        size = self._per_particle(self.seg_size)
        off = self.rng.integers(0, np.maximum(self.seg_size, 1))
        fresh = np.mod(self.pos - self._per_particle(off), size) < self._per_particle(k)
        kept = self._seg_sum(np.where(fresh, 0.0, w_prev))
        with np.errstate(divide="ignore", invalid="ignore"):
            scale = np.where(kept > 0, stay / kept, 0.0)
            inc_each = np.where(k > 0, incoming / np.maximum(k, 1), 0.0)
            self.logw = np.where(
                fresh,
                np.log(self._per_particle(inc_each)),
                self.logw + np.log(self._per_particle(scale)),
            )
        if fresh.any():
            fe, fi = np.nonzero(fresh)
            fr = self.region[fe, fi]
            self.xy[fe, fi] = self._draw(fr)
            # Ancestry: a source region s with probability W_s P_sr (s != r), then a particle of
            # s by weight; the fresh particle inherits that particle's history.
            src = w_old[fe] * p[fe, :, fr]  # (F, R)
            src[np.arange(len(fr)), fr] = 0.0
            src_cdf = np.cumsum(src, axis=1)
            u = self.rng.uniform(size=len(fr)) * src_cdf[:, -1]
            s = (src_cdf < u[:, None]).sum(axis=1).clip(0, self.regions.size - 1)
            ok = self.seg_size[fe, s] > 0
            j = np.zeros(len(fr), dtype=int)
            if ok.any():
                j[ok] = self._draw_in_segments(
                    self.rng.uniform(size=int(ok.sum())), np.stack([fe[ok], s[ok]], 1), w_prev
                )
            self.hist[0, fe, fi] = s
            if self.config.lag > 1:
                self.hist[1:, fe, fi] = np.where(ok, hist_old[:-1, fe, j], s)

    def update(self, evidence: Evidence) -> list[int]:
        ll = self.log_likelihood(self.xy, evidence)
        logw = self.logw + ll
        z = logsumexp(logw, axis=1)
        best = np.where(np.isfinite(self.logw), ll, -np.inf).max(axis=1)
        bad = ~np.isfinite(z) | (best < LOG_IMPOSSIBLE)
        self.logw = logw - np.where(bad, 0.0, z)[:, None]
        reseeded = [int(e) for e in np.flatnonzero(bad)]
        for e in reseeded:
            self.reseed(e)
        self._resample()
        self.updates += 1
        return reseeded

    def _resample(self) -> None:
        """Per-region systematic resampling where the region's ESS < threshold * its particles."""
        w = np.exp(self.logw)
        mass = self._seg_sum(w)
        ess = np.where(mass > 0, mass**2 / np.maximum(self._seg_sum(w * w), 1e-300), 0.0)
        due = (mass > 0) & (ess < self.config.resample_threshold * self.seg_size)
        if not due.any():
            return
        sel = self._per_particle(due)
        pe, pi = np.nonzero(sel)
        pr = self.region[pe, pi]
        u = self.rng.uniform(size=due.shape)  # one uniform per segment: systematic
        targets = (self._per_particle(u)[pe, pi] + self.pos[pe, pi]) / self.seg_size[pe, pr]
        j = self._draw_in_segments(targets, np.stack([pe, pr], 1), w)
        self.xy[pe, pi] = self.xy[pe, j]
        self.hist[:, pe, pi] = self.hist[:, pe, j]
        self.logw[pe, pi] = np.log(
            mass[pe, pr] / self.seg_size[pe, pr]
        )  # the region keeps its mass

    def region_probabilities(self) -> np.ndarray:
        return self._seg_sum(np.exp(self.logw))

    def smoothed(self, k: int) -> np.ndarray:
        self._check_k(k)
        return region_sums(self.hist[k - 1].astype(int), np.exp(self.logw), self.regions.size)

    def particles(self):
        return self.xy, self.region, np.exp(self.logw)


class BootstrapFilter(BeliefFilter):
    """The standard bootstrap particle filter over (x, y), regions read off positions (Fig.
    7.5)."""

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


def make_filter(
    kind: str,
    regions: RegionSet,
    entities: list[EntityPrior],
    config: FilterConfig,
    rng: np.random.Generator,
) -> BeliefFilter:
    if kind == "region":
        return RegionFilter(regions, entities, config, rng)
    if kind == "bootstrap":
        return BootstrapFilter(regions, entities, config, rng)
    raise ValueError(f"filter type '{kind}' is not one of {', '.join(FILTER_TYPES)}")
