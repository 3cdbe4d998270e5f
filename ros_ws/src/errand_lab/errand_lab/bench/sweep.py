"""The delivery sweep every delivery benchmark runs: its settings, its arms, one episode's row,
and the checkpoint of rows a run resumes from.

An episode is (office, n, seed, arm): the scenario ``generate_scenario(office, seed, n,
objects="tasks")`` at the headless physics step, the tracker with PARTICLES per entity and the
arm's filter, the world's and the observations' draws from ``default_rng([seed, n])``, the
policy's from ``default_rng([seed, n, 5])`` (``./errand episode`` runs the same), each task's
completion time capped at TIME_LIMIT_S. An :class:`Arm` is a name (a checkpoint row's
``filter``: ``region`` and ``bootstrap`` are the manual policy on either filter, the keys of every
committed checkpoint) and a PolicySpec.

A checkpoint is a JSON-lines file: a header ``{"config": ...}`` (what its episodes depend on;
a run goes on only from one that agrees), then one row per finished episode, appended, flushed
and fsync'd as it finishes, so an interrupted run loses at most the episodes in flight.
"""

from __future__ import annotations

import gzip
import hashlib
import json
import os
import sys
import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from errand.policy.pouct import PouctConfig
from errand.policy.spec import PolicySpec

from .. import episode as lab
from ..train_policy import SHIPPED_WEIGHTS  # noqa: F401 - the planner benches' Sarsa and guide
from .results import ROWS, one_thread, packed

#: The delivery references' episodes (manual, the oracle, Smoothed Sarsa on the delivery sweep's
#: scenarios), which the planner benches reuse rather than run again.
REFERENCES = ROWS / "delivery_references.checkpoint.jsonl.gz"

OFFICES = ("default", "twin_corridor")
SIZES = (2, 4, 6, 8, 10)
FILTERS = ("region", "bootstrap")
#: Particles per entity: the count training uses.
PARTICLES = 300
#: The headless physics step (errand_lab.episode's, decision 33).
PHYSICS_DT = lab.PHYSICS_DT
TIME_LIMIT_S = 3600.0


def settings() -> dict:
    """What every episode of the sweep depends on (a checkpoint's header carries it)."""
    return {"particles_per_entity": PARTICLES, "physics_dt_s": PHYSICS_DT,
            "time_limit_s": TIME_LIMIT_S}  # fmt: skip


# ---------------------------------------------------------------- arms
@dataclass(frozen=True)
class Arm:
    """A compared policy: its row name, its PolicySpec, the tracker's filter, the SHA-256 of
    its weights file (a learned arm's rows count only for the same file), and whether a
    planner's thinking is charged to the sim clock (False: the world waits while it thinks)."""

    name: str
    policy: PolicySpec
    filter: str = "region"
    weights_sha256: str = ""
    charge: bool = True


def file_sha256(path: str | Path) -> str:
    return hashlib.sha256(Path(path).read_bytes()).hexdigest()


#: The manual policy of thesis 7.5.2 on the region filter (the references' "manual") and on the
#: bootstrap filter (Fig. 7.5).
MANUAL = Arm("region", PolicySpec("manual"))
BOOTSTRAP = Arm("bootstrap", PolicySpec("manual"), "bootstrap")


def oracle(kind: str = "oracle") -> Arm:
    """The ground-truth oracle (or one of its halves, errand_lab.oracle.ORACLES)."""
    return Arm(kind, PolicySpec(kind))


def sarsa(weights: str | Path, name: str = "sarsa") -> Arm:
    """The learned policy of a weights file, greedy, in the settings it was trained in."""
    return Arm(name, PolicySpec("sarsa", weights=str(weights)),
               weights_sha256=file_sha256(weights))  # fmt: skip


def rollout(budget_s: float, name: str | None = None) -> Arm:
    """The rollout planner with ``budget_s`` wall seconds a decision (charged to the sim clock;
    at most 4096 draws a candidate, so that the time binds)."""
    from errand.policy.rollout import RolloutConfig

    cfg = RolloutConfig(planning_time_s=budget_s, num_samples=4096)
    return Arm(name or f"rollout@{budget_s:g}s", PolicySpec("rollout", rollout=cfg))


def pouct(budget_s: float, rollout: str = "manual", name: str | None = None) -> Arm:
    """POUCT with ``budget_s`` wall seconds a decision (charged to the sim clock)."""
    return Arm(
        name or f"pouct@{budget_s:g}s",
        PolicySpec("pouct", pouct=PouctConfig(planning_time_s=budget_s, rollout=rollout)),
    )


