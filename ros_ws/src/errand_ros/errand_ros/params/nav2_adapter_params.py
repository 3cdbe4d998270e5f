"""The parameters of nav2_adapter_node and the config they are read into once."""

from __future__ import annotations

from dataclasses import dataclass

from errand_ros.params.descriptors import Param, build, check_fields

PARAMS = [
    Param(
        "action",
        "/navigate_to_pose",
        "the Nav2 robot's nav2_msgs/action/NavigateToPose action that MOVE_TO goals go to",
    ),
    Param(
        "behavior_tree",
        "",
        "the behaviour tree file each NavigateToPose goal names (empty: the navigator's default)",
    ),
    Param(
        "face_goal",
        True,
        "a goal pose faces from the robot (its last /odom in map, by /tf's map -> odom) to the "
        "region's mean; false, or no /odom yet: the identity orientation",
    ),
    Param(
        "tick_period_s",
        0.1,
        "how often cancels, time limits and the wait for Nav2's server are checked, node clock s",
        (0.01, 1.0),
    ),
    Param(
        "feedback_period_s",
        0.5,
        "how often the running command's feedback goes out, node clock s",
        (0.01, 10.0),
    ),
]


@dataclass(frozen=True)
class Nav2AdapterNodeConfig:
    """nav2_adapter_node's parameters (``PARAMS``), read once: the Nav2 action and goal, and the
    adapter's periods."""

    action: str
    behavior_tree: str
    face_goal: bool
    tick_period_s: float
    feedback_period_s: float

    def __post_init__(self):
        if not isinstance(self.action, str) or not self.action.strip():
            raise ValueError(f"action={self.action!r}: name the Nav2 NavigateToPose action")
        check_fields(self, PARAMS)


def config_from(p: dict) -> Nav2AdapterNodeConfig:
    """The node's config of the declared parameters ``p`` (ParameterError naming a bad one)."""
    return build(Nav2AdapterNodeConfig, p)
