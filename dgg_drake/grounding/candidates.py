"""The candidate groundings of each node kind in a Scene (what a phrase could mean here).

`np_candidates(scene)` lists what a noun phrase can mean (every object, groups, clusters, agents,
"there", table regions); `sel_anchor_candidates`, `pp_candidates` and `dist_candidates` those of a
selector's anchor, a prepositional phrase and a distance; the *_CANDIDATES tuples are the fixed
candidates of the other kinds (verb, negation, adjective, noun, modifier, free selector).
"""

from __future__ import annotations

import functools

from dgg_drake.grounding import lexicon
from dgg_drake.grounding.groundings import (
    LEVEL_KINDS,
    SIZE_KINDS,
    Agent,
    Amount,
    Category,
    Colour,
    Command,
    Direction,
    Distance,
    Grounding,
    Location,
    Negation,
    NoGrounding,
    ObjectGrounding,
    ObjectSet,
    Orientation,
    Region,
    Select,
    Speed,
)
from dgg_drake.grounding.scene import Scene
from dgg_drake.grounding.scene_geometry import REGION_RELATIONS, rows, spatial_clusters
from dgg_drake.grounding.stacks import stacks


def np_candidates(scene: Scene) -> list[Grounding]:
    """What a noun phrase can mean in this scene: every object, the groups of >= 2 objects that
    share a colour and/or category (and all movable objects), the clusters of one colour that
    stand together, the rows and the stacks, the two agents, "there", and the table regions."""
    out: list[Grounding] = [ObjectGrounding(n) for n in scene.names]
    groups: dict[tuple, list[str]] = {}
    movable_names = [n for n, m in zip(scene.names, scene.movable) if m]
    for name, colour, category, movable in zip(scene.names, scene.colors, scene.categories, scene.movable):
        if not movable:
            continue
        base = "block" if category == "cube" else ("cup" if category == "mug" else category)
        for key in (("colour", colour), ("category", base), ("both", colour, base)):
            groups.setdefault(key, []).append(name)
    seen = set()
    for names in groups.values():
        key = tuple(names)
        if len(names) >= 2 and key not in seen:
            seen.add(key)
            out.append(ObjectSet(key))
    if len(movable_names) >= 2 and tuple(movable_names) not in seen:
        seen.add(tuple(movable_names))
        out.append(ObjectSet(tuple(movable_names)))
    for group in spatial_clusters(scene) + rows(scene) + stacks(scene):
        key = tuple(scene.names[i] for i in group)
        if key not in seen:
            seen.add(key)
            out.append(ObjectSet(key))
    out += [Agent("robot"), Agent("speaker"), Location("there")]
    out += list(REGIONS)
    return out


RANKS = (1, 2, 3, 4, 5)
"""Ordinals a selector can count from a side ("the fifth block from my right")."""
NTH_DISTANCE = (1, 2, 3)
"""n of "the (second / third) closest", "the (second) biggest"."""
REGION_NAMES = ("edge", "corner", "centre", *lexicon.SIDES)
REGIONS = (
    tuple(Region(name) for name in ("edge", "corner", "centre"))
    + tuple(Region(side, p) for side in lexicon.SIDES for p in lexicon.PERSPECTIVES)
    + tuple(Region("corner", p, side) for side in lexicon.SIDES for p in lexicon.PERSPECTIVES)
    + tuple(
        Region("corner", p, f"{near_or_far}_{across}")
        for near_or_far in ("front", "back")
        for across in ("left", "right")
        for p in lexicon.PERSPECTIVES
    )
)
"""The table regions a noun phrase can mean ("the edge", "the back", "your left side", "the corner
on my right", "the back left corner": the one corner where those two sides meet)."""

