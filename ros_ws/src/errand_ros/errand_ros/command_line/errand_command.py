"""errand: the command line. It dispatches to the verbs' own modules.

errand bag record|info|recover|play ...   bags (command_line.bag_cli)
errand rerun BAG [-o FILE.rrd]            a bag -> a Rerun recording (command_line.bag_cli)
errand task add|cancel|list|watch ...     the running graph's task queue (command_line.task_cli)
errand doctor [--wait S]                  every node's health, OK/WARN/ERROR (health.doctor)
errand train policy|birl|brs ...          the headless trainers (errand_lab.cli)

``errand VERB --help`` lists every option with its default.
"""

from __future__ import annotations

import argparse

from errand_lab.cli import HelpFormatter
from errand_lab.cli import add_parsers as add_train_parsers
from errand_ros.command_line import bag_cli, task_cli
from errand_ros.health import doctor


def parser() -> argparse.ArgumentParser:
    """The whole command line: every verb and its options."""
    ap = argparse.ArgumentParser(
        prog="errand", description=__doc__.split("\n\n")[1], formatter_class=HelpFormatter
    )
    sub = ap.add_subparsers(dest="cmd", required=True)
    bag_cli.add_parsers(sub, HelpFormatter)
    task_cli.add_parser(sub, HelpFormatter)
    doctor.add_parser(sub, HelpFormatter)
    add_train_parsers(sub, decode=bag_cli.decode)
    return ap


def main(argv=None) -> int:
    a = parser().parse_args(argv)
    return a.fn(a)


if __name__ == "__main__":
    raise SystemExit(main())
