"""The simulated office: the facade that composes the parts of the simulator.

Description
-----------
``World(office, scenario, config)`` builds the maps and the planner (:mod:`office_sim.grid`), a
pymunk space with the office walls as static segments, the robot (:mod:`office_sim.robot`), the
people and objects (:mod:`office_sim.entities`) and the command runner
(:mod:`office_sim.commands`). ``world.step()`` advances ``config.physics_dt`` seconds
(``config.substeps`` pymunk sub-steps), ``world.step(dt)`` a multiple of it, and both return the
:class:`Event` s that happened; sensors are read on demand (``laser_scan()``, ``depth_scan()``,
:mod:`office_sim.sensors`). Time is ``step_count * physics_dt``, never the wall clock; all
randomness comes from the scenario seed.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pymunk

from .commands import Command, CommandRunner, Event
from .config import SimConfig
from .entities import Entities
from .grid import WavefrontPlanner, clearance, inflate, rasterise
from .office import OBJECT, PERSON, Office
from .robot import CAT_WALL, Robot
from .scenario import Scenario
from .sensors import scan

__all__ = ["EntityTruth", "World"]


@dataclass(frozen=True)
class EntityTruth:
    """Where an entity really is (ground truth, for evaluation only)."""

    id: str
    kind: int
    x: float
    y: float
    region: str
    held: bool
    delivered: bool
    #: A person walking between regions (``region`` is still the one they left: the label
    #: changes on arrival).
    walking: bool = False


class World:
    """The office simulator. See the module docstring.

    Parameters
    ----------
    office : the office, already restricted to the scenario's entities (``apply_scenario``).
    scenario : supplies the seed and the initial regions (its tasks are the task queue's).
    config : physical and sensing parameters.
    """

    def __init__(self, office: Office, scenario: Scenario, config: SimConfig = SimConfig()):
        self.office = office
        self.config = config
        seeds = np.random.SeedSequence(scenario.seed).spawn(3)
        rng_motion, self._rng_sensor, rng_init = (np.random.default_rng(s) for s in seeds)
        self.step_count = 0

        # Grids: the map for /map, and an inflated planning grid.
        self.map_grid = rasterise(office.walls, config.map_resolution_m, margin=0.2)
        raw = rasterise(office.walls, config.plan_resolution_m, margin=0.2)
        self.plan_grid = inflate(raw, config.robot_radius_m + 0.1)
        self.planner = WavefrontPlanner(self.plan_grid, clearance(raw))
        self.regions = office.regions
        self.region_names = [r.name for r in office.regions]
        for r in self.regions:
            if not self.plan_grid.is_free(r.mean[None])[0]:
                raise ValueError(
                    f"{office.source}: regions.{r.name}.mean: too close to a wall for "
                    f"the robot (radius {config.robot_radius_m} m)"
                )

        self.space = pymunk.Space()
        self.space.gravity = (0.0, 0.0)
        for x0, y0, x1, y1 in office.walls:
            seg = pymunk.Segment(self.space.static_body, (x0, y0), (x1, y1), 0.02)
            seg.filter = pymunk.ShapeFilter(categories=CAT_WALL)
            seg.friction = 0.0
            self.space.add(seg)
        self.robot = Robot(self.space, office.robot_start, config)
        self.entities = Entities(
            office, scenario, self.space, self.planner, inflate(raw, 0.15), config,
            rng_init, rng_motion,
        )  # fmt: skip
        self.commands = CommandRunner(
            office,
            config,
            self.planner,
            self.robot,
            self.entities,
            clock=lambda: self.t,
            look=lambda: (self.camera_pose(), *self.depth_scan()),
        )
        self.trajectory_length_m = 0.0

    # ------------------------------------------------------------------ state
    @property
    def t(self) -> float:
        """Sim time, seconds."""
        return self.step_count * self.config.physics_dt

    @property
    def people(self):
        return self.entities.people

    @property
    def objects(self):
        return self.entities.objects

    @property
    def held(self) -> list[str]:
        """Ids of the objects the robot holds."""
        return self.commands.held

    def robot_state(self):
        """What the robot holds and does (:class:`office_sim.commands.RobotState`)."""
        return self.commands.state()

    def robot_pose(self) -> np.ndarray:
        return self.robot.pose()

    def robot_twist(self) -> tuple[float, float]:
        """Forward speed (m/s) and yaw rate (rad/s) in the base frame."""
        return self.robot.twist()

    def set_robot_pose(self, pose) -> None:
        """Teleport the robot to (x, y, theta), at rest (scenario set-up and tests)."""
        self.robot.set_pose(pose)

    def place_entity(self, entity_id: str, xy, region: str | None = None) -> None:
        """Move a person or an object to ``xy`` (and into ``region``, if given), at rest."""
        self.entities.place(entity_id, xy, region)

    def entity_ids(self) -> list[str]:
        return self.entities.person_ids + self.entities.object_ids

    def ground_truth(self) -> list[EntityTruth]:
        e, names = self.entities, self.region_names
        people = [
            EntityTruth(
                p.id,
                PERSON,
                *e.person_pos[i],
                names[e.person_region[i]],
                False,
                False,
                e.person_path[i] is not None,
            )
            for i, p in enumerate(e.people)
        ]
        objects = [
            EntityTruth(
                o.id,
                OBJECT,
                *e.object_pos[i],
                names[e.object_region[i]],
                bool(e.object_held[i]),
                bool(e.object_delivered[i]),
            )
            for i, o in enumerate(e.objects)
        ]
        return people + objects

    def region_graph(self) -> list[tuple[int, int, float]]:
        """Edges (a, b, path length m) between regions in the same room or in rooms joined by a
        door."""
        linked = {frozenset(d.rooms) for d in self.office.doors}
        edges = []
        for a, ra in enumerate(self.regions):
            for b in range(a + 1, len(self.regions)):
                rb = self.regions[b]
                if ra.room == rb.room or frozenset((ra.room, rb.room)) in linked:
                    d = self.planner.distance(ra.mean, rb.mean, key=b)
                    if np.isfinite(d):
                        edges.append((a, b, d))
        return edges

    def busy(self) -> bool:
        return self.commands.current is not None

    # ------------------------------------------------------------------ sensors
    def laser_pose(self) -> np.ndarray:
        return self.robot_pose()

    def camera_pose(self) -> np.ndarray:
        x, y, th = self.robot_pose()
        d = self.config.camera_offset_m
        return np.array([x + d * np.cos(th), y + d * np.sin(th), th])

    def laser_scan(self) -> tuple[np.ndarray, np.ndarray]:
        """Ranges (B,) in the laser frame's CCW beam order, inf = no return; labels (B,)."""
        return self._scan(self.config.laser, self.laser_pose())

    def depth_scan(self) -> tuple[np.ndarray, np.ndarray]:
        """The depth camera as a labelled scan: ranges (B,), entity label per beam (0 = wall)."""
        return self._scan(self.config.depth, self.camera_pose())

    def _scan(self, sensor, pose):
        c, r, lab = self.entities.visible_bodies()
        return scan(sensor, pose, self.office.walls, c, r, lab, self._rng_sensor)

    # ------------------------------------------------------------------ commands and stepping
    def command(self, cmd: Command) -> list[Event]:
        """Start ``cmd`` (preempting the running one). Returns the events it causes at once."""
        return self.commands.command(cmd)

    def cancel(self, command_id: int) -> list[Event]:
        """Withdraw the running command ``command_id`` (see CommandRunner.cancel)."""
        return self.commands.cancel(command_id)

    def step(self, dt: float | None = None) -> list[Event]:
        """Advance one physics step, or ``dt`` seconds (a whole number of physics steps).
        Returns the events that happened."""
        if dt is not None:
            n = dt / self.config.physics_dt
            if abs(n - round(n)) > 1e-6 or round(n) < 1:
                raise ValueError(
                    f"dt={dt} is not a whole number of physics_dt={self.config.physics_dt} steps"
                )
            return [e for _ in range(int(round(n))) for e in self.step()]
        c = self.config
        events = self.commands.tick()
        self.robot.drive(*self.commands.drive())
        before = self.robot.body.position
        for _ in range(c.substeps):
            self.space.step(c.physics_dt / c.substeps)
        self.trajectory_length_m += (self.robot.body.position - before).length
        self.step_count += 1
        self.entities.step(self.step_count, self.robot_pose()[:2])
        return events

    def run(self, duration_s: float) -> list[Event]:
        """Step for ``duration_s`` sim seconds; all events."""
        return [e for _ in range(self.config.steps(duration_s)) for e in self.step()]
