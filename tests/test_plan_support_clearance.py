"""Issues 12 and 14: no link touches a support, and the dense check finds a touch between its samples.

The constraints lowered a support under the target by the whole margin, so a plan could end with
a link resting on it: placing the held cube from tucked ended with gripper_link at +2.9e-9 m from
the table at the dense check's samples and 4.5 um into it between two. A support is now lowered by
the margin less model.SUPPORT_CLEARANCE, and the dense check searches each dip down to its bottom.
"""

import numpy as np
import pytest
from pydrake.math import RigidTransform
from pydrake.solvers import SolutionResult

from dgg_drake.costs.parameters import CostParameters
from dgg_drake.planning import checks
from dgg_drake.planning.model import SUPPORT_CLEARANCE, PlanningModel
from dgg_drake.planning.optimizer import MotionPlanner
from dgg_drake.planning.trajectory import HermiteTrajectory
from dgg_drake.planning.waypoints import WaypointMap
from dgg_drake.world import RobotState, World, WorldObject

# The gripper points down at ~(0.48, -0.17, 0.90), the arm 4 cm from the head.
Q = np.array([-0.346, -0.808, -0.028, 0.974, 0.009, 1.784, 0.0])
SHOULDER_LIFT = np.eye(7)[1]


def table_world(top: float) -> World:
    table = WorldObject("table", "table", "white", np.array([0.8, 1.2, top]), RigidTransform([0.95, 0.0, 0.5 * top]))
    return World(objects=(table,), robot=RobotState(q=Q, v=np.zeros(7), X_WG=RigidTransform(), torso_lift=0.2))


def table_distances(model, context, q) -> np.ndarray:
    """(m,) the least distance [m] of any link to the table at each row of q."""
    pairs = model.signed_distances(context, q, 1.0, with_gradients=False)
    least = np.full(len(q), np.inf)
    for row, name, distance in zip(pairs.sample_index, pairs.names, pairs.distances):
        if "object_table" in name:
            least[row] = min(least[row], distance)
    return least


def test_a_touch_between_the_dense_checks_samples_is_found_at_its_depth(monkeypatch):
    # The hand dips towards the table and back up (at rest at the bottom, 1.26 s in, which lies
    # between the check's samples): the table is raised until a fingertip goes 1.5 um into it.
    knot_times = np.array([0.0, 1.26, 2.5])
    trajectory = HermiteTrajectory(knot_times, np.array([Q, Q + 0.2 * SHOULDER_LIFT, Q]), np.zeros((3, 7)))
    times = np.linspace(1.2, 1.32, 4001)  # around the bottom, 3e-5 s apart
    low = table_world(0.5)
    model = PlanningModel(low)
    context = model.create_context()
    model.configure(context, low, Q, None)
    top = 0.5 + table_distances(model, context, trajectory.value(times)).min() + 1.5e-6

    world = table_world(top)
    planner = MotionPlanner(world)
    planner.contexts.configure(world, Q, None, None, planner.options.collision_margin)
    problem = planner._problem(CostParameters(collision_weight=3.0), None, np.eye(3), np.array([0, 0, 1.0]), None)
    x = WaypointMap(knot_times, [0.0], Q, np.zeros(7)).decision_vector(trajectory)

    def check():
        return checks.check_solution(
            planner.contexts, problem, knot_times, Q, np.zeros(7), x, SolutionResult.kSolutionFound
        )

    truth = table_distances(planner.model, planner.contexts.check["transit"], trajectory.value(times)).min()
    assert truth == pytest.approx(-1.5e-6, abs=1e-8)
    found = check()
    assert found.collides and not found.feasible
    assert "finger_link_collision|object_table" in found.closest_pair
    assert found.min_clearance == pytest.approx(truth, abs=1e-8)
    # The check's samples alone (each dip's search left out) see the fingertip above the table.
    monkeypatch.setattr(
        checks, "_bottom_of_dip", lambda contexts, trajectory, problem, low, high, horizon: (low, 1.0, "")
    )
    sampled = check()
    assert sampled.feasible and sampled.min_clearance > 0.0


HAND_LINKS = ("wrist_roll_link", "gripper_link", "l_gripper_finger_link", "r_gripper_finger_link")


def link_table_distances(model, context, q, hand: bool) -> np.ndarray:
    """(m,) the least distance [m] of the hand's links (or of every other link) to the table, or to
    the lowered copy that stands in for it, at each row of q."""
    pairs = model.signed_distances(context, q, 1.0, with_gradients=False)
    least = np.full(len(q), np.inf)
    for row, name, distance in zip(pairs.sample_index, pairs.names, pairs.distances):
        if ("object_table" in name or "planner_lowered_support" in name) and any(
            f"::{link}_" in name for link in HAND_LINKS
        ) == hand:
            least[row] = min(least[row], distance)
    return least


def test_the_constraints_keep_the_hand_the_support_clearance_and_the_arm_the_margin_from_the_table():
    # A place's approach: the table under the target is lowered for the hand, whose constraints keep
    # the margin from it; that is SUPPORT_CLEARANCE from the real top. The rest of the arm sees the
    # real table, so its constraints keep the whole margin (issue 11: the planner's margin applies to
    # every link except the hand at a grasp or a release).
    world = table_world(0.72)
    model = PlanningModel(world)
    margin = 0.015
    lowered, real = model.create_context(), model.create_context()
    target = model.gripper_pose(real, Q).translation() - np.array([0.0, 0.0, 0.1])  # 8 cm above the table
    scene = model.configure(lowered, world, Q, None, target, margin, phase="approach", support_allowance=margin)
    model.configure(real, world, Q, None, target, margin, phase="approach")
    assert scene.lowered_supports == ("table",)
    assert 0.0 < SUPPORT_CLEARANCE < margin
    q = np.array([Q + d * SHOULDER_LIFT for d in np.linspace(0.0, 0.2, 5)])
    # Where the hand's constraint is active (margin from the lowered top), the real top is this far.
    hand = link_table_distances(model, real, q, hand=True) - (
        link_table_distances(model, lowered, q, hand=True) - margin
    )
    assert np.allclose(hand, SUPPORT_CLEARANCE, atol=1e-9)
    arm_lowered, arm_real = (link_table_distances(model, c, q, hand=False) for c in (lowered, real))
    assert np.all(np.isfinite(arm_real)) and np.allclose(arm_lowered, arm_real, atol=1e-12)
