"""Where a thing goes, said as the corpus says a placement: "that one can go on the plate" ->
"put that one on the plate".

People say where an object belongs rather than what to do with it: "the little one goes in the
box", "that one can go on the plate over on my right", "the cup should go next to the bowl".
The corpus says a placement with its verb first ("put the cup next to the bowl"), so

    goes_as_put(tokens)     # "the small one goes in the box" -> "put the small one in the box"

writes such a sentence (a noun phrase, an optional modal, "go"/"goes", a place) that way. It
only reorders what was said and names the corpus's placing verb; which object and which place
are left to the learned factors.
"""

from __future__ import annotations

from collections.abc import Sequence

from dgg_drake import vocabulary
from dgg_drake.grounding.discourse import PLACE_PREPOSITIONS
from dgg_drake.grounding.setup_sentences import singular

__all__ = ["goes_as_put"]

_STARTS = frozenset({"the", "that", "this", "it"})
_GO = frozenset({"go", "goes"})
_MODALS = (
    ("can",),
    ("should",),
    ("could",),
    ("will",),
    ("needs", "to"),
    ("has", "to"),
    ("must",),
    ("is", "going", "to"),
)
_CATEGORY_WORDS = vocabulary.category_words()
_NOUN_PHRASE_BREAKS = frozenset({",", "and", "then", "but", "is", "'s", "are"})


def _names_object(words: Sequence[str]) -> bool:
    return words == ["it"] or any(w in ("one", "ones") or singular(w) in _CATEGORY_WORDS for w in words)


def goes_as_put(tokens: list[str]) -> list[str]:
    """ "NP (can / should / will ...) go(es) PLACE ..." -> "put NP PLACE ..."; other sentences
    as they are."""
    if not tokens or tokens[0] not in _STARTS or _GO.isdisjoint(tokens):
        return tokens
    k = next(k for k, w in enumerate(tokens) if w in _GO)
    noun_phrase_end = k
    for modal in _MODALS:
        n = len(modal)
        if tuple(tokens[k - n : k]) == modal:
            noun_phrase_end = k - n
            break
    noun_phrase = tokens[:noun_phrase_end]
    if (
        not noun_phrase
        or not _NOUN_PHRASE_BREAKS.isdisjoint(noun_phrase)
        or not _names_object(noun_phrase)
        or k + 2 >= len(tokens)
        or tokens[k + 1] not in PLACE_PREPOSITIONS
    ):
        return tokens
    return ["put", *noun_phrase, *tokens[k + 1 :]]
