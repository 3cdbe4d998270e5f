"""Every option of every ``./errand`` verb says what it is, and its help shows its default."""

import argparse

import pytest

from errand_ros.command_line.errand_command import parser


def verbs(ap, path=()):
    """(path, parser) of every leaf verb: ``errand bag info``, ``errand train policy``, ..."""
    subs = [a for a in ap._actions if isinstance(a, argparse._SubParsersAction)]
    if not subs:
        yield path, ap
    for action in subs:
        for name, p in action.choices.items():
            yield from verbs(p, (*path, name))


VERBS = list(verbs(parser()))


def test_every_verb_is_there():
    names = {" ".join(p) for p, _ in VERBS}
    assert {"bag info", "bag play", "rerun", "task add", "doctor", "train policy", "train birl",
            "train brs"} <= names  # fmt: skip


@pytest.mark.parametrize("path,verb", VERBS, ids=[" ".join(p) for p, _ in VERBS])
def test_every_option_has_help_and_shows_its_default(path, verb):
    assert issubclass(verb.formatter_class, argparse.ArgumentDefaultsHelpFormatter), path
    for action in verb._actions:
        if not isinstance(action, argparse._HelpAction):
            name = "/".join(action.option_strings) or action.dest
            assert action.help, f"errand {' '.join(path)} {name}: no help"
    text = verb.format_help()
    shown = [a for a in verb._actions if a.option_strings and a.default not in (None, False)
             and not isinstance(a, argparse._HelpAction)]  # fmt: skip
    assert text.count("(default:") >= len(shown), text
