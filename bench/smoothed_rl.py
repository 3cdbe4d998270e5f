"""Smoothed reinforcement learning on the thesis' benchmark problems (ch. 5 and 6), and k- against
mu-smoothing on the robot's delivery task. Every run is seeded; the parts' rows are checkpointed
(``smoothed_rl.rows.jsonl`` beside the JSON; a rerun goes on from them) and run on two cores.

**fig_6_1 / fig_6_3 / fig_6_4: distance to Q* over time** (``errand.smoothed_rl.learners``): the
confounded two-state problem (switch 0.1, gamma 0.9; 20000 steps, epsilon-greedy 0.1, step size
0.2 * 2000 / (2000 + t)) and random 25-state AMDPs (4 actions, gamma 0.9, a new AMDP per seed;
40000 steps, uniformly random behaviour, step size 0.2 * 20000 / (20000 + t)), theta in {1.0,
0.99, 0.95, 0.9, 0.8, 0.0}; max |Q - Q*| and mean |Q - Q*| (Q* of the underlying MDP) every 500
steps of one unending episode, the Bayes filter on the true model: Q-learning on the filtered
most likely state (Algorithm 2, ``mls``; Fig. 6.1), Smoothed Q-learning with k = 1, 2, 4
(Algorithm 3; Fig. 6.3) and mu-smoothed Q-learning with mu = 0.5, 0.9 (Algorithm 4; Fig. 6.4),
same seeds.

**tables_6_1_6_2: observation models** (Fig. 6.5): the 5 x 5 gridworld (slip 0.1, gamma 0.95, goal
in the north-east corner) whose sensor is right with probability theta = 0.8 (the thesis', section
6.4; and 0.7, ours, under ``by_theta``) and otherwise reads the cell one step N, E, W or S. A
learner trained under each model (``train_episodes`` episodes, epsilon 0.2) is tested greedily
under each of the four (``test_episodes`` episodes from random starts, at most 100 steps, the
same draws under each: common random numbers): mean discounted return. Belief-space
Q-learning (Q linear in the Bayes filter's belief, the filter on the training model; Table 6.1)
and AMDP Q-learning (Q-learning on the observation taken for the state, no model; Table 6.2).
Spread: per training model, the largest minus the smallest value over the test models, averaged
over training models. Target: the AMDP table's spread smaller than the belief-space one's.

**theorem_5_2: the AMDP value bound**: 100 random 25-state AMDPs per theta (rewards uniform in
[0, 1], gamma 0.9): the exact loss of the MDP's optimal policy run on observations, max_s V* -
V^pi, against (1 - theta) R_max / (1 - gamma - gamma theta + gamma^2 theta).

**delayed_mountain_car** (Fig. 6.7, ``errand.smoothed_rl.mountain_car``): delays 0, 2, 4, 6, 8,
10, 15, 20 steps; Sarsa(0) and Sarsa(0.9) on the delayed observation, MBS, mu-smoothed Sarsa (mu
0.5, 0.9); mean steps per episode over ``episodes`` episodes (cut at 5000 steps), per seed, same
seeds (``METHOD_last20``: over the last 20 episodes, the learned policy rather than learning).
Target: mu-smoothed Sarsa ahead of Sarsa(0) and Sarsa(0.9) at every delay, within 10 % of MBS.

**dmc_thesis**: the same as section 6.4 ran it (DMC_THESIS): one 10 x 10 tiling, 10 runs x 200
episodes, Sarsa(0), Sarsa(0.9), MBS and Algorithm 4 as written (``alg4_05``, ``alg4_09``:
``TracesSarsa``, greedy like the others; ``alg4_05_eps``, ``alg4_09_eps``: epsilon-greedy 0.05,
the text's "e.g. epsilon-greedy"), delays 0, 4, 10, 20.

**dmc_lambda**: on our tiles and settings, mu-smoothing with an eligibility trace (lambda 0.9) for
the first backups (``mu05_lam``, ``mu09_lam``), and with the corrections at 0.3 of their step
(``mu09_lam_c03``), beside Sarsa(0), Sarsa(0.9), MBS and mu-smoothing without (DMC_LAMBDA).

**delivery**: ``./errand train policy`` with ``--smoothing k --k 2`` and ``--smoothing mu --mu
0.9``, same seeds and budget (200 episodes, sizes 1-6, the default office, one core each,
evaluation every 40 episodes on 12 fixed scenarios, n = 2, 4, 6): the training curves and the
final evaluation's completion time per n, paired by scenario.

    python bench/smoothed_rl.py [--quick] [--parts curves,tables,theorem,dmc,dmc_thesis,dmc_lambda,
        delivery] [--out F]

A full run writes bench/results/smoothed_rl.json and .png; one with ``--parts`` updates those
parts there and keeps the others (that is how the full figures are assembled). A ``--quick`` run
writes runs/bench/smoothed_rl-quick.json, its rows beside it (errand_lab.bench.results' rule).
"""

