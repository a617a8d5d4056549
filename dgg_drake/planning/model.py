"""The planner's own model of the robot and the scene: one plant + SceneGraph per planner.

`PlanningModel` holds a MultibodyPlant with the Fetch (base welded at the world's X_WB, the torso
welded at the world's torso height, the fingers welded open, so the plant's q IS the arm's 7 joints)
and one anchored collision box per object of the World. Nothing is simulated; the Diagram exists so
that SceneGraph answers signed-distance queries for the plant's contexts.

Objects move between plans (a placed object, a moved one) and the held object moves with the
gripper. Rebuilding the plant for that costs ~40-70 ms here, so instead `configure()` edits a
context in place: every object's box is moved with `SceneGraph.ChangeShape(context, ...)`, the held
object is a box registered on gripper_link whose shape and pose are set the same way, and the
per-plan exceptions are transient collision filters of that context. Always:

* the held object's own world box is filtered out (the copy on the gripper stands for it), and
  the held copy is never checked against the hand (wrist_roll_link, gripper_link, the fingers).

The rest depends on the PHASE of the motion a context is configured for; the planner keeps one
context per phase and checks each sample of a trajectory in the context of its phase:

* "transit" (the middle of a motion): every object counts in full.
* "start" (the first segment): pairs already closer than the safety margin at the start
  configuration (the object just released between the fingers; a held object against the torso in
  a tucked start) are not checked, and an object whose top face lies under the hand at the start
  (the table a cube was just picked from) has its top lowered by `support_allowance` less
  SUPPORT_CLEARANCE, so the arm can leave the contact but must be clear after the first segment.
* "approach" (the last part of a motion, and the IK goal): an object that contains the target point
  (the thing grasped) is checked against the hand shrunk, so the fingers close around it, not
  through it (holding something, it is not checked against the hand), and an object whose top
  face lies under the target (the table a cube is placed on) has its top lowered by
  `support_allowance` less SUPPORT_CLEARANCE: the final approach down to the table top is possible,
  not a sweep through it.

The planner's constraint contexts take its safety margin as the allowance (distance >= margin to a
lowered support is distance >= SUPPORT_CLEARANCE to the real one: near, never touching). Only the
hand and the held object see a lowered support (a copy of it, LOWERED_SUPPORT_COPIES); the rest of
the arm keeps the margin from the real one. The contexts of its final checks lower nothing.

Collisions between the robot's fixed bodies (base, torso, head) and the objects never change during
a plan and are filtered permanently; the arm still collides with the base, torso and head.

`model.kinematics` is an arm_kinematics.ArmKinematics read from the same plant: vectorised forward
kinematics of gripper_link over many samples at once, for the planner's Python cost.

Frames: W world, G gripper_link, O an object's box centre, F/M a joint's parent/child frames.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
from pydrake.geometry import Box, CollisionFilterDeclaration, GeometrySet
from pydrake.math import RigidTransform
from pydrake.multibody.plant import AddMultibodyPlantSceneGraph, CoulombFriction
from pydrake.multibody.tree import JacobianWrtVariable
from pydrake.systems.framework import DiagramBuilder

from dgg_drake.fetch import (
    FINGER_JOINTS,
    GRIPPER_FRAME,
    TORSO_JOINT,
    AddFetch,
    arm_joint_indices,
)
from dgg_drake.planning.arm_kinematics import ArmKinematics
from dgg_drake.planning.distance_samples import SignedDistanceSamples
from dgg_drake.planning.never_colliding import NEVER_COLLIDING_LINK_PAIRS
from dgg_drake.planning.object_boxes import box_contains, top_face_under
from dgg_drake.world import NUM_ARM_JOINTS, World, WorldObject

HELD_OBJECT_GEOMETRY_NAME = "planner_held_object"
SUPPORT_REACH = 0.1
"""A support is lowered only if the point above it (the target, or the hand at the start) is at
most this high above its top [m]: higher up the margin can be kept in full."""
GRASP_TARGET_CLEARANCE = 0.005
"""A pick's approach keeps the hand this far [m] out of its target at the collision samples (the open
fingers have 14.6 mm beside a 5 cm block, 6.5 mm beside a 66 mm can)."""
SUPPORT_CLEARANCE = 0.003
"""A support under the hand or the target is lowered by this much less than the allowance [m]:
with the margin as the allowance, the constraints keep every link (the hand at a place or a
release too) and a held object this far from a support's real top, never touching it. Lowered by
the whole margin, the constraints allowed a touch: a place from tucked ended with gripper_link
lying on the table at +2.9e-9 m at a check sample and 4.5 um into it between two (issues 12, 14).
Below the 6 mm a placed object's bottom is released above its support (mapping.goals)."""
STRADDLED_CORE_GAP = 0.001
"""A straddled object's core (configure's straddled_core) is this much farther than the margin from
the hand at the start [m], so the hand starts clear of the constraint."""
GRASP_TOUCH = 0.001
"""The dense checks let the hand touch the object a pick grasps, at the end of the motion, this
deep [m]: the hand may touch what it grasps (pick_yellow_between_blue from ready ended with a
finger 0.1 mm into the block between two others, and every plan of the pick failed)."""
PHASES = ("transit", "start", "approach")
"""The phases of a motion PlanningModel.configure can set a context up for."""
# Where the held-object box sits when nothing is held: a 1 mm cube inside gripper_link's palm box
# (x from -0.154 to -0.032 m), so it can only touch what the palm touches anyway.
_IDLE_HELD_POSE = RigidTransform([-0.093, 0.0, 0.0])
_IDLE_HELD_SIZE = 1e-3
LOWERED_SUPPORT_COPIES = 3
"""Boxes that stand in for lowered supports, for the hand (wrist_roll_link, gripper_link, the fingers)
and the held object only: the rest of the robot keeps the margin to the real support (issue 11). More
lowered supports than this in one phase are lowered for every link."""
_IDLE_SUPPORT_POSE = RigidTransform([0.0, 0.0, -100.0])
_FRICTION = CoulombFriction(0.5, 0.5)


