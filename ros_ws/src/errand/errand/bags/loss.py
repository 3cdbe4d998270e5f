"""Messages lost between a publisher and the recorder, from the publisher's sequence numbers.

Each DDS writer numbers its samples 1, 2, 3, ...; the recorder sees the number of every message it
receives (rmw ``publication_sequence_number``). Within one publisher's stream, a jump from n to
n + 1 + g means g messages never reached the recorder: dropped in transport (best effort), or
pushed out of a full subscription history. A number that goes back starts a new stream (a
publisher that restarted); messages before the first one received are not counted (they were sent
before the recorder listened). A topic with more than one publisher interleaves several streams
whose numbers cannot be told apart here, so its loss is reported as unknown (None).
"""

from __future__ import annotations


class LossCounter:
    """Per-topic count of messages lost, from gaps in publication sequence numbers."""

    def __init__(self):
        self._last: dict[str, int] = {}
        self._lost: dict[str, int] = {}
        self._shared: set[str] = set()
        self._first: dict[str, int] = {}

    def received(self, topic: str, seq: int | None) -> int:
        """Note a message of ``topic`` with publication sequence number ``seq`` (None when the
        middleware gives none); returns how many messages this one shows lost."""
        self._lost.setdefault(topic, 0)
        if seq is None or topic in self._shared:
            return 0
        last = self._last.get(topic)
        self._last[topic] = seq
        self._first.setdefault(topic, seq)
        if last is None or seq <= last:
            return 0
        gap = seq - last - 1
        self._lost[topic] += gap
        return gap

    def shared(self, topic: str) -> None:
        """``topic`` has (had) more than one publisher: its loss cannot be counted."""
        self._shared.add(topic)

    def lost(self) -> dict[str, int | None]:
        """{topic: messages lost, or None where unknown} for every topic seen."""
        return {t: (None if t in self._shared else n) for t, n in self._lost.items()}

    def before_first(self) -> dict[str, int]:
        """{topic: messages its (first) publisher had sent before the first one received}, where
        any: what the recorder was not yet matched for (a latched topic's history makes up for
        them)."""
        return {t: n - 1 for t, n in self._first.items() if n > 1 and t not in self._shared}
