"""The seeded generator of benchmark episodes: a random table top, a robot start and a timed
sequence of commands, each with its ground truth, and the `expect` checks that define success.

`generate_episode(seed, index)` is a pure function of its arguments: episode `index` of run `seed`
is the same whatever else is generated, in whatever order, on whatever machine. Every episode is a
valid scenario (`LoadScenario(data=episode.scenario_yaml)` accepts it), so writing its YAML out and
running `dgg-drake simulate` on it reproduces the episode.

The commands are written here, in the words a person would use, and not by the grounding corpus's
generator (the benchmark measures the language side; it must not re-use its training forms). Where
the ground truth must be exact the wording is simple and unambiguous: an object is named by its
colour and category when that pair is unique, or as the leftmost/rightmost of a pair from the
robot's side when the pair is not.

Frames: W world (the robot's base_link sits at its origin, facing +x; +y is the robot's left).
"""

from __future__ import annotations

import dataclasses
import functools
import math
import re
from dataclasses import dataclass, field

import numpy as np
import yaml

from dgg_drake.scenario import (
    COLORS,
    TUCKED_ARM_POSITIONS,
    Expectation,
    LanguageEvent,
    PickExpectation,
    PlaceExpectation,
    Pose,
    ReachExpectation,
    Robot,
    Scenario,
    SceneObject,
    SpeedLimitExpectation,
    UprightExpectation,
)
from dgg_drake.world import ARM_JOINT_NAMES

READY_ARM_POSITIONS = {
    "shoulder_pan_joint": -0.346, "shoulder_lift_joint": -1.208, "upperarm_roll_joint": -0.028,
    "elbow_flex_joint": 1.574, "forearm_roll_joint": 0.009, "wrist_flex_joint": 1.184,
    "wrist_roll_joint": 0.0,
}  # fmt: skip
"""The scenarios' ready pose: the gripper points down over the front of the table."""
TORSO_LIFT = 0.2  # every episode's torso_lift [m] (the table's height varies instead)
SPEAKER = Pose(xyz=[1.6, 0.0, 1.6], rpy_deg=[0.0, 0.0, 180.0])  # the person, facing the robot

KINDS = (
    "pick", "pick_negation", "pick_correction", "pick_and_place", "place", "place_distance",
    "place_negation", "place_correction", "stop", "move", "speed", "orientation",
)  # fmt: skip
"""Episode kinds, drawn with equal probability."""

