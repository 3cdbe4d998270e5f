"""The tables of the Smoothed RL benchmark (thesis ch. 6)."""

from __future__ import annotations

import re

from .text import by_number, ci, met, num, table, yes

# ---------------------------------------------------------------- smoothed_rl
CURVE_LABELS = {
    "mls": "MLS (Alg. 2)",
    "k1": "k = 1",
    "k2": "k = 2",
    "k4": "k = 4",
    "mu05": "μ = 0.5",
    "mu09": "μ = 0.9",
    "alg4_05": "Alg. 4 as written, μ = 0.5",
    "alg4_09": "Alg. 4 as written, μ = 0.9",
}
DMC_LABELS = {
    "sarsa0": "Sarsa(0)",
    "sarsa09": "Sarsa(0.9)",
    "mbs": "MBS",
    "mu05": "μ = 0.5",
    "mu09": "μ = 0.9",
    "mu05_lam": "μ = 0.5, λ = 0.9",
    "mu09_lam": "μ = 0.9, λ = 0.9",
    "mu09_lam_c03": "μ = 0.9, λ = 0.9, corrections × 0.3",
    "alg4_05": "Alg. 4, μ = 0.5",
    "alg4_09": "Alg. 4, μ = 0.9",
    "alg4_05_eps": "Alg. 4, μ = 0.5, ε-greedy",
    "alg4_09_eps": "Alg. 4, μ = 0.9, ε-greedy",
}


def _curves(out: dict) -> list[str]:
    methods = list(out.get("curves", {}).get("methods", CURVE_LABELS))
    fm = out.get("curves", {}).get("final_minus_mls", {})
    s = out.get("settings", {})
    parts = []
    for problem, stat, pair, what in (
        ("confounded", "final", "max", "max |Q − Q*|"),
        ("random_amdp", "final_mean_abs", "mean_abs", "mean |Q − Q*| over (s, a)"),
    ):
        per = {}
        for fig in ("fig_6_1", "fig_6_3", "fig_6_4"):
            for theta, ms in out.get(fig, {}).get(problem, {}).items():
                for m, v in ms.items():
                    per.setdefault(theta, {})[m] = v
        if not per:
            continue
        thetas = sorted(per, key=float, reverse=True)
        cols = [m for m in methods if any(m in per[t] for t in thetas)]
        rows = [[t] + [num(per[t][m][stat]["mean"], 3) if m in per[t] else "-" for m in cols]
                for t in thetas]  # fmt: skip
        paired = fm.get(pair, {}).get(problem, {})
        prow = [[t] + [ci(paired[t].get(m), 3) for m in cols if m != "mls"]
                for t in thetas if t in paired]  # fmt: skip
        name = "the confounded two-state problem" if problem == "confounded" else ("random AMDPs")
        parts.append(
            f"**Fig. 6.1 / 6.3 / 6.4, {name}**: {what} at the end "
            f"({s.get('curve_steps', {}).get(problem)} steps, "
            f"{s.get('curve_seeds', {}).get(problem)} seeds; the curves every "
            f"{s.get('every')} steps are in the JSON), by the sensor's accuracy θ:\n\n"
            + table(["θ"] + [CURVE_LABELS.get(m, m) for m in cols], rows)
            + "\n\nPaired with the MLS learner (method − MLS), mean [95 % interval]:\n\n"
            + table(["θ"] + [CURVE_LABELS.get(m, m) for m in cols if m != "mls"], prow)
        )
    return parts


def within_of(p: dict):
    """A delay's ``within_NNpct_of_mbs`` flag, whatever its NN."""
    return next((v for k, v in p.items() if k.startswith("within_")), None)


def _dmc(d: dict, title: str) -> str:
    delays = d["delays"]
    methods = [k for k in d if f"{k}_last20" in d]
    with_ci = all(f"{m}_ci95" in d for m in methods)
    rows = []
    for m in methods:
        cells = []
        for i in range(len(delays)):
            c = num(d[m][i])
            if with_ci:
                lo, hi = d[f"{m}_ci95"][i]
                c = f"{num(d[m][i], 0)} [{num(lo, 0)}, {num(hi, 0)}]"
            cells.append(f"{c} ({num(d[f'{m}_last20'][i], 0)})")
        rows.append([DMC_LABELS.get(m, m)] + cells)
    out = [
        f"**{title}** ({d['seeds']} seeds × {d['episodes']} episodes, "
        + (f"{d['tilings']} tilings of {d['tiles']} tiles, " if "tilings" in d else "")
        + f"{d['runs']} runs, {num(d['compute_s'], 0)} CPU-s): steps an episode, mean"
        + (" [95 % interval]" if with_ci else "")
        + " (the last 20 episodes in brackets), by the observation's delay in steps:\n\n"
        + table(["delay"] + [str(x) for x in delays], rows)
    ]
    tg = d.get("target", {})
    if tg:
        rows = []
        for m, v in tg.items():
            per = v["per_delay"]
            cells = []
            for x in delays:
                p = per.get(str(x))
                if p is None:
                    cells.append("-")
                    continue
                cells.append(
                    f"{ci(p['minus_sarsa09'], 0)} / {ci(p['minus_mbs'], 0)}"
                    f" ({'ahead' if p['ahead_of_sarsa'] else 'not ahead'}, "
                    f"{'within' if within_of(p) else 'not within'})"
                )
            rows.append([DMC_LABELS.get(m, m), met(v["met"])] + cells)
        first = next(iter(next(iter(tg.values()))["per_delay"].values()))
        m = next((re.fullmatch(r"within_(\d+)pct_of_mbs", k) for k in first
                  if k.startswith("within_")), None)  # fmt: skip
        within = f"within {m[1]} % of MBS" if m else "near MBS"
        out.append(
            f"Target: ahead of Sarsa(0) and Sarsa(0.9) at every delay and {within}. Each "
            "method − Sarsa(0.9) / − MBS, paired, steps an episode (ahead of both Sarsa "
            f"learners; {within}):\n\n"
            + table(["method", "target"] + [f"delay {x}" for x in delays], rows)
        )
    return "\n\n".join(out)


