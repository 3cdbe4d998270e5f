"""Generated offices: random layouts of the shipped offices' kind, so that a policy trained on many
maps does not learn one (``./errand train policy``).

``generate_office(seed, layout)`` gives an office mapping (the YAML form of
``config/offices/*.yaml``), checked by the same parser as the shipped ones. Layouts:

- ``corridor`` (the default): a corridor 2 m deep along the south wall and three to six rooms north
  of it (4-6 m wide, 5-7 m deep), a 1 m door from each room into the corridor, one corridor
  region per room;
- ``two_sided``: a corridor 2 m deep across the middle of a 14-30 m wide office, two to five rooms
  on each side (4.5-6.5 m deep, about 3.5 m wide at least), a 1 m door from each into the
  corridor, one corridor region per south room: four to ten rooms and longer walks.

Either way one to three regions per room (at least 0.9 m from every wall and 1.6 m from each
other); three to five people, each with a home region (prior 0.6-0.8 there, the rest on one or
two other regions) and rare transitions between them; ten objects, each on one or two regions.
The same seed and layout give the same office.

    python -m office_sim office --seed 3 [--layout two_sided] --out office.yaml
"""

from __future__ import annotations

import numpy as np

from .office import Office, parse_office

#: The layouts: ``corridor`` (the rooms north of a corridor along the south wall) and
#: ``two_sided`` (rooms on both sides of a corridor across the middle).
LAYOUTS = ("corridor", "two_sided")
CORRIDOR_M = 2.0
MARGIN_M = 0.9
PEOPLE_NAMES = ("ann", "ben", "cat", "dan", "eve")
OBJECT_NAMES = ("cup", "pen", "book", "box", "key", "bag", "hat", "map", "tin", "jar")


def generate_office(seed: int, layout: str = "corridor") -> dict:
    """The office mapping of ``seed`` in ``layout`` (LAYOUTS)."""
    if layout not in LAYOUTS:
        raise ValueError(f"layout {layout!r}: expected one of {', '.join(LAYOUTS)}")
    if layout == "corridor":
        rng = np.random.default_rng([seed, 1042])
        walls, rooms, doors, regions = _corridor_layout(rng)
        name = f"generated_{seed}"
    else:
        rng = np.random.default_rng([seed, 2042])
        walls, rooms, doors, regions = _two_sided_layout(rng)
        name = f"generated_{layout}_{seed}"
    people, objects = _population(rng, regions)
    start = regions[0]["mean"]
    return {
        "name": name,
        "walls": walls,
        "rooms": rooms,
        "doors": doors,
        "regions": regions,
        "people": people,
        "objects": objects,
        "robot": {"start": [start[0], start[1], 0.0]},
    }


def _room_regions(rng, name, x0, x1, y0, y1) -> list[dict]:
    """One to three regions in the room [x0, x1] x [y0, y1], MARGIN_M from its walls and 1.6 m
    from each other."""
    out, placed = [], []
    for j in range(int(rng.integers(1, 4))):
        for _ in range(50):
            xy = [rng.uniform(x0 + MARGIN_M, x1 - MARGIN_M),
                  rng.uniform(y0 + MARGIN_M, y1 - MARGIN_M)]  # fmt: skip
            if all(np.hypot(xy[0] - p[0], xy[1] - p[1]) >= 1.6 for p in placed):
                placed.append(xy)
                break
        else:
            continue
        sx, sy = rng.uniform(0.05, 0.25, 2)
        out.append(_region(f"{name}_r{j}", name, xy, sx, sy))
    return out


def _corridor_layout(rng):
    """A corridor 2 m deep along the south wall, three to six rooms north of it."""
    n_rooms = int(rng.integers(3, 7))
    widths = rng.uniform(4.0, 6.0, n_rooms).round(1)
    depth = round(float(rng.uniform(5.0, 7.0)), 1)
    xs = np.concatenate([[0.0], np.cumsum(widths)]).round(1)
    width, height = float(xs[-1]), CORRIDOR_M + depth
    walls = [[0, 0, width, 0], [width, 0, width, height], [width, height, 0, height]]
    walls.append([0, height, 0, 0])
    rooms = [{"name": "corridor", "polygon": [[0, 0], [width, 0], [width, 2], [0, 2]]}]
    doors, regions = [], []
    x_prev = 0.0
    for i in range(n_rooms):
        x0, x1 = float(xs[i]), float(xs[i + 1])
        name = f"room_{i}"
        rooms.append({"name": name, "polygon": [[x0, 2], [x1, 2], [x1, height], [x0, height]]})
        door = round(float(rng.uniform(x0 + 0.8, x1 - 1.8)), 1)
        walls.append([x_prev, 2, door, 2])
        x_prev = door + 1.0
        doors.append({"name": f"{name}_door", "rooms": [name, "corridor"],
                      "segment": [door, 2, door + 1.0, 2]})  # fmt: skip
        if i > 0:
            walls.append([x0, 2, x0, height])
        regions.append(_region(f"corridor_{i}", "corridor", [(x0 + x1) / 2, 1.0], 0.6, 0.05))
        regions += _room_regions(rng, name, x0, x1, 2.0, height)
    walls.append([x_prev, 2, width, 2])
    return walls, rooms, doors, regions


