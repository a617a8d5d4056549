"""Statements said before a command: what the speaker or someone else is doing, not the task.

A long instruction often opens with a sentence about the speaker ("I'm trying to sort these by
colour and I've decided the reds go first.", "My son set these up in three rows for a game.",
"My desk is a mess.") before the set-up and the command. Such a sentence has a subject of its
own (a person, or a person's thing) and no command verb at the start of any of its parts, so it
is neither the command nor a description of the scene; read as a command it became a clause of
the task that grounds to nothing and made the whole text not understood. frontend.py calls
`drop_statements` on the sentences of a text, which moves those said before a later command
into the remarks.

A sentence whose verb asks for something ("he wants the one by you", "I'll need the red cup")
is a request, not a statement, and stays; so does the last sentence of a text and any sentence
after the last command.
"""

from __future__ import annotations

from collections.abc import Sequence

from dgg_drake import vocabulary
from dgg_drake.grounding.chatter import _is_command_verb
from dgg_drake.grounding.token_parts import segments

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


def drop_statements(sentences: list[list[str]], remarks: list[str], is_setup) -> list[list[str]]:
    """The sentences without the statements (is_statement) said before a later sentence that is
    not one; those are added to `remarks`. A sentence that sets the scene (`is_setup`: "i see a
    red block") is no statement. A text of statements only is left whole."""
    flags = [is_statement(s) and not is_setup(s) for s in sentences]
    last_other = max((k for k, flag in enumerate(flags) if not flag), default=-1)
    if last_other < 0:
        return sentences
    kept = []
    for k, sentence in enumerate(sentences):
        if k < last_other and flags[k]:
            remarks.append(" ".join(sentence))
        else:
            kept.append(sentence)
    return kept
