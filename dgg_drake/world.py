"""The environment E that the language and cost code read.

A `World` is an immutable snapshot: the scene's objects (name, category, colour, box size, pose), the
robot's arm state and gripper pose, and the speaker's pose. It is built from a Scenario before a
simulation starts (`World.from_scenario`) and, during a simulation, from the plant's context by the
`WorldStateSystem`, so a moved object is seen where it is.

Frames (Drake monogram notation): W is the world, O an object's box centre, G the gripper_link frame
(the end effector; its +x axis points out of the palm), B the robot's base_link, S the speaker.
Positions are in metres, angles in radians.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass, field

import numpy as np
from pydrake.math import RigidTransform, RollPitchYaw, RotationMatrix

ARM_JOINT_NAMES = (
    "shoulder_pan_joint",
    "shoulder_lift_joint",
    "upperarm_roll_joint",
    "elbow_flex_joint",
    "forearm_roll_joint",
    "wrist_flex_joint",
    "wrist_roll_joint",
)
"""The paper's 7-DOF arm, in kinematic order; q and v of the arm are in this order everywhere."""

NUM_ARM_JOINTS = len(ARM_JOINT_NAMES)

TUCKED_ARM_POSITIONS = np.array([1.32, 1.40, -0.2, 1.72, 0.0, 1.66, 0.0])
"""(7,) the tucked arm of Fetch's tuck_arm script (fetch_teleop) [rad], ARM_JOINT_NAMES order
(models/fetch/KINEMATICS.md, Poses): the scenarios' default start. fetch.TUCKED_ARM_POSITIONS and,
by joint name, scenario.TUCKED_ARM_POSITIONS are this array."""


CONTAINER_WALL = 0.01
"""Wall and floor thickness of an open container [m] (a plastic bowl or a cardboard box is thinner;
1 cm keeps the walls' signed distances well conditioned and SAP's contacts from tunnelling). A container
under 4 cm across has walls a quarter of its smallest extent instead."""

PLANNING_FLOOR_BELOW = 0.05
"""For the planner a container's floor box reaches this far below the container [m]: the planner
lowers the top of a support under its target by its collision margin (1.5 cm by default) only when
the support is thicker than that, and a 1 cm floor is not (measured: no collision-free goal inside a
bowl until it was). Under the floor is what the container stands on, so nothing is hidden."""

PART_SEPARATOR = "/"
"""An obstacle box that is part of a container is named "<container>/<part>" ("bowl/wall_x+")."""


