"""The planner's model against the simulator: what POUCT's model (errand.policy.pouct) predicts
for each action a policy chose, beside what the simulator then did.

Every decision of the manual policy and of POUCT (``--sims`` simulations a decision, its thinking
not charged: the world waits) on the delivery sweep's scenarios (errand_lab.bench.sweep: both
offices, n = 2, 4, 6, 8, ``--seeds`` seeds) is recorded with the state it was made in, and every
command with where the entities really were when it started and when it ended, and what the
robot detected meanwhile. For the chosen action, the model (the default ``PouctConfig``, or one
of ``--set FIELD=VALUE``) predicts:

- **duration**: its drive (the office's path distance over ``speed_mps``) plus ``step_s``, and
  for a pick-up or delivery a look (``turn_s``) and ``handle_s`` (two looks when it fails),
  weighted by the predicted success; observed: the sim seconds to the command's ending event
  (moves that timed out, and refused commands, are counted apart: they measure the manual
  policy's move length and the robot's refusal, not the model);
- **success** of a pick-up or a delivery: the chance the act finds its entity, sum over regions q
  of the belief's P(entity in q) times the model's ``p_find`` (1 for q = r, else what the robot
  sees of q from r or on its way there); observed: PICKED_UP / DELIVERED;
- **sight** of a move: the chance that the arrival shows a needed entity in the region reached,
  1 - prod over needed entities (1 - ``move_sees`` P(e in r)); observed: one was detected during
  the command and really was in r when it ended.

Reported per office, policy and action type: the mean predicted and observed with 95 % intervals
(their ratio for durations), and calibration curves: the decisions binned by the prediction, the
observed mean and interval in each bin. The committed settings (FULL) write
bench/results/calibration.json and .png, the decisions packed in
bench/rows/calibration.rows.jsonl.gz; others write under runs/bench/.

    python bench/calibration.py [--seeds 10] [--sims 200] [--set turn_s=6.0 ...] [--workers 2]
"""

from __future__ import annotations

import gzip
import json
import sys
import time
from dataclasses import fields

import numpy as np

from errand.headless import run_delivery
from errand.policy.pouct import MacroAction, Model, PouctConfig, PouctPolicy, State
from errand.policy.spec import PolicySpec, make_policy
from errand.tracking import FilterConfig
from errand_lab import episode as lab
from errand_lab import fanout
from errand_lab.bench import sweep
from errand_lab.bench.results import (
    header,
    one_thread,
    packed,
    parser,
    results_path,
    rows_path,
    write,
)
from errand_lab.stats import mean_ci95, wilson95
from errand_spec.codes import DELIVER, DELIVERED, DONE, FAILED, MOVE_TO, PICK_UP, PICKED_UP
from errand_spec.codes import TIMED_OUT

SIZES = (2, 4, 6, 8)
FULL = {"seeds": 10, "sims": 200}
ENDINGS = (DONE, FAILED, TIMED_OUT, PICKED_UP, DELIVERED)
KIND_NAMES = {MOVE_TO: "move", PICK_UP: "pick_up", DELIVER: "deliver"}
PROB_BINS = np.linspace(0.0, 1.0, 6)


class Recording:
    """A policy that keeps (state, decision) of every decision it makes."""

    def __init__(self, inner):
        self.inner, self.made = inner, []

    def __getattr__(self, name):
        return getattr(self.inner, name)

    def decide(self, state, reward=0.0, elapsed_s=0.0):
        d = self.inner.decide(state, reward, elapsed_s)
        if d is not None:
            self.made.append((state, d))
        return d


