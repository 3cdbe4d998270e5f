"""Command execution (thesis 7.5): the robot's task-level commands and the events they cause.

- ``MOVE_TO region duration_s``: follow the planner's path towards the region mean; DONE when
  within ``goal_tolerance_m``, TIMED_OUT when ``duration_s`` elapses first (a normal end: the
  action is "move towards r for t seconds").
- ``PICK_UP object region`` and ``DELIVER object person region`` include the approach (thesis 7.5:
  "pick up x from r", "deliver the held object to y in r"). The robot drives to the region (no
  region: it looks where it stands), looks for the entity with its own depth camera (the labelled
  scan, never the ground truth), turning on the spot once it is there, drives to within reach of
  where it saw it (re-aimed at every look: people keep walking), stops, and after
  ``manipulation_time_s`` grasps or hands over, if the entity is then within ``reach_m``. It fails
  with the reason when the entity is not seen in the region, when it moved out of reach, when the
  hands are full or the object is not held, and TIMED_OUT after ``duration_s`` (default
  ``approach_timeout_s``). The simulator judges only the physics of a hand-over; which deliveries
  a task asked for is the task queue's business (``errand.tasks``).
- ``PUT_DOWN object region``: drive to the region mean (no region: where the robot stands), stop,
  and after ``manipulation_time_s`` put the held object down just in front of the robot (where
  that is free ground; else beside it; FAILED when nowhere beside it is). It ends PLACED with
  the region the object now lies in (the commanded one; with none, the region whose Gaussian
  is densest there among its room's), and the object stays there, seen by the sensors, until
  it is picked up again.
- With ``return_after_s`` set, a person leaves an object handed to them back in the office that
  long after: at a point of a region drawn from the object's prior (where such objects are
  kept), seen by the sensors again; a RETURNED event (of no command) says so, without the place,
  and the robot's state keeps the hand-over with its ``returned_t``.
- ``STOP``: abandon the current command (it ends FAILED "preempted") and stand still.
- :meth:`CommandRunner.cancel`: its sender withdraws the running command (it ends FAILED
  "cancelled by its sender") and the robot stands still; :meth:`CommandRunner.progress` says
  the running command's phase and what is left of it (the command action's feedback).

A new command preempts the running one. A command the robot cannot even try is refused: FAILED at
once with the reason and ``refused`` set (unknown names, hands full, an object already held or
delivered, a delivery of an object not held); repeating it unchanged is refused again until the
robot's state changes. A region the planner cannot reach is an ordinary failure (FAILED at once,
not refused: a person may walk out of it).

The robot is the one owner of what it holds: every event carries ``held`` after it, and
:meth:`CommandRunner.state` (the simulator's ``/robot/state``) says what it holds, which command
runs, the last command id it was sent and every hand-over so far.
The codes equal errand_interfaces/RobotCommand and RobotEvent's constants (a test checks it).
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np

from errand_spec.codes import (
    CANCELLED_REASON,
    COMMAND_NAMES,
    DELIVER,
    DELIVERED,
    DONE,
    FAILED,
    MOVE_TO,
    PICK_UP,
    PICKED_UP,
    PLACED,
    PREEMPTED_REASON,
    PUT_DOWN,
    RETURNED,
    STARTED,
    STOP,
    TIMED_OUT,
)

from .config import SimConfig
from .entities import Entities
from .grid import WavefrontPlanner
from .office import Office
from .approach import LOOK_PERIOD_S, SECOND_LOOK_M, Approach, sighting
from .robot import PathFollower, Robot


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
    #: The objects the robot holds after this event (the robot is their one owner).
    held: tuple[str, ...] = ()
    #: FAILED at once because the robot could not even try the command (see the module docstring).
    refused: bool = False


@dataclass(frozen=True)
class Handover:
    """An object handed to a person, at sim time ``t``; ``returned_t`` when the person left it
    back in the office (``SimConfig.return_after_s``), 0 while they have it."""

    object_id: str
    person_id: str
    t: float
    returned_t: float = 0.0


@dataclass(frozen=True)
class Refusal:
    """A command the robot refused at sim time ``t`` (for its task ``task_id``), and why."""

    command_id: int
    task_id: int
    object_id: str
    reason: str
    t: float


@dataclass(frozen=True)
class Progress:
    """The running command now: its phase ("driving", "looking", "approaching", "handing"),
    the metres of planned path ahead, the seconds to its time limit and since its start."""

    command_id: int
    phase: str
    distance_left_m: float
    time_left_s: float
    elapsed_s: float


#: The approach's phases as the command action names them.
PHASES = {"goto": "driving", "look": "looking", "close": "approaching", "hold": "handing"}

#: How many of its latest refusals the robot's state keeps.
REFUSALS_KEPT = 16


@dataclass(frozen=True)
class RobotState:
    """What the robot holds and does: the command running (0: none) and its type, the last
    command id it was sent, every hand-over so far, how many objects it can hold, and its latest
    refusals (``REFUSALS_KEPT``)."""

    t: float
    held: tuple[str, ...]
    running_id: int
    running_type: int
    last_command_id: int
    handovers: tuple[Handover, ...]
    carry_capacity: int
    refusals: tuple[Refusal, ...] = ()


class CommandRunner:
    """Runs one command at a time for ``robot`` among ``entities``; ``clock()`` gives sim time and
    ``look()`` the depth camera: (camera pose (3,), ranges (B,), labels (B,))."""

    def __init__(
        self,
        office: Office,
        config: SimConfig,
        planner: WavefrontPlanner,
        robot: Robot,
        entities: Entities,
        clock,
        look,
    ):
        self.office, self.config, self.planner = office, config, planner
        self.robot, self.entities, self.clock, self.look = robot, entities, clock, look
        self.follower = PathFollower(config)
        self._means = np.array([r.mean for r in office.regions])
        self.current: Command | None = None
        self._start = 0.0
        self._approach: Approach | None = None
        self._placing = None  # PUT_DOWN: the sim time it began to put the object down
        self.held: list[str] = []
        self.handovers: list[Handover] = []
        self.refusals: list[Refusal] = []
        self.last_command_id = 0

    def state(self) -> RobotState:
        """What the robot holds and does now (see :class:`RobotState`)."""
        cur = self.current or Command(STOP)
        return RobotState(
            self.clock(), tuple(self.held), cur.command_id, cur.type, self.last_command_id,
            tuple(self.handovers), self.config.carry_capacity, tuple(self.refusals),
        )  # fmt: skip

    def command(self, cmd: Command) -> list[Event]:
        """Start ``cmd`` (preempting the running one). Returns the events it causes at once."""
        self.last_command_id = max(self.last_command_id, cmd.command_id)
        err = self.validate(cmd)
        if err:
            return [self._event(FAILED, cmd, reason=err, refused=True)]
        events = []
        if self.current is not None:
            events.append(
                self._event(FAILED, self.current, PREEMPTED_REASON.format(cmd.command_id))
            )
            self.current = None
        self.follower.follow(None)
        self._approach = self._placing = None
        if cmd.type == STOP:
            return events + [self._event(DONE, cmd)]
        refusal = self._refusal(cmd)
        if refusal:
            return events + [self._event(FAILED, cmd, reason=refusal, refused=True)]
        self.current, self._start = cmd, self.clock()
        goal = self._means[self.office.region_index[cmd.region]] if cmd.region else None
        if goal is not None:
            ri = self.office.region_index[cmd.region]
            self.follower.follow(self.planner.path(self.robot.pose()[:2], goal, key=ri))
            if self.follower.path is None:
                self.current = None
                return events + [
                    self._event(FAILED, cmd, reason=f"region '{cmd.region}' is unreachable")
                ]
        if cmd.type in (PICK_UP, DELIVER):
            e = self.office.entity(cmd.object_id if cmd.type == PICK_UP else cmd.person_id)
            self._approach = Approach(e.label, e.radius_m, goal, self._start)
        if cmd.type == PUT_DOWN and goal is None:
            self._placing = self._start
        return events + [self._event(STARTED, cmd)]

    def cancel(self, command_id: int) -> list[Event]:
        """Withdraw command ``command_id`` if it runs: it ends FAILED "cancelled by its
        sender" and the robot stands still. No events when another command (or none) runs."""
        if self.current is None or self.current.command_id != command_id:
            return []
        return [self._finish(FAILED, CANCELLED_REASON)]

    def progress(self) -> Progress | None:
        """The running command's :class:`Progress` (None when none runs)."""
        cmd = self.current
        if cmd is None:
            return None
        elapsed = self.clock() - self._start
        limit = cmd.duration_s if cmd.type == MOVE_TO else (
            cmd.duration_s or self.config.approach_timeout_s)  # fmt: skip
        ap = self._approach
        phase = PHASES[ap.phase] if ap is not None else "driving"
        if self._placing is not None:
            phase = "handing"
        left = self.follower.remaining_m(self.robot.pose()) if phase != "handing" else 0.0
        return Progress(cmd.command_id, phase, left if phase != "looking" else 0.0,
                        max(0.0, limit - elapsed), elapsed)  # fmt: skip

    def validate(self, cmd: Command) -> str:
        """Why ``cmd`` names something that does not exist ("" when it does not)."""
        if cmd.type not in COMMAND_NAMES:
            known = ", ".join(f"{k} {v}" for k, v in COMMAND_NAMES.items())
            return f"unknown command type {cmd.type} (known: {known})"
        people, objects = self.entities.person_ids, self.entities.object_ids
        if cmd.type != STOP and (cmd.region or cmd.type == MOVE_TO):
            if cmd.region not in self.office.region_index:
                return (
                    f"unknown region '{cmd.region}' in office '{self.office.name}' "
                    f"(known: {', '.join(self.office.region_index)})"
                )
        if cmd.type == MOVE_TO and not (np.isfinite(cmd.duration_s) and cmd.duration_s > 0):
            return f"MOVE_TO needs duration_s > 0, got {cmd.duration_s}"
        if cmd.type in (PICK_UP, DELIVER, PUT_DOWN) and not (
            np.isfinite(cmd.duration_s) and cmd.duration_s >= 0
        ):
            return f"duration_s must be >= 0 (0 = the default timeout), got {cmd.duration_s}"
        if cmd.type in (PICK_UP, DELIVER, PUT_DOWN) and cmd.object_id not in objects:
            return f"unknown object '{cmd.object_id}' (known: {', '.join(objects)})"
        if cmd.type == DELIVER and cmd.person_id not in people:
            return f"unknown person '{cmd.person_id}' (known: {', '.join(people)})"
        return ""

    def _refusal(self, cmd: Command) -> str:
        """Why the robot cannot even try ``cmd`` now ("" when it can)."""
        ents = self.entities
        if cmd.type == PICK_UP:
            i = ents.object_ids.index(cmd.object_id)
            if ents.object_delivered[i]:
                return f"'{cmd.object_id}' was already delivered"
            if ents.object_held[i]:
                return f"already holding '{cmd.object_id}'"
            if len(self.held) >= self.config.carry_capacity:
                return f"hands full (holding {', '.join(self.held)})"
        if cmd.type in (DELIVER, PUT_DOWN) and cmd.object_id not in self.held:
            return f"not holding '{cmd.object_id}'"
        return ""

    def drive(self) -> tuple[float, float]:
        """(forward speed, yaw rate) for this step."""
        if self.current is None:
            return 0.0, 0.0
        ap = self._approach
        if ap is not None and ap.phase == "look":
            return 0.0, self.config.max_turn_rps
        if ap is not None and ap.phase == "hold" or self.follower.path is None:
            return 0.0, 0.0
        return self.follower.control(self.robot.pose())

    def tick(self) -> list[Event]:
        """Before a physics step: objects given back (RETURNED), then the running command's
        progress (the events it ends with)."""
        return self._give_backs() + self._progress()

    def _give_backs(self) -> list[Event]:
        """Hand-overs older than ``return_after_s``: their objects are back in the office."""
        after = self.config.return_after_s
        if after <= 0 or not self.handovers:
            return []
        t, ents, events = self.clock(), self.entities, []
        for k, h in enumerate(self.handovers):
            if h.returned_t or t - h.t < after - 1e-9:
                continue
            ents.give_back(ents.object_ids.index(h.object_id))
            self.handovers[k] = replace(h, returned_t=t)
            events.append(Event(RETURNED, t, object_id=h.object_id, person_id=h.person_id,
                                held=tuple(self.held)))  # fmt: skip
        return events

    def _progress(self) -> list[Event]:
        cmd, c = self.current, self.config
        if cmd is None:
            return []
        t = self.clock()
        elapsed = t - self._start
        if cmd.type == MOVE_TO:
            goal = self._means[self.office.region_index[cmd.region]]
            if np.hypot(*(self.robot.pose()[:2] - goal)) <= c.goal_tolerance_m:
                return [self._finish(DONE)]
            if elapsed >= cmd.duration_s - 1e-9:
                return [self._finish(TIMED_OUT, "duration elapsed before reaching the region")]
            return []
        limit = cmd.duration_s or c.approach_timeout_s
        if elapsed >= limit - 1e-9:
            return [self._finish(TIMED_OUT, f"{limit:g} s elapsed before the {self._what()}")]
        if cmd.type == PUT_DOWN:
            return self._put_down_step(cmd, t)
        return self._approach_step(cmd, t)

    def _what(self) -> str:
        return {PICK_UP: "pick-up", DELIVER: "hand-over", PUT_DOWN: "put-down"}[self.current.type]

    def _put_down_step(self, cmd: Command, t: float) -> list[Event]:
        """Drive to the region, stop, put the object down after ``manipulation_time_s``."""
        c = self.config
        if self._placing is None:
            xy, path = self.robot.pose()[:2], self.follower.path
            goal = self._means[self.office.region_index[cmd.region]]
            if (
                path is None
                or np.hypot(*(goal - xy)) <= c.goal_tolerance_m
                or np.hypot(*(path[-1] - xy)) <= c.goal_tolerance_m
            ):
                self._placing = t
                self.follower.follow(None)
            return []
        if t - self._placing < c.manipulation_time_s - 1e-9:
            return []
        ents = self.entities
        i = ents.object_ids.index(cmd.object_id)
        xy = self._put_down_point(ents.objects[i].radius_m)
        if xy is None:
            return [self._finish(FAILED, f"no free ground beside the robot to put "
                                         f"'{cmd.object_id}' down")]  # fmt: skip
        region = cmd.region or self.region_at(xy)
        self.held.remove(cmd.object_id)
        ents.put_down(i, xy, self.office.region_index[region])
        ev = self._finish(PLACED)
        return [replace(ev, region=region)]

    def _put_down_point(self, radius: float) -> np.ndarray | None:
        """Just beside the robot on free ground of its room: in front of it, else the nearest
        direction to that (45 degree steps) that is free; None when none is."""
        pose = self.robot.pose()
        rooms = [r for r in self.office.rooms if r.contains(pose[:2][None])[0]]
        gap = self.config.robot_radius_m + radius + 0.05
        for k in (0, 1, -1, 2, -2, 3, -3, 4):
            th = pose[2] + k * np.pi / 4
            p = pose[:2] + gap * np.array([np.cos(th), np.sin(th)])
            if (not rooms or rooms[0].contains(p[None])[0]) and self.entities.free(p[None])[0]:
                return p
        return None

    def region_at(self, xy: np.ndarray) -> str:
        """The region whose Gaussian is densest at ``xy`` among those of the room ``xy`` is in
        (among all regions when it is in none)."""
        regions = self.office.regions
        rooms = {r.name for r in self.office.rooms if r.contains(xy[None])[0]}
        pool = [r for r in regions if r.room in rooms] or list(regions)

        def log_density(r) -> float:
            d, cov = xy - r.mean, r.covariance
            return -0.5 * (d @ np.linalg.solve(cov, d) + np.log(np.linalg.det(cov)))

        return max(pool, key=log_density).name

    def _approach_step(self, cmd: Command, t: float) -> list[Event]:
        c, ap = self.config, self._approach
        xy = self.robot.pose()[:2]
        if ap.phase == "hold" and t - ap.phase_start >= c.manipulation_time_s - 1e-9:
            if self._out_of_reach(*self._entity_xy(cmd)):
                # It moved away during the grasp or hand-over (a person walking off, unseen
                # behind the robot): look for it again; the approach's time limit still holds.
                ap.enter("look", t)
                ap.next_look = t
                self.follower.follow(None)
                return []
            return [self._try_pick_up(cmd) if cmd.type == PICK_UP else self._try_deliver(cmd)]
        if t >= ap.next_look - 1e-9:
            ap.next_look = t + LOOK_PERIOD_S
            seen = sighting(*self.look(), self.config.depth, ap.label, ap.radius)
            # Seen: (re-)aim at it; while holding, only when it walked nearly out of reach.
            if seen is not None and (
                ap.phase != "hold" or np.hypot(*(seen - xy)) > 0.9 * c.reach_m
            ):
                ap.target = seen
                if ap.phase != "close":
                    ap.enter("close", t)
                self.follower.follow(np.array([xy, ap.stand_off(xy, c.reach_m)]))
        if ap.phase == "hold":
            return []
        if ap.phase == "close":
            gap = float(np.hypot(*(ap.target - xy)))
            arrived = float(np.hypot(*(self.follower.path[-1] - xy))) <= c.goal_tolerance_m
            if gap <= 0.6 * c.reach_m or (arrived and gap <= 0.8 * c.reach_m):
                ap.enter("hold", t)
            elif arrived:
                ap.enter("look", t)  # got there and it is not in reach: look again
                self.follower.follow(None)
        elif ap.phase == "goto" and (
            float(np.hypot(*(ap.goal - xy))) <= max(ap.standoff, c.goal_tolerance_m)
            or self.follower.path is None
            or float(np.hypot(*(self.follower.path[-1] - xy))) <= c.goal_tolerance_m
        ):
            ap.enter("look", t)
            self.follower.follow(None)
        elif ap.phase == "look" and t - ap.phase_start >= 2 * np.pi / c.max_turn_rps:
            if not ap.second_look_done:  # once more, from across the region
                ap.second_look_done = True
                path = self._second_viewpoint(cmd.region, ap.mean, xy)
                if path is not None:
                    ap.goal, ap.standoff = path[-1], c.goal_tolerance_m
                    ap.enter("goto", t)
                    self.follower.follow(path)
                    return []
            where = f"in region '{cmd.region}'" if cmd.region else "from where the robot stood"
            name = cmd.object_id if cmd.type == PICK_UP else cmd.person_id
            return [self._finish(FAILED, f"'{name}' was not seen {where}")]
        return []

    def _second_viewpoint(self, region: str, mean: np.ndarray, xy: np.ndarray):
        """A path to where the second look is taken: ``SECOND_LOOK_M`` from the region mean, as
        nearly opposite the first viewpoint as the room allows (directions tried 0, +-45, +-90,
        +-135 degrees from straight across), on free ground in the region's room, at most 8 m of
        driving away. None when there is no such place."""
        room = self.office.room_of(self.office.regions[self.office.region_index[region]].room)
        base = float(np.arctan2(*(mean - xy)[::-1])) if np.hypot(*(mean - xy)) > 1e-6 else 0.0
        for k in (0, 1, -1, 2, -2, 3, -3):
            th = base + k * np.pi / 4
            p = mean + SECOND_LOOK_M * np.array([np.cos(th), np.sin(th)])
            if not (self.planner.grid.is_free(p) and room.contains(p)):
                continue
            path = self.planner.path(xy, p)
            if path is None or np.hypot(*(path[-1] - p)) > 0.2:
                continue
            if float(np.sum(np.linalg.norm(np.diff(path, axis=0), axis=1))) <= 8.0:
                return path
        return None

    def _event(self, etype: int, cmd: Command, reason: str = "", refused: bool = False) -> Event:
        t = self.clock()
        if refused:
            self.refusals = [*self.refusals, Refusal(cmd.command_id, cmd.task_id, cmd.object_id,
                                                     reason, t)][-REFUSALS_KEPT:]  # fmt: skip
        elapsed = t - self._start if cmd is self.current else 0.0
        return Event(
            etype,
            t,
            cmd.command_id,
            cmd.type,
            cmd.region,
            cmd.object_id,
            cmd.person_id,
            cmd.task_id,
            reason,
            elapsed,
            tuple(self.held),
            refused,
        )

    def _finish(self, etype: int, reason: str = "") -> Event:
        ev = self._event(etype, self.current, reason)
        self.current = None
        self._approach = self._placing = None
        self.follower.follow(None)
        return ev

    def _out_of_reach(self, name: str, xy: np.ndarray) -> str:
        """Why ``name`` at ``xy`` cannot be grasped or handed to ("" when it is within reach)."""
        d = float(np.hypot(*(xy - self.robot.pose()[:2])))
        if d <= self.config.reach_m:
            return ""
        return f"'{name}' is not within reach ({d:.2f} m > {self.config.reach_m} m)"

    def _entity_xy(self, cmd: Command) -> tuple[str, np.ndarray]:
        """The name and true position of what ``cmd`` grasps or hands to (the physics of the
        hand-over, never the robot's knowledge)."""
        ents = self.entities
        if cmd.type == PICK_UP:
            return cmd.object_id, ents.object_pos[ents.object_ids.index(cmd.object_id)]
        return cmd.person_id, ents.person_pos[ents.person_ids.index(cmd.person_id)]

    def _try_pick_up(self, cmd: Command) -> Event:
        ents = self.entities
        i = ents.object_ids.index(cmd.object_id)
        reason = self._out_of_reach(cmd.object_id, ents.object_pos[i])
        if reason:
            return self._finish(FAILED, reason)
        ents.pick_up(i)
        self.held.append(cmd.object_id)
        return self._finish(PICKED_UP)

    def _try_deliver(self, cmd: Command) -> Event:
        ents = self.entities
        pi = ents.person_ids.index(cmd.person_id)
        reason = self._out_of_reach(cmd.person_id, ents.person_pos[pi])
        if reason:
            return self._finish(FAILED, reason)
        self.held.remove(cmd.object_id)
        ents.hand_over(ents.object_ids.index(cmd.object_id), pi)
        self.handovers.append(Handover(cmd.object_id, cmd.person_id, self.clock()))
        return self._finish(DELIVERED)
