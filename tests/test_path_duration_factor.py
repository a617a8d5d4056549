"""PlannerOptions.path_duration_factor: a path optimised over a shorter duration retimes faster, and a
shortened plan that fails is made again over the whole nominal duration (MotionPlanner.plan_direct)."""

import dataclasses

import numpy as np
import pytest

from dgg_drake import paths
from dgg_drake.costs.parameters import CostParameters
from dgg_drake.mapping import Instruction, TaskState, apply_instructions
from dgg_drake.planning.optimizer import MotionPlanner, PlannerOptions
from dgg_drake.scenario import LoadScenario
from dgg_drake.world import World

TARGET = np.array([0.90, 0.00, 0.92])  # gripper_link target [m], behind the obstacle box


def test_a_path_optimised_over_a_shorter_duration_is_retimed_to_a_shorter_motion(planning_world, ready_arm):
    world = planning_world()
    H = CostParameters(collision_weight=1.0, position_weight=1.0, target_position=TARGET)
    options = dataclasses.replace(PlannerOptions(), approach_speed=None, path_duration_factor=1.0)
    nominal = MotionPlanner(world, options).plan(world, H, ready_arm)
    short = MotionPlanner(world, dataclasses.replace(options, path_duration_factor=0.6)).plan(world, H, ready_arm)
    assert nominal.success and short.success, (nominal.message, short.message)
    assert short.terminal_position_error <= options.target_tolerance and short.min_clearance > 0
    assert short.duration < 0.95 * nominal.duration


@pytest.mark.parametrize("factor", [0.0, 1.5, float("nan")])
def test_a_path_duration_factor_outside_0_1_is_refused(factor):
    with pytest.raises(ValueError, match="path_duration_factor"):
        PlannerOptions(path_duration_factor=factor)


def test_a_pick_the_shortened_path_cannot_make_is_planned_over_the_whole_duration():
    # From move_can_dont_put_on_book's start the shortened pick swings the upper arm into the head
    # (measured: three failed plans in a row); over the whole nominal duration it goes round.
    world = World.from_scenario(LoadScenario(filename=paths.SCENARIOS_DIR / "move_can_dont_put_on_book.yaml"))
    state = apply_instructions(TaskState.initial(world), [Instruction("pick", object="can")], world)
    obstacles = world.as_obstacle_boxes(None)
    result = MotionPlanner(obstacles, PlannerOptions()).plan(obstacles, state.parameters, np.array(world.robot.q))
    assert result.success, result.message
    assert result.terminal_position_error <= 0.01
