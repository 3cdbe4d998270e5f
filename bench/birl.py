"""Bayesian IRL benchmarks (thesis ch. 2), each part saved as it finishes (``--parts``).

**walk: PolicyWalk against GridWalk** (Fig. 2.3 / 2.4's samplers): on seeded random MDPs of
N = 100 states and 4 actions (``random_mdp``, gamma 0.9), an expert's demonstrations (its optimal
action in every state, for a reward drawn from the grid), the same chain length, seed and settings
(uniform prior, the grid -1, -0.95, ..., 1, alpha 5, one chain from the same start): MDP solves
(policy iterations) per 1000 steps, and wall time, on one core. Target: PolicyWalk at least 10x
fewer solves and 5x less time.

**fig25: reward and policy loss against LP IRL** (Fig. 2.5 / 2.6): random MDPs of N = 10, 30,
100, 300, 1000 states (4 actions, gamma 0.9), the true reward i.i.d. uniform on the grid -1, -0.75,
..., 1 (the prior BIRL is given). Two experts demonstrate one action in every state: a
near-converged Q-learner (Boltzmann, random starts, 200 N A steps) and a k-step greedy expert
(greedy on 3 steps of value iteration). BIRL (PolicyWalk, uniform prior, alpha 20 -- picked from
5, 20, 50 on seed 0 at N = 30 and 100 --, one chain of about 200 N steps, FIG25_STEPS: 2000 at
N = 10, 20 000 at 100, 60 000 at 300, 50 000 at 1000, the first quarter dropped; the mixing part
below chose the length) against Ng & Russell's LP IRL on the same
demonstrations. Reward loss: ||R_hat - R||_2 / sqrt(N); policy loss: ||V* - V^pi_hat||_1 / N
(pi_hat optimal for R_hat, both values under the true R). Target: BIRL lower on both, at every N.
Seeds: 5 per N, but one at N = 1000 (a step there costs 8 ms on one core; the JSON's ``cut``).
The rows run on ``--workers`` processes (or Ray, ``--ray``), each on its own seed's draws: the
same rows on any number of workers.

**mixing: is fig25's BIRL mixing?** fig25's rows (the same MDPs, rewards, experts and LP IRL) at
N = 30, 100 (both experts), 300 and 1000 (the 3-step expert), with four chains from random starts,
at fig25's first chain lengths (2000 to N = 100, 6000 at 300, 10 000 at 1000) and at about 200 N
steps (12 000, 20 000, 60 000, 50 000): the Gelman-Rubin R-hat of every state's reward (< 1.1:
mixed), and the pooled mean's reward and policy loss beside LP IRL's, paired by seed (5, 3, 2 and
1 seeds). Rows checkpointed in ``bench/rows/birl.mixing_rows.jsonl`` (errand_lab.bench.results'
``rows_path``; its packed copy is committed).

**fig27: posterior samples and means against the true distribution** (Fig. 2.7 / 2.8): a 4 x 4
gridworld (slip 0.2, gamma 0.9) with rewards in {0, 1}, a true reward with 1 in two states, the
optimal action demonstrated in every state; the exact posterior by enumerating all 2^16 reward
vectors (value iteration, batched) against PolicyWalk's samples (4 chains x 5000 steps): the
marginal P(R_s = 1) per state, and the total variation between the samples' and the exact
marginals.

**fig29: priors on adventure-game rewards** (Fig. 2.9): the Banana and Flashlight games' MDPs
(``errand.rewards.games``) with true rewards drawn from a ferromagnetic Ising model on their
transition graphs (J = 0.2, Gibbs sampling on the grid -1, 0, 1), demonstrations of the optimal
policy along 10 trajectories of 15 steps from random states; BIRL with the Ising (J = 0.2), uniform
and Gaussian (sigma 1) priors, same chains and seeds (2 chains x 30000 steps, alpha 5; 5 reward
draws): reward loss as above, and centred (both rewards less their mean).

    python bench/birl.py [--quick] [--parts walk,fig25,mixing,fig27,fig29] [--workers W] [--ray]
        [--out FILE]

A full run writes bench/results/birl.json and .png; one with ``--parts`` updates those parts there
and keeps the others (that is how the full figures are assembled; fig25's rows are checkpointed
in ``bench/rows/birl.fig25_rows.jsonl``). A ``--quick`` run writes runs/bench/birl-quick.json
(errand_lab.bench.results' rule).
"""

from __future__ import annotations

import json
import time
from pathlib import Path

