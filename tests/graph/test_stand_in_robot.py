"""The decision layer against a robot that is not office_sim (docs/robot.md): the stand-in robot
(stand_in_robot.py) serves the command action and publishes /detections; observation_node
(input: detections), the tracker, the task queue and the default policy deliver every task,
and none of their processes imports office_sim."""

import os
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest
import rclpy
from errand_interfaces.action import Command
from errand_interfaces.msg import RobotCommand, RobotEvent, TaskQueue
from errand_interfaces.srv import AddTask
from graphutil import ROOT, alive
from rclpy.action import ActionClient
from rclpy.executors import SingleThreadedExecutor
from rclpy.parameter import Parameter
from stand_in_robot import StandInRobot, read_office

from errand_ros import graph
from errand_ros.nodes.observation_node import ObservationNode

OFFICE = ROOT / "config" / "offices" / "default.yaml"
OBJECTS = ["mug", "stapler", "book"]
TASKS = [("mug", "alice", 8.0), ("stapler", "carol", 3.0), ("book", "bob", 5.0)]
LIB = ROOT / "ros_ws" / "install" / "errand_ros" / "lib" / "errand_ros"
#: What a process that imports office_sim logs (sitecustomize below) before the ImportError.
REFUSED = "stand-in test: refused to import office_sim"
SITECUSTOMIZE = f'''
import sys, traceback

class _NoOfficeSim:
    """The decision layer must not need the simulator: importing it fails, loudly."""

    def find_spec(self, name, path=None, target=None):
        if name == "office_sim" or name.startswith("office_sim."):
            sys.stderr.write("{REFUSED} ({{}})\\n".format(name))
            traceback.print_stack(file=sys.stderr)
            sys.stderr.flush()
            raise ImportError("office_sim is not available to the decision layer", name=name)
        return None

sys.meta_path.insert(0, _NoOfficeSim())
'''


class Spinner:
    """One executor over the in-process nodes of a test, on its own context."""

    def __init__(self, domain_id: int):
        self.context = rclpy.Context()
        rclpy.init(context=self.context, domain_id=domain_id)
        self.executor = SingleThreadedExecutor(context=self.context)
        self.nodes = []

    def add(self, node):
        self.nodes.append(node)
        self.executor.add_node(node)
        return node

    def until(self, condition, timeout_s=60.0):
        deadline = time.monotonic() + timeout_s
        while time.monotonic() < deadline and not condition():
            self.executor.spin_once(timeout_sec=0.01)
        return condition()

    def wait(self, future, timeout_s=60.0):
        assert self.until(future.done, timeout_s), "no answer"
        return future.result()

    def close(self):
        for n in self.nodes:
            self.executor.remove_node(n)
            for w in list(n.waitables):
                w.destroy()
            n.destroy_node()
        self.executor.shutdown()
        rclpy.try_shutdown(context=self.context)


@pytest.fixture
def spinner(domain_env, monkeypatch):
    monkeypatch.setenv("ROS_AUTOMATIC_DISCOVERY_RANGE", "LOCALHOST")
    s = Spinner(int(domain_env["ROS_DOMAIN_ID"]))
    yield s
    s.close()


class Client:
    """The test's own client of /robot/command, and a listener of /robot/events and
    /observations."""

    def __init__(self, spinner):
        self.s = spinner
        self.node = spinner.add(rclpy.create_node("stand_in_client", context=spinner.context))
        self.action = ActionClient(self.node, Command, graph.COMMAND_ACTION)
        self.events, self.feedback, self.observations = [], [], []
        graph.subscribe(self.node, "/robot/events", self.events.append)
        graph.subscribe(self.node, "/observations", self.observations.append)

    def send(self, cid, ctype, region="", obj="", person="", duration_s=0.0):
        cmd = RobotCommand(command_id=cid, type=ctype, region=region, object_id=obj,
                           person_id=person, duration_s=duration_s)  # fmt: skip
        future = self.action.send_goal_async(
            Command.Goal(command=cmd), feedback_callback=lambda f: self.feedback.append(f)
        )
        handle = self.s.wait(future)
        assert handle.accepted
        return handle

    def result(self, handle, timeout_s=60.0):
        res = self.s.wait(handle.get_result_async(), timeout_s)
        return res.status, res.result.event

    def of(self, cid):
        return [(e.type, e.reason) for e in self.events if e.command_id == cid]


