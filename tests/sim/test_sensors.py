"""Ray casting against analytic distances; the laser's CCW beam order; depth labels."""

import numpy as np
import pytest
from simworld import make_box_world

from office_sim.sensors import cast, depth_config, laser_config, scan

BOX_WALLS = np.array([[0, 0, 6, 0], [6, 0, 6, 6], [6, 6, 0, 6], [0, 6, 0, 0]], dtype=float)


def box_distance(x, y, angles, size=6.0):
    """Distance from (x, y) inside [0, size]^2 to its boundary along each direction."""
    c, s = np.cos(angles), np.sin(angles)
    with np.errstate(divide="ignore"):
        tx = np.where(c > 0, (size - x) / c, np.where(c < 0, -x / c, np.inf))
        ty = np.where(s > 0, (size - y) / s, np.where(s < 0, -y / s, np.inf))
    return np.minimum(tx, ty)


@pytest.mark.parametrize("x,y", [(3.0, 3.0), (1.0, 4.5), (5.5, 0.7)])
def test_raycasts_equal_analytic_distances_in_a_known_room(x, y):
    angles = np.linspace(-np.pi, np.pi, 720, endpoint=False)
    ranges, hit = cast(np.array([x, y]), angles, BOX_WALLS, np.zeros((0, 2)), np.zeros(0), 20.0)
    np.testing.assert_allclose(ranges, box_distance(x, y, angles), atol=1e-9)
    assert np.all(hit == -1)


def test_raycast_hits_a_circle_at_the_analytic_distance():
    centre, radius = np.array([4.0, 3.5]), 0.3
    origin = np.array([1.0, 3.0])
    ang = np.arctan2(*(centre - origin)[::-1])
    offsets = np.linspace(-0.05, 0.05, 11)
    ranges, hit = cast(origin, ang + offsets, BOX_WALLS, centre[None], np.array([radius]), 20.0)
    d = np.array([np.cos(ang + offsets), np.sin(ang + offsets)]).T
    oc = centre - origin
    b = d @ oc
    expected = b - np.sqrt(b * b - (oc @ oc - radius**2))
    np.testing.assert_allclose(ranges, expected, atol=1e-9)
    assert np.all(hit == 0)


def test_beyond_range_max_is_inf():
    ranges, _ = cast(
        np.array([0.5, 3.0]), np.array([0.0, np.pi]), BOX_WALLS, np.zeros((0, 2)), np.zeros(0), 2.0
    )
    assert np.isinf(ranges[0]) and ranges[1] == pytest.approx(0.5)


def test_laser_beams_are_counter_clockwise_from_minus_pi():
    cfg = laser_config(360, 20.0, 0.0)
    a = cfg.angles()
    assert a[0] == pytest.approx(-np.pi)
    assert np.all(np.diff(a) > 0)
    assert cfg.angle_increment_rad == pytest.approx(2 * np.pi / 360)
    assert a[-1] == pytest.approx(cfg.angle_max_rad) and cfg.angle_max_rad < np.pi
    # A robot facing +x near the south wall: the short return is at -pi/2 (its right, REP-103),
    # the beam a quarter turn counter-clockwise from the front points north (+y).
    ranges, _ = scan(
        cfg, np.array([3.0, 0.5, 0.0]), BOX_WALLS, np.zeros((0, 2)), np.zeros(0), np.zeros(0), None
    )
    assert ranges[int(np.argmin(ranges))] == pytest.approx(0.5)
    assert a[int(np.argmin(ranges))] == pytest.approx(-np.pi / 2)
    assert ranges[270] == pytest.approx(5.5)  # +pi/2: north wall
    # Turned to face north, the south wall is behind: beam 0 (-pi) sees it.
    ranges, _ = scan(
        cfg,
        np.array([3.0, 0.5, np.pi / 2]),
        BOX_WALLS,
        np.zeros((0, 2)),
        np.zeros(0),
        np.zeros(0),
        None,
    )
    assert ranges[0] == pytest.approx(0.5)


def test_depth_scan_labels_the_entity_it_sees_and_zero_for_walls():
    world = make_box_world(depth=depth_config(num_beams=129, noise_std_m=0.0))
    world.set_robot_pose([2.0, 3.0, 0.0])
    world.place_entity("alice", [3.5, 3.0])
    ranges, labels = world.depth_scan()
    alice = world.office.entity("alice").label
    mid = len(ranges) // 2
    assert labels[mid] == alice
    assert ranges[mid] == pytest.approx(3.5 - 0.25 - 2.1, abs=1e-6)  # camera 0.1 m ahead
    assert labels[0] == 0 and labels[-1] == 0


def test_range_noise_has_the_configured_std(rng):
    cfg = laser_config(360, 20.0, 0.05)
    ranges = np.stack(
        [
            scan(
                cfg,
                np.array([3.0, 3.0, 0.0]),
                BOX_WALLS,
                np.zeros((0, 2)),
                np.zeros(0),
                np.zeros(0),
                rng,
            )[0]
            for _ in range(200)
        ]
    )
    truth = box_distance(3.0, 3.0, cfg.angles())
    err = ranges - truth
    assert abs(err.mean()) < 0.003
    assert err.std() == pytest.approx(0.05, rel=0.03)
