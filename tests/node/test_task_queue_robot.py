"""task_queue_node and the robot's own report (/robot/state): a restarted queue catches up with a
hand-over it missed, a task for an object already handed over is refused at AddTask, and failed
pick-ups count against the failure budget."""

import rclpy
from errand_interfaces.msg import Handover, RobotCommand, RobotEvent, RobotState
from rclpy.parameter import Parameter
from test_task_queue_node import Client

from errand import tasks
from errand_ros import graph
from errand_ros.convert import office_msgs
from errand_ros.convert.stamps_frames import to_time
from errand_ros.nodes.task_queue_node import TaskQueueNode
from office_sim import make_world


def start(harness, journal, budget=8):
    params = [Parameter("journal", value=str(journal)), Parameter("max_failed_acts", value=budget)]
    return harness.add(TaskQueueNode(context=harness.context, parameter_overrides=params))


def robot_state(held=(), handed=(), t=10.0):
    """``handed``: (object, person, sim time[, sim time given back])."""
    msg = RobotState(held=list(held), carry_capacity=1)
    msg.header.stamp = to_time(t)
    msg.handovers = [
        Handover(object_id=h[0], person_id=h[1], stamp=to_time(h[2]),
                 returned=to_time(h[3] if len(h) > 3 else 0.0))
        for h in handed
    ]  # fmt: skip
    return msg


def client_and_robot(harness):
    """A task client that has published the default office, and a /robot/state publisher."""
    client = Client(harness)
    client.office.publish(office_msgs.office_msg(make_world("default", seed=0), to_time(0.0)))
    robot = client.node.create_publisher(
        RobotState, "/robot/state", graph.TOPICS["/robot/state"].qos
    )
    return client, robot


def test_an_object_given_back_is_asked_for_again_from_the_event_or_the_report(harness, tmp_path):
    journal = tmp_path / "tasks.jsonl"
    client, robot = client_and_robot(harness)
    node = start(harness, journal)
    assert harness.spin_until(lambda: node.queue is not None)
    robot.publish(robot_state(handed=[("mug", "alice", 7.5), ("book", "bob", 8.0)], t=9.0))
    assert harness.spin_until(lambda: set(node.queue.handed_over) == {"mug", "book"})
    assert "'mug' was handed to 'alice'" in client.add("mug", "carol").reason
    client.event(RobotEvent.RETURNED, "mug", "alice", t=67.5)
    assert harness.spin_until(lambda: set(node.queue.handed_over) == {"book"})
    assert client.add("mug", "carol").accepted
    # The book's return only in the robot's report (a queue that missed the event).
    robot.publish(robot_state(handed=[("mug", "alice", 7.5, 67.5), ("book", "bob", 8.0, 68.0)],
                              t=70.0))  # fmt: skip
    assert harness.spin_until(lambda: node.queue.handed_over == {})
    assert client.add("book", "carol").accepted


def test_a_queue_restarted_after_a_delivery_it_missed_catches_up_from_the_robot(harness, tmp_path):
    journal = tmp_path / "tasks.jsonl"
    client, robot = client_and_robot(harness)
    node = start(harness, journal)
    assert harness.spin_until(lambda: node.queue is not None)
    assert client.add("mug", "alice").accepted and client.add("book", "bob").accepted
    client.event(RobotEvent.PICKED_UP, "mug", t=4.0)
    assert harness.spin_until(lambda: node.queue.get(1).status == tasks.PICKED_UP)
    harness.nodes.remove(node)
    harness.executor.remove_node(node)
    node.destroy_node()
    # While the queue is down: the mug is handed to alice and the book picked up (no one heard).
    robot.publish(robot_state(held=["book"], handed=[("mug", "alice", 7.5)], t=9.0))
    again = start(harness, journal)
    assert harness.spin_until(lambda: again.queue is not None
                              and again.queue.get(1).status == tasks.DELIVERED)  # fmt: skip
    assert again.queue.get(1).finished_s == 7.5
    assert again.queue.get(2).status == tasks.PICKED_UP
    assert harness.spin_until(lambda: client.statuses() == {1: tasks.DELIVERED,
                                                            2: tasks.PICKED_UP})  # fmt: skip
    refused = client.add("mug", "alice", 5.0)
    assert not refused.accepted and "'mug' was handed to 'alice' at sim 7.5 s" in refused.reason


def test_failed_commands_count_against_the_budget_and_end_the_task(harness, tmp_path):
    client = Client(harness)
    client.office.publish(office_msgs.office_msg(make_world("default", seed=0), to_time(0.0)))
    node = start(harness, tmp_path / "tasks.jsonl", budget=2)
    assert harness.spin_until(lambda: node.queue is not None)
    assert client.add("mug", "alice").accepted
    for i, why in enumerate(("'mug' was not seen in region 'a'", "region 'b' is unreachable")):
        ev = RobotEvent(type=RobotEvent.FAILED, command_type=RobotCommand.PICK_UP,
                        object_id="mug", reason=why)  # fmt: skip
        ev.header.stamp = to_time(5.0 + i)
        client.events.publish(ev)
    assert harness.spin_until(lambda: client.statuses().get(1) == tasks.FAILED)
    reason = client.queues[-1].tasks[0].reason
    assert reason == "gave up after 2 failed commands (the last: region 'b' is unreachable)"
    assert rclpy.ok(context=harness.context)


def test_a_withdrawn_command_does_not_count_against_the_budget(harness, tmp_path):
    """A user's STOP or a newer command preempts a task's command, a client cancels it: none of
    it says the task cannot be done, so only the two real failures end it."""
    client = Client(harness)
    client.office.publish(office_msgs.office_msg(make_world("default", seed=0), to_time(0.0)))
    node = start(harness, tmp_path / "tasks.jsonl", budget=2)
    assert harness.spin_until(lambda: node.queue is not None)
    assert client.add("mug", "alice").accepted
    reasons = ["preempted by command 7", "cancelled by its sender"] * 3
    reasons += ["'mug' was not seen in region 'a'", "region 'b' is unreachable"]
    for i, why in enumerate(reasons):
        ev = RobotEvent(type=RobotEvent.FAILED, command_type=RobotCommand.PICK_UP,
                        task_id=1, object_id="mug", reason=why)  # fmt: skip
        ev.header.stamp = to_time(5.0 + i)
        client.events.publish(ev)
    assert harness.spin_until(lambda: client.statuses().get(1) == tasks.FAILED)
    reason = client.queues[-1].tasks[0].reason
    assert reason == "gave up after 2 failed commands (the last: region 'b' is unreachable)"
