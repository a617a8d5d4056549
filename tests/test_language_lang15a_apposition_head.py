"""An appositive "the one ..." after a noun phrase said alone narrows that phrase's head, not the
landmark it ends with: "the green one next to the plate, the one closest to me" is the green block
closest to me of those next to the plate. The old reading made it "the plate closest to me" and
took the green block nearest the plate.
"""

from __future__ import annotations

import pytest

from dgg_drake.grounding import discourse
from dgg_drake.grounding.dgg import Grounder


@pytest.fixture(scope="module")
def grounder():
    return Grounder.load()


def test_the_appositive_goes_after_the_head_of_a_noun_phrase_said_alone():
    tokens = "the green one next to the plate , the one closest to me".split()
    assert discourse.merge_apposition(tokens, ()) == "the green one closest to me next to the plate".split()


def test_after_a_command_verb_the_appositive_still_follows_the_last_noun():
    tokens = "grab the block , the one next to the plate".split()
    assert discourse.merge_apposition(tokens, ()) == "grab the block next to the plate".split()


# The speaker stands at x = 1.6: green_near_speaker is closer to them, green_by_plate closer to the plate.
_TABLE = [
    ("plate", "plate", "white", (0.8, 0.0)),
    ("green_by_plate", "block", "green", (0.8, 0.1)),
    ("green_near_speaker", "block", "green", (0.91, -0.05)),
    ("green_far", "block", "green", (0.6, -0.4)),
    ("red_block", "block", "red", (0.62, 0.3)),
]


def test_the_one_closest_to_me_chooses_among_the_green_blocks_next_to_the_plate(grounder, make_world):
    result = grounder.ground("the green one next to the plate, the one closest to me", make_world(_TABLE))
    assert (result.command, result.object) == ("pick_up", "green_near_speaker")
