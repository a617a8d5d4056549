"""The words the grounding model knows in advance: seed words, synonyms, closed-class tags.

Three kinds of word lists live here, and keeping them apart is what makes the unseen-word test honest:

* Seed words (`SEEDS`): for every grounding attribute value (e.g. "command=pick_up", "colour=red"),
  the words a user is expected to say. The features compare every word of a phrase with these by
  GloVe cosine similarity (the paper's "pre-defined seed words"), so a word that never occurs in
  training can still be grounded.
* Training synonyms (`TRAIN_WORDS`): the surface forms the corpus generator uses in training
  sentences. Every seed is one of them.
* Held-out synonyms (`HELD_OUT_WORDS`): surface forms used only in the held-out test set. None of
  them is a seed or a training word (checked at import time), so the model meets them for the
  first time at test time and can only ground them through GloVe similarity and the scene.

Also here: the coarse part-of-speech tag set of our tagger and the closed-class words whose tag
never depends on context (determiners, prepositions, pronouns, ...). Open-class words (verbs,
nouns, adjectives) are left to the trained perceptron tagger.
"""

from __future__ import annotations

# The colours and categories, and what the grounding needs to know about them, are the one
# vocabulary's (dgg_drake/vocabulary.py): adding a colour or a category is one edit there.
from dgg_drake import vocabulary
from dgg_drake.vocabulary import (  # noqa: F401 -- re-exported: the grounding reads them from here
    CATEGORIES,
    COLORS,
    COMPATIBLE_CATEGORIES,
    FIXED_CATEGORIES,
    SUPPORT_CATEGORIES,
)

COMMANDS = ("pick_up", "place", "move", "stop", "keep", "release")
"""Command kinds. keep: keep a constraint while doing what the robot does ("keep it upright")."""

RELATIONS = (
    "on",
    "in",
    "above",
    "under",
    "near",
    "next_to",
    "left_of",
    "right_of",
    "in_front_of",
    "behind",
    "between",
    "touching",
    "surrounded_by",
    "away_from",
    "toward",
    "at",
    "member_of",
)
"""Spatial relations of a prepositional phrase. member_of is "one of <set>"; at is "to the box"."""

SELECT_KINDS = ("rank", "nearest", "farthest", "middle", "only")
SIDES = ("left", "right", "front", "back")
PERSPECTIVES = ("robot", "speaker")
DIRECTIONS = ("left", "right", "forward", "back", "up", "down")
SPEEDS = ("slow", "fast")
ORIENTATIONS = ("upright", "sideways", "upside_down")
AMOUNTS = ("little", "lot")
GENERIC_NOUNS = frozenset(
    {"object", "objects", "thing", "things", "one", "ones", "item", "items", "stuff", "piece", "pieces"}
)
"""Nouns that name no category: "the red one" filters by colour only."""

