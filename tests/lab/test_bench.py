"""The benchmarks' library (errand_lab.bench) and the bench scripts over it: the rule of where a
run writes (only a run with the full settings writes the committed bench/results/), the parts
loop, the JSON a reader opens, checkpoints and packed rows, and the scripts' own summaries on one
seed (no 95 % interval). A script's functions are read with ``runpy.run_path``: the scripts
import nothing but the library."""

import json
import runpy
import subprocess
import sys
from pathlib import Path
from types import SimpleNamespace

import pytest

from errand_lab.bench import results as common
from errand_lab.bench import sweep

ROOT = Path(__file__).resolve().parents[2]
BENCH = ROOT / "bench"


def script(name: str) -> SimpleNamespace:
    """bench/NAME.py's functions and constants (its main not run)."""
    return SimpleNamespace(**runpy.run_path(str(BENCH / f"{name}.py")))


delivery = script("delivery")


@pytest.mark.parametrize(
    "out,short,expected",
    [
        (None, [], "results/tracker.json"),
        (None, ["quick"], "runs/tracker-quick.json"),
        (None, ["seeds5", "no-sarsa"], "runs/tracker-seeds5-no-sarsa.json"),
        ("elsewhere/t.json", ["quick"], "elsewhere/t.json"),  # an explicit --out is respected
        ("elsewhere/t.json", [], "elsewhere/t.json"),
    ],
)
def test_only_a_run_with_the_full_settings_writes_the_committed_figures(
    out, short, expected, tmp_path, monkeypatch
):
    monkeypatch.chdir(tmp_path)
    monkeypatch.setattr(common, "RESULTS", tmp_path / "results")
    monkeypatch.setattr(common, "RUNS", tmp_path / "runs")
    path = common.results_path("tracker", out, short)
    assert path.resolve() == tmp_path / expected and path.parent.is_dir()


def test_the_committed_and_run_folders_are_apart_and_runs_is_ignored():
    assert common.RESULTS == ROOT / "bench" / "results"
    assert not common.RUNS.is_relative_to(common.RESULTS)
    ignored = subprocess.run(
        ["git", "check-ignore", "-q", str(common.RUNS / "x-quick.json")], cwd=ROOT
    )
    assert ignored.returncode == 0


def run_bench(tmp_path: Path, script: str, *args: str) -> subprocess.CompletedProcess:
    """``python bench/SCRIPT ARGS`` with the committed folder and the run folder moved under
    tmp_path (module attributes set before the script's main runs)."""
    code = (
        "import sys, runpy; from pathlib import Path\n"
        "from errand_lab.bench import results as common\n"
        f"common.RESULTS = Path({str(tmp_path / 'results')!r})\n"
        f"common.RUNS = Path({str(tmp_path / 'runs')!r})\n"
        f"sys.argv = [{script!r}, *{list(args)!r}]\n"
        f"runpy.run_path({str(BENCH / script)!r}, run_name='__main__')\n"
    )
    return subprocess.run(
        [sys.executable, "-c", code], cwd=ROOT, capture_output=True, text=True, timeout=120
    )


@pytest.mark.parametrize(
    "script,args,name",
    [
        ("birl.py", ("--quick", "--parts", "walk"), "birl"),
        ("smoothed_rl.py", ("--quick", "--parts", "theorem"), "smoothed_rl"),
        ("scale.py", ("--quick", "--parts", "tracker,decisions", "--workers", "1"), "scale"),
        (
            "gap.py",
            (
                "--quick",
                "--workers",
                "1",
                "--reuse",
                str(BENCH / "rows" / "delivery_references.checkpoint.jsonl.gz"),
            ),
            "gap",
        ),
    ],
)
def test_a_quick_run_writes_under_runs_and_says_so(tmp_path, script, args, name):
    (tmp_path / "results").mkdir()
    r = run_bench(tmp_path, script, *args)
    assert r.returncode == 0, r.stderr[-3000:]
    assert list((tmp_path / "results").iterdir()) == []  # the committed figures untouched
    written = tmp_path / "runs" / f"{name}-quick.json"
    assert json.loads(written.read_text())["benchmark"] == name
    assert written.with_suffix(".png").is_file()
    assert str(written) in r.stdout


