"""Generated offices: valid (the shipped offices' parser accepts them), seeded, and usable."""

import numpy as np
import pytest

from office_sim import SimConfig, World, apply_scenario, generate_scenario
from office_sim.__main__ import main
from office_sim.generate import generate_office, load_generated


def test_thirty_generated_offices_parse_and_differ():
    shapes = set()
    for seed in range(30):
        office = load_generated(seed)
        assert 3 <= len(office.rooms) - 1 <= 6 and len(office.objects) == 10
        assert 3 <= len(office.people) <= 5
        shapes.add((len(office.rooms), len(office.regions), round(float(office.walls.max()), 1)))
    assert len(shapes) > 10
    assert generate_office(7) == generate_office(7) != generate_office(8)


def test_a_generated_office_runs_a_scenario_with_everyone_in_free_space(tmp_path):
    office = load_generated(2)
    scenario = generate_scenario(office, 2, num_tasks=4, objects="tasks")
    world = World(apply_scenario(office, scenario), scenario, SimConfig(physics_dt=0.05))
    world.run(60.0)
    free = ~world.map_grid.occupied
    ij = world.map_grid.cell(np.array([[e.x, e.y] for e in world.ground_truth()]))
    assert free[ij[:, 0], ij[:, 1]].all()  # every person and object stands in free space
    out = tmp_path / "office.yaml"
    assert main(["office", "--seed", "2", "--out", str(out)]) == 0 and out.stat().st_size > 1000


def test_two_sided_offices_parse_pass_the_check_and_are_larger():
    """The second layout: rooms on both sides of a middle corridor, every region reachable and
    the region graph in one part (office_sim check), more rooms than the corridor layout's."""
    from office_sim.__main__ import office_problems
    from office_sim.scenario import Scenario

    rooms = []
    for seed in range(12):
        office = load_generated(seed, "two_sided")
        assert 4 <= len(office.rooms) - 1 <= 10 and len(office.objects) == 10
        sc = Scenario(office=office.name, seed=0)
        world = World(apply_scenario(office, sc), sc, SimConfig(physics_dt=0.05))
        assert office_problems(office, world) == [], seed
        rooms.append(len(office.rooms) - 1)
    assert np.mean(rooms) > 6 and len(set(rooms)) > 2
    assert generate_office(3, "two_sided") == generate_office(3, "two_sided")
    assert generate_office(3, "two_sided") != generate_office(3)


def test_sized_offices_have_the_counts_asked_for_and_pass_the_check():
    """bench/scale.py's offices: exactly the regions, people and objects asked for, every region
    reachable and the region graph in one part, the same office from the same arguments."""
    from office_sim.__main__ import office_problems
    from office_sim.generate import generate_sized_office
    from office_sim.office import parse_office
    from office_sim.scenario import Scenario

    for regions, people, objects in ((5, 3, 7), (9, 10, 40), (23, 20, 100)):
        office = parse_office(generate_sized_office(1, regions, people, objects), "sized")
        assert len(office.regions) == regions
        assert (len(office.people), len(office.objects)) == (people, objects)
        sc = Scenario(office=office.name, seed=0)
        world = World(apply_scenario(office, sc), sc, SimConfig(physics_dt=0.05))
        assert office_problems(office, world) == [], regions
    assert generate_sized_office(2, 9, 3, 4) == generate_sized_office(2, 9, 3, 4)
    with pytest.raises(ValueError, match="regions must be >= 5"):
        generate_sized_office(0, 4, 1, 1)
