"""Many clients at once through the real graph: 20 clients (each its own process, context and
node) send 1,000 AddTask requests within a minute to the default graph, valid and invalid mixed,
some twice on purpose and any unanswered one again with the same request id, then cancel one in
five of the tasks they were given; then 400 more within one second. Every request is answered,
the same request id gets the same answer, every invalid request is refused with a reason,
accepted ids are unique, and the journal, /tasks and the clients' records agree; the robot
keeps delivering."""

import json
import math
import subprocess
import sys

import pytest
from graphutil import ROOT

from test_reliability import start

pytestmark = pytest.mark.graph


def _clients(env, out, *args):
    run = subprocess.run([sys.executable, str(ROOT / "tests" / "graph" / "many_clients.py"),
                          str(out), *args], env=env, capture_output=True, text=True,
                         timeout=900)  # fmt: skip
    assert run.returncode == 0, (run.stdout, run.stderr)
    return json.loads(out.read_text())


@pytest.mark.timeout(1200)
def test_twenty_clients_get_every_answer_once_and_the_queue_journal_and_clients_agree(
    run_sh, domain_env, tmp_path
):
    from office_sim import load_scenario, make_world

    scenario = load_scenario(ROOT / "config" / "scenarios" / "default_three_tasks.yaml")
    office = make_world("default", scenario, config_dir=ROOT / "config").office
    known = {e.id for e in office.entities if e.kind == 2}
    g = start(run_sh, domain_env, tmp_path, rtf="5")
    steady = _clients(domain_env, tmp_path / "steady.json", "--within", "60", "--repeat",
                      "0.05", "--tries", "3")  # fmt: skip
    burst = _clients(domain_env, tmp_path / "burst.json", "--requests", "400", "--within", "1",
                     "--seed", "1", "--tries", "3", "--prefix", "b")  # fmt: skip
    records = steady["records"] + burst["records"]
    assert steady["ready"] and burst["ready"]
    assert steady["unanswered"] == [] and burst["unanswered"] == []
    for r in records:  # the same request id, the same answer: sent twice or retried
        assert all(a == r["answers"][0] for a in r["answers"]), r
    adds = [r for r in records if r["kind"] == "add"]
    assert len(adds) == 1400 and sum(r["kind"] == "cancel" for r in records) >= 40
    for r in adds:
        prio = float(r["priority"])
        invalid = r["object"] not in known or not r["person"] or not (math.isfinite(prio)
                                                                      and prio > 0)  # fmt: skip
        answer = r["answers"][0]
        if invalid:
            assert not answer["accepted"] and answer["reason"], r
        else:  # accepted, or refused by the queue's rules (an open task, handed over)
            assert answer["accepted"] or answer["reason"], r
    given = {r["answers"][0]["task_id"]: r for r in adds if r["answers"][0]["accepted"]}
    assert len(given) == sum(r["answers"][0]["accepted"] for r in adds)  # unique ids
    # The robot keeps delivering: a task given to a client is delivered.
    g.until(lambda t: any(row[0] == "delivered" and int(row[1].split()[0]) in given
                          for row in t.values()), timeout_s=400,
            what="a client's task delivered")  # fmt: skip
    listed = g.errand("list").stdout
    g.stop()
    journal = [json.loads(line) for line in (tmp_path / "logs" / "tasks.jsonl").open()]
    journalled = {r["id"]: r.get("request") for r in journal if r["op"] == "add"}
    by_client = {i: r["id"] for i, r in given.items()}
    assert {i: req for i, req in journalled.items() if req} == by_client
    assert len(journalled) == len(given) + 3  # the scenario's three, and the clients'
    for task_id in given:
        assert any(line.split()[:1] == [str(task_id)] for line in listed.splitlines()), listed
    cancels = [r for r in records if r["kind"] == "cancel" and r["answers"][0]["accepted"]]
    cancelled = {r["id"] for r in journal if r["op"] == "cancel"}
    assert {r["task_id"] for r in cancels} <= cancelled
