"""The rollout planner: its base is the manual policy on its own belief (act where believed, else
look; it follows a sighting, gives up a region it looked in, spreads a person's belief as they
walk), it plans on common draws, and it never prefers an action the draws do not clearly show
better than the base's own."""

import numpy as np
import pytest

from errand.policy import TaskView
from errand.policy.core import MOVE_TO, PICK_UP
from errand.policy.pouct import MacroAction, Model, PouctConfig, Seen, State
from errand.policy.rollout import ManualOnBelief, RolloutConfig, RolloutPolicy
from line_office import GEO, STAY, TASK, WALKS, state


def base_of(beliefs, people=None, held=()):
    policy = RolloutPolicy(GEO, people or {"ann": STAY}, PouctConfig(move_sees=1.0),
                           RolloutConfig(num_samples=8), rng=np.random.default_rng(0))  # fmt: skip
    st = state(beliefs, held)
    problem = policy._pomdp.problem(st)
    prior = [np.asarray(beliefs[e], dtype=float) for e in problem.entities]
    model = Model(problem, policy.model_config, np.random.default_rng(1))
    return problem, ManualOnBelief(problem, prior, 0.5, model, policy._transition(problem),
                                   st.region_names)  # fmt: skip


def test_the_base_acts_where_it_believes_and_looks_where_it_does_not():
    problem, base = base_of({"cup": np.array([0.1, 0.7, 0.2]), "ann": np.array([0.0, 0.0, 1.0])})
    s = State(-1, -1, (1, 2), frozenset({0}))
    a = base.act(s, [])
    assert (a.kind, a.region) == (PICK_UP, 1)  # P(b) = 0.7 >= 0.5: pick it up there
    problem, base = base_of({"cup": np.array([0.1, 0.4, 0.5]), "ann": np.array([0.0, 0.0, 1.0])})
    assert (base.act(s, []).kind, base.act(s, []).region) == (PICK_UP, 2)
    problem, base = base_of({"cup": np.array([0.3, 0.4, 0.3]), "ann": np.array([0.0, 0.0, 1.0])})
    look = base.act(s, [])
    assert (look.kind, look.region) == (MOVE_TO, 1)  # nowhere believed: look at the likeliest


def test_the_base_follows_a_sighting_and_gives_up_where_it_looked_even_beyond_the_candidates():
    cup = np.array([0.0, 1.0, 0.0])  # the decision's belief: b only (c is no candidate region)
    problem, base = base_of({"cup": cup, "ann": np.array([0.0, 0.0, 1.0])})
    assert not any(a.region == 2 and a.kind == PICK_UP for a in problem.actions)
    s = State(-1, -1, (2, 2), frozenset({0}))
    b = base.act(s, [])
    failed = [(b, Seen(False, (-1, -1)), -1, 12.0)]  # looked in b, no cup; the prior is all b
    again = base.act(s, failed)
    assert again.kind == PICK_UP  # its belief had nowhere else: it starts again from the prior
    seen_in_c = [(b, Seen(False, (2, -1)), -1, 12.0)]  # ... but there it saw the cup in c
    act = base.act(s, seen_in_c)
    assert (act.kind, act.region) == (PICK_UP, 2)  # c: an act no candidate of the decision had


def test_a_persons_belief_spreads_as_they_walk_and_an_unseen_region_loses_mass():
    problem, base = base_of({"cup": np.array([0.0, 1.0, 0.0]), "ann": np.array([0.0, 0.0, 1.0])},
                            people={"ann": WALKS})  # fmt: skip
    slot = problem.person_slot[0]
    move = next(a for a in problem.actions if a.kind == MOVE_TO and a.region == 1)
    b = base.belief(slot, [(move, Seen(True, (-1, -1)), -1, 10.0)])
    # ann walks anywhere (uniform matrix: a third each); the move from a into b would have seen
    # her in either: she is in c
    assert b.tolist() == pytest.approx([0.0, 0.0, 1.0])
    stay = base.belief(slot, [])
    assert stay.tolist() == pytest.approx([0.0, 0.0, 1.0])  # no action, no walk


def test_one_slot_per_entity_a_person_of_two_tasks_is_one_person():
    tasks = (TASK, TaskView(2, "pen", "ann", 3.0))
    policy = RolloutPolicy(GEO, {"ann": STAY}, rng=np.random.default_rng(0))
    beliefs = {"cup": np.array([0.0, 1.0, 0.0]), "pen": np.array([1.0, 0.0, 0.0]),
               "ann": np.array([0.0, 0.0, 1.0])}  # fmt: skip
    problem = policy._pomdp.problem(state(beliefs, tasks=tasks))
    assert problem.entities.count("ann") == 1
    assert problem.person_slot[0] == problem.person_slot[1]


def test_with_a_certain_belief_it_takes_the_oracles_first_action_and_a_seed_repeats_it():
    beliefs = {"cup": np.array([0.0, 1.0, 0.0]), "ann": np.array([0.0, 0.0, 1.0])}
    cfg = RolloutConfig(num_samples=16)
    a = RolloutPolicy(GEO, {"ann": STAY}, config=cfg, seed=3).decide(state(beliefs))
    b = RolloutPolicy(GEO, {"ann": STAY}, config=cfg, seed=3).decide(state(beliefs))
    assert (a.chosen.type, a.chosen.region) == (PICK_UP, "b")
    assert a.chosen == b.chosen and np.array_equal(a.scores, b.scores)


def test_an_action_replaces_the_bases_choice_only_when_the_draws_show_it_clearly_better():
    """The cup in a, b or c, none believed (P < 0.5): the base looks first, in b; with a margin
    no draw can clear, the base's own choice stands."""
    beliefs = {"cup": np.array([0.2, 0.4, 0.4]), "ann": np.array([0.0, 0.0, 1.0])}
    strict = RolloutPolicy(GEO, {"ann": STAY}, config=RolloutConfig(num_samples=8, margin_z=10.0),
                           seed=1)  # fmt: skip
    d = strict.decide(state(beliefs))
    assert (d.chosen.type, d.chosen.region) == (MOVE_TO, "b")  # the manual policy's own choice
    with pytest.raises(ValueError, match="num_samples=0 is out of range"):
        RolloutConfig(num_samples=0)


def test_its_candidates_and_return_are_those_of_the_model():
    beliefs = {"cup": np.array([0.0, 1.0, 0.0]), "ann": np.array([0.0, 0.0, 1.0])}
    model = PouctConfig(speed_mps=1.0, step_s=2.0, handle_s=1.0)
    policy = RolloutPolicy(GEO, {"ann": STAY}, model, RolloutConfig(num_samples=4), seed=0)
    d = policy.decide(state(beliefs))
    values = dict(zip([(c.type, c.region) for c in d.candidates], d.scores))
    # PICK_UP @ b (2 + 8 + 1 = 11 s), then DELIVER @ c (2 + 8 + 1 = 11 s), for 5: 5 - 22
    assert values[(PICK_UP, "b")] == pytest.approx(5.0 - 22.0)
    assert isinstance(policy._pomdp.problem(state(beliefs)).actions[0], MacroAction)
