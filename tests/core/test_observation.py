"""The observation model of thesis 7.3: detection statistics, and Eq. 7.1 / 7.2 against Monte
Carlo."""

import numpy as np
import pytest
from simworld import make_box_world

from errand.headless.tracking_run import observe
from errand.observation import (
    EntityInfo,
    FieldOfView,
    ObservationModel,
    fov_mass,
    log_likelihood_not_observed,
    log_likelihood_observed,
    log_tail_probability,
)
from office_sim.sensors import depth_config

MODEL = ObservationModel(
    sigma_along_m=0.15, sigma_across_m=0.06, miss_probability=0.2, false_positive_rate=0.0
)


def sensor_world():
    w = make_box_world(depth=depth_config(num_beams=401, noise_std_m=0.0), person_step_std_m=0.0)
    w.set_robot_pose([1.0, 2.0, 0.3])
    w.place_entity("alice", [4.0, 3.2])
    w.place_entity("cup", [0.5, 5.5])  # behind: not in view
    w.place_entity("pen", [0.5, 0.5])
    return w


def entities(w):
    return [EntityInfo(e.id, e.label, e.radius_m) for e in w.office.entities]


def run_detector(w, model, n, rng):
    """The detections of ``n`` depth scans (the camera does not move and has no noise), as the
    headless runner makes them (errand.headless.tracking_run.observe)."""
    infos = entities(w)
    return [observe(w, infos, model, rng)[0] for _ in range(n)]


def test_detection_errors_have_the_configured_covariance(rng):
    w = sensor_world()
    scans = run_detector(w, MODEL, 6000, rng)
    dets = [d for s in scans for d in s]
    assert {d.entity_id for d in dets} == {"alice"}
    truth = np.array([4.0, 3.2])
    cam = w.camera_pose()
    theta = np.arctan2(*(truth - cam[:2])[::-1])
    err = np.array([[d.x, d.y] for d in dets]) - truth
    c, s = np.cos(theta), np.sin(theta)
    along, across = err @ [c, s], err @ [-s, c]
    assert along.std() == pytest.approx(MODEL.sigma_along_m, rel=0.06)
    assert across.std() == pytest.approx(MODEL.sigma_across_m, rel=0.06)
    assert abs(np.corrcoef(along, across)[0, 1]) < 0.05
    assert abs(along.mean()) < 0.02 and abs(across.mean()) < 0.01
    # The reported covariance is Sigma_obs rotated to the ray.
    np.testing.assert_allclose(
        dets[0].covariance, MODEL.covariance(dets[0].bearing_rad), atol=1e-12
    )
    # Misses at the configured rate.
    assert len(dets) / len(scans) == pytest.approx(1 - MODEL.miss_probability, abs=0.02)


def test_false_positives_arrive_at_the_configured_rate_inside_the_view(rng):
    w = sensor_world()
    model = ObservationModel(0.15, 0.06, 0.0, false_positive_rate=0.5)
    fps = [d for scan in run_detector(w, model, 4000, rng) for d in scan if d.false_positive]
    assert len(fps) / 4000 == pytest.approx(0.5, rel=0.08)


FOV_ANGLE = np.deg2rad(60)


def camera_fov():
    """A 60 degree view out to 3 m, with a wall 1.2 m away over beams 20-29 (an occluder)."""
    vis = np.full(64, 3.0)
    vis[20:30] = 1.2
    return FieldOfView.from_scan([0.0, 0.0, 0.2], vis, -FOV_ANGLE / 2, FOV_ANGLE / 63, 4.0)


POINTS = [
    (2.0, 0.6),
    (2.9, 0.6),
    (1.0, 0.7),
    (1.6, 1.0),
    (1.3, -0.3),
    (1.6, 0.1),
    (0.9, 0.1),
    (5.0, 0.0),
    (-1.0, 0.0),
    (2.5, -1.2),
    (1.25, 0.15),
]


@pytest.mark.parametrize("xy", POINTS)
def test_not_observed_likelihood_eq_7_1_agrees_with_monte_carlo(xy, rng):
    fov = camera_fov()
    x = np.array(xy, dtype=float)
    theta = np.arctan2(x[1] - fov.y, x[0] - fov.x)
    z = rng.multivariate_normal(x, MODEL.covariance(theta), 200_000)
    p_inside = fov.contains(z).mean()  # MC: measurement lands in the unoccluded view
    mass = fov_mass(x[None], fov, MODEL)[0]
    assert mass == pytest.approx(p_inside, abs=0.012)
    lik = np.exp(log_likelihood_not_observed(x[None], fov, MODEL)[0])
    assert lik == pytest.approx(1 - (1 - MODEL.miss_probability) * p_inside, abs=0.012)


def test_not_observed_likelihood_is_vectorised_and_bounded(rng):
    fov = camera_fov()
    pts = rng.uniform(-4, 4, (5000, 2))
    ll = log_likelihood_not_observed(pts, fov, MODEL)
    assert ll.shape == (5000,) and np.all(ll <= 0) and np.all(np.isfinite(ll))
    assert np.exp(ll).min() >= MODEL.miss_probability - 1e-9
    single = np.array([log_likelihood_not_observed(p[None], fov, MODEL)[0] for p in pts[:50]])
    np.testing.assert_allclose(ll[:50], single)


@pytest.mark.parametrize(
    "offset", [(0.0, 0.0), (0.1, 0.02), (-0.2, 0.05), (0.05, -0.12), (0.3, 0.1)]
)
def test_observed_likelihood_eq_7_2_agrees_with_monte_carlo(offset, rng):
    theta = 0.7
    z = np.array([2.0, 1.5])
    c, s = np.cos(theta), np.sin(theta)
    rot = np.array([[c, -s], [s, c]])
    x = z - rot @ np.array(offset)  # particle whose ray-frame error to z is `offset`
    e = rng.multivariate_normal(
        [0, 0], np.diag([MODEL.sigma_along_m**2, MODEL.sigma_across_m**2]), 400_000
    )
    mc = np.mean((np.abs(e[:, 0]) >= abs(offset[0])) & (np.abs(e[:, 1]) >= abs(offset[1])))
    tail = np.exp(log_tail_probability(x[None], z, theta, MODEL)[0])
    assert tail == pytest.approx(mc, abs=0.004)
    model = ObservationModel(0.15, 0.06, 0.2, false_positive_rate=0.3)
    lik = np.exp(log_likelihood_observed(x[None], z, theta, model, num_entities=3)[0])
    assert lik == pytest.approx(0.8 * mc + 0.1, abs=0.004)


def test_observed_likelihood_peaks_at_the_detection_and_stays_finite_far_away():
    z = np.array([2.0, 1.0])
    pts = np.array([[2.0, 1.0], [2.1, 1.0], [2.5, 1.5], [50.0, -40.0]])
    ll = log_likelihood_observed(pts, z, 0.4, ObservationModel(false_positive_rate=0.0))
    assert ll[0] == pytest.approx(np.log(0.9)) and np.all(np.diff(ll) < 0)
    assert np.all(np.isfinite(ll))


def test_field_of_view_polygon_and_contains():
    fov = camera_fov()
    poly = fov.polygon()
    assert poly.shape == (65, 2) and np.allclose(poly[0], [0, 0])
    assert fov.contains(np.array([[1.0, 0.2], [2.0, 0.2], [-1.0, 0.0], [3.5, 0.6]])).tolist() == [
        True,
        False,
        False,
        False,
    ]
