"""Stacks of blocks: which objects form a tower, selectors by height in a stack ("the top block of the
tall stack", "the second from the bottom"), and picture-plane words only when nothing is stacked.

The scene has three towers (two, three and two high), loose blocks and a block on a box, laid out so
that a wrong reading gives another block: the back region, the highest block of the whole table,
a block of another tower.
"""

from __future__ import annotations

import numpy as np
import pytest

from dgg_drake.grounding.dgg import Grounder
from dgg_drake.grounding.groundings import ObjectGrounding, Select
from dgg_drake.grounding.group_phrases import _off_a_stack
from dgg_drake.grounding.scene import Scene
from dgg_drake.grounding.scene_geometry import relation_scores, select_satisfaction, stack_of, stack_selection
from dgg_drake.grounding.setup_sentences import fill_from_context
from dgg_drake.grounding.stacks import stacks
from dgg_drake.world import RobotState, World, WorldObject, pose_from_xyz_rpy_deg

TABLE_TOP_M = 0.72
BLOCK_M = 0.05


def _world(objects) -> World:
    """A table with `objects`: (name, category, colour, (x, y), level), level 0 on the table top,
    level k on the k-th block of a tower, "box" on the box."""
    out = [WorldObject("table", "table", "white", np.array([0.8, 1.2, 0.72]), pose_from_xyz_rpy_deg([0.95, 0, 0.36]))]
    box_top = TABLE_TOP_M + 0.1
    for name, category, colour, xy, level in objects:
        size = np.array([0.12, 0.12, 0.1]) if category == "box" else np.full(3, BLOCK_M)
        bottom = box_top if level == "box" else TABLE_TOP_M + level * BLOCK_M
        out.append(
            WorldObject(name, category, colour, size, pose_from_xyz_rpy_deg([xy[0], xy[1], bottom + size[2] / 2]))
        )
    robot = RobotState(
        q=np.zeros(7),
        v=np.zeros(7),
        X_WG=pose_from_xyz_rpy_deg([0.5, 0.0, 1.0]),
        V_WG=np.zeros(6),
        X_WB=pose_from_xyz_rpy_deg([0, 0, 0]),
        holding=None,
    )
    return World(objects=tuple(out), robot=robot, X_WS=pose_from_xyz_rpy_deg([1.6, 0, 1.6], [0, 0, 180]))


TOWERS = [
    ("short_a_bottom", "block", "green", (0.68, 0.26), 0),
    ("short_a_top", "block", "red", (0.68, 0.26), 1),
    ("tall_bottom", "block", "red", (0.72, -0.04), 0),
    ("tall_middle", "block", "green", (0.72, -0.04), 1),
    ("tall_top", "block", "blue", (0.72, -0.04), 2),
    ("short_b_bottom", "block", "blue", (0.92, -0.3), 0),
    ("short_b_top", "block", "red", (0.92, -0.3), 1),
    ("loose_green", "block", "green", (0.95, 0.2), 0),
    ("loose_red", "block", "red", (1.0, 0.02), 0),
    ("box", "box", "brown", (0.6, 0.1), 0),
    ("on_box", "block", "blue", (0.6, 0.1), "box"),
]
"""Three towers (two, three and two high), loose blocks and a block on a box (dev2's fresh_stacks)."""


@pytest.fixture(scope="module")
def towers():
    # Speaker at x = 1.6 facing the robot: the speaker's left is -y.
    return _world(TOWERS)


@pytest.fixture(scope="module")
def flat_table():
    # Nothing stacked: "top" is the far side from the speaker (the robot's side, small x).
    return _world(
        [
            ("green_back", "block", "green", (0.65, 0.1), 0),
            ("green_front", "block", "green", (1.1, -0.1), 0),
            ("red_mid", "block", "red", (0.9, 0.0), 0),
        ]
    )


def _names(scene, groups):
    return sorted(tuple(scene.names[i] for i in g) for g in groups)


def test_stacks_are_blocks_resting_on_blocks_not_a_block_on_a_box(towers):
    scene = Scene.from_world(towers)
    assert _names(scene, stacks(scene)) == [
        ("short_a_bottom", "short_a_top"),
        ("short_b_bottom", "short_b_top"),
        ("tall_bottom", "tall_middle", "tall_top"),
    ]
    mates = stack_of(scene)
    assert mates[scene.index("tall_top"), scene.index("tall_bottom")]
    assert not mates[scene.index("on_box"), scene.index("box")]


