"""The tracker's cost of a long smoothing lag: memory of the region ancestry and time per update.

The learned policy's delayed backups need the smoothed belief k decisions back (tens of seconds),
so tracker_node keeps ``lag_s`` of region ancestry (120 s = 240 updates in
config/params/tracker.yaml; docs/policy.md). This measures, for the region filter at the graph's
1000 particles per entity and at training's 300, and lags of 5 (the published /beliefs/smoothed),
60 and 240 updates: the ancestry's bytes and the wall time of an update (``Tracker.process``) on
one core, the default office's fourteen entities, the robot patrolling, every tracker fed the same
observations (bench/tracker.py's runner), plus the time of one ``smoothed_at`` query at the
oldest stamp the lag covers.

    python bench/smoothing_lag.py [--quick]
"""

from __future__ import annotations

import time

import numpy as np
from errand_lab.bench.results import arguments, header, pin_to_one_core, write
from errand_lab.bench.sweep import patrol_driver

LAGS = (5, 60, 240)
PARTICLES = (300, 1000)


def measure(updates: int) -> dict:
    from errand.headless import office_models, run_tracking
    from errand.observation import ObservationModel
    from errand.tracking import FilterConfig, Tracker
    from office_sim import make_world

    pin_to_one_core()
    w = make_world("default", seed=1)
    regions, priors, infos = office_models(w.office)
    trackers = {
        f"{m}/{lag}": Tracker(regions, priors, "region", FilterConfig(m, lag=lag),
                              rng=np.random.default_rng(1))
        for m in PARTICLES for lag in LAGS
    }  # fmt: skip
    rng = np.random.default_rng(0)
    rec = run_tracking(w, trackers, infos, ObservationModel(), rng, 0.5 * updates,
                       on_idle=patrol_driver(rng, w.region_names))  # fmt: skip
    out = {}
    for name, tr in trackers.items():
        m, lag = (int(x) for x in name.split("/"))
        times = tr.update_times
        oldest = times[0]
        q0 = time.perf_counter()
        for _ in range(20):
            tr.smoothed_at(oldest)
        query = (time.perf_counter() - q0) / 20
        out[name] = {
            "particles_per_entity": m,
            "lag_updates": lag,
            "lag_s": 0.5 * lag,
            "entities": len(priors),
            "updates": len(rec.t),
            "ancestry_mb": tr.filter.hist.nbytes / 1e6,
            "ms_per_update": 1e3 * float(np.mean(rec.update_s[name][lag:])),
            "ms_per_update_p95": 1e3 * float(np.percentile(rec.update_s[name][lag:], 95)),
            "ms_per_smoothed_at_query": 1e3 * query,
        }
        print(f"{m:>5} particles, lag {lag:>3}: ancestry {out[name]['ancestry_mb']:.2f} MB, "
              f"{out[name]['ms_per_update']:.2f} ms/update, smoothed_at "
              f"{out[name]['ms_per_smoothed_at_query']:.2f} ms")  # fmt: skip
    return out


def plot(out, plt):
    fig, axes = plt.subplots(1, 2, figsize=(10, 4))
    for m in PARTICLES:
        rows = [out["results"][f"{m}/{lag}"] for lag in LAGS]
        axes[0].plot(LAGS, [r["ancestry_mb"] for r in rows], marker="o", label=f"{m} particles")
        axes[1].plot(LAGS, [r["ms_per_update"] for r in rows], marker="o", label=f"{m} particles")
    axes[0].set(xlabel="lag, updates (0.5 s each)", ylabel="MB", title="region ancestry kept")
    axes[1].set(xlabel="lag, updates", ylabel="ms", title="time per tracker update, one core")
    for ax in axes:
        ax.legend()
    return fig


def main():
    a = arguments("smoothing_lag", __doc__)
    updates = 300 if a.quick else 1200
    t0 = time.perf_counter()
    res = measure(updates)
    out = {**header("smoothing_lag"), "command": "python bench/smoothing_lag.py",
           "updates": updates, "wall_s": time.perf_counter() - t0, "results": res}  # fmt: skip
    write(out, a.out, plot)


if __name__ == "__main__":
    main()
