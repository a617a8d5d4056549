r"""Builds the simulation Diagram of a Scenario.

    LanguageEventSource --command--> GroundingSystem --grounding--> ConstraintMapper
                                        ^ (DGG)                        | (task state)   \ grasp
                                        |                    cost_parameters            v
    MultibodyPlant(Fetch + objects) + SceneGraph ---------------|---- PhysicalObjects (welds)
          | state, body poses            | world_state             |     or SceneObjects (kinematic)
          +----------> WorldStateSystem -+--------------------> TrajectoryOptimizer
                                                                        | trajectory
    plant <-- InverseDynamicsController(robot) <--desired_state-- TrajectoryTracker
    ClearanceMonitor (robot vs objects), WorldStateLogger, MeshcatVisualizer (optional)

The Fetch's base is welded at the scenario's base pose and its torso is held at the scenario's
height. With DiagramConfig.physics the scene's objects are bodies of the same plant (furniture
welded, the rest free; systems/scene_bodies.py) and a grasp is a weld constraint
(systems/physical_objects.py); the controller drives the robot's model instance through a plant
of the robot alone. Without it they are kinematic boxes beside the plant (systems/scene_objects.py).
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace

import numpy as np
from pydrake.geometry import (
    CollisionFilterDeclaration,
    GeometrySet,
    Meshcat,
    MeshcatVisualizer,
    MeshcatVisualizerParams,
    Role,
)
from pydrake.multibody.plant import (
    AddMultibodyPlantSceneGraph,
    ContactModel,
    DiscreteContactApproximation,
    MultibodyPlant,
)
from pydrake.systems.analysis import ResetIntegratorFromFlags, Simulator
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
from dgg_drake.systems.physical_objects import PhysicalObjects
from dgg_drake.systems.pipeline_logger import PipelineLogger
from dgg_drake.systems.plan_logger import PlanLogger
from dgg_drake.systems.scene_bodies import AddSceneBodies
from dgg_drake.systems.scene_objects import SceneObjects
from dgg_drake.systems.trajectory_optimizer import TrajectoryOptimizer
from dgg_drake.systems.trajectory_tracker import TrajectoryTracker
from dgg_drake.systems.world_state_logger import WorldStateLogger
from dgg_drake.systems.world_state_system import WorldStateSystem
from dgg_drake.world import ARM_JOINT_NAMES, World


@dataclass(frozen=True)
class PeriodicEvent:
    """A periodic event's period and offset [s]."""

    period: float
    offset: float


@dataclass(frozen=True)
class DiagramConfig:
    """Every setting of the simulation Diagram that is not in the Scenario, in one table.

    The periodic updates are ordered within each 10 ms tick by their offsets, because events at one
    instant see the state from before that instant's updates: the scene objects move (0 ms), the
    grounding reads a language event that fired at the tick (1 ms), the mapper reads the grounding
    (2 ms), the optimiser reads the mapper's cost parameters (6 ms), the pipeline logger records what
    all of them did (9 ms). The language events fire at the scenario's times (multiples of 10 ms
    are on the tick, before the grounding's update). Samplers publish and change nothing.

    Attributes:
        plant_time_step: Discrete time step of the MultibodyPlant with kinematic objects [s].
        physics: The scene's objects are bodies of the plant (systems/scene_bodies.py) and grasps
            weld constraints (systems/physical_objects.py); False: kinematic SceneGraph boxes
            (systems/scene_objects.py).
        physics_time_step: The plant's time step with physics [s]. SAP with the objects' contacts
            at 2 ms cost what the kinematic plant did at 1 ms (pick_leftmost_green, 8 s simulated,
            side by side: 67 s and 70 s of wall time on a loaded machine; at 1 ms 113 s), and a
            block rests within 0.1 mm of where it stands.
        finger_opening: Each finger joint's position [m] (0 closed .. 0.05 open); the fingers stay
            open (kinematic grasp).
        controller_kp, controller_kd: InverseDynamicsController gains per joint [1/s^2], [1/s]:
            critically damped, fast next to the plans' time scale of seconds.
        planner_options: Settings of the trajectory optimiser.
        planning_latency: Fixed time from a plan request to the moment the plan takes effect [s]
            (reproducible runs); None: each plan's measured wall time (see TrajectoryOptimizer).
        scene_objects, grounding, mapper, optimizer: Their periodic unrestricted updates.
        pipeline_logger, world_logger, clearance_monitor: Their periodic publish (sampling) events.
    """

    plant_time_step: float = 0.001
    physics: bool = False
    physics_time_step: float = 0.002
    finger_opening: float = 0.04
    controller_kp: float = 400.0
    controller_kd: float = 40.0
    planner_options: PlannerOptions = field(default_factory=PlannerOptions)
    planning_latency: float | None = None
    scene_objects: PeriodicEvent = PeriodicEvent(0.01, 0.0)
    grounding: PeriodicEvent = PeriodicEvent(0.01, 0.001)
    mapper: PeriodicEvent = PeriodicEvent(0.01, 0.002)
    optimizer: PeriodicEvent = PeriodicEvent(0.01, 0.006)
    pipeline_logger: PeriodicEvent = PeriodicEvent(0.01, 0.009)
    world_logger: PeriodicEvent = PeriodicEvent(0.02, 0.0)
    clearance_monitor: PeriodicEvent = PeriodicEvent(0.02, 0.0)

    def __post_init__(self):
        if self.planning_latency is not None and not self.planning_latency >= 0:
            raise ValueError(f"DiagramConfig.planning_latency must be >= 0 s or None, got {self.planning_latency}")


