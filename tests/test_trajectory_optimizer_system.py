"""TrajectoryOptimizer, the LeafSystem: ports, replanning on new sequence numbers, failures."""

import numpy as np
import pytest
from pydrake.common.value import Value
from pydrake.systems.analysis import Simulator
from pydrake.systems.framework import DiagramBuilder, LeafSystem
from pydrake.systems.primitives import ConstantValueSource

from dgg_drake.costs.parameters import CostParameters
from dgg_drake.planning.arm_kinematics import ArmKinematics
from dgg_drake.planning.model import PlanningModel
from dgg_drake.systems.messages import CostParametersCommand
from dgg_drake.systems.trajectory_optimizer import PlanReport, TrajectoryOptimizer

TARGET_A = np.array([0.80, 0.15, 0.80])
TARGET_B = np.array([0.70, -0.40, 0.85])
UNREACHABLE = np.array([1.6, 0.0, 0.9])


class CommandSchedule(LeafSystem):
    """Emits the CostParametersCommand whose start time has passed (a stand-in for the mapper)."""

    def __init__(self, schedule):
        super().__init__()
        self._schedule = schedule  # [(time, CostParametersCommand)], sorted by time
        self.DeclareAbstractOutputPort("cost_parameters", lambda: Value(CostParametersCommand()), self._calc)

    def _calc(self, context, output):
        current = CostParametersCommand()
        for time, command in self._schedule:
            if context.get_time() >= time:
                current = command
        output.set_value(current)


def reach(sequence, target, time=0.0):
    return CostParametersCommand(sequence, time, CostParameters(position_weight=1.0, target_position=target), None)


def build(schedule, planning_world):
    world = planning_world()
    builder = DiagramBuilder()
    optimizer = builder.AddSystem(TrajectoryOptimizer(world, planning_latency=0.0))
    commands = builder.AddSystem(CommandSchedule(schedule))
    world_source = builder.AddSystem(ConstantValueSource(Value(world)))
    builder.Connect(commands.get_output_port(), optimizer.GetInputPort("cost_parameters"))
    builder.Connect(world_source.get_output_port(), optimizer.GetInputPort("world_state"))
    diagram = builder.Build()
    simulator = Simulator(diagram)
    simulator.Initialize()
    return diagram, optimizer, simulator


def outputs(diagram, optimizer, simulator):
    context = optimizer.GetMyContextFromRoot(simulator.get_context())
    return (
        optimizer.GetOutputPort("trajectory").Eval(context),
        optimizer.GetOutputPort("plan_report").Eval(context),
    )


@pytest.fixture(scope="module")
def kinematics(planning_world):
    model = PlanningModel(planning_world())
    return ArmKinematics(model.plant, model.create_context().plant_context, model.model_instance)


def test_ports_and_name(planning_world):
    optimizer = TrajectoryOptimizer(planning_world())
    assert optimizer.get_name() == "trajectory_optimizer"
    assert [optimizer.get_input_port(i).get_name() for i in range(optimizer.num_input_ports())] == [
        "cost_parameters",
        "world_state",
    ]
    assert [optimizer.get_output_port(i).get_name() for i in range(optimizer.num_output_ports())] == [
        "trajectory",
        "plan_report",
    ]


def test_before_any_plan_it_holds_the_initial_configuration(ready_arm, planning_world):
    diagram, optimizer, simulator = build([], planning_world)
    simulator.AdvanceTo(0.3)
    trajectory, report = outputs(diagram, optimizer, simulator)
    for t in (0.0, 0.3, 5.0):
        np.testing.assert_allclose(trajectory.value(t).ravel(), ready_arm)
    assert report == PlanReport()


def test_a_new_sequence_number_triggers_a_plan_to_the_target(kinematics, ready_arm, planning_world):
    diagram, optimizer, simulator = build([(0.1, reach(1, TARGET_A, 0.1))], planning_world)
    simulator.AdvanceTo(0.2)
    trajectory, report = outputs(diagram, optimizer, simulator)
    assert report.sequence == 1 and report.success, report.message
    # Planned at the first update after the command (period 0.01 s, offset 0.006 s), absolute time.
    assert 0.1 < trajectory.start_time() <= 0.12
    assert report.time == pytest.approx(trajectory.start_time())
    np.testing.assert_allclose(trajectory.value(trajectory.start_time()).ravel(), ready_arm, atol=1e-9)
    end = kinematics.forward(trajectory.value(trajectory.end_time()).reshape(1, 7)).p_WG[0]
    assert np.linalg.norm(end - TARGET_A) <= 0.01
    # A repeat of the same sequence number does not replan.
    simulator.AdvanceTo(0.5)
    again, report_again = outputs(diagram, optimizer, simulator)
    assert again.start_time() == trajectory.start_time() and report_again == report


def test_a_failed_plan_keeps_the_previous_trajectory_and_says_why(planning_world):
    schedule = [(0.0, reach(1, TARGET_A)), (0.5, reach(2, UNREACHABLE, 0.5))]
    diagram, optimizer, simulator = build(schedule, planning_world)
    simulator.AdvanceTo(0.3)
    before, _ = outputs(diagram, optimizer, simulator)
    simulator.AdvanceTo(0.7)
    after, report = outputs(diagram, optimizer, simulator)
    assert report.sequence == 2 and not report.success
    assert "kept the previous trajectory" in report.message and "out of reach" in report.message
    assert after.start_time() == before.start_time()
    for t in np.linspace(before.start_time(), before.end_time(), 20):
        np.testing.assert_array_equal(after.value(t), before.value(t))


