"""A place said before its command ("right there, let it go") is that command's place. The old
reading made "right there" a clause of its own, a placement at nothing, and the line's command
`place`.
"""

from __future__ import annotations

import pytest

from dgg_drake.grounding.dgg import Grounder
from dgg_drake.grounding.fronted_places import place_last


@pytest.fixture(scope="module")
def grounder():
    return Grounder.load()


def test_the_fronted_place_goes_to_the_end_of_the_command():
    tokens = "right there , let it go".split()
    assert place_last(tokens, ["RB", "RB", ",", "VB", "PRP", "VB"]) == "let it go right there".split()
    kept = "right there , the red one".split()
    assert place_last(kept, ["RB", "RB", ",", "DT", "JJ", "NN"]) is kept


def test_right_there_let_it_go_releases_the_held_block(grounder, make_world):
    world = make_world(
        [("red_block", "block", "red", (0.5, 0.0)), ("plate", "plate", "blue", (0.95, 0.3))], holding="red_block"
    )
    result = grounder.ground("right there, let it go", world)
    assert (result.command, result.object) == ("release", "red_block")
    assert len(result.clauses) == 1
    assert result.understood
