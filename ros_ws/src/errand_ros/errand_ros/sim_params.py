"""The parameters of sim_node (each with its range; read-only)."""

from __future__ import annotations

from errand_ros.params import Param
from office_sim import CONFIG_DIR
from office_sim.config import SimConfig
from office_sim.sensors import ScanConfig

#: ScanConfig field -> parameter name after the sensor's prefix (laser_ or depth_).
SCAN_PARAMS = {
    "num_beams": "beams",
    "range_max_m": "range_max_m",
    "range_noise_std_m": "noise_std_m",
}
#: SimConfig fields that are parameters of the same name.
SIM_CONFIG_PARAMS = ("camera_offset_m", "max_speed_mps", "reach_m", "manipulation_time_s")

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
