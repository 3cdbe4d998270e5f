"""The tables of the delivery benchmarks: Fig. 7.5 and Table 7.2, the references and the
oracle's gap, the learned policy's arms, learning curves, POUCT's rollouts, the graph against
headless."""

from __future__ import annotations

from .text import by_number, ci, met, num, para, pct, repo_path, table, yes


# ---------------------------------------------------------------- delivery (Fig. 7.5, Table 7.2)
def delivery(out: dict) -> str:
    """bench/delivery.py's result: Fig. 7.5, action outcomes, Table 7.2, the thesis' example,
    the references, episodes per second on one core."""
    parts = []
    cfg = out.get("config", {})
    if cfg:
        parts.append(
            "Settings: offices "
            + ", ".join(cfg.get("offices", []))
            + f"; sizes n = {', '.join(str(n) for n in cfg.get('sizes', []))}; "
            f"{cfg.get('seeds')} seeded scenarios per size; filters "
            + ", ".join(cfg.get("filters", []))
            + f"; {cfg.get('particles_per_entity')} particles per entity; physics step "
            f"{cfg.get('physics_dt_s')} s; an episode stops at {num(cfg.get('time_limit_s'), 0)} "
            f"sim s (an unfinished one counts at the limit); policy {cfg.get('policy')}."
        )
    if "fig_7_5" in out:
        rows = []
        for office, per in out["fig_7_5"].items():
            for n in by_number(per):
                e = per[n]
                rows.append([
                    office, n, e["pairs"], ci(e["region"]["total_s"]),
                    ci(e["bootstrap"]["total_s"]), f"**{ci(e['bootstrap_minus_region_s'], 1)}**",
                    ci(e["bootstrap_minus_region_s_both_finished"], 1),
                    num(e["median_bootstrap_minus_region_s"]),
                    f"{e['region_faster_in']} / {e['bootstrap_faster_in']}",
                    f"{e['region']['unfinished_episodes']} / "
                    f"{e['bootstrap']['unfinished_episodes']}",
                ])  # fmt: skip
        parts.append(
            "**Fig. 7.5**: total completion time (sim s until every task is delivered), "
            "mean [95 % interval], the manual policy over each filter on the same world and "
            "noise seeds:\n\n"
            + table(
                "office | n | pairs | region, s | bootstrap, s | bootstrap − region, paired, s | "
                "the same, pairs both finished, s | median paired difference, s | region / "
                "bootstrap faster in | unfinished (region / bootstrap)",
                rows,
            )  # fmt: skip
        )
    if "action_outcomes" in out:
        target = out.get("targets", {}).get("success_rate_entity_there")
        rows, rates = [], []
        for office, per in out["action_outcomes"].items():
            for kind, o in per.items():
                rate = o["success_rate_when_there"]
                rates.append(rate)
                lo, hi = o["ci95"]
                rows.append([
                    office, kind, f"{o['succeeded_when_there']} / {o['entity_there']}",
                    f"**{pct(rate, d=1)}**",
                    "-" if lo is None else f"{100 * lo:.1f}–{100 * hi:.1f} %", o["attempts"],
                    f"{o['walking_out_of_it']} ({o['succeeded_when_walking_out']})",
                ])  # fmt: skip
        ok = None if target is None else all(r is not None and r >= target for r in rates)
        parts.append(
            "**Action outcomes**: pick-ups and deliveries attempted when the entity really was "
            "in the named region (ground truth at the command; a person already walking out of "
            "it is counted apart), both filters' episodes"
            + (f"; target at least {pct(target)} in every row: **{met(ok)}**" if target else "")
            + ":\n\n"
            + table(
                "office | action | succeeded when the entity was there | rate | 95 % interval | "
                "attempts in all | on a person walking out of the region (succeeded)",
                rows,
            )  # fmt: skip
        )
    tables_7_2 = {
        "table_7_2": "**Table 7.2**",
        "table_7_2_unseen_office": "**Table 7.2, an office no training drew**",
    }
    for key, title in tables_7_2.items():
        t = out.get(key)
        if not t:
            continue
        rows = []
        for office, per in t.items():
            if not isinstance(per, dict):
                continue
            for n in by_number(per):
                e = per[n]
                if not e["pairs"]:
                    continue
                lo, hi = e.get("sarsa_faster_pct_ci95", [None, None])
                faster = f"**{num(e['sarsa_faster_pct'])} %**" + (
                    f" [{lo:.1f}, {hi:.1f}]" if lo is not None else ""
                )
                rows.append([
                    office, n, e["pairs"], ci(e["manual_total_s"]), ci(e["sarsa_total_s"]),
                    ci(e["manual_minus_sarsa_s"], 1), faster, e["sarsa_unfinished"],
                ])  # fmt: skip
        parts.append(
            f"{title}: the learned policy (`{t.get('weights')}`) greedy on the same seeded "
            "scenarios as the manual policy, region filter; total completion time, mean [95 % "
            "interval], and how much faster it is, paired:\n\n"
            + table(
                "office | n | pairs | manual, s | Smoothed Sarsa, s | manual − Smoothed Sarsa, "
                "paired, s | Smoothed Sarsa faster by | Smoothed Sarsa unfinished",
                rows,
            )  # fmt: skip
        )
    ex = out.get("thesis_example")
    if ex:
        rows = []
        for arm in ("manual", "sarsa"):
            first = ", ".join(
                f"task {k} in {v} / {ex['seeds']}" for k, v in ex[arm]["first_delivered"].items()
            )
            rows.append([arm, ci(ex[arm]["total_s"], 1), ex[arm]["unfinished"], first,
                         num(ex["thesis_s"][arm], 0)])  # fmt: skip
        parts.append(
            f"**The thesis' example** (7.5.2, `{ex['scenario']}`, {ex['seeds']} seeds; "
            f"manual − Smoothed Sarsa, paired: {ci(ex['manual_minus_sarsa_s'], 1)} s):\n\n"
            + table(
                ["policy", "total completion, s", "unfinished", "delivered first", "thesis, s"],
                rows,
            )  # fmt: skip
        )
    refs = out.get("references")
    if refs:
        rows = []
        for office, per in refs.items():
            for n in by_number(per):
                cell = per[n]
                gap = cell.get("oracle", {}).get("oracle_gap")
                for name, e in cell.items():
                    if name in ("manual", "oracle") or e["share_captured"] is None:
                        share = "-"
                    else:
                        share = f"**{pct(e['share_captured'])}**"
                        lo, hi = e["share_ci95"]
                        if lo is not None:
                            share += f" [{100 * lo:.0f}, {100 * hi:.0f}]"
                    if name == "oracle" and gap is not None:
                        share = f"(gap {pct(gap)} of manual)"
                    rows.append([
                        office, n, name, e["pairs"], ci(e["total_s"]), share,
                        num(e["failed_acts"], 2), num(e["path_m"], 0),
                        f"{num(e['decide_ms_median'])} / {num(e['decide_ms_p95'])}",
                        e.get("unfinished", "-"),
                    ])  # fmt: skip
        parts.append(
            "**References**: total completion time, mean [95 % interval]; the share of the "
            "oracle's gap a policy captures, (manual − policy) / (manual − oracle), with a "
            "bootstrap interval over its pairs:\n\n"
            + table(
                "office | n | policy | seeds | total completion, s | share of the oracle's gap "
                "captured | failed acts / episode | path, m | decision, ms (median / p95) | "
                "unfinished",
                rows,
            )  # fmt: skip
        )
    speed = out.get("speed_one_core")
    if speed:
        target = out.get("targets", {}).get("episodes_per_s_per_core_n2")
        first = next(iter(speed.values()))
        sizes = by_number(first)
        filters = list(first[sizes[0]])
        rows = []
        for office, per in speed.items():
            for f in filters:
                rows.append([office, f] + [num(per[n][f]["episodes_per_s"], 2) for n in sizes])
        line = "**Episodes per wall second, one core** (one process pinned to one core)"
        if target is not None and filters:
            smallest = sizes[0]
            vals = [per[smallest][filters[0]]["episodes_per_s"] for per in speed.values()]
            line += (
                f"; target at least {num(target)} at n = {smallest} with the {filters[0]} "
                f"filter in every office: **{met(all(v >= target for v in vals))}**"
            )
        parts.append(
            line + ":\n\n" + table(["office", "filter"] + [f"n = {n}" for n in sizes], rows)
        )
    if "wall_s_this_run" in out:
        parts.append(f"This run's wall time: {num(out['wall_s_this_run'], 0)} s.")
    return "\n\n".join(parts)


