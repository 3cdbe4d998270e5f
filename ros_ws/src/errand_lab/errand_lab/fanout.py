"""Where the lab fans work out: one place, so that every trainer and benchmark runs its episodes
the same way. Local worker processes (``multiprocessing``) by default, and Ray when asked
(``ray=""`` starts a Ray instance on this machine, ``ray="HOST:PORT"`` joins a cluster's head;
``RAY_ADDRESS`` in the environment names a cluster too). Each job is a picklable value and each
function a module-level one; a function of a script run as ``__main__`` is sent by its file and
name, so a Ray worker imports the script as the local processes would.

    with FanOut(2) as fan:                        # or FanOut(2, ray="10.0.0.5:6379")
        rows = fan.map(run_one, jobs)             # results in the jobs' order
        for row in fan.as_done(run_one, jobs):    # results as they finish
            ...

Whichever backend runs them, the same jobs give the same results (every job's randomness comes
from its own seeds; ``map`` keeps the jobs' order and ``as_done`` callers key rows by job). On Ray,
at most ``workers`` jobs are in flight; a job whose worker process dies (killed, out of memory) is
run again (``max_retries``), and its result is yielded once. docs/scale.md has the cluster recipe.
"""

from __future__ import annotations

import os
import socket
import sys
from multiprocessing import Pool

#: Times Ray runs a job again after its worker process died.
MAX_RETRIES = 3
#: Seconds to wait for a cluster's head to answer before saying it cannot be reached.
CONNECT_TIMEOUT_S = 5.0


class FanOutError(RuntimeError):
    """The backend cannot run the jobs (a Ray head that does not answer, Ray not installed)."""


def add_arguments(ap, workers: int = 2) -> None:
    """``--workers N`` and ``--ray [ADDRESS]`` on a command line (a trainer's or a bench's)."""
    ap.add_argument(
        "--workers", type=int, default=workers, help="episodes at once (processes, or Ray tasks)"
    )
    add_ray_argument(ap)


def add_ray_argument(ap) -> None:
    """``--ray [ADDRESS]``: None (local processes), "" (Ray: RAY_ADDRESS's cluster, else a local
    instance) or a head's HOST:PORT."""
    ap.add_argument("--ray", nargs="?", const="", default=None, metavar="ADDRESS",
                    help="run the episodes on Ray: a local instance, or the cluster whose head is "
                         "ADDRESS (HOST:PORT; RAY_ADDRESS when left out); the results are the "
                         "local processes' (docs/scale.md)")  # fmt: skip


def from_args(a, initializer=None, initargs=()) -> FanOut:
    """The fan-out a parsed command line (:func:`add_arguments`) asks for; a backend that cannot
    run (a head that does not answer) ends the command with one line naming it, exit 2."""
    try:
        return FanOut(a.workers, initializer, initargs, ray=getattr(a, "ray", None))
    except FanOutError as exc:
        print(f"{os.path.basename(sys.argv[0])}: {exc}", file=sys.stderr)
        raise SystemExit(2) from None


class FanOut:
    """``workers`` local processes, each started with ``initializer(*initargs)``; or, with
    ``ray`` not None, up to ``workers`` Ray tasks at once, the initializer run once in each
    Ray worker process before its first job."""

    def __init__(self, workers: int, initializer=None, initargs=(), ray: str | None = None):
        if workers < 1:
            raise ValueError(f"workers must be >= 1, got {workers}")
        self.workers = workers
        self.backend = "local" if ray is None else "ray"
        self._pool = None
        self._ray = None
        if ray is None:
            self._pool = Pool(workers, initializer=initializer, initargs=initargs)
        else:
            self._ray = _RayBackend(ray, workers, initializer, initargs)

    def map(self, fn, jobs) -> list:
        """``[fn(j) for j in jobs]``, run on the workers, in the jobs' order."""
        if self._ray is not None:
            return self._ray.map(fn, list(jobs))
        return self._pool.map(fn, list(jobs))

    def imap(self, fn, jobs):
        """``fn(j)`` for every job, yielded in the jobs' order as soon as each is ready."""
        if self._ray is not None:
            return self._ray.imap(fn, list(jobs))
        return self._pool.imap(fn, list(jobs), chunksize=1)

    def as_done(self, fn, jobs):
        """``fn(j)`` for every job, yielded as each finishes (one job at a time per worker)."""
        if self._ray is not None:
            return (r for _, r in self._ray.as_done(fn, list(jobs)))
        return self._pool.imap_unordered(fn, list(jobs), chunksize=1)

    def close(self) -> None:
        if self._pool is not None:
            self._pool.terminate()
            self._pool.join()
        if self._ray is not None:
            self._ray.close()

    def __enter__(self) -> FanOut:
        return self

    def __exit__(self, *exc) -> None:
        self.close()


