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
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import yaml

# Reading the file and the typed construction are scenario_files'; their names stay importable here.
from dgg_drake.scenario_files import (  # noqa: F401
    MAX_FILE_BYTES,
    MAX_NESTING,
    MAX_VALUES,
    QUOTE_LIMIT,
    ScenarioError,
    build_typed,
    layered,
    named_scenario,
    quote,
    read_yaml_tree,
    shorten,
)

# The accepted colours ("grey" is read as "gray") and categories are the vocabulary's.
from dgg_drake.vocabulary import BODY_SHAPES, CATEGORIES, COLOR_ALIASES, COLORS, default_body_shape  # noqa: E402,F401
from dgg_drake.world import ARM_JOINT_NAMES, WorldObject, pose_from_xyz_rpy_deg
from dgg_drake.world import TUCKED_ARM_POSITIONS as TUCKED_ARM

TUCKED_ARM_POSITIONS = dict(zip(ARM_JOINT_NAMES, map(float, TUCKED_ARM)))
"""world.TUCKED_ARM_POSITIONS by joint name [rad]: Fetch's tuck_arm configuration, the default start."""

TORSO_LIFT_LIMITS = (0.0, 0.38615)  # torso_lift_joint limits [m] (models/fetch/KINEMATICS.md, Joints)
ARM_POSITION_LIMITS = {  # revolute arm joints' limits [rad] (KINEMATICS.md); the rest are continuous
    "shoulder_pan_joint": (-1.6056, 1.6056),
    "shoulder_lift_joint": (-1.221, 1.518),
    "elbow_flex_joint": (-2.251, 2.251),
    "wrist_flex_joint": (-2.16, 2.16),
}
# base_link's collision box in its own frame (min corner, max corner) [m] (models/fetch/KINEMATICS.md, Links).
BASE_BOX_MIN = np.array([-0.2869, -0.2641, 0.0])
BASE_BOX_MAX = np.array([0.2864, 0.2641, 0.3589])


MAX_DURATION = 3600.0
"""The longest simulation a scenario (or `--duration`) may ask for [s]."""


def check_duration(value: float, path: str = "duration") -> float:
    """`value` if it is a finite number of seconds in (0, MAX_DURATION]; ScenarioError otherwise."""
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
        raise ScenarioError(f"{path}: expected a finite number of seconds, got {quote(value)}")
    if not 0 < value <= MAX_DURATION:
        raise ScenarioError(f"{path}: must be in (0, {MAX_DURATION:g}] seconds, got {value:g}")
    return float(value)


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
    """An object of the scene, within its box."""

    name: str = ""  # unique name, used by commands' groundings and by `expect`
    category: str = "block"  # one of CATEGORIES
    color: str = "white"  # one of COLORS
    size: list[float] = field(default_factory=lambda: [0.05, 0.05, 0.05])  # box extents x, y, z [m]
    pose: Pose = field(default_factory=Pose)  # pose of the box centre in the world
    fixed: bool | None = None  # welded in place (furniture); None: by category (tables and people are)
    mass: float | None = None  # [kg]; None: the category's typical mass scaled by volume
    shape: str | None = None  # "box", "cylinder" or "container" (open: a floor and walls); None: by category

    @property
    def body_shape(self) -> str:
        """`shape`, or its category's when the file gives none (vocabulary.default_body_shape)."""
        return self.shape if self.shape is not None else default_body_shape(self.category)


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
    """The object must end released, resting on `on` or `inside`, and/or within `within_m` of `near`."""

    object: str = ""  # name of the placed object
    on: str | None = None  # the supporting object (its top face), or None
    inside: str | None = None  # a container it must end in (on its floor, within its walls), or None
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
    may_disturb: list[str] = field(default_factory=list)  # objects that may be moved without a command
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


