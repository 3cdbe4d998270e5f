"""nav2_adapter_node against a fake Nav2 robot: a MOVE_TO becomes a NavigateToPose goal to the
region's mean in map and ends with it (DONE, or FAILED with Nav2's error); a cancel, a
preempting goal, a STOP and the time limit cancel the Nav2 goal; PICK_UP, DELIVER and unknown
regions are refused; /robot/events and /robot/state follow office_sim's semantics. Wall time
(use_sim_time false), short durations; every wait is on a condition."""

import math

import numpy as np
import pytest
import rclpy
from action_msgs.msg import GoalStatus
from errand_interfaces.action import Command
from errand_interfaces.msg import RobotCommand, RobotEvent, RobotState
from errand.bags.schema import type_hash
from errand_ros import graph
from errand_ros.convert.office_msgs import office_msg
from errand_ros.convert.stamps_frames import quaternion_yaw, to_time
from errand_ros.nodes.command_server import CANCELLED
from errand_ros.nodes.nav2_adapter_node import Nav2AdapterNode
from geometry_msgs.msg import PoseStamped
from nav2_msgs.action import NavigateToPose
from nav_msgs.msg import Odometry
from nodeutil import CommandClient, Recorder
from office_sim import make_world
from rclpy import qos
from rclpy.action import ActionServer, CancelResponse, GoalResponse
from rclpy.node import Node
from rclpy.parameter import Parameter
from rclpy.task import Future

MOVE_TO, PICK_UP, DELIVER, STOP = (RobotCommand.MOVE_TO, RobotCommand.PICK_UP,
                                   RobotCommand.DELIVER, RobotCommand.STOP)  # fmt: skip
FAST = [Parameter("tick_period_s", value=0.02), Parameter("feedback_period_s", value=0.1)]
#: Where the fake robot starts (map frame) and its /odom says it is.
START = np.array([1.0, 1.0])
#: Nav2's error of an aborted goal in the fake.
NO_PATH = (204, "no valid path found")


class FakeNav2(Node):
    """A NavigateToPose server: each goal's pose moves from the robot's place towards the goal in
    ``steps`` steps of ``step_s`` wall seconds, with a feedback per step, and the goal succeeds;
    with ``mode`` "hold" it stops after its first step, with "abort" it aborts with ``NO_PATH``.
    A cancel ends it CANCELED. ``goals`` and ``ends`` hold every goal and how it ended."""

    def __init__(self, context, steps=6, step_s=0.05):
        super().__init__("fake_nav2", context=context)
        self.mode, self.steps, self.here = "arrive", steps, START.copy()
        self.goals, self.ends, self.distances = [], [], []
        self._active = []  # [goal index, handle, start, steps done, its end (Future)]
        self.server = ActionServer(
            self, NavigateToPose, "/navigate_to_pose", execute_callback=self._execute,
            goal_callback=lambda _g: GoalResponse.ACCEPT,
            cancel_callback=lambda _h: CancelResponse.ACCEPT,
        )  # fmt: skip
        self.create_timer(step_s, self._step)

    async def _execute(self, handle):
        end, i = Future(), len(self.goals)
        self.goals.append(handle.request)
        self.ends.append(None)
        self._active.append([i, handle, self.here.copy(), 0, end])
        self.ends[i] = how = await end
        result = NavigateToPose.Result()
        if how == "succeeded":
            handle.succeed()
        elif how == "canceled":
            handle.canceled()
        else:
            result.error_code, result.error_msg = NO_PATH
            handle.abort()
        return result

    def _step(self):
        for entry in list(self._active):
            i, handle, start, k, end = entry
            p = self.goals[i].pose.pose.position
            goal = np.array([p.x, p.y])
            how = "canceled" if handle.is_cancel_requested else None
            if how is None and self.mode == "abort":
                how = "aborted"
            if how is None:
                entry[3] = k = k + (self.mode == "arrive" or k == 0)
                self.here = start + (goal - start) * min(1.0, k / self.steps)
                fb = NavigateToPose.Feedback(
                    distance_remaining=float(np.hypot(*(goal - self.here)))
                )
                fb.current_pose.header.frame_id = "map"
                fb.current_pose.pose.position.x, fb.current_pose.pose.position.y = self.here
                self.distances.append(fb.distance_remaining)
                handle.publish_feedback(fb)
                how = "succeeded" if k >= self.steps else None
            if how is not None:
                self._active.remove(entry)
                end.set_result(how)


