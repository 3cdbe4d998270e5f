"""Conversions between ROS messages and errand / office_sim core types. No logic beyond copying."""

from __future__ import annotations

import math

import numpy as np
from builtin_interfaces.msg import Time
from errand_interfaces.msg import (
    Belief,
    BeliefArray,
    Detection as DetectionMsg,
    Door,
    EntityModel,
    EntityObservations,
    EntityState,
    EntityStates,
    OfficeMap,
    Region,
    RegionEdge,
    ActionValue,
    PolicyDecision,
    RobotCommand,
    RobotEvent,
    Room,
    Task as TaskMsg,
    TaskQueue as TaskQueueMsg,
    WallSegment,
)
from geometry_msgs.msg import Point, Point32, Pose2D, Quaternion, TransformStamped
from nav_msgs.msg import OccupancyGrid, Odometry
from sensor_msgs.msg import LaserScan

from errand.observation import Detection, EntityInfo, FieldOfView, ObservationModel

MAP_FRAME = "map"
ODOM_FRAME = "odom"
BASE_FRAME = "base_link"
LASER_FRAME = "laser_link"
CAMERA_FRAME = "camera_link"


# ---------------------------------------------------------------- time and geometry
def to_time(t: float) -> Time:
    """Seconds -> builtin_interfaces/Time (exact for multiples of 1 ns)."""
    ns = int(round(t * 1e9))
    return Time(sec=ns // 1_000_000_000, nanosec=ns % 1_000_000_000)


def to_sec(stamp: Time) -> float:
    return stamp.sec + stamp.nanosec * 1e-9


def to_ns(stamp: Time) -> int:
    return stamp.sec * 1_000_000_000 + stamp.nanosec


def constant_names(msg_class) -> dict[int, str]:
    """{value: name} of a message type's constants (``RobotEvent`` -> {0: 'DONE', ...})."""
    meta = vars(type(msg_class))
    return {getattr(msg_class, n): n for n, v in meta.items() if isinstance(v, property)}


def yaw_quaternion(yaw: float) -> Quaternion:
    return Quaternion(x=0.0, y=0.0, z=math.sin(yaw / 2), w=math.cos(yaw / 2))


def quaternion_yaw(q: Quaternion) -> float:
    return math.atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z))


def compose(pose: np.ndarray, offset: np.ndarray) -> np.ndarray:
    """Pose (x, y, th) composed with an offset (dx, dy, dth) in its own frame."""
    x, y, th = pose
    dx, dy, dth = offset
    return np.array(
        [
            x + dx * math.cos(th) - dy * math.sin(th),
            y + dx * math.sin(th) + dy * math.cos(th),
            math.atan2(math.sin(th + dth), math.cos(th + dth)),
        ]
    )


def transform(
    parent: str, child: str, x: float, y: float, yaw: float, stamp: Time
) -> TransformStamped:
    tf = TransformStamped()
    tf.header.stamp = stamp
    tf.header.frame_id = parent
    tf.child_frame_id = child
    tf.transform.translation.x = float(x)
    tf.transform.translation.y = float(y)
    tf.transform.rotation = yaw_quaternion(float(yaw))
    return tf


# ---------------------------------------------------------------- simulator -> messages
def office_msg(office, region_graph, stamp: Time) -> OfficeMap:
    """office_sim Office (+ region graph edges (a, b, distance_m)) -> OfficeMap."""
    msg = OfficeMap()
    msg.header.stamp = stamp
    msg.header.frame_id = MAP_FRAME
    msg.name = office.name
    msg.walls = [
        WallSegment(x0=float(a), y0=float(b), x1=float(c), y1=float(d))
        for a, b, c, d in office.walls
    ]
    msg.rooms = [
        Room(name=r.name, polygon=[Point(x=float(x), y=float(y)) for x, y in r.polygon])
        for r in office.rooms
    ]
    msg.doors = [
        Door(
            name=d.name,
            room_a=d.rooms[0],
            room_b=d.rooms[1],
            x0=float(d.segment[0]),
            y0=float(d.segment[1]),
            x1=float(d.segment[2]),
            y1=float(d.segment[3]),
        )
        for d in office.doors
    ]
    msg.regions = [
        Region(
            name=r.name,
            room=r.room,
            mean_x=float(r.mean[0]),
            mean_y=float(r.mean[1]),
            covariance=[float(v) for v in r.covariance.ravel()],
        )
        for r in office.regions
    ]
    msg.region_graph = [
        RegionEdge(a=int(a), b=int(b), distance_m=float(d)) for a, b, d in region_graph
    ]
    msg.entities = [
        EntityModel(
            id=e.id,
            kind=e.kind,
            label=e.label,
            radius_m=float(e.radius_m),
            region_prior=[float(v) for v in e.prior],
            transition_matrix=[float(v) for v in e.transition.ravel()],
            transition_period_s=float(e.transition_period_s),
        )
        for e in office.entities
    ]
    return msg


