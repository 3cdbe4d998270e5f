"""Bag benchmark: recorder throughput and player timing.

- recorder: a publisher process sends N messages on /bench at a fixed rate (reliable, depth 1000)
  while ``errand bag record`` records it; for each rate, messages/s and MB/s offered, and how many
  reached the bag. The sustained figure is the highest rate with none lost.
- player: a 60 s recording of the running graph (./run.sh --record, rtf 1) played back by
  ``errand bag play`` at rates 1 and 10; the lateness of each publication against its recorded log
  time (scaled by the rate).

    python bench/bags.py [--quick]      (writes bench/results/bags.json and .png; --quick:
                                         runs/bench/bags-quick.json)
"""

from __future__ import annotations

import json
import shutil
import signal
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from errand_lab.bench.results import ROOT, arguments, header, ros_env, start_graph, write

PUBLISHER = r"""
import sys, time
import rclpy, rclpy.qos as q
from sensor_msgs.msg import LaserScan
rate, n, beams = float(sys.argv[1]), int(sys.argv[2]), int(sys.argv[3])
rclpy.init()
node = rclpy.create_node("bench_pub")
profile = q.QoSProfile(depth=1000, reliability=q.ReliabilityPolicy.RELIABLE)
pub = node.create_publisher(LaserScan, "/bench", profile)
deadline = time.monotonic() + 30
while pub.get_subscription_count() < 1 and time.monotonic() < deadline:
    rclpy.spin_once(node, timeout_sec=0.05)
time.sleep(0.5)
msg = LaserScan(); msg.ranges = [1.0] * beams; msg.intensities = [0.0] * beams
t0 = time.monotonic()
for i in range(n):
    due = t0 + i / rate
    while time.monotonic() < due:
        pass
    msg.header.stamp.sec, msg.header.stamp.nanosec = i // 1000, (i % 1000) * 1000
    pub.publish(msg)
wall = time.monotonic() - t0
from rclpy.serialization import serialize_message
print(f"{n} {wall:.6f} {len(serialize_message(msg))}", flush=True)
time.sleep(1.0)
node.destroy_node(); rclpy.try_shutdown()
"""


def record_rate(rate: float, n: int, beams: int, domain: int, tmp: Path) -> dict:
    from errand.bags import bag_info

    bag = tmp / f"bench_{int(rate)}_{beams}"
    rec = subprocess.Popen(
        [str(ROOT / "errand"), "bag", "record", str(bag), "--topics", "/bench"],
        env=ros_env(domain),
        stdout=subprocess.PIPE,
        stderr=subprocess.STDOUT,
        text=True,
    )
    time.sleep(1.5)
    pub = subprocess.run(
        [sys.executable, "-c", PUBLISHER, str(rate), str(n), str(beams)],
        env=ros_env(domain),
        capture_output=True,
        text=True,
        timeout=600,
    )
    time.sleep(1.0)  # let the recorder drain
    rec.send_signal(signal.SIGINT)
    rec.communicate(timeout=60)
    sent, wall, size = pub.stdout.split()
    info = bag_info(bag)
    got = info.topics["/bench"].count if "/bench" in info.topics else 0
    achieved = int(sent) / float(wall)
    shutil.rmtree(bag, ignore_errors=True)
    return {
        "requested_msgs_per_s": rate,
        "achieved_msgs_per_s": achieved,
        "message_bytes": int(size),
        "mb_per_s": achieved * int(size) / 1e6,
        "sent": int(sent),
        "recorded": got,
        "lost": int(sent) - got,
    }


def recorder_sweep(rates, seconds: float, beams: int, domain: int, tmp: Path) -> list[dict]:
    """record_rate at each rate for ``seconds`` (domains ``domain``, ``domain`` + 1, ...)."""
    rows = []
    for i, r in enumerate(rates):
        s = record_rate(r, int(r * seconds), beams, domain + i, tmp)
        rows.append(s)
        print(
            f"recorder, {s['message_bytes']} B messages: "
            f"{s['achieved_msgs_per_s']:.0f} msg/s offered "
            f"({s['mb_per_s']:.1f} MB/s), {s['recorded']}/{s['sent']} recorded"
        )
    return rows