class Rig:
    """The adapter, the fake Nav2 robot, /office and /odom, and an errand client that keeps every
    feedback, event and state."""

    def __init__(self, harness, nav2=True):
        self.harness, ctx = harness, harness.context
        self.adapter = harness.add(Nav2AdapterNode(context=ctx, parameter_overrides=FAST))
        self.nav2 = harness.add(FakeNav2(ctx)) if nav2 else None
        world = harness.add(rclpy.create_node("world", context=ctx))
        self.office = office_msg(make_world("default", seed=0), to_time(0.0))
        pub = {t: world.create_publisher(graph.TOPICS[t].msg_class, t, graph.TOPICS[t].qos)
               for t in ("/office", "/odom")}  # fmt: skip
        pub["/office"].publish(self.office)
        self.means = {r.name: np.array([r.mean_x, r.mean_y]) for r in self.office.regions}
        deep = qos.QoSProfile(depth=100, durability=qos.DurabilityPolicy.TRANSIENT_LOCAL)
        self.rec = harness.add(Recorder(ctx, [("/robot/events", RobotEvent, 100),
                                              ("/robot/state", RobotState, deep)]))  # fmt: skip
        self.commands = CommandClient(harness, self.rec, result_timeout_s=60.0)
        self.send, self.result = self.commands.send, self.commands.result
        self.feedback = self.commands.feedback
        assert harness.spin_until(lambda: self.adapter.regions, 30.0)
        odom = Odometry()
        odom.header.frame_id, odom.child_frame_id = "odom", "base_link"
        odom.pose.pose.position.x, odom.pose.pose.position.y = START
        assert harness.spin_until(
            lambda: pub["/odom"].publish(odom) or self.adapter.frames.newest_odom_ns is not None,
            30.0,
        )
        assert harness.spin_until(self.commands.action.server_is_ready, 30.0)

    def events(self, command_id):
        return [e for e in self.rec.msgs["/robot/events"] if e.command_id == command_id]

    def wait(self, condition, timeout_s=30.0):
        assert self.harness.spin_until(condition, timeout_s)


@pytest.fixture
def rig(harness):
    return Rig(harness)


def test_a_move_to_is_a_nav2_goal_to_the_region_mean_and_ends_done(rig):
    region = rig.office.regions[-1].name
    rig.nav2.mode = "hold"  # until errand's feedback has carried a distance of Nav2's
    handle = rig.send(command_id=1, type=MOVE_TO, region=region, duration_s=60.0, task_id=7)
    nav, fb = rig.nav2.distances, rig.feedback[1]
    rig.wait(lambda: any(abs(f.distance_left_m - d) < 1e-3 for f in fb for d in nav))
    rig.nav2.mode = "arrive"
    status, event = rig.result(handle)
    assert status == GoalStatus.STATUS_SUCCEEDED
    assert (event.type, event.command_id, event.task_id) == (RobotEvent.DONE, 1, 7)
    (goal,) = rig.nav2.goals
    pose = goal.pose.pose
    assert goal.pose.header.frame_id == "map"
    assert np.allclose([pose.position.x, pose.position.y], rig.means[region])
    dx, dy = rig.means[region] - START  # facing from the robot (its /odom) to the region
    assert math.isclose(quaternion_yaw(pose.orientation), math.atan2(dy, dx), abs_tol=1e-6)
    # Before Nav2's first feedback, the straight line from the robot; then Nav2's.
    known = [math.hypot(dx, dy), *nav]
    assert all(any(abs(f.distance_left_m - d) < 1e-3 for d in known) for f in fb)
    assert all(f.phase == Command.Feedback.PHASE_DRIVING for f in fb)
    assert all(0 < f.time_left_s <= 60.0 and f.elapsed_s >= 0 for f in fb)
    # Events: STARTED, then DONE; the state shows it running, then nothing running.
    rig.wait(lambda: len(rig.events(1)) == 2)
    assert [e.type for e in rig.events(1)] == [RobotEvent.STARTED, RobotEvent.DONE]
    assert all(e.header.frame_id == "map" and not e.held for e in rig.events(1))
    states = rig.rec.msgs["/robot/state"]
    rig.wait(lambda: states and states[-1].running_id == 0)
    assert any((s.running_id, s.running_type) == (1, MOVE_TO) for s in states)
    last = states[-1]
    assert (last.last_command_id, list(last.held), list(last.handovers)) == (1, [], [])


