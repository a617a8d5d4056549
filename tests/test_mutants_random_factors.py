"""Exact inference (dgg_drake.grounding.inference) against brute force with random factors: the trained
model seldom lets a selector's free reading ("the nearest block", to no landmark) beat its anchored ones,
so the mutants of that branch lived (docs/evaluation.md, Mutation testing). Factors with random
coefficients of the trained model's shapes reach every branch; the max-product and sum-product passes
must be exact whatever the factors are. Also: the features inference builds see each node's parent, as
the training rows did."""

import dataclasses
import functools

import numpy as np
import pytest
from test_safety_mutants import _brute_force_marginals, _brute_force_max_marginals

from dgg_drake.grounding.dgg import Grounder
from dgg_drake.grounding.factor_model import FactorModel
from dgg_drake.grounding.features import FeatureContext, node_words
from dgg_drake.grounding.inference import infer_clause, infer_node
from dgg_drake.grounding.scene import Scene

SEEDS = range(6)
TEXTS = ("take the closest to you", "put it near you", "pick up the block closest to you")


@functools.cache
def _grounder() -> Grounder:
    return Grounder.load()  # once per process (see tests/test_safety_mutants.py)


@functools.cache
def _random_factors(seed: int) -> FactorModel:
    """A FactorModel of the trained one's shapes with standard normal coefficients."""
    grounder = _grounder()
    rng = np.random.default_rng(seed)
    arrays = {key: rng.normal(size=np.shape(value)) for key, value in grounder.factors.to_arrays().items()}
    return FactorModel.from_arrays(arrays, grounder.space, {"C": grounder.factors.C})


def _context(make_world):
    world = make_world(
        [
            ("cup", "cup", "white", (0.7, 0.2)),
            ("red_block", "block", "red", (0.6, -0.05)),
            ("book", "book", "brown", (0.9, 0.05)),
        ]
    )
    grounder = _grounder()
    return FeatureContext(Scene.from_world(world, holding="cup"), grounder.seeds, grounder.space)


@pytest.mark.parametrize("text", TEXTS)
def test_max_marginals_marginals_and_the_map_equal_brute_force_for_random_factors(text, make_world):
    ctx = _context(make_world)
    clause = _grounder().parse(text).clauses[0]
    free_readings = 0
    for seed in SEEDS:
        factors = _random_factors(seed)
        root = infer_clause(clause, ctx, factors, landmark_beam=None, keep=None, temperature=0.8)
        nodes = list(root.walk())
        unpruned = infer_node(clause, ctx, factors, None, None, None)
        for node, expected in zip(nodes, _brute_force_max_marginals(unpruned)):
            np.testing.assert_allclose(node.max_marginal, expected, atol=1e-9, err_msg=f"{seed} {node.node.kind}")
            assert node.best == int(np.argmax(expected)), (seed, node.node.kind)
        for node, expected in zip(nodes, _brute_force_marginals(root, 0.8)):
            np.testing.assert_allclose(node.marginal, expected, atol=1e-9, err_msg=f"{seed} {node.node.kind}")
        for node in nodes:
            bound = node.features.bound
            if bound is not None and node.children and bound[node.best] < 0:
                free_readings += 1  # the MAP reading is free: its landmark is the landmark phrase's own best
                assert node.children[0].best == int(np.argmax(node.children[0].message))
    if "closest" in text:
        assert free_readings >= 1  # the branch was exercised


def test_every_node_is_scored_with_its_parents_kind_as_in_training(make_world):
    ctx = _context(make_world)
    clause = _grounder().parse("pick up the block closest to the cup").clauses[0]  # NPs under a VP and a SEL
    root = infer_clause(clause, ctx, _grounder().factors, landmark_beam=6, keep=24)
    index = _grounder().space.word_index

    def check(node, parent_kind):
        expected = [index[w] for w in node_words(node.node, parent_kind) if w in index]
        np.testing.assert_array_equal(node.features.word_ids, expected, err_msg=node.node.kind)
        for child in node.children:
            check(child, node.node.kind)

    check(root, None)
    kinds = [n.node.kind for n in root.walk()]
    assert "SEL" in kinds and kinds.count("NP") == 2