class Watched:
    """The simulator, with each command's start and end noted: its sim time and where every
    entity really was (ground truth, for this evaluation only)."""

    def __init__(self, world):
        self._world, self.commands = world, {}

    def __getattr__(self, name):
        return getattr(self._world, name)

    def _truth(self) -> dict:
        return {e.id: e.region for e in self._world.ground_truth()}

    def command(self, cmd):
        self.commands[cmd.command_id] = {"t0": self._world.t, "start": self._truth()}
        return self._note(self._world.command(cmd))

    def step(self, *args, **kw):
        return self._note(self._world.step(*args, **kw))

    def _note(self, events):
        for ev in events:
            c = self.commands.get(ev.command_id)
            if c is not None and "end" not in c and ev.type in ENDINGS:
                c.update(end=ev.type, t1=ev.t, elapsed_s=ev.elapsed_s, refused=ev.refused,
                         truth_end=self._truth())  # fmt: skip
        return events


def needed(state) -> list[str]:
    """The entities the open tasks need next: a held task's person, else every object not held
    and every person."""
    out = []
    for t in state.tasks:
        out += [t.person_id] if t.object_id in state.held else [t.object_id, t.person_id]
    return [e for e in dict.fromkeys(out) if e in state.beliefs]


def predict(planner: PouctPolicy, state, action) -> dict:
    """The model's duration, success and sight of ``action`` in ``state``."""
    problem = planner.problem(state)
    c = planner.config
    r = list(state.region_names).index(action.region)
    task = next((i for i, t in enumerate(problem.tasks) if t.id == action.task_id), -1)
    model = Model(problem, c, np.random.default_rng(0))
    here = State(-1, -1, (), frozenset())
    macro = MacroAction(action.type, r, task, action)
    d_ok, d_fail = model.duration(here, macro, True), model.duration(here, macro, False)
    drive = {"drive_s": float(problem.drive0[r])}
    if action.type == MOVE_TO:
        ps = [float(state.beliefs[e][r]) for e in needed(state)]
        miss = np.prod([1.0 - c.move_sees * p for p in ps])
        return {"duration_s": d_ok, "sight": float(1.0 - miss), "p_needed": ps, **drive}
    who = action.object_id if action.type == PICK_UP else action.person_id
    belief = np.asarray(state.beliefs[who], dtype=float) if who in state.beliefs else np.zeros(1)
    p = float(sum(b * problem.p_find(-1, r, q) for q, b in enumerate(belief)))
    return {"duration_s": p * d_ok + (1.0 - p) * d_fail, "success": p,
            "p_there": float(belief[r]) if belief.size > r else 0.0, **drive}  # fmt: skip


def episode_records(job) -> list[dict]:
    """One episode's records: a dict per decision, predicted beside observed."""
    office, n, seed, which, sims, model_cfg = job
    ep = lab.make_episode(office, seed=seed, n_tasks=n, physics_dt=sweep.PHYSICS_DT)
    spec = PolicySpec("manual")
    if which == "pouct":
        spec = PolicySpec("pouct", pouct=PouctConfig(num_sims=sims, planning_time_s=0.0))
    policy = Recording(make_policy(spec, ep.context, rng=np.random.default_rng([seed, n, 5])))
    world = Watched(ep.world)
    result = run_delivery(world, ep.tasks, policy, rng=np.random.default_rng([seed, n]),
                          config=FilterConfig(sweep.PARTICLES), time_limit_s=sweep.TIME_LIMIT_S,
                          charge_thinking=False)  # fmt: skip
    planner = PouctPolicy(ep.geometry, ep.context.people, PouctConfig(**model_cfg))

    def detected(t0: float, t1: float) -> set:
        return {e for t, ids in result.sightings if t0 <= t <= t1 for e in ids}

    rows = []
    for state, d in policy.made:
        a = d.chosen
        c = world.commands.get(a.command_id, {})
        if "end" not in c:  # the episode ended first
            continue
        row = {"office": office, "n": n, "seed": seed, "policy": which,
               "kind": KIND_NAMES[a.type], "end": int(c["end"]), "refused": bool(c["refused"]),
               "observed_s": float(c["elapsed_s"]), **predict(planner, state, a)}  # fmt: skip
        if a.type == MOVE_TO:
            r = a.region
            seen = detected(c["t0"], c["t1"] + 0.5)
            row["seen"] = any(e in seen and c["truth_end"].get(e) == r for e in needed(state))
        else:
            row["succeeded"] = c["end"] in (PICKED_UP, DELIVERED)
        rows.append(row)
    return rows


