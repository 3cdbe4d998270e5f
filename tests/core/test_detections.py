"""A detector's labelled detections as observations (errand.observation.detections): the map
frame, the model's covariance, the view and what cuts it, and the same content as the depth
path gives for the same scene."""

import math

import numpy as np
import pytest

from errand.observation import (
    EntityInfo,
    ObservationModel,
    detect,
    log_likelihood_not_observed,
)
from errand.observation.detections import (
    CameraView,
    LabelledDetection,
    observe_detections,
    ray_ranges,
    view_fov,
)
from office_sim.sensors import cast

MODEL = ObservationModel(0.15, 0.08, 0.1, 0.02)
ENTITIES = [EntityInfo("alice", 1, 0.25), EntityInfo("mug", 2, 0.1)]
VIEW = CameraView(fov_rad=math.radians(60.0), range_max_m=4.0, beams=64, min_score=0.5)
#: A 10 m x 6 m room, and a wall across it at x = 6.
BOX = np.array([[0, 0, 10, 0], [10, 0, 10, 6], [10, 6, 0, 6], [0, 6, 0, 0], [6, 0, 6, 6.0]])


def observe(dets, pose=(1.0, 2.0, 0.3), walls=None, view=VIEW):
    return observe_detections(
        dets, camera_pose=np.array(pose), view=view, entities=ENTITIES, model=MODEL, walls=walls
    )


@pytest.mark.parametrize("pose", [(1.0, 2.0, 0.3), (-3.0, 0.5, -2.8), (0.0, 0.0, math.pi)])
def test_a_detection_goes_to_the_map_frame_with_the_models_covariance(pose):
    obs = observe([LabelledDetection("alice", 0.9, 2.0, 0.5)], pose)
    (d,) = obs.detections
    x, y, h = pose
    assert (d.x, d.y) == pytest.approx(
        (x + 2.0 * math.cos(h) - 0.5 * math.sin(h), y + 2.0 * math.sin(h) + 0.5 * math.cos(h))
    )
    assert d.entity_id == "alice" and d.label == 1 and not d.false_positive
    assert d.range_m == pytest.approx(math.hypot(2.0, 0.5))
    assert d.bearing_rad == pytest.approx(h + math.atan2(0.5, 2.0))
    # The bearing is the ray's from the camera to the measurement, its covariance the model's.
    assert math.atan2(d.y - y, d.x - x) == pytest.approx(
        math.atan2(math.sin(d.bearing_rad), math.cos(d.bearing_rad))
    )
    np.testing.assert_allclose(d.covariance, MODEL.covariance(d.bearing_rad))
    assert obs.outside_view == 0 and obs.dropped == {"low_score": 0, "unknown": 0, "duplicate": 0}


def test_a_range_and_bearing_is_the_same_detection_as_its_position():
    rb = LabelledDetection.from_range_bearing("mug", 0.8, 2.5, -0.2)
    xy = LabelledDetection("mug", 0.8, 2.5 * math.cos(-0.2), 2.5 * math.sin(-0.2))
    a, b = observe([rb]).detections[0], observe([xy]).detections[0]
    assert (a.x, a.y, a.range_m, a.bearing_rad) == pytest.approx(
        (b.x, b.y, b.range_m, b.bearing_rad)
    )


def test_low_scores_unknown_labels_and_duplicates_are_dropped():
    obs = observe(
        [
            LabelledDetection("alice", 0.6, 2.0, 0.0),
            LabelledDetection("alice", 0.95, 3.0, 0.1),  # the best of alice's kept
            LabelledDetection("alice", 0.7, 1.0, 0.0),
            LabelledDetection("mug", 0.2, 1.0, 0.3),  # below min_score
            LabelledDetection("bob", 0.99, 1.0, 0.0),  # not in the office
        ]
    )
    assert [(d.entity_id, round(d.range_m, 6)) for d in obs.detections] == [
        ("alice", round(math.hypot(3.0, 0.1), 6))
    ]
    assert obs.dropped == {"low_score": 1, "unknown": 1, "duplicate": 2}


def test_a_detection_outside_the_view_is_kept_and_counted():
    obs = observe(
        [LabelledDetection("alice", 0.9, 5.0, 0.0), LabelledDetection("mug", 0.9, 0.5, 2.0)]
    )
    assert len(obs.detections) == 2 and obs.outside_view == 2


def test_the_view_tiles_the_cameras_fov_out_to_its_range():
    fov = view_fov(np.array([1.0, 2.0, 0.3]), VIEW)
    b = fov.beam_bearings()
    assert fov.num_beams == 64 and fov.angle_increment == pytest.approx(VIEW.fov_rad / 64)
    # Beam wedges of +-inc/2 cover exactly [h - fov/2, h + fov/2].
    assert b[0] - fov.angle_increment / 2 == pytest.approx(0.3 - VIEW.fov_rad / 2)
    assert b[-1] + fov.angle_increment / 2 == pytest.approx(0.3 + VIEW.fov_rad / 2)
    np.testing.assert_allclose(fov.visible, 4.0)
    assert fov.polygon().shape == (65, 2)
    ahead = np.array([1.0 + 3.9 * math.cos(0.3), 2.0 + 3.9 * math.sin(0.3)])
    aside = np.array([1.0 + 2.0 * math.cos(0.3 + 0.6), 2.0 + 2.0 * math.sin(0.3 + 0.6)])
    assert fov.contains(ahead) and not fov.contains(aside)


