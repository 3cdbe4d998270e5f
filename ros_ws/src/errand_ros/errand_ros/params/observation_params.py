"""The parameters of observation_node (each with its range; read-only) and the config they are
read into once: the ObservationModel (errand.observation) and the node's own settings."""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass

from errand.observation import ObservationModel
from errand_ros.params.descriptors import Param, build, check_fields

PARAMS = [
    *(Param.from_field(ObservationModel, f.name) for f in dataclasses.fields(ObservationModel)),
    Param("seed", 0, "seed of the detector's random draws", (0, 2**31 - 1)),
    Param("odom_buffer", 200, "odometry messages kept to match scan stamps", (2, 100000)),
]


@dataclass(frozen=True)
class ObservationNodeConfig:
    """observation_node's parameters (``PARAMS``), read once: the detector's model, its seed,
    and how many odometry messages are kept to match the scans' stamps."""

    model: ObservationModel
    seed: int
    odom_buffer: int

    def __post_init__(self):
        check_fields(self, PARAMS)


def config_from(p: dict) -> ObservationNodeConfig:
    """The node's config of the declared parameters ``p`` (ParameterError naming a bad one)."""
    return build(ObservationNodeConfig, p, model=build(ObservationModel, p))
