"""The learned policy against its references (issue 19): weights files side by side, on the same
seeded scenarios as ``bench/delivery.py``'s, with the manual policy and the ground-truth oracle.

Each ``--arm NAME=WEIGHTS`` is Smoothed Sarsa, greedy, with those weights (in the state mode the
file was trained in), on the region filter. Per office and size: its total completion time
[95 %], the paired difference manual - arm [95 %], the share of the oracle's gap it captures,
(manual - arm) / (manual - oracle), with a bootstrap interval over the seeds, failed pick-ups and
deliveries per episode beside manual's, and the wall time of a decision (median, p95). Two sets
of scenarios:

- the shipped offices (default, twin_corridor), n = 2, 4, 6, 8, 10, ``--seeds`` per size;
- ``--unseen-offices`` generated offices that no training run draws (training's generated offices
  have seeds below 10^6; these are generated-2000000, generated_two_sided-2000001,
  generated-2000002, ..., the two layouts in turn), n = 4 and 8, ``--unseen-seeds`` per size.

Episodes are ``bench/delivery.py``'s own (``delivery.run_episode``: the same scenario, seeds,
particles, physics step and time limit), so its manual and oracle rows are these: ``--reuse
CHECKPOINT`` (a ``delivery.py`` checkpoint, or its packed ``.gz``) takes them from there instead
of running them again, and its learned arm's episodes too for the arm of the same weights file.
Every episode this bench runs goes to its checkpoint (``learned_policy.checkpoint.jsonl`` beside
the output), an arm's rows tagged with its weights file's SHA-256 (a changed file's rows are run
again); ``--resume`` goes on from it.

The targets are the issue's: in both shipped offices at every n, a share >= 60 % with the
interval of manual - arm above zero, and failed acts no more than manual's; in every unseen
office and size faster than manual on average, and a share >= 40 % averaged over them; decision
p95 < 20 ms. Only a run of the full settings (FULL) writes bench/results/learned_policy.json and
.png; any other writes under runs/bench/ (bench/common.py's rule).

    python bench/learned_policy.py --arm shipped=config/policy/learned.yaml \\
        --arm v2=config/policy/candidate.yaml [--seeds N] [--unseen-offices K] \\
        [--unseen-seeds M] [--reuse bench/results/delivery_references.checkpoint.jsonl] \\
        [--workers W] [--resume] [--quick] [--markdown]
"""

from __future__ import annotations

import os

os.environ.setdefault("OMP_NUM_THREADS", "1")  # one core per worker: no BLAS threads

import gzip  # noqa: E402
import json  # noqa: E402
import sys  # noqa: E402
import time  # noqa: E402
from pathlib import Path  # noqa: E402

import numpy as np  # noqa: E402
from errand_lab import fanout  # noqa: E402
from common import header, mean_ci95, parser, results_path, write, yerr  # noqa: E402

import delivery  # noqa: E402

SHIPPED = delivery.OFFICES
SIZES = delivery.SIZES
UNSEEN_SIZES = (4, 8)
#: The first unseen generated office: training draws generated offices' seeds below 10^6, and
#: bench/delivery.py's own unseen office is generated-1000003.
UNSEEN_BASE = 2_000_000
MANUAL, ORACLE = "region", delivery.ORACLE  # the row names delivery.py gives them
RESERVED = {"manual", "region", "bootstrap", "oracle", "sarsa", *delivery.POUCT}
FULL = {"seeds": 100, "unseen_offices": 5, "unseen_seeds": 30}
TARGETS = {"share_shipped_min": 0.60, "share_unseen_mean_min": 0.40, "decide_ms_p95_max": 20.0}


def unseen_offices(k: int) -> list[str]:
    """``k`` generated offices of seeds UNSEEN_BASE, UNSEEN_BASE + 1, ..., the layouts in turn
    (rooms north of a corridor; rooms on both sides of one)."""
    kinds = ("generated", "generated_two_sided")
    return [f"{kinds[i % 2]}-{UNSEEN_BASE + i}" for i in range(k)]


def config(a) -> dict:
    """What every episode of a run depends on (a checkpoint serves any run of the same)."""
    return {"particles_per_entity": delivery.PARTICLES, "physics_dt_s": delivery.PHYSICS_DT,
            "time_limit_s": delivery.TIME_LIMIT_S}  # fmt: skip


