"""A policy as data (:class:`PolicySpec`) and the one way to build it (:func:`make_policy`).

A spec names the kind of policy (a key of :data:`KINDS`), that kind's settings, the reward it
earns (:class:`RewardSpec`: what the learner is trained with, what a planner's rollouts sum) and
the seed of its draws. policy_node turns its parameters into a spec, the trainer and the reward
trainers build one per episode, the episode runner and every benchmark name theirs; all of them
call ``make_policy(spec, context)``. The context is what the office gives a policy
(:class:`PolicyContext`: its geometry, the people's motion models and, headless only, the
simulator whose ground truth the oracles read).

Adding a kind: a ``build(spec, context, rng, smoothed)`` (and a ``describe(spec)``) in the kind's
own module and one line in :data:`KINDS` (a kind that lives outside the core, such as errand_lab's
oracles, calls :func:`register`). A kind with settings of its own adds their field here.
"""

from __future__ import annotations

import os
from dataclasses import dataclass, field
from typing import Callable

import numpy as np
from errand_spec import check_fields, spec

from . import guided, manual, pouct, rollout, sarsa
from .ahead import PLANNERS, AheadConfig, ThinkAhead
from .core import Policy, Reward, ShapedReward
from .features import OfficeGeometry
from .guided import GuidedConfig
from .manual import ManualConfig
from .pouct import PouctConfig
from .rollout import RolloutConfig
from .sarsa import SarsaConfig


@dataclass(frozen=True)
class RewardSpec:
    """r = delivered priorities - ``cost_per_s`` * elapsed + the event terms (``shaped``, each
    failed or timed-out act ``fail_cost`` more) + the trained reward of ``file`` over the task's
    abstract states (times ``scale``; ``errand.rewards.task_mdp.StateReward``)."""

    cost_per_s: float = spec(1.0, 0.0, 1e6, "reward: cost per sim second")
    shaped: ShapedReward = ShapedReward()
    file: str = ""
    scale: float = spec(1.0, -1e6, 1e6, "the shaped reward file's reward times this")
    fail_cost: float = spec(0.0, 0.0, 1e6, "each failed or timed-out act costs this much more")

    def __post_init__(self):
        check_fields(self)

    def build(self) -> Reward:
        """The :class:`Reward`; a bad ``file`` raises ``errand.mdp.MDPError`` or ``OSError``."""
        from ..rewards.task_mdp import StateReward

        s, c = self.shaped, self.fail_cost
        shaped = ShapedReward(s.picked_up, s.delivered, s.failed - c, s.timed_out - c)
        state_reward = StateReward.load(self.file, self.scale) if self.file else None
        return Reward(self.cost_per_s, shaped, state_reward)


@dataclass(frozen=True)
class PolicySpec:
    """Everything a policy's decisions depend on.

    Attributes
    ----------
    kind : a key of :data:`KINDS` (manual, sarsa, pouct, rollout, guided; oracle,
        oracle_priority and belief_order once errand_lab is imported).
    weights : sarsa, guided: a weights file (config/policy/*.yaml), or the weight vector itself.
    sarsa : sarsa: the learner's settings; None: as the weights file says it was trained
        (:meth:`SarsaConfig.of_weights`; the defaults for a vector).
    epsilon, learning : sarsa: exploration probability; keep learning (Smoothed Sarsa backups).
    pouct : pouct, guided: the planner's settings (its ``cost_per_s`` is replaced by the
        reward's); rollout: the model's terms.
    rollout : rollout: the rollout planner's budget and base policy.
    guided : guided: how many of the learned Q's best actions the root searches (its weights
        are ``weights``, its search's settings ``pouct``).
    manual : manual: thesis 7.5.2's thresholds.
    ahead : pouct, rollout, guided: plan the next decision while the command runs
        (errand.policy.ahead; ``ahead.enabled``).
    reward : the reward.
    seed : the draws' seed. ``make_policy`` given no generator draws from
        ``default_rng(seed)``; POUCT's k-th decision draws from ``default_rng([seed, k])``
        whatever generator it was given. None: POUCT draws from its generator in turn.
    """

    kind: str = "manual"
    weights: str | tuple[float, ...] = ""
    sarsa: SarsaConfig | None = None
    epsilon: float = 0.0
    learning: bool = False
    pouct: PouctConfig = PouctConfig()
    rollout: RolloutConfig = RolloutConfig()
    guided: GuidedConfig = GuidedConfig()
    manual: ManualConfig = ManualConfig()
    reward: RewardSpec = RewardSpec()
    seed: int | None = None
    ahead: AheadConfig = AheadConfig()

    def __post_init__(self):
        if not isinstance(self.kind, str) or not self.kind:
            raise ValueError(f"kind={self.kind!r}: expected a policy kind's name")
        if isinstance(self.weights, os.PathLike):
            object.__setattr__(self, "weights", os.fspath(self.weights))
        elif not isinstance(self.weights, str):  # a vector, kept hashable
            object.__setattr__(self, "weights", tuple(float(x) for x in self.weights))
        if not 0.0 <= self.epsilon <= 1.0:
            raise ValueError(f"epsilon={self.epsilon} is out of range [0, 1]")
        if self.ahead.enabled and self.kind not in PLANNERS:
            raise ValueError(f"ahead.enabled: policy {self.kind!r} does not plan (thinking ahead "
                             f"is for {', '.join(PLANNERS)})")  # fmt: skip

    def describe(self) -> str:
        """One line: the kind and what it decides with (its kind's ``describe``)."""
        kind = KINDS.get(self.kind)
        line = kind.describe(self) if kind is not None and kind.describe else self.kind
        if self.ahead.enabled:
            line += f"; thinking ahead (re-check {self.ahead.recheck_tv:g})"
        return line


