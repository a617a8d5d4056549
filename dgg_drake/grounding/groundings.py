"""Grounding values gamma (what a phrase means in the scene) and their candidates from E.

Every grounding is a small frozen dataclass. `tokens()` gives the attribute tokens the features pair
with words ("command=pick_up", "colour=red", "side=right", ...); `label()` a short readable form.

Object-like groundings (what a noun phrase can mean): `ObjectGrounding` (one scene object),
`ObjectSet` (several), `Agent` ("you" = the robot, "me" = the speaker) and `Location("there")`
(the place the robot is putting something now). A prepositional phrase grounds to
`Location(relation, landmark)`, whose landmark is the grounding of its noun phrase.

Frames and perspective: "your left" is the robot's left, i.e. +y of the robot base frame B;
"my left" is the speaker's left, +y of the speaker frame S (the speaker faces +x). When a command
names no perspective the robot's frame is used (the candidate with perspective "robot" is then
the one the features favour, as the training data say). "front" as seen from a viewer is the side
nearer the viewer.

`Scene` is the environment E reduced to arrays (positions, sizes, colours, the robot base and
speaker frames, the gripper) with the geometric scores the features need, computed once per World.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from dgg_drake.grounding import lexicon
from dgg_drake.world import World


# ------------------------------------------------------------------------------------ values
@dataclass(frozen=True)
class Grounding:
    """Base class of grounding values."""

    def tokens(self) -> tuple[str, ...]:
        return ()

    def label(self) -> str:
        return type(self).__name__


@dataclass(frozen=True)
class NoGrounding(Grounding):
    """The phrase carries no grounding of its node's type (e.g. "big" under ADJ, a filler word)."""

    def tokens(self):
        return ("none",)

    def label(self):
        return "None"


@dataclass(frozen=True)
class Command(Grounding):
    """What to do: one of lexicon.COMMANDS."""

    kind: str

    def tokens(self):
        return (f"command={self.kind}",)

    def label(self):
        return f"Command({self.kind})"


@dataclass(frozen=True)
class Negation(Grounding):
    """Whether the verb phrase below is negated ("don't put it there")."""

    negated: bool = True

    def tokens(self):
        return ("negated=yes",) if self.negated else ("negated=no",)

    def label(self):
        return "Negation" if self.negated else "NoNegation"


@dataclass(frozen=True)
class ObjectGrounding(Grounding):
    """One object of the scene, by its scenario name."""

    name: str

    def label(self):
        return f"Object({self.name})"


@dataclass(frozen=True)
class ObjectSet(Grounding):
    """Several objects ("the blue objects", "the two blue ones"), names in scene order."""

    names: tuple[str, ...]

    def label(self):
        return "{" + ", ".join(self.names) + "}"


@dataclass(frozen=True)
class Agent(Grounding):
    """A person in the conversation: "robot" ("you") or "speaker" ("me")."""

    role: str

    def label(self):
        return f"Agent({self.role})"


@dataclass(frozen=True)
class Colour(Grounding):
    colour: str | None

    def tokens(self):
        return (f"colour={self.colour}",) if self.colour else ("colour=none",)

    def label(self):
        return f"Color({self.colour})"


@dataclass(frozen=True)
class Category(Grounding):
    """An object category, or "generic" for object/thing/one."""

    category: str

    def tokens(self):
        return (f"category={self.category}",)

    def label(self):
        return f"Category({self.category})"


