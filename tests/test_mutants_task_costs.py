"""Exact cost parameters H of each task (dgg_drake.mapping.task_costs.cost_parameters_for) where mutmut
found mutants alive (docs/evaluation.md, Mutation testing): the default weights and which spoken weights
override them, a stop, a pick's grasp orientation, "slowly", a speed zone around a tall person, and the
repulsion of refused places."""

import dataclasses

import numpy as np
import pytest
from pydrake.common.eigen_geometry import Quaternion
from pydrake.math import RigidTransform, RotationMatrix

from dgg_drake.costs.parameters import CostParameters
from dgg_drake.mapping import Task, TaskState, grasp_orientation, grasp_position, repulsion_points
from dgg_drake.mapping.task_costs import (
    DEFAULT_WEIGHTS,
    GRASP_ORIENTATION_WEIGHT,
    REPULSION_CONSTANT,
    REPULSION_WEIGHT,
    SPEED_OF,
    SPEED_ZONE_RADIUS,
    UPRIGHT_WEIGHT,
    cost_parameters_for,
)
from dgg_drake.world import WorldObject

GOAL = np.array([0.5, 0.1, 1.0])


def _h(world, task, **state_fields):
    return cost_parameters_for(dataclasses.replace(TaskState.initial(world), current=task, **state_fields), world)


def _world(make_world):
    return make_world([("cube", "cube", "blue", (0.6, 0.3)), ("laptop", "laptop", "black", (0.8, -0.3))])


def test_a_move_with_the_default_weights(make_world):
    world = _world(make_world)
    h = _h(world, Task("move", goal=GOAL))
    expected = CostParameters(
        collision_weight=3.0,
        smoothness_weight=1.0,
        position_weight=10.0,
        target_position=GOAL,
        upvector_weight=30.0,
        target_upvector=[0.0, 0.0, 1.0],
        max_speed=SPEED_OF["normal"],
        repulsion_constant=REPULSION_CONSTANT,
    )
    assert h == expected
    assert h.speed_weight == 0.0 and h.repulsion_weight == 0.0 and h.repulsion_sources.shape == (0, 3)
    assert h.orientation_weight == 0.0 and h.speed_zone_radius == 0.0
    assert _h(world, None) is None and _h(world, Task("place", object="cube", support="table")) is None


@pytest.mark.parametrize(
    "spoken, expected",
    [
        # (collision, smoothness, position, upvector) spoken -> in H: collision and up-vector never below
        # the defaults; smoothness and position as spoken when positive, else the defaults.
        ((0.0, 0.0, 0.0, 0.0), (3.0, 1.0, 10.0, 30.0)),
        ((5.0, 0.5, 0.5, 50.0), (5.0, 0.5, 0.5, 50.0)),
        ((1.0, 2.0, 20.0, 10.0), (3.0, 2.0, 20.0, 30.0)),
    ],
)
def test_spoken_weights_override_the_defaults_only_where_they_should(make_world, spoken, expected):
    world = _world(make_world)
    weights = CostParameters(
        collision_weight=spoken[0], smoothness_weight=spoken[1], position_weight=spoken[2], upvector_weight=spoken[3]
    )
    h = _h(world, Task("move", goal=GOAL), weights=weights)
    assert (h.collision_weight, h.smoothness_weight, h.position_weight, h.upvector_weight) == expected
    assert _h(world, Task("move", goal=GOAL), weights=weights, upright=True).upvector_weight == max(
        expected[3], UPRIGHT_WEIGHT
    )


def test_a_stop_is_three_times_as_smooth_and_turns_the_hand_only_to_keep_it_upright(make_world):
    world = _world(make_world)
    weights = dataclasses.replace(DEFAULT_WEIGHTS, smoothness_weight=2.0)
    stop = _h(world, Task("stop", goal=GOAL), weights=weights)
    assert stop.smoothness_weight == 6.0 and stop.upvector_weight == 0.0 and stop.position_weight == 10.0
    upright = _h(world, Task("stop", goal=GOAL), weights=weights, upright=True)
    assert upright.smoothness_weight == 6.0 and upright.upvector_weight == UPRIGHT_WEIGHT


def test_a_pick_turns_the_fingers_to_the_grasped_faces(make_world):
    world = _world(make_world)
    cube = world.object("cube")
    h = _h(world, Task("pick", object="cube", goal=grasp_position(cube)))
    assert h.orientation_weight == GRASP_ORIENTATION_WEIGHT
    np.testing.assert_allclose(h.target_orientation, grasp_orientation(cube, world.robot.X_WG.rotation().matrix()))
    spoken = dataclasses.replace(DEFAULT_WEIGHTS, orientation_weight=25.0)
    assert _h(world, Task("pick", object="cube", goal=grasp_position(cube)), weights=spoken).orientation_weight == 25.0
    assert _h(world, Task("move", goal=GOAL), weights=spoken).orientation_weight == 0.0  # only a pick turns


