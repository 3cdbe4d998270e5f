"""The sensor family: LaserScan, Odometry and the ground-truth EntityStates of the simulator."""

from __future__ import annotations

import numpy as np
from builtin_interfaces.msg import Time
from errand_interfaces.msg import EntityState, EntityStates
from geometry_msgs.msg import Pose2D
from nav_msgs.msg import Odometry
from sensor_msgs.msg import LaserScan

from errand_ros.convert.stamps_frames import BASE_FRAME, MAP_FRAME, ODOM_FRAME, yaw_quaternion


def laser_scan_msg(
    config,
    ranges: np.ndarray,
    *,
    stamp: Time,
    frame: str,
    scan_period_s: float,
    intensities: np.ndarray | None = None,
) -> LaserScan:
    """A fully filled LaserScan, beams counter-clockwise from angle_min (REP-103)."""
    msg = LaserScan()
    msg.header.stamp = stamp
    msg.header.frame_id = frame
    msg.angle_min = float(config.angle_min_rad)
    msg.angle_max = float(config.angle_max_rad)
    msg.angle_increment = float(config.angle_increment_rad)
    msg.time_increment = 0.0  # all beams at once
    msg.scan_time = float(scan_period_s)
    msg.range_min = float(config.range_min_m)
    msg.range_max = float(config.range_max_m)
    msg.ranges = np.asarray(ranges, dtype=np.float32).tolist()
    if intensities is not None:
        msg.intensities = np.asarray(intensities, dtype=np.float32).tolist()
    else:
        msg.intensities = [0.0] * len(ranges)
    return msg


def odometry_msg(pose: np.ndarray, twist: tuple[float, float], stamp: Time) -> Odometry:
    msg = Odometry()
    msg.header.stamp = stamp
    msg.header.frame_id = ODOM_FRAME
    msg.child_frame_id = BASE_FRAME
    msg.pose.pose.position.x = float(pose[0])
    msg.pose.pose.position.y = float(pose[1])
    msg.pose.pose.orientation = yaw_quaternion(float(pose[2]))
    # Ideal odometry: small, fixed covariances (x, y, yaw).
    cov = np.zeros((6, 6))
    cov[0, 0] = cov[1, 1] = 1e-4
    cov[2, 2] = cov[3, 3] = cov[4, 4] = 1e6  # unused dimensions of a planar robot
    cov[5, 5] = 1e-4
    msg.pose.covariance = cov.ravel().tolist()
    msg.twist.twist.linear.x = float(twist[0])
    msg.twist.twist.angular.z = float(twist[1])
    msg.twist.covariance = cov.ravel().tolist()
    return msg


def entity_states_msg(truths, stamp: Time) -> EntityStates:
    msg = EntityStates()
    msg.header.stamp = stamp
    msg.header.frame_id = MAP_FRAME
    msg.entities = [
        EntityState(
            id=e.id,
            kind=e.kind,
            pose=Pose2D(x=float(e.x), y=float(e.y), theta=0.0),
            region=e.region,
            held=e.held,
            delivered=e.delivered,
        )
        for e in truths
    ]
    return msg
