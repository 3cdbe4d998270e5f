"""observation_node: entity detections and the field of view from the robot's sensing (thesis 7.3):
the simulator's labelled depth scan, or a detector's labelled detections (docs/robot.md)."""

from __future__ import annotations

from collections import Counter, deque

import numpy as np
from errand_interfaces.msg import LabelledDetectionArray, OfficeMap
from rclpy.node import Node

from errand.observation import detect
from errand.observation.detections import observe_detections
from errand_ros import graph
from errand_ros.health import node_reports
from errand_ros.convert.detection_msgs import labelled_detections, office_walls
from errand_ros.convert.frame_tree import FrameTree
from errand_ros.convert.stamps_frames import CAMERA_FRAME, compose, to_ns, to_sec
from errand_ros.convert.observation_msgs import observations_msg
from errand_ros.convert.office_msgs import entity_infos
from errand_ros.params.descriptors import declare
from errand_ros.params.observation_params import PARAMS, config_from
from errand_ros.runtime import spin_node

#: The topic each ``input`` reads.
INPUTS = {"depth_scan": "/depth/scan", "detections": "/detections"}


class ObservationNode(Node):
    """Turns each labelled depth scan, or each array of labelled detections, into one
    /observations: detections in the map frame with the model's rotated Gaussian error, and the
    field of view they were made in (decision 100).

    ROS Parameters: see ``PARAMS`` (read-only), read once into ``config``
    (ObservationNodeConfig); ``input`` picks the sensing.
    Subscribers: /office (transient local), /odom, /tf (map -> odom), /tf_static (base_link ->
    the sensor's frame), and /depth/scan (``input`` depth_scan) or /detections (detections).
    Publishers: /observations, /diagnostics (node_reports).
    """

    def __init__(self, **kwargs):
        super().__init__("observation", **kwargs)
        self.config = c = config_from(declare(self, PARAMS))
        self.rng = np.random.default_rng(c.seed)
        self._entities = self._walls = None
        self.frames = FrameTree(c.odom_buffer)
        self.pending = deque(maxlen=20)  # inputs waiting for the odometry at their stamp
        self.dropped_no_pose = self.dropped_no_frame = 0
        self.detections_dropped: Counter = Counter()  # by reason (the detections input)
        self._warned_outside = False
        self._pub = graph.publisher(self, "/observations")
        graph.subscribe(self, "/office", self._on_office)
        graph.subscribe(self, "/tf_static", self.frames.on_tf_static)
        graph.subscribe(self, "/tf", self.frames.on_tf)
        # As deep as the odometry kept: a stalled executor must not lose the poses a stamp needs.
        graph.subscribe(self, "/odom", self._on_odom, depth=c.odom_buffer)
        graph.subscribe(self, INPUTS[c.input], self._on_input)
        self.published = 0
        self.last_stamp = None  # of the last input processed
        self.health = node_reports.observation(self)
        m, v = c.model, c.camera
        view = (f"; camera fov {v.fov_rad:.3g} rad, range {v.range_max_m} m, min score "
                f"{v.min_score}" if c.input == "detections" else "")  # fmt: skip
        self.get_logger().info(
            f"input {INPUTS[c.input]}; observation model: sigma along {m.sigma_along_m} m, "
            f"across {m.sigma_across_m} m, miss {m.miss_probability}, false positives "
            f"{m.false_positive_rate}/scan{view}; waiting for /office"
        )

    def _on_office(self, msg: OfficeMap):
        self._entities, self._walls = entity_infos(msg), office_walls(msg)
        self.get_logger().info(f"office '{msg.name}': {len(self._entities)} entities")

    def _on_odom(self, msg):
        self.frames.on_odom(msg)
        # Inputs that arrived before the odometry of their instant can be processed now.
        newest = self.frames.newest_odom_ns
        while self.pending and to_ns(self.pending[0].header.stamp) <= newest:
            self._process(self.pending.popleft())

    def _on_input(self, msg):
        if self._entities is None:
            return
        if self.frames.offset(frame := self._frame(msg)) is None:  # no /tf_static chain (yet)
            self.dropped_no_frame += 1
            if self.dropped_no_frame == 10:
                self.get_logger().warning(
                    f"no transform from base_link to '{frame}' on /tf_static after 10 inputs: "
                    "they are dropped"
                )
            return
        newest = self.frames.newest_odom_ns
        if newest is None or newest < to_ns(msg.header.stamp):
            self.pending.append(msg)  # /odom for this instant has not arrived yet
            return
        self._process(msg)

    @staticmethod
    def _frame(msg) -> str:
        """The sensor frame: the detections' header names it; the depth scan is camera_link's."""
        return msg.header.frame_id if isinstance(msg, LabelledDetectionArray) else CAMERA_FRAME

    def _process(self, msg):
        pose = self.frames.base_pose(to_ns(msg.header.stamp))
        if pose is None:
            self.dropped_no_pose += 1  # older than every odometry message kept
            return
        sensor = compose(pose, self.frames.offset(self._frame(msg)))
        if isinstance(msg, LabelledDetectionArray):
            dets, fov, range_max = self._from_detections(msg, sensor)
        else:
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
            range_max = msg.range_max
        self._pub.publish(
            observations_msg(
                dets,
                fov=fov,
                robot_pose=pose,
                range_max=range_max,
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

    def _from_detections(self, msg: LabelledDetectionArray, sensor: np.ndarray):
        """A detections array's detections and view in the map frame (errand.observation)."""
        view = self.config.camera
        obs = observe_detections(
            labelled_detections(msg),
            camera_pose=sensor,
            view=view,
            entities=self._entities,
            model=self.config.model,
            walls=self._walls,
        )
        self.detections_dropped.update(obs.dropped)
        if obs.outside_view and not self._warned_outside:
            self._warned_outside = True
            self.get_logger().warning(
                f"a detection lies outside the camera's view ({view.fov_rad:.3g} rad, "
                f"{view.range_max_m} m): raise camera_fov_rad or camera_range_max_m to what "
                "the detector covers, or its negative information is too narrow"
            )
        return obs.detections, obs.fov, view.range_max_m


def main(args=None):
    raise SystemExit(spin_node(ObservationNode, args))


if __name__ == "__main__":
    main()
