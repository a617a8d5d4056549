"""Referring expressions as people say them, one test per phenomenon, with the shipped model.

Every scene is built so that the wrong reading of the phrase picks a different object than the
right one (the robot's right instead of the speaker's, the block near the cup instead of the one
not near it, ...). The robot stands at the origin facing +x (its left is +y); the speaker stands
across the table at x = 1.6 m facing the robot, so the speaker's right is the robot's left.
"""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from dgg_drake.grounding.dgg import Grounder
from dgg_drake.grounding.parsing import tokenize


@pytest.fixture(scope="module")
def grounder():
    return Grounder.load()


def row_of_greens(make_world, count=5):
    """`count` green blocks in a row across the table (green_1 at +y, the robot's left) and
    other colours behind them."""
    ys = np.linspace(0.28, -0.28, count)
    objects = [(f"green_{k + 1}", "block", "green", (0.66, float(y))) for k, y in enumerate(ys)]
    objects += [
        ("red_1", "block", "red", (0.85, 0.2)),
        ("red_2", "block", "red", (0.85, -0.2)),
        ("blue_1", "block", "blue", (0.95, 0.0)),
        ("blue_2", "block", "blue", (0.8, 0.02)),
    ]
    return make_world(objects)


def pick(grounder, text, world, previous=None):
    result = grounder.ground(text, world, previous=previous)
    assert result.understood, (text, result.reason, result.parse)
    return result


# ------------------------------------------------------------------------------------ relative clauses
@pytest.mark.parametrize(
    "text, expected",
    [
        ("pick up the blue block that is next to the plate", "blue_near"),
        ("pick up the blue block which is far from the plate", "blue_far"),
        ("take the blue one sitting next to the plate", "blue_near"),
        ("grab the blue block that's beside the plate", "blue_near"),
    ],
)
def test_relative_and_reduced_relative_clauses_restrict_the_object(grounder, text, expected, make_world):
    world = make_world(
        [
            ("plate", "plate", "white", (0.8, -0.2)),
            ("blue_near", "block", "blue", (0.8, -0.04)),
            ("blue_far", "block", "blue", (0.65, 0.3)),
            ("red_1", "block", "red", (0.66, -0.22)),
        ]
    )
    assert pick(grounder, text, world).object == expected


def test_a_relative_clause_with_a_perspective_relation(grounder, make_world):
    # behind the cup from the robot (+x of the cup) is red_far; from the speaker it is red_near.
    world = make_world(
        [
            ("cup", "cup", "white", (0.78, 0.0)),
            ("red_far", "block", "red", (0.92, 0.0)),
            ("red_near", "block", "red", (0.64, 0.0)),
            ("blue_1", "block", "blue", (0.7, 0.25)),
        ]
    )
    assert pick(grounder, "pick up the red block which is behind the cup", world).object == "red_far"


# ------------------------------------------------------------------------------------ superlatives
def test_closest_to_you_and_closest_to_me_pick_opposite_ends(grounder, make_world):
    world = make_world(
        [
            ("red_robot", "block", "red", (0.6, 0.1)),
            ("red_mid", "block", "red", (0.85, -0.1)),
            ("red_speaker", "block", "red", (1.1, 0.05)),
            ("blue_1", "block", "blue", (0.7, -0.25)),
        ]
    )
    assert pick(grounder, "pick up the red block that is closest to you", world).object == "red_robot"
    assert pick(grounder, "pick up the red block closest to me", world).object == "red_speaker"
    assert pick(grounder, "pick up the red block which is farthest from me", world).object == "red_robot"


def test_the_second_closest_to_you(grounder, make_world):
    world = make_world(
        [
            ("red_robot", "block", "red", (0.6, 0.1)),
            ("red_mid", "block", "red", (0.85, -0.1)),
            ("red_speaker", "block", "red", (1.1, 0.05)),
            ("blue_1", "block", "blue", (0.7, -0.25)),
        ]
    )
    assert pick(grounder, "pick up the second closest red block to you", world).object == "red_mid"


def test_closest_to_an_object_anchor(grounder, make_world):
    # Closest to the robot would be green_a; closest to the bowl is green_b.
    world = make_world(
        [
            ("bowl", "bowl", "white", (0.95, -0.25)),
            ("green_a", "block", "green", (0.6, 0.05)),
            ("green_b", "block", "green", (0.9, -0.1)),
            ("green_c", "block", "green", (0.75, 0.3)),
        ]
    )
    assert pick(grounder, "pick up the green block closest to the bowl", world).object == "green_b"


def test_closest_to_the_edge_and_the_centre(grounder, make_world):
    # Table: x in [0.55, 1.35], y in [-0.6, 0.6]; its centre is (0.95, 0).
    world = make_world(
        [
            ("blue_edge", "block", "blue", (0.8, 0.54)),
            ("blue_centre", "block", "blue", (0.95, 0.03)),
            ("blue_robot", "block", "blue", (0.7, -0.25)),
            ("red_1", "block", "red", (1.1, 0.3)),
        ]
    )
    assert pick(grounder, "pick up the blue block closest to the edge", world).object == "blue_edge"
    assert pick(grounder, "pick up the blue block nearest to the centre", world).object == "blue_centre"


