"""Issue 17: an object the hand straddles at the start is excused only while it stays between the fingers.

Its pairs with the hand are within the margin at the start (the fingers around a block just let go
of, or about to be grasped), so the first segment's check excused them, and from random_1 a finger
of move_around_obstacle_guided cut 3 cm into the block. Now such a pair may come no deeper than
min(its distance at the start, 0) + phases.CONTACT_DEEPENING_TOLERANCE: a retreat along the
fingers passes, a sideways motion through the block fails.
"""

from dataclasses import replace

import numpy as np
import pytest
from pydrake.math import RigidTransform
from pydrake.solvers import SolutionResult

from dgg_drake.costs.parameters import CostParameters
from dgg_drake.mapping.goals import grasp_orientation, grasp_position
from dgg_drake.planning.checks import check_solution
from dgg_drake.planning.optimizer import MotionPlanner
from dgg_drake.planning.trajectory import HermiteTrajectory
from dgg_drake.planning.waypoints import WaypointMap
from dgg_drake.world import RobotState, World, WorldObject

Q = np.array([-0.346, -0.808, -0.028, 0.974, 0.009, 1.784, 0.0])  # the gripper down at ~(0.48, -0.17, 0.90)


@pytest.fixture(scope="module")
def at_the_grasp():
    """(planner, world, the configuration with the open fingers around the block)."""
    table = WorldObject("table", "table", "white", np.array([0.8, 1.2, 0.72]), RigidTransform([0.95, 0.0, 0.36]))
    block = WorldObject("block", "block", "green", np.array([0.05, 0.05, 0.05]), RigidTransform([0.6, -0.15, 0.745]))
    world = World(objects=(table, block), robot=RobotState(q=Q, v=np.zeros(7), X_WG=RigidTransform(), torso_lift=0.2))
    planner = MotionPlanner(world)
    R_WG = planner.model.gripper_pose(planner.context, Q).rotation().matrix()
    H = CostParameters(
        collision_weight=3.0,
        position_weight=10.0,
        target_position=grasp_position(block),
        orientation_weight=10.0,
        target_orientation=grasp_orientation(block, R_WG, world),
    )
    reach = planner.plan(world, H, Q)
    assert reach.success, reach.message
    return planner, world, reach.trajectory.positions[-1]


def moved_hand(planner, q, displacement_W, steps=20) -> np.ndarray:
    """q with the gripper moved by displacement_W [m], its orientation kept (resolved rates)."""
    q = np.array(q, dtype=float)
    for _ in range(steps):
        fk = planner.model.kinematics.forward(q[None])
        J = np.vstack([fk.Jv[0], fk.Jw[0]])
        q = q + np.linalg.pinv(J) @ np.r_[np.asarray(displacement_W) / steps, np.zeros(3)]
    return q


def checked(planner, world, q0, q1):
    """The dense check of a 3 s motion from q0 to q1 in its first segment, at rest after it."""
    planner.contexts.configure(world, q0, None, None, planner.options.collision_margin)
    problem = planner._problem(CostParameters(collision_weight=3.0), None, np.eye(3), np.array([0, 0, 1.0]), None)
    knot_times = np.array([0.0, 1.0, 2.0, 3.0])
    problem = replace(problem, checked_start_phase_end=1.0, start_phase_end=1.0)
    trajectory = HermiteTrajectory(knot_times, np.array([q0, q1, q1, q1]), np.zeros((4, 7)))
    x = WaypointMap(knot_times, [0.0], q0, np.zeros(7)).decision_vector(trajectory)
    return check_solution(planner.contexts, problem, knot_times, q0, np.zeros(7), x, SolutionResult.kSolutionFound)


def test_a_finger_may_not_cut_sideways_through_the_block_it_straddles(at_the_grasp):
    planner, world, q0 = at_the_grasp
    assert planner.contexts.straddled_objects(world, q0) == ("block",)
    R_WG = planner.model.gripper_pose(planner.context, q0).rotation().matrix()
    # 9 cm along the fingers' closing axis: a finger passes through the 5 cm block and out.
    q1 = moved_hand(planner, q0, 0.09 * R_WG[:, 1])
    result = checked(planner, world, q0, q1)
    assert result.collides and not result.feasible, result.message
    assert "finger_link_collision|object_block" in result.closest_pair
    assert result.min_clearance < -0.01


def test_a_retreat_along_the_fingers_from_the_block_it_straddles_passes(at_the_grasp):
    planner, world, q0 = at_the_grasp
    R_WG = planner.model.gripper_pose(planner.context, q0).rotation().matrix()
    q1 = moved_hand(planner, q0, -0.08 * R_WG[:, 0])  # x_G points down: 8 cm up
    result = checked(planner, world, q0, q1)
    assert result.feasible, result.message


def test_the_constraints_keep_the_straddled_block_as_a_core_the_hand_slides_out_of(at_the_grasp):
    planner, world, q0 = at_the_grasp
    margin = planner.options.collision_margin
    scene = planner.contexts.configure(world, q0, None, None, margin)
    # Its pairs with the hand are start contacts (phases.phase_times lengthens the start by them) ...
    assert any("finger_link_collision|object_block" in pair for pair in scene.start_contacts)
    start = planner.contexts.constraint["start"]
    R_WG = planner.model.gripper_pose(planner.context, q0).rotation().matrix()

    def block_distance(q) -> float:
        pairs = planner.model.signed_distances(start, q[None], 0.1, with_gradients=False)
        return min(d for name, d in zip(pairs.names, pairs.distances) if "object_block" in name)

    # ... but the start's constraints see the block's core, the margin from the hand at q0: a finger
    # 3 cm sideways is inside it, the hand 8 cm up along the fingers is out of it by the margin.
    assert block_distance(q0) >= margin
    assert block_distance(moved_hand(planner, q0, 0.03 * R_WG[:, 1])) < 0.0
    for fraction in (0.25, 0.5, 1.0):
        assert block_distance(moved_hand(planner, q0, -0.08 * fraction * R_WG[:, 0])) >= margin - 1e-3


def test_the_dense_check_lets_the_hand_touch_the_block_it_grasps_but_not_cut_into_it(at_the_grasp):
    from dgg_drake.planning.model import GRASP_TOUCH

    planner, world, q0 = at_the_grasp
    model = planner.model
    block = world.object("block")
    touching = {}
    for phase in ("approach", "transit"):
        context = model.create_context()
        model.configure(context, world, q0, None, block.position, 0.002, phase=phase)
        pairs = model.signed_distances(context, q0[None], 0.1, with_gradients=False)
        touching[phase] = min(d for name, d in zip(pairs.names, pairs.distances) if "object_block" in name)
    # In the approach phase the grasp target is GRASP_TOUCH smaller (a touch passes), elsewhere not.
    # (at least that much farther from the hand; a little more where the closest feature is an edge)
    assert GRASP_TOUCH - 1e-9 <= touching["approach"] - touching["transit"] <= np.sqrt(3) * GRASP_TOUCH
    assert 0.0 < GRASP_TOUCH <= 0.001