# ---------------------------------------------------------------------------------------------
# Seeds: attribute token -> words. Multi-word values list their content words.
SEEDS: dict[str, tuple[str, ...]] = {
    "command=pick_up": ("pick", "take", "grasp", "lift", "get"),
    "command=place": ("put", "place", "set", "lay", "drop"),
    "command=move": ("move", "slide", "push", "carry", "bring"),
    "command=stop": ("stop", "freeze", "wait", "pause"),
    "command=keep": ("keep", "hold", "maintain"),
    "command=release": ("release", "let", "open"),
    "negated=yes": ("not", "never", "n't", "no"),
    **{f"colour={c.name}": c.seed_words for c in vocabulary.COLOURS},
    **{f"category={c.name}": c.seed_words for c in vocabulary.CATEGORY_INFO},
    "category=generic": ("object", "thing", "one", "item"),
    "category=group": ("pair", "cluster", "group", "bunch", "pile", "clump"),
    "category=stack": ("stack", "tower"),
    "category=region_edge": ("edge", "border", "rim"),
    "category=region_corner": ("corner",),
    "category=region_centre": ("middle", "center", "centre"),
    "category=region_front": ("front", "bottom", "near"),
    "category=region_back": ("back", "rear", "top", "far"),
    "category=region_left": ("left",),
    "category=region_right": ("right",),
    "relation=on": ("on", "onto", "top"),
    "relation=in": ("in", "into", "inside"),
    "relation=above": ("above", "over"),
    "relation=under": ("under", "below", "beneath"),
    "relation=near": ("near", "close", "by"),
    "relation=next_to": ("next", "beside", "alongside"),
    "relation=left_of": ("left",),
    "relation=right_of": ("right",),
    "relation=in_front_of": ("front",),
    "relation=behind": ("behind", "back"),
    "relation=between": ("between",),
    "relation=touching": ("touching", "against", "contact"),
    "relation=surrounded_by": ("surrounded", "encircled", "around", "boxed"),
    "relation=away_from": ("away", "far"),
    "relation=toward": ("toward", "towards", "closer"),
    "relation=at": ("to", "at"),
    "relation=member_of": ("of",),
    "kind=rank": ("leftmost", "rightmost", "first", "second", "third", "last"),
    "kind=nearest": ("nearest", "closest", "closer", "nearer"),
    "kind=farthest": ("farthest", "furthest", "farther", "further"),
    "kind=middle": ("middle", "center", "centre"),
    "kind=only": ("only", "single", "sole"),
    "kind=alone": ("lone", "isolated", "lonely", "alone"),
    "kind=largest": ("biggest", "largest", "big"),
    "kind=smallest": ("smallest", "tiniest", "small"),
    "kind=tallest": ("tallest", "tall", "highest"),
    "kind=shortest": ("shortest", "short", "lowest", "flattest"),
    "kind=highest": ("top", "topmost", "uppermost", "highest"),
    "kind=lowest": ("bottom", "bottommost", "lowest"),
    "anchor=region": ("edge", "corner", "centre", "middle", "side"),
    "side=left": ("left", "leftmost"),
    "side=right": ("right", "rightmost"),
    "side=front": ("front", "frontmost"),
    "side=back": ("back", "rear", "backmost"),
    "n=1": ("first", "leftmost", "rightmost"),
    "n=2": ("second", "2nd"),
    "n=3": ("third", "3rd"),
    "n=4": ("fourth", "4th"),
    "n=5": ("fifth", "5th"),
    "persp=robot": ("your", "you"),
    "persp=speaker": ("my", "me"),
    "direction=left": ("left", "leftward"),
    "direction=right": ("right", "rightward"),
    "direction=forward": ("forward", "ahead", "forwards"),
    "direction=back": ("back", "backward", "backwards"),
    "direction=up": ("up", "upward", "higher", "raise"),
    "direction=down": ("down", "downward", "lower"),
    "speed=slow": ("slowly", "slow", "carefully", "gently"),
    "speed=fast": ("quickly", "fast", "faster", "rapidly", "quick"),
    "orientation=upright": ("upright", "vertical", "straight"),
    "orientation=sideways": ("sideways", "horizontal"),
    "orientation=upside_down": ("upside", "inverted"),
    "amount=little": ("little", "bit", "slightly", "tad"),
    "amount=lot": ("lot", "far", "much"),
}

# ---------------------------------------------------------------------------------------------
# Surface forms the corpus generator uses. Each entry: value -> list of word sequences.
TRAIN_WORDS: dict[str, tuple[str, ...]] = {
    "pick_up": ("pick up", "pick", "take", "grasp", "lift", "get", "lift up"),
    "place": ("put", "place", "set", "put down", "set down", "lay", "drop"),
    "move": ("move", "slide", "push", "carry", "bring"),
    "stop": ("stop", "freeze", "wait", "pause", "stop moving"),
    "keep": ("keep", "hold", "maintain"),
    "release": ("release", "let go of", "let go"),
    **{c.name: c.training_words for c in vocabulary.COLOURS},
    **{c.name: c.training_words for c in vocabulary.CATEGORY_INFO},
    "generic": ("object", "thing", "one", "item"),
    "on": ("on", "onto", "on top of"),
    "in": ("in", "into", "inside"),
    "above": ("above", "over"),
    "under": ("under", "below"),
    "near": ("near", "close to", "by"),
    "next_to": ("next to", "beside"),
    "left_of": ("to the left of", "left of", "on the left of"),
    "right_of": ("to the right of", "right of", "on the right of"),
    "in_front_of": ("in front of",),
    "behind": ("behind", "in back of"),
    "between": ("between", "in between"),
    "touching": ("touching", "against", "right against"),
    "surrounded_by": ("surrounded by", "encircled by"),
    "away_from": ("away from", "far from"),
    "toward": ("toward", "towards", "closer to"),
    "at": ("to", "over to"),
    "member_of": ("of",),
    "slow": ("slowly", "slow", "carefully", "gently", "more slowly"),
    "fast": ("quickly", "fast", "faster", "rapidly"),
    "upright": ("upright", "vertical", "straight"),
    "sideways": ("sideways", "horizontal"),
    "upside_down": ("upside down",),
    "little": ("a little", "a bit", "slightly", "a little bit"),
    "lot": ("a lot", "far"),
}

