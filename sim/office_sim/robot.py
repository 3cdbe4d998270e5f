"""The robot: a differential-drive disc in the pymunk space, and the pure-pursuit path
follower that drives it.

The body is dynamic; a kinematic control body drags it through a pivot and a gear joint (top-down
friction, as in pymunk's tank example), so the robot keeps out of walls while it follows the speed
and yaw rate it is given.
"""

from __future__ import annotations

import numpy as np
import pymunk

from .config import SimConfig

# Collision categories, in one place (pymunk examples).
CAT_WALL, CAT_ROBOT, CAT_ENTITY = 0b001, 0b010, 0b100


def wrap(a: float) -> float:
    """An angle in [-pi, pi)."""
    return float((a + np.pi) % (2 * np.pi) - np.pi)


class Robot:
    """The robot's bodies in ``space``, starting at ``start`` (x, y, theta)."""

    def __init__(self, space: pymunk.Space, start, config: SimConfig, mass: float = 10.0):
        r = config.robot_radius_m
        self.body = pymunk.Body(mass, pymunk.moment_for_circle(mass, 0.0, r))
        shape = pymunk.Circle(self.body, r)
        shape.filter = pymunk.ShapeFilter(categories=CAT_ROBOT, mask=CAT_WALL)
        shape.friction = 0.0
        self.control = pymunk.Body(body_type=pymunk.Body.KINEMATIC)
        pivot = pymunk.PivotJoint(self.control, self.body, (0, 0), (0, 0))
        pivot.max_bias = 0.0
        pivot.max_force = 2000.0
        gear = pymunk.GearJoint(self.control, self.body, 0.0, 1.0)
        gear.error_bias = 0.0
        gear.max_bias = 10.0
        gear.max_force = 5000.0
        space.add(self.body, shape, self.control, pivot, gear)
        self.set_pose(start)

    def pose(self) -> np.ndarray:
        """(x, y, theta) in the map frame."""
        p = self.body.position
        return np.array([p.x, p.y, wrap(self.body.angle)])

    def twist(self) -> tuple[float, float]:
        """Forward speed (m/s) and yaw rate (rad/s) in the base frame."""
        v = self.body.velocity
        th = self.body.angle
        return v.x * np.cos(th) + v.y * np.sin(th), self.body.angular_velocity

    def set_pose(self, pose) -> None:
        """Teleport to (x, y, theta), at rest."""
        for b in (self.body, self.control):
            b.position = (float(pose[0]), float(pose[1]))
            b.angle = float(pose[2])
            b.velocity = (0.0, 0.0)
            b.angular_velocity = 0.0

    def drive(self, v: float, w: float) -> None:
        """Command forward speed ``v`` (m/s) and yaw rate ``w`` (rad/s) for the next step."""
        th = self.body.angle
        self.control.velocity = (v * np.cos(th), v * np.sin(th))
        self.control.angular_velocity = w


class PathFollower:
    """Pure pursuit along a planned path (N, 2): the nearest-point index advances monotonically,
    the target lies ``lookahead_m`` further along the path."""

    def __init__(self, config: SimConfig):
        self.config = config
        self.path: np.ndarray | None = None
        self._idx = 0

    def follow(self, path: np.ndarray | None) -> None:
        self.path, self._idx = path, 0

    def remaining_m(self, pose: np.ndarray) -> float:
        """Metres of the path still ahead of ``pose`` (0 with no path)."""
        if self.path is None or len(self.path) == 0:
            return 0.0
        rest = self.path[self._idx :]
        return float(np.hypot(*(rest[0] - pose[:2])) + np.sum(np.hypot(*np.diff(rest, axis=0).T)))

    def control(self, pose: np.ndarray) -> tuple[float, float]:
        """(forward speed, yaw rate) towards the path from ``pose``."""
        c, path = self.config, self.path
        window = path[self._idx : self._idx + 40]
        self._idx += int(np.argmin(np.hypot(*(window - pose[:2]).T)))
        seg = np.hypot(*np.diff(path[self._idx :], axis=0).T)
        ahead = np.searchsorted(np.cumsum(seg), c.lookahead_m)
        target = path[min(self._idx + ahead + 1, len(path) - 1)]
        dx, dy = target - pose[:2]
        err = wrap(np.arctan2(dy, dx) - pose[2])
        w = float(np.clip(3.0 * err, -c.max_turn_rps, c.max_turn_rps))
        v = c.max_speed_mps * max(0.0, np.cos(err)) ** 2
        dist_goal = np.hypot(*(path[-1] - pose[:2]))
        v = float(min(v, 1.5 * dist_goal + 0.05))
        return v, w
