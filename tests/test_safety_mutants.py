"""Tests that fail on the single-line bugs that used to survive the suite (issue 11), each checking
an exact, hand-computed value: braking ahead of the hand, no grasp while the hand moves, the
relative placements and their directions, keep-out distances, every node's max-marginal against
brute force, smoothness with its time step, the speed-zone filter, a sunk object not resting."""

import dataclasses

import numpy as np
import pytest
from grounding_scenes import TABLE_TOP, make_world
from pydrake.math import RigidTransform

from dgg_drake.costs import terms
from dgg_drake.grounding.dgg import Grounder
from dgg_drake.grounding.features import FeatureContext
from dgg_drake.grounding.groundings import Scene
from dgg_drake.grounding.inference import infer_clause, infer_node
from dgg_drake.mapping import (
    ARRIVAL_DISTANCE,
    ARRIVAL_SPEED,
    FOOTPRINT_MARGIN,
    HAND_CLEARANCE,
    PLACE_HEIGHT,
    REPULSION_KEEP_OUT,
    SPEED_OF,
    SPEED_ZONE_RADIUS,
    AdvanceTask,
    ApplyInstructions,
    Instruction,
    Task,
    TaskState,
    cost_parameters_for,
    free_spot,
    instructions_from_grounding,
)
from dgg_drake.metrics import SUPPORT_TOLERANCE, completion_time, point_to_box_distance, rests_on, smoothness_integral
from dgg_drake.world import WorldObject

GRIPPER = np.array([0.5, 0.0, 1.0])
RED = np.array([0.7, 0.0])  # the reference block's centre
BLOCK = 0.05  # the blocks' and the cube's size [m]


@pytest.fixture(scope="module")
def grounder():
    return Grounder.load()


def _world(velocity=(0.0, 0.0, 0.0), holding="cube", gripper=GRIPPER):
    return make_world([("red_block", "block", "red", tuple(RED)), ("cube", "cube", "blue", (0.6, 0.3))],
                      holding=holding, gripper=tuple(gripper), gripper_velocity=velocity)


# -- stopping and arriving ------------------------------------------------------------------------------


def test_stop_brakes_ahead_of_the_moving_hand():
    world = _world(velocity=(0.2, -0.1, 0.04))
    place = Task("place", object="cube", support="table", goal=np.array([0.8, 0.2, 0.9]))
    state = dataclasses.replace(TaskState.initial(world), current=place)
    stopped = ApplyInstructions(state, [Instruction("stop")], world)
    assert stopped.current.kind == "stop" and stopped.suspended == place
    np.testing.assert_allclose(stopped.current.goal, GRIPPER + 0.25 * np.array([0.2, -0.1, 0.04]), atol=1e-12)
    assert stopped.parameters is not None and np.allclose(stopped.parameters.target_position, stopped.current.goal)
    resumed = ApplyInstructions(stopped, [Instruction("stop", negated=True)], world)
    assert resumed.current == place and resumed.suspended is None


@pytest.mark.parametrize("offset, speed, arrives", [
    (0.0, 0.0, True),
    (ARRIVAL_DISTANCE * 0.99, ARRIVAL_SPEED * 0.99, True),
    (ARRIVAL_DISTANCE * 1.01, 0.0, False),
    (0.0, ARRIVAL_SPEED * 1.01, False),  # at the goal but still moving: no grasp yet
    (0.0, 0.3, False),
])
def test_a_grasp_waits_until_the_hand_is_at_the_goal_and_at_rest(offset, speed, arrives):
    world = _world(velocity=(0.0, speed, 0.0), holding=None)
    goal = GRIPPER + [offset, 0.0, 0.0]
    state = dataclasses.replace(TaskState.initial(world), current=Task("pick", object="red_block", goal=goal))
    after = AdvanceTask(state, world)
    if arrives:
        assert after.holding == "red_block" and after.grasp_sequence == 1 and after.current.kind == "retreat"
    else:
        assert after is state


@pytest.mark.parametrize("speed, releases", [(ARRIVAL_SPEED * 0.99, True), (ARRIVAL_SPEED * 1.01, False)])
def test_a_release_waits_until_the_hand_is_at_rest(speed, releases):
    world = _world(velocity=(speed, 0.0, 0.0))
    place = Task("place", object="cube", support="table", goal=GRIPPER.copy())
    state = dataclasses.replace(TaskState.initial(world), current=place)
    after = AdvanceTask(state, world)
    assert (after.holding is None and after.grasp_sequence == 1) if releases else after is state