# ---------------------------------------------------------------- learned_policy
def learned_policy(out: dict) -> str:
    """bench/learned_policy.py's result: each arm against manual and the oracle, per office and
    size, and the verdict against the targets."""
    parts = []
    cfg = out.get("config", {})
    arms = out.get("arms", {})
    parts.append(
        para(
            "Arms: "
            + "; ".join(f"{a} `{repo_path(v.get('weights'))}`" for a, v in arms.items())
            + ".",
            f"{cfg.get('seeds')} seeds per size (n = "
            f"{', '.join(str(n) for n in cfg.get('sizes', []))}) in the shipped offices;",
            f"{len(cfg.get('unseen_offices', []))} generated offices no training drew, "
            f"{cfg.get('unseen_seeds')} seeds per size (n = "
            f"{', '.join(str(n) for n in cfg.get('unseen_sizes', []))});",
            f"{cfg.get('particles_per_entity')} particles per entity, physics step "
            f"{cfg.get('physics_dt_s')} s.",
            f"Episodes reused from earlier runs: {out.get('episodes_reused', 0)}; this run's wall "
            f"time {num(out.get('wall_s_this_run'), 0)} s.",
        )
    )
    rows = []
    for part in ("shipped_offices", "unseen_offices"):
        for office, per in out.get(part, {}).items():
            for n in by_number(per):
                for arm, e in per[n].items():
                    share = "-"
                    if e["share_captured"] is not None:
                        share = f"**{pct(e['share_captured'])}**"
                        lo, hi = e["share_ci95"]
                        if lo is not None:
                            share += f" [{100 * lo:.0f}, {100 * hi:.0f}]"
                    rows.append([
                        office, n, arm, e["pairs"], ci(e["manual_total_s"]), ci(e["total_s"]),
                        ci(e["manual_minus_s"], 1), share,
                        f"{num(e['failed_acts'], 2)} / {num(e['manual_failed_acts'], 2)}",
                        num(e["decide_ms_p95"]), e.get("unfinished", "-"),
                    ])  # fmt: skip
    parts.append(
        "Total completion time, mean [95 % interval]; the share of the oracle's gap, (manual − "
        "arm) / (manual − oracle), with a bootstrap interval over the pairs:\n\n"
        + table(
            "office | n | arm | seeds | manual, s | arm, s | manual − arm, s | share of the "
            "oracle's gap | failed acts (arm / manual) | decision p95, ms | unfinished",
            rows,
        )  # fmt: skip
    )
    t = out.get("targets", {})
    verdict = out.get("verdict", {})
    if verdict:
        rows = []
        for arm, v in verdict.items():
            unseen = (
                f"{v['unseen_faster_in']} / {v['unseen_cells']}; "
                f"{pct(v['unseen_share_mean'])}: {met(v['unseen_met'])}"
                if v.get("unseen_cells")
                else "-"
            )
            p95 = v.get("decide_ms_p95_max")
            p95_ok = (
                None
                if p95 is None or "decide_ms_p95_max" not in t
                else (p95 < t["decide_ms_p95_max"])
            )
            rows.append([
                arm, f"{pct(v['share_min_shipped'])}: {met(v['share_shipped_met'])}", unseen,
                met(v["failed_acts_met"]),
                "-" if p95 is None else f"{num(p95)}: {met(p95_ok)}",
            ])  # fmt: skip
        parts.append(
            "**Targets**: a share of the oracle's gap of at least "
            f"{pct(t.get('share_shipped_min'))} in every shipped-office cell; in the unseen "
            "offices faster than manual in every cell and a mean share of at least "
            f"{pct(t.get('share_unseen_mean_min'))}; failed acts no more than manual's in every "
            f"shipped cell; decision p95 under {num(t.get('decide_ms_p95_max'), 0)} ms:\n\n"
            + table(
                "arm | smallest shipped-office share | unseen: faster in; mean share | failed "
                "acts ≤ manual | largest decision p95, ms",
                rows,
            )  # fmt: skip
        )
    return "\n\n".join(parts)


