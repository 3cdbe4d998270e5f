"""The oracle: a reference policy that knows where everything really is (headless only).

At each decision it reads the simulator's ground truth — where each object is, where each person
is or, while walking, which region they walk to — and chooses by exact search over the orders of
the remaining tasks: the one whose route is shortest. The robot carries ``carry_capacity`` = 1
object (the default office's robot), so a route serves the tasks one after the other: the held
task's delivery first, then for each task in the order its pick-up and its delivery. Dynamic
programming over subsets gives the exact best order in O(2^n n^2) (``errand.policy.routes``):

    F[S][j] = min over k in S of  c(q_j, p_k) + c(p_k, q_k) + 2 h + F[S - {k}][k],   F[{}][j] = 0

with p_k, q_k task k's object and person, c the planner's cost of a leg (the distance field of
the simulator's own wavefront planner, keyed by region as its MOVE_TO is, over the robot's top
speed) and h the manipulation time. The candidates are the same actions the other policies
choose from (PICK_UP or DELIVER of a task at the region its entity really is in); each scores
minus the route time it starts.

Two variants split its gap to the manual policy in two (``bench/gap.py``): ``order="priority"``
knows where everything is but serves the tasks in the manual policy's order (what knowing the
entities' places alone is worth), and ``where="belief"`` orders exactly but believes the tracker
(each entity in its most likely region: certainty-equivalent planning, what exact ordering is
worth on the beliefs a policy has). ``where="belief"`` reads no ground truth.

It is a reference, not a strict bound: people keep moving while the robot drives (the route is
planned from where they are now and replanned at every decision), a planner cost is not a drive
time (turns, looks and the approach are not in it), and the robot still finds the entity with its
own camera. It takes the ``World`` explicitly: the ground truth is never reachable from a node.
"""

from __future__ import annotations

import numpy as np
from errand.policy import Action, Policy, PolicyState
from errand.policy.core import TaskView, serve
from errand.policy.manual import ManualPolicy
from errand.policy.routes import best_order
from errand.policy.spec import Kind, register


