"""tracker_node in-process, fed by sim_node and observation_node: /beliefs,
/beliefs/smoothed and /tracker/smoothed_at."""

import numpy as np
import pytest
import rclpy
from errand_interfaces.msg import BeliefArray, EntityObservations, OfficeMap
from errand_interfaces.srv import SmoothedBeliefs
from nodeutil import Recorder
from rclpy.parameter import Parameter

from errand_ros.convert.office_msgs import office_msg
from errand_ros.convert.stamps_frames import to_sec, to_time
from errand_ros.nodes.observation_node import ObservationNode
from errand_ros.nodes.sim_node import SimNode
from errand_ros.nodes.tracker_node import TrackerNode
from errand_ros.params.descriptors import ParameterError


@pytest.mark.parametrize("kind", ["region", "bootstrap"])
def test_beliefs_follow_each_observation_and_smoothed_ones_lag_k_updates(harness, kind):
    sim = harness.add(
        SimNode(
            context=harness.context,
            parameter_overrides=[
                # Fast enough, and slow enough for one executor on a loaded 2-core machine.
                Parameter("real_time_factor", value=5.0),
                Parameter("seed", value=2),
            ],
        )
    )
    harness.add(ObservationNode(context=harness.context))
    tracker = harness.add(
        TrackerNode(
            context=harness.context,
            parameter_overrides=[
                Parameter("filter_type", value=kind),
                Parameter("particles_per_entity", value=300),
                Parameter("lag", value=3),
                Parameter("lag_s", value=10.0),  # 20 updates kept for /tracker/smoothed_at
                Parameter("particle_subsample", value=20),
            ],
        )
    )
    rec = harness.add(
        Recorder(
            harness.context,
            [
                ("/beliefs", BeliefArray, 50),
                ("/beliefs/smoothed", BeliefArray, 50),
                ("/observations", EntityObservations, 50),
            ],
        )
    )
    x, y, th = sim.world.robot_pose()
    sim.world.place_entity("bob", [x + 2.0 * np.cos(th), y + 2.0 * np.sin(th)])
    assert harness.spin_until(lambda: len(rec.msgs["/beliefs/smoothed"]) >= 4, 40.0)
    ids = [e.id for e in sim.world.office.entities]
    obs_stamps = {(m.header.stamp.sec, m.header.stamp.nanosec) for m in rec.msgs["/observations"]}
    assert obs_stamps, "the recorder got no /observations"
    # Every belief is stamped with the observation it incorporated (those before the recorder
    # matched /observations cannot be checked).
    stamped = [(m.header.stamp.sec, m.header.stamp.nanosec) for m in rec.msgs["/beliefs"]]
    checked = [st for st in stamped if st >= min(obs_stamps)]
    assert len(checked) >= 3 and all(st in obs_stamps for st in checked)
    for m in rec.msgs["/beliefs"]:
        assert m.lag == 0 and m.header.frame_id == "map"
        assert [b.entity_id for b in m.beliefs] == ids
        for b in m.beliefs:
            p = np.asarray(b.region_probabilities)
            assert len(p) == 13 and p.sum() == pytest.approx(1.0) and p.min() >= 0
            assert b.most_likely_region == sim.world.region_names[int(np.argmax(p))]
            assert len(b.particle_x) == len(b.particle_region) == 20
    # A smoothed belief is stamped with the update three before the newest it incorporated
    # (three 0.5 s updates back, 1.5 s, unless the observation node skipped a frame under load:
    # so it is checked against the updates' own stamps, not the clock).
    updates = [to_sec(m.header.stamp) for m in rec.msgs["/beliefs"]]
    lagged = 0
    for m in rec.msgs["/beliefs/smoothed"]:
        t, newest = to_sec(m.header.stamp), to_sec(m.observation_stamp)
        assert m.lag == 3 and newest - t >= 1.5 - 1e-6
        if newest in updates and updates.index(newest) >= 3:
            assert t == pytest.approx(updates[updates.index(newest) - 3])
            lagged += 1
    assert lagged >= 1
    bob = rec.msgs["/beliefs"][-1].beliefs[ids.index("bob")]
    assert bob.last_seen.sec + bob.last_seen.nanosec > 0  # bob was seen in front of the camera
    assert tracker.tracker.filter.kind == kind
    # The smoothed belief at a past stamp (the policy's delayed backups), within lag_s.
    assert tracker.tracker.filter.config.lag == 20
    assert harness.spin_until(lambda: len(rec.msgs["/beliefs"]) >= 8, 40.0)
    client = harness.add(rclpy.create_node("smoothed_client", context=harness.context))
    cli = client.create_client(SmoothedBeliefs, "/tracker/smoothed_at")
    assert cli.wait_for_service(timeout_sec=10.0)

    def ask(stamp):
        future = cli.call_async(SmoothedBeliefs.Request(stamp=stamp))
        assert harness.spin_until(future.done)
        return future.result()

    past = rec.msgs["/beliefs"][-6].header.stamp  # five updates back, at least
    res = ask(past)
    assert res.found and res.beliefs.lag >= 5 and res.beliefs.header.stamp == past
    # Its lag counts the tracker's updates from the stamp to the newest one it incorporated
    # (0.5 s apart unless the observation node skipped a frame: the updates' own stamps).
    newest = to_sec(res.beliefs.observation_stamp)
    assert harness.spin_until(
        lambda: newest in [to_sec(m.header.stamp) for m in rec.msgs["/beliefs"]]
    )
    updates = [to_sec(m.header.stamp) for m in rec.msgs["/beliefs"]]
    assert updates.index(newest) - updates.index(to_sec(past)) == res.beliefs.lag
    assert [b.entity_id for b in res.beliefs.beliefs] == ids
    for b in res.beliefs.beliefs:
        assert sum(b.region_probabilities) == pytest.approx(1.0)
    assert not ask(to_time(0.0)).found  # before the first update


