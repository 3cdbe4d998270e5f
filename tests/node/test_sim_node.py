"""sim_node in-process: topics and their fields, commands, parameter validation."""

import math

import numpy as np
import pytest
import rclpy.qos as qos
from errand_interfaces.msg import EntityStates, OfficeMap, RobotCommand, RobotEvent
from errand_ros.nodes.sim_node import SimNode
from errand_ros.params.descriptors import ParameterError
from nav_msgs.msg import OccupancyGrid, Odometry
from nodeutil import Recorder
from rclpy.parameter import Parameter
from rosgraph_msgs.msg import Clock
from sensor_msgs.msg import LaserScan
from tf2_msgs.msg import TFMessage

LATCHED = qos.QoSProfile(
    depth=1,
    reliability=qos.ReliabilityPolicy.RELIABLE,
    durability=qos.DurabilityPolicy.TRANSIENT_LOCAL,
)
SENSOR = qos.qos_profile_sensor_data
FAST = [Parameter("real_time_factor", value=0.0), Parameter("seed", value=4)]


def stamp_s(h):
    return h.stamp.sec + h.stamp.nanosec * 1e-9


def test_sim_node_publishes_every_sensor_topic_with_filled_fields(harness):
    sim = harness.add(SimNode(context=harness.context, parameter_overrides=FAST))
    # Joining late: /map, /office and /tf_static must still arrive (transient local).
    harness.spin_until(lambda: sim.world.t > 1.0)
    rec = harness.add(
        Recorder(
            harness.context,
            [
                ("/map", OccupancyGrid, LATCHED),
                ("/office", OfficeMap, LATCHED),
                ("/tf_static", TFMessage, LATCHED),
                ("/scan", LaserScan, SENSOR),
                ("/depth/scan", LaserScan, SENSOR),
                ("/odom", Odometry, SENSOR),
                ("/tf", TFMessage, 100),
                (
                    "/clock",
                    Clock,
                    qos.QoSProfile(depth=1, reliability=qos.ReliabilityPolicy.BEST_EFFORT),
                ),
                ("/ground_truth/entities", EntityStates, 10),
            ],
        )
    )
    assert harness.spin_until(lambda: all(rec.msgs.values()), 30.0), [
        k for k, v in rec.msgs.items() if not v
    ]

    scan = rec.msgs["/scan"][-1]
    n = len(scan.ranges)
    assert n == 360 and len(scan.intensities) == n
    assert scan.header.frame_id == "laser_link"
    assert scan.angle_min == pytest.approx(-math.pi)
    assert scan.angle_increment == pytest.approx(2 * math.pi / 360)
    assert scan.angle_max == pytest.approx(
        scan.angle_min + (n - 1) * scan.angle_increment, abs=1e-5
    )
    assert 0 < scan.range_min < scan.range_max == pytest.approx(10.0)
    assert scan.scan_time == pytest.approx(0.1) and scan.time_increment == 0.0
    r = np.asarray(scan.ranges)
    assert np.all(np.isinf(r) | ((r >= scan.range_min) & (r <= scan.range_max)))

    depth = rec.msgs["/depth/scan"][-1]
    assert depth.header.frame_id == "camera_link" and len(depth.ranges) == 64
    assert depth.angle_max - depth.angle_min == pytest.approx(math.radians(60), abs=1e-5)
    labels = {e.label for e in rec.msgs["/office"][0].entities}
    assert set(np.asarray(depth.intensities, dtype=int)) <= labels | {0}

    # Stamps are sim time: multiples of the sensor period, not the wall clock.
    for topic, period in (("/scan", 0.1), ("/depth/scan", 0.5), ("/odom", 0.05)):
        t = stamp_s(rec.msgs[topic][-1].header)
        assert t < 1e5 and abs(t / period - round(t / period)) < 1e-6, (topic, t)
    clock = rec.msgs["/clock"][-1].clock
    assert clock.sec + clock.nanosec * 1e-9 < 1e5

    grid = rec.msgs["/map"][0]
    assert grid.header.frame_id == "map" and grid.info.resolution == pytest.approx(0.05)
    assert len(grid.data) == grid.info.width * grid.info.height
    assert set(grid.data) == {0, 100}

    office = rec.msgs["/office"][0]
    assert office.name == "default" and len(office.regions) == 13 and len(office.rooms) == 6
    nr = len(office.regions)
    for e in office.entities:
        assert sum(e.region_prior) == pytest.approx(1.0)
        np.testing.assert_allclose(np.reshape(e.transition_matrix, (nr, nr)).sum(axis=1), 1.0)
    assert office.region_graph and all(edge.distance_m > 0 for edge in office.region_graph)

    odom = rec.msgs["/odom"][-1]
    assert (odom.header.frame_id, odom.child_frame_id) == ("odom", "base_link")
    frames = {(t.header.frame_id, t.child_frame_id) for m in rec.msgs["/tf"] for t in m.transforms}
    assert frames == {("map", "odom"), ("odom", "base_link")}
    static = {(t.header.frame_id, t.child_frame_id) for t in rec.msgs["/tf_static"][0].transforms}
    assert static == {("base_link", "laser_link"), ("base_link", "camera_link")}
    truth = rec.msgs["/ground_truth/entities"][-1]
    assert len(truth.entities) == len(office.entities) == 14  # 4 people, 10 objects