def test_an_unknown_part_is_refused_naming_the_known_ones_before_any_runs(tmp_path):
    ran = []
    with pytest.raises(SystemExit, match=r"unknown part 'b' \(known: a, c\)"):
        common.run_parts(
            {}, "a,b", {"a": lambda: ran.append("a") or {}, "c": dict}, tmp_path / "x.json", None
        )
    assert ran == []


def test_run_parts_keeps_each_parts_keys_and_time_and_writes_after_each(tmp_path):
    path = tmp_path / "x.json"
    seen = []

    def plot(out, plt):
        seen.append(json.loads(path.read_text()))
        return plt.figure()

    out = {"old": 1}
    common.run_parts(out, "a,c", {"a": lambda: {"a": 1, "a2": 2}, "c": lambda: {"c": 3}}, path,
                     plot)  # fmt: skip
    assert [set(s) for s in seen] == [{"old", "a", "a2", "wall_s"}, {"old", "a", "a2", "c",
                                                                     "wall_s"}]  # fmt: skip
    assert set(out["wall_s"]) == {"a", "c"}


def episode(office, n, seed, filt, total):
    return {"office": office, "n": n, "seed": seed, "filter": filt, "finished": True,
            "unfinished_tasks": 0, "total_s": total, "sum_s": total, "duration_s": total,
            "decisions": 3, "wall_s": 0.5,
            "attempts": [[2, True, False, True, ""], [3, True, False, True, ""]]}  # fmt: skip


def test_delivery_summary_plot_and_tables_take_one_seed(tmp_path):
    from errand_lab.report import render_section

    cfg = delivery.config(1, (2, 4), sweep.OFFICES)
    rows = [episode(o, n, 0, f, 100.0 + 10 * n + (5 if f == "bootstrap" else 0))
            for o in sweep.OFFICES for n in (2, 4) for f in sweep.FILTERS]  # fmt: skip
    summary = delivery.summarise(rows, cfg)
    assert summary["fig_7_5"]["default"]["2"]["region"]["total_s"]["ci95"] == [None, None]
    summary["speed_one_core"] = {
        o: {str(n): {f: {"episodes": 1, "episodes_per_s": 2.0} for f in sweep.FILTERS}
            for n in (2, 4)} for o in sweep.OFFICES
    }  # fmt: skip
    common.write(summary, tmp_path / "delivery.json", delivery.plot)
    assert (tmp_path / "delivery.png").is_file()
    assert json.loads((tmp_path / "delivery.json").read_text()) == json.loads(json.dumps(summary))
    table = render_section("delivery", summary, None)
    assert "| default | 2 | 1 | 120 | 125 | **5.0** |" in table  # one pair


def test_a_delivery_checkpoint_serves_a_run_of_more_or_fewer_seeds_but_no_other_settings(tmp_path):
    ckpt = tmp_path / "delivery.checkpoint.jsonl"
    rows = [{"office": "default", "n": 2, "seed": s, "filter": "region"} for s in range(3)]
    header = {"config": delivery.config(3, (2,), ["default"])}
    ckpt.write_text("\n".join(json.dumps(x) for x in [header, *rows]) + "\n")

    def same(seeds, sizes):  # what delivery.py asks of a checkpoint: all but the seed count
        return {
            k: v for k, v in delivery.config(seeds, sizes, ["default"]).items() if k != "seeds"
        }

    for seeds in (1, 3, 30):  # the same episodes, whichever run they were part of
        done = sweep.read_rows(ckpt, same(seeds, (2,)))
        assert sorted(sweep.key(r) for r in done) == [
            ("default", 2, s, "region") for s in range(3)
        ]
    with pytest.raises(SystemExit, match="written with"):  # other sizes: other episodes
        sweep.read_rows(ckpt, same(3, (2, 4)))


def test_a_packed_checkpoint_is_unpacked_once_and_never_over_a_live_one(tmp_path):
    import gzip

    ckpt = tmp_path / "delivery_references.checkpoint.jsonl"
    cfg = sweep.settings()
    rows = [{"config": cfg}, {"office": "default", "n": 2, "seed": 0, "filter": "region"}]
    common.packed(ckpt).write_bytes(
        gzip.compress(("\n".join(map(json.dumps, rows)) + "\n").encode())
    )
    assert [sweep.key(r) for r in sweep.start(ckpt, cfg, resume=True)] == [
        ("default", 2, 0, "region")
    ]
    ckpt.write_text(ckpt.read_text() + json.dumps({**rows[1], "seed": 1}) + "\n")
    assert len(sweep.start(ckpt, cfg, resume=True)) == 2  # the live one, with its new row, stays
    assert sweep.start(ckpt, cfg, resume=False) == [] and len(ckpt.read_text().splitlines()) == 1


