"""Lines and rows as people describe them: a line across the table, an end of a line, a row named
alone beside the command, a row said by the edge it runs along, a count "counting from" a side.

Each scene is one where the old reading gives another answer: a diagonal line was no row at all
("'line' matches nothing"), "at the far end of the line" read "end" as a block, ", front row"
was a second noun phrase the ordinal did not count in, and "counting from your left" after the
noun was a place on the table.
"""

from __future__ import annotations

import numpy as np
import pytest

from dgg_drake.grounding.dgg import Grounder
from dgg_drake.grounding.groundings import Select
from dgg_drake.grounding.lines import oblique_lines
from dgg_drake.grounding.row_phrases import rewrite
from dgg_drake.grounding.scene import Scene
from dgg_drake.grounding.scene_geometry import row_of, rows, select_satisfaction


@pytest.fixture(scope="module")
def grounder():
    return Grounder.load()


# Speaker at x = 1.6 facing the robot: the speaker's left is the robot's right (-y).
_DIAGONAL = [
    ("green_near_left", "block", "green", (1.0, -0.4)),
    ("blue_2", "block", "blue", (0.93, -0.27)),
    ("green_3", "block", "green", (0.87, -0.13)),
    ("green_middle", "block", "green", (0.8, 0.0)),
    ("blue_5", "block", "blue", (0.73, 0.13)),
    ("green_6", "block", "green", (0.67, 0.27)),
    ("blue_far_end", "block", "blue", (0.6, 0.4)),
    ("blue_off_line", "block", "blue", (0.65, -0.14)),
    ("white_cup", "cup", "white", (0.65, -0.25)),
]
_LINE = ["green_near_left", "blue_2", "green_3", "green_middle", "blue_5", "green_6", "blue_far_end"]


@pytest.fixture(scope="module")
def diagonal(make_world):
    return make_world(_DIAGONAL)


def test_a_diagonal_line_is_a_row_and_the_blocks_off_it_are_not_in_it(diagonal):
    scene = Scene.from_world(diagonal)
    lines = [sorted(scene.names[i] for i in line) for line in rows(scene)]
    assert sorted(_LINE) in lines
    assert not any("blue_off_line" in line for line in lines)


def test_objects_scattered_at_random_seldom_make_a_line_across_the_table():
    # 500 tables of 12 objects scattered uniformly (0.7 m x 1.1 m): a line across the table needs
    # four evenly spaced objects in a straight line, which chance gives on 2 of them.
    rng = np.random.default_rng(7)
    with_a_line = 0
    for _ in range(500):
        points = np.column_stack([rng.uniform(-0.35, 0.35, 12), rng.uniform(-0.55, 0.55, 12)])
        with_a_line += bool(oblique_lines(points, list(range(12)), 0.22, []))
    assert with_a_line <= 5


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        ("pick up the block in the middle of the diagonal line", "green_middle"),
        ("blue block not on the line", "blue_off_line"),
        ("pick up the block at the end of the line that's farthest from me", "blue_far_end"),
        ("take the blue block at the far end of the line, the end nearest you", "blue_far_end"),
    ],
)
def test_a_line_across_the_table_grounds_as_a_row(grounder, diagonal, text, expected):
    result = grounder.ground(text, diagonal)
    assert result.understood and not result.ambiguous, result.reason
    assert result.object == expected


@pytest.fixture(scope="module")
def two_rows(make_world):
    # The near row (the speaker's, x = 0.9) and the far row (x = 0.65), five blocks each.
    near = [(f"near_{k}", "block", "red" if k % 2 else "green", (0.9, -0.3 + 0.15 * k)) for k in range(5)]
    far = [(f"far_{k}", "block", "green" if k % 2 else "red", (0.62, -0.28 + 0.15 * k)) for k in range(5)]
    return make_world(near + far)


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        # The speaker's left is -y: near_0 first, near_1 second.
        ("2nd block from my left, front row", "near_1"),
        ("back row, 2nd from my left", "far_1"),
        # The robot's left is +y: near_4 first, near_2 third.
        ("Pick up the third block from your left in the row along my edge of the table.", "near_2"),
        ("Pick up the block at the end of the back row on my right.", "far_4"),
    ],
)
def test_a_row_said_in_other_words_is_where_the_count_is_made(grounder, two_rows, text, expected):
    result = grounder.ground(text, two_rows)
    assert result.understood and not result.ambiguous, result.reason
    assert result.object == expected


def test_counting_from_a_side_after_the_noun_is_the_ordinals_side(grounder, diagonal):
    # Greens from the robot's left (+y): green_6, green_middle, green_3 (from the speaker's left
    # the third is green_middle).
    result = grounder.ground("pick up the third green block counting from your left", diagonal)
    assert result.understood and not result.ambiguous, result.reason
    assert result.object == "green_3"


@pytest.mark.parametrize(
    ("said", "written"),
    [
        ("the blue one at the far end of the line , away from me", "the blue one farthest from me in the row"),
        ("grab the green block at my end of the line , the very end", "grab the green block closest to me in the row"),
        (
            "the block at the end of the row closest to you , on my left",
            "the block at my left end of the row closest to you",
        ),
        ("middle row , third from your right", "the third one from your right in the middle row"),
        (
            "the third block from your left in the row along my side",
            "the third block from your left in the row closest to me",
        ),
    ],
)
def test_row_phrases_are_written_in_the_corpus_words(said, written):
    assert " ".join(rewrite(said.split())) == written


