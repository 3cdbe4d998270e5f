"""Every accepted task ends, through the real graph: a task for an object already delivered is
refused with the reason until its person gives it back (then it is delivered again), a policy
killed while the robot carries an object is respawned and takes over, each of observation,
tracker, queue and policy killed mid-delivery is respawned and every task delivered, a task
cancelled while its object is carried (at three moments) is not handed over and its object is
put back and served again, a task queue killed at several moments of a delivery (one while the
robot delivers) loses no outcome, and a task whose object the robot cannot reach fails by the
failure budget."""

import json
import re
import signal
import subprocess
import time
from pathlib import Path

import pytest
import rclpy
from graphutil import ROOT, alive

pytestmark = pytest.mark.graph

DATA = Path(__file__).with_name("data")
DEFAULT_TASKS = ("mug", "stapler", "book")


class Graph:
    """The command line against one running graph: the task list, as a user reads it."""

    def __init__(self, run, env):
        self.run, self.env = run, env

    def errand(self, *args):
        return subprocess.run([str(ROOT / "errand"), "task", *args], env=self.env,
                              capture_output=True, text=True, timeout=120)  # fmt: skip

    def tasks(self) -> dict:
        """{object: (status, reason)} from ./errand task list."""
        out = self.errand("list")
        rows = {}
        for line in out.stdout.splitlines()[1:]:
            cells = line.split(None, 7)
            if len(cells) >= 5:
                status = " ".join(cells[4:6]) if cells[4] == "picked" else cells[4]
                rows[cells[1]] = (status, line)
        return rows

    def until(self, condition, timeout_s=200.0, what=""):
        """Poll the task list until ``condition(tasks)``; the last list."""
        deadline = time.monotonic() + timeout_s
        tasks = self.tasks()
        while not condition(tasks):
            if time.monotonic() > deadline or self.run.proc.poll() is not None:
                raise AssertionError(f"{what}: {tasks}\n{self.run.output()[-3000:]}")
            time.sleep(1.0)
            tasks = self.tasks()
        return tasks

    def all_delivered(self, objects=DEFAULT_TASKS):
        return self.until(lambda t: all(t.get(o, ("",))[0] == "delivered" for o in objects),
                          what="every task delivered")  # fmt: skip

    def kill(self, name, sig="KILL") -> int:
        pid = self.run.pids()[name]
        subprocess.run(["kill", f"-{sig}", str(pid)], check=True)
        return pid

    def respawned(self, name, old_pid):
        self.run.wait_for(rf"started {name} \(pid (?!{old_pid}\))", timeout_s=120)

    def stop(self):
        self.run.proc.send_signal(signal.SIGINT)
        assert self.run.proc.wait(timeout=60) == 0, self.run.output()[-3000:]


def start(run_sh, domain_env, tmp_path, *args, rtf: str = "10") -> Graph:
    run = run_sh("--rtf", rtf, "--run-dir", str(tmp_path / "logs"), *args)
    run.wait_for(r"started task_queue")
    g = Graph(run, domain_env)
    g.until(lambda t: len(t) > 0, what="the queue's tasks")
    return g


class RobotState:
    """The latched /robot/state, read by an outside rclpy node of the test's domain, spun in a
    thread of its own so that no state goes by unseen while the test waits on other things."""

    def __init__(self, env):
        import threading

        from rclpy.executors import SingleThreadedExecutor

        from errand_ros import graph

        self.ctx = rclpy.Context()
        rclpy.init(context=self.ctx, domain_id=int(env["ROS_DOMAIN_ID"]))
        self.node = rclpy.create_node("state_probe", context=self.ctx)
        self.last = None
        self.seen = threading.Condition()
        graph.subscribe(self.node, "/robot/state", self._on_state, depth=0)  # keep all
        self.ex = SingleThreadedExecutor(context=self.ctx)
        self.ex.add_node(self.node)
        self.thread = threading.Thread(target=self.ex.spin, daemon=True)
        self.thread.start()

    def _on_state(self, msg):
        with self.seen:
            self.last = msg
            self.seen.notify_all()

    def until(self, condition, timeout_s=120.0):
        """The first state (the latest at each arrival) that meets ``condition``."""
        with self.seen:
            met = self.seen.wait_for(lambda: self.last is not None and condition(self.last),
                                     timeout=timeout_s)  # fmt: skip
            if not met:
                raise AssertionError(f"/robot/state never met the condition: {self.last}")
            return self.last

    def close(self):
        self.ex.shutdown()
        self.thread.join(timeout=10)
        self.node.destroy_node()
        rclpy.try_shutdown(context=self.ctx)


