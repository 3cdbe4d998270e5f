"""``./errand task``: add, cancel, list and watch the task queue of a running graph.

errand task add OBJECT PERSON [--priority P]   AddTask; a refusal prints the reason, exit 1
                                               (no answer: asked again with the same request
                                               id, which the queue answers once)
errand task add OBJECT PERSON --wait           the Deliver action: progress until the task ends;
                                               exit 0 delivered, 1 failed, cancelled or refused,
                                               2 no queue, 130 Ctrl-C (a restarted queue is
                                               followed again by the task's id)
errand task cancel ID                          CancelTask; a refusal prints the reason, exit 1
errand task list                               the queue (/tasks, latched) as a table
errand task watch                              the table again on every change (Ctrl-C stops)
"""

from __future__ import annotations

import sys
import time

from errand.tasks import STATUS_NAMES

#: How long a call waits for the graph (a new process is discovered in seconds on a busy machine).
WAIT_S = 30.0
#: --wait: how long it waits for a queue that went away to serve the action again, wall s.
RETURN_S = 120.0
#: How many times add and cancel send a request that has no answer (the same request id each time).
TRIES = 3
#: --wait: how long a re-attaching goal waits for its answer before it is sent again, wall s (a
#: respawned queue's goal service may not have matched this client yet when it is first seen).
RESEND_S = 5.0


def table(msg) -> str:
    """A TaskQueue message as a text table."""
    rows = [("id", "object", "person", "priority", "status", "created", "finished", "reason")]
    for t in msg.tasks:
        created = t.created.sec + t.created.nanosec * 1e-9
        finished = t.finished.sec + t.finished.nanosec * 1e-9
        rows.append(
            (
                str(t.id),
                t.object_id,
                t.person_id,
                f"{t.priority:g}",
                STATUS_NAMES.get(t.status, str(t.status)),
                f"{created:.1f}",
                f"{finished:.1f}" if finished else "-",
                t.reason,
            )
        )
    widths = [max(len(r[i]) for r in rows) for i in range(len(rows[0]))]
    return "\n".join("  ".join(c.ljust(w) for c, w in zip(r, widths)).rstrip() for r in rows)


def _node():
    import rclpy

    rclpy.init()
    return rclpy.create_node(f"errand_task_cli_{int(time.monotonic() * 1e3) % 100000}")


def _call(node, srv_type, name, request):
    """The answer to ``request`` (None when none came): sent up to ``TRIES`` times with one
    request id of its own, which the queue answers once (a retry adds nothing twice)."""
    import uuid

    import rclpy

    from errand_ros import graph

    client = node.create_client(srv_type, name, qos_profile=graph.SERVICE)
    if not client.wait_for_service(timeout_sec=WAIT_S):
        print(f"errand task: no {name} service after {WAIT_S:g} s (is ./run.sh running?)",
              file=sys.stderr)  # fmt: skip
        return None
    request.request_id = f"{node.get_name()}-{uuid.uuid4().hex[:12]}"
    for attempt in range(1, TRIES + 1):
        future = client.call_async(request)
        rclpy.spin_until_future_complete(node, future, timeout_sec=WAIT_S)
        if future.done():
            return future.result()
        again = f"; asking again with request id {request.request_id}" if attempt < TRIES else ""
        print(f"errand task: {name} did not answer within {WAIT_S:g} s{again}", file=sys.stderr)
    return None


def _request(verb: str, srv_type, name: str, request, done) -> int:
    """Call ``name`` with ``request``: 0 and ``done(response)`` printed when accepted, 1 and the
    reason when refused, 2 when the service does not answer."""
    node = _node()
    try:
        res = _call(node, srv_type, name, request)
        if res is None:
            return 2
        if not res.accepted:
            print(f"errand task {verb}: refused: {res.reason}", file=sys.stderr)
            return 1
        print(done(res))
        return 0
    finally:
        _shutdown(node)


def cmd_add(a) -> int:
    if a.wait:
        return _wait(a)
    from errand_interfaces.srv import AddTask

    req = AddTask.Request(object_id=a.object, person_id=a.person, priority=float(a.priority))
    return _request(
        "add",
        AddTask,
        "/tasks/add",
        req,
        lambda res: f"task {res.task_id}: {a.object} -> {a.person}, priority {a.priority:g}",
    )


