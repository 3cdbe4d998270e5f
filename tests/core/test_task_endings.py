"""Every accepted task ends: a refused act fails its task, a failure budget, no task for an object
that was handed over, the robot's own report reconciles a queue that missed events; and the
agent never repeats a command the robot refused in the same state."""

import re

import numpy as np
import pytest
from errand.policy import Agent, ManualPolicy, PolicyState, Reward, ShapedReward, TaskView
from errand_spec.codes import CANCELLED_REASON, PREEMPTED_REASON
from errand.policy.core import DELIVER, EVENT_FAILED as FAILED_EVENT, EVENT_PLACED as PLACED
from errand.policy.core import PICK_UP, PUT_DOWN
from errand.tasks import CANCELLED, DELIVERED, FAILED, PENDING, PICKED_UP, TaskError, TaskQueue

OBJECTS, PEOPLE = ("mug", "stapler", "book"), ("alice", "carol")


def test_a_task_for_an_object_already_handed_over_is_refused_with_the_reason():
    q = TaskQueue(OBJECTS, PEOPLE)
    q.add("stapler", "carol", 2.0, t=0.0)
    q.picked_up("stapler", t=10.0)
    q.delivered("stapler", "carol", t=24.2)
    with pytest.raises(TaskError, match=r"'stapler' was handed to 'carol' at sim 24.2 s: it is "
                       r"with its person, and the robot cannot take an object back"):  # fmt: skip
        q.add("stapler", "carol", 5.0, t=30.0)
    # Also when the queue only learns it from the robot's report (a hand-over with no task).
    q2 = TaskQueue(OBJECTS, PEOPLE)
    q2.robot_reported((), {"book": ("alice", 3.0)}, t=4.0)
    with pytest.raises(TaskError, match="'book' was handed to 'alice'"):
        q2.add("book", "carol", 1.0, t=5.0)
    assert q2.add("mug", "carol", 1.0, t=5.0).status == PENDING


def test_an_object_given_back_may_be_asked_for_again_and_a_restart_remembers(tmp_path):
    journal = tmp_path / "tasks.jsonl"
    q = TaskQueue(OBJECTS, PEOPLE, journal)
    q.add("stapler", "carol", 2.0, t=0.0)
    q.picked_up("stapler", t=10.0)
    q.delivered("stapler", "carol", t=24.2)
    assert not q.returned("stapler", t=20.0)  # before the hand-over: not of it
    assert not q.returned("mug", t=30.0)  # never handed over
    assert q.returned("stapler", t=84.2) and not q.returned("stapler", t=85.0)
    # A report from before the return (the latched state) does not take it back again.
    q.robot_reported((), {"stapler": ("carol", 24.2)}, t=50.0)
    again = q.add("stapler", "alice", 1.0, t=90.0)
    assert again.status == PENDING
    restarted = TaskQueue(OBJECTS, PEOPLE, journal)
    assert restarted.problems == [] and "stapler" not in restarted.handed_over
    assert restarted.open_for("stapler").id == again.id
    last = journal.read_text().splitlines()[-2]
    assert '"op": "returned"' in last and '"object": "stapler"' in last and '"id": 0' in last
    # Delivered again and given back again: refused, then accepted.
    restarted.picked_up("stapler", t=100.0)
    restarted.delivered("stapler", "alice", t=120.0)
    with pytest.raises(TaskError, match="'stapler' was handed to 'alice' at sim 120.0 s"):
        restarted.add("stapler", "carol", 1.0, t=121.0)
    assert restarted.returned("stapler", t=180.0)
    assert restarted.add("stapler", "carol", 1.0, t=181.0).status == PENDING


