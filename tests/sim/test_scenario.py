"""Scenario files and the seeded random scenario generator."""

import subprocess
import sys

import pytest
from simworld import CONFIG

from office_sim import OfficeError, generate_scenario, load_office, make_world
from office_sim.scenario import load_scenario, parse_scenario, scenario_to_dict


@pytest.mark.parametrize(
    "path", sorted((CONFIG / "scenarios").glob("*.yaml")), ids=lambda p: p.name
)
def test_shipped_scenarios_build_worlds(path):
    s = load_scenario(path)
    w = make_world("default", s, config_dir=CONFIG)
    assert w.office.name == s.office and s.tasks
    assert {n for t in s.tasks for n in (t.object_id, t.person_id)} <= set(w.entity_ids())
    for eid, region in s.initial_regions.items():
        assert {e.id: e.region for e in w.ground_truth()}[eid] == region


def office_sim_cli(*args):
    """``python -m office_sim ARGS`` as run.sh runs it."""
    return subprocess.run([sys.executable, "-m", "office_sim", *args], capture_output=True,
                          text=True, timeout=120)  # fmt: skip


def test_the_generated_scenario_written_for_a_run_is_the_one_the_simulator_generates(tmp_path):
    out = tmp_path / "scenario.yaml"
    run = office_sim_cli("scenario", "--office", "default", "--seed", "7", "--out", str(out))
    assert run.returncode == 0 and run.stdout == "" and run.stderr == ""  # not even a warning
    written = load_scenario(out)
    generated = generate_scenario(load_office(CONFIG / "offices" / "default.yaml"), 7, 3)
    assert scenario_to_dict(written) == scenario_to_dict(generated)
    a, b = make_world("default", written, config_dir=CONFIG), make_world("default", seed=7)
    a.run(5.0)
    b.run(5.0)
    assert a.ground_truth() == b.ground_truth()
    bad = office_sim_cli("scenario", "--office", "nowhere", "--out", str(out))
    assert bad.returncode == 2 and "nowhere" in bad.stderr


def test_generator_is_seeded_and_valid():
    office = load_office(CONFIG / "offices" / "default.yaml")
    a, b, c = (generate_scenario(office, seed, num_tasks=4) for seed in (5, 5, 6))
    assert scenario_to_dict(a) == scenario_to_dict(b) != scenario_to_dict(c)
    assert len({t.object_id for t in a.tasks}) == 4
    assert all(1 <= t.priority <= 10 for t in a.tasks)
    # Initial regions lie in each entity's prior support.
    for e in office.entities:
        assert e.prior[office.region_index[a.initial_regions[e.id]]] > 0
    # Same seed, same world.
    w1, w2 = make_world("default", seed=5), make_world("default", seed=5)
    w1.run(20.0)
    w2.run(20.0)
    assert w1.ground_truth() == w2.ground_truth()


@pytest.mark.parametrize("office_name", ["default", "twin_corridor"])
def test_generated_scenarios_of_ten_tasks_keep_only_the_tasks_objects_when_asked(office_name):
    office = load_office(CONFIG / "offices" / f"{office_name}.yaml")
    every = generate_scenario(office, 3, num_tasks=10)
    only = generate_scenario(office, 3, num_tasks=10, objects="tasks")
    assert every.tasks == only.tasks and every.objects is None  # the same draws
    assert set(only.objects) == {t.object_id for t in only.tasks} and len(only.objects) == 10
    small = generate_scenario(office, 3, num_tasks=2, objects="tasks")
    assert small.tasks == generate_scenario(office, 3, num_tasks=2).tasks
    w = make_world(office_name, small, config_dir=CONFIG)
    people = {p.id for p in office.people}
    assert {e.id for e in w.ground_truth()} == people | set(small.objects)
    subset = generate_scenario(office, 3, num_tasks=2, objects=tuple(small.objects))
    assert {t.object_id for t in subset.tasks} <= set(small.objects)
    with pytest.raises(ValueError, match="exceeds the 10 objects"):
        generate_scenario(office, 3, num_tasks=11)
    with pytest.raises(ValueError, match="unknown objects"):
        generate_scenario(office, 3, num_tasks=1, objects=("unicorn",))


@pytest.mark.parametrize(
    "data,key,reason",
    [
        (
            {"tasks": [{"object": "unicorn", "person": "alice"}]},
            "tasks[0].object",
            "unknown object 'unicorn'",
        ),
        (
            {"tasks": [{"object": "mug", "person": "zed"}]},
            "tasks[0].person",
            "unknown person 'zed'",
        ),
        (
            {"tasks": [{"object": "mug", "person": "alice", "priority": 0}]},
            "tasks[0].priority",
            "must be > 0",
        ),
        ({"people": ["alice", "ghost"]}, "people", "unknown person 'ghost'"),
        ({"initial_regions": {"alice": "roof"}}, "initial_regions.alice", "unknown region 'roof'"),
        ({"seed": -3}, "seed", "integer >= 0"),
        ({"speed": 3}, "speed", "unknown key"),
    ],
)
def test_bad_scenarios_name_key_and_reason(data, key, reason):
    with pytest.raises(OfficeError) as err:
        make_world(
            "default", parse_scenario(dict(office="default", **data), "s.yaml"), config_dir=CONFIG
        )
    assert err.value.key == key and reason in str(err.value) and "s.yaml" in str(err.value)
