"""The unfold's escape leg: a held object that starts inside the torso is carried straight out of it.

Benchmark seed 2026, episode 0: from the tucked pose holding a 20 cm bottle (the side grasp that
systems.scene_objects.start_grasp gives a tucked gripper, the bottle level and 9 cm into the torso's
box), "place the bottle on the laptop slowly" found no plan: every leg turned the bottle inside the
torso ("collision at t=1.10 s (torso_lift_link_collision|planner_held_object, depth 0.0946 m)").
"""

from __future__ import annotations

import numpy as np
import pytest
from pydrake.math import RigidTransform, RollPitchYaw, RotationMatrix
from test_optimizer import dense_numbers

from dgg_drake.costs.parameters import CostParameters
from dgg_drake.planning.model import PlanningModel
from dgg_drake.planning.optimizer import MotionPlanner, PlannerOptions
from dgg_drake.planning.unfold import ESCAPE_DISTANCE, escape_leg, held_against_robot, plan_through_waypoint
from dgg_drake.systems.scene_objects import start_grasp
from dgg_drake.world import TUCKED_ARM_POSITIONS, RobotState, World, WorldObject

# The table and the laptop of episode 0 (the other objects lie farther away), the benchmark's torso lift.
TABLE = WorldObject(
    "table", "table", "white", np.array([0.7869, 1.0853, 0.6955]), RigidTransform([0.933, -0.0516, 0.3477])
)
BOTTLE = WorldObject("bottle", "bottle", "brown", np.array([0.068, 0.068, 0.1987]), RigidTransform(), shape="cylinder")
# Where the mapper put gripper_link for "on the laptop" in that episode.
TARGET = np.array([0.766, 0.099, 0.823])


@pytest.fixture(scope="module")
def tucked_with_bottle():
    laptop = WorldObject(
        "laptop",
        "laptop",
        "brown",
        np.array([0.3206, 0.2365, 0.0222]),
        RigidTransform(RotationMatrix(RollPitchYaw(0.0, 0.0, np.radians(-35.912))), [0.7909, 0.1611, 0.7066]),
    )
    robot = RobotState(q=TUCKED_ARM_POSITIONS, v=np.zeros(7), X_WG=RigidTransform(), torso_lift=0.2)
    world = World(objects=(TABLE, laptop, BOTTLE), robot=robot)
    model = PlanningModel(world)
    X_WG = model.gripper_pose(model.create_context(), TUCKED_ARM_POSITIONS)
    X_WO = X_WG @ start_grasp(BOTTLE, X_WG)
    world = world.with_object_poses({"bottle": X_WO})
    return world, MotionPlanner(world, PlannerOptions())


def tilt_deg(world, q, holding="bottle"):
    """The held object's angle from world up [deg] at each row of q, in its grasp at q[0]."""
    model = PlanningModel(world)
    context = model.create_context()
    X_WG0 = model.gripper_pose(context, q[0])
    R_GO = X_WG0.rotation().inverse() @ world.object(holding).X_WO.rotation()
    ups = [(model.gripper_pose(context, row).rotation() @ R_GO).matrix()[2, 2] for row in q]
    return np.degrees(np.arccos(np.clip(ups, -1.0, 1.0)))


def test_the_escape_leg_carries_the_bottle_straight_out_of_the_torso(tucked_with_bottle):
    world, planner = tucked_with_bottle
    H = CostParameters(collision_weight=3.0, position_weight=10.0, target_position=TARGET, upvector_weight=100.0)
    q0 = world.robot.q
    assert held_against_robot(planner, world, q0, "bottle")  # the start this is about
    leg = escape_leg(planner, world, H, q0, "bottle")
    assert leg is not None and leg.success, None if leg is None else leg.message
    # Out of the torso for good after the first segment (the planner's own check: no deeper before).
    clearance, _, position_violation, velocity_violation = dense_numbers(world, leg, q0, "bottle", None)
    assert clearance >= 0.0
    assert position_violation <= 1e-6 and velocity_violation <= 1e-6
    model = PlanningModel(world)
    context = model.create_context()
    start, end = (model.gripper_pose(context, q) for q in leg.trajectory.value([0.0, leg.trajectory.duration()]))
    np.testing.assert_allclose(end.translation() - start.translation(), [ESCAPE_DISTANCE, 0, 0], atol=0.005)
    assert np.all(np.abs(leg.trajectory.velocities[-1]) < 1e-9)  # at rest where the rest starts
    # Never tipped further than it starts (+ the checks' 2 deg of slack), and it ends as it started.
    tilts = tilt_deg(world, leg.trajectory.value(np.linspace(0.0, leg.trajectory.duration(), 60)))
    assert np.max(tilts) <= tilts[0] + 2.0 and abs(tilts[-1] - tilts[0]) <= 2.0


def test_from_tucked_holding_the_bottle_the_unfold_reaches_the_laptop_without_a_collision(tucked_with_bottle):
    # Before the escape leg every waypoint's first leg put the bottle 4-10 cm into the torso.
    world, planner = tucked_with_bottle
    H = CostParameters(
        collision_weight=3.0,
        position_weight=10.0,
        target_position=TARGET,
        upvector_weight=100.0,
        target_upvector=[0.0, 0.0, 1.0],
    )
    q0 = world.robot.q
    result = plan_through_waypoint(planner, world, H, q0, "bottle", None)
    assert result.success, result.message
    clearance, error, position_violation, velocity_violation = dense_numbers(world, result, q0, "bottle", TARGET)
    assert clearance >= 0.0 and error <= 0.01
    assert position_violation <= 1e-6 and velocity_violation <= 1e-6


def test_with_no_waypoint_to_try_the_unfold_answers_with_the_direct_plan(tucked_with_bottle, monkeypatch):
    # Seed 2026, episode 85: no waypoint held the object upright and there was no failed direct
    # plan to report, and plan_through_waypoint raised a TypeError mid-simulation.
    from dgg_drake.planning import unfold

    world, planner = tucked_with_bottle
    monkeypatch.setattr(unfold, "_waypoints", lambda *args: iter(()))
    monkeypatch.setattr(unfold, "escape_leg", lambda *args: None)
    H = CostParameters(collision_weight=3.0, position_weight=10.0, target_position=TARGET)
    result = plan_through_waypoint(planner, world, H, world.robot.q, "bottle", None)
    direct = planner.plan_direct(world, H, world.robot.q, np.zeros(7), "bottle", None)
    assert "no waypoint holds the object upright; directly:" in result.message
    assert result.success == direct.success
    np.testing.assert_allclose(result.trajectory.positions, direct.trajectory.positions)
