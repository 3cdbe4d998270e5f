"""errand_lab.fanout on its two backends: local processes and Ray, the latter as a real two-node
cluster on this machine (``ray start --head`` and a second ``ray start --address``: two raylets,
so tasks cross nodes). The same jobs give the same rows on both; a short training and a short
bench sweep through the cluster equal the local ones; a worker killed with SIGKILL has its job
run again and the sweep ends with every row once; results arrive as they finish (a progress bar
moves); an unreachable head is one line naming it."""

import json
import socket
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

ray = pytest.importorskip("ray")

import fanout_jobs  # noqa: E402  (tests/lab: the drivers and their jobs)
from errand_lab.fanout import FanOut, FanOutError, LocalCluster  # noqa: E402

ROOT = Path(__file__).resolve().parents[2]
PY = sys.executable
#: Per-episode fields that are wall-clock timings, not results.
TIMING = {"wall_s", "decide_ms"}


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


@pytest.fixture(scope="module")
def cluster(tmp_path_factory):
    """HOST:PORT of a two-node Ray cluster (one CPU a node), stopped at the end."""
    with LocalCluster(nodes=2, cpus=1, log_dir=str(tmp_path_factory.mktemp("ray"))) as c:
        yield c.address


def _rows(path: Path) -> dict:
    rows = {}
    for line in path.read_text().splitlines()[1:]:
        r = json.loads(line)
        rows[(r["office"], r["n"], r["seed"], r["filter"])] = {
            k: v for k, v in r.items() if k not in TIMING
        }
    return rows


def drive(scenario: str, cluster: str, tmp_path: Path) -> dict:
    """One of fanout_jobs.py's drivers, in a child process: its JSON result."""
    out = subprocess.run([PY, str(Path(fanout_jobs.__file__)), scenario, cluster, str(tmp_path)],
                         capture_output=True, text=True, timeout=600)  # fmt: skip
    assert out.returncode == 0, out.stdout[-2000:] + out.stderr[-3000:]
    return json.loads(out.stdout.strip().splitlines()[-1])


@pytest.mark.timeout(600)  # a cluster to start on a loaded machine
def test_jobs_cross_the_cluster_s_two_nodes_and_come_back_in_order(cluster, tmp_path):
    out = drive("where", cluster, tmp_path)
    assert out["backend"] == "ray"
    assert [r[0] for r in out["rows"]] == list(range(8))
    assert len({r[2] for r in out["rows"]}) == 2  # one CPU a node, two in flight: both ran jobs


@pytest.mark.timeout(900)
def test_a_bench_sweep_through_the_cluster_gives_the_local_rows(cluster, tmp_path):
    def sweep(name, *extra):
        out = subprocess.run(
            [PY, str(ROOT / "bench" / "delivery.py"), "--quick", "--seeds", "1", "--skip-speed",
             "--out", str(tmp_path / f"{name}.json"), *extra],
            capture_output=True, text=True, timeout=600, cwd=tmp_path,
        )  # fmt: skip
        assert out.returncode == 0, out.stdout[-2000:] + out.stderr[-2000:]
        return out

    local = sweep("local")
    remote = sweep("cluster", "--ray", cluster)
    assert "8/8 episodes" in local.stdout and "8/8 episodes" in remote.stdout
    a, b = _rows(tmp_path / "local.checkpoint.jsonl"), _rows(tmp_path / "cluster.checkpoint.jsonl")
    assert len(a) == 8 and a == b


@pytest.mark.timeout(900)
def test_a_short_training_through_the_cluster_trains_the_local_weights(cluster, tmp_path):
    from errand.policy.weights import load_weights

    tiny = ["--episodes", "4", "--workers", "2", "--eval-every", "2", "--eval-seeds", "1",
            "--sizes", "1,2", "--offices", "default,generated", "--seed", "7"]  # fmt: skip

    def train(name, *extra):
        out = subprocess.run(
            [str(ROOT / "errand"), "train", "policy", *tiny, "--out",
             str(tmp_path / f"{name}.yaml"), "--run-dir", str(tmp_path / name), *extra],
            capture_output=True, text=True, timeout=600,
        )  # fmt: skip
        assert out.returncode == 0, out.stdout[-2000:] + out.stderr[-2000:]

    train("local")
    train("cluster", "--ray", cluster)
    w_local, _ = load_weights(tmp_path / "local.yaml")
    w_cluster, _ = load_weights(tmp_path / "cluster.yaml")
    assert np.any(w_local != 0)
    np.testing.assert_array_equal(w_local, w_cluster)
    curves = [json.loads((tmp_path / n / "curve.json").read_text())["curve"]
              for n in ("local", "cluster")]  # fmt: skip
    assert [c["totals_s"] for c in curves[0]] == [c["totals_s"] for c in curves[1]]


