"""nav2_adapter_node: errand's command action on a Nav2 robot's NavigateToPose (docs/robot.md)."""

from __future__ import annotations

import math
from types import SimpleNamespace

from action_msgs.msg import GoalStatus
from errand_interfaces.msg import Refusal, RobotCommand as C, RobotEvent as E, RobotState
from errand_spec.codes import COMMAND_NAMES, PREEMPTED_REASON
from geometry_msgs.msg import Point, Pose, PoseStamped
from nav2_msgs.action import NavigateToPose
from rclpy.action import ActionClient
from rclpy.node import Node
from std_msgs.msg import Header

from errand_ros import graph
from errand_ros.convert.frame_tree import FrameTree
from errand_ros.convert.stamps_frames import MAP_FRAME, yaw_quaternion
from errand_ros.nodes.command_server import CANCELLED, CommandServer
from errand_ros.params.descriptors import declare
from errand_ros.params.nav2_adapter_params import PARAMS, config_from
from errand_ros.runtime import now_s, spin_node

KNOWN = ", ".join(f"{k} {v}" for k, v in COMMAND_NAMES.items())  #: as office_sim names them
NO_HANDS = ("a Nav2 robot has no manipulation through this adapter: it serves MOVE_TO and STOP "
            "only (a robot with an arm serves PICK_UP, DELIVER and PUT_DOWN itself)")  # fmt: skip
REFUSALS_KEPT = 16  #: how many of its latest refusals /robot/state keeps (as office_sim)


