"""task_queue_node: the one owner of the robot's delivery tasks (errand.tasks) on the graph."""

from __future__ import annotations

from errand_interfaces.msg import EntityModel, RobotEvent
from errand_interfaces.srv import AddTask, CancelTask
from rclpy.node import Node

from errand.tasks import STATUS_NAMES, TaskError, TaskQueue, failed_command
from errand_ros import graph
from errand_ros.convert.robot_msgs import handovers, refusals, returns
from errand_ros.convert.stamps_frames import to_sec, to_time
from errand_ros.convert.task_msgs import task_queue_msg
from errand_ros.health import node_reports
from errand_ros.nodes.task_action import DeliverServer
from errand_ros.params.descriptors import declare
from errand_ros.params.task_queue_params import PARAMS, config_from
from errand_ros.runtime import now_s, spin_node


class TaskQueueNode(Node):
    """The task queue: accepts and cancels tasks, follows the robot's events, keeps a journal.

    ROS Parameters: see ``PARAMS`` (read-only), read once into ``config``
    (TaskQueueNodeConfig).
    Services: /tasks/add (errand_interfaces/AddTask), /tasks/cancel (CancelTask); a refusal
    answers accepted=false with the reason and changes nothing.
    Actions: /tasks/deliver (errand_interfaces/Deliver, ``task_action.DeliverServer``): a
    task added or followed until it ends, served once the office is known.
    Subscribers: /office (transient local: the objects and people a task may name),
    /robot/events (PICKED_UP, DELIVERED, PLACED, RETURNED; failed commands), /robot/state
    (transient local: what the robot holds and every hand-over, so that a restarted queue catches
    up).
    Publishers: /tasks (reliable, transient local), on every change and every publish_period_s.
    """

    def __init__(self, **kwargs):
        super().__init__("task_queue", **kwargs)
        self.config = c = config_from(declare(self, PARAMS))
        self.queue: TaskQueue | None = None
        self._pub = graph.publisher(self, "/tasks")
        graph.subscribe(self, "/office", self._on_office)
        graph.subscribe(self, "/robot/events", self._on_event)
        graph.subscribe(self, "/robot/state", self._on_robot_state)
        self._robot = None  # the latest /robot/state, applied once the office is known
        for srv, name, callback in ((AddTask, "/tasks/add", self._on_add),
                                    (CancelTask, "/tasks/cancel", self._on_cancel)):  # fmt: skip
            self.create_service(srv, name, callback, qos_profile=graph.SERVICE)
        self.deliver = DeliverServer(self)  # the same add and cancel, as an action
        self.create_timer(c.publish_period_s, self._publish)
        self.health = node_reports.task_queue(self)
        where = c.journal or "memory only"
        self.get_logger().info(f"task queue, journal: {where}; waiting for /office")

    def _on_office(self, msg):
        if self.queue is not None:
            return
        objects = [e.id for e in msg.entities if e.kind == EntityModel.KIND_OBJECT]
        people = [e.id for e in msg.entities if e.kind == EntityModel.KIND_PERSON]
        c = self.config
        self.queue = TaskQueue(objects, people, c.journal or None, c.max_failed_acts or None)
        for problem in self.queue.problems:
            self.get_logger().error(problem)
        replayed = len(self.queue.tasks)
        loaded, refused = self.queue.load(c.scenario_tasks, now_s(self))
        for reason in refused:
            self.get_logger().error(reason)
        self.get_logger().info(
            f"office '{msg.name}': {replayed} tasks replayed from the journal, {len(loaded)} "
            f"loaded from the scenario, {len(self.queue.open_tasks())} open"
        )
        self._publish()
        if self._robot is not None:
            self._on_robot_state(self._robot)
        self.deliver.serve()

    def add_task(self, object_id: str, person_id: str, priority: float, via: str = "AddTask",
                 request_id: str = ""):  # fmt: skip
        """Accept a task (journalled) and publish /tasks; TaskError with the reason when refused.
        The one path in, for the AddTask service and the Deliver action (``via``)."""
        try:
            if self.queue is None:
                raise TaskError("no /office received yet: the task queue does not know the office")
            task = self.queue.add(object_id, person_id, priority, now_s(self), request_id)
        except TaskError as exc:
            self.get_logger().warn(f"refused {via}: {exc}")
            raise
        self.get_logger().info(
            f"task {task.id}: {task.object_id} -> {task.person_id}, priority {task.priority:g}"
        )
        self._publish()
        return task

    def cancel_task(self, task_id: int, via: str = "CancelTask", request_id: str = ""):
        """Cancel an open task (journalled) and publish /tasks; TaskError when refused."""
        try:
            if self.queue is None:
                raise TaskError("no /office received yet: there are no tasks")
            task = self.queue.cancel(task_id, now_s(self), request_id)
        except TaskError as exc:
            self.get_logger().warn(f"refused {via}: {exc}")
            raise
        self.get_logger().info(f"task {task_id} cancelled")
        self._publish()
        return task

    def _on_add(self, request, response):
        try:
            task = self.add_task(request.object_id, request.person_id, request.priority,
                                 request_id=request.request_id)  # fmt: skip
        except TaskError as exc:
            response.accepted, response.reason = False, str(exc)
            return response
        response.accepted, response.task_id = True, task.id
        return response

    def _on_cancel(self, request, response):
        try:
            self.cancel_task(request.task_id, request_id=request.request_id)
        except TaskError as exc:
            response.accepted, response.reason = False, str(exc)
            return response
        response.accepted = True
        return response

    def _on_event(self, msg):
        if self.queue is None:
            return
        t = to_sec(msg.header.stamp)
        if msg.type == RobotEvent.PICKED_UP:
            changed = self.queue.picked_up(msg.object_id, t)
        elif msg.type == RobotEvent.DELIVERED:
            changed = self.queue.delivered(msg.object_id, msg.person_id, t)
        elif msg.type == RobotEvent.PLACED:
            changed = self.queue.placed(msg.object_id, msg.region, t)
        elif msg.type == RobotEvent.RETURNED:
            if self.queue.returned(msg.object_id, t):
                self.get_logger().info(f"'{msg.object_id}' is back in the office at sim {t:.2f} s")
            return
        elif failed_command(msg.type, msg.command_type, msg.reason):
            changed = self.queue.command_failed(
                msg.task_id, msg.object_id, msg.reason, t, msg.refused, msg.held
            )
        else:
            return
        self._changed([changed] if changed is not None else [], t)

    def _on_robot_state(self, msg):
        """The robot's own report: catch up with hand-overs and pick-ups missed while down."""
        self._robot = msg
        if self.queue is not None:
            t = to_sec(msg.header.stamp)
            report = self.queue.robot_reported(msg.held, handovers(msg, every=True), t,
                                               refusals(msg), returns(msg))  # fmt: skip
            self._changed(report, t)

    def _changed(self, tasks, t: float):
        for task in tasks:
            why = f": {task.reason}" if task.reason else ""
            self.get_logger().info(
                f"task {task.id}: {STATUS_NAMES[task.status]} at sim {t:.2f} s{why}"
            )
        if tasks:
            self._publish()

    def _publish(self):
        if self.queue is not None:
            self.queue.flush()  # what a full journal could not take, once it can
            self._pub.publish(task_queue_msg(self.queue.tasks, to_time(now_s(self))))
            self.deliver.update()  # feedback to the goals, and the ends of their tasks


def main(args=None):
    raise SystemExit(spin_node(TaskQueueNode, args))


if __name__ == "__main__":
    main()
