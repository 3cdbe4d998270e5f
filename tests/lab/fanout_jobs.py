"""Jobs and drivers for tests/lab/test_fanout.py. The jobs are in a module of their own so that
a Ray worker imports them by name (as it imports a trainer's or a bench's episode function); the
drivers run as a child process (``python fanout_jobs.py SCENARIO ADDRESS DIR``, one JSON line
out), so that the test process never holds Ray's threads when it later forks worker pools.

    where   eight jobs through FanOut.map: [job, pid, node id] each, in order
    kill    six jobs through FanOut.as_done; job 0's worker is sent SIGKILL while it runs
    gated   three jobs; jobs 1 and 2 wait until the driver has job 0's result
"""

import json
import os
import signal
import sys
import time
from pathlib import Path


def where(job):
    """(job, this process, the Ray node it ran on); waits a little so two run at once."""
    import ray

    time.sleep(0.3)
    return job, os.getpid(), ray.get_runtime_context().get_node_id()


def attempt(job):
    """(index, dir): note this attempt (a file index.PID), and for index 0 wait until DIR/go
    exists, so that the driver can kill the process while the job runs."""
    i, d = job
    d = Path(d)
    (d / f"{i}.{os.getpid()}").touch()
    if i == 0:
        _wait_for(lambda: (d / "go").exists())
    return i, os.getpid()


def gated(job):
    """(index, dir): index 0 returns at once; the others wait until DIR/first exists (which the
    driver makes when it has received job 0's result)."""
    i, d = job
    if i != 0:
        _wait_for(lambda: (Path(d) / "first").exists())
    return i


def _wait_for(fn, timeout_s=240.0):
    t0 = time.monotonic()
    while not (v := fn()):
        if time.monotonic() - t0 > timeout_s:
            raise TimeoutError("the event never came")
        time.sleep(0.05)
    return v


def main(scenario: str, address: str, d: str) -> dict:
    from errand_lab.fanout import FanOut

    tmp = Path(d)
    if scenario == "where":
        with FanOut(2, ray=address) as fan:
            return {"backend": fan.backend, "rows": fan.map(where, list(range(8)))}
    if scenario == "kill":
        jobs = [(i, d) for i in range(6)]
        with FanOut(2, ray=address) as fan:
            it = fan.as_done(attempt, jobs)
            got = [next(it) for _ in range(len(jobs) - 1)]  # all but job 0, which waits
            first = _wait_for(lambda: sorted(tmp.glob("0.*")))[0]
            killed = int(first.suffix[1:])
            os.kill(killed, signal.SIGKILL)
            retry = _wait_for(lambda: [p.name for p in tmp.glob("0.*") if p != first])
            (tmp / "go").touch()
            got += list(it)
        return {"rows": got, "killed": killed, "retry": retry}
    if scenario == "gated":
        with FanOut(3, ray=address) as fan:
            it = fan.as_done(gated, [(i, d) for i in range(3)])
            first = next(it)  # before the others may finish: they wait for this result
            (tmp / "first").touch()
            return {"first": first, "rest": sorted(it)}
    raise SystemExit(f"unknown scenario {scenario!r}")


if __name__ == "__main__":
    sys.path.insert(0, str(Path(__file__).resolve().parent))
    print(json.dumps(main(*sys.argv[1:4])))
