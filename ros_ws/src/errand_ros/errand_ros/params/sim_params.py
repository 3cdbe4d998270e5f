"""The parameters of sim_node (each with its range; read-only) and the config they are read
into once: a SimConfig (office_sim.config) and the node's own settings."""

from __future__ import annotations

from dataclasses import dataclass

from errand_ros.params.descriptors import Param, ParameterError, build, check_fields
from office_sim import CONFIG_DIR
from office_sim.config import SimConfig
from office_sim.sensors import ScanConfig, depth_config, laser_config

#: ScanConfig field -> parameter name after the sensor's prefix (laser_ or depth_).
SCAN_PARAMS = {
    "num_beams": "beams",
    "range_max_m": "range_max_m",
    "range_noise_std_m": "noise_std_m",
}
#: SimConfig fields that are parameters of the same name.
SIM_CONFIG_PARAMS = (
    "camera_offset_m", "max_speed_mps", "reach_m", "manipulation_time_s", "return_after_s",
)  # fmt: skip
#: Rate parameter -> the topics published at that rate.
RATES = {
    "odom_rate_hz": ("/odom", "/tf"),
    "laser_rate_hz": ("/scan",),
    "depth_rate_hz": ("/depth/scan",),
    "ground_truth_rate_hz": ("/ground_truth/entities",),
}

PARAMS = [
    Param("office", "default", "office name under config_dir/offices, or a YAML path"),
    Param("scenario", "", "scenario YAML; empty = a random scenario on the office from seed"),
    Param("config_dir", str(CONFIG_DIR), "directory holding offices/ and scenarios/"),
    Param(
        "seed",
        -1,
        "seed of every random draw; -1 = the scenario's (0 for a generated one)",
        (-1, 2**31 - 1),
    ),
    Param("num_tasks", 3, "tasks of a generated scenario (scenario empty)", (0, 50)),
    Param.from_field(SimConfig, "physics_dt"),
    Param.from_field(SimConfig, "substeps"),
    Param(
        "real_time_factor",
        1.0,
        "sim seconds per wall second; 0 = as fast as possible",
        (0.0, 1000.0),
    ),
    Param(
        "duration_s", 0.0, "stop after this many sim seconds; 0 = run until stopped", (0.0, 1e9)
    ),
    Param("laser_rate_hz", 10.0, "/scan rate, sim time", (0.1, 100.0)),
    Param("depth_rate_hz", 2.0, "/depth/scan rate, sim time", (0.1, 100.0)),
    Param("odom_rate_hz", 20.0, "/odom and /tf rate, sim time", (0.1, 100.0)),
    Param("ground_truth_rate_hz", 2.0, "/ground_truth/entities rate, sim time", (0.1, 100.0)),
    *(
        Param.from_field(ScanConfig, field, f"{sensor}_{name}", default=default)
        for sensor, defaults in (("laser", (360, 10.0, 0.01)), ("depth", (64, 4.0, 0.02)))
        for (field, name), default in zip(SCAN_PARAMS.items(), defaults)
    ),
    Param(
        "depth_fov_rad",
        1.0471975511965976,
        "depth camera horizontal field of view, rad",
        (0.05, 3.14159),
    ),
    *(Param.from_field(SimConfig, f) for f in SIM_CONFIG_PARAMS + ("carry_capacity",)),
    Param(
        "wait_for_subscribers",
        0,
        "before stepping, wait (at most 60 wall s) until every sensor "
        "topic has this many subscribers (a recorder: 1)",
        (0, 100),
    ),
    Param(
        "wait_for_topics",
        [""],
        "before stepping, wait (at most 60 wall s) for a latched message on each of these topics "
        "(a recorder's /recorder/ready; /tasks: the task queue has the office and its tasks)",
    ),
    Param(
        "wait_for_publishers",
        [""],
        "before stepping, wait (at most 60 wall s) until each of these topics has a publisher "
        "(/robot/command: a policy is up; /beliefs: the tracker; /observations: the observation "
        "node)",
    ),
    Param(
        "rtf_log_period_s",
        10.0,
        "log the achieved real-time factor every this many sim s",
        (1.0, 3600.0),
    ),
]


@dataclass(frozen=True)
class SimNodeConfig:
    """sim_node's parameters (``PARAMS``: the defaults, ranges and descriptions), read once: the
    world to make (office, scenario, seed, tasks), the simulator's SimConfig (physics, robot,
    laser and depth camera), the pacing, the streams' rates, and what the graph must have before
    sim time starts."""

    sim: SimConfig
    office: str
    scenario: str
    config_dir: str
    seed: int
    num_tasks: int
    real_time_factor: float
    duration_s: float
    laser_rate_hz: float
    depth_rate_hz: float
    odom_rate_hz: float
    ground_truth_rate_hz: float
    wait_for_subscribers: int
    wait_for_topics: tuple[str, ...]
    wait_for_publishers: tuple[str, ...]
    rtf_log_period_s: float

    def __post_init__(self):
        check_fields(self, PARAMS)
        for rate in RATES:
            self.period_steps(rate)

    def period_steps(self, rate: str) -> int:
        """Physics steps between two publications at the rate parameter ``rate``; ValueError
        unless the period is a whole number of steps."""
        hz, dt = getattr(self, rate), self.sim.physics_dt
        steps = 1.0 / (hz * dt)
        if abs(steps - round(steps)) > 1e-6 * max(1.0, steps) or round(steps) < 1:
            raise ValueError(
                f"parameter '{rate}' = {hz}: its period must be a whole "
                f"number of physics_dt = {dt} s steps"
            )
        return int(round(steps))


def config_from(p: dict) -> SimNodeConfig:
    """The node's config of the declared parameters ``p``: the laser and the depth camera by
    office_sim's own checks, the SimConfig by its fields' ranges; a bad value raises
    ParameterError naming the parameter."""
    try:  # ranges were checked when declaring; this catches combinations
        laser = laser_config(p["laser_beams"], p["laser_range_max_m"], p["laser_noise_std_m"])
        depth = depth_config(
            p["depth_fov_rad"], p["depth_beams"], p["depth_range_max_m"], p["depth_noise_std_m"]
        )
    except ValueError as exc:
        raise ParameterError(f"laser_* / depth_* parameters: {exc}") from None
    sim = build(SimConfig, p, laser=laser, depth=depth)
    lists = {k: tuple(p[k]) for k in ("wait_for_topics", "wait_for_publishers")}
    return build(SimNodeConfig, {**p, **lists}, sim=sim)
