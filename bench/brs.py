"""Bayesian Reward Shaping benchmarks (thesis ch. 4), each part saved as it finishes.

**fig43** (Fig. 4.3): 100 seeded random MDPs (25 states, 4 actions, gamma 0.9, a reward of 1 in
one random state and 0 elsewhere). On each, two tabular Q-learners (Boltzmann, temperature 0.2,
episodes of 50 steps from state 0; Q starting at 0 with rate 0.2, and fig46's, Q starting
optimistic with rate 0.5) learn with (a) the original reward, (b) the BRS shaped
reward (the posterior mean given the original optimal policy on every state, anti-ferromagnetic
Ising prior J = -0.5, H = 0.2, alpha 50, 3000 steps x 2 chains) and (c) potential-based shaping
with the BRS mean as its potential (the same information used the other way), and (d) BRS with
the field's sign as section 4.3 writes it (``brs_thesis_sign``: H = -0.2 here, a bias against
reward; decision 80). Measured: the value
of the greedy policy, under the original reward, from state 0, as a fraction of the optimal
value, after each budget of steps. Same learner seeds for the three arms. Target: (b) ahead of (a)
at every budget.

**fig43_thesis** (Fig. 4.3 as section 4.3 ran it): the same on the 9-state gridworld of Fig. 4.2
(3 x 3, the reward 1 in the corner opposite the start), over 100 random transition models (the
intended move with probability U[0.5, 1], the rest Dirichlet-shared; ours, the text gives no
more), budgets up to 12 000 steps.

**fig46** (Fig. 4.6): the Banana and Flashlight games (``errand.rewards.games``). BRS with the
knowledge prior (getGoalFeatures over ``config/knowledge/conceptnet_small.yaml``, kappa 2, alpha
20, the grid -1, -0.75, ..., 1, 12000 steps x 2 chains), and, beside it, with the Ising prior and
with the knowledge prior as Fig. 4.5 writes it (``knowledge_text``: goal features from the
rewarded transitions, relevance threshold 0.01; ours walks from a named goal concept, 0.1).
Q-learning (optimistic start, rate 0.5, temperature 0.2, episodes of 100 steps) on each reward, 8
learner seeds, and under ``zero_start`` the same with Q starting at 0 (the text names only
"Q-learning with a Boltzmann exploration strategy"); the steps to converge are the steps
taken when the greedy policy's value from the start first reaches 95 % of the optimal at three
checks in a row (a check every 10 episodes).
Target: at least 50 % fewer steps with the knowledge prior than unshaped.

**delivery**: the robot's task. Smoothed Sarsa (``./errand train policy``: k 2, the default
office only -- the shaped reward names its regions --, 1 to 6 tasks, one worker, epsilon 0.3 to
0.02 over the run) trained with and without the shipped BRS reward
(``config/rewards/delivery_brs.yaml``, ``--shaped-scale 10``), same seeds (2), evaluated every 40
episodes on 12 fixed scenarios (``--eval-seeds 4``). Measured: the episodes each needs to reach
95 % of its final performance (the first evaluation whose mean total completion time is within
1 / 0.95 of the last one's), and the final policies' totals, paired by scenario. Target: fewer
episodes with shaping, and a final policy no worse. Each run checkpoints (``runs/brs-delivery-*``)
and resumes.

    python bench/brs.py [--quick] [--parts fig43,fig43_thesis,fig46,delivery] [--out FILE]

A full run writes bench/results/brs.json and .png; one with ``--parts`` updates those parts there
and keeps the others (that is how the full figures are assembled). A ``--quick`` run writes
runs/bench/brs-quick.json (errand_lab.bench.results' rule; its delivery runs are
``runs/brs-delivery-quick-*``).
"""

from __future__ import annotations

import time

import numpy as np
from errand_lab import fanout
from errand_lab.bench.results import header, one_thread, parser, previous, results_path, run_parts
from errand_lab.stats import mean_ci95

BUDGETS = (500, 1000, 2000, 4000, 8000, 16000)
#: BRS's confidence on the random MDPs: 5 keeps the original optimal policy (value from state 0
#: within 1 %) in 4 of 6 models checked, 50 in 6 of 6 (docs/rewards.md).
FIG43_ALPHA = 50.0
#: The two Q-learners of fig43: Q starting at 0 (temperature 0.2, rate 0.2), and fig46's learner
#: (Q starting optimistic, temperature 0.2, rate 0.5).
LEARNERS = {
    "zero": {"temperature": 0.2, "lr": 0.2},
    "optimistic": {"temperature": 0.2, "lr": 0.5, "optimistic": True},
}


