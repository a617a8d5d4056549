"""The scene's objects as bodies of the MultibodyPlant: furniture welded to the world, the rest free.

This is a build step, not a system: `AddSceneBodies` runs before `plant.Finalize()` and returns
what the PhysicalObjects system and the diagram need (each object's body, and the weld constraints
a grasp switches on).

Furniture: an object is fixed (welded to the world) when its scenario entry says `fixed: true`,
or, when it says nothing, when its category is not graspable (dgg_drake.vocabulary: the table and
the person). Everything else is a free body with a mass (`mass` in the file, or its category's
typical mass scaled by its volume), the inertia of a solid box of its size, and its category's
friction; it collides with the robot, the furniture and the other objects.

Collision sees each object's box, or an open container's floor and walls (WorldObject.collision_boxes:
what the planner and the monitor measure); a person sees its shape inside them
(scene_objects.visual_shapes). A container's inertia is still that of a solid box of its size and mass.

A grasp is a weld constraint between gripper_link and the object (SAP enforces it). Drake fixes a
weld's relative pose when it is added, so each free object gets one constraint per top-down grasp
the planner can make: its centre at the grasp point between the finger pads (mapping.grasp_position),
its z axis up along the gripper's up axis, and its yaw in one of the four quarter turns that put a
pair of its faces against the pads. All start inactive; PhysicalObjects turns on the one nearest
the object's pose in the hand when the fingers close on it.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
from pydrake.geometry import (
    AddContactMaterial,
    Box,
    CollisionFilterDeclaration,
    GeometrySet,
    ProximityProperties,
    Sphere,
)
from pydrake.math import RigidTransform, RotationMatrix
from pydrake.multibody.plant import CoulombFriction, MultibodyPlant
from pydrake.multibody.tree import BodyIndex, SpatialInertia

from dgg_drake.fetch import GRIPPER_UP_AXIS_G
from dgg_drake.mapping import grasp_position
from dgg_drake.systems.scene_objects import start_grasp, visual_shapes
from dgg_drake.vocabulary import CATEGORY_INFO, COLOR_RGBA, OBJECT_SIZES
from dgg_drake.world import WorldObject

TYPICAL_MASS = {
    "block": 0.075,  # a 5 cm wooden block (600 kg/m^3)
    "cube": 0.075,
    "cup": 0.25,  # a ceramic cup
    "mug": 0.30,
    "can": 0.35,  # a full 330 ml can
    "bottle": 0.50,  # a half-litre bottle
    "bowl": 0.30,
    "box": 0.30,  # an empty cardboard box
    "book": 0.50,
    "laptop": 1.50,
    "plate": 0.40,
}
"""Mass [kg] of an object of each category at its typical size (vocabulary.OBJECT_SIZES); an object
of another size weighs this times the ratio of the volumes. Rough everyday figures, ours."""

DEFAULT_MASS_DENSITY = 500.0
"""[kg/m^3] for a free object of a category with no typical mass (a table marked `fixed: false`)."""

FRICTION = {"plate": (0.4, 0.3), "laptop": (0.5, 0.4), "bowl": (0.5, 0.4)}
"""(static, dynamic) Coulomb friction of a category's surface; others get DEFAULT_FRICTION."""
DEFAULT_FRICTION = (0.6, 0.5)

CORNER_RADIUS = 0.002
"""A free object touches the furniture and the other objects through eight spheres of this radius [m]
in the corners of its box (inside it, touching its faces). Point contact between two boxes has a
single contact point, so a box resting on a table rocks and turns on it (24 deg in 5 s, measured);
four corners resting on a face hold it still. The robot touches the box itself."""

GRASP_YAWS = 4
"""Quarter turns about the object's up axis: the top-down grasps one weld constraint each."""

_GRASPABLE = {c.name: c.graspable for c in CATEGORY_INFO}
_SHAPES = {c.name: c.shape for c in CATEGORY_INFO}
ROUND_SHAPES = ("cylinder", "bowl")
"""Category shapes (vocabulary.Category.shape) that are round about their up axis."""


def is_furniture(obj) -> bool:
    """Whether a scenario object (dgg_drake.scenario.SceneObject) is welded to the world."""
    if getattr(obj, "fixed", None) is not None:
        return bool(obj.fixed)
    return not _GRASPABLE.get(obj.category, True)


def object_mass(obj) -> float:
    """A scenario object's mass [kg]: its `mass` if the file gives one, else its category's typical
    mass scaled by volume."""
    if getattr(obj, "mass", None) is not None:
        return float(obj.mass)
    volume = float(np.prod(obj.size))
    if obj.category in TYPICAL_MASS and obj.category in OBJECT_SIZES:
        return TYPICAL_MASS[obj.category] * volume / float(np.prod(OBJECT_SIZES[obj.category]))
    return DEFAULT_MASS_DENSITY * volume


def grasp_offset(size) -> float:
    """How far [m] below gripper_link's origin (along its +x axis) an upright object of box `size`
    has its centre when it is held where mapping.grasp_position puts the gripper."""
    upright = WorldObject("o", "block", "white", np.asarray(size, dtype=float), RigidTransform())
    return float(grasp_position(upright)[2])


