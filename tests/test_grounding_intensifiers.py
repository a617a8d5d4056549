"""Intensifiers and hedges ("right next to", "just in front of", "right there", "just put it"), with
the shipped model: they stress a place or a command and are neither a direction nor a clause of
"it". The robot stands at the origin facing +x; the held block is in the gripper.
"""

from __future__ import annotations

import pytest

from dgg_drake.grounding.dgg import Grounder


@pytest.fixture(scope="module")
def grounder():
    return Grounder.load()


@pytest.fixture(scope="module")
def table(make_world):
    return make_world(
        [
            ("red_block", "block", "red", (0.6, 0.1)),
            ("box", "box", "brown", (0.85, -0.2)),
            ("plate", "plate", "white", (0.8, 0.25)),
        ],
        holding="red_block",
    )


@pytest.mark.parametrize(
    ("text", "reference", "relation"),
    [
        ("put it right next to the box", "box", "next_to"),
        ("put it just in front of the box", "box", "in_front_of"),
        ("set it down right on the plate", "plate", "on"),
        ("just put it on the plate", "plate", "on"),
    ],
)
def test_an_intensified_place_is_the_place(grounder, table, text, reference, relation):
    # Before: "right" was a move to the right, or "right next to the box" a clause of "it" and the
    # place had no landmark (not understood).
    result = grounder.ground(text, table)
    assert result.understood, (result.reason, result.parse)
    assert (result.command, result.object, result.reference, result.relation) == (
        "place",
        "red_block",
        reference,
        relation,
    ), result.parse
    assert result.direction is None, result.parse


def test_right_there_is_there_not_a_direction(grounder):
    for text in ("put it right there", "right there, let it go"):
        tree = grounder.parse(text).root.bracketed()
        assert "(NP there)" in tree and "MOD right" not in tree, tree
