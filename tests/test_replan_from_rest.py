"""A replan that fails or leans from the predicted state is planned again from the running plan's
next rest (TrajectoryOptimizer._plan_from_next_rest), and next_rest finds that rest."""

import dataclasses

import numpy as np
import pytest
from pydrake.common.value import Value
from pydrake.systems.analysis import Simulator
from pydrake.systems.framework import DiagramBuilder
from pydrake.systems.primitives import ConstantValueSource
from test_trajectory_optimizer_system import TARGET_A, TARGET_B, CommandSchedule, reach

from dgg_drake import paths
from dgg_drake.planning.optimizer import PlannerOptions
from dgg_drake.planning.trajectory import HermiteTrajectory, next_rest
from dgg_drake.scenario import LoadScenario
from dgg_drake.simulation import RunScenario
from dgg_drake.systems.trajectory_optimizer import TrajectoryOptimizer
from dgg_drake.world import TUCKED_ARM_POSITIONS

LATENCY = 1.75
"""The default scenario's "don't put it there" (said at 2.5 s) is then planned from 4.26 s, 0.17 s
before the unfold waypoint's rest: before the replan from the rest, the hand dropped to 0.35 m
(below the table's top at 0.72 m) and swung back up (since the ninth session's spots keep the hand
within a top-down reach, the plan from 4.26 s succeeds there too)."""


def test_next_rest_is_the_first_inner_knot_at_rest_after_the_time():
    times = [0.0, 1.0, 2.0, 3.0, 4.0]
    positions = np.arange(10.0).reshape(5, 2)
    velocities = np.array([[0, 0], [1, 0], [0, 0], [0, 2e-6], [0, 0]], dtype=float)
    trajectory = HermiteTrajectory(times, positions, velocities)
    assert next_rest(trajectory, 0.0) == 2.0  # the start is not after 0; the knot at 1 s moves
    assert next_rest(trajectory, 1.5) == 2.0
    # 2e-6 is moving; the end is a rest only when asked for.
    assert next_rest(trajectory, 2.0) is None
    assert next_rest(trajectory, 2.0, include_end=True) == 4.0


def _optimizer_run(world, schedule, until, fail_from_moving_states=False):
    """The optimizer alone (planning latency 0.3 s, through the unfold waypoint from tucked) until
    `until` [s]; with `fail_from_moving_states` every plan from a moving start fails."""
    builder = DiagramBuilder()
    options = PlannerOptions(direct_first_for_empty_hand=False)
    optimizer = builder.AddSystem(TrajectoryOptimizer(world, options, planning_latency=0.3))
    if fail_from_moving_states:
        plan = optimizer.planner.plan

        def failing_when_moving(world, H, q0, v0=None, *args, **kwargs):
            result = plan(world, H, q0, v0, *args, **kwargs)
            moving = v0 is not None and np.max(np.abs(v0)) > 1e-3
            return dataclasses.replace(result, success=False, message="made to fail") if moving else result

        optimizer.planner.plan = failing_when_moving
    commands = builder.AddSystem(CommandSchedule(schedule))
    source = builder.AddSystem(ConstantValueSource(Value(world)))
    builder.Connect(commands.get_output_port(), optimizer.GetInputPort("cost_parameters"))
    builder.Connect(source.get_output_port(), optimizer.GetInputPort("world_state"))
    simulator = Simulator(builder.Build())
    simulator.AdvanceTo(until)
    context = optimizer.GetMyContextFromRoot(simulator.get_context())
    return context.get_abstract_state(0).get_value()


def test_a_replan_that_fails_from_the_moving_state_takes_effect_from_the_next_rest(planning_world):
    world = planning_world()
    world = world.with_robot(dataclasses.replace(world.robot, q=TUCKED_ARM_POSITIONS))
    first = _optimizer_run(world, [(0.0, reach(1, TARGET_A))], 0.05).trajectory
    rest = next_rest(first, 0.31)
    assert rest is not None  # the unfold stops at its waypoint
    said = rest - 0.3 - 0.3  # its plan from 0.3 s before the rest, the arm still moving there
    assert np.max(np.abs(first.derivative(said + 0.3))) > 0.05
    state = _optimizer_run(world, [(0.0, reach(1, TARGET_A)), (said, reach(2, TARGET_B, said))], said + 0.05, True)
    report = state.report
    assert report.success and "running plan's rest" in report.message, report.message
    assert report.effective_time == pytest.approx(rest)
    # The old plan up to the rest, the new one from it, at rest there.
    times = np.linspace(said, rest, 7)
    np.testing.assert_allclose(state.trajectory.value(times), first.value(times), atol=1e-9)
    assert np.allclose(state.trajectory.derivative(rest), 0.0)


@pytest.fixture(scope="module")
def run():
    return RunScenario(LoadScenario(filename=paths.DEFAULT_SCENARIO), planning_latency=LATENCY)


def test_the_run_succeeds_and_the_hand_stays_above_the_table_on_the_way(run):
    report = run.report
    failed = {k: v for k, v in report["checks"].items() if not v["ok"]}
    assert report["success"], failed
    assert report["checks"]["avoid"]["closest_m"]["laptop"] >= 0.05
    table_top = 0.72
    switch = report["plans"][1]["effective_time"]
    lowest = min(w.robot.gripper_position[2] for w in run.simulation.worlds() if w.time >= switch)
    assert lowest > table_top, lowest
