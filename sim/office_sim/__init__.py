"""office_sim: the 2-D office simulator of errand (pymunk physics; imports no rclpy).

Usage without ROS::

    from office_sim import make_world
    world = make_world("default", seed=3)
    world.run(10.0)                      # ten sim seconds
    ranges, labels = world.laser_scan()
"""

from dataclasses import replace
from pathlib import Path

from .commands import Command, Event
from .config import SimConfig
from .office import OBJECT, PERSON, Office, OfficeError, load_office, office_path
from .scenario import Scenario, apply_scenario, generate_scenario, load_scenario
from .world import World

#: The repository's config/ directory (offices, scenarios, parameters).
CONFIG_DIR = Path(__file__).resolve().parents[2] / "config"


def make_world(
    office: str = "default",
    scenario: Scenario | str | None = None,
    seed: int | None = None,
    config: SimConfig = SimConfig(),
    config_dir: str | Path = CONFIG_DIR,
    num_tasks: int = 3,
    liveliness: int = 1,
    objects: str | tuple[str, ...] = "all",
) -> World:
    """Build a :class:`World` from an office name or file and an optional scenario (object or
    file).

    With no scenario, a random one with ``num_tasks`` tasks and people of ``liveliness`` is
    generated on the office from ``seed`` (default 0), with ``objects`` as
    :func:`generate_scenario` takes it. A ``seed`` given with a scenario overrides
    the scenario's.
    """
    if isinstance(scenario, (str, Path)):
        scenario = load_scenario(scenario)
    if scenario is not None:
        office = scenario.office if office == "default" and scenario.office else office
    off = load_office(office_path(office, config_dir))
    if scenario is None:
        scenario = replace(
            generate_scenario(off, seed or 0, num_tasks, objects=objects), liveliness=liveliness
        )
    elif seed is not None:
        scenario = replace(scenario, seed=seed)
    return World(apply_scenario(off, scenario), scenario, config)


__all__ = [
    "CONFIG_DIR",
    "Command",
    "Event",
    "OBJECT",
    "Office",
    "OfficeError",
    "PERSON",
    "Scenario",
    "SimConfig",
    "World",
    "apply_scenario",
    "generate_scenario",
    "load_office",
    "load_scenario",
    "make_world",
    "office_path",
]
