"""Statements said before a command: what the speaker or someone else is doing, not the task.

A long instruction often opens with a sentence about the speaker ("I'm trying to sort these by
colour and I've decided the reds go first.", "My son set these up in three rows for a game.",
"My desk is a mess.") before the set-up and the command. Such a sentence has a subject of its
own (a person, or a person's thing) and no command verb at the start of any of its parts, so it
is neither the command nor a description of the scene; read as a command it became a clause of
the task that grounds to nothing and made the whole text not understood. frontend.py calls
`set_aside` on the sentences of a text, which moves those said before a later command into the
remarks (with what stays and "do that", below).

What stays where it is ("Leave all the others alone", "The reds around the blue block are fine
where they are, leave them.") is said beside the command too; it names no place and no task of
its own (which object is meant is said by the command), so `drop_left_alone` moves such a
sentence, or comma part of one, into the remarks when the text says a command besides.

A sentence whose verb asks for something ("he wants the one by you", "I'll need the red cup")
is a request, not a statement, and stays; so does the last sentence of a text and any sentence
after the last command.
"""

from __future__ import annotations

from collections.abc import Sequence

from dgg_drake import vocabulary
from dgg_drake.grounding import lexicon
from dgg_drake.grounding.chatter import _is_command_verb
from dgg_drake.grounding.discourse import PLACE_PREPOSITIONS
from dgg_drake.grounding.token_parts import join_parts, segments

SUBJECT_PRONOUNS = frozenset({"i", "we", "he", "she", "they"})
"""Subjects of a sentence about people ("i 'm trying to ...", "he picked yellow")."""
POSSESSIVES = frozenset({"my", "our", "his", "her", "their"})
"""Possessives of a subject that is a person or a person's thing ("my son", "my desk")."""
_PLACE_NOUNS = frozenset({"left", "right", "side", "end", "edge", "view", "point", "own", "far", "near"})
"""Words after "my" that say where ("my left"), not who."""
REQUEST_VERBS = frozenset(
    {"want", "wants", "wanted", "need", "needs", "like", "'d", "would", "love", "prefer", "mean", "meant"}
)
"""Verbs of a sentence that asks for something ("he wants the one by you"): it is a request."""
_CATEGORY_WORDS = vocabulary.category_words()
_COLOUR_WORDS = vocabulary.colour_words()
_NOT_OBJECTS = {None, *vocabulary.FIXED_CATEGORIES}
"""What "my" + word may name as a subject: no category ("my son"), or the table or a person ("my desk")."""


def is_statement(sentence: Sequence[str]) -> bool:
    """Whether a sentence says something about people rather than what to do: it starts with a
    subject (a pronoun, or "my"/"his"/... and a word that is no object and no side), none of its
    comma parts starts with a command verb, and it asks for nothing (no REQUEST_VERBS)."""
    words = list(sentence)
    if len(words) < 3:
        return False
    if words[0] in SUBJECT_PRONOUNS:
        subject = 1
    elif words[0] in POSSESSIVES and words[1] not in _PLACE_NOUNS and _CATEGORY_WORDS.get(words[1]) in _NOT_OBJECTS:
        subject = 2
    else:
        return False
    if words[subject] in (",", "and"):
        return False
    if any(w in REQUEST_VERBS for w in words):
        return False
    return not any(part and _is_command_verb(part[0]) for part in segments(words))


def _all_statement(sentence: Sequence[str]) -> bool:
    """A statement whose later comma parts are statements too, or name no object or colour
    ("i 'm going to pour something , the red cup close to me" is not: it ends with a request)."""
    parts = [p for p in segments(sentence) if p]
    return (
        bool(parts)
        and is_statement(parts[0])
        and all(is_statement(p) or not any(w in _CATEGORY_WORDS or w in _COLOUR_WORDS for w in p) for p in parts[1:])
    )


def drop_statements(sentences: list[list[str]], remarks: list[str], is_setup) -> list[list[str]]:
    """The sentences without the statements (is_statement) said before a later sentence that is
    not one, and without the comma parts that are statements said first in a sentence whose other
    parts are not; those are added to `remarks`. A sentence that sets the scene (`is_setup`: "i see a
    red block") is no statement. A text of statements only is left whole."""
    flags = [_all_statement(s) and not is_setup(s) for s in sentences]
    last_other = max((k for k, flag in enumerate(flags) if not flag), default=-1)
    if last_other < 0:
        return sentences
    kept = []
    for k, sentence in enumerate(sentences):
        if k < last_other and flags[k]:
            remarks.append(" ".join(sentence))
            continue
        parts = segments(sentence)
        said = 0  # "i 'm going to pour something , the red cup close to me": the statement said first
        while said < len(parts) - 1 and is_statement(parts[said]) and not is_setup(parts[said]):
            said += 1
        if said and any(parts[said:]):
            remarks.extend(" ".join(part) for part in parts[:said])
            sentence = join_parts(parts[said:])
        kept.append(sentence)
    return kept


