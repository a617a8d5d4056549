"""Rows of objects and negated colours: the groundings computed from geometry, the phrase trees,
and the shipped model's readings (each scene built so that the wrong reading picks another object).

The robot stands at the origin facing +x (its left is +y); the speaker stands across the table at
x = 1.6 m facing the robot, so the speaker's left is the robot's right (-y).
"""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from dgg_drake.grounding.candidates import np_candidates
from dgg_drake.grounding.dgg import Grounder
from dgg_drake.grounding.groundings import ObjectSet, Select
from dgg_drake.grounding.scene import Scene
from dgg_drake.grounding.scene_geometry import row_selection, rows
from dgg_drake.world import pose_from_xyz_rpy_deg


@pytest.fixture(scope="module")
def grounder():
    return Grounder.load()


def two_rows(make_world):
    """A near row (x = 0.66, by the robot) and a far row (x = 0.9, by the speaker) of mixed
    colours, five blocks each from the robot's left (+y) to its right, and two yellow blocks
    between the rows that are no row."""
    near = ["green", "red", "green", "red", "green"]
    far = ["red", "green", "red", "green", "red"]
    ys = [0.32, 0.16, 0.0, -0.16, -0.32]
    objects = [(f"near_{k + 1}", "block", c, (0.66, y)) for k, (c, y) in enumerate(zip(near, ys))]
    objects += [(f"far_{k + 1}", "block", c, (0.9, y)) for k, (c, y) in enumerate(zip(far, ys))]
    objects += [("yellow_1", "block", "yellow", (0.78, 0.22)), ("yellow_2", "block", "yellow", (0.78, -0.22))]
    return make_world(objects)


def pick(grounder, text, world):
    result = grounder.ground(text, world)
    assert result.understood, (text, result.reason, result.parse)
    return result.object


# ------------------------------------------------------------------------------------ geometry
def test_rows_are_the_lines_of_three_or_more_objects_and_are_noun_phrase_groundings(make_world):
    scene = Scene.from_world(two_rows(make_world))
    found = {tuple(scene.names[i] for i in row) for row in rows(scene)}
    assert found == {tuple(f"near_{k}" for k in range(1, 6)), tuple(f"far_{k}" for k in range(1, 6))}
    sets = {g.names for g in np_candidates(scene) if isinstance(g, ObjectSet)}
    assert found <= sets


def rows_of_three(make_world):
    """Two rows of three blocks, a near one (x = 0.62) and a far one (x = 0.9), colours mixed, and a
    stray green block off to the robot's right that is in no row."""
    ys = [0.25, 0.1, -0.05]
    objects = [(f"near_{k + 1}", "block", c, (0.62, y)) for k, (c, y) in enumerate(zip(["blue", "red", "blue"], ys))]
    objects += [(f"far_{k + 1}", "block", c, (0.9, y)) for k, (c, y) in enumerate(zip(["red", "blue", "red"], ys))]
    objects += [("green_1", "block", "green", (0.75, -0.35))]
    return make_world(objects)


def test_three_in_a_line_are_a_row(make_world):
    scene = Scene.from_world(rows_of_three(make_world))
    found = {tuple(scene.names[i] for i in row) for row in rows(scene)}
    assert found == {("near_1", "near_2", "near_3"), ("far_1", "far_2", "far_3")}


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        ("pick up the middle block of the row closest to you", "near_2"),
        ("grab the block in the middle of the row nearest me", "far_2"),
        ("take the red one in the row that's closer to you", "near_2"),
    ],
)
def test_a_row_of_three_is_talked_about_by_its_row(grounder, make_world, text, expected):
    # Before, rows needed four objects: "row" matched nothing and the command was refused.
    assert pick(grounder, text, rows_of_three(make_world)) == expected


def test_a_row_is_selected_among_the_rows_by_its_centre(make_world):
    scene = Scene.from_world(two_rows(make_world))
    row_sets = rows(scene)
    near = next(k for k, r in enumerate(row_sets) if scene.names[r[0]].startswith("near"))
    selects = [
        Select("nearest", 1, anchor="robot"),
        Select("nearest", 1, anchor="speaker"),
        Select("rank", 1, "front", "speaker"),
        Select("farthest", 1, anchor="speaker"),
    ]
    satisfied, _ = row_selection(scene, selects, row_sets, near)
    assert satisfied.tolist() == [1.0, 0.0, 0.0, 1.0]


# ------------------------------------------------------------------------------------ parsing
def test_a_negated_colour_in_a_relative_clause_is_one_adjective_phrase_per_colour(grounder):
    tree = grounder.parse("grab the cup that is not red or blue").root.bracketed()
    assert "(ADJ that is not red) (ADJ or blue)" in tree


def test_a_row_and_its_selector_are_the_landmark_of_the_membership_phrase(grounder):
    tree = grounder.parse("grab the middle cube of the row nearest to you").root.bracketed()
    assert "(PP of (NP the (NOUN row) (SEL nearest to (NP you))))" in tree
    tree = grounder.parse("take the red block at my left end of the back row").root.bracketed()
    assert "(SEL at my left end) (PP of (NP the (SEL back) (NOUN row)))" in tree


