"""The optimised path is retimed as fast as the joint limits allow (Drake's Toppra); "slowly" caps it."""

import numpy as np
import pytest

from dgg_drake.costs.parameters import CostParameters
from dgg_drake.planning.optimizer import MotionPlanner, PlannerOptions
from dgg_drake.planning.timing import SLOW_NEAR_DISTANCE, _distance_to_boxes

TARGET = np.array([0.80, 0.15, 0.80])


@pytest.fixture(scope="module")
def plans(planning_world, ready_arm):
    world = planning_world()
    H = CostParameters(position_weight=1.0, target_position=TARGET)
    # The same path both ways: optimised over the whole nominal duration (path_duration_factor 1).
    fast = MotionPlanner(world, PlannerOptions(path_duration_factor=1.0)).plan(world, H, ready_arm, np.zeros(7))
    fixed = MotionPlanner(world, PlannerOptions(time_optimal=False)).plan(world, H, ready_arm, np.zeros(7))
    return fast, fixed


def _limit_ratios(model, trajectory):
    t = np.linspace(0.0, trajectory.duration(), 4000)
    velocity = np.abs(trajectory.derivative(t)) / model.velocity_upper
    acceleration = np.abs(trajectory.second_derivative(t)) / model.acceleration_upper
    return velocity.max(), acceleration.max()


def test_the_retimed_motion_is_faster_within_the_limits_on_the_same_path(plans, planning_world):
    fast, fixed = plans
    assert fast.success and fixed.success
    assert fast.duration < 0.8 * fixed.duration
    model = MotionPlanner(planning_world()).model
    velocity, acceleration = _limit_ratios(model, fast.trajectory)
    assert velocity <= 1.0 and acceleration <= 1.0
    # One of the limits is what bounds it (time-optimal: some joint is near a limit).
    assert max(velocity, acceleration) >= 0.8
    # The same path: every retimed configuration lies on the optimised one (to 1 mrad).
    dense = fixed.trajectory.value(np.linspace(0.0, fixed.duration, 6000))
    fast_q = fast.trajectory.value(np.linspace(0.0, fast.duration, 300))
    gaps = [np.min(np.linalg.norm(dense - q, axis=1)) for q in fast_q]
    assert max(gaps) < 1e-3
    # Ends at rest at the target.
    end = fast.trajectory.value(fast.duration)
    assert np.allclose(fast.trajectory.derivative(fast.duration), 0.0)
    p_end = model.gripper_pose(model.create_context(), end).translation()
    assert np.linalg.norm(p_end - TARGET) <= 0.01


def test_slowly_caps_the_gripper_speed_and_a_moving_start_keeps_its_velocity(planning_world, ready_arm):
    world = planning_world()
    planner = MotionPlanner(world)
    slow = CostParameters(position_weight=1.0, target_position=TARGET, speed_weight=1.0, max_speed=0.08)
    result = planner.plan(world, slow, ready_arm, np.zeros(7))
    assert result.success
    trajectory = result.trajectory
    t = np.linspace(0.0, trajectory.duration(), 1000)
    samples = planner.model.kinematics.forward(trajectory.value(t))
    speeds = np.linalg.norm(samples.translational_velocity(trajectory.derivative(t)), axis=1)
    # "Slowly" is about the task: the cap holds near the objects, not far from everything.
    near = _distance_to_boxes(samples.p_WG, world.objects) <= SLOW_NEAR_DISTANCE
    assert near[-1] and near.sum() > 100
    assert speeds[near].max() <= 0.08
    assert speeds.max() >= 0.06  # not slower than asked
    # A replan from the middle of a motion starts with the velocity the arm has there.
    H = CostParameters(position_weight=1.0, target_position=np.array([0.70, -0.40, 0.85]))
    q_mid, v_mid = trajectory.value(0.4 * trajectory.duration()), trajectory.derivative(0.4 * trajectory.duration())
    replan = planner.plan(world, H, q_mid, v_mid)
    assert replan.success
    np.testing.assert_allclose(replan.trajectory.value(0.0), q_mid, atol=1e-9)
    np.testing.assert_allclose(replan.trajectory.derivative(0.0), v_mid, atol=1e-9)
