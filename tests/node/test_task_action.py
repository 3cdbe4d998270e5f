"""task_queue_node's Deliver action in-process: a task goal followed to DELIVERED with feedback,
a cancelled goal, another client's cancel, re-attaching to a task by id (open, finished,
unknown, and after the queue restarted on its journal), a refused request's reason."""

import json

import pytest
from action_msgs.msg import GoalStatus
from errand_interfaces.action import Deliver
from errand_interfaces.msg import RobotCommand, RobotEvent
from nav_msgs.msg import Odometry
from rclpy.action import ActionClient
from rclpy.parameter import Parameter
from test_task_queue_node import Client

from errand import tasks
from errand_ros import graph
from errand_ros.convert import office_msgs
from errand_ros.convert.stamps_frames import to_time
from errand_ros.nodes.task_action import command_label
from errand_ros.nodes.task_queue_node import TaskQueueNode
from office_sim import make_world


class Goals(Client):
    """Client's services and topics, and a Deliver action client that keeps every feedback."""

    def __init__(self, harness):
        super().__init__(harness)
        self.action = ActionClient(self.node, Deliver, graph.DELIVER_ACTION)
        self.odom = self.node.create_publisher(Odometry, "/odom", graph.TOPICS["/odom"].qos)
        self.feedback = []

    def send(self, task_id=0, obj="", person="", priority=1.0):
        """The goal's handle once accepted (every goal is) and the future of its result."""
        assert self.action.wait_for_server(timeout_sec=30.0)
        goal = Deliver.Goal(task_id=task_id, object_id=obj, person_id=person, priority=priority)
        sent = self.action.send_goal_async(goal, lambda m: self.feedback.append(m.feedback))
        assert self.h.spin_until(sent.done)
        handle = sent.result()
        assert handle.accepted
        return handle, handle.get_result_async()

    def end(self, result):
        assert self.h.spin_until(result.done), "no result"
        return result.result().status, result.result().result

    def statuses_seen(self, task_id):
        seen = [f.task.status for f in self.feedback if f.task.id == task_id]
        return [s for i, s in enumerate(seen) if i == 0 or seen[i - 1] != s]

    def started(self, command_id, task_id, obj, region, person="", t=3.0):
        command_type = RobotCommand.DELIVER if person else RobotCommand.PICK_UP
        ev = RobotEvent(type=RobotEvent.STARTED, command_id=command_id, task_id=task_id,
                        command_type=command_type, object_id=obj, person_id=person,
                        region=region)  # fmt: skip
        ev.header.stamp = to_time(t)
        self.events.publish(ev)


@pytest.fixture
def office_msg():
    return office_msgs.office_msg(make_world("default", seed=0), to_time(0.0))


def start(harness, journal):
    node = TaskQueueNode(
        context=harness.context, parameter_overrides=[Parameter("journal", value=str(journal))]
    )
    harness.add(node)
    assert harness.spin_until(lambda: node.queue is not None and node.deliver.server is not None)
    return node


def stop(harness, node):
    harness.nodes.remove(node)
    harness.executor.remove_node(node)
    node.destroy_node()


def test_a_task_goal_is_journalled_and_ends_delivered_with_feedback_on_the_way(
    harness, tmp_path, office_msg
):
    journal = tmp_path / "tasks.jsonl"
    c = Goals(harness)
    c.office.publish(office_msg)
    start(harness, journal)
    region = office_msg.regions[0]
    odom = Odometry()
    odom.pose.pose.position.x, odom.pose.pose.position.y = region.mean_x, region.mean_y
    _, result = c.send(obj="mug", person="alice", priority=3.0)
    assert harness.spin_until(lambda: c.feedback)
    assert c.feedback[0].task.id == 1 and c.feedback[0].task.status == tasks.PENDING
    assert json.loads(journal.read_text().splitlines()[0])["op"] == "add"  # as AddTask's
    c.started(7, 1, "mug", "kitchen")
    assert harness.spin_until(lambda: c.feedback[-1].command_id == 7)
    assert c.feedback[-1].command == "PICK_UP mug in kitchen"
    c.event(RobotEvent.PICKED_UP, "mug")
    assert harness.spin_until(lambda: c.feedback[-1].task.status == tasks.PICKED_UP)

    def located():
        c.odom.publish(odom)  # best effort, and subscribed only while a goal is followed
        return c.feedback[-1].robot_region == region.name

    assert harness.spin_until(located)
    assert c.feedback[-1].robot_x == pytest.approx(region.mean_x)
    c.event(RobotEvent.DELIVERED, "mug", "alice", t=9.0)
    status, res = c.end(result)
    assert status == GoalStatus.STATUS_SUCCEEDED
    assert (res.task_id, res.status, res.reason) == (1, tasks.DELIVERED, "")
    assert res.task.object_id == "mug" and res.task.finished.sec == 9
    assert c.statuses_seen(1) == [tasks.PENDING, tasks.PICKED_UP]


