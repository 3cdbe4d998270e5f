"""Helpers of the graph tier: run.sh in the background, process checks."""

import os
import re
import signal
import subprocess
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]


class RunSh:
    """./run.sh in the background, with its output captured."""

    def __init__(self, args, env, log, prefix=()):
        self.log = log
        self._f = open(log, "w")
        self.proc = subprocess.Popen(
            [*prefix, str(ROOT / "run.sh"), *args],  # prefix: e.g. ip netns exec NS
            cwd=ROOT,
            env=env,
            stdout=self._f,
            stderr=subprocess.STDOUT,
            start_new_session=True,
            # A shell started with SIGINT ignored (a background job of a non-interactive shell,
            # as `nohup bash .ci/run &` is) passes that on, and bash cannot trap a signal ignored
            # on entry: run.sh gets SIGINT's default back, as from a terminal.
            preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL),
        )

    def output(self) -> str:
        return Path(self.log).read_text()

    def wait_for(self, pattern, timeout_s=60.0):
        deadline = time.monotonic() + timeout_s
        while time.monotonic() < deadline:
            m = re.search(pattern, self.output())
            if m:
                return m
            if self.proc.poll() is not None:
                break
            time.sleep(0.1)
        raise AssertionError(f"'{pattern}' not in run.sh output:\n{self.output()}")

    def pids(self) -> dict:
        return {m[0]: int(m[1]) for m in re.findall(r"started (\w+) \(pid (\d+)\)", self.output())}

    def close(self):
        if self.proc.poll() is None:
            os.killpg(self.proc.pid, signal.SIGKILL)
            self.proc.wait()
        self._f.close()


def alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    # A zombie counts as gone.
    try:
        return Path(f"/proc/{pid}/stat").read_text().split()[2] != "Z"
    except FileNotFoundError:
        return False
