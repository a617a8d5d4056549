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
    # The same path both ways: optimised over the whole nominal duration (path_duration_factor 1),
    # without the term that shapes it for the retiming (path_acceleration_weight 0).
    fast_options = PlannerOptions(path_duration_factor=1.0, path_acceleration_weight=0.0)
    fast = MotionPlanner(world, fast_options).plan(world, H, ready_arm, np.zeros(7))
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


@pytest.mark.parametrize("target", [[0.80, 0.15, 0.80], [0.80, -0.25, 0.80]])
def test_a_plan_from_the_tucked_pose_is_retimed_within_the_limits_everywhere(planning_world, target):
    """From the tucked pose the optimised path bends at its knots, where q_ss jumps: Toppra saw one
    side of each and joint 3 went 12% past its acceleration limit there. To the second target
    Drake's Toppra finds no parameterisation of the path (drake#20619), and the arm took the
    optimiser's own 4.6 s; the path reversed is parameterised."""
    from dgg_drake.fetch import TUCKED_ARM_POSITIONS

    world = planning_world()
    planner = MotionPlanner(world, PlannerOptions(approach_speed=None))
    H = CostParameters(position_weight=1.0, target_position=np.array(target))
    result = planner.plan(world, H, TUCKED_ARM_POSITIONS, np.zeros(7))
    assert result.success
    velocity, acceleration = _limit_ratios(planner.model, result.trajectory)
    assert velocity <= 1.0 + 1e-9 and acceleration <= 1.0 + 1e-9
    assert max(velocity, acceleration) >= 0.9  # and it is time-optimal: a limit bounds it
    assert result.duration < 4.0


def test_the_path_acceleration_term_makes_the_retimed_reach_shorter(planning_world):
    """The retiming takes the optimised path's bends at the acceleration limits: spreading them
    (PlannerOptions.path_acceleration_weight) shortens the motion on the same problem."""
    from dgg_drake.fetch import TUCKED_ARM_POSITIONS

    world = planning_world()
    H = CostParameters(position_weight=1.0, target_position=np.array([0.70, 0.30, 0.85]))
    durations = {}
    for weight in (0.0, PlannerOptions().path_acceleration_weight):
        planner = MotionPlanner(world, PlannerOptions(approach_speed=None, path_acceleration_weight=weight))
        result = planner.plan(world, H, TUCKED_ARM_POSITIONS, np.zeros(7))
        assert result.success, result.message
        velocity, acceleration = _limit_ratios(planner.model, result.trajectory)
        assert velocity <= 1.0 + 1e-9 and acceleration <= 1.0 + 1e-9
        durations[weight] = result.duration
    assert durations[PlannerOptions().path_acceleration_weight] < 0.9 * durations[0.0]
