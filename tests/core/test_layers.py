"""The layering rules, read from the sources' imports:

- errand_spec imports the standard library only; office_sim and errand never import rclpy, each
  other, errand_lab or errand_ros; errand never imports pymunk;
- errand_lab (headless experiments) imports no rclpy, no ROS message package and no errand_ros;
- bench/ imports nothing from errand_ros;
- no node module imports another node module;
- no two project files import each other, directly or in a loop.
"""

import ast
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
SRC = ROOT / "ros_ws" / "src"
ROS_LAYER = SRC / "errand_ros" / "errand_ros"
NODES = ROS_LAYER / "nodes"
ROS = {"rclpy", "errand_interfaces", "rosgraph_msgs", "std_msgs", "sensor_msgs", "nav_msgs",
       "geometry_msgs", "diagnostic_msgs", "builtin_interfaces", "tf2_msgs"}  # fmt: skip
#: Package directory -> its import root.
PACKAGES = {
    SRC / "errand_spec" / "errand_spec": "errand_spec",
    ROOT / "sim" / "office_sim": "office_sim",
    SRC / "errand" / "errand": "errand",
    SRC / "errand_lab" / "errand_lab": "errand_lab",
    ROS_LAYER: "errand_ros",
}
PACKAGES_BY_ROOT = {root: path for path, root in PACKAGES.items()}
LAYERS = {
    SRC / "errand_spec" / "errand_spec": ROS
    | {"numpy", "scipy", "pymunk", "yaml", "office_sim", "errand", "errand_lab", "errand_ros"},
    ROOT / "sim" / "office_sim": ROS | {"errand", "errand_lab", "errand_ros"},
    SRC / "errand" / "errand": ROS | {"pymunk", "office_sim", "errand_lab", "errand_ros"},
    SRC / "errand_lab" / "errand_lab": ROS | {"errand_ros"},
    ROOT / "bench": {"errand_ros"},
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
    node_modules = {f"errand_ros.nodes.{n.stem}" for n in nodes}
    bad = {}
    for n in nodes:
        tree = ast.parse(n.read_text(), str(n))
        relative = any(isinstance(x, ast.ImportFrom) and x.level > 0 for x in ast.walk(tree))
        others = imported_modules(n) & (node_modules - {f"errand_ros.nodes.{n.stem}"})
        if others or relative:
            bad[n.name] = sorted(others) + (["a relative import"] if relative else [])
    assert not bad


def module_files() -> dict[str, Path]:
    """Every project module by dotted name (a package by its ``__init__``)."""
    out = {}
    for pkg_dir, root in PACKAGES.items():
        for f in pkg_dir.rglob("*.py"):
            parts = [root, *f.relative_to(pkg_dir).with_suffix("").parts]
            if parts[-1] == "__init__":
                parts = parts[:-1]
            out[".".join(parts)] = f
    return out


def import_graph() -> dict[str, set[str]]:
    """module -> the project modules it imports (relative imports resolved; ``from p import
    m`` counts m when it is a module, else p)."""
    files = module_files()
    graph = {}
    for name, f in files.items():
        is_pkg = f.name == "__init__.py"
        here = name.split(".") if is_pkg else name.split(".")[:-1]
        deps = set()
        for node in ast.walk(ast.parse(f.read_text(), str(f))):
            if isinstance(node, ast.Import):
                targets = [a.name for a in node.names]
            elif isinstance(node, ast.ImportFrom):
                base = here[: len(here) - node.level + 1] if node.level else []
                mod = ".".join(base + ([node.module] if node.module else []))
                targets = [f"{mod}.{a.name}" if f"{mod}.{a.name}" in files else mod
                           for a in node.names]  # fmt: skip
            else:
                continue
            deps |= {t for t in targets if t in files and t != name}
        graph[name] = deps
    return graph


def cycles(graph: dict[str, set[str]]) -> list[list[str]]:
    """The strongly connected components of more than one module (Tarjan)."""
    index, low, stack, on, out = {}, {}, [], set(), []

    def visit(v):
        index[v] = low[v] = len(index)
        stack.append(v)
        on.add(v)
        for w in graph[v]:
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            comp = []
            while True:
                w = stack.pop()
                on.discard(w)
                comp.append(w)
                if w == v:
                    break
            if len(comp) > 1:
                out.append(sorted(comp))

    sys.setrecursionlimit(10_000)
    for v in graph:
        if v not in index:
            visit(v)
    return out


def test_no_two_project_files_import_each_other():
    graph = import_graph()
    assert len(graph) > 80
    assert cycles(graph) == []


def test_the_cycle_check_finds_a_loop():
    assert cycles({"a": {"b"}, "b": {"c"}, "c": {"a"}, "d": {"a"}}) == [["a", "b", "c"]]


def test_no_private_name_is_imported_across_files():
    bad = []
    for name, f in module_files().items():
        for node in ast.walk(ast.parse(f.read_text(), str(f))):
            if isinstance(node, ast.ImportFrom):
                bad += [f"{name}: {a.name}" for a in node.names
                        if a.name.startswith("_") and a.name != "__future__"]  # fmt: skip
    assert bad == []


def test_the_core_imports_itself_one_way_relatively():
    """One import style in errand: its modules import each other relatively."""
    core = PACKAGES_BY_ROOT["errand"]
    absolute = {
        str(f.relative_to(ROOT))
        for f in core.rglob("*.py")
        if any(m == "errand" or m.startswith("errand.") for m in imported_modules(f))
    }
    assert absolute == set()  # fmt: skip


def test_importing_everything_loads_no_rclpy():
    code = (
        "import sys, pkgutil, importlib\n"
        "import errand_spec, office_sim, errand, errand_lab\n"
        "for pkg in (office_sim, errand, errand_lab):\n"
        "    for m in pkgutil.walk_packages(pkg.__path__, pkg.__name__ + '.'):\n"
        "        importlib.import_module(m.name)\n"
        "assert 'rclpy' not in sys.modules, 'rclpy was imported'\n"
        "print('ok')\n"
    )
    env_path = [str(SRC / "errand_spec"), str(ROOT / "sim"), str(SRC / "errand"),
                str(SRC / "errand_lab")]  # fmt: skip
    out = subprocess.run(
        [sys.executable, "-c", code],
        capture_output=True,
        text=True,
        env={"PYTHONPATH": ":".join(env_path), "PATH": "/usr/bin:/bin"},
    )
    assert out.returncode == 0, out.stderr
    assert out.stdout.strip().endswith("ok")
