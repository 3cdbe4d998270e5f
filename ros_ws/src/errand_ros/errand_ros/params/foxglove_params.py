"""The parameters of foxglove_node and the config they are read into once."""

from __future__ import annotations

from dataclasses import dataclass

from errand_ros.params.descriptors import Param, build, check_fields

PARAMS = [
    Param("host", "127.0.0.1", "the address the Foxglove WebSocket server binds (loopback)"),
    Param("port", 8765, "its TCP port (0: any free one, logged)", (0, 65535)),
    Param(
        "message_backlog_size",
        1024,
        "messages buffered per client before the oldest are dropped",
        (1, 1_000_000),
    ),
]


@dataclass(frozen=True)
class FoxgloveNodeConfig:
    """foxglove_node's parameters (``PARAMS``), read once: where the server listens and how much
    it buffers for a slow client."""

    host: str
    port: int
    message_backlog_size: int

    def __post_init__(self):
        check_fields(self, PARAMS)


def config_from(p: dict) -> FoxgloveNodeConfig:
    """The node's config of the declared parameters ``p`` (ParameterError naming a bad one)."""
    return build(FoxgloveNodeConfig, p)