def occupancy_grid_msg(grid, stamp: Time) -> OccupancyGrid:
    msg = OccupancyGrid()
    msg.header.stamp = stamp
    msg.header.frame_id = MAP_FRAME
    msg.info.map_load_time = stamp
    msg.info.resolution = float(grid.resolution)
    h, w = grid.shape
    msg.info.width, msg.info.height = int(w), int(h)
    msg.info.origin.position.x = float(grid.origin_x)
    msg.info.origin.position.y = float(grid.origin_y)
    msg.info.origin.orientation.w = 1.0
    msg.data = np.where(grid.occupied, 100, 0).astype(np.int8).ravel().tolist()
    return msg


def laser_scan_msg(
    config,
    ranges: np.ndarray,
    stamp: Time,
    frame: str,
    scan_period_s: float,
    intensities: np.ndarray | None = None,
) -> LaserScan:
    """A fully filled LaserScan, beams counter-clockwise from angle_min (REP-103)."""
    msg = LaserScan()
    msg.header.stamp = stamp
    msg.header.frame_id = frame
    msg.angle_min = float(config.angle_min_rad)
    msg.angle_max = float(config.angle_max_rad)
    msg.angle_increment = float(config.angle_increment_rad)
    msg.time_increment = 0.0  # all beams at once
    msg.scan_time = float(scan_period_s)
    msg.range_min = float(config.range_min_m)
    msg.range_max = float(config.range_max_m)
    msg.ranges = np.asarray(ranges, dtype=np.float32).tolist()
    if intensities is not None:
        msg.intensities = np.asarray(intensities, dtype=np.float32).tolist()
    else:
        msg.intensities = [0.0] * len(ranges)
    return msg


def odometry_msg(pose: np.ndarray, twist: tuple[float, float], stamp: Time) -> Odometry:
    msg = Odometry()
    msg.header.stamp = stamp
    msg.header.frame_id = ODOM_FRAME
    msg.child_frame_id = BASE_FRAME
    msg.pose.pose.position.x = float(pose[0])
    msg.pose.pose.position.y = float(pose[1])
    msg.pose.pose.orientation = yaw_quaternion(float(pose[2]))
    # Ideal odometry: small, fixed covariances (x, y, yaw).
    cov = np.zeros((6, 6))
    cov[0, 0] = cov[1, 1] = 1e-4
    cov[2, 2] = cov[3, 3] = cov[4, 4] = 1e6  # unused dimensions of a planar robot
    cov[5, 5] = 1e-4
    msg.pose.covariance = cov.ravel().tolist()
    msg.twist.twist.linear.x = float(twist[0])
    msg.twist.twist.angular.z = float(twist[1])
    msg.twist.covariance = cov.ravel().tolist()
    return msg


def entity_states_msg(truths, stamp: Time) -> EntityStates:
    msg = EntityStates()
    msg.header.stamp = stamp
    msg.header.frame_id = MAP_FRAME
    msg.entities = [
        EntityState(
            id=e.id,
            kind=e.kind,
            pose=Pose2D(x=float(e.x), y=float(e.y), theta=0.0),
            region=e.region,
            held=e.held,
            delivered=e.delivered,
        )
        for e in truths
    ]
    return msg


def command_from_msg(msg: RobotCommand):
    from office_sim.commands import Command  # the sim node's core type

    return Command(
        type=int(msg.type),
        command_id=int(msg.command_id),
        region=msg.region,
        duration_s=float(msg.duration_s),
        object_id=msg.object_id,
        person_id=msg.person_id,
        task_id=int(msg.task_id),
    )


def event_msg(ev) -> RobotEvent:
    msg = RobotEvent()
    msg.header.stamp = to_time(ev.t)
    msg.header.frame_id = MAP_FRAME
    msg.command_id = int(ev.command_id)
    msg.command_type = int(ev.command_type)
    msg.type = int(ev.type)
    msg.region = ev.region
    msg.object_id = ev.object_id
    msg.person_id = ev.person_id
    msg.task_id = int(ev.task_id)
    msg.reason = ev.reason
    msg.elapsed_s = float(ev.elapsed_s)
    return msg