@dataclass(frozen=True)
class Select(Grounding):
    """Which of the matching objects: the paper's Select(nearest) and friends.

    Attributes:
        kind: "rank" (n-th from a side; leftmost is rank 1 from the left), "nearest", "farthest",
            "middle" (along left-right), "only".
        n: For rank: 1, 2, 3, 4.
        side: For rank: left, right, front, back.
        perspective: For rank: "robot" or "speaker" (whose left/right/front).
        anchor: For nearest/farthest: "robot", "speaker", or an object name.
    """

    kind: str
    n: int = 0
    side: str = ""
    perspective: str = ""
    anchor: str = ""

    def tokens(self):
        out = [f"kind={self.kind}"]
        if self.kind == "rank":
            out += [f"n={self.n}", f"side={self.side}", f"persp={self.perspective}"]
        elif self.kind in ("nearest", "farthest"):
            out.append(f"anchor={self.anchor}" if self.anchor in ("robot", "speaker") else "anchor=object")
            if self.anchor in ("robot", "speaker"):
                out.append(f"persp={self.anchor}")
        return tuple(out)

    def label(self):
        if self.kind == "rank":
            return f"Select(rank {self.n} from {self.side}, {self.perspective})"
        if self.kind in ("nearest", "farthest"):
            return f"Select({self.kind} to {self.anchor})"
        return f"Select({self.kind})"


@dataclass(frozen=True)
class Location(Grounding):
    """A place relative to a landmark ("on the table", "left of the red block"), or "there".

    Attributes:
        relation: One of lexicon.RELATIONS, or "there" (the place the robot is heading for now).
        landmark: The landmark's grounding (ObjectGrounding, ObjectSet, Agent) or None for "there".
        perspective: For left_of/right_of/in_front_of/behind: whose view ("robot" or "speaker").
    """

    relation: str
    landmark: Grounding | None = None
    perspective: str = ""

    def tokens(self):
        out = [f"relation={self.relation}"]
        if self.perspective:
            out.append(f"persp={self.perspective}")
        return tuple(out)

    def label(self):
        landmark = self.landmark.label() if self.landmark is not None else ""
        persp = f", {self.perspective}" if self.perspective else ""
        return f"Location({self.relation}{', ' + landmark if landmark else ''}{persp})"


@dataclass(frozen=True)
class Direction(Grounding):
    """A direction of motion; left/right/forward/back are in the robot's or the speaker's frame."""

    direction: str
    perspective: str = "robot"

    def tokens(self):
        out = [f"direction={self.direction}"]
        if self.direction in ("left", "right", "forward", "back"):
            out.append(f"persp={self.perspective}")
        return tuple(out)

    def label(self):
        return f"Direction({self.direction}, {self.perspective})"


@dataclass(frozen=True)
class Speed(Grounding):
    speed: str

    def tokens(self):
        return (f"speed={self.speed}",)

    def label(self):
        return f"Speed({self.speed})"


@dataclass(frozen=True)
class Orientation(Grounding):
    orientation: str

    def tokens(self):
        return (f"orientation={self.orientation}",)

    def label(self):
        return f"Orientation({self.orientation})"


@dataclass(frozen=True)
class Amount(Grounding):
    """A vague distance: "a little" or "a lot"."""

    amount: str

    def tokens(self):
        return (f"amount={self.amount}",)

    def label(self):
        return f"Amount({self.amount})"


@dataclass(frozen=True)
class Distance(Grounding):
    """A said distance [m]."""

    metres: float

    def tokens(self):
        return ("distance",)

    def label(self):
        return f"Distance({self.metres:.3g} m)"


# ------------------------------------------------------------------------------------ scene
def _rotation_yaw(R: np.ndarray) -> np.ndarray:
    """Horizontal part of a frame: the 2x2 rotation of its x axis projected on the floor."""
    x = R[:2, 0]
    norm = np.linalg.norm(x)
    x = x / norm if norm > 1e-9 else np.array([1.0, 0.0])
    return np.array([[x[0], -x[1]], [x[1], x[0]]])


