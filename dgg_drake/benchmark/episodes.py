"""The seeded generator of benchmark episodes: a random table top, a robot start and a timed
sequence of commands, each with its ground truth, and the `expect` checks that define success.

`generate_episode(seed, index)` is a pure function of its arguments: episode `index` of run `seed`
is the same whatever else is generated, in whatever order, on whatever machine. Every episode is a
valid scenario (`LoadScenario(data=episode.scenario_yaml)` accepts it), so writing its YAML out and
running `dgg-drake simulate` on it reproduces the episode.

The commands are written here, in the words a person would use, and not by the grounding corpus's
generator (the benchmark measures the language side; it must not re-use its training forms). Where
the ground truth must be exact the wording is simple and unambiguous: an object is named by its
colour and category when that pair is unique, or as the one on the robot's left or right of a
pair ("the red cup on your left") when the pair is not.

Frames: W world (the robot's base_link sits at its origin, facing +x; +y is the robot's left).
"""

from __future__ import annotations

import dataclasses
import math
import re
from dataclasses import dataclass, field

import numpy as np
import yaml

from dgg_drake.benchmark.tabletop import (
    FINGER_ROOM,
    GRASPABLE,
    READY_ARM_POSITIONS,
    READY_KEEP_OUT,
    SPEAKER,
    SPOT_ROOM,
    SUPPORTS,
    TORSO_LIFT,
    UPRIGHT_CATEGORIES,
    Rejected,
    Scene,
    TableObject,
    called_alike,
    free_spot,
    random_size,
    random_table,
    reserved,
    rounded,
    scene_object,
    start_gripper_poses,
    start_gripper_position,
    within_reach,
)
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
    SpeedLimitExpectation,
    UprightExpectation,
    box_overlap_depth,
)
from dgg_drake.systems.scene_objects import start_grasp
from dgg_drake.vocabulary import COMPATIBLE_CATEGORIES

KINDS = (
    "pick", "pick_negation", "pick_correction", "pick_and_place", "place", "place_distance",
    "place_negation", "place_correction", "stop", "move", "speed", "orientation",
)  # fmt: skip
"""Episode kinds, drawn with equal probability."""

STOP_TIMES = {"ready": (0.8, 1.3), "tucked": (2.0, 3.0)}
"""When a "stop" episode says "stop", by start arm pose [s]."""
MOVE_CM = (10, 15, 20)  # the distances of "move left 15 cm" [cm]
SLOW_ZONE_M = 0.2
"""A "slowly" episode checks the gripper's speed where it is this close to the table [m]."""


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
        header = (
            f"# dgg-drake benchmark episode {self.index} of seed {self.seed} ({self.kind}); the "
            f"commands' ground truth is in the run's episodes.parquet\n"
        )
        return header + yaml.dump(
            dataclasses.asdict(self.scenario),
            Dumper=_Dumper,
            sort_keys=False,
            default_flow_style=None,
            width=120,
        )


_Dumper = getattr(yaml, "CSafeDumper", yaml.SafeDumper)  # libyaml's emitter when there is one (~20x)


def check_kinds(kinds) -> tuple[str, ...]:
    """`kinds` as a tuple in KINDS order (all of KINDS for None); a ValueError names an unknown one."""
    if kinds is None:
        return KINDS
    unknown = [k for k in kinds if k not in KINDS]
    if unknown or not kinds:
        raise ValueError(
            f"unknown episode kind {unknown[0] if unknown else '(none)'!r}; expected some of: {', '.join(KINDS)}"
        )
    return tuple(k for k in KINDS if k in kinds)


def episode_name(seed: int, index: int) -> str:
    return f"bench_s{seed}_e{index:06d}"


def episode_rng(seed: int, index: int) -> np.random.Generator:
    """The generator of episode `index` of run `seed` (independent of every other episode)."""
    return np.random.default_rng(np.random.SeedSequence([int(seed), int(index)]))


def generate_episode(
    seed: int, index: int, max_duration: float | None = None, kinds: tuple[str, ...] | None = None
) -> Episode:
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
        except Rejected:
            continue
    raise RuntimeError(f"episode {index} of seed {seed}: no valid draw in 200 tries")  # a bug


# --- commands ----------------------------------------------------------------------------------


