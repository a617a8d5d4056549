"""Exact task states of the mapper (dgg_drake.mapping.task) where mutmut found mutants alive
(docs/evaluation.md, Mutation testing): "onto" a support or a container, "don't put it there" twice, on a
support other than the table and with an object kept away, a guiding move's arrival, two queued tasks, a
grasp that fails with nothing under way and the last one that fails, places in and out of containers,
a pick that cannot be planned."""

import dataclasses

import numpy as np
import pytest
from pydrake.math import RigidTransform

from dgg_drake.mapping import (
    MAX_GRASP_RETRIES,
    REPULSION_KEEP_OUT,
    Instruction,
    MappingError,
    Task,
    TaskState,
    advance_task,
    apply_instructions,
    free_spot,
    grasp_position,
    gripper_goal_for,
    on_grasp_failed,
    on_plan_failed,
    repulsion_points,
)
from dgg_drake.mapping.goals import _xy_distance_to_box, container_spot
from dgg_drake.world import WorldObject


def _state_with(world, **fields):
    return dataclasses.replace(TaskState.initial(world), **fields)


def _with_objects(world, *objects):
    return dataclasses.replace(world, objects=world.objects + objects)


def _at(world, p):
    return world.with_robot(dataclasses.replace(world.robot, X_WG=RigidTransform(p)))


# -- "onto" ------------------------------------------------------------------------------------------------------


def test_onto_names_the_support_itself_not_what_it_stands_on(make_world):
    world = make_world([("cube", "cube", "blue", (0.6, 0.3)), ("book", "book", "brown", (0.75, -0.1))])
    state = apply_instructions(
        TaskState.initial(world), [Instruction("place", object="cube", reference="book", relation="onto")], world
    )
    assert state.current.kind == "pick" and [(t.kind, t.support) for t in state.queue] == [("place", "book")]


def test_onto_an_open_container_puts_it_on_the_containers_floor(make_world):
    world = make_world([("cube", "cube", "blue", (0.6, 0.3))], holding="cube")
    bowl = WorldObject(
        "bowl", "bowl", "blue", np.array([0.24, 0.24, 0.08]), RigidTransform([0.72, -0.1, 0.76]), shape="container"
    )
    world = _with_objects(world, bowl)
    state = apply_instructions(
        _state_with(world, holding="cube"), [Instruction("place", reference="bowl", relation="onto")], world
    )
    spot = container_spot(bowl, world.object("cube"), world)
    assert state.current.kind == "place" and state.current.support == "bowl"
    np.testing.assert_array_equal(state.current.spot, spot)
    assert state.last_event == "placing cube in bowl"


# -- "don't put it there" ----------------------------------------------------------------------------------------


def _placing(world, support, spot):
    cube = world.object("cube")
    return Task("place", object="cube", support=support, goal=gripper_goal_for(cube, spot, world), spot=spot)


def test_dont_put_it_there_twice_keeps_away_from_both_spots(make_world):
    world = make_world([("cube", "cube", "blue", (0.6, 0.3))], holding="cube")
    first = free_spot(world.object("table"), world.object("cube"), world, np.zeros((0, 3)))
    state = _state_with(world, holding="cube", current=_placing(world, "table", first))
    once = apply_instructions(state, [Instruction("place", negated=True)], world)
    second = once.current.spot
    twice = apply_instructions(once, [Instruction("place", negated=True)], world)
    np.testing.assert_array_equal(twice.repulsion_sources, [first, second])
    radius = 0.5 * np.hypot(0.05, 0.05)
    for rejected in (first, second):
        assert np.linalg.norm((twice.current.spot - rejected)[:2]) >= REPULSION_KEEP_OUT + radius
    # H repels from both rejected spots.
    np.testing.assert_array_equal(twice.parameters.repulsion_sources, [first, second])