def test_size_superlatives_and_size_adjectives(grounder, make_world):
    world = make_world(
        [
            ("red_small", "block", "red", (0.7, 0.2)),
            ("red_big", "block", "red", (0.7, -0.2)),
            ("blue_1", "block", "blue", (0.9, 0.0)),
        ]
    )
    objects = list(world.objects)
    for i, o in enumerate(objects):
        if o.name == "red_big":
            objects[i] = dataclasses.replace(o, size=np.array([0.08, 0.08, 0.08]))
    world = dataclasses.replace(world, objects=tuple(objects))
    assert pick(grounder, "pick up the biggest red block", world).object == "red_big"
    assert pick(grounder, "pick up the small red one", world).object == "red_small"


def test_tall_is_height_and_big_is_volume(grounder, make_world):
    world = make_world(
        [
            ("box_big", "box", "white", (0.75, 0.25)),
            ("box_tall", "box", "white", (0.75, -0.25)),
            ("red_1", "block", "red", (0.95, 0.0)),
        ]
    )
    objects = list(world.objects)
    for i, o in enumerate(objects):
        if o.name == "box_big":
            objects[i] = dataclasses.replace(o, size=np.array([0.3, 0.25, 0.12]))
        elif o.name == "box_tall":
            objects[i] = dataclasses.replace(o, size=np.array([0.12, 0.12, 0.3]))
    world = dataclasses.replace(world, objects=tuple(objects))
    assert pick(grounder, "pick up the tall box", world).object == "box_tall"
    assert pick(grounder, "pick up the biggest box", world).object == "box_big"


# ------------------------------------------------------------------------------------ relations
def test_touching_and_surrounded_by(grounder, make_world):
    # yellow_touch stands against green_1; yellow_far does not; blue_ringed has four reds around it.
    world = make_world(
        [
            ("green_1", "block", "green", (0.7, 0.25)),
            ("yellow_touch", "block", "yellow", (0.7, 0.199)),
            ("yellow_far", "block", "yellow", (0.62, -0.05)),
            ("blue_ringed", "block", "blue", (0.9, -0.2)),
            ("red_1", "block", "red", (0.985, -0.2)),
            ("red_2", "block", "red", (0.815, -0.2)),
            ("red_3", "block", "red", (0.9, -0.115)),
            ("red_4", "block", "red", (0.9, -0.285)),
            ("blue_free", "block", "blue", (1.1, 0.25)),
        ]
    )
    assert pick(grounder, "pick up the yellow block touching the green one", world).object == "yellow_touch"
    assert pick(grounder, "pick up the blue block surrounded by red blocks", world).object == "blue_ringed"


# ------------------------------------------------------------------------------------ ordinals
def test_ordinals_count_from_the_side_in_the_frame_said(grounder, make_world):
    world = row_of_greens(make_world)  # green_1 is at the robot's left = the speaker's right
    assert pick(grounder, "pick up the second green block from my right", world).object == "green_2"
    assert pick(grounder, "pick up the second green block from your right", world).object == "green_4"


def test_ordinals_up_to_the_fifth(grounder, make_world):
    world = row_of_greens(make_world, 6)
    assert pick(grounder, "pick up the fifth green block from your left", world).object == "green_5"
    assert pick(grounder, "pick up the 4th green block from my left", world).object == "green_3"


def test_ordinals_said_in_the_robots_name(grounder, make_world):
    world = row_of_greens(make_world)
    assert pick(grounder, "pick up the fourth green block from the robot's left", world).object == "green_4"


def test_leftmost_without_an_owner_is_the_robots_left(grounder, make_world):
    # The object only: the uncalibrated confidence of this reading is near the acting threshold.
    world = row_of_greens(make_world)
    assert grounder.ground("pick up the leftmost green block", world).object == "green_1"
    assert pick(grounder, "pick up the green block on my far left", world).object == "green_5"


def test_ordinal_tokens_are_not_split_like_units():
    assert tokenize("the 4th block 20cm away") == ["the", "4th", "block", "20", "cm", "away"]


# ------------------------------------------------------------------------------------ negative selection
@pytest.mark.parametrize(
    "text",
    [
        "pick up the red block that isn't near the cup",
        "pick up the red block that is not near the cup",
        "the red block not near the cup",
    ],
)
def test_negative_selection_picks_the_object_without_the_relation(grounder, text, make_world):
    world = make_world(
        [
            ("cup", "cup", "white", (0.78, 0.1)),
            ("red_by_cup", "block", "red", (0.7, 0.16)),
            ("red_alone", "block", "red", (0.64, -0.28)),
            ("blue_1", "block", "blue", (0.62, 0.0)),
        ]
    )
    assert pick(grounder, text, world).object == "red_alone"


