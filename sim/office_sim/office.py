"""Office description: walls, rooms, doors, regions, people and objects, loaded from YAML.

An office file (``config/offices/<name>.yaml``) looks like::

    name: default
    walls:                      # segments [x0, y0, x1, y1], metres, map frame
      - [0, 0, 25, 0]
    rooms:                      # simple polygons, vertices in order
      - {name: lab, polygon: [[0, 2], [5, 2], [5, 8], [0, 8]]}
    doors:                      # the gap in the walls between two rooms
      - {name: lab_door, rooms: [lab, corridor], segment: [2, 2, 3, 2]}
    regions:                    # 2-D Gaussians inside one room
      - {name: lab_desk, room: lab, mean: [1.5, 6.5], covariance: [[0.1, 0], [0, 0.1]]}
    people:
      - id: alice
        prior: {lab_desk: 0.8, kitchen_table: 0.2}
        transitions:            # P(leave region i for region j) per period_s; the rest stays
          period_s: 1.0
          from: {lab_desk: {kitchen_table: 0.01}}
    objects:
      - {id: mug, prior: {kitchen_table: 1.0}}
    robot: {start: [12.5, 1.0, 0.0]}

Every problem is reported as :class:`OfficeError` naming the file, the key and the reason.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import yaml
from errand_spec.codes import OBJECT, PERSON

#: Distance within which a door endpoint counts as touching a wall, metres.
DOOR_TOLERANCE_M = 0.02
#: The largest coordinate, metres, and the largest variance of a region, square metres, an office
#: may have: 10 km and a 100 m standard deviation hold every building, and keep the geometry's
#: arithmetic (squares, determinants) far from overflow.
MAX_COORD_M = 1.0e4
MAX_VARIANCE_M2 = 1.0e4


class OfficeError(ValueError):
    """A malformed office or scenario file: says which file, which key and why."""

    def __init__(self, source: str, key: str, reason: str):
        self.source, self.key, self.reason = source, key, reason
        super().__init__(f"{source}: {key}: {reason}")


@dataclass(frozen=True)
class Room:
    name: str
    polygon: np.ndarray  # (V, 2) metres

    def contains(self, xy: np.ndarray) -> np.ndarray:
        """Point-in-polygon (even-odd rule) for points ``xy`` of shape (..., 2)."""
        return points_in_polygon(xy, self.polygon)


@dataclass(frozen=True)
class Door:
    name: str
    rooms: tuple[str, str]
    segment: np.ndarray  # (4,) x0, y0, x1, y1

    @property
    def centre(self) -> np.ndarray:
        return 0.5 * (self.segment[:2] + self.segment[2:])


@dataclass(frozen=True)
class Region:
    name: str
    room: str
    mean: np.ndarray  # (2,)
    covariance: np.ndarray  # (2, 2)


@dataclass(frozen=True)
class EntitySpec:
    """A person or an object and its prior model (thesis 7.2.2)."""

    id: str
    kind: int  # PERSON or OBJECT
    label: int  # depth-camera label, >= 1
    radius_m: float
    prior: np.ndarray  # (R,) over Office.regions
    transition: np.ndarray  # (R, R) per transition_period_s; identity for objects
    transition_period_s: float


@dataclass(frozen=True)
class Office:
    name: str
    source: str
    walls: np.ndarray  # (W, 4)
    rooms: tuple[Room, ...]
    doors: tuple[Door, ...]
    regions: tuple[Region, ...]
    entities: tuple[EntitySpec, ...]
    robot_start: np.ndarray  # (3,) x, y, theta
    region_index: dict = field(default_factory=dict)

    @property
    def people(self) -> tuple[EntitySpec, ...]:
        return tuple(e for e in self.entities if e.kind == PERSON)

    @property
    def objects(self) -> tuple[EntitySpec, ...]:
        return tuple(e for e in self.entities if e.kind == OBJECT)

    def entity(self, entity_id: str) -> EntitySpec:
        for e in self.entities:
            if e.id == entity_id:
                return e
        raise KeyError(entity_id)

    def room_of(self, name: str) -> Room:
        for r in self.rooms:
            if r.name == name:
                return r
        raise KeyError(name)

    def bounds(self) -> tuple[float, float, float, float]:
        """(xmin, ymin, xmax, ymax) of the walls, metres."""
        xs = self.walls[:, [0, 2]]
        ys = self.walls[:, [1, 3]]
        return float(xs.min()), float(ys.min()), float(xs.max()), float(ys.max())


def points_in_polygon(xy: np.ndarray, polygon: np.ndarray) -> np.ndarray:
    """Even-odd point-in-polygon test, vectorised over points of shape (..., 2)."""
    xy = np.asarray(xy, dtype=float)
    x, y = xy[..., 0, None], xy[..., 1, None]
    px, py = polygon[:, 0], polygon[:, 1]
    qx, qy = np.roll(px, -1), np.roll(py, -1)
    crosses = (py > y) != (qy > y)
    with np.errstate(divide="ignore", invalid="ignore"):
        x_int = px + (y - py) * (qx - px) / (qy - py)
    return np.count_nonzero(crosses & (x < x_int), axis=-1) % 2 == 1


def point_segment_distance(p: np.ndarray, seg: np.ndarray) -> np.ndarray:
    """Distance from point ``p`` (2,) to each segment of ``seg`` (S, 4)."""
    a, b = seg[:, :2], seg[:, 2:]
    ab = b - a
    denom = np.maximum(np.einsum("ij,ij->i", ab, ab), 1e-300)
    s = np.clip(np.einsum("ij,ij->i", p - a, ab) / denom, 0.0, 1.0)
    return np.linalg.norm(a + s[:, None] * ab - p, axis=1)


def numbers(source, key, value, length=None, limit=MAX_COORD_M):
    """``value`` as a float array: a list of numbers (or of lists of numbers), each finite and
    within +-``limit``."""
    if not isinstance(value, (list, tuple)):
        raise OfficeError(source, key, f"expected a list, got {type(value).__name__}")
    if length is not None and len(value) != length:
        raise OfficeError(source, key, f"expected {length} numbers, got {len(value)}")
    if any(isinstance(v, bool) for v in np.ravel(np.asarray(value, dtype=object))):
        raise OfficeError(source, key, "expected numbers, got true/false")
    try:
        arr = np.asarray(value, dtype=float)
    except (TypeError, ValueError, OverflowError) as exc:
        raise OfficeError(source, key, f"expected numbers ({exc})") from None
    if not np.all(np.isfinite(arr)):
        raise OfficeError(source, key, "values must be finite")
    if arr.size and np.abs(arr).max() > limit:
        raise OfficeError(source, key, f"{np.abs(arr).max():g} is beyond +-{limit:g}")
    return arr


def finite(x) -> bool:
    """``x`` is a real number (not a bool) that a float holds finite (a 400-digit integer does
    not: float() overflows)."""
    if isinstance(x, bool) or not isinstance(x, (int, float)):
        return False
    try:
        return np.isfinite(float(x))
    except OverflowError:
        return False


def _list(source, key, value) -> list:
    """A section's list (absent: empty)."""
    if value is None:
        return []
    if not isinstance(value, list):
        raise OfficeError(source, key, f"expected a list, got {type(value).__name__}")
    return value


