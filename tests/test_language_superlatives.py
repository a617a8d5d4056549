"""Superlatives and ordinals said in words the corpus rarely uses, read as the corpus's own forms.

The scenes put the objects so that the wrong reading gives another object: for "frontmost", the
yellow block nearest the robot against the one nearest the speaker; for a comparative said after an
ambiguous line, the robot's guess (the green block nearest the gripper) against the one the words
describe; for an ordinal whose side is said after the place ("in the back row from your right"), the
count along the robot's right against a row selector.
"""

from __future__ import annotations

import pytest

from dgg_drake.grounding.dgg import Grounder


@pytest.fixture(scope="module")
def grounder():
    return Grounder.load()


@pytest.fixture(scope="module")
def two_rows(make_world):
    # Speaker at x = 1.6 facing the robot: the speaker's front is the +x side, the robot's the -x side.
    return make_world(
        [
            ("red_back", "block", "red", (0.62, 0.3)),
            ("yellow_back", "block", "yellow", (0.63, -0.16)),
            ("blue_back", "block", "blue", (0.61, 0.02)),
            ("green_middle", "block", "green", (0.76, 0.15)),
            ("yellow_middle", "block", "yellow", (0.77, -0.3)),
            ("red_front", "block", "red", (0.9, 0.2)),
            ("yellow_front", "block", "yellow", (0.91, -0.14)),
            ("blue_front", "block", "blue", (0.89, 0.0)),
        ]
    )


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        ("frontmost yellow block", "yellow_front"),
        ("pick up the frontmost red block", "red_front"),
        ("grab the backmost yellow block", "yellow_back"),
        ("the rearmost blue block", "blue_back"),
    ],
)
def test_a_side_superlative_without_an_owner_is_the_speakers_side(grounder, two_rows, text, expected):
    result = grounder.ground(text, two_rows)
    assert result.understood and not result.ambiguous
    assert result.object == expected


def test_a_side_superlative_goes_after_its_noun_in_the_corpus_form(grounder):
    assert "(SEL furthest to my front)" in grounder.parse("pick up the frontmost yellow block").root.bracketed()


@pytest.fixture(scope="module")
def two_greens(make_world):
    # The gripper at x = 0.5 is nearest green_near_robot, so an ambiguous "the green block" guesses it.
    return make_world(
        [
            ("green_near_robot", "block", "green", (0.63, 0.0)),
            ("green_near_speaker", "block", "green", (0.92, -0.12)),
            ("red_block", "block", "red", (0.75, 0.3)),
        ]
    )


def test_a_comparative_after_an_ambiguous_line_chooses_by_its_words_not_the_guess(grounder, two_greens):
    first = grounder.ground("can you pick up the green block", two_greens)
    assert first.ambiguous and first.object == "green_near_robot"
    second = grounder.ground("pick up the green block that is closer to me", two_greens, previous=first)
    assert second.understood and not second.ambiguous
    assert second.object == "green_near_speaker"


@pytest.fixture(scope="module")
def two_blue_rows(make_world):
    # The robot's right is -y; the back row (the speaker's far side) is the one nearest the robot.
    return make_world(
        [
            ("back_blue_left", "block", "blue", (0.62, 0.3)),
            ("back_blue_middle", "block", "blue", (0.63, 0.1)),
            ("back_blue_right", "block", "blue", (0.64, -0.1)),
            ("front_blue_left", "block", "blue", (0.92, 0.25)),
            ("front_blue_middle", "block", "blue", (0.91, 0.05)),
            ("front_blue_right", "block", "blue", (0.9, -0.15)),
            ("red_block", "block", "red", (0.78, -0.3)),
        ]
    )


@pytest.mark.parametrize(
    "text",
    ["pick up the third blue block in the back row from your right", "3rd blue in the back row from ur right"],
)
def test_an_ordinals_side_said_after_its_place_counts_the_ordinal(grounder, two_blue_rows, text):
    result = grounder.ground(text, two_blue_rows)
    assert result.understood and not result.ambiguous
    assert result.object == "back_blue_left"
