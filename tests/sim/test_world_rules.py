"""Command rules of the simulator: MOVE_TO, PICK_UP and DELIVER succeed and fail as DESIGN says."""

import numpy as np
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
    PLACED,
    PUT_DOWN,
    RETURNED,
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
    assert evs[0].refused  # repeating it cannot change the answer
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


def test_pick_up_turns_to_find_the_object_with_the_camera_and_drives_to_it():
    w = world_with()
    w.set_robot_pose([4.0, 3.0, 0.0])  # the cup is 2.5 m behind the robot
    w.command(Command(PICK_UP, 5, object_id="cup"))
    ev = run_until_event(w, {PICKED_UP, FAILED, TIMED_OUT})
    assert ev.type == PICKED_UP, ev
    assert abs(w.robot_pose()[0] - 1.5) <= w.config.reach_m
    assert ev.elapsed_s > 3.0  # it turned and drove before the one-second grasp


@pytest.mark.parametrize(
    "setup,cmd,reason",
    [
        (
            lambda w: (w.entities.object_held.__setitem__(1, True), w.held.append("pen")),
            Command(PICK_UP, 6, object_id="cup"),
            "hands full (holding pen)",
        ),
        (lambda w: None, Command(DELIVER, 6, object_id="cup", person_id="alice"), "not holding"),
    ],
)
def test_a_command_the_robot_cannot_even_try_fails_at_once(setup, cmd, reason):
    w = world_with()
    setup(w)
    evs = w.command(cmd)
    assert [e.type for e in evs] == [FAILED] and reason in evs[0].reason and not w.busy()
    assert evs[0].refused


def test_pick_up_of_a_held_object_fails():
    w = world_with(carry_capacity=2)
    w.set_robot_pose([2.0, 3.0, 3.14])
    w.command(Command(PICK_UP, 6, object_id="cup"))
    assert run_until_event(w, {PICKED_UP, FAILED}).type == PICKED_UP
    evs = w.command(Command(PICK_UP, 7, object_id="cup"))
    assert evs[0].type == FAILED and "already holding 'cup'" in evs[0].reason


def pick_cup(w):
    w.set_robot_pose([2.0, 3.0, 3.14])
    w.command(Command(PICK_UP, 10, object_id="cup"))
    assert run_until_event(w, {PICKED_UP, FAILED}).type == PICKED_UP


def test_deliver_the_held_object_to_a_person_within_reach_with_or_without_a_task():
    """The simulator judges only the physics of a hand-over: tasks are the task queue's."""
    w = world_with(tasks=())
    pick_cup(w)
    w.set_robot_pose([3.8, 3.0, 0.0])
    w.command(Command(DELIVER, 11, object_id="cup", person_id="alice", region="east", task_id=4))
    ev = run_until_event(w, {DELIVERED, FAILED})
    assert ev.type == DELIVERED and ev.task_id == 4  # the command's task id, echoed
    truth = {e.id: e for e in w.ground_truth()}
    assert truth["cup"].delivered and not truth["cup"].held and w.held == []
    # Delivered objects are with their person and cannot be picked up again.
    evs = w.command(Command(PICK_UP, 12, object_id="cup"))
    assert evs[0].type == FAILED and "already delivered" in evs[0].reason


def test_the_approach_follows_a_person_who_walks_away():
    w = world_with(walk_speed_mps=0.3)
    pick_cup(w)
    i = w.entities.person_ids.index("alice")
    start = w.entities.person_pos[i].copy()
    w.entities.person_goal[i] = np.array([5.2, 5.2])
    w.entities.person_path[i] = np.array([[4.5, 4.5], [5.2, 5.2]])  # walking away, north-east
    w.command(Command(DELIVER, 14, object_id="cup", person_id="alice", region="east"))
    ev = run_until_event(w, {DELIVERED, FAILED, TIMED_OUT}, max_s=60.0)
    assert ev.type == DELIVERED, ev
    moved = np.hypot(*(w.entities.person_pos[i] - start))
    assert moved > 1.0  # she was reached well away from where the approach began


