"""Tests that fail on the single-line bugs that used to survive the suite (issue 11), each checking
an exact, hand-computed value: braking ahead of the hand, no grasp while the hand moves, the
relative placements and their directions, keep-out distances, every node's max-marginal against
brute force, smoothness with its time step, the speed-zone filter, a sunk object not resting."""

import dataclasses
import functools
from types import SimpleNamespace

import numpy as np
import pytest
from pydrake.math import RigidTransform

from dgg_drake.costs import terms
from dgg_drake.grounding.dgg import Grounder
from dgg_drake.grounding.features import FeatureContext
from dgg_drake.grounding.inference import _restrict, infer_clause, infer_node, logsumexp
from dgg_drake.grounding.scene import Scene
from dgg_drake.mapping import (
    AMOUNT_DISTANCE,
    ARRIVAL_DISTANCE,
    ARRIVAL_SPEED,
    FOOTPRINT_MARGIN,
    HAND_CLEARANCE,
    PLACE_HEIGHT,
    REPULSION_KEEP_OUT,
    SPEED_OF,
    SPEED_ZONE_RADIUS,
    Instruction,
    Task,
    TaskState,
    advance_task,
    apply_instructions,
    cost_parameters_for,
    free_spot,
    instructions_from_grounding,
    relative_spot,
    support_under,
)
from dgg_drake.metrics import (
    SUPPORT_TOLERANCE,
    completion_time,
    evaluate_expectations,
    point_to_box_distance,
    rests_on,
    smoothness_integral,
    tilt_deg,
)
from dgg_drake.scenario import LoadScenario
from dgg_drake.world import World, WorldObject

GRIPPER = np.array([0.5, 0.0, 1.0])
RED = np.array([0.7, 0.0])  # the reference block's centre
BLOCK = 0.05  # the blocks' and the cube's size [m]


@functools.cache
def _shared_grounder() -> Grounder:
    # Loaded once per process: mutmut forks a worker per mutant from the process that collected the
    # test statistics, and each worker would otherwise load the model again (~5 s) for these tests.
    return Grounder.load()


@pytest.fixture(scope="module")
def grounder():
    return _shared_grounder()


def _world(make_world, velocity=(0.0, 0.0, 0.0), holding="cube", gripper=GRIPPER):
    return make_world(
        [("red_block", "block", "red", tuple(RED)), ("cube", "cube", "blue", (0.6, 0.3))],
        holding=holding,
        gripper=tuple(gripper),
        gripper_velocity=velocity,
    )


# -- stopping and arriving ------------------------------------------------------------------------------


def test_stop_brakes_ahead_of_the_moving_hand(make_world):
    world = _world(make_world, velocity=(0.2, -0.1, 0.04))
    place = Task("place", object="cube", support="table", goal=np.array([0.8, 0.2, 0.9]))
    state = dataclasses.replace(TaskState.initial(world), current=place)
    stopped = apply_instructions(state, [Instruction("stop")], world)
    assert stopped.current.kind == "stop" and stopped.suspended == place
    np.testing.assert_allclose(stopped.current.goal, GRIPPER + 0.25 * np.array([0.2, -0.1, 0.04]), atol=1e-12)
    assert stopped.parameters is not None and np.allclose(stopped.parameters.target_position, stopped.current.goal)
    resumed = apply_instructions(stopped, [Instruction("stop", negated=True)], world)
    assert resumed.current == place and resumed.suspended is None


@pytest.mark.parametrize(
    "offset, speed, arrives",
    [
        (0.0, 0.0, True),
        (ARRIVAL_DISTANCE * 0.99, ARRIVAL_SPEED * 0.99, True),
        (ARRIVAL_DISTANCE * 1.01, 0.0, False),
        (0.0, ARRIVAL_SPEED * 1.01, False),  # at the goal but still moving: no grasp yet
        (0.0, 0.3, False),
    ],
)
def test_a_grasp_waits_until_the_hand_is_at_the_goal_and_at_rest(offset, speed, arrives, make_world):
    world = _world(make_world, velocity=(0.0, speed, 0.0), holding=None)
    goal = GRIPPER + [offset, 0.0, 0.0]
    state = dataclasses.replace(TaskState.initial(world), current=Task("pick", object="red_block", goal=goal))
    after = advance_task(state, world)
    if arrives:
        assert after.holding == "red_block" and after.grasp_sequence == 1 and after.current.kind == "retreat"
    else:
        assert after is state