def test_a_pick_comes_in_top_down_with_its_fingers_where_they_have_room(make_world):
    # The scene of pick_blue_next_to_plate_in_clutter: a plate 5 mm beside the block. The hand now
    # closes along the world's y (make_world's gripper is not turned), which would put a finger over
    # the plate: the pick turns a quarter, to close along x.
    world = make_world([("blue_3", "block", "blue", (0.82, -0.08)), ("plate", "plate", "blue", (0.84, -0.22))])
    block = world.object("blue_3")
    h = _h(world, Task("pick", object="blue_3", goal=grasp_position(block)))
    R_WG = RotationMatrix(Quaternion(h.target_orientation)).matrix()
    np.testing.assert_allclose(R_WG[:, 1], [1.0, 0.0, 0.0], atol=1e-12)  # the closing axis
    np.testing.assert_allclose(R_WG[:, 0], [0.0, 0.0, -1.0], atol=1e-12)  # pointing down
    alone = RotationMatrix(Quaternion(grasp_orientation(block, world.robot.X_WG.rotation().matrix()))).matrix()
    np.testing.assert_allclose(alone[:, 1], [0.0, 1.0, 0.0], atol=1e-12)  # without the plate: along y
    # ... and with the up-vector weight of "upright" (a move keeps the default 30).
    assert h.upvector_weight == UPRIGHT_WEIGHT == 100.0
    assert _h(world, Task("move", goal=GOAL)).upvector_weight == 30.0


def test_slowly_everywhere_and_slowly_near_a_tall_person(make_world):
    world = _world(make_world)
    slow = _h(world, Task("move", goal=GOAL), speed="slow")
    assert slow.max_speed == SPEED_OF["slow"] and slow.speed_weight == 10.0 and slow.speed_zone_radius == 0.0
    np.testing.assert_array_equal(slow.target_velocity, np.zeros(3))
    person = WorldObject("person", "person", "white", np.array([0.4, 0.3, 1.7]), RigidTransform([1.6, 0.0, 0.85]))
    world = dataclasses.replace(world, objects=world.objects + (person,))
    zone = _h(world, Task("move", goal=GOAL), speed_zone="person")
    # The zone's radius grows with the person's footprint (40 cm wide), not with their height.
    assert zone.speed_zone_radius == pytest.approx(SPEED_ZONE_RADIUS + 0.2)
    np.testing.assert_array_equal(zone.speed_zone_center, person.position)
    assert zone.max_speed == SPEED_OF["slow"] and zone.speed_weight == 10.0
    heavy = dataclasses.replace(DEFAULT_WEIGHTS, speed_weight=40.0)
    assert _h(world, Task("move", goal=GOAL), speed_zone="person", weights=heavy).speed_weight == 40.0


def test_refused_places_and_kept_away_objects_repel_with_the_spoken_constant(make_world):
    world = _world(make_world)
    refused = np.array([[0.7, 0.2, 0.75], GOAL])  # the second is the goal itself: not a source
    h = _h(world, Task("move", goal=GOAL), repulsion_sources=refused, keep_away=("laptop",))
    np.testing.assert_array_equal(h.repulsion_sources, [refused[0], *repulsion_points(world.object("laptop"))])
    assert h.repulsion_weight == REPULSION_WEIGHT and h.repulsion_constant == REPULSION_CONSTANT
    spoken = dataclasses.replace(DEFAULT_WEIGHTS, repulsion_weight=50.0, repulsion_constant=4.0)
    h = _h(world, Task("move", goal=GOAL), repulsion_sources=refused, weights=spoken)
    assert h.repulsion_weight == 50.0 and h.repulsion_constant == 4.0
    # However small the spoken weight, its constant is used (the weight is raised to the minimum).
    light = dataclasses.replace(DEFAULT_WEIGHTS, repulsion_weight=0.5, repulsion_constant=4.0)
    h = _h(world, Task("move", goal=GOAL), repulsion_sources=refused, weights=light)
    assert h.repulsion_weight == REPULSION_WEIGHT and h.repulsion_constant == 4.0
    # A spoken constant without a spoken repulsion weight is not used.
    unweighted = dataclasses.replace(DEFAULT_WEIGHTS, repulsion_constant=4.0)
    assert _h(world, Task("move", goal=GOAL), weights=unweighted).repulsion_constant == REPULSION_CONSTANT
