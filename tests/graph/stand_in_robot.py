"""A stand-in robot: what a robot other than office_sim gives the decision layer (docs/robot.md),
in one rclpy node, without the simulator.

    python tests/graph/stand_in_robot.py --office config/offices/default.yaml [--rtf 4]
        [--objects mug,stapler,book] [--place alice=lab_desk ...] [--seed 0]

It owns sim time (/clock), publishes the office (/office, latched), its odometry (/odom, /tf
map -> odom -> base_link, /tf_static base_link -> camera_link), what its detector sees
(/detections: each entity within the camera's range and field of view and not behind a wall,
with its id as the label), and serves the command action /robot/command with /robot/events and
/robot/state as office_sim's sim_node does. Its world is simple: the office file's regions, each
entity standing at the centre of one region (``--place``, else its prior's most likely one),
and a robot that drives in straight lines through the doors' centres to a point short of a
region's centre, facing it. A PICK_UP or DELIVER succeeds when its entity is in the command's
region (no region: within reach of the robot); a PUT_DOWN leaves the object where the robot
stops. It imports neither office_sim nor any errand
node: the office file is read here (the few lines the decision layer needs of it), and only
errand_ros.convert's message builders are borrowed.
"""

from __future__ import annotations

import argparse
import math
import time
from collections import deque
from dataclasses import dataclass, field
from pathlib import Path
from types import SimpleNamespace

import numpy as np
import rclpy
import yaml
from errand_interfaces.action import Command
from errand_interfaces.msg import (
    Handover,
    LabelledDetection,
    LabelledDetectionArray,
    Refusal,
    RobotCommand,
    RobotEvent,
    RobotState,
)
from nav_msgs.msg import Odometry
from rclpy.action import ActionServer, CancelResponse, GoalResponse
from rclpy.clock import Clock, ClockType
from rclpy.executors import ExternalShutdownException
from rclpy.node import Node
from rclpy.task import Future
from rosgraph_msgs.msg import Clock as ClockMsg
from tf2_msgs.msg import TFMessage

from errand_ros import graph
from errand_ros.convert.office_msgs import office_msg
from errand_ros.convert.stamps_frames import transform, to_time, yaw_quaternion

PERSON, OBJECT = 1, 2  # errand_interfaces/EntityModel's KIND_PERSON, KIND_OBJECT
STEP_S = 0.05  # sim seconds a step: /clock, /odom and /tf every step (20 Hz)
DETECT_EVERY = 10  # steps between two /detections and two feedbacks (2 Hz)
SPEED_MPS, STANDOFF_M, REACH_M = 0.8, 0.8, 1.5
START_DELAY_S, HANDLING_S, TIMEOUT_S = 0.5, 1.0, 120.0
CAMERA = SimpleNamespace(offset_m=0.1, fov_rad=math.radians(60.0), range_m=4.0, sigma_m=0.03)
CAPACITY, REFUSALS_KEPT = 1, 16
ENDS = {RobotEvent.DONE, RobotEvent.FAILED, RobotEvent.TIMED_OUT, RobotEvent.PICKED_UP,
        RobotEvent.DELIVERED, RobotEvent.PLACED}  # fmt: skip
HANDLED = (RobotCommand.PICK_UP, RobotCommand.DELIVER, RobotCommand.PUT_DOWN)