def _pick_then(first_text: str, first: TableObject, t2: float, second_text: str, second_kind: str, second: TableObject):
    """A pick of `first` said at 0 s, then at `t2` [s] a second pick command of kind `second_kind`
    (negate_pick: negated, about `first`; correct_pick: about the object `second`)."""
    return (
        CommandTruth(0.0, first_text, "pick", "pick_up", objects=(first.name,)),
        CommandTruth(
            t2, second_text, second_kind, "pick_up", negated=second_kind == "negate_pick", objects=(second.name,)
        ),
    )


def _pick_verb(rng) -> str:
    return str(rng.choice(["pick up", "grab", "pick up", "take"]))


def _phrase(scene: Scene, obj: TableObject) -> str | None:
    """How a person names `obj` unambiguously: "the red cup", or "the red cup on your left" (the
    robot's left) when another red cup is at least 5 cm to one side; None if neither works. The
    side says whose it is: a bare "leftmost" is the speaker's or the robot's left (facing each
    other, they are opposite), and the grounding reads it as either (at main 297e550: 27 of the 61
    commands of 2,000 grounding-only episodes it got wrong were a bare "leftmost"/"rightmost" of a
    pair, read in the speaker's frame or with p = 0.49)."""
    same = [o for o in scene.objects if o.color == obj.color and called_alike(o.category, obj.category)]
    noun = "table" if obj.category == "table" else f"{obj.color} {obj.category}"
    if len(same) == 1:
        return f"the {noun}"
    ys = sorted(o.xy[1] for o in same)
    if len(same) == 2 and abs(ys[1] - ys[0]) >= 0.05:
        return f"the {noun} on your {'left' if obj.xy[1] == ys[1] else 'right'}"
    return None


def _support_phrase(scene: Scene, support: TableObject | None) -> str:
    if support is None:
        return "the table"
    if sum(o.category == support.category for o in scene.objects) == 1:
        return f"the {support.category}"
    return f"the {support.color} {support.category}"


def _place_words(rng, held: TableObject, support_phrase: str) -> str:
    return str(
        rng.choice(
            [
                f"put the {held.category} on {support_phrase}",
                f"put it on {support_phrase}",
                f"place the {held.category} on {support_phrase}",
                f"put the {held.color} {held.category} on {support_phrase}",
            ]
        )
    )


def _draw(rng, kind: str, seed: int, index: int, max_duration: float | None) -> Episode:
    clutter = "cluttered" if rng.random() < 0.5 else "sparse"
    holds = kind in (
        "place",
        "place_distance",
        "place_negation",
        "place_correction",
        "stop",
        "speed",
        "orientation",
    )
    arm_pose = "ready" if kind == "move" else str(rng.choice(["tucked", "ready"]))
    start = "holding" if holds else arm_pose
    table = random_table(rng)
    scene = Scene(rng, table, clutter, arm_pose)
    held = None
    if holds:
        category = str(rng.choice(UPRIGHT_CATEGORIES if kind == "orientation" else GRASPABLE))
        # The held object is off the table (its pose is ignored); it takes part in the naming.
        held = TableObject(
            f"held_{category}",
            category,
            str(rng.choice(COLORS)),
            random_size(rng, category),
            np.array([0.0, 0.0]),
            0.0,
        )
        if not _held_clears_table(held, table, arm_pose):
            raise Rejected()  # a tall object held at the ready pose over a high table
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
        except Rejected:
            continue
    objects = scene.scene_objects()
    if held is not None:
        objects.append(scene_object(held, Pose(xyz=[0.0, 0.0, 0.0])))
    if max_duration is not None and max_duration < duration:
        duration = float(max_duration)
        commands = tuple(c for c in commands if c.time <= duration)
    positions = TUCKED_ARM_POSITIONS if arm_pose == "tucked" else READY_ARM_POSITIONS
    scenario = Scenario(
        name=episode_name(seed, index),
        description=f"benchmark episode {index} of seed {seed}: {kind}, {clutter}, start {start}",
        random_seed=int(seed) * 1_000_003 + int(index),
        duration=float(duration),
        robot=Robot(
            base_pose=Pose(),
            torso_lift=TORSO_LIFT,
            initial_positions=dict(positions),
            holding=held.name if held is not None else None,
        ),
        speaker=dataclasses.replace(SPEAKER),
        objects=objects,
        language=[LanguageEvent(time=c.time, text=c.text) for c in commands],
        expect=expect,
    )
    all_reachable = bool(all(within_reach(o.xy) for o in scene.objects))
    return Episode(
        seed=int(seed),
        index=int(index),
        kind=kind,
        clutter=clutter,
        start=start,
        arm_pose=arm_pose,
        n_objects=len(objects) - 1,
        all_reachable=all_reachable,
        table_size=tuple(rounded(table.size)),
        table_yaw_deg=round(math.degrees(table.yaw), 3),
        commands=tuple(commands),
        scenario=scenario,
    )


