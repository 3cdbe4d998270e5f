"""The parameters of policy_node (each with its range; read-only), and the reward and policy they
define."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from errand.policy.pouct import ROLLOUTS, PouctConfig
from errand_ros.params import Param, ParameterError, build

#: PouctConfig field -> parameter (its own cost_per_s is the reward's).
POUCT_PARAMS = {f: f"pouct.{f}" for f in PouctConfig.__dataclass_fields__
                if f not in ("cost_per_s", "rollout")}  # fmt: skip

PARAMS = [
    Param(
        "policy",
        "manual",
        "the policy that decides (manual: thesis 7.5.2; sarsa: Smoothed Sarsa, learned weights; "
        "pouct: POUCT planning on the tracker's beliefs)",
        choices=("manual", "sarsa", "pouct"),
    ),
    Param("weights", "", "sarsa: the weights file (config/policy/*.yaml)"),
    Param("weights_out", "", "sarsa, learning: saved here on shutdown ('' = WEIGHTS.online.yaml)"),
    Param("learning", False, "sarsa: keep learning online (Smoothed Sarsa backups)"),
    Param(
        "smoothing",
        "k",
        "sarsa, learning: k (Algorithm 3: backups delayed k decisions) or mu (Algorithm 4: "
        "mu-smoothing with variability traces)",
        choices=("k", "mu"),
    ),  # fmt: skip
    Param("k", 2, "sarsa: backup delay, decisions (0 = plain Sarsa)", (0, 50)),
    Param("mu", 0.9, "sarsa, smoothing mu: the traces' decay", (0.0, 1.0), open=(False, True)),
    Param("alpha", 0.05, "sarsa: step size (normalised LMS)", (0.0, 1.0), open=(True, False)),
    Param("gamma", 0.995, "sarsa: discount per sim second", (0.0, 1.0), open=(True, False)),
    Param("epsilon", 0.0, "sarsa: exploration probability", (0.0, 1.0)),
    Param(
        "state_mode",
        "",
        "sarsa: the belief Q reads and backs up on (most_likely: every entity certain of its "
        "most likely region; belief: the marginals); '' = the weights file's trained.state_mode "
        "(most_likely when it names none)",
        choices=("", "most_likely", "belief"),
    ),  # fmt: skip
    Param(
        "seed", 0, "sarsa: seed of the exploration draws; pouct: of its particles", (0, 2**31 - 1)
    ),
    *(Param.from_field(PouctConfig, f, n) for f, n in POUCT_PARAMS.items()),
    Param("pouct.rollout", "manual", "pouct: the rollouts' policy", choices=ROLLOUTS),
    Param("believe", 0.5, "manual: pick up / deliver where P(entity in r) >= this", (0.01, 1.0)),
    Param(
        "move_s",
        60.0,
        "manual: MOVE_TO duration when the entity is not believed there, s",
        (1.0, 3600.0),
    ),  # fmt: skip
    Param("cost_per_s", 1.0, "reward: cost per sim second", (0.0, 1e6)),
    *(
        Param(f"shaped_reward.{e}", 0.0, f"shaped reward on each '{e}' event", (-1e6, 1e6))
        for e in ("picked_up", "delivered", "failed", "timed_out")
    ),
    Param(
        "shaped_reward.file",
        "",
        "a trained reward over the task's abstract states (config/rewards/*.yaml), earned at each "
        "decision ('' = none)",
    ),  # fmt: skip
    Param("shaped_reward.scale", 1.0, "shaped_reward.file's reward times this", (-1e6, 1e6)),
    Param("decide_period_s", 0.5, "while idle, look for work this often, sim s", (0.05, 60.0)),
]


def reward_from(p: dict):
    """The policy's :class:`errand.policy.Reward` from the parameters: the cost per second, the
    event terms (``shaped_reward.<event>``) and the trained reward of ``shaped_reward.file``. A
    bad file raises ValueError naming the parameter."""
    from errand.policy import Reward, ShapedReward
    from errand.rewards.task_mdp import StateReward
    from errand.mdp import MDPError

    shaped = ShapedReward(
        **{e: p[f"shaped_reward.{e}"] for e in ShapedReward.__dataclass_fields__}
    )
    state_reward = None
    if p["shaped_reward.file"]:
        try:
            state_reward = StateReward.load(p["shaped_reward.file"], p["shaped_reward.scale"])
        except (MDPError, OSError) as exc:
            raise ValueError(f"parameter 'shaped_reward.file': {exc}") from None
    return Reward(p["cost_per_s"], shaped, state_reward)


@dataclass
class PolicySetup:
    """What policy_node decides with: the reward, and the policy (None for sarsa until /office
    gives the geometry: :func:`sarsa_for`), its weights and learner settings."""

    reward: object
    policy: object = None
    weights: object = None
    trained: dict = field(default_factory=dict)
    sarsa: object = None
    pouct: object = None


def setup_from(p: dict) -> PolicySetup:
    """The reward and policy of the parameters ``p``; a bad value raises ParameterError naming
    the parameter."""
    from errand.policy import POLICIES
    from errand.policy.sarsa import SarsaConfig
    from errand.policy.weights import WeightsError, load_weights

    try:
        out = PolicySetup(reward_from(p))
        if p["policy"] == "sarsa":
            if not p["weights"]:
                raise ValueError("parameter 'weights' is empty: policy sarsa needs a file")
            out.weights, out.trained = load_weights(p["weights"])
            mode = p["state_mode"] or out.trained.get("state_mode") or "most_likely"
            out.sarsa = build(SarsaConfig, {**p, "state_mode": mode}, q_form=out.trained["q_form"],
                              act_min=float(out.trained.get("act_min", 0.0)))  # fmt: skip
        elif p["policy"] == "pouct":
            fields = {**POUCT_PARAMS, "cost_per_s": "cost_per_s", "rollout": "pouct.rollout"}
            out.pouct = build(PouctConfig, p, fields)
        else:
            out.policy = POLICIES[p["policy"]](believe=p["believe"], move_s=p["move_s"])
    except WeightsError as exc:
        raise ParameterError(f"parameter 'weights': {exc}") from None
    except ValueError as exc:
        raise ParameterError(str(exc)) from None
    return out


def policy_for_office(setup: PolicySetup, p: dict, office, smoothed):
    """The policy that waited for /office (``office``, an OfficeMap): the learned one on the
    office's geometry (``smoothed`` gives it smoothed beliefs), or POUCT on the geometry and the
    people's region transition models; and a line that says which."""
    from errand.policy.pouct import PouctPolicy
    from errand.policy.sarsa import SarsaPolicy
    from errand_ros.msg_office import office_geometry, tracking_models_from_msg

    rng = np.random.default_rng(p["seed"])
    if setup.pouct is not None:
        _, priors = tracking_models_from_msg(office)
        kinds = {e.id: e.kind for e in office.entities}
        people = {e.id: e for e in priors if kinds[e.id] == 1}
        c = setup.pouct
        budget = f"{c.num_sims} simulations" if c.num_sims > 0 else f"{c.planning_time_s} s"
        # each decision's draws from (seed, its index): a restart or a headless run alike
        return PouctPolicy(office_geometry(office), people, c, rng=rng, seed=p["seed"]), (
            f"pouct: {budget} a decision, depth {c.max_depth}, {c.rollout} rollouts"
        )
    policy = SarsaPolicy(
        office_geometry(office), setup.weights, setup.sarsa, epsilon=p["epsilon"],
        learning=p["learning"], rng=rng, smoothed=smoothed,
    )  # fmt: skip
    how = f"k {p['k']}" if p["smoothing"] == "k" else f"mu {p['mu']}"
    return policy, (f"sarsa: weights {p['weights']}, state {setup.sarsa.state_mode}, "
                    f"Q {setup.sarsa.q_form}, "
                    f"learning {p['learning']}, smoothing {how}")  # fmt: skip


def shaped_reward_warning(reward, region_names) -> str:
    """Why the shaped reward file fits the office badly ("" when it fits)."""
    sr = reward.state_reward
    missing = sr.missing_regions(region_names) if sr is not None else []
    if not missing:
        return ""
    return (f"shaped reward {sr.source} has no state for {len(missing)} of the office's "
            f"{len(region_names)} regions ({', '.join(missing[:3])}...): they earn 0")  # fmt: skip
