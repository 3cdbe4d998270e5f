"""The parameters of observation_node (each with its range; read-only) and the config they are
read into once: the ObservationModel (errand.observation), the input it reads (a labelled depth
scan, or a detector's labelled detections and the CameraView they cover) and the node's own
settings."""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass

from errand.observation import ObservationModel
from errand.observation.detections import CameraView
from errand_ros.params.descriptors import Param, build, check_fields

#: The view's parameters by CameraView field (the detections input only).
CAMERA_FIELDS = {
    "fov_rad": "camera_fov_rad",
    "range_max_m": "camera_range_max_m",
    "beams": "camera_beams",
    "min_score": "min_score",
}

PARAMS = [
    *(Param.from_field(ObservationModel, f.name) for f in dataclasses.fields(ObservationModel)),
    Param(
        "input",
        "depth_scan",
        "what the robot senses entities with: depth_scan (/depth/scan, each beam's intensity "
        "the label of the entity it hit) or detections (/detections, a detector's labelled "
        "detections in the camera frame; docs/robot.md)",
        choices=("depth_scan", "detections"),
    ),
    *(Param.from_field(CameraView, f, name) for f, name in CAMERA_FIELDS.items()),
    Param("seed", 0, "seed of the detector's random draws", (0, 2**31 - 1)),
    Param("odom_buffer", 200, "odometry messages kept to match scan stamps", (2, 100000)),
]


@dataclass(frozen=True)
class ObservationNodeConfig:
    """observation_node's parameters (``PARAMS``), read once: the detector's model, the input,
    the camera's view (for ``input`` detections), the seed of the depth path's draws, and how
    many odometry messages are kept to match the inputs' stamps."""

    model: ObservationModel
    input: str
    camera: CameraView
    seed: int
    odom_buffer: int

    def __post_init__(self):
        check_fields(self, PARAMS)


def config_from(p: dict) -> ObservationNodeConfig:
    """The node's config of the declared parameters ``p`` (ParameterError naming a bad one)."""
    return build(
        ObservationNodeConfig,
        p,
        model=build(ObservationModel, p),
        camera=build(CameraView, p, CAMERA_FIELDS),
    )