@pytest.mark.parametrize("pose", [(5.0, 3.0, 0.0), (1.0, 1.0, 0.7), (9.0, 5.0, -2.5)])
def test_walls_cut_the_view_where_the_simulators_rays_end(pose):
    pose = np.array(pose)
    fov = view_fov(pose, VIEW, BOX)
    ranges, _ = cast(pose[:2], fov.beam_bearings(), BOX, np.zeros((0, 2)), np.zeros(0), 4.0)
    np.testing.assert_allclose(fov.visible, np.where(np.isfinite(ranges), ranges, 4.0))
    if pose[0] == 5.0:  # facing the wall 1 m ahead: nothing beyond it is in view
        assert fov.visible.max() < 1.2
        assert not fov.contains(np.array([7.0, 3.0]))


def test_no_negative_information_leaks_through_a_wall():
    """An entity not detected is less likely where the camera looked, and as likely as before
    behind the wall it looked at."""
    obs = observe([], pose=(5.0, 3.0, 0.0), walls=BOX)
    ll = log_likelihood_not_observed(np.array([[5.8, 3.0], [7.0, 3.0]]), obs.fov, MODEL)
    assert ll[0] < np.log(0.5) and ll[1] == pytest.approx(0.0, abs=1e-9)


def test_a_detected_entity_hides_what_is_behind_it():
    obs = observe([LabelledDetection("alice", 0.9, 2.0, 0.0)], pose=(0.0, 0.0, 0.0))
    fov = obs.fov
    assert fov.contains(np.array([1.5, 0.0]))
    assert not fov.contains(np.array([3.0, 0.0]))  # behind alice
    assert fov.contains(np.array([3.0, 1.0]))  # beside her
    shadowed = np.abs(fov.beam_bearings()) <= math.atan2(0.25, 2.0)
    assert shadowed.any()
    np.testing.assert_allclose(fov.visible[shadowed], 1.75)
    np.testing.assert_allclose(fov.visible[~shadowed], 4.0)


def test_the_detections_give_what_the_depth_path_gives_for_the_same_scene():
    """The same person seen by the depth path (a labelled scan, nearly noiseless) and reported by
    a detector at her true place: the same entity, position, covariance, and about the same view
    (the depth camera's beams differ a little in their bearings)."""
    pose = np.array([1.0, 2.0, 0.3])
    truth = np.array([3.5, 2.9])
    quiet = ObservationModel(1e-4, 1e-4, 0.0, 0.0)
    beams = 401
    inc = VIEW.fov_rad / (beams - 1)  # the simulator's depth camera: beams at both ends
    angles = -VIEW.fov_rad / 2 + inc * np.arange(beams)
    ranges, hit = cast(pose[:2], pose[2] + angles, BOX, truth[None], np.array([0.25]), 4.0)
    labels = np.where(hit >= 0, 1, 0)
    (depth,), depth_fov = detect(
        ranges, labels, sensor_pose=pose, angle_min=angles[0], angle_increment=inc,
        range_max=4.0, entities=ENTITIES, model=quiet, rng=np.random.default_rng(0),
    )  # fmt: skip
    c, s = math.cos(pose[2]), math.sin(pose[2])
    rel = truth - pose[:2]
    cam = LabelledDetection("alice", 0.9, c * rel[0] + s * rel[1], -s * rel[0] + c * rel[1])
    obs = observe_detections(
        [cam], camera_pose=pose, view=CameraView(beams=beams), entities=ENTITIES, model=quiet,
        walls=BOX,
    )  # fmt: skip
    (det,) = obs.detections
    assert (det.entity_id, det.label) == (depth.entity_id, depth.label)
    assert (det.x, det.y) == pytest.approx((depth.x, depth.y), abs=0.01)
    assert det.range_m == pytest.approx(depth.range_m, abs=0.01)
    np.testing.assert_allclose(det.covariance, depth.covariance, atol=1e-9)
    rng = np.random.default_rng(1)
    points = pose[:2] + rng.uniform(-4.5, 4.5, size=(4000, 2))
    agree = obs.fov.contains(points) == depth_fov.contains(points)
    assert agree.mean() > 0.99


@pytest.mark.parametrize(
    "kwargs,match",
    [
        ({"fov_rad": 0.0}, r"fov_rad=0.0 is out of range \(0, 3.14159\]"),
        ({"range_max_m": -1.0}, "range_max_m=-1.0 is out of range"),
        ({"beams": 0}, r"beams=0 is out of range \[1, 4096\]"),
        ({"min_score": 1.5}, r"min_score=1.5 is out of range \[0, 1\]"),
    ],
)
def test_a_camera_view_refuses_a_value_outside_its_range(kwargs, match):
    with pytest.raises(ValueError, match=match):
        CameraView(**kwargs)


def test_rays_with_no_walls_reach_their_range():
    np.testing.assert_allclose(ray_ranges(np.zeros(2), np.linspace(0, 1, 5), 3.0, None), 3.0)