@pytest.mark.parametrize("speed, releases", [(ARRIVAL_SPEED * 0.99, True), (ARRIVAL_SPEED * 1.01, False)])
def test_a_release_waits_until_the_hand_is_at_rest(speed, releases, make_world):
    world = _world(make_world, velocity=(speed, 0.0, 0.0))
    place = Task("place", object="cube", support="table", goal=GRIPPER.copy())
    state = dataclasses.replace(TaskState.initial(world), current=place)
    after = advance_task(state, world)
    assert (after.holding is None and after.grasp_sequence == 1) if releases else after is state


# -- relative placements ------------------------------------------------------------------------------

SIDE_BY_SIDE = 0.5 * BLOCK + 0.5 * BLOCK + FOOTPRINT_MARGIN  # centre to centre, without a distance


@pytest.mark.parametrize(
    "text, offset",
    [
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
    ],
)
def test_each_relative_placement_puts_the_object_where_it_was_said(grounder, text, offset, table_top, make_world):
    world = _world(make_world)
    instructions = instructions_from_grounding(grounder.ground(text, world))
    state = apply_instructions(TaskState.initial(world), instructions, world)
    task = state.current
    assert task.kind == "place" and task.object == "cube" and task.support == "table"
    expected = [RED[0] + offset[0], RED[1] + offset[1], table_top + 0.5 * BLOCK + PLACE_HEIGHT]
    np.testing.assert_allclose(task.spot, expected, atol=1e-9)
    # The gripper goes where the held cube's centre ends on the spot.
    cube = world.object("cube")
    np.testing.assert_allclose(task.goal - (world.robot.gripper_position - cube.position), expected, atol=1e-9)


@pytest.mark.parametrize(
    "relation, perspective, direction",
    [
        ("left_of", "robot", (0, 1)),
        ("right_of", "robot", (0, -1)),
        ("in_front_of", "robot", (-1, 0)),
        ("behind", "robot", (1, 0)),
        ("left_of", "speaker", (0, -1)),
        ("right_of", "speaker", (0, 1)),
        ("in_front_of", "speaker", (1, 0)),
        ("behind", "speaker", (-1, 0)),
    ],
)
def test_relative_directions_from_each_point_of_view(relation, perspective, direction, make_world):
    world = _world(make_world)
    ins = Instruction("place", reference="red_block", relation=relation, perspective=perspective, distance_m=0.1)
    spot = apply_instructions(TaskState.initial(world), [ins], world).current.spot
    np.testing.assert_allclose(spot[:2], RED + 0.1 * np.array(direction), atol=1e-9)


# -- keeping away ---------------------------------------------------------------------------------------


def _xy(p):
    return np.asarray(p, dtype=float)[:2]


def test_a_free_spot_keeps_its_distances(grounder, make_world):
    world = make_world([("cube", "cube", "blue", (0.6, 0.3)), ("cup", "cup", "white", (0.75, -0.1))], holding="cube")
    table, cube = world.object("table"), world.object("cube")
    unconstrained = free_spot(table, cube, world, np.zeros((0, 3)))
    radius = 0.5 * float(np.hypot(BLOCK, BLOCK))
    assert (
        point_to_box_distance(unconstrained, world.object("cup"))
        >= max(radius + FOOTPRINT_MARGIN, HAND_CLEARANCE) - 1e-9
    )
    # A repulsion source on that very spot pushes the next spot out by the full keep-out distance ...
    source = np.array([unconstrained])
    spot = free_spot(table, cube, world, source)
    gap = float(np.linalg.norm(_xy(spot) - _xy(unconstrained)))
    assert REPULSION_KEEP_OUT + radius <= gap <= REPULSION_KEEP_OUT + radius + 0.05  # ... and no farther than needed
    # ... and a kept-away object keeps every spot REPULSION_KEEP_OUT from its box.
    cup_spot = free_spot(table, cube, world, np.zeros((0, 3)), keep_away=("cup",))
    assert REPULSION_KEEP_OUT <= point_to_box_distance(
        [*cup_spot[:2], world.object("cup").position[2]], world.object("cup")
    )


def test_dont_put_it_there_chooses_a_spot_a_keep_out_away(make_world):
    world = _world(make_world)
    first = apply_instructions(
        TaskState.initial(world), [Instruction("place", reference="table", relation="on")], world
    )
    again = apply_instructions(first, [Instruction("place", negated=True, relation="there")], world)
    radius = 0.5 * float(np.hypot(BLOCK, BLOCK))
    assert np.linalg.norm(_xy(again.current.spot) - _xy(first.current.spot)) >= REPULSION_KEEP_OUT + radius
    np.testing.assert_allclose(again.repulsion_sources, [first.current.spot])


def test_a_speed_zone_is_around_the_named_object(make_world):
    world = _world(make_world)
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