# ------------------------------------------------------------------------------ the office file
def read_office(path: str, objects: list[str] | None = None) -> SimpleNamespace:
    """The office file as office_msg reads a world: its office (walls, rooms, doors, regions,
    entities: people then objects, labels 1, 2, ...; ``objects`` keeps only those), the region
    graph and the camera's range."""
    data = yaml.safe_load(Path(path).read_text())
    regions = [SimpleNamespace(name=r["name"], room=r["room"], mean=np.array(r["mean"], float),
                               covariance=np.array(r["covariance"], float))
               for r in data["regions"]]  # fmt: skip
    index = {r.name: i for i, r in enumerate(regions)}
    entities = []
    for kind, section in ((PERSON, "people"), (OBJECT, "objects")):
        for e in data.get(section) or []:
            if kind == OBJECT and objects is not None and e["id"] not in objects:
                continue
            prior = np.zeros(len(regions))
            for name, p in e["prior"].items():
                prior[index[name]] = p
            trans = np.zeros((len(regions), len(regions)))
            moves = e.get("transitions") or {}
            for src, row in (moves.get("from") or {}).items():
                for dst, p in row.items():
                    trans[index[src], index[dst]] = p
            np.fill_diagonal(trans, 1.0 - trans.sum(axis=1))
            entities.append(SimpleNamespace(
                id=e["id"], kind=kind, label=len(entities) + 1,
                radius_m=float(e.get("radius_m", 0.25 if kind == PERSON else 0.1)), prior=prior,
                transition=trans, transition_period_s=float(moves.get("period_s", 1.0)),
            ))  # fmt: skip
    office = SimpleNamespace(
        name=data["name"],
        walls=np.array(data["walls"], float),
        rooms=[SimpleNamespace(name=r["name"], polygon=np.array(r["polygon"], float))
               for r in data["rooms"]],
        doors=[SimpleNamespace(name=d["name"], rooms=tuple(d["rooms"]),
                               segment=np.array(d["segment"], float))
               for d in data.get("doors") or []],
        regions=regions, region_index=index, entities=entities,
        start=np.array((data.get("robot") or {}).get("start", [*regions[0].mean, 0.0]), float),
    )  # fmt: skip
    world = SimpleNamespace(office=office, config=SimpleNamespace(
        depth=SimpleNamespace(range_max_m=CAMERA.range_m)))  # fmt: skip
    world.region_graph = lambda: region_graph(office)
    return world


def inside(xy, polygon) -> bool:
    """Even-odd point-in-polygon."""
    x, y = xy
    px, py = polygon[:, 0], polygon[:, 1]
    qx, qy = np.roll(px, -1), np.roll(py, -1)
    crosses = (py > y) != (qy > y)
    with np.errstate(divide="ignore", invalid="ignore"):
        x_int = px + (y - py) * (qx - px) / (qy - py)
    return bool(np.count_nonzero(crosses & (x < x_int)) % 2)


def room_of(office, xy) -> str:
    return next((r.name for r in office.rooms if inside(xy, r.polygon)), office.rooms[0].name)


def door_path(office, a: str, b: str) -> list[np.ndarray]:
    """The door centres from room ``a`` to room ``b`` (breadth first over the doors)."""
    prev, todo = {a: None}, deque([a])
    while todo:
        room = todo.popleft()
        for d in office.doors:
            if room in d.rooms:
                other = d.rooms[1] if d.rooms[0] == room else d.rooms[0]
                if other not in prev:
                    prev[other] = (room, d)
                    todo.append(other)
    path, room = [], b
    while prev.get(room) is not None:
        room, d = prev[room]
        path.append(0.5 * (d.segment[:2] + d.segment[2:]))
    return path[::-1]


def path_length(points) -> float:
    return float(sum(np.hypot(*(q - p)) for p, q in zip(points, points[1:])))


def region_graph(office) -> list[tuple[int, int, float]]:
    """Edges (a, b, metres) between regions of one room or of rooms a door joins."""
    edges = []
    for a, ra in enumerate(office.regions):
        for b in range(a + 1, len(office.regions)):
            rb = office.regions[b]
            doors = door_path(office, ra.room, rb.room)
            if ra.room == rb.room or len(doors) == 1:
                edges.append((a, b, path_length([ra.mean, *doors, rb.mean])))
    return edges


def ray_hits_wall(walls, a, b) -> bool:
    """Whether the segment a -> b crosses a wall."""
    d, e = b - a, walls[:, 2:] - walls[:, :2]
    ao = walls[:, :2] - a
    den = d[0] * e[:, 1] - d[1] * e[:, 0]
    with np.errstate(divide="ignore", invalid="ignore"):
        t = (ao[:, 0] * e[:, 1] - ao[:, 1] * e[:, 0]) / den
        s = (ao[:, 0] * d[1] - ao[:, 1] * d[0]) / den
    return bool(np.any((np.abs(den) > 1e-12) & (t > 0) & (t < 1) & (s >= 0) & (s <= 1)))


# ------------------------------------------------------------------------------ the robot
@dataclass
class Running:
    cmd: RobotCommand
    start: float
    path: list = field(default_factory=list)  # waypoints still ahead
    face: np.ndarray | None = None  # where to look on arrival
    handling_since: float | None = None


