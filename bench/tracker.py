"""Tracker benchmark: speed, node latency, and accuracy against ground truth.

- speed: particle updates per second on one core, observation likelihoods included, 10 entities at
  1000 particles each, on observations recorded from a seeded simulator run;
- latency: /observations -> /beliefs of tracker_node in the running graph (./run.sh), wall time
  between the two arrivals at an outside subscriber;
- accuracy: seeded runs of the simulator (default office, people twice as lively as shipped, the
  robot driving to random regions), both filters at 100, 300 and 1000 particles fed the same
  observations: mean log loss of the true region (probabilities floored at 1e-6) and top-1
  accuracy, overall and by time since the entity was last seen;
- smoothing: the same kind of runs with people 2x and 4x as lively, both filters at 300 particles
  with fixed-lag smoothing at the node's lag (5 updates, 2.5 s): the log loss of the smoothed
  marginal about update i - k against the filtered one at update i - k, paired per seed, for every
  entity and for people alone (the entities that walk between regions).

    python bench/tracker.py [--quick]     (writes bench/results/tracker.json and .png; --quick:
                                          runs/bench/tracker-quick.json)
"""

from __future__ import annotations

import os
import time

import numpy as np
from errand_lab import fanout
from errand_lab.bench.results import (
    arguments,
    header,
    pin_to_one_core,
    ros_env,
    start_graph,
    write,
)
from errand_lab.bench.sweep import patrol_driver
from errand_lab.stats import mean_se
from errand_spec.codes import PERSON

COUNTS = (100, 300, 1000)
KINDS = ("region", "bootstrap")
BINS = [0.0, 5.0, 30.0, 60.0, 120.0, 300.0, np.inf]
LIVELY = 2  # scenario liveliness: people's P^2, region changes every one to three minutes


#: The default office's first five objects: the benchmark's 9 entities.
OBJECTS = ("mug", "stapler", "book", "laptop", "parcel")
SMOOTH_LIVELY = (2, 4)
SMOOTH_LAG = 5  # tracker_node's default lag, in updates
SMOOTH_PARTICLES = 300


def lively_world(seed: int, lively: int = LIVELY):
    """The default office with people ``lively`` times as lively; its office (and so the
    trackers' models) carries the same transition matrices as the simulator."""
    from office_sim import make_world

    return make_world("default", seed=seed, liveliness=lively, objects=OBJECTS)


# ---------------------------------------------------------------- speed
def speed(updates: int) -> dict:
    """Both filters fed the same observations by the headless runner; its per-update timing."""
    from errand.headless import office_models, run_tracking
    from errand.observation import ObservationModel
    from errand.tracking import EntityPrior, FilterConfig, Tracker

    pin_to_one_core()
    w = lively_world(1)
    regions, priors, infos = office_models(w.office)
    # Ten entities: the office's nine and a second alice.
    priors = priors + [EntityPrior("alice_2", priors[0].prior, priors[0].transition, 1.0)]
    trackers = {
        kind: Tracker(regions, priors, kind, FilterConfig(1000), rng=np.random.default_rng(1))
        for kind in KINDS
    }
    rng = np.random.default_rng(0)
    drive = patrol_driver(rng, w.region_names)
    rec = run_tracking(w, trackers, infos, ObservationModel(), rng, 0.5 * updates, on_idle=drive)
    out = {}
    for kind, tr in trackers.items():
        wall = float(rec.update_s[kind].sum())
        m = tr.filter.num_particles
        out[kind] = {
            "entities": len(priors),
            "particles_per_entity": m,
            "updates": len(rec.t),
            "wall_s": wall,
            "ms_per_update": 1e3 * wall / len(rec.t),
            "particle_updates_per_s": len(rec.t) * len(priors) * m / wall,
        }
    return out


