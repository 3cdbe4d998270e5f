"""The robot family: RobotCommand, RobotEvent, RobotState and PolicyDecision, to and from core
types."""

from __future__ import annotations

from builtin_interfaces.msg import Time
from errand_interfaces.msg import (
    ActionValue,
    Handover,
    PolicyDecision,
    Refusal,
    RobotCommand,
    RobotEvent,
    RobotState,
)

from errand_ros.convert.stamps_frames import MAP_FRAME, to_sec, to_time


def command_from_msg(msg: RobotCommand):
    from office_sim.commands import Command  # the sim node's core type

    return Command(
        type=int(msg.type),
        command_id=int(msg.command_id),
        region=msg.region,
        duration_s=float(msg.duration_s),
        object_id=msg.object_id,
        person_id=msg.person_id,
        task_id=int(msg.task_id),
    )


def event_msg(ev) -> RobotEvent:
    msg = RobotEvent()
    msg.header.stamp = to_time(ev.t)
    msg.header.frame_id = MAP_FRAME
    msg.command_id = int(ev.command_id)
    msg.command_type = int(ev.command_type)
    msg.type = int(ev.type)
    msg.region = ev.region
    msg.object_id = ev.object_id
    msg.person_id = ev.person_id
    msg.task_id = int(ev.task_id)
    msg.reason = ev.reason
    msg.elapsed_s = float(ev.elapsed_s)
    msg.held = list(ev.held)
    msg.refused = bool(ev.refused)
    return msg


def robot_state_msg(state) -> RobotState:
    """office_sim RobotState -> RobotState."""
    msg = RobotState()
    msg.header.stamp = to_time(state.t)
    msg.header.frame_id = MAP_FRAME
    msg.held = list(state.held)
    msg.running_id = int(state.running_id)
    msg.running_type = int(state.running_type)
    msg.last_command_id = int(state.last_command_id)
    msg.handovers = [
        Handover(
            object_id=h.object_id,
            person_id=h.person_id,
            stamp=to_time(h.t),
            returned=to_time(h.returned_t),
        )
        for h in state.handovers
    ]
    msg.carry_capacity = int(state.carry_capacity)
    msg.refusals = [
        Refusal(command_id=int(r.command_id), task_id=int(r.task_id), object_id=r.object_id,
                reason=r.reason, stamp=to_time(r.t))
        for r in state.refusals
    ]  # fmt: skip
    return msg


def refusals(msg: RobotState) -> list[tuple[int, str, str, float]]:
    """A RobotState's refusals as (task id, object, reason, sim time)."""
    return [(r.task_id, r.object_id, r.reason, to_sec(r.stamp)) for r in msg.refusals]


def handovers(msg: RobotState, every: bool = False) -> dict[str, tuple[str, float]]:
    """A RobotState's hand-overs as {object: (person, sim time)}, each object's latest: those
    whose person still has the object, or with ``every`` those given back too (``returns``)."""
    return {
        o: (h.person_id, to_sec(h.stamp))
        for o, h in _latest(msg).items()
        if every or not to_sec(h.returned)
    }


def returns(msg: RobotState) -> dict[str, float]:
    """{object: sim time} of the objects whose latest hand-over their person gave back."""
    return {o: to_sec(h.returned) for o, h in _latest(msg).items() if to_sec(h.returned)}


def _latest(msg: RobotState) -> dict:
    """{object: its latest Handover} of a RobotState."""
    return {h.object_id: h for h in msg.handovers}


def command_msg(action, stamp: Time) -> RobotCommand:
    """errand.policy Action -> RobotCommand."""
    msg = RobotCommand()
    msg.header.stamp = stamp
    msg.command_id = int(action.command_id)
    msg.type = int(action.type)
    msg.region = action.region
    msg.duration_s = float(action.duration_s)
    msg.object_id = action.object_id
    msg.person_id = action.person_id
    msg.task_id = int(action.task_id)
    return msg


def decision_msg(decision, stamp: Time) -> PolicyDecision:
    """errand.policy Decision -> PolicyDecision (every candidate with its score as q)."""
    msg = PolicyDecision()
    msg.header.stamp = stamp
    per = decision.contributions.get("values") if decision.contributions else None
    msg.candidates = [
        ActionValue(
            action=command_msg(a, stamp),
            q=float(q),
            contributions=[float(x) for x in per[i]] if per is not None else [],
        )
        for i, (a, q) in enumerate(zip(decision.candidates, decision.scores))
    ]
    if per is not None:
        msg.feature_names = list(decision.contributions["names"])
    msg.chosen_index = int(decision.chosen_index)
    msg.chosen = command_msg(decision.chosen, stamp)
    msg.explore = bool(decision.explore)
    msg.reward = float(decision.reward)
    msg.td_error = float(decision.td_error)
    msg.elapsed_s = float(decision.elapsed_s)
    return msg