def _name(source, key, value):
    if not isinstance(value, str) or not value:
        raise OfficeError(source, key, "expected a non-empty string")
    return value


def _distribution(source, key, value, region_index):
    if not isinstance(value, dict) or not value:
        raise OfficeError(source, key, "expected a mapping {region: probability}")
    p = np.zeros(len(region_index))
    for region, prob in value.items():
        if region not in region_index:
            raise OfficeError(
                source,
                f"{key}.{region}",
                f"unknown region '{region}' (known: {', '.join(region_index)})",
            )
        if not finite(prob) or not 0.0 <= prob <= 1.0:
            raise OfficeError(
                source, f"{key}.{region}", f"probability must be in [0, 1], got {prob}"
            )
        p[region_index[region]] = prob
    if abs(p.sum() - 1.0) > 1e-6:
        raise OfficeError(source, key, f"probabilities sum to {p.sum():.6g}, not 1")
    return p


def _transitions(source, key, value, region_index):
    n = len(region_index)
    if value is None:
        return np.eye(n), 1.0
    if not isinstance(value, dict):
        raise OfficeError(source, key, "expected a mapping with period_s and from")
    period = value.get("period_s", 1.0)
    if not finite(period) or not period > 0:
        raise OfficeError(source, f"{key}.period_s", f"must be > 0, got {period}")
    matrix = np.zeros((n, n))
    rows = value.get("from", {}) or {}
    if not isinstance(rows, dict):
        raise OfficeError(
            source, f"{key}.from", "expected a mapping {region: {region: probability}}"
        )
    for src, row in rows.items():
        if src not in region_index:
            raise OfficeError(
                source,
                f"{key}.from.{src}",
                f"unknown region '{src}' (known: {', '.join(region_index)})",
            )
        if not isinstance(row, dict):
            raise OfficeError(
                source, f"{key}.from.{src}", "expected a mapping {region: probability}"
            )
        i = region_index[src]
        for dst, prob in row.items():
            k = f"{key}.from.{src}.{dst}"
            if dst not in region_index:
                raise OfficeError(
                    source, k, f"unknown region '{dst}' (known: {', '.join(region_index)})"
                )
            if dst == src:
                raise OfficeError(
                    source, k, "list only moves to other regions; staying is the rest"
                )
            if not finite(prob) or not 0.0 <= prob <= 1.0:
                raise OfficeError(source, k, f"probability must be in [0, 1], got {prob}")
            matrix[i, region_index[dst]] = prob
        if matrix[i].sum() > 1.0 + 1e-9:
            raise OfficeError(
                source,
                f"{key}.from.{src}",
                f"leaving probabilities sum to {matrix[i].sum():.6g} > 1",
            )
    matrix[np.arange(n), np.arange(n)] = 1.0 - matrix.sum(axis=1)
    return matrix, float(period)


