"""Scenarios: which office, which people and objects, where they start, the tasks, and the seed.

A scenario file (``config/scenarios/*.yaml``)::

    office: default             # a name under config/offices/ or a path to an office file
    seed: 7
    people: [alice, bob]        # optional; default every person of the office
    objects: [mug, book]        # optional; default every object
    initial_regions: {alice: lab_desk}   # optional; the rest are drawn from their priors
    robot_start: [12.5, 1.0, 0.0]        # optional; default the office's
    liveliness: 2               # optional; people's transition matrices P^2 (default 1)
    tasks:
      - {object: mug, person: alice, priority: 5}
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace
from pathlib import Path

import numpy as np

from .office import PERSON, Office, OfficeError, finite, numbers, read_yaml


@dataclass(frozen=True)
class TaskSpec:
    object_id: str
    person_id: str
    priority: float


@dataclass(frozen=True)
class Scenario:
    office: str = "default"
    seed: int = 0
    people: tuple[str, ...] | None = None
    objects: tuple[str, ...] | None = None
    initial_regions: dict = field(default_factory=dict)
    robot_start: tuple[float, float, float] | None = None
    tasks: tuple[TaskSpec, ...] = ()
    source: str = "<scenario>"
    #: People's region transition matrices are raised to this power (P^n: region changes about n
    #: times as often), for the simulator and for every model read from the office alike.
    liveliness: int = 1


def parse_scenario(data: dict, source: str = "<scenario>") -> Scenario:
    """Check the shape of a scenario mapping. Names are checked against the office by
    :func:`apply_scenario`."""
    if not isinstance(data, dict):
        raise OfficeError(source, "<top>", "expected a mapping")
    known = {
        "office",
        "seed",
        "people",
        "objects",
        "initial_regions",
        "robot_start",
        "tasks",
        "liveliness",
    }
    for k in data:
        if k not in known:
            raise OfficeError(
                source, str(k) or repr(k), f"unknown key (known: {', '.join(sorted(known))})"
            )
    office = data.get("office", "default")
    if not isinstance(office, str) or not office:
        raise OfficeError(source, "office", f"expected an office name or path, got {office!r}")
    seed = data.get("seed", 0)
    if not isinstance(seed, int) or isinstance(seed, bool) or not 0 <= seed < 2**63:
        raise OfficeError(source, "seed", f"must be an integer >= 0 (below 2^63), got {seed!r}")
    lively = data.get("liveliness", 1)
    if not isinstance(lively, int) or isinstance(lively, bool) or not 1 <= lively <= 100:
        raise OfficeError(source, "liveliness", f"must be an integer in [1, 100], got {lively!r}")
    tasks = []
    raw_tasks = data.get("tasks") or []
    if not isinstance(raw_tasks, list):
        raise OfficeError(source, "tasks", "expected a list of {object, person, priority}")
    for i, t in enumerate(raw_tasks):
        if not isinstance(t, dict) or "object" not in t or "person" not in t:
            raise OfficeError(source, f"tasks[{i}]", "expected {object, person, priority}")
        for k in ("object", "person"):
            _name_of(source, f"tasks[{i}].{k}", t[k])
        prio = t.get("priority", 1.0)
        if not finite(prio) or not prio > 0:
            raise OfficeError(
                source, f"tasks[{i}].priority", f"must be > 0 and finite, got {prio!r}"
            )
        tasks.append(TaskSpec(t["object"], t["person"], float(prio)))
    start = data.get("robot_start")
    if start is not None:
        start = tuple(float(v) for v in numbers(source, "robot_start", start, 3))
    ppl, objs = (_names(source, k, data.get(k)) for k in ("people", "objects"))
    init = data.get("initial_regions") or {}
    if not isinstance(init, dict):
        raise OfficeError(source, "initial_regions", "expected a mapping {entity: region}")
    for eid, region in init.items():
        _name_of(source, "initial_regions", eid)
        _name_of(source, f"initial_regions.{eid}", region)
    return Scenario(
        office=office,
        seed=seed,
        people=ppl,
        objects=objs,
        initial_regions=dict(init),
        robot_start=start,
        tasks=tuple(tasks),
        source=source,
        liveliness=lively,
    )


def _name_of(source, key, value) -> str:
    if not isinstance(value, str) or not value:
        raise OfficeError(source, key, f"expected a non-empty name, got {value!r}")
    return value


def _names(source, key, value) -> tuple[str, ...] | None:
    """None (absent: every one), or a list of names."""
    if value is None:
        return None
    if not isinstance(value, list):
        raise OfficeError(source, key, f"expected a list of names, got {value!r}")
    return tuple(_name_of(source, f"{key}[{i}]", v) for i, v in enumerate(value))


def load_scenario(path: str | Path) -> Scenario:
    """Read and check a scenario YAML file; raises :class:`OfficeError`."""
    return parse_scenario(read_yaml(path), str(path))


def apply_scenario(office: Office, scenario: Scenario) -> Office:
    """The office restricted to the scenario's people and objects, every name checked."""
    src = scenario.source
    keep = []
    for kind_key, wanted, pool in (
        ("people", scenario.people, office.people),
        ("objects", scenario.objects, office.objects),
    ):
        pool_ids = [e.id for e in pool]
        if wanted is None:
            keep += list(pool)
            continue
        for w in wanted:
            if w not in pool_ids:
                what = "object" if kind_key == "objects" else "person"
                raise OfficeError(
                    src,
                    kind_key,
                    f"unknown {what} '{w}' in office '{office.name}' "
                    f"(known: {', '.join(pool_ids)})",
                )
        keep += [e for e in pool if e.id in wanted]
    kept = {e.id for e in keep}
    for eid, region in scenario.initial_regions.items():
        if eid not in kept:
            raise OfficeError(
                src,
                f"initial_regions.{eid}",
                f"unknown entity '{eid}' (known: {', '.join(sorted(kept))})",
            )
        if region not in office.region_index:
            raise OfficeError(
                src,
                f"initial_regions.{eid}",
                f"unknown region '{region}' (known: {', '.join(office.region_index)})",
            )
    people = {e.id for e in keep if e.kind == PERSON}
    objects = {e.id for e in keep if e.kind != PERSON}
    for i, t in enumerate(scenario.tasks):
        if t.object_id not in objects:
            raise OfficeError(
                src,
                f"tasks[{i}].object",
                f"unknown object '{t.object_id}' (known: {', '.join(sorted(objects))})",
            )
        if t.person_id not in people:
            raise OfficeError(
                src,
                f"tasks[{i}].person",
                f"unknown person '{t.person_id}' (known: {', '.join(sorted(people))})",
            )
    start = (
        np.asarray(scenario.robot_start)
        if scenario.robot_start is not None
        else office.robot_start
    )
    if scenario.liveliness != 1:
        keep = [
            replace(e, transition=np.linalg.matrix_power(e.transition, scenario.liveliness))
            if e.kind == PERSON
            else e
            for e in keep
        ]
    return replace(office, entities=tuple(keep), robot_start=start)


