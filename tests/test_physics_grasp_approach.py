"""What keeps a pick from disturbing its target with objects as bodies, and the arm still at its start.

- The planner's approach to a pick keeps the hand out of the target (it may close around it, not
  pass through it): a finger swept through a block pushed it 7.6 cm (pick_orange_closest_to_me).
- The grasp's yaw gives the fingers room: with a finger over the plate beside the block the planner
  tilted the hand 36 deg, and the weld then turned the block into the plate.
- The simulation plant does not resolve the robot's own contacts: a start pose with the upper arm
  inside the head's box kicked the arm to 1.2 rad/s in one step.
"""

from __future__ import annotations

import dataclasses

import numpy as np
from pydrake.math import RigidTransform
from pydrake.multibody.plant import AddMultibodyPlantSceneGraph
from pydrake.systems.framework import DiagramBuilder

from dgg_drake import fetch
from dgg_drake.diagram import DiagramConfig, MakeDiagram
from dgg_drake.mapping import grasp_orientation, grasp_position
from dgg_drake.paths import SCENARIOS_DIR
from dgg_drake.planning.model import PlanningModel
from dgg_drake.scenario import LoadScenario
from dgg_drake.world import RobotState, World, WorldObject

UPRIGHT = np.array([-0.346, -1.208, -0.028, 1.574, 0.009, 1.184, 0.0])
"""The shipped scenarios' ready arm: the gripper points down at (0.55, -0.2, 0.9) m."""


def box(name, size, xyz, category="block"):
    return WorldObject(name, category, "white", np.array(size, float), RigidTransform(xyz))


def closing_axis(quaternion_wxyz) -> np.ndarray:
    """y of gripper_link (the fingers' closing axis) in W for an orientation (w, x, y, z)."""
    from pydrake.common.eigen_geometry import Quaternion
    from pydrake.math import RotationMatrix

    return RotationMatrix(Quaternion(np.asarray(quaternion_wxyz))).matrix()[:, 1]


def test_the_approach_of_a_pick_keeps_the_hand_out_of_the_target_but_a_place_does_not():
    table = box("table", [0.8, 1.2, 0.72], [0.95, 0.0, 0.36], "table")
    robot = RobotState(q=UPRIGHT, v=np.zeros(7), X_WG=RigidTransform(), torso_lift=0.2)
    model = PlanningModel(World(objects=(table, box("cube", [0.05] * 3, [0.8, 0.0, 0.745])), robot=robot))
    context = model.create_context()
    X_WG = model.gripper_pose(context, UPRIGHT)
    # A block around the right finger's pad (0.06 m along x_G by 0.0144 across): the hand's target
    # point (gripper_link's origin) 1 cm inside its box, so it is the target being grasped.
    p_finger = X_WG.multiply(np.array([0.0, 0.047, 0.0]))
    p_target = X_WG.multiply(np.array([0.0, 0.02, 0.0]))
    cube = box("cube", [0.05, 0.05, 0.05], p_finger)
    world = World(objects=(table, cube), robot=robot)
    scene = model.configure(context, world, UPRIGHT, None, p_target, 0.015, phase="approach", support_allowance=0.015)
    assert scene.grasp_targets == ("cube",)
    pairs = model.signed_distances(context, UPRIGHT[None], 0.05, with_gradients=False)
    finger_in_cube = [d for name, d in zip(pairs.names, pairs.distances) if "finger" in name and "cube" in name]
    # The finger is inside the block: the pair counts (its box shrunk by the margin less 5 mm, so
    # the margin constraint keeps the hand 5 mm out of the real block); before, it was not checked.
    assert finger_in_cube and min(finger_in_cube) < 0.0
    # Placing (something held): the hand lets go of what it holds there, which the hand may touch.
    held = box("held", [0.05, 0.05, 0.05], X_WG.multiply(np.array([0.026, 0.0, 0.0])))
    world = World(objects=(table, cube, held), robot=dataclasses.replace(robot, holding="held"))
    model = PlanningModel(world)
    context = model.create_context()
    model.configure(context, world, UPRIGHT, "held", p_target, 0.015, phase="approach", support_allowance=0.015)
    pairs = model.signed_distances(context, UPRIGHT[None], 0.05, with_gradients=False)
    assert not [name for name in pairs.names if "finger" in name and "cube" in name]