def test_tracker_refuses_an_unknown_filter_type(context):
    with pytest.raises(
        ParameterError, match=r"'filter_type' = 'kalman' is not one of \{region, bootstrap\}"
    ):
        TrackerNode(
            context=context, parameter_overrides=[Parameter("filter_type", value="kalman")]
        )


@pytest.mark.parametrize(
    "name,value,expected",
    [
        ("relaxation_s", 0.0, "'relaxation_s' = 0.0 is out of range (0.0, 1000000.0]"),
        ("particles_per_entity", 5, "'particles_per_entity' = 5 is out of range [10, 1000000]"),
        ("resample_threshold", float("nan"), "'resample_threshold' = nan is out of range [0.0"),
    ],
)
def test_tracker_refuses_parameters_outside_the_filter_configs_ranges(
    context, name, value, expected
):
    with pytest.raises(ParameterError) as err:
        TrackerNode(context=context, parameter_overrides=[Parameter(name, value=value)])
    assert expected in str(err.value)


def tracker_with_office(harness, source_name):
    """A tracker of 100 particles per entity that got the default office over DDS from a node
    ``source_name`` of this test, and that node."""
    from errand_ros import graph
    from office_sim import make_world

    w = make_world("default", seed=0)
    tracker = harness.add(
        TrackerNode(
            context=harness.context,
            parameter_overrides=[Parameter("particles_per_entity", value=100)],
        )
    )
    source = harness.add(rclpy.create_node(source_name, context=harness.context))
    office_pub = source.create_publisher(OfficeMap, "/office", graph.LATCHED)
    office_pub.publish(office_msg(w, to_time(0.0)))
    assert harness.spin_until(lambda: tracker.tracker is not None)
    return tracker, source, w


def test_tracker_warns_and_survives_bad_observations(harness):
    """/office and four observations over DDS (one publisher, reliable: in order): one older than
    the last is dropped, one with a NaN rejected, and the tracker carries on."""
    from errand_interfaces.msg import Detection

    tracker, source, w = tracker_with_office(harness, "observation_source")
    obs_pub = source.create_publisher(EntityObservations, "/observations", 10)
    assert tracker.tracker.ids == [e.id for e in w.office.entities]
    assert tracker.tracker.regions.names == tuple(w.region_names)
    assert harness.spin_until(lambda: obs_pub.get_subscription_count() == 1)

    def obs(t, x=1.0):
        m = EntityObservations()
        m.header.stamp = to_time(t)
        m.angle_min, m.angle_increment, m.range_max_m = -0.5, 0.016, 4.0
        m.visible_ranges = [2.0] * 64
        m.sigma_along_m, m.sigma_across_m, m.miss_probability = 0.15, 0.08, 0.1
        m.detections = [
            Detection(entity_id="bob", x=x, y=1.0, bearing_rad=0.0),
            Detection(entity_id="nobody", x=1.0, y=1.0, bearing_rad=0.0),
        ]
        return m

    obs_pub.publish(obs(1.0))
    obs_pub.publish(obs(0.5))  # older: dropped and counted
    obs_pub.publish(obs(1.5, x=float("nan")))  # rejected with the reason
    obs_pub.publish(obs(2.0))
    assert harness.spin_until(lambda: tracker.tracker.last_t == 2.0)
    assert tracker.tracker.stale_dropped == 1 and tracker.tracker.rejected == 1
    assert tracker._pub.count == 2  # beliefs for 1.0 and 2.0 only


def test_picked_up_and_delivered_objects_are_flagged_in_the_beliefs(harness):
    from errand_interfaces.msg import RobotEvent
    from errand_ros import graph

    tracker, source, _ = tracker_with_office(harness, "event_source")
    events = source.create_publisher(RobotEvent, "/robot/events", 100)
    obs_pub = source.create_publisher(EntityObservations, "/observations", 10)
    beliefs = []
    graph.subscribe(source, "/beliefs", beliefs.append)
    assert harness.spin_until(lambda: events.get_subscription_count() == 1)
    events.publish(RobotEvent(type=RobotEvent.PICKED_UP, object_id="mug"))  # stamped 0
    events.publish(RobotEvent(type=RobotEvent.DELIVERED, object_id="book", person_id="bob"))
    # Applied at the first observation stamped at or after them.
    assert harness.spin_until(lambda: tracker.tracker.pending_events == 2)
    assert not tracker.tracker.held.any()
    m = EntityObservations()
    m.header.stamp = to_time(1.0)
    m.angle_min, m.angle_increment, m.range_max_m = -0.5, 0.016, 4.0
    m.visible_ranges = [2.0] * 64
    m.sigma_along_m, m.sigma_across_m, m.miss_probability = 0.15, 0.08, 0.1
    assert harness.spin_until(lambda: obs_pub.get_subscription_count() == 1)
    obs_pub.publish(m)
    assert harness.spin_until(lambda: len(beliefs) == 1)
    flags = {b.entity_id: (b.held, b.delivered) for b in beliefs[0].beliefs}
    assert flags["mug"] == (True, False) and flags["book"] == (False, True)
    assert flags["alice"] == (False, False)
