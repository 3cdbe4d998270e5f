"""The guided planner: the learned Q picks the root's actions (its best ``top`` and the manual
policy's choice), the search values only those, on the same model as POUCT."""

import numpy as np
import pytest

from errand.policy.core import PICK_UP
from errand.policy.guided import GuidedConfig, GuidedPolicy
from errand.policy.pouct import PouctConfig, PouctPolicy
from errand.policy.spec import PolicyContext, PolicySpec, make_policy
from line_office import GEO, STAY, state
from office_sim import CONFIG_DIR

CONFIG = PouctConfig(num_sims=400, planning_time_s=0.0, speed_mps=1.0, turn_s=4.0,
                     handle_s=1.0, step_s=2.0, cost_per_s=1.0)  # fmt: skip
SPREAD = {"cup": np.array([0.3, 0.4, 0.3]), "ann": np.array([0.0, 0.0, 1.0])}


class Guide:
    """A learned policy whose Q prefers the actions at ``region``, then the others in order; its
    candidates are the learned policy's (a move to a region for each task)."""

    def __init__(self, region: str):
        self.region = region

    def allowed(self, state):
        return PouctPolicy(GEO, {"ann": STAY}).candidates(state)

    def scores(self, state, candidates):
        return np.array([10.0 if a.region == self.region else -float(i)
                         for i, a in enumerate(candidates)])  # fmt: skip


def decide(guide, beliefs, top=1, config=CONFIG, seed=3):
    policy = GuidedPolicy(GEO, {"ann": STAY}, guide, config, GuidedConfig(top=top),
                          rng=np.random.default_rng(seed))  # fmt: skip
    return policy.decide(state(beliefs))


def test_the_root_searches_the_learned_qs_best_and_the_manual_policys_choice_alone():
    """The cup is anywhere (the manual policy looks at b, its likeliest region); the guide
    prefers c: only the actions at c (top 1: the best) and the manual policy's are searched."""
    d = decide(Guide("c"), SPREAD, top=1)
    names, rows = d.contributions["names"], d.contributions["values"]
    assert names == ["prior_q", "value", "visits"]
    searched = [i for i, (q, v, n) in enumerate(rows) if n > 0]
    assert len(searched) == 2 and d.contributions["base"] in searched
    assert any(d.candidates[i].region == "c" for i in searched)
    assert all(np.isnan(rows[i][1]) for i in range(len(rows)) if i not in searched)
    assert sum(n for _, _, n in rows) == CONFIG.num_sims - 1
    assert d.chosen_index in searched
    guide = Guide("c")
    own = guide.allowed(state(SPREAD))
    q = dict(zip((a.key() for a in own), guide.scores(None, own)))
    assert [q for q, _, _ in rows] == [q[a.key()] for a in d.candidates]


def test_with_a_certain_belief_it_picks_up_where_the_cup_is_whatever_the_guide_prefers():
    certain = {"cup": np.array([0.0, 1.0, 0.0]), "ann": np.array([0.0, 0.0, 1.0])}
    d = decide(Guide("a"), certain, top=2)
    assert (d.chosen.type, d.chosen.region) == (PICK_UP, "b")  # the manual policy's, searched


def test_a_spec_builds_it_on_the_shipped_weights_and_refuses_no_weights():
    ctx = PolicyContext(GEO, {"ann": STAY})
    spec = PolicySpec("guided", weights=str(CONFIG_DIR / "policy" / "learned.yaml"),
                      pouct=CONFIG, guided=GuidedConfig(top=2), seed=1)  # fmt: skip
    policy = make_policy(spec, ctx)
    assert isinstance(policy, GuidedPolicy) and policy.guided.top == 2
    d = policy.decide(state(SPREAD))
    assert d is not None and sum(n for _, _, n in d.contributions["values"]) == 399
    assert "guided" in spec.describe()
    with pytest.raises(ValueError, match="policy guided needs weights"):
        make_policy(PolicySpec("guided"), ctx)
    with pytest.raises(ValueError, match="top=0"):
        GuidedConfig(top=0)
