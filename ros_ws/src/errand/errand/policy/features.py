"""Belief features of a task-level action (thesis 7.5), for a Q function linear in them.

Everything an office contributes is precomputed once, in :class:`OfficeGeometry`, from what the
``/office`` message carries (region means and covariances, walls, the region graph with the
planner's path lengths):

- ``path``: all-pairs path distances between region means (shortest paths over the region graph,
  whose edges are the simulator's planner distances);
- ``visibility[r, q]``: the fraction of region q's Gaussian mass that a robot standing at region
  r's mean can see, turning on the spot: samples of q within the depth camera's range with no
  wall between (raycasting against the walls);
- ``route_visibility[s, r, q]``: the most of region q's mass seen from any region on the shortest
  path s -> r (both ends included): what a robot going from s to r would see of q on the way.

The features of an action a = (type, region r, task) in a state s are office-independent in form
(distances in units of 10 m, priorities in units of 10), so weights learned in one office apply in
another; see FEATURES and docs/policy.md.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .core import DELIVER, MOVE_TO, PICK_UP, Action, PolicyState, needed_entity

#: The raw features phi(s, a), in order (docs/policy.md explains each).
RAW_FEATURES = (
    "bias",
    "move",
    "pick_up",
    "deliver",
    "p_entity",
    "p_entity_act",
    "distance",
    "p_over_distance",
    "priority",
    "priority_p_over_distance",
    "holding",
    "info_entity",
    "info_tasks",
    "others_waiting",
    # what lets a linear Q tell a good search from a bad one (docs/policy.md)
    "expected_distance",
    "entropy",
    "pair_distance",
    "fail_cost",
    "info_route",
    # what exact ordering on the beliefs says of the action's task (docs/policy.md)
    "route_regret",
    "route_first",
)
#: The ``centred`` Q form (decision 75): Q(s, a) = v . mean_C phi(s, .) + u . (phi(s, a) -
#: mean_C phi(s, .)) over the decision's candidates C. The mean part is the same for every
#: candidate (it can only predict the state's value); the centred part sums to zero over C (it
#: can only rank). ``adv_bias`` would always be 0 and is left out.
MEAN_FEATURES = tuple(f"mean_{f}" for f in RAW_FEATURES)
ADV_FEATURES = tuple(f"adv_{f}" for f in RAW_FEATURES if f != "bias")
FEATURES = RAW_FEATURES + MEAN_FEATURES + ADV_FEATURES
#: How Q reads the features: ``raw``, w . phi, or
#: ``centred`` (the mean and centred parts; the raw slots are 0).
Q_FORMS = ("raw", "centred")
#: The first 14 features, those of the thesis' Q (7.5) and the shipped weights; a weights file
#: may name a subset of FEATURES (those it leaves out weigh 0).
BASIC_FEATURES = RAW_FEATURES[:14]
DIST_UNIT_M = 10.0
PRIORITY_UNIT = 10.0


def _segments_cross(p0, p1, walls) -> np.ndarray:
    """(N,) True where segment p0[i]-p1[i] properly crosses any wall (W, 4)."""
    if len(walls) == 0:
        return np.zeros(len(p0), dtype=bool)
    a, b = p0[:, None, :], p1[:, None, :]
    c, d = walls[None, :, :2], walls[None, :, 2:]

    def cross(u, v):
        return u[..., 0] * v[..., 1] - u[..., 1] * v[..., 0]

    r, s = b - a, d - c
    den = cross(r, s)
    with np.errstate(divide="ignore", invalid="ignore"):
        t = cross(c - a, s) / den
        u = cross(c - a, r) / den
    hit = (np.abs(den) > 1e-12) & (t > 1e-9) & (t < 1 - 1e-9) & (u >= 0) & (u <= 1)
    return hit.any(axis=1)


@dataclass(frozen=True)
class OfficeGeometry:
    """Per-office tables for the features (see the module docstring)."""

    names: tuple[str, ...]
    means: np.ndarray  # (R, 2)
    path: np.ndarray  # (R, R) m
    visibility: np.ndarray  # (R, R) in [0, 1]
    walls: np.ndarray  # (W, 4)
    route_visibility: np.ndarray | None = None  # (R, R, R) in [0, 1]; built by build()

    @classmethod
    def build(
        cls,
        regions,
        walls,
        edges,
        *,
        camera_range_m: float,
        samples: int = 200,
        seed: int = 0,
    ) -> "OfficeGeometry":
        """``regions`` [(name, mean (2,), covariance (2, 2))], ``walls`` [(x0, y0, x1, y1)],
        ``edges`` [(a, b, path length m)] (the region graph), ``camera_range_m`` the depth
        camera's range (the simulator's: /office carries it). Deterministic for a seed."""
        from scipy.sparse import csr_matrix
        from scipy.sparse.csgraph import shortest_path

        if not camera_range_m > 0:  # an OfficeMap that lacks it (an older bag's) says 0
            raise ValueError(f"camera_range_m must be > 0, got {camera_range_m}")

        names = tuple(r[0] for r in regions)
        means = np.array([r[1] for r in regions], dtype=float).reshape(-1, 2)
        covs = np.array([r[2] for r in regions], dtype=float).reshape(-1, 2, 2)
        walls = np.array(walls, dtype=float).reshape(-1, 4)
        n = len(names)
        if edges:
            a, b, w = (np.array(x) for x in zip(*edges))
            graph = csr_matrix((w, (a.astype(int), b.astype(int))), shape=(n, n))
            path, pred = shortest_path(graph, directed=False, return_predecessors=True)
        else:
            path = np.where(np.eye(n, dtype=bool), 0.0, np.inf)
            pred = np.full((n, n), -9999)
        rng = np.random.default_rng(seed)
        vis = np.zeros((n, n))
        for q in range(n):
            pts = rng.multivariate_normal(means[q], covs[q], size=samples)
            for r in range(n):
                src = np.broadcast_to(means[r], pts.shape)
                near = np.hypot(*(pts - means[r]).T) <= camera_range_m
                vis[r, q] = float((near & ~_segments_cross(src, pts, walls)).mean())
        return cls(names, means, path, vis, walls, _route_visibility(vis, pred))

    def distance_from(self, xy) -> np.ndarray:
        """(R,) path distance from the point ``xy`` to every region mean: through the region
        means in sight of ``xy`` (the straight line crosses no wall), the nearest such route;
        the nearest mean, whatever the walls, when none is in sight."""
        xy = np.asarray(xy, dtype=float).reshape(2)
        direct = np.hypot(*(self.means - xy).T)
        sight = ~_segments_cross(np.broadcast_to(xy, self.means.shape), self.means, self.walls)
        via = np.flatnonzero(sight) if sight.any() else np.array([int(np.argmin(direct))])
        return (direct[via, None] + self.path[via]).min(axis=0)


def _route_visibility(vis: np.ndarray, pred: np.ndarray) -> np.ndarray:
    """(R, R, R): out[s, r, q] = max of vis[k, q] over the regions k on the shortest path from s
    to r (``pred``, scipy's predecessors; an unreachable r: r alone)."""
    n = len(vis)
    out = np.zeros((n, n, n))
    for s in range(n):
        for r in range(n):
            best, k = vis[r].copy(), r
            while k != s and pred[s, k] >= 0:
                k = int(pred[s, k])
                np.maximum(best, vis[k], out=best)
            out[s, r] = best
    return out


def _entropy(p: np.ndarray) -> float:
    """Shannon entropy of p over its R regions / log R: 0 certain, 1 uniform."""
    if len(p) < 2:
        return 0.0
    q = p[p > 0]
    q = q / q.sum() if q.sum() > 0 else q
    return float(-(q * np.log(q)).sum() / np.log(len(p))) if len(q) else 0.0


def _capped(d_m: np.ndarray) -> np.ndarray:
    """Distances in units of DIST_UNIT_M, at most 10 units (unreachable ones, inf, too)."""
    return np.where(np.isfinite(d_m), np.minimum(d_m / DIST_UNIT_M, 10.0), 10.0)


@dataclass(frozen=True)
class StateContext:
    """What :func:`features` computes from the state alone, once for all of a decision's
    candidates: the robot's distances to every region and, per region, the mean belief mass of
    the tasks' needed entities in its view (``info_t``)."""

    dist: np.ndarray  # (R,)
    info_t: np.ndarray  # (R,)
    regret: dict  # task id -> route_regret (tasks not in it: 0)


def state_context(state: PolicyState, geo: OfficeGeometry) -> StateContext:
    dist = geo.distance_from(state.robot_xy)
    needs = [needed_entity(t, state.held) for t in state.tasks]
    seen = [np.asarray(state.beliefs[e], dtype=float) for e in needs if e in state.beliefs]
    info = (geo.visibility @ np.array(seen).T).mean(axis=1) if seen else np.zeros(len(geo.names))
    return StateContext(dist, info, route_regrets(state, geo, dist))


def route_regrets(state: PolicyState, geo: OfficeGeometry, dist: np.ndarray) -> dict:
    """Task id -> how much longer (units of DIST_UNIT_M, at most 10) the shortest route that
    serves that task first is than the shortest route, with every entity in its most likely
    region: path distances over the region graph, one object carried at a time
    (:func:`errand.policy.routes.best_order`), for the tasks not yet picked up. Empty while the
    robot holds an object (its task is the only one it can serve) or with under two tasks; a task
    whose object or person has no belief is left out of the route."""
    from .routes import best_order

    if state.held:
        return {}
    tasks = [t for t in state.tasks if not t.picked_up
             and t.object_id in state.beliefs and t.person_id in state.beliefs]  # fmt: skip
    if len(tasks) < 2:
        return {}
    big = 1e4  # m: an unreachable leg
    path = np.where(np.isfinite(geo.path), geo.path, big)
    d = np.where(np.isfinite(dist), dist, big)
    p = np.array([int(np.argmax(state.beliefs[t.object_id])) for t in tasks])
    q = np.array([int(np.argmax(state.beliefs[t.person_id])) for t in tasks])
    carry = path[p, q]
    total, _ = best_order(d[p] + carry, path[q][:, p] + carry[None, :])
    regret = np.minimum((total - total.min()) / DIST_UNIT_M, 10.0)
    return {t.id: float(r) for t, r in zip(tasks, regret)}


def features(state: PolicyState, action: Action, geo: OfficeGeometry,
             ctx: StateContext | None = None) -> np.ndarray:  # fmt: skip
    """The raw phi(s, a), ordered as RAW_FEATURES. ``ctx`` (:func:`state_context`) is computed
    if not given: pass it when scoring many actions of one state."""
    if ctx is None:
        ctx = state_context(state, geo)
    dist = ctx.dist
    ri = geo.names.index(action.region)
    task = next((t for t in state.tasks if t.id == action.task_id), None)
    entity = needed_entity(task, state.held) if task is not None else ""
    p_e = np.asarray(state.beliefs.get(entity, np.zeros(len(geo.names))), dtype=float)
    p = float(p_e[ri])
    d = float(dist[ri]) / DIST_UNIT_M if np.isfinite(dist[ri]) else 10.0
    prio = (task.priority if task is not None else 0.0) / PRIORITY_UNIT
    act = action.type in (PICK_UP, DELIVER)
    info_e = float(geo.visibility[ri] @ p_e)
    info_t = float(ctx.info_t[ri])
    pod = p / (1.0 + d)
    # the search features: expected distance, entropy, pairs, failure cost, information
    dist_u = _capped(np.asarray(dist, dtype=float))
    mass = p_e.sum()
    exp_d = float(p_e @ dist_u / mass) if mass > 0 else 10.0
    pair = 0.0
    if task is not None and task.object_id not in state.held and task.person_id in state.beliefs:
        p_person = np.asarray(state.beliefs[task.person_id], dtype=float)
        if p_person.sum() > 0:
            pair = float(p_person @ _capped(geo.path[ri]) / p_person.sum())
    fail = float(act) * (1.0 - p) * (1.0 + d)
    if geo.route_visibility is not None:
        here = int(np.argmin(dist)) if np.isfinite(dist).any() else ri
        route = float(geo.route_visibility[here, ri] @ p_e)
    else:
        route = info_e
    return np.array(
        [
            1.0,
            float(action.type == MOVE_TO),
            float(action.type == PICK_UP),
            float(action.type == DELIVER),
            p,
            p * act,
            d,
            pod,
            prio,
            prio * pod,
            float(task is not None and task.object_id in state.held),
            info_e,
            info_t,
            (len(state.tasks) - 1) / 10.0,
            exp_d,
            _entropy(p_e),
            pair,
            fail,
            route,
            ctx.regret.get(action.task_id, 0.0),
            float(action.task_id in ctx.regret and ctx.regret[action.task_id] < 1e-9),
        ]
    )


def candidate_features(
    state: PolicyState, actions, geo: OfficeGeometry, q_form: str = "raw"
) -> np.ndarray:
    """(len(actions), len(FEATURES)): phi of every candidate of one decision, in ``q_form``:
    ``raw``, the raw features (the other slots 0); ``centred``, their mean over ``actions`` and
    each candidate's difference from it (the raw slots 0)."""
    if q_form not in Q_FORMS:
        raise ValueError(f"q_form={q_form!r}: expected one of {Q_FORMS}")
    ctx = state_context(state, geo)
    raw = np.array([features(state, a, geo, ctx=ctx) for a in actions], dtype=float)
    raw = raw.reshape(len(actions), len(RAW_FEATURES))
    out = np.zeros((len(actions), len(FEATURES)))
    n = len(RAW_FEATURES)
    if q_form == "raw":
        out[:, :n] = raw
        return out
    mean = raw.mean(axis=0) if len(actions) else np.zeros(n)
    out[:, n : 2 * n] = mean
    out[:, 2 * n :] = (raw - mean)[:, 1:]  # bias is always 1: its centred part is 0
    return out


def to_centred(weights) -> np.ndarray:
    """Raw-form weights (a vector over FEATURES whose mean and centred slots are 0) as
    centred-form weights with the same Q for every candidate: w . phi = w . mean + w . (phi -
    mean), so both parts take w."""
    w = np.asarray(weights, dtype=float)
    n = len(RAW_FEATURES)
    if w.shape != (len(FEATURES),) or np.any(w[n:]):
        raise ValueError("to_centred takes raw-form weights (mean_* and adv_* all 0)")
    out = np.zeros(len(FEATURES))
    out[n : 2 * n] = w[:n]
    out[2 * n :] = w[1:n]
    return out
