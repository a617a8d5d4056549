"""Exact outcomes of dgg_drake.mapping.task where mutmut found mutants alive (docs/evaluation.md,
Mutation testing): a relative place whose landmark rests on a container's rim is no place in the
container, a later place still keeps away from refused spots and kept-away objects, and a command
that changes nothing leaves the state (and a pick's retry count) as it was."""

import dataclasses

import numpy as np
from pydrake.math import RigidTransform

from dgg_drake.mapping import (
    REPULSION_KEEP_OUT,
    Instruction,
    Task,
    TaskState,
    apply_instructions,
    free_spot,
    grasp_position,
)
from dgg_drake.metrics import point_to_box_distance
from dgg_drake.world import RobotState, World, WorldObject


def _obj(name, category, size, xyz, shape="box"):
    return WorldObject(name, category, "red", np.array(size, dtype=float), RigidTransform(xyz), shape=shape)


def test_a_place_beside_an_object_on_a_containers_rim_is_not_a_place_in_the_container():
    # The block rests on the bowl's wall (its bottom at the rim, 0.80 m), so the bowl is what it stands
    # on; the book (27 cm across) would not fit in the 22 cm bowl, but it goes beside the block.
    bowl = _obj("bowl", "bowl", (0.24, 0.24, 0.08), (0.72, 0.2, 0.76), shape="container")
    block = _obj("block", "block", (0.05, 0.05, 0.05), (0.72, 0.31, 0.825))
    book = _obj("book", "book", (0.22, 0.16, 0.03), (0.5, -0.3, 0.735))
    table = _obj("table", "table", (0.8, 1.2, 0.72), (0.95, 0.0, 0.36))
    robot = RobotState(q=np.zeros(7), v=np.zeros(7), X_WG=RigidTransform([0.5, 0.0, 1.0]), torso_lift=0.2)
    world = World(objects=(table, bowl, block, book), robot=robot)
    ins = Instruction("place", object="book", reference="block", relation="left_of")
    state = apply_instructions(TaskState.initial(world), [ins], world)
    assert state.last_event == "picking up book to place it"
    assert state.current.kind == "pick" and state.current.object == "book"
    assert [(t.kind, t.object, t.support) for t in state.queue] == [("place", "book", "bowl")]


def test_a_new_place_keeps_away_from_the_refused_spots_and_the_kept_away_objects(make_world):
    world = make_world(
        [("cube", "cube", "blue", (0.6, 0.3)), ("laptop", "laptop", "black", (0.75, -0.2))], holding="cube"
    )
    table, cube, laptop = world.object("table"), world.object("cube"), world.object("laptop")
    none = np.zeros((0, 3))
    put = [Instruction("place", object="cube", reference="table", relation="on")]
    first = apply_instructions(TaskState.initial(world), put, world).current.spot
    np.testing.assert_array_equal(first, free_spot(table, cube, world, none))
    # A spot refused before ("don't put it there"): the new place keeps 15 cm + the cube's radius from it.
    refused = np.array([first])
    state = dataclasses.replace(TaskState.initial(world), repulsion_sources=refused)
    spot = apply_instructions(state, put, world).current.spot
    np.testing.assert_array_equal(spot, free_spot(table, cube, world, refused))
    assert np.linalg.norm(spot[:2] - first[:2]) >= REPULSION_KEEP_OUT + 0.5 * np.hypot(0.05, 0.05)
    # The laptop kept away from ("... not near the laptop"): 15 cm from its box (9 cm otherwise).
    state = dataclasses.replace(TaskState.initial(world), keep_away=("laptop",))
    spot = apply_instructions(state, put, world).current.spot
    np.testing.assert_array_equal(spot, free_spot(table, cube, world, none, ("laptop",)))
    assert point_to_box_distance([spot[0], spot[1], laptop.position[2]], laptop) >= REPULSION_KEEP_OUT
    assert point_to_box_distance([first[0], first[1], laptop.position[2]], laptop) < REPULSION_KEEP_OUT


def test_dont_stop_with_nothing_suspended_changes_nothing_not_even_a_picks_retries(make_world):
    world = make_world([("cube", "cube", "blue", (0.6, 0.3))])
    pick = Task("pick", object="cube", goal=grasp_position(world.object("cube")))
    state = dataclasses.replace(TaskState.initial(world), current=pick, plan_retries=1)
    after = apply_instructions(state, [Instruction("stop", negated=True)], world)
    assert after is state and after.plan_retries == 1
