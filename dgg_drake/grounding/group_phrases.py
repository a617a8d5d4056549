"""Words said of a group or a stack that the corpus says otherwise, rewritten before parsing (called
from view_phrases._side_perspective, which frontend.py runs on every command sentence):

    "the block off the top of the tower"        -> "the block on top of the tower"
    "the red block off the short stack"          -> "the red block from the short stack"
    "the two yellow blocks that are touching"    -> "the pair of yellow blocks"
    "the little square of four green blocks"     -> "the little group of four green blocks"
    "the 2 yellows together"                      -> "the pair of yellows"
    "the blue one that 's closer to me"           -> "the blue one that 's closest to me"
    "the pair of yellows"                         -> "the pair of yellow ones"
    "the pair of yellows , the one on your right" -> "the one on your right in the pair of yellows"
    "the surrounded blue block"                   -> "the blue block that is surrounded by things"

They only write the person's words in the corpus's form; which group or block is meant the
learned factors and the scene's geometry decide.
"""

from __future__ import annotations

from dgg_drake import vocabulary
from dgg_drake.grounding import lexicon
from dgg_drake.grounding.parse_words import _COMMAND_WORD_SENSES
from dgg_drake.grounding.token_parts import segments

_STACK_NOUNS = frozenset({"stack", "stacks", "tower", "towers"})
_COMMAND_WORDS = frozenset(_COMMAND_WORD_SENSES) | {"give", "hand", "get", "bring", "fetch"}
"""First words of a command's verb ("take", "pick", "give me"), said before a group's member."""


def _off_a_stack(tokens: list[str]) -> list[str]:
    """ "off" said of a stack, as the corpus says it: "the block off the top of the tower" -> "the
    block on top of the tower" (the block that is on top), "take the red block off the short stack"
    -> "... from the short stack" (a member of it). "off the box" or "off the plate" (a support)
    stays: the block is on it."""
    if "off" not in tokens:
        return tokens
    out, i = [], 0
    while i < len(tokens):
        # "take it off the top of the stack" keeps its "off": "it ... on top of" would place it.
        if tokens[i] == "off" and tokens[i + 1 : i + 4] == ["the", "top", "of"] and tokens[i - 1 : i] != ["it"]:
            out += ["on", "top", "of"]
            i += 4
            continue
        if tokens[i] == "off" and any(w in _STACK_NOUNS for w in tokens[i + 1 : i + 4]):
            out.append("from")
        else:
            out.append(tokens[i])
        i += 1
    return out


_COLOUR_WORDS = vocabulary.colour_words()
_TOGETHER = (
    ("that", "are", "touching", "each", "other"),
    ("that", "are", "touching"),
    ("that", "are", "side", "by", "side"),
    ("that", "are", "right", "next", "to", "each", "other"),
    ("that", "are", "next", "to", "each", "other"),
    ("touching", "each", "other"),
    ("side", "by", "side"),
    ("right", "next", "to", "each", "other"),
    ("next", "to", "each", "other"),
    ("that", "are", "close", "together"),
    ("that", "are", "bunched", "together"),
    ("that", "are", "packed", "together"),
    ("that", "are", "close", "to", "each", "other"),
    ("that", "are", "together"),
    ("close", "together"),
    ("bunched", "together"),
    ("close", "to", "each", "other"),
)
"""What objects standing together are said to be doing (after "the two yellow blocks")."""
_COUNTED = {"two": None, "three": "three", "four": "four", "five": "five", "2": None, "3": "three", "4": "four"}
"""Counts of objects said to stand together: two are the corpus's "pair", more a "group of" that many."""
_SIDE_AFTER = frozenset({"left", "right"})


