"""Noise a person adds to a command: fillers and politeness before it, and typos in its words.

The front end (grounding/frontend.py) removes most fillers and corrects most typos before the parser
sees a command; the corpus adds some of both so that the model also survives what it misses. A
typo keeps its word's tag and grounding (the word is the same word, misspelt), so the tagger and
the factors learn to read it from its context and the scene.
"""

from __future__ import annotations

import numpy as np

FILLERS = (
    ("um", "UH"),
    ("uh", "UH"),
    ("okay", "UH"),
    ("okay so", "UH UH"),
    ("so", "UH"),
    ("well", "UH"),
    ("alright", "UH"),
    ("hmm", "UH"),
    ("hey robot ,", "UH UH PUNCT"),
    ("ok", "UH"),
    ("yeah", "UH"),
)
POLITE_OPENINGS = (
    ("please", "UH"),
    ("could you", "AUX PRP"),
    ("can you", "AUX PRP"),
    ("would you", "AUX PRP"),
    ("could you please", "AUX PRP UH"),
    ("robot , please", "UH PUNCT UH"),
)
TYPO_FRACTION = 0.0
"""Fraction of commands with one misspelt content word. Off in the shipped corpus: the misspelt
words became model words, and the front end's spelling correction then "corrected" nonsense into
them ("zorp" -> "dorp", read as "drop"); the tagger's pseudo-words and the factors' word dropout
already teach the model to ground words it does not know."""
TYPO_TAGS = frozenset({"VB"})
"""Only verbs are misspelt: a misspelt landmark noun taught the model to fall back on the table, and
misspelt adjectives taught the tagger that an unknown word after "the" is an adjective."""


def opening(rng: np.random.Generator) -> tuple[str, str] | None:
    """Words (and tags) said before the command, or None: a filler, a polite opening, or both."""
    r = rng.random()
    if r < 0.07:
        return FILLERS[int(rng.integers(len(FILLERS)))]
    if r < 0.17:
        return POLITE_OPENINGS[int(rng.integers(len(POLITE_OPENINGS)))]
    if r < 0.2:
        filler, polite = (
            FILLERS[int(rng.integers(len(FILLERS)))],
            POLITE_OPENINGS[int(rng.integers(len(POLITE_OPENINGS)))],
        )
        return f"{filler[0]} {polite[0]}", f"{filler[1]} {polite[1]}"
    return None


def misspell(word: str, rng: np.random.Generator) -> str:
    """`word` with one letter dropped, doubled, swapped with the next, or replaced by a neighbour."""
    if len(word) < 4 or not word.isalpha():
        return word
    i = int(rng.integers(1, len(word) - 1))
    kind = int(rng.integers(4))
    if kind == 0:
        return word[:i] + word[i + 1 :]
    if kind == 1:
        return word[:i] + word[i] + word[i:]
    if kind == 2:
        return word[:i] + word[i + 1] + word[i] + word[i + 2 :]
    letters = "abcdefghijklmnopqrstuvwxyz"
    return word[:i] + letters[int(rng.integers(26))] + word[i + 1 :]


def add_typo(tokens: list[str], tags: list[str], rng: np.random.Generator, protected=frozenset()) -> None:
    """Misspells one open-class token in place (TYPO_FRACTION of the calls), never a `protected` word."""
    if rng.random() >= TYPO_FRACTION:
        return
    positions = [
        i for i, (w, t) in enumerate(zip(tokens, tags)) if t in TYPO_TAGS and w not in protected and len(w) >= 4
    ]
    if positions:
        i = positions[int(rng.integers(len(positions)))]
        tokens[i] = misspell(tokens[i], rng)