def test_smoothness_integral_uses_the_time_step(make_world):
    # Every joint's velocity grows 2 rad/s each second, sampled every 0.1 s for 0.9 s: the squared
    # acceleration 4 rad^2/s^4 integrated over 0.9 s on 7 joints is 25.2 rad^2/s^3.
    world = _world(make_world)
    worlds = [
        dataclasses.replace(world, time=0.1 * i, robot=dataclasses.replace(world.robot, v=np.full(7, 0.2 * i)))
        for i in range(10)
    ]
    assert smoothness_integral(worlds) == pytest.approx(7 * 4.0 * 0.9)
    # Uneven steps: 1 rad/s over 0.5 s (a = 2) then 1 rad/s over 0.25 s (a = 4), one joint moving.
    times, speeds = [0.0, 0.5, 0.75], [0.0, 1.0, 2.0]
    uneven = [
        dataclasses.replace(world, time=t, robot=dataclasses.replace(world.robot, v=np.array([s] + [0.0] * 6)))
        for t, s in zip(times, speeds)
    ]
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
    value, dv, _ = terms.speed_cost(
        [1.0, 1.0], [[0.2, 0, 0], [0.2, 0, 0]], [0, 0, 0], [[0, 0, 0], [2.0, 0, 0]], [0, 0, 0], 0.3
    )
    assert value == pytest.approx(0.04, rel=1e-6)  # only the sample inside the zone counts
    assert terms.speed_zone_weights([[5.0, 0, 0]], [0, 0, 0], 0.0)[0].tolist() == [1.0]  # no zone: everywhere


def test_a_sunk_or_floating_object_does_not_rest_on_its_support(table_top):
    table = WorldObject("table", "table", "white", np.array([0.8, 1.2, 0.72]), RigidTransform([0.95, 0, 0.36]))
    cube = WorldObject("cube", "cube", "blue", np.array([BLOCK] * 3), RigidTransform([0.7, 0, table_top + 0.5 * BLOCK]))
    assert rests_on(cube, table)
    for dz, rests in (
        (0.99 * SUPPORT_TOLERANCE, True),
        (-0.99 * SUPPORT_TOLERANCE, True),
        (1.01 * SUPPORT_TOLERANCE, False),
        (-1.01 * SUPPORT_TOLERANCE, False),
        (-0.04, False),
    ):
        moved = cube.with_pose(RigidTransform(cube.position + [0, 0, dz]))
        assert rests_on(moved, table) is rests, dz
    assert not rests_on(cube.with_pose(RigidTransform([1.4, 0, table_top + 0.025])), table)  # off the edge
    assert not rests_on(cube.with_pose(RigidTransform([0.7, 0.65, table_top + 0.025])), table)


def test_point_to_box_distance_and_completion_time_exactly(make_world):
    box = WorldObject("b", "box", "red", np.array([0.2, 0.4, 0.6]), RigidTransform([1.0, 0, 0]))
    assert point_to_box_distance([1.3, 0.5, 0.0], box) == pytest.approx(np.hypot(0.2, 0.3))
    assert point_to_box_distance([1.0, 0.0, -0.5], box) == pytest.approx(0.2)
    world = _world(make_world)
    speeds = [0.3, 0.3, 0.01, 0.0, 0.0]
    worlds = [
        dataclasses.replace(
            world, time=0.5 * i, robot=dataclasses.replace(world.robot, V_WG=np.array([0, 0, 0, s, 0, 0]))
        )
        for i, s in enumerate(speeds)
    ]
    assert completion_time(worlds) == 1.0
    worlds[-1] = dataclasses.replace(worlds[-1], robot=dataclasses.replace(worlds[-1].robot, holding=None))
    assert completion_time(worlds) == 2.0  # what is held changed at the last sample


# -- exact inference: every node's max-marginal -----------------------------------------------------------


def _joint_scores(root):
    """The table of every joint assignment's total score (one axis per node in tree order, built by
    broadcasting; -inf where a landmark is not the one its PP or SEL candidate is bound to)."""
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
    return total


def _brute_force_max_marginals(root):
    """Per node (tree order): the (n,) best total score with that node fixed to each candidate."""
    total = _joint_scores(root)
    return [total.max(axis=tuple(k for k in range(total.ndim) if k != i)) for i in range(total.ndim)]


def _brute_force_marginals(root, temperature):
    """Per node (tree order): p(node = each candidate) under exp(score / temperature) / Z."""
    scaled = _joint_scores(root) / temperature
    log_z = logsumexp(scaled)
    return [
        np.exp(logsumexp(scaled, axis=tuple(k for k in range(scaled.ndim) if k != i)) - log_z)
        for i in range(scaled.ndim)
    ]


