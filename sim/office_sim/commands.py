"""Command execution (thesis 7.5): the robot's task-level commands and the events they cause.

- ``MOVE_TO region duration_s``: follow the planner's path towards the region mean; DONE when
  within ``goal_tolerance_m``, TIMED_OUT when ``duration_s`` elapses first (a normal end: the
  action is "move towards r for t seconds").
- ``PICK_UP object``: after ``manipulation_time_s``, PICKED_UP when the object is within
  ``reach_m``, not held, not delivered and the robot has room, else FAILED with the reason.
- ``DELIVER object person``: after ``manipulation_time_s``, DELIVERED when the robot holds the
  object, a pending task asks for that object to go to that person, and the person is within
  ``reach_m``.
- ``STOP``: abandon the current command (it ends FAILED "preempted") and stand still.

A new command preempts the running one. Unknown names give FAILED with the reason at once.
The codes equal errand_interfaces/RobotCommand and RobotEvent's constants (a test checks it).
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np

from .config import SimConfig
from .entities import Entities
from .grid import WavefrontPlanner
from .office import Office
from .robot import PathFollower, Robot
from .scenario import Scenario

STOP, MOVE_TO, PICK_UP, DELIVER = 0, 1, 2, 3
DONE, FAILED, TIMED_OUT, PICKED_UP, DELIVERED, STARTED = 0, 1, 2, 3, 4, 5
COMMAND_NAMES = {STOP: "STOP", MOVE_TO: "MOVE_TO", PICK_UP: "PICK_UP", DELIVER: "DELIVER"}
EVENT_NAMES = {
    DONE: "DONE",
    FAILED: "FAILED",
    TIMED_OUT: "TIMED_OUT",
    PICKED_UP: "PICKED_UP",
    DELIVERED: "DELIVERED",
    STARTED: "STARTED",
}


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


@dataclass
class _Task:
    task_id: int
    object_id: str
    person_id: str
    priority: float
    delivered: bool = False


class CommandRunner:
    """Runs one command at a time for ``robot`` among ``entities``; ``clock()`` gives sim time."""

    def __init__(
        self,
        office: Office,
        scenario: Scenario,
        config: SimConfig,
        planner: WavefrontPlanner,
        robot: Robot,
        entities: Entities,
        clock,
    ):
        self.office, self.config, self.planner = office, config, planner
        self.robot, self.entities, self.clock = robot, entities, clock
        self.follower = PathFollower(config)
        self._means = np.array([r.mean for r in office.regions])
        self.tasks = [
            _Task(i + 1, t.object_id, t.person_id, t.priority)
            for i, t in enumerate(scenario.tasks)
        ]
        self.current: Command | None = None
        self._start = 0.0
        self.held: list[str] = []

    def command(self, cmd: Command) -> list[Event]:
        """Start ``cmd`` (preempting the running one). Returns the events it causes at once."""
        err = self.validate(cmd)
        if err:
            return [self._event(FAILED, cmd, reason=err)]
        events = []
        if self.current is not None:
            events.append(
                self._event(FAILED, self.current, f"preempted by command {cmd.command_id}")
            )
            self.current = None
        if cmd.type == STOP:
            self.follower.follow(None)
            return events + [self._event(DONE, cmd)]
        self.current, self._start = cmd, self.clock()
        self.follower.follow(None)
        if cmd.type == MOVE_TO:
            ri = self.office.region_index[cmd.region]
            self.follower.follow(self.planner.path(self.robot.pose()[:2], self._means[ri], key=ri))
            if self.follower.path is None:
                self.current = None
                return events + [
                    self._event(FAILED, cmd, reason=f"region '{cmd.region}' is unreachable")
                ]
        return events + [self._event(STARTED, cmd)]

    def validate(self, cmd: Command) -> str:
        """Why ``cmd`` cannot start ("" when it can)."""
        if cmd.type not in COMMAND_NAMES:
            return (
                f"unknown command type {cmd.type} (known: 0 STOP, 1 MOVE_TO, 2 PICK_UP, 3 DELIVER)"
            )
        people, objects = self.entities.person_ids, self.entities.object_ids
        if cmd.type in (MOVE_TO, PICK_UP, DELIVER) and (cmd.region or cmd.type == MOVE_TO):
            if cmd.region not in self.office.region_index:
                return (
                    f"unknown region '{cmd.region}' in office '{self.office.name}' "
                    f"(known: {', '.join(self.office.region_index)})"
                )
        if cmd.type == MOVE_TO and not (np.isfinite(cmd.duration_s) and cmd.duration_s > 0):
            return f"MOVE_TO needs duration_s > 0, got {cmd.duration_s}"
        if cmd.type in (PICK_UP, DELIVER) and cmd.object_id not in objects:
            return f"unknown object '{cmd.object_id}' (known: {', '.join(objects)})"
        if cmd.type == DELIVER and cmd.person_id not in people:
            return f"unknown person '{cmd.person_id}' (known: {', '.join(people)})"
        return ""

    def drive(self) -> tuple[float, float]:
        """(forward speed, yaw rate) for this step: pure pursuit while moving, else still."""
        if self.current is None or self.follower.path is None:
            return 0.0, 0.0
        return self.follower.control(self.robot.pose())

    def tick(self) -> list[Event]:
        """The running command's progress before a physics step: the events it ends with."""
        cmd, c = self.current, self.config
        if cmd is None:
            return []
        elapsed = self.clock() - self._start
        if cmd.type == MOVE_TO:
            goal = self._means[self.office.region_index[cmd.region]]
            if np.hypot(*(self.robot.pose()[:2] - goal)) <= c.goal_tolerance_m:
                return [self._finish(DONE)]
            if elapsed >= cmd.duration_s - 1e-9:
                return [self._finish(TIMED_OUT, "duration elapsed before reaching the region")]
            return []
        if elapsed < c.manipulation_time_s - 1e-9:
            return []
        return [self._try_pick_up(cmd) if cmd.type == PICK_UP else self._try_deliver(cmd)]

    def _event(self, etype: int, cmd: Command, reason: str = "") -> Event:
        t = self.clock()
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
        )

    def _finish(self, etype: int, reason: str = "") -> Event:
        ev = self._event(etype, self.current, reason)
        self.current = None
        self.follower.follow(None)
        return ev

    def _distance_to(self, xy: np.ndarray) -> float:
        return float(np.hypot(*(xy - self.robot.pose()[:2])))

    def _try_pick_up(self, cmd: Command) -> Event:
        ents = self.entities
        i = ents.object_ids.index(cmd.object_id)
        d = self._distance_to(ents.object_pos[i])
        if ents.object_delivered[i]:
            return self._finish(FAILED, f"'{cmd.object_id}' was already delivered")
        if ents.object_held[i]:
            return self._finish(FAILED, f"already holding '{cmd.object_id}'")
        if len(self.held) >= self.config.carry_capacity:
            return self._finish(FAILED, f"hands full (holding {', '.join(self.held)})")
        if d > self.config.reach_m:
            return self._finish(
                FAILED,
                f"'{cmd.object_id}' is not within reach ({d:.2f} m > {self.config.reach_m} m)",
            )
        ents.pick_up(i)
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
        ents = self.entities
        pi = ents.person_ids.index(cmd.person_id)
        d = self._distance_to(ents.person_pos[pi])
        if d > self.config.reach_m:
            return self._finish(
                FAILED,
                f"'{cmd.person_id}' is not within reach ({d:.2f} m > {self.config.reach_m} m)",
            )
        self.held.remove(cmd.object_id)
        ents.hand_over(ents.object_ids.index(cmd.object_id), pi)
        pending[0].delivered = True
        return replace(self._finish(DELIVERED), task_id=pending[0].task_id)
