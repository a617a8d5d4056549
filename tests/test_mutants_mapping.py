"""Exact values of the mapper's tasks and geometry where mutmut found mutants alive (docs/evaluation.md,
Mutation testing): what a pick clears, the fallback of "don't pick up that one", a queued task started at
the grasp just made, grasp heights and yaws, "away from" with the robot elsewhere, the support under an
object whatever the order of the scene's objects."""

import dataclasses

import numpy as np
import pytest
from pydrake.common.eigen_geometry import Quaternion
from pydrake.math import RigidTransform, RollPitchYaw, RotationMatrix

from dgg_drake.fetch import GRIPPER_FINGERTIP_REACH, GRIPPER_PALM_OFFSET
from dgg_drake.mapping import (
    GRASP_CLEARANCE,
    MAX_PLAN_RETRIES,
    MAX_SPOT_RETRIES,
    PALM_CLEARANCE,
    REPULSION_KEEP_OUT,
    Instruction,
    MappingError,
    Task,
    TaskState,
    advance_task,
    apply_instructions,
    free_spot,
    grasp_orientation,
    grasp_position,
    gripper_goal_for,
    lowest_hand_height,
    on_plan_failed,
    relative_spot,
    support_top_under,
    support_under,
)
from dgg_drake.world import WorldObject


def _state_with(world, **fields):
    return dataclasses.replace(TaskState.initial(world), **fields)


# -- picks ---------------------------------------------------------------------------------------------------


def test_a_pick_names_an_object_and_never_a_table_or_a_person(make_world):
    world = make_world([("cup", "cup", "white", (0.7, 0.2))])
    person = WorldObject("person", "person", "white", np.array([0.4, 0.4, 1.7]), RigidTransform([1.6, 0.0, 0.85]))
    world = dataclasses.replace(world, objects=world.objects + (person,))
    with pytest.raises(MappingError, match="^nothing to pick up: the command names no object of the scene$"):
        apply_instructions(TaskState.initial(world), [Instruction("pick")], world)
    for name, category in (("person", "person"), ("table", "table")):
        with pytest.raises(MappingError, match=f"^cannot pick up '{name}': a {category} is not graspable$"):
            apply_instructions(TaskState.initial(world), [Instruction("pick", object=name)], world)


def test_picking_what_is_held_changes_nothing_but_says_so(make_world):
    world = make_world([("cube", "cube", "blue", (0.6, 0.3))], holding="cube")
    place = Task("place", object="cube", support="table", goal=np.array([0.8, 0.2, 0.9]))
    state = _state_with(world, current=place, holding="cube")
    after = apply_instructions(state, [Instruction("pick", object="cube")], world)
    assert after.current == place and after.last_event == "already holding cube"


def test_a_new_pick_drops_the_queued_and_the_suspended_tasks(make_world):
    world = make_world([("cube", "cube", "blue", (0.6, 0.3)), ("can", "can", "white", (0.7, -0.2))])
    queued = Task("place", object="cube", support="table")
    suspended = Task("pick", object="cube", goal=np.array([0.6, 0.3, 0.8]))
    state = _state_with(world, current=Task("stop", goal=np.zeros(3)), queue=(queued,), suspended=suspended)
    after = apply_instructions(state, [Instruction("pick", object="can")], world)
    assert after.current.kind == "pick" and after.current.object == "can"
    assert after.queue == () and after.suspended is None and after.last_event == "picking up can"


def test_dont_pick_up_that_one_falls_back_on_the_object_nearest_to_it_not_to_the_origin(make_world):
    # From red_1 at (0.7, 0): red_far is 0.3 m away, red_near_origin 0.46 m (but nearer the world's origin).
    world = make_world(
        [
            ("red_1", "block", "red", (0.7, 0.0)),
            ("red_near_origin", "block", "red", (0.6, 0.45)),
            ("red_far", "block", "red", (1.0, 0.0)),
        ]
    )
    state = apply_instructions(TaskState.initial(world), [Instruction("pick", object="red_1")], world)
    state = apply_instructions(state, [Instruction("pick", negated=True)], world)
    assert state.current.object == "red_far"


def test_dont_pick_up_the_last_candidate_stops_and_drops_the_queued_place(make_world):
    world = make_world([("cube", "cube", "blue", (0.6, 0.3))])
    pick = Task("pick", object="cube", goal=grasp_position(world.object("cube")))
    state = _state_with(
        world, current=pick, queue=(Task("place", object="cube", support="table"),), candidates=("cube",)
    )
    after = apply_instructions(state, [Instruction("pick", negated=True)], world)
    assert after.current.kind == "stop" and after.queue == () and after.rejected == ("cube",)
    with pytest.raises(MappingError, match="^there is no pick to cancel$"):
        apply_instructions(TaskState.initial(world), [Instruction("pick", negated=True)], world)


