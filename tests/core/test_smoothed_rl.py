"""Smoothed RL on small POMDPs (thesis ch. 5 and 6): the belief tracker and smoother against
hand-computed posteriors, mu-smoothing's expected backup, Smoothed Q with k = 0 as Q-learning on
the most likely state, the problems' models, the AMDP bound, and bad parameters refused."""

import copy

import numpy as np
import pytest

from errand.policy.smoothing import KSmoothing, Learner, MuSmoothing
from errand.smoothed_rl.learners import (
    ObservationTracker,
    SarsaLambda,
    SmoothedQ,
    TabularConfig,
    TracesQ,
    _Rec,
    run_continuing,
    run_episode,
)
from errand.smoothed_rl.mountain_car import (
    MBS,
    DelayedSarsa,
    MuSmoothedSarsa,
    TileCoder,
    TracesSarsa,
    mc_step,
)
from errand.smoothed_rl.mountain_car import run_episode as mc_episode
from errand.smoothed_rl.pomdp import BeliefTracker, ProblemError, bayes_update, mls, qmdp_action
from errand.smoothed_rl.problems import (
    BIASES,
    biased_gridworld,
    confounded,
    gridworld_goal,
    random_amdp,
)
from errand.smoothed_rl.theorem import amdp_bound, observation_policy_gap


def test_the_filter_and_smoother_match_posteriors_worked_by_hand():
    # theta 0.8: P(o = s) = 0.8 + 0.2 / 2 = 0.9; the state switches with probability 0.1.
    tr = BeliefTracker(confounded(0.8, switch=0.1), window=5)
    np.testing.assert_allclose(tr.reset(0), [0.9, 0.1])
    # predict [0.9 * 0.9 + 0.1 * 0.1, 0.18] = [0.82, 0.18]; times P(o = 1 | s) = [0.1, 0.9]
    np.testing.assert_allclose(tr.update(0, 1), np.array([0.082, 0.162]) / 0.244)
    # s_0 given o_0, o_1: b_0(s) sum_s' P(s, s') P(1 | s') = [0.9 * 0.18, 0.1 * 0.82]
    np.testing.assert_allclose(tr.smoothed(0), np.array([0.162, 0.082]) / 0.244)
    np.testing.assert_allclose(tr.smoothed(1), tr.belief)
    # the pair (s_0, s_1): b_0(s) P(s, s') P(o_1 | s')
    xi = np.array([[0.9 * 0.9 * 0.1, 0.9 * 0.1 * 0.9], [0.1 * 0.1 * 0.1, 0.1 * 0.9 * 0.9]])
    np.testing.assert_allclose(tr.pairwise(1), xi / xi.sum())
    # A third observation (o_2 = 1) moves s_0's posterior again: brute force over the 8 paths.
    tr.update(1, 1)
    p = confounded(0.8, switch=0.1)
    joint = np.zeros((2, 2, 2))
    for s0 in range(2):
        for s1 in range(2):
            for s2 in range(2):
                joint[s0, s1, s2] = (0.5 * p.Z[s0, 0] * p.mdp.P[0, s0, s1] * p.Z[s1, 1]
                                     * p.mdp.P[1, s1, s2] * p.Z[s2, 1])  # fmt: skip
    joint /= joint.sum()
    np.testing.assert_allclose(tr.smoothed(0), joint.sum(axis=(1, 2)))
    np.testing.assert_allclose(tr.smoothed(1), joint.sum(axis=(0, 2)))
    np.testing.assert_allclose(tr.pairwise(2), joint.sum(axis=0))
    assert mls(tr.smoothed(0)) == 0 and tr.mls_at(0) == 0 and tr.mls_at(2) == 1


def test_mls_and_qmdp():
    q = np.array([[1.0, 0.0], [0.0, 3.0]])
    assert mls(np.array([0.6, 0.4])) == 0
    assert qmdp_action(q, np.array([0.6, 0.4])) == 1  # 0.6 < 1.2: QMDP weighs the values
    assert qmdp_action(q, np.array([0.8, 0.2])) == 0