def test_a_second_landmark_phrase_under_a_pp_is_an_independent_subtree(make_world):
    # "put it near you" with its landmark NP given twice: only the first is the PP's bound landmark; the
    # second has no factor link to the PP and must be scored as a subtree of its own.
    ctx = _context(make_world)
    vp = _grounder().parse("put it near you").clauses[0]

    def doubled(node):
        if node.kind == "PP":
            return dataclasses.replace(node, children=(node.children[0], node.children[0]))
        return dataclasses.replace(node, children=tuple(doubled(c) for c in node.children))

    clause = doubled(vp)
    for seed in SEEDS[:3]:
        factors = _random_factors(seed)
        root = infer_clause(clause, ctx, factors, landmark_beam=None, keep=None, temperature=1.0)
        nodes = list(root.walk())
        (pp,) = [n for n in nodes if n.node.kind == "PP"]
        assert len(pp.children) == 2 and pp.pair_scores == [None, None]
        second = pp.children[1]
        np.testing.assert_array_equal(pp.child_terms[1], np.full(len(pp.unary), second.message.max()))
        unpruned = infer_node(clause, ctx, factors, None, None, None)
        for node, expected in zip(nodes, _brute_force_max_marginals(unpruned)):
            np.testing.assert_allclose(node.max_marginal, expected, atol=1e-9, err_msg=f"{seed} {node.node.kind}")
        for node, expected in zip(nodes, _brute_force_marginals(root, 1.0)):
            np.testing.assert_allclose(node.marginal, expected, atol=1e-9, err_msg=f"{seed} {node.node.kind}")


def test_only_pps_and_selectors_are_pruned_however_many_objects_the_scene_has(make_world):
    # 30 blocks: the noun phrases keep every object, however many there are beyond the keep limit.
    blocks = [
        (f"block_{i}", "block", "red" if i % 2 else "green", (0.6 + 0.06 * (i % 6), -0.3 + 0.12 * (i // 6)))
        for i in range(30)
    ]
    world = make_world(blocks)
    grounder = _grounder()
    ctx = FeatureContext(Scene.from_world(world, holding=None), grounder.seeds, grounder.space)
    clause = grounder.parse("pick up the red block").clauses[0]
    pruned = list(infer_clause(clause, ctx, grounder.factors, landmark_beam=6, keep=24).walk())
    free = list(infer_node(clause, ctx, grounder.factors, None, None, None).walk())
    (np_pruned,), (np_free,) = [n for n in pruned if n.node.kind == "NP"], [n for n in free if n.node.kind == "NP"]
    assert len(np_pruned.candidates) == len(np_free.candidates) > 30
    np.testing.assert_array_equal(np_pruned.message, np_free.message)


def _first_best(scores, count):
    """Indices of the `count` best scores, ties broken by index (scene order), ascending."""
    return sorted(sorted(range(len(scores)), key=lambda i: (-scores[i], i))[:count])


@pytest.mark.parametrize("text", ["pick up the block near the red block", "pick up the block closest to the red block"])
def test_the_beam_and_the_keep_limit_break_ties_by_scene_order(text, make_world):
    # 30 red blocks: many landmarks and candidates score exactly alike. Which of them the pruning keeps
    # must not depend on the sort NumPy picks (its SIMD quicksort orders ties differently per CPU).
    blocks = [(f"block_{i}", "block", "red", (0.6 + 0.06 * (i % 6), -0.3 + 0.12 * (i // 6))) for i in range(30)]
    world = make_world(blocks)
    grounder = _grounder()
    ctx = FeatureContext(Scene.from_world(world, holding=None), grounder.seeds, grounder.space)
    clause = grounder.parse(text).clauses[0]
    beam_only = {n.node.kind: n for n in infer_node(clause, ctx, grounder.factors, None, 6, None).walk()}
    pruned = {n.node.kind: n for n in infer_node(clause, ctx, grounder.factors, None, 6, 24).walk()}
    kind = "PP" if "near" in text else "SEL"
    landmark = beam_only[kind].children[0]
    assert len(np.unique(landmark.message)) < len(landmark.message) - 6  # ties, plenty of them
    bound = beam_only[kind].features.bound
    used = sorted(set(bound[bound >= 0].tolist()))
    assert used == _first_best(landmark.message, 6)
    kept = _first_best(beam_only[kind].message, 24)
    if kind == "PP":  # the 24th and the 25th best score alike: the keep limit cuts through a tie
        assert np.sort(beam_only[kind].message)[-24] == np.sort(beam_only[kind].message)[-25]
    assert [c.label() for c in pruned[kind].candidates] == [beam_only[kind].candidates[i].label() for i in kept]
