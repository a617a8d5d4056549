"""Set-up sentences: what a sentence before the command describes, and what it fills in the command.

People often set the scene first ("There's a cup on your right and right next to it there's a
red block.", "You know the big box over there?", "There are four blue blocks.") and then say
the command with a pointer at it ("grab that red block", "the blue book right next to it",
"take the one nearest the middle"). frontend.py keeps such sentences as the Reading's `context`
and calls these functions to write what they describe into the command, in words the person
said ("grab the red block right next to the cup", "take the blue block nearest the middle").
They never choose an object: the learned factors ground the rewritten command.

    described_objects(sentence, tags)           # [the cup over on your right side],
                                                #   [the red block right next to the cup]
    resolve_from_context(tokens, tags, described)   # "that red block" -> "the red block right next to the cup"
    fill_from_context(tokens, context)          # "the one" -> "the blue block" after "there are four blue blocks"
    is_rejection(tokens)                        # "not those" (of what a set-up sentence showed)
"""

from __future__ import annotations

from collections.abc import Sequence

from dgg_drake import vocabulary
from dgg_drake.grounding import lexicon
from dgg_drake.grounding.discourse import NP_START_TAGS, PLACE_PREPOSITIONS, find_phrase

_CATEGORY_WORDS = vocabulary.category_words()
_STACK_NOUNS = frozenset({"stack", "tower"})
"""Nouns of a group a set-up sentence may name for a later "one" ("the short one": a tower)."""
_COLOUR_WORDS = vocabulary.colour_words()

DETERMINERS = frozenset(
    {
        "the",
        "a",
        "an",
        "that",
        "this",
        "these",
        "those",
        "any",
        "some",
        "each",
        "another",
        "one",
        "my",
        "your",
        "its",
        "our",
        "their",
    }
)


def plural(noun: str) -> str:
    """The plural of a category name ("box" -> "boxes")."""
    if noun.endswith(("s", "x", "sh", "ch")):
        return noun + "es"
    return noun + "s"


def singular(noun: str) -> str:
    """A plural noun's singular ("boxes" -> "box"); other words as they are."""
    for suffix, replacement in (("ches", "ch"), ("shes", "sh"), ("xes", "x"), ("sses", "ss"), ("s", "")):
        if noun.endswith(suffix) and len(noun) > len(suffix) + 2:
            return noun[: -len(suffix)] + replacement
    return noun


_POSTURES = frozenset({"sitting", "standing", "lying"})
"""Participles the corpus says before a place ("the block sitting on the plate"): kept."""
_COPULAS = frozenset({"is", "'s", "are", "'re", "sits", "stands"})
"""Verbs between what a set-up sentence names and where it says it is ("the bowl is on your left")."""

EXISTENTIAL = (("there", "'s"), ("there", "is"), ("there", "are"), ("there", "'re"), ("there", "were"))


def described_objects(sentence: Sequence[str], tags: Sequence[str]) -> list[list[str]]:
    """The objects a set-up sentence describes, each as a definite noun phrase with what the
    sentence says of where it is: "there 's a cup over on your right side and right next to it
    there 's a red block" -> [the cup over on your right side], [the red block right next to the
    cup]; "you know the big box over there" -> [the big box over there]."""
    asked = question_object(sentence)
    if asked is not None:
        return [asked]
    out: list[list[str]] = []
    existential = any(find_phrase(sentence, phrase) >= 0 for phrase in EXISTENTIAL)
    for clause in _conjuncts(sentence, tags):
        words, clause_tags = clause
        before: list[str] = []
        k = -1
        for phrase in EXISTENTIAL:
            at = find_phrase(words, phrase)
            if at >= 0:
                before, k = list(words[:at]), at + len(phrase)
                break
        if k < 0 and existential and not describes_place(words):
            continue  # "i 'm setting the table and there 's one thing out of place": the table is not shown
        k = max(k, 0)
        noun_phrase, end = _noun_phrase(words, clause_tags, k)
        if not noun_phrase:
            continue
        after = list(words[end:])
        after = after[: after.index(",")] if "," in after else after
        if (
            len(after) > 1
            and (after[0] in _COPULAS or after[0].endswith("ing") and after[0] not in _POSTURES)
            and after[1] in PLACE_PREPOSITIONS
        ):
            after = after[1:]  # "the bowl is on your left", "a red one hiding near the middle": where it is
            after = after[: after.index("and")] if "and" in after else after
        if before and before[0] in PLACE_PREPOSITIONS:
            where = before
        elif after and after[0] in PLACE_PREPOSITIONS | _POSTURES | {"that", "which"}:
            where = after
        else:
            where = []
        if out and "it" in where:  # "right next to it": the object described before
            where = [w for part in (_bare(out[-1]) if w == "it" else [w] for w in where) for w in part]
        elif "it" in where:
            where = []  # "the orange block is right beside it": "it" is no object described here
        out.append(
            ["the", *noun_phrase[1:]] + where
            if noun_phrase[0] in ("a", "an", "the", "one", "that", "this")
            else ["the", *noun_phrase] + where
        )
    return out


