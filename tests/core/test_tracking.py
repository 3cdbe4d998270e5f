"""errand.tracking: per-region resampling, propagation, detections, negative information,
smoothing, bad input. Interface tests run on both filter types."""

import numpy as np
import pytest
from simworld import CONFIG

from errand.headless import office_models, run_tracking
from errand.headless.tracking_run import log_loss
from errand.observation import Detection, FieldOfView, ObservationModel
from errand.tracking import (
    BootstrapFilter,
    EntityPrior,
    Evidence,
    FilterConfig,
    RegionFilter,
    RegionSet,
    Tracker,
    TrackerObservation,
    make_filter,
    systematic_rows,
)
from office_sim import SimConfig, make_world
from office_sim.commands import MOVE_TO, Command

KINDS = ["region", "bootstrap"]
#: How much livelier than the default office people are in the smoothing runs (P^POWER).
POWER = 2
REGIONS = RegionSet(
    ("a", "b", "c"),
    np.array([[1.0, 1.0], [5.0, 1.0], [3.0, 5.0]]),
    np.array([np.diag([0.1, 0.1]), np.diag([0.2, 0.05]), np.diag([0.05, 0.2])]),
)
P = np.array([[0.90, 0.07, 0.03], [0.05, 0.90, 0.05], [0.10, 0.10, 0.80]])
MODEL = ObservationModel(0.15, 0.08, 0.1, 0.0)


def entity(prior=(1 / 3, 1 / 3, 1 / 3), transition=P, eid="p"):
    return EntityPrior(eid, np.array(prior, dtype=float), np.array(transition, dtype=float), 1.0)


def det(eid, x, y, bearing_rad):
    """A detection of ``eid`` at (x, y), seen along ``bearing_rad``."""
    return Detection(eid, 1, x, y, MODEL.covariance(bearing_rad), 1.0, bearing_rad)


def blind_fov():
    """A field of view that sees nothing (no negative information)."""
    return FieldOfView(0.0, 0.0, 0.0, -0.5, 1.0 / 63, np.zeros(64))


def looking_at(xy, heading, reach=4.0):
    return FieldOfView(
        float(xy[0]), float(xy[1]), heading, -np.pi / 6, np.pi / 3 / 63, np.full(64, reach)
    )


def test_systematic_resampling_draws_each_index_floor_or_ceil_of_n_w(rng):
    w = rng.dirichlet(np.ones(50), size=4)
    idx = systematic_rows(w, rng)
    for row, ws in zip(idx, w):
        counts = np.bincount(row, minlength=50)
        assert np.all(np.abs(counts - 50 * ws) < 1.0 + 1e-9)


def test_per_region_resampling_leaves_every_region_total_weight_unchanged(rng):
    f = RegionFilter(
        REGIONS,
        [entity(), entity((0.2, 0.5, 0.3))],
        FilterConfig(600, resample_threshold=1.0),
        rng,
    )
    f.logw = np.log(rng.dirichlet(np.ones(f.logw[0].size), size=2).reshape(f.logw.shape))
    before = f.region_probabilities().copy()
    f.resample()
    np.testing.assert_allclose(f.region_probabilities(), before, rtol=1e-12)
    # Every region's particles are now equally weighted.
    w = np.exp(f.logw)
    for e in range(2):
        for r in range(3):
            seg = w[e, f.region[e] == r]
            np.testing.assert_allclose(seg, seg[0], rtol=1e-12)


def test_resampling_a_region_whose_mass_has_all_but_underflowed_keeps_it_finite(rng):
    """A region ruled out for a long time: its particles' weights are at the edge of underflow
    (one of them the smallest double, the rest 0). Sharing that mass equally among the region's
    particles underflows in linear space (mass / size = 0: log(0)); in log space it stays."""
    f = RegionFilter(REGIONS, [entity()], FilterConfig(300, resample_threshold=0.5), rng)
    b = np.flatnonzero(f.region[0] == 1)
    logw = np.full((1, 300), np.log(1 / 200))
    logw[0, b] = -np.inf
    logw[0, b[0]] = np.log(5e-324)  # the smallest positive double
    f.logw = logw
    with np.errstate(divide="raise"):  # log(0) raises instead of warning
        f.resample()
    assert np.all(np.isfinite(f.logw[0, b]))
    # The region keeps its mass, equally shared (in log space; per particle it underflows).
    np.testing.assert_allclose(f.logw[0, b], np.log(5e-324) - np.log(b.size))