@dataclass
class Scene:
    """The environment E as arrays, with cached geometry (one per World; treat as read-only).

    Attributes:
        names: Object names, in scene order; N = len(names).
        positions: (N, 3) box centres in W [m].
        sizes: (N, 3) box extents [m].
        yaw_rotations: (N, 2, 2) horizontal rotation of each box.
        colors, categories: per object.
        movable: (N,) bool: not a table or a person.
        held: index of the held object or -1.
        previous: index of the object of the previous command/clause ("that one") or -1.
        previous_reference: index of the previous command's landmark or -1.
        p_WB, R_WB2: robot base position (3,) and horizontal rotation (2, 2).
        p_WS, R_WS2: speaker position and horizontal rotation.
        p_WG, v_WG: gripper position (3,) and translational velocity (3,).
    """

    names: tuple[str, ...]
    positions: np.ndarray
    sizes: np.ndarray
    yaw_rotations: np.ndarray
    colors: tuple[str, ...]
    categories: tuple[str, ...]
    movable: np.ndarray
    held: int
    previous: int
    previous_reference: int
    p_WB: np.ndarray
    R_WB2: np.ndarray
    p_WS: np.ndarray
    R_WS2: np.ndarray
    p_WG: np.ndarray
    v_WG: np.ndarray
    _cache: dict = field(default_factory=dict, repr=False)

    @staticmethod
    def from_world(world: World, previous_object: str | None = None, previous_reference: str | None = None,
                   holding: str | None = None) -> "Scene":
        """Arrays of `world`; `holding` overrides world.robot.holding (e.g. after a "pick up" clause)."""
        objects = world.objects
        names = tuple(o.name for o in objects)
        index = {n: i for i, n in enumerate(names)}
        positions = np.array([o.position for o in objects], dtype=float).reshape(-1, 3)
        sizes = np.array([np.asarray(o.size, dtype=float) for o in objects]).reshape(-1, 3)
        yaws = np.array([_rotation_yaw(o.X_WO.rotation().matrix()) for o in objects]).reshape(-1, 2, 2)
        colors = tuple(("gray" if o.color == "grey" else o.color) for o in objects)
        categories = tuple(o.category for o in objects)
        movable = np.array([c not in lexicon.FIXED_CATEGORIES for c in categories], dtype=bool)
        held_name = holding if holding is not None else world.robot.holding
        X_WB, X_WS = world.robot.X_WB, world.X_WS
        return Scene(
            names=names,
            positions=positions,
            sizes=sizes,
            yaw_rotations=yaws,
            colors=colors,
            categories=categories,
            movable=movable,
            held=index.get(held_name, -1) if held_name else -1,
            previous=index.get(previous_object, -1) if previous_object else -1,
            previous_reference=index.get(previous_reference, -1) if previous_reference else -1,
            p_WB=np.asarray(X_WB.translation(), dtype=float),
            R_WB2=_rotation_yaw(X_WB.rotation().matrix()),
            p_WS=np.asarray(X_WS.translation(), dtype=float),
            R_WS2=_rotation_yaw(X_WS.rotation().matrix()),
            p_WG=np.asarray(world.robot.X_WG.translation(), dtype=float),
            v_WG=np.asarray(world.robot.V_WG, dtype=float)[3:6],
        )

    @property
    def count(self) -> int:
        return len(self.names)

    def index(self, name: str) -> int:
        return self.names.index(name)

    # -- frames ------------------------------------------------------------------------------
    def frame_of(self, perspective: str) -> tuple[np.ndarray, np.ndarray]:
        """(origin (3,), horizontal rotation (2, 2)) of the robot base or the speaker."""
        if perspective == "speaker":
            return self.p_WS, self.R_WS2
        return self.p_WB, self.R_WB2

    def horizontal_in(self, perspective: str) -> np.ndarray:
        """(N, 2) object centres in the viewer's horizontal frame (x ahead, y to their left) [m]."""
        key = ("horizontal", perspective)
        if key not in self._cache:
            origin, R = self.frame_of(perspective)
            self._cache[key] = (self.positions[:, :2] - origin[:2]) @ R
        return self._cache[key]

    # -- attribute matrices -------------------------------------------------------------------
    def colour_equal(self) -> np.ndarray:
        if "colour_equal" not in self._cache:
            c = np.array(self.colors)
            self._cache["colour_equal"] = c[:, None] == c[None, :]
        return self._cache["colour_equal"]

    def category_compatible(self) -> np.ndarray:
        if "category_compatible" not in self._cache:
            n = self.count
            m = np.zeros((n, n), dtype=bool)
            for i in range(n):
                for j in range(n):
                    a, b = self.categories[i], self.categories[j]
                    m[i, j] = a == b or b in lexicon.COMPATIBLE_CATEGORIES.get(a, ())
            self._cache["category_compatible"] = m
        return self._cache["category_compatible"]

    def comparison_sets(self, by_colour: bool, by_category: bool) -> np.ndarray:
        """(N, N) bool: row k = the objects a description of k also fits (k included).

        "The second green block from your right" ranks k among the green blocks: the objects
        sharing k's colour (if the phrase names a colour) and category (if it names one). Fixed
        objects and the held object take part only in comparisons among themselves.
        """
        key = ("comparison", by_colour, by_category)
        if key not in self._cache:
            n = self.count
            m = np.ones((n, n), dtype=bool)
            if by_colour:
                m &= self.colour_equal()
            if by_category:
                m &= self.category_compatible()
            same_kind = self.movable[:, None] == self.movable[None, :]
            m &= same_kind
            if self.held >= 0:
                m[:, self.held] = False
                m[self.held, :] = False
            m[np.arange(n), np.arange(n)] = True
            self._cache[key] = m
        return self._cache[key]

    def gripper_approach(self) -> np.ndarray:
        """(N,) how much the gripper is heading for each object, in [0, 1] (1 = straight at it).

        Combines the direction of the gripper's velocity with nearness, so a still gripper
        "approaches" the object nearest to it. Used for "that one".
        """
        if "approach" not in self._cache:
            d = self.positions - self.p_WG
            dist = np.linalg.norm(d, axis=1) + 1e-9
            speed = np.linalg.norm(self.v_WG)
            nearness = np.exp(-dist / 0.3)
            if speed > 1e-3:
                cos = (d @ self.v_WG) / (dist * speed)
                score = 0.5 * np.clip(cos, 0, 1) + 0.5 * nearness
            else:
                score = nearness
            score = np.where(self.movable, score, 0.0)
            if self.held >= 0:
                score[self.held] = 0.0
            self._cache["approach"] = score
        return self._cache["approach"]

    def agent_position(self, role: str) -> np.ndarray:
        return self.p_WS if role == "speaker" else self.p_WB

    def distances_to(self, point: np.ndarray) -> np.ndarray:
        """(N,) horizontal distance of each object centre to `point` [m]."""
        return np.linalg.norm(self.positions[:, :2] - np.asarray(point)[:2], axis=1)

    def there_index(self) -> int:
        """The object "there" most likely means: the previous landmark if it was not the table,
        else the object below / nearest the gripper horizontally (not held, not fixed); -1 if none
        is within 0.4 m."""
        if self.previous_reference >= 0 and self.categories[self.previous_reference] != "table":
            return self.previous_reference
        d = self.distances_to(self.p_WG)
        d = np.where(self.movable, d, np.inf)
        if self.held >= 0:
            d[self.held] = np.inf
        if d.size == 0 or not np.isfinite(d.min()) or d.min() > 0.4:
            return -1
        return int(np.argmin(d))


