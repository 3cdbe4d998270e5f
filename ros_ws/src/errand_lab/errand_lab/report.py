"""The benchmark report: ``docs/results.md`` and the README's headline table, generated from the
committed ``bench/results/*.json`` (every figure in them comes from those files; none is typed).

    python -m errand_lab.report            # rewrite docs/results.md and README.md's block
    python -m errand_lab.report --check    # exit 1, naming the file, where either is stale
    python -m errand_lab.report --results DIR [--docs FILE] [--readme FILE]

:func:`render` is the whole of ``docs/results.md``, :func:`headline` the README's block between
``<!-- results:begin -->`` and ``<!-- results:end -->``. One section per result file, headed
``## <stem>`` (other docs link to ``results.md#<stem>``); :func:`render_section` renders one from
its JSON, :data:`RENDERERS` holds the tables of each kind of result (the ``"benchmark"`` key, or
the file's stem), so that a bench script's ``--markdown`` can print its own. Row data
(``*.jsonl``, ``*.jsonl.gz``, ``*.checkpoint.*``) is not a summary and is left out. Pure Python:
no plotting, no ROS; the output depends on the JSON alone (fixed float formats, files sorted).
"""

from __future__ import annotations

import argparse
import json
import re
import sys
from pathlib import Path

from office_sim import CONFIG_DIR

#: The repository: bench/results, docs/ and README.md (errand_lab.episode's rule).
ROOT = CONFIG_DIR.parent if CONFIG_DIR.is_dir() else Path.cwd()
RESULTS = ROOT / "bench" / "results"
DOCS = ROOT / "docs" / "results.md"
README = ROOT / "README.md"
BEGIN, END = "<!-- results:begin -->", "<!-- results:end -->"
COMMAND = "python -m errand_lab.report"


# ---------------------------------------------------------------- reading
def result_files(results_dir: Path) -> list[Path]:
    """The summaries: ``*.json`` in ``results_dir``, sorted by name (row data left out)."""
    return sorted(
        p for p in Path(results_dir).glob("*.json") if p.is_file() and ".checkpoint." not in p.name
    )


def load(results_dir: Path) -> dict[str, dict]:
    """Every summary's contents by stem, in name order."""
    return {p.stem: json.loads(p.read_text()) for p in result_files(results_dir)}


# ---------------------------------------------------------------- formatting
def num(x, d: int = 1) -> str:
    """``x`` with ``d`` decimals; ``-`` for a missing value."""
    return "-" if x is None else f"{x:.{d}f}"


def ci(st: dict | None, d: int = 0, unit: str = "") -> str:
    """``mean [lo, hi]`` of a summary statistic (the JSON's ``mean`` and ``ci95``)."""
    if not st or st.get("mean") is None:
        return "-"
    lo, hi = (st.get("ci95") or [None, None])[:2]
    m = f"{st['mean']:.{d}f}{unit}"
    return m if lo is None or hi is None else f"{m} [{lo:.{d}f}, {hi:.{d}f}]"


def pm(st: dict | None, d: int = 3) -> str:
    """``mean ± se`` of a summary statistic that has no interval."""
    if not st or st.get("mean") is None:
        return "-"
    se = st.get("se")
    return f"{st['mean']:.{d}f}" if se is None else f"{st['mean']:.{d}f} ± {se:.{d}f}"


def pct(x, lohi=None, d: int = 0) -> str:
    """A fraction as a percentage, with its interval when given."""
    if x is None:
        return "-"
    out = f"{100 * x:.{d}f} %"
    if lohi and lohi[0] is not None and lohi[1] is not None:
        out += f" [{100 * lohi[0]:.{d}f}, {100 * lohi[1]:.{d}f}]"
    return out


def met(ok) -> str:
    return "-" if ok is None else ("met" if ok else "not met")


def yes(b) -> str:
    return "-" if b is None else ("yes" if b else "no")


def table(head: list[str] | str, rows: list[list]) -> str:
    """A markdown table; ``head`` its column titles, or one string of them joined by " | "."""
    if isinstance(head, str):
        head = head.split(" | ")

    def cell(c) -> str:
        return str(c).replace("|", "\\|")

    lines = ["| " + " | ".join(map(cell, head)) + " |", "|" + "---|" * len(head)]
    lines += ["| " + " | ".join(map(cell, r)) + " |" for r in rows]
    return "\n".join(lines)


def by_number(d: dict) -> list[str]:
    """The keys of ``d`` in numeric order where they are numbers, else in the file's order."""
    keys = list(d)
    try:
        return sorted(keys, key=float)
    except (TypeError, ValueError):
        return keys


def para(*parts: str) -> str:
    return " ".join(p for p in parts if p)


def repo_path(p: str | None) -> str:
    """A path the JSON recorded, relative to the repository where it names one of its folders."""
    if not p:
        return "-"
    for folder in ("config/", "runs/", "bench/"):
        i = p.find("/" + folder)
        if p.startswith("/") and i >= 0:
            return p[i + 1 :]
    return p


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


