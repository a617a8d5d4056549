"""Set-up sentences, long instructions and self-corrections (helper "lang16a", sixteenth session).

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

from dgg_drake.grounding import inline_corrections, setup_sentences, statements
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
