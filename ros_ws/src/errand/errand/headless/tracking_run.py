"""Run trackers against a simulated world: the observation model's detections from the world's
depth camera, every tracker fed the same observations, the ground truth recorded beside their
beliefs."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from ..observation import EntityInfo, ObservationModel, detect
from ..tracking import EntityPrior, RegionSet, Tracker, TrackerObservation, tracking_models


def office_models(office) -> tuple[RegionSet, list[EntityPrior], list[EntityInfo]]:
    """The tracker's regions and entity priors (:func:`errand.tracking.tracking_models`) and the
    detector's entity infos, from an office description (office_sim's ``Office``, or anything with
    the same attributes)."""
    regions, priors = tracking_models(
        [(r.name, r.mean, r.covariance) for r in office.regions],
        [(e.id, e.prior, e.transition, e.transition_period_s) for e in office.entities],
    )
    infos = [EntityInfo(e.id, int(e.label), float(e.radius_m)) for e in office.entities]
    return regions, priors, infos


def observe(world, infos: list[EntityInfo], model: ObservationModel, rng: np.random.Generator):
    """(detections, field of view) from the world's depth camera now, with its beam geometry."""
    ranges, labels = world.depth_scan()
    cfg = world.config.depth
    return detect(
        ranges,
        labels,
        sensor_pose=world.camera_pose(),
        angle_min=cfg.angle_min_rad,
        angle_increment=cfg.angle_increment_rad,
        range_max=cfg.range_max_m,
        entities=infos,
        model=model,
        rng=rng,
    )


@dataclass
class TrackingRecord:
    """Per update i (time t[i]): the true region of every entity, which entities were detected, and
    each tracker's filtered (and smoothed at lag k, about time t[i - k]) region probabilities."""

    t: np.ndarray  # (T,)
    truth: np.ndarray  # (T, E) region index
    detected: np.ndarray  # (T, E) bool
    filtered: dict = field(default_factory=dict)  # name -> (T, E, R)
    smoothed: dict = field(default_factory=dict)  # name -> {k: (T, E, R), rows < k are NaN}
    update_s: dict = field(default_factory=dict)  # name -> (T,) wall seconds per update

    def since_seen(self) -> np.ndarray:
        """(T, E) seconds since each entity was last detected (inf if never)."""
        out = np.full(self.detected.shape, np.inf)
        last = np.full(self.detected.shape[1], -np.inf)
        for i, t in enumerate(self.t):
            last = np.where(self.detected[i], t, last)
            out[i] = t - last
        return out


def run_tracking(
    world,
    trackers: dict[str, Tracker],
    infos: list[EntityInfo],
    model: ObservationModel,
    rng: np.random.Generator,
    duration_s: float,
    period_s: float = 0.5,
    on_idle=None,
    lags: tuple[int, ...] = (),
) -> TrackingRecord:
    """Step ``world`` for ``duration_s``; every ``period_s`` read the depth camera, detect, and
    feed every tracker. ``on_idle(world)`` is called whenever the robot has no command (to drive
    it)."""
    import time as _time  # wall time only to time the updates, never in the logic

    region_index = {n: i for i, n in enumerate(next(iter(trackers.values())).regions.names)}
    ids = [e.id for e in infos]
    steps = max(1, int(round(period_s / world.config.physics_dt)))
    n_updates = int(duration_s / period_s)
    t_out, truth, seen = [], [], []
    filt = {k: [] for k in trackers}
    smooth = {k: {lag: [] for lag in lags} for k in trackers}
    timing = {k: [] for k in trackers}
    for _ in range(n_updates):
        for _ in range(steps):
            if on_idle is not None and not world.busy():
                on_idle(world)
            world.step()
        dets, fov = observe(world, infos, model, rng)
        obs = TrackerObservation(world.t, fov, model, tuple(dets))
        gt = {g.id: g.region for g in world.ground_truth()}
        t_out.append(world.t)
        truth.append([region_index[gt[i]] for i in ids])
        seen.append([any(d.entity_id == i and not d.false_positive for d in dets) for i in ids])
        for name, tr in trackers.items():
            w0 = _time.perf_counter()
            res = tr.process(obs)
            timing[name].append(_time.perf_counter() - w0)
            filt[name].append(res.probabilities)
            for lag in lags:
                sm = tr.smoothed(lag)
                smooth[name][lag].append(
                    sm[1] if sm is not None else np.full_like(res.probabilities, np.nan)
                )
    rec = TrackingRecord(np.array(t_out), np.array(truth), np.array(seen, dtype=bool))
    for name in trackers:
        rec.filtered[name] = np.array(filt[name])
        rec.smoothed[name] = {lag: np.array(v) for lag, v in smooth[name].items()}
        rec.update_s[name] = np.array(timing[name])
    return rec


def log_loss(probs: np.ndarray, truth: np.ndarray, floor: float = 1e-6) -> np.ndarray:
    """-log P(true region), probabilities floored at ``floor``; probs (..., R), truth (...) ->
    (...)."""
    p = np.take_along_axis(probs, truth[..., None], axis=-1)[..., 0]
    return -np.log(np.maximum(p, floor))
