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

from ..observation import Detection, FieldOfView, ObservationModel
from .filters import BeliefFilter, Evidence, FilterConfig, make_filter
from .models import EntityPrior, RegionSet


@dataclass(frozen=True)
class TrackerObservation:
    """One observation: time t (s), the field of view, the model its detections were made with,
    and the detections (map frame)."""

    t: float
    fov: FieldOfView
    model: ObservationModel
    detections: tuple[Detection, ...] = ()


@dataclass
class TrackerResult:
    t: float
    probabilities: np.ndarray  # (E, R) filtered
    warnings: list[str] = field(default_factory=list)
    reseeded: list[str] = field(default_factory=list)


class Tracker:
    """Tracks every entity of ``entities`` over ``regions`` with a filter of ``kind``
    ('region' or 'bootstrap'), all its random draws from ``rng`` (seed it: there is no default)."""

    def __init__(
        self,
        regions: RegionSet,
        entities: list[EntityPrior],
        kind: str = "region",
        config: FilterConfig = FilterConfig(),
        *,
        rng: np.random.Generator,
    ):
        self.filter: BeliefFilter = make_filter(kind, regions, entities, config, rng)
        self.regions = regions
        self.ids = [e.id for e in entities]
        self._index = {eid: i for i, eid in enumerate(self.ids)}
        self.last_t: float | None = None
        self.last_seen = np.full(len(self.ids), np.nan)
        self.held = np.zeros(len(self.ids), dtype=bool)  # with the robot
        self.delivered = np.zeros(len(self.ids), dtype=bool)  # with its person
        self._pending: list[tuple[float, int, str, int]] = []  # (t, entity, what, region)
        self._notes: list[str] = []  # warnings of events applied, for the next result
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
        self._apply_events(obs.t)
        warnings, self._notes = self._notes, []
        dets: dict[int, list[Detection]] = {}
        for d in obs.detections:
            i = self._index.get(d.entity_id)
            if i is not None and (self.held[i] or self.delivered[i]):
                continue  # a detection of what the robot holds or delivered is a false one
            if i is None:
                if d.entity_id not in self._warned_unknown:
                    self._warned_unknown.add(d.entity_id)
                    warnings.append(f"ignoring detections of unknown entity '{d.entity_id}'")
                continue
            dets.setdefault(i, []).append(d)
            self.last_seen[i] = obs.t
        dt = None if self.last_t is None else obs.t - self.last_t
        frozen = self.held | self.delivered
        reseeded = self.filter.step(dt, Evidence(obs.fov, obs.model, dets, frozen))
        names = [self.ids[e] for e in reseeded]
        for n in names:
            warnings.append(
                f"every particle of '{n}' became impossible at t={obs.t:.2f} s; "
                f"re-seeded from its prior"
            )
        self.last_t = obs.t
        self._times.append(obs.t)
        return TrackerResult(obs.t, self.filter.region_probabilities(), warnings, names)

    def picked_up(self, entity_id: str, t: float | None = None) -> bool:
        """The robot picked ``entity_id`` up at time ``t``: from the first observation at or after
        ``t`` (at once when ``t`` is None) it is with the robot until delivered, its belief frozen
        (no evidence weighs on it: the camera cannot see what the robot holds). An event that
        arrives after an observation stamped later than it was processed applies at the next
        one. False for an unknown id."""
        return self._event(entity_id, t, "held")

    def delivered_to(self, entity_id: str, t: float | None = None) -> bool:
        """``entity_id`` was handed over at ``t``: with its person, out of the search, frozen."""
        return self._event(entity_id, t, "delivered")

    def placed(self, entity_id: str, region: str, t: float | None = None) -> bool:
        """The robot put ``entity_id`` down in ``region`` at ``t``: no longer held, its belief
        all in that region (applied as :meth:`picked_up` is). A region it cannot reach under its
        prior and transitions re-seeds it from its prior, with a warning; an unknown region
        leaves its belief as it was (it is no longer held, that is all). False for an unknown
        id."""
        names = list(self.regions.names)
        return self._event(entity_id, t, "placed", names.index(region) if region in names else -1)

    def returned(self, entity_id: str, t: float | None = None) -> bool:
        """``entity_id``, handed over, was given back at ``t``: in the office again, where its
        prior says (its belief re-seeded from it; applied as :meth:`picked_up` is). False for an
        unknown id."""
        return self._event(entity_id, t, "returned")

    def robot_reported(self, held, delivered) -> list[str]:
        """The robot's own report: the objects it holds and those it has handed over. An entity
        the tracker did not know so (it started after the events: a respawn) is set at once,
        unless an event of its own is still to apply; one it holds as with the robot that the
        robot neither holds nor handed over was put down (its belief stays as it was). Returns
        the ids it changed."""
        changed = []
        reported = set(held) | set(delivered)
        for i in np.flatnonzero(self.held):
            if self.ids[i] not in reported and not any(p[1] == i for p in self._pending):
                self.held[i] = False
                changed.append(self.ids[i])
        for ids, as_held in ((held, True), (delivered, False)):
            for e in ids:
                i = self._index.get(e)
                if i is None or any(p[1] == i for p in self._pending):
                    continue
                if (self.held[i], self.delivered[i]) != (as_held, not as_held):
                    self.held[i], self.delivered[i] = as_held, not as_held
                    changed.append(e)
        return changed

    @property
    def pending_events(self) -> int:
        """Pick-ups, deliveries and put-downs received but not yet applied (stamped after the
        last observation)."""
        return len(self._pending)

    def _event(self, entity_id: str, t: float | None, what: str, region: int = -1) -> bool:
        i = self._index.get(entity_id)
        if i is None:
            return False
        self._pending.append((-np.inf if t is None else float(t), i, what, region))
        if t is None:
            self._apply_events(np.inf)
        return True

    def _apply_events(self, until: float) -> None:
        due = sorted(e for e in self._pending if e[0] <= until)
        self._pending = [e for e in self._pending if e[0] > until]
        for _, i, what, r in due:
            self.held[i], self.delivered[i] = what == "held", what == "delivered"
            if what == "returned":
                self.filter.reseed(i)
            if what == "placed" and r >= 0 and not self.filter.place(i, r):
                self.filter.reseed(i)
                self._notes.append(f"'{self.ids[i]}' was put down in region "
                                   f"'{self.regions.names[r]}', which its prior cannot reach; "
                                   "re-seeded from its prior")  # fmt: skip

    @property
    def update_times(self) -> tuple[float, ...]:
        """Stamps of the updates the smoothing covers (the last ``lag`` + 1), oldest first."""
        return tuple(self._times)

    def smoothed(self, k: int) -> tuple[float, np.ndarray] | None:
        """(time of the update k back, smoothed P(region) then), or None before k + 1 updates."""
        if len(self._times) <= k:
            return None
        return self._times[-1 - k], self.filter.smoothed(k)

    def update_in_force(self, t: float) -> tuple[float, int] | None:
        """(stamp, k) of the update in force at time ``t`` (the latest stamped at or before it),
        k the updates since; None when it is older than the lag covers (or came before the
        first)."""
        times = self._times
        if not times or t < times[0] - 1e-9:
            return None
        k = sum(1 for s in times if s > t + 1e-9)
        return (times[-1 - k], k) if k <= self.filter.config.lag else None

    def smoothed_at(self, t: float) -> dict | None:
        """{entity: P(region)} at the update in force at time ``t``, smoothed by every update
        since; the filtered belief when it is the latest. None where ``update_in_force`` is."""
        at = self.update_in_force(t)
        if at is None:
            return None
        k = at[1]
        probs = self.filter.region_probabilities() if k == 0 else self.filter.smoothed(k)
        return {eid: probs[i] for i, eid in enumerate(self.ids)}


def _non_finite(obs: TrackerObservation) -> str:
    if not np.isfinite(obs.t):
        return "time is not finite"
    f = obs.fov
    if not all(np.isfinite(v) for v in (f.x, f.y, f.heading, f.angle_min, f.angle_increment)):
        return "sensor pose or beam angles are not finite"
    if not np.all(np.isfinite(f.visible)) or np.any(f.visible < 0):
        return "visible ranges must be finite and >= 0"
    for d in obs.detections:
        if not (np.isfinite(d.x) and np.isfinite(d.y) and np.isfinite(d.bearing_rad)):
            where = f"({d.x}, {d.y}, bearing {d.bearing_rad})"
            return f"detection of '{d.entity_id}' is not finite {where}"
    m = obs.model
    if not all(
        np.isfinite(v)
        for v in (m.sigma_along_m, m.sigma_across_m, m.miss_probability, m.false_positive_rate)
    ):
        return "observation model parameters are not finite"
    return ""