@dataclass(frozen=True)
class PolicyContext:
    """What the office gives a policy: its geometry, each person's ``EntityPrior`` (the region
    transition model POUCT plans with) and, headless only, the simulator's ``World`` (the
    oracles' ground truth; never reachable from a node). A kind that reads only the beliefs
    (``Kind.needs_office`` False) is built on ``PolicyContext()``."""

    geometry: OfficeGeometry | None = None
    people: dict = field(default_factory=dict)
    world: object = None


#: A kind's builder: (spec, context, rng, smoothed) -> the policy. ``smoothed(t)`` gives the
#: smoothed beliefs at a past decision's stamp (a learning sarsa's backups), or None.
Builder = Callable[[PolicySpec, PolicyContext, np.random.Generator, object], Policy]


@dataclass(frozen=True)
class Kind:
    """A kind of policy: how it is built from a spec, the line that says what a spec of it
    decides with, and whether it needs the office (its geometry: a node builds it once /office
    arrives) or reads the beliefs alone."""

    build: Builder
    describe: Callable[[PolicySpec], str] | None = None
    needs_office: bool = True


#: The registry of policy kinds.
KINDS: dict[str, Kind] = {
    "manual": Kind(manual.build, manual.describe, needs_office=False),
    "sarsa": Kind(sarsa.build, sarsa.describe),
    "pouct": Kind(pouct.build, pouct.describe),
    "rollout": Kind(rollout.build, rollout.describe),
    "guided": Kind(guided.build, guided.describe),
}


def register(name: str, kind: Kind) -> None:
    """Add a kind (or replace it: registering is idempotent)."""
    KINDS[name] = kind


def kind_of(spec: PolicySpec) -> Kind:
    """The registry's entry for ``spec.kind``; ValueError naming the known kinds."""
    if spec.kind not in KINDS:
        raise ValueError(f"unknown policy {spec.kind!r} (known: {', '.join(KINDS)})")
    return KINDS[spec.kind]


def make_policy(spec: PolicySpec, context: PolicyContext = PolicyContext(), *,
                rng: np.random.Generator | None = None, smoothed=None) -> Policy:  # fmt: skip
    """The policy of ``spec`` in ``context``; its draws from ``rng`` (default:
    ``default_rng(spec.seed or 0)``). ValueError for an unknown kind, a kind that needs the
    office given none, or a spec the kind's builder refuses (a weights file that does not load:
    ``WeightsError``)."""
    kind = kind_of(spec)
    if kind.needs_office and context.geometry is None:
        raise ValueError(f"policy {spec.kind!r} needs the office's geometry (a PolicyContext)")
    if rng is None:
        rng = np.random.default_rng(spec.seed if spec.seed is not None else 0)
    policy = kind.build(spec, context, rng, smoothed)
    return ThinkAhead(policy, spec.ahead) if spec.ahead.enabled else policy
