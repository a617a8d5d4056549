"""Moves towards a landmark, places in a cup, between two things or on a block, and "drop it".

The corpus never said "towards" with an object, nor "move X away from Y" as a motion, so "move it 15
cm towards the plate" was read as a place in or on the plate; it never put things in cups (read
"above", and refused), between two things as a destination (refused at p = 0.3-0.6) or on a block
(p = 0.002 for the phrase); and it wrote "drop" only with a place, so "drop it" was an unfinished
place and "drop it there" a place on whatever stood nearest the hand. The corpus now writes these
(corpus/writer.py, SUPPLEMENT_FORMS, in a random stream of their own). The shipped model is not yet
retrained on it (docs/evaluation.md, "Thirteenth session"): these tests pass with such a retrain
(`dgg-drake train --samples 30000 --seed 0`) and fail with the shipped model, so they are marked
expected to fail until the model and its calibration are refitted.
"""

from __future__ import annotations

import numpy as np
import pytest

from dgg_drake.grounding.dgg import Grounder

pytestmark = pytest.mark.xfail(
    reason="needs the model retrained on the corpus's supplement forms (and recalibrated); the shipped one is not",
    strict=False,
)


@pytest.fixture(scope="module")
def grounder():
    return Grounder.load()


@pytest.fixture(scope="module")
def kitchen_holding_cube(make_world):
    return make_world(
        [
            ("cube", "block", "red", (0.6, 0.0)),
            ("plate", "plate", "white", (0.85, 0.3)),
            ("bowl", "bowl", "blue", (0.85, -0.3)),
            ("cup", "cup", "orange", (0.7, -0.35)),
            ("green_block", "block", "green", (0.75, 0.05)),
            ("can", "can", "white", (0.95, 0.0)),
        ],
        holding="cube",
    )


def test_a_move_towards_a_landmark_is_a_move_not_a_place_on_it(grounder, kitchen_holding_cube):
    result = grounder.ground("move it fifteen centimetres towards the plate", kitchen_holding_cube)
    assert result.understood
    assert (result.command, result.reference, result.relation) == ("move", "plate", "toward")
    assert result.distance_m == pytest.approx(0.15)


def test_a_move_towards_the_speaker_is_a_direction_along_the_line_to_them(grounder, kitchen_holding_cube):
    result = grounder.ground("bring it 5 cm towards me", kitchen_holding_cube)
    assert result.understood and result.command == "move"
    assert result.direction == "toward_speaker" and result.distance_m == pytest.approx(0.05)
    to_speaker = kitchen_holding_cube.speaker_position - kitchen_holding_cube.robot.gripper_position
    to_speaker[2] = 0.0
    np.testing.assert_allclose(result.clauses[0].direction_vector_W, to_speaker / np.linalg.norm(to_speaker))


def test_moving_an_object_away_from_a_landmark_is_a_move(grounder, kitchen_holding_cube):
    result = grounder.ground("move the can away from the bowl", kitchen_holding_cube)
    assert (result.command, result.object, result.reference, result.relation) == ("move", "can", "bowl", "away_from")


def test_put_it_in_the_cup_is_in(grounder, kitchen_holding_cube):
    result = grounder.ground("put it in the cup", kitchen_holding_cube)
    assert result.understood
    assert (result.command, result.reference, result.relation) == ("place", "cup", "in")


def test_put_it_on_the_green_block_is_on_the_block(grounder, kitchen_holding_cube):
    result = grounder.ground("put it on the green block", kitchen_holding_cube)
    assert result.understood
    assert (result.reference, result.relation) == ("green_block", "on")


def test_a_place_between_two_landmarks_is_acted_on(grounder, kitchen_holding_cube):
    result = grounder.ground("put it between the plate and the bowl", kitchen_holding_cube)
    assert result.understood and not result.ambiguous
    assert (result.command, result.reference, result.relation) == ("place", "plate,bowl", "between")


@pytest.mark.parametrize("text", ["drop it", "drop it there"])
def test_drop_it_is_a_release_where_the_hand_is(grounder, kitchen_holding_cube, text):
    result = grounder.ground(text, kitchen_holding_cube)
    assert result.understood
    assert (result.command, result.object, result.reference) == ("release", "cube", None)