from __future__ import annotations

import json
import sys
import time
from pathlib import Path

import numpy as np
from errand_lab import fanout
from errand_lab.bench import results
from errand_lab.bench.results import (
    ROOT,
    header,
    one_thread,
    parser,
    previous,
    results_path,
    run_parts,
    stored_rows,
    train_delivery_policy,
)
from errand_lab.stats import mean_ci95

THETAS = (1.0, 0.99, 0.95, 0.9, 0.8, 0.0)
CURVE_METHODS = {
    "mls": {"k": 0},
    "k1": {"k": 1},
    "k2": {"k": 2},
    "k4": {"k": 4},
    "mu05": {"smoothing": "mu", "mu": 0.5},
    "mu09": {"smoothing": "mu", "mu": 0.9},
    "alg4_05": {"traces_mu": 0.5},  # Algorithm 4 as written (TracesQ); mu05/mu09: ours
    "alg4_09": {"traces_mu": 0.9},
}
FIGS = {"fig_6_1": ("mls",), "fig_6_3": ("mls", "k1", "k2", "k4"),
        "fig_6_4": ("mls", "mu05", "mu09", "alg4_05", "alg4_09")}  # fmt: skip


def fig_of(method: str) -> str:
    return "fig_6_4" if method.startswith(("mu", "alg4")) else "fig_6_3"


# Behaviour and step size: epsilon-greedy 0.1 on the two-state problem; on the random AMDPs,
# where an epsilon-greedy walk leaves some states unvisited for tens of thousands of steps, the
# uniformly random behaviour (Q-learning is off-policy: the estimate is still of Q*).
CURVE_PROBLEMS = {"confounded": {"epsilon": 0.1, "alpha_tau": 2000.0},
                  "random_amdp": {"epsilon": 1.0, "alpha_tau": 20000.0}}  # fmt: skip
DMC_METHODS = ("sarsa0", "sarsa09", "mbs", "mu05", "mu09")
# As the thesis ran it (section 6.4): a 10 x 10 grid, 10 runs x 200 episodes, and Algorithm 4 as
# written beside ours (decision 70).
# Its delays are ours (the text does not give them), four of them, and its methods the thesis'
# (ours, mu05 and mu09, run on our tiles): an episode on the coarse grid is several times as long.
ALL_DMC = ("sarsa0", "sarsa09", "mbs", "mu05", "mu09", "alg4_05", "alg4_09", "alg4_05_eps",
           "alg4_09_eps", "mu05_lam", "mu09_lam", "mu09_lam_c03")  # fmt: skip
# Eligibility traces with variability traces, on our tiles, beside Sarsa(0.9) and ours.
DMC_LAMBDA = {"methods": ("sarsa0", "sarsa09", "mbs", "mu05", "mu09", "mu05_lam", "mu09_lam",
                          "mu09_lam_c03")}  # fmt: skip
DMC_THESIS = {"tilings": 1, "tiles": 10, "seeds": 10, "episodes": 200, "delays": [0, 4, 10, 20],
              "methods": ("sarsa0", "sarsa09", "mbs", "alg4_05", "alg4_09", "alg4_05_eps",
                          "alg4_09_eps")}  # fmt: skip
SETTINGS = {
    "full": {"curve_seeds": {"confounded": 10, "random_amdp": 5},
             "curve_steps": {"confounded": 20000, "random_amdp": 40000},
             "every": 500, "table_seeds": 40, "train_episodes": 500, "test_episodes": 200,
             "table_thetas": [0.8, 0.7], "table_reaches": [1, 2], "amdps": 100,
             "dmc_delays": [0, 2, 4, 6, 8, 10, 15, 20],
             "dmc_seeds": 8, "dmc_episodes": 100, "delivery_episodes": 200,
             "delivery_eval_every": 40, "delivery_eval_seeds": 4, "delivery_seeds": [0, 1]},
    "quick": {"curve_seeds": {"confounded": 2, "random_amdp": 1},
              "curve_steps": {"confounded": 3000, "random_amdp": 3000},
              "every": 500, "table_seeds": 2, "train_episodes": 100, "test_episodes": 30,
              "table_thetas": [0.8, 0.7], "table_reaches": [1, 2], "amdps": 10,
              "dmc_delays": [0, 4], "dmc_seeds": 2,
              "dmc_episodes": 15, "dmc_thesis": {"seeds": 2, "episodes": 15},
              "delivery_episodes": 4, "delivery_eval_every": 2,
              "delivery_eval_seeds": 1, "delivery_seeds": [0]},
}  # fmt: skip


