"""Our own Fetch model (models/fetch/fetch.sdf) and the small API the rest of the code uses.

The model has a welded base: `AddFetch` parses the SDF file and welds base_link to the world, which
leaves 10 actuated degrees of freedom (torso_lift_joint, the 7 arm joints, the 2 finger joints), so
`num_positions == num_actuators == 10` for a plant holding only the robot.

Frames: W is the world, B the robot's base_link, G gripper_link (the end effector; its +x axis
points out of the palm). Lengths in metres, angles in radians.

Every number in the model comes from models/fetch/KINEMATICS.md (our tables of the fetch_description
0.8.3 URDF and fetch_moveit_config joint_limits.yaml); models/fetch/README.md says how the SDF file is
built from them and what was simplified.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from pydrake.math import RigidTransform
from pydrake.multibody.parsing import Parser
from pydrake.multibody.plant import MultibodyPlant
from pydrake.multibody.tree import ModelInstanceIndex

from dgg_drake import paths
from dgg_drake.world import ARM_JOINT_NAMES, NUM_ARM_JOINTS, TUCKED_ARM_POSITIONS  # noqa: F401 (fetch.TUCKED_ARM_POSITIONS)

FETCH_ARM_JOINTS = ARM_JOINT_NAMES
"""The paper's 7 arm joints, shoulder_pan .. wrist_roll, in the order used for arm q and v."""

TORSO_JOINT = "torso_lift_joint"
"""The prismatic torso joint (0 .. 0.38615 m); the paper's scenarios hold it fixed."""

FINGER_JOINTS = ("r_gripper_finger_joint", "l_gripper_finger_joint")
"""Prismatic finger joints, each 0 (closed) .. 0.05 m (open), moving away from gripper_link's x."""

BASE_FRAME = "base_link"
GRIPPER_FRAME = "gripper_link"

GRIPPER_FINGERTIP_REACH = 0.031
"""The fingertips reach this far past gripper_link's origin along its +x axis [m] (the finger boxes'
max x in models/fetch/KINEMATICS.md, "Links")."""

GRIPPER_PALM_OFFSET = 0.032
"""gripper_link's own (palm) box ends this far behind its origin, at x = -0.032 m
(models/fetch/KINEMATICS.md): a grasped object's top must stay below it."""

FINGER_PAD_INNER_Y = 0.015425 - 0.008575 - 0.0072
"""Where a finger pad's inner face sits, along the finger's opening axis, from gripper_link's x axis
with the finger joint at 0 [m] (models/fetch/fetch.sdf: the finger joint at 0.015425 m, its box
centre 0.008575 m back towards the axis, half its 0.0144 m width): negative, the closed pads overlap."""

GRIPPER_PAD_LENGTH = (-0.029, GRIPPER_FINGERTIP_REACH)
"""The finger pads' extent along gripper_link's +x axis [m] (box centre 0.001 m, length 0.06 m)."""


def finger_pad_gap(finger_position: float) -> float:
    """The distance between the two finger pads' inner faces [m] with each finger joint at
    `finger_position` [m] (0.0793 m at the simulation's opening of 0.04 m)."""
    return 2.0 * (finger_position + FINGER_PAD_INNER_Y)


GRIPPER_UP_AXIS_G = np.array([-1.0, 0.0, 0.0])
"""The gripper's "up" axis in gripper_link's frame: -x, back out of the palm. It points up when the
gripper points down, as in a top-down grasp, so the up-vector cost with target (0, 0, 1) keeps the
gripper (and what it holds from above) upright."""

ARM_ACCELERATION_LIMITS = np.array([1.5, 1.0, 1.5, 1.5, 1.5, 2.5, 2.5])
"""(7,) symmetric arm acceleration limits [rad/s^2] in FETCH_ARM_JOINTS order.

The URDF has no acceleration limits; these are the `max_acceleration` values of Fetch's MoveIt
configuration (fetch_moveit_config/config/joint_limits.yaml), as listed in the "max vel / acc
MoveIt" column of models/fetch/KINEMATICS.md. fetch.sdf carries the same numbers as
drake:acceleration, so `plant.GetAccelerationUpperLimits()` agrees (a test checks it).
"""

TUCKED_TORSO_LIFT = 0.05
"""torso_lift_joint position [m] of the tucked pose."""

READY_ARM_POSITIONS = np.array([0.211, -0.686, -1.384, 1.392, 0.856, 1.549, 0.04])
"""(7,) a ready arm [rad]: with torso_lift 0.2 the gripper points straight down at (0.555, -0.205,
0.895) m in base_link, over the front of a table, and every link is at least 6 cm from the rest of
the robot. Found here by inverse kinematics (Drake's InverseKinematics: position, angle between
vectors and MinimumDistanceLowerBoundConstraint(0.06) on the planning model, with no objects).
The planner passes through it when it must unfold the arm from a pose far away (e.g. tucked) and
seeds IK there. (An earlier ready pose, (-0.346, -1.208, -0.028, 1.574, 0.009, 1.184, 0), which
some scenarios start from, has the upper arm 2.9 cm inside the head's box.)"""

