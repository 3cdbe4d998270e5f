"""A node process signalled while it is still starting (importing rclpy and its modules: seconds
on a loaded machine) stops at once with status 0; signalled once it spins, it stops cleanly, 0."""

import signal
import subprocess
import time
from pathlib import Path

import pytest

LIB = Path(__file__).resolve().parents[2] / "ros_ws" / "install" / "errand_ros" / "lib"
SIGTERM_BIT = 1 << (signal.SIGTERM - 1)


def caught(pid: int) -> bool:
    """The process has a handler for SIGTERM (its entry point is running)."""
    status = Path(f"/proc/{pid}/status").read_text()
    line = next(x for x in status.splitlines() if x.startswith("SigCgt:"))
    return bool(int(line.split()[1], 16) & SIGTERM_BIT)


def loaded(pid: int, library: str) -> bool:
    return library in Path(f"/proc/{pid}/maps").read_text()


def signalled(sig, log: Path, when) -> int:
    """Start a tracker node, wait until ``when(pid)`` (polled), send ``sig``: its exit status."""
    with open(log, "w") as out:
        proc = subprocess.Popen([str(LIB / "errand_ros" / "tracker_node")], stdout=out,
                                stderr=subprocess.STDOUT)  # fmt: skip
        deadline = time.monotonic() + 60
        while not when(proc.pid) and time.monotonic() < deadline:
            time.sleep(0.002)
        # The handler is in place before rclpy is even loaded (it takes a second or more).
        assert when is not caught or not loaded(proc.pid, "librcl.so")
        proc.send_signal(sig)
        return proc.wait(timeout=60)


@pytest.mark.parametrize("sig", [signal.SIGTERM, signal.SIGINT], ids=["SIGTERM", "SIGINT"])
def test_a_node_signalled_while_importing_exits_0_at_once(sig, tmp_path):
    log = tmp_path / "tracker.log"
    assert signalled(sig, log, caught) == 0
    assert log.read_text() == ""  # stopped before it started anything


@pytest.mark.parametrize("sig", [signal.SIGTERM, signal.SIGINT], ids=["SIGTERM", "SIGINT"])
def test_a_spinning_node_signalled_stops_cleanly(sig, tmp_path):
    log = tmp_path / "tracker.log"
    spinning = lambda _pid: "waiting for /office" in log.read_text()  # noqa: E731
    assert signalled(sig, log, spinning) == 0
    assert "waiting for /office" in log.read_text(), log.read_text()
