"""How people say how far and which way a move goes again, in the words the corpus uses.

"another 5 cm toward you", "5 more centimetres", "a bit further to my left", "a bit more. another
5 cm": the extra amount is a distance like any other ("5 cm toward you"), said again after a move;
"further" / "farther" before a way of going only stresses that the move goes on ("a bit further
to my left" is "a bit to my left"), and "further from me" after an amount or a moved pronoun is
the way "away from me" ("push it a little further from me"; after a noun, "the block further
from me", it stays the selector it is). A follow-up that names only an amount and a way ("5 cm
toward you", said after "move the red block 10 cm toward you") moves the object of the
conversation: "move it 5 cm toward you", whose "it" the grounder resolves as for any pronoun.

Only the wording changes: which object, command and direction are meant is still decided by the
factors.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence

from dgg_drake.grounding import lexicon, numbers

_COMPARATIVE_WAYS = frozenset({"further", "farther"})
_AMOUNT_WORDS = frozenset({"bit", "little", "tad", "slightly", "touch"})
_WAY_WORDS = frozenset(
    {
        "to",
        "toward",
        "towards",
        "left",
        "right",
        "up",
        "down",
        "forward",
        "forwards",
        "back",
        "backward",
        "backwards",
        "away",
        "closer",
        "in",
        "over",
    }
)
"""Words that can start a way of going ("to my left", "toward you", "away", "over to the right")."""
_MOVED_PRONOUNS = frozenset({"it", "them", "that", "this"})


def _is_quantity(word: str) -> bool:
    return numbers.read_quantity([word], 0) is not None


def again_amounts(tokens: list[str]) -> list[str]:
    """The amounts of a move said again as plain amounts (see the module docstring): "another 5 cm"
    -> "5 cm", "5 more centimetres" -> "5 centimetres", "a bit further to my left" -> "a bit to my
    left", "a little further from me" -> "a little away from me", and "a bit more ." said before
    the sentence that says the way dropped ("a bit more . another 5 cm toward you")."""
    if tokens[:3] in (["a", "bit", "more"], ["a", "little", "more"]) and tokens[3:4] in ([","], ["."]) and tokens[4:]:
        tokens = tokens[4:]
    out: list[str] = []
    for i, word in enumerate(tokens):
        following = tokens[i + 1] if i + 1 < len(tokens) else None
        if word == "another" and (quantity := numbers.read_quantity(tokens, i + 1)) is not None:
            if numbers.unit_at(tokens, quantity[1]):
                continue  # "another 5 cm": the distance to go
        if word == "more" and out and _is_quantity(out[-1]) and numbers.unit_at(tokens, i + 1):
            continue  # "5 more centimetres"
        after_amount = bool(out) and (
            out[-1] in _AMOUNT_WORDS
            or out[-1] in _MOVED_PRONOUNS
            or (len(out) >= 2 and numbers.unit_at(out, len(out) - 1) and _is_quantity(out[-2]))
        )
        if word in _COMPARATIVE_WAYS and after_amount:
            if following in _WAY_WORDS:
                continue  # "a bit further to my left": a bit to my left
            if following == "from":
                out.append("away")  # "a little further from me": away from me
                continue
        if word == "more" and out and out[-1] in _AMOUNT_WORDS and following in _WAY_WORDS:
            continue  # "a bit more to the left"
        out.append(word)
    return out


def move_it_on(sentence: list[str], previous: bool) -> list[str]:
    """A follow-up that says only how far and which way ("5 cm toward you", which the front end
    may already have made "move 5 cm toward you") as a move of the conversation's object: "move
    it 5 cm toward you". Without a previous line the sentence is returned as it is (what moves is
    then the hand, or what it holds)."""
    if not previous or not sentence:
        return sentence
    body = sentence[1:] if sentence[0] == "move" else sentence
    if not body or not any(w in _WAY_WORDS for w in body):
        return sentence
    starts_with_amount = (body[0] in ("a", "an") and body[1:2] and body[1] in _AMOUNT_WORDS) or (
        _is_quantity(body[0]) and numbers.unit_at(body, 1)
    )
    starts_with_way = sentence[0] == "move" and body[0] in _WAY_WORDS
    if not (starts_with_amount or starts_with_way):
        return sentence
    return ["move", "it", *body]


_NOUN_PHRASE_START_TAGS = frozenset({"DT", "JJ", "JJS", "ORD", "NN", "NNS", "PRPS"})


def move_named(sentence: list[str], tags: Sequence[str]) -> list[str]:
    """A sentence with no verb that names an object, then how far and which way ("cup , 5 cm to my
    right", "the red block a bit to the left") as the move it asks for: "move the cup 5 cm to my
    right". A way that is a place beside a landmark ("the block 5 cm to the left of the cup") may
    say which object is meant, and is left as it is."""
    if len(sentence) < 4 or tags[0] not in _NOUN_PHRASE_START_TAGS or any(t == "VB" for t in tags):
        return sentence
    amount = next(
        (
            k
            for k in range(1, len(sentence) - 1)
            if (tags[k] == "CD" and tags[k + 1] == "UNIT") or (sentence[k] in ("a", "an") and tags[k + 1] == "AMT")
        ),
        None,
    )
    if amount is None:
        return sentence
    named = sentence[:amount]
    while named and named[-1] == ",":
        named = named[:-1]
    rest = sentence[amount:]
    if (
        not any(t in ("NN", "NNS") for t in tags[: len(named)])
        or "," in named
        or "of" in rest
        or not any(w in _WAY_WORDS for w in rest)
    ):
        return sentence
    return ["move", *named, *rest]


_PUT_VERBS = frozenset({"put", "set", "place", "lay"})
_PUT_OBJECTS = frozenset({"it", "them", "that", "this"})
_STRESS_WORDS = frozenset({"right", "just", "exactly"})
_WHERE_IT_WAS = (
    ("where", "it", "was"),
    ("where", "they", "were"),
    ("where", "it", "came", "from"),
    ("where", "you", "found", "it"),
    ("where", "you", "got", "it"),
    ("where", "it", "belongs"),
)
_CLAUSE_ENDS = frozenset({",", ".", ";", "!", "?", "and", "then", "but", "please"})


def put_back(sentence: list[str]) -> list[str]:
    """ "put it back", "put it back where it was", "put it down right where it was": the held
    object put down again, as the corpus says it, "put it down" (which discourse.complete_put_down
    reads as a placement on the table under it). The robot keeps no record of where an object
    was before it was picked up, so "where it was" adds no place to the placement."""
    for k in range(len(sentence) - 2):
        if sentence[k] not in _PUT_VERBS or sentence[k + 1] not in _PUT_OBJECTS:
            continue
        j = k + 2
        said_back = sentence[j] == "back"
        j += said_back
        said_down = j < len(sentence) and sentence[j] == "down"
        j += said_down
        if not (said_back or said_down):
            continue
        end = j
        while end < len(sentence) and sentence[end] in _STRESS_WORDS:
            end += 1
        where = next((p for p in _WHERE_IT_WAS if tuple(sentence[end : end + len(p)]) == p), None)
        if where is not None:
            end += len(where)
        elif said_back and (j >= len(sentence) or sentence[j] in _CLAUSE_ENDS):
            end = j
        else:
            continue
        return [*sentence[: k + 2], "down", *sentence[end:]]
    return sentence


def as_move(sentence: list[str], previous: bool, tag: Callable[[list[str]], Sequence[str]]) -> list[str]:
    """A command sentence with the rewrites of this module that need the whole sentence: a
    follow-up of only an amount and a way (move_it_on), then a named object with an amount and
    a way (move_named, tagged by `tag` only when the sentence says an amount)."""
    sentence = move_it_on(sentence, previous)
    if any(w in lexicon.UNIT_METRES or w in _AMOUNT_WORDS for w in sentence):
        sentence = move_named(sentence, tag(sentence))
    return sentence
