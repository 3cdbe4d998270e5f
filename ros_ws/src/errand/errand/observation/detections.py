"""Observations from a detector's labelled detections (thesis 7.3; decision 100).

A robot without a labelled depth scan runs a person and object detector on its camera. For each
camera frame it reports the entities it recognised: the label (the entity's id in the office
file), a score and where the entity is in the camera frame (REP-103: x forward, y left), as a
position or as a range and bearing. It does not report where it looked and saw nothing; that is
the camera's view, a wedge of ``fov_rad`` about its axis out to ``range_max_m``, cut by the
office's walls (a detector sees through a wall no more than a depth camera does) and, behind each
entity detected, by that entity.

Each detection becomes one :class:`~errand.observation.detector.Detection` of the observation
model in the map frame, with the camera at o = (o_x, o_y) and heading h:

    z = o + R(h) p,                      p = the detection's position in the camera frame,
    range = |p|,   bearing = h + atan2(p_y, p_x),   Sigma_obs = R(bearing) diag(sa^2, sc^2) R^T,

the covariance of :meth:`ObservationModel.covariance` at the measured bearing, as the depth path
reports it. Nothing is drawn: the detector's position is already a measurement (no noise is
added), and its misses and false positives are its own (the model's ``miss_probability`` and
``false_positive_rate`` are what the tracker assumes of it). Detections below ``min_score`` and
of labels the office does not know are dropped; of several detections of one entity in a frame
the one with the highest score is kept (the depth path also reports one per entity).

The view is a :class:`FieldOfView` of ``beams`` beams that tile the wedge: beam i at bearing
``-fov/2 + (i + 1/2) fov / beams`` from the axis sees free space out to its visible range, the
nearest of ``range_max_m``, the first wall it meets and the near side (range - radius) of an
entity detected within that beam's bearing.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from errand_spec import check_fields, spec

from .detector import Detection, EntityInfo
from .fov import FieldOfView
from .model import ObservationModel


@dataclass(frozen=True)
class CameraView:
    """What the detector covers: its camera's horizontal field of view, range and the beams the
    view is drawn with, and the lowest score it is believed at (each field's range and
    description in its ``spec``)."""

    fov_rad: float = spec(
        math.radians(60.0), 0.0, math.pi,
        "the camera's horizontal field of view, rad (at most pi: a view is one span of bearings)",
        lo_open=True,
    )  # fmt: skip
    range_max_m: float = spec(
        4.0, 0.0, 100.0, "the farthest the detector detects an entity, m", lo_open=True
    )
    beams: int = spec(64, 1, 4096, "beams the camera's field of view is drawn with")
    min_score: float = spec(0.5, 0.0, 1.0, "detections with a lower score are dropped")

    def __post_init__(self):
        check_fields(self)


@dataclass(frozen=True)
class LabelledDetection:
    """One detection in the camera frame: the entity id it names, the detector's score, and the
    position (x forward, y left), m."""

    label: str
    score: float
    x: float
    y: float

    @classmethod
    def from_range_bearing(
        cls, label: str, score: float, range_m: float, bearing_rad: float
    ) -> LabelledDetection:
        """A detection given as range and bearing (counter-clockwise from the camera's axis)."""
        return cls(label, score, range_m * math.cos(bearing_rad), range_m * math.sin(bearing_rad))


@dataclass(frozen=True)
class DetectionsObservation:
    """One camera frame's detections in the map frame and the view they were made in;
    ``dropped`` counts the detections left out by reason ("low_score", "unknown", "duplicate")
    and ``outside_view`` those kept although the view's fov or range does not cover them (the
    view's parameters are then too small)."""

    detections: list[Detection]
    fov: FieldOfView
    dropped: dict[str, int] = field(default_factory=dict)
    outside_view: int = 0


def view_fov(
    camera_pose: np.ndarray, view: CameraView, walls: np.ndarray | None = None
) -> FieldOfView:
    """The camera's view from ``camera_pose`` (3,) (x, y, heading; map frame): ``view.beams``
    beams tiling ``view.fov_rad``, each out to ``view.range_max_m`` or the first of ``walls``
    (W, 4) segments x0, y0, x1, y1 it meets."""
    inc = view.fov_rad / view.beams
    angle_min = -0.5 * view.fov_rad + 0.5 * inc
    bearings = camera_pose[2] + angle_min + inc * np.arange(view.beams)
    visible = ray_ranges(camera_pose[:2], bearings, view.range_max_m, walls)
    return FieldOfView(
        float(camera_pose[0]), float(camera_pose[1]), float(camera_pose[2]),
        float(angle_min), float(inc), visible,
    )  # fmt: skip


def ray_ranges(
    origin: np.ndarray, bearings: np.ndarray, range_max: float, walls: np.ndarray | None
) -> np.ndarray:
    """The distance along each ray from ``origin`` (2,) at map-frame ``bearings`` (B,) to the
    first of ``walls`` (W, 4) it meets, at most ``range_max``; shape (B,).

    Ray o + t d against segment a + s (b - a): with e = b - a and u x v = u_x v_y - u_y v_x,
    t = ((a - o) x e) / (d x e) and s = ((a - o) x d) / (d x e); a hit has t >= 0, 0 <= s <= 1.
    """
    out = np.full(len(bearings), float(range_max))
    if walls is None or len(walls) == 0:
        return out
    w = np.asarray(walls, dtype=float)
    d = np.stack([np.cos(bearings), np.sin(bearings)], 1)[:, None, :]  # (B, 1, 2)
    a, e = w[None, :, :2], (w[:, 2:] - w[:, :2])[None]  # (1, W, 2)
    ao = a - np.asarray(origin, dtype=float)
    denom = d[..., 0] * e[..., 1] - d[..., 1] * e[..., 0]  # (B, W)
    with np.errstate(divide="ignore", invalid="ignore"):
        t = (ao[..., 0] * e[..., 1] - ao[..., 1] * e[..., 0]) / denom
        s = (ao[..., 0] * d[..., 1] - ao[..., 1] * d[..., 0]) / denom
    hit = (np.abs(denom) > 1e-12) & (t >= 0) & (s >= 0) & (s <= 1)
    return np.minimum(out, np.where(hit, t, np.inf).min(axis=1))


def observe_detections(
    detections: list[LabelledDetection],
    *,
    camera_pose: np.ndarray,
    view: CameraView,
    entities: list[EntityInfo],
    model: ObservationModel,
    walls: np.ndarray | None = None,
) -> DetectionsObservation:
    """One camera frame's ``detections`` (camera frame) as the observation model's detections in
    the map frame and the field of view they were made in.

    Parameters
    ----------
    detections : the detector's output for one frame, camera frame.
    camera_pose : (3,) the camera's x, y, heading in the map frame at the frame's stamp.
    view : the camera's field of view, range and the score threshold.
    entities : the office's entities (their ids are the labels; their radii shadow the view).
    model : the observation model (its covariance at each detection's bearing).
    walls : (W, 4) the office's wall segments, map frame (None: the view is not cut by walls).
    """
    by_id = {e.id: e for e in entities}
    dropped = {"low_score": 0, "unknown": 0, "duplicate": 0}
    best: dict[str, LabelledDetection] = {}
    for det in detections:
        if not det.score >= view.min_score:
            dropped["low_score"] += 1
        elif det.label not in by_id:
            dropped["unknown"] += 1
        elif det.label in best:
            dropped["duplicate"] += 1
            if det.score > best[det.label].score:
                best[det.label] = det
        else:
            best[det.label] = det
    fov = view_fov(np.asarray(camera_pose, dtype=float), view, walls)
    ox, oy, heading = (float(v) for v in camera_pose)
    c, s = math.cos(heading), math.sin(heading)
    bearings = fov.beam_bearings()
    visible = fov.visible.copy()
    out, outside = [], 0
    for label, det in best.items():
        info = by_id[label]
        rng_m = math.hypot(det.x, det.y)
        rel = math.atan2(det.y, det.x)
        if abs(rel) > 0.5 * view.fov_rad + 1e-9 or rng_m > view.range_max_m + 1e-9:
            outside += 1
        bearing = heading + rel
        x, y = ox + c * det.x - s * det.y, oy + s * det.x + c * det.y  # z = o + R(h) p
        out.append(Detection(info.id, info.label, x, y, model.covariance(bearing), rng_m, bearing))
        # The entity hides what lies behind it: the beams it spans end at its near side.
        half = math.atan2(info.radius_m, max(rng_m, 1e-9))
        off = np.abs(np.mod(bearings - bearing + np.pi, 2 * np.pi) - np.pi)
        visible = np.where(
            off <= half, np.minimum(visible, max(rng_m - info.radius_m, 0.0)), visible
        )
    fov = FieldOfView(fov.x, fov.y, fov.heading, fov.angle_min, fov.angle_increment, visible)
    return DetectionsObservation(out, fov, dropped, outside)