def parse_office(data: dict, source: str = "<office>") -> Office:
    """Validate an office mapping (as read from YAML) and build an :class:`Office`, one section
    parser after the other (each raises :class:`OfficeError` naming its key)."""
    if not isinstance(data, dict):
        raise OfficeError(source, "<top>", "expected a mapping")
    for required in ("name", "walls", "rooms", "regions"):
        if required not in data:
            raise OfficeError(source, required, "missing")
    name = _name(source, "name", data["name"])
    walls = _parse_walls(source, data["walls"])
    rooms = _parse_rooms(source, data["rooms"])
    doors = _parse_doors(source, data.get("doors"), rooms, walls)
    regions = _parse_regions(source, data["regions"], rooms)
    region_index = {r.name: i for i, r in enumerate(regions)}
    entities = _parse_entities(source, data, region_index)
    start = _parse_robot(source, data.get("robot"), regions, rooms)
    return Office(name, source, walls, rooms, doors, regions, entities, start, region_index)


def _parse_walls(source, walls_raw) -> np.ndarray:
    if not isinstance(walls_raw, list) or not walls_raw:
        raise OfficeError(source, "walls", "expected a non-empty list of [x0, y0, x1, y1]")
    walls = np.stack([numbers(source, f"walls[{i}]", w, 4) for i, w in enumerate(walls_raw)])
    lengths = np.hypot(walls[:, 2] - walls[:, 0], walls[:, 3] - walls[:, 1])
    if np.any(lengths <= 1e-9):
        raise OfficeError(source, f"walls[{int(np.argmin(lengths))}]", "zero-length wall")
    return walls


def _parse_rooms(source, rooms_raw) -> tuple[Room, ...]:
    rooms = []
    for i, r in enumerate(_list(source, "rooms", rooms_raw)):
        key = f"rooms[{i}]"
        if not isinstance(r, dict):
            raise OfficeError(source, key, "expected a mapping with name and polygon")
        rname = _name(source, f"{key}.name", r.get("name"))
        poly = numbers(source, f"rooms.{rname}.polygon", r.get("polygon"))
        if poly.ndim != 2 or poly.shape[1] != 2 or len(poly) < 3:
            raise OfficeError(
                source, f"rooms.{rname}.polygon", "expected at least 3 [x, y] vertices"
            )
        if any(x.name == rname for x in rooms):
            raise OfficeError(source, f"rooms.{rname}", "duplicate room name")
        rooms.append(Room(rname, poly))
    if not rooms:
        raise OfficeError(source, "rooms", "at least one room is needed")
    return tuple(rooms)


def _known_room(source, key, name, rooms) -> str:
    names = [r.name for r in rooms]
    if name not in names:
        raise OfficeError(source, key, f"unknown room '{name}' (known: {', '.join(names)})")
    return name


def _parse_doors(source, doors_raw, rooms, walls) -> tuple[Door, ...]:
    doors = []
    for i, d in enumerate(_list(source, "doors", doors_raw)):
        key = f"doors[{i}]"
        if not isinstance(d, dict):
            raise OfficeError(source, key, "expected a mapping with name, rooms and segment")
        key = f"doors.{_name(source, f'{key}.name', d.get('name'))}"
        pair = d.get("rooms")
        if not isinstance(pair, list) or len(pair) != 2:
            raise OfficeError(source, f"{key}.rooms", "expected two room names")
        for rn in pair:
            _known_room(source, f"{key}.rooms", rn, rooms)
        seg = numbers(source, f"{key}.segment", d.get("segment"), 4)
        # A door is a gap in a wall line: each end touches a wall, and the gap itself is open.
        for end, p in (("start", seg[:2]), ("end", seg[2:])):
            dist = point_segment_distance(p, walls).min()
            if dist > DOOR_TOLERANCE_M:
                raise OfficeError(
                    source,
                    f"{key}.segment",
                    f"door {end} ({p[0]:g}, {p[1]:g}) is off the walls "
                    f"(nearest wall {dist:.3g} m away)",
                )
        mid = 0.5 * (seg[:2] + seg[2:])
        if point_segment_distance(mid, walls).min() < DOOR_TOLERANCE_M:
            raise OfficeError(
                source, f"{key}.segment", "a wall blocks the door (no gap in the walls)"
            )
        doors.append(Door(d["name"], (pair[0], pair[1]), seg))
    return tuple(doors)


