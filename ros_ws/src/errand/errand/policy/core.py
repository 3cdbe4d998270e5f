"""The interface every task-level policy implements (thesis 7.5), its state, actions and rewards.

Decision epochs are when the previous command ends (a semi-MDP: the next decision comes after a
variable sim time). The state is built from the tracker's beliefs, the task queue, the robot's pose
and what it holds. A policy proposes the sensible candidate actions, scores them and chooses one;
the :class:`Decision` record carries the candidates, their scores, the choice, the reward since the
previous decision and the sim time elapsed.

Actions (thesis 7.5): *move towards region r for t s* (MOVE_TO), *pick up object x in r* (PICK_UP),
*deliver the held object to person y in r* (DELIVER); and the agent's own *put the held object
down in r* (PUT_DOWN) for an object whose task ended while it was carried
(:func:`errand.policy.agent.put_down`), which no policy proposes. Their codes are
errand_spec.codes', equal to errand_interfaces' RobotCommand constants (a node test checks
it), so an :class:`Action` is a command the simulator (or the sim node, through the message)
executes as it is.

Reward: each task's priority when it is delivered, minus ``cost_per_s`` per second, plus an
optional shaped reward (:class:`ShapedReward` on events; a trained reward over the task's abstract
states, which the reward trainers write).
"""

from __future__ import annotations

from abc import ABC, abstractmethod
from dataclasses import dataclass, field

import numpy as np

# The codes are errand_spec's; errand.policy hands them on.
from errand_spec.codes import COMMAND_NAMES, DELIVER, PICK_UP, STOP
from errand_spec.codes import PUT_DOWN as PUT_DOWN
from errand_spec.codes import DELIVERED as EVENT_DELIVERED  # noqa: F401
from errand_spec.codes import DONE as EVENT_DONE  # noqa: F401
from errand_spec.codes import FAILED as EVENT_FAILED  # noqa: F401
from errand_spec.codes import MOVE_TO as MOVE_TO
from errand_spec.codes import PICKED_UP as EVENT_PICKED_UP  # noqa: F401
from errand_spec.codes import PLACED as EVENT_PLACED  # noqa: F401
from errand_spec.codes import RETURNED as EVENT_RETURNED  # noqa: F401
from errand_spec.codes import STARTED as EVENT_STARTED  # noqa: F401
from errand_spec.codes import TIMED_OUT as EVENT_TIMED_OUT  # noqa: F401

#: The task-level actions' names (a policy never sends STOP; PUT_DOWN is the agent's).
ACTION_NAMES = {k: v for k, v in COMMAND_NAMES.items() if k != STOP}


@dataclass(frozen=True)
class Action:
    """A task-level action; the attribute names are those of a robot command."""

    type: int
    region: str
    object_id: str = ""
    person_id: str = ""
    task_id: int = 0
    duration_s: float = 0.0
    command_id: int = 0

    def key(self) -> tuple:
        """What the robot is asked to do (not which task or command asks it)."""
        return (self.type, self.region, self.object_id, self.person_id)

    def label(self) -> str:
        who = " -> ".join(x for x in (self.object_id, self.person_id) if x)
        return f"{ACTION_NAMES[self.type]} {who} @ {self.region}".replace("  ", " ")


@dataclass(frozen=True)
class TaskView:
    """An open task as the policy sees it."""

    id: int
    object_id: str
    person_id: str
    priority: float
    picked_up: bool = False


def needed_entity(task: TaskView, held) -> str:
    """The entity a task needs next: its person once its object is held, else its object."""
    return task.person_id if task.object_id in held else task.object_id


def serve(task: TaskView, region: str, holding: bool) -> Action:
    """The action that moves ``task`` on at ``region``: DELIVER when its object is held, else
    PICK_UP."""
    if holding:
        return Action(DELIVER, region, task.object_id, task.person_id, task.id)
    return Action(PICK_UP, region, task.object_id, task_id=task.id)


def candidate_regions(state: PolicyState, p_min: float) -> list[tuple[TaskView, int]]:
    """The tasks a policy can serve now (the one in hand, else every task not picked up) with
    each region, in index order, where the entity it needs next is likelier than ``p_min``, or
    is likeliest; a task whose entity has no belief is left out."""
    held = [t for t in state.tasks if t.object_id in state.held]
    out = []
    for task in held or [t for t in state.tasks if not t.picked_up]:
        entity = needed_entity(task, state.held)
        if entity not in state.beliefs:
            continue
        p = np.asarray(state.beliefs[entity], dtype=float)
        regions = set(np.flatnonzero(p > p_min).tolist()) | {int(np.argmax(p))}
        out += [(task, r) for r in sorted(regions)]
    return out