# ---------------------------------------------------------------- scale
def scale(out: dict) -> str:
    """bench/scale.py's result: how the tracker, the decisions, the simulator, memory and the
    fan-out grow."""
    t = out.get("targets", {})
    parts = []
    tr = out.get("tracker")
    if tr:
        fit = tr["fit_ms_vs_entity_particles"]
        at = next((k for k in tr if k.startswith("ms_at_")), None)
        ents, _, parts_n = (at or "ms_at_-x-")[len("ms_at_") :].partition("x")
        target = t.get(f"tracker_ms_per_update_{ents}x{parts_n}")
        meets = next((v for k, v in tr.items() if k.startswith("meets_")), None)
        rate = "" if not target else f", the {num(1000 / target, 0)} Hz update"
        parts.append(
            "**Tracker update, one core**: "
            f"{num(tr.get(at))} ms at {ents} entities × {parts_n} particles (target under "
            f"{num(target, 0)} ms{rate}: **{met(meets)}**); "
            f"linear in entities × particles, {num(1000 * fit['slope'], 2)} µs a particle "
            f"(R² {num(fit['r2'], 3)}); the fit reaches the budget at about "
            f"{num(tr['max_entity_particles_at_2hz'], 0)} entity-particles.\n\n"
            + table(
                ["regions", "entities", "particles", "median, ms", "p95, ms"],
                [
                    [
                        g["regions"],
                        g["entities"],
                        g["particles"],
                        num(g["median_ms"], 2),
                        num(g["p95_ms"], 2),
                    ]
                    for g in tr["grid"] + tr.get("by_regions", [])
                ],
            )  # fmt: skip
        )
    dc = out.get("decisions")
    if dc:
        cells = dc["cells"].values()
        tasks = sorted({c["tasks"] for c in cells})
        keys = []
        for c in cells:
            if (c["policy"], c["regions"]) not in keys:
                keys.append((c["policy"], c["regions"]))
        by = {(c["policy"], c["regions"], c["tasks"]): c for c in cells}
        rows = [
            [p, r] + [num(by[(p, r, n)]["p95_ms"], 2) if (p, r, n) in by else "-" for n in tasks]
            for p, r in keys
        ]
        at = next((k for k in dc if k.startswith("sarsa_p95_ms_")), "")
        m = re.fullmatch(r"sarsa_p95_ms_(\d+)_tasks_(\d+)_regions", at)
        value = dc.get(at)
        target = t.get(at.replace("sarsa_p95_ms_", "sarsa_decide_p95_ms_"))
        point = (
            f": Smoothed Sarsa at {m[1]} open tasks in {m[2]} regions {num(value, 2)} ms "
            f"(target under {num(target, 0)} ms: "
            f"**{met(None if value is None or target is None else value < target)}**)"
            if m
            else ""
        )
        parts.append(
            "**Decision time, p95** (ms; "
            f"{dc['settings'].get('seeds')} seeds per cell; POUCT at "
            f"{dc['settings'].get('pouct_budget_s')} s a decision)" + point + ".\n\n"
            + table(["policy", "regions"]
                    + [f"{n} task{'s' if n != 1 else ''}" for n in tasks], rows)
        )  # fmt: skip
    sim = out.get("sim")
    if sim:
        parts.append(
            f"**Headless simulator, one core** ({num(sim['settings'].get('sim_s'), 0)} sim s "
            "a run):\n\n"
            + table(
                ["regions", "entities", "physics step, ms", "depth scan, ms", "sim s per wall s"],
                [
                    [
                        r["regions"],
                        r["entities"],
                        num(r["step_ms"], 3),
                        num(r["scan_ms"], 3),
                        num(r["sim_s_per_wall_s"]),
                    ]
                    for r in sim["rows"]
                ],
            )  # fmt: skip
        )
    mem = out.get("memory")
    if mem:
        nodes = sorted({k for r in mem["rows"] for k in r["peak_rss_mb"]})
        parts.append(
            f"**Node memory, peak RSS, MB** ({num(mem['settings'].get('duration_s'), 0)} sim "
            f"s at real-time factor {mem['settings'].get('rtf')}):\n\n"
            + table(
                ["office", "exit"] + nodes,
                [
                    [r["office"], r["exit"]] + [num(r["peak_rss_mb"].get(k), 0) for k in nodes]
                    for r in mem["rows"]
                ],
            )  # fmt: skip
        )
    fo = out.get("fanout")
    if fo:
        parts.append(
            f"**Fan-out** ({fo['settings'].get('episodes')} episodes, the median of "
            f"{fo['settings'].get('repeats')} sweeps): the same results on every arm: "
            f"**{yes(fo.get('same_results_every_arm'))}**; Ray's cost an episode "
            + ", ".join(
                f"{num(v, 0)} ms ({k} worker{'s' if str(k) != '1' else ''})"
                for k, v in fo.get("ray_overhead_ms_per_episode", {}).items()
            )
            + f", across a cluster {num(fo.get('cluster_overhead_ms_per_episode'), 0)} ms.\n\n"
            + table(
                "arm | workers | start, s | sweep, s | episodes a second | compute an episode, s",
                [
                    [
                        k,
                        a["workers"],
                        num(a["start_s"], 2),
                        num(a["sweep_s"], 2),
                        num(a["episodes_per_s"], 2),
                        num(a["episode_compute_s"], 2),
                    ]
                    for k, a in fo["arms"].items()
                ],
            )  # fmt: skip
        )
    return "\n\n".join(parts)


