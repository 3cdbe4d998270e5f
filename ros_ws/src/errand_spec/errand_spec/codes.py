"""The robot's command and event codes and the entities' kinds, the one definition office_sim
and errand import.

They equal the constants of ``errand_interfaces/msg/RobotCommand``, ``RobotEvent`` and
``EntityModel`` (a node test holds them equal), so a core action, event or entity is its
message's value as it is.
"""

#: RobotCommand.type
STOP, MOVE_TO, PICK_UP, DELIVER = 0, 1, 2, 3
COMMAND_NAMES = {STOP: "STOP", MOVE_TO: "MOVE_TO", PICK_UP: "PICK_UP", DELIVER: "DELIVER"}

#: RobotEvent.type
DONE, FAILED, TIMED_OUT, PICKED_UP, DELIVERED, STARTED = 0, 1, 2, 3, 4, 5
EVENT_NAMES = {
    DONE: "DONE",
    FAILED: "FAILED",
    TIMED_OUT: "TIMED_OUT",
    PICKED_UP: "PICKED_UP",
    DELIVERED: "DELIVERED",
    STARTED: "STARTED",
}

#: EntityModel.kind
PERSON, OBJECT = 1, 2
