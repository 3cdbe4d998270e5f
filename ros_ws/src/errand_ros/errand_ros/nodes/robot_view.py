"""What policy_node knows of the robot from the robot itself: what it holds, what it has handed
over, which command runs (/robot/state, latched: ``RobotView``), and the command action's client
(``RobotCommander``). The simulator is the one owner of "held"; the policy reads
it here and keeps no copy of its own."""

from __future__ import annotations

from errand_interfaces.action import Command
from rclpy.action import ActionClient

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


class RobotCommander:
    """The client of the robot's command action (``graph.COMMAND_ACTION``).
    ``RobotCommander(node).ready()``: whether a goal sent now reaches the robot (its action
    server is discovered: DDS discovery is two-sided, and a node that has just come up may hear
    the robot's latched state before the robot's server has matched it; a goal sent then is
    lost, its sender waiting on it for ever). Warns once when that lasts over
    ``graph.AWAIT_S`` wall s. ``send(RobotCommand)`` sends a goal; how it ends is the robot's
    /robot/events, which the node reads with every other node, so only a rejection is logged.
    ``cancel(command_id)`` cancels a goal sent (once it is accepted, if it is not yet)."""

    def __init__(self, node):
        self.node = node
        self.client = ActionClient(node, Command, graph.COMMAND_ACTION)
        self.ready = graph.ServerWait(node, self.client, self._unserved)
        self._handles: dict[int, object] = {}  # command id -> the goal's handle, while it runs
        self._cancel: set[int] = set()  # commands to cancel once their goal is accepted
        self._withdrawn = 0  # the last command withdrawn (each is cancelled once)

    def _unserved(self) -> str:
        robots = {p.node_name for p in self.node.get_publishers_info_by_topic("/robot/state")}
        return (
            f"the robot ({', '.join(sorted(robots)) or 'no /robot/state publisher'}) does not "
            f"serve {graph.COMMAND_ACTION} after {graph.AWAIT_S:g} s; the decision waits for it"
        )

    def send(self, command) -> None:
        self._handles.clear()  # a new goal preempts the older ones: they end by themselves
        future = self.client.send_goal_async(Command.Goal(command=command))
        future.add_done_callback(lambda f, cid=command.command_id: self._sent(f, cid))

    def withdraw_stale(self, agent, open_tasks) -> None:
        """Cancel ``agent``'s pending command, once, when the open tasks no longer call for it
        (``Agent.stale``)."""
        stale = agent.stale(open_tasks)
        if stale and stale != self._withdrawn:
            self._withdrawn = stale
            self.node.get_logger().info(f"cancelling command {stale}: no open task calls for it")
            self.cancel(stale)

    def cancel(self, command_id: int) -> None:
        if command_id in self._handles:
            self._handles.pop(command_id).cancel_goal_async()
        else:
            self._cancel.add(command_id)

    def _sent(self, future, command_id: int) -> None:
        handle = future.result()
        if handle is None or not handle.accepted:
            self.node.get_logger().error(f"the robot rejected command {command_id}")
            return
        self._handles[command_id] = handle
        if command_id in self._cancel:
            self._cancel.discard(command_id)
            self.cancel(command_id)