@dataclass(frozen=True)
class SceneConfiguration:
    """What `PlanningModel.configure` did to a context for one plan (for reports and tests).

    Attributes:
        holding: Name of the held object, or None.
        X_GO: Pose of the held object's box centre in gripper_link (identity if none).
        grasp_targets: Objects that contain the target point and are not checked against the hand.
        lowered_supports: Objects under the target or the hand whose top was lowered.
        start_contacts: "geometry|geometry" pairs closer than the margin at the start configuration,
            not checked in a context configured with relax_start_contacts (the planner uses such a
            context for the first segment of a motion only).
    """

    holding: str | None = None
    X_GO: RigidTransform = field(default_factory=RigidTransform)
    grasp_targets: tuple[str, ...] = ()
    lowered_supports: tuple[str, ...] = ()
    start_contacts: tuple[str, ...] = ()


class PlanningContext:
    """A diagram context of the PlanningModel, with the handles configure() needs."""

    def __init__(self, model: PlanningModel):
        self.diagram_context = model.diagram.CreateDefaultContext()
        self.plant_context = model.plant.GetMyMutableContextFromRoot(self.diagram_context)
        self.scene_graph_context = model.scene_graph.GetMyMutableContextFromRoot(self.diagram_context)
        self.filter_ids: list = []
        self.shapes: dict = {}  # geometry id -> (size, pose) last set with ChangeShape


