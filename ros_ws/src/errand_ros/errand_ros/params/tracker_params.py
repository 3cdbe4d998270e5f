"""The parameters of tracker_node (each with its range; read-only) and the config they are read
into once: the FilterConfig (errand.tracking) and the node's own settings."""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass

from errand.tracking import FILTER_TYPES, FilterConfig
from errand_ros.params.descriptors import Param, build, check_fields

#: The most updates of region ancestry the filter keeps, whatever ``lag_s`` asks.
MAX_KEPT_UPDATES = 1000

PARAMS = [
    Param(
        "filter_type",
        "region",
        "region (thesis 7.4) or bootstrap (the Fig. 7.5 baseline)",
        choices=FILTER_TYPES,
    ),
    *(Param.from_field(FilterConfig, f.name) for f in dataclasses.fields(FilterConfig)),
    Param(
        "lag_s",
        0.0,
        "region ancestry kept, sim s, for /tracker/smoothed_at (0 = lag updates only)",
        (0.0, 600.0),
    ),
    Param("update_period_s", 0.5, "the observations' period (lag_s in updates)", (0.01, 10.0)),
    Param("particle_subsample", 100, "particles per entity published in /beliefs", (0, 100_000)),
    Param(
        "markers_period_s",
        1.0,
        "sim s between /beliefs/markers arrays (0 = one with every /beliefs)",
        (0.0, 3600.0),
    ),
    Param("seed", 0, "seed of the filter's random draws", (0, 2**31 - 1)),
    Param(
        "resubscribe_after_s",
        3.0,
        "wall s without /observations, the sim clock running, before the subscription is "
        "rebuilt (0 = never)",
        (0.0, 60.0),
    ),
]


@dataclass(frozen=True)
class TrackerNodeConfig:
    """tracker_node's parameters (``PARAMS``), read once: the filter's type and FilterConfig
    (whose ``lag`` is /beliefs/smoothed's), how much region ancestry /tracker/smoothed_at needs
    (``lag_s`` at one update per ``update_period_s``), the particles published per entity and
    how often they are drawn as markers, the seed, and how long /observations may go quiet
    before its subscription is rebuilt."""

    filter_type: str
    filter: FilterConfig
    lag_s: float
    update_period_s: float
    particle_subsample: int
    markers_period_s: float
    seed: int
    resubscribe_after_s: float

    def __post_init__(self):
        check_fields(self, PARAMS)

    @property
    def kept_filter(self) -> FilterConfig:
        """The filter's config with the region ancestry it keeps: ``lag`` updates, or ``lag_s``
        in updates when that is more (at most MAX_KEPT_UPDATES)."""
        keep = math.ceil(self.lag_s / self.update_period_s - 1e-9)
        lag = min(MAX_KEPT_UPDATES, max(self.filter.lag, keep))
        return dataclasses.replace(self.filter, lag=lag)


def config_from(p: dict) -> TrackerNodeConfig:
    """The node's config of the declared parameters ``p`` (ParameterError naming a bad one)."""
    return build(TrackerNodeConfig, p, filter=build(FilterConfig, p))