def test_a_person_who_steps_away_during_the_hand_over_is_found_again_and_served():
    w = world_with()
    pick_cup(w)
    w.set_robot_pose([3.8, 3.0, 0.0])
    w.command(Command(DELIVER, 15, object_id="cup", person_id="alice", region="east"))
    runner = w.commands
    for _ in range(w.config.steps(10.0)):  # until the hand-over begins
        w.step()
        if runner._approach is not None and runner._approach.phase == "hold":
            break
    assert runner._approach.phase == "hold"
    w.place_entity("alice", [2.5, 4.2])  # behind the robot, 1.8 m away: unseen, out of reach
    ev = run_until_event(w, {DELIVERED, FAILED, TIMED_OUT}, max_s=60.0)
    assert ev.type == DELIVERED, ev  # it turned round, found her and closed in again
    assert np.hypot(*(w.robot_pose()[:2] - [2.5, 4.2])) <= w.config.reach_m


def test_the_first_look_is_taken_short_of_the_region_mean():
    w = world_with()
    w.place_entity("cup", [5.8, 0.5])  # behind the robot, out of the camera's 4 m from west
    w.set_robot_pose([5.0, 3.0, np.pi])
    w.command(Command(PICK_UP, 16, object_id="cup", region="west"))
    for _ in range(w.config.steps(20.0)):
        w.step()
        if w.commands._approach.phase == "look":
            break
    # It stopped about a metre short of the mean, not on top of what lies there.
    assert 0.8 <= np.hypot(*(w.robot_pose()[:2] - [1.5, 3.0])) <= 1.1


def test_an_object_hidden_behind_another_is_found_from_across_the_region():
    w = world_with()
    # From the east (where the robot comes from) the pen hides the cup: both on one line.
    w.place_entity("cup", [1.2, 3.0])
    w.place_entity("pen", [1.5, 3.0])
    w.set_robot_pose([5.5, 3.0, np.pi])
    w.command(Command(PICK_UP, 17, object_id="cup", region="west"))
    ev = run_until_event(w, {PICKED_UP, FAILED, TIMED_OUT}, max_s=90.0)
    assert ev.type == PICKED_UP, ev
    assert ev.elapsed_s > 2 * np.pi / w.config.max_turn_rps  # after a first look that failed


def test_deliver_fails_with_the_reason_when_the_person_is_not_seen_in_the_region():
    w = world_with()
    pick_cup(w)
    w.place_entity("alice", [5.6, 5.6])  # 4.6 m from the west region: beyond the camera's 4 m
    w.command(Command(DELIVER, 13, object_id="cup", person_id="alice", region="west"))
    ev = run_until_event(w, {DELIVERED, FAILED, TIMED_OUT})
    assert ev.type == FAILED and "'alice' was not seen in region 'west'" in ev.reason
    assert w.held == ["cup"] and not any(e.delivered for e in w.ground_truth())


def test_an_approach_that_takes_too_long_times_out():
    w = world_with()
    w.set_robot_pose([4.0, 3.0, 0.0])
    w.command(Command(PICK_UP, 15, object_id="cup", duration_s=1.5))
    ev = run_until_event(w, {PICKED_UP, FAILED, TIMED_OUT})
    assert ev.type == TIMED_OUT and ev.elapsed_s == pytest.approx(1.5, abs=0.011)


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