def describes_place(sentence: Sequence[str]) -> bool:
    """Whether a sentence says where a named object is: a definite noun phrase naming a category,
    a copula and a place phrase ("the bowl is on your left , way over there", "the red mug is on
    my right , behind the bowl"): a set-up for a command that points at it."""
    words = list(sentence)
    if len(words) < 5 or words[0] != "the":
        return False
    be = next((k for k, w in enumerate(words) if w in _COPULAS), -1)
    if be < 2 or be + 2 >= len(words) or words[be + 1] not in PLACE_PREPOSITIONS:
        return False
    named = words[1:be]
    return all(w not in (",", "and", "that", "which") for w in named) and (
        named[-1] in _CATEGORY_WORDS or singular(named[-1]) in _CATEGORY_WORDS
    )


def question_object(sentence: Sequence[str]) -> list[str] | None:
    """What a question about where something is describes, as a definite noun phrase with the
    place it asks about: "which block is on my left" -> [the block on my left]; "what 's on top
    of the short stack" -> [the one on top of the short stack]; None for another sentence."""
    words = [w for w in sentence if w != "?"]
    if len(words) < 3 or words[0] not in ("which", "what"):
        return None
    be = next((k for k, w in enumerate(words) if w in ("is", "'s", "are", "'re")), -1)
    if be < 1 or be + 1 >= len(words):
        return None
    superlative = (
        lexicon.CLOSED_CLASS_TAGS.get(words[be + 1]) == "JJS"
        or words[be + 1] == "the"
        and (lexicon.CLOSED_CLASS_TAGS.get(words[be + 2 : be + 3][0] if be + 2 < len(words) else "") == "JJS")
    )
    if words[be + 1] not in PLACE_PREPOSITIONS and not superlative:
        return None  # "which block is farthest from you": the superlative says which, as a place does
    named = words[1:be]
    if named and not any(w in _CATEGORY_WORDS or singular(w) in _CATEGORY_WORDS for w in named):
        return None
    said = words[be + 1 :]
    if said[0] == "the":  # "which one is the closest to me" -> "the one closest to me"
        said = said[1:]
    return ["the", *(named or ["one"]), *said]


def _bare(noun_phrase: Sequence[str]) -> list[str]:
    """A described noun phrase without what it says of where the object is ("the cup")."""
    for k, word in enumerate(noun_phrase):
        if word in _CATEGORY_WORDS or singular(word) in _CATEGORY_WORDS or word == "one":
            return list(noun_phrase[: k + 1])
    return list(noun_phrase)


def _conjuncts(sentence: Sequence[str], tags: Sequence[str]):
    """The sentence split at "and" between clauses (before an existential or a place phrase)."""
    out, start = [], 0
    for k, word in enumerate(sentence):
        if (
            word == "and"
            and k > start
            and (
                tuple(sentence[k + 1 : k + 3]) in EXISTENTIAL
                or sentence[k + 1 : k + 2]
                and sentence[k + 1] in PLACE_PREPOSITIONS
            )
        ):
            out.append((sentence[start:k], tags[start:k]))
            start = k + 1
    out.append((sentence[start:], tags[start:]))
    return out


