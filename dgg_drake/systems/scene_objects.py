"""SceneObjects: the scenario's objects as kinematic boxes in SceneGraph, with grasp and release.

Collision sees each object's box, or an open container's floor and walls (WorldObject.collision_boxes);
a person sees its shape inside them (`visual_shapes`: cylinders for cups, cans and bottles, discs for
plates, open bowls and boxes).

Why kinematic: the paper plans and judges motions geometrically (penetration depths of link boxes);
it does not model contact forces. So the objects are not MultibodyPlant bodies: this system
registers them with SceneGraph as a geometry source of its own and outputs their poses. A held
object is rigidly attached to the gripper (its pose is X_WG * X_GO, with X_GO fixed at the moment of
grasping); a released object drops straight down onto the highest support under it and stays there.
The plant never feels them (robot-object contact is filtered out for the plant); the robot's
clearance to them is measured by the ClearanceMonitor, from the same SceneGraph (its pair queries
ignore the filters).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from pydrake.common.eigen_geometry import AngleAxis
from pydrake.common.value import Value
from pydrake.geometry import (
    Box,
    Cylinder,
    FramePoseVector,
    GeometryFrame,
    GeometryInstance,
    MakePhongIllustrationProperties,
    ProximityProperties,
)
from pydrake.math import RigidTransform, RotationMatrix
from pydrake.systems.framework import LeafSystem

from dgg_drake.fetch import GRIPPER_PALM_OFFSET, GRIPPER_UP_AXIS_G
from dgg_drake.mapping import PALM_CLEARANCE  # a held object's top stays this far below the palm
from dgg_drake.systems.messages import ObjectName
from dgg_drake.vocabulary import CATEGORY_INFO, COLOR_RGBA
from dgg_drake.world import World, WorldObject

CATEGORY_SHAPES = {c.name: c.shape for c in CATEGORY_INFO}
"""Each category's drawn shape ("cuboid", "cylinder", "disc", "slab", "bowl", "figure")."""

PENETRATION_ALLOWANCE = 0.02
"""A released object pressed up to this far [m] into a support still lands on top of it."""


BOWL_STAVES = 16
"""A drawn bowl's wall is this many staves around its rim."""


def visual_shapes(obj: WorldObject) -> list[tuple[RigidTransform, object]]:
    """What a person sees of an object: (X_OV, Drake shape) pairs in the object's box frame O, by its
    body shape (WorldObject.shape): a cylinder (cups, cans, bottles, plates), an open container
    (a bowl: a round floor and a ring of staves; any other: its collision floor and walls), or the
    box itself. Every shape lies inside the object's box; a container's floor and rim are where
    collision has them (WorldObject.collision_boxes), so what is put in it shows resting on its floor."""
    sx, sy, sz = (float(x) for x in obj.size)
    shape = obj.shape
    if shape == "cylinder":
        return [(RigidTransform(), Cylinder(0.5 * min(sx, sy), sz))]
    if shape == "container" and CATEGORY_SHAPES.get(obj.category) == "bowl":
        wall = obj.wall_thickness
        radius = 0.5 * min(sx, sy)
        floor = (RigidTransform([0, 0, -0.5 * sz + 0.5 * wall]), Cylinder(radius, wall))
        staves = []
        width = 2 * np.pi * radius / BOWL_STAVES
        for k in range(BOWL_STAVES):
            R = RotationMatrix.MakeZRotation(2 * np.pi * k / BOWL_STAVES)
            centre = R.multiply([radius - 0.5 * wall, 0.0, 0.5 * wall])
            staves.append((RigidTransform(R, centre), Box(wall, width, sz - wall)))
        return [floor, *staves]
    return [(X_OP, Box(*size)) for _, X_OP, size in obj.collision_boxes()]


