"""A word the command relies on that fits nothing in the scene makes it not understood, with the
shipped model, instead of acting on the nearest reading (issue 10, "Honest confidence").

Each scene is built so that acting would pick an object: the fifth of four blue blocks was read as
the first, the stapler (there is none) as a block.
"""

from __future__ import annotations

import pytest

from dgg_drake.grounding.dgg import Grounder

# The speaker faces the robot across the table: the speaker's left is -y.
_BLUE_ROW = [
    ("blue_1", "block", "blue", (0.8, -0.3)),
    ("blue_2", "block", "blue", (0.8, -0.1)),
    ("blue_3", "block", "blue", (0.8, 0.1)),
    ("blue_4", "block", "blue", (0.8, 0.3)),
    ("red_1", "block", "red", (0.6, -0.2)),
    ("can", "can", "green", (0.6, 0.25)),
]


@pytest.fixture(scope="module")
def grounder():
    return Grounder.load()


def test_an_ordinal_past_the_end_is_not_understood(grounder, make_world):
    world = make_world(_BLUE_ROW)
    counted = grounder.ground("take the fourth blue block from my left", world)
    assert (counted.understood, counted.object) == (True, "blue_4"), (counted.reason, counted.phrases)
    past_end = grounder.ground("take the fifth blue block from my left", world)
    assert not past_end.understood, past_end.phrases
    assert "fifth" in past_end.reason, past_end.reason


def test_an_object_the_scene_does_not_have_is_not_understood(grounder, make_world):
    world = make_world(_BLUE_ROW)
    known = grounder.ground("pick up the can", world)
    assert (known.understood, known.object) == (True, "can"), (known.reason, known.phrases)
    unknown = grounder.ground("pick up the stapler", world)
    assert not unknown.understood, unknown.phrases
    assert "stapler" in unknown.reason, unknown.reason
