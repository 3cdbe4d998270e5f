"""``./errand train policy`` through the real command line: a tiny budget, the weights file, the
learning curve, determinism for a seed and a worker count, and --resume."""

import json
import re
import subprocess
from pathlib import Path

import numpy as np
import pytest

from errand.policy.weights import load_weights

ROOT = Path(__file__).resolve().parents[2]
TINY = ["--workers", "2", "--eval-every", "2", "--eval-seeds", "1", "--sizes", "1,2",
        "--offices", "default,generated", "--seed", "5"]  # fmt: skip


def train(tmp_path, name, *extra):
    out = subprocess.run(
        [str(ROOT / "errand"), "train", "policy", *TINY, "--out", str(tmp_path / f"{name}.yaml"),
         "--run-dir", str(tmp_path / name), *extra],
        capture_output=True, text=True, timeout=600,
    )  # fmt: skip
    assert out.returncode == 0, out.stdout[-3000:] + out.stderr[-3000:]
    return out


@pytest.mark.timeout(900)
def test_a_tiny_training_run_writes_weights_a_curve_and_resumes_to_the_same_result(tmp_path):
    once = train(tmp_path, "a", "--episodes", "4")
    assert "wrote" in once.stdout and "use it: ./run.sh --policy sarsa --weights" in once.stdout
    w_a, trained = load_weights(tmp_path / "a.yaml")
    assert trained["episodes"] == 4 and np.any(w_a != 0)
    curve = json.loads((tmp_path / "a" / "curve.json").read_text())
    assert [c["episode"] for c in curve["curve"]] == [0, 2, 4]
    last = curve["curve"][-1]  # every evaluation keeps its weights and per-scenario totals
    assert last["weights"] == w_a.tolist() and len(last["totals_s"]) == 3
    assert last["mean_total_s"] == pytest.approx(np.mean(last["totals_s"]))
    assert (tmp_path / "a" / "curve.png").stat().st_size > 1000
    # Two episodes, then two more with --resume: the same weights as four at once.
    train(tmp_path, "b", "--episodes", "2")
    resumed = train(tmp_path, "b", "--episodes", "4", "--resume")
    assert "resuming" in resumed.stdout
    w_b, _ = load_weights(tmp_path / "b.yaml")
    np.testing.assert_array_equal(w_a, w_b)
    # Other settings than the checkpoint's are refused, not mixed in.
    bad = subprocess.run(
        [str(ROOT / "errand"), "train", "policy", *TINY, "--k", "0", "--episodes", "6",
         "--run-dir", str(tmp_path / "b"), "--out", str(tmp_path / "c.yaml"), "--resume"],
        capture_output=True, text=True, timeout=600,
    )  # fmt: skip
    assert bad.returncode == 2 and "run without --resume" in bad.stderr


@pytest.mark.timeout(900)
def test_a_wall_budget_stops_training_before_a_round_it_cannot_afford(tmp_path):
    """--minutes: a budget (here 0.6 s) the start's two evaluations already spend stops the run
    before its first round; the weights evaluated so far are written, and the file says so."""
    out = train(tmp_path, "short", "--episodes", "40", "--minutes", "0.01")
    assert "stopping at episode 0 of 40" in out.stdout and "stopped early" in out.stdout
    _, trained = load_weights(tmp_path / "short.yaml")
    assert trained["episodes"] == 0 and trained["stopped_early"] is True
    assert trained["budget_minutes"] == 0.01
    curve = json.loads((tmp_path / "short" / "curve.json").read_text())
    assert [c["episode"] for c in curve["curve"]] == [0]
    bad = subprocess.run(
        [str(ROOT / "errand"), "train", "policy", "--minutes", "-1"],
        capture_output=True, text=True, timeout=300,
    )  # fmt: skip
    assert bad.returncode == 2 and "--minutes=-1 must be >= 0" in bad.stderr


