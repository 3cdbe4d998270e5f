"""The office family: OfficeMap and OccupancyGrid from the simulator, and core types from them."""

from __future__ import annotations

import numpy as np
from builtin_interfaces.msg import Time
from errand.observation import EntityInfo
from errand_interfaces.msg import (
    Door,
    EntityModel,
    OfficeMap,
    Region,
    RegionEdge,
    Room,
    WallSegment,
)
from errand_spec.codes import PERSON
from geometry_msgs.msg import Point
from nav_msgs.msg import OccupancyGrid

from errand_ros.convert.stamps_frames import MAP_FRAME


def office_msg(world, stamp: Time) -> OfficeMap:
    """The office of an office_sim ``World``: its Office, region graph (edges (a, b,
    distance_m)) and depth camera range -> OfficeMap."""
    office, region_graph = world.office, world.region_graph()
    msg = OfficeMap()
    msg.camera_range_m = float(world.config.depth.range_max_m)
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


def entity_infos(office: OfficeMap) -> list[EntityInfo]:
    return [EntityInfo(e.id, int(e.label), float(e.radius_m)) for e in office.entities]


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


def policy_context(msg):
    """An OfficeMap as errand.policy.spec's PolicyContext: the geometry, and each person's
    region transition model (POUCT's)."""
    from errand.policy.spec import PolicyContext

    _, priors = tracking_models_from_msg(msg)
    kinds = {e.id: e.kind for e in msg.entities}
    return PolicyContext(office_geometry(msg), {e.id: e for e in priors if kinds[e.id] == PERSON})


def office_geometry(msg):
    """An OfficeMap's regions, walls, region graph and camera range as errand.policy's
    OfficeGeometry (the headless runs build the same from the World:
    errand_lab.episode.office_geometry; a test holds the two equal)."""
    from errand.policy.features import OfficeGeometry

    return OfficeGeometry.build(
        [(r.name, (r.mean_x, r.mean_y), np.reshape(r.covariance, (2, 2))) for r in msg.regions],
        [(w.x0, w.y0, w.x1, w.y1) for w in msg.walls],
        [(e.a, e.b, e.distance_m) for e in msg.region_graph],
        camera_range_m=msg.camera_range_m,
    )
