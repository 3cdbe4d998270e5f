"""The robot's frames (REP-105) from /odom, /tf and /tf_static: a sensor frame's pose in the map
frame at a stamp. No tf2 here (not in the wheels): the tree is the planar chain
``map -> odom -> base_link -> ... -> sensor``, with

- ``odom -> base_link`` from /odom, kept for the last ``odom_buffer`` messages and interpolated at
  a stamp between two of them (exact at a message's own stamp),
- ``map -> odom`` the latest of /tf (the identity until one arrives: odometry that needs no
  localisation, as the simulator's),
- ``base_link -> sensor`` composed from /tf_static, through any frames in between.
"""

from __future__ import annotations

import math
from collections import deque

import numpy as np
from nav_msgs.msg import Odometry
from tf2_msgs.msg import TFMessage

from errand_ros.convert.stamps_frames import (
    BASE_FRAME,
    MAP_FRAME,
    ODOM_FRAME,
    compose,
    quaternion_yaw,
    to_ns,
)


def planar(tf) -> np.ndarray:
    """A geometry_msgs/Transform as (x, y, yaw)."""
    return np.array([tf.translation.x, tf.translation.y, quaternion_yaw(tf.rotation)])


def interpolated(t0: int, p0: np.ndarray, t1: int, p1: np.ndarray, t: int) -> np.ndarray:
    """The pose at ``t`` between poses ``p0`` at ``t0`` and ``p1`` at ``t1`` (ns): linear in x, y
    and the shorter way round in yaw."""
    if t1 <= t0:
        return p1.copy()
    a = (t - t0) / (t1 - t0)
    dyaw = math.atan2(math.sin(p1[2] - p0[2]), math.cos(p1[2] - p0[2]))
    yaw = p0[2] + a * dyaw
    return np.array([*(p0[:2] + a * (p1[:2] - p0[:2])), math.atan2(math.sin(yaw), math.cos(yaw))])


class FrameTree:
    """The frames of the robot as /odom, /tf and /tf_static tell them (see the module)."""

    def __init__(self, odom_buffer: int):
        self.odom = deque(maxlen=odom_buffer)  # (stamp_ns, base_link pose in odom)
        self.static: dict[str, tuple[str, np.ndarray]] = {}  # child -> (parent, offset)
        self.map_odom = np.zeros(3)

    def on_odom(self, msg: Odometry) -> None:
        p = msg.pose.pose
        pose = np.array([p.position.x, p.position.y, quaternion_yaw(p.orientation)])
        self.odom.append((to_ns(msg.header.stamp), pose))

    def on_tf(self, msg: TFMessage) -> None:
        for tf in msg.transforms:
            if tf.header.frame_id == MAP_FRAME and tf.child_frame_id == ODOM_FRAME:
                self.map_odom = planar(tf.transform)

    def on_tf_static(self, msg: TFMessage) -> None:
        for tf in msg.transforms:
            self.static[tf.child_frame_id] = (tf.header.frame_id, planar(tf.transform))

    @property
    def newest_odom_ns(self) -> int | None:
        return self.odom[-1][0] if self.odom else None

    def offset(self, frame: str) -> np.ndarray | None:
        """``frame``'s pose in base_link, from /tf_static (None until its chain is known)."""
        chain, seen = [], set()
        while frame != BASE_FRAME:
            if frame not in self.static or frame in seen:
                return None
            seen.add(frame)
            frame, off = self.static[frame]
            chain.append(off)
        pose = np.zeros(3)
        for off in reversed(chain):
            pose = compose(pose, off)
        return pose

    def base_pose(self, stamp_ns: int) -> np.ndarray | None:
        """base_link's pose in the map frame at ``stamp_ns``: the odometry of that stamp,
        interpolated between the two around it, or the newest before it (None when every
        odometry kept is newer)."""
        after = None
        for t, pose in reversed(self.odom):
            if t <= stamp_ns:
                if after is not None:
                    pose = interpolated(t, pose, *after, stamp_ns)
                return compose(self.map_odom, pose)
            after = (t, pose)
        return None
