"""The domain-knowledge prior of Bayesian Reward Shaping (thesis 4.4, Fig. 4.5): which of a
problem's features matter to its goal, read from a knowledge base of weighted ConceptNet-style
relations, and the prior over rewards that follows.

**The knowledge base** is a YAML file (``config/knowledge/conceptnet_small.yaml``; no network here)
of ``relations: [[head, relation, tail, weight], ...]`` with weights > 0 (ConceptNet's
confidence). :func:`load_kb` refuses a malformed one with ``file: key: reason``.

**FindRelevantConcept** (:func:`find_relevant_concepts`) walks the relations both ways from the
goal's concept, up to ``depth`` hops: a concept's relevance is the largest product, over the paths
that reach it, of the weights on the path, each divided by the base's largest weight (so it lies
in (0, 1], the goal's own concept 1; a best-first search finds it).

**getGoalFeatures** (:func:`goal_features`): the features whose concept's relevance is at least
``threshold``, with that relevance.

**The prior** (:func:`knowledge_field`): log p(R) = kappa sum_s h_s R_s (+ the Ising coupling J, if
given), where h_s is the summed relevance of the goal features true in s, centred over the states:
states that have more of what the goal needs are believed to deserve more reward. BRS uses it with
the original optimal policy as evidence (:func:`errand.rewards.brs.brs`, ``prior="knowledge"``).
"""

from __future__ import annotations

import heapq
from pathlib import Path

import numpy as np

from ..mdp import MDP, MDPError, read_yaml

DEFAULT_KB = "config/knowledge/conceptnet_small.yaml"


def load_kb(path: str | Path) -> list[tuple[str, str, str, float]]:
    path = Path(path)
    data = read_yaml(path)
    if not isinstance(data, dict) or not isinstance(data.get("relations"), list):
        raise MDPError(f"{path}: relations: missing (a list of [head, relation, tail, weight])")
    out = []
    for i, r in enumerate(data["relations"]):
        if not (isinstance(r, list) and len(r) == 4):
            raise MDPError(f"{path}: relations[{i}]: expected [head, relation, tail, weight]")
        try:
            w = float(r[3])
        except (TypeError, ValueError):
            raise MDPError(f"{path}: relations[{i}]: weight {r[3]!r} is not a number") from None
        if not (np.isfinite(w) and w > 0):
            raise MDPError(f"{path}: relations[{i}]: weight {w} must be > 0")
        out.append((str(r[0]), str(r[1]), str(r[2]), w))
    if not out:
        raise MDPError(f"{path}: relations: empty")
    return out


def find_relevant_concepts(goal: str, kb, depth: int = 6) -> dict[str, float]:
    """FindRelevantConcept: every concept within ``depth`` hops of ``goal``, with its relevance
    (the best path's product of normalised weights)."""
    wmax = max(r[3] for r in kb)
    nbrs: dict[str, list[tuple[str, float]]] = {}
    for h, _, t, w in kb:
        nbrs.setdefault(h, []).append((t, w / wmax))
        nbrs.setdefault(t, []).append((h, w / wmax))
    best = {goal: 1.0}
    heap = [(-1.0, 0, goal)]
    while heap:
        neg, hops, c = heapq.heappop(heap)
        if -neg < best.get(c, 0.0) or hops >= depth:
            continue
        for d, w in nbrs.get(c, ()):
            r = -neg * w
            if r > best.get(d, 0.0):
                best[d] = r
                heapq.heappush(heap, (-r, hops + 1, d))
    return best


def goal_features(features: dict, relevance: dict, threshold: float = 0.1) -> dict[str, float]:
    """getGoalFeatures: ``features`` {name: concept} -> {name: relevance} for those at least
    ``threshold`` relevant."""
    out = {}
    for name, concept in features.items():
        r = relevance.get(concept, 0.0)
        if r >= threshold:
            out[name] = r
    return out


def mdp_goal_features(mdp: MDP, reward_min: float = 0.5, on_min: float = 0.5) -> dict[str, float]:
    """getGoalFeatures as Fig. 4.5 writes it: for every (s, a) with R(s, a) > ``reward_min``, each
    feature f with s.f = 0 and E_{s' ~ T(s, a)}[s'.f] > ``on_min``, scored by that expectation (the
    largest over such (s, a)). A reward of states (S,) is read as R(s, a) = E[R(s')], the reward of
    where a leads (ours: the games pay in the goal state, which is absorbing)."""
    R = np.asarray(mdp.reward, dtype=float)
    feats = sorted({f for fs in mdp.features.values() for f in fs})
    F = np.array([[float(mdp.features.get(s, {}).get(f, 0)) for f in feats] for s in mdp.states])
    Rsa = R if R.ndim == 2 else np.einsum("ast,t->sa", mdp.P, R)
    out: dict[str, float] = {}
    for s, a in zip(*np.nonzero(Rsa > reward_min)):
        on = mdp.P[a, s] @ F  # E[s'.f] for every feature
        for j in np.flatnonzero((F[s] == 0) & (on > on_min)):
            out[feats[j]] = max(out.get(feats[j], 0.0), float(on[j]))
    return out


def thesis_relevant_features(mdp: MDP, concepts: dict, kb, threshold: float = 0.01,
                             depth: int = 6) -> dict[str, float]:  # fmt: skip
    """FindRelevantConcept as Fig. 4.5 writes it: the goal features of :func:`mdp_goal_features`
    (score t'), and every other feature f whose concept is related to a goal feature's concept
    with relevance t such that t t' > ``threshold`` (0.01 in the text), scored by the largest
    t t'. The text's recursion (a feature found joins the goal features with its score) is the
    best path's product that :func:`find_relevant_concepts` computes."""
    goal = mdp_goal_features(mdp)
    out = dict(goal)
    walks = {g: find_relevant_concepts(concepts[g], kb, depth) for g in goal}
    for f, c in concepts.items():
        if f in goal:
            continue
        best = max((t * walks[g].get(c, 0.0) for g, t in goal.items()), default=0.0)
        if best > threshold:
            out[f] = best
    return out


def knowledge_field(mdp: MDP, relevant: dict) -> np.ndarray:
    """h_s: the summed relevance of the ``relevant`` features true in each state, centred."""
    h = np.array(
        [
            sum(r * float(mdp.features.get(s, {}).get(f, 0)) for f, r in relevant.items())
            for s in mdp.states
        ]  # fmt: skip
    )
    return h - h.mean()


def knowledge_prior_args(mdp: MDP, goal: str, concepts: dict, kb_path=DEFAULT_KB,
                         threshold: float = 0.1, kappa: float = 2.0, J: float = 0.0,
                         depth: int = 6) -> dict:  # fmt: skip
    """The arguments of ``make_prior("knowledge", ...)`` for ``mdp``: ``concepts`` names each
    feature's concept. Also returns, under ``relevant``, what getGoalFeatures found. ``goal``
    None: Fig. 4.5 as the text writes it (:func:`thesis_relevant_features`; give it the text's
    threshold, 0.01); else ours, the walk from the goal's concept."""
    kb = load_kb(kb_path)
    if goal is None:  # the text's: goal features from the MDP's rewarded transitions
        relevant = thesis_relevant_features(mdp, concepts, kb, threshold, depth)
    else:
        relevant = goal_features(concepts, find_relevant_concepts(goal, kb, depth), threshold)
    return {"field": knowledge_field(mdp, relevant), "kappa": kappa, "J": J,
            "relevant": relevant}  # fmt: skip
