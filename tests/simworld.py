"""Small offices built in code for the core tests, so each test states its geometry."""

import copy
from pathlib import Path

from office_sim.office import parse_office
from office_sim.scenario import Scenario, apply_scenario
from office_sim.config import SimConfig
from office_sim.world import World

ROOT = Path(__file__).resolve().parents[1]
CONFIG = ROOT / "config"

#: A 6 m x 6 m room with two regions, one person (alice) and two objects (cup, pen).
BOX = {
    "name": "box",
    "walls": [[0, 0, 6, 0], [6, 0, 6, 6], [6, 6, 0, 6], [0, 6, 0, 0]],
    "rooms": [{"name": "room", "polygon": [[0, 0], [6, 0], [6, 6], [0, 6]]}],
    "regions": [
        {"name": "west", "room": "room", "mean": [1.5, 3.0], "covariance": [[0.04, 0], [0, 0.04]]},
        {"name": "east", "room": "room", "mean": [4.5, 3.0], "covariance": [[0.04, 0], [0, 0.04]]},
    ],
    "people": [{"id": "alice", "prior": {"east": 1.0}}],
    "objects": [{"id": "cup", "prior": {"west": 1.0}}, {"id": "pen", "prior": {"west": 1.0}}],
    "robot": {"start": [3.0, 3.0, 0.0]},
}


def make_box_world(data=None, tasks=(), seed=0, **config):
    office = parse_office(copy.deepcopy(data or BOX), "<box>")
    scenario = Scenario(office="box", seed=seed, tasks=tuple(tasks))
    return World(apply_scenario(office, scenario), scenario, SimConfig(**config))
