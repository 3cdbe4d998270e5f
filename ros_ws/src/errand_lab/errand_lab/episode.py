"""One headless delivery episode, made and run the same way by every trainer and benchmark.

``make_episode`` builds an :class:`Episode` from an office (a name under ``config/offices``, a
generated office ``generated-SEED``, a YAML file, or an ``Office``) and a scenario (a
``Scenario``, a scenario file, or a seed from which ``n_tasks`` tasks are generated): the
simulator's ``World`` at the headless physics step, the policy's ``OfficeGeometry`` and the
scenario's tasks. ``run_spec`` runs a PolicySpec's policy on it with the reward the spec names,
``run_episode`` any policy (``errand.headless.run_delivery``: the same core objects as the node
graph); both return an :class:`Outcome` whose completion times are capped at the time limit, so an
unfinished task counts as the limit.

    ep = make_episode("default", seed=3, n_tasks=4)
    out = run_spec(ep, PolicySpec("manual"), rng=np.random.default_rng(3))
    out.total_s, out.finished      # or run_episode(ep, policy, ...) for a policy of your own
"""

from __future__ import annotations

import time
from dataclasses import dataclass, replace
from functools import cached_property
from pathlib import Path

import numpy as np
from errand.headless import EpisodeResult, office_models, run_delivery
from errand.policy import Reward
from errand.policy.features import OfficeGeometry
from errand.policy.spec import PolicyContext, PolicySpec, make_policy
from errand.tracking import FilterConfig
from errand_spec.codes import PERSON
from office_sim import (
    CONFIG_DIR,
    Office,
    Scenario,
    SimConfig,
    World,
    apply_scenario,
    generate_scenario,
    load_office,
    load_scenario,
    office_path,
)
from office_sim.generate import load_generated

from . import oracle  # noqa: F401 (registers the oracle kinds)

#: The headless physics step. The graph's simulator steps at 0.01 s; 0.05 s gave the same
#: completion times within 1.5 s on four seeds of default_three_tasks and is 1.8x faster
#: (docs/decisions.md 33).
PHYSICS_DT = 0.05
#: The shipped offices, and the prefix of a generated one (``generated-SEED``).
SHIPPED_OFFICES = ("default", "twin_corridor")
GENERATED = "generated"
#: The generated offices' kinds, by the layout office_sim.generate draws: ``generated`` (rooms
#: north of a corridor) and ``generated_two_sided`` (rooms on both sides of one). ``KIND`` is a
#: new office per training episode, ``KIND-SEED`` the office of that seed.
GENERATED_KINDS = {GENERATED: "corridor", f"{GENERATED}_two_sided": "two_sided"}


def generated_kind(name: str) -> tuple[str, int | None] | None:
    """(layout, seed or None) of a generated office's name (``KIND`` or ``KIND-SEED``), None for
    any other name."""
    kind, sep, seed = name.partition("-")
    if kind not in GENERATED_KINDS or (sep and not seed.isdigit()):
        return None
    return GENERATED_KINDS[kind], (int(seed) if sep else None)


#: The repository (config/, runs/); where the package is installed elsewhere, the working
#: directory.
ROOT = CONFIG_DIR.parent if CONFIG_DIR.is_dir() else Path.cwd()


@dataclass(frozen=True)
class Episode:
    """What one episode runs on: the office (restricted to the scenario's people and objects),
    the scenario, the simulator and the policy's geometry of the office."""

    office: Office
    scenario: Scenario
    world: World
    geometry: OfficeGeometry

    @property
    def tasks(self) -> list[tuple[str, str, float]]:
        """The scenario's tasks as (object, person, priority)."""
        return [(t.object_id, t.person_id, t.priority) for t in self.scenario.tasks]

    @cached_property
    def context(self) -> PolicyContext:
        """What ``errand.policy.spec.make_policy`` builds a policy of this episode on: the
        geometry, the people's motion models (as /office gives them to policy_node) and the
        world (the oracles' ground truth)."""
        _, priors, _ = office_models(self.world.office)
        kinds = {e.id: e.kind for e in self.world.office.entities}
        people = {p.id: p for p in priors if kinds[p.id] == PERSON}
        return PolicyContext(self.geometry, people, self.world)


@dataclass(frozen=True)
class Outcome:
    """An episode's result (``result``: every decision, outcome and attempt) and its figures,
    each task's completion time capped at ``time_limit_s``."""

    result: EpisodeResult
    time_limit_s: float
    wall_s: float
    #: The policy that ran (a learner's weights are its own after the episode).
    policy: object = None

    @property
    def completion_s(self) -> np.ndarray:
        """(T,) each task's completion time, the limit where it was not finished."""
        times = np.array(list(self.result.completion_s.values()), dtype=float)
        return np.where(np.isfinite(times), times, self.time_limit_s)

    @property
    def total_s(self) -> float:
        """Sim time until every task was finished (the thesis' total completion time)."""
        return float(self.completion_s.max()) if self.completion_s.size else 0.0

    @property
    def sum_s(self) -> float:
        return float(self.completion_s.sum())

    @property
    def finished(self) -> bool:
        return bool(self.result.finished)

    @property
    def unfinished_tasks(self) -> int:
        return int((~np.isfinite(list(self.result.completion_s.values()))).sum())