def test_the_window_is_enforced():
    tr = BeliefTracker(confounded(0.8), window=2)
    tr.reset(0)
    for o in (1, 0, 1):
        tr.update(0, o)
    with pytest.raises(IndexError, match="outside the smoother's window"):
        tr.smoothed(0)
    assert tr.smoothed(1).shape == (2,)


class _Frozen(SmoothedQ):
    """Q never changes: every increment is summed instead (the backups' expectation)."""

    def __init__(self, *a, **kw):
        super().__init__(*a, **kw)
        self.total = np.zeros_like(self.Q)

    def _apply(self, dw):
        self.total = self.total + dw


def _expected_total(agent, depth: int, actions, prob=1.0):
    """E[total increment] over every observation sequence of ``depth`` more steps (the given
    actions), each weighted by its predictive probability under the agent's model."""
    if depth == 0:
        return prob * agent.total, [agent.total]
    p = agent.pomdp
    a = actions[0]
    pred = (agent.tracker.belief @ p.mdp.P[a]) @ p.Z  # P(o' | everything so far)
    mean, leaves = 0.0, []
    for o in range(p.n_obs):
        nxt = copy.deepcopy(agent)
        nxt._last.r = 1.0  # data the tracker does not read: the same on every branch
        nxt.tracker.update(a, o)
        nxt._last = _Rec(nxt.tracker.t, actions[1] if len(actions) > 1 else 0)
        nxt.t += 1
        nxt.schedule.step(nxt._last)
        m, lv = _expected_total(nxt, depth - 1, actions[1:], prob * pred[o])
        mean, leaves = mean + m, leaves + lv
    return mean, leaves


@pytest.mark.parametrize("mu", [0.5, 0.9])
def test_mu_smoothing_expected_backup_is_the_one_step_backup(mu):
    """Section 6.3: the smoothed posterior is a martingale and the belief-mode backup is linear in
    it, so over what is observed next the corrections average to zero: the mu-smoothed backups
    equal, in expectation, those of the one-step (k = 0) learner."""
    pomdp = confounded(0.7, switch=0.2)
    rng = np.random.default_rng(3)
    Q0 = rng.normal(size=(2, 2))
    agents = {}
    for name, cfg in {"mu": TabularConfig(smoothing="mu", mu=mu, state_mode="belief"),
                      "one_step": TabularConfig(k=0, state_mode="belief")}.items():  # fmt: skip
        ag = _Frozen(pomdp, cfg, np.random.default_rng(0))
        ag.Q[:] = Q0
        # a fixed history: o_0 = 0, then (a, o) = (0, 1), (1, 1)
        ag.tracker.reset(0)
        ag._last = _Rec(0, 0)
        ag.schedule.step(ag._last)
        for a, o, a2 in ((0, 1, 1), (1, 1, 0)):
            ag._last.r = 1.0
            ag.tracker.update(a, o)
            ag._last = _Rec(ag.tracker.t, a2)
            ag.t += 1
            ag.schedule.step(ag._last)
        ag.total[:] = 0.0  # from here on: what the coming observations make
        agents[name] = ag
    actions = [0, 1, 1, 0]
    (mean_mu, leaves_mu), (mean_one, leaves_one) = (
        _expected_total(agents[n], 4, actions) for n in ("mu", "one_step")
    )
    np.testing.assert_allclose(mean_mu, mean_one, atol=1e-12)
    # ... while on each observation sequence the corrections are not zero.
    assert max(np.abs(a - b).max() for a, b in zip(leaves_mu, leaves_one)) > 1e-3


