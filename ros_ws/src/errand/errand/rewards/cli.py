"""``./errand train birl`` and ``./errand train brs``: the reward trainers on an MDP file.

    ./errand train birl --mdp MDP.yaml --demos DEMOS.yaml
        [--prior uniform|gaussian|laplace|beta|ising] [--sampler policywalk|gridwalk]
        [--alpha A] [--reward-range LO HI] [--step D] [--steps N] [--chains C] [--seed S]
        --out OUT.yaml
    ./errand train brs --mdp MDP.yaml [--prior ising] [--states s1,s2,...] ... --out OUT.yaml

Both print their diagnostics (acceptance rate, R-hat, effective sample size, solves) and what they
wrote: ``ros__parameters`` YAML under one node key (``--node``), with ``states``, ``reward_mean``,
``reward_std``, ``policy`` (the optimal action of the mean reward, per state), ``acceptance_rate``
and ``r_hat``. Bad input (a file, a key and the reason) exits 2 and writes nothing.
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np

from .birl import PRIORS, SAMPLERS, RewardGrid, sample_posterior
from .mdp import MDP, MDPError, load_mdp, read_yaml, value_iteration


def load_demos(path: str | Path, mdp: MDP) -> np.ndarray:
    """(n, 2) state and action indices from ``demonstrations: [[s, a], ...]`` or
    ``trajectories: [[[s, a], ...], ...]``; unknown names and an empty set are refused."""
    path = Path(path)
    data = read_yaml(path)
    if not isinstance(data, dict) or not ({"demonstrations", "trajectories"} & set(data)):
        raise MDPError(f"{path}: demonstrations: missing (or trajectories)")
    pairs = []
    if "demonstrations" in data:
        pairs += [("demonstrations", i, p) for i, p in enumerate(data["demonstrations"] or [])]
    for t, traj in enumerate(data.get("trajectories") or []):
        pairs += [(f"trajectories[{t}]", i, p) for i, p in enumerate(traj or [])]
    if not pairs:
        raise MDPError(f"{path}: demonstrations: empty")
    si = {s: i for i, s in enumerate(mdp.states)}
    ai = {a: i for i, a in enumerate(mdp.actions)}
    out = []
    for key, i, p in pairs:
        if not isinstance(p, list) or len(p) != 2:
            raise MDPError(f"{path}: {key}[{i}]: expected [state, action], got {p!r}")
        s, a = str(p[0]), str(p[1])
        if s not in si:
            raise MDPError(f"{path}: {key}[{i}]: unknown state {s!r}")
        if a not in ai:
            raise MDPError(f"{path}: {key}[{i}]: unknown action {a!r}")
        out.append((si[s], ai[a]))
    return np.array(out, dtype=int)


def _write(out: Path, node: str, mdp: MDP, post, extra: dict) -> None:
    import yaml

    mean = post.mean
    _, pi = value_iteration(mdp, mean)
    params = {
        "states": list(mdp.states),
        "reward_mean": [float(x) for x in mean],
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


def _run(a, demos_of) -> int:
    from tqdm import tqdm

    try:
        mdp = load_mdp(a.mdp)
        demos = demos_of(mdp)
        grid = RewardGrid(a.reward_range[0], a.reward_range[1], a.step)
        if a.burn_in >= a.steps:
            raise ValueError(f"--burn-in {a.burn_in} must be below --steps {a.steps}")
        if a.chains < 1 or a.alpha <= 0:
            raise ValueError("--chains must be >= 1 and --alpha > 0")
        if a.prior not in PRIORS:
            raise ValueError(f"unknown prior {a.prior!r}: expected one of {', '.join(PRIORS)}")
        prior_args = {"ising": {"J": a.J, "H": a.H}, "gaussian": {"sigma": a.sigma},
                      "laplace": {"b": a.b},
                      "beta": {"a": a.beta_a, "b": a.beta_b}}.get(a.prior)  # fmt: skip
    except (MDPError, ValueError) as exc:
        print(f"errand train {a.what}: {exc}", file=sys.stderr)
        return 2
    bar = tqdm(total=a.steps * a.chains, unit="step", disable=None, desc=a.what)
    post = sample_posterior(mdp, demos, grid, a.prior, a.sampler, a.alpha, a.steps, a.chains,
                            a.burn_in, a.thin, a.seed, prior_args, bar.update)  # fmt: skip
    bar.close()
    ess, rhat = post.ess(), post.r_hat()
    print(f"acceptance rate {post.acceptance_rate:.3f}; R-hat max {np.nanmax(rhat):.3f}; "
          f"ESS min {ess.min():.0f}; {post.solves} MDP solves in {post.steps} steps "
          f"({a.sampler})")  # fmt: skip
    extra = {"prior": a.prior, "sampler": a.sampler, "alpha": a.alpha, "steps": a.steps,
             "chains": a.chains, "seed": a.seed, "demonstrations": int(len(demos))}  # fmt: skip
    _write(Path(a.out), a.node, mdp, post, extra)
    print(f"wrote {a.out} ({a.node}.ros__parameters: reward_mean over {mdp.n_states} states)")
    return 0


def cmd_birl(a) -> int:
    return _run(a, lambda mdp: load_demos(a.demos, mdp))


def cmd_brs(a) -> int:
    def evidence(mdp: MDP) -> np.ndarray:
        from .mdp import policy_iteration

        if mdp.reward is None:
            raise MDPError(f"{a.mdp}: reward: missing (BRS shapes the MDP's own reward)")
        pi, _, _ = policy_iteration(mdp, mdp.reward)
        names = a.states.split(",") if a.states else list(mdp.states)
        unknown = [s for s in names if s not in mdp.states]
        if unknown:
            raise MDPError(f"--states: unknown state {unknown[0]!r}")
        return np.array([(mdp.states.index(s), pi[mdp.states.index(s)]) for s in names])

    return _run(a, evidence)


def add_parsers(train) -> None:
    """``birl`` and ``brs`` under ``./errand train``."""
    for what, fn, default_prior in (("birl", cmd_birl, "uniform"), ("brs", cmd_brs, "ising")):
        p = train.add_parser(what, help=f"{what.upper()} on an MDP file (errand.rewards)")
        p.add_argument("--mdp", required=True)
        if what == "birl":
            p.add_argument("--demos", required=True)
        else:
            p.add_argument("--states", help="evidence on these states only (default: all)")
        p.add_argument("--prior", default=default_prior, help="|".join(PRIORS))
        p.add_argument("--sampler", default="policywalk", choices=SAMPLERS)
        p.add_argument("--alpha", type=float, default=5.0 if what == "brs" else 1.0)
        p.add_argument("--reward-range", type=float, nargs=2, default=[-1.0, 1.0])
        p.add_argument("--step", type=float, default=0.5)
        p.add_argument("--steps", type=int, default=4000)
        p.add_argument("--burn-in", type=int, default=1000)
        p.add_argument("--thin", type=int, default=1)
        p.add_argument("--chains", type=int, default=2)
        p.add_argument("--seed", type=int, default=0)
        p.add_argument("--J", type=float, default=-0.5 if what == "brs" else 0.5)
        p.add_argument("--H", type=float, default=0.2 if what == "brs" else 0.0)
        p.add_argument("--sigma", type=float, default=1.0)
        p.add_argument("--b", type=float, default=1.0)
        p.add_argument("--beta-a", type=float, default=0.5)
        p.add_argument("--beta-b", type=float, default=0.5)
        p.add_argument("--node", default="reward", help="the node key of the output")
        p.add_argument("--out", required=True)
        p.set_defaults(fn=fn)