# -- the jobs (one seeded run each; top level for the process pool)
def job_curve(p: dict) -> dict:
    from errand.smoothed_rl.learners import SmoothedQ, TabularConfig, run_continuing
    from errand.smoothed_rl.problems import confounded, random_amdp

    rng = np.random.default_rng([p["seed"], int(p["theta"] * 1000)])
    if p["problem"] == "confounded":
        pomdp = confounded(p["theta"])
    else:
        pomdp = random_amdp(25, p["theta"], np.random.default_rng(1000 + p["seed"]))
    how = CURVE_PROBLEMS[p["problem"]]
    method = CURVE_METHODS[p["method"]]
    if "traces_mu" in method:
        from errand.smoothed_rl.learners import TracesQ

        agent = TracesQ(pomdp, method["traces_mu"], rng.spawn(1)[0], epsilon=how["epsilon"],
                        alpha_tau=how["alpha_tau"])  # fmt: skip
    else:
        cfg = TabularConfig(epsilon=how["epsilon"], alpha_tau=how["alpha_tau"], **method)
        agent = SmoothedQ(pomdp, cfg, rng.spawn(1)[0])
    d = run_continuing(pomdp, agent, p["steps"], rng, p["every"], pomdp.q_star())
    return {"distance": d["max"], "mean_distance": d["mean"]}


def job_table(p: dict) -> dict:
    from errand.smoothed_rl.learners import (
        ObservationTracker,
        SmoothedQ,
        TabularConfig,
        run_episode,
    )
    from errand.smoothed_rl.pomdp import BeliefTracker
    from errand.smoothed_rl.problems import BIASES, biased_gridworld, gridworld_goal

    theta, reach = p["theta"], p.get("reach", 1)
    train = biased_gridworld(theta, p["train"], reach=reach)
    goal = gridworld_goal(train)
    rng = np.random.default_rng([p["seed"], BIASES.index(p["train"])])
    if p["learner"] == "belief":
        tracker = BeliefTracker(train, window=2)
        cfg = TabularConfig(state_mode="linear", epsilon=0.2, alpha_tau=20000.0)
    else:
        tracker = ObservationTracker(train.n_states, window=2)
        cfg = TabularConfig(epsilon=0.2, alpha_tau=20000.0)
    agent = SmoothedQ(train, cfg, rng.spawn(1)[0], tracker=tracker)
    for _ in range(p["train_episodes"]):
        run_episode(train, agent, rng, goal, max_steps=100)
    agent.learning = False
    values = {}
    for test in BIASES:  # the world's sensor changes; the agent's filter keeps its model
        env = biased_gridworld(theta, test, reach=reach)
        # common random numbers: every test model's episodes from the same draws (starts, slips,
        # the sensor's right-or-wrong, the agent's ties), so that a spread over test models is
        # the models' and less the evaluation's noise
        if p.get("crn"):
            trng = np.random.default_rng([p["seed"], 99])
            agent.rng = np.random.default_rng([p["seed"], 99, 1])
        else:
            trng = np.random.default_rng([p["seed"], 99, BIASES.index(test)])
        values[test] = float(np.mean([run_episode(env, agent, trng, goal, max_steps=100)
                                      for _ in range(p["test_episodes"])]))  # fmt: skip
    return {"values": values}


def job_dmc(p: dict) -> dict:
    from errand.smoothed_rl.mountain_car import (
        MBS,
        DelayedSarsa,
        MuSmoothedSarsa,
        TileCoder,
        TracesSarsa,
        run_episode,
    )

    rng = np.random.default_rng([p["seed"], p["delay"]])
    arng = np.random.default_rng([p["seed"], p["delay"], 1])
    d, m = p["delay"], p["method"]
    c = TileCoder(p.get("tilings", 8), p.get("tiles", 8))
    agent = {
        "sarsa0": lambda: DelayedSarsa(0.0, arng, coder=c),
        "sarsa09": lambda: DelayedSarsa(0.9, arng, coder=c),
        "mbs": lambda: MBS(d, arng, coder=c),
        "mu05": lambda: MuSmoothedSarsa(d, 0.5, arng, coder=c),
        "mu09": lambda: MuSmoothedSarsa(d, 0.9, arng, coder=c),
        "alg4_05": lambda: TracesSarsa(d, 0.5, arng, coder=c),
        "alg4_09": lambda: TracesSarsa(d, 0.9, arng, coder=c),
        # with the "e.g. epsilon-greedy" of Algorithm 4's text: greedy, it can settle in a
        # fixed point of its pending backups (docs/smoothed_rl.md)
        "alg4_05_eps": lambda: TracesSarsa(d, 0.5, arng, coder=c, epsilon=0.05),
        "alg4_09_eps": lambda: TracesSarsa(d, 0.9, arng, coder=c, epsilon=0.05),
        # mu-smoothing with an eligibility trace (lambda 0.9) for the first backups, and the
        # corrections at 0.3 of their step (for the long delays)
        "mu05_lam": lambda: MuSmoothedSarsa(d, 0.5, arng, coder=c, lam=0.9),
        "mu09_lam": lambda: MuSmoothedSarsa(d, 0.9, arng, coder=c, lam=0.9),
        "mu09_lam_c03": lambda: MuSmoothedSarsa(
            d, 0.9, arng, coder=c, lam=0.9, correction_step=0.3
        ),  # fmt: skip
    }[m]()
    steps = [run_episode(agent, d, rng) for _ in range(p["episodes"])]
    return {"steps": steps, "mean_steps": float(np.mean(steps))}