def test_smoothed_q_with_k_0_is_q_learning_on_the_most_likely_state():
    pomdp = confounded(0.8)
    cfg = TabularConfig(k=0, alpha=0.3, alpha_tau=50.0, epsilon=0.3)
    agent = SmoothedQ(pomdp, cfg, np.random.default_rng(1))
    rng = np.random.default_rng(2)
    s, o = pomdp.reset(rng)
    actions, rewards = [agent.begin(o)], []
    beliefs = [agent.tracker.belief.copy()]
    for _ in range(300):
        r, s, o = pomdp.step(s, actions[-1], rng)
        actions.append(agent.observe(r, o))
        rewards.append(r)
        beliefs.append(agent.tracker.belief.copy())
    # Algorithm 2 written out: Q(mls b_t, a_t) += alpha_t (r_t + g max Q(mls b_{t+1}) - Q).
    Q = np.zeros((2, 2))
    for t in range(300):
        alpha = 0.3 * 50.0 / (50.0 + t + 1)
        s0, s1 = mls(beliefs[t]), mls(beliefs[t + 1])
        Q[s0, actions[t]] += alpha * (rewards[t] + 0.9 * Q[s1].max() - Q[s0, actions[t]])
    np.testing.assert_allclose(agent.Q, Q)
    # mu = 0 is the same learner.
    mu0 = SmoothedQ(pomdp, TabularConfig(smoothing="mu", mu=0.0, alpha=0.3, alpha_tau=50.0,
                                         epsilon=0.3), np.random.default_rng(1))  # fmt: skip
    run_continuing(pomdp, mu0, 300, np.random.default_rng(2))
    np.testing.assert_allclose(mu0.Q, Q)


def test_smoothing_brings_q_closer_to_q_star_on_the_confounded_problem():
    pomdp = confounded(0.8)
    q_star = pomdp.q_star()
    dist = {}
    for name, cfg in {"mls": TabularConfig(), "k2": TabularConfig(k=2)}.items():
        dist[name] = np.mean([
            run_continuing(pomdp, SmoothedQ(pomdp, cfg, np.random.default_rng(s)), 4000,
                           np.random.default_rng(100 + s), 4000, q_star)["max"][-1]
            for s in range(3)
        ])  # fmt: skip
    assert dist["k2"] < 0.75 * dist["mls"]
    exact = confounded(1.0)
    agent = SmoothedQ(exact, TabularConfig(k=2), np.random.default_rng(0))
    d = run_continuing(exact, agent, 3000, np.random.default_rng(1), 3000, exact.q_star())
    assert d["max"][-1] < 0.05


def test_sarsa_lambda_and_the_observation_tracker_learn_the_gridworld():
    g = biased_gridworld(1.0, "N")
    goal = gridworld_goal(g)
    for agent in (
        SarsaLambda(g, 0.9, np.random.default_rng(0), epsilon=0.2),
        SmoothedQ(
            g, TabularConfig(epsilon=0.2), np.random.default_rng(0), tracker=ObservationTracker(25)
        ),  # fmt: skip
    ):
        rng = np.random.default_rng(5)
        for _ in range(300):
            run_episode(g, agent, rng, goal)
        agent.learning = False
        ret = np.mean([run_episode(g, agent, rng, goal) for _ in range(100)])
        V = np.max(g.q_star(), axis=1)
        assert ret > 0.8 * np.mean(np.delete(V, goal))


