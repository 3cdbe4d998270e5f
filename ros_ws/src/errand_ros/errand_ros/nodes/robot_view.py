"""What policy_node knows of the robot from the robot itself: what it holds, what it has handed
over, which command runs (/robot/state, latched: ``RobotView``), and whether the robot hears the
node's commands yet (``RobotHears``). The simulator is the one owner of "held"; the policy reads
it here and keeps no copy of its own."""

from __future__ import annotations

import time

from errand_ros import graph
from errand_ros.convert.robot_msgs import handovers
from errand_ros.convert.stamps_frames import to_ns


class RobotView:
    """The latest /robot/state, and whether it is as new as the last event that matters."""

    def __init__(self):
        self.state = None  # the latest errand_interfaces/RobotState
        self._after_ns = -1  # an event's stamp the state must have caught up with

    def update(self, msg) -> None:
        """A /robot/state message (kept when it is not older than the one held)."""
        if self.state is None or to_ns(msg.header.stamp) >= to_ns(self.state.header.stamp):
            self.state = msg

    def wait_for(self, event) -> None:
        """Decide only once the state reflects ``event`` (the simulator publishes it right after
        its events, on another topic)."""
        self._after_ns = max(self._after_ns, to_ns(event.header.stamp))

    @property
    def ready(self) -> bool:
        return self.state is not None and to_ns(self.state.header.stamp) >= self._after_ns

    @property
    def held(self) -> tuple[str, ...]:
        return tuple(self.state.held) if self.state is not None else ()

    @property
    def handed_over(self) -> tuple[str, ...]:
        return tuple(handovers(self.state)) if self.state is not None else ()


class RobotHears:
    """``RobotHears(node, pub)()``: whether a command ``pub`` sends now reaches the robot, i.e.
    ``graph.heard_by`` the node that publishes /robot/state. DDS discovery is two-sided: a node
    that has just come up may hear the robot's latched state before the robot's reader has
    matched its writer, and a command sent then is lost, its sender waiting on it for ever (a
    respawned policy in a loaded CI run). Warns once when that lasts over ``graph.AWAIT_S``
    wall s."""

    def __init__(self, node, pub):
        self.node, self.pub = node, pub
        self._since = None  # wall time a command first waited on the robot's hearing

    def __call__(self) -> bool:
        robots = {p.node_name for p in self.node.get_publishers_info_by_topic("/robot/state")}
        if graph.heard_by(self.node, self.pub, "/robot/command", robots):
            self._since = None
            return True
        now = time.monotonic()
        if self._since is None:
            self._since = now
        elif now - self._since > graph.AWAIT_S:
            self._since = float("inf")  # warned; waits on without warning again
            self.node.get_logger().warning(
                f"the robot ({', '.join(sorted(robots)) or 'no /robot/state publisher'}) does "
                f"not hear /robot/command after {graph.AWAIT_S:g} s; the decision waits for it"
            )
        return False
