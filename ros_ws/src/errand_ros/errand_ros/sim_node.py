"""sim_node: the office simulator, owner of sim time."""

from __future__ import annotations

import time

from errand_interfaces.msg import RobotEvent
from rclpy.clock import Clock, ClockType
from rclpy.node import Node
from rosgraph_msgs.msg import Clock as ClockMsg
from std_msgs.msg import Empty
from tf2_msgs.msg import TFMessage

from errand_ros import conversions as cv
from errand_ros import graph
from errand_ros.params import Param, ParameterError, declare
from errand_ros.runtime import spin_node
from office_sim import CONFIG_DIR, make_world
from office_sim.sensors import depth_config, laser_config
from office_sim.world import SimConfig

PARAMS = [
    Param("office", "default", "office name under config_dir/offices, or a YAML path"),
    Param("scenario", "", "scenario YAML; empty = a random scenario on the office from seed"),
    Param("config_dir", str(CONFIG_DIR), "directory holding offices/ and scenarios/"),
    Param(
        "seed",
        -1,
        "seed of every random draw; -1 = the scenario's (0 for a generated one)",
        (-1, 2**31 - 1),
    ),
    Param("num_tasks", 3, "tasks of a generated scenario", (0, 50)),
    Param("physics_dt", 0.01, "physics step, sim seconds", (0.001, 0.1)),
    Param("substeps", 2, "pymunk sub-steps per physics step", (1, 50)),
    Param(
        "real_time_factor",
        1.0,
        "sim seconds per wall second; 0 = as fast as possible",
        (0.0, 1000.0),
    ),
    Param(
        "duration_s", 0.0, "stop after this many sim seconds; 0 = run until stopped", (0.0, 1e9)
    ),
    Param("laser_rate_hz", 10.0, "/scan rate, sim time", (0.1, 100.0)),
    Param("depth_rate_hz", 2.0, "/depth/scan rate, sim time", (0.1, 100.0)),
    Param("odom_rate_hz", 20.0, "/odom and /tf rate, sim time", (0.1, 100.0)),
    Param("ground_truth_rate_hz", 2.0, "/ground_truth/entities rate, sim time", (0.1, 100.0)),
    Param("laser_beams", 360, "laser beams over the full circle", (8, 4096)),
    Param("laser_range_max_m", 10.0, "laser maximum range, m", (0.5, 100.0)),
    Param("laser_noise_std_m", 0.01, "laser Gaussian range noise, m", (0.0, 1.0)),
    Param("depth_beams", 64, "depth camera beams across its field of view", (2, 2048)),
    Param(
        "depth_fov_rad",
        1.0471975511965976,
        "depth camera horizontal field of view, rad",
        (0.05, 3.14159),
    ),
    Param("depth_range_max_m", 4.0, "depth camera maximum range, m", (0.5, 50.0)),
    Param("depth_noise_std_m", 0.02, "depth camera Gaussian range noise, m", (0.0, 1.0)),
    Param("camera_offset_m", 0.1, "depth camera ahead of base_link, m", (0.0, 1.0)),
    Param("max_speed_mps", 0.8, "robot top speed, m/s", (0.05, 5.0)),
    Param("reach_m", 1.0, "pick-up and hand-over reach, m", (0.1, 5.0)),
    Param("manipulation_time_s", 1.0, "duration of PICK_UP and DELIVER, s", (0.0, 60.0)),
    Param("carry_capacity", 1, "objects the robot can hold at once", (1, 10)),
    Param(
        "wait_for_subscribers",
        0,
        "before stepping, wait (at most 30 wall s) until every sensor "
        "topic has this many subscribers (a recorder: 1)",
        (0, 100),
    ),
    Param(
        "wait_for_topic",
        "",
        "before stepping, wait (at most 30 wall s) for a latched message on this topic "
        "(a recorder's /recorder/ready)",
    ),
    Param(
        "rtf_log_period_s",
        10.0,
        "log the achieved real-time factor every this many sim s",
        (1.0, 3600.0),
    ),
]


