"""Self-corrections inside one line: a sentence that takes back the command said before it.

People correct themselves while they type: "put it in the bowl... no wait, the plate", "put it
on the plate. wait, no, into the bowl", "put it in the bowl. actually no, on the plate". A line
that starts so corrects the line before it (frontend.py's `previous`); a sentence inside the line
that starts so corrects the sentence before it in the same way, so the command said first is not
the task any more: frontend.py calls `take_back` for such a sentence, which drops the command
it replaces and says the correction as that command with the part corrected (discourse.py's
`correct_previous`: "the plate" after "put it in the bowl" -> "put it on the plate"), or leaves
a fragment ("on the plate") for the fragment rewrite to complete with the verb it implies.

    opens_correction(["actually", "no", ",", "on", "the", "plate"])    # True
    take_back([["put", "it", "in", "the", "bowl"]], ["the", "plate"], tags_of)
        # -> ([], ["put", "it", "on", "the", "plate"])

Only words are moved or dropped; which object and place are meant is left to the learned factors.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence

from dgg_drake.grounding import discourse
from dgg_drake.grounding.chatter import _VERB_SENSES
from dgg_drake.grounding.frontend_rules import _CORRECTION_WORDS, _FILLERS

_PLACE_STARTS = discourse.PLACE_PREPOSITIONS | {"into", "onto", "not"}


def opens_correction(sentence: Sequence[str]) -> bool:
    """Whether a sentence (as typed, before wrappers are dropped) starts with a correction word
    ("no", "wait", "actually", "sorry", ...) or "I meant"."""
    said = [t for t in sentence if t not in _FILLERS and t != ","][:2]
    return bool(said) and (said[0] in _CORRECTION_WORDS or tuple(said) in (("i", "meant"), ("i", "mean")))


def take_back(
    before: list[list[str]], correction: list[str], tags_of: Callable[[list[str]], list[str]]
) -> tuple[list[list[str]], list[str]]:
    """The sentences said before a correcting sentence, without the command it takes back, and
    the correcting sentence as what it now says.

    The sentence before is taken back when it is a command (it starts with a command verb) and
    the correction can stand in its place: it is that command with a noun phrase replaced
    (`discourse.correct_previous`), it is a command itself, it is a place or a "not ..." fragment
    (completed later as a placement of "it"), or the command taken back only picks something up
    (a bare noun phrase then is the request for another object). Otherwise both are kept.

    Args:
        before: The sentences of the line so far (normalised tokens).
        correction: The correcting sentence, its correction words already dropped.
        tags_of: Tokens -> part-of-speech tags (the front end's tagger).
    Returns:
        (the sentences before, the correcting sentence), either unchanged or rewritten.
    """
    said = list(correction)
    while said and (said[0] in _CORRECTION_WORDS or said[0] == ","):
        said = said[1:]  # "no , on the plate": what is left after "wait , no" says the new command
    if not before or not said or not before[-1]:
        return before, correction
    taken = before[-1]
    sense = _VERB_SENSES.get(taken[0])
    if sense is None:
        return before, correction
    corrected = discourse.correct_previous(said, tags_of(said), taken, True)
    if corrected is not said:
        return before[:-1], corrected
    if said[0] in _VERB_SENSES or said[0] in _PLACE_STARTS or sense == "pick_up":
        return before[:-1], said
    return before, correction


def without_repeats(sentences: list[list[str]]) -> list[list[str]]:
    """The sentences without one said again right after itself ("put it on the plate . put it
    on the plate", after a correction said the same first)."""
    out: list[list[str]] = []
    for sentence in sentences:
        if not out or sentence != out[-1]:
            out.append(sentence)
    return out
