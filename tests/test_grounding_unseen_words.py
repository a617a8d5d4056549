"""Unseen synonyms through GloVe, "one of <set>" phrases, and the vectorised features.

A small model (1,000 samples, seed 0) is trained once for the module; "grab" is a held-out word
(lexicon.HELD_OUT_WORDS), so the model has never seen it and can ground it only through its
similarity to the seed words.
"""

from __future__ import annotations

import warnings

import numpy as np
import pytest

from dgg_drake.grounding import features, lexicon, pair_features
from dgg_drake.grounding.corpus import CorpusGenerator
from dgg_drake.grounding.dgg import _shared_glove
from dgg_drake.grounding.features import FeatureContext, SeedSimilarities, build_node_features
from dgg_drake.grounding.inference import infer_node
from dgg_drake.grounding.parsing import Parser
from dgg_drake.grounding.scene import Scene
from dgg_drake.grounding.training import train_grounder


@pytest.fixture(scope="module")
def small_grounder():
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        grounder, _ = train_grounder(CorpusGenerator(seed=0).samples(1000), seed=0)
    return grounder


def _two_red_one_blue(make_world):
    # Gripper nearer red_b, so "one of the red ..." means red_b (the handiest member).
    return make_world(
        [
            ("red_a", "block", "red", (0.75, 0.25)),
            ("red_b", "block", "red", (0.7, -0.2)),
            ("blue_a", "block", "blue", (0.62, 0.02)),
        ],
        gripper=(0.55, -0.15, 1.0),
    )


def test_grab_is_nearest_the_pick_up_prototype_and_the_prototype_leaves_the_word_out():
    seeds = SeedSimilarities(_shared_glove())
    sims = seeds.of_word("grab")
    commands = {c: sims[seeds.token_position[f"command={c}"]] for c in lexicon.COMMANDS}
    assert max(commands, key=commands.get) == "pick_up", commands
    # Leave-one-out of a seed word = cosine to the mean of the *other* seeds' unit vectors.
    glove = _shared_glove()
    others = [glove.vector(w) for w in lexicon.SEEDS["command=pick_up"] if w != "lift"]
    centroid = np.sum(others, axis=0)
    expected = float(glove.vector("lift") @ centroid / np.linalg.norm(centroid))
    loo = seeds.of_word("lift", leave_one_out=True)[seeds.token_position["command=pick_up"]]
    assert loo == pytest.approx(expected, abs=1e-12)
    assert seeds.of_word("lift")[seeds.token_position["command=pick_up"]] == 1.0  # exact seed word


def test_of_phrase_stays_with_the_noun_phrase_even_after_a_placing_verb(small_grounder):
    parser = Parser(small_grounder.tagger, verb_sense=lambda verb: "place")
    parse = parser.parse("grab one of the red objects")
    vp = parse.clauses[0]
    assert [c.kind for c in vp.children] == ["NP"], parse.root.bracketed()
    assert [c.kind for c in vp.children[0].children] == ["PP"]
    # A real destination after the object still goes to the verb.
    placed = parser.parse("shove the cup on the plate").clauses[0]
    assert [c.kind for c in placed.children] == ["NP", "PP"]


@pytest.mark.parametrize(
    "text", ["grab one of the red objects", "pick up one of the red blocks", "take one of the red things"]
)
def test_one_of_a_set_grounds_to_the_handiest_member(small_grounder, text, make_world):
    world = _two_red_one_blue(make_world)
    result = small_grounder.ground(text, world)
    assert result.understood, result.reason
    assert (result.command, result.object) == ("pick_up", "red_b"), result.parse
    refusal = small_grounder.ground("don't pick up that one", world, previous=result)
    assert refusal.understood, refusal.reason
    assert (refusal.command, refusal.negated, refusal.object) == ("pick_up", True, "red_b")


def test_vectorised_pp_pair_features_equal_per_candidate_ones(small_grounder, make_world):
    world = make_world(
        [
            ("red_a", "block", "red", (0.75, 0.25)),
            ("red_b", "block", "red", (0.7, -0.2)),
            ("blue_a", "block", "blue", (0.62, 0.02)),
            ("cup", "cup", "white", (0.9, 0.1)),
            ("plate", "plate", "green", (0.85, -0.3)),
        ]
    )
    parse = small_grounder.parse("pick up the red block between the two blue ones near the cup")
    ctx = FeatureContext(Scene.from_world(world), small_grounder.seeds, small_grounder.space)
    vp = parse.clauses[0]
    object_np = vp.children[0]
    children = [infer_node(c, ctx, small_grounder.factors, "NP", None, None).features for c in object_np.children]
    parent = build_node_features(object_np, children, ctx, "VP")
    for child in children:
        if child.node.kind != "PP":
            continue
        size = features.PAIR_SIZES[("NP", "PP")]
        full = pair_features._np_object_pairs(parent, child, ctx, size)
        assert len(child.candidates) > 10
        for c in range(len(child.candidates)):
            single = features.NodeFeatures(
                child.node,
                [child.candidates[c]],
                None,
                child.word_ids,
                [child.token_ids[c]],
                child.unary_dense[c : c + 1],
            )
            np.testing.assert_array_equal(full[:, c : c + 1], pair_features._np_object_pairs(parent, single, ctx, size))
