"""task_queue_node in-process: services, refusals, /tasks, robot events, the journal."""

import pytest
import rclpy
from errand_interfaces.msg import RobotEvent, Task, TaskQueue
from errand_interfaces.srv import AddTask, CancelTask
from rclpy.parameter import Parameter
from task_requests import BAD_REQUESTS

from errand import tasks
from errand_ros import graph
from errand_ros.convert import office_msgs
from errand_ros.convert.stamps_frames import constant_names, to_time
from errand_ros.nodes.task_queue_node import TaskQueueNode
from office_sim import make_world


def test_the_queues_statuses_are_the_message_constants():
    names = {v: n.removeprefix("STATUS_") for v, n in constant_names(Task).items()}
    assert names == {getattr(tasks, n): n for n in names.values()}


class Client:
    """Calls the services, publishes /office and /robot/events, and keeps the latest /tasks."""

    def __init__(self, harness):
        self.h = harness
        self.node = harness.add(rclpy.create_node("task_client", context=harness.context))
        self.add_cli = self.node.create_client(AddTask, "/tasks/add")
        self.cancel_cli = self.node.create_client(CancelTask, "/tasks/cancel")
        self.office = self.node.create_publisher(
            graph.TOPICS["/office"].msg_class, "/office", graph.LATCHED
        )
        self.events = self.node.create_publisher(RobotEvent, "/robot/events", 100)
        self.queues: list[TaskQueue] = []
        graph.subscribe(self.node, "/tasks", self.queues.append)

    def call(self, client, request):
        assert client.wait_for_service(timeout_sec=10.0)
        future = client.call_async(request)
        assert self.h.spin_until(future.done)
        return future.result()

    def add(self, obj, person, priority=1.0):
        return self.call(
            self.add_cli, AddTask.Request(object_id=obj, person_id=person, priority=priority)
        )

    def cancel(self, task_id):
        return self.call(self.cancel_cli, CancelTask.Request(task_id=task_id))

    def event(self, etype, obj, person="", t=5.0):
        ev = RobotEvent(type=etype, object_id=obj, person_id=person)
        ev.header.stamp = to_time(t)
        self.events.publish(ev)

    def statuses(self):
        return {t.id: t.status for t in self.queues[-1].tasks} if self.queues else {}


def start(harness, journal):
    return harness.add(
        TaskQueueNode(
            context=harness.context,
            parameter_overrides=[Parameter("journal", value=str(journal))],
        )
    )


@pytest.fixture
def office_msg():
    w = make_world("default", seed=0)
    return office_msgs.office_msg(w, to_time(0.0))


def test_tasks_are_added_followed_through_events_and_cancelled(harness, tmp_path, office_msg):
    node = start(harness, tmp_path / "tasks.jsonl")
    client = Client(harness)
    refused = client.add("mug", "alice")
    assert not refused.accepted and "no /office received yet" in refused.reason
    client.office.publish(office_msg)
    assert harness.spin_until(lambda: node.queue is not None)
    first, second = client.add("mug", "alice", 5.0), client.add("laptop", "dave", 4.0)
    assert first.accepted and second.accepted and (first.task_id, second.task_id) == (1, 2)
    assert harness.spin_until(lambda: client.statuses() == {1: Task.STATUS_PENDING, 2: 0})
    client.event(RobotEvent.PICKED_UP, "mug")
    assert harness.spin_until(lambda: client.statuses().get(1) == Task.STATUS_PICKED_UP)
    client.event(RobotEvent.DELIVERED, "mug", "alice", t=9.0)
    assert harness.spin_until(lambda: client.statuses().get(1) == Task.STATUS_DELIVERED)
    done = client.queues[-1].tasks[0]
    assert done.finished.sec == 9 and done.picked_up.sec == 5 and done.reason == ""
    assert client.cancel(2).accepted
    assert harness.spin_until(lambda: client.statuses().get(2) == Task.STATUS_CANCELLED)
    again = client.cancel(2)
    assert not again.accepted and "already cancelled" in again.reason


@pytest.mark.parametrize("obj,person,priority,reason", BAD_REQUESTS)
def test_bad_requests_are_refused_with_the_reason_and_the_queue_unchanged(
    harness, tmp_path, office_msg, obj, person, priority, reason
):
    node = start(harness, tmp_path / "tasks.jsonl")
    client = Client(harness)
    client.office.publish(office_msg)
    assert harness.spin_until(lambda: node.queue is not None)
    assert client.add("book", "carol").accepted
    before = (node.queue.tasks, (tmp_path / "tasks.jsonl").read_text())
    res = client.add(obj, person, priority)
    assert not res.accepted and reason in res.reason
    res = client.cancel(9)
    assert not res.accepted and "no task 9" in res.reason
    assert (node.queue.tasks, (tmp_path / "tasks.jsonl").read_text()) == before


def test_a_restarted_queue_has_every_accepted_task_with_its_status(harness, tmp_path, office_msg):
    journal = tmp_path / "tasks.jsonl"
    node = start(harness, journal)
    client = Client(harness)
    client.office.publish(office_msg)
    assert harness.spin_until(lambda: node.queue is not None)
    for obj, person in (("mug", "alice"), ("book", "bob"), ("parcel", "dave")):
        assert client.add(obj, person).accepted
    client.event(RobotEvent.PICKED_UP, "book")
    assert harness.spin_until(lambda: node.queue.get(2).status == tasks.PICKED_UP)
    before = node.queue.tasks
    harness.nodes.remove(node)
    harness.executor.remove_node(node)
    node.destroy_node()
    again = start(harness, journal)
    assert harness.spin_until(lambda: again.queue is not None)  # /office is latched
    assert again.queue.tasks == before


def test_a_full_disk_refuses_new_tasks_with_the_reason_and_the_robot_is_still_followed(
    harness, tmp_path, office_msg, monkeypatch
):
    from full_disk import FullDisk

    from errand.tasks import queue as queue_module
    from errand_ros.health.diagnostics import ERROR

    journal = tmp_path / "tasks.jsonl"
    node = start(harness, journal)
    client = Client(harness)
    client.office.publish(office_msg)
    assert harness.spin_until(lambda: node.queue is not None)
    assert client.add("mug", "alice").accepted
    monkeypatch.setattr(queue_module, "os", FullDisk())
    refused = client.add("book", "bob")
    assert not refused.accepted
    assert refused.reason.startswith("cannot write the journal: No space left on device")
    client.event(RobotEvent.PICKED_UP, "mug")  # what the robot did is followed all the same
    assert harness.spin_until(lambda: client.statuses() == {1: Task.STATUS_PICKED_UP})
    report = node.health.report()
    assert report.level == ERROR and "No space left on device" in report.message
    assert report.values["journal_unwritten"] == 1
    monkeypatch.undo()
    assert client.add("book", "bob").accepted  # room again: the pick-up is written first
    again = tasks.TaskQueue(node.queue.objects, node.queue.people, journal)
    assert again.tasks == node.queue.tasks and again.problems == []