def _noun_phrase(words: Sequence[str], tags: Sequence[str], k: int) -> tuple[list[str], int]:
    """The noun phrase starting at or after words[k] (determiner, adjectives, nouns), and its end."""
    while k < len(words) and tags[k] not in NP_START_TAGS:
        k += 1
    start = k
    while k < len(words) and tags[k] in NP_START_TAGS and tags[k] != "PRPS" or (k < len(words) and words[k] == "one"):
        k += 1
        if k > start and tags[k - 1] in ("NN", "NNS") and (k >= len(words) or tags[k] not in ("NN", "NNS")):
            break
    phrase = list(words[start:k])
    if not any(w in _CATEGORY_WORDS or singular(w) in _CATEGORY_WORDS for w in phrase) and not (
        phrase[-1:] == ["one"] and any(w in _COLOUR_WORDS for w in phrase)
    ):  # "a red one" names what it is by its colour
        return [], k
    return phrase, k


def resolve_from_context(tokens: list[str], tags: Sequence[str], described: Sequence[Sequence[str]]) -> list[str]:
    """A command's pointers at what the set-up sentences described, replaced by the description:
    "that red block" -> "the red block right next to the cup" when the set-up said "right next
    to it (the cup) there 's a red block"; "next to it" -> "next to the big box" after "you know
    the big box over there ?"; the first object "it" of a verb ("pick it up") -> the one object
    described, when the command names nothing of its category. Only demonstratives ("that",
    "this") and "it" are replaced, and a demonstrative only by a description whose colour and
    category fit."""
    if not described:
        return tokens
    out: list[str] = []
    k = 0
    first_taken = False
    while k < len(tokens):
        word = tokens[k]
        if word in ("that", "this") and k + 1 < len(tokens) and tags[k + 1] in ("JJ", "NN", "NNS"):
            end = k + 1
            while end < len(tokens) and tags[end] == "JJ":
                end += 1
            if end < len(tokens) and tokens[end] in _CATEGORY_WORDS:
                said = tokens[k + 1 : end + 1]
                match = [d for d in described if _fits(said, d)]
                if len(match) == 1:
                    out.extend(match[0])
                    k = end + 1
                    continue
        if (
            word in ("that", "this")
            and len(described) == 1
            and k > 0
            and tags[k - 1] == "VB"
            and (k + 1 == len(tokens) or tokens[k + 1] in ("one", "up", ",", "."))
        ):
            # "which block is on my left ? pick that one up", "... ? grab that"
            out.extend(described[0])
            k += 2 if k + 1 < len(tokens) and tokens[k + 1] == "one" else 1
            continue
        if word == "it" and k > 0 and tags[k - 1] == "IN" and len(described) == 1:
            out.extend(_bare(described[0]))
            k += 1
            continue
        if (
            word == "it"
            and k > 0
            and tags[k - 1] == "VB"
            and len(described) == 1
            and not first_taken
            and _names_no_other(_bare(described[0])[-1], tokens)
        ):
            out.extend(described[0])  # "There 's a red block behind the cup . Pick it up" (one object, not "blocks")
            first_taken = True
            k += 1
            continue
        out.append(word)
        k += 1
    return out


def _names_no_other(head: str, tokens: Sequence[str]) -> bool:
    """Whether a command names no object of the described head's category (of none at all, for
    a head "one"), so that its "it" can only be the described object."""
    named = {_CATEGORY_WORDS.get(w) for w in tokens} - {None}
    if head == "one":
        return not named
    return head in _CATEGORY_WORDS and _CATEGORY_WORDS[head] not in named


def _fits(said: Sequence[str], description: Sequence[str]) -> bool:
    head = _bare(description)
    category = _CATEGORY_WORDS.get(said[-1])
    if category is None or _CATEGORY_WORDS.get(head[-1]) != category:
        return False
    colours = {_COLOUR_WORDS[w] for w in said if w in _COLOUR_WORDS}
    return colours <= {_COLOUR_WORDS[w] for w in head if w in _COLOUR_WORDS}