# -- queued tasks ----------------------------------------------------------------------------------------------


def test_a_queued_task_that_is_not_a_place_starts_as_it_is(make_world):
    world = make_world([("cube", "cube", "blue", (0.6, 0.3))])
    goal = grasp_position(world.object("cube"))
    move = Task("move", goal=np.array([0.5, 0.1, 1.0]))
    state = _state_with(world, current=Task("pick", object="cube", goal=goal), queue=(move,))
    at_cube = world.with_robot(dataclasses.replace(world.robot, X_WG=RigidTransform(goal)))
    after = advance_task(state, at_cube)
    assert after.holding == "cube" and after.current is move and after.queue == ()


def test_a_queued_place_starts_from_the_grasp_just_made_off_centre(make_world):
    # The hand arrived 1.5 cm off the grasp point (within ARRIVAL_DISTANCE): the cube hangs from where
    # the hand is, not from its grasp point, so the place goal carries the real offset.
    # The book within a top-down hand's reach of the tests' robot (torso_lift 0; at x = 0.8 it is not).
    world = make_world([("cube", "cube", "blue", (0.6, 0.3)), ("book", "book", "brown", (0.7, -0.1))])
    state = apply_instructions(
        TaskState.initial(world), [Instruction("place", object="cube", reference="book", relation="on")], world
    )
    hand = state.current.goal + [0.015, 0.0, 0.0]
    after = advance_task(state, world.with_robot(dataclasses.replace(world.robot, X_WG=RigidTransform(hand))))
    place = after.current
    assert place.kind == "place" and place.support == "book"
    np.testing.assert_allclose(place.goal - place.spot, hand - world.object("cube").position, atol=1e-12)


# -- grasp geometry ----------------------------------------------------------------------------------------------


def test_grasp_heights_of_a_short_block_and_a_tall_can(make_world, table_top):
    world = make_world([("block", "block", "red", (0.6, 0.0)), ("can", "can", "silver", (0.7, 0.2))])
    block, can = world.object("block"), world.object("can")
    # The 5 cm block: the fingertips keep GRASP_CLEARANCE above the table.
    assert grasp_position(block)[2] == pytest.approx(table_top + GRIPPER_FINGERTIP_REACH + GRASP_CLEARANCE)
    # The 12 cm can: the palm keeps PALM_CLEARANCE above its top (held by its upper part).
    assert grasp_position(can)[2] == pytest.approx(can.top_z - GRIPPER_PALM_OFFSET + PALM_CLEARANCE)
    np.testing.assert_allclose(grasp_position(can)[:2], can.position[:2])


@pytest.mark.parametrize(
    "object_yaw_deg, hand_yaw_deg, expected_yaw_deg",
    [(40.0, 100.0, 130.0), (40.0, 200.0, 220.0), (0.0, -80.0, -90.0)],
)
def test_a_grasp_turns_to_the_face_pair_nearest_to_the_hands_yaw(object_yaw_deg, hand_yaw_deg, expected_yaw_deg):
    obj = WorldObject(
        "cube",
        "cube",
        "blue",
        np.array([0.05, 0.05, 0.05]),
        RigidTransform(RollPitchYaw(0.0, 0.0, np.radians(object_yaw_deg)), [0.6, 0.0, 0.745]),
    )

    def top_down(yaw_deg):  # x_G down, y_G (the closing axis) horizontal at `yaw_deg`
        yaw = np.radians(yaw_deg)
        x, y = np.array([0.0, 0.0, -1.0]), np.array([np.cos(yaw), np.sin(yaw), 0.0])
        return np.column_stack([x, y, np.cross(x, y)])

    w, x, y, z = grasp_orientation(obj, top_down(hand_yaw_deg))
    R = RotationMatrix(Quaternion(w, x, y, z)).matrix()
    np.testing.assert_allclose(R, top_down(expected_yaw_deg), atol=1e-12)


# -- relative spots and supports -----------------------------------------------------------------------------------


