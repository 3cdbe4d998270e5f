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

The tables of each family of benchmarks are a module of their own (policy_results,
system_results, reward_results, smoothed_rl_results, over text's formatting); this module is the
document: which renderer a file gets, its header, the README's headline rows, the command line.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

from office_sim import CONFIG_DIR

from .policy_results import (
    ahead,
    calibration,
    ceiling,
    delivery,
    planners,
    gap,
    guided_unseen,
    learned_policy,
    learning,
    pouct_particles,
    pouct_rollouts,
    train_learned_curve,
    transfer,
)
from .reward_results import EXPERTS, birl, brs
from .smoothed_rl_results import CURVE_LABELS, smoothed_rl
from .system_results import (
    bags,
    fuzz,
    rerun_size,
    scale,
    sim_speed,
    smoothing_lag,
    soak,
    tracker,
)
from .text import ci, met, num, pct, pm, table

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


# ---------------------------------------------------------------- the document
#: The tables of each kind of result: the JSON's "benchmark" key, or the file's stem.
RENDERERS = {
    "ahead": ahead,
    "bags": bags,
    "calibration": calibration,
    "ceiling": ceiling,
    "planners": planners,
    "birl": birl,
    "brs": brs,
    "delivery": delivery,
    "fuzz": fuzz,
    "gap": gap,
    "guided_unseen": guided_unseen,
    "learned_policy": learned_policy,
    "learning": learning,
    "pouct_particles": pouct_particles,
    "pouct_rollouts": pouct_rollouts,
    "rerun_size": rerun_size,
    "scale": scale,
    "sim_speed": sim_speed,
    "smoothed_rl": smoothed_rl,
    "smoothing_lag": smoothing_lag,
    "soak": soak,
    "tracker": tracker,
    "train_learned_curve": train_learned_curve,
    "transfer": transfer,
}

#: What each result measures and against what (static; no figures).
DESCRIPTIONS = {
    "fuzz": "Every loader fed hostile inputs (errand_lab.fuzz, hypothesis, the same inputs each "
    "run): mutated office, scenario and MDP files, damaged bags, sequences of task requests. An "
    "input must load within range or be refused by the loader's own error naming the file and "
    "the key path (a damaged bag: its problems reported; a sequence of requests: refused when "
    "one of them was, each refusal checked against the queue's rules); any other exception is "
    "a failure.",
    "ahead": "Thinking while the robot acts: the guided planner and POUCT at the same charged "
    "budget, each with and without planning its next decision while the command runs (for the "
    "command's likeliest outcomes, re-checked when it ends), on the delivery sweep's scenarios; "
    "against manual, Smoothed Sarsa and each other, and the robot's standing time between "
    "commands.",
    "guided_unseen": "The guided planner, with and without thinking ahead, on the five "
    "generated offices no training run drew (bench/learned_policy.py's unseen offices), against "
    "the manual policy, Smoothed Sarsa (the shipped weights) and the oracle on the same seeds.",
    "ceiling": "The belief-space ceiling: the rollout planner and POUCT at large simulation "
    "budgets, their thinking not charged (the world waits), on the delivery sweep's scenarios; "
    "the best of them per cell, chosen on separate seeds, is the belief-space reference, "
    "reported against manual and the oracle, and Smoothed Sarsa is measured against it.",
    "planners": "The belief-space planners in the calibrated model against the manual policy, "
    "thinking charged to the sim clock as a robot would pay it: the rollout planner (Bertsekas' "
    "rollout over the manual policy), POUCT, and the guided planner (POUCT with the learned Q as "
    "its root's prior) with POUCT at its budget, with the shipped Smoothed Sarsa weights beside "
    "them, on the delivery sweep's scenarios. The reference for each is the manual policy on "
    "the same seeds, and the oracle for the share of the gap.",
    "calibration": "POUCT's model of the task (errand.policy.pouct) against the simulator: for "
    "every decision of the manual policy and of POUCT, what the model predicts of the chosen "
    "action (its duration, the chance a pick-up or delivery succeeds, the chance a move shows a "
    "needed entity) beside what the simulator then did. `calibration_before` is the model before "
    "its terms were fitted, on the same seeds; the terms were fitted on seeds 100-109.",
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
    "pouct_particles": "POUCT by the number of particles a decision's search starts from "
    "(states drawn from the tracker's beliefs), at one simulation budget, its thinking not "
    "charged, on the delivery sweep's scenarios; each count against the shipped one, paired, "
    "beside the manual policy and the oracle.",
    "pouct_rollouts": "POUCT's rollouts by the manual rule on the belief and the history's "
    "sightings (`pouct.rollout: belief`) against the same rule on the simulated state, which "
    "knows where everything is; beside the manual policy and the oracle.",
    "rerun_size": "What the Rerun bridge sends a viewer: a recording of the running graph read "
    "back from the .rrd (chunks, bytes, per sim second), with every belief update counted "
    "against the bag's, for the logger now and an earlier commit's; and the web viewer kept open "
    "on a long live run (its memory, its errors).",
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
    "soak": "The whole node graph for an hour of wall time at real-time factor 5, recording "
    "every topic, under work that does not run out: a client adds a task every 60 sim s and "
    "cancels one in five (half while pending, half while carried), and handed-over objects come "
    "back into the office (`--return-after`). Every node's RSS and CPU over time, every task's "
    "end, each recorded topic's loss and the decision latency, against the targets: every task "
    "ends, no node's RSS grows more than 10 MB after its first five minutes, no recorded topic "
    "loses a message, every five minutes' decision p95 within 2x the first five minutes'.",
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
    "transfer_rollout": "The rollout planner (0.5 s a decision, charged) in the node graph "
    "(`./run.sh --policy rollout`) against the same seeded scenarios headless at rtf 1: total "
    "completion time, paired, and the node's decision latency (its thinking).",
    "transfer_guided": "The guided planner (0.2 s a decision, charged; the shipped weights' "
    "learned Q as its prior) in the node graph (`./run.sh --policy guided`) against the same "
    "seeded scenarios headless at rtf 1: total completion time, paired, and the node's decision "
    "latency (its thinking).",
    "transfer_pouct_sims": "POUCT on a simulation budget a decision (its randomness drawn from "
    "the seed and the decision's index) in the node graph against the same scenarios headless, "
    "each headless episode run twice to measure headless against itself.",
}
GENERIC = "A result file with no renderer of its own: its figures are in the JSON."

#: The table of contents' line of each result (static).
TITLES = {
    "ahead": "thinking while the robot acts: the planners with and without it",
    "guided_unseen": "the guided planner on the unseen generated offices",
    "planners": "the rollout, POUCT and guided planners against manual, thinking charged",
    "ceiling": "the belief-space ceiling: the planners at large budgets, thinking free",
    "calibration": "the planner's model against the simulator (calibration)",
    "bags": "the bag recorder's throughput and the player's timing",
    "birl": "Bayesian IRL: PolicyWalk's cost, BIRL against LP IRL, priors, mixing (ch. 2)",
    "brs": "Bayesian Reward Shaping: random MDPs, the knowledge prior, the delivery task (ch. 4)",
    "delivery": "region against bootstrap filter (Fig. 7.5), learned against manual (Table 7.2)",
    "delivery_references": "manual, Smoothed Sarsa, POUCT and the oracle on the same scenarios",
    "fuzz": "every loader fed thousands of hostile inputs",
    "gap": "the oracle's gap in two halves: knowing where, and the order",
    "learned_policy": "the shipped weights against manual and the oracle, shipped and unseen "
    "offices",
    "learned_policy_act05": "the shipped weights with a firm-belief gate",
    "learned_policy_centred": "the shipped weights retrained in the centred Q form",
    "learned_policy_failcost": "the shipped weights retrained with a price on failed acts",
    "learned_policy_route": "the shipped weights retrained with the belief-route features",
    "learned_policy_v2": "the shipped weights deciding on the belief",
    "learning": "Smoothed Sarsa against plain Sarsa and the belief as the state",
    "pouct_particles": "POUCT by particle count, thinking free",
    "pouct_rollouts": "POUCT's rollouts on the state or on the belief",
    "rerun_size": "the Rerun recording's size and the web viewer over a long run",
    "scale": "how the tracker, decisions, simulator, memory and fan-out grow",
    "sim_speed": "the simulator's speed, headless and over DDS",
    "smoothed_rl": "Smoothed RL on the thesis' problems (ch. 5 and 6) and the delivery task",
    "smoothing_lag": "the tracker's cost of a smoothing lag",
    "tracker": "region against bootstrap filter: speed, latency, accuracy, smoothing",
    "train_learned_curve": "the training curve of the shipped weights",
    "transfer": "the learned policy in the node graph against headless",
    "transfer_pouct": "POUCT in the node graph against headless, on wall time",
    "transfer_pouct_sims": "POUCT in the node graph against headless, on a simulation budget",
    "transfer_rollout": "the rollout planner in the node graph against headless",
    "transfer_guided": "the guided planner in the node graph against headless",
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


def _planner(d, office, n, arm):
    e = d["cells"][f"{office}/{n}"][arm]
    share = pct(e["share_captured"], e["share_ci95"])
    return (f"{ci(e['manual_minus_s'], 1)} s faster than manual; {share} of the oracle's gap "
            f"({e['pairs']} pairs)")  # fmt: skip


def _ahead(d, arm, plain):
    cells = [c for c in d["cells"].values() if arm in c]
    worst = max(c[arm]["idle_ms_p95"] for c in cells)
    before = [c[plain]["decide_ms_p95"] for c in cells if plain in c]
    stood = [c[arm]["stood"] for c in cells]
    return (f"{num(worst, 0)} ms at p95 in the worst of {len(cells)} cells (without it: "
            f"{num(min(before), 0)}–{num(max(before), 0)} ms); {pct(min(stood))}–"
            f"{pct(max(stood))} of the plans made ahead stood")  # fmt: skip


def _reference(d, office, n):
    c = d["cells"][f"{office}/{n}"]
    e, s = c["arms"][c["reference"]], c.get("sarsa_share_of_reference_gap") or {}
    return (f"`{c['reference']}`: {pct(e['share_captured'], e['share_ci95'])} of the oracle's "
            f"gap ({e['pairs']} pairs); Smoothed Sarsa {pct(s.get('share'), s.get('share_ci95'))} "
            "of its lead over manual")  # fmt: skip


def _unseen(d, arm):
    v = d["verdict"][arm]
    return (f"faster than manual in {v['cells_faster_than_manual']} of {v['cells']} office × "
            f"size cells, than Smoothed Sarsa in {v['cells_faster_than_sarsa']} (paired means, "
            f"{d['config']['seeds']} seeds)")  # fmt: skip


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


def _transfer(d):
    pct, t = d["graph_vs_headless_pct"], d.get("targets", {})
    ok = abs(pct) <= t["graph_within_pct_of_headless"] if t else None
    return (
        f"graph − headless {ci(d['graph_minus_headless_s'], 1)} s ({pct:+.1f} %; within "
        f"{num(t.get('graph_within_pct_of_headless'), 0)} %: {met(ok)}); decision latency p95 "
        f"{num(d['latency_ms']['p95'])} ms ({d['graph_total_s']['n']} scenarios)"
    )


def _soak(d):
    s, t = d["segments"][0], d.get("targets", {})
    ok, tk = s["met"], s["tasks"]
    node, grew = max(((n, r["growth_mb"]) for n, r in s["rss_mb"].items()
                      if r["growth_mb"] is not None), key=lambda x: x[1])  # fmt: skip
    lost = sum(v for v in s["loss"]["recorder_lost"].values() if v)
    return (
        f"{tk['client_accepted']} tasks accepted, {len(tk['unended'])} left open (every task "
        f"ends: {met(ok['every_task_ends'])}); RSS growth at most {num(grew)} MB ({node}; "
        f"within {num(t.get('rss_growth_mb'), 0)} MB: {met(ok['rss_growth'])}); {lost} recorded "
        f"messages lost ({met(ok['no_recorded_loss'])}); decision p95 at most "
        f"{num(s['latency']['max_ratio'], 2)}x the first five minutes' ({met(ok['latency_p95'])})"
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
    ("The rollout planner (`{arm}`, thinking charged) against manual, {office} office, n = {n}",
     "planners", None, _planner, {"office": "default", "n": "8", "arm": "rollout@0.5s"}),
    ("POUCT (`{arm}`, thinking charged) against manual, {office} office, n = {n}",
     "planners", None, _planner, {"office": "default", "n": "8", "arm": "pouct@1s"}),
    ("The guided planner (`{arm}`, thinking charged) against manual, {office} office, n = {n}",
     "planners", None, _planner, {"office": "default", "n": "8", "arm": "guided@0.2s"}),
    ("Thinking while the robot acts (`{arm}`): the robot standing from a command's end to the "
     "next", "ahead", None, _ahead, {"arm": "guided@0.2s+ahead", "plain": "guided@0.2s"}),
    ("The guided planner (`{arm}`) on five unseen generated offices, n = 4 and 8",
     "guided_unseen", None, _unseen, {"arm": "guided@0.2s"}),
    ("The belief-space reference (best planner at a large budget, thinking free), {office} "
     "office, n = {n}", "ceiling", None, _reference, {"office": "default", "n": "8"}),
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
    ("The node graph against headless on the same scenarios (Smoothed Sarsa, rtf 10)",
     "transfer", None, _transfer, {}),
    ("Headless simulator speed, one core", "sim_speed", None, _sim_speed, {}),
    ("An hour of the node graph at rtf 5, recording, a task every 60 sim s, one in five "
     "cancelled", "soak", None, _soak, {}),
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
