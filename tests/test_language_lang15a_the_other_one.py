""" "The other one" after a description: the object the description fits next best once the part
that picked one out (its selector) is left aside, as the conversation established it.

After "grab the blue block in the front row on my left" the other one is the blue block at the
front row's other end. The old reading took the blue block nearest the chosen one, which here
stands in the back row.
"""

from __future__ import annotations

import pytest

from dgg_drake.grounding.commands import ground_conversation
from dgg_drake.grounding.dgg import Grounder
from dgg_drake.grounding.scene import Scene


@pytest.fixture(scope="module")
def grounder():
    return Grounder.load()


# The speaker stands at x = 1.6 facing the robot: the front row (nearest them) is at x = 0.9, and
# their left is the robot's right (-y).
_ROWS = [
    ("front_blue_left", "block", "blue", (0.9, -0.32)),
    ("front_red", "block", "red", (0.9, -0.12)),
    ("front_green", "block", "green", (0.9, 0.08)),
    ("front_yellow", "block", "yellow", (0.9, 0.22)),
    ("front_blue_right", "block", "blue", (0.9, 0.38)),
    ("back_blue", "block", "blue", (0.72, -0.4)),
    ("back_red", "block", "red", (0.72, -0.15)),
    ("back_green", "block", "green", (0.72, 0.1)),
]


@pytest.fixture(scope="module")
def rows(make_world):
    return make_world(_ROWS)


def test_the_first_line_picks_the_blue_block_at_the_speakers_left_of_the_front_row(grounder, rows):
    (first,) = ground_conversation(grounder, rows, ["grab the blue block in the front row on my left"])
    assert first.object == "front_blue_left"
    assert first.clauses[0].contrast[0] == "front_blue_right"


def test_the_other_one_is_the_other_blue_block_of_the_front_row(grounder, rows):
    results = ground_conversation(
        grounder, rows, ["grab the blue block in the front row on my left", "no sorry, the other one"]
    )
    assert results[-1].command == "pick_up"
    assert results[-1].object == "front_blue_right"
    assert results[-1].understood


def test_without_a_previous_description_the_other_one_is_the_nearest_alike(rows):
    scene = Scene.from_world(rows, previous_object="front_blue_left")
    assert scene.names[scene.other_of_previous()] == "back_blue"
    described = Scene.from_world(
        rows, previous_object="front_blue_left", previous_contrast=("front_red", "front_blue_right")
    )
    # A contrast object of another colour is not "the other one" of a blue block.
    assert described.names[described.other_of_previous()] == "front_blue_right"
