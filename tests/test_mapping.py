"""Dynamic Constraint Mapping: each kind of command changes the cost parameters as it should."""

import dataclasses

import numpy as np
import pytest
from pydrake.math import RigidTransform

from dgg_drake.fetch import GRIPPER_FINGERTIP_REACH
from dgg_drake.mapping import (
    FINGERTIP_RELEASE_CLEARANCE,
    MAX_GRASP_WIDTH,
    PLACE_HEIGHT,
    REPULSION_KEEP_OUT,
    RETREAT_HEIGHT,
    Instruction,
    MappingError,
    TaskState,
    advance_task,
    apply_instructions,
    direction_vector,
    grasp_position,
)
from dgg_drake.mapping.goals import GRASP_SIDE_ROOM
from dgg_drake.planning.model import GRASP_TARGET_CLEARANCE
from dgg_drake.scenario import LoadScenario
from dgg_drake.world import World

SCENE = """
name: mapping_test
robot: {torso_lift: 0.2, holding: cube}
speaker: {xyz: [1.6, 0.0, 1.6], rpy_deg: [0, 0, 180]}
objects:
  - {name: table, category: table, color: white, size: [0.8, 1.2, 0.72], pose: {xyz: [0.95, 0, 0.36]}}
  - {name: laptop, category: laptop, color: gray, size: [0.33, 0.23, 0.02],
      pose: {xyz: [0.8, 0.2, 0.73], rpy_deg: [0, 0, 15]}}
  - {name: cube, category: cube, color: blue, size: [0.05, 0.05, 0.05], pose: {xyz: [0.7, -0.3, 0.745]}}
  - {name: red_1, category: block, color: red, size: [0.05, 0.05, 0.05], pose: {xyz: [0.7, -0.2, 0.745]}}
  - {name: red_2, category: block, color: red, size: [0.05, 0.05, 0.05], pose: {xyz: [0.75, 0.0, 0.745]}}
"""


def make_world(holding="cube", p_WG=(0.4, -0.1, 0.95), speed=0.0):
    scenario = LoadScenario(data=SCENE)
    world = World.from_scenario(scenario)
    robot = dataclasses.replace(
        world.robot, holding=holding, X_WG=RigidTransform(np.array(p_WG)), V_WG=np.array([0, 0, 0, speed, 0, 0])
    )
    world = world.with_robot(robot)
    if holding is not None:  # the held object sits at the gripper
        world = world.with_object_poses({holding: RigidTransform(np.array(p_WG))})
    return world


def arrive(state, world):
    """The world with the gripper (and what it holds) at the current goal, at rest."""
    goal = state.current.goal
    robot = dataclasses.replace(world.robot, X_WG=RigidTransform(goal), V_WG=np.zeros(6))
    moved = world.with_robot(robot)
    if world.robot.holding is not None:
        offset = world.object(world.robot.holding).position - world.robot.gripper_position
        moved = moved.with_object_poses({world.robot.holding: RigidTransform(goal + offset)})
    return moved


def test_place_on_the_table_targets_a_free_spot_on_its_top():
    world = make_world()
    state = apply_instructions(
        TaskState.initial(world), [Instruction("place", reference="table", relation="on")], world
    )
    H = state.parameters
    assert state.current.kind == "place" and state.current.support == "table"
    spot = state.current.spot
    top, half_height = world.object("table").top_z, 0.5 * world.object("cube").size[2]
    # Released just above the top face: the cube's bottom at least PLACE_HEIGHT above it, and the
    # fingertips of the hand it is centred in (they reach below its bottom) FINGERTIP_RELEASE_CLEARANCE.
    assert spot[2] - half_height >= top + PLACE_HEIGHT
    assert spot[2] == pytest.approx(top + GRIPPER_FINGERTIP_REACH + FINGERTIP_RELEASE_CLEARANCE)
    # The held cube is centred on the gripper, so the gripper goes to the spot itself.
    np.testing.assert_allclose(H.target_position, spot)
    assert H.position_weight > 0 and H.collision_weight > 0 and H.upvector_weight > 0
    np.testing.assert_allclose(H.target_upvector, [0, 0, 1])
    # Released on arrival: the hand rises 8 cm keeping its orientation (no up-vector term that
    # would turn the fingers through the released cube).
    released = advance_task(state, arrive(state, world))
    assert released.holding is None and released.current.kind == "retreat"
    np.testing.assert_allclose(released.parameters.target_position, spot + [0, 0, RETREAT_HEIGHT])
    assert released.parameters.upvector_weight == 0.0
    # Free: clear of the laptop and the blocks standing on the table.
    for name in ("laptop", "red_1", "red_2"):
        obj = world.object(name)
        assert np.linalg.norm((obj.position - spot)[:2]) > 0.06
    assert state.sequence == 1


