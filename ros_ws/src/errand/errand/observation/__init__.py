"""errand.observation: the laser/depth observation model of thesis 7.3."""

from .detector import Detection, EntityInfo, detect
from .fov import FieldOfView
from .likelihood import (
    false_positive_chance,
    fov_mass,
    log_likelihood_not_observed,
    log_likelihood_observed,
    log_tail_probability,
)
from .model import ObservationModel

__all__ = [
    "Detection",
    "EntityInfo",
    "FieldOfView",
    "ObservationModel",
    "detect",
    "false_positive_chance",
    "fov_mass",
    "log_likelihood_not_observed",
    "log_likelihood_observed",
    "log_tail_probability",
]
