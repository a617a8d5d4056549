"""Whose view a spoken side is in: the view phrases ("from my side", "as you see it") and the rewrites
that carry a view said after a relation onto it ("to the left of the cup, my left" -> "to my left of
the cup"; ", in front from my side"), into the corpus's form (frontend_rules.py, frontend.py); and
the words said around a side that the corpus says otherwise ("over on my left", "the bottom left
block")."""

from __future__ import annotations

from dgg_drake import vocabulary
from dgg_drake.grounding import row_phrases
from dgg_drake.grounding.group_phrases import group_phrases
from dgg_drake.grounding.setup_sentences import singular

_SPEAKER_VIEW = tuple(
    tuple(p.split())
    for p in (
        "from my point of view",
        "from my perspective",
        "from my side",
        "from where i 'm standing",
        "from where i am standing",
        "from where i stand",
        "as i see it",
        "as i look at it",
        "on my side",
    )
)
_ROBOT_VIEW = tuple(
    tuple(p.split())
    for p in (
        "from your point of view",
        "from your perspective",
        "from your side",
        "as you see it",
        "as you look at it",
        "from where you are",
        "from where you 're standing",
        "from where you are standing",
    )
)
_VIEW_FIRST_WORDS = frozenset(phrase[0] for phrase in (*_SPEAKER_VIEW, *_ROBOT_VIEW))


_VIEW_SYNONYMS = {
    ("from", "the", "robot", "'s", "side"): ("from", "your", "side"),
    ("from", "the", "robot", "'s", "perspective"): ("from", "your", "perspective"),
    ("as", "seen", "from", "me"): ("from", "my", "point", "of", "view"),
    ("as", "seen", "by", "me"): ("from", "my", "point", "of", "view"),
    ("seen", "from", "me"): ("from", "my", "point", "of", "view"),
    ("as", "seen", "from", "you"): ("from", "your", "point", "of", "view"),
    ("as", "seen", "by", "you"): ("from", "your", "point", "of", "view"),
    ("seen", "from", "you"): ("from", "your", "point", "of", "view"),
    ("from", "my", "view"): ("from", "my", "point", "of", "view"),
    ("from", "your", "view"): ("from", "your", "point", "of", "view"),
    ("from", "my", "end"): ("from", "my", "side"),
    ("from", "your", "end"): ("from", "your", "side"),
    ("from", "where", "i", "sit"): ("from", "where", "i", "stand"),
    ("from", "where", "i", "'m", "sitting"): ("from", "where", "i", "stand"),
    ("from", "where", "you", "stand"): ("from", "where", "you", "are"),
}
"""Whose view, said in other words: the view phrase the parser knows."""
_RESTATED_RELATIONS = {
    ("left",): ("left",),
    ("right",): ("right",),
    ("in", "front"): ("front",),
    ("front",): ("front",),
    ("behind",): ("behind",),
    ("to", "the", "left"): ("left",),
    ("to", "the", "right"): ("right",),
    ("on", "the", "left"): ("left",),
    ("on", "the", "right"): ("right",),
}
"""The relation word said again before a view phrase (", left from where I'm standing"), and the
words of the relation it restates ("left" of "to the left of", "front" of "in front of")."""


def _restated_view(tokens: list[str]) -> list[str]:
    """An afterthought that says a relation again with whose view it is, as the view alone:
    "ten cm to the left of the cup, left from where I'm standing" -> "... the cup, from where I'm
    standing"; "in front of the box, in front from my side" -> "..., from my side". The restated
    words go only when the sentence said that relation (or its superlative, "leftmost") before
    them, so "..., left of the cup from my side" keeps its words."""
    if "," not in tokens or _VIEW_FIRST_WORDS.isdisjoint(tokens) and "seen" not in tokens:
        return tokens
    out = list(tokens)
    for k in range(len(out)):
        for said, view in _VIEW_SYNONYMS.items():
            if tuple(out[k : k + len(said)]) == said:
                out[k : k + len(said)] = view
    views = (*_SPEAKER_VIEW, *_ROBOT_VIEW)
    for k in range(len(out) - 1, 0, -1):
        if out[k] != ",":
            continue
        for restated, relation_words in _RESTATED_RELATIONS.items():
            after = k + 1 + len(restated)
            if tuple(out[k + 1 : after]) != restated or not any(tuple(out[after : after + len(v)]) == v for v in views):
                continue
            before = out[:k]
            word = relation_words[-1]
            if any(
                tuple(before[j : j + len(relation_words)]) == relation_words
                and before[j + len(relation_words) : j + len(relation_words) + 1] in (["of"], ["side"])
                or before[j] == f"{word}most"
                or word == "behind" == before[j]
                for j in range(len(before))
            ):
                del out[k + 1 : after]
                break
    return out