# ---------------------------------------------------------------- one episode (a worker)
def run(job) -> dict:
    """(office, n, seed, arm, weights file or None, its SHA-256) -> delivery.py's row, named by
    the arm (manual: "region", as delivery.py names it)."""
    office, n, seed, arm, path, sha = job
    if arm in (MANUAL, ORACLE):
        return delivery.run_episode((office, n, seed, arm))
    if delivery._WEIGHTS.get("path") != path:  # another arm's weights: load these
        delivery._WEIGHTS.clear()
        delivery.use_weights(path, sha)
    row = delivery.run_episode((office, n, seed, delivery.SARSA))
    return {**row, "filter": arm}


def key(office, n, seed, arm) -> tuple:
    return (office, int(n), int(seed), arm)


# ---------------------------------------------------------------- rows
def read_rows(path: Path, cfg: dict, shas: dict, what: str) -> dict:
    """The rows of a checkpoint (plain or ``.gz``) by key: manual and oracle rows, and each arm's
    rows run with its current weights (``shas``: arm -> SHA-256; a ``delivery.py`` checkpoint's
    learned-arm rows count as the arm whose file they were run with). A file written with other
    episode settings is refused."""
    opener = gzip.open if path.suffix == ".gz" else open
    by_sha = {sha: arm for arm, sha in shas.items()}
    out = {}
    with opener(path, "rt") as f:
        first = json.loads(f.readline() or "{}").get("config", {})
        mine = {k: first.get(k) for k in cfg}
        if mine != cfg:
            sys.exit(f"{path}: its episodes were run with {mine}, not {cfg} ({what})")
        for r in delivery.checkpoint_rows(f, path):
            arm = r["filter"]
            if arm == delivery.SARSA:  # delivery.py's learned arm: an arm's, if the same file
                arm = by_sha.get(r.get("weights_sha256"), "")
                r = {**r, "filter": arm}
            if arm in (MANUAL, ORACLE) or (arm in shas and r.get("weights_sha256") == shas[arm]):
                out[key(r["office"], r["n"], r["seed"], arm)] = r
    return out


# ---------------------------------------------------------------- summary
def cell(by: dict, office: str, n: int, seeds: int, arms: list[str], rng) -> dict:
    """Each arm against manual and the oracle on the seeds all three ran."""
    out = {}
    for arm in arms:
        ss = [s for s in range(seeds) if all(key(office, n, s, a) in by
                                             for a in (MANUAL, ORACLE, arm))]  # fmt: skip
        if not ss:
            continue
        get = {a: np.array([by[key(office, n, s, a)]["total_s"] for s in ss])
               for a in (MANUAL, ORACLE, arm)}  # fmt: skip

        def failed(a):
            return float(np.mean([sum(1 for x in by[key(office, n, s, a)]["attempts"] if not x[3])
                                  for s in ss]))  # fmt: skip

        ms = [x for s in ss for x in by[key(office, n, s, arm)].get("decide_ms", [])]
        man, ora, pol = get[MANUAL].mean(), get[ORACLE].mean(), get[arm].mean()
        out[arm] = {
            "pairs": len(ss),
            "total_s": mean_ci95(get[arm]),
            "manual_total_s": mean_ci95(get[MANUAL]),
            "oracle_total_s": mean_ci95(get[ORACLE]),
            "manual_minus_s": mean_ci95(get[MANUAL] - get[arm]),
            "oracle_gap": float((man - ora) / man) if man else None,
            "share_captured": float((man - pol) / (man - ora)) if man != ora else None,
            "share_ci95": delivery.bootstrap_share(get[MANUAL], get[arm], get[ORACLE], rng),
            "failed_acts": failed(arm),
            "manual_failed_acts": failed(MANUAL),
            "decide_ms_median": float(np.median(ms)) if ms else None,
            "decide_ms_p95": float(np.percentile(ms, 95)) if ms else None,
            "unfinished": int(sum(not by[key(office, n, s, arm)]["finished"] for s in ss)),
        }
    return out


