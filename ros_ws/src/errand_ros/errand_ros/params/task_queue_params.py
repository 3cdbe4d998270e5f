"""The parameters of task_queue_node (each with its range; read-only) and the config they are
read into once, with the tasks of the scenario they name."""

from __future__ import annotations

from dataclasses import dataclass

from errand_ros.params.descriptors import Param, ParameterError, build, check_fields

PARAMS = [
    Param(
        "journal",
        "",
        "append-only task journal (JSON lines), replayed at start; empty = in memory only "
        "(a restart then loses every task)",
    ),
    Param(
        "scenario",
        "",
        "scenario YAML whose tasks are loaded into an empty journal (empty = none)",
    ),
    Param(
        "publish_period_s", 1.0, "/tasks is published on change and this often, sim s", (0.1, 60.0)
    ),
    Param(
        "max_failed_acts",
        8,
        "failure budget: a task fails once this many of its commands have failed (pick-ups and "
        "deliveries that failed or timed out, moves that failed) (0 = no budget)",
        (0, 1000),
    ),
]


@dataclass(frozen=True)
class TaskQueueNodeConfig:
    """task_queue_node's parameters (``PARAMS``), read once: the journal, the scenario and its
    tasks as (object, person, priority), how often /tasks goes out, and the failure budget."""

    journal: str
    scenario: str
    publish_period_s: float
    max_failed_acts: int
    scenario_tasks: tuple[tuple[str, str, float], ...]

    def __post_init__(self):
        check_fields(self, PARAMS)


def config_from(p: dict) -> TaskQueueNodeConfig:
    """The node's config of the declared parameters ``p``, with the scenario's tasks loaded (a
    scenario office_sim refuses raises ParameterError naming ``scenario``)."""
    tasks = ()
    if p["scenario"]:
        try:
            from office_sim import load_scenario

            tasks = tuple((t.object_id, t.person_id, t.priority)
                          for t in load_scenario(p["scenario"]).tasks)  # fmt: skip
        except ValueError as exc:
            raise ParameterError(f"parameter 'scenario': {exc}") from None
    return build(TaskQueueNodeConfig, p, scenario_tasks=tasks)