# ---------------------------------------------------------------- observation model
def entity_infos(office: OfficeMap) -> list[EntityInfo]:
    return [EntityInfo(e.id, int(e.label), float(e.radius_m)) for e in office.entities]


def observations_msg(
    detections: list[Detection],
    fov: FieldOfView,
    robot_pose: np.ndarray,
    range_max: float,
    model: ObservationModel,
    stamp: Time,
) -> EntityObservations:
    msg = EntityObservations()
    msg.header.stamp = stamp
    msg.header.frame_id = MAP_FRAME
    msg.robot_pose = Pose2D(
        x=float(robot_pose[0]), y=float(robot_pose[1]), theta=float(robot_pose[2])
    )
    msg.sensor_pose = Pose2D(x=fov.x, y=fov.y, theta=fov.heading)
    msg.angle_min = float(fov.angle_min)
    msg.angle_increment = float(fov.angle_increment)
    msg.range_max_m = float(range_max)
    msg.visible_ranges = fov.visible.astype(np.float32).tolist()
    msg.field_of_view = [Point32(x=float(x), y=float(y), z=0.0) for x, y in fov.polygon()]
    msg.detections = [
        DetectionMsg(
            entity_id=d.entity_id,
            label=d.label,
            x=d.x,
            y=d.y,
            covariance=[float(v) for v in np.ravel(d.covariance)],
            range_m=d.range_m,
            bearing_rad=d.bearing_rad,
        )
        for d in detections
    ]
    msg.sigma_along_m = model.sigma_along_m
    msg.sigma_across_m = model.sigma_across_m
    msg.miss_probability = model.miss_probability
    msg.false_positive_rate = model.false_positive_rate
    return msg


def fov_from_msg(msg: EntityObservations) -> FieldOfView:
    return FieldOfView(
        msg.sensor_pose.x,
        msg.sensor_pose.y,
        msg.sensor_pose.theta,
        msg.angle_min,
        msg.angle_increment,
        np.asarray(msg.visible_ranges, dtype=float),
    )


def model_from_msg(msg: EntityObservations) -> ObservationModel:
    return ObservationModel(
        msg.sigma_along_m, msg.sigma_across_m, msg.miss_probability, msg.false_positive_rate
    )


# ---------------------------------------------------------------- tracker
def tracking_models_from_msg(office: OfficeMap):
    """OfficeMap -> (RegionSet, [EntityPrior]), by errand.tracking.tracking_models."""
    from errand.tracking import tracking_models

    return tracking_models(
        [(r.name, (r.mean_x, r.mean_y), r.covariance) for r in office.regions],
        [
            (e.id, e.region_prior, e.transition_matrix, e.transition_period_s)
            for e in office.entities
        ],
    )


def detection_from_msg(d: DetectionMsg) -> Detection:
    return Detection(
        d.entity_id,
        int(d.label),
        float(d.x),
        float(d.y),
        np.reshape(np.asarray(d.covariance, dtype=float), (2, 2)),
        float(d.range_m),
        float(d.bearing_rad),
    )


def tracker_observation(msg: EntityObservations):
    """EntityObservations -> errand.tracking.TrackerObservation."""
    from errand.tracking import TrackerObservation

    return TrackerObservation(
        to_sec(msg.header.stamp),
        fov_from_msg(msg),
        _checked_model(msg),
        tuple(detection_from_msg(d) for d in msg.detections),
    )


def _checked_model(msg: EntityObservations) -> ObservationModel:
    """The message's observation model; ValueError (with the values) when out of range or NaN."""
    try:
        return model_from_msg(msg)
    except ValueError as exc:
        raise ValueError(f"observation model rejected: {exc}") from None


