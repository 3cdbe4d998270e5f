"""People motion (thesis 7.2.2) over long seeded runs, with statistical tolerances."""

import numpy as np
from simworld import CONFIG, make_box_world

from office_sim import make_world

P = np.array([[0.90, 0.07, 0.03], [0.05, 0.90, 0.05], [0.10, 0.10, 0.80]])

HALL = {
    "name": "hall",
    "walls": [[0, 0, 12, 0], [12, 0, 12, 12], [12, 12, 0, 12], [0, 12, 0, 0]],
    "rooms": [{"name": "hall", "polygon": [[0, 0], [12, 0], [12, 12], [0, 12]]}],
    "regions": [
        {
            "name": "a",
            "room": "hall",
            "mean": [3.0, 3.0],
            "covariance": [[0.16, 0.05], [0.05, 0.09]],
        },
        {"name": "b", "room": "hall", "mean": [9.0, 3.0], "covariance": [[0.1, 0], [0, 0.1]]},
        {"name": "c", "room": "hall", "mean": [6.0, 9.0], "covariance": [[0.1, 0], [0, 0.1]]},
    ],
    "objects": [],
}


def people(n, transitions=None, prior=None):
    out = []
    for i in range(n):
        p = {"id": f"p{i}", "prior": prior or {"a": 1.0}}
        if transitions:
            p["transitions"] = transitions
        out.append(p)
    return out


def test_region_transition_frequencies_match_the_configured_matrix():
    names = ["a", "b", "c"]
    rows = {names[i]: {names[j]: float(P[i, j]) for j in range(3) if j != i} for i in range(3)}
    data = dict(
        HALL, people=people(8, {"period_s": 1.0, "from": rows}, {"a": 0.4, "b": 0.3, "c": 0.3})
    )
    w = make_box_world(data, seed=7, physics_dt=0.1, substeps=1, motion_dt=0.1)
    period = w.config.steps(1.0)
    counts = np.zeros((3, 3))
    prev = w.entities.person_dest.copy()  # the Markov state (the label follows on arrival)
    for _ in range(2500):
        for _ in range(period):
            w.step()
        cur = w.entities.person_dest.copy()
        np.add.at(counts, (prev, cur), 1)
        prev = cur
    n = counts.sum(axis=1, keepdims=True)
    est = counts / n
    tol = 4.5 * np.sqrt(P * (1 - P) / n) + 1e-3
    assert counts.sum() == 8 * 2500
    assert np.all(np.abs(est - P) <= tol), (est, P, tol)


def test_positions_converge_to_the_region_gaussian():
    data = dict(HALL, people=people(8))
    w = make_box_world(
        data, seed=3, physics_dt=0.1, substeps=1, motion_dt=0.1, person_step_std_m=0.15
    )
    w.run(100.0)  # burn-in
    samples = []
    for _ in range(1200):
        w.run(1.0)
        samples.append(w.entities.person_pos.copy())
    xy = np.concatenate(samples)
    mean, cov = np.array(HALL["regions"][0]["mean"]), np.array(HALL["regions"][0]["covariance"])
    assert np.all(np.abs(xy.mean(axis=0) - mean) < 0.04), xy.mean(axis=0)
    np.testing.assert_allclose(np.cov(xy.T), cov, rtol=0.15, atol=0.012)


def test_a_person_changing_room_walks_there_through_free_space():
    w = make_world("default", seed=1, config_dir=CONFIG)
    i = [p.id for p in w.people].index("alice")
    # Force a move from the lab to the meeting room and follow the walk.
    target = w.office.region_index["meeting_table"]
    w.entities.transition[i] = np.eye(len(w.regions))  # no region changes during the walk
    origin = int(w.entities.person_region[i])
    w.entities.person_dest[i] = target
    reg = w.regions[target]
    w.entities.person_goal[i] = reg.mean
    w.entities.person_path[i] = w.planner.path(w.entities.person_pos[i], reg.mean, key=target)
    free = ~w.map_grid.occupied
    trail, walking, label = [], [], []
    for _ in range(w.config.steps(40.0)):
        w.step()
        trail.append(w.entities.person_pos[i].copy())
        walking.append(w.entities.person_path[i] is not None)
        label.append(w.ground_truth()[i].region)
    trail, walking = np.array(trail), np.array(walking)
    assert walking[:100].all() and not walking[-100:].any()
    # The region label changes on arrival, not at the Markov transition.
    names = [r.name for r in w.regions]
    assert {label[k] for k in np.flatnonzero(walking)} == {names[origin]}
    assert {label[k] for k in np.flatnonzero(~walking)} == {"meeting_table"}
    ij = w.map_grid.cell(trail)
    assert free[ij[:, 0], ij[:, 1]].all()
    steps = np.linalg.norm(np.diff(trail[walking], axis=0), axis=1)
    assert steps.max() <= w.config.walk_speed_mps * w.config.motion_dt + 1e-6
    assert w.office.room_of("meeting").contains(trail[-1])


def test_objects_never_move_unless_carried():
    w = make_box_world(seed=2)
    before = w.entities.object_pos.copy()
    w.run(30.0)
    np.testing.assert_array_equal(w.entities.object_pos, before)
