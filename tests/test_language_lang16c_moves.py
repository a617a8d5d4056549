"""Moves said again and moves said without a verb, and "put it back" (move_phrases.py).

"another 5 cm toward you" and "a bit further to my left, maybe 5 more centimetres" after a move
move the same object again; "push the cup a little further from me, like 5 cm" goes away from the
speaker; "cup, 5 cm to my right" is a move of the cup; "put it back" and "put it down right where
it was" put the held object down. The old readings: a pick-up of some block for the first two
(the amount was a noun phrase "another 5", the follow-up had no object), a pick-up with the
selector "farther from me", a pick-up of the cup, and a `move` whose direction was "back".
"""

from __future__ import annotations

import pytest

from dgg_drake.grounding import move_phrases
from dgg_drake.grounding.commands import ground_conversation
from dgg_drake.grounding.dgg import Grounder


@pytest.fixture(scope="module")
def grounder():
    return Grounder.load()


_TABLE = [
    ("cup", "cup", "white", (0.62, 0.25)),
    ("plate", "plate", "blue", (0.9, -0.2)),
    ("red_block", "block", "red", (0.75, -0.05)),
    ("green_block", "block", "green", (0.7, 0.1)),
    ("blue_block", "block", "blue", (0.85, 0.3)),
]


def _last(grounder, make_world, lines, holding=None):
    return ground_conversation(grounder, make_world(_TABLE, holding=holding), lines, holding=holding)[-1]


def test_amounts_said_again_become_plain_amounts():
    assert move_phrases.again_amounts("another 5 cm toward you".split()) == "5 cm toward you".split()
    assert move_phrases.again_amounts("maybe 5 more centimetres".split()) == "maybe 5 centimetres".split()
    assert move_phrases.again_amounts("a bit further to my left".split()) == "a bit to my left".split()
    assert move_phrases.again_amounts("push it a little further from me".split()) == (
        "push it a little away from me".split()
    )
    assert move_phrases.again_amounts("a bit more . another 5 cm toward you".split()) == "5 cm toward you".split()
    # after a noun, "further from me" selects: it stays
    assert move_phrases.again_amounts("the block further from me".split()) == "the block further from me".split()


def test_a_follow_up_of_only_an_amount_and_a_way_moves_it():
    assert move_phrases.move_it_on("5 cm toward you".split(), True) == "move it 5 cm toward you".split()
    assert move_phrases.move_it_on("move a bit up".split(), True) == "move it a bit up".split()
    assert move_phrases.move_it_on("move a bit up".split(), False) == "move a bit up".split()
    assert move_phrases.move_it_on("put it on the plate".split(), True) == "put it on the plate".split()


def test_another_distance_moves_the_object_of_the_last_move_again(grounder, make_world):
    result = _last(grounder, make_world, ["move the red block 10 cm toward you", "a bit more. another 5 cm toward you"])
    assert (result.command, result.object, result.reference, result.relation) == (
        "move",
        "red_block",
        "robot",
        "toward",
    )
    assert result.distance_m == pytest.approx(0.05)


def test_a_bit_further_to_my_left_after_a_move_is_that_move_again(grounder, make_world):
    result = _last(
        grounder, make_world, ["move the cup 10 cm to my left", "a bit further to my left, maybe 5 more centimetres"]
    )
    assert (result.command, result.object, result.direction, result.perspective) == ("move", "cup", "left", "speaker")
    assert result.distance_m == pytest.approx(0.05)


def test_further_from_me_after_an_amount_is_away_from_me(grounder, make_world):
    result = _last(grounder, make_world, ["push the cup a little further from me, like 5 cm"])
    assert (result.command, result.object, result.reference, result.relation) == (
        "move",
        "cup",
        "speaker",
        "away_from",
    )


def test_a_named_object_with_a_distance_and_a_way_is_its_move(grounder, make_world):
    assert move_phrases.move_named("the cup , 5 cm to my right".split(), "DT NN PUNCT CD UNIT IN PRPS DIR".split()) == (
        "move the cup 5 cm to my right".split()
    )
    result = _last(grounder, make_world, ["cup, 5 cm to my right"])
    assert (result.command, result.object, result.direction, result.perspective) == ("move", "cup", "right", "speaker")
    assert result.distance_m == pytest.approx(0.05)


def test_a_way_beside_a_landmark_may_say_which_object_and_stays():
    tokens = "the block 5 cm to the left of the cup".split()
    assert move_phrases.move_named(tokens, "DT NN CD UNIT IN DT DIR IN DT NN".split()) == tokens


def test_put_it_back_is_put_it_down():
    assert move_phrases.put_back("put it back".split()) == "put it down".split()
    assert move_phrases.put_back("no . put it back where it was".split()) == "no . put it down".split()
    assert move_phrases.put_back("put it down right where it was".split()) == "put it down".split()
    assert move_phrases.put_back("put it back on the plate".split()) == "put it back on the plate".split()


@pytest.mark.parametrize("text", ["hmm, actually, put it back", "put it down right where it was"])
def test_putting_it_back_places_the_held_object(grounder, make_world, text):
    result = _last(grounder, make_world, ["pick up the cup", text], holding="cup")
    assert (result.command, result.object) == ("place", "cup")
