"""Scoring the grounding on a hand-written evaluation set (benchmarks/language_eval/).

An item is a command said in a scene, with the fields a person expects (see
benchmarks/language_eval/README.md for the format):

    items = load_items("benchmarks/language_eval/dev.yaml")
    scores = score_items(Grounder.load(), items)
    scores.summary()            # fully right, flagged among wrong, calibration error, ...

An item is *fully right* when the robot would do what the person meant: for an item that expects
``understood: false`` or ``ambiguous: true``, the result is not acted on (``understood`` false or
``ambiguous`` true; an expected ``ambiguous`` must come back ambiguous); for any other item, the
result is understood, not ambiguous, and every expected field matches. The *reading* of an item is
right when its fields match whatever the flags say; the result's ``probability`` claims to be the
chance of that, which is what the calibration error measures.

Directions and left/right/front/behind relations are compared in the robot's frame (the set's
convention): a result in the speaker's frame is turned into the robot's before comparing, and a
move towards or away from the speaker ("toward_speaker") is named by the robot-frame axis nearest to
its line from the gripper (README: forward = +x = towards the speaker), one towards the robot's body
("toward_robot") is "back". A
command of several clauses is read as one task: its command and object are the first clause's,
its place (reference, relation, perspective, distance) the last clause's that names one ("pick up
the cup and put it on the book": pick_up, cup, book, on), and it is negated when any of its clauses
is ("put it on the plate, not in the bowl").
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import yaml

from dgg_drake.world import World

COMPARED_FIELDS = (
    "command",
    "object",
    "reference",
    "relation",
    "negated",
    "direction",
    "distance_m",
    "speed",
    "orientation",
    "avoid",
)
DISTANCE_TOLERANCE = (0.01, 0.1)
"""A distance matches within max(1 cm, 10%)."""
_ROBOT_FRAME_DIRECTIONS = {"forward": (1.0, 0.0), "back": (-1.0, 0.0), "left": (0.0, 1.0), "right": (0.0, -1.0)}
_RELATION_DIRECTION = {"in_front_of": "forward", "behind": "back", "left_of": "left", "right_of": "right"}
_DIRECTION_RELATION = {v: k for k, v in _RELATION_DIRECTION.items()}


@dataclass(frozen=True)
class EvalItem:
    """One command of the evaluation set.

    Attributes:
        id: Unique name of the item.
        scene: Path of its scene (a scenario YAML file).
        text: What is said.
        expect: The expected fields (only those given are compared).
        context: Earlier lines of the same conversation, said in order before `text`.
        holding: The object in the gripper when it is said, or None.
        voice, tags: How it is said and what it exercises (for the breakdowns).
    """

    id: str
    scene: Path
    text: str
    expect: dict
    context: tuple[str, ...] = ()
    holding: str | None = None
    voice: str = ""
    tags: tuple[str, ...] = ()


@dataclass
class ItemScore:
    """How one item came out."""

    item: EvalItem
    result: object  # GroundingResult
    reading_right: bool
    fully_right: bool
    flagged: bool
    mismatches: tuple[str, ...]


@dataclass
class Scores:
    """Scores of a set of items, with the summaries the benchmark prints."""

    items: list[ItemScore] = field(default_factory=list)

    def summary(self, bins: int = 10) -> dict:
        n = len(self.items)
        right = np.array([s.fully_right for s in self.items], dtype=bool)
        flagged = np.array([s.flagged for s in self.items], dtype=bool)
        wrong = ~right
        probability = np.array([float(s.result.probability) for s in self.items])
        reading = np.array([s.reading_right for s in self.items], dtype=float)
        return {
            "count": n,
            "fully_right": float(right.mean()) if n else float("nan"),
            "wrong": int(wrong.sum()),
            "flagged_among_wrong": float(flagged[wrong].mean()) if wrong.any() else float("nan"),
            "expected_calibration_error": expected_calibration_error(probability, reading, bins),
            "calibrated_ece": calibrated_ece(probability, bins),
            "median_ms": float(np.median([s.result.dgg_ms for s in self.items])) if n else float("nan"),
            "p99_ms": float(np.percentile([s.result.dgg_ms for s in self.items], 99)) if n else float("nan"),
        }

    def by(self, key) -> dict[str, tuple[int, float]]:
        """{group: (count, fully-right fraction)} for `key(item) -> iterable of group names`."""
        groups: dict[str, list[bool]] = {}
        for s in self.items:
            for name in key(s.item):
                groups.setdefault(name, []).append(s.fully_right)
        return {name: (len(v), float(np.mean(v))) for name, v in sorted(groups.items())}

    def reliability(self, bins: int = 10) -> list[tuple[float, float, float, int]]:
        """(bin low, bin high, fraction of readings right, count) per non-empty probability bin."""
        probability = np.array([float(s.result.probability) for s in self.items])
        reading = np.array([s.reading_right for s in self.items], dtype=float)
        rows = []
        edges = np.linspace(0.0, 1.0, bins + 1)
        index = np.clip(np.digitize(probability, edges[1:-1]), 0, bins - 1)
        for b in range(bins):
            members = index == b
            if members.any():
                rows.append((float(edges[b]), float(edges[b + 1]), float(reading[members].mean()), int(members.sum())))
        return rows


def expected_calibration_error(probability: np.ndarray, outcome: np.ndarray, bins: int = 10) -> float:
    """Expected calibration error: sum over equal-width probability bins of |mean p - mean outcome|,
    weighted by the bin's share of the items.

    >>> round(expected_calibration_error(np.array([0.9, 0.9, 0.1, 0.1]), np.array([1, 1, 0, 0])), 3)
    0.1
    """
    probability = np.asarray(probability, dtype=float)
    outcome = np.asarray(outcome, dtype=float)
    if len(probability) == 0:
        return float("nan")
    edges = np.linspace(0.0, 1.0, bins + 1)
    index = np.clip(np.digitize(probability, edges[1:-1]), 0, bins - 1)
    error = 0.0
    for b in range(bins):
        members = index == b
        if members.any():
            error += members.mean() * abs(probability[members].mean() - outcome[members].mean())
    return float(error)


def calibrated_ece(probability: np.ndarray, bins: int = 10, draws: int = 2000, seed: int = 0) -> tuple[float, float]:
    """(mean, 90th percentile) of the ECE that a perfectly calibrated predictor giving these same
    probabilities would show on this many items: the outcomes drawn as Bernoulli(p), `draws` times.

    The ECE of a finite set is not zero even when every probability is right; this is the floor
    below which a measured ECE says nothing (for 205 dev items it is about 0.05).

    >>> mean, p90 = calibrated_ece(np.full(10_000, 0.5))
    >>> mean < 0.01
    True
    """
    probability = np.asarray(probability, dtype=float)
    if len(probability) == 0:
        return float("nan"), float("nan")
    rng = np.random.default_rng(seed)
    errors = [
        expected_calibration_error(probability, rng.random(len(probability)) < probability, bins) for _ in range(draws)
    ]
    return float(np.mean(errors)), float(np.percentile(errors, 90))


def load_items(path: str | Path) -> list[EvalItem]:
    """The items of one evaluation file (`items:` list); scene paths are relative to the file."""
    path = Path(path)
    data = yaml.safe_load(path.read_text(encoding="utf-8"))
    if not isinstance(data, dict) or not isinstance(data.get("items"), list):
        raise ValueError(f"{path}: expected a mapping with an 'items' list")
    items = []
    for index, raw in enumerate(data["items"]):
        if not isinstance(raw, dict) or not isinstance(raw.get("text"), str) or "scene" not in raw:
            raise ValueError(f"{path}: items[{index}] needs a 'text' string and a 'scene'")
        items.append(
            EvalItem(
                id=str(raw.get("id", index)),
                scene=(path.parent / str(raw["scene"])).resolve(),
                text=raw["text"],
                expect=dict(raw.get("expect") or {}),
                context=tuple(raw.get("context") or ()),
                holding=raw.get("holding"),
                voice=str(raw.get("voice") or ""),
                tags=tuple(raw.get("tags") or ()),
            )
        )
    return items


def scene_world(scene: Path, cache: dict) -> World:
    """The scene's initial World, the gripper where the initial joint positions put it (cached)."""
    if scene not in cache:
        from dgg_drake.grounding.commands import scenario_world  # noqa: PLC0415

        cache[scene] = scenario_world(str(scene))
    return cache[scene]


