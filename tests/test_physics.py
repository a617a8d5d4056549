"""The scene's objects as plant bodies: grasps are welds, released objects fall, bumped ones move.

The falls are simulated in a small diagram (the plant with the scene, the arm held still by its
controller, PhysicalObjects with its grasp command fixed), which takes about a second; one whole
scenario shows a grasp that finds nothing between the fingers and an object the hand disturbs.
"""

from __future__ import annotations

import numpy as np
import pytest
from pydrake.math import RigidTransform, RotationMatrix
from pydrake.multibody.plant import (
    AddMultibodyPlantSceneGraph,
    ContactModel,
    DiscreteContactApproximation,
    MultibodyPlant,
)
from pydrake.systems.analysis import Simulator
from pydrake.systems.controllers import InverseDynamicsController
from pydrake.systems.framework import DiagramBuilder
from pydrake.systems.primitives import ConstantVectorSource

from dgg_drake import fetch
from dgg_drake.diagram import DiagramConfig, MakeDiagram
from dgg_drake.scenario import LoadScenario, ScenarioError
from dgg_drake.simulation import RunScenario, make_report
from dgg_drake.systems.physical_objects import PhysicalObjects, grasp_fit
from dgg_drake.systems.scene_bodies import AddSceneBodies, is_furniture, nominal_grasps, object_mass
from dgg_drake.systems.scene_objects import GraspCommand

READY = dict(zip(fetch.FETCH_ARM_JOINTS, fetch.READY_ARM_POSITIONS))
"""The ready arm: the gripper points down at (0.555, -0.205, 0.895) m."""
TABLE_TOP = 0.72


def scene(objects: str, holding: str | None = "held") -> object:
    positions = ", ".join(f"{k}: {v}" for k, v in READY.items())
    return LoadScenario(
        data=f"""
name: physics_test
robot: {{torso_lift: 0.2, initial_positions: {{{positions}}}, holding: {holding or "null"}}}
objects:
  - {{name: table, category: table, size: [0.8, 1.2, {TABLE_TOP}], pose: {{xyz: [0.8, 0, {TABLE_TOP / 2}]}}}}
{objects}
"""
    )


def simulate_release(scenario, seconds: float = 1.2, grasp: str | None = None):
    """Holds the arm at its start, releases what it holds at 0.1 s (or grasps `grasp`), and returns
    each object's pose (name -> X_WO) at the end, what was held at the start and at the end, and
    the grasps tried."""
    builder = DiagramBuilder()
    plant, scene_graph = AddMultibodyPlantSceneGraph(builder, DiagramConfig().physics_time_step)
    plant.set_discrete_contact_approximation(DiscreteContactApproximation.kSap)
    plant.set_contact_model(ContactModel.kPoint)
    robot = fetch.AddFetch(plant)
    gripper = plant.GetBodyByName(fetch.GRIPPER_FRAME, robot)
    bodies = AddSceneBodies(plant, scene_graph, scenario, gripper, fetch.initial_gripper_pose(scenario.robot))
    plant.Finalize()
    control = MultibodyPlant(0.0)
    control_robot = fetch.AddFetch(control)
    control.Finalize()
    q = fetch.fetch_plant_positions(control, control_robot, fetch.READY_ARM_POSITIONS, 0.2, 0.04)
    n = control.num_positions()
    controller = builder.AddSystem(
        InverseDynamicsController(
            control, kp=np.full(n, 400.0), ki=np.zeros(n), kd=np.full(n, 40.0), has_reference_acceleration=False
        )
    )
    desired = builder.AddSystem(ConstantVectorSource(np.concatenate([q, np.zeros(n)])))
    builder.Connect(plant.get_state_output_port(robot), controller.get_input_port_estimated_state())
    builder.Connect(desired.get_output_port(), controller.get_input_port_desired_state())
    builder.Connect(controller.get_output_port_control(), plant.get_actuation_input_port(robot))
    objects = builder.AddSystem(PhysicalObjects(plant, bodies, gripper.index(), 0.04))
    builder.Connect(plant.get_body_poses_output_port(), objects.GetInputPort("body_poses"))
    diagram = builder.Build()
    simulator = Simulator(diagram)
    context = simulator.get_mutable_context()
    plant_context = plant.GetMyMutableContextFromRoot(context)
    plant.SetPositions(plant_context, robot, q)
    objects.apply(plant_context)
    grasp_port = objects.GetInputPort("grasp")
    object_context = objects.GetMyMutableContextFromRoot(context)
    grasp_port.FixValue(object_context, GraspCommand(0, scenario.robot.holding))
    simulator.Initialize()
    held_at_start = objects.GetOutputPort("holding").Eval(object_context).name
    simulator.AdvanceTo(0.1)
    grasp_port.FixValue(object_context, GraspCommand(1, grasp))
    simulator.AdvanceTo(seconds)
    poses = objects.GetOutputPort("object_poses").Eval(object_context)
    return (
        poses,
        held_at_start,
        objects.GetOutputPort("holding").Eval(object_context).name,
        objects.GetOutputPort("grasps").Eval(object_context),
    )


