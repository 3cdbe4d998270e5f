"""Where a benchmark run writes, its command line, the JSON header, writing its JSON and plot,
running its parts in turn, starting the node graph (./run.sh) and the process settings of a
timing run (one core, one BLAS thread).

Where a run writes (:func:`results_path`, the one rule): the committed figures,
``bench/results/NAME.json`` and its ``.png``, are written only by a run with the benchmark's full
settings. A ``--quick`` run, or one with fewer seeds, scenarios or episodes than the full
settings, writes ``runs/bench/NAME-HOW.json`` instead (``runs/`` is git-ignored; HOW says how the
run fell short, e.g. ``quick`` or ``seeds5``) and says so. An explicit ``--out`` is respected.

Row data (every episode or run a summary is made of: checkpoints, rows) is not a summary: a full
run keeps it in ``bench/rows/`` (:func:`rows_path`), any other run beside its output; the packed
copy ``ROWS.jsonl.gz`` beside the live file is what is committed, so that a run resumes on a fresh
clone.
"""

from __future__ import annotations

import argparse
import io
import json
import os
import platform
import subprocess
import time
from pathlib import Path

from office_sim import CONFIG_DIR

#: The repository (config/ beside bench/).
ROOT = CONFIG_DIR.parent
#: The committed figures: written only by runs with a benchmark's full settings.
RESULTS = ROOT / "bench" / "results"
#: The committed runs' row data (packed), and their live checkpoints (git-ignored).
ROWS = ROOT / "bench" / "rows"
#: Every other run's output (git-ignored).
RUNS = ROOT / "runs" / "bench"


def results_path(name: str, out: str | None, short_of_full=()) -> Path:
    """The JSON file a run of benchmark ``name`` writes (its plot beside it), its folder made:
    ``out`` if given; else ``RESULTS/NAME.json`` for a run with the full settings
    (``short_of_full`` empty); else ``RUNS/NAME-HOW.json``, HOW the words of ``short_of_full``
    (``"quick"``, ``"seeds5"``, ...) joined by ``-``."""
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


def rows_path(out: Path, kind: str) -> Path:
    """The row file ``kind`` (``checkpoint``, ``rows``, ...) of a run writing ``out``:
    ``ROWS/STEM.KIND.jsonl`` for the committed figures, else beside ``out``."""
    out = Path(out)
    folder = ROWS if out.parent.resolve() == RESULTS.resolve() else out.parent
    folder.mkdir(parents=True, exist_ok=True)
    return folder / f"{out.stem}.{kind}.jsonl"


def packed(rows: Path) -> Path:
    """The committed, gzip-packed copy of a row file (``ROWS.jsonl.gz`` beside it)."""
    return rows.with_name(rows.name + ".gz")


def stored_rows(rows: Path) -> list[dict]:
    """Every row of a row file: its packed copy's (committed), then the live file's (this
    machine's); a line an interrupted write left unreadable is skipped."""
    import gzip

    out = []
    for src, read in ((packed(rows), lambda p: gzip.decompress(p.read_bytes()).decode()),
                      (rows, lambda p: p.read_text())):  # fmt: skip
        if src.exists():
            for line in read(src).splitlines():
                try:
                    out.append(json.loads(line))
                except json.JSONDecodeError:
                    if line.strip():
                        print(f"{src}: unreadable line skipped (an interrupted write)")
    return out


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


def print_section(path: str | Path) -> None:
    """A result file's section of docs/results.md, printed (a bench's ``--markdown``)."""
    from errand_lab.report import render_section

    path = Path(path)
    print(render_section(path.stem, json.loads(path.read_text())))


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


def dumps(obj, indent: int = 1) -> str:
    """JSON as a reader opens it: one key a line, a list of numbers or strings on one line."""

    def enc(o, level: int) -> str:
        pad, end = " " * (indent * (level + 1)), " " * (indent * level)
        if isinstance(o, dict) and o:
            items = [f"{pad}{json.dumps(str(k))}: {enc(v, level + 1)}" for k, v in o.items()]
            return "{\n" + ",\n".join(items) + "\n" + end + "}"
        if isinstance(o, (list, tuple)) and any(isinstance(x, (dict, list, tuple)) for x in o):
            return "[\n" + ",\n".join(pad + enc(x, level + 1) for x in o) + "\n" + end + "]"
        return json.dumps(o)

    return enc(obj, 0) + "\n"


def rounded(obj, digits: int = 6):
    """``obj`` with every float to ``digits`` significant digits (a summary's figures need no
    more; the row data keep theirs)."""
    if isinstance(obj, float):
        return float(f"{obj:.{digits}g}")
    if isinstance(obj, dict):
        return {k: rounded(v, digits) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [rounded(v, digits) for v in obj]
    return obj


def save_png(fig, path: Path, dpi: int = 80) -> None:
    """A figure as a PNG of at most 256 colours (a plot needs no more; a third of the bytes)."""
    from PIL import Image

    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=dpi)
    buf.seek(0)
    with Image.open(buf) as im:
        im.convert("RGB").quantize(256).save(path, "PNG", optimize=True)


def write(out: dict, path: str | Path, plot) -> None:
    """``out`` as JSON at ``path`` and ``plot(out, figure)`` as the PNG beside it."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    path = Path(path)
    path.write_text(dumps(out))
    fig = plot(out, plt)
    fig.tight_layout()
    save_png(fig, path.with_suffix(".png"))
    plt.close(fig)
    print(f"wrote {path} and {path.with_suffix('.png').name}")


def pin_to_one_core() -> None:
    """Run this process on the first core it may use (single-core speed figures)."""
    os.sched_setaffinity(0, {sorted(os.sched_getaffinity(0))[0]})


def one_thread() -> None:
    """One BLAS thread in this process, the workers it forks and the commands it starts (each
    benchmark worker is one core's work)."""
    from threadpoolctl import threadpool_limits

    for var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
        os.environ.setdefault(var, "1")
    threadpool_limits(1)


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
