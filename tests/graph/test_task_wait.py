"""``./errand task add ... --wait`` through the real graph: the client follows its task over the
Deliver action, the task queue is killed (SIGKILL) while it waits, run.sh respawns the queue,
and the client re-attaches by itself and learns that its task was delivered."""

import re
import subprocess
import time

import pytest
from graphutil import ROOT

pytestmark = pytest.mark.graph


@pytest.mark.timeout(600)
def test_a_waiting_client_learns_its_tasks_end_across_a_killed_queue(run_sh, domain_env, tmp_path):
    run = run_sh("--rtf", "10", "--run-dir", str(tmp_path / "logs"))
    run.wait_for(r"started task_queue")
    out = tmp_path / "wait.out"
    with open(out, "w") as f:
        cli = subprocess.Popen([str(ROOT / "errand"), "task", "add", "laptop", "dave",
                                "--priority", "4", "--wait"], env=domain_env, stdout=f,
                               stderr=subprocess.STDOUT)  # fmt: skip
    try:
        deadline = time.monotonic() + 120.0  # a hang guard, not a speed check
        while "waiting for it to end" not in out.read_text():
            assert cli.poll() is None and time.monotonic() < deadline, out.read_text()
            time.sleep(0.2)
        task_id = int(re.search(r"task (\d+): laptop -> dave", out.read_text())[1])
        old = run.pids()["task_queue"]
        subprocess.run(["kill", "-KILL", str(old)], check=True)
        run.wait_for(r"node 'task_queue' died with status -?\d+; respawning it")
        run.wait_for(rf"started task_queue \(pid (?!{old}\))", timeout_s=120)
        rc = cli.wait(timeout=450)
    finally:
        if cli.poll() is None:
            cli.kill()
            cli.wait()
    text = out.read_text()
    assert rc == 0, f"{text}\n{run.output()[-3000:]}"
    assert f"the task queue restarted; following task {task_id} again" in text
    assert re.search(rf"task {task_id}: delivered at sim [0-9.]+ s$", text, re.M), text
    assert f"task {task_id}: pending" in text  # the feedback's status, before the kill
    queue_log = (tmp_path / "logs" / "task_queue.log").read_text()
    before, after = queue_log.split("run.sh: respawn 1")
    assert f"Deliver goal: following task {task_id}" in before  # added through the action
    assert f"Deliver goal of task {task_id} ends: delivered" in after  # the re-attached goal
    assert "tasks replayed from the journal" in after


def test_wait_reports_a_refusal_and_a_cancel_by_another_client(domain_env, tmp_path):
    """A task queue process of its own (no sim): a refused --wait exits 1 with the reason; a
    task cancelled through `errand task cancel` while a client waits ends that client with 1."""
    import os
    import signal

    import rclpy

    from errand_ros import graph
    from errand_ros.convert import office_msgs
    from errand_ros.convert.stamps_frames import to_time
    from office_sim import make_world

    lib = ROOT / "ros_ws" / "install" / "errand_ros" / "lib" / "errand_ros"
    ctx = rclpy.Context()
    rclpy.init(context=ctx, domain_id=int(domain_env["ROS_DOMAIN_ID"]))
    node = rclpy.create_node("office_probe", context=ctx)
    pub = node.create_publisher(graph.TOPICS["/office"].msg_class, "/office", graph.LATCHED)
    pub.publish(office_msgs.office_msg(make_world("default", seed=0), to_time(0.0)))
    with open(tmp_path / "queue.log", "w") as log:
        queue = subprocess.Popen([str(lib / "task_queue_node"), "--ros-args", "-p",
                                  f"journal:={tmp_path / 'tasks.jsonl'}"], env=domain_env,
                                 stdout=log, stderr=subprocess.STDOUT)  # fmt: skip

    def errand(*args):
        pipe = subprocess.PIPE
        return subprocess.Popen([str(ROOT / "errand"), "task", *args], env=domain_env,
                                stdout=pipe, stderr=pipe, text=True)  # fmt: skip

    try:
        out, err = errand("add", "teapot", "alice", "--wait").communicate(timeout=120)
        assert "refused: unknown object 'teapot'" in err, (out, err)
        waiting = errand("add", "mug", "alice", "--wait")
        first = waiting.stdout.readline()  # blocks until the goal's first feedback
        assert "task 1: mug -> alice, priority 1; waiting for it to end" in first
        cancel = subprocess.run([str(ROOT / "errand"), "task", "cancel", "1"], env=domain_env,
                                capture_output=True, text=True, timeout=120)  # fmt: skip
        assert cancel.returncode == 0, cancel
        rest, err = waiting.communicate(timeout=120)
        assert waiting.returncode == 1, (first, rest, err)
        assert "task 1: cancelled at sim" in rest
    finally:
        queue.send_signal(signal.SIGINT)
        try:
            queue.wait(timeout=30)
        except subprocess.TimeoutExpired:
            os.kill(queue.pid, signal.SIGKILL)
        node.destroy_node()
        rclpy.try_shutdown(context=ctx)