# ------------------------------------------------------------------------------------ geometry
def _sigmoid(x):
    return 1.0 / (1.0 + np.exp(-x))


def relation_scores(scene: Scene, relation: str, landmark: Grounding, perspective: str = "robot") -> np.ndarray:
    """(N,) how well each object stands in `relation` to `landmark`, in [0, 1].

    Geometry (W frame, horizontal distances unless stated): near = exp(-gap / 0.15 m) with gap
    the distance between box edges; on = inside the landmark's footprint and bottom at its top;
    left_of/right_of/in_front_of/behind use the viewer's frame (`perspective`) and fade with
    distance; relative to an Agent they are in that agent's own frame ("in front of you" = along
    the robot's +x). between = close to the segment joining the two landmark objects nearest to k.
    """
    key = ("relation", relation, landmark, perspective)
    cache = scene._cache
    if key in cache:
        return cache[key]
    n = scene.count
    P = scene.positions
    half = 0.5 * scene.sizes
    score = np.zeros(n)
    if isinstance(landmark, ObjectGrounding) and landmark.name in scene.names:
        j = scene.index(landmark.name)
        score = _object_relation(scene, relation, j, perspective)
        score[j] = 0.0
    elif isinstance(landmark, ObjectSet):
        members = [scene.index(m) for m in landmark.names if m in scene.names]
        if relation == "member_of":
            score[members] = 1.0
        elif relation == "between" and len(members) >= 2:
            score = _between(scene, members)
        elif members:
            per = np.array([_object_relation(scene, relation, j, perspective) for j in members])
            score = per.max(axis=0)
            score[members] = 0.0
    elif isinstance(landmark, Agent):
        origin, R = scene.frame_of(landmark.role)
        local = (P[:, :2] - origin[:2]) @ R
        dist = np.linalg.norm(local, axis=1)
        x, y = local[:, 0], local[:, 1]
        if relation == "in_front_of":
            score = _sigmoid(x / 0.05) * np.exp(-np.abs(y) / 0.2) * np.exp(-np.maximum(x, 0) / 1.5)
        elif relation == "behind":
            score = _sigmoid(-x / 0.05) * np.exp(-np.abs(y) / 0.2)
        elif relation == "left_of":
            score = _sigmoid(y / 0.05) * np.exp(-dist / 1.5)
        elif relation == "right_of":
            score = _sigmoid(-y / 0.05) * np.exp(-dist / 1.5)
        elif relation in ("near", "next_to", "at", "toward"):
            score = np.exp(-dist / 0.6)
        elif relation == "away_from":
            score = 1.0 - np.exp(-dist / 0.6)
    del half
    score = np.asarray(score, dtype=float)
    cache[key] = score
    return score