# Positions handed in a little outside a joint's range by a solver's round-off are accepted.
_LIMIT_TOLERANCE = 1e-9


def AddFetch(
    plant: MultibodyPlant,
    X_WB: RigidTransform = RigidTransform(),  # noqa: B008 (only read, never changed)
    name: str = "fetch",
    sdf_path: Path | str | None = None,
) -> ModelInstanceIndex:
    """Adds the Fetch model to `plant` and welds its base_link to the world.

    If `plant` is registered with a SceneGraph, the collision and visual boxes are registered too.

    Args:
        plant: A MultibodyPlant that is not yet finalized.
        X_WB: Pose of base_link in the world. Only read.
        name: Name of the new model instance; must not already be used in `plant`.
        sdf_path: The model file; defaults to dgg_drake.paths.FETCH_SDF (models/fetch/fetch.sdf).

    Returns:
        The model instance holding the robot.

    Raises:
        ValueError: `name` is empty or already used, or `plant` is already finalized.
        FileNotFoundError: The model file does not exist.
        RuntimeError: The model file could not be parsed or lacks a Fetch link or joint.
    """
    path = Path(paths.FETCH_SDF if sdf_path is None else sdf_path)
    if not isinstance(name, str) or not name:
        raise ValueError(f"AddFetch name must be a non-empty string, got {name!r}")
    if plant.is_finalized():
        raise ValueError("AddFetch needs a plant that is not finalized; call it before Finalize()")
    if plant.HasModelInstanceNamed(name):
        raise ValueError(f"AddFetch name {name!r} is already a model instance of the plant; pass another name")
    if not path.is_file():
        raise FileNotFoundError(f"Fetch model file not found: {path} (the repository ships models/fetch/fetch.sdf)")

    parser = Parser(plant)
    # The SDF names its model "fetch"; auto-renaming lets a second robot parse before it is renamed.
    parser.SetAutoRenaming(True)
    try:
        models = parser.AddModels(str(path))
    except RuntimeError as error:
        raise RuntimeError(f"could not parse the Fetch model file {path}: {error}") from error
    if len(models) != 1:
        raise RuntimeError(f"Fetch model file {path} holds {len(models)} models, expected one")
    model = models[0]

    required_joints = (TORSO_JOINT, *FETCH_ARM_JOINTS, *FINGER_JOINTS)
    missing = [joint for joint in required_joints if not plant.HasJointNamed(joint, model)]
    missing += [frame for frame in (BASE_FRAME, GRIPPER_FRAME) if not plant.HasFrameNamed(frame, model)]
    if missing:
        raise RuntimeError(f"Fetch model file {path} lacks: {', '.join(missing)}")

    if plant.GetModelInstanceName(model) != name:
        plant.RenameModelInstance(model, name)
    plant.WeldFrames(plant.world_frame(), plant.GetFrameByName(BASE_FRAME, model), X_WB)
    return model


@dataclass(frozen=True)
class _ArmLimits:
    position_lower: np.ndarray
    position_upper: np.ndarray
    velocity_upper: np.ndarray


@functools.cache
def _read_arm_limits() -> _ArmLimits:
    # No SceneGraph: only the joints are needed, which keeps this parse to a few milliseconds.
    plant = MultibodyPlant(time_step=0.0)
    model = AddFetch(plant)
    plant.Finalize()
    joints = [plant.GetJointByName(joint, model) for joint in FETCH_ARM_JOINTS]
    limits = _ArmLimits(
        position_lower=np.array([joint.position_lower_limits()[0] for joint in joints]),
        position_upper=np.array([joint.position_upper_limits()[0] for joint in joints]),
        velocity_upper=np.array([joint.velocity_upper_limits()[0] for joint in joints]),
    )
    for array in (limits.position_lower, limits.position_upper, limits.velocity_upper):
        array.flags.writeable = False
    return limits


def arm_position_limits() -> tuple[np.ndarray, np.ndarray]:
    """Returns (lower, upper), each (7,) [rad] in FETCH_ARM_JOINTS order, read from fetch.sdf.

    The continuous roll joints (upperarm_roll, forearm_roll, wrist_roll) give -inf / inf.
    """
    limits = _read_arm_limits()
    return limits.position_lower.copy(), limits.position_upper.copy()


def arm_velocity_limits() -> np.ndarray:
    """Returns the (7,) symmetric arm velocity limits [rad/s] read from fetch.sdf (URDF values)."""
    return _read_arm_limits().velocity_upper.copy()


