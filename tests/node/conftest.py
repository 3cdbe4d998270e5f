"""Node tier: in-process rclpy, one Context per test, spin until a condition or a timeout."""

import os
import time

import pytest
import rclpy
from rclpy.executors import SingleThreadedExecutor


@pytest.fixture
def context():
    ctx = rclpy.Context()
    rclpy.init(context=ctx, domain_id=int(os.environ.get("ROS_DOMAIN_ID", "0")))
    yield ctx
    rclpy.try_shutdown(context=ctx)


class Harness:
    """An executor over the nodes of one test."""

    def __init__(self, context):
        self.context = context
        self.executor = SingleThreadedExecutor(context=context)
        self.nodes = []

    def add(self, node):
        self.nodes.append(node)
        self.executor.add_node(node)
        return node

    def spin_until(self, condition, timeout_s=20.0):
        deadline = time.monotonic() + timeout_s
        while time.monotonic() < deadline:
            if condition():
                return True
            self.executor.spin_once(timeout_sec=0.01)
        return condition()

    def close(self):
        for n in self.nodes:
            self.executor.remove_node(n)
            n.destroy_node()
            for w in list(n.waitables):  # action servers and clients destroy_node leaves
                w.destroy()
        self.executor.shutdown()


@pytest.fixture
def harness(context):
    h = Harness(context)
    yield h
    h.close()