@pytest.mark.parametrize(
    "text", ["put it on the book", "don't pick up the red block", "put it next to the cup", "move slowly to the left"]
)
def test_every_nodes_max_marginal_equals_brute_force(grounder, text, make_world):
    world = make_world(
        [
            ("cup", "cup", "white", (0.7, 0.2)),
            ("red_block", "block", "red", (0.6, -0.05)),
            ("book", "book", "brown", (0.9, 0.05)),
        ],
        holding=None,
    )
    scene = Scene.from_world(world, holding="cup" if "it" in text.split() else None)
    clause = grounder.parse(text).clauses[0]
    root = infer_clause(
        clause, FeatureContext(scene, grounder.seeds, grounder.space), grounder.factors, landmark_beam=None, keep=None
    )
    nodes = list(root.walk())
    assert len(nodes) >= 3  # below the root, too
    expected = _brute_force_max_marginals(
        infer_node(clause, FeatureContext(scene, grounder.seeds, grounder.space), grounder.factors, None, None, None)
    )
    for node, marginal in zip(nodes, expected):
        np.testing.assert_allclose(node.max_marginal, marginal, atol=1e-9, err_msg=node.node.kind)
        assert node.best == int(np.argmax(marginal))  # the MAP assignment, node by node
    # The marginals of the same scores at the default temperature (1) and at another, against the same table.
    for node, marginal in zip(nodes, _brute_force_marginals(root, 1.0)):
        np.testing.assert_allclose(node.marginal, marginal, atol=1e-9, err_msg=node.node.kind)
    root = infer_clause(
        clause,
        FeatureContext(scene, grounder.seeds, grounder.space),
        grounder.factors,
        landmark_beam=None,
        keep=None,
        temperature=0.7,
    )
    expected = _brute_force_marginals(root, 0.7)
    for node, marginal in zip(root.walk(), expected):
        np.testing.assert_allclose(node.marginal, marginal, atol=1e-9, err_msg=node.node.kind)


# -- what the mapper makes of a clause --------------------------------------------------------------------


def _clause(**fields):
    base = dict(
        command=None,
        negated=False,
        object=None,
        alternatives=[],
        reference=None,
        relation=None,
        direction=None,
        perspective=None,
        distance_m=None,
        amount=None,
        speed=None,
        speed_zone=None,
        orientation=None,
        avoid=[],
        cost_parameters=None,
        understood=True,
        probability=0.9,
    )
    return SimpleNamespace(**{**base, **fields})


def _result(*clauses, understood=True):
    return SimpleNamespace(understood=understood, clauses=list(clauses))


@pytest.mark.parametrize(
    "fields, expected",
    [
        (dict(command="pick_up", object="cup"), dict(kind="pick", object="cup")),
        (dict(command="place", reference="table", relation="on"), dict(kind="place", reference="table", relation="on")),
        (dict(command="release"), dict(kind="place")),
        (dict(command="stop", negated=True), dict(kind="stop", negated=True)),
        (dict(command="move", speed="slow"), dict(kind="modify", speed="slow")),
        (
            dict(command="move", speed="slow", relation="near", reference="person"),
            dict(kind="modify", speed="slow", speed_zone="person", reference="person"),
        ),
        (dict(command="move", speed="slow", relation="on", reference="person"), dict(kind="modify", speed_zone=None)),
        (dict(command="move", speed="slow", speed_zone="laptop"), dict(kind="modify", speed_zone="laptop")),
        (
            dict(command="move", direction="left", amount="little"),
            dict(kind="move", direction="left", distance_m=AMOUNT_DISTANCE["little"]),
        ),
        (dict(command="move", direction="left", amount="lot", distance_m=0.3), dict(kind="move", distance_m=0.3)),
        (dict(command="move", reference="table", object="can"), dict(kind="place", reference="table", object="can")),
        (dict(command="move", object="can"), dict(kind="pick", object="can")),
        (dict(command="move"), dict(kind="modify")),
        (dict(command="keep", orientation="upright"), dict(kind="modify", orientation="upright")),
        (dict(command="place", reference="speaker", relation="near"), dict(kind="place", reference=None)),
        (dict(command="place", reference="robot"), dict(kind="place", reference=None)),
        (
            dict(
                command="pick_up", object="a", alternatives=[("b", 0.3), ("c", 0.1)], perspective="speaker", avoid=["d"]
            ),
            dict(kind="pick", alternatives=("b", "c"), perspective="speaker", avoid=("d",)),
        ),
        (dict(command="pick_up", object="a"), dict(perspective="robot", alternatives=(), avoid=(), negated=False)),
    ],
)
def test_each_clause_becomes_the_right_instruction(fields, expected):
    (instruction,) = instructions_from_grounding(_result(_clause(**fields)))
    for name, value in expected.items():
        assert getattr(instruction, name) == value, name