def test_dont_put_it_there_repels_from_the_old_spot_and_moves_the_goal():
    world = make_world()
    state = apply_instructions(
        TaskState.initial(world), [Instruction("place", reference="table", relation="on")], world
    )
    old_spot = state.current.spot
    state2 = apply_instructions(state, [Instruction("place", negated=True, relation="there")], world)
    H = state2.parameters
    assert H.repulsion_weight > 0
    assert any(np.allclose(source, old_spot) for source in H.repulsion_sources)
    assert np.linalg.norm((state2.current.spot - old_spot)[:2]) >= REPULSION_KEEP_OUT
    # "there" also means what lies there: objects next to the old spot are kept away from.
    near = [
        o.name
        for o in world.objects
        if o.category != "table" and o.name != "cube" and np.linalg.norm((o.position - old_spot)[:2]) < 0.15
    ]
    assert near and set(near) <= set(state2.keep_away)
    assert state2.current.support == "table" and state2.sequence == state.sequence + 1


def test_dont_put_it_on_the_laptop_keeps_away_from_the_laptop():
    world = make_world()
    state = apply_instructions(
        TaskState.initial(world),
        [
            Instruction("place", reference="table", relation="on"),
            Instruction("place", negated=True, reference="laptop", relation="on"),
        ],
        world,
    )
    H = state.parameters
    laptop = world.object("laptop").position
    assert any(np.allclose(s, laptop) for s in H.repulsion_sources)
    assert "laptop" in state.keep_away
    assert np.linalg.norm((state.current.spot - laptop)[:2]) > REPULSION_KEEP_OUT


def test_pick_up_reaches_the_grasp_point_then_grasps():
    world = make_world(holding=None)
    state = apply_instructions(
        TaskState.initial(world), [Instruction("pick", object="red_1", alternatives=("red_2",))], world
    )
    goal = state.current.goal
    np.testing.assert_allclose(goal, grasp_position(world.object("red_1")))
    assert goal[2] > world.object("red_1").position[2]  # fingertips clear the table
    assert advance_task(state, world) is state  # not there yet
    done = advance_task(state, arrive(state, world))
    assert done.holding == "red_1" and done.grasp_sequence == 1 and done.done == 1
    # Picked up means lifted: the hand rises from the grasp, then the task is over.
    assert done.current.kind == "retreat"
    np.testing.assert_allclose(done.parameters.target_position, goal + [0, 0, RETREAT_HEIGHT])
    assert done.parameters.upvector_weight > 0  # it lifts what it holds the way it holds it
    lifted = advance_task(done, arrive(done, world))
    assert lifted.current is None and lifted.parameters is None and lifted.holding == "red_1"


def test_dont_pick_up_that_one_switches_to_the_next_candidate():
    world = make_world(holding=None)
    state = apply_instructions(
        TaskState.initial(world), [Instruction("pick", object="red_1", alternatives=("red_2",))], world
    )
    state2 = apply_instructions(state, [Instruction("pick", negated=True, object="red_1")], world)
    assert state2.current.object == "red_2" and "red_1" in state2.rejected
    np.testing.assert_allclose(state2.parameters.target_position, grasp_position(world.object("red_2")))