@pytest.mark.timeout(600)  # a cluster to start on a loaded machine
def test_a_job_whose_worker_is_killed_is_run_again_and_every_row_comes_once(cluster, tmp_path):
    out = drive("kill", cluster, tmp_path)
    assert sorted(i for i, _ in out["rows"]) == list(range(6))  # none lost, none twice
    (zero_pid,) = [pid for i, pid in out["rows"] if i == 0]
    assert zero_pid != out["killed"] and out["retry"] == [f"0.{zero_pid}"]


@pytest.mark.timeout(600)  # a cluster to start on a loaded machine
def test_results_arrive_as_they_finish_so_a_progress_bar_moves(cluster, tmp_path):
    out = drive("gated", cluster, tmp_path)  # jobs 1, 2 wait for the driver to have job 0's
    assert out == {"first": 0, "rest": [1, 2]}


def test_an_unreachable_head_is_one_line_naming_it(tmp_path):
    port = _free_port()  # nothing listens there
    with pytest.raises(FanOutError, match=f"cannot reach the Ray head at 127.0.0.1:{port}"):
        FanOut(1, ray=f"127.0.0.1:{port}")
    with pytest.raises(FanOutError, match="not HOST:PORT"):
        FanOut(1, ray="nowhere")
    out = subprocess.run(
        [str(ROOT / "errand"), "train", "policy", "--episodes", "2", "--ray", f"127.0.0.1:{port}",
         "--run-dir", str(tmp_path / "r"), "--out", str(tmp_path / "w.yaml")],
        capture_output=True, text=True, timeout=300,
    )  # fmt: skip
    assert out.returncode == 2
    assert out.stderr.strip().splitlines() == [
        f"errand train policy: cannot reach the Ray head at 127.0.0.1:{port}: Connection refused"
    ]
    assert not (tmp_path / "w.yaml").exists()
    bench = subprocess.run(
        [PY, str(ROOT / "bench" / "pouct_rollouts.py"), "--seeds", "2", "--sizes", "2",
         "--ray", f"127.0.0.1:{port}", "--out", str(tmp_path / "b.json")],
        capture_output=True, text=True, timeout=300,
    )  # fmt: skip
    assert bench.returncode == 2 and not (tmp_path / "b.json").exists()
    assert bench.stderr.strip().splitlines() == [
        f"pouct_rollouts.py: cannot reach the Ray head at 127.0.0.1:{port}: Connection refused"
    ]


def test_the_ray_backend_takes_module_level_functions_only():
    with pytest.raises(ValueError, match="module-level"):
        from errand_lab.fanout import _callable_ref

        _callable_ref(lambda x: x)


def test_birl_chains_fanned_out_give_the_sequential_posterior():
    """In a child process: a pool forked from this (by now multi-threaded) test process could
    deadlock."""
    code = (
        "import numpy as np\n"
        "from errand.mdp import random_mdp\n"
        "from errand.rewards.birl import RewardGrid, sample_posterior\n"
        "from errand_lab.fanout import FanOut\n"
        "mdp = random_mdp(4, 2, np.random.default_rng(0))\n"
        "grid = RewardGrid(-1.0, 1.0, 0.5)\n"
        "demos = np.array([[0, 1], [1, 1], [2, 0]])\n"
        "kw = dict(steps=300, chains=3, burn_in=100, seed=3)\n"
        "seq = sample_posterior(mdp, demos, grid, **kw)\n"
        "with FanOut(2) as fan:\n"
        "    par = sample_posterior(mdp, demos, grid, map_chains=fan.imap, **kw)\n"
        "assert np.array_equal(seq.samples, par.samples)\n"
        "assert (seq.acceptance_rate, seq.solves) == (par.acceptance_rate, par.solves)\n"
        "print('same', seq.samples.shape)\n"
    )
    out = subprocess.run([PY, "-c", code], capture_output=True, text=True, timeout=300)
    assert out.returncode == 0, out.stderr[-2000:]
    assert out.stdout.strip() == "same (3, 200, 4)"
