"""Front-end rewrites of how a person says the manner of a motion (discourse.py's other rewrites
say what its pronouns and fragments stand for).

    plain_manner(tokens)   # "nice and slowly" -> "slowly"; "a bit more to the left" -> "a bit to the left"
                           # "lay it on its side" -> "lay it sideways"; "right side up" -> "upright"
    manner_words(part)     # "carefully now" -> ["carefully"]; "take it slow" -> ["slow"]; a part that says more -> None
    manner_said_first(sentences)   # "Take it slow. Put the bottle down." -> "put the bottle down slow"
                           # "speed it up" -> "move faster"; "slow down" -> "move more slowly"
                           # "keep it away from the laptop" -> "do n't bring it near the laptop"

They only rewrite words into the ones the corpus says the same thing with; the learned factors
read the result.
"""

from __future__ import annotations

from dgg_drake.grounding import lexicon

SPEED_WORDS = frozenset(word for key, words in lexicon.SEEDS.items() if key.startswith("speed=") for word in words)
"""Words that name a speed ("slowly", "faster")."""
_AMOUNTS = frozenset(w for w, tag in lexicon.CLOSED_CLASS_TAGS.items() if tag == "AMT")
SPEED_PHRASAL_VERBS = {("speed", "up"): "faster", ("hurry", "up"): "faster", ("slow", "down"): "more slowly"}
"""A phrasal verb that changes the speed, not the place ("slow down" is no move down): its manner."""
_SPEED_PHRASAL_OBJECTS = frozenset({"it", "things", "that", "this"})
_CLAUSE_BREAKS = frozenset({",", "and", "then", "but", "just", "please"})
_KEPT_OBJECTS = frozenset({"it", "that", "this", "them"})
_KEEPING_VERBS = frozenset({"keep", "hold"})


def plain_manner(tokens: list[str]) -> list[str]:
    """ "nice and slowly" -> "slowly"; "a bit more to the left" -> "a bit to the left" (the amount
    is "a bit"); a clause that starts with a speed's phrasal verb ("speed it up", "slow down near
    the laptop") -> "move faster", "move more slowly near the laptop"; keeping what is carried away
    from something, "keep it (well) away from the laptop" -> "do n't bring it near the laptop" (the
    corpus says a place to stay clear of as a negated one: the laptop is to avoid, not a place to
    put it down at)."""
    tokens = _orientation_phrases(_keep_away(_speed_phrasal_verbs(tokens)))
    if "nice" not in tokens and "more" not in tokens:
        return tokens
    out = []
    for i, word in enumerate(tokens):
        following = tokens[i + 1 : i + 3]
        if word == "nice" and following[:1] == ["and"] and following[1:] and following[1] in SPEED_WORDS:
            continue
        if word == "and" and tokens[i - 1 : i] == ["nice"] and following[:1] and following[0] in SPEED_WORDS:
            continue
        if word == "more" and i and tokens[i - 1] in _AMOUNTS:
            continue
        out.append(word)
    return out


_ORIENTATION_PHRASES = {
    ("on", "its", "side"): ("sideways",),
    ("on", "it", "'s", "side"): ("sideways",),  # "its" typed as "it's"
    ("right", "side", "up"): ("upright",),
    ("the", "right", "way", "up"): ("upright",),
    ("right", "way", "up"): ("upright",),
}
"""An orientation said in other words than the corpus's ("lay it on its side" -> "lay it sideways")."""


def _orientation_phrases(tokens: list[str]) -> list[str]:
    if "side" not in tokens and "way" not in tokens:
        return tokens
    out = list(tokens)
    for said, word in _ORIENTATION_PHRASES.items():
        k = next((k for k in range(len(out)) if tuple(out[k : k + len(said)]) == said), None)
        if k is not None:
            out[k : k + len(said)] = word
    return out


def _speed_phrasal_verbs(tokens: list[str]) -> list[str]:
    if not any(w in ("speed", "hurry", "slow") for w in tokens):
        return tokens
    out, i = [], 0
    while i < len(tokens):
        word = tokens[i]
        starts_clause = not out or out[-1] in _CLAUSE_BREAKS
        k = i + 2 if tokens[i + 1 : i + 2] and tokens[i + 1] in _SPEED_PHRASAL_OBJECTS else i + 1
        manner = SPEED_PHRASAL_VERBS.get((word, tokens[k] if k < len(tokens) else ""))
        if starts_clause and manner is not None:
            out += ["move", *manner.split()]
            i = k + 1
            continue
        out.append(word)
        i += 1
    return out


def _keep_away(tokens: list[str]) -> list[str]:
    if "away" not in tokens:
        return tokens
    for i, word in enumerate(tokens):
        starts_clause = i == 0 or tokens[i - 1] in _CLAUSE_BREAKS
        k = i + 2 if tokens[i + 2 : i + 3] == ["well"] else i + 1
        if (
            starts_clause
            and word in _KEEPING_VERBS
            and tokens[i + 1 : i + 2]
            and tokens[i + 1] in _KEPT_OBJECTS
            and tokens[k + 1 : k + 3] == ["away", "from"]
        ):
            return [*tokens[:i], "do", "n't", "bring", tokens[i + 1], "near", *_keep_away(tokens[k + 3 :])]
    return tokens


_MANNER_FRAME_WORDS = frozenset(
    {
        "and",
        "very",
        "really",
        "nice",
        "now",
        "go",
        "move",
        "be",
        "take",
        "it",
        "things",
        "please",
        "so",
        "just",
        "a",
        "bit",
        "little",
        "more",
        "extra",
        "super",
        "okay",
        "ok",
        "but",
        "do",
        "this",
        "that",
    }
)
"""Words that may be said around a speed in a part that says only the speed ("go slow", "take it
slow", "carefully now", "nice and gently please")."""


def manner_words(part: list[str]) -> list[str] | None:
    """The speed words of a part (a sentence or a comma part) that says nothing but how to move,
    each once ("carefully now" -> [carefully]; "take it slow" -> [slow]; "quick quick" -> [quick]),
    or None if the part says more (a place, an object, another verb). They are said after the
    task without an "and", which would start a clause of its own."""
    speeds = [w for w in part if w in SPEED_WORDS]
    if not speeds or not all(w in SPEED_WORDS or w in _MANNER_FRAME_WORDS for w in part):
        return None
    return list(dict.fromkeys(speeds))


def manner_said_first(sentences: list[list[str]]) -> list[list[str]]:
    """A sentence that only says how to move, said before the command it is about, said after it
    as the command's manner: "take it slow . put the bottle down near the plate" -> "put the
    bottle down near the plate slow" (the corpus says a manner after the task)."""
    out: list[list[str]] = []
    pending: list[str] = []
    for index, sentence in enumerate(sentences):
        words = manner_words(sentence)
        if words is not None and index + 1 < len(sentences) and manner_words(sentences[index + 1]) is None:
            pending = [*pending, *(w for w in words if w not in pending)]
            continue
        said_again = any(w in SPEED_WORDS for w in sentence)
        out.append([*sentence, *pending] if pending and not said_again else sentence)
        pending = []
    return out