def summarise(rows: list[dict], offices) -> dict:
    out = {}
    for office in offices:
        for which in ("manual", "pouct"):
            mine = [r for r in rows if r["office"] == office and r["policy"] == which]
            cell = {"decisions": len(mine)}
            for kind in KIND_NAMES.values():
                rs = [r for r in mine if r["kind"] == kind]
                timed = [r for r in rs if r["end"] == TIMED_OUT]
                ok = [r for r in rs if r["end"] != TIMED_OUT and not r["refused"]]
                e = {
                    "decisions": len(rs),
                    "timed_out": len(timed),
                    "refused": sum(r["refused"] for r in rs),
                    "predicted_s": mean_ci95([r["duration_s"] for r in ok]),
                    "observed_s": mean_ci95([r["observed_s"] for r in ok]),
                    "observed_over_predicted": (
                        float(
                            np.mean([r["observed_s"] for r in ok])
                            / np.mean([r["duration_s"] for r in ok])
                        )
                        if ok
                        else None
                    ),  # fmt: skip
                    "duration_bins": duration_bins(ok),
                }
                key, obs = ("sight", "seen") if kind == "move" else ("success", "succeeded")
                probs = [r for r in rs if not r["refused"] and key in r]
                e[key] = {
                    "predicted": mean_ci95([r[key] for r in probs]),
                    "observed": proportion([r[obs] for r in probs]),
                    "bins": probability_bins(probs, key, obs),
                }
                cell[kind] = e
            out[f"{office}/{which}"] = cell
    return out


def proportion(values) -> dict:
    k, n = int(sum(values)), len(values)
    return {"mean": k / n if n else None, "n": n, "ci95": wilson95(k, n)}


def probability_bins(rows, key, obs) -> list[dict]:
    out = []
    for lo, hi in zip(PROB_BINS[:-1], PROB_BINS[1:]):
        rs = [r for r in rows if lo <= r[key] < hi or (hi == 1.0 and r[key] == 1.0)]
        if rs:
            out.append({"lo": float(lo), "hi": float(hi),
                        "predicted": float(np.mean([r[key] for r in rs])),
                        "observed": proportion([r[obs] for r in rs])})  # fmt: skip
    return out


def duration_bins(rows, k: int = 5) -> list[dict]:
    if len(rows) < k:
        return []
    pred = np.array([r["duration_s"] for r in rows])
    edges = np.quantile(pred, np.linspace(0, 1, k + 1))
    out = []
    for i, (lo, hi) in enumerate(zip(edges[:-1], edges[1:])):
        rs = [r for r, p in zip(rows, pred) if lo <= p < hi or (i == k - 1 and p == hi)]
        if rs:
            out.append({"lo": float(lo), "hi": float(hi),
                        "predicted_s": float(np.mean([r["duration_s"] for r in rs])),
                        "observed_s": mean_ci95([r["observed_s"] for r in rs])})  # fmt: skip
    return out


