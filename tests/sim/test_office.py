"""Office files: the shipped ones load and are navigable; malformed ones fail with file, key,
reason."""

import copy

import numpy as np
import pytest
import yaml
from simworld import BOX, CONFIG, make_box_world

from office_sim import OfficeError, load_office, make_world
from office_sim.office import parse_office


@pytest.mark.parametrize("name", ["default", "twin_corridor"])
def test_shipped_offices_load_and_every_region_is_reachable(name):
    world = make_world(name, seed=0, config_dir=CONFIG)
    assert len(world.office.rooms) >= 5
    start = world.robot_pose()[:2]
    for r in world.office.regions:
        assert np.isfinite(world.planner.distance(start, r.mean)), r.name
    # The region graph is connected.
    n = len(world.office.regions)
    adj = {i: set() for i in range(n)}
    for a, b, d in world.region_graph():
        assert d > 0
        adj[a].add(b)
        adj[b].add(a)
    seen, todo = {0}, [0]
    while todo:
        for j in adj[todo.pop()] - seen:
            seen.add(j)
            todo.append(j)
    assert seen == set(range(n))


def test_default_office_has_five_rooms_on_a_corridor():
    office = load_office(CONFIG / "offices" / "default.yaml")
    assert sorted(r.name for r in office.rooms) == sorted(
        ["corridor", "lab", "kitchen", "office_a", "office_b", "meeting"]
    )
    assert all("corridor" in d.rooms for d in office.doors) and len(office.doors) == 5


def _mutate(fn):
    data = copy.deepcopy(BOX)
    fn(data)
    return data


BAD = [
    (
        "unknown region in a prior",
        lambda d: d["people"][0].update(prior={"kitchen": 1.0}),
        "people.alice.prior.kitchen",
        "unknown region 'kitchen'",
    ),
    (
        "covariance not positive definite",
        lambda d: d["regions"][0].update(covariance=[[0.1, 0.2], [0.2, 0.1]]),
        "regions.west.covariance",
        "not positive definite",
    ),
    (
        "covariance not symmetric",
        lambda d: d["regions"][0].update(covariance=[[0.1, 0.05], [0.0, 0.1]]),
        "regions.west.covariance",
        "not symmetric",
    ),
    (
        "covariance wrong shape",
        lambda d: d["regions"][0].update(covariance=[0.1, 0.1]),
        "regions.west.covariance",
        "expected [[xx, xy], [yx, yy]]",
    ),
    (
        "door off the walls",
        lambda d: d.update(
            rooms=d["rooms"] + [{"name": "out", "polygon": [[6, 0], [9, 0], [9, 6], [6, 6]]}],
            doors=[{"name": "d", "rooms": ["room", "out"], "segment": [3, 2, 3, 3]}],
        ),
        "doors.d.segment",
        "off the walls",
    ),
    (
        "door where a wall stands",
        lambda d: d.update(
            rooms=d["rooms"] + [{"name": "out", "polygon": [[6, 0], [9, 0], [9, 6], [6, 6]]}],
            doors=[{"name": "d", "rooms": ["room", "out"], "segment": [6, 2, 6, 3]}],
        ),
        "doors.d.segment",
        "a wall blocks the door",
    ),
    (
        "region outside its room",
        lambda d: d["regions"][1].update(mean=[7.5, 3.0]),
        "regions.east.mean",
        "outside its room 'room'",
    ),
    (
        "region in an unknown room",
        lambda d: d["regions"][1].update(room="attic"),
        "regions.east.room",
        "unknown room 'attic'",
    ),
    (
        "prior does not sum to one",
        lambda d: d["objects"][0].update(prior={"west": 0.5}),
        "objects.cup.prior",
        "sum to 0.5",
    ),
    (
        "transition to an unknown region",
        lambda d: d["people"][0].update(
            transitions={"period_s": 1, "from": {"east": {"hall": 0.1}}}
        ),
        "people.alice.transitions.from.east.hall",
        "unknown region 'hall'",
    ),
    (
        "transition row over one",
        lambda d: d["people"][0].update(transitions={"from": {"east": {"west": 1.5}}}),
        "people.alice.transitions.from.east.west",
        "probability must be in [0, 1]",
    ),
    ("missing walls", lambda d: d.pop("walls"), "walls", "missing"),
    (
        "duplicate region",
        lambda d: d["regions"].append(copy.deepcopy(d["regions"][0])),
        "regions.west",
        "duplicate region name",
    ),
]


@pytest.mark.parametrize("case,mutate,key,reason", BAD, ids=[b[0] for b in BAD])
def test_malformed_office_file_names_file_key_and_reason(tmp_path, case, mutate, key, reason):
    path = tmp_path / "bad.yaml"
    path.write_text(yaml.safe_dump(_mutate(mutate)))
    with pytest.raises(OfficeError) as err:
        load_office(path)
    msg = str(err.value)
    assert str(path) in msg and key in msg and reason in msg, msg
    assert err.value.key == key


def test_not_yaml_and_missing_file(tmp_path):
    bad = tmp_path / "x.yaml"
    bad.write_text("walls: [1, 2\n")
    with pytest.raises(OfficeError, match="not valid YAML"):
        load_office(bad)
    with pytest.raises(OfficeError, match="no such file"):
        load_office(tmp_path / "missing.yaml")


def test_region_too_close_to_a_wall_for_the_robot_is_refused():
    data = _mutate(lambda d: d["regions"][0].update(mean=[0.1, 3.0]))
    with pytest.raises(ValueError, match="regions.west.mean: too close to a wall"):
        make_box_world(data)


def test_objects_may_not_have_transitions():
    data = _mutate(lambda d: d["objects"][0].update(transitions={"from": {}}))
    with pytest.raises(OfficeError, match="objects move only when carried"):
        parse_office(data, "<x>")


def _check(*args):
    import subprocess
    import sys

    return subprocess.run([sys.executable, "-m", "office_sim", "check", *map(str, args)],
                          capture_output=True, text=True, timeout=300)  # fmt: skip


def test_office_check_passes_the_shipped_offices_and_names_what_a_walled_off_room_lacks(tmp_path):
    import yaml

    from office_sim import CONFIG_DIR

    for name in ("default", "twin_corridor"):
        ok = _check(name)
        assert ok.returncode == 0 and "every region reachable" in ok.stdout, ok.stderr
    # The lab's door removed and its gap walled up: its regions cannot be driven to, and the
    # region graph falls in two.
    data = yaml.safe_load((CONFIG_DIR / "offices" / "default.yaml").read_text())
    data["doors"] = [d for d in data["doors"] if d["name"] != "lab_door"]
    data["walls"].append([2, 2, 3, 2])
    f = tmp_path / "walled.yaml"
    f.write_text(yaml.safe_dump(data))
    bad = _check(f)
    assert bad.returncode == 1, bad.stdout + bad.stderr
    assert "region 'lab_bench': the robot cannot drive to" in bad.stderr
    assert "the region graph has 2 parts" in bad.stderr and "lab_bench, lab_desk" in bad.stderr
    assert _check(tmp_path / "missing.yaml").returncode == 2
