"""The tables of the system benchmarks: how the cost grows, the simulator's speed, the smoothing
lag, the tracker, bags."""

from __future__ import annotations

import re
from collections import Counter

from .text import by_number, met, num, pm, table, yes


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


# ---------------------------------------------------------------- rerun_size
def rerun_size(out: dict) -> str:
    """bench/rerun_size.py's result: each logger's recordings (chunks, bytes, every belief update
    there), the labels against each other, and the web viewer kept open on a live run."""
    parts = []
    labels = out.get("labels", {})
    rows = []
    for label, lab in labels.items():
        for r in lab["runs"]:
            s = r["live"]
            live = sorted(set(r["belief_rows_live"].values()))
            off = sorted(set(r["belief_rows_offline"].values()))
            rows.append([f"{label} ({lab['commit']})", num(r["rtf"], 0), num(r["sim_s"], 0),
                         s["entity_paths"], s["chunks"], num(s["chunks_per_sim_s"], 1),
                         num(r["file_bytes"] / 1e6, 1),
                         num(r["file_bytes"] / r["sim_s"] * 3600 / 1e6, 0),
                         num(s["chunk_bytes"] / 1e6, 1),
                         r["beliefs_messages_in_bag"], "/".join(map(str, live)) or "-",
                         "/".join(map(str, off)) or "-"])  # fmt: skip
    head = ["logger (HEAD when run)", "rtf", "sim s", "entity paths", "chunks", "chunks / sim s",
            "file, MB", "file, MB / sim hour", "chunks uncompressed, MB", "/beliefs in the bag",
            "belief rows, live", "offline"]  # fmt: skip
    if rows:
        parts.append(
            "Each recording of `./run.sh --seed 0 --rtf R --duration S --record BAG --rerun-save "
            "FILE`, read back with `rerun rrd print`: its entity paths, chunks, the file's size "
            "(compressed) and a sim hour's at that rate, the chunks' own size (what a viewer "
            "decodes), and the rows of each `beliefs/<entity>` (the fewest of any entity, live / "
            "from the bag offline) beside the bag's `/beliefs` messages (`+dirty`: the logger "
            "differed from HEAD):\n\n" + table(head, rows)
        )
    names = list(labels)
    if len(names) >= 2:
        a, b = names[0], names[-1]
        ratio = []
        for ra, rb in zip(labels[a]["runs"], labels[b]["runs"]):
            if (ra["rtf"], ra["sim_s"]) != (rb["rtf"], rb["sim_s"]):
                continue
            ratio.append([num(ra["rtf"], 0), num(ra["sim_s"], 0),
                          num(ra["live"]["chunks"] / rb["live"]["chunks"], 1) + "×",
                          num(ra["file_bytes"] / rb["file_bytes"], 1) + "×"])  # fmt: skip
        if ratio:
            head = ["rtf", "sim s", "chunks, fewer by", "bytes, fewer by"]
            parts.append(f"`{a}` against `{b}`, the same runs:\n\n" + table(head, ratio))
    v = out.get("viewer")
    if v:
        limit = "reached" if v["memory_limit_reached"] else "not reached"
        errors = Counter(e["text"] for e in v["errors"])
        said = ", ".join(f"`{t}` ×{n}" for t, n in errors.items()) or "none"
        parts.append(
            f"**The web viewer kept open** (`python bench/rerun_size.py --viewer "
            f"{num(v['sim_s'], 0)} --viewer-rtf {num(v['rtf'], 0)}`: `./run.sh --rerun-web`, "
            "the viewer in headless Chromium, scripts/rerun_watch.mjs): "
            f"{num(v['sim_s'], 0)} sim s in {num(v['wall_s'], 0)} s of wall time; the viewer's "
            f"wasm memory at most {num(v['peak_wasm_mib'], 0)} MiB "
            f"({num(v['last_wasm_mib'], 0)} MiB at the end; the web viewer's limit is 2.3 GiB), "
            f"the page's renderer process at most {num(v['peak_renderer_mib'], 0)} MiB resident, "
            f"the gRPC server at most {num(v['peak_server_mib'], 0)} MiB (its limit "
            f"`--server-memory-limit {v['server_memory_limit']}`); the viewer's memory limit "
            f"{limit}; panicked: {'yes' if v['panicked'] else 'no'}; the graph's exit status "
            f"{v['graph_exit']}. The page's console errors, by text: {said}."
        )
    return "\n\n".join(parts)


