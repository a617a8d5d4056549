"""The world model with objects as plant bodies: a resting object is where the scenario put it until
the plant moves it by RESTING_DISTANCE or RESTING_ANGLE_DEG, then it is where the plant has it."""

from __future__ import annotations

import dataclasses

import numpy as np
from pydrake.math import RigidTransform

from dgg_drake.diagram import DiagramConfig, MakeDiagram
from dgg_drake.scenario import LoadScenario
from dgg_drake.systems.world_state_system import RESTING_DISTANCE


def _settled(physics: bool):
    """pick_red_not_near_cup_in_clutter's scene after 0.3 s with nothing said: (diagram, simulator)."""
    scenario = LoadScenario(filename="scenarios/pick_red_not_near_cup_in_clutter.yaml")
    scenario = dataclasses.replace(scenario, language=[])
    simulation = MakeDiagram(scenario, config=DiagramConfig(physics=physics, planning_latency=0.3))
    simulator = simulation.create_simulator()
    simulator.AdvanceTo(0.3)
    return simulation, simulator


def _worlds(simulation, context):
    system = simulation.world_state
    own = system.GetMyContextFromRoot(context)
    return system.GetOutputPort("world_state").Eval(own), system.GetOutputPort("world_model").Eval(own)


def test_a_settled_object_is_at_its_scenario_pose_in_the_world_model_and_a_moved_one_where_the_plant_has_it():
    simulation, simulator = _settled(physics=True)
    context = simulator.get_mutable_context()
    state, model = _worlds(simulation, context)
    initial = {o.name: o.X_WO for o in simulation.initial_world.objects}
    free = [b.name for b in simulation.physical_objects._bodies if not b.fixed]
    assert len(free) >= 5
    for name in free:
        moved = np.linalg.norm(state.object(name).X_WO.translation() - initial[name].translation())
        assert 0.0 < moved < RESTING_DISTANCE  # the plant's body has settled onto its corner spheres
        assert model.object(name).X_WO.IsExactlyEqualTo(initial[name])
    # The robot and everything else is the world state's.
    assert np.array_equal(model.robot.q, state.robot.q) and model.time == state.time

    # Moved 5 mm (as a bump would), an object is where the plant has it.
    plant = simulation.plant
    plant_context = plant.GetMyMutableContextFromRoot(context)
    body = plant.GetBodyByName(free[0])
    X_moved = RigidTransform(initial[free[0]].rotation(), initial[free[0]].translation() + [0.005, 0.0, 0.0])
    plant.SetFreeBodyPose(plant_context, body, X_moved)
    state, model = _worlds(simulation, context)
    assert model.object(free[0]).X_WO.IsExactlyEqualTo(state.object(free[0]).X_WO)
    assert np.allclose(model.object(free[0]).X_WO.translation(), X_moved.translation())
    assert model.object(free[1]).X_WO.IsExactlyEqualTo(initial[free[1]])


def test_with_kinematic_objects_the_world_model_is_the_world_state():
    simulation, simulator = _settled(physics=False)
    state, model = _worlds(simulation, simulator.get_context())
    assert model is state