def test_dont_put_it_there_on_a_tray_chooses_another_spot_on_the_tray(make_world):
    # A 40 x 60 cm tray on the table: "there" is the spot on the tray, not the table it stands on.
    world = make_world([("cube", "cube", "blue", (0.6, 0.3))], holding="cube")
    tray = WorldObject("tray", "tray", "grey", np.array([0.4, 0.6, 0.02]), RigidTransform([0.7, 0.0, 0.73]))
    world = _with_objects(world, tray)
    first = free_spot(tray, world.object("cube"), world, np.zeros((0, 3)))
    state = _state_with(world, holding="cube", current=_placing(world, "tray", first))
    after = apply_instructions(state, [Instruction("place", negated=True)], world)
    assert after.current.kind == "place" and after.current.object == "cube" and after.current.support == "tray"
    assert after.keep_away == ()  # the table under the tray is not what "there" meant
    np.testing.assert_array_equal(after.repulsion_sources, [first])
    spot = after.current.spot
    assert _xy_distance_to_box(spot, tray) == 0.0 and spot[2] == first[2]  # on the tray, released as high
    assert np.linalg.norm((spot - first)[:2]) >= REPULSION_KEEP_OUT + 0.5 * np.hypot(0.05, 0.05)
    assert after.last_event == f"not there: placing at {np.round(spot, 3).tolist()}"


def test_dont_put_it_there_with_nothing_being_placed_still_keeps_away_from_what_was_refused(make_world):
    # The laptop was refused earlier ("don't go near the laptop"): the new spot keeps away from it too.
    world = make_world(
        [("cube", "cube", "blue", (0.6, 0.3)), ("laptop", "laptop", "black", (0.75, -0.2))], holding="cube"
    )
    laptop = world.object("laptop")
    after = apply_instructions(
        _state_with(world, holding="cube", keep_away=("laptop",)), [Instruction("place", negated=True)], world
    )
    assert after.current.kind == "place" and after.current.support == "table" and after.keep_away == ("laptop",)
    assert _xy_distance_to_box(after.current.spot, laptop) >= REPULSION_KEEP_OUT


# -- arriving ------------------------------------------------------------------------------------------------------


def test_a_guiding_move_arrives_and_goes_back_to_the_task_it_interrupted_without_counting(make_world):
    world = make_world([("cube", "cube", "blue", (0.6, 0.3))])
    pick = Task("pick", object="cube", goal=grasp_position(world.object("cube")))
    goal = np.array([0.5, 0.1, 1.0])
    guided = _state_with(world, current=Task("move", goal=goal), suspended=pick, done=3, last_event="moving left")
    after = advance_task(guided, _at(world, goal))
    assert after.current == pick and after.suspended is None and after.done == 3 and after.last_event == "moved"
    np.testing.assert_array_equal(after.parameters.target_position, pick.goal)
    plain = advance_task(dataclasses.replace(guided, suspended=None), _at(world, goal))
    assert plain.current is None and plain.done == 4 and plain.last_event == "moved" and plain.parameters is None


def test_two_queued_tasks_start_one_after_the_other(make_world):
    world = make_world([("cube", "cube", "blue", (0.6, 0.3))])
    goal = grasp_position(world.object("cube"))
    first, second = Task("move", goal=np.array([0.5, 0.1, 1.0])), Task("move", goal=np.array([0.5, -0.1, 1.0]))
    state = _state_with(world, current=Task("pick", object="cube", goal=goal), queue=(first, second))
    after = advance_task(state, _at(world, goal))
    assert after.holding == "cube" and after.current is first and after.queue == (second,) and after.done == 1


# -- a grasp that closes on nothing --------------------------------------------------------------------------------


def test_a_grasp_that_fails_after_the_rise_lifts_and_picks_again_keeping_the_speed_zone(make_world):
    world = make_world([("cube", "cube", "blue", (0.6, 0.3)), ("laptop", "laptop", "black", (0.8, -0.3))])
    pick = Task("pick", object="cube", goal=grasp_position(world.object("cube")))
    # Nothing current (the rise after the grasp is done), a stop's task still suspended, "slowly near the laptop".
    state = _state_with(world, holding="cube", done=1, suspended=pick, speed_zone="laptop")
    failed = on_grasp_failed(state, world, "cube", "it slipped")
    assert failed.current.kind == "retreat" and failed.current.object == "cube" and failed.suspended is None
    assert [(t.kind, t.object) for t in failed.queue] == [("pick", "cube")]  # no place was under way
    assert failed.holding is None and failed.done == 0 and failed.grasp_retries == 1
    assert failed.parameters.speed_zone_radius > 0  # the zone is still in force while rising
    np.testing.assert_array_equal(failed.parameters.speed_zone_center, world.object("laptop").position)