# -- relative placements ------------------------------------------------------------------------------

SIDE_BY_SIDE = 0.5 * BLOCK + 0.5 * BLOCK + FOOTPRINT_MARGIN  # centre to centre, without a distance


@pytest.mark.parametrize("text, offset", [
    # The robot faces +x: its left is +y; "in front of" the block is between it and the robot.
    ("put it to the left of the red block", (0.0, SIDE_BY_SIDE)),
    ("put it to the right of the red block", (0.0, -SIDE_BY_SIDE)),
    ("put it in front of the red block", (-SIDE_BY_SIDE, 0.0)),
    ("put it behind the red block", (SIDE_BY_SIDE, 0.0)),
    # "near" and "next to": on the side of the block the hand comes from (the hand is at x = 0.5).
    ("put it near the red block", (-SIDE_BY_SIDE, 0.0)),
    ("put it next to the red block", (-SIDE_BY_SIDE, 0.0)),
    ("put it 20 cm to the right of the red block", (0.0, -0.20)),
    ("put it 10 inches to the left of the red block", (0.0, 0.254)),
    # The speaker faces the robot: their left is the robot's right.
    ("put it to my left of the red block", (0.0, -SIDE_BY_SIDE)),
])
def test_each_relative_placement_puts_the_object_where_it_was_said(grounder, text, offset):
    world = _world()
    instructions = instructions_from_grounding(grounder.ground(text, world))
    state = ApplyInstructions(TaskState.initial(world), instructions, world)
    task = state.current
    assert task.kind == "place" and task.object == "cube" and task.support == "table"
    expected = [RED[0] + offset[0], RED[1] + offset[1], TABLE_TOP + 0.5 * BLOCK + PLACE_HEIGHT]
    np.testing.assert_allclose(task.spot, expected, atol=1e-9)
    # The gripper goes where the held cube's centre ends on the spot.
    cube = world.object("cube")
    np.testing.assert_allclose(task.goal - (world.robot.gripper_position - cube.position), expected, atol=1e-9)


@pytest.mark.parametrize("relation, perspective, direction", [
    ("left_of", "robot", (0, 1)), ("right_of", "robot", (0, -1)),
    ("in_front_of", "robot", (-1, 0)), ("behind", "robot", (1, 0)),
    ("left_of", "speaker", (0, -1)), ("right_of", "speaker", (0, 1)),
    ("in_front_of", "speaker", (1, 0)), ("behind", "speaker", (-1, 0)),
])
def test_relative_directions_from_each_point_of_view(relation, perspective, direction):
    world = _world()
    ins = Instruction("place", reference="red_block", relation=relation, perspective=perspective, distance_m=0.1)
    spot = ApplyInstructions(TaskState.initial(world), [ins], world).current.spot
    np.testing.assert_allclose(spot[:2], RED + 0.1 * np.array(direction), atol=1e-9)


# -- keeping away ---------------------------------------------------------------------------------------


def _xy(p):
    return np.asarray(p, dtype=float)[:2]


def test_a_free_spot_keeps_its_distances(grounder):
    world = make_world([("cube", "cube", "blue", (0.6, 0.3)), ("cup", "cup", "white", (0.75, -0.1))], holding="cube")
    table, cube = world.object("table"), world.object("cube")
    unconstrained = free_spot(table, cube, world, np.zeros((0, 3)))
    radius = 0.5 * float(np.hypot(BLOCK, BLOCK))
    assert point_to_box_distance(unconstrained, world.object("cup")) >= max(radius + FOOTPRINT_MARGIN, HAND_CLEARANCE) - 1e-9
    # A repulsion source on that very spot pushes the next spot out by the full keep-out distance ...
    source = np.array([unconstrained])
    spot = free_spot(table, cube, world, source)
    gap = float(np.linalg.norm(_xy(spot) - _xy(unconstrained)))
    assert REPULSION_KEEP_OUT + radius <= gap <= REPULSION_KEEP_OUT + radius + 0.05  # ... and no farther than needed
    # ... and a kept-away object keeps every spot REPULSION_KEEP_OUT from its box.
    cup_spot = free_spot(table, cube, world, np.zeros((0, 3)), keep_away=("cup",))
    assert REPULSION_KEEP_OUT <= point_to_box_distance([*cup_spot[:2], world.object("cup").position[2]], world.object("cup"))