def test_resampling_happens_only_where_the_region_weight_variance_calls_for_it(rng):
    f = RegionFilter(REGIONS, [entity()], FilterConfig(300, resample_threshold=0.5), rng)
    a, b = f.region[0] == 0, f.region[0] == 1
    n = int(b.sum())
    logw = np.full((1, 300), np.log(1 / 300))
    heavy = np.flatnonzero(b)[0]
    logw[0, heavy] += 8.0  # region b degenerate, a and c uniform
    f.logw = logw - np.log(np.exp(logw).sum())
    xy_a, xy_heavy = f.xy[0, a].copy(), f.xy[0, heavy].copy()
    f.resample()
    np.testing.assert_array_equal(f.xy[0, a], xy_a)  # a untouched
    copies = np.all(f.xy[0, b] == xy_heavy, axis=1).sum()
    share = np.exp(8.0) / (np.exp(8.0) + n - 1)
    assert abs(copies - n * share) < 1.0  # b resampled: the heavy particle n * w times


@pytest.mark.parametrize("kind", KINDS)
def test_without_observations_region_marginals_follow_the_transition_model(kind, rng):
    prior = np.array([0.7, 0.2, 0.1])
    f = make_filter(kind, REGIONS, [entity(prior)], FilterConfig(6000), rng)
    expected = prior.copy()
    p_half = entity().transition_for(0.5)
    for _ in range(12):
        f.step(0.5, Evidence(blind_fov(), MODEL))
        expected = expected @ p_half
    got = f.region_probabilities()[0]
    if kind == "region":
        np.testing.assert_allclose(got, expected, atol=1e-12)  # exact propagation
    else:
        np.testing.assert_allclose(got, expected, atol=4 * np.sqrt(0.25 / 6000) + 0.01)
    np.testing.assert_allclose(expected, prior @ np.linalg.matrix_power(P, 6), atol=1e-9)


@pytest.mark.parametrize("kind", KINDS)
def test_without_observations_positions_relax_to_the_region_gaussians(kind, rng):
    ident = np.eye(3)
    f = make_filter(
        kind, REGIONS, [entity((1.0, 0.0, 0.0), ident)], FilterConfig(3000, relaxation_s=2.0), rng
    )
    xy, reg, w = f.particles()
    a = reg[0] == 0
    xy[0, a] += np.array([0.6, -0.4])  # displaced from the region
    for _ in range(40):
        f.step(0.5, Evidence(blind_fov(), MODEL))
    xy, reg, w = f.particles()
    sel = (reg[0] == 0) & (w[0] > 0)
    pts, ws = xy[0, sel], w[0, sel] / w[0, sel].sum()
    mean = ws @ pts
    cov = (pts - mean).T @ ((pts - mean) * ws[:, None])
    np.testing.assert_allclose(mean, REGIONS.means[0], atol=0.03)
    np.testing.assert_allclose(cov, REGIONS.covariances[0], atol=0.02)


@pytest.mark.parametrize("kind", KINDS)
def test_a_detection_concentrates_mass_on_the_right_region(kind, rng):
    tr = Tracker(REGIONS, [entity(transition=np.eye(3))], kind, FilterConfig(900), rng=rng)
    z = REGIONS.means[1] + [0.05, -0.02]
    res = tr.process(
        TrackerObservation(
            0.0, looking_at([5.0, 4.0], -np.pi / 2), MODEL, (det("p", z[0], z[1], -np.pi / 2),)
        )
    )
    assert res.probabilities[0, 1] > 0.97
    assert tr.last_seen[0] == 0.0


