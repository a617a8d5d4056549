"""What a set-up sentence names fills a later "the one", with the shipped model: the table the
objects stand on is where they are, not what "the one" is.

The scene is built so that the wrong reading gives another answer: the middle object of the row is
a block when "the one" is not read as a cup.
"""

from __future__ import annotations

from dgg_drake.grounding.dgg import Grounder
from dgg_drake.grounding.setup_sentences import fill_from_context


def test_the_table_in_a_set_up_sentence_does_not_stop_the_one_being_filled(make_world):
    # Before: "of the table" made the set-up name two categories (cup, table), so "the one"
    # stayed bare and the middle of everything on the table was picked.
    context = ["there 's a row of three cups along your side of the table".split()]
    assert fill_from_context("hand me the one in the middle".split(), context) == (
        "hand me the cup in the middle".split()
    )
    world = make_world(
        [
            ("cup_a", "cup", "red", (0.9, -0.2)),
            ("cup_b", "cup", "red", (0.9, 0.05)),
            ("cup_c", "cup", "red", (0.9, 0.3)),
            ("block_a", "block", "red", (0.6, -0.25)),
            ("block_b", "block", "red", (0.6, 0.1)),
            ("block_c", "block", "red", (0.6, 0.45)),
        ]
    )
    text = "There's a row of three cups along your side of the table. Hand me the one in the middle."
    result = Grounder.load().ground(text, world)
    assert (result.command, result.object) == ("pick_up", "cup_b"), (result.normalized_text, result.phrases)
    assert result.understood, result.reason


def test_a_question_about_where_something_is_sets_up_that_one(make_world):
    # Before: the question was read as a command of its own and "that one" pointed at nothing.
    world = make_world(
        [
            ("cup_left", "cup", "red", (0.7, -0.3)),  # the speaker faces the robot: their left is -y
            ("cup_right", "cup", "red", (0.7, 0.3)),
            ("block", "block", "red", (0.55, -0.1)),
        ]
    )
    grounder = Grounder.load()
    for text in ("Which cup is on my left? Pick that one up.", "which cup is on my left? grab that"):
        result = grounder.ground(text, world)
        assert (result.command, result.object) == ("pick_up", "cup_left"), (result.normalized_text, result.phrases)
        assert result.understood, result.reason
        assert result.context[0].startswith("which cup is on my left"), result.context


def test_a_correction_that_describes_the_object_again_means_another_one(make_world):
    # Before: "sorry, I meant the one next to the white can" was read as "the white block next to
    # the white can" with the previous object favoured, so the landmark became the table and the
    # robot kept the block it had picked.
    world = make_world(
        [
            ("red_can", "can", "red", (0.7, -0.3)),
            ("white_can", "can", "white", (0.7, 0.3)),
            ("block_by_red", "block", "white", (0.7, -0.18)),
            ("block_by_white", "block", "white", (0.7, 0.18)),
        ]
    )
    grounder = Grounder.load()
    first = grounder.ground("pick up the white block next to the red can", world)
    assert first.object == "block_by_red", first.phrases
    for text in ("sorry, I meant the one next to the white can", "no, the one next to the white can"):
        result = grounder.ground(text, world, previous=first)
        assert (result.command, result.object) == ("pick_up", "block_by_white"), (
            result.normalized_text,
            result.phrases,
        )
        assert result.understood, result.reason
    # Another kind or another colour, or a "not that one", already tells the two apart: no "other".
    assert "other" not in grounder.ground("no, the red can", world, previous=first).normalized_text
    result = grounder.ground("no wait, not that one, the one next to the white can", world, previous=first)
    assert "other" not in result.normalized_text, result.normalized_text
