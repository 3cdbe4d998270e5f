"""The beliefs as ``visualization_msgs/MarkerArray`` (frame ``map``), for RViz2, Foxglove and any
reader of a bag: what ROS viewers draw without knowing errand's messages.

Namespaces and ids are stable, so each message replaces the last one's markers in place (a
tracker's first array begins with a DELETEALL, clearing what an earlier process left):

- ``regions`` (id 0): every region's 2-sigma ellipse, one LINE_LIST; ``region_names``: a TEXT at
  each region's mean, id its index in /office.
- ``doors`` (id 0): every door as a line, one LINE_LIST.
- ``route`` (id 0): the robot's planned path for its running command (the latest ``/plan``), a
  LINE_STRIP; DELETEd once the robot stands (an empty plan).
- per entity, id its index among /office's entities and colour its own: ``particles`` (POINTS,
  the published subsample), ``mean`` (a SPHERE at the particles' weighted mean), ``spread`` (its
  2-sigma ellipse, a LINE_STRIP) and ``label`` (a TEXT: the entity, its most likely region and
  that region's probability).

``/policy/markers`` (``decision_markers``): the decision's chosen candidate and its runner-up (the
best other by score), each an ARROW from the robot to the region the command goes to and a TEXT
naming the command and its score (namespaces ``chosen`` and ``runner_up``, id 0; a decision with
one candidate, or none other with a finite score, DELETEs the runner-up).

An entity that is delivered (no longer searched for) or no longer in the beliefs gets a DELETE of
its four markers, once; one with no particles published (``particle_subsample`` 0) has its
label alone, at its most likely region's mean (and DELETEs of the other three, in every
array); a held object is drawn with the belief it had when picked up, labelled "held".
"""

from __future__ import annotations

import colorsys

import numpy as np
from builtin_interfaces.msg import Duration
from geometry_msgs.msg import Point
from std_msgs.msg import ColorRGBA
from visualization_msgs.msg import Marker, MarkerArray

from errand_ros.convert.stamps_frames import MAP_FRAME

ENTITY_NAMESPACES = ("particles", "mean", "spread", "label")
#: Points of an ellipse's outline.
OUTLINE = 24
#: The z (m) each layer is drawn at: the office on the floor, the beliefs above it.
Z_OFFICE, Z_BELIEF, Z_TEXT = 0.0, 0.05, 0.6


def entity_colour(index: int, count: int) -> ColorRGBA:
    """The ``index``-th of ``count`` hues, evenly spaced, fully saturated."""
    r, g, b = colorsys.hsv_to_rgb(index / max(count, 1), 0.85, 0.95)
    return ColorRGBA(r=float(r), g=float(g), b=float(b), a=1.0)


def ellipse(mean, cov, sigmas: float = 2.0, n: int = OUTLINE) -> np.ndarray:
    """``n + 1`` points (closed) of the ``sigmas`` contour of a 2D Gaussian."""
    cov = np.asarray(cov, dtype=float).reshape(2, 2)
    vals, vecs = np.linalg.eigh(0.5 * (cov + cov.T))
    axes = sigmas * np.sqrt(np.clip(vals, 1e-6, None))
    a = np.linspace(0.0, 2.0 * np.pi, n + 1)
    unit = np.stack([np.cos(a), np.sin(a)])
    return np.asarray(mean, dtype=float) + (vecs @ (axes[:, None] * unit)).T


def _marker(stamp, ns: str, mid: int, kind: int, colour: ColorRGBA, scale) -> Marker:
    m = Marker()
    m.header.stamp = stamp
    m.header.frame_id = MAP_FRAME
    m.ns, m.id, m.type, m.action = ns, int(mid), kind, Marker.ADD
    m.pose.orientation.w = 1.0
    m.scale.x, m.scale.y, m.scale.z = (float(s) for s in scale)
    m.color = colour
    m.lifetime = Duration()  # for ever: the next message replaces it
    return m


def _points(xy, z: float) -> list[Point]:
    return [Point(x=float(x), y=float(y), z=z) for x, y in xy]


def _lines(xy: np.ndarray, z: float) -> list[Point]:
    """A closed outline's consecutive points as LINE_LIST pairs."""
    return [p for a, b in zip(xy[:-1], xy[1:]) for p in _points((a, b), z)]


