"""Grounding values gamma (what a phrase means in the scene) and their candidates from E.

Every grounding is a small frozen dataclass. `tokens()` gives the attribute tokens the features pair
with words ("command=pick_up", "colour=red", "side=right", ...); `label()` a short readable form.

Object-like groundings (what a noun phrase can mean): `ObjectGrounding` (one scene object),
`ObjectSet` (several: a colour or category group, or a cluster of one colour standing together),
`Agent` ("you" = the robot, "me" = the speaker), `Region` (a part of the table: its edge, a corner,
the centre, a side) and `Location("there")` (the place the robot is putting something now). A
prepositional phrase grounds to `Location(relation, landmark, perspective, negated)`, whose landmark
is the grounding of its noun phrase; a negated location holds where the relation does not.

Frames and perspective: "your left" is the robot's left, i.e. +y of the robot base frame B;
"my left" is the speaker's left, +y of the speaker frame S (the speaker faces +x). When a command
names no perspective, every perspective is a candidate and the learned features choose (the
corpus says left/right unowned in the robot's frame and front/back/top/bottom unowned in the
speaker's, who faces the robot across the table). "front" as seen from a viewer is the side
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
    """A colour an adjective names, or (negated) the colour the object is not: "the block which
    is not red", "the cup that's not red or blue" (one negated Colour per colour said)."""

    colour: str | None
    negated: bool = False

    def tokens(self):
        if not self.colour:
            return ("colour=none",)
        return (f"colour={self.colour}", "negated=yes") if self.negated else (f"colour={self.colour}",)

    def label(self):
        return f"Color({'not ' if self.negated else ''}{self.colour})"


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
        kind: "rank" (n-th from a side; leftmost is rank 1 from the left), "nearest", "farthest"
            (n-th closest / farthest to an anchor), "middle" (along left-right), "only",
            "largest", "smallest" (n-th by volume), "tallest", "shortest" (n-th by height),
            "alone" (the one furthest from the others).
        n: For rank: 1..5; for nearest/farthest/largest/smallest: 1..3 ("the second closest").
        side: For rank: left, right, front, back.
        perspective: For rank: "robot" or "speaker" (whose left/right/front).
        anchor: For nearest/farthest: "robot", "speaker", an object name, or a table region
            ("region:edge", "region:centre", "region:front@speaker", ...; see Region).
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
            if self.anchor in ("robot", "speaker"):
                out += [f"anchor={self.anchor}", f"persp={self.anchor}"]
            elif self.anchor.startswith("region:"):
                out.append("anchor=region")
            else:
                out.append("anchor=object")
            out.append(f"n={max(self.n, 1)}")
        elif self.kind in SIZE_KINDS:
            out.append(f"n={max(self.n, 1)}")
        return tuple(out)

    def label(self):
        if self.kind == "rank":
            return f"Select(rank {self.n} from {self.side}, {self.perspective})"
        if self.kind in ("nearest", "farthest"):
            nth = f"{self.n}th " if self.n > 1 else ""
            return f"Select({nth}{self.kind} to {self.anchor})"
        if self.kind in SIZE_KINDS and self.n > 1:
            return f"Select({self.n}th {self.kind})"
        return f"Select({self.kind})"


@dataclass(frozen=True)
class Region(Grounding):
    """A part of the table top: "the edge", "the corner", "the centre", "the back", "your left side".

    Attributes:
        name: "edge", "corner", "centre", or a side "front", "back", "left", "right".
        perspective: For sides: whose front/left ("robot" or "speaker").
    """

    name: str
    perspective: str = ""

    def label(self):
        persp = f", {self.perspective}" if self.perspective else ""
        return f"Region({self.name}{persp})"

    def key(self) -> str:
        """The anchor string of a Select measured from this region ("region:front@speaker")."""
        return f"region:{self.name}" + (f"@{self.perspective}" if self.perspective else "")