def LoadScenario(
    *,
    filename: str | Path | None = None,
    data: str | None = None,
    scenario_name: str | None = None,
    scenario_text: str | None = None,
    defaults: Scenario | None = None,
) -> Scenario:
    """Loads and validates a scenario from a YAML file or a YAML string.

    Layers, lowest first (as manipulation's and Drake's hardware_sim's loaders do): `defaults`, the
    file (or its entry `scenario_name`), then `scenario_text`. Mappings merge key by key; a list or
    a value replaces the one below (`scenario_text="{robot: {torso_lift: 0.3}}"` keeps the rest of
    `robot`; `"{objects: [...]}"` replaces every object).

    Args:
        filename: Path of a YAML file.
        data: YAML text (used when `filename` is None).
        scenario_name: The file holds several scenarios, a mapping from names to scenarios: load
            this one.
        scenario_text: YAML text of a mapping laid over the scenario (e.g. from the command line).
        defaults: A Scenario whose fields stand where the file and `scenario_text` say nothing.

    Returns:
        The validated Scenario.

    Raises:
        ScenarioError: the file is missing or any field is wrong; the message names the field path.
    """
    if (filename is None) == (data is None):
        raise ScenarioError("LoadScenario needs exactly one of filename=... or data=...")
    tree = read_yaml_tree(filename=filename, data=data)
    if scenario_name is not None:
        tree = named_scenario(tree, scenario_name, str(filename) if filename is not None else "scenario")
    if scenario_text is not None:
        if not isinstance(tree, dict):
            build_typed(Scenario, tree, "")  # raises: the file is not a mapping of fields
        overrides = read_yaml_tree(data=scenario_text)
        if not isinstance(overrides, dict):
            raise ScenarioError(f"scenario_text must be a YAML mapping of fields, got {quote(scenario_text)}")
        tree = layered(tree, overrides)
    if defaults is not None:
        if not isinstance(defaults, Scenario):
            raise ScenarioError(f"defaults must be a Scenario, got {type(defaults).__name__}")
        tree = layered(dataclasses.asdict(defaults), tree)
    scenario = build_typed(Scenario, tree, "")
    _validate(scenario)
    return scenario


def scenario_to_yaml(scenario: Scenario) -> str:
    """The YAML text of a scenario (LoadScenario(data=scenario_to_yaml(s)) gives s back)."""
    return yaml.safe_dump(dataclasses.asdict(scenario), sort_keys=False, default_flow_style=None)


# --- validation of meaning ---------------------------------------------------------------------


def _check_vector(values, path: str, length: int = 3):
    if len(values) != length:
        raise ScenarioError(f"{path}: expected {length} numbers, got {len(values)}")


