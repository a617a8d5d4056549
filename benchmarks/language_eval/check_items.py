"""Checks that the human-style language evaluation set is well-formed.

    python benchmarks/language_eval/check_items.py

Loads every scene that an item names with dgg_drake.scenario.LoadScenario, checks that each scene
is physically sensible (objects rest on a support, do not overlap, lie within the arm's reach), and
checks every item of dev.yaml and test.yaml: a unique id, an existing scene, every object name in
`holding` and `expect` naming an object of that scene, every field from its accepted values, and no
item in both halves. Prints one line per problem and a summary per half; exits non-zero when there
is a problem.
"""

from __future__ import annotations

import math
import sys
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import yaml

from dgg_drake.scenario import LoadScenario, Scenario, ScenarioError, box_overlap_depth

HERE = Path(__file__).resolve().parent
HALVES = ("dev", "test")
ITEM_KEYS = ("id", "scene", "voice", "tags", "holding", "context", "text", "expect")
VOICES = ("terse", "chatty", "careless", "precise", "polite", "plain")
COMMANDS = ("pick_up", "place", "move", "stop", "keep", "release")
RELATIONS = (
    "on", "in", "above", "under", "near", "next_to", "left_of", "right_of", "in_front_of", "behind",
    "between", "away_from", "toward",
)  # fmt: skip
CHOICES = {
    "command": COMMANDS,
    "relation": RELATIONS,
    "perspective": ("robot", "speaker"),
    "direction": ("left", "right", "forward", "back", "up", "down"),
    "speed": ("slow", "fast"),
    "orientation": ("upright", "sideways", "upside_down"),
}
BOOLEANS = ("understood", "ambiguous", "negated")
NAMES = ("object", "reference")
EXPECT_KEYS = (*BOOLEANS, *NAMES, *CHOICES, "avoid", "distance_m")
MAX_WORDS = 80
UNSUPPORTED = ("table", "person")  # categories that stand on the floor
REACH_X = (0.5, 1.05)  # [m] object centres in front of the robot base, within reach of a placement
REACH_Y = 0.5  # [m]
CLUTTER_MIN_OBJECTS = 8


@dataclass
class Report:
    """What check() found."""

    problems: list[str] = field(default_factory=list)
    items: dict[str, int] = field(default_factory=dict)  # half -> number of items
    scenes: dict[str, set[str]] = field(default_factory=dict)  # half -> scenes it uses
    cluttered: set[str] = field(default_factory=set)  # scenes that count as cluttered


def scene_problems(s: Scenario) -> list[str]:
    """Objects floating, overlapping, off their support or out of reach (a held one is exempt)."""
    problems = []
    objects = [o for o in s.objects if o.name != s.robot.holding]
    frames = {o.name: o.pose.to_rigid_transform() for o in objects}
    for i, a in enumerate(objects):
        for b in objects[i + 1 :]:
            boxes = (np.array(a.size) / 2, np.array(b.size) / 2)
            centres = (frames[a.name].translation(), frames[b.name].translation())
            axes = (frames[a.name].rotation().matrix(), frames[b.name].rotation().matrix())
            if box_overlap_depth(centres, boxes, axes) > 1e-6:
                problems.append(f"{a.name} and {b.name} overlap")
    for o in objects:
        x, y, z = o.pose.xyz
        bottom = z - o.size[2] / 2
        if o.category in UNSUPPORTED:
            if abs(bottom) > 1e-6:
                problems.append(f"{o.name} ({o.category}) does not stand on the floor (bottom at z = {bottom:.3f} m)")
            continue
        supports = [
            p.name for p in objects
            if p is not o and abs(p.pose.xyz[2] + p.size[2] / 2 - bottom) < 1e-6
            and abs(p.pose.xyz[0] - x) <= p.size[0] / 2 and abs(p.pose.xyz[1] - y) <= p.size[1] / 2
        ]  # fmt: skip
        if not supports:
            problems.append(f"{o.name} rests on nothing (bottom at z = {bottom:.3f} m)")
        if not (REACH_X[0] <= x <= REACH_X[1] and abs(y) <= REACH_Y):
            problems.append(f"{o.name} at ({x:.2f}, {y:.2f}) is out of reach (x in {REACH_X}, |y| <= {REACH_Y})")
    return problems


def is_cluttered(s: Scenario) -> bool:
    """At least 8 objects on the table and no block or cube whose colour alone identifies it."""
    objects = [o for o in s.objects if o.category not in UNSUPPORTED]
    colours = [o.color for o in objects]
    blocks = [o for o in objects if o.category in ("block", "cube")]
    return len(objects) >= CLUTTER_MIN_OBJECTS and all(colours.count(b.color) >= 2 for b in blocks)


def _is_positive_number(value) -> bool:
    number = isinstance(value, (int, float)) and not isinstance(value, bool)
    return number and math.isfinite(value) and value > 0


