"""An object said without a noun, as the whole object of a command, read in the corpus's words:

- a demonstrative ("put that in the bowl", "place this on the plate", "pick that up") is "it", the
  object in the gripper or the one the conversation last picked. The corpus writes "it" for both;
  the model had learnt no grounding for a bare "that", which it read as a place ("there"), leaving
  the placement without an object;
- a free relative ("grab whatever is farthest from me", "take whatever's closest") is "the thing
  that ...", which the model reads as a description of any object.

Only right after a command verb (or its particle: "pick up that") does either count; a
demonstrative also only before the end, a comma, a place preposition or a particle: "that block",
"that one", "this red cup" describe an object and stay, and the set-up sentences' "that one" has
been resolved before this runs (frontend.py).
"""

from __future__ import annotations

from collections.abc import Sequence

from dgg_drake.grounding.chatter import _is_command_verb as is_command_verb
from dgg_drake.grounding.discourse import PLACE_PREPOSITIONS

DEMONSTRATIVES = frozenset({"this", "that"})
_PARTICLES = frozenset({"up", "down", "over", "away", "back"})
_AFTER_DEMONSTRATIVE = PLACE_PREPOSITIONS | _PARTICLES | {",", "there", "here", "and", "then", "please", "slowly"}


def bare_objects_in_corpus_words(tokens: Sequence[str]) -> list[str]:
    """`tokens` with a bare object of a command verb in the corpus's words (module docstring)."""
    out: list[str] = []
    for k, word in enumerate(tokens):
        if k and _after_command_verb(tokens, k):
            if word in DEMONSTRATIVES and (k + 1 == len(tokens) or tokens[k + 1] in _AFTER_DEMONSTRATIVE):
                out.append("it")
                continue
            if word == "whatever" and tokens[k + 1 : k + 2] in (["is"], ["'s"]):
                out.extend(("the", "thing", "that"))
                continue
        out.append(word)
    return out


def _after_command_verb(tokens: Sequence[str], k: int) -> bool:
    before = tokens[k - 1]
    return is_command_verb(before) or before in _PARTICLES and k > 1 and is_command_verb(tokens[k - 2])
