"""Two landmarks joined by "and" after "between" (objects or an agent), and a relative clause of
place, with the shipped model.

Each scene is built so that the wrong reading gives another answer: the object next to only one of
the two landmarks, or on the other side of one of them.
"""

from __future__ import annotations

import numpy as np
import pytest

from dgg_drake.grounding.dgg import Grounder
from dgg_drake.grounding.features import FeatureContext
from dgg_drake.grounding.groundings import ObjectSet
from dgg_drake.grounding.inference import brute_force, brute_force_marginals, infer_clause
from dgg_drake.grounding.scene import Scene


@pytest.fixture(scope="module")
def grounder():
    return Grounder.load()


@pytest.fixture(scope="module")
def blocks_and_landmarks(make_world):
    # blue_mid stands between the plate and the cup; blue_plate is beside the plate only, blue_cup
    # beside the cup only.
    return make_world(
        [
            ("plate", "plate", "white", (0.7, -0.25)),
            ("cup", "cup", "white", (0.7, 0.25)),
            ("blue_mid", "block", "blue", (0.7, 0.0)),
            ("blue_plate", "block", "blue", (0.85, -0.32)),
            ("blue_cup", "block", "blue", (0.85, 0.32)),
        ]
    )


def test_between_two_named_landmarks_is_one_landmark_of_both(grounder, blocks_and_landmarks):
    # Before: "and the cup" became a noun phrase of its own, and "between" had one landmark.
    tree = grounder.parse("pick up the blue block between the plate and the cup").root.bracketed()
    assert "(PP between (AND and (NP the (NOUN plate)) (NP the (NOUN cup))))" in tree, tree
    result = grounder.ground("pick up the blue block between the plate and the cup", blocks_and_landmarks)
    assert (result.command, result.object) == ("pick_up", "blue_mid"), result.parse
    pp = next(p for p in result.phrases if p["kind"] == "PP")
    assert pp["grounding"] == "Location(between, {plate, cup})", result.phrases


def test_put_it_between_names_both_landmarks(grounder, blocks_and_landmarks, table_top):
    result = grounder.ground("put it between the plate and the cup", blocks_and_landmarks, holding="blue_mid")
    assert (result.command, result.relation, result.reference) == ("place", "between", "plate,cup"), result.phrases
    # The place is on the table half way between the two (before: "between" had no place at all).
    target = result.clauses[0].cost_parameters.target_position
    np.testing.assert_allclose(target[:2], [0.7, 0.0], atol=1e-6)
    assert target[2] == pytest.approx(table_top + 0.025 + 0.02)


def test_between_an_object_and_me(grounder, make_world):
    # Only blue_near stands on the line from the plate to the speaker (at x = 1.6); blue_far is as
    # near the plate on the robot's side.
    world = make_world(
        [
            ("plate", "plate", "white", (0.7, 0.0)),
            ("blue_near", "block", "blue", (0.95, 0.0)),
            ("blue_far", "block", "blue", (0.5, 0.0)),
        ]
    )
    result = grounder.ground("pick up the blue block between the plate and me", world)
    assert (result.command, result.object) == ("pick_up", "blue_near"), result.phrases
    result = grounder.ground("pick up the blue block between you and the plate", world)
    assert (result.command, result.object) == ("pick_up", "blue_far"), result.phrases


def test_conjunction_inference_is_exact(grounder, make_world):
    # The AND node's candidates are bound to both noun phrases: max-product and sum-product agree
    # with enumerating every joint assignment (pronouns keep the brute force small).
    world = make_world([("plate", "plate", "white", (0.7, -0.25))])
    clause = grounder.parser.parse("put it between it and it").root.children[0]
    assert "(AND and (NP it) (NP it))" in clause.bracketed()
    ctx = FeatureContext(Scene.from_world(world), grounder.seeds, grounder.space)
    root = infer_clause(clause, ctx, grounder.factors, None, None)
    best_score, best_labels = brute_force(clause, ctx, grounder.factors)
    assert float(root.message.max()) == pytest.approx(best_score)
    assert [n.candidates[n.best].label() for n in root.walk()] == best_labels
    for node, marginal in zip(root.walk(), brute_force_marginals(clause, ctx, grounder.factors)):
        np.testing.assert_allclose(node.marginal, marginal, atol=1e-9)
    conjunction = next(n for n in root.walk() if n.node.kind == "AND")
    pairs = [frozenset(g.names) for g in conjunction.candidates]
    assert all(isinstance(g, ObjectSet) for g in conjunction.candidates)
    # Each pair of the plate, the table, the robot and the speaker once, but not the two agents.
    assert all(len(p) == 2 for p in pairs) and len(pairs) == len(set(pairs)) == 5
    assert frozenset({"robot", "speaker"}) not in pairs


def test_a_relative_clause_of_place_is_a_place_not_a_colour(grounder, make_world):
    # Before: "close" after "which is located" was read as an adjective (what the can's colour is).
    tree = grounder.parse("take a red can which is located close to the box").root.bracketed()
    assert "(PP which is located close to (NP the (NOUN box)))" in tree, tree
    world = make_world(
        [
            ("box", "box", "white", (0.7, 0.3)),
            ("can_near", "can", "red", (0.7, 0.15)),
            ("can_far", "can", "red", (0.7, -0.3)),
        ]
    )
    result = grounder.ground("take the red can which is located close to the box", world)
    assert (result.command, result.object) == ("pick_up", "can_near"), result.phrases


def test_raise_or_lift_it_by_a_distance_is_a_move_up(grounder, make_world):
    # Before: "raise it 3 cm" said no way and "lift it up 2 inches" read "up" as the particle of
    # "lift up": both were read as a release.
    world = make_world([("bottle", "bottle", "green", (0.7, -0.25)), ("box", "box", "white", (0.7, 0.25))])
    for text, metres in (("raise it by three centimetres", 0.03), ("Lift it up two inches.", 0.0508)):
        result = grounder.ground(text, world, holding="bottle")
        assert (result.command, result.direction) == ("move", "up"), (result.normalized_text, result.phrases)
        assert result.distance_m == pytest.approx(metres)
        assert result.understood, result.reason
    # A way said after the distance is the way: "up" is not added.
    result = grounder.ground("raise it 3 cm to the left", world, holding="bottle")
    assert (result.command, result.direction) == ("move", "left"), result.phrases


def test_let_it_go_is_a_release(grounder, make_world):
    # Before: "go" after the object was read as a modifier, and "let it go" as keep (p = 0.85).
    world = make_world([("bottle", "bottle", "green", (0.7, -0.25)), ("box", "box", "white", (0.7, 0.25))])
    for text in ("let it go", "let it go slowly"):
        result = grounder.ground(text, world, holding="bottle")
        assert (result.command, result.object) == ("release", "bottle"), result.phrases
        assert result.understood, result.reason