def _two_together(tokens: list[str]) -> list[str]:
    """ "the two <colours> <nouns> that are touching / side by side / next to each other" -> "the
    pair of <colours> <nouns>", the corpus's name of two standing together; "the four green blocks
    that are bunched together" -> "the group of four green blocks". A side said after the noun
    stays with it ("those two green blocks on my left that are close together" -> "the pair of
    green blocks on my left")."""
    if _COUNTED.keys().isdisjoint(tokens):
        return tokens
    for i in range(len(tokens) - 2):
        if tokens[i] not in ("the", "those", "these") or tokens[i + 1] not in _COUNTED:
            continue
        k = i + 2
        while k < len(tokens) and tokens[k] in _COLOUR_WORDS:
            k += 1
        if k >= len(tokens) or not tokens[k].endswith("s") or (k == i + 2 and tokens[k] not in _NOUN_AFTER):
            continue
        side = 3 if tokens[k + 1 : k + 2] == ["on"] and tokens[k + 3 : k + 4] and tokens[k + 3] in _SIDE_AFTER else 0
        for said in _TOGETHER:
            after = k + 1 + side
            if tuple(tokens[after : after + len(said)]) == said:
                count = _COUNTED[tokens[i + 1]]
                group = ["the", "pair", "of"] if count is None else ["the", "group", "of", count]
                return [*tokens[:i], *group, *tokens[i + 2 : after], *tokens[after + len(said) :]]
    return tokens


_SHAPE_GROUP_NOUNS = frozenset({"square", "clump", "huddle", "knot", "clutch"})
"""Nouns people name a group of objects by (its shape or its closeness), said as the corpus's "group"
(words the corpus does not write)."""
_AFTER_A_GROUP = frozenset(
    {"of", ",", ".", "?", "!", ";", "and", "around", "in", "on", "near", "by", "at", "with", "to", "that", "which"}
)
_BEFORE_A_GROUP = frozenset({"the", "that", "this", "a", "little", "small", "tight", "big", "whole"})


def _shape_groups(tokens: list[str]) -> list[str]:
    """ "the square of four green blocks" -> "the group of four green blocks", "part of the
    ring" -> "part of the group": a group named by its shape, as a noun (after a determiner or a
    size word, before "of", a preposition or the end; "the square block" stays)."""
    if _SHAPE_GROUP_NOUNS.isdisjoint(tokens):
        return tokens
    out = list(tokens)
    for i, w in enumerate(tokens):
        if w not in _SHAPE_GROUP_NOUNS or i == 0 or tokens[i - 1] not in _BEFORE_A_GROUP:
            continue
        after = tokens[i + 1] if i + 1 < len(tokens) else None
        if after is None or after in _AFTER_A_GROUP:
            out[i] = "group"
    return out


_PLURAL_COLOURS = frozenset(colour + "s" for colour in _COLOUR_WORDS)


def _counted_together(tokens: list[str]) -> list[str]:
    """ "the 2 yellows together" / "the two yellows next to each other" -> "the pair of yellows"."""
    if "together" not in tokens and "other" not in tokens:
        return tokens
    for i in range(len(tokens) - 3):
        if tokens[i] != "the" or tokens[i + 1] not in ("2", "two") or tokens[i + 2] not in _PLURAL_COLOURS:
            continue
        for said in (("together",), *_TOGETHER):
            if tuple(tokens[i + 3 : i + 3 + len(said)]) == said:
                return [*tokens[:i], "the", "pair", "of", tokens[i + 2], *tokens[i + 3 + len(said) :]]
    return tokens


_SUPERLATIVE_OF = {"closer": "closest", "nearer": "nearest", "farther": "farthest", "further": "furthest"}
_RELATIVE_STARTS = (("that", "'s"), ("that", "is"), ("which", "is"), ("which", "'s"))


def _comparative_as_superlative(tokens: list[str]) -> list[str]:
    """ "(of the pair) the one that 's closer to me" -> "... that 's closest to me": choosing
    among a group, a comparative in a relative clause picks the one the superlative picks, and
    the corpus says the superlative (the selector factor reads "that 's closer to" weakly, and a
    group's member nearest the gripper then wins). "move it closer to me" has no relative clause
    and stays."""
    if _SUPERLATIVE_OF.keys().isdisjoint(tokens):
        return tokens
    out = list(tokens)
    for i in range(2, len(tokens) - 1):
        if (
            tokens[i] in _SUPERLATIVE_OF
            and tuple(tokens[i - 2 : i]) in _RELATIVE_STARTS
            and tokens[i + 1] in ("to", "from")
        ):
            out[i] = _SUPERLATIVE_OF[tokens[i]]
    return out


_NOUN_AFTER = vocabulary.category_words().keys() | {"ones", "one", "things", "objects", "blocks", "pieces"}