# ---------------------------------------------------------------- gap
GAP_ARMS = {
    "oracle_priority": "knowing where (manual's order)",
    "belief_order": "best order on the beliefs",
    "sarsa": "Smoothed Sarsa",
}


def gap(out: dict) -> str:
    """bench/gap.py's result: the oracle's gap split into knowing where and ordering."""
    cfg = out.get("config", {})
    rows = []
    for office, cells in out["cells"].items():
        for n in by_number(cells):
            c = cells[n]
            row = [office, n, c["seeds"], ci(c["manual_total_s"]), ci(c["oracle_total_s"]),
                   pct(c["oracle_gap"])]  # fmt: skip
            for a in GAP_ARMS:
                e = c.get(a)
                row.append("-" if e is None else pct(e["share"], e["share_ci95"]))
            row.append(
                " / ".join(num(c[a]["failed_acts"], 2) for a in GAP_ARMS if a in c)
                + f" / {num(c['manual_failed_acts'], 2)}"
            )
            rows.append(row)
    return "\n\n".join([
        f"Settings: {cfg.get('seeds')} seeds per cell, {cfg.get('particles_per_entity')} "
        f"particles per entity, physics step {cfg.get('physics_dt_s')} s; this run's wall time "
        f"{num(out.get('wall_s_this_run'), 0)} s.",
        "Share of the oracle's gap, (manual − arm) / (manual − oracle) [95 % interval]; the "
        "oracle's gap as a share of manual's time:\n\n"
        + table(
            ["office", "n", "seeds", "manual, s", "oracle, s", "oracle's gap"]
            + list(GAP_ARMS.values())
            + ["failed acts / episode (" + " / ".join(GAP_ARMS.values()) + " / manual)"],
            rows,
        ),
    ])  # fmt: skip


