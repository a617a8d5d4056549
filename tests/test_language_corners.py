"""A corner named by two sides, as on a map: "the bottom left block", "the back right corner".

The speaker looks at the table as a map: "bottom" / "front" is their near side, "top" / "back" the
far one, left and right their own. The corner of two sides is one corner, and what stands nearest it
is in it. The scene is a three by three grid of blocks spread over the table, so that each corner
is another block and a reading of one side only (the two corners on that side) gives another block
or a tie.
"""

from __future__ import annotations

import numpy as np
import pytest

from dgg_drake.grounding.dgg import Grounder
from dgg_drake.grounding.groundings import Region
from dgg_drake.grounding.scene import Scene
from dgg_drake.grounding.table_regions import region_distances


@pytest.fixture(scope="module")
def grounder():
    return Grounder.load()


@pytest.fixture(scope="module")
def grid(make_world):
    # The speaker stands at x = 1.6 facing the robot: their near side is +x, their left -y.
    colours = {"far": ("blue", "yellow", "red"), "mid": ("green", "red", "blue"), "near": ("red", "blue", "green")}
    xs = {"far": 0.65, "mid": 0.95, "near": 1.25}
    ys = {"left": -0.45, "centre": 0.0, "right": 0.45}
    return make_world(
        [
            (f"{row}_{column}", "block", colour, (xs[row], ys[column]))
            for row, row_colours in colours.items()
            for column, colour in zip(ys, row_colours)
        ]
    )


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        ("pick up the bottom left block", "near_left"),
        ("grab the top right block", "far_right"),
        ("the block in the back left corner", "far_left"),
        ("pick up the green block in the front right corner", "near_right"),
        ("pick up the red block in the top right corner", "far_right"),
    ],
)
def test_a_corner_of_two_sides_is_the_one_corner_they_meet_in(grounder, grid, text, expected):
    result = grounder.ground(text, grid)
    assert result.understood and not result.ambiguous
    assert result.object == expected


def test_a_corner_said_by_its_sides_gives_each_side_a_selector(grounder):
    corner = grounder.parse("the block in the back left corner").root.bracketed()
    assert "(NP the (SEL back) (SEL left) (NOUN corner))" in corner
    block = grounder.parse("the bottom left block").root.bracketed()
    assert "(SEL closest to (NP the (SEL front) (SEL left) (NOUN corner)))" in block


def test_the_corner_of_two_sides_is_the_point_where_their_edges_meet(grid):
    scene = Scene.from_world(grid)
    distance = region_distances(scene, Region("corner", "speaker", "front_left"))
    # The table spans x 0.55..1.35 and y -0.6..0.6; the speaker's near left corner is (1.35, -0.6).
    assert distance[scene.index("near_left")] == pytest.approx(np.hypot(0.10, 0.15))
    assert distance[scene.index("near_right")] == pytest.approx(np.hypot(0.10, 1.05))


def test_two_blocks_as_near_the_named_corner_are_not_acted_on(grounder, make_world):
    # The speaker's near left corner is (1.35, -0.6); both blocks stand 0.32 m from it.
    world = make_world([("along_left", "block", "red", (1.05, -0.5)), ("along_near", "block", "red", (1.25, -0.3))])
    result = grounder.ground("pick up the bottom left block", world)
    assert not result.understood or result.ambiguous
