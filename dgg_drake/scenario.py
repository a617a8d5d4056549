"""Scenario files: the scene, the robot, timed language events and what success means.

A scenario is one typed dataclass (`Scenario`) loaded from YAML with `LoadScenario(filename=...)` or
`LoadScenario(data=...)`. Every field has a default and a one-line comment where it is declared.
Every mistake in a file raises `ScenarioError` (a ValueError) whose message names the field path,
e.g. ``objects[2].size``, and what is accepted.

Adding a colour or a category is one edit, in dgg_drake/vocabulary.py (then retrain the grounding
model so that commands can name it).
"""

from __future__ import annotations

import dataclasses
import math
import re
import types
import typing
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import yaml

from dgg_drake.world import ARM_JOINT_NAMES, pose_from_xyz_rpy_deg

# The accepted colours ("grey" is read as "gray") and categories are the vocabulary's.
from dgg_drake.vocabulary import CATEGORIES, COLOR_ALIASES, COLORS  # noqa: E402,F401

TUCKED_ARM_POSITIONS = {
    "shoulder_pan_joint": 1.32,
    "shoulder_lift_joint": 1.40,
    "upperarm_roll_joint": -0.2,
    "elbow_flex_joint": 1.72,
    "forearm_roll_joint": 0.0,
    "wrist_flex_joint": 1.66,
    "wrist_roll_joint": 0.0,
}
"""Fetch's own tuck_arm configuration (shared/reference/fetch_kinematics.md), the default start."""

TORSO_LIFT_LIMITS = (0.0, 0.38615)  # torso_lift_joint limits [m] (fetch_kinematics.md)
ARM_POSITION_LIMITS = {  # revolute arm joints' limits [rad] (fetch_kinematics.md); the rest are continuous
    "shoulder_pan_joint": (-1.6056, 1.6056),
    "shoulder_lift_joint": (-1.221, 1.518),
    "elbow_flex_joint": (-2.251, 2.251),
    "wrist_flex_joint": (-2.16, 2.16),
}
# base_link's collision box in its own frame (min corner, max corner) [m] (fetch_kinematics.md).
BASE_BOX_MIN = np.array([-0.2869, -0.2641, 0.0])
BASE_BOX_MAX = np.array([0.2864, 0.2641, 0.3589])


class _Yaml12BoolLoader(yaml.SafeLoader):
    """PyYAML's SafeLoader, but only true/false are booleans (YAML 1.2), so `on: table` is a key."""


_Yaml12BoolLoader.yaml_implicit_resolvers = {
    first: [(tag, regexp) for tag, regexp in resolvers if tag != "tag:yaml.org,2002:bool"]
    for first, resolvers in yaml.SafeLoader.yaml_implicit_resolvers.items()
}
_Yaml12BoolLoader.add_implicit_resolver(
    "tag:yaml.org,2002:bool", re.compile(r"^(?:true|True|TRUE|false|False|FALSE)$"), list("tTfF")
)


class ScenarioError(ValueError):
    """A scenario file is missing, malformed or inconsistent; the message names the field path."""


@dataclass
class Pose:
    """A pose in the world frame."""

    xyz: list[float] = field(default_factory=lambda: [0.0, 0.0, 0.0])  # position [m]
    rpy_deg: list[float] = field(default_factory=lambda: [0.0, 0.0, 0.0])  # roll, pitch, yaw [deg]

    def to_rigid_transform(self):
        return pose_from_xyz_rpy_deg(self.xyz, self.rpy_deg)


@dataclass
class Robot:
    """The Fetch: where its base stands and how its arm starts."""

    base_pose: Pose = field(default_factory=Pose)  # base_link in the world (welded there)
    torso_lift: float = 0.2  # torso_lift_joint position, held fixed [m]
    initial_positions: dict[str, float] = field(
        default_factory=lambda: dict(TUCKED_ARM_POSITIONS)
    )  # arm joint name -> initial position [rad]; joints not named start at the tucked value
    holding: str | None = None  # name of an object that starts in the gripper (its pose is ignored)


@dataclass
class SceneObject:
    """A box-shaped object of the scene."""

    name: str = ""  # unique name, used by commands' groundings and by `expect`
    category: str = "block"  # one of CATEGORIES
    color: str = "white"  # one of COLORS
    size: list[float] = field(default_factory=lambda: [0.05, 0.05, 0.05])  # box extents x, y, z [m]
    pose: Pose = field(default_factory=Pose)  # pose of the box centre in the world


@dataclass
class LanguageEvent:
    """Something the person says at a given time."""

    time: float = 0.0  # simulated time at which it is said [s]
    text: str = ""  # what is said