def test_a_queue_that_missed_a_hand_over_and_its_return_catches_up_from_the_report():
    q = TaskQueue(OBJECTS, PEOPLE)
    task = q.add("book", "alice", 1.0, t=0.0)
    q.picked_up("book", t=5.0)
    changed = q.robot_reported((), {"book": ("alice", 9.0)}, t=80.0, returns={"book": 69.0})
    assert [t.id for t in changed] == [task.id] and q.get(task.id).status == DELIVERED
    assert "book" not in q.handed_over
    assert q.add("book", "carol", 1.0, t=81.0).status == PENDING


def test_a_refused_act_fails_its_task_at_once_with_the_robots_reason():
    q = TaskQueue(OBJECTS, PEOPLE)
    task = q.add("mug", "alice", 1.0, t=0.0)
    failed = q.command_failed(task.id, "mug", "hands full (holding folder)", t=3.0, refused=True)
    assert failed.id == task.id and failed.status == FAILED
    assert failed.reason == "the robot refused to serve it: hands full (holding folder)"
    assert q.command_failed(task.id, "mug", "again", t=4.0, refused=True) is None  # not open


def test_the_failure_budget_fails_a_task_with_the_last_reason_and_survives_a_restart(tmp_path):
    journal = tmp_path / "tasks.jsonl"
    q = TaskQueue(OBJECTS, PEOPLE, journal, max_failed_acts=3)
    q.add("mug", "alice", 1.0, t=0.0)
    assert q.command_failed(1, "mug", "'mug' was not seen in region 'a'", t=1.0) is None
    assert q.command_failed(1, "", "region 'b' is unreachable", t=2.0) is None  # a move
    assert q.open_tasks()[0].status == PENDING
    q = TaskQueue(OBJECTS, PEOPLE, journal, max_failed_acts=3)  # restarted: the count is kept
    assert q.failed_acts == {1: 2}
    failed = q.command_failed(0, "mug", "region 'c' is unreachable", t=3.0)  # by its object
    assert failed.status == FAILED and failed.reason == (
        "gave up after 3 failed commands (the last: region 'c' is unreachable)"
    )
    assert TaskQueue(OBJECTS, PEOPLE, journal).tasks[0].status == FAILED
    unlimited = TaskQueue(OBJECTS, PEOPLE)
    unlimited.add("mug", "alice", 1.0, t=0.0)
    for i in range(50):
        assert unlimited.command_failed(1, "mug", "not seen", t=float(i)) is None


def test_what_counts_against_the_budget():
    from errand.tasks import failed_command
    from errand_spec.codes import DELIVER, DONE, MOVE_TO, TIMED_OUT
    from errand_spec.codes import FAILED as FAILED_
    from errand_spec.codes import PICK_UP as PICK_UP_

    assert all(failed_command(FAILED_, c) for c in (MOVE_TO, PICK_UP_, DELIVER))
    assert failed_command(TIMED_OUT, PICK_UP_) and failed_command(TIMED_OUT, DELIVER)
    assert not failed_command(TIMED_OUT, MOVE_TO)  # "move towards r for t s": its normal end
    assert not failed_command(DONE, MOVE_TO)
    # Withdrawn, not failed: a newer command preempted it, its sender cancelled it.
    assert not failed_command(FAILED_, DELIVER, "preempted by command 12")
    assert not failed_command(FAILED_, PICK_UP_, "cancelled by its sender")
    assert failed_command(FAILED_, PICK_UP_, "'mug' was not seen in region 'lab'")


def test_the_robots_report_catches_a_queue_up_with_events_it_missed():
    q = TaskQueue(OBJECTS, PEOPLE)
    a = q.add("mug", "alice", 1.0, t=0.0)
    b = q.add("stapler", "carol", 1.0, t=0.0)
    c = q.add("book", "carol", 1.0, t=0.0)
    q.picked_up("stapler", t=2.0)
    # Missed: the mug picked up; the stapler handed to carol at 9 s; the book to alice at 12 s.
    changed = q.robot_reported(("mug",), {"stapler": ("carol", 9.0), "book": ("alice", 12.0)}, 13)
    assert {t.id for t in changed} == {a.id, b.id, c.id}
    by = {t.id: t for t in q.tasks}
    assert by[a.id].status == PICKED_UP
    assert (by[b.id].status, by[b.id].finished_s) == (DELIVERED, 9.0)
    assert by[c.id].status == FAILED and "handed to 'alice', not to 'carol'" in by[c.id].reason
    assert q.robot_reported(("mug",), {"stapler": ("carol", 9.0)}, 14.0) == []  # idempotent


