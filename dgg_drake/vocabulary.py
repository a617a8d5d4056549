"""The one vocabulary of the project: the colours and categories an object can have.

Everything that needs a fact about a colour or a category reads it from here: the scenario loader
(which names are accepted), SceneObjects (what colour to draw), the grounding lexicon (seed words
and the words the corpus generator says), the corpus (typical sizes) and the language front end
(which words are known). Adding a colour is one `Colour(...)` line in `COLOURS`; adding a category
is one `Category(...)` line in `CATEGORY_INFO` (then retrain the grounding model, `dgg-drake train`,
so that commands can name it).

This module imports nothing from the project, so any layer may read it.
"""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class Colour:
    """One object colour.

    Attributes:
        name: The name scenario files use ("red").
        rgba: Display colour (red, green, blue, alpha), each in [0, 1].
        seed_words: Words whose GloVe similarity grounds this colour (the paper's seed words); the
            first is the name itself.
        training_words: The words the corpus generator uses for it in training sentences.
        aliases: Other spellings accepted in scenario files and read as `name` ("grey" -> "gray").
    """

    name: str
    rgba: tuple[float, float, float, float]
    seed_words: tuple[str, ...]
    training_words: tuple[str, ...]
    aliases: tuple[str, ...] = ()


@dataclass(frozen=True)
class Category:
    """One object category.

    Attributes:
        name: The name scenario files use ("cup").
        size: Typical box size (x, y, z) [m] of a generated object, or None when it has no typical
            size (the table and the person are sized where they are made).
        shape: The rough shape people see: "cuboid", "cylinder", "disc", "slab", "bowl" or "figure".
        graspable: Whether the robot can pick it up (the table and the person cannot).
        holds: The relations something can have to it as a support or a container: "on" (put
            things on it), "in" (put things in it); empty when nothing is put on or in it.
        seed_words: Seed words (the first is the name itself).
        training_words: The words the corpus generator uses for it in training sentences.
        also_called: Other categories whose name people also use for this one (a cube is often
            called a block).
    """

    name: str
    size: tuple[float, float, float] | None
    shape: str
    graspable: bool
    holds: frozenset[str]
    seed_words: tuple[str, ...]
    training_words: tuple[str, ...]
    also_called: tuple[str, ...] = ()


_ON, _IN, _NONE = frozenset({"on"}), frozenset({"in"}), frozenset()

COLOURS: tuple[Colour, ...] = (
    Colour("red", (0.85, 0.1, 0.1, 1.0), ("red", "scarlet", "maroon", "ruby"), ("red", "scarlet", "maroon")),
    Colour("green", (0.1, 0.7, 0.2, 1.0), ("green", "lime", "olive"), ("green", "lime")),
    Colour("blue", (0.1, 0.3, 0.9, 1.0), ("blue", "navy", "cyan"), ("blue", "navy")),
    Colour("yellow", (0.95, 0.85, 0.1, 1.0), ("yellow", "golden", "lemon"), ("yellow", "golden")),
    Colour("orange", (1.0, 0.55, 0.0, 1.0), ("orange", "tangerine", "amber"), ("orange",)),
    Colour("purple", (0.55, 0.2, 0.75, 1.0), ("purple", "violet", "lilac"), ("purple", "violet")),
    Colour("pink", (1.0, 0.5, 0.7, 1.0), ("pink", "rose", "magenta"), ("pink",)),
    Colour("brown", (0.55, 0.35, 0.15, 1.0), ("brown", "tan", "chocolate"), ("brown",)),
    Colour("black", (0.08, 0.08, 0.08, 1.0), ("black", "ebony"), ("black",)),
    Colour("white", (0.92, 0.92, 0.9, 1.0), ("white", "ivory"), ("white",)),
    Colour("gray", (0.5, 0.5, 0.52, 1.0), ("gray", "grey"), ("gray", "grey"), aliases=("grey",)),
    Colour("silver", (0.75, 0.75, 0.78, 1.0), ("silver", "metallic"), ("silver",)),
)  # fmt: skip
"""Every object colour, in the order the grounding model's candidates use."""

