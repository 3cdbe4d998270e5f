"""Smoothed Sarsa (thesis 6.2, Algorithm 3): the delayed backup on smoothed states, k = 0 as plain
Sarsa, semi-MDP discounting; and the belief features."""

from dataclasses import replace

import numpy as np
import pytest

from errand.policy import MOVE_TO, Action, PolicyState
from errand.policy.features import FEATURES
from errand.policy.sarsa import SarsaConfig, SarsaPolicy, SmoothedSarsa


def state(t, p0):
    return PolicyState(t, np.zeros(2), ("a", "b"), np.zeros((2, 2)), {"x": [p0, 1 - p0]}, (), ())


def featurize(s, a, candidates=()):
    return np.array([1.0, s.beliefs["x"][0]])


ACT = Action(MOVE_TO, "a")


def test_three_decisions_with_k_1_against_a_hand_computed_example():
    # Filtered P(x in a) at the decisions: 0.2, 0.6, 0.5; smoothed (what the tracker says later
    # about those stamps): 0.9, 0.7, 0.4. Rewards -10 (over 10 s), 0 (5 s), -5 (5 s, to the end).
    smoothed = {0.0: {"x": [0.9, 0.1]}, 10.0: {"x": [0.7, 0.3]}, 15.0: {"x": [0.4, 0.6]}}
    cfg = SarsaConfig(k=1, alpha=0.5, gamma=0.9, state_mode="belief")
    learner = SmoothedSarsa(featurize, np.zeros(2), cfg)
    assert learner.decided(state(0.0, 0.2), ACT, 0.0, 0.0, smoothed.get) == []
    assert learner.decided(state(10.0, 0.6), ACT, -10.0, 10.0, smoothed.get) == []  # waits k=1
    (d0,) = learner.decided(state(15.0, 0.5), ACT, 0.0, 5.0, smoothed.get)
    # Backup of decision 0 at decision 2: phi0 = [1, 0.9], phi1 = [1, 0.7], w = 0.
    assert d0 == pytest.approx(-10.0)
    w = 0.5 * -10.0 * np.array([1.0, 0.9]) / (1 + 1 + 0.81)
    np.testing.assert_allclose(learner.weights, w)
    d1, d2 = learner.end(-5.0, 5.0, smoothed.get)
    # Decision 1: target 0 + 0.9^5 * w.[1, 0.4]; decision 2 (terminal): target -5.
    delta1 = 0.9**5 * (w @ [1.0, 0.4]) - w @ [1.0, 0.7]
    assert d1 == pytest.approx(delta1)
    w = w + 0.5 * delta1 * np.array([1.0, 0.7]) / (1 + 1 + 0.49)
    delta2 = -5.0 - w @ [1.0, 0.4]
    assert d2 == pytest.approx(delta2)
    w = w + 0.5 * delta2 * np.array([1.0, 0.4]) / (1 + 1 + 0.16)
    np.testing.assert_allclose(learner.weights, w)
    np.testing.assert_allclose(w, [-2.168680, -1.668513], atol=1e-6)  # worked by hand
    # On the instantaneous (filtered) beliefs the same decisions give other weights.
    plain = SmoothedSarsa(featurize, np.zeros(2), cfg)
    for t, p, r, dt in ((0.0, 0.2, 0.0, 0.0), (10.0, 0.6, -10.0, 10.0), (15.0, 0.5, 0.0, 5.0)):
        plain.decided(state(t, p), ACT, r, dt, None)
    plain.end(-5.0, 5.0, None)
    assert not np.allclose(plain.weights, learner.weights)


def test_k_0_is_plain_sarsa_on_the_filtered_beliefs():
    rng = np.random.default_rng(4)
    ps, rs, dts = rng.uniform(size=12), rng.normal(-5, 3, size=12), rng.uniform(1, 30, size=12)
    cfg = SarsaConfig(k=0, alpha=0.3, gamma=0.98, state_mode="belief")
    learner = SmoothedSarsa(featurize, np.array([0.5, -1.0]), cfg)
    smoothed = {}  # never consulted with k = 0 ...
    t = 0.0
    for i in range(12):
        learner.decided(state(t, ps[i]), ACT, rs[i - 1] if i else 0.0, dts[i - 1] if i else 0.0,
                        lambda ts: smoothed[ts])  # fmt: skip  # ... a lookup would fail
        t += dts[i]
    learner.end(rs[-1], dts[-1], lambda ts: smoothed[ts])
    # Sarsa, written out: w += a (r + g^dt w.phi' - w.phi) phi / (1 + |phi|^2).
    w = np.array([0.5, -1.0])
    for i in range(12):
        phi = np.array([1.0, ps[i]])
        nxt = 0.0 if i == 11 else 0.98 ** dts[i] * (w @ [1.0, ps[i + 1]])
        w = w + 0.3 * (rs[i] + nxt - w @ phi) * phi / (1 + phi @ phi)
    np.testing.assert_allclose(learner.weights, w)


