"""The parameters of recorder_node (each with its range) and the config they are read into
once."""

from __future__ import annotations

from dataclasses import dataclass

from errand_ros.params.descriptors import Param, build, check_fields

PARAMS = [
    Param("bag", "", "bag directory to create (must not exist, or be empty)"),
    Param(
        "topics",
        ["graph"],
        "topics to record: 'graph' = the errand graph's, 'all' = every topic "
        "discovered, or a list of names",
        read_only=True,
    ),
    Param(
        "discovery_period_s",
        0.5,
        "wall seconds between looks at the graph (new topics in 'all' mode, publisher counts)",
        (0.05, 60.0),
    ),
    Param("chunk_size_kib", 64, "MCAP chunk size, KiB (what a crash can lose)", (1, 65536)),
    Param(
        "ready_when_matched",
        "",
        "comma-separated topics: once each has a matched publisher (or after 30 wall s), publish "
        "/recorder/ready (latched) so a sim started with wait_for_topic can begin",
    ),
    Param(
        "queue_depth",
        0,
        "subscription history depth per topic; 0 = keep all, so that a recorder that falls "
        "behind catches up instead of dropping (lost messages are counted either way)",
        (0, 1_000_000),
    ),
]


@dataclass(frozen=True)
class RecorderNodeConfig:
    """recorder_node's parameters (``PARAMS``), read once: the bag, what to record, how often to
    look at the graph, the MCAP chunk size, the topics to be matched before /recorder/ready,
    and each subscription's depth."""

    bag: str
    topics: tuple[str, ...]
    discovery_period_s: float
    chunk_size_kib: int
    ready_when_matched: str
    queue_depth: int

    def __post_init__(self):
        if not self.bag:
            raise ValueError("parameter 'bag' is empty: name the bag directory to create")
        check_fields(self, PARAMS)

    @property
    def ready_topics(self) -> list[str]:
        """The topics of ``ready_when_matched``."""
        return [t for t in self.ready_when_matched.split(",") if t]


def config_from(p: dict) -> RecorderNodeConfig:
    """The node's config of the declared parameters ``p`` (ParameterError naming a bad one)."""
    return build(RecorderNodeConfig, {**p, "topics": tuple(p["topics"])})
