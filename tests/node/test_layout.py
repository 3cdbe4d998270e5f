"""errand_ros's rooms: its module names are its own (none is also a module of errand, errand_lab,
office_sim or errand_spec), and its nodes stay thin: one per file, under 200 lines."""

import ast
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
SRC = ROOT / "ros_ws" / "src"
ROS_LAYER = SRC / "errand_ros" / "errand_ros"
OTHERS = [
    ROOT / "sim" / "office_sim",
    SRC / "errand" / "errand",
    SRC / "errand_lab" / "errand_lab",
    SRC / "errand_spec" / "errand_spec",
]


def module_names(package: Path) -> set[str]:
    """The names of a package's modules and subpackages (dunder modules left out)."""
    names = set()
    for f in package.rglob("*.py"):
        if f.name == "__init__.py":
            if f.parent != package:
                names.add(f.parent.name)
        elif not f.stem.startswith("__"):
            names.add(f.stem)
    return names


def test_no_module_of_errand_ros_shares_a_name_with_one_of_the_core_or_the_lab():
    ours = module_names(ROS_LAYER)
    assert {"nodes", "params", "convert", "graph"} <= ours
    shared = {str(p.relative_to(ROOT)): sorted(ours & module_names(p)) for p in OTHERS}
    assert {k: v for k, v in shared.items() if v} == {}


def test_every_node_is_one_node_class_in_its_own_file_under_200_lines():
    nodes = sorted((ROS_LAYER / "nodes").glob("*_node.py"))
    assert len(nodes) == 10
    for f in nodes:
        text = f.read_text()
        assert len(text.splitlines()) < 200, f.name
        tree = ast.parse(text)
        classes = [c.name for c in tree.body if isinstance(c, ast.ClassDef)]
        functions = [d.name for d in tree.body if isinstance(d, ast.FunctionDef)]
        assert len(classes) == 1 and classes[0].endswith("Node") and "main" in functions, f.name
