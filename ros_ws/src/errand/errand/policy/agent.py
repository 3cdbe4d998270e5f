"""The decision loop around a policy, shared by policy_node and the headless runner: decision
epochs when the agent's own command ends, the reward since the last decision, and the commands
the robot refused. What the robot holds is the robot's to say (``PolicyState.held``, from
/robot/state or the World): the agent keeps no copy.

Tasks end under the robot (a user cancels one; one fails): the agent withdraws a command that
serves a task no longer open (:meth:`Agent.stale`, its sender cancels it), and an object held
with no open task is put back before anything else is decided (:func:`put_down`).
"""

from __future__ import annotations

import numpy as np
from errand_spec.codes import withdrawn

from .core import (
    EVENT_DELIVERED,
    EVENT_DONE,
    EVENT_FAILED,
    EVENT_PICKED_UP,
    EVENT_PLACED,
    EVENT_TIMED_OUT,
    PUT_DOWN,
    Action,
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
    EVENT_PLACED: "",
}


#: Failed put-downs of one object after which the agent leaves it in the robot's hands.
PUT_DOWN_TRIES = 3


def put_down(state: PolicyState, failures=None) -> Action | None:
    """PUT_DOWN of the first object the robot holds that no open task of ``state`` asks for
    (None when there is none): back in the region it was picked from (its belief, frozen while
    it is held, is the tracker's at the pick-up), or where the robot stands when it has no
    belief or a put-down failed before (``failures``: object -> its failed put-downs; none
    after ``PUT_DOWN_TRIES``)."""
    wanted, failures = {t.object_id for t in state.tasks}, failures or {}
    for obj in state.held:
        n = failures.get(obj, 0)
        if obj in wanted or n >= PUT_DOWN_TRIES:
            continue
        region = ""
        if obj in state.beliefs and n == 0:
            region = state.region_names[int(np.argmax(np.asarray(state.beliefs[obj])))]
        return Action(PUT_DOWN, region, obj)
    return None


