"""Many clients at once against a running graph's task queue: ``--clients`` processes, each its
own rclpy context and node, send ``--requests`` AddTask requests between them within
``--within`` wall seconds (three in four naming a known object and person with a priority in
[1, 10], the rest invalid: an unknown object, an empty person, a priority of 0, -1 or NaN),
cancel half the tasks they are given as soon as they are given them (which frees the object for
another), and each ask once to cancel a task that does not exist. Every request carries a
request id of its client's choosing; a request that has no answer after ``--answer-s`` is sent
again with the same id (up to ``--tries`` times), and ``--repeat`` of the requests are sent
twice on purpose. Writes one JSON record per request (id, kind, what was asked, the answers,
how many tries, seconds to the first answer).

    python tests/graph/many_clients.py OUT.json [--clients 20] [--requests 1000] [--within 60]
"""

from __future__ import annotations

import argparse
import json
import math
import multiprocessing as mp
import random
import threading
import time

OBJECTS = ("mug", "stapler", "book", "laptop", "parcel", "charger", "umbrella", "bottle", "badge",
           "marker")  # fmt: skip
PEOPLE = ("alice", "bob", "carol", "dave")


def requests_of(k: int, n: int, seed: int, prefix: str = "c") -> list[dict]:
    """Client k's n requests (ids ``{prefix}{k}-{i}``): what each asks."""
    rng = random.Random(seed * 1000 + k)
    out = []
    for i in range(n):
        req = {"id": f"{prefix}{k:02d}-{i:04d}", "object": rng.choice(OBJECTS),
               "person": rng.choice(PEOPLE), "priority": float(rng.randint(1, 10))}  # fmt: skip
        if rng.random() < 0.25:
            bad = rng.choice(("object", "person", "priority"))
            if bad == "object":
                req["object"] = rng.choice(("teapot", "", "MUG"))
            elif bad == "person":
                req["person"] = ""
            else:
                req["priority"] = rng.choice((0.0, -1.0, math.nan))
        out.append(req)
    return out


