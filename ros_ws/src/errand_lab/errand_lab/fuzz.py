"""Fuzz targets (hypothesis strategies and checks) shared by the suite (tests/lab/test_fuzz.py,
a bounded example count) and the longer bench run (bench/fuzz.py): ``TARGETS`` maps a name to
(strategy, check); ``check(input)`` returns ``"loaded"`` or ``"refused"`` (the loader's own error,
naming the file and the key path) and raises AssertionError for anything else: another
exception, or a loaded value out of range.

The inputs are mutations of the shipped files (a value anywhere in the tree replaced by a hostile
one, a key deleted, a list element added), a small bag with bytes flipped, cut or inserted, and
sequences of task requests of arbitrary strings and numbers. Needs hypothesis (a test
dependency, pinned in requirements.txt).
"""

from __future__ import annotations

import copy
import functools
import math
import tempfile
from pathlib import Path

import numpy as np
import yaml
from hypothesis import strategies as st

from errand.bags import BagError, BagWriter, bag_info, iter_messages
from errand.mdp import MDPError, load_mdp
from errand.tasks import TaskError, TaskQueue
from office_sim.office import MAX_COORD_M, MAX_VARIANCE_M2, OfficeError, load_office, parse_office
from office_sim.scenario import apply_scenario, parse_scenario

from office_sim import CONFIG_DIR

ROOT = CONFIG_DIR.parent
OFFICES = sorted((ROOT / "config" / "offices").glob("*.yaml"))
SCENARIOS = sorted((ROOT / "config" / "scenarios").glob("*.yaml"))
MDPS = sorted((ROOT / "config" / "mdps").glob("*.yaml"))

#: Values a mutation puts into a file: the wrong type, the absurd number, the empty thing.
HOSTILE = st.one_of(
    st.none(),
    st.booleans(),
    st.integers(min_value=-(10**12), max_value=10**12),
    st.sampled_from([10**400, -(10**400), 2**64]),  # no float holds the first two
    st.floats(allow_nan=True, allow_infinity=True),
    st.sampled_from([1e308, -1e308, 1e-308, 0.0, -1.0, 1e6, float("nan")]),
    st.text(max_size=6),
    st.lists(st.floats(allow_nan=True, allow_infinity=True), max_size=5),
    st.lists(st.lists(st.sampled_from([0.0, 1.0, 1e308, -1e308]), max_size=3), max_size=3),
    st.dictionaries(st.text(max_size=4), st.integers(-3, 3), max_size=3),
    st.just({"x": {"y": [1, 2]}}),
)


def paths(tree, prefix=()) -> list[tuple]:
    """Every key path into a YAML tree (mappings and lists), the root included."""
    out = [prefix]
    if isinstance(tree, dict):
        for k, v in tree.items():
            out += paths(v, (*prefix, k))
    elif isinstance(tree, list):
        for i, v in enumerate(tree):
            out += paths(v, (*prefix, i))
    return out


_TREES: dict[Path, object] = {}
LOADER = getattr(yaml, "CSafeLoader", yaml.SafeLoader)
DUMPER = getattr(yaml, "CSafeDumper", yaml.SafeDumper)


def tree_of(path: Path):
    """The YAML tree of a shipped file, read once."""
    if path not in _TREES:
        _TREES[path] = yaml.load(path.read_text(), Loader=LOADER)
    return _TREES[path]


def dump(tree) -> str:
    return yaml.dump(tree, Dumper=DUMPER) if tree is not None else ""


@st.composite
def mutated(draw, files: list[Path]):
    """(file, its YAML tree with 1 to 3 mutations)."""
    path = draw(st.sampled_from(files))
    tree = copy.deepcopy(tree_of(path))
    for _ in range(draw(st.integers(1, 3))):
        where = draw(st.sampled_from(paths(tree)))
        how = draw(st.sampled_from(["replace", "delete", "append"]))
        if not where:
            tree = copy.deepcopy(draw(HOSTILE)) if how == "replace" else tree
            continue
        parent = tree
        for k in where[:-1]:
            parent = parent[k]
        key = where[-1]
        if how == "replace":
            parent[key] = copy.deepcopy(draw(HOSTILE))
        elif how == "delete":
            del parent[key]
        elif isinstance(parent[key], list):
            parent[key].append(copy.deepcopy(draw(HOSTILE)))
        else:
            parent[key] = copy.deepcopy(draw(HOSTILE))
        if not isinstance(tree, (dict, list)):
            break
    return path, tree


def finite_and_bounded(office) -> list[str]:
    """What in a loaded office is not finite or out of every real office's range."""
    bad = []
    if not np.all(np.abs(office.walls) <= MAX_COORD_M):
        bad.append("walls")
    for r in office.regions:
        if not np.all(np.abs(r.mean) <= MAX_COORD_M):
            bad.append(f"regions.{r.name}.mean")
        if not np.all(np.isfinite(r.covariance)) or np.abs(r.covariance).max() > MAX_VARIANCE_M2:
            bad.append(f"regions.{r.name}.covariance")
    if not np.all(np.isfinite(office.robot_start)):
        bad.append("robot.start")
    return bad