# ---------------------------------------------------------------- sim_speed
def sim_speed(out: dict) -> str:
    """bench/sim_speed.py's result: headless sim speed, and the rate the nodes sustain."""
    t = out.get("targets", {})
    h = out["headless"]
    parts = [
        f"**Headless, one core**: {num(h['sim_s_per_wall_s'])} sim s per wall s, the median of "
        f"{len(h['runs'])} runs (target at least {num(t.get('headless_min'), 0)}: "
        f"**{met(h['sim_s_per_wall_s'] >= t['headless_min']) if 'headless_min' in t else '-'}**)."
        "\n\n"
        + table(
            ["sim s", "wall s", "sim s per wall s", "commands", "distance, m"],
            [[num(r["sim_s"], 0), num(r["wall_s"], 2), num(r["sim_s_per_wall_s"]),
              r["commands"], num(r["distance_m"], 0)] for r in h["runs"]],
        )
    ]  # fmt: skip
    rows = []
    for r in out.get("dds", []):
        rows.append([
            "unpaced" if not r["target"] else num(r["target"], 0), num(r["achieved"]),
            num(r["achieved_min_10s"]),
            f"{r['observations_published']} / {r['depth_scans_published']}",
            f"{r['observations_seen']} / {r['depth_scans_seen']} of {r['depth_scans_expected']}",
            yes(r["kept_up"]), r["exit_code"],
        ])  # fmt: skip
    sustained = out.get("dds_sustained_rtf")
    dds_ok = None if sustained is None or "dds_min" not in t else sustained >= t["dds_min"]
    parts.append(
        "**Over DDS** (the simulator and the observation node; counts are the nodes' own "
        "published messages, beside what an outside probe saw in the steady window): the "
        f"real-time factor sustained {num(sustained)} (target at least "
        f"{num(t.get('dds_min'), 0)}: "
        f"**{met(dds_ok)}**"
        f"), unpaced {num(out.get('dds_unpaced_rtf'))}.\n\n"
        + table(
            ["requested rtf", "achieved", "lowest over 10 s",
             "observations / depth scans published", "probe: observations / depth scans seen",
             "kept up", "exit"],
            rows,
        )
    )  # fmt: skip
    return "\n\n".join(parts)


# ---------------------------------------------------------------- smoothing_lag
def smoothing_lag(out: dict) -> str:
    """bench/smoothing_lag.py's result: the tracker's cost of a smoothing lag."""
    rows = [
        [r["particles_per_entity"], r["lag_updates"], num(r["lag_s"]), r["entities"],
         num(r["ancestry_mb"], 2), num(r["ms_per_update"], 2), num(r["ms_per_update_p95"], 2),
         num(r["ms_per_smoothed_at_query"], 3)]
        for r in out["results"].values()
    ]  # fmt: skip
    return (
        f"{out.get('updates')} updates a run, one core:\n\n"
        + table(
            ["particles per entity", "lag, updates", "lag, s", "entities", "ancestry, MB",
             "ms per update", "p95, ms", "smoothed query, ms"],
            rows,
        )
    )  # fmt: skip