@dataclass
class PickExpectation:
    """The object must be in the gripper at the end of the run."""

    object: str = ""  # name of the object


@dataclass
class PlaceExpectation:
    """The object must end released, resting on `on` and/or within `within_m` of `near`."""

    object: str = ""  # name of the placed object
    on: str | None = None  # the supporting object (its top face), or None
    near: list[float] | None = None  # a point [m] the object's centre must end near, or None
    within_m: float = 0.05  # tolerance for `near` [m]


@dataclass
class ReachExpectation:
    """The end effector must come within `within_m` of `point`."""

    point: list[float] = field(default_factory=lambda: [0.0, 0.0, 0.0])  # world point [m]
    within_m: float = 0.03  # tolerance [m]


@dataclass
class UprightExpectation:
    """The held object's (or gripper's) up axis stays within `tolerance_deg` of vertical."""

    tolerance_deg: float = 20.0  # [deg]


@dataclass
class SpeedLimitExpectation:
    """The end effector's speed stays below `max_mps` wherever it is within `within_m` of `near`."""

    max_mps: float = 0.1  # [m/s]
    near: str | None = None  # object name; None means everywhere
    within_m: float = 0.4  # radius of the zone [m]


@dataclass
class Expectation:
    """What a successful run must show (used for metrics); every check that is set must hold."""

    pick: PickExpectation | None = None  # an object ends in the gripper
    place: PlaceExpectation | None = None  # an object ends placed
    reach: ReachExpectation | None = None  # the end effector reaches a point
    avoid: list[str] = field(default_factory=list)  # objects the gripper and held object keep away from
    avoid_distance_m: float = 0.05  # how far away they must keep [m]
    upright: UprightExpectation | None = None  # keep the held object upright
    speed_limit: SpeedLimitExpectation | None = None  # slow down in a zone
    collision_free: bool = True  # no robot-object contact (other than grasp and placement)
    complete_before_end: bool = True  # the last task is done before `duration`


@dataclass
class Scenario:
    """A whole scenario."""

    name: str = "unnamed"  # short identifier, used in reports
    description: str = ""  # free text for people
    random_seed: int = 0  # seed for everything random in a run
    duration: float = 10.0  # simulated seconds
    robot: Robot = field(default_factory=Robot)  # the Fetch
    speaker: Pose = field(
        default_factory=lambda: Pose(xyz=[1.6, 0.0, 1.6], rpy_deg=[0.0, 0.0, 180.0])
    )  # the person giving commands; +x is where they face, +y their left
    objects: list[SceneObject] = field(default_factory=list)  # the scene (the table is one)
    language: list[LanguageEvent] = field(default_factory=list)  # timed commands, in time order
    expect: Expectation = field(default_factory=Expectation)  # success checks

    def object(self, name: str) -> SceneObject:
        for obj in self.objects:
            if obj.name == name:
                return obj
        raise KeyError(name)


def LoadScenario(*, filename: str | Path | None = None, data: str | None = None) -> Scenario:
    """Loads and validates a scenario from a YAML file or a YAML string.

    Args:
        filename: Path of a YAML file.
        data: YAML text (used when `filename` is None).

    Returns:
        The validated Scenario.

    Raises:
        ScenarioError: the file is missing or any field is wrong; the message names the field path.
    """
    if (filename is None) == (data is None):
        raise ScenarioError("LoadScenario needs exactly one of filename=... or data=...")
    source = "scenario"
    if filename is not None:
        path = Path(filename)
        if not path.is_file():
            raise ScenarioError(f"scenario file not found: {path}")
        source = str(path)
        data = path.read_text(encoding="utf-8")
    try:
        tree = yaml.load(data, Loader=_Yaml12BoolLoader)
    except yaml.YAMLError as e:
        raise ScenarioError(f"{source} is not valid YAML: " + " ".join(str(e).split())) from None
    if tree is None:
        tree = {}
    scenario = _build(Scenario, tree, "")
    _validate(scenario)
    return scenario


def ScenarioToYaml(scenario: Scenario) -> str:
    """The YAML text of a scenario (LoadScenario(data=ScenarioToYaml(s)) gives s back)."""
    return yaml.safe_dump(dataclasses.asdict(scenario), sort_keys=False, default_flow_style=None)


# --- typed construction with field paths -------------------------------------------------------


def _join(path: str, key: str) -> str:
    return f"{path}.{key}" if path else key


def _describe(value) -> str:
    return f"{type(value).__name__} {value!r}" if not isinstance(value, (dict, list)) else type(value).__name__


