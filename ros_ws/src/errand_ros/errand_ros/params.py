"""Parameter declaration with full descriptors, and the shared node entry point.

Every node declares its parameters from a table of :class:`Param`: description, type, range and
read-only flag all go into the ``ParameterDescriptor`` (so ``ros2 param describe`` shows them), and
an out-of-range value is refused at start with one line naming the parameter and its range.
"""

from __future__ import annotations

import sys
from dataclasses import dataclass

import rclpy
from rcl_interfaces.msg import FloatingPointRange, IntegerRange, ParameterDescriptor
from rclpy.exceptions import InvalidParameterValueException
from rclpy.executors import ExternalShutdownException


class ParameterError(ValueError):
    """A parameter value a node cannot start with."""


@dataclass(frozen=True)
class Param:
    name: str
    default: object
    description: str
    range: tuple | None = None  # (lo, hi), inclusive
    choices: tuple | None = None  # for strings
    read_only: bool = True

    def descriptor(self) -> ParameterDescriptor:
        d = ParameterDescriptor(description=self.description, read_only=self.read_only)
        if self.range is not None:
            lo, hi = self.range
            if isinstance(self.default, bool):
                pass
            elif isinstance(self.default, int):
                d.integer_range = [IntegerRange(from_value=int(lo), to_value=int(hi), step=0)]
            else:
                d.floating_point_range = [
                    FloatingPointRange(from_value=float(lo), to_value=float(hi), step=0.0)
                ]
        if self.choices:
            d.additional_constraints = "one of: " + ", ".join(map(str, self.choices))
        return d

    def describe_range(self) -> str:
        if self.range is not None:
            return f"[{self.range[0]}, {self.range[1]}]"
        if self.choices:
            return "{" + ", ".join(map(str, self.choices)) + "}"
        return "any"


def declare(node, params: list[Param]) -> dict:
    """Declare every parameter on ``node`` and return {name: value}; raises ParameterError."""
    values = {}
    for p in params:
        try:
            value = node.declare_parameter(p.name, p.default, p.descriptor()).value
        except InvalidParameterValueException:
            given = _override(node, p.name)
            raise ParameterError(
                f"parameter '{p.name}' = {given} is out of range "
                f"{p.describe_range()} ({p.description})"
            ) from None
        except Exception as exc:  # wrong type and the like
            raise ParameterError(
                f"parameter '{p.name}': {exc} (expected "
                f"{type(p.default).__name__} in {p.describe_range()})"
            ) from None
        if p.choices and value not in p.choices:
            raise ParameterError(
                f"parameter '{p.name}' = {value!r} is not one of "
                f"{p.describe_range()} ({p.description})"
            )
        values[p.name] = value
    return values


def _override(node, name):
    try:
        return node._parameter_overrides[name].value  # noqa: SLF001 (only for the message)
    except Exception:
        return "?"


class CountingPublisher:
    """A publisher that counts what it sent (nodes log the counts when they stop, so a recording
    can be checked against them)."""

    def __init__(self, publisher):
        self.publisher = publisher
        self.count = 0

    def publish(self, msg):
        self.publisher.publish(msg)
        self.count += 1

    def __getattr__(self, name):
        return getattr(self.publisher, name)


def counted(node, msg_type, topic, qos_profile) -> CountingPublisher:
    pub = CountingPublisher(node.create_publisher(msg_type, topic, qos_profile))
    node.__dict__.setdefault("_counted", {})[topic] = pub
    return pub


def log_published(node) -> None:
    """One line: how many messages the node published on each topic (parsed by tests and
    benches)."""
    import json

    counts = {t: p.count for t, p in node.__dict__.get("_counted", {}).items()}
    node.get_logger().info("published " + json.dumps(counts, sort_keys=True))


def spin_node(node_factory, args=None) -> int:
    """The canonical rclpy main: build, spin, shut down cleanly on SIGINT/SIGTERM.

    rclpy's own signal handlers are replaced by Python ones that only set a flag; the node spins in
    0.1 s slices and stops when the flag is set. (With rclpy's handlers a signal that landed at the
    wrong moment of an executor iteration could leave the process waiting forever.) The node is
    destroyed while the context is still valid, so its last log lines reach /rosout.

    Returns the process exit code: 0 on a clean stop, 2 when the node could not start.
    """
    import signal

    from rclpy.executors import SingleThreadedExecutor
    from rclpy.signals import SignalHandlerOptions

    stop = {"signal": None}

    def on_signal(signum, _frame):
        stop["signal"] = signum

    rclpy.init(args=args, signal_handler_options=SignalHandlerOptions.NO)
    previous = {s: signal.signal(s, on_signal) for s in (signal.SIGINT, signal.SIGTERM)}
    node = None
    executor = None
    code = 0
    try:
        node = node_factory()
        executor = SingleThreadedExecutor()
        executor.add_node(node)
        while stop["signal"] is None and rclpy.ok():
            executor.spin_once(timeout_sec=0.1)
    except (KeyboardInterrupt, ExternalShutdownException):
        pass
    except (ParameterError, ValueError) as exc:
        print(f"[FATAL] {exc}", file=sys.stderr, flush=True)
        code = 2
    except SystemExit as exc:  # a node asking to stop (e.g. duration reached)
        code = int(exc.code or 0)
    finally:
        if node is not None:
            if node.__dict__.get("_counted"):
                log_published(node)
            if executor is not None:
                executor.remove_node(node)
            node.destroy_node()
        if executor is not None:
            executor.shutdown()
        rclpy.try_shutdown()
        for s, h in previous.items():
            signal.signal(s, h)
    return code
