"""Vectorised 2-D ray casting against wall segments and circular bodies.

Used by the laser (360 beams) and the depth camera (a labelled scan over its field of view).
Beams and targets are broadcast against each other: no Python loop over beams.
"""

from __future__ import annotations

from dataclasses import MISSING, dataclass

import numpy as np

from errand_spec import check_fields, spec


@dataclass(frozen=True)
class ScanConfig:
    """A planar range sensor. Angles are counter-clockwise from the sensor's x axis (REP-103)."""

    angle_min_rad: float
    angle_max_rad: float
    num_beams: int = spec(MISSING, 1, 4096, "beams per scan")
    range_min_m: float = spec(MISSING, 0.0, 100.0, "minimum range, m")
    range_max_m: float = spec(MISSING, 0.0, 100.0, "maximum range, m", lo_open=True)
    range_noise_std_m: float = spec(MISSING, 0.0, 1.0, "Gaussian range noise, m")

    def __post_init__(self):
        check_fields(self)
        if not self.range_min_m < self.range_max_m:
            raise ValueError(
                f"range_min_m={self.range_min_m} must be below range_max_m={self.range_max_m}"
            )

    @property
    def angle_increment_rad(self) -> float:
        if self.num_beams == 1:
            return 0.0
        return (self.angle_max_rad - self.angle_min_rad) / (self.num_beams - 1)

    def angles(self) -> np.ndarray:
        """Beam angles in the sensor frame, (B,), increasing (counter-clockwise)."""
        return self.angle_min_rad + self.angle_increment_rad * np.arange(self.num_beams)


def laser_config(
    num_beams: int = 360,
    range_max_m: float = 10.0,
    noise_std_m: float = 0.01,
    range_min_m: float = 0.05,
) -> ScanConfig:
    """A full-circle laser: beams from -pi, CCW, every 2 pi / num_beams (the last one short of
    pi)."""
    inc = 2 * np.pi / num_beams
    return ScanConfig(
        -np.pi, -np.pi + inc * (num_beams - 1), num_beams, range_min_m, range_max_m, noise_std_m
    )


def depth_config(
    fov_rad: float = np.deg2rad(60.0),
    num_beams: int = 64,
    range_max_m: float = 4.0,
    noise_std_m: float = 0.02,
    range_min_m: float = 0.1,
) -> ScanConfig:
    """A depth camera flattened to a scan: ``num_beams`` beams spanning ``fov_rad`` about the
    axis."""
    return ScanConfig(-fov_rad / 2, fov_rad / 2, num_beams, range_min_m, range_max_m, noise_std_m)


def cast(
    origin: np.ndarray,
    directions_rad: np.ndarray,
    walls: np.ndarray,
    centres: np.ndarray,
    radii: np.ndarray,
    range_max_m: float,
) -> tuple[np.ndarray, np.ndarray]:
    """Cast rays from ``origin`` and return the first hit of each.

    Parameters
    ----------
    origin : (2,) ray origin, map frame, metres.
    directions_rad : (B,) ray directions in the map frame.
    walls : (W, 4) segments x0, y0, x1, y1.
    centres : (C, 2) circle centres; radii : (C,) circle radii.
    range_max_m : rays hitting nothing within this range return inf.

    Returns
    -------
    ranges : (B,) distance to the first hit, inf where nothing is hit within range_max_m.
    hit : (B,) index of the circle hit, -1 for a wall or nothing.
    """
    o = np.asarray(origin, dtype=float)
    d = np.stack([np.cos(directions_rad), np.sin(directions_rad)], axis=1)  # (B, 2)
    best = np.full(len(d), np.inf)
    hit = np.full(len(d), -1, dtype=int)
    if len(walls):
        p = walls[:, :2]  # (W, 2)
        e = walls[:, 2:] - p
        op = p - o  # (W, 2)
        # Solve o + t d = p + s e:  t = (op x e) / (d x e),  s = (op x d) / (d x e).
        denom = d[:, None, 0] * e[None, :, 1] - d[:, None, 1] * e[None, :, 0]  # (B, W)
        with np.errstate(divide="ignore", invalid="ignore"):
            t = (op[None, :, 0] * e[None, :, 1] - op[None, :, 1] * e[None, :, 0]) / denom
            s = (op[None, :, 0] * d[:, None, 1] - op[None, :, 1] * d[:, None, 0]) / denom
        ok = (np.abs(denom) > 1e-12) & (t > 0) & (s >= 0) & (s <= 1)
        best = np.where(ok, t, np.inf).min(axis=1)
    if len(centres):
        oc = np.asarray(centres, dtype=float) - o  # (C, 2)
        b = d @ oc.T  # (B, C): projection of the centre on the ray
        c = np.einsum("ij,ij->i", oc, oc) - np.asarray(radii) ** 2  # (C,)
        disc = b * b - c[None, :]
        with np.errstate(invalid="ignore"):
            t = b - np.sqrt(disc)
        ok = (disc >= 0) & (t > 0) & (c[None, :] > 0)  # origin inside a circle sees nothing of it
        t = np.where(ok, t, np.inf)
        k = np.argmin(t, axis=1)
        tk = t[np.arange(len(d)), k]
        closer = tk < best
        best = np.where(closer, tk, best)
        hit = np.where(closer, k, -1)
    far = best > range_max_m
    best[far] = np.inf
    hit[far] = -1
    return best, hit


def scan(
    config: ScanConfig,
    pose: np.ndarray,
    walls: np.ndarray,
    centres: np.ndarray,
    radii: np.ndarray,
    labels: np.ndarray,
    rng: np.random.Generator | None,
) -> tuple[np.ndarray, np.ndarray]:
    """One scan from a sensor at ``pose`` (x, y, theta): noisy ranges (B,) and the label of what
    each beam hit (B,) (0 for a wall; inf ranges have label 0). Ranges below range_min_m read as
    -inf never happen here: the sensor sits inside the robot."""
    angles = pose[2] + config.angles()
    ranges, hit = cast(pose[:2], angles, walls, centres, radii, config.range_max_m)
    if rng is not None and config.range_noise_std_m > 0:
        finite = np.isfinite(ranges)
        ranges[finite] += rng.normal(0.0, config.range_noise_std_m, int(finite.sum()))
        ranges[finite] = np.clip(ranges[finite], config.range_min_m, config.range_max_m)
    lab = np.where(
        hit >= 0, np.asarray(labels, dtype=int)[np.maximum(hit, 0)] if len(labels) else 0, 0
    )
    return ranges, lab
