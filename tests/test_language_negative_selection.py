"""Negative selection said after the description: "green block, not the one near me" is the green
block that is not near me, the negated place a relative clause the learned factors ground (as in
"the red block that isn't near the cup"), in a scene where the place alone gives the other block."""

from __future__ import annotations

import pytest

from dgg_drake.grounding.dgg import Grounder
from dgg_drake.grounding.discourse import negated_apposition


@pytest.fixture(scope="module")
def grounder():
    return Grounder.load()


@pytest.fixture(scope="module")
def two_greens(make_world):
    # The speaker stands at x = 1.6: green_near is the green block near them, green_far the other.
    return make_world(
        [
            ("green_far", "block", "green", (0.63, 0.0)),
            ("green_near", "block", "green", (0.92, -0.12)),
            ("red_block", "block", "red", (0.97, 0.0)),
            ("blue_block", "block", "blue", (0.68, 0.12)),
            ("yellow_block", "block", "yellow", (1.0, -0.4)),
        ]
    )


def test_not_the_one_with_a_place_after_a_description_is_its_relative_clause():
    tokens = "green block , not the one near me".split()
    assert negated_apposition(tokens, ()) == "green block that is not near me".split()
    # A "not" phrase with its own description, or with no place, is left to the other rewrites.
    # Nor is a correction of the line before ("no , not the one near me"), whose "one" the
    # previous line's object fills.
    for text in ("the green one , not the red one", "the green one , not the one", "no , not the one near me"):
        assert negated_apposition(text.split(), ()) == text.split()


def test_the_description_without_the_negated_place_is_chosen(grounder, two_greens):
    # Before: the "not" clause was a separate negated command, and the green block a guess between
    # the two (here refused at p = 0.56; in dev2's ring scene ambiguous at p = 0.04).
    result = grounder.ground("green block, not the one near me", two_greens)
    assert (result.object, result.understood, result.ambiguous) == ("green_far", True, False), result.phrases


@pytest.fixture(scope="module")
def ringed_blue(make_world):
    return make_world(
        [
            ("blue_ringed", "block", "blue", (0.76, -0.1)),
            ("red_a", "block", "red", (0.76, -0.02)),
            ("red_b", "block", "red", (0.76, -0.18)),
            ("red_c", "block", "red", (0.68, -0.1)),
            ("red_d", "block", "red", (0.84, -0.1)),
            ("blue_free", "block", "blue", (0.64, 0.05)),
            ("red_e", "block", "red", (0.92, 0.02)),
        ]
    )


def test_boxed_in_by_is_one_place_phrase(grounder, ringed_blue):
    # Before: "boxed" and "in by the reds" were read apart, and the ringed blue block was acted
    # on (p = 0.71) for "the blue one that's not boxed in by the reds".
    assert "(PP boxed in by" in grounder.parse("the blue block boxed in by the reds").root.bracketed()
    result = grounder.ground("blue one thats not boxed in by the reds", ringed_blue)
    assert (result.object, result.understood) == ("blue_free", True), result.phrases
