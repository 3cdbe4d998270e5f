"""How long policy_node keeps the robot standing between commands: its thinking ahead
(errand.policy.ahead: the planner plans its next decision in a thread while the command runs; a
decision due before that is over waits for it), and the wall time from the event that ended a
command to the next command."""

from __future__ import annotations

import threading
import time

#: How a decision was made, as the node logs it (``Decision.contributions['ahead']``).
HOW = {1: ", planned ahead", 0: ", re-planned"}


class PlanAhead:
    """At most one thread of an agent's thinking ahead at a time."""

    def __init__(self):
        self._thread: threading.Thread | None = None

    def start(self, agent) -> None:
        """Think ahead of the agent's command just sent (an agent whose policy plans ahead)."""
        if agent.plans_ahead:
            self._thread = threading.Thread(target=agent.plan_ahead, daemon=True,
                                            name="plan_ahead")  # fmt: skip
            self._thread.start()

    def wait(self) -> None:
        """Until the thinking ahead is over (at once when there is none)."""
        if self._thread is not None:
            self._thread.join()
            self._thread = None


def how_made(decision) -> str:
    """``, planned ahead``, ``, re-planned`` or '' (no plan was made ahead of it)."""
    return HOW.get(decision.contributions.get("ahead"), "")


class Standing:
    """The wall ms from each event that ended a command to the next command (``ms``): the
    decision's latency. When no work was at hand then (no open task, nothing held), the robot
    stood waiting for work, not for the decision: the clock starts again when work comes."""

    def __init__(self):
        self.ms: list[float] = []
        self._ended: float | None = None
        self._idle = False

    def ended(self) -> None:
        """A command ended now."""
        self._ended, self._idle = time.perf_counter(), False

    def work_at_hand(self, at_hand: bool) -> bool:
        """Whether there is work to decide on (``at_hand``); the first time there is after a
        wait for work, the decision is due from now."""
        if not at_hand:
            self._idle = self._ended is not None
        elif self._idle:
            self._ended, self._idle = time.perf_counter(), False
        return at_hand

    def sent(self) -> str:
        """A command went out now: '' or `` (X ms after the event)`` for the log."""
        if self._ended is None:
            return ""
        self.ms.append(1000.0 * (time.perf_counter() - self._ended))
        self._ended = None
        return f" ({self.ms[-1]:.2f} ms after the event)"