def test_a_clause_that_fits_nothing_makes_the_command_not_understood():
    good = _clause(command="stop")
    assert instructions_from_grounding(None) is None
    assert instructions_from_grounding(_result(good, understood=False)) is None
    assert instructions_from_grounding(_result()) is None
    assert instructions_from_grounding(_result(good, _clause(command="stop", understood=False))) is None
    # An understood clause is acted on however small its raw factor product (not a confidence).
    assert len(instructions_from_grounding(_result(good, _clause(command="stop", probability=1e-6)))) == 2


# -- "don't pick up that one" ----------------------------------------------------------------------------


def _reds(make_world):
    return make_world(
        [
            ("red_1", "block", "red", (0.6, 0.1)),
            ("red_2", "block", "red", (0.7, -0.2)),
            ("red_3", "block", "red", (0.9, 0.25)),
            ("blue", "block", "blue", (0.62, 0.0)),
        ],
        holding=None,
    )


def test_dont_pick_up_that_one_takes_the_next_candidate(make_world):
    world = _reds(make_world)
    state = apply_instructions(
        TaskState.initial(world), [Instruction("pick", object="red_1", alternatives=("red_3", "red_2"))], world
    )
    assert state.current.object == "red_1" and state.candidates == ("red_1", "red_3", "red_2")
    state = apply_instructions(state, [Instruction("pick", negated=True)], world)
    assert state.current.kind == "pick" and state.current.object == "red_3" and state.rejected == ("red_1",)
    np.testing.assert_allclose(state.current.goal[:2], world.object("red_3").position[:2])
    assert state.last_event == "not picking red_1; picking red_3 instead"
    state = apply_instructions(state, [Instruction("pick", negated=True)], world)
    assert state.current.object == "red_2" and state.rejected == ("red_1", "red_3")
    # No candidate left: stop where the hand is.
    state = apply_instructions(state, [Instruction("pick", negated=True)], world)
    assert state.current.kind == "stop" and state.queue == () and state.rejected == ("red_1", "red_3", "red_2")
    np.testing.assert_allclose(state.current.goal, world.robot.gripper_position)
    assert state.last_event == "not picking red_2; no other candidate, stopping"


def test_dont_pick_up_that_one_falls_back_on_the_nearest_object_of_its_colour(make_world):
    world = _reds(make_world)
    state = apply_instructions(TaskState.initial(world), [Instruction("pick", object="red_1")], world)
    state = apply_instructions(state, [Instruction("pick", negated=True)], world)
    # red_2 is 0.32 m from red_1, red_3 0.33 m; the blue block (nearer) is not like it.
    assert state.current.object == "red_2"


def test_dont_pick_up_a_named_object_when_nothing_is_being_picked(make_world):
    world = _reds(make_world)
    state = apply_instructions(TaskState.initial(world), [Instruction("pick", negated=True, object="red_3")], world)
    assert state.rejected == ("red_3",) and state.current.object == "red_1"  # the nearest other red one (0.34 m)
    with pytest.raises(Exception, match="there is no pick to cancel"):
        apply_instructions(TaskState.initial(world), [Instruction("pick", negated=True)], world)


# -- placements that are not beside -------------------------------------------------------------------------


def test_away_from_and_beside_spots(make_world):
    world = _world(make_world)
    red, cube = world.object("red_block"), world.object("cube")
    # "away from": along the line from the robot's base through the reference, 0.25 m by default.
    np.testing.assert_allclose(relative_spot(red, "away_from", None, "robot", world, cube)[:2], RED + [0.25, 0.0])
    np.testing.assert_allclose(relative_spot(red, "away_from", 0.1, "robot", world, cube)[:2], RED + [0.1, 0.0])
    np.testing.assert_allclose(relative_spot(red, "beside", None, "robot", world, cube)[:2], RED - [SIDE_BY_SIDE, 0.0])
    with pytest.raises(Exception, match="cannot place something 'under' an object"):
        relative_spot(red, "under", None, "robot", world, cube)


def test_the_support_under_an_object_is_the_highest_top_face_below_it(make_world):
    world = make_world([("book", "book", "brown", (0.7, 0.0)), ("plate", "plate", "blue", (0.7, 0.4))], holding=None)
    book = world.object("book")
    on_book = WorldObject("cube", "cube", "red", np.array([BLOCK] * 3), RigidTransform([0.7, 0.0, book.top_z + 0.025]))
    world = dataclasses.replace(world, objects=world.objects + (on_book,))
    assert support_under(on_book, world).name == "book"
    assert support_under(world.object("book"), world).name == "table"
    floating = on_book.with_pose(RigidTransform([0.7, 0.0, book.top_z + 0.025 + 0.019]))
    assert support_under(floating, world).name == "book"  # within 2 cm above it
    off_table = on_book.with_pose(RigidTransform([2.0, 0.0, 0.8]))
    with pytest.raises(Exception, match="nothing is under 'cube' to put things on"):
        support_under(off_table, world)