@pytest.mark.parametrize("kind", KINDS)
def test_a_long_look_at_an_empty_region_drains_it(kind, rng):
    tr = Tracker(REGIONS, [entity((0.5, 0.5, 0.0), np.eye(3))], kind, FilterConfig(900), rng=rng)
    fov = looking_at([1.0, 3.5], -np.pi / 2)  # looking down at region a from 2.5 m
    history = []
    for i in range(20):
        history.append(tr.process(TrackerObservation(0.5 * i, fov, MODEL)).probabilities[0, 0])
    assert history[0] < 0.15 and history[-1] < 1e-6
    assert np.all(np.diff(history) <= 1e-12)
    assert tr.filter.region_probabilities()[0, 1] > 1 - 1e-6


@pytest.mark.parametrize("kind", KINDS)
def test_smoothed_and_subsampled_outputs_have_the_interface_shape(kind, rng):
    f = make_filter(kind, REGIONS, [entity(), entity((0, 1, 0))], FilterConfig(300, lag=4), rng)
    for _ in range(5):
        f.step(0.5, Evidence(blind_fov(), MODEL))
    for k in range(1, 5):
        sm = f.smoothed(k)
        assert sm.shape == (2, 3) and np.allclose(sm.sum(axis=1), 1.0)
    with pytest.raises(ValueError, match="lag k=5 is out of range"):
        f.smoothed(5)
    xy, reg, w = f.subsample(50)
    assert xy.shape == (2, 50, 2) and reg.shape == (2, 50) and np.allclose(w.sum(axis=1), 1.0)
    assert f.region_probabilities().shape == (2, 3)


def sim_records(seed, duration_s, kinds=KINDS, particles=300, lags=(2, 4), walk_speed_mps=1.0):
    # Livelier people (transition matrices P^POWER), so that regions change during the run.
    w = make_world(
        "default", seed=seed, config_dir=CONFIG, liveliness=POWER,
        config=SimConfig(walk_speed_mps=walk_speed_mps),
    )  # fmt: skip
    regions, priors, infos = office_models(w.office)
    rng = np.random.default_rng(seed)
    trackers = {
        k: Tracker(
            regions,
            priors,
            k,
            FilterConfig(particles, lag=max(lags)),
            rng=np.random.default_rng(seed + 100),
        )
        for k in kinds
    }
    names = w.region_names
    state = {"i": 0}

    def patrol(world):
        state["i"] += 1
        world.command(
            Command(MOVE_TO, state["i"], region=names[rng.integers(len(names))], duration_s=40.0)
        )

    return run_tracking(
        w, trackers, infos, ObservationModel(), rng, duration_s, on_idle=patrol, lags=lags
    )


@pytest.mark.parametrize("kind", KINDS)
def test_smoothed_marginals_beat_filtered_ones_on_log_loss_over_seeded_runs(kind):
    """Where the world moves as the model says (people walk at 5 m/s, the most the simulator
    allows, so a walk between regions is over within about one update: nearly the model's
    teleport), smoothing must help. At 1 m/s it does not, measurably (README "Tracker")."""
    gains = {2: [], 4: []}
    for seed in (1, 2, 3):
        rec = sim_records(seed, 300.0, kinds=[kind], walk_speed_mps=5.0)
        for k in gains:
            sm = rec.smoothed[kind][k][k:]  # about update i - k
            fl = rec.filtered[kind][:-k]  # filtered at update i - k
            truth = rec.truth[:-k]
            gains[k].append(log_loss(fl, truth).mean() - log_loss(sm, truth).mean())
    for k, g in gains.items():
        assert np.mean(g) > 0, (k, g)


def test_an_unknown_entity_is_ignored_with_one_warning(rng):
    tr = Tracker(REGIONS, [entity()], "region", FilterConfig(300), rng=rng)
    r1 = tr.process(TrackerObservation(0.0, blind_fov(), MODEL, (det("ghost", 1.0, 1.0, 0.0),)))
    r2 = tr.process(TrackerObservation(0.5, blind_fov(), MODEL, (det("ghost", 1.0, 1.0, 0.0),)))
    assert r1.warnings == ["ignoring detections of unknown entity 'ghost'"] and r2.warnings == []
    np.testing.assert_allclose(
        r2.probabilities[0], np.array([1 / 3] * 3) @ entity().transition_for(0.5), atol=1e-12
    )


