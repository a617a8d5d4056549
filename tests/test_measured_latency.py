"""With the planning latency measured, a plan that comes too late for the state it started from is
made again from further ahead, but an arm standing still takes the late plan from where it stands,
when it is ready."""

import numpy as np
import pytest
from pydrake.common.value import Value
from pydrake.systems.analysis import Simulator
from pydrake.systems.framework import DiagramBuilder
from pydrake.systems.primitives import ConstantValueSource
from test_trajectory_optimizer_system import TARGET_A, TARGET_B, CommandSchedule, reach

from dgg_drake.planning.trajectory import HermiteTrajectory, stands_still
from dgg_drake.systems.trajectory_optimizer import TrajectoryOptimizer

# Far below any plan's wall time, so that every first attempt is late.
TINY_ESTIMATE = 1e-4
SECOND_REQUEST = 0.5


def test_stands_still_between_rests_and_after_the_end():
    q = np.array([[0.0, 0.0], [1.0, 0.5], [1.0, 0.5], [2.0, 0.0]])
    v = np.array([[0.0, 0.0], [0.0, 0.0], [0.0, 0.0], [0.0, 0.0]])
    trajectory = HermiteTrajectory(np.array([0.0, 1.0, 2.0, 3.0]), q, v)
    assert stands_still(None, 0.0, 5.0)
    assert stands_still(trajectory, 1.0, 2.0)  # at rest at one configuration from 1 s to 2 s
    assert stands_still(trajectory, 1.2, 1.8)
    assert stands_still(trajectory, 3.0, 9.0)  # after the end it holds the last knot
    assert not stands_still(trajectory, 0.5, 1.5)  # moving until 1 s
    assert not stands_still(trajectory, 1.5, 2.5)  # moving again from 2 s
    assert not stands_still(trajectory, 2.5, 9.0)


@pytest.fixture(scope="module")
def reports(planning_world):
    world = planning_world()
    builder = DiagramBuilder()
    optimizer = builder.AddNamedSystem(
        "trajectory_optimizer", TrajectoryOptimizer(world, initial_latency_estimate=TINY_ESTIMATE)
    )
    commands = builder.AddSystem(
        CommandSchedule([(0.0, reach(1, TARGET_A)), (SECOND_REQUEST, reach(2, TARGET_B, SECOND_REQUEST))])
    )
    world_source = builder.AddSystem(ConstantValueSource(Value(world)))
    builder.Connect(commands.get_output_port(), optimizer.GetInputPort("cost_parameters"))
    builder.Connect(world_source.get_output_port(), optimizer.GetInputPort("world_state"))
    simulator = Simulator(builder.Build())
    simulator.Initialize()
    context = optimizer.GetMyContextFromRoot(simulator.get_context())
    simulator.AdvanceTo(SECOND_REQUEST - 0.05)
    first = optimizer.GetOutputPort("plan_report").Eval(context)
    first_trajectory = optimizer.GetOutputPort("trajectory").Eval(context).Clone()
    simulator.AdvanceTo(SECOND_REQUEST + 0.05)
    return first, first_trajectory, optimizer.GetOutputPort("plan_report").Eval(context)


def test_a_late_plan_from_rest_is_planned_once_and_takes_effect_when_ready(reports):
    first, _, _ = reports
    assert first.success and first.attempts == 1
    assert first.planning_ms > 1e3 * TINY_ESTIMATE
    assert first.effective_time == pytest.approx(first.time + first.planning_ms / 1e3, abs=1e-3)


def test_no_plan_takes_effect_before_it_is_ready(reports):
    first, first_trajectory, second = reports
    # The second request comes while the first plan moves the arm: it starts from the state
    # predicted for its switch, which lies after its planning time (the estimate grew to 1.25 x
    # the first plan's, or the plan was made again from further ahead).
    assert np.linalg.norm(first_trajectory.EvalDerivative(SECOND_REQUEST, 1)) > 0.05
    for report in (first, second):
        assert report.success
        assert report.effective_time >= report.time + report.planning_ms / 1e3 - 1e-6
