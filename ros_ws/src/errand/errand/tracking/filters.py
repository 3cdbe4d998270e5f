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

One update, :meth:`BeliefFilter.step`, runs the phases of Table 7.1 in its order: transition
(region masses and positions move dt ahead), birth (the region filter's fresh particles for the
mass that entered a region), weighting by the observation, and resampling (per region, or global
for the bootstrap filter). All weights are kept as log-weights normalised per entity.
"""

from __future__ import annotations

from abc import ABC, abstractmethod
from dataclasses import dataclass, field

import numpy as np

from ..observation import (
    Detection,
    FieldOfView,
    ObservationModel,
    log_likelihood_not_observed,
    log_likelihood_observed,
)
from errand_spec import check_fields, spec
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
    """One update's evidence: the field of view, the model, and per entity index the detections
    that name it."""

    fov: FieldOfView
    model: ObservationModel
    detections: dict[int, list[Detection]] = field(default_factory=dict)
    #: (E,) bool or None: entities no evidence weighs on (held by the robot, or delivered).
    frozen: np.ndarray | None = None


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
    """The interface both filters share. ``entities`` are indexed 0..E-1 in the given order.

    State: positions ``xy`` (E, M, 2), region indices ``region`` (E, M), log-weights ``logw``
    (E, M) normalised per entity, and region ancestry ``hist`` (K, E, M) (``hist[k - 1]`` = the
    region of each particle's ancestor k updates back). ``rng`` drives the filter; the display
    subsample draws from a generator of its own, so showing particles never changes the estimate.
    """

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
        self.display_rng = rng.spawn(1)[0]  # consumes nothing of rng's stream
        self.m = config.particles_per_entity
        self._chol = regions.chol
        self._support = np.array([reachable(e.prior, e.transition) for e in entities])  # (E, R)
        self._p_cache: dict[float, np.ndarray] = {}
        self.updates = 0
        e_count = len(entities)
        self.xy = np.zeros((e_count, self.m, 2))
        self.logw = np.full((e_count, self.m), -np.log(self.m))
        self.region = np.zeros((e_count, self.m), dtype=int)
        self.hist = np.zeros((config.lag, e_count, self.m), dtype=np.int16)

    @property
    def num_entities(self) -> int:
        return len(self.entities)

    @property
    def num_particles(self) -> int:
        """M, particles per entity."""
        return self.m

    def step(self, dt: float | None, evidence: Evidence) -> list[int]:
        """One update of Table 7.1: transition and birth over ``dt`` seconds (none for the first
        update, ``dt=None``), weighting by ``evidence``, resampling. Returns the entities
        re-seeded from their priors because the evidence was impossible under all their particles
        (see LOG_IMPOSSIBLE)."""
        if dt is not None:
            self.predict(dt)
        reseeded = self.weight(evidence)
        self.resample()
        self.updates += 1
        return reseeded

    def transition(self, dt: float) -> np.ndarray:
        """(E, R, R) region transition matrices over dt (cached)."""
        key = round(dt, 9)
        if key not in self._p_cache:
            self._p_cache[key] = np.array([e.transition_for(dt) for e in self.entities])
        return self._p_cache[key]

    def _relax(self, xy: np.ndarray, region: np.ndarray, dt: float) -> np.ndarray:
        """Within-region motion of positions xy (..., 2): the AR(1) whose stationary law is
        N(mu_r, Sigma_r), x' = mu + a (x - mu) + sqrt(1 - a^2) L eps, a = exp(-dt / tau)."""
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
        """Observation log-likelihood of positions xy (E, M, 2) -> (E, M): Eq. 7.2 for an entity a
        detection names (the best of them if several), Eq. 7.1 for the others."""
        e_count, m = xy.shape[:2]
        out = np.empty((e_count, m))
        frozen = evidence.frozen if evidence.frozen is not None else np.zeros(e_count, dtype=bool)
        unseen = [e for e in range(e_count) if not evidence.detections.get(e) and not frozen[e]]
        out[frozen] = 0.0  # log 1: the evidence says nothing of a held or delivered entity
        if unseen:
            flat = xy[unseen].reshape(-1, 2)
            out[unseen] = log_likelihood_not_observed(flat, evidence.fov, evidence.model).reshape(
                len(unseen), m
            )
        for e, dets in evidence.detections.items():
            if not dets or frozen[e]:
                continue
            ll = [
                log_likelihood_observed(
                    xy[e], np.array([d.x, d.y]), d.bearing_rad, evidence.model, e_count
                )
                for d in dets
            ]
            out[e] = np.max(ll, axis=0)
        return out

    def weight(self, evidence: Evidence) -> list[int]:
        """Weighting (Table 7.1): w_i <- w_i L(z | x_i), normalised per entity. An entity whose
        every live particle has likelihood below exp(LOG_IMPOSSIBLE) is re-seeded from its prior;
        returns those entities."""
        ll = self.log_likelihood(self.xy, evidence)
        logw = self.logw + ll
        z = logsumexp(logw, axis=1)
        best = np.where(np.isfinite(self.logw), ll, -np.inf).max(axis=1)
        impossible = ~np.isfinite(z) | (best < LOG_IMPOSSIBLE)
        self.logw = logw - np.where(impossible, 0.0, z)[:, None]
        reseeded = [int(e) for e in np.flatnonzero(impossible)]
        for e in reseeded:
            self.reseed(e)
        return reseeded

    @abstractmethod
    def predict(self, dt: float) -> None:
        """Transition (and, for the region filter, birth): every entity dt seconds ahead."""

    @abstractmethod
    def resample(self) -> None:
        """Resample where the effective sample size calls for it."""

    @abstractmethod
    def reseed(self, e: int) -> None:
        """Reset entity e to its prior."""

    @abstractmethod
    def place(self, e: int, r: int) -> bool:
        """Entity e is known to be in region r now (an object the robot put down there): every
        particle in r, drawn from its Gaussian. False, and nothing changed, when r is not a
        region e can reach (``reachable``): the filter holds no particle of e there."""

    def region_probabilities(self) -> np.ndarray:
        """Filtered P(region) of every entity, (E, R)."""
        return region_sums(self.region, np.exp(self.logw), self.regions.size)

    def smoothed(self, k: int) -> np.ndarray:
        """Fixed-lag smoothed P(region k updates ago | all evidence so far), (E, R), 1 <= k <= lag:
        sum_i w_i [hist[k - 1]_i = r]."""
        if not 1 <= k <= self.config.lag:
            raise ValueError(f"lag k={k} is out of range [1, {self.config.lag}]")
        return region_sums(self.hist[k - 1].astype(int), np.exp(self.logw), self.regions.size)

    def particles(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Positions (E, M, 2), region indices (E, M), normalised weights (E, M)."""
        return self.xy, self.region, np.exp(self.logw)

    def subsample(self, n: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """n particles per entity drawn by weight, for display, from ``display_rng``: xy (E, n, 2),
        region (E, n), weight (E, n) (each 1/n)."""
        xy, reg, w = self.particles()
        idx = systematic_rows(w, self.display_rng, n)
        rows = np.arange(len(xy))[:, None]
        return xy[rows, idx], reg[rows, idx], np.full(idx.shape, 1.0 / n)


class Segments:
    """Each entity's M particles in contiguous segments of fixed size, one per region it can reach
    (the region filter's layout: a particle's region never changes).

    ``region`` (E, M) is each particle's region, ``size`` (E, R) each segment's particle count,
    ``first`` (E, R) the index of its first particle, ``slot`` (E, M) a particle's place within its
    segment. Per-region sums are one ``np.bincount`` over segment ids.
    """

    def __init__(self, support: np.ndarray, m: int, entity_ids: list[str]):
        e_count, r = support.shape
        self.region = np.zeros((e_count, m), dtype=int)
        for e in range(e_count):
            regions = np.flatnonzero(support[e])
            if len(regions) > m:
                raise ValueError(
                    f"entity '{entity_ids[e]}' can be in {len(regions)} regions: "
                    f"particles_per_entity must be at least that"
                )
            sizes = np.full(len(regions), m // len(regions))
            sizes[: m % len(regions)] += 1
            self.region[e] = np.repeat(regions, sizes)
        self.id = np.arange(e_count)[:, None] * r + self.region  # (E, M) segment id
        self.size = np.bincount(self.id.ravel(), minlength=e_count * r).reshape(e_count, r)
        start = np.concatenate([[0], np.cumsum(self.size.ravel())[:-1]]).reshape(e_count, r)
        self.first = start - np.arange(e_count)[:, None] * m
        self.slot = np.arange(m)[None, :] - np.take_along_axis(self.first, self.region, axis=1)

    def sums(self, values: np.ndarray) -> np.ndarray:
        """Sums of values (E, M) over each (entity, region) segment: (E, R)."""
        e_count, r = self.size.shape
        return np.bincount(self.id.ravel(), weights=values.ravel(), minlength=e_count * r).reshape(
            e_count, r
        )

    def spread(self, seg_values: np.ndarray) -> np.ndarray:
        """Segment values (E, R) on each segment's particles: (E, M)."""
        return np.take_along_axis(seg_values, self.region, axis=1)

    def draw(self, targets: np.ndarray, entity: np.ndarray, region: np.ndarray, w: np.ndarray):
        """Index (within its entity) of the particle of segment (entity, region) whose cumulative
        weight first exceeds ``targets`` in [0, 1) of the segment's mass; targets, entity, region
        (K,), weights w (E, M). One searchsorted serves every entity."""
        e_count, m = w.shape
        cum = np.cumsum(w, axis=1)  # per entity
        base = np.concatenate([np.zeros((e_count, 1)), cum[:, :-1]], axis=1)
        first = self.first[entity, region]
        last = first + self.size[entity, region] - 1
        lo = base[entity, first]
        mass = cum[entity, last] - lo
        # Offset each entity's cumulative sums so that they are increasing across entities.
        offs = np.concatenate([[0.0], np.cumsum(cum[:, -1] + 1.0)[:-1]])
        flat = (cum + offs[:, None]).ravel()
        idx = np.searchsorted(flat, offs[entity] + lo + targets * mass, side="right") - entity * m
        return np.clip(idx, first, last)


class RegionFilter(BeliefFilter):
    """The region-based particle filter (thesis 7.4). See the module docstring.

    Each entity's particles lie in fixed segments over its reachable regions (:class:`Segments`):
    a particle's region never changes, its position and weight do. Region masses propagate
    exactly; fresh particles carry the mass that enters a region; resampling is per region.
    """

    kind = "region"

    def __init__(self, regions, entities, config, rng):
        super().__init__(regions, entities, config, rng)
        self.seg = Segments(self._support, self.m, [e.id for e in entities])
        self.region = self.seg.region
        for e in range(self.num_entities):
            self.reseed(e)

    def reseed(self, e: int) -> None:
        self.xy[e] = self._draw(self.region[e])
        size = self.seg.size[e][self.region[e]]
        with np.errstate(divide="ignore"):
            self.logw[e] = np.log(self.entities[e].prior[self.region[e]]) - np.log(size)
        self.hist[:, e] = self.region[e]

    def place(self, e: int, r: int) -> bool:
        size = self.seg.size[e][r]
        if size == 0:
            return False
        inside = self.region[e] == r
        self.xy[e][inside] = self._draw(self.region[e][inside])
        self.logw[e] = np.where(inside, -np.log(size), -np.inf)
        self.hist[:, e] = self.region[e]
        return True

    def predict(self, dt: float) -> None:
        """Transition, then birth (Table 7.1, steps 1-2)."""
        p = self.transition(dt)  # (E, R, R)
        w_prev = np.exp(self.logw)
        hist_prev = self.hist
        # Transition. Region masses propagate exactly, W' = W P(dt); what a region keeps of its
        # own, W_r P_rr, stays on its particles, which move within the region; the rest of W'_r
        # came from other regions.
        mass_prev = self.seg.sums(w_prev)  # (E, R)
        mass = np.einsum("es,esr->er", mass_prev, p)  # W' = W P(dt)
        stay = mass_prev * np.diagonal(p, axis1=1, axis2=2)
        incoming = np.clip(mass - stay, 0.0, None) * (self.seg.size > 0)
        self.xy = self._relax(self.xy, self.region, dt)
        self.hist = np.empty_like(hist_prev)
        self.hist[1:] = hist_prev[:-1]
        self.hist[0] = self.region
        # Birth. The incoming mass goes to k fresh particles drawn from the region's Gaussian.
        self._birth(p, w_prev, hist_prev, mass_prev, mass, stay, incoming)

    def _birth(self, p, w_prev, hist_prev, mass_prev, mass, stay, incoming) -> None:
        """Fresh particles take k = ceil(n_r * incoming / W'_r) of region r's n_r slots, from a
        random offset (slot order is unrelated to weight, so the replaced ones are a fair sample);
        they share the incoming mass, the replaced particles' mass goes to the rest in proportion.
        Each copies the ancestry of a particle of a source region s != r, drawn by W_s P_sr."""
        seg = self.seg
        with np.errstate(invalid="ignore", divide="ignore"):
            frac = np.where(mass > 0, incoming / mass, 0.0)
        k = np.where(incoming > 1e-300, np.ceil(frac * seg.size - 1e-9).clip(1, None), 0)
        k = np.minimum(k, seg.size).astype(int)
        offset = self.rng.integers(0, np.maximum(seg.size, 1))
        fresh = np.mod(seg.slot - seg.spread(offset), seg.spread(seg.size)) < seg.spread(k)
        kept = seg.sums(np.where(fresh, 0.0, w_prev))
        with np.errstate(divide="ignore", invalid="ignore"):
            scale = np.where(kept > 0, stay / kept, 0.0)
            each = np.where(k > 0, incoming / np.maximum(k, 1), 0.0)
            self.logw = np.where(
                fresh, np.log(seg.spread(each)), self.logw + np.log(seg.spread(scale))
            )
        if not fresh.any():
            return
        born_e, born_i = np.nonzero(fresh)
        born_r = self.region[born_e, born_i]
        self.xy[born_e, born_i] = self._draw(born_r)
        # Ancestry: a source region s with probability W_s P_sr (s != r), then a particle of s
        # by weight; the fresh particle inherits that particle's history.
        src = mass_prev[born_e] * p[born_e, :, born_r]  # (F, R)
        src[np.arange(len(born_r)), born_r] = 0.0
        src_cdf = np.cumsum(src, axis=1)
        u = self.rng.uniform(size=len(born_r)) * src_cdf[:, -1]
        source = (src_cdf < u[:, None]).sum(axis=1).clip(0, self.regions.size - 1)
        known = seg.size[born_e, source] > 0
        ancestor = np.zeros(len(born_r), dtype=int)
        if known.any():
            ancestor[known] = seg.draw(
                self.rng.uniform(size=int(known.sum())), born_e[known], source[known], w_prev
            )
        self.hist[0, born_e, born_i] = source
        if self.config.lag > 1:
            inherited = hist_prev[:-1, born_e, ancestor]
            self.hist[1:, born_e, born_i] = np.where(known, inherited, source)

    def resample(self) -> None:
        """Per-region systematic resampling (Table 7.1, step 4) where a region's ESS falls below
        threshold * its particles; each resampled region keeps its mass, equally shared."""
        seg = self.seg
        w = np.exp(self.logw)
        mass = seg.sums(w)
        ess = np.where(mass > 0, mass**2 / np.maximum(seg.sums(w * w), 1e-300), 0.0)
        due = (mass > 0) & (ess < self.config.resample_threshold * seg.size)
        if not due.any():
            return
        e, i = np.nonzero(seg.spread(due))
        r = self.region[e, i]
        u = self.rng.uniform(size=due.shape)  # one uniform per segment: systematic
        targets = (seg.spread(u)[e, i] + seg.slot[e, i]) / seg.size[e, r]
        j = seg.draw(targets, e, r, w)
        self.xy[e, i] = self.xy[e, j]
        self.hist[:, e, i] = self.hist[:, e, j]
        share = mass[e, r] / seg.size[e, r]  # W_r / M_r
        with np.errstate(divide="ignore"):
            logw = np.log(share)
        # For a region all but ruled out, W_r / M_r underflows to 0: take it in log space there.
        under = share == 0.0
        logw[under] = np.log(mass[e, r][under]) - np.log(seg.size[e, r][under])
        self.logw[e, i] = logw

    def region_probabilities(self) -> np.ndarray:
        return self.seg.sums(np.exp(self.logw))


class BootstrapFilter(BeliefFilter):
    """The standard bootstrap particle filter over (x, y), regions read off positions (Fig.
    7.5)."""

    kind = "bootstrap"

    def __init__(self, regions, entities, config, rng):
        super().__init__(regions, entities, config, rng)
        # Read-off restricted to the entity's reachable regions.
        self._mask = np.where(self._support, 0.0, -np.inf)  # (E, R)
        for e in range(self.num_entities):
            self.reseed(e)

    def regions_of(self, xy: np.ndarray) -> np.ndarray:
        """(E, M) region read off each position."""
        return np.argmax(self.regions.log_density(xy) + self._mask[:, None, :], axis=-1)

    def reseed(self, e: int) -> None:
        reg = self.rng.choice(self.regions.size, size=self.m, p=self.entities[e].prior)
        self.xy[e] = self._draw(reg)
        self.logw[e] = -np.log(self.m)
        self.region[e] = self.regions_of(self.xy[e][None])[0]
        self.hist[:, e] = self.region[e]

    def place(self, e: int, r: int) -> bool:
        if not self._support[e, r]:
            return False
        self.xy[e] = self._draw(np.full(self.m, r))
        self.logw[e] = -np.log(self.m)
        self.region[e] = self.regions_of(self.xy[e][None])[0]
        self.hist[:, e] = self.region[e]
        return True

    def predict(self, dt: float) -> None:
        """Transition: each particle's region follows the chain; a move draws a position in the
        new region, staying relaxes within it; the region is then read off the position."""
        e_count, m = self.logw.shape
        p = self.transition(dt)
        reg = self.region
        rows = p[np.arange(e_count)[:, None], reg]  # (E, M, R)
        u = self.rng.uniform(size=(e_count, m, 1))
        nxt = (np.cumsum(rows, axis=2) < u).sum(axis=2).clip(0, self.regions.size - 1)
        moved = nxt != reg
        relaxed = self._relax(self.xy, reg, dt)
        drawn = self._draw(nxt)
        self.xy = np.where(moved[..., None], drawn, relaxed)
        self.hist[1:] = self.hist[:-1].copy()
        self.hist[0] = reg
        self.region = self.regions_of(self.xy)

    def resample(self) -> None:
        """Global systematic resampling of each entity whose ESS < threshold * M."""
        w = np.exp(self.logw)
        due = effective_sample_size(w, axis=1) < self.config.resample_threshold * self.m
        if due.any():
            de = np.flatnonzero(due)
            idx = systematic_rows(w[de], self.rng)
            self.xy[de] = self.xy[de[:, None], idx]
            self.region[de] = self.region[de[:, None], idx]
            self.hist[:, de] = self.hist[:, de[:, None], idx]
            self.logw[de] = -np.log(self.m)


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