def test_a_released_block_falls_onto_the_table_below():
    poses, held_at_start, held_at_end, _ = simulate_release(
        scene("  - {name: held, category: block, color: red, size: [0.05, 0.05, 0.05], pose: {xyz: [0.6, 0.3, 0.745]}}")
    )
    assert (held_at_start, held_at_end) == ("held", None)
    X = poses["held"]
    # It fell from under the gripper (0.895 m) straight down onto the table top.
    assert X.translation()[2] == pytest.approx(TABLE_TOP + 0.025, abs=0.005)
    assert np.linalg.norm(X.translation()[:2] - [0.555, -0.205]) < 0.03
    assert X.rotation().matrix()[2, 2] > np.cos(np.radians(10))  # upright
    assert poses["table"].translation() == pytest.approx([0.8, 0.0, TABLE_TOP / 2])  # furniture stays


def test_a_block_released_over_another_rests_on_top_of_it():
    poses, _, _, _ = simulate_release(
        scene(
            "  - {name: held, category: block, color: red, size: [0.05, 0.05, 0.05], pose: {xyz: [0.6, 0.3, 0.745]}}\n"
            "  - {name: below, category: block, color: blue, size: [0.06, 0.06, 0.05], "
            "pose: {xyz: [0.555, -0.205, 0.745]}}"
        )
    )
    assert poses["held"].translation()[2] == pytest.approx(TABLE_TOP + 0.05 + 0.025, abs=0.005)
    assert poses["below"].translation() == pytest.approx([0.555, -0.205, 0.745], abs=0.005)


def test_a_grasp_with_the_object_outside_the_fingers_fails_with_the_reason():
    size = np.array([0.05, 0.05, 0.05])
    welds = [(X, None) for X in nominal_grasps(size)]
    X_WG = RigidTransform(RotationMatrix.MakeYRotation(np.pi / 2), [0.6, 0.0, 0.8])  # pointing down
    X_WO = X_WG.multiply(welds[1][0])
    assert grasp_fit(X_WG, X_WO, size, welds, 0.079) == (1, "held")
    # Along the pads' width (the gripper's z axis): 30 mm off, 8 mm of the block is between the pads;
    # 40 mm off, none is.
    z_G = X_WG.rotation().matrix()[:, 2]
    assert grasp_fit(X_WG, RigidTransform(X_WO.rotation(), X_WO.translation() + 0.03 * z_G), size, welds, 0.079)[0] == 1
    off = RigidTransform(X_WO.rotation(), X_WO.translation() + 0.04 * z_G)
    k, why = grasp_fit(X_WG, off, size, welds, 0.079)
    assert k is None and why.startswith("it is not between the fingers: its centre is 40 mm from the grasp point along")
    k, why = grasp_fit(X_WG, X_WO, np.array([0.1, 0.1, 0.05]), welds, 0.079)
    assert k is None and "wider than the open fingers" in why


