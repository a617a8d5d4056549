"""What a generated command is: its tokens with their true tags and groundings, and its meaning."""

from __future__ import annotations

from dataclasses import dataclass

from dgg_drake import vocabulary
from dgg_drake.grounding.groundings import Grounding
from dgg_drake.world import World

HELD_OUT_FORMS = ("particle_shift", "preverbal_adverb", "trailing_please")
"""Sentence forms only the held-out set uses: "pick the block up", "slowly move ...", "..., please"."""

OBJECT_SIZES = vocabulary.OBJECT_SIZES
TABLE_TOP_Z = 0.72
TABLE_THICKNESS = 0.05


# ------------------------------------------------------------------------------------ samples
@dataclass(frozen=True)
class ClauseTruth:
    """What one clause means (the fields the grounding result reports).

    Attributes:
        command: One of lexicon.COMMANDS.
        negated: Whether the clause is negated.
        object: Name of the object acted on (None for motions with no object).
        reference: Name of the landmark ("robot"/"speaker" for agents; None if none).
        relation: The destination relation ("on", "left_of", "there", ...) or None.
        direction, speed, orientation, amount: Modifier values or None.
        distance_m: A said distance [m] or None.
        latent_key: The root-grounding key the latent H model is indexed by.
        H_relative: The true relative cost parameters (latent.RELATIVE_FIELDS order).
    """

    command: str
    negated: bool
    object: str | None
    reference: str | None
    relation: str | None
    direction: str | None = None
    speed: str | None = None
    orientation: str | None = None
    amount: str | None = None
    distance_m: float | None = None
    latent_key: str = ""
    H_relative: tuple[float, ...] = ()


@dataclass(frozen=True)
class Sample:
    """One generated command.

    Attributes:
        text: The command as a person would type it.
        tokens, tags: Its tokens (as parsing.tokenize gives them) and their true tags.
        kinds: Per token, the phrase kind it belongs to (VP, NEG, NP, ADJ, NOUN, SEL, PP, MOD,
            DIST, or "" for fillers such as "please" and "and").
        groundings: Per token, the true grounding of its phrase (None for NP tokens and fillers).
        np_ids: Per token, the id of the innermost noun phrase it belongs to (-1: none).
        np_groundings: The true grounding of each noun phrase, by id.
        clauses: The meaning of each clause, in order.
        world: The environment.
        previous_object, previous_reference: Context from the previous command (for "that one",
            "there"), or None.
        form: The sentence form's name; synonym_held_out: whether a held-out synonym was used.
    """

    text: str
    tokens: tuple[str, ...]
    tags: tuple[str, ...]
    kinds: tuple[str, ...]
    groundings: tuple[Grounding | None, ...]
    np_ids: tuple[int, ...]
    np_groundings: tuple[Grounding, ...]
    clauses: tuple[ClauseTruth, ...]
    world: World
    previous_object: str | None = None
    previous_reference: str | None = None
    form: str = ""
    synonym_held_out: bool = False


class _Realiser:
    """Collects tokens with their tags and annotations."""

    def __init__(self):
        self.tokens: list[str] = []
        self.tags: list[str] = []
        self.kinds: list[str] = []
        self.groundings: list[Grounding | None] = []
        self.np_ids: list[int] = []
        self.np_groundings: list[Grounding] = []
        self.np_stack: list[int] = []

    def add(self, words: str, tags, kind: str, grounding: Grounding | None = None):
        words = words.split()
        if isinstance(tags, str):
            tags = tags.split()
        assert len(tags) == len(words), (words, tags)
        np_id = self.np_stack[-1] if self.np_stack else -1
        for w, t in zip(words, tags):
            self.tokens.append(w)
            self.tags.append(t)
            self.kinds.append(kind)
            self.groundings.append(grounding)
            self.np_ids.append(np_id if kind in ("NP", "ADJ", "NOUN", "SEL") else (np_id if kind == "" else -1))

    def open_np(self, grounding: Grounding) -> int:
        self.np_groundings.append(grounding)
        self.np_stack.append(len(self.np_groundings) - 1)
        return self.np_stack[-1]

    def close_np(self):
        self.np_stack.pop()

    def text(self) -> str:
        out = ""
        for w in self.tokens:
            if not out:
                out = w
            elif w in ("n't", ",", ".", "!", "?"):
                out += w
            else:
                out += " " + w
        return out


# ------------------------------------------------------------------------------------ words
_VERB_TAGS = {
    "pick up": "VB RP",
    "lift up": "VB RP",
    "put down": "VB RP",
    "set down": "VB RP",
    "let go of": "VB RP IN",
    "stop moving": "VB VB",
}
_PREP_TAGS = {
    "on top of": "IN NN IN",
    "close to": "JJ IN",
    "next to": "IN IN",
    "to the left of": "IN DT DIR IN",
    "left of": "DIR IN",
    "on the left of": "IN DT DIR IN",
    "to the right of": "IN DT DIR IN",
    "right of": "DIR IN",
    "on the right of": "IN DT DIR IN",
    "in front of": "IN NN IN",
    "in back of": "IN DIR IN",
    "in between": "IN IN",
    "surrounded by": "VB IN",
    "encircled by": "VB IN",
    "right against": "RB IN",
    "away from": "IN IN",
    "far from": "IN IN",
    "closer to": "JJ IN",
    "over to": "IN IN",
}
_MOD_TAGS = {
    "more slowly": "RB RB",
    "upside down": "RB DIR",
    "a little": "DT AMT",
    "a bit": "DT AMT",
    "a little bit": "DT AMT AMT",
    "a lot": "DT AMT",
    "slightly": "AMT",
    "far": "AMT",
}


def _tags_for(phrase: str, default: str) -> str:
    n = len(phrase.split())
    return " ".join([default] * n)