def _build(cls, value, path: str):
    """Builds a value of type `cls` from plain YAML data, raising ScenarioError at `path`."""
    origin = typing.get_origin(cls)
    if origin in (typing.Union, types.UnionType):
        args = [a for a in typing.get_args(cls) if a is not type(None)]
        if value is None:
            return None
        return _build(args[0], value, path)
    if dataclasses.is_dataclass(cls):
        if not isinstance(value, dict):
            raise ScenarioError(f"{path or 'the scenario'}: expected a mapping, got {_describe(value)}")
        hints = typing.get_type_hints(cls)
        names = [f.name for f in dataclasses.fields(cls)]
        unknown = [k for k in value if k not in names]
        if unknown:
            raise ScenarioError(
                f"unknown key {unknown[0]!r} in {path or 'the scenario'}; accepted keys: {', '.join(names)}"
            )
        kwargs = {k: _build(hints[k], v, _join(path, k)) for k, v in value.items()}
        return cls(**kwargs)
    if origin is list:
        (item,) = typing.get_args(cls)
        if not isinstance(value, list):
            raise ScenarioError(f"{path}: expected a list, got {_describe(value)}")
        return [_build(item, v, f"{path}[{i}]") for i, v in enumerate(value)]
    if origin is dict:
        key_type, item = typing.get_args(cls)
        if not isinstance(value, dict):
            raise ScenarioError(f"{path}: expected a mapping, got {_describe(value)}")
        return {_build(key_type, k, path): _build(item, v, _join(path, str(k))) for k, v in value.items()}
    if cls is float:
        if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
            raise ScenarioError(f"{path}: expected a finite number, got {_describe(value)}")
        return float(value)
    if cls is int:
        if isinstance(value, bool) or not isinstance(value, int):
            raise ScenarioError(f"{path}: expected an integer, got {_describe(value)}")
        return value
    if cls is bool:
        if not isinstance(value, bool):
            raise ScenarioError(f"{path}: expected true or false, got {_describe(value)}")
        return value
    if cls is str:
        if not isinstance(value, str):
            raise ScenarioError(f"{path}: expected a string, got {_describe(value)}")
        return value
    raise TypeError(f"scenario field type {cls} at {path} is not supported")  # a bug, not user input


# --- validation of meaning ---------------------------------------------------------------------


def _check_vector(values, path: str, length: int = 3):
    if len(values) != length:
        raise ScenarioError(f"{path}: expected {length} numbers, got {len(values)}")


