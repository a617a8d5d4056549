"""The speaker's leave to choose, said as the corpus says it (called from
frontend.FrontEnd._strip_wrappers on every command sentence, after negative_selection):

    "pick up either block , i do not care which"        -> "pick up one of the blocks"
    "grab any red thing"                                -> "grab one of the red things"
    "grab whichever red thing is easiest for you to reach" -> "grab the red thing that is closest to you"
    "one of the yellow blocks , whichever , i really do not mind" -> "one of the yellow blocks , whichever"

The corpus lets the robot choose only as "one of the <colour> <nouns>" (`corpus.referring`, its
member nearest the gripper, paper Table III); a bare "any block" or "either block" reads as a
description that fits several objects, which is asked about. A comma part saying the speaker does
not mind which is no part of the command (as "whichever" is to chatter.FILLER_SEGMENTS). Which
object is meant the learned factors decide.
"""

from __future__ import annotations

from dgg_drake import vocabulary
from dgg_drake.grounding.setup_sentences import plural
from dgg_drake.grounding.token_parts import join_parts, split_at

_CATEGORY_WORDS = frozenset(vocabulary.category_words())
_DESCRIBING = frozenset(vocabulary.colour_words()) | {"big", "small", "little", "large", "tall", "short"}
_HEADS = _CATEGORY_WORDS | {"thing", "object", "one"}
_CHOOSING = frozenset({"any", "either", "whichever"})
_ENDS = frozenset({",", ".", "please"})
"""What may follow a noun phrase the robot may choose from ("either block , ...")."""
_NOT_MINDING = frozenset(
    tuple(p.split())
    for p in (
        "i do not mind",
        "i really do not mind",
        "i do n't mind",
        "i really do n't mind",
        "i do not mind which",
        "i do n't mind which",
        "i do not care",
        "i do n't care",
        "i do not care which",
        "i do n't care which",
        "i really do not care",
        "i really do n't care",
        "it does not matter",
        "it does n't matter",
        "it does not matter which",
        "it does n't matter which",
        "does not matter",
        "does n't matter",
        "no preference",
    )
)
_EASIEST = (
    ("is", "easiest", "for", "you", "to", "reach"),
    ("is", "easiest", "for", "you", "to", "get"),
    ("is", "easiest", "for", "you", "to", "grab"),
    ("is", "easiest", "to", "reach"),
    ("is", "easiest", "for", "you"),
    ("is", "easiest"),
)
"""How "the one the robot reaches most easily" is said after "whichever X": the one closest to it."""


def _without_not_minding(tokens: list[str]) -> list[str]:
    if "," not in tokens:
        return tokens
    parts = split_at(tokens, (",",))
    kept = [p for p in parts if tuple(p) not in _NOT_MINDING]
    if len(kept) == len(parts) or not any(kept):
        return tokens
    return join_parts(kept)


def _one_of(tokens: list[str]) -> list[str]:
    for i, word in enumerate(tokens):
        if word not in _CHOOSING:
            continue
        j = i + 1
        while j < len(tokens) and tokens[j] in _DESCRIBING:
            j += 1
        if j >= len(tokens) or tokens[j] not in _HEADS:
            continue
        head = tokens[j]
        if word == "whichever":
            for said in _EASIEST:
                if tuple(tokens[j + 1 : j + 1 + len(said)]) == said:
                    return [*tokens[:i], "the", *tokens[i + 1 : j + 1], "that", "is", "closest", "to", "you"] + tokens[
                        j + 1 + len(said) :
                    ]
        if j + 1 < len(tokens) and tokens[j + 1] not in _ENDS:
            continue  # "any red block that is not by the cup": the description goes on
        if head == "one" and j == i + 1:
            continue  # "any one" names no kind: the sentence's other words say what
        nouns = "ones" if head == "one" else "things" if head == "thing" else plural(head)
        return [*tokens[:i], "one", "of", "the", *tokens[i + 1 : j], nouns, *tokens[j + 1 :]]
    return tokens


def free_choice(tokens: list[str]) -> list[str]:
    """The rewrites of the module docstring."""
    if _CHOOSING.isdisjoint(tokens) and "mind" not in tokens and "care" not in tokens and "matter" not in tokens:
        return tokens
    return _one_of(_without_not_minding(tokens))