@dataclass(frozen=True)
class WorldObject:
    """One object of the scene, within its box.

    Attributes:
        name: Unique name from the scenario file (e.g. "laptop").
        category: e.g. "cube", "table", "person" (see scenario.CATEGORIES).
        color: e.g. "red" (see scenario.COLORS); "gray" and "grey" are both stored as "gray".
        size: (3,) full box extents along the object's own x, y, z axes [m].
        X_WO: Pose of the box centre in the world.
        shape: Its body, one of vocabulary.BODY_SHAPES (a scenario's objects have the scenario's
            `shape` or their category's: scenario.SceneObject.body_shape). Collision sees the whole box
            of a "box" or a "cylinder" (a cylinder is drawn round inside it); a "container" is a floor
            and four walls (collision_boxes), open at the top.
    """

    name: str
    category: str
    color: str
    size: np.ndarray
    X_WO: RigidTransform
    shape: str = "box"

    @property
    def is_container(self) -> bool:
        return self.shape == "container"

    @property
    def wall_thickness(self) -> float:
        """A container's wall and floor thickness [m] (CONTAINER_WALL, or less for a small one)."""
        return min(CONTAINER_WALL, 0.25 * float(np.min(self.size)))

    @property
    def inner_size(self) -> np.ndarray:
        """(3,) the free space inside a container, along its x, y, z [m]: its size less two walls
        across and the floor in height (the whole box for a solid object)."""
        if not self.is_container:
            return np.asarray(self.size, dtype=float)
        w = self.wall_thickness
        return np.asarray(self.size, dtype=float) - np.array([2 * w, 2 * w, w])

    @property
    def floor_top_z(self) -> float:
        """Height of a container's floor top in the world [m] (an upright container's bottom plus
        its floor); the top of a solid object."""
        if not self.is_container:
            return self.top_z
        return float(self.X_WO.multiply([0.0, 0.0, -0.5 * self.size[2] + self.wall_thickness])[2])

    def collision_boxes(self) -> tuple[tuple[str, RigidTransform, np.ndarray], ...]:
        """What collision sees of the object: (part name, X_OP, size) of each box, in its frame O.

        One box (the whole object, part name "") for a solid object; a container's floor (the full
        footprint, wall_thickness high) and its four walls standing on it (wall_thickness thick, up to
        the rim), so that its inside is free."""
        size = np.asarray(self.size, dtype=float)
        if not self.is_container:
            return (("", RigidTransform(), size),)
        sx, sy, sz = size
        w = self.wall_thickness
        height, z = sz - w, 0.5 * w
        return (
            ("floor", RigidTransform([0.0, 0.0, -0.5 * (sz - w)]), np.array([sx, sy, w])),
            ("wall_x+", RigidTransform([0.5 * (sx - w), 0.0, z]), np.array([w, sy, height])),
            ("wall_x-", RigidTransform([-0.5 * (sx - w), 0.0, z]), np.array([w, sy, height])),
            ("wall_y+", RigidTransform([0.0, 0.5 * (sy - w), z]), np.array([sx - 2 * w, w, height])),
            ("wall_y-", RigidTransform([0.0, -0.5 * (sy - w), z]), np.array([sx - 2 * w, w, height])),
        )

    def part_name(self, part: str) -> str:
        """The name of one of collision_boxes()' boxes as geometry: the object's name for its whole
        box (part ""), else "<object>/<part>" ("bowl/wall_x+")."""
        return self.name + PART_SEPARATOR + part if part else self.name

    def obstacle_boxes(self, floor_below: float = 0.0) -> tuple[WorldObject, ...]:
        """The object as solid boxes in the world: itself when it is solid; a container's floor
        (named as the container, so that what rests in it rests on its floor) and its walls (named
        "<container>/<wall>").

        Args:
            floor_below: A container's floor box reaches this much further down, below the
                container [m] (into what it stands on: the planner lowers a support's top by its
                margin only when the support is thicker than that)."""
        if not self.is_container:
            return (self,)
        out = []
        for part, X_OP, size in self.collision_boxes():
            if part == "floor" and floor_below > 0:
                X_OP = X_OP.multiply(RigidTransform([0.0, 0.0, -0.5 * floor_below]))
                size = size + np.array([0.0, 0.0, floor_below])
            name = self.part_name(part) if part != "floor" else self.name
            out.append(WorldObject(name, self.category, self.color, size, self.X_WO.multiply(X_OP), shape="box"))
        return tuple(out)

    @property
    def position(self) -> np.ndarray:
        """p_WO, the box centre in the world [m], shape (3,)."""
        return self.X_WO.translation()

    @property
    def top_z(self) -> float:
        """Height of the highest corner of the box in the world [m]."""
        return float(np.max(self.corners()[:, 2]))

    def corners(self) -> np.ndarray:
        """The 8 box corners in the world, shape (8, 3)."""
        signs = np.array([[sx, sy, sz] for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)])
        local = 0.5 * signs * np.asarray(self.size)
        return (self.X_WO.rotation().matrix() @ local.T).T + self.position

    def with_pose(self, X_WO: RigidTransform) -> WorldObject:
        return dataclasses.replace(self, X_WO=X_WO)


@dataclass(frozen=True)
class RobotState:
    """The arm's state and where its gripper is.

    Attributes:
        q: (7,) arm joint positions in ARM_JOINT_NAMES order [rad].
        v: (7,) arm joint velocities [rad/s].
        X_WG: Pose of gripper_link in the world.
        V_WG: (6,) spatial velocity of gripper_link in the world, [w; v] (rad/s, m/s).
        X_WB: Pose of base_link in the world.
        torso_lift: The (held) torso_lift_joint position [m].
        holding: Name of the object in the gripper, or None.
        reaching_for: Name of the object the arm is reaching to grasp (the pick being carried
            out), or None. "That one", said while the arm moves, most likely means it.
    """

    q: np.ndarray
    v: np.ndarray
    X_WG: RigidTransform
    V_WG: np.ndarray = field(default_factory=lambda: np.zeros(6))
    X_WB: RigidTransform = field(default_factory=RigidTransform)
    torso_lift: float = 0.0
    holding: str | None = None
    reaching_for: str | None = None

    @property
    def gripper_position(self) -> np.ndarray:
        """p_WG [m], shape (3,)."""
        return self.X_WG.translation()


