"""Negative selection said as people say it, rewritten into the corpus's negated relative clause
before parsing (called from frontend.FrontEnd._strip_wrappers on every command sentence):

    "any red block except the one by the cup"          -> "any red block that is not by the cup"
    "any green block is fine , except the one by ..."  -> "any green block that is not by ..."
    "a yellow block , any of them except the one in"   -> "a yellow block that is not in"
    "any can except the white one"                     -> "any can that is not white"
    "a blue block , but not one sitting at ..."        -> "a blue block that is not at ..."
    "..., but not the one in X and not either of the ones at Y"
                                                        -> "... that is not in X and not at Y"
    "the block that is in neither X nor the Y"          -> "the block that is not in X and not in the Y"
    "the block that 's neither on X nor by Y"           -> "the block that 's not on X and not by Y"
    "a cup that is neither red nor blue"                -> "a cup that is not red nor blue"
    "the block that is not part of the pair"            -> "the block that is not in the pair"
    "... not part of the ring around the blue one"      -> "... not around the blue one"

The corpus says a negative selection only as "X that is not <place>" or "X that is not <colour>"
(`corpus.referring`, `corpus.locating`); these rewrites only change the wording. Which place
or colour is meant, and whether an object fits it, the learned factors and the scene decide.
"""

from __future__ import annotations

from dgg_drake import vocabulary
from dgg_drake.grounding.discourse import PLACE_PREPOSITIONS

_PREPOSITIONS = PLACE_PREPOSITIONS | {"at", "around", "from", "off", "inside", "within", "among"}
"""Words a place said after "except the one" or "neither" may start with ("at the back", "around the blue")."""
_COLOURS = frozenset(vocabulary.colour_words())
_ONES = ("one", "ones")
_EXCLUDED_LEADS = (
    ("either", "of", "the", "ones"),
    ("any", "of", "the", "ones"),
    ("one", "of", "the", "ones"),
    ("the", "ones"),
    ("the", "one"),
    ("one",),
    ("ones",),
)
"""How the excluded object is named before its place ("not the one in ...", "not either of the ones at ...")."""
_RELATIVE_LEADS = (
    ("that", "is"),
    ("that", "are"),
    ("that", "'s"),
    ("which", "is"),
    ("which", "are"),
    ("sitting",),
    ("that", "is", "sitting"),
    ("that", "are", "sitting"),
)
_LEAVE_SAID = (
    (",", "any", "of", "them"),
    (",", "any", "of", "those"),
    (",", "any", "one"),
    ("is", "fine"),
    ("is", "ok"),
    ("is", "okay"),
    ("will", "do"),
    ("would", "do"),
)
"""The speaker's leave to choose said between the description and its exception ("any green block is
fine , except ..."): the indefinite article already says it."""
_EXCEPT = (("except", "for"), ("except",), ("but", "not"), ("but", "except"))
_NAMED_KIND = frozenset(vocabulary.category_words()) | {"one", "ones", "thing", "things", "object", "objects"}
_GROUP_WORDS = frozenset({"ring", "circle", "group", "cluster", "pair", "stack", "row", "line", "bunch"})


def _starts(tokens: list[str], k: int, phrase: tuple[str, ...]) -> bool:
    return tuple(tokens[k : k + len(phrase)]) == phrase


def _longest(tokens: list[str], k: int, phrases) -> int:
    return max((len(p) for p in phrases if _starts(tokens, k, p)), default=0)


def _excluded_description(tokens: list[str], k: int) -> tuple[list[str], int] | None:
    """What follows "except" / "but not" at `k`, as the words after "that is not", and the tokens
    read: "the one by the cup" -> "by the cup"; "the red ones" -> "red"; None for anything else
    ("except the cup": no description of a kind the corpus negates)."""
    if tokens[k : k + 1] in (["the"], ["a"]) and k + 2 < len(tokens) + 1:
        colour = k + 1
        if (
            colour < len(tokens)
            and tokens[colour] in _COLOURS
            and tokens[colour + 1 : colour + 2] in (["one"], ["ones"])
        ):
            return [tokens[colour]], colour + 2 - k
    lead = _longest(tokens, k, _EXCLUDED_LEADS)
    if not lead:
        return None
    j = k + lead
    j += _longest(tokens, j, _RELATIVE_LEADS)
    if j >= len(tokens) or tokens[j] not in _PREPOSITIONS:
        return None
    end = j
    while end < len(tokens) and tokens[end] not in (",", ".", ";", "and", "but", "please"):
        end += 1
    return tokens[j:end], end - k


