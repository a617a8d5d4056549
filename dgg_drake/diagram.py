r"""Builds the simulation Diagram of a Scenario.

    LanguageEventSource --command--> GroundingSystem --grounding--> ConstraintMapper
                                        ^ (DGG)                        | (task state)   \ grasp
                                        |                    cost_parameters            v
    MultibodyPlant(Fetch) + SceneGraph <-+------------------------------|------- SceneObjects
          | state, body poses            | world_state                  v   (kinematic boxes)
          +----------> WorldStateSystem -+--------------------> TrajectoryOptimizer
                                                                        | trajectory
    plant <-- InverseDynamicsController <--desired_state-- TrajectoryTracker
    ClearanceMonitor (robot vs objects), WorldStateLogger, MeshcatVisualizer (optional)

The Fetch's base is welded at the scenario's base pose and its torso is held at the scenario's
height; the scene's objects are kinematic (see systems/scene_objects.py for why).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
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

from dgg_drake import fetch, paths
from dgg_drake.grounding.dgg import Grounder
from dgg_drake.mapping import instructions_from_grounding
from dgg_drake.planning.optimizer import PlannerOptions
from dgg_drake.scenario import Scenario
from dgg_drake.systems.clearance_monitor import ClearanceMonitor
from dgg_drake.systems.constraint_mapper import ConstraintMapper
from dgg_drake.systems.grounding_system import GroundingSystem
from dgg_drake.systems.language_event_source import LanguageEventSource
from dgg_drake.systems.pipeline_logger import PipelineLogger
from dgg_drake.systems.plan_logger import PlanLogger
from dgg_drake.systems.scene_objects import SceneObjects
from dgg_drake.systems.trajectory_optimizer import TrajectoryOptimizer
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
    grounding: GroundingSystem
    mapper: ConstraintMapper
    optimizer: TrajectoryOptimizer
    world_state: WorldStateSystem
    world_logger: WorldStateLogger
    pipeline_logger: PipelineLogger
    clearance_monitor: ClearanceMonitor
    plan_logger: PlanLogger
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
        self.pipeline_logger.reset()
        self.plan_logger.reset()
        self.clearance_monitor.reset()
        simulator.Initialize()
        return simulator


def MakeDiagram(scenario: Scenario, *, meshcat: Meshcat | None = None, grounder: Grounder | None = None,
                planner_options: PlannerOptions | None = None) -> SimulationDiagram:
    """Builds the simulation Diagram of `scenario`.

    Args:
        scenario: A validated Scenario.
        meshcat: If given, a MeshcatVisualizer draws the robot and the objects in it.
        grounder: The grounding model; defaults to the shipped one (dgg_drake/grounding/default_model).
        planner_options: Settings of the trajectory optimiser; defaults to PlannerOptions().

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
    # The objects are kinematic: the plant must never compute contact with them, neither with the
    # robot nor among themselves (it only knows its own geometry).
    robot_geometries = GeometrySet(
        [g for b in plant.GetBodyIndices(robot) for g in plant.GetCollisionGeometriesForBody(plant.get_body(b))]
    )
    object_geometries = GeometrySet(scene_objects.geometry_ids)
    scene_graph.collision_filter_manager().Apply(
        CollisionFilterDeclaration()
        .ExcludeBetween(robot_geometries, object_geometries)
        .ExcludeWithin(object_geometries)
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

    if grounder is None:
        grounder = Grounder.load(paths.DEFAULT_GROUNDING_MODEL_DIR)
    grounding = builder.AddSystem(GroundingSystem(grounder, initial_world))
    builder.Connect(language_source.GetOutputPort("command"), grounding.GetInputPort("command"))
    builder.Connect(world_state.GetOutputPort("world_state"), grounding.GetInputPort("world_state"))

    mapper = builder.AddSystem(ConstraintMapper(initial_world, instructions_from_grounding))
    builder.Connect(grounding.GetOutputPort("grounding"), mapper.GetInputPort("grounding"))
    builder.Connect(world_state.GetOutputPort("world_state"), mapper.GetInputPort("world_state"))
    builder.Connect(mapper.GetOutputPort("grasp"), scene_objects.GetInputPort("grasp"))

    optimizer = builder.AddSystem(
        TrajectoryOptimizer(initial_world, planner_options or PlannerOptions())
    )
    builder.Connect(mapper.GetOutputPort("cost_parameters"), optimizer.GetInputPort("cost_parameters"))
    builder.Connect(world_state.GetOutputPort("world_state"), optimizer.GetInputPort("world_state"))
    builder.Connect(optimizer.GetOutputPort("plan_report"), mapper.GetInputPort("plan_report"))

    builder.Connect(mapper.GetOutputPort("grasp_target"), clearance_monitor.GetInputPort("grasp_target"))

    pipeline_logger = builder.AddSystem(PipelineLogger())
    builder.Connect(grounding.GetOutputPort("grounding"), pipeline_logger.GetInputPort("grounding"))
    for port in ("mapping_report", "cost_parameters"):
        builder.Connect(mapper.GetOutputPort(port), pipeline_logger.GetInputPort(port))
    builder.Connect(optimizer.GetOutputPort("plan_report"), pipeline_logger.GetInputPort("plan_report"))

    plan_logger = builder.AddSystem(PlanLogger())  # the replay draws each adopted plan
    for port in ("plan_report", "trajectory"):
        builder.Connect(optimizer.GetOutputPort(port), plan_logger.GetInputPort(port))

    tracker = builder.AddSystem(TrajectoryTracker(arm_q, q0))
    builder.Connect(optimizer.GetOutputPort("trajectory"), tracker.GetInputPort("trajectory"))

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
        grounding=grounding,
        mapper=mapper,
        optimizer=optimizer,
        world_state=world_state,
        world_logger=world_logger,
        pipeline_logger=pipeline_logger,
        clearance_monitor=clearance_monitor,
        plan_logger=plan_logger,
        initial_world=initial_world,
        initial_plant_positions=q0,
        visualizer=visualizer,
        meshcat=meshcat,
    )


def _gripper_pose(plant, gripper_body, q):
    context = plant.CreateDefaultContext()
    plant.SetPositions(context, q)
    return plant.EvalBodyPoseInWorld(context, gripper_body)