def load_office_named(name: str | Path | Office, gen_seed: int | None = None) -> Office:
    """An office by name (``config/offices/NAME.yaml``), YAML path, a generated one
    (``generated-SEED``, ``generated_two_sided-SEED``, or the kind alone with ``gen_seed``); an
    ``Office`` is returned as it is."""
    if isinstance(name, Office):
        return name
    name = str(name)
    gen = generated_kind(name)
    if gen is not None:
        layout, seed = gen
        return load_generated(int(gen_seed or 0) if seed is None else seed, layout)
    return load_office(office_path(name, CONFIG_DIR))


def office_exists(name: str) -> bool:
    """``name`` names an office ``load_office_named`` can load (a file is checked to exist)."""
    if generated_kind(name) is not None:
        return True
    return office_path(name, CONFIG_DIR).is_file()


_GEOMETRY: dict = {}


def office_geometry(office: Office, world: World) -> OfficeGeometry:
    """The policy's geometry of ``office``: its regions, walls, the world's region graph and the
    depth camera's range (what the graph's policy builds from /office:
    errand_ros.convert.office_msgs). Built once per office in a process (it raycasts the regions'
    visibility)."""
    key = (office.source, office.name, world.config.depth.range_max_m)
    geo = _GEOMETRY.get(key)
    if geo is None:
        geo = OfficeGeometry.build(
            [(r.name, r.mean, r.covariance) for r in office.regions],
            np.asarray(office.walls),
            world.region_graph(),
            camera_range_m=world.config.depth.range_max_m,
        )
        if len(_GEOMETRY) > 64:
            _GEOMETRY.clear()
        _GEOMETRY[key] = geo
    return geo


def make_episode(
    office: str | Path | Office,
    scenario: Scenario | str | Path | None = None,
    *,
    seed: int = 0,
    n_tasks: int = 3,
    gen_seed: int | None = None,
    physics_dt: float = PHYSICS_DT,
) -> Episode:
    """The episode of ``scenario`` (an object or a file, its own world seed) in ``office``. With
    no scenario, ``n_tasks`` tasks and their objects, with every person, are generated from
    ``seed`` (``generate_scenario(office, seed, n_tasks, objects="tasks")``)."""
    off = load_office_named(office, gen_seed)
    if scenario is None:
        scenario = generate_scenario(off, seed, n_tasks, objects="tasks")
    elif isinstance(scenario, (str, Path)):
        scenario = load_scenario(scenario)
    world = World(apply_scenario(off, scenario), scenario, SimConfig(physics_dt=physics_dt))
    return Episode(off, scenario, world, office_geometry(off, world))


def scenario_with_seed(scenario: Scenario | str | Path, seed: int) -> Scenario:
    """A scenario (object or file) with its world seed replaced."""
    if isinstance(scenario, (str, Path)):
        scenario = load_scenario(scenario)
    return replace(scenario, seed=seed)


def run_episode(
    episode: Episode,
    policy,
    *,
    rng: np.random.Generator,
    filter_type: str = "region",
    particles: int = 300,
    lag_updates: int | None = None,
    time_limit_s: float = 1800.0,
    reward: Reward = Reward(),
    charge_thinking: bool | float = True,
) -> Outcome:
    """Run ``policy`` on ``episode`` until its tasks are finished or ``time_limit_s`` passes;
    the tracker has ``particles`` per entity (and ``lag_updates`` of smoothing ancestry); a
    planner's thinking is charged to the sim clock (``charge_thinking``: X sim seconds a wall
    second if a number, as the graph at real-time factor X)."""
    config = FilterConfig(particles)
    if lag_updates is not None:
        config = FilterConfig(particles, lag=lag_updates)
    t0 = time.perf_counter()
    result = run_delivery(
        episode.world,
        episode.tasks,
        policy,
        rng=rng,
        filter_type=filter_type,
        config=config,
        time_limit_s=time_limit_s,
        reward=reward,
        charge_thinking=charge_thinking,
    )
    return Outcome(result, time_limit_s, time.perf_counter() - t0, policy)


def run_spec(episode: Episode, spec: PolicySpec, *, rng: np.random.Generator,
             policy_rng: np.random.Generator | None = None, **kw) -> Outcome:  # fmt: skip
    """The policy of ``spec`` (``make_policy`` on the episode's context; its draws from
    ``policy_rng``) run on ``episode`` with the reward the spec names; ``kw`` are
    :func:`run_episode`'s."""
    policy = make_policy(spec, episode.context, rng=policy_rng)
    return run_episode(episode, policy, rng=rng, reward=spec.reward.build(), **kw)
