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
    res = errand("brs", "--task", "delivery", *TINY, "--out", str(out))
    assert res.returncode == 0, res.stderr
    p = yaml.safe_load(out.read_text())["reward"]["ros__parameters"]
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
