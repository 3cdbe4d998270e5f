"""The simulated office: a differential-drive robot, people and objects, sensors and commands.

Description
-----------
``World(office, scenario, config)`` builds a pymunk space with the office walls as static segments,
the robot as a dynamic disc driven through a kinematic control body (top-down friction by a pivot
and a gear joint, as in pymunk's tank example), and people and objects as kinematic discs that the
laser and the depth camera see. ``world.step()`` advances ``config.physics_dt`` seconds
(``config.substeps`` pymunk sub-steps), ``world.step(dt)`` a multiple of it, and both return the
:class:`Event` s that happened; sensors are read on demand (``laser_scan()``, ``depth_scan()``).
Time is ``step_count * physics_dt``, never the wall clock; all randomness comes from the scenario
seed.

Commands (thesis 7.5)
---------------------
- ``MOVE_TO region duration_s``: follow the planner's path towards the region mean; DONE when
within
  ``goal_tolerance_m``, TIMED_OUT when ``duration_s`` elapses first (a normal end: the action is
  "move towards r for t seconds").
- ``PICK_UP object``: after ``manipulation_time_s``, PICKED_UP when the object is within
``reach_m``,
  not held, not delivered and the robot has room, else FAILED with the reason.
- ``DELIVER object person``: after ``manipulation_time_s``, DELIVERED when the robot holds the
object,
  a pending task asks for that object to go to that person, and the person is within ``reach_m``.
- ``STOP``: abandon the current command (it ends FAILED "preempted") and stand still.
A new command preempts the running one. Unknown names give FAILED with the reason at once.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np
import pymunk

from . import motion
from .grid import WavefrontPlanner, clearance, inflate, rasterise
from .office import OBJECT, PERSON, Office
from .scenario import Scenario
from .sensors import ScanConfig, depth_config, laser_config, scan

# Command and event codes, equal to errand_interfaces/RobotCommand and RobotEvent.
STOP, MOVE_TO, PICK_UP, DELIVER = 0, 1, 2, 3
DONE, FAILED, TIMED_OUT, PICKED_UP, DELIVERED, STARTED = 0, 1, 2, 3, 4, 5
COMMAND_NAMES = {STOP: "STOP", MOVE_TO: "MOVE_TO", PICK_UP: "PICK_UP", DELIVER: "DELIVER"}

# Collision categories, in one place (pymunk examples).
CAT_WALL, CAT_ROBOT, CAT_ENTITY = 0b001, 0b010, 0b100


@dataclass(frozen=True)
class SimConfig:
    """Physical and sensing parameters of the simulator. Units in the names; SI throughout."""

    physics_dt: float = 0.01
    substeps: int = 2
    motion_dt: float = 0.1
    robot_radius_m: float = 0.2
    max_speed_mps: float = 0.8
    max_turn_rps: float = 1.5
    goal_tolerance_m: float = 0.3
    lookahead_m: float = 0.6
    reach_m: float = 1.0
    manipulation_time_s: float = 1.0
    carry_capacity: int = 1
    person_step_std_m: float = 0.05
    walk_speed_mps: float = 1.0
    camera_offset_m: float = 0.1
    map_resolution_m: float = 0.05
    plan_resolution_m: float = 0.1
    laser: ScanConfig = laser_config()
    depth: ScanConfig = depth_config()

    def __post_init__(self):
        checks = [
            ("physics_dt", 1e-4 <= self.physics_dt <= 0.1, "[0.0001, 0.1]"),
            ("substeps", 1 <= self.substeps <= 50, "[1, 50]"),
            ("motion_dt", self.physics_dt <= self.motion_dt <= 10.0, "[physics_dt, 10]"),
            ("robot_radius_m", 0.05 <= self.robot_radius_m <= 1.0, "[0.05, 1.0]"),
            ("max_speed_mps", 0.0 < self.max_speed_mps <= 5.0, "(0, 5]"),
            ("reach_m", 0.0 < self.reach_m <= 5.0, "(0, 5]"),
            ("carry_capacity", 1 <= self.carry_capacity <= 10, "[1, 10]"),
            ("manipulation_time_s", 0.0 <= self.manipulation_time_s <= 60.0, "[0, 60]"),
        ]
        for name, ok, rng in checks:
            if not ok:
                raise ValueError(f"{name}={getattr(self, name)} is out of range {rng}")

    def steps(self, period_s: float) -> int:
        """Whole physics steps in ``period_s``."""
        return max(1, int(round(period_s / self.physics_dt)))


@dataclass(frozen=True)
class Command:
    type: int
    command_id: int = 0
    region: str = ""
    duration_s: float = 0.0
    object_id: str = ""
    person_id: str = ""
    task_id: int = 0


@dataclass(frozen=True)
class Event:
    type: int
    t: float
    command_id: int = 0
    command_type: int = STOP
    region: str = ""
    object_id: str = ""
    person_id: str = ""
    task_id: int = 0
    reason: str = ""
    elapsed_s: float = 0.0


@dataclass(frozen=True)
class EntityTruth:
    id: str
    kind: int
    x: float
    y: float
    region: str
    held: bool
    delivered: bool


@dataclass
class _Task:
    task_id: int
    object_id: str
    person_id: str
    priority: float
    delivered: bool = False


class World:
    """The office simulator. See the module docstring.

    Parameters
    ----------
    office : the office, already restricted to the scenario's entities (``apply_scenario``).
    scenario : supplies the seed, the initial regions and the tasks.
    config : physical and sensing parameters.
    """

    def __init__(self, office: Office, scenario: Scenario, config: SimConfig = SimConfig()):
        self.office = office
        self.config = config
        seeds = np.random.SeedSequence(scenario.seed).spawn(3)
        self._rng_motion = np.random.default_rng(seeds[0])
        self._rng_sensor = np.random.default_rng(seeds[1])
        self._rng_init = np.random.default_rng(seeds[2])
        self.step_count = 0

        # Grids: the map for /map, and an inflated planning grid.
        self.map_grid = rasterise(office.walls, config.map_resolution_m, margin=0.2)
        raw = rasterise(office.walls, config.plan_resolution_m, margin=0.2)
        self.plan_grid = inflate(raw, config.robot_radius_m + 0.1)
        self.planner = WavefrontPlanner(self.plan_grid, clearance(raw))
        self._body_grid = inflate(raw, 0.15)  # where a person's centre may be
        self.regions = office.regions
        self.region_names = [r.name for r in office.regions]
        for r in self.regions:
            if not self.plan_grid.is_free(r.mean[None])[0]:
                raise ValueError(
                    f"{office.source}: regions.{r.name}.mean: too close to a wall for "
                    f"the robot (radius {config.robot_radius_m} m)"
                )
        self._means = np.array([r.mean for r in self.regions])
        self._cov_inv = np.array([np.linalg.inv(r.covariance) for r in self.regions])

        # Space and static walls.
        self.space = pymunk.Space()
        self.space.gravity = (0.0, 0.0)
        for x0, y0, x1, y1 in office.walls:
            seg = pymunk.Segment(self.space.static_body, (x0, y0), (x1, y1), 0.02)
            seg.filter = pymunk.ShapeFilter(categories=CAT_WALL)
            seg.friction = 0.0
            self.space.add(seg)
        self._build_robot(office.robot_start)

        # Entities.
        self.people = [e for e in office.entities if e.kind == PERSON]
        self.objects = [e for e in office.entities if e.kind == OBJECT]
        self._init_entities(scenario)
        self._transition = (
            np.array([p.transition for p in self.people])
            if self.people
            else np.zeros((0, len(self.regions), len(self.regions)))
        )
        self._period_steps = np.array(
            [config.steps(p.transition_period_s) for p in self.people], dtype=int
        )
        self._motion_steps = config.steps(config.motion_dt)
        self.tasks = [
            _Task(i + 1, t.object_id, t.person_id, t.priority)
            for i, t in enumerate(scenario.tasks)
        ]

        # Command state.
        self._cmd: Command | None = None
        self._cmd_start = 0.0
        self._path: np.ndarray | None = None
        self._path_idx = 0
        self.held: list[str] = []
        self.trajectory_length_m = 0.0

    # ------------------------------------------------------------------ construction
    def _build_robot(self, start):
        c = self.config
        mass = 10.0
        self.robot = pymunk.Body(mass, pymunk.moment_for_circle(mass, 0.0, c.robot_radius_m))
        self.robot.position = (float(start[0]), float(start[1]))
        self.robot.angle = float(start[2])
        shape = pymunk.Circle(self.robot, c.robot_radius_m)
        shape.filter = pymunk.ShapeFilter(categories=CAT_ROBOT, mask=CAT_WALL)
        shape.friction = 0.0
        self.control = pymunk.Body(body_type=pymunk.Body.KINEMATIC)
        self.control.position = self.robot.position
        self.control.angle = self.robot.angle
        pivot = pymunk.PivotJoint(self.control, self.robot, (0, 0), (0, 0))
        pivot.max_bias = 0.0
        pivot.max_force = 2000.0
        gear = pymunk.GearJoint(self.control, self.robot, 0.0, 1.0)
        gear.error_bias = 0.0
        gear.max_bias = 10.0
        gear.max_force = 5000.0
        self.space.add(self.robot, shape, self.control, pivot, gear)

    def _init_entities(self, scenario: Scenario):
        n_r = len(self.regions)
        free = self._body_grid.is_free

        def initial_region(e):
            if e.id in scenario.initial_regions:
                return self.office.region_index[scenario.initial_regions[e.id]]
            return int(self._rng_init.choice(n_r, p=e.prior))

        def place(ri):
            r = self.regions[ri]
            return motion.sample_region_gaussian(r.mean, r.covariance, free, self._rng_init)

        self.person_region = np.array([initial_region(p) for p in self.people], dtype=int)
        self.person_pos = np.array([place(r) for r in self.person_region]).reshape(-1, 2)
        self.person_goal = self.person_pos.copy()
        self.person_path: list[np.ndarray | None] = [None] * len(self.people)
        self.object_region = np.array([initial_region(o) for o in self.objects], dtype=int)
        self.object_pos = np.array([place(r) for r in self.object_region]).reshape(-1, 2)
        self.object_held = np.zeros(len(self.objects), dtype=bool)
        self.object_delivered = np.zeros(len(self.objects), dtype=bool)
        self.object_owner = np.full(len(self.objects), -1)  # person index after delivery
        self._bodies = []
        for e, pos in zip(
            self.people + self.objects, list(self.person_pos) + list(self.object_pos)
        ):
            b = pymunk.Body(body_type=pymunk.Body.KINEMATIC)
            b.position = (float(pos[0]), float(pos[1]))
            s = pymunk.Circle(b, e.radius_m)
            s.filter = pymunk.ShapeFilter(categories=CAT_ENTITY, mask=0)
            self.space.add(b, s)
            self._bodies.append(b)

    # ------------------------------------------------------------------ state
    @property
    def t(self) -> float:
        """Sim time, seconds."""
        return self.step_count * self.config.physics_dt

    def robot_pose(self) -> np.ndarray:
        p = self.robot.position
        return np.array([p.x, p.y, _wrap(self.robot.angle)])

    def robot_twist(self) -> tuple[float, float]:
        """Forward speed (m/s) and yaw rate (rad/s) in the base frame."""
        v = self.robot.velocity
        th = self.robot.angle
        return v.x * np.cos(th) + v.y * np.sin(th), self.robot.angular_velocity

    def entity_ids(self) -> list[str]:
        return [e.id for e in self.people + self.objects]

    def ground_truth(self) -> list[EntityTruth]:
        out = []
        for i, p in enumerate(self.people):
            out.append(
                EntityTruth(
                    p.id,
                    PERSON,
                    *self.person_pos[i],
                    self.region_names[self.person_region[i]],
                    False,
                    False,
                )
            )
        for i, o in enumerate(self.objects):
            out.append(
                EntityTruth(
                    o.id,
                    OBJECT,
                    *self.object_pos[i],
                    self.region_names[self.object_region[i]],
                    bool(self.object_held[i]),
                    bool(self.object_delivered[i]),
                )
            )
        return out

    def set_robot_pose(self, pose) -> None:
        """Teleport the robot to (x, y, theta), at rest (scenario set-up and tests)."""
        for b in (self.robot, self.control):
            b.position = (float(pose[0]), float(pose[1]))
            b.angle = float(pose[2])
            b.velocity = (0.0, 0.0)
            b.angular_velocity = 0.0

    def place_entity(self, entity_id: str, xy, region: str | None = None) -> None:
        """Move a person or an object to ``xy`` (and into ``region``, if given), at rest."""
        ids = [p.id for p in self.people]
        xy = np.asarray(xy, dtype=float)
        if entity_id in ids:
            i = ids.index(entity_id)
            self.person_pos[i] = xy
            self.person_goal[i] = xy
            self.person_path[i] = None
            if region is not None:
                self.person_region[i] = self.office.region_index[region]
        else:
            i = [o.id for o in self.objects].index(entity_id)
            self.object_pos[i] = xy
            if region is not None:
                self.object_region[i] = self.office.region_index[region]
        for k, pos in enumerate(list(self.person_pos) + list(self.object_pos)):
            self._bodies[k].position = (float(pos[0]), float(pos[1]))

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
        return self._cmd is not None

    # ------------------------------------------------------------------ sensors
    def _visible_bodies(self):
        """Centres, radii and labels of what the sensors can see (held and delivered objects are
        with the robot or the person)."""
        vis_obj = ~(self.object_held | self.object_delivered)
        centres = np.vstack(
            [self.person_pos.reshape(-1, 2), self.object_pos[vis_obj].reshape(-1, 2)]
        )
        radii = np.array(
            [p.radius_m for p in self.people]
            + [o.radius_m for o, v in zip(self.objects, vis_obj) if v]
        )
        labels = np.array(
            [p.label for p in self.people] + [o.label for o, v in zip(self.objects, vis_obj) if v],
            dtype=int,
        )
        return centres, radii, labels

    def laser_pose(self) -> np.ndarray:
        return self.robot_pose()

    def camera_pose(self) -> np.ndarray:
        x, y, th = self.robot_pose()
        d = self.config.camera_offset_m
        return np.array([x + d * np.cos(th), y + d * np.sin(th), th])

    def laser_scan(self) -> tuple[np.ndarray, np.ndarray]:
        """Ranges (B,) in the laser frame's CCW beam order, inf = no return; labels (B,)."""
        c, r, lab = self._visible_bodies()
        return scan(
            self.config.laser, self.laser_pose(), self.office.walls, c, r, lab, self._rng_sensor
        )

    def depth_scan(self) -> tuple[np.ndarray, np.ndarray]:
        """The depth camera as a labelled scan: ranges (B,), entity label per beam (0 = wall)."""
        c, r, lab = self._visible_bodies()
        return scan(
            self.config.depth, self.camera_pose(), self.office.walls, c, r, lab, self._rng_sensor
        )

    # ------------------------------------------------------------------ commands
    def command(self, cmd: Command) -> list[Event]:
        """Start ``cmd`` (preempting the running one). Returns the events it causes at once."""
        events = []
        err = self._validate(cmd)
        if err:
            return [self._event(FAILED, cmd, reason=err)]
        if self._cmd is not None:
            events.append(
                self._event(FAILED, self._cmd, reason=f"preempted by command {cmd.command_id}")
            )
            self._cmd = None
        if cmd.type == STOP:
            self._path = None
            events.append(self._event(DONE, cmd))
            return events
        self._cmd = cmd
        self._cmd_start = self.t
        if cmd.type == MOVE_TO:
            ri = self.office.region_index[cmd.region]
            self._path = self.planner.path(self.robot_pose()[:2], self._means[ri], key=ri)
            self._path_idx = 0
            if self._path is None:
                self._cmd = None
                return events + [
                    self._event(FAILED, cmd, reason=f"region '{cmd.region}' is unreachable")
                ]
        else:
            self._path = None
        events.append(self._event(STARTED, cmd))
        return events

    def _validate(self, cmd: Command) -> str:
        if cmd.type not in COMMAND_NAMES:
            return (
                f"unknown command type {cmd.type} (known: 0 STOP, 1 MOVE_TO, 2 PICK_UP, 3 DELIVER)"
            )
        people = [p.id for p in self.people]
        objects = [o.id for o in self.objects]
        if cmd.type in (MOVE_TO, PICK_UP, DELIVER) and (cmd.region or cmd.type == MOVE_TO):
            if cmd.region not in self.office.region_index:
                return (
                    f"unknown region '{cmd.region}' in office '{self.office.name}' "
                    f"(known: {', '.join(self.region_names)})"
                )
        if cmd.type == MOVE_TO and not (np.isfinite(cmd.duration_s) and cmd.duration_s > 0):
            return f"MOVE_TO needs duration_s > 0, got {cmd.duration_s}"
        if cmd.type in (PICK_UP, DELIVER) and cmd.object_id not in objects:
            return f"unknown object '{cmd.object_id}' (known: {', '.join(objects)})"
        if cmd.type == DELIVER and cmd.person_id not in people:
            return f"unknown person '{cmd.person_id}' (known: {', '.join(people)})"
        return ""

    def _event(self, etype: int, cmd: Command, reason: str = "") -> Event:
        return Event(
            etype,
            self.t,
            cmd.command_id,
            cmd.type,
            cmd.region,
            cmd.object_id,
            cmd.person_id,
            cmd.task_id,
            reason,
            self.t - self._cmd_start if cmd is self._cmd else 0.0,
        )

    def add_task(self, task_id: int, object_id: str, person_id: str, priority: float = 1.0):
        """Register a delivery task (DELIVER succeeds only for a pending task)."""
        self.tasks.append(_Task(task_id, object_id, person_id, priority))

    # ------------------------------------------------------------------ stepping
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
        events = []
        if self._cmd is not None:
            events += self._run_command()
        v, w = self._drive() if self._path is not None and self._cmd is not None else (0.0, 0.0)
        th = self.robot.angle
        self.control.velocity = (v * np.cos(th), v * np.sin(th))
        self.control.angular_velocity = w
        before = self.robot.position
        h = c.physics_dt / c.substeps
        for _ in range(c.substeps):
            self.space.step(h)
        self.trajectory_length_m += (self.robot.position - before).length
        self.step_count += 1
        self._step_entities()
        return events

    def run(self, duration_s: float) -> list[Event]:
        """Step for ``duration_s`` sim seconds; all events."""
        events = []
        for _ in range(self.config.steps(duration_s)):
            events += self.step()
        return events

    def _run_command(self) -> list[Event]:
        cmd, c = self._cmd, self.config
        elapsed = self.t - self._cmd_start
        if cmd.type == MOVE_TO:
            goal = self._means[self.office.region_index[cmd.region]]
            if np.hypot(*(self.robot_pose()[:2] - goal)) <= c.goal_tolerance_m:
                return [self._finish(DONE)]
            if elapsed >= cmd.duration_s - 1e-9:
                return [self._finish(TIMED_OUT, "duration elapsed before reaching the region")]
            return []
        if elapsed < c.manipulation_time_s - 1e-9:
            return []
        if cmd.type == PICK_UP:
            return [self._try_pick_up(cmd)]
        return [self._try_deliver(cmd)]

    def _finish(self, etype: int, reason: str = "") -> Event:
        ev = self._event(etype, self._cmd, reason)
        self._cmd = None
        self._path = None
        return ev

    def _try_pick_up(self, cmd: Command) -> Event:
        i = [o.id for o in self.objects].index(cmd.object_id)
        d = float(np.hypot(*(self.object_pos[i] - self.robot_pose()[:2])))
        if self.object_delivered[i]:
            return self._finish(FAILED, f"'{cmd.object_id}' was already delivered")
        if self.object_held[i]:
            return self._finish(FAILED, f"already holding '{cmd.object_id}'")
        if len(self.held) >= self.config.carry_capacity:
            return self._finish(FAILED, f"hands full (holding {', '.join(self.held)})")
        if d > self.config.reach_m:
            return self._finish(
                FAILED,
                f"'{cmd.object_id}' is not within reach ({d:.2f} m > {self.config.reach_m} m)",
            )
        self.object_held[i] = True
        self.held.append(cmd.object_id)
        return self._finish(PICKED_UP)

    def _try_deliver(self, cmd: Command) -> Event:
        if cmd.object_id not in self.held:
            return self._finish(FAILED, f"not holding '{cmd.object_id}'")
        pending = [
            t
            for t in self.tasks
            if not t.delivered
            and t.object_id == cmd.object_id
            and t.person_id == cmd.person_id
            and (cmd.task_id in (0, t.task_id))
        ]
        if not pending:
            return self._finish(
                FAILED, f"no pending task delivers '{cmd.object_id}' to '{cmd.person_id}'"
            )
        pi = [p.id for p in self.people].index(cmd.person_id)
        d = float(np.hypot(*(self.person_pos[pi] - self.robot_pose()[:2])))
        if d > self.config.reach_m:
            return self._finish(
                FAILED,
                f"'{cmd.person_id}' is not within reach ({d:.2f} m > {self.config.reach_m} m)",
            )
        oi = [o.id for o in self.objects].index(cmd.object_id)
        self.held.remove(cmd.object_id)
        self.object_held[oi] = False
        self.object_delivered[oi] = True
        self.object_owner[oi] = pi
        pending[0].delivered = True
        ev = self._event(DELIVERED, cmd)
        ev = replace(ev, task_id=pending[0].task_id)
        self._cmd = None
        return ev

    def _drive(self) -> tuple[float, float]:
        """Pure pursuit on the planned path: (forward speed, yaw rate)."""
        c = self.config
        pose = self.robot_pose()
        path = self._path
        # Advance the nearest-point index monotonically, then look ahead along the path.
        window = path[self._path_idx : self._path_idx + 40]
        self._path_idx += int(np.argmin(np.hypot(*(window - pose[:2]).T)))
        seg = np.hypot(*np.diff(path[self._path_idx :], axis=0).T)
        ahead = np.searchsorted(np.cumsum(seg), c.lookahead_m)
        target = path[min(self._path_idx + ahead + 1, len(path) - 1)]
        dx, dy = target - pose[:2]
        err = _wrap(np.arctan2(dy, dx) - pose[2])
        w = float(np.clip(3.0 * err, -c.max_turn_rps, c.max_turn_rps))
        v = c.max_speed_mps * max(0.0, np.cos(err)) ** 2
        dist_goal = np.hypot(*(path[-1] - pose[:2]))
        v = float(min(v, 1.5 * dist_goal + 0.05))
        return v, w

    def _step_entities(self):
        c = self.config
        n = self.step_count
        # Region transitions of the Markov chain, each person on its own period.
        if len(self.people):
            due = (n % self._period_steps) == 0
            if due.any():
                idx = np.flatnonzero(due)
                nxt = motion.markov_step(
                    self.person_region[idx], self._transition[idx], self._rng_motion
                )
                for i, r in zip(idx, nxt):
                    if r != self.person_region[i]:
                        self.person_region[i] = r
                        reg = self.regions[r]
                        self.person_goal[i] = motion.sample_region_gaussian(
                            reg.mean, reg.covariance, self._body_grid.is_free, self._rng_motion
                        )
                        self.person_path[i] = self.planner.path(
                            self.person_pos[i], reg.mean, key=r
                        )
        if n % self._motion_steps == 0 and len(self.people):
            self._move_people(self._motion_steps * c.physics_dt)
        # Held objects ride with the robot, delivered ones with their person.
        rp = self.robot_pose()[:2]
        self.object_pos[self.object_held] = rp
        for i in np.flatnonzero(self.object_delivered):
            self.object_pos[i] = self.person_pos[self.object_owner[i]]
            self.object_region[i] = self.person_region[self.object_owner[i]]
        for i, pos in enumerate(list(self.person_pos) + list(self.object_pos)):
            self._bodies[i].position = (float(pos[0]), float(pos[1]))

    def _move_people(self, dt: float):
        c = self.config
        walking = np.array([p is not None for p in self.person_path])
        dwell = ~walking
        if dwell.any():
            idx = np.flatnonzero(dwell)
            r = self.person_region[idx]
            new, _ = motion.mh_step(
                self.person_pos[idx],
                self._means[r],
                self._cov_inv[r],
                c.person_step_std_m * np.sqrt(dt / 0.1),
                self._body_grid.is_free,
                self._rng_motion,
            )
            self.person_pos[idx] = new
        for i in np.flatnonzero(walking):
            budget = c.walk_speed_mps * dt
            path = self.person_path[i]
            pos = self.person_pos[i]
            # Walk the planner's path to the region mean, then straight to the drawn goal (both lie
            # in the same room).
            while budget > 0 and path is not None:
                target = path[0] if len(path) else self.person_goal[i]
                d = float(np.hypot(*(target - pos)))
                if d <= budget:
                    pos = target.copy()
                    budget -= d
                    if len(path):
                        path = path[1:]
                    else:
                        path = None
                else:
                    pos = pos + (target - pos) * (budget / d)
                    budget = 0.0
            self.person_pos[i] = pos
            self.person_path[i] = path


def _wrap(a: float) -> float:
    return float((a + np.pi) % (2 * np.pi) - np.pi)
