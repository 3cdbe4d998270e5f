"""Rerun recording size: what the bridge sends a viewer, per sim second, read back from the .rrd.

Each run is ``./run.sh --seed 0 --rtf R --duration S --record BAG --rerun-save FILE.rrd``; the
recording is read back with the rerun CLI of rerun-sdk (``rerun rrd print``,
errand_lab.bench.rrd_stats): its chunks, rows and bytes per entity path. Every belief
update must be in it: each ``beliefs/<entity>`` has as many rows as the bag has ``/beliefs``
messages. The bag is also converted offline (``./errand rerun BAG -o FILE.rrd``), which must hold
the same rows. A run is filed under ``--label`` (default ``current``), so that a run of an earlier
commit's logger is kept beside this one's.

    python bench/rerun_size.py [--quick] [--label NAME]
    python bench/rerun_size.py --viewer SIM_S [--viewer-rtf X]   (the web viewer kept open)

writes bench/results/rerun_size.json and .png (--quick: runs/bench/rerun_size-quick.json).
"""

from __future__ import annotations

import json
import os
import shutil
import signal
import socket
import subprocess
import sys
import tempfile
import threading
import time
from pathlib import Path

from errand_lab.bench.results import ROOT, RUNS, header, parser, previous, results_path, ros_env
from errand_lab.bench.results import start_graph, write

#: (real-time factor, sim seconds) of the full run: the same minute at rtf 1 and 5 (the batching
#: is by wall time, so a faster run packs more sim time a chunk), and ten minutes at rtf 10.
FULL = ((1.0, 60.0), (5.0, 60.0), (10.0, 600.0))
QUICK = ((5.0, 20.0),)


LOGGER = "ros_ws/src/errand_ros/errand_ros/rerun_bridge"


def git_commit() -> str:
    """HEAD, with ``+dirty`` where the logger measured (rerun_bridge/) differs from HEAD's."""
    head = subprocess.run(["git", "rev-parse", "--short", "HEAD"], cwd=ROOT, text=True,
                          capture_output=True).stdout.strip()  # fmt: skip
    dirty = subprocess.run(["git", "diff", "--quiet", "HEAD", "--", LOGGER], cwd=ROOT)
    return head + ("+dirty" if dirty.returncode else "")


def summary(stats: dict, sim_s: float) -> dict:
    """Totals of ``rrd_entity_stats``, per sim second, and the heaviest entity kinds."""
    chunks = sum(c for c, _, _ in stats.values())
    size = sum(b for _, _, b in stats.values())
    kinds: dict[str, list[int]] = {}
    for path, (c, _, b) in stats.items():
        parts = path.strip("/").split("/")
        kind = "/".join(parts[:2]) if parts[0] == "world" else parts[0]
        k = kinds.setdefault(kind, [0, 0])
        k[0] += c
        k[1] += b
    return {
        "entity_paths": len(stats),
        "chunks": chunks,
        "chunk_bytes": size,
        "chunks_per_sim_s": chunks / sim_s,
        "bytes_per_sim_s": size / sim_s,
        "mb_per_sim_hour": size / sim_s * 3600 / 1e6,
        "by_kind": {k: {"chunks": c, "bytes": b} for k, (c, b) in sorted(kinds.items())},
    }


def belief_rows(stats: dict) -> dict[str, int]:
    """Rows of each ``/beliefs/<entity>`` chart (one per update)."""
    rows: dict[str, int] = {}
    for p, (_, r, _) in stats.items():
        parts = p.strip("/").split("/")
        if parts[0] == "beliefs" and len(parts) >= 2 and parts[1] != "regions":
            # one chart an entity, or (an earlier layout) one bar an entity and region
            rows[parts[1]] = min(rows.get(parts[1], r), r)
    return rows


def one_run(rtf: float, sim_s: float, domain: int, tmp: Path) -> dict:
    from errand.bags import bag_info
    from errand_lab.bench.rrd_stats import rrd_entity_stats

    tag = f"rtf{rtf:g}_{sim_s:g}s"
    bag, rrd, offline = tmp / f"{tag}.bag", tmp / f"{tag}.rrd", tmp / f"{tag}-offline.rrd"
    args = ["--seed", 0, "--rtf", rtf, "--duration", sim_s, "--record", bag,
            "--rerun-save", rrd, "--run-dir", tmp / f"{tag}-logs"]  # fmt: skip
    graph = start_graph(*args, env=ros_env(domain))
    if graph.wait() != 0:
        raise subprocess.CalledProcessError(graph.returncode, ["run.sh", *map(str, args)])
    subprocess.run([str(ROOT / "errand"), "rerun", str(bag), "-o", str(offline)], check=True,
                   env=ros_env(domain), stdout=subprocess.DEVNULL, timeout=1200)  # fmt: skip
    messages = bag_info(bag).topics["/beliefs"].count
    live, off = rrd_entity_stats(rrd), rrd_entity_stats(offline)
    out = {
        "rtf": rtf,
        "sim_s": sim_s,
        "file_bytes": rrd.stat().st_size,
        "offline_file_bytes": offline.stat().st_size,
        "beliefs_messages_in_bag": messages,
        "belief_rows_live": belief_rows(live),
        "belief_rows_offline": belief_rows(off),
        "live": summary(live, sim_s),
        "offline": summary(off, sim_s),
    }
    s = out["live"]
    print(f"{tag}: {s['chunks']} chunks, {rrd.stat().st_size / 1e6:.1f} MB over "
          f"{s['entity_paths']} paths ({s['mb_per_sim_hour']:.0f} MB a sim hour); /beliefs "
          f"{messages} in the bag, rows live {sorted(set(out['belief_rows_live'].values()))}, "
          f"offline {sorted(set(out['belief_rows_offline'].values()))}")  # fmt: skip
    for f in (bag, rrd, offline):
        shutil.rmtree(f, ignore_errors=True) if f.is_dir() else f.unlink(missing_ok=True)
    return out


