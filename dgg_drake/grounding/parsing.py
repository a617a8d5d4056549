"""From a command string to the phrase tree of the Dynamic Grounding Graph.

The paper parses with NLTK; NLTK's downloadable models cannot be used here (no network), so this
module uses only what NLTK offers with no data:

1. `tokenize`: NLTK's `NLTKWordTokenizer` (rule based) after lower-casing and splitting "20cm"
   (not "4th").
2. `Tagger`: NLTK's averaged `PerceptronTagger(load=False)`, trained on the tagged sentences our own
   corpus generator writes (`corpus/`), in a coarse tag set made for this grammar
   (`lexicon.TAGS`). Closed-class words (determiners, prepositions, pronouns, ...) always get their
   lexicon tag. The weights are stored as JSON in the model directory.
3. `Parser`: NLTK's `RegexpParser` chunks the tag sequence into base phrases (negation, verb group,
   distance, ...), then a small deterministic attachment pass builds the tree.

The tree (one `PhraseNode` per word phrase lambda_i of the paper) has these node kinds:

    S     the whole text; children: one node per clause (clauses split at "and"/"but"/"then"/",")
    NEG   negation ("don't", "do not", "never"); child: the VP it negates (paper Fig. 3b)
    VP    verb + particle ("pick up", "set ... down"); words may be empty for a bare noun phrase
          ("the green block next to the cup" means pick it up). Children: NP, PP, MOD, DIST.
    NP    a noun phrase's own words (determiners, pronoun, number, possessor: "the", "it", "the
          two", "there", "the robot 's", "the other"); children: ADJ, NOUN, SEL, PP (modifiers)
    ADJ   one prenominal adjective ("green", "crimson", or a plural colour: "the greens"), or a
          colour said in a relative clause, one ADJ per colour ("which is not red", "or blue")
    NOUN  the head noun(s) ("block", "soda can", "ones", a table region: "edge", "left side",
          "middle" of "the middle of the table", a group: "pair", "cluster", a row: "row", "line")
    SEL   a selector: superlative / ordinal / size adjective with its side and perspective
          ("second ... from your right", "leftmost", "only", "lone", "small", "furthest to my
          left", "closest to" + an anchor NP child), also in a relative clause ("that is the
          second closest to you") and with a whose-view afterthought ("from your point of view");
          "at my left end" (of a row); "front", "back", "far" before a row noun ("the front row")
    PP    a preposition ("on", "next to", "just in front of", "touching", "surrounded by"); child:
          its NP. A relative clause ("that is next to", "which isn't near", "sitting left of",
          "not by") is a PP whose own words start with the clause's words; a negation among
          them offers the negated locations too. "the pair of yellows" keeps its "of" phrase.
    MOD   an adverb / direction / orientation ("slowly", "left", "to my left", "upright")
    DIST  a distance or amount ("20 cm", "10 inches", "half a metre", "a little"); value in metres
    FRAG  fallback for text with no verb and no noun phrase: all its words

Attachment of a prepositional phrase after the object ("put the cup on the table" vs "pick up the
block on the table"): after a verb of placing or moving, the last such PP is the destination (child
of the VP) and earlier ones modify the object; after any other verb all of them modify the object.
The verb's sense is looked up among the training verbs and, for a verb never seen, taken as the
sense whose seed words are most similar by GloVe.

Word lists here decide structure only (which words form a relative clause, a region noun, a
selector); what each phrase means is left to the learned factors. "no," at the start of a clause is
an answer ("no, the other one"), not a negation.

Parsing never raises for any string: text it cannot analyse becomes FRAG nodes.
"""

from __future__ import annotations

import json
import math
import random
import re
from dataclasses import dataclass

from nltk.chunk import RegexpParser
from nltk.tag.perceptron import PerceptronTagger
from nltk.tokenize import NLTKWordTokenizer
from nltk.tree import Tree

from dgg_drake.grounding import lexicon
from dgg_drake.grounding.numbers import distance_metres as _distance_metres

MAX_TOKENS = 150
"""Longer input is not parsed (it is reported as not understood); keeps the worst case bounded."""

_WORD_TOKENIZER = NLTKWordTokenizer()
_NUMBER_UNIT = re.compile(r"(\d)(?!(?:st|nd|rd|th)\b)([a-z])")
"""A number glued to its unit ("20cm"), not an ordinal ("4th")."""
_QUOTES = str.maketrans({"\u2019": "'", "\u2018": "'", "\u201c": '"', "\u201d": '"'})


def tokenize(text: str) -> list[str]:
    """Lower-cased word tokens of `text` ("Don't" -> "do", "n't"; "20cm" -> "20", "cm")."""
    if not isinstance(text, str):
        raise ValueError(f"command text must be a str, got {type(text).__name__}")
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
            raise RuntimeError("the Tagger is not trained; call train() or Tagger.from_json()")
        if not tokens:
            return []
        perceptron = self._perceptron
        model = perceptron.model
        prev, prev2 = perceptron.START
        context = perceptron.START + [perceptron.normalize(w) for w in tokens] + perceptron.END
        out = []
        for i, word in enumerate(tokens):
            tag = lexicon.CLOSED_CLASS_TAGS.get(word) or perceptron.tagdict.get(word)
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
            raise RuntimeError("the Tagger is not trained")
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