import numpy as np
from errand_lab import fanout
from errand_lab.bench.results import (
    header,
    one_thread,
    parser,
    pin_to_one_core,
    previous,
    results_path,
    rows_path,
    run_parts,
    stored_rows,
)
from errand_lab.stats import mean_ci95

N_STATES = 100
STEPS = 1000
STEP = 0.05  # the reward grid's delta: -1, -0.95, ..., 1 (41 values per state)


def sampler_run(seed: int, kind: str, steps: int) -> dict:
    from errand.mdp import random_mdp, value_iteration
    from errand.rewards.birl import RewardGrid, Sampler, make_prior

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


def walk(quick: bool) -> dict:
    seeds = 2 if quick else 5
    steps = 200 if quick else STEPS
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
    p = {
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
        "time_ratio": float(np.sum([r["wall_s"] for r in gw]) / np.sum([r["wall_s"] for r in pw])),
        "rows": rows,
    }
    print(f"PolicyWalk {p['solves_ratio']:.1f}x fewer solves, {p['time_ratio']:.1f}x less time "
          f"(targets 10x, 5x)")  # fmt: skip
    return p


GRID25 = (-1.0, 1.0, 0.25)
#: BIRL's confidence in fig25, picked from 5, 20, 50 on seed 0 at N = 30 and 100 (both experts).
ALPHA25 = 20.0


def q_expert(mdp, R, rng) -> np.ndarray:
    """A near-converged Q-learner's greedy policy (random starts, 200 N A steps)."""
    from errand.rewards.brs import q_learning

    S, A = mdp.n_states, mdp.n_actions
    _, pols, _ = q_learning(mdp, R, 200 * S * A // 20, rng, start=None, horizon=20,
                            temperature=0.3, lr=0.2)  # fmt: skip
    return pols[-1]


def k_step_expert(mdp, R, k: int = 3) -> np.ndarray:
    from errand.mdp import q_from_v

    V = np.zeros(mdp.n_states)
    for _ in range(k):
        V = q_from_v(mdp, R, V).max(axis=1)
    return np.argmax(q_from_v(mdp, R, V), axis=1)


def losses(mdp, R, R_hat) -> dict:
    from errand.mdp import policy_evaluation, value_iteration

    V, _ = value_iteration(mdp, R)
    _, pi_hat = value_iteration(mdp, R_hat)
    Vh = policy_evaluation(mdp, R, pi_hat)
    N = mdp.n_states
    return {"reward_loss": float(np.linalg.norm(R_hat - R) / np.sqrt(N)),
            "policy_loss": float(np.abs(V - Vh).sum() / N)}  # fmt: skip


def fig25_problem(N: int, seed: int, expert: str):
    """A row's random MDP, grid, true reward and demonstrations (one action in every state)."""
    from errand.mdp import random_mdp
    from errand.rewards.birl import RewardGrid

    rng = np.random.default_rng([seed, N, 25])
    mdp = random_mdp(N, 4, rng, gamma=0.9)
    grid = RewardGrid(*GRID25)
    R = rng.choice(grid.values, size=N)
    pi = q_expert(mdp, R, rng) if expert == "q_learning" else k_step_expert(mdp, R)
    return mdp, grid, R, np.array([(s, pi[s]) for s in range(N)])


