"""The robot's side of the command action (errand_interfaces/action/Command on
``graph.COMMAND_ACTION``): every goal starts its command at once, a new goal preempts the
running one, a cancelled goal's command is withdrawn, and each goal ends with the event its
command ended with. Used by sim_node; no rclpy node of its own, no simulator import: the robot
is reached through the callables it is given, so any robot node can serve the action with it."""

from __future__ import annotations

from errand_interfaces.action import Command
from errand_interfaces.msg import RobotCommand, RobotEvent
from errand_spec.codes import CANCELLED_REASON
from rclpy.action import ActionServer, CancelResponse, GoalResponse
from rclpy.task import Future

from errand_ros import graph

#: The events a command ends with (STARTED is the one it does not).
ENDS = frozenset(
    (RobotEvent.DONE, RobotEvent.FAILED, RobotEvent.TIMED_OUT, RobotEvent.PICKED_UP,
     RobotEvent.DELIVERED, RobotEvent.PLACED)
)  # fmt: skip
#: The action's feedback phases by the robot's name for them.
PHASES = {
    "driving": Command.Feedback.PHASE_DRIVING,
    "looking": Command.Feedback.PHASE_LOOKING,
    "approaching": Command.Feedback.PHASE_APPROACHING,
    "handing": Command.Feedback.PHASE_HANDING,
}
#: The reason a cancelled command's FAILED event gives (errand_spec.codes).
CANCELLED = CANCELLED_REASON


def succeeded(event: RobotEvent) -> bool:
    """Whether ``event`` ends its goal SUCCEEDED: DONE, PICKED_UP, DELIVERED, PLACED, a MOVE_TO's
    TIMED_OUT (a normal end: "move towards r for t seconds")."""
    if event.type == RobotEvent.TIMED_OUT:
        return event.command_type == RobotCommand.MOVE_TO
    return event.type in (
        RobotEvent.DONE, RobotEvent.PICKED_UP, RobotEvent.DELIVERED, RobotEvent.PLACED
    )  # fmt: skip


class CommandServer:
    """Serves the command action on ``node``. ``start(RobotCommand)`` starts a command on the
    robot; the node publishes every event the robot makes and hands each to :meth:`ended`. A
    cancel is queued (:meth:`take_cancels`) for the node to withdraw between its steps."""

    def __init__(self, node, start):
        self.node, self._start = node, start
        # The feedback goes out on a counted publisher of the action's own feedback topic (what
        # rcl_action's server publishes, same type and QoS), so that a recording of it can be
        # checked against what was sent, as every other topic's is.
        self._feedback = graph.publisher(node, f"{graph.COMMAND_ACTION}/_action/feedback")
        self._goals: dict[int, tuple[object, Future]] = {}  # command id -> (handle, its end)
        self._ends: dict[bytes, Future] = {}  # goal id -> its end
        self._cancels: list[int] = []
        self._starting = None  # [command id, an older goal of that id, the new goal]: _accepted
        self.server = ActionServer(
            node,
            Command,
            graph.COMMAND_ACTION,
            execute_callback=self._execute,
            goal_callback=lambda _goal: GoalResponse.ACCEPT,
            handle_accepted_callback=self._accepted,
            cancel_callback=self._cancel,
        )

    def _accepted(self, handle) -> None:
        cmd = handle.request.command
        end = self._ends[bytes(handle.goal_id.uuid)] = Future()
        handle.execute()
        # While the robot starts the command, an event with its id may still be the end of an
        # older goal's command of the same id (preempted by this one): route it there.
        self._starting = [cmd.command_id, self._goals.pop(cmd.command_id, None), (handle, end)]
        try:
            self._start(cmd)
        finally:
            cid, old, new = self._starting
            self._starting = None
        if old is not None:  # refused before it preempted anything: the older one runs on
            self._goals[cid] = old
            if new is not None:
                new[1].set_result(None)
        elif new is not None:
            self._goals[cid] = new

    def ended(self, event: RobotEvent) -> None:
        """The robot's ``event`` (every one it publishes): ends its command's goal if it is an
        end."""
        if event.type not in ENDS:
            return
        starting = self._starting
        if starting is not None and event.command_id == starting[0]:
            slot = 1 if starting[1] is not None and event.reason.startswith("preempted") else 2
            if starting[slot] is not None:
                starting[slot][1].set_result(event)
                starting[slot] = None
            return
        if (goal := self._goals.pop(event.command_id, None)) is not None:
            goal[1].set_result(event)

    def _cancel(self, handle) -> CancelResponse:
        self._cancels.append(handle.request.command.command_id)
        return CancelResponse.ACCEPT

    def take_cancels(self) -> list[int]:
        """The command ids whose goals were cancelled since the last call."""
        out, self._cancels = self._cancels, []
        return out

    async def _execute(self, handle):
        event = await self._ends.pop(bytes(handle.goal_id.uuid))
        result = Command.Result()
        if event is None:
            cid = handle.request.command.command_id
            event = RobotEvent(command_id=cid, type=RobotEvent.FAILED, refused=True,
                               reason=f"command {cid} is running: a goal of its id")  # fmt: skip
        result.event = event
        if handle.is_cancel_requested and event.reason == CANCELLED:
            handle.canceled()
        elif succeeded(event):
            handle.succeed()
        else:
            handle.abort()
        return result

    def feedback(self, progress) -> None:
        """Publish the running command's ``progress`` (office_sim.commands.Progress or None)."""
        if progress is None or (goal := self._goals.get(progress.command_id)) is None:
            return
        feedback = Command.Feedback(
            command_id=progress.command_id,
            phase=PHASES[progress.phase],
            distance_left_m=float(progress.distance_left_m),
            time_left_s=float(progress.time_left_s),
            elapsed_s=float(progress.elapsed_s),
        )
        self._feedback.publish(Command.Impl.FeedbackMessage(goal_id=goal[0].goal_id,
                                                            feedback=feedback))  # fmt: skip

    def destroy(self) -> None:
        self.server.destroy()
