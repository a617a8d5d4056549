"""SceneObjects: a held object rides with the gripper; a released one lands on what is below it."""

import numpy as np
import pytest

from dgg_drake import paths
from dgg_drake.diagram import MakeDiagram
from dgg_drake.scenario import LoadScenario
from dgg_drake.systems.scene_objects import GraspCommand


@pytest.fixture
def simulation():
    return MakeDiagram(LoadScenario(filename=paths.DEFAULT_SCENARIO))


def _poses(sim, simulator):
    context = sim.scene_objects.GetMyContextFromRoot(simulator.get_context())
    objects = sim.scene_objects
    return objects.GetOutputPort("object_poses").Eval(context), objects.GetOutputPort("holding").Eval(context).name


def test_release_drops_onto_the_floor_when_nothing_is_below(simulation):
    simulator = simulation.create_simulator()
    poses, holding = _poses(simulation, simulator)
    assert holding == "cube"
    context = simulation.scene_objects.GetMyMutableContextFromRoot(simulator.get_mutable_context())
    simulation.scene_objects.GetInputPort("grasp").FixValue(context, GraspCommand(1, None))
    simulator.AdvanceTo(0.05)
    poses, holding = _poses(simulation, simulator)
    assert holding is None
    # The tucked gripper is over the robot's base, not the table: the cube falls to the floor.
    np.testing.assert_allclose(poses["cube"].translation()[2], 0.025, atol=1e-9)


def test_grasp_then_release_over_the_table_lands_on_its_top(simulation):
    simulator = simulation.create_simulator()
    context = simulation.scene_objects.GetMyMutableContextFromRoot(simulator.get_mutable_context())
    grasp = simulation.scene_objects.GetInputPort("grasp")
    # Release the cube, then grasp the laptop where it lies: the grasp keeps its relative pose.
    grasp.FixValue(context, GraspCommand(1, None))
    simulator.AdvanceTo(0.05)
    grasp.FixValue(context, GraspCommand(2, "laptop"))
    simulator.AdvanceTo(0.1)
    poses, holding = _poses(simulation, simulator)
    assert holding == "laptop"
    np.testing.assert_allclose(poses["laptop"].translation(), [0.8, 0.2, 0.73], atol=1e-6)
    grasp.FixValue(context, GraspCommand(3, None))
    simulator.AdvanceTo(0.15)
    poses, holding = _poses(simulation, simulator)
    assert holding is None
    # The laptop was lying on the table (bottom at 0.72 m): it stays on the table's top.
    np.testing.assert_allclose(poses["laptop"].translation()[2], 0.73, atol=1e-6)


def test_unknown_object_in_a_grasp_command_is_an_error(simulation):
    simulator = simulation.create_simulator()
    context = simulation.scene_objects.GetMyMutableContextFromRoot(simulator.get_mutable_context())
    simulation.scene_objects.GetInputPort("grasp").FixValue(context, GraspCommand(1, "sofa"))
    with pytest.raises(ValueError, match="unknown object 'sofa'"):
        simulator.AdvanceTo(0.05)