def priorities():
    return st.one_of(
        st.floats(allow_nan=True, allow_infinity=True),
        st.integers(-5, 20),
        st.booleans(),
    )


def is_number(x) -> bool:
    return isinstance(x, (int, float)) and not isinstance(x, bool) and math.isfinite(x)


def _refused(exc, source) -> str:
    assert str(exc).startswith(f"{source}: "), f"the error names no file: {exc}"
    return "refused"


def check_office(case) -> str:
    path, tree = case
    try:
        office = parse_office(tree, str(path))
    except OfficeError as exc:
        assert exc.key and exc.reason, exc
        return _refused(exc, path)
    assert finite_and_bounded(office) == [], finite_and_bounded(office)
    return "loaded"


@functools.cache
def loaded() -> dict:
    """The shipped offices by name, loaded once: a scenario is applied to the one it names."""
    return {p.stem: load_office(p) for p in OFFICES}


def check_scenario(case) -> str:
    path, tree = case
    try:
        scenario = parse_scenario(tree, str(path))
        offices = loaded()
        applied = apply_scenario(offices.get(scenario.office, offices["default"]), scenario)
    except OfficeError as exc:
        assert exc.key and exc.reason, exc
        return _refused(exc, path)
    assert all(is_number(t.priority) and t.priority > 0 for t in scenario.tasks)
    assert np.all(np.isfinite(applied.robot_start))
    return "loaded"


@functools.cache
def _tmp() -> Path:
    """One scratch directory a process, made on first use."""
    return Path(tempfile.mkdtemp(prefix="errand-fuzz-"))


def check_mdp(case) -> str:
    path, tree = case
    f = _tmp() / path.name
    f.write_text(dump(tree))
    try:
        mdp = load_mdp(f)
    except MDPError as exc:
        return _refused(exc, f)
    assert np.all(np.isfinite(mdp.P)) and math.isfinite(mdp.gamma)
    assert mdp.reward is None or np.all(np.isfinite(mdp.reward))
    return "loaded"


def task_requests():
    names = lambda known: st.one_of(st.sampled_from(known), st.text(max_size=5))  # noqa: E731
    return st.lists(
        st.tuples(names(["mug", "book", "laptop", ""]), names(["alice", "dave", ""]),
                  priorities(), st.booleans()),
        max_size=12,
    )  # fmt: skip


def check_task_requests(requests) -> str:
    """Each request accepted exactly when the queue's rules allow it (a known object with no open
    task, a known person, a finite priority > 0), else refused with a reason."""
    q = TaskQueue(("mug", "book", "laptop"), ("alice", "dave"))
    outcome = "loaded"
    for t, (obj, person, priority, cancel) in enumerate(requests):
        open_for = {x.object_id for x in q.open_tasks()}
        valid = (obj in q.objects and person in q.people and obj not in open_for
                 and is_number(priority) and priority > 0)  # fmt: skip
        try:
            task = q.add(obj, person, priority, t=float(t))
        except TaskError as exc:
            assert not valid and str(exc), (obj, person, priority, exc)
            outcome = "refused"
            continue
        assert valid and task.id == len(q.tasks), (obj, person, priority)
        if cancel:
            q.cancel(task.id, t=t + 0.5)
    return outcome


def _small_bag() -> bytes:
    bag = _tmp() / "small_bag"
    if not bag.exists():
        with BagWriter(bag, chunk_size=256) as w:
            w.add_topic("/chatter", "std_msgs/msg/String")
            for i in range(20):
                data = b"\x00\x01\x00\x00" + (5).to_bytes(4, "little") + b"hello\x00"
                w.write("/chatter", data, 1_000_000 * (i + 1))
    return next(bag.glob("*.mcap")).read_bytes()


@st.composite
def damaged_bag(draw):
    """A small bag's MCAP bytes with one to three bytes flipped, a cut, or bytes inserted."""
    data = bytearray(_small_bag())
    how = draw(st.sampled_from(["flip", "cut", "insert"]))
    if how == "flip":
        for _ in range(draw(st.integers(1, 3))):
            i = draw(st.integers(0, len(data) - 1))
            data[i] ^= draw(st.integers(1, 255))
    elif how == "cut":
        data = data[: draw(st.integers(0, len(data) - 1))]
    else:
        i = draw(st.integers(0, len(data)))
        data[i:i] = draw(st.binary(min_size=1, max_size=16))
    return bytes(data)


def check_bag(data: bytes) -> str:
    """``bag_info`` reports a damaged bag's problems and never raises; reading its messages
    yields them or raises BagError."""
    d = Path(tempfile.mkdtemp(dir=_tmp()))
    (d / "bag_0.mcap").write_bytes(data)
    info = bag_info(d)
    try:
        n = sum(1 for _ in iter_messages(d))
    except BagError as exc:
        assert str(exc)
        return "refused"
    assert info.problems or n == 20, info
    return "loaded" if not info.problems else "refused"


TARGETS = {
    "office": (mutated(OFFICES), check_office),
    "scenario": (mutated(SCENARIOS), check_scenario),
    "mdp": (mutated(MDPS), check_mdp),
    "task_requests": (task_requests(), check_task_requests),
    "bag": (damaged_bag(), check_bag),
}
