"""Helpers of the node tier."""

from rclpy.node import Node


class Recorder(Node):
    def __init__(self, context, topics):
        super().__init__("recorder", context=context)
        self.msgs = {name: [] for name, _, _ in topics}
        for name, typ, profile in topics:
            self.create_subscription(typ, name, lambda m, n=name: self.msgs[n].append(m), profile)