# ---------------------------------------------------------------- learning
def learning(out: dict) -> str:
    """bench/learning.py's result: training curves and final weights of the Sarsa variants."""
    ev = out.get("evaluation", {})
    arms = out.get("arms", {})
    fp = out.get("final_paired", {})
    episodes = sorted({p["episode"] for a in arms.values() for p in a["curve"]})
    rows = []
    for name, a in arms.items():
        curve = {p["episode"]: p["mean_total_s"] for p in a["curve"]}
        tc = a.get("training_cost", {})
        f = fp.get(name, {})
        rows.append(
            [name, a.get("k"), a.get("state_mode")]
            + [num(curve.get(e)) for e in episodes]
            + [num(tc.get("wall_s"), 0), ci(f.get("total_s"), 1),
               ci(f.get("minus_smoothed_s"), 1) if "minus_smoothed_s" in f else "-"]
        )  # fmt: skip
    if "manual" in fp:
        manual_train = next(iter(arms.values()), {}).get("manual_on_training_eval_s")
        rows.append(
            ["manual", "-", "-"]
            + [num(manual_train)] * len(episodes)
            + ["-", ci(fp["manual"]["total_s"], 1), ci(fp["manual"].get("minus_smoothed_s"), 1)]
        )
    parts = [
        f"Final weights evaluated on {ev.get('scenarios')} fresh scenarios (n = "
        f"{', '.join(str(n) for n in ev.get('sizes', []))}; offices "
        f"{', '.join(ev.get('offices', []))}), paired with the `smoothed` arm. The curve is the "
        "greedy policy's mean total completion time on the trainer's evaluation scenarios after "
        "so many episodes (manual: its time on those scenarios).",
        table(
            ["arm", "k", "state"] + [f"{e} episodes, s" for e in episodes]
            + ["training wall time, s", "final weights on fresh scenarios, s",
               "− smoothed, paired, s"],
            rows,
        ),
    ]  # fmt: skip
    rows = []
    for name, a in list(arms.items()) + [("main run", out.get("main_run", {}))]:
        tc = a.get("training_cost")
        if not tc:
            continue
        rows.append([
            name, tc.get("episodes"), num(tc.get("final_mean_total_s")),
            tc.get("episodes_to_within_2pct"), num(tc.get("wall_s_to_within_2pct"), 0),
            yes(tc.get("stays_within_2pct_after")),
        ])  # fmt: skip
    parts.append(
        "**Training cost**: the first evaluation within 2 % of the run's final value, and "
        "whether the curve stays there:\n\n"
        + table(
            "run | episodes | final evaluation, s | episodes to within 2 % | wall time to within "
            "2 %, s | stays within 2 %",
            rows,
        )  # fmt: skip
    )
    main = out.get("main_run")
    if main and main.get("curve"):
        parts.append(
            f"**Main run** (`{main.get('run_dir')}`), its curve against manual's "
            f"{num(main.get('manual_on_training_eval_s'))} s:\n\n"
            + table(
                ["episodes"] + [str(p["episode"]) for p in main["curve"]],
                [["mean total completion, s"] + [num(p["mean_total_s"]) for p in main["curve"]]],
            )
        )
    return "\n\n".join(parts)


def train_learned_curve(out: dict) -> str:
    """The trainer's curve.json of the shipped weights."""
    s = out.get("settings", {})
    settings = ", ".join(
        f"{k} {', '.join(map(str, v)) if isinstance(v, list) else v}" for k, v in s.items()
    )
    curve = out.get("curve", [])
    man = out.get("manual", {})
    return "\n\n".join([
        f"Settings: {settings}. Wall time {num(out.get('wall_s'), 0)} s.",
        f"Greedy evaluations on the trainer's {curve[0]['episodes'] if curve else '-'} "
        f"scenarios against the manual policy's {num(man.get('mean_total_s'))} s "
        f"({man.get('unfinished')} unfinished):\n\n"
        + table(
            ["episodes"] + [str(p["episode"]) for p in curve],
            [["mean total completion, s"] + [num(p["mean_total_s"]) for p in curve],
             ["unfinished"] + [str(p["unfinished"]) for p in curve]],
        ),
    ])  # fmt: skip


# ---------------------------------------------------------------- pouct_rollouts
def pouct_rollouts(out: dict) -> str:
    """bench/pouct_rollouts.py's result: POUCT's rollouts on the state or on the belief. The
    row data (``rows``) is not read."""
    cfg = out.get("config", {})
    arms = cfg.get("arms", {})
    rows = []
    for cell, c in out["cells"].items():
        office, _, n = cell.partition("/")
        row = [office, n]
        for a in arms:
            e = c.get(a, {})
            row.append(f"{ci(e.get('total_s'))} ({pct(e.get('share_captured'))})" if e else "-")
        row.append(ci(c.get("belief_minus_manual_rollout_s"), 1))
        rows.append(row)
    return "\n\n".join([
        f"Settings: {cfg.get('seeds')} paired seeds per cell, POUCT at "
        f"{cfg.get('budget_s')} s a decision; arms "
        + "; ".join(f"{k} (`{v}`)" for k, v in arms.items())
        + f". This run's wall time {num(out.get('wall_s_this_run'), 0)} s.",
        "Total completion time, mean [95 % interval] (share of the oracle's gap), and the "
        "rollouts on the belief against the rollouts on the state, paired:\n\n"
        + table(
            ["office", "n"] + [f"{a}, s" for a in arms] + ["belief − state rollouts, s"], rows
        ),
    ])  # fmt: skip


