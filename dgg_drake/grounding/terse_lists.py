"""A terse command said as a list of what picks the object out: "green, my left end, row closest
to me" -> "the green one at my left end in the row closest to me".

Someone in a hurry names the object and then each thing that narrows it down, with commas
between and no verb or preposition: a colour (or a noun phrase), whose end or side ("my left
end", "your right"), the row ("row closest to me", "back row"), a superlative ("nearest me").
The corpus says the same as one noun phrase, each part with its preposition, so

    terse_list(tokens)      # the list as one noun phrase, or `tokens` when it is not such a list

writes it that way. Only a sentence whose every part is one of those kinds is rewritten (a part
of another kind leaves the whole as it was); which object is meant is left to the learned factors.
"""

from __future__ import annotations

from collections.abc import Sequence

from dgg_drake import vocabulary
from dgg_drake.grounding import lexicon
from dgg_drake.grounding.setup_sentences import DETERMINERS, singular
from dgg_drake.grounding.token_parts import segments

__all__ = ["terse_list"]

_COLOUR_WORDS = vocabulary.colour_words()
_CATEGORY_WORDS = vocabulary.category_words()
_SIZE_WORDS = frozenset({"big", "small", "large", "tall", "short"})
_ROW_NOUNS = lexicon.ROW_NOUNS
_SIDES = frozenset({"left", "right"})
_SUPERLATIVES = frozenset({"closest", "nearest", "farthest", "furthest", "leftmost", "rightmost"})


def _head(part: Sequence[str]) -> list[str] | None:
    """The list's first part as a definite noun phrase ("green" -> "the green one"), or None."""
    words = list(part[1:]) if part[0] in ("the", "a") else list(part)
    if not words or not all(w in _COLOUR_WORDS or w in _SIZE_WORDS for w in words[:-1]):
        return None
    last = words[-1]
    if last in _COLOUR_WORDS or last in _SIZE_WORDS:
        return ["the", *words, "one"]
    if (last in _CATEGORY_WORDS or last == "one") and singular(last) == last:
        return ["the", *words]
    return None


def _narrowing(part: Sequence[str]) -> list[str] | None:
    """A later part with the preposition it is said with in a noun phrase, or None."""
    if part[0] in ("my", "your") and part[1:2] and part[1] in _SIDES and len(part) <= 3:
        return ["at" if part[-1] == "end" else "on", *part]  # "my left end", "your right"
    words = list(part[1:]) if part[0] in DETERMINERS else list(part)
    if _ROW_NOUNS.intersection(words[:2]) and not _ROW_NOUNS.intersection(words[2:]):
        return ["in", "the", *words]  # "row closest to me", "the back row"
    if part[0] in _SUPERLATIVES and len(part) <= 4:
        return list(part)  # "nearest me"
    return None


def terse_list(tokens: list[str]) -> list[str]:
    """ "green , my left end , row closest to me" -> "the green one at my left end in the row
    closest to me"; a sentence that is not such a list is returned as it is."""
    if tokens.count(",") < 2:
        return tokens
    parts = segments(tokens)
    if not all(parts):
        return tokens
    head = _head(parts[0])
    if head is None:
        return tokens
    out = head
    for part in parts[1:]:
        narrowing = _narrowing(part)
        if narrowing is None:
            return tokens
        out = [*out, *narrowing]
    return out