class World:
    """The robot and the entities; ``command``, ``cancel`` and ``step`` return the events they
    cause, with office_sim's semantics (sim/office_sim/commands.py)."""

    def __init__(self, world, place: dict[str, str]):
        self.office = o = world.office
        self.t, self.pose = 0.0, o.start.copy()
        self.pos = {}  # entity id -> (x, y)
        for e in o.entities:
            region = place.get(e.id) or o.regions[int(np.argmax(e.prior))].name
            self.pos[e.id] = o.regions[o.region_index[region]].mean.copy()
        self.ids = {e.id: e for e in o.entities}
        self.held, self.delivered, self.handovers, self.refusals = [], set(), [], []
        self.last_command_id, self.running = 0, None

    def region_of(self, entity_id: str) -> str:
        xy = self.pos[entity_id]
        d = [np.hypot(*(r.mean - xy)) for r in self.office.regions]
        return self.office.regions[int(np.argmin(d))].name

    def event(self, etype, cmd, reason="", refused=False) -> RobotEvent:
        if refused:
            self.refusals = [*self.refusals, Refusal(
                command_id=cmd.command_id, task_id=cmd.task_id, object_id=cmd.object_id,
                reason=reason, stamp=to_time(self.t))][-REFUSALS_KEPT:]  # fmt: skip
        run = self.running
        ev = RobotEvent(
            command_id=cmd.command_id, command_type=cmd.type, type=etype, region=cmd.region,
            object_id=cmd.object_id, person_id=cmd.person_id, task_id=cmd.task_id,
            reason=reason, held=list(self.held), refused=refused,
            elapsed_s=self.t - run.start if run is not None and run.cmd is cmd else 0.0,
        )  # fmt: skip
        ev.header.stamp, ev.header.frame_id = to_time(self.t), "map"
        return ev

    def state(self) -> RobotState:
        cmd = self.running.cmd if self.running else RobotCommand(type=RobotCommand.STOP)
        msg = RobotState(
            held=list(self.held), running_id=cmd.command_id, running_type=cmd.type,
            last_command_id=self.last_command_id, carry_capacity=CAPACITY,
            handovers=[Handover(object_id=o, person_id=p, stamp=to_time(t))
                       for o, p, t in self.handovers],
            refusals=list(self.refusals),
        )  # fmt: skip
        msg.header.stamp, msg.header.frame_id = to_time(self.t), "map"
        return msg

    def problem(self, cmd) -> str:
        """Why ``cmd`` names what does not exist (office_sim's CommandRunner.validate)."""
        people = [e.id for e in self.office.entities if e.kind == PERSON]
        objects = [e.id for e in self.office.entities if e.kind == OBJECT]
        if cmd.type not in (0, 1, 2, 3, 4):
            return (
                f"unknown command type {cmd.type} (known: 0 STOP, 1 MOVE_TO, 2 PICK_UP, "
                "3 DELIVER, 4 PUT_DOWN)"
            )
        if cmd.type != RobotCommand.STOP and (cmd.region or cmd.type == RobotCommand.MOVE_TO):
            if cmd.region not in self.office.region_index:
                known = ", ".join(self.office.region_index)
                return (
                    f"unknown region '{cmd.region}' in office '{self.office.name}' "
                    f"(known: {known})"
                )
        if cmd.type == RobotCommand.MOVE_TO and not cmd.duration_s > 0:
            return f"MOVE_TO needs duration_s > 0, got {cmd.duration_s}"
        if cmd.type in HANDLED:
            if not cmd.duration_s >= 0:
                return f"duration_s must be >= 0 (0 = the default timeout), got {cmd.duration_s}"
            if cmd.object_id not in objects:
                return f"unknown object '{cmd.object_id}' (known: {', '.join(objects)})"
        if cmd.type == RobotCommand.DELIVER and cmd.person_id not in people:
            return f"unknown person '{cmd.person_id}' (known: {', '.join(people)})"
        return ""

    def refusal(self, cmd) -> str:
        """Why the robot cannot even try ``cmd`` now (office_sim's CommandRunner._refusal)."""
        if cmd.type == RobotCommand.PICK_UP:
            if cmd.object_id in self.delivered:
                return f"'{cmd.object_id}' was already delivered"
            if cmd.object_id in self.held:
                return f"already holding '{cmd.object_id}'"
            if len(self.held) >= CAPACITY:
                return f"hands full (holding {', '.join(self.held)})"
        if cmd.type in (RobotCommand.DELIVER, RobotCommand.PUT_DOWN):
            if cmd.object_id not in self.held:
                return f"not holding '{cmd.object_id}'"
        return ""

    def command(self, cmd: RobotCommand) -> list[RobotEvent]:
        self.last_command_id = max(self.last_command_id, cmd.command_id)
        if err := self.problem(cmd):
            return [self.event(RobotEvent.FAILED, cmd, err, refused=True)]
        events = []
        if self.running is not None:
            events.append(self.finish(RobotEvent.FAILED, f"preempted by command {cmd.command_id}"))
        if cmd.type == RobotCommand.STOP:
            return events + [self.event(RobotEvent.DONE, cmd)]
        if why := self.refusal(cmd):
            return events + [self.event(RobotEvent.FAILED, cmd, why, refused=True)]
        self.running = run = Running(cmd, self.t)
        if cmd.region:
            goal = self.office.regions[self.office.region_index[cmd.region]].mean
            here = self.pose[:2]
            via = door_path(self.office, room_of(self.office, here), room_of(self.office, goal))
            last = via[-1] if via else here
            gap = float(np.hypot(*(goal - last)))
            stop = goal - (goal - last) * min(1.0, STANDOFF_M / gap) if gap > 1e-9 else last
            run.path, run.face = [*via, stop], goal
        return events + [self.event(RobotEvent.STARTED, cmd)]

    def cancel(self, command_id: int) -> list[RobotEvent]:
        if self.running is None or self.running.cmd.command_id != command_id:
            return []
        return [self.finish(RobotEvent.FAILED, "cancelled by its sender")]

    def finish(self, etype, reason="") -> RobotEvent:
        ev = self.event(etype, self.running.cmd, reason)
        self.running = None
        return ev

    def progress(self) -> Command.Feedback | None:
        run = self.running
        if run is None:
            return None
        c = run.cmd
        limit = c.duration_s if c.type == RobotCommand.MOVE_TO else (c.duration_s or TIMEOUT_S)
        left = path_length([self.pose[:2], *run.path]) if run.path else 0.0
        phase = (Command.Feedback.PHASE_HANDING if run.handling_since is not None
                 else Command.Feedback.PHASE_DRIVING)  # fmt: skip
        elapsed = self.t - run.start
        return Command.Feedback(
            command_id=c.command_id,
            phase=phase,
            distance_left_m=left,
            time_left_s=max(0.0, limit - elapsed),
            elapsed_s=elapsed,
        )

    def step(self) -> list[RobotEvent]:
        """Advance ``STEP_S``: drive, look, hand over; the events the running command ends with."""
        self.t += STEP_S
        run = self.running
        if run is None:
            return []
        c, elapsed = run.cmd, self.t - run.start
        limit = c.duration_s if c.type == RobotCommand.MOVE_TO else (c.duration_s or TIMEOUT_S)
        if elapsed >= limit - 1e-9:
            if c.type == RobotCommand.MOVE_TO:
                return [
                    self.finish(
                        RobotEvent.TIMED_OUT, "duration elapsed before reaching the region"
                    )
                ]
            what = {2: "pick-up", 3: "hand-over", 4: "put-down"}[c.type]
            return [self.finish(RobotEvent.TIMED_OUT, f"{limit:g} s elapsed before the {what}")]
        if elapsed < START_DELAY_S:
            return []
        self.drive(run)
        if run.path:
            return []
        if c.type == RobotCommand.MOVE_TO:
            return [self.finish(RobotEvent.DONE)]
        if run.handling_since is None:
            run.handling_since = self.t
        if self.t - run.handling_since < HANDLING_S - 1e-9:
            return []
        return [self.hand(c)]

    def drive(self, run: Running) -> None:
        budget = SPEED_MPS * STEP_S
        while run.path and budget > 0:
            gap = run.path[0] - self.pose[:2]
            d = float(np.hypot(*gap))
            if d > 1e-9:
                self.pose[2] = math.atan2(gap[1], gap[0])
            if d <= budget:
                self.pose[:2], budget = run.path.pop(0), budget - d
            else:
                self.pose[:2] += gap / d * budget
                budget = 0.0
        if not run.path and run.face is not None:
            gap = run.face - self.pose[:2]
            if np.hypot(*gap) > 1e-6:
                self.pose[2] = math.atan2(gap[1], gap[0])
        for o in self.held:
            self.pos[o] = self.pose[:2].copy()

    def hand(self, c: RobotCommand) -> RobotEvent:
        """Grasp or hand over: the entity must be in the command's region (or within reach).
        Put down: where the robot is."""
        if c.type == RobotCommand.PUT_DOWN:
            self.held.remove(c.object_id)
            self.pos[c.object_id] = self.pose[:2].copy()
            ev = self.finish(RobotEvent.PLACED)
            ev.region = self.region_of(c.object_id)
            return ev
        name = c.object_id if c.type == RobotCommand.PICK_UP else c.person_id
        if c.region and self.region_of(name) != c.region:
            return self.finish(RobotEvent.FAILED, f"'{name}' was not seen in region '{c.region}'")
        if not c.region and np.hypot(*(self.pos[name] - self.pose[:2])) > REACH_M:
            return self.finish(RobotEvent.FAILED, f"'{name}' is not within reach")
        if c.type == RobotCommand.PICK_UP:
            self.held.append(c.object_id)
            return self.finish(RobotEvent.PICKED_UP)
        self.held.remove(c.object_id)
        self.delivered.add(c.object_id)
        self.pos[c.object_id] = self.pos[c.person_id].copy()
        self.handovers.append((c.object_id, c.person_id, self.t))
        return self.finish(RobotEvent.DELIVERED)

    def camera_pose(self) -> np.ndarray:
        x, y, th = self.pose
        return np.array(
            [x + CAMERA.offset_m * math.cos(th), y + CAMERA.offset_m * math.sin(th), th]
        )

    def detections(self, rng: np.random.Generator) -> list[LabelledDetection]:
        """Every entity in the camera's view, in the camera frame (people as range and bearing,
        objects as a position), with a little noise; and one clutter detection of no entity."""
        cx, cy, th = self.camera_pose()
        out = []
        for e in self.office.entities:
            if e.id in self.held or e.id in self.delivered:
                continue
            rel = self.pos[e.id] - (cx, cy)
            rng_m = float(np.hypot(*rel))
            bearing = math.atan2(math.sin(math.atan2(rel[1], rel[0]) - th),
                                 math.cos(math.atan2(rel[1], rel[0]) - th))  # fmt: skip
            if rng_m > CAMERA.range_m or abs(bearing) > CAMERA.fov_rad / 2:
                continue
            if ray_hits_wall(self.office.walls, np.array([cx, cy]), self.pos[e.id]):
                continue
            rng_m += rng.normal(0.0, CAMERA.sigma_m)
            bearing += rng.normal(0.0, CAMERA.sigma_m / max(rng_m, 0.5))
            d = LabelledDetection(label=e.id, score=0.9)
            if e.kind == PERSON:
                d.range_m, d.bearing_rad = rng_m, bearing
            else:
                d.has_position = True
                d.position.x, d.position.y = rng_m * math.cos(bearing), rng_m * math.sin(bearing)
            out.append(d)
        clutter = LabelledDetection(label="chair", score=0.95, range_m=1.0, bearing_rad=0.0)
        return [*out, clutter]