@dataclass
class SimulationDiagram:
    """The built Diagram and handles to the parts that callers inspect."""

    diagram: Diagram
    plant: MultibodyPlant
    scene_graph: object
    fetch: object  # ModelInstanceIndex of the robot
    scene_objects: SceneObjects | None  # kinematic objects (DiagramConfig.physics False)
    physical_objects: PhysicalObjects | None  # objects as plant bodies (DiagramConfig.physics True)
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
    simulator: Simulator | None = None  # the latest create_simulator()'s

    def clearance_log(self):
        """The ClearanceMonitor's log of the latest simulator's run."""
        return self._log_of(self.clearance_monitor)

    def worlds(self) -> list[World]:
        """The Worlds the WorldStateLogger sampled in the latest simulator's run, in time order."""
        return self._log_of(self.world_logger)

    def pipeline_log(self):
        """The PipelineLogger's PipelineLog of the latest simulator's run."""
        return self._log_of(self.pipeline_logger)

    def plans(self) -> list:
        """(time, PlanReport, trajectory) of every plan adopted in the latest simulator's run."""
        return self._log_of(self.plan_logger).plans

    def _log_of(self, system):
        return system.GetLog(system.GetMyContextFromRoot(self.simulator.get_context()))

    def grasp_attempts(self) -> list:
        """The grasps the latest simulator's run tried (PhysicalObjects.GraspAttempt); empty for
        kinematic objects, whose grasps cannot fail."""
        if self.physical_objects is None:
            return []
        context = self.physical_objects.GetMyContextFromRoot(self.simulator.get_context())
        return list(self.physical_objects.GetOutputPort("grasps").Eval(context))

    def create_simulator(self) -> Simulator:
        """A Simulator with the robot at the scenario's initial configuration."""
        simulator = Simulator(self.diagram)
        # The diagram's only continuous state is the controller's PID integral, which ki = 0 leaves
        # unused: one explicit Euler step per plant step integrates it. The default error-controlled
        # RK3 evaluated the tracker and the controller at ~2 more times per plant step (65% of the
        # tracker's evaluations; the same results: docs/benchmark.md).
        ResetIntegratorFromFlags(simulator, "explicit_euler", self.plant.time_step())
        context = simulator.get_mutable_context()
        plant_context = self.plant.GetMyMutableContextFromRoot(context)
        self.plant.SetPositions(plant_context, self.initial_plant_positions)
        if self.physical_objects is not None:  # the grasp welds' status lives in the plant context
            self.physical_objects.apply(plant_context)
        simulator.Initialize()
        self.simulator = simulator
        return simulator


EXPORTED_OUTPUTS = (
    "query_object",
    "robot_state",
    "body_poses",
    "command",
    "grounding",
    "cost_parameters",
    "trajectory",
    "desired_state",
    "world_state",
)
"""The Diagram's output ports, by stable name: SceneGraph's QueryObject, the Fetch's state [q; v]
(its model instance's positions and velocities), every body's pose in W, the spoken commands
(LanguageEventSource), the GroundingResult, the cost parameters H, the adopted trajectory, the
tracker's desired state and the WorldState. The Diagram has no input ports: the scenario's language
events drive it."""


