"""A replan takes effect after its planning latency; meanwhile the arm follows the old plan."""

import numpy as np
import pytest
from pydrake.common.value import Value
from pydrake.systems.analysis import Simulator
from pydrake.systems.framework import DiagramBuilder
from pydrake.systems.primitives import ConstantValueSource
from test_trajectory_optimizer_system import TARGET_A, TARGET_B, CommandSchedule, reach

from dgg_drake.planning.model import PlanningModel
from dgg_drake.systems.trajectory_optimizer import TrajectoryOptimizer

LATENCY = 0.4
SECOND_REQUEST = 1.0


@pytest.fixture(scope="module")
def run(planning_world):
    world = planning_world()
    builder = DiagramBuilder()
    optimizer = builder.AddNamedSystem("trajectory_optimizer", TrajectoryOptimizer(world, planning_latency=LATENCY))
    commands = builder.AddSystem(
        CommandSchedule([(0.0, reach(1, TARGET_A)), (SECOND_REQUEST, reach(2, TARGET_B, 1.0))])
    )
    world_source = builder.AddSystem(ConstantValueSource(Value(world)))
    builder.Connect(commands.get_output_port(), optimizer.GetInputPort("cost_parameters"))
    builder.Connect(world_source.get_output_port(), optimizer.GetInputPort("world_state"))
    diagram = builder.Build()
    simulator = Simulator(diagram)
    simulator.Initialize()

    def outputs():
        context = optimizer.GetMyContextFromRoot(simulator.get_context())
        return (
            optimizer.GetOutputPort("trajectory").Eval(context).Clone(),
            optimizer.GetOutputPort("plan_report").Eval(context),
        )

    simulator.AdvanceTo(SECOND_REQUEST - 0.05)
    first, first_report = outputs()
    simulator.AdvanceTo(SECOND_REQUEST + 0.05)
    second, second_report = outputs()
    return PlanningModel(world), first, first_report, second, second_report


def test_each_plan_takes_effect_its_latency_after_the_request(run):
    _, _, first_report, _, second_report = run
    assert first_report.success and second_report.success
    for report in (first_report, second_report):
        assert report.effective_time == pytest.approx(report.time + LATENCY)
    assert SECOND_REQUEST <= second_report.time < SECOND_REQUEST + 0.01


def test_the_arm_follows_the_old_plan_until_the_switch_and_the_new_one_after(run):
    model, first, _, second, second_report = run
    switch = second_report.effective_time
    # From the request (the optimiser's tick; the spliced plan drops what lies before it) until the
    # switch the new output is the old plan, moving (not a stop, not a jump).
    before = np.linspace(second_report.time, switch, 9)
    old = np.hstack([first.value(t) for t in before])
    new = np.hstack([second.value(t) for t in before])
    np.testing.assert_allclose(new, old, atol=1e-9)
    assert np.linalg.norm(first.EvalDerivative(switch, 1)) > 0.05
    # Continuous in position and velocity at the switch.
    epsilon = 1e-6
    for order, tolerance in ((0, 1e-5), (1, 1e-3)):
        left = second.EvalDerivative(switch - epsilon, order).ravel()
        right = second.EvalDerivative(switch + epsilon, order).ravel()
        np.testing.assert_allclose(left, right, atol=tolerance)
    # And the new plan reaches the new target.
    end = second.value(second.end_time()).ravel()
    p_end = model.gripper_pose(model.create_context(), end).translation()
    assert np.linalg.norm(p_end - TARGET_B) <= 0.01
    p_old_end = model.gripper_pose(model.create_context(), first.value(first.end_time()).ravel()).translation()
    assert np.linalg.norm(p_old_end - TARGET_A) <= 0.01
