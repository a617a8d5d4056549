"""Moves along a line said of a held object: "move it 15 cm towards the plate", "move it closer to
me", "push it away from me", each a move of the hand (and what it holds), not a placement; "put
it down away from the cup" stays a placement.

The old reading made every one of the moves a `place`: "towards the plate" as "in the plate",
"closer to me" as a placement at the speaker (which the mapper cannot put anything down at).
"""

from __future__ import annotations

import pytest

from dgg_drake.grounding.dgg import Grounder
from dgg_drake.grounding.line_moves import placement_is_line_move
from dgg_drake.mapping.instructions import instructions_from_grounding


@pytest.fixture(scope="module")
def grounder():
    return Grounder.load()


_TABLE = [
    ("cup", "cup", "white", (0.62, 0.25)),
    ("plate", "plate", "blue", (0.9, -0.2)),
    ("bowl", "bowl", "green", (0.75, 0.05)),
    ("red_block", "block", "red", (0.7, -0.3)),
]


def _grounded(grounder, make_world, holding, text):
    return grounder.ground(text, make_world(_TABLE, holding=holding))


def test_a_toward_relation_or_an_agent_reference_makes_a_placement_a_move():
    assert placement_is_line_move("place", "toward", "plate")
    assert placement_is_line_move("place", "away_from", "speaker")
    assert not placement_is_line_move("place", "away_from", "cup")
    assert not placement_is_line_move("place", "on", "plate")
    assert not placement_is_line_move("pick_up", "toward", "plate")


def test_moving_the_held_object_towards_a_landmark_is_a_move_along_the_line(grounder, make_world):
    result = _grounded(grounder, make_world, "red_block", "move it 15 cm towards the plate")
    assert (result.command, result.object, result.reference, result.relation) == (
        "move",
        "red_block",
        "plate",
        "toward",
    )
    assert result.distance_m == pytest.approx(0.15)
    assert result.understood
    (instruction,) = instructions_from_grounding(result)
    assert instruction.kind == "move"


def test_moving_it_closer_to_me_moves_the_hand_towards_the_speaker(grounder, make_world):
    result = _grounded(grounder, make_world, "red_block", "move it closer to me")
    assert (result.command, result.object) == ("move", "red_block")
    assert result.clauses[0].direction == "toward_speaker"


def test_pushing_it_away_from_me_moves_the_hand_away_from_the_speaker(grounder, make_world):
    result = _grounded(grounder, make_world, "bowl", "push it away from me a bit")
    assert (result.command, result.object) == ("move", "bowl")
    assert result.clauses[0].direction == "away_from_speaker"


def test_putting_it_down_away_from_the_cup_stays_a_placement(grounder, make_world):
    result = _grounded(grounder, make_world, "bowl", "put it down away from the cup")
    assert (result.command, result.reference, result.relation) == ("place", "cup", "away_from")


def test_moving_it_towards_yourself_moves_the_hand_towards_the_robot(grounder, make_world):
    # "yourself" is the robot, as "you" is; the old reading took it for the speaker.
    result = _grounded(grounder, make_world, "red_block", "move it 20 cm towards yourself")
    assert (result.command, result.object) == ("move", "red_block")
    assert result.clauses[0].direction == "toward_robot"
    assert result.distance_m == pytest.approx(0.2)