def _landmark_geometry(scene: Scene, j: int) -> tuple:
    """The terms every relation to landmark object j shares, computed once per scene and landmark
    (a PP offers every relation for each landmark, so recomputing them per relation dominated
    the DGG time of commands with a relation)."""
    key = ("landmark_geometry", j)
    cached = scene._cache.get(key)
    if cached is None:
        P, S = scene.positions, scene.sizes
        d = P - P[j]
        # Landmark-frame horizontal offsets, for footprints of rotated boxes.
        local = d[:, :2] @ scene.yaw_rotations[j]
        hx, hy = 0.5 * S[j, 0], 0.5 * S[j, 1]
        outside = np.maximum(np.abs(local[:, 0]) - hx, 0) + np.maximum(np.abs(local[:, 1]) - hy, 0)
        inside = np.exp(-outside / 0.03)
        bottom = P[:, 2] - 0.5 * S[:, 2]
        top_j = P[j, 2] + 0.5 * S[j, 2]
        bottom_j = P[j, 2] - 0.5 * S[j, 2]
        radius = 0.25 * (S[:, 0] + S[:, 1])
        horizontal = np.linalg.norm(d[:, :2], axis=1)
        gap = np.maximum(horizontal - radius - 0.25 * (S[j, 0] + S[j, 1]), 0)
        near = np.exp(-gap / 0.15)
        cached = (d, outside, inside, bottom, top_j, bottom_j, near, horizontal)
        scene._cache[key] = cached
    return cached