def top_down_grasp(obj: WorldObject) -> RigidTransform:
    """X_GO of an object held from the start (the scenario ignores its pose): between the fingers,
    its z axis along the gripper's up axis (fetch.GRIPPER_UP_AXIS_G), so it is upright whenever the
    gripper points down (a top-down grasp); centred on gripper_link's origin, or lower (along +x of
    gripper_link) for a tall object, whose top must stay under the palm."""
    half_height = 0.5 * float(obj.size[2])
    depth = max(0.0, half_height - GRIPPER_PALM_OFFSET + PALM_CLEARANCE)
    return RigidTransform(RotationMatrix.MakeFromOneVector(GRIPPER_UP_AXIS_G, 2), [depth, 0.0, 0.0])


UPRIGHT_SHAPES = frozenset({"cylinder", "bowl"})
"""The shapes that have a top (cups, mugs, cans, bottles, bowls: what spills): held from the start,
they sit in the hand as upright as it allows (start_grasp). A box rests on any face: it keeps the
top-down grasp, whose up-vector term turns the hand to point down, as placing it wants."""


def start_grasp(obj: WorldObject, X_WG: RigidTransform) -> RigidTransform:
    """X_GO of an object held from the start with the gripper at X_WG. An object of UPRIGHT_SHAPES
    sits between the pads (its y axis across them, along y of gripper_link), turned about that
    axis to be as upright as this gripper allows without the palm under it (a grasp it could not
    set down: the hand would be under the support), and as deep as top_down_grasp keeps it under
    the palm: equal to top_down_grasp when the gripper points down, a side grasp (its z along +-z
    of gripper_link) when the gripper points up, as tucked, and the top-down grasp when the pads
    close vertically (no turn helps). Any other object: top_down_grasp."""
    if CATEGORY_SHAPES.get(obj.category) not in UPRIGHT_SHAPES:
        return top_down_grasp(obj)
    up_G = X_WG.rotation().inverse().multiply(np.array([0.0, 0.0, 1.0]))
    # World up in the plane the object can turn in between the pads, kept on the fingers' side.
    up = np.array([min(up_G[0], 0.0), 0.0, up_G[2]])
    if np.linalg.norm(up) < 1e-6:
        return top_down_grasp(obj)
    up = up / np.linalg.norm(up)
    across = np.array([0.0, 1.0, 0.0])
    R_GO = np.column_stack([np.cross(across, up), across, up])
    # Its reach along the approach axis (+x) on the palm's side: for a top-down grasp, its half height.
    reach = float(np.abs(R_GO[0]) @ (0.5 * np.asarray(obj.size, dtype=float)))
    depth = max(0.0, reach - GRIPPER_PALM_OFFSET + PALM_CLEARANCE)
    return RigidTransform(RotationMatrix(R_GO), [depth, 0.0, 0.0])


@dataclass(frozen=True)
class GraspCommand:
    """Which object the gripper should hold (the `grasp` input port).

    Attributes:
        sequence: Increases with every change; SceneObjects acts once per new number.
        holding: The object to hold, or None to release what is held.
    """

    sequence: int = 0
    holding: str | None = None


@dataclass(frozen=True)
class _ObjectsState:
    poses: tuple  # X_WO of every object (the held one: its pose when grasped)
    holding: str | None
    X_GO: RigidTransform  # held object in the gripper frame (identity when nothing is held)
    grasp_sequence: int

    def __deepcopy__(self, memo: dict) -> _ObjectsState:
        """The state itself: it is frozen and replaced (set_value), never changed in place, so the copy
        Drake makes of abstract state before every update may share it (docs/benchmark.md)."""
        return self


def _minimal_rotation(a: np.ndarray, b: np.ndarray) -> RotationMatrix:
    """The smallest rotation taking unit vector a to unit vector b."""
    axis = np.cross(a, b)
    sine = np.linalg.norm(axis)
    if sine < 1e-12:
        return RotationMatrix()
    return RotationMatrix(AngleAxis(np.arctan2(sine, a @ b), axis / sine))


