"""A correction that says only the side again ("no, I meant from your left") re-reads the previous
description with that side. The old reading grounded the bare "from your left" on its own (a
place, not an object: "could not ground").
"""

from __future__ import annotations

import pytest

from dgg_drake.grounding.commands import ground_conversation
from dgg_drake.grounding.dgg import Grounder
from dgg_drake.grounding.side_corrections import correct_side


@pytest.fixture(scope="module")
def grounder():
    return Grounder.load()


_PREVIOUS = "pick up the third block from my left in the back row".split()


def test_the_side_phrase_of_the_previous_sentence_is_replaced():
    said = "no , i meant from your left".split()
    assert correct_side(said, _PREVIOUS) == "pick up the third block from your left in the back row".split()


def test_a_line_that_says_more_than_the_side_or_is_no_correction_is_left():
    for said in ("from your left", "no , the red one from your left", "no , on your left"):
        tokens = said.split()
        assert correct_side(tokens, _PREVIOUS) is tokens


# Five blocks in a row across the table at x = 0.7: the robot's left is +y, the speaker's (facing
# the robot from x = 1.6) is -y.
_ROW = [
    (f"block_{k}", "block", colour, (0.7, y))
    for k, (colour, y) in enumerate([("red", -0.36), ("green", -0.18), ("blue", 0.0), ("yellow", 0.18), ("red", 0.36)])
]


def test_from_your_left_after_from_my_left_counts_from_the_robots_left(grounder, make_world):
    world = make_world(_ROW)
    first, second = ground_conversation(
        grounder, world, ["pick up the second block from my left", "no, I meant from your left"]
    )
    assert first.object == "block_1"
    assert (second.command, second.object) == ("pick_up", "block_3")
    assert second.understood