def test_the_stand_in_serves_the_command_action_as_the_simulator_does(spinner):
    world = read_office(str(OFFICE), OBJECTS)
    robot = spinner.add(StandInRobot(world, rtf=20.0, context=spinner.context))
    obs = spinner.add(
        ObservationNode(
            context=spinner.context,
            parameter_overrides=[
                Parameter("input", value="detections"),
                Parameter("use_sim_time", value=True),
            ],
        )
    )
    c = Client(spinner)
    assert c.action.wait_for_server(timeout_sec=30.0) or spinner.until(c.action.server_is_ready)
    succeeded, aborted, canceled = 4, 6, 5  # action_msgs/GoalStatus

    # A pick-up in the object's region: STARTED, feedback, PICKED_UP, SUCCEEDED; held.
    h = c.send(1, RobotCommand.PICK_UP, "kitchen_counter", "mug")
    status, ev = c.result(h)
    assert (status, ev.type, list(ev.held)) == (succeeded, RobotEvent.PICKED_UP, ["mug"])
    assert c.of(1) == [(RobotEvent.STARTED, ""), (RobotEvent.PICKED_UP, "")]
    assert any(f.feedback.command_id == 1 and f.feedback.distance_left_m > 0 for f in c.feedback)
    assert spinner.until(lambda: list(robot.world.state().held) == ["mug"])

    # A refused command ends at once (ABORTED, refused) and leaves the robot as it was.
    status, ev = c.result(c.send(2, RobotCommand.DELIVER, "lab_desk", "book", "alice"))
    assert (status, ev.refused, ev.reason) == (aborted, True, "not holding 'book'")

    # A new goal preempts the running one: FAILED "preempted by command 4", ABORTED. Sim time
    # stands meanwhile, so that neither drive can end before the goal that ends it (on a loaded
    # machine a few wall seconds between two goals are a whole drive at rtf 20).
    robot.paused = True
    h3 = c.send(3, RobotCommand.MOVE_TO, "meeting_table", duration_s=300.0)
    assert spinner.until(lambda: (RobotEvent.STARTED, "") in c.of(3))
    h4 = c.send(4, RobotCommand.MOVE_TO, "lab_desk", duration_s=300.0)
    status, ev = c.result(h3)
    assert (status, ev.type, ev.reason) == (aborted, RobotEvent.FAILED, "preempted by command 4")

    # A cancel stops it: FAILED "cancelled by its sender", CANCELED.
    spinner.wait(h4.cancel_goal_async())
    status, ev = c.result(h4)
    assert (status, ev.type, ev.reason) == (canceled, RobotEvent.FAILED, "cancelled by its sender")
    state = robot.world.state()
    assert (state.running_id, state.last_command_id, list(state.held)) == (0, 4, ["mug"])
    robot.paused = False

    # A delivery to the person in her region: DELIVERED, a hand-over, nothing held.
    status, ev = c.result(c.send(5, RobotCommand.DELIVER, "lab_desk", "mug", "alice"))
    assert (status, ev.type, list(ev.held)) == (succeeded, RobotEvent.DELIVERED, [])
    assert [(h.object_id, h.person_id) for h in robot.world.state().handovers] == [
        ("mug", "alice")
    ]

    # The observation node made /observations of the detections, in the map frame.
    assert spinner.until(lambda: any(o.detections for o in c.observations), 30.0)
    truth = {k: v for k, v in robot.world.pos.items()}
    seen = [(d, o) for o in c.observations for d in o.detections]
    assert {d.entity_id for d, _ in seen} <= set(truth) and "chair" not in {
        d.entity_id for d, _ in seen
    }
    for d, o in seen:
        if d.entity_id not in ("mug",):  # the mug moved with the robot
            assert np.hypot(d.x - truth[d.entity_id][0], d.y - truth[d.entity_id][1]) < 0.3
        assert o.header.frame_id == "map" and len(o.visible_ranges) == 64
    assert obs.detections_dropped["unknown"] >= 1  # the clutter


def sitecustomize_dir(tmp_path: Path) -> Path:
    d = tmp_path / "no_office_sim"
    d.mkdir()
    (d / "sitecustomize.py").write_text(SITECUSTOMIZE)
    return d


