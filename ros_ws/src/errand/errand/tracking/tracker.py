"""The tracker: one belief filter over every entity, fed one observation at a time.

It guards the filter against bad input: an observation older than (or as old as) the last one is
dropped and counted; one with NaN or infinite values is rejected with the reason; a detection
naming an unknown entity is ignored, with one warning per unknown id; when every weight of an
entity underflows, the filter re-seeds it from its prior and the tracker warns.
"""

from __future__ import annotations

from collections import deque
from dataclasses import dataclass, field

import numpy as np

from ..observation import FieldOfView, ObservationModel
from .filters import BeliefFilter, Evidence, FilterConfig, make_filter
from .models import EntityPrior, RegionSet


@dataclass(frozen=True)
class TrackerObservation:
    """One observation: time t (s), the field of view, the model its detections were made with,
    and detections (entity_id, x, y, bearing_rad) in the map frame."""

    t: float
    fov: FieldOfView
    model: ObservationModel
    detections: tuple[tuple[str, float, float, float], ...] = ()


@dataclass
class TrackerResult:
    t: float
    probabilities: np.ndarray  # (E, R) filtered
    warnings: list[str] = field(default_factory=list)
    reseeded: list[str] = field(default_factory=list)


class Tracker:
    """Tracks every entity of ``entities`` over ``regions`` with a filter of ``kind``
    ('region' or 'bootstrap')."""

    def __init__(
        self,
        regions: RegionSet,
        entities: list[EntityPrior],
        kind: str = "region",
        config: FilterConfig = FilterConfig(),
        rng: np.random.Generator | None = None,
    ):
        self.filter: BeliefFilter = make_filter(
            kind, regions, entities, config, rng if rng is not None else np.random.default_rng(0)
        )
        self.regions = regions
        self.ids = [e.id for e in entities]
        self._index = {eid: i for i, eid in enumerate(self.ids)}
        self.last_t: float | None = None
        self.last_seen = np.full(len(self.ids), np.nan)
        self.stale_dropped = 0
        self.rejected = 0
        self._warned_unknown: set[str] = set()
        self._times = deque(maxlen=config.lag + 1)  # stamps of the last updates, newest last

    def process(self, obs: TrackerObservation) -> TrackerResult | None:
        """Incorporate ``obs``. Returns None when it was dropped as stale; raises ValueError (with
        the reason) when it holds NaN or infinite values."""
        problem = _non_finite(obs)
        if problem:
            self.rejected += 1
            raise ValueError(f"observation at t={obs.t} rejected: {problem}")
        if self.last_t is not None and obs.t <= self.last_t:
            self.stale_dropped += 1
            return None
        warnings = []
        dets: dict[int, list] = {}
        for eid, x, y, b in obs.detections:
            i = self._index.get(eid)
            if i is None:
                if eid not in self._warned_unknown:
                    self._warned_unknown.add(eid)
                    warnings.append(f"ignoring detections of unknown entity '{eid}'")
                continue
            dets.setdefault(i, []).append((x, y, b))
            self.last_seen[i] = obs.t
        if self.last_t is not None:
            self.filter.predict(obs.t - self.last_t)
        reseeded = self.filter.update(Evidence(obs.fov, obs.model, dets))
        names = [self.ids[e] for e in reseeded]
        for n in names:
            warnings.append(
                f"every particle of '{n}' became impossible at t={obs.t:.2f} s; "
                f"re-seeded from its prior"
            )
        self.last_t = obs.t
        self._times.append(obs.t)
        return TrackerResult(obs.t, self.filter.region_probabilities(), warnings, names)

    def smoothed(self, k: int) -> tuple[float, np.ndarray] | None:
        """(time of the update k back, smoothed P(region) then), or None before k + 1 updates."""
        if len(self._times) <= k:
            return None
        return self._times[-1 - k], self.filter.smoothed(k)


def _non_finite(obs: TrackerObservation) -> str:
    if not np.isfinite(obs.t):
        return "time is not finite"
    f = obs.fov
    if not all(np.isfinite(v) for v in (f.x, f.y, f.heading, f.angle_min, f.angle_increment)):
        return "sensor pose or beam angles are not finite"
    if not np.all(np.isfinite(f.visible)) or np.any(f.visible < 0):
        return "visible ranges must be finite and >= 0"
    for eid, x, y, b in obs.detections:
        if not (np.isfinite(x) and np.isfinite(y) and np.isfinite(b)):
            return f"detection of '{eid}' is not finite ({x}, {y}, bearing {b})"
    m = obs.model
    if not all(
        np.isfinite(v)
        for v in (m.sigma_along_m, m.sigma_across_m, m.miss_probability, m.false_positive_rate)
    ):
        return "observation model parameters are not finite"
    return ""
