"""Helpers of the node tier."""

from rclpy.node import Node


class Recorder(Node):
    def __init__(self, context, topics):
        super().__init__("recorder", context=context)
        self.msgs = {name: [] for name, _, _ in topics}
        for name, typ, profile in topics:
            self.create_subscription(typ, name, lambda m, n=name: self.msgs[n].append(m), profile)


class CommandClient:
    """A client of the robot's command action (/robot/command) on ``node``: ``send`` a goal and
    get its handle (its feedback kept in ``feedback`` by command id), ``result`` its status and
    end event, waiting at most ``result_timeout_s``."""

    def __init__(self, harness, node, result_timeout_s: float):
        from errand_interfaces.action import Command
        from rclpy.action import ActionClient

        self.harness, self.result_timeout_s, self._goal = harness, result_timeout_s, Command.Goal
        from errand_ros.graph import COMMAND_ACTION

        self.action = ActionClient(node, Command, COMMAND_ACTION)
        self.feedback: dict[int, list] = {}

    def send(self, **fields):
        from errand_interfaces.msg import RobotCommand

        cmd = RobotCommand(**fields)
        self.feedback[cmd.command_id] = []
        future = self.action.send_goal_async(
            self._goal(command=cmd),
            feedback_callback=lambda m: self.feedback[m.feedback.command_id].append(m.feedback),
        )
        assert self.harness.spin_until(future.done, 30.0)
        handle = future.result()
        assert handle.accepted
        return handle

    def result(self, handle, timeout_s=None):
        future = handle.get_result_async()
        assert self.harness.spin_until(future.done, timeout_s or self.result_timeout_s)
        return future.result().status, future.result().result.event
