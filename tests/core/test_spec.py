"""The one way a policy is built: a PolicySpec of each kind gives its policy, the registry names
the kinds it knows, and the reward a spec names charges what its fields say."""

from dataclasses import replace

import numpy as np
import pytest
from errand.policy import ManualPolicy, Reward, ShapedReward
from errand.policy.features import FEATURES, OfficeGeometry
from errand.policy.pouct import PouctConfig, PouctPolicy
from errand.policy.sarsa import SarsaConfig, SarsaPolicy
from errand.policy.spec import (
    KINDS,
    Kind,
    PolicyContext,
    PolicySpec,
    RewardSpec,
    make_policy,
    register,
)
from errand.policy.weights import WeightsError, save_weights
from errand.tracking.models import EntityPrior

REGIONS = [("a", (0.0, 0.0), np.eye(2) * 0.1), ("b", (8.0, 0.0), np.eye(2) * 0.1)]
GEO = OfficeGeometry.build(REGIONS, [], [(0, 1, 8.0)], camera_range_m=4.0)
CONTEXT = PolicyContext(GEO, {"ann": EntityPrior("ann", np.array([0.5, 0.5]), np.eye(2), 1.0)})


def test_each_kind_of_spec_builds_its_policy_with_its_settings(tmp_path):
    manual = make_policy(PolicySpec("manual", manual=replace(PolicySpec().manual, move_s=9.0)),
                         CONTEXT)  # fmt: skip
    assert isinstance(manual, ManualPolicy) and manual.move_s == 9.0
    w = np.zeros(len(FEATURES))
    w[0] = -1.5
    path = save_weights(tmp_path / "w.yaml", w, {"state_mode": "belief", "act_min": 0.25})
    learned = make_policy(PolicySpec("sarsa", weights=str(path)), CONTEXT)
    assert isinstance(learned, SarsaPolicy) and learned.weights[0] == -1.5
    assert (learned.config.state_mode, learned.config.act_min) == ("belief", 0.25)  # as trained
    spec = PolicySpec("sarsa", weights=w, sarsa=SarsaConfig(k=0), epsilon=0.2, learning=True)
    given = make_policy(spec, CONTEXT, rng=np.random.default_rng(1))
    assert given.config.k == 0 and given.epsilon == 0.2 and given.learning
    budget = PouctConfig(num_sims=5, planning_time_s=0.0)
    spec = PolicySpec("pouct", pouct=budget, reward=RewardSpec(cost_per_s=2.0), seed=4)
    planner = make_policy(spec, CONTEXT)
    assert isinstance(planner, PouctPolicy) and planner.config.cost_per_s == 2.0
    assert planner.seed == 4 and set(planner.people) == {"ann"}


def test_a_spec_is_frozen_and_hashable_with_its_weights_as_a_vector():
    spec = PolicySpec("sarsa", weights=np.arange(3.0))
    assert spec.weights == (0.0, 1.0, 2.0) and hash(spec) == hash(
        PolicySpec("sarsa", weights=[0, 1, 2])
    )
    with pytest.raises(AttributeError):
        spec.kind = "manual"


@pytest.mark.parametrize(
    "make,match",
    [
        (lambda: make_policy(PolicySpec("psychic"), CONTEXT), r"unknown policy 'psychic'"),
        (lambda: make_policy(PolicySpec("sarsa"), CONTEXT), "policy sarsa needs weights"),
        (lambda: make_policy(PolicySpec("pouct")), "needs the office's geometry"),
        (lambda: PolicySpec(epsilon=2.0), r"epsilon=2.0 is out of range \[0, 1\]"),
        (lambda: RewardSpec(cost_per_s=-1.0), r"cost_per_s=-1.0 is out of range"),
        (lambda: make_policy(PolicySpec("sarsa", weights="/nowhere.yaml"), CONTEXT),
         "no such weights file"),
    ],
)  # fmt: skip
def test_a_bad_spec_is_refused_with_the_reason(make, match):
    with pytest.raises((ValueError, WeightsError), match=match):
        make()


def test_a_kind_registered_outside_the_core_is_built_like_the_rest():
    build = lambda spec, context, rng, smoothed: ManualPolicy(believe=0.9)  # noqa: E731
    register("always_manual", Kind(build, lambda spec: "always manual", needs_office=False))
    try:
        assert make_policy(PolicySpec("always_manual")).believe == 0.9  # no office needed
        assert PolicySpec("always_manual").describe() == "always manual"
    finally:
        KINDS.pop("always_manual")


def test_the_reward_a_spec_names_charges_the_fail_cost_on_failed_and_timed_out_acts():
    reward = RewardSpec(fail_cost=30.0, shaped=ShapedReward(picked_up=2.0)).build()
    events = ["failed", "timed_out", "picked_up", "delivered"]
    assert reward(2.0, (5.0,), events) == pytest.approx(5.0 - 2.0 + 2.0 - 60.0)
    assert RewardSpec().build() == Reward()