def test_a_stack_is_told_apart_by_its_height_and_where_it_stands(towers):
    scene = Scene.from_world(towers)
    groups = stacks(scene)
    tall = [k for k, g in enumerate(groups) if len(g) == 3][0]
    selects = [Select("tallest", 1), Select("shortest", 1), Select("nearest", 1, anchor="speaker")]
    satisfied, _ = stack_selection(scene, selects, groups, tall)
    assert satisfied.tolist() == [1.0, 0.0, 0.0]  # the short ones tie for shortest
    near = [k for k, g in enumerate(groups) if scene.names[g[0]] == "short_b_bottom"][0]
    satisfied, _ = stack_selection(scene, selects, groups, near)
    assert satisfied.tolist() == [0.0, 0.0, 1.0]


def test_height_selectors_count_within_a_stack_and_tie_on_the_table(towers, flat_table):
    scene = Scene.from_world(towers)
    mates = scene.comparison_sets(False, False) & stack_of(scene)
    top, _ = select_satisfaction(scene, Select("highest", 1), mates)
    second_from_bottom, _ = select_satisfaction(scene, Select("lowest", 2), mates)
    assert top[scene.index("tall_top")] and top[scene.index("short_a_top")]
    assert not top[scene.index("tall_middle")]
    assert second_from_bottom[scene.index("tall_middle")] and not second_from_bottom[scene.index("tall_top")]
    flat = Scene.from_world(flat_table)
    blocks = flat.comparison_sets(False, True)
    anywhere, _ = select_satisfaction(flat, Select("highest", 1), blocks)
    assert not anywhere[[flat.index(n) for n in ("green_back", "green_front", "red_mid")]].any()  # level: no top one


def test_a_count_from_an_end_of_a_stack_is_one_selector(towers):
    grounder = Grounder.load()
    tree = grounder.parse("pick up the second block from the bottom of the tallest stack").root.bracketed()
    assert "(SEL second from the bottom)" in tree, tree  # before: a PP "from (NP the bottom)"
    tree = grounder.parse("grab the green one at the very bottom of the stack on your left").root.bracketed()
    assert "(SEL at the very bottom)" in tree, tree
    assert "(SEL on top)" in grounder.parse("pick up the red block on top").root.bracketed()
    # Without a stack after it, "at the top" stays a place on the table, and "on top of" a relation.
    assert "(PP at (NP the (NOUN top)))" in grounder.parse("the block at the top").root.bracketed()
    assert "(PP on top of" in grounder.parse("put it on top of the green block").root.bracketed()


@pytest.fixture(scope="module")
def grounder():
    return Grounder.load()


def test_a_height_selector_counts_in_the_stack_its_noun_phrase_names(grounder, towers):
    # Before: "top" counted over the whole table (no stacks, no heights) and picked the top of the
    # short tower nearest the speaker; "bottom" was the near side of the table (the block on the box).
    assert grounder.ground("pick up the top block of the tall stack", towers).object == "tall_top"
    assert grounder.ground("pick up the bottom block of the tallest tower", towers).object == "tall_bottom"


def test_a_count_from_the_bottom_of_a_stack(grounder, towers):
    # Before: "from the bottom" was a place on the table's near side, and the count had no stack.
    result = grounder.ground("pick up the second block from the bottom of the tallest stack", towers)
    assert (result.object, result.understood) == ("tall_middle", True), result.phrases
    result = grounder.ground("pick up the third block from the bottom in the tallest stack", towers)
    assert (result.object, result.understood) == ("tall_top", True), result.phrases
    # Before: the block on the box, acted on at p = 0.78.
    assert grounder.ground("take the second one from the top of the tall stack", towers).object == "tall_middle"


def test_the_end_of_a_stack_on_a_side(grounder, towers):
    # The robot's left is +y: the short tower at y = 0.26. Before: the middle of the tall one.
    result = grounder.ground("pick up the green block at the very bottom of the stack on your left", towers)
    assert (result.object, result.understood) == ("short_a_bottom", True), result.phrases


def test_wait_no_starts_a_correction_not_a_stop(grounder, towers):
    first = grounder.ground("grab the green block by itself", towers)
    # Before: "wait" was a clause of its own, a stop, and the correction was lost.
    result = grounder.ground(
        "wait, no, the green one at the very bottom of the stack on your left", towers, previous=first
    )
    assert (result.command, result.object) == ("pick_up", "short_a_bottom"), result.parse
    assert grounder.ground("wait, stop", towers).command == "stop"  # a stop said after "wait" is one