# ---------------------------------------------------------------- Ray
def check_reachable(address: str, timeout_s: float = CONNECT_TIMEOUT_S) -> None:
    """A HOST:PORT that accepts a TCP connection within ``timeout_s``, else :class:`FanOutError`
    naming it (``ray.init`` itself waits a minute and then raises a long traceback)."""
    host, sep, port = address.rpartition(":")
    if address.startswith("ray://"):
        host, sep, port = address[len("ray://") :].rpartition(":")
    if not sep or not port.isdigit():
        raise FanOutError(f"Ray address {address!r} is not HOST:PORT")
    try:
        socket.create_connection((host, int(port)), timeout=timeout_s).close()
    except OSError as exc:
        why = exc.strerror or exc
        raise FanOutError(f"cannot reach the Ray head at {address}: {why}") from None


class _stderr_kept_back:
    """File descriptor 2 into a temporary file for the block (C++ logging included)."""

    def __enter__(self):
        import tempfile

        sys.stderr.flush()
        self._saved = os.dup(2)
        self._tmp = tempfile.TemporaryFile()
        os.dup2(self._tmp.fileno(), 2)
        return self

    def __exit__(self, *exc):
        sys.stderr.flush()
        os.dup2(self._saved, 2)
        os.close(self._saved)
        self._tmp.close()


def _callable_ref(fn) -> tuple:
    """How a worker finds ``fn``: (module, qualname), or for a script run as ``__main__`` (its
    file, qualname); the driver's ``sys.path`` goes along, so the project's paths resolve."""
    mod = getattr(fn, "__module__", None)
    name = getattr(fn, "__qualname__", None)
    if mod is None or name is None or "<locals>" in name:
        raise ValueError(f"{fn!r}: the fan-out runs module-level functions only")
    if mod == "__main__":
        path = getattr(sys.modules["__main__"], "__file__", None)
        if path is None:
            raise ValueError(f"{fn!r} is defined in an interactive __main__; move it to a module")
        return ("file", os.path.abspath(path), name)
    return ("module", mod, name)


_RESOLVED: dict = {}
_INITIALIZED: set = set()


def _resolve(ref: tuple, paths: list):
    if ref in _RESOLVED:
        return _RESOLVED[ref]
    import importlib
    import importlib.util

    for p in reversed(paths):
        if p not in sys.path:
            sys.path.insert(0, p)
    kind, where, name = ref
    if kind == "module":
        obj = importlib.import_module(where)
    else:
        # the script as a module of its own name (not __main__: its main() must not run)
        modname = "__fanout_main_" + os.path.splitext(os.path.basename(where))[0]
        obj = sys.modules.get(modname)
        if obj is None:
            spec = importlib.util.spec_from_file_location(modname, where)
            obj = importlib.util.module_from_spec(spec)
            sys.modules[modname] = obj
            spec.loader.exec_module(obj)
    for part in name.split("."):
        obj = getattr(obj, part)
    _RESOLVED[ref] = obj
    return obj


def _run_job(fn_ref, init_ref, initargs, paths, job):
    """One job in a Ray worker: the initializer once per process (per initializer and args),
    then ``fn(job)``."""
    if init_ref is not None:
        key = (init_ref, repr(initargs))
        if key not in _INITIALIZED:
            _resolve(init_ref, paths)(*initargs)
            _INITIALIZED.add(key)
    return _resolve(fn_ref, paths)(job)


class _RayBackend:
    def __init__(self, address: str, workers: int, initializer, initargs):
        try:
            import ray
        except ImportError:
            raise FanOutError("--ray needs the ray package (pinned in requirements.txt; "
                              "./setup.sh installs it)") from None  # fmt: skip
        self.ray = ray
        address = address or os.environ.get("RAY_ADDRESS") or ""
        if address and address not in ("local", "auto"):
            check_reachable(address)
        self._owns = not ray.is_initialized()
        if self._owns:
            if not address:  # an instance of this run's own: no token files in ~/.ray
                os.environ.setdefault("RAY_AUTH_MODE", "disabled")
            kw = {"address": address or "local",  # "local": a new instance, never a stale one
                   "include_dashboard": False,
                  "log_to_driver": False, "configure_logging": False}  # fmt: skip
            if not address:
                kw["num_cpus"] = max(workers, os.cpu_count() or 1)
            try:
                with _stderr_kept_back():  # Ray's C++ retries log a line a second
                    ray.init(**kw)
            except (ConnectionError, RuntimeError) as exc:
                raise FanOutError(f"cannot join the Ray cluster at {address or 'this machine'}: "
                                  f"{str(exc).splitlines()[0]}") from None  # fmt: skip
        self.workers = workers
        self._init_ref = _callable_ref(initializer) if initializer is not None else None
        self._initargs = tuple(initargs)
        self._paths = [p for p in sys.path if p and os.path.isdir(p)]
        self._task = ray.remote(num_cpus=1, max_retries=MAX_RETRIES)(_run_job)

    def as_done(self, fn, jobs: list):
        """(index, result) of every job, as each finishes; ``workers`` in flight at most."""
        ray = self.ray
        ref = _callable_ref(fn)
        pending: dict = {}
        nxt = 0
        while nxt < len(jobs) or pending:
            while nxt < len(jobs) and len(pending) < self.workers:
                job = jobs[nxt]
                obj = self._task.remote(ref, self._init_ref, self._initargs, self._paths, job)
                pending[obj] = nxt
                nxt += 1
            ready, _ = ray.wait(list(pending), num_returns=1)
            for obj in ready:
                yield pending.pop(obj), ray.get(obj)

    def imap(self, fn, jobs: list):
        ready, nxt = {}, 0
        for i, r in self.as_done(fn, jobs):
            ready[i] = r
            while nxt in ready:
                yield ready.pop(nxt)
                nxt += 1

    def map(self, fn, jobs: list) -> list:
        return list(self.imap(fn, jobs))

    def close(self) -> None:
        if self._owns and self.ray.is_initialized():
            self.ray.shutdown()