def test_the_last_failed_grasp_holds_still_and_forgets_every_task(make_world):
    world = make_world([("cube", "cube", "blue", (0.6, 0.3))])
    pick = Task("pick", object="cube", goal=grasp_position(world.object("cube")))
    state = _state_with(
        world,
        holding="cube",
        current=Task("retreat", goal=np.array([0.6, 0.3, 0.9])),
        queue=(Task("place", object="cube", support="table"),),
        suspended=pick,
        grasp_retries=MAX_GRASP_RETRIES,
        done=1,
    )
    after = on_grasp_failed(state, world, "cube", "it slipped")
    assert after.current is None and after.queue == () and after.suspended is None and after.parameters is None
    assert after.holding is None and after.done == 0
    assert after.last_event == f"could not grasp cube (it slipped) in {MAX_GRASP_RETRIES + 1} tries; holding still"


# -- containers, a stop's suspended place, a pick that cannot be planned ------------------------------------------


def _bowl_world(make_world, holding="cube"):
    world = make_world(
        [("cube", "cube", "blue", (0.6, 0.3)), ("book", "book", "brown", (0.75, -0.25))], holding=holding
    )
    bowl = WorldObject(
        "bowl", "bowl", "blue", np.array([0.24, 0.24, 0.08]), RigidTransform([0.72, 0.05, 0.76]), shape="container"
    )
    return _with_objects(world, bowl)


def test_there_on_a_container_is_in_it_and_into_what_is_no_container_is_refused(make_world):
    world = _bowl_world(make_world)
    held = _state_with(world, holding="cube")
    there = apply_instructions(held, [Instruction("place", reference="bowl", relation="there")], world)
    np.testing.assert_array_equal(there.current.spot, container_spot(world.object("bowl"), world.object("cube"), world))
    with pytest.raises(MappingError, match="^cannot put something in 'book': it is not an open container"):
        apply_instructions(held, [Instruction("place", reference="book", relation="into")], world)


def test_dont_put_it_there_in_a_container_places_it_on_what_the_container_stands_on(make_world):
    world = _bowl_world(make_world)
    spot = container_spot(world.object("bowl"), world.object("cube"), world)
    state = _state_with(world, holding="cube", current=_placing(world, "bowl", spot))
    after = apply_instructions(state, [Instruction("place", negated=True)], world)
    assert after.current.kind == "place" and after.current.support == "table"
    assert np.linalg.norm((after.current.spot - spot)[:2]) >= REPULSION_KEEP_OUT


def test_a_place_in_a_container_whose_plan_fails_has_no_other_spot_to_try(make_world):
    world = _bowl_world(make_world)
    spot = container_spot(world.object("bowl"), world.object("cube"), world)
    place = _placing(world, "bowl", spot)
    state = _state_with(world, holding="cube", current=place)
    after = on_plan_failed(state, world)
    assert after.current == place and after.failed_spots == () and after.holding == "cube"
    assert after.last_event == "could not plan putting cube in bowl"


def test_dont_put_it_there_after_a_stop_keeps_the_suspended_places_support(make_world):
    world = make_world([("cube", "cube", "blue", (0.6, 0.3))], holding="cube")
    tray = WorldObject("tray", "tray", "grey", np.array([0.4, 0.6, 0.02]), RigidTransform([0.7, 0.0, 0.73]))
    world = _with_objects(world, tray)
    first = free_spot(tray, world.object("cube"), world, np.zeros((0, 3)))
    stop = Task("stop", goal=world.robot.gripper_position)
    state = _state_with(world, holding="cube", current=stop, suspended=_placing(world, "tray", first))
    after = apply_instructions(state, [Instruction("place", negated=True)], world)
    assert after.current.kind == "place" and after.current.support == "tray" and after.suspended is None


