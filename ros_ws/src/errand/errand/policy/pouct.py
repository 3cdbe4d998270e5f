"""POUCT: a Monte-Carlo tree search planner (pomdp-py's ``POUCT``) on the tracker's beliefs, the
reference a user would pick instead of Smoothed Sarsa. The tracker stays the one belief: each
decision draws particles from its region probabilities (``agent.set_belief``), plans, and takes
the best root action; POUCT never updates the belief itself.

The model (macro actions, the same candidates as Smoothed Sarsa's):

State
    Where the robot is (its start, or the region its last action went to), what it holds, the
    region of every entity the open tasks need (their objects not held, their persons), and which
    tasks are open.
Actions
    MOVE_TO r, PICK_UP x @ r, DELIVER x -> y @ r for every open task over the regions its entity
    may be in (P > ``p_min``, and always the most likely): the same set as
    ``SarsaPolicy.candidates``. A PICK_UP needs free hands; a DELIVER the task's object in hand.
Transition
    An action lasts its drive (the office's path distances over ``speed_mps``) and, for a pick-up
    or a delivery, the approach's end and the hand (``handle_s``); a failed one also looks twice
    (``turn_s`` each: a full turn, then a second viewpoint); every command costs ``step_s`` more
    (it stops, a decision is made, it starts again). A found entity needs no look: the approach
    watches with the camera as it drives and goes to the entity where it sees it. Over that time
    every person moves by their region transition matrix (the tracker's, from /office), raised to
    the action's duration; objects stay unless held. A pick-up or delivery at r finds its entity
    in region q with the chance the robot sees q from r or on its way there (``find``: 1 for
    q = r, else the larger of the office geometry's visibility and route visibility), and ends
    where it found it. These terms are the simulator's, measured (bench/calibration.py,
    docs/policy.md).
Reward
    Smoothed Sarsa's: the task's priority on delivery, minus ``cost_per_s`` per second.
Observation
    Whether the action succeeded, and where each needed entity was seen, if it was: the robot's
    camera sees an entity in a region q it sees on its way or at its goal (``find``) with
    probability ``move_sees`` times that, and an act's own region wholly (the approach looks
    there). The robot sees all the way, not only on arrival, as the tracker does.

Rollouts follow the manual policy's rule on the simulated state (``rollout: manual``: serve the
highest priority task where its entity is in that state, so a rollout's return is what finishing
the tasks costs), the same rule without looking at the state (``rollout: belief``: where the
history last saw the entity, else the regions in order of the decision's belief, skipping those
the history looked in and did not see it: the manual policy's own rule), or act at random
(``rollout: random``, cut off at ``max_depth``). A rollout that reads the state knows where
everything is from the first step, so it values a move that finds nothing and a look that finds
the entity alike, and the search wanders (decision 62).

Thinking takes time: the planning budget is ``planning_time_s`` of wall time, or ``num_sims``
simulations (reproducible); a headless episode charges the wall time of each decision to its sim
clock (``Decision.think_s``). pomdp-py draws from Python's ``random``; it is seeded from the
policy's generator before every search, so that a seed gives the same decisions for a
``num_sims`` budget.
"""

from __future__ import annotations

import math
import random
import time
from dataclasses import dataclass, replace

import numpy as np
import pomdp_py
from errand_spec import check_fields, spec

from .core import (
    DELIVER,
    MOVE_TO,
    PICK_UP,
    Action,
    Decision,
    Policy,
    PolicyState,
    candidate_regions,
    serve,
)
from .features import OfficeGeometry

ROLLOUTS = ("manual", "belief", "random")


