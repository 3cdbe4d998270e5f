"""The parameters of policy_node (each with its range; read-only) and the config they are read
into once: a PolicySpec (errand.policy.spec) and the node's own settings."""

from __future__ import annotations

from dataclasses import dataclass

from errand.policy.ahead import PLANNERS, AheadConfig
from errand.policy.core import Reward, ShapedReward
from errand.policy.guided import GuidedConfig
from errand.policy.manual import ManualConfig
from errand.policy.pouct import ROLLOUTS, PouctConfig
from errand.policy.rollout import RolloutConfig
from errand.policy.sarsa import SarsaConfig
from errand.policy.spec import PolicySpec, RewardSpec

from errand_ros.params.descriptors import Param, ParameterError, build, check_fields

#: PouctConfig field -> parameter (its own cost_per_s is the reward's); the rollout planner's
#: model is POUCT's, so these set its terms too.
POUCT_PARAMS = {f: f"pouct.{f}" for f in PouctConfig.__dataclass_fields__
                if f not in ("cost_per_s", "rollout")}  # fmt: skip
#: RolloutConfig field -> parameter.
ROLLOUT_PARAMS = {f: f"rollout.{f}" for f in RolloutConfig.__dataclass_fields__}
#: GuidedConfig field -> parameter (the guided planner's search is set by pouct.*).
GUIDED_PARAMS = {f: f"guided.{f}" for f in GuidedConfig.__dataclass_fields__}
#: AheadConfig field -> parameter.
AHEAD_PARAMS = {f: f"ahead.{f}" for f in AheadConfig.__dataclass_fields__}

PARAMS = [
    Param(
        "policy",
        "manual",
        "the policy that decides (manual: thesis 7.5.2; sarsa: Smoothed Sarsa, learned weights; "
        "pouct: POUCT planning on the tracker's beliefs; rollout: the rollout planner over the "
        "manual policy, in POUCT's model; guided: POUCT with the learned Q of weights as its "
        "root's action prior)",
        choices=("manual", "sarsa", "pouct", "rollout", "guided"),
    ),
    Param("weights", "", "sarsa, guided: the weights file (config/policy/*.yaml)"),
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
        "seed",
        0,
        "sarsa: seed of the exploration draws; pouct, rollout, guided: of their particles",
        (0, 2**31 - 1),
    ),  # fmt: skip
    *(Param.from_field(PouctConfig, f, n) for f, n in POUCT_PARAMS.items()),
    Param("pouct.rollout", "manual", "pouct: the rollouts' policy", choices=ROLLOUTS),
    *(Param.from_field(RolloutConfig, f, n) for f, n in ROLLOUT_PARAMS.items()),
    *(Param.from_field(GuidedConfig, f, n) for f, n in GUIDED_PARAMS.items()),
    Param(
        "ahead.enabled",
        False,
        "pouct, rollout, guided: plan the next decision while the command runs, for its likeliest "
        "outcomes, and re-check the plan when it ends",
    ),  # fmt: skip
    *(Param.from_field(AheadConfig, f, n) for f, n in AHEAD_PARAMS.items() if f != "enabled"),
    Param("believe", 0.5, "manual: pick up / deliver where P(entity in r) >= this", (0.01, 1.0)),
    Param(
        "move_s",
        60.0,
        "manual: MOVE_TO duration when the entity is not believed there, s",
        (1.0, 3600.0),
    ),  # fmt: skip
    Param.from_field(RewardSpec, "cost_per_s"),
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
    Param.from_field(RewardSpec, "scale", "shaped_reward.scale"),
    Param("decide_period_s", 0.5, "while idle, look for work this often, sim s", (0.05, 60.0)),
]


@dataclass(frozen=True)
class PolicyNodeConfig:
    """policy_node's parameters (``PARAMS``), read once: the policy (a PolicySpec), where
    online-learned weights go, how often an idle node looks for work, the weights file's own
    record (``trained``: saved again with the weights learned online) and the reward the spec
    names, built (its shaped-reward file read once)."""

    spec: PolicySpec
    weights_out: str
    decide_period_s: float
    trained: dict
    reward: Reward

    def __post_init__(self):
        check_fields(self, PARAMS)


