"""Negative selection said in people's words (helper "lang16b"): "except the one by the cup",
"but not the one in the front row", "neither X nor Y", "not one of the pair", "not part of the ring
around the blue one", and a second relative clause after "and" ("that is not in the middle row and
is not in the front row"). Each is read as the corpus's "X that is not <place>" (or a chain of
them), which the learned factors ground; on main each of these readings differs (a negation read
as a clause of its own or dropped, a group word grounded as a landmark).

The scenes are the language evaluation's (benchmarks/language_eval/scenes), whose geometry the
expectations were worked out from by the set's writer.
"""

from __future__ import annotations

from pathlib import Path

import pytest

from dgg_drake.grounding.commands import scenario_world
from dgg_drake.grounding.dgg import Grounder
from dgg_drake.grounding.negative_selection import negative_selection

SCENES = Path(__file__).resolve().parents[1] / "benchmarks" / "language_eval" / "scenes"


@pytest.fixture(scope="module")
def grounder():
    return Grounder.load()


@pytest.fixture(scope="module")
def worlds():
    return {name: scenario_world(str(SCENES / f"{name}.yaml")) for name in ("clutter_blocks_a", "clutter_groups")}


@pytest.mark.parametrize(
    "said, rewritten",
    [
        ("any red block except the one by the cup", "any red block that is not by the cup"),
        ("any green block is fine , except the one by the plate", "any green block that is not by the plate"),
        ("a yellow block , any of them except the one in the front row", "a yellow block that is not in the front row"),
        ("any can except the white one", "any can that is not white"),
        (
            "a red block , but not the one in the front row and not either of the ones at the back",
            "a red block that is not in the front row and not at the back",
        ),
        (
            "the green block that is in neither the middle row nor the front row",
            "the green block that is not in the middle row and not in the front row",
        ),
        ("a cup that is neither red nor blue", "a cup that is not red nor blue"),
        ("the yellow block that is not one of the pair", "the yellow block that is not in the pair"),
        (
            "the red block that is not part of the ring around the blue one",
            "the red block that is not around the blue one",
        ),
    ],
)
def test_negative_selection_is_said_as_a_negated_relative_clause(said, rewritten):
    assert negative_selection(said.split()) == rewritten.split()


@pytest.mark.parametrize(
    "text",
    [
        "put it in a bowl but not the small one",  # no place or colour of the excluded one: left as said
        "put it down but not the one on the plate",  # no description to narrow
        "any block from the row on my side , except the red ones",  # the clause would be "my side"'s
        "pick it up but not too fast",
    ],
)
def test_other_negations_are_left_as_said(text):
    assert negative_selection(text.split()) == text.split()


@pytest.mark.parametrize(
    "scene, text, expected",
    [
        # main: the second clause's "not" dropped (b13, in the front row, at p = 0.95).
        ("clutter_blocks_a", "the green block that is not in the middle row and is not in the front row", "b02"),
        # main: "and not in the front row" a negated clause of its own (ambiguous, p = 0.29).
        ("clutter_blocks_a", "The green block that is in neither the middle row nor the front row.", "b02"),
        # main: "part of the ring" a landmark of its own (g12, one of the ring, asked about).
        ("clutter_groups", "I want the red block that is not part of the ring around the blue one.", "g18"),
        # main: "that one of the pair" not read as a negation (g06, refused at p = 0.18).
        ("clutter_groups", "the yellow block that is not one of the pair", "g08"),
    ],
)
def test_negated_descriptions_pick_the_object_outside(grounder, worlds, scene, text, expected):
    result = grounder.ground(text, worlds[scene])
    assert (result.command, result.object, result.ambiguous) == ("pick_up", expected, False), result.phrases
    assert result.understood


def test_an_exception_to_any_leaves_the_choice_among_the_rest(grounder, worlds):
    # main: "except the one in the front row" unread; b14 (in the front row) refused at p = 0.14.
    result = grounder.ground(
        "get me a yellow block, any of them except the one in the front row", worlds["clutter_blocks_a"]
    )
    assert result.understood and not result.ambiguous, result.phrases
    assert result.object in ("b04", "b07")  # the yellow blocks outside the front row