@dataclass(frozen=True)
class PouctConfig:
    """The planner's parameters (each with its range; policy_node declares them)."""

    planning_time_s: float = spec(0.5, 0.0, 60.0, "wall s of search a decision (0: num_sims)")
    num_sims: int = spec(-1, -1, 10_000_000, "simulations per decision (-1: planning_time_s)")
    max_depth: int = spec(24, 1, 200, "actions a simulation looks ahead (two a task, and more)")
    exploration_const: float = spec(50.0, 0.0, 1e6, "UCB1's c (the returns' scale, reward units)")
    num_particles: int = spec(200, 1, 100_000, "particles drawn from the tracker's belief")
    discount: float = spec(1.0, 0.0, 1.0, "per action; 1 = the undiscounted sum to max_depth",
                           lo_open=True)  # fmt: skip
    p_min: float = spec(0.02, 0.0, 1.0, "a region is a candidate where P(entity) > this")
    here_m: float = spec(1.0, 0.0, 100.0, "no move to a region whose mean is this near, m")
    speed_mps: float = spec(0.95, 0.0, 5.0, "the robot's speed over the office's path "
                            "distances, m/s", lo_open=True)  # fmt: skip
    turn_s: float = spec(4.6, 0.0, 60.0, "one look of a failed act (a failed act looks twice), s")
    handle_s: float = spec(
        0.4, 0.0, 60.0, "a found act's approach end and grasp beyond the drive, s"
    )
    move_sees: float = spec(0.9, 0.0, 1.0, "chance a move shows an entity in the region reached")
    step_s: float = spec(1.6, 0.0, 60.0, "each command's own cost: stop, decide, start again, s")
    cost_per_s: float = spec(1.0, 0.0, 1e6, "reward: cost per sim second")
    rollout: str = "manual"

    def __post_init__(self):
        check_fields(self)
        if self.rollout not in ROLLOUTS:
            raise ValueError(f"rollout={self.rollout!r}: expected one of {', '.join(ROLLOUTS)}")
        if self.planning_time_s <= 0 and self.num_sims < 1:
            raise ValueError("give a budget: planning_time_s > 0 or num_sims >= 1")


# ---------------------------------------------------------------- the POMDP's pieces
class State(pomdp_py.State):
    """``at``: the robot's region (-1: where it stands now); ``held``: task index of the object
    in hand (-1: none); ``locs``: the region of each needed entity; ``open``: open task indices."""

    __slots__ = ("at", "held", "locs", "open", "_hash")

    def __init__(self, at: int, held: int, locs: tuple, open_: frozenset):
        self.at, self.held, self.locs, self.open = at, held, locs, open_
        self._hash = hash((at, held, locs, open_))

    def __hash__(self):
        return self._hash

    def __eq__(self, other):
        return isinstance(other, State) and (self.at, self.held, self.locs, self.open) == (
            other.at, other.held, other.locs, other.open
        )  # fmt: skip


class MacroAction(pomdp_py.Action):
    """One candidate: its kind, region index and task index (-1 for a move of no task)."""

    def __init__(self, kind: int, region: int, task: int, action: Action):
        self.kind, self.region, self.task, self.action = kind, region, task, action
        self._key = (kind, region, task)

    def __hash__(self):
        return hash(self._key)

    def __eq__(self, other):
        return isinstance(other, MacroAction) and self._key == other._key

    def __repr__(self):
        return self.action.label()


class Seen(pomdp_py.Observation):
    """The action succeeded (``ok``), and where each needed entity was seen (``seen[slot]``: its
    region, -1 where it was not seen)."""

    def __init__(self, ok: bool, seen: tuple):
        self.ok, self.seen = ok, seen
        self._hash = hash((ok, seen))

    def __hash__(self):
        return self._hash

    def __eq__(self, other):
        return isinstance(other, Seen) and (self.ok, self.seen) == (other.ok, other.seen)


@dataclass
class Problem:
    """One decision's POMDP: the tasks (objects, persons, priorities), the needed entities and
    their models, the drive times, the candidate actions."""

    tasks: list  # TaskView
    entities: list[str]  # needed entities, indexed by State.locs
    obj_slot: list[int]  # task -> slot of its object in locs (-1: held at the start)
    person_slot: list[int]  # task -> slot of its person
    moves: list  # slot -> callable(region, seconds, rng) -> region (people), None for objects
    drive0: np.ndarray  # (R,) s from where the robot stands to each region
    drive: np.ndarray  # (R, R) s between regions
    actions: list[MacroAction]
    here: frozenset  # regions whose mean is where the robot stands (a move there ends at once)
    #: (R + 1, R, R): an act at r from region s (the last row: from where the robot stands) finds
    #: an entity that is in q with this chance
    find: np.ndarray | None = None

    def p_find(self, at: int, region: int, where: int) -> float:
        """The chance an act at ``region`` from ``at`` (-1: the start) finds an entity in
        ``where`` (1 where they are the same region; 0 without a find table)."""
        if where == region:
            return 1.0
        return 0.0 if self.find is None else float(self.find[at, region, where])


