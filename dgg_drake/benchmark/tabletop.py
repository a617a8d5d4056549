"""The benchmark's random table tops: a table, objects resting on it without overlaps, and
where the arm reaches (pure and seeded: everything random comes from the generator passed in).

Frames: W world (the robot's base_link sits at its origin, facing +x; +y is the robot's left).
"""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass

import numpy as np

from dgg_drake.mapping import p_BShoulder_at_zero_lift
from dgg_drake.scenario import COLORS, TUCKED_ARM_POSITIONS, Pose, SceneObject
from dgg_drake.vocabulary import COMPATIBLE_CATEGORIES
from dgg_drake.world import ARM_JOINT_NAMES

READY_ARM_POSITIONS = {
    "shoulder_pan_joint": -0.346, "shoulder_lift_joint": -1.208, "upperarm_roll_joint": -0.028,
    "elbow_flex_joint": 1.574, "forearm_roll_joint": 0.009, "wrist_flex_joint": 1.184,
    "wrist_roll_joint": 0.0,
}  # fmt: skip
"""The scenarios' ready pose: the gripper points down over the front of the table."""
TORSO_LIFT = 0.2  # every episode's torso_lift [m] (the table's height varies instead)
SPEAKER = Pose(xyz=[1.6, 0.0, 1.6], rpy_deg=[0.0, 0.0, 180.0])  # the person, facing the robot

# Sizes [m]: (x, y, z) ranges; "round" objects have equal x and y. The graspable ones are at most
# mapping.MAX_GRASP_WIDTH (69.3 mm) across: the open fingers take nothing wider (before, 80% of the
# first 134 episodes' failed picks were of cups, mugs and bottles 70-82 mm across).
_SIZES = {
    "block": ((0.04, 0.06), None, None),
    "cube": ((0.05, 0.069), None, None),
    "cup": ((0.06, 0.069), "round", (0.08, 0.10)),
    "mug": ((0.062, 0.069), "round", (0.09, 0.10)),
    "can": ((0.062, 0.068), "round", (0.11, 0.125)),
    "bottle": ((0.06, 0.069), "round", (0.16, 0.20)),
    "bowl": ((0.14, 0.18), "round", (0.05, 0.07)),
    "box": ((0.15, 0.24), (0.15, 0.24), (0.06, 0.10)),
    "book": ((0.15, 0.22), (0.22, 0.29), (0.02, 0.04)),
    "laptop": ((0.30, 0.34), (0.22, 0.24), (0.02, 0.025)),
    "plate": ((0.18, 0.24), "round", (0.015, 0.02)),
}
GRASPABLE = ("block", "cube", "cup", "mug", "can", "bottle")
SUPPORTS = ("plate", "book", "box", "laptop")  # besides the table
UPRIGHT_CATEGORIES = ("cup", "mug", "can", "bottle")

# The arm reaches a table-top point when its horizontal distance from the shoulder is in
# REACH (mapping.REACH_MIN/MAX bracket it at 0.35-0.82 m; the benchmark keeps well inside): out to
# where a top-down hand still reaches the table's objects (mapping.top_down_reach_excess: 0.63-0.65 m
# at 0.78-0.85 m high with the benchmark's torso lift; at 0.70 m the mapper found no spot on a box
# for a cup, seed 2026 episode 16).
SHOULDER_XY = p_BShoulder_at_zero_lift[:2]  # shoulder_lift_joint over base_link, any torso lift [m]
REACH = (0.42, 0.62)
REACH_MAX_Y = 0.42  # and |y| below this [m]
EDGE_MARGIN = 0.04  # objects keep this far inside the table's edges [m]
GAP = {"cluttered": 0.015, "sparse": 0.06}  # space between neighbouring footprints [m]
FINGER_ROOM = 0.05  # an object to be grasped has this much free space around it [m]
SPOT_ROOM = 0.10  # a place spot is this far from every other object [m]
READY_KEEP_OUT = 0.14  # no object within this of the ready gripper, horizontally [m]


class Rejected(Exception):
    """This draw cannot make the episode kind (e.g. no free spot); draw again."""


