"""Careless typing the spelling corrector let through: a superlative without its doubled consonant
("bigest") passed as a form of "big" and stayed an unknown adjective (the reading ambiguous among
the red blocks, not the biggest one), and "2" for "to" ("closest 2 u") was a count."""

from __future__ import annotations

import pytest
from test_language_sizes import sizes  # noqa: F401 (a fixture)

from dgg_drake.grounding.dgg import Grounder
from dgg_drake.grounding.frontend_rules import expand_shorthand


@pytest.fixture(scope="module")
def grounder():
    return Grounder.load()


SCENE = [
    ("red_near", "block", "red", (0.62, -0.2)),
    ("red_mid", "block", "red", (0.8, 0.1)),
    ("red_far", "block", "red", (0.98, 0.3)),
]


def test_a_superlative_missing_its_doubled_consonant_is_corrected(grounder, sizes):  # noqa: F811
    result = grounder.ground("grab the bigest purple blok", sizes)
    assert result.understood and not result.ambiguous and result.object == "purple_large", (result.reason, result.parse)
    assert ("bigest", "biggest") in result.corrections


def test_two_for_to(grounder, make_world):
    # The speaker stands at x = 1.6, facing the robot at the origin.
    assert grounder.ground("gimme the red block closest 2 me", make_world(SCENE)).object == "red_far"
    assert grounder.ground("gimme the red block closest 2 u", make_world(SCENE)).object == "red_near"


@pytest.mark.parametrize(
    "text, expected",
    [
        ("closest 2 me", "closest to me"),
        ("next 2 the cup", "next to the cup"),
        ("move it 2 cm left", "move it 2 cm left"),
        ("the 2 red blocks", "the 2 red blocks"),
        ("one of the 2 the robot has", "one of the 2 the robot has"),
    ],
)
def test_two_is_to_only_before_a_pronoun_or_article(text, expected):
    assert " ".join(expand_shorthand(text.split())) == expected