@dataclass(frozen=True)
class Location(Grounding):
    """A place relative to a landmark ("on the table", "left of the red block"), or "there".

    Attributes:
        relation: One of lexicon.RELATIONS, or "there" (the place the robot is heading for now).
        landmark: The landmark's grounding (ObjectGrounding, ObjectSet, Agent) or None for "there".
        perspective: For left_of/right_of/in_front_of/behind: whose view ("robot" or "speaker").
        negated: The phrase says the object is *not* there ("the block that isn't near the cup").
    """

    relation: str
    landmark: Grounding | None = None
    perspective: str = ""
    negated: bool = False

    def tokens(self):
        out = [f"relation={self.relation}"]
        if self.perspective:
            out.append(f"persp={self.perspective}")
        out.append("negated=yes" if self.negated else "negated=no")
        return tuple(out)

    def label(self):
        landmark = self.landmark.label() if self.landmark is not None else ""
        persp = f", {self.perspective}" if self.perspective else ""
        neg = "not " if self.negated else ""
        return f"Location({neg}{self.relation}{', ' + landmark if landmark else ''}{persp})"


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
    def from_world(
        world: World,
        previous_object: str | None = None,
        previous_reference: str | None = None,
        holding: str | None = None,
    ) -> Scene:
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

    def other_of_previous(self) -> int:
        """The object "the other one" means after a command about `previous`: of the movable
        objects with the previous object's colour and category, the one nearest it; -1 if none."""
        if "other" not in self._cache:
            k = self.previous
            best = -1
            if k >= 0:
                same = [
                    i
                    for i in range(self.count)
                    if i != k
                    and i != self.held
                    and self.movable[i]
                    and self.colors[i] == self.colors[k]
                    and self.categories[i] == self.categories[k]
                ]
                if same:
                    d = self.distances_to(self.positions[k])[same]
                    best = same[int(np.argmin(d))]
            self._cache["other"] = best
        return self._cache["other"]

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
    if isinstance(landmark, Region):
        inside = region_membership(scene, landmark)
        score = (
            1.0 - inside
            if relation == "away_from"
            else (inside if relation in REGION_RELATIONS else np.zeros(scene.count))
        )
        score = np.where(scene.movable, score, 0.0)
        cache[key] = score
        return score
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
        if relation in SET_MEMBER_RELATIONS:
            score[members] = 1.0
        elif relation == "between" and len(members) >= 2:
            score = _between(scene, members)
        elif relation == "surrounded_by" and len(members) >= 3:
            score = _surrounded(scene, members)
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


SET_MEMBER_RELATIONS = frozenset({"member_of", "in"})
"""Relations that, with a set of objects as landmark, mean membership ("one of the reds", "the one in the cluster
of greens")."""
CLUSTER_DISTANCE_M = 0.13
"""Objects of one colour whose centres are at most this far apart [m] belong to one cluster (single linkage)."""


def spatial_clusters(scene: Scene) -> list[tuple[int, ...]]:
    """Groups of >= 2 movable objects of one colour standing together (connected components of
    the CLUSTER_DISTANCE_M neighbour graph among that colour), in scene order."""
    if "clusters" not in scene._cache:
        out = []
        d = np.linalg.norm(scene.positions[:, None, :2] - scene.positions[None, :, :2], axis=2)
        for colour in dict.fromkeys(scene.colors):
            members = [
                i for i in range(scene.count) if scene.colors[i] == colour and scene.movable[i] and i != scene.held
            ]
            unseen = set(members)
            while unseen:
                stack, component = [unseen.pop()], []
                while stack:
                    i = stack.pop()
                    component.append(i)
                    near = [j for j in unseen if d[i, j] <= CLUSTER_DISTANCE_M]
                    unseen.difference_update(near)
                    stack.extend(near)
                if len(component) >= 2:
                    out.append(tuple(sorted(component)))
        scene._cache["clusters"] = out
    return scene._cache["clusters"]