# -- the checks' exact outputs ---------------------------------------------------------------------------


def test_pick_reach_and_place_near_checks_exactly(make_world):
    scenario = LoadScenario(
        data="""
name: t
objects:
  - {name: table, category: table, size: [0.8, 1.2, 0.72], pose: {xyz: [0.95, 0, 0.36]}}
  - {name: cube, category: cube, size: [0.05, 0.05, 0.05], pose: {xyz: [0.7, -0.3, 0.745]}}
expect:
  pick: {object: cube}
  reach: {point: [0.5, 0.0, 1.125], within_m: 0.125}
  collision_free: false
  complete_before_end: false
"""
    )
    world = _world(make_world, holding=None)
    held = dataclasses.replace(world.robot, holding="cube")
    worlds = [
        dataclasses.replace(world, time=0.0),
        dataclasses.replace(world, time=0.5, robot=dataclasses.replace(held, X_WG=RigidTransform([0.5, 0.0, 1.0]))),
        dataclasses.replace(world, time=1.0, robot=held),
    ]
    result = evaluate_expectations(scenario, worlds, {}, collisions=0)
    assert result["checks"] == {
        "pick": {"ok": True, "holding": "cube", "tested": True},
        "reach": {"ok": True, "closest_m": 0.125, "tested": True},  # exactly the tolerance: passes
    }
    worlds[-1] = dataclasses.replace(worlds[-1], robot=dataclasses.replace(held, holding=None))
    assert evaluate_expectations(scenario, worlds, {}, collisions=0)["checks"]["pick"] == {
        "ok": False,
        "holding": None,
        "tested": True,
    }
    far = dataclasses.replace(scenario.expect.reach, within_m=0.1249)
    scenario.expect.reach = far
    assert evaluate_expectations(scenario, worlds, {}, collisions=0)["checks"]["reach"]["ok"] is False

    place = LoadScenario(
        data="""
name: t
objects:
  - {name: table, category: table, size: [0.8, 1.2, 0.72], pose: {xyz: [0.95, 0, 0.36]}}
  - {name: cube, category: cube, size: [0.05, 0.05, 0.05], pose: {xyz: [0.75, -0.25, 0.745]}}
expect: {place: {object: cube, near: [0.75, -0.125, 0.745], within_m: 0.125},
  collision_free: false, complete_before_end: false}
"""
    )
    released = [World.from_scenario(place)]
    checks = evaluate_expectations(place, released, {}, collisions=0)["checks"]
    assert checks == {
        "place": {
            "ok": True,
            "released": True,
            "position": [0.75, -0.25, 0.745],
            "horizontal_distance_m": 0.125,
            "tested": True,
        }
    }
    place.expect.place.within_m = 0.1249
    assert evaluate_expectations(place, released, {}, collisions=0)["checks"]["place"]["ok"] is False


def test_rests_on_at_the_edges_of_its_support():
    support = WorldObject("book", "book", "red", np.array([0.4, 0.2, 0.02]), RigidTransform([1.0, 0.5, 0.01]))
    z = 0.02 + 0.025
    for x, y, inside in (
        (1.2, 0.5, True),
        (0.8, 0.5, True),
        (1.0, 0.6, True),
        (1.0, 0.4, True),
        (1.2001, 0.5, False),
        (1.0, 0.6001, False),
        (0.7, 0.5, False),
        (1.0, 0.35, False),
    ):
        cube = WorldObject("c", "cube", "red", np.array([BLOCK] * 3), RigidTransform([x, y, z]))
        assert rests_on(cube, support) is inside, (x, y)


def test_tilt_is_measured_from_pointing_up(make_world):
    world = _world(make_world)
    for angle in (0.0, 30.0, 150.0, 180.0):
        pose = RigidTransform(RigidTransform().rotation().MakeXRotation(np.radians(angle)), [0.5, 0.0, 0.97])
        tilted = world.with_object_poses({"cube": pose})
        assert tilt_deg(tilted) == pytest.approx(angle, abs=1e-6)  # upside down is 180, not 0


def test_rotation_angles_of_several_samples():
    R = [RigidTransform().rotation().MakeZRotation(a).matrix() for a in (0.0, 0.5, 2.0)]
    np.testing.assert_allclose(terms.rotation_angles(np.array(R)), [0.0, 0.5, 2.0], atol=1e-9)


