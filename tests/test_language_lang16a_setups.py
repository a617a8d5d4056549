"""Set-up sentences, long instructions and self-corrections (helper "lang16a", fifteenth session).

* A sentence inside one line that starts with a correction word takes back the command said
  before it: "put it in the bowl. actually no, on the plate" puts it on the plate (the first
  command was the task before).
* A question with a superlative sets up the object a later "that one" points at: "Which red
  block is farthest from you? Pick that one up." (was not understood: "that one" had nothing).
* A set-up sentence may name its object by colour and "one" ("There's a red one hiding near the
  plate."), and say where it is with a participle before the place.
* A sentence about the speaker before the set-up ("I'm trying to sort these ...") is a remark,
  not a clause of the task, and does not hide the set-up after it.
* "The red mug is on my right, behind the bowl." sets the scene (a copula and a place), not a
  command of its own.
"""

from __future__ import annotations

import pytest

from dgg_drake.grounding import inline_corrections, setup_sentences, statements, wanted_done
from dgg_drake.grounding.dgg import Grounder


@pytest.fixture(scope="module")
def grounder():
    return Grounder.load()


# The speaker stands at x = 1.6, the robot at x = 0: red_far is the red block farthest from the robot.
_TABLE = [
    ("plate", "plate", "white", (0.8, 0.3)),
    ("bowl", "bowl", "white", (0.8, -0.3)),
    ("red_by_plate", "block", "red", (0.75, 0.18)),
    ("red_far", "block", "red", (1.1, -0.1)),
    ("red_near", "block", "red", (0.5, 0.05)),
    ("blue_block", "block", "blue", (0.6, -0.15)),
]


def _no_tags(tokens):
    return [""] * len(tokens)


def test_a_correction_inside_a_line_takes_back_the_command_before_it():
    before, said = inline_corrections.take_back(
        [["put", "it", "in", "the", "bowl"]], ["no", ",", "the", "plate"], _no_tags
    )
    assert before == [] and said == ["put", "it", "on", "the", "plate"]


def test_a_correction_after_a_sentence_that_is_no_command_takes_nothing_back():
    sentences = [["the", "red", "one"]]
    assert inline_corrections.take_back(sentences, ["on", "the", "plate"], _no_tags) == (
        sentences,
        ["on", "the", "plate"],
    )


@pytest.mark.parametrize(
    ("text", "reference", "relation"),
    [
        ("put it in the bowl. actually no, on the plate", "plate", "on"),
        ("put it on the plate. wait, no, into the bowl", "bowl", "in"),
        ("put it in the bowl... no wait, the plate. put it on the plate", "plate", "on"),
    ],
)
def test_the_place_said_last_in_a_self_corrected_line_is_the_place(grounder, make_world, text, reference, relation):
    result = grounder.ground(text, make_world(_TABLE, holding="blue_block"))
    assert result.understood
    assert (result.command, result.object, result.reference, result.relation) == (
        "place",
        "blue_block",
        reference,
        relation,
    )


def test_a_question_with_a_superlative_describes_the_object_that_one_points_at():
    assert setup_sentences.question_object("which red block is farthest from you ?".split()) == [
        "the",
        "red",
        "block",
        "farthest",
        "from",
        "you",
    ]


def test_that_one_after_a_question_with_a_superlative_is_the_object_asked_about(grounder, make_world):
    result = grounder.ground("Which red block is farthest from you? Pick that one up.", make_world(_TABLE))
    assert result.understood
    assert (result.command, result.object) == ("pick_up", "red_far")


def test_a_set_up_may_name_its_object_by_colour_and_one():
    sentence = "there 's a red one hiding near the plate".split()
    tags = ["EX", "BE", "DT", "JJ", "NN", "VB", "IN", "DT", "NN"]
    assert setup_sentences.described_objects(sentence, tags) == [["the", "red", "one", "near", "the", "plate"]]


