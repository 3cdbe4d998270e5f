"""The house's rules that no linter checks: code says what and why (no issue numbers or dates:
history is git's), benches are scripts over a library (no sys.path edits, no bench imports
another), and docs/decisions.md holds the decisions that stand."""

import re
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
CODE = [ROOT / d for d in ("ros_ws/src", "sim", "bench", "tests", "scripts")]
# written in two pieces so that this file does not match itself
HISTORY = re.compile(r"\b[Ii]ssues? ?#?\d+\b|\b20\d\d-\d\d-\d\d\b|" + r"\bstop " + r"\d+\b")


def code_files():
    for top in CODE:
        yield from sorted(top.rglob("*.py"))


def test_no_code_comment_or_docstring_cites_an_issue_or_a_date():
    hits = [
        f"{p.relative_to(ROOT)}:{i}: {line.strip()}"
        for p in code_files()
        for i, line in enumerate(p.read_text().splitlines(), 1)
        if HISTORY.search(line)
    ]
    assert hits == []


def test_benches_are_scripts_over_the_library():
    scripts = {p.stem for p in (ROOT / "bench").glob("*.py")}
    for p in (ROOT / "bench").glob("*.py"):
        text = p.read_text()
        assert "sys.path" not in text and "noqa: E402" not in text, p.name
        imported = set(re.findall(r"^\s*(?:import|from) (\w+)", text, re.M))
        assert not imported & scripts, f"{p.name} imports a bench script: {imported & scripts}"


def test_decisions_md_holds_standing_decisions_numbered_once():
    text = (ROOT / "docs" / "decisions.md").read_text()
    entries = re.findall(r"^(\d+)\. (.*?)(?=^\d+\. |\Z)", text, re.M | re.S)
    numbers = [int(n) for n, _ in entries]
    assert numbers == list(range(1, len(numbers) + 1))  # code cites them: none renumbered
    standing = set(numbers)
    for n, body in entries:
        m = re.match(r"Superseded by (\d+)", body)
        if m or body.startswith("Withdrawn"):
            standing.discard(int(n))
            assert len(body.strip().splitlines()) == 1, f"decision {n}: one line when replaced"
    for n, body in entries:
        m = re.match(r"Superseded by (\d+)", body)
        if m:
            assert int(m.group(1)) in standing, f"decision {n} points to {m.group(1)}"
    for marker in ("Updated (", "(Issue ", "Superseded in part"):
        assert marker not in text