# ---------------------------------------------------------------- tracker
def tracker(out: dict) -> str:
    """bench/tracker.py's result: speed, latency, accuracy and smoothing of the filters."""
    t = out.get("targets", {})
    parts = []
    sp = out.get("speed")
    if sp:
        target = t.get("particle_updates_per_s")
        rows = [
            [f, s["entities"], s["particles_per_entity"], s["updates"], num(s["ms_per_update"], 2),
             f"{num(s['particle_updates_per_s'] / 1e6, 2)} M"]
            for f, s in sp.items()
        ]  # fmt: skip
        ok = None
        if target is not None and "region" in sp:
            ok = sp["region"]["particle_updates_per_s"] >= target
        parts.append(
            "**Speed, one core**, the observation likelihoods included"
            + (
                f" (target at least {num(target / 1e6, 1)} M particle updates a second with "
                f"the region filter: **{met(ok)}**)"
                if target is not None
                else ""
            )
            + ":\n\n"
            + table(
                "filter | entities | particles per entity | updates | ms per update | particle "
                "updates a second",
                rows,
            )  # fmt: skip
        )
    la = out.get("latency")
    if la:
        parts.append(
            "**Latency** of the tracker node in the running graph, `/observations` → "
            f"`/beliefs` ({num(la['sim_s'], 0)} sim s, {la['pairs']} pairs of "
            f"{la['observations']} observations): median {num(la['median_ms'])} ms, p95 "
            f"{num(la['p95_ms'])} ms, max {num(la['max_ms'])} ms; exit {la['exit_code']}."
        )
    ac = out.get("accuracy")
    if ac:
        counts = sorted({k.rsplit("_", 1)[1] for k in ac["trackers"]}, key=int)
        rows = []
        for c in counts:
            r, b = ac["trackers"].get(f"region_{c}"), ac["trackers"].get(f"bootstrap_{c}")
            d = ac["region_minus_bootstrap"].get(c, {})
            rows.append([
                c, f"{pm(r['log_loss'])} / {pm(r['top1'])}" if r else "-",
                f"{pm(b['log_loss'])} / {pm(b['top1'])}" if b else "-",
                f"**{pm(d.get('log_loss'))}** / {pm(d.get('top1'))}" if d else "-",
                f"{pm(r['never_seen']['log_loss'])} / {pm(b['never_seen']['log_loss'])}"
                if r and b and "never_seen" in r else "-",
            ])  # fmt: skip
        parts.append(
            f"**Accuracy**: {len(ac['seeds'])} seeded runs × {num(ac['duration_s'], 0)} sim s, "
            f"{ac['entities']} entities, people {ac['lively_power']}× as lively as shipped, "
            f"{ac['updates_per_run']} updates a run, both filters fed the same observations; "
            "log loss of the true region and top-1 accuracy, mean ± standard error over "
            "seeds:\n\n"
            + table(
                "particles | region: log loss / top-1 | bootstrap: log loss / top-1 | region − "
                "bootstrap, paired: log loss / top-1 | never seen: log loss, region / bootstrap",
                rows,
            )  # fmt: skip
        )
        bins, rows = None, []
        for c in counts:
            d = ac["region_minus_bootstrap"].get(c, {})
            bs = d.get("by_since_seen", [])
            if bins is None:
                bins = [b["since_s"] for b in bs]
            rows.append([c] + [pm(b["log_loss"]) for b in bs])
        if bins:
            region = ac["trackers"].get(f"region_{counts[0]}", {})
            n_bins = [b.get("n") for b in region.get("by_since_seen", [])]
            head = [
                f"{num(lo, 0)}–{num(hi, 0) if hi is not None else '∞'} s"
                + (f" ({n_bins[i]})" if i < len(n_bins) else "")
                for i, (lo, hi) in enumerate(bins)
            ]
            parts.append(
                "Region − bootstrap log loss, paired, by time since the entity was last seen "
                "(entity-updates in each bin, region filter, in brackets):\n\n"
                + table(["particles"] + head, rows)
            )
    sm = out.get("smoothing")
    if sm:
        rows = []
        for live in by_number(sm["by_liveliness"]):
            for f, e in sm["by_liveliness"][live].items():
                a, p = e["all"], e["people"]
                rows.append([
                    f"{live}×", f,
                    f"{num(a['filtered']['mean'], 3)} → {num(a['smoothed']['mean'], 3)}",
                    f"{pm(a['gain'])} ({a['smoothing_won']} / {a['seeds']})",
                    f"{pm(p['gain'])} ({p['smoothing_won']} / {p['seeds']})",
                ])  # fmt: skip
        parts.append(
            f"**Fixed-lag smoothing** at {sm['lag_updates']} updates, "
            f"{sm['particles_per_entity']} particles, {len(sm['seeds'])} seeds × "
            f"{num(sm['duration_s'], 0)} sim s, {sm.get('label', '')}: the smoothed marginal "
            "against the filtered one about the same update, log loss, paired per seed (a "
            "positive gain favours smoothing):\n\n"
            + table(
                "people as lively as | filter | every entity: filtered → smoothed | every "
                "entity: gain (seeds won) | people only: gain (seeds won)",
                rows,
            )  # fmt: skip
        )
    return "\n\n".join(parts)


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


# ---------------------------------------------------------------- bags
def bags(out: dict) -> str:
    """bench/bags.py's result: the recorder's throughput and the player's timing."""
    parts = []
    for key, title in (("recorder_small", "small"), ("recorder_large", "large")):
        rows = out.get(key)
        if not rows:
            continue
        parts.append(
            f"**Recorder, {title} messages** ({rows[0]['message_bytes']} bytes):\n\n"
            + table(
                ["requested, msg/s", "achieved, msg/s", "MB/s", "sent", "recorded", "lost"],
                [
                    [
                        r["requested_msgs_per_s"],
                        num(r["achieved_msgs_per_s"], 0),
                        num(r["mb_per_s"]),
                        r["sent"],
                        r["recorded"],
                        r["lost"],
                    ]
                    for r in rows
                ],
            )  # fmt: skip
        )
    s = out.get("sustained_no_loss")
    if s:
        parts.append(
            "Sustained with none lost: small messages "
            f"{num(s['small_msgs_per_s'], 0)} msg/s ({num(s['small_mb_per_s'])} MB/s), large "
            f"{num(s['large_msgs_per_s'], 0)} msg/s ({num(s['large_mb_per_s'])} MB/s)."
        )
    pl = out.get("player")
    if pl:
        rows = []
        for rate in by_number(pl):
            p = pl[rate]
            e = p["timing_error_ms"]
            rows.append([num(p["rate"], 0), p["messages"], num(e["mean"], 2),
                         num(e["median"], 2), num(e["p95"], 2), num(e["p99"], 2),
                         num(e["max"], 2)])  # fmt: skip
        first = pl[by_number(pl)[0]]["published"]
        parts.append(
            "**Player**, lateness against the recorded log time, ms:\n\n"
            + table(["rate", "messages", "mean", "median", "p95", "p99", "max"], rows)
            + "\n\nMessages played per topic: "
            + ", ".join(f"`{k}` {first[k]}" for k in sorted(first))
            + "."
        )
    return "\n\n".join(parts)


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