def test_a_sentence_about_the_speaker_is_a_statement_and_a_request_is_not():
    assert statements.is_statement("i 'm trying to sort these by colour".split())
    assert statements.is_statement("my desk is a mess".split())
    assert not statements.is_statement("he wants the one in the back row".split())
    assert not statements.is_statement("my left one , grab it".split())


def test_that_one_after_a_remark_and_a_set_up_is_the_object_the_set_up_describes(grounder, make_world):
    text = (
        "Okay, I'm trying to sort these by colour and I've decided the reds go first. "
        "There's a red one kind of hiding near the plate. Could you pick that one up for me?"
    )
    result = grounder.ground(text, make_world(_TABLE))
    assert result.understood
    assert (result.command, result.object) == ("pick_up", "red_by_plate")


def test_where_an_object_is_said_with_a_copula_sets_the_scene():
    assert setup_sentences.describes_place("the red mug is on my right , behind the bowl".split())
    assert not setup_sentences.describes_place("the red ones go in the bowl".split())
    assert not setup_sentences.describes_place("put the mug on the plate".split())


_KITCHEN = [
    ("mug", "mug", "red", (0.75, -0.25)),
    ("bowl", "bowl", "white", (0.9, -0.2)),
    ("plate", "plate", "white", (0.7, 0.25)),
    ("bottle", "bottle", "green", (0.6, 0.0)),
]


def test_a_command_after_a_sentence_saying_where_its_object_is_is_the_task(grounder, make_world):
    text = (
        "The red mug is on my right, behind the bowl from where I'm standing. "
        "Could you pick the mug up and put it on the white plate?"
    )
    result = grounder.ground(text, make_world(_KITCHEN))
    assert result.understood
    assert (result.command, result.object) == ("pick_up", "mug")
    assert [(c.command, c.reference, c.relation) for c in result.clauses][-1] == ("place", "plate", "on")


# --- what stays, confirmations, a topic with commas, "X put on Y", "do that slowly" ---------------

_GROUPS = [
    ("blue_block", "block", "blue", (0.8, 0.0)),
    ("red_a", "block", "red", (0.8, 0.08)),
    ("red_b", "block", "red", (0.8, -0.08)),
    ("red_c", "block", "red", (0.72, 0.0)),
    ("red_alone", "block", "red", (1.15, -0.4)),
    ("book", "book", "blue", (0.6, 0.35)),
    ("plate", "plate", "white", (0.95, 0.35)),
]


def test_parts_that_say_what_stays_or_confirm_the_object_are_asides():
    assert statements.says_left_alone("leave all the others alone".split())
    assert statements.says_left_alone("the red ones around the blue block are fine where they are".split())
    assert not statements.says_left_alone("leave it on the plate".split())
    assert statements.confirms("that 's the one that bugs me".split())
    assert statements.confirms("just that one".split())
    assert not statements.confirms("the one nearest to me".split())
    assert not statements.confirms("that one".split())


def test_a_command_after_what_stays_and_a_described_object_acts_on_that_object(grounder, make_world):
    text = (
        "The reds around the blue block are fine where they are, leave them. The red one that's off by "
        "itself, nearest to me, that's the one that bugs me. Pick it up and put it on the book."
    )
    result = grounder.ground(text, make_world(_GROUPS))
    assert result.understood
    assert (result.command, result.object) == ("pick_up", "red_alone")
    assert [(c.reference, c.relation) for c in result.clauses][-1] == ("book", "on")


def test_a_participle_after_a_wanted_object_says_what_to_do_with_it():
    assert (
        wanted_done.as_command("the block put on the white plate".split()) == "put the block on the white plate".split()
    )
    assert (
        wanted_done.as_command("the blue block to go in the bowl".split()) == "put the blue block in the bowl".split()
    )
    assert wanted_done.as_command("the can , picked up and put into the bowl".split()) == (
        "pick up the can and put it into the bowl".split()
    )
    assert wanted_done.as_command("put the block on the plate".split()) == "put the block on the plate".split()