def summarise(by: dict, arms: list[str], a) -> dict:
    rng = np.random.default_rng(0)
    shipped = {o: {str(n): cell(by, o, n, a.seeds, arms, rng) for n in a.sizes} for o in SHIPPED}
    unseen = {o: {str(n): cell(by, o, n, a.unseen_seeds, arms, rng) for n in UNSEEN_SIZES}
              for o in unseen_offices(a.unseen_offices)}  # fmt: skip
    verdict = {}
    for arm in arms:
        cells = [c[arm] for per in shipped.values() for c in per.values() if arm in c]
        ucells = [c[arm] for per in unseen.values() for c in per.values() if arm in c]
        shares = [c["share_captured"] for c in ucells if c["share_captured"] is not None]
        p95 = [c["decide_ms_p95"] for c in cells + ucells if c["decide_ms_p95"] is not None]
        share_ok = [c["share_captured"] is not None
                    and c["share_captured"] >= TARGETS["share_shipped_min"]
                    and (c["manual_minus_s"]["ci95"][0] or 0) > 0 for c in cells]  # fmt: skip
        fails_ok = [c["failed_acts"] <= c["manual_failed_acts"] for c in cells]
        faster = [c["manual_minus_s"]["mean"] > 0 for c in ucells]
        mean_share = float(np.mean(shares)) if shares else None
        unseen_ok = bool(ucells) and all(faster) and (mean_share or 0) >= TARGETS[
            "share_unseen_mean_min"]  # fmt: skip
        verdict[arm] = {
            "share_min_shipped": min(
                (c["share_captured"] for c in cells if c["share_captured"] is not None),
                default=None,
            ),
            "share_shipped_met": bool(cells) and all(share_ok),
            "failed_acts_met": bool(cells) and all(fails_ok),
            "unseen_faster_in": int(sum(faster)),
            "unseen_cells": len(ucells),
            "unseen_share_mean": mean_share,
            "unseen_met": unseen_ok,
            "decide_ms_p95_max": max(p95) if p95 else None,
        }
    return {"shipped_offices": shipped, "unseen_offices": unseen, "verdict": verdict}


def ci(st, digits=0) -> str:
    lo, hi = st["ci95"]
    m = f"{st['mean']:.{digits}f}"
    return m if lo is None else f"{m} [{lo:.{digits}f}, {hi:.{digits}f}]"


def markdown(out: dict) -> str:
    lines = ["| office | n | arm | seeds | manual, s | arm, s | manual − arm, s | share of the "
             "oracle's gap | failed acts (arm / manual) | decision p95, ms |",
             "|---|---|---|---|---|---|---|---|---|---|"]  # fmt: skip
    for part in ("shipped_offices", "unseen_offices"):
        for office, per in out[part].items():
            for n, c in per.items():
                for arm, e in c.items():
                    lo, hi = e["share_ci95"]
                    share = (f"**{100 * e['share_captured']:.0f} %**" + (
                        f" [{100 * lo:.0f}, {100 * hi:.0f}]" if lo is not None else "")
                        if e["share_captured"] is not None else "-")  # fmt: skip
                    lines.append(
                        f"| {office} | {n} | {arm} | {e['pairs']} | {ci(e['manual_total_s'])} | "
                        f"{ci(e['total_s'])} | {ci(e['manual_minus_s'], 1)} | {share} | "
                        f"{e['failed_acts']:.2f} / {e['manual_failed_acts']:.2f} | "
                        f"{e['decide_ms_p95'] or 0:.1f} |"
                    )
    return "\n".join(lines)