def _validate(s: Scenario) -> None:
    check_duration(s.duration)
    if not s.name.strip():
        raise ScenarioError("name: must not be empty")
    _check_pose(s.robot.base_pose, "robot.base_pose")
    _check_pose(s.speaker, "speaker")
    low, high = TORSO_LIFT_LIMITS
    if not low <= s.robot.torso_lift <= high:
        raise ScenarioError(f"robot.torso_lift: must be in [{low}, {high}] m, got {s.robot.torso_lift}")
    for joint, value in s.robot.initial_positions.items():
        jpath = f"robot.initial_positions.{shorten(joint)}"
        if joint not in ARM_JOINT_NAMES:
            raise ScenarioError(f"unknown joint {quote(joint)} in {jpath}; accepted: {', '.join(ARM_JOINT_NAMES)}")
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
            raise ScenarioError(f"{path}.name: {quote(obj.name)} is already the name of objects[{seen[obj.name]}]")
        seen[obj.name] = i
        obj.color = COLOR_ALIASES.get(obj.color, obj.color)
        if obj.color not in COLORS:
            raise ScenarioError(
                f"unknown object colour {quote(obj.color)} in {path}.color; expected one of: {', '.join(COLORS)}"
            )
        if obj.category not in CATEGORIES:
            raise ScenarioError(
                f"unknown object category {quote(obj.category)} in {path}.category; "
                f"expected one of: {', '.join(CATEGORIES)}"
            )
        _check_vector(obj.size, f"{path}.size")
        if min(obj.size) <= 0:
            raise ScenarioError(f"{path}.size: every extent must be > 0 m, got {obj.size}")
        if obj.shape is not None and obj.shape not in BODY_SHAPES:
            raise ScenarioError(
                f"unknown shape {quote(obj.shape)} in {path}.shape; expected one of: {', '.join(BODY_SHAPES)} "
                "(or leave it out for the category's)"
            )
        _check_pose(obj.pose, f"{path}.pose")
        if obj.mass is not None and not obj.mass > 0:
            raise ScenarioError(f"{path}.mass: must be > 0 kg (or left out for the category's), got {obj.mass:g}")
        if obj.fixed and obj.name == s.robot.holding:
            raise ScenarioError(f"{path}.fixed: {quote(obj.name)} is fixed in place, so robot.holding cannot name it")
        if obj.name != s.robot.holding:
            depth = _base_overlap_depth(obj, s.robot.base_pose)
            if depth > OVERLAP_TOLERANCE:
                raise ScenarioError(
                    f"{path} ({quote(obj.name)}) overlaps the robot's base by {depth * 1000:.1f} mm; move "
                    f"{path}.pose away from robot.base_pose"
                )
    if s.robot.holding is not None and s.robot.holding not in seen:
        raise ScenarioError(f"robot.holding: {quote(s.robot.holding)} names no object; objects are: {_listed(seen)}")
    _check_physical_scene(s)

    previous = -math.inf
    for i, event in enumerate(s.language):
        if not event.text.strip():
            raise ScenarioError(f"language[{i}].text: must not be empty (what does the person say?)")
        if event.time < 0:
            raise ScenarioError(f"language[{i}].time: must be >= 0, got {event.time}")
        if event.time < previous:
            raise ScenarioError(
                f"language[{i}].time: events must be in time order; {event.time} s comes after {previous} s"
            )
        if not event.time < s.duration:
            raise ScenarioError(
                f"language[{i}].time: {event.time:g} s is not before the scenario's end ({s.duration:g} s); "
                f"an event must be said strictly inside [0, duration)"
            )
        previous = event.time

    e = s.expect

    def check_name(name, path):
        if name is not None and name not in seen:
            raise ScenarioError(f"{path}: {quote(name)} names no object; objects are: {_listed(seen)}")

    if e.pick is not None:
        check_name(e.pick.object, "expect.pick.object")
    if e.place is not None:
        check_name(e.place.object, "expect.place.object")
        check_name(e.place.on, "expect.place.on")
        check_name(e.place.inside, "expect.place.inside")
        for key, name, wanted in (("inside", e.place.inside, True), ("on", e.place.on, False)):
            if name is not None and _is_container(s.objects[seen[name]]) != wanted:
                raise ScenarioError(
                    f"expect.place.{key}: {quote(name)} is "
                    + ("not an open container (its shape is not `container`); use expect.place.on" if wanted
                       else "an open container (things rest on its floor); use expect.place.inside")
                )  # fmt: skip
        if e.place.near is not None:
            _check_vector(e.place.near, "expect.place.near")
        if e.place.on is None and e.place.inside is None and e.place.near is None:
            raise ScenarioError("expect.place: give `on` (an object), `inside` (a container) or `near` (a point)")
    if e.reach is not None:
        _check_vector(e.reach.point, "expect.reach.point")
    for i, name in enumerate(e.avoid):
        check_name(name, f"expect.avoid[{i}]")
    for i, name in enumerate(e.may_disturb):
        check_name(name, f"expect.may_disturb[{i}]")
    if e.speed_limit is not None:
        check_name(e.speed_limit.near, "expect.speed_limit.near")
    positive = [("expect.avoid_distance_m", e.avoid_distance_m)]
    if e.place is not None:
        positive.append(("expect.place.within_m", e.place.within_m))
    if e.reach is not None:
        positive.append(("expect.reach.within_m", e.reach.within_m))
    if e.upright is not None:
        positive.append(("expect.upright.tolerance_deg", e.upright.tolerance_deg))
    if e.speed_limit is not None:
        positive += [
            ("expect.speed_limit.max_mps", e.speed_limit.max_mps),
            ("expect.speed_limit.within_m", e.speed_limit.within_m),
        ]
    for path, value in positive:
        if not value > 0:
            raise ScenarioError(f"{path}: must be > 0 (a check that can never pass), got {value:g}")


def _listed(names) -> str:
    """The names, comma-separated, each cut to QUOTE_LIMIT characters and the whole to 300."""
    return shorten(", ".join(shorten(n) for n in names) or "(none)", 300)


def _is_container(obj: SceneObject) -> bool:
    return obj.body_shape == "container"


def _check_pose(pose: Pose, path: str) -> None:
    _check_vector(pose.xyz, f"{path}.xyz")
    _check_vector(pose.rpy_deg, f"{path}.rpy_deg")


OVERLAP_TOLERANCE = 0.001
"""Boxes of the initial scene may overlap (and objects float or sink) by at most this [m]."""


def _base_overlap_depth(obj: SceneObject, base_pose: Pose) -> float:
    """How deep the object's box overlaps base_link's box [m] (<= 0: apart)."""
    X_WB = base_pose.to_rigid_transform()
    X_WO = obj.pose.to_rigid_transform()
    base_center_B = 0.5 * (BASE_BOX_MIN + BASE_BOX_MAX)
    centers = (X_WB.multiply(base_center_B), X_WO.translation())
    half_sizes = (0.5 * (BASE_BOX_MAX - BASE_BOX_MIN), 0.5 * np.asarray(obj.size))
    axes = (X_WB.rotation().matrix(), X_WO.rotation().matrix())
    return box_overlap_depth(centers, half_sizes, axes)