JOBS = {"curve": job_curve, "table": job_table, "dmc": job_dmc}


def _run(item):
    key, kind, p = item
    t0 = time.perf_counter()
    row = JOBS[kind](p)
    return key, {**p, "kind": kind, **row, "wall_s": time.perf_counter() - t0}


def run_jobs(jobs: list, rows_file: Path, workers) -> dict:
    """{key: row} for every (key, kind, params) job, those in ``rows_file`` (and in its packed
    copy ``rows_file``.gz, committed so that a long part resumes on a fresh clone) read back, the
    rest run (``workers``: the parsed command line's --workers and --ray) and appended as they
    finish."""
    done = {r["key"]: r for r in stored_rows(rows_file)}
    todo = [j for j in jobs if j[0] not in done]
    if todo:
        print(f"{len(todo)} runs to go ({len(jobs) - len(todo)} checkpointed)", flush=True)
        with fanout.from_args(workers, one_thread) as fan, rows_file.open("a") as f:
            for i, (key, row) in enumerate(fan.as_done(_run, todo), 1):
                row["key"] = key
                f.write(json.dumps(row) + "\n")
                f.flush()
                done[key] = row
                if i % 20 == 0 or i == len(todo):
                    print(f"  {i}/{len(todo)}", flush=True)
    return {j[0]: done[j[0]] for j in jobs}


# -- the parts
def curves(cfg: dict, rows_file: Path, workers) -> dict:
    jobs = []
    for problem, n_seeds in cfg["curve_seeds"].items():
        for theta in THETAS:
            for method in CURVE_METHODS:
                for seed in range(n_seeds):
                    n = cfg["curve_steps"][problem]
                    p = {"problem": problem, "theta": theta, "method": method, "seed": seed,
                         "steps": n, "every": cfg["every"]}  # fmt: skip
                    jobs.append((f"curve/{problem}/{theta}/{method}/{seed}/{n}", "curve", p))
    rows = run_jobs(jobs, rows_file, workers)
    steps = {pr: list(range(cfg["every"], n + 1, cfg["every"]))
             for pr, n in cfg["curve_steps"].items()}  # fmt: skip
    summary: dict = {}
    for problem in cfg["curve_seeds"]:
        for theta in THETAS:
            for method in CURVE_METHODS:
                sel = [r for r in rows.values() if r["problem"] == problem
                       and r["theta"] == theta and r["method"] == method]  # fmt: skip
                d = np.array([r["distance"] for r in sel])
                m = np.array([r["mean_distance"] for r in sel])
                summary.setdefault(problem, {}).setdefault(str(theta), {})[method] = {
                    "mean": np.round(d.mean(axis=0), 4).tolist(),  # of max|Q - Q*|, over seeds
                    "final": mean_ci95(d[:, -1]),
                    "mean_abs": np.round(m.mean(axis=0), 4).tolist(),  # of mean|Q - Q*|
                    "final_mean_abs": mean_ci95(m[:, -1]),
                    "seeds": len(sel),
                }
    out = {"steps": steps, "thetas": list(THETAS), "methods": CURVE_METHODS,
           "behaviour": CURVE_PROBLEMS, "runs": len(rows),
           "compute_s": sum(r["wall_s"] for r in rows.values())}  # fmt: skip
    for fig, methods in FIGS.items():
        out[fig] = {
            problem: {th: {m: summary[problem][th][m] for m in methods} for th in summary[problem]}
            for problem in summary
        }
    # paired: each smoothed learner's final distance less mls's, same seeds (both norms)
    paired: dict = {"max": {}, "mean_abs": {}}
    for norm, field in (("max", "distance"), ("mean_abs", "mean_distance")):
        for problem in cfg["curve_seeds"]:
            for theta in THETAS:
                sel = [r for r in rows.values() if r["problem"] == problem and r["theta"] == theta]
                base = {r["seed"]: r[field][-1] for r in sel if r["method"] == "mls"}
                for m in CURVE_METHODS:
                    if m != "mls":
                        diff = [r[field][-1] - base[r["seed"]] for r in sel if r["method"] == m]
                        paired[norm].setdefault(problem, {}).setdefault(str(theta), {})[m] = (
                            mean_ci95(diff)
                        )
    out["final_minus_mls"] = paired
    return out