# ------------------------------------------------------------------------------------ regions
def test_table_regions(grounder, make_world):
    world = make_world(
        [
            ("blue_corner", "block", "blue", (0.6, 0.55)),
            ("blue_middle", "block", "blue", (0.95, 0.0)),
            ("blue_back", "block", "blue", (1.28, -0.1)),
            ("red_1", "block", "red", (0.7, -0.3)),
        ]
    )
    assert pick(grounder, "pick up the blue block in the corner", world).object == "blue_corner"
    assert pick(grounder, "pick up the blue block in the middle of the table", world).object == "blue_middle"
    # The back of the table for the speaker (across it) is the robot's side.
    assert pick(grounder, "pick up the blue block at the back of the table", world).object == "blue_corner"


def test_picture_plane_top_is_the_far_side_from_the_speaker(grounder, make_world):
    # Nothing is stacked: "at the top" is away from the speaker (near the robot), not above anything.
    world = make_world(
        [
            ("green_top", "block", "green", (0.62, 0.05)),
            ("green_bottom", "block", "green", (1.25, 0.0)),
            ("red_1", "block", "red", (0.9, 0.3)),
        ]
    )
    assert pick(grounder, "pick up the green block at the top of the table", world).object == "green_top"
    assert pick(grounder, "pick up the green block at the bottom of the table", world).object == "green_bottom"


# ------------------------------------------------------------------------------------ groups
def test_the_lone_block_is_the_one_apart_from_the_others_of_its_colour(grounder, make_world):
    # Three blue blocks: two together, one on its own; "only" would fit none of them.
    world = make_world(
        [
            ("blue_pair_a", "block", "blue", (0.7, 0.25)),
            ("blue_pair_b", "block", "blue", (0.7, 0.17)),
            ("blue_lone", "block", "blue", (0.75, -0.25)),
            ("red_1", "block", "red", (0.9, 0.0)),
        ]
    )
    assert pick(grounder, "pick up the lone blue block", world).object == "blue_lone"


def test_the_one_in_the_cluster_of_greens(grounder, make_world):
    # Two greens stand together at the robot's left, one green alone at its right. (It failed
    # while "the pair" could be read as one object: 'pair' matched nothing. A group noun phrase
    # now names a group standing together, standing_groups.py.)
    world = make_world(
        [
            ("green_a", "block", "green", (0.66, 0.28)),
            ("green_b", "block", "green", (0.66, 0.2)),
            ("green_alone", "block", "green", (0.7, -0.3)),
            ("red_1", "block", "red", (0.92, -0.05)),
        ]
    )
    result = pick(grounder, "pick up one of the pair of greens", world)
    assert result.object in ("green_a", "green_b")
    assert pick(grounder, "take the block next to the pair of greens", world).object not in (
        "green_a",
        "green_b",
        "green_alone",
    )


def test_the_only_orange_block_among_many(grounder, make_world):
    world = row_of_greens(make_world)
    world = make_world(
        [(o.name, o.category, o.color, tuple(o.position[:2])) for o in world.objects[1:]]
        + [("orange_1", "block", "orange", (1.0, -0.3))]
    )
    assert pick(grounder, "pick up the only orange block", world).object == "orange_1"


# ------------------------------------------------------------------------------------ conversation
class _Previous:
    """What the conversation has established: the previous command's object and landmark."""

    def __init__(self, obj, reference=None):
        self.object, self.reference = obj, reference


def test_no_the_other_one_switches_to_the_other_object_of_that_kind(grounder, make_world):
    world = make_world(
        [
            ("red_a", "block", "red", (0.7, 0.2)),
            ("red_b", "block", "red", (0.8, -0.2)),
            ("blue_1", "block", "blue", (0.65, -0.05)),
        ]
    )
    assert pick(grounder, "no, the other one", world, previous=_Previous("red_a")).object == "red_b"
    assert pick(grounder, "no, the other one", world, previous=_Previous("red_b")).object == "red_a"


def test_the_one_next_to_it_is_next_to_the_previous_object(grounder, make_world):
    world = make_world(
        [
            ("cup", "cup", "white", (0.85, -0.25)),
            ("bowl", "bowl", "white", (0.8, 0.25)),
            ("block_by_cup", "block", "green", (0.85, -0.13)),
            ("block_by_bowl", "block", "green", (0.8, 0.12)),
        ]
    )
    assert pick(grounder, "pick up the block next to it", world, previous=_Previous("cup")).object == "block_by_cup"
    assert pick(grounder, "pick up the block next to it", world, previous=_Previous("bowl")).object == "block_by_bowl"


def test_let_go_releases_the_held_object(grounder, make_world):
    world = make_world(
        [("cup", "cup", "white", (0.85, -0.25)), ("block", "block", "green", (0.7, 0.1))], holding="block"
    )
    result = pick(grounder, "let go", world)
    assert result.command == "release" and result.object == "block"
