"""POUCT guided by what Smoothed Sarsa learned: the learned Q as the root's action prior.

At each decision the learned policy (errand.policy.sarsa, its weights file unchanged) scores its
own candidates on the tracker's belief, as it would to act (a move to a region takes the best of
its moves there, one a task). POUCT (errand.policy.pouct: the same
model, particles and budget) then searches with pomdp-py's ``ActionPrior`` hook: at the root only
the learned Q's ``top`` best candidates and the manual policy's own choice are expanded (Silver
and Veness' preferred actions: a small budget is spent on the actions worth comparing, not spread
over every region of every task); deeper in the tree every valid action is, since the learned
features read a belief, which a simulated state has none of. The rollouts are the manual rule on
the history (``rollout: belief``), for the same reason and because they must be cheap: at 0.1 s a
decision a rollout that featurised every step would leave a few dozen simulations.

Q is a discounted return (0.995 a second) and the search's values undiscounted ones: the prior
takes Q's order, not its values (every preferred action starts as every node does, unvisited:
errand.policy.pouct.INIT_VISITS).

Each decision's contributions are, for every candidate, its learned Q (``prior_q``), the mean of
its simulated returns (``value``, nan where it was not searched) and its simulations
(``visits``); ``base`` is the manual policy's own choice.
"""

from __future__ import annotations

import math
import os
import random
import time
from dataclasses import dataclass, replace

import numpy as np
import pomdp_py
from errand_spec import check_fields, spec

from .ahead import AheadConfig
from .core import Decision, PolicyState
from .pouct import (
    INIT_VALUE,
    INIT_VISITS,
    BeliefRollout,
    Model,
    PouctConfig,
    PouctPolicy,
    belief_of,
    returns_mean,
)
from .rollout import ManualOnBelief


#: The manual policy's threshold (thesis 7.5.2): it acts where P(entity) >= this.
BELIEVE = 0.5


@dataclass(frozen=True)
class GuidedConfig:
    """The guide's settings (the search's are a PouctConfig's)."""

    top: int = spec(2, 1, 1000, "the root searches the learned Q's best this many candidates "
                    "and the manual policy's choice")  # fmt: skip

    def __post_init__(self):
        check_fields(self)


class RootPrior(pomdp_py.ActionPrior):
    """pomdp-py's action prior: ``root`` (the preferred root actions) at the empty history,
    every valid action elsewhere; each starting as INIT_VISITS visits of INIT_VALUE."""

    def __init__(self, actions: BeliefRollout, root: list):
        self.actions, self.root = actions, root

    def get_preferred_actions(self, state, history):
        chosen = self.root if not history else self.actions.get_all_actions(state, history)
        return {(a, INIT_VISITS, INIT_VALUE) for a in chosen}