def _side_phrases(tokens: list[str]) -> list[str]:
    """Sides said in other words, as the corpus says them: "on your right side of the bowl" ->
    "to the right of the bowl" (the robot's side is what "the right of" means), "on my left side
    of" -> "to my left of"; "on the end to your left" / "at the end on my right" -> "at your left
    end", "at my right end"."""
    if "side" not in tokens and "end" not in tokens:
        return tokens
    out = list(tokens)
    k = 0
    while k < len(out):
        window = out[k : k + 5]
        if (
            len(window) == 5
            and window[0] in ("on", "to", "at")
            and window[1] in ("my", "your")
            and window[2] in ("left", "right")
            and window[3:] == ["side", "of"]
        ):
            out[k : k + 5] = ["to", "my" if window[1] == "my" else "the", window[2], "of"]
        elif (
            len(window) == 5
            and window[0] in ("on", "at")
            and window[1:3] == ["the", "end"]
            and window[3] in ("to", "on")
            and k + 5 < len(out)
            and window[4] in ("my", "your")
            and out[k + 5] in ("left", "right")
        ):
            out[k : k + 6] = ["at", window[4], out[k + 5], "end"]
        k += 1
    return out


_SIDE_SUPERLATIVES = {"frontmost": "front", "backmost": "back", "rearmost": "back"}
"""A superlative made of a side of the table ("the frontmost block"), and the side."""
_HEAD_NOUNS = frozenset(vocabulary.category_words()) | {"one", "ones"}


def _side_relative_clauses(tokens: list[str]) -> list[str]:
    """A side said in a relative clause, as the reduced relative the corpus says it: "the block that
    's on the far left" -> "the block on the far left" (read whole, "that 's on the" was a place of
    its own and "left" a stray word)."""
    if "that" not in tokens and "which" not in tokens:
        return tokens
    out = list(tokens)
    for k in range(len(out) - 4, 0, -1):
        if out[k] not in ("that", "which") or out[k + 1] not in ("'s", "is") or out[k + 2] != "on" or out[k - 1] == ",":
            continue  # (", which is on my left" after a place is the place's, not a side of its own)
        side = k + 5 if out[k + 4 : k + 5] in (["far"], ["very"]) else k + 4
        if out[k + 3] in ("the", "my", "your") and out[side : side + 1] in (["left"], ["right"]):
            if out[side + 1 : side + 2] not in (["of"], ["side"]):  # "that 's on the left of the cup" stays
                del out[k : k + 2]
    return out


def _side_superlatives(tokens: list[str]) -> list[str]:
    """ "the frontmost yellow block" -> "the yellow block furthest to my front", the form the corpus
    says a rank from the front or back in. Said without an owner, front and back are the speaker's
    (the speaker faces the robot across the table and calls the near side the front: the corpus's
    convention, corpus/selecting.py `_realise_rank`), "your frontmost" the robot's. The words
    go after the head noun of their noun phrase; with no head noun before a comma, as they are."""
    if _SIDE_SUPERLATIVES.keys().isdisjoint(tokens):
        return tokens
    out = list(tokens)
    for i, token in enumerate(out):
        if token not in _SIDE_SUPERLATIVES:
            continue
        head = next(
            (j for j in range(i + 1, min(i + 5, len(out))) if out[j] in _HEAD_NOUNS or singular(out[j]) in _HEAD_NOUNS),
            None,
        )
        if head is None or "," in out[i + 1 : head]:
            continue
        owner, start = ("your", i - 1) if i > 0 and out[i - 1] == "your" else ("my", i)
        phrase = ["furthest", "to", owner, _SIDE_SUPERLATIVES[token]]
        out = [*out[:start], *out[i + 1 : head + 1], *phrase, *out[head + 1 :]]
        return _side_superlatives(out)
    return out


