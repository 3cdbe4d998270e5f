"""Each node's parameters are read once into a frozen config (errand_ros.params.<node>_params)
whose ``__post_init__`` holds every field to its parameter's range, with the message the node's
start gives (the node tests check it through the node)."""

import dataclasses
import importlib

import pytest

from errand_ros.params.descriptors import ParameterError

#: node -> parameters a valid config needs besides the defaults.
NODES = {
    "sim": {},
    "observation": {},
    "tracker": {},
    "task_queue": {},
    "policy": {},
    "recorder": {"bag": "a_bag"},
    "player": {"bag": "a_bag"},
    "rerun": {},
}


def default_config(node: str, **values):
    """``node``'s config of its parameters' defaults (and ``values``)."""
    mod = importlib.import_module(f"errand_ros.params.{node}_params")
    return mod.config_from({**{p.name: p.default for p in mod.PARAMS}, **NODES[node], **values})


@pytest.mark.parametrize("node", NODES)
def test_a_config_is_frozen(node):
    config = default_config(node)
    field = dataclasses.fields(config)[0].name
    with pytest.raises(dataclasses.FrozenInstanceError):
        setattr(config, field, None)


@pytest.mark.parametrize(
    "node,field,value,expected",
    [
        ("sim", "real_time_factor", -1.0, "parameter 'real_time_factor' = -1.0 is out of range"),
        ("sim", "laser_rate_hz", 7.0, "'laser_rate_hz' = 7.0: its period must be a whole number"),
        (
            "observation",
            "odom_buffer",
            1,
            "parameter 'odom_buffer' = 1 is out of range [2, 100000]",
        ),
        ("tracker", "filter_type", "kalman", "'kalman' is not one of {region, bootstrap}"),
        ("tracker", "particle_subsample", -1, "'particle_subsample' = -1 is out of range [0, "),
        ("task_queue", "publish_period_s", 0.0, "'publish_period_s' = 0.0 is out of range [0.1, "),
        ("policy", "decide_period_s", 0.0, "'decide_period_s' = 0.0 is out of range [0.05, 60.0]"),
        ("recorder", "bag", "", "parameter 'bag' is empty: name the bag directory to create"),
        ("recorder", "queue_depth", -1, "parameter 'queue_depth' = -1 is out of range [0, "),
        ("player", "bag", "", "parameter 'bag' is empty: name the bag to play"),
        ("player", "rate", 0.0, "parameter 'rate' = 0.0 is out of range [0.01, 1000.0]"),
        ("rerun", "mode", "web", "parameter 'mode' = 'web' is not one of {save, viewer, connect}"),
    ],
)
def test_a_config_refuses_a_value_outside_its_parameters_range(node, field, value, expected):
    config = default_config(node)
    with pytest.raises(ValueError) as err:
        dataclasses.replace(config, **{field: value})
    assert expected in str(err.value)
    with pytest.raises(ParameterError) as err:  # and so does reading the parameters
        default_config(node, **{field: value})
    assert expected in str(err.value)


def test_the_tracker_keeps_the_ancestry_lag_s_needs_and_publishes_lag_back():
    config = default_config("tracker", lag=5, lag_s=30.0, update_period_s=0.5)
    assert config.filter.lag == 5 and config.kept_filter.lag == 60
    assert default_config("tracker", lag=5, lag_s=1.0).kept_filter.lag == 5
    assert default_config("tracker", lag_s=600.0, update_period_s=0.01).kept_filter.lag == 1000


def test_the_sim_config_holds_the_streams_periods_in_physics_steps():
    config = default_config("sim")
    assert config.sim.physics_dt == 0.01
    assert [config.period_steps(r) for r in ("odom_rate_hz", "laser_rate_hz")] == [5, 10]