def tables(cfg: dict, rows_file: Path, workers) -> dict:
    """Tables 6.1 and 6.2 at each of ``table_thetas``: the first is the thesis' (0.8, section
    6.4), whose tables are the result; the others are ours (0.7, the sensor of our first runs),
    kept as a harder case, their spreads under ``by_theta``. At the thesis' theta, also with the
    sensor erring further (``table_reaches`` beyond 1: that many cells towards the bias), under
    ``by_reach``."""
    from errand.smoothed_rl.problems import BIASES

    cases = [(theta, 1) for theta in cfg["table_thetas"]]
    cases += [(cfg["table_thetas"][0], r) for r in cfg.get("table_reaches", [1]) if r != 1]
    jobs = []
    for theta, reach in cases:
        for learner in ("belief", "amdp"):
            for train in BIASES:
                for seed in range(cfg["table_seeds"]):
                    p = {"learner": learner, "train": train, "seed": seed, "theta": theta,
                         "reach": reach, "train_episodes": cfg["train_episodes"],
                         "test_episodes": cfg["test_episodes"], "crn": True}  # fmt: skip
                    key = "/".join(map(str, ("table", learner, train, seed, cfg["train_episodes"],
                                             cfg["test_episodes"], theta)))  # fmt: skip
                    key += (f"/reach{reach}" if reach != 1 else "") + "/crn"
                    jobs.append((key, "table", p))
    rows = run_jobs(jobs, rows_file, workers)
    out = {"by_theta": {}, "by_reach": {}}
    for theta, reach in cases:
        mine = {k: r for k, r in rows.items()
                if r["theta"] == theta and r.get("reach", 1) == reach}  # fmt: skip
        t = {"theta": theta, "reach": reach, "models": list(BIASES), "runs": len(mine),
             "compute_s": sum(r["wall_s"] for r in mine.values())}  # fmt: skip
        for learner, name in (("belief", "table_6_1_belief_space"), ("amdp", "table_6_2_amdp")):
            table, spreads = {}, []
            for train in BIASES:
                sel = [r for r in mine.values() if r["learner"] == learner and r["train"] == train]
                table[train] = {test: mean_ci95([r["values"][test] for r in sel])
                                for test in BIASES}  # fmt: skip
                # per seed: the spread over test models; then averaged over seeds
                spreads += [max(r["values"].values()) - min(r["values"].values()) for r in sel]
            t[name] = {"values": table, "spread": mean_ci95(spreads), "spreads": spreads}
        b = t["table_6_1_belief_space"]["spreads"]
        a = t["table_6_2_amdp"]["spreads"]
        t["amdp_minus_belief_spread"] = mean_ci95([x - y for x, y in zip(a, b)])  # paired
        t["target_met"] = (
            t["table_6_2_amdp"]["spread"]["mean"] < t["table_6_1_belief_space"]["spread"]["mean"]
        )
        if (theta, reach) == cases[0]:
            out.update(t)
            continue
        brief = {
            "belief_spread": t["table_6_1_belief_space"]["spread"],
            "amdp_spread": t["table_6_2_amdp"]["spread"],
            "amdp_minus_belief_spread": t["amdp_minus_belief_spread"],
            "target_met": t["target_met"],
        }
        if reach == 1:
            out["by_theta"][str(theta)] = brief
        else:  # the tables too: whether a diagonal stands out
            out["by_reach"][str(reach)] = brief | {
                name: {train: {test: v["mean"] for test, v in row.items()}
                       for train, row in t[name]["values"].items()}
                for name in ("table_6_1_belief_space", "table_6_2_amdp")}  # fmt: skip
    return out


def theorem(cfg: dict) -> dict:
    from errand.smoothed_rl.problems import random_amdp
    from errand.smoothed_rl.theorem import amdp_bound, observation_policy_gap

    out: dict = {"settings": {"gamma": 0.9, "r_max": 1.0, "amdps": cfg["amdps"], "states": 25}}
    for theta in THETAS:
        gaps = [observation_policy_gap(random_amdp(25, theta, np.random.default_rng(s)))
                for s in range(cfg["amdps"])]  # fmt: skip
        bound = amdp_bound(theta, 0.9, 1.0)
        out[str(theta)] = {"bound": bound, "max_gap": float(max(gaps)),
                           "mean_gap": float(np.mean(gaps)),
                           "holds": bool(max(gaps) <= bound + 1e-9)}  # fmt: skip
    out["all_hold"] = all(out[str(t)]["holds"] for t in THETAS)
    return out


