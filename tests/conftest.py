"""Shared set-up: the pure packages on sys.path (also without the editable installs), fixtures.

Tiers: core/ (errand, no ROS), sim/ (office_sim, no ROS), lab/ (errand_lab: headless episodes and
the trainers), node/ (in-process rclpy), graph/ (processes over DDS). simworld.py beside this file
builds small offices for core and sim tests."""

import sys
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[1]
SRC = ROOT / "ros_ws" / "src"
for p in (ROOT / "sim", SRC / "errand_spec", SRC / "errand", SRC / "errand_lab"):
    if str(p) not in sys.path:
        sys.path.insert(0, str(p))


@pytest.fixture
def rng():
    return np.random.default_rng(12345)