def test_an_observation_older_than_the_last_is_dropped_and_counted(rng):
    tr = Tracker(REGIONS, [entity()], "region", FilterConfig(300), rng=rng)
    tr.process(TrackerObservation(2.0, blind_fov(), MODEL))
    assert tr.process(TrackerObservation(1.5, blind_fov(), MODEL)) is None
    assert tr.process(TrackerObservation(2.0, blind_fov(), MODEL)) is None
    assert tr.stale_dropped == 2 and tr.last_t == 2.0


@pytest.mark.parametrize(
    "bad,reason",
    [
        (dict(t=np.nan), "time is not finite"),
        (dict(detections=(det("p", np.inf, 1.0, 0.0),)), "detection of 'p' is not finite"),
        (dict(fov=FieldOfView(0.0, np.nan, 0.0, -0.5, 0.01, np.ones(64))), "sensor pose"),
        (dict(fov=FieldOfView(0.0, 0.0, 0.0, -0.5, 0.01, np.full(64, np.nan))), "visible ranges"),
    ],
)
def test_nan_or_infinite_values_are_rejected(rng, bad, reason):
    tr = Tracker(REGIONS, [entity()], "region", FilterConfig(300), rng=rng)
    before = tr.filter.region_probabilities().copy()
    obs = dict(t=1.0, fov=blind_fov(), model=MODEL, detections=())
    obs.update(bad)
    with pytest.raises(ValueError, match=reason):
        tr.process(TrackerObservation(**obs))
    assert tr.rejected == 1 and tr.last_t is None
    np.testing.assert_array_equal(tr.filter.region_probabilities(), before)


@pytest.mark.parametrize("kind", KINDS)
def test_when_every_weight_underflows_the_filter_reseeds_from_the_prior(kind, rng):
    model = ObservationModel(
        0.05, 0.05, 0.0, 0.0
    )  # no false positives: nothing explains a far detection
    prior = (0.6, 0.4, 0.0)
    tr = Tracker(REGIONS, [entity(prior, np.eye(3))], kind, FilterConfig(300), rng=rng)
    res = tr.process(TrackerObservation(0.0, blind_fov(), model, (det("p", 40.0, -30.0, 0.0),)))
    assert res.reseeded == ["p"] and "re-seeded from its prior" in res.warnings[0]
    assert np.all(np.isfinite(res.probabilities))
    np.testing.assert_allclose(res.probabilities[0], prior, atol=0.08)


def test_filter_types_and_config_are_validated(rng):
    with pytest.raises(ValueError, match="filter type 'kalman' is not one of region, bootstrap"):
        make_filter("kalman", REGIONS, [entity()], FilterConfig(), rng)
    with pytest.raises(ValueError, match="particles_per_entity=5 is out of range"):
        FilterConfig(5)
    with pytest.raises(ValueError, match="transition_matrix rows must be distributions"):
        EntityPrior("x", np.array([1.0, 0, 0]), np.ones((3, 3)), 1.0)
    assert isinstance(
        make_filter("bootstrap", REGIONS, [entity()], FilterConfig(), rng), BootstrapFilter
    )


def test_region_filter_spends_its_particles_on_reachable_regions_only(rng):
    ident = np.eye(3)
    f = RegionFilter(
        REGIONS,
        [entity((0.5, 0.5, 0.0), ident), entity((0.0, 0.0, 1.0), P)],
        FilterConfig(301),
        rng,
    )
    assert f.particles()[0].shape == (2, 301, 2)
    assert sorted(set(f.region[0])) == [0, 1]  # c is unreachable for the first entity
    assert sorted(set(f.region[1])) == [0, 1, 2]
    assert np.bincount(f.region[1]).tolist() == [101, 100, 100]