def test_the_problems_models():
    for theta in (0.0, 0.5, 0.9, 1.0):
        c = confounded(theta)
        np.testing.assert_allclose(c.Z, theta * np.eye(2) + (1 - theta) / 2)
        a = random_amdp(25, theta, np.random.default_rng(0))
        assert a.n_states == 25 and a.Z.shape == (25, 25)
        assert np.all(a.R >= 0) and np.all(a.R <= 1)
        for pomdp in (c, a):
            np.testing.assert_allclose(pomdp.mdp.P.sum(axis=2), 1.0)
            np.testing.assert_allclose(pomdp.Z.sum(axis=1), 1.0)
    np.testing.assert_allclose(confounded(0.5).R, [[1, -1], [-1, 1]])
    for bias, (dr, dc) in zip(BIASES, [(-1, 0), (0, 1), (0, -1), (1, 0)]):
        g = biased_gridworld(0.7, bias)
        np.testing.assert_allclose(g.Z.sum(axis=1), 1.0)
        np.testing.assert_allclose(g.mdp.P.sum(axis=2), 1.0)
        s = 2 * 5 + 2  # the centre: the wrong reading is the neighbour towards the bias
        assert g.Z[s, s] == pytest.approx(0.7)
        assert g.Z[s, (2 + dr) * 5 + 2 + dc] == pytest.approx(0.3)
        goal = gridworld_goal(g)
        assert goal == 4 and np.all(g.mdp.P[:, goal, goal] == 1) and np.all(g.R[goal] == 0)
        assert g.R[9, 0] == pytest.approx(0.9)  # north from below the goal
        # two cells towards the bias, stopped at the edge: from the centre two away; from the
        # cell next to the edge, the edge; on the edge, itself
        g2 = biased_gridworld(0.7, bias, reach=2)
        np.testing.assert_allclose(g2.Z.sum(axis=1), 1.0)
        assert g2.Z[s, (2 + 2 * dr) * 5 + 2 + 2 * dc] == pytest.approx(0.3)
        near = (2 + dr) * 5 + 2 + dc
        edge = (2 + 2 * dr) * 5 + 2 + 2 * dc
        assert g2.Z[near, edge] == pytest.approx(0.3) and g2.Z[edge, edge] == pytest.approx(1.0)
    # Mountain car: one step from rest at the bottom, pushing right.
    (x, v), done = mc_step((-0.5, 0.0), 2)
    assert v == pytest.approx(0.001 - 0.0025 * np.cos(-1.5)) and x == pytest.approx(-0.5 + v)
    assert not done and mc_step((0.49, 0.07), 1)[1]
    assert mc_step((-1.2, -0.05), 0)[0] == (-1.2, 0.0)  # the left wall stops the car
    assert len(TileCoder().active((0.0, 0.0), 1)) == 8


def test_the_amdp_bound_holds_and_is_tight_in_its_worst_case():
    for theta in (0.0, 0.5, 0.9, 0.99, 1.0):
        bound = amdp_bound(theta, 0.9, 1.0)
        assert bound == pytest.approx((1 - theta) / ((1 - 0.9) * (1 - 0.9 * theta)))
        for seed in range(5):
            gap = observation_policy_gap(random_amdp(25, theta, np.random.default_rng(seed)))
            assert -1e-9 <= gap <= bound + 1e-9
    assert amdp_bound(1.0, 0.9, 1.0) == 0.0
    assert observation_policy_gap(random_amdp(25, 1.0, np.random.default_rng(0))) < 1e-9


def test_delayed_mountain_car_agents_agree_without_delay_and_differ_with_it():
    steps = {}
    for name, make in {
        "sarsa0": lambda d, r: DelayedSarsa(0.0, r),
        "mbs": lambda d, r: MBS(d, r),
        "mu": lambda d, r: MuSmoothedSarsa(d, 0.9, r),
    }.items():
        for d in (0, 3):
            rng = np.random.default_rng(7)
            agent = make(d, np.random.default_rng(8))
            steps[name, d] = [mc_episode(agent, d, rng, max_steps=3000) for _ in range(4)]
    # With no delay the estimate is the state: the three learners are one (Sarsa(0)).
    assert steps["sarsa0", 0] == steps["mbs", 0] == steps["mu", 0]
    assert steps["mbs", 3] != steps["sarsa0", 3] and steps["mu", 3] != steps["mbs", 3]