def client(k: int, args, out_q) -> None:
    import rclpy
    import rclpy.qos
    from errand_interfaces.srv import AddTask, CancelTask
    from rclpy.executors import SingleThreadedExecutor

    ctx = rclpy.Context()
    rclpy.init(context=ctx)
    node = rclpy.create_node(f"many_clients_{k:02d}", context=ctx)
    qos = {} if args.default_qos else {"qos_profile": rclpy.qos.QoSProfile(depth=1000)}
    add = node.create_client(AddTask, "/tasks/add", **qos)
    cancel = node.create_client(CancelTask, "/tasks/cancel", **qos)
    ex = SingleThreadedExecutor(context=ctx)
    ex.add_node(node)
    spin = threading.Thread(target=ex.spin, daemon=True)
    spin.start()
    ready = add.wait_for_service(timeout_sec=60.0) and cancel.wait_for_service(timeout_sec=60.0)
    records, lock = [], threading.Lock()
    rng = random.Random(args.seed * 7 + k)
    reqs = requests_of(k, args.requests // args.clients, args.seed, args.prefix)
    start = args.start_at
    while time.time() < start:
        time.sleep(0.01)

    def send(client_, request, rec):
        rec["tries"] += 1
        future = client_.call_async(request)

        def done(f, rec=rec):
            res = f.result()
            with lock:
                if rec["first_s"] is None:
                    rec["first_s"] = time.monotonic() - rec["t0"]
                answer = {"accepted": bool(res.accepted), "reason": res.reason}
                if hasattr(res, "task_id"):
                    answer["task_id"] = int(res.task_id)
                rec["answers"].append(answer)

        future.add_done_callback(done)

    def retry_until_answered(client_, request, rec):
        deadline = time.monotonic() + args.answer_s
        while True:
            with lock:
                if rec["answers"]:
                    return
            if time.monotonic() > deadline:
                if rec["tries"] >= args.tries:
                    return
                send(client_, request, rec)
                deadline = time.monotonic() + args.answer_s
            time.sleep(0.05)

    def cancel_one(task_id: int, rid: str) -> None:
        request = CancelTask.Request(task_id=task_id)
        if hasattr(request, "request_id"):
            request.request_id = rid
        rec = {"id": rid, "kind": "cancel", "task_id": task_id, "client": k, "tries": 0,
               "answers": [], "first_s": None, "t0": time.monotonic()}  # fmt: skip
        with lock:
            records.append(rec)
        send(cancel, request, rec)
        retry_until_answered(cancel, request, rec)

    def follow(request, rec, cancel_it: bool) -> None:
        retry_until_answered(add, request, rec)
        with lock:
            given = rec["answers"] and rec["answers"][0]["accepted"]
        if given and cancel_it:
            cancel_one(rec["answers"][0]["task_id"], f"{rec['id']}-cancel")

    waiters = []
    for i, r in enumerate(reqs):
        at = start + args.within * (i + rng.random()) / len(reqs)
        while time.time() < at:
            time.sleep(0.005)
        request = AddTask.Request(object_id=r["object"], person_id=r["person"],
                                  priority=r["priority"])  # fmt: skip
        if hasattr(request, "request_id"):
            request.request_id = r["id"]
        rec = {**r, "kind": "add", "client": k, "tries": 0, "answers": [], "first_s": None,
               "t0": time.monotonic()}  # fmt: skip
        with lock:
            records.append(rec)
        send(add, request, rec)
        if rng.random() < args.repeat:  # sent twice on purpose: the same id, the same answer
            send(add, request, rec)
        w = threading.Thread(target=follow, args=(request, rec, rng.random() < 0.5), daemon=True)
        w.start()
        waiters.append(w)
    cancel_one(900_000 + k, f"{args.prefix}{k:02d}-nonexistent")  # refused: no such task
    for w in waiters:
        w.join()
    for rec in records:
        rec.pop("t0", None)
        if isinstance(rec.get("priority"), float) and math.isnan(rec["priority"]):
            rec["priority"] = "nan"
    out_q.put({"client": k, "ready": bool(ready), "records": records})
    ex.shutdown()
    spin.join(timeout=10)
    node.destroy_node()
    rclpy.try_shutdown(context=ctx)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("out")
    ap.add_argument("--clients", type=int, default=20)
    ap.add_argument("--requests", type=int, default=1000)
    ap.add_argument("--within", type=float, default=60.0, help="wall seconds for the adds")
    ap.add_argument("--answer-s", type=float, default=20.0, help="wall seconds to an answer")
    ap.add_argument("--tries", type=int, default=1, help="sends of a request with no answer")
    ap.add_argument("--repeat", type=float, default=0.0, help="share of requests sent twice")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--prefix", default="c", help="of the request ids (one per run)")
    ap.add_argument(
        "--default-qos",
        action="store_true",
        help="rclpy's default service QoS (depth 10), not graph.SERVICE's depth",
    )
    ap.add_argument("--threads", action="store_true", help="clients as threads, not processes")
    args = ap.parse_args(argv)
    args.start_at = time.time() + 5.0 + 0.25 * args.clients  # every client up and discovered
    if args.threads:  # every client a thread of this process (each its own context and node)
        import queue

        q = queue.Queue()
        procs = [threading.Thread(target=client, args=(k, args, q)) for k in range(args.clients)]
    else:
        q = mp.get_context("spawn").Queue()
        procs = [mp.get_context("spawn").Process(target=client, args=(k, args, q))
                 for k in range(args.clients)]  # fmt: skip
    for p in procs:
        p.start()
    results = [q.get(timeout=args.within + 600) for _ in procs]
    for p in procs:
        p.join(timeout=60)
    records = sorted((r for res in results for r in res["records"]), key=lambda r: r["id"])
    lost = [r["id"] for r in records if not r["answers"]]
    with open(args.out, "w") as f:
        ready = all(r["ready"] for r in results)
        json.dump({"clients": args.clients, "ready": ready, "requests": len(records),
                   "unanswered": lost, "records": records}, f)  # fmt: skip
    print(json.dumps({"requests": len(records), "unanswered": len(lost),
                      "retried": sum(r["tries"] > 1 for r in records)}))  # fmt: skip
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
