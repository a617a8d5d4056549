"""Counting out loud and "look at the row ...": the words that say where a later ordinal counts.

People who pick one block of a long row often say the count before the pick, over several
sentences: "In the one closer to you, count the red ones from my left. Pick up the third.",
"Look at the row that's farther from you. Starting from my left end, count the green blocks:
one, two, three. I want the third green one.", "In the front row, count the green blocks from
your left and take the fifth one." The corpus says all of that in the ordinal's noun phrase:
"pick up the third red block from my left in the row closer to you". `fold_counting` writes
the count's noun, side and place into the ordinal that picks, and leaves out the sentences
(or clauses) that only said them:

    fold_counting(sentences)    # the front end's sentences (token lists), in order

It only moves words the person said (and reads "the one" of "in the one closer to you" as the
row the set-up sentences named); which block the ordinal means is left to the learned factors.
Text with no count (or look) before an ordinal is returned as it was.
"""

from __future__ import annotations

from collections.abc import Sequence

from dgg_drake import vocabulary
from dgg_drake.grounding import lexicon
from dgg_drake.grounding.setup_sentences import DETERMINERS, singular
from dgg_drake.grounding.token_parts import join_parts, split_at

__all__ = ["fold_counting"]

_ORDINALS = frozenset(w for w, tag in lexicon.CLOSED_CLASS_TAGS.items() if tag == "ORD") - {"last"}
_ROW_NOUNS = lexicon.ROW_NOUNS
_COLOUR_WORDS = vocabulary.colour_words()
_CATEGORY_WORDS = vocabulary.category_words()
_SIZE_WORDS = frozenset({"big", "small", "large", "tall", "short"})
_COUNT_VERBS = frozenset({"count"})
_LOOK_OPENERS = (("look", "at"), ("looking", "at"), ("focus", "on"), ("concentrate", "on"))
_SIDE_OPENERS = (("starting", "from"), ("start", "from"), ("counting", "from"), ("beginning", "at"), ("from",))
_BREAKS = frozenset({",", "and", ":"})
_NUMBER_WORDS = frozenset({"one", "two", "three", "four", "five", "six", "seven", "eight", "nine", "ten"})


def _parts(tokens: Sequence[str]) -> list[list[str]]:
    """The sentence split at commas and at "and" (the clauses a count is said in)."""
    return split_at(tokens, (",", "and"))


def _is_object_noun(word: str) -> bool:
    return word in ("one", "ones") or word in _CATEGORY_WORDS or singular(word) in _CATEGORY_WORDS


class _Count:
    """What the sentences before an ordinal said of the count: its objects, side and place."""

    def __init__(self) -> None:
        self.row_noun = ""  # the kind of line the set-up named ("two rows of blocks": row)
        self.place: list[str] = []  # "in the row closer to you"
        self.side: list[str] = []  # "from my left end"
        self.colours: list[str] = []  # "red" of "count the red ones"
        self.noun = ""  # "block" of "count the green blocks" ("" for "ones")
        self.said = False  # a count or a look was said

    def note_rows(self, sentence: Sequence[str]) -> None:
        for word in sentence:
            if word in _ROW_NOUNS and word.endswith("s"):
                self.row_noun = singular(word)

    def place_from(self, phrase: list[str]) -> list[str]:
        """ "in the one closer to you" -> "in the row closer to you" (the row the set-up named)."""
        if self.row_noun and "one" in phrase and not _ROW_NOUNS.intersection(phrase):
            k = phrase.index("one")
            phrase = [*phrase[:k], self.row_noun, *phrase[k + 1 :]]
        return phrase

    def read_count(self, part: list[str]) -> None:
        """ "count the red ones from my left" (after "count")."""
        k = 1
        while k < len(part) and part[k] in DETERMINERS - {"one"}:
            k += 1
        start = k
        while k < len(part) and (part[k] in _COLOUR_WORDS or part[k] in _SIZE_WORDS):
            k += 1
        if k < len(part) and _is_object_noun(part[k]):
            self.colours = [w for w in part[start:k] if w in _COLOUR_WORDS]
            self.noun = "" if part[k] in ("one", "ones") else singular(part[k])
            k += 1
        elif k < len(part) and part[k].endswith("s") and part[k][:-1] in _COLOUR_WORDS:
            self.colours, self.noun = [part[k][:-1]], ""  # "count the reds"
            k += 1
        rest = part[k:]
        if rest[:1] == ["from"]:
            self.side = list(rest)
        elif rest[:1] == ["in"] and len(rest) > 2:
            self.place = self.place_from(list(rest))
        self.said = True


def _look_at(part: list[str]) -> list[str] | None:
    """The row a "look at the row ..." part points at, as a place ("in the row ..."), or None."""
    for opener in _LOOK_OPENERS:
        n = len(opener)
        if tuple(part[:n]) == opener and len(part) > n + 1:
            phrase = part[n:]
            if _ROW_NOUNS.intersection(phrase[:4]):
                return ["in", *phrase]
    return None