def test_move_the_can_on_the_table_picks_then_places():
    world = make_world(holding=None)
    state = apply_instructions(
        TaskState.initial(world), [Instruction("place", object="red_1", reference="table", relation="on")], world
    )
    assert state.current.kind == "pick" and [t.kind for t in state.queue] == ["place"]
    grasped = advance_task(state, arrive(state, world))
    assert grasped.holding == "red_1" and grasped.current.kind == "place"
    spot = grasped.current.spot
    assert abs(spot[2] - (world.object("table").top_z + 0.5 * world.object("red_1").size[2] + PLACE_HEIGHT)) < 1e-9
    # The gripper holds red_1 above its centre: the goal is above the spot by that offset.
    offset = grasp_position(world.object("red_1")) - world.object("red_1").position
    np.testing.assert_allclose(grasped.current.goal, spot + offset, atol=1e-9)


def test_stop_halts_near_where_it_is_and_a_move_resumes_the_task():
    world = make_world(p_WG=(0.5, 0.0, 0.9), speed=0.1)
    state = apply_instructions(
        TaskState.initial(world), [Instruction("place", reference="table", relation="on")], world
    )
    stopped = apply_instructions(state, [Instruction("stop")], world)
    assert stopped.current.kind == "stop" and stopped.suspended.kind == "place"
    assert np.linalg.norm(stopped.parameters.target_position - [0.5, 0.0, 0.9]) < 0.05
    moved = apply_instructions(stopped, [Instruction("move", direction="left")], world)
    np.testing.assert_allclose(moved.parameters.target_position, [0.5, 0.1, 0.9])
    resumed = advance_task(moved, arrive(moved, world))
    assert resumed.current.kind == "place" and resumed.suspended is None


def test_left_is_the_robots_unless_the_speaker_says_my_left():
    world = make_world()
    np.testing.assert_allclose(direction_vector("left", "robot", world), [0, 1, 0], atol=1e-12)
    # The speaker faces the robot (yaw 180 deg): their left is the robot's right.
    np.testing.assert_allclose(direction_vector("left", "speaker", world), [0, -1, 0], atol=1e-12)
    state = apply_instructions(
        TaskState.initial(world), [Instruction("move", direction="left", perspective="speaker", distance_m=0.2)], world
    )
    np.testing.assert_allclose(state.parameters.target_position, world.robot.gripper_position + [0, -0.2, 0])


def test_place_20_cm_left_of_the_red_block():
    world = make_world()
    state = apply_instructions(
        TaskState.initial(world), [Instruction("place", reference="red_1", relation="left_of", distance_m=0.2)], world
    )
    spot = state.current.spot
    np.testing.assert_allclose(spot[:2], world.object("red_1").position[:2] + [0, 0.2], atol=1e-9)
    assert state.current.support == "table"


def test_slowly_and_upright_set_the_speed_and_upvector_terms():
    world = make_world()
    base = apply_instructions(TaskState.initial(world), [Instruction("place", reference="table", relation="on")], world)
    slow = apply_instructions(base, [Instruction("modify", speed="slow", orientation="upright")], world)
    assert slow.parameters.max_speed < base.parameters.max_speed
    assert slow.parameters.speed_weight > 0 and base.parameters.speed_weight == 0
    assert slow.parameters.upvector_weight > base.parameters.upvector_weight
    # The goal did not change.
    np.testing.assert_allclose(slow.parameters.target_position, base.parameters.target_position)


def test_slow_near_the_person_is_a_speed_zone():
    world = make_world()
    person_world = dataclasses.replace(
        world,
        objects=world.objects
        + (
            dataclasses.replace(
                world.objects[0],
                name="bob",
                category="person",
                size=np.array([0.4, 0.4, 1.7]),
                X_WO=RigidTransform([0.9, -0.8, 0.85]),
            ),
        ),
    )
    state = apply_instructions(
        TaskState.initial(person_world),
        [Instruction("place", reference="table", relation="on"), Instruction("modify", speed="slow", speed_zone="bob")],
        person_world,
    )
    H = state.parameters
    np.testing.assert_allclose(H.speed_zone_center, [0.9, -0.8, 0.85])
    assert H.speed_zone_radius > 0.4 and H.speed_weight > 0


def test_impossible_commands_raise_mapping_errors():
    world = make_world(holding=None)
    with pytest.raises(MappingError, match="nothing to put down"):
        apply_instructions(TaskState.initial(world), [Instruction("place", reference="table", relation="on")], world)
    with pytest.raises(MappingError, match="not graspable"):
        apply_instructions(TaskState.initial(world), [Instruction("pick", object="table")], world)
    with pytest.raises(MappingError, match="direction"):
        apply_instructions(TaskState.initial(world), [Instruction("move")], world)


