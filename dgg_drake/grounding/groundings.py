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

`Scene` (scene.py) is the environment E reduced to arrays (positions, sizes, colours, the robot base
and speaker frames, the gripper); the geometric scores the features need are in scene_geometry.py and
the candidate groundings of each node kind in candidates.py.
"""

from __future__ import annotations

from dataclasses import dataclass

SIZE_KINDS = ("largest", "smallest", "tallest", "shortest")
"""Selectors by size: volume ("the biggest") or height ("the tall box")."""
LEVEL_KINDS = ("highest", "lowest")
"""Selectors by how high an object stands: "the top block of the stack", "the second from the bottom"."""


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
            "alone" (the one furthest from the others), "highest", "lowest" (n-th by the height
            of its bottom above the floor: "the top block of the stack", "second from the bottom").
        n: For rank: 1..5; for nearest/farthest/size/level kinds: 1..3 ("the second closest").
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
        elif self.kind in SIZE_KINDS or self.kind in LEVEL_KINDS:
            out.append(f"n={max(self.n, 1)}")
        return tuple(out)

    def label(self):
        if self.kind == "rank":
            return f"Select(rank {self.n} from {self.side}, {self.perspective})"
        if self.kind in ("nearest", "farthest"):
            nth = f"{self.n}th " if self.n > 1 else ""
            return f"Select({nth}{self.kind} to {self.anchor})"
        if (self.kind in SIZE_KINDS or self.kind in LEVEL_KINDS) and self.n > 1:
            return f"Select({self.n}th {self.kind})"
        return f"Select({self.kind})"


@dataclass(frozen=True)
class Region(Grounding):
    """A part of the table top: "the edge", "the corner", "the centre", "the back", "your left side".

    Attributes:
        name: "edge", "corner", "centre", or a side "front", "back", "left", "right".
        perspective: For sides and sided corners: whose front/left ("robot" or "speaker").
        side: For a corner: the side whose two corners it means ("the corner on my right"), or
            the two sides whose one corner it is, front or back first ("front_left": "the bottom
            left corner"), or "".
    """

    name: str
    perspective: str = ""
    side: str = ""

    @property
    def sides(self) -> tuple[str, ...]:
        """The sides a corner is on: () for any corner, one side's two corners, or one corner's two."""
        return tuple(self.side.split("_")) if self.side else ()

    def label(self):
        side = f", {self.side}" if self.side else ""
        persp = f", {self.perspective}" if self.perspective else ""
        return f"Region({self.name}{side}{persp})"

    def key(self) -> str:
        """The anchor string of a Select measured from this region ("region:front@speaker")."""
        side = f"_{self.side}" if self.side else ""
        return f"region:{self.name}{side}" + (f"@{self.perspective}" if self.perspective else "")

    @classmethod
    def from_key(cls, key: str) -> Region:
        """The region of an anchor string made by `key` ("region:corner_right@speaker")."""
        name, _, perspective = key.removeprefix("region:").partition("@")
        name, _, side = name.partition("_")
        return cls(name, perspective, side)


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