def _breaks_naming(color: str, category: str, named, commands) -> bool:
    """Whether a distractor of this colour and category would make a command's phrase ambiguous:
    it looks like a named object (its colour, and a category called alike: a brown mug beside "the
    brown cup on your left"), it has the colour of "one of the red objects", or its category is
    named alone ("the plate", "the cup")."""
    if any(o.color == color and called_alike(o.category, category) for o in named):
        return True
    for c in commands:
        words = "|".join(sorted({category, *COMPATIBLE_CATEGORIES.get(category, ())}))
        if f"one of the {color} " in c.text or re.search(rf"\bthe ({words})\b", c.text):
            return True
    return False


HELD_TABLE_CLEARANCE = 0.01
"""An object held from the start is at least this far from the table at the start pose [m]."""


def _held_clears_table(held: TableObject, table, arm_pose: str) -> bool:
    """Whether `held`, in the grasp the simulation gives an object held from the start
    (scene_objects.start_grasp), clears the table by HELD_TABLE_CLEARANCE at the arm pose (the
    simulation refuses a scene whose held object overlaps an object: episode 135 of seed 2026, a
    20 cm bottle at the ready pose 34 mm into the table)."""
    X_WG = start_gripper_poses()[arm_pose]
    X_WO = X_WG @ start_grasp(held, X_WG)
    c, s = math.cos(table.yaw), math.sin(table.yaw)
    R_table = np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])
    depth = box_overlap_depth(
        (X_WO.translation(), table.center),
        (0.5 * np.asarray(held.size) + HELD_TABLE_CLEARANCE, 0.5 * table.size),
        (X_WO.rotation().matrix(), R_table),
    )
    return depth <= 0.0