def test_algorithm_4_on_mountain_car_with_mu_0_is_sarsa_0_on_the_estimates():
    """TracesSarsa with mu = 0: each step's whole backup at once on the model's estimates, as
    mu-smoothing with mu = 0 (and Sarsa(0) itself without delay); with mu > 0 a learner of its
    own; on the 10 x 10 single tiling (the thesis' grid) and on 8 tilings."""
    for coder in (TileCoder(1, 10), TileCoder()):
        steps = {}
        for name, make in {
            "mu0": lambda d, r: MuSmoothedSarsa(d, 0.0, r, coder=coder),
            "alg4_0": lambda d, r: TracesSarsa(d, 0.0, r, coder=coder),
            "alg4_09": lambda d, r: TracesSarsa(d, 0.9, r, coder=coder),
            "sarsa0": lambda d, r: DelayedSarsa(0.0, r, coder=coder),
        }.items():
            for d in (0, 3):
                rng = np.random.default_rng(7)
                agent = make(d, np.random.default_rng(8))
                steps[name, d] = [mc_episode(agent, d, rng, max_steps=3000) for _ in range(3)]
        assert steps["alg4_0", 0] == steps["sarsa0", 0] == steps["mu0", 0]
        # Until an episode ends: then Algorithm 4 backs the last step up on the estimate it
        # acted on, mu-smoothing on the states the end reveals.
        assert steps["alg4_0", 3][:2] == steps["mu0", 3][:2]
        assert steps["alg4_09", 3] != steps["alg4_0", 3]
    with pytest.raises(ProblemError, match="mu=1.0 is out of range"):
        TracesSarsa(2, 1.0, np.random.default_rng(0))


def test_algorithm_4_has_a_fixed_point_where_two_alternating_actions_cancel_the_cost():
    """Hand-worked, Algorithm 4's update with one cell and two actions taken in turn (reward -1,
    no delay): a weight gets r - Q at its own visit at once and its (1 - mu) share of the next
    value, then a (1 - mu) mu share at the other action's step, so its changes between visits
    cancel the cost at L = r / ((1 - mu + mu^2) alpha mu (1 - mu)), H = L (1 - alpha mu (1 - mu)):
    for alpha 0.3, mu 0.5, -17.78 and -16.44. A greedy learner stuck at the valley's bottom of
    Delayed Mountain Car sits there (docs/smoothed_rl.md); Sarsa(0)'s would keep falling."""
    agent = TracesSarsa(0, 0.5, np.random.default_rng(0), coder=TileCoder(1, 10))
    s = (-0.52, 0.0)
    agent.state_estimate = lambda i: s  # the one cell, whatever the step
    left, right = (int(agent.coder.active(s, a)[0]) for a in (0, 2))
    for t in range(1, 3001):
        a = 0 if t % 2 else 2
        agent._learn((t, a, -1.0), s, 2 if a == 0 else 0)
    m = 0.5 * 0.5
    low = -1.0 / ((1 - 0.5 + 0.25) * 0.3 * m)
    assert low == pytest.approx(-17.778, abs=1e-3)
    w = sorted((agent.w[left], agent.w[right]))
    assert w == pytest.approx([low, low * (1 - 0.3 * m)], abs=1e-5)


def test_mu_smoothing_with_an_eligibility_trace_is_sarsa_lambda_without_delay():
    """The first backups along a replacing eligibility trace: with no delay (no corrections)
    Sarsa(0.9) step for step; with a delay, and with smaller corrections, learners of their own."""
    steps = {}
    for name, make in {
        "sarsa09": lambda d, r: DelayedSarsa(0.9, r),
        "mu_lam": lambda d, r: MuSmoothedSarsa(d, 0.9, r, lam=0.9),
        "mu": lambda d, r: MuSmoothedSarsa(d, 0.9, r),
        "mu_lam_c": lambda d, r: MuSmoothedSarsa(d, 0.9, r, lam=0.9, correction_step=0.3),
    }.items():
        for d in (0, 3):
            rng = np.random.default_rng(7)
            agent = make(d, np.random.default_rng(8))
            steps[name, d] = [mc_episode(agent, d, rng, max_steps=3000) for _ in range(3)]
    assert steps["mu_lam", 0] == steps["sarsa09", 0] == steps["mu_lam_c", 0]
    assert steps["mu_lam", 3] != steps["mu", 3] and steps["mu_lam_c", 3] != steps["mu_lam", 3]
    with pytest.raises(ProblemError, match="correction_step=0 is out of range"):
        MuSmoothedSarsa(2, 0.9, np.random.default_rng(0), correction_step=0)


