"""The learning policy's client of /tracker/smoothed_at: the smoothed beliefs at past decision
stamps its delayed backups need (errand.policy.smoothing), asked for before a decision."""

from __future__ import annotations

import time

from errand_interfaces.srv import SmoothedBeliefs

from errand_ros.convert.belief_msgs import beliefs_dict
from errand_ros.convert.stamps_frames import to_time


class SmoothedBeliefsClient:
    """``due(stamps)`` asks for the stamps not answered yet and is True while an answer is
    awaited (1 s of wall time at most); ``pop(t)`` hands an answer over once ({entity: P(region)},
    or None: not found, not asked, or not in time). ``on_answer`` is called as each arrives."""

    WAIT_S = 1.0

    def __init__(self, node, on_answer):
        self._cli = node.create_client(SmoothedBeliefs, "/tracker/smoothed_at")
        self._on_answer = on_answer
        self._answers: dict = {}  # by the stamp asked about
        self._asking = None  # (stamps, wall time asked)
        self.found = 0  # answers that held a belief

    def due(self, stamps) -> bool:
        if not self._cli.service_is_ready():
            return False
        need = [t for t in stamps if t not in self._answers]
        if not need:
            return False
        if self._asking is not None and set(need) <= set(self._asking[0]):
            return time.perf_counter() - self._asking[1] < self.WAIT_S
        self._asking = (need, time.perf_counter())
        for stamp in need:
            future = self._cli.call_async(SmoothedBeliefs.Request(stamp=to_time(stamp)))
            future.add_done_callback(lambda f, stamp=stamp: self._answered(stamp, f))
        return True

    def pop(self, stamp: float):
        return self._answers.pop(stamp, None)

    def _answered(self, stamp: float, future) -> None:
        res = future.result()
        self._answers[stamp] = beliefs_dict(res.beliefs) if res and res.found else None
        self.found += self._answers[stamp] is not None
        self._on_answer()
