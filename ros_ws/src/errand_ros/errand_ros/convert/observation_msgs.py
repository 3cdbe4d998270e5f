"""The observation family: EntityObservations, and the tracker's observation made from it."""

from __future__ import annotations

import numpy as np
from builtin_interfaces.msg import Time
from errand_interfaces.msg import Detection as DetectionMsg, EntityObservations
from geometry_msgs.msg import Point32, Pose2D

from errand.observation import Detection, FieldOfView, ObservationModel
from errand_ros.convert.stamps_frames import MAP_FRAME, to_sec


def observations_msg(
    detections: list[Detection],
    *,
    fov: FieldOfView,
    robot_pose: np.ndarray,
    range_max: float,
    model: ObservationModel,
    stamp: Time,
) -> EntityObservations:
    msg = EntityObservations()
    msg.header.stamp = stamp
    msg.header.frame_id = MAP_FRAME
    msg.robot_pose = Pose2D(
        x=float(robot_pose[0]), y=float(robot_pose[1]), theta=float(robot_pose[2])
    )
    msg.sensor_pose = Pose2D(x=fov.x, y=fov.y, theta=fov.heading)
    msg.angle_min = float(fov.angle_min)
    msg.angle_increment = float(fov.angle_increment)
    msg.range_max_m = float(range_max)
    msg.visible_ranges = fov.visible.astype(np.float32).tolist()
    msg.field_of_view = [Point32(x=float(x), y=float(y), z=0.0) for x, y in fov.polygon()]
    msg.detections = [
        DetectionMsg(
            entity_id=d.entity_id,
            label=d.label,
            x=d.x,
            y=d.y,
            covariance=[float(v) for v in np.ravel(d.covariance)],
            range_m=d.range_m,
            bearing_rad=d.bearing_rad,
        )
        for d in detections
    ]
    msg.sigma_along_m = model.sigma_along_m
    msg.sigma_across_m = model.sigma_across_m
    msg.miss_probability = model.miss_probability
    msg.false_positive_rate = model.false_positive_rate
    return msg


def fov_from_msg(msg: EntityObservations) -> FieldOfView:
    return FieldOfView(
        msg.sensor_pose.x,
        msg.sensor_pose.y,
        msg.sensor_pose.theta,
        msg.angle_min,
        msg.angle_increment,
        np.asarray(msg.visible_ranges, dtype=float),
    )


def model_from_msg(msg: EntityObservations) -> ObservationModel:
    return ObservationModel(
        msg.sigma_along_m, msg.sigma_across_m, msg.miss_probability, msg.false_positive_rate
    )


def detection_from_msg(d: DetectionMsg) -> Detection:
    return Detection(
        d.entity_id,
        int(d.label),
        float(d.x),
        float(d.y),
        np.reshape(np.asarray(d.covariance, dtype=float), (2, 2)),
        float(d.range_m),
        float(d.bearing_rad),
    )


def tracker_observation(msg: EntityObservations):
    """EntityObservations -> errand.tracking.TrackerObservation."""
    from errand.tracking import TrackerObservation

    return TrackerObservation(
        to_sec(msg.header.stamp),
        fov_from_msg(msg),
        _checked_model(msg),
        tuple(detection_from_msg(d) for d in msg.detections),
    )


def _checked_model(msg: EntityObservations) -> ObservationModel:
    """The message's observation model; ValueError (with the values) when out of range or NaN."""
    try:
        return model_from_msg(msg)
    except ValueError as exc:
        raise ValueError(f"observation model rejected: {exc}") from None
