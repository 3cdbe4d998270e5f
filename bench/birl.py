"""Bayesian IRL benchmarks (thesis ch. 2). This part: PolicyWalk against GridWalk.

**PolicyWalk against GridWalk** (Fig. 2.3 / 2.4's samplers): on seeded random MDPs of N = 100
states and 4 actions (``random_mdp``, gamma 0.9), an expert's demonstrations (its optimal action
in every state, for a reward drawn from the grid), the same chain length, seed and settings
(uniform prior, the grid -1, -0.95, ..., 1, alpha 5, one chain from the same start): MDP solves
(policy iterations) per 1000 steps, and wall time, on one core. Target: PolicyWalk at least 10x
fewer solves and 5x less time.

The other parts of the issue's bench (Fig. 2.5-2.9: reward and policy loss against LP IRL on
random MDPs, posterior samples on a 4 x 4 gridworld, priors on adventure-game rewards) are not
built yet.

    python bench/birl.py [--quick] [--seeds N]
"""

from __future__ import annotations

import os

os.environ.setdefault("OMP_NUM_THREADS", "1")

import time  # noqa: E402

import numpy as np  # noqa: E402
from common import arguments, header, mean_ci95, pin_to_one_core, write  # noqa: E402

N_STATES = 100
STEPS = 1000
STEP = 0.05  # the reward grid's delta: -1, -0.95, ..., 1 (41 values per state)


def sampler_run(seed: int, kind: str, steps: int) -> dict:
    from errand.rewards.birl import RewardGrid, Sampler, make_prior
    from errand.rewards.mdp import random_mdp, value_iteration

    rng = np.random.default_rng(seed)
    mdp = random_mdp(N_STATES, 4, rng, gamma=0.9)
    grid = RewardGrid(-1.0, 1.0, STEP)
    R_true = rng.choice(grid.values, size=N_STATES)
    _, pi = value_iteration(mdp, R_true)
    demos = np.array([(s, pi[s]) for s in range(N_STATES)])
    ch = Sampler(mdp, demos, grid, make_prior("uniform", grid), 5.0, kind,
                 np.random.default_rng(seed + 1))  # fmt: skip
    t0 = time.perf_counter()
    for _ in range(steps):
        ch.step()
    wall = time.perf_counter() - t0
    return {"seed": seed, "sampler": kind, "steps": steps, "solves": ch.solves - 1,
            "wall_s": wall, "acceptance_rate": ch.accepted / ch.steps}  # fmt: skip


def main():
    a = arguments("birl", __doc__)
    seeds = 2 if a.quick else 5
    steps = 200 if a.quick else STEPS
    pin_to_one_core()
    rows = []
    for seed in range(seeds):
        for kind in ("policywalk", "gridwalk"):
            r = sampler_run(seed, kind, steps)
            rows.append(r)
            acc = r["acceptance_rate"]
            print(f"seed {seed} {kind:>10}: {r['solves']} solves in {r['steps']} steps, "
                  f"{r['wall_s']:.2f} s, acceptance {acc:.2f}", flush=True)  # fmt: skip
    pw = [r for r in rows if r["sampler"] == "policywalk"]
    gw = [r for r in rows if r["sampler"] == "gridwalk"]
    per_k = 1000.0 / steps
    out = {
        **header("birl"),
        "command": "python bench/birl.py" + (" --quick" if a.quick else ""),
        "policywalk_vs_gridwalk": {
            "n_states": N_STATES,
            "actions": 4,
            "steps": steps,
            "seeds": seeds,
            "policywalk_solves_per_1000": mean_ci95([r["solves"] * per_k for r in pw]),
            "gridwalk_solves_per_1000": mean_ci95([r["solves"] * per_k for r in gw]),
            "policywalk_wall_s": mean_ci95([r["wall_s"] for r in pw]),
            "gridwalk_wall_s": mean_ci95([r["wall_s"] for r in gw]),
            "solves_ratio": float(
                np.sum([r["solves"] for r in gw]) / max(1, np.sum([r["solves"] for r in pw]))
            ),
            "time_ratio": float(
                np.sum([r["wall_s"] for r in gw]) / np.sum([r["wall_s"] for r in pw])
            ),
            "rows": rows,
        },  # fmt: skip
        "targets": {"solves_ratio": 10.0, "time_ratio": 5.0},
    }
    p = out["policywalk_vs_gridwalk"]
    print(f"PolicyWalk {p['solves_ratio']:.1f}x fewer solves, {p['time_ratio']:.1f}x less time "
          f"(targets 10x, 5x)")  # fmt: skip
    write(out, a.out, plot)


def plot(out, plt):
    p = out["policywalk_vs_gridwalk"]
    fig, axes = plt.subplots(1, 2, figsize=(9, 3.5))
    panels = ((axes[0], "solves_per_1000", "MDP solves per 1000 steps"),
              (axes[1], "wall_s", f"wall time of {p['steps']} steps, s"))  # fmt: skip
    for ax, key, label in panels:
        m = [p[f"policywalk_{key}"]["mean"], p[f"gridwalk_{key}"]["mean"]]
        axes_ci = [p[f"policywalk_{key}"]["ci95"], p[f"gridwalk_{key}"]["ci95"]]
        err = [[x - (c[0] if c[0] is not None else x) for x, c in zip(m, axes_ci)],
               [(c[1] if c[1] is not None else x) - x for x, c in zip(m, axes_ci)]]  # fmt: skip
        ax.bar(["PolicyWalk", "GridWalk"], m, yerr=err, capsize=3, color=["C0", "C1"])
        ax.set(title=label)
    fig.suptitle(f"random MDPs, N = {p['n_states']}, {p['seeds']} seeds")
    return fig


if __name__ == "__main__":
    main()