def test_the_grasp_yaw_keeps_the_fingers_off_a_plate_beside_the_block():
    block = box("blue_3", [0.05, 0.05, 0.05], [0.82, -0.08, 0.745])
    table = box("table", [0.8, 1.2, 0.72], [0.95, 0.0, 0.36], "table")
    plate = box("plate", [0.22, 0.22, 0.02], [0.84, -0.22, 0.73], "plate")  # 5 mm from the block
    # The hand now closes along the world's y: a finger would come down 1 mm over the plate.
    R_WG_now = np.column_stack([[0.0, 0.0, -1.0], [0.0, 1.0, 0.0], [1.0, 0.0, 0.0]])
    alone = World(
        objects=(table, block), robot=RobotState(q=UPRIGHT, v=np.zeros(7), X_WG=RigidTransform(), torso_lift=0.2)
    )
    assert abs(closing_axis(grasp_orientation(block, R_WG_now, alone))[1]) > 0.99  # the nearest yaw
    beside = dataclasses.replace(alone, objects=(table, block, plate))
    assert grasp_position(block)[2] - fetch.GRIPPER_FINGERTIP_REACH - plate.top_z < 0.015
    assert abs(closing_axis(grasp_orientation(block, R_WG_now, beside))[0]) > 0.99  # turned a quarter


def test_the_arm_holds_still_at_a_start_inside_the_head_box_with_objects_as_bodies():
    scenario = LoadScenario(filename=SCENARIOS_DIR / "put_cube_slowly.yaml")
    scenario = dataclasses.replace(scenario, language=[])
    q_arm = np.array([scenario.robot.initial_positions[name] for name in fetch.FETCH_ARM_JOINTS])
    # The condition: at this start the upper arm is inside the head's box (the plain Fetch model).
    builder = DiagramBuilder()
    plant, _ = AddMultibodyPlantSceneGraph(builder, 0.0)
    robot = fetch.AddFetch(plant)
    plant.Finalize()
    diagram = builder.Build()
    context = diagram.CreateDefaultContext()
    plant_context = plant.GetMyMutableContextFromRoot(context)
    plant.SetPositions(plant_context, fetch.fetch_plant_positions(plant, robot, q_arm, 0.2, 0.04))
    query = plant.get_geometry_query_input_port().Eval(plant_context)
    inspector = query.inspector()
    names = [
        (inspector.GetName(p.id_A) + inspector.GetName(p.id_B), p.depth) for p in query.ComputePointPairPenetration()
    ]
    depths = [depth for name, depth in names if "head" in name and "upperarm" in name]
    assert depths and max(depths) > 0.02
    simulation = MakeDiagram(scenario, config=DiagramConfig(physics=True, planning_latency=0.3))
    simulator = simulation.create_simulator()
    simulator.AdvanceTo(0.1)
    sim_context = simulation.plant.GetMyContextFromRoot(simulator.get_context())
    gripper = simulation.plant.GetBodyByName(fetch.GRIPPER_FRAME, simulation.fetch)
    speed = np.linalg.norm(simulation.plant.EvalBodySpatialVelocityInWorld(sim_context, gripper).translational())
    assert speed < 0.01  # before: 0.16 m/s
    # ... and it still holds the cube where it started.
    poses = simulation.physical_objects.GetOutputPort("object_poses").Eval(
        simulation.physical_objects.GetMyContextFromRoot(simulator.get_context())
    )
    start = simulation.initial_world.object("cube").position
    assert np.linalg.norm(poses["cube"].translation() - start) < 0.002
