"""policy_node: task-level decisions (thesis 7.5) from the beliefs, the task queue, the robot."""

from __future__ import annotations

import numpy as np
from rclpy.node import Node

from errand.policy import POLICIES, Agent, PolicyState, Reward, ShapedReward
from errand_ros import conversions as cv
from errand_ros import graph
from errand_ros.params import Param, ParameterError, declare
from errand_ros.runtime import spin_node

PARAMS = [
    Param(
        "policy", "manual", "the policy that decides (manual: thesis 7.5.2)", choices=("manual",)
    ),
    Param("believe", 0.5, "manual: pick up / deliver where P(entity in r) >= this", (0.01, 1.0)),
    Param(
        "move_s",
        60.0,
        "manual: MOVE_TO duration when the entity is not believed there, s",
        (1.0, 3600.0),
    ),  # fmt: skip
    Param("cost_per_s", 1.0, "reward: cost per sim second", (0.0, 1e6)),
    *(
        Param(f"shaped_reward.{e}", 0.0, f"shaped reward on each '{e}' event", (-1e6, 1e6))
        for e in ("picked_up", "delivered", "failed", "timed_out")
    ),
    Param("decide_period_s", 0.5, "while idle, look for work this often, sim s", (0.05, 60.0)),
]


class PolicyNode(Node):
    """Decides the robot's next command whenever its previous one ends.

    ROS Parameters: see ``PARAMS`` (read-only).
    Subscribers: /office (regions), /beliefs, /beliefs/smoothed, /tasks, /odom, /robot/events.
    Publishers: /robot/command, /policy/decision (candidates with their scores, the choice, the
    reward since the previous decision). Idles while the queue has no open task.
    """

    def __init__(self, **kwargs):
        super().__init__("policy", **kwargs)
        p = declare(self, PARAMS)
        try:
            shaped = ShapedReward(
                **{e: p[f"shaped_reward.{e}"] for e in ShapedReward.__dataclass_fields__}
            )
            policy = POLICIES[p["policy"]](believe=p["believe"], move_s=p["move_s"])
        except ValueError as exc:
            raise ParameterError(str(exc)) from None
        self.agent = Agent(policy, Reward(p["cost_per_s"], shaped))
        self.regions = None
        self.beliefs = None
        self.smoothed = None
        self.tasks = ()
        self.robot_xy = None
        self._pub_cmd = graph.publisher(self, "/robot/command")
        self._pub_decision = graph.publisher(self, "/policy/decision")
        graph.subscribe(self, "/office", self._on_office)
        graph.subscribe(self, "/beliefs", lambda m: setattr(self, "beliefs", m))
        graph.subscribe(self, "/beliefs/smoothed", lambda m: setattr(self, "smoothed", m))
        graph.subscribe(self, "/tasks", self._on_tasks)
        graph.subscribe(self, "/odom", self._on_odom)
        graph.subscribe(self, "/robot/events", self._on_event)
        self.create_timer(p["decide_period_s"], self._maybe_decide)
        self.get_logger().info(f"policy '{p['policy']}'; waiting for /office and /beliefs")

    def _on_office(self, msg):
        self.regions = (
            tuple(r.name for r in msg.regions),
            np.array([[r.mean_x, r.mean_y] for r in msg.regions]).reshape(-1, 2),
        )

    def _on_tasks(self, msg):
        self.tasks = cv.task_views(msg)
        self._maybe_decide()

    def _on_odom(self, msg):
        self.robot_xy = np.array([msg.pose.pose.position.x, msg.pose.pose.position.y])

    def _on_event(self, msg):
        if self.agent.on_event(msg.type, msg.command_id, msg.object_id, msg.person_id, self.tasks):
            self._maybe_decide()

    def _maybe_decide(self):
        if not self.agent.idle or self.regions is None or self.beliefs is None:
            return
        if self.robot_xy is None or not self.tasks:
            return
        beliefs = {b.entity_id: np.asarray(b.region_probabilities) for b in self.beliefs.beliefs}
        t = self.get_clock().now().nanoseconds * 1e-9
        state = PolicyState(t, self.robot_xy, *self.regions, beliefs, (), self.tasks)
        decision = self.agent.decide(state)
        if decision is None:
            return
        stamp = cv.to_time(t)
        command = cv.command_msg(decision.chosen, stamp)
        self._pub_decision.publish(cv.decision_msg(decision, stamp))
        self._pub_cmd.publish(command)
        self.get_logger().info(f"decision at {t:.1f} s: {decision.chosen.label()}")


def main(args=None):
    raise SystemExit(spin_node(PolicyNode, args))


if __name__ == "__main__":
    main()
