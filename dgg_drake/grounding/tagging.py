"""Words and their part-of-speech tags: `tokenize` and the `Tagger` (the first two steps of parsing.py).

`tokenize(text)` -> lower-cased word tokens (NLTK's rule-based `NLTKWordTokenizer`, "20cm" split to
"20", "cm"; raises ValueError for a non-str). `Tagger` is NLTK's averaged perceptron trained on our
corpus's tagged sentences in the coarse tag set `lexicon.TAGS`; closed-class words always get their
lexicon tag and a word never seen in training only an open-class tag (`OPEN_CLASS_TAGS`). Its weights
round-trip through `to_json` / `from_json` (plain JSON, never a pickle).
"""

from __future__ import annotations

import math
import random
import re

from nltk.tag.perceptron import PerceptronTagger
from nltk.tokenize import NLTKWordTokenizer

from dgg_drake.grounding import lexicon
from dgg_drake.grounding.not_fitted import ModelNotFittedError

_WORD_TOKENIZER = NLTKWordTokenizer()


_NUMBER_UNIT = re.compile(r"(\d)(?!(?:st|nd|rd|th)\b)([a-z])")
"""A number glued to its unit ("20cm"), not an ordinal ("4th")."""


_QUOTES = str.maketrans({"\u2019": "'", "\u2018": "'", "\u201c": '"', "\u201d": '"'})


_PLAIN_TOKEN = re.compile(r"(?:[a-z]+|\d+(?:\.\d+)?|[,.!?;:]|'s|'re|'ll|'m|'ve|'d|n't)\Z")
"""A token the NLTK tokenizer leaves as it is when it stands between spaces (the front end's output
is made of these: tests/test_grounding_parsing.py checks that both ways give the same tokens)."""


def tokenize(text: str) -> list[str]:
    """Lower-cased word tokens of `text` ("Don't" -> "do", "n't"; "20cm" -> "20", "cm")."""
    if not isinstance(text, str):
        raise ValueError(f"command text must be a str, got {type(text).__name__}")
    parts = text.split()
    if all(_PLAIN_TOKEN.match(part) for part in parts):
        return parts  # already split (the front end's normalized text): NLTK would return the same
    return nltk_tokenize(text)


def nltk_tokenize(text: str) -> list[str]:
    """`tokenize` by NLTK's tokenizer alone, whatever the text (about 0.3 ms a command)."""
    text = text.translate(_QUOTES).lower()
    text = _NUMBER_UNIT.sub(r"\1 \2", text)
    tokens = []
    for token in _WORD_TOKENIZER.tokenize(text):
        # The tokenizer keeps "10-inch" and "blue-ish" whole; split on hyphens so the parts are words.
        if "-" in token and token != "-":
            tokens.extend(t for t in token.split("-") if t)
        elif token not in ('"', "``", "''", "'", "`", "(", ")", "[", "]"):
            tokens.append(token)
    return tokens


OPEN_CLASS_TAGS = ("VB", "JJ", "NN", "NNS", "RB", "DIR")
"""Tags a word never seen in training can get: every other tag is a closed class listed in the lexicon."""