def fuzz(out: dict) -> str:
    """bench/fuzz.py's result: per loader, the fuzzed inputs tried, loaded and refused."""
    rows = [[r["target"], r["tried"], r["loaded"], r["refused"], num(r["wall_s"], 1),
             (r["failure"][:120] or "none")] for r in out["targets"]]  # fmt: skip
    return table(["loader", "inputs", "loaded", "refused (file and key named)", "wall s",
                  "unhandled exception"], rows)  # fmt: skip


# ---------------------------------------------------------------- soak
def soak(out: dict) -> str:
    """bench/soak.py's result: an hour of the graph under load, per segment."""
    t, parts = out.get("targets", {}), []
    for k, s in enumerate(out.get("segments", []), start=1):
        tk, lat, loss = s["tasks"], s["latency"], s["loss"]
        c = tk["cancels"]
        ok = s["met"]
        parts.append(
            f"**Segment {k}**: {num(s['wall_s'] / 60, 1)} wall minutes, "
            f"{num(s['sim_s'], 0)} sim s (real-time factor {num(s['rtf_achieved'], 2)}); "
            f"ended: {s['ended_because']}, run.sh status {s['exit_status']}."
        )
        statuses = ", ".join(f"{n} {v}" for v, n in sorted(tk["by_status"].items()))
        parts.append(
            f"Tasks: {tk['client_accepted']} of the client's {tk['adds']} adds accepted "
            f"(at least {t.get('accepted', '-')}: **{met(ok.get('accepted'))}**; {tk['total']} "
            f"tasks with the scenario's); {statuses}; still open at the end: "
            f"{len(tk['unended'])}, accepted but not listed: {len(tk['accepted_not_listed'])} "
            f"(every task ends: **{met(ok['every_task_ends'])}**). Cancels: {c['while_pending']} "
            f"while pending, {c['while_carried']} while carried ({c['accepted']} accepted), "
            f"{c['ended_first']} whose task ended first. Adds refused: {tk['adds_refused']}; "
            f"ticks with no free object: {tk['no_free_object']}; requests retried: "
            f"{tk['retried']}."
        )
        if tk["failed_reasons"]:
            parts.append(table(["failed tasks' reason (numbers as N)", "tasks"],
                               sorted(([r, n] for r, n in tk["failed_reasons"].items()),
                                      key=lambda x: -x[1])))  # fmt: skip
        rows = [
            [n, num(r["first_5_10_min_mb"]), num(r["last_5_min_mb"]), num(r["growth_mb"]),
             num(r["max_mb"]), num(s["cpu_pct"].get(n))]
            for n, r in sorted(s["rss_mb"].items())
        ]  # fmt: skip
        parts.append(
            table(
                [
                    "node",
                    "RSS minutes 5-10, MB",
                    "RSS last 5 min, MB",
                    "growth, MB",
                    "max, MB",
                    "CPU, % of a core",
                ],
                rows,
            )  # fmt: skip
            + f"\n\nRSS growth at most {num(t.get('rss_growth_mb'), 0)} MB: "
            f"**{met(ok['rss_growth'])}**."
        )
        windows = ", ".join(f"{w['from_min']}': {num(w['p95_ms'])}" for w in lat["windows"])
        parts.append(
            f"Decision latency (event to command, wall): {lat['n']} decisions, p95 "
            f"{num(lat['p95_ms'])} ms; the first five minutes' p95 "
            f"{num(lat['first_5_min_p95_ms'])} ms, the largest later window "
            f"{num(lat['max_ratio'], 2)}x it (at most {num(t.get('latency_p95_ratio'), 0)}x: "
            f"**{met(ok['latency_p95'])}**). p95 per five minutes, ms: {windows}."
        )
        lost = {k2: v for k2, v in loss["recorder_lost"].items() if v}
        short = loss["published_minus_recorded"]
        parts.append(
            f"Recorded: {loss['recorded_messages']} messages; lost before the recorder (gaps in "
            f"each publisher's sequence numbers): {lost or 'none'} (none lost: "
            f"**{met(ok['no_recorded_loss'])}**); published minus recorded, per topic: "
            f"{short or 'none'}."
        )
    return "\n\n".join(parts)
