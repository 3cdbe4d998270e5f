"""The beliefs as a MarkerArray (errand_ros/convert/marker_msgs.py) and tracker_node's
/beliefs/markers."""

import numpy as np
import pytest
from errand_interfaces.msg import EntityObservations
from nodeutil import Recorder
from rclpy.parameter import Parameter
from visualization_msgs.msg import Marker, MarkerArray

from errand_ros.convert.belief_msgs import belief_array_msg
from errand_ros.convert.marker_msgs import BeliefMarkers, ellipse
from errand_ros.convert.office_msgs import office_msg
from errand_ros.convert.stamps_frames import to_time


@pytest.fixture(scope="module")
def office():
    from office_sim import make_world

    return office_msg(make_world("default", seed=0), to_time(0.0))


def beliefs(office, t=1.0, delivered=(), spread=0.3, rng=None):
    """Every entity's belief: P = 0.7 on a region of its own, its 20 particles around that
    region's mean."""
    rng = rng or np.random.default_rng(0)
    ids = [e.id for e in office.entities]
    names = [r.name for r in office.regions]
    n_e, n_r = len(ids), len(names)
    p = np.full((n_e, n_r), 0.3 / (n_r - 1))
    means = np.array([[r.mean_x, r.mean_y] for r in office.regions])
    xy = np.zeros((n_e, 20, 2))
    for e in range(n_e):
        p[e, e % n_r] = 0.7
        xy[e] = means[e % n_r] + rng.normal(0.0, spread, (20, 2))
    region = np.tile(np.arange(n_e)[:, None] % n_r, (1, 20))
    return belief_array_msg(
        stamp=to_time(t), newest=to_time(t), lag=0, ids=ids, names=names, probabilities=p,
        subsample=(xy, region, np.full((n_e, 20), 1 / 20)),
        delivered=np.array([i in delivered for i in ids]),
    )  # fmt: skip


def by_key(array: MarkerArray) -> dict:
    return {(m.ns, m.id): m for m in array.markers}


def test_every_entity_is_drawn_in_the_map_frame_with_stable_ids_and_a_label(office):
    draw = BeliefMarkers(office)
    first, second = draw(beliefs(office, 1.0)), draw(beliefs(office, 2.0))
    ids = [e.id for e in office.entities]
    # the first clears what an earlier tracker left on screen
    assert first.markers[0].action == Marker.DELETEALL
    first.markers = first.markers[1:]
    for array in (first, second):
        keys = [(m.ns, m.id) for m in array.markers]
        assert len(keys) == len(set(keys))  # one marker per namespace and id
        assert all(m.header.frame_id == "map" and m.action == Marker.ADD for m in array.markers)
    assert by_key(first).keys() == by_key(second).keys()  # the same markers, replaced in place
    m = by_key(second)
    assert second.markers[0].header.stamp == to_time(2.0)
    assert len([k for k in m if k[0] == "region_names"]) == len(office.regions)
    assert len(m["doors", 0].points) == 2 * len(office.doors)
    # 24 segments of two points for each region's outline
    assert len(m["regions", 0].points) == 48 * len(office.regions)
    for i, eid in enumerate(ids):
        region = office.regions[i % len(office.regions)]
        assert m["label", i].text == f"{eid}: {region.name} 0.70"
        assert len(m["particles", i].points) == 20
        mean = m["mean", i].pose.position
        assert np.hypot(mean.x - region.mean_x, mean.y - region.mean_y) < 0.3
        assert m["spread", i].type == Marker.LINE_STRIP and len(m["spread", i].points) == 25
    colours = {(m["mean", i].color.r, m["mean", i].color.g, m["mean", i].color.b)
               for i in range(len(ids))}  # fmt: skip
    assert len(colours) == len(ids)  # a colour per entity


def test_a_delivered_entity_is_deleted_once(office):
    draw = BeliefMarkers(office)
    draw(beliefs(office, 1.0))
    gone = office.entities[2].id
    after = draw(beliefs(office, 2.0, delivered=(gone,)))
    deletes = [(m.ns, m.id) for m in after.markers if m.action == Marker.DELETE]
    assert sorted(deletes) == sorted((ns, 2) for ns in ("particles", "mean", "spread", "label"))
    assert ("label", 2) not in {(m.ns, m.id) for m in after.markers if m.action == Marker.ADD}
    later = draw(beliefs(office, 3.0, delivered=(gone,)))
    assert not [m for m in later.markers if m.action == Marker.DELETE]


def test_with_no_particles_an_entity_is_its_label_at_its_likeliest_region(office):
    draw = BeliefMarkers(office)
    draw(beliefs(office, 1.0))
    bare = beliefs(office, 2.0)
    for b in bare.beliefs:
        b.particle_x, b.particle_y, b.particle_weight, b.particle_region = [], [], [], []
    m = draw(bare).markers
    label = next(x for x in m if (x.ns, x.id) == ("label", 3))
    region = office.regions[3 % len(office.regions)]
    assert (label.pose.position.x, label.pose.position.y) == (region.mean_x, region.mean_y)
    gone = sorted(x.ns for x in m if x.id == 3 and x.action == Marker.DELETE)
    assert gone == ["mean", "particles", "spread"]