def belief_array_msg(
    stamp: Time,
    newest: Time,
    lag: int,
    ids,
    names,
    probabilities,
    subsample=None,
    last_seen=None,
    held=None,
    delivered=None,
) -> BeliefArray:
    """Beliefs of every entity: probabilities (E, R); subsample = (xy (E, n, 2), region (E, n),
    weight (E, n)) or None; last_seen (E,) seconds, NaN = never; held, delivered (E,) bool."""
    msg = BeliefArray()
    msg.header.stamp = stamp
    msg.header.frame_id = MAP_FRAME
    msg.lag = int(lag)
    msg.observation_stamp = newest
    for e, eid in enumerate(ids):
        b = Belief()
        b.entity_id = eid
        p = np.asarray(probabilities[e], dtype=float)
        b.region_probabilities = p.tolist()
        b.most_likely_region_index = int(np.argmax(p))
        b.most_likely_region = names[b.most_likely_region_index]
        if subsample is not None:
            xy, reg, w = subsample
            b.particle_x = xy[e, :, 0].astype(np.float32).tolist()
            b.particle_y = xy[e, :, 1].astype(np.float32).tolist()
            b.particle_region = reg[e].astype(np.uint32).tolist()
            b.particle_weight = w[e].astype(np.float32).tolist()
        if last_seen is not None and np.isfinite(last_seen[e]):
            b.last_seen = to_time(float(last_seen[e]))
        b.held = bool(held[e]) if held is not None else False
        b.delivered = bool(delivered[e]) if delivered is not None else False
        msg.beliefs.append(b)
    return msg


# ---------------------------------------------------------------- tasks
def task_queue_msg(tasks, stamp: Time) -> TaskQueueMsg:
    """errand.tasks tasks (in order of acceptance) -> TaskQueue; times of 0 stay unset."""
    msg = TaskQueueMsg()
    msg.header.stamp = stamp
    msg.header.frame_id = MAP_FRAME
    msg.tasks = [
        TaskMsg(
            id=int(t.id),
            object_id=t.object_id,
            person_id=t.person_id,
            priority=float(t.priority),
            status=int(t.status),
            created=to_time(t.created_s),
            picked_up=to_time(t.picked_up_s),
            finished=to_time(t.finished_s),
            reason=t.reason,
        )
        for t in tasks
    ]
    return msg


def task_views(msg: TaskQueueMsg):
    """The open tasks of a TaskQueue as errand.policy TaskViews."""
    from errand.policy import TaskView
    from errand.tasks import OPEN, PICKED_UP

    return tuple(
        TaskView(int(t.id), t.object_id, t.person_id, float(t.priority), t.status == PICKED_UP)
        for t in msg.tasks
        if t.status in OPEN
    )


# ---------------------------------------------------------------- policy
def command_msg(action, stamp: Time) -> RobotCommand:
    """errand.policy Action -> RobotCommand."""
    msg = RobotCommand()
    msg.header.stamp = stamp
    msg.command_id = int(action.command_id)
    msg.type = int(action.type)
    msg.region = action.region
    msg.duration_s = float(action.duration_s)
    msg.object_id = action.object_id
    msg.person_id = action.person_id
    msg.task_id = int(action.task_id)
    return msg


def decision_msg(decision, stamp: Time) -> PolicyDecision:
    """errand.policy Decision -> PolicyDecision (every candidate with its score as q)."""
    msg = PolicyDecision()
    msg.header.stamp = stamp
    per = decision.contributions.get("values") if decision.contributions else None
    msg.candidates = [
        ActionValue(
            action=command_msg(a, stamp),
            q=float(q),
            contributions=[float(x) for x in per[i]] if per is not None else [],
        )
        for i, (a, q) in enumerate(zip(decision.candidates, decision.scores))
    ]
    if per is not None:
        msg.feature_names = list(decision.contributions["names"])
    msg.chosen_index = int(decision.chosen_index)
    msg.chosen = command_msg(decision.chosen, stamp)
    msg.explore = bool(decision.explore)
    msg.reward = float(decision.reward)
    msg.td_error = float(decision.td_error)
    msg.elapsed_s = float(decision.elapsed_s)
    return msg


def beliefs_dict(msg) -> dict:
    """A BeliefArray as {entity: P(region)}."""
    return {b.entity_id: np.asarray(b.region_probabilities) for b in msg.beliefs}


def office_geometry(msg):
    """An OfficeMap's regions, walls and region graph as errand.policy's OfficeGeometry."""
    from errand.policy.features import OfficeGeometry

    return OfficeGeometry.build(
        [(r.name, (r.mean_x, r.mean_y), np.reshape(r.covariance, (2, 2))) for r in msg.regions],
        [(w.x0, w.y0, w.x1, w.y1) for w in msg.walls],
        [(e.a, e.b, e.distance_m) for e in msg.region_graph],
    )