def test_an_end_said_with_nothing_to_tell_which_stays_as_it_is():
    said = "pick up the block at the end of the line".split()
    assert rewrite(said) == "pick up the block at the end of the row".split()


@pytest.fixture(scope="module")
def grid_with_empty_places(make_world):
    # Three rows of four places (y = -0.3, -0.1, 0.1, 0.3); the speaker's front row (x = 0.95) has
    # its place at y = 0.1 empty, the back row its place at y = 0.3. Each row's second place from
    # the speaker's left (y = -0.1) is filled, so the y = -0.1 column is a line of three as well.
    return make_world(
        [
            ("front_1", "block", "orange", (0.95, -0.3)),
            ("front_2", "block", "purple", (0.95, -0.1)),
            ("front_4", "block", "orange", (0.95, 0.3)),
            ("middle_2", "block", "white", (0.8, -0.1)),
            ("middle_3", "block", "orange", (0.8, 0.1)),
            ("middle_4", "block", "purple", (0.8, 0.3)),
            ("back_1", "block", "purple", (0.65, -0.3)),
            ("back_2", "block", "orange", (0.65, -0.1)),
            ("back_3", "block", "white", (0.65, 0.1)),
        ]
    )


def test_a_grid_row_with_an_empty_place_is_one_row(grid_with_empty_places):
    scene = Scene.from_world(grid_with_empty_places)
    lines = [sorted(scene.names[i] for i in line) for line in rows(scene)]
    assert ["front_1", "front_2", "front_4"] in lines


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        # Counted in the front row: its third from the speaker's left is front_4 (the back row's
        # third, back_3, is what the robot's front row gave).
        ("Pick up the third block from my left in the front row.", "front_4"),
        # The middle of the three rows, not of four lines with the y = -0.1 column among them.
        ("Pick up the orange block in the middle row.", "middle_3"),
    ],
)
def test_rows_of_a_grid_are_counted_among_the_rows_parallel_to_them(grounder, grid_with_empty_places, text, expected):
    result = grounder.ground(text, grid_with_empty_places)
    assert result.understood and not result.ambiguous, result.reason
    assert result.object == expected


def test_a_grids_columns_are_not_rows(grid_with_empty_places):
    # The y = -0.1 column (front_2, middle_2, back_2) crosses the three rows.
    scene = Scene.from_world(grid_with_empty_places)
    lines = [sorted(scene.names[i] for i in line) for line in rows(scene)]
    assert ["back_2", "front_2", "middle_2"] not in lines
    assert len(lines) == 3


def test_counting_in_a_grid_row_is_not_thrown_off_by_the_column_through_the_block(grounder, grid_with_empty_places):
    # front_2 also stands in the y = -0.1 column: counted among that column's blocks too, the
    # second from the speaker's left (-y) tied with middle_2 and back_2 and fitted no block.
    result = grounder.ground("In the row closest to me, pick up the second block from my left.", grid_with_empty_places)
    assert result.understood and not result.ambiguous, result.reason
    assert result.object == "front_2"


def test_none_of_a_row_of_evenly_spaced_blocks_stands_alone(grid_with_empty_places):
    # Counted among its row mates, each block of the back row (20 cm apart) was "the lone one",
    # and "big block in the back row" of the fresh3_grid scene went to the lone reading.
    scene = Scene.from_world(grid_with_empty_places)
    satisfied, _ = select_satisfaction(scene, Select("alone"), row_of(scene))
    back_row = [scene.index(name) for name in ("back_1", "back_2", "back_3")]
    assert not satisfied[back_row].any()


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        # Seen from the speaker as a map: top is the far side (x = 0.65), left the speaker's (-y).
        ("Pick up the block in the top left corner of the grid.", "back_1"),
        ("Pick up the block at the bottom right of the grid.", "front_4"),
    ],
)
def test_a_corner_of_the_grid_is_its_block_nearest_that_corner(grounder, grid_with_empty_places, text, expected):
    result = grounder.ground(text, grid_with_empty_places)
    assert result.understood and not result.ambiguous, result.reason
    assert result.object == expected


@pytest.fixture(scope="module")
def l_shape(make_world):
    # A row of six along the speaker's side (x = 0.95) and a leg of three running from its
    # speaker's-left end (y = -0.36) towards the robot: the corner block stands in both.
    colours = ["red", "blue", "red", "yellow", "blue", "red"]
    row = [(f"row_{k}", "block", colour, (0.95, -0.36 + 0.12 * k)) for k, colour in enumerate(colours)]
    leg = [
        (f"leg_{k}", "block", colour, (0.95 - 0.12 * k, -0.36))
        for k, colour in ((1, "blue"), (2, "yellow"), (3, "red"))
    ]
    return make_world(row + leg)


def test_a_count_in_a_row_runs_along_that_row_where_another_line_crosses_it(grounder, l_shape):
    # The reds of the near row from the robot's left (+y): row_5, row_2, row_0 (the corner). Counted
    # among the leg's blocks too, the corner tied with leg_3 (as far to the left) and fitted nothing.
    result = grounder.ground("pick up the third red block from your left in the row closest to me", l_shape)
    assert result.understood and not result.ambiguous, result.reason
    assert result.object == "row_0"