def _parse_regions(source, regions_raw, rooms) -> tuple[Region, ...]:
    regions = []
    for i, r in enumerate(_list(source, "regions", regions_raw)):
        key = f"regions[{i}]"
        if not isinstance(r, dict):
            raise OfficeError(
                source, key, "expected a mapping with name, room, mean and covariance"
            )
        rname = _name(source, f"{key}.name", r.get("name"))
        key = f"regions.{rname}"
        if any(x.name == rname for x in regions):
            raise OfficeError(source, key, "duplicate region name")
        room = _known_room(source, f"{key}.room", r.get("room"), rooms)
        mean = numbers(source, f"{key}.mean", r.get("mean"), 2)
        cov = numbers(source, f"{key}.covariance", r.get("covariance"), limit=MAX_VARIANCE_M2)
        if cov.shape != (2, 2):
            raise OfficeError(source, f"{key}.covariance", "expected [[xx, xy], [yx, yy]]")
        if not np.allclose(cov, cov.T):
            raise OfficeError(source, f"{key}.covariance", "not symmetric")
        if np.linalg.eigvalsh(cov).min() <= 0:
            raise OfficeError(source, f"{key}.covariance", "not positive definite")
        if not next(x for x in rooms if x.name == room).contains(mean):
            raise OfficeError(
                source, f"{key}.mean", f"({mean[0]:g}, {mean[1]:g}) is outside its room '{room}'"
            )
        regions.append(Region(rname, room, mean, cov))
    if not regions:
        raise OfficeError(source, "regions", "at least one region is needed")
    return tuple(regions)


def _parse_entities(source, data, region_index) -> tuple[EntitySpec, ...]:
    """People, then objects; depth-camera labels 1, 2, ... in that order."""
    entities = []
    for kind, section in ((PERSON, "people"), (OBJECT, "objects")):
        for i, e in enumerate(_list(source, section, data.get(section))):
            key = f"{section}[{i}]"
            if not isinstance(e, dict):
                raise OfficeError(source, key, "expected a mapping with id and prior")
            eid = _name(source, f"{key}.id", e.get("id"))
            key = f"{section}.{eid}"
            if any(x.id == eid for x in entities):
                raise OfficeError(source, key, "duplicate entity id")
            prior = _distribution(source, f"{key}.prior", e.get("prior"), region_index)
            radius = e.get("radius_m", 0.25 if kind == PERSON else 0.1)
            if not finite(radius) or not 0.01 <= radius <= 1.0:
                raise OfficeError(
                    source, f"{key}.radius_m", f"must be in [0.01, 1.0], got {radius}"
                )
            if kind == OBJECT and "transitions" in e:
                raise OfficeError(source, f"{key}.transitions", "objects move only when carried")
            trans, period = _transitions(
                source, f"{key}.transitions", e.get("transitions"), region_index
            )
            label = len(entities) + 1
            entities.append(EntitySpec(eid, kind, label, float(radius), prior, trans, period))
    return tuple(entities)


def _parse_robot(source, robot, regions, rooms) -> np.ndarray:
    robot = robot or {}
    if not isinstance(robot, dict):
        raise OfficeError(source, "robot", "expected a mapping {start: [x, y, theta]}")
    start = numbers(source, "robot.start", robot.get("start", [*regions[0].mean, 0.0]), 3)
    if not any(r.contains(start[:2]) for r in rooms):
        raise OfficeError(source, "robot.start", "outside every room")
    return start


def read_yaml(path: str | Path):
    """The YAML document at ``path``; :class:`OfficeError` for a missing file or invalid YAML."""
    path = Path(path)
    try:
        return yaml.safe_load(path.read_text())
    except FileNotFoundError:
        raise OfficeError(str(path), "<file>", "no such file") from None
    except (OSError, UnicodeDecodeError) as exc:  # a directory, no permission, not text
        raise OfficeError(str(path), "<file>", f"cannot be read: {exc}") from None
    except yaml.YAMLError as exc:
        raise OfficeError(str(path), "<yaml>", f"not valid YAML: {exc}") from None


def load_office(path: str | Path) -> Office:
    """Read and validate an office YAML file; raises :class:`OfficeError`."""
    return parse_office(read_yaml(path), str(path))


def office_path(name_or_path: str, config_dir: str | Path) -> Path:
    """Resolve an office name (``default``) or a path to its YAML file."""
    p = Path(name_or_path)
    if p.suffix in (".yaml", ".yml"):
        return p
    return Path(config_dir) / "offices" / f"{name_or_path}.yaml"