def test_the_discount_is_gamma_to_the_elapsed_sim_seconds():
    cfg = SarsaConfig(k=0, alpha=1.0, gamma=0.9, state_mode="belief")
    for dt in (1.0, 7.5, 30.0):
        learner = SmoothedSarsa(lambda s, a, c: np.array([1.0]), np.array([2.0]), cfg)
        learner.decided(state(0.0, 0.5), ACT, 0.0, 0.0, None)
        (delta,) = learner.decided(state(dt, 0.5), ACT, 1.0, dt, None)
        assert delta == pytest.approx(1.0 + 0.9**dt * 2.0 - 2.0)


def test_the_most_likely_state_mode_backs_up_on_certainty():
    cfg = SarsaConfig(k=0, alpha=1.0, gamma=1.0)  # most_likely, the thesis' choice
    seen = []
    learner = SmoothedSarsa(
        lambda s, a, c: seen.append(s.beliefs["x"]) or np.zeros(2), np.zeros(2), cfg
    )
    learner.decided(state(0.0, 0.3), ACT, 0.0, 0.0, None)
    np.testing.assert_array_equal(seen[-1], [0.0, 1.0])


@pytest.mark.parametrize(
    "bad,match",
    [
        (dict(k=-1), "k=-1"),
        (dict(alpha=0.0), "alpha=0.0"),
        (dict(gamma=1.5), "gamma=1.5"),
        (dict(state_mode="mean"), "state_mode='mean'"),
        (dict(act_min=1.5), "act_min=1.5"),
    ],
)
def test_bad_configuration_is_refused_with_the_reason(bad, match):
    with pytest.raises(ValueError, match=match):
        SarsaConfig(**bad)


def toy_geometry():
    """Two 4 m rooms side by side, a wall at x = 4 with a door at y 0-1; a region in each."""
    from errand.policy.features import OfficeGeometry

    regions = [("a", (2.0, 2.0), np.eye(2) * 0.05), ("b", (6.0, 2.0), np.eye(2) * 0.05)]
    walls = [(4.0, 1.0, 4.0, 4.0), (0, 0, 8, 0), (8, 0, 8, 4), (8, 4, 0, 4), (0, 4, 0, 0)]
    return OfficeGeometry.build(regions, walls, [(0, 1, 5.5)], camera_range_m=4.0)


def test_the_geometry_has_path_distances_and_visibility_through_walls():
    geo = toy_geometry()
    np.testing.assert_allclose(geo.path, [[0.0, 5.5], [5.5, 0.0]])
    assert geo.visibility[0, 0] == 1.0 and geo.visibility[0, 1] == 0.0  # 4 m, through the wall
    # From the doorway both regions are in sight; the nearer route is taken.
    np.testing.assert_allclose(geo.distance_from([4.0, 0.5]), np.hypot(2.0, 1.5), rtol=1e-9)
    np.testing.assert_allclose(geo.distance_from([1.0, 2.0]), [1.0, 6.5])


