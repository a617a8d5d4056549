"""Two of a colour standing together, said as people say it: "the two yellow blocks that are
touching", "of the two yellow blocks that are side by side, the one on your right". The front end
writes them in the corpus's form, "the pair of yellow blocks" (group_phrases.py, chatter.py); the
pair is a spatial cluster of the scene and the learned factors ground it. In the scene a lone
yellow block stands on the robot's right, so a reading that loses the pair gives that one.
"""

from __future__ import annotations

import pytest

from dgg_drake.grounding.dgg import Grounder
from dgg_drake.grounding.group_phrases import group_phrases


@pytest.fixture(scope="module")
def grounder():
    return Grounder.load()


@pytest.fixture(scope="module")
def yellow_pair(make_world):
    # The robot's right is -y: of the pair, yellow_a (y = 0.15) is on its right; lone_yellow is
    # the rightmost yellow of the table.
    return make_world(
        [
            ("yellow_a", "block", "yellow", (0.85, 0.15)),
            ("yellow_b", "block", "yellow", (0.85, 0.2)),
            ("lone_yellow", "block", "yellow", (0.62, -0.36)),
            ("green_a", "block", "green", (0.63, 0.28)),
            ("green_b", "block", "green", (0.68, 0.28)),
            ("red_a", "block", "red", (0.76, -0.02)),
            ("blue_a", "block", "blue", (0.76, -0.1)),
            ("red_b", "block", "red", (0.92, 0.02)),
        ]
    )


def test_two_of_a_colour_standing_together_are_the_pair():
    for said in ("that are touching", "that are side by side", "right next to each other", "touching each other"):
        tokens = f"pick up one of the two yellow blocks {said}".split()
        assert group_phrases(tokens) == "pick up one of the pair of yellow blocks".split(), said
    # Two blocks with nothing said of them standing together stay two blocks.
    tokens = "put it between the two red blocks".split()
    assert group_phrases(tokens) == tokens


def test_one_of_the_two_that_are_touching_is_either_of_the_pair(grounder, yellow_pair):
    # Before: "that are touching" was a stray noun phrase, the reading refused (p = 0.2), and with
    # "touching each other" the lone yellow block was acted on (p = 0.81).
    for text in (
        "Pick up one of the two yellow blocks that are touching.",
        "grab one of the two yellow blocks touching each other",
    ):
        result = grounder.ground(text, yellow_pair)
        assert result.object in ("yellow_a", "yellow_b") and result.understood, (text, result.normalized_text)


def test_of_the_pair_the_one_on_your_right_counts_within_the_pair(grounder, yellow_pair):
    # Before: "of the two yellow blocks ..." became "the yellow block on your right", the lone
    # yellow block at the robot's right (or "side by side" a stray phrase, refused).
    result = grounder.ground(
        "Of the two yellow blocks that are side by side, pick up the one on your right.", yellow_pair
    )
    assert "pair" in result.normalized_text, result.normalized_text
    assert (result.object, result.understood) == ("yellow_a", True), (result.normalized_text, result.phrases)


def test_from_the_pair_the_one_on_my_left_is_in_the_pair(grounder, yellow_pair):
    # The speaker's left is -y: yellow_a of the pair (the lone yellow block is further left).
    # Before: "from the pair of yellows" was a place to move away from, and the command a place.
    result = grounder.ground("from the pair of yellows, the one on my left", yellow_pair)
    assert result.normalized_text == "the one on my left in the pair of yellow ones", result.normalized_text
    assert (result.command, result.object, result.understood) == ("pick_up", "yellow_a", True), result.phrases
