""" "By itself" of one of two objects alike (helper "lang16b"): two blue blocks are each other's
nearest blue block, so by the distance among blue blocks alone neither stands apart, and "the blue
block that's by itself" fitted nothing (refused on main, "'that 's by itself' fits nothing").
Then the one meant is the one furthest from any other object: here the blue block off on its own,
not the one among the red blocks.
"""

from __future__ import annotations

import numpy as np
import pytest

from dgg_drake.grounding.dgg import Grounder
from dgg_drake.grounding.groundings import Select
from dgg_drake.grounding.scene import Scene
from dgg_drake.grounding.scene_geometry import select_satisfaction


@pytest.fixture(scope="module")
def grounder():
    return Grounder.load()


@pytest.fixture(scope="module")
def ringed_and_lone(make_world):
    return make_world(
        [
            ("blue_ringed", "block", "blue", (0.76, -0.1)),
            ("red_1", "block", "red", (0.76, -0.02)),
            ("red_2", "block", "red", (0.76, -0.18)),
            ("red_3", "block", "red", (0.68, -0.1)),
            ("red_4", "block", "red", (0.84, -0.1)),
            ("blue_lone", "block", "blue", (0.64, 0.2)),
            ("green_1", "block", "green", (0.9, 0.3)),
            ("green_2", "block", "green", (0.9, 0.36)),
        ]
    )


@pytest.mark.parametrize("text", ["pick up the blue block that's by itself", "pick up the lone blue block"])
def test_the_lone_one_of_two_alike_is_the_one_apart_from_everything(grounder, ringed_and_lone, text):
    result = grounder.ground(text, ringed_and_lone)
    assert (result.command, result.object, result.understood, result.ambiguous) == (
        "pick_up",
        "blue_lone",
        True,
        False,
    ), result.phrases


def test_objects_alike_that_stand_together_are_still_not_alone(ringed_and_lone):
    # The two greens stand 6 cm apart, each nearer the other than anything else: neither is "alone".
    # The lone blue block is (the ringed one is not); of the reds, none stands apart from the rest.
    scene = Scene.from_world(ringed_and_lone)
    comparison = np.array([[c == d and m for d, m in zip(scene.colors, scene.movable)] for c in scene.colors])
    satisfied, _ = select_satisfaction(scene, Select("alone"), comparison)
    alone = {scene.names[k] for k in np.flatnonzero(satisfied)}
    assert alone == {"blue_lone"}
