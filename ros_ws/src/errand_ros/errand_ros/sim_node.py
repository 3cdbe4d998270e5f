"""sim_node: the office simulator, owner of sim time."""

from __future__ import annotations

import time

from errand_interfaces.msg import RobotEvent
from rclpy.clock import Clock, ClockType
from rclpy.node import Node
from std_msgs.msg import Empty

from errand_ros import graph, health_reports
from errand_ros.msg_robot import command_from_msg
from errand_ros.params import ParameterError, build, declare
from errand_ros.runtime import spin_node
from errand_ros.sim_outputs import PUBLISHED, Pacer, SimOutputs
from errand_ros.sim_params import PARAMS
from office_sim import make_world
from office_sim.config import SimConfig
from office_sim.sensors import depth_config, laser_config


#: The longest the sim waits for the graph before it starts anyway (a node that never comes up
#: is one run.sh reports; on a loaded 2-core machine five nodes take several seconds to start).
WAIT_S = 60.0


class SimNode(Node):
    """The office simulator (office_sim) on the graph; it publishes /clock and owns sim time.

    ROS Parameters: see ``PARAMS`` (all read-only).
    Publishers: /clock, /map (transient local), /office (transient local), /scan, /depth/scan,
    /odom, /tf, /tf_static (transient local), /ground_truth/entities, /robot/events, /robot/state
    (transient local: what the robot holds and does, on every change).
    Subscribers: /robot/command.
    """

    def __init__(self, **kwargs):
        super().__init__("sim", **kwargs)
        p = declare(self, PARAMS)
        try:  # ranges were checked when declaring; this catches combinations
            laser = laser_config(p["laser_beams"], p["laser_range_max_m"], p["laser_noise_std_m"])
            depth = depth_config(
                p["depth_fov_rad"],
                p["depth_beams"],
                p["depth_range_max_m"],
                p["depth_noise_std_m"],
            )
        except ValueError as exc:
            raise ParameterError(f"laser_* / depth_* parameters: {exc}") from None
        self.world = make_world(
            p["office"],
            p["scenario"] or None,
            seed=p["seed"] if p["seed"] >= 0 else None,
            config=build(SimConfig, p, laser=laser, depth=depth),
            config_dir=p["config_dir"],
            num_tasks=p["num_tasks"],
        )
        self._p = p
        self.outputs = SimOutputs(self.world, p)
        self._pubs = {name: graph.publisher(self, name) for name in PUBLISHED}
        graph.subscribe(self, "/robot/command", self._on_command)
        for topic, msg in self.outputs.latched():
            self._pubs[topic].publish(msg)

        self.pacer = Pacer(p["real_time_factor"], p["physics_dt"])
        self._log_steps = max(1, int(round(p["rtf_log_period_s"] / p["physics_dt"])))
        # Sim time starts once the graph is up (a scenario's tasks accepted at t = 0, the policy
        # there to act on them), not while the other nodes are still starting.
        self._await_msgs = {t for t in p["wait_for_topics"] if t}
        self._await_pubs = [t for t in p["wait_for_publishers"] if t]
        self._waiting = p["wait_for_subscribers"] > 0 or bool(self._await_msgs or self._await_pubs)
        for topic in sorted(self._await_msgs):
            known = graph.TOPICS.get(topic)
            self.create_subscription(
                known.msg_class if known else Empty,
                topic,
                lambda _m, topic=topic: self._await_msgs.discard(topic),
                graph.subscription_qos(topic) if known else graph.LATCHED,
            )
        self._wait_since = time.monotonic()
        self.create_timer(0.002, self._tick, clock=Clock(clock_type=ClockType.STEADY_TIME))
        self.health = health_reports.sim(self)
        self.get_logger().info(
            f"office '{self.world.office.name}', {len(self.world.office.entities)} entities, "
            f"real_time_factor {p['real_time_factor']}"
        )

    def _subscribers_ready(self) -> bool:
        streams = [pub for name, pub in self._pubs.items() if not graph.TOPICS[name].latched]
        need = self._p["wait_for_subscribers"]
        no_pub = [t for t in self._await_pubs if self.count_publishers(t) < 1]
        if (not self._await_msgs and not no_pub
                and all(pub.get_subscription_count() >= need for pub in streams)):  # fmt: skip
            waited = [f"{need} subscriber(s) on every sensor topic"] if need else []
            waited += [f"{t} received" for t in self._p["wait_for_topics"] if t]
            waited += [f"a publisher on {t}" for t in self._await_pubs]
            if waited:
                self.get_logger().info(f"{', '.join(waited)}: starting sim time")
            return True
        if time.monotonic() - self._wait_since > WAIT_S:
            missing = sorted(self._await_msgs) + [f"a publisher on {t}" for t in no_pub]
            self.get_logger().warn(
                f"waited {WAIT_S:g} s for the graph "
                f"({', '.join(missing) or 'subscribers'} missing); starting anyway"
            )
            return True
        return False

    def _tick(self):
        if self._waiting:
            if not self._subscribers_ready():
                return
            self._waiting = False
            self.pacer.start(self.world.step_count)
        start = time.monotonic()
        budget = self.pacer.budget(self.world.step_count)
        n = 0
        while n < budget and (self.pacer.rtf > 0 or time.monotonic() - start < 0.02):
            self._step()
            n += 1

    def _step(self):
        w = self.world
        for topic, msg in self.outputs.events(w.step()):
            self._pubs[topic].publish(msg)
        for topic, msg in self.outputs.after_step():
            self._pubs[topic].publish(msg)
        if w.step_count % self._log_steps == 0:
            rtf = self.pacer.achieved(w.step_count)
            self.get_logger().info(f"sim t={w.t:.1f} s, achieved real-time factor {rtf:.1f}")
        if self._p["duration_s"] > 0 and w.t >= self._p["duration_s"] - 1e-9:
            self.get_logger().info(f"duration {self._p['duration_s']} s reached; stopping")
            raise SystemExit(0)

    def _on_command(self, msg):
        events = self.world.command(command_from_msg(msg))
        for ev in events:
            if ev.type == RobotEvent.FAILED:
                self.get_logger().warn(f"command {msg.command_id} failed: {ev.reason}")
        for topic, out in self.outputs.events(events):
            self._pubs[topic].publish(out)


def main(args=None):
    raise SystemExit(spin_node(SimNode, args))


if __name__ == "__main__":
    main()
