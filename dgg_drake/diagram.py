"""Builds the simulation Diagram of a Scenario.

    LanguageEventSource --command--> (grounding, mapping: later issues)
    MultibodyPlant(Fetch) + SceneGraph <-- SceneObjects (kinematic boxes, grasp/release)
          |  state, body poses                       |  object poses, holding
          +------------> WorldStateSystem --world_state--> WorldStateLogger, planner
    trajectory --> TrajectoryTracker --desired_state--> InverseDynamicsController --> plant
    ClearanceMonitor (robot vs objects), MeshcatVisualizer (optional, may record a replay)

The Fetch's base is welded at the scenario's base pose and its torso is held at the scenario's
height; the scene's objects are kinematic (see systems/scene_objects.py for why).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from pydrake.common.value import Value
from pydrake.geometry import (
    CollisionFilterDeclaration,
    GeometrySet,
    Meshcat,
    MeshcatVisualizer,
    MeshcatVisualizerParams,
    Role,
)
from pydrake.multibody.plant import AddMultibodyPlantSceneGraph, MultibodyPlant
from pydrake.systems.analysis import Simulator
from pydrake.systems.controllers import InverseDynamicsController
from pydrake.systems.framework import Diagram, DiagramBuilder
from pydrake.systems.primitives import ConstantValueSource
from pydrake.trajectories import PiecewisePolynomial

from dgg_drake import fetch
from dgg_drake.scenario import Scenario
from dgg_drake.systems.clearance_monitor import ClearanceMonitor
from dgg_drake.systems.language_event_source import LanguageEventSource
from dgg_drake.systems.scene_objects import SceneObjects
from dgg_drake.systems.trajectory_tracker import TrajectoryTracker
from dgg_drake.systems.world_state_logger import WorldStateLogger
from dgg_drake.systems.world_state_system import WorldStateSystem
from dgg_drake.world import ARM_JOINT_NAMES, World

PLANT_TIME_STEP = 0.001
"""Discrete time step of the MultibodyPlant [s]."""

FINGER_OPENING = 0.04
"""Each finger joint's position [m] (0 closed .. 0.05 open); the fingers stay open (kinematic grasp)."""

CONTROLLER_KP, CONTROLLER_KD = 400.0, 40.0
"""InverseDynamicsController gains per joint [1/s^2], [1/s]: critically damped, fast next to the
plans' time scale of seconds."""


@dataclass
class SimulationDiagram:
    """The built Diagram and handles to the parts that callers inspect."""

    diagram: Diagram
    plant: MultibodyPlant
    scene_graph: object
    fetch: object  # ModelInstanceIndex of the robot
    scene_objects: SceneObjects
    language_source: LanguageEventSource
    world_state: WorldStateSystem
    world_logger: WorldStateLogger
    clearance_monitor: ClearanceMonitor
    initial_world: World
    initial_plant_positions: np.ndarray
    visualizer: MeshcatVisualizer | None = None
    meshcat: Meshcat | None = None

    def create_simulator(self) -> Simulator:
        """A Simulator with the robot at the scenario's initial configuration."""
        simulator = Simulator(self.diagram)
        context = simulator.get_mutable_context()
        self.plant.SetPositions(
            self.plant.GetMyMutableContextFromRoot(context), self.initial_plant_positions
        )
        self.world_logger.reset()
        self.clearance_monitor.reset()
        simulator.Initialize()
        return simulator