def test_a_cancel_of_the_errand_goal_cancels_the_nav2_goal(rig):
    rig.nav2.mode = "hold"
    handle = rig.send(command_id=1, type=MOVE_TO, region=rig.office.regions[0].name,
                      duration_s=60.0)  # fmt: skip
    rig.wait(lambda: len(rig.feedback[1]) >= 2)
    cancel = handle.cancel_goal_async()
    rig.wait(cancel.done)
    status, event = rig.result(handle)
    assert status == GoalStatus.STATUS_CANCELED
    assert (event.type, event.reason) == (RobotEvent.FAILED, CANCELLED)
    rig.wait(lambda: rig.nav2.ends == ["canceled"])


def test_a_newer_goal_or_a_stop_preempts_and_cancels_the_nav2_goal(rig):
    rig.nav2.mode = "hold"
    a, b = rig.office.regions[0].name, rig.office.regions[1].name
    first = rig.send(command_id=1, type=MOVE_TO, region=a, duration_s=60.0)
    rig.wait(lambda: rig.feedback[1])
    second = rig.send(command_id=2, type=MOVE_TO, region=b, duration_s=60.0)
    status, event = rig.result(first)
    assert (status, event.type) == (GoalStatus.STATUS_ABORTED, RobotEvent.FAILED)
    assert event.reason == "preempted by command 2"
    rig.wait(lambda: len(rig.nav2.goals) == 2 and rig.nav2.ends[0] == "canceled")
    assert np.allclose([rig.nav2.goals[1].pose.pose.position.x,
                        rig.nav2.goals[1].pose.pose.position.y], rig.means[b])  # fmt: skip
    status, event = rig.result(rig.send(command_id=3, type=STOP))
    assert (status, event.type) == (GoalStatus.STATUS_SUCCEEDED, RobotEvent.DONE)
    status, event = rig.result(second)
    assert (status, event.reason) == (GoalStatus.STATUS_ABORTED, "preempted by command 3")
    rig.wait(lambda: rig.nav2.ends == ["canceled", "canceled"])
    rig.wait(lambda: rig.rec.msgs["/robot/state"][-1].last_command_id == 3)
    assert rig.rec.msgs["/robot/state"][-1].running_id == 0


def test_the_duration_elapsing_times_out_and_cancels_the_nav2_goal(rig):
    rig.nav2.mode = "hold"
    here = rig.office.regions[0].name
    status, event = rig.result(rig.send(command_id=1, type=MOVE_TO, region=here, duration_s=0.5))
    assert status == GoalStatus.STATUS_SUCCEEDED  # a MOVE_TO's TIMED_OUT is a normal end
    assert event.type == RobotEvent.TIMED_OUT and event.elapsed_s >= 0.5 - 1e-6
    rig.wait(lambda: rig.nav2.ends == ["canceled"])


def test_nav2_aborting_fails_the_command_with_its_error(rig):
    rig.nav2.mode = "abort"
    here = rig.office.regions[0].name
    status, event = rig.result(rig.send(command_id=1, type=MOVE_TO, region=here, duration_s=30.0))
    assert (status, event.type, event.refused) == (GoalStatus.STATUS_ABORTED, RobotEvent.FAILED,
                                                   False)  # fmt: skip
    assert str(NO_PATH[0]) in event.reason and NO_PATH[1] in event.reason
    assert rig.nav2.ends == ["aborted"]