VP_CANDIDATES = tuple(Command(k) for k in lexicon.COMMANDS)
NEG_CANDIDATES = (Negation(True), Negation(False))
ADJ_CANDIDATES = tuple(Colour(c) for c in lexicon.COLORS) + (Colour(None),)
NEGATED_ADJ_CANDIDATES = tuple(Colour(c, negated=True) for c in lexicon.COLORS)
"""Offered to an adjective phrase with a negation or a disjunction in it ("that isn't red", "or blue")."""
NOUN_CANDIDATES = (
    tuple(Category(c) for c in lexicon.CATEGORIES)
    + (Category("generic"), Category("group"), Category("row"), Category("stack"))
    + tuple(Category(f"region_{r}") for r in REGION_NAMES)
)
MOD_CANDIDATES = (
    tuple(Direction(d, p) for d in ("left", "right", "forward", "back") for p in lexicon.PERSPECTIVES)
    + (Direction("up"), Direction("down"))
    + tuple(Speed(s) for s in lexicon.SPEEDS)
    + tuple(Orientation(o) for o in lexicon.ORIENTATIONS)
    + (NoGrounding(),)
)
SEL_FREE_CANDIDATES = (
    tuple(Select("rank", n, side, p) for n in RANKS for side in lexicon.SIDES for p in lexicon.PERSPECTIVES)
    + tuple(
        Select(kind, n, anchor=a)
        for kind in ("nearest", "farthest")
        for n in NTH_DISTANCE
        for a in ("robot", "speaker")
    )
    + tuple(Select(kind, n) for kind in SIZE_KINDS for n in NTH_DISTANCE)
    + tuple(Select(kind, n) for kind in LEVEL_KINDS for n in NTH_DISTANCE)
    + (Select("middle"), Select("only"), Select("alone"))
)
PERSPECTIVE_RELATIONS = frozenset({"left_of", "right_of", "in_front_of", "behind"})
PP_RELATIONS = tuple(r for r in lexicon.RELATIONS)


def sel_anchor_candidates(anchors: list[Grounding], allowed=None) -> tuple[list[Select], list[int]]:
    """Select candidates bound to an anchor noun phrase ("closest to the cup", "second nearest to
    you", "farthest from the edge"): (values, index of each one's anchor candidate)."""
    values, bound = [], []
    for index in range(len(anchors)) if allowed is None else allowed:
        g = anchors[index]
        if isinstance(g, Agent):
            anchor = g.role
        elif isinstance(g, ObjectGrounding):
            anchor = g.name
        elif isinstance(g, Region):
            anchor = g.key()
        else:
            continue
        for kind in ("nearest", "farthest"):
            for n in NTH_DISTANCE:
                values.append(Select(kind, n, anchor=anchor))
                bound.append(int(index))
    return values, bound


def pp_candidates(
    landmarks: list[Grounding], relations=PP_RELATIONS, allowed=None, negations=(False,)
) -> tuple[list[Location], list[int]]:
    """Location candidates bound to the PP's noun phrase: (values, index of each one's landmark).

    negations: (False,) or (False, True) when the phrase has a negation word ("that isn't near").
    """
    indices = tuple(range(len(landmarks)) if allowed is None else (int(i) for i in allowed))
    values, bound = _pp_candidates(tuple(landmarks[i] for i in indices), tuple(relations), tuple(negations))
    return list(values), [indices[b] for b in bound]


@functools.lru_cache(maxsize=4096)
def _pp_candidates(landmarks: tuple, relations: tuple, negations: tuple) -> tuple[tuple, tuple]:
    """pp_candidates over the given landmarks, each bound to its position in `landmarks` (cached:
    the same landmarks and relations come back in every command about a scene)."""
    values, bound = [], []
    for index, g in enumerate(landmarks):
        if isinstance(g, Location):
            continue  # "on there" -- no relation to a location
        for r in relations:
            if r in ("between", "member_of", "surrounded_by") and not isinstance(g, ObjectSet):
                continue
            if isinstance(g, Region) and r not in REGION_RELATIONS and r != "away_from":
                continue
            if r in PERSPECTIVE_RELATIONS and not isinstance(g, (Agent, Region)):
                options = [Location(r, g, p, negated) for p in lexicon.PERSPECTIVES for negated in negations]
            else:
                options = [Location(r, g, negated=negated) for negated in negations]
            values += options
            bound += [index] * len(options)
    return tuple(values), tuple(bound)


def dist_candidates(value: float | None) -> list[Grounding]:
    out: list[Grounding] = [Amount("little"), Amount("lot")]
    if value is not None:
        out.insert(0, Distance(float(value)))
    return out
