"""``./errand task``: add, cancel, list and watch the task queue of a running graph.

errand task add OBJECT PERSON [--priority P]   AddTask; a refusal prints the reason, exit 1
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
    import rclpy

    client = node.create_client(srv_type, name)
    if not client.wait_for_service(timeout_sec=WAIT_S):
        print(f"errand task: no {name} service after {WAIT_S:g} s (is ./run.sh running?)",
              file=sys.stderr)  # fmt: skip
        return None
    future = client.call_async(request)
    rclpy.spin_until_future_complete(node, future, timeout_sec=WAIT_S)
    if not future.done():
        print(f"errand task: {name} did not answer within {WAIT_S:g} s", file=sys.stderr)
        return None
    return future.result()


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
    from errand_interfaces.srv import AddTask

    req = AddTask.Request(object_id=a.object, person_id=a.person, priority=float(a.priority))
    return _request(
        "add",
        AddTask,
        "/tasks/add",
        req,
        lambda res: f"task {res.task_id}: {a.object} -> {a.person}, priority {a.priority:g}",
    )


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
    p.set_defaults(fn=cmd_add)
    p = task.add_parser("cancel", help="cancel an open task", formatter_class=formatter)
    p.add_argument("id", type=int, help="the task's id (errand task list)")
    p.set_defaults(fn=cmd_cancel)
    p = task.add_parser("list", help="print the queue", formatter_class=formatter)
    p.set_defaults(fn=cmd_list)
    p = task.add_parser("watch", help="print the queue on every change", formatter_class=formatter)
    p.set_defaults(fn=lambda a: cmd_list(a, watch=True))