def test_bad_training_settings_are_refused_with_the_reason():
    out = subprocess.run(
        [str(ROOT / "errand"), "train", "policy", "--alpha", "0"],
        capture_output=True, text=True, timeout=300,
    )  # fmt: skip
    assert out.returncode == 2 and "alpha=0.0 is out of range" in out.stderr


def test_a_fail_cost_charges_the_learner_for_each_failed_or_timed_out_act():
    from errand_lab.train_policy import TrainSettings

    reward = TrainSettings(fail_cost=30.0).reward_spec().build()
    events = ["failed", "timed_out", "picked_up", "delivered"]
    assert reward(2.0, (5.0,), events) == pytest.approx(5.0 - 2.0 - 60.0)
    assert TrainSettings().reward_spec().build()(2.0, (5.0,), events) == pytest.approx(3.0)
    for bad in (-1.0, float("nan")):
        with pytest.raises(ValueError, match="--fail-cost"):
            TrainSettings(fail_cost=bad)


@pytest.mark.timeout(900)
def test_training_for_your_own_office_file_reports_it_against_manual_and_the_shipped_weights(
    tmp_path,
):
    office = tmp_path / "my_office.yaml"
    subprocess.run([str(ROOT / ".venv" / "bin" / "python"), "-m", "office_sim", "office",
                    "--seed", "4242", "--out", str(office)], check=True, cwd=ROOT)  # fmt: skip
    out = subprocess.run(
        [str(ROOT / "errand"), "train", "policy", "--office", str(office), "--episodes", "2",
         "--eval-every", "2", "--eval-seeds", "1", "--held-back", "1", "--sizes", "1,2",
         "--out", str(tmp_path / "mine.yaml"), "--run-dir", str(tmp_path / "run")],
        capture_output=True, text=True, timeout=600,
    )  # fmt: skip
    assert out.returncode == 0, out.stdout[-3000:] + out.stderr[-3000:]
    assert f"held-back scenarios of {office}" in out.stdout
    assert f"--office {office}" in out.stdout  # how to run the graph on it
    report = json.loads((tmp_path / "run" / "report.json").read_text())
    assert report["office"] == str(office) and report["scenarios"] == 3  # n = 2, 4, 6
    assert set(report["arms"]) == {"manual", "shipped", "trained"}
    for arm in ("shipped", "trained"):
        row = report["arms"][arm]
        assert row["manual_minus_s"]["n"] == 3
        assert row["manual_minus_s"]["mean"] == pytest.approx(
            report["arms"]["manual"]["total_s"]["mean"] - row["total_s"]["mean"]
        )
    w, trained = load_weights(tmp_path / "mine.yaml")
    assert trained["offices"] == [str(office)] and trained["init"].endswith("learned.yaml")
    # --office keeps the best evaluated weights (the shipped ones it started from included)
    curve = json.loads((tmp_path / "run" / "curve.json").read_text())["curve"]
    best = min(curve, key=lambda c: (c["mean_total_s"], c["episode"]))
    assert trained["keep"] == "best" and trained["kept_episode"] == best["episode"]
    np.testing.assert_allclose(w, best["weights"])
    assert set(trained["held_back"]) == {"manual", "shipped", "trained"}
    # Its evaluation ran in that office, never in the shipped ones.
    curve = json.loads((tmp_path / "run" / "curve.json").read_text())
    assert curve["settings"]["offices"] == [str(office)]


@pytest.mark.parametrize(
    "content,reason",
    [(None, "--office .*bad.yaml: no such file"), ("walls: [1, 2\n", "--office .*bad.yaml: .+")],
)
def test_an_office_file_that_cannot_be_trained_for_is_refused_with_the_reason(
    tmp_path, content, reason
):
    f = tmp_path / "bad.yaml"
    if content is not None:
        f.write_text(content)
    out = subprocess.run([str(ROOT / "errand"), "train", "policy", "--office", str(f)],
                         capture_output=True, text=True, timeout=300)  # fmt: skip
    assert out.returncode == 2 and re.search(reason, out.stderr), out.stderr
    assert "--office" in out.stderr and "Traceback" not in out.stderr
