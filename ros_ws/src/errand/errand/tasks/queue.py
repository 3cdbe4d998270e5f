"""The task queue: the one owner of the robot's delivery tasks, kept in an append-only journal.

Model
-----
A task is {id, object, person, priority, status, created / picked-up / finished times, reason}. Its
status moves only forward::

    PENDING --picked up--> PICKED_UP --delivered to its person--> DELIVERED
       |  ^                   |   |
       |  +----put down-------+   +--handed to someone else / cancelled--> FAILED / CANCELLED
       +--cancel--> CANCELLED

(ACTIVE, "the policy is working on it", is the policy's business and is not stored here.) The queue
follows the robot's events: PICKED_UP of a task's object, DELIVERED of that object to the task's
person (done) or to anyone else (failed, with the reason), PLACED of it (the robot put it down:
an open task waits for a pick-up again; a task that ended while its object was carried says in
its reason where the object now lies), RETURNED of it (its person left it back in the office: a
task for it may be added again). Every accepted task ends:

- a command for a task that the robot *refused* (it could not even try: hands full, not holding
  the object, already delivered) fails the task at once with the robot's reason;
- with a failure budget (``max_failed_acts``), the task fails once that many of its commands have
  failed (a pick-up or delivery that failed or timed out, a move that failed: a region the robot
  cannot reach), with the last reason;
- an object the robot has already handed to someone cannot be taken back: a task for it is refused
  at ``add`` with the reason, until its person gives it back (``returned``).

The robot's own report (``robot_reported``: what it holds and every hand-over, the simulator's
/robot/state) reconciles the queue with what happened while it was not listening (a restarted
queue that missed PICKED_UP or DELIVERED events).

Journal
-------
Every accepted change is one JSON line ``{"op": "add" | "cancel" | "picked_up" | "delivered" |
"failed" | "act_failed" | "placed", "id": ..., "t": ..., ...}`` (``"returned"`` names its
``"object"``, and its id is 0: no task), flushed and fsync'd before the
change is acknowledged, so a process that dies loses no accepted task. At start the journal is
replayed through the same transitions; a malformed line is reported with file and line number,
and the rest is replayed. A last line cut mid-write (no newline at its end) is reported so, and
the next record starts on a line of its own.

A request may carry a client's request id: the same id sent again gets the first answer again (the
task it added, or the same refusal) and changes nothing, so a client that heard no answer retries
safely. The ids of accepted requests are journalled with them (a restarted queue still knows
them); the last ``ANSWERS_KEPT`` answers are kept.

A journal that cannot be written (a full disk): a user's change (add, cancel) is refused with
the reason and changes nothing; what the robot did (a pick-up, a hand-over, a failure) happened
whatever the disk says, so it is applied and kept in ``unwritten``, written ahead of the next
record that can be. A write that fails part-way is cut back, so no torn record is left behind.
"""

from __future__ import annotations

import json
import math
import os
from collections import OrderedDict
from dataclasses import dataclass, replace
from pathlib import Path

from errand_spec.codes import withdrawn

from ..policy.core import DELIVER, EVENT_FAILED, EVENT_TIMED_OUT, PICK_UP, PUT_DOWN

#: Statuses, equal to errand_interfaces/Task's STATUS_* constants (a node test checks it).
PENDING, ACTIVE, PICKED_UP, DELIVERED, CANCELLED, FAILED = 0, 1, 2, 3, 4, 5
STATUS_NAMES = {
    PENDING: "pending",
    ACTIVE: "active",
    PICKED_UP: "picked up",
    DELIVERED: "delivered",
    CANCELLED: "cancelled",
    FAILED: "failed",
}
OPEN = frozenset({PENDING, ACTIVE, PICKED_UP})


def failed_command(event_type: int, command_type: int, reason: str = "") -> bool:
    """A robot event that counts against its task's failure budget: FAILED of any command, and
    TIMED_OUT of a pick-up or delivery (a move's TIMED_OUT is its normal end: "move towards r for
    t seconds"); not a command withdrawn (preempted by a newer one, cancelled by its sender:
    ``errand_spec.codes.withdrawn``), which says nothing of whether the task can be done, nor a
    put-down (it serves no task)."""
    if (event_type == EVENT_FAILED and withdrawn(reason)) or command_type == PUT_DOWN:
        return False
    return event_type == EVENT_FAILED or (
        event_type == EVENT_TIMED_OUT and command_type in (PICK_UP, DELIVER)
    )


