"""The rollout algorithm (Bertsekas) on the tracker's belief: a planner that is never worse than
its base policy when its model is faithful, and so the check on the model.

At each decision, for every candidate action (POUCT's: errand.policy.pouct), ``num_samples``
states are drawn from the tracker's belief; from each, the candidate is simulated in POUCT's model
(the same durations, finds, people's walks and rewards, :class:`errand.policy.pouct.Model`) and
then the manual policy (thesis 7.5.2) to the end of the tasks, or ``max_steps`` actions. The
candidate with the best mean return is taken, if it beats the base policy's own choice on the
common draws by ``margin_z`` standard errors of their paired difference (else the base's choice:
among many noisy means the largest is biased upwards, and an alternative must earn its place).
Every candidate meets the same draws (common random numbers: sample k of every candidate starts
from the same state and draws from the same generator), so their differences are the actions',
not the noise's.

The base policy (:class:`ManualOnBelief`) is the manual policy as it acts in the graph: it keeps
its own belief of each needed entity, the decision's belief updated by what the simulated actions
saw (seen: there; looked at with a pick-up or a delivery and not seen: not there; a move that did
not see it: less likely there by ``move_sees``), serves the held task first, else the highest
priority, acts where the entity is believed (P >= ``believe``) and otherwise moves to its most
likely region. Since it is one of the candidates' continuations, the planner's choice is no worse
than the manual policy's own in the model's expectation.

Each decision's ``contributions["base"]`` is the index of the base policy's own choice among its
candidates (the manual policy's, on the decision's belief), so a run counts how often the planner
departs from it. The budget is ``num_samples`` draws (reproducible for a seed), or at most that
many within ``planning_time_s`` of wall time (every candidate gets each draw in turn until the
time is spent); the thinking's wall time is the decision's ``think_s``, as POUCT's.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, replace

import numpy as np
from errand_spec import check_fields, spec

from .core import DELIVER, MOVE_TO, PICK_UP, Action, Decision, Policy, PolicyState, serve
from .pouct import MacroAction, Model, PouctConfig, PouctPolicy, Problem, State, belief_of, valid


@dataclass(frozen=True)
class RolloutConfig:
    """The rollout planner's budget and base policy (the model's terms are a PouctConfig's)."""

    num_samples: int = spec(32, 1, 100_000, "states drawn from the belief per candidate (most)")
    planning_time_s: float = spec(0.0, 0.0, 60.0, "wall s a decision (0: num_samples alone)")
    max_steps: int = spec(60, 1, 10_000, "actions a simulation runs at most")
    believe: float = spec(0.5, 0.0, 1.0, "the base policy acts where P(entity) >= this",
                          lo_open=True)  # fmt: skip
    margin_z: float = spec(1.0, 0.0, 10.0, "another action replaces the base policy's only when "
                           "its paired gain is this many standard errors above 0")  # fmt: skip

    def __post_init__(self):
        check_fields(self)


class ManualOnBelief:
    """The manual policy in the planner's model, acting on its own belief (see the module
    docstring). ``prior[slot]`` is the decision's belief of each needed entity;
    ``transition(slot, dt)`` the (R, R) matrix a person's region moves by in ``dt`` seconds
    (None for an object). It may act in any region, as the manual policy does once its belief
    has moved there."""

    def __init__(self, problem: Problem, prior: list[np.ndarray], believe: float, model: Model,
                 transition, region_names) -> None:  # fmt: skip
        self.p, self.prior, self.believe, self.model = problem, prior, believe, model
        self.transition, self.names = transition, list(region_names)
        self._acts: dict = {}

    def belief(self, slot: int, history) -> np.ndarray:
        """The base's belief of a needed entity after ``history`` [(action, observation, the
        region it started from, its duration)]: a person's spreads by their transition model over
        each action's duration; seen: there; not seen: each region less likely by the chance the
        action would have seen it there."""
        b = self.prior[slot].copy()
        regions = range(len(b))
        for a, o, at, dt in history:
            P = self.transition(slot, dt)
            if P is not None:
                b = b @ P
            if o.seen and o.seen[slot] >= 0:
                b = np.zeros_like(b)
                b[o.seen[slot]] = 1.0
            else:
                b *= 1.0 - np.array([self.model.p_see(at, a, q) for q in regions])
            total = b.sum()
            b = b / total if total > 0 else self.prior[slot].copy()
        return b

    def _act(self, task: int, kind: int, region: int) -> MacroAction:
        key = (task, kind, region)
        if key not in self._acts:
            view = self.p.tasks[task]
            self._acts[key] = MacroAction(
                kind, region, task, serve(view, self.names[region], kind == DELIVER)
            )
        return self._acts[key]

    def act(self, state: State, history) -> MacroAction | None:
        p = self.p
        if state.held >= 0:
            t, kind, slot = state.held, DELIVER, p.person_slot[state.held]
        elif state.open:
            t = max(state.open, key=lambda k: (p.tasks[k].priority, -k))
            kind, slot = PICK_UP, p.obj_slot[t]
        else:
            return None
        b = self.belief(slot, history)
        r = int(np.argmax(b))  # the likeliest region: act when believed there, else look
        move = MacroAction(MOVE_TO, r, -1, Action(MOVE_TO, self.names[r], duration_s=600.0))
        if b[r] >= self.believe or not valid(move, state, p.here):
            return self._act(t, kind, r)
        return move


