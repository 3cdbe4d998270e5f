"""errand.policy: the interface of task-level policies (thesis 7.5), rewards, and the manual
baseline of thesis 7.5.2; a policy of any kind is built by :mod:`errand.policy.spec`. No rclpy."""

from .core import (
    ACTION_NAMES,
    DELIVER,
    EVENT_DELIVERED,
    EVENT_DONE,
    EVENT_FAILED,
    EVENT_PICKED_UP,
    EVENT_PLACED,
    EVENT_RETURNED,
    EVENT_STARTED,
    EVENT_TIMED_OUT,
    MOVE_TO,
    PICK_UP,
    PUT_DOWN,
    Action,
    Decision,
    Policy,
    PolicyState,
    Reward,
    ShapedReward,
    TaskView,
)
from .agent import Agent
from .manual import ManualPolicy

__all__ = [
    "ACTION_NAMES",
    "DELIVER",
    "EVENT_DELIVERED",
    "EVENT_DONE",
    "EVENT_FAILED",
    "EVENT_PICKED_UP",
    "EVENT_PLACED",
    "EVENT_RETURNED",
    "EVENT_STARTED",
    "EVENT_TIMED_OUT",
    "MOVE_TO",
    "PICK_UP",
    "PUT_DOWN",
    "Action",
    "Agent",
    "Decision",
    "ManualPolicy",
    "Policy",
    "PolicyState",
    "Reward",
    "ShapedReward",
    "TaskView",
]
