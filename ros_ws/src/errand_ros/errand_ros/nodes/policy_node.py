"""policy_node: task-level decisions (thesis 7.5) from the beliefs, the task queue, the robot."""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

import numpy as np
from errand.policy import Agent, PolicyState
from errand.policy.spec import PolicyContext, kind_of, make_policy
from errand.policy.weights import save_weights
from rclpy.node import Node

from errand_ros import graph
from errand_ros.convert.belief_msgs import beliefs_dict
from errand_ros.convert.marker_msgs import decision_markers
from errand_ros.convert.office_msgs import policy_context
from errand_ros.convert.robot_msgs import command_msg, decision_msg
from errand_ros.convert.stamps_frames import to_time
from errand_ros.convert.task_msgs import task_views
from errand_ros.health import node_reports
from errand_ros.nodes.standing import PlanAhead, Standing, how_made
from errand_ros.nodes.robot_view import RobotCommander, RobotView
from errand_ros.nodes.smoothed_client import SmoothedBeliefsClient
from errand_ros.params.descriptors import declare
from errand_ros.params.policy_params import PARAMS, config_from, shaped_reward_warning
from errand_ros.runtime import log_stats_ms, now_s, spin_node


class PolicyNode(Node):
    """Decides the robot's next command whenever its previous one ends.

    ROS Parameters: ``PARAMS`` (read-only), read once into ``config``. Subscribers: /office,
    /beliefs, /tasks, /odom, /robot/events, /robot/state (a restarted node takes over from it).
    Action client: /robot/command (errand_interfaces/action/Command: each decision a goal), made
    with the agent, so that the simulator, which starts sim time on seeing it, waits for the build.
    Publishers: /policy/decision (candidates with their scores, the choice, the reward since the
    previous decision), /policy/markers (the choice and the runner-up). Idles with no open task
    and nothing held; decides once the robot's action server is up. A task that ends while its
    command runs has the goal cancelled (``Agent.stale``); a held object no task wants is put down.
    Service client (sarsa, learning, smoothing k > 0 or mu): /tracker/smoothed_at, the smoothed
    beliefs at the stamps the next backup needs (k: the decision k back; mu: every decision in
    the traces' window), asked for before each decision.
    A planner with ``ahead.enabled`` thinks ahead while each command runs (nodes.standing).
    """

    def __init__(self, **kwargs):
        super().__init__("policy", **kwargs)
        self.config = config_from(declare(self, PARAMS))
        self.reward = self.config.reward
        self.agent = None  # built at once, or on /office's geometry for a kind that needs it
        self._smoothed = SmoothedBeliefsClient(self, self._maybe_decide)
        self.robot, self._ahead, self.standing = RobotView(), PlanAhead(), Standing()
        self.regions = self.beliefs = self.robot_xy = self._odom_stamp = self.commander = None
        self.tasks, self._tasks_stamp = (), None
        self._pub_decision = graph.publisher(self, "/policy/decision")
        self._pub_markers = graph.publisher(self, "/policy/markers")
        beliefs = lambda m: setattr(self, "beliefs", m)  # noqa: E731
        for topic, callback in (("/office", self._on_office), ("/beliefs", beliefs),
                                ("/tasks", self._on_tasks), ("/odom", self._on_odom),
                                ("/robot/events", self._on_event),
                                ("/robot/state", self._on_robot_state)):  # fmt: skip
            graph.subscribe(self, topic, callback)
        self.create_timer(self.config.decide_period_s, self._maybe_decide)
        self.health = node_reports.policy(self)
        if (sr := self.reward.state_reward) is not None:
            self.get_logger().info(f"shaped reward: {sr.source} x {sr.scale} over "
                                   f"{len(sr.values)} abstract states")  # fmt: skip
        self.get_logger().info(f"policy '{self.config.spec.kind}', waiting for /office, /beliefs")
        if not kind_of(self.config.spec).needs_office:
            self._start(PolicyContext())

    def _on_office(self, msg):
        self.regions = (
            tuple(r.name for r in msg.regions),
            np.array([[r.mean_x, r.mean_y] for r in msg.regions]).reshape(-1, 2),
        )
        if warning := shaped_reward_warning(self.reward, self.regions[0]):
            self.get_logger().warning(warning)
        if self.agent is None:  # the office's geometry, once
            self._start(policy_context(msg))

    def _start(self, context):
        spec = self.config.spec
        self.agent = Agent(make_policy(spec, context, smoothed=self._smoothed.pop), self.reward)
        self.commander = RobotCommander(self)
        self._resume()
        self.get_logger().info(spec.describe())

    def _smoothed_due(self) -> bool:
        """Learning: ask the tracker for the smoothed beliefs the next backup needs; True while
        an answer is awaited (then the filtered belief is used, or with mu the latest estimate)."""
        policy = self.agent.policy
        if not getattr(policy, "learning", 0):
            return False
        return self._smoothed.due(policy.learner.smoothed_stamps_needed())

    def destroy_node(self):
        self._ahead.wait()
        if self.commander:  # Node.destroy_node leaves action clients
            self.commander.client.destroy()
        if self.standing.ms:
            log_stats_ms(self, "decision latency", self.standing.ms)
        policy, c = getattr(self.agent, "policy", None), self.config
        if c.spec.kind == "sarsa" and c.spec.learning and policy is not None:
            out = c.weights_out or Path(c.spec.weights).with_suffix(".online.yaml")
            done = {"online_backups": len(policy.learner.td_errors),
                    "online_smoothed_answers": self._smoothed.found,
                    "state_mode": c.spec.sarsa.state_mode}  # fmt: skip
            save_weights(out, policy.weights, {**c.trained, **done})
            self.get_logger().info(f"saved the weights learned online to {out}")
        return super().destroy_node()

    def _on_tasks(self, msg):
        self.tasks, self._tasks_stamp = task_views(msg), msg.header.stamp
        if self.agent is not None:  # a command whose task ended is withdrawn at once
            self.commander.withdraw_stale(self.agent, self.tasks)
        self._maybe_decide()

    def _on_odom(self, msg):
        self.robot_xy = np.array([msg.pose.pose.position.x, msg.pose.pose.position.y])
        self._odom_stamp = msg.header.stamp

    def _on_event(self, msg):
        if self.agent is not None and self.agent.on_event(
            msg.type, msg.command_id, msg.object_id, msg.person_id, self.tasks,
            refused=msg.refused, reason=msg.reason,
        ):  # fmt: skip
            self.standing.ended()
            self.robot.wait_for(msg)
            self._maybe_decide()

    def _on_robot_state(self, msg):
        self.robot.update(msg)
        if self.agent is not None and not self.agent.sent:  # no command of its own yet
            self._resume()
        self._maybe_decide()

    def _resume(self):
        """A (re)started node takes over the robot as it is (/robot/state): it waits for the
        command running and numbers its commands after the robot's last one."""
        s = self.robot.state
        if self.agent is None or s is None:
            return
        self.agent.resume(s.running_id, s.last_command_id)
        took = (s.running_id, tuple(s.held))
        if any(took) and took != getattr(self, "_took", None):
            self._took = took
            self.get_logger().info(f"taking over: command {s.running_id or '-'} running, holding "
                                   f"{', '.join(s.held) or 'nothing'}")  # fmt: skip

    def state(self, beliefs_msg, robot_xy, tasks, t: float) -> PolicyState:
        """A decision's state; what the robot holds and has handed over is the robot's report."""
        return PolicyState(t, robot_xy, *self.regions, beliefs_dict(beliefs_msg), self.robot.held,
                           tuple(tasks), self.robot.handed_over)  # fmt: skip

    def replay(self, beliefs_msg, odom_msg, tasks_msg, task_ids, held, t: float):
        """The decision made on a recorded /policy/decision's inputs (its messages, task ids, held
        objects), with no learning and no command sent: are recorded choices reproduced?"""
        p, ids = odom_msg.pose.pose.position, set(task_ids)
        tasks = [v for v in task_views(tasks_msg) if v.id in ids]
        state = replace(self.state(beliefs_msg, np.array([p.x, p.y]), tasks, t), held=tuple(held))
        return self.agent.replay(state)

    def _maybe_decide(self):
        ready = self.agent and self.agent.idle and self.robot.ready and self._tasks_stamp
        if not ready or self.regions is None or self.beliefs is None or self.robot_xy is None:
            return  # (a first /tasks too: an object held is put down only if no task wants it)
        if not self.standing.work_at_hand(bool(self.tasks or self.robot.held)):
            return
        if self._smoothed_due() or not self.commander.ready():
            return
        self._ahead.wait()  # the thinking ahead of the command that ended
        t = now_s(self)
        task_ids = [t_.id for t_ in self.tasks if t_.object_id not in self.robot.handed_over]
        held = list(self.robot.held)
        decision = self.agent.decide(self.state(self.beliefs, self.robot_xy, self.tasks, t))
        if decision is None:
            return
        command = command_msg(decision.chosen, stamp := to_time(t))
        msg = decision_msg(decision, stamp)
        msg.beliefs_stamp, msg.odom_stamp = self.beliefs.header.stamp, self._odom_stamp
        msg.tasks_stamp, msg.task_ids, msg.held = self._tasks_stamp, task_ids, held
        self._pub_decision.publish(msg)
        latency = self.standing.sent()
        self.commander.send(command)
        self._pub_markers.publish(decision_markers(msg, *self.regions, self.robot_xy))
        c = decision.chosen
        self.get_logger().info(f"decision at {t:.1f} s{latency}{how_made(decision)}: "
                               f"#{c.command_id} {c.label()}")  # fmt: skip
        self._ahead.start(self.agent)


def main(args=None):
    raise SystemExit(spin_node(PolicyNode, args))


if __name__ == "__main__":
    main()
