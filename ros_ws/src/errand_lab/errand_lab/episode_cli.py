"""``./errand episode``: one headless delivery episode, as the benches run it, and its record.

The episode is bench/delivery.py's: a generated scenario of ``--tasks`` tasks from ``--seed``
in ``--office`` (or a scenario file), the tracker's draws from ``default_rng([seed, n])`` and the
policy's from ``default_rng([seed, n, 5])``. ``--out FILE`` writes the record as JSON: every
task's completion time, every decision (time, the chosen action, the candidates' count), every
pick-up or delivery attempt and its outcome. With ``--think free`` a planner's thinking is not
charged to the sim clock, so a ``--pouct-sims`` budget gives the same record on any machine.

    ./errand episode --policy manual --office default --tasks 4 --seed 3 --out ep.json
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

import numpy as np
from errand.policy import ACTION_NAMES
from errand.policy.spec import KINDS

from . import oracle  # noqa: F401 (registers the oracle kinds)


def add_parser(sub, formatter) -> None:
    p = sub.add_parser(
        "episode", help="one headless delivery episode and its record",
        description=__doc__.split("\n\n")[0], formatter_class=formatter,
    )  # fmt: skip
    p.add_argument("--policy", default="manual", choices=sorted(KINDS), help="who decides")
    p.add_argument("--weights", help="sarsa, guided: the weights file (config/policy/*.yaml)")
    p.add_argument("--office", default="default", help="an office name, generated-SEED or file")
    p.add_argument("--scenario", help="a scenario file (default: one generated from --seed)")
    p.add_argument("--tasks", type=int, default=3, help="tasks of the generated scenario")
    p.add_argument("--seed", type=int, default=0, help="the scenario's and the draws' seed")
    p.add_argument("--pouct-sims", type=int, default=-1,
                   help="pouct, guided: simulations a decision (-1: --pouct-time-s)")  # fmt: skip
    p.add_argument("--pouct-time-s", type=float, default=0.5,
                   help="pouct, guided: wall s a decision")  # fmt: skip
    p.add_argument("--pouct-rollout", default="manual", help="pouct: the rollouts' policy")
    p.add_argument(
        "--rollout-samples",
        type=int,
        default=32,
        help="rollout: draws from the belief per candidate (at most, with a time)",
    )
    p.add_argument("--rollout-time-s", type=float, default=0.0,
                   help="rollout: wall s a decision (0: --rollout-samples alone)")  # fmt: skip
    p.add_argument("--guided-top", type=int, default=2,
                   help="guided: the root searches the learned Q's best this many")  # fmt: skip
    p.add_argument(
        "--think-ahead",
        action="store_true",
        help="pouct, rollout, guided: plan the next decision while each command runs",
    )
    p.add_argument("--think", choices=("charged", "free"), default="charged",
                   help="a planner's wall time is charged to the sim clock, or not")  # fmt: skip
    p.add_argument("--particles", type=int, default=300, help="tracker particles per entity")
    p.add_argument("--time-limit-s", type=float, default=3600.0, help="sim s before it stops")
    p.add_argument("--out", help="write the record here as JSON")
    p.set_defaults(fn=cmd_episode)


def record(outcome) -> dict:
    """An episode's record: what it did, decision by decision, in JSON types."""
    r = outcome.result
    return {
        "completion_s": [float(t) if np.isfinite(t) else None for t in r.completion_s.values()],
        "total_s": outcome.total_s,
        "finished": outcome.finished,
        "duration_s": float(r.duration_s),
        "path_m": float(r.path_m),
        "decisions": [
            [float(d.t), d.chosen.label(), len(d.candidates), bool(d.explore)] for d in r.decisions
        ],
        "attempts": [
            [
                ACTION_NAMES[a.type],
                a.entity,
                a.region,
                a.true_region,
                a.in_transit,
                a.outcome,
                a.reason,
            ]
            for a in r.attempts
        ],  # fmt: skip
    }


def cmd_episode(a) -> int:
    from errand.policy.pouct import PouctConfig
    from errand.policy.spec import PolicySpec

    from . import episode as lab

    try:
        ep = lab.make_episode(a.office, a.scenario, seed=a.seed, n_tasks=a.tasks)
        n = len(ep.tasks)
        pouct = PouctConfig(planning_time_s=a.pouct_time_s if a.pouct_sims < 1 else 0.0,
                            num_sims=a.pouct_sims, rollout=a.pouct_rollout)  # fmt: skip
        if a.policy in ("sarsa", "guided") and not a.weights:
            raise ValueError(f"--policy {a.policy} needs --weights FILE")
        from errand.policy.ahead import AheadConfig
        from errand.policy.guided import GuidedConfig
        from errand.policy.rollout import RolloutConfig

        rollout = RolloutConfig(num_samples=a.rollout_samples, planning_time_s=a.rollout_time_s)
        spec = PolicySpec(a.policy, weights=a.weights or "", pouct=pouct, rollout=rollout,
                          guided=GuidedConfig(top=a.guided_top),
                          ahead=AheadConfig(enabled=a.think_ahead))  # fmt: skip
        out = lab.run_spec(ep, spec, rng=np.random.default_rng([a.seed, n]),
                           policy_rng=np.random.default_rng([a.seed, n, 5]),
                           particles=a.particles, time_limit_s=a.time_limit_s,
                           charge_thinking=a.think == "charged")  # fmt: skip
    except (ValueError, OSError) as exc:
        print(f"errand episode: {exc}", file=sys.stderr)
        return 2
    rec = record(out)
    if a.out:
        Path(a.out).write_text(json.dumps(rec, indent=1) + "\n")
    done = sum(t is not None for t in rec["completion_s"])
    print(f"{a.policy} in {ep.office.name}, {n} tasks, seed {a.seed}: {done}/{n} delivered, "
          f"total {rec['total_s']:.2f} s, {len(rec['decisions'])} decisions, "
          f"{len(rec['attempts'])} attempts ({out.wall_s:.1f} s of wall time)")  # fmt: skip
    if a.think_ahead:
        how = [d.contributions.get("ahead") for d in out.result.decisions]
        after = out.result.idle_s[1:]
        print(
            f"thinking ahead: {how.count(1)} of {len(how) - 1} decisions after a command "
            f"planned ahead; the robot idle {1000 * np.percentile(after, 95):.0f} ms at the "
            "95th percentile"
            if after
            else "thinking ahead: no decision after a command"
        )
    return 0
