"""errand_lab's one episode runner: offices by name, generated seed or file; completion times
capped at the time limit; the policy trainer's settings read back from an older run's files."""

from pathlib import Path

import numpy as np
import pytest

from errand.policy import ManualPolicy
from errand.policy.spec import PolicySpec, make_policy
from errand_lab.episode import load_office_named, make_episode, run_episode
from errand_lab.train_policy import TrainSettings, settings_from

DATA = Path(__file__).resolve().parents[1] / "graph" / "data"


@pytest.mark.parametrize("office", ["default", "twin_corridor", "generated-7",
                                    "generated_two_sided-7",
                                    str(DATA / "vault_office.yaml")])  # fmt: skip
def test_an_office_by_name_generated_seed_or_file(office):
    ep = make_episode(office, seed=2, n_tasks=2)
    assert len(ep.tasks) == 2 and ep.geometry.names == tuple(r.name for r in ep.office.regions)
    assert ep.office.name == load_office_named(office).name


def test_generated_office_names_say_their_layout_and_training_draws_each_kind():
    from errand_lab.episode import generated_kind, office_exists
    from errand_lab.train_policy import training_spec

    assert generated_kind("generated-7") == ("corridor", 7)
    assert generated_kind("generated_two_sided") == ("two_sided", None)
    assert generated_kind("generated-x") is None and generated_kind("default") is None
    assert load_office_named("generated_two_sided-7").name == "generated_two_sided_7"
    assert load_office_named("generated_two_sided", gen_seed=7).name == "generated_two_sided_7"
    assert office_exists("generated_two_sided-3") and not office_exists("generated_three-3")
    offices = ("default", "generated_two_sided")
    TrainSettings(offices=offices)  # accepted
    specs = [training_spec(0, i, offices, (2,)) for i in range(20)]
    kinds = {s.office for s in specs}
    assert kinds == set(offices)
    assert all((s.gen_seed > 0) == (s.office == "generated_two_sided") for s in specs)


def test_an_unfinished_task_counts_as_the_time_limit():
    ep = make_episode(DATA / "vault_office.yaml", DATA / "vault_two_tasks.yaml")
    out = run_episode(ep, ManualPolicy(), rng=np.random.default_rng(0), time_limit_s=60.0)
    assert not out.finished and out.unfinished_tasks == 2  # the key is out of reach
    assert out.total_s == 60.0 and out.sum_s == 120.0
    assert np.isnan(out.result.total_completion_s)  # the raw result keeps NaN


def test_an_unknown_policy_is_refused_by_name():
    with pytest.raises(ValueError, match="unknown policy 'psychic'"):
        make_policy(PolicySpec("psychic"), make_episode("default", seed=0, n_tasks=1).context)


def test_settings_written_before_lag_s_and_mu_read_back():
    old = {"k": 2, "alpha": 0.05, "gamma": 0.995, "state_mode": "most_likely", "particles": 300,
           "lag_updates": 240, "time_limit_s": 1800.0, "offices": ["default", "generated"],
           "sizes": [1, 2, 3], "seed": 0, "workers": 2, "epsilon": 0.3, "epsilon_min": 0.02,
           "epsilon_episodes": 500, "eval_every": 100, "eval_seeds": 6}  # fmt: skip
    s = settings_from(old)
    assert s.lag_s == 120.0 and s.lag_updates == 240 and s.smoothing == "k" and s.mu == 0.9
    assert s.offices == ("default", "generated") and s.sizes == (1, 2, 3)
    assert settings_from(s.resumable()) == TrainSettings(**{**s.resumable(), "episodes": 4000,
                                                             "offices": s.offices,
                                                             "sizes": s.sizes})  # fmt: skip
    with pytest.raises(ValueError, match="no office 'mars'"):
        TrainSettings(offices=("mars",))


def test_a_checkpoint_written_before_lag_s_mu_and_the_new_features_resumes(tmp_path):
    from errand.policy.sarsa import zero_weights
    from errand_lab.train_policy import Checkpoint, train

    settings = TrainSettings(episodes=2, workers=1, eval_seeds=1)
    old = settings.resumable()
    old["lag_updates"] = settings.lag_updates  # as the first trainer wrote it
    for key in ("lag_s", "smoothing", "mu", "shaped_reward", "shaped_scale"):
        old.pop(key)
    done = {"mean_total_s": 1.0, "unfinished": 0, "episodes": 3, "totals_s": [1.0] * 3}
    from errand.policy.features import BASIC_FEATURES, FEATURES

    w14 = [0.5] * len(BASIC_FEATURES)  # a file of the 14 basic features
    Checkpoint(old, 2, w14, [{"episode": 2, **done}], done).save(tmp_path / "checkpoint.json")
    state = train(settings, tmp_path, zero_weights(), resume=True, log=lambda *_: None)
    assert state.episode == 2 and state.settings == old  # resumed, nothing run again
    assert state.weights == w14 + [0.0] * (len(FEATURES) - len(BASIC_FEATURES))
    with pytest.raises(ValueError, match="run without --resume"):
        train(TrainSettings(episodes=2, workers=1, eval_seeds=1, k=0), tmp_path,
              zero_weights(), resume=True, log=lambda *_: None)  # fmt: skip


def test_a_decisions_thinking_is_charged_to_the_sim_clock():
    """A policy that thinks 7 s a decision: its first command starts 7 sim s after the start,
    the robot standing still meanwhile; uncharged, it starts at once."""

    class Slow(ManualPolicy):
        def decide(self, state, reward=0.0, elapsed_s=0.0):
            d = super().decide(state, reward, elapsed_s)
            if d is not None:
                d.think_s = 7.0
            return d

    starts = {}
    for charge in (True, False):
        ep = make_episode("default", seed=2, n_tasks=1)
        out = run_episode(ep, Slow(), rng=np.random.default_rng(2), charge_thinking=charge)
        first = next(e for e in out.result.outcomes)
        starts[charge] = first.t - first.elapsed_s  # when its command started
        assert out.finished
    assert starts[True] == pytest.approx(7.0, abs=0.06) and starts[False] == pytest.approx(0.0)