@dataclass(frozen=True)
class World:
    """The environment E: objects, robot, speaker.

    Attributes:
        objects: The scene's objects, in scenario order (the table is one of them).
        robot: The robot's state.
        X_WS: The speaker's pose; the speaker's +x axis is the direction they face, +y their left.
        time: Simulation time this snapshot was taken at [s].
    """

    objects: tuple[WorldObject, ...]
    robot: RobotState
    X_WS: RigidTransform = field(default_factory=RigidTransform)
    time: float = 0.0

    def object(self, name: str) -> WorldObject:
        """The object called `name`; raises KeyError naming the known objects if there is none."""
        for obj in self.objects:
            if obj.name == name:
                return obj
        known = ", ".join(o.name for o in self.objects)
        raise KeyError(f"no object named {name!r}; the scene has: {known}")

    def object_names(self) -> tuple[str, ...]:
        return tuple(o.name for o in self.objects)

    @property
    def speaker_position(self) -> np.ndarray:
        return self.X_WS.translation()

    def as_obstacle_boxes(self, keep_whole: str | None = None, floor_below: float = PLANNING_FLOOR_BELOW) -> World:
        """A copy whose containers are solid boxes each (WorldObject.obstacle_boxes), for code that
        sees every object as one box (the planner's collision model): the floor keeps the
        container's name and reaches `floor_below` [m] under the container, the walls are objects of
        their own. `keep_whole` (the held object) stays one box: it moves as one."""
        objects = tuple(
            box for o in self.objects for box in (o.obstacle_boxes(floor_below) if o.name != keep_whole else (o,))
        )
        return dataclasses.replace(self, objects=objects)

    def with_robot(self, robot: RobotState) -> World:
        return dataclasses.replace(self, robot=robot)

    def with_object_poses(self, poses: dict[str, RigidTransform]) -> World:
        """A copy with the named objects moved to the given poses."""
        return dataclasses.replace(
            self,
            objects=tuple(o.with_pose(poses[o.name]) if o.name in poses else o for o in self.objects),
        )

    @staticmethod
    def from_scenario(scenario, X_WG: RigidTransform | None = None) -> World:
        """The world at the start of `scenario` (a dgg_drake.scenario.Scenario).

        Args:
            scenario: The scenario.
            X_WG: The gripper pose at the initial configuration, if known (from forward kinematics);
                identity otherwise.
        """
        objects = tuple(
            WorldObject(
                name=o.name,
                category=o.category,
                color=o.color,
                size=np.asarray(o.size, dtype=float),
                X_WO=o.pose.to_rigid_transform(),
                shape=o.body_shape,
            )
            for o in scenario.objects
        )
        robot = RobotState(
            q=np.array([scenario.robot.initial_positions[name] for name in ARM_JOINT_NAMES]),
            v=np.zeros(NUM_ARM_JOINTS),
            X_WG=X_WG if X_WG is not None else RigidTransform(),
            X_WB=scenario.robot.base_pose.to_rigid_transform(),
            torso_lift=scenario.robot.torso_lift,
            holding=scenario.robot.holding,
        )
        return World(objects=objects, robot=robot, X_WS=scenario.speaker.to_rigid_transform())


def pose_from_xyz_rpy_deg(xyz, rpy_deg=(0.0, 0.0, 0.0)) -> RigidTransform:
    """A RigidTransform from a position [m] and roll-pitch-yaw angles [degrees]."""
    rpy = RollPitchYaw(np.deg2rad(np.asarray(rpy_deg, dtype=float)))
    return RigidTransform(RotationMatrix(rpy), np.asarray(xyz, dtype=float))