def test_restricting_a_node_keeps_its_chosen_candidates_whole(grounder, make_world):
    world = make_world([("cup", "cup", "white", (0.7, 0.2)), ("book", "book", "brown", (0.9, 0.05))], holding="cup")
    scene = Scene.from_world(world, holding="cup")
    clause = grounder.parse("put it next to the book").clauses[0]
    root = infer_clause(clause, FeatureContext(scene, grounder.seeds, grounder.space), grounder.factors, None, None)
    node = next(n for n in root.walk() if n.features.bound is not None)
    keep = np.array([0, 2])
    restricted = _restrict(node.features, keep)
    assert restricted.node is node.features.node and restricted.word_ids is node.features.word_ids
    assert restricted.candidates == [node.features.candidates[i] for i in keep]
    np.testing.assert_array_equal(restricted.bound, node.features.bound[keep])
    assert restricted.token_ids == [node.features.token_ids[i] for i in keep]
    np.testing.assert_array_equal(restricted.unary_dense, node.features.unary_dense[keep])
    assert restricted.comparison is node.features.comparison and restricted.object_count == node.features.object_count


# -- more exact values (surviving mutants of the first mutmut run) ----------------------------------------


def test_a_pick_with_a_queued_place_starts_the_place_on_its_support_at_the_grasp(make_world):
    # The book within a top-down hand's reach of the tests' robot (torso_lift 0; at x = 0.8 it is not).
    world = make_world([("cube", "cube", "blue", (0.6, 0.3)), ("book", "book", "brown", (0.7, -0.1))], holding=None)
    state = apply_instructions(
        TaskState.initial(world), [Instruction("place", object="cube", reference="book", relation="on")], world
    )
    assert state.current.kind == "pick" and [t.kind for t in state.queue] == ["place"]
    at_cube = world.with_robot(dataclasses.replace(world.robot, X_WG=RigidTransform(state.current.goal)))
    after = advance_task(state, at_cube)
    assert after.holding == "cube" and after.queue == ()
    place = after.current
    assert place.kind == "place" and place.object == "cube" and place.support == "book"
    book = world.object("book")
    assert place.spot[2] == pytest.approx(book.top_z + 0.5 * BLOCK + PLACE_HEIGHT)
    assert rests_on(world.object("cube").with_pose(RigidTransform(place.spot - [0, 0, PLACE_HEIGHT])), book)
    # The cube hangs from the grasp it was just given: the goal is the spot plus that offset.
    np.testing.assert_allclose(place.goal - place.spot, state.current.goal - world.object("cube").position, atol=1e-12)


def test_stop_events_and_what_they_suspend(make_world):
    world = _world(make_world, velocity=(0.1, 0.0, 0.0))
    place = Task("place", object="cube", support="table", goal=np.array([0.8, 0.2, 0.9]))
    state = dataclasses.replace(TaskState.initial(world), current=place)
    stopped = apply_instructions(state, [Instruction("stop")], world)
    assert stopped.last_event == "stopping"
    again = apply_instructions(stopped, [Instruction("stop")], world)  # a second "stop" keeps the place suspended
    assert again.suspended == place and again.current.kind == "stop"
    resumed = apply_instructions(again, [Instruction("stop", negated=True)], world)
    assert resumed.last_event == "resumed" and resumed.current == place


def test_dont_pick_up_never_falls_back_on_a_table_a_person_or_what_the_fingers_cannot_take(make_world):
    # From the can: the white bowl (150 mm across) is 0.4 m away, the white table's centre 0.56 m,
    # the white person 0.6 m, the cube 0.85 m.
    objects = [("can", "can", "white", (0.6, 0.1)), ("bowl", "bowl", "white", (0.6, -0.3))]
    world = make_world([*objects, ("cube", "cube", "white", (1.2, -0.5))], holding=None)
    person = WorldObject("person", "person", "white", np.array([0.4, 0.4, 1.7]), RigidTransform([0.6, 0.7, 0.85]))
    world = dataclasses.replace(world, objects=world.objects + (person,))
    state = apply_instructions(TaskState.initial(world), [Instruction("pick", object="can")], world)
    state = apply_instructions(state, [Instruction("pick", negated=True)], world)
    assert state.current.object == "cube"  # the bowl, the table and the person are nearer, not graspable


def test_dont_pick_up_the_named_one_while_placing_cancels_nothing_else(make_world):
    world = _reds(make_world)
    place = Task("place", object="red_1", support="table", goal=np.array([0.8, 0.2, 0.9]))
    state = dataclasses.replace(TaskState.initial(world), current=place, candidates=("red_2", "red_3"))
    after = apply_instructions(state, [Instruction("pick", negated=True, object="red_2")], world)
    assert after.rejected == ("red_2",) and after.current.kind == "pick" and after.current.object == "red_3"


