"""PlannerOptions.path_duration_factor: a path optimised over a shorter duration retimes faster, and a
shortened plan that fails is made again over the whole nominal duration (MotionPlanner.plan_direct)."""

import dataclasses

import numpy as np
import pytest

from dgg_drake.costs.parameters import CostParameters
from dgg_drake.planning.optimizer import MotionPlanner, PlannerOptions

TARGET = np.array([0.90, 0.00, 0.92])  # gripper_link target [m], behind the obstacle box


def test_a_path_optimised_over_a_shorter_duration_is_retimed_to_a_shorter_motion(planning_world, ready_arm):
    world = planning_world()
    H = CostParameters(collision_weight=1.0, position_weight=1.0, target_position=TARGET)
    # Without the path acceleration term, which shapes a plain reach's path whatever its duration.
    options = PlannerOptions(approach_speed=None, path_duration_factor=1.0, path_acceleration_weight=0.0)
    nominal = MotionPlanner(world, options).plan(world, H, ready_arm)
    short = MotionPlanner(world, dataclasses.replace(options, path_duration_factor=0.6)).plan(world, H, ready_arm)
    assert nominal.success and short.success, (nominal.message, short.message)
    assert short.terminal_position_error <= options.target_tolerance and short.min_clearance > 0
    assert short.duration < 0.95 * nominal.duration


@pytest.mark.parametrize("factor", [0.0, 1.5, float("nan")])
def test_a_path_duration_factor_outside_0_1_is_refused(factor):
    with pytest.raises(ValueError, match="path_duration_factor"):
        PlannerOptions(path_duration_factor=factor)


def test_a_shortened_plan_that_fails_is_made_again_over_the_whole_duration(planning_world, ready_arm, monkeypatch):
    world = planning_world()
    H = CostParameters(collision_weight=1.0, position_weight=1.0, target_position=TARGET)
    real, shortened = MotionPlanner._plan_direct, []

    def failing_when_shortened(self, *args):
        result = real(self, *args)
        shortened.append(args[-1])
        return dataclasses.replace(result, success=False, message="made to fail") if args[-1] else result

    monkeypatch.setattr(MotionPlanner, "_plan_direct", failing_when_shortened)
    result = MotionPlanner(world, PlannerOptions()).plan_direct(world, H, ready_arm, np.zeros(7), None, None)
    assert shortened == [True, False] and result.success
    full = MotionPlanner(world, PlannerOptions(path_duration_factor=1.0))
    assert result.duration == pytest.approx(full.plan_direct(world, H, ready_arm, np.zeros(7), None, None).duration)
