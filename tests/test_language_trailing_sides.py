"""A side phrase after the object's place phrases selects the object, not the row or landmark before it.

"the blue block in the near row on my right": the near row is already singled out by "near", so "on
my right" says which blue block of that row is meant (read into the row's selector, it chose a row
by its side and then a blue block of the wrong row). The same after a comma ("the block at the end
of the line nearest to you, on my left"), where it was read as a place on the table. A verb that
places keeps the side with the landmark it follows ("put it on the plate on my right"). "over"
said before a side's preposition ("the red block over on my left") only says "across there".
"""

from __future__ import annotations

import pytest

from dgg_drake.grounding.dgg import Grounder


@pytest.fixture(scope="module")
def grounder():
    return Grounder.load()


@pytest.fixture(scope="module")
def two_rows(make_world):
    # Speaker at x = 1.6 facing the robot: the speaker's right is +y, the near row (x = 0.9) theirs.
    return make_world(
        [
            ("blue_near_right", "block", "blue", (0.90, 0.30)),
            ("red_near", "block", "red", (0.90, 0.12)),
            ("green_near", "block", "green", (0.90, -0.08)),
            ("blue_near_left", "block", "blue", (0.90, -0.28)),
            ("blue_far_right", "block", "blue", (0.65, 0.32)),
            ("yellow_far", "block", "yellow", (0.65, 0.14)),
            ("blue_far_middle", "block", "blue", (0.65, -0.04)),
            ("red_far", "block", "red", (0.65, -0.24)),
        ]
    )


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        ("grab the blue block in the near row on my right", "blue_near_right"),
        ("grab the blue block in the near row, on my left", "blue_near_left"),
        ("pick up the blue one in the back row on my left", "blue_far_middle"),
    ],
)
def test_a_side_after_a_selected_row_selects_within_the_row(grounder, two_rows, text, expected):
    result = grounder.ground(text, two_rows)
    assert result.understood and not result.ambiguous
    assert result.object == expected


def test_a_side_after_a_selected_row_is_the_objects_selector(grounder):
    tree = grounder.parse("grab the blue block in the near row on my right").root.bracketed()
    assert "(NOUN block) (SEL on my right) (PP in (NP the (SEL near) (NOUN row)))" in tree


def test_a_side_said_after_a_comma_is_the_objects_selector_not_a_place(grounder):
    tree = grounder.parse("pick up the block at the end of the line nearest to you, on my left").root.bracketed()
    # The end of the row is said as the parser's own "at my left end of the row" (row_phrases.py).
    assert "(NP the (NOUN block) (SEL at my left end)" in tree


def test_a_verb_that_places_keeps_the_side_with_its_landmark(grounder):
    tree = grounder.parse("put it on the plate on my right").root.bracketed()
    assert "(PP on (NP the (NOUN plate) (SEL on my right)))" in tree


@pytest.fixture(scope="module")
def two_reds(make_world):
    # The speaker's left is the robot's right (-y).
    return make_world(
        [
            ("red_speaker_left", "block", "red", (0.85, -0.3)),
            ("red_speaker_right", "block", "red", (0.75, 0.25)),
            ("plate", "plate", "white", (0.9, 0.05)),
        ],
        holding=None,
    )


def test_over_before_a_side_is_a_particle_of_the_place(grounder, two_reds):
    # Read with "over", the side was lost and the robot asked about the two red blocks.
    result = grounder.ground("grab the red block over on my left", two_reds)
    assert result.understood and not result.ambiguous
    assert result.object == "red_speaker_left"


def test_over_before_its_own_landmark_is_still_above(grounder):
    assert "(PP over (NP the (NOUN plate)))" in grounder.parse("put it over the plate").root.bracketed()
