"""docs/results.md and the README's headline table are generated from bench/results/*.json: the
committed files are what the report makes, a changed figure in a JSON changes the text, every
result file has its section, and the README stays the short entry it is."""

import json
import re
import shutil
from pathlib import Path

from errand_lab import report

ROOT = Path(__file__).resolve().parents[2]
RESULTS = ROOT / "bench" / "results"
DOCS = ROOT / "docs" / "results.md"
README = ROOT / "README.md"


def readme_block(text: str) -> str:
    lines = text.split("\n")
    i, j = lines.index(report.BEGIN), lines.index(report.END)
    return "\n".join(lines[i + 1 : j])


def copy_results(tmp_path: Path) -> Path:
    out = tmp_path / "results"
    out.mkdir()
    for p in report.result_files(RESULTS):
        shutil.copy(p, out / p.name)
        if p.with_suffix(".png").is_file():
            shutil.copy(p.with_suffix(".png"), out / p.with_suffix(".png").name)
    return out


def test_the_committed_files_are_what_the_report_generates():
    assert DOCS.read_text() == report.render(RESULTS), "run: python -m errand_lab.report"
    assert readme_block(README.read_text()) == report.headline(RESULTS), (
        "run: python -m errand_lab.report"
    )
    assert report.main(["--check"]) == 0


def test_a_changed_figure_in_a_json_changes_the_text(tmp_path):
    results = copy_results(tmp_path)
    before_doc, before_head = report.render(results), report.headline(results)
    path = results / "delivery.json"
    data = json.loads(path.read_text())
    data["table_7_2"]["default"]["10"]["sarsa_faster_pct"] = 77.7
    data["fig_7_5"]["default"]["4"]["region"]["total_s"]["mean"] = 123.456
    path.write_text(json.dumps(data))
    after_doc, after_head = report.render(results), report.headline(results)
    assert after_doc != before_doc and after_head != before_head
    assert "77.7 %" in after_doc and "77.7 %" not in before_doc
    assert "| default | 4 | 100 | 123 [" in after_doc
    assert "77.7 %" in after_head


def test_check_names_the_stale_file(tmp_path, capsys):
    results = copy_results(tmp_path)
    docs, readme = tmp_path / "results.md", tmp_path / "README.md"
    readme.write_text(f"# x\n\n{report.BEGIN}\n{report.END}\n")
    args = ["--results", str(results), "--docs", str(docs), "--readme", str(readme)]
    assert report.main(args + ["--check"]) == 1
    assert report.main(args) == 0
    assert report.main(args + ["--check"]) == 0
    path = results / "sim_speed.json"
    data = json.loads(path.read_text())
    data["headless"]["sim_s_per_wall_s"] = 12.34
    path.write_text(json.dumps(data))
    capsys.readouterr()
    assert report.main(args + ["--check"]) == 1
    err = capsys.readouterr().err
    assert str(docs) in err and str(readme) in err


def test_every_result_file_has_its_section_and_nothing_else_has_one():
    text = DOCS.read_text()
    sections = re.findall(r"^## (\S+)$", text, flags=re.M)
    stems = [p.stem for p in sorted(RESULTS.glob("*.json"))]
    assert [s for s in sections if s != "Contents"] == stems
    assert not any(".checkpoint." in s or s.endswith(".jsonl") for s in sections)
    for stem in stems:
        assert f"- [{stem}](#{stem})" in text


def test_the_readme_is_the_short_entry_and_starts_with_the_two_commands():
    text = README.read_text()
    assert len(text.splitlines()) <= 220
    first_block = re.search(r"```bash\n(.*?)```", text, flags=re.S)[1]
    commands = [line.split("#")[0].strip() for line in first_block.splitlines()]
    assert commands[:2] == ["./run.sh", "./test.sh"]
    assert text.index("./run.sh") < text.index("## ")


def test_the_pouct_rollouts_rows_are_not_read():
    data = json.loads((RESULTS / "pouct_rollouts.json").read_text())
    data.pop("rows", None)
    assert report.render_section("pouct_rollouts", data, None)
