"""A side rank ("on my right", "the leftmost") that holds by less than its clear margin is a question.

The corpus says a rank only when the next object of its description is more than CLEAR_MARGIN_M
(3 cm) further along the selector's axis, so two blocks standing that close along it are ones a
person has not told apart: the robot asks which, rather than acting on the one a centimetre or two
further out. The scenes put such a pair on one side, so that acting would pick one of them, beside a
scene where the same words single one block out clearly.
"""

from __future__ import annotations

import pytest

from dgg_drake.grounding.dgg import Grounder


@pytest.fixture(scope="module")
def grounder():
    return Grounder.load()


def _scene(make_world, second_y):
    # Speaker at x = 1.6 facing the robot: the speaker's right is the robot's left (+y).
    return make_world(
        [
            ("blue_out", "block", "blue", (0.95, 0.30)),
            ("blue_in", "block", "blue", (0.70, second_y)),
            ("blue_far_left", "block", "blue", (0.85, -0.35)),
            ("red_middle", "block", "red", (0.80, 0.0)),
            ("yellow_left", "block", "yellow", (0.70, -0.20)),
        ]
    )


@pytest.fixture(scope="module")
def close_pair(make_world):
    """Two blue blocks 2 cm apart across the speaker's right side, one nearer the robot."""
    return _scene(make_world, 0.28)


@pytest.fixture(scope="module")
def clear_pair(make_world):
    """The same, the second blue block 15 cm further in."""
    return _scene(make_world, 0.15)


TEXTS = ["pick up the blue block on my right", "grab the blue block furthest to my right", "the blue one on your left"]


@pytest.mark.parametrize("text", TEXTS)
def test_a_rank_that_two_blocks_nearly_share_is_ambiguous_between_them(grounder, close_pair, text):
    result = grounder.ground(text, close_pair)
    assert result.ambiguous
    # The question tells the two apart, not the chosen block from some block of another colour.
    assert {result.object, result.alternatives[0][0]} == {"blue_out", "blue_in"}
    assert result.question == "Which blue block: the one closer to you or the one farther from you?"


@pytest.mark.parametrize("text", TEXTS)
def test_a_rank_with_its_margin_to_spare_is_acted_on(grounder, clear_pair, text):
    result = grounder.ground(text, clear_pair)
    assert result.understood and not result.ambiguous
    assert result.object == "blue_out"
