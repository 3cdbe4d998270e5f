"""The task queue's Deliver action (errand_interfaces/action/Deliver, ``graph.DELIVER_ACTION``):
a delivery followed from its goal to the task's end, served inside task_queue_node.

Every goal is accepted, so that a refusal's reason reaches the client in the result: a goal
with ``task_id`` 0 adds a task through the node's ``add_task`` (AddTask's own path: validated,
journalled); one with ``task_id`` set follows that task (a client re-attaching after the queue
restarted). A refused request or an unknown id ends ABORTED, status STATUS_PENDING (0) and the
reason; a task already finished ends at once. The execute callback is a coroutine that awaits
an rclpy Future, resolved by ``update`` when the queue's /tasks shows the task ended: the node
spins in runtime.spin_node's single-threaded executor, so a callback that blocked would stop
the very queue it waits on, and nothing here needs a lock.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from errand_interfaces.action import Deliver
from errand_interfaces.msg import RobotEvent
from errand_spec.codes import COMMAND_NAMES
from rclpy.action import ActionServer, CancelResponse
from rclpy.task import Future

from errand.tasks import CANCELLED, DELIVERED, PENDING, STATUS_NAMES, TaskError
from errand_ros import graph
from errand_ros.convert.stamps_frames import to_time
from errand_ros.convert.task_msgs import task_queue_msg
from errand_ros.nodes.command_server import ENDS  # a command that ended serves no task


def command_label(event) -> str:
    """What a command is, from its STARTED event: "PICK_UP mug in kitchen", "DELIVER mug to
    alice in office_2", "MOVE_TO corridor"."""
    what = [COMMAND_NAMES.get(event.command_type, str(event.command_type)), event.object_id]
    what += [f"to {event.person_id}" if event.person_id else ""]
    what += [f"in {event.region}" if event.region and event.object_id else event.region]
    return " ".join(w for w in what if w)


def nearest_region(x: float, y: float, regions) -> str:
    """The name of the region (/office's) whose mean is nearest to (x, y); "" with none."""
    near = min(regions, key=lambda r: (r.mean_x - x) ** 2 + (r.mean_y - y) ** 2, default=None)
    return near.name if near is not None else ""


@dataclass
class _Goal:
    handle: object  # rclpy.action.server.ServerGoalHandle
    ended: Future = field(default_factory=Future)  # its result: the task as it ended