def fill_from_context(sentence: list[str], context: list[list[str]]) -> list[str]:
    """A bare "one"/"ones" (or "it"/"them") of a command filled with what the set-up sentences
    name: their one category and, if they name one, their one colour ("There are four blue
    blocks. Take the one nearest the middle" -> "take the blue block nearest the middle");
    with several categories, only their one colour ("There's a green block and a green
    bottle. I want the one on my right." -> "the green one on my right"). Words after a
    place word ("on the table") say where, not what, and do not count; nor do the table and
    the person ("a row of three cups along your side of the table")."""
    colours, categories = set(), set()
    for setup in context:
        where = False
        for word in setup:
            if word in ("and", ",", "there"):  # "in the row closest to me there 's a blue one"
                where = False
            elif word in PLACE_PREPOSITIONS:
                where = True
            if where:
                continue
            if word in _COLOUR_WORDS:
                colours.add(_COLOUR_WORDS[word])
            one = singular(word)
            if word in _CATEGORY_WORDS or one in _CATEGORY_WORDS:
                categories.add(_CATEGORY_WORDS.get(word) or _CATEGORY_WORDS[one])
            elif one in _STACK_NOUNS and not _STACK_NOUNS.intersection(map(singular, sentence)):
                categories.add(one)  # "There are three little towers. The short one ..." (a tower)
            elif word.endswith("s") and word[:-1] in _COLOUR_WORDS:
                colours.add(_COLOUR_WORDS[word[:-1]])  # "there are a bunch of reds"
    # "along your side of the table": the table (or a person) is where things are, never "the one".
    categories -= vocabulary.FIXED_CATEGORIES
    frame = _frame_place(context)
    if not categories and not (frame and len(colours) == 1):
        return sentence
    own_category = any(w in _CATEGORY_WORDS or singular(w) in _CATEGORY_WORDS for w in sentence)
    if categories and categories <= _STACK_NOUNS and not own_category:
        return sentence  # "There are two towers. Grab the red one on top": the one is a block
    colour = next(iter(colours)) if len(colours) == 1 else None
    out = []
    for i, word in enumerate(sentence):
        following = sentence[i + 1] if i + 1 < len(sentence) else None
        start = max(
            (k + 1 for k in range(i) if sentence[k] in DETERMINERS or sentence[k] in PLACE_PREPOSITIONS), default=0
        )
        own = sentence[start:i]
        described = any(w in _CATEGORY_WORDS or singular(w) in _CATEGORY_WORDS for w in own)
        has_colour = any(w in _COLOUR_WORDS for w in own)
        if (
            word in ("one", "ones")
            and i > 0
            and following != "of"
            and following not in _CATEGORY_WORDS
            and not described
        ):
            if len(categories) == 1:
                noun = next(iter(categories))
                out.extend([*([colour] if colour and not has_colour else []), plural(noun) if word == "ones" else noun])
            else:
                out.extend([*([colour] if colour and not has_colour else []), word])
            if frame and not any(_is_object_word(w) or w in _ROW_WORDS for w in sentence[i + 1 :] if w in frame):
                out.extend(frame)  # "in the row closest to me there 's a blue one at each end"
        elif word in ("it", "them") and len(categories) == 1 and not own_category and i > 0:
            noun = next(iter(categories))
            out.extend(["the", *([colour] if colour else []), noun if word == "it" else plural(noun)])
        else:
            out.append(word)
    return out


_ROW_WORDS = frozenset({"row", "rows", "line", "lines", "column", "columns"})


def _is_object_word(word: str) -> bool:
    return word in _CATEGORY_WORDS or singular(word) in _CATEGORY_WORDS


def _frame_place(context: list[list[str]]) -> list[str]:
    """The place one set-up sentence says before what there is, which holds for all it then
    describes ("in the row closest to me there 's a blue one at each end": both blue ones are
    in that row), so that the one a command picks of them is picked in that place; [] if no
    set-up (or more than one) says so."""
    frames = []
    for setup in context:
        at = next((k for k in range(1, len(setup) - 1) if tuple(setup[k : k + 2]) in EXISTENTIAL), -1)
        before = list(setup[:at]) if at > 0 else []
        while before and before[-1] == ",":
            before.pop()
        if len(before) >= 3 and before[0] in ("in", "on") and before[1] in DETERMINERS and "," not in before:
            frames.append(before)
    return frames[0] if len(frames) == 1 else []


def fill_one_from(sentence: list[str], previous: list[str], correcting: bool = False) -> list[str]:
    """A bare "one" of a line that answers the line before filled with what that line named
    (fill_from_context): "the one closer to me" after "pick up the green block" -> "the green
    block closer to me". A line with "it" or "them" is left (they are the held or last object).
    A correction ("sorry, I meant ...") says another object than before (another_one)."""
    if "one" in sentence and "it" not in sentence and "them" not in sentence:
        sentence = fill_from_context(sentence, [previous])
    return another_one(sentence, previous) if correcting else sentence


