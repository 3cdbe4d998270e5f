"""Occupancy grid of an office and a wavefront (Dijkstra) global planner on it.

The grid is rasterised from the wall segments; cell (i, j) is row i (y) and column j (x), with the
origin at the lower-left corner, as in nav_msgs/OccupancyGrid. The planner grid inflates the walls
by the robot radius; a distance field (8-connected Dijkstra from a goal, via scipy.sparse.csgraph)
gives the path from anywhere by steepest descent. One field per region mean is cached.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy import ndimage
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import dijkstra


@dataclass(frozen=True)
class Grid:
    """A boolean occupancy grid. ``occupied[i, j]`` is the cell with centre
    (origin_x + (j + 0.5) * resolution, origin_y + (i + 0.5) * resolution)."""

    occupied: np.ndarray  # (H, W) bool
    resolution: float
    origin_x: float
    origin_y: float

    @property
    def shape(self) -> tuple[int, int]:
        return self.occupied.shape

    def cell(self, xy: np.ndarray) -> np.ndarray:
        """(i, j) integer cell indices of points (..., 2), clipped to the grid."""
        xy = np.asarray(xy, dtype=float)
        j = np.floor((xy[..., 0] - self.origin_x) / self.resolution).astype(int)
        i = np.floor((xy[..., 1] - self.origin_y) / self.resolution).astype(int)
        h, w = self.shape
        return np.stack([np.clip(i, 0, h - 1), np.clip(j, 0, w - 1)], axis=-1)

    def centre(self, ij: np.ndarray) -> np.ndarray:
        ij = np.asarray(ij)
        return np.stack(
            [
                self.origin_x + (ij[..., 1] + 0.5) * self.resolution,
                self.origin_y + (ij[..., 0] + 0.5) * self.resolution,
            ],
            axis=-1,
        )

    def is_free(self, xy: np.ndarray) -> np.ndarray:
        ij = self.cell(xy)
        return ~self.occupied[ij[..., 0], ij[..., 1]]


def rasterise(
    walls: np.ndarray, resolution: float, margin: float = 0.0, thickness: float | None = None
) -> Grid:
    """Rasterise wall segments (W, 4) into a grid covering their bounding box plus ``margin``.

    A cell is occupied when its centre is within ``thickness / 2`` of a wall (default: half a cell
    diagonal, so walls are closed lines with no leaks).
    """
    xmin = walls[:, [0, 2]].min() - margin
    ymin = walls[:, [1, 3]].min() - margin
    xmax = walls[:, [0, 2]].max() + margin
    ymax = walls[:, [1, 3]].max() + margin
    w = int(np.ceil((xmax - xmin) / resolution))
    h = int(np.ceil((ymax - ymin) / resolution))
    half = (thickness / 2) if thickness is not None else resolution * np.sqrt(2) / 2
    xs = xmin + (np.arange(w) + 0.5) * resolution
    ys = ymin + (np.arange(h) + 0.5) * resolution
    px, py = np.meshgrid(xs, ys)  # (H, W)
    occ = np.zeros((h, w), dtype=bool)
    for x0, y0, x1, y1 in walls:
        # Only cells in the wall's bounding box can be near it.
        j0 = max(int((min(x0, x1) - half - xmin) / resolution) - 1, 0)
        j1 = min(int((max(x0, x1) + half - xmin) / resolution) + 2, w)
        i0 = max(int((min(y0, y1) - half - ymin) / resolution) - 1, 0)
        i1 = min(int((max(y0, y1) + half - ymin) / resolution) + 2, h)
        sx, sy = px[i0:i1, j0:j1], py[i0:i1, j0:j1]
        dx, dy = x1 - x0, y1 - y0
        s = np.clip(((sx - x0) * dx + (sy - y0) * dy) / (dx * dx + dy * dy), 0.0, 1.0)
        d = np.hypot(x0 + s * dx - sx, y0 + s * dy - sy)
        occ[i0:i1, j0:j1] |= d <= half
    return Grid(occ, resolution, xmin, ymin)


def inflate(grid: Grid, radius_m: float) -> Grid:
    """Grow occupied cells by ``radius_m`` (Euclidean distance transform)."""
    return Grid(clearance(grid) < radius_m, grid.resolution, grid.origin_x, grid.origin_y)


def clearance(grid: Grid) -> np.ndarray:
    """Distance (metres) from each cell centre to the nearest occupied cell."""
    return ndimage.distance_transform_edt(~grid.occupied) * grid.resolution


_NEIGHBOURS = np.array([(-1, -1), (-1, 0), (-1, 1), (0, -1), (0, 1), (1, -1), (1, 0), (1, 1)])


class WavefrontPlanner:
    """Shortest collision-free paths on an inflated grid, by distance fields from goals.

    Parameters
    ----------
    grid
        The inflated planning grid (occupied = not allowed for the robot centre).
    """

    def __init__(
        self, grid: Grid, clearance_m: np.ndarray | None = None, preferred_clearance_m: float = 0.8
    ):
        self.grid = grid
        h, w = grid.shape
        free = ~grid.occupied
        # Cells closer than preferred_clearance_m to a wall cost up to 3x, so paths keep off walls.
        penalty = np.ones((h, w))
        if clearance_m is not None:
            penalty += 2.0 * np.clip(1.0 - clearance_m / preferred_clearance_m, 0.0, 1.0)
        idx = np.arange(h * w).reshape(h, w)
        rows, cols, costs = [], [], []
        for di, dj in _NEIGHBOURS:
            si = slice(max(0, -di), h - max(0, di))
            sj = slice(max(0, -dj), w - max(0, dj))
            ti = slice(max(0, di), h - max(0, -di))
            tj = slice(max(0, dj), w - max(0, -dj))
            ok = free[si, sj] & free[ti, tj]
            src = idx[si, sj][ok]
            dst = idx[ti, tj][ok]
            rows.append(src)
            cols.append(dst)
            step = np.hypot(di, dj) * grid.resolution
            costs.append(step * 0.5 * (penalty[si, sj][ok] + penalty[ti, tj][ok]))
        self._graph = coo_matrix(
            (np.concatenate(costs), (np.concatenate(rows), np.concatenate(cols))),
            shape=(h * w, h * w),
        ).tocsr()
        self._fields: dict = {}

    def nearest_free(self, xy: np.ndarray) -> np.ndarray:
        """The free cell (i, j) nearest to point ``xy``."""
        ij = self.grid.cell(xy)
        if not self.grid.occupied[ij[0], ij[1]]:
            return ij
        free = np.argwhere(~self.grid.occupied)
        centres = self.grid.centre(free)
        return free[np.argmin(np.hypot(*(centres - xy).T))]

    def field(self, goal_xy: np.ndarray, key=None) -> np.ndarray:
        """Path cost to ``goal_xy`` (metres, weighted by clearance) of every cell, inf where
        unreachable; cached by ``key``."""
        if key is not None and key in self._fields:
            return self._fields[key]
        gi, gj = self.nearest_free(np.asarray(goal_xy, dtype=float))
        h, w = self.grid.shape
        dist = dijkstra(self._graph, directed=False, indices=gi * w + gj).reshape(h, w)
        if key is not None:
            self._fields[key] = dist
        return dist

    def path(self, start_xy: np.ndarray, goal_xy: np.ndarray, key=None) -> np.ndarray | None:
        """Waypoints (N, 2) from ``start_xy`` to ``goal_xy`` by steepest descent of the distance
        field; None when the goal is unreachable."""
        dist = self.field(goal_xy, key)
        cur = self.nearest_free(np.asarray(start_xy, dtype=float))
        if not np.isfinite(dist[cur[0], cur[1]]):
            return None
        h, w = dist.shape
        cells = [cur]
        for _ in range(h * w):
            if dist[cur[0], cur[1]] <= 1e-9:
                break
            nb = cur + _NEIGHBOURS
            ok = (nb[:, 0] >= 0) & (nb[:, 0] < h) & (nb[:, 1] >= 0) & (nb[:, 1] < w)
            nb = nb[ok]
            best = nb[np.argmin(dist[nb[:, 0], nb[:, 1]])]
            if dist[best[0], best[1]] >= dist[cur[0], cur[1]]:
                break
            cur = best
            cells.append(cur)
        pts = self.grid.centre(np.array(cells))
        return np.vstack([pts, np.asarray(goal_xy, dtype=float)[None]])

    def distance(self, start_xy: np.ndarray, goal_xy: np.ndarray, key=None) -> float:
        """Length (metres) of the planned path between two points; inf when unreachable."""
        path = self.path(start_xy, goal_xy, key)
        if path is None:
            return float("inf")
        return float(np.sum(np.linalg.norm(np.diff(path, axis=0), axis=1)))
