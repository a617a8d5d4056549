"""What a person wants done to an object, said with a participle: "I'd like the block put on the plate".

A request frame ("I'd like", "I want", "I need") is dropped by the front end and leaves a noun
phrase; when the speaker says what is to be done to the object, a participle or "to go" follows
it: "the block put on the white plate", "that red block , the one on top of the small box , moved
onto the book", "the blue can next to it , picked up and put into the red bowl", "the blue block
that is closer to you to go in the bowl". The corpus says these as commands ("put the block on
the white plate"); `as_command` rewrites them so, in the person's words. It never decides which
object or place is meant: the learned factors ground the rewritten command.

    as_command("the block put on the white plate".split())
        # -> "put the block on the white plate"
"""

from __future__ import annotations

from collections.abc import Sequence

from dgg_drake.grounding.discourse import PLACE_PREPOSITIONS
from dgg_drake.grounding.setup_sentences import DETERMINERS

PARTICIPLES = {
    "put": "put",
    "moved": "move",
    "placed": "place",
    "set": "set",
    "dropped": "drop",
    "taken": "take",
    "picked": "pick",
    "brought": "bring",
    "carried": "carry",
    "stacked": "stack",
    "shifted": "shift",
    "slid": "slide",
}
"""Past participles of the command verbs, with the imperative the corpus says."""
_PLACE_WORDS = PLACE_PREPOSITIONS | {"onto", "into", "over", "up", "off", "down", "back"}


def as_command(tokens: Sequence[str]) -> list[str]:
    """A noun phrase followed by a participle of a command verb and a place ("the block put on
    the plate") as the command ("put the block on the plate"); "X to go in Y" as "put X in Y"; "X
    picked up and put into Y" as "pick up X and put it into Y". Other sentences as they are."""
    words = list(tokens)
    if len(words) < 4 or words[0] not in DETERMINERS or words[0] in ("one", "any", "each"):
        return words
    for k in range(2, len(words) - 1):
        word, following = words[k], words[k + 1]
        if word == "to" and following == "go" and k + 2 < len(words) and words[k + 2] in _PLACE_WORDS:
            verb, rest = ["put"], words[k + 2 :]
        elif word in PARTICIPLES and following in _PLACE_WORDS and words[k - 1] not in ("to", "is", "are", "be", "'s"):
            verb, rest = [PARTICIPLES[word]], words[k + 1 :]
            if following in ("up", "off", "down") and word in ("picked", "taken"):
                verb, rest = [PARTICIPLES[word], following], words[k + 2 :]
        else:
            continue
        noun_phrase = words[:k]
        while noun_phrase and noun_phrase[-1] in (",", "and"):
            noun_phrase.pop()
        if not noun_phrase or any(w in PARTICIPLES and w != "set" for w in noun_phrase):
            return words
        if rest[:1] == ["and"] and len(rest) > 2 and rest[1] in PARTICIPLES and rest[2] in _PLACE_WORDS:
            rest = ["and", PARTICIPLES[rest[1]], "it", *rest[2:]]  # "picked up and put into the bowl"
        return [*verb, *noun_phrase, *rest]
    return words