class Model(pomdp_py.BlackboxModel):
    """(s', o, r, 1) ~ G(s, a): see the module docstring."""

    def __init__(self, problem: Problem, config: PouctConfig, rng: np.random.Generator):
        self.p, self.c, self.rng = problem, config, rng

    def duration(self, state: State, action: MacroAction, ok: bool) -> float:
        c = self.c
        drive = (
            self.p.drive0[action.region] if state.at < 0 else self.p.drive[state.at, action.region]
        )
        if not np.isfinite(drive):
            drive = 600.0  # unreachable by the office's graph: a long way round
        if action.kind == MOVE_TO:
            return float(c.step_s + drive)
        looks = 0 if ok else 2
        return float(c.step_s + drive + looks * c.turn_s + c.handle_s)

    def sample(self, state: State, action: MacroAction):
        p, c = self.p, self.c
        if not state.open:  # every task done: nothing happens, nothing costs
            return state, Seen(True, ()), 0.0, 1
        locs = list(state.locs)
        t = action.task
        ok, end = True, action.region
        if action.kind in (PICK_UP, DELIVER):
            can = (state.held < 0 and t in state.open) if action.kind == PICK_UP else (
                state.held == t)  # fmt: skip
            where = locs[p.obj_slot[t] if action.kind == PICK_UP else p.person_slot[t]]
            ok = can and self.rng.uniform() < p.p_find(state.at, action.region, where)
            end = where if ok else action.region
        dt = self.duration(state, action, ok)
        for slot, move in enumerate(p.moves):  # people walk while the robot acts
            if move is not None:
                locs[slot] = move(locs[slot], dt, self.rng)
        held, open_, reward = state.held, state.open, -c.cost_per_s * dt
        if action.kind == DELIVER and ok:
            held, open_ = -1, state.open - {t}
            reward += p.tasks[t].priority
        elif action.kind == PICK_UP and ok:
            held = t
        carried = p.obj_slot[held] if held >= 0 else -1
        seen = tuple(
            -1 if slot == carried or self.rng.uniform() >= self.p_see(state.at, action, q)
            else q for slot, q in enumerate(locs)
        )  # fmt: skip
        return State(end, held, tuple(locs), open_), Seen(ok, seen), reward, 1

    def p_see(self, at: int, action: MacroAction, where: int) -> float:
        """The chance the robot sees an entity in ``where`` during ``action`` from ``at``: an
        act's own region wholly; else what it sees on its way and at its goal, times
        ``move_sees``."""
        if action.kind != MOVE_TO and where == action.region:
            return 1.0
        return self.c.move_sees * self.p.p_find(at, action.region, where)


class ActionSet(pomdp_py.RolloutPolicy):
    """The candidates valid in a state: with the task's object in hand, its delivery and the
    moves; with free hands, the pick-ups of open tasks and the moves."""

    def __init__(self, problem: Problem):
        self.p = problem

    def get_all_actions(self, state=None, history=None):
        if state is None:
            return self.p.actions
        # none valid (every task done, the robot where the only move goes): any, to no effect
        return [a for a in self.p.actions if valid(a, state, self.p.here)] or self.p.actions

    def rollout(self, state, history=None):
        return random.choice(self.get_all_actions(state))


class ManualRollout(ActionSet):
    """The manual policy's rule on the simulated state: serve the highest priority open task (the
    one in hand first) where its entity is in that state. A rollout so finishes the tasks in
    about two actions each, and its return is what finishing them costs from there (with free
    actions, a rollout cut off at the depth would favour whatever spends least time, such as a
    short move that achieves nothing)."""

    def __init__(self, problem: Problem):
        super().__init__(problem)
        self.by_key = {(a.task, a.kind, a.region): a for a in problem.actions if a.kind != MOVE_TO}

    def served(self, state) -> tuple[int, int, int] | None:
        """The task the manual rule serves next (the one in hand, else the highest priority open
        one), its act (PICK_UP or DELIVER) and the slot of the entity it needs; None when none."""
        p = self.p
        if state.held >= 0:
            return state.held, DELIVER, p.person_slot[state.held]
        if state.open:
            t = max(state.open, key=lambda k: (p.tasks[k].priority, -k))
            return t, PICK_UP, p.obj_slot[t]
        return None

    def rollout(self, state, history=None):
        serve = self.served(state)
        if serve is None:
            return self.p.actions[0]
        t, kind, slot = serve
        act = self.by_key.get((t, kind, state.locs[slot]))
        if act is None:  # the entity is where no candidate goes: any valid action
            return random.choice(self.get_all_actions(state))
        return act


