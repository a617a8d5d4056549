"""Terse and indirect requests, with the shipped model: a bare object noun ("bottle"), "can I have
the ...", "the little ..." as a size, and "by 3 cm" as the distance itself.

Each scene is built so that the wrong reading gives another answer (a refusal, another object, no
distance).
"""

from __future__ import annotations

import pytest

from dgg_drake.grounding.dgg import Grounder


@pytest.fixture(scope="module")
def grounder():
    return Grounder.load()


@pytest.fixture(scope="module")
def kitchen_table(make_world):
    return make_world(
        [
            ("bottle", "bottle", "green", (0.7, 0.2)),
            ("mug", "mug", "red", (0.75, -0.1)),
            ("book", "book", "blue", (0.85, 0.3)),
            ("red_block", "block", "red", (0.65, -0.3)),
        ]
    )


@pytest.mark.parametrize(
    ("text", "expected"),
    [("bottle", "bottle"), ("book", "book"), ("Mug, please.", "mug"), ("bottle please", "bottle")],
)
def test_a_bare_object_noun_is_a_request_for_it(grounder, kitchen_table, text, expected):
    # Before: the noun phrase had no words of its own and the line was refused ("could not ground").
    result = grounder.ground(text, kitchen_table)
    assert result.understood, (result.reason, result.parse)
    assert (result.command, result.object) == ("pick_up", expected)


@pytest.mark.parametrize(
    "text", ["Can I have the red mug?", "could I get the red mug please", "may I have the red mug"]
)
def test_can_i_have_is_a_request(grounder, kitchen_table, text):
    result = grounder.ground(text, kitchen_table)
    assert result.understood, (result.reason, result.parse)
    assert (result.command, result.object) == ("pick_up", "mug")


def test_the_little_one_is_a_size_not_an_amount(grounder):
    tree = grounder.parse("pick up the little red one").root.bracketed()
    assert "(SEL small)" in tree and "DIST" not in tree, tree  # the front end reads the size as "small"
    tree = grounder.parse("move it a little left").root.bracketed()
    assert "(DIST a little)" in tree, tree


@pytest.mark.parametrize(
    ("text", "metres"), [("move it left by 5 cm", 0.05), ("move it up by three centimetres", 0.03)]
)
def test_by_a_distance_is_the_distance(grounder, kitchen_table, text, metres):
    result = grounder.ground(text, kitchen_table, holding="red_block")
    assert result.understood, (result.reason, result.parse)
    assert result.command == "move" and result.distance_m == pytest.approx(metres), result.parse