def _wait(a) -> int:
    from rclpy.executors import ExternalShutdownException

    node = _node()
    follow = Follow(node)
    try:
        return follow.run(a.object, a.person, float(a.priority))
    except (KeyboardInterrupt, ExternalShutdownException):
        if follow.task_id:
            n = follow.task_id
            print(f"errand task add: stopped waiting; task {n} goes on (errand task cancel {n} "
                  "cancels it)", file=sys.stderr)  # fmt: skip
        return 130
    finally:
        _shutdown(node)


class Follow:
    """``errand task add --wait``: one task through the Deliver action, followed to its end.

    A goal's result can be lost with the queue that was to send it (killed, respawned by
    run.sh). The server counts as gone when it is no longer ready, when a result says the goal
    is unknown (STATUS_UNKNOWN: a server that never had it), or when a new action server shows
    up on the graph (its feedback publisher's endpoint gid: the old one's entry lasts until its
    DDS lease runs out, some 20 s, so readiness alone misses a quick respawn). Then, once the
    task's id is known (the first feedback carries it), a goal with that id re-attaches.
    """

    def __init__(self, node):
        from errand_interfaces.action import Deliver
        from rclpy.action import ActionClient

        from errand_ros import graph

        self.node, self.Deliver = node, Deliver
        self.name = graph.DELIVER_ACTION
        self.client = ActionClient(node, Deliver, self.name)
        self.feedback_topic = f"{graph.DELIVER_ACTION}/_action/feedback"
        self.task_id, self.status, self.command_id = 0, None, 0

    def run(self, obj: str, person: str, priority: float) -> int:
        goal = self.Deliver.Goal(object_id=obj, person_id=person, priority=priority)
        if not self.client.wait_for_server(timeout_sec=WAIT_S):
            return _fail(f"no {self.name} action after {WAIT_S:g} s (is ./run.sh running?)")
        while True:
            handle = self._send(goal)
            if handle is None:
                return _fail("the task queue did not answer the goal")
            servers = self._servers()
            result = self._until_end_or_lost(handle.get_result_async(), servers)
            if result is not None:
                return self._end(result)
            if not self.task_id:
                return _fail("the task queue went away before it named the task: see errand "
                             "task list")  # fmt: skip
            print(f"errand task: the task queue restarted; following task {self.task_id} "
                  "again", flush=True)  # fmt: skip
            goal = self.Deliver.Goal(task_id=self.task_id)
            if not self._ready(self.client.server_is_ready, RETURN_S):
                return _fail(f"the task queue did not come back within {RETURN_S:g} s")

    def _send(self, goal):
        """The accepted goal's handle; a re-attaching goal is sent again every RESEND_S."""
        deadline = time.monotonic() + (RETURN_S if goal.task_id else WAIT_S)
        while time.monotonic() < deadline:
            sent = self.client.send_goal_async(goal, feedback_callback=self._on_feedback)
            wait = RESEND_S if goal.task_id else WAIT_S
            if self._ready(sent.done, min(wait, deadline - time.monotonic())):
                return sent.result() if sent.result().accepted else None
        return None

    def _until_end_or_lost(self, result, servers):
        """The result (GetResult's response), or None when the server that has the goal went."""
        import rclpy
        from action_msgs.msg import GoalStatus

        while True:
            rclpy.spin_once(self.node, timeout_sec=0.1)
            if result.done():
                res = result.result()
                return None if res.status == GoalStatus.STATUS_UNKNOWN else res
            now = self._servers()
            if not self.client.server_is_ready() or (servers and now - servers):
                return None
            servers = servers or now

    def _servers(self) -> set:
        infos = self.node.get_publishers_info_by_topic(self.feedback_topic)
        return {tuple(i.endpoint_gid) for i in infos}

    def _ready(self, condition, timeout_s: float) -> bool:
        import rclpy

        deadline = time.monotonic() + timeout_s
        while not condition() and time.monotonic() < deadline:
            rclpy.spin_once(self.node, timeout_sec=0.1)
        return condition()

    def _on_feedback(self, msg) -> None:
        fb, t = msg.feedback, msg.feedback.task
        if not self.task_id:
            self.task_id = t.id
            print(f"task {t.id}: {t.object_id} -> {t.person_id}, priority {t.priority:g}; "
                  "waiting for it to end", flush=True)  # fmt: skip
        if t.status != self.status:
            self.status = t.status
            at = f" at sim {_sec(t.picked_up):.1f} s" if _sec(t.picked_up) else ""
            print(f"task {t.id}: {STATUS_NAMES.get(t.status, t.status)}{at}", flush=True)
        if fb.command_id != self.command_id:
            self.command_id = fb.command_id
            if fb.command:  # the robot's place is known once it has a region
                where = (f" (robot at {fb.robot_x:.1f}, {fb.robot_y:.1f} in {fb.robot_region})"
                         if fb.robot_region else "")  # fmt: skip
                print(f"task {t.id}: command {fb.command_id}: {fb.command}{where}", flush=True)

    def _end(self, response) -> int:
        from errand.tasks import DELIVERED, PENDING

        r = response.result
        if r.status == PENDING:  # refused: a new task, or an id the queue does not know
            print(f"errand task add: refused: {r.reason}", file=sys.stderr)
            return 1
        why = f": {r.reason}" if r.reason else ""
        print(f"task {r.task_id}: {STATUS_NAMES.get(r.status, r.status)} at sim "
              f"{_sec(r.task.finished):.1f} s{why}", flush=True)  # fmt: skip
        return 0 if r.status == DELIVERED else 1


