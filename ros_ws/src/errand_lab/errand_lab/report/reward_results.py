"""The tables of the reward benchmarks: BIRL (thesis ch. 2) and BRS (ch. 4)."""

from __future__ import annotations

from .text import ci, met, num, pct, table

# ---------------------------------------------------------------- birl
EXPERTS = {"q_learning": "Q-learning", "k_step": "3-step greedy"}


def birl(out: dict) -> str:
    """bench/birl.py's result: PolicyWalk's cost, BIRL against LP IRL, the posterior, priors,
    mixing."""
    t = out.get("targets", {})
    parts = []
    w = out.get("walk")
    if w:
        tw = t.get("walk", {})
        sr, tr = tw.get("solves_ratio"), tw.get("time_ratio")
        parts.append(
            f"**PolicyWalk against GridWalk** ({w['seeds']} random MDPs of {w['n_states']} "
            f"states and {w['actions']} actions, {w['steps']} steps each): "
            f"{num(w['solves_ratio'])}× fewer MDP solves (target {num(sr, 0)}×: "
            f"**{met(None if sr is None else w['solves_ratio'] >= sr)}**) and "
            f"{num(w['time_ratio'])}× less time (target {num(tr, 0)}×: "
            f"**{met(None if tr is None else w['time_ratio'] >= tr)}**).\n\n"
            + table(
                ["sampler", f"MDP solves per {w['steps']} steps", "wall time, s"],
                [["PolicyWalk", ci(w["policywalk_solves_per_1000"]),
                  ci(w["policywalk_wall_s"], 3)],
                 ["GridWalk", ci(w["gridwalk_solves_per_1000"]), ci(w["gridwalk_wall_s"], 3)]],
            )
        )  # fmt: skip
    f25 = out.get("fig25")
    if f25:
        rows, wins, cells = [], 0, 0
        for key, s in f25["summary"].items():
            expert, _, n = key.partition("/")
            br, lr = s["birl_reward_loss"], s["lp_reward_loss"]
            bp, lp = s["birl_policy_loss"], s["lp_policy_loss"]
            cells += 1
            wins += br["mean"] < lr["mean"] and bp["mean"] < lp["mean"]
            rows.append([EXPERTS.get(expert, expert), n, s["seeds"], s["steps"], ci(br, 2),
                         ci(lr, 2), ci(bp, 3), ci(lp, 3)])  # fmt: skip
        target = t.get("fig25")
        parts.append(
            "**BIRL against LP IRL, Fig. 2.5 / 2.6**: reward loss and policy loss, mean [95 % "
            f"interval] over seeds ({f25.get('cut', '')}). Both of BIRL's lower on the means in "
            f"{wins} of {cells} rows"
            + (f'; target "{target}": **{met(wins == cells)}** on the means' if target else "")
            + ".\n\n"
            + table(
                "expert | N | seeds | steps a chain | reward loss, BIRL | LP IRL | policy loss, "
                "BIRL | LP IRL",
                rows,
            )  # fmt: skip
        )
    f27 = out.get("fig27")
    if f27:
        parts.append(
            "**Posterior against the exact one, Fig. 2.7 / 2.8**: PolicyWalk's marginals are "
            f"within {num(f27['max_abs_diff'], 3)} of the enumerated posterior's "
            f"({num(f27['mean_tv'], 3)} mean total variation) over {f27['samples']} samples, "
            f"acceptance rate {num(f27['acceptance_rate'], 3)}, α {f27['alpha']}."
        )
    f29 = out.get("fig29")
    if f29:
        priors = list(next(iter(f29.values()))["reward_loss"])
        rows = []
        for game, g in f29.items():
            rows.append(
                [game, g["states"]]
                + [f"{ci(g['reward_loss'][p], 2)} ({num(g['centred_reward_loss'][p]['mean'], 2)})"
                   for p in priors]
                + [ci(g["ising_minus_uniform"], 3)]
            )  # fmt: skip
        parts.append(
            "**Priors on the adventure games' rewards, Fig. 2.9**: reward loss, mean [95 % "
            "interval] over reward draws (centred reward loss in brackets):\n\n"
            + table(["game", "states"] + priors + ["ising − uniform"], rows)
        )
    mx = out.get("mixing")
    if mx:
        rows = []
        for key, s in mx["summary"].items():
            expert, n, steps = key.split("/")
            rows.append([
                EXPERTS.get(expert, expert), n, steps, s["seeds"],
                num(s["r_hat_median"]["mean"], 2),
                pct(s["r_hat_below_1_1"]["mean"]), num(s["birl_policy_loss"]["mean"], 3),
                num(s["lp_policy_loss"]["mean"], 3), ci(s["birl_minus_lp_policy_loss"], 3),
            ])  # fmt: skip
        parts.append(
            f"**Mixing**: {mx.get('chains')} chains per run (α {mx.get('alpha')}); median R-hat "
            "over states and the share of states with R-hat below 1.1, and the policy loss:\n\n"
            + table(
                "expert | N | steps a chain | seeds | median R-hat | states with R-hat < 1.1 | "
                "policy loss, BIRL | LP IRL | BIRL − LP IRL, paired",
                rows,
            )  # fmt: skip
        )
    return "\n\n".join(parts)