@dataclass
class Table:
    """The table: its box extents [m], the centre of its box in the world, its yaw [rad]."""

    size: np.ndarray
    center: np.ndarray  # (3,)
    yaw: float  # [rad]

    @property
    def top(self) -> float:
        return float(self.size[2])

    def _rotation(self) -> np.ndarray:
        c, s = math.cos(self.yaw), math.sin(self.yaw)
        return np.array([[c, -s], [s, c]])

    def to_world(self, uv) -> np.ndarray:
        """Table-frame points (..., 2) to world xy [m]."""
        return self.center[:2] + np.asarray(uv) @ self._rotation().T

    def inside(self, xy, margin: float):
        """Whether world points (..., 2) lie on the top face, `margin` inside its edges."""
        uv = (np.asarray(xy) - self.center[:2]) @ self._rotation()
        return (np.abs(uv[..., 0]) <= self.size[0] / 2 - margin) & (np.abs(uv[..., 1]) <= self.size[1] / 2 - margin)


@dataclass
class TableObject:
    name: str
    category: str
    color: str
    size: np.ndarray
    xy: np.ndarray
    yaw_deg: float
    room: float = 0.0  # free space it needs around it (fingers) [m]

    def __post_init__(self):
        self.radius = 0.5 * float(np.hypot(self.size[0], self.size[1]))  # the footprint's circle


def called_alike(a: str, b: str) -> bool:
    """Whether people call objects of categories `a` and `b` by the same word (a cup and a mug, a
    cube and a block: vocabulary.COMPATIBLE_CATEGORIES), or they are one category."""
    return a == b or b in COMPATIBLE_CATEGORIES.get(a, ()) or a in COMPATIBLE_CATEGORIES.get(b, ())


def within_reach(xy):
    """Whether table-top points (..., 2) are inside the arm's comfortable reach."""
    xy = np.asarray(xy)
    distance = np.linalg.norm(xy - SHOULDER_XY, axis=-1)
    return (REACH[0] <= distance) & (distance <= REACH[1]) & (np.abs(xy[..., 1]) <= REACH_MAX_Y)


def random_table(rng) -> Table:
    size = np.array([rng.uniform(0.6, 1.0), rng.uniform(0.9, 1.4), rng.uniform(0.66, 0.76)])
    yaw = math.radians(rng.uniform(-8.0, 8.0)) if rng.random() < 0.5 else 0.0
    near_edge = rng.uniform(0.44, 0.55)
    center = np.array([near_edge + size[0] / 2, rng.uniform(-0.08, 0.08), size[2] / 2])
    return Table(size=size, center=center, yaw=yaw)


def random_size(rng, category: str) -> np.ndarray:
    x_range, y_spec, z_range = _SIZES[category]
    x = rng.uniform(*x_range)
    if y_spec is None:  # a cube
        return np.array([x, x, x])
    y = x if y_spec == "round" else rng.uniform(*y_spec)
    return np.array([x, y, rng.uniform(*z_range)])


