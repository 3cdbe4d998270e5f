"""The layering rules: office_sim and errand never import rclpy; errand never imports pymunk;
neither of the two imports the other or errand_ros; no node module imports another node module."""

import ast
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
NODES = ROOT / "ros_ws" / "src" / "errand_ros" / "errand_ros"
LAYERS = {
    ROOT / "sim" / "office_sim": {"rclpy", "errand", "errand_ros"},
    ROOT / "ros_ws" / "src" / "errand" / "errand": {"rclpy", "pymunk", "office_sim", "errand_ros"},
}


def imported_modules(path: Path) -> set[str]:
    """Every absolute module name ``path`` imports (``a.b`` of ``from a.b import c``, and
    ``a.b.c`` too, since c may be a module)."""
    tree = ast.parse(path.read_text(), str(path))
    names = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            names |= {a.name for a in node.names}
        elif isinstance(node, ast.ImportFrom) and node.module and node.level == 0:
            names |= {node.module} | {f"{node.module}.{a.name}" for a in node.names}
    return names


def imported_roots(path: Path) -> set[str]:
    return {name.split(".")[0] for name in imported_modules(path)}


@pytest.mark.parametrize("package,forbidden", LAYERS.items(), ids=lambda v: getattr(v, "name", ""))
def test_sources_do_not_import_forbidden_modules(package, forbidden):
    files = sorted(package.rglob("*.py"))
    assert files, f"no sources under {package}"
    bad = {str(f.relative_to(ROOT)): sorted(imported_roots(f) & forbidden) for f in files}
    assert not {k: v for k, v in bad.items() if v}


def test_no_node_imports_another_node():
    nodes = sorted(NODES.glob("*_node.py"))
    assert len(nodes) >= 6
    node_modules = {f"errand_ros.{n.stem}" for n in nodes}
    bad = {}
    for n in nodes:
        tree = ast.parse(n.read_text(), str(n))
        relative = any(isinstance(x, ast.ImportFrom) and x.level > 0 for x in ast.walk(tree))
        others = imported_modules(n) & (node_modules - {f"errand_ros.{n.stem}"})
        if others or relative:
            bad[n.name] = sorted(others) + (["a relative import"] if relative else [])
    assert not bad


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
