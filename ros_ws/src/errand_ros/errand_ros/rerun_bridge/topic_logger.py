"""Log errand's topics to Rerun: one method per topic, named in the graph table.

Serves the live bridge (rerun_node) and the offline conversion of a bag (``errand rerun BAG``):
both hand each message, with its sim time, to :meth:`RerunLogger.log`. Adding a topic = writing one
``_log_<name>(self, msg)`` method and naming it (``<name>``) in ``errand_ros.graph.TOPICS``.

World entities live under ``world/`` in the map frame (REP-103, z up, metres), viewed top-down in a
3-D view; per-entity region probabilities under ``beliefs/<entity>``, one bar chart an entity.
The colours, the label places and the shipped layout are errand_ros.rerun_bridge.blueprint's.
"""

from __future__ import annotations

import math

import numpy as np
import rerun as rr

from errand_interfaces.msg import RobotCommand, RobotEvent, Task

from errand_ros.convert.stamps_frames import constant_names, quaternion_yaw
from errand_ros.graph import TOPICS
from errand_ros.rerun_bridge.blueprint import office_bounds, palette, region_ellipse
from errand_ros.rerun_bridge.blueprint import room_label_anchor
from errand_ros.rerun_bridge.decision_reasons import reasons

#: The graph topics the bridge logs (those whose graph table entry names a logger).
LOGGED = tuple(name for name, t in TOPICS.items() if t.rerun)

MARKDOWN = rr.MediaType.MARKDOWN
EVENT_NAMES = constant_names(RobotEvent)
COMMAND_NAMES = constant_names(RobotCommand)
TASK_STATUS = {
    v: n.removeprefix("STATUS_").lower().replace("_", " ") for v, n in constant_names(Task).items()
}


#: How the recording stream batches rows into chunks: each entity's rows of two seconds of wall
#: time (or 8 MiB) go out as one chunk. A chunk carries its own schema and index (about 5 kB),
#: so at rerun-sdk's default of 200 ms a recording is mostly overhead and a viewer holds
#: thousands of tiny chunks; the price is that a live viewer sees the graph up to this much late.
BATCHING_TICK_S = 2.0
BATCHING_BYTES = 8 << 20


#: The robot's recent path: a point each PATH_STEP_M of travel, the last PATH_POINTS of them
#: (100 m). Each row holds the whole strip, so a row costs what the strip holds: a path that grew
#: without end would make an hour's recording grow with the square of the distance driven.
PATH_STEP_M = 0.25
PATH_POINTS = 400


def recording(application_id: str = "errand") -> rr.RecordingStream:
    """A recording stream with errand's batching (live bridge and offline conversion alike)."""
    cfg = rr.ChunkBatcherConfig(flush_tick=BATCHING_TICK_S, flush_num_bytes=BATCHING_BYTES)
    return rr.RecordingStream(application_id, batcher_config=cfg)


