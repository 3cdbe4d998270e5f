"""What every benchmark shares: where a run writes, the command line, the JSON header (which
benchmark, when, on what machine), writing JSON and its plot, running a benchmark's parts in
turn, starting the node graph (./run.sh), pinning to one core, and summary statistics over seeds.
Each benchmark script imports this module from its own folder.

Where a run writes (:func:`results_path`, the one rule): the committed figures,
``bench/results/NAME.json`` and its ``.png``, are written only by a run with the benchmark's full
settings. A ``--quick`` run, or one with fewer seeds, scenarios or episodes than the full
settings, writes ``runs/bench/NAME-HOW.json`` instead (``runs/`` is git-ignored; HOW says how
the run fell short, e.g. ``quick`` or ``seeds5``) and says so; its checkpoint and rows files go
beside that output. An explicit ``--out`` is always respected."""

from __future__ import annotations

import argparse
import json
import os
import platform
import subprocess
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
#: The committed figures: written only by runs with a benchmark's full settings.
RESULTS = ROOT / "bench" / "results"
#: Every other run's output (git-ignored).
RUNS = ROOT / "runs" / "bench"


def results_path(name: str, out: str | None, short_of_full=()) -> Path:
    """The JSON file a run of benchmark ``name`` writes (its plot, checkpoint and rows files go
    beside it), its folder made: ``out`` if given; else ``RESULTS/NAME.json`` for a run with the
    full settings (``short_of_full`` empty); else ``RUNS/NAME-HOW.json``, HOW the words of
    ``short_of_full`` (how this run falls short of the full settings: ``"quick"``,
    ``"seeds5"``, ...) joined by ``-``."""
    short_of_full = list(short_of_full)
    if out is not None:
        path = Path(out)
    elif not short_of_full:
        path = RESULTS / f"{name}.json"
    else:
        path = RUNS / f"{name}-{'-'.join(short_of_full)}.json"
        print(f"{name}: a run short of the full settings ({', '.join(short_of_full)}) writes "
              f"{path}; only a full run writes {RESULTS / name}.json")  # fmt: skip
    path.parent.mkdir(parents=True, exist_ok=True)
    return path


def parser(doc: str, quick: bool = True) -> argparse.ArgumentParser:
    """A benchmark's command line: ``--quick`` (a smoke run of the same keys, if the benchmark
    has one) and ``--out``; the benchmark adds its own options."""
    ap = argparse.ArgumentParser(
        description=doc.splitlines()[0], formatter_class=argparse.ArgumentDefaultsHelpFormatter
    )
    if quick:
        ap.add_argument("--quick", action="store_true", help="short runs (a smoke test)")
    ap.add_argument("--out", default=None,
                    help="the result JSON (default: bench/results/NAME.json for a run with the "
                         "full settings, runs/bench/NAME-HOW.json for any other)")  # fmt: skip
    return ap


def arguments(name: str, doc: str, fan_out: bool = False) -> argparse.Namespace:
    """``--quick`` and ``--out`` parsed, ``out`` resolved by :func:`results_path` (a quick run is
    the only way these benchmarks fall short of their full settings); with ``fan_out``, also
    errand_lab.fanout's ``--workers`` and ``--ray``."""
    ap = parser(doc)
    if fan_out:
        from errand_lab import fanout

        fanout.add_arguments(ap)
    a = ap.parse_args()
    a.out = str(results_path(name, a.out, ["quick"] if a.quick else []))
    return a


def previous(path: Path, fresh: bool) -> dict:
    """The figures already in ``path`` (a run of some parts updates those parts and keeps the
    others), or {} if ``fresh`` or there are none."""
    return json.loads(path.read_text()) if path.exists() and not fresh else {}


def run_parts(out: dict, parts: str, runners: dict, path: Path, plot) -> None:
    """The comma-separated ``parts`` in turn: each runner (``runners[part]()``) returns the result
    keys it sets in ``out``; the part's wall time goes in ``out["wall_s"][part]``, and ``out``
    (with its plot) is written after every part, so nothing done is lost. Unknown parts are
    refused before any runs."""
    names = parts.split(",")
    unknown = [p for p in names if p not in runners]
    if unknown:
        raise SystemExit(f"unknown part {unknown[0]!r} (known: {', '.join(runners)})")
    for part in names:
        print(f"== {part}", flush=True)
        t0 = time.perf_counter()
        out.update(runners[part]())
        out.setdefault("wall_s", {})[part] = time.perf_counter() - t0
        write(out, path, plot)
        print(f"{part}: done in {time.perf_counter() - t0:.0f} s", flush=True)


def ros_env(domain: int) -> dict:
    """This process's environment with ROS_DOMAIN_ID ``domain`` and discovery on this host
    only. On Linux only ids 0-101 and 215-232 keep clear of the ephemeral ports."""
    if not (0 <= domain <= 101 or 215 <= domain <= 232):
        raise ValueError(f"ROS_DOMAIN_ID {domain} is outside 0-101 and 215-232")
    return dict(os.environ, ROS_DOMAIN_ID=str(domain), ROS_AUTOMATIC_DISCOVERY_RANGE="LOCALHOST")