def test_the_second_look_is_taken_in_the_regions_own_room():
    """The shelf region lies against office_a's east wall; the marker hides the stapler from where
    the robot first looks. Straight across the region is inside the wall: the second look is taken
    from another side, in office_a, and finds the stapler (this failed 93 times in one benchmark
    episode when the second viewpoint was taken behind the wall, in office_b)."""
    from office_sim import CONFIG_DIR, SimConfig, World, apply_scenario, generate_scenario
    from office_sim import load_office, office_path

    office = load_office(office_path("default", CONFIG_DIR))
    scenario = generate_scenario(office, 64, 8, objects="tasks")
    w = World(apply_scenario(office, scenario), scenario, SimConfig(physics_dt=0.05))
    w.set_robot_pose([17.5, 6.8, 3.1])
    w.command(Command(PICK_UP, 1, object_id="stapler", region="office_a_shelf"))
    room = w.office.room_of("office_a")
    for _ in range(w.config.steps(60.0)):
        done = [e for e in w.step() if e.type in (PICKED_UP, FAILED, TIMED_OUT)]
        if w.commands._approach is not None and w.commands._approach.second_look_done:
            assert room.contains(w.robot_pose()[:2]) or w.robot_pose()[1] < 2.0
        if done:
            break
    assert done[0].type == PICKED_UP, done[0]


def test_the_robot_reports_what_it_holds_runs_and_handed_over():
    """The robot is the one owner of "held": every event carries it, and the robot's state says
    what it holds, which command runs, the last command id and every hand-over."""
    w = world_with(tasks=())
    s0 = w.robot_state()
    assert (s0.held, s0.running_id, s0.last_command_id, s0.handovers) == ((), 0, 0, ())
    w.set_robot_pose([2.0, 3.0, 3.14])
    started = w.command(Command(PICK_UP, 10, object_id="cup"))
    assert not started[0].refused and w.robot_state().running_id == 10
    picked = run_until_event(w, {PICKED_UP, FAILED})
    assert picked.type == PICKED_UP and picked.held == ("cup",)
    assert (w.robot_state().held, w.robot_state().running_id) == (("cup",), 0)
    w.set_robot_pose([3.8, 3.0, 0.0])
    w.command(Command(DELIVER, 12, object_id="cup", person_id="alice", region="east"))
    done = run_until_event(w, {DELIVERED, FAILED})
    assert done.type == DELIVERED and done.held == ()
    s1 = w.robot_state()
    assert s1.last_command_id == 12 and s1.held == ()
    assert [(h.object_id, h.person_id) for h in s1.handovers] == [("cup", "alice")]
    assert s1.handovers[0].t == pytest.approx(done.t)
    again = w.command(Command(PICK_UP, 13, object_id="cup", task_id=4))
    assert again[0].refused and "already delivered" in again[0].reason
    [refusal] = w.robot_state().refusals  # kept in the state, for a queue that was down
    assert (refusal.command_id, refusal.task_id, refusal.object_id) == (13, 4, "cup")


def test_a_handed_over_object_comes_back_where_its_prior_says_after_return_after_s():
    """With ``return_after_s`` the person leaves the object back in the office: a RETURNED event
    of no command (no place in it), the hand-over kept with its time, the object seen again in
    a region of its prior (cup: west), and a pick-up of it is no longer refused."""
    w = world_with(tasks=(), return_after_s=20.0)
    w.set_robot_pose([2.0, 3.0, 3.14])
    w.command(Command(PICK_UP, 10, object_id="cup"))
    assert run_until_event(w, {PICKED_UP, FAILED}).type == PICKED_UP
    w.set_robot_pose([3.8, 3.0, 0.0])
    w.command(Command(DELIVER, 11, object_id="cup", person_id="alice", region="east"))
    handed = run_until_event(w, {DELIVERED, FAILED})
    assert handed.type == DELIVERED
    back = run_until_event(w, {RETURNED}, max_s=25.0)
    assert back.t - handed.t == pytest.approx(20.0, abs=w.config.physics_dt * 1.5)
    assert (back.command_id, back.object_id, back.person_id, back.region) == (
        0,
        "cup",
        "alice",
        "",
    )
    [h] = w.robot_state().handovers
    assert (h.object_id, h.t, h.returned_t) == ("cup", pytest.approx(handed.t), back.t)
    truth = {e.id: e for e in w.ground_truth()}["cup"]
    assert not truth.held and not truth.delivered and truth.region == "west"
    assert w.office.entity("cup").label in w.entities.visible_bodies()[2]
    w.run(5.0)
    assert [e for e in w.run(30.0) if e.type == RETURNED] == []  # once per hand-over
    again = w.command(Command(PICK_UP, 12, object_id="cup"))
    assert not again[0].refused