# ------------------------------------------------------------------------------ the node
class StandInRobot(Node):
    """The stand-in robot on the graph (see the module). Owns sim time: a steady wall timer
    runs ``rtf`` sim seconds per wall second in steps of ``STEP_S``; while ``paused`` sim time
    stands (goals, cancels and preemptions are still served, as office_sim serves them while it
    waits), and it goes on from where it stood."""

    def __init__(self, world, *, rtf: float = 4.0, place=None, seed: int = 0, **kwargs):
        super().__init__("stand_in_robot", **kwargs)
        self.world = World(world, place or {})
        self.rng = np.random.default_rng(seed)
        self.rtf, self.steps, self._wall0, self.paused = rtf, 0, None, False
        self.pubs = {name: self.create_publisher(graph.TOPICS[name].msg_class, name,
                                                 graph.TOPICS[name].qos)
                     for name in ("/clock", "/office", "/odom", "/tf", "/tf_static",
                                  "/detections", "/robot/events", "/robot/state")}  # fmt: skip
        self.goals: dict[int, tuple[object, Future]] = {}  # command id -> (goal handle, its end)
        self._ends: dict[bytes, Future] = {}
        self._cancels: list[int] = []
        self.server = ActionServer(
            self, Command, graph.COMMAND_ACTION, execute_callback=self._execute,
            goal_callback=lambda _g: GoalResponse.ACCEPT, cancel_callback=self._on_cancel,
            handle_accepted_callback=self._accepted,
        )  # fmt: skip
        stamp = to_time(0.0)
        self.pubs["/office"].publish(office_msg(world, stamp))
        camera = transform("base_link", "camera_link", stamp=stamp, x=CAMERA.offset_m)
        self.pubs["/tf_static"].publish(TFMessage(transforms=[camera]))
        self.pubs["/robot/state"].publish(self.world.state())
        self.create_timer(0.01, self._tick, clock=Clock(clock_type=ClockType.STEADY_TIME))
        self.get_logger().info(f"stand-in robot in office '{world.office.name}', rtf {rtf}")

    # The command action, office_sim's semantics: each goal starts its command at once, and ends
    # with the event its command ends with (SUCCEEDED, ABORTED, or CANCELED when cancelled).
    def _accepted(self, handle) -> None:
        cmd = handle.request.command
        if (old := self.goals.pop(cmd.command_id, None)) is not None:
            old[1].set_result(None)
        end = self._ends[bytes(handle.goal_id.uuid)] = Future()
        self.goals[cmd.command_id] = (handle, end)
        handle.execute()
        self.publish_events(self.world.command(cmd))

    def _on_cancel(self, handle) -> CancelResponse:
        self._cancels.append(handle.request.command.command_id)
        return CancelResponse.ACCEPT

    async def _execute(self, handle):
        event = await self._ends.pop(bytes(handle.goal_id.uuid))
        if event is None:
            event = RobotEvent(command_id=handle.request.command.command_id,
                               type=RobotEvent.FAILED, reason="superseded")  # fmt: skip
        if handle.is_cancel_requested and event.reason == "cancelled by its sender":
            handle.canceled()
        elif event.type in (RobotEvent.DONE, RobotEvent.PICKED_UP, RobotEvent.DELIVERED) or (
            event.type == RobotEvent.TIMED_OUT and event.command_type == RobotCommand.MOVE_TO
        ):
            handle.succeed()
        else:
            handle.abort()
        return Command.Result(event=event)

    def publish_events(self, events) -> None:
        """Every event on /robot/events (ending its goal), then /robot/state once after them."""
        for ev in events:
            self.pubs["/robot/events"].publish(ev)
            if ev.type in ENDS and (goal := self.goals.pop(ev.command_id, None)) is not None:
                goal[1].set_result(ev)
        if events:
            self.pubs["/robot/state"].publish(self.world.state())

    # Sim time.
    def _tick(self) -> None:
        now = time.monotonic()
        if self._wall0 is None:
            self._wall0 = now
        for cid in self._cancels:
            self.publish_events(self.world.cancel(cid))
        self._cancels = []
        if self.paused:
            self._wall0 = now - self.steps * STEP_S / self.rtf
            return
        due = int((now - self._wall0) * self.rtf / STEP_S) - self.steps
        for _ in range(max(0, min(due, 20))):
            self._step()

    def _step(self) -> None:
        w = self.world
        self.publish_events(w.step())
        self.steps += 1
        stamp = to_time(w.t)
        self.pubs["/clock"].publish(ClockMsg(clock=stamp))
        x, y, th = w.pose
        odom = Odometry(child_frame_id="base_link")
        odom.header.stamp, odom.header.frame_id = stamp, "odom"
        odom.pose.pose.position.x, odom.pose.pose.position.y = float(x), float(y)
        odom.pose.pose.orientation = yaw_quaternion(float(th))
        self.pubs["/odom"].publish(odom)
        self.pubs["/tf"].publish(TFMessage(transforms=[
            transform("map", "odom", stamp=stamp),
            transform("odom", "base_link", stamp=stamp, x=x, y=y, yaw=th),
        ]))  # fmt: skip
        if self.steps % DETECT_EVERY == 0:
            arr = LabelledDetectionArray(detections=w.detections(self.rng))
            arr.header.stamp, arr.header.frame_id = stamp, "camera_link"
            self.pubs["/detections"].publish(arr)
            fb = w.progress()
            if fb is not None and (goal := self.goals.get(fb.command_id)) is not None:
                goal[0].publish_feedback(fb)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--office", required=True, help="an office file (config/offices/*.yaml)")
    ap.add_argument("--objects", default="", help="keep only these objects (comma-separated)")
    ap.add_argument("--place", nargs="*", default=[], help="ENTITY=REGION: where it stands")
    ap.add_argument("--rtf", type=float, default=4.0, help="sim seconds per wall second")
    ap.add_argument("--seed", type=int, default=0, help="the detector's noise")
    a = ap.parse_args(argv)
    world = read_office(a.office, [o for o in a.objects.split(",") if o] or None)
    place = dict(p.split("=", 1) for p in a.place)
    rclpy.init()
    node = StandInRobot(world, rtf=a.rtf, place=place, seed=a.seed)
    try:
        rclpy.spin(node)
    except (KeyboardInterrupt, ExternalShutdownException):
        pass
    finally:
        node.destroy_node()
        rclpy.try_shutdown()


if __name__ == "__main__":
    main()