@dataclass(frozen=True)
class PhraseNode:
    """One word phrase lambda_i of the grounding graph.

    Attributes:
        kind: Node kind (S, NEG, VP, NP, ADJ, NOUN, SEL, PP, MOD, DIST, FRAG; see module docstring).
        words: This phrase's own words (its children's words are not included).
        tags: Their part-of-speech tags.
        token_indices: Position of each own word in the token list of the text.
        children: Child phrases, in word order.
        value: For DIST: the distance in metres if a number was said, else None.
    """

    kind: str
    words: tuple[str, ...] = ()
    tags: tuple[str, ...] = ()
    token_indices: tuple[int, ...] = ()
    children: tuple[PhraseNode, ...] = ()
    value: float | None = None

    def bracketed(self) -> str:
        """Penn-style bracketing, e.g. "(NEG do n't (VP put (NP it) (NP there)))"."""
        parts = [self.kind, *self.words, *(c.bracketed() for c in self.children)]
        return "(" + " ".join(parts) + ")"

    def to_nltk(self) -> Tree:
        """The same tree as an nltk.Tree (own words as leaves, before the children)."""
        return Tree(self.kind, [*self.words, *(c.to_nltk() for c in self.children)])

    def walk(self):
        """This node and all below it, parents before children."""
        yield self
        for child in self.children:
            yield from child.walk()

    def all_token_indices(self) -> tuple[int, ...]:
        return tuple(sorted(i for node in self.walk() for i in node.token_indices))

    def text(self) -> str:
        """The words of this phrase and its children, in the order they were said."""
        return " ".join(self._words_by_index()[i] for i in self.all_token_indices())

    def _words_by_index(self) -> dict[int, str]:
        return {i: w for node in self.walk() for i, w in zip(node.token_indices, node.words)}


@dataclass(frozen=True)
class ParseResult:
    """A parsed text.

    Attributes:
        tokens: The tokens of the text.
        tags: Their tags.
        root: The S node; its children are the clauses.
        unparsed: Indices of tokens that no phrase took (ignored words).
        too_long: True if the text had more than MAX_TOKENS tokens and was not analysed.
        alternatives: Other S trees that differ from `root` in the attachment of one clause's
            prepositional phrase (only for verbs whose sense is unknown).
    """

    tokens: tuple[str, ...]
    tags: tuple[str, ...]
    root: PhraseNode
    unparsed: tuple[int, ...] = ()
    too_long: bool = False
    alternatives: tuple[PhraseNode, ...] = ()

    @property
    def clauses(self) -> tuple[PhraseNode, ...]:
        return self.root.children


# Base-phrase chunker: NLTK RegexpParser over our tags (stage order matters).
_CHUNK_GRAMMAR = r"""
NEGP: {<AUX>?<NEG>+}
DISTP: {<CD>+<DT>?<UNIT>}
       {<DT>?<UNIT>}
       {<DT>?<AMT>+<AMT|NN>?}
"""

_INTENSIFIERS = frozenset(
    {"just", "very", "really", "directly", "right", "exactly", "much", "more", "even", "straight"}
)
_PLACE_SENSES = frozenset({"place", "move", "release"})


def _is_of_phrase(pp: PhraseNode) -> bool:
    """A prepositional phrase whose preposition is the bare "of"."""
    return pp.kind == "PP" and tuple(pp.words) == ("of",)


_SIDE_WORDS = frozenset({"left", "right", "front", "back"})
_OWNER_NOUNS = frozenset({"robot", "person", "speaker", "user", "human"})
"""Possessors of a perspective: "the robot's left"."""
_REGION_WORDS = frozenset(
    {
        "left",
        "right",
        "front",
        "back",
        "top",
        "bottom",
        "middle",
        "center",
        "centre",
        "far",
        "near",
        "edge",
        "corner",
        "rear",
    }
)
_REGION_NOUNS = frozenset({"side", "edge", "end", "corner", "part", "area", "border", "rim", "corners", "edges"})
_ALONE_PHRASES = (("off", "by", "itself"), ("on", "its", "own"), ("by", "itself"), ("all", "alone"), ("alone",))
_SIZE_ADJECTIVES = frozenset(
    {"big", "large", "small", "tiny", "huge", "little", "tall", "short", "flat", "lone", "isolated", "lonely"}
)
"""Adjectives that select among the objects the rest of the phrase describes (by size, by standing alone)."""
_ROW_SELECTOR_WORDS = frozenset({"front", "back", "far", "near", "rear", "closer", "nearer", "farther", "further"})
"""Words that select a row before its noun ("the front row", "the far row")."""
_GROUP_NOUNS = frozenset({"pair", "cluster", "group", "bunch", "pile", "clump", "row", "line", "set"})
_TABLE_WORDS = frozenset({"table", "desk"})
_RELATIVE_PRONOUNS = frozenset({"that", "which", "who"})
_LOCATIVE_VERBS = frozenset(
    {
        "sitting",
        "sits",
        "lying",
        "lies",
        "located",
        "placed",
        "standing",
        "stands",
        "positioned",
        "resting",
        "rests",
        "situated",
        "found",
    }
)
"""Verbs of being somewhere, which introduce a reduced relative clause ("the one sitting left of the bowl")."""
_SEL_POST_PREPS = frozenset({"from", "on", "to", "at", "in"})
_ANCHOR_SELECTORS = frozenset(
    {"closest", "nearest", "farthest", "furthest", "close", "near", "closer", "nearer", "farther", "further"}
)
_COMPARATIVES = frozenset({"closer", "nearer", "farther", "further"})
"""Comparatives that select like superlatives in a relative clause ("the cup that's farther from you")."""
_VIEW_PHRASES = sorted(
    (tuple(p.split()) for phrases in lexicon.VIEW_PHRASES.values() for p in phrases), key=lambda p: -len(p)
)
_COMMAND_WORD_SENSES: dict[str, str] = {}
for _command in lexicon.COMMANDS:
    for _phrase in lexicon.TRAIN_WORDS[_command]:
        _COMMAND_WORD_SENSES.setdefault(_phrase.split()[0], _command)

