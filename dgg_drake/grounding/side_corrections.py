"""A correction that says only the side again: "no, I meant from your left", "no, the other way
round, from my right" after "pick up the third block from my left in the back row".

Said as the previous sentence with its side phrase replaced ("pick up the third block from your
left in the back row"), so the factors read the whole description again with the new side, as
`discourse.correct_previous` does for a corrected noun phrase. Only a line that is a correction
(it opens with a correction word, or the front end saw one) and says nothing but the side phrase
and correction words is rewritten; the previous sentence must hold a side phrase with the same
preposition ("from", "on", "to").
"""

from __future__ import annotations

from collections.abc import Sequence

SIDE_PREPOSITIONS = frozenset({"from", "on", "to"})
SIDE_OWNERS = frozenset({"my", "your", "the"})
SIDES = frozenset({"left", "right"})
CORRECTION_WORDS = frozenset({"no", "nope", "sorry", "oops", "wait", "actually"})
"""Words that open a correction."""
SAID_AROUND = frozenset({",", ".", "i", "meant", "mean", "the", "other", "way", "round", "around", "instead"})
"""Words a side correction may say besides the side phrase ("I meant", "the other way round")."""


def _side_phrases(tokens: Sequence[str]) -> list[int]:
    """Start indices of the "from my left" / "on your right" / "to the left" phrases of `tokens`."""
    return [
        k
        for k in range(len(tokens) - 2)
        if tokens[k] in SIDE_PREPOSITIONS and tokens[k + 1] in SIDE_OWNERS and tokens[k + 2] in SIDES
    ]


def correct_side(sentence: list[str], previous: Sequence[str], correcting: bool = False) -> list[str]:
    """`previous` with its side phrase replaced by the one `sentence` corrects it to, or `sentence`.

    Args:
        sentence: The line's tokens (after the front end's wrappers).
        previous: The previous line's tokens as the parser read them.
        correcting: The front end saw a correction word the wrappers dropped ("sorry, I meant").
    """
    said = _side_phrases(sentence)
    if len(said) != 1 or not previous:
        return sentence
    start = said[0]
    rest = [*sentence[:start], *sentence[start + 3 :]]
    if not (correcting or any(w in CORRECTION_WORDS for w in rest)):
        return sentence
    if any(w not in CORRECTION_WORDS and w not in SAID_AROUND for w in rest):
        return sentence
    new = sentence[start : start + 3]
    before = [k for k in _side_phrases(previous) if previous[k] == new[0]]
    if len(before) != 1 or list(previous[before[0] : before[0] + 3]) == new:
        return sentence
    k = before[0]
    return [*previous[:k], *new, *previous[k + 3 :]]
