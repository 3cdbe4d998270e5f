"""The planners' test office: three regions on a line, 8 m apart, joined a - b - c; the robot
stands at a. One task: the cup to ann (priority 5); ann stays in c (``STAY``) or walks anywhere
each second (``WALKS``)."""

import numpy as np

from errand.policy import PolicyState, TaskView
from errand.policy.features import OfficeGeometry
from errand.tracking.models import EntityPrior

REGIONS = [("a", (0.0, 0.0), np.eye(2) * 0.1), ("b", (8.0, 0.0), np.eye(2) * 0.1),
           ("c", (16.0, 0.0), np.eye(2) * 0.1)]  # fmt: skip
GEO = OfficeGeometry.build(REGIONS, [], [(0, 1, 8.0), (1, 2, 8.0)], camera_range_m=4.0)
STAY = EntityPrior("ann", np.array([0.0, 0.0, 1.0]), np.eye(3), 1.0)
WALKS = EntityPrior("ann", np.array([0.0, 0.0, 1.0]), np.full((3, 3), 1.0 / 3), 1.0)
TASK = TaskView(1, "cup", "ann", 5.0)


def state(beliefs, held=(), tasks=(TASK,)):
    """The decision's state at t = 0 with the robot at a."""
    return PolicyState(0.0, np.zeros(2), ("a", "b", "c"), GEO.means, beliefs, tuple(held),
                       tuple(tasks))  # fmt: skip