def test_i_would_like_the_block_put_on_the_plate_is_a_placement(grounder, make_world):
    text = "I'd like the red block that is farthest from you put on the plate. Can you do that slowly?"
    result = grounder.ground(text, make_world(_TABLE))
    assert result.understood
    assert (result.command, result.object, result.reference, result.relation, result.speed) == (
        "place",
        "red_far",
        "plate",
        "on",
        "slow",
    )


_CUPS = [
    ("red_cup", "cup", "red", (0.7, 0.2)),
    ("white_cup", "cup", "white", (0.75, -0.2)),
    ("plate", "plate", "white", (0.9, 0.0)),
    ("laptop", "laptop", "gray", (0.6, -0.45)),
]


def test_a_statement_said_first_in_a_sentence_leaves_the_request_after_it(grounder, make_world):
    text = (
        "I'm going to pour something, so I'll need the red cup. "
        "Please pick it up, carefully, and bring it over onto the plate, and keep it upright."
    )
    result = grounder.ground(text, make_world(_CUPS))
    assert result.understood
    assert (result.command, result.object) == ("pick_up", "red_cup")
    assert [(c.reference, c.relation) for c in result.clauses if c.reference is not None][-1] == ("plate", "on")


def test_a_dont_after_a_statement_is_kept_with_the_command_after_it(grounder, make_world):
    text = (
        "Okay, I've got to type something in a second, so whatever you do, don't set that cup down on my "
        "laptop. Just put it on the plate."
    )
    result = grounder.ground(text, make_world(_CUPS, holding="red_cup"))
    assert result.understood
    assert (result.command, result.object, result.reference) == ("place", "red_cup", "plate")
    assert "laptop" in result.avoid and any(c.negated for c in result.clauses)


# The speaker stands at (1.6, 0): near_end, not the middle of the near row, is the block closest to them.
_ROWS = [
    ("near_end", "block", "red", (1.05, -0.05)),
    ("near_middle", "block", "blue", (1.05, 0.15)),
    ("near_other_end", "block", "green", (1.05, 0.35)),
    ("far_end", "block", "yellow", (0.65, -0.05)),
    ("far_middle", "block", "red", (0.65, 0.15)),
    ("far_other_end", "block", "blue", (0.65, 0.35)),
]


def test_that_row_is_the_row_the_set_up_looked_at():
    context = [
        ["look", "at", "the", "row", "right", "in", "front", "of", "me", ",", "the", "one", "closest", "to", "me"]
    ]
    tokens = "grab the block in the middle of that row".split()
    assert setup_sentences.resolve_group_pointer(tokens, context) == (
        "grab the block in the middle of the row closest to me".split()
    )


def test_the_block_in_the_middle_of_that_row_after_look_at_the_row(grounder, make_world):
    text = (
        "So there are two rows of blocks on the table. Look at the row right in front of me, the one "
        "closest to me. The block in the middle of that row, could you grab that one?"
    )
    result = grounder.ground(text, make_world(_ROWS))
    assert result.understood
    assert (result.command, result.object) == ("pick_up", "near_middle")


_DESK = [
    ("laptop", "laptop", "gray", (0.75, -0.1)),
    ("orange_block", "block", "orange", (0.7, 0.12)),
    ("mug", "mug", "red", (0.9, 0.35)),
    ("green_block", "block", "green", (0.55, -0.4)),
]


def test_a_side_said_again_after_an_opener_joins_the_sentence_before(grounder, make_world):
    text = (
        "I'm about to open my laptop and I don't want anything near it. The orange block is right beside "
        "it, on your side... well, your left. Could you grab it and put it next to the mug instead?"
    )
    result = grounder.ground(text, make_world(_DESK))
    assert result.understood
    assert (result.command, result.object) == ("pick_up", "orange_block")
    assert [(c.reference, c.relation) for c in result.clauses if c.reference is not None][-1] == ("mug", "next_to")
