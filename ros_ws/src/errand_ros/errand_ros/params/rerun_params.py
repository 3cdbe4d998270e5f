"""The parameters of rerun_node and the config they are read into once."""

from __future__ import annotations

from dataclasses import dataclass

from errand_ros.params.descriptors import Param, build, check_fields

PARAMS = [
    Param(
        "mode",
        "save",
        "save: write an .rrd file; viewer: spawn the native viewer; connect: "
        "send to a running viewer or web server at url",
        choices=("save", "viewer", "connect"),
    ),
    Param("file", "errand.rrd", "the .rrd file of mode save"),
    Param("url", "rerun+http://127.0.0.1:9876/proxy", "gRPC address of mode connect"),
]


@dataclass(frozen=True)
class RerunNodeConfig:
    """rerun_node's parameters (``PARAMS``), read once: where the recording goes."""

    mode: str
    file: str
    url: str

    def __post_init__(self):
        check_fields(self, PARAMS)

    @property
    def where(self) -> str:
        """The file of mode save, the url of mode connect, or 'viewer'."""
        return {"save": self.file, "connect": self.url}.get(self.mode, "viewer")


def config_from(p: dict) -> RerunNodeConfig:
    """The node's config of the declared parameters ``p`` (ParameterError naming a bad one)."""
    return build(RerunNodeConfig, p)