# Sizes [m]: (x, y, z) ranges; "round" objects have equal x and y.
_SIZES = {
    "block": ((0.04, 0.06), None, None),
    "cube": ((0.05, 0.07), None, None),
    "cup": ((0.065, 0.08), "round", (0.08, 0.10)),
    "mug": ((0.075, 0.085), "round", (0.09, 0.10)),
    "can": ((0.062, 0.068), "round", (0.11, 0.125)),
    "bottle": ((0.065, 0.075), "round", (0.16, 0.20)),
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
# REACH (mapping.REACH_MIN/MAX bracket it at 0.35-0.82 m; the benchmark keeps well inside).
SHOULDER_XY = np.array([0.14965, 0.0])  # shoulder_lift_joint over base_link at any torso lift [m]
REACH = (0.42, 0.70)
REACH_MAX_Y = 0.42  # and |y| below this [m]
EDGE_MARGIN = 0.04  # objects keep this far inside the table's edges [m]
GAP = {"cluttered": 0.015, "sparse": 0.06}  # space between neighbouring footprints [m]
FINGER_ROOM = 0.05  # an object to be grasped has this much free space around it [m]
SPOT_ROOM = 0.10  # a place spot is this far from every other object [m]
READY_KEEP_OUT = 0.14  # no object within this of the ready gripper, horizontally [m]
MOVE_CM = (10, 15, 20)


@dataclass(frozen=True)
class CommandTruth:
    """One command of an episode and what it means.

    Attributes:
        time: When it is said [s].
        text: What is said.
        kind: What it is: pick, place, place_distance, negate_pick, negate_place, stop,
            correct_pick, correct_place, move, speed, orientation, pick_and_place.
        command: The intended clause's command (grounding's lexicon: pick_up, place, move, stop).
        negated: Whether that clause is negated.
        objects: Acceptable objects of the clause ("one of the red objects": any red one); () when
            the clause names none or the object is not checked.
        reference: The landmark or support (None: not checked).
        relation: on, left_of, right_of, ... (None: not checked).
        direction: For moves (None: not checked).
        distance_m: A said distance [m] (None: none said, must be none).
        speed: "slow" or None (must match). orientation: "upright" or None (must match).
    """

    time: float
    text: str
    kind: str
    command: str
    negated: bool = False
    objects: tuple[str, ...] = ()
    reference: str | None = None
    relation: str | None = None
    direction: str | None = None
    distance_m: float | None = None
    speed: str | None = None
    orientation: str | None = None


@dataclass(frozen=True)
class Episode:
    """One benchmark episode: its identity, its features, its commands and its scenario."""

    seed: int  # the run's seed
    index: int  # the episode's number in the run
    kind: str  # one of KINDS
    clutter: str  # "cluttered" or "sparse"
    start: str  # "tucked", "ready" or "holding"
    arm_pose: str  # "tucked" or "ready" (also when holding)
    n_objects: int  # objects on the table (the table not counted)
    all_reachable: bool  # whether every object lies inside the arm's comfortable reach
    table_size: tuple[float, float, float]  # [m]
    table_yaw_deg: float
    commands: tuple[CommandTruth, ...]
    scenario: Scenario = field(repr=False, compare=False)  # the episode as a scenario (do not mutate)

    @property
    def name(self) -> str:
        return episode_name(self.seed, self.index)

    @property
    def scenario_yaml(self) -> str:
        """The scenario file's text: `dgg-drake simulate` on it runs this episode."""
        header = (f"# dgg-drake benchmark episode {self.index} of seed {self.seed} ({self.kind}); the "
                  f"commands' ground truth is in the run's episodes.parquet\n")
        return header + yaml.dump(dataclasses.asdict(self.scenario), Dumper=_Dumper, sort_keys=False,
                                  default_flow_style=None, width=120)


_Dumper = getattr(yaml, "CSafeDumper", yaml.SafeDumper)  # libyaml's emitter when there is one (~20x)


def check_kinds(kinds) -> tuple[str, ...]:
    """`kinds` as a tuple in KINDS order (all of KINDS for None); a ValueError names an unknown one."""
    if kinds is None:
        return KINDS
    unknown = [k for k in kinds if k not in KINDS]
    if unknown or not kinds:
        raise ValueError(f"unknown episode kind {unknown[0] if unknown else '(none)'!r}; "
                         f"expected some of: {', '.join(KINDS)}")
    return tuple(k for k in KINDS if k in kinds)


def episode_name(seed: int, index: int) -> str:
    return f"bench_s{seed}_e{index:06d}"


def episode_rng(seed: int, index: int) -> np.random.Generator:
    """The generator of episode `index` of run `seed` (independent of every other episode)."""
    return np.random.default_rng(np.random.SeedSequence([int(seed), int(index)]))


class _Rejected(Exception):
    """This draw cannot make the episode kind (e.g. no free spot); draw again."""


def generate_episode(seed: int, index: int, max_duration: float | None = None,
                     kinds: tuple[str, ...] | None = None) -> Episode:
    """Episode `index` of the run with seed `seed`.

    Args:
        seed: The run's seed (>= 0).
        index: The episode's number (>= 0).
        max_duration: If given, the scenario lasts at most this long [s] and commands said later
            are dropped (quick checks; the episode then is not the benchmark's).
        kinds: Draw the episode's kind from these (a subset of KINDS) instead of all of them.
    """
    if seed < 0 or index < 0:
        raise ValueError(f"seed and index must be >= 0, got seed={seed}, index={index}")
    kinds = check_kinds(kinds)
    rng = episode_rng(seed, index)
    kind = str(rng.choice(kinds))
    for _ in range(200):
        try:
            return _draw(rng, kind, seed, index, max_duration)
        except _Rejected:
            continue
    raise RuntimeError(f"episode {index} of seed {seed}: no valid draw in 200 tries")  # a bug


# --- the scene ---------------------------------------------------------------------------------


@dataclass
class _Table:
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
class _Object:
    name: str
    category: str
    color: str
    size: np.ndarray
    xy: np.ndarray
    yaw_deg: float
    room: float = 0.0  # free space it needs around it (fingers) [m]

    def __post_init__(self):
        self.radius = 0.5 * float(np.hypot(self.size[0], self.size[1]))  # the footprint's circle

def _reachable(xy):
    """Whether table-top points (..., 2) are inside the arm's comfortable reach."""
    xy = np.asarray(xy)
    distance = np.linalg.norm(xy - SHOULDER_XY, axis=-1)
    return (REACH[0] <= distance) & (distance <= REACH[1]) & (np.abs(xy[..., 1]) <= REACH_MAX_Y)


def _random_table(rng) -> _Table:
    size = np.array([rng.uniform(0.6, 1.0), rng.uniform(0.9, 1.4), rng.uniform(0.66, 0.76)])
    yaw = math.radians(rng.uniform(-8.0, 8.0)) if rng.random() < 0.5 else 0.0
    near_edge = rng.uniform(0.44, 0.55)
    center = np.array([near_edge + size[0] / 2, rng.uniform(-0.08, 0.08), size[2] / 2])
    return _Table(size=size, center=center, yaw=yaw)


def _random_size(rng, category: str) -> np.ndarray:
    x_range, y_spec, z_range = _SIZES[category]
    x = rng.uniform(*x_range)
    if y_spec is None:  # a cube
        return np.array([x, x, x])
    y = x if y_spec == "round" else rng.uniform(*y_spec)
    return np.array([x, y, rng.uniform(*z_range)])


class _Scene:
    """Objects placed one by one on the table, without overlaps."""

    def __init__(self, rng, table: _Table, clutter: str, start: str):
        self.rng, self.table, self.clutter, self.start = rng, table, clutter, start
        self.objects: list[_Object] = []
        self.reserved: list[_Object] = []  # free space kept (place spots, the hand's path), not objects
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

    def add(self, category: str, color: str, reachable: bool | None = None, room: float = 0.0,
            tries: int = 60) -> _Object:
        """Places a new object at a random free spot (within reach, or out of it, if asked)."""
        size = _random_size(self.rng, category)
        uv = self.rng.uniform(-0.5, 0.5, size=(tries, 2)) * self.table.size[:2]
        xy = self.table.to_world(uv)
        yaw = self.rng.uniform(-45.0, 45.0, size=tries)
        ok = self.feasible(xy, 0.5 * float(np.hypot(size[0], size[1])), room)
        if reachable is not None:
            ok &= _reachable(xy) == reachable
        if not ok.any():
            raise _Rejected()
        i = int(np.argmax(ok))
        k = self.counts.get(f"{color}_{category}", 0) + 1
        obj = _Object(f"{color}_{category}_{k}", category, color, size, xy[i], float(yaw[i]), room)
        self.counts[f"{color}_{category}"] = k
        self.objects.append(obj)
        return obj

    def pair_count(self, color: str, category: str) -> int:
        return sum(o.color == color and o.category == category for o in self.objects)

    def unique_color_category(self, rng, categories, avoid_colors=()) -> tuple[str, str]:
        """A colour and category that no object has yet."""
        for _ in range(40):
            color, category = str(rng.choice(COLORS)), str(rng.choice(categories))
            if color not in avoid_colors and self.pair_count(color, category) == 0:
                return color, category
        raise _Rejected()

    def scene_objects(self) -> list[SceneObject]:
        t = self.table
        objects = [SceneObject(
            name="table", category="table", color="white", size=_rounded(t.size),
            pose=Pose(xyz=_rounded(t.center), rpy_deg=[0.0, 0.0, round(math.degrees(t.yaw), 3)]),
        )]
        for o in self.objects:
            z = t.top + o.size[2] / 2  # resting on the table top
            objects.append(SceneObject(
                name=o.name, category=o.category, color=o.color, size=_rounded(o.size),
                pose=Pose(xyz=_rounded([o.xy[0], o.xy[1], z]), rpy_deg=[0.0, 0.0, round(o.yaw_deg, 3)]),
            ))
        return objects


def _rounded(values, digits: int = 4) -> list[float]:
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


# --- commands ----------------------------------------------------------------------------------


def _pick_verb(rng) -> str:
    return str(rng.choice(["pick up", "grab", "pick up", "take"]))


def _phrase(scene: _Scene, obj: _Object) -> str | None:
    """How a person names `obj` unambiguously: "the red cup", or "the leftmost red cup" (the
    robot's left) when another red cup is at least 5 cm to one side; None if neither works."""
    same = [o for o in scene.objects if o.color == obj.color and o.category == obj.category]
    noun = "table" if obj.category == "table" else f"{obj.color} {obj.category}"
    if len(same) == 1:
        return f"the {noun}"
    ys = sorted(o.xy[1] for o in same)
    if len(same) == 2 and abs(ys[1] - ys[0]) >= 0.05:
        return f"the {'leftmost' if obj.xy[1] == ys[1] else 'rightmost'} {noun}"
    return None


def _support_phrase(scene: _Scene, support: _Object | None) -> str:
    if support is None:
        return "the table"
    if sum(o.category == support.category for o in scene.objects) == 1:
        return f"the {support.category}"
    return f"the {support.color} {support.category}"


def _place_words(rng, held: _Object, support_phrase: str) -> str:
    return str(rng.choice([
        f"put the {held.category} on {support_phrase}",
        f"put it on {support_phrase}",
        f"place the {held.category} on {support_phrase}",
        f"put the {held.color} {held.category} on {support_phrase}",
    ]))


def _free_spot(scene: _Scene, xy, held: _Object) -> bool:
    room = max(held.radius + 0.03, SPOT_ROOM)
    if not (scene.table.inside(xy, EDGE_MARGIN + held.radius + 0.02) and _reachable(xy)):
        return False
    return all(np.linalg.norm(np.asarray(xy) - o.xy) >= room + o.radius for o in scene.objects if o is not held)


def _draw(rng, kind: str, seed: int, index: int, max_duration: float | None) -> Episode:
    clutter = "cluttered" if rng.random() < 0.5 else "sparse"
    holds = kind in ("place", "place_distance", "place_negation", "place_correction", "stop", "speed", "orientation")
    arm_pose = "ready" if kind == "move" else str(rng.choice(["tucked", "ready"]))
    start = "holding" if holds else arm_pose
    table = _random_table(rng)
    scene = _Scene(rng, table, clutter, arm_pose)
    held = None
    if holds:
        category = str(rng.choice(UPRIGHT_CATEGORIES if kind == "orientation" else GRASPABLE))
        # The held object is off the table (its pose is ignored); it takes part in the naming.
        held = _Object(f"held_{category}", category, str(rng.choice(COLORS)), _random_size(rng, category),
                       np.array([0.0, 0.0]), 0.0)
    commands, expect, duration = _commands(rng, kind, scene, held, arm_pose)
    # Distractors until the scene has its number of objects.
    n_target = int(rng.integers(10, 21)) if clutter == "cluttered" else int(rng.integers(3, 10))
    named = list(scene.objects) + ([held] if held is not None else [])
    for _ in range(4 * max(0, n_target - len(named))):
        if len(scene.objects) + (held is not None) >= n_target:
            break
        category = str(rng.choice(GRASPABLE + ("bowl",) + SUPPORTS))
        color = str(rng.choice(COLORS))
        if _breaks_naming(color, category, named, commands):
            continue
        try:
            scene.add(category, color, tries=15)
        except _Rejected:
            continue
    objects = scene.scene_objects()
    if held is not None:
        objects.append(SceneObject(name=held.name, category=held.category, color=held.color,
                                   size=_rounded(held.size), pose=Pose(xyz=[0.0, 0.0, 0.0])))
    if max_duration is not None and max_duration < duration:
        duration = float(max_duration)
        commands = tuple(c for c in commands if c.time <= duration)
    positions = TUCKED_ARM_POSITIONS if arm_pose == "tucked" else READY_ARM_POSITIONS
    scenario = Scenario(
        name=episode_name(seed, index),
        description=f"benchmark episode {index} of seed {seed}: {kind}, {clutter}, start {start}",
        random_seed=int(seed) * 1_000_003 + int(index),
        duration=float(duration),
        robot=Robot(base_pose=Pose(), torso_lift=TORSO_LIFT, initial_positions=dict(positions),
                    holding=held.name if held is not None else None),
        speaker=dataclasses.replace(SPEAKER),
        objects=objects,
        language=[LanguageEvent(time=c.time, text=c.text) for c in commands],
        expect=expect,
    )
    all_reachable = bool(all(_reachable(o.xy) for o in scene.objects))
    return Episode(
        seed=int(seed), index=int(index), kind=kind, clutter=clutter, start=start, arm_pose=arm_pose,
        n_objects=len(objects) - 1, all_reachable=all_reachable, table_size=tuple(_rounded(table.size)),
        table_yaw_deg=round(math.degrees(table.yaw), 3), commands=tuple(commands), scenario=scenario,
    )


def _breaks_naming(color: str, category: str, named, commands) -> bool:
    """Whether a distractor of this colour and category would make a command's phrase ambiguous:
    it looks like a named object, it has the colour of "one of the red objects", or its category
    is named alone ("the plate", "the cup")."""
    if any(o.color == color and o.category == category for o in named):
        return True
    for c in commands:
        if f"one of the {color} " in c.text or re.search(rf"\bthe {category}\b", c.text):
            return True
    return False


def _reserved(xy, radius: float) -> _Object:
    return _Object("reserved", "reserved", "none", np.array([2 * radius, 0.0, 0.0]), np.asarray(xy, dtype=float), 0.0)


def _commands(rng, kind: str, scene: _Scene, held: _Object | None, arm_pose: str):
    """The timed commands (with truth), the expectation and the duration of an episode kind."""
    expect = Expectation(collision_free=True)

    def target(categories=GRASPABLE, room=FINGER_ROOM, avoid_colors=()):
        color, category = scene.unique_color_category(rng, categories, avoid_colors)
        obj = scene.add(category, color, reachable=True, room=room)
        if rng.random() < 0.3 and category in GRASPABLE:  # a same-looking twin: "leftmost"/"rightmost"
            try:
                scene.add(category, color, reachable=True, room=room)
            except _Rejected:
                pass
        phrase = _phrase(scene, obj)
        if phrase is None:
            raise _Rejected()
        return obj, phrase

    def support(avoid=()):
        if rng.random() < 0.35:
            return None, "table"
        color, category = scene.unique_color_category(rng, SUPPORTS)
        if any(o.category == category for o in avoid):
            raise _Rejected()
        obj = scene.add(category, color, reachable=True, room=0.05)
        return obj, obj.name

    def place_truth(time, text, kind_, ref, **kw):
        return CommandTruth(time, text, kind_, "place", objects=(held.name,), reference=ref, **kw)

    t2 = round(float(rng.uniform(1.5, 2.5)), 2)
    if kind == "pick":
        obj, phrase = target()
        text = f"{_pick_verb(rng)} {phrase}"
        expect.pick = PickExpectation(object=obj.name)
        return (CommandTruth(0.0, text, "pick", "pick_up", objects=(obj.name,)),), expect, 12.0
    if kind == "pick_negation":
        color = str(rng.choice(COLORS))
        a = scene.add(str(rng.choice(GRASPABLE)), color, reachable=True, room=FINGER_ROOM)
        b = scene.add(str(rng.choice(GRASPABLE)), color, reachable=True, room=FINGER_ROOM)
        p_G = start_gripper_position(arm_pose)
        da, db = (float(np.linalg.norm(np.r_[o.xy, scene.table.top + o.size[2] / 2] - p_G)) for o in (a, b))
        if abs(da - db) < 0.08:
            raise _Rejected()  # "one of" means the member nearest the gripper: keep that clear
        first, other = (a, b) if da < db else (b, a)
        word = "objects" if a.category != b.category else f"{a.category}s"
        commands = (
            CommandTruth(0.0, f"pick up one of the {color} {word}", "pick", "pick_up", objects=(first.name,)),
            CommandTruth(t2, str(rng.choice(["don't pick up that one", "don't pick that one up"])),
                         "negate_pick", "pick_up", negated=True, objects=(first.name,)),
        )
        expect.pick = PickExpectation(object=other.name)
        return commands, expect, 14.0
    if kind == "pick_correction":
        a, phrase_a = target()
        b, phrase_b = target()
        if _phrase(scene, a) != phrase_a:
            raise _Rejected()
        commands = (
            CommandTruth(0.0, f"{_pick_verb(rng)} {phrase_a}", "pick", "pick_up", objects=(a.name,)),
            CommandTruth(t2, f"{rng.choice(['no,', 'actually,', 'no, sorry,'])} {_pick_verb(rng)} {phrase_b}",
                         "correct_pick", "pick_up", objects=(b.name,)),
        )
        expect.pick = PickExpectation(object=b.name)
        return commands, expect, 14.0
    if kind == "pick_and_place":
        obj, phrase = target()
        s, s_name = support()
        text = f"pick up {phrase} and put it on {_support_phrase(scene, s)}"
        expect.place = PlaceExpectation(object=obj.name, on=s_name)
        return (CommandTruth(0.0, text, "pick_and_place", "pick_up", objects=(obj.name,)),), expect, 20.0
    # The remaining kinds start holding `held` (except moves).
    if kind == "move":
        return _move_commands(rng, scene, expect)
    if kind in ("place", "speed", "orientation"):
        s, s_name = support()
        words = _place_words(rng, held, _support_phrase(scene, s))
        truth = {}
        if kind == "speed":
            words = str(rng.choice([f"{words} slowly", f"slowly {words}"]))
            expect.speed_limit = SpeedLimitExpectation(max_mps=0.12)
            truth = {"speed": "slow"}
        if kind == "orientation":
            words = f"{words} and keep it upright"
            expect.upright = UprightExpectation(tolerance_deg=15.0)
            truth = {"orientation": "upright"}
        expect.place = PlaceExpectation(object=held.name, on=s_name)
        duration = {"place": 12.0, "speed": 20.0, "orientation": 14.0}[kind]
        return (place_truth(0.0, words, kind, s_name, relation="on", **truth),), expect, duration
    if kind == "place_distance":
        return _place_distance(rng, scene, held, expect)
    if kind == "place_negation":
        commands = (
            place_truth(0.0, _place_words(rng, held, "the table"), "place", "table", relation="on"),
            place_truth(t2, "don't put it there", "negate_place", None, negated=True, relation="there"),
        )
        expect.place = PlaceExpectation(object=held.name, on="table")
        return commands, expect, 14.0
    if kind == "place_correction":
        a, a_name = support()
        b, b_name = support(avoid=[a] if a is not None else ())
        if a_name == b_name:
            raise _Rejected()
        commands = (
            place_truth(0.0, _place_words(rng, held, _support_phrase(scene, a)), "place", a_name, relation="on"),
            place_truth(t2, f"{rng.choice(['no,', 'actually,'])} put it on {_support_phrase(scene, b)}",
                        "correct_place", b_name, relation="on"),
        )
        expect.place = PlaceExpectation(object=held.name, on=b_name)
        return commands, expect, 14.0
    if kind == "stop":
        t_stop = round(float(rng.uniform(2.0, 3.0)), 2)
        verb = str(rng.choice(["put", "move"]))
        commands = [
            place_truth(0.0, f"{verb} the {held.category} on the table", "place", "table", relation="on"),
            CommandTruth(t_stop, str(rng.choice(["stop", "stop!", "wait, stop"])), "stop", "stop"),
            place_truth(t_stop + 1.0, "don't put it there", "negate_place", None, negated=True, relation="there"),
        ]
        expect.place = PlaceExpectation(object=held.name, on="table")
        if rng.random() < 0.5:
            s, s_name = support()
            if s is not None:
                commands.append(place_truth(t_stop + 2.5, f"put it on {_support_phrase(scene, s)}", "place",
                                            s_name, relation="on"))
                expect.place = PlaceExpectation(object=held.name, on=s_name)
        return tuple(commands), expect, 20.0
    raise AssertionError(kind)


_DIRECTIONS = {"left": (0.0, 1.0, 0.0), "right": (0.0, -1.0, 0.0), "up": (0.0, 0.0, 1.0),
               "forward": (1.0, 0.0, 0.0), "back": (-1.0, 0.0, 0.0)}


def _move_commands(rng, scene: _Scene, expect: Expectation):
    """One or two moves of the empty hand from the ready pose; the end point must be reached."""
    p = start_gripper_position("ready")
    commands = []
    for k in range(int(rng.integers(1, 3))):
        direction = str(rng.choice(list(_DIRECTIONS)))
        if commands and direction == commands[-1].direction:
            continue
        if rng.random() < 0.5:
            cm = int(rng.choice(MOVE_CM))
            text, distance = f"move {direction} {cm} cm", cm / 100.0
        else:
            text, distance = f"move {direction}", None
        said = 0.10 if distance is None else distance  # mapping.DEFAULT_MOVE_DISTANCE
        p = p + said * np.array(_DIRECTIONS[direction])
        scene.reserved.append(_reserved(p[:2], READY_KEEP_OUT))
        commands.append(CommandTruth(4.0 * k, text, "move", "move", direction=direction, distance_m=distance))
    expect.reach = ReachExpectation(point=_rounded(p), within_m=0.03)
    # Something to see on the table, nothing under the hand's path.
    for _ in range(2):
        color, category = scene.unique_color_category(rng, GRASPABLE)
        scene.add(category, color)
    return tuple(commands), expect, 4.0 * len(commands) + 4.0


def _place_distance(rng, scene: _Scene, held: _Object, expect: Expectation):
    """"put it 20 cm to the left of the green block": the spot is the landmark's centre moved
    that far along the robot's left (+y) or right (-y)."""
    landmark, phrase = None, None
    color, category = scene.unique_color_category(rng, GRASPABLE + ("bowl",))
    landmark = scene.add(category, color, reachable=True, room=0.0)
    phrase = _phrase(scene, landmark)
    side = str(rng.choice(["left", "right"]))
    if rng.random() < 0.7:
        cm = int(rng.choice([10, 15, 20, 25]))
        amount, distance = f"{cm} cm", cm / 100.0
    else:
        inches = int(rng.choice([4, 6, 8]))
        amount, distance = f"{inches} inches", inches * 0.0254
    spot = landmark.xy + np.array([0.0, distance if side == "left" else -distance])
    if not _free_spot(scene, spot, held):
        raise _Rejected()
    scene.reserved.append(_reserved(spot, SPOT_ROOM))
    text = f"put it {amount} to the {side} of {phrase}"
    expect.place = PlaceExpectation(object=held.name, on="table", near=_rounded([*spot, scene.table.top]),
                                    within_m=0.04)
    truth = CommandTruth(0.0, text, "place_distance", "place", objects=(held.name,), reference=landmark.name,
                         relation=f"{side}_of", distance_m=round(distance, 4))
    return (truth,), expect, 12.0