#: The Ising prior of section 4.3 with the thesis' signs: its exp(-J sum RR - H sum R) with J, H >
#: 0 is J < 0 and H < 0 in errand.rewards.birl.make_prior's exp(J sum RR + H sum R). Our BRS
#: default (J = -0.5, H = +0.2) has the field's sign the other way (decision 80).
THESIS_SIGN = {"J": -0.5, "H": -0.2}

#: Fig. 4.3 as the thesis ran it (section 4.3): the 9-state gridworld of Fig. 4.2, over 100
#: randomly generated transition models, learning steps up to 12 000.
THESIS_BUDGETS = (500, 1000, 2000, 4000, 8000, 12000)


def random_gridworld(rng: np.random.Generator, rows: int = 3, cols: int = 3, gamma: float = 0.9):
    """The 3 x 3 gridworld (errand.mdp.gridworld) with a random transition model: each (state,
    action) makes the intended move with probability p ~ U[0.5, 1] and each other move with a
    share of 1 - p drawn from Dirichlet(1, 1, 1) (a move off the grid stays put). Ours: the text
    says "randomly generated transition models" and no more."""
    from errand.mdp import MDP, MOVES, gridworld

    base = gridworld(rows, cols, gamma)
    S, P = rows * cols, np.zeros((4, rows * cols, rows * cols))
    moves = list(MOVES.values())
    for s in range(S):
        r, c = divmod(s, cols)
        for a in range(4):
            p = rng.uniform(0.5, 1.0)
            rest = rng.dirichlet(np.ones(3)) * (1.0 - p)
            probs = np.insert(rest, a, p)
            for b, (dr, dc) in enumerate(moves):
                rr, cc = r + dr, c + dc
                t = rr * cols + cc if 0 <= rr < rows and 0 <= cc < cols else s
                P[a, s, t] += probs[b]
    return MDP(base.states, base.actions, P, gamma, lattice=(rows, cols))