def item_problems(item: dict, names: set[str]) -> list[str]:
    """Problems of one item against the names of its scene's objects."""
    where = f"item {item.get('id')!r}"
    problems = []
    if list(item) != list(ITEM_KEYS):
        problems.append(f"{where}: keys must be {', '.join(ITEM_KEYS)} in that order, got {', '.join(item)}")
        return problems
    if item["voice"] not in VOICES:
        problems.append(f"{where}.voice: {item['voice']!r} is not one of {', '.join(VOICES)}")
    tags = item["tags"]
    if not isinstance(tags, list) or not tags or not all(isinstance(t, str) for t in tags):
        problems.append(f"{where}.tags: expected a non-empty list of words")
    if item["holding"] is not None and item["holding"] not in names:
        problems.append(f"{where}.holding: {item['holding']!r} names no object of {item['scene']}")
    context = item["context"]
    if not isinstance(context, list) or not all(isinstance(c, str) and c.strip() for c in context):
        problems.append(f"{where}.context: expected a list of non-empty strings")
    text = item["text"]
    if not isinstance(text, str) or not text.strip():
        problems.append(f"{where}.text: expected a non-empty string")
    elif len(text.split()) > MAX_WORDS:
        problems.append(f"{where}.text: {len(text.split())} words, more than {MAX_WORDS}")
    expect = item["expect"]
    if not isinstance(expect, dict) or not expect:
        return problems + [f"{where}.expect: expected a non-empty mapping"]
    for key, value in expect.items():
        path = f"{where}.expect.{key}"
        if key not in EXPECT_KEYS:
            problems.append(f"{path}: unknown field; accepted: {', '.join(EXPECT_KEYS)}")
        elif key in BOOLEANS and not isinstance(value, bool):
            problems.append(f"{path}: expected true or false, got {value!r}")
        elif key in CHOICES and value not in CHOICES[key]:
            problems.append(f"{path}: {value!r} is not one of {', '.join(CHOICES[key])}")
        elif key in NAMES and value not in names:
            problems.append(f"{path}: {value!r} names no object of {item['scene']}")
        elif key == "avoid" and not (isinstance(value, list) and value and set(value) <= names):
            problems.append(f"{path}: expected a non-empty list of object names of {item['scene']}, got {value!r}")
        elif key == "distance_m" and not _is_positive_number(value):
            problems.append(f"{path}: expected a positive number of metres, got {value!r}")
    if expect.get("understood") is False and set(expect) - {"understood"}:
        problems.append(f"{where}.expect: an item not understood has no other expected fields")
    if expect.get("ambiguous") is True and set(expect) - {"ambiguous", "understood"}:
        problems.append(f"{where}.expect: an ambiguous item names no object or other field")
    if expect.get("ambiguous") is True and expect.get("understood") is False:
        problems.append(f"{where}.expect: give either understood: false or ambiguous: true")
    return problems


def check(root: Path = HERE) -> Report:
    """Checks both halves and every scene they name."""
    report = Report()
    scenes: dict[str, set[str] | None] = {}
    seen: dict[str, str] = {}
    for half in HALVES:
        path = root / f"{half}.yaml"
        try:
            items = yaml.safe_load(path.read_text(encoding="utf-8"))["items"]
        except (OSError, yaml.YAMLError, TypeError, KeyError) as e:
            report.problems.append(f"{path}: cannot read a list of items ({type(e).__name__})")
            continue
        report.items[half] = len(items)
        report.scenes[half] = set()
        for item in items:
            if not isinstance(item, dict):
                report.problems.append(f"{half}.yaml: an item is not a mapping: {item!r}")
                continue
            item_id = item.get("id")
            if not isinstance(item_id, str) or not item_id:
                report.problems.append(f"{half}.yaml: an item has no id: {item!r}")
                continue
            if item_id in seen:
                where = "both halves" if seen[item_id] != half else f"{half}.yaml twice"
                report.problems.append(f"item {item_id!r} appears in {where}")
            seen[item_id] = half
            scene = item.get("scene")
            if scene not in scenes:
                scenes[scene] = None
                try:
                    scenario = LoadScenario(filename=root / str(scene))
                except ScenarioError as e:
                    report.problems.append(f"item {item_id!r}.scene: {e}")
                else:
                    scenes[scene] = {o.name for o in scenario.objects}
                    report.problems += [f"{scene}: {p}" for p in scene_problems(scenario)]
                    if is_cluttered(scenario):
                        report.cluttered.add(scene)
            if scenes[scene] is None:
                continue
            report.scenes[half].add(scene)
            report.problems += item_problems(item, scenes[scene])
    return report


def main() -> int:
    report = check()
    for problem in report.problems:
        print(problem)
    for half in HALVES:
        used = report.scenes.get(half, set())
        print(
            f"{half}: {report.items.get(half, 0)} items over {len(used)} scenes "
            f"({len(used & report.cluttered)} cluttered)"
        )
    count = len(report.problems)
    print("check_items: ok" if not count else f"check_items: {count} problems")
    return 1 if report.problems else 0


if __name__ == "__main__":
    sys.exit(main())
