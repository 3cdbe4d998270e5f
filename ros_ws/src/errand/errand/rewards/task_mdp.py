"""The robot's delivery task as an abstract MDP, for the reward trainers (BIRL and BRS on the
robot), and the shaped reward the policy earns from it.

**States** (built from an office file): the robot's region and the task's stage -- ``REGION/seek``
(the task's object not yet held), ``REGION/carry`` (held) -- and ``done`` (delivered; absorbing).
**Actions:** ``go_REGION`` for each region, ``pick_up``, ``deliver``. ``go_r`` from region a
reaches r with probability 1 / (1 + d(a, r) / L) (d the shortest path between region means over
the office's region graph -- regions in one room, or in rooms a door joins, through the door --
and L = ``reach_m``, 5 m), else the robot is still on its way (stays). ``pick_up`` in a seek state
succeeds with the probability that an object of the office is in that region (the mean of the
objects' priors), ``deliver`` in a carry state with that of a person (the people's priors); the
object and the person of a task are not known in advance, so the abstraction is over "a task".
The true reward: 1 in ``done``, 0 elsewhere (gamma 0.95).

**From the robot to the abstraction** (:func:`abstract_state`, :func:`abstract_action`): the
robot's region is the nearest region mean; the stage is ``carry`` when it holds an open task's
object; ``done`` when the interval since the last decision delivered a task. A MOVE_TO r is
``go_r``; a PICK_UP or DELIVER at r is ``pick_up`` / ``deliver`` when the robot is already in r,
else ``go_r`` (the command drives there first).

**The shaped reward** (:class:`StateReward`): a trained file's ``reward_mean`` per abstract state,
times ``scale``, earned at each decision for the abstract state the robot is in then (the reward of
the interval that led there); the policy node reads it from ``shaped_reward.file`` and
``shaped_reward.scale``.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ..mdp import MDP, MDPError, read_yaml

REACH_M = 5.0
DONE = "done"


def region_graph_distances(office) -> np.ndarray:
    """(R, R) shortest path lengths between region means: an edge within a room (straight), and
    between rooms a door joins (through the door's centre)."""
    regs = office.regions
    R = len(regs)
    D = np.full((R, R), np.inf)
    np.fill_diagonal(D, 0.0)
    for i, a in enumerate(regs):
        for j, b in enumerate(regs):
            if i == j:
                continue
            if a.room == b.room:
                D[i, j] = float(np.linalg.norm(a.mean - b.mean))
            for d in office.doors:
                if set(d.rooms) == {a.room, b.room} and a.room != b.room:
                    c = d.centre
                    D[i, j] = min(D[i, j], float(np.linalg.norm(a.mean - c) +
                                                 np.linalg.norm(c - b.mean)))  # fmt: skip
    for k in range(R):  # Floyd-Warshall
        D = np.minimum(D, D[:, k : k + 1] + D[k : k + 1, :])
    return D


def delivery_mdp(office, gamma: float = 0.95, reach_m: float = REACH_M) -> MDP:
    names = [r.name for r in office.regions]
    R = len(names)
    states = tuple([f"{n}/seek" for n in names] + [f"{n}/carry" for n in names] + [DONE])
    actions = tuple([f"go_{n}" for n in names] + ["pick_up", "deliver"])
    S, A = len(states), len(actions)
    D = region_graph_distances(office)
    p_obj = np.mean([e.prior for e in office.objects], axis=0)
    p_person = np.mean([e.prior for e in office.people], axis=0)
    P = np.zeros((A, S, S))
    P[:, np.arange(S), np.arange(S)] = 1.0
    for stage in (0, 1):
        for a in range(R):
            s = stage * R + a
            for r in range(R):
                if r == a or not np.isfinite(D[a, r]):
                    continue
                p = 1.0 / (1.0 + D[a, r] / reach_m)
                P[r, s, s], P[r, s, stage * R + r] = 1.0 - p, p
            if stage == 0:
                P[R, s, s], P[R, s, R + a] = 1.0 - p_obj[a], p_obj[a]
            else:
                P[R + 1, s, s], P[R + 1, s, S - 1] = 1.0 - p_person[a], p_person[a]
    reward = np.zeros(S)
    reward[S - 1] = 1.0
    feats = {s: {"carry": int(s.endswith("/carry")), "done": int(s == DONE)} for s in states}
    return MDP(states, actions, P, gamma, feats, reward)


def nearest_region(xy, region_names, region_means) -> str:
    d = np.linalg.norm(np.asarray(region_means) - np.asarray(xy)[None, :2], axis=1)
    return region_names[int(np.argmin(d))]


def abstract_state(state, delivered: bool = False) -> str:
    """The abstract state of a :class:`errand.policy.core.PolicyState`."""
    if delivered:
        return DONE
    region = nearest_region(state.robot_xy, state.region_names, state.region_means)
    open_objects = {t.object_id for t in state.tasks}
    stage = "carry" if any(h in open_objects for h in state.held) else "seek"
    return f"{region}/{stage}"


def abstract_action(state, action) -> str:
    from ..policy.core import DELIVER, PICK_UP

    here = nearest_region(state.robot_xy, state.region_names, state.region_means)
    if action.type in (PICK_UP, DELIVER) and action.region == here:
        return "pick_up" if action.type == PICK_UP else "deliver"
    return f"go_{action.region}"


@dataclass(frozen=True)
class StateReward:
    """scale * reward[abstract state], from a trained rewards file."""

    values: dict
    scale: float = 1.0
    source: str = ""

    def missing_regions(self, region_names) -> list[str]:
        """The office's regions this reward has no state for (a file trained for another office:
        they earn 0)."""
        return [n for n in region_names if f"{n}/seek" not in self.values]

    def __call__(self, state, delivered: bool) -> float:
        return self.scale * float(self.values.get(abstract_state(state, delivered), 0.0))

    @classmethod
    def load(cls, path: str | Path, scale: float = 1.0) -> StateReward:
        """The ``states`` and ``reward_mean`` of a trainer's output (any one node key)."""
        path = Path(path)
        data = read_yaml(path)
        if not isinstance(data, dict) or len(data) != 1:
            raise MDPError(f"{path}: expected one node key with ros__parameters")
        node = next(iter(data))
        params = (
            (data[node] or {}).get("ros__parameters") if isinstance(data[node], dict) else None
        )
        if not isinstance(params, dict):
            raise MDPError(f"{path}: {node}.ros__parameters: missing")
        states, mean = params.get("states"), params.get("reward_mean")
        if not isinstance(states, list) or not isinstance(mean, list) or len(states) != len(mean):
            raise MDPError(f"{path}: {node}.ros__parameters: states and reward_mean must be lists "
                           "of one length")  # fmt: skip
        vals = np.asarray(mean, dtype=float)
        if not np.all(np.isfinite(vals)):
            raise MDPError(f"{path}: {node}.ros__parameters.reward_mean: not finite")
        if not np.isfinite(scale):
            raise MDPError(f"shaped_reward.scale={scale} is not finite")
        return cls(dict(zip(map(str, states), vals.tolist())), float(scale), str(path))
