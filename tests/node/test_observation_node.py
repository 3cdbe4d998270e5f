"""observation_node in-process, fed by sim_node: /observations from the depth camera."""

import numpy as np
import pytest
import rclpy.qos as qos
from errand_interfaces.msg import EntityObservations
from nav_msgs.msg import Odometry
from rclpy.parameter import Parameter

from errand_ros.nodes.observation_node import ObservationNode
from errand_ros.nodes.sim_node import SimNode
from errand_ros.params.descriptors import ParameterError
from nodeutil import Recorder


def test_observations_follow_the_depth_scans_with_fov_and_detections(harness):
    sim = harness.add(
        SimNode(
            context=harness.context,
            parameter_overrides=[
                # Fast enough, and slow enough for one executor on a loaded 2-core machine.
                Parameter("real_time_factor", value=5.0),
                Parameter("seed", value=1),
            ],
        )
    )
    obs = harness.add(
        ObservationNode(
            context=harness.context, parameter_overrides=[Parameter("miss_probability", value=0.0)]
        )
    )
    rec = harness.add(
        Recorder(
            harness.context,
            [
                ("/observations", EntityObservations, 50),
                (
                    "/odom",
                    Odometry,
                    qos.QoSProfile(depth=200, reliability=qos.ReliabilityPolicy.BEST_EFFORT),
                ),
            ],
        )
    )
    # Put a person in front of the camera so there is something to detect.
    x, y, th = sim.world.robot_pose()
    sim.world.place_entity("bob", [x + 2.0 * np.cos(th), y + 2.0 * np.sin(th)])

    def stamp(m):
        return (m.header.stamp.sec, m.header.stamp.nanosec)

    def paired():  # observations whose instant this test also has odometry for
        odom = {stamp(m) for m in rec.msgs["/odom"]}
        return [m for m in rec.msgs["/observations"] if stamp(m) in odom]

    # Wait for evidence, not for a guess at discovery time: our own best-effort /odom
    # subscription may match a little after the nodes' at this real-time factor.
    assert harness.spin_until(
        lambda: len(rec.msgs["/observations"]) >= 6 and len(paired()) >= 3, 30.0
    )
    msgs = rec.msgs["/observations"]
    ids = {e.id for e in sim.world.office.entities}
    for m in msgs:
        t = m.header.stamp.sec + m.header.stamp.nanosec * 1e-9
        assert abs(t / 0.5 - round(t / 0.5)) < 1e-6  # one per depth scan, at its stamp
        assert m.header.frame_id == "map"
        assert len(m.visible_ranges) == 64 and len(m.field_of_view) == 65
        assert m.sigma_along_m == pytest.approx(0.15) and m.miss_probability == 0.0
        assert abs(m.sensor_pose.x - m.robot_pose.x - 0.1 * np.cos(m.robot_pose.theta)) < 1e-6
        for d in m.detections:
            assert d.entity_id in ids and len(d.covariance) == 4
    first = msgs[0]
    assert any(d.entity_id == "bob" for d in first.detections)
    # The robot pose of each observation is the odometry of the scan's own instant.
    odom = {
        (m.header.stamp.sec, m.header.stamp.nanosec): m.pose.pose.position
        for m in rec.msgs["/odom"]
    }
    matched = 0
    for m in msgs:
        key = (m.header.stamp.sec, m.header.stamp.nanosec)
        if key in odom:
            assert (m.robot_pose.x, m.robot_pose.y) == pytest.approx(
                (odom[key].x, odom[key].y), abs=1e-9
            )
            matched += 1
    assert matched >= 3
    # Scans are dropped only before the first odometry arrives (discovery), never after.
    assert len(msgs) + obs.dropped_no_pose >= 6


def test_observation_node_refuses_out_of_range_parameters(context):
    with pytest.raises(
        ParameterError, match=r"'miss_probability' = 1.5 is out of range \[0.0, 0.99\]"
    ):
        ObservationNode(
            context=context, parameter_overrides=[Parameter("miss_probability", value=1.5)]
        )
