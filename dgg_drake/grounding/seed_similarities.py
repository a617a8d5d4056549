"""`SeedSimilarities`: how near a phrase's words are to every seed token (lexicon.SEEDS), the word
features the factors weigh (features.py builds the rest)."""

from __future__ import annotations

import numpy as np

from dgg_drake.grounding import lexicon
from dgg_drake.grounding.similarity import WordSimilarity


class SeedSimilarities:
    """Cached similarity of words to every seed token (lexicon.SEEDS), vectorised over seeds.

    The similarity of a word to a seed token is its GloVe cosine to the token's *prototype*: the
    mean of the unit vectors of the token's seed words (a centroid, renormalised), not the maximum
    over single seed words, which lets one noisy neighbour decide (docs/design.md, "Grounding":
    seed-word prototypes, 2026-12-12).
    """

    def __init__(self, similarity: WordSimilarity):
        self.similarity = similarity
        self.tokens = list(lexicon.SEEDS)
        self.slot_of = {t: t.split("=")[0] for t in self.tokens}
        self.slot_tokens: dict[str, list[int]] = {}
        for i, t in enumerate(self.tokens):
            self.slot_tokens.setdefault(self.slot_of[t], []).append(i)
        self.token_position = {t: i for i, t in enumerate(self.tokens)}
        self._word_cache: dict[tuple[str, bool], np.ndarray] = {}
        self.slot_code_cache: dict[tuple[str, tuple[str, ...]], tuple] = {}
        self._prototypes = None
        self._exact = {}
        for i, t in enumerate(self.tokens):
            for phrase in lexicon.SEEDS[t]:
                self._exact.setdefault(phrase, []).append(i)

    def _prototype_sums(self):
        """(sums (T, d), squared norms (T,), seed word -> token indices whose sum it is in)."""
        if self._prototypes is None:
            sums, members = [], {}
            for i, t in enumerate(self.tokens):
                total = None
                for phrase in lexicon.SEEDS[t]:
                    for w in phrase.split():
                        v = self.similarity.vector(w)
                        if v is None:
                            continue
                        total = v.copy() if total is None else total + v
                        members.setdefault(w, []).append(i)
                sums.append(total)
            width = next(len(v) for v in sums if v is not None)
            matrix = np.array([v if v is not None else np.zeros(width) for v in sums])
            self._prototypes = (matrix, np.einsum("ij,ij->i", matrix, matrix), members)
        return self._prototypes

    def of_word(self, word: str, leave_one_out: bool = False) -> np.ndarray:
        """(len(SEEDS),) cosine similarity of `word` to each seed token's prototype.

        Exact seed words get 1.0 for their own tokens.

        leave_one_out: compute the prototypes without `word` (and no exact matches), i.e. the
            similarities the word would get if it were not a seed word -- used in training to
            simulate words the model has never seen.
        """
        key = (word, leave_one_out)
        cached = self._word_cache.get(key)
        if cached is not None:
            return cached
        out = np.zeros(len(self.tokens))
        v = self.similarity.vector(word) if not word.startswith(("POS=", "<")) else None
        if v is not None:
            sums, squared_norms, members = self._prototype_sums()
            dots = sums @ v
            squared = squared_norms.copy()
            if leave_one_out and word in members:
                own = members[word]
                # Remove the word's own unit vector from the sums it is part of (v . v = 1).
                squared[own] = squared[own] - 2.0 * dots[own] + 1.0
                dots[own] = dots[own] - 1.0
            norms = np.sqrt(np.maximum(squared, 0.0))
            out = np.where(norms > 1e-9, dots / np.maximum(norms, 1e-9), 0.0)
        if not leave_one_out:
            out[self._exact.get(word, [])] = 1.0
        self._word_cache[key] = out
        return out

    def of_phrase(self, words, leave_one_out: bool = False) -> np.ndarray:
        content = [w for w in words if w not in lexicon.STOP_WORDS]
        if not content:
            return np.zeros(len(self.tokens))
        return np.max([self.of_word(w, leave_one_out) for w in content], axis=0)


# ------------------------------------------------------------------------------------ nodes
