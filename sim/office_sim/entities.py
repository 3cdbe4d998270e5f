"""People and objects: where they are, how people move (thesis 7.2.2), and what the sensors see.

People dwell in their region by Metropolis-Hastings Brownian steps against its Gaussian
(:mod:`office_sim.motion`) and, every ``transition_period_s``, follow their region Markov chain;
after a change the region label changes at once and the body walks to a point drawn from the new
region, along the planner's path. Objects move only with the robot that holds them, or with the
person they were delivered to.
"""

from __future__ import annotations

import numpy as np
import pymunk

from . import motion
from .config import SimConfig
from .grid import Grid, WavefrontPlanner
from .office import OBJECT, PERSON, Office
from .robot import CAT_ENTITY
from .scenario import Scenario


class Entities:
    """Every person and object of ``office`` as kinematic discs in ``space`` (seen by the sensors,
    colliding with nothing), placed by ``scenario`` (initial regions) or their priors."""

    def __init__(
        self,
        office: Office,
        scenario: Scenario,
        space: pymunk.Space,
        planner: WavefrontPlanner,
        body_grid: Grid,
        config: SimConfig,
        rng_init: np.random.Generator,
        rng_motion: np.random.Generator,
    ):
        self.office, self.config, self.planner = office, config, planner
        self.regions = office.regions
        self.free = body_grid.is_free  # where a person's centre may be
        self.rng = rng_motion
        self.people = [e for e in office.entities if e.kind == PERSON]
        self.objects = [e for e in office.entities if e.kind == OBJECT]
        self.person_ids = [p.id for p in self.people]
        self.object_ids = [o.id for o in self.objects]
        self._means = np.array([r.mean for r in self.regions])
        self._cov_inv = np.array([np.linalg.inv(r.covariance) for r in self.regions])
        n_r = len(self.regions)

        def initial_region(e):
            if e.id in scenario.initial_regions:
                return office.region_index[scenario.initial_regions[e.id]]
            return int(rng_init.choice(n_r, p=e.prior))

        def place(ri):
            r = self.regions[ri]
            return motion.sample_region_gaussian(r.mean, r.covariance, self.free, rng_init)

        #: The region label: where the person is (the Markov state once they have arrived).
        self.person_region = np.array([initial_region(p) for p in self.people], dtype=int)
        #: The Markov state: the region the person is in or walking to.
        self.person_dest = self.person_region.copy()
        self.person_pos = np.array([place(r) for r in self.person_region]).reshape(-1, 2)
        self.person_goal = self.person_pos.copy()
        self.person_path: list[np.ndarray | None] = [None] * len(self.people)
        self.object_region = np.array([initial_region(o) for o in self.objects], dtype=int)
        self.object_pos = np.array([place(r) for r in self.object_region]).reshape(-1, 2)
        self.object_held = np.zeros(len(self.objects), dtype=bool)
        self.object_delivered = np.zeros(len(self.objects), dtype=bool)
        self.object_owner = np.full(len(self.objects), -1)  # person index after delivery
        self._bodies = []
        for e, pos in zip(self.people + self.objects, self._positions()):
            b = pymunk.Body(body_type=pymunk.Body.KINEMATIC)
            b.position = (float(pos[0]), float(pos[1]))
            s = pymunk.Circle(b, e.radius_m)
            s.filter = pymunk.ShapeFilter(categories=CAT_ENTITY, mask=0)
            space.add(b, s)
            self._bodies.append(b)
        self.transition = (
            np.array([p.transition for p in self.people])
            if self.people
            else np.zeros((0, n_r, n_r))
        )
        self._period_steps = np.array(
            [config.steps(p.transition_period_s) for p in self.people], dtype=int
        )
        self._motion_steps = config.steps(config.motion_dt)

    def _positions(self) -> list[np.ndarray]:
        return list(self.person_pos) + list(self.object_pos)

    def sync_bodies(self) -> None:
        for body, pos in zip(self._bodies, self._positions()):
            body.position = (float(pos[0]), float(pos[1]))

    # ------------------------------------------------------------------ motion
    def step(self, step_count: int, robot_xy: np.ndarray) -> None:
        """After physics step ``step_count``: region transitions due, people's motion every
        ``motion_dt``, and carried or delivered objects follow their carrier."""
        if len(self.people):
            due = (step_count % self._period_steps) == 0
            if due.any():
                self._region_steps(np.flatnonzero(due))
            if step_count % self._motion_steps == 0:
                self._move_people(self._motion_steps * self.config.physics_dt)
        self.object_pos[self.object_held] = robot_xy
        for i in np.flatnonzero(self.object_delivered):
            self.object_pos[i] = self.person_pos[self.object_owner[i]]
            self.object_region[i] = self.person_region[self.object_owner[i]]
        self.sync_bodies()

    def _region_steps(self, idx: np.ndarray) -> None:
        """Region Markov steps of people ``idx`` (from the region they are in or walking to); a
        new region gives a goal and a path there, and the label follows on arrival."""
        nxt = motion.markov_step(self.person_dest[idx], self.transition[idx], self.rng)
        for i, r in zip(idx, nxt):
            if r != self.person_dest[i]:
                self.person_dest[i] = r
                reg = self.regions[r]
                self.person_goal[i] = motion.sample_region_gaussian(
                    reg.mean, reg.covariance, self.free, self.rng
                )
                self.person_path[i] = self.planner.path(self.person_pos[i], reg.mean, key=r)

    def _move_people(self, dt: float) -> None:
        walking = np.array([p is not None for p in self.person_path])
        dwell = np.flatnonzero(~walking)
        if len(dwell):
            r = self.person_region[dwell]
            self.person_pos[dwell], _ = motion.mh_step(
                self.person_pos[dwell],
                self._means[r],
                self._cov_inv[r],
                self.config.person_step_std_m * np.sqrt(dt / 0.1),
                self.free,
                self.rng,
            )
        for i in np.flatnonzero(walking):
            self._walk(i, self.config.walk_speed_mps * dt)

    def _walk(self, i: int, budget: float) -> None:
        """Walk person i ``budget`` metres along the planner's path to the region mean, then
        straight to the drawn goal (both lie in the same room)."""
        path, pos = self.person_path[i], self.person_pos[i]
        while budget > 0 and path is not None:
            target = path[0] if len(path) else self.person_goal[i]
            d = float(np.hypot(*(target - pos)))
            if d <= budget:
                pos = target.copy()
                budget -= d
                path = path[1:] if len(path) else None
            else:
                pos = pos + (target - pos) * (budget / d)
                budget = 0.0
        self.person_pos[i] = pos
        self.person_path[i] = path
        if path is None:
            self.person_region[i] = self.person_dest[i]  # arrived: the label changes now

    # ------------------------------------------------------------------ manipulation
    def pick_up(self, i: int) -> None:
        self.object_held[i] = True

    def put_down(self, i: int, xy: np.ndarray, region: int) -> None:
        """Object i leaves the robot's hands: at rest at ``xy``, in region index ``region``."""
        self.object_held[i] = False
        self.object_pos[i] = xy
        self.object_region[i] = region
        self.sync_bodies()

    def hand_over(self, i: int, person: int) -> None:
        self.object_held[i] = False
        self.object_delivered[i] = True
        self.object_owner[i] = person

    def give_back(self, i: int) -> int:
        """Object i, handed over, is left back in the office by its person: at rest in a region
        drawn from its prior (where such objects are kept), at a point drawn from that region's
        Gaussian. Returns the region's index."""
        ri = int(self.rng.choice(len(self.regions), p=self.objects[i].prior))
        r = self.regions[ri]
        xy = motion.sample_region_gaussian(r.mean, r.covariance, self.free, self.rng)
        self.object_delivered[i], self.object_owner[i] = False, -1
        self.put_down(i, xy, ri)
        return ri

    def place(self, entity_id: str, xy, region: str | None = None) -> None:
        """Move a person or an object to ``xy`` (and into ``region``, if given), at rest."""
        xy = np.asarray(xy, dtype=float)
        ri = None if region is None else self.office.region_index[region]
        if entity_id in self.person_ids:
            i = self.person_ids.index(entity_id)
            self.person_pos[i] = xy
            self.person_goal[i] = xy
            self.person_path[i] = None
            if ri is not None:
                self.person_region[i] = self.person_dest[i] = ri
        else:
            i = self.object_ids.index(entity_id)
            self.object_pos[i] = xy
            if ri is not None:
                self.object_region[i] = ri
        self.sync_bodies()

    # ------------------------------------------------------------------ what sensors see
    def visible_bodies(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Centres (N, 2), radii (N,) and labels (N,) of what the sensors can see (held and
        delivered objects are with the robot or the person)."""
        vis = ~(self.object_held | self.object_delivered)
        shown = self.people + [o for o, v in zip(self.objects, vis) if v]
        centres = np.vstack([self.person_pos.reshape(-1, 2), self.object_pos[vis].reshape(-1, 2)])
        radii = np.array([e.radius_m for e in shown])
        labels = np.array([e.label for e in shown], dtype=int)
        return centres, radii, labels