class DeliverServer:
    """The Deliver action of ``node``, a task queue node with ``queue`` (errand.tasks.TaskQueue,
    None until the office is known), ``add_task`` and ``cancel_task`` (the services' paths).

    Action: ``graph.DELIVER_ACTION``, served from ``serve()`` (once the queue has the office
    and its journal replayed: a client that sees the server can re-attach at once).
    Feedback: on each /tasks the node publishes (every change and every publish_period_s) and
    on each command STARTED for the task: the task, the robot (/odom, its nearest region of
    /office) and the command serving it (the latest STARTED on /robot/events with the task's
    id, until that command ends). Cancelling a goal cancels its task (CancelTask's path); a
    task already finished refuses the cancel.
    Subscribers: /office, /robot/events; /odom only while some goal is followed.
    """

    def __init__(self, node):
        self.node = node
        self.server = None
        self._goals: dict[int, list[_Goal]] = {}  # task id -> the goals following it
        self._commands: dict[int, tuple[int, str]] = {}  # task id -> (command id, label)
        self._regions = ()
        self._robot = None  # (x, y) from /odom
        self._odom = None  # the /odom subscription, while a goal is followed
        graph.subscribe(node, "/office", lambda m: setattr(self, "_regions", tuple(m.regions)))
        graph.subscribe(node, "/robot/events", self._on_event)

    def serve(self) -> None:
        if self.server is None:
            self.server = ActionServer(self.node, Deliver, graph.DELIVER_ACTION, self._execute,
                                       cancel_callback=self._on_cancel)  # fmt: skip

    def update(self) -> None:
        """After the queue changed or published: feedback to every goal, results to those whose
        task ended."""
        for task_id, goals in list(self._goals.items()):
            task = self.node.queue.get(task_id)
            if task.open:
                for g in goals:
                    self._feedback(task, g)
                continue
            for g in goals:
                g.ended.set_result(task)
            del self._goals[task_id]
            self._commands.pop(task_id, None)
        if not self._goals and self._odom is not None:
            self.node.destroy_subscription(self._odom)
            self._odom, self._robot = None, None

    async def _execute(self, handle):
        goal, log = handle.request, self.node.get_logger()
        if goal.task_id == 0 and handle.is_cancel_requested:  # cancelled before it was added
            handle.canceled()
            return Deliver.Result(status=CANCELLED, reason="cancelled before it was added")
        try:
            if goal.task_id == 0:
                task = self.node.add_task(goal.object_id, goal.person_id, goal.priority,
                                          via="Deliver goal")  # fmt: skip
            else:
                task = self.node.queue.get(goal.task_id)
        except TaskError as exc:
            log.warn(f"Deliver goal ends: {exc}")
            handle.abort()
            return Deliver.Result(task_id=goal.task_id, status=PENDING, reason=str(exc))
        if task.open:
            log.info(f"Deliver goal: following task {task.id}")
            g = _Goal(handle)
            self._goals.setdefault(task.id, []).append(g)
            if self._odom is None:
                self._odom = graph.subscribe(self.node, "/odom", self._on_odom, depth=1)
            self._feedback(task, g)  # at once: the client learns the task's id
            if handle.is_cancel_requested:  # cancelled before it ran
                self._on_cancel(handle)
            task = await g.ended
        result = Deliver.Result(task_id=task.id, status=task.status, reason=task.reason,
                                task=self._task_msg(task))  # fmt: skip
        if task.status == DELIVERED:
            handle.succeed()
        elif task.status == CANCELLED and handle.is_cancel_requested:
            handle.canceled()  # by this goal's client; by anyone else it is an abort
        else:
            handle.abort()
        why = f": {task.reason}" if task.reason else ""
        log.info(f"Deliver goal of task {task.id} ends: {STATUS_NAMES[task.status]}{why}")
        return result

    def _on_cancel(self, handle):
        task_id = next((i for i, gs in self._goals.items() if any(g.handle is handle for g in gs)),
                       None)  # fmt: skip
        if task_id is None:  # not started yet: its execution ends it
            return CancelResponse.ACCEPT
        try:
            self.node.cancel_task(task_id, via="Deliver cancel")
        except TaskError:
            return CancelResponse.REJECT
        return CancelResponse.ACCEPT

    def _on_event(self, msg) -> None:
        if msg.type == RobotEvent.STARTED and msg.task_id:
            self._commands[msg.task_id] = (msg.command_id, command_label(msg))
            changed = [msg.task_id]
        elif msg.type in ENDS:
            changed = [i for i, (c, _) in self._commands.items() if c == msg.command_id]
            for i in changed:
                del self._commands[i]
        else:
            return
        for task_id in changed:
            for g in self._goals.get(task_id, []):
                self._feedback(self.node.queue.get(task_id), g)

    def _on_odom(self, msg) -> None:
        self._robot = (msg.pose.pose.position.x, msg.pose.pose.position.y)

    def _feedback(self, task, goal: _Goal) -> None:
        command_id, command = self._commands.get(task.id, (0, ""))
        x, y = self._robot or (0.0, 0.0)
        region = nearest_region(x, y, self._regions) if self._robot else ""
        goal.handle.publish_feedback(
            Deliver.Feedback(task=self._task_msg(task), robot_x=float(x), robot_y=float(y),
                             robot_region=region, command_id=command_id, command=command)
        )  # fmt: skip

    @staticmethod
    def _task_msg(task):
        return task_queue_msg([task], to_time(0.0)).tasks[0]