ROW_MIN_MEMBERS = 4
"""A row is at least this many movable objects standing in a line."""
ROW_DEPTH_M = 0.035
"""Objects of one row are at most this far from the next along the row's normal (single linkage) [m]."""
ROW_GAP_M = 0.22
"""Neighbours along a row are at most this far apart [m]."""


def rows(scene: Scene) -> list[tuple[int, ...]]:
    """Lines of >= ROW_MIN_MEMBERS movable objects, any colours, along either side of the table
    (in the table's frame), in scene order: "the line farthest from you". An object belongs to at
    most one row of each direction."""
    if "rows" not in scene._cache:
        centre, R, _ = table_frame(scene)
        local = (scene.positions[:, :2] - centre) @ R
        candidates = [i for i in range(scene.count) if scene.movable[i] and i != scene.held]
        out = []
        for across, along in ((0, 1), (1, 0)):
            order = sorted(candidates, key=lambda i: local[i, across])
            groups, current = [], []
            for i in order:
                if current and local[i, across] - local[current[-1], across] > ROW_DEPTH_M:
                    groups.append(current)
                    current = []
                current.append(i)
            groups.append(current)
            for group in groups:
                runs: list[list[int]] = [[]]
                for i in sorted(group, key=lambda i: local[i, along]):
                    if runs[-1] and local[i, along] - local[runs[-1][-1], along] > ROW_GAP_M:
                        runs.append([])
                    runs[-1].append(i)
                out += [
                    tuple(sorted(run))
                    for run in runs
                    if len(run) >= ROW_MIN_MEMBERS and np.ptp(local[run, across]) <= 2 * ROW_DEPTH_M
                ]
        scene._cache["rows"] = list(dict.fromkeys(out))
    return scene._cache["rows"]


def row_of(scene: Scene) -> np.ndarray:
    """(N, N) bool: [k, m] when k and m stand in one row (k with itself always)."""
    if "row_of" not in scene._cache:
        m = np.eye(scene.count, dtype=bool)
        for row in rows(scene):
            index = np.asarray(row)
            m[np.ix_(index, index)] = True
        scene._cache["row_of"] = m
    return scene._cache["row_of"]


def row_selection(scene: Scene, selects, row_sets, index: int) -> tuple[np.ndarray, np.ndarray]:
    """(satisfied, graded) of each selector for row `index` of `row_sets`, the rows ranked by
    their centres as objects are: "the line closer to you", "the front row", "the middle row"."""
    centres = np.array([scene.positions[list(r), :2].mean(axis=0) for r in row_sets])
    satisfied, graded = np.zeros(len(selects)), np.zeros(len(selects))
    for c, h in enumerate(selects):
        if not isinstance(h, Select):
            continue
        n = max(h.n, 1)
        if h.kind in ("nearest", "farthest", "middle") and (h.anchor in ("robot", "speaker", "") or h.kind == "middle"):
            d = np.linalg.norm(centres - scene.agent_position(h.anchor or "speaker")[:2], axis=1)
            value = -d if h.kind == "nearest" else d
            if h.kind == "middle":
                if len(row_sets) % 2 == 0:
                    continue
                n = (len(row_sets) + 1) // 2
        elif h.kind == "rank":
            origin, R = scene.frame_of(h.perspective or "robot")
            local = (centres - origin[:2]) @ R
            value = {"left": local[:, 1], "right": -local[:, 1], "front": -local[:, 0], "back": local[:, 0]}[
                h.side or "left"
            ]
        else:
            continue
        rank = 1 + int((value > value[index] + TIE_M).sum())
        tied = int((np.abs(value - value[index]) <= TIE_M).sum()) > 1
        satisfied[c] = float(rank == n and not tied and n <= len(row_sets))
        graded[c] = float(np.exp(-abs(rank - n)))
    return satisfied, graded


