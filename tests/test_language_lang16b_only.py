""" "The only thing on the plate" (helper "lang16b"): the corpus's "only" compares the objects the
description's colour and kind fit, not those its place fits, so on main "only" fitted nothing
(refused). Said without "only" the place picks the object out; "on top of something" is on top of
another object.
"""

from __future__ import annotations

from pathlib import Path

import pytest

from dgg_drake.grounding.commands import scenario_world
from dgg_drake.grounding.dgg import Grounder
from dgg_drake.grounding.only_phrases import only_phrases

SCENES = Path(__file__).resolve().parents[1] / "benchmarks" / "language_eval" / "scenes"


@pytest.fixture(scope="module")
def grounder():
    return Grounder.load()


@pytest.mark.parametrize(
    "said, rewritten",
    [
        ("the only thing on the plate", "the thing on the plate"),
        ("the only block on top of something", "the block on top of another object"),
        ("the orange block that is n't near anything else", "the orange block that 's by itself"),
        ("grab the only orange block", "grab the only orange block"),  # the description alone: kept
        ("the only cup", "the only cup"),
    ],
)
def test_only_with_a_place_is_said_without_only(said, rewritten):
    assert only_phrases(said.split()) == rewritten.split()


@pytest.mark.parametrize(
    "scene, text, expected",
    [
        ("clutter_landmarks", "the only thing on the plate", "k07"),
        ("clutter_sizes", "the only block on top of something", "z10"),
    ],
)
def test_the_only_object_at_a_place_is_picked(grounder, scene, text, expected):
    result = grounder.ground(text, scenario_world(str(SCENES / f"{scene}.yaml")))
    assert (result.command, result.object, result.understood, result.ambiguous) == (
        "pick_up",
        expected,
        True,
        False,
    ), result.phrases
