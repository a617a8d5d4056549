"""A relation said again with whose view it is (", in front from my side"), with the shipped model.

People name a relation and then, as an afterthought, say it again with the view it is meant in:
"ten centimetres to the left of the cup, left from where I'm standing", "in front of the box, in
front from my side", "behind the bowl, behind as seen from me", "the leftmost cup, left from the
robot's side". The restated word is read as part of the view, not as a second relation, a
direction or a region of the table. The robot stands at the origin facing +x (its left is +y);
the speaker stands across the table at x = 1.6 m facing the robot, so the two views disagree.
"""

from __future__ import annotations

import pytest

from dgg_drake.grounding.dgg import Grounder


@pytest.fixture(scope="module")
def grounder():
    return Grounder.load()


@pytest.fixture(scope="module")
def landmarks(make_world):
    return make_world(
        [
            ("red_block", "block", "red", (0.6, 0.1)),
            ("box", "box", "brown", (0.85, -0.2)),
            ("cup", "cup", "white", (0.8, 0.25)),
            ("bowl", "bowl", "gray", (0.75, 0.0)),
        ],
        holding="red_block",
    )


@pytest.mark.parametrize(
    ("text", "reference", "relation"),
    [
        ("Place it 15 cm in front of the box, in front from my side.", "box", "in_front_of"),
        ("put it in front of the box, in front from my side", "box", "in_front_of"),
        ("Place it five inches behind the bowl, behind as seen from me.", "bowl", "behind"),
        ("put it behind the cup, behind from my side", "cup", "behind"),
    ],
)
def test_a_front_or_back_said_again_with_the_speakers_view(grounder, landmarks, text, reference, relation):
    # Before: "in front from my side" was a second place ("the front" of the table), so the
    # command was refused or put the block by the table's edge.
    result = grounder.ground(text, landmarks)
    assert result.understood, (result.reason, result.parse)
    assert (result.command, result.object, result.reference, result.relation) == (
        "place",
        "red_block",
        reference,
        relation,
    ), result.parse
    assert result.perspective == "speaker", result.parse


def test_a_left_said_again_is_the_speakers_left(grounder, landmarks):
    result = grounder.ground(
        "Place it ten centimetres to the left of the cup, left from where I'm standing.", landmarks
    )
    assert result.understood, (result.reason, result.parse)
    assert (result.reference, result.relation, result.perspective) == ("cup", "left_of", "speaker")
    assert result.direction is None, result.parse  # the restated "left" is no move to the left
    assert result.distance_m == pytest.approx(0.10)


def test_the_leftmost_said_again_from_the_robots_side(grounder, make_world):
    # The robot's leftmost cup (largest y) is the speaker's rightmost.
    world = make_world(
        [
            ("cup_a", "cup", "white", (0.7, 0.3)),
            ("cup_b", "cup", "white", (0.75, 0.0)),
            ("cup_c", "cup", "white", (0.7, -0.3)),
        ]
    )
    result = grounder.ground("Bring me the leftmost cup, left from the robot's side.", world)
    assert result.understood, (result.reason, result.parse)
    assert result.object == "cup_a", result.parse


def test_a_size_selector_does_not_take_the_relations_view(grounder):
    # "the big box, from my side": the view belongs to "in front of", not to "big".
    tree = grounder.parse("put it in front of the big box, from my side").root.bracketed()
    assert "(SEL big)" in tree, tree
    assert "in front of , from my side" in tree, tree