def test_row_files_of_the_committed_figures_live_under_bench_rows(tmp_path):
    assert common.rows_path(common.RESULTS / "gap.json", "checkpoint") == (
        common.ROWS / "gap.checkpoint.jsonl"
    )
    assert (
        common.rows_path(tmp_path / "gap-quick.json", "rows") == tmp_path / "gap-quick.rows.jsonl"
    )
    assert not common.ROWS.is_relative_to(common.RESULTS)


def test_the_json_a_reader_opens_is_the_same_json(tmp_path):
    data = {
        "a": [1, 2.5, None, "x"],
        "b": {"c": [[1, 2], [3]], "d": {}},
        "e": [],
        "f": float("nan"),
    }
    text = common.dumps(data)
    back = json.loads(text)
    assert back["a"] == data["a"] and back["b"] == data["b"] and back["e"] == []
    assert '"a": [1, 2.5, null, "x"]' in text  # a list of scalars on one line


def test_every_committed_summary_is_small_and_every_row_file_packed():
    results = sorted(p for p in common.RESULTS.iterdir() if p.is_file())
    assert {p.suffix for p in results} <= {".json", ".png"}, results
    assert sum(p.stat().st_size for p in results) < 2.0e6  # decision 91
    assert all(p.stat().st_size < 300e3 for p in results)
    for p in common.RESULTS.glob("*.json"):
        assert common.dumps(json.loads(p.read_text())) == p.read_text(), p


def _row(office, n, seed, arm, total, failed=0, sha=None):
    attempts = [[2, True, False, False, "not seen"]] * failed + [[2, True, False, True, ""]]
    return {"office": office, "n": n, "seed": seed, "filter": arm, "total_s": total,
            "finished": True, "attempts": attempts, "decide_ms": [1.0, 3.0],
            **({"weights_sha256": sha} if sha else {})}  # fmt: skip


def test_the_learned_policy_bench_scores_each_arm_against_manual_and_the_oracle(tmp_path):
    """Seed by seed: manual 100 / 110, the oracle 60 / 70, the arm 80 / 90: it captures half of
    the gap; rows of another weights file, or of another episode setting, are not read."""
    import argparse

    lp = script("learned_policy")

    rows = []
    for s, (m, o, x) in enumerate([(100, 60, 80), (110, 70, 90)]):
        rows += [_row("default", 2, s, "region", m, failed=1), _row("default", 2, s, "oracle", o),
                 _row("default", 2, s, "v2", x, sha="abc")]  # fmt: skip
    rows.append(_row("default", 2, 0, "v2", 10.0, sha="old"))  # an older file's row
    rows.append(_row("default", 4, 0, "sarsa", 50.0, sha="abc"))  # delivery.py's, same file
    rows.append(_row("default", 4, 1, "sarsa", 50.0, sha="old"))  # ... another file
    ckpt = tmp_path / "c.jsonl"
    cfg = {"particles_per_entity": 300, "physics_dt_s": 0.05, "time_limit_s": 3600.0}
    ckpt.write_text("\n".join(json.dumps(r) for r in [{"config": cfg}, *rows]) + "\n")
    by = lp.arm_rows(sweep.read_rows(ckpt, cfg, "test"), {"v2": "abc"})
    assert by[("default", 2, 0, "v2")]["total_s"] == 80
    assert by[("default", 4, 0, "v2")]["total_s"] == 50 and ("default", 4, 1, "v2") not in by
    with pytest.raises(SystemExit, match="written with"):
        sweep.read_rows(ckpt, {**cfg, "particles_per_entity": 1000}, "test")
    a = argparse.Namespace(seeds=2, sizes=(2,), unseen_offices=0, unseen_seeds=0)
    out = lp.summarise(by, ["v2"], a)
    e = out["shipped_offices"]["default"]["2"]["v2"]
    assert e["pairs"] == 2 and e["share_captured"] == pytest.approx(0.5)
    assert e["manual_minus_s"]["mean"] == pytest.approx(20.0)
    assert (e["failed_acts"], e["manual_failed_acts"]) == (0.0, 1.0)
    assert e["oracle_gap"] == pytest.approx(40 / 105)
    v = out["verdict"]["v2"]
    assert v["share_min_shipped"] == pytest.approx(0.5) and not v["share_shipped_met"]
    assert v["failed_acts_met"] and v["decide_ms_p95_max"] == pytest.approx(3.0)
    from errand_lab.report import render_section

    table = render_section("learned_policy", {**out, "benchmark": "learned_policy"}, None)
    assert "| default | 2 | v2 | 2 |" in table and "**50 %**" in table


