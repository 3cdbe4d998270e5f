"""observation_node: entity detections and the field of view from the depth camera (thesis 7.3)."""

from __future__ import annotations

import dataclasses
from collections import deque

import numpy as np
from errand_interfaces.msg import OfficeMap
from nav_msgs.msg import Odometry
from rclpy.node import Node
from sensor_msgs.msg import LaserScan
from tf2_msgs.msg import TFMessage

from errand.observation import ObservationModel, detect
from errand_ros import graph, health_reports
from errand_ros.msg_common import BASE_FRAME, CAMERA_FRAME, compose, quaternion_yaw, to_ns, to_sec
from errand_ros.msg_observations import observations_msg
from errand_ros.msg_office import entity_infos
from errand_ros.params import Param, build, declare
from errand_ros.runtime import spin_node

PARAMS = [
    *(Param.from_field(ObservationModel, f.name) for f in dataclasses.fields(ObservationModel)),
    Param("seed", 0, "seed of the detector's random draws", (0, 2**31 - 1)),
    Param("odom_buffer", 200, "odometry messages kept to match scan stamps", (2, 100000)),
]


class ObservationNode(Node):
    """Turns each labelled depth scan into /observations: detections with rotated Gaussian error
    and the unoccluded field of view.

    ROS Parameters: see ``PARAMS`` (read-only).
    Subscribers: /office (transient local), /odom, /tf_static (base_link -> camera_link),
    /depth/scan. Publishers: /observations, /diagnostics (health_reports).
    """

    def __init__(self, **kwargs):
        super().__init__("observation", **kwargs)
        p = declare(self, PARAMS)
        self.model = build(ObservationModel, p)
        self.rng = np.random.default_rng(p["seed"])
        self._entities = None
        self._camera_offset = None
        self._odom = deque(maxlen=p["odom_buffer"])  # (stamp_ns, pose)
        self.pending = deque(maxlen=20)  # scans waiting for the odometry at their stamp
        self.dropped_no_pose = 0
        self._pub = graph.publisher(self, "/observations")
        graph.subscribe(self, "/office", self._on_office)
        graph.subscribe(self, "/tf_static", self._on_tf_static)
        graph.subscribe(self, "/odom", self._on_odom)
        graph.subscribe(self, "/depth/scan", self._on_depth)
        self.published = 0
        self.last_stamp = None  # of the last scan processed
        self.health = health_reports.observation(self)
        self.get_logger().info(
            f"observation model: sigma along {self.model.sigma_along_m} m, across "
            f"{self.model.sigma_across_m} m, miss {self.model.miss_probability}, "
            f"false positives {self.model.false_positive_rate}/scan; waiting for /office"
        )

    def _on_office(self, msg: OfficeMap):
        self._entities = entity_infos(msg)
        self.get_logger().info(f"office '{msg.name}': {len(self._entities)} entities")

    def _on_tf_static(self, msg: TFMessage):
        for tf in msg.transforms:
            if tf.header.frame_id == BASE_FRAME and tf.child_frame_id == CAMERA_FRAME:
                t = tf.transform
                self._camera_offset = np.array(
                    [t.translation.x, t.translation.y, quaternion_yaw(t.rotation)]
                )

    def _on_odom(self, msg: Odometry):
        p = msg.pose.pose
        self._odom.append(
            (
                to_ns(msg.header.stamp),
                np.array([p.position.x, p.position.y, quaternion_yaw(p.orientation)]),
            )
        )
        # Scans that arrived before the odometry of their instant can be processed now.
        while self.pending and to_ns(self.pending[0].header.stamp) <= self._odom[-1][0]:
            self._process(self.pending.popleft())

    def _pose_at(self, stamp_ns: int):
        """The odometry pose at the scan's stamp: exact match, else the latest one before it."""
        for t, pose in reversed(self._odom):
            if t <= stamp_ns:
                return pose
        return None

    def _on_depth(self, msg: LaserScan):
        if self._entities is None or self._camera_offset is None:
            return
        if not self._odom or self._odom[-1][0] < to_ns(msg.header.stamp):
            self.pending.append(msg)  # /odom for this instant has not arrived yet
            return
        self._process(msg)

    def _process(self, msg: LaserScan):
        pose = self._pose_at(to_ns(msg.header.stamp))
        if pose is None:
            self.dropped_no_pose += 1  # scan older than every odometry message kept
            return
        sensor = compose(pose, self._camera_offset)
        dets, fov = detect(
            np.asarray(msg.ranges),
            np.asarray(msg.intensities),
            sensor_pose=sensor,
            angle_min=msg.angle_min,
            angle_increment=msg.angle_increment,
            range_max=msg.range_max,
            entities=self._entities,
            model=self.model,
            rng=self.rng,
        )
        self._pub.publish(
            observations_msg(
                dets,
                fov=fov,
                robot_pose=pose,
                range_max=msg.range_max,
                model=self.model,
                stamp=msg.header.stamp,
            )
        )
        self.published += 1
        self.last_stamp = msg.header.stamp
        if self.published == 1:
            self.get_logger().info(
                f"first /observations at sim t={to_sec(msg.header.stamp):.2f} s"
            )


def main(args=None):
    raise SystemExit(spin_node(ObservationNode, args))


if __name__ == "__main__":
    main()
