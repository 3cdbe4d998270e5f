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


@pytest.fixture
def tiny_disk(tmp_path):
    """A 256 KiB tmpfs mounted on a fresh directory, and a function that fills it to the last
    byte (the filler is removed to make room again); skipped where mounting is not allowed
    (not root, or no CAP_SYS_ADMIN)."""
    import subprocess

    mnt = tmp_path / "tiny"
    mnt.mkdir()
    try:
        subprocess.run(["mount", "-t", "tmpfs", "-o", "size=256k", "tmpfs", str(mnt)],
                       check=True, capture_output=True, text=True)  # fmt: skip
    except (OSError, subprocess.CalledProcessError) as exc:
        why = getattr(exc, "stderr", "") or str(exc)
        pytest.skip(f"cannot mount a tmpfs here ({why.strip()}): the injected ENOSPC tests stand")

    def fill() -> Path:
        filler = mnt / "filler"
        with open(filler, "wb", buffering=0) as f:
            for size in (65536, 4096, 1):
                try:
                    while True:
                        f.write(b"\0" * size)
                except OSError:
                    pass
        return filler

    try:
        yield mnt, fill
    finally:
        subprocess.run(["umount", "-l", str(mnt)], check=False, capture_output=True)