class BeliefRollout(ManualRollout):
    """The manual policy's rule without the state's secrets: the highest priority open task (the
    one in hand first), at the region the history last saw its entity in, else at the likeliest
    region by the decision's belief (``order``: slot -> regions, likeliest first) that the
    history has not looked in without seeing it; when every one was tried, the likeliest again."""

    def __init__(self, problem: Problem, order: list[list[int]]):
        super().__init__(problem)
        self.order = order

    def rollout(self, state, history=None):
        serve = self.served(state)
        if serve is None:
            return self.p.actions[0]
        t, kind, slot = serve
        seen_at, looked = None, set()
        for a, o in history or ():
            if not isinstance(o, Seen) or not o.seen:
                continue
            if o.seen[slot] >= 0:
                seen_at = o.seen[slot]
            elif a.kind != MOVE_TO:  # a full look there, without it
                looked.add(a.region)
                seen_at = None if seen_at == a.region else seen_at
        go = [r for r in self.order[slot] if (t, kind, r) in self.by_key]
        if seen_at is not None and (t, kind, seen_at) in self.by_key:
            return self.by_key[(t, kind, seen_at)]
        left = [r for r in go if r not in looked] or go
        if not left:  # no candidate serves it: any valid action
            return random.choice(self.get_all_actions(state))
        return self.by_key[(t, kind, left[0])]


#: Every node of pomdp-py's tree starts as INIT_VISITS visits of return INIT_VALUE (the library's
#: defaults, set here so that the decision can read its nodes: a node's value is the running mean
#: over them and the real returns). A pseudo-visit of value 0 would pull the value of a rarely
#: tried action towards 0, above its negative returns.
INIT_VISITS, INIT_VALUE = 0, 0.0


def returns_mean(node) -> float:
    """The mean of the real returns through a tree node (nan: none yet), whatever the node's
    initial visits and value."""
    n = node.num_visits - INIT_VISITS
    if n <= 0:
        return math.nan
    return (node.value * node.num_visits - INIT_VALUE * INIT_VISITS) / n


def belief_of(state: PolicyState, entity: str) -> np.ndarray:
    """The tracker's region probabilities of ``entity`` (uniform when it has none)."""
    R = len(state.region_names)
    return np.asarray(state.beliefs.get(entity, np.full(R, 1.0 / R)), dtype=float)


def valid(a: MacroAction, s: State, here: frozenset = frozenset()) -> bool:
    if a.kind == PICK_UP:
        return s.held < 0 and a.task in s.open
    if a.kind == DELIVER:
        return s.held == a.task
    # a move to where the robot is ends at once
    return s.at != a.region and not (s.at < 0 and a.region in here)