class TaskError(ValueError):
    """A request the queue refuses; the message is the reason."""


#: Journal operations a user asks for: refused when the journal cannot hold them.
USER_OPS = frozenset({"add", "cancel"})
#: How many answers to requests that carried a request id the queue keeps.
ANSWERS_KEPT = 10_000


@dataclass(frozen=True)
class Task:
    id: int
    object_id: str
    person_id: str
    priority: float
    status: int = PENDING
    created_s: float = 0.0
    picked_up_s: float = 0.0
    finished_s: float = 0.0
    reason: str = ""

    @property
    def open(self) -> bool:
        return self.status in OPEN


class TaskQueue:
    """Tasks for the objects and people of one office.

    Parameters
    ----------
    objects, people : the ids a task may name.
    journal : the journal file (created if missing), or None to keep tasks in memory only.
    max_failed_acts : the failure budget: a task fails once this many of its commands have failed
        (None: no budget).
    """

    def __init__(self, objects, people, journal: str | Path | None = None,
                 max_failed_acts: int | None = None):  # fmt: skip
        if max_failed_acts is not None and max_failed_acts < 1:
            raise ValueError(f"max_failed_acts must be >= 1 or None, got {max_failed_acts}")
        self.objects, self.people = tuple(objects), tuple(people)
        self.max_failed_acts = max_failed_acts
        self._tasks: dict[int, Task] = {}
        self.failed_acts: dict[int, int] = {}  # task id -> its failed commands
        self.handed_over: dict[str, tuple[str, float]] = {}  # object -> (person, sim time)
        self.journal = Path(journal) if journal is not None else None
        self.problems: list[str] = []  # journal lines that could not be replayed
        self.unwritten: list[dict] = []  # the robot's changes a full journal could not take yet
        self.write_error = ""  # the last journal write's error ("" once one succeeds)
        self._torn = False  # the journal ends mid-line: the next record starts a new one
        self._answers: OrderedDict = OrderedDict()  # (op, request id) -> (task id, refusal)
        self.put_down_s: dict[str, float] = {}  # object -> the sim time it was last put down
        self._noted: set[int] = set()  # ended tasks whose reason says where the object lies
        self.returned_s: dict[str, float] = {}  # object -> when its person last gave it back
        if self.journal is not None:
            self._replay()

    # ------------------------------------------------------------------ reading
    @property
    def tasks(self) -> list[Task]:
        """Every task, in order of acceptance."""
        return list(self._tasks.values())

    def open_tasks(self) -> list[Task]:
        return [t for t in self._tasks.values() if t.open]

    def get(self, task_id: int) -> Task:
        if task_id not in self._tasks:
            raise TaskError(
                f"no task {task_id} (known: {', '.join(map(str, self._tasks)) or '-'})"
            )
        return self._tasks[task_id]

    # ------------------------------------------------------------------ requests
    def add(self, object_id: str, person_id: str, priority: float, t: float,
            request_id: str = "") -> Task:  # fmt: skip
        """Accept a task at sim time ``t``; TaskError with the reason when refused. A
        ``request_id`` answered before gets that answer again."""
        if (seen := self._answered("add", request_id)) is not None:
            return seen
        try:
            self._check_new(object_id, person_id, priority)
        except TaskError as exc:
            self._remember("add", request_id, 0, str(exc))
            raise
        task = Task(self._next_id(), object_id, person_id, float(priority), PENDING, float(t))
        self._apply({"op": "add", **_task_record(task), **_request(request_id)})
        return task

    def cancel(self, task_id: int, t: float, request_id: str = "") -> Task:
        """Cancel an open task; TaskError when it is unknown or already finished. A
        ``request_id`` answered before gets that answer again."""
        if (seen := self._answered("cancel", request_id)) is not None:
            return seen
        try:
            task = self.get(task_id)
            if not task.open:
                raise TaskError(f"task {task_id} is already {STATUS_NAMES[task.status]}")
        except TaskError as exc:
            self._remember("cancel", request_id, 0, str(exc))
            raise
        record = {"op": "cancel", "id": task_id, "t": float(t), **_request(request_id)}
        if task.status == PICKED_UP:
            record["reason"] = "cancelled while its object was carried"
        return self._apply(record)

    def _answered(self, op: str, request_id: str) -> Task | None:
        """The task a request id was answered with (TaskError: the refusal it got); None when
        it is new (or empty)."""
        if not request_id or (op, request_id) not in self._answers:
            return None
        task_id, refusal = self._answers[(op, request_id)]
        if refusal:
            raise TaskError(refusal)
        return self._tasks[task_id]

    def _remember(self, op: str, request_id: str, task_id: int, refusal: str = "") -> None:
        if request_id:
            self._answers[(op, request_id)] = (task_id, refusal)
            while len(self._answers) > ANSWERS_KEPT:
                self._answers.popitem(last=False)

    def load(self, specs, t: float = 0.0) -> tuple[list[Task], list[str]]:
        """Add the scenario's tasks [(object, person, priority)], only into an empty queue (a
        replayed journal keeps what it holds). Returns the tasks added and, for each one refused,
        the reason."""
        added, refused = [], []
        if self._tasks:
            return added, refused
        for i, (o, p, prio) in enumerate(specs):
            try:
                added.append(self.add(o, p, prio, t))
            except TaskError as exc:
                refused.append(f"scenario task {i} ({o} -> {p}) refused: {exc}")
        return added, refused

    # ------------------------------------------------------------------ robot events
    def picked_up(self, object_id: str, t: float) -> Task | None:
        """The robot picked up ``object_id``: its pending task (if any) is PICKED_UP."""
        task = self.open_for(object_id)
        if task is None or task.status == PICKED_UP:
            return None
        return self._apply({"op": "picked_up", "id": task.id, "t": float(t)})

    def delivered(self, object_id: str, person_id: str, t: float) -> Task | None:
        """The robot handed ``object_id`` to ``person_id``: its task is DELIVERED when that is the
        task's person, FAILED (with the reason) otherwise. A hand-over its person has given back
        since changes nothing."""
        if t <= self.returned_s.get(object_id, -math.inf):
            return None
        self.handed_over.setdefault(object_id, (person_id, float(t)))
        task = self.open_for(object_id)
        if task is None:
            return None
        if person_id == task.person_id:
            return self._apply({"op": "delivered", "id": task.id, "t": float(t)})
        reason = f"'{object_id}' was handed to '{person_id}', not to '{task.person_id}'"
        return self._apply({"op": "failed", "id": task.id, "t": float(t), "reason": reason,
                            "handed_to": person_id})  # fmt: skip

    def placed(self, object_id: str, region: str, t: float) -> Task | None:
        """The robot put ``object_id`` down in ``region`` ("": unknown): its open task, if
        picked up, is PENDING again; else its last task, ended (cancelled or failed) while the
        robot carried it, says where it now lies. Returns that task."""
        self.put_down_s[object_id] = max(self.put_down_s.get(object_id, -math.inf), float(t))
        task = self.open_for(object_id)
        if task is None:
            ended = [t_ for t_ in self._tasks.values() if t_.object_id == object_id]
            task = ended[-1] if ended else None
            if task is None or task.status == DELIVERED or task.id in self._noted:
                return None
        elif task.status != PICKED_UP:
            return None
        return self._apply({"op": "placed", "id": task.id, "t": float(t), "region": region})

    def returned(self, object_id: str, t: float) -> bool:
        """The person ``object_id`` was handed to left it back in the office at sim ``t``: a task
        for it may be added again. False when it was not handed over before ``t``."""
        given = self.handed_over.get(object_id)
        if given is None or given[1] >= t:
            return False
        self._apply({"op": "returned", "id": 0, "object": object_id, "t": float(t)})
        return True

    def command_failed(self, task_id: int, object_id: str, reason: str, t: float,
                       refused: bool = False, held=()) -> Task | None:  # fmt: skip
        """A command for task ``task_id`` failed (0: a command of no task, for the open task of
        ``object_id``); ``refused``: the robot could not even try it, ``held`` what the robot
        holds. Returns the task when it failed with it, else None."""
        task = self._tasks.get(task_id) if task_id else self.open_for(object_id)
        if task is None or not task.open:
            return None
        if refused:
            if task.object_id in held:  # "already holding": the task is in hand, not lost
                return None
            why = f"the robot refused to serve it: {reason}"
            return self._apply({"op": "failed", "id": task.id, "t": float(t), "reason": why})
        self._apply({"op": "act_failed", "id": task.id, "t": float(t), "reason": reason})
        n = self.failed_acts[task.id]
        if self.max_failed_acts is not None and n >= self.max_failed_acts:
            why = f"gave up after {n} failed commands (the last: {reason})"
            return self._apply({"op": "failed", "id": task.id, "t": float(t), "reason": why})
        return None

    def robot_reported(self, held, handovers: dict, t: float, refusals=(),
                       returns: dict | None = None) -> list[Task]:  # fmt: skip
        """The robot's own report: the objects it holds now, each object's latest hand-over
        {object: (person, sim time)}, its latest refusals [(task id, object, reason, sim time)]
        and the hand-overs given back since {object: sim time}. Open tasks catch up with what
        happened (a hand-over ends its task, a held object's pending task is PICKED_UP, a
        refusal fails its task), and an object given back may be asked for again. Returns the
        tasks that changed."""
        changed = []
        for obj, (person, t_handed) in handovers.items():
            task = self.delivered(obj, person, t_handed)
            if task is not None:
                changed.append(task)
        for obj, t_returned in (returns or {}).items():
            self.returned(obj, t_returned)
        for obj in held:
            if t <= self.put_down_s.get(obj, -math.inf):  # a report from before a put-down
                continue
            task = self.picked_up(obj, t)
            if task is not None:
                changed.append(task)
        for task in self.open_tasks():  # picked up, and neither held nor handed over: put down
            if task.status == PICKED_UP and task.object_id not in held and t > task.picked_up_s:
                if task.object_id not in self.handed_over:
                    changed.append(self.placed(task.object_id, "", t))
        for task_id, obj, reason, t_refused in refusals:
            if task_id:  # a refusal of no task fails none
                task = self.command_failed(task_id, obj, reason, t_refused, True, held)
                if task is not None:
                    changed.append(task)
        return changed

    # ------------------------------------------------------------------ internals
    def _check_new(self, object_id, person_id, priority, replaying: bool = False) -> None:
        if not object_id or not person_id:
            raise TaskError("object_id and person_id must not be empty")
        if object_id not in self.objects:
            raise TaskError(f"unknown object '{object_id}' (known: {', '.join(self.objects)})")
        if person_id not in self.people:
            raise TaskError(f"unknown person '{person_id}' (known: {', '.join(self.people)})")
        number = isinstance(priority, (int, float)) and not isinstance(priority, bool)
        try:
            number = number and math.isfinite(priority)
        except OverflowError:  # an integer no float holds
            number = False
        if not number or priority <= 0:
            raise TaskError(f"priority must be a finite number > 0, got {priority}")
        other = self.open_for(object_id)
        if other is not None:
            raise TaskError(f"'{object_id}' already has an open task ({other.id})")
        if object_id in self.handed_over and not replaying:  # what was accepted, replays
            person, t = self.handed_over[object_id]
            raise TaskError(f"'{object_id}' was handed to '{person}' at sim {t:.1f} s: it is with "
                            "its person, and the robot cannot take an object back")  # fmt: skip

    def open_for(self, object_id: str) -> Task | None:
        """The open task of ``object_id`` (None when it has none)."""
        return next((t for t in self._tasks.values() if t.open and t.object_id == object_id), None)

    def _next_id(self) -> int:
        return max(self._tasks, default=0) + 1

    def _apply(self, record: dict, write: bool = True) -> Task | None:
        """Apply one journal record; write it (flushed, fsync'd) first when it is new (the
        module's Journal section says what a failed write does)."""
        task = self._transition(record)
        if write and self.journal is not None:
            try:
                self._write([*self.unwritten, record])
                self.unwritten, self.write_error = [], ""
            except OSError as exc:
                self.write_error = exc.strerror or str(exc)
                if record["op"] in USER_OPS:
                    raise TaskError(
                        f"cannot write the journal: {self.write_error} ({self.journal})"
                    ) from None
                self.unwritten.append(record)
        if task is None:  # a record of an object, not of a task
            return None
        self._tasks[task.id] = task
        if record.get("request"):  # accepted (a refused write is not an answer to repeat)
            self._remember(record["op"], record["request"], task.id)
        return task

    def flush(self) -> bool:
        """Write the robot's changes a full journal could not take (``unwritten``); True when
        the journal holds everything (called periodically by the node, and at its end)."""
        if not self.unwritten or self.journal is None:
            return True
        try:
            self._write(self.unwritten)
        except OSError as exc:
            self.write_error = exc.strerror or str(exc)
            return False
        self.unwritten, self.write_error = [], ""
        return True

    def _write(self, records: list[dict]) -> None:
        """Append ``records`` as whole lines, fsync'd; on an error, cut the file back to where
        it was and raise."""
        lines = "".join(json.dumps(r, sort_keys=True) + "\n" for r in records)
        data = (("\n" if self._torn else "") + lines).encode()
        fd = os.open(self.journal, os.O_WRONLY | os.O_APPEND | os.O_CREAT, 0o644)
        try:
            start = os.lseek(fd, 0, os.SEEK_END)
            try:
                done = 0
                while done < len(data):
                    done += os.write(fd, data[done:])
                os.fsync(fd)
            except OSError:
                try:
                    os.ftruncate(fd, start)
                except OSError:  # the fragment stays: the next record starts a line of its own
                    self._torn = True
                raise
        finally:
            os.close(fd)
        self._torn = False

    def _transition(self, r: dict) -> Task | None:
        op, t = r["op"], float(r["t"])
        if op == "returned":
            obj = str(r["object"])
            self.handed_over.pop(obj, None)
            self.returned_s[obj] = max(self.returned_s.get(obj, -math.inf), t)
            return None
        if op == "add":
            if r["id"] in self._tasks:
                raise TaskError(f"task {r['id']} added twice")
            return Task(r["id"], r["object"], r["person"], float(r["priority"]), PENDING, t)
        task = self.get(r["id"])
        if op == "placed":
            return self._placed(task, str(r.get("region", "")), t)
        if not task.open:
            raise TaskError(f"task {task.id} is already {STATUS_NAMES[task.status]}")
        if op == "picked_up":
            return replace(task, status=PICKED_UP, picked_up_s=t)
        if op == "delivered":
            self.handed_over.setdefault(task.object_id, (task.person_id, t))
            return replace(task, status=DELIVERED, finished_s=t)
        if op == "cancel":
            reason = str(r.get("reason", ""))
            return replace(task, status=CANCELLED, finished_s=t, reason=reason)
        if op == "failed":
            if r.get("handed_to"):
                self.handed_over.setdefault(task.object_id, (str(r["handed_to"]), t))
            return replace(task, status=FAILED, finished_s=t, reason=str(r.get("reason", "")))
        if op == "act_failed":
            self.failed_acts[task.id] = self.failed_acts.get(task.id, 0) + 1
            return task
        raise TaskError(f"unknown op '{op}'")

    def _placed(self, task: Task, region: str, t: float) -> Task:
        self.put_down_s[task.object_id] = max(self.put_down_s.get(task.object_id, -math.inf), t)
        if task.open:
            return replace(task, status=PENDING, picked_up_s=0.0)
        self._noted.add(task.id)
        where = f"region '{region}'" if region else "an unknown region"
        lies = f"'{task.object_id}' put down in {where} at sim {t:.1f} s"
        return replace(task, reason=f"{task.reason}; {lies}" if task.reason else lies)

    def _replay(self) -> None:
        if not self.journal.exists():
            self.journal.parent.mkdir(parents=True, exist_ok=True)
            return
        text = self.journal.read_text()
        self._torn = bool(text) and not text.endswith("\n")
        lines = text.splitlines()
        for n, line in enumerate(lines, start=1):
            if not line.strip():
                continue
            try:
                record = json.loads(line)
                if not isinstance(record, dict):
                    raise TaskError("not a JSON object")
                if record.get("op") == "add":
                    self._check_new(record["object"], record["person"], record["priority"], True)
                self._apply(record, write=False)
            except (ValueError, KeyError, TypeError) as exc:
                what = f"missing key {exc}" if isinstance(exc, KeyError) else str(exc)
                if self._torn and n == len(lines):
                    what = f"cut mid-write ({len(line.encode())} bytes, no newline): {what}"
                self.problems.append(f"{self.journal}:{n}: {what}; line skipped")


def _request(request_id: str) -> dict:
    return {"request": str(request_id)} if request_id else {}


def _task_record(task: Task) -> dict:
    return {
        "id": task.id,
        "object": task.object_id,
        "person": task.person_id,
        "priority": task.priority,
        "t": task.created_s,
    }