class Tagger:
    """Part-of-speech tagger: NLTK's averaged perceptron trained on our own tagged sentences.

    Closed-class words (lexicon.CLOSED_CLASS_TAGS) always get their lexicon tag. A word never seen
    in training can only get an open-class tag (OPEN_CLASS_TAGS), chosen by the perceptron from
    its suffix and its neighbours. So that the perceptron learns to tag unseen words from context,
    training also shows it copies of sentences with an open-class word replaced by a random
    pseudo-word (a standard treatment of unknown words).
    """

    def __init__(self):
        self._perceptron = PerceptronTagger(load=False)
        self._known_words: frozenset[str] = frozenset()
        self._trained = False

    def train(self, tagged_sentences: list[list[tuple[str, str]]], seed: int = 0, iterations: int = 5) -> Tagger:
        """Trains on sentences of (word, tag) pairs; deterministic for a given seed."""
        if not tagged_sentences:
            raise ValueError("Tagger.train needs at least one tagged sentence")
        for sentence in tagged_sentences:
            for word, tag in sentence:
                if tag not in lexicon.TAGS:
                    raise ValueError(f"unknown tag {tag!r} for {word!r}; expected one of {lexicon.TAGS}")
        rng = random.Random(seed)
        augmented = [list(s) for s in tagged_sentences]
        for sentence in tagged_sentences:
            open_positions = [
                i
                for i, (w, t) in enumerate(sentence)
                if t in ("VB", "JJ", "NN", "NNS", "RB") and w not in lexicon.CLOSED_CLASS_TAGS
            ]
            if open_positions and rng.random() < 0.6:
                copy = list(sentence)
                for i in rng.sample(open_positions, min(len(open_positions), rng.choice((1, 2)))):
                    copy[i] = (_pseudo_word(rng, copy[i][1]), copy[i][1])
                augmented.append(copy)
        self._known_words = frozenset(w for s in tagged_sentences for w, _ in s)
        # NLTK's trainer shuffles with the global `random`; seed it here and put it back afterwards.
        state = random.getstate()
        try:
            random.seed(seed)
            self._perceptron.train(augmented, nr_iter=iterations)
        finally:
            random.setstate(state)
        self._trained = True
        return self

    def tag(self, tokens: list[str]) -> list[str]:
        """One tag per token."""
        if not self._trained:
            raise ModelNotFittedError("the Tagger is not trained; call train() or Tagger.from_json()")
        if not tokens:
            return []
        perceptron = self._perceptron
        model = perceptron.model
        prev, prev2 = perceptron.START
        context = perceptron.START + [perceptron.normalize(w) for w in tokens] + perceptron.END
        out = []
        for i, word in enumerate(tokens):
            tag = lexicon.CLOSED_CLASS_TAGS.get(word) or perceptron.tagdict.get(word)
            if word == "little" and i and tokens[i - 1] in _SIZE_DETERMINERS:
                tag = "JJ"  # "the little red one" is a size, "a little" an amount
            if not tag and _is_numeral(word):
                tag = "CD"  # "25", "1.5": every numeral is a number, seen in training or not
            if not tag:
                features = perceptron._get_features(i, word, context, prev, prev2)
                scores: dict[str, float] = {}
                for feature, value in features.items():
                    weights = model.weights.get(feature)
                    if weights:
                        for label, weight in weights.items():
                            scores[label] = scores.get(label, 0.0) + value * weight
                allowed = model.classes if word in self._known_words or _is_number(word) else OPEN_CLASS_TAGS
                tag = max(sorted(allowed), key=lambda label: scores.get(label, 0.0))
            out.append(tag)
            prev2, prev = prev, tag
        return out

    def to_json(self) -> dict:
        """Weights, tag dictionary, classes and known words as plain JSON types."""
        if not self._trained:
            raise ModelNotFittedError("the Tagger is not trained")
        weights, tagdict, classes = self._perceptron.encode_json_obj()
        # Rounded weights keep the shipped file small; tags are decided by clear margins.
        weights = {f: {t: round(w, 3) for t, w in v.items() if abs(w) >= 1e-3} for f, v in weights.items()}
        weights = {f: v for f, v in weights.items() if v}
        return {
            "weights": weights,
            "tagdict": tagdict,
            "classes": sorted(classes),
            "known_words": sorted(self._known_words),
        }

    @staticmethod
    def from_json(data: dict) -> Tagger:
        """The inverse of to_json(); ValueError if the data is not a tagger."""
        if not isinstance(data, dict) or set(data) != {"weights", "tagdict", "classes", "known_words"}:
            raise ValueError("tagger data must be a JSON object with keys weights, tagdict, classes, known_words")
        classes = data["classes"]
        if not isinstance(classes, list) or not all(c in lexicon.TAGS for c in classes):
            raise ValueError(f"tagger classes must be tags of lexicon.TAGS, got {classes!r:.200}")
        weights = data["weights"]
        if not isinstance(weights, dict) or not all(isinstance(v, dict) for v in weights.values()):
            raise ValueError("tagger weights must map feature -> {tag: weight}")
        tagger = Tagger()
        perceptron = tagger._perceptron
        try:
            perceptron.model.weights = {str(f): {str(t): float(w) for t, w in v.items()} for f, v in weights.items()}
            perceptron.tagdict = {str(k): str(v) for k, v in data["tagdict"].items()}
        except (TypeError, ValueError, AttributeError) as error:
            raise ValueError(f"tagger weights or tag dictionary are malformed: {error}") from error
        perceptron.classes = set(classes)
        perceptron.model.classes = perceptron.classes
        tagger._known_words = frozenset(str(w) for w in data["known_words"])
        tagger._trained = True
        return tagger


_SIZE_DETERMINERS = frozenset({"the", "that", "this", "my", "your", "those", "these"})
"""Determiners after which "little" is the size ("the little cup"), not the amount of "a little"."""


def _pseudo_word(rng: random.Random, tag: str) -> str:
    letters = "abcdefghiklmnoprstuvwy"
    word = "".join(rng.choice(letters) for _ in range(rng.randint(3, 8)))
    if tag == "RB":
        return word + "ly"  # manner adverbs: the suffix the perceptron should learn to read
    return word + "s" if tag == "NNS" else word


def _is_numeral(word: str) -> bool:
    try:
        return word[:1].isdigit() and math.isfinite(float(word))
    except ValueError:
        return False


def _is_number(word: str) -> bool:
    return bool(word) and (word[0].isdigit() or word in lexicon.NUMBER_WORDS)
