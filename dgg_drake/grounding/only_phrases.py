"""A description that says its object is the only one, or alone, in words the corpus does not write
(called from frontend.FrontEnd._strip_wrappers on every command sentence):

    "the only thing on the plate"           -> "the thing on the plate"
    "the only block on top of something"    -> "the block on top of another object"
    "the orange block that is n't near anything else" -> "the orange block that 's by itself"

The corpus's "only" (Select("only")) says that the description's colour and kind fit one object;
a place said after the noun is not part of what it compares, so "the only thing on the plate"
fitted nothing. Without "only" the place picks the object out, and the grounding still asks when
it fits several. "something" as a landmark is the corpus's "another object", and not being near
anything is standing by itself (Select("alone")). Which object the learned factors decide.
"""

from __future__ import annotations

from dgg_drake import vocabulary

_HEADS = frozenset(vocabulary.category_words()) | {"thing", "object", "one", "item"}
_DESCRIBING = frozenset(vocabulary.colour_words()) | {"big", "small", "little", "large", "tall", "short"}
_PLACE_STARTS = frozenset(
    {"on", "in", "inside", "near", "next", "by", "beside", "behind", "under", "at", "that", "which"}
)
_SOMETHING = frozenset({"something", "anything"})
_PREPOSITION_BEFORE = frozenset({"of", "on", "near", "to", "by", "beside", "behind", "under", "in"})
_NOT_NEAR = (
    ("near",),
    ("next", "to"),
    ("by",),
    ("close", "to"),
    ("beside",),
    ("touching",),
)
_NEGATED_LEADS = (
    ("that", "is", "n't"),
    ("that", "is", "not"),
    ("that", "'s", "not"),
    ("which", "is", "n't"),
    ("which", "is", "not"),
    ("not",),
)


def _only_with_a_place(tokens: list[str]) -> list[str]:
    for i in range(len(tokens) - 2):
        if tokens[i] != "only" or (i and tokens[i - 1] not in ("the", "an", "a")):
            continue
        j = i + 1
        while j < len(tokens) and tokens[j] in _DESCRIBING:
            j += 1
        if j + 1 < len(tokens) and tokens[j] in _HEADS and tokens[j + 1] in _PLACE_STARTS:
            return [*tokens[:i], *tokens[i + 1 :]]
    return tokens


def _not_near_anything(tokens: list[str]) -> list[str]:
    for i in range(1, len(tokens)):
        for lead in _NEGATED_LEADS:
            k = i + len(lead)
            if tuple(tokens[i:k]) != lead or tokens[i - 1] not in _HEADS:
                continue
            for near in _NOT_NEAR:
                m = k + len(near)
                if tuple(tokens[k:m]) == near and tokens[m : m + 1] in (["anything"], ["any", "other"]):
                    end = m + 1 + (tokens[m + 1 : m + 2] == ["else"])
                    if tokens[m] == "any":
                        end = m + 3  # "any other block"
                    return [*tokens[:i], "that", "'s", "by", "itself", *tokens[end:]]
    return tokens


def _something_as_landmark(tokens: list[str]) -> list[str]:
    out = list(tokens)
    for i in range(1, len(tokens)):
        if tokens[i] == "something" and tokens[i - 1] in _PREPOSITION_BEFORE:
            out[i : i + 1] = ["another", "object"]
            return out
    return tokens


def only_phrases(tokens: list[str]) -> list[str]:
    """The rewrites of the module docstring."""
    if "only" not in tokens and _SOMETHING.isdisjoint(tokens):
        return tokens
    return _something_as_landmark(_not_near_anything(_only_with_a_place(tokens)))