def fig43_model(seed: int, quick: bool, thesis: bool = False) -> dict:
    from errand.mdp import policy_evaluation, random_mdp, value_iteration
    from errand.rewards.baselines import potential_shaping
    from errand.rewards.birl import RewardGrid
    from errand.rewards.brs import brs, q_learning

    rng = np.random.default_rng([seed, 43])
    if thesis:  # the goal in the corner opposite the start
        mdp = random_gridworld(rng)
        R = np.zeros(9)
        R[8] = 1.0
    else:
        mdp = random_mdp(25, 4, rng, gamma=0.9)
        R = np.zeros(25)
        R[int(rng.integers(1, 25))] = 1.0
    V, _ = value_iteration(mdp, R)
    steps = 800 if quick else 3000
    sh = brs(mdp, R, grid=RewardGrid(-1.0, 1.0, 0.25), alpha=FIG43_ALPHA, steps=steps, chains=2,
             burn_in=steps // 3, seed=seed)  # fmt: skip
    _, pi_sh = value_iteration(mdp, sh.reward)
    # The thesis' sign of the field (section 4.3: exp(-J sum RR - H sum R) with J, H > 0, i.e.
    # H < 0 in make_prior's convention, a bias against reward); the same draws otherwise.
    neg = brs(mdp, R, grid=RewardGrid(-1.0, 1.0, 0.25), alpha=FIG43_ALPHA, steps=steps, chains=2,
              burn_in=steps // 3, seed=seed, prior_args=THESIS_SIGN)  # fmt: skip
    arms = {"original": R, "brs": sh.reward,
            "potential": R[:, None] + potential_shaping(mdp, sh.reward),
            "brs_thesis_sign": neg.reward}  # fmt: skip
    budgets = (THESIS_BUDGETS if thesis else BUDGETS)[: 3 if quick else None]
    out = {}
    for learner, kw in LEARNERS.items():
        for name, reward in arms.items():
            _, pols, taken = q_learning(mdp, reward, budgets[-1] // 50,
                                        np.random.default_rng(seed), horizon=50,
                                        **kw)  # fmt: skip
            fr = []
            for b in budgets:
                i = int(np.searchsorted(taken, b))
                pi = pols[min(i, len(pols) - 1)]
                fr.append(float(policy_evaluation(mdp, R, pi)[0] / V[0]) if V[0] > 0 else 1.0)
            out[f"{learner}/{name}"] = fr
    out["brs_optimal_fraction"] = float(policy_evaluation(mdp, R, pi_sh)[0] / V[0])
    _, pi_neg = value_iteration(mdp, neg.reward)
    out["brs_thesis_sign_optimal_fraction"] = float(policy_evaluation(mdp, R, pi_neg)[0] / V[0])
    return out


def converged_steps(values, steps, target, every=10, run=3):
    good = np.asarray(values) >= target
    hits = np.flatnonzero(np.convolve(good, np.ones(run), "valid") == run)
    return int(steps[hits[0] * every]) if len(hits) else None


def fig46_game(name: str, quick: bool) -> dict:
    from errand.mdp import policy_evaluation, value_iteration
    from errand.rewards.birl import RewardGrid
    from errand.rewards.brs import brs, q_learning
    from errand.rewards.games import GAMES, game_mdp, goal_states
    from errand.rewards.knowledge import knowledge_prior_args

    g = GAMES[name]
    mdp = game_mdp(g)
    concepts = {f: c for f, (_, c) in g.features.items()}
    kp = knowledge_prior_args(mdp, g.goal_concept, concepts, kappa=2.0)
    # Fig. 4.5 as the text writes it: goal features from the rewarded transitions, threshold 0.01
    kp_text = knowledge_prior_args(mdp, None, concepts, threshold=0.01, kappa=2.0)
    steps = 1500 if quick else 12000
    grid = RewardGrid(-1.0, 1.0, 0.25)
    t0 = time.perf_counter()
    know = brs(mdp, mdp.reward, "knowledge", grid=grid, alpha=20.0, steps=steps, chains=2,
               burn_in=steps // 3, seed=0, prior_args=kp)  # fmt: skip
    t1 = time.perf_counter()
    ising = brs(mdp, mdp.reward, "ising", grid=grid, alpha=20.0, steps=steps, chains=2,
                burn_in=steps // 3, seed=0)  # fmt: skip
    know_text = brs(mdp, mdp.reward, "knowledge", grid=grid, alpha=20.0, steps=steps, chains=2,
                    burn_in=steps // 3, seed=0, prior_args=kp_text)  # fmt: skip
    V, _ = value_iteration(mdp, mdp.reward)
    arms = {"unshaped": mdp.reward, "knowledge": know.reward, "ising": ising.reward,
            "knowledge_text": know_text.reward}  # fmt: skip
    seeds = 2 if quick else 8
    episodes = 300 if quick else 2000
    term = goal_states(mdp)
    out = {"states": mdp.n_states, "actions": mdp.n_actions,
           "relevant_features": kp["relevant"], "brs_knowledge_s": t1 - t0,
           "relevant_features_text": kp_text["relevant"],
           "optimal_value": float(V[0])}  # fmt: skip

    def learn(optimistic: bool, names=tuple(arms)) -> dict:
        res = {}
        for arm in names:
            reward = arms[arm]
            _, pi = value_iteration(mdp, reward)
            keeps = bool(np.isclose(policy_evaluation(mdp, mdp.reward, pi)[0], V[0], atol=1e-6))
            conv = []
            for seed in range(seeds):
                _, pols, taken = q_learning(mdp, reward, episodes, np.random.default_rng(seed),
                                            horizon=100, temperature=0.2, lr=0.5, terminal=term,
                                            optimistic=optimistic)  # fmt: skip
                vals = [policy_evaluation(mdp, mdp.reward, p)[0] for p in pols[::10]]
                conv.append(converged_steps(vals, taken, 0.95 * V[0]))
            res[arm] = {"steps_to_converge": conv, "summary": mean_ci95(conv),
                        "unconverged": sum(c is None for c in conv),
                        "optimal_from_start": keeps}  # fmt: skip
        un = res["unshaped"]["steps_to_converge"]
        kn = res["knowledge"]["steps_to_converge"]
        pairs = [(u, k) for u, k in zip(un, kn) if u is not None and k is not None]
        res["knowledge_reduction"] = mean_ci95([1 - k / u for u, k in pairs]) if pairs else None
        if "knowledge_text" in res:
            kt = res["knowledge_text"]["steps_to_converge"]
            pairs = [(u, k) for u, k in zip(un, kt) if u is not None and k is not None]
            res["knowledge_text_reduction"] = (
                mean_ci95([1 - k / u for u, k in pairs]) if pairs else None
            )
        return res

    out.update(learn(optimistic=True))  # ours: every untried action looks worth trying
    # The text's learner as it names it, "Q-learning with a Boltzmann exploration strategy":
    # Q starting at 0, the same rate and temperature.
    out["zero_start"] = learn(optimistic=False, names=("unshaped", "knowledge", "ising"))
    return out


DELIVERY = {"episodes": 200, "eval_every": 40, "eval_seeds": 4, "seeds": (0, 1), "scale": 10.0}


def delivery_run(arm: str, seed: int, quick: bool, ray=None) -> dict:
    from errand_lab.bench.results import ROOT, train_delivery_policy

    cfg = DELIVERY
    run_dir = ROOT / "runs" / f"brs-delivery{'-quick' if quick else ''}-{arm}-{seed}"
    extra = []
    if arm == "shaped":
        extra = ["--shaped-reward", str(ROOT / "config" / "rewards" / "delivery_brs.yaml"),
                 "--shaped-scale", str(cfg["scale"])]  # fmt: skip
    return train_delivery_policy(run_dir, 4 if quick else cfg["episodes"], seed,
                                 2 if quick else cfg["eval_every"],
                                 1 if quick else cfg["eval_seeds"], extra, ray)  # fmt: skip


def to_95(curve) -> int:
    final = curve[-1]["mean_total_s"]
    for c in curve:
        if c["mean_total_s"] <= final / 0.95:
            return int(c["episode"])
    return int(curve[-1]["episode"])


def delivery(quick: bool, ray=None) -> dict:
    from concurrent.futures import ThreadPoolExecutor

    seeds = (0,) if quick else DELIVERY["seeds"]
    jobs = [(arm, s) for s in seeds for arm in ("plain", "shaped")]
    with ThreadPoolExecutor(2) as ex:  # two runs at a time, one core each
        curves = dict(zip(jobs, ex.map(lambda j: delivery_run(*j, quick, ray), jobs)))
    out = {"settings": DELIVERY, "seeds": list(seeds), "runs": {}}
    for (arm, s), c in curves.items():
        curve = c["curve"] if isinstance(c, dict) else c
        out["runs"][f"{arm}-{s}"] = {
            "episodes_to_95": to_95(curve),
            "final_mean_total_s": curve[-1]["mean_total_s"],
            "curve": [(x["episode"], x["mean_total_s"]) for x in curve],
            "final_totals_s": curve[-1]["totals_s"],
            "train_wall_s": c.get("wall_s") if isinstance(c, dict) else None,
        }
    r = out["runs"]
    out["episodes_to_95"] = {arm: mean_ci95([r[f"{arm}-{s}"]["episodes_to_95"] for s in seeds])
                             for arm in ("plain", "shaped")}  # fmt: skip
    diffs = [a - b for s in seeds for a, b in zip(r[f"shaped-{s}"]["final_totals_s"],
                                                  r[f"plain-{s}"]["final_totals_s"])]  # fmt: skip
    out["final_shaped_minus_plain_s"] = mean_ci95(diffs)
    return out


def _fig43_job(job) -> dict:
    return fig43_model(*job)


def _fig43_thesis_job(job) -> dict:
    return fig43_model(*job, thesis=True)


def _fig46_job(job) -> dict:
    return fig46_game(*job)


def fig43(quick: bool, fan, thesis: bool = False) -> dict:
    """fig43_model on every model (fanned out: each model's draws are its own seed's),
    summarised per learner, arm and budget; ``thesis``: on the 9-state gridworld."""
    n = 4 if quick else 100
    rows = fan.map(_fig43_thesis_job if thesis else _fig43_job, [(s, quick) for s in range(n)])
    budgets = list((THESIS_BUDGETS if thesis else BUDGETS)[: len(rows[0]["zero/original"])])
    res = {
        "models": n,
        "budgets": budgets,
        "mdp": "3 x 3 gridworld, random transitions" if thesis else "25-state random MDP",
    }
    for k in ("brs_optimal_fraction", "brs_thesis_sign_optimal_fraction"):
        res[k] = mean_ci95([r[k] for r in rows])
    for lr_ in LEARNERS:
        for arm in ("original", "brs", "potential", "brs_thesis_sign"):
            k = f"{lr_}/{arm}"
            res[k] = [mean_ci95([r[k][i] for r in rows]) for i in range(len(budgets))]
        for arm in ("brs", "brs_thesis_sign"):
            res[f"{lr_}/{arm}_minus_original"] = [
                mean_ci95([r[f"{lr_}/{arm}"][i] - r[f"{lr_}/original"][i] for r in rows])
                for i in range(len(budgets))
            ]
    return res


def main():
    one_thread()  # one BLAS thread here and in the workers forked from here
    ap = parser(__doc__)
    ap.add_argument("--parts", default="fig43,fig43_thesis,fig46",
                    help="the parts to run, comma-separated")  # fmt: skip
    fanout.add_arguments(ap)  # the models and games; the delivery part's training runs take --ray
    a = ap.parse_args()
    path = results_path("brs", a.out, ["quick"] if a.quick else [])
    out = previous(path, fresh=a.quick)
    out.update(header("brs"))
    out["command"] = "python bench/brs.py" + (" --quick" if a.quick else "")
    games = ("banana", "flashlight")
    with fanout.from_args(a, one_thread) as fan:
        run_parts(out, a.parts, {
            "fig43": lambda: {"fig43": fig43(a.quick, fan)},
            "fig43_thesis": lambda: {"fig43_thesis": fig43(a.quick, fan, thesis=True)},
            "fig46": lambda: {"fig46": dict(zip(games, fan.map(_fig46_job,
                                                             [(g, a.quick) for g in games])))},
            "delivery": lambda: {"delivery": delivery(a.quick, a.ray)},
        }, path, plot)  # fmt: skip


def plot(out, plt):
    fig, axes = plt.subplots(1, 4, figsize=(17, 3.8))
    for part, marker in (("fig43", "o"), ("fig43_thesis", "^")):
        if part not in out:
            continue
        r = out[part]
        for learner, ls in (("zero", "--"), ("optimistic", "-")):
            for arm, c in (
                ("original", "C7"),
                ("brs", "C0"),
                ("potential", "C2"),
                ("brs_thesis_sign", "C3"),
            ):
                x = r.get(f"{learner}/{arm}")
                if x is None:
                    continue
                m = [v["mean"] for v in x]
                axes[0].plot(
                    r["budgets"],
                    m,
                    ls,
                    marker=marker,
                    ms=3,
                    color=c,
                    label=f"{arm} (Q0 {learner}{', 3x3' if marker == '^' else ''})",
                )
                axes[0].fill_between(r["budgets"], [v["ci95"][0] for v in x],
                                     [v["ci95"][1] for v in x], color=c, alpha=0.15)  # fmt: skip
        axes[0].set(xscale="log", xlabel="Q-learning steps", ylabel="value / optimal",
                    title=f"Fig 4.3: {r['models']} random MDPs (o) / 3x3 grids (^)")  # fmt: skip
        axes[0].legend(fontsize=5)
    if "delivery" in out:
        for key, r in out["delivery"]["runs"].items():
            ep, tot = zip(*r["curve"])
            axes[3].plot(ep, tot, "o-" if key.startswith("shaped") else "s--", ms=3, label=key)
        axes[3].set(xlabel="training episodes", ylabel="mean total completion time, s",
                    title="delivery: Smoothed Sarsa, BRS reward or not")  # fmt: skip
        axes[3].legend(fontsize=7)
    for ax, game in zip(axes[1:3], ("banana", "flashlight")):
        if "fig46" not in out:
            break
        r = out["fig46"][game]
        arms = ("unshaped", "knowledge", "ising", "knowledge_text")
        colours = dict(zip(arms, ("C7", "C0", "C1", "C3")))
        # Q starting optimistic (solid), and at 0 (hatched, when the run has it)
        for shift, learner, hatch in ((-0.2, r, None), (0.2, r.get("zero_start"), "//")):
            if learner is None:
                continue
            idx = [i for i, a in enumerate(arms) if a in learner]
            x = np.array(idx, dtype=float) + shift
            m = [learner[arms[i]]["summary"]["mean"] or 0 for i in idx]
            ax.bar(x, m, width=0.4, color=[colours[arms[i]] for i in idx], hatch=hatch)
            for i, a in zip(range(len(x)), (arms[j] for j in idx)):
                vals = [v for v in learner[a]["steps_to_converge"] if v is not None]
                ax.plot([x[i]] * len(vals), vals, "k.", ms=3)
                ax.text(x[i], 0, f"{learner[a]['unconverged']}", ha="center", va="bottom",
                        fontsize=6)  # fmt: skip
        ax.set_xticks(range(len(arms)), arms)
        ax.set(title=f"Fig 4.6: {game} ({r['states']} states); hatched: Q0 = 0",
               ylabel="steps to converge (n: unconverged)")  # fmt: skip
    return fig


if __name__ == "__main__":
    main()