def test_the_widest_grasp_leaves_the_room_the_planner_keeps_beside_the_target():
    assert GRASP_SIDE_ROOM == GRASP_TARGET_CLEARANCE


def test_a_pick_of_an_object_wider_than_the_open_fingers_take_is_refused_and_says_how_wide():
    world = make_world(holding=None)
    cube = world.object("cube")
    for width, refused in ((MAX_GRASP_WIDTH - 0.001, False), (MAX_GRASP_WIDTH + 0.001, True)):
        sized = dataclasses.replace(cube, size=np.array([width, 0.09, 0.05]))  # the narrow side counts
        wide = dataclasses.replace(world, objects=tuple(sized if o.name == "cube" else o for o in world.objects))
        pick = [Instruction("pick", object="cube")]
        if not refused:
            assert apply_instructions(TaskState.initial(wide), pick, wide).current.kind == "pick"
            continue
        with pytest.raises(MappingError, match=f"{width * 1000:.0f} mm across, wider than the open fingers take"):
            apply_instructions(TaskState.initial(wide), pick, wide)


def test_a_failed_plan_drops_a_move_and_tries_another_spot_for_a_place():
    from dgg_drake.mapping import on_plan_failed

    world = make_world()
    placing = apply_instructions(
        TaskState.initial(world), [Instruction("place", reference="table", relation="on")], world
    )
    moving = apply_instructions(placing, [Instruction("move", direction="up")], world)
    back = on_plan_failed(moving, world)
    assert back.current.kind == "place" and back.sequence == moving.sequence + 1
    retry = on_plan_failed(placing, world)
    assert retry.current.kind == "place" and len(retry.failed_spots) == 1
    assert np.linalg.norm((retry.current.spot - placing.current.spot)[:2]) >= REPULSION_KEEP_OUT


def _clause(**fields):
    from types import SimpleNamespace

    base = dict(
        command=None,
        negated=False,
        object=None,
        alternatives=(),
        reference=None,
        relation=None,
        direction=None,
        perspective="robot",
        distance_m=None,
        amount=None,
        speed=None,
        speed_zone=None,
        orientation=None,
        avoid=(),
        cost_parameters=None,
        understood=True,
        probability=0.9,
    )
    return SimpleNamespace(**{**base, **fields})


@pytest.mark.parametrize(
    "clause, kind",
    [
        (dict(command="pick_up", object="red_1"), "pick"),
        (dict(command="place", object="cube", reference="table", relation="on"), "place"),
        (dict(command="move", direction="right"), "move"),
        (dict(command="move", direction="left", amount="little"), "move"),
        (dict(command="move", object="can", reference="table", relation="on"), "place"),
        (dict(command="move", speed="slow", reference="person", relation="at"), "modify"),
        (dict(command="stop"), "stop"),
        (dict(command="keep", orientation="upright"), "modify"),
    ],
)
def test_grounded_clauses_become_instructions(clause, kind):
    from types import SimpleNamespace

    from dgg_drake.mapping import instructions_from_grounding

    result = SimpleNamespace(understood=True, clauses=(_clause(**clause),))
    (instruction,) = instructions_from_grounding(result)
    assert instruction.kind == kind
    if clause.get("amount") == "little":
        assert instruction.distance_m == pytest.approx(0.05)
    if kind == "modify" and clause.get("speed"):
        assert instruction.speed_zone == "person"
    assert instructions_from_grounding(SimpleNamespace(understood=False, clauses=())) is None
    # A clause the grounding did not understand (it fits nothing in the scene) is not acted on.
    unfit = SimpleNamespace(understood=True, clauses=(_clause(**clause, understood=False),))
    assert instructions_from_grounding(unfit) is None