class SceneObjects(LeafSystem):
    """The scene's objects as SceneGraph geometry that can be grasped and released.

    Input ports:
        body_poses: the plant's body poses (MultibodyPlant.get_body_poses_output_port()).
        grasp: GraspCommand (optional; unconnected means "keep what is held").
    Output ports:
        geometry_pose: FramePoseVector for SceneGraph.
        object_poses: dict name -> RigidTransform X_WO (current poses, held object included).
        holding: ObjectName: the held object.
    """

    def __init__(self, world: World, scene_graph, plant, gripper_body_index, update_period=0.01):
        """
        Args:
            world: The initial world (objects, and robot.holding for an object held at the start).
            scene_graph: The SceneGraph to register with (before the Diagram is built).
            plant: The MultibodyPlant (for its body_poses port's type and the gripper body).
            gripper_body_index: BodyIndex of gripper_link.
            update_period: How often grasp commands are checked [s].
        """
        super().__init__()
        self._objects = world.objects
        self._names = world.object_names()
        self._gripper = int(gripper_body_index)
        self._source_id = scene_graph.RegisterSource("scene_objects")
        self._frame_ids = []
        self.object_geometries = {}  # name -> GeometryIds of its collision boxes (collision_boxes order)
        for obj in self._objects:
            frame_id = scene_graph.RegisterFrame(self._source_id, GeometryFrame(obj.name))
            # Collision is the object's boxes (its box, or a container's floor and walls: what the
            # planner, the monitor and the metrics measure); what a person sees is its shape inside
            # them (visual_shapes).
            ids = []
            for part, X_OP, size in obj.collision_boxes():
                geometry = GeometryInstance(X_OP, Box(*size), obj.part_name(part))
                geometry.set_proximity_properties(ProximityProperties())
                ids.append(scene_graph.RegisterGeometry(self._source_id, frame_id, geometry))
            self.object_geometries[obj.name] = tuple(ids)
            color = MakePhongIllustrationProperties(np.array(COLOR_RGBA[obj.color]))
            for k, (X_OV, shape) in enumerate(visual_shapes(obj)):
                visual = GeometryInstance(X_OV, shape, f"{obj.name}_visual_{k}")
                visual.set_illustration_properties(color)
                scene_graph.RegisterGeometry(self._source_id, frame_id, visual)
            self._frame_ids.append(frame_id)

        self._body_poses_port = self.DeclareAbstractInputPort(
            "body_poses", plant.get_body_poses_output_port().Allocate()
        )
        self._grasp_port = self.DeclareAbstractInputPort("grasp", Value(GraspCommand()))
        initial = _ObjectsState(
            poses=tuple(o.X_WO for o in self._objects),
            holding=None,
            X_GO=RigidTransform(),
            grasp_sequence=0,
        )
        self._initial_holding = world.robot.holding
        self._state_index = self.DeclareAbstractState(Value(initial))
        self.DeclareInitializationUnrestrictedUpdateEvent(self._initialize)
        self.DeclarePeriodicUnrestrictedUpdateEvent(update_period, 0.0, self._update)
        # Poses depend on the state and the gripper's pose, never directly on `grasp`.
        from_state = {self.abstract_state_ticket(self._state_index)}
        poses_depend_on = from_state | {self._body_poses_port.ticket()}
        self._geometry_pose_port = self.DeclareAbstractOutputPort(
            "geometry_pose",
            lambda: Value(FramePoseVector()),
            self._calc_geometry_pose,
            prerequisites_of_calc=poses_depend_on,
        )
        self._object_poses_port = self.DeclareAbstractOutputPort(
            "object_poses",
            lambda: Value({}),
            self._calc_object_poses,
            prerequisites_of_calc=poses_depend_on,
        )
        self._holding_port = self.DeclareAbstractOutputPort(
            "holding", lambda: Value(ObjectName()), self._calc_holding, prerequisites_of_calc=from_state
        )
        self.set_name("scene_objects")

    @property
    def source_id(self):
        return self._source_id

    @property
    def geometry_ids(self) -> list:
        """The GeometryIds of every object's collision boxes, in scenario order."""
        return [g for ids in self.object_geometries.values() for g in ids]

    def _X_WG(self, context) -> RigidTransform:
        return self._body_poses_port.Eval(context)[self._gripper]

    def _current_poses(self, context, state: _ObjectsState) -> tuple:
        if state.holding is None:
            return state.poses
        X_WO = self._X_WG(context).multiply(state.X_GO)
        index = self._names.index(state.holding)
        return state.poses[:index] + (X_WO,) + state.poses[index + 1 :]

    def _initialize(self, context, state):
        if self._initial_holding is None:
            return
        current = context.get_abstract_state(self._state_index).get_value()
        held = self._objects[self._names.index(self._initial_holding)]
        X_GO = start_grasp(held, self._X_WG(context))
        state.get_mutable_abstract_state(self._state_index).set_value(
            _ObjectsState(current.poses, self._initial_holding, X_GO, current.grasp_sequence)
        )

    def _update(self, context, state):
        current = context.get_abstract_state(self._state_index).get_value()
        if not self._grasp_port.HasValue(context):
            return
        command = self._grasp_port.Eval(context)
        if command.sequence == current.grasp_sequence or command.holding == current.holding:
            if command.sequence != current.grasp_sequence:
                state.get_mutable_abstract_state(self._state_index).set_value(
                    _ObjectsState(current.poses, current.holding, current.X_GO, command.sequence)
                )
            return
        poses = list(self._current_poses(context, current))
        if current.holding is not None:  # release: drop onto the highest support below
            index = self._names.index(current.holding)
            poses[index] = dropped_pose(self._objects, poses, index)
        holding, X_GO = None, RigidTransform()
        if command.holding is not None:
            if command.holding not in self._names:
                raise ValueError(f"grasp: unknown object {command.holding!r}; known: {self._names}")
            index = self._names.index(command.holding)
            holding = command.holding
            X_GO = self._X_WG(context).inverse().multiply(poses[index])
        state.get_mutable_abstract_state(self._state_index).set_value(
            _ObjectsState(tuple(poses), holding, X_GO, command.sequence)
        )

    def _calc_geometry_pose(self, context, output):
        state = context.get_abstract_state(self._state_index).get_value()
        poses = FramePoseVector()
        for frame_id, X_WO in zip(self._frame_ids, self._current_poses(context, state)):
            poses.set_value(frame_id, X_WO)
        output.set_value(poses)

    def _calc_object_poses(self, context, output):
        state = context.get_abstract_state(self._state_index).get_value()
        output.set_value(dict(zip(self._names, self._current_poses(context, state))))

    def _calc_holding(self, context, output):
        output.set_value(ObjectName(context.get_abstract_state(self._state_index).get_value().holding))