def ground_item(grounder, item: EvalItem, world: World):
    """The result of the item's last line, after its context lines were said in order."""
    from dgg_drake.grounding.commands import ground_conversation  # noqa: PLC0415

    return ground_conversation(grounder, world, [*item.context, item.text], holding=item.holding)[-1]


def score_items(grounder, items: list[EvalItem]) -> Scores:
    """Grounds every item and compares it with its expectation."""
    worlds: dict = {}
    scores = Scores()
    for item in items:
        world = scene_world(item.scene, worlds)
        result = ground_item(grounder, item, world)
        scores.items.append(score_result(item, result, world))
    return scores


def score_result(item: EvalItem, result, world: World) -> ItemScore:
    expect = item.expect
    acted_on = bool(result.understood) and not bool(result.ambiguous)
    flagged = not acted_on
    if expect.get("ambiguous"):
        return ItemScore(
            item, result, False, bool(result.ambiguous), flagged, () if result.ambiguous else ("ambiguous",)
        )
    if expect.get("understood", True) is False:
        return ItemScore(item, result, False, flagged, flagged, () if flagged else ("understood",))
    mismatches = tuple(
        name for name in COMPARED_FIELDS if name in expect and not _field_matches(name, expect, result, world)
    )
    reading_right = not mismatches
    return ItemScore(
        item,
        result,
        reading_right,
        reading_right and acted_on,
        flagged,
        mismatches if acted_on else (*mismatches, "not acted on"),
    )