class RerunLogger:
    """Logs messages to one Rerun recording stream on the ``sim_time`` timeline."""

    def __init__(self, recording: rr.RecordingStream):
        self.rec = recording
        self.path: list[tuple[float, float]] = []
        self.pose = None  # latest robot pose (x, y, yaw)
        self.entity_ids: list[str] = []
        self.colors: dict[str, np.ndarray] = {}
        self.region_names: list[str] = []
        self.counts: dict[str, int] = {}
        self.bounds = None
        self.region_centres: dict[str, tuple[float, float]] = {}
        self.held: list[str] = []
        self.rec.log("world", rr.ViewCoordinates.RIGHT_HAND_Z_UP, static=True)

    def log(self, topic: str, msg, t: float) -> bool:
        """Log ``msg`` of ``topic`` at sim time ``t`` seconds; False for a topic with no logger."""
        entry = TOPICS.get(topic)
        if entry is None or not entry.rerun:
            return False
        self.rec.set_time("sim_time", duration=float(t))
        getattr(self, f"_log_{entry.rerun}")(msg)
        self.counts[topic] = self.counts.get(topic, 0) + 1
        return True

    # ---------------------------------------------------------------- office and map
    def _log_office(self, msg):
        walls = [[[w.x0, w.y0, 0.0], [w.x1, w.y1, 0.0]] for w in msg.walls]
        self.rec.log(
            "world/walls", rr.LineStrips3D(walls, colors=[200, 200, 200], radii=0.05), static=True
        )
        means = np.array([[r.mean_x, r.mean_y] for r in msg.regions]).reshape(-1, 2)
        for room in msg.rooms:
            c = room_label_anchor(np.array([[p.x, p.y] for p in room.polygon]), means)
            self.rec.log(
                f"world/rooms/{room.name}",
                rr.Points3D(
                    [[c[0], c[1], 0.0]], radii=0.01, labels=[room.name], colors=[120, 120, 120]
                ),
                static=True,
            )
        centers, halves, quats, labels = [], [], [], []
        for r in msg.regions:
            half, xyzw = region_ellipse(np.reshape(r.covariance, (2, 2)))
            centers.append([r.mean_x, r.mean_y, 0.0])
            halves.append(half)
            quats.append(rr.Quaternion(xyzw=xyzw))
            labels.append(r.name)
        self.region_names = [r.name for r in msg.regions]
        self.region_centres = {r.name: (r.mean_x, r.mean_y) for r in msg.regions}
        legend = "\n".join(f"{i}: {n}" for i, n in enumerate(self.region_names))
        self.rec.log(
            "beliefs/regions",
            rr.TextDocument(f"Bar i of each entity's chart is region i:\n\n{legend}"),
            static=True,
        )
        self.rec.log(
            "world/regions",
            rr.Ellipsoids3D(
                centers=centers,
                half_sizes=halves,
                quaternions=quats,
                labels=labels,
                colors=[90, 160, 255],
                fill_mode="MajorWireframe",
            ),
            static=True,
        )
        self.entity_ids = [e.id for e in msg.entities]
        self.bounds = office_bounds(msg)
        cols = palette(len(self.entity_ids))
        self.colors = {e: cols[i] for i, e in enumerate(self.entity_ids)}

    def _log_map(self, msg):
        h, w = msg.info.height, msg.info.width
        occ = np.asarray(msg.data, dtype=np.int16).reshape(h, w)
        ij = np.argwhere(occ >= 50)
        res = msg.info.resolution
        xy = np.stack(
            [
                msg.info.origin.position.x + (ij[:, 1] + 0.5) * res,
                msg.info.origin.position.y + (ij[:, 0] + 0.5) * res,
                np.zeros(len(ij)),
            ],
            1,
        )
        self.rec.log("world/map", rr.Points3D(xy, radii=res / 2, colors=[70, 70, 70]), static=True)

    # ---------------------------------------------------------------- robot and sensors
    def _log_odom(self, msg):
        p = msg.pose.pose
        yaw = quaternion_yaw(p.orientation)
        self.pose = (p.position.x, p.position.y, yaw)
        self.rec.log(
            "world/robot",
            rr.Transform3D(
                translation=[p.position.x, p.position.y, 0.0],
                rotation=rr.RotationAxisAngle(axis=[0, 0, 1], radians=yaw),
            ),
        )
        if not self.path:  # the body, once, in the robot's own frame
            self.rec.log(
                "world/robot/body",
                rr.Boxes3D(half_sizes=[[0.2, 0.2, 0.1]], colors=[255, 200, 0]),
                static=True,
            )
            self.rec.log(
                "world/robot/heading",
                rr.Arrows3D(vectors=[[0.4, 0, 0]], colors=[255, 120, 0]),
                static=True,
            )
        if (
            not self.path
            or math.hypot(p.position.x - self.path[-1][0], p.position.y - self.path[-1][1])
            > PATH_STEP_M
        ):
            self.path.append((p.position.x, p.position.y))
            del self.path[:-PATH_POINTS]
            self.rec.log(
                "world/robot_path",
                rr.LineStrips3D(
                    [[[x, y, 0.0] for x, y in self.path]], colors=[255, 200, 0], radii=0.02
                ),
            )

    def _log_scan(self, msg):
        # In the robot's frame (laser_link is base_link's origin): Rerun composes it with the
        # robot's transform at the scan's own time, not with whichever /odom arrived last.
        r = np.asarray(msg.ranges, dtype=float)
        a = msg.angle_min + msg.angle_increment * np.arange(len(r))
        ok = np.isfinite(r)
        pts = np.stack([r[ok] * np.cos(a[ok]), r[ok] * np.sin(a[ok]), np.zeros(ok.sum())], 1)
        self.rec.log("world/robot/laser", rr.Points3D(pts, radii=0.03, colors=[255, 60, 60]))

    def _log_observations(self, msg):
        poly = [[p.x, p.y, 0.02] for p in msg.field_of_view]
        if poly:
            poly.append(poly[0])
        self.rec.log(
            "world/field_of_view", rr.LineStrips3D([poly], colors=[80, 220, 120], radii=0.02)
        )
        pts = [[d.x, d.y, 0.05] for d in msg.detections]
        cols = [self.colors.get(d.entity_id, np.array([255, 255, 255])) for d in msg.detections]
        self.rec.log(
            "world/detections",
            rr.Points3D(
                pts, radii=0.12, colors=cols or None, labels=[d.entity_id for d in msg.detections]
            ),
        )

    # ---------------------------------------------------------------- beliefs and truth
    def _log_beliefs(self, msg):
        # Every entity's particles as one cloud coloured per entity (one row an update, not one
        # per entity), and one chart an entity, bar i region i (the region index names them),
        # in the entity's colour.
        pts, cols = [np.zeros((0, 3))], [np.zeros((0, 3), np.uint8)]
        for b in msg.beliefs:
            col = self.colors.get(b.entity_id, np.array([200, 200, 200]))
            n = len(b.particle_x)
            pts.append(np.stack([np.asarray(b.particle_x, float),
                                 np.asarray(b.particle_y, float), np.zeros(n)], 1))  # fmt: skip
            cols.append(np.tile(np.asarray(col, np.uint8), (n, 1)))
            probs = np.asarray(b.region_probabilities, dtype=np.float32)
            self.rec.log(f"beliefs/{b.entity_id}", rr.BarChart(probs, color=col))
        self.rec.log(
            "world/particles",
            rr.Points3D(np.concatenate(pts), radii=0.04, colors=np.concatenate(cols)),
        )

    def _log_truth(self, msg):
        pts = [[e.pose.x, e.pose.y, 0.1] for e in msg.entities]
        self.rec.log(
            "world/ground_truth",
            rr.Points3D(
                pts,
                radii=0.08,
                labels=[e.id for e in msg.entities],
                colors=[self.colors.get(e.id, np.array([255, 255, 255])) for e in msg.entities]
                or None,
            ),
        )

    # ---------------------------------------------------------------- events, tasks, policy
    def _log_event(self, msg):
        if msg.type == RobotEvent.PICKED_UP and msg.object_id not in self.held:
            self.held.append(msg.object_id)
        elif msg.type in (RobotEvent.DELIVERED, RobotEvent.PLACED) and msg.object_id in self.held:
            self.held.remove(msg.object_id)
        if msg.type in (RobotEvent.PICKED_UP, RobotEvent.DELIVERED, RobotEvent.PLACED):
            self.rec.log(
                "world/robot/holding",
                rr.Points3D([[0.0, 0.0, 0.3]], radii=0.12, labels=[", ".join(self.held) or "-"],
                            colors=[255, 255, 255]),
            )  # fmt: skip
        level = "WARN" if msg.type in (RobotEvent.FAILED, RobotEvent.TIMED_OUT) else "INFO"
        event = EVENT_NAMES.get(msg.type, msg.type)
        what = f"{event} {COMMAND_NAMES.get(msg.command_type, msg.command_type)}"
        detail = " ".join(x for x in (msg.region, msg.object_id, msg.person_id) if x)
        self.rec.log(
            "events",
            rr.TextLog(f"[{msg.command_id}] {what} {detail} {msg.reason}".strip(), level=level),
        )

    def _log_tasks(self, msg):
        rows = ["| id | object | person | priority | status |", "|---|---|---|---|---|"]
        rows += [
            f"| {t.id} | {t.object_id} | {t.person_id} | {t.priority:g} | "
            f"{TASK_STATUS.get(t.status, t.status)} |"
            for t in msg.tasks
        ]
        self.rec.log("tasks", rr.TextDocument("\n".join(rows), media_type=rr.MediaType.MARKDOWN))

    def _log_decision(self, msg):
        for i, c in enumerate(msg.candidates):
            a = c.action
            what = "_".join(x for x in (a.object_id, a.region) if x) or str(i)
            self.rec.log(f"policy/q/{COMMAND_NAMES.get(a.type, a.type)}_{what}", rr.Scalars(c.q))
        ch = msg.chosen
        text = reasons(msg)
        if text is not None:
            self.rec.log("policy/contributions", rr.TextDocument(text, media_type=MARKDOWN))
        target = self.region_centres.get(ch.region)
        if target is not None and self.pose is not None:
            # The chosen target, a line from the robot to the region (thesis Fig. 7.8).
            self.rec.log(
                "world/target",
                rr.LineStrips3D(
                    [[[self.pose[0], self.pose[1], 0.05], [target[0], target[1], 0.05]]],
                    colors=[255, 80, 200],
                    radii=0.04,
                    labels=[f"{COMMAND_NAMES.get(ch.type, ch.type)} {ch.region}"],
                ),
            )
        self.rec.log(
            "policy/chosen",
            rr.TextLog(
                f"{COMMAND_NAMES.get(ch.type, ch.type)} {ch.region} {ch.object_id} {ch.person_id}"
                f"{' (explore)' if msg.explore else ''}  reward {msg.reward:.3f}  "
                f"TD {msg.td_error:.3f}"
            ),
        )
