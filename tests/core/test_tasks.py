"""errand.tasks: the queue's state machine, its refusals, and the journal."""

import re

import pytest
from full_disk import FullDisk
from task_requests import BAD_REQUESTS

from errand.tasks import CANCELLED, DELIVERED, FAILED, PENDING, PICKED_UP, TaskError, TaskQueue

OBJECTS, PEOPLE = ("mug", "book", "laptop"), ("alice", "dave")


def queue(journal=None):
    return TaskQueue(OBJECTS, PEOPLE, journal)


def test_a_task_goes_pending_picked_up_delivered_with_its_times():
    q = queue()
    t = q.add("mug", "alice", 5.0, t=1.0)
    assert (t.id, t.status, t.created_s) == (1, PENDING, 1.0)
    assert q.picked_up("mug", t=4.0).status == PICKED_UP
    assert q.picked_up("mug", t=4.5) is None  # already picked up
    done = q.delivered("mug", "alice", t=9.0)
    assert (done.status, done.picked_up_s, done.finished_s) == (DELIVERED, 4.0, 9.0)
    assert q.open_tasks() == [] and q.delivered("mug", "alice", t=10.0) is None


def test_handing_the_object_to_someone_else_fails_the_task_with_the_reason():
    q = queue()
    q.add("book", "dave", 2.0, t=0.0)
    q.picked_up("book", t=1.0)
    failed = q.delivered("book", "alice", t=2.0)
    assert failed.status == FAILED and "handed to 'alice', not to 'dave'" in failed.reason


def test_events_for_objects_without_an_open_task_change_nothing():
    q = queue()
    q.add("mug", "alice", 1.0, t=0.0)
    assert q.picked_up("book", t=1.0) is None and q.delivered("laptop", "dave", t=1.0) is None
    assert [t.status for t in q.tasks] == [PENDING]


def test_cancel_an_open_task_but_not_an_unknown_or_finished_one():
    q = queue()
    a = q.add("mug", "alice", 1.0, t=0.0)
    b = q.add("book", "dave", 1.0, t=0.0)
    q.picked_up("book", t=1.0)
    assert q.cancel(b.id, t=2.0).status == CANCELLED  # picked up is still open
    with pytest.raises(TaskError, match="already cancelled"):
        q.cancel(b.id, t=3.0)
    with pytest.raises(TaskError, match="no task 7"):
        q.cancel(7, t=3.0)
    q.picked_up("mug", t=3.0)
    q.delivered("mug", "alice", t=4.0)
    with pytest.raises(TaskError, match="already delivered"):
        q.cancel(a.id, t=5.0)


#: Beyond the shared table: the refusal lists the objects the queue knows.
NAMES_THE_KNOWN = ("teapot", "alice", 1.0, "unknown object 'teapot' (known: mug, book, laptop)")


@pytest.mark.parametrize("obj,person,priority,reason", BAD_REQUESTS + [NAMES_THE_KNOWN])
def test_bad_requests_are_refused_with_the_reason_and_change_nothing(
    tmp_path, obj, person, priority, reason
):
    q = queue(tmp_path / "j.jsonl")
    q.add("book", "alice", 1.0, t=0.0)
    before = (q.tasks, (tmp_path / "j.jsonl").read_text())
    with pytest.raises(TaskError, match=re.escape(reason)):
        q.add(obj, person, priority, t=1.0)
    assert (q.tasks, (tmp_path / "j.jsonl").read_text()) == before


def test_the_journal_replays_every_accepted_change(tmp_path):
    path = tmp_path / "tasks.jsonl"
    q = queue(path)
    q.add("mug", "alice", 5.0, t=1.0)
    q.add("book", "dave", 2.0, t=2.0)
    q.add("laptop", "dave", 4.0, t=3.0)
    q.picked_up("mug", t=4.0)
    q.delivered("mug", "alice", t=5.0)
    q.cancel(2, t=6.0)
    again = queue(path)
    assert again.tasks == q.tasks and again.problems == []
    assert again.add("book", "alice", 1.0, t=7.0).id == 4  # ids go on; book is free again
    assert len(path.read_text().splitlines()) == 7


def test_scenario_tasks_load_only_into_an_empty_journal(tmp_path):
    path = tmp_path / "tasks.jsonl"
    specs = [("mug", "alice", 5.0), ("unicorn", "dave", 1.0), ("book", "dave", 2.0)]
    added, refused = queue(path).load(specs)
    assert [t.id for t in added] == [1, 2] and len(refused) == 1
    assert "scenario task 1 (unicorn -> dave) refused: unknown object 'unicorn'" in refused[0]
    q = queue(path)
    assert q.load(specs) == ([], []) and len(q.tasks) == 2