def test_the_latent_weights_and_every_speed_zone_relation_reach_the_instruction():
    weights = object()
    (ins,) = instructions_from_grounding(_result(_clause(command="pick_up", object="a", cost_parameters=weights)))
    assert ins.weights is weights
    for relation in ("at", "near", "next_to", "toward"):
        (ins,) = instructions_from_grounding(
            _result(_clause(command="move", speed="slow", relation=relation, reference="p"))
        )
        assert ins.speed_zone == "p", relation
    (ins,) = instructions_from_grounding(_result(_clause(command="move", speed="slow", object="can")))
    assert ins.kind == "pick"  # a speed with an object is not only an attribute


def test_metric_details_exactly(make_world):
    scenario = LoadScenario(data=SCENE_FOR_DETAILS)
    world = _world(make_world, holding=None)
    rest = dataclasses.replace(world.robot, V_WG=np.zeros(6))
    moving = dataclasses.replace(world.robot, V_WG=np.array([0, 0, 0, 0.5, 0, 0]))
    # At rest only at the last sample: complete at the end is not complete before it.
    worlds = [dataclasses.replace(world, time=t, robot=moving) for t in (0.0, 0.5)] + [
        dataclasses.replace(world, time=1.0, robot=rest)
    ]
    result = evaluate_expectations(scenario, worlds, {"table": 0.0625}, collisions=2)
    assert result["checks"]["complete_before_end"] == {"ok": False, "completion_time_s": 1.0, "tested": True}
    assert result["checks"]["collision_free"] == {"ok": False, "collisions": 2, "tested": True}
    assert result["checks"]["avoid"] == {
        "ok": True,
        "closest_m": {"table": 0.0625},
        "tested": True,
    }  # exactly the distance
    assert result["duration_s"] == pytest.approx(0.75)  # from the command at 0.25 s
    # Two samples are enough for a smoothness: 0.5 rad/s gained in 0.5 s on one joint.
    two = [
        dataclasses.replace(world, time=0.0, robot=rest),
        dataclasses.replace(world, time=0.5, robot=dataclasses.replace(rest, v=np.array([0.5] + [0.0] * 6))),
    ]
    assert smoothness_integral(two) == pytest.approx(0.5)
    never_done = evaluate_expectations(
        dataclasses.replace(scenario, language=[]),
        worlds + [dataclasses.replace(world, time=3.0, robot=rest)],
        {},
        collisions=0,
    )
    assert never_done["duration_s"] == pytest.approx(1.0)  # no command: from 0 s
    early = dataclasses.replace(scenario, language=[dataclasses.replace(scenario.language[0], time=2.0)])
    assert (
        evaluate_expectations(early, worlds + [dataclasses.replace(world, time=3.0, robot=rest)], {}, collisions=0)[
            "duration_s"
        ]
        == 0.0
    )  # done before it was said: 0, not negative
    smooth = evaluate_expectations(
        scenario,
        [
            dataclasses.replace(w, robot=dataclasses.replace(w.robot, v=np.full(7, w.time)))
            for w in worlds + [dataclasses.replace(world, time=3.0, robot=rest)]
        ],
        {},
        collisions=0,
    )
    assert smooth["smoothness"] == pytest.approx(
        smoothness_integral(
            [
                dataclasses.replace(w, robot=dataclasses.replace(w.robot, v=np.full(7, w.time)))
                for w in worlds + [dataclasses.replace(world, time=3.0, robot=rest)]
            ]
        )
        / smooth["duration_s"]
    )


SCENE_FOR_DETAILS = """
name: t
duration: 5.0
objects:
  - {name: table, category: table, size: [0.8, 1.2, 0.72], pose: {xyz: [0.95, 0, 0.36]}}
language: [{time: 0.25, text: "stop"}]
expect: {avoid: [table], avoid_distance_m: 0.0625, collision_free: true, complete_before_end: true}
"""


def test_the_local_scores_of_the_map_add_up_to_its_score(grounder, make_world):
    world = make_world([("cup", "cup", "white", (0.7, 0.2)), ("book", "book", "brown", (0.9, 0.05))], holding="cup")
    scene = Scene.from_world(world, holding="cup")
    for text in ("put it next to the book", "put it on the book"):
        root = infer_clause(
            grounder.parse(text).clauses[0],
            FeatureContext(scene, grounder.seeds, grounder.space),
            grounder.factors,
            None,
            None,
        )
        assert sum(n.local_score(n.best) for n in root.walk()) == pytest.approx(float(root.message.max()), abs=1e-9)
    free = dataclasses.replace(root.features, bound=None)
    assert _restrict(free, np.array([0])).bound is None