# ---------------------------------------------------------------- the document
#: The tables of each kind of result: the JSON's "benchmark" key, or the file's stem.
RENDERERS = {
    "bags": bags,
    "birl": birl,
    "brs": brs,
    "delivery": delivery,
    "gap": gap,
    "learned_policy": learned_policy,
    "learning": learning,
    "pouct_rollouts": pouct_rollouts,
    "scale": scale,
    "sim_speed": sim_speed,
    "smoothed_rl": smoothed_rl,
    "smoothing_lag": smoothing_lag,
    "tracker": tracker,
    "train_learned_curve": train_learned_curve,
    "transfer": transfer,
}

#: What each result measures and against what (static; no figures).
DESCRIPTIONS = {
    "bags": "The bag recorder (`./errand bag record`) against a publisher on the same machine, "
    "with small (laser-scan sized) and large messages over reliable QoS, and the player's "
    "timing against the recorded log times. The reference is the offered load: every message "
    "sent should reach the bag.",
    "birl": "Bayesian IRL (thesis ch. 2): PolicyWalk against GridWalk in MDP solves and time; "
    "BIRL against LP IRL in reward and policy loss (Fig. 2.5 / 2.6); the sampled posterior "
    "against the exact one (Fig. 2.7 / 2.8); priors on the adventure games (Fig. 2.9); and "
    "whether the chains mixed (R-hat).",
    "brs": "Bayesian Reward Shaping (thesis ch. 4): Q-learning on the BRS-shaped reward against "
    "the original reward and potential-based shaping (Fig. 4.3, on random MDPs and on the "
    "thesis' gridworld), the knowledge prior against unshaped Q-learning on the Banana and "
    "Flashlight games (Fig. 4.6), and Smoothed Sarsa on the delivery task with and without the "
    "shipped BRS reward.",
    "delivery": "The manual policy (thesis 7.5.2) over the region-based filter against the "
    "bootstrap filter on the same seeded scenarios (Fig. 7.5), the outcomes of its actions and "
    "episodes a second on one core; and the shipped Smoothed Sarsa weights against the manual "
    "policy (Table 7.2) in the shipped offices, in an office no training drew and on the "
    "thesis' example.",
    "delivery_references": "The seeded scenarios of Fig. 7.5 with the references: the manual "
    "policy, the shipped Smoothed Sarsa weights, POUCT at two budgets a decision and the "
    "ground-truth oracle, each policy's share of the oracle's gap, (manual − policy) / "
    "(manual − oracle).",
    "gap": "The oracle's gap in two halves: knowing where (the ground truth, served in the "
    "manual policy's task order) and the best order on the beliefs (exact search over task "
    "orders on the tracker's most likely regions), beside the shipped Smoothed Sarsa weights; "
    "each as a share of the manual → oracle gap.",
    "learned_policy": "The shipped Smoothed Sarsa weights against the manual policy and the "
    "ground-truth oracle, in the shipped offices and in generated offices no training drew, "
    "against the targets the JSON states: the share of the oracle's gap, failed acts no more "
    "than manual's, decision latency.",
    "learned_policy_act05": "The shipped weights with a firm-belief gate "
    "(`config/policy/act05.yaml`: a pick-up or delivery is a candidate only where the filtered "
    "belief in the entity's region reaches the manual policy's own threshold, or where the "
    "robot stands), beside the shipped weights on the same scenarios.",
    "learned_policy_centred": "The shipped weights retrained in the centred Q form "
    "(`config/policy/centred.yaml`: a value part over the mean of the decision's candidates' "
    "features and a ranking part over each candidate's difference from it), beside the shipped "
    "weights on the same scenarios.",
    "learned_policy_failcost": "The shipped weights retrained with a price on failed acts "
    "(`config/policy/failcost.yaml`, `./errand train policy --fail-cost`), beside the shipped "
    "weights on the same scenarios.",
    "learned_policy_route": "The shipped weights retrained with the belief-route features "
    "(`config/policy/route.yaml`), beside the shipped weights on the same scenarios.",
    "learned_policy_v2": "The shipped weights deciding on the smoothed belief "
    "(`state_mode: belief`) instead of its most likely state, beside the shipped weights, in "
    "the shipped offices.",
    "learning": "Smoothed Sarsa (backups delayed k decisions, on the most likely smoothed "
    "state) against plain Sarsa (no delay) and against the smoothed belief as the state: three "
    "training runs of the same seed and episodes, their curves on the trainer's evaluation "
    "scenarios, and their final weights and the manual policy on fresh scenarios, paired.",
    "pouct_rollouts": "POUCT's rollouts by the manual rule on the belief and the history's "
    "sightings (`pouct.rollout: belief`) against the same rule on the simulated state, which "
    "knows where everything is; beside the manual policy and the oracle.",
    "scale": "How each cost grows: the tracker's update with entities, particles and regions; "
    "the manual, Smoothed Sarsa and POUCT decisions with open tasks and regions; the headless "
    "simulator; the nodes' peak memory; episodes a second on local processes and on Ray "
    "(docs/scale.md says what each means for the graph). The targets are the JSON's.",
    "sim_speed": "The headless simulator's sim seconds per wall second on one core (laser, "
    "depth camera and ground truth on, the robot driving), and the real-time factor the "
    "simulator and observation nodes sustain over DDS with every depth scan turned into an "
    "observation, against the JSON's targets.",
    "smoothed_rl": "Smoothed RL on the thesis' problems with known answers (ch. 5 and 6): "
    "distance to Q* of Q-learning on the filtered most likely state against Smoothed "
    "Q-learning and μ-smoothing (Fig. 6.1 / 6.3 / 6.4); belief-space against AMDP Q-learning "
    "under biased sensors (Tables 6.1 / 6.2); the AMDP value bound (Theorem 5.2); Delayed "
    "Mountain Car (Fig. 6.7) on our tiles, with an eligibility trace, and as section 6.4 ran "
    "it; and k- against μ-smoothing on the delivery task.",
    "smoothing_lag": "The tracker's cost of keeping region ancestry for fixed-lag smoothing: "
    "memory and time per update at each lag and particle count, and the cost of a smoothed "
    "query, on one core with the default office's entities.",
    "tracker": "The region-based particle filter (thesis 7.4) against the bootstrap filter: "
    "particle updates a second, the tracker node's latency in the running graph, log loss and "
    "top-1 accuracy of the true region over seeded runs, and fixed-lag smoothing against "
    "filtering.",
    "train_learned_curve": "The training curve of the shipped weights "
    "(`config/policy/learned.yaml`, the trainer's `curve.json`): greedy evaluations on the "
    "trainer's scenarios every so many episodes, against the manual policy on the same "
    "scenarios.",
    "transfer": "The shipped Smoothed Sarsa weights in the node graph (`./run.sh`, every node) "
    "against the same seeded scenarios headless: total completion time, paired, and the "
    "policy node's decision latency, against the JSON's targets.",
    "transfer_pouct": "POUCT on a wall-time budget a decision in the node graph against the "
    "same seeded scenarios headless (each decision's wall time charged to the sim clock): "
    "total completion time, paired, and decision latency.",
    "transfer_pouct_sims": "POUCT on a simulation budget a decision (its randomness drawn from "
    "the seed and the decision's index) in the node graph against the same scenarios headless, "
    "each headless episode run twice to measure headless against itself.",
}
GENERIC = "A result file with no renderer of its own: its figures are in the JSON."