def test_a_change_mid_motion_changes_course_without_a_velocity_jump(kinematics, planning_world):
    switch = 1.2
    schedule = [(0.0, reach(1, TARGET_A)), (switch, reach(2, TARGET_B, switch))]
    diagram, optimizer, simulator = build(schedule, planning_world)
    simulator.AdvanceTo(switch - 0.05)
    first, _ = outputs(diagram, optimizer, simulator)
    simulator.AdvanceTo(switch + 0.1)
    second, report = outputs(diagram, optimizer, simulator)
    assert report.sequence == 2 and report.success, report.message
    t_replan = report.effective_time  # the output also holds the old plan up to here
    assert switch < t_replan <= switch + 0.02
    # The arm was moving when the change came, and the new plan starts from the reference state.
    v_before = first.EvalDerivative(t_replan, 1).ravel()
    v_after = second.EvalDerivative(t_replan, 1).ravel()
    assert np.linalg.norm(v_before) > 0.05
    np.testing.assert_allclose(second.value(t_replan).ravel(), first.value(t_replan).ravel(), atol=1e-9)
    assert np.max(np.abs(v_after - v_before)) <= 1e-6  # the bound on the velocity jump [rad/s]
    # Sampled across the switch the reference velocity has no jump larger than its normal change.
    step = 1e-3

    def combined(t):
        return (first if t < t_replan else second).value(t).ravel()

    velocities = [(combined(t + step) - combined(t)) / step for t in np.arange(t_replan - 0.05, t_replan + 0.05, step)]
    assert np.max(np.abs(np.diff(velocities, axis=0))) < 0.01
    # And it changed course: it ends at the new target, far from the old one.
    end = kinematics.forward(second.value(second.end_time()).reshape(1, 7)).p_WG[0]
    assert np.linalg.norm(end - TARGET_B) <= 0.01
    assert np.linalg.norm(end - TARGET_A) > 0.3


def test_the_simulated_arm_changes_course_without_a_velocity_jump(planning_world, ready_arm):
    """The optimiser driving the Fetch plant through the tracker and inverse-dynamics control."""
    from pydrake.multibody.plant import AddMultibodyPlantSceneGraph
    from pydrake.systems.controllers import InverseDynamicsController
    from pydrake.systems.primitives import VectorLogSink

    from dgg_drake import fetch
    from dgg_drake.systems.trajectory_tracker import TrajectoryTracker

    world = planning_world()
    builder = DiagramBuilder()
    plant, _ = AddMultibodyPlantSceneGraph(builder, 0.001)
    robot = fetch.AddFetch(plant)
    plant.Finalize()
    q0 = fetch.fetch_plant_positions(plant, robot, ready_arm, 0.2, 0.04)
    arm = fetch.arm_joint_indices(plant, robot)
    switch = 1.2
    optimizer = builder.AddSystem(TrajectoryOptimizer(world, planning_latency=0.0))
    commands = builder.AddSystem(CommandSchedule([(0.0, reach(1, TARGET_A)), (switch, reach(2, TARGET_B, switch))]))
    world_source = builder.AddSystem(ConstantValueSource(Value(world)))
    tracker = builder.AddSystem(TrajectoryTracker(arm, q0))
    n = plant.num_positions()
    controller = builder.AddSystem(
        InverseDynamicsController(plant, np.full(n, 400.0), np.zeros(n), np.full(n, 40.0), True)
    )
    logger = builder.AddSystem(VectorLogSink(2 * n, 0.005))
    builder.Connect(commands.get_output_port(), optimizer.GetInputPort("cost_parameters"))
    builder.Connect(world_source.get_output_port(), optimizer.GetInputPort("world_state"))
    builder.Connect(optimizer.GetOutputPort("trajectory"), tracker.GetInputPort("trajectory"))
    builder.Connect(plant.get_state_output_port(), controller.get_input_port_estimated_state())
    builder.Connect(tracker.GetOutputPort("desired_state"), controller.get_input_port_desired_state())
    builder.Connect(
        tracker.GetOutputPort("desired_acceleration"),
        controller.get_input_port_desired_acceleration(),
    )
    builder.Connect(controller.get_output_port_control(), plant.get_actuation_input_port())
    builder.Connect(plant.get_state_output_port(), logger.get_input_port())
    diagram = builder.Build()
    simulator = Simulator(diagram)
    plant.SetPositions(plant.GetMyMutableContextFromRoot(simulator.get_mutable_context()), q0)
    simulator.Initialize()
    simulator.AdvanceTo(switch + 1.0)

    log = logger.FindLog(simulator.get_context())
    times, v_arm = log.sample_times(), log.data()[n + arm].T
    around = (times > switch - 0.2) & (times < switch + 0.4)
    assert np.linalg.norm(v_arm[np.argmin(np.abs(times - switch))]) > 0.05  # moving at the switch
    # No jump: between 5 ms samples the arm's joint velocities change by at most 0.02 rad/s.
    assert np.max(np.abs(np.diff(v_arm[around], axis=0))) < 0.02
    # Course change: after the switch the gripper heads for B, away from A.
    model = PlanningModel(world)
    kinematics = ArmKinematics(model.plant, model.create_context().plant_context, model.model_instance)
    q_arm = log.data()[arm].T
    p_switch = kinematics.forward(q_arm[np.argmin(np.abs(times - switch))][None]).p_WG[0]
    p_after = kinematics.forward(q_arm[-1][None]).p_WG[0]
    assert np.linalg.norm(p_after - TARGET_B) < np.linalg.norm(p_switch - TARGET_B) - 0.02
    assert np.linalg.norm(p_after - TARGET_A) > np.linalg.norm(p_switch - TARGET_A)
