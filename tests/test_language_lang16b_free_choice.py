"""The speaker's leave to choose (helper "lang16b"): "either block, I do not care which", "any red
thing", "one of the yellow blocks, whichever, I really do not mind", "whichever red thing is
easiest for you to reach". Read as the corpus's "one of the <nouns>" (its member nearest the
gripper) with the "I do not mind" part dropped, the robot acts on one of the fitting objects
instead of asking which; on main each is refused (the "do not mind" read as a negated clause, a
bare "either block" as a description that fits two objects).
"""

from __future__ import annotations

from pathlib import Path

import pytest

from dgg_drake.grounding.commands import scenario_world
from dgg_drake.grounding.dgg import Grounder
from dgg_drake.grounding.free_choice import free_choice

SCENES = Path(__file__).resolve().parents[1] / "benchmarks" / "language_eval" / "scenes"


@pytest.fixture(scope="module")
def grounder():
    return Grounder.load()


@pytest.mark.parametrize(
    "said, rewritten",
    [
        ("pick up either block , i do not care which", "pick up one of the blocks"),
        ("grab any red thing", "grab one of the red things"),
        ("grab one of the yellow blocks , i really do not mind", "grab one of the yellow blocks"),
        ("grab whichever red thing is easiest for you to reach", "grab the red thing that is closest to you"),
    ],
)
def test_leave_to_choose_is_said_as_one_of(said, rewritten):
    assert free_choice(said.split()) == rewritten.split()


@pytest.mark.parametrize(
    "text",
    [
        "any red block that is not by the cup",  # the description goes on: the factors read "any"
        "put it on either end",  # no object kind
        "do n't put it there , i do not mind the noise",  # not a whole comma part of not minding
    ],
)
def test_other_wordings_are_left_as_said(text):
    assert free_choice(text.split()) == text.split()


@pytest.mark.parametrize(
    "scene, text, allowed",
    [
        ("simple_two_blocks", "pick up either block, I do not care which", None),
        (
            "clutter_blocks_a",
            "just grab one of the yellow blocks, whichever, I really do not mind",
            {"b04", "b07", "b14"},
        ),
    ],
)
def test_the_robot_chooses_instead_of_asking(grounder, scene, text, allowed):
    world = scenario_world(str(SCENES / f"{scene}.yaml"))
    result = grounder.ground(text, world)
    assert (result.command, result.understood, result.ambiguous) == ("pick_up", True, False), result.phrases
    if allowed is not None:
        assert result.object in allowed
    else:
        assert "block" in result.object
