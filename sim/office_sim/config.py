"""The simulator's parameters: one frozen dataclass, each field with its range and description
(:mod:`errand_spec`)."""

from __future__ import annotations

from dataclasses import dataclass

from .sensors import ScanConfig, depth_config, laser_config
from errand_spec import check_fields, spec


@dataclass(frozen=True)
class SimConfig:
    """Physical and sensing parameters of the simulator. Units in the names; SI throughout."""

    physics_dt: float = spec(0.01, 1e-4, 0.1, "physics step, sim seconds")
    substeps: int = spec(2, 1, 50, "pymunk sub-steps per physics step")
    motion_dt: float = spec(0.1, 1e-4, 10.0, "people's motion step, sim seconds")
    robot_radius_m: float = spec(0.2, 0.05, 1.0, "robot body radius, m")
    max_speed_mps: float = spec(0.8, 0.0, 5.0, "robot top speed, m/s", lo_open=True)
    max_turn_rps: float = spec(1.5, 0.0, 20.0, "robot top yaw rate, rad/s", lo_open=True)
    goal_tolerance_m: float = spec(0.3, 0.01, 5.0, "MOVE_TO ends this close to the region mean, m")
    lookahead_m: float = spec(0.6, 0.05, 5.0, "pure pursuit look-ahead, m")
    reach_m: float = spec(1.0, 0.0, 5.0, "pick-up and hand-over reach, m", lo_open=True)
    manipulation_time_s: float = spec(1.0, 0.0, 60.0, "grasp or hand-over time, s")
    approach_timeout_s: float = spec(
        120.0, 1.0, 3600.0, "PICK_UP and DELIVER with duration_s 0 time out after this, s"
    )
    carry_capacity: int = spec(1, 1, 10, "objects the robot can hold at once")
    return_after_s: float = spec(
        0.0, 0.0, 1e6, "a handed-over object is back in the office this long after, s (0: never)"
    )
    person_step_std_m: float = spec(0.05, 0.0, 1.0, "people's Brownian step per 0.1 s, m")
    walk_speed_mps: float = spec(1.0, 0.0, 5.0, "people's walking speed, m/s", lo_open=True)
    camera_offset_m: float = spec(0.1, 0.0, 1.0, "depth camera ahead of base_link, m")
    map_resolution_m: float = spec(0.05, 0.01, 1.0, "/map cell size, m")
    plan_resolution_m: float = spec(0.1, 0.01, 1.0, "planning grid cell size, m")
    laser: ScanConfig = laser_config()
    depth: ScanConfig = depth_config()

    def __post_init__(self):
        check_fields(self)
        if self.motion_dt < self.physics_dt:
            raise ValueError(f"motion_dt={self.motion_dt} is below physics_dt={self.physics_dt}")

    def steps(self, period_s: float) -> int:
        """Whole physics steps in ``period_s``."""
        return max(1, int(round(period_s / self.physics_dt)))
