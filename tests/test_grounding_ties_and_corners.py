"""Size ties and corners on a side, with the shipped model: one test per phenomenon.

A size tie (two objects of one size, so neither is "the biggest") makes the command ambiguous
between them, where reading the words some other way that singles one object out would act
confidently on it. "The corner on my right" is one of the two corners on the speaker's right,
not any corner. The robot stands at the origin facing +x (its left is +y); the speaker stands
across the table at x = 1.6 m facing the robot.
"""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from dgg_drake.grounding.dgg import Grounder


@pytest.fixture(scope="module")
def grounder():
    return Grounder.load()


def resized(world, sizes: dict):
    """`world` with the objects named in `sizes` given those (3,) box sizes [m], still on the table."""
    objects = []
    for o in world.objects:
        if o.name in sizes:
            size = np.asarray(sizes[o.name], dtype=float)
            X = o.X_WO
            p = X.translation().copy()
            p[2] += (size[2] - o.size[2]) / 2
            o = dataclasses.replace(o, size=size, X_WO=type(X)(X.rotation(), p))
        objects.append(o)
    return dataclasses.replace(world, objects=tuple(objects))


def test_the_biggest_of_equal_blocks_is_ambiguous(grounder, make_world):
    # Three red blocks of one size: none is "the biggest". The red block at the back (the far side
    # from the speaker) would be the confident answer of reading "biggest" as a side.
    world = make_world(
        [
            ("red_a", "block", "red", (0.65, 0.25)),
            ("red_b", "block", "red", (0.8, 0.0)),
            ("red_c", "block", "red", (0.95, -0.25)),
            ("blue_1", "block", "blue", (0.7, -0.1)),
        ]
    )
    result = grounder.ground("pick up the biggest red block", world)
    assert result.ambiguous, (result.object, result.alternatives, result.parse)
    assert {result.object, *(name for name, _ in result.alternatives[:2])} == {"red_a", "red_b", "red_c"}


def test_the_biggest_block_is_the_one_clearly_bigger(grounder, make_world):
    world = resized(
        make_world(
            [
                ("red_small", "block", "red", (0.95, 0.2)),
                ("red_big", "block", "red", (0.65, -0.2)),
                ("red_mid", "block", "red", (0.8, 0.0)),
            ]
        ),
        {"red_big": (0.08, 0.08, 0.08), "red_small": (0.035, 0.035, 0.035)},
    )
    result = grounder.ground("pick up the biggest red block", world)
    assert result.understood and not result.ambiguous, (result.reason, result.parse)
    assert result.object == "red_big"


def test_the_second_biggest_is_ambiguous_when_two_share_the_second_size(grounder, make_world):
    world = resized(
        make_world(
            [
                ("blue_big", "block", "blue", (0.65, 0.25)),
                ("blue_mid_a", "block", "blue", (0.8, 0.1)),
                ("blue_mid_b", "block", "blue", (0.8, -0.1)),
                ("blue_small", "block", "blue", (0.95, -0.25)),
            ]
        ),
        {"blue_big": (0.08, 0.08, 0.08), "blue_small": (0.03, 0.03, 0.03)},
    )
    result = grounder.ground("the second biggest blue block", world)
    assert result.ambiguous, (result.object, result.alternatives, result.parse)
    assert {result.object, result.alternatives[0][0]} == {"blue_mid_a", "blue_mid_b"}


def test_the_corner_on_my_right_is_a_corner_on_the_speakers_right(grounder, make_world):
    # Blue blocks in two corners at the robot's end of the table: the speaker's right is the
    # robot's left (+y). Reading the side as the robot's, or any corner (blue_robot_right stands
    # closer to its corner), gives blue_robot_right.
    world = make_world(
        [
            ("blue_speaker_right", "block", "blue", (0.62, 0.52)),
            ("blue_robot_right", "block", "blue", (0.58, -0.57)),
            ("blue_middle", "block", "blue", (0.95, 0.0)),
            ("red_1", "block", "red", (0.8, 0.2)),
        ]
    )
    result = grounder.ground("pick up the blue one in the corner on my right", world)
    assert result.understood, (result.reason, result.parse)
    assert result.object == "blue_speaker_right"