class OraclePolicy(Policy):
    """Ground truth and exact search over task orders (see the module docstring); ``order``
    "best" or "priority" (the manual policy's), ``where`` "truth" or "belief"."""

    name = "oracle"

    def __init__(self, world, order: str = "best", where: str = "truth"):
        if order not in ("best", "priority"):
            raise ValueError(f"order={order!r}: expected best or priority")
        if where not in ("truth", "belief"):
            raise ValueError(f"where={where!r}: expected truth or belief")
        self.world, self.order, self.where = world, order, where
        cfg = world.config
        self.speed, self.handle_s = cfg.max_speed_mps, cfg.manipulation_time_s
        self._index = world.office.region_index
        self._last: dict[int, float] = {}

    # ---------------------------------------------------------------- where things are
    def _where(self, state: PolicyState) -> dict[str, tuple[np.ndarray, int]]:
        return self._truth() if self.where == "truth" else self._believed(state)

    def _believed(self, state: PolicyState) -> dict[str, tuple[np.ndarray, int]]:
        """Each entity at the mean of its most likely region (the world's region index)."""
        out = {}
        for eid, p in state.beliefs.items():
            r = int(np.argmax(p))
            out[eid] = (np.asarray(state.region_means[r], dtype=float),
                        self._index[state.region_names[r]])  # fmt: skip
        return out

    def _truth(self) -> dict[str, tuple[np.ndarray, int]]:
        """Each entity's position and the region it is in or, walking, walks to."""
        ents, out = self.world.entities, {}
        for i, p in enumerate(ents.people):
            r = int(
                ents.person_dest[i] if ents.person_path[i] is not None else ents.person_region[i]
            )
            out[p.id] = (np.asarray(ents.person_pos[i], dtype=float), r)
        for i, o in enumerate(ents.objects):
            out[o.id] = (np.asarray(ents.object_pos[i], dtype=float), int(ents.object_region[i]))
        return out

    def _cost(self, xy: np.ndarray, region: int) -> float:
        """Drive time from ``xy`` to ``region``'s mean by the simulator's planner, seconds."""
        planner = self.world.planner
        goal = self.world.office.regions[region].mean
        field = planner.field(goal, key=region)  # the sim's MOVE_TO caches the same fields
        i, j = planner.nearest_free(np.asarray(xy, dtype=float))
        return float(field[i, j]) / self.speed

    # ---------------------------------------------------------------- the policy
    def candidates(self, state: PolicyState) -> list[Action]:
        where = self._where(state)
        held = [t for t in state.tasks if t.object_id in state.held]
        servable = held or [t for t in state.tasks if not t.picked_up]
        if self.order == "priority":  # the manual policy's task (held first, else priority)
            servable = [t for t in [ManualPolicy.current_task(state)] if t is not None]
            self._last = {t.id: 0.0 for t in servable}
        else:
            self._last = self._route_times(state, servable, where)
        names = self.world.office.regions
        return [serve(t, names[where[self._needed(t, state)][1]].name, t.object_id in state.held)
                for t in servable]  # fmt: skip

    def scores(self, state: PolicyState, candidates: list[Action]) -> np.ndarray:
        return np.array([-self._last[a.task_id] for a in candidates])

    @staticmethod
    def _needed(task: TaskView, state: PolicyState) -> str:
        return task.person_id if task.object_id in state.held else task.object_id

    def _route_times(self, state, servable, where) -> dict[int, float]:
        """Task id -> the shortest time of a route that serves it first and then all the rest."""
        robot = np.asarray(state.robot_xy, dtype=float)
        h = self.handle_s
        held = [t for t in state.tasks if t.object_id in state.held]
        rest = [t for t in state.tasks if t not in held and not t.picked_up]
        if held:  # deliver what is in hand first, then the rest in the best order
            t0 = held[0]
            q_xy, q_r = where[t0.person_id]
            start = self._cost(robot, q_r) + h
            if not rest:
                return {t0.id: start}
            first, legs = self._legs(rest, where, q_xy)
            total, _ = best_order(first, legs)
            return {t0.id: start + float(total.min())}
        first, legs = self._legs(rest, where, robot)
        total, _ = best_order(first, legs)
        return {t.id: float(total[k]) for k, t in enumerate(rest)}

    def _legs(self, tasks, where, start_xy) -> tuple[np.ndarray, np.ndarray]:
        """(n,) serving task k first from ``start_xy``, (n, n) task k right after task j."""
        h = self.handle_s
        p = [where[t.object_id] for t in tasks]
        q = [where[t.person_id] for t in tasks]
        carry = np.array([self._cost(p[k][0], q[k][1]) + 2 * h for k in range(len(tasks))])
        first = np.array([self._cost(start_xy, p[k][1]) for k in range(len(tasks))]) + carry
        legs = np.array([[self._cost(q[j][0], p[k][1]) for k in range(len(tasks))]
                         for j in range(len(tasks))]) + carry[None, :]  # fmt: skip
        return first, legs


#: The oracle and the two halves of its gap to manual, as policy kinds (``PolicySpec(kind)``):
#: ground truth and the best order; ground truth in the manual policy's order; the best order on
#: the tracker's most likely regions.
ORACLES = {"oracle": {}, "oracle_priority": {"order": "priority"},
           "belief_order": {"where": "belief"}}  # fmt: skip


def _kind(name: str) -> Kind:
    def build(spec, context, rng, smoothed) -> OraclePolicy:
        if context.world is None:
            raise ValueError(f"policy {name!r} reads the simulator's ground truth: headless only")
        return OraclePolicy(context.world, **ORACLES[name])

    return Kind(build, lambda spec: f"{name}: the simulator's ground truth, {ORACLES[name]}")


for _name in ORACLES:
    register(_name, _kind(_name))