def _plural_colours(tokens: list[str]) -> list[str]:
    """A colour said as a plural noun, "the pair of yellows", "one of the greens" -> "... yellow
    ones": the learned adjective factor reads "yellows" weakly (a unary of about -5 for yellow,
    against +4 for "yellow" before "ones"), and a group's colour then loses to another group's."""
    if _PLURAL_COLOURS.isdisjoint(tokens):
        return tokens
    out: list[str] = []
    for i, w in enumerate(tokens):
        nxt = tokens[i + 1] if i + 1 < len(tokens) else None
        if w in _PLURAL_COLOURS and nxt not in _NOUN_AFTER:
            out += [w[:-1], "ones"]
        else:
            out.append(w)
    return out


def _group_then_member(tokens: list[str]) -> list[str]:
    """A group named first and a member of it after a comma: "(from) the pair of yellows , the
    one on your right" -> "the one on your right in the pair of yellows" (the corpus's form; said
    as two noun phrases side by side, neither was the object). The member may come with its verb
    ("the pair of green blocks , take the one nearer to me" -> "take the one nearer to me in the
    pair of green blocks"; a group said with "of" or "in" before it and a verb after is a fronted
    place the parser reads already), the group with "one of" before it, and a place of the group
    before both ("in the middle row , the pair of blocks , give me the green one" -> "give me the
    green one in the pair of blocks in the middle row")."""
    if "," not in tokens:
        return tokens
    parts = segments(tokens)
    place: list[str] = []
    if len(parts) == 3 and parts[0][:1] == ["in"] and len(parts[0]) > 2:
        place, parts = parts[0], parts[1:]
    if len(parts) != 2:
        return tokens
    group, member = parts
    if group[:2] == ["one", "of"]:
        group = group[2:]  # "one of the group of four green blocks , the one closest to me"
    start = member.index("the") if "the" in member[:3] else -1
    verb = member[:start] if start > 0 else []
    if verb and (verb[0] not in _COMMAND_WORDS or group[:1] in (["of"], ["from"], ["in"])):
        return tokens  # "of the pair of yellows , take the one on my right": a fronted place already
    if group[:1] in (["of"], ["from"], ["in"]):
        group = group[1:]  # "from the pair of yellows , the one on my left"
    member = member[max(start, 0) :]
    if (
        len(group) < 2
        or group[0] not in ("the", "that")
        or not any(w in lexicon.GROUP_NOUNS for w in group[1:3])
        or member[:1] != ["the"]
        or "one" not in member[1:4]
    ):
        return tokens
    return [*verb, *member, "in", *group, *place]


_SURROUNDED = frozenset({"surrounded", "encircled", "ringed"})
_NOUN_HEADS = frozenset(vocabulary.category_words()) | {"one", "thing", "object"}


def _surrounded_said_alone(tokens: list[str]) -> list[str]:
    """ "the surrounded blue block" -> "the blue block that is surrounded by things", "the blue
    block that is n't surrounded" -> "... that is n't surrounded by things": the corpus says
    "surrounded" only of a relation with what surrounds ("surrounded by the red blocks"); said
    alone it was an adjective or a selector that fits no colour (the unringed blue block was read)."""
    if _SURROUNDED.isdisjoint(tokens):
        return tokens
    for i, w in enumerate(tokens):
        if w not in _SURROUNDED or tokens[i + 1 : i + 2] == ["by"]:
            continue
        if i and tokens[i - 1] == "the":
            k = i + 1
            while k < len(tokens) and tokens[k] in _COLOUR_WORDS:
                k += 1
            if k < len(tokens) and tokens[k] in _NOUN_HEADS:
                return [
                    *tokens[:i],
                    *tokens[i + 1 : k + 1],
                    "that",
                    "is",
                    "surrounded",
                    "by",
                    "things",
                    *tokens[k + 1 :],
                ]
        if i and tokens[i - 1] in ("is", "'s", "not", "n't"):
            return [*tokens[:i], "surrounded", "by", "things", *tokens[i + 1 :]]
    return tokens


def group_phrases(tokens: list[str]) -> list[str]:
    """The rewrites of the module docstring, in order."""
    tokens = _comparative_as_superlative(_shape_groups(_counted_together(_two_together(_off_a_stack(tokens)))))
    return _surrounded_said_alone(_group_then_member(_plural_colours(tokens)))
