"""Generated offices: random layouts of the shipped offices' kind, so that a policy trained on many
maps does not learn one (``./errand train policy``).

``generate_office(seed)`` gives an office mapping (the YAML form of ``config/offices/*.yaml``),
checked by the same parser as the shipped ones. Layout: a corridor 2 m deep along the south wall
and three to six rooms north of it (4-6 m wide, 5-7 m deep), a 1 m door from each room into the
corridor; one corridor region per room, one to three regions per room (at least 0.9 m from every
wall and 1.6 m from each other). Three to five people, each with a home region (prior 0.6-0.8
there, the rest on one or two other regions) and rare transitions between them; ten objects, each
on one or two regions. The same seed gives the same office.

    python -m office_sim office --seed 3 --out office.yaml
"""

from __future__ import annotations

import numpy as np

from .office import Office, parse_office

CORRIDOR_M = 2.0
MARGIN_M = 0.9
PEOPLE_NAMES = ("ann", "ben", "cat", "dan", "eve")
OBJECT_NAMES = ("cup", "pen", "book", "box", "key", "bag", "hat", "map", "tin", "jar")


def generate_office(seed: int) -> dict:
    rng = np.random.default_rng([seed, 1042])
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
        placed = []
        for j in range(int(rng.integers(1, 4))):
            for _ in range(50):
                xy = [rng.uniform(x0 + MARGIN_M, x1 - MARGIN_M),
                      rng.uniform(2 + MARGIN_M, height - MARGIN_M)]  # fmt: skip
                if all(np.hypot(xy[0] - p[0], xy[1] - p[1]) >= 1.6 for p in placed):
                    placed.append(xy)
                    break
            else:
                continue
            sx, sy = rng.uniform(0.05, 0.25, 2)
            regions.append(_region(f"{name}_r{j}", name, xy, sx, sy))
    walls.append([x_prev, 2, width, 2])
    names = [r["name"] for r in regions]
    in_rooms = [r["name"] for r in regions if r["room"] != "corridor"]
    people = []
    for pid in PEOPLE_NAMES[: int(rng.integers(3, 6))]:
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
    for oid in OBJECT_NAMES:
        spots = [str(s) for s in rng.choice(names, size=int(rng.integers(1, 3)), replace=False)]
        if len(spots) == 1:
            prior = {spots[0]: 1.0}
        else:
            a = round(float(rng.uniform(0.4, 0.8)), 2)
            prior = {spots[0]: a, spots[1]: round(1 - a, 2)}
        objects.append({"id": oid, "prior": prior})
    start = regions[0]["mean"]
    return {
        "name": f"generated_{seed}",
        "walls": walls,
        "rooms": rooms,
        "doors": doors,
        "regions": regions,
        "people": people,
        "objects": objects,
        "robot": {"start": [start[0], start[1], 0.0]},
    }


def _region(name, room, mean, sx, sy) -> dict:
    return {
        "name": name,
        "room": room,
        "mean": [round(float(mean[0]), 2), round(float(mean[1]), 2)],
        "covariance": [[round(float(sx), 3), 0.0], [0.0, round(float(sy), 3)]],
    }


def load_generated(seed: int) -> Office:
    """The generated office of ``seed``, parsed and checked like a shipped one."""
    return parse_office(generate_office(seed), f"<generated office seed={seed}>")
