"""Headless delivery episodes: the simulator, the observation model, the tracker, the task queue
and a policy composed in one process, faster than real time, with no DDS.

The same core objects the nodes use: ``world`` is duck-typed (office_sim's ``World``: ``step``,
``command``, ``busy``, ``depth_scan``, ``camera_pose``, ``robot_pose``, ``robot_state``,
``office``, ``config``); the depth camera is read every ``observe_period_s`` (the graph's 2 Hz)
and fed to the tracker, the robot's events go to the task queue and the tracker as the nodes route
them, and a decision is made whenever the previous command has ended.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field

import numpy as np
from errand_spec.codes import OBJECT, PERSON

from .. import tasks as task_status
from ..observation import ObservationModel
from ..policy import (
    DELIVER,
    EVENT_DELIVERED,
    EVENT_FAILED,
    EVENT_PICKED_UP,
    EVENT_PLACED,
    EVENT_TIMED_OUT,
    PICK_UP,
    Policy,
    PolicyState,
    Reward,
    TaskView,
)
from ..policy.agent import Agent
from ..tasks import TaskQueue, failed_command
from ..tracking import FilterConfig, Tracker, TrackerObservation
from .tracking_run import observe, office_models

#: Events that end a pick-up or a delivery (the action outcomes of a result).
OUTCOMES = (EVENT_PICKED_UP, EVENT_DELIVERED, EVENT_FAILED, EVENT_TIMED_OUT)


@dataclass
class Attempt:
    """A pick-up or delivery command, for evaluation: the entity it needs (the object, or the
    person), the region it names, where the entity really was when the command was given (the
    simulator's ground truth, never shown to the policy), and the event type that ended it (-1
    while it runs)."""

    command_id: int
    type: int
    entity: str
    region: str
    true_region: str
    #: A person walking between regions when the command was given (their label is still the
    #: region they left).
    in_transit: bool = False
    outcome: int = -1
    reason: str = ""

    @property
    def entity_there(self) -> bool:
        """The entity was in the named region, and not walking out of it."""
        return self.region == self.true_region and not self.in_transit

    @property
    def succeeded(self) -> bool:
        return self.outcome in (EVENT_PICKED_UP, EVENT_DELIVERED)


@dataclass
class EpisodeResult:
    """What one episode did: per task its completion time (NaN if not finished), every decision,
    every action outcome (the event that ended each command) and every pick-up or delivery
    attempt."""

    completion_s: dict
    decisions: list = field(default_factory=list)
    outcomes: list = field(default_factory=list)
    attempts: list = field(default_factory=list)
    duration_s: float = 0.0
    #: Wall seconds of each decision (the policy's own time, a planner's search included).
    decide_s: list = field(default_factory=list)
    #: Sim seconds the robot stood between each command's end (the episode's start, for the
    #: first) and the next command: the thinking charged.
    idle_s: list = field(default_factory=list)
    #: Wall seconds each command's thinking ahead took (a policy that plans ahead).
    ahead_s: list = field(default_factory=list)
    #: Metres the robot drove.
    path_m: float = 0.0
    finished: bool = False
    #: The reward after the last decision, to the end (its decisions carry the rest).
    final_reward: float = 0.0
    #: (t, entity ids) of every observation that detected something: what the robot saw, when.
    sightings: list = field(default_factory=list)

    @property
    def total_reward(self) -> float:
        return float(sum(d.reward for d in self.decisions[1:]) + self.final_reward)

    @property
    def total_completion_s(self) -> float:
        """Sim time from the start until every task was finished: the thesis' "total completion
        time" (Fig. 7.5, Table 7.2); NaN if a task was not finished."""
        times = list(self.completion_s.values())
        return float(max(times)) if times and np.all(np.isfinite(times)) else float("nan")

    @property
    def sum_completion_s(self) -> float:
        """Sum of the tasks' completion times (NaN if a task was not finished)."""
        return float(sum(self.completion_s.values()))


