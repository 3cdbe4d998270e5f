"""The parameters of player_node (each with its range) and the config they are read into
once."""

from __future__ import annotations

from dataclasses import dataclass

from errand_ros.params.descriptors import Param, build, check_fields

PARAMS = [
    Param("bag", "", "bag directory (or .mcap file) to play"),
    Param("rate", 1.0, "playback speed: recorded seconds per wall second", (0.01, 1000.0)),
    Param("start_offset_s", 0.0, "skip this many recorded seconds from the start", (0.0, 1e9)),
    Param("topics", ["all"], "topics to play: 'all', or a list of names"),
    Param("loop", False, "start again at the end"),
    Param("stats_file", "", "write timing statistics (JSON) here when done"),
    Param(
        "clock_rate_hz",
        100.0,
        "publish /clock from the bag's log times this often (recorded time) and before every "
        "message, as ros2 bag play --clock does; 0 = play the bag's own /clock, if it has one",
        (0.0, 10000.0),
    ),
    Param(
        "wait_for_topics",
        [""],
        "before playing, wait (at most 30 wall s) until each of these topics has a subscriber "
        "(the live nodes' inputs: nothing played is missed at the start)",
    ),
]


@dataclass(frozen=True)
class PlayerNodeConfig:
    """player_node's parameters (``PARAMS``), read once: the bag and its topics to play, the
    speed, the start offset, looping, the statistics file, the /clock rate, and the live
    topics whose subscribers it waits for."""

    bag: str
    rate: float
    start_offset_s: float
    topics: tuple[str, ...]
    loop: bool
    stats_file: str
    clock_rate_hz: float
    wait_for_topics: tuple[str, ...]

    def __post_init__(self):
        if not self.bag:
            raise ValueError("parameter 'bag' is empty: name the bag to play")
        check_fields(self, PARAMS)


def config_from(p: dict) -> PlayerNodeConfig:
    """The node's config of the declared parameters ``p`` (ParameterError naming a bad one)."""
    lists = {k: tuple(p[k]) for k in ("topics", "wait_for_topics")}
    return build(PlayerNodeConfig, {**p, **lists})
