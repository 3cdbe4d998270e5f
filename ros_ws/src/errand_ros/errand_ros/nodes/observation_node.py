"""observation_node: entity detections and the field of view from the depth camera (thesis 7.3)."""

from __future__ import annotations

from collections import deque

import numpy as np
from errand_interfaces.msg import OfficeMap
from nav_msgs.msg import Odometry
from rclpy.node import Node
from sensor_msgs.msg import LaserScan
from tf2_msgs.msg import TFMessage

from errand.observation import detect
from errand_ros import graph
from errand_ros.health import node_reports
from errand_ros.convert.stamps_frames import (
    BASE_FRAME,
    CAMERA_FRAME,
    compose,
    quaternion_yaw,
    to_ns,
    to_sec,
)
from errand_ros.convert.observation_msgs import observations_msg
from errand_ros.convert.office_msgs import entity_infos
from errand_ros.params.descriptors import declare
from errand_ros.params.observation_params import PARAMS, config_from
from errand_ros.runtime import spin_node


class ObservationNode(Node):
    """Turns each labelled depth scan into /observations: detections with rotated Gaussian error
    and the unoccluded field of view.

    ROS Parameters: see ``PARAMS`` (read-only), read once into ``config``
    (ObservationNodeConfig).
    Subscribers: /office (transient local), /odom, /tf_static (base_link -> camera_link),
    /depth/scan. Publishers: /observations, /diagnostics (node_reports).
    """

    def __init__(self, **kwargs):
        super().__init__("observation", **kwargs)
        self.config = config_from(declare(self, PARAMS))
        self.rng = np.random.default_rng(self.config.seed)
        self._entities = None
        self._camera_offset = None
        self._odom = deque(maxlen=self.config.odom_buffer)  # (stamp_ns, pose)
        self.pending = deque(maxlen=20)  # scans waiting for the odometry at their stamp
        self.dropped_no_pose = 0
        self._pub = graph.publisher(self, "/observations")
        graph.subscribe(self, "/office", self._on_office)
        graph.subscribe(self, "/tf_static", self._on_tf_static)
        graph.subscribe(self, "/odom", self._on_odom)
        graph.subscribe(self, "/depth/scan", self._on_depth)
        self.published = 0
        self.last_stamp = None  # of the last scan processed
        self.health = node_reports.observation(self)
        m = self.config.model
        self.get_logger().info(
            f"observation model: sigma along {m.sigma_along_m} m, across {m.sigma_across_m} m, "
            f"miss {m.miss_probability}, false positives {m.false_positive_rate}/scan; waiting "
            "for /office"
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
            model=self.config.model,
            rng=self.rng,
        )
        self._pub.publish(
            observations_msg(
                dets,
                fov=fov,
                robot_pose=pose,
                range_max=msg.range_max,
                model=self.config.model,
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
