"""errand.headless: headless runners that compose the simulator and the core objects, the same ones
the nodes use. They take the world as an argument (duck-typed: ``step``, ``depth_scan``,
``camera_pose``, ``ground_truth``, ``config``), so errand never imports the simulator."""

from .delivery_run import Attempt, EpisodeResult, policy_state, run_delivery
from .tracking_run import TrackingRecord, observe, office_models, run_tracking

__all__ = [
    "Attempt",
    "EpisodeResult",
    "TrackingRecord",
    "observe",
    "office_models",
    "policy_state",
    "run_delivery",
    "run_tracking",
]