# ---------------------------------------------------------------- latency
def latency(sim_s: float, domain: int) -> dict:
    import rclpy
    from errand_interfaces.msg import BeliefArray, EntityObservations
    from rclpy.executors import SingleThreadedExecutor
    from rclpy.node import Node

    ctx = rclpy.Context()
    rclpy.init(context=ctx, domain_id=domain)
    node = Node("latency_probe", context=ctx)
    obs_at, bel_at = {}, {}

    def key(m):
        return (m.header.stamp.sec, m.header.stamp.nanosec)

    node.create_subscription(
        EntityObservations,
        "/observations",
        lambda m: obs_at.setdefault(key(m), time.monotonic()),
        100,
    )
    node.create_subscription(
        BeliefArray, "/beliefs", lambda m: bel_at.setdefault(key(m), time.monotonic()), 100
    )
    ex = SingleThreadedExecutor(context=ctx)
    ex.add_node(node)
    proc = start_graph(
        "--duration", sim_s, "--run-dir", f"/tmp/errand-bench-tracker-{os.getpid()}",
        env=ros_env(domain),
    )  # fmt: skip
    while proc.poll() is None:
        ex.spin_once(timeout_sec=0.005)
    ex.shutdown()
    node.destroy_node()
    rclpy.try_shutdown(context=ctx)
    lat = np.array([bel_at[k] - obs_at[k] for k in obs_at if k in bel_at]) * 1e3
    return {
        "sim_s": sim_s,
        "pairs": int(len(lat)),
        "observations": len(obs_at),
        "median_ms": float(np.median(lat)),
        "p95_ms": float(np.percentile(lat, 95)),
        "max_ms": float(lat.max()),
        "exit_code": proc.returncode,
    }


# ---------------------------------------------------------------- accuracy
def accuracy_run(args) -> dict:
    seed, duration = args
    from errand.headless import office_models, run_tracking
    from errand.headless.tracking_run import log_loss
    from errand.observation import ObservationModel
    from errand.tracking import FilterConfig, Tracker

    w = lively_world(seed)
    regions, priors, infos = office_models(w.office)
    trackers = {
        f"{k}_{n}": Tracker(
            regions, priors, k, FilterConfig(n), rng=np.random.default_rng(seed + 7)
        )
        for k in KINDS
        for n in COUNTS
    }
    rng = np.random.default_rng(seed)
    rec = run_tracking(
        w,
        trackers,
        infos,
        ObservationModel(),
        rng,
        duration,
        on_idle=patrol_driver(rng, w.region_names),
    )
    since = rec.since_seen()
    out = {"seed": seed, "updates": len(rec.t), "entities": len(infos), "per_tracker": {}}
    for name, probs in rec.filtered.items():
        ll = log_loss(probs, rec.truth)
        top1 = np.argmax(probs, axis=-1) == rec.truth
        out["per_tracker"][name] = {
            "ll": ll.ravel().tolist(),
            "top1": top1.ravel().astype(int).tolist(),
        }
    out["since"] = since.ravel().tolist()
    return out


def smoothing_run(args) -> dict:
    """Filtered against fixed-lag smoothed log loss, per tracker kind, for one seed."""
    seed, lively, duration = args
    from errand.headless import office_models, run_tracking
    from errand.headless.tracking_run import log_loss
    from errand.observation import ObservationModel
    from errand.tracking import FilterConfig, Tracker

    w = lively_world(seed, lively)
    regions, priors, infos = office_models(w.office)
    people = np.array([e.kind == PERSON for e in w.office.entities])
    trackers = {
        k: Tracker(
            regions, priors, k, FilterConfig(SMOOTH_PARTICLES, lag=SMOOTH_LAG),
            rng=np.random.default_rng(seed + 7),
        )
        for k in KINDS
    }  # fmt: skip
    rng = np.random.default_rng(seed)
    rec = run_tracking(
        w, trackers, infos, ObservationModel(), rng, duration,
        on_idle=patrol_driver(rng, w.region_names), lags=(SMOOTH_LAG,),
    )  # fmt: skip
    k = SMOOTH_LAG
    truth = rec.truth[:-k]
    out = {"seed": seed, "lively": lively}
    for name in trackers:
        fl = log_loss(rec.filtered[name][:-k], truth)  # filtered at update i - k
        sm = log_loss(rec.smoothed[name][k][k:], truth)  # smoothed about update i - k
        out[name] = {
            "filtered": float(fl.mean()),
            "smoothed": float(sm.mean()),
            "filtered_people": float(fl[:, people].mean()),
            "smoothed_people": float(sm[:, people].mean()),
        }
    return out