def _except_clause(tokens: list[str]) -> list[str]:
    """ "X [, any of them] [is fine] [,] except (for) / but not <the one> <place>" -> "X that is not
    <place>", with each further "and not <the one(s)> <place>" -> "and not <place>"."""
    for i in range(1, len(tokens)):
        said = _longest(tokens, i, _EXCEPT)
        if not said:
            continue
        excluded = _excluded_description(tokens, i + said)
        if excluded is None:
            continue
        words, used = excluded
        before = tokens[:i]
        if before[-1:] == [","]:
            before = before[:-1]
        for phrase in _LEAVE_SAID:
            if tuple(before[-len(phrase) :]) == phrase:
                before = before[: -len(phrase)]
                break
        if before[-1:] == [","]:
            before = before[:-1]
        if not _NAMED_KIND.intersection(before):
            continue  # "put it down but not the one ...": no description to narrow
        if words[0] in _COLOURS and before[-1] not in _NAMED_KIND:
            # "any block from the row on my side , except the red ones": the clause would be the
            # last noun's ("my side that is not red"), not the described object's.
            continue
        out = [*before, "that", "is", "not", *words]
        k = i + said + used
        while tokens[k : k + 2] == ["and", "not"]:
            more = _excluded_description(tokens, k + 2)
            if more is None:
                break
            out += ["and", "not", *more[0]]
            k += 2 + more[1]
        return out + tokens[k:]
    return tokens


def _neither_nor(tokens: list[str]) -> list[str]:
    """ "that is in neither X nor Y" / "that 's neither in X nor in Y" -> "that is not in X and not
    in Y"; "neither red nor blue" -> "not red nor blue" (the corpus's chain of negated colours)."""
    if "neither" not in tokens or "nor" not in tokens:
        return tokens
    i = tokens.index("neither")
    n = tokens.index("nor", i) if "nor" in tokens[i:] else -1
    if n < 0 or i == 0:
        return tokens
    if tokens[i + 1 : i + 2] and tokens[i + 1] in _COLOURS and tokens[n + 1 : n + 2] and tokens[n + 1] in _COLOURS:
        return [*tokens[:i], "not", *tokens[i + 1 :]]
    if tokens[i - 1] in _PREPOSITIONS and tokens[i - 2 : i - 1] in (["is"], ["'s"], ["are"]):
        preposition = [tokens[i - 1]]  # "in neither the middle row nor the front row"
        first = tokens[i + 1 : n]
        second = tokens[n + 1 :]
        if second[:1] and second[0] in _PREPOSITIONS:
            preposition = []
        return [*tokens[: i - 1], "not", *preposition, *first, "and", "not", *preposition, *second]
    if (
        tokens[i + 1 : i + 2]
        and tokens[i + 1] in _PREPOSITIONS
        and tokens[n + 1 : n + 2]
        and tokens[n + 1] in _PREPOSITIONS
    ):
        return [*tokens[:i], "not", *tokens[i + 1 : n], "and", "not", *tokens[n + 1 :]]
    return tokens


def _part_of_group(tokens: list[str]) -> list[str]:
    """ "not part of the pair" / "not one of the pair" -> "not in the pair" (the corpus says a
    member of a group "in" it); "not part of the ring around the blue one" -> "not around the blue
    one" (what a ring around an object holds is what is around it)."""
    out = list(tokens)
    for i in range(1, len(tokens) - 3):
        if tokens[i - 1] not in ("not", "n't") or tokens[i] not in ("part", "one") or tokens[i + 1] != "of":
            continue
        j = i + 2
        if tokens[j] in ("the", "a", "that", "any"):
            j += 1
        if j >= len(tokens) or tokens[j] not in _GROUP_WORDS:
            continue
        if tokens[j] in ("ring", "circle", "group") and tokens[j + 1 : j + 2] == ["around"]:
            return [*tokens[:i], *tokens[j + 1 :]]
        return [*tokens[:i], "in", *tokens[i + 2 :]]
    return out


def negative_selection(tokens: list[str]) -> list[str]:
    """The rewrites of the module docstring, in order."""
    if not {"except", "not", "neither", "n't"} & set(tokens):
        return tokens
    return _part_of_group(_neither_nor(_except_clause(tokens)))
