"""The robot's command and event codes and the entities' kinds, the one definition office_sim
and errand import.

They equal the constants of ``errand_interfaces/msg/RobotCommand``, ``RobotEvent`` and
``EntityModel`` (a node test holds them equal), so a core action, event or entity is its
message's value as it is.
"""

#: RobotCommand.type
STOP, MOVE_TO, PICK_UP, DELIVER, PUT_DOWN = 0, 1, 2, 3, 4
COMMAND_NAMES = {
    STOP: "STOP",
    MOVE_TO: "MOVE_TO",
    PICK_UP: "PICK_UP",
    DELIVER: "DELIVER",
    PUT_DOWN: "PUT_DOWN",
}

#: RobotEvent.type
DONE, FAILED, TIMED_OUT, PICKED_UP, DELIVERED, STARTED, PLACED, RETURNED = 0, 1, 2, 3, 4, 5, 6, 7
EVENT_NAMES = {
    DONE: "DONE",
    FAILED: "FAILED",
    TIMED_OUT: "TIMED_OUT",
    PICKED_UP: "PICKED_UP",
    DELIVERED: "DELIVERED",
    STARTED: "STARTED",
    PLACED: "PLACED",
    RETURNED: "RETURNED",
}

#: RobotEvent.reason of a FAILED that withdrew a command rather than failed it: a newer command
#: preempted it, or its sender cancelled it. Every robot words them so (docs/robot.md).
CANCELLED_REASON = "cancelled by its sender"
PREEMPTED_REASON = "preempted by command {}"


def withdrawn(reason: str) -> bool:
    """Whether a FAILED event's ``reason`` says its command was withdrawn, not failed."""
    return reason == CANCELLED_REASON or reason.startswith(PREEMPTED_REASON.format(""))


#: EntityModel.kind
PERSON, OBJECT = 1, 2
