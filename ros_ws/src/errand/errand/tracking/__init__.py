"""errand.tracking: region-based particle filter with fixed-lag smoothing, and the bootstrap
baseline (thesis 7.2-7.4)."""

from .filters import (
    FILTER_TYPES,
    BeliefFilter,
    BootstrapFilter,
    Evidence,
    FilterConfig,
    RegionFilter,
    make_filter,
    reachable,
)
from .models import EntityPrior, RegionSet, tracking_models
from .resampling import effective_sample_size, systematic_rows
from .tracker import Tracker, TrackerObservation

__all__ = [
    "FILTER_TYPES",
    "BeliefFilter",
    "BootstrapFilter",
    "EntityPrior",
    "Evidence",
    "FilterConfig",
    "RegionFilter",
    "RegionSet",
    "Tracker",
    "TrackerObservation",
    "effective_sample_size",
    "make_filter",
    "reachable",
    "systematic_rows",
    "tracking_models",
]
