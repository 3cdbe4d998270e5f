"""``./errand train birl`` and ``./errand train brs``: the reward trainers on an MDP file.

    ./errand train birl --mdp MDP.yaml --demos DEMOS.yaml
        [--prior uniform|gaussian|laplace|beta|ising] [--sampler policywalk|gridwalk]
        [--alpha A] [--reward-range LO HI] [--step D] [--steps N] [--chains C] [--seed S]
        --out OUT.yaml
    ./errand train brs --mdp MDP.yaml [--prior ising|knowledge] [--states s1,s2,...] ...
        --out OUT.yaml
    ./errand train birl|brs --task delivery [--office NAME] ...   (config/rewards/delivery_*.yaml)

Both print their diagnostics (acceptance rate, R-hat, effective sample size, solves) and what they
wrote: ``ros__parameters`` YAML under one node key (``--node``), with ``states``, ``reward_mean``,
``reward_std``, ``policy`` (the optimal action of the mean reward, per state), ``acceptance_rate``
and ``r_hat``. Bad input (a file, a key and the reason) exits 2 and writes nothing.

``--task NAME`` replaces ``--mdp`` (and BIRL's ``--demos``) with a task of the robot
(``add_parsers(train, tasks)``; :mod:`errand_lab.reward_task` gives ``delivery``).
``--prior knowledge`` (BRS) needs the goal's concept (``--goal``, or the MDP file's ``goal``) and
the file's ``features`` (a feature's concept: ``--concepts f=c,...``, else the file's
``concepts``, else its name with spaces), over the knowledge base ``--kb``.
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
from errand.mdp import MDP, MDPError, load_demos, load_mdp, policy_iteration, value_iteration
from errand.rewards.birl import PRIORS, SAMPLERS, RewardGrid, sample_posterior

from .fanout import FanOut, FanOutError, add_ray_argument


def _write(out: Path, node: str, mdp: MDP, post, extra: dict, point=None) -> None:
    """The output file; ``reward_mean`` is the reward the policy loads: the posterior mean, or
    ``point`` where BRS chose a posterior draw instead (the mean then as ``posterior_mean``)."""
    import yaml

    mean = post.mean if point is None else np.asarray(point, dtype=float)
    _, pi = value_iteration(mdp, mean)
    params = {
        "states": list(mdp.states),
        "reward_mean": [float(x) for x in mean],
        **({"posterior_mean": [float(x) for x in post.mean]} if point is not None else {}),
        "reward_std": [float(x) for x in post.std],
        "policy": [mdp.actions[a] for a in pi],
        "acceptance_rate": float(post.acceptance_rate),
        "r_hat": [float(x) for x in np.nan_to_num(post.r_hat(), nan=1.0)],
        **extra,
    }
    out.parent.mkdir(parents=True, exist_ok=True)
    tmp = out.with_suffix(out.suffix + ".tmp")
    tmp.write_text(yaml.safe_dump({node: {"ros__parameters": params}}, sort_keys=False))
    tmp.replace(out)


def _knowledge_args(a, mdp: MDP) -> dict:
    from errand.rewards.knowledge import knowledge_prior_args

    goal = a.goal or mdp.goal
    if not goal:
        raise ValueError("--prior knowledge needs --goal (the goal's concept) or the file's goal")
    names = sorted({f for fs in mdp.features.values() for f in fs})
    if not names:
        raise MDPError(f"{a.mdp}: features: missing (the knowledge prior reads them)")
    concepts = {f: mdp.concepts.get(f, f.replace("_", " ")) for f in names}
    for pair in filter(None, (a.concepts or "").split(",")):
        f, _, c = pair.partition("=")
        if f not in concepts or not c:
            raise ValueError(f"--concepts: {pair!r} is not FEATURE=CONCEPT for a known feature")
        concepts[f] = c
    args = knowledge_prior_args(mdp, goal, concepts, a.kb, a.threshold, a.kappa, a.J)
    print(f"goal features of {goal!r}: " + (", ".join(
        f"{f} {r:.2f}" for f, r in args["relevant"].items()) or "none"))  # fmt: skip
    return args


def _run(a, demos_of) -> int:
    try:
        if (a.mdp is None) == (a.task is None):
            raise ValueError("give one of --mdp FILE and --task NAME")
        task = a.tasks.get(a.task) if a.task else None
        mdp = task.mdp(a) if task else load_mdp(a.mdp)
        demos = demos_of(mdp, task)
        out = a.out or (task.default_out(a.what) if task else None)
        if not out:
            raise ValueError("--out is required with --mdp")
        grid = RewardGrid(a.reward_range[0], a.reward_range[1], a.step)
        if a.burn_in >= a.steps:
            raise ValueError(f"--burn-in {a.burn_in} must be below --steps {a.steps}")
        if a.chains < 1 or a.alpha <= 0 or a.workers < 1:
            raise ValueError("--chains and --workers must be >= 1 and --alpha > 0")
        if a.prior not in PRIORS:
            raise ValueError(f"unknown prior {a.prior!r}: expected one of {', '.join(PRIORS)}")
        prior_args = {"ising": {"J": a.J, "H": a.H}, "gaussian": {"sigma": a.sigma},
                      "laplace": {"b": a.b},
                      "beta": {"a": a.beta_a, "b": a.beta_b}}.get(a.prior)  # fmt: skip
        if a.prior == "knowledge":
            prior_args = _knowledge_args(a, mdp)
    except (MDPError, ValueError, OSError) as exc:
        print(f"errand train {a.what}: {exc}", file=sys.stderr)
        return 2
    alpha, steps, burn_in = a.alpha, a.steps, a.burn_in
    tries = 1 + (BRS_RETRIES if a.what == "brs" and not a.allow_policy_change else 0)
    report = []
    for attempt in range(tries):
        post = _sample(a, mdp, demos, grid, prior_args, alpha, steps, burn_in)
        if post is None:
            return 2
        ess, rhat = post.ess(), post.r_hat()
        print(f"acceptance rate {post.acceptance_rate:.3f}; R-hat max {np.nanmax(rhat):.3f}; "
              f"ESS min {ess.min():.0f}; {post.solves} MDP solves in {post.steps} steps "
              f"({a.sampler}, alpha {alpha:g})")  # fmt: skip
        if tries == 1:
            break
        point, changed_by_mean, kept_draws = policy_keeping_point(mdp, post, demos)
        report.append({"alpha": alpha, "steps": steps, "mean_changes": changed_by_mean,
                       "draws_keeping_it": list(kept_draws)})  # fmt: skip
        n_ev = len({int(s) for s, _ in demos})
        print(f"BRS: the posterior mean keeps the optimal action in "
              f"{n_ev - len(changed_by_mean)} of {n_ev} evidence states"
              + (f" (changed in {', '.join(changed_by_mean)}); {kept_draws[0]} of "
                 f"{kept_draws[1]} distinct posterior draws keep it in every one"
                 if changed_by_mean else ""))  # fmt: skip
        if not changed_by_mean:
            point = None  # the mean itself
            break
        if point is not None:
            print("BRS: writing the draw that keeps it nearest to the mean (reward_mean; the "
                  "mean itself as posterior_mean)")  # fmt: skip
            break
        if attempt + 1 < tries:  # more confidence in the evidence, and a longer chain to mix it
            alpha, steps, burn_in = alpha * 2, steps * 2, burn_in * 2
            print(f"BRS: sampling again with alpha {alpha:g} and {steps} steps a chain")
    else:
        print(f"errand train brs: after {tries} tries (alpha up to {alpha:g}, {steps} steps a "
              f"chain) neither the posterior mean nor any draw keeps the optimal action; the "
              f"mean changes it in {', '.join(report[-1]['mean_changes'])}; nothing written "
              f"(--allow-policy-change writes the mean anyway)", file=sys.stderr)  # fmt: skip
        return 2
    extra = {"prior": a.prior, "sampler": a.sampler, "alpha": alpha, "steps": steps,
             "chains": a.chains, "seed": a.seed, "demonstrations": int(len(demos))}  # fmt: skip
    if report:
        extra["keeps_optimal_policy"] = True
        extra["reward_point"] = "posterior_mean" if point is None else "nearest_keeping_draw"
        extra["tries"] = report
    elif a.what == "brs":
        changed = changed_states(mdp, post.mean, demos)
        extra["keeps_optimal_policy"] = not changed
        if changed:
            print(f"BRS: the mean reward changes the optimal action in {', '.join(changed)} "
                  "(written: --allow-policy-change)")  # fmt: skip
    if a.task:
        extra["task"] = a.task
    _write(Path(out), a.node, mdp, post, extra, point if report else None)
    print(f"wrote {out} ({a.node}.ros__parameters: reward_mean over {mdp.n_states} states)")
    return 0


#: Times ``train brs`` samples again (alpha and the chain length doubled each time) while the
#: mean reward changes an evidence state's optimal action.
BRS_RETRIES = 2


def changed_states(mdp: MDP, reward, evidence, q_true=None) -> list[str]:
    """The evidence states (``evidence``: (state, optimal action) rows, the original optimal
    policy) whose optimal action under ``reward`` is not optimal for the MDP's own reward
    (ties count as kept)."""
    Q = _q_true(mdp) if q_true is None else q_true
    pi, _, _ = policy_iteration(mdp, np.asarray(reward, dtype=float))
    out = []
    for s in sorted({int(s) for s, _ in evidence}):
        best = Q[s].max()
        if Q[s, pi[s]] < best - 1e-9 * (1.0 + abs(best)):
            out.append(mdp.states[s])
    return out


def _q_true(mdp: MDP) -> np.ndarray:
    from errand.mdp import q_from_v

    V, _ = value_iteration(mdp, mdp.reward)
    return q_from_v(mdp, mdp.reward, V)


def policy_keeping_point(mdp: MDP, post, evidence):
    """(reward to write or None, evidence states the posterior mean changes, (distinct draws that
    keep every evidence state's optimal action, distinct draws)). The mean when it keeps them
    all; else the keeping draw nearest the mean (L2); None when no draw keeps them. A mean of
    rewards whose draws each keep the policy need not keep it: where the original reward leaves
    two actions nearly tied, the draws' shaping averages into a flip."""
    Q = _q_true(mdp)
    changed = changed_states(mdp, post.mean, evidence, Q)
    draws = np.unique(post.samples.reshape(-1, post.samples.shape[-1]), axis=0)
    if not changed:
        return post.mean, [], (None, len(draws))
    keeping = [d for d in draws if not changed_states(mdp, d, evidence, Q)]
    if not keeping:
        return None, changed, (0, len(draws))
    best = min(keeping, key=lambda d: float(np.sum((d - post.mean) ** 2)))
    return best, changed, (len(keeping), len(draws))


def _sample(a, mdp, demos, grid, prior_args, alpha, steps, burn_in):
    """One posterior (None, the reason printed, if the fan-out cannot run it)."""
    from tqdm import tqdm

    bar = tqdm(total=steps * a.chains, unit="step", disable=None, desc=a.what)
    fan = None
    try:
        if a.workers > 1 or a.ray is not None:  # the chains at once (the same posterior)
            fan = FanOut(min(a.workers, a.chains), ray=a.ray)
        return sample_posterior(mdp, demos, grid, a.prior, a.sampler, alpha, steps, a.chains,
                                burn_in, a.thin, a.seed, prior_args, bar.update,
                                map_chains=fan.imap if fan else None)  # fmt: skip
    except FanOutError as exc:
        print(f"errand train {a.what}: {exc}", file=sys.stderr)
        return None
    finally:
        if fan is not None:
            fan.close()
        bar.close()


def cmd_birl(a) -> int:
    def demos(mdp: MDP, task) -> np.ndarray:
        if task is not None:
            return task.demos(a, mdp)
        if not a.demos:
            raise ValueError("--demos is required with --mdp")
        return load_demos(a.demos, mdp)

    return _run(a, demos)


def cmd_brs(a) -> int:
    def evidence(mdp: MDP, task) -> np.ndarray:
        if mdp.reward is None:
            raise MDPError(f"{a.mdp or a.task}: reward: missing (BRS shapes the MDP's own reward)")
        pi, _, _ = policy_iteration(mdp, mdp.reward)
        names = a.states.split(",") if a.states else list(mdp.states)
        unknown = [s for s in names if s not in mdp.states]
        if unknown:
            raise MDPError(f"--states: unknown state {unknown[0]!r}")
        return np.array([(mdp.states.index(s), pi[mdp.states.index(s)]) for s in names])

    return _run(a, evidence)


def add_parsers(train, tasks: dict | None = None, formatter=None) -> None:
    """``birl`` and ``brs`` under ``./errand train``; ``tasks`` {name: task} for ``--task``."""
    from errand.rewards.knowledge import DEFAULT_KB

    tasks = tasks or {}
    for what, fn, default_prior in (("birl", cmd_birl, "uniform"), ("brs", cmd_brs, "ising")):
        p = train.add_parser(
            what, help=f"{what.upper()} on an MDP file or a task (errand.rewards)",
            description=__doc__.split("\n\n")[0], formatter_class=formatter,
        )  # fmt: skip
        p.add_argument("--mdp", help="an MDP file (docs/rewards.md)")
        p.add_argument("--task", choices=sorted(tasks) or None,
                       help="a task of the robot instead of --mdp")  # fmt: skip
        if what == "birl":
            p.add_argument("--demos", help="demonstrations file (required with --mdp)")
        else:
            p.add_argument("--states", help="evidence on these states only (default: all)")
            p.add_argument("--goal", help="--prior knowledge: the goal's concept")
            p.add_argument("--concepts", help="--prior knowledge: FEATURE=CONCEPT,...")
            p.add_argument("--kb", default=DEFAULT_KB, help="--prior knowledge: knowledge base")
            p.add_argument("--threshold", type=float, default=0.1,
                           help="--prior knowledge: a concept's relevance threshold")  # fmt: skip
            p.add_argument("--kappa", type=float, default=2.0,
                           help="--prior knowledge: the prior's strength")  # fmt: skip
        for task in tasks.values():
            task.add_arguments(p, what)
        p.add_argument("--prior", default=default_prior,
                       help="the prior over rewards: " + ", ".join(PRIORS))  # fmt: skip
        p.add_argument("--sampler", default="policywalk", choices=SAMPLERS,
                       help="the MCMC sampler")  # fmt: skip
        p.add_argument(
            "--alpha",
            type=float,
            default=5.0 if what == "brs" else 1.0,
            help="the likelihood's confidence in the evidence (Boltzmann alpha)",
        )
        p.add_argument("--reward-range", type=float, nargs=2, default=[-1.0, 1.0],
                       metavar=("LO", "HI"), help="the reward grid's bounds")  # fmt: skip
        p.add_argument("--step", type=float, default=0.5, help="the reward grid's spacing")
        p.add_argument("--steps", type=int, default=4000, help="MCMC steps per chain")
        p.add_argument("--burn-in", type=int, default=1000, help="steps dropped from each chain")
        p.add_argument("--thin", type=int, default=1, help="keep every this many steps")
        p.add_argument("--chains", type=int, default=2, help="independent chains (for R-hat)")
        p.add_argument("--seed", type=int, default=0, help="seed of the chains")
        p.add_argument(
            "--workers",
            type=int,
            default=1,
            help="chains run at once (1: one after another, in this process)",
        )
        add_ray_argument(p)
        p.add_argument(
            "--J",
            type=float,
            default=-0.5 if what == "brs" else 0.5,
            help="--prior ising: coupling (negative: anti-ferromagnetic)",
        )
        p.add_argument("--H", type=float, default=0.2 if what == "brs" else 0.0,
                       help="--prior ising: external field")  # fmt: skip
        p.add_argument("--sigma", type=float, default=1.0, help="--prior gaussian: its std")
        p.add_argument("--b", type=float, default=1.0, help="--prior laplace: its scale")
        p.add_argument("--beta-a", type=float, default=0.5, help="--prior beta: a")
        p.add_argument("--beta-b", type=float, default=0.5, help="--prior beta: b")
        p.add_argument("--node", default="reward", help="the node key of the output")
        if what == "brs":
            p.add_argument(
                "--allow-policy-change",
                action="store_true",
                help="write the reward even where its mean changes an evidence state's optimal "
                f"action (else brs samples again, alpha and steps doubled, {BRS_RETRIES} times "
                "at most, then refuses)",
            )
        p.add_argument(
            "--out", help="output (default with --task: the task's config/rewards file)"
        )
        p.set_defaults(fn=fn, tasks=tasks)