def plot(out, plt):
    arms = list(out["verdict"])
    fig, axes = plt.subplots(1, 3, figsize=(15, 4))
    for j, office in enumerate(SHIPPED):
        ax = axes[j]
        for i, arm in enumerate(arms):
            per = out["shipped_offices"][office]
            ns = [int(n) for n, c in per.items()
                  if arm in c and c[arm]["share_captured"] is not None]  # fmt: skip
            es = [per[str(n)][arm] for n in ns]
            y = [100 * e["share_captured"] for e in es]
            lo = [100 * (e["share_captured"] - (e["share_ci95"][0] or e["share_captured"]))
                  for e in es]  # fmt: skip
            hi = [100 * ((e["share_ci95"][1] or e["share_captured"]) - e["share_captured"])
                  for e in es]  # fmt: skip
            ax.errorbar(np.array(ns) + 0.15 * (i - (len(arms) - 1) / 2), y, yerr=[lo, hi],
                        marker="o", ms=3, capsize=2, label=arm)  # fmt: skip
        ax.axhline(100 * TARGETS["share_shipped_min"], color="k", ls=":", label="target")
        ax.axhline(0, color="grey", lw=0.5)
        ax.set(xlabel="tasks", ylabel="share of the oracle's gap captured, %", title=office)
        ax.legend(fontsize=8)
    ax = axes[2]
    offices = list(out["unseen_offices"])
    for i, arm in enumerate(arms):
        xs, ys, errs = [], [], []
        for k, office in enumerate(offices):
            for m, n in enumerate(UNSEEN_SIZES):
                e = out["unseen_offices"][office][str(n)].get(arm)
                if e is None:
                    continue
                xs.append(2 * k + m + 0.2 * (i - (len(arms) - 1) / 2))
                ys.append(e["manual_minus_s"]["mean"])
                errs.append(e["manual_minus_s"])
        ax.errorbar(xs, ys, yerr=yerr(errs), ls="none", marker="o", ms=3, capsize=2, label=arm)
    ax.axhline(0, color="k", lw=0.5)
    ax.set_xticks([2 * k + m for k in range(len(offices)) for m in range(len(UNSEEN_SIZES))],
                  [f"{o.split('-')[-1][-2:]}/n{n}" for o in offices for n in UNSEEN_SIZES],
                  rotation=90, fontsize=7)  # fmt: skip
    ax.set(ylabel="manual − arm, s (> 0: faster)", title="unseen generated offices")
    ax.legend(fontsize=8)
    fig.tight_layout()
    return fig


# ---------------------------------------------------------------- main
def short_of_full(a) -> list[str]:
    if a.quick:
        return ["quick"]
    short = [f"seeds{a.seeds}"] if a.seeds < FULL["seeds"] else []
    if a.unseen_offices < FULL["unseen_offices"] or a.unseen_seeds < FULL["unseen_seeds"]:
        short.append(f"unseen{a.unseen_offices}x{a.unseen_seeds}")
    return short


