"""The decision loop around a policy, shared by policy_node and the headless runner: decision
epochs when the agent's own command ends, the reward since the last decision, and the commands
the robot refused. What the robot holds is the robot's to say (``PolicyState.held``, from
/robot/state or the World): the agent keeps no copy."""

from __future__ import annotations

from .core import (
    EVENT_DELIVERED,
    EVENT_DONE,
    EVENT_FAILED,
    EVENT_PICKED_UP,
    EVENT_TIMED_OUT,
    Decision,
    Policy,
    PolicyState,
    Reward,
)

#: Events that end a command, and the names the shaped reward knows them by.
ENDINGS = {
    EVENT_DONE: "",
    EVENT_FAILED: "failed",
    EVENT_TIMED_OUT: "timed_out",
    EVENT_PICKED_UP: "picked_up",
    EVENT_DELIVERED: "delivered",
}


class Agent:
    """Feeds ``policy`` its decision epochs and rewards.

    ``on_event`` takes every robot event; ``decide`` is due when ``idle`` (no command of the
    agent's running). A DELIVERED of a task's object to its person earns the task's priority. A
    command the robot refused is not proposed again while the robot's state (what it holds, what
    it has handed over) is the one it was refused in.
    """

    def __init__(self, policy: Policy, reward: Reward = Reward()):
        self.policy, self.reward = policy, reward
        self.pending_id = 0  # the command the agent waits on (0 = none)
        self.next_id = 1
        self.last_t: float | None = None
        self._priorities: list[float] = []
        self._events: list[str] = []
        self._pending: tuple = ((), ())  # (action key, robot state key) of the pending command
        self.refused: dict[tuple, tuple] = {}  # action key -> the robot state it was refused in
        self.last_state: PolicyState | None = None  # the state of the last decision, as decided
        self.last_decision: Decision | None = None

    def resume(self, running_id: int, last_command_id: int) -> None:
        """Take over from an earlier agent (a restarted node): wait for the robot's running
        command ``running_id`` (0: none) to end, and number new commands after
        ``last_command_id``. Called again with a newer report, the newer one holds."""
        self.pending_id = int(running_id)
        self.next_id = max(self.next_id, int(last_command_id) + 1)

    @property
    def idle(self) -> bool:
        return self.pending_id == 0

    def on_event(self, etype: int, command_id: int, object_id: str, person_id: str, tasks, *,
                 refused: bool = False) -> bool:  # fmt: skip
        """Note one robot event (``refused``: the robot refused the command at once); ``tasks``
        the open tasks (TaskView) it may complete. True when it ended the agent's pending command
        (a decision is due)."""
        if refused and command_id and command_id == self.pending_id:
            action, state = self._pending
            self.refused[action] = state
        if etype == EVENT_DELIVERED:
            self._priorities += [
                t.priority for t in tasks if t.object_id == object_id and t.person_id == person_id
            ]
        if etype in ENDINGS and ENDINGS[etype]:
            self._events.append(ENDINGS[etype])
        if etype in ENDINGS and command_id == self.pending_id and command_id:
            self.pending_id = 0
            return True
        return False

    def decide(self, state: PolicyState) -> Decision | None:
        """A decision at ``state.t`` (tasks whose object was already handed over are left out,
        and the commands refused in this robot state); None when there is nothing to do. The
        chosen action carries its command id."""
        from dataclasses import replace

        key = (tuple(sorted(state.held)), tuple(sorted(state.handed_over)))
        self.refused = {a: k for a, k in self.refused.items() if k == key}
        tasks = tuple(t for t in state.tasks if t.object_id not in state.handed_over)
        state = replace(state, tasks=tasks, excluded=frozenset(self.refused))
        elapsed = 0.0 if self.last_t is None else state.t - self.last_t
        reward = self.reward(elapsed, self._priorities, self._events, state)
        d = self.policy.decide(state, reward, elapsed)
        if d is None:
            return None
        d.reward, d.elapsed_s = reward, elapsed
        self._priorities, self._events = [], []
        self.last_t = state.t
        d.candidates[d.chosen_index] = replace(d.chosen, command_id=self.next_id)
        self.pending_id, self.next_id = self.next_id, self.next_id + 1
        self._pending = (d.chosen.key(), key)
        self.last_decision, self.last_state = d, state
        return d

    @property
    def plans_ahead(self) -> bool:
        """The policy plans its next decision while a command runs (errand.policy.ahead)."""
        return hasattr(self.policy, "plan_ahead")

    def plan_ahead(self) -> float:
        """Plan the next decision while the last decision's command runs (a policy that plans
        ahead; else nothing). Returns the wall seconds it took."""
        if not self.plans_ahead or self.last_state is None or self.pending_id == 0:
            return 0.0
        return self.policy.plan_ahead(self.last_state, self.last_decision.chosen)

    def finish(self, t: float) -> float:
        """The episode ended at sim time ``t``: the reward since the last decision goes to the
        policy (a learning policy backs up what is pending). Returns that reward."""
        if self.last_t is None:
            return 0.0
        elapsed = t - self.last_t
        reward = self.reward(elapsed, self._priorities, self._events)
        self._priorities, self._events = [], []
        end = getattr(self.policy, "end", None)
        if end is not None:
            end(reward, elapsed)
        self.last_t = t
        return reward
