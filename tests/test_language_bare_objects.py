"""Careless request forms: a demonstrative or "whatever" as the object ("put that in the bowl",
"grab whatever is farthest from me"), "mind -ing" without its "would you", "n" for "and",
"from my view", a side said again with its owner ("on the far right, my right") and a side in a
relative clause ("the block that's on my far left").

Each is in a scene where the old reading differs: "that" read as a place left the placement of the
held block without an object; "mind putting that on the book?" read as a "keep" of another object;
"pick up the can n put it on the plate" read as one clause, the plate refused ("matches nothing");
"whatever" was left out ("could not ground"); "from my view" was read as "away from" the table;
the restated side and the side in a relative clause were stray words, the reading not acted on.
"""

from __future__ import annotations

import pytest

from dgg_drake.grounding.bare_objects import bare_objects_in_corpus_words
from dgg_drake.grounding.dgg import Grounder


@pytest.fixture(scope="module")
def grounder():
    return Grounder.load()


SCENE = [
    ("can", "can", "blue", (0.8, 0.0)),
    ("plate", "plate", "yellow", (0.86, -0.3)),
    ("bowl", "bowl", "blue", (0.8, 0.25)),
    ("book", "book", "blue", (0.9, 0.05)),
    ("red_block", "block", "red", (0.65, -0.1)),
]


@pytest.fixture(scope="module")
def holding_the_block(make_world):
    return make_world(SCENE, holding="red_block")


@pytest.mark.parametrize(
    "text, reference, relation",
    [
        ("put that in the bowl", "bowl", "in"),
        ("place this on the plate", "plate", "on"),
        ("Would you be so kind as to put this in the bowl?", "bowl", "in"),
        ("mind putting that on the book?", "book", "on"),
    ],
)
def test_a_demonstrative_object_is_the_held_one(grounder, holding_the_block, text, reference, relation):
    result = grounder.ground(text, holding_the_block, holding="red_block")
    assert result.understood and result.command == "place", (result.reason, result.parse)
    assert (result.object, result.reference, result.relation) == ("red_block", reference, relation), result.parse


def test_n_joins_two_clauses(grounder, make_world):
    result = grounder.ground("would u pick up the can n put it on the plate", make_world(SCENE))
    assert result.understood and [c.command for c in result.clauses] == ["pick_up", "place"], (
        result.reason,
        result.parse,
    )
    place = result.clauses[1]
    assert (place.object, place.reference, place.relation) == ("can", "plate", "on"), result.parse


def test_whatever_is_any_object_so_described(grounder, make_world):
    result = grounder.ground("grab whatever is farthest from me", make_world(SCENE))
    assert result.understood and result.command == "pick_up", (result.reason, result.parse)
    assert result.object == "red_block", result.parse  # nearest the robot, 0.95 m from the speaker's feet


def test_from_my_view_is_the_speakers_side(grounder, make_world):
    result = grounder.ground("Put the can to the right of the book, from my view.", make_world(SCENE))
    assert result.understood, (result.reason, result.parse)
    place = result.clauses[-1]
    assert (place.object, place.reference, place.relation, place.perspective) == (
        "can",
        "book",
        "right_of",
        "speaker",
    ), result.parse


@pytest.mark.parametrize(
    "tokens, expected",
    [
        ("put that in the bowl", "put it in the bowl"),
        ("pick that up", "pick it up"),
        ("pick up that , please", "pick up it , please"),
        ("put that block in the bowl", "put that block in the bowl"),  # a description stays
        ("grab that one", "grab that one"),
        ("the block that is red", "the block that is red"),
        ("make sure that it is upright", "make sure that it is upright"),
        ("grab whatever is farthest from me", "grab the thing that is farthest from me"),
        ("whatever is fine", "whatever is fine"),
    ],
)
def test_only_a_bare_demonstrative_after_a_command_verb_is_rewritten(tokens, expected):
    assert " ".join(bare_objects_in_corpus_words(tokens.split())) == expected


ROW = [
    ("green_a", "block", "green", (0.75, -0.3)),
    ("green_b", "block", "green", (0.75, 0.0)),
    ("green_c", "block", "green", (0.75, 0.3)),
    ("cup", "cup", "white", (0.9, 0.0)),
]


@pytest.mark.parametrize(
    "text, expected",
    [
        # The speaker's right is the robot's left (+y).
        ("Could you take the green block on the far right, my right?", "green_c"),
        ("take the green block on the far left, my left", "green_a"),
        ("pick up the green block that's on my far left", "green_a"),
        ("grab the green block which is on your far left", "green_c"),
    ],
)
def test_a_side_restated_or_said_in_a_relative_clause(grounder, make_world, text, expected):
    result = grounder.ground(text, make_world(ROW))
    assert result.understood and not result.ambiguous and result.object == expected, (result.reason, result.parse)