def test_away_from_points_from_the_robots_base_wherever_it_stands(make_world):
    world = make_world([("red_block", "block", "red", (0.7, 0.0)), ("cube", "cube", "blue", (0.6, 0.3))])
    world = world.with_robot(dataclasses.replace(world.robot, X_WB=RigidTransform([0.1, -0.4, 0.0])))
    red, cube = world.object("red_block"), world.object("cube")
    spot = relative_spot(red, "away_from", 0.25, "robot", world, cube)
    np.testing.assert_allclose(spot[:2], [0.7, 0.0] + 0.25 * np.array([0.6, 0.4]) / np.hypot(0.6, 0.4))


def test_the_support_under_an_object_does_not_depend_on_the_order_of_the_scene(make_world):
    # The plate comes before the book in the scene: skipping it must not end the search.
    world = make_world([("plate", "plate", "blue", (0.7, 0.4)), ("book", "book", "brown", (0.7, 0.0))])
    book = world.object("book")
    cube = WorldObject("cube", "cube", "red", np.array([0.05] * 3), RigidTransform([0.7, 0.0, book.top_z + 0.025]))
    world = dataclasses.replace(world, objects=world.objects + (cube,))
    assert support_under(cube, world).name == "book"


# -- plans that fail ------------------------------------------------------------------------------------------------


def test_a_failed_retreat_or_move_resumes_what_it_interrupted(make_world):
    world = make_world([("cube", "cube", "blue", (0.6, 0.3))])
    pick = Task("pick", object="cube", goal=grasp_position(world.object("cube")))
    for kind in ("retreat", "move"):
        state = _state_with(world, current=Task(kind, goal=np.array([0.5, 0.0, 1.1])), suspended=pick)
        after = on_plan_failed(state, world)
        assert after.current == pick and after.suspended is None
        assert after.last_event == f"could not {kind}; going on"
        np.testing.assert_array_equal(after.parameters.target_position, pick.goal)


def test_a_failed_pick_pauses_ahead_of_the_moving_hand_and_retries_a_bounded_number_of_times(make_world):
    world = make_world([("cube", "cube", "blue", (0.6, 0.3))], gripper_velocity=(0.2, -0.1, 0.0))
    pick = Task("pick", object="cube", goal=grasp_position(world.object("cube")))
    paused = on_plan_failed(_state_with(world, current=pick), world)
    np.testing.assert_allclose(paused.current.goal, world.robot.gripper_position + 0.25 * np.array([0.2, -0.1, 0.0]))
    assert paused.current.kind == "move" and paused.suspended == pick and paused.plan_retries == 1
    assert paused.last_event == "could not plan the pick of cube from here; pausing to try again"
    np.testing.assert_array_equal(paused.parameters.target_position, paused.current.goal)
    exhausted = _state_with(world, current=pick, plan_retries=MAX_PLAN_RETRIES)
    assert on_plan_failed(exhausted, world) is exhausted


def test_a_failed_place_tries_a_spot_that_still_keeps_away_from_what_the_person_refused(make_world):
    world = make_world(
        [("cube", "cube", "blue", (0.6, 0.3)), ("laptop", "laptop", "black", (0.8, -0.3))], holding="cube"
    )
    refused = np.array([0.75, 0.1, 0.72])
    state = _state_with(world, holding="cube", repulsion_sources=refused[None], keep_away=("laptop",))
    cube, table, laptop = world.object("cube"), world.object("table"), world.object("laptop")
    first = free_spot(table, cube, world, state.repulsion_sources, state.keep_away)
    place = Task("place", object="cube", support="table", goal=gripper_goal_for(cube, first, world), spot=first)
    retry = on_plan_failed(dataclasses.replace(state, current=place), world)
    spot = retry.current.spot
    assert retry.failed_spots == (first,) and retry.current.kind == "place"
    assert retry.current.object == "cube" and retry.current.support == "table"
    np.testing.assert_allclose(retry.current.goal, gripper_goal_for(cube, spot, world))
    assert retry.last_event == f"could not reach that spot; placing at {np.round(spot, 3).tolist()}"
    radius = 0.5 * np.hypot(cube.size[0], cube.size[1])
    assert np.linalg.norm((spot - first)[:2]) >= REPULSION_KEEP_OUT + radius
    assert np.linalg.norm((spot - refused)[:2]) >= REPULSION_KEEP_OUT + radius
    gap = np.maximum(np.abs(spot[:2] - laptop.position[:2]) - 0.5 * laptop.size[:2], 0.0)
    assert np.linalg.norm(gap) >= REPULSION_KEEP_OUT
    np.testing.assert_array_equal(retry.parameters.target_position, retry.current.goal)
    full = dataclasses.replace(state, current=place, failed_spots=(first,) * MAX_SPOT_RETRIES)
    assert on_plan_failed(full, world) is full