def _object_relation(scene: Scene, relation: str, j: int, perspective: str) -> np.ndarray:
    P, S = scene.positions, scene.sizes
    d, outside, inside, bottom, top_j, bottom_j, near, horizontal = _landmark_geometry(scene, j)
    if relation in ("on",):
        return inside * np.exp(-np.abs(bottom - top_j) / 0.03)
    if relation == "in":
        return inside * _sigmoid((top_j - bottom) / 0.01) * _sigmoid((bottom - bottom_j + 0.01) / 0.01)
    if relation == "above":
        return inside * _sigmoid((bottom - top_j + 0.01) / 0.02)
    if relation == "under":
        top = P[:, 2] + 0.5 * S[:, 2]
        footprint_k = np.exp(-outside / 0.03)
        return footprint_k * _sigmoid((bottom_j - top + 0.01) / 0.02)
    if relation in ("near", "next_to", "at", "toward"):
        return near.copy()  # the caller zeroes the landmark's own entry; keep the cache intact
    if relation == "away_from":
        return 1.0 - near
    if relation in ("left_of", "right_of", "in_front_of", "behind"):
        _, R = scene.frame_of(perspective)
        v = d[:, :2] @ R  # offset in the viewer's frame: x away from the viewer, y to their left
        fade = np.exp(-horizontal / 0.5)
        if relation == "left_of":
            return _sigmoid(v[:, 1] / 0.03) * fade
        if relation == "right_of":
            return _sigmoid(-v[:, 1] / 0.03) * fade
        if relation == "in_front_of":
            return _sigmoid(-v[:, 0] / 0.03) * fade
        return _sigmoid(v[:, 0] / 0.03) * fade
    if relation == "member_of":
        out = np.zeros(scene.count)
        out[j] = 1.0
        return out
    return np.zeros(scene.count)


def _between(scene: Scene, members: list[int]) -> np.ndarray:
    P = scene.positions[:, :2]
    out = np.zeros(scene.count)
    for k in range(scene.count):
        others = [m for m in members if m != k]
        if len(others) < 2:
            continue
        dists = np.linalg.norm(P[others] - P[k], axis=1)
        a, b = (others[i] for i in np.argsort(dists)[:2])
        ab = P[b] - P[a]
        length2 = float(ab @ ab) + 1e-9
        t = float((P[k] - P[a]) @ ab) / length2
        closest = P[a] + np.clip(t, 0, 1) * ab
        off = np.linalg.norm(P[k] - closest)
        out[k] = _sigmoid((t - 0.05) / 0.05) * _sigmoid((0.95 - t) / 0.05) * np.exp(-off / 0.08)
    return out