def test_a_grasp_with_nothing_between_the_fingers_is_reported_and_holds_nothing():
    poses, held_at_start, held_at_end, grasps = simulate_release(
        scene(
            "  - {name: far, category: block, color: red, size: [0.05, 0.05, 0.05], pose: {xyz: [0.7, 0.3, 0.745]}}",
            holding=None,
        ),
        seconds=0.3,
        grasp="far",
    )
    assert (held_at_start, held_at_end) == (None, None)
    (attempt,) = grasps
    assert attempt.object == "far" and not attempt.held and "not between the fingers" in attempt.message
    assert poses["far"].translation() == pytest.approx([0.7, 0.3, 0.745], abs=0.002)  # left where it was


def test_furniture_and_mass_come_from_the_file_or_the_category():
    s = scene(
        "  - {name: shelf, category: box, size: [0.2, 0.2, 0.2], fixed: true, pose: {xyz: [0.7, 0.4, 0.82]}}\n"
        "  - {name: heavy, category: block, size: [0.05, 0.05, 0.05], mass: 2.5, pose: {xyz: [0.7, 0, 0.745]}}\n"
        "  - {name: big, category: block, size: [0.1, 0.05, 0.05], pose: {xyz: [0.9, 0, 0.745]}}",
        holding=None,
    )
    table, shelf, heavy, big = s.objects
    assert [is_furniture(o) for o in s.objects] == [True, True, False, False]
    assert object_mass(heavy) == 2.5
    assert object_mass(big) == pytest.approx(2 * 0.075)  # a block twice the typical volume
    with pytest.raises(ScenarioError, match=r"objects\[1\]\.mass: must be > 0"):
        scene(
            "  - {name: x, category: block, size: [0.05, 0.05, 0.05], mass: 0, pose: {xyz: [0.7, 0, 0.745]}}",
            holding=None,
        )


STRUCK_CUP = """
name: struck_cup
description: the hand starts with a finger in the side of a tall cup, then moves away to the left
duration: 6.0
robot: {torso_lift: 0.2, initial_positions: READY}
objects:
  - {name: table, category: table, size: [0.8, 1.2, 0.72], pose: {xyz: [0.95, 0, 0.36]}}
  - {name: cup, category: cup, color: white, size: [0.08, 0.08, 0.16], pose: {xyz: [0.615, -0.205, 0.80]}}
language:
  - {time: 0.5, text: "move left"}
expect:
  collision_free: false
""".replace("READY", "{" + ", ".join(f"{k}: {v}" for k, v in READY.items()) + "}")


def test_a_cup_struck_by_the_hand_is_disturbed_and_the_run_fails():
    # The loader refuses a scene whose robot starts inside an object (issue 11), so the strike is
    # simulated on the Diagram directly: the finger starts 16.7 mm in the cup and the contact throws it.
    scenario = LoadScenario(data=STRUCK_CUP)
    with pytest.raises(ScenarioError, match=r"objects\[1\] \('cup'\) and the robot's r_gripper_finger_link overlap"):
        RunScenario(scenario, duration=0.05, planning_latency=0.3, physics=True)
    simulation = MakeDiagram(scenario, config=DiagramConfig(planning_latency=0.3, physics=True))
    simulation.create_simulator().AdvanceTo(scenario.duration)
    report = make_report(scenario, simulation, sim_time=scenario.duration, wall_time=0.0)
    assert report["disturbed"] == ["cup"] and not report["checks"]["undisturbed"]["ok"]
    assert report["success"] is False
    cup = next(o for o in report["objects"] if o["name"] == "cup")
    moved = np.linalg.norm(np.subtract(cup["xyz"], [0.615, -0.205, 0.80]))
    assert moved > 0.02 or max(abs(cup["rpy_deg"][0]), abs(cup["rpy_deg"][1])) > 10


def test_the_same_scene_falls_the_same_way_twice():
    s = scene(
        "  - {name: held, category: block, color: red, size: [0.05, 0.05, 0.05], pose: {xyz: [0.6, 0.3, 0.745]}}\n"
        "  - {name: below, category: block, color: blue, size: [0.06, 0.06, 0.05], "
        "pose: {xyz: [0.57, -0.205, 0.745]}}"
    )
    first, second = simulate_release(s, seconds=0.6)[0], simulate_release(s, seconds=0.6)[0]
    for name in first:
        assert np.array_equal(first[name].GetAsMatrix4(), second[name].GetAsMatrix4()), name