def _state(held=(), handed_over=()):
    beliefs = {"mug": np.array([1.0, 0.0]), "alice": np.array([0.0, 1.0])}
    tasks = (TaskView(1, "mug", "alice", 1.0),)
    return PolicyState(0.0, np.zeros(2), ("a", "b"), np.zeros((2, 2)), beliefs, tuple(held),
                       tasks, tuple(handed_over))  # fmt: skip


def test_the_agent_never_repeats_a_refused_command_in_the_same_robot_state():
    agent = Agent(ManualPolicy())
    d = agent.decide(_state())
    assert (d.chosen.type, d.chosen.region) == (PICK_UP, "a")
    assert agent.on_event(1, d.chosen.command_id, "mug", "", (), refused=True)  # FAILED
    assert agent.decide(_state()) is None  # the only candidate was refused: nothing to do
    again = agent.decide(_state(handed_over=("book",)))  # the state changed: try again
    assert (again.chosen.type, again.chosen.region) == (PICK_UP, "a")
    assert again.chosen.command_id == d.chosen.command_id + 1


def test_the_agent_leaves_tasks_whose_object_was_handed_over_and_takes_over_a_command():
    agent = Agent(ManualPolicy())
    assert agent.decide(_state(handed_over=("mug",))) is None
    agent.resume(running_id=7, last_command_id=9)
    assert not agent.idle  # waits for command 7 to end
    assert agent.on_event(0, 7, "", "", ())
    assert agent.decide(_state()).chosen.command_id == 10


def test_a_restarted_queue_still_refuses_a_task_for_an_object_handed_over(tmp_path):
    journal = tmp_path / "tasks.jsonl"
    q = TaskQueue(OBJECTS, PEOPLE, journal)
    q.add("stapler", "carol", 2.0, t=0.0)
    q.add("book", "carol", 1.0, t=0.0)
    q.delivered("stapler", "carol", t=24.2)
    q.delivered("book", "alice", t=30.0)  # to someone else: its task fails
    again = TaskQueue(OBJECTS, PEOPLE, journal)  # the journal says who has what
    for obj, person in (("stapler", "carol"), ("book", "alice")):
        with pytest.raises(TaskError, match=f"'{obj}' was handed to '{person}'"):
            again.add(obj, "carol", 5.0, t=40.0)


def test_the_robots_refusals_reach_a_queue_that_missed_them():
    q = TaskQueue(OBJECTS, PEOPLE)
    mug, book = q.add("mug", "alice", 1.0, t=0.0), q.add("book", "carol", 1.0, t=0.0)
    refusals = [(mug.id, "mug", "hands full (holding folder)", 5.0), (0, "stapler", "no", 6.0),
                (book.id, "book", "already holding 'book'", 7.0)]  # fmt: skip
    changed = q.robot_reported(("book",), {}, 8.0, refusals)
    by = {t.id: t for t in q.tasks}
    assert by[mug.id].status == FAILED and "hands full" in by[mug.id].reason
    assert by[book.id].status == PICKED_UP  # held: refused "already holding", still served
    assert {t.id for t in changed} == {mug.id, book.id}
    assert q.robot_reported(("book",), {}, 9.0, refusals) == []  # the same report again