def _boxes(obj: SceneObject) -> list[tuple[str, np.ndarray, np.ndarray, np.ndarray]]:
    """(name, centre, half extents, rotation) in the world of each solid box of the object: its own
    box, or a container's floor and walls (world.WorldObject.obstacle_boxes)."""
    size = np.asarray(obj.size, dtype=float)
    whole = WorldObject(obj.name, obj.category, obj.color, size, obj.pose.to_rigid_transform(), shape=obj.body_shape)
    return [(b.name, b.position, 0.5 * np.asarray(b.size), b.X_WO.rotation().matrix()) for b in whole.obstacle_boxes()]


def _check_physical_scene(s: Scenario) -> None:
    """No two objects overlap, and every object rests on another's top face (a container's floor)
    or on the floor. A container is its floor and walls, so an object may start inside one."""
    placed = [(i, obj) for i, obj in enumerate(s.objects) if obj.name != s.robot.holding]
    boxes = {i: _boxes(obj) for i, obj in placed}
    for a, (i, first) in enumerate(placed):
        for j, second in placed[a + 1 :]:
            depth = max(
                box_overlap_depth((c1, c2), (h1, h2), (r1, r2))
                for _, c1, h1, r1 in boxes[i]
                for _, c2, h2, r2 in boxes[j]
            )
            if depth > OVERLAP_TOLERANCE:
                raise ScenarioError(
                    f"objects[{i}] ({quote(first.name)}) and objects[{j}] ({quote(second.name)}) overlap by "
                    f"{depth * 1000:.1f} mm; move one of them (a scene must be physically possible)"
                )
    for i, obj in placed:
        center = obj.pose.to_rigid_transform().translation()
        bottom = float(min(_extent_z(box)[0] for box in boxes[i]))
        supports = [
            (_extent_z(box)[1], other.name)
            for j, other in placed
            if j != i
            for box in boxes[j]
            if _over_top_face(center, box) and _extent_z(box)[1] <= bottom + OVERLAP_TOLERANCE
        ]
        rests = [(0.0, "the floor")] + supports
        height, support = max(rests)
        if abs(bottom - height) > OVERLAP_TOLERANCE:
            z = obj.pose.xyz[2] + height - bottom
            raise ScenarioError(
                f"objects[{i}] ({quote(obj.name)}) does not rest on anything: its bottom is at {bottom:.4f} m, "
                f"{(bottom - height) * 1000:.1f} mm above {support}; objects[{i}].pose.xyz[2] = {z:.4f} "
                f"rests it on {support}"
            )


def _extent_z(box) -> tuple[float, float]:
    """(bottom, top) heights of a box (name, centre, half extents, rotation) in the world [m]."""
    _, center, half, rotation = box
    reach = float(np.abs(rotation[2, :]) @ half)
    return float(center[2]) - reach, float(center[2]) + reach


def _over_top_face(point, box) -> bool:
    """Whether `point` lies over a box's footprint in x and y (for a box that is not upright, over
    the bounding rectangle of its footprint)."""
    _, center, half, rotation = box
    if abs(rotation[2, 2]) > 1 - 1e-6:  # upright: the footprint is the box's own x-y rectangle
        p_S = rotation.T @ (np.asarray(point) - center)
        return bool(np.all(np.abs(p_S[:2]) <= half[:2] + 1e-9))
    extent = np.abs(rotation) @ half
    return bool(np.all(np.abs(np.asarray(point)[:2] - center[:2]) <= extent[:2] + 1e-9))


def box_overlap_depth(centers, half_sizes, axes) -> float:
    """How far two oriented boxes overlap [m]: the smallest overlap of their projections over the
    separating-axis candidates (> 0: the boxes overlap that deep along the best axis; <= 0: apart).

    Args:
        centers: Two (3,) box centres in a common frame.
        half_sizes: Two (3,) half extents.
        axes: Two (3, 3) rotation matrices whose columns are each box's axes.
    """
    delta = np.asarray(centers[1]) - np.asarray(centers[0])
    candidates = [axes[0][:, i] for i in range(3)] + [axes[1][:, i] for i in range(3)]
    for i in range(3):
        for j in range(3):
            cross = np.cross(axes[0][:, i], axes[1][:, j])
            if np.linalg.norm(cross) > 1e-9:
                candidates.append(cross / np.linalg.norm(cross))
    depth = np.inf
    for axis in candidates:
        radius = sum(np.sum(half_sizes[k] * np.abs(axes[k].T @ axis)) for k in range(2))
        depth = min(depth, radius - abs(delta @ axis))
    return float(depth)