def test_dont_put_it_there_chooses_a_spot_a_keep_out_away():
    world = _world()
    first = ApplyInstructions(TaskState.initial(world), [Instruction("place", reference="table", relation="on")], world)
    again = ApplyInstructions(first, [Instruction("place", negated=True, relation="there")], world)
    radius = 0.5 * float(np.hypot(BLOCK, BLOCK))
    assert np.linalg.norm(_xy(again.current.spot) - _xy(first.current.spot)) >= REPULSION_KEEP_OUT + radius
    np.testing.assert_allclose(again.repulsion_sources, [first.current.spot])


def test_a_speed_zone_is_around_the_named_object():
    world = _world()
    place = Task("place", object="cube", support="table", goal=np.array([0.8, 0.2, 0.9]))
    state = dataclasses.replace(TaskState.initial(world), current=place, speed_zone="red_block")
    H = cost_parameters_for(state, world)
    np.testing.assert_allclose(H.speed_zone_center, world.object("red_block").position)
    assert H.speed_zone_radius == pytest.approx(SPEED_ZONE_RADIUS + 0.5 * BLOCK)
    assert H.max_speed == SPEED_OF["slow"] and H.speed_weight >= 10.0
    slow = cost_parameters_for(dataclasses.replace(state, speed_zone=None, speed="slow"), world)
    assert slow.speed_zone_radius == 0.0 and slow.speed_weight >= 10.0 and slow.max_speed == SPEED_OF["slow"]
    normal = cost_parameters_for(dataclasses.replace(state, speed_zone=None), world)
    assert normal.speed_weight == 0.0 and normal.max_speed == SPEED_OF["normal"]


# -- cost terms and metrics, exactly ------------------------------------------------------------------------


def test_smoothness_integral_uses_the_time_step():
    # Every joint's velocity grows 2 rad/s each second, sampled every 0.1 s for 0.9 s: the squared
    # acceleration 4 rad^2/s^4 integrated over 0.9 s on 7 joints is 25.2 rad^2/s^3.
    world = _world()
    worlds = [dataclasses.replace(world, time=0.1 * i, robot=dataclasses.replace(world.robot, v=np.full(7, 0.2 * i)))
              for i in range(10)]
    assert smoothness_integral(worlds) == pytest.approx(7 * 4.0 * 0.9)
    # Uneven steps: 1 rad/s over 0.5 s (a = 2) then 1 rad/s over 0.25 s (a = 4), one joint moving.
    times, speeds = [0.0, 0.5, 0.75], [0.0, 1.0, 2.0]
    uneven = [dataclasses.replace(world, time=t, robot=dataclasses.replace(world.robot, v=np.array([s] + [0.0] * 6)))
              for t, s in zip(times, speeds)]
    assert smoothness_integral(uneven) == pytest.approx(4.0 * 0.5 + 16.0 * 0.25)
    assert smoothness_integral(worlds[:1]) == 0.0


def test_smoothness_cost_is_weighted_by_the_quadrature():
    value, gradient = terms.smoothness_cost([0.1, 0.3], [[1.0, 2.0], [0.0, -1.0]])
    assert value == pytest.approx(0.1 * 5.0 + 0.3 * 1.0)
    np.testing.assert_allclose(gradient, [[0.2, 0.4], [0.0, -0.6]])


def test_the_speed_zone_weight_is_one_inside_and_zero_outside():
    z, _ = terms.speed_zone_weights([[0, 0, 0], [0.1, 0, 0], [0.5, 0, 0], [2.0, 0, 0]], [0, 0, 0], 0.3)
    assert z[0] == pytest.approx(1.0, abs=1e-6) and z[1] == pytest.approx(1.0, abs=1e-3)
    assert z[2] == pytest.approx(0.0, abs=1e-3) and z[3] == pytest.approx(0.0, abs=1e-9)
    value, dv, _ = terms.speed_cost([1.0, 1.0], [[0.2, 0, 0], [0.2, 0, 0]], [0, 0, 0],
                                    [[0, 0, 0], [2.0, 0, 0]], [0, 0, 0], 0.3)
    assert value == pytest.approx(0.04, rel=1e-6)  # only the sample inside the zone counts
    assert terms.speed_zone_weights([[5.0, 0, 0]], [0, 0, 0], 0.0)[0].tolist() == [1.0]  # no zone: everywhere