def test_the_learned_policy_bench_refuses_a_bad_arm_naming_it():
    for arm, reason in [("v2", "expected NAME=WEIGHTS"), ("oracle=config/policy/learned.yaml",
                        "is taken"), ("v2=nothing.yaml", "no such weights file")]:  # fmt: skip
        out = subprocess.run([sys.executable, str(BENCH / "learned_policy.py"), "--arm", arm],
                             capture_output=True, text=True, cwd=ROOT, timeout=300)  # fmt: skip
        assert out.returncode == 2 and reason in out.stderr, out.stderr


def test_smoothed_rl_reads_its_packed_rows_and_runs_only_what_neither_holds(tmp_path, monkeypatch):
    """A long part (dmc_thesis) resumes on a fresh clone from the committed rows.jsonl.gz."""
    import gzip

    smoothed_rl = script("smoothed_rl")
    rows = tmp_path / "smoothed_rl.rows.jsonl"
    packed = tmp_path / "smoothed_rl.rows.jsonl.gz"
    packed.write_bytes(gzip.compress(b'{"key": "a", "v": 1}\n'))
    rows.write_text('{"key": "b", "v": 2}\n')
    ran = []

    class Fan:
        def __enter__(self):
            return self

        def __exit__(self, *exc):
            return False

        def as_done(self, fn, todo):
            for key, _kind, params in todo:
                ran.append(key)
                yield key, {"v": params["v"]}

    monkeypatch.setattr(smoothed_rl.fanout, "from_args", lambda workers, init=None: Fan())
    jobs = [("a", "x", {"v": 0}), ("b", "x", {"v": 0}), ("c", "x", {"v": 3})]
    out = smoothed_rl.run_jobs(jobs, rows, None)
    assert ran == ["c"] and [out[k]["v"] for k in "abc"] == [1, 2, 3]
    assert '"key": "c"' in rows.read_text()  # appended to the live file, never to the packed one


@pytest.mark.parametrize("learner", ["amdp", "belief"])
def test_the_observation_model_tables_test_every_model_on_the_same_draws(learner):
    """Tables 6.1/6.2's test episodes use common random numbers: with a sensor that is always
    right (theta 1) the four test models are one model, and every value is the same; drawn
    apart (no common draws) they differ by the evaluation's noise alone."""
    smoothed_rl = script("smoothed_rl")
    p = {"learner": learner, "train": "N", "seed": 3, "theta": 1.0, "reach": 1,
         "train_episodes": 20, "test_episodes": 10}  # fmt: skip
    same = smoothed_rl.job_table({**p, "crn": True})["values"]
    apart = smoothed_rl.job_table(p)["values"]
    assert len(set(same.values())) == 1, same
    assert len(set(apart.values())) > 1, apart


@pytest.mark.parametrize("office,n,seed", [("default", 2, 0), ("twin_corridor", 4, 1)])
def test_the_sweep_reproduces_the_committed_references_rows(office, n, seed):
    """The committed checkpoint's rows are what the sweep computes today (so a run resumes from
    them): manual on both filters, the oracle and the shipped weights, episode by episode."""
    rows = sweep.read_rows(common.ROWS / "delivery_references.checkpoint.jsonl.gz",
                           sweep.settings())  # fmt: skip
    by = {sweep.key(r): r for r in rows}
    arms = [sweep.MANUAL, sweep.BOOTSTRAP, sweep.oracle(),
            sweep.sarsa(ROOT / "config" / "policy" / "learned.yaml")]  # fmt: skip
    for arm in arms:
        old, new = by[office, n, seed, arm.name], sweep.episode_row((office, n, seed, arm))
        for field in ("total_s", "decisions", "attempts", "path_m", "finished"):
            assert new[field] == old[field], (arm.name, field)
        assert new.get("weights_sha256") == old.get("weights_sha256")