def test_features_of_a_pick_up_read_the_belief_the_map_and_the_task():
    from errand.policy import DELIVER, MOVE_TO, PICK_UP, TaskView
    from errand.policy.features import FEATURES, features

    geo = toy_geometry()
    tasks = (TaskView(1, "mug", "ann", 5.0), TaskView(2, "pen", "ann", 2.0))
    s = PolicyState(0.0, np.array([1.0, 2.0]), ("a", "b"), geo.means,
                    {"mug": np.array([0.25, 0.75]), "pen": np.array([1.0, 0.0]),
                     "ann": np.array([0.5, 0.5])}, (), tasks)  # fmt: skip
    f = dict(zip(FEATURES, features(s, Action(PICK_UP, "b", "mug", task_id=1), geo)))
    assert f["bias"] == 1 and f["pick_up"] == 1 and f["move"] == 0 and f["deliver"] == 0
    assert f["p_entity"] == f["p_entity_act"] == 0.75
    assert f["distance"] == pytest.approx(0.65)  # 6.5 m
    assert f["p_over_distance"] == pytest.approx(0.75 / 1.65)
    assert f["priority"] == 0.5 and f["holding"] == 0.0
    assert f["info_entity"] == pytest.approx(0.75)  # b sees all of b, none of a
    assert f["info_tasks"] == pytest.approx((0.75 + 0.0) / 2)
    assert f["others_waiting"] == pytest.approx(0.1)
    # the search features: the belief-weighted travel (1 m to a, 6.5 m to b), the spread of
    # mug's belief, the expected distance from b to ann (5.5 m to a, 0 to b), what a failed
    # pick-up costs, and what is seen on the way a -> b (a's view of a, b's of b: all of mug's
    # mass)
    assert f["expected_distance"] == pytest.approx(0.25 * 0.1 + 0.75 * 0.65)
    assert f["entropy"] == pytest.approx(-(0.25 * np.log(0.25) + 0.75 * np.log(0.75)) / np.log(2))
    assert f["pair_distance"] == pytest.approx(0.5 * 0.55)
    assert f["fail_cost"] == pytest.approx(0.25 * 1.65)
    assert f["info_route"] == pytest.approx(1.0)
    # a move there: no failure to pay for; holding mug: no delivery leg still to go
    g = dict(zip(FEATURES, features(s, Action(MOVE_TO, "b", task_id=1), geo)))
    assert g["fail_cost"] == 0.0 and g["pair_distance"] == pytest.approx(0.275)
    held = PolicyState(0.0, s.robot_xy, s.region_names, s.region_means, s.beliefs, ("mug",),
                       tasks)  # fmt: skip
    h = dict(zip(FEATURES, features(held, Action(DELIVER, "a", "mug", "ann", task_id=1), geo)))
    assert h["pair_distance"] == 0.0 and h["entropy"] == pytest.approx(1.0)
    assert h["p_entity"] == 0.5 and h["fail_cost"] == pytest.approx(0.5 * 1.1)


def test_act_min_offers_an_act_only_on_a_firm_belief_or_where_the_robot_stands():
    from errand.policy import PICK_UP, TaskView

    geo = toy_geometry()
    tasks = (TaskView(1, "mug", "ann", 5.0),)
    # The robot in a (1 m from its mean); mug at 0.4 in a, 0.6 in b.
    beliefs = {"mug": np.array([0.4, 0.6]), "ann": np.array([0.5, 0.5])}
    s = PolicyState(0.0, np.array([1.0, 2.0]), ("a", "b"), geo.means, beliefs, (), tasks)

    def keys(cfg):
        return {(a.type, a.region) for a in SarsaPolicy(geo, None, cfg).candidates(s)}

    every = {(PICK_UP, "a"), (MOVE_TO, "b"), (PICK_UP, "b")}  # no move to where it stands
    assert keys(SarsaConfig()) == every
    assert keys(SarsaConfig(act_min=0.5)) == every  # a: it stands there; b: 0.6 >= 0.5
    assert keys(SarsaConfig(act_min=0.7)) == {(PICK_UP, "a"), (MOVE_TO, "b")}  # b: look first
    # A weights file's trained.act_min is the policy's; none is 0.
    assert SarsaConfig.of_weights({"act_min": 0.7}).act_min == 0.7
    assert SarsaConfig.of_weights({}).act_min == 0.0


def test_route_regret_is_what_serving_the_task_first_adds_to_the_best_belief_route():
    """Robot in a (1 m from its mean, 6.5 m from b's); mug in b and pen in a, both for ann in b.
    Pen first: 1 + 5.5 (pen to ann) + 0 (mug is where ann is) = 6.5 m; mug first: 6.5 + 0 +
    5.5 (back to a) + 5.5 = 17.5 m: mug's regret 11 m, 1.1 units."""
    from errand.policy import DELIVER, MOVE_TO, PICK_UP, TaskView
    from errand.policy.features import FEATURES, features

    geo = toy_geometry()
    tasks = (TaskView(1, "mug", "ann", 5.0), TaskView(2, "pen", "ann", 2.0))
    beliefs = {"mug": np.array([0.1, 0.9]), "pen": np.array([0.8, 0.2]),
               "ann": np.array([0.3, 0.7])}  # fmt: skip
    s = PolicyState(0.0, np.array([1.0, 2.0]), ("a", "b"), geo.means, beliefs, (), tasks)

    def f(state, action):
        return dict(zip(FEATURES, features(state, action, geo)))

    mug = f(s, Action(PICK_UP, "b", "mug", task_id=1))
    assert mug["route_regret"] == pytest.approx(1.1) and mug["route_first"] == 0.0
    move = f(s, Action(MOVE_TO, "a", task_id=1))  # the task's regret, wherever the move goes
    assert move["route_regret"] == pytest.approx(1.1)
    pen = f(s, Action(PICK_UP, "a", "pen", task_id=2))
    assert pen["route_regret"] == 0.0 and pen["route_first"] == 1.0
    # Holding an object, or with one task, there is no order to choose: both 0.
    held = PolicyState(0.0, s.robot_xy, s.region_names, s.region_means, beliefs, ("mug",), tasks)
    h = f(held, Action(DELIVER, "b", "mug", "ann", task_id=1))
    assert h["route_regret"] == 0.0 and h["route_first"] == 0.0
    one = PolicyState(0.0, s.robot_xy, s.region_names, s.region_means, beliefs, (), tasks[:1])
    assert f(one, Action(PICK_UP, "b", "mug", task_id=1))["route_first"] == 0.0