def _two_sided_layout(rng):
    """A corridor 2 m deep across the middle, two to five rooms on each side of it (the sides
    partitioned independently over the same width): four to ten rooms, longer walks."""
    width = round(float(rng.uniform(14.0, 30.0)), 1)
    south, north = (round(float(rng.uniform(4.5, 6.5)), 1) for _ in range(2))
    y0, y1 = south, south + CORRIDOR_M  # the corridor's south and north walls
    height = y1 + north
    walls = [[0, 0, width, 0], [width, 0, width, height], [width, height, 0, height]]
    walls.append([0, height, 0, 0])
    rooms = [{"name": "corridor", "polygon": [[0, y0], [width, y0], [width, y1], [0, y1]]}]
    doors, regions = [], []
    mid = (y0 + y1) / 2
    k = 0
    for side, (ry0, ry1, wall_y) in (("s", (0.0, y0, y0)), ("n", (y1, height, y1))):
        n_rooms = int(np.clip(round(width / rng.uniform(4.0, 6.0)), 2, 5))
        cuts = np.sort(rng.uniform(0.0, 1.0, n_rooms - 1))
        xs = np.concatenate([[0.0], cuts, [1.0]]) * width
        # every room at least 3.5 m wide: spread the cuts evenly where they come too close
        if np.diff(xs).min() < 3.5:
            xs = np.linspace(0.0, width, n_rooms + 1)
        xs = xs.round(1)
        x_prev = 0.0
        for i in range(n_rooms):
            x0, x1 = float(xs[i]), float(xs[i + 1])
            name = f"room_{side}{i}"
            door = round(float(rng.uniform(x0 + 0.8, x1 - 1.8)), 1)
            x_prev = _side_room(rooms, walls, doors, name, (x0, x1, ry0, ry1), wall_y, door,
                                x_prev, i > 0)  # fmt: skip
            if side == "s":  # one corridor region per south room's stretch of corridor
                regions.append(_region(f"corridor_{k}", "corridor", [(x0 + x1) / 2, mid],
                                       0.6, 0.05))  # fmt: skip
                k += 1
            regions += _room_regions(rng, name, x0, x1, ry0, ry1)
        walls.append([x_prev, wall_y, width, wall_y])
    return walls, rooms, doors, regions


def _side_room(rooms, walls, doors, name, box, wall_y, door, x_prev, wall_west) -> float:
    """A room [x0, x1] x [y0, y1] on the corridor wall at ``wall_y``, its 1 m door at ``door``:
    the room, the corridor wall from ``x_prev`` to the door, the door, its west wall if
    ``wall_west``; returns where the corridor wall goes on (past the door)."""
    x0, x1, y0, y1 = box
    rooms.append({"name": name, "polygon": [[x0, y0], [x1, y0], [x1, y1], [x0, y1]]})
    walls.append([x_prev, wall_y, door, wall_y])
    doors.append({"name": f"{name}_door", "rooms": [name, "corridor"],
                  "segment": [door, wall_y, door + 1.0, wall_y]})  # fmt: skip
    if wall_west:
        walls.append([x0, y0, x0, y1])
    return door + 1.0


