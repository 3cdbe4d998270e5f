"""``./errand train birl`` and ``./errand train brs`` through the real command line: tiny budgets,
the ros__parameters output, and bad input refused with the file, the key and the reason, writing
nothing."""

import subprocess
from pathlib import Path

import pytest
import yaml

ROOT = Path(__file__).resolve().parents[2]
MDP = {
    "states": ["a", "b", "c"],
    "actions": ["left", "right"],
    "gamma": 0.9,
    "transitions": {
        "left": {"a": {"a": 1.0}, "b": {"a": 0.8, "b": 0.2}, "c": {"b": 0.8, "c": 0.2}},
        "right": {"a": {"b": 0.8, "a": 0.2}, "b": {"c": 0.8, "b": 0.2}, "c": {"c": 1.0}},
    },
    "reward": {"c": 1.0},
    "lattice": [1, 3],
}
DEMOS = {"demonstrations": [["a", "right"], ["b", "right"]], "trajectories": [[["c", "right"]]]}


def errand(*args):
    return subprocess.run([str(ROOT / "errand"), "train", *args], capture_output=True, text=True,
                          timeout=300)  # fmt: skip


def files(tmp_path, mdp=MDP, demos=DEMOS):
    (tmp_path / "mdp.yaml").write_text(yaml.safe_dump(mdp))
    (tmp_path / "demos.yaml").write_text(yaml.safe_dump(demos))
    return str(tmp_path / "mdp.yaml"), str(tmp_path / "demos.yaml")


TINY = ["--steps", "300", "--burn-in", "100", "--chains", "2", "--step", "1.0"]


@pytest.mark.parametrize("prior", ["uniform", "ising", "gaussian"])
def test_birl_writes_ros_parameters_with_the_posterior_and_its_policy(tmp_path, prior):
    mdp, demos = files(tmp_path)
    out = tmp_path / "r.yaml"
    res = errand(
        "birl", "--mdp", mdp, "--demos", demos, "--prior", prior, *TINY, "--out", str(out)
    )
    assert res.returncode == 0, res.stderr
    assert "acceptance rate" in res.stdout and f"wrote {out}" in res.stdout
    p = yaml.safe_load(out.read_text())["reward"]["ros__parameters"]
    assert p["states"] == ["a", "b", "c"] and len(p["reward_mean"]) == len(p["r_hat"]) == 3
    assert p["policy"][0] == "right" and 0 < p["acceptance_rate"] <= 1
    assert p["demonstrations"] == 3


def test_brs_shapes_the_mdps_own_reward(tmp_path):
    mdp, _ = files(tmp_path)
    out = tmp_path / "s.yaml"
    res = errand("brs", "--mdp", mdp, *TINY, "--out", str(out))
    assert res.returncode == 0, res.stderr
    p = yaml.safe_load(out.read_text())["reward"]["ros__parameters"]
    assert p["prior"] == "ising" and p["policy"][:2] == ["right", "right"]
    assert "keeps the optimal action in 3 of 3 evidence states" in res.stdout
    assert p["keeps_optimal_policy"] is True and p["reward_point"] == "posterior_mean"


def test_brs_writes_the_nearest_draw_that_keeps_the_policy_where_the_mean_does_not(tmp_path):
    """A mean of rewards whose draws keep the optimal policy need not keep it: here one draw
    keeps it (the reward at c) and three do not (at a); their mean pays most at a: every state
    turns left.
    The trainer writes the keeping draw; with none, nothing."""
    import numpy as np

    from errand.mdp import load_mdp
    from errand.rewards.birl import Posterior
    from errand_lab.train_rewards import changed_states, policy_keeping_point

    mdp = load_mdp(files(tmp_path)[0])
    evidence = np.array([[0, 1], [1, 1], [2, 1]])
    keep, flip = [0.0, 0.0, 1.0], [1.0, 0.0, 0.0]
    post = Posterior(np.array([[keep, flip, flip, flip]]), 0.5, 0, 4)
    assert changed_states(mdp, post.mean, evidence) == ["a", "b", "c"]
    point, changed, (kept, distinct) = policy_keeping_point(mdp, post, evidence)
    assert point.tolist() == keep and changed == ["a", "b", "c"] and (kept, distinct) == (1, 2)
    none = Posterior(np.array([[flip, flip]]), 0.5, 0, 2)
    assert policy_keeping_point(mdp, none, evidence)[0] is None