# ---------------------------------------------------------------- pouct_particles
def pouct_particles(out: dict) -> str:
    """bench/pouct_particles.py's result: POUCT by particle count at one simulation budget,
    thinking not charged, against manual, the oracle and the shipped count."""
    cfg = out.get("config", {})
    counts = [str(p) for p in cfg.get("particles", [])]
    shipped = str(cfg.get("shipped_particles"))
    others = [p for p in counts if p != shipped]
    rows = []
    for cell, c in out["cells"].items():
        office, _, n = cell.partition("/")
        row = [office, n, ci((next(iter(c.values()), {}) or {}).get("manual_total_s"))]
        for p in counts:
            e = c.get(p)
            row.append(f"{ci(e['total_s'])} ({pct(e['share_captured'])})" if e else "-")
        row += [ci(c[p].get("minus_shipped_s"), 1) if p in c else "-" for p in others]
        row += [num(c[p].get("decide_ms_median"), 0) if p in c else "-" for p in counts]
        rows.append(row)
    short = out.get("short_of_full")
    return "\n\n".join([
        f"Settings: {cfg.get('seeds')} paired seeds per cell, POUCT at {cfg.get('sims')} "
        f"simulations a decision, thinking not charged, with {', '.join(counts)} particles "
        f"(shipped: {shipped}). This run's wall time {num(out.get('wall_s_this_run'), 0)} s"
        + (f"; short of the full settings: {', '.join(short)}" if short else "") + ".",
        "Total completion time, mean [95 % interval] (share of the oracle's gap), each count "
        "against the shipped one, paired (negative: it finished sooner), and the median wall "
        "ms a decision took (on whatever load the run had):\n\n"
        + table(
            ["office", "n", "manual, s"] + [f"{p} particles, s" for p in counts]
            + [f"{p} − {shipped}, s" for p in others] + [f"ms, {p}" for p in counts],
            rows,
        ),
    ])  # fmt: skip


# ---------------------------------------------------------------- calibration
def calibration(out: dict) -> str:
    """bench/calibration.py's result: POUCT's model against the simulator, per office, policy
    and action type, with the calibration curves of its probabilities."""
    cfg = out.get("config", {})
    model = cfg.get("model", {})
    terms = ", ".join(f"{k} {model[k]}" for k in ("speed_mps", "step_s", "turn_s", "handle_s",
                                                 "move_sees") if k in model)  # fmt: skip
    rows, bins = [], []
    for cell, c in out["cells"].items():
        office, _, which = cell.partition("/")
        for kind in ("move", "pick_up", "deliver"):
            e = c.get(kind, {})
            if not e.get("decisions"):
                continue
            key = "sight" if kind == "move" else "success"
            pr, ob = e[key]["predicted"], e[key]["observed"]
            ratio = e.get("observed_over_predicted")
            pred_s, obs_s = e["predicted_s"].get("mean"), e["observed_s"].get("mean")
            within = abs(pred_s - obs_s) / obs_s <= 0.1 if pred_s and obs_s else None
            close = abs(pr["mean"] - ob["mean"]) <= 0.05 if pr.get("mean") is not None else None
            rows.append([office, which, kind, f"{e['decisions']} ({e['timed_out']} / "
                         f"{e['refused']})", ci(e["predicted_s"], 1), ci(e["observed_s"], 1),
                         num(ratio, 2), met(within), key, num(pr.get("mean"), 2),
                         ci(ob, 2), met(close)])  # fmt: skip
            for b in e[key]["bins"]:
                bins.append([office, which, kind, f"[{b['lo']:.1f}, {b['hi']:.1f})",
                             num(b["predicted"], 2), ci(b["observed"], 2),
                             b["observed"]["n"]])  # fmt: skip
    return "\n\n".join([
        f"Settings: {cfg.get('seeds')} seeds from {cfg.get('seed_base', 0)} per office and "
        f"size (n = {', '.join(map(str, cfg.get('sizes', [])))}), POUCT at "
        f"{cfg.get('pouct_sims')} simulations a decision (thinking not charged); the model's "
        f"terms: {terms}; {out.get('decisions')} decisions. Targets: mean duration within 10 % "
        "of the simulator's, success within 0.05 of the observed rate.",
        "Per action type (decisions: in all, timed-out moves / refused, both left out of the "
        "durations), predicted and observed, mean [95 % interval]:\n\n"
        + table("office | policy | action | decisions | predicted, s | observed, s | observed / "
                "predicted | within 10 % | probability | predicted | observed | within 0.05",
                rows),
        "Calibration curves: decisions binned by the predicted probability, the observed rate "
        "[95 % Wilson interval] in each bin:\n\n"
        + table("office | policy | action | bin | predicted | observed | decisions", bins),
    ])  # fmt: skip


