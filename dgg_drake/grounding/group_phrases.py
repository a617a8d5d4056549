"""Words said of a group or a stack that the corpus says otherwise, rewritten before parsing (called
from view_phrases._side_perspective, which frontend.py runs on every command sentence):

    "the block off the top of the tower"        -> "the block on top of the tower"
    "the red block off the short stack"          -> "the red block from the short stack"
    "the two yellow blocks that are touching"    -> "the pair of yellow blocks"

They only write the person's words in the corpus's form; which group or block is meant the
learned factors and the scene's geometry decide.
"""

from __future__ import annotations

from dgg_drake import vocabulary

_STACK_NOUNS = frozenset({"stack", "stacks", "tower", "towers"})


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
)
"""What two objects standing together are said to be doing (after "the two yellow blocks")."""


def _two_together(tokens: list[str]) -> list[str]:
    """ "the two <colours> <nouns> that are touching / side by side / next to each other" -> "the
    pair of <colours> <nouns>", the corpus's name of two of a colour standing together."""
    if "two" not in tokens:
        return tokens
    for i in range(len(tokens) - 2):
        if tokens[i : i + 2] != ["the", "two"]:
            continue
        k = i + 2
        while k < len(tokens) and tokens[k] in _COLOUR_WORDS:
            k += 1
        if k == i + 2 or k >= len(tokens) or not tokens[k].endswith("s"):
            continue
        for said in _TOGETHER:
            if tuple(tokens[k + 1 : k + 1 + len(said)]) == said:
                return [*tokens[:i], "the", "pair", "of", *tokens[i + 2 : k + 1], *tokens[k + 1 + len(said) :]]
    return tokens


def group_phrases(tokens: list[str]) -> list[str]:
    """The rewrites of the module docstring, in order."""
    return _two_together(_off_a_stack(tokens))