def MakeDiagram(scenario: Scenario, *, meshcat: Meshcat | None = None) -> SimulationDiagram:
    """Builds the simulation Diagram of `scenario`.

    Args:
        scenario: A validated Scenario.
        meshcat: If given, a MeshcatVisualizer draws the robot and the objects in it.

    Returns:
        The SimulationDiagram (call create_simulator() to run it).
    """
    builder = DiagramBuilder()
    plant, scene_graph = AddMultibodyPlantSceneGraph(builder, PLANT_TIME_STEP)
    plant.set_name("plant")
    scene_graph.set_name("scene_graph")
    robot = fetch.AddFetch(plant, scenario.robot.base_pose.to_rigid_transform())
    plant.Finalize()

    q_arm = np.array([scenario.robot.initial_positions[name] for name in ARM_JOINT_NAMES])
    q0 = fetch.fetch_plant_positions(plant, robot, q_arm, scenario.robot.torso_lift, FINGER_OPENING)
    arm_q = fetch.arm_joint_indices(plant, robot)
    arm_v = np.array([plant.GetJointByName(n, robot).velocity_start() for n in ARM_JOINT_NAMES])
    gripper = plant.GetBodyByName(fetch.GRIPPER_FRAME, robot)
    fingers = [plant.GetJointByName(j, robot).child_body().index() for j in fetch.FINGER_JOINTS]

    initial_world = World.from_scenario(scenario, X_WG=_gripper_pose(plant, gripper, q0))

    scene_objects = builder.AddSystem(
        SceneObjects(initial_world, scene_graph, plant, gripper.index())
    )
    builder.Connect(
        scene_objects.GetOutputPort("geometry_pose"),
        scene_graph.get_source_pose_port(scene_objects.source_id),
    )
    builder.Connect(plant.get_body_poses_output_port(), scene_objects.GetInputPort("body_poses"))
    # The objects are kinematic: the plant must never compute contact with them.
    robot_geometries = GeometrySet(
        [g for b in plant.GetBodyIndices(robot) for g in plant.GetCollisionGeometriesForBody(plant.get_body(b))]
    )
    scene_graph.collision_filter_manager().Apply(
        CollisionFilterDeclaration().ExcludeBetween(robot_geometries, GeometrySet(scene_objects.geometry_ids))
    )

    language_source = builder.AddSystem(
        LanguageEventSource([(e.time, e.text) for e in scenario.language])
    )

    world_state = builder.AddSystem(
        WorldStateSystem(plant, initial_world, arm_q, arm_v, gripper.index())
    )
    builder.Connect(plant.get_state_output_port(), world_state.GetInputPort("robot_state"))
    builder.Connect(plant.get_body_poses_output_port(), world_state.GetInputPort("body_poses"))
    builder.Connect(
        plant.get_body_spatial_velocities_output_port(),
        world_state.GetInputPort("body_spatial_velocities"),
    )
    builder.Connect(scene_objects.GetOutputPort("object_poses"), world_state.GetInputPort("object_poses"))
    builder.Connect(scene_objects.GetOutputPort("holding"), world_state.GetInputPort("holding"))

    world_logger = builder.AddSystem(WorldStateLogger())
    builder.Connect(world_state.GetOutputPort("world_state"), world_logger.GetInputPort("world_state"))

    clearance_monitor = builder.AddSystem(
        ClearanceMonitor(plant, scene_graph, initial_world, [gripper.index(), *fingers])
    )
    builder.Connect(plant.get_body_poses_output_port(), clearance_monitor.GetInputPort("body_poses"))
    builder.Connect(
        scene_objects.GetOutputPort("object_poses"), clearance_monitor.GetInputPort("object_poses")
    )
    builder.Connect(scene_objects.GetOutputPort("holding"), clearance_monitor.GetInputPort("holding"))

    # Until the planner drives it, the arm holds its initial configuration.
    # TODO(issue 3): the TrajectoryOptimizer's `trajectory` output replaces this source.
    hold = builder.AddSystem(ConstantValueSource(Value(PiecewisePolynomial(q_arm.reshape(-1, 1)))))
    hold.set_name("initial_pose_trajectory")
    tracker = builder.AddSystem(TrajectoryTracker(arm_q, q0))
    builder.Connect(hold.get_output_port(), tracker.GetInputPort("trajectory"))

    n = plant.num_positions()
    controller = builder.AddSystem(
        InverseDynamicsController(
            plant,
            kp=np.full(n, CONTROLLER_KP),
            ki=np.zeros(n),
            kd=np.full(n, CONTROLLER_KD),
            has_reference_acceleration=True,
        )
    )
    controller.set_name("inverse_dynamics_controller")
    builder.Connect(plant.get_state_output_port(), controller.get_input_port_estimated_state())
    builder.Connect(tracker.GetOutputPort("desired_state"), controller.get_input_port_desired_state())
    builder.Connect(
        tracker.GetOutputPort("desired_acceleration"),
        controller.get_input_port_desired_acceleration(),
    )
    builder.Connect(controller.get_output_port_control(), plant.get_actuation_input_port())

    visualizer = None
    if meshcat is not None:
        visualizer = MeshcatVisualizer.AddToBuilder(
            builder, scene_graph, meshcat, MeshcatVisualizerParams(role=Role.kIllustration)
        )

    diagram = builder.Build()
    diagram.set_name(f"dgg_drake_{scenario.name}")
    return SimulationDiagram(
        diagram=diagram,
        plant=plant,
        scene_graph=scene_graph,
        fetch=robot,
        scene_objects=scene_objects,
        language_source=language_source,
        world_state=world_state,
        world_logger=world_logger,
        clearance_monitor=clearance_monitor,
        initial_world=initial_world,
        initial_plant_positions=q0,
        visualizer=visualizer,
        meshcat=meshcat,
    )


def _gripper_pose(plant, gripper_body, q):
    context = plant.CreateDefaultContext()
    plant.SetPositions(context, q)
    return plant.EvalBodyPoseInWorld(context, gripper_body)
