"""``python -m office_sim``: write a generated scenario or a generated office to a file, or check
an office file.

    python -m office_sim scenario --office NAME --seed N [--num-tasks K] --out FILE
    python -m office_sim office --seed N [--layout corridor|two_sided] --out FILE
    python -m office_sim check FILE

``scenario`` writes the scenario the simulator would generate on the office from the seed, so
that every node of a run reads the same one (run.sh); ``office`` writes the generated office of
the seed (``office_sim.generate``); ``check`` loads an office file, builds its simulator and
says what a run needs that it lacks: a region the robot cannot drive to from its start, regions
not joined by the region graph, no people or no objects to deliver (exit 1, each problem named;
0 with a summary when there is none). Bad input exits 2 with the reason.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import yaml

from . import CONFIG_DIR
from .generate import LAYOUTS, generate_office
from .office import load_office, office_path, parse_office
from .scenario import generate_scenario, scenario_to_dict


def scenario(a) -> int:
    try:
        office = load_office(office_path(a.office, a.config_dir))
        out = generate_scenario(office, a.seed, a.num_tasks)
    except ValueError as exc:
        print(f"office_sim scenario: {exc}", file=sys.stderr)
        return 2
    Path(a.out).write_text(yaml.safe_dump(scenario_to_dict(out), sort_keys=False))
    return 0


def office(a) -> int:
    data = generate_office(a.seed, a.layout)
    parse_office(data, a.out)
    Path(a.out).write_text(yaml.safe_dump(data, sort_keys=False))
    return 0


def office_problems(office, world) -> list[str]:
    """What keeps ``office`` (on its simulator ``world``) from running deliveries."""
    import numpy as np
    from scipy.sparse import csr_matrix
    from scipy.sparse.csgraph import connected_components

    out = []
    if not office.people:
        out.append("no people: nobody to deliver to")
    if not office.objects:
        out.append("no objects: nothing to deliver")
    start = np.asarray(office.robot_start[:2], dtype=float)
    for r in office.regions:
        if not np.isfinite(world.planner.distance(start, np.asarray(r.mean))):
            out.append(f"region {r.name!r}: the robot cannot drive to its mean {list(r.mean)} "
                       f"from robot_start")  # fmt: skip
    n = len(office.regions)
    edges = world.region_graph()
    if n > 1:
        a = [e[0] for e in edges] + [e[1] for e in edges]
        b = [e[1] for e in edges] + [e[0] for e in edges]
        k, label = connected_components(csr_matrix((np.ones(len(a)), (a, b)), shape=(n, n)))
        if k > 1:
            groups = [[office.regions[i].name for i in np.flatnonzero(label == g)]
                      for g in range(k)]  # fmt: skip
            out.append(f"the region graph has {k} parts (regions of rooms no door joins): "
                       + "; ".join(", ".join(g) for g in groups))  # fmt: skip
    return out


def check(a) -> int:
    from .scenario import Scenario, apply_scenario
    from .world import World

    try:
        office = load_office(office_path(a.file, CONFIG_DIR))
        world = World(apply_scenario(office, Scenario(office=office.name, seed=0)),
                      Scenario(office=office.name, seed=0))  # fmt: skip
    except (ValueError, OSError) as exc:
        print(f"office_sim check: {exc}", file=sys.stderr)
        return 2
    problems = office_problems(office, world)
    for p in problems:
        print(f"office_sim check: {a.file}: {p}", file=sys.stderr)
    if problems:
        return 1
    print(f"{a.file}: office {office.name!r}: {len(office.rooms)} rooms, {len(office.doors)} "
          f"doors, {len(office.regions)} regions, {len(office.people)} people, "
          f"{len(office.objects)} objects; every region reachable from robot_start, the region "
          f"graph in one part")  # fmt: skip
    return 0


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(
        prog="python -m office_sim", description=__doc__.split("\n\n")[0],
        formatter_class=argparse.ArgumentDefaultsHelpFormatter,
    )  # fmt: skip
    sub = ap.add_subparsers(dest="what", required=True)
    p = sub.add_parser("scenario", help="a generated scenario of an office",
                       formatter_class=argparse.ArgumentDefaultsHelpFormatter)  # fmt: skip
    p.add_argument("--office", default="default", help="office name (config/offices) or file")
    p.add_argument("--seed", type=int, default=0, help="the scenario's seed")
    p.add_argument("--num-tasks", type=int, default=3, help="tasks to generate")
    p.add_argument("--config-dir", default=str(CONFIG_DIR), help="holds offices/")
    p.add_argument("--out", required=True, help="the scenario file to write")
    p.set_defaults(fn=scenario)
    p = sub.add_parser("office", help="a generated office",
                       formatter_class=argparse.ArgumentDefaultsHelpFormatter)  # fmt: skip
    p.add_argument("--seed", type=int, default=0, help="the office's seed")
    p.add_argument(
        "--layout",
        default="corridor",
        choices=LAYOUTS,
        help="corridor: rooms north of a corridor; two_sided: rooms on both sides",
    )
    p.add_argument("--out", required=True, help="the office file to write")
    p.set_defaults(fn=office)
    p = sub.add_parser("check", help="check an office file (what a run needs)",
                       formatter_class=argparse.ArgumentDefaultsHelpFormatter)  # fmt: skip
    p.add_argument("file", help="the office file (or a name under config/offices)")
    p.set_defaults(fn=check)
    a = ap.parse_args(argv)
    return a.fn(a)


if __name__ == "__main__":
    raise SystemExit(main())