class GuidedPolicy(PouctPolicy):
    """POUCT with the learned Q as its root's action prior (see the module docstring).
    ``guide`` is the learned policy (a greedy ``SarsaPolicy``) whose ``scores`` give Q."""

    name = "guided"

    def __init__(self, geometry, people: dict, guide, config: PouctConfig = PouctConfig(),
                 guided: GuidedConfig = GuidedConfig(), *,
                 rng: np.random.Generator | None = None, seed: int | None = None):  # fmt: skip
        super().__init__(geometry, people, replace(config, rollout="belief"), rng=rng,
                         seed=seed)  # fmt: skip
        self.guide, self.guided = guide, guided

    def decide(self, state: PolicyState, reward: float = 0.0, elapsed_s: float = 0.0):
        t0 = time.perf_counter()
        self.next_draws()
        ready = self.prepared(state)
        if ready is None or not ready[2]:
            return None
        problem, start, cands = ready
        q = self.learned_q(state, cands)
        c = self.config
        beliefs = [belief_of(state, e) for e in problem.entities]
        base = ManualOnBelief(
            problem,
            beliefs,
            BELIEVE,
            Model(problem, c, self.rng),
            lambda slot, dt: None,
            state.region_names,
        ).act(start[0], [])
        j = next((n for n, a in enumerate(cands) if a == base), -1)
        preferred = set(np.argsort(-q, kind="stable")[: self.guided.top].tolist())
        if j >= 0:
            preferred.add(j)
        root = [cands[i] for i in sorted(preferred)]
        random.seed(int(self.rng.integers(2**63)))
        actions = BeliefRollout(problem, self.order(state, problem))
        agent = pomdp_py.Agent(pomdp_py.Particles(start), actions,
                               blackbox_model=Model(problem, c, self.rng))  # fmt: skip
        prior = RootPrior(actions, root)

        def search(sims: int, seconds: float):
            planner = pomdp_py.POUCT(
                max_depth=c.max_depth, planning_time=seconds, num_sims=sims,
                discount_factor=c.discount, exploration_const=c.exploration_const,
                rollout_policy=actions, num_visits_init=INIT_VISITS, value_init=INIT_VALUE,
                action_prior=prior,
            )  # fmt: skip
            planner.plan(agent)
            return planner.last_num_sims

        # The first simulation makes the root and rolls out from it; pomdp-py hangs every action
        # of that rollout on the root, so the root is pruned to the prior's actions after it.
        sims = search(1, -1.0)
        tree = agent.tree
        for a in [a for a in tree.children if a not in set(root)]:
            del tree.children[a]
        if c.num_sims > 1:
            sims += search(c.num_sims - 1, -1.0)
        elif c.num_sims < 1:
            sims += search(-1, max(c.planning_time_s - (time.perf_counter() - t0), 1e-3))
        nodes = [tree[a] if tree is not None and i in preferred else None
                 for i, a in enumerate(cands)]  # fmt: skip
        values = np.array([returns_mean(n) if n is not None else math.nan for n in nodes])
        visits = np.array([n.num_visits - INIT_VISITS if n is not None else 0 for n in nodes])
        if not np.isfinite(values).any():
            return None
        i = int(np.nanargmax(values))
        think = time.perf_counter() - t0
        self.last = {"sims": sims, "think_s": think}
        why = {"names": ["prior_q", "value", "visits"],
               "values": [[float(a), float(v), float(n)] for a, v, n in zip(q, values, visits)],
               "base": j}  # fmt: skip
        return Decision(state.t, [a.action for a in cands], values, i, False, reward, elapsed_s,
                        0.0, why, think)  # fmt: skip

    def learned_q(self, state: PolicyState, cands: list) -> np.ndarray:
        """Each candidate's Q as the learned policy scores its own candidates: an act's own Q, a
        move's the best of the learned policy's moves to that region (it has one a task, and a
        move's features read its task); nan where the learned policy has no such action."""
        own = self.guide.allowed(state)
        best: dict = {}
        for a, v in zip(own, np.asarray(self.guide.scores(state, own), dtype=float)):
            best[a.key()] = max(best.get(a.key(), -math.inf), float(v))
        return np.array([best.get(a.action.key(), math.nan) for a in cands])


def build(spec, context, rng, smoothed) -> GuidedPolicy:
    """The guided planner of a ``PolicySpec``: the learned policy of ``spec.weights`` (greedy,
    not learning; errand.policy.sarsa.build) as the guide, POUCT's settings of ``spec.pouct``
    with the reward's cost per second, and ``spec.guided``."""
    from . import sarsa

    if not len(spec.weights):
        raise ValueError("policy guided needs weights (a weights file: its guide)")
    guide = sarsa.build(replace(spec, kind="sarsa", epsilon=0.0, learning=False,
                                ahead=AheadConfig()), context, rng, None)  # fmt: skip
    config = replace(spec.pouct, cost_per_s=spec.reward.cost_per_s)
    return GuidedPolicy(context.geometry, context.people, guide, config, spec.guided, rng=rng,
                        seed=spec.seed)  # fmt: skip


def describe(spec) -> str:
    c = spec.pouct
    budget = f"{c.num_sims} simulations" if c.num_sims > 0 else f"{c.planning_time_s} s"
    weights = os.path.basename(spec.weights) if isinstance(spec.weights, str) else "given weights"
    return (
        f"guided: POUCT, {budget} a decision, the root's actions the learned Q's best "
        f"{spec.guided.top} of {weights or 'no weights'} and the manual policy's, "
        "belief rollouts"
    )