# ---------------------------------------------------------------- a cluster on this machine
class LocalCluster:
    """A Ray cluster of ``nodes`` raylets on this machine (``ray start --head`` and ``nodes - 1``
    ``ray start --address``, each ``--block`` in its own session, ``cpus`` CPUs a node): what the
    tests and bench/scale.py run "across nodes" on. ``address`` once started; stopped (every
    process it started) on exit. Token authentication is off for it (``RAY_AUTH_MODE``)."""

    def __init__(self, nodes: int = 2, cpus: int = 1, log_dir=None):
        import tempfile

        self.nodes, self.cpus = nodes, cpus
        self.log_dir = log_dir or tempfile.mkdtemp(prefix="errand-ray-")
        self.address = None
        self._procs: list = []
        self._saved = None

    def __enter__(self) -> LocalCluster:
        import subprocess

        with socket.socket() as s:
            s.bind(("127.0.0.1", 0))
            port = s.getsockname()[1]
        self.address = f"127.0.0.1:{port}"
        self._saved = os.environ.get("RAY_AUTH_MODE")
        os.environ["RAY_AUTH_MODE"] = "disabled"
        ray_cli = os.path.join(os.path.dirname(sys.executable), "ray")
        common = [f"--num-cpus={self.cpus}", "--disable-usage-stats", "--block"]
        try:
            for i in range(self.nodes):
                args = (["--head", f"--port={port}", "--include-dashboard=false"] if i == 0
                        else [f"--address={self.address}"])  # fmt: skip
                with open(os.path.join(self.log_dir, f"node{i}.log"), "w") as log:
                    self._procs.append(subprocess.Popen(
                        [ray_cli, "start", *args, *common], stdout=log,
                        stderr=subprocess.STDOUT, start_new_session=True))  # fmt: skip
                self._wait_nodes(i + 1)
        except BaseException:
            self.__exit__()
            raise
        return self

    def _wait_nodes(self, n: int, timeout_s: float = 240.0) -> None:
        """Until ``n`` nodes are alive (asked by a client process: this one keeps no Ray)."""
        import subprocess
        import time

        host, port = self.address.split(":")
        t0 = time.monotonic()
        while True:  # the head's port opens a moment after its process starts
            try:
                socket.create_connection((host, int(port)), 1).close()
                break
            except OSError:
                if time.monotonic() - t0 > timeout_s:
                    raise FanOutError(f"the Ray head never listened ({self.log_dir})") from None
                time.sleep(0.2)
        code = (
            "import ray, sys, time\n"
            f"ray.init(address={self.address!r}, log_to_driver=False)\n"
            "t0 = time.monotonic()\n"
            f"while sum(x['Alive'] for x in ray.nodes()) < {n}:\n"
            f"    if time.monotonic() - t0 > {timeout_s}: sys.exit('nodes never came up')\n"
            "    time.sleep(0.2)\n"
        )
        out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                             timeout=timeout_s + 60)  # fmt: skip
        if out.returncode != 0:
            raise FanOutError(f"the Ray cluster did not reach {n} nodes ({self.log_dir}): "
                              f"{out.stderr.strip().splitlines()[-1:]}")  # fmt: skip

    def __exit__(self, *exc) -> None:
        import signal
        import subprocess

        for p in self._procs[::-1]:
            if p.poll() is None:
                os.killpg(p.pid, signal.SIGTERM)
        for p in self._procs[::-1]:
            try:
                p.wait(timeout=60)
            except subprocess.TimeoutExpired:
                os.killpg(p.pid, signal.SIGKILL)
                p.wait()
        self._procs = []
        if self._saved is None:
            os.environ.pop("RAY_AUTH_MODE", None)
        else:
            os.environ["RAY_AUTH_MODE"] = self._saved