def test_a_sunk_or_floating_object_does_not_rest_on_its_support():
    table = WorldObject("table", "table", "white", np.array([0.8, 1.2, 0.72]), RigidTransform([0.95, 0, 0.36]))
    cube = WorldObject("cube", "cube", "blue", np.array([BLOCK] * 3), RigidTransform([0.7, 0, TABLE_TOP + 0.5 * BLOCK]))
    assert rests_on(cube, table)
    for dz, rests in ((0.99 * SUPPORT_TOLERANCE, True), (-0.99 * SUPPORT_TOLERANCE, True),
                      (1.01 * SUPPORT_TOLERANCE, False), (-1.01 * SUPPORT_TOLERANCE, False), (-0.04, False)):
        moved = cube.with_pose(RigidTransform(cube.position + [0, 0, dz]))
        assert rests_on(moved, table) is rests, dz
    assert not rests_on(cube.with_pose(RigidTransform([1.4, 0, TABLE_TOP + 0.025])), table)  # off the edge
    assert not rests_on(cube.with_pose(RigidTransform([0.7, 0.65, TABLE_TOP + 0.025])), table)


def test_point_to_box_distance_and_completion_time_exactly():
    box = WorldObject("b", "box", "red", np.array([0.2, 0.4, 0.6]), RigidTransform([1.0, 0, 0]))
    assert point_to_box_distance([1.3, 0.5, 0.0], box) == pytest.approx(np.hypot(0.2, 0.3))
    assert point_to_box_distance([1.0, 0.0, -0.5], box) == pytest.approx(0.2)
    world = _world()
    speeds = [0.3, 0.3, 0.01, 0.0, 0.0]
    worlds = [dataclasses.replace(world, time=0.5 * i,
                                  robot=dataclasses.replace(world.robot, V_WG=np.array([0, 0, 0, s, 0, 0])))
              for i, s in enumerate(speeds)]
    assert completion_time(worlds) == 1.0
    worlds[-1] = dataclasses.replace(worlds[-1], robot=dataclasses.replace(worlds[-1].robot, holding=None))
    assert completion_time(worlds) == 2.0  # what is held changed at the last sample


# -- exact inference: every node's max-marginal -----------------------------------------------------------


def _brute_force_max_marginals(root):
    """Per node (tree order): the (n,) best total score with that node fixed to each candidate, from
    the table of every joint assignment's score (one axis per node, built by broadcasting)."""
    nodes = list(root.walk())
    sizes = [len(n.candidates) for n in nodes]
    assert np.prod(sizes, dtype=float) <= 5_000_000, sizes
    axis_of = {id(n): i for i, n in enumerate(nodes)}

    def along(values, axes):  # `values` laid out on the given axes of the joint table
        shape = [1] * len(nodes)
        for axis, size in zip(axes, np.shape(values)):
            shape[axis] = size
        return np.reshape(values, shape)

    total = np.zeros(sizes)
    for n in nodes:
        i = axis_of[id(n)]
        total = total + along(n.unary, [i])
        for position, child in enumerate(n.children):
            j = axis_of[id(child)]
            pair = n.pair_scores[position]
            if pair is not None:
                total = total + along(pair, [i, j])
            elif n.features.bound is not None and position == 0:
                bound = n.features.bound
                allowed = (bound[:, None] < 0) | (bound[:, None] == np.arange(sizes[j])[None, :])
                total = total + along(np.where(allowed, 0.0, -np.inf), [i, j])
    return [total.max(axis=tuple(k for k in range(len(nodes)) if k != i)) for i in range(len(nodes))]


@pytest.mark.parametrize("text", ["put it on the book", "don't pick up the red block", "put it next to the cup",
                                  "move slowly to the left"])
def test_every_nodes_max_marginal_equals_brute_force(grounder, text):
    world = make_world([("cup", "cup", "white", (0.7, 0.2)), ("red_block", "block", "red", (0.6, -0.05)),
                        ("book", "book", "brown", (0.9, 0.05))], holding=None)
    scene = Scene.from_world(world, holding="cup" if "it" in text.split() else None)
    clause = grounder.parse(text).clauses[0]
    root = infer_clause(clause, FeatureContext(scene, grounder.seeds, grounder.space), grounder.factors,
                        landmark_beam=None, keep=None)
    nodes = list(root.walk())
    assert len(nodes) >= 3  # below the root, too
    expected = _brute_force_max_marginals(infer_node(clause, FeatureContext(scene, grounder.seeds, grounder.space),
                                                     grounder.factors, None, None, None))
    for node, marginal in zip(nodes, expected):
        np.testing.assert_allclose(node.max_marginal, marginal, atol=1e-9, err_msg=node.node.kind)
        assert node.best == int(np.argmax(marginal))  # the MAP assignment, node by node
