"""The robot's command action, served by sim_node: every command type gets feedback and a
result, a cancel mid-drive ends CANCELED with the robot stopped, a newer goal preempts the
running one (ABORTED, "preempted by ..."), and the events stay on /robot/events."""

import numpy as np
from action_msgs.msg import GoalStatus
from errand_interfaces.action import Command
from errand_interfaces.msg import RobotCommand, RobotEvent
from errand_ros import graph
from errand_ros.nodes.sim_node import SimNode
from nav_msgs.msg import Path
from nodeutil import CommandClient, Recorder
from rclpy.parameter import Parameter

FAST = [Parameter("real_time_factor", value=0.0), Parameter("seed", value=4)]
SLOW = [Parameter("real_time_factor", value=4.0), Parameter("seed", value=4)]


class Client(CommandClient):
    """A command action client on a node of its own that records /robot/events and /plan."""

    def __init__(self, harness):
        topics = [("/robot/events", RobotEvent, 100), ("/plan", Path, graph.TOPICS["/plan"].qos)]
        self.node = harness.add(Recorder(harness.context, topics))
        super().__init__(harness, self.node, result_timeout_s=120.0)
        assert harness.spin_until(self.action.server_is_ready, 30.0)


def true_region(sim, entity_id):
    return next(e.region for e in sim.world.ground_truth() if e.id == entity_id)


def test_each_command_type_gets_feedback_and_a_result(harness):
    sim = harness.add(SimNode(context=harness.context, parameter_overrides=FAST))
    client = Client(harness)
    office = sim.world.office

    far = max(office.regions, key=lambda r: np.hypot(*(r.mean - sim.world.robot_pose()[:2])))
    status, event = client.result(
        client.send(command_id=1, type=RobotCommand.MOVE_TO, region=far.name, duration_s=6.0)
    )
    assert status == GoalStatus.STATUS_SUCCEEDED
    assert event.command_id == 1 and event.type in (RobotEvent.DONE, RobotEvent.TIMED_OUT)
    fb = client.feedback[1]
    assert fb and all(f.phase == Command.Feedback.PHASE_DRIVING for f in fb)
    # Its planned path was on /plan (latched), ending at the region, then an empty one.
    plans = client.node.msgs["/plan"]
    assert harness.spin_until(lambda: len(plans) >= 2 and not plans[-1].poses, 10.0)
    route = next(p for p in plans if p.poses).poses
    end = np.array([route[-1].pose.position.x, route[-1].pose.position.y])
    assert np.hypot(*(end - far.mean)) < 0.5 and plans[0].header.frame_id == "map"
    assert fb[0].distance_left_m > fb[-1].distance_left_m > 0  # it drove towards the region
    assert all(np.diff([f.elapsed_s for f in fb]) > 0) and fb[-1].time_left_s < 6.0

    obj = office.objects[0].id
    status, event = client.result(
        client.send(
            command_id=2, type=RobotCommand.PICK_UP, object_id=obj, region=true_region(sim, obj)
        )  # fmt: skip
    )
    phases = {f.phase for f in client.feedback[2]}
    assert Command.Feedback.PHASE_DRIVING in phases or Command.Feedback.PHASE_LOOKING in phases
    if event.type == RobotEvent.PICKED_UP:
        assert status == GoalStatus.STATUS_SUCCEEDED and list(event.held) == [obj]
        person = office.people[0].id
        status, event = client.result(
            client.send(
                command_id=3,
                type=RobotCommand.DELIVER,
                object_id=obj,
                person_id=person,
                region=true_region(sim, person),
            )  # fmt: skip
        )
        assert event.command_id == 3 and client.feedback[3]
        ok = event.type == RobotEvent.DELIVERED
        assert status == (GoalStatus.STATUS_SUCCEEDED if ok else GoalStatus.STATUS_ABORTED)
    else:  # not seen or not reached in time: ABORTED with the robot's reason
        assert status == GoalStatus.STATUS_ABORTED and event.reason

    status, event = client.result(client.send(command_id=4, type=RobotCommand.STOP))
    assert (status, event.type, event.command_id) == (
        GoalStatus.STATUS_SUCCEEDED, RobotEvent.DONE, 4)  # fmt: skip

    # A command the robot cannot try: ABORTED with the refusal, on the events too.
    status, event = client.result(
        client.send(command_id=5, type=RobotCommand.MOVE_TO, region="attic", duration_s=5.0)
    )
    assert status == GoalStatus.STATUS_ABORTED and event.refused
    assert "unknown region 'attic'" in event.reason
    events = client.node.msgs["/robot/events"]
    assert harness.spin_until(lambda: any(e.command_id == 5 for e in events), 10.0)