class PlanningModel:
    """The planner's plant + SceneGraph for one robot placement and one set of object names.

    Args:
        world: The scene; its objects become anchored collision boxes, its robot's X_WB and
            torso_lift are welded in.
        finger_position: Each finger's (welded) opening [m] (0 closed .. 0.05 open).
    """

    def __init__(self, world: World, finger_position: float = 0.04):
        if not 0.0 <= finger_position <= 0.05:
            raise ValueError(f"finger_position must be in [0, 0.05] m, got {finger_position}")
        self.X_WB = world.robot.X_WB
        self.torso_lift = float(world.robot.torso_lift)
        self.object_names = world.object_names()
        builder = DiagramBuilder()
        self.plant, self.scene_graph = AddMultibodyPlantSceneGraph(builder, time_step=0.0)
        self.plant.set_name("planning_plant")
        self.model_instance = AddFetch(self.plant, X_WB=self.X_WB, name="fetch")
        self._weld_joint(TORSO_JOINT, self.torso_lift)
        for finger in FINGER_JOINTS:
            self._weld_joint(finger, finger_position)
        world_body = self.plant.world_body()
        self._object_geometry = {}
        for obj in world.objects:
            self._object_geometry[obj.name] = self.plant.RegisterCollisionGeometry(
                world_body, obj.X_WO, Box(*obj.size), f"object_{obj.name}", _FRICTION
            )
        self.gripper_frame = self.plant.GetFrameByName(GRIPPER_FRAME, self.model_instance)
        self._gripper_body = self.gripper_frame.body()
        self._held_geometry = self.plant.RegisterCollisionGeometry(
            self._gripper_body,
            _IDLE_HELD_POSE,
            Box(*[_IDLE_HELD_SIZE] * 3),
            HELD_OBJECT_GEOMETRY_NAME,
            _FRICTION,
        )
        self._support_copies = [
            self.plant.RegisterCollisionGeometry(
                world_body,
                _IDLE_SUPPORT_POSE,
                Box(*[_IDLE_HELD_SIZE] * 3),
                f"planner_lowered_support_{k}",
                _FRICTION,
            )
            for k in range(LOWERED_SUPPORT_COPIES)
        ]
        self.plant.Finalize()
        self.diagram = builder.Build()
        self.diagram.set_name("planning_model")
        assert self.plant.num_positions() == NUM_ARM_JOINTS
        assert np.array_equal(arm_joint_indices(self.plant, self.model_instance), np.arange(NUM_ARM_JOINTS))

        inspector = self.scene_graph.model_inspector()
        self._hand_geometry = self._geometries_of(self.plant.GetBodiesWeldedTo(self._gripper_body))
        self._hand_geometry.discard(self._held_geometry)
        world_bodies = [b for b in self.plant.GetBodiesWeldedTo(world_body) if b.index() != world_body.index()]
        self._fixed_robot_geometry = self._geometries_of(world_bodies)
        manager = self.scene_graph.collision_filter_manager()
        manager.Apply(
            CollisionFilterDeclaration().ExcludeBetween(
                GeometrySet(list(self._fixed_robot_geometry)),
                GeometrySet(list(self._object_geometry.values()) + self._support_copies),
            )
        )
        manager.Apply(
            CollisionFilterDeclaration().ExcludeBetween(
                GeometrySet(self._held_geometry), GeometrySet(list(self._hand_geometry))
            )
        )
        for link_a, link_b in NEVER_COLLIDING_LINK_PAIRS:
            manager.Apply(
                CollisionFilterDeclaration().ExcludeBetween(
                    GeometrySet(list(self._geometries_of([self.plant.GetBodyByName(link_a, self.model_instance)]))),
                    GeometrySet(list(self._geometries_of([self.plant.GetBodyByName(link_b, self.model_instance)]))),
                )
            )
        self._geometry_names = {gid: inspector.GetName(gid) for gid in inspector.GetAllGeometryIds()}
        self._hand_names = frozenset(self._geometry_names[g] for g in (*self._hand_geometry, self._held_geometry))
        self._robot_geometry = (
            set(self._geometry_names)
            - set(self._object_geometry.values())
            - set(self._support_copies)
            - {self._held_geometry}
        )
        self._frame_bodies = {}
        self._default_context = self.create_context()
        self.kinematics = ArmKinematics(self.plant, self._default_context.plant_context, self.model_instance)
        lower = self.plant.GetPositionLowerLimits()
        upper = self.plant.GetPositionUpperLimits()
        self.position_lower, self.position_upper = lower, upper
        self.velocity_upper = self.plant.GetVelocityUpperLimits()
        self.acceleration_upper = self.plant.GetAccelerationUpperLimits()
        acceleration = np.asarray(self.acceleration_upper, dtype=float)
        # (7,) the largest acceleration limit over each joint's: a rest-to-rest move of d takes
        # ~2 sqrt(d / a_max), so the planner weighs joint motions by it to favour fast joints.
        self.joint_time_weights = acceleration.max() / acceleration

    def _weld_joint(self, joint_name: str, position: float) -> None:
        plant = self.plant
        joint = plant.GetJointByName(joint_name, self.model_instance)
        for index in plant.GetJointActuatorIndices():
            actuator = plant.get_joint_actuator(index)
            if actuator.joint().index() == joint.index():
                plant.RemoveJointActuator(actuator)
        frame_on_parent, frame_on_child = joint.frame_on_parent(), joint.frame_on_child()
        X_FM = RigidTransform(np.asarray(joint.translation_axis()) * position)
        plant.RemoveJoint(joint)
        plant.WeldFrames(frame_on_parent, frame_on_child, X_FM)

    def _geometries_of(self, bodies) -> set:
        ids = set()
        for body in bodies:
            ids.update(self.plant.GetCollisionGeometriesForBody(body))
        return ids

    def is_compatible(self, world: World) -> bool:
        """Whether `world` can be planned in with this model (same objects, base and torso)."""
        return (
            world.object_names() == self.object_names
            and np.allclose(world.robot.X_WB.GetAsMatrix4(), self.X_WB.GetAsMatrix4())
            and abs(world.robot.torso_lift - self.torso_lift) < 1e-9
        )

    def create_context(self) -> PlanningContext:
        return PlanningContext(self)

    def gripper_pose(self, context: PlanningContext, q) -> RigidTransform:
        """X_WG at arm configuration q (7,)."""
        self.plant.SetPositions(context.plant_context, np.asarray(q, dtype=float))
        return self.plant.CalcRelativeTransform(context.plant_context, self.plant.world_frame(), self.gripper_frame)

    def geometry_name(self, geometry_id) -> str:
        return self._geometry_names.get(geometry_id, str(geometry_id))

    def configure(
        self,
        context: PlanningContext,
        world: World,
        q0,
        holding: str | None,
        target_position=None,
        margin: float = 0.0,
        phase: str = "transit",
        support_allowance: float = 0.0,
        straddled: tuple[str, ...] = (),
        straddled_margin: float | None = None,
        straddled_core: bool = False,
        self_collision: bool = True,
    ) -> SceneConfiguration:
        """Puts the scene of `world` into `context` for one phase of one plan (module docstring).

        Args:
            context: A context from create_context(); earlier transient filters are removed.
            world: The scene now (object poses); must be compatible with this model.
            q0: (7,) the start configuration [rad] (for the held object's grasp and start contacts).
            holding: Name of the held object, or None.
            target_position: (3,) gripper_link target in W [m], or None.
            margin: The planner's safety margin [m] (pairs closer than this at q0 are start
                contacts).
            straddled, straddled_margin: Objects whose pairs are start contacts when closer than
                straddled_margin (if given) instead of `margin` (the object between the fingers
                at a release, for checks that otherwise excuse only real contacts).
            straddled_core: In the "start" phase, instead of excusing the hand's pairs with a
                straddled object, shrink that object (for every link) to the core the hand at q0
                is margin + STRADDLED_CORE_GAP from: the hand may slide out along the object, not
                cut through it (its hand pairs within the margin of the real box are still
                reported in start_contacts, which phases.phase_times reads).
            phase: One of PHASES. "transit": every object counts in full. "start" (the first part
                of a motion): also the supports under the hand at q0 are lowered and the pairs
                closer than `margin` at q0 are not checked. "approach" (the end of a motion, and
                the goal configuration): the supports under the target are lowered and an object
                containing the target is shrunk for the hand (not checked with it when holding).
            support_allowance: How far the top of a support (under the hand at the start, or
                under the target) may be approached in the "start" and "approach" phases [m]: it is
                lowered by this less SUPPORT_CLEARANCE (not at all if that is <= 0).
            self_collision: False leaves the robot's links out against each other (the held
                object still counts against the arm): the optimiser's constraints leave them to
                the dense check, which keeps them (is_self_pair tells them apart).

        Returns:
            What was configured.

        Raises:
            ValueError: `world` has other objects than the model, `holding` names no object, or
                `phase` is unknown.
        """
        if phase not in PHASES:
            raise ValueError(f"phase={phase!r}; expected one of {PHASES}")
        if not support_allowance >= 0:
            raise ValueError(f"support_allowance must be >= 0 m, got {support_allowance}")
        if not self.is_compatible(world):
            raise ValueError(
                "world does not match the planning model (objects, base pose or torso height "
                f"changed): model objects {self.object_names}, world objects {world.object_names()}"
            )
        if holding is not None and holding not in self.object_names:
            raise ValueError(f"holding={holding!r} names no object; the scene has: {', '.join(self.object_names)}")
        sg = self.scene_graph
        manager = sg.collision_filter_manager(context.scene_graph_context)
        for filter_id in context.filter_ids:
            manager.RemoveDeclaration(filter_id)
        context.filter_ids = []
        X_WG0 = self.gripper_pose(context, q0)

        # The held object rides on the gripper (its world box is filtered out below).
        X_GO = RigidTransform()
        if holding is not None:
            held = world.object(holding)
            # The grasp as the world records it (robot.X_WG and the object's pose, both measured)
            # when the world says this object is held; else relative to the gripper at q0.
            X_WG_grasp = world.robot.X_WG if world.robot.holding == holding else X_WG0
            X_GO = X_WG_grasp.inverse() @ held.X_WO
            self._set_shape(context, self._held_geometry, held.size, X_GO)
        else:
            self._set_shape(context, self._held_geometry, [_IDLE_HELD_SIZE] * 3, _IDLE_HELD_POSE)

        # Points whose supports get lowered in this phase: the hand and the held object at the
        # start, or the target at the end.
        points = []
        if phase == "start":
            points.append((X_WG0.translation(), SUPPORT_REACH))
            if holding is not None:
                points.append((world.object(holding).position, SUPPORT_REACH))
        if phase == "approach" and target_position is not None and holding is not None:
            # And the held object's centre there, below the gripper by its grasp: over the floor of
            # a box 10 cm deep the target of a 12 cm can is 10.1 cm up, its centre 6.6 cm.
            depth = float(np.linalg.norm(X_GO.translation()))
            points.append((np.asarray(target_position, dtype=float) - [0.0, 0.0, depth], SUPPORT_REACH))
        if phase == "approach" and target_position is not None:
            points.append((np.asarray(target_position, dtype=float), SUPPORT_REACH))
        # A support is lowered by less than the allowance: SUPPORT_CLEARANCE of its top stays.
        lowering = max(support_allowance - SUPPORT_CLEARANCE, 0.0)
        grasp_targets, supports, copied = [], [], []
        for obj in world.objects:
            size = np.asarray(obj.size, dtype=float)
            X_WO = obj.X_WO
            if obj.name == holding:
                pass
            elif (
                phase == "approach" and target_position is not None and box_contains(obj, target_position, inflate=0.01)
            ):
                grasp_targets.append(obj.name)
                if holding is None:
                    # A pick: the fingers close around the object, never through it (with objects
                    # as bodies a finger swept through it pushes it away). Its box shrunk on every
                    # side keeps the hand GRASP_TARGET_CLEARANCE out of the real one at the samples.
                    # With no allowance (the dense checks) it is shrunk by GRASP_TOUCH: touching
                    # what it grasps is allowed, cutting into it is not.
                    shrink = max(support_allowance - GRASP_TARGET_CLEARANCE, GRASP_TOUCH)
                    size = np.maximum(size - 2.0 * shrink, _IDLE_HELD_SIZE)
            elif phase == "start" and straddled_core and obj.name in straddled:
                pass  # shrunk to its core below, for every link
            elif size[2] > lowering and any(top_face_under(obj, p, reach) for p, reach in points):
                supports.append(obj.name)
                size = size - np.array([0.0, 0.0, lowering])
                shift = X_WO.rotation().matrix()[:, 2] * (0.5 * lowering)
                X_WO = RigidTransform(X_WO.rotation(), X_WO.translation() - shift)
                if len(copied) < len(self._support_copies):
                    # The hand and the held object see the lowered copy, the rest the real box.
                    copy = self._support_copies[len(copied)]
                    self._set_shape(context, copy, size, X_WO)
                    copied.append((obj.name, copy))
                    size, X_WO = np.asarray(obj.size, dtype=float), obj.X_WO
            self._set_shape(context, self._object_geometry[obj.name], size, X_WO)
        for copy in self._support_copies[len(copied) :]:
            self._set_shape(context, copy, [_IDLE_HELD_SIZE] * 3, _IDLE_SUPPORT_POSE)
        cored = []
        if phase == "start" and straddled_core:
            for name in straddled:
                if name != holding:
                    cored += self._shrink_to_core(context, world.object(name), q0, margin)

        # SceneGraph forgets a geometry's collision filters when its shape changes, so every
        # filter is (re)declared here, on top of the model's.
        hand = GeometrySet(list(self._hand_geometry))
        everything = GeometrySet(list(self._geometry_names.keys()))
        declaration = CollisionFilterDeclaration()
        declaration.ExcludeBetween(
            GeometrySet(list(self._fixed_robot_geometry)),
            GeometrySet(list(self._object_geometry.values())),
        )
        declaration.ExcludeBetween(GeometrySet(self._held_geometry), hand)
        if holding is not None:
            declaration.ExcludeBetween(GeometrySet(self._object_geometry[holding]), everything)
        else:
            # The idle held-object box lies inside the palm: it stands for nothing.
            declaration.ExcludeBetween(GeometrySet(self._held_geometry), everything)
        if grasp_targets and holding is not None:
            declaration.ExcludeBetween(hand, GeometrySet([self._object_geometry[name] for name in grasp_targets]))
        hand_and_held = GeometrySet(list(self._hand_geometry) + [self._held_geometry])
        not_hand = GeometrySet(
            [g for g in self._geometry_names if g not in self._hand_geometry and g != self._held_geometry]
        )
        for name, copy in copied:
            declaration.ExcludeBetween(GeometrySet(self._object_geometry[name]), hand_and_held)
            declaration.ExcludeBetween(GeometrySet(copy), not_hand)
        for copy in self._support_copies[len(copied) :]:
            declaration.ExcludeBetween(GeometrySet(copy), everything)
        if not self_collision:
            declaration.ExcludeWithin(GeometrySet(list(self._robot_geometry)))
        context.filter_ids.append(manager.ApplyTransient(declaration))

        # Pairs already closer than the margin at the start (the object just released between the
        # fingers, a held object touching the torso in a tucked start) cannot be avoided at first.
        start_contacts = []
        copy_of = {copy: self._object_geometry[name] for name, copy in copied}
        if phase == "start":
            query = self._query(context, q0)
            declaration = CollisionFilterDeclaration()
            loose = {self._object_geometry[name] for name in straddled}
            widest = max(margin, straddled_margin or 0.0, 1e-6)
            for pair in query.ComputeSignedDistancePairwiseClosestPoints(widest):
                involved = copy_of.get(pair.id_A, pair.id_A) in loose or (copy_of.get(pair.id_B, pair.id_B) in loose)
                if pair.distance < (straddled_margin if involved and straddled_margin else margin):
                    declaration.ExcludeBetween(GeometrySet(pair.id_A), GeometrySet(pair.id_B))
                    # A lowered support's copy is named as the support it stands for.
                    name_a, name_b = (self.geometry_name(copy_of.get(g, g)) for g in (pair.id_A, pair.id_B))
                    start_contacts.append(f"{name_a}|{name_b}")
            if start_contacts:
                context.filter_ids.append(manager.ApplyTransient(declaration))
            start_contacts += [pair for pair in cored if pair not in start_contacts]
        return SceneConfiguration(
            holding=holding,
            X_GO=X_GO,
            grasp_targets=tuple(grasp_targets),
            lowered_supports=tuple(supports),
            start_contacts=tuple(sorted(start_contacts)),
        )

    def _shrink_to_core(self, context: PlanningContext, obj: WorldObject, q0, margin: float) -> list[str]:
        """Shrinks the straddled `obj` in `context` to the core the hand at q0 is margin +
        STRADDLED_CORE_GAP from; returns its hand pairs within the margin of the real box ([] and
        the real box if none)."""
        geometry = self._object_geometry[obj.name]
        self._set_shape(context, geometry, obj.size, obj.X_WO)
        pairs = [
            pair
            for pair in self._query(context, q0).ComputeSignedDistancePairwiseClosestPoints(margin)
            if geometry in (pair.id_A, pair.id_B) and ({pair.id_A, pair.id_B} & self._hand_geometry)
        ]
        if not pairs:
            return []
        shrink = margin - min(pair.distance for pair in pairs) + STRADDLED_CORE_GAP
        self._set_shape(context, geometry, np.maximum(np.asarray(obj.size) - 2.0 * shrink, _IDLE_HELD_SIZE), obj.X_WO)
        return [self._pair_name(pair) for pair in pairs]

    def _pair_name(self, pair) -> str:
        return f"{self.geometry_name(pair.id_A)}|{self.geometry_name(pair.id_B)}"

    def is_hand_pair(self, pair: str) -> bool:
        """Whether a pair name "A|B" (as min_clearances gives) involves the hand (gripper_link and
        the fingers) or the held object."""
        return any(name in self._hand_names for name in pair.split("|"))

    def is_self_pair(self, pair: str) -> bool:
        """Whether a pair name "A|B" (as min_clearances gives) is two of the robot's links."""
        robot = {self._geometry_names[g] for g in self._robot_geometry}
        names = pair.split("|")
        return len(names) == 2 and all(name in robot for name in names)

    def _set_shape(self, context: PlanningContext, geometry_id, size, X_FG: RigidTransform) -> None:
        """ChangeShape in the context, skipped when nothing changed (it resets the pair cache)."""
        key = (
            tuple(np.round(np.asarray(size, dtype=float), 12)),
            tuple(np.round(X_FG.GetAsMatrix34().reshape(-1), 12)),
        )
        if context.shapes.get(geometry_id) == key:
            return
        self.scene_graph.ChangeShape(
            context.scene_graph_context, self.plant.get_source_id(), geometry_id, Box(*size), X_FG
        )
        context.shapes[geometry_id] = key

    def _query(self, context: PlanningContext, q):
        self.plant.SetPositions(context.plant_context, np.asarray(q, dtype=float))
        return self.plant.get_geometry_query_input_port().Eval(context.plant_context)

    def _body_frame(self, geometry_id, inspector):
        frame_id = inspector.GetFrameId(geometry_id)
        if frame_id not in self._frame_bodies:
            body = self.plant.GetBodyFromFrameId(frame_id)
            self._frame_bodies[frame_id] = None if body is None else body.body_frame()
        return self._frame_bodies[frame_id]

    def signed_distances(
        self, context: PlanningContext, q_samples, max_distance: float, with_gradients: bool = True
    ) -> SignedDistanceSamples:
        """All unfiltered geometry pairs closer than `max_distance` at each configuration.

        The gradient of a pair's distance is n_BA_W . (J_A(Ca) - J_B(Cb)) with the witness points
        Ca, Cb and the unit normal from B to A, evaluated with the double plant (box-box signed
        distance has no AutoDiffXd implementation).

        Args:
            context: A configured context.
            q_samples: (m, 7) configurations [rad].
            max_distance: Only pairs closer than this are returned [m].
            with_gradients: If False, gradients are zeros (cheaper).
        """
        q_samples = np.atleast_2d(np.asarray(q_samples, dtype=float))
        plant, world_frame = self.plant, self.plant.world_frame()
        indices, distances, gradients, names = [], [], [], []
        for s, q in enumerate(q_samples):
            query = self._query(context, q)
            inspector = query.inspector()
            for pair in query.ComputeSignedDistancePairwiseClosestPoints(max_distance):
                indices.append(s)
                distances.append(pair.distance)
                names.append(self._pair_name(pair))
                gradient = np.zeros(NUM_ARM_JOINTS)
                if with_gradients:
                    for geometry_id, p_GC, sign in (
                        (pair.id_A, pair.p_ACa, 1.0),
                        (pair.id_B, pair.p_BCb, -1.0),
                    ):
                        frame = self._body_frame(geometry_id, inspector)
                        if frame is None or frame.body().index() == plant.world_body().index():
                            continue
                        p_BC = inspector.GetPoseInFrame(geometry_id) @ p_GC
                        J = plant.CalcJacobianTranslationalVelocity(
                            context.plant_context,
                            JacobianWrtVariable.kQDot,
                            frame,
                            p_BC,
                            world_frame,
                            world_frame,
                        )
                        gradient += sign * (pair.nhat_BA_W @ J)
                gradients.append(gradient)
        return SignedDistanceSamples(
            sample_index=np.array(indices, dtype=int),
            distances=np.array(distances, dtype=float),
            gradients=np.array(gradients, dtype=float).reshape(-1, NUM_ARM_JOINTS),
            names=tuple(names),
        )

    def min_clearances(
        self, context: PlanningContext, q_samples, horizon: float, ignore=None
    ) -> tuple[np.ndarray, list]:
        """Smallest signed distance at each configuration, capped at `horizon` [m]; `ignore(s, pair)`,
        if given, says which pairs ("A|B") not to count at sample s.

        Returns:
            ((m,) clearances [m], list of the closest pair's names per sample, "" when none is
            within the horizon).
        """
        q_samples = np.atleast_2d(np.asarray(q_samples, dtype=float))
        clearance = np.full(len(q_samples), float(horizon))
        closest = [""] * len(q_samples)
        for s, q in enumerate(q_samples):
            pairs = self._query(context, q).ComputeSignedDistancePairwiseClosestPoints(horizon)
            if ignore is not None:
                pairs = [pair for pair in pairs if not ignore(s, self._pair_name(pair))]
            if pairs:
                nearest = min(pairs, key=lambda pair: pair.distance)
                if nearest.distance < clearance[s]:
                    clearance[s], closest[s] = nearest.distance, self._pair_name(nearest)
        return clearance, closest
