"""sim_node: the office simulator, owner of sim time."""

from __future__ import annotations

import time

from errand_interfaces.msg import RobotEvent
from rclpy.clock import Clock, ClockType
from rclpy.node import Node
from std_msgs.msg import Empty

from errand_ros import graph
from errand_ros.convert.robot_msgs import command_from_msg
from errand_ros.nodes.command_server import CommandServer
from errand_ros.health import node_reports
from errand_ros.nodes.sim_outputs import PUBLISHED, Pacer, SimOutputs
from errand_ros.params.descriptors import declare
from errand_ros.params.sim_params import PARAMS, config_from
from errand_ros.runtime import spin_node
from office_sim import make_world


#: Sim seconds between two feedback messages of the running command.
FEEDBACK_PERIOD_S = 0.5

#: The longest the sim waits for the graph before it starts anyway (a node that never comes up
#: is one run.sh reports; on a loaded 2-core machine five nodes take several seconds to start).
WAIT_S = 60.0


class SimNode(Node):
    """The office simulator (office_sim) on the graph; it publishes /clock and owns sim time.

    ROS Parameters: see ``PARAMS`` (all read-only), read once into ``config`` (SimNodeConfig).
    Publishers: /clock, /map (transient local), /office (transient local), /scan, /depth/scan,
    /odom, /tf, /tf_static (transient local), /ground_truth/entities, /robot/events, /robot/state
    (transient local: what the robot holds and does, on every change), /plan (transient local:
    the running command's planned path, on every (re)plan).
    Action server: /robot/command (errand_interfaces/action/Command, nodes.command_server):
    a goal starts its command, a newer one preempts it (ABORTED), a cancel stops the robot
    (CANCELED); feedback every ``FEEDBACK_PERIOD_S`` sim s.
    """

    def __init__(self, **kwargs):
        super().__init__("sim", **kwargs)
        self.config = c = config_from(declare(self, PARAMS))
        self.world = make_world(
            c.office,
            c.scenario or None,
            seed=c.seed if c.seed >= 0 else None,
            config=c.sim,
            config_dir=c.config_dir,
            num_tasks=c.num_tasks,
        )
        self.outputs = SimOutputs(self.world, c)
        self._pubs = {name: graph.publisher(self, name) for name in PUBLISHED}
        self.commands = CommandServer(self, self._on_command)
        for topic, msg in self.outputs.latched():
            self._pubs[topic].publish(msg)

        self.pacer = Pacer(c.real_time_factor, c.sim.physics_dt)
        self._log_steps = c.sim.steps(c.rtf_log_period_s)
        self._feedback_steps = c.sim.steps(FEEDBACK_PERIOD_S)
        # Sim time starts once the graph is up (a scenario's tasks accepted at t = 0, the policy
        # there to act on them), not while the other nodes are still starting.
        self._await_msgs = {t for t in c.wait_for_topics if t}
        self._await_pubs = [t for t in c.wait_for_publishers if t]
        self._waiting = c.wait_for_subscribers > 0 or bool(self._await_msgs or self._await_pubs)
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
        self.health = node_reports.sim(self)
        self.get_logger().info(
            f"office '{self.world.office.name}', {len(self.world.office.entities)} entities, "
            f"real_time_factor {c.real_time_factor}"
        )

    def _subscribers_ready(self) -> bool:
        streams = [pub for name, pub in self._pubs.items() if not graph.TOPICS[name].latched]
        need = self.config.wait_for_subscribers
        no_pub = [t for t in self._await_pubs if not self._has_source(t)]
        if (not self._await_msgs and not no_pub
                and all(pub.get_subscription_count() >= need for pub in streams)):  # fmt: skip
            waited = [f"{need} subscriber(s) on every sensor topic"] if need else []
            waited += [f"{t} received" for t in self.config.wait_for_topics if t]
            waited += [self._source(t) for t in self._await_pubs]
            if waited:
                self.get_logger().info(f"{', '.join(waited)}: starting sim time")
            return True
        if time.monotonic() - self._wait_since > WAIT_S:
            missing = sorted(self._await_msgs) + [self._source(t) for t in no_pub]
            self.get_logger().warn(
                f"waited {WAIT_S:g} s for the graph "
                f"({', '.join(missing) or 'subscribers'} missing); starting anyway"
            )
            return True
        return False

    def destroy_node(self):
        self.commands.destroy()  # Node.destroy_node leaves action servers
        return super().destroy_node()

    def _has_source(self, name: str) -> bool:
        """A publisher of topic ``name``; for the command action, a client of it."""
        if name == graph.COMMAND_ACTION:
            return self.count_clients(f"{name}/_action/send_goal") > 0
        return self.count_publishers(name) > 0

    @staticmethod
    def _source(name: str) -> str:
        return f"a client of {name}" if name == graph.COMMAND_ACTION else f"a publisher on {name}"

    def _tick(self):
        for command_id in self.commands.take_cancels():
            self._publish_events(self.world.cancel(command_id))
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
        self._publish_events(w.step())
        if w.step_count % self._feedback_steps == 0:
            self.commands.feedback(w.commands.progress())
        for topic, msg in self.outputs.plan() + self.outputs.after_step():
            self._pubs[topic].publish(msg)
        if w.step_count % self._log_steps == 0:
            rtf = self.pacer.achieved(w.step_count)
            self.get_logger().info(f"sim t={w.t:.1f} s, achieved real-time factor {rtf:.1f}")
        duration = self.config.duration_s
        if duration > 0 and w.t >= duration - 1e-9:
            self.get_logger().info(f"duration {duration} s reached; stopping")
            raise SystemExit(0)

    def _on_command(self, msg):
        events = self.world.command(command_from_msg(msg))
        for ev in events:
            if ev.type == RobotEvent.FAILED:
                self.get_logger().warn(f"command {ev.command_id} failed: {ev.reason}")
        self._publish_events(events)

    def _publish_events(self, events) -> None:
        """The robot's events on /robot/events (each ending its command's goal), then its state."""
        for topic, out in self.outputs.events(events):
            self._pubs[topic].publish(out)
            if topic == "/robot/events":
                self.commands.ended(out)
        for topic, out in self.outputs.plan():
            self._pubs[topic].publish(out)


def main(args=None):
    raise SystemExit(spin_node(SimNode, args))


if __name__ == "__main__":
    main()