def summarise_smoothing(runs: list[dict]) -> dict:
    """Per liveliness and filter: mean +- s.e. over seeds of filtered and smoothed log loss, and
    of their paired difference (filtered - smoothed: positive favours smoothing), with the number
    of seeds where smoothing won."""
    out = {}
    for lively in SMOOTH_LIVELY:
        rs = [r for r in runs if r["lively"] == lively]
        out[str(lively)] = {}
        for kind in KINDS:
            entry = {}
            for suffix in ("", "_people"):
                f = [r[kind]["filtered" + suffix] for r in rs]
                sm = [r[kind]["smoothed" + suffix] for r in rs]
                gain = [a - b for a, b in zip(f, sm)]
                entry["all" if not suffix else "people"] = {
                    "filtered": mean_se(f),
                    "smoothed": mean_se(sm),
                    "gain": mean_se(gain),
                    "smoothing_won": int(sum(g > 0 for g in gain)),
                    "seeds": len(gain),
                }
            out[str(lively)][kind] = entry
    return out


def summarise(runs: list[dict]) -> dict:
    """Pooled means, and across-seed mean +- standard error (seeds are the independent unit: one
    run's samples are strongly correlated in time)."""
    res = {}
    for name in runs[0]["per_tracker"]:
        per_seed = []
        for r in runs:
            since = np.array(r["since"])
            ll = np.array(r["per_tracker"][name]["ll"])
            top1 = np.array(r["per_tracker"][name]["top1"])
            bins = []
            for lo, hi in zip(BINS[:-1], BINS[1:]):
                sel = (since >= lo) & (since < hi)
                bins.append(
                    (
                        int(sel.sum()),
                        ll[sel].mean() if sel.any() else None,
                        top1[sel].mean() if sel.any() else None,
                    )
                )
            never = ~np.isfinite(since)
            per_seed.append(
                {
                    "ll": ll.mean(),
                    "top1": top1.mean(),
                    "bins": bins,
                    "never": (
                        int(never.sum()),
                        ll[never].mean() if never.any() else None,
                        top1[never].mean() if never.any() else None,
                    ),
                }
            )
        by_bin = []
        for i, (lo, hi) in enumerate(zip(BINS[:-1], BINS[1:])):
            by_bin.append(
                {
                    "since_s": [lo, hi if np.isfinite(hi) else None],
                    "n": int(sum(p["bins"][i][0] for p in per_seed)),
                    "log_loss": mean_se([p["bins"][i][1] for p in per_seed]),
                    "top1": mean_se([p["bins"][i][2] for p in per_seed]),
                }
            )
        res[name] = {
            "log_loss": mean_se([p["ll"] for p in per_seed]),
            "top1": mean_se([p["top1"] for p in per_seed]),
            "by_since_seen": by_bin,
            "never_seen": {
                "n": int(sum(p["never"][0] for p in per_seed)),
                "log_loss": mean_se([p["never"][1] for p in per_seed]),
                "top1": mean_se([p["never"][2] for p in per_seed]),
            },
        }
    return res