@pytest.mark.parametrize(
    "mdp,demos,extra,reason",
    [
        (MDP, {"demonstrations": [["z", "right"]]}, [],
         "demos.yaml: demonstrations[0]: unknown state 'z'"),
        (MDP, {"demonstrations": [["a", "jump"]]}, [], "demonstrations[0]: unknown action 'jump'"),
        (MDP, {"demonstrations": []}, [], "demos.yaml: demonstrations: empty"),
        ({**MDP, "transitions": {"left": {"a": {"a": 0.7}}}}, DEMOS, [],
         "mdp.yaml: transitions.left.a: probabilities sum to 0.7, not 1"),
        ({**MDP, "transitions": {"left": {"a": {"a": 1.2, "b": -0.2}}}}, DEMOS, [],
         "transitions.left.a.b: probability -0.2 is negative"),
        (MDP, DEMOS, ["--prior", "cauchy"], "unknown prior 'cauchy'"),
    ],
)  # fmt: skip
def test_bad_input_names_the_file_key_and_reason_and_writes_nothing(
    tmp_path, mdp, demos, extra, reason
):
    m, d = files(tmp_path, mdp, demos)
    out = tmp_path / "never.yaml"
    res = errand("birl", "--mdp", m, "--demos", d, *TINY, *extra, "--out", str(out))
    assert res.returncode == 2 and reason in res.stderr, res.stderr
    assert not out.exists()


def test_brs_with_the_knowledge_prior_reads_the_features_and_the_goal(tmp_path):
    mdp = {**MDP, "features": {"b": {"key": 1}, "c": {"door": 1}}}
    m, _ = files(tmp_path, mdp)
    out = tmp_path / "k.yaml"
    res = errand("brs", "--mdp", m, "--prior", "knowledge", "--goal", "open door", *TINY,
                 "--out", str(out))  # fmt: skip
    assert res.returncode == 0, res.stderr
    assert "goal features of 'open door': door 0.83, key 0.83" in res.stdout  # 2.5 / 3
    assert yaml.safe_load(out.read_text())["reward"]["ros__parameters"]["prior"] == "knowledge"
    res = errand("brs", "--mdp", m, "--prior", "knowledge", *TINY, "--out", str(out) + "x")
    assert res.returncode == 2 and "--prior knowledge needs --goal" in res.stderr
    assert not Path(str(out) + "x").exists()


def test_the_delivery_task_trains_from_the_office_and_from_episodes(tmp_path):
    out = tmp_path / "delivery_brs.yaml"
    # 300 steps do not find a reward that keeps the optimal action everywhere: refused, after
    # two more tries, naming the states, writing nothing
    res = errand("brs", "--task", "delivery", *TINY, "--out", str(out))
    assert res.returncode == 2, res.stdout[-2000:]
    assert "after 3 tries (alpha up to 20, 1200 steps a chain)" in res.stderr
    assert "corridor_east/seek" in res.stderr and "nothing written" in res.stderr
    assert "sampling again with alpha 10 and 600 steps a chain" in res.stdout
    assert not out.exists()
    res = errand("brs", "--task", "delivery", *TINY, "--allow-policy-change", "--out", str(out))
    assert res.returncode == 0, res.stderr
    assert "BRS: the mean reward changes the optimal action in" in res.stdout
    p = yaml.safe_load(out.read_text())["reward"]["ros__parameters"]
    assert p["keeps_optimal_policy"] is False
    assert p["task"] == "delivery" and p["states"][-1] == "done"
    assert "kitchen_counter/seek" in p["states"] and len(p["policy"]) == len(p["states"]) == 27
    assert all(a.startswith("go_") or a in ("pick_up", "deliver") for a in p["policy"])
    out = tmp_path / "delivery_birl.yaml"
    res = errand("birl", "--task", "delivery", "--episodes", "1", *TINY, "--out", str(out))
    assert res.returncode == 0, res.stderr
    assert "demonstrations from 1 episodes of the manual policy" in res.stdout
    assert yaml.safe_load(out.read_text())["reward"]["ros__parameters"]["demonstrations"] > 0


@pytest.mark.parametrize(
    "args,reason",
    [
        (["--task", "delivery", "--mdp", "x.yaml"], "give one of --mdp FILE and --task NAME"),
        (["--task", "delivery", "--office", "moon"], "--office moon"),
        (["--task", "delivery", "--bag", "/nonexistent/bag"], "/nonexistent/bag"),
    ],
)
def test_bad_task_input_is_refused_and_writes_nothing(tmp_path, args, reason):
    out = tmp_path / "never.yaml"
    res = errand("birl", *args, *TINY, "--out", str(out))
    assert res.returncode == 2 and reason in res.stderr, res.stderr
    assert not out.exists()
