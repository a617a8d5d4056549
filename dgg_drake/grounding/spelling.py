"""Edit distance and a deletion-neighbourhood index for spelling correction (used by frontend.py).

`SpellingIndex(words, depth)` maps every string `depth` or fewer deletions away from a target word
to the targets (built once); a lookup deletes letters from the typed word the same way, so the
candidates within an edit distance come from a few dictionary probes, and each is then checked
with the optimal-string-alignment distance (insertions, deletions, substitutions, swaps).
"""

from __future__ import annotations

from collections.abc import Iterable
from itertools import combinations

from dgg_drake.grounding.setup_sentences import DETERMINERS


def edit_distance(a: str, b: str, limit: int) -> int:
    """Optimal-string-alignment distance (insert, delete, substitute, swap two neighbours); any
    value above `limit` is returned as limit + 1."""
    if abs(len(a) - len(b)) > limit:
        return limit + 1
    previous2, previous = None, list(range(len(b) + 1))
    for i in range(1, len(a) + 1):
        current = [i] + [0] * len(b)
        for j in range(1, len(b) + 1):
            cost = 0 if a[i - 1] == b[j - 1] else 1
            current[j] = min(previous[j] + 1, current[j - 1] + 1, previous[j - 1] + cost)
            if i > 1 and j > 1 and a[i - 1] == b[j - 2] and a[i - 2] == b[j - 1]:
                current[j] = min(current[j], previous2[j - 2] + 1)
        if min(current) > limit:
            return limit + 1
        previous2, previous = previous, current
    return previous[-1]


def is_subsequence(short: str, long: str) -> bool:
    letters = iter(long)
    return all(c in letters for c in short)


def _deletions(word: str, depth: int) -> set[str]:
    out = {word}
    for k in range(1, depth + 1):
        if len(word) > k:
            for positions in combinations(range(len(word)), k):
                out.add("".join(c for i, c in enumerate(word) if i not in positions))
    return out


SOUND_ALIKE_SPELLINGS = (("ight", "ite"),)
"""Letter groups people write for one another by their sound ("uprite", "rite", "lite"): a typed word
that is a target with one of them written for the other is one slip from it (in letters "uprite" is
three from "upright" and two from "upside")."""


def sound_key(word: str) -> str:
    """`word` with every SOUND_ALIKE_SPELLINGS group written its second way."""
    for said, written in SOUND_ALIKE_SPELLINGS:
        word = word.replace(said, written)
    return word


class SpellingIndex:
    """Deletion-neighbourhood index of target words for edit distances up to `depth`; a typed word
    that sounds like a target (`sound_key`) is at distance 1 from it.

    Args:
        words: Target words; earlier words win ties (pass them most frequent first).
        depth: The largest edit distance looked up (1 or 2).
    """

    def __init__(self, words: Iterable[str], depth: int):
        self.depth = depth
        self.rank: dict[str, int] = {}
        self._index: dict[str, list[str]] = {}
        self._sounds: dict[str, list[str]] = {}
        for word in words:
            if word in self.rank or not word.isalpha():
                continue
            self.rank[word] = len(self.rank)
            for variant in _deletions(word, depth):
                self._index.setdefault(variant, []).append(word)
            if sound_key(word) != word:
                self._sounds.setdefault(sound_key(word), []).append(word)

    def candidates(self, word: str, limit: int) -> list[tuple[int, str]]:
        """(distance, target) of every target within `limit` (<= depth) of `word`."""
        limit = min(limit, self.depth)
        found = set()
        for variant in _deletions(word, limit):
            found.update(self._index.get(variant, ()))
        out = []
        for target in found:
            d = edit_distance(word, target, limit)
            if d <= limit:
                out.append((d, target))
        found_targets = {t for _, t in out}
        out += [(1, t) for t in self._sounds.get(sound_key(word), ()) if t != word and t not in found_targets]
        return out


_PHRASE_ENDS = frozenset(
    {"on", "in", "into", "onto", "next", "near", "by", "behind", "to", "and", "then", "that", "which"}
)
"""Words after which a noun phrase has ended ("the bowel on the left": "bowel" ends its phrase)."""


def scene_slips(
    tokens: list[str], scene: frozenset[str], typos: dict, project_words, colour_words, category_words
) -> dict[int, list[tuple[int, int, str]]]:
    """Words that the general word list knows but that stand where a colour or an object of
    the scene is named and are a slip of one ("the blu block", "the orng one", "a rd cup", "in the
    bowel"): a word that is not one of `project_words`, keeps the first letter of exactly one of
    the scene's colour or category words and is within edit distance 1 of it, or 2 when its
    letters are that word's with some left out ("orng"), read as that word (rather than as a rare
    general word it is also close to: "orng" is not "ong").

    Args:
        tokens: The text's tokens.
        scene: The scene's words (FrontEnd._scene_words).
        typos: The corrections found so far: token index -> (distance, tier, target) options.
        project_words, colour_words, category_words: The project's own words, colour and
            category words (containers supporting `in`).
    Returns:
        token index -> [(distance, 0, scene word)] for each slip found.
    """
    names = [w for w in scene if w in colour_words or w in category_words]
    out = {}
    for i, token in enumerate(tokens):
        if (
            any(tier == 0 for _, tier, _ in typos.get(i, ()))  # a slip of a project word already
            or not token.isalpha()
            or len(token) < 2
            or token in project_words
            or token in scene
            or not _names_a_thing_here(tokens, i, scene, colour_words, category_words)
        ):
            continue
        close = set()
        for name in names:
            if name[0] != token[0] or abs(len(name) - len(token)) > 2:
                continue
            distance = edit_distance(token, name, 2)
            if distance == 1 or distance == 2 and len(token) >= 3 and is_subsequence(token, name):
                close.add((distance, name))
        if close:
            best = min(close)
            if sum(1 for d, _ in close if d == best[0]) == 1:
                out[i] = [(best[0], 0, best[1])]
    return out


def _names_a_thing_here(tokens: list[str], i: int, scene: frozenset[str], colour_words, category_words) -> bool:
    """Whether tokens[i] stands where a noun phrase says a colour or its noun: before a
    category word or "one(s)", or after a determiner or colour at the end of the phrase."""
    following = tokens[i + 1] if i + 1 < len(tokens) else None
    previous = tokens[i - 1] if i > 0 else None
    if following in category_words or following in ("one", "ones") or following in scene:
        return True
    return (previous in DETERMINERS or previous in colour_words) and (
        following is None or not following.isalpha() or following in _PHRASE_ENDS
    )


def verb_of_gerund(word: str, ranked, known) -> str:
    """The verb of an "-ing" word ("putting" -> "put", "placing" -> "place"): the first of its
    possible stems that is in `ranked` (the project's words), else in `known`, else the bare stem."""
    stem = word[:-3]
    options = []
    if len(stem) >= 3 and stem[-1] == stem[-2] and stem[-1] not in "lsz":
        options.append(stem[:-1])
    options += [stem, stem + "e"]
    for option in options:
        if option in ranked:
            return option
    for option in options:
        if option in known:
            return option
    return stem
