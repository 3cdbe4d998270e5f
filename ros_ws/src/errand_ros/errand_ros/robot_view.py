"""What a node knows of the robot from the robot itself (/robot/state, latched): what it holds,
what it has handed over, which command runs. The simulator is the one owner of "held"; the policy
and the task queue read it here and keep no copy of their own."""

from __future__ import annotations

from errand_ros.msg_common import to_ns
from errand_ros.msg_robot import handovers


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
