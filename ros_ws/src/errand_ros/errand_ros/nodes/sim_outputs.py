"""What the simulator node publishes, and when: the messages of the world after each physics step
on a fixed schedule of whole physics steps (sim time), and the wall-clock pacing that holds a
real-time factor. Used by sim_node; no rclpy node of its own."""

from __future__ import annotations

import time

from geometry_msgs.msg import PoseStamped
from std_msgs.msg import Header
from nav_msgs.msg import Path
from rosgraph_msgs.msg import Clock as ClockMsg
from tf2_msgs.msg import TFMessage

from errand_ros.convert.stamps_frames import (
    BASE_FRAME,
    CAMERA_FRAME,
    LASER_FRAME,
    MAP_FRAME,
    ODOM_FRAME,
    to_time,
    transform,
)
from errand_ros.convert.office_msgs import occupancy_grid_msg, office_msg
from errand_ros.convert.robot_msgs import event_msg, robot_state_msg
from errand_ros.convert.sim_stream_msgs import entity_states_msg, laser_scan_msg, odometry_msg
from errand_ros.params.sim_params import RATES, SimNodeConfig

#: Every topic the simulator node publishes.
PUBLISHED = (
    *("/clock", "/map", "/office", "/scan", "/depth/scan", "/odom", "/tf", "/tf_static"),
    *("/ground_truth/entities", "/robot/events", "/robot/state", "/plan"),
)


class SimOutputs:
    """The messages of ``world``: the latched ones once, the streams after each step at the rates
    of ``config`` (the sim node's)."""

    def __init__(self, world, config: SimNodeConfig):
        self.world = world
        self._plan = None  # the path last published on /plan
        self.steps = {rate: config.period_steps(rate) for rate in RATES}
        self.period_s = {rate: 1.0 / getattr(config, rate) for rate in RATES}

    def latched(self) -> list[tuple[str, object]]:
        """/robot/state, /map, /office, /tf_static (base_link -> laser_link, camera_link) and an
        empty /plan."""
        w = self.world
        stamp = to_time(w.t)
        sensors = [
            transform(BASE_FRAME, LASER_FRAME, stamp=stamp),
            transform(BASE_FRAME, CAMERA_FRAME, stamp=stamp, x=w.config.camera_offset_m),
        ]
        return [
            ("/robot/state", robot_state_msg(w.robot_state())),
            ("/map", occupancy_grid_msg(w.map_grid, stamp)),
            ("/office", office_msg(w, stamp)),
            ("/tf_static", TFMessage(transforms=sensors)),
            ("/plan", Path(header=Header(stamp=stamp, frame_id=MAP_FRAME))),
        ]

    def events(self, events) -> list[tuple[str, object]]:
        """The robot's events as /robot/events, then the robot's state as it is after them on
        /robot/state (nothing when there were none)."""
        out = [("/robot/events", event_msg(ev)) for ev in events]
        return out + [("/robot/state", robot_state_msg(self.world.robot_state()))] if out else []

    def plan(self) -> list[tuple[str, object]]:
        """/plan when the robot's planned path is not the one last published (a new command, a
        re-aim, the end of a command: an empty path)."""
        path = self.world.commands.follower.path
        if path is self._plan:
            return []
        self._plan = path
        stamp = to_time(self.world.t)
        msg = Path()
        msg.header.stamp, msg.header.frame_id = stamp, MAP_FRAME
        for x, y in () if path is None else path:
            pose = PoseStamped()
            pose.header = msg.header
            pose.pose.position.x, pose.pose.position.y = float(x), float(y)
            pose.pose.orientation.w = 1.0
            msg.poses.append(pose)
        return [("/plan", msg)]

    def after_step(self) -> list[tuple[str, object]]:
        """/clock every step; /odom with /tf, /scan, /depth/scan and /ground_truth/entities when
        their period divides the step count."""
        w = self.world
        k, stamp = w.step_count, to_time(w.t)
        out = [("/clock", ClockMsg(clock=stamp))]
        due = {rate for rate, n in self.steps.items() if k % n == 0}
        if "odom_rate_hz" in due:
            pose = w.robot_pose()
            out.append(("/odom", odometry_msg(pose, w.robot_twist(), stamp)))
            odom = [
                transform(MAP_FRAME, ODOM_FRAME, stamp=stamp),
                transform(ODOM_FRAME, BASE_FRAME, stamp=stamp, x=pose[0], y=pose[1], yaw=pose[2]),
            ]
            out.append(("/tf", TFMessage(transforms=odom)))
        if "laser_rate_hz" in due:
            ranges, _ = w.laser_scan()
            period = self.period_s["laser_rate_hz"]
            msg = laser_scan_msg(
                w.config.laser, ranges, stamp=stamp, frame=LASER_FRAME, scan_period_s=period
            )
            out.append(("/scan", msg))
        if "depth_rate_hz" in due:
            ranges, labels = w.depth_scan()
            period = self.period_s["depth_rate_hz"]
            msg = laser_scan_msg(
                w.config.depth,
                ranges,
                stamp=stamp,
                frame=CAMERA_FRAME,
                scan_period_s=period,
                intensities=labels,
            )
            out.append(("/depth/scan", msg))
        if "ground_truth_rate_hz" in due:
            out.append(("/ground_truth/entities", entity_states_msg(w.ground_truth(), stamp)))
        return out


class Pacer:
    """How many physics steps to take now to hold ``rtf`` sim seconds per wall second (0 = as
    fast as possible). The wall clock only paces the simulation; it never stamps anything."""

    def __init__(self, rtf: float, physics_dt: float):
        self.rtf, self.dt = rtf, physics_dt
        self.start(0)

    def start(self, step_count: int) -> None:
        self._wall0, self._steps0 = time.monotonic(), step_count
        self._log_wall, self._log_steps = self._wall0, step_count

    def budget(self, step_count: int) -> int:
        """Steps due now: behind schedule, at most 50 ms of sim work per call."""
        if self.rtf <= 0:
            return 1 << 30
        due = int((time.monotonic() - self._wall0) * self.rtf / self.dt)
        return min(due - (step_count - self._steps0), max(1, int(0.05 * self.rtf / self.dt)))

    def achieved(self, step_count: int) -> float:
        """The real-time factor achieved since the last call."""
        now = time.monotonic()
        rtf = (step_count - self._log_steps) * self.dt / max(now - self._log_wall, 1e-9)
        self._log_wall, self._log_steps = now, step_count
        return rtf