def dmc(cfg: dict, rows_file: Path, workers, thesis: bool = False, lam: bool = False) -> dict:
    """Fig. 6.7: ours (8 tilings of 8 x 8, ``dmc_seeds`` x ``dmc_episodes``, DMC_METHODS) or,
    ``thesis``, as section 6.4 ran it (DMC_THESIS; the quick settings' ``dmc_thesis`` cut it)."""
    spec = {"tilings": 8, "tiles": 8, "seeds": cfg["dmc_seeds"], "episodes": cfg["dmc_episodes"],
            "methods": DMC_METHODS}  # fmt: skip
    if thesis:
        spec = {**DMC_THESIS, **cfg.get("dmc_thesis", {})}
    elif lam:
        spec = {**spec, **DMC_LAMBDA}
    methods, prefix = spec["methods"], ("dmc_thesis" if thesis else "dmc")
    delays = [d for d in cfg["dmc_delays"] if d in spec.get("delays", cfg["dmc_delays"])]
    jobs = []
    for delay in delays:
        for method in methods:
            for seed in range(spec["seeds"]):
                p = {"delay": delay, "method": method, "seed": seed,
                     "episodes": spec["episodes"]}  # fmt: skip
                if thesis:
                    p.update(tilings=spec["tilings"], tiles=spec["tiles"])
                jobs.append((f"{prefix}/{delay}/{method}/{seed}/{spec['episodes']}", "dmc", p))
    rows = run_jobs(jobs, rows_file, workers)
    out = {"delays": delays, "episodes": spec["episodes"], "seeds": spec["seeds"],
           "tilings": spec["tilings"], "tiles": spec["tiles"], "runs": len(rows),
           "compute_s": sum(r["wall_s"] for r in rows.values())}  # fmt: skip
    per = {m: {d: {} for d in delays} for m in methods}
    for r in rows.values():
        per[r["method"]][r["delay"]][r["seed"]] = r["mean_steps"]
    last = {m: {d: [] for d in delays} for m in methods}
    for r in rows.values():
        last[r["method"]][r["delay"]].append(float(np.mean(r["steps"][-20:])))
    for m in methods:
        out[m] = [float(np.mean(list(per[m][d].values()))) for d in delays]
        out[f"{m}_last20"] = [float(np.mean(last[m][d])) for d in delays]
        out[f"{m}_ci95"] = [mean_ci95(list(per[m][d].values()))["ci95"] for d in delays]
    target = {}
    for mu in [m for m in methods if m.startswith(("mu", "alg4"))]:
        t = {}
        for i, d in enumerate(delays):
            seeds = sorted(per[mu][d])
            vs = {o: mean_ci95([per[mu][d][s] - per[o][d][s] for s in seeds])
                  for o in ("sarsa0", "sarsa09", "mbs")}  # fmt: skip
            t[str(d)] = {
                "minus_sarsa0": vs["sarsa0"], "minus_sarsa09": vs["sarsa09"],
                "minus_mbs": vs["mbs"],
                "ahead_of_sarsa": bool(out[mu][i] < out["sarsa0"][i]
                                       and out[mu][i] < out["sarsa09"][i]),
                "within_10pct_of_mbs": bool(out[mu][i] <= 1.1 * out["mbs"][i]),
            }  # fmt: skip
        target[mu] = {"per_delay": t,
                      "met": all(v["ahead_of_sarsa"] and v["within_10pct_of_mbs"]
                                 for v in t.values())}  # fmt: skip
    out["target"] = target
    return out


def delivery_run(arm: str, seed: int, cfg: dict, quick: bool, ray=None) -> dict:
    run_dir = ROOT / "runs" / f"smoothed-delivery{'-quick' if quick else ''}-{arm}-{seed}"
    how = ["--smoothing", "k", "--k", "2"] if arm == "k" else ["--smoothing", "mu", "--mu", "0.9"]
    return train_delivery_policy(
        run_dir, cfg["delivery_episodes"], seed, cfg["delivery_eval_every"],
        cfg["delivery_eval_seeds"], how, ray,
    )  # fmt: skip


def delivery(cfg: dict, quick: bool, ray=None) -> dict:
    from concurrent.futures import ThreadPoolExecutor

    from errand_lab.train_policy import EVAL_SIZES

    jobs = [(arm, s) for s in cfg["delivery_seeds"] for arm in ("k", "mu")]
    with ThreadPoolExecutor(2) as ex:  # two runs at a time, one core each
        curves = dict(zip(jobs, ex.map(lambda j: delivery_run(*j, cfg, quick, ray), jobs)))
    out = {"settings": {k: v for k, v in cfg.items() if k.startswith("delivery")},
           "sizes": list(EVAL_SIZES), "runs": {}}  # fmt: skip
    by_size = {arm: {n: [] for n in EVAL_SIZES} for arm in ("k", "mu")}
    for (arm, s), c in curves.items():
        curve = c["curve"]
        final = curve[-1]["totals_s"]  # per evaluation scenario: seeds x sizes, in order
        for i, total in enumerate(final):
            by_size[arm][EVAL_SIZES[i % len(EVAL_SIZES)]].append(total)
        out["runs"][f"{arm}-{s}"] = {
            "curve": [(x["episode"], x["mean_total_s"]) for x in curve],
            "final_mean_total_s": curve[-1]["mean_total_s"],
            "final_totals_s": final,
            "wall_s": curve[-1].get("wall_s"),
        }
    out["final_by_n"] = {
        str(n): {"k": mean_ci95(by_size["k"][n]), "mu": mean_ci95(by_size["mu"][n]),
                 "mu_minus_k": mean_ci95([m - k for m, k in zip(by_size["mu"][n],
                                                                  by_size["k"][n])])}
        for n in EVAL_SIZES
    }  # fmt: skip
    allk = [x for n in EVAL_SIZES for x in by_size["k"][n]]
    allmu = [x for n in EVAL_SIZES for x in by_size["mu"][n]]
    out["final_mu_minus_k"] = mean_ci95([m - k for m, k in zip(allmu, allk)])
    return out