class RolloutPolicy(Policy):
    """Bertsekas' rollout on the belief, the manual policy as its base (see the module
    docstring). ``model`` holds the model's terms (POUCT's); ``seed`` makes each decision's draws
    ``default_rng([seed, k])`` for its k-th decision, else they come from ``rng`` in turn."""

    name = "rollout"

    def __init__(self, geometry, people: dict, model: PouctConfig = PouctConfig(),
                 config: RolloutConfig = RolloutConfig(), *,
                 rng: np.random.Generator | None = None, seed: int | None = None):  # fmt: skip
        self.config, self.model_config = config, model
        # the model's pieces (the problem, its particles) are POUCT's
        draws = replace(model, num_particles=config.num_samples)
        self._pomdp = PouctPolicy(geometry, people, draws, rng=rng, seed=None)
        self.rng = rng if rng is not None else np.random.default_rng(0)
        self.seed, self.decisions = seed, 0
        self.last: dict = {}

    @property
    def pomdp(self) -> PouctPolicy:
        """The POUCT policy whose pieces (problem, particles) the planner draws with."""
        return self._pomdp

    def _transition(self, problem: Problem):
        """(slot, dt) -> a person's region transition matrix over dt seconds (None: an object)."""
        pomdp = self._pomdp

        def transition(slot: int, dt: float):
            who = problem.entities[slot]
            if who not in pomdp.people or problem.moves[slot] is None:
                return None
            return pomdp.transition(who, dt)

        return transition

    def candidates(self, state: PolicyState):
        return self._pomdp.candidates(state)

    def scores(self, state, candidates):  # the simulations score them: see decide
        raise NotImplementedError("RolloutPolicy scores its candidates by simulation (decide)")

    def _return(self, problem: Problem, base: ManualOnBelief, start: State, first: MacroAction,
                rng: np.random.Generator) -> float:  # fmt: skip
        model = Model(problem, self.model_config, rng)
        s, total, history, a = start, 0.0, [], first
        for _ in range(self.config.max_steps):
            before = s
            s, o, r, _ = model.sample(s, a)
            total += r
            history.append((a, o, before.at, model.duration(before, a, o.ok)))
            if not s.open:
                break
            a = base.act(s, history)
            if a is None:
                break
        return float(total)

    def decide(self, state: PolicyState, reward: float = 0.0, elapsed_s: float = 0.0):
        t0 = time.perf_counter()
        if self.seed is not None:
            self.rng = np.random.default_rng([self.seed, self.decisions])
        self.decisions += 1
        pomdp = self._pomdp
        pomdp.rng = self.rng
        ready = pomdp.prepared(state)
        if ready is None or not ready[2]:
            return None
        problem, starts, cands = ready
        c = self.config
        prior = [belief_of(state, e) for e in problem.entities]
        model = Model(problem, self.model_config, self.rng)
        base = ManualOnBelief(problem, prior, c.believe, model, self._transition(problem),
                              state.region_names)  # fmt: skip
        seeds = self.rng.integers(2**63, size=len(starts))
        returns = np.full((len(cands), len(starts)), np.nan)
        k = 0
        while k < len(starts):
            for i, a in enumerate(cands):
                returns[i, k] = self._return(problem, base, starts[k], a,
                                             np.random.default_rng(int(seeds[k])))  # fmt: skip
            k += 1
            if c.planning_time_s > 0 and time.perf_counter() - t0 >= c.planning_time_s:
                break
        values = returns[:, :k].mean(axis=1)
        i = int(np.argmax(values))
        first = base.act(
            starts[0], []
        )  # the base policy's own choice (the belief's, not a draw's)
        j = next((n for n, a in enumerate(cands) if a == first), None)
        if j is not None and i != j:  # the best must beat it on the common draws, clearly
            gain = returns[i, :k] - returns[j, :k]
            se = gain.std(ddof=1) / np.sqrt(k) if k > 1 else np.inf
            if not gain.mean() - c.margin_z * se > 0:
                i = j
        think = time.perf_counter() - t0
        self.last = {"samples": k, "think_s": think}
        why = {"names": ["value", "samples"], "values": [[float(v), float(k)] for v in values],
               "base": -1 if j is None else j}  # fmt: skip
        return Decision(state.t, [a.action for a in cands], values, i, False, reward, elapsed_s,
                        0.0, why, think)  # fmt: skip


def build(spec, context, rng, smoothed) -> RolloutPolicy:
    """The rollout planner of a ``PolicySpec``: its budget (``spec.rollout``), the model's terms
    of ``spec.pouct`` with the reward's cost per second, on the context's geometry and people."""
    model = replace(spec.pouct, cost_per_s=spec.reward.cost_per_s)
    return RolloutPolicy(context.geometry, context.people, model, spec.rollout, rng=rng,
                         seed=spec.seed)  # fmt: skip


def describe(spec) -> str:
    c = spec.rollout
    budget = f"{c.planning_time_s} s" if c.planning_time_s > 0 else f"{c.num_samples} samples"
    return f"rollout: the manual policy as base, {budget} a decision, at most {c.max_steps} steps"