def main() -> None:
    ap = parser(__doc__)
    ap.add_argument("--arm", action="append", default=[], metavar="NAME=WEIGHTS",
                    help="a learned arm: its name and weights file (repeatable)")  # fmt: skip
    ap.add_argument("--seeds", type=int, default=FULL["seeds"], help="seeds per size, shipped")
    ap.add_argument("--sizes", default="2,4,6,8,10", help="sizes in the shipped offices")
    ap.add_argument("--unseen-offices", type=int, default=FULL["unseen_offices"],
                    help="unseen generated offices")  # fmt: skip
    ap.add_argument("--unseen-seeds", type=int, default=FULL["unseen_seeds"],
                    help="seeds per size (n = 4, 8) in each unseen office")  # fmt: skip
    ap.add_argument(
        "--reuse",
        action="append",
        default=[],
        metavar="CHECKPOINT",
        help="take manual, oracle and same-weights episodes from a bench/delivery.py checkpoint",
    )
    fanout.add_arguments(ap)
    ap.add_argument("--resume", action="store_true", help="go on from the checkpoint")
    ap.add_argument("--markdown", action="store_true", help="print the README table of --out")
    a = ap.parse_args()
    if a.markdown:
        print(markdown(json.loads(Path(a.out or delivery.RESULTS / "learned_policy.json")
                                  .read_text())))  # fmt: skip
        return
    if a.quick:
        a.seeds, a.sizes, a.unseen_offices, a.unseen_seeds = 2, "2,4", 1, 2
    a.sizes = tuple(int(x) for x in str(a.sizes).split(","))
    arms = {}
    for spec in a.arm:
        name, sep, path = spec.partition("=")
        if not sep or not name or not path:
            ap.error(f"--arm {spec!r}: expected NAME=WEIGHTS")
        if name in RESERVED or name in arms:
            ap.error(f"--arm {spec!r}: the name {name!r} is taken (reserved: "
                     f"{', '.join(sorted(RESERVED))})")  # fmt: skip
        if not Path(path).is_file():
            ap.error(f"--arm {spec!r}: no such weights file")
        arms[name] = str(Path(path).resolve())
    if not arms:
        ap.error("give at least one --arm NAME=WEIGHTS")
    if min(a.seeds, a.workers) < 1 or a.unseen_offices < 0 or a.unseen_seeds < 0:
        ap.error("--seeds and --workers must be >= 1, the unseen counts >= 0")
    from errand.policy.weights import WeightsError, load_weights

    for name, path in arms.items():
        try:
            load_weights(path)
        except WeightsError as exc:
            ap.error(f"--arm {name}: {exc}")
    shas = {name: delivery.file_sha256(path) for name, path in arms.items()}
    cfg = config(a)
    out = results_path("learned_policy", a.out, short_of_full(a))
    ckpt = out.with_name(out.stem + ".checkpoint.jsonl")
    done = read_rows(ckpt, cfg, shas, "--resume") if a.resume and ckpt.exists() else {}
    if not a.resume or not ckpt.exists():
        ckpt.write_text(json.dumps({"config": cfg}) + "\n")
    reused = {}
    for path in a.reuse:
        p = Path(path)
        if not p.exists() and Path(path + ".gz").exists():
            p = Path(path + ".gz")
        if not p.exists():
            ap.error(f"--reuse {path}: no such checkpoint")
        got = read_rows(p, cfg, shas, f"--reuse {path}")
        reused.update({k: r for k, r in got.items() if k not in done})
    cells = [(o, n, a.seeds) for n in sorted(a.sizes, reverse=True) for o in SHIPPED]
    cells += [(o, n, a.unseen_seeds) for n in UNSEEN_SIZES
              for o in unseen_offices(a.unseen_offices)]  # fmt: skip
    names = [MANUAL, ORACLE, *arms]
    jobs = [(o, n, s, arm, arms.get(arm), shas.get(arm))
            for s in range(max(a.seeds, a.unseen_seeds)) for o, n, k in cells if s < k
            for arm in names]  # fmt: skip
    have = {**reused, **done}
    todo = [j for j in jobs if key(*j[:4]) not in have]
    print(f"{len(jobs)} episodes: {len(done)} from the checkpoint, {len(reused)} reused, "
          f"{len(todo)} to run on {a.workers} workers; checkpoint {ckpt}")  # fmt: skip
    t0 = time.perf_counter()
    try:
        with ckpt.open("a") as f, fanout.from_args(a, delivery.quiet_worker) as fan:
            for i, row in enumerate(fan.as_done(run, todo), 1):
                delivery.append(f, row)
                have[key(row["office"], row["n"], row["seed"], row["filter"])] = row
                if i % 50 == 0 or i == len(todo):
                    el = time.perf_counter() - t0
                    print(f"  {i}/{len(todo)} episodes in {el:.0f} s ({i / el:.2f}/s)", flush=True)
    except KeyboardInterrupt:
        sys.exit(f"interrupted: the episodes so far are in {ckpt}; go on with --resume")
    summary = summarise(have, list(arms), a)
    result = {
        **header("learned_policy"),
        "command": "python bench/learned_policy.py " + " ".join(sys.argv[1:]),
        "config": {
            **cfg,
            "seeds": a.seeds,
            "sizes": list(a.sizes),
            "unseen_offices": unseen_offices(a.unseen_offices),
            "unseen_sizes": list(UNSEEN_SIZES),
            "unseen_seeds": a.unseen_seeds,
        },  # fmt: skip
        "arms": {
            name: {"weights": path, "weights_sha256": shas[name]} for name, path in arms.items()
        },  # fmt: skip
        "short_of_full": short_of_full(a),
        "episodes_reused": len(reused),
        "wall_s_this_run": time.perf_counter() - t0,
        **summary,
        "targets": TARGETS,
    }
    for arm, v in summary["verdict"].items():
        print(f"{arm}: share min {v['share_min_shipped']}, shipped target met "
              f"{v['share_shipped_met']}, failed acts met {v['failed_acts_met']}, unseen faster "
              f"in {v['unseen_faster_in']}/{v['unseen_cells']} (mean share "
              f"{v['unseen_share_mean']}), p95 {v['decide_ms_p95_max']} ms")  # fmt: skip
    write(result, out, plot)


if __name__ == "__main__":
    main()