@pytest.mark.parametrize("kind", KINDS)
def test_the_display_subsample_does_not_change_the_beliefs(kind):
    """Two trackers on the same seed and observations, showing 5 or 500 particles per entity
    between updates, give bit-identical beliefs."""
    entities = [entity(), entity((0.2, 0.5, 0.3), eid="q")]
    trackers = [
        Tracker(REGIONS, entities, kind, FilterConfig(300), rng=np.random.default_rng(3))
        for _ in range(2)
    ]
    z = REGIONS.means[1] + [0.05, -0.02]
    for i in range(12):
        dets = (det("p", z[0], z[1], -np.pi / 2),) if i % 3 == 0 else ()
        obs = TrackerObservation(0.5 * i, looking_at([5.0, 4.0], -np.pi / 2), MODEL, dets)
        results = [tr.process(obs).probabilities for tr in trackers]
        np.testing.assert_array_equal(results[0], results[1])
        for tr, n in zip(trackers, (5, 500)):
            tr.filter.subsample(n)
    np.testing.assert_array_equal(trackers[0].filter.smoothed(3), trackers[1].filter.smoothed(3))


def test_a_tracker_needs_an_explicit_generator():
    with pytest.raises(TypeError, match="rng"):
        Tracker(REGIONS, [entity()], "region", FilterConfig(300))


@pytest.mark.parametrize("kind", KINDS)
def test_a_held_object_is_not_pushed_anywhere_by_negative_information(kind):
    """An object picked up is with the robot: the camera, which looks straight at the region the
    object was believed in and sees nothing there, leaves its belief exactly where it was, while
    the same evidence drains that region for an object that is not held."""
    fixed = np.eye(3)
    entities = [entity((0.0, 0.9, 0.1), fixed, "cup"), entity((0.0, 0.9, 0.1), fixed, "pen")]
    tr = Tracker(REGIONS, entities, kind, FilterConfig(600), rng=np.random.default_rng(4))
    fov = looking_at([5.0, 3.0], -np.pi / 2)  # region b at (5, 1), 2 m ahead, nothing seen
    first = tr.process(TrackerObservation(0.0, blind_fov(), MODEL)).probabilities
    assert tr.picked_up("cup") and not tr.picked_up("nobody")
    for i in range(1, 10):
        res = tr.process(TrackerObservation(0.5 * i, fov, MODEL, (det("cup", 5.0, 1.0, -1.57),)))
    np.testing.assert_allclose(res.probabilities[0], first[0], atol=1e-12)  # held: unmoved
    assert res.probabilities[1, 1] < 0.2  # not held: the empty view drained region b
    assert tr.held[0] and not tr.delivered[0]
    assert tr.delivered_to("cup") and tr.delivered[0] and not tr.held[0]


def test_a_tracker_started_late_learns_what_the_robot_holds_and_handed_over_from_its_report():
    fixed = np.eye(3)
    entities = [entity((0.0, 0.9, 0.1), fixed, e) for e in ("cup", "pen", "key")]
    tr = Tracker(REGIONS, entities, "region", FilterConfig(300), rng=np.random.default_rng(4))
    assert tr.robot_reported(["cup"], ["pen", "nobody"]) == ["cup", "pen"]
    assert list(tr.held) == [True, False, False] and list(tr.delivered) == [False, True, False]
    assert tr.robot_reported(["cup"], ["pen"]) == []  # known already: nothing changes
    tr.process(TrackerObservation(1.0, blind_fov(), MODEL))
    tr.delivered_to("cup", t=2.0)  # an event still to apply is not overridden by a report
    assert tr.robot_reported(["cup"], []) == [] and tr.pending_events == 1
    tr.process(TrackerObservation(2.5, blind_fov(), MODEL))
    assert tr.delivered[0] and not tr.held[0]


@pytest.mark.parametrize("kind", KINDS)
def test_smoothed_at_a_past_stamp_is_the_fixed_lag_marginal_of_the_update_then(kind, rng):
    tr = Tracker(REGIONS, [entity()], kind, FilterConfig(300, lag=4), rng=rng)
    assert tr.smoothed_at(1.0) is None  # nothing processed yet
    for i in range(1, 7):  # updates at 0.5 ... 3.0, one detection in region b at 1.5
        dets = (det("p", 5.0, 1.0, 0.0),) if i == 3 else ()
        tr.process(TrackerObservation(0.5 * i, blind_fov(), MODEL, dets))
    now = tr.smoothed_at(3.0)
    np.testing.assert_array_equal(now["p"], tr.filter.region_probabilities()[0])
    np.testing.assert_array_equal(tr.smoothed_at(3.2)["p"], now["p"])  # after the last update
    # The decision at 1.7 s was made on the update of 1.5 s; three updates came after it.
    np.testing.assert_array_equal(tr.smoothed_at(1.7)["p"], tr.filter.smoothed(3)[0])
    np.testing.assert_array_equal(tr.smoothed_at(1.5)["p"], tr.filter.smoothed(3)[0])
    assert tr.smoothed_at(1.0)["p"] is not None  # 4 updates back: the lag's edge
    assert tr.smoothed_at(0.9) is None  # older than the lag covers


