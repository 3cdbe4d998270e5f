"""One office geometry for the policy: what the graph's policy builds from /office equals what
the headless runs build from the World, the depth camera's range included."""

import numpy as np
import pytest

from errand_lab.episode import make_episode, office_geometry
from errand_ros.convert.office_msgs import office_geometry as geometry_from_msg
from errand_ros.convert.office_msgs import office_msg
from errand_ros.convert.stamps_frames import to_time
from office_sim import CONFIG_DIR, SimConfig, World, apply_scenario, generate_scenario, load_office
from office_sim.sensors import depth_config


@pytest.mark.parametrize("office,range_m", [("default", None), ("twin_corridor", None),
                                             ("default", 2.5)])  # fmt: skip
def test_the_graph_and_headless_runs_build_the_same_geometry(office, range_m):
    ep = make_episode(office, seed=1, n_tasks=2)
    world = ep.world
    if range_m is not None:  # a camera of another range: /office carries it
        config = SimConfig(physics_dt=0.05, depth=depth_config(range_max_m=range_m))
        world = World(apply_scenario(ep.office, ep.scenario), ep.scenario, config)
    msg = office_msg(world, to_time(0.0))
    assert msg.camera_range_m == world.config.depth.range_max_m
    graph, headless = geometry_from_msg(msg), office_geometry(ep.office, world)
    assert graph.names == headless.names
    for field in ("means", "path", "visibility", "walls", "route_visibility"):
        np.testing.assert_array_equal(getattr(graph, field), getattr(headless, field))
    if range_m is not None:  # and the range matters: a shorter camera sees less
        assert headless.visibility.sum() < ep.geometry.visibility.sum()


def test_the_default_geometry_uses_the_simulators_camera_range():
    office = load_office(CONFIG_DIR / "offices" / "default.yaml")
    scenario = generate_scenario(office, 0, 1, objects="tasks")
    world = World(apply_scenario(office, scenario), scenario, SimConfig())
    assert office_msg(world, to_time(0.0)).camera_range_m == SimConfig().depth.range_max_m