def fig25_row(N: int, seed: int, expert: str, steps: int) -> dict:
    from errand.rewards.baselines import lp_irl
    from errand.rewards.birl import sample_posterior

    mdp, grid, R, demos = fig25_problem(N, seed, expert)
    t0 = time.perf_counter()
    post = sample_posterior(mdp, demos, grid, "uniform", "policywalk", ALPHA25, steps, 1,
                            steps // 4, max(1, steps // 2000), seed)  # fmt: skip
    t1 = time.perf_counter()
    R_lp = lp_irl(mdp, demos, r_max=1.0)
    t2 = time.perf_counter()
    return {"N": N, "seed": seed, "expert": expert, "steps": steps,
            "birl": losses(mdp, R, post.mean), "lp": losses(mdp, R, R_lp),
            "birl_s": t1 - t0, "lp_s": t2 - t1, "solves": post.solves,
            "acceptance_rate": post.acceptance_rate}  # fmt: skip


def checkpointed(plan: list, rows_file: Path, quick: bool, fan, job, say) -> list[dict]:
    """The rows of ``plan`` ((N, seed, expert, steps) keys): those in ``rows_file`` taken from
    there, the rest run by ``job`` on ``fan`` and appended to it as each finishes (a quick run
    neither reads nor writes it); ``say(row)`` prints each new row."""
    done = {}
    if not quick:
        for r in stored_rows(rows_file):
            done[(r["N"], r["seed"], r["expert"], r["steps"])] = r
    todo = [key for key in plan if key not in done]
    for r in fan.as_done(job, todo):  # each row's draws are its own seed's
        done[(r["N"], r["seed"], r["expert"], r["steps"])] = r
        if not quick:
            with rows_file.open("a") as f:
                f.write(json.dumps(r) + "\n")
        say(r)
    return [done[key] for key in plan]


def _fig25_job(key) -> dict:
    return fig25_row(*key)


def fig25(quick: bool, rows_file: Path, fan) -> dict:
    plan = []
    for N in (10, 30) if quick else (10, 30, 100, 300, 1000):
        seeds = 1 if (quick or N == 1000) else 5
        steps = 300 if quick else FIG25_STEPS[N]
        for seed in range(seeds):
            for expert in ("q_learning", "k_step"):
                plan.append((N, seed, expert, steps))
    rows = checkpointed(plan, rows_file, quick, fan, _fig25_job, lambda r: print(
        f"fig25 N {r['N']} seed {r['seed']} {r['expert']}: reward loss BIRL "
        f"{r['birl']['reward_loss']:.3f} LP {r['lp']['reward_loss']:.3f}; policy loss "
        f"BIRL {r['birl']['policy_loss']:.3f} LP {r['lp']['policy_loss']:.3f} "
        f"({r['birl_s']:.0f} s)", flush=True))  # fmt: skip
    out = {"rows": rows, "summary": {}}
    for expert in ("q_learning", "k_step"):
        for N in sorted({r["N"] for r in rows}):
            sel = [r for r in rows if r["N"] == N and r["expert"] == expert]
            out["summary"][f"{expert}/{N}"] = {
                f"{m}_{loss}": mean_ci95([r[m][loss] for r in sel])
                for m in ("birl", "lp") for loss in ("reward_loss", "policy_loss")
            } | {"seeds": len(sel), "steps": sel[0]["steps"]}  # fmt: skip
    out["cut"] = None if quick else "N = 1000: one seed (of 5)"
    return out


#: mixing: (N, seeds, experts, (short, long) chain lengths); 4 chains each. The short lengths
#: are fig25's before it took FIG25_STEPS; the long ones ~200 N steps a chain (50 000 at
#: N = 1000: 26 min a row on one core).
MIXING = (
    (30, 5, ("k_step", "q_learning"), (2000, 12000)),
    (100, 3, ("k_step", "q_learning"), (2000, 20000)),
    (300, 2, ("k_step",), (6000, 60000)),
    (1000, 1, ("k_step",), (10000, 50000)),
)
#: fig25's chain per N: about 200 N steps, the length at which the mixing part's four chains
#: agree (median R-hat 1.04-1.07); 50 000 at N = 1000 (the time). It was 2000 to N = 100, 6000
#: at 300 and 10 000 at 1000.
FIG25_STEPS = {10: 2000, 30: 6000, 100: 20000, 300: 60000, 1000: 50000}
MIXING_QUICK = ((10, 2, ("k_step",), (300, 1200)),)
CHAINS = 4


def mixing_row(N: int, seed: int, expert: str, steps: int) -> dict:
    """fig25's row (the same MDP, reward, expert and LP IRL) with CHAINS chains: the
    Gelman-Rubin R-hat of every state's reward, and the losses of each chain's mean and of the
    pooled mean."""
    from errand.rewards.baselines import lp_irl
    from errand.rewards.birl import sample_posterior

    mdp, grid, R, demos = fig25_problem(N, seed, expert)
    t0 = time.perf_counter()
    post = sample_posterior(mdp, demos, grid, "uniform", "policywalk", ALPHA25, steps, CHAINS,
                            steps // 4, max(1, steps // 2000), seed)  # fmt: skip
    wall = time.perf_counter() - t0
    rh = post.r_hat()
    return {"N": N, "seed": seed, "expert": expert, "steps": steps, "chains": CHAINS,
            "r_hat_median": float(np.median(rh)), "r_hat_max": float(rh.max()),
            "r_hat_below_1_1": float(np.mean(rh < 1.1)),
            "birl": losses(mdp, R, post.mean),
            "chain_policy_loss": [losses(mdp, R, c.mean(axis=0))["policy_loss"]
                                  for c in post.samples],
            "lp": losses(mdp, R, lp_irl(mdp, demos, r_max=1.0)),
            "acceptance_rate": post.acceptance_rate, "solves": post.solves,
            "wall_s": wall}  # fmt: skip


def _mixing_job(key) -> dict:
    return mixing_row(*key)


def mixing(quick: bool, rows_file: Path, fan) -> dict:
    """Is fig25's BIRL mixing? The same rows at fig25's chain length and at ~200 N steps, four
    chains from random starts: R-hat per state (< 1.1: mixed), the pooled mean's losses beside
    LP IRL's, paired by seed."""
    plan = [(N, seed, expert, steps)
            for N, seeds, experts, lengths in (MIXING_QUICK if quick else MIXING)
            for seed in range(seeds) for expert in experts for steps in lengths]  # fmt: skip
    rows = checkpointed(plan, rows_file, quick, fan, _mixing_job, lambda r: print(
        f"mixing N {r['N']} seed {r['seed']} {r['expert']} {r['steps']} steps: R-hat median "
        f"{r['r_hat_median']:.2f} ({100 * r['r_hat_below_1_1']:.0f} % of states < 1.1); "
        f"policy loss BIRL {r['birl']['policy_loss']:.3f} LP {r['lp']['policy_loss']:.3f} "
        f"({r['wall_s']:.0f} s)", flush=True))  # fmt: skip
    summary = {}
    for N, seeds, experts, lengths in MIXING_QUICK if quick else MIXING:
        for expert in experts:
            for steps in lengths:
                sel = [r for r in rows if (r["N"], r["expert"], r["steps"]) == (N, expert, steps)]
                summary[f"{expert}/{N}/{steps}"] = {
                    "seeds": len(sel),
                    "r_hat_median": mean_ci95([r["r_hat_median"] for r in sel]),
                    "r_hat_below_1_1": mean_ci95([r["r_hat_below_1_1"] for r in sel]),
                    **{f"{m}_{loss}": mean_ci95([r[m][loss] for r in sel])
                       for m in ("birl", "lp") for loss in ("reward_loss", "policy_loss")},
                    "birl_minus_lp_policy_loss": mean_ci95(
                        [r["birl"]["policy_loss"] - r["lp"]["policy_loss"] for r in sel]),
                }  # fmt: skip
    return {"rows": rows, "summary": summary, "chains": CHAINS, "alpha": ALPHA25}


def fig27(quick: bool) -> dict:
    from errand.mdp import gridworld, value_iteration
    from errand.rewards.birl import RewardGrid, sample_posterior

    g = gridworld(4, 4, gamma=0.9, slip=0.2)
    R = np.zeros(16)
    R[[5, 15]] = 1.0
    _, pi = value_iteration(g, R)
    demos = np.array([(s, pi[s]) for s in range(16)])
    alpha = 2.0
    # every reward vector in {0, 1}^16, solved together (value iteration over a batch)
    Rs = ((np.arange(2**16)[:, None] >> np.arange(16)) & 1).astype(float)
    V = np.zeros_like(Rs)
    for _ in range(400):
        Q = Rs[:, :, None] + g.gamma * np.einsum("ast,nt->nsa", g.P, V)
        V = Q.max(axis=2)
    z = alpha * Q[:, demos[:, 0], :]
    m = z.max(axis=2, keepdims=True)
    lse = (m[..., 0] + np.log(np.exp(z - m).sum(axis=2))).sum(axis=1)
    ll = z[:, np.arange(16), demos[:, 1]].sum(axis=1) - lse
    p = np.exp(ll - ll.max())
    p /= p.sum()
    exact = p @ Rs
    steps = 1000 if quick else 5000
    post = sample_posterior(g, demos, RewardGrid(0.0, 1.0, 1.0), "uniform", "policywalk", alpha,
                            steps, 4, steps // 5, 1, 0)  # fmt: skip
    sampled = post.mean
    return {"true_reward": R.tolist(), "exact_p1": exact.tolist(), "sampled_p1": sampled.tolist(),
            "max_abs_diff": float(np.abs(exact - sampled).max()),
            "mean_tv": float(np.mean(np.abs(exact - sampled))),
            "samples": int(post.samples.shape[0] * post.samples.shape[1]),
            "acceptance_rate": post.acceptance_rate, "alpha": alpha}  # fmt: skip


#: Fig. 2.9's coupling, of the true rewards and of the Ising prior: at J = 0.5 the games'
#: transition graphs (mean degree 4.7 and 5.1) are in the ordered phase (draws 0.74-0.87
#: magnetised, which optimal-policy demonstrations cannot tell from their negation); at 0.2 they
#: are not (0.01-0.28).
ISING_J = 0.2


def ising_draw(mdp, values, J, rng, sweeps=200) -> np.ndarray:
    from errand.rewards.birl import transition_edges

    S = mdp.n_states
    nb = [[] for _ in range(S)]
    for i, j in transition_edges(mdp):
        nb[i].append(j)
        nb[j].append(i)
    R = rng.choice(values, size=S)
    for _ in range(sweeps):
        for s in rng.permutation(S):
            field = J * sum(R[t] for t in nb[s])
            w = np.exp(field * values - (field * values).max())
            R[s] = rng.choice(values, p=w / w.sum())
    return R


def fig29(quick: bool) -> dict:
    from errand.mdp import MDP, value_iteration
    from errand.rewards.birl import RewardGrid, sample_posterior
    from errand.rewards.games import GAMES, game_mdp

    grid = RewardGrid(-1.0, 1.0, 1.0)
    out = {}
    for name, game in GAMES.items():
        base = game_mdp(game)
        mdp = MDP(base.states, base.actions, base.P, 0.9)
        rows = []
        for seed in range(2 if quick else 5):
            rng = np.random.default_rng([seed, 29])
            R = ising_draw(mdp, grid.values, ISING_J, rng, 30 if quick else 200)
            _, pi = value_iteration(mdp, R)
            demos = []
            cum = np.cumsum(mdp.P, axis=2)
            for _ in range(10):
                s = int(rng.integers(mdp.n_states))
                for _ in range(15):
                    demos.append((s, int(pi[s])))
                    s = int(np.searchsorted(cum[pi[s], s], rng.uniform()))
            demos = np.array(demos)
            steps = 1000 if quick else 30000
            row = {"seed": seed, "demonstrations": len(demos),
                   "states_demonstrated": int(len(set(demos[:, 0])))}  # fmt: skip
            for prior, args in (("ising", {"J": ISING_J}), ("uniform", None),
                                ("gaussian", {"sigma": 1.0})):  # fmt: skip
                post = sample_posterior(mdp, demos, grid, prior, "policywalk", 5.0, steps, 2,
                                        steps // 4, 1, seed, args)  # fmt: skip
                row[prior] = losses(mdp, R, post.mean)
                c = post.mean - post.mean.mean()  # rewards are known up to a shift at best
                row[prior]["centred_reward_loss"] = float(
                    np.linalg.norm(c - (R - R.mean())) / np.sqrt(len(R))
                )
            rows.append(row)
            print(f"fig29 {name} seed {seed}: reward loss " + ", ".join(
                f"{k} {row[k]['reward_loss']:.3f}" for k in ("ising", "uniform", "gaussian")),
                flush=True)  # fmt: skip
        out[name] = {"states": mdp.n_states, "rows": rows, "reward_loss": {
            k: mean_ci95([r[k]["reward_loss"] for r in rows]) for k in
            ("ising", "uniform", "gaussian")}, "centred_reward_loss": {
            k: mean_ci95([r[k]["centred_reward_loss"] for r in rows]) for k in
            ("ising", "uniform", "gaussian")}, "ising_minus_uniform": mean_ci95(
            [r["ising"]["reward_loss"] - r["uniform"]["reward_loss"] for r in rows])}  # fmt: skip
    return out


def main():
    one_thread()  # one BLAS thread here and in the workers forked from here
    ap = parser(__doc__)
    ap.add_argument("--parts", default="walk,fig25,mixing,fig27,fig29",
                    help="the parts to run, comma-separated")  # fmt: skip
    fanout.add_arguments(ap)  # fig25's rows
    a = ap.parse_args()
    # its processes start before the pin below: one core each, not one for all
    fan = fanout.from_args(a, one_thread)
    pin_to_one_core()  # the walk's timings
    path = results_path("birl", a.out, ["quick"] if a.quick else [])
    out = previous(path, fresh=a.quick)
    out.update(header("birl"))
    out["command"] = "python bench/birl.py" + (" --quick" if a.quick else "")
    out["targets"] = {
        "walk": {"solves_ratio": 10.0, "time_ratio": 5.0},
        "fig25": "BIRL lower reward and policy loss than LP IRL at every N",
    }
    rows = rows_path(path, "fig25_rows")
    mixing_rows = rows_path(path, "mixing_rows")
    with fan:
        run_parts(out, a.parts, {
            "walk": lambda: {"walk": walk(a.quick)},
            "fig25": lambda: {"fig25": fig25(a.quick, rows, fan)},
            "mixing": lambda: {"mixing": mixing(a.quick, mixing_rows, fan)},
            "fig27": lambda: {"fig27": fig27(a.quick)},
            "fig29": lambda: {"fig29": fig29(a.quick)},
        }, path, plot)  # fmt: skip


def plot(out, plt):
    fig, axes = plt.subplots(2, 4, figsize=(17, 7))
    ax = axes.ravel()
    if "walk" in out:
        p = out["walk"]
        m = [p["policywalk_solves_per_1000"]["mean"], p["gridwalk_solves_per_1000"]["mean"]]
        ax[0].bar(["PolicyWalk", "GridWalk"], m, color=["C0", "C1"])
        ax[0].set(title=f"solves / 1000 steps, N = {p['n_states']} "
                  f"({p['solves_ratio']:.1f}x, {p['time_ratio']:.1f}x time)")  # fmt: skip
    if "fig25" in out:
        summ = out["fig25"]["summary"]
        for k, (loss, label) in enumerate((("reward_loss", "reward loss (L2/sqrt N)"),
                                           ("policy_loss", "policy loss (L1/N)"))):  # fmt: skip
            a_ = ax[1 + k]
            for expert, ls in (("q_learning", "-"), ("k_step", "--")):
                keys = sorted((int(x.split("/")[1]) for x in summ if x.startswith(expert)))
                for m_, c in (("birl", "C0"), ("lp", "C3")):
                    a_.plot(keys, [summ[f"{expert}/{n}"][f"{m_}_{loss}"]["mean"] for n in keys],
                            ls, color=c, marker="o", label=f"{m_.upper()} ({expert})")  # fmt: skip
            a_.set(xscale="log", xlabel="states N", title=f"Fig 2.5/2.6: {label}")
            a_.legend(fontsize=7)
    if "fig27" in out:
        r = out["fig27"]
        for a_, key, title in ((ax[3], "exact_p1", "exact P(R_s = 1)"),
                               (ax[4], "sampled_p1", "PolicyWalk P(R_s = 1)")):  # fmt: skip
            im = a_.imshow(np.array(r[key]).reshape(4, 4), vmin=0, vmax=1, cmap="viridis")
            a_.set(title=f"Fig 2.7/2.8: {title}")
            fig.colorbar(im, ax=a_)
    if "fig29" in out:
        r = out["fig29"]
        games = list(r)
        for i, prior in enumerate(("ising", "uniform", "gaussian")):
            ax[5].bar(np.arange(len(games)) + 0.25 * i,
                      [r[g]["reward_loss"][prior]["mean"] for g in games], 0.25,
                      label=prior)  # fmt: skip
        ax[5].set_xticks(np.arange(len(games)) + 0.25, games)
        ax[5].set(title="Fig 2.9: reward loss by prior")
        ax[5].legend(fontsize=7)
    if "mixing" in out:
        summ = out["mixing"]["summary"]
        for expert, marker in (("k_step", "o"), ("q_learning", "s")):
            keys = [k.split("/") for k in summ if k.startswith(expert + "/")]
            Ns = sorted({int(k[1]) for k in keys})
            for which, ls in ((0, "--"), (1, "-")):  # fig25's chain length, the long one
                lengths = {n: sorted(int(k[2]) for k in keys if int(k[1]) == n) for n in Ns}
                rows = [summ[f"{expert}/{n}/{lengths[n][which]}"] for n in Ns]
                label = f"{expert}, {'fig25 chains' if which == 0 else '~200 N steps'}"
                ax[6].plot(Ns, [r["birl_minus_lp_policy_loss"]["mean"] for r in rows], ls,
                           marker=marker, label=label)  # fmt: skip
                ax[7].plot(Ns, [r["r_hat_median"]["mean"] for r in rows], ls, marker=marker,
                           label=label)  # fmt: skip
        ax[6].axhline(0, color="k", lw=0.5)
        ax[6].set(xscale="log", xlabel="states N", title="BIRL − LP policy loss (< 0: BIRL ahead)")
        ax[7].axhline(1.1, color="k", lw=0.5)
        ax[7].set(xscale="log", xlabel="states N", title=f"median R-hat, {CHAINS} chains")
        ax[6].legend(fontsize=7)
    return fig


if __name__ == "__main__":
    main()