def config_from(p: dict) -> PolicyNodeConfig:
    """The node's config of the declared parameters ``p``, validated by the core's own checks
    (PolicySpec, RewardSpec, SarsaConfig, PouctConfig, ManualConfig); a bad value raises
    ParameterError naming the parameter. The weights file's state mode, Q form and act_min
    complete the learner's settings (``state_mode`` '' takes the file's)."""
    from errand.mdp import MDPError
    from errand.policy.weights import WeightsError, load_weights

    try:
        shaped = ShapedReward(**{e: p[f"shaped_reward.{e}"]
                                 for e in ShapedReward.__dataclass_fields__})  # fmt: skip
        reward = build(RewardSpec, p, {"cost_per_s": "cost_per_s", "scale": "shaped_reward.scale",
                                       "file": "shaped_reward.file"}, shaped=shaped)  # fmt: skip
        try:
            built = reward.build()
        except (MDPError, OSError) as exc:
            raise ValueError(f"parameter 'shaped_reward.file': {exc}") from None
        sarsa, trained = None, {}
        if p["policy"] in ("sarsa", "guided"):
            if not p["weights"]:
                raise ValueError(f"parameter 'weights' is empty: policy {p['policy']} needs a "
                                 "file")  # fmt: skip
            _, trained = load_weights(p["weights"])
            mode = p["state_mode"] or trained.get("state_mode") or "most_likely"
            sarsa = build(SarsaConfig, {**p, "state_mode": mode}, q_form=trained["q_form"],
                          act_min=float(trained.get("act_min", 0.0)))  # fmt: skip
        # the chosen kind's settings (another kind's parameters are not read)
        pouct, rollout, manual = PouctConfig(), RolloutConfig(), ManualConfig()
        guided, ahead = GuidedConfig(), AheadConfig()
        if p["ahead.enabled"]:
            if p["policy"] not in PLANNERS:
                raise ValueError(
                    f"parameter 'ahead.enabled' = true: policy {p['policy']} does not plan "
                    f"(thinking ahead is for {', '.join(PLANNERS)})"
                )
            ahead = build(AheadConfig, p, AHEAD_PARAMS)
        if p["policy"] in ("pouct", "rollout", "guided"):
            pouct = build(PouctConfig, p, {**POUCT_PARAMS, "rollout": "pouct.rollout"})
        if p["policy"] == "rollout":
            rollout = build(RolloutConfig, p, ROLLOUT_PARAMS)
        elif p["policy"] == "guided":
            guided = build(GuidedConfig, p, GUIDED_PARAMS)
        elif p["policy"] == "manual":
            manual = build(ManualConfig, p)
        spec = PolicySpec(
            p["policy"], weights=p["weights"], sarsa=sarsa, epsilon=p["epsilon"],
            learning=p["learning"], pouct=pouct, rollout=rollout, guided=guided, manual=manual,
            reward=reward, seed=p["seed"], ahead=ahead,
        )  # fmt: skip
        return PolicyNodeConfig(spec, p["weights_out"], p["decide_period_s"], trained, built)
    except WeightsError as exc:
        raise ParameterError(f"parameter 'weights': {exc}") from None
    except ValueError as exc:
        raise ParameterError(str(exc)) from None


def shaped_reward_warning(reward, region_names) -> str:
    """Why the shaped reward file fits the office badly ("" when it fits)."""
    sr = reward.state_reward
    missing = sr.missing_regions(region_names) if sr is not None else []
    if not missing:
        return ""
    return (f"shaped reward {sr.source} has no state for {len(missing)} of the office's "
            f"{len(region_names)} regions ({', '.join(missing[:3])}...): they earn 0")  # fmt: skip
