"""A speed's phrasal verb changes the speed, never the place, with the shipped model: "slow down" was
read as a move down and "speed it up" as a move up (the held cup would have been lowered or raised)."""

from __future__ import annotations

import pytest

from dgg_drake.grounding.dgg import Grounder
from dgg_drake.grounding.manner import plain_manner


@pytest.mark.parametrize(
    ("text", "speed"),
    [("slow down", "slow"), ("slow it down a bit", "slow"), ("speed it up", "fast"), ("hurry up", "fast")],
)
def test_a_speed_phrasal_verb_sets_the_speed_and_no_direction(make_world, text, speed):
    world = make_world([("cup", "cup", "red", (0.7, 0.0)), ("plate", "plate", "white", (0.8, 0.3))], holding="cup")
    result = Grounder.load().ground(text, world)
    assert (result.understood, result.speed, result.direction) == (True, speed, None), result.phrases


def test_only_a_clause_that_starts_with_the_phrasal_verb_is_rewritten():
    assert plain_manner("please slow down near the person".split()) == "please move more slowly near the person".split()
    assert plain_manner("put the slow cup down".split()) == "put the slow cup down".split()


@pytest.mark.parametrize("text", ["keep it away from the bowl", "hold it well away from the bowl"])
def test_keeping_the_carried_object_away_from_something_avoids_it(make_world, text):
    # Read as a place, "away from the bowl" put the cup down somewhere away from it and avoided nothing.
    world = make_world([("cup", "cup", "red", (0.7, 0.0)), ("bowl", "bowl", "white", (0.8, 0.3))], holding="cup")
    result = Grounder.load().ground(text, world)
    assert result.understood and not result.ambiguous
    assert (result.negated, result.avoid) == (True, ("bowl",))


def test_only_a_kept_object_away_from_something_is_rewritten():
    assert plain_manner("then keep it away from the laptop".split()) == "then do n't bring it near the laptop".split()
    assert plain_manner("move the bowl away from the person".split()) == "move the bowl away from the person".split()