# ---------------------------------------------------------------- the policy
class PouctPolicy(Policy):
    """POUCT planning on particles of the tracker's belief (see the module docstring).

    ``people`` maps each person's id to its ``errand.tracking.EntityPrior`` (region transition
    matrix and period, from /office); ``geometry`` gives the drive distances. With ``seed``, the
    k-th decision draws (its particles, its simulations) from ``default_rng([seed, k])`` alone,
    so two runs that reach the same beliefs at their k-th decision search alike (a graph run and
    a headless one, with a ``num_sims`` budget); without it, from ``rng`` in turn.
    """

    name = "pouct"

    def __init__(self, geometry: OfficeGeometry, people: dict, config: PouctConfig = PouctConfig(),
                 *, rng: np.random.Generator | None = None,
                 seed: int | None = None):  # fmt: skip
        self.geometry, self.config = geometry, config
        self.people = people
        self.rng = rng if rng is not None else np.random.default_rng(0)
        self.seed, self.decisions = seed, 0
        self._powers: dict = {}
        self._find: np.ndarray | None = None
        self.last: dict = {}

    def transition(self, person: str, dt: float) -> np.ndarray:
        """A person's region transition matrix over ``dt`` seconds: their per-period matrix to
        the power dt / period (rounded), cached."""
        prior = self.people[person]
        key = (person, max(0, int(round(dt / prior.period_s))))
        P = self._powers.get(key)
        if P is None:
            self._powers[key] = P = np.linalg.matrix_power(prior.transition, key[1])
        return P

    # a person's region after ``dt`` seconds, drawn from ``transition``'s row
    def _move(self, person: str):
        prior = self.people[person]
        cumulative: dict = {}

        def move(region: int, dt: float, rng: np.random.Generator) -> int:
            n = max(0, int(round(dt / prior.period_s)))
            C = cumulative.get(n)
            if C is None:
                cumulative[n] = C = np.cumsum(self.transition(person, dt), axis=1)
            return int(np.searchsorted(C[region], rng.uniform() * C[region, -1], side="right"))

        return move

    def candidates(self, state: PolicyState) -> list[Action]:
        out = []
        for task, r in candidate_regions(state, self.config.p_min):
            name = state.region_names[r]
            out.append(Action(MOVE_TO, name, task_id=task.id, duration_s=600.0))
            out.append(serve(task, name, task.object_id in state.held))
        return out

    def problem(self, state: PolicyState) -> Problem:
        """The POMDP of one decision: every open task, the candidate actions over all of them."""
        names = list(state.region_names)
        tasks = list(state.tasks)
        entities, obj_slot, person_slot, moves = [], [], [], []
        slot_of: dict[str, int] = {}  # one slot an entity: a person of two tasks is one person

        def slot(entity: str, move) -> int:
            if entity not in slot_of:
                slot_of[entity] = len(entities)
                entities.append(entity)
                moves.append(move)
            return slot_of[entity]

        for task in tasks:
            held = task.object_id in state.held
            obj_slot.append(-1 if held else slot(task.object_id, None))
            who = task.person_id
            person_slot.append(slot(who, self._move(who) if who in self.people else None))
        actions, seen = [], set()
        for i, task in enumerate(tasks):
            for who, kind in ((task.object_id, PICK_UP), (task.person_id, DELIVER)):
                if kind == PICK_UP and task.object_id in state.held or who not in state.beliefs:
                    continue
                p = np.asarray(state.beliefs[who], dtype=float)
                for r in sorted(set(np.flatnonzero(p > self.config.p_min).tolist())
                                | {int(np.argmax(p))}):  # fmt: skip
                    act = serve(task, names[r], kind == DELIVER)
                    actions.append(MacroAction(kind, r, i, act))
                    if r not in seen:
                        seen.add(r)
                        actions.append(
                            MacroAction(
                                MOVE_TO, r, -1, Action(MOVE_TO, names[r], duration_s=600.0)
                            )
                        )
        speed = self.config.speed_mps
        dist0 = self.geometry.distance_from(state.robot_xy)
        here = frozenset(np.flatnonzero(dist0 <= self.config.here_m).tolist())
        return Problem(tasks, entities, obj_slot, person_slot, moves, dist0 / speed,
                       self.geometry.path / speed, actions, here,
                       self._find_table(int(np.argmin(dist0))))  # fmt: skip

    def _find_table(self, start: int) -> np.ndarray:
        """Problem.find: from each region, and (last row) from the start's nearest region."""
        if self._find is None:
            g = self.geometry
            vis = np.broadcast_to(g.visibility, (len(g.names),) * 3)
            route = g.route_visibility if g.route_visibility is not None else vis
            self._find = np.clip(np.maximum(vis, route), 0.0, 1.0)
        return np.concatenate([self._find, self._find[start : start + 1]])

    def particles(self, state: PolicyState, problem: Problem) -> list[State]:
        """``num_particles`` states drawn from the tracker's (independent) beliefs."""
        n = self.config.num_particles
        R = len(state.region_names)
        cols = []
        for e in problem.entities:
            p = belief_of(state, e)
            cols.append(self.rng.choice(R, size=n, p=p / p.sum()))
        held = next((i for i, t in enumerate(problem.tasks) if t.object_id in state.held), -1)
        open_ = frozenset(range(len(problem.tasks)))
        locs = np.array(cols, dtype=int).T if cols else np.zeros((n, 0), dtype=int)
        return [State(-1, held, tuple(int(x) for x in row), open_) for row in locs]

    def order(self, state: PolicyState, problem: Problem) -> list[list[int]]:
        """Each needed entity's regions, likeliest first by the tracker's belief."""
        out = []
        for e in problem.entities:
            p = belief_of(state, e)
            out.append([int(r) for r in np.argsort(-p, kind="stable")])
        return out

    def next_draws(self) -> None:
        """The k-th decision draws from ``default_rng([seed, k])`` (with a seed; else from the
        generator in turn)."""
        if self.seed is not None:
            self.rng = np.random.default_rng([self.seed, self.decisions])
        self.decisions += 1

    def prepared(self, state: PolicyState):
        """One decision's problem less the actions the robot refused in this state, its
        particles and the candidates valid at the start; None when there is nothing to decide
        (no action left, no particle, no open task)."""
        problem = self.problem(state)
        problem.actions = [a for a in problem.actions if a.action.key() not in state.excluded]
        start = self.particles(state, problem)
        if not problem.actions or not start or not start[0].open:
            return None
        return problem, start, [a for a in problem.actions if valid(a, start[0], problem.here)]

    def decide(self, state: PolicyState, reward: float = 0.0, elapsed_s: float = 0.0):
        t0 = time.perf_counter()  # all of it is thinking: the model, the particles, the search
        self.next_draws()
        ready = self.prepared(state)
        if ready is None:
            return None
        problem, start, valid_now = ready
        c = self.config
        random.seed(int(self.rng.integers(2**63)))
        if c.rollout == "belief":
            actions = BeliefRollout(problem, self.order(state, problem))
        else:
            actions = ActionSet(problem) if c.rollout == "random" else ManualRollout(problem)
        agent = pomdp_py.Agent(pomdp_py.Particles(start), actions,
                               blackbox_model=Model(problem, c, self.rng))  # fmt: skip
        planner = pomdp_py.POUCT(
            max_depth=c.max_depth, planning_time=c.planning_time_s if c.num_sims < 1 else -1.0,
            num_sims=c.num_sims, discount_factor=c.discount,
            exploration_const=c.exploration_const, rollout_policy=actions,
            num_visits_init=INIT_VISITS, value_init=INIT_VALUE,
        )  # fmt: skip
        planner.plan(agent)
        tree = agent.tree
        at_root = [a for a in valid_now if tree[a] is not None]
        if not at_root:
            return None
        visits = np.array([tree[a].num_visits - INIT_VISITS for a in at_root])
        values = np.array([returns_mean(tree[a]) for a in at_root])
        # The best visited action (pomdp-py's argmax would take an unvisited one, valued 0,
        # over every visited one here, where returns are negative).
        i = int(np.nanargmax(values)) if np.isfinite(values).any() else 0
        think = time.perf_counter() - t0
        self.last = {"sims": planner.last_num_sims, "think_s": think}
        return Decision(
            state.t, [a.action for a in at_root], values, i, False, reward, elapsed_s, 0.0,
            {"names": ["value", "visits"],
             "values": [[float(v), float(n)] for v, n in zip(values, visits)]}, think,
        )  # fmt: skip

    def scores(self, state, candidates):  # the search scores them: see decide
        raise NotImplementedError("PouctPolicy scores its candidates by search (decide)")


def build(spec, context, rng, smoothed) -> PouctPolicy:
    """POUCT of a ``PolicySpec`` (errand.policy.spec): its planner settings with the reward's
    cost per second, on the context's geometry and people."""
    config = replace(spec.pouct, cost_per_s=spec.reward.cost_per_s)
    return PouctPolicy(context.geometry, context.people, config, rng=rng, seed=spec.seed)


def describe(spec) -> str:
    c = spec.pouct
    budget = f"{c.num_sims} simulations" if c.num_sims > 0 else f"{c.planning_time_s} s"
    return f"pouct: {budget} a decision, depth {c.max_depth}, {c.rollout} rollouts"