def paired(runs: list[dict]) -> dict:
    """Region minus bootstrap at equal particle counts, per seed (both saw the same observations),
    as mean +- standard error over seeds: overall and per since-seen bin; negative log loss and
    positive top-1 differences favour the region filter."""
    out = {}
    for n in COUNTS:
        a, b = f"region_{n}", f"bootstrap_{n}"
        d_ll, d_top = [], []
        bins = [[] for _ in BINS[:-1]]
        bins_top = [[] for _ in BINS[:-1]]
        for r in runs:
            since = np.array(r["since"])
            la, lb = np.array(r["per_tracker"][a]["ll"]), np.array(r["per_tracker"][b]["ll"])
            ta, tb = np.array(r["per_tracker"][a]["top1"]), np.array(r["per_tracker"][b]["top1"])
            d_ll.append((la - lb).mean())
            d_top.append((ta - tb).mean())
            for i, (lo, hi) in enumerate(zip(BINS[:-1], BINS[1:])):
                sel = (since >= lo) & (since < hi)
                if sel.any():
                    bins[i].append((la - lb)[sel].mean())
                    bins_top[i].append((ta - tb)[sel].mean())
        out[str(n)] = {
            "log_loss": mean_se(d_ll),
            "top1": mean_se(d_top),
            "by_since_seen": [
                {
                    "since_s": [lo, hi if np.isfinite(hi) else None],
                    "log_loss": mean_se(bl),
                    "top1": mean_se(bt),
                }
                for (lo, hi), bl, bt in zip(zip(BINS[:-1], BINS[1:]), bins, bins_top)
            ],
        }
    return out


def fmt(st: dict) -> str:
    if st["mean"] is None:
        return "-"
    return f"{st['mean']:.3f}" + (f" +- {st['se']:.3f}" if st["se"] is not None else "")


def losses(v: dict) -> str:
    """Log loss and top-1, overall and of entities unseen for over 300 s, of a summary entry."""
    long = v["by_since_seen"][-1]
    return (
        f"log loss {fmt(v['log_loss'])}, top-1 {fmt(v['top1'])}; "
        f"unseen > 300 s: log loss {fmt(long['log_loss'])}, top-1 {fmt(long['top1'])}"
    )


def main():
    a = arguments("tracker", __doc__, fan_out=True)

    sp = speed(60 if a.quick else 400)
    for k, v in sp.items():
        print(
            f"speed {k:>9}: {v['particle_updates_per_s'] / 1e6:.2f} M particle updates/s "
            f"({v['entities']} entities x {v['particles_per_entity']}, "
            f"{v['ms_per_update']:.2f} ms/update)"
        )
    lat = latency(20.0 if a.quick else 120.0, domain=225)
    print(
        f"latency /observations -> /beliefs: median {lat['median_ms']:.1f} ms, "
        f"p95 {lat['p95_ms']:.1f} ms, "
        f"max {lat['max_ms']:.1f} ms over {lat['pairs']} observations"
    )

    seeds = (1, 2) if a.quick else (1, 2, 3, 4, 5, 6)
    duration = 120.0 if a.quick else 900.0
    with fanout.from_args(a) as fan:
        runs = fan.map(accuracy_run, [(s, duration) for s in seeds])
    acc = summarise(runs)
    diff = paired(runs)
    for name, v in acc.items():
        print(
            f"accuracy {name:>14}: {losses(v)} (n={v['by_since_seen'][-1]['n']}); "
            f"never seen: log loss {fmt(v['never_seen']['log_loss'])}"
        )
    for n, v in diff.items():
        print(f"region - bootstrap at {n:>4}: {losses(v)}")
    s_seeds = seeds
    s_duration = 120.0 if a.quick else 600.0
    with fanout.from_args(a) as fan:
        s_runs = fan.map(
            smoothing_run, [(s, lv, s_duration) for lv in SMOOTH_LIVELY for s in s_seeds]
        )
    smooth = summarise_smoothing(s_runs)
    for lively, per in smooth.items():
        for kind, v in per.items():
            for who, st in v.items():
                print(
                    f"smoothing x{lively} {kind:>9} {who:>6}: filtered {fmt(st['filtered'])}, "
                    f"smoothed {fmt(st['smoothed'])}, gain {fmt(st['gain'])} "
                    f"(smoothing won {st['smoothing_won']}/{st['seeds']})"
                )
    out = {
        **header("tracker"),
        "speed": sp,
        "latency": lat,
        "accuracy": {
            "seeds": list(seeds),
            "duration_s": duration,
            "lively_power": LIVELY,
            "updates_per_run": runs[0]["updates"],
            "entities": runs[0]["entities"],
            "trackers": acc,
            "region_minus_bootstrap": diff,
        },
        "smoothing": {
            "seeds": list(s_seeds),
            "duration_s": s_duration,
            "lag_updates": SMOOTH_LAG,
            "particles_per_entity": SMOOTH_PARTICLES,
            "label": "region label changes on arrival (docs/decisions.md)",
            "by_liveliness": smooth,
        },
        "targets": {"particle_updates_per_s": 2e6},
    }
    write(out, a.out, plot)


