"""``errand bag markers``: the marker arrays of a bag drawn top-down into a PNG, as a ROS viewer
would show them (the map beneath): a picture of /beliefs/markers and /policy/markers without
RViz2 or Foxglove, for the docs and for a look at a run on a machine with no viewer."""

from __future__ import annotations

import numpy as np
from visualization_msgs.msg import Marker

MARKER_TOPICS = ("/beliefs/markers", "/policy/markers")


def _rgba(m) -> tuple:
    return (m.color.r, m.color.g, m.color.b, m.color.a)


def draw_marker(ax, m) -> None:
    """One ADD marker of frame ``map`` on ``ax`` (x, y; z ignored)."""
    xy = np.array([[p.x, p.y] for p in m.points]).reshape(-1, 2)
    c, pos = _rgba(m), m.pose.position
    if m.type == Marker.LINE_LIST:
        for a, b in zip(xy[0::2], xy[1::2]):
            ax.plot([a[0], b[0]], [a[1], b[1]], color=c, lw=0.8)
    elif m.type == Marker.LINE_STRIP:
        ax.plot(xy[:, 0], xy[:, 1], color=c, lw=1.2)
    elif m.type == Marker.POINTS:
        ax.scatter(xy[:, 0], xy[:, 1], s=3, color=c, linewidths=0)
    elif m.type == Marker.SPHERE:
        ax.scatter([pos.x], [pos.y], s=40, color=c, edgecolors="k", linewidths=0.5, zorder=3)
    elif m.type == Marker.ARROW and len(xy) == 2:
        (x0, y0), (x1, y1) = xy
        ax.annotate("", (x1, y1), (x0, y0), arrowprops={"arrowstyle": "->", "color": c, "lw": 2})
    elif m.type == Marker.TEXT_VIEW_FACING:
        ax.text(pos.x, pos.y, m.text, color=c, fontsize=6, ha="center", va="bottom", zorder=4)


def draw_map(ax, grid) -> None:
    """An OccupancyGrid in grey beneath the markers (occupied dark)."""
    info = grid.info
    cells = np.array(grid.data, dtype=float).reshape(info.height, info.width)
    x0, y0, res = info.origin.position.x, info.origin.position.y, info.resolution
    img = np.where(cells > 50, 0.3, np.where(cells < 0, 0.85, 1.0))
    ax.imshow(img, cmap="gray", vmin=0, vmax=1, origin="lower", zorder=0,
              extent=(x0, x0 + info.width * res, y0, y0 + info.height * res))  # fmt: skip


def live(arrays) -> dict:
    """The markers on screen after ``arrays`` in order, each ``(topic, MarkerArray)`` or a
    MarkerArray: per topic, as a viewer's display of it keeps them, ADD replaces by (ns, id),
    DELETE removes, DELETEALL clears that topic's; by (topic, ns, id)."""
    shown = {}
    for a in arrays:
        topic, a = a if isinstance(a, tuple) else ("", a)
        for m in a.markers:
            if m.action == Marker.DELETEALL:
                shown = {k: v for k, v in shown.items() if k[0] != topic}
            elif m.action == Marker.DELETE:
                shown.pop((topic, m.ns, m.id), None)
            else:
                shown[(topic, m.ns, m.id)] = m
    return shown


def draw(path, arrays, grid=None, title: str = "") -> int:
    """The markers ``arrays`` leave on screen, over ``grid``, into the PNG ``path``; how many."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    shown = live(arrays)
    fig, ax = plt.subplots(figsize=(12, 5.5))
    if grid is not None:
        draw_map(ax, grid)
    for m in shown.values():
        draw_marker(ax, m)
    ax.set(aspect="equal", xlabel="x, m (map)", ylabel="y, m (map)", title=title)
    fig.tight_layout()
    fig.savefig(path, dpi=90)
    plt.close(fig)
    return len(shown)
