"""ConstraintMapper LeafSystem: ports, once-per-sequence mapping, not-understood leaves H as it was."""

import dataclasses

import numpy as np
import pytest
from pydrake.math import RigidTransform
from pydrake.systems.analysis import Simulator

from dgg_drake.mapping import Instruction
from dgg_drake.scenario import LoadScenario
from dgg_drake.systems.constraint_mapper import ConstraintMapper
from dgg_drake.systems.messages import GroundingMessage
from dgg_drake.world import World

FIELDS = """
name: mapper_system_test
robot: {holding: cube}
"""
CUBE = "{name: cube, category: cube, color: blue, size: [0.05, 0.05, 0.05], pose: {xyz: [0.7, -0.3, 0.745]}}"


@pytest.fixture
def setup(scene_yaml):
    world = World.from_scenario(LoadScenario(data=scene_yaml(FIELDS, CUBE)))
    world = world.with_robot(dataclasses.replace(world.robot, X_WG=RigidTransform([0.4, -0.1, 0.95])))
    world = world.with_object_poses({"cube": RigidTransform([0.4, -0.1, 0.95])})
    # The grounding result in these tests is already a list of Instructions (or None).
    mapper = ConstraintMapper(world, to_instructions=lambda result: result)
    simulator = Simulator(mapper)
    mapper.GetInputPort("world_state").FixValue(simulator.get_mutable_context(), world)
    return mapper, simulator, world


def _step(mapper, simulator, message):
    """Feeds one grounding and lets the mapper's periodic update see it."""
    context = simulator.get_mutable_context()
    mapper.GetInputPort("grounding").FixValue(context, message)
    simulator.AdvanceTo(context.get_time() + 0.01)
    return mapper.GetOutputPort("cost_parameters").Eval(context), mapper.GetOutputPort("mapping_report").Eval(context)


def test_ports(setup):
    mapper, _, _ = setup
    assert [mapper.get_input_port(i).get_name() for i in range(mapper.num_input_ports())] == [
        "grounding",
        "world_state",
        "plan_report",
        "grasp_attempts",
    ]
    assert {mapper.get_output_port(i).get_name() for i in range(mapper.num_output_ports())} == {
        "cost_parameters",
        "grasp",
        "mapping_report",
        "task_state",
        "grasp_target",
    }


def test_a_command_is_mapped_once_and_not_understood_changes_nothing(setup):
    mapper, context, _ = setup
    command, report = _step(
        mapper, context, GroundingMessage(1, 0.0, [Instruction("place", reference="table", relation="on")])
    )
    assert command.sequence == 1 and command.parameters is not None and report.applied
    target = command.parameters.target_position.copy()
    # The same grounding again (same sequence number) is not applied twice.
    again, _ = _step(mapper, context, GroundingMessage(1, 0.0, [Instruction("place", negated=True, relation="there")]))
    assert again.sequence == 1
    # A command that was not understood leaves the parameters as they were, and says so.
    after, report = _step(mapper, context, GroundingMessage(2, 1.0, None))
    assert after.sequence == 1 and not report.applied and "not understood" in report.message
    np.testing.assert_allclose(after.parameters.target_position, target)
    # One that cannot be done (pick up the table) is reported too, and changes nothing.
    after, report = _step(mapper, context, GroundingMessage(3, 1.5, [Instruction("pick", object="table")]))
    assert after.sequence == 1 and not report.applied and "cannot do that" in report.message
    # A later, understood command changes them.
    moved, report = _step(
        mapper, context, GroundingMessage(4, 2.0, [Instruction("place", negated=True, relation="there")])
    )
    assert moved.sequence == 2 and report.applied and moved.parameters.repulsion_weight > 0


def test_a_failed_grasp_on_grasp_attempts_makes_the_mapper_try_again(setup):
    from dgg_drake.mapping import grasp_position
    from dgg_drake.systems.physical_objects import GraspAttempt

    mapper, simulator, world = setup
    context = simulator.get_mutable_context()
    empty = world.with_robot(dataclasses.replace(world.robot, holding=None))
    empty = empty.with_object_poses({"cube": RigidTransform([0.7, -0.3, 0.745])})
    mapper.GetInputPort("world_state").FixValue(context, empty)
    _step(mapper, simulator, GroundingMessage(1, 0.0, [Instruction("pick", object="cube")]))
    # The gripper arrives at the grasp point: the mapper commands the grasp.
    goal = grasp_position(empty.object("cube"))
    at_goal = empty.with_robot(dataclasses.replace(empty.robot, X_WG=RigidTransform(goal)))
    mapper.GetInputPort("world_state").FixValue(context, at_goal)
    simulator.AdvanceTo(context.get_time() + 0.01)
    grasp = mapper.GetOutputPort("grasp").Eval(context)
    assert grasp.holding == "cube" and grasp.sequence == 1
    # The objects report that the fingers closed on nothing.
    attempt = GraspAttempt(context.get_time(), "cube", False, "it is not between the fingers")
    mapper.GetInputPort("grasp_attempts").FixValue(context, (attempt,))
    simulator.AdvanceTo(context.get_time() + 0.01)
    task = mapper.GetOutputPort("task_state").Eval(context)
    assert task.holding is None and task.current.kind == "retreat" and task.queue[0].object == "cube"
    assert "grasp of cube failed" in task.last_event
    # The same attempt seen again is not a second failure.
    simulator.AdvanceTo(context.get_time() + 0.05)
    assert mapper.GetOutputPort("task_state").Eval(context).grasp_retries == 1