def test_the_spread_is_the_two_sigma_ellipse():
    pts = ellipse((1.0, 2.0), [4.0, 0.0, 0.0, 1.0])
    assert np.allclose(pts[0], pts[-1])
    r = np.hypot((pts[:, 0] - 1.0) / 4.0, (pts[:, 1] - 2.0) / 2.0)  # 2 sigma: 4 m and 2 m
    assert np.allclose(r, 1.0)


def nothing_seen(t: float) -> EntityObservations:
    """An observation at sim ``t`` of an empty field of view."""
    m = EntityObservations()
    m.header.stamp = to_time(t)
    m.angle_min, m.angle_increment, m.range_max_m = -0.5, 0.016, 4.0
    m.visible_ranges = [2.0] * 64
    m.sigma_along_m, m.sigma_across_m, m.miss_probability = 0.15, 0.08, 0.1
    return m


def test_the_tracker_publishes_markers_every_period_of_sim_time(harness):
    from test_tracker_node import tracker_with_office

    tracker, source, w = tracker_with_office(harness, "marker_source")
    rec = harness.add(Recorder(harness.context, [("/beliefs/markers", MarkerArray, 10)]))
    obs_pub = source.create_publisher(EntityObservations, "/observations", 10)
    assert harness.spin_until(lambda: obs_pub.get_subscription_count() == 1)
    assert harness.spin_until(lambda: tracker._pub_markers.get_subscription_count() == 1)
    assert tracker.config.markers_period_s == 1.0
    for t in (1.0, 1.5, 2.0, 2.5, 3.2):
        obs_pub.publish(nothing_seen(t))
    assert harness.spin_until(lambda: tracker.tracker.last_t == 3.2)
    assert harness.spin_until(lambda: len(rec.msgs["/beliefs/markers"]) == 3)
    stamps = [a.markers[0].header.stamp for a in rec.msgs["/beliefs/markers"]]
    assert stamps == [to_time(1.0), to_time(2.0), to_time(3.2)]
    labels = [m for m in rec.msgs["/beliefs/markers"][-1].markers if m.ns == "label"]
    assert len(labels) == len(w.office.entities)


def test_a_markers_period_out_of_range_is_refused_by_name(harness):
    from errand_ros.nodes.tracker_node import TrackerNode
    from errand_ros.params.descriptors import ParameterError

    with pytest.raises(ParameterError, match="markers_period_s"):
        TrackerNode(context=harness.context,
                    parameter_overrides=[Parameter("markers_period_s", value=-1.0)])  # fmt: skip


def decision(qs, chosen, regions=("kitchen", "office_a_desk", "corridor_east")):
    from errand_interfaces.msg import ActionValue, PolicyDecision, RobotCommand

    msg = PolicyDecision()
    msg.header.stamp = to_time(5.0)
    msg.candidates = [ActionValue(action=RobotCommand(type=RobotCommand.PICK_UP, region=r,
                                                      object_id="mug"), q=q)
                      for r, q in zip(regions, qs)]  # fmt: skip
    msg.chosen_index = chosen
    return msg


def test_a_decision_is_drawn_as_its_choice_and_runner_up(office):
    from errand_ros.convert.marker_msgs import decision_markers

    names = [r.name for r in office.regions]
    means = np.array([[r.mean_x, r.mean_y] for r in office.regions])
    robot = np.array([1.0, 2.0])
    regions = (names[0], names[3], names[5])
    m = by_key(decision_markers(decision([-40.0, float("nan"), -20.0], 0, regions), names, means,
                                robot))  # fmt: skip
    assert all(x.header.frame_id == "map" and x.action == Marker.ADD for x in m.values())
    assert m["chosen", 0].type == Marker.ARROW
    start, end = m["chosen", 0].points
    assert (start.x, start.y) == (1.0, 2.0) and (end.x, end.y) == tuple(means[0])
    assert m["chosen_label", 0].text == f"chosen: PICK_UP mug @ {names[0]} (-40.0)"
    # the best other by score, the unsearched (NaN) one passed over
    assert m["runner_up_label", 0].text == f"runner-up: PICK_UP mug @ {names[5]} (-20.0)"
    only = decision_markers(decision([-3.0], 0, regions), names, means, robot)
    assert sorted((x.ns, x.action) for x in only.markers if x.ns.startswith("runner_up")) == [
        ("runner_up", Marker.DELETE), ("runner_up_label", Marker.DELETE)]  # fmt: skip


