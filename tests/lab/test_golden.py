"""The golden record: fixed seeds give the same episodes, and a short training the same weights.

``golden/episodes.json`` holds the records (every task's completion time, every decision, every
attempt) of ``./errand episode`` for the manual policy, Smoothed Sarsa with the shipped weights,
POUCT with a simulation budget (thinking not charged, so the record is the same on any machine)
and the ground-truth oracle, on both shipped offices; ``golden/train.yaml`` the weights of a
short ``./errand train policy``. A change meant to keep behaviour keeps these; one meant to
change it rewrites them with ``python tests/lab/test_golden.py --write`` and says why.
"""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest
import yaml

from errand_lab.cli import main

ROOT = Path(__file__).resolve().parents[2]
GOLDEN = Path(__file__).resolve().parent / "golden"
POLICIES = {
    "manual": [],
    "sarsa": ["--weights", str(ROOT / "config" / "policy" / "learned.yaml")],
    "pouct": ["--pouct-sims", "150", "--think", "free"],
    "oracle": [],
}
CASES = [(p, o, n, s) for p in POLICIES for o in ("default", "twin_corridor")
         for n in (2, 5) for s in (0, 1)]  # fmt: skip
TRAIN = ["train", "policy", "--episodes", "4", "--workers", "2", "--eval-every", "2",
         "--eval-seeds", "1", "--sizes", "1,2", "--offices", "default,generated",
         "--seed", "5"]  # fmt: skip


def key(case) -> str:
    return "{}/{}/n{}/seed{}".format(*case)


def episode_record(case, tmp: Path) -> dict:
    policy, office, n, seed = case
    out = tmp / f"{policy}-{office}-{n}-{seed}.json"
    argv = ["episode", "--policy", policy, "--office", office, "--tasks", str(n),
            "--seed", str(seed), "--out", str(out), *POLICIES[policy]]  # fmt: skip
    assert main(argv) == 0
    return json.loads(out.read_text())


def trained_weights(tmp: Path) -> dict:
    """The short training's weights file, in a process of its own (its worker processes are
    forked from a process with no other threads)."""
    out = tmp / "train.yaml"
    argv = [*TRAIN, "--out", str(out), "--run-dir", str(tmp / "run")]
    run = subprocess.run([sys.executable, "-m", "errand_lab.cli", *argv], capture_output=True,
                         text=True, timeout=800)  # fmt: skip
    assert run.returncode == 0, run.stdout[-2000:] + run.stderr[-2000:]
    data = yaml.safe_load(out.read_text())
    data["trained"].pop("wall_s")  # the one wall-clock figure
    return data


@pytest.fixture(scope="module")
def golden():
    return json.loads((GOLDEN / "episodes.json").read_text())


@pytest.mark.parametrize("case", CASES, ids=key)
def test_the_same_seeds_give_the_same_episode(case, golden, tmp_path):
    assert episode_record(case, tmp_path) == golden[key(case)]


@pytest.mark.timeout(900)
def test_a_short_training_gives_the_same_weights(tmp_path):
    want = yaml.safe_load((GOLDEN / "train.yaml").read_text())
    got = trained_weights(tmp_path)
    assert got["features"] == want["features"]
    assert got["weights"] == want["weights"]  # exactly: floats written as repr
    assert got["trained"] == want["trained"]


if __name__ == "__main__" and sys.argv[1:] == ["--write"]:
    import tempfile

    GOLDEN.mkdir(exist_ok=True)
    with tempfile.TemporaryDirectory() as d:
        records = {key(c): episode_record(c, Path(d)) for c in CASES}
        (GOLDEN / "episodes.json").write_text(json.dumps(records, indent=1) + "\n")
        (GOLDEN / "train.yaml").write_text(yaml.safe_dump(trained_weights(Path(d)),
                                                          sort_keys=False))  # fmt: skip
    print(f"wrote {GOLDEN}/episodes.json ({len(CASES)} episodes) and train.yaml")