def _commands(rng, kind: str, scene: Scene, held: TableObject | None, arm_pose: str):
    """The timed commands (with truth), the expectation and the duration of an episode kind."""
    expect = Expectation(collision_free=True)

    def target(categories=GRASPABLE, room=FINGER_ROOM, avoid_colors=()):
        color, category = scene.unique_color_category(rng, categories, avoid_colors)
        obj = scene.add(category, color, reachable=True, room=room)
        if rng.random() < 0.3 and category in GRASPABLE:  # a same-looking twin: "leftmost"/"rightmost"
            try:
                scene.add(category, color, reachable=True, room=room)
            except Rejected:
                pass
        phrase = _phrase(scene, obj)
        if phrase is None:
            raise Rejected()
        return obj, phrase

    def support(avoid=()):
        if rng.random() < 0.35:
            return None, "table"
        color, category = scene.unique_color_category(rng, SUPPORTS)
        if any(o.category == category for o in avoid):
            raise Rejected()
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
            raise Rejected()  # "one of" means the member nearest the gripper: keep that clear
        first, other = (a, b) if da < db else (b, a)
        word = "objects" if a.category != b.category else f"{a.category}s"
        negation = str(rng.choice(["don't pick up that one", "don't pick that one up"]))
        commands = _pick_then(f"pick up one of the {color} {word}", first, t2, negation, "negate_pick", first)
        expect.pick = PickExpectation(object=other.name)
        return commands, expect, 14.0
    if kind == "pick_correction":
        a, phrase_a = target()
        b, phrase_b = target()
        if _phrase(scene, a) != phrase_a:
            raise Rejected()
        first_text = f"{_pick_verb(rng)} {phrase_a}"
        correction = f"{rng.choice(['no,', 'actually,', 'no, sorry,'])} {_pick_verb(rng)} {phrase_b}"
        commands = _pick_then(first_text, a, t2, correction, "correct_pick", b)
        expect.pick = PickExpectation(object=b.name)
        return commands, expect, 14.0
    if kind == "pick_and_place":
        obj, phrase = target()
        s, s_name = support()
        text = f"pick up {phrase} and put it on {_support_phrase(scene, s)}"
        expect.place = PlaceExpectation(object=obj.name, on=s_name)
        return (
            (CommandTruth(0.0, text, "pick_and_place", "pick_up", objects=(obj.name,)),),
            expect,
            20.0,
        )
    # The remaining kinds start holding `held` (except moves).
    if kind == "move":
        return _move_commands(rng, scene, expect)
    if kind in ("place", "speed", "orientation"):
        s, s_name = support()
        words = _place_words(rng, held, _support_phrase(scene, s))
        truth = {}
        if kind == "speed":
            words = str(rng.choice([f"{words} slowly", f"slowly {words}"]))
            # "Slowly" is held where the hand works: within SLOW_ZONE_M of the table (what the
            # hand-written "slowly" scenarios check, and inside the zone where the planner slows the
            # hand, planning.timing), not on the way from or back to a tucked arm above the robot.
            expect.speed_limit = SpeedLimitExpectation(max_mps=0.12, near="table", within_m=SLOW_ZONE_M)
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
            raise Rejected()
        commands = (
            place_truth(
                0.0,
                _place_words(rng, held, _support_phrase(scene, a)),
                "place",
                a_name,
                relation="on",
            ),
            place_truth(
                t2,
                f"{rng.choice(['no,', 'actually,'])} put it on {_support_phrase(scene, b)}",
                "correct_place",
                b_name,
                relation="on",
            ),
        )
        expect.place = PlaceExpectation(object=held.name, on=b_name)
        return commands, expect, 14.0
    if kind == "stop":
        # Said while the arm carries the object: from the ready pose the place is done ~1.8 s in
        # (planning latency 0.3 s; episode 42 of seed 2026 released at 1.76 s, before its "stop" at
        # 2.54 s), from tucked the unfold comes first.
        t_stop = round(float(rng.uniform(*STOP_TIMES[arm_pose])), 2)
        verb = str(rng.choice(["put", "move"]))
        commands = [
            place_truth(0.0, f"{verb} the {held.category} on the table", "place", "table", relation="on"),
            CommandTruth(t_stop, str(rng.choice(["stop", "stop!", "wait, stop"])), "stop", "stop"),
            place_truth(
                round(t_stop + 1.0, 2),
                "don't put it there",
                "negate_place",
                None,
                negated=True,
                relation="there",
            ),
        ]
        expect.place = PlaceExpectation(object=held.name, on="table")
        if rng.random() < 0.5:
            s, s_name = support()
            if s is not None:
                commands.append(
                    place_truth(
                        round(t_stop + 2.5, 2),
                        f"put it on {_support_phrase(scene, s)}",
                        "place",
                        s_name,
                        relation="on",
                    )
                )
                expect.place = PlaceExpectation(object=held.name, on=s_name)
        return tuple(commands), expect, 20.0
    raise AssertionError(kind)


_DIRECTIONS = {
    "left": (0.0, 1.0, 0.0),
    "right": (0.0, -1.0, 0.0),
    "up": (0.0, 0.0, 1.0),
    "forward": (1.0, 0.0, 0.0),
    "back": (-1.0, 0.0, 0.0),
}


def _move_commands(rng, scene: Scene, expect: Expectation):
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
        scene.reserved.append(reserved(p[:2], READY_KEEP_OUT))
        commands.append(CommandTruth(4.0 * k, text, "move", "move", direction=direction, distance_m=distance))
    expect.reach = ReachExpectation(point=rounded(p), within_m=0.03)
    # Something to see on the table, nothing under the hand's path.
    for _ in range(2):
        color, category = scene.unique_color_category(rng, GRASPABLE)
        scene.add(category, color)
    return tuple(commands), expect, 4.0 * len(commands) + 4.0


def _place_distance(rng, scene: Scene, held: TableObject, expect: Expectation):
    """ "put it 20 cm to the left of the green block": the spot is the landmark's centre moved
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
    if not free_spot(scene, spot, held):
        raise Rejected()
    scene.reserved.append(reserved(spot, SPOT_ROOM))
    text = f"put it {amount} to the {side} of {phrase}"
    expect.place = PlaceExpectation(object=held.name, on="table", near=rounded([*spot, scene.table.top]), within_m=0.04)
    truth = CommandTruth(
        0.0,
        text,
        "place_distance",
        "place",
        objects=(held.name,),
        reference=landmark.name,
        relation=f"{side}_of",
        distance_m=round(distance, 4),
    )
    return (truth,), expect, 12.0