# Multi-word prepositions, longest first (a closed class: the relation they mean is learned).
_MULTIWORD_PREPOSITIONS = sorted(
    {tuple(p.split()) for r in lexicon.RELATIONS for p in lexicon.TRAIN_WORDS[r] if len(p.split()) > 1}
    | {
        ("to", "your", "left", "of"),
        ("to", "your", "right", "of"),
        ("to", "my", "left", "of"),
        ("to", "my", "right", "of"),
        ("on", "top", "of"),
        ("in", "front", "of"),
        ("close", "to"),
        ("closer", "to"),
        ("near", "to"),
        ("next", "to"),
        ("away", "from"),
        ("far", "from"),
        ("out", "of"),
        ("on", "the", "left", "of"),
        ("on", "the", "right", "of"),
        ("to", "the", "left", "of"),
        ("to", "the", "right", "of"),
        ("in", "between"),
        ("surrounded", "by"),
        ("encircled", "by"),
        ("right", "against"),
        ("in", "back", "of"),
        ("over", "to"),
    },
    key=lambda p: -len(p),
)
_SINGLE_PREPOSITIONS = frozenset(
    {
        "on",
        "onto",
        "in",
        "into",
        "inside",
        "of",
        "to",
        "near",
        "by",
        "beside",
        "behind",
        "between",
        "above",
        "touching",
        "over",
        "under",
        "below",
        "beneath",
        "toward",
        "towards",
        "at",
        "alongside",
        "atop",
        "from",
        "nearby",
        "around",
        "across",
        "past",
        "against",
        "within",
        "underneath",
        "off",
    }
)


class Parser:
    """Builds the phrase tree of a command (see the module docstring for the node kinds).

    Args:
        tagger: A trained Tagger.
        verb_sense: Optional function word -> command sense (e.g. "place") for verbs that are not
            training verbs; used only to attach a prepositional phrase (see module docstring).
    """

    def __init__(self, tagger: Tagger, verb_sense=None):
        self._tagger = tagger
        self._verb_sense = verb_sense
        self._chunker = RegexpParser(_CHUNK_GRAMMAR)

    def parse(self, text: str) -> ParseResult:
        """The phrase tree of `text`. Never raises for a str (non-str -> ValueError)."""
        tokens = tokenize(text)
        if len(tokens) > MAX_TOKENS:
            frag = PhraseNode("FRAG", tuple(tokens[:MAX_TOKENS]), ("UH",) * MAX_TOKENS, tuple(range(MAX_TOKENS)))
            return ParseResult(
                tuple(tokens),
                ("UH",) * len(tokens),
                PhraseNode("S", children=(frag,)),
                unparsed=tuple(range(len(tokens))),
                too_long=True,
            )
        tags = self._tagger.tag(tokens)
        return self.parse_tagged(tokens, tags)

    def parse_tagged(self, tokens: list[str], tags: list[str]) -> ParseResult:
        """The phrase tree of already tagged tokens."""
        chunk_of = self._chunk_spans(tokens, tags)
        clauses, unparsed, alternatives = [], [], []
        for start, stop in self._clause_spans(tokens, tags):
            state = _ClauseParser(tokens, tags, chunk_of, start, stop, self._sense_of)
            node = state.parse()
            unparsed.extend(state.unparsed)
            if node is not None:
                if state.alternative is not None:
                    alternatives.append((len(clauses), state.alternative))
                clauses.append(node)
        if not clauses:
            clauses = [PhraseNode("FRAG", tuple(tokens), tuple(tags), tuple(range(len(tokens))))]
            unparsed = list(range(len(tokens)))
        variants = []
        for position, alternative in alternatives:
            changed = list(clauses)
            changed[position] = alternative
            variants.append(PhraseNode("S", children=tuple(changed)))
        return ParseResult(
            tuple(tokens),
            tuple(tags),
            PhraseNode("S", children=tuple(clauses)),
            unparsed=tuple(sorted(set(unparsed))),
            alternatives=tuple(variants),
        )

    def _sense_of(self, verb: str) -> str | None:
        sense = _COMMAND_WORD_SENSES.get(verb)
        if sense is None and self._verb_sense is not None:
            sense = self._verb_sense(verb)
        return sense

    def _chunk_spans(self, tokens, tags) -> dict[int, tuple[str, int]]:
        """token index -> (chunk label, end index) for the chunker's base phrases starting there."""
        if not tokens:
            return {}
        tree = self._chunker.parse(list(zip(range(len(tokens)), tags)))
        spans, position = {}, 0
        for item in tree:
            if isinstance(item, Tree):
                spans[position] = (item.label(), position + len(item))
                position += len(item)
            else:
                position += 1
        return spans

    @staticmethod
    def _clause_spans(tokens, tags) -> list[tuple[int, int]]:
        """Split at "and"/"but"/"then"/"," where a new verb phrase begins."""
        boundaries, start, i = [], 0, 0
        n = len(tokens)
        while i < n:
            if tags[i] in ("CC", "PUNCT"):
                j = i
                while j < n and (tags[j] in ("CC", "PUNCT", "UH") or tokens[j] in ("so", "also", "now")):
                    j += 1
                starts_clause = j < n and (
                    tags[j] in ("VB", "NEG", "AUX", "WRB") or (tags[j] == "RB" and j + 1 < n and tags[j + 1] == "VB")
                )
                ends_text = j >= n
                if starts_clause or ends_text:
                    if i > start:
                        boundaries.append((start, i))
                    start = j
                    i = j
                    continue
            i += 1
        if start < n:
            boundaries.append((start, n))
        return boundaries


