"""Places and sides said in other words, with the shipped model.

- A relation said again with whose view it is: "ten centimetres to the left of the cup, left from
  where I'm standing", "in front of the box, in front from my side", "behind the bowl, behind as
  seen from me", "the leftmost cup, left from the robot's side". The restated word is read as part
  of the view, not as a second relation, a direction or a region of the table.
- Intensifiers and hedges ("right next to", "just in front of", "right there", "just put it")
  stress a place or a command: they are neither a direction nor a clause of "it".
- A side of a landmark in someone's view ("on your right side of the bowl") and the end of a line
  on a side ("on the end to your left").

The robot stands at the origin facing +x (its left is +y); the speaker stands across the table at
x = 1.6 m facing the robot, so the two views disagree.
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
    ("text", "reference", "relation", "perspective"),
    [
        # Before: "in front from my side" was a second place ("the front" of the table), so the
        # command was refused or put the block by the table's edge.
        ("Place it 15 cm in front of the box, in front from my side.", "box", "in_front_of", "speaker"),
        ("put it in front of the box, in front from my side", "box", "in_front_of", "speaker"),
        ("Place it five inches behind the bowl, behind as seen from me.", "bowl", "behind", "speaker"),
        ("put it behind the cup, behind from my side", "cup", "behind", "speaker"),
        # Before: "right" was a move to the right, or "right next to the box" a clause of "it" and
        # the place had no landmark (not understood).
        ("put it right next to the box", "box", "next_to", None),
        ("put it just in front of the box", "box", "in_front_of", None),
        ("set it down right on the box", "box", "on", None),
        ("just put it in the bowl", "bowl", "in", None),
    ],
)
def test_a_place_said_otherwise_is_the_place(grounder, landmarks, text, reference, relation, perspective):
    result = grounder.ground(text, landmarks)
    assert result.understood, (result.reason, result.parse)
    assert (result.command, result.object, result.reference, result.relation, result.direction) == (
        "place",
        "red_block",
        reference,
        relation,
        None,
    ), result.parse
    if perspective:
        assert result.perspective == perspective, result.parse


def test_right_there_is_there_not_a_direction(grounder):
    for text in ("put it right there", "right there, let it go"):
        tree = grounder.parse(text).root.bracketed()
        assert "(NP there)" in tree and "MOD right" not in tree, tree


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


@pytest.fixture(scope="module")
def bowl_between(make_world):
    # Red blocks round the bowl (red_plus_y on the robot's left, the speaker's right), and one far
    # out on the robot's right side of the table, right of everything but not beside the bowl.
    return make_world(
        [
            ("bowl", "bowl", "gray", (0.8, 0.0)),
            ("red_plus_y", "block", "red", (0.8, 0.2)),
            ("red_minus_y", "block", "red", (0.8, -0.2)),
            ("red_near", "block", "red", (0.62, 0.0)),
            ("red_far", "block", "red", (0.98, 0.0)),
            ("red_edge", "block", "red", (0.7, -0.5)),
        ]
    )


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        ("grab the red one on your right side of the bowl", "red_minus_y"),
        ("grab the red one on your left side of the bowl", "red_plus_y"),
        ("grab the red one on my right side of the bowl", "red_plus_y"),
    ],
)
def test_a_side_of_a_landmark_in_someones_view(grounder, bowl_between, text, expected):
    # Before: "your right side" was a region of the table and "of the bowl" a second phrase.
    result = grounder.ground(text, bowl_between)
    assert result.understood, (result.reason, result.parse)
    assert result.object == expected, result.parse


def test_the_end_of_a_line_on_a_side(grounder, make_world):
    # A line of three blocks across the table; the robot's left end is end_plus_y.
    world = make_world(
        [
            ("end_plus_y", "block", "blue", (0.7, 0.2)),
            ("middle", "block", "orange", (0.7, 0.05)),
            ("end_minus_y", "block", "blue", (0.7, -0.1)),
        ]
    )
    tree = grounder.parse(grounder._read("take the one on the end to your left", ()).normalized).root.bracketed()
    assert "(SEL at your left end)" in tree, tree
    result = grounder.ground("take the one on the end to your left", world)
    assert result.understood and result.object == "end_plus_y", (result.reason, result.parse)
