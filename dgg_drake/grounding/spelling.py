"""Edit distance and a deletion-neighbourhood index for spelling correction (used by frontend.py).

`SpellingIndex(words, depth)` maps every string `depth` or fewer deletions away from a target word
to the targets (built once); a lookup deletes letters from the typed word the same way, so the
candidates within an edit distance come from a few dictionary probes, and each is then checked
with the optimal-string-alignment distance (insertions, deletions, substitutions, swaps).
"""

from __future__ import annotations

from collections.abc import Iterable
from itertools import combinations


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


class SpellingIndex:
    """Deletion-neighbourhood index of target words for edit distances up to `depth`.

    Args:
        words: Target words; earlier words win ties (pass them most frequent first).
        depth: The largest edit distance looked up (1 or 2).
    """

    def __init__(self, words: Iterable[str], depth: int):
        self.depth = depth
        self.rank: dict[str, int] = {}
        self._index: dict[str, list[str]] = {}
        for word in words:
            if word in self.rank or not word.isalpha():
                continue
            self.rank[word] = len(self.rank)
            for variant in _deletions(word, depth):
                self._index.setdefault(variant, []).append(word)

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
        return out