@dataclass(frozen=True)
class PolicyState:
    """What a decision is made on.

    Attributes
    ----------
    t : sim time, s.
    robot_xy : (2,) robot position, map frame.
    region_names : (R,) the office's regions; ``region_means`` (R, 2).
    beliefs : entity id -> P(region) (R,), the tracker's (filtered or smoothed) belief.
    held : ids of the objects the robot holds (the robot's own report: /robot/state).
    tasks : the open tasks.
    handed_over : ids of the objects the robot has handed over (before the queue may say so).
    excluded : action keys (:meth:`Action.key`) the robot refused in this state; a policy never
        proposes them (repeating a refused command cannot change the answer).
    """

    t: float
    robot_xy: np.ndarray
    region_names: tuple[str, ...]
    region_means: np.ndarray
    beliefs: dict
    held: tuple[str, ...]
    tasks: tuple[TaskView, ...]
    handed_over: tuple[str, ...] = ()
    excluded: frozenset = frozenset()


@dataclass
class Decision:
    t: float
    candidates: list[Action]
    scores: np.ndarray
    chosen_index: int
    explore: bool = False
    reward: float = 0.0
    elapsed_s: float = 0.0
    td_error: float = 0.0
    contributions: dict = field(default_factory=dict)
    #: Wall seconds the policy thought (a planner's search; a headless episode charges them).
    think_s: float = 0.0

    @property
    def chosen(self) -> Action:
        return self.candidates[self.chosen_index]


@dataclass(frozen=True)
class ShapedReward:
    """A reward added on events, by name: ``picked_up`` (a task's object picked up), ``delivered``,
    ``failed`` (an action failed), ``timed_out``. Zero for every event by default; the policy node
    reads the values from parameters (``shaped_reward.<event>``)."""

    picked_up: float = 0.0
    delivered: float = 0.0
    failed: float = 0.0
    timed_out: float = 0.0

    def __post_init__(self):
        for name in ("picked_up", "delivered", "failed", "timed_out"):
            if not np.isfinite(getattr(self, name)):
                raise ValueError(f"shaped_reward.{name}={getattr(self, name)} is not finite")


@dataclass(frozen=True)
class Reward:
    """r = sum of delivered tasks' priorities - cost_per_s * elapsed + shaped terms: the events'
    (:class:`ShapedReward`) and, when ``state_reward`` is set (a trained reward over the task's
    abstract states, :class:`errand.rewards.task_mdp.StateReward`), that of the state reached."""

    cost_per_s: float = 1.0
    shaped: ShapedReward = ShapedReward()
    state_reward: object = None

    def __call__(self, elapsed_s: float, delivered_priorities=(), events=(), state=None) -> float:
        """The reward of one decision interval: ``events`` are the event names of the interval
        (see :class:`ShapedReward`), ``state`` the PolicyState it ended in (None at the end of an
        episode)."""
        r = float(sum(delivered_priorities)) - self.cost_per_s * float(elapsed_s)
        r += float(sum(getattr(self.shaped, e) for e in events if hasattr(self.shaped, e)))
        if self.state_reward is not None and (state is not None or delivered_priorities):
            r += self.state_reward(state, bool(delivered_priorities))
        return r


class Policy(ABC):
    """Proposes candidates, scores them, chooses one. ``decide`` returns None when there is
    nothing to do (no open task)."""

    name: str = ""

    @abstractmethod
    def candidates(self, state: PolicyState) -> list[Action]:
        """The sensible actions in ``state``."""

    @abstractmethod
    def scores(self, state: PolicyState, candidates: list[Action]) -> np.ndarray:
        """One score per candidate (larger is better)."""

    def allowed(self, state: PolicyState) -> list[Action]:
        """The candidates, less those the robot refused in this state."""
        return [a for a in self.candidates(state) if a.key() not in state.excluded]

    def decide(self, state: PolicyState, reward: float = 0.0, elapsed_s: float = 0.0):
        cands = self.allowed(state)
        if not cands:
            return None
        scores = np.asarray(self.scores(state, cands), dtype=float)
        return Decision(state.t, cands, scores, int(np.argmax(scores)), False, reward, elapsed_s)
