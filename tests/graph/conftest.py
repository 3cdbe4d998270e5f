"""Graph tier: real processes over DDS, each test on its own ROS_DOMAIN_ID."""

import itertools
import os

import pytest
from graphutil import RunSh

_ids = itertools.count(1)


@pytest.fixture
def domain_env():
    """Environment of the test run with a domain id of this test's own."""
    base = int(os.environ.get("ROS_DOMAIN_ID", "0"))
    env = dict(os.environ)
    # Linux keeps domain ids 0-101 and 215-232 clear of the ephemeral ports (ROS' guidance);
    # test.sh takes the run's id in 10-89, the graph tests take theirs in 215-232.
    env["ROS_DOMAIN_ID"] = str(215 + (base + next(_ids)) % 18)
    env["ROS_AUTOMATIC_DISCOVERY_RANGE"] = "LOCALHOST"
    return env


@pytest.fixture
def run_sh(domain_env, tmp_path):
    started = []

    def start(*args):
        r = RunSh(list(args), domain_env, tmp_path / f"run{len(started)}.out")
        started.append(r)
        return r

    yield start
    for r in started:
        r.close()