class _ClauseParser:
    """Cursor-based attachment of one clause's tokens into a NEG/VP tree."""

    def __init__(self, tokens, tags, chunk_of, start, stop, sense_of):
        self.tokens, self.tags, self.chunk_of = tokens, tags, chunk_of
        self.i, self.stop = start, stop
        self.sense_of = sense_of
        self.unparsed: list[int] = []
        self.alternative: PhraseNode | None = None

    # -- helpers -------------------------------------------------------------------------
    def word(self, k=0):
        j = self.i + k
        return self.tokens[j] if j < self.stop else None

    def tag(self, k=0):
        j = self.i + k
        return self.tags[j] if j < self.stop else None

    def take(self, count=1):
        idx = tuple(range(self.i, self.i + count))
        self.i += count
        return idx

    def _take_anchor(self, count, extra_words, children):
        """Takes `count` words and the noun phrase after them (the anchor of "closest to me") into
        extra_words and children; leaves everything as it was if no noun phrase follows."""
        save = self.i
        words = list(self.take(count))
        anchor = self.try_np()
        if anchor is None:
            self.i = save
        else:
            extra_words.extend(words)
            children.append(anchor)

    def node(self, kind, indices, children=(), value=None):
        return PhraseNode(
            kind,
            tuple(self.tokens[j] for j in indices),
            tuple(self.tags[j] for j in indices),
            tuple(indices),
            tuple(children),
            value,
        )

    # -- clause --------------------------------------------------------------------------
    def parse(self) -> PhraseNode | None:
        self.skip_fillers()
        # Politeness: "could you (please) ...", "can you ...", "would you ...".
        if self.tag() == "AUX" and self.word() not in ("do", "does", "did") and self.word(1) == "you":
            self.i += 2
            self.skip_fillers()
        neg_indices = ()
        if self.i < self.stop and self.chunk_of.get(self.i, ("",))[0] == "NEGP":
            end = self.chunk_of[self.i][1]
            neg_indices = self.take(end - self.i)
            self.skip_fillers()
        elif self.word() in ("do", "does") and self.tag(1) == "VB":
            # Emphatic "do put it there": not a negation; drop the auxiliary.
            self.i += 1
        pre_mods = []
        while self.i < self.stop and self.tag() in ("RB",) and self.tag(1) in ("VB", "RB"):
            pre_mods.append(self.node("MOD", self.take()))
        verb_indices: list[int] = []
        if self.tag() == "VB":
            verb_indices.extend(self.take())
            if self.tag() == "RP" or (
                self.tag() == "DIR" and self.word() in ("up", "down") and self.is_particle_verb(verb_indices)
            ):
                verb_indices.extend(self.take())
            if self.word() == "of" and self.tokens[verb_indices[-1]] == "go":
                verb_indices.extend(self.take())
        object_np, other_nps, pps, mods, dists = None, [], [], list(pre_mods), []
        while self.i < self.stop:
            start = self.i
            tag, word = self.tag(), self.word()
            if tag in ("UH", "PUNCT", "CC") or word in ("so", "also", "now"):
                self.unparsed_if_meaningful()
                continue
            if tag == "RP" and verb_indices:
                verb_indices.extend(self.take())
                continue
            if (
                word in ("up", "down")
                and verb_indices
                and object_np is not None
                and len(verb_indices) == 1
                and self.is_particle_verb(verb_indices)
                and self.word(1) not in ("to",)
            ):
                # Particle shift: "pick the red block up", "set it down on the table".
                verb_indices.extend(self.take())
                continue
            if tag == "WRB":
                # "when you get close to the person": keep the condition's prepositional phrase.
                self.i += 1
                while (
                    self.i < self.stop
                    and self.tag() in ("PRP", "VB", "AUX", "RB")
                    and self.word() not in ("close", "near")
                ):
                    self.i += 1
                continue
            chunk = self.chunk_of.get(self.i)
            if chunk is not None and chunk[0] == "DISTP":
                indices = self.take(chunk[1] - self.i)
                dists.append(self.node("DIST", indices, value=_distance_metres([self.tokens[j] for j in indices])))
                continue
            direction = self.try_direction_mod()
            if direction is not None:
                mods.append(direction)
                continue
            pp = self.try_pp()
            if pp is not None:
                pps.append((pp, object_np is not None))
                continue
            if tag == "JJ" and self.tag(1) in ("JJ", "NN", "NNS", "ORD", "JJS"):
                np = self.try_np()  # a noun phrase with no determiner: "red block furthest to my left"
                if np is not None:
                    if object_np is None and not pps:
                        object_np = np
                    else:
                        other_nps.append(np)
                    continue
            if tag in ("RB", "JJ", "DIR") or (tag == "VB" and verb_indices and word in ("upright",)):
                mods.append(self.modifier())
                continue
            np = self.try_np()
            if np is not None:
                if object_np is None and not pps:
                    object_np = np
                else:
                    other_nps.append(np)
                continue
            if tag == "VB" and not verb_indices:
                verb_indices.extend(self.take())
                continue
            if self.i == start:
                self.unparsed.append(self.i)
                self.i += 1
        if not verb_indices and object_np is None and not other_nps and not pps and not mods and not dists:
            if not neg_indices:
                return None
        # Attach prepositional phrases (see the module docstring).
        sense = self.sense_of(self.tokens[verb_indices[0]]) if verb_indices else None
        pronoun_object = object_np is not None and not object_np.children and object_np.tags[:1] in (("PRP",), ("LOC",))
        ambiguous = (
            verb_indices
            and sense is None
            and object_np is not None
            and not pronoun_object
            and any(after and not _is_of_phrase(pp) for pp, after in pps)
        )
        primary = self.assemble(
            object_np,
            other_nps,
            pps,
            mods,
            dists,
            verb_indices,
            neg_indices,
            destination_last=sense in _PLACE_SENSES or bool(ambiguous),
            pronoun_object=pronoun_object,
        )
        if ambiguous:
            # An unknown verb: the grounder tries both attachments and keeps the better grounded one.
            self.alternative = self.assemble(
                object_np,
                other_nps,
                pps,
                mods,
                dists,
                verb_indices,
                neg_indices,
                destination_last=False,
                pronoun_object=pronoun_object,
            )
        return primary

    def assemble(
        self,
        object_np,
        other_nps,
        pps,
        mods,
        dists,
        verb_indices,
        neg_indices,
        destination_last: bool,
        pronoun_object: bool,
    ) -> PhraseNode:
        vp_pps, np_pps = [], []
        # A bare "of" never names a destination or a path ("one of the red blocks", "any of the
        # cups"): it always belongs to the noun phrase before it, whatever the verb.
        after_object = [pp for pp, after in pps if after and not _is_of_phrase(pp)]
        for pp, after in pps:
            if after and object_np is not None and _is_of_phrase(pp):
                np_pps.append(pp)
            elif not after or object_np is None or pronoun_object:
                vp_pps.append(pp)
            elif destination_last and pp is after_object[-1]:
                vp_pps.append(pp)
            else:
                np_pps.append(pp)
        if object_np is not None and np_pps:
            object_np = PhraseNode(
                object_np.kind,
                object_np.words,
                object_np.tags,
                object_np.token_indices,
                object_np.children + tuple(np_pps),
            )
        children = ([object_np] if object_np is not None else []) + other_nps + vp_pps + mods + dists
        children.sort(key=lambda n: min(n.all_token_indices(), default=0))
        vp = self.node("VP", tuple(verb_indices), children)
        if neg_indices:
            return self.node("NEG", neg_indices, [vp])
        return vp

    def is_particle_verb(self, verb_indices) -> bool:
        sense = self.sense_of(self.tokens[verb_indices[0]])
        return sense in ("pick_up", "place") and self.tokens[verb_indices[0]] not in ("move",)

    def skip_fillers(self):
        while self.i < self.stop and (
            self.tag() in ("UH", "PUNCT", "CC") or self.word() in ("so", "also", "now") or self.is_interjection_no()
        ):
            self.i += 1

    def is_interjection_no(self) -> bool:
        """ "no, the other one", "no no, that one": an answer, not a negation of the command."""
        return self.word() in ("no", "nope", "nah") and (
            self.tag(1) in ("PUNCT", None) or self.word(1) in ("no", "nope")
        )

    def unparsed_if_meaningful(self):
        if self.tag() not in ("UH", "PUNCT", "CC"):
            self.unparsed.append(self.i)
        self.i += 1

    # -- phrases ------------------------------------------------------------------------------
    def try_direction_mod(self) -> PhraseNode | None:
        """ "left", "to the left", "to your right", "upward" (not followed by "of": that is a PP)."""
        j = self.i
        if (
            self.word() in ("to", "toward", "towards")
            and (self.tag(1) in ("DT", "PRPS"))
            and self.word(2) in _SIDE_WORDS
        ):
            if self.word(3) != "of":
                return self.node("MOD", self.take(3))
            return None
        if self.word() == "to" and self.word(1) in _SIDE_WORDS and self.word(2) != "of":
            return self.node("MOD", self.take(2))
        if self.tag() == "DIR" and self.word(1) != "of":
            count = 1
            if self.word() == "upside" or (self.word() in ("up", "down") and self.word(1) in ("a", "bit")):
                count = 1
            indices = list(self.take(count))
            if self.word() == "down" and self.tokens[j] == "upside":
                indices.extend(self.take())
            return self.node("MOD", tuple(indices))
        return None

    def modifier(self) -> PhraseNode:
        indices = []
        while self.i < self.stop and self.word() in _INTENSIFIERS and self.tag(1) in ("RB", "JJ", "DIR"):
            indices.extend(self.take())
        indices.extend(self.take())
        if self.tokens[indices[-1]] == "upside" and self.word() == "down":
            indices.extend(self.take())
        return self.node("MOD", tuple(indices))

    def match_preposition(self) -> int:
        """Number of tokens of a preposition starting at the cursor (0 if none)."""
        for phrase in _MULTIWORD_PREPOSITIONS:
            n = len(phrase)
            if self.i + n <= self.stop and tuple(self.tokens[self.i : self.i + n]) == phrase:
                return n
        if self.tag() == "IN" or self.word() in _SINGLE_PREPOSITIONS:
            return 1
        return 0

    def try_pp(self) -> PhraseNode | None:
        save = self.i
        lead = []
        while self.word() in _INTENSIFIERS and self.tag() in ("RB", "DIR", "JJ", "JJS"):
            lead.extend(self.take())
        n = self.match_preposition()
        if n == 0:
            self.i = save
            return None
        prep = lead + list(self.take(n))
        np = self.try_np()
        if np is None:
            # A preposition with no noun phrase: "put it on" -- no PP.
            self.i = save
            return None
        return self.node("PP", tuple(prep) + self.take(self.view_length()), [np])

    def view_length(self) -> int:
        """Tokens of a whose-view afterthought at the cursor (", from where I'm standing"), or 0:
        it joins the relation or selector before it."""
        k = 1 if self.word() == "," else 0
        for phrase in _VIEW_PHRASES:
            n = len(phrase)
            if self.i + k + n <= self.stop and tuple(self.tokens[self.i + k : self.i + k + n]) == phrase:
                return k + n
        return 0

    def try_np(self) -> PhraseNode | None:
        tag = self.tag()
        if tag is None:
            return None
        if tag in ("PRP",) or tag == "LOC":
            return self.np_post_modifiers(self.node("NP", self.take()), None, pronoun=True)
        own, adjs, nouns, sel = [], [], [], []
        start = self.i
        while self.i < self.stop:
            t, w = self.tag(), self.word()
            owner = self.owner_length() if not (own or adjs or nouns or sel) else 0
            if w in _LOCATIVE_VERBS and (own or adjs or nouns or sel):
                break  # "the one sitting left of the bowl"
            if owner > 1:
                own.extend(self.take(owner))  # "the robot's leftmost block"
            elif t in ("DT", "PRPS") or (t == "CD" and not nouns):
                if adjs or nouns or (sel and t != "CD"):
                    break
                own.extend(self.take())
            elif not nouns and w in _REGION_WORDS and self.is_region_head():
                nouns.extend(self.take())
                while self.word() in _REGION_NOUNS:
                    nouns.extend(self.take())
            elif (
                t in ("ORD", "JJS")
                or (t == "JJ" and w in _SIZE_ADJECTIVES)
                or (w in ("top", "bottom") and self.tag(1) in ("JJ", "NN", "NNS"))
                or (w in _ROW_SELECTOR_WORDS and self.word(1) in lexicon.ROW_NOUNS)
            ) and not nouns:
                # Size adjectives select by size among the objects the rest describes
                # ("the small red one" of two red ones), like superlatives.
                sel.extend(self.take())
            elif t == "JJ" and not nouns:
                adjs.append(self.node("ADJ", self.take()))
            elif t in ("NN", "NNS", "JJ") and not nouns and _is_plural_colour(w):
                adjs.append(self.node("ADJ", self.take()))  # "the greens", "the pair of yellows"
            elif t in ("NN", "NNS") or (w in lexicon.ROW_NOUNS and not nouns):
                nouns.extend(self.take())
            elif w == "one" and not nouns:
                nouns.extend(self.take())
            else:
                break
        if self.i == start:
            return None
        if (
            nouns
            and self.tokens[nouns[-1]] in _REGION_WORDS | _REGION_NOUNS
            and self.word() == "of"
            and (self.word(1) in _TABLE_WORDS or (self.tag(1) == "DT" and self.word(2) in _TABLE_WORDS))
        ):
            # "the back of the table", "the middle of the desk": the table is the region's own
            # (its words belong to no phrase: "table" would pull the phrase to the table itself).
            self.i += 2 if self.word(1) in _TABLE_WORDS else 3
        group_of = None
        if nouns and self.tokens[nouns[-1]] in _GROUP_NOUNS and self.word() == "of":
            group_of = self.try_pp()  # "the pair of yellows": the "of" phrase says what the group is of
        sel_node = self.node("SEL", tuple(sel)) if sel else None
        noun_node = self.node("NOUN", tuple(nouns)) if nouns else None
        # "one of ..." -> "one" is the NP's own word, not a noun.
        if noun_node is not None and noun_node.words == ("one",) and not own and not adjs and self.word() == "of":
            own, noun_node = list(nouns), None
        np = self.node("NP", tuple(own))
        pieces = (
            ([sel_node] if sel_node else [])
            + adjs
            + ([noun_node] if noun_node else [])
            + ([group_of] if group_of else [])
        )
        np = PhraseNode("NP", np.words, np.tags, np.token_indices, tuple(pieces))
        return self.np_post_modifiers(np, sel_node)

    def owner_length(self, k: int = 0) -> int:
        """Tokens of a possessor at cursor + k: "your"/"my" (1), "the robot 's" (3), "robot 's" (2); else 0."""
        if self.tag(k) == "PRPS":
            return 1
        if self.word(k) in _OWNER_NOUNS and self.word(k + 1) == "'s":
            return 2
        if self.tag(k) == "DT" and self.word(k + 1) in _OWNER_NOUNS and self.word(k + 2) == "'s":
            return 3
        return 0

    def is_region_head(self) -> bool:
        """A table-region word at an NP head: "the back", "the far side", "the left edge", "the
        middle of the table" (not "the middle block", "the left of the cup")."""
        nxt = self.word(1)
        if nxt in lexicon.ROW_NOUNS:
            return False  # "the back row" is a row
        if nxt in _REGION_NOUNS:
            return True
        if self.word() in ("middle", "center", "centre", "top", "bottom"):
            return (
                nxt == "of"
                and (self.word(2) in _TABLE_WORDS or self.word(3) in _TABLE_WORDS)
                or (self.word() in ("top", "bottom") and self.tag(1) not in ("NN", "NNS", "JJ"))
            )
        if self.word() in _REGION_NOUNS:
            return True
        if nxt == "of":
            return self.word(2) in _TABLE_WORDS or self.word(3) in _TABLE_WORDS
        return self.tag(1) not in ("NN", "NNS", "JJ", "ORD", "JJS") and self.word() not in ("far", "near")

    def side_phrase_length(self, k: int = 0) -> int:
        """Tokens of "[prep] <owner> [far] <side>" at cursor + k ("from my right", "on the far
        left", "from the robot's left"), not followed by "of"; 0 if none."""
        if self.word(k) not in _SEL_POST_PREPS:
            return 0
        j = k + 1
        owner = self.owner_length(j) or (1 if self.tag(j) == "DT" else 0)
        j += owner
        if self.word(j) in ("far", "very"):
            j += 1
        if (
            self.word(j) in _SIDE_WORDS
            and self.word(j + 1) == "end"
            and (self.word(j + 2) in (",", None) or self.row_follows(j + 3))
        ):
            return j + 2 - k  # "at my left end (of the row)": the first from that side
        if (
            self.word(j) in _SIDE_WORDS
            and (self.word(j + 1) != "of" or self.row_follows(j + 2))
            and self.word(j + 1) not in _REGION_NOUNS
            and self.word(j + 1) not in lexicon.ROW_NOUNS
        ):
            return j + 1 - k  # "from my right" ("... of the back row": counted in the row)
        return 0

    def row_follows(self, k: int) -> bool:
        """A row noun phrase at cursor + k ("row", "the row", "the front row")."""
        return any(self.word(k + j) in lexicon.ROW_NOUNS for j in range(3))

    def np_post_modifiers(self, np: PhraseNode, sel_node: PhraseNode | None, pronoun: bool = False) -> PhraseNode:
        """Selector continuations after the head ("from your right", "closest to me"), then
        relative clauses ("that is next to the plate", "which isn't near the cup", "sitting left
        of the bowl"), each a child of the noun phrase."""
        children = list(np.children)
        sel_extra, sel_children = [], []
        if not pronoun:
            side = self.side_phrase_length()
            if side:
                # "second ... from your right", "the block on your left", "the one on the far right"
                sel_extra.extend(self.take(side))
            elif (
                self.word() in ("on", "at", "in")
                and self.tag(1) in ("DT",)
                and self.tag(2) in ("JJS",)
                and self.tag(3) not in ("NN", "NNS", "JJ")
                and (self.word(3) != "of" or self.row_follows(4))
            ):
                # "the block on the leftmost", "the one in the middle (of the row)"
                sel_extra.extend(self.take(3))
            elif self.tag() in ("JJS", "ORD"):
                self.selector_continuation(sel_extra, sel_children)
            if (
                sel_node is not None
                and not sel_extra
                and sel_node.words[-1] in _ANCHOR_SELECTORS
                and self.word() in ("to", "from")
            ):
                # "the closest block to me"
                self._take_anchor(1, sel_extra, sel_children)
        if sel_node is not None or sel_extra:
            sel_extra.extend(self.take(self.view_length()))  # "the leftmost cup from your point of view"
        if sel_extra or sel_children:
            if sel_node is not None:
                indices = sel_node.token_indices + tuple(sel_extra)
                new_sel = self.node("SEL", indices, sel_children)
                children = [new_sel if c is sel_node else c for c in children]
            else:
                children.append(self.node("SEL", tuple(sel_extra), sel_children))
        for _ in range(3):
            relative = self.try_relative()
            if relative is None:
                break
            children.extend(relative)
        return PhraseNode("NP", np.words, np.tags, np.token_indices, tuple(children))

    def selector_continuation(self, extra: list, children: list) -> None:
        """A selector after the head or in a relative clause: "closest to me", "second closest to
        you", "furthest from the cup", "third from my left", "farthest to the left", "biggest"."""
        while self.tag() in ("ORD", "JJS") or (self.word() in _COMPARATIVES and self.word(1) in ("to", "from")):
            extra.extend(self.take())
        last = self.tokens[extra[-1]] if extra else ""
        side = self.side_phrase_length()
        if side:
            extra.extend(self.take(side))
        elif self.word() in _SIDE_WORDS and last in _ANCHOR_SELECTORS:
            extra.extend(self.take())  # "farthest left"
        elif self.word() in ("to", "from"):
            self._take_anchor(1, extra, children)
        elif last in _ANCHOR_SELECTORS and self.tag() in ("DT", "PRPS", "PRP"):
            self._take_anchor(0, extra, children)  # "the cup nearest the plate"

    def alone_phrase_length(self) -> int:
        """Tokens of "on its own", "by itself", "off by itself", "all alone", "alone" at the cursor."""
        for phrase in _ALONE_PHRASES:
            n = len(phrase)
            if tuple(self.tokens[self.i : self.i + n]) == phrase and self.i + n <= self.stop:
                return n
        return 0

    def try_relative(self) -> tuple[PhraseNode, ...] | None:
        """A (reduced) relative clause after a noun phrase, as PP, SEL or ADJ children whose own
        words start with the clause's words ("that is n't", "which is", "sitting"): "the block
        that is next to the plate", "the one sitting left of the bowl", "the red block not near
        the cup", "the block that is closest to you", "the cup which is not red or blue" (one ADJ
        per colour: "which is not red", "or blue"). Leaves the cursor unchanged if there is none."""
        save = self.i
        lead = []
        if self.word() == "," and (self.word(1) in _RELATIVE_PRONOUNS or self.word(1) in _LOCATIVE_VERBS):
            lead.extend(self.take())
        relative = False
        if self.word() in _RELATIVE_PRONOUNS and (
            self.tag(1) in ("BE", "NEG", "AUX") or self.word(1) in _LOCATIVE_VERBS or self.tag(1) in ("IN", "JJS")
        ):
            lead.extend(self.take())
            relative = True
            if self.tag() == "AUX" and self.tag(1) == "NEG":
                lead.extend(self.take())  # "that does n't sit ..."
            if self.tag() == "BE":
                lead.extend(self.take())
        if self.tag() == "NEG" and (relative or self.match_preposition() == 0):
            lead.extend(self.take())
        while self.word() in _LOCATIVE_VERBS or (self.word() in _INTENSIFIERS and self.tag(1) in ("IN", "JJS", "DIR")):
            lead.extend(self.take())
        if not lead and not relative:
            alone = self.alone_phrase_length()
            if alone:
                return (self.node("SEL", self.take(alone)),)
            self.i = save
            return None
        alone = self.alone_phrase_length()
        if alone:
            return (self.node("SEL", tuple(lead) + self.take(alone)),)  # "that is on its own", "by itself"
        if (relative or "NEG" in (self.tags[j] for j in lead)) and self.is_attribute_adjective(0):
            # "which is not red", "that 's not red or blue", "that is green": what the object's
            # colour is (or is not) said in a clause.
            adjectives = [self.node("ADJ", tuple(lead) + self.take())]
            while self.word() in ("or", "nor") and self.is_attribute_adjective(1):
                adjectives.append(self.node("ADJ", self.take(2)))
            return tuple(adjectives)
        if (
            self.tag() in ("JJS", "ORD")
            or (self.tag() == "DT" and self.tag(1) in ("JJS", "ORD"))
            or (self.word() in _COMPARATIVES and self.word(1) in ("to", "from"))
        ):
            if self.tag() == "DT":
                lead.extend(self.take())
            extra, children = [], []
            self.selector_continuation(extra, children)
            return (self.node("SEL", tuple(lead + extra), children),)
        pp = self.try_pp()
        if pp is None:
            self.i = save
            return None
        return (self.node("PP", tuple(lead) + pp.token_indices, pp.children),)

    def is_attribute_adjective(self, k: int) -> bool:
        """An adjective at cursor + k that says what an object is (a colour word, not a size or
        a selector), ending the phrase: not "red block" (a new noun phrase)."""
        word = self.word(k)
        if word is None or word in _SIZE_ADJECTIVES:
            return False
        is_adjective = self.tag(k) == "JJ" or word in lexicon.COLORS
        if self.word(k + 1) in ("or", "nor"):
            return is_adjective
        return is_adjective and self.tag(k + 1) not in ("NN", "NNS", "JJ") and self.word(k + 1) != "one"


def _is_plural_colour(word: str) -> bool:
    """ "greens", "yellows", "greys": a colour used as a plural noun."""
    return len(word) > 3 and word.endswith("s") and word[:-1] in lexicon.COLORS or word in ("greys",)


def parse_result_to_json(parse: ParseResult) -> str:
    """A compact JSON summary (tokens, tags, bracketed tree), for debugging and the CLI."""
    return json.dumps({"tokens": parse.tokens, "tags": parse.tags, "tree": parse.root.bracketed()})