# ---------------------------------------------------------------- planners
def planners(out: dict) -> str:
    """bench/planners.py's result: the rollout planner, POUCT and the guided planner against
    manual, thinking charged, with Smoothed Sarsa beside them, and the arms against each other."""
    cfg = out.get("config", {})
    arms = cfg.get("arms", {})
    rows = []
    for cell, c in out["cells"].items():
        office, _, n = cell.partition("/")
        for arm, e in c.items():
            rows.append([office, n, arm, e["pairs"], ci(e["total_s"]), ci(e["manual_minus_s"], 1),
                         pct(e.get("share_captured"), e.get("share_ci95")),
                         f"{num(e['decisions_per_task'], 2)} / "
                         f"{num(e['manual_decisions_per_task'], 2)}",
                         pct(e.get("departed")) if arm != "sarsa" else "-",
                         f"{num(e['failed_acts'], 2)} / "
                         f"{num(e['manual_failed_acts'], 2)}"])  # fmt: skip
    verdicts = []
    for arm, v in out.get("verdict", {}).items():
        if "departs_met" in v:
            verdicts += [
                [arm, "departs from manual's choice in >= 20 % of decisions",
                 pct(v["departed_mean"]), met(v["departs_met"])],
                [arm, "no cell slower (manual − arm's interval wholly below 0)",
                 f"{v['cells_slower']} slower", met(v["no_cell_slower_met"])],
                [arm, "faster, interval above 0, in half the cells from n = 4",
                 f"{v['cells_faster_from_n4']} of {v['cells_from_n4']}",
                 met(v["faster_half_met"])],
            ]  # fmt: skip
        elif "faster_than_both_met" in v:
            verdicts += [
                [arm, "faster than Smoothed Sarsa in every cell from n = 4",
                 f"{v['cells_faster_than_sarsa']} of {v['cells_from_n4']}",
                 met(v["cells_faster_than_sarsa"] == v["cells_from_n4"])],
                [arm, "faster than POUCT at the same budget in every cell from n = 4",
                 f"{v['cells_faster_than_pouct']} of {v['cells_from_n4']}",
                 met(v["cells_faster_than_pouct"] == v["cells_from_n4"])],
                [arm, "failed acts per episode at most manual's, every cell from n = 4",
                 f"{v['cells_failed_acts_within_manual']} of {v['cells_from_n4']}",
                 met(v["failed_acts_met"])],
            ]  # fmt: skip
        else:
            verdicts += [
                [arm, "faster than manual in every cell from n = 4",
                 f"{v['cells_faster_from_n4']} of {v['cells_from_n4']}",
                 met(v["faster_every_cell_met"])],
                [arm, "decisions per task at most manual's + 50 %",
                 f"{num(v['decisions_over_manual_max'], 2)} × manual's at most",
                 met(v["decisions_met"])],
            ]  # fmt: skip
    pairs = []
    for cell, c in out["cells"].items():
        office, _, n = cell.partition("/")
        for arm, e in c.items():
            for other, d in e.get("minus", {}).items():
                if arm.startswith("guided") or (other == "sarsa" and arm.startswith("rollout")):
                    pairs.append([office, n, f"{other} − {arm}", d["n"], ci(d, 1)])
    between = (
        (
            "Between arms (paired, total completion time; positive: the second is faster):\n\n"
            + table("office | n | difference | pairs | s", pairs)
        )
        if pairs
        else ""
    )
    return "\n\n".join(x for x in [
        f"Settings: {cfg.get('seeds')} paired seeds per cell; "
        + "; ".join(f"`{k}`: {v}" for k, v in arms.items())
        + "; thinking charged to the sim clock. Manual, the oracle and Smoothed Sarsa (`sarsa`, "
        "the shipped weights) are the references checkpoint's episodes.",
        "Per cell: total completion time [95 %], manual − arm paired [95 %], the share of the "
        "oracle's gap [bootstrap 95 %], decisions per task (arm / manual), the share of the "
        "decisions that depart from the manual policy's own choice, failed acts per episode "
        "(arm / manual):\n\n"
        + table("office | n | arm | pairs | total, s | manual − arm, s | share of the gap | "
                "decisions / task | departs | failed acts", rows),
        between,
        "Targets:\n\n" + table("arm | target | reached | met", verdicts),
    ] if x)  # fmt: skip


# ---------------------------------------------------------------- thinking ahead
def ahead(out: dict) -> str:
    """bench/ahead.py's result: the guided planner and POUCT with and without thinking while
    the robot acts, and the robot's standing time from a command's end to the next command."""
    cfg = out.get("config", {})
    arms = cfg.get("arms", {})
    rows, pairs = [], []
    for cell, c in out["cells"].items():
        office, _, n = cell.partition("/")
        for arm, e in c.items():
            rows.append([office, n, arm, e["pairs"], ci(e["total_s"]), ci(e["manual_minus_s"], 1),
                         pct(e.get("share_captured"), e.get("share_ci95")),
                         f"{num(e['failed_acts'], 2)} / {num(e['manual_failed_acts'], 2)}",
                         f"{num(e['idle_ms_median'], 0)} / {num(e['idle_ms_p95'], 0)}"
                         if "idle_ms_p95" in e else
                         f"{num(e['decide_ms_median'], 0)} / {num(e['decide_ms_p95'], 0)}",
                         pct(e.get("stood")) if "stood" in e else "-"])  # fmt: skip
            for other, d in e.get("minus", {}).items():
                pairs.append([office, n, f"{other} − {arm}", d["n"], ci(d, 1)])
    verdicts = []
    for arm, v in out.get("verdict", {}).items():
        if "faster_than_both_met" in v:
            verdicts += [
                [arm, "faster than Smoothed Sarsa in every cell from n = 4",
                 f"{v['cells_faster_than_sarsa']} of {v['cells_from_n4']}",
                 met(v["cells_faster_than_sarsa"] == v["cells_from_n4"])],
                [arm, "faster than POUCT thinking ahead in every cell from n = 4",
                 f"{v['cells_faster_than_pouct_ahead']} of {v['cells_from_n4']}",
                 met(v["cells_faster_than_pouct_ahead"] == v["cells_from_n4"])],
                [arm, "failed acts per episode at most manual's, every cell from n = 4",
                 f"{v['cells_failed_acts_within_manual']} of {v['cells_from_n4']}",
                 met(v["failed_acts_met"])],
            ]  # fmt: skip
        verdicts.append([arm, "standing from a command's end to the next command, p95 <= 100 ms",
                         f"{num(v['idle_p95_ms_worst_cell'], 0)} ms in the worst cell",
                         met(v["idle_met"])])  # fmt: skip
    return "\n\n".join([
        f"Settings: {cfg.get('seeds')} paired seeds per cell; "
        + "; ".join(f"`{k}`: {v}" for k, v in arms.items())
        + "; thinking charged to the sim clock (thinking ahead: only what outlasts the command). "
        "The arms without thinking ahead are bench/planners.py's episodes; manual, the oracle and "
        "Smoothed Sarsa (`sarsa`) the references checkpoint's.",
        "Per cell: total completion time [95 %], manual − arm paired [95 %], the share of the "
        "oracle's gap [bootstrap 95 %], failed acts per episode (arm / manual), the robot's "
        "standing time from a command's end to the next command, ms, median / p95 (without "
        "thinking ahead: the decision's own time), and the share of the decisions after a "
        "command whose plan made ahead stood:\n\n"
        + table("office | n | arm | pairs | total, s | manual − arm, s | share of the gap | "
                "failed acts | standing, ms | plans that stood", rows),
        "Between arms (paired, total completion time; positive: the second is faster):\n\n"
        + table("office | n | difference | pairs | s", pairs),
        "Targets:\n\n" + table("arm | target | reached | met", verdicts),
    ])  # fmt: skip