def test_a_failed_place_with_no_other_free_spot_keeps_the_task_and_says_so(make_world):
    # The book is small: nothing on it keeps REPULSION_KEEP_OUT from its one failed spot.
    world = make_world([("cube", "cube", "blue", (0.6, 0.3)), ("book", "book", "brown", (0.7, -0.1))], holding="cube")
    cube, book = world.object("cube"), world.object("book")
    first = free_spot(book, cube, world, np.zeros((0, 3)))
    place = Task("place", object="cube", support="book", goal=gripper_goal_for(cube, first, world), spot=first)
    state = _state_with(world, holding="cube", current=place)
    after = on_plan_failed(state, world)
    assert after.current == place and after.failed_spots == (first,) and after.last_event == "no reachable free spot"


def test_the_lowest_hand_height_counts_what_the_hand_holds(make_world, table_top):
    empty = make_world([("can", "can", "silver", (0.7, 0.2))])
    p = np.array([0.7, -0.1, 1.0])
    assert lowest_hand_height(p, empty) == pytest.approx(table_top + GRIPPER_FINGERTIP_REACH + GRASP_CLEARANCE)
    holding = make_world([("can", "can", "silver", (0.7, 0.2))], holding="can")
    can_bottom = float(np.min(holding.object("can").corners()[:, 2]))
    hang = holding.robot.gripper_position[2] - can_bottom
    assert hang > GRIPPER_FINGERTIP_REACH
    assert lowest_hand_height(p, holding) == pytest.approx(table_top + hang + GRASP_CLEARANCE)


# -- moves ------------------------------------------------------------------------------------------------------------


def test_dont_move_left_goes_the_other_way_and_a_move_during_a_move_keeps_the_task_it_interrupted(make_world):
    world = make_world([("cube", "cube", "blue", (0.6, 0.3))])
    hand = world.robot.gripper_position
    with pytest.raises(MappingError, match=r"^a move needs a direction \(left, right, up, down, forward, back\)$"):
        apply_instructions(TaskState.initial(world), [Instruction("move")], world)
    pick = Task("pick", object="cube", goal=grasp_position(world.object("cube")))
    moved = apply_instructions(_state_with(world, current=pick), [Instruction("move", direction="left")], world)
    np.testing.assert_allclose(moved.current.goal, hand + [0.0, 0.1, 0.0])
    assert moved.suspended == pick and moved.last_event == "moving left 0.10 m"
    back = apply_instructions(moved, [Instruction("move", direction="left", negated=True, distance_m=0.05)], world)
    np.testing.assert_allclose(back.current.goal, hand + [0.0, -0.05, 0.0])  # "don't move left": right
    assert back.suspended == pick and back.last_event == "moving left 0.05 m"


# -- "don't put it there": each case of what "there" is ------------------------------------------------------------


def _placing_world(make_world):
    return make_world(
        [("cube", "cube", "blue", (0.6, 0.3)), ("laptop", "laptop", "black", (0.8, -0.3))], holding="cube"
    )


def _place_at(world, spot):
    cube = world.object("cube")
    return Task("place", object="cube", support="table", goal=gripper_goal_for(cube, spot, world), spot=spot)


def test_dont_put_it_on_a_named_object_repels_from_that_object_only(make_world):
    world = _placing_world(make_world)
    state = _state_with(world, holding="cube", current=_place_at(world, np.array([0.7, 0.25, 0.751])))
    after = apply_instructions(state, [Instruction("place", negated=True, reference="laptop", relation="on")], world)
    np.testing.assert_array_equal(after.repulsion_sources, world.object("laptop").position[None])
    assert after.keep_away == ("laptop",) and after.current.kind == "place" and after.suspended is None
    assert after.last_event == f"not there: placing at {np.round(after.current.spot, 3).tolist()}"


def test_dont_put_it_there_repels_from_the_spot_being_placed_at_and_what_lies_at_it(make_world):
    world = _placing_world(make_world)
    spot = np.array([0.8, -0.12, 0.751])  # 6.5 cm from the laptop's edge: "there" is the laptop too
    state = _state_with(world, holding="cube", current=_place_at(world, spot))
    after = apply_instructions(state, [Instruction("place", negated=True, reference="table", relation="there")], world)
    np.testing.assert_array_equal(after.repulsion_sources, spot[None])
    assert after.keep_away == ("laptop",)
    far = _state_with(world, holding="cube", current=_place_at(world, np.array([0.7, 0.3, 0.751])))
    after = apply_instructions(far, [Instruction("place", negated=True, relation="there")], world)
    assert after.keep_away == ()  # nothing but the cube and the table within THERE_RADIUS


