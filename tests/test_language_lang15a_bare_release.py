"""A placement that says no place is a release of what the hand holds: "drop it", and "drop it
there" with nothing there. The old reading made "drop it" a placement with no destination (not
understood: "could not ground") and "drop it there" a placement at a "there" naming nothing.
"""

from __future__ import annotations

import pytest

from dgg_drake.grounding.dgg import Grounder


@pytest.fixture(scope="module")
def grounder():
    return Grounder.load()


# The hand at (0.5, 0, 1.0) holds the red block; nothing stands within "there"'s 0.4 m of it.
_FAR_TABLE = [
    ("red_block", "block", "red", (0.5, 0.0)),
    ("plate", "plate", "blue", (0.95, 0.3)),
    ("green_block", "block", "green", (1.0, -0.35)),
]


@pytest.fixture(scope="module")
def holding_red(make_world):
    return make_world(_FAR_TABLE, holding="red_block")


@pytest.mark.parametrize("text", ["drop it", "drop it there"])
def test_dropping_the_held_block_with_no_place_releases_it(grounder, holding_red, text):
    result = grounder.ground(text, holding_red)
    assert (result.command, result.object, result.reference) == ("release", "red_block", None)
    assert result.understood


def test_dont_drop_it_is_no_release(grounder, holding_red):
    result = grounder.ground("don't drop it", holding_red)
    assert result.command != "release"


def test_put_it_on_the_plate_stays_a_placement(grounder, holding_red):
    result = grounder.ground("drop it on the plate", holding_red)
    assert (result.command, result.reference) == ("place", "plate")