def player_timing(tmp: Path, domain: int, sim_s: float, rates) -> dict:
    bag = tmp / "graph"
    args = ["--rtf", 1, "--duration", sim_s, "--record", bag, "--run-dir", tmp / "rec-logs"]
    graph = start_graph(*args, env=ros_env(domain))
    if graph.wait() != 0:
        raise subprocess.CalledProcessError(graph.returncode, ["run.sh", *map(str, args)])
    out = {}
    for rate in rates:
        stats = tmp / f"play_{rate}.json"
        subprocess.run(
            [
                str(ROOT / "errand"),
                "bag",
                "play",
                str(bag),
                "--rate",
                str(rate),
                "--stats",
                str(stats),
            ],
            env=ros_env(domain + 1),
            check=True,
            stdout=subprocess.DEVNULL,
            stderr=subprocess.DEVNULL,
            timeout=600,
        )
        out[str(rate)] = json.loads(stats.read_text())
    return out


def main():
    a = arguments("bags", __doc__)
    tmp = Path(tempfile.mkdtemp(prefix="errand-bench-bags-"))
    rates = [1000, 4000] if a.quick else [1000, 2000, 4000, 8000, 16000]
    seconds = 2.0 if a.quick else 5.0
    small = recorder_sweep(rates, seconds, 360, 30, tmp)
    large = recorder_sweep([200, 800] if a.quick else [200, 400, 800, 1600], seconds, 16000, 45,
                           tmp)  # fmt: skip
    best_small = max(
        [s for s in small if s["lost"] == 0], key=lambda s: s["achieved_msgs_per_s"], default=None
    )
    best_large = max(
        [s for s in large if s["lost"] == 0], key=lambda s: s["mb_per_s"], default=None
    )
    play = player_timing(tmp, 60, 20.0 if a.quick else 60.0, [1.0, 10.0])
    for rate, st in play.items():
        e = st["timing_error_ms"]
        print(
            f"player at rate {rate}: {st['messages']} messages, "
            f"lateness median {e['median']:.2f} ms, "
            f"p95 {e['p95']:.2f} ms, p99 {e['p99']:.2f} ms, max {e['max']:.1f} ms"
        )
    out = {
        **header("bags"),
        "recorder_small": small,
        "recorder_large": large,
        "sustained_no_loss": {
            "small_msgs_per_s": best_small["achieved_msgs_per_s"] if best_small else None,
            "small_mb_per_s": best_small["mb_per_s"] if best_small else None,
            "large_msgs_per_s": best_large["achieved_msgs_per_s"] if best_large else None,
            "large_mb_per_s": best_large["mb_per_s"] if best_large else None,
        },
        "player": play,
    }
    write(out, a.out, plot)
    shutil.rmtree(tmp, ignore_errors=True)


def plot(out, plt):
    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(10, 3.4))
    for key, marker in (("recorder_small", "o"), ("recorder_large", "s")):
        rows = out[key]
        label = f"{rows[0]['message_bytes'] / 1000:.1f} kB"
        ax1.plot(
            [r["achieved_msgs_per_s"] for r in rows],
            [r["recorded"] / r["sent"] for r in rows],
            marker=marker,
            label=f"{label} messages",
        )
    ax1.set(
        xscale="log",
        xlabel="offered messages / s",
        ylabel="fraction recorded",
        ylim=(0, 1.05),
        title="recorder",
    )
    ax1.legend()
    names = list(out["player"])
    for i, k in enumerate(names):
        e = out["player"][k]["timing_error_ms"]
        ax2.bar(
            [i * 3, i * 3 + 1, i * 3 + 2],
            [e["median"], e["p95"], e["p99"]],
            color=["tab:blue", "tab:orange", "tab:red"],
        )
    ax2.set_xticks([1, 4][: len(names)], [f"rate {k}" for k in names])
    ax2.set(ylabel="lateness, ms (median, p95, p99)", title="player timing")
    return fig


if __name__ == "__main__":
    main()
