"""The pruned max-product pass (dgg_drake.grounding.inference) on a scene with many objects, where the
landmark beam and the keep limit act below the root, and the back-pointers of bound landmarks: the
mutants mutmut found alive there (docs/evaluation.md, Mutation testing)."""

import dataclasses
import functools
import warnings

import numpy as np
import pytest

from dgg_drake.grounding.dgg import Grounder
from dgg_drake.grounding.features import BOUND_CHILD_KINDS, FeatureContext
from dgg_drake.grounding.inference import infer_clause, infer_node, logsumexp
from dgg_drake.grounding.scene import Scene

BEAM, KEEP = 6, 24
TEXTS = (
    "pick up the block left of the green block next to the blue block",
    "pick up the second green block from the right",
)


@functools.cache
def _grounder() -> Grounder:
    return Grounder.load()  # once per process (see tests/test_safety_mutants.py)


def _trees(text, world):
    grounder = _grounder()
    ctx = FeatureContext(Scene.from_world(world, holding=world.robot.holding), grounder.seeds, grounder.space)
    clause = grounder.parse(text).clauses[0]
    pruned = infer_clause(clause, ctx, grounder.factors, landmark_beam=BEAM, keep=KEEP)
    beam_only = infer_node(clause, ctx, grounder.factors, None, BEAM, None)
    free = infer_node(clause, ctx, grounder.factors, None, None, None)
    return list(pruned.walk()), list(beam_only.walk()), list(free.walk())


def _bound_child(node):
    kind = BOUND_CHILD_KINDS.get(node.node.kind)
    if node.features.bound is None or not node.children or node.children[0].node.kind != kind:
        return None
    return node.children[0]


@pytest.mark.parametrize("text", TEXTS)
def test_the_beam_and_the_keep_limit_prune_every_pp_and_sel_below_the_root(text, cluttered_blocks):
    pruned, beam_only, free = _trees(text, cluttered_blocks())
    assert [n.node.kind for n in pruned] == [n.node.kind for n in free]
    limited = 0
    for p, b, f in zip(pruned, beam_only, free):
        if p.node.kind not in ("PP", "SEL"):
            assert len(p.candidates) == len(f.candidates), p.node.kind  # only PPs and SELs are pruned
            continue
        landmark = _bound_child(b)
        if landmark is not None:  # the beam: the BEAM landmarks with the best subtree messages
            beam = set(np.argsort(-landmark.message, kind="stable")[:BEAM].tolist())
            used = set(b.features.bound[b.features.bound >= 0].tolist())
            assert used <= beam and (p.node.kind == "SEL" or used == beam), (p.node.kind, used, beam)
        # The keep limit: the KEEP candidates of the beam's with the best subtree messages, in order.
        assert len(p.candidates) == min(KEEP, len(b.candidates)) < len(f.candidates)
        kept = np.sort(np.argsort(-b.message, kind="stable")[:KEEP])
        assert [c.label() for c in p.candidates] == [b.candidates[i].label() for i in kept]
        np.testing.assert_array_equal(p.message, b.message[kept])
        limited += 1
    assert limited >= 1 and len(pruned) >= 4  # pruning happened, below the root


def test_each_pp_candidate_points_at_the_landmark_it_is_bound_to(cluttered_blocks):
    pruned, _, free = _trees("pick up the block left of the green block", cluttered_blocks())
    checked = 0
    for tree in (pruned, free):  # with a beam, and without (every landmark, the first one too)
        for node in tree:
            landmark = _bound_child(node)
            if landmark is None:
                continue
            bound = node.features.bound
            free_best = int(np.argmax(landmark.message))
            np.testing.assert_array_equal(node.child_argmax[0], np.where(bound >= 0, bound, free_best))
            np.testing.assert_array_equal(
                node.child_terms[0],
                np.where(bound >= 0, landmark.message[np.maximum(bound, 0)], landmark.message.max()),
            )
            checked += 1
    assert checked == 2
    # The MAP's landmark is not the landmark phrase's own best here: the bound pointer decides it.
    pp = next(n for n in pruned if _bound_child(n) is not None)
    assert pp.features.bound[pp.best] >= 0 and pp.children[0].best == pp.features.bound[pp.best]
    assert pp.children[0].best != int(np.argmax(pp.children[0].message))


def test_logsumexp_of_empty_infinite_and_large_inputs():
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # log(0) of an all -inf input is not a warning
        assert logsumexp(np.array([])) == -np.inf and isinstance(logsumexp(np.array([])), float)
        assert logsumexp([-np.inf, -np.inf]) == -np.inf
        np.testing.assert_array_equal(logsumexp(np.zeros((0, 3)), axis=0), np.full(3, -np.inf))
        assert logsumexp(np.zeros((0, 3)), axis=1).shape == (0,)
        np.testing.assert_array_equal(logsumexp(np.full((2, 2), -np.inf), axis=1), [-np.inf, -np.inf])
    assert logsumexp([1000.0, 1000.0]) == pytest.approx(1000.0 + np.log(2.0))
    assert logsumexp([3]) == 3.0 and isinstance(logsumexp([3]), float)
    x = np.array([[0.0, np.log(3.0)], [-1000.0, 5.0]])
    np.testing.assert_allclose(logsumexp(x, axis=1), [np.log(4.0), 5.0])
    np.testing.assert_allclose(logsumexp(x, axis=0), [0.0, np.log(3.0 + np.exp(5.0))])


def test_a_child_without_a_factor_link_is_an_independent_subtree(make_world):
    # "pick up the block slowly" with its MOD moved under the NP, where no factor links it.
    grounder = _grounder()
    world = make_world([("red_block", "block", "red", (0.6, 0.0)), ("cup", "cup", "white", (0.7, 0.2))])
    ctx = FeatureContext(Scene.from_world(world, holding=None), grounder.seeds, grounder.space)
    vp = grounder.parse("pick up the block slowly").clauses[0]
    (np_node,) = [c for c in vp.children if c.kind == "NP"]
    (mod,) = [c for c in vp.children if c.kind == "MOD"]
    stray = dataclasses.replace(vp, children=(dataclasses.replace(np_node, children=(*np_node.children, mod)),))
    root = infer_clause(stray, ctx, grounder.factors, landmark_beam=None, keep=None, temperature=1.0)
    nodes = {n.node.kind: n for n in root.walk()}
    np_inf, mod_inf = nodes["NP"], nodes["MOD"]
    position = np_inf.children.index(mod_inf)
    assert np_inf.pair_scores[position] is None
    np.testing.assert_array_equal(np_inf.child_terms[position], np.full(len(np_inf.unary), mod_inf.message.max()))
    np.testing.assert_array_equal(np_inf.child_argmax[position], np.full(len(np_inf.unary), mod_inf.message.argmax()))
    # Independent: its max-marginal is its own message plus the best of everything else, and its
    # marginal is its own distribution, whatever the rest chose.
    rest = float(root.message.max() - mod_inf.message.max())
    np.testing.assert_allclose(mod_inf.max_marginal, mod_inf.message + rest)
    assert mod_inf.best == int(np.argmax(mod_inf.message))
    np.testing.assert_allclose(mod_inf.marginal, np.exp(mod_inf.message - logsumexp(mod_inf.message)))
