"""Long, chatty instructions with the shipped model: a count said out loud before the ordinal that
picks, a set-up sentence whose place restricts the one picked later, a placement said as where
a thing goes, a manner said before the task, and a place said first with a clause about it.

Each scene is built so that the old reading gives another answer (or none).
"""

from __future__ import annotations

import pytest

from dgg_drake.grounding.dgg import Grounder


@pytest.fixture(scope="module")
def grounder():
    return Grounder.load()


# Two rows of blocks along the table; the speaker stands across it (their left is -y), so the row
# at x = 0.88 is the one closer to the speaker and the one at x = 0.66 the one closer to the robot.
_TWO_ROWS = [
    ("far_1", "block", "green", (0.88, 0.36)),
    ("far_2", "block", "red", (0.88, 0.24)),
    ("far_3", "block", "green", (0.88, 0.12)),
    ("far_4", "block", "green", (0.88, 0.0)),
    ("far_5", "block", "red", (0.88, -0.12)),
    ("far_6", "block", "green", (0.88, -0.24)),
    ("far_7", "block", "green", (0.88, -0.36)),
    ("near_1", "block", "red", (0.66, 0.3)),
    ("near_2", "block", "red", (0.66, 0.18)),
    ("near_3", "block", "green", (0.66, 0.06)),
    ("near_4", "block", "red", (0.66, -0.06)),
    ("near_5", "block", "green", (0.66, -0.18)),
    ("near_6", "block", "red", (0.66, -0.3)),
    ("yellow_1", "block", "yellow", (0.77, 0.2)),
    ("yellow_2", "block", "yellow", (0.77, -0.2)),
]


def test_a_count_said_in_its_own_sentence_is_where_the_ordinal_counts(make_world, grounder):
    # Before: "in the one closer to you , count the red ones from my left" was read as a command of
    # its own ("the one" filled as a block) and could not be grounded; the ordinal counted nothing.
    world = make_world(_TWO_ROWS)
    text = "There are two rows of blocks. In the one closer to you, count the red ones from my left. Pick up the third."
    result = grounder.ground(text, world)
    assert result.normalized_text == "pick up the third red block from my left in the row closer to you"
    # the reds of the robot's row from the speaker's left (-y): near_6, near_4, near_2
    assert (result.command, result.object) == ("pick_up", "near_2"), result.phrases
    assert result.understood, result.reason


def test_a_count_and_the_pick_in_one_sentence(make_world, grounder):
    # Before: the sentence was read as "in the front row" and "count ..." clauses, not understood.
    world = make_world(_TWO_ROWS)
    result = grounder.ground(
        "In the row closer to you, count the green blocks from your left and take the second one.", world
    )
    assert result.normalized_text == "take the second green block from your left in the row closer to you"
    # the robot's left is +y: the greens of its row from there are near_3, near_5
    assert (result.command, result.object) == ("pick_up", "near_5"), result.phrases
    assert result.understood, result.reason


def test_look_at_the_row_then_count_out_loud_then_want_the_ordinal(make_world, grounder):
    # Before: "the one near me" after "look at the row ..." became a command of its own ("the
    # yellow block ... near me") and the counted ordinal lost its row and side.
    world = make_world(_TWO_ROWS)
    text = (
        "Okay, so there are two long rows of blocks. Look at the row that's farther from you, the one near me. "
        "Starting from my right end, count the red blocks: one, two. I want the second red one. Please pick it up."
    )
    result = grounder.ground(text, world)
    # A comparative in a relative clause reads as the superlative (group_phrases): of two rows, the same row.
    assert "second red block from my right end in the row that 's farthest from you" in result.normalized_text
    # the speaker's right is +y: the reds of the speaker's row from there are far_2, far_5
    assert (result.command, result.object) == ("pick_up", "far_5"), (result.normalized_text, result.phrases)
    assert result.understood, result.reason


def test_fold_counting_leaves_text_without_an_ordinal_alone():
    from dgg_drake.grounding.counting import fold_counting  # noqa: PLC0415

    sentences = [["look", "at", "the", "row", "near", "me"], ["pick", "up", "the", "red", "block"]]
    assert fold_counting(sentences) is sentences


def test_the_place_a_set_up_says_first_holds_for_the_one_picked_later(make_world, grounder):
    # Before: "the one at my left end" was filled as "the blue block at my left end" and the row
    # the set-up named was lost, so the blue block at the left end of the other row was picked.
    world = make_world(
        [
            ("far_blue_right", "block", "blue", (0.88, 0.3)),
            ("far_green_1", "block", "green", (0.88, 0.1)),
            ("far_green_2", "block", "green", (0.88, -0.1)),
            ("far_blue_left", "block", "blue", (0.88, -0.3)),
            ("near_blue_right", "block", "blue", (0.66, 0.4)),
            ("near_green_1", "block", "green", (0.66, 0.15)),
            ("near_green_2", "block", "green", (0.66, -0.15)),
            ("near_blue_left", "block", "blue", (0.66, -0.4)),
        ]
    )
    text = "In the row closest to me there's a blue one at each end. Pick up the one at my left end, please."
    result = grounder.ground(text, world)
    assert result.normalized_text == "pick up the blue one in the row closest to me at my left end"
    assert (result.command, result.object) == ("pick_up", "far_blue_left"), result.phrases
    assert result.understood, result.reason