def test_a_failure_of_a_closed_task_is_charged_to_no_other():
    q = TaskQueue(OBJECTS, PEOPLE, max_failed_acts=1)
    old = q.add("mug", "alice", 1.0, t=0.0)
    q.cancel(old.id, t=1.0)
    new = q.add("mug", "carol", 1.0, t=2.0)
    assert q.command_failed(old.id, "mug", "a late time-out of the old task", t=3.0) is None
    assert q.get(new.id).status == PENDING and q.failed_acts.get(new.id, 0) == 0


def test_a_task_cancelled_while_carried_says_where_its_object_was_put_down(tmp_path):
    q = TaskQueue(["mug", "book"], ["alice"], tmp_path / "j.jsonl")
    task = q.add("mug", "alice", 1.0, 0.0)
    q.picked_up("mug", 5.0)
    cancelled = q.cancel(task.id, 6.0)
    assert cancelled.status == CANCELLED and "carried" in cancelled.reason
    placed = q.placed("mug", "kitchen", 9.0)
    assert placed.id == task.id and placed.status == CANCELLED
    assert "'mug' put down in region 'kitchen' at sim 9.0 s" in placed.reason
    assert q.placed("book", "kitchen", 9.0) is None  # no task of it: nothing to say
    again = q.add("mug", "alice", 2.0, 10.0)  # the object is in the office again: served anew
    assert again.status == PENDING
    restarted = TaskQueue(["mug", "book"], ["alice"], tmp_path / "j.jsonl")
    assert restarted.problems == []
    assert restarted.get(task.id).reason == placed.reason and restarted.get(again.id).open


def test_an_open_task_whose_object_is_put_down_waits_for_a_pick_up_again():
    q = TaskQueue(["mug"], ["alice"])
    task = q.add("mug", "alice", 1.0, 0.0)
    q.picked_up("mug", 5.0)
    assert q.placed("mug", "hall", 7.0).status == PENDING
    assert q.placed("mug", "hall", 8.0) is None  # pending already
    q.picked_up("mug", 9.0)
    # A queue that missed the PLACED learns it from the robot's report (held no more).
    assert [t.status for t in q.robot_reported((), {}, 9.0)] == []  # the report is not newer
    assert [t.status for t in q.robot_reported((), {}, 12.0)] == [PENDING]
    assert q.get(task.id).open


def test_a_report_older_than_a_put_down_does_not_pick_the_object_up_again():
    q = TaskQueue(["mug"], ["alice"])
    q.add("mug", "alice", 1.0, 0.0)
    q.picked_up("mug", 5.0)
    q.placed("mug", "hall", 7.0)
    assert q.robot_reported(("mug",), {}, 6.0) == []  # sent before the put-down
    assert [t.status for t in q.robot_reported(("mug",), {}, 8.0)] == [PICKED_UP]


def test_a_cancel_that_beats_the_pick_up_still_says_where_the_object_was_put_down():
    q = TaskQueue(["mug"], ["alice"])
    task = q.add("mug", "alice", 1.0, 0.0)
    q.cancel(task.id, 4.0)  # the robot was grasping it: its PICKED_UP comes after
    assert q.picked_up("mug", 5.0) is None
    assert "'mug' put down in region 'hall'" in q.placed("mug", "hall", 7.0).reason
    assert q.placed("mug", "lab", 9.0) is None  # said once


def _held_state(held, tasks=()):
    beliefs = {"mug": np.array([0.1, 0.9]), "alice": np.array([0.0, 1.0])}
    return PolicyState(0.0, np.zeros(2), ("a", "b"), np.zeros((2, 2)), beliefs, tuple(held),
                       tuple(tasks))  # fmt: skip