def test_a_failed_pick_pauses_then_tries_again():
    from dgg_drake.mapping import MAX_PLAN_RETRIES, on_plan_failed

    world = make_world(holding=None, speed=0.2)
    picking = apply_instructions(TaskState.initial(world), [Instruction("pick", object="red_2")], world)
    paused = on_plan_failed(picking, world)
    assert paused.current.kind == "move" and paused.suspended.object == "red_2"
    # It brakes ahead of where it is, not at the old plan's end.
    assert np.linalg.norm(paused.current.goal - world.robot.gripper_position) < 0.1
    resumed = advance_task(paused, arrive(paused, world))
    assert resumed.current.kind == "pick" and resumed.current.object == "red_2"
    assert resumed.sequence > paused.sequence  # a new plan, from rest
    exhausted = picking
    for _ in range(MAX_PLAN_RETRIES):
        exhausted = advance_task(on_plan_failed(exhausted, world), arrive(on_plan_failed(exhausted, world), world))
    assert on_plan_failed(exhausted, world) is exhausted  # no endless retries


def test_a_grasp_that_closes_on_nothing_lifts_and_picks_again_where_the_object_now_is():
    from dgg_drake.mapping import MAX_GRASP_RETRIES, on_grasp_failed, on_plan_failed

    world = make_world(holding=None)
    state = apply_instructions(
        TaskState.initial(world), [Instruction("place", object="red_1", reference="table", relation="on")], world
    )
    at_grasp = arrive(state, world)
    grasped = advance_task(state, at_grasp)
    assert grasped.holding == "red_1" and grasped.current.kind == "place"
    # The hand pushed red_1 2 cm aside on the way down: the fingers closed on nothing.
    pushed = at_grasp.with_object_poses({"red_1": RigidTransform(world.object("red_1").position + [0.0, 0.02, 0.0])})
    failed = on_grasp_failed(grasped, pushed, "red_1", "it is not between the fingers")
    assert failed.holding is None and failed.grasp_sequence == grasped.grasp_sequence  # nothing to release
    assert failed.done == 0 and "grasp of red_1 failed" in failed.last_event
    # First up off it, then the pick again at the pushed pose, and the place still after it.
    assert failed.current.kind == "retreat" and failed.current.object == "red_1"
    np.testing.assert_allclose(failed.current.goal, at_grasp.robot.gripper_position + [0, 0, RETREAT_HEIGHT])
    np.testing.assert_allclose(failed.parameters.target_position, failed.current.goal)
    again = advance_task(failed, arrive(failed, pushed))
    assert again.current.kind == "pick" and again.current.object == "red_1"
    np.testing.assert_allclose(again.current.goal, grasp_position(pushed.object("red_1")))
    assert [(t.kind, t.object, t.support) for t in again.queue] == [("place", "red_1", "table")]
    # If the hand cannot rise off it (the planner found no way), it holds still and says so.
    stuck = on_plan_failed(failed, pushed)
    assert stuck.current is None and stuck.queue == () and stuck.parameters is None
    assert "could not grasp red_1, nor rise away from it" in stuck.last_event
    # A stale report (of a grasp no longer in force) changes nothing.
    assert on_grasp_failed(again, pushed, "red_1", "late") is again

    # After MAX_GRASP_RETRIES more failures the robot holds still and says why.
    state = again
    for _ in range(MAX_GRASP_RETRIES):
        state = advance_task(state, arrive(state, pushed))  # arrives at the pick: grasps
        assert state.holding == "red_1"
        state = on_grasp_failed(state, pushed, "red_1", "it is not between the fingers")
        if state.current is not None:
            state = advance_task(state, arrive(state, pushed))  # the lift, back to the pick
    assert state.current is None and state.queue == () and state.parameters is None and state.holding is None
    assert state.done == 0  # no pick was done
    assert state.last_event.startswith("could not grasp red_1") and "holding still" in state.last_event


def test_dont_put_it_there_with_nothing_being_placed_repels_from_the_table_under_the_hand_not_the_held_object():
    # The hand holds the cube just above the table at (0.6, 0.1); its centre (and top) below the gripper point.
    world = make_world(holding="cube", p_WG=(0.6, 0.1, 0.80))
    world = world.with_object_poses({"cube": RigidTransform(np.array([0.6, 0.1, 0.77]))})
    state = apply_instructions(TaskState.initial(world), [Instruction("place", negated=True, relation="there")], world)
    (source,) = state.repulsion_sources
    np.testing.assert_allclose(source, [0.6, 0.1, world.object("table").top_z])
