"""Think while the robot acts: a planner plans its next decision while the current command runs.

When a command is sent, :meth:`ThinkAhead.plan_ahead` predicts, in the planner's own model
(errand.policy.pouct's terms), the state the command will end in, for its two likeliest
outcomes, and runs the planner's search on each:

PICK_UP x @ r, DELIVER x -> y @ r
    done (x in hand; the task delivered) or failed (the entity not in r: its belief there drops
    to zero), the act lasting the model's drive, approach and hand (and two looks if it fails);
MOVE_TO r
    nothing seen in r (every needed entity's belief there times 1 - ``move_sees``), or the
    needed entity likeliest in r seen there.

Over the command's predicted duration each person's belief moves by their region transition
model (raised to the duration), and the robot ends at r's mean.

When the command ends, :meth:`ThinkAhead.decide` re-checks: the predicted outcome that matches
the robot's (what it holds, which tasks are open) and whose beliefs lie nearest the tracker's
stands when its choice is still allowed and the beliefs it concerns (an act's entity; for a move,
every needed entity's probability of the move's region) moved no more than ``recheck_tv`` from
the prediction. Then the decision costs the re-check alone (``Decision.think_s``, milliseconds);
otherwise the planner searches on the real state with ``fallback_share`` of its budget.

A headless episode starts the thinking ahead when the command goes out and charges only the part
that outlasts the command (errand.headless.delivery_run); policy_node runs it in a thread and
waits for it only if the command ends first.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, replace

import numpy as np
from errand_spec import check_fields, spec

from .core import DELIVER, MOVE_TO, PICK_UP, Action, Decision, Policy, PolicyState
from .pouct import PouctPolicy

#: The kinds that plan (and so can plan ahead).
PLANNERS = ("pouct", "rollout", "guided")


@dataclass(frozen=True)
class AheadConfig:
    """Whether a planner thinks while the robot acts, and how its plans are re-checked."""

    enabled: bool = False
    recheck_tv: float = spec(
        0.25, 0.0, 1.0,
        "a plan made ahead stands where the beliefs its choice concerns moved at most this far "
        "from the prediction",
    )  # fmt: skip
    fallback_share: float = spec(0.25, 0.0, 1.0, "a plan that does not stand: the planner "
                                 "searches again with this share of its budget",
                                 lo_open=True)  # fmt: skip

    def __post_init__(self):
        if not isinstance(self.enabled, bool):
            raise ValueError(f"ahead.enabled={self.enabled!r}: expected true or false")
        check_fields(self)


@dataclass(frozen=True)
class Outcome:
    """One predicted end of a command: its name (done, failed, unseen, seen) and the state."""

    name: str
    state: PolicyState


def _key(state: PolicyState) -> tuple:
    return tuple(sorted(state.held)), tuple(sorted(t.id for t in state.tasks))


def _needed(state: PolicyState) -> list[str]:
    out = []
    for t in state.tasks:
        for e in (t.person_id,) if t.object_id in state.held else (t.object_id, t.person_id):
            if e not in out:
                out.append(e)
    return out


def model_of(planner) -> tuple[PouctPolicy, object]:
    """The POUCT policy whose pieces (geometry, people) a planner plans with, and its model's
    terms (a PouctConfig)."""
    if isinstance(planner, PouctPolicy):
        return planner, planner.config
    return planner.pomdp, planner.model_config


def predict(planner, state: PolicyState, action: Action) -> list[Outcome]:
    """The states ``action`` sent in ``state`` likeliest ends in, in ``planner``'s model (see
    the module docstring)."""
    pomdp, c = model_of(planner)
    names = list(state.region_names)
    if action.region not in names:
        return []
    r = names.index(action.region)
    drive = float(pomdp.geometry.distance_from(state.robot_xy)[r]) / c.speed_mps
    drive = drive if math.isfinite(drive) else 600.0
    beliefs = {e: np.asarray(p, dtype=float) for e, p in state.beliefs.items()}
    task = next((t for t in state.tasks if t.id == action.task_id), None)

    def after(dt: float, beliefs: dict, **changes) -> PolicyState:
        moved = {}
        for e, p in beliefs.items():
            if e in pomdp.people:
                p = p @ pomdp.transition(e, dt)
            moved[e] = p / p.sum() if p.sum() > 0 else p
        return replace(state, t=state.t + dt, robot_xy=np.asarray(state.region_means[r]),
                       beliefs=moved, excluded=frozenset(), **changes)  # fmt: skip

    def without(entity: str, keep: float) -> dict:
        b = dict(beliefs)
        if entity in b:
            p = b[entity].copy()
            p[r] *= keep
            b[entity] = p / p.sum() if p.sum() > 0 else b[entity]
        return b

    act_s, fail_s = c.step_s + drive + c.handle_s, c.step_s + drive + 2 * c.turn_s + c.handle_s
    if action.type == PICK_UP and task is not None:
        x = task.object_id
        done = tuple(replace(t, picked_up=True) if t.id == task.id else t for t in state.tasks)
        return [
            Outcome("done", after(act_s, beliefs, held=(*state.held, x), tasks=done)),
            Outcome("failed", after(fail_s, without(x, 0.0))),
        ]
    if action.type == DELIVER and task is not None:
        x = task.object_id
        left = tuple(t for t in state.tasks if t.id != task.id)
        held = tuple(h for h in state.held if h != x)
        return [
            Outcome(
                "done",
                after(act_s, beliefs, held=held, tasks=left, handed_over=(*state.handed_over, x)),
            ),  # fmt: skip
            Outcome("failed", after(fail_s, without(task.person_id, 0.0))),
        ]
    if action.type == MOVE_TO:
        needed = [e for e in _needed(state) if e in beliefs]
        unseen = {**beliefs, **{e: without(e, 1.0 - c.move_sees)[e] for e in needed}}
        out = [Outcome("unseen", after(c.step_s + drive, unseen))]
        if needed:
            e = max(needed, key=lambda e: beliefs[e][r])
            seen = np.zeros(len(names))
            seen[r] = 1.0
            out.append(Outcome("seen", after(c.step_s + drive, {**unseen, e: seen})))
        return out
    return []


def tv(p, q) -> float:
    """Total variation distance of two region distributions."""
    return 0.5 * float(np.abs(np.asarray(p, dtype=float) - np.asarray(q, dtype=float)).sum())


def drift(predicted: PolicyState, real: PolicyState, action: Action) -> float:
    """How far the real beliefs that ``action`` concerns lie from the predicted ones: for an act,
    its entity's belief (total variation); for a move, the largest change of any needed
    entity's probability of the move's region."""
    if action.type == MOVE_TO:
        r = list(real.region_names).index(action.region)
        return max((abs(float(real.beliefs[e][r]) - float(predicted.beliefs[e][r]))
                    for e in _needed(real) if e in real.beliefs and e in predicted.beliefs),
                   default=0.0)  # fmt: skip
    e = action.object_id if action.type == PICK_UP else action.person_id
    if e not in real.beliefs or e not in predicted.beliefs:
        return math.inf
    return tv(real.beliefs[e], predicted.beliefs[e])


class ThinkAhead(Policy):
    """A planner (POUCT, the rollout planner, the guided planner) that plans ahead (see the
    module docstring). Each decision's ``contributions['ahead']`` says how it was made: 1 by a
    plan made ahead, 0 by a search after one that did not stand, -1 with none made."""

    def __init__(self, planner: Policy, config: AheadConfig = AheadConfig()):
        self.planner, self.config = planner, config
        self.name = planner.name
        self.plans: list[tuple[Outcome, Decision]] = []
        self.ahead_s = 0.0

    def candidates(self, state: PolicyState) -> list[Action]:
        return self.planner.candidates(state)

    def scores(self, state, candidates):
        return self.planner.scores(state, candidates)

    def plan_ahead(self, state: PolicyState, action: Action) -> float:
        """Plan the decision after ``action`` (sent in ``state``) for its likeliest outcomes;
        returns the wall seconds it took."""
        t0 = time.perf_counter()
        self.plans = []
        for outcome in predict(self.planner, state, action):
            d = self.planner.decide(outcome.state)
            if d is not None:
                self.plans.append((outcome, d))
        self.ahead_s = time.perf_counter() - t0
        return self.ahead_s

    def forget(self) -> None:
        """Drop the plans made ahead: the command they follow was withdrawn, or is not the
        next thing the robot does (the agent puts an object down first)."""
        self.plans = []

    def standing(self, state: PolicyState) -> Decision | None:
        """The plan made ahead that stands in ``state`` (None: none does)."""
        key = _key(state)
        allowed = {a.key() for a in self.planner.allowed(state)}
        best, best_drift = None, math.inf
        for outcome, d in self.plans:
            if _key(outcome.state) != key or d.chosen.key() not in allowed:
                continue
            x = drift(outcome.state, state, d.chosen)
            if x <= self.config.recheck_tv and x < best_drift:
                best, best_drift = d, x
        return best

    def decide(self, state: PolicyState, reward: float = 0.0, elapsed_s: float = 0.0):
        t0 = time.perf_counter()
        made = bool(self.plans)
        d = self.standing(state) if made else None
        self.plans = []
        if d is not None:
            d.t, d.reward, d.elapsed_s = state.t, reward, elapsed_s
            d.contributions = {**d.contributions, "ahead": 1}
            d.think_s = time.perf_counter() - t0
            return d
        if made:
            with self.fallback():
                d = self.planner.decide(state, reward, elapsed_s)
        else:
            d = self.planner.decide(state, reward, elapsed_s)
        if d is not None:
            d.contributions = {**d.contributions, "ahead": 0 if made else -1}
            d.think_s = time.perf_counter() - t0
        return d

    def fallback(self):
        """A context in which the planner has ``fallback_share`` of its budget."""
        return _Budget(self.planner, self.config.fallback_share)


class _Budget:
    """Scales a planner's budget (wall seconds, or its count) for the ``with`` block."""

    def __init__(self, planner, share: float):
        self.planner, self.share = planner, share
        self.saved = self.saved_draws = None

    def __enter__(self):
        p = self.planner
        self.saved = p.config
        c = p.config
        if hasattr(c, "num_sims"):  # POUCT, guided
            p.config = replace(c, planning_time_s=c.planning_time_s * self.share,
                               num_sims=max(1, round(c.num_sims * self.share))
                               if c.num_sims > 0 else c.num_sims)  # fmt: skip
        else:  # the rollout planner: its draws are its POUCT's particles
            n = max(2, round(c.num_samples * self.share))
            p.config = replace(c, planning_time_s=c.planning_time_s * self.share, num_samples=n)
            self.saved_draws = p.pomdp.config
            p.pomdp.config = replace(p.pomdp.config, num_particles=n)
        return self

    def __exit__(self, *exc):
        self.planner.config = self.saved
        if self.saved_draws is not None:
            self.planner.pomdp.config = self.saved_draws
        return False