@pytest.mark.parametrize(
    "fields,why",
    [
        (dict(type=PICK_UP, object_id="mug"), "no manipulation through this adapter"),
        (dict(type=DELIVER, object_id="mug", person_id="alice"), "no manipulation"),
        (dict(type=MOVE_TO, region="attic", duration_s=5.0), "unknown region 'attic' in office"),
        (dict(type=MOVE_TO, duration_s=0.0), "MOVE_TO needs duration_s > 0"),
        (dict(type=9), "unknown command type 9"),
    ],
    ids=["pick_up", "deliver", "unknown_region", "no_duration", "unknown_type"],
)
def test_what_the_robot_cannot_try_is_refused_without_preempting(rig, fields, why):
    rig.nav2.mode = "hold"
    here = rig.office.regions[0].name
    running = rig.send(command_id=1, type=MOVE_TO, region=here, duration_s=60.0)
    rig.wait(lambda: len(rig.nav2.goals) == 1)
    status, event = rig.result(rig.send(command_id=2, **{"region": here, **fields}))
    assert (status, event.type, event.refused) == (GoalStatus.STATUS_ABORTED, RobotEvent.FAILED,
                                                   True)  # fmt: skip
    assert why in event.reason, event.reason
    rig.wait(lambda: rig.events(2))
    assert rig.events(2)[0].refused  # on /robot/events too, and in the state's refusals
    rig.wait(lambda: [r.command_id for r in rig.rec.msgs["/robot/state"][-1].refusals] == [2])
    assert rig.adapter.running.cmd.command_id == 1 and rig.nav2.ends == [None]
    running.cancel_goal_async()
    assert rig.result(running)[0] == GoalStatus.STATUS_CANCELED


def test_a_move_to_waits_for_nav2s_server(harness):
    rig = Rig(harness, nav2=False)
    handle = rig.send(command_id=1, type=MOVE_TO, region=rig.office.regions[0].name,
                      duration_s=60.0)  # fmt: skip
    rig.wait(lambda: rig.events(1))
    assert rig.events(1)[0].type == RobotEvent.STARTED  # at once, Nav2 or not
    rig.nav2 = harness.add(FakeNav2(harness.context))
    status, event = rig.result(handle)
    assert (status, event.type) == (GoalStatus.STATUS_SUCCEEDED, RobotEvent.DONE)
    assert len(rig.nav2.goals) == 1


#: The type hashes of ros-jazzy-nav2-msgs' share/nav2_msgs/action/NavigateToPose.json.
JAZZY = {
    "Goal": "RIHS01_22a9dffbd6733011220460bd52edbc7843c8fc86282d40bc7ad3ca176a9dec10",
    "Result": "RIHS01_ddbff7fc6d1e51d774d5defdb8398a57cb23fa8709355002d676408bb4860b85",
    "Feedback": "RIHS01_9ebc544c7d41bd8c6060b191bf9f5e4ddca6c2f61ee9e04fcb62ed5d67218a33",
    "FeedbackMessage": "RIHS01_9d1f6fa2eb975ce733b419ac2e97b134d8ff92b6478b6559feed9a50bdfd82b3",
    "SendGoal": "RIHS01_a4fcb3bee1bf32e21a0e541a943b221aa0826996e2c98f079b47022b256f48b5",
    "GetResult": "RIHS01_c407920357d566771e8882b4ef4d1f1a84ee922d609920ccd57faa6d6e391dc5",
}


@pytest.mark.parametrize("part", sorted(JAZZY))
def test_the_vendored_navigate_to_pose_is_nav2_jazzys(part):
    """Wire compatibility with a Nav2 Jazzy robot: the generated type hashes are upstream's."""
    assert type_hash(f"nav2_msgs/action/NavigateToPose_{part}") == JAZZY[part]
    assert isinstance(NavigateToPose.Goal().pose, PoseStamped)
