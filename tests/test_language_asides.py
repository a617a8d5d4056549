"""What people say around a command: a request wrapper, an interruption, a remark, a "don't" first.

Each is in a scene where the reading without it does something else: "is there any way you could
hand me the bowl?" read word by word is a placement "there"; "wait, don't put it in the bowl, put it
on the plate" read from its first word is a stop; "keep it upright, it has coffee in it" with the
remark read as part of the command is a placement of the mug in itself; "don't put it on the
plate. Put it next to the bowl instead." read sentence by sentence is the placement on the plate.
"""

from __future__ import annotations

import pytest

from dgg_drake.grounding.dgg import Grounder


@pytest.fixture(scope="module")
def grounder():
    return Grounder.load()


SCENE = [
    ("mug", "mug", "white", (0.7, 0.2)),
    ("bowl", "bowl", "blue", (0.8, -0.2)),
    ("plate", "plate", "white", (0.9, 0.25)),
    ("green_block", "block", "green", (0.65, -0.05)),
]


@pytest.fixture(scope="module")
def kitchen_table(make_world):
    return make_world(SCENE)


@pytest.fixture(scope="module")
def holding_the_block(make_world):
    return make_world(SCENE, holding="green_block")


@pytest.mark.parametrize(
    "text", ["Is there any way you could hand me the bowl?", "any chance you could grab the bowl?"]
)
def test_a_request_asked_as_a_question_of_possibility(grounder, kitchen_table, text):
    result = grounder.ground(text, kitchen_table)
    assert result.understood and result.command == "pick_up" and result.object == "bowl", (result.reason, result.parse)


def test_wait_before_a_correction_is_not_a_stop(grounder, holding_the_block):
    world = holding_the_block
    result = grounder.ground("Wait, don't put it in the bowl, put it on the plate.", world, holding="green_block")
    assert result.understood and result.command == "place", (result.reason, result.parse)
    assert (result.reference, result.relation) == ("plate", "on") and "bowl" in result.avoid, result.parse
    assert grounder.ground("wait, stop", world, holding="green_block").command == "stop"


def test_what_the_held_object_has_in_it_is_a_remark(grounder, make_world):
    result = grounder.ground("Keep it upright, it has coffee in it.", make_world(SCENE, holding="mug"), holding="mug")
    assert result.understood and result.command == "keep" and result.orientation == "upright", (
        result.reason,
        result.parse,
    )


@pytest.mark.parametrize(
    "text",
    [
        "Would you mind not dropping it on the plate? Put it next to the bowl instead.",
        "Don't put it on the plate. Put it next to the bowl instead.",
    ],
)
def test_a_dont_sentence_before_what_to_do_instead(grounder, holding_the_block, text):
    world = holding_the_block
    result = grounder.ground(text, world, holding="green_block")
    assert result.understood and result.command == "place", (result.reason, result.parse)
    assert (result.reference, result.relation) == ("bowl", "next_to") and "plate" in result.avoid, result.parse