def guided(budget_s: float, weights: str | Path, top: int = 2, name: str | None = None) -> Arm:
    """The guided planner (POUCT, the learned Q of ``weights`` its root's prior) with
    ``budget_s`` wall seconds a decision (charged to the sim clock)."""
    from errand.policy.guided import GuidedConfig

    spec = PolicySpec("guided", weights=str(weights), guided=GuidedConfig(top=top),
                      pouct=PouctConfig(planning_time_s=budget_s))  # fmt: skip
    return Arm(name or f"guided@{budget_s:g}s", spec, weights_sha256=file_sha256(weights))


def rollout_samples(samples: int, name: str | None = None) -> Arm:
    """The rollout planner with ``samples`` draws a candidate, its thinking not charged (the
    world waits): a reproducible budget."""
    from errand.policy.rollout import RolloutConfig

    cfg = RolloutConfig(planning_time_s=0.0, num_samples=samples)
    return Arm(name or f"rollout#{samples}/free", PolicySpec("rollout", rollout=cfg),
               charge=False)  # fmt: skip


def pouct_sims(sims: int, rollout: str = "manual", name: str | None = None) -> Arm:
    """POUCT with ``sims`` simulations a decision, its thinking not charged (the world waits)."""
    cfg = PouctConfig(planning_time_s=0.0, num_sims=sims, rollout=rollout)
    return Arm(name or f"pouct#{sims}/free", PolicySpec("pouct", pouct=cfg), charge=False)


def ahead(arm: Arm, name: str | None = None) -> Arm:
    """``arm``'s planner thinking while the robot acts (errand.policy.ahead)."""
    from dataclasses import replace

    from errand.policy.ahead import AheadConfig

    return replace(arm, name=name or f"{arm.name}+ahead",
                   policy=replace(arm.policy, ahead=AheadConfig(enabled=True)))  # fmt: skip


#: The references' POUCT arms.
POUCT_ARMS = (pouct(0.1), pouct(1.0))
#: The manual arm and the oracle are rows of every references table; the row names reserved.
RESERVED = {"manual", "region", "bootstrap", "oracle", "sarsa", *(a.name for a in POUCT_ARMS)}


# ---------------------------------------------------------------- one episode
def episode_row(job) -> dict:
    """One episode of the sweep, ``(office, n, seed, arm)``, as a checkpoint row: its figures,
    its decision times and every pick-up or delivery attempt ([type, the entity was in the named
    region, walking out of it, succeeded, reason])."""
    office, n, seed, arm = job
    ep = lab.make_episode(office, seed=seed, n_tasks=n, physics_dt=PHYSICS_DT)
    out = lab.run_spec(
        ep, arm.policy, rng=np.random.default_rng([seed, n]),
        policy_rng=np.random.default_rng([seed, n, 5]), filter_type=arm.filter,
        particles=PARTICLES, time_limit_s=TIME_LIMIT_S, charge_thinking=arm.charge,
    )  # fmt: skip
    r = out.result
    return {
        "office": office,
        "n": n,
        "seed": seed,
        "filter": arm.name,
        **({"weights_sha256": arm.weights_sha256} if arm.weights_sha256 else {}),
        "finished": out.finished,
        "unfinished_tasks": out.unfinished_tasks,
        # censored at the time limit when a task was not finished (counted in "unfinished")
        "total_s": out.total_s,
        "sum_s": out.sum_s,
        "duration_s": float(r.duration_s),
        "decisions": len(r.decisions),
        "wall_s": out.wall_s,
        "path_m": round(r.path_m, 2),
        "decide_ms": [round(1000 * x, 2) for x in r.decide_s],
        "think_s": round(sum(d.think_s for d in r.decisions), 3),
        # decisions where a planner over a base policy took another action than the base's
        "departed": sum(
            1
            for d in r.decisions
            if d.contributions.get("base", d.chosen_index) not in (-1, d.chosen_index)
        ),
        **(
            {
                # the robot's sim s standing from each command's end to the next command, ms
                "idle_ms": [round(1000 * x, 1) for x in r.idle_s[1:]],
                # decisions after a command: planned ahead and standing, searched again
                "ahead": [
                    sum(d.contributions.get("ahead") == k for d in r.decisions) for k in (1, 0)
                ],
            }
            if arm.policy.ahead.enabled
            else {}
        ),  # fmt: skip
        "attempts": [
            [
                a.type,
                a.region == a.true_region,
                a.in_transit,
                a.succeeded,
                a.reason if not a.succeeded else "",
            ]
            for a in r.attempts
        ],  # fmt: skip
    }


def key(row_or_job) -> tuple:
    """(office, n, seed, arm name) of a row or a job."""
    if isinstance(row_or_job, dict):
        r = row_or_job
        return (r["office"], int(r["n"]), int(r["seed"]), r["filter"])
    office, n, seed, arm = row_or_job
    return (office, int(n), int(seed), arm.name if isinstance(arm, Arm) else arm)


def quiet_worker() -> None:
    """A worker's start: Ctrl-C is the main process's (it stops the pool and says how to
    resume), and one BLAS thread."""
    import signal

    signal.signal(signal.SIGINT, signal.SIG_IGN)
    one_thread()