def rss_by_role(root: int) -> dict[str, int]:
    """Resident bytes of the watched processes under ``root``: the largest Chromium renderer
    (the viewer's page) and the rerun web server (the gRPC proxy's buffer)."""
    import psutil

    out = {"renderer": 0, "server": 0}
    try:
        procs = psutil.Process(root).children(recursive=True)
    except psutil.NoSuchProcess:
        return out
    for p in procs:
        try:
            cmd, rss = " ".join(p.cmdline()), p.memory_info().rss
        except psutil.Error:
            continue
        if "--type=renderer" in cmd:
            out["renderer"] = max(out["renderer"], rss)
        elif "--serve-web" in cmd:
            out["server"] = max(out["server"], rss)
    return out


def viewer_soak(rtf: float, sim_s: float, domain: int, tmp: Path, shot: Path) -> dict:
    """``./run.sh --rerun-web`` for ``sim_s`` sim seconds with the web viewer open in headless
    Chromium (scripts/rerun_watch.mjs): the page's errors, its wasm memory, the renderer's and
    the server's resident memory every 10 s, and the screenshot."""
    web, grpc = 9190, 9976
    args = ["--seed", 0, "--rtf", rtf, "--duration", sim_s, "--rerun-web", "--web-port", web,
            "--grpc-port", grpc, "--run-dir", tmp / "soak-logs"]  # fmt: skip
    modules = ROOT / ".cache" / "puppeteer"
    if not (modules / "node_modules" / "puppeteer-core").is_dir():
        raise SystemExit("needs puppeteer-core: scripts/rerun_screenshot.sh installs it")
    shutil.copy(ROOT / "scripts" / "rerun_watch.mjs", modules / "rerun_watch.mjs")
    t0 = time.monotonic()
    graph = start_graph(*args, env=ros_env(domain), start_new_session=True)
    try:
        return _watch(graph, args, web, grpc, modules, shot, rtf, sim_s, t0)
    finally:
        if graph.poll() is None:  # stopped early (an error, Ctrl-C): stop the graph too
            os.killpg(graph.pid, signal.SIGINT)
            graph.wait(timeout=60)


def _watch(graph, args, web, grpc, modules, shot, rtf, sim_s, t0) -> dict:
    """viewer_soak's watch of the running graph ``graph``."""
    while True:  # the web server is up
        with socket.socket() as s:
            if s.connect_ex(("127.0.0.1", web)) == 0:
                break
        if graph.poll() is not None:
            raise SystemExit(f"run.sh {' '.join(map(str, args))} ended with {graph.returncode}")
        time.sleep(0.5)
    url = f"http://127.0.0.1:{web}/?url=rerun%2Bhttp%3A%2F%2F127.0.0.1%3A{grpc}%2Fproxy"
    watch = subprocess.Popen(["node", str(modules / "rerun_watch.mjs"), url, str(shot),
                              str(int(sim_s / rtf * 3 + 600))], stdin=subprocess.PIPE,
                             stdout=subprocess.PIPE, text=True, env=dict(os.environ))  # fmt: skip
    events: list[dict] = []
    threading.Thread(target=lambda: events.extend(json.loads(x) for x in watch.stdout),
                     daemon=True).start()  # fmt: skip
    samples = []
    while graph.poll() is None:
        rss = rss_by_role(os.getpid())
        samples.append({"t": time.monotonic() - t0, **rss})
        time.sleep(10.0)
        if len(samples) % 30 == 0:
            heap = [e for e in events if e["kind"] == "heap"]
            print(
                f"  {samples[-1]['t']:.0f} s: renderer {rss['renderer'] / 2**20:.0f} MiB, "
                f"server {rss['server'] / 2**20:.0f} MiB, wasm "
                f"{heap[-1]['wasm_bytes'] / 2**20 if heap else 0:.0f} MiB",
                file=sys.stderr,
            )
    wall = time.monotonic() - t0
    watch.stdin.close()
    watch.wait(timeout=120)
    time.sleep(0.5)
    heap = [e for e in events if e["kind"] == "heap"]
    errors = [e for e in events if e["kind"] in ("console", "pageerror")]
    text = " ".join(e["text"] for e in errors)
    return {
        "rtf": rtf,
        "sim_s": sim_s,
        "wall_s": wall,
        "graph_exit": graph.returncode,
        "server_memory_limit": "1GiB",
        "peak_renderer_mib": max((s["renderer"] for s in samples), default=0) / 2**20,
        "peak_server_mib": max((s["server"] for s in samples), default=0) / 2**20,
        "peak_wasm_mib": max((e["wasm_bytes"] for e in heap), default=0) / 2**20,
        "last_wasm_mib": heap[-1]["wasm_bytes"] / 2**20 if heap else 0,
        "memory_limit_reached": "memory limit" in text.lower(),
        "panicked": "panick" in text.lower() or "unreachable" in text.lower(),
        "errors": errors[:20],
        "samples": [
            {k: round(v / 2**20, 1) if k != "t" else round(v, 1) for k, v in s.items()}
            for s in samples[::3]
        ],  # fmt: skip
        "wasm": [[round(e["t"], 1), round(e["wasm_bytes"] / 2**20, 1)] for e in heap],
        "screenshots": sum(e["kind"] == "screenshot" for e in events),
    }


