"""The Rerun layout: the shipped blueprint, and the colours and label places topic_logger uses."""

from __future__ import annotations

import math

import numpy as np
import rerun.blueprint as rrb


def palette(n: int) -> np.ndarray:
    """n distinct RGB colours (HSV wheel)."""
    h = np.arange(n) / max(n, 1)
    i = np.floor(h * 6).astype(int) % 6
    f = h * 6 - np.floor(h * 6)
    v, s = 0.95, 0.75
    p, q, t = v * (1 - s), v * (1 - s * f), v * (1 - s * (1 - f))
    rgb = np.stack(
        [
            np.choose(i, [v, q, p, p, t, v]),
            np.choose(i, [t, v, v, q, p, p]),
            np.choose(i, [p, p, t, v, v, q]),
        ],
        axis=1,
    )
    return (rgb * 255).astype(np.uint8)


def office_bounds(office) -> tuple[float, float, float, float] | None:
    """(xmin, ymin, xmax, ymax) of an OfficeMap's walls, None without walls."""
    xs = [v for w in office.walls for v in (w.x0, w.x1)]
    ys = [v for w in office.walls for v in (w.y0, w.y1)]
    return (min(xs), min(ys), max(xs), max(ys)) if xs else None


def room_label_anchor(polygon: np.ndarray, region_means: np.ndarray) -> np.ndarray:
    """Where a room's name goes on the map: the point inside the room (0.4 m from its bounding
    box, 0.25 m grid) farthest from every region's label, measured with horizontal distance
    counted a third (labels are wide, not tall), so that room and region names do not overlap."""
    lo, hi = polygon.min(axis=0) + 0.4, polygon.max(axis=0) - 0.4
    xs = np.arange(lo[0], hi[0] + 1e-9, 0.25)
    ys = np.arange(lo[1], hi[1] + 1e-9, 0.25)
    cand = np.array([[x, y] for y in ys for x in xs]).reshape(-1, 2)
    if not len(cand) or not len(region_means):
        return polygon.mean(axis=0)
    d = cand[:, None, :] - region_means[None, :, :]
    gap = np.hypot(d[..., 0] / 3.0, d[..., 1]).min(axis=1)
    centre = (lo + hi) / 2
    # Ties (and near-ties, within 5 cm) go to the point nearest the room's centre.
    best = gap >= gap.max() - 0.05
    return cand[best][np.argmin(np.hypot(*(cand[best] - centre).T))]


def region_ellipse(covariance: np.ndarray) -> tuple[list[float], list[float]]:
    """The 2-sigma ellipse of a region's (2, 2) covariance, drawn as a flat ellipsoid: its half
    sizes (major, minor, 0.01 m) and its rotation about z (quaternion x, y, z, w)."""
    vals, vecs = np.linalg.eigh(covariance)
    ang = math.atan2(vecs[1, 1], vecs[0, 1])  # major axis direction
    half = [2 * math.sqrt(vals[1]), 2 * math.sqrt(vals[0]), 0.01]  # 2 sigma
    return half, [0.0, 0.0, math.sin(ang / 2), math.cos(ang / 2)]


def blueprint(entity_ids: list[str] | None = None, bounds=None) -> rrb.Blueprint:
    """The shipped layout: the office top-down, region bars per entity, events and tasks.
    ``bounds`` (xmin, ymin, xmax, ymax) of the office place the camera straight above it."""
    # Every entity's P(region) at a glance, one chart an entity in its colour; the region index
    # tab names bar i.
    small = [
        rrb.BarChartView(origin=f"beliefs/{e}", name=e, plot_legend=rrb.PlotLegend(visible=False))
        for e in (entity_ids or [])
    ]
    eye = rrb.EyeControls3D(kind=rrb.Eye3DKind.Orbital)
    if bounds is not None:
        x0, y0, x1, y1 = bounds
        cx, cy = (x0 + x1) / 2, (y0 + y1) / 2
        height = 0.9 * max(x1 - x0, 1.6 * (y1 - y0))
        eye = rrb.EyeControls3D(
            kind=rrb.Eye3DKind.Orbital,
            position=[cx, cy - 0.05 * height, height],
            look_target=[cx, cy, 0.0],
            eye_up=[0.0, 0.0, 1.0],
        )
    return rrb.Blueprint(
        rrb.Horizontal(
            rrb.Spatial3DView(
                origin="world", name="office (map frame, top-down)", eye_controls=eye
            ),
            rrb.Vertical(
                rrb.Grid(*small, name="P(region), every entity")
                if small
                else rrb.BarChartView(origin="beliefs", name="P(region)"),
                rrb.Tabs(
                    rrb.TextLogView(origin="events", name="robot events"),
                    rrb.TextDocumentView(origin="tasks", name="task queue"),
                    rrb.TimeSeriesView(origin="policy/q", name="policy Q values"),
                    rrb.TextDocumentView(origin="policy/contributions", name="why (w·φ)"),
                    rrb.TextDocumentView(origin="beliefs/regions", name="region index"),
                ),
                row_shares=[3, 1],
            ),
            column_shares=[3, 2],
        ),
        collapse_panels=True,
    )
