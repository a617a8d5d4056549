"""The structure words of the phrase grammar: closed word lists and the base-phrase chunk grammar.

Used by the clause parser (clause_parser.py, noun_phrase_parser.py) and `Parser` (parsing.py). These
lists decide structure only (which words open a relative clause, name a table region, select among
objects); what a phrase means is learned by the factors. Every name is a frozenset, tuple or sorted
list of word tuples, built once at import.
"""

from __future__ import annotations

from dgg_drake.grounding import lexicon
from dgg_drake.grounding.phrase_tree import PhraseNode

# Base-phrase chunker: NLTK RegexpParser over our tags (stage order matters).
_CHUNK_GRAMMAR = r"""
NEGP: {<AUX>?<NEG>+}
DISTP: {<CD>+<DT>?<UNIT>}
       {<DT>?<UNIT>}
       {<DT>?<AMT>+<AMT|NN>?}
"""
_CHUNK_TAGS = frozenset({"NEG", "UNIT", "AMT"})
"""Every chunk of _CHUNK_GRAMMAR holds one of these tags, so a tag sequence with none has no chunk
(parsing.py then skips the chunker; tests/test_grounding_parsing.py checks the grammar)."""

_INTENSIFIERS = frozenset(
    {"just", "very", "really", "directly", "right", "exactly", "much", "more", "even", "straight"}
)
_PLACE_SENSES = frozenset({"place", "move", "release"})


def _is_of_phrase(pp: PhraseNode) -> bool:
    """A prepositional phrase whose preposition is the bare "of"."""
    return pp.kind == "PP" and tuple(pp.words) == ("of",)


_SIDE_WORDS = frozenset({"left", "right", "front", "back"})
_LEVEL_WORDS = frozenset({"top", "bottom"})
"""Words of the end of a stack a selector counts from ("second from the bottom", "on top")."""
_OWNER_NOUNS = frozenset({"robot", "person", "speaker", "user", "human"})
"""Possessors of a perspective: "the robot's left"."""
_REGION_WORDS = lexicon.REGION_WORDS
_REGION_NOUNS = lexicon.REGION_NOUNS
_ALONE_PHRASES = (("off", "by", "itself"), ("on", "its", "own"), ("by", "itself"), ("all", "alone"), ("alone",))
_SIZE_ADJECTIVES = frozenset(
    {"big", "large", "small", "tiny", "huge", "little", "tall", "short", "flat", "lone", "isolated", "lonely"}
)
"""Adjectives that select among the objects the rest of the phrase describes (by size, by standing alone)."""
_ROW_SELECTOR_WORDS = frozenset({"front", "back", "far", "near", "rear", "closer", "nearer", "farther", "further"})
"""Words that select a row before its noun ("the front row", "the far row")."""
_GROUP_NOUNS = frozenset({"pair", "cluster", "group", "bunch", "pile", "clump", "row", "line", "set"})
_TABLE_WORDS = frozenset({"table", "desk"})
_RELATIVE_PRONOUNS = frozenset({"that", "which", "who"})
_LOCATIVE_VERBS = frozenset(
    {
        "sitting",
        "sits",
        "lying",
        "lies",
        "located",
        "placed",
        "standing",
        "stands",
        "positioned",
        "resting",
        "rests",
        "situated",
        "found",
    }
)
"""Verbs of being somewhere, which introduce a reduced relative clause ("the one sitting left of the bowl")."""
_SEL_POST_PREPS = frozenset({"from", "on", "to", "at", "in"})
_ANCHOR_SELECTORS = frozenset(
    {"closest", "nearest", "farthest", "furthest", "close", "near", "closer", "nearer", "farther", "further"}
)
_COMPARATIVES = frozenset({"closer", "nearer", "farther", "further"})
"""Comparatives that select like superlatives in a relative clause ("the cup that's farther from you")."""
_VIEW_PHRASES = sorted(
    (tuple(p.split()) for phrases in lexicon.VIEW_PHRASES.values() for p in phrases), key=lambda p: -len(p)
)
_COMMAND_WORD_SENSES: dict[str, str] = {}
for _command in lexicon.COMMANDS:
    for _phrase in lexicon.TRAIN_WORDS[_command]:
        _COMMAND_WORD_SENSES.setdefault(_phrase.split()[0], _command)

# Multi-word prepositions, longest first (a closed class: the relation they mean is learned).
_MULTIWORD_PREPOSITIONS = sorted(
    {tuple(p.split()) for r in lexicon.RELATIONS for p in lexicon.TRAIN_WORDS[r] if len(p.split()) > 1}
    | {
        ("to", "your", "left", "of"),
        ("to", "your", "right", "of"),
        ("to", "my", "left", "of"),
        ("to", "my", "right", "of"),
        ("on", "top", "of"),
        ("in", "front", "of"),
        ("close", "to"),
        ("closer", "to"),
        ("near", "to"),
        ("next", "to"),
        ("away", "from"),
        ("far", "from"),
        ("out", "of"),
        ("on", "the", "left", "of"),
        ("on", "the", "right", "of"),
        ("to", "the", "left", "of"),
        ("to", "the", "right", "of"),
        ("in", "between"),
        ("surrounded", "by"),
        ("encircled", "by"),
        ("boxed", "in", "by"),
        ("right", "against"),
        ("in", "back", "of"),
        ("over", "to"),
    },
    key=lambda p: -len(p),
)
_SINGLE_PREPOSITIONS = frozenset(
    {
        "on",
        "onto",
        "in",
        "into",
        "inside",
        "of",
        "to",
        "near",
        "by",
        "beside",
        "behind",
        "between",
        "above",
        "touching",
        "over",
        "under",
        "below",
        "beneath",
        "toward",
        "towards",
        "at",
        "alongside",
        "atop",
        "from",
        "nearby",
        "around",
        "across",
        "past",
        "against",
        "within",
        "underneath",
        "off",
    }
)


def _is_plural_colour(word: str) -> bool:
    """ "greens", "yellows", "greys": a colour used as a plural noun."""
    return len(word) > 3 and word.endswith("s") and word[:-1] in lexicon.COLORS or word in ("greys",)