CATEGORY_INFO: tuple[Category, ...] = (
    Category("block", (0.05, 0.05, 0.05), "cuboid", True, _NONE, ("block", "brick"), ("block", "brick"), ("cube",)),
    Category("cube", (0.05, 0.05, 0.05), "cuboid", True, _NONE, ("cube", "dice"), ("cube",), ("block",)),
    Category("cup", (0.08, 0.08, 0.10), "cylinder", True, _NONE, ("cup", "glass"), ("cup", "glass"), ("mug",)),
    Category("mug", (0.09, 0.08, 0.10), "cylinder", True, _NONE, ("mug",), ("mug",), ("cup",)),
    Category("can", (0.066, 0.066, 0.12), "cylinder", True, _NONE, ("can", "soda", "tin"), ("can", "soda can", "tin")),
    Category("bottle", (0.07, 0.07, 0.22), "cylinder", True, _NONE, ("bottle", "flask"), ("bottle",)),
    Category("bowl", (0.15, 0.15, 0.07), "bowl", True, _IN, ("bowl",), ("bowl",)),
    Category("box", (0.20, 0.15, 0.12), "cuboid", True, _IN | _ON, ("box", "crate", "carton"), ("box", "crate")),
    Category("book", (0.22, 0.16, 0.03), "slab", True, _ON, ("book", "novel"), ("book",)),
    Category("laptop", (0.33, 0.23, 0.02), "slab", True, _ON, ("laptop", "computer"), ("laptop", "computer")),
    Category("plate", (0.22, 0.22, 0.02), "disc", True, _ON, ("plate", "dish"), ("plate", "dish")),
    Category("table", None, "slab", False, _ON, ("table", "desk"), ("table", "desk")),
    Category("person", None, "figure", False, _NONE, ("person", "human", "man", "woman", "people"),
             ("person", "human")),
)  # fmt: skip
"""Every object category, in the order the grounding model's candidates use."""


def _check() -> None:
    for items in (COLOURS, CATEGORY_INFO):
        names = [item.name for item in items]
        assert len(set(names)) == len(names), f"duplicate names in {names}"
        for item in items:
            assert item.seed_words[0] == item.name and item.name in item.training_words, item.name
    category_names = {c.name for c in CATEGORY_INFO}
    for category in CATEGORY_INFO:
        assert set(category.also_called) <= category_names, category.name
        assert category.holds <= {"on", "in"}, category.name
    for colour in COLOURS:
        assert len(colour.rgba) == 4 and all(0.0 <= x <= 1.0 for x in colour.rgba), colour.name


_check()

# The names the rest of the project has always used, derived from the tables above.
COLORS: tuple[str, ...] = tuple(c.name for c in COLOURS)
"""Accepted object colours."""
COLOR_ALIASES: dict[str, str] = {alias: c.name for c in COLOURS for alias in c.aliases}
"""Other spellings of a colour in scenario files -> the colour ("grey" -> "gray")."""
COLOR_RGBA: dict[str, tuple[float, float, float, float]] = {c.name: c.rgba for c in COLOURS}
"""Display colour of each colour (red, green, blue, alpha)."""
CATEGORIES: tuple[str, ...] = tuple(c.name for c in CATEGORY_INFO)
"""Accepted object categories."""
FIXED_CATEGORIES: frozenset[str] = frozenset(c.name for c in CATEGORY_INFO if not c.graspable)
"""Categories the robot cannot pick up or move."""
SUPPORT_CATEGORIES: frozenset[str] = frozenset(c.name for c in CATEGORY_INFO if c.holds)
"""Categories something is usually put on or in."""
COMPATIBLE_CATEGORIES: dict[str, frozenset[str]] = {
    c.name: frozenset(c.also_called) for c in CATEGORY_INFO if c.also_called
}
"""A word for one category that people also use for another (a cube is often called a block)."""
OBJECT_SIZES: dict[str, tuple[float, float, float]] = {c.name: c.size for c in CATEGORY_INFO if c.size is not None}
"""Typical box size [m] of each category that has one."""


BODY_SHAPES: tuple[str, ...] = ("box", "cylinder", "container")
"""What an object's body is, as a scenario's `shape` says it: a solid box, a solid cylinder standing in
its box (round about its up axis), or an open container (a floor and four walls, open at the top: things
go in it)."""


def default_body_shape(category: str) -> str:
    """The body shape of an object of `category` when its scenario entry names none: a container for a
    bowl, a cylinder for the round ones (cups, cans, bottles, plates), a box otherwise. A box is closed
    (things go on it) unless its entry says `shape: container` (an open box: things go in it)."""
    info = next((c for c in CATEGORY_INFO if c.name == category), None)
    if info is None:
        return "box"
    if info.shape == "bowl":
        return "container"
    return "cylinder" if info.shape in ("cylinder", "disc") else "box"


def colour_words() -> dict[str, str]:
    """Every word that names a colour (names, aliases, training words) -> the colour."""
    out = {}
    for c in COLOURS:
        for word in (c.name, *c.aliases, *c.training_words):
            out.setdefault(word, c.name)
    return out


def category_words() -> dict[str, str]:
    """Every one-word name of a category (names and one-word training words) -> the category."""
    out = {}
    for c in CATEGORY_INFO:
        for phrase in (c.name, *c.training_words):
            out.setdefault(phrase.split()[-1], c.name)
    return out
