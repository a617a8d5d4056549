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


# Four green blocks in a square on the speaker's right (+y), one off by itself; the gripper is
# right above green_a, so "the nearest to the gripper" would single it out.
_CLUSTER = [
    ("green_a", "block", "green", (0.80, 0.25)),
    ("green_b", "block", "green", (0.80, 0.32)),
    ("green_c", "block", "green", (0.87, 0.25)),
    ("green_d", "block", "green", (0.87, 0.32)),
    ("green_lone", "block", "green", (0.65, -0.30)),
    ("red_1", "block", "red", (0.95, -0.05)),
    ("plate", "plate", "white", (0.60, 0.05)),
]


def test_a_description_that_fits_several_objects_alike_is_ambiguous(grounder, make_world):
    # Before: the PP factor's preference for the object nearest the gripper (paper Table III, for
    # "one of the red objects") made green_a the answer at p = 0.95 with no question asked.
    world = make_world(_CLUSTER, gripper=(0.80, 0.25, 0.95))
    several = grounder.ground("pick up the green block in the cluster", world)
    assert several.ambiguous, (several.object, several.alternatives)
    assert {several.object, *(name for name, _ in several.alternatives)} >= {"green_a", "green_b", "green_c"}
    assert several.question, several
    one_of = grounder.ground("pick up one of the green blocks in the cluster", world)
    assert (one_of.understood, one_of.ambiguous, one_of.object) == (True, False, "green_a"), one_of.phrases