HELD_OUT_WORDS: dict[str, tuple[str, ...]] = {
    "pick_up": ("grab", "fetch"),
    "place": ("park",),
    "move": ("shift",),
    "stop": ("halt", "cease"),
    "red": ("crimson",),
    "block": ("cuboid",),
    "cup": ("teacup",),
    "slow": ("gradually",),
    "near": ("nearby",),
}
"""Synonyms only the held-out test set uses (never a seed, never in a training sentence)."""


def _check_held_out_words_are_unseen() -> None:
    seeds = {w for words in SEEDS.values() for phrase in words for w in phrase.split()}
    trained = {w for words in TRAIN_WORDS.values() for phrase in words for w in phrase.split()}
    for value, words in HELD_OUT_WORDS.items():
        for phrase in words:
            for w in phrase.split():
                assert w not in seeds and w not in trained, f"held-out word {w!r} ({value}) is also seen"


_check_held_out_words_are_unseen()

# ---------------------------------------------------------------------------------------------
# Part-of-speech tags (a coarse set of our own, made for the phrase grammar in parsing.py):
TAGS = (
    "VB",  # verb
    "RP",  # verb particle: pick *up*, set *down*, let *go*
    "NEG",  # not, n't, never, no
    "AUX",  # do, does, could, can, would, will, please-like auxiliaries
    "DT",  # the, a, an, that, this, these, those, any, some, each
    "PRP",  # it, them, you, me, this (as a pronoun is DT)
    "PRPS",  # your, my, its
    "CD",  # numbers: two, 20, half
    "UNIT",  # cm, inches, metres
    "AMT",  # little, bit, lot (in "a little", "a lot")
    "ORD",  # first, second, third, last
    "JJS",  # superlatives and selectors: closest, leftmost, only, middle
    "JJ",  # adjectives: red, crimson, big
    "NN",  # nouns
    "NNS",  # plural nouns
    "IN",  # prepositions
    "RB",  # adverbs: slowly, just, carefully
    "DIR",  # direction words: left, right, up, down, forward, back
    "LOC",  # there, here
    "CC",  # and, but, then
    "PUNCT",  # , . ! ?
    "UH",  # please, ok, hey, robot (vocatives and fillers)
    "WRB",  # when, while, once
    "BE",  # is, are, 's (in relative clauses: "the block that is next to the cup")
    "WDT",  # which, who (relative pronouns; "that" stays DT)
)

CLOSED_CLASS_TAGS: dict[str, str] = {}
for _tag, _words in {
    "NEG": "not n't never no",
    "AUX": "do does did could can would will should must ca wo",
    "DT": "the a an that this these those any some each another other",
    "PRP": "it them you me yourself i we us him her they",
    "PRPS": "your my its our their his",
    "CD": "one two three four five six seven eight nine ten half quarter zero",
    "UNIT": "cm centimeter centimeters centimetre centimetres mm millimeter millimeters millimetres "
    "m meter meters metre metres inch inches in. foot feet ft",
    "AMT": "little bit lot tad",
    "ORD": "first second third fourth fifth last 2nd 3rd 4th 5th 1st",
    "JJS": "closest nearest farthest furthest leftmost rightmost frontmost backmost middle only "
    "biggest largest smallest tallest shortest tiniest topmost bottommost lone isolated lonely",
    "JJ": "big large small tiny huge tall short",  # size adjectives, never verbs ("tiny blue one")
    "BE": "is are 's was be",
    "WDT": "which who",
    "IN": "on onto in into inside of to from near by next beside behind between above over under "
    "below beneath toward towards away far at with like alongside atop",
    "LOC": "there here",
    "CC": "and but then",
    "PUNCT": ", . ! ? ; :",
    "UH": "please ok okay hey robot fetch_robot thanks um uh umm hmm alright yeah well",
    "WRB": "when while once",
}.items():
    for _w in _words.split():
        CLOSED_CLASS_TAGS[_w] = _tag