class Scene:
    """Objects placed one by one on the table, without overlaps."""

    def __init__(self, rng, table: Table, clutter: str, start: str):
        self.rng, self.table, self.clutter, self.start = rng, table, clutter, start
        self.objects: list[TableObject] = []
        self.reserved: list[TableObject] = []  # free space kept (place spots, the hand's path), not objects
        self.counts: dict[str, int] = {}

    def feasible(self, xy: np.ndarray, radius: float, room: float = 0.0) -> np.ndarray:
        """Which of the candidate centres `xy` (n, 2) [m] a footprint of `radius` fits at: inside
        the table's edges, clear of the ready hand and of every object and reserved space."""
        ok = self.table.inside(xy, EDGE_MARGIN + radius)
        if self.start != "tucked":
            ready_xy = start_gripper_position("ready")[:2]
            ok &= np.linalg.norm(xy - ready_xy, axis=1) >= READY_KEEP_OUT + radius
        others = self.objects + self.reserved
        if others:
            centers = np.array([o.xy for o in others])
            needed = radius + np.array([o.radius + max(GAP[self.clutter], room, o.room) for o in others])
            distances = np.linalg.norm(xy[:, None, :] - centers[None, :, :], axis=2)
            ok &= np.all(distances >= needed[None, :], axis=1)
        return ok

    def add(
        self,
        category: str,
        color: str,
        reachable: bool | None = None,
        room: float = 0.0,
        tries: int = 60,
    ) -> TableObject:
        """Places a new object at a random free spot (within reach, or out of it, if asked)."""
        size = random_size(self.rng, category)
        uv = self.rng.uniform(-0.5, 0.5, size=(tries, 2)) * self.table.size[:2]
        xy = self.table.to_world(uv)
        yaw = self.rng.uniform(-45.0, 45.0, size=tries)
        ok = self.feasible(xy, 0.5 * float(np.hypot(size[0], size[1])), room)
        if reachable is not None:
            ok &= within_reach(xy) == reachable
        if not ok.any():
            raise Rejected()
        i = int(np.argmax(ok))
        k = self.counts.get(f"{color}_{category}", 0) + 1
        obj = TableObject(f"{color}_{category}_{k}", category, color, size, xy[i], float(yaw[i]), room)
        self.counts[f"{color}_{category}"] = k
        self.objects.append(obj)
        return obj

    def pair_count(self, color: str, category: str) -> int:
        """How many objects have this colour and a category called alike (called_alike)."""
        return sum(o.color == color and called_alike(o.category, category) for o in self.objects)

    def unique_color_category(self, rng, categories, avoid_colors=()) -> tuple[str, str]:
        """A colour and category that no object has yet."""
        for _ in range(40):
            color, category = str(rng.choice(COLORS)), str(rng.choice(categories))
            if color not in avoid_colors and self.pair_count(color, category) == 0:
                return color, category
        raise Rejected()

    def scene_objects(self) -> list[SceneObject]:
        t = self.table
        objects = [
            SceneObject(
                name="table",
                category="table",
                color="white",
                size=rounded(t.size),
                pose=Pose(xyz=rounded(t.center), rpy_deg=[0.0, 0.0, round(math.degrees(t.yaw), 3)]),
            )
        ]
        for o in self.objects:
            z = t.top + o.size[2] / 2  # resting on the table top
            pose = Pose(xyz=rounded([o.xy[0], o.xy[1], z]), rpy_deg=[0.0, 0.0, round(o.yaw_deg, 3)])
            objects.append(scene_object(o, pose))
        return objects


def scene_object(item: TableObject, pose: Pose) -> SceneObject:
    """The scenario's object for `item` (its name, category, colour and rounded size) at `pose`."""
    return SceneObject(name=item.name, category=item.category, color=item.color, size=rounded(item.size), pose=pose)


def rounded(values, digits: int = 4) -> list[float]:
    return [round(float(v), digits) for v in values]


@functools.cache
def start_gripper_poses() -> dict:
    """X_WG, gripper_link's pose in the world, at the arm pose "tucked" and "ready" (forward
    kinematics of our Fetch model with the base at the origin and torso_lift = TORSO_LIFT)."""
    from pydrake.multibody.plant import MultibodyPlant  # noqa: PLC0415 -- only the generator's FK

    from dgg_drake import fetch  # noqa: PLC0415

    plant = MultibodyPlant(0.0)
    model = fetch.AddFetch(plant)
    plant.Finalize()
    context = plant.CreateDefaultContext()
    gripper = plant.GetBodyByName(fetch.GRIPPER_FRAME, model)
    out = {}
    for start, positions in (("tucked", TUCKED_ARM_POSITIONS), ("ready", READY_ARM_POSITIONS)):
        q_arm = np.array([positions[name] for name in ARM_JOINT_NAMES])
        plant.SetPositions(context, fetch.fetch_plant_positions(plant, model, q_arm, TORSO_LIFT))
        out[start] = plant.EvalBodyPoseInWorld(context, gripper)
    return out


def start_gripper_position(arm_pose: str) -> np.ndarray:
    """Where gripper_link starts for the arm pose "tucked" or "ready" [m]."""
    return start_gripper_poses()[arm_pose].translation().copy()


def free_spot(scene: Scene, xy, held: TableObject) -> bool:
    room = max(held.radius + 0.03, SPOT_ROOM)
    if not (scene.table.inside(xy, EDGE_MARGIN + held.radius + 0.02) and within_reach(xy)):
        return False
    return all(np.linalg.norm(np.asarray(xy) - o.xy) >= room + o.radius for o in scene.objects if o is not held)


def reserved(xy, radius: float) -> TableObject:
    return TableObject(
        "reserved",
        "reserved",
        "none",
        np.array([2 * radius, 0.0, 0.0]),
        np.asarray(xy, dtype=float),
        0.0,
    )