def test_a_block_of_a_tower_is_not_by_itself(grounder, towers):
    # Before: the top of the short tower by the speaker stands furthest from the other reds, and was
    # "the red one sitting by itself" (p = 0.92), though it sits on a blue block.
    assert grounder.ground("the red one thats sitting by itself", towers).object == "loose_red"
    assert grounder.ground("pick up the green block by itself", towers).object == "loose_green"


def test_a_selector_within_a_named_group_names_one_object(grounder, towers):
    # "the top block of the tall stack" is one block, not "one of" the stack: its confidence is
    # that of the object chosen, so the selector's choice counts. Before: read as "one of the
    # stack" (a membership PP), its confidence the product of its description's weakest words,
    # and refused at p = 0.47 though right.
    result = grounder.ground("take the top block of the tall stack", towers)
    assert result.object == "tall_top"
    assert not result.clauses[0].indefinite, result.phrases
    assert result.understood and not result.ambiguous, (result.probability, result.reason)
    # "one of the red blocks" still lets the robot choose, and so does a stack without a selector.
    assert grounder.ground("pick up one of the red blocks", towers).clauses[0].indefinite
    assert grounder.ground("pick up one of the blocks of the tall stack", towers).clauses[0].indefinite


def test_only_the_next_block_of_a_tower_touches_or_is_right_under(towers):
    scene = Scene.from_world(towers)
    top, middle, bottom = (scene.index(n) for n in ("tall_top", "tall_middle", "tall_bottom"))
    touching = relation_scores(scene, "touching", ObjectGrounding("tall_bottom"))
    assert touching[middle] > 0.9 and touching[top] < 0.1  # before: one footprint, both 1.0
    under = relation_scores(scene, "under", ObjectGrounding("tall_top"))
    assert under[middle] > 0.5 > under[bottom]  # before: the bottom one 0.95, the middle one 0.62


def test_the_block_on_or_under_another_in_a_tower(grounder, towers):
    # Before: the middle and the top block both "touched" the bottom one, so the reading was a
    # guess between them (ambiguous); and "the one under" the top block was the bottom one.
    result = grounder.ground("can you get me the block that's sitting on the red one in the tall stack?", towers)
    assert (result.object, result.ambiguous) == ("tall_middle", False), (result.alternatives, result.phrases)
    first = grounder.ground("pick up the top block of the tall stack", towers)
    result = grounder.ground("no, the one under it", towers, previous=first)
    assert (result.object, result.ambiguous) == ("tall_middle", False), (result.alternatives, result.phrases)


def test_off_a_stack_is_from_it_and_off_its_top_is_on_top_of_it():
    assert (
        _off_a_stack("take the red block off the short stack".split())
        == "take the red block from the short stack".split()
    )
    assert _off_a_stack("take the block off the top of it".split()) == "take the block on top of it".split()
    assert _off_a_stack("take the blue block off the box".split()) == "take the blue block off the box".split()
    assert _off_a_stack("take it off the top of the stack".split())[:4] == "take it off the".split()


def test_a_tower_said_in_a_set_up_is_the_one_after_it(grounder, towers):
    # Before: "the short one" was no tower (the set-up's noun was not carried) and "off the top"
    # was the table's back region: the bottom block, refused.
    result = grounder.ground(
        "There are three little towers here. The short one on my right, take the block off the top of it.", towers
    )
    assert "short tower" in result.normalized_text, result.normalized_text
    # A "one" that is the object picked is a block of a tower, not a tower.
    said = "grab the red one on top".split()
    assert fill_from_context(said, ["there are two little towers".split()]) == said
    assert (result.object, result.understood) == ("short_a_top", True), (result.probability, result.phrases)
    # Before: "off" as membership of the stack was weak (p = 0.1), and the right block was refused.
    result = grounder.ground("take the red block off the short stack on your left", towers)
    assert (result.object, result.understood) == ("short_a_top", True), (result.probability, result.phrases)


def test_the_other_one_after_not_the_one_on_the_box_is_other_than_that_one(grounder):
    # The towers with one more blue block, by the speaker's left corner of the table.
    world = _world([*TOWERS, ("blue_by_corner", "block", "blue", (0.6, -0.36), 0)])
    # Before: "the other" looked for another object than a previous line's (there is none) and
    # the object phrase fell to p = 0.4: not understood, though the corner block was chosen.
    result = grounder.ground("not the blue one on the box, the other blue one by the corner", world)
    assert (result.object, result.understood) == ("blue_by_corner", True), (result.normalized_text, result.phrases)
    # With no description of its own, "not that one, the other one" keeps its "other".
    assert "other" in grounder.ground("not that one, the other one", world).normalized_text