_STAYS_ENDS = tuple(
    tuple(p.split())
    for p in (
        "fine where they are",
        "fine where it is",
        "fine where they 're",
        "fine where it 's",
        "fine as they are",
        "fine as it is",
        "fine there",
    )
)
"""How a part saying that something stays as it is ends ("the reds are fine where they are")."""


def says_left_alone(part: Sequence[str]) -> bool:
    """Whether a sentence or comma part only says what is to stay where it is: "leave them",
    "leave all the others alone", "the reds around the blue block are fine where they are". A
    "leave" with a place ("leave it on the plate") is a placement, not this."""
    words = [w for w in part if w not in ("just", "please")]
    while words and words[0] in ("and", "but", "so"):
        words = words[1:]
    if any(tuple(words[-len(end) :]) == end for end in _STAYS_ENDS):
        return True
    if not words or words[0] != "leave" or len(words) > 6:
        return False
    rest = words[1:]
    if rest[-1:] == ["alone"] or rest[-2:] == ["be", "alone"]:
        return True
    return rest in (["them"], ["those"], ["these"], ["the", "rest"], ["the", "others"], ["all", "the", "others"])


def confirms(part: Sequence[str]) -> bool:
    """Whether a sentence or comma part only says that the object described is the one meant:
    "that 's the one that bugs me", "the one i want", "that 's the one": "the one" and what the
    speaker feels about it, with no place, superlative, colour or object word to say which."""
    words = list(part)
    if tuple(w for w in words if w not in ("just", "only")) in (("that", "one"), ("that",), ("this", "one")):
        return words[0] in ("just", "only")  # "just that one": the one described, said again
    for start in (("that", "'s"), ("that", "is"), ("this", "is"), ("it", "'s")):
        if tuple(words[:2]) == start:
            words = words[2:]
    if words[:2] != ["the", "one"]:
        return False
    rest = words[2:]
    if not rest:
        return len(words) < len(part)  # "that 's the one"
    return (
        bool({"i", "me"} & set(rest))
        and not any(w in PLACE_PREPOSITIONS or lexicon.CLOSED_CLASS_TAGS.get(w) in ("JJS", "ORD") for w in rest)
        and not any(w in _CATEGORY_WORDS or w in _COLOUR_WORDS for w in rest)
    )


def _aside(part: Sequence[str]) -> bool:
    return says_left_alone(part) or confirms(part)


def drop_left_alone(sentences: list[list[str]], remarks: list[str]) -> list[list[str]]:
    """The sentences without the parts that only say what stays (says_left_alone) or that the
    object described is the one meant (confirms), which are added to `remarks`, when a part of
    another kind is left to be the command."""
    kept_parts = [[part for part in segments(s) if part and not _aside(part)] for s in sentences]
    if not any(kept_parts) or all(len(k) == len([p for p in segments(s) if p]) for k, s in zip(kept_parts, sentences)):
        return sentences
    out = []
    for sentence, kept in zip(sentences, kept_parts):
        parts = [p for p in segments(sentence) if p]
        remarks.extend(" ".join(p) for p in parts if _aside(p))
        if len(kept) == len(parts):
            out.append(sentence)
        elif kept:
            out.append([t for k, part in enumerate(kept) for t in ((",",) if k else ()) + tuple(part)])
    return out


_DO_THAT = (("do", "that"), ("do", "this"), ("do", "it"), ("do", "so"))


def join_do_that(sentences: list[list[str]], remarks: list[str]) -> list[list[str]]:
    """A sentence that asks for what the sentence before said ("Can you do that slowly?", "Could
    you do that, please?") joined to it: the manner it adds goes with that command ("put the
    block on the plate . do that slowly" -> "put the block on the plate , slowly"); a bare "do
    that" is only a remark."""
    out: list[list[str]] = []
    for sentence in sentences:
        if out and tuple(sentence[:2]) in _DO_THAT and _is_command_verb(out[-1][0]):
            rest = [w for w in sentence[2:] if w not in (",", "for", "me", "now")]
            if rest:
                out[-1] = [*out[-1], ",", *rest]
            else:
                remarks.append(" ".join(sentence))
            continue
        out.append(sentence)
    return out


def set_aside(sentences: list[list[str]], remarks: list[str], is_setup) -> list[list[str]]:
    """The sentences of a text without its statements, what it says stays and its confirmations
    (added to `remarks`), and with "do that slowly" joined to the command before it."""
    sentences = drop_left_alone(drop_statements(sentences, remarks, is_setup), remarks)
    return join_do_that(sentences, remarks)
