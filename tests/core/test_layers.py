"""The layering rule: office_sim and errand never import rclpy; errand never imports pymunk."""

import ast
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
LAYERS = {
    ROOT / "sim" / "office_sim": {"rclpy"},
    ROOT / "ros_ws" / "src" / "errand" / "errand": {"rclpy", "pymunk"},
}


def imported_roots(path: Path) -> set[str]:
    tree = ast.parse(path.read_text(), str(path))
    roots = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            roots |= {a.name.split(".")[0] for a in node.names}
        elif isinstance(node, ast.ImportFrom) and node.module and node.level == 0:
            roots.add(node.module.split(".")[0])
    return roots


@pytest.mark.parametrize("package,forbidden", LAYERS.items(), ids=lambda v: getattr(v, "name", ""))
def test_sources_do_not_import_forbidden_modules(package, forbidden):
    files = sorted(package.rglob("*.py"))
    assert files, f"no sources under {package}"
    bad = {str(f.relative_to(ROOT)): sorted(imported_roots(f) & forbidden) for f in files}
    assert not {k: v for k, v in bad.items() if v}


def test_importing_everything_loads_no_rclpy():
    code = (
        "import sys, pkgutil, importlib\n"
        "import office_sim, errand\n"
        "for pkg in (office_sim, errand):\n"
        "    for m in pkgutil.walk_packages(pkg.__path__, pkg.__name__ + '.'):\n"
        "        importlib.import_module(m.name)\n"
        "assert 'rclpy' not in sys.modules, 'rclpy was imported'\n"
        "print('ok')\n"
    )
    env_path = [str(ROOT / "sim"), str(ROOT / "ros_ws" / "src" / "errand")]
    out = subprocess.run(
        [sys.executable, "-c", code],
        capture_output=True,
        text=True,
        env={"PYTHONPATH": ":".join(env_path), "PATH": "/usr/bin:/bin"},
    )
    assert out.returncode == 0, out.stderr
    assert out.stdout.strip().endswith("ok")
