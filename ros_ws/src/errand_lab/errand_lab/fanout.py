"""Where the lab fans work out: one place, so that every trainer and benchmark runs its episodes
the same way. Today local worker processes (``multiprocessing``); each job is a picklable value
and each function a module-level one.

    with FanOut(2) as fan:
        rows = fan.map(run_one, jobs)             # results in the jobs' order
        for row in fan.as_done(run_one, jobs):    # results as they finish
            ...
"""

from __future__ import annotations

from multiprocessing import Pool


class FanOut:
    """``workers`` local processes (each started with ``initializer(*initargs)``)."""

    def __init__(self, workers: int, initializer=None, initargs=()):
        if workers < 1:
            raise ValueError(f"workers must be >= 1, got {workers}")
        self.workers = workers
        self._pool = Pool(workers, initializer=initializer, initargs=initargs)

    def map(self, fn, jobs) -> list:
        """``[fn(j) for j in jobs]``, run on the workers, in the jobs' order."""
        return self._pool.map(fn, list(jobs))

    def as_done(self, fn, jobs):
        """``fn(j)`` for every job, yielded as each finishes (one job at a time per worker)."""
        return self._pool.imap_unordered(fn, list(jobs), chunksize=1)

    def close(self) -> None:
        self._pool.terminate()
        self._pool.join()

    def __enter__(self) -> FanOut:
        return self

    def __exit__(self, *exc) -> None:
        self.close()
