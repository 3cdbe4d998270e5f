"""The approach of PICK_UP and DELIVER: find the entity with the robot's own depth camera, then
drive to within reach of where it was seen.

Phases: ``goto`` (follow the planner's path towards the region mean, looking ahead as it drives,
and stop ``LOOK_STANDOFF_M`` short of it, so that the region is in view and the robot does not
stand on what it looks for), ``look`` (turn on the spot, one full turn at most), ``close`` (drive
straight at a stand-off point half a reach short of the last sighting: the entity is in view, so
the line to it is clear), ``hold`` (stand still while the arm works). A look every
``LOOK_PERIOD_S`` re-aims ``close`` at a walking person, and sends a ``hold`` whose person walked
nearly out of reach back to ``close``. When the first full turn does not show the entity (another
entity in front of it, say), the robot looks once more from across the region (``SECOND_LOOK_M``
past the mean, on the line from where it stood) before the command fails.
"""

from __future__ import annotations

import numpy as np

#: Seconds between two looks through the depth camera while approaching.
LOOK_PERIOD_S = 0.25
#: The first look is taken this far short of the region mean, m.
LOOK_STANDOFF_M = 1.0
#: The second look is taken this far past the region mean, m.
SECOND_LOOK_M = 0.9


def sighting(
    camera_pose: np.ndarray,
    ranges: np.ndarray,
    labels: np.ndarray,
    config,
    label: int,
    radius: float,
) -> np.ndarray | None:
    """Where the depth scan (ranges, labels (B,), sensor ``config``) from ``camera_pose`` shows
    the entity of ``label``: the middle of its beams, at the middle beam's range plus the entity's
    radius; None when no beam hits it."""
    beams = np.flatnonzero((labels == label) & np.isfinite(ranges))
    if beams.size == 0:
        return None
    angles = camera_pose[2] + config.angles()
    bearing = 0.5 * (angles[beams[0]] + angles[beams[-1]])
    r = float(ranges[beams[len(beams) // 2]]) + radius
    return camera_pose[:2] + r * np.array([np.cos(bearing), np.sin(bearing)])


class Approach:
    """The approach state of one PICK_UP or DELIVER command."""

    def __init__(self, label: int, radius: float, goal: np.ndarray | None, t: float):
        self.label, self.radius = label, radius
        self.goal = goal  # the region mean, or None: look where the robot stands
        self.mean = goal
        self.standoff = LOOK_STANDOFF_M  # how close to ``goal`` the goto phase ends
        self.second_look_done = goal is None
        self.phase = "goto" if goal is not None else "look"
        self.phase_start = t
        self.target: np.ndarray | None = None
        self.next_look = t

    def enter(self, phase: str, t: float) -> None:
        self.phase, self.phase_start = phase, t

    def stand_off(self, robot_xy: np.ndarray, reach_m: float) -> np.ndarray:
        """A point half a reach short of the target, on the line from the robot."""
        d = self.target - robot_xy
        n = float(np.hypot(*d))
        if n <= 0.5 * reach_m:
            return robot_xy.copy()
        return self.target - d / n * 0.5 * reach_m