def test_a_pick_that_cannot_be_planned_pauses_still_keeping_away_from_what_was_refused(make_world):
    world = make_world([("cube", "cube", "blue", (0.6, 0.3)), ("laptop", "laptop", "black", (0.8, -0.3))])
    pick = Task("pick", object="cube", goal=grasp_position(world.object("cube")))
    paused = on_plan_failed(_state_with(world, current=pick, keep_away=("laptop",)), world)
    assert paused.current.kind == "move" and paused.suspended == pick
    np.testing.assert_array_equal(paused.parameters.repulsion_sources, repulsion_points(world.object("laptop")))


# -- attributes and the task state's bookkeeping ------------------------------------------------------------------


def test_attributes_change_the_manner_of_the_task_and_say_so(make_world):
    world = make_world(
        [
            ("cube", "cube", "blue", (0.6, 0.3)),
            ("laptop", "laptop", "black", (0.8, -0.3)),
            ("cup", "cup", "white", (0.7, 0.0)),
        ]
    )
    pick = Task("pick", object="cube", goal=grasp_position(world.object("cube")))
    state = _state_with(world, current=pick, keep_away=("cup",), plan_retries=1, grasp_retries=1)
    slow = apply_instructions(state, [Instruction("modify", speed="slow", avoid=("laptop", "cup"))], world)
    assert slow.last_event == "attributes changed" and slow.current == pick and slow.speed == "slow"
    assert slow.keep_away == ("cup", "laptop") and slow.plan_retries == 0 and slow.grasp_retries == 0
    normal = apply_instructions(slow, [Instruction("modify", speed="slow", negated=True)], world)
    assert normal.speed == "normal"  # "don't go slowly"
    # "slowly" said with a command: that command's manner, even when the command is negated.
    moved = apply_instructions(slow, [Instruction("move", direction="left", negated=True, speed="slow")], world)
    assert moved.speed == "slow"
    upright = apply_instructions(state, [Instruction("modify", orientation="upright")], world)
    assert upright.upright is True
    assert (
        apply_instructions(upright, [Instruction("modify", orientation="upright", negated=True)], world).upright
        is False
    )
    with pytest.raises(MappingError, match="^unknown instruction kind 'dance'$"):
        apply_instructions(state, [Instruction("dance")], world)


def test_placing_what_is_not_held_picks_it_first_and_says_so(make_world):
    world = _bowl_world(make_world, holding=None)
    stop = Task("stop", goal=world.robot.gripper_position)
    state = _state_with(world, current=stop, suspended=Task("move", goal=np.array([0.5, 0.0, 1.0])))
    after = apply_instructions(state, [Instruction("place", object="cube", reference="bowl", relation="in")], world)
    assert after.current.kind == "pick" and after.current.object == "cube" and after.suspended is None
    assert [(t.kind, t.support) for t in after.queue] == [("place", "bowl")] and after.candidates == ("cube",)
    assert after.last_event == "picking up cube to place it"
    held = _state_with(world, holding=None, suspended=Task("move", goal=np.array([0.5, 0.0, 1.0])))
    held_world = _bowl_world(make_world)
    placed = apply_instructions(
        dataclasses.replace(held, holding="cube"), [Instruction("place", reference="bowl", relation="in")], held_world
    )
    assert placed.suspended is None and placed.last_event == "placing cube in bowl"
    with pytest.raises(MappingError, match="^nothing to put down: the robot holds nothing and no object is named$"):
        apply_instructions(TaskState.initial(world), [Instruction("place")], world)
    no_table = dataclasses.replace(world, objects=tuple(o for o in world.objects if o.category != "table"))
    with pytest.raises(MappingError, match="^no place named and no table in the scene$"):
        apply_instructions(TaskState.initial(no_table), [Instruction("place", object="cube")], no_table)
    assert TaskState.initial(held_world).holding == "cube"
