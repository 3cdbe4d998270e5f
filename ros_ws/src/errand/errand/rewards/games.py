"""The adventure games of thesis 4.4 (after Ramachandran 2007, "Using Common Sense for Decision
Making in an Adventure Game"): small worlds of named binary features, as tabular MDPs.

A game is a set of state variables, a start assignment, and STRIPS-like actions (preconditions,
effects, a success probability; a failed or inapplicable action leaves the state as it is). The
MDP holds every state reachable from the start; the goal states are absorbing and the only ones
with reward (1). Each state's features are the game's named binary predicates (``has_ladder``,
``at_garden``, ...), and each feature names the concept a knowledge base knows it by (``ladder``,
``garden``): :mod:`errand.rewards.knowledge` turns the goal's related concepts into a prior over
rewards.

- **Banana game.** The agent, hungry, in the house; a banana hangs from a tree in the garden, a
  ladder lies in the shed. Fetch the ladder, carry it to the garden, set it under the tree, climb
  it, pick the banana, eat it. Distractors: an umbrella, a book, the television.
- **Flashlight game.** The agent in a dark cellar; the key to the locked door can only be found
  with light. Take the flashlight from the shelf, the batteries from the drawer, load them, switch
  it on, search for the key, unlock the door, leave. Distractors: a radio, a blanket, a box of
  old photos.

Both have the same size and shape of problem: a chain of sub-goals the reward says nothing about
until the end, in a state space the distractors multiply by 8.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..mdp import MDP


@dataclass(frozen=True)
class Act:
    name: str
    pre: dict  # variable -> required value
    eff: dict  # variable -> new value
    p: float = 0.9  # success probability


@dataclass(frozen=True)
class Game:
    name: str
    start: dict  # variable -> value
    actions: tuple[Act, ...]
    goal: dict  # variable -> value (absorbing, reward 1)
    features: dict  # feature name -> ((variable, value), concept)
    goal_concept: str


def _loc_moves(places, pre=None, p=0.9) -> tuple[Act, ...]:
    return tuple(Act(f"go_{x}", dict(pre or {}), {"at": x}, p) for x in places)


def _toggles(items) -> tuple[Act, ...]:
    """Distractor actions: take/drop an item, switch a device -- each flips one variable."""
    out = []
    for var, (on, off) in items.items():
        out.append(Act(f"{on}", {var: False}, {var: True}))
        out.append(Act(f"{off}", {var: True}, {var: False}))
    return tuple(out)


BANANA = Game(
    name="banana",
    start={
        "at": "house",
        "ladder": "shed",
        "on_ladder": False,
        "banana": "tree",
        "umbrella": False,
        "book": False,
        "tv": False,
    },  # fmt: skip
    actions=_loc_moves(("house", "shed", "garden"), pre={"on_ladder": False})  # not from it
    + (
        Act("take_ladder", {"at": "shed", "ladder": "shed"}, {"ladder": "held"}),
        Act("place_ladder", {"at": "garden", "ladder": "held"}, {"ladder": "tree"}),
        Act("climb", {"at": "garden", "ladder": "tree", "on_ladder": False}, {"on_ladder": True}),
        Act("climb_down", {"on_ladder": True}, {"on_ladder": False}),
        Act("pick_banana", {"on_ladder": True, "banana": "tree"}, {"banana": "held"}),
        Act("eat", {"banana": "held"}, {"banana": "eaten"}),
    )
    + _toggles(
        {
            "umbrella": ("take_umbrella", "drop_umbrella"),
            "book": ("take_book", "drop_book"),
            "tv": ("tv_on", "tv_off"),
        }
    ),  # fmt: skip
    goal={"banana": "eaten"},
    features={
        "at_house": (("at", "house"), "house"),
        "at_shed": (("at", "shed"), "shed"),
        "at_garden": (("at", "garden"), "garden"),
        "has_ladder": (("ladder", "held"), "ladder"),
        "ladder_at_tree": (("ladder", "tree"), "tree"),
        "on_ladder": (("on_ladder", True), "climb"),
        "has_banana": (("banana", "held"), "banana"),
        "ate_banana": (("banana", "eaten"), "eat"),
        "has_umbrella": (("umbrella", True), "umbrella"),
        "has_book": (("book", True), "book"),
        "tv_on": (("tv", True), "television"),
    },
    goal_concept="eat banana",
)

FLASHLIGHT = Game(
    name="flashlight",
    start={
        "at": "cellar",
        "flashlight": "shelf",
        "batteries": "drawer",
        "light": False,
        "key": "hidden",
        "door": "locked",
        "radio": False,
        "blanket": False,
        "photos": False,
    },  # fmt: skip
    actions=_loc_moves(("cellar", "stairs"))
    + (
        Act("take_flashlight", {"at": "cellar", "flashlight": "shelf"}, {"flashlight": "held"}),
        Act("take_batteries", {"at": "cellar", "batteries": "drawer"}, {"batteries": "held"}),
        Act(
            "load_batteries", {"flashlight": "held", "batteries": "held"}, {"batteries": "loaded"}
        ),  # fmt: skip
        Act("switch_on", {"batteries": "loaded", "light": False}, {"light": True}),
        Act("search_key", {"at": "cellar", "light": True, "key": "hidden"}, {"key": "held"}),
        Act("unlock_door", {"at": "stairs", "key": "held", "door": "locked"}, {"door": "open"}),
        Act("leave", {"at": "stairs", "door": "open"}, {"door": "left"}),
    )
    + _toggles(
        {
            "radio": ("radio_on", "radio_off"),
            "blanket": ("take_blanket", "drop_blanket"),
            "photos": ("look_at_photos", "put_photos_away"),
        }
    ),  # fmt: skip
    goal={"door": "left"},
    features={
        "at_cellar": (("at", "cellar"), "cellar"),
        "at_stairs": (("at", "stairs"), "stairs"),
        "has_flashlight": (("flashlight", "held"), "flashlight"),
        "has_batteries": (("batteries", "held"), "battery"),
        "batteries_loaded": (("batteries", "loaded"), "battery"),
        "light_on": (("light", True), "light"),
        "has_key": (("key", "held"), "key"),
        "door_open": (("door", "open"), "door"),
        "escaped": (("door", "left"), "leave room"),
        "radio_on": (("radio", True), "radio"),
        "has_blanket": (("blanket", True), "blanket"),
        "looking_at_photos": (("photos", True), "photograph"),
    },
    goal_concept="leave room",
)

GAMES = {"banana": BANANA, "flashlight": FLASHLIGHT}


def _key(state: dict, order) -> tuple:
    return tuple(state[v] for v in order)


def game_mdp(game: Game, gamma: float = 0.95) -> MDP:
    """The game's reachable states as an MDP (state 0 the start), its true reward (1 in the goal
    states, which are absorbing), and each state's binary features."""
    order = tuple(game.start)
    start = dict(game.start)
    index = {_key(start, order): 0}
    states = [start]
    edges = []  # (action index, from, to, p)
    i = 0
    while i < len(states):
        s = states[i]
        is_goal = all(s[k] == v for k, v in game.goal.items())
        for a, act in enumerate(game.actions):
            if is_goal or any(s[k] != v for k, v in act.pre.items()):
                continue
            t = {**s, **act.eff}
            if t == s:
                continue
            key = _key(t, order)
            if key not in index:
                index[key] = len(states)
                states.append(t)
            edges.append((a, i, index[key], act.p))
        i += 1
    S, A = len(states), len(game.actions)
    P = np.zeros((A, S, S))
    P[:, np.arange(S), np.arange(S)] = 1.0
    for a, s, t, p in edges:
        P[a, s, s] -= p
        P[a, s, t] += p
    names = tuple(
        "|".join(f"{k}={v}" for k, v in st.items() if v not in (False,)) for st in states
    )
    feats = {
        names[j]: {f: int(st[var] == val) for f, ((var, val), _) in game.features.items()}
        for j, st in enumerate(states)
    }
    R = np.array([float(all(st[k] == v for k, v in game.goal.items())) for st in states])
    concepts = {f: c for f, (_, c) in game.features.items()}
    return MDP(names, tuple(x.name for x in game.actions), P, gamma, feats, R,
               concepts=concepts, goal=game.goal_concept)  # fmt: skip


def goal_states(mdp: MDP) -> np.ndarray:
    """Indices of the states with reward (the goal: absorbing)."""
    return np.flatnonzero(mdp.reward > 0)


def main(argv=None) -> int:
    """``python -m errand.rewards.games DIR``: write each game as an MDP file (DIR/NAME.yaml)."""
    import sys
    from pathlib import Path

    import yaml

    from ..mdp import mdp_yaml

    argv = sys.argv[1:] if argv is None else argv
    if len(argv) != 1:
        print("usage: python -m errand.rewards.games DIR", file=sys.stderr)
        return 2
    out = Path(argv[0])
    out.mkdir(parents=True, exist_ok=True)
    for name, game in GAMES.items():
        mdp = game_mdp(game)
        path = out / f"{name}.yaml"
        head = (f"# The {name} game of thesis 4.4 (errand.rewards.games), {mdp.n_states} states:\n"
                f"# python -m errand.rewards.games {argv[0]}\n")  # fmt: skip
        path.write_text(
            head
            + yaml.safe_dump(mdp_yaml(mdp), sort_keys=False, width=99, default_flow_style=None)
        )
        print(f"wrote {path}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