# ---------------------------------------------------------------- brs
BRS_ARMS = {
    "original": "original reward",
    "brs": "BRS",
    "potential": "potential-based (Φ = BRS mean)",
    "brs_thesis_sign": "BRS, the thesis' sign of the Ising field",
    "brs_minus_original": "BRS − original",
    "brs_thesis_sign_minus_original": "thesis' sign − original",
}
LEARNER = {"zero": "Q₀ = 0", "optimistic": "optimistic Q₀"}


def _fig43(f: dict, title: str) -> str:
    rows = []
    for key, vals in f.items():
        if "/" not in key or not isinstance(vals, list):
            continue
        learner, _, arm = key.partition("/")
        cells = [ci(v, 2) if "minus" in arm else num(v["mean"], 2) for v in vals]
        rows.append([f"{LEARNER.get(learner, learner)}: {BRS_ARMS.get(arm, arm)}"] + cells)
    return (
        f"**{title}** ({f['models']} models, {f['mdp']}): the value of the greedy policy under "
        "the original reward, from the start, as a fraction of the optimal value, after each "
        "budget of steps (means; the differences with their 95 % interval). The BRS reward's "
        f"own optimal policy reaches {ci(f['brs_optimal_fraction'], 3)} of the optimum "
        f"(the thesis' sign: {ci(f['brs_thesis_sign_optimal_fraction'], 3)}).\n\n"
        + table(["steps"] + [str(b) for b in f["budgets"]], rows)
    )


def brs(out: dict) -> str:
    """bench/brs.py's result: Fig. 4.3 (random MDPs and the thesis' gridworld), Fig. 4.6 (the
    knowledge prior), the delivery task."""
    parts = []
    if "fig43" in out:
        parts.append(_fig43(out["fig43"], "Fig. 4.3, random MDPs"))
    if "fig43_thesis" in out:
        parts.append(_fig43(out["fig43_thesis"], "Fig. 4.3 on the thesis' gridworld"))
    f46 = out.get("fig46")
    if f46:
        arms = ("unshaped", "knowledge", "ising", "knowledge_text")
        rows = []
        for game, g in f46.items():
            row = [game, g["states"], g["actions"]]
            for a in arms:
                e = g.get(a)
                row.append("-" if e is None else f"{ci(e['summary'])} ({e['unconverged']})")
            row += [pct(g["knowledge_reduction"]["mean"], g["knowledge_reduction"]["ci95"]),
                    pct(g["knowledge_text_reduction"]["mean"],
                        g["knowledge_text_reduction"]["ci95"])]  # fmt: skip
            z = g.get("zero_start", {})
            row.append(", ".join(f"{a} {z[a]['unconverged']}" for a in arms if a in z) or "-")
            rows.append(row)
        parts.append(
            "**Fig. 4.6, the knowledge prior**: Q-learning steps to converge, mean [95 % "
            "interval] over learner seeds (runs that did not converge in brackets), and how many "
            "fewer the knowledge prior takes than unshaped (`knowledge_text`: the prior as "
            "Fig. 4.5 builds it); with Q starting at 0, the runs that did not converge:\n\n"
            + table(
                "game | states | actions | unshaped | knowledge prior | Ising prior | knowledge "
                "prior, Fig. 4.5's | fewer steps, knowledge | fewer steps, Fig. 4.5's | Q₀ = 0: "
                "unconverged",
                rows,
            )  # fmt: skip
        )
    dv = out.get("delivery")
    if dv:
        s = dv.get("settings", {})
        runs = dv.get("runs", {})
        episodes = sorted({int(p[0]) for r in runs.values() for p in r["curve"]})
        rows = []
        for name, r in runs.items():
            curve = {int(p[0]): p[1] for p in r["curve"]}
            rows.append([name, r["episodes_to_95"], num(r["final_mean_total_s"])]
                        + [num(curve.get(e)) for e in episodes])  # fmt: skip
        e95 = dv.get("episodes_to_95", {})
        parts.append(
            "**The delivery task**: Smoothed Sarsa trained with (`shaped`) and without "
            f"(`plain`) the shipped BRS reward, {s.get('episodes')} episodes, seeds "
            f"{', '.join(str(x) for x in s.get('seeds', []))}, reward scale {s.get('scale')}, "
            f"evaluated every {s.get('eval_every')} episodes: episodes to 95 % of the final "
            f"performance {num(e95.get('plain', {}).get('mean'), 0)} plain and "
            f"{num(e95.get('shaped', {}).get('mean'), 0)} shaped on average; final totals, "
            f"shaped − plain, paired by scenario: "
            f"**{ci(dv.get('final_shaped_minus_plain_s'), 1)} s** "
            f"({dv.get('final_shaped_minus_plain_s', {}).get('n')} pairs).\n\n"
            + table(
                ["run", "episodes to 95 %", "final mean total, s"]
                + [f"{e} episodes, s" for e in episodes],
                rows,
            )  # fmt: skip
        )
    return "\n\n".join(parts)
