"""``./errand train``: the headless trainers' command line (policy, birl, brs).

Every option says what it is and its default (``HelpFormatter``). The ROS layer adds its verbs
beside these and passes ``decode`` (a bag's messages, for ``--task delivery --bag``).
"""

from __future__ import annotations

import argparse

from . import episode_cli, reward_task, train_policy, train_rewards


class HelpFormatter(argparse.ArgumentDefaultsHelpFormatter):
    """Every option's help with its default (a default of None is not shown)."""

    def _get_help_string(self, action):
        if action.default is None or action.default is False:
            return action.help
        return super()._get_help_string(action)


def add_parsers(sub, decode=None) -> None:
    """``train policy|birl|brs`` and ``episode`` under the ``errand`` parser's subcommands
    ``sub``."""
    train = sub.add_parser(
        "train", help="learn a policy or a reward headless", formatter_class=HelpFormatter
    ).add_subparsers(dest="what", required=True)
    train_policy.add_parser(train, HelpFormatter)
    train_rewards.add_parsers(train, reward_task.tasks(decode), HelpFormatter)
    episode_cli.add_parser(sub, HelpFormatter)


def main(argv=None) -> int:
    """``python -m errand_lab.cli train|episode ...``: the headless verbs without the ROS layer."""
    ap = argparse.ArgumentParser(prog="errand", formatter_class=HelpFormatter)
    add_parsers(ap.add_subparsers(dest="cmd", required=True))
    a = ap.parse_args(argv)
    return a.fn(a)


if __name__ == "__main__":
    raise SystemExit(main())