def test_a_task_for_an_object_already_delivered_is_refused_until_its_person_gives_it_back(
    run_sh, domain_env, tmp_path
):
    g = start(run_sh, domain_env, tmp_path, "--return-after", "60")
    g.until(lambda t: t["stapler"][0] == "delivered", what="the stapler delivered")
    again = g.errand("add", "stapler", "carol", "--priority", "5")
    assert again.returncode == 1, again
    assert "'stapler' was handed to 'carol' at sim" in again.stderr
    assert "cannot take an object back" in again.stderr
    g.all_delivered()
    assert set(g.tasks()) == set(DEFAULT_TASKS)  # nothing accepted that no one would serve
    queue_log = tmp_path / "logs" / "task_queue.log"
    deadline = time.monotonic() + 200.0
    while "'stapler' is back in the office" not in queue_log.read_text():
        assert time.monotonic() < deadline and g.run.proc.poll() is None, g.run.output()[-3000:]
        time.sleep(0.5)
    # Back where staplers are kept, found again by the robot and handed over once more.
    added = g.errand("add", "stapler", "alice", "--priority", "5")
    assert added.returncode == 0, added.stdout + added.stderr
    g.until(lambda t: t["stapler"][0] == "delivered" and "alice" in t["stapler"][1],
            timeout_s=400.0, what="the stapler delivered again")  # fmt: skip
    g.stop()


def test_a_policy_killed_while_the_robot_carries_is_respawned_and_every_task_delivered(
    run_sh, domain_env, tmp_path
):
    g = start(run_sh, domain_env, tmp_path)
    probe = RobotState(domain_env)
    try:
        # Killed while the robot carries an object (a pick-up ends and its decision is due).
        probe.until(lambda m: len(m.held) >= 1)
        old = g.kill("policy")
    finally:
        probe.close()
    g.run.wait_for(r"node 'policy' died with status -?\d+; respawning it")
    g.respawned("policy", old)
    g.all_delivered()
    log = (tmp_path / "logs" / "policy.log").read_text()
    before, after = log.split("run.sh: respawn 1")
    ids = [[int(x) for x in re.findall(r"decision at [0-9.]+ s[^:]*: #(\d+)", part)]
           for part in (before, after)]  # fmt: skip
    # The new node numbers its commands after the robot's last one (it may have come up after
    # the robot finished the carry, on a loaded machine: then there is nothing to take over).
    assert ids[0] and ids[1] and ids[1][0] > max(ids[0]), ids
    sim = (tmp_path / "logs" / "sim.log").read_text()
    refusals = ("hands full", "already holding", "already delivered", "not holding")
    assert not [r for r in refusals if r in log or r in sim]
    assert alive(g.run.pids()["sim"])
    g.stop()


@pytest.mark.timeout(900)
def test_each_node_but_the_simulator_killed_mid_delivery_is_respawned_and_every_task_delivered(
    run_sh, domain_env, tmp_path
):
    g = start(run_sh, domain_env, tmp_path, rtf="2")
    probe = RobotState(domain_env)

    def kill(name):
        old = g.kill(name)
        g.run.wait_for(rf"node '{name}' died with status -?\d+; respawning it")
        g.respawned(name, old)

    try:
        # The first object in the robot's hands: the tracker and the observation node go.
        probe.until(lambda m: len(m.held) >= 1)
        kill("tracker")
        kill("observation")
        # Its hand-over: the queue goes, then the policy, with tasks still to serve.
        probe.until(lambda m: len(m.handovers) >= 1)
        kill("task_queue")
        assert len(probe.last.handovers) < len(DEFAULT_TASKS), "nothing left to serve"
        kill("policy")
    finally:
        probe.close()
    g.all_delivered()
    logs = {n: (tmp_path / "logs" / f"{n}.log").read_text() for n in
            ("sim", "observation", "tracker", "task_queue", "policy")}  # fmt: skip
    # The respawned tracker took what the robot holds or handed over from its report.
    assert "from the robot's report:" in logs["tracker"].split("run.sh: respawn 1")[1]
    refusals = ("hands full", "already holding", "already delivered", "not holding")
    assert not [r for r in refusals for text in logs.values() if r in text]
    assert alive(g.run.pids()["sim"])
    g.stop()