def plot(out, plt):
    acc = out["accuracy"]["trackers"]
    fig, axes = plt.subplots(1, 4, figsize=(17, 3.6))
    labels = ["0-5", "5-30", "30-60", "60-120", "120-300", ">300"]
    colors = {"region": "tab:blue", "bootstrap": "tab:orange"}
    styles = {100: ":", 300: "--", 1000: "-"}
    for name, v in acc.items():
        kind, n = name.rsplit("_", 1)
        xs = [i for i, b in enumerate(v["by_since_seen"]) if b["n"]]
        for ax, key in ((axes[0], "log_loss"), (axes[1], "top1")):
            ys = [v["by_since_seen"][i][key]["mean"] for i in xs]
            es = [v["by_since_seen"][i][key]["se"] or 0.0 for i in xs]
            ax.errorbar(
                np.array(xs) + (0.06 if kind == "bootstrap" else -0.06),
                ys,
                yerr=es,
                fmt=styles[int(n)],
                color=colors[kind],
                marker="o",
                ms=3,
                capsize=2,
                label=f"{kind} {n}",
            )
    for ax, title in (
        (axes[0], "log loss of the true region (+- s.e. over seeds)"),
        (axes[1], "top-1 accuracy (+- s.e. over seeds)"),
    ):
        ax.set_xticks(range(len(labels)), labels)
        ax.set(xlabel="seconds since last seen", title=title)
    axes[0].legend(fontsize=7)
    sp = out["speed"]
    axes[2].bar(
        list(sp),
        [v["particle_updates_per_s"] / 1e6 for v in sp.values()],
        color=[colors[k] for k in sp],
    )
    axes[2].axhline(2.0, color="k", ls="--", lw=1, label="target 2 M")
    axes[2].set(title="speed, one core, 10 x 1000", ylabel="M particle updates / s")
    axes[2].legend()
    sm = out["smoothing"]["by_liveliness"]
    xs, ys, es, cs, names = [], [], [], [], []
    for i, (lively, per) in enumerate(sm.items()):
        for j, kind in enumerate(KINDS):
            for m, who in enumerate(("all", "people")):
                g = per[kind][who]["gain"]
                xs.append(i * 5 + j * 2 + m)
                ys.append(g["mean"])
                es.append(g["se"] or 0.0)
                cs.append(colors[kind] if who == "all" else "tab:gray")
                names.append(f"x{lively} {kind[:4]} {who[:3]}")
    axes[3].bar(xs, ys, yerr=es, color=cs, capsize=2)
    axes[3].axhline(0.0, color="k", lw=1)
    axes[3].set_xticks(xs, names, rotation=60, fontsize=7)
    lag = out["smoothing"]["lag_updates"]
    axes[3].set(title=f"smoothing gain at lag {lag} (filtered - smoothed)", ylabel="log loss")
    return fig


if __name__ == "__main__":
    main()
