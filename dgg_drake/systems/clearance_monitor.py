"""ClearanceMonitor: measures how close the robot (and what it holds) comes to the scene's objects."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
from pydrake.common.value import Value
from pydrake.geometry import Box, Capsule, Cylinder, Sphere
from pydrake.multibody.tree import BodyIndex
from pydrake.systems.framework import LeafSystem

from dgg_drake.systems.context_log import declare_log, log_of
from dgg_drake.systems.messages import ObjectName
from dgg_drake.world import World, WorldObject

CONTACT_TOLERANCE = 0.0
"""A signed distance <= -this [m] between parts that may not touch counts as a contact: 0, any
touch counts (the planner's dense check counts the same; a 1 mm threshold hid links lying on the
table at 0.0 mm)."""

LET_GO_SEPARATION = 0.03
"""After the gripper lets go of an object, by releasing it or by no longer closing on it (a new
command interrupted the grasp), the fingers brushing that object as the hand leaves it do not count
as contacts until the gripper and fingers have once been this far from it [m] (twice the planner's
margin, within which its checks excuse the object between the fingers). Not a time: the
arm may rest at the release for as long as the next plan takes.)"""


class LetGoTracker:
    """Which objects the gripper let go of and has not yet moved clear of.

    It lets go of an object when it stops holding it (a release) or stops closing on it without
    holding it (a new command interrupted the grasp).

    Args:
        holding: What the gripper holds at the start (or None).
    """

    def __init__(self, holding: str | None = None):
        self._holding, self._target, self._let_go = holding, None, frozenset()

    def update(self, holding: str | None, target: str | None, hand_distances: dict) -> set[str]:
        """Records the gripper's state; returns the objects let go of and not yet left.

        Args:
            holding: The held object now, or None.
            target: The object the gripper closes on now, or None.
            hand_distances: object name -> the smallest distance [m] of the gripper and fingers to
                it now (objects farther than the monitor measures may be absent: they are left).
        """
        let_go = set(self._let_go)
        for before, now in ((self._holding, holding), (self._target, target)):
            if before is not None and now != before and before != holding:
                let_go.add(before)
        let_go = {name for name in let_go if hand_distances.get(name, np.inf) <= LET_GO_SEPARATION and name != holding}
        self._holding, self._target, self._let_go = holding, target, frozenset(let_go)
        return let_go


RESTING_ALLOWANCE = 0.01
"""A held object touching the top of the object under it by less than this [m] is being placed,
not colliding."""


@dataclass
class ClearanceLog:
    """What the monitor saw, one row per sample.

    Attributes:
        times: Sample times [s].
        min_clearance: Smallest signed distance [m] between the robot or the held object and any other
            object at each sample (negative: penetration).
        nearest_pair: (robot part, object) of that smallest distance, per sample.
        contacts: (time, robot part, object, depth [m]) at the start of each contact.
        end_effector_approach: object name -> the smallest distance [m] the end effector (gripper
            and fingers) or the held object ever came to it (objects never within max_distance are
            absent).
        per_part: robot part (link, or the held object's name) -> (the smallest distance [m] it
            ever had to an object it may not touch, that object).
    """

    times: list = field(default_factory=list)
    min_clearance: list = field(default_factory=list)
    nearest_pair: list = field(default_factory=list)
    contacts: list = field(default_factory=list)
    end_effector_approach: dict = field(default_factory=dict)
    per_part: dict = field(default_factory=dict)


class _Memory:
    """What a monitor remembers in one context: its log, the pairs in contact, what it let go of."""

    def __init__(self, holding: str | None):
        self.log = ClearanceLog()
        self.in_contact = set()
        self.let_go = LetGoTracker(holding)


def _bounding_radius(shape) -> float:
    """The radius [m] of a sphere about a shape's frame origin that holds the whole shape."""
    if isinstance(shape, Box):
        return 0.5 * float(np.linalg.norm(shape.size()))
    if isinstance(shape, Sphere):
        return float(shape.radius())
    if isinstance(shape, Cylinder):
        return float(np.hypot(shape.radius(), 0.5 * shape.length()))
    if isinstance(shape, Capsule):
        return float(shape.radius() + 0.5 * shape.length())
    raise TypeError(f"the clearance monitor has no bound for a {type(shape).__name__}")


