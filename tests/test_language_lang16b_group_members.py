"""A group named first and a member of it after (helper "lang16b"): "in the middle row, the two
blocks that are touching, give me the green one", "one of the four green blocks that are bunched
together, the one closest to me". Said as the corpus's "the <member> in the pair / group of four
<nouns>", the learned factors ground the member among the group; on main the group was a noun
phrase of its own (refused, or the green block of another row).
"""

from __future__ import annotations

from pathlib import Path

import pytest

from dgg_drake.grounding.commands import scenario_world
from dgg_drake.grounding.dgg import Grounder
from dgg_drake.grounding.group_phrases import group_phrases

SCENES = Path(__file__).resolve().parents[1] / "benchmarks" / "language_eval" / "scenes"


@pytest.fixture(scope="module")
def grounder():
    return Grounder.load()


@pytest.mark.parametrize(
    "said, rewritten",
    [
        (
            "in the middle row , the two blocks that are touching , give me the green one",
            "give me the green one in the pair of blocks in the middle row",
        ),
        (
            "one of the four green blocks that are bunched together , the one closest to me",
            "the one closest to me in the group of four green blocks",
        ),
        (
            "those two green blocks on my left that are close together , take the one nearer to me",
            "take the one nearer to me in the pair of green blocks on my left",
        ),
    ],
)
def test_a_group_then_its_member_is_the_member_in_the_group(said, rewritten):
    assert group_phrases(said.split()) == rewritten.split()


@pytest.mark.parametrize(
    "text",
    [
        "put it between the two red blocks",  # nothing said of them standing together
        "the two blocks , put them on the plate",  # no member named
        "in the pair of yellow blocks , put it down",  # no member named
        "of the pair of yellow blocks , take the one on my right",  # the group already a fronted place
    ],
)
def test_other_sentences_are_left_as_said(text):
    assert group_phrases(text.split()) == text.split()


@pytest.mark.parametrize(
    "scene, text, expected",
    [
        # main: refused, the place, the group and the member three noun phrases (p = 0.01).
        ("clutter_blocks_a", "in the middle row, the two blocks that are touching, give me the green one", "b06"),
        # main: g01 (the group's member nearest the gripper), refused at p = 0.18.
        ("clutter_groups", "one of the four green blocks that are bunched together, the one closest to me", "g02"),
    ],
)
def test_the_member_is_chosen_among_the_group(grounder, scene, text, expected):
    result = grounder.ground(text, scenario_world(str(SCENES / f"{scene}.yaml")))
    assert (result.command, result.object, result.understood, result.ambiguous) == (
        "pick_up",
        expected,
        True,
        False,
    ), result.phrases


def test_surrounded_said_alone_is_surrounded_by_things():
    assert group_phrases("the surrounded blue block".split()) == "the blue block that is surrounded by things".split()
    assert group_phrases("the block that is n't surrounded".split()) == (
        "the block that is n't surrounded by things".split()
    )
    assert group_phrases("the blue block surrounded by the red blocks".split()) == (
        "the blue block surrounded by the red blocks".split()
    )


@pytest.mark.parametrize(
    "text, expected",
    [
        # main: g12 (west of the blue block, not between it and the speaker), asked about.
        ("Pick up the red block between the surrounded blue block and me.", "g13"),
        # main: g12 at p = 0.90 ("surrounded" a selector of the blue block fitting the lone one).
        ("the red block to the left of the surrounded blue block, from my point of view", "g11"),
    ],
)
def test_the_surrounded_one_is_the_ringed_one(grounder, text, expected):
    result = grounder.ground(text, scenario_world(str(SCENES / "clutter_groups.yaml")))
    assert (result.command, result.object, result.understood, result.ambiguous) == (
        "pick_up",
        expected,
        True,
        False,
    ), result.phrases
