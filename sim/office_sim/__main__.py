"""``python -m office_sim``: write a generated scenario or a generated office to a file.

    python -m office_sim scenario --office NAME --seed N [--num-tasks K] --out FILE
    python -m office_sim office --seed N --out FILE

``scenario`` writes the scenario the simulator would generate on the office from the seed, so
that every node of a run reads the same one (run.sh); ``office`` writes the generated office of
the seed (``office_sim.generate``). Bad input exits 2 with the reason.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import yaml

from . import CONFIG_DIR
from .generate import generate_office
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
    data = generate_office(a.seed)
    parse_office(data, a.out)
    Path(a.out).write_text(yaml.safe_dump(data, sort_keys=False))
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
    p.add_argument("--out", required=True, help="the office file to write")
    p.set_defaults(fn=office)
    a = ap.parse_args(argv)
    return a.fn(a)


if __name__ == "__main__":
    raise SystemExit(main())