def plot(out, plt):
    fig, ax = plt.subplots(2, 4, figsize=(21, 9))
    c = out.get("curves")
    if c:
        steps = c["steps"]["confounded"]
        # a method added since the curves were run (Algorithm 4's) is not in them yet
        ran = [m for m in CURVE_METHODS if m in out[fig_of(m)]["confounded"]["0.9"]]
        for m in ran:
            ax[0, 0].plot(steps, out[fig_of(m)]
                          ["confounded"]["0.9"][m]["mean"], label=m)  # fmt: skip
        ax[0, 0].set(title="confounded, θ = 0.9: max|Q - Q*|", xlabel="steps")
        ax[0, 0].legend(fontsize=8)
        for problem, ls in (("confounded", "-"), ("random_amdp", "--")):
            if problem not in out["fig_6_3"]:
                continue
            for m in ran:
                fig_ = fig_of(m)
                key = "final" if problem == "confounded" else "final_mean_abs"
                ys = [out[fig_][problem][str(t)][m][key]["mean"] for t in THETAS]
                ax[0, 1].plot(range(len(THETAS)), ys, ls, marker="o", label=f"{problem} {m}")
        ax[0, 1].set_xticks(range(len(THETAS)), [str(t) for t in THETAS])
        ax[0, 1].set(title="final distance to Q* (confounded: max, AMDP --: mean |Q - Q*|)",
                     xlabel="θ")  # fmt: skip
        ax[0, 1].set_yscale("log")
        ax[0, 1].legend(fontsize=6, ncol=2)
    t = out.get("tables")
    if t:
        for j, (name, what) in enumerate((("table_6_1", "belief space"), ("table_6_2", "AMDP"))):
            vals = np.array([[out[name]["values"][a][b]["mean"] for b in t["models"]]
                             for a in t["models"]])  # fmt: skip
            x = np.arange(4) + (j - 0.5) * 0.35
            ax[0, 2].bar(x, vals.max(axis=1) - vals.min(axis=1), 0.35,
                         label=f"{what} (mean {out[name]['spread']['mean']:.3f})")  # fmt: skip
        ax[0, 2].set_xticks(range(4), t["models"])
        ax[0, 2].set(title="value spread over the 4 test models", xlabel="trained under")
        ax[0, 2].legend(fontsize=8)
    th = out.get("theorem_5_2")
    if th:
        xs = range(len(THETAS))
        ax[1, 0].plot(xs, [th[str(x)]["bound"] for x in THETAS], "k-o", label="bound")
        ax[1, 0].plot(xs, [th[str(x)]["max_gap"] for x in THETAS], "r-o", label="max gap")
        ax[1, 0].set_yscale("symlog", linthresh=0.01)
        ax[1, 0].set_xticks(list(xs), [str(x) for x in THETAS])
        ax[1, 0].set(title="Theorem 5.2 on random AMDPs", xlabel="θ")
        ax[1, 0].legend()
    for a_, name, title in (
        (ax[1, 1], "delayed_mountain_car", "8 tilings of 8 x 8 (ours)"),
        (ax[1, 3], "delayed_mountain_car_thesis", "10 x 10 grid (thesis)"),
        (ax[0, 3], "delayed_mountain_car_lambda", "with eligibility traces"),
    ):
        d = out.get(name)
        if d:
            for m in [m for m in ALL_DMC if m in d]:
                a_.plot(d["delays"], d[m], marker="o", label=m)
            a_.set(title=f"Delayed Mountain Car, {title}", xlabel="delay (steps)",
                   ylabel="steps per episode")  # fmt: skip
            a_.set_yscale("log")
            a_.legend(fontsize=8)
        else:
            a_.axis("off")
    v = out.get("delivery")
    if v:
        for name, r in v["runs"].items():
            e, y = zip(*r["curve"])
            ax[1, 2].plot(e, y, "-" if name.startswith("k") else "--", label=name)
        ax[1, 2].set(title="delivery: greedy evaluation", xlabel="training episodes",
                     ylabel="mean total completion s")  # fmt: skip
        ax[1, 2].legend(fontsize=8)
    return fig