def test_errand_bag_markers_draws_what_is_on_screen_at_a_time(office, tmp_path, capsys):
    from rclpy.serialization import serialize_message

    from errand.bags import BagWriter
    from errand_ros.command_line.bag_cli import add_parsers
    from errand_ros.command_line.marker_png import live

    draw = BeliefMarkers(office)
    gone = office.entities[1].id
    arrays = [draw(beliefs(office, 1.0)), draw(beliefs(office, 2.0, delivered=(gone,)))]
    bag = tmp_path / "run"
    with BagWriter(bag) as w:
        w.add_topic("/beliefs/markers", "visualization_msgs/msg/MarkerArray")
        w.add_topic("/scan", "sensor_msgs/msg/LaserScan")
        for i, a in enumerate(arrays, start=1):
            w.write("/beliefs/markers", serialize_message(a), i * 1_000_000_000)
    # the second array's DELETEs take the delivered entity off the screen
    assert len(live(arrays)) == len(live(arrays[:1])) - 4
    import argparse

    ap = argparse.ArgumentParser()
    add_parsers(ap.add_subparsers(dest="cmd"), argparse.HelpFormatter)
    for at, n in ((1.5, len(live(arrays[:1]))), (None, len(live(arrays)))):
        out = tmp_path / f"at{at}.png"
        a = ap.parse_args(["bag", "markers", str(bag), "-o", str(out)]
                          + (["--at", str(at)] if at is not None else []))  # fmt: skip
        assert a.fn(a) == 0
        assert f"wrote {out}: {n} markers" in capsys.readouterr().out
        assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    a = ap.parse_args(["bag", "markers", str(bag), "--at", "0.5"])
    assert a.fn(a) == 1
    assert "no /beliefs/markers or /policy/markers in" in capsys.readouterr().err


def test_a_stop_has_no_arrow_and_an_unsearched_candidate_is_no_runner_up(office):
    from errand_interfaces.msg import RobotCommand

    from errand_ros.convert.marker_msgs import decision_markers

    names = [r.name for r in office.regions]
    means = np.array([[r.mean_x, r.mean_y] for r in office.regions])
    d = decision([-5.0, float("nan")], 0, (names[0], names[1]))
    d.candidates[0].action = RobotCommand(type=RobotCommand.STOP)
    m = decision_markers(d, names, means, np.array([3.0, 1.0])).markers
    label = next(x for x in m if x.ns == "chosen_label")
    assert label.text == "chosen: STOP (-5.0)"
    assert (label.pose.position.x, label.pose.position.y) == (3.0, 1.0)
    assert {(x.ns, x.action) for x in m if x.action == Marker.DELETE} == {
        ("chosen", Marker.DELETE), ("runner_up", Marker.DELETE),
        ("runner_up_label", Marker.DELETE)}  # fmt: skip


def test_a_deleteall_clears_only_its_own_topics_markers(office):
    from errand_ros.convert.marker_msgs import decision_markers
    from errand_ros.command_line.marker_png import live

    names = [r.name for r in office.regions]
    means = np.array([[r.mean_x, r.mean_y] for r in office.regions])
    policy = decision_markers(decision([-5.0, -6.0], 0, (names[0], names[1])), names, means,
                              np.array([1.0, 1.0]))  # fmt: skip
    # a tracker that restarted: its first array clears its own markers, not the policy's
    restarted = BeliefMarkers(office)(beliefs(office, 3.0))
    shown = live([("/policy/markers", policy), ("/beliefs/markers", restarted)])
    assert ("/policy/markers", "chosen", 0) in shown
    assert ("/beliefs/markers", "label", 0) in shown


def test_a_markers_period_of_zero_draws_every_update(harness):
    from test_tracker_node import tracker_with_office

    tracker, source, _ = tracker_with_office(harness, "every_source")
    tracker.config = type(tracker.config)(**{**tracker.config.__dict__, "markers_period_s": 0.0})
    sent = []
    tracker._pub_markers.publish = sent.append
    for t in (1.0, 1.2, 1.4):
        tracker._on_observations(nothing_seen(t))
    assert len(sent) == 3


def test_the_robots_planned_path_is_a_route_deleted_once_it_stands(office):
    from geometry_msgs.msg import PoseStamped
    from nav_msgs.msg import Path

    draw = BeliefMarkers(office)
    assert ("route", 0) not in by_key(draw(beliefs(office, 1.0)))  # no plan yet
    plan = Path()
    plan.header.frame_id = "map"
    for x, y in ((1.0, 1.0), (2.0, 1.5), (3.0, 3.0)):
        pose = PoseStamped()
        pose.pose.position.x, pose.pose.position.y = x, y
        plan.poses.append(pose)
    draw.plan = plan
    route = by_key(draw(beliefs(office, 2.0)))[("route", 0)]
    assert (route.type, route.action, route.header.frame_id) == (Marker.LINE_STRIP, Marker.ADD,
                                                                 "map")  # fmt: skip
    assert [(p.x, p.y) for p in route.points] == [(1.0, 1.0), (2.0, 1.5), (3.0, 3.0)]
    draw.plan = Path()  # the robot stands
    gone = by_key(draw(beliefs(office, 3.0)))[("route", 0)]
    assert gone.action == Marker.DELETE
    assert ("route", 0) not in by_key(draw(beliefs(office, 4.0)))  # deleted once