def MakeDiagram(
    scenario: Scenario,
    *,
    meshcat: Meshcat | None = None,
    grounder: Grounder | None = None,
    planner_options: PlannerOptions | None = None,
    config: DiagramConfig | None = None,
) -> SimulationDiagram:
    """Builds the simulation Diagram of `scenario`.

    Args:
        scenario: A validated Scenario.
        meshcat: If given, a MeshcatVisualizer draws the robot and the objects in it.
        grounder: The grounding model; defaults to the shipped one (dgg_drake/grounding/default_model).
        planner_options: Settings of the trajectory optimiser; overrides config.planner_options.
        config: The Diagram's settings (DiagramConfig() if None).

    Returns:
        The SimulationDiagram (call create_simulator() to run it).
    """
    config = config or DiagramConfig()
    if planner_options is not None:
        config = replace(config, planner_options=planner_options)
    builder = DiagramBuilder()
    plant, scene_graph = AddMultibodyPlantSceneGraph(
        builder, config.physics_time_step if config.physics else config.plant_time_step
    )
    plant.set_name("plant")
    scene_graph.set_name("scene_graph")
    if config.physics:
        plant.set_discrete_contact_approximation(DiscreteContactApproximation.kSap)  # welds need SAP
        plant.set_contact_model(ContactModel.kPoint)
    X_WB = scenario.robot.base_pose.to_rigid_transform()
    robot = fetch.AddFetch(plant, X_WB)
    gripper = plant.GetBodyByName(fetch.GRIPPER_FRAME, robot)
    bodies = None
    if config.physics:
        bodies = AddSceneBodies(plant, scene_graph, scenario, gripper, fetch.initial_gripper_pose(scenario.robot))
    # The robot's links do not touch each other in the simulation, in either mode: the planner keeps
    # them apart (its dense check counts self-collision), and the ready pose of five scenarios starts
    # with the upper arm 28 mm inside the head's box. SAP resolved that by kicking the arm to 1.2 rad/s
    # in one 2 ms step; the kinematic plant's contact moved the gripper 29 mm with no command at all.
    robot_geometries = [
        g for b in plant.GetBodyIndices(robot) for g in plant.GetCollisionGeometriesForBody(plant.get_body(b))
    ]
    scene_graph.collision_filter_manager().Apply(
        CollisionFilterDeclaration().ExcludeWithin(GeometrySet(robot_geometries))
    )
    # Outputs from the current state, not sampled into abstract state at every step: a sampled plant
    # steps by an unrestricted update, and each one coinciding with another system's update made
    # that system's state look changed (the optimiser's trajectory was rebuilt 100 times a second).
    plant.SetUseSampledOutputPorts(False)
    plant.Finalize()

    q_arm = np.array([scenario.robot.initial_positions[name] for name in ARM_JOINT_NAMES])
    q0 = fetch.fetch_plant_positions(plant, robot, q_arm, scenario.robot.torso_lift, config.finger_opening)
    arm_v = np.array([plant.GetJointByName(n, robot).velocity_start() for n in ARM_JOINT_NAMES])
    fingers = [plant.GetJointByName(j, robot).child_body().index() for j in fetch.FINGER_JOINTS]

    plant_context = plant.CreateDefaultContext()
    plant.SetPositions(plant_context, q0)
    initial_world = World.from_scenario(scenario, X_WG=plant.EvalBodyPoseInWorld(plant_context, gripper))
    if bodies is not None:  # an object held from the start is where its weld puts it
        initial_world = initial_world.with_object_poses(
            {b.name: plant.EvalBodyPoseInWorld(plant_context, plant.get_body(b.body_index)) for b in bodies}
        )

    scene_objects = physical_objects = None
    if bodies is not None:
        objects = physical_objects = builder.AddNamedSystem(
            "physical_objects",
            PhysicalObjects(
                plant,
                bodies,
                gripper.index(),
                config.finger_opening,
                update_period=_on_tick(config.scene_objects),
            ),
        )
    else:
        objects = scene_objects = builder.AddNamedSystem(
            "scene_objects",
            SceneObjects(
                initial_world,
                scene_graph,
                plant,
                gripper.index(),
                update_period=_on_tick(config.scene_objects),
            ),
        )
        builder.Connect(
            scene_objects.GetOutputPort("geometry_pose"),
            scene_graph.get_source_pose_port(scene_objects.source_id),
        )
        # The objects are kinematic: the plant must never compute contact with them, neither with
        # the robot nor among themselves (it only knows its own geometry).
        robot_geometries = GeometrySet(
            [g for b in plant.GetBodyIndices(robot) for g in plant.GetCollisionGeometriesForBody(plant.get_body(b))]
        )
        object_geometries = GeometrySet(scene_objects.geometry_ids)
        scene_graph.collision_filter_manager().Apply(
            CollisionFilterDeclaration()
            .ExcludeBetween(robot_geometries, object_geometries)
            .ExcludeWithin(object_geometries)
        )
    builder.Connect(plant.get_body_poses_output_port(), objects.GetInputPort("body_poses"))

    language_source = builder.AddNamedSystem(
        "language_event_source", LanguageEventSource([(e.time, e.text) for e in scenario.language])
    )

    arm_q = fetch.arm_joint_indices(plant, robot)
    world_state = builder.AddNamedSystem(
        "world_state", WorldStateSystem(plant, initial_world, arm_q, arm_v, gripper.index())
    )
    builder.Connect(plant.get_state_output_port(), world_state.GetInputPort("robot_state"))
    builder.Connect(plant.get_body_poses_output_port(), world_state.GetInputPort("body_poses"))
    builder.Connect(
        plant.get_body_spatial_velocities_output_port(),
        world_state.GetInputPort("body_spatial_velocities"),
    )
    builder.Connect(objects.GetOutputPort("object_poses"), world_state.GetInputPort("object_poses"))
    builder.Connect(objects.GetOutputPort("holding"), world_state.GetInputPort("holding"))

    world_logger = builder.AddNamedSystem(
        "world_state_logger", WorldStateLogger(initial_world, period=_on_tick(config.world_logger))
    )
    builder.Connect(world_state.GetOutputPort("world_state"), world_logger.GetInputPort("world_state"))

    clearance_monitor = builder.AddNamedSystem(
        "clearance_monitor",
        ClearanceMonitor(
            plant,
            scene_graph,
            initial_world,
            [gripper.index(), *fingers],
            scene_objects.object_geometries if bodies is None else {b.name: b.collision_geometries for b in bodies},
            period=_on_tick(config.clearance_monitor),
        ),
    )
    builder.Connect(scene_graph.get_query_output_port(), clearance_monitor.GetInputPort("query"))
    builder.Connect(objects.GetOutputPort("object_poses"), clearance_monitor.GetInputPort("object_poses"))
    builder.Connect(objects.GetOutputPort("holding"), clearance_monitor.GetInputPort("holding"))

    if grounder is None:
        grounder = Grounder.load(paths.DEFAULT_GROUNDING_MODEL_DIR)
    grounding = builder.AddNamedSystem(
        "grounding",
        GroundingSystem(grounder, initial_world, period=config.grounding.period, offset=config.grounding.offset),
    )
    builder.Connect(language_source.GetOutputPort("command"), grounding.GetInputPort("command"))
    builder.Connect(world_state.GetOutputPort("world_state"), grounding.GetInputPort("world_state"))

    mapper = builder.AddNamedSystem(
        "constraint_mapper",
        ConstraintMapper(
            initial_world,
            instructions_from_grounding,
            period=config.mapper.period,
            offset=config.mapper.offset,
        ),
    )
    builder.Connect(grounding.GetOutputPort("grounding"), mapper.GetInputPort("grounding"))
    builder.Connect(world_state.GetOutputPort("world_state"), mapper.GetInputPort("world_state"))
    builder.Connect(mapper.GetOutputPort("grasp"), objects.GetInputPort("grasp"))
    if bodies is not None:  # grasps of bodies can close on nothing; the mapper reacts
        builder.Connect(objects.GetOutputPort("grasps"), mapper.GetInputPort("grasp_attempts"))

    optimizer = builder.AddNamedSystem(
        "trajectory_optimizer",
        TrajectoryOptimizer(
            initial_world,
            config.planner_options,
            period=config.optimizer.period,
            offset=config.optimizer.offset,
            planning_latency=config.planning_latency,
        ),
    )
    builder.Connect(mapper.GetOutputPort("cost_parameters"), optimizer.GetInputPort("cost_parameters"))
    builder.Connect(world_state.GetOutputPort("world_state"), optimizer.GetInputPort("world_state"))
    builder.Connect(optimizer.GetOutputPort("plan_report"), mapper.GetInputPort("plan_report"))

    builder.Connect(mapper.GetOutputPort("grasp_target"), clearance_monitor.GetInputPort("grasp_target"))
    builder.Connect(mapper.GetOutputPort("grasp_target"), world_state.GetInputPort("grasp_target"))

    pipeline_logger = builder.AddNamedSystem(
        "pipeline_logger", PipelineLogger(period=config.pipeline_logger.period, offset=config.pipeline_logger.offset)
    )
    builder.Connect(grounding.GetOutputPort("grounding"), pipeline_logger.GetInputPort("grounding"))
    for port in ("mapping_report", "cost_parameters"):
        builder.Connect(mapper.GetOutputPort(port), pipeline_logger.GetInputPort(port))
    builder.Connect(optimizer.GetOutputPort("plan_report"), pipeline_logger.GetInputPort("plan_report"))

    plan_logger = builder.AddNamedSystem("plan_logger", PlanLogger())  # the replay draws each adopted plan
    for port in ("plan_report", "trajectory"):
        builder.Connect(optimizer.GetOutputPort(port), plan_logger.GetInputPort(port))

    # The controller drives the robot alone: a plant of the same Fetch model (its q is the robot
    # instance's q of the simulation plant, in the same order).
    control_plant = MultibodyPlant(0.0)
    control_robot = fetch.AddFetch(control_plant, X_WB)
    control_plant.Finalize()
    assert control_plant.GetPositionNames(control_robot) == plant.GetPositionNames(robot)
    tracker = builder.AddNamedSystem(
        "trajectory_tracker",
        TrajectoryTracker(
            fetch.arm_joint_indices(control_plant, control_robot), plant.GetPositions(plant_context, robot)
        ),
    )
    builder.Connect(optimizer.GetOutputPort("trajectory"), tracker.GetInputPort("trajectory"))

    n = control_plant.num_positions()
    controller = builder.AddNamedSystem(
        "inverse_dynamics_controller",
        InverseDynamicsController(
            control_plant,
            kp=np.full(n, config.controller_kp),
            ki=np.zeros(n),
            kd=np.full(n, config.controller_kd),
            has_reference_acceleration=True,
        ),
    )
    builder.Connect(plant.get_state_output_port(robot), controller.get_input_port_estimated_state())
    builder.Connect(tracker.GetOutputPort("desired_state"), controller.get_input_port_desired_state())
    builder.Connect(
        tracker.GetOutputPort("desired_acceleration"),
        controller.get_input_port_desired_acceleration(),
    )
    builder.Connect(controller.get_output_port_control(), plant.get_actuation_input_port(robot))

    visualizer = None
    if meshcat is not None:
        visualizer = MeshcatVisualizer.AddToBuilder(
            builder, scene_graph, meshcat, MeshcatVisualizerParams(role=Role.kIllustration)
        )

    # The exported ports (EXPORTED_OUTPUTS), so the Diagram can be nested in a bigger one.
    exported = {
        "query_object": scene_graph.get_query_output_port(),
        "robot_state": plant.get_state_output_port(robot),
        "body_poses": plant.get_body_poses_output_port(),
        "command": language_source.GetOutputPort("command"),
        "grounding": grounding.GetOutputPort("grounding"),
        "cost_parameters": mapper.GetOutputPort("cost_parameters"),
        "trajectory": optimizer.GetOutputPort("trajectory"),
        "desired_state": tracker.GetOutputPort("desired_state"),
        "world_state": world_state.GetOutputPort("world_state"),
    }
    assert tuple(exported) == EXPORTED_OUTPUTS
    for name, port in exported.items():
        builder.ExportOutput(port, name)
    diagram = builder.Build()
    diagram.set_name(f"dgg_drake_{scenario.name}")
    return SimulationDiagram(
        diagram=diagram,
        plant=plant,
        scene_graph=scene_graph,
        fetch=robot,
        scene_objects=scene_objects,
        physical_objects=physical_objects,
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


def _on_tick(event: PeriodicEvent) -> float:
    """The period of a system whose events always run at offset 0 (they take no offset)."""
    if event.offset != 0.0:
        raise ValueError(f"this system's periodic event has no offset; got {event}")
    return event.period
