"""Groups named by a group noun ("the pair", "the group of four greens", "the square of four
blocks"): the noun phrase means objects standing together (standing_groups.py), of the size it
says, and a group joined by "and" to an object ("between the cluster of greens and the cup")
stands for its member facing that object. The scene (clutter_groups' layout): a square of four
greens, a lone green, a pair of yellows and a lone yellow, a red ring around a blue block, a blue
block beside it, an orange cup.
"""

from __future__ import annotations

import pytest

from dgg_drake.grounding.dgg import Grounder
from dgg_drake.grounding.group_phrases import group_phrases
from dgg_drake.grounding.scene import Scene
from dgg_drake.grounding.standing_groups import standing_groups


@pytest.fixture(scope="module")
def grounder():
    return Grounder.load()


@pytest.fixture(scope="module")
def groups(make_world):
    # The speaker stands at x = 1.6 facing the robot: the speaker's right is +y.
    return make_world(
        [
            ("g01", "block", "green", (0.63, 0.28)),
            ("g02", "block", "green", (0.68, 0.28)),
            ("g03", "block", "green", (0.63, 0.33)),
            ("g04", "block", "green", (0.68, 0.33)),
            ("g05", "block", "green", (0.88, -0.32)),
            ("g06", "block", "yellow", (0.85, 0.15)),
            ("g07", "block", "yellow", (0.85, 0.2)),
            ("g08", "block", "yellow", (0.62, -0.36)),
            ("g09", "block", "blue", (0.76, -0.1)),
            ("g10", "block", "red", (0.76, -0.02)),
            ("g11", "block", "red", (0.76, -0.18)),
            ("g12", "block", "red", (0.68, -0.1)),
            ("g13", "block", "red", (0.84, -0.1)),
            ("g14", "block", "blue", (0.64, 0.05)),
            ("g17", "cup", "orange", (0.62, -0.18)),
        ]
    )


@pytest.fixture(scope="module")
def mixed_square(make_world):
    # A square of two blues and two oranges (no cluster of one colour holds all four), a line of
    # three far from it, a lone orange and a lone blue.
    return make_world(
        [
            ("c01", "block", "orange", (0.64, 0.3)),
            ("c02", "block", "blue", (0.64, 0.36)),
            ("c03", "block", "blue", (0.7, 0.3)),
            ("c04", "block", "orange", (0.7, 0.36)),
            ("c05", "block", "blue", (0.96, -0.06)),
            ("c06", "block", "orange", (0.96, 0.0)),
            ("c07", "block", "blue", (0.96, 0.06)),
            ("c08", "block", "orange", (0.62, -0.38)),
            ("c09", "block", "blue", (1.0, 0.42)),
        ]
    )


def _phrase(result, kind, words):
    return next(p for p in result.phrases if p["kind"] == kind and p["words"] == words)


def test_a_group_of_mixed_colours_is_a_group_and_a_cluster_still_one(groups, mixed_square):
    names = lambda scene: [tuple(scene.names[i] for i in g) for g in standing_groups(scene)]  # noqa: E731
    square = names(Scene.from_world(mixed_square))
    assert ("c01", "c02", "c03", "c04") in square and ("c01", "c04") in square
    # The cup beside the ring is of another category, the blue block beside it 13.9 cm away: neither joins it.
    clusters = names(Scene.from_world(groups))
    assert ("g09", "g10", "g11", "g12", "g13") in clusters
    assert not any("g17" in g or "g14" in g for g in clusters)


def test_the_pair_is_the_two_standing_together(grounder, groups):
    # Before: "the pair" was read as no group ("'pair' (Category(group)) matches nothing") and
    # the lone yellow block g08 was the object; "the pair" can only be a group, and of two.
    for text in (
        "pick up the yellow one on my right in the pair",
        "Of the pair of yellow blocks, take the one on my right.",
    ):
        result = grounder.ground(text, groups)
        assert result.object == "g07", (text, result.object, result.reason)
        assert _phrase(result, "NP", "the")["grounding"] in ("{g06, g07}", "Object(g07)")
        assert any(p["grounding"] == "{g06, g07}" for p in result.phrases), result.phrases


