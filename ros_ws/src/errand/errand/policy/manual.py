"""The manual policy of thesis 7.5.2, the baseline the learned policy is compared with.

Tasks are served one at a time in priority order (the highest first; a task whose object the robot
holds comes before all others). For the task at hand the entity needed next is its object (to pick
up) or, once held, its person (to deliver to). Regions are visited in order of that entity's
belief: in the most likely region the robot picks up or delivers when the entity is believed there
(P >= ``believe``), and otherwise moves there for ``move_s`` seconds to look. A failed pick-up or
delivery leaves the tracker's negative information behind, so the next decision turns to the next
most likely region.

Candidates are one action per region the entity may be in (P > 0), scored by P(entity in r): the
choice is the most likely region, and its action the one the rule above gives.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .core import MOVE_TO, Action, Policy, PolicyState, TaskView, needed_entity, serve


@dataclass(frozen=True)
class ManualConfig:
    """``believe``: pick up or deliver in a region where P(entity there) >= this; ``move_s``:
    else a MOVE_TO there of this many seconds."""

    believe: float = 0.5
    move_s: float = 60.0

    def __post_init__(self):
        if not 0.0 < self.believe <= 1.0:
            raise ValueError(f"believe={self.believe} is out of range (0, 1]")
        if not self.move_s > 0:
            raise ValueError(f"move_s={self.move_s} must be > 0")


class ManualPolicy(Policy):
    name = "manual"

    def __init__(self, believe: float = 0.5, move_s: float = 60.0):
        self.config = ManualConfig(believe, move_s)
        self.believe, self.move_s = believe, move_s

    @staticmethod
    def current_task(state: PolicyState) -> TaskView | None:
        """The task to serve: one whose object is held, else the highest priority (then the
        oldest)."""
        held = [t for t in state.tasks if t.object_id in state.held]
        if held:
            return held[0]
        waiting = [t for t in state.tasks if not t.picked_up]
        return max(waiting, key=lambda t: (t.priority, -t.id), default=None)

    def candidates(self, state: PolicyState) -> list[Action]:
        task = self.current_task(state)
        if task is None:
            return []
        holding = task.object_id in state.held
        p = np.asarray(state.beliefs[needed_entity(task, state.held)], dtype=float)
        out = []
        for r in np.flatnonzero(p > 0):
            name = state.region_names[r]
            if p[r] < self.believe:
                out.append(Action(MOVE_TO, name, task_id=task.id, duration_s=self.move_s))
            else:
                out.append(serve(task, name, holding))
        return out

    def scores(self, state: PolicyState, candidates: list[Action]) -> np.ndarray:
        task = self.current_task(state)
        p = np.asarray(state.beliefs[needed_entity(task, state.held)], dtype=float)
        index = {n: i for i, n in enumerate(state.region_names)}
        return np.array([p[index[a.region]] for a in candidates])


def build(spec, context, rng, smoothed) -> ManualPolicy:
    """The manual policy of a ``PolicySpec`` (errand.policy.spec); it reads only the beliefs."""
    return ManualPolicy(spec.manual.believe, spec.manual.move_s)


def describe(spec) -> str:
    m = spec.manual
    return f"manual: act where P >= {m.believe}, else look {m.move_s} s"