PLACE_FIELDS = ("reference", "relation", "perspective", "distance_m")


def task_view(result):
    """The result as one task: the first clause's fields, with the place of the last clause that
    names one (see the module docstring)."""
    placing = [c for c in getattr(result, "clauses", ()) if c.reference is not None or c.relation is not None]
    if not placing or result.reference is not None or result.relation is not None:
        return result
    last = placing[-1]

    class _View:
        def __getattr__(self, name):
            return getattr(last if name in PLACE_FIELDS else result, name)

    return _View()


def _field_matches(name: str, expect: dict, result, world: World) -> bool:
    result = task_view(result)
    wanted = expect[name]
    if name == "avoid":
        return set(wanted or ()) <= set(result.avoid)
    if name == "distance_m":
        got = result.distance_m
        if wanted is None or got is None:
            return wanted is None and got is None
        return abs(float(got) - float(wanted)) <= max(DISTANCE_TOLERANCE[0], DISTANCE_TOLERANCE[1] * abs(float(wanted)))
    if name == "negated":
        # "the person says not to do something" (README): in any clause of the task ("put it on
        # the plate, not in the bowl" is a place with a negated one beside it).
        said_not = bool(result.negated) or any(c.negated for c in getattr(result, "clauses", ()) if c.command)
        return said_not == bool(wanted)
    if name == "direction":
        return _in_robot_frame(_agent_axis(result.direction, world), result.perspective, world) == wanted
    if name == "relation" and wanted in _RELATION_DIRECTION:
        if result.relation not in _RELATION_DIRECTION:
            return False
        wanted_direction = _RELATION_DIRECTION[wanted]
        if expect.get("perspective") == "speaker":
            wanted_direction = _in_robot_frame(wanted_direction, "speaker", world)
        return _in_robot_frame(_RELATION_DIRECTION[result.relation], result.perspective, world) == wanted_direction
    return getattr(result, name, None) == wanted


def _agent_axis(direction: str | None, world: World) -> str | None:
    """ "toward_speaker" / "away_from_speaker" as the robot-frame axis ("forward", ...) nearest to
    the horizontal line from the gripper to the speaker (or away from them); "toward_robot" (towards
    the robot's body) as "back" and "away_from_robot" as "forward"; other directions as they are."""
    if direction in ("toward_robot", "away_from_robot"):  # "towards yourself": the robot's back
        return "back" if direction == "toward_robot" else "forward"
    if direction not in ("toward_speaker", "away_from_speaker"):
        return direction
    line_W = (world.speaker_position - world.robot.gripper_position) * (1.0 if direction == "toward_speaker" else -1.0)
    in_base = world.robot.X_WB.rotation().matrix().T @ line_W
    return max(_ROBOT_FRAME_DIRECTIONS, key=lambda d: float(np.dot(in_base[:2], _ROBOT_FRAME_DIRECTIONS[d])))


def _in_robot_frame(direction: str | None, perspective: str, world: World) -> str | None:
    """A horizontal direction said in `perspective`'s frame, named in the robot base's frame."""
    if direction not in _ROBOT_FRAME_DIRECTIONS or perspective != "speaker":
        return direction
    R_WS = world.X_WS.rotation().matrix()
    R_WB = world.robot.X_WB.rotation().matrix()
    local = np.array([*_ROBOT_FRAME_DIRECTIONS[direction], 0.0])
    in_base = R_WB.T @ (R_WS @ local)
    best = max(_ROBOT_FRAME_DIRECTIONS, key=lambda d: float(np.dot(in_base[:2], _ROBOT_FRAME_DIRECTIONS[d])))
    return best