def guided_unseen(out: dict) -> str:
    """bench/guided_unseen.py's result: the guided planner on the unseen generated offices."""
    cfg = out.get("config", {})
    rows = []
    for cell, c in out["cells"].items():
        office, _, n = cell.partition("/")
        for arm, e in c.items():
            rows.append([office, n, "Smoothed Sarsa" if arm == "shipped" else arm, e["pairs"],
                         ci(e["total_s"]), ci(e["manual_minus_s"], 1),
                         pct(e.get("share_captured"), e.get("share_ci95")),
                         ci(e["shipped_minus_s"], 1) if "shipped_minus_s" in e else "-",
                         f"{num(e['failed_acts'], 2)} / "
                         f"{num(e['manual_failed_acts'], 2)}"])  # fmt: skip
    verdicts = [[arm, "faster than manual in every office x size cell",
                 f"{v['cells_faster_than_manual']} of {v['cells']} (faster than Smoothed Sarsa "
                 f"in {v['cells_faster_than_sarsa']})", met(v["faster_every_cell_met"])]
                for arm, v in out.get("verdict", {}).items()]  # fmt: skip
    return "\n\n".join([
        f"Settings: {cfg.get('seeds')} paired seeds per cell; offices "
        + ", ".join(cfg.get("offices", []))
        + "; "
        + "; ".join(f"`{k}`: {v}" for k, v in cfg.get("arms", {}).items())
        + "; thinking charged. Manual, the oracle and Smoothed Sarsa (the shipped weights) are "
        "bench/learned_policy.py's episodes.",
        "Per cell: total completion time [95 %], manual − arm paired [95 %], the share of the "
        "oracle's gap [bootstrap 95 %], Smoothed Sarsa − arm paired [95 %], failed acts per "
        "episode (arm / manual):\n\n"
        + table("office | n | arm | pairs | total, s | manual − arm, s | share of the gap | "
                "Smoothed Sarsa − arm, s | failed acts", rows),
        "Targets:\n\n" + table("arm | target | reached | met", verdicts),
    ])  # fmt: skip


# ---------------------------------------------------------------- transfer
def transfer(out: dict) -> str:
    """bench/transfer.py's result: the node graph against headless, and decision latency."""
    cfg = out.get("config", {})
    t = out.get("targets", {})
    pct_diff = out.get("graph_vs_headless_pct")
    within = t.get("graph_within_pct_of_headless")
    lat = out.get("latency_ms", {})
    p95 = lat.get("p95")
    settings = ", ".join(
        f"{k} {repo_path(v) if k == 'weights' else v}"
        for k, v in cfg.items()
        if k != "weights_sha256"
    )
    rows = [
        ["graph", ci(out["graph_total_s"], 1), out.get("graph_unfinished"),
         out.get("graph_unclean_exits")],
        ["headless", ci(out["headless_total_s"], 1), out.get("headless_unfinished"), "-"],
    ]  # fmt: skip
    parts = [
        f"Settings: {settings}. This run's wall time {num(out.get('wall_s_this_run'), 0)} s.",
        "Total completion time, mean [95 % interval]:\n\n"
        + table(["run", "total completion, s", "unfinished", "unclean exits"], rows),
        f"Graph − headless, paired: {ci(out['graph_minus_headless_s'], 1)} s, "
        f"**{num(pct_diff)} %** of headless (target within {num(within, 0)} %: "
        f"**{met(None if pct_diff is None or within is None else abs(pct_diff) <= within)}**).",
    ]  # fmt: skip
    if "headless_repeat_minus_first_s" in out:
        parts.append(
            "Headless against itself (each scenario run "
            f"{cfg.get('headless_repeats', '-')} times): repeat − first "
            f"{ci(out['headless_repeat_minus_first_s'], 1)} s "
            f"({num(out.get('headless_repeat_vs_first_pct'))} %); mean absolute difference "
            f"per scenario {num(out.get('headless_repeat_abs_diff_s'))} s headless against "
            f"itself, {num(out.get('graph_abs_diff_s'))} s graph against headless; repeats "
            f"identical: {yes(out.get('headless_repeats_identical'))}."
        )
    if lat:
        target = t.get("latency_p95_ms")
        parts.append(
            f"**Decision latency** in the policy node over {lat.get('decisions')} decisions, "
            "from the robot event that ends a command to the next command: median "
            f"{num(lat.get('median'), 2)} ms, p95 **{num(p95, 2)} ms**, max "
            f"{num(lat.get('max'), 2)} ms (target p95 under {num(target, 0)} ms: "
            f"**{met(None if p95 is None or target is None else p95 < target)}**)."
        )
    return "\n\n".join(parts)