def select_satisfaction(scene: Scene, select: Select, comparison: np.ndarray, anchor_point=None) -> tuple[np.ndarray, np.ndarray]:
    """For each object k: (satisfied (N,) bool, graded (N,) in [0, 1]) of `select` among the
    objects its description fits (`comparison`, (N, N) bool rows from Scene.comparison_sets).

    anchor_point: for nearest/farthest to an object, its position (3,); agents use their frames.
    """
    n = scene.count
    if select.kind == "only":
        size = comparison.sum(axis=1)
        return size == 1, 1.0 / np.maximum(size, 1)
    if select.kind in ("nearest", "farthest"):
        if anchor_point is None:
            anchor_point = scene.agent_position(select.anchor or "robot")
        d = scene.distances_to(anchor_point)
        value = -d if select.kind == "nearest" else d
    elif select.kind == "middle":
        value = None
    else:
        local = scene.horizontal_in(select.perspective or "robot")
        axis = {"left": local[:, 1], "right": -local[:, 1], "front": -local[:, 0], "back": local[:, 0]}
        value = axis.get(select.side, local[:, 1])
    satisfied = np.zeros(n, dtype=bool)
    graded = np.zeros(n)
    if select.kind == "middle":
        y = scene.horizontal_in("robot")[:, 1]
        for k in range(n):
            members = np.flatnonzero(comparison[k])
            order = members[np.argsort(-y[members])]
            m = len(order)
            if m >= 3:
                middle = {order[(m - 1) // 2], order[m // 2]}
                satisfied[k] = k in middle
                rank = int(np.flatnonzero(order == k)[0])
                graded[k] = np.exp(-abs(rank - (m - 1) / 2.0))
        return satisfied, graded
    target = select.n if select.kind == "rank" else 1
    for k in range(n):
        members = np.flatnonzero(comparison[k])
        rank = 1 + int(np.sum(value[members] > value[k] + 1e-9))
        satisfied[k] = rank == target and len(members) >= target
        # graded: margin (m) over the next competitor, for "nearest"-like closeness
        graded[k] = np.exp(-abs(rank - target))
    return satisfied, graded


# ------------------------------------------------------------------------------------ candidates
def np_candidates(scene: Scene) -> list[Grounding]:
    """What a noun phrase can mean in this scene: every object, the groups of >= 2 objects that
    share a colour and/or category (and all movable objects), the two agents, and "there"."""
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
        out.append(ObjectSet(tuple(movable_names)))
    out += [Agent("robot"), Agent("speaker"), Location("there")]
    return out


VP_CANDIDATES = tuple(Command(k) for k in lexicon.COMMANDS)
NEG_CANDIDATES = (Negation(True), Negation(False))
ADJ_CANDIDATES = tuple(Colour(c) for c in lexicon.COLORS) + (Colour(None),)
NOUN_CANDIDATES = tuple(Category(c) for c in lexicon.CATEGORIES) + (Category("generic"),)
MOD_CANDIDATES = (
    tuple(Direction(d, p) for d in ("left", "right", "forward", "back") for p in lexicon.PERSPECTIVES)
    + (Direction("up"), Direction("down"))
    + tuple(Speed(s) for s in lexicon.SPEEDS)
    + tuple(Orientation(o) for o in lexicon.ORIENTATIONS)
    + (NoGrounding(),)
)
SEL_FREE_CANDIDATES = (
    tuple(Select("rank", n, side, p) for n in (1, 2, 3, 4) for side in lexicon.SIDES for p in lexicon.PERSPECTIVES)
    + tuple(Select(kind, anchor=a) for kind in ("nearest", "farthest") for a in ("robot", "speaker"))
    + (Select("middle"), Select("only"))
)
PERSPECTIVE_RELATIONS = frozenset({"left_of", "right_of", "in_front_of", "behind"})
PP_RELATIONS = tuple(r for r in lexicon.RELATIONS)


def sel_anchor_candidates(anchor_np: list[Grounding]) -> list[tuple[Grounding, int]]:
    """Select candidates bound to an anchor noun phrase ("closest to the cup"): (value, child index)."""
    out = []
    for index, g in enumerate(anchor_np):
        if isinstance(g, Agent):
            out += [(Select(kind, anchor=g.role), index) for kind in ("nearest", "farthest")]
        elif isinstance(g, ObjectGrounding):
            out += [(Select(kind, anchor=g.name), index) for kind in ("nearest", "farthest")]
    return out


def pp_candidates(landmarks: list[Grounding], relations=PP_RELATIONS) -> list[tuple[Location, int]]:
    """Location candidates bound to the PP's noun phrase: (value, index of its landmark)."""
    out = []
    for index, g in enumerate(landmarks):
        if isinstance(g, Location):
            continue  # "on there" -- no relation to a location
        for r in relations:
            if r == "between" and not isinstance(g, ObjectSet):
                continue
            if r == "member_of" and not isinstance(g, ObjectSet):
                continue
            if r in PERSPECTIVE_RELATIONS and not isinstance(g, Agent):
                out += [(Location(r, g, p), index) for p in lexicon.PERSPECTIVES]
            else:
                out.append((Location(r, g), index))
    return out


def dist_candidates(value: float | None) -> list[Grounding]:
    out: list[Grounding] = [Amount("little"), Amount("lot")]
    if value is not None:
        out.insert(0, Distance(float(value)))
    return out
