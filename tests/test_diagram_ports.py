"""The Diagram exports its useful ports under stable names and can be nested in a bigger Diagram."""

import numpy as np
import pytest
from pydrake.systems.analysis import Simulator
from pydrake.systems.framework import DiagramBuilder
from pydrake.systems.primitives import VectorLogSink

from dgg_drake import paths
from dgg_drake.diagram import EXPORTED_OUTPUTS, MakeDiagram
from dgg_drake.scenario import LoadScenario


@pytest.fixture(scope="module")
def scenario():
    return LoadScenario(filename=paths.DEFAULT_SCENARIO)


@pytest.fixture(scope="module")
def simulation(scenario):
    return MakeDiagram(scenario)


def test_the_diagram_exports_exactly_the_named_outputs_and_no_inputs(simulation):
    diagram = simulation.diagram
    names = [diagram.get_output_port(i).get_name() for i in range(diagram.num_output_ports())]
    assert names == list(EXPORTED_OUTPUTS)
    assert diagram.num_input_ports() == 0


def test_the_exported_ports_give_what_their_names_say(scenario, simulation):
    diagram, plant = simulation.diagram, simulation.plant
    context = diagram.CreateDefaultContext()
    plant_context = plant.GetMyContextFromRoot(context)
    q = plant.GetPositions(plant_context, simulation.fetch).copy()
    q[0] += 0.1  # a state that is not the default one, so a wrong port cannot match by chance
    plant.SetPositions(plant_context, simulation.fetch, q)

    state = diagram.GetOutputPort("robot_state").Eval(context)
    np.testing.assert_array_equal(state, plant.GetPositionsAndVelocities(plant_context, simulation.fetch))
    query = diagram.GetOutputPort("query_object").Eval(context)
    assert len(query.inspector().GetAllGeometryIds()) > 0
    poses = diagram.GetOutputPort("body_poses").Eval(context)
    assert len(poses) == plant.num_bodies()
    said = diagram.GetOutputPort("command").Eval(context)
    assert [c.text for c in said] == [event.text for event in scenario.language if event.time <= 0.0]
    world = diagram.GetOutputPort("world_state").Eval(context)
    assert {o.name for o in world.objects} == {o.name for o in simulation.initial_world.objects}


def test_the_diagram_nests_in_a_bigger_one_and_its_robot_state_can_be_logged(simulation):
    builder = DiagramBuilder()
    inner = builder.AddNamedSystem("dgg_drake", simulation.diagram)
    logger = builder.AddNamedSystem("robot_state_log", VectorLogSink(inner.GetOutputPort("robot_state").size()))
    builder.Connect(inner.GetOutputPort("robot_state"), logger.get_input_port())
    outer = builder.Build()
    simulator = Simulator(outer)
    simulator.AdvanceTo(0.05)
    log = logger.FindLog(simulator.get_context())
    assert log.num_samples() > 0
    n = simulation.plant.num_positions(simulation.fetch)
    assert log.data().shape[0] == 2 * n


def test_the_world_says_what_the_arm_reaches_for():
    # The mapper's pick target reaches the World the grounding sees ("that one" while moving).
    simulation = MakeDiagram(LoadScenario(filename=paths.SCENARIOS_DIR / "pick_only_yellow.yaml"))
    simulator = Simulator(simulation.diagram)
    context = simulator.get_mutable_context()
    assert simulation.diagram.GetOutputPort("world_state").Eval(context).robot.reaching_for is None
    simulator.AdvanceTo(0.05)
    mapper = simulation.diagram.GetSubsystemByName("constraint_mapper")
    target = mapper.GetOutputPort("grasp_target").Eval(mapper.GetMyContextFromRoot(context)).name
    assert target == "yellow_a"
    assert simulation.diagram.GetOutputPort("world_state").Eval(context).robot.reaching_for == target