def _looked_at_objects(part: list[str], count: _Count) -> bool:
    """ "looking at the reds in that long row by me": the objects an ordinal then counts among
    (their colour and noun, and their place, noted in `count`); False for another part."""
    for opener in _LOOK_OPENERS:
        n = len(opener)
        if tuple(part[:n]) != opener or part[n : n + 1] not in (["the"], ["those"], ["these"]):
            continue
        k = n + 1
        while k < len(part) and (part[k] in _COLOUR_WORDS or part[k] in _SIZE_WORDS):
            k += 1
        if k >= len(part):
            return False
        head = part[k]
        if head.endswith("s") and head[:-1] in _COLOUR_WORDS:
            colours, noun = [head[:-1]], ""
        elif head.endswith("s") and singular(head) in _CATEGORY_WORDS:
            colours, noun = [w for w in part[n + 1 : k] if w in _COLOUR_WORDS], singular(head)
        else:
            return False
        rest = part[k + 1 :]
        count.colours, count.noun, count.said = colours, noun, True
        if rest[:1] in (["in"], ["on"]) and _ROW_NOUNS.intersection(rest):
            count.place = list(rest)
        return True
    return False


def _side_of(part: list[str]) -> list[str] | None:
    for opener in _SIDE_OPENERS:
        n = len(opener)
        if tuple(part[:n]) == opener and len(part) > n and part[n] in ("my", "your", "the"):
            return ["from", *part[n:]]
    return None


def _selection_at(sentence: Sequence[str]) -> int:
    """Index of the ordinal a sentence picks with ("pick up the third", "the third green one"), or -1."""
    return next((k for k, w in enumerate(sentence) if w in _ORDINALS and k > 0 and sentence[k - 1] == "the"), -1)


def _with_count(sentence: list[str], at: int, count: _Count) -> list[str]:
    """The ordinal's noun phrase with what the count said: its colour and noun, side and place."""
    k = at + 1
    while k < len(sentence) and (sentence[k] in _COLOUR_WORDS or sentence[k] in _SIZE_WORDS):
        k += 1
    said_colours = [w for w in sentence[at + 1 : k] if w in _COLOUR_WORDS]
    colours = [] if said_colours else count.colours
    if k < len(sentence) and _is_object_noun(sentence[k]):
        head = sentence[k]
        noun = count.noun if head == "one" and count.noun else head
        end = k + 1
    else:
        noun = count.noun or "one"
        end = k
    if sentence[end : end + 1] == ["along"]:
        end += 1  # "the third block along"
    rest = sentence[end:]
    place = [] if _ROW_NOUNS.intersection(sentence) else count.place
    if rest[:1] == ["from"]:  # "the second one from my right": the place after the side said
        end = next((j for j, w in enumerate(rest) if w in _BREAKS or w in ("in", "on", "up", "and")), len(rest))
        return [*sentence[: at + 1], *sentence[at + 1 : k], *colours, noun, *rest[:end], *place, *rest[end:]]
    return [*sentence[: at + 1], *sentence[at + 1 : k], *colours, noun, *count.side, *place, *rest]


def fold_counting(sentences: list[list[str]]) -> list[list[str]]:
    """The sentences with a count (and a "look at the row ...") said before an ordinal folded
    into the ordinal's noun phrase (see the module docstring); the sentences as they were if
    there is no count or no ordinal after it."""
    if not any(w in _COUNT_VERBS or w in ("look", "looking", "focus") for s in sentences for w in s):
        return sentences
    count = _Count()
    out: list[list[str]] = []
    after_look = False
    for sentence in sentences:
        count.note_rows(sentence)
        parts = _parts(sentence)
        if after_look and parts and parts[0][:2] in (["the", "one"], ["not", "the"]) and len(parts) == 1:
            continue  # "... the row farther from you. The one right in front of me.": the same row
        after_look = False
        kept: list[list[str]] = []
        place_first: list[str] = []
        counted = False
        for index, part in enumerate(parts):
            look = _look_at(part)
            if look is not None:
                count.place, count.said = count.place_from(look), True
                after_look = True
                continue
            if _looked_at_objects(part, count):
                after_look = True
                continue
            if after_look and part[:2] in (["the", "one"], ["not", "the"]):
                continue  # an apposition of the row looked at
            after_look = False
            side = _side_of(part)
            if side is not None and index + 1 < len(parts) and parts[index + 1][:1] == ["count"]:
                count.side = side  # "starting from my left end , count ..."
                continue
            if part[:1] == ["in"] and index + 1 < len(parts) and parts[index + 1][:1] == ["count"]:
                place_first = count.place_from(part)  # "in the one closer to you , count ..."
                continue
            if part[:1] == ["count"]:
                count.read_count(part)
                if place_first:
                    count.place = place_first
                counted = True
                continue
            if counted and all(w in _NUMBER_WORDS for w in part):
                continue  # "one , two , three": the count said out loud
            kept.append(part)
        if len(kept) == len(parts):
            out.append(sentence)
            continue
        if kept:
            out.append(join_parts(kept))
    if not count.said:
        return sentences
    for index, sentence in enumerate(out):
        at = _selection_at(sentence)
        if at >= 0:
            out[index] = _with_count(sentence, at, count)
            return out
    return sentences
