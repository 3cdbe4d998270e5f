"""errand.tasks: the task queue, the one owner of delivery tasks (pure; no rclpy)."""

from .queue import (
    ACTIVE,
    CANCELLED,
    DELIVERED,
    FAILED,
    OPEN,
    PENDING,
    PICKED_UP,
    STATUS_NAMES,
    Task,
    TaskError,
    TaskQueue,
    failed_command,
)

__all__ = [
    "ACTIVE",
    "CANCELLED",
    "DELIVERED",
    "FAILED",
    "OPEN",
    "PENDING",
    "PICKED_UP",
    "STATUS_NAMES",
    "Task",
    "TaskError",
    "TaskQueue",
    "failed_command",
]
