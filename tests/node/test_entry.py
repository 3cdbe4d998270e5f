"""A node process signalled while it is still starting (importing rclpy and its modules: seconds
on a loaded machine) stops at once with status 0; signalled once it spins, it stops cleanly, 0."""

import re
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
LIB = ROOT / "ros_ws" / "install" / "errand_ros" / "lib"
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


def test_a_teardown_that_hangs_ends_the_process_with_its_status(tmp_path):
    """The DDS teardown after a stop is bounded (errand_ros.runtime.TEARDOWN_S): here the
    context's shutdown never returns, and the process still ends, 0, saying why."""
    script = tmp_path / "hang.py"
    script.write_text(
        "import os, signal, threading, time\n"
        "import rclpy\n"
        "from rclpy.node import Node\n"
        "from errand_ros import runtime\n"
        "rclpy.try_shutdown = lambda *a, **k: time.sleep(3600)  # a participant that never goes\n"
        "def made():\n"
        "    n = Node('hang_probe')\n"
        "    threading.Timer(0.5, os.kill, (os.getpid(), signal.SIGTERM)).start()\n"
        "    return n\n"
        "raise SystemExit(runtime.spin_node(made))\n"
    )
    t0 = time.monotonic()
    out = subprocess.run([sys.executable, str(script)], capture_output=True, text=True,
                         timeout=120)  # fmt: skip
    assert out.returncode == 0, out.stderr[-2000:]
    assert "teardown took over 5 s" in out.stderr
    assert time.monotonic() - t0 < 60  # not the hour the shutdown would have taken


def test_a_teardown_that_hangs_holding_the_gil_still_ends_the_process(tmp_path):
    """A hang that never lets go of the GIL starves the Python timer; faulthandler prints every
    thread's traceback and the kernel's SIGALRM ends the process with TEARDOWN_CUT (142), which
    run.sh counts as the clean stop it was, before run.sh's 10 s."""
    script = tmp_path / "hang_gil.py"
    script.write_text(
        "import os, signal, sys, threading\n"
        "import rclpy\n"
        "from rclpy.node import Node\n"
        "from errand_ros import runtime\n"
        "def hold(*a, **k):\n"
        "    sys.setswitchinterval(1e6)  # no other Python thread runs again\n"
        "    while True:\n"
        "        pass\n"
        "rclpy.try_shutdown = hold\n"
        "def made():\n"
        "    n = Node('hang_gil_probe')\n"
        "    threading.Timer(0.5, os.kill, (os.getpid(), signal.SIGTERM)).start()\n"
        "    return n\n"
        "raise SystemExit(runtime.spin_node(made))\n"
    )
    t0 = time.monotonic()
    out = subprocess.run([sys.executable, str(script)], capture_output=True, text=True,
                         timeout=120)  # fmt: skip
    assert out.returncode == -signal.SIGALRM, out.stderr[-2000:]
    assert "Timeout (0:00:06)!" in out.stderr and "in hold" in out.stderr, out.stderr[-2000:]
    assert "teardown took over" not in out.stderr
    assert time.monotonic() - t0 < 60


def test_run_sh_counts_a_cut_teardown_as_a_clean_stop_and_any_other_status_as_it_is():
    from errand_ros.runtime import TEARDOWN_CUT

    helper = re.search(r"^counted_rc\(\) \{.*?^\}$", (ROOT / "run.sh").read_text(), re.M | re.S)
    assert helper, "run.sh has no counted_rc"

    def counted(name, rc):
        out = subprocess.run(["bash", "-c", helper[0] + f"\ncounted_rc {name} {rc}"],
                             capture_output=True, text=True, check=True)  # fmt: skip
        return int(out.stdout), out.stderr

    assert counted("observation", TEARDOWN_CUT) == (
        0,
        "run.sh: observation stopped cleanly; its DDS teardown hung and its watchdog ended it\n",
    )
    assert counted("observation", 1) == (1, "")
    assert counted("sim", 0) == (0, "")
    assert counted("rerun_web", TEARDOWN_CUT) == (TEARDOWN_CUT, "")