def dropped_pose(objects, poses, index) -> RigidTransform:
    """The pose of objects[index] (the objects at `poses`) after it settles on its most nearly vertical
    axis and falls straight down onto what is below its centre: the highest top, not above its
    bottom, of a box whose footprint (in the box's own frame, so a turned laptop's, not its
    axis-aligned bounding rectangle) holds the centre; the floor if none."""
    R = poses[index].rotation().matrix()
    axis = int(np.argmax(np.abs(R[2, :])))
    u = R[:, axis] * np.sign(R[2, axis])  # the box axis closest to world up
    settle = _minimal_rotation(u, np.array([0.0, 0.0, 1.0]))
    falling = objects[index].with_pose(
        RigidTransform(settle.multiply(poses[index].rotation()), poses[index].translation())
    )
    bottom = float(np.min(falling.corners()[:, 2]))
    p = falling.position
    support_top = 0.0  # the floor
    for i, obj in enumerate(objects):
        if i == index:
            continue
        for other in obj.with_pose(poses[i]).obstacle_boxes():  # a container: its floor and walls
            p_O = other.X_WO.inverse() @ p
            inside = bool(np.all(np.abs(p_O[:2]) <= 0.5 * np.asarray(other.size)[:2]))
            if inside and other.top_z <= bottom + PENETRATION_ALLOWANCE:
                support_top = max(support_top, other.top_z)
    return RigidTransform(falling.X_WO.rotation(), p - np.array([0, 0, bottom - support_top]))