def test_the_stamps_needed_are_the_ones_the_next_decision_asks_for():
    """policy_node fetches these stamps' smoothed beliefs from the tracker before deciding."""
    learner = SmoothedSarsa(featurize, np.zeros(2), SarsaConfig(k=2, state_mode="belief"))
    asked = []

    def smoothed(t):
        asked.append(t)
        return {"x": [0.5, 0.5]}

    for t in (0.0, 4.0, 9.0, 11.0):
        expected = learner.smoothed_stamps_needed()
        n = len(asked)
        learner.decided(state(t, 0.3), ACT, -1.0, 1.0, smoothed)
        assert asked[n:] == expected
    assert asked == [0.0, 4.0]
    assert SmoothedSarsa(featurize, np.zeros(2), SarsaConfig(k=0)).smoothed_stamps_needed() == []


def test_mu_smoothing_against_a_hand_computed_example():
    """Algorithm 4 on the robot's learner: decision 0's backup made at once on the filtered
    beliefs, then swapped, by its trace mu, for one on the smoothed beliefs."""
    cfg = SarsaConfig(alpha=0.5, gamma=0.9, state_mode="belief", smoothing="mu", mu=0.5)
    learner = SmoothedSarsa(featurize, np.zeros(2), cfg)
    smoothed = {0.0: {"x": [0.9, 0.1]}, 10.0: {"x": [0.4, 0.6]}}
    learner.decided(state(0.0, 0.2), ACT, 0.0, 0.0, smoothed.get)
    assert learner.smoothed_stamps_needed() == [0.0]  # every decision in the window
    (d0,) = learner.decided(state(10.0, 0.6), ACT, -10.0, 10.0, smoothed.get)
    assert learner.smoothed_stamps_needed() == [0.0, 10.0]

    def backup(w, phi, phi_next, r, dt):
        target = r + (0.9**dt * (w @ phi_next) if phi_next is not None else 0.0)
        return 0.5 * (target - w @ phi) * phi / (1 + phi @ phi)

    f = lambda p: np.array([1.0, p])  # noqa: E731
    w = backup(np.zeros(2), f(0.2), f(0.6), -10.0, 10.0)  # lag 0: the filtered beliefs
    assert d0 == pytest.approx(-10.0)
    np.testing.assert_allclose(learner.weights, w)
    learner.end(-5.0, 5.0, smoothed.get)
    # The end: the backup of decision 0 on the smoothed beliefs (0.9, 0.4) replaces the one on
    # the filtered (0.2, 0.6), times mu; then decision 1, terminal, on its smoothed 0.4.
    w = w + 0.5 * (backup(w, f(0.9), f(0.4), -10.0, 10.0) - backup(w, f(0.2), f(0.6), -10.0, 10.0))
    w = w + backup(w, f(0.4), None, -5.0, 5.0)
    np.testing.assert_allclose(learner.weights, w)


def test_mu_smoothing_without_smoothed_beliefs_is_plain_sarsa():
    rng = np.random.default_rng(5)
    ps, rs, dts = rng.uniform(size=10), rng.normal(-5, 3, size=10), rng.uniform(1, 30, size=10)
    out = []
    plain = SarsaConfig(k=0, alpha=0.3, gamma=0.98, state_mode="belief")
    for cfg in (plain, replace(plain, k=2, smoothing="mu")):
        learner = SmoothedSarsa(featurize, np.array([0.5, -1.0]), cfg)
        t = 0.0
        for i in range(10):
            learner.decided(state(t, ps[i]), ACT, rs[i - 1] if i else 0.0,
                            dts[i - 1] if i else 0.0, lambda ts: None)  # fmt: skip
            t += dts[i]
        learner.end(rs[-1], dts[-1], lambda ts: None)
        out.append(learner.weights)
    np.testing.assert_allclose(out[0], out[1])
    with pytest.raises(ValueError, match="smoothing='nu': expected k or mu"):
        SarsaConfig(smoothing="nu")
    with pytest.raises(ValueError, match=r"mu=1.0 is out of range \[0, 1\)"):
        SarsaConfig(smoothing="mu", mu=1.0)