_CORRECTION_OPENERS = frozenset({"no", "nope", "sorry", "wait", "oops", ","})


def another_one(sentence: list[str], previous: Sequence[str]) -> list[str]:
    """A correction that describes an object of the line before's kind again ("sorry, I meant
    the one next to the white can" -> "the other white block next to the white can" after "pick
    up the white block next to the red can") as "the other ...": the object meant is not the one
    the line before was read as. A sentence with a verb, with "other" or "not" already, naming
    another kind of object ("no, the bowl") or another colour ("no, the red one" after "the white
    cup") is left: what it says already tells the two apart."""
    k = 0
    while k < len(sentence) and sentence[k] in _CORRECTION_OPENERS:
        k += 1
    kind, colours = _first_object(sentence)
    kind_before, colours_before = _first_object(previous)
    if (
        sentence[k : k + 1] != ["the"]
        or "other" in sentence
        or "not" in sentence
        or kind is None
        or kind != kind_before
        or not colours <= colours_before
    ):
        return sentence
    return [*sentence[: k + 1], "other", *sentence[k + 1 :]]


def _first_object(words: Sequence[str]) -> tuple[str | None, set[str]]:
    """The category of the first object a sentence names, and the colours said before it."""
    colours = set()
    for word in words:
        if word in _COLOUR_WORDS:
            colours.add(_COLOUR_WORDS[word])
        kind = _CATEGORY_WORDS.get(word) or _CATEGORY_WORDS.get(singular(word))
        if kind is not None:
            return kind, colours
    return None, colours


REJECTED = frozenset(
    {
        ("those",),
        ("these",),
        ("them",),
        ("that", "one"),
        ("this", "one"),
        ("that",),
        ("this",),
        ("those", "ones"),
        ("these", "ones"),
    }
)


def is_rejection(tokens: Sequence[str]) -> bool:
    """Whether a sentence only says which objects are not meant ("Not those.", "not that one"):
    after a set-up sentence it points at what the set-up showed, and the next sentence says
    which one is meant."""
    return tokens[:1] == ["not"] and tuple(tokens[1:]) in REJECTED


_GROUP_WORDS = _ROW_WORDS | _STACK_NOUNS | frozenset({"group", "cluster", "pile", "pair", "ring", "circle", "square"})
"""Nouns of a group of objects a set-up sentence may point at ("look at the row in front of me")."""


def names_one_group(sentence: Sequence[str]) -> bool:
    """Whether a set-up sentence names one group by a definite singular noun ("look at the row
    right in front of me"), so that a "the one ..." said after it describes that group again."""
    return any(sentence[k] == "the" and sentence[k + 1] in _GROUP_WORDS for k in range(len(sentence) - 1))


def resolve_group_pointer(tokens: list[str], context: Sequence[Sequence[str]]) -> list[str]:
    """A command's "that row" ("this stack", ...) replaced by the one group of that noun the set-up
    sentences describe, with what they say of it up to a comma: "grab the block in the middle of
    that row" after "look at the row right in front of me" -> "... of the row right in front of
    me". Left as it is when no set-up, or more than one, names such a group."""
    out, k = [], 0
    while k < len(tokens):
        if tokens[k] in ("that", "this") and k + 1 < len(tokens) and tokens[k + 1] in _GROUP_WORDS:
            said = [phrase for setup in context for phrase in _group_phrases(setup, tokens[k + 1])]
            if len(said) == 1:
                out.extend(said[0])
                k += 2
                continue
        out.append(tokens[k])
        k += 1
    return out


def _group_phrases(setup: Sequence[str], noun: str) -> list[list[str]]:
    phrases = []
    for k in range(len(setup) - 1):
        if setup[k] == "the" and setup[k + 1] == noun:
            end = k + 2
            while end < len(setup) and setup[end] not in (",", "and"):
                end += 1
            phrase = list(setup[k:end])
            if list(setup[end : end + 3]) == [",", "the", "one"]:
                # "the row right in front of me , the one closest to me": the apposition says which
                close = end + 3
                while close < len(setup) and setup[close] not in (",", "and"):
                    close += 1
                phrase = ["the", noun, *setup[end + 3 : close]] if close > end + 3 else phrase
            phrases.append(phrase)
    return phrases