def main():
    ap = parser(__doc__)
    ap.add_argument("--label", default="current", help="the runs' name in the result file")
    ap.add_argument("--viewer", type=float, metavar="SIM_S", default=None,
                    help="instead: the web viewer open on a live run of SIM_S sim seconds at "
                         "--viewer-rtf (needs chromium and Node.js)")  # fmt: skip
    ap.add_argument("--viewer-rtf", type=float, default=10.0)
    a = ap.parse_args()
    path = results_path("rerun_size", a.out, ["quick"] if a.quick else [])
    out = {**header("rerun_size"), **{k: v for k, v in previous(path, False).items()
                                      if k not in ("benchmark", "date", "machine")}}  # fmt: skip

    out["command"] = " ".join(["python", "bench/rerun_size.py", *sys.argv[1:]])
    tmp = Path(tempfile.mkdtemp(prefix="errand-bench-rerun-"))
    if a.viewer is not None:
        shot = RUNS / "rerun_viewer.png"  # a screenshot is not a figure: not committed
        shot.parent.mkdir(parents=True, exist_ok=True)
        out["viewer"] = viewer_soak(a.viewer_rtf, a.viewer, 80, tmp, shot)
        v = out["viewer"]
        print(
            f"viewer: {v['wall_s']:.0f} s wall; renderer peak {v['peak_renderer_mib']:.0f} MiB, "
            f"wasm peak {v['peak_wasm_mib']:.0f} MiB, server peak {v['peak_server_mib']:.0f} "
            f"MiB; limit reached {v['memory_limit_reached']}, panicked {v['panicked']}"
        )
        print(f"the viewer's last screenshot: {shot}")
    else:
        runs = [one_run(rtf, s, 70 + i, tmp)
                for i, (rtf, s) in enumerate(QUICK if a.quick else FULL)]  # fmt: skip
        out.setdefault("labels", {})[a.label] = {"commit": git_commit(), "runs": runs,
                                                 "command": out["command"]}  # fmt: skip
    write(out, path, plot)
    shutil.rmtree(tmp, ignore_errors=True)


def plot(out, plt):
    viewer = out.get("viewer")
    fig, axes = plt.subplots(1, 3 if viewer else 2, figsize=(15 if viewer else 10, 3.4))
    labels = list(out.get("labels", {}))
    width = 0.8 / max(1, len(labels))
    for j, label in enumerate(labels):
        runs = out["labels"][label]["runs"]
        xs = [i + j * width for i in range(len(runs))]
        axes[0].bar(xs, [r["live"]["chunks_per_sim_s"] for r in runs], width, label=label)
        axes[1].bar(xs, [r["live"]["mb_per_sim_hour"] for r in runs], width, label=label)
    if labels:
        runs = out["labels"][labels[0]]["runs"]
        ticks = [f"rtf {r['rtf']:g}, {r['sim_s']:g} s" for r in runs]
        for ax, ylabel in ((axes[0], "chunks / sim s"), (axes[1], "MB / sim hour, uncompressed")):
            ax.set_xticks([i + width * (len(labels) - 1) / 2 for i in range(len(runs))], ticks)
            ax.set(ylabel=ylabel, yscale="log")
            ax.legend()
    axes[0].set_title("chunks the viewer holds")
    axes[1].set_title("recording size")
    if viewer:
        ax = axes[2]
        if viewer["wasm"]:
            t, mib = zip(*viewer["wasm"])
            ax.plot([x / 60 for x in t], mib, label="viewer's wasm memory")
        s = viewer["samples"]
        ax.plot([x["t"] / 60 for x in s], [x["renderer"] for x in s], label="renderer RSS")
        ax.plot([x["t"] / 60 for x in s], [x["server"] for x in s], label="gRPC server RSS")
        ax.axhline(2.3 * 1024, color="k", ls="--", lw=0.8, label="web viewer's limit")
        title = f"web viewer, {viewer['sim_s']:g} sim s at rtf {viewer['rtf']:g}"
        ax.set(xlabel="wall minutes", ylabel="MiB", title=title)
        ax.legend(fontsize=7)
    return fig


if __name__ == "__main__":
    main()