@dataclass
class _Candidates:
    """The pairs one measurement may ask (ClearanceMonitor._candidates), one entry each.

    Attributes:
        bound: (n,) lower bound of the pair's signed distances [m].
        obj: (n,) index of the other object.
        column: (n,) index of the robot geometry, or the number of robot geometries: the held object.
        ee: (n,) the part is the end effector (gripper, fingers) or the held object.
        held: (n,) the part is the held object.
        results: candidate index -> its box pairs' signed distance results, once asked.
    """

    bound: np.ndarray
    obj: np.ndarray
    column: np.ndarray
    ee: np.ndarray
    held: np.ndarray
    results: dict = field(default_factory=dict)


class ClearanceMonitor(LeafSystem):
    """Samples robot-object signed distances and counts contacts.

    It asks the simulation's own SceneGraph (its `query` input: the one query object that holds
    the robot, the furniture and the objects, kinematic or plant bodies alike) for the signed
    distance of each robot collision geometry, and of the held object, to each object's boxes,
    pair by pair: a pair query ignores the collision filters, which keep robot-object pairs from
    the plant when the objects are kinematic and box-box pairs among the objects' bodies (their
    corner spheres touch instead). A pair is not asked when the distance from the robot geometry's
    (or the held object's) bounding sphere to the other object's box, a lower bound of theirs, is
    beyond max_distance, nor, when sampling, when that bound shows it cannot change the log
    (measure's `log`).
    Contacts between the gripper and the object it holds, and between a held object and the object it
    is resting on, do not count.

    Input ports:
        query: the simulation SceneGraph's QueryObject.
        object_poses: dict name -> X_WO (SceneObjects' or PhysicalObjects' object_poses).
        holding: ObjectName: the held object.
        grasp_target: ObjectName: the object the gripper is closing on (optional): the gripper and
            fingers touching it do not count as contacts.
    """

    def __init__(
        self,
        plant,
        scene_graph,
        world: World,
        gripper_bodies,
        object_geometries: dict,
        period: float = 0.02,
        max_distance: float = 1.0,
    ):
        """
        Args:
            plant: The simulation plant (finalized).
            scene_graph: The simulation's SceneGraph.
            world: The initial world (object boxes).
            gripper_bodies: BodyIndex values of the gripper and finger links (may touch a held object).
            object_geometries: object name -> the GeometryIds of its collision boxes in
                `scene_graph` (its box, or a container's floor and walls, in
                WorldObject.collision_boxes order): SceneObjects.object_geometries, or the plant
                bodies' ObjectBody.collision_geometries. Every other collision geometry of the
                plant is the robot's.
            period: Sampling period [s].
            max_distance: Distances beyond this [m] are not computed (reported as this value).
        """
        super().__init__()
        self._max_distance = max_distance
        self._objects = world.objects
        self._gripper_bodies = {int(b) for b in gripper_bodies}
        self._part_of = {}  # GeometryId -> ("robot", body name, BodyIndex) or ("object", name)
        self._box_of = {}  # an object's GeometryId -> (X_OP, size) of that box in the object's frame
        self._object_geometries = {name: tuple(ids) for name, ids in object_geometries.items()}
        inspector = scene_graph.model_inspector()
        # The objects' own bodies, when they are plant bodies (their corner spheres are theirs too).
        object_bodies = {
            plant.GetBodyFromFrameId(inspector.GetFrameId(g)) for ids in object_geometries.values() for g in ids
        }
        object_bodies = {int(body.index()) for body in object_bodies if body is not None}
        self._robot_geometries = []  # (GeometryId, bounding radius [m])
        for index in range(plant.num_bodies()):
            if index in object_bodies:
                continue
            body = plant.get_body(BodyIndex(index))
            for geometry_id in plant.GetCollisionGeometriesForBody(body):
                self._part_of[geometry_id] = ("robot", body.name(), index)
                self._robot_geometries.append((geometry_id, _bounding_radius(inspector.GetShape(geometry_id))))
        for obj in self._objects:
            for geometry_id, (_, X_OP, size) in zip(self._object_geometries[obj.name], obj.collision_boxes()):
                self._part_of[geometry_id] = ("object", obj.name)
                self._box_of[geometry_id] = (X_OP, size)
        self._robot_ids = [g for g, _ in self._robot_geometries]
        self._robot_radii = np.array([r for _, r in self._robot_geometries])
        self._reach = {o.name: 0.5 * float(np.linalg.norm(o.size)) for o in self._objects}
        self._object_names = [o.name for o in self._objects]
        self._half_sizes = np.array([0.5 * np.asarray(o.size, dtype=float) for o in self._objects]).reshape(-1, 3)
        self._robot_parts = [self._part_of[g][1] for g in self._robot_ids]
        # Per robot geometry, and False for the held object (the last column of _candidates).
        self._robot_is_gripper = np.array(
            [self._part_of[g][2] in self._gripper_bodies for g in self._robot_ids] + [False]
        )
        # The log lives in the context (systems.context_log): each simulation has its own.
        initially_held = world.robot.holding
        self._memory_entry = declare_log(self, "memory", lambda: _Memory(initially_held))
        self._query_port = self.DeclareAbstractInputPort("query", scene_graph.get_query_output_port().Allocate())
        self._object_poses_port = self.DeclareAbstractInputPort("object_poses", Value({}))
        self._holding_port = self.DeclareAbstractInputPort("holding", Value(ObjectName()))
        self._grasp_target_port = self.DeclareAbstractInputPort("grasp_target", Value(ObjectName()))
        self.DeclarePeriodicPublishEvent(period, 0.0, self._sample)
        self.set_name("clearance_monitor")

    def _memory(self, context) -> _Memory:
        return log_of(self._memory_entry, context)

    def GetLog(self, context) -> ClearanceLog:
        """The ClearanceLog of the simulation of `context` (this system's context)."""
        return self._memory(context).log

    def _candidates(self, query, object_poses: dict, holding: str | None) -> _Candidates:
        """The pairs to ask: each robot geometry and the held object against each other object
        whose whole box is within max_distance of its bounding sphere (that distance is the lower
        bound of the pair's signed distances), object by object, the robot's geometries in order,
        then the held object."""
        names = self._object_names
        num_robot = len(self._robot_ids)
        centres = np.array([query.GetPoseInWorld(g).translation() for g in self._robot_ids])
        poses = [object_poses[name] for name in names]
        R_WO = np.array([X.rotation().matrix() for X in poses])  # (K, 3, 3)
        p_WO = np.array([X.translation() for X in poses])  # (K, 3)
        # Every robot geometry's centre's distance to every object's box at once (0 inside it).
        p_O = (centres[None, :, :] - p_WO[:, None, :]) @ R_WO  # (K, R, 3)
        gaps = np.linalg.norm(np.maximum(np.abs(p_O) - self._half_sizes[:, None, :], 0.0), axis=2) - self._robot_radii
        # Column num_robot: the held object (its centre's distance less its bounding radius).
        bounds = np.full((len(names), num_robot + 1), np.inf)
        bounds[:, :num_robot] = gaps
        if holding is not None:
            held_p_O = ((object_poses[holding].translation() - p_WO)[:, None, :] @ R_WO)[:, 0, :]  # (K, 3)
            held_gaps = np.linalg.norm(np.maximum(np.abs(held_p_O) - self._half_sizes, 0.0), axis=1)
            bounds[:, num_robot] = held_gaps - self._reach[holding]
            bounds[names.index(holding), num_robot] = np.inf
        obj, column = np.nonzero(bounds <= self._max_distance)  # row-major: the order above
        held = column == num_robot
        return _Candidates(bounds[obj, column], obj, column, held | self._robot_is_gripper[column], held)

    def measure(
        self,
        query,
        object_poses: dict,
        holding: str | None,
        grasp_target: str | None = None,
        just_released=(),
        log: ClearanceLog | None = None,
    ):
        """Signed distances of all counted pairs, from `query` (the simulation SceneGraph's
        QueryObject, the objects at `object_poses`), within max_distance.

        With `log` only the pairs that can change it are asked (by their lower bounds): those that
        may be a part's or the end effector's nearest yet, a touch, or the hand within
        LET_GO_SEPARATION of an object, then, nearest first, those that may be this sample's nearest
        counted pair; the others are left out (the log comes out the same as with every pair).

        Returns:
            list of (distance [m], robot part or held object's name, other object's name, whether
            the part is the end effector or the held object, whether the pair counts: the gripper
            with what it holds or closes on, and a held object with what it rests on, do not).
        """
        c = self._candidates(query, object_poses, holding)
        names, num_robot = self._object_names, len(self._robot_ids)
        parts = [self._robot_parts[i] if i < num_robot else holding for i in range(num_robot + 1)]
        # Excused: the gripper with what it holds, closes on or just let go of (never the held object's pairs).
        excused_objects = np.array([name == holding for name in names])
        end_effector_excused = np.array([name == grasp_target or name in just_released for name in names])
        excused = ~c.held & (excused_objects[c.obj] | (c.ee & end_effector_excused[c.obj]))
        if log is None:
            asked = range(len(c.bound))
        else:
            # The largest distance at which a pair could change the log, but for this sample's nearest:
            # the hand within LET_GO_SEPARATION, and for a counted pair its part's or the end
            # effector's nearest yet (or a touch: never below 0).
            part_nearest = np.array([log.per_part.get(part, (np.inf, None))[0] for part in parts])
            approach = np.array([log.end_effector_approach.get(name, np.inf) for name in names])
            reach = np.where(c.ee, LET_GO_SEPARATION, 0.0)
            counted_reach = np.maximum(reach, np.maximum(part_nearest[c.column], np.where(c.ee, approach[c.obj], 0.0)))
            reach = np.where(excused, reach, counted_reach)
            # Those within their reach are asked whatever this sample's nearest turns out to be; the
            # others only if they may still be it: counted, and within the nearest counted distance
            # so far (nearest first, so the first beyond it ends the search).
            within = c.bound <= reach
            asked = list(np.flatnonzero(within))
            counted = [k for k in asked if not excused[k] and not c.held[k]]
            best = min((r.distance for k in counted for r in self._ask(query, c, k, holding)), default=np.inf)
            rest = np.flatnonzero(~within & ~excused)
            for k in rest[np.argsort(c.bound[rest], kind="stable")]:
                if c.bound[k] > best:
                    break
                asked.append(k)
                if not c.held[k]:
                    best = min(best, min(r.distance for r in self._ask(query, c, k, holding)))
            asked = sorted(asked)
        pairs = []
        for k in asked:
            part, obj, held = parts[c.column[k]], names[c.obj[k]], bool(c.held[k])
            for result in self._ask(query, c, k, holding):
                distance = result.distance
                if distance > self._max_distance:
                    continue
                if held:
                    other_box = result.id_B if self._part_of[result.id_B] == ("object", obj) else result.id_A
                    resting = distance > -RESTING_ALLOWANCE and self._is_below(object_poses, part, obj, other_box)
                    pairs.append((distance, part, obj, True, not resting))
                else:
                    pairs.append((distance, part, obj, bool(c.ee[k]), not excused[k]))
        return pairs

    def _ask(self, query, c: _Candidates, k: int, holding: str | None) -> list:
        """The signed distance results of candidate k's box pairs (asked once per candidate)."""
        if k not in c.results:
            obj, column = c.obj[k], c.column[k]
            boxes = self._object_geometries[self._object_names[obj]]
            if c.held[k]:
                ids = [(held, box) for held in self._object_geometries[holding] for box in boxes]
            else:
                ids = [(self._robot_ids[column], box) for box in boxes]
            c.results[k] = [query.ComputeSignedDistancePairClosestPoints(a, b) for a, b in ids]
        return c.results[k]

    def _is_below(self, object_poses, held: str, other: str, other_box) -> bool:
        """Whether the top of `other`'s box `other_box` (a GeometryId: the object's box, or a
        container's floor) is under the centre of `held` (it is what `held` rests on)."""
        X_OP, size = self._box_of[other_box]
        o = WorldObject(other, "block", "white", size, object_poses[other].multiply(X_OP), shape="box")
        p = object_poses[held].translation()
        c = o.corners()
        return bool(
            c[:, 0].min() <= p[0] <= c[:, 0].max() and c[:, 1].min() <= p[1] <= c[:, 1].max() and o.top_z <= p[2]
        )

    def _grasp_target(self, context) -> str | None:
        """The object being grasped, if the grasp target port is connected and says one."""
        return self._grasp_target_port.Eval(context).name if self._grasp_target_port.HasValue(context) else None

    def overlaps(self, context, tolerance: float = 0.0) -> list[tuple[float, str, str]]:
        """The counted pairs that overlap by more than `tolerance` [m] in `context` (this system's).

        Returns:
            (depth [m], robot part or held object's name, other object's name), deepest first.
        """
        target = self._grasp_target(context)
        pairs = self.measure(
            self._query_port.Eval(context),
            self._object_poses_port.Eval(context),
            self._holding_port.Eval(context).name,
            target,
        )
        return sorted(((-d, part, obj) for d, part, obj, _, counts in pairs if counts and -d > tolerance), reverse=True)

    def _sample(self, context):
        t = context.get_time()
        holding = self._holding_port.Eval(context).name
        target = self._grasp_target(context)
        object_poses = self._object_poses_port.Eval(context)
        query = self._query_port.Eval(context)
        memory = self._memory(context)
        log = memory.log
        pairs = self.measure(query, object_poses, holding, target, log=log)
        hand_distances = {}
        for distance, part, obj, is_end_effector, _ in pairs:
            if is_end_effector and part != holding:
                hand_distances[obj] = min(hand_distances.get(obj, np.inf), distance)
        just_released = memory.let_go.update(holding, target, hand_distances)
        if just_released:
            pairs = self.measure(query, object_poses, holding, target, just_released, log=log)
        counted = [p for p in pairs if p[4]]
        nearest = min(counted, default=(self._max_distance, None, None, False, True))
        log.times.append(t)
        log.min_clearance.append(float(nearest[0]))
        log.nearest_pair.append((nearest[1], nearest[2]))
        approach = log.end_effector_approach
        for distance, part, obj, is_end_effector, _ in counted:
            if is_end_effector:
                approach[obj] = min(approach.get(obj, np.inf), float(distance))
            if distance < log.per_part.get(part, (np.inf, None))[0]:
                log.per_part[part] = (float(distance), obj)
        # A contact counts when it begins. One that goes on from an excused moment (the fingers
        # around an object as it is released) is the same contact, not a new one.
        touching = {(p, o): (d, c) for d, p, o, _, c in pairs if d <= -CONTACT_TOLERANCE}
        for pair, (depth, counts) in touching.items():
            if counts and pair not in memory.in_contact:
                log.contacts.append((t, pair[0], pair[1], float(-depth)))
        memory.in_contact = set(touching)