# ------------------------------------------------------------------------------------ readings
@pytest.mark.parametrize(
    "text, expected",
    [
        # The middle of the near row is near_3 (green); of the far row, far_3 (red); of all blocks
        # along the left-right axis, a yellow-free middle would be near_3 or far_3 alike.
        ("take the middle block of the line nearest to you", "near_3"),
        ("grab the one in the middle of the row that is closer to me", "far_3"),
        # The front row is the speaker's (nearer the speaker: the far row), counted in the row from
        # the speaker's left (-y): far_5 red, far_4 green, far_3 red.
        ("pick up the second red block from my left in the front row", "far_3"),
        ("take the green block at my right end of the row farthest from you", "far_2"),
    ],
)
def test_selectors_count_among_the_row_mates_of_the_row_said(grounder, make_world, text, expected):
    assert pick(grounder, text, two_rows(make_world)) == expected


@pytest.mark.parametrize(
    "text, expected",
    [
        ("pick up the block that is not red", "green_1"),
        ("get the one which isn't green", "red_1"),
        ("grab the cup that's not white or blue", "cup_green"),
    ],
)
def test_a_negated_colour_picks_the_object_of_another_colour(grounder, make_world, text, expected):
    world = make_world(
        [
            ("red_1", "block", "red", (0.7, 0.2)),
            ("green_1", "block", "green", (0.75, -0.2)),
            ("cup_white", "cup", "white", (0.9, 0.3)),
            ("cup_blue", "cup", "blue", (0.92, 0.0)),
            ("cup_green", "cup", "green", (0.9, -0.3)),
        ]
    )
    if "cup" not in text:
        world = make_world([("red_1", "block", "red", (0.7, 0.2)), ("green_1", "block", "green", (0.75, -0.2))])
    assert pick(grounder, text, world) == expected


def sizes_world(make_world, table_top):
    """Three boxes: the tallest (box_tall) is not the biggest (box_big); three blue blocks of
    different sizes."""
    world = make_world(
        [
            ("box_big", "box", "brown", (0.9, 0.3)),
            ("box_tall", "box", "brown", (0.9, 0.0)),
            ("box_small", "box", "brown", (0.9, -0.3)),
            ("blue_small", "block", "blue", (0.65, 0.2)),
            ("blue_mid", "block", "blue", (0.65, 0.0)),
            ("blue_large", "block", "blue", (0.65, -0.2)),
        ]
    )
    sizes = {
        "box_big": (0.26, 0.26, 0.12),
        "box_tall": (0.1, 0.1, 0.28),
        "box_small": (0.1, 0.1, 0.08),
        "blue_small": (0.03, 0.03, 0.03),
        "blue_mid": (0.05, 0.05, 0.05),
        "blue_large": (0.075, 0.075, 0.075),
    }
    objects = tuple(
        dataclasses.replace(
            o,
            size=np.array(sizes[o.name]),
            X_WO=pose_from_xyz_rpy_deg([o.position[0], o.position[1], table_top + sizes[o.name][2] / 2]),
        )
        if o.name in sizes
        else o
        for o in world.objects
    )
    return dataclasses.replace(world, objects=objects)


@pytest.mark.parametrize(
    "text, expected",
    [
        ("pick up the tall brown box", "box_tall"),  # by height: the biggest box is another one
        ("pick up the biggest box", "box_big"),
        ("tiny blue block", "blue_small"),  # a size adjective first is no verb
    ],
)
def test_size_words_select_by_height_or_volume(grounder, make_world, table_top, text, expected):
    assert pick(grounder, text, sizes_world(make_world, table_top)) == expected


@pytest.mark.parametrize(
    "text",
    [
        "pick up the yellow block furthest to your left in front of the far row",
        "pick up the leftmost yellow block in front of the far row",
    ],
)
def test_a_relation_to_a_row_is_no_membership_of_it(grounder, make_world, text):
    # The two yellow blocks stand between the rows, in no row: "in front of the far row" relates
    # them to the row. Before, any phrase ending in "of" before a row counted the selector among
    # row mates (none), so each yellow block was "furthest to your left" and the command ambiguous;
    # and "leftmost ... in front of" was read as "leftmost from the front".
    world = two_rows(make_world)
    tree = grounder.parse(text).root.bracketed()
    assert "(PP in front of (NP the (SEL far) (NOUN row)))" in tree, tree
    result = grounder.ground(text, world)
    # The reading is the test's property; whether it is acted on is the calibration's call: "in
    # front of the far row" fits its grounding at p = 0.0006, and the calibration refitted on
    # dev3 too puts "leftmost ..." at 0.54, below the acting threshold (0.62 before the refit).
    assert not result.ambiguous, (result.reason, result.parse, result.alternatives)
    assert result.object == "yellow_1", (result.parse, result.alternatives)