def test_a_cancel_stops_the_robot_and_a_newer_goal_preempts(harness):
    sim = harness.add(SimNode(context=harness.context, parameter_overrides=SLOW))
    client = Client(harness)
    office = sim.world.office
    far = max(office.regions, key=lambda r: np.hypot(*(r.mean - sim.world.robot_pose()[:2])))

    handle = client.send(command_id=1, type=RobotCommand.MOVE_TO, region=far.name,
                         duration_s=60.0)  # fmt: skip
    assert harness.spin_until(lambda: len(client.feedback[1]) >= 2, 60.0)  # driving
    cancel = handle.cancel_goal_async()
    assert harness.spin_until(cancel.done, 30.0)
    status, event = client.result(handle)
    assert status == GoalStatus.STATUS_CANCELED
    assert event.type == RobotEvent.FAILED and event.reason == "cancelled by its sender"
    assert sim.world.robot_state().running_id == 0
    t = sim.world.t
    assert harness.spin_until(lambda: sim.world.t > t + 1.0, 30.0)
    assert np.hypot(*sim.world.robot_twist()[:2]) < 0.05  # it stands still

    first = client.send(command_id=2, type=RobotCommand.MOVE_TO, region=far.name,
                        duration_s=60.0)  # fmt: skip
    assert harness.spin_until(lambda: client.feedback[2], 60.0)
    second = client.send(command_id=3, type=RobotCommand.MOVE_TO, region=far.name,
                         duration_s=2.0)  # fmt: skip
    status, event = client.result(first)
    assert status == GoalStatus.STATUS_ABORTED
    assert event.type == RobotEvent.FAILED and event.reason == "preempted by command 3"
    status, event = client.result(second)
    assert status == GoalStatus.STATUS_SUCCEEDED and event.command_id == 3


def test_a_goal_reusing_the_running_commands_id_preempts_it_and_each_gets_its_own_end(harness):
    """A client that numbers its goals carelessly (two with command id 1): the first ends
    ABORTED with the robot's "preempted by command 1", the second with its own command's end."""
    sim = harness.add(SimNode(context=harness.context, parameter_overrides=SLOW))
    client = Client(harness)
    far = max(sim.world.office.regions,
              key=lambda r: np.hypot(*(r.mean - sim.world.robot_pose()[:2])))  # fmt: skip
    first = client.send(command_id=1, type=RobotCommand.MOVE_TO, region=far.name,
                        duration_s=60.0)  # fmt: skip
    assert harness.spin_until(lambda: client.feedback[1], 60.0)
    second = client.send(command_id=1, type=RobotCommand.MOVE_TO, region=far.name,
                         duration_s=2.0)  # fmt: skip
    status, event = client.result(first)
    assert (status, event.reason) == (GoalStatus.STATUS_ABORTED, "preempted by command 1")
    status, event = client.result(second)
    assert status == GoalStatus.STATUS_SUCCEEDED
    assert event.type in (RobotEvent.DONE, RobotEvent.TIMED_OUT) and event.elapsed_s > 0
    # A refused goal of the running command's id leaves that command and its goal running.
    third = client.send(command_id=2, type=RobotCommand.MOVE_TO, region=far.name,
                        duration_s=60.0)  # fmt: skip
    assert harness.spin_until(lambda: client.feedback[2], 60.0)
    status, event = client.result(
        client.send(command_id=2, type=RobotCommand.MOVE_TO, region="attic", duration_s=1.0)
    )
    assert status == GoalStatus.STATUS_ABORTED and event.refused
    assert sim.world.robot_state().running_id == 2
    third.cancel_goal_async()
    status, event = client.result(third)
    assert status == GoalStatus.STATUS_CANCELED
