"""The detector family: LabelledDetectionArray (a detector's output, camera frame) as core types,
and an OfficeMap's walls (what cuts the camera's view)."""

from __future__ import annotations

import numpy as np
from errand_interfaces.msg import LabelledDetectionArray, OfficeMap

from errand.observation.detections import LabelledDetection


def labelled_detections(msg: LabelledDetectionArray) -> list[LabelledDetection]:
    """Each detection of ``msg`` in its camera frame: a position, or a range and bearing."""
    return [
        LabelledDetection(d.label, float(d.score), float(d.position.x), float(d.position.y))
        if d.has_position
        else LabelledDetection.from_range_bearing(
            d.label, float(d.score), float(d.range_m), float(d.bearing_rad)
        )
        for d in msg.detections
    ]


def office_walls(msg: OfficeMap) -> np.ndarray:
    """The office's wall segments (W, 4): x0, y0, x1, y1, map frame."""
    return np.array([[w.x0, w.y0, w.x1, w.y1] for w in msg.walls], dtype=float).reshape(-1, 4)
