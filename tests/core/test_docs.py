"""The docs name what exists: docs/architecture.md names every module of the packages, and the
README's two commands come first."""

from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
PACKAGES = [
    ROOT / "sim" / "office_sim",
    ROOT / "ros_ws" / "src" / "errand" / "errand",
    ROOT / "ros_ws" / "src" / "errand_lab" / "errand_lab",
    ROOT / "ros_ws" / "src" / "errand_ros" / "errand_ros",
]


@pytest.mark.parametrize("package", PACKAGES, ids=lambda p: p.name)
def test_architecture_md_names_every_module(package):
    text = (ROOT / "docs" / "architecture.md").read_text()
    modules = sorted(f.name for f in package.rglob("*.py") if f.name != "__init__.py")
    assert modules
    assert [m for m in modules if f"`{m}`" not in text and f" {m}" not in text] == []


def test_the_readme_starts_with_the_two_commands():
    head = (ROOT / "README.md").read_text()[:400]
    assert "./run.sh" in head and "./test.sh" in head
