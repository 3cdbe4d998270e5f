"""Time stamps, frame names, quaternions and transforms: the pieces every message family shares."""

from __future__ import annotations

import math

import numpy as np
from builtin_interfaces.msg import Time
from geometry_msgs.msg import Quaternion, TransformStamped

MAP_FRAME = "map"
ODOM_FRAME = "odom"
BASE_FRAME = "base_link"
LASER_FRAME = "laser_link"
CAMERA_FRAME = "camera_link"


def to_time(t: float) -> Time:
    """Seconds -> builtin_interfaces/Time (exact for multiples of 1 ns)."""
    ns = int(round(t * 1e9))
    return Time(sec=ns // 1_000_000_000, nanosec=ns % 1_000_000_000)


def to_sec(stamp: Time) -> float:
    return stamp.sec + stamp.nanosec * 1e-9


def to_ns(stamp: Time) -> int:
    return stamp.sec * 1_000_000_000 + stamp.nanosec


def constant_names(msg_class) -> dict[int, str]:
    """{value: name} of a message type's constants (``RobotEvent`` -> {0: 'DONE', ...})."""
    meta = vars(type(msg_class))
    return {getattr(msg_class, n): n for n, v in meta.items() if isinstance(v, property)}


def yaw_quaternion(yaw: float) -> Quaternion:
    return Quaternion(x=0.0, y=0.0, z=math.sin(yaw / 2), w=math.cos(yaw / 2))


def quaternion_yaw(q: Quaternion) -> float:
    return math.atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z))


def compose(pose: np.ndarray, offset: np.ndarray) -> np.ndarray:
    """Pose (x, y, th) composed with an offset (dx, dy, dth) in its own frame."""
    x, y, th = pose
    dx, dy, dth = offset
    return np.array(
        [
            x + dx * math.cos(th) - dy * math.sin(th),
            y + dx * math.sin(th) + dy * math.cos(th),
            math.atan2(math.sin(th + dth), math.cos(th + dth)),
        ]
    )


def transform(
    parent: str, child: str, *, stamp: Time, x: float = 0.0, y: float = 0.0, yaw: float = 0.0
) -> TransformStamped:
    """The planar transform parent -> child: the child frame's origin at (x, y), turned by yaw."""
    tf = TransformStamped()
    tf.header.stamp = stamp
    tf.header.frame_id = parent
    tf.child_frame_id = child
    tf.transform.translation.x = float(x)
    tf.transform.translation.y = float(y)
    tf.transform.rotation = yaw_quaternion(float(yaw))
    return tf
