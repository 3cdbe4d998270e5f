"""A policy as data (:class:`PolicySpec`) and the one way to build it (:func:`make_policy`).

A spec names the kind of policy (a key of :data:`KINDS`), that kind's settings, the reward it
earns (:class:`RewardSpec`: what the learner is trained with, what a planner's rollouts sum) and
the seed of its draws. policy_node turns its parameters into a spec, the trainer and the reward
trainers build one per episode, the episode runner and every benchmark name theirs; all of them
call ``make_policy(spec, context)``. The context is what the office gives a policy
(:class:`PolicyContext`: its geometry, the people's motion models and, headless only, the
simulator whose ground truth the oracles read).

Adding a kind: a ``build(spec, context, rng, smoothed)`` in the kind's own module and one line in
:data:`KINDS` (a kind that lives outside the core, such as errand_lab's oracles, calls
:func:`register`).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Callable

import numpy as np
from errand_spec import check_fields, spec

from . import manual, pouct, sarsa
from .core import Policy, Reward, ShapedReward
from .features import OfficeGeometry
from .manual import ManualConfig
from .pouct import PouctConfig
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
    kind : a key of :data:`KINDS` (manual, sarsa, pouct; oracle, oracle_priority and
        belief_order once errand_lab is imported).
    weights : sarsa: a weights file (config/policy/*.yaml), or the weight vector itself.
    sarsa : sarsa: the learner's settings; None: as the weights file says it was trained
        (:meth:`SarsaConfig.of_weights`; the defaults for a vector).
    epsilon, learning : sarsa: exploration probability; keep learning (Smoothed Sarsa backups).
    pouct : pouct: the planner's settings (its ``cost_per_s`` is the reward's).
    manual : manual: thesis 7.5.2's thresholds.
    reward : the reward.
    seed : the draws' seed: sarsa explores from ``default_rng(seed)`` and POUCT's k-th decision
        draws from ``default_rng([seed, k])``; None: from the generator ``make_policy`` is given.
    """

    kind: str = "manual"
    weights: str | tuple[float, ...] = ""
    sarsa: SarsaConfig | None = None
    epsilon: float = 0.0
    learning: bool = False
    pouct: PouctConfig = PouctConfig()
    manual: ManualConfig = ManualConfig()
    reward: RewardSpec = RewardSpec()
    seed: int | None = None

    def __post_init__(self):
        if not isinstance(self.kind, str) or not self.kind:
            raise ValueError(f"kind={self.kind!r}: expected a policy kind's name")
        if not isinstance(self.weights, str):  # a vector, kept hashable
            object.__setattr__(self, "weights", tuple(float(x) for x in self.weights))
        if not 0.0 <= self.epsilon <= 1.0:
            raise ValueError(f"epsilon={self.epsilon} is out of range [0, 1]")
        if self.kind == "sarsa" and not len(self.weights):
            raise ValueError("policy sarsa needs weights (a weights file)")

    def describe(self) -> str:
        """One line: the kind and what it decides with."""
        if self.kind == "sarsa":
            src = self.weights if isinstance(self.weights, str) else "given weights"
            c = self.sarsa or SarsaConfig()
            how = f"k {c.k}" if c.smoothing == "k" else f"mu {c.mu}"
            mode = c.state_mode if self.sarsa else "as trained"
            return (f"sarsa: weights {src}, state {mode}, Q {c.q_form}, learning "
                    f"{self.learning}, smoothing {how}")  # fmt: skip
        if self.kind == "pouct":
            c = self.pouct
            budget = f"{c.num_sims} simulations" if c.num_sims > 0 else f"{c.planning_time_s} s"
            return f"pouct: {budget} a decision, depth {c.max_depth}, {c.rollout} rollouts"
        if self.kind == "manual":
            m = self.manual
            return f"manual: act where P >= {m.believe}, else look {m.move_s} s"
        return self.kind


@dataclass(frozen=True)
class PolicyContext:
    """What the office gives a policy: its geometry, each person's ``EntityPrior`` (the region
    transition model POUCT plans with) and, headless only, the simulator's ``World`` (the
    oracles' ground truth; never reachable from a node)."""

    geometry: OfficeGeometry
    people: dict = field(default_factory=dict)
    world: object = None


#: A kind's builder: (spec, context, rng, smoothed) -> the policy. ``smoothed(t)`` gives the
#: smoothed beliefs at a past decision's stamp (a learning sarsa's backups), or None.
Builder = Callable[[PolicySpec, PolicyContext, np.random.Generator, object], Policy]

#: The registry of policy kinds.
KINDS: dict[str, Builder] = {"manual": manual.build, "sarsa": sarsa.build, "pouct": pouct.build}


def register(kind: str, builder: Builder) -> None:
    """Add a kind (or replace its builder: registering is idempotent)."""
    KINDS[kind] = builder


def make_policy(spec: PolicySpec, context: PolicyContext, *,
                rng: np.random.Generator | None = None, smoothed=None) -> Policy:  # fmt: skip
    """The policy of ``spec`` in ``context``; its draws from ``rng`` (default:
    ``default_rng(spec.seed or 0)``). ValueError for an unknown kind or a spec the kind's
    builder refuses (a weights file that does not load: ``WeightsError``)."""
    if spec.kind not in KINDS:
        raise ValueError(f"unknown policy {spec.kind!r} (known: {', '.join(KINDS)})")
    if rng is None:
        rng = np.random.default_rng(spec.seed if spec.seed is not None else 0)
    return KINDS[spec.kind](spec, context, rng, smoothed)