def _population(rng, regions, people_names=None, object_names=OBJECT_NAMES):
    """Three to five people (or ``people_names``), each with a home region in a room (prior
    0.6-0.8 there, the rest on one or two other regions) and rare transitions between them; ten
    objects (or ``object_names``), each on one or two regions."""
    names = [r["name"] for r in regions]
    in_rooms = [r["name"] for r in regions if r["room"] != "corridor"]
    people = []
    if people_names is None:
        people_names = PEOPLE_NAMES[: int(rng.integers(3, 6))]
    for pid in people_names:
        home = str(rng.choice(in_rooms))
        pool = [n for n in names if n != home]
        others = [str(o) for o in rng.choice(pool, size=int(rng.integers(1, 3)), replace=False)]
        p_home = round(float(rng.uniform(0.6, 0.8)), 2)
        rest = np.round(np.full(len(others), (1 - p_home) / len(others)), 3)
        rest[-1] = round(1 - p_home - rest[:-1].sum(), 3)
        prior = {home: p_home, **{o: float(r) for o, r in zip(others, rest)}}
        trans = {home: {o: round(float(rng.uniform(0.002, 0.006)), 4) for o in others}}
        for o in others:
            trans[o] = {home: round(float(rng.uniform(0.01, 0.02)), 4)}
        people.append({"id": pid, "prior": prior,
                       "transitions": {"period_s": 1.0, "from": trans}})  # fmt: skip
    objects = []
    for oid in object_names:
        spots = [str(s) for s in rng.choice(names, size=int(rng.integers(1, 3)), replace=False)]
        if len(spots) == 1:
            prior = {spots[0]: 1.0}
        else:
            a = round(float(rng.uniform(0.4, 0.8)), 2)
            prior = {spots[0]: a, spots[1]: round(1 - a, 2)}
        objects.append({"id": oid, "prior": prior})
    return people, objects


def generate_sized_office(seed: int, regions: int, people: int, objects: int) -> dict:
    """An office of ``regions`` regions with ``people`` people and ``objects`` objects, for
    measuring how costs grow (bench/scale.py): the ``two_sided`` kind with 5 m rooms in pairs
    across the corridor, each pair a corridor region and two regions in each room (five regions
    a pair; the last north rooms go without the regions beyond ``regions``). People are ``p0``,
    ``p1``, ... and objects ``o0``, ``o1``, ..., placed as in the other layouts. The same
    arguments give the same office."""
    if regions < 5 or people < 1 or objects < 1:
        raise ValueError("regions must be >= 5, people and objects >= 1")
    rng = np.random.default_rng([seed, regions, people, objects, 3042])
    pairs = -(-regions // 5)
    width, depth = 5.0 * pairs, 5.0
    y0, y1 = depth, depth + CORRIDOR_M
    height = y1 + depth
    walls = [[0, 0, width, 0], [width, 0, width, height], [width, height, 0, height],
             [0, height, 0, 0]]  # fmt: skip
    rooms = [{"name": "corridor", "polygon": [[0, y0], [width, y0], [width, y1], [0, y1]]}]
    doors, regs = [], []
    mid = (y0 + y1) / 2
    for side, (ry0, ry1, wall_y) in (("s", (0.0, y0, y0)), ("n", (y1, height, y1))):
        x_prev = 0.0
        for i in range(pairs):
            x0, x1 = 5.0 * i, 5.0 * (i + 1)
            name = f"room_{side}{i}"
            x_prev = _side_room(rooms, walls, doors, name, (x0, x1, ry0, ry1), wall_y, x0 + 2.0,
                                x_prev, i > 0)  # fmt: skip
            if side == "s":
                regs.append(_region(f"corridor_{i}", "corridor", [(x0 + x1) / 2, mid], 0.6, 0.05))
            for j, xy in enumerate(([x0 + 1.4, ry0 + 1.5], [x0 + 3.6, ry1 - 1.5])):
                regs.append(_region(f"{name}_r{j}", name, xy, *rng.uniform(0.05, 0.25, 2)))
        walls.append([x_prev, wall_y, width, wall_y])
    regs = regs[:regions]  # the last north rooms go without the regions beyond the count
    names = [f"p{i}" for i in range(people)]
    objs = [f"o{i}" for i in range(objects)]
    ppl, things = _population(rng, regs, names, objs)
    start = regs[0]["mean"]
    return {"name": f"sized_{regions}r_{people}p_{objects}o_{seed}", "walls": walls,
            "rooms": rooms, "doors": doors, "regions": regs, "people": ppl, "objects": things,
            "robot": {"start": [start[0], start[1], 0.0]}}  # fmt: skip


def _region(name, room, mean, sx, sy) -> dict:
    return {
        "name": name,
        "room": room,
        "mean": [round(float(mean[0]), 2), round(float(mean[1]), 2)],
        "covariance": [[round(float(sx), 3), 0.0], [0.0, round(float(sy), 3)]],
    }


def load_generated(seed: int, layout: str = "corridor") -> Office:
    """The generated office of ``seed`` in ``layout``, parsed and checked like a shipped one."""
    how = "" if layout == "corridor" else f" layout={layout}"
    return parse_office(generate_office(seed, layout), f"<generated office seed={seed}{how}>")