#: The table of contents' line of each result (static).
TITLES = {
    "bags": "the bag recorder's throughput and the player's timing",
    "birl": "Bayesian IRL: PolicyWalk's cost, BIRL against LP IRL, priors, mixing (ch. 2)",
    "brs": "Bayesian Reward Shaping: random MDPs, the knowledge prior, the delivery task (ch. 4)",
    "delivery": "region against bootstrap filter (Fig. 7.5), learned against manual (Table 7.2)",
    "delivery_references": "manual, Smoothed Sarsa, POUCT and the oracle on the same scenarios",
    "gap": "the oracle's gap in two halves: knowing where, and the order",
    "learned_policy": "the shipped weights against manual and the oracle, shipped and unseen "
    "offices",
    "learned_policy_act05": "the shipped weights with a firm-belief gate",
    "learned_policy_centred": "the shipped weights retrained in the centred Q form",
    "learned_policy_failcost": "the shipped weights retrained with a price on failed acts",
    "learned_policy_route": "the shipped weights retrained with the belief-route features",
    "learned_policy_v2": "the shipped weights deciding on the belief",
    "learning": "Smoothed Sarsa against plain Sarsa and the belief as the state",
    "pouct_rollouts": "POUCT's rollouts on the state or on the belief",
    "scale": "how the tracker, decisions, simulator, memory and fan-out grow",
    "sim_speed": "the simulator's speed, headless and over DDS",
    "smoothed_rl": "Smoothed RL on the thesis' problems (ch. 5 and 6) and the delivery task",
    "smoothing_lag": "the tracker's cost of a smoothing lag",
    "tracker": "region against bootstrap filter: speed, latency, accuracy, smoothing",
    "train_learned_curve": "the training curve of the shipped weights",
    "transfer": "the learned policy in the node graph against headless",
    "transfer_pouct": "POUCT in the node graph against headless, on wall time",
    "transfer_pouct_sims": "POUCT in the node graph against headless, on a simulation budget",
}


def kind(stem: str, data: dict) -> str:
    """Which renderer a result file takes: its stem's, else its ``benchmark`` key's."""
    if stem in RENDERERS:
        return stem
    return data.get("benchmark") or stem