_PARTICLE_PLACES = frozenset(
    {"on", "by", "near", "at", "in", "to", "towards", "toward", "beside", "next", "into", "onto"}
)
"""Prepositions that "over" may come before as a particle ("the cup over on your right")."""


def _place_particles(tokens: list[str]) -> list[str]:
    """ "over" said before a place's own preposition, where it only says "across there": "the cup
    over on your right" -> "the cup on your right", "carry it over to the plate" -> "carry it to
    the plate". "over the bowl" (above it) stays, and so does "over there" where it is the place
    ("put it over there"); after an object's noun it only points: "the bowl over there on my left"
    -> "the bowl on my left"."""
    if "over" not in tokens:
        return tokens
    out = []
    for i, w in enumerate(tokens):
        if w == "over" and tokens[i + 1 : i + 2] and tokens[i + 1] in _PARTICLE_PLACES:
            continue
        if w == "over" and tokens[i + 1 : i + 2] in (["there"], ["here"]) and i > 0 and _is_object_noun(tokens[i - 1]):
            continue
        if w in ("there", "here") and i > 1 and tokens[i - 1] == "over" and _is_object_noun(tokens[i - 2]):
            continue
        out.append(w)
    return out


def _is_object_noun(word: str) -> bool:
    return word in _HEAD_NOUNS or singular(word) in _HEAD_NOUNS


_NEAR_OR_FAR = {"front": "front", "back": "back", "bottom": "front", "top": "back"}
"""The words of a corner's side towards or away from the speaker, as the corpus says the side: the
speaker's "top" and "bottom" of the table seen as a map are its far and near sides (README of
benchmarks/language_eval; `_realise_rank` in corpus/selecting.py reads them so too)."""
_CORNER_NOUNS = frozenset({"corner", "corners"})


def _two_sided_corners(tokens: list[str]) -> list[str]:
    """A corner named by its two sides, in the words the parser reads as the corner's selectors:
    "the top left corner" -> "the back left corner"; an object named by its corner of the table,
    "the bottom right red block" -> "the red block closest to the front right corner" (the one
    nearest that corner, however far from it the objects stand: the table seen as a map, as it is
    said). Nothing else moves."""
    if _NEAR_OR_FAR.keys().isdisjoint(tokens):
        return tokens
    for i in range(len(tokens) - 1):
        if tokens[i] not in _NEAR_OR_FAR or tokens[i + 1] not in ("left", "right"):
            continue
        sides = [_NEAR_OR_FAR[tokens[i]], tokens[i + 1]]
        if i + 2 < len(tokens) and tokens[i + 2] in _CORNER_NOUNS:
            return [*tokens[:i], *sides, *_two_sided_corners(tokens[i + 2 :])]
        end = min(i + 5, len(tokens))
        head = next(
            (j for j in range(i + 2, end) if tokens[j] in _HEAD_NOUNS or singular(tokens[j]) in _HEAD_NOUNS), None
        )
        if head is None or any(w in _CLAUSE_BREAKS or w in _NOUN_PHRASE_ENDS for w in tokens[i + 2 : head]):
            continue
        start = i - 1 if i > 0 and tokens[i - 1] == "the" else i
        described = ["the", *tokens[i + 2 : head + 1], "closest", "to", "the", *sides, "corner"]
        return [*tokens[:start], *described, *_two_sided_corners(tokens[head + 1 :])]
    return tokens


_ORDINALS = frozenset({"first", "second", "third", "fourth", "fifth", "sixth", "seventh", "eighth", "ninth", "tenth"})
_CLAUSE_BREAKS = frozenset({",", "and", "then", "but", ".", ";"})
_NOUN_PHRASE_ENDS = frozenset({"in", "on", "at", "of", "near", "by", "next", "that", "which", "closest", "nearest"})