def test_a_count_said_of_a_group_picks_the_group_of_that_size(grounder, groups):
    # "four": the square of greens, not the pair or the ring (g03 is its top right for the speaker:
    # farthest from the speaker and on the speaker's right).
    result = grounder.ground("In the group of four greens, pick up the top right one.", groups)
    assert result.object == "g03" and result.understood, (result.object, result.reason)
    assert any(p["grounding"] == "{g01, g02, g03, g04}" for p in result.phrases), result.phrases


def test_a_group_named_by_its_shape_is_said_as_a_group():
    assert group_phrases("in the little square of four blocks , take it".split()) == (
        "in the little group of four blocks , take it".split()
    )
    assert group_phrases("from that clump , take one".split()) == "from that group , take one".split()
    # A shape word before a noun describes the object.
    assert group_phrases("pick up the square block".split()) == "pick up the square block".split()
    assert group_phrases("the 2 yellows together".split()) == "the pair of yellow ones".split()


def test_the_square_of_four_mixed_blocks_is_the_group_the_colour_counts_in(grounder, mixed_square):
    # Before: "square" was no group noun and the blue one of the square farther from the robot,
    # c03, was read; the square is now its four blocks, the colour and the superlative count
    # among them.
    result = grounder.ground("In the square of four blocks, pick up the blue one closest to you.", mixed_square)
    assert result.object == "c02", (result.object, result.normalized_text, result.reason)
    assert any(p["grounding"] == "{c01, c02, c03, c04}" for p in result.phrases), result.phrases


def test_between_a_group_and_an_object_is_between_its_facing_member_and_the_object(grounder, groups):
    # g14 stands between the green square and the cup (the ring's blue block does not). Before,
    # the cluster was read as one block of it (NOUN 'cluster' as Category(block)); now it is the
    # group, and the conjunction takes its member nearest the cup.
    result = grounder.ground("Pick up the blue block between the cluster of greens and the orange cup.", groups)
    assert result.object == "g14" and result.understood, (result.object, result.reason)
    assert _phrase(result, "NOUN", "cluster")["grounding"] == "Category(group)"


def test_a_comparative_in_a_relative_clause_picks_as_the_superlative(grounder, mixed_square):
    assert group_phrases("the blue one that 's closer to me".split()) == "the blue one that 's closest to me".split()
    assert group_phrases("move it closer to me".split()) == "move it closer to me".split()
    # Before (with the square read as a group): "that 's closer to" was read as farthest, and the
    # square's blue block nearer the gripper, c02, was acted on at p = 0.9.
    result = grounder.ground("In the square of four blocks, pick up the blue one that's closer to me.", mixed_square)
    assert result.object == "c03", (result.object, result.normalized_text)


def test_a_selector_said_after_the_group_picks_among_its_members(grounder, groups):
    # Before: the selector was parsed onto "that pair", where it says nothing (a group is not
    # picked among groups), and "one of that pair" went to the member nearest the gripper, g06.
    result = grounder.ground("take the yellow one of the pair on my right", groups)
    assert "(SEL on my right) (PP of (NP the (NOUN pair)))" in result.parse, result.parse
    assert result.object == "g07" and result.understood, (result.object, result.probability)
    result = grounder.ground("take the yellow one of that pair that's further to my right", groups)
    assert result.object == "g07", (result.object, result.parse)


def test_leave_to_choose_said_after_one_of_the_group_is_no_phrase_of_its_own(grounder, groups):
    # Before: "whichever" became a noun phrase of its own and "Either is fine." a clause
    # ("either" as a verb), and both readings were refused.
    result = grounder.ground("just grab one of the yellow ones in the pair, whichever", groups)
    assert result.object in ("g06", "g07") and result.understood and not result.ambiguous, result.reason
    result = grounder.ground("Could you pick up one of the yellow blocks? Either is fine.", groups)
    assert result.object in ("g06", "g07", "g08") and result.understood and not result.ambiguous, result.reason
    assert "either" not in result.parse


def test_a_group_named_before_its_member_is_said_as_the_member_in_the_group(grounder, groups):
    assert group_phrases("the pair of yellows , the one on your right".split()) == (
        "the one on your right in the pair of yellow ones".split()
    )
    # Before: two noun phrases side by side, neither of them the object ("could not ground",
    # the pair's other block g07 at p = 0.01, ambiguous). The robot's right is -y: g06.
    result = grounder.ground("the 2 yellows together, the one on ur right", groups)
    assert result.object == "g06" and result.understood, (result.object, result.parse)
