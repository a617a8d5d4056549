"""PlannerOptions.path_duration_factor: a path optimised over a shorter duration retimes faster."""

import dataclasses

import numpy as np
import pytest

from dgg_drake.costs.parameters import CostParameters
from dgg_drake.planning.optimizer import MotionPlanner, PlannerOptions

TARGET = np.array([0.90, 0.00, 0.92])  # gripper_link target [m], behind the obstacle box


def test_a_path_optimised_over_a_shorter_duration_is_retimed_to_a_shorter_motion(planning_world, ready_arm):
    world = planning_world()
    H = CostParameters(collision_weight=1.0, position_weight=1.0, target_position=TARGET)
    options = dataclasses.replace(PlannerOptions(), approach_speed=None)
    nominal = MotionPlanner(world, options).plan(world, H, ready_arm)
    short = MotionPlanner(world, dataclasses.replace(options, path_duration_factor=0.6)).plan(world, H, ready_arm)
    assert nominal.success and short.success, (nominal.message, short.message)
    assert short.terminal_position_error <= options.target_tolerance and short.min_clearance > 0
    assert short.duration < 0.95 * nominal.duration


@pytest.mark.parametrize("factor", [0.0, 1.5, float("nan")])
def test_a_path_duration_factor_outside_0_1_is_refused(factor):
    with pytest.raises(ValueError, match="path_duration_factor"):
        PlannerOptions(path_duration_factor=factor)