def run_delivery(
    world,
    tasks,
    policy: Policy,
    *,
    rng: np.random.Generator,
    filter_type: str = "region",
    config: FilterConfig = FilterConfig(),
    model: ObservationModel = ObservationModel(),
    reward: Reward = Reward(),
    time_limit_s: float = 1800.0,
    observe_period_s: float = 0.5,
    charge_thinking: bool | float = True,
    cancels=(),
) -> EpisodeResult:
    """Run ``policy`` on ``world`` until every task of ``tasks`` [(object, person, priority)] is
    finished or ``time_limit_s`` sim seconds pass. A decision that took thinking
    (``Decision.think_s``, a planner's wall time) is sent that many sim seconds later, the robot
    standing still meanwhile, as it does in the graph (``charge_thinking``; a number X charges X
    sim seconds a wall second, as the graph does at real-time factor X). A policy that plans
    ahead (errand.policy.ahead) plans when each command goes out, and only the part of that
    thinking that outlasts the command is charged, on top of the decision's own. ``cancels``
    [(object, sim s)]: the open task of that object is cancelled then, as a user would; a
    command serving a task no longer open is withdrawn, as policy_node withdraws it, and the
    episode is finished once no task is open and the robot holds nothing."""
    regions, priors, infos = office_models(world.office)
    seeds = rng.spawn(2)
    tracker = Tracker(regions, priors, filter_type, config, rng=seeds[0])
    objects = [e.id for e in world.office.entities if e.kind == OBJECT]
    people = [e.id for e in world.office.entities if e.kind == PERSON]
    queue = TaskQueue(objects, people)
    added, refused = queue.load(tasks, world.t)
    if refused:
        raise ValueError("; ".join(refused))
    if getattr(policy, "learning", False) and hasattr(policy, "smoothed"):
        policy.smoothed = tracker.smoothed_at  # a learning policy backs up on smoothed beliefs
    agent = Agent(policy, reward)
    steps = max(1, int(round(observe_period_s / world.config.physics_dt)))
    result = EpisodeResult({t.id: float("nan") for t in added})
    thinking = None  # (decision, sim time its command goes out)
    ahead = None  # (sim s the thinking ahead takes, sim time it began)
    cancels = sorted(cancels, key=lambda c: c[1])
    while world.t < time_limit_s - 1e-9:
        while cancels and cancels[0][1] <= world.t + 1e-9:
            _cancel(queue, cancels.pop(0)[0], world.t)
        if thinking is None and (stale := agent.stale(_views(queue))):
            _route(world.cancel(stale), queue, tracker, agent, result)  # once it has been sent
        if agent.idle:
            if not queue.open_tasks() and not world.robot_state().held:
                result.finished = True
                break
            t0 = time.perf_counter()
            decision = agent.decide(policy_state(world, tracker, queue))
            result.decide_s.append(time.perf_counter() - t0)
            if decision is None:
                break
            result.decisions.append(decision)
            think = decision.think_s * float(charge_thinking)
            if ahead is not None:  # what of the thinking ahead the command did not cover
                think += max(0.0, ahead[1] + ahead[0] - world.t)
                ahead = None
            result.idle_s.append(think)
            thinking = (decision, world.t + think)
        if thinking is not None and world.t >= thinking[1] - 1e-9:
            decision, thinking = thinking[0], None
            _attempt(world, decision.chosen, result)
            _route(world.command(decision.chosen), queue, tracker, agent, result)
            if agent.plans_ahead and not agent.idle:
                result.ahead_s.append(agent.plan_ahead())
                ahead = (result.ahead_s[-1] * float(charge_thinking), world.t)
        # Step to the next observation instant, until the command ends (a decision is due) or
        # the thinking is over (the command is due).
        for _ in range(steps - world.step_count % steps):
            _route(world.step(), queue, tracker, agent, result)
            if agent.idle or thinking is not None and world.t >= thinking[1] - 1e-9:
                break
        if world.step_count % steps == 0:
            dets, fov = observe(world, infos, model, seeds[1])
            tracker.process(TrackerObservation(world.t, fov, model, tuple(dets)))
            if dets:
                result.sightings.append((world.t, tuple(d.entity_id for d in dets)))
    result.duration_s = world.t
    result.path_m = float(getattr(world, "trajectory_length_m", 0.0))
    result.final_reward = agent.finish(world.t)
    return result


def _cancel(queue: TaskQueue, object_id: str, t: float) -> None:
    """Cancel the open task of ``object_id`` (none open: nothing to cancel)."""
    if (task := queue.open_for(object_id)) is not None:
        queue.cancel(task.id, t)


def _attempt(world, action, result: EpisodeResult) -> None:
    """Record a pick-up or delivery with where its entity really is (evaluation only)."""
    if action.type not in (PICK_UP, DELIVER):
        return
    entity = action.object_id if action.type == PICK_UP else action.person_id
    truth = {e.id: e for e in world.ground_truth()}
    e = truth.get(entity)
    result.attempts.append(
        Attempt(
            action.command_id,
            action.type,
            entity,
            action.region,
            e.region if e is not None else "",
            bool(getattr(e, "walking", False)),
        )
    )


def _route(events, queue: TaskQueue, tracker: Tracker, agent: Agent, result) -> None:
    """Events to the agent, the task queue and the tracker, as the nodes route them."""
    for ev in events:
        views = _views(queue)
        agent.on_event(ev.type, ev.command_id, ev.object_id, ev.person_id, views,
                       refused=ev.refused, reason=ev.reason)  # fmt: skip
        if ev.type in OUTCOMES:
            result.outcomes.append(ev)
            for a in result.attempts[-1:]:
                if a.command_id == ev.command_id and a.outcome < 0:
                    a.outcome, a.reason = ev.type, ev.reason
        if failed_command(ev.type, ev.command_type, ev.reason):
            queue.command_failed(ev.task_id, ev.object_id, ev.reason, ev.t, ev.refused, ev.held)
        if ev.type == EVENT_PICKED_UP:
            queue.picked_up(ev.object_id, ev.t)
            tracker.picked_up(ev.object_id, ev.t)
        elif ev.type == EVENT_DELIVERED:
            task = queue.delivered(ev.object_id, ev.person_id, ev.t)
            tracker.delivered_to(ev.object_id, ev.t)
            if task is not None and task.status == task_status.DELIVERED:
                result.completion_s[task.id] = ev.t
        elif ev.type == EVENT_PLACED:
            queue.placed(ev.object_id, ev.region, ev.t)
            tracker.placed(ev.object_id, ev.region, ev.t)


def _views(queue: TaskQueue) -> tuple[TaskView, ...]:
    return tuple(
        TaskView(t.id, t.object_id, t.person_id, t.priority, t.status == task_status.PICKED_UP)
        for t in queue.open_tasks()
    )


def policy_state(world, tracker: Tracker, queue: TaskQueue) -> PolicyState:
    """The state of a decision, from the tracker's filtered beliefs, the queue and the robot's
    own report of what it holds and has handed over (``world.robot_state()``)."""
    probs = tracker.filter.region_probabilities()
    robot = world.robot_state()
    return PolicyState(
        world.t,
        world.robot_pose()[:2],
        tuple(tracker.regions.names),
        tracker.regions.means,
        {eid: probs[i] for i, eid in enumerate(tracker.ids)},
        robot.held,
        _views(queue),
        tuple(h.object_id for h in robot.handovers),
    )