def test_dont_put_it_there_after_a_stop_repels_from_the_suspended_place_and_resumes_it_elsewhere(make_world):
    world = _placing_world(make_world)
    spot = np.array([0.8, -0.12, 0.751])
    state = _state_with(
        world, holding="cube", current=Task("stop", goal=world.robot.gripper_position), suspended=_place_at(world, spot)
    )
    after = apply_instructions(state, [Instruction("place", negated=True)], world)
    np.testing.assert_array_equal(after.repulsion_sources, spot[None])
    assert after.keep_away == ("laptop",) and after.suspended is None
    assert after.current.kind == "place" and after.current.object == "cube" and after.current.support == "table"
    assert np.linalg.norm((after.current.spot - spot)[:2]) >= REPULSION_KEEP_OUT


def test_dont_put_it_there_with_nothing_being_placed_repels_from_under_the_hand(make_world):
    world = _placing_world(make_world)
    after = apply_instructions(_state_with(world, holding="cube"), [Instruction("place", negated=True)], world)
    hand = world.robot.gripper_position
    # Under the hand, on the top face below it.
    np.testing.assert_array_equal(after.repulsion_sources, [[hand[0], hand[1], support_top_under(hand, world)]])
    assert after.current.kind == "place" and after.current.object == "cube" and after.current.support == "table"
    assert np.linalg.norm((after.current.spot - hand)[:2]) >= REPULSION_KEEP_OUT
    # Holding nothing and nothing queued: only keep away from there.
    empty = make_world([("cube", "cube", "blue", (0.6, 0.3))])
    kept = apply_instructions(TaskState.initial(empty), [Instruction("place", negated=True)], empty)
    assert kept.current is None and kept.last_event == "will keep away from there"
    assert kept.repulsion_sources.shape == (1, 3)


def test_dont_put_it_there_before_the_pick_is_done_waits_for_the_queued_place(make_world):
    world = make_world([("cube", "cube", "blue", (0.6, 0.3))])
    pick = Task("pick", object="cube", goal=grasp_position(world.object("cube")))
    queued = Task("place", object="cube", support="table")
    state = _state_with(world, current=pick, queue=(queued,))
    after = apply_instructions(state, [Instruction("place", negated=True)], world)
    assert after.current == pick and after.queue == (queued,) and after.last_event == "will not put it there"
    assert after.repulsion_sources.shape == (1, 3)


# -- arriving ------------------------------------------------------------------------------------------------------


def test_arrivals_grasp_release_and_retreat_with_their_events(make_world):
    world = make_world([("cube", "cube", "blue", (0.6, 0.3))])
    goal = grasp_position(world.object("cube"))
    at = world.with_robot(dataclasses.replace(world.robot, X_WG=RigidTransform(goal)))
    grasped = advance_task(_state_with(world, current=Task("pick", object="cube", goal=goal), done=4), at)
    assert grasped.holding == "cube" and grasped.last_event == "grasped cube" and grasped.done == 5
    assert grasped.current.kind == "retreat"
    np.testing.assert_allclose(grasped.current.goal, goal + [0.0, 0.0, 0.08])
    # The retreat's arrival keeps the count and the event.
    up = at.with_robot(dataclasses.replace(at.robot, X_WG=RigidTransform(grasped.current.goal), holding="cube"))
    risen = advance_task(grasped, up)
    assert risen.current is None and risen.done == 5 and risen.last_event == "grasped cube"
    # A place waits for the grasp; its arrival releases and forgets the failed spots.
    place = Task("place", object="cube", support="table", goal=goal, spot=goal)
    waiting = _state_with(world, current=place, failed_spots=(goal,))
    assert advance_task(waiting, at) is waiting  # the cube is not in the hand yet
    held = at.with_robot(dataclasses.replace(at.robot, holding="cube"))
    released = advance_task(dataclasses.replace(waiting, holding="cube"), held)
    assert released.holding is None and released.failed_spots == () and released.current.kind == "retreat"
    assert released.last_event == "released cube on table"
    # A stop stays until the next command, and no task is no change.
    stop = _state_with(world, current=Task("stop", goal=goal))
    assert advance_task(stop, at) is stop
    idle = TaskState.initial(world)
    assert advance_task(idle, at) is idle