@pytest.mark.parametrize("moment", ["pending", "delivered_while_down", "just_delivered"])
def test_a_queue_killed_at_any_moment_of_a_delivery_loses_no_outcome(
    run_sh, domain_env, tmp_path, moment
):
    g = start(run_sh, domain_env, tmp_path)
    probe = RobotState(domain_env)
    try:
        if moment == "delivered_while_down":
            # The queue stops hearing anything once the robot holds an object; the robot delivers
            # it while the queue is stopped; then the queue is killed and respawned.
            held = probe.until(lambda m: len(m.held) >= 1).held[0]
            g.kill("task_queue", "STOP")
            state = probe.until(lambda m: any(h.object_id == held for h in m.handovers))
            handed = next(h for h in state.handovers if h.object_id == held)
        elif moment == "just_delivered":
            probe.until(lambda m: len(m.handovers) >= 1)
        old = g.kill("task_queue")
        g.run.wait_for(r"node 'task_queue' died with status -?\d+; respawning it")
        g.respawned("task_queue", old)
        tasks = g.all_delivered()
        if moment == "delivered_while_down":
            finished = float(tasks[held][1].split()[6])  # the list's "finished" column
            # The column shows 0.1 s: at most half of that off, and a stamp of 26.75 s shows as
            # 26.8, 0.05 off plus the float's last bit (seen in CI).
            assert finished == pytest.approx(handed.stamp.sec + handed.stamp.nanosec * 1e-9,
                                             abs=0.05 + 1e-9)  # fmt: skip
    finally:
        if probe is not None:
            probe.close()
    g.stop()


def test_a_task_whose_object_cannot_be_reached_fails_by_the_failure_budget(
    run_sh, domain_env, tmp_path
):
    """The key lies in a room with no door: the manual policy's pick-ups fail at once ("region
    'safe' is unreachable"); after the budget (8) the task ends FAILED with that reason, and the
    pen's task is delivered."""
    g = start(run_sh, domain_env, tmp_path, "--policy", "manual",
              "--office", str(DATA / "vault_office.yaml"),
              "--scenario", str(DATA / "vault_two_tasks.yaml"))  # fmt: skip
    tasks = g.until(lambda t: t["key"][0] == "failed" and t["pen"][0] == "delivered",
                    what="the key failed and the pen delivered")  # fmt: skip
    assert (
        "gave up after 8 failed commands (the last: region 'safe' is unreachable)"
        in (tasks["key"][1])
    )
    g.stop()