def plot(out, plt):
    cells = out["cells"]
    fig, axes = plt.subplots(2, 3, figsize=(15, 8.5))
    for row, office in enumerate(out["config"]["offices"]):
        ax_d, ax_s, ax_m = axes[row]
        for i, which in enumerate(("manual", "pouct")):
            cell = cells[f"{office}/{which}"]
            for j, kind in enumerate(KIND_NAMES.values()):
                b = cell[kind]["duration_bins"]
                if b:
                    ax_d.errorbar([x["predicted_s"] for x in b],
                                  [x["observed_s"]["mean"] for x in b], marker="os^"[j],
                                  ls="-" if which == "pouct" else ":", color=f"C{j}", ms=4,
                                  label=f"{which} {kind}")  # fmt: skip
            for j, kind in enumerate(("pick_up", "deliver")):
                b = cell[kind]["success"]["bins"]
                ax_s.plot([x["predicted"] for x in b], [x["observed"]["mean"] for x in b],
                          marker="os"[j], ls="-" if which == "pouct" else ":", color=f"C{j}",
                          label=f"{which} {kind}")  # fmt: skip
            b = cell["move"]["sight"]["bins"]
            ax_m.plot([x["predicted"] for x in b], [x["observed"]["mean"] for x in b],
                      marker="o", ls="-" if which == "pouct" else ":", color=f"C{i}",
                      label=which)  # fmt: skip
        top = max(ax_d.get_xlim()[1], ax_d.get_ylim()[1])
        ax_d.plot([0, top], [0, top], color="gray", lw=0.8)
        ax_d.set(title=f"{office}: duration", xlabel="predicted, s", ylabel="observed, s")
        for ax, what in ((ax_s, "success of an act"), (ax_m, "a move shows a needed entity")):
            ax.plot([0, 1], [0, 1], color="gray", lw=0.8)
            ax.set(title=f"{office}: {what}", xlabel="predicted probability",
                   ylabel="observed rate", xlim=(0, 1), ylim=(0, 1.02))  # fmt: skip
        for ax in axes[row]:
            ax.legend(fontsize=7)
    return fig


def main() -> None:
    one_thread()
    ap = parser(__doc__, quick=False)
    ap.add_argument("--seeds", type=int, default=FULL["seeds"], help="seeds per office and size")
    ap.add_argument("--seed-base", type=int, default=0,
                    help="the first seed (the model's terms are fitted on seeds 100-109, "
                         "reported on 0-9)")  # fmt: skip
    ap.add_argument("--sims", type=int, default=FULL["sims"], help="POUCT's simulations")
    ap.add_argument("--set", action="append", default=[], metavar="FIELD=VALUE",
                    help="a PouctConfig field of the model under test (repeatable)")  # fmt: skip
    fanout.add_arguments(ap)
    a = ap.parse_args()
    known = {f.name: f.type for f in fields(PouctConfig)}
    model_cfg = {}
    for s in a.set:
        name, _, value = s.partition("=")
        if name not in known or name == "rollout":
            ap.error(f"--set {s}: not a numeric PouctConfig field ({', '.join(known)})")
        model_cfg[name] = float(value)
    PouctConfig(**model_cfg)  # its checks
    short = [k + str(getattr(a, k)) for k in FULL if getattr(a, k) != FULL[k]]
    short += [f"from{a.seed_base}"] if a.seed_base else []
    short += [s.replace("=", "") for s in a.set]
    out_path = results_path("calibration", a.out, short)
    seeds = range(a.seed_base, a.seed_base + a.seeds)
    jobs = [(o, n, s, w, a.sims, model_cfg) for s in seeds for n in sorted(SIZES)[::-1]
            for o in sweep.OFFICES for w in ("manual", "pouct")]  # fmt: skip
    t0 = time.perf_counter()
    with fanout.from_args(a, sweep.quiet_worker) as fan:
        rows = [r for rs in fan.as_done(episode_records, jobs) for r in rs]
    result = {
        **header("calibration"),
        "command": "python bench/calibration.py " + " ".join(sys.argv[1:]),
        "config": {
            "offices": list(sweep.OFFICES),
            "sizes": list(SIZES),
            "seeds": a.seeds,
            "pouct_sims": a.sims,
            "model": {**PouctConfig(**model_cfg).__dict__},
            **sweep.settings(),
        },  # fmt: skip
        "wall_s_this_run": time.perf_counter() - t0,
        "decisions": len(rows),
        "cells": summarise(rows, sweep.OFFICES),
    }
    write(result, out_path, plot)
    rows_file = packed(rows_path(out_path, "rows"))
    rows_file.write_bytes(gzip.compress("".join(json.dumps(r) + "\n" for r in rows).encode(),
                                        mtime=0))  # fmt: skip
    print(f"its decisions: {rows_file}")


if __name__ == "__main__":
    main()