@pytest.mark.graph
@pytest.mark.timeout(900)
def test_the_decision_layer_delivers_every_task_with_a_stand_in_robot(domain_env, tmp_path):
    env = dict(domain_env)
    env["PYTHONPATH"] = os.pathsep.join(
        [str(sitecustomize_dir(tmp_path)), *filter(None, [env.get("PYTHONPATH")])]
    )
    logs = tmp_path / "logs"
    logs.mkdir()
    params = lambda node: ["--params-file", str(ROOT / "config" / "params" / f"{node}.yaml")]  # noqa: E731
    commands = {
        "robot": [sys.executable, str(Path(__file__).with_name("stand_in_robot.py")),
                  "--office", str(OFFICE), "--objects", ",".join(OBJECTS), "--rtf", "4"],
        "observation": [str(LIB / "observation_node"), "--ros-args", *params("observation"),
                        "-p", "input:=detections"],
        "tracker": [str(LIB / "tracker_node"), "--ros-args", *params("tracker")],
        "task_queue": [str(LIB / "task_queue_node"), "--ros-args", *params("task_queue"),
                       "-p", f"journal:={tmp_path / 'tasks.jsonl'}"],
        "policy": [str(LIB / "policy_node"), "--ros-args", *params("policy"),
                   "-p", f"weights:={ROOT / 'config' / 'policy' / 'learned.yaml'}"],
    }  # fmt: skip
    procs, files = {}, {}
    try:
        for name, cmd in commands.items():
            files[name] = open(logs / f"{name}.log", "w")
            procs[name] = subprocess.Popen(
                cmd, cwd=ROOT, env=env, stdout=files[name], stderr=subprocess.STDOUT
            )
        s = Spinner(int(domain_env["ROS_DOMAIN_ID"]))
        try:
            delivered = _add_tasks_and_wait(s, procs, logs)
        finally:
            s.close()
        for name, p in procs.items():
            assert alive(p.pid), f"{name} died:\n{(logs / f'{name}.log').read_text()[-3000:]}"
    finally:
        for p in procs.values():
            if p.poll() is None:
                p.send_signal(2)
        for name, p in procs.items():
            try:
                p.wait(timeout=20)
            except subprocess.TimeoutExpired:
                p.kill()
                p.wait()
            files[name].close()
    texts = {name: (logs / f"{name}.log").read_text() for name in commands}
    for name, text in texts.items():
        assert REFUSED not in text, f"{name} imported office_sim:\n{text[-3000:]}"
    assert delivered == {t[0] for t in TASKS}, texts
    # The tracker took observations made of detections, and the policy decided on them.
    assert "input /detections" in texts["observation"], texts["observation"][-2000:]
    assert "decision at" in texts["policy"], texts["policy"][-2000:]


def _add_tasks_and_wait(s, procs, logs, timeout_s=600.0):
    """Add the tasks once the queue serves /tasks/add; the objects delivered once every task is
    DELIVERED (from /tasks). Fails at once when a process dies."""
    node = s.add(rclpy.create_node("stand_in_test", context=s.context))
    queues = []
    graph.subscribe(node, "/tasks", queues.append)
    add = node.create_client(AddTask, "/tasks/add")

    def dead():
        return [n for n, p in procs.items() if p.poll() is not None]

    def up():
        return add.service_is_ready() or bool(dead())

    assert s.until(up, 180.0) and not dead(), _tail(logs, dead() or procs)
    for obj, person, priority in TASKS:
        future = add.call_async(
            AddTask.Request(object_id=obj, person_id=person, priority=priority)
        )
        while True:  # the queue answers "no /office yet" until the robot's office reaches it
            answer = s.wait(future, 60.0)
            if answer.accepted or "no /office" not in answer.reason:
                break
            s.until(lambda: False, 1.0)
            future = add.call_async(
                AddTask.Request(object_id=obj, person_id=person, priority=priority)
            )
        assert answer.accepted, answer.reason + "\n" + _tail(logs, ["task_queue"])

    def done():
        if dead():
            return True
        if not queues:
            return False
        last: TaskQueue = queues[-1]
        return len(last.tasks) == len(TASKS) and all(
            t.status == t.STATUS_DELIVERED for t in last.tasks
        )

    assert s.until(done, timeout_s) and not dead(), _tail(logs, dead() or procs)
    return {t.object_id for t in queues[-1].tasks if t.status == t.STATUS_DELIVERED}


def _tail(logs, names) -> str:
    return "\n".join(f"--- {n}:\n{(logs / f'{n}.log').read_text()[-2500:]}" for n in names)