class Canceller:
    """An outside client that cancels the first task the robot picks up, at one moment of its
    carry (``when``): on its PICKED_UP event ("picked_up", before the DELIVER is decided: which
    of the cancel and the decision lands first is the graph's race, and either must end the
    same), on its DELIVER's STARTED event ("deliver_started"), or once that DELIVER has run
    ``CARRIED_S`` sim seconds by its feedback ("carried"). Spun in a thread of its own, as
    ``RobotState`` is, and calling /tasks/cancel from the event's callback."""

    CARRIED_S = 3.0

    def __init__(self, env, when: str):
        import threading

        from errand_interfaces.msg import RobotCommand, RobotEvent
        from errand_interfaces.srv import CancelTask
        from rclpy.executors import SingleThreadedExecutor

        from errand_ros import graph

        self.when, self.C, self.E = when, RobotCommand, RobotEvent
        self.ctx = rclpy.Context()
        rclpy.init(context=self.ctx, domain_id=int(env["ROS_DOMAIN_ID"]))
        self.node = rclpy.create_node("cancel_probe", context=self.ctx)
        self.client = self.node.create_client(CancelTask, "/tasks/cancel")
        self.Request = CancelTask.Request
        self.task = self.object = None  # the task picked up first, and its object
        self.deliver_id, self.answer = 0, None
        self.done = threading.Event()
        graph.subscribe(self.node, "/robot/events", self._on_event, depth=0)
        graph.subscribe(self.node, f"{graph.COMMAND_ACTION}/_action/feedback", self._on_feedback)
        self.ex = SingleThreadedExecutor(context=self.ctx)
        self.ex.add_node(self.node)
        self.thread = threading.Thread(target=self.ex.spin, daemon=True)
        self.thread.start()

    def _on_event(self, msg):
        if self.answer is not None:
            return
        if self.task is None and msg.type == self.E.PICKED_UP and msg.task_id:
            self.task, self.object = msg.task_id, msg.object_id
            if self.when == "picked_up":
                self._cancel()
        elif (self.task and msg.type == self.E.STARTED and msg.task_id == self.task
              and msg.command_type == self.C.DELIVER):  # fmt: skip
            self.deliver_id = msg.command_id
            if self.when == "deliver_started":
                self._cancel()

    def _on_feedback(self, msg):
        fb = msg.feedback
        due = self.when == "carried" and self.answer is None and self.deliver_id
        if due and fb.command_id == self.deliver_id and fb.elapsed_s >= self.CARRIED_S:
            self._cancel()

    def _cancel(self):
        self.answer = self.client.call_async(self.Request(task_id=self.task))
        self.answer.add_done_callback(lambda _: self.done.set())

    def close(self):
        self.ex.shutdown()
        self.thread.join(timeout=10)
        self.node.destroy_node()
        rclpy.try_shutdown(context=self.ctx)


@pytest.mark.timeout(900)
@pytest.mark.parametrize("when", ["picked_up", "deliver_started", "carried"])
def test_a_task_cancelled_while_carried_is_not_handed_over_and_its_object_is_put_back(
    run_sh, domain_env, tmp_path, when
):
    probe = Canceller(domain_env, when)
    try:
        g = start(run_sh, domain_env, tmp_path, rtf="5")
        assert probe.done.wait(timeout=400), f"no cancel sent\n{g.run.output()[-3000:]}"
        answer = probe.answer.result()
        assert answer.accepted, answer.reason
    finally:
        probe.close()
    obj = probe.object
    # The task ends CANCELLED, saying where its object now lies; the others are delivered.
    others = [o for o in DEFAULT_TASKS if o != obj]
    g.until(lambda t: t[obj][0] == "cancelled" and "put down in region" in t[obj][1],
            what=f"the {obj} put down")  # fmt: skip
    g.all_delivered(others)
    policy = (tmp_path / "logs" / "policy.log").read_text()
    if when != "picked_up":  # the DELIVER ran: it is withdrawn at once
        assert f"cancelling command {probe.deliver_id}: no open task calls for it" in policy
    # The object is asked for again: served from where it was put down. (Had it been handed
    # over, the queue would refuse the task: "the robot cannot take an object back".)
    person = {"mug": "alice", "stapler": "carol", "book": "bob"}[obj]
    again = g.errand("add", obj, person, "--priority", "2")
    assert again.returncode == 0, again
    new_id = int(re.search(r"task (\d+)", again.stdout)[1])
    g.until(lambda t: t[obj][0] == "delivered", what=f"the {obj} delivered from its new place")
    g.stop()
    journal = [json.loads(line) for line in (tmp_path / "logs" / "tasks.jsonl").open()]
    ops = [(r["op"], r["id"]) for r in journal if r["id"] in (probe.task, new_id)]
    assert ("delivered", new_id) in ops and ("delivered", probe.task) not in ops, ops
    assert ops.index(("cancel", probe.task)) < ops.index(("placed", probe.task)), ops
    tracker = (tmp_path / "logs" / "tracker.log").read_text()
    assert f"'{obj}' was put down in '" in tracker