def curves_part(cfg: dict, rows_file: Path, workers) -> dict:
    """The figures at the top; "curves" keeps what they share."""
    c = curves(cfg, rows_file, workers)
    return {"curves": c, **{fig: c.pop(fig) for fig in FIGS}}


def tables_part(cfg: dict, rows_file: Path, workers) -> dict:
    t = tables(cfg, rows_file, workers)
    return {"tables": t, "table_6_1": t.pop("table_6_1_belief_space"),
            "table_6_2": t.pop("table_6_2_amdp")}  # fmt: skip


def main():
    one_thread()  # one BLAS thread here and in the workers forked from here
    ap = parser(__doc__)
    ap.add_argument("--parts", default="curves,tables,theorem,dmc,dmc_thesis,dmc_lambda,delivery",
                    help="the parts to run, comma-separated")  # fmt: skip
    fanout.add_arguments(ap)
    a = ap.parse_args()
    cfg = SETTINGS["quick" if a.quick else "full"]
    path = results_path("smoothed_rl", a.out, ["quick"] if a.quick else [])
    # a quick run's rows are its own (and dropped when it starts), even with --out naming the
    # full run's file
    stem = path.stem.removesuffix("-quick") + ("-quick" if a.quick else "")
    rows_file = results.rows_path(path.with_name(stem + ".json"), "rows")
    if a.quick and rows_file.exists():
        rows_file.unlink()
    out = previous(path, fresh=a.quick)
    out.update(header("smoothed_rl"))
    out["command"] = " ".join(["python", "bench/smoothed_rl.py", *sys.argv[1:]])
    out["quick"] = a.quick
    out["settings"] = cfg
    t0 = time.perf_counter()
    # a part's wall_s is this call's (rows read back from the checkpoint cost nothing: each
    # part's compute_s sums its runs)
    run_parts(out, a.parts, {
        "curves": lambda: curves_part(cfg, rows_file, a),
        "tables": lambda: tables_part(cfg, rows_file, a),
        "theorem": lambda: {"theorem_5_2": theorem(cfg)},
        "dmc": lambda: {"delayed_mountain_car": dmc(cfg, rows_file, a)},
        "dmc_thesis": lambda: {"delayed_mountain_car_thesis": dmc(cfg, rows_file, a, True)},
        "dmc_lambda": lambda: {"delayed_mountain_car_lambda": dmc(cfg, rows_file, a, lam=True)},
        "delivery": lambda: {"delivery": delivery(cfg, a.quick, a.ray)},
    }, path, plot)  # fmt: skip
    print(f"done in {time.perf_counter() - t0:.0f} s")
    report(out)


def report(out: dict) -> None:
    if "curves" in out:
        c = out
        for problem in c["fig_6_3"]:
            for key in ("final", "final_mean_abs"):
                print(f"{key} {'max' if key == 'final' else 'mean'}|Q - Q*|, {problem}:")
                for th in map(str, THETAS):
                    row = {m: c[fig_of(m)][problem][th][m][key]["mean"]
                           for m in CURVE_METHODS if m in c[fig_of(m)][problem][th]}  # fmt: skip
                    print(f"  θ {th:>5}: " + "  ".join(f"{m} {v:.3f}" for m, v in row.items()))
    if "tables" in out:
        t = out["tables"]
        for name in ("table_6_1", "table_6_2"):
            print(f"{name}: spread {out[name]['spread']['mean']:.4f}")
        print(f"  target (AMDP spread smaller) met: {t['target_met']}")
    if "theorem_5_2" in out:
        th = out["theorem_5_2"]
        for k in map(str, THETAS):
            v = th[k]
            print(f"theorem 5.2 θ {k}: bound {v['bound']:.3f}, max gap {v['max_gap']:.3f}, "
                  f"holds {v['holds']}")  # fmt: skip
    for name in (
        "delayed_mountain_car",
        "delayed_mountain_car_thesis",
        "delayed_mountain_car_lambda",
    ):
        if name in out:
            d = out[name]
            print(f"{name}: {d['tilings']} x {d['tiles']} x {d['tiles']} tiles, {d['seeds']} "
                  f"runs x {d['episodes']} episodes" if "tilings" in d else name)  # fmt: skip
            for m in [m for m in ALL_DMC if m in d]:
                print(f"DMC {m:>8}: " + " ".join(f"{x:7.1f}" for x in d[m]))
            print("  target met: " + ", ".join(f"{m} {v['met']}" for m, v in d["target"].items()))
    if "delivery" in out:
        v = out["delivery"]
        for n, st in v["final_by_n"].items():
            print(
                f"delivery n={n}: k {st['k']['mean']:.1f} s, mu {st['mu']['mean']:.1f} s, "
                f"mu - k {st['mu_minus_k']['mean']:+.1f} {st['mu_minus_k']['ci95']}"
            )


if __name__ == "__main__":
    main()
