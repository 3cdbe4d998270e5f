"""``./errand train birl|brs --task delivery``: the robot's delivery task for the reward trainers.

The abstract MDP (``errand.rewards.task_mdp``) is built from ``--office``. BIRL's demonstrations
are, in this order of preference: ``--demos FILE`` (the MDP file format's demonstrations, in the
abstract states' names), ``--bag BAG`` (each ``/policy/decision`` of a recorded run, with the
robot's ``/odom`` at the decision's odom stamp and the bag's ``/office``), or ``--episodes N``
headless episodes of ``--from-policy`` (manual, or sarsa with ``--weights``) on seeded generated
scenarios of the office (``--demo-seed``). The trained reward goes to
``config/rewards/delivery_WHAT.yaml`` unless ``--out`` says otherwise.
"""

from __future__ import annotations

import numpy as np
from errand.mdp import MDPError, load_demos
from errand.policy import PUT_DOWN
from errand.policy.spec import PolicySpec, make_policy
from errand.rewards.task_mdp import DONE, abstract_action, abstract_state, delivery_mdp

from .episode import load_office_named, make_episode, run_episode


class Recording:
    """A policy that notes (abstract state, abstract action) for each of its decisions."""

    def __init__(self, inner):
        self.inner = inner
        self.pairs: list[tuple[str, str]] = []

    def __getattr__(self, name):
        return getattr(self.inner, name)

    def decide(self, state, reward=0.0, elapsed_s=0.0):
        d = self.inner.decide(state, reward, elapsed_s)
        if d is not None:
            self.pairs.append((abstract_state(state), abstract_action(state, d.chosen)))
        return d


def episode_pairs(office_name: str, spec: PolicySpec, episodes: int, seed: int,
                  sizes=(2, 3, 4)) -> list[tuple[str, str]]:  # fmt: skip
    """The (state, action) pairs of ``episodes`` headless episodes of the policy ``spec``."""
    pairs = []
    for i in range(episodes):
        rng = np.random.default_rng([seed, i, 10])
        n = int(sizes[int(rng.integers(len(sizes)))])
        episode = make_episode(office_name, seed=int(rng.integers(1_000_000)), n_tasks=n)
        draws = None if spec.kind == "manual" else rng.spawn(1)[0]
        policy = Recording(make_policy(spec, episode.context, rng=draws))
        run_episode(episode, policy, rng=rng, particles=300, time_limit_s=1800.0,
                    reward=spec.reward.build())  # fmt: skip
        pairs += policy.pairs
    return pairs


def bag_pairs(path, decode) -> list[tuple[str, str]]:
    """The (state, action) pairs of a recorded run's /policy/decision messages; ``decode(type,
    data)`` deserialises a message (errand_ros gives it: the lab imports no ROS)."""
    from types import SimpleNamespace

    from errand.bags import iter_messages
    from errand.policy.core import Action

    names, means, odom, decisions = None, None, {}, []
    for topic, ty, data, _, _ in iter_messages(path, {"/office", "/odom", "/policy/decision"}):
        msg = decode(ty, data)
        if topic == "/office" and names is None:
            names = tuple(r.name for r in msg.regions)
            means = np.array([[r.mean_x, r.mean_y] for r in msg.regions])
        elif topic == "/odom":
            st = msg.header.stamp
            odom[(st.sec, st.nanosec)] = np.array([msg.pose.pose.position.x,
                                                   msg.pose.pose.position.y])  # fmt: skip
        else:
            decisions.append(msg)
    if names is None:
        raise MDPError(f"{path}: /office: not in the bag")
    pairs = []
    for d in decisions:
        xy = odom.get((d.odom_stamp.sec, d.odom_stamp.nanosec))
        if xy is None or d.chosen.type == PUT_DOWN:  # a put-down is the agent's, no policy's
            continue
        state = SimpleNamespace(robot_xy=xy, region_names=names, region_means=means,
                                held=tuple(d.held), tasks=())  # fmt: skip
        stage = "carry" if d.held else "seek"
        region = abstract_state(state).split("/")[0]
        c = d.chosen
        action = Action(int(c.type), c.region, c.object_id, c.person_id)
        pairs.append((f"{region}/{stage}", abstract_action(state, action)))
    if not pairs:
        raise MDPError(f"{path}: /policy/decision: no decision with its /odom in the bag")
    return pairs


class DeliveryTask:
    """The delivery task for ``--task delivery``; ``decode`` (type, data) -> message reads a
    bag's messages for ``--bag`` (None: bags cannot be read, as without ROS)."""

    name = "delivery"

    def __init__(self, decode=None):
        self.decode = decode

    @staticmethod
    def add_arguments(p, what: str) -> None:
        g = p.add_argument_group("--task delivery")
        g.add_argument("--office", default="default",
                       help="office name (config/offices) or an office file")  # fmt: skip
        if what == "birl":
            g.add_argument("--bag", help="demonstrations: a recorded run's /policy/decision")
            g.add_argument("--episodes", type=int, default=20,
                           help="demonstrations: headless episodes of --from-policy")  # fmt: skip
            g.add_argument(
                "--from-policy",
                default="manual",
                choices=("manual", "sarsa"),
                help="demonstrations: the policy of the headless episodes",
            )
            g.add_argument("--weights", default="config/policy/learned.yaml",
                           help="--from-policy sarsa: its weights")  # fmt: skip
            g.add_argument(
                "--demo-seed",
                type=int,
                default=0,
                help="demonstrations: seed of the headless episodes",
            )

    @staticmethod
    def mdp(a):
        try:
            office = load_office_named(a.office)
        except Exception as exc:  # noqa: BLE001  (the office loader's own error says why)
            raise MDPError(f"--office {a.office}: {exc}") from None
        return delivery_mdp(office)

    def demos(self, a, mdp) -> np.ndarray:
        if a.demos:
            return load_demos(a.demos, mdp)
        if a.bag:
            from errand.bags import BagError

            if self.decode is None:
                raise MDPError("--bag needs the ROS message types: run it as ./errand train")
            try:
                pairs = bag_pairs(a.bag, self.decode)
            except BagError as exc:
                raise MDPError(f"--bag: {exc}") from None
            source = f"--bag {a.bag}"
        else:
            if a.episodes < 1:
                raise MDPError(f"--episodes {a.episodes}: must be >= 1")
            spec = PolicySpec(a.from_policy, weights=a.weights if a.from_policy == "sarsa" else "")
            if spec.kind == "sarsa":
                from errand.policy.weights import load_weights

                load_weights(spec.weights)  # a bad file is refused before any episode
            pairs = episode_pairs(a.office, spec, a.episodes, a.demo_seed)
            source = f"{a.episodes} episodes of the {a.from_policy} policy"
        si = {s: i for i, s in enumerate(mdp.states)}
        ai = {x: i for i, x in enumerate(mdp.actions)}
        bad = [p for p in pairs if p[0] not in si or p[1] not in ai]
        if bad:
            raise MDPError(f"{source}: {bad[0]} is not a state and action of --office {a.office}")
        print(f"{len(pairs)} demonstrations from {source}")
        return np.array([(si[s], ai[x]) for s, x in pairs if s != DONE])

    @staticmethod
    def default_out(what: str) -> str:
        return f"config/rewards/delivery_{what}.yaml"


def tasks(decode=None) -> dict:
    """The robot's tasks for ``--task`` (``decode`` reads bags; see :class:`DeliveryTask`)."""
    return {"delivery": DeliveryTask(decode)}