class Agent:
    """Feeds ``policy`` its decision epochs and rewards.

    ``on_event`` takes every robot event; ``decide`` is due when ``idle`` (no command of the
    agent's running). A DELIVERED of a task's object to its person earns the task's priority. A
    command the robot refused is not proposed again while the robot's state (what it holds, what
    it has handed over) is the one it was refused in. A held object no open task wants is put
    down first (:func:`put_down`): that decision is the agent's, not the policy's, whose next
    decision then takes the reward of both intervals.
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
        self.pending_task = 0  # the task the pending command serves (0: none, or not known)
        self.put_down_failures: dict[str, int] = {}  # object -> its failed put-downs
        self.sent = False  # a command of this agent's own has been sent
        self._reflex = False  # the pending command is the agent's own put-down
        self._mine = False  # the pending command is this agent's (not one taken over)

    def resume(self, running_id: int, last_command_id: int) -> None:
        """Take over from an earlier agent (a restarted node): wait for the robot's running
        command ``running_id`` (0: none) to end, and number new commands after
        ``last_command_id``. Called again with a newer report, the newer one holds."""
        self.pending_id, self.pending_task, self._mine = int(running_id), 0, False
        self.next_id = max(self.next_id, int(last_command_id) + 1)

    @property
    def idle(self) -> bool:
        return self.pending_id == 0

    def on_event(self, etype: int, command_id: int, object_id: str, person_id: str, tasks, *,
                 refused: bool = False, reason: str = "") -> bool:  # fmt: skip
        """Note one robot event (``refused``: the robot refused the command at once; ``reason``
        a FAILED's); ``tasks`` the open tasks (TaskView) it may complete. True when it ended the
        agent's pending command (a decision is due). A command withdrawn (preempted, cancelled
        by its sender) and the agent's own put-down earn no shaped reward."""
        ours = bool(command_id) and command_id == self.pending_id
        if refused and ours:
            action, state = self._pending
            self.refused[action] = state
        if etype == EVENT_DELIVERED:
            self._priorities += [
                t.priority for t in tasks if t.object_id == object_id and t.person_id == person_id
            ]
        gone = etype == EVENT_FAILED and withdrawn(reason)
        if etype in ENDINGS and ENDINGS[etype] and not gone and not (ours and self._reflex):
            self._events.append(ENDINGS[etype])
        if etype in ENDINGS and ours:
            obj = self._pending[0][2] if self._reflex else ""
            if self._reflex and etype == EVENT_PLACED:
                self.put_down_failures.pop(obj, None)
            elif self._reflex and not (refused or gone):
                self.put_down_failures[obj] = self.put_down_failures.get(obj, 0) + 1
            self.pending_id, self.pending_task, self._reflex = 0, 0, False
            return True
        return False

    def stale(self, open_tasks) -> int:
        """The pending command, when ``open_tasks`` (TaskView) no longer call for it: the task
        it serves is not among them (cancelled or failed while it runs), no task is open at all
        (a move of no task), or the object it puts down is wanted again. Its sender should
        cancel it; plans made ahead for it are dropped. 0 otherwise."""
        if not self.pending_id or not self._mine:
            return 0
        open_tasks = list(open_tasks)
        if self._reflex:
            due = any(t.object_id == self._pending[0][2] for t in open_tasks)
        elif self.pending_task:
            due = self.pending_task not in {t.id for t in open_tasks}
        else:
            due = not open_tasks
        if due and hasattr(self.policy, "forget"):
            self.policy.forget()
        return self.pending_id if due else 0

    def decide(self, state: PolicyState) -> Decision | None:
        """A decision at ``state.t`` (tasks whose object was already handed over are left out,
        and the commands refused in this robot state); None when there is nothing to do. The
        chosen action carries its command id."""
        from dataclasses import replace

        key = (tuple(sorted(state.held)), tuple(sorted(state.handed_over)))
        self.refused = {a: k for a, k in self.refused.items() if k == key}
        tasks = tuple(t for t in state.tasks if t.object_id not in state.handed_over)
        state = replace(state, tasks=tasks, excluded=frozenset(self.refused))
        reflex = put_down(state, self.put_down_failures)
        if reflex is not None and reflex.key() not in state.excluded:
            return self._send(Decision(state.t, [reflex], np.zeros(1), 0), key, reflex=True)
        elapsed = 0.0 if self.last_t is None else state.t - self.last_t
        reward = self.reward(elapsed, self._priorities, self._events, state)
        d = self.policy.decide(state, reward, elapsed)
        if d is None:
            return None
        d.reward, d.elapsed_s = reward, elapsed
        self._priorities, self._events = [], []
        self.last_t = state.t
        self.last_decision, self.last_state = d, state
        return self._send(d, key)

    def _send(self, d: Decision, key: tuple, reflex: bool = False) -> Decision:
        """Number ``d``'s chosen command and wait on it."""
        from dataclasses import replace

        d.candidates[d.chosen_index] = replace(d.chosen, command_id=self.next_id)
        self.pending_id, self.next_id = self.next_id, self.next_id + 1
        self.pending_task, self._reflex = d.chosen.task_id, reflex
        self._mine = self.sent = True
        if reflex and hasattr(self.policy, "forget"):  # no plan made ahead follows a put-down
            self.policy.forget()
        self._pending = (d.chosen.key(), key)
        return d

    def replay(self, state: PolicyState) -> Decision | None:
        """The decision on ``state`` as it was made: the put-down (:func:`put_down`, no failure
        before it), else the policy's; nothing learned, nothing sent, no command id."""
        reflex = put_down(state)
        if reflex is not None:
            return Decision(state.t, [reflex], np.zeros(1), 0)
        return self.policy.decide(state)

    @property
    def plans_ahead(self) -> bool:
        """The policy plans its next decision while a command runs (errand.policy.ahead)."""
        return hasattr(self.policy, "plan_ahead")

    def plan_ahead(self) -> float:
        """Plan the next decision while the last decision's command runs (a policy that plans
        ahead; else nothing). Returns the wall seconds it took."""
        if not self.plans_ahead or self.last_state is None or self.pending_id == 0 or self._reflex:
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