@pytest.mark.parametrize(
    "name,value,expected",
    [
        ("physics_dt", 0.5, "parameter 'physics_dt' = 0.5 is out of range [0.0001, 0.1]"),
        # The range of a config field, open at 0 (ROS descriptors have closed ranges only).
        ("reach_m", 0.0, "parameter 'reach_m' = 0.0 is out of range (0.0, 5.0]"),
        (
            "real_time_factor",
            -1.0,
            "parameter 'real_time_factor' = -1.0 is out of range [0.0, 1000.0]",
        ),
        ("laser_beams", 0, "parameter 'laser_beams' = 0 is out of range [1, 4096]"),
        (
            "laser_rate_hz",
            7.0,
            "parameter 'laser_rate_hz' = 7.0: its period must be a whole number",
        ),
    ],
)
def test_out_of_range_parameters_are_refused_at_start(context, name, value, expected):
    with pytest.raises(ParameterError) as err:
        SimNode(context=context, parameter_overrides=[Parameter(name, value=value)])
    assert expected in str(err.value)


def test_malformed_office_is_refused_at_start(context, tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text("name: x\nwalls: [[0, 0, 1, 0]]\nrooms: []\nregions: []\n")
    with pytest.raises(ValueError, match=r"bad.yaml: rooms: at least one room"):
        SimNode(context=context, parameter_overrides=[Parameter("office", value=str(bad))])


def test_the_shared_command_and_event_codes_are_the_message_constants():
    from errand_interfaces.msg import EntityModel
    from errand_ros.convert.stamps_frames import constant_names
    from errand_spec import codes

    assert constant_names(RobotCommand) == codes.COMMAND_NAMES
    assert constant_names(RobotEvent) == codes.EVENT_NAMES
    assert (EntityModel.KIND_PERSON, EntityModel.KIND_OBJECT) == (codes.PERSON, codes.OBJECT)


def test_sim_time_waits_for_the_graph_it_is_told_to_wait_for(harness):
    """wait_for_topics / wait_for_publishers: no step before a /tasks message and a client of
    the /robot/command action (run.sh's whole graph), then sim time runs."""
    from errand_interfaces.action import Command
    from errand_interfaces.msg import TaskQueue
    from errand_ros import graph
    from rclpy.action import ActionClient

    sim = harness.add(
        SimNode(
            context=harness.context,
            parameter_overrides=FAST
            + [
                Parameter("wait_for_topics", value=["/tasks"]),
                Parameter("wait_for_publishers", value=["/robot/command"]),
            ],
        )
    )
    other = harness.add(Recorder(harness.context, []))
    harness.spin_until(lambda: False, 1.5)
    assert sim.world.t == 0.0 and sim._waiting
    ActionClient(other, Command, "/robot/command")
    harness.spin_until(lambda: False, 1.0)
    assert sim.world.t == 0.0  # still no /tasks
    pub = other.create_publisher(TaskQueue, "/tasks", graph.subscription_qos("/tasks"))
    pub.publish(TaskQueue())
    assert harness.spin_until(lambda: sim.world.t > 0.5, 30.0)