# ---------------------------------------------------------------- checkpoints
def read_rows(path: Path, config: dict, what: str = "") -> list[dict]:
    """The rows of a checkpoint (plain or ``.gz``); exits naming the file when its header
    disagrees with ``config`` on any of config's keys (its episodes were run otherwise). A line
    an interrupted write left unreadable is skipped with a message."""
    path = Path(path)
    opener = gzip.open if path.suffix == ".gz" else open
    rows = []
    with opener(path, "rt") as f:
        first = json.loads(f.readline() or "{}").get("config", {})
        theirs = {k: first.get(k) for k in config}
        if theirs != config:
            sys.exit(f"{path}: written with {theirs}, not {config}{f' ({what})' if what else ''}; "
                     "run without --resume to start over")  # fmt: skip
        for i, line in enumerate(f, start=2):
            try:
                rows.append(json.loads(line))
            except json.JSONDecodeError:
                print(f"{path}:{i}: unreadable line skipped (an interrupted write)")
    return rows


def start(path: Path, config: dict, resume: bool) -> list[dict]:
    """A run's checkpoint at ``path``: with ``resume``, its rows (unpacked first from the
    committed copy beside it when there is no live file); else a new file of ``config``."""
    path = Path(path)
    if resume and not path.exists() and packed(path).exists():
        path.write_bytes(gzip.decompress(packed(path).read_bytes()))
        print(f"going on from {packed(path)} (unpacked to {path})")
    if resume and path.exists():
        return read_rows(path, config)
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(json.dumps({"config": config}) + "\n")
    return []


def append(f, row: dict) -> None:
    f.write(json.dumps(row) + "\n")
    f.flush()
    os.fsync(f.fileno())


def references(path: Path, weights: str | Path, sizes, seeds: int) -> dict:
    """The manual policy's, the oracle's and the Smoothed Sarsa rows of ``weights`` (its file's
    SHA-256) in the references checkpoint at ``path``, by key; exits naming the file when a cell
    of ``OFFICES`` x ``sizes`` x ``range(seeds)`` lacks its manual or oracle episode."""
    sha = file_sha256(weights)
    by = {key(r): r for r in read_rows(Path(path), settings())
          if r["filter"] in ("region", "oracle")
          or (r["filter"] == "sarsa" and r.get("weights_sha256") == sha)}  # fmt: skip
    missing = [(o, n, s) for o in OFFICES for n in sizes for s in range(seeds)
               if not all((o, n, s, x) in by for x in ("region", "oracle"))]  # fmt: skip
    if missing:
        sys.exit(f"{path}: no manual / oracle rows for {len(missing)} episodes "
                 f"(e.g. {missing[0]}): run bench/delivery.py --oracle first")  # fmt: skip
    return by


def run_left(args, jobs: list, path: Path, done: dict) -> None:
    """The ``jobs`` not yet ``done`` (by key), on the fan-out ``args`` asks for
    (errand_lab.fanout), into the checkpoint at ``path``, after a line saying how many."""
    from .. import fanout

    todo = [j for j in jobs if key(j) not in done]
    print(f"{len(jobs)} episodes, {len(jobs) - len(todo)} done, {len(todo)} to run; "
          f"checkpoint {path}", flush=True)  # fmt: skip
    with fanout.from_args(args, quiet_worker) as fan:
        run(fan, todo, path, done)


def run(fan, todo: list, path: Path, done: dict) -> None:
    """The episodes ``todo`` on ``fan``, each row appended to the checkpoint at ``path`` and
    put in ``done`` (by key) as it finishes, with a progress line every 50; Ctrl-C ends the
    command saying where the episodes so far are and how to go on."""
    t0 = time.perf_counter()
    try:
        with Path(path).open("a") as f:
            for i, row in enumerate(fan.as_done(episode_row, todo), 1):
                append(f, row)
                done[key(row)] = row
                if i % 50 == 0 or i == len(todo):
                    el = time.perf_counter() - t0
                    print(f"  {i}/{len(todo)} episodes in {el:.0f} s ({i / el:.2f}/s)", flush=True)
    except KeyboardInterrupt:
        sys.exit(f"interrupted: the episodes so far are in {path}; go on with --resume")


# ---------------------------------------------------------------- the tracking benches' robot
def patrol_driver(rng: np.random.Generator, names):
    """``on_idle`` for errand.headless.run_tracking: a MOVE_TO a random region (of ``names``)
    for 40 s whenever the robot is idle, so that it sees every room in turn."""
    from office_sim.commands import MOVE_TO, Command

    count = [0]

    def drive(world) -> None:
        count[0] += 1
        world.command(
            Command(MOVE_TO, count[0], region=names[rng.integers(len(names))], duration_s=40.0)
        )

    return drive