def header(stem: str, data: dict, results_dir: Path | None = None) -> str:
    """The lines under a section's heading: what it is, the command, when, where, the plot."""
    k = kind(stem, data)
    lines = [DESCRIPTIONS.get(stem) or DESCRIPTIONS.get(k) or GENERIC, ""]
    cmd = data.get("command")
    if cmd:
        line = f"- Command: `{cmd.strip()}`"
        if "--parts" in cmd:
            line += (" (the file is assembled part by part; this is the last command that "
                     "wrote it)")  # fmt: skip
        lines.append(line)
    else:
        script = f"bench/{data['benchmark']}.py" if data.get("benchmark") else None
        if script and (ROOT / script).is_file():
            lines.append(f"- Command: none recorded in the JSON; it is written by `{script}`.")
        else:
            lines.append("- Command: none recorded in the JSON.")
    m = data.get("machine")
    if data.get("date") or m:
        where = []
        if m:
            if m.get("cpus"):
                where.append(f"{m['cpus']} CPUs")
            if m.get("python"):
                where.append(f"Python {m['python']}")
            if m.get("platform"):
                where.append(m["platform"])
        lines.append(
            f"- Date: {data.get('date', '-')}; machine: " + (", ".join(where) or "-") + "."
        )
    else:
        lines.append("- Date and machine: not recorded in the JSON.")
    short = data.get("short_of_full")
    if short:
        lines.append(f"- Short of the bench's full settings: {', '.join(short)}.")
    if results_dir is not None and (Path(results_dir) / f"{stem}.png").is_file():
        lines.append(f"- Plot: [{stem}.png](../bench/results/{stem}.png)")
    return "\n".join(lines)


def render_section(stem: str, data: dict, results_dir: Path | None = RESULTS) -> str:
    """One section of docs/results.md: its heading, header and tables."""
    body = header(stem, data, results_dir)
    fn = RENDERERS.get(kind(stem, data))
    tables = fn(data) if fn else ""
    return f"## {stem}\n\n{body}\n" + (f"\n{tables}\n" if tables else "")


def render(results_dir: Path = RESULTS) -> str:
    """The whole of docs/results.md from the summaries in ``results_dir``."""
    data = load(results_dir)
    top = [
        "# Benchmark results",
        "",
        f"Generated by `{COMMAND}` from the committed `bench/results/*.json`: do not edit by "
        f"hand; rerun the command after a benchmark writes its JSON (`{COMMAND} --check` says "
        "whether this file and the README's table are current). Each section is one result "
        "file: what it measures and against what, the command that wrote it, when and on what "
        "machine, its plot and its tables. Intervals are the JSON's 95 % intervals (over seeds "
        "or pairs; shares of the oracle's gap have bootstrap intervals); where a JSON gives a "
        "standard error only, it is written mean ± standard error. The row data beside the "
        "summaries (`*.jsonl`, `*.jsonl.gz`, `*.checkpoint.*`) is not reported here.",
        "",
        "## Contents",
        "",
    ]
    for stem, d in data.items():
        title = TITLES.get(stem) or TITLES.get(kind(stem, d)) or "no renderer of its own"
        top.append(f"- [{stem}](#{stem}): {title}")
    sections = [render_section(stem, d, results_dir) for stem, d in data.items()]
    return "\n".join(top) + "\n\n" + "\n".join(sections)


# ---------------------------------------------------------------- the README's table
def _fig75(d, office, n):
    e = d["fig_7_5"][office][n]
    return (
        f"{ci(e['bootstrap_minus_region_s'], 1)} s; with both finished "
        f"{ci(e['bootstrap_minus_region_s_both_finished'], 1)} s ({e['pairs']} pairs)"
    )


def _table72(d, office, n):
    e = d["table_7_2"][office][n]
    lo, hi = e["sarsa_faster_pct_ci95"]
    return f"{num(e['sarsa_faster_pct'])} % [{num(lo)}, {num(hi)}] ({e['pairs']} pairs)"


def _share(d, office, n, arm):
    e = d["references"][office][n][arm]
    return f"{pct(e['share_captured'], e['share_ci95'])} ({e['pairs']} pairs)"


def _tracker(d, particles):
    e = d["accuracy"]["region_minus_bootstrap"][particles]["log_loss"]
    return f"{pm(e)} (mean ± s.e., {e['n']} seeds)"


def _birl(d, expert, n):
    s = d["fig25"]["summary"][f"{expert}/{n}"]
    return (
        f"BIRL {ci(s['birl_reward_loss'], 2)} against LP IRL {ci(s['lp_reward_loss'], 2)} "
        f"({s['seeds']} seeds)"
    )


def _brs(d):
    g = d["fig46"]
    return (
        "; ".join(
            f"{game} {pct(v['knowledge_reduction']['mean'], v['knowledge_reduction']['ci95'])}"
            for game, v in g.items()
        )
        + f" ({next(iter(g.values()))['knowledge_reduction']['n']} seeds)"
    )


def _smoothed_q(d, theta, method):
    e = d["curves"]["final_minus_mls"]["max"]["confounded"][theta][method]
    return f"{ci(e, 3)} ({e['n']} seeds)"


def _tables61(d):
    t = d["tables"]
    e = t["amdp_minus_belief_spread"]
    return f"{ci(e, 3)} ({e['n']} pairs; AMDP smaller: {met(t['target_met'])})"


def _sim_speed(d):
    h, t = d["headless"], d.get("targets", {})
    ok = h["sim_s_per_wall_s"] >= t["headless_min"] if "headless_min" in t else None
    return (
        f"{num(h['sim_s_per_wall_s'])} sim s per wall s (median of {len(h['runs'])} runs; "
        f"target at least {num(t.get('headless_min'), 0)}: {met(ok)})"
    )