def period_steps(p: dict, rate_param: str) -> int:
    """Physics steps between two publications at ``p[rate_param]``; the period must be a whole
    number of steps."""
    steps = 1.0 / (p[rate_param] * p["physics_dt"])
    if abs(steps - round(steps)) > 1e-6 * max(1.0, steps) or round(steps) < 1:
        raise ParameterError(
            f"parameter '{rate_param}' = {p[rate_param]}: its period must be a whole "
            f"number of physics_dt = {p['physics_dt']} s steps"
        )
    return int(round(steps))


class SimNode(Node):
    """The office simulator (office_sim) on the graph; it publishes /clock and owns sim time.

    ROS Parameters: see ``PARAMS`` (all read-only).
    Publishers: /clock, /map (transient local), /office (transient local), /scan, /depth/scan,
    /odom, /tf, /tf_static (transient local), /ground_truth/entities, /robot/events.
    Subscribers: /robot/command.
    """

    def __init__(self, **kwargs):
        super().__init__("sim", **kwargs)
        p = declare(self, PARAMS)
        self._rate_steps = {
            k: period_steps(p, k)
            for k in ("laser_rate_hz", "depth_rate_hz", "odom_rate_hz", "ground_truth_rate_hz")
        }
        laser = laser_config(p["laser_beams"], p["laser_range_max_m"], p["laser_noise_std_m"])
        depth = depth_config(
            p["depth_fov_rad"], p["depth_beams"], p["depth_range_max_m"], p["depth_noise_std_m"]
        )
        config = SimConfig(
            physics_dt=p["physics_dt"],
            substeps=p["substeps"],
            max_speed_mps=p["max_speed_mps"],
            reach_m=p["reach_m"],
            manipulation_time_s=p["manipulation_time_s"],
            carry_capacity=p["carry_capacity"],
            camera_offset_m=p["camera_offset_m"],
            laser=laser,
            depth=depth,
        )
        self.world = make_world(
            p["office"],
            p["scenario"] or None,
            seed=p["seed"] if p["seed"] >= 0 else None,
            config=config,
            config_dir=p["config_dir"],
        )
        self._p = p
        pub = {
            name: graph.publisher(self, name)
            for name in (
                "/clock",
                "/map",
                "/office",
                "/scan",
                "/depth/scan",
                "/odom",
                "/tf",
                "/tf_static",
                "/ground_truth/entities",
                "/robot/events",
            )
        }
        self._pub_clock, self._pub_scan = pub["/clock"], pub["/scan"]
        self._pub_depth, self._pub_odom, self._pub_tf = (
            pub["/depth/scan"],
            pub["/odom"],
            pub["/tf"],
        )
        self._pub_truth, self._pub_events = pub["/ground_truth/entities"], pub["/robot/events"]
        self._sensor_pubs = [p for n, p in pub.items() if not graph.TOPICS[n].latched]
        graph.subscribe(self, "/robot/command", self._on_command)

        stamp = cv.to_time(self.world.t)
        pub["/map"].publish(cv.occupancy_grid_msg(self.world.map_grid, stamp))
        pub["/office"].publish(cv.office_msg(self.world.office, self.world.region_graph(), stamp))
        pub["/tf_static"].publish(
            TFMessage(
                transforms=[
                    cv.transform(cv.BASE_FRAME, cv.LASER_FRAME, 0.0, 0.0, 0.0, stamp),
                    cv.transform(
                        cv.BASE_FRAME, cv.CAMERA_FRAME, config.camera_offset_m, 0.0, 0.0, stamp
                    ),
                ]
            )
        )
        self._wall0 = time.monotonic()  # wall clock only paces the sim; it never stamps anything
        self._steps0 = 0
        self._log_wall, self._log_t = self._wall0, 0.0
        self._log_steps = max(1, int(round(p["rtf_log_period_s"] / p["physics_dt"])))
        self._waiting = p["wait_for_subscribers"] > 0 or bool(p["wait_for_topic"])
        self._go_signal = not p["wait_for_topic"]
        if p["wait_for_topic"]:
            self.create_subscription(
                Empty,
                p["wait_for_topic"],
                lambda _m: setattr(self, "_go_signal", True),
                graph.LATCHED,
            )
        self.create_timer(0.002, self._tick, clock=Clock(clock_type=ClockType.STEADY_TIME))
        self.get_logger().info(
            f"office '{self.world.office.name}', {len(self.world.office.entities)} entities, "
            f"{len(self.world.tasks)} tasks, real_time_factor {p['real_time_factor']}"
        )

    def _subscribers_ready(self) -> bool:
        pubs = self._sensor_pubs
        need = self._p["wait_for_subscribers"]
        if self._go_signal and all(p.get_subscription_count() >= need for p in pubs):
            self.get_logger().info(
                f"every sensor topic has {need} subscriber(s)"
                + (f", {self._p['wait_for_topic']} received" if self._p["wait_for_topic"] else "")
                + "; starting"
            )
            return True
        if time.monotonic() - self._wall0 > 30.0:
            self.get_logger().warn("waited 30 s for subscribers; starting anyway")
            return True
        return False

    def _tick(self):
        if self._waiting:
            if not self._subscribers_ready():
                return
            self._waiting = False
            self._wall0 = time.monotonic()
        rtf, dt = self._p["real_time_factor"], self._p["physics_dt"]
        start = time.monotonic()
        if rtf > 0:
            due = int((start - self._wall0) * rtf / dt) - (self.world.step_count - self._steps0)
            budget = min(due, max(1, int(0.05 * rtf / dt)))  # at most 50 ms of sim work per tick
        else:
            budget = 1 << 30
        n = 0
        while n < budget and (rtf > 0 or time.monotonic() - start < 0.02):
            self._step()
            n += 1

    def _step(self):
        w = self.world
        for ev in w.step():
            self._pub_events.publish(cv.event_msg(ev))
        k, stamp = w.step_count, cv.to_time(w.t)
        self._pub_clock.publish(ClockMsg(clock=stamp))
        if k % self._rate_steps["odom_rate_hz"] == 0:
            pose = w.robot_pose()
            self._pub_odom.publish(cv.odometry_msg(pose, w.robot_twist(), stamp))
            self._pub_tf.publish(
                TFMessage(
                    transforms=[
                        cv.transform(cv.MAP_FRAME, cv.ODOM_FRAME, 0.0, 0.0, 0.0, stamp),
                        cv.transform(
                            cv.ODOM_FRAME, cv.BASE_FRAME, pose[0], pose[1], pose[2], stamp
                        ),
                    ]
                )
            )
        if k % self._rate_steps["laser_rate_hz"] == 0:
            ranges, _ = w.laser_scan()
            self._pub_scan.publish(
                cv.laser_scan_msg(
                    w.config.laser, ranges, stamp, cv.LASER_FRAME, 1.0 / self._p["laser_rate_hz"]
                )
            )
        if k % self._rate_steps["depth_rate_hz"] == 0:
            ranges, labels = w.depth_scan()
            self._pub_depth.publish(
                cv.laser_scan_msg(
                    w.config.depth,
                    ranges,
                    stamp,
                    cv.CAMERA_FRAME,
                    1.0 / self._p["depth_rate_hz"],
                    labels,
                )
            )
        if k % self._rate_steps["ground_truth_rate_hz"] == 0:
            self._pub_truth.publish(cv.entity_states_msg(w.ground_truth(), stamp))
        if k % self._log_steps == 0:
            now = time.monotonic()
            self.get_logger().info(
                f"sim t={w.t:.1f} s, achieved real-time factor "
                f"{(w.t - self._log_t) / max(now - self._log_wall, 1e-9):.1f}"
            )
            self._log_wall, self._log_t = now, w.t
        if self._p["duration_s"] > 0 and w.t >= self._p["duration_s"] - 1e-9:
            self.get_logger().info(f"duration {self._p['duration_s']} s reached; stopping")
            raise SystemExit(0)

    def _on_command(self, msg):
        for ev in self.world.command(cv.command_from_msg(msg)):
            out = cv.event_msg(ev)
            if out.type == RobotEvent.FAILED:
                self.get_logger().warn(f"command {msg.command_id} failed: {ev.reason}")
            self._pub_events.publish(out)


def main(args=None):
    raise SystemExit(spin_node(SimNode, args))


if __name__ == "__main__":
    main()