def smoothed_rl(out: dict) -> str:
    """bench/smoothed_rl.py's result: the thesis' ch. 5-6 problems and the delivery task."""
    parts = _curves(out)
    tb = out.get("tables")
    if tb:
        for key, title in (("table_6_1", "Table 6.1, belief-space Q-learning"),
                           ("table_6_2", "Table 6.2, AMDP Q-learning")):  # fmt: skip
            t = out.get(key)
            if not t:
                continue
            models = list(t["values"])
            rows = [[tr] + [num(t["values"][tr][te]["mean"], 3) for te in models]
                    for tr in models]  # fmt: skip
            parts.append(
                f"**{title}** (θ {tb.get('theta')}, the sensor errs {tb.get('reach')} cell; "
                f"{out.get('settings', {}).get('table_seeds')} seeds, every test model on the "
                "same draws): mean discounted return, trained under the row's model, tested "
                f"under the column's; spread over test models {ci(t['spread'], 3)}.\n\n"
                + table(["trained \\ tested"] + models, rows)
            )
        rows = [[f"θ {tb.get('theta')}, reach {tb.get('reach')}", "-", "-",
                 f"**{ci(tb['amdp_minus_belief_spread'], 3)}**",
                 met(tb.get("target_met"))]]  # fmt: skip
        for group, label in (("by_theta", "θ"), ("by_reach", "reach")):
            for k, v in tb.get(group, {}).items():
                rows.append([f"{label} {k}", ci(v["belief_spread"], 3),
                             ci(v["amdp_spread"], 3), ci(v["amdp_minus_belief_spread"], 3),
                             met(v.get("target_met"))])  # fmt: skip
        parts.append(
            "**Spread over the test models** (target: the AMDP table's smaller than the "
            "belief-space one's), paired over training runs:\n\n"
            + table(
                ["setting", "belief-space spread", "AMDP spread", "AMDP − belief", "target"], rows
            )  # fmt: skip
        )
    th = out.get("theorem_5_2")
    if th:
        s = th.get("settings", {})
        thetas = sorted((k for k in th if k not in ("settings", "all_hold")), key=float,
                        reverse=True)  # fmt: skip
        parts.append(
            f"**Theorem 5.2** ({s.get('amdps')} random {s.get('states')}-state AMDPs per θ, "
            f"γ {s.get('gamma')}): the loss of the MDP's optimal policy run on observations "
            f"against the bound; the bound holds at every θ: **{yes(th.get('all_hold'))}**.\n\n"
            + table(
                ["θ", "bound", "largest gap", "mean gap", "holds"],
                [
                    [
                        k,
                        num(th[k]["bound"], 3),
                        num(th[k]["max_gap"], 3),
                        num(th[k]["mean_gap"], 3),
                        yes(th[k]["holds"]),
                    ]
                    for k in thetas
                ],
            )  # fmt: skip
        )
    for key, title in (
        ("delayed_mountain_car", "Delayed Mountain Car, Fig. 6.7"),
        ("delayed_mountain_car_lambda", "Delayed Mountain Car with an eligibility trace"),
        ("delayed_mountain_car_thesis", "Delayed Mountain Car as section 6.4 ran it"),
    ):
        if key in out:
            parts.append(_dmc(out[key], title))
    dv = out.get("delivery")
    if dv:
        fb = dv["final_by_n"]
        rows = [[n, ci(fb[n]["k"], 1), ci(fb[n]["mu"], 1), ci(fb[n]["mu_minus_k"], 1)]
                for n in by_number(fb)]  # fmt: skip
        allp = dv.get("final_mu_minus_k", {})
        rows.append(["all", "-", "-", f"{ci(allp, 1)} ({allp.get('n')} pairs)"])
        runs = dv.get("runs", {})
        episodes = sorted({int(p[0]) for r in runs.values() for p in r["curve"]})
        crows = []
        for name, r in runs.items():
            curve = {int(p[0]): p[1] for p in r["curve"]}
            crows.append([name] + [num(curve.get(e)) for e in episodes])
        s = dv.get("settings", {})
        parts.append(
            "**The delivery task**: the robot's policy trained by k-smoothing and by "
            f"μ-smoothing, {s.get('delivery_episodes')} episodes per run, evaluated every "
            f"{s.get('delivery_eval_every')} episodes; final total completion time by n, mean "
            "[95 % interval], paired by scenario:\n\n"
            + table(["n", "k, s", "μ, s", "μ − k, s"], rows)
            + "\n\nEvaluation curves (run: smoothing-seed), mean total completion, s:\n\n"
            + table(["run"] + [f"{e} episodes" for e in episodes], crows)
        )
    return "\n\n".join(parts)