def nominal_grasps(size) -> list[RigidTransform]:
    """X_GO of the GRASP_YAWS top-down grasps of an object of box `size` (the object's z along the
    gripper's up axis, its centre grasp_offset(size) out along +x of gripper_link)."""
    # Columns: the object's x, y, z axes in G. z_O = up axis; x_O along the fingers' closing axis y_G.
    R_GO0 = RotationMatrix(
        np.column_stack([[0.0, 1.0, 0.0], np.cross(GRIPPER_UP_AXIS_G, [0.0, 1.0, 0.0]), GRIPPER_UP_AXIS_G])
    )
    p = [grasp_offset(size), 0.0, 0.0]
    return [RigidTransform(R_GO0.multiply(RotationMatrix.MakeZRotation(k * np.pi / 2)), p) for k in range(GRASP_YAWS)]


@dataclass
class ObjectBody:
    """One scene object in the plant.

    Attributes:
        name: The object's name.
        body_index: Its body's BodyIndex.
        fixed: Welded to the world (furniture).
        mass: [kg] (0 for furniture).
        size: (3,) its box [m].
        collision_geometries: GeometryIds of its collision boxes (what the clearance monitor
            measures): its box, or a container's floor and walls.
        round: Its category's shape is round about its up axis (a cup, a can, a bowl): the finger pads
            meet its diameter, min(size x, size y), however its box is turned.
        welds: (X_GO, ConstraintId) of each grasp weld (empty for furniture).
        initial_weld: Index into `welds` of the grasp it starts in, or None when not held at the start.
    """

    name: str
    body_index: object
    fixed: bool
    mass: float
    size: np.ndarray
    collision_geometries: tuple = ()
    round: bool = False
    welds: list = field(default_factory=list)
    initial_weld: int | None = None


def AddSceneBodies(
    plant: MultibodyPlant, scene_graph, scenario, gripper_body, X_WG0: RigidTransform
) -> list[ObjectBody]:
    """Adds the scenario's objects to `plant` (not finalized; registered with `scene_graph`), and
    filters the contacts that would only repeat others: box with box among the objects and the
    furniture (their corner spheres touch instead), corner with corner, robot with corner (the robot
    touches the boxes).

    Args:
        plant: The plant, with the robot already added.
        scene_graph: The plant's SceneGraph.
        scenario: The validated Scenario.
        gripper_body: The robot's gripper_link body (grasps weld objects to it).
        X_WG0: gripper_link's pose at the start (where an object held from the start is put).

    Returns:
        One ObjectBody per scenario object, in scenario order.
    """
    robot_geometries = [
        g for b in range(plant.num_bodies()) for g in plant.GetCollisionGeometriesForBody(plant.get_body(BodyIndex(b)))
    ]
    instance = plant.AddModelInstance("scene")
    out, boxes, corners = [], [], []
    for obj in scenario.objects:
        size = np.asarray(obj.size, dtype=float)
        fixed = is_furniture(obj)
        mass = object_mass(obj)
        body = plant.AddRigidBody(obj.name, instance, SpatialInertia.SolidBoxWithMass(mass, *size))
        properties = ProximityProperties()
        AddContactMaterial(
            friction=CoulombFriction(*FRICTION.get(obj.category, DEFAULT_FRICTION)), properties=properties
        )
        shape = WorldObject(obj.name, obj.category, obj.color, size, RigidTransform(), shape=obj.body_shape)
        parts = tuple(
            plant.RegisterCollisionGeometry(body, X_OP, Box(*part_size), shape.part_name(part), properties)
            for part, X_OP, part_size in shape.collision_boxes()
        )
        boxes.extend(parts)
        if not fixed:
            inset = 0.5 * size - CORNER_RADIUS
            for k, signs in enumerate(np.array(np.meshgrid([-1, 1], [-1, 1], [-1, 1])).T.reshape(-1, 3)):
                corners.append(
                    plant.RegisterCollisionGeometry(
                        body, RigidTransform(signs * inset), Sphere(CORNER_RADIUS), f"{obj.name}_corner_{k}", properties
                    )
                )
        color = np.array(COLOR_RGBA[obj.color])
        for k, (X_OV, visual) in enumerate(visual_shapes(shape)):
            plant.RegisterVisualGeometry(body, X_OV, visual, f"{obj.name}_visual_{k}", color)
        X_WO = obj.pose.to_rigid_transform()
        entry = ObjectBody(
            obj.name,
            body.index(),
            fixed,
            0.0 if fixed else mass,
            size,
            parts,
            _SHAPES.get(obj.category) in ROUND_SHAPES or shape.shape == "cylinder",
        )
        if fixed:
            plant.WeldFrames(plant.world_frame(), body.body_frame(), X_WO)
        else:
            grasps = nominal_grasps(size)
            if obj.name == scenario.robot.holding:
                grasps.append(start_grasp(shape, X_WG0))  # as SceneObjects holds it from the start
                entry.initial_weld = len(grasps) - 1
                X_WO = X_WG0.multiply(grasps[-1])
            for X_GO in grasps:
                constraint = plant.AddWeldConstraint(gripper_body, X_GO, body, RigidTransform())
                entry.welds.append((X_GO, constraint))
            plant.SetDefaultFloatingBaseBodyPose(body, X_WO)
        out.append(entry)
    scene_graph.collision_filter_manager().Apply(
        CollisionFilterDeclaration()
        .ExcludeWithin(GeometrySet(boxes))
        .ExcludeWithin(GeometrySet(corners))
        .ExcludeBetween(GeometrySet(robot_geometries), GeometrySet(corners))
    )
    return out