def test_a_malformed_journal_line_is_reported_with_file_and_line_and_the_rest_replayed(tmp_path):
    path = tmp_path / "tasks.jsonl"
    q = queue(path)
    q.add("mug", "alice", 5.0, t=1.0)
    q.add("book", "dave", 2.0, t=2.0)
    lines = path.read_text().splitlines()
    bad = [lines[0], "{not json", '{"op": "cancel", "t": 3.0}', '{"op": "fly", "id": 1, "t": 1}']
    path.write_text("\n".join(bad + lines[1:]) + "\n")
    again = queue(path)
    assert [t.id for t in again.tasks] == [1, 2]
    assert [p.split(": ")[0] for p in again.problems] == [f"{path}:2", f"{path}:3", f"{path}:4"]
    assert "missing key 'id'" in again.problems[1] and "unknown op 'fly'" in again.problems[2]


def test_a_journal_cut_mid_write_loads_every_complete_record_and_goes_on_a_new_line(tmp_path):
    path = tmp_path / "tasks.jsonl"
    q = queue(path)
    q.add("mug", "alice", 5.0, t=1.0)
    q.add("book", "dave", 2.0, t=2.0)
    whole = path.read_bytes()
    path.write_bytes(whole[: len(whole) - 9])  # the second record cut mid-write
    again = queue(path)
    assert [t.object_id for t in again.tasks] == ["mug"]
    assert again.problems and f"{path}:2: cut mid-write" in again.problems[0]
    again.add("laptop", "dave", 1.0, t=3.0)  # appended after the cut tail, on a line of its own
    third = queue(path)
    assert [t.object_id for t in third.tasks] == ["mug", "laptop"]
    assert len(third.problems) == 1 and "cut mid-write" not in third.problems[0]
    third.add("book", "dave", 2.0, t=4.0)
    assert [t.object_id for t in queue(path).tasks] == ["mug", "laptop", "book"]


@pytest.mark.parametrize("room", [0, 30], ids=["nothing written", "cut part-way"])
def test_a_full_disk_refuses_a_users_change_keeps_the_robots_and_leaves_no_torn_record(
    tmp_path, monkeypatch, room
):
    from errand.tasks import queue as queue_module

    path = tmp_path / "tasks.jsonl"
    q = queue(path)
    q.add("mug", "alice", 5.0, t=1.0)
    before = path.read_bytes()
    monkeypatch.setattr(queue_module, "os", FullDisk(room))
    with pytest.raises(TaskError, match="cannot write the journal: No space left on device"):
        q.add("book", "dave", 2.0, t=2.0)
    with pytest.raises(TaskError, match="No space left on device"):
        q.cancel(1, t=2.5)
    assert [(t.id, t.status) for t in q.tasks] == [(1, PENDING)] and path.read_bytes() == before
    # What the robot did happened: applied, and held until the journal can take it.
    q.picked_up("mug", t=3.0)
    assert q.tasks[0].status == PICKED_UP and [r["op"] for r in q.unwritten] == ["picked_up"]
    assert q.write_error == "No space left on device" and path.read_bytes() == before
    monkeypatch.undo()
    assert q.flush() and q.unwritten == [] and q.write_error == ""  # room again: written
    q.add("book", "dave", 2.0, t=4.0)
    again = queue(path)
    assert again.tasks == q.tasks and again.problems == []


def test_a_journal_on_a_disk_that_is_really_full_refuses_the_task_until_there_is_room(tiny_disk):
    mnt, fill = tiny_disk
    path = mnt / "tasks.jsonl"
    q = queue(path)
    q.add("mug", "alice", 5.0, t=1.0)
    filler = fill()
    # The journal's last page still has room: records go in until it is full, then the refusal.
    refusal, t = None, 2.0
    while refusal is None and t < 500:
        try:
            if q.open_tasks():
                q.cancel(q.open_tasks()[0].id, t=t)
            else:
                q.add("mug", "alice", 5.0, t=t)
        except TaskError as exc:
            refusal = str(exc)
        t += 1.0
    assert refusal and "cannot write the journal: No space left on device" in refusal
    assert queue(path).tasks == q.tasks  # every accepted change, and no torn record
    filler.unlink()
    q.add("book", "dave", 2.0, t=t)
    again = queue(path)
    assert again.tasks == q.tasks and again.problems == []