@pytest.mark.parametrize("kind", KINDS)
def test_an_object_put_down_is_believed_where_it_was_put_and_is_searched_for_again(kind):
    fixed = np.eye(3)
    cup = entity((0.0, 0.9, 0.1), fixed, "cup")
    tr = Tracker(REGIONS, [cup], kind, FilterConfig(600), rng=np.random.default_rng(4))
    tr.process(TrackerObservation(0.0, blind_fov(), MODEL))
    tr.picked_up("cup", 0.5)
    tr.process(TrackerObservation(1.0, blind_fov(), MODEL))
    assert tr.held[0]
    assert tr.placed("cup", "c", 1.5)
    assert not tr.placed("nobody", "c", 1.5)
    assert tr.held[0] and tr.pending_events == 1  # applied at the next observation
    res = tr.process(TrackerObservation(2.0, blind_fov(), MODEL))
    assert not tr.held[0] and not tr.delivered[0]
    assert res.probabilities[0, 2] == pytest.approx(1.0, abs=1e-9)
    # Not held any more: a detection of it counts again (a held object's is a false one).
    fov = looking_at([3.0, 3.0], np.pi / 2)
    tr.process(TrackerObservation(2.5, fov, MODEL, (det("cup", 3.0, 5.0, np.pi / 2),)))
    assert tr.last_seen[0] == 2.5


@pytest.mark.parametrize("kind", KINDS)
def test_an_object_given_back_is_believed_where_its_prior_says_and_is_searched_for_again(kind):
    cup = entity((0.0, 0.9, 0.1), np.eye(3), "cup")
    tr = Tracker(REGIONS, [cup], kind, FilterConfig(3000), rng=np.random.default_rng(4))
    tr.process(TrackerObservation(0.0, blind_fov(), MODEL))
    tr.picked_up("cup", 0.2)
    tr.placed("cup", "c", 0.4)  # all its belief in c
    tr.delivered_to("cup", 0.6)
    tr.process(TrackerObservation(1.0, blind_fov(), MODEL))
    assert tr.delivered[0]
    assert tr.returned("cup", 1.5) and not tr.returned("nobody", 1.5)
    assert tr.delivered[0] and tr.pending_events == 1  # applied at the next observation
    res = tr.process(TrackerObservation(2.0, blind_fov(), MODEL))
    assert not tr.held[0] and not tr.delivered[0]
    np.testing.assert_allclose(res.probabilities[0], [0.0, 0.9, 0.1], atol=0.03)


def test_an_object_put_down_where_its_prior_cannot_reach_is_reseeded_with_a_warning():
    cup = entity((0.0, 0.9, 0.1), np.eye(3), "cup")
    tr = Tracker(REGIONS, [cup], "region", FilterConfig(300), rng=np.random.default_rng(4))
    tr.process(TrackerObservation(0.0, blind_fov(), MODEL))
    tr.placed("cup", "a", 0.5)
    res = tr.process(TrackerObservation(1.0, blind_fov(), MODEL))
    assert any("'cup' was put down in region 'a'" in w for w in res.warnings)
    np.testing.assert_allclose(res.probabilities[0], [0.0, 0.9, 0.1], atol=1e-9)


def test_a_tracker_started_late_frees_what_it_held_once_the_robot_no_longer_does():
    tr = Tracker(REGIONS, [entity((0.0, 0.9, 0.1), np.eye(3), "cup")], "region",
                 FilterConfig(300), rng=np.random.default_rng(4))  # fmt: skip
    assert tr.robot_reported(["cup"], []) == ["cup"] and tr.held[0]
    assert tr.robot_reported([], []) == ["cup"] and not tr.held[0] and not tr.delivered[0]
