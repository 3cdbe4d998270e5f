"""Why a policy chose what it chose, as the Rerun decision view shows it (``policy/reasons``): the
learned policy's terms w_i phi_i of the chosen Q, or POUCT's value and visit count of every
candidate (its ``feature_names`` are ``value, visits``; the guided planner's ``prior_q, value,
visits``: the learned Q beside them)."""

from __future__ import annotations

import math

from errand_interfaces.msg import RobotCommand

from errand_ros.convert.stamps_frames import constant_names

COMMAND_NAMES = constant_names(RobotCommand)


def label(action) -> str:
    who = " -> ".join(x for x in (action.object_id, action.person_id) if x)
    return " ".join(x for x in (COMMAND_NAMES.get(action.type, str(action.type)), who,
                                f"@ {action.region}") if x)  # fmt: skip


def reasons(msg) -> str | None:
    """A PolicyDecision's reasons as a Markdown table (None when it carries none)."""
    names = list(msg.feature_names)
    if not msg.candidates:
        return None
    if names in (["value", "visits"], ["value", "samples"]):  # a search, or the rollouts
        rows = [f"| candidate | value | {names[1]} |", "|---|---|---|"]
        for i, c in enumerate(msg.candidates):
            value, visits = c.contributions[0], int(c.contributions[1])
            cell = "-" if math.isnan(value) else f"{value:+.1f}"
            what = f"**{label(c.action)}**" if i == msg.chosen_index else label(c.action)
            rows.append(f"| {what} | {cell} | {visits} |")
        return "\n".join(rows)
    if names == ["prior_q", "value", "visits"]:  # the guided planner: the learned Q, the search
        rows = ["| candidate | learned Q | value | visits |", "|---|---|---|---|"]
        for i, c in enumerate(msg.candidates):
            q, value, visits = c.contributions[0], c.contributions[1], int(c.contributions[2])
            cell = "-" if math.isnan(value) else f"{value:+.1f}"
            what = f"**{label(c.action)}**" if i == msg.chosen_index else label(c.action)
            prior = "-" if math.isnan(q) else f"{q:+.1f}"
            rows.append(f"| {what} | {prior} | {cell} | {visits} |")
        return "\n".join(rows)
    chosen = msg.candidates[msg.chosen_index]
    if not names or len(chosen.contributions) != len(names):
        return None
    # The learned policy's reasons: each feature's term w_i phi_i of the chosen Q.
    rows = ["| feature | w·φ |", "|---|---|"]
    rows += [f"| {n} | {v:+.2f} |" for n, v in zip(names, chosen.contributions)]
    rows.append(f"| **Q** | **{chosen.q:+.2f}** |")
    return "\n".join(rows)