def location_scores(scene: Scene, location: Location) -> np.ndarray:
    """(N,) how well each object is at `location`: relation_scores, or for a negated location
    ("not near the cup") one minus it (the landmark itself and fixed objects never qualify)."""
    score = relation_scores(scene, location.relation, location.landmark, location.perspective or "robot")
    if not location.negated:
        return score
    key = ("not", location)
    cached = scene._cache.get(key)
    if cached is None:
        cached = np.where(scene.movable, 1.0 - score, 0.0)
        landmark = location.landmark
        names = (landmark.name,) if isinstance(landmark, ObjectGrounding) else getattr(landmark, "names", ())
        for name in names:
            if name in scene.names:
                cached[scene.index(name)] = 0.0
        scene._cache[key] = cached
    return cached


REGION_RELATIONS = frozenset({"on", "in", "at", "near", "next_to"})
"""Relations that, with a table region as landmark, mean "in that region" ("in the corner", "near the edge")."""
REGION_SCALE_M = 0.12
"""Distance from a region's edge line / point at which membership falls to 1/e [m]."""


def table_frame(scene: Scene) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(centre (2,), horizontal rotation (2, 2), half extents (2,)) of the table top: the first
    object of category table, else the bounding box of the movable objects (+5 cm)."""
    key = "table_frame"
    if key not in scene._cache:
        tables = [i for i, c in enumerate(scene.categories) if c == "table"]
        if tables:
            i = tables[0]
            frame = (scene.positions[i, :2].copy(), scene.yaw_rotations[i], 0.5 * scene.sizes[i, :2])
        else:
            P = scene.positions[scene.movable, :2] if scene.movable.any() else np.zeros((1, 2))
            low, high = P.min(axis=0) - 0.05, P.max(axis=0) + 0.05
            frame = (0.5 * (low + high), np.eye(2), 0.5 * (high - low))
        scene._cache[key] = frame
    return scene._cache[key]


def region_distances(scene: Scene, region: Region) -> np.ndarray:
    """(N,) horizontal distance of each object centre to `region` [m]: to the nearest table
    edge, the nearest corner, the centre, or the edge on a side ("front" = the edge nearest the
    viewer, "left" = the viewer's left edge)."""
    key = ("region_distance", region)
    if key not in scene._cache:
        centre, R, half = table_frame(scene)
        local = (scene.positions[:, :2] - centre) @ R
        to_edges = half[None, :] - np.abs(local)
        if region.name == "edge":
            d = np.maximum(to_edges.min(axis=1), 0.0)
        elif region.name == "corner":
            d = np.linalg.norm(np.maximum(to_edges, 0.0), axis=1)
        elif region.name == "centre":
            d = np.linalg.norm(local, axis=1)
        else:
            # A side in the viewer's frame: the table edge whose outward normal points most along it.
            _, R_view = scene.frame_of(region.perspective or "speaker")
            outward_view = {"front": (-1.0, 0.0), "back": (1.0, 0.0), "left": (0.0, 1.0), "right": (0.0, -1.0)}[
                region.name
            ]
            outward_table = R.T @ (R_view @ np.asarray(outward_view))
            axis = int(np.argmax(np.abs(outward_table)))
            sign = np.sign(outward_table[axis])
            d = np.maximum(half[axis] - sign * local[:, axis], 0.0)
        scene._cache[key] = d
    return scene._cache[key]


def region_membership(scene: Scene, region: Region) -> np.ndarray:
    """(N,) in [0, 1]: how much each object is in `region`. Sides and the centre are thirds of the
    table (membership 1/2 at a third of the way in), the edge and corners exp(-d / REGION_SCALE_M)."""
    d = region_distances(scene, region)
    if region.name in ("edge", "corner"):
        return np.exp(-d / REGION_SCALE_M)
    centre, R, half = table_frame(scene)
    if region.name == "centre":
        return _sigmoid((np.min(half) / 2.0 - d) / 0.04)
    _, R_view = scene.frame_of(region.perspective or "speaker")
    outward = R.T @ (
        R_view
        @ np.asarray({"front": (-1.0, 0.0), "back": (1.0, 0.0), "left": (0.0, 1.0), "right": (0.0, -1.0)}[region.name])
    )
    width = 2.0 * float(half[int(np.argmax(np.abs(outward)))])
    return _sigmoid((width / 3.0 - d) / 0.04)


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
    if relation == "touching":
        return np.exp(-np.maximum(outside_gap(scene, j), 0.0) / TOUCH_SCALE_M)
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


TOUCH_SCALE_M = 0.01
"""Gap between two boxes' footprints at which "touching" falls to 1/e [m]."""


def outside_gap(scene: Scene, j: int) -> np.ndarray:
    """(N,) horizontal gap between each object's footprint and object j's, as axis-aligned boxes
    in j's frame (0 when they touch or overlap) [m]."""
    key = ("gap", j)
    if key not in scene._cache:
        d = (scene.positions[:, :2] - scene.positions[j, :2]) @ scene.yaw_rotations[j]
        half = 0.5 * (scene.sizes[:, :2] + scene.sizes[j, :2])
        gap = np.maximum(np.abs(d) - half, 0.0)
        scene._cache[key] = np.linalg.norm(gap, axis=1)
    return scene._cache[key]


def _surrounded(scene: Scene, members: list[int]) -> np.ndarray:
    """(N,) how much each object is ringed by `members`: the fraction of eight 45-degree sectors
    around it that hold a member within 15 cm."""
    P = scene.positions[:, :2]
    out = np.zeros(scene.count)
    M = np.asarray(members)
    for k in range(scene.count):
        others = M[M != k]
        d = P[others] - P[k]
        r = np.linalg.norm(d, axis=1)
        close = others[r <= 0.15]
        if len(close) < 3:
            continue
        angles = np.arctan2(d[r <= 0.15, 1], d[r <= 0.15, 0])
        sectors = np.unique(np.floor((angles + np.pi) / (np.pi / 4)).astype(int) % 8)
        # Opposite sides count: three members a quarter turn apart or more ring the object.
        out[k] = min(1.0, len(sectors) / 4.0) * float(np.ptp(np.unwrap(np.sort(angles))) > np.pi)
    return out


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


SIZE_KINDS = ("largest", "smallest", "tallest", "shortest")
"""Selectors by size: volume ("the biggest") or height ("the tall box")."""
TIE_M = 0.01
"""Objects whose positions along a selector's axis (or distances to its anchor) differ by at most
this much are tied [m]."""


def select_values(scene: Scene, select: Select, anchor_point=None) -> np.ndarray:
    """(N,) the quantity a rank / nearest / farthest / largest / smallest selector ranks by,
    larger first: the coordinate towards the side in the viewer's frame, minus or plus the
    horizontal distance to the anchor (an agent, an object at `anchor_point` (3,), or a table
    region), or plus or minus the box volume."""
    if select.kind in ("nearest", "farthest"):
        if select.anchor.startswith("region:"):
            name, _, perspective = select.anchor[len("region:") :].partition("@")
            d = region_distances(scene, Region(name, perspective))
        else:
            if anchor_point is None:
                anchor_point = scene.agent_position(select.anchor or "robot")
            d = scene.distances_to(anchor_point)
        return -d if select.kind == "nearest" else d
    if select.kind in ("largest", "smallest"):
        volume = np.prod(scene.sizes, axis=1)
        return volume if select.kind == "largest" else -volume
    if select.kind in ("tallest", "shortest"):
        return scene.sizes[:, 2] if select.kind == "tallest" else -scene.sizes[:, 2]
    if select.kind == "alone":
        raise AssertionError("alone is ranked among the comparison set (select_satisfaction)")
    local = scene.horizontal_in(select.perspective or "robot")
    return {"left": local[:, 1], "right": -local[:, 1], "front": -local[:, 0], "back": local[:, 0]}[
        select.side or "left"
    ]


def select_satisfaction(
    scene: Scene, select: Select, comparison: np.ndarray, anchor_point=None
) -> tuple[np.ndarray, np.ndarray]:
    """For each object k: (satisfied (N,) bool, graded (N,) in [0, 1]) of `select` among the
    objects its description fits (`comparison`, (N, N) bool rows from Scene.comparison_sets).

    only: k is the one object its description fits; middle: the median along the robot's
    left-right axis (of >= 3); the others: k is n-th by select_values.
    """
    if select.kind == "only":
        size = comparison.sum(axis=1)
        return size == 1, 1.0 / np.maximum(size, 1)
    if select.kind == "middle":
        y = scene.horizontal_in("robot")[:, 1]
        above = (comparison & (y[None, :] > y[:, None] + 1e-9)).sum(axis=1)
        size = comparison.sum(axis=1)
        centre = (size - 1) / 2.0
        satisfied = (size >= 3) & (np.abs(above - centre) <= 0.5 + 1e-9)
        return satisfied, np.exp(-np.abs(above - centre))
    if select.kind == "alone":
        # The one standing furthest from the others its description fits ("the lone blue block").
        d = np.linalg.norm(scene.positions[:, None, :2] - scene.positions[None, :, :2], axis=2)
        value = np.where(comparison & ~np.eye(scene.count, dtype=bool), d, np.inf).min(axis=1)
        value = np.where(np.isfinite(value), value, 0.0)
        # k is the lone one of its row when no other member of its row stands as far from the rest.
        others = np.where(comparison, value[None, :], -np.inf)
        rank = 1 + (others > value[:, None] + 1e-9).sum(axis=1)
        size = comparison.sum(axis=1)
        return (rank == 1) & (size >= 2), np.exp(-(rank - 1.0))
    target = max(select.n, 1)
    value = select_values(scene, select, anchor_point)
    rank = 1 + (comparison & (value[None, :] > value[:, None] + 1e-9)).sum(axis=1)
    size = comparison.sum(axis=1)
    # A tie (another object as far along, within 1 cm or 5 % of a volume) leaves the rank open:
    # of five blocks in a straight row, none is "the frontmost".
    tolerance = 0.05 * np.abs(value) if select.kind in SIZE_KINDS else np.full(scene.count, TIE_M)
    tied = (comparison & (np.abs(value[None, :] - value[:, None]) <= tolerance[:, None])).sum(axis=1) > 1
    satisfied = (rank == target) & (size >= target) & ~tied
    return satisfied, np.exp(-np.abs(rank - target))


# ------------------------------------------------------------------------------------ candidates
def np_candidates(scene: Scene) -> list[Grounding]:
    """What a noun phrase can mean in this scene: every object, the groups of >= 2 objects that
    share a colour and/or category (and all movable objects), the clusters of one colour that
    stand together, the two agents, "there", and the table regions."""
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
    for group in spatial_clusters(scene) + rows(scene):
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
REGIONS = tuple(Region(name) for name in ("edge", "corner", "centre")) + tuple(
    Region(side, p) for side in lexicon.SIDES for p in lexicon.PERSPECTIVES
)
"""The table regions a noun phrase can mean ("the edge", "the back", "your left side")."""

VP_CANDIDATES = tuple(Command(k) for k in lexicon.COMMANDS)
NEG_CANDIDATES = (Negation(True), Negation(False))
ADJ_CANDIDATES = tuple(Colour(c) for c in lexicon.COLORS) + (Colour(None),)
NEGATED_ADJ_CANDIDATES = tuple(Colour(c, negated=True) for c in lexicon.COLORS)
"""Offered to an adjective phrase with a negation or a disjunction in it ("that isn't red", "or blue")."""
NOUN_CANDIDATES = (
    tuple(Category(c) for c in lexicon.CATEGORIES)
    + (Category("generic"), Category("group"), Category("row"))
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
    values, bound = [], []
    for index in range(len(landmarks)) if allowed is None else allowed:
        g = landmarks[index]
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
            bound += [int(index)] * len(options)
    return values, bound


def dist_candidates(value: float | None) -> list[Grounding]:
    out: list[Grounding] = [Amount("little"), Amount("lot")]
    if value is not None:
        out.insert(0, Distance(float(value)))
    return out