def test_the_agent_puts_down_an_object_no_open_task_wants_back_where_it_was_picked_from():
    agent = Agent(ManualPolicy())
    d = agent.decide(_held_state(["mug"]))
    assert (d.chosen.type, d.chosen.region, d.chosen.object_id) == (PUT_DOWN, "b", "mug")
    assert d.chosen.task_id == 0 and agent.stale([]) == 0  # serves no task: never withdrawn
    assert agent.on_event(FAILED_EVENT, d.chosen.command_id, "mug", "", ())  # b unreachable
    d2 = agent.decide(_held_state(["mug"]))
    assert (d2.chosen.type, d2.chosen.region) == (PUT_DOWN, "")  # then where it stands
    assert agent.on_event(PLACED, d2.chosen.command_id, "mug", "", ())
    # Wanted by an open task: no put-down, the policy serves it.
    d3 = agent.decide(_held_state(["mug"], [TaskView(4, "mug", "alice", 1.0, True)]))
    assert d3.chosen.type == DELIVER and d3.chosen.task_id == 4


def test_the_agent_names_its_command_stale_once_the_open_tasks_no_longer_call_for_it():
    agent = Agent(ManualPolicy())
    d = agent.decide(_state())
    mug = TaskView(1, "mug", "alice", 1.0)
    assert d.chosen.task_id == 1
    assert agent.stale([mug]) == 0 and agent.stale([]) == d.chosen.command_id
    agent.on_event(FAILED_EVENT, d.chosen.command_id, "mug", "", (), reason=CANCELLED_REASON)
    assert agent.stale([]) == 0
    # A put-down whose object is wanted again is stale too; one taken over never is.
    put = agent.decide(_held_state(["mug"]))
    assert put.chosen.type == PUT_DOWN and agent.stale([]) == 0
    assert agent.stale([TaskView(5, "mug", "bob", 1.0)]) == put.chosen.command_id
    agent.resume(running_id=40, last_command_id=40)
    assert agent.stale([]) == 0


def test_a_put_down_withdrawn_is_no_failure_and_after_three_failures_the_agent_gives_up():
    agent = Agent(ManualPolicy(), Reward(1.0, ShapedReward(failed=-5.0)))
    regions = []
    for reason, refused in ((PREEMPTED_REASON.format(9), False), ("unreachable", False),
                            ("timed out", False), ("unreachable", False)):  # fmt: skip
        d = agent.decide(_held_state(["mug"]))
        regions.append(d.chosen.region)
        assert agent.on_event(FAILED_EVENT, d.chosen.command_id, "mug", "", (), reason=reason)
    assert regions == ["b", "b", "", ""]  # withdrawn: the same again; failed: where it stands
    assert agent.decide(_held_state(["mug"])) is None  # three failures: left in the hands
    assert agent._events == []  # the agent's own put-downs earn no shaped "failed"


def test_a_request_id_sent_again_gets_the_first_answer_and_adds_nothing_even_after_a_restart(
    tmp_path,
):
    q = TaskQueue(["mug", "book"], ["alice"], tmp_path / "j.jsonl")
    first = q.add("mug", "alice", 1.0, 0.0, request_id="c1-1")
    assert q.add("mug", "alice", 1.0, 2.0, request_id="c1-1") == first  # not "already open"
    with pytest.raises(TaskError, match="unknown object 'teapot'") as refused:
        q.add("teapot", "alice", 1.0, 3.0, request_id="c1-2")
    q.objects = ("mug", "book", "teapot")  # the office changed: still the first answer
    with pytest.raises(TaskError, match=re.escape(str(refused.value))):
        q.add("teapot", "alice", 1.0, 4.0, request_id="c1-2")
    assert q.cancel(first.id, 5.0, request_id="c1-3").status == CANCELLED
    assert q.cancel(first.id, 6.0, request_id="c1-3").status == CANCELLED  # not "already"
    with pytest.raises(TaskError, match="already cancelled"):
        q.cancel(first.id, 6.0, request_id="c1-4")
    assert len(q.tasks) == 1
    restarted = TaskQueue(["mug", "book"], ["alice"], tmp_path / "j.jsonl")
    assert restarted.add("mug", "alice", 1.0, 9.0, request_id="c1-1").id == first.id
    assert restarted.add("mug", "alice", 1.0, 9.0, request_id="c1-5").id == first.id + 1