def test_a_cancelled_goal_cancels_its_task_and_ends_canceled(harness, tmp_path, office_msg):
    journal = tmp_path / "tasks.jsonl"
    c = Goals(harness)
    c.office.publish(office_msg)
    node = start(harness, journal)
    handle, result = c.send(obj="book", person="bob")
    assert harness.spin_until(lambda: c.feedback)
    cancel = handle.cancel_goal_async()
    assert harness.spin_until(cancel.done) and cancel.result().goals_canceling
    status, res = c.end(result)
    assert status == GoalStatus.STATUS_CANCELED and res.status == tasks.CANCELLED
    assert node.queue.get(1).status == tasks.CANCELLED
    assert json.loads(journal.read_text().splitlines()[-1])["op"] == "cancel"


def test_a_task_cancelled_by_another_client_aborts_the_goal(harness, tmp_path, office_msg):
    c = Goals(harness)
    c.office.publish(office_msg)
    start(harness, tmp_path / "tasks.jsonl")
    _, result = c.send(obj="book", person="bob")
    assert harness.spin_until(lambda: c.feedback)
    assert c.cancel(1).accepted  # the CancelTask service
    status, res = c.end(result)
    assert status == GoalStatus.STATUS_ABORTED and res.status == tasks.CANCELLED


def test_re_attaching_follows_a_task_by_id_and_refusals_carry_the_reason(
    harness, tmp_path, office_msg
):
    c = Goals(harness)
    c.office.publish(office_msg)
    start(harness, tmp_path / "tasks.jsonl")
    assert c.add("mug", "alice").accepted and c.add("book", "dave").accepted
    _, first = c.send(task_id=1)
    _, again = c.send(task_id=1)  # two goals may follow one task
    assert harness.spin_until(lambda: len(c.feedback) >= 2)
    c.event(RobotEvent.DELIVERED, "mug", "alice", t=9.0)
    for result in (first, again):
        status, res = c.end(result)
        assert status == GoalStatus.STATUS_SUCCEEDED and res.status == tasks.DELIVERED
    _, done = c.send(task_id=1)  # already finished: its end at once
    assert c.end(done)[0] == GoalStatus.STATUS_SUCCEEDED
    assert c.cancel(2).accepted
    status, res = c.end(c.send(task_id=2)[1])
    assert status == GoalStatus.STATUS_ABORTED and res.status == tasks.CANCELLED
    status, res = c.end(c.send(task_id=9)[1])
    assert status == GoalStatus.STATUS_ABORTED and res.status == tasks.PENDING
    assert "no task 9 (known: 1, 2)" in res.reason
    status, res = c.end(c.send(obj="teapot", person="alice")[1])
    assert status == GoalStatus.STATUS_ABORTED and res.status == tasks.PENDING
    assert "unknown object 'teapot'" in res.reason and res.task_id == 0


def test_a_goal_re_attached_to_a_restarted_queue_gets_its_tasks_end(harness, tmp_path, office_msg):
    journal = tmp_path / "tasks.jsonl"
    c = Goals(harness)
    c.office.publish(office_msg)
    node = start(harness, journal)
    _, lost = c.send(obj="laptop", person="dave")
    assert harness.spin_until(lambda: c.feedback)
    stop(harness, node)  # the goal's result never comes
    start(harness, journal)  # the journal has the task added through the action
    _, result = c.send(task_id=c.feedback[0].task.id)
    c.event(RobotEvent.DELIVERED, "laptop", "dave", t=9.0)
    status, res = c.end(result)
    assert status == GoalStatus.STATUS_SUCCEEDED and res.task.object_id == "laptop"
    assert not lost.done() or lost.result().status != GoalStatus.STATUS_SUCCEEDED


@pytest.mark.parametrize(
    "command_type,obj,person,region,label",
    [
        (RobotCommand.PICK_UP, "mug", "", "kitchen", "PICK_UP mug in kitchen"),
        (RobotCommand.DELIVER, "mug", "alice", "office_2", "DELIVER mug to alice in office_2"),
        (RobotCommand.MOVE_TO, "", "", "corridor", "MOVE_TO corridor"),
    ],
)
def test_command_labels(command_type, obj, person, region, label):
    ev = RobotEvent(command_type=command_type, object_id=obj, person_id=person, region=region)
    assert command_label(ev) == label