def start_graph(*args, env: dict, **popen) -> subprocess.Popen:
    """``./run.sh ARGS`` (the node graph) as a child process in the repository root with
    ``env``; its output discarded unless ``popen`` (more ``subprocess.Popen`` arguments) says
    otherwise."""
    import signal

    # A bench started with SIGINT ignored (nohup, a background job of a script) would pass that
    # on, and bash cannot trap a signal ignored on entry: run.sh gets SIGINT's default back.
    popen = {"stdout": subprocess.DEVNULL, "stderr": subprocess.DEVNULL,
             "preexec_fn": lambda: signal.signal(signal.SIGINT, signal.SIG_DFL),
             **popen}  # fmt: skip
    return subprocess.Popen([str(ROOT / "run.sh"), *map(str, args)], cwd=ROOT, env=env, **popen)


def header(name: str) -> dict:
    """The first keys of every result file."""
    return {
        "benchmark": name,
        "date": time.strftime("%Y-%m-%d"),
        "machine": {
            "cpus": os.cpu_count(),
            "python": platform.python_version(),
            "platform": platform.platform(),
        },
    }


def write(out: dict, path: str | Path, plot) -> None:
    """``out`` as JSON at ``path`` and ``plot(out, figure)`` as the PNG beside it."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    path = Path(path)
    path.write_text(json.dumps(out, indent=1))
    fig = plot(out, plt)
    fig.tight_layout()
    fig.savefig(path.with_suffix(".png"), dpi=80)
    plt.close(fig)
    print(f"wrote {path} and {path.with_suffix('.png').name}")


def pin_to_one_core() -> None:
    """Run this process on the first core it may use (single-core speed figures)."""
    os.sched_setaffinity(0, {sorted(os.sched_getaffinity(0))[0]})


def mean_se(values) -> dict:
    """Mean, standard error and count over seeds (None entries skipped)."""
    v = np.array([x for x in values if x is not None], dtype=float)
    if v.size == 0:
        return {"mean": None, "se": None, "n": 0}
    se = float(v.std(ddof=1) / np.sqrt(v.size)) if v.size > 1 else None
    return {"mean": float(v.mean()), "se": se, "n": int(v.size)}


def mean_ci95(values) -> dict:
    """Mean, standard error, count and the 95 % Student-t interval of the mean (None entries
    skipped)."""
    from scipy import stats

    st = mean_se(values)
    if st["se"] is None:
        return {**st, "ci95": [None, None]}
    h = float(stats.t.ppf(0.975, st["n"] - 1)) * st["se"]
    return {**st, "ci95": [st["mean"] - h, st["mean"] + h]}


def yerr(stats) -> list:
    """Matplotlib's error bars (below, above) of each mean of ``stats`` (dicts of
    :func:`mean_ci95`): to its 95 % interval, none where the interval is missing (one seed)."""
    below, above = [], []
    for st in stats:
        lo, hi = st["ci95"]
        below.append(st["mean"] - lo if lo is not None else 0.0)
        above.append(hi - st["mean"] if hi is not None else 0.0)
    return [below, above]


def train_delivery_policy(run_dir: Path, episodes: int, seed: int, eval_every: int,
                          eval_seeds: int, extra=(), ray: str | None = None) -> dict:  # fmt: skip
    """One ``./errand train policy`` run of the delivery benchmarks (the default office, sizes
    1-6, one core, epsilon decaying over the whole run, ``--resume``: a rerun goes on from its
    checkpoint), options ``extra`` added, its output appended to RUN_DIR.log; its curve.json.
    Exits naming the log if the run fails. ``ray`` (not None): the run's episodes on Ray
    (``--ray ADDRESS``)."""
    import sys

    cmd = [str(ROOT / "errand"), "train", "policy", "--episodes", str(episodes), "--workers", "1",
           "--seed", str(seed), "--offices", "default", "--sizes", "1-6",
           "--epsilon-episodes", str(episodes), "--eval-every", str(eval_every),
           "--eval-seeds", str(eval_seeds), "--run-dir", str(run_dir), "--out",
           str(run_dir / "weights.yaml"), "--resume", *extra]  # fmt: skip
    if ray is not None:
        cmd += ["--ray", ray] if ray else ["--ray"]
    log = run_dir.with_suffix(".log")
    run_dir.parent.mkdir(parents=True, exist_ok=True)
    with log.open("a") as f:
        rc = subprocess.run(cmd, stdout=f, stderr=subprocess.STDOUT, cwd=ROOT).returncode
    if rc != 0:
        sys.exit(f"{' '.join(cmd)} failed ({rc}); see {log}")
    return json.loads((run_dir / "curve.json").read_text())