def test_the_schedules_make_every_backup_once_on_the_final_estimates():
    """KSmoothing and MuSmoothing on a hand-made sequence of estimates (the increment is the sum
    of the two states' estimates; the terminal one, its state's alone)."""
    est = {(0, 0): 1.0, (0, 1): 2.0, (0, 2): 3.0, (1, 0): 5.0, (1, 1): 7.0}

    def estimate(step, lag):
        i = step.data
        return est.get((i, min(lag, 2 if i == 0 else 1)))

    made = []
    learner = Learner(estimate, lambda s, e, n, ne: (np.array([e + (ne or 0.0)]), 0.0),
                      lambda dw: made.append(float(dw[0])))  # fmt: skip
    mu = 0.5
    sch = MuSmoothing(learner, mu, tol=0.01)
    sch.step(0)
    sch.step(1)
    sch.end()
    # 0 -> 1: at step 1 its lag-0 backup, 1 + 5 = 6; the end (one step later) corrects it to the
    # final estimates, 3 + 7 = 10, by its trace mu: the mixture (1 - mu) 6 + mu 10. Then the
    # terminal step 1 on its final estimate, 7.
    assert made == [6.0, mu * (10.0 - 6.0), 7.0]
    assert sum(made[:2]) == pytest.approx((1 - mu) * 6.0 + mu * 10.0)
    k = KSmoothing(Learner(estimate, learner.increment, learner.apply), 1)
    made.clear()
    k.step(0)
    k.step(1)
    k.end()
    assert made == [2.0 + 7.0, 7.0]  # lag-1 estimates; the last (terminal) on its own


def test_bad_problem_parameters_are_refused_with_the_reason():
    with pytest.raises(ProblemError, match=r"theta=1.5 is out of range \[0, 1\]"):
        confounded(1.5)
    with pytest.raises(ProblemError, match=r"theta=-0.1 is out of range \[0, 1\]"):
        random_amdp(25, -0.1, np.random.default_rng(0))
    with pytest.raises(ProblemError, match="bias='Q': expected one of N, E, W, S"):
        biased_gridworld(0.7, "Q")
    with pytest.raises(ProblemError, match="delay=-1: must be an integer >= 0"):
        MBS(-1, np.random.default_rng(0))
    with pytest.raises(ProblemError, match="delay=-2: must be an integer >= 0"):
        mc_episode(DelayedSarsa(0.0, np.random.default_rng(0)), -2, np.random.default_rng(0))
    with pytest.raises(ProblemError, match="k=-1: the delay must be an integer >= 0"):
        TabularConfig(k=-1)
    with pytest.raises(ProblemError, match=r"mu=1.0 is out of range \[0, 1\)"):
        TabularConfig(smoothing="mu", mu=1.0)
    with pytest.raises(ValueError, match=r"mu=1.2 is out of range \[0, 1\)"):
        MuSmoothing(Learner(None, None, None), 1.2)
    with pytest.raises(ProblemError, match="gamma=1.0 is out of range"):
        confounded(0.9, gamma=1.0)


def test_bayes_update_of_an_impossible_observation_is_uniform():
    p = confounded(1.0)
    np.testing.assert_allclose(bayes_update(p, np.array([1.0, 0.0]), 0, 1), [0.0, 1.0])


