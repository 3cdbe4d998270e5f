"""The unoccluded field of view of a range sensor, from its scan.

Beam i leaves the sensor at bearing ``heading + angle_min + i * angle_increment`` and sees free
space out to ``visible[i]``: its measured range, or ``range_max`` where it returned nothing. A
direction between beams takes the nearest beam's range; outside the span the field of view is
empty.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class FieldOfView:
    """A star-shaped visible region around the sensor at (x, y, heading)."""

    x: float
    y: float
    heading: float
    angle_min: float
    angle_increment: float
    visible: np.ndarray  # (B,) metres

    @classmethod
    def from_scan(
        cls,
        sensor_pose,
        ranges: np.ndarray,
        angle_min: float,
        angle_increment: float,
        range_max: float,
    ) -> "FieldOfView":
        """Field of view from a scan: inf / NaN (no return) and anything beyond range_max see out
        to range_max."""
        r = np.asarray(ranges, dtype=float)
        vis = np.where(np.isfinite(r), np.minimum(r, range_max), range_max)
        vis = np.maximum(vis, 0.0)
        return cls(
            float(sensor_pose[0]),
            float(sensor_pose[1]),
            float(sensor_pose[2]),
            float(angle_min),
            float(angle_increment),
            vis,
        )

    @property
    def num_beams(self) -> int:
        return len(self.visible)

    def beam_bearings(self) -> np.ndarray:
        """Map-frame bearing of each beam, (B,)."""
        return self.heading + self.angle_min + self.angle_increment * np.arange(self.num_beams)

    def range_at(self, bearing_rad: np.ndarray) -> np.ndarray:
        """Visible range in map-frame directions ``bearing_rad`` (any shape); 0 outside the
        span."""
        rel = (
            np.mod(np.asarray(bearing_rad) - self.heading - self.angle_min + np.pi, 2 * np.pi)
            - np.pi
        )
        if self.angle_increment > 0:
            k = np.rint(rel / self.angle_increment).astype(int)
        else:
            k = np.zeros(np.shape(rel), dtype=int)
        inside = (k >= 0) & (k < self.num_beams)
        # A full circle wraps around instead of ending.
        if self.angle_increment * self.num_beams >= 2 * np.pi - 1e-9:
            k = np.mod(k, self.num_beams)
            inside = np.ones_like(inside)
        return np.where(inside, self.visible[np.clip(k, 0, self.num_beams - 1)], 0.0)

    def contains(self, xy: np.ndarray) -> np.ndarray:
        """True for points (..., 2) inside the visible region."""
        xy = np.asarray(xy, dtype=float)
        dx, dy = xy[..., 0] - self.x, xy[..., 1] - self.y
        return np.hypot(dx, dy) <= self.range_at(np.arctan2(dy, dx))

    def polygon(self) -> np.ndarray:
        """Vertices (B + 1, 2) in the map frame: the sensor, then each beam's end, CCW."""
        b = self.beam_bearings()
        pts = np.stack([self.x + self.visible * np.cos(b), self.y + self.visible * np.sin(b)], 1)
        return np.vstack([[self.x, self.y], pts])

    def sample_uniform(self, n: int, rng: np.random.Generator) -> np.ndarray:
        """``n`` points uniform over the visible area, (n, 2)."""
        if n == 0:
            return np.zeros((0, 2))
        area = self.visible**2  # per-beam sector area is proportional to r^2
        if area.sum() <= 0:
            return np.repeat([[self.x, self.y]], n, axis=0)
        k = rng.choice(self.num_beams, size=n, p=area / area.sum())
        b = self.beam_bearings()[k] + self.angle_increment * (rng.uniform(size=n) - 0.5)
        r = self.visible[k] * np.sqrt(rng.uniform(size=n))
        return np.stack([self.x + r * np.cos(b), self.y + r * np.sin(b)], 1)