def office_markers(office, stamp) -> list[Marker]:
    """The regions (outlines and names) and the doors of /office."""
    grey = ColorRGBA(r=0.6, g=0.6, b=0.6, a=0.8)
    outlines = _marker(stamp, "regions", 0, Marker.LINE_LIST, grey, (0.03, 0.0, 0.0))
    names = []
    for i, r in enumerate(office.regions):
        outlines.points += _lines(ellipse((r.mean_x, r.mean_y), r.covariance), Z_OFFICE)
        t = _marker(stamp, "region_names", i, Marker.TEXT_VIEW_FACING, grey, (0, 0, 0.25))
        t.pose.position = Point(x=float(r.mean_x), y=float(r.mean_y), z=Z_OFFICE + 0.1)
        t.text = r.name
        names.append(t)
    brown = ColorRGBA(r=0.7, g=0.45, b=0.2, a=1.0)
    doors = _marker(stamp, "doors", 0, Marker.LINE_LIST, brown, (0.1, 0.0, 0.0))
    for d in office.doors:
        doors.points += _points(((d.x0, d.y0), (d.x1, d.y1)), Z_OFFICE)
    return [outlines, *names, doors]


def entity_markers(belief, index: int, count: int, stamp, region_means=None) -> list[Marker]:
    """One entity's particles, mean, 2-sigma spread and label (``index`` of ``count``); with no
    particles published, the label alone, at its most likely region's mean (``region_means``),
    and DELETEs of the other three."""
    c = entity_colour(index, count)
    xy = np.stack([np.asarray(belief.particle_x, float), np.asarray(belief.particle_y, float)], 1)
    w = np.asarray(belief.particle_weight, dtype=float)
    w = w / w.sum() if len(w) and w.sum() > 0 else np.full(len(xy), 1.0 / max(len(xy), 1))
    p = np.asarray(belief.region_probabilities, dtype=float)
    text = f"{belief.entity_id}: {belief.most_likely_region} {p.max() if len(p) else 0:.2f}"
    out = []
    if len(xy):
        pts = _marker(stamp, "particles", index, Marker.POINTS, c, (0.06, 0.06, 0.0))
        pts.points = _points(xy, Z_BELIEF)
        out.append(pts)
        mean = w @ xy
        d = xy - mean
        cov = (w[:, None] * d).T @ d
        dot = _marker(stamp, "mean", index, Marker.SPHERE, c, (0.25, 0.25, 0.25))
        dot.pose.position = Point(x=float(mean[0]), y=float(mean[1]), z=Z_BELIEF)
        spread = _marker(stamp, "spread", index, Marker.LINE_STRIP, c, (0.04, 0.0, 0.0))
        spread.points = _points(ellipse(mean, cov), Z_BELIEF)
        out += [dot, spread]
    else:
        out = [m for m in delete_entity(index, stamp) if m.ns != "label"]
        k = belief.most_likely_region_index
        mean = region_means[k] if region_means is not None and k < len(region_means) else (0, 0)
    label = _marker(stamp, "label", index, Marker.TEXT_VIEW_FACING, c, (0, 0, 0.3))
    label.pose.position = Point(x=float(mean[0]), y=float(mean[1]), z=Z_TEXT)
    label.text = text + (" (held)" if belief.held else "")
    return out + [label]


def _delete(stamp, ns: str, mid: int = 0, action: int = Marker.DELETE) -> Marker:
    """A DELETE of marker (``ns``, ``mid``) in frame ``map`` (or, with ``action`` DELETEALL,
    of every marker of the topic)."""
    m = Marker()
    m.header.stamp, m.header.frame_id = stamp, MAP_FRAME
    m.ns, m.id, m.action = ns, int(mid), action
    return m


def delete_entity(index: int, stamp) -> list[Marker]:
    """DELETEs of an entity's four markers."""
    return [_delete(stamp, ns, index) for ns in ENTITY_NAMESPACES]