def two_task_state():
    from errand.policy import TaskView

    geo = toy_geometry()
    tasks = (TaskView(1, "mug", "ann", 5.0), TaskView(2, "pen", "ann", 2.0))
    beliefs = {"mug": np.array([0.1, 0.9]), "pen": np.array([0.8, 0.2]),
               "ann": np.array([0.3, 0.7])}  # fmt: skip
    return geo, PolicyState(0.0, np.array([1.0, 2.0]), ("a", "b"), geo.means, beliefs, (), tasks)


def test_the_centred_form_splits_phi_into_its_candidates_mean_and_a_part_that_sums_to_zero():
    from errand.policy.features import ADV_FEATURES, MEAN_FEATURES, RAW_FEATURES
    from errand.policy.features import candidate_features

    geo, s = two_task_state()
    pol = SarsaPolicy(geo)
    cands = pol.candidates(s)
    raw = candidate_features(s, cands, geo, "raw")
    cen = candidate_features(s, cands, geo, "centred")
    n = len(RAW_FEATURES)
    assert len(cands) >= 3 and not raw[:, n:].any() and not cen[:, :n].any()
    mean = cen[:, [FEATURES.index(f) for f in MEAN_FEATURES]]
    adv = cen[:, [FEATURES.index(f) for f in ADV_FEATURES]]
    np.testing.assert_allclose(mean, np.broadcast_to(raw[:, :n].mean(axis=0), mean.shape))
    np.testing.assert_allclose(adv.sum(axis=0), 0.0, atol=1e-12)
    np.testing.assert_allclose(adv + mean[:, 1:], raw[:, 1:n], atol=1e-12)  # bias aside
    with pytest.raises(ValueError, match="q_form='flat'"):
        candidate_features(s, cands, geo, "flat")


def test_raw_weights_converted_to_the_centred_form_score_every_candidate_the_same():
    from errand.policy.features import RAW_FEATURES, to_centred

    geo, s = two_task_state()
    w = np.zeros(len(FEATURES))
    w[: len(RAW_FEATURES)] = np.random.default_rng(4).normal(size=len(RAW_FEATURES))
    raw = SarsaPolicy(geo, w)
    cen = SarsaPolicy(geo, to_centred(w), SarsaConfig(q_form="centred"))
    cands = raw.candidates(s)
    np.testing.assert_allclose(cen.scores(s, cands), raw.scores(s, cands), rtol=1e-9)
    assert cen.decide(s).chosen_index == raw.decide(s).chosen_index
    names = cen.decide(s).contributions["names"]
    assert names[0] == "mean_bias" and not any(n in RAW_FEATURES for n in names)
    # a form's weights are refused in the other form, naming the way across
    with pytest.raises(ValueError, match="to_centred"):
        SarsaPolicy(geo, w, SarsaConfig(q_form="centred"))
    with pytest.raises(ValueError, match="raw Q form"):
        SarsaPolicy(geo, to_centred(w))
    with pytest.raises(ValueError, match="q_form='x'"):
        SarsaConfig(q_form="x")


def test_centred_learning_moves_only_the_centred_forms_weights_and_the_mean_part_alone_by_value():
    """One backup with k = 0: the step is alpha * delta * phi / (1 + |phi|^2) on the centred
    phi, so the raw weights stay 0, and the advantage step is the chosen candidate's part."""
    from errand.policy.features import RAW_FEATURES, candidate_features

    geo, s = two_task_state()
    cfg = SarsaConfig(k=0, alpha=0.5, q_form="centred", state_mode="belief")
    pol = SarsaPolicy(geo, None, cfg, learning=True)
    d0 = pol.decide(s)
    d1 = pol.decide(replace(s, t=10.0), reward=-10.0, elapsed_s=10.0)
    phi = candidate_features(s, d0.candidates, geo, "centred")[d0.chosen_index]
    delta = -10.0  # zero weights: Q = 0 now and next
    np.testing.assert_allclose(pol.weights, 0.5 * delta * phi / (1.0 + phi @ phi))
    assert not pol.weights[: len(RAW_FEATURES)].any()
    assert d1 is not None
