"""Entity detections from a labelled depth scan (thesis 7.3).

The depth camera reports, per beam, a range and the label of the entity it hit (0 = wall or
nothing). For each label seen, the detector takes the middle of the beams that hit it as the
bearing and the middle beam's range plus the entity's radius as the distance to its centre, then
adds the model's error along and across that ray. It drops each true detection with the miss
probability and adds Poisson false positives uniform over the field of view.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np

from .fov import FieldOfView
from .model import ObservationModel


@dataclass(frozen=True)
class EntityInfo:
    """What the detector needs to know of an entity."""

    id: str
    label: int
    radius_m: float


@dataclass(frozen=True)
class Detection:
    """A detection in the map frame. ``covariance`` is Sigma_obs at the detection's bearing."""

    entity_id: str
    label: int
    x: float
    y: float
    covariance: np.ndarray  # (2, 2)
    range_m: float
    bearing_rad: float
    false_positive: bool = False  # known to the simulator's test harness only; never published


def detect(
    ranges: np.ndarray,
    labels: np.ndarray,
    *,
    sensor_pose: np.ndarray,
    angle_min: float,
    angle_increment: float,
    range_max: float,
    entities: list[EntityInfo],
    model: ObservationModel,
    rng: np.random.Generator,
) -> tuple[list[Detection], FieldOfView]:
    """Detections and the field of view from one labelled scan.

    Parameters
    ----------
    ranges : (B,) beam ranges (inf = no return).
    labels : (B,) entity label of each beam, 0 for walls / nothing.
    sensor_pose : (3,) sensor x, y, heading in the map frame.
    angle_min, angle_increment : beam angles in the sensor frame, radians.
    entities : the known entities (label -> id, radius).
    model : the observation model; rng : all randomness.
    """
    ranges = np.asarray(ranges, dtype=float)
    labels = np.asarray(labels).astype(int)
    fov = FieldOfView.from_scan(sensor_pose, ranges, angle_min, angle_increment, range_max)
    by_label = {e.label: e for e in entities}
    bearings = fov.beam_bearings()
    out: list[Detection] = []
    ox, oy = float(sensor_pose[0]), float(sensor_pose[1])
    for lab in np.unique(labels[(labels > 0) & np.isfinite(ranges)]):
        info = by_label.get(int(lab))
        if info is None:
            continue
        if rng.uniform() < model.miss_probability:
            continue
        beams = np.flatnonzero((labels == lab) & np.isfinite(ranges))
        mid = 0.5 * (bearings[beams[0]] + bearings[beams[-1]])
        # The middle beam of the arc passes nearest the centre: its range + radius (the median of
        # the arc would be biased long, since off-centre beams hit the rim farther away).
        centre_range = float(ranges[beams[len(beams) // 2]]) + info.radius_m
        true_xy = np.array([ox + centre_range * np.cos(mid), oy + centre_range * np.sin(mid)])
        out.append(_noisy(info, true_xy, ox, oy, model, rng))
    n_fp = rng.poisson(model.false_positive_rate) if entities else 0
    for xy in fov.sample_uniform(int(n_fp), rng):
        info = entities[int(rng.integers(len(entities)))]
        d = _noisy(info, xy, ox, oy, model, rng)
        out.append(replace(d, false_positive=True))
    return out, fov


def _noisy(
    info: EntityInfo,
    xy: np.ndarray,
    ox: float,
    oy: float,
    model: ObservationModel,
    rng: np.random.Generator,
) -> Detection:
    theta = float(np.arctan2(xy[1] - oy, xy[0] - ox))
    e_along = rng.normal(0.0, model.sigma_along_m)
    e_across = rng.normal(0.0, model.sigma_across_m)
    c, s = np.cos(theta), np.sin(theta)
    # z = x + R(theta) [e_along, e_across]
    z = xy + np.array([c * e_along - s * e_across, s * e_along + c * e_across])
    # Reported: range, bearing and Sigma_obs at the measured bearing (all a receiver can know).
    bearing = float(np.arctan2(z[1] - oy, z[0] - ox))
    return Detection(
        info.id,
        info.label,
        float(z[0]),
        float(z[1]),
        model.covariance(bearing),
        float(np.hypot(z[0] - ox, z[1] - oy)),
        bearing,
    )
