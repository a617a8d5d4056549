"""An orientation said in other words than the corpus's: "on its side" is sideways, "right side up"
and "the right way up" upright. Read word by word, "on its side" was a second place (the cup's own
side) and the orientation was lost; "right side up" a side."""

from __future__ import annotations

import pytest

from dgg_drake.grounding.dgg import Grounder


@pytest.fixture(scope="module")
def grounder():
    return Grounder.load()


SCENE = [("cup", "cup", "white", (0.65, -0.1)), ("plate", "plate", "white", (0.85, 0.2))]


@pytest.mark.parametrize(
    "text, orientation",
    [
        ("could you lay it on its side on the plate, please?", "sideways"),
        ("lay it on the plate on its side", "sideways"),
        ("put it on the plate right side up", "upright"),
        ("set it down on the plate the right way up", "upright"),
    ],
)
def test_an_orientation_in_other_words(grounder, make_world, text, orientation):
    result = grounder.ground(text, make_world(SCENE, holding="cup"), holding="cup")
    assert result.understood and result.command == "place", (result.reason, result.parse)
    assert (result.object, result.reference, result.relation) == ("cup", "plate", "on"), result.parse
    assert result.orientation == orientation, result.parse
