"""Corrections in a conversation and rows named by who they are near (wrong_remarks.py,
row_phrases._owned_rows, clause_parser._of_phrases_into_landmarks).

"stop, that is the wrong one" stops (it was read as "stop the wrong red cup", not understood);
"sorry, wrong one! I meant the red one in the middle row" corrects to the red block in the middle
row ("wrong" had been the verb); "no, not the plate. in the bowl instead" puts the held block in
the bowl (the first sentence had been a request for the plate). "in my row" and "in your row"
ground different rows (both had grounded the same one), and "to my left of the red block at my
left end of your row" keeps "of your row" with the red block (it had gone to the object "it").
"""

from __future__ import annotations

import pytest

from dgg_drake.grounding import clause_parser, row_phrases, wrong_remarks
from dgg_drake.grounding.commands import ground_conversation
from dgg_drake.grounding.dgg import Grounder


@pytest.fixture(scope="module")
def grounder():
    return Grounder.load()


def _last(grounder, world, lines, holding=None):
    return ground_conversation(grounder, world, lines, holding=holding)[-1]


def test_a_remark_that_it_is_the_wrong_one_is_the_word_no():
    assert wrong_remarks.as_correction_word("stop , that is the wrong one".split()) == "stop , no".split()
    assert wrong_remarks.as_correction_word("sorry , wrong one ! i meant".split()) == "sorry , no ! i meant".split()
    tokens = "pick up the wrong one".split()
    assert wrong_remarks.as_correction_word(tokens) is tokens


def test_a_rejection_sentence_joins_the_sentence_after_it():
    sentences = [["no", ",", "not", "the", "plate"], ["in", "the", "bowl", "instead"]]
    assert wrong_remarks.join_rejection(sentences) == [
        ["no", ",", "not", "the", "plate", ",", "in", "the", "bowl", "instead"]
    ]


_KITCHEN = [
    ("red_cup", "cup", "red", (0.7, 0.2)),
    ("white_cup", "cup", "white", (0.7, -0.2)),
    ("plate", "plate", "white", (0.9, 0.25)),
    ("bowl", "bowl", "blue", (0.85, -0.3)),
    ("green_block", "block", "green", (0.6, 0.0)),
]


def test_stop_that_is_the_wrong_one_stops(grounder, make_world):
    result = _last(grounder, make_world(_KITCHEN), ["pick up the red cup", "stop, that is the wrong one"])
    assert result.command == "stop"
    assert result.understood


def test_not_the_plate_then_in_the_bowl_instead_corrects_the_place(grounder, make_world):
    world = make_world(_KITCHEN, holding="green_block")
    result = _last(
        grounder, world, ["put it on the plate", "wait, no, not the plate. in the bowl instead"], holding="green_block"
    )
    assert (result.command, result.object, result.reference, result.relation) == ("place", "green_block", "bowl", "in")


# Two rows of blocks, the speaker at x = 1.6 (near the front row at x = 0.88); the speaker's right is +y.
_ROWS = [
    *(
        (f"front_{k}", "block", colour, (0.88, y))
        for k, (colour, y) in enumerate(
            [("green", 0.3), ("red", 0.15), ("green", 0.0), ("green", -0.15), ("red", -0.3)]
        )
    ),
    *(
        (f"back_{k}", "block", colour, (0.62, y))
        for k, (colour, y) in enumerate([("red", 0.3), ("green", 0.15), ("red", 0.0), ("green", -0.15), ("red", -0.3)])
    ),
]


def test_my_row_and_your_row_are_the_rows_nearest_each_of_us():
    assert row_phrases._owned_rows("in my row".split()) == "in the row closest to me".split()
    assert row_phrases._owned_rows("the row nearer you".split()) == "the row closest to you".split()


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        ("take the second green from my right in my row", "front_2"),
        ("take the second green from my right in your row", "back_3"),
    ],
)
def test_a_row_named_by_its_owner_is_that_row(grounder, make_world, text, expected):
    result = _last(grounder, make_world(_ROWS), [text])
    assert (result.command, result.object) == ("pick_up", expected)


def test_an_of_phrase_after_a_place_phrase_belongs_to_its_landmark(grounder):
    parse = grounder.parse("put it down 5 cm to my left of the red block at my left end of the row closest to you")
    assert "(NP it)" in parse.root.bracketed()
    assert "(PP of (NP the (NOUN row)" in parse.root.bracketed()
    assert clause_parser._of_phrases_into_landmarks([]) == []


# "the other cup" after "the white cup" when the other cup is red: the other of its kind (Scene.other_of_previous).
_TWO_CUPS = [
    ("white_cup", "cup", "white", (0.62, -0.25)),
    ("red_cup", "cup", "red", (0.7, 0.25)),
    ("can", "can", "blue", (0.8, 0.0)),
    ("plate", "plate", "yellow", (0.86, -0.3)),
]


@pytest.mark.parametrize("text", ["wait, not that one, the other cup", "no, the other cup"])
def test_the_other_cup_may_differ_in_colour_when_no_mate_shares_it(grounder, make_world, text):
    result = _last(grounder, make_world(_TWO_CUPS), ["grab the white cup", text])
    assert (result.command, result.object) == ("pick_up", "red_cup")
    assert result.understood and not result.ambiguous


def test_a_correction_that_names_the_colour_is_no_other_one(grounder, make_world):
    result = _last(grounder, make_world(_TWO_CUPS), ["grab the white cup", "oops, no, the red one"])
    assert (result.command, result.object) == ("pick_up", "red_cup")
    assert result.understood and not result.ambiguous


def test_a_row_said_first_as_where_to_look_is_the_place_of_the_object():
    tokens = "in the row closest to you , the second green from my right".split()
    assert row_phrases._row_said_alone(tokens) == "the second green from my right in the row closest to you".split()


def test_in_the_row_nearer_you_then_the_object_picks_it_from_that_row(grounder, make_world):
    result = _last(grounder, make_world(_ROWS), ["in the row nearer you, the second green from my right"])
    assert (result.command, result.object) == ("pick_up", "back_3")