def _sec(stamp) -> float:
    return stamp.sec + stamp.nanosec * 1e-9


def _fail(what: str) -> int:
    print(f"errand task add: {what}", file=sys.stderr)
    return 2


def cmd_cancel(a) -> int:
    from errand_interfaces.srv import CancelTask

    req = CancelTask.Request(task_id=int(a.id))
    return _request("cancel", CancelTask, "/tasks/cancel", req, lambda _: f"task {a.id} cancelled")


def cmd_list(a, watch: bool = False) -> int:
    import rclpy

    from errand_ros import graph

    node = _node()
    got = []
    graph.subscribe(node, "/tasks", got.append, depth=1)  # the newest state only
    try:
        deadline = time.monotonic() + WAIT_S
        while not got and time.monotonic() < deadline:
            rclpy.spin_once(node, timeout_sec=0.1)
        settle = time.monotonic() + 0.5  # the rest of a late joiner's burst, if any
        while got and time.monotonic() < settle:
            rclpy.spin_once(node, timeout_sec=0.05)
        if not got:
            print(f"errand task: no /tasks after {WAIT_S:g} s (is ./run.sh running?)",
                  file=sys.stderr)  # fmt: skip
            return 2
        print(table(got[-1]))
        shown = got[-1].tasks
        while watch:
            rclpy.spin_once(node, timeout_sec=0.1)
            if got[-1].tasks != shown:
                shown = got[-1].tasks
                print(f"\n{table(got[-1])}", flush=True)
        return 0
    except KeyboardInterrupt:
        return 0
    finally:
        _shutdown(node)


def _shutdown(node) -> None:
    import rclpy

    node.destroy_node()
    rclpy.try_shutdown()


def add_parser(sub, formatter) -> None:
    task = sub.add_parser(
        "task", help="add, cancel, list or watch tasks", formatter_class=formatter
    ).add_subparsers(dest="verb", required=True)
    p = task.add_parser("add", help="ask the task queue to deliver OBJECT to PERSON",
                        formatter_class=formatter)  # fmt: skip
    p.add_argument("object", help="the object's id (the office's objects)")
    p.add_argument("person", help="the person's id (the office's people)")
    p.add_argument("--priority", type=float, default=1.0, help="reward on delivery, > 0")
    p.add_argument("--wait", action="store_true",
                   help="follow the task (the Deliver action) until it ends: exit 0 when "
                        "delivered, 1 when it failed, was cancelled or refused")  # fmt: skip
    p.set_defaults(fn=cmd_add)
    p = task.add_parser("cancel", help="cancel an open task", formatter_class=formatter)
    p.add_argument("id", type=int, help="the task's id (errand task list)")
    p.set_defaults(fn=cmd_cancel)
    p = task.add_parser("list", help="print the queue", formatter_class=formatter)
    p.set_defaults(fn=cmd_list)
    p = task.add_parser("watch", help="print the queue on every change", formatter_class=formatter)
    p.set_defaults(fn=lambda a: cmd_list(a, watch=True))