#: The headline rows: what (formatted with the selectors), the result file, the bench's part
#: that writes it (where the file is assembled part by part), its figure, the selectors.
HEADLINES = [
    ("Fig. 7.5: bootstrap − region filter, total completion, paired, {office} office, n = {n}",
     "delivery", None, _fig75, {"office": "default", "n": "10"}),
    ("Table 7.2: Smoothed Sarsa faster than the manual policy, {office} office, n = {n}",
     "delivery", None, _table72, {"office": "default", "n": "10"}),
    ("Share of the manual → oracle gap captured by Smoothed Sarsa (`{arm}`), {office} office, "
     "n = {n}", "delivery_references", None, _share,
     {"office": "default", "n": "10", "arm": "sarsa"}),
    ("Share of the manual → oracle gap captured by POUCT (`{arm}`), {office} office, n = {n}",
     "delivery_references", None, _share, {"office": "default", "n": "10", "arm": "pouct@1s"}),
    ("Tracker: region − bootstrap filter log loss of the true region, {particles} particles",
     "tracker", None, _tracker, {"particles": "100"}),
    ("BIRL against LP IRL (Fig. 2.5): reward loss, {expert} expert, N = {n}", "birl", None,
     _birl, {"expert": "k_step", "n": "300"}),
    ("BRS knowledge prior (Fig. 4.6): fewer Q-learning steps to converge than unshaped", "brs",
     None, _brs, {}),
    ("Smoothed Q-learning ({method}) − Q-learning on the most likely state (Fig. 6.3): final "
     "max |Q − Q*|, confounded problem, θ = {theta}", "smoothed_rl", "curves", _smoothed_q,
     {"theta": "0.9", "method": "k2"}),
    ("Tables 6.1 / 6.2: AMDP − belief-space Q-learning, spread over the test models",
     "smoothed_rl", "tables", _tables61, {}),
    ("Headless simulator speed, one core", "sim_speed", None, _sim_speed, {}),
]  # fmt: skip


#: How the headline rows show their selectors.
SHOWN = {**EXPERTS, **CURVE_LABELS}


def command_of(data: dict, part: str | None = None) -> str:
    """The command that wrote a result file, as the README's table shows it."""
    cmd = (data.get("command") or "").strip()
    bench = data.get("benchmark")
    if cmd and "--parts" in cmd and part and bench:
        return f"`python bench/{bench}.py --parts {part}`"
    if cmd:
        return f"`{cmd}`"
    if bench:
        return f"`bench/{bench}.py` (no command line recorded)"
    return "(none recorded)"


def headline(results_dir: Path = RESULTS) -> str:
    """The README's table of headline results (the lines between its markers)."""
    data = load(results_dir)
    rows = []
    for what, stem, part, fn, sel in HEADLINES:
        d = data.get(stem)
        if d is None:
            continue
        shown = {k: SHOWN.get(v, v) for k, v in sel.items()}
        rows.append([what.format(**shown), fn(d, **sel), command_of(d, part),
                     f"[{stem}](docs/results.md#{stem})"])  # fmt: skip
    return (
        f"Generated by `{COMMAND}` from `bench/results/*.json`: mean [95 % interval] unless "
        "the row says otherwise; every benchmark's full report is in "
        "[docs/results.md](docs/results.md).\n\n"
        + table(["result", "measured", "command", "details"], rows)
    )


# ---------------------------------------------------------------- main
def readme_with(readme: str, block: str) -> str:
    """``readme`` with the lines between its markers replaced by ``block``."""
    lines = readme.split("\n")
    try:
        i = lines.index(BEGIN)
        j = lines.index(END, i)
    except ValueError:
        raise SystemExit(f"README: the lines {BEGIN} and {END} are missing") from None
    return "\n".join(lines[: i + 1] + block.split("\n") + lines[j:])


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="python -m errand_lab.report", description=__doc__.split(
        "\n\n")[0])  # fmt: skip
    ap.add_argument("--results", type=Path, default=RESULTS, help="the result files' folder")
    ap.add_argument("--docs", type=Path, default=DOCS, help="the report written")
    ap.add_argument("--readme", type=Path, default=README, help="the README whose block is set")
    ap.add_argument(
        "--check", action="store_true", help="write nothing; exit 1 where either file is stale"
    )
    a = ap.parse_args(argv)
    doc = render(a.results)
    readme_old = a.readme.read_text() if a.readme.is_file() else ""
    readme_new = readme_with(readme_old, headline(a.results))
    stale = []
    if not a.docs.is_file() or a.docs.read_text() != doc:
        stale.append(a.docs)
    if readme_old != readme_new:
        stale.append(a.readme)
    if a.check:
        for p in stale:
            print(f"{p}: differs from what `{COMMAND}` generates; run it", file=sys.stderr)
        return 1 if stale else 0
    if a.docs in stale:
        a.docs.parent.mkdir(parents=True, exist_ok=True)
        a.docs.write_text(doc)
    if a.readme in stale:
        a.readme.write_text(readme_new)
    for p in stale:
        print(f"wrote {p}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
