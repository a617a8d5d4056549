"""The path is optimised over a shortened duration before its time-optimal retiming
(PlannerOptions.path_duration_factor), and a shortened plan that fails is made again over the
whole nominal duration (MotionPlanner.plan_direct)."""

import dataclasses

import numpy as np
import pytest
from test_optimizer import READY, TARGET, make_world

from dgg_drake import paths
from dgg_drake.costs.parameters import CostParameters
from dgg_drake.mapping import Instruction, TaskState, apply_instructions
from dgg_drake.planning.optimizer import MotionPlanner, PlannerOptions
from dgg_drake.scenario import LoadScenario
from dgg_drake.world import World


def test_the_shortened_path_retimes_to_a_shorter_motion():
    world = make_world()
    H = CostParameters(position_weight=1.0, target_position=TARGET)
    durations = []
    for factor in (1.0, 0.6):
        options = dataclasses.replace(PlannerOptions(), approach_speed=None, path_duration_factor=factor)
        result = MotionPlanner(world, options).plan(world, H, READY)
        assert result.success, result.message
        durations.append(result.duration)
    assert durations[1] < 0.9 * durations[0], durations


@pytest.mark.parametrize("name", ["move_can_dont_put_on_book"])
def test_a_pick_the_shortened_path_cannot_make_is_planned_over_the_whole_duration(name):
    # From this scenario's start the shortened pick swings the upper arm into the head (measured:
    # three failed plans in a row); over the whole nominal duration it goes round.
    world = World.from_scenario(LoadScenario(filename=paths.SCENARIOS_DIR / f"{name}.yaml"))
    state = apply_instructions(TaskState.initial(world), [Instruction("pick", object="can")], world)
    planner = MotionPlanner(world.as_obstacle_boxes(None), PlannerOptions())
    result = planner.plan(world.as_obstacle_boxes(None), state.parameters, np.array(world.robot.q))
    assert result.success, result.message
    assert result.terminal_position_error <= 0.01