class BeliefMarkers:
    """Turns each BeliefArray into a MarkerArray, with the office's markers and the DELETEs of
    the entities that stopped being tracked since the last one."""

    def __init__(self, office):
        self.ids = [e.id for e in office.entities]
        self.means = np.array([[r.mean_x, r.mean_y] for r in office.regions]).reshape(-1, 2)
        self.office = office_markers(office, office.header.stamp)  # drawn once, restamped
        self.drawn: set[int] = set()  # entity indices with markers on screen
        self.first = True  # the first array clears what an earlier process left on screen
        self.plan = None  # the latest /plan (nav_msgs/Path)
        self._route_drawn = False

    def __call__(self, beliefs) -> MarkerArray:
        stamp = beliefs.header.stamp
        for m in self.office:
            m.header.stamp = stamp
        out = MarkerArray()
        out.markers = list(self.office)
        if self.first:
            out.markers.insert(0, _delete(stamp, "", action=Marker.DELETEALL))
            self.first = False
        drawn = set()
        for b in beliefs.beliefs:
            if b.delivered or b.entity_id not in self.ids:
                continue
            i = self.ids.index(b.entity_id)
            out.markers += entity_markers(b, i, len(self.ids), stamp, self.means)
            drawn.add(i)
        for i in sorted(self.drawn - drawn):
            out.markers += delete_entity(i, stamp)
        self.drawn = drawn
        out.markers += self._route(stamp)
        return out

    def _route(self, stamp) -> list[Marker]:
        poses = self.plan.poses if self.plan is not None else []
        if len(poses) < 2:
            was, self._route_drawn = self._route_drawn, False
            return [_delete(stamp, "route", 0)] if was else []
        white = ColorRGBA(r=1.0, g=1.0, b=1.0, a=0.9)
        route = _marker(stamp, "route", 0, Marker.LINE_STRIP, white, (0.05, 0.0, 0.0))
        route.points = _points(((p.pose.position.x, p.pose.position.y) for p in poses), Z_BELIEF)
        self._route_drawn = True
        return [route]


ACTIONS = {0: "STOP", 1: "MOVE_TO", 2: "PICK_UP", 3: "DELIVER", 4: "PUT_DOWN"}


def command_label(cmd) -> str:
    """A RobotCommand as "PICK_UP mug @ kitchen"."""
    who = " -> ".join(x for x in (cmd.object_id, cmd.person_id) if x)
    where = f"@ {cmd.region}" if cmd.region else ""
    return " ".join(x for x in (ACTIONS.get(cmd.type, str(cmd.type)), who, where) if x)


def decision_markers(decision, names, means, robot_xy) -> MarkerArray:
    """A PolicyDecision's chosen candidate and runner-up (the best other with a finite score) as
    arrows from ``robot_xy`` to their regions (``names`` and ``means`` of /office's regions)
    with labels; a command with no region of the office (STOP) has its label at the robot and
    no arrow."""
    stamp = decision.header.stamp
    q = np.array([c.q for c in decision.candidates], dtype=float)
    chosen = int(decision.chosen_index)
    others = [int(i) for i in np.argsort(-np.nan_to_num(q, nan=-np.inf))
              if i != chosen and np.isfinite(q[i])]  # fmt: skip
    out = MarkerArray()
    green, grey = ColorRGBA(r=0.1, g=0.8, b=0.2, a=1.0), ColorRGBA(r=0.6, g=0.6, b=0.6, a=0.8)
    looks = (("chosen", chosen, green), ("runner_up", others[0] if others else None, grey))
    for ns, i, colour in looks:
        if i is None or not 0 <= i < len(decision.candidates):
            out.markers += [_delete(stamp, ns), _delete(stamp, ns + "_label")]
            continue
        cmd = decision.candidates[i].action
        if cmd.region in names:
            to = means[names.index(cmd.region)]
            arrow = _marker(stamp, ns, 0, Marker.ARROW, colour, (0.08, 0.2, 0.3))
            arrow.points = _points((robot_xy, to), Z_TEXT)
            out.markers.append(arrow)
        else:
            to = robot_xy
            out.markers.append(_delete(stamp, ns))
        text = _marker(stamp, ns + "_label", 0, Marker.TEXT_VIEW_FACING, colour, (0, 0, 0.3))
        text.pose.position = Point(x=float(to[0]), y=float(to[1]), z=Z_TEXT + 0.4)
        score = f" ({q[i]:.1f})" if np.isfinite(q[i]) else ""
        text.text = f"{ns.replace('_', '-')}: {command_label(cmd)}{score}"
        out.markers.append(text)
    return out