def _validate(s: Scenario) -> None:
    if s.duration <= 0:
        raise ScenarioError(f"duration: must be > 0 seconds, got {s.duration}")
    if not s.name.strip():
        raise ScenarioError("name: must not be empty")
    _check_pose(s.robot.base_pose, "robot.base_pose")
    _check_pose(s.speaker, "speaker")
    low, high = TORSO_LIFT_LIMITS
    if not low <= s.robot.torso_lift <= high:
        raise ScenarioError(f"robot.torso_lift: must be in [{low}, {high}] m, got {s.robot.torso_lift}")
    for joint, value in s.robot.initial_positions.items():
        jpath = f"robot.initial_positions.{joint}"
        if joint not in ARM_JOINT_NAMES:
            raise ScenarioError(f"unknown joint {joint!r} in {jpath}; accepted: {', '.join(ARM_JOINT_NAMES)}")
        if joint in ARM_POSITION_LIMITS:
            low, high = ARM_POSITION_LIMITS[joint]
            if not low <= value <= high:
                raise ScenarioError(f"{jpath}: {value} rad is outside the joint limits [{low}, {high}]")
    s.robot.initial_positions = {**TUCKED_ARM_POSITIONS, **s.robot.initial_positions}

    seen = {}
    for i, obj in enumerate(s.objects):
        path = f"objects[{i}]"
        if not obj.name.strip():
            raise ScenarioError(f"{path}.name: must not be empty")
        if obj.name in seen:
            raise ScenarioError(f"{path}.name: {obj.name!r} is already the name of objects[{seen[obj.name]}]")
        seen[obj.name] = i
        obj.color = COLOR_ALIASES.get(obj.color, obj.color)
        if obj.color not in COLORS:
            raise ScenarioError(
                f"unknown object colour {obj.color!r} in {path}.color; expected one of: {', '.join(COLORS)}"
            )
        if obj.category not in CATEGORIES:
            raise ScenarioError(
                f"unknown object category {obj.category!r} in {path}.category; "
                f"expected one of: {', '.join(CATEGORIES)}"
            )
        _check_vector(obj.size, f"{path}.size")
        if min(obj.size) <= 0:
            raise ScenarioError(f"{path}.size: every extent must be > 0 m, got {obj.size}")
        _check_pose(obj.pose, f"{path}.pose")
        if obj.name != s.robot.holding and _overlaps_base(obj, s.robot.base_pose):
            raise ScenarioError(
                f"{path} ({obj.name!r}) overlaps the robot's base; move objects[{i}].pose away from "
                f"robot.base_pose"
            )
    if s.robot.holding is not None and s.robot.holding not in seen:
        raise ScenarioError(
            f"robot.holding: {s.robot.holding!r} names no object; objects are: {', '.join(seen) or '(none)'}"
        )

    previous = -math.inf
    for i, event in enumerate(s.language):
        if event.time < 0:
            raise ScenarioError(f"language[{i}].time: must be >= 0, got {event.time}")
        if event.time < previous:
            raise ScenarioError(
                f"language[{i}].time: events must be in time order; {event.time} s comes after "
                f"{previous} s"
            )
        if event.time > s.duration:
            raise ScenarioError(f"language[{i}].time: {event.time} s is after the scenario's end ({s.duration} s)")
        previous = event.time

    e = s.expect

    def check_name(name, path):
        if name is not None and name not in seen:
            raise ScenarioError(f"{path}: {name!r} names no object; objects are: {', '.join(seen) or '(none)'}")

    if e.pick is not None:
        check_name(e.pick.object, "expect.pick.object")
    if e.place is not None:
        check_name(e.place.object, "expect.place.object")
        check_name(e.place.on, "expect.place.on")
        if e.place.near is not None:
            _check_vector(e.place.near, "expect.place.near")
        if e.place.on is None and e.place.near is None:
            raise ScenarioError("expect.place: give `on` (an object) or `near` (a point), or both")
    if e.reach is not None:
        _check_vector(e.reach.point, "expect.reach.point")
    for i, name in enumerate(e.avoid):
        check_name(name, f"expect.avoid[{i}]")
    if e.speed_limit is not None:
        check_name(e.speed_limit.near, "expect.speed_limit.near")
        if e.speed_limit.max_mps <= 0:
            raise ScenarioError(f"expect.speed_limit.max_mps: must be > 0, got {e.speed_limit.max_mps}")
    for path, value in (
        ("expect.avoid_distance_m", e.avoid_distance_m),
        ("expect.place.within_m", e.place.within_m if e.place else 0.0),
        ("expect.reach.within_m", e.reach.within_m if e.reach else 0.0),
    ):
        if value < 0:
            raise ScenarioError(f"{path}: must be >= 0, got {value}")


def _check_pose(pose: Pose, path: str) -> None:
    _check_vector(pose.xyz, f"{path}.xyz")
    _check_vector(pose.rpy_deg, f"{path}.rpy_deg")


def _overlaps_base(obj: SceneObject, base_pose: Pose) -> bool:
    """Whether the object's box overlaps base_link's box (separating-axis test of two oriented boxes)."""
    X_WB = base_pose.to_rigid_transform()
    X_WO = obj.pose.to_rigid_transform()
    base_center_B = 0.5 * (BASE_BOX_MIN + BASE_BOX_MAX)
    centers = (X_WB.multiply(base_center_B), X_WO.translation())
    half_sizes = (0.5 * (BASE_BOX_MAX - BASE_BOX_MIN), 0.5 * np.asarray(obj.size))
    axes = (X_WB.rotation().matrix(), X_WO.rotation().matrix())
    return boxes_overlap(centers, half_sizes, axes)


def boxes_overlap(centers, half_sizes, axes, tolerance: float = 1e-9) -> bool:
    """Separating-axis test for two oriented boxes.

    Args:
        centers: Two (3,) box centres in a common frame.
        half_sizes: Two (3,) half extents.
        axes: Two (3, 3) rotation matrices whose columns are each box's axes.
        tolerance: Boxes that only touch (overlap less than this) do not count [m].
    """
    delta = centers[1] - centers[0]
    candidates = [axes[0][:, i] for i in range(3)] + [axes[1][:, i] for i in range(3)]
    for i in range(3):
        for j in range(3):
            cross = np.cross(axes[0][:, i], axes[1][:, j])
            if np.linalg.norm(cross) > 1e-9:
                candidates.append(cross / np.linalg.norm(cross))
    for axis in candidates:
        radius = sum(
            np.sum(half_sizes[k] * np.abs(axes[k].T @ axis)) for k in range(2)
        )
        if abs(delta @ axis) >= radius - tolerance:
            return False
    return True