def test_a_set_up_that_lists_what_there_is_stays_the_set_up(make_world, grounder):
    # Before: "a yellow one and an orange one , at opposite ends" was split off as a command, and
    # the text read as two objects to pick.
    world = make_world(
        [
            ("yellow_block", "block", "yellow", (0.6, 0.35)),  # the robot's left (+y)
            ("orange_block", "block", "orange", (0.6, -0.35)),
            ("book", "book", "red", (0.9, 0.0)),
        ]
    )
    text = (
        "There are two blocks on the table, a yellow one and an orange one, at opposite ends. "
        "Take the one on your right."
    )
    result = grounder.ground(text, world)
    assert result.context[0].startswith("there are two blocks on the table , a yellow one and an orange one")
    assert (result.command, result.object) == ("pick_up", "orange_block"), (result.normalized_text, result.phrases)
    assert result.understood, result.reason


def test_where_a_thing_goes_is_a_placement(kitchen, grounder):
    # Before: "the red block can go on the plate" had no verb the model knows and was not grounded.
    result = grounder.ground("Alright, the red block can go on the plate.", kitchen())
    assert result.normalized_text == "put the red block on the plate"
    assert (result.command, result.object, result.reference, result.relation) == (
        "place",
        "red_block",
        "plate",
        "on",
    )
    assert result.understood, result.reason


def test_a_request_said_as_what_i_would_like(make_world, grounder):
    # Before: "what i 'd like is for you to" stayed in front of the verb, and the text was not understood.
    world = make_world(
        [
            ("blue_block", "block", "blue", (0.7, 0.2)),
            ("plate", "plate", "white", (0.7, -0.2)),
            ("bowl", "bowl", "red", (0.9, 0.3)),
        ]
    )
    result = grounder.ground(
        "So what I'd like is for you to put the blue block in the bowl over there on my left.", world
    )
    assert result.normalized_text == "put the blue block in the bowl on my left"
    assert (result.command, result.object, result.reference, result.relation) == (
        "place",
        "blue_block",
        "bowl",
        "in",
    ), result.phrases
    assert result.understood, result.reason


def test_a_manner_said_before_the_task_is_its_manner(make_world, grounder):
    # Before: "take it slow ." was read as the command (a move) and the placement after it was lost;
    # "carefully now , go slow , and set it down" was read as a move with no place.
    world = make_world(
        [
            ("bottle", "bottle", "green", (0.6, 0.0)),
            ("plate", "plate", "white", (0.75, -0.25)),
            ("cup", "cup", "red", (0.8, 0.3)),
        ],
        holding="bottle",
    )
    result = grounder.ground(
        "There's someone standing right there, so take it slow, okay? Put the bottle down near the plate.", world
    )
    assert (result.command, result.object, result.reference, result.relation, result.speed) == (
        "place",
        "bottle",
        "plate",
        "near",
        "slow",
    ), (result.normalized_text, result.phrases)
    result = grounder.ground("Okay, carefully now, go slow, and set it down right beside the cup.", world)
    assert result.normalized_text.startswith("set it down right beside the cup")
    assert (result.command, result.reference, result.relation, result.speed) == ("place", "cup", "next_to", "slow")


def test_a_place_said_first_with_a_clause_about_it(make_world, grounder):
    # Before: ", which has a gap at my right end ," stopped the place said first being moved after
    # the object, and "that row" pointed at nothing: the text was read as a placement of nothing.
    world = make_world(
        [
            ("back_left", "block", "white", (0.9, -0.3)),  # the speaker's left is -y
            ("back_middle", "block", "orange", (0.9, 0.0)),
            ("middle_left", "block", "purple", (0.75, -0.3)),
            ("middle_2", "block", "white", (0.75, -0.1)),
            ("middle_3", "block", "orange", (0.75, 0.1)),
            ("middle_right", "block", "purple", (0.75, 0.3)),
            ("front_left", "block", "orange", (0.6, -0.3)),
            ("front_2", "block", "white", (0.6, -0.1)),
            ("front_right", "block", "purple", (0.6, 0.3)),
        ]
    )
    text = "In the row furthest from me, which has a gap at my right end, pick up the block at my left end of that row."
    result = grounder.ground(text, world)
    assert result.normalized_text == "pick up the block at my left end of the row furthest from me"
    assert (result.command, result.object) == ("pick_up", "front_left"), result.phrases
    assert result.understood, result.reason


def test_a_terse_list_of_what_picks_the_object_out(make_world, grounder):
    # Before: "green , my left end , row closest to me" had no verb and no preposition and was
    # read as a "keep" of nothing.
    world = make_world(_TWO_ROWS)
    result = grounder.ground("green, my left end, row closest to me", world)
    assert result.normalized_text == "the green one at my left end in the row closest to me"
    # the speaker's row is the one at x = 0.88; their left is -y
    assert (result.command, result.object) == ("pick_up", "far_7"), result.phrases
    assert result.understood, result.reason
