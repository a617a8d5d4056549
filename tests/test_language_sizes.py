"""Size words as people say them: comparatives, "little", and "of the two ..." comparing within.

The scene has blocks of three sizes in two colours, so that each wrong reading gives another block:
"the smaller of the two white blocks" read against every block is the small orange one; "little"
read as anything but a size is some other purple block; "the bigger yellow block" read as "big" of
every block is a tie of the large ones.
"""

from __future__ import annotations

import numpy as np
import pytest

from dgg_drake.grounding.dgg import Grounder
from dgg_drake.world import RobotState, World, WorldObject, pose_from_xyz_rpy_deg

TABLE_TOP = 0.72
SMALL, MEDIUM, LARGE = 0.035, 0.05, 0.07


@pytest.fixture(scope="module")
def grounder():
    return Grounder.load()


def _block(name, colour, edge, x, y):
    return WorldObject(name, "block", colour, np.full(3, edge), pose_from_xyz_rpy_deg([x, y, TABLE_TOP + edge / 2]))


@pytest.fixture(scope="module")
def sizes():
    table = WorldObject("table", "table", "white", np.array([0.8, 1.2, 0.72]), pose_from_xyz_rpy_deg([0.95, 0, 0.36]))
    blocks = (
        _block("orange_large", "orange", LARGE, 0.95, -0.3),
        _block("purple_medium", "purple", MEDIUM, 0.95, -0.1),
        _block("orange_small", "orange", SMALL, 0.95, 0.3),
        _block("white_medium", "white", MEDIUM, 0.8, -0.1),
        _block("purple_large", "purple", LARGE, 0.8, 0.3),
        _block("purple_small", "purple", SMALL, 0.65, -0.3),
        _block("white_large", "white", LARGE, 0.65, 0.1),
        _block("yellow_small", "yellow", 0.04, 0.65, 0.3),
        _block("yellow_large", "yellow", LARGE, 0.8, 0.12),
    )
    robot = RobotState(q=np.zeros(7), v=np.zeros(7), X_WG=pose_from_xyz_rpy_deg([0.5, 0, 1.0]))
    return World(objects=(table, *blocks), robot=robot, X_WS=pose_from_xyz_rpy_deg([1.6, 0, 1.6], [0, 0, 180]))


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        ("would you pass me the smaller of the two white blocks?", "white_medium"),
        ("the bigger of the two white blocks", "white_large"),
        ("pick up the bigger yellow block", "yellow_large"),
        ("the smaller yellow one", "yellow_small"),
        ("the smallest of the purple ones", "purple_small"),
        ("the smallest of the two white blocks", "white_medium"),
    ],
)
def test_a_comparative_picks_the_end_of_what_it_compares(grounder, sizes, text, expected):
    result = grounder.ground(text, sizes)
    assert result.understood and not result.ambiguous, (result.reason, result.parse)
    assert result.object == expected, result.parse


@pytest.mark.parametrize(
    "text", ["the lil purple one", "the little purple block", "little purple block", "the tiny purple one"]
)
def test_little_and_tiny_are_a_size(grounder, sizes, text):
    result = grounder.ground(text, sizes)
    assert result.understood and not result.ambiguous, (result.reason, result.parse)
    assert result.object == "purple_small", result.parse


def test_a_little_is_still_an_amount(grounder, sizes):
    result = grounder.ground("move it a little left", sizes, holding="purple_small")
    assert result.command == "move" and result.direction is not None, result.parse