# Words that are tagged by context (the perceptron decides): "one" (CD or NN), "in" (IN or UNIT),
# "left"/"right" (DIR), "up"/"down" (RP or DIR), "back", "far", "close".
for _ambiguous in ("one", "in", "far", "can", "fetch_robot"):
    CLOSED_CLASS_TAGS.pop(_ambiguous, None)

NUMBER_WORDS = {
    "zero": 0.0,
    "one": 1.0,
    "two": 2.0,
    "three": 3.0,
    "four": 4.0,
    "five": 5.0,
    "six": 6.0,
    "seven": 7.0,
    "eight": 8.0,
    "nine": 9.0,
    "ten": 10.0,
    "fifteen": 15.0,
    "twenty": 20.0,
    "thirty": 30.0,
    "half": 0.5,
    "quarter": 0.25,
}

UNIT_METRES = {
    "cm": 0.01,
    "centimeter": 0.01,
    "centimeters": 0.01,
    "centimetre": 0.01,
    "centimetres": 0.01,
    "mm": 0.001,
    "millimeter": 0.001,
    "millimeters": 0.001,
    "millimetres": 0.001,
    "m": 1.0,
    "meter": 1.0,
    "meters": 1.0,
    "metre": 1.0,
    "metres": 1.0,
    "inch": 0.0254,
    "inches": 0.0254,
    "in": 0.0254,
    "foot": 0.3048,
    "feet": 0.3048,
    "ft": 0.3048,
}
"""Length units -> metres (the only place units other than SI appear)."""

VIEW_PHRASES = {
    "speaker": (
        "from my point of view",
        "from my perspective",
        "from where i 'm standing",
        "from where i stand",
        "as i see it",
        "from my side",
    ),
    "robot": (
        "from your point of view",
        "from your perspective",
        "from where you are",
        "as you see it",
        "from your side",
        "from the robot 's point of view",
    ),
}
"""Afterthoughts that say whose view a relation or selector is in ("behind the cup, from where I'm standing")."""

REGION_WORDS = frozenset(
    {
        "left",
        "right",
        "front",
        "back",
        "top",
        "bottom",
        "middle",
        "center",
        "centre",
        "far",
        "near",
        "edge",
        "corner",
        "rear",
    }
)
"""Words that name where on the table a region is ("the left side", "the far edge", "the middle")."""
REGION_NOUNS = frozenset({"side", "edge", "end", "corner", "part", "area", "border", "rim", "corners", "edges"})
"""Nouns of a part of the table ("side", "edge", "corner")."""
REGION_HEAD_WORDS = REGION_WORDS | REGION_NOUNS
"""Head nouns of a noun phrase that can name a part of the table ("the edge", "your left side"):
only such a phrase is offered the table regions as groundings (which region is learned)."""

GROUP_NOUNS = frozenset({"pair", "cluster", "group", "bunch", "pile", "clump", "couple", "huddle"})
"""Head nouns of a noun phrase that can name a cluster of objects ("the pair of yellows"): with one
as the landmark of "in" / "of", selectors count among the object's cluster mates."""
ROW_NOUNS = frozenset({"row", "rows", "line", "lines"})
"""Head nouns of a noun phrase that can name a row of objects ("the row nearest you"): with one
as the landmark of "in" / "of", selectors count among the object's row mates."""
STACK_NOUNS = frozenset({"stack", "stacks", "tower", "towers"})
"""Head nouns of a noun phrase that can name a stack ("the tall stack"): with one as the landmark
of "in" / "of", selectors count among the object's stack mates ("the top block of the stack")."""

STOP_WORDS = frozenset({"the", "a", "an", "please", "ok", "okay", "hey", ",", ".", "!", "?", "robot"})
"""Words left out of similarity features (they carry no meaning a seed word could match)."""
