"""The knowledge prior (thesis 4.4, Fig. 4.5) and the adventure games it is measured on."""

import numpy as np
import pytest
import yaml

from errand.rewards.birl import make_prior, RewardGrid
from errand.rewards.games import BANANA, FLASHLIGHT, game_mdp, goal_states
from errand.rewards.knowledge import (
    find_relevant_concepts,
    goal_features,
    knowledge_field,
    knowledge_prior_args,
    load_kb,
    mdp_goal_features,
    thesis_relevant_features,
)
from errand.mdp import MDP, MDPError, value_iteration

KB = [("goal", "HasPrerequisite", "a", 4.0), ("a", "UsedFor", "b", 2.0),
      ("goal", "RelatedTo", "b", 1.0), ("b", "AtLocation", "c", 4.0),
      ("x", "UsedFor", "y", 4.0)]  # fmt: skip


def test_find_relevant_concept_keeps_the_best_path_product_of_normalised_weights():
    rel = find_relevant_concepts("goal", KB)
    # a: 4/4; b: max(goal-a-b = 1 * 0.5, goal-b = 0.25) = 0.5; c: 0.5 * 1; x, y unreachable
    assert rel == pytest.approx({"goal": 1.0, "a": 1.0, "b": 0.5, "c": 0.5})
    assert find_relevant_concepts("goal", KB, depth=1) == pytest.approx(
        {"goal": 1.0, "a": 1.0, "b": 0.25}
    )


def test_goal_features_are_those_at_least_threshold_relevant():
    rel = find_relevant_concepts("goal", KB)
    feats = {"has_a": "a", "at_c": "c", "has_y": "y"}
    assert goal_features(feats, rel, 0.6) == {"has_a": 1.0}
    assert goal_features(feats, rel, 0.1) == {"has_a": 1.0, "at_c": 0.5}


def test_fig_4_5_as_written_finds_goal_features_from_rewarded_transitions_then_relates_the_rest():
    # s0 -> s1 (the goal, reward 1) with p 0.8 turns `done` on; `near` is on in both states, so
    # it is not flipped. R(s0, go) = E[R(s')] = 0.8 > 0.5: getGoalFeatures gives done 0.8.
    P = np.zeros((2, 2, 2))
    P[0] = [[0.2, 0.8], [0.0, 1.0]]  # go
    P[1] = np.eye(2)  # wait
    feats = {"s0": {"done": 0, "near": 1, "tool": 0, "junk": 0},
             "s1": {"done": 1, "near": 1, "tool": 0, "junk": 0}}  # fmt: skip
    mdp = MDP(("s0", "s1"), ("go", "wait"), P, 0.9, feats, np.array([0.0, 1.0]))
    assert mdp_goal_features(mdp) == pytest.approx({"done": 0.8})
    # FindRelevantConcept: t t' with t' = 0.8 and the walk from done's concept (KB above: a 1.0,
    # b 0.5, c 0.5; y unreachable); kept above the text's 0.01, and above 0.45 only a.
    concepts = {"done": "goal", "near": "a", "tool": "c", "junk": "y"}
    assert thesis_relevant_features(mdp, concepts, KB) == pytest.approx(
        {"done": 0.8, "near": 0.8, "tool": 0.4}
    )
    assert thesis_relevant_features(mdp, concepts, KB, threshold=0.45) == pytest.approx(
        {"done": 0.8, "near": 0.8}
    )


def test_the_shipped_knowledge_base_finds_the_games_sub_goals_not_their_distractors():
    kb = load_kb("config/knowledge/conceptnet_small.yaml")
    for game, needed, distractors in (
        (BANANA, {"has_ladder", "ladder_at_tree", "on_ladder", "has_banana"},
         {"has_umbrella", "has_book", "tv_on"}),
        (FLASHLIGHT, {"has_flashlight", "has_batteries", "light_on", "has_key", "door_open"},
         {"radio_on", "has_blanket", "looking_at_photos"}),
    ):  # fmt: skip
        concepts = {f: c for f, (_, c) in game.features.items()}
        found = goal_features(concepts, find_relevant_concepts(game.goal_concept, kb))
        assert needed <= set(found) and not (distractors & set(found)), found


def test_the_knowledge_prior_favours_reward_where_relevant_features_hold():
    mdp = game_mdp(BANANA)
    concepts = {f: c for f, (_, c) in BANANA.features.items()}
    args = knowledge_prior_args(mdp, BANANA.goal_concept, concepts, kappa=2.0)
    h = args["field"]
    assert h.shape == (mdp.n_states,) and abs(h.mean()) < 1e-12
    assert h[goal_states(mdp)].min() > h[0]  # the goal has more of what it needs than the start
    lp = make_prior("knowledge", RewardGrid(), mdp, **args)
    up = np.zeros(mdp.n_states)
    up[int(np.argmax(h))] = 1.0
    assert lp(up) > lp(np.zeros(mdp.n_states)) > lp(-up)
    assert knowledge_field(mdp, {}) == pytest.approx(np.zeros(mdp.n_states))


@pytest.mark.parametrize(
    "content,reason",
    [
        ({"relations": [["a", "IsA", "b"]]}, "relations[0]: expected [head, relation, tail"),
        ({"relations": [["a", "IsA", "b", -1]]}, "relations[0]: weight -1.0 must be > 0"),
        ({"relations": [["a", "IsA", "b", "high"]]}, "relations[0]: weight 'high' is"),
        ({"relations": []}, "relations: empty"),
        ({"facts": []}, "relations: missing"),
    ],
)  # fmt: skip
def test_a_bad_knowledge_base_is_refused_with_the_key_and_reason(tmp_path, content, reason):
    path = tmp_path / "kb.yaml"
    path.write_text(yaml.safe_dump(content))
    with pytest.raises(
        MDPError, match=r"kb\.yaml: " + reason.replace("[", r"\[").replace("]", r"\]")
    ):
        load_kb(path)


@pytest.mark.parametrize("game", [BANANA, FLASHLIGHT], ids=["banana", "flashlight"])
def test_the_games_are_mdps_whose_optimal_policy_reaches_the_absorbing_goal(game):
    mdp = game_mdp(game)
    assert np.allclose(mdp.P.sum(axis=2), 1.0)
    goals = goal_states(mdp)
    assert len(goals) >= 1 and 0 not in goals
    assert np.allclose(mdp.P[:, goals, goals], 1.0)  # absorbing
    V, pi = value_iteration(mdp, mdp.reward)
    s, path = 0, 0
    while s not in goals and path < 30:  # follow the most likely outcome of the optimal action
        nxt = mdp.P[pi[s], s].copy()
        nxt[s] = 0
        s, path = int(np.argmax(nxt)), path + 1
    assert s in goals and path >= 7, path  # a chain of sub-goals, not one step
    names = set(next(iter(mdp.features.values())))
    assert names == set(game.features)


@pytest.mark.parametrize("game", [BANANA, FLASHLIGHT], ids=["banana", "flashlight"])
def test_the_shipped_game_files_are_the_games(game):
    from errand.mdp import load_mdp

    shipped = load_mdp(f"config/mdps/{game.name}.yaml")
    mdp = game_mdp(game)
    assert shipped.states == mdp.states and shipped.actions == mdp.actions
    assert np.allclose(shipped.P, mdp.P) and np.array_equal(shipped.reward, mdp.reward)
    assert shipped.features == mdp.features
    assert shipped.concepts == mdp.concepts and shipped.goal == game.goal_concept