class Nav2AdapterNode(Node):
    """errand's robot for a Nav2 robot: a MOVE_TO is a NavigateToPose goal to the region's mean,
    with office_sim's semantics; PICK_UP, DELIVER and PUT_DOWN are refused. ROS Parameters:
    ``PARAMS``. Subscribers: /office, /odom and /tf. Publishers: /robot/events, /robot/state
    (latched). Action server: /robot/command. Action client: ``action``
    (nav2_msgs/action/NavigateToPose)."""

    def __init__(self, **kwargs):
        super().__init__("nav2_adapter", **kwargs)
        self.config = c = config_from(declare(self, PARAMS))
        self.office, self.regions = "", {}  # the office's name, {region: (x, y) of its mean}
        self.frames = FrameTree(odom_buffer=2)
        self.running = None  # SimpleNamespace(cmd, t0: its start, node s, sent, goal, left_m)
        self.last_command_id, self.refusals = 0, []
        self._pubs = {t: graph.publisher(self, t) for t in ("/robot/events", "/robot/state")}
        self.nav = ActionClient(self, NavigateToPose, c.action)
        self.commands = CommandServer(self, self._on_command)
        for topic, callback in (("/office", self._on_office), ("/odom", self.frames.on_odom),
                                ("/tf", self.frames.on_tf)):  # fmt: skip
            graph.subscribe(self, topic, callback)
        missing = (f"no Nav2 server of {c.action} after {graph.AWAIT_S:g} s; MOVE_TO goals wait "
                   "for it")  # fmt: skip
        self._nav_ready = graph.ServerWait(self, self.nav, lambda: missing)
        self._fed_s = -math.inf
        self.create_timer(c.tick_period_s, self._tick)
        self._publish([])
        self.get_logger().info(f"serving {graph.COMMAND_ACTION} with Nav2's {c.action}")

    def _on_office(self, msg) -> None:
        self.office, self.regions = msg.name, {r.name: (r.mean_x, r.mean_y) for r in msg.regions}

    def _problem(self, cmd: C) -> str:
        """Why the robot cannot even try ``cmd`` ("" when it can), in office_sim's words."""
        if cmd.type not in COMMAND_NAMES:
            return f"unknown command type {cmd.type} (known: {KNOWN})"
        if cmd.type in (C.PICK_UP, C.DELIVER, C.PUT_DOWN):
            return NO_HANDS
        if cmd.type == C.MOVE_TO and cmd.region not in self.regions:
            known = ", ".join(self.regions) if self.regions else "none: no /office received yet"
            return f"unknown region '{cmd.region}' in office '{self.office}' (known: {known})"
        if cmd.type == C.MOVE_TO and not (math.isfinite(cmd.duration_s) and cmd.duration_s > 0):
            return f"MOVE_TO needs duration_s > 0, got {cmd.duration_s}"
        return ""

    def _on_command(self, cmd: C) -> None:
        """Start ``cmd`` (CommandServer's start) and publish the events it causes at once."""
        self.last_command_id = max(self.last_command_id, cmd.command_id)
        if why := self._problem(cmd):
            return self._publish([self._event(E.FAILED, cmd, why, refused=True)])
        preempted = PREEMPTED_REASON.format(cmd.command_id)
        events = [self._end(E.FAILED, preempted)] if self.running is not None else []
        if cmd.type == C.STOP:
            return self._publish([*events, self._event(E.DONE, cmd)])
        left = math.hypot(*self._offset(cmd))  # until Nav2's first distance_remaining
        self.running = SimpleNamespace(cmd=cmd, t0=now_s(self), sent=False, goal=None, left_m=left)
        self._publish([*events, self._event(E.STARTED, cmd)])
        self._send()

    def _send(self) -> None:
        """The running MOVE_TO's NavigateToPose goal, once Nav2's server is there: the region's
        mean in map, facing from the robot to it (the identity before an /odom)."""
        run = self.running
        if run is None or run.sent or not self._nav_ready():
            return
        run.sent, (x, y), (dx, dy) = True, self.regions[run.cmd.region], self._offset(run.cmd)
        yaw = math.atan2(dy, dx) if self.config.face_goal else 0.0  # atan2(0, 0) = 0: identity
        pose = Pose(position=Point(x=x, y=y), orientation=yaw_quaternion(yaw))
        header = Header(stamp=self.get_clock().now().to_msg(), frame_id=MAP_FRAME)
        goal = NavigateToPose.Goal(pose=PoseStamped(header=header, pose=pose),
                                   behavior_tree=self.config.behavior_tree)  # fmt: skip
        fed = lambda m: setattr(run, "left_m", float(m.feedback.distance_remaining))  # noqa
        sent = self.nav.send_goal_async(goal, feedback_callback=fed)
        sent.add_done_callback(lambda f: self._accepted(run, f.result()))

    def _offset(self, cmd: C) -> tuple[float, float]:
        """From base_link (newest /odom, in map by /tf) to the goal; (0, 0) before an /odom."""
        newest, (x, y) = self.frames.newest_odom_ns, self.regions[cmd.region]
        here = None if newest is None else self.frames.base_pose(newest)
        return (0.0, 0.0) if here is None else (x - here[0], y - here[1])

    def _accepted(self, run, handle) -> None:
        if self.running is run and not handle.accepted:
            self._publish([self._end(E.FAILED, f"Nav2's {self.config.action} rejected the goal")])
        if not handle.accepted:
            return
        run.goal = handle
        if self.running is not run:  # it ended while its goal was on the way
            return handle.cancel_goal_async()
        handle.get_result_async().add_done_callback(lambda f: self._nav_ended(run, f.result()))

    def _nav_ended(self, run, response) -> None:
        if self.running is not run:
            return
        run.goal, status, r = None, response.status, response.result  # ended: nothing to cancel
        if status == GoalStatus.STATUS_SUCCEEDED:
            return self._publish([self._end(E.DONE)])
        why = f"Nav2 ended the goal with status {status} (cancelled by another client?)"
        if status == GoalStatus.STATUS_ABORTED:
            why = f"Nav2 aborted: error {r.error_code}: {r.error_msg}"
        self._publish([self._end(E.FAILED, why)])

    def _tick(self) -> None:
        """Cancels, the wait for Nav2, the time limit and the feedback of the running command."""
        for command_id in self.commands.take_cancels():
            if self.running is not None and self.running.cmd.command_id == command_id:
                self._publish([self._end(E.FAILED, CANCELLED)])
        self._send() if self.running is not None else self._nav_ready()
        if (run := self.running) is None:
            return
        elapsed = (now := now_s(self)) - run.t0
        if elapsed >= run.cmd.duration_s - 1e-9:
            why = "duration elapsed before reaching the region"
            return self._publish([self._end(E.TIMED_OUT, why)])
        if now - self._fed_s >= self.config.feedback_period_s - 1e-9:
            self._fed_s = now
            self.commands.feedback(SimpleNamespace(
                command_id=run.cmd.command_id, phase="driving", elapsed_s=elapsed,
                distance_left_m=run.left_m, time_left_s=run.cmd.duration_s - elapsed,
            ))  # fmt: skip

    def _end(self, etype: int, reason: str = "") -> E:
        """The running command ends with ``etype``; its Nav2 goal, if it runs, is cancelled."""
        run, event, self.running = self.running, self._event(etype, self.running.cmd, reason), None
        if run.goal is not None:
            run.goal.cancel_goal_async()
        return event

    def _event(self, etype: int, cmd: C, reason: str = "", refused: bool = False) -> E:
        run, stamp = self.running, self.get_clock().now().to_msg()
        if refused:
            self.refusals = [*self.refusals, Refusal(
                command_id=cmd.command_id, task_id=cmd.task_id, object_id=cmd.object_id,
                reason=reason, stamp=stamp)][-REFUSALS_KEPT:]  # fmt: skip
        elapsed = now_s(self) - run.t0 if run is not None and run.cmd is cmd else 0.0
        event = E(command_id=cmd.command_id, command_type=cmd.type, type=etype, region=cmd.region,
                  object_id=cmd.object_id, person_id=cmd.person_id, task_id=cmd.task_id,
                  reason=reason, elapsed_s=elapsed, refused=refused)  # fmt: skip
        event.header.stamp, event.header.frame_id = stamp, MAP_FRAME
        return event

    def _publish(self, events) -> None:
        """Every event on /robot/events (ending its goal), then /robot/state."""
        for event in events:
            self._pubs["/robot/events"].publish(event)
            self.commands.ended(event)
        cmd = self.running.cmd if self.running is not None else C()
        state = RobotState(last_command_id=self.last_command_id, refusals=list(self.refusals))
        state.running_id, state.running_type = cmd.command_id, cmd.type  # holds nothing, ever
        state.header.stamp, state.header.frame_id = self.get_clock().now().to_msg(), MAP_FRAME
        self._pubs["/robot/state"].publish(state)

    def destroy_node(self):
        self.commands.destroy()  # Node.destroy_node leaves action servers and clients
        self.nav.destroy()
        return super().destroy_node()


def main(args=None):
    raise SystemExit(spin_node(Nav2AdapterNode, args))


if __name__ == "__main__":
    main()