def arm_joint_indices(plant: MultibodyPlant, model: ModelInstanceIndex) -> np.ndarray:
    """Returns the (7,) indices of the arm joints in the plant's q (and v), FETCH_ARM_JOINTS order.

    Args:
        plant: A finalized plant holding the robot.
        model: The instance returned by AddFetch.
    """
    return np.array([plant.GetJointByName(joint, model).position_start() for joint in FETCH_ARM_JOINTS])


def torso_joint_index(plant: MultibodyPlant, model: ModelInstanceIndex) -> int:
    """Returns the index of torso_lift_joint in the plant's q (and v). `plant` must be finalized."""
    return plant.GetJointByName(TORSO_JOINT, model).position_start()


def finger_joint_indices(plant: MultibodyPlant, model: ModelInstanceIndex) -> np.ndarray:
    """Returns the (2,) indices of the finger joints (FINGER_JOINTS order) in the plant's q, v."""
    return np.array([plant.GetJointByName(joint, model).position_start() for joint in FINGER_JOINTS])


def _check_in_joint_range(plant, model, joint_name: str, value: float, field: str) -> None:
    joint = plant.GetJointByName(joint_name, model)
    lower, upper = joint.position_lower_limits()[0], joint.position_upper_limits()[0]
    if not (np.isfinite(value) and lower - _LIMIT_TOLERANCE <= value <= upper + _LIMIT_TOLERANCE):
        raise ValueError(f"{field} = {value!r} is outside {joint_name}'s range [{lower}, {upper}]")


def fetch_plant_positions(
    plant: MultibodyPlant,
    model: ModelInstanceIndex,
    q_arm,
    torso_lift: float,
    finger_position: float = 0.0,
    q_start: np.ndarray | None = None,
) -> np.ndarray:
    """Builds a full plant q with the robot's joints set and every other entry taken from `q_start`.

    Args:
        plant: A finalized plant holding the robot (and possibly other models).
        model: The instance returned by AddFetch.
        q_arm: (7,) arm positions [rad] in FETCH_ARM_JOINTS order, within the joint limits.
        torso_lift: torso_lift_joint position [m], in [0, 0.38615].
        finger_position: Position of each finger joint [m], in [0 (closed), 0.05 (open)]; both
            fingers get the same value, so the fingers' travel is twice this.
        q_start: (plant.num_positions(),) positions for the other models (objects); defaults to
            plant.GetDefaultPositions().

    Returns:
        (plant.num_positions(),) a new array.

    Raises:
        ValueError: Wrong shape, a non-finite value, or a position outside its joint's range.
    """
    q_arm = np.asarray(q_arm, dtype=float)
    if q_arm.shape != (NUM_ARM_JOINTS,):
        raise ValueError(f"q_arm must have shape ({NUM_ARM_JOINTS},), got shape {q_arm.shape}")
    for joint_name, value in zip(FETCH_ARM_JOINTS, q_arm):
        _check_in_joint_range(plant, model, joint_name, float(value), f"q_arm[{joint_name}]")
    _check_in_joint_range(plant, model, TORSO_JOINT, float(torso_lift), "torso_lift")
    for joint_name in FINGER_JOINTS:
        _check_in_joint_range(plant, model, joint_name, float(finger_position), "finger_position")

    if q_start is None:
        q = plant.GetDefaultPositions()
    else:
        q = np.array(q_start, dtype=float)
        if q.shape != (plant.num_positions(),):
            raise ValueError(f"q_start must have shape ({plant.num_positions()},), got shape {q.shape}")
    q[arm_joint_indices(plant, model)] = q_arm
    q[torso_joint_index(plant, model)] = torso_lift
    q[finger_joint_indices(plant, model)] = finger_position
    return q


def set_fetch_positions(
    plant: MultibodyPlant,
    plant_context,
    model: ModelInstanceIndex,
    q_arm,
    torso_lift: float,
    finger_position: float = 0.0,
) -> None:
    """Sets the robot's joints in `plant_context`, leaving every other model's positions unchanged.

    Arguments and errors as in `fetch_plant_positions`.
    """
    q = fetch_plant_positions(
        plant, model, q_arm, torso_lift, finger_position, q_start=plant.GetPositions(plant_context)
    )
    plant.SetPositions(plant_context, q)


def initial_gripper_pose(robot_config) -> RigidTransform:
    """X_WG of gripper_link at a scenario's initial robot configuration (forward kinematics).

    Args:
        robot_config: A dgg_drake.scenario.Robot (base pose, torso lift, arm positions).
    """
    plant = MultibodyPlant(0.0)
    model = AddFetch(plant, robot_config.base_pose.to_rigid_transform())
    plant.Finalize()
    q_arm = np.array([robot_config.initial_positions[name] for name in ARM_JOINT_NAMES])
    context = plant.CreateDefaultContext()
    plant.SetPositions(context, fetch_plant_positions(plant, model, q_arm, robot_config.torso_lift))
    return plant.EvalBodyPoseInWorld(context, plant.GetBodyByName(GRIPPER_FRAME, model))
