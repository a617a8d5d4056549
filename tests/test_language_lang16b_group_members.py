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