def test_mu_smoothed_sarsa_is_sarsa_where_the_state_is_known_and_differs_where_it_is_not():
    """Algorithm 4 with the Sarsa target: on an MDP (theta = 1) no estimate ever changes and it is
    one-step Sarsa; with a noisy sensor its corrections change the table."""
    q = {}
    for theta in (1.0, 0.8):
        arms = {"sarsa": TabularConfig(k=0, target="sarsa"),
                "mu": TabularConfig(smoothing="mu", mu=0.9, target="sarsa")}  # fmt: skip
        for name, cfg in arms.items():
            pomdp = confounded(theta)
            agent = SmoothedQ(pomdp, cfg, np.random.default_rng(3))
            run_continuing(pomdp, agent, 2000, np.random.default_rng(4))
            q[theta, name] = agent.Q
            if name == "mu":
                assert (agent.schedule.corrections == 0) == (theta == 1.0)
    np.testing.assert_allclose(q[1.0, "mu"], q[1.0, "sarsa"])
    assert not np.allclose(q[0.8, "mu"], q[0.8, "sarsa"])


class _ScriptedTracker:
    """Observations taken for the state, and smoothed estimates the test sets (``est``)."""

    def __init__(self):
        self.est, self.first = {}, 0

    def reset(self, o0):
        self.t, self.obs = 0, [o0]
        return np.eye(2)[o0]

    def update(self, a, o):
        self.t += 1
        self.obs.append(o)
        return np.eye(2)[o]

    def mls_at(self, j):
        return self.est.get(j, self.obs[j])


def test_algorithm_4_as_written_on_a_case_worked_by_hand():
    """Section 6.3's variability traces, gamma 0.5, mu 0.5, alpha 1, Q = (2, 4) at the start: the
    reward part at once, the next state's value in (1 - mu) mu^k parts on its estimate at each
    step (the estimate of s_1 revised from 1 to 0 after step 1), the revisit's truncation (eq.
    6.3) and the closing at the end."""
    from types import SimpleNamespace

    pomdp = SimpleNamespace(n_states=2, n_actions=1, mdp=SimpleNamespace(gamma=0.5))
    tr = _ScriptedTracker()
    agent = TracesQ(pomdp, 0.5, np.random.default_rng(0), alpha=1.0, alpha_tau=1e18,
                    epsilon=0.0, tol=0.01, tracker=tr)  # fmt: skip
    agent.Q[:] = [[2.0], [4.0]]
    agent.begin(0)
    agent.observe(1.0, 1)  # (0, x): 1 - 2 + 0.5 * 0.5 * Q(1) = 0
    np.testing.assert_allclose(agent.Q[:, 0], [2.0, 4.0])
    tr.est[1] = 0  # s_1 smoothed: 0, not 1
    agent.observe(0.0, 1)  # (0, x): + 0.5 * 0.25 * Q(0); (1, x): 0 - 4 + 0.25 * Q(1)
    np.testing.assert_allclose(agent.Q[:, 0], [2.25, 1.0])
    agent.end(2.0)  # (1, x) revisited: + 0.5 * 0.5 * Q(1) + 2 - 1; (0, x): 0.0625 + 0.0625 of Q(0)
    np.testing.assert_allclose(agent.Q[:, 0], [2.25 + 0.125 * 2.25, 1.0 + 1.25])
    assert agent.traces == {}


def test_algorithm_4_with_mu_0_is_q_learning_on_the_filtered_most_likely_state():
    pomdp = confounded(0.8)
    q_learning = SmoothedQ(pomdp, TabularConfig(k=0, alpha=0.3, alpha_tau=50.0, epsilon=0.3),
                           np.random.default_rng(1))  # fmt: skip
    traces = TracesQ(pomdp, 0.0, np.random.default_rng(1), alpha=0.3, alpha_tau=50.0,
                     epsilon=0.3)  # fmt: skip
    for agent in (q_learning, traces):
        run_continuing(pomdp, agent, 300, np.random.default_rng(2))
    np.testing.assert_allclose(traces.Q, q_learning.Q)
    with pytest.raises(ProblemError, match="mu=1.0 is out of range"):
        TracesQ(pomdp, 1.0, np.random.default_rng(0))