def test_return_after_s_zero_never_gives_an_object_back():
    w = world_with(tasks=())
    w.set_robot_pose([2.0, 3.0, 3.14])
    w.command(Command(PICK_UP, 10, object_id="cup"))
    run_until_event(w, {PICKED_UP})
    w.set_robot_pose([3.8, 3.0, 0.0])
    w.command(Command(DELIVER, 11, object_id="cup", person_id="alice", region="east"))
    run_until_event(w, {DELIVERED})
    assert [e for e in w.run(200.0) if e.type == RETURNED] == []
    assert {e.id: e for e in w.ground_truth()}["cup"].delivered


def test_put_down_in_a_region_drives_there_and_leaves_the_object_seen_where_it_lies():
    w = world_with()
    pick_cup(w)
    evs = w.command(Command(PUT_DOWN, 11, object_id="cup", region="east", task_id=3))
    assert [e.type for e in evs] == [STARTED]
    ev = run_until_event(w, {PLACED, FAILED, TIMED_OUT})
    assert ev.type == PLACED and ev.region == "east" and ev.held == () and ev.task_id == 3
    truth = {e.id: e for e in w.ground_truth()}["cup"]
    assert not truth.held and not truth.delivered and truth.region == "east"
    assert np.hypot(truth.x - 4.5, truth.y - 3.0) < 1.0
    assert w.held == [] and w.robot_state().held == ()
    centres, _, labels = w.entities.visible_bodies()
    cup = w.office.entity("cup")
    assert cup.label in labels  # the sensors see it again
    # A later pick-up finds it where it lies.
    w.command(Command(PICK_UP, 12, object_id="cup", region="east"))
    assert run_until_event(w, {PICKED_UP, FAILED, TIMED_OUT}).type == PICKED_UP


def test_put_down_with_no_region_puts_it_down_in_front_of_the_robot_in_its_region():
    w = world_with()
    pick_cup(w)
    w.set_robot_pose([4.3, 3.0, 0.0])
    w.command(Command(PUT_DOWN, 13, object_id="cup"))
    ev = run_until_event(w, {PLACED, FAILED, TIMED_OUT}, max_s=5.0)
    assert ev.type == PLACED and ev.region == "east"
    assert ev.elapsed_s == pytest.approx(w.config.manipulation_time_s, abs=0.011)
    truth = {e.id: e for e in w.ground_truth()}["cup"]
    assert truth.x > 4.3 + w.config.robot_radius_m  # just in front, not under the robot


def test_put_down_of_an_object_not_held_is_refused_and_a_preempted_one_keeps_it_held():
    w = world_with()
    evs = w.command(Command(PUT_DOWN, 14, object_id="cup", region="east"))
    assert evs[0].type == FAILED and evs[0].refused and "not holding 'cup'" in evs[0].reason
    pick_cup(w)
    w.command(Command(PUT_DOWN, 15, object_id="cup", region="east"))
    w.run(0.5)
    evs = w.command(Command(STOP, 16))
    assert evs[0].type == FAILED and evs[0].command_id == 15 and w.held == ["cup"]


def test_put_down_facing_a_wall_puts_the_object_beside_the_robot_where_it_is_seen():
    w = world_with()
    pick_cup(w)
    w.set_robot_pose([5.6, 3.0, 0.0])  # the east wall 0.4 m ahead
    w.command(Command(PUT_DOWN, 17, object_id="cup"))
    assert run_until_event(w, {PLACED, FAILED, TIMED_OUT}, max_s=5.0).type == PLACED
    truth = {e.id: e for e in w.ground_truth()}["cup"]
    assert np.hypot(truth.x - 5.6, truth.y - 3.0) > w.config.robot_radius_m  # not under it
    w.command(Command(PICK_UP, 18, object_id="cup"))
    assert run_until_event(w, {PICKED_UP, FAILED, TIMED_OUT}).type == PICKED_UP