def _ordinal_side_said_later(tokens: list[str]) -> list[str]:
    """An ordinal's side said at the end of its noun phrase, after a place: "the third blue in the
    back row from your right" -> "the third blue from your right in the back row": the ordinal's
    "from <owner> <side>" at the end of its own words, before the place, as the corpus says a rank
    ("the third blue block from your right"), not a side of the row's own selector. Only when the
    ordinal has no side of its own and the side ends its clause ("from my left of the bowl" is a
    relation, not a count)."""
    if _ORDINALS.isdisjoint(tokens) or "from" not in tokens:
        return tokens
    for i, token in enumerate(tokens):
        if token not in _ORDINALS or tokens[i + 1 : i + 2] == ["from"]:
            continue
        for k in range(i + 2, len(tokens) - 2):
            if tokens[k] in _CLAUSE_BREAKS:
                break
            if (
                tokens[k] == "from"
                and tokens[k + 1] in ("my", "your", "the")
                and tokens[k + 2] in ("left", "right", "front", "back")
                and (k + 3 == len(tokens) or tokens[k + 3] in _CLAUSE_BREAKS | {"please", "end", "side"})
            ):
                end = next((j for j in range(i + 1, k) if tokens[j] in _NOUN_PHRASE_ENDS), None)
                if end is None or end == i + 1:
                    return tokens
                return [*tokens[:end], *tokens[k : k + 3], *tokens[end:k], *tokens[k + 3 :]]
        break
    return tokens


def _side_perspective(tokens: list[str]) -> list[str]:
    """Every rewrite of this module (after row_phrases.rewrite and group_phrases); then a left/right relation with
    whose side said afterwards, written as the corpus says it:
    "to the left of the cup, my left" (or ", on my left") -> "to my left of the cup"; "..., your right" or "from your
    point of view" -> "to the right of" (the robot's side is what "the right of" means)."""
    tokens = _ordinal_side_said_later(_two_sided_corners(_place_particles(group_phrases(row_phrases.rewrite(tokens)))))
    tokens = _restated_view(_side_phrases(_side_superlatives(_side_relative_clauses(tokens))))
    if "," not in tokens and _VIEW_FIRST_WORDS.isdisjoint(tokens):
        return tokens  # no view phrase and no afterthought (the common case, checked first)
    for view, owner in ((_SPEAKER_VIEW, "my"), (_ROBOT_VIEW, "your")):
        for phrase in view:
            for start in range(len(tokens) - len(phrase) + 1):
                if tuple(tokens[start : start + len(phrase)]) == phrase:
                    rewritten = _relation_side(tokens[:start], owner, None)
                    if rewritten is not None:
                        rest = tokens[start + len(phrase) :]
                        return [*rewritten[: len(rewritten) - (rewritten[-1:] == [","])], *rest]
    for k in range(len(tokens) - 2):
        if tokens[k] != ",":
            continue
        owner = k + 2 if tokens[k + 1] in ("on", "to") else k + 1  # ", my left" or ", on my left"
        if (
            owner + 1 < len(tokens)
            and tokens[owner] in ("my", "your")
            and tokens[owner + 1] in ("left", "right")
            and (owner + 2 == len(tokens) or tokens[owner + 2] in (",", "and", "then"))
        ):
            rewritten = _relation_side(tokens[:k], tokens[owner], tokens[owner + 1])
            if rewritten is not None:
                return [*rewritten, *tokens[owner + 2 :]]
    return tokens


def _relation_side(tokens: list[str], owner: str, side: str | None) -> list[str] | None:
    """`tokens` with its (last) "to/on the left of" relation said from `owner`'s side, or None if
    it has none (of `side`, when given); with `side` given, also a side that ends `tokens` as a
    place ("on the far right" -> "on my far right")."""
    for k in range(len(tokens) - 1, -1, -1):
        if (
            tokens[k] in ("left", "right")
            and (side is None or tokens[k] == side)
            and k + 1 < len(tokens)
            and (tokens[k + 1] == "of" or tokens[k + 1 : k + 3] == ["side", "of"])
        ):
            of = k + 1 if tokens[k + 1] == "of" else k + 2
            start = k - 2 if k >= 2 and tokens[k - 2] in ("to", "on") and tokens[k - 1] in ("the", "my", "your") else k
            prefix = ["to", "my", tokens[k], "of"] if owner == "my" else ["to", "the", tokens[k], "of"]
            return [*tokens[:start], *prefix, *tokens[of + 1 :]]
    if side is None:
        return None
    for k in range(len(tokens) - 1, 0, -1):  # a side said as a place: "on the far right, my right"
        if tokens[k] == side and k + 1 == len(tokens) and tokens[k - 1] in ("far", "very", "the"):
            article = k - 1 if tokens[k - 1] == "the" else k - 2
            if article >= 0 and tokens[article] == "the":
                return [*tokens[:article], owner, *tokens[article + 1 :]]
    return None
