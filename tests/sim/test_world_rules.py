"""Command rules of the simulator: MOVE_TO, PICK_UP and DELIVER succeed and fail as DESIGN says."""

import pytest
from simworld import make_box_world

from office_sim.scenario import TaskSpec
from office_sim.commands import (
    DELIVER,
    DELIVERED,
    DONE,
    FAILED,
    MOVE_TO,
    PICK_UP,
    PICKED_UP,
    STARTED,
    STOP,
    TIMED_OUT,
    Command,
)

TASK = TaskSpec("cup", "alice", 5.0)


def world_with(tasks=(TASK,), **cfg):
    w = make_box_world(tasks=tasks, person_step_std_m=0.0, **cfg)
    w.place_entity("cup", [1.5, 3.0])
    w.place_entity("pen", [1.5, 4.5])
    w.place_entity("alice", [4.5, 3.0])
    return w


def run_until_event(w, types, max_s=30.0):
    for _ in range(w.config.steps(max_s)):
        evs = [e for e in w.step() if e.type in types]
        if evs:
            return evs[0]
    raise AssertionError(f"no event of types {types} within {max_s} s")


def test_move_to_reaches_the_region_and_reports_done():
    w = world_with()
    evs = w.command(Command(MOVE_TO, 1, region="west", duration_s=30.0))
    assert [e.type for e in evs] == [STARTED]
    ev = run_until_event(w, {DONE, TIMED_OUT, FAILED})
    assert ev.type == DONE and ev.command_id == 1
    assert abs(w.robot_pose()[0] - 1.5) < w.config.goal_tolerance_m + 0.05
    assert 1.0 < ev.elapsed_s < 30.0


def test_move_to_that_runs_out_of_time_reports_timed_out():
    w = world_with()
    w.command(Command(MOVE_TO, 2, region="west", duration_s=0.5))
    ev = run_until_event(w, {DONE, TIMED_OUT, FAILED})
    assert ev.type == TIMED_OUT and ev.elapsed_s == pytest.approx(0.5, abs=0.011)


@pytest.mark.parametrize(
    "cmd,reason",
    [
        (Command(MOVE_TO, 3, region="kitchen", duration_s=5), "unknown region 'kitchen'"),
        (Command(MOVE_TO, 3, region="west", duration_s=0), "duration_s > 0"),
        (Command(PICK_UP, 3, object_id="teapot"), "unknown object 'teapot'"),
        (Command(DELIVER, 3, object_id="cup", person_id="zoe"), "unknown person 'zoe'"),
        (Command(9, 3), "unknown command type 9"),
    ],
)
def test_unknown_names_fail_at_once_and_the_sim_keeps_running(cmd, reason):
    w = world_with()
    evs = w.command(cmd)
    assert len(evs) == 1 and evs[0].type == FAILED and reason in evs[0].reason
    t0 = w.t
    w.run(1.0)
    assert w.t == pytest.approx(t0 + 1.0) and not w.busy()


def test_pick_up_within_reach_succeeds_after_the_manipulation_time():
    w = world_with()
    w.set_robot_pose([2.2, 3.0, 3.14])
    w.command(Command(PICK_UP, 4, object_id="cup", region="west"))
    ev = run_until_event(w, {PICKED_UP, FAILED})
    assert ev.type == PICKED_UP and ev.elapsed_s == pytest.approx(1.0, abs=0.011)
    assert w.held == ["cup"]
    truth = {e.id: e for e in w.ground_truth()}
    assert truth["cup"].held


@pytest.mark.parametrize(
    "setup,reason",
    [
        (lambda w: w.set_robot_pose([4.0, 3.0, 0.0]), "not within reach"),
        (
            lambda w: (
                w.set_robot_pose([2.0, 3.5, 0.0]),
                w.entities.object_held.__setitem__(1, True),
                w.held.append("pen"),
            ),
            "hands full",
        ),
    ],
)
def test_pick_up_fails_out_of_reach_or_with_full_hands(setup, reason):
    w = world_with()
    setup(w)
    w.command(Command(PICK_UP, 5, object_id="cup"))
    ev = run_until_event(w, {PICKED_UP, FAILED})
    assert ev.type == FAILED and reason in ev.reason
    assert "cup" not in w.held


def test_pick_up_of_a_held_object_fails():
    w = world_with(carry_capacity=2)
    w.set_robot_pose([2.0, 3.0, 0.0])
    w.command(Command(PICK_UP, 6, object_id="cup"))
    assert run_until_event(w, {PICKED_UP, FAILED}).type == PICKED_UP
    w.command(Command(PICK_UP, 7, object_id="cup"))
    ev = run_until_event(w, {PICKED_UP, FAILED})
    assert ev.type == FAILED and "already holding 'cup'" in ev.reason


def pick_cup(w):
    w.set_robot_pose([2.0, 3.0, 0.0])
    w.command(Command(PICK_UP, 10, object_id="cup"))
    assert run_until_event(w, {PICKED_UP, FAILED}).type == PICKED_UP


def test_deliver_held_object_of_a_task_to_its_person_within_reach():
    w = world_with()
    pick_cup(w)
    w.set_robot_pose([3.8, 3.0, 0.0])
    w.command(Command(DELIVER, 11, object_id="cup", person_id="alice", region="east"))
    ev = run_until_event(w, {DELIVERED, FAILED})
    assert ev.type == DELIVERED and ev.task_id == 1
    truth = {e.id: e for e in w.ground_truth()}
    assert truth["cup"].delivered and not truth["cup"].held and w.held == []
    assert w.tasks[0].delivered
    # Delivered objects are with their person and cannot be picked up again.
    w.command(Command(PICK_UP, 12, object_id="cup"))
    ev = run_until_event(w, {PICKED_UP, FAILED})
    assert ev.type == FAILED and "already delivered" in ev.reason


@pytest.mark.parametrize(
    "pick,tasks,robot_x,reason",
    [
        (False, (TASK,), 3.8, "not holding 'cup'"),
        (True, (TaskSpec("cup", "alice", 1.0),), 2.0, "'alice' is not within reach"),
        (True, (), 3.8, "no pending task delivers 'cup' to 'alice'"),
        (True, (TaskSpec("pen", "alice", 1.0),), 3.8, "no pending task delivers 'cup' to 'alice'"),
    ],
)
def test_deliver_fails_without_object_task_or_person_in_reach(pick, tasks, robot_x, reason):
    w = world_with(tasks=tasks)
    if pick:
        pick_cup(w)
    w.set_robot_pose([robot_x, 3.0, 0.0])
    w.command(Command(DELIVER, 13, object_id="cup", person_id="alice"))
    ev = run_until_event(w, {DELIVERED, FAILED})
    assert ev.type == FAILED and reason in ev.reason
    assert not any(e.delivered for e in w.ground_truth())


def test_a_new_command_preempts_the_running_one_and_stop_stands_still():
    w = world_with()
    w.command(Command(MOVE_TO, 20, region="west", duration_s=30))
    w.run(0.5)
    evs = w.command(Command(STOP, 21))
    assert [(e.type, e.command_id) for e in evs] == [(FAILED, 20), (DONE, 21)]
    assert "preempted by command 21" in evs[0].reason
    w.run(1.0)
    pose = w.robot_pose()
    w.run(1.0)
    assert abs(w.robot_pose()[0] - pose[0]) < 1e-3


def test_step_dt_advances_whole_physics_steps():
    w = world_with()
    w.step(0.25)
    assert w.step_count == 25
    with pytest.raises(ValueError, match="not a whole number"):
        w.step(0.015)