# ---------------------------------------------------------------- the belief-space ceiling
def ceiling(out: dict) -> str:
    """bench/ceiling.py's result: the planners at large budgets, thinking not charged; the
    belief-space reference per cell, its share of the oracle's gap, and Smoothed Sarsa's share
    of the reference's gap over manual."""
    cfg = out.get("config", {})
    rows, refs = [], []
    for cell, c in out["cells"].items():
        office, _, n = cell.partition("/")
        for arm, e in c["arms"].items():
            rows.append(
                [
                    office,
                    n,
                    arm,
                    e["pairs"],
                    ci(e["total_s"]),
                    ci(e["manual_minus_s"], 1),
                    pct(e.get("share_captured"), e.get("share_ci95")),
                    f"{num(e['failed_acts'], 2)} / {num(e['manual_failed_acts'], 2)}",
                ]
            )
        sel = "; ".join(f"{a} {num(v['mean'], 1)}" for a, v in c.get("selection", {}).items())
        ref = c.get("reference")
        e = c["arms"].get(ref) if ref else None
        s = c.get("sarsa_share_of_reference_gap") or {}
        refs.append([office, n, ref or "-", sel,
                     pct(e["share_captured"], e["share_ci95"]) if e else "-",
                     ci(s["reference_gap_s"], 1) if s else "-",
                     pct(s.get("share"), s.get("share_ci95")) if s else "-"])  # fmt: skip
    budgets = "; ".join(f"{t}: rollout {b['rollout']} draws a candidate, POUCT {b['pouct']} "
                        "simulations" for t, b in cfg.get("budgets", {}).items())  # fmt: skip
    seeds = ", ".join(f"{t} tier {s} seeds" for t, s in cfg.get("seeds", {}).items())
    full = out.get("full", {})
    cut = (
        f"**Cut short** of the full run ({full.get('seeds')} seeds at 1 s, "
        f"{full.get('seeds_5s')} at 5 s"
        + (f", {full['seeds_20s']} at 20 s" if "seeds_20s" in full else "")
        + f"): {', '.join(out['short_of_full'])}; the intervals are "
        "those of the seeds reached."
        if out.get("short_of_full")
        else ""
    )
    climbs = [
        [*k.split("/"), len(c["seeds"]), *(num(c["total_s"][t], 1) for t in ("1s", "5s", "20s")),
         ci(c["5s_minus_1s"], 1), ci(c["20s_minus_5s"], 1), ci(c["20s_minus_1s"], 1)]
        for k, c in out.get("climb", {}).items()
    ]  # fmt: skip
    climb = (
        "**Does it still climb?** Each planner on the 20 s tier's cells "
        f"({', '.join(cfg.get('cells_20s', []))}), on the seeds all three tiers ran: its mean "
        "total at each budget, s, and the paired differences [95 %] (negative: the larger "
        "budget finished sooner):\n\n"
        + table(
            "office | n | planner | seeds | 1 s | 5 s | 20 s | 5 s − 1 s | 20 s − 5 s | "
            "20 s − 1 s",
            climbs,
        )  # fmt: skip
        if climbs
        else ""
    )
    return "\n\n".join(x for x in [cut,
        f"Settings: {budgets} a decision (1 s and 5 s: what they gave on a quiet core of this "
        "machine, `python bench/ceiling.py --measure`"
        + ("; 20 s: four times 5 s's" if "20s" in cfg.get("budgets", {}) else "")
        + "); "
        f"{seeds} per cell; thinking not charged "
        "(the world waits). Manual, the oracle and Smoothed Sarsa (`sarsa`, the shipped weights) "
        "are the references checkpoint's episodes.",
        "The belief-space reference of each cell: the arm of the 1 s tier with the lowest mean "
        f"total on the selection seeds {cfg.get('select_seeds')} (their means, s, beside it; "
        "`region` is manual), its share of the oracle's gap on the reported seeds [bootstrap "
        "95 %], the reference's lead over manual, and Smoothed Sarsa's share of that lead, "
        "(manual − sarsa) / (manual − reference) [bootstrap 95 %]:\n\n"
        + table("office | n | reference | selection means, s | its share of the oracle's gap | "
                "manual − reference, s | Sarsa's share of it", refs),
        "Every arm: total completion time [95 %], manual − arm paired [95 %], the share of the "
        "oracle's gap [bootstrap 95 %], failed acts per episode (arm / manual):\n\n"
        + table("office | n | arm | pairs | total, s | manual − arm, s | share of the gap | "
                "failed acts", rows),
        climb,
    ] if x)  # fmt: skip