def generate_scenario(
    office: Office,
    seed: int,
    num_tasks: int = 3,
    priority_range: tuple[float, float] = (1.0, 10.0),
    objects: str | tuple[str, ...] = "all",
) -> Scenario:
    """A random scenario on ``office``: initial regions from the priors, and ``num_tasks`` tasks
    for distinct objects with random people and integer priorities.

    ``objects``: ``"all"`` (every object of the office is there), ``"tasks"`` (only the tasks'
    objects: the tracker tracks what the tasks need, and an episode costs what its size needs), or
    a tuple of object ids (only those, the tasks drawn among them). Every person is always there.
    ``"all"`` and ``"tasks"`` draw the same tasks and initial regions for a seed.
    """
    rng = np.random.default_rng(seed)
    people = [e.id for e in office.people]
    objects_all = [e.id for e in office.objects]
    if isinstance(objects, str):
        if objects not in ("all", "tasks"):
            raise ValueError(f"objects={objects!r}: expected 'all', 'tasks' or a tuple of ids")
        pool = objects_all
    else:
        unknown = [o for o in objects if o not in objects_all]
        if unknown:
            raise ValueError(f"unknown objects {unknown} in office '{office.name}'")
        pool = [o for o in objects_all if o in objects]
    if num_tasks > len(pool):
        raise ValueError(
            f"num_tasks={num_tasks} exceeds the {len(pool)} objects of '{office.name}'"
        )
    if not people:
        raise ValueError(f"office '{office.name}' has no people")
    names = [r.name for r in office.regions]
    init = {e.id: names[rng.choice(len(names), p=e.prior)] for e in office.entities}
    chosen = rng.choice(len(pool), size=num_tasks, replace=False)
    lo, hi = priority_range
    tasks = tuple(
        TaskSpec(
            pool[int(i)],
            people[int(rng.integers(len(people)))],
            float(rng.integers(int(lo), int(hi) + 1)),
        )
        for i in chosen
    )
    kept = (
        None
        if objects == "all"
        else tuple(t.object_id for t in tasks)
        if objects == "tasks"
        else tuple(pool)
    )
    if kept is not None:
        init = {e: r for e, r in init.items() if e in people or e in kept}
    return Scenario(
        office=office.name,
        seed=seed,
        objects=kept,
        initial_regions=init,
        tasks=tasks,
        source=f"<generated seed={seed}>",
    )


def scenario_to_dict(s: Scenario) -> dict:
    out = {"office": s.office, "seed": s.seed}
    if s.people is not None:
        out["people"] = list(s.people)
    if s.objects is not None:
        out["objects"] = list(s.objects)
    if s.initial_regions:
        out["initial_regions"] = dict(s.initial_regions)
    if s.robot_start is not None:
        out["robot_start"] = list(s.robot_start)
    if s.liveliness != 1:
        out["liveliness"] = s.liveliness
    out["tasks"] = [
        {"object": t.object_id, "person": t.person_id, "priority": t.priority} for t in s.tasks
    ]
    return out
