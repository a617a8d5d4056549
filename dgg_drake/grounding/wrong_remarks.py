"""A remark that the last reading was wrong, said as the correction word it is; a rejection said
as its own sentence joined to the sentence that says what is meant instead.

"stop, that is the wrong one", "sorry, wrong one! I meant the red one in the middle row": the part
"(that is) the wrong one" describes no object to act on; it says what "no" says, that the previous
line's object was not the one meant. Read as a description, it gave the command a noun phrase
("stop the wrong red cup") or a verb ("wrong"). Written as "no", it is what the front end's
correction handling already reads (frontend_rules._CORRECTION_WORDS, discourse.correct_previous).
"wait, no, not the plate. in the bowl instead": the rejected landmark and the new one are one
correction (discourse.correct_previous reads "not the plate , in the bowl instead"), split by a
full stop into a sentence that named the plate as a request of its own.
"""

from __future__ import annotations

_PUNCTUATION = frozenset({",", ".", "!", "?", ";"})
_SUBJECTS = (("that", "is"), ("that", "'s"), ("it", "is"), ("it", "'s"), ("this", "is"), ("this", "'s"), ("you", "got"))
_OPENERS = frozenset({"oh", "oops", "sorry", "no", "nope", "hmm", "um", "uh", "wait"})


def _is_wrong_remark(part: list[str]) -> bool:
    """Whether a comma or sentence part says only that the last object was the wrong one:
    [that is] [the] wrong [one | <noun>]."""
    words = [w for w in part if w not in _OPENERS]
    for subject in _SUBJECTS:
        if tuple(words[: len(subject)]) == subject:
            words = words[len(subject) :]
            break
    if words[:1] in (["the"], ["a"]):
        words = words[1:]
    return bool(words) and words[0] == "wrong" and len(words) <= 2


def as_correction_word(tokens: list[str]) -> list[str]:
    """`tokens` with each part that only says "(that is) the wrong one" written as "no"."""
    out: list[str] = []
    part: list[str] = []
    changed = False
    for token in [*tokens, None]:
        if token is None or token in _PUNCTUATION:
            if part and _is_wrong_remark(part):
                part, changed = ["no"], True
            out.extend(part)
            if token is not None:
                out.append(token)
            part = []
        else:
            part.append(token)
    return out if changed else tokens


def join_rejection(sentences: list[list[str]]) -> list[list[str]]:
    """A sentence that only rejects a noun phrase ("no , not the plate .", "not the bowl !") joined
    with a comma to the sentence after it, which says what is meant instead."""
    out: list[list[str]] = []
    pending: list[str] | None = None
    for sentence in sentences:
        if pending is not None:
            sentence, pending = [*pending, ",", *sentence], None
        words = [w for w in sentence if w not in _OPENERS and w != ","]
        if words[:1] == ["not"] and words[1:2] in (["the"], ["that"], ["this"]) and len(words) <= 5:
            pending = list(sentence)
            continue
        out.append(sentence)
    if pending is not None:
        out.append(pending)
    return out
